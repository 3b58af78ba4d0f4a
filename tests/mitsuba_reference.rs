//! spektral against golden images that Mitsuba 3 (`scalar_spectral`) rendered from the same
//! files (reference/render.py made them; reference/manifest.json says how).

mod common;
use common::*;
use serde_json::Value;
use sha2::{Digest, Sha256};
use spektral::film::io::read_exr;
use spektral::film::stats;
use std::path::Path;

fn manifest() -> Value {
    let text = std::fs::read_to_string("reference/manifest.json")
        .expect("reference/manifest.json is missing");
    serde_json::from_str(&text).expect("reference/manifest.json is not JSON")
}

fn sha256_hex(path: &str) -> String {
    let bytes = std::fs::read(path).unwrap_or_else(|e| panic!("{path}: {e}"));
    Sha256::digest(&bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

/// Interleaved RGB of an EXR as f64.
fn rgb_of(path: &str) -> (u32, u32, Vec<f64>) {
    let img = read_exr(Path::new(path)).unwrap_or_else(|e| panic!("{e}"));
    let [r, g, b] = img.rgb().unwrap_or_else(|e| panic!("{path}: {e}"));
    let v = (0..r.len())
        .flat_map(|i| [r[i] as f64, g[i] as f64, b[i] as f64])
        .collect();
    (img.width, img.height, v)
}

/// The reference must have been made from the scene file as it is now.
fn check_fresh(m: &Value, name: &str) {
    let entry = &m["scenes"][name];
    let file = entry["scene_file"].as_str().unwrap();
    let want = entry["scene_sha256"].as_str().unwrap();
    assert_eq!(
        sha256_hex(file),
        want,
        "reference for {name} is stale: {file} changed since Mitsuba rendered it. Regenerate with `python3 reference/render.py` (see reference/README.md)"
    );
    for (f, hash) in entry["files"].as_object().unwrap() {
        assert_eq!(
            &sha256_hex(f),
            hash.as_str().unwrap(),
            "{f} does not match reference/manifest.json: regenerate the references"
        );
    }
}

/// Writes ours, the reference and an error map under target/ when a comparison fails.
fn dump_on_failure(name: &str, w: u32, h: u32, ours: &[f64], reference: &[f64], var: &[f64]) {
    let dir = Path::new("target/reference-failures").join(name);
    let _ = std::fs::create_dir_all(&dir);
    let to_px = |v: &[f64]| {
        v.chunks(3)
            .map(|c| [c[0] as f32, c[1] as f32, c[2] as f32])
            .collect::<Vec<_>>()
    };
    let _ = spektral::film::io::write_png(&dir.join("ours.png"), w, h, &to_px(ours));
    let _ = spektral::film::io::write_png(&dir.join("reference.png"), w, h, &to_px(reference));
    let err: Vec<[f32; 3]> = (0..ours.len() / 3)
        .map(|p| {
            let z = (0..3)
                .map(|c| (ours[3 * p + c] - reference[3 * p + c]) / var[3 * p + c].sqrt().max(1e-9))
                .sum::<f64>()
                / 3.0;
            // Blue: ours darker, red: ours brighter; full at 5 sigma.
            let t = (z / 5.0).clamp(-1.0, 1.0) as f32;
            if t > 0.0 {
                [t, 0.0, 0.0]
            } else {
                [0.0, 0.0, -t]
            }
        })
        .collect();
    let _ = spektral::film::io::write_png(&dir.join("error.png"), w, h, &err);
    eprintln!("wrote ours, reference and error map to {}", dir.display());
}

struct Judgement {
    value: stats::ValueTestReport,
    means: [stats::MeanTestReport; 3],
}

/// Per-value test and image-mean test of `ours` (scaled by `scale`, for the test of the test)
/// against Mitsuba's mean.exr / var.exr.
fn judge(name: &str, spp: u32, scale: f64) -> Judgement {
    let m = manifest();
    check_fresh(&m, name);
    let entry = &m["scenes"][name];
    let k_ref = entry["mean"]["k"].as_u64().unwrap() as u32;
    let (w, h, reference) = rgb_of(&format!("reference/{name}/mean.exr"));
    let (_, _, ref_var) = rgb_of(&format!("reference/{name}/var.exr"));
    let scene = spektral::load_scene(Path::new(entry["scene_file"].as_str().unwrap()), &[])
        .unwrap_or_else(|e| panic!("{e}"));
    let (_, r) = render_scene(&scene, spp, 7);
    assert_eq!((r.image.width, r.image.height), (w, h));
    assert_eq!(r.stats.nonfinite, 0);
    let (mut ours, mut var) = rgb_planes(&r.image);
    for (o, v) in ours.iter_mut().zip(var.iter_mut()) {
        *o *= scale;
        *v *= scale * scale;
    }
    let value = stats::value_test(
        &ours,
        &var,
        Some(r.image.batches),
        &reference,
        &ref_var,
        Some(k_ref),
    );
    let ours_means = image_mean_rgb(&r.image);
    let ref_means = entry["mean"]["image_mean_rgb"].as_array().unwrap();
    let ref_se = entry["mean"]["image_mean_stderr_rgb"].as_array().unwrap();
    let means = std::array::from_fn(|c| {
        stats::mean_test(
            ours_means[c].0 * scale,
            ours_means[c].1 * scale,
            ref_means[c].as_f64().unwrap(),
            ref_se[c].as_f64().unwrap(),
            4.0,
        )
    });
    if scale == 1.0 && !(value.passed && means.iter().all(|t: &stats::MeanTestReport| t.passed)) {
        dump_on_failure(
            name,
            w,
            h,
            &ours,
            &reference,
            &var.iter()
                .zip(&ref_var)
                .map(|(a, b)| a + b)
                .collect::<Vec<_>>(),
        );
    }
    eprintln!(
        "{name} ×{scale}: value test rejected {} of {} (allowed {}); image means {:?} vs Mitsuba {:?}, {:?} SE",
        value.rejected,
        value.n,
        value.allowed,
        means.each_ref().map(|t| t.mean_a),
        means.each_ref().map(|t| t.mean_b),
        means.each_ref().map(|t| (t.sigmas * 100.0).round() / 100.0)
    );
    Judgement { value, means }
}

#[test]
fn cornell_box_matches_mitsuba() {
    let j = judge("cornell-box", 256, 1.0);
    assert!(
        j.value.passed,
        "per-value test: {} rejected, {} allowed",
        j.value.rejected, j.value.allowed
    );
    for (c, t) in j.means.iter().enumerate() {
        assert!(
            t.passed,
            "channel {c}: image mean {} vs Mitsuba {} ({:.2} SE)",
            t.mean_a, t.mean_b, t.sigmas
        );
        // The coarser bar, implied by the 4-SE test at these sample counts.
        assert!((t.mean_a / t.mean_b - 1.0).abs() < 0.01);
    }
}

/// The test of the test: the same render 2% brighter must fail.
#[test]
fn cornell_box_two_percent_brighter_fails() {
    let j = judge("cornell-box", 256, 1.02);
    assert!(
        !(j.value.passed && j.means.iter().all(|t| t.passed)),
        "a 2% brighter image passed the reference test"
    );
    assert!(
        j.means.iter().all(|t| !t.passed),
        "each channel's image mean should catch a 2% error"
    );
}

/// At equal spp (64), spektral's relMSE against Mitsuba's 4096-spp image is within 1.5× of
/// Mitsuba's own 64-spp relMSE (its noise is of the same order or lower).
#[test]
fn cornell_box_noise_is_within_one_and_a_half_of_mitsubas() {
    let m = manifest();
    check_fresh(&m, "cornell-box");
    let mitsuba_relmse = m["scenes"]["cornell-box"]["relmse_64spp_vs_hi"]
        .as_f64()
        .unwrap();
    let (_, _, hi) = rgb_of("reference/cornell-box/hi.exr");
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

/// Channel planes of an EXR, interleaved in the given channel order.
fn channels_of(path: &str, names: &[String]) -> Vec<f64> {
    let img = read_exr(Path::new(path)).unwrap_or_else(|e| panic!("{e}"));
    let planes: Vec<&[f32]> = names
        .iter()
        .map(|n| {
            img.channel(n)
                .unwrap_or_else(|| panic!("{path} has no channel {n}"))
        })
        .collect();
    let n = (img.width * img.height) as usize;
    (0..n)
        .flat_map(|i| planes.iter().map(move |p| p[i] as f64))
        .collect()
}

/// Scenes whose Mitsuba reference is known to be wrong, and what tests them instead.
const NOT_COMPARED: &[(&str, &str)] = &[(
    "furnace-sphere",
    "Mitsuba 3.9.1's sphere MIS pdf is inconsistent with its sampling (renders 2.0177 where the closed form is 2.0): covered by render_closed_form.rs",
)];

/// Every golden scene: spektral's render, in the film's own channels, passes the
/// per-value test and the image-mean test against Mitsuba's reference.
#[test]
fn every_golden_scene_matches_mitsuba() {
    let m = manifest();
    let mut failures = Vec::new();
    let scenes = m["scenes"].as_object().unwrap();
    assert!(
        scenes.len() >= 12,
        "the golden set has {} scenes",
        scenes.len()
    );
    for (name, entry) in scenes {
        if let Some((_, why)) = NOT_COMPARED.iter().find(|(n, _)| n == name) {
            eprintln!("{name}: not compared with Mitsuba ({why})");
            continue;
        }
        check_fresh(&m, name);
        let names: Vec<String> = entry["channels"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| c.as_str().unwrap().to_string())
            .collect();
        let reference = channels_of(&format!("reference/{name}/mean.exr"), &names);
        let ref_var = channels_of(&format!("reference/{name}/var.exr"), &names);
        let k_ref = entry["mean"]["k"].as_u64().unwrap() as u32;
        let scene = spektral::load_scene(Path::new(entry["scene_file"].as_str().unwrap()), &[])
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        let format = scene.sensor.film.pixel_format;
        let spp = (entry["mean"]["spp_per_subrender"].as_u64().unwrap() as u32 * 2).clamp(64, 256);
        let (_, r) = render_scene(&scene, spp, 17);
        let (our_names, ours) = r.image.develop(format);
        assert_eq!(our_names, names, "{name}: channel order");
        let (_, var) = r.image.develop_variance(format);
        let ours: Vec<f64> = ours.iter().flatten().map(|&v| v as f64).collect();
        let var: Vec<f64> = var.iter().flatten().map(|&v| v as f64).collect();
        let value = stats::value_test(
            &ours,
            &var,
            Some(r.image.batches),
            &reference,
            &ref_var,
            Some(k_ref),
        );
        let batch_means = r.image.batch_image_means(format);
        let ref_means = entry["mean"]["image_mean"].as_array().unwrap();
        let ref_se = entry["mean"]["image_mean_stderr"].as_array().unwrap();
        let mut mean_line = Vec::new();
        let mut ok = value.passed && r.stats.nonfinite == 0;
        for c in 0..names.len() {
            let (mean, se) = stats::mean_and_standard_error(
                &batch_means.iter().map(|b| b[c] as f64).collect::<Vec<_>>(),
            );
            let t = stats::mean_test(
                mean,
                se,
                ref_means[c].as_f64().unwrap(),
                ref_se[c].as_f64().unwrap(),
                4.0,
            );
            mean_line.push(format!(
                "{} {:.5} vs {:.5} ({:.1} SE)",
                names[c], t.mean_a, t.mean_b, t.sigmas
            ));
            ok &= t.passed;
        }
        eprintln!(
            "{name}: {spp} spp, rejected {} of {} (allowed {}); {}",
            value.rejected,
            value.n,
            value.allowed,
            mean_line.join(", ")
        );
        if !ok {
            // The most significant differences, to see what went wrong.
            let mut worst: Vec<(f64, usize)> = (0..ours.len())
                .map(|i| {
                    (
                        (ours[i] - reference[i]).abs() / (var[i] + ref_var[i]).sqrt(),
                        i,
                    )
                })
                .collect();
            worst.sort_by(|a, b| b.0.total_cmp(&a.0));
            for &(z, i) in worst.iter().take(8) {
                let (px, c) = (i / names.len(), i % names.len());
                eprintln!(
                    "  {} at ({}, {}): ours {:.5} ± {:.2e}, Mitsuba {:.5} ± {:.2e}, z = {z:.1}",
                    names[c],
                    px as u32 % r.image.width,
                    px as u32 / r.image.width,
                    ours[i],
                    var[i].sqrt(),
                    reference[i],
                    ref_var[i].sqrt()
                );
            }
            if names.len() >= 3 && names[..3] == ["R", "G", "B"] {
                let rgb = |v: &[f64]| {
                    v.chunks(names.len())
                        .flat_map(|c| c[..3].to_vec())
                        .collect::<Vec<_>>()
                };
                let sum_var: Vec<f64> = var.iter().zip(&ref_var).map(|(a, b)| a + b).collect();
                dump_on_failure(
                    name,
                    r.image.width,
                    r.image.height,
                    &rgb(&ours),
                    &rgb(&reference),
                    &rgb(&sum_var),
                );
            }
            failures.push(name.clone());
        }
    }
    assert!(
        failures.is_empty(),
        "scenes that do not match Mitsuba: {failures:?}"
    );
}
