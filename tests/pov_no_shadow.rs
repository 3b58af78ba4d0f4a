//! POV-Ray's `no_shadow` and a light's `looks_like` shape (always runs; the comparison with
//! POV-Ray's render is tests/pov_crosscheck_shadow.rs): which IR shapes carry the flag
//! (unions and CSG hand it to their members, looks_like implies it), what the renderer does
//! with it (shadow rays toward the lights pass; glowing surfaces are still blocked), what
//! `info` says and what the Mitsuba writer notes.

use spektral::ir::{Scene, ShapeKind};
use spektral::render::{self, RenderOptions};
use std::path::PathBuf;

fn write(text: &str, name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("spektral-pov-noshadow-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

fn load(text: &str, name: &str) -> Scene {
    spektral::load_scene(&write(text, name), &[]).unwrap_or_else(|e| panic!("{e}"))
}

const HEAD: &str = "camera { location <0, 3, -6> look_at <0, 0.5, 0> angle 60 }\n\
                    light_source { <0, 10, 0> color rgb 1 parallel point_at <0, 0, 0> }\n";

fn flags(s: &Scene) -> Vec<bool> {
    s.shapes.iter().map(|sh| sh.no_shadow).collect()
}

#[test]
fn unions_csg_and_looks_like_hand_the_flag_to_their_shapes() {
    let s = load(
        &format!(
            "{HEAD}sphere {{ 0, 1 pigment {{ rgb 1 }} no_shadow }}\n\
             sphere {{ 0, 1 pigment {{ rgb 1 }} }}\n\
             union {{ sphere {{ 0, 1 }} box {{ -1, 1 }} pigment {{ rgb 1 }} no_shadow }}\n\
             difference {{ box {{ -1, 1 }} sphere {{ 0, 1.2 }} pigment {{ rgb 1 }} no_shadow }}\n"
        ),
        "flags.pov",
    );
    let f = flags(&s);
    assert_eq!(f[..4], [true, false, true, true], "{f:?}");
    assert!(
        f.len() > 4 && f[4..].iter().all(|&x| x),
        "the CSG's pieces: {f:?}"
    );
    assert!(
        s.shapes[4..]
            .iter()
            .all(|sh| matches!(sh.kind, ShapeKind::Csg(_)))
    );

    // looks_like: the shape at the light's final location, turned by the transforms
    // written after looks_like only (as POV-Ray places it), with no_shadow implied.
    let s = load(
        &format!(
            "{HEAD}light_source {{ <1, 0, 0> color rgb 1\n\
               looks_like {{ sphere {{ <0, 0.5, 0>, 0.2 pigment {{ rgb 1 }} finish {{ emission 1 }} }} }}\n\
               rotate z*90 }}\n\
             light_source {{ <1, 0, 0> color rgb 1 rotate z*90\n\
               looks_like {{ sphere {{ <0, 0.5, 0>, 0.2 pigment {{ rgb 1 }} finish {{ emission 1 }} }} }} }}\n"
        ),
        "looks_like.pov",
    );
    assert_eq!(flags(&s), [true, true]);
    // IR space is POV's with z negated.
    let centres: Vec<[f64; 3]> = s
        .shapes
        .iter()
        .map(|sh| {
            let c = sh.to_world.w_axis;
            [c.x, c.y, c.z].map(|v| (v * 1e9).round() / 1e9)
        })
        .collect();
    // Rotated after looks_like: light and offset both turn, <0,1,0> + <-0.5,0,0>.
    assert_eq!(centres[0], [-0.5, 1.0, 0.0], "{centres:?}");
    // Rotated before: the light moves to <0,1,0>, the offset stays <0,0.5,0>.
    assert_eq!(centres[1], [0.0, 1.5, 0.0], "{centres:?}");
}

/// The floor's mean luminance in the middle of the image (below the sphere, where its
/// shadow falls under a light straight above) and near the bottom edge (open floor).
fn under_and_open(path: &std::path::Path) -> (f64, f64) {
    let (w, h) = (48u32, 36u32);
    let defines = [
        ("width".to_string(), w.to_string()),
        ("height".to_string(), h.to_string()),
    ];
    let scene = spektral::load_scene(path, &defines).unwrap_or_else(|e| panic!("{e}"));
    let world = render::bind(&scene).unwrap_or_else(|e| panic!("{e}"));
    let r = render::render(
        &world,
        &RenderOptions {
            spp: 16,
            seed: 3,
            batches: 2,
            progress: false,
        },
    );
    let (_, mean) = r.image.develop(spektral::ir::PixelFormat::Rgb);
    let lum = |x: u32, y: u32| {
        let p = &mean[(y * w + x) as usize];
        0.2126 * p[0] as f64 + 0.7152 * p[1] as f64 + 0.0722 * p[2] as f64
    };
    let mean_of = |xs: std::ops::Range<u32>, ys: std::ops::Range<u32>| {
        let n = (xs.len() * ys.len()) as f64;
        let mut s = 0.0;
        for y in ys {
            for x in xs.clone() {
                s += lum(x, y);
            }
        }
        s / n
    };
    (mean_of(20..28, 19..23), mean_of(4..44, 33..36))
}

/// A small sphere floats high above the floor, lit from straight above: the floor beneath
/// it is as bright as the open floor with no_shadow (a point, a parallel and a spot light),
/// and dark without it. A glowing panel above (an area emitter, which POV-Ray's radiosity
/// rays find past no_shadow objects) is still blocked.
#[test]
fn shadow_rays_toward_lights_pass_no_shadow_shapes() {
    let floor = "plane { y, 0 pigment { rgb 0.8 } finish { diffuse 1 ambient 0 } }\n";
    let camera = "camera { location <0, 3, -6> look_at <0, 0.4, 0> angle 50 }\n";
    let lights = [
        "light_source { <0, 10, 0> color rgb 1 parallel point_at <0, 0, 0> }",
        "light_source { <0, 40, 0> color rgb 1 }",
        "light_source { <0, 40, 0> color rgb 1 spotlight point_at <0, 0, 0> radius 20 falloff 30 }",
    ];
    for (k, light) in lights.iter().enumerate() {
        for no_shadow in [true, false] {
            let flag = if no_shadow { "no_shadow" } else { "" };
            let scene = format!(
                "{camera}{light}\n{floor}\
                 box {{ <-1.2, 2.5, -1.2>, <1.2, 2.6, 1.2> pigment {{ rgb 0.5 }} finish {{ ambient 0 }} {flag} }}\n"
            );
            let (under, open) =
                under_and_open(&write(&scene, &format!("light{k}_{no_shadow}.pov")));
            let ratio = under / open;
            eprintln!("light {k}, no_shadow {no_shadow}: under {under:.4}, open {open:.4}");
            if no_shadow {
                // A spot light's cone and a point light's distance vary a little over the
                // floor; the bounce off the slab adds a little.
                assert!((0.85..1.2).contains(&ratio), "light {k}: {ratio:.3}");
            } else {
                assert!(ratio < 0.3, "light {k} control: {ratio:.3}");
            }
        }
    }
    // A glowing slab high above, a no_shadow slab between it and the floor: the glow is an
    // area emitter and stays blocked.
    let glow =
        "box { <-3, 6, -3>, <3, 6.1, 3> pigment { rgb 1 } finish { emission 3 diffuse 0 } }\n";
    let mut under = [0.0; 2];
    for (i, flag) in ["no_shadow", ""].iter().enumerate() {
        let scene = format!(
            "{camera}{glow}{floor}\
             box {{ <-1.5, 2.5, -1.5>, <1.5, 2.6, 1.5> pigment {{ rgb 0.5 }} finish {{ ambient 0 }} {flag} }}\n"
        );
        under[i] = under_and_open(&write(&scene, &format!("glow{i}.pov"))).0;
    }
    eprintln!(
        "glow under a slab: with no_shadow {:.4}, without {:.4}",
        under[0], under[1]
    );
    let rel = (under[0] - under[1]).abs() / under[1].max(1e-9);
    assert!(
        rel < 0.15,
        "a glowing surface is blocked by a no_shadow shape as by any other: {under:?}"
    );
}

#[test]
fn info_shows_the_flag_and_the_mitsuba_writer_notes_it() {
    let path = write(
        &format!(
            "{HEAD}plane {{ y, 0 pigment {{ rgb 0.8 }} }}\n\
             sphere {{ <0, 1, 0>, 0.5 pigment {{ rgb 1 }} no_shadow }}\n"
        ),
        "info.pov",
    );
    let scene = load(&std::fs::read_to_string(&path).unwrap(), "info.pov");
    let world = render::bind(&scene).unwrap();
    let info = spektral::info::describe(&scene, &world);
    assert!(
        info.lines()
            .any(|l| l.starts_with("no_shadow   1 shape(s): shadow rays")),
        "{info}"
    );
    let out = path.with_extension("xml");
    let emitted = spektral::format::mitsuba::to_mitsuba_xml(&scene, &out).unwrap();
    let note = emitted
        .notes
        .iter()
        .find(|n| n.contains("no_shadow"))
        .unwrap_or_else(|| panic!("no note about no_shadow: {:?}", emitted.notes));
    assert!(note.contains("info.pov:4:1"), "the note is located: {note}");
    // The POV writer keeps it.
    let pov = spektral::format::pov::to_pov(&scene, &path.with_file_name("back.pov")).unwrap();
    let text = pov.sdl.clone();
    assert_eq!(text.matches("no_shadow").count(), 1, "{text}");
    let again = load(&text, "back.pov");
    assert_eq!(flags(&again), flags(&scene));
}
