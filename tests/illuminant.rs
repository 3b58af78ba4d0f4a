//! `--illuminant`: every emitter re-lit with a named CIE illuminant at its own luminance;
//! a metameric pair (scenes/metamer-pair.xml) rendered under D65, A and FL11.

mod common;
use spektral::ir::PixelFormat;
use spektral::render::{self, BindOptions, RenderOptions};
use spektral::spectral::colorimetry::{ciede2000, xyz_to_lab};
use std::path::Path;

fn render_xyz(illuminant: Option<&'static str>, spp: u32) -> (u32, Vec<Vec<f32>>) {
    let scene = spektral::load_scene(Path::new("scenes/metamer-pair.xml"), &[]).unwrap();
    let world = render::bind_with(
        &scene,
        &BindOptions {
            illuminant,
            ..Default::default()
        },
    )
    .unwrap();
    let r = render::render(
        &world,
        &RenderOptions {
            spp,
            seed: 3,
            batches: 8,
            progress: false,
        },
    );
    (r.image.width, r.image.develop(PixelFormat::Xyz).1)
}

/// Mean XYZ of a 7×7 window around pixel (cx, cy).
fn patch(w: u32, rows: &[Vec<f32>], cx: i32, cy: i32) -> [f64; 3] {
    let mut s = [0.0; 3];
    let mut n = 0.0;
    for y in cy - 3..=cy + 3 {
        for x in cx - 3..=cx + 3 {
            let r = &rows[(y as u32 * w + x as u32) as usize];
            for c in 0..3 {
                s[c] += r[c] as f64;
            }
            n += 1.0;
        }
    }
    s.map(|v| v / n)
}

#[test]
fn metameric_pair_under_three_illuminants() {
    let mut de = Vec::new();
    let mut white_y = Vec::new();
    for ill in ["D65", "A", "FL11"] {
        let (w, rows) = render_xyz(Some(ill), 1024);
        let (a, b, white) = (
            patch(w, &rows, 6, 8),
            patch(w, &rows, 24, 8),
            patch(w, &rows, 42, 8),
        );
        let e = ciede2000(xyz_to_lab(a, white), xyz_to_lab(b, white));
        eprintln!("under {ill}: ΔE2000 = {e:.3} (white Y {:.4})", white[1]);
        de.push(e);
        white_y.push(white[1]);
    }
    // Re-lit at the same luminance: the white patch is as bright under each illuminant.
    for y in &white_y {
        assert!((y / white_y[0] - 1.0).abs() < 0.02, "{white_y:?}");
    }
    // They match under D65 and part under A and FL11 (colorimetry: 0.02, 3.58, 1.59).
    assert!(de[0] < 0.5, "{de:?}");
    assert!(de[1] > 2.5 && de[2] > 1.0, "{de:?}");
}

#[test]
fn unknown_illuminant_is_an_error() {
    let scene = spektral::load_scene(Path::new("scenes/metamer-pair.xml"), &[]).unwrap();
    assert!(
        render::bind_with(
            &scene,
            &BindOptions {
                illuminant: Some("no-such-light"),
                ..Default::default()
            }
        )
        .is_err()
    );
}
