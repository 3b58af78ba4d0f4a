//! Cross-checks of POV-Ray's fog and layered textures against POV-Ray 3.7 (each needs
//! `povray` and is ignored by default; it fails, never skips, when POV-Ray is missing):
//!
//! - `fogs_match_povray`: constant fog with filter and transmit, ground fog (`fog_type 2`,
//!   offset, alt, a tilted `up`), two fogs together, on self-lit surfaces and the
//!   background (the fog alone decides the image), compared block by block;
//! - `layered_textures_match_povray`: see-through top layers over lower ones.
//!
//!   cargo test --test pov_crosscheck_atmo -- --ignored

use std::path::Path;

#[path = "common/pov_check.rs"]
mod pov_check;
use pov_check::{block_means, povray_rgb, spektral_rgb, tmp_dir};

/// Renders `scene` with both and compares the means of a 6×6 grid of blocks within `tol`
/// per channel; returns the failures.
fn compare_blocks(dir: &Path, name: &str, scene: &str, tol: f64) -> Vec<String> {
    let (w, h, grid) = (72u32, 54u32, 6u32);
    let pov = dir.join(format!("{name}.pov"));
    std::fs::write(&pov, scene).unwrap();
    let want = block_means(&povray_rgb(dir, &pov, w, h, 3), w, h, grid);
    let got = block_means(&spektral_rgb(&pov, w, h, 16), w, h, grid);
    let mut failures = Vec::new();
    for (b, (p, s)) in want.iter().zip(&got).enumerate() {
        eprintln!(
            "{name} block {b}: POV-Ray {:.3} {:.3} {:.3}, spektral {:.3} {:.3} {:.3}",
            p[0], p[1], p[2], s[0], s[1], s[2]
        );
        for c in 0..3 {
            if (p[c] - s[c]).abs() > tol {
                failures.push(format!(
                    "{name} block {b} channel {c}: POV-Ray {:.4}, spektral {:.4}",
                    p[c], s[c]
                ));
            }
        }
    }
    failures
}

const SELF_LIT: &str = "finish { emission 1 diffuse 0 ambient 0 }";

/// POV-Ray's fogs, on surfaces that light themselves and the background, so the fog alone
/// makes the image: the block means agree within 0.03 per channel (the spectral upsampling
/// of saturated colours moves them by up to 0.03; POV-Ray's 8-bit steps are 0.004).
#[test]
#[ignore = "needs POV-Ray: apt-get install -y povray; run with cargo test --test pov_crosscheck_atmo -- --ignored"]
fn fogs_match_povray() {
    let dir = tmp_dir("atmo", "fog");
    let head = "global_settings { assumed_gamma 1.0 }\n";
    let scenes = [
        (
            "constant_filter_transmit",
            format!(
                "{head}camera {{ location <0, 1, -4> look_at <0, 1, 0> angle 60 }}\n\
                 background {{ color rgb <0.1, 0.2, 0.3> }}\n\
                 fog {{ distance 6 color rgbft <0.9, 0.6, 0.3, 0.4, 0.2> }}\n\
                 box {{ <-2, -1, 8>, <2, 3, 9> pigment {{ color rgb <0.2, 0.5, 0.9> }} {SELF_LIT} }}\n\
                 sphere {{ <1, 0.5, 1>, 0.7 pigment {{ color rgb 1 }} {SELF_LIT} }}\n"
            ),
        ),
        (
            "ground_two_fogs",
            format!(
                "{head}camera {{ location <0, 1.2, -4> look_at <0, 1.5, 0> angle 70 }}\n\
                 background {{ color rgb <0.05, 0.1, 0.4> }}\n\
                 fog {{ fog_type 2 fog_offset 0.5 fog_alt 0.8 distance 3 color rgb <0.7, 0.6, 0.5> }}\n\
                 fog {{ fog_type 2 fog_offset 2 fog_alt 0.5 distance 8 color rgbt <0.2, 0.4, 0.3, 0.3> up <0.2, 1, 0> }}\n\
                 plane {{ y, 0 pigment {{ checker color rgb 0.8 color rgb 0.2 }} {SELF_LIT} }}\n\
                 box {{ <-3, 0, 6>, <3, 5, 6.5> pigment {{ color rgb <0.8, 0.3, 0.2> }} {SELF_LIT} }}\n"
            ),
        ),
        (
            "ground_thin_and_high",
            format!(
                "{head}camera {{ location <0, 3, -6> look_at <0, 0.5, 0> angle 60 }}\n\
                 background {{ color rgb <0.3, 0.3, 0.35> }}\n\
                 fog {{ fog_type 2 fog_offset -0.5 fog_alt 0.4 distance 1.5 color rgb <0.1, 0.3, 0.8> }}\n\
                 plane {{ y, -1 pigment {{ color rgb <0.9, 0.9, 0.2> }} {SELF_LIT} }}\n\
                 sphere {{ <0, 0.5, 0>, 1.2 pigment {{ color rgb <0.9, 0.2, 0.2> }} {SELF_LIT} }}\n"
            ),
        ),
    ];
    let mut failures = Vec::new();
    for (name, scene) in &scenes {
        failures.extend(compare_blocks(&dir, name, scene, 0.03));
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Layered textures on planes lit straight on (the pigments alone make the image): a see-through
/// pattern over another pattern written in the object, and a declared layered texture
/// over a checker; the block means agree within 0.03 per channel, so both patterns sit
/// where POV-Ray puts them and the top shows the layer beneath by its filter and transmit.
#[test]
#[ignore = "needs POV-Ray: apt-get install -y povray; run with cargo test --test pov_crosscheck_atmo -- --ignored"]
fn layered_textures_match_povray() {
    let dir = tmp_dir("atmo", "layers");
    // spektral glows a patterned pigment by its average: the planes are lit instead, by a
    // parallel light straight on (POV-Ray's diffuse 1 under it is the pigment itself).
    let head = "global_settings { assumed_gamma 1.0 }\ncamera { location <0, 0, -4> look_at 0 angle 60 }\n\
                light_source { <0, 0, -100> color rgb 1 parallel point_at <0, 0, 0> }\n";
    let lit = "finish { diffuse 1 ambient 0 }";
    let scenes = [
        (
            "object_layers",
            format!(
                "{head}plane {{ z, 0\n\
                 texture {{ pigment {{ gradient x color_map {{ [0 rgb <0.9, 0.2, 0.1>] [1 rgb <0.1, 0.3, 0.9>] }} scale 2 translate -x }} {lit} }}\n\
                 texture {{ pigment {{ gradient y color_map {{ [0 rgbf <1, 1, 0, 0.8>] [0.5 rgbf <1, 1, 0, 0.8>] [0.5 rgbt <0, 1, 0, 0.5>] [1 rgbt <0, 1, 0, 0.5>] }} scale 1.5 }} {lit} }}\n\
                 }}\n"
            ),
        ),
        (
            "declared_layers",
            format!(
                "{head}#declare Stack = texture {{ pigment {{ checker color rgb <0.8, 0.8, 0.2> color rgb <0.1, 0.1, 0.5> scale 0.7 }} {lit} }}\n\
                 texture {{ pigment {{ color rgbt <0.2, 0.9, 0.9, 0.6> }} {lit} }}\n\
                 texture {{ pigment {{ radial frequency 4 color_map {{ [0.5 rgbf <1, 0, 0, 1>] [0.5 rgb <0.9, 0.9, 0.9>] }} rotate x * 90 }} {lit} }}\n\
                 plane {{ z, 0 texture {{ Stack }} }}\n"
            ),
        ),
    ];
    let mut failures = Vec::new();
    for (name, scene) in &scenes {
        failures.extend(compare_blocks(&dir, name, scene, 0.03));
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
