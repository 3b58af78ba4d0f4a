//! POV-Ray's cell and fractal patterns against POV-Ray 3.7 (needs `povray`; ignored by
//! default, and it fails, never skips, when POV-Ray is missing):
//!
//! - `cell_patterns_match_povray`: `crackle` (default, with form, metric and offset) and
//!   `cells` on a plane facing the camera, through a red → green colour map. spektral
//!   places crackle's nuclei and the cells' numbers as POV-Ray does, so the value read back
//!   from the map agrees pixel by pixel.
//! - `spiral_quilted_and_fractal_patterns_match_povray`: `spiral1`, `spiral2`, `quilted`,
//!   `mandel` and `julia` the same way.
//!
//! Each case also renders the pattern moved a fraction of its cell, which must agree far
//! less: the measure can tell a wrong placement.
//!
//!   cargo test --release --test pov_crosscheck_patterns -- --ignored

#[path = "common/pov_check.rs"]
mod pov_check;
use pov_check::{POVRAY_MISSING, povray_rgb_with, spektral_rgb, tmp_dir, write_mask_png};

fn require_povray() {
    let ok = std::process::Command::new("povray")
        .arg("--version")
        .output()
        .map(|o| o.status.success() || !o.stdout.is_empty() || !o.stderr.is_empty())
        .unwrap_or(false);
    assert!(ok, "{POVRAY_MISSING}");
}

const W: u32 = 96;
const H: u32 = 72;

/// A flat plane facing the camera, lit from the camera, with `pigment` (POV-Ray sees the
/// same linear colours: assumed_gamma 1).
fn pattern_scene(pigment: &str) -> String {
    format!(
        "global_settings {{ assumed_gamma 1.0 }}\n\
         camera {{ location <0, 0, -10> look_at <0, 0, 0> angle 50 }}\n\
         light_source {{ <0, 0, -10> color rgb 1 }}\n\
         plane {{ z, 0 pigment {{ {pigment} }} finish {{ diffuse 0.8 }} }}\n"
    )
}

const RED_GREEN: &str = "color_map { [0 color rgb <0.8, 0.1, 0.1>] [1 color rgb <0.1, 0.8, 0.1>] }";

/// The pattern's value read back from the red → green map: g / (r + g) is (0.1 + 0.7v) / 0.9
/// whatever the lighting.
fn map_value(rgb: &[f64]) -> Vec<f64> {
    rgb.chunks_exact(3)
        .map(|c| ((c[1] / (c[0] + c[1]).max(1e-9)) * 0.9 - 0.1) / 0.7)
        .collect()
}

/// The fraction of pixels whose values agree within `tol` (and a picture: red where not).
fn close(dir: &std::path::Path, a: &[f64], b: &[f64], tol: f64) -> f64 {
    let ok: Vec<bool> = a.iter().zip(b).map(|(x, y)| (x - y).abs() < tol).collect();
    let yes = vec![true; ok.len()];
    write_mask_png(&dir.join("agree.png"), W, H, &yes, &ok);
    ok.iter().filter(|v| **v).count() as f64 / ok.len() as f64
}

/// The fraction of pixels where spektral's pattern value is within `tol` of POV-Ray's,
/// and (the control that shows the measure can fail) the same for spektral's render of the
/// pattern moved by `shift` against POV-Ray's unmoved one.
fn agreement(name: &str, pattern: &str, shift: &str, tol: f64) -> (f64, f64) {
    let dir = tmp_dir("patterns", name);
    let pov = dir.join(format!("{name}.pov"));
    std::fs::write(&pov, pattern_scene(&format!("{pattern} {RED_GREEN}"))).unwrap();
    let a = map_value(&povray_rgb_with(
        &dir,
        &pov,
        W,
        H,
        &["+A0.0", "+AM1", "+R3", "-J"],
    ));
    let moved = dir.join(format!("{name}_moved.pov"));
    std::fs::write(
        &moved,
        pattern_scene(&format!("{pattern} {RED_GREEN} translate {shift}")),
    )
    .unwrap();
    let control = close(&dir, &a, &map_value(&spektral_rgb(&moved, W, H, 4)), tol);
    let same = close(&dir, &a, &map_value(&spektral_rgb(&pov, W, H, 16)), tol);
    eprintln!(
        "{name}: {same:.4} of pixels within {tol} of POV-Ray's value (moved by {shift}: {control:.4})"
    );
    (same, control)
}

/// Checks each (name, pattern, floor): agreement at least `floor`, the moved control below
/// `control_ceiling`.
fn check(cases: &[(&str, &str, f64)], shift: &str, control_ceiling: f64) {
    let mut failures = Vec::new();
    for (name, pattern, floor) in cases {
        let (same, control) = agreement(name, pattern, shift, 0.05);
        if same < *floor {
            failures.push(format!("{name}: {same:.4} of pixels within 0.05 < {floor}"));
        }
        if control > control_ceiling {
            failures.push(format!(
                "{name}: the pattern moved by {shift} still agrees on {control:.4} of pixels (> {control_ceiling}): the measure cannot tell"
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// crackle and cells: spektral's nuclei and cell numbers are POV-Ray's, so the values agree
/// pixel by pixel. Measured: crackle 0.946, with form and metric 1 0.989, with offset and
/// metric 3 0.952, cells 0.907; the rest are pixels on the cell walls (crackle's steep
/// ridges, cells' jumps between cubes), anti-aliased differently. The floors sit 0.02–0.03
/// under that; a half-cell shift agrees on far fewer.
#[test]
#[ignore = "needs POV-Ray: apt-get install -y povray; run with cargo test --test pov_crosscheck_patterns -- --ignored"]
fn cell_patterns_match_povray() {
    require_povray();
    check(
        &[
            ("crackle", "crackle scale 1.5", 0.92),
            (
                "crackle_form",
                "crackle form <1, 0, 0> metric 1 scale 2 translate <0.3, 0.1, 0>",
                0.96,
            ),
            (
                "crackle_offset",
                "crackle offset 0.3 metric 3 scale 1.2",
                0.92,
            ),
            ("cells", "cells scale 0.8 translate <0.2, 0.1, 0>", 0.88),
        ],
        "<0.5, 0.3, 0>",
        0.6,
    );
}

/// spiral1, spiral2, quilted, mandel and julia: closed formulas, so POV-Ray's values.
/// Measured: spiral1 0.955, spiral2 0.901 (its two triangle waves fold more edges),
/// quilted 0.942, mandel 0.944, julia 0.931 (the fractals' disagreement is on the set's
/// boundary, where an iteration count jumps between neighbouring samples). Floors 0.02 under;
/// moved by <0.6, 0.8, 0> the spirals and quilted agree on 0.07–0.23 (ceiling 0.6). The
/// fractals' flat outside (about 60% of the frame) agrees under any shift, so their moved
/// control agrees on 0.64–0.72 at eight wavelengths a path (0.56 at four, whose noise pushed
/// more flat pixels past 0.05) against 0.96–0.97 in place: their ceiling is 0.8, still 0.16
/// under the floors.
#[test]
#[ignore = "needs POV-Ray: apt-get install -y povray; run with cargo test --test pov_crosscheck_patterns -- --ignored"]
fn spiral_quilted_and_fractal_patterns_match_povray() {
    require_povray();
    check(
        &[
            (
                "spiral1",
                "spiral1 5 scale 1.5 translate <0.3, 0.2, 0>",
                0.93,
            ),
            ("spiral2", "spiral2 3 scale 2", 0.88),
            (
                "quilted",
                "quilted control0 0.2 control1 0.9 scale 0.9",
                0.92,
            ),
        ],
        "<0.6, 0.8, 0>",
        0.6,
    );
    check(
        &[
            (
                "mandel",
                "mandel 25 frequency 4 scale 1.6 translate <0.8, 0.1, 0>",
                0.92,
            ),
            (
                "julia",
                "julia <0.353, 0.288>, 30 interior 1, 1 exterior 1, 2 frequency 3 scale 1.8",
                0.91,
            ),
        ],
        "<0.6, 0.8, 0>",
        0.8,
    );
}

/// What a pattern's arguments may be: a fractal's iterations capped, crackle's metric
/// positive, each refused with a located error; julia's list is its arguments, not colours.
#[test]
fn pattern_arguments_are_checked() {
    let dir = tmp_dir("patterns", "arguments");
    let load = |name: &str, pigment: &str| {
        let pov = dir.join(format!("{name}.pov"));
        std::fs::write(&pov, pattern_scene(pigment)).unwrap();
        spektral::load_scene(&pov, &[])
            .map(|_| ())
            .map_err(|e| e.to_string())
    };
    let e = load("mandel0", "mandel 0").unwrap_err();
    assert!(
        e.contains("mandel0.pov:4:") && e.contains("iterations"),
        "{e}"
    );
    let e = load("mandel_huge", "mandel 1e7").unwrap_err();
    assert!(e.contains("100000"), "{e}");
    let e = load("metric", "crackle metric -1").unwrap_err();
    assert!(e.contains("metric.pov:4:") && e.contains("positive"), "{e}");
    let e = load("interior", "mandel 20 interior 9, 1").unwrap_err();
    assert!(e.contains("interior"), "{e}");
    load(
        "julia",
        "julia <0.3, 0.5>, 20 interior 1, 1 exterior 2, 0.5",
    )
    .unwrap();
    load("spiral", "spiral2 4 turbulence 0.3 frequency 2").unwrap();
    load("crackle", "crackle form <0.5, 0.5, 0> solid offset 0.2").unwrap();
}
