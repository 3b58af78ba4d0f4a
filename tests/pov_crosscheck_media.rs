//! Cross-checks of POV-Ray's media densities and emitting media against POV-Ray 3.7 (each
//! needs `povray` and is ignored by default; it fails, never skips, when POV-Ray is
//! missing):
//!
//! - `spherical_glow_matches_povray`: an emitting medium whose density is `spherical`
//!   (POV-Ray's default density map, black to white), alone before a black background;
//! - `density_map_matches_povray`: an absorbing and emitting medium whose density is a
//!   `gradient` with a `density_map`, before a glowing wall, and two density blocks
//!   multiplied (`spherical` with a coloured map × `planar`, placed by the object's
//!   transforms);
//! - `emitting_medium_matches_povray`: a homogeneous medium that emits and absorbs (its
//!   light dimmed by itself, ε·(1 − e^(−σL))/σ), and the `boxed` and `cylindrical`
//!   patterns as densities;
//! - `shape_patterns_as_pigments_match_povray`: `spherical`, `boxed`, `cylindrical` and
//!   `planar` as pigment patterns on a lit plane.
//!
//! POV-Ray integrates media by quadrature along each ray, and its default, `method 3`
//! (one interval, adaptive samples), is biased, not only noisy (measured: a `spherical`
//! glow whose integral is 1 renders 1.28 at the default sampling and 1.40 with `samples
//! 1`; a slab of emission 0.5 and absorption 1, two units thick, whose closed form is
//! 0.4323, renders 0.5083 even with `intervals 20 samples 10`, which method 3 keeps to one
//! interval). Methods 1 and 2 converge to the closed form (0.4338 and 0.4316), so the
//! scenes ask for `method 2 intervals 50 samples 10`. Absorption is grey where it meets a
//! coloured emission or density: spectral extinction of a saturated RGB differs from
//! POV-Ray's per channel exponential (a spectral effect, not an error). Compared per block
//! of a 6×6 grid within 4% (or 0.015 where dark): spektral's image is an unbiased estimate
//! at 64 samples a pixel, POV-Ray's is 8-bit.
//!
//!   cargo test --test pov_crosscheck_media -- --ignored

use std::path::Path;

#[path = "common/pov_check.rs"]
mod pov_check;
use pov_check::{block_means, povray_rgb, spektral_rgb, tmp_dir};

/// Renders `scene` with both and compares the block means; returns the failures and the
/// largest relative difference in blocks brighter than 0.1.
fn compare(dir: &Path, name: &str, scene: &str) -> (Vec<String>, f64) {
    let (w, h, grid) = (72u32, 54u32, 6u32);
    let pov = dir.join(format!("{name}.pov"));
    std::fs::write(&pov, scene).unwrap();
    let want = block_means(&povray_rgb(dir, &pov, w, h, 4), w, h, grid);
    let got = block_means(&spektral_rgb(&pov, w, h, 64), w, h, grid);
    let mut failures = Vec::new();
    let mut worst = 0.0f64;
    for (b, (p, s)) in want.iter().zip(&got).enumerate() {
        for c in 0..3 {
            if p[c] > 0.1 {
                worst = worst.max((s[c] - p[c]).abs() / p[c]);
            }
            if (p[c] - s[c]).abs() > (0.04 * p[c]).max(0.015) {
                failures.push(format!(
                    "{name} block {b} channel {c}: POV-Ray {:.4}, spektral {:.4}",
                    p[c], s[c]
                ));
            }
        }
    }
    eprintln!(
        "{name}: largest difference {:.1}% (blocks above 0.1)",
        100.0 * worst
    );
    (failures, worst)
}

const HEAD: &str = "global_settings { assumed_gamma 1.0 }\n\
    camera { location <0, 0, -5> look_at <0, 0, 0> angle 45 right x*4/3 }\n\
    background { color rgb 0 }\n";

/// Converged quadrature in POV-Ray (see the module's note).
const SAMPLING: &str = "method 2 intervals 50 samples 10";

/// A clear container: POV-Ray's `rgbt 1` without shading; spektral passes straight through.
const CLEAR: &str = "pigment { rgbt 1 } finish { ambient 0 diffuse 0 } hollow";

#[test]
#[ignore = "needs POV-Ray: apt-get install -y povray; run with cargo test --test pov_crosscheck_media -- --ignored"]
fn spherical_glow_matches_povray() {
    let dir = tmp_dir("media", "glow");
    let scene = format!(
        "{HEAD}sphere {{ 0, 1 {CLEAR}\n\
         interior {{ media {{ emission <0.6, 0.4, 0.2> {SAMPLING} density {{ spherical }} }} }}\n\
         scale 1.6 }}\n"
    );
    let (failures, _) = compare(&dir, "glow", &scene);
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
#[ignore = "needs POV-Ray: apt-get install -y povray; run with cargo test --test pov_crosscheck_media -- --ignored"]
fn density_map_matches_povray() {
    let dir = tmp_dir("media", "map");
    let scene = format!(
        "{HEAD}plane {{ z, 3 pigment {{ color rgb <0.5, 0.5, 0.5> }} finish {{ emission 1 diffuse 0 ambient 0 }} hollow }}\n\
         box {{ <-1, -1, -1>, <1, 1, 1> {CLEAR}\n\
         interior {{ media {{ absorption 1.2 emission 0.3 {SAMPLING}\n\
         density {{ gradient x density_map {{ [0 rgb 0.1] [0.5 rgb 0.6] [1 rgb 1] }} scale 2 translate -x }} }} }}\n\
         translate -1.1*x scale <1, 0.8, 0.5> }}\n\
         sphere {{ 0, 1 {CLEAR}\n\
         interior {{ media {{ emission 0.5 {SAMPLING}\n\
         density {{ spherical density_map {{ [0 rgb 0] [0.5 rgb <1, 0.4, 0.1>] [1 rgb <0.2, 0.6, 1>] }} }}\n\
         density {{ planar scale 0.5 }} }} }}\n\
         scale 0.9 rotate z*30 translate <1.2, 0, 0> }}\n"
    );
    let (failures, _) = compare(&dir, "map", &scene);
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
#[ignore = "needs POV-Ray: apt-get install -y povray; run with cargo test --test pov_crosscheck_media -- --ignored"]
fn emitting_medium_matches_povray() {
    let dir = tmp_dir("media", "emit");
    let scene = format!(
        "{HEAD}box {{ <-1, -1, -1>, <1, 1, 1> {CLEAR}\n\
         interior {{ media {{ emission <0.5, 0.8, 0.4> absorption 0.8 {SAMPLING} }} }}\n\
         scale 0.7 translate <-1.3, 0.6, 0> }}\n\
         box {{ <-1, -1, -1>, <1, 1, 1> {CLEAR}\n\
         interior {{ media {{ emission 0.8 {SAMPLING} density {{ boxed }} }} }}\n\
         scale 0.7 rotate y*30 translate <1.3, 0.6, 0> }}\n\
         cylinder {{ <0, -1, 0>, <0, 1, 0>, 1 {CLEAR}\n\
         interior {{ media {{ emission <1, 0.7, 0.4> absorption 0.3 {SAMPLING} density {{ cylindrical color_map {{ [0 rgb 0] [0.5 rgb 0.5] [1 rgb 1.5] }} }} }} }}\n\
         scale <0.6, 0.5, 0.6> translate <0, -0.8, 0> }}\n"
    );
    let (failures, _) = compare(&dir, "emit", &scene);
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The shape patterns as pigments, POV-Ray against spektral on a plane lit from the camera:
/// the value read back from a red → green map (g / (r + g) is (0.1 + 0.7v) / 0.9 whatever
/// the lighting) within 0.05 of POV-Ray's at 95% of pixels.
#[test]
#[ignore = "needs POV-Ray: apt-get install -y povray; run with cargo test --test pov_crosscheck_media -- --ignored"]
fn shape_patterns_as_pigments_match_povray() {
    let dir = tmp_dir("media", "pigments");
    let (w, h) = (96u32, 72u32);
    let value = |rgb: &[f64]| -> Vec<f64> {
        rgb.chunks_exact(3)
            .map(|c| ((c[1] / (c[0] + c[1]).max(1e-9)) * 0.9 - 0.1) / 0.7)
            .collect()
    };
    let mut failures = Vec::new();
    for (name, pattern) in [
        ("spherical", "spherical scale 3 translate <0.5, 0.2, 0>"),
        ("boxed", "boxed scale 2.5 rotate z*20"),
        ("cylindrical", "cylindrical scale 2 rotate z*-35"),
        (
            "planar",
            "planar scale 1.5 rotate z*30 triangle_wave frequency 2",
        ),
    ] {
        let scene = format!(
            "global_settings {{ assumed_gamma 1.0 }}\n\
             camera {{ location <0, 0, -10> look_at <0, 0, 0> angle 50 }}\n\
             light_source {{ <0, 0, -10> color rgb 1 }}\n\
             plane {{ z, 0 pigment {{ {pattern} color_map {{ [0 color rgb <0.8, 0.1, 0.1>] [1 color rgb <0.1, 0.8, 0.1>] }} }} finish {{ diffuse 0.8 }} }}\n"
        );
        let pov = dir.join(format!("{name}.pov"));
        std::fs::write(&pov, scene).unwrap();
        let a = value(&povray_rgb(&dir, &pov, w, h, 3));
        let b = value(&spektral_rgb(&pov, w, h, 16));
        let close = a
            .iter()
            .zip(&b)
            .filter(|(x, y)| (*x - *y).abs() < 0.05)
            .count() as f64
            / a.len() as f64;
        eprintln!("{name}: {close:.4} of pixels within 0.05 of POV-Ray's value");
        if close < 0.95 {
            failures.push(format!("{name}: {close:.4} of pixels within 0.05 < 0.95"));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// `convert` to Mitsuba bakes a density medium into a `heterogeneous` medium over a
/// `gridvolume` written beside the XML (Mitsuba's .vol), and says so; spektral's render of
/// the converted scene keeps the image mean of the POV scene's within 3% (the grid's
/// trilinear steps and the box's margin are all that differ). No POV-Ray needed.
#[test]
fn convert_bakes_densities_into_grid_volumes() {
    let dir = tmp_dir("media", "convert");
    let pov = dir.join("absorb.pov");
    std::fs::write(
        &pov,
        "global_settings { assumed_gamma 1.0 }\n\
         camera { location <0, 0, -5> look_at <0, 0, 0> angle 40 }\n\
         plane { z, 2 pigment { color rgb <0.8, 0.7, 0.5> } finish { emission 1 diffuse 0 ambient 0 } hollow }\n\
         sphere { 0, 1 pigment { rgbt 1 } hollow\n\
         interior { media { absorption <2, 1.5, 1> emission 0.3 density { spherical density_map { [0 rgb 0] [1 rgb 1] } } } }\n\
         scale 1.4 }\n",
    )
    .unwrap();
    let xml = dir.join("absorb.xml");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_spektral"))
        .args(["convert", "-D", "width=48", "-D", "height=36"])
        .arg(&pov)
        .arg("-o")
        .arg(&xml)
        .output()
        .unwrap();
    let log = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{log}");
    assert!(
        log.contains("gridvolume") && log.contains("KB in Mitsuba"),
        "{log}"
    );
    assert!(log.contains("no emitting media"), "{log}");
    let text = std::fs::read_to_string(&xml).unwrap();
    assert!(text.contains("type=\"heterogeneous\"") && text.contains("absorb-density-0.vol"));
    let vol = std::fs::read(dir.join("absorb-density-0.vol")).unwrap();
    assert_eq!(&vol[..4], b"VOL\x03");
    // RGB (the absorption is coloured): three channels.
    assert_eq!(u32::from_le_bytes(vol[20..24].try_into().unwrap()), 3);
    let mean = |rgb: Vec<f64>| {
        let n = rgb.len() as f64 / 3.0;
        [0, 1, 2].map(|c| rgb.iter().skip(c).step_by(3).sum::<f64>() / n)
    };
    // Without the emission (dropped in the converted scene) on both sides.
    let plain = dir.join("absorb-plain.pov");
    std::fs::write(
        &plain,
        std::fs::read_to_string(&pov)
            .unwrap()
            .replace(" emission 0.3", ""),
    )
    .unwrap();
    let a = mean(spektral_rgb(&plain, 48, 36, 64));
    let b = mean(xml_rgb(&xml, 64));
    for c in 0..3 {
        assert!(
            (a[c] - b[c]).abs() < 0.03 * a[c],
            "channel {c}: POV scene {:.4}, converted {:.4}",
            a[c],
            b[c]
        );
    }
}

/// spektral's render of a Mitsuba XML file as written (its own film), linear RGB.
fn xml_rgb(xml: &Path, spp: u32) -> Vec<f64> {
    use spektral::render::{self, RenderOptions};
    let scene = spektral::load_scene(xml, &[]).unwrap_or_else(|e| panic!("{e}"));
    let world = render::bind(&scene).unwrap_or_else(|e| panic!("{e}"));
    let r = render::render(
        &world,
        &RenderOptions {
            spp,
            seed: 7,
            batches: 2,
            progress: false,
        },
    );
    let (_, mean) = r.image.develop(spektral::ir::PixelFormat::Rgb);
    mean.iter().flatten().map(|&v| v as f64).collect()
}
