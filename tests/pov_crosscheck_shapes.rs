//! Shapes and texture constructs against POV-Ray 3.7 (each needs `povray` and is ignored by
//! default; it fails, never skips, when POV-Ray is missing):
//!
//! - `polygons_match_povray`: `polygon` with holes, loops that cross, an unclosed last
//!   loop and a tilted 3-D polygon, by silhouette;
//! - `julia_fractals_match_povray`: `julia_fractal` in the quaternions (sqr, cube, a
//!   slice) and the hypercomplex numbers, by silhouette;
//! - `tiles_match_povray`: `tiles { texture tile2 texture }` on a plane, pixel by pixel by
//!   which texture shows;
//! - `interior_textures_match_povray`: a cut-open sphere whose `interior_texture` shows
//!   through the cut, pixel by pixel by which texture shows.
//!
//!   cargo test --test pov_crosscheck_shapes -- --ignored

#[path = "common/pov_check.rs"]
mod pov_check;
use pov_check::{iou, povray_rgb, spektral_rgb, tmp_dir, write_mask_png};

/// The pixels lit above 5% of the brightest (the background is black).
fn lit(rgb: &[f64]) -> Vec<bool> {
    let lum = pov_check::luminance(rgb);
    let max = lum.iter().cloned().fold(0.0, f64::max);
    lum.iter().map(|&v| v > 0.05 * max).collect()
}

/// An object in white on black, seen from `eye` and lit from there, so that every face in
/// view is lit and the outline decides the image.
fn silhouette_scene(eye: &str, object: &str) -> String {
    format!(
        "global_settings {{ assumed_gamma 1.0 }}\n\
         camera {{ location {eye} look_at <0, 0, 0> angle 40 }}\n\
         light_source {{ {eye} color rgb 1 }}\n\
         {object}\n"
    )
}

/// Silhouette IoU of each case against POV-Ray's; each must reach `min_iou`.
fn silhouettes(suite: &str, cases: &[(&str, &str, &str)], min_iou: f64, spp: u32) {
    let dir = tmp_dir("shapes", suite);
    let (w, h) = (96u32, 72u32);
    let mut failures = Vec::new();
    for (name, eye, object) in cases {
        let pov = dir.join(format!("{name}.pov"));
        std::fs::write(&pov, silhouette_scene(eye, object)).unwrap();
        let a = lit(&povray_rgb(&dir, &pov, w, h, 3));
        let b = lit(&spektral_rgb(&pov, w, h, spp));
        let (v, inter, union) = iou(&a, &b);
        write_mask_png(&dir.join(format!("{name}_mask.png")), w, h, &a, &b);
        eprintln!("{name}: silhouette IoU {v:.4} ({inter} of {union} pixels)");
        assert!(union > 300, "{name}: the object is hardly in view");
        if v < min_iou {
            failures.push(format!(
                "{name}: IoU {v:.4} < {min_iou} (masks in {})",
                dir.display()
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

const WHITE: &str = "pigment { color rgb 1 } finish { ambient 0 diffuse 1 }";

#[test]
#[ignore = "needs POV-Ray: apt-get install -y povray; run with cargo test --test pov_crosscheck_shapes -- --ignored"]
fn polygons_match_povray() {
    let frame = format!(
        // A frame with a triangular hole, and an island inside the hole.
        "polygon {{ 15, <-3, -2>, <3, -2>, <3, 2.5>, <-3, 2.5>, <-3, -2>,
           <-2, -1>, <2, -1>, <0, 2>, <-2, -1>,
           <-0.5, -0.5>, <0.5, -0.5>, <0.6, 0.4>, <0, 0.8>, <-0.6, 0.3>, <-0.5, -0.5>
           {WHITE} }}"
    );
    let crossing = format!(
        // Two loops that overlap (the overlap is outside) and a bow tie crossing itself.
        "polygon {{ 14, <-3, -2>, <0.5, -2>, <0.5, 1>, <-3, 1>, <-3, -2>,
           <-1, -0.5>, <2.5, -0.5>, <2.5, 2.5>, <-1, 2.5>, <-1, -0.5>,
           <1, -2.5>, <3, -1>, <3, -2.5>, <1, -1>
           {WHITE} rotate z * 10 }}"
    );
    let tilted = format!(
        // 3-D points in one tilted plane, the last loop left open (POV-Ray closes it).
        "polygon {{ 6, <-2, -2, 1>, <2, -2, -1>, <2.5, 1, -1.25>, <0, 2.5, 0>, <-2.5, 1, 1.25>, <-2.2, -0.5, 1.1>
           {WHITE} rotate y * 25 }}"
    );
    silhouettes(
        "polygon",
        &[
            ("frame", "<0.5, 0.3, -12>", &frame),
            ("crossing", "<-1, 2, -12>", &crossing),
            ("tilted", "<3, 1, -11>", &tilted),
        ],
        0.97,
        4,
    );
}

#[test]
#[ignore = "needs POV-Ray: apt-get install -y povray; run with cargo test --test pov_crosscheck_shapes -- --ignored"]
fn julia_fractals_match_povray() {
    let q_sqr = format!(
        "julia_fractal {{ <-0.4, 0.45, 0.2, 0.1> quaternion sqr max_iteration 8 precision 50 {WHITE} scale 2.2 rotate <20, 30, 0> }}"
    );
    let q_cube = format!(
        "julia_fractal {{ <-0.1, 0.5, -0.3, 0.2> quaternion cube max_iteration 6 precision 40 {WHITE} scale 2.2 rotate <-30, 15, 0> }}"
    );
    let h_sqr = format!(
        "julia_fractal {{ <-0.6, 0.3, 0.1, 0> hypercomplex sqr max_iteration 7 precision 30 {WHITE} scale 1.8 rotate <60, 0, 20> }}"
    );
    let sliced = format!(
        "julia_fractal {{ <-0.2, 0.6, 0.1, -0.3> max_iteration 9 precision 60 slice <0.3, 0, 0.2, 1>, 0.15 {WHITE} scale 2.3 rotate y * -40 }}"
    );
    silhouettes(
        "julia",
        &[
            ("quaternion_sqr", "<0, 1, -12>", &q_sqr),
            ("quaternion_cube", "<2, 0, -12>", &q_cube),
            ("hypercomplex_sqr", "<0, -1, -12>", &h_sqr),
            ("sliced", "<1, 2, -12>", &sliced),
        ],
        0.95,
        8,
    );
}

/// Which of two textures a pixel shows: red (0.8, 0.15, 0.1) or green (0.1, 0.7, 0.2),
/// whatever the lighting; None where dark.
fn red_or_green(rgb: &[f64]) -> Vec<Option<bool>> {
    rgb.chunks_exact(3)
        .map(|c| (c[0] + c[1] > 0.02).then_some(c[0] > c[1]))
        .collect()
}

/// The share of pixels lit in both renders that show the same texture (≥ `min`), and
/// that few pixels are lit in only one.
fn same_texture(suite: &str, cases: &[(&str, String)], min: f64) {
    let dir = tmp_dir("shapes", suite);
    let (w, h) = (96u32, 72u32);
    let mut failures = Vec::new();
    for (name, scene) in cases {
        let pov = dir.join(format!("{name}.pov"));
        std::fs::write(&pov, scene).unwrap();
        let a = red_or_green(&povray_rgb(&dir, &pov, w, h, 3));
        let b = red_or_green(&spektral_rgb(&pov, w, h, 8));
        let both: Vec<_> = a
            .iter()
            .zip(&b)
            .filter_map(|(x, y)| Some((x.as_ref()?, y.as_ref()?)))
            .collect();
        let one = a
            .iter()
            .zip(&b)
            .filter(|(x, y)| x.is_some() != y.is_some())
            .count();
        assert!(
            both.len() > 1000,
            "{name}: hardly anything lit in both renders"
        );
        let same = both.iter().filter(|(x, y)| x == y).count() as f64 / both.len() as f64;
        let reds = both.iter().filter(|(x, _)| **x).count();
        eprintln!(
            "{name}: {same:.4} of {} pixels show the same texture ({reds} red in POV-Ray's), {one} lit in one render only",
            both.len()
        );
        // Both textures must be in view for the check to mean anything.
        assert!(
            reds > both.len() / 10 && reds < both.len() * 9 / 10,
            "{name}: one texture fills the view"
        );
        if same < min {
            failures.push(format!(
                "{name}: {same:.4} of pixels the same texture < {min}"
            ));
        }
        if one as f64 > 0.03 * (w * h) as f64 {
            failures.push(format!("{name}: {one} pixels lit in one render only"));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

const RED_BODY: &str = "pigment { color rgb <0.8, 0.15, 0.1> } finish { ambient 0 diffuse 0.9 }";
const GREEN_BODY: &str = "pigment { color rgb <0.1, 0.7, 0.2> } finish { ambient 0 diffuse 0.9 }";

fn lit_from_camera(eye: &str, body: &str) -> String {
    format!(
        "global_settings {{ assumed_gamma 1.0 }}\n\
         camera {{ location {eye} look_at <0, 0, 0> angle 50 }}\n\
         light_source {{ {eye} color rgb 1 }}\n\
         {body}\n"
    )
}

#[test]
#[ignore = "needs POV-Ray: apt-get install -y povray; run with cargo test --test pov_crosscheck_shapes -- --ignored"]
fn tiles_match_povray() {
    let (red, green) = (
        format!("texture {{ {RED_BODY} }}"),
        format!("texture {{ {GREEN_BODY} }}"),
    );
    let cases = [
        (
            "plane",
            lit_from_camera(
                "<0, 0, -10>",
                &format!(
                    "plane {{ z, 0 texture {{ tiles {{ {red} tile2 {green} }} scale 1.3 rotate z * 20 translate <0.4, 0.2, 0> }} }}"
                ),
            ),
        ),
        (
            "box",
            lit_from_camera(
                "<3, 4, -8>",
                &format!(
                    "box {{ -2, 2 texture {{ tiles {{ {green} tile2 {red} }} scale 0.7 }} rotate y * 30 }}"
                ),
            ),
        ),
    ];
    same_texture("tiles", &cases, 0.95);
}

#[test]
#[ignore = "needs POV-Ray: apt-get install -y povray; run with cargo test --test pov_crosscheck_shapes -- --ignored"]
fn interior_textures_match_povray() {
    let cases = [
        (
            // The top of the sphere cut off: its red outside and the green inside in view.
            "cut_sphere",
            lit_from_camera(
                "<0, 5, -7>",
                &format!(
                    "sphere {{ 0, 2.5 texture {{ {RED_BODY} }} interior_texture {{ {GREEN_BODY} }} clipped_by {{ plane {{ y, 0.8 }} }} }}"
                ),
            ),
        ),
        (
            // An open cylinder: the inner wall shows at the far side.
            "open_cylinder",
            lit_from_camera(
                "<0, 6, -6>",
                &format!(
                    "cylinder {{ <0, -1.5, 0>, <0, 1.5, 0>, 2 open texture {{ {GREEN_BODY} }} interior_texture {{ {RED_BODY} }} rotate x * -10 }}"
                ),
            ),
        ),
    ];
    same_texture("interior_texture", &cases, 0.95);
}
