//! Constructs the POV-Ray comparison audit of issue 20 found without one, against POV-Ray's
//! render: `#default { texture }`, `clock`
//! (spektral's `-D clock=0.5` against POV-Ray's `+K0.5`), mesh2 `texture_list` and a
//! light's `looks_like`. Flat-lit on black (ambient 1, diffuse 0), so the images are
//! silhouettes; masks cut at half coverage, IoU ≥ 0.98 as the other silhouettes.
//!   cargo test --test pov_crosscheck_language -- --ignored

use spektral::ir::PixelFormat;
use spektral::render::{self, RenderOptions};

#[path = "common/pov_check.rs"]
mod pov_check;
use pov_check::{iou, luminance, povray_rgb_with, tmp_dir, write_mask_png};

const SCENE: &str = r#"#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light rgb 1 }
background { color rgb 0 }
camera { location <0, 3, -10> look_at <0, 0.5, 0> right x*image_width/image_height angle 55 }
#default { texture { pigment { color rgb 1 } finish { ambient 1 diffuse 0 } } }
#for (I, 0, 9)
  sphere { <-4 + 0.8 * I, 0.5 + 1.5 * sin(I * 0.7), 0>, 0.28 }
#end
box { -0.5, 0.5 rotate y*30 translate <-3 + 6 * clock, 3.2, 1> }
mesh2 {
  vertex_vectors { 4, <1, -3, 0>, <3, -3, 0>, <1, -1.5, 0>, <3.5, -1.2, 0> }
  texture_list { 2,
    texture { pigment { rgb 1 } finish { ambient 1 diffuse 0 } }
    texture { pigment { rgb 1 } finish { ambient 1 diffuse 0 } }
  }
  face_indices { 2, <0, 1, 2>, 0, <1, 3, 2>, 1 }
}
light_source { <-2, -2.2, -1> color rgb 1 looks_like { sphere { 0, 0.5 } } }
"#;

fn mask(lum: &[f64]) -> Vec<bool> {
    let max = lum.iter().cloned().fold(0.0, f64::max);
    lum.iter().map(|&v| v > 0.5 * max).collect()
}

#[test]
#[ignore = "needs POV-Ray: apt-get install -y povray; run with cargo test --test pov_crosscheck_language -- --ignored"]
fn spline_default_clock_texture_list_and_looks_like_match_povray() {
    let (w, h) = (128u32, 96u32);
    let dir = tmp_dir("language", "silhouettes");
    let pov = dir.join("language.pov");
    std::fs::write(&pov, SCENE).unwrap();
    let theirs = povray_rgb_with(&dir, &pov, w, h, &["+A0.0", "+AM1", "+R5", "-J", "+K0.5"]);
    let defines = [
        ("width".to_string(), w.to_string()),
        ("height".to_string(), h.to_string()),
        ("clock".to_string(), "0.5".to_string()),
    ];
    let scene = spektral::load_scene(&pov, &defines).unwrap_or_else(|e| panic!("{e}"));
    let world = render::bind(&scene).unwrap_or_else(|e| panic!("{e}"));
    let r = render::render(
        &world,
        &RenderOptions {
            spp: 64,
            seed: 7,
            batches: 2,
            progress: false,
        },
    );
    let (_, mean) = r.image.develop(PixelFormat::Rgb);
    let ours: Vec<f64> = mean.iter().flatten().map(|&v| v as f64).collect();
    let (ma, mb) = (mask(&luminance(&theirs)), mask(&luminance(&ours)));
    let (v, inter, union) = iou(&ma, &mb);
    eprintln!("language: IoU {v:.4} ({inter} / {union} lit pixels)");
    // Ten spheres, the box, the mesh and the looks_like sphere (measured 1115 lit pixels,
    // IoU 0.981).
    assert!(union > 800, "only {union} lit pixels");
    if v < 0.98 {
        let p = dir.join("language-masks.png");
        write_mask_png(&p, w, h, &ma, &mb);
        panic!("IoU {v:.4} < 0.98 (masks in {})", p.display());
    }
}
