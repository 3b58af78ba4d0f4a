//! Rendering to an error target, measured (issue 19): does `--target-error` /
//! `--target-error-de` stop where the error really is, and does adaptive sampling get there
//! sooner than uniform sampling?
//!
//!     cargo bench --profile dev --bench target_error                 # golden set + suite
//!     cargo bench --profile dev --bench target_error -- --quick      # 4 golden scenes
//!     cargo bench --profile dev --bench target_error -- --suite DIR  # suite checkout
//!     cargo bench --profile dev --bench target_error -- --scenes a,b # these golden scenes
//!     ... -- --repeats 3    # each mode 3 times in turn, the median CPU time kept
//!
//! For every golden scene (scenes/golden, references in reference/: 32 Mitsuba renders of
//! 64 spp, 2048 spp in all) and each target — relMSE 0.01 and 0.004 (design §5, on the
//! film's channels) and RMS CIEDE2000 2 (display sRGB, clipped, 0 EV) — it renders with
//! uniform and with adaptive batches of 4 spp until the estimate says the target is met,
//! then measures the error against the reference:
//! - relMSE: mean(((a − b)² − var_b) / (max(b² − var_b, 0) + 0.01)), the reference's own
//!   variance taken out of the difference and of the limit's square;
//! - RMS ΔE2000: √(mean ΔE(a, b)²), the reference's noise left in (luminance films are
//!   left out).
//!
//! On the suite (default ../shared/mitsuba-suite) it measures time and samples to the
//! perceptual target (RMS ΔE2000 2), uniform against adaptive (the suite's references are Mitsuba's own;
//! measured ΔE against them is reported too). Writes benches/target_error/results.md.

use spektral::ir::PixelFormat;
use spektral::reference::{self, NOT_COMPARED};
use spektral::render::adaptive::{Budget, Metric, Outcome, Stop, Target};
use spektral::render::{self, RenderOptions, World};
use spektral::spectral::color::xyz_to_linear_srgb;
use spektral::spectral::colorimetry::{ciede2000, linear_srgb_to_lab};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The default targets (`--targets rel:0.01,de:2` chooses others).
const TARGETS: [(Metric, f64); 3] = [
    (Metric::RelMse, 0.01),
    (Metric::RelMse, 0.004),
    (Metric::DeltaE2000, 2.0),
];

/// `rel:E` (relMSE) or `de:E` (RMS ΔE2000), comma-separated.
fn parse_targets(list: &str) -> Vec<(Metric, f64)> {
    list.split(',')
        .map(|t| {
            let (m, v) = t
                .split_once(':')
                .unwrap_or_else(|| panic!("target {t}: rel:E or de:E"));
            let metric = match m {
                "rel" => Metric::RelMse,
                "de" => Metric::DeltaE2000,
                _ => panic!("target {t}: rel:E or de:E"),
            };
            (
                metric,
                v.parse().unwrap_or_else(|_| panic!("target {t}: a number")),
            )
        })
        .collect()
}

/// Which halves of adaptivity the adaptive runs use.
#[derive(Clone, Copy)]
struct Halves {
    pixels: bool,
    wavelengths: bool,
}

struct Run {
    seconds: f64,
    /// CPU seconds of the process (all threads) over the render: on a shared machine the
    /// steadier measure of time, wall time counting other jobs' turns.
    cpu: f64,
    spp: f64,
    outcome: Outcome,
    rgb: Vec<[f64; 3]>,
    values: Vec<f64>,
}

fn run(
    world: &World,
    format: PixelFormat,
    target: Target,
    adaptive: Option<Halves>,
    seed: u64,
    seconds: Option<f64>,
) -> Run {
    let budget = Budget {
        batch_spp: 4,
        max_batches: 1024,
        min_batches: Budget::MIN_BATCHES,
        deadline: seconds
            .map(|s| std::time::Instant::now() + std::time::Duration::from_secs_f64(s)),
        target: Some(target),
        adaptive: adaptive.is_some_and(|h| h.pixels),
        adaptive_wavelengths: adaptive.is_some_and(|h| h.wavelengths),
    };
    let cpu0 = process_cpu_seconds();
    let r = render::render_to(
        world,
        &RenderOptions {
            spp: 1,
            seed,
            batches: 1,
            progress: false,
        },
        Some(&budget),
    );
    let rgb = r
        .image
        .develop(PixelFormat::Rgb)
        .1
        .iter()
        .map(|p| [p[0] as f64, p[1] as f64, p[2] as f64])
        .collect();
    let values = r
        .develop(format)
        .1
        .iter()
        .flatten()
        .map(|&v| v as f64)
        .collect();
    let outcome = r.stats.budget.expect("a budget render");
    Run {
        seconds: r.stats.elapsed.as_secs_f64(),
        cpu: process_cpu_seconds() - cpu0,
        spp: outcome.mean_spp(),
        outcome,
        rgb,
        values,
    }
}

/// CPU time of this process's threads (Linux: the nanosecond run times of
/// /proc/self/task/*/schedstat; the render's worker pool outlives a render, so its threads
/// are all counted), or user + system time in 10 ms ticks from /proc/self/stat.
fn process_cpu_seconds() -> f64 {
    if let Ok(tasks) = std::fs::read_dir("/proc/self/task") {
        let ns: Option<u64> = tasks
            .map(|t| {
                let t = t.ok()?;
                let stat = std::fs::read_to_string(t.path().join("schedstat")).ok()?;
                stat.split_whitespace().next()?.parse::<u64>().ok()
            })
            .sum();
        if let Some(ns) = ns {
            return ns as f64 * 1e-9;
        }
    }
    let Ok(stat) = std::fs::read_to_string("/proc/self/stat") else {
        return f64::NAN;
    };
    // Fields after the command name in parentheses: utime and stime are the 12th and 13th.
    let rest = stat.rsplit_once(')').map_or("", |(_, r)| r);
    let f: Vec<f64> = rest
        .split_whitespace()
        .skip(11)
        .take(2)
        .filter_map(|v| v.parse().ok())
        .collect();
    f.iter().sum::<f64>() / 100.0
}

fn display(rgb: [f64; 3]) -> [f64; 3] {
    linear_srgb_to_lab(rgb.map(|v| {
        if v.is_finite() {
            v.clamp(0.0, 1.0)
        } else {
            0.0
        }
    }))
}

/// RMS ΔE2000 of `ours` against `reference`. The reference's own noise is left in (an
/// upper bound on ours): its per-channel variance lacks the RGB covariances a delta-method
/// correction would need, and at the 2 ΔE target spektral takes ≲ ¼ of its 2048 spp.
fn measured_delta_e(ours: &[[f64; 3]], reference: &[[f64; 3]]) -> f64 {
    let n = ours.len().max(1) as f64;
    let raw: f64 = ours
        .iter()
        .zip(reference)
        .map(|(a, b)| ciede2000(display(*a), display(*b)).powi(2))
        .sum();
    (raw / n).sqrt()
}

fn measured_relmse(ours: &[f64], reference: &[f64], reference_var: &[f64]) -> f64 {
    ours.iter()
        .zip(reference)
        .zip(reference_var)
        .map(|((a, b), v)| ((a - b).powi(2) - v) / ((b * b - v).max(0.0) + 0.01))
        .sum::<f64>()
        / ours.len().max(1) as f64
}

/// Linear sRGB of a reference's channels (None for luminance films).
fn reference_rgb(channels: &[String], values: &[f64]) -> Option<Vec<[f64; 3]>> {
    let nc = channels.len();
    let first = channels.first()?.as_str();
    if first == "Y" {
        return None;
    }
    Some(
        values
            .chunks(nc)
            .map(|p| {
                if first == "X" {
                    xyz_to_linear_srgb([p[0] as f32, p[1] as f32, p[2] as f32]).map(|v| v as f64)
                } else {
                    [p[0], p[1], p[2]]
                }
            })
            .collect(),
    )
}

struct Row {
    scene: String,
    metric: Metric,
    target: f64,
    uniform: (Run, f64),
    adaptive: (Run, f64),
}

fn stop_word(s: Stop) -> &'static str {
    match s {
        Stop::Target => "",
        Stop::Deadline => " (deadline)",
        Stop::MaxSamples => " (cap)",
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let quick = args.iter().any(|a| a == "--quick");
    let value_of = |flag: &str| {
        args.iter()
            .position(|a| a == flag)
            .and_then(|i| args.get(i + 1))
            .cloned()
    };
    let targets = value_of("--targets").map_or(TARGETS.to_vec(), |l| parse_targets(&l));
    // `--halves pixels`, `wavelengths` or `both` (the default).
    let halves = match value_of("--halves").as_deref() {
        None | Some("both") => Halves {
            pixels: true,
            wavelengths: true,
        },
        Some("pixels") => Halves {
            pixels: true,
            wavelengths: false,
        },
        Some("wavelengths") => Halves {
            pixels: false,
            wavelengths: true,
        },
        Some(h) => panic!("--halves {h}: pixels, wavelengths or both"),
    };
    let golden = !args.iter().any(|a| a == "--no-golden");
    // `--repeats N`: each mode rendered N times, the run of median CPU time kept.
    let repeats: usize =
        value_of("--repeats").map_or(1, |v| v.parse().expect("--repeats: a count"));
    let suite_seconds: f64 = value_of("--suite-seconds").map_or(SUITE_SECONDS, |v| {
        v.parse().expect("--suite-seconds: a number")
    });
    let suite_only: Vec<String> = value_of("--suite-scenes")
        .map(|l| l.split(',').map(String::from).collect())
        .unwrap_or_default();
    let suite_dir = args
        .iter()
        .position(|a| a == "--suite")
        .and_then(|i| args.get(i + 1))
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from("../shared/mitsuba-suite"));
    let repo = Path::new(env!("CARGO_MANIFEST_DIR"));
    let m = reference::load_manifest(&repo.join("reference")).unwrap_or_else(|e| panic!("{e}"));
    let mut rows: Vec<Row> = Vec::new();
    let mut only: Vec<String> = args
        .iter()
        .position(|a| a == "--scenes")
        .and_then(|i| args.get(i + 1))
        .map(|l| l.split(',').map(String::from).collect())
        .unwrap_or_default();
    if quick {
        only = [
            "point-light",
            "constant-env",
            "dielectric-sphere",
            "diffuse-spectrum",
        ]
        .map(String::from)
        .into();
    }
    for (k, s) in m.scenes.iter().enumerate() {
        if !golden
            || NOT_COMPARED.iter().any(|(n, _)| *n == s.name)
            || (!only.is_empty() && !only.contains(&s.name))
        {
            continue;
        }
        let scene = spektral::load_scene(&m.root.join(&s.scene_file), &[])
            .unwrap_or_else(|e| panic!("{e}"));
        let format = scene.sensor.film.pixel_format;
        let world = render::bind(&scene).unwrap_or_else(|e| panic!("{e}"));
        let (_, _, refv) = reference::read_channels(&m.root.join(&s.mean_exr), &s.channels)
            .unwrap_or_else(|e| panic!("{e}"));
        let (_, _, refvar) = reference::read_channels(&m.root.join(&s.var_exr), &s.channels)
            .unwrap_or_else(|e| panic!("{e}"));
        let ref_rgb = reference_rgb(&s.channels, &refv);
        for (t, &(metric, target)) in targets.iter().enumerate() {
            if metric == Metric::DeltaE2000 && ref_rgb.is_none() {
                continue;
            }
            let measure = |r: &Run| match metric {
                Metric::RelMse => measured_relmse(&r.values, &refv, &refvar),
                Metric::DeltaE2000 => measured_delta_e(&r.rgb, ref_rgb.as_deref().unwrap_or(&[])),
            };
            let seed = 5000 + 10 * k as u64 + t as u64;
            let first_uniform = (k + t) % 2 == 0;
            let t = Target {
                metric,
                value: target,
            };
            // Alternately first, so a change in the machine's load falls on both.
            let (u, a) = paired(repeats, first_uniform, |adaptive| {
                run(&world, format, t, adaptive.then_some(halves), seed, None)
            });
            let (mu, ma) = (measure(&u), measure(&a));
            eprintln!(
                "{:24} {} {target}: uniform {:.2} s ({:.2} CPU s) {:.0} spp work {:.3e} measured {mu:.3e}{}; adaptive {:.2} s ({:.2} CPU s) {:.0} spp work {:.3e} measured {ma:.3e}{}",
                s.name,
                metric.name(),
                u.seconds,
                u.cpu,
                u.spp,
                u.outcome.work as f64,
                stop_word(u.outcome.stop),
                a.seconds,
                a.cpu,
                a.spp,
                a.outcome.work as f64,
                stop_word(a.outcome.stop)
            );
            rows.push(Row {
                scene: s.name.clone(),
                metric,
                target,
                uniform: (u, mu),
                adaptive: (a, ma),
            });
        }
    }
    let mut md = String::new();
    let _ = writeln!(
        md,
        "# Rendering to an error target (benches/target_error.rs)\n\n\
         Golden scenes against Mitsuba's references (2048 spp); batches of 4 spp, a check every \
         eighth of the batches so far (further while the estimate is far above the target), at least 8 batches (32 spp); adaptive: a 4-batch pilot. \
         `measured/target`: the \
         error against the reference over the target (relMSE: the reference's variance taken out; ΔE: its noise left in); the render \
         stopped at the first estimate under the target. Times on a shared 2-core machine \
         (other jobs running, uniform and adaptive alternately first): wall time counts the \
         other jobs' turns, CPU time (the process's, all threads) less so; `work` (random \
         dimensions drawn, +2 a sample) does not depend on the load at all.\n"
    );
    let _ = writeln!(md, "## Does the estimate stop at the target?\n");
    let _ = writeln!(
        md,
        "| target | mode | scenes | measured ≤ 1.5× target | measured within 1.5× of the estimate | median measured/target |\n|---|---|---|---|---|---|"
    );
    for &(metric, target) in &targets {
        for (mode, pick) in [("uniform", 0), ("adaptive", 1)] {
            let sel: Vec<(&Run, f64)> = rows
                .iter()
                .filter(|r| r.metric == metric && r.target == target)
                .map(|r| {
                    let (run, m) = if pick == 0 { &r.uniform } else { &r.adaptive };
                    (run, *m)
                })
                .collect();
            if sel.is_empty() {
                continue;
            }
            let ok = sel
                .iter()
                .filter(|(r, m)| r.outcome.stop == Stop::Target && *m <= 1.5 * target)
                .count();
            let honest = sel
                .iter()
                .filter(|(r, m)| {
                    let est = r.outcome.last().map_or(f64::NAN, |c| match metric {
                        Metric::RelMse => c.relmse,
                        Metric::DeltaE2000 => c.delta_e,
                    });
                    (est / 1.5..=est * 1.5).contains(m)
                })
                .count();
            let mut ratios: Vec<f64> = sel.iter().map(|(_, m)| m / target).collect();
            ratios.sort_by(f64::total_cmp);
            let _ = writeln!(
                md,
                "| {} {target} | {mode} | {} | {ok} ({:.0}%) | {honest} ({:.0}%) | {:.2} |",
                metric.name(),
                sel.len(),
                100.0 * ok as f64 / sel.len() as f64,
                100.0 * honest as f64 / sel.len() as f64,
                ratios[ratios.len() / 2]
            );
        }
    }
    let _ = writeln!(
        md,
        "\n## Adaptive against uniform: time and samples to the target\n"
    );
    let _ = writeln!(
        md,
        "Only scenes where both reached the target.\n\n| target | scenes | adaptive fewer samples | adaptive less work | adaptive less CPU time | adaptive less wall time | median samples adaptive/uniform | median work adaptive/uniform | median CPU time adaptive/uniform | median wall time adaptive/uniform |\n|---|---|---|---|---|---|---|---|---|---|"
    );
    let summary = |md: &mut String, label: String, sel: Vec<(&Run, &Run)>| {
        let sel: Vec<(&Run, &Run)> = sel
            .into_iter()
            .filter(|(u, a)| u.outcome.stop == Stop::Target && a.outcome.stop == Stop::Target)
            .collect();
        if sel.is_empty() {
            return;
        }
        let fewer = sel.iter().filter(|(u, a)| a.spp < u.spp).count();
        let faster = sel.iter().filter(|(u, a)| a.seconds < u.seconds).count();
        let cheaper = sel.iter().filter(|(u, a)| a.cpu < u.cpu).count();
        let less_work = sel
            .iter()
            .filter(|(u, a)| a.outcome.work < u.outcome.work)
            .count();
        let med = |mut v: Vec<f64>| {
            v.sort_by(f64::total_cmp);
            v[v.len() / 2]
        };
        let _ = writeln!(
            md,
            "| {label} | {} | {fewer} | {less_work} | {cheaper} | {faster} | {:.2} | {:.2} | {:.2} | {:.2} |",
            sel.len(),
            med(sel.iter().map(|(u, a)| a.spp / u.spp).collect()),
            med(sel
                .iter()
                .map(|(u, a)| a.outcome.work as f64 / u.outcome.work as f64)
                .collect()),
            med(sel.iter().map(|(u, a)| a.cpu / u.cpu).collect()),
            med(sel.iter().map(|(u, a)| a.seconds / u.seconds).collect()),
        );
    };
    for &(metric, target) in &targets {
        summary(
            &mut md,
            format!("golden, {} {target}", metric.name()),
            rows.iter()
                .filter(|r| r.metric == metric && r.target == target)
                .map(|r| (&r.uniform.0, &r.adaptive.0))
                .collect(),
        );
    }
    let suite_targets: Vec<f64> = targets
        .iter()
        .filter(|(m, _)| *m == Metric::DeltaE2000)
        .map(|&(_, v)| v)
        .collect();
    let suite = if !only.is_empty() {
        Vec::new()
    } else {
        suite_runs(
            &suite_dir,
            &suite_targets,
            halves,
            suite_seconds,
            &suite_only,
            repeats,
        )
    };
    for &v in &suite_targets {
        summary(
            &mut md,
            format!("suite, RMS ΔE2000 {v}"),
            suite
                .iter()
                .filter(|r| r.1 == v)
                .map(|(_, _, u, a)| (u, a))
                .collect(),
        );
    }
    let _ = writeln!(md, "\n## Per scene\n");
    let _ = writeln!(
        md,
        "| scene | target | uniform s (CPU s) | uniform spp | uniform measured | adaptive s (CPU s) | adaptive spp | adaptive measured |\n|---|---|---|---|---|---|---|---|"
    );
    for r in &rows {
        let (u, mu) = &r.uniform;
        let (a, ma) = &r.adaptive;
        let _ = writeln!(
            md,
            "| {} | {} {} | {:.2} ({:.2}) | {:.0}{} | {mu:.3e} | {:.2} ({:.2}) | {:.0}{} | {ma:.3e} |",
            r.scene,
            r.metric.name(),
            r.target,
            u.seconds,
            u.cpu,
            u.spp,
            stop_word(u.outcome.stop),
            a.seconds,
            a.cpu,
            a.spp,
            stop_word(a.outcome.stop)
        );
    }
    for (name, v, u, a) in &suite {
        let _ = writeln!(
            md,
            "| suite {name} | RMS ΔE2000 {v} | {:.2} ({:.2}) | {:.0}{} | | {:.2} ({:.2}) | {:.0}{} | |",
            u.seconds,
            u.cpu,
            u.spp,
            stop_word(u.outcome.stop),
            a.seconds,
            a.cpu,
            a.spp,
            stop_word(a.outcome.stop)
        );
    }
    let out = repo.join("benches/target_error/results.md");
    let _ = std::fs::create_dir_all(out.parent().unwrap());
    std::fs::write(&out, &md).unwrap_or_else(|e| panic!("{}: {e}", out.display()));
    println!("{md}");
}

/// `repeats` renders of each mode, uniform and adaptive taking turns (uniform first when
/// `uniform_first`), each mode's run of median CPU time kept (a render to a target does
/// the same samples every time: only its time varies).
fn paired(repeats: usize, uniform_first: bool, go: impl Fn(bool) -> Run) -> (Run, Run) {
    let (mut us, mut as_) = (Vec::new(), Vec::new());
    for _ in 0..repeats.max(1) {
        for adaptive in [!uniform_first, uniform_first] {
            let r = go(adaptive);
            if adaptive { as_.push(r) } else { us.push(r) }
        }
    }
    let median = |mut v: Vec<Run>| {
        v.sort_by(|a, b| a.cpu.total_cmp(&b.cpu));
        v.swap_remove(v.len() / 2)
    };
    (median(us), median(as_))
}

/// A suite render's time limit: a run that meets it is marked "(deadline)".
const SUITE_SECONDS: f64 = 6.0;

/// The suite's scenes at their own size, to each RMS ΔE2000 target: (name, target, uniform,
/// adaptive). Scenes spektral cannot load are left out (and printed).
fn suite_runs(
    dir: &Path,
    targets: &[f64],
    halves: Halves,
    seconds: f64,
    only: &[String],
    repeats: usize,
) -> Vec<(String, f64, Run, Run)> {
    let Ok(scenes) = spektral::suite::discover(dir, &[]) else {
        eprintln!("no suite at {}: skipped", dir.display());
        return Vec::new();
    };
    let mut out = Vec::new();
    for (k, s) in scenes.into_iter().enumerate() {
        if !only.is_empty() && !only.contains(&s.name) {
            continue;
        }
        let defines = vec![("integrator".to_string(), s.integrator.clone())];
        let Ok(ir) = spektral::format::mitsuba::load_file(&s.file, &defines) else {
            eprintln!("suite {}: not loaded", s.name);
            continue;
        };
        let Ok(world) = render::bind(&ir) else {
            eprintln!("suite {}: not bound", s.name);
            continue;
        };
        let format = ir.sensor.film.pixel_format;
        for (t, &value) in targets.iter().enumerate() {
            let target = Target {
                metric: Metric::DeltaE2000,
                value,
            };
            let (u, a) = paired(repeats, (k + t) % 2 == 0, |adaptive| {
                run(
                    &world,
                    format,
                    target,
                    adaptive.then_some(halves),
                    9000,
                    Some(seconds),
                )
            });
            eprintln!(
                "suite {:40} ΔE {value}: uniform {:.2} s ({:.2} CPU s) {:.0} spp work {:.3e}{}; adaptive {:.2} s ({:.2} CPU s) {:.0} spp work {:.3e}{}",
                s.name,
                u.seconds,
                u.cpu,
                u.spp,
                u.outcome.work as f64,
                stop_word(u.outcome.stop),
                a.seconds,
                a.cpu,
                a.spp,
                a.outcome.work as f64,
                stop_word(a.outcome.stop)
            );
            out.push((s.name.clone(), value, u, a));
        }
    }
    out
}
