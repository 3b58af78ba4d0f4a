//! spektral against golden images that Mitsuba 3 (`scalar_spectral`) rendered from the same
//! files (reference/render.py made them; reference/manifest.json says how). The judging
//! lives in `spektral::reference` (also behind `spektral compare --references`).

mod common;
use common::*;
use spektral::film::stats;
use spektral::reference::{self, Manifest, NOT_COMPARED};
use std::path::Path;

fn manifest() -> Manifest {
    reference::load_manifest(Path::new("reference")).unwrap_or_else(|e| panic!("{e}"))
}

fn scene<'a>(m: &'a Manifest, name: &str) -> &'a reference::ReferenceScene {
    m.scenes
        .iter()
        .find(|s| s.name == name)
        .unwrap_or_else(|| panic!("no reference scene {name}"))
}

/// On failure, the images and the error map go to target/reference-failures.
fn judge_or_dump(m: &Manifest, s: &reference::ReferenceScene, spp: u32) -> reference::Verdict {
    let v = reference::judge(m, s, spp, 17, 1.0).unwrap_or_else(|e| panic!("{e}"));
    eprintln!("{}", v.summary());
    if !v.passed() {
        for line in v.worst(8) {
            eprintln!("  {line}");
        }
        let dir = Path::new("target/reference-failures");
        if reference::write_images(&v, dir).is_ok() {
            eprintln!(
                "  wrote spektral, Mitsuba and error images to {}",
                dir.display()
            );
        }
    }
    v
}

/// Every golden scene: spektral's render, in the film's own channels, passes the
/// per-value test and the image-mean test against Mitsuba's reference.
#[test]
fn every_golden_scene_matches_mitsuba() {
    let m = manifest();
    assert!(
        m.scenes.len() >= 12,
        "the golden set has {} scenes",
        m.scenes.len()
    );
    let mut failures = Vec::new();
    for s in &m.scenes {
        if let Some((_, why)) = NOT_COMPARED.iter().find(|(n, _)| *n == s.name) {
            eprintln!("{}: not compared with Mitsuba ({why})", s.name);
            continue;
        }
        if METERS.contains(&s.name.as_str()) {
            // 256 spp in 32 batches is 8 samples per value and batch: too few for the
            // per-value test's normal tails on a meter's skewed samples.
            eprintln!(
                "{}: judged at 262144 spp by meters_match_mitsuba_and_a_three_percent_error_fails",
                s.name
            );
            continue;
        }
        if !judge_or_dump(&m, s, reference::default_spp(s)).passed() {
            failures.push(s.name.clone());
        }
    }
    assert!(
        failures.is_empty(),
        "scenes that do not match Mitsuba: {failures:?}"
    );
}

#[test]
fn cornell_box_matches_mitsuba_within_one_percent() {
    let m = manifest();
    let v = judge_or_dump(&m, scene(&m, "cornell-box"), 256);
    assert!(v.passed());
    for t in &v.means {
        assert!(
            (t.mean_a / t.mean_b - 1.0).abs() < 0.01,
            "{} vs {}",
            t.mean_a,
            t.mean_b
        );
    }
}

/// The test of the test: the same renders 2% brighter must fail.
#[test]
fn two_percent_brighter_fails() {
    let m = manifest();
    for name in ["cornell-box", "diffuse-rgb-spheres", "films-xyz"] {
        let v = reference::judge(&m, scene(&m, name), 128, 17, 1.02).unwrap();
        eprintln!("×1.02 {}", v.summary());
        assert!(
            !v.passed(),
            "{name}: a 2% brighter image passed the reference test"
        );
        assert!(
            v.means.iter().all(|t| !t.passed),
            "{name}: each channel's image mean should catch a 2% error"
        );
    }
}

/// A changed scene file makes its reference stale, and the error says how to regenerate.
#[test]
fn stale_reference_is_reported() {
    let m = manifest();
    let mut s = scene(&m, "point-light").clone();
    s.scene_sha256 = "0".repeat(64);
    let e = m.check_fresh(&s).unwrap_err();
    assert!(
        e.contains("stale") && e.contains("reference/render.py --only point-light"),
        "{e}"
    );
}

/// At equal spp (64), spektral's relMSE against Mitsuba's 4096-spp image is within 1.5× of
/// Mitsuba's own 64-spp relMSE (its noise is of the same order or lower).
#[test]
fn cornell_box_noise_is_within_one_and_a_half_of_mitsubas() {
    let manifest_json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string("reference/manifest.json").unwrap()).unwrap();
    let mitsuba_relmse = manifest_json["scenes"]["cornell-box"]["relmse_64spp_vs_hi"]
        .as_f64()
        .unwrap();
    let rgb = ["R", "G", "B"].map(String::from);
    let (_, _, hi) =
        reference::read_channels(Path::new("reference/cornell-box/hi.exr"), &rgb).unwrap();
    let scene = spektral::load_scene(Path::new("scenes/cornell-box.xml"), &[]).unwrap();
    let world = spektral::render::bind(&scene).unwrap();
    // Several independent 64-spp renders, so that one lucky or unlucky seed decides nothing.
    let mut ratios = Vec::new();
    for seed in 0..3 {
        let r = spektral::render::render(
            &world,
            &spektral::render::RenderOptions {
                spp: 64,
                seed: 100 + seed,
                batches: 1,
                progress: false,
            },
        );
        let (ours, _) = rgb_planes(&r.image);
        ratios.push(stats::relmse(&ours, &hi) / mitsuba_relmse);
    }
    eprintln!("relMSE at 64 spp, spektral / Mitsuba: {ratios:?}");
    let mean_ratio = ratios.iter().sum::<f64>() / ratios.len() as f64;
    assert!(
        mean_ratio < 1.5,
        "spektral's relMSE is {mean_ratio:.3}× Mitsuba's"
    );
}

/// The golden scenes of the measuring sensors (a value or four, not an image).
const METERS: [&str; 4] = [
    "sensor-radiancemeter",
    "sensor-irradiancemeter",
    "sensor-distant",
    "sensor-distant-sphere",
];

/// The measuring sensors record one value (one pixel, or the 2×2 quarters of an irradiance
/// meter's shape): each is judged at 262144 spp in 32 independent batches against Mitsuba's
/// 262144, the tolerance from their spread and the reference's variance (design.md §5), and
/// the same value 3% brighter must fail, so the test can see an error of that size (its
/// image mean's standard error is at most 0.3%).
#[test]
fn meters_match_mitsuba_and_a_three_percent_error_fails() {
    const SPP: u32 = 262_144;
    let m = manifest();
    for name in METERS {
        let s = scene(&m, name);
        let v = judge_or_dump(&m, s, SPP);
        assert!(v.passed(), "{name} does not match Mitsuba");
        let biased = reference::judge(&m, s, SPP, 17, 1.03).unwrap();
        eprintln!("×1.03 {}", biased.summary());
        assert!(
            biased.means.iter().all(|t| !t.passed),
            "{name}: a 3% brighter value passed the image-mean test"
        );
    }
}

/// `batch` lays its sensors out side by side in file order: the image passes against
/// Mitsuba's, and its three 32-pixel column blocks differ (each block is its own view).
#[test]
fn batch_lays_out_its_sensors_as_mitsuba() {
    let m = manifest();
    let v = judge_or_dump(&m, scene(&m, "sensor-batch"), 128);
    assert!(v.passed());
    let nc = v.channels.len();
    let block_mean = |k: usize| {
        let mut sum = 0.0;
        for y in 0..v.height as usize {
            for x in 32 * k..32 * (k + 1) {
                sum += v.ours[(y * v.width as usize + x) * nc];
            }
        }
        sum / (32.0 * v.height as f64)
    };
    let means = [block_mean(0), block_mean(1), block_mean(2)];
    eprintln!("block means (R): {means:?}");
    assert!((means[0] - means[1]).abs() > 0.01 && (means[1] - means[2]).abs() > 0.01);
}

/// Mitsuba's `depth` integrator: distances as a uniform spectrum, alpha 0 on a miss, pass
/// against Mitsuba's image; 2% farther fails.
#[test]
fn depth_integrator_matches_mitsuba() {
    let m = manifest();
    let s = scene(&m, "integrator-depth");
    assert!(judge_or_dump(&m, s, 128).passed());
    let v = reference::judge(&m, s, 128, 17, 1.02).unwrap();
    eprintln!("×1.02 {}", v.summary());
    assert!(!v.passed(), "a 2% farther depth image passed");
}

/// Mitsuba's `directionalarea` emits only along its normal, which no camera path meets:
/// under `path` the image is Mitsuba's (that light absent). The same scene with an ordinary
/// `area` emitter in its place comes out much brighter, so the judged scene would show the
/// light if it leaked in.
#[test]
fn directional_area_lights_no_camera_path_as_in_mitsuba() {
    let m = manifest();
    let s = scene(&m, "emitter-directionalarea");
    assert!(judge_or_dump(&m, s, 128).passed());
    let path = m.root.join(&s.scene_file);
    let text = std::fs::read_to_string(&path).unwrap();
    let lit = text.replace("type=\"directionalarea\"", "type=\"area\"");
    let scene = spektral::format::mitsuba::load_str(&lit, &path, &[]).unwrap();
    let world = spektral::render::bind(&scene).unwrap();
    let r = spektral::render::render(
        &world,
        &spektral::render::RenderOptions {
            spp: 64,
            seed: 3,
            batches: 1,
            progress: false,
        },
    );
    let (ours, _) = rgb_planes(&r.image);
    let lit_mean = ours.iter().sum::<f64>() / ours.len() as f64;
    let mitsuba_mean = s.image_mean.iter().sum::<f64>() / s.image_mean.len() as f64;
    eprintln!("with an area emitter in its place: {lit_mean} vs Mitsuba's {mitsuba_mean}");
    assert!(lit_mean > 1.2 * mitsuba_mean);
}
