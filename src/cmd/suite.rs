//! `spektral suite` (Mitsuba's own render test suite, judged as Mitsuba judges itself) and
//! `spektral bench` (throughput on a scene).

use super::set_threads;
use spektral::diag::Diagnostic;
use spektral::render::{self, RenderOptions};
use std::path::{Path, PathBuf};

pub fn cmd_suite(
    dir: &Path,
    only: Option<&str>,
    spp_factor: u32,
    exclude: &[String],
    threads: Option<usize>,
) -> Result<(), Diagnostic> {
    set_threads(threads)?;
    let exclude: Vec<&str> = exclude.iter().map(|s| s.as_str()).collect();
    let scenes = spektral::suite::discover(dir, &exclude).map_err(|e| {
        Diagnostic::new(format!("cannot read the suite at '{}': {e}", dir.display()))
    })?;
    let (mut passed, mut total) = (0, 0);
    outln!(
        "| scene | integrator | spp | rejected | allowed | result | seconds | Y mean: spektral / Mitsuba (SE) |"
    );
    outln!("|---|---|---|---|---|---|---|---|");
    for sc in scenes
        .iter()
        .filter(|s| only.is_none_or(|o| s.name.contains(o)))
    {
        total += 1;
        match spektral::suite::run(sc, spp_factor) {
            Ok(r) => {
                passed += r.passed as usize;
                outln!(
                    "| {}/{} | {} | {} | {} | {} | {} | {:.2} | {:.5} / {:.5} ({:+.1}) |",
                    sc.group,
                    sc.name,
                    sc.integrator,
                    r.spp,
                    r.rejected,
                    r.allowed,
                    if r.passed { "pass" } else { "FAIL" },
                    r.seconds,
                    r.mean_xyz[1],
                    r.reference_mean_xyz[1],
                    r.mean_sigmas[1]
                );
            }
            Err(e) => {
                let first = e.to_string().lines().next().unwrap_or("").to_string();
                outln!(
                    "| {}/{} | {} | | | | cannot render: {first} | | |",
                    sc.group,
                    sc.name,
                    sc.integrator
                );
            }
        }
    }
    outln!("{passed} of {total} scenes pass");
    if passed == total {
        Ok(())
    } else {
        Err(Diagnostic::new(format!(
            "{} of {total} suite scenes do not pass",
            total - passed
        )))
    }
}

pub fn cmd_bench(
    scene: Option<PathBuf>,
    spp: u32,
    repeat: u32,
    threads: Option<usize>,
    max_film_memory: u64,
) -> Result<(), Diagnostic> {
    set_threads(threads)?;
    let scene = match &scene {
        Some(p) => spektral::load_scene(p, &[])?,
        None => spektral::format::mitsuba::load_str(
            include_str!("../../scenes/cornell-box.xml"),
            Path::new("cornell-box.xml (built in)"),
            &[],
        )?,
    };
    spektral::check_budget(&scene, spp, 1, max_film_memory)?;
    let world = render::bind(&scene)?;
    let mut times = Vec::new();
    let mut samples = 0;
    for i in 0..repeat.max(1) {
        let r = render::render(
            &world,
            &RenderOptions {
                spp,
                seed: i as u64,
                batches: 1,
                progress: false,
            },
        );
        samples = r.stats.samples;
        times.push(r.stats.elapsed.as_secs_f64());
    }
    times.sort_by(f64::total_cmp);
    let best = times[0];
    let median = times[times.len() / 2];
    outln!(
        "{{\"spp\": {spp}, \"width\": {}, \"height\": {}, \"threads\": {}, \"best_s\": {best:.4}, \"median_s\": {median:.4}, \"samples_per_s\": {:.0}}}",
        scene.sensor.film.window().width,
        scene.sensor.film.window().height,
        rayon::current_num_threads(),
        samples as f64 / best
    );
    Ok(())
}
