//! Renders to a budget (render/adaptive.rs): a samples cap, a time limit, error targets and
//! adaptive sampling, each as whole batches (design §5.1).

use spektral::ir::PixelFormat;
use spektral::render::adaptive::{Budget, Metric, Stop, Target};
use spektral::render::{self, RenderOptions, RenderResult, World};
use std::path::Path;
use std::process::Command;
use std::time::Instant;

fn world(name: &str, size: u32) -> World {
    let mut scene = spektral::load_scene(Path::new(&format!("scenes/golden/{name}.xml")), &[])
        .unwrap_or_else(|e| panic!("{e}"));
    scene.sensor.film.width = size;
    scene.sensor.film.height = size;
    scene.sensor.film.crop = None;
    render::bind(&scene).unwrap_or_else(|e| panic!("{e}"))
}

fn options(seed: u64) -> RenderOptions {
    RenderOptions {
        spp: 1,
        seed,
        batches: 1,
        progress: false,
    }
}

fn budget(max_batches: u32, target: Option<Target>, adaptive: bool) -> Budget {
    Budget {
        batch_spp: 4,
        max_batches,
        min_batches: Budget::MIN_BATCHES,
        deadline: None,
        target,
        adaptive,
        adaptive_wavelengths: false,
    }
}

fn rgb(r: &RenderResult) -> Vec<f64> {
    r.image
        .develop(PixelFormat::Rgb)
        .1
        .iter()
        .flatten()
        .map(|&v| v as f64)
        .collect()
}

/// A uniform budget render of K batches is the fixed render of K·batch_spp samples in K
/// batches, bit for bit (the same sample indices in the same order).
#[test]
fn a_samples_cap_is_the_fixed_render_of_as_many_batches() {
    let w = world("point-light", 24);
    let capped = render::render_to(&w, &options(3), Some(&budget(6, None, false)));
    let fixed = render::render(
        &w,
        &RenderOptions {
            spp: 24,
            seed: 3,
            batches: 6,
            progress: false,
        },
    );
    let o = capped.stats.budget.as_ref().expect("a budget outcome");
    assert_eq!((o.batches, o.stop), (6, Stop::MaxSamples));
    assert!(o.samples_per_pixel.iter().all(|&s| s == 24));
    assert_eq!(rgb(&capped), rgb(&fixed));
    assert_eq!(capped.image.batches, 6);
}

/// A relMSE target stops at the first check under it, and the estimate is honest: two
/// independent renders to the target E differ by relMSE ≈ 2E (each is E from the limit).
#[test]
fn a_relmse_target_stops_when_the_estimate_says_so_and_the_estimate_is_honest() {
    let w = world("point-light", 32);
    let target = 0.004;
    let t = Some(Target {
        metric: Metric::RelMse,
        value: target,
    });
    let runs: Vec<RenderResult> = [11, 12]
        .map(|seed| render::render_to(&w, &options(seed), Some(&budget(512, t, false))))
        .into();
    for r in &runs {
        let o = r.stats.budget.as_ref().expect("outcome");
        assert_eq!(o.stop, Stop::Target, "stopped by {:?}", o.stop);
        let est = r.image.estimated_relmse(PixelFormat::Rgb);
        assert!(est <= target, "estimate {est} above the target");
        assert!(o.batches >= Budget::MIN_BATCHES);
    }
    let (a, b) = (rgb(&runs[0]), rgb(&runs[1]));
    // The symmetric relMSE between two independent images of error E each: ≈ 2E.
    let between: f64 = a
        .iter()
        .zip(&b)
        .map(|(x, y)| (x - y).powi(2) / ((x + y).powi(2) / 4.0 + 0.01))
        .sum::<f64>()
        / a.len() as f64;
    let ratio = between / (2.0 * target);
    eprintln!("relMSE between two renders to {target}: {between:.3e} ({ratio:.2}× 2E)");
    assert!(
        (1.0 / 1.5..=1.5).contains(&ratio),
        "two renders to relMSE {target} differ by {between:.3e} ({ratio:.2}× 2E)"
    );
}

/// A perceptual target: RMS CIEDE2000 of the display image, estimated by the delta method
/// from the batch covariance, checked the same way (two independent renders differ by
/// ≈ √2·E in RMS ΔE2000).
#[test]
fn a_delta_e_target_is_honest() {
    use spektral::spectral::colorimetry::{ciede2000, linear_srgb_to_lab};
    let w = world("point-light", 32);
    let target = 2.0;
    let t = Some(Target {
        metric: Metric::DeltaE2000,
        value: target,
    });
    let runs: Vec<Vec<f64>> = [21, 22]
        .map(|seed| {
            let r = render::render_to(&w, &options(seed), Some(&budget(512, t, false)));
            let o = r.stats.budget.as_ref().expect("outcome");
            assert_eq!(o.stop, Stop::Target);
            assert!(o.last().is_some_and(|c| c.delta_e <= target));
            rgb(&r)
        })
        .into();
    let display = |p: &[f64]| linear_srgb_to_lab([p[0], p[1], p[2]].map(|v| v.clamp(0.0, 1.0)));
    let n = runs[0].len() / 3;
    let ms: f64 = runs[0]
        .chunks(3)
        .zip(runs[1].chunks(3))
        .map(|(a, b)| ciede2000(display(a), display(b)).powi(2))
        .sum::<f64>()
        / n as f64;
    let ratio = ms.sqrt() / (2f64.sqrt() * target);
    eprintln!(
        "RMS ΔE2000 between two renders to {target}: {:.3} ({ratio:.2}× √2·E)",
        ms.sqrt()
    );
    assert!(
        (1.0 / 1.5..=1.5).contains(&ratio),
        "RMS ΔE2000 between two renders to {target}: {:.3} ({ratio:.2}× √2·E)",
        ms.sqrt()
    );
}

fn scratch(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("spektral-budget-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn spektral() -> Command {
    Command::new(env!("CARGO_BIN_EXE_spektral"))
}

/// `--time-limit S`: whole batches, a valid image and variance, within S + 1 s (+5%).
#[test]
fn a_time_limit_gives_a_valid_image_in_time() {
    let dir = scratch("time-limit");
    let out = dir.join("t.exr");
    let var = dir.join("v.exr");
    let start = Instant::now();
    let o = spektral()
        .args([
            "render",
            "scenes/golden/point-light.xml",
            "--time-limit",
            "1.5",
        ])
        .args(["--width", "48", "--height", "48", "--spp-max", "100000"])
        .arg("-o")
        .arg(&out)
        .arg("--variance")
        .arg(&var)
        .output()
        .unwrap();
    let wall = start.elapsed().as_secs_f64();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(wall <= (1.5 + 1.0) * 1.05, "took {wall:.2} s");
    assert!(err.contains("time limit"), "{err}");
    let names: Vec<String> = ["R", "G", "B"].map(String::from).into();
    let (_, _, v) = spektral::reference::read_channels(&var, &names).unwrap();
    let (_, _, img) = spektral::reference::read_channels(&out, &names).unwrap();
    assert!(v.iter().chain(&img).all(|x| x.is_finite() && *x >= 0.0));
    assert!(img.iter().any(|&x| x > 0.0));
}

/// A budget fixes the samples itself: --spp with one is refused (exit 2, with a hint).
#[test]
fn spp_with_a_budget_is_refused() {
    let o = spektral()
        .args([
            "render",
            "scenes/golden/point-light.xml",
            "--time-limit",
            "1",
            "--spp",
            "8",
        ])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("--spp-max"), "{err}");
    let o = spektral()
        .args([
            "render",
            "scenes/golden/point-light.xml",
            "--time-limit",
            "-1",
        ])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    // A part is a share of a fixed render's batches; a budget decides its batches itself.
    let o = spektral()
        .args([
            "render",
            "scenes/golden/point-light.xml",
            "--spp-max",
            "64",
            "--part",
            "0/2",
        ])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("--part"), "{err}");
}

/// Adaptive sampling leaves no visible bias: golden scenes (box, gaussian and tent filters,
/// spectral and RGB) rendered adaptively pass the per-value and image-mean tests against
/// Mitsuba's references, and the same render 2% brighter fails.
#[test]
fn adaptive_golden_scenes_match_mitsuba() {
    use spektral::reference;
    let m = reference::load_manifest(Path::new("reference")).unwrap_or_else(|e| panic!("{e}"));
    let mut failures = Vec::new();
    for name in [
        "point-light",
        "diffuse-spectrum",
        "constant-env",
        "diffuse-rgb-spheres",
    ] {
        let s = m
            .scenes
            .iter()
            .find(|s| s.name == name)
            .expect("golden scene");
        let v = reference::judge_with(&m, s, reference::default_spp(s), 29, 1.0, true)
            .unwrap_or_else(|e| panic!("{e}"));
        eprintln!("adaptive {}", v.summary());
        if !v.passed() {
            failures.push(name);
        }
    }
    assert!(
        failures.is_empty(),
        "adaptive renders off Mitsuba: {failures:?}"
    );
    let s = m.scenes.iter().find(|s| s.name == "point-light").unwrap();
    let v = reference::judge_with(&m, s, 128, 29, 1.02, true).unwrap();
    assert!(!v.passed(), "2% brighter passed: {}", v.summary());
}

/// The allotment moves samples: after the pilot, pixels get from ¼ to 8× the batch's
/// samples, every pixel keeps at least one per batch, and the mean stays near batch_spp.
/// (On a scene of flat error, such as constant-env, the allotment does not pay and the
/// batches stay uniform.)
#[test]
fn adaptive_batches_move_samples_and_starve_no_pixel() {
    let w = world("dielectric-sphere", 32);
    let r = render::render_to(&w, &options(5), Some(&budget(24, None, true)));
    let o = r.stats.budget.as_ref().unwrap();
    let (lo, hi) = (
        *o.samples_per_pixel.iter().min().unwrap(),
        *o.samples_per_pixel.iter().max().unwrap(),
    );
    // The pilot's batches of 4, then batches of 1 to 32: no pixel skips a batch.
    let pilot = Budget::PILOT_BATCHES;
    assert!(
        lo >= pilot * 4 + (24 - pilot),
        "a pixel got only {lo} samples"
    );
    assert!(hi > 2 * lo, "samples per pixel {lo}..{hi}: nothing moved");
    let mean = o.mean_spp();
    assert!((0.5 * 96.0..=2.0 * 96.0).contains(&mean), "mean spp {mean}");
    assert_eq!(r.image.batches, 24);
}

/// Per-value RGB and its variance (of the mean) of a render.
fn rgb_and_variance(r: &RenderResult) -> (Vec<f64>, Vec<f64>) {
    let var = r
        .image
        .develop_variance(PixelFormat::Rgb)
        .1
        .iter()
        .flatten()
        .map(|&v| v as f64)
        .collect();
    (rgb(r), var)
}

/// Adaptive in wavelength on a lamp of narrow lines (benches/wavelength_adaptive): the image
/// agrees with a 4096-spp uniform render within its noise (image mean per channel within
/// 4 SE, per-value normalised squared difference ≈ 1), and at equal samples its error
/// (the spread between two independent renders) is under half of uniform sampling's. (The image mean here is only
/// known to ~3%: the lamp's lines make uniform sampling that noisy. The test with power
/// against a 2% bias is `adaptive_golden_scenes_match_mitsuba`, whose adaptive renders
/// learn wavelengths too.)
#[test]
fn wavelength_adaptivity_is_unbiased_and_pays_on_narrow_lines() {
    let mut scene = spektral::load_scene(
        Path::new("benches/wavelength_adaptive/sodium-lamp.xml"),
        &[],
    )
    .unwrap_or_else(|e| panic!("{e}"));
    scene.sensor.film.width = 16;
    scene.sensor.film.height = 16;
    let w = render::bind(&scene).unwrap_or_else(|e| panic!("{e}"));
    let reference = render::render(
        &w,
        &RenderOptions {
            spp: 4096,
            seed: 1,
            batches: 32,
            progress: false,
        },
    );
    let (b, bv) = rgb_and_variance(&reference);
    let mut learned = budget(48, None, false);
    learned.adaptive_wavelengths = true;
    let r = render::render_to(&w, &options(2), Some(&learned));
    let (a, av) = rgb_and_variance(&r);
    // A second independent render of each mode: the spread between two renders measures
    // their error without the reference's own noise.
    let (a2, _) = rgb_and_variance(&render::render_to(&w, &options(4), Some(&learned)));
    let uniform = |seed| {
        rgb_and_variance(&render::render_to(
            &w,
            &options(seed),
            Some(&budget(48, None, false)),
        ))
        .0
    };
    let (u, u2) = (uniform(3), uniform(5));
    let n = a.len() as f64;
    let image_mean_z = |scale: f64| -> f64 {
        (0..3)
            .map(|c| {
                let (mut d, mut v) = (0.0, 0.0);
                for i in (c..a.len()).step_by(3) {
                    d += scale * a[i] - b[i];
                    v += scale * scale * av[i] + bv[i];
                }
                (d / v.sqrt()).abs()
            })
            .fold(0.0, f64::max)
    };
    assert!(
        image_mean_z(1.0) < 4.0,
        "image mean off: z {}",
        image_mean_z(1.0)
    );
    let chi: f64 = (0..a.len())
        .map(|i| (a[i] - b[i]).powi(2) / (av[i] + bv[i]).max(1e-30))
        .sum::<f64>()
        / n;
    assert!(
        (0.7..1.4).contains(&chi),
        "normalised squared difference {chi}"
    );
    // relMSE of one render: half the mean squared difference of two, relative to the
    // reference's value (design §5).
    let relmse = |x: &[f64], y: &[f64]| {
        x.iter()
            .zip(y)
            .zip(&b)
            .map(|((x, y), b)| 0.5 * (x - y).powi(2) / (b * b + 0.01))
            .sum::<f64>()
            / n
    };
    let (ea, eu) = (relmse(&a, &a2), relmse(&u, &u2));
    eprintln!("relMSE at 192 spp: learned wavelengths {ea:.3e}, uniform {eu:.3e}");
    assert!(
        ea < 0.5 * eu,
        "learned wavelengths {ea:.3e} vs uniform {eu:.3e}"
    );
}
