//! Does adaptive sampling in wavelength pay (issue 19), against uniform sampling and against
//! adaptive sampling over pixels alone?
//!
//!     cargo bench --bench wavelength_adaptive                  # the scenes below
//!     cargo bench --bench wavelength_adaptive -- --seeds 8     # more seeds per mode
//!
//! For each scene (films wider than 128 px rendered at 128 px): `--seeds` renders of each
//! mode at the same samples (64 batches of 4 spp: 256 spp on average; the pilot is 8
//! batches): uniform, adaptive over pixels (`--adaptive`), adaptive in wavelength
//! (`--adaptive-wavelengths`), both. Error: relMSE of linear sRGB, from the spread of
//! independent renders of the mode (half the mean squared difference of pairs, relative to
//! the mean of all renders: no reference's noise in it); time: render only.
//! Efficiency = 1 / (relMSE · seconds), reported relative to uniform. Writes
//! benches/wavelength_adaptive/results.md.

use spektral::ir::PixelFormat;
use spektral::render::adaptive::Budget;
use spektral::render::{self, RenderOptions, RenderResult, World};
use std::fmt::Write as _;
use std::path::Path;

const SCENES: [&str; 8] = [
    "scenes/dispersion-prism.xml",
    "scenes/fluorescence.xml",
    "scenes/metamer-pair.xml",
    "scenes/cornell-box.xml",
    "scenes/golden/diffuse-spectrum.xml",
    "scenes/golden/blackbody-light.xml",
    "scenes/golden/specfilm.xml",
    "benches/wavelength_adaptive/sodium-lamp.xml",
];

const MODES: [(&str, bool, bool); 4] = [
    ("uniform", false, false),
    ("pixels", true, false),
    ("wavelengths", false, true),
    ("both", true, true),
];

fn rgb(r: &RenderResult) -> Vec<f64> {
    r.image
        .develop(PixelFormat::Rgb)
        .1
        .iter()
        .flatten()
        .map(|&v| v as f64)
        .collect()
}

fn render_mode(world: &World, seed: u64, adaptive: bool, wavelengths: bool) -> RenderResult {
    let budget = Budget {
        batch_spp: 4,
        max_batches: 64,
        min_batches: Budget::MIN_BATCHES,
        deadline: None,
        target: None,
        adaptive,
        adaptive_wavelengths: wavelengths,
    };
    let uniform = !adaptive && !wavelengths;
    render::render_to(
        world,
        &RenderOptions {
            spp: 256,
            seed,
            batches: 64,
            progress: false,
        },
        (!uniform).then_some(&budget),
    )
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let seeds: u64 = args
        .iter()
        .position(|a| a == "--seeds")
        .and_then(|i| args.get(i + 1))
        .and_then(|s| s.parse().ok())
        .unwrap_or(4)
        .max(2);
    let repo = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut md = String::new();
    let _ = writeln!(
        md,
        "# Adaptive in wavelength (benches/wavelength_adaptive.rs)\n\n\
         256 spp per pixel on average (64 batches of 4, an 8-batch pilot), {seeds} seeds per \
         mode; relMSE of linear sRGB from the spread of the mode's independent renders; \
         efficiency = 1/(relMSE·time) relative to uniform (> 1: better). Times on a shared \
         2-core machine.\n\n\
         | scene | uniform relMSE | pixels | wavelengths | both | efficiency: pixels | wavelengths | both |\n\
         |---|---|---|---|---|---|---|---|"
    );
    for scene_file in SCENES {
        let path = repo.join(scene_file);
        let mut scene = spektral::load_scene(&path, &[]).unwrap_or_else(|e| panic!("{e}"));
        let film = &mut scene.sensor.film;
        if film.width > 128 {
            film.height = (film.height * 128 / film.width).max(1);
            film.width = 128;
            film.crop = None;
        }
        let world = render::bind(&scene).unwrap_or_else(|e| panic!("{e}"));
        let mut images: Vec<Vec<Vec<f64>>> = vec![Vec::new(); MODES.len()];
        let mut seconds = [0.0f64; 4];
        for (m, &(_, adaptive, wavelengths)) in MODES.iter().enumerate() {
            for seed in 0..seeds {
                let r = render_mode(&world, seed, adaptive, wavelengths);
                images[m].push(rgb(&r));
                seconds[m] += r.stats.elapsed.as_secs_f64() / seeds as f64;
            }
        }
        let all: Vec<&Vec<f64>> = images.iter().flatten().collect();
        let mean: Vec<f64> = (0..all[0].len())
            .map(|i| all.iter().map(|x| x[i]).sum::<f64>() / all.len() as f64)
            .collect();
        let mut errors = [0.0f64; 4];
        for (m, renders) in images.iter().enumerate() {
            let mut pairs = 0.0;
            for i in 0..renders.len() {
                for j in i + 1..renders.len() {
                    errors[m] += renders[i]
                        .iter()
                        .zip(&renders[j])
                        .zip(&mean)
                        .map(|((x, y), b)| 0.5 * (x - y).powi(2) / (b * b + 0.01))
                        .sum::<f64>()
                        / mean.len().max(1) as f64;
                    pairs += 1.0;
                }
            }
            errors[m] /= pairs;
        }
        let eff: Vec<f64> = (0..4)
            .map(|m| (errors[0] * seconds[0]) / (errors[m] * seconds[m]))
            .collect();
        let name = scene_file.rsplit('/').next().unwrap_or(scene_file);
        eprintln!(
            "{name:28} relMSE {:.3e} {:.3e} {:.3e} {:.3e}  s {:.2} {:.2} {:.2} {:.2}  efficiency {:.2} {:.2} {:.2}",
            errors[0],
            errors[1],
            errors[2],
            errors[3],
            seconds[0],
            seconds[1],
            seconds[2],
            seconds[3],
            eff[1],
            eff[2],
            eff[3]
        );
        let _ = writeln!(
            md,
            "| {name} | {:.3e} | {:.3e} | {:.3e} | {:.3e} | {:.2} | {:.2} | {:.2} |",
            errors[0], errors[1], errors[2], errors[3], eff[1], eff[2], eff[3]
        );
    }
    let out = repo.join("benches/wavelength_adaptive/results.md");
    if let Err(e) = std::fs::write(&out, md) {
        eprintln!("cannot write {}: {e}", out.display());
    }
}
