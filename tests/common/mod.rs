//! Shared helpers for render tests: render a scene in K independent batches and judge it
//! with the statistics of design.md §5 (crate `spektral::film::stats`).
#![allow(dead_code)]

use spektral::film::FilmImage;
use spektral::film::stats::{self, MeanTestReport, ValueTestReport};
use spektral::ir::PixelFormat;
use spektral::render::{self, RenderOptions, RenderResult, World};
use std::path::Path;

/// Independent sub-images per test render (design.md §5 asks for K ≥ 32).
pub const K: u32 = 32;

pub fn load_xml(xml: &str) -> spektral::ir::Scene {
    spektral::format::mitsuba::load_str(xml, Path::new("inline-test.xml"), &[])
        .unwrap_or_else(|e| panic!("{e}"))
}

pub fn render_scene(scene: &spektral::ir::Scene, spp: u32, seed: u64) -> (World, RenderResult) {
    let world = render::bind(scene).unwrap_or_else(|e| panic!("{e}"));
    let result = render::render(
        &world,
        &RenderOptions {
            spp,
            seed,
            batches: K,
            progress: false,
        },
    );
    (world, result)
}

/// Linear sRGB mean and variance of the mean, flattened as [pixel][channel].
pub fn rgb_planes(img: &FilmImage) -> (Vec<f64>, Vec<f64>) {
    let (_, mean) = img.develop(PixelFormat::Rgb);
    let (_, var) = img.develop_variance(PixelFormat::Rgb);
    (
        mean.iter().flatten().map(|&v| v as f64).collect(),
        var.iter().flatten().map(|&v| v as f64).collect(),
    )
}

/// Per channel: the render's image mean and its standard error from the batch means.
pub fn image_mean_rgb(img: &FilmImage) -> [(f64, f64); 3] {
    let per_batch = img.batch_image_means(PixelFormat::Rgb);
    std::array::from_fn(|c| {
        stats::mean_and_standard_error(&per_batch.iter().map(|m| m[c] as f64).collect::<Vec<_>>())
    })
}

/// Every value of the image against a constant expected colour (a closed form, no variance).
pub fn value_test_against_constant(img: &FilmImage, expected: [f64; 3]) -> ValueTestReport {
    let (mean, var) = rgb_planes(img);
    let b: Vec<f64> = (0..mean.len()).map(|i| expected[i % 3]).collect();
    let zero = vec![0.0; mean.len()];
    stats::value_test(&mean, &var, Some(img.batches), &b, &zero, None)
}

/// Image-mean test of each channel against a constant (4 standard errors).
pub fn mean_test_against_constant(img: &FilmImage, expected: [f64; 3]) -> [MeanTestReport; 3] {
    let m = image_mean_rgb(img);
    std::array::from_fn(|c| stats::mean_test(m[c].0, m[c].1, expected[c], 0.0, 4.0))
}

/// Asserts both tests pass, printing the numbers either way (shown with --nocapture).
pub fn assert_matches_constant(name: &str, img: &FilmImage, expected: [f64; 3]) {
    let v = value_test_against_constant(img, expected);
    let m = mean_test_against_constant(img, expected);
    eprintln!(
        "{name}: value test rejected {} of {} (allowed {}); means {:?} vs {expected:?}, sigmas {:?}",
        v.rejected,
        v.n,
        v.allowed,
        m.each_ref().map(|r| r.mean_a),
        m.each_ref().map(|r| r.sigmas)
    );
    assert!(
        v.passed,
        "{name}: per-value test rejected {} of {} values (allowed {})",
        v.rejected, v.n, v.allowed
    );
    for (c, r) in m.iter().enumerate() {
        assert!(
            r.passed,
            "{name}: channel {c} image mean {} vs expected {} is {:.2} standard errors off",
            r.mean_a, r.mean_b, r.sigmas
        );
    }
}

/// The exact expectation of the film's sRGB for a spectrum, by quadrature of the
/// piecewise-linear CIE table (what the four-wavelength estimator converges to).
pub fn expected_srgb(spectrum: impl Fn(f32) -> f32) -> [f64; 3] {
    use spektral::spectral::{cie, color};
    let n = 47_000;
    let dl = 470.0 / n as f64;
    let mut xyz = [0.0f64; 3];
    for i in 0..n {
        let l = 360.0 + (i as f64 + 0.5) * dl;
        let c = cie::cmf(l as f32);
        let s = spectrum(l as f32) as f64;
        for k in 0..3 {
            xyz[k] += c[k] as f64 * s * dl;
        }
    }
    let xyz = xyz.map(|v| (v / cie::CIE_Y_INTEGRAL as f64) as f32);
    color::xyz_to_linear_srgb(xyz).map(|v| v as f64)
}

/// Renders two scenes with different seeds and asserts they show the same image: the
/// per-value test and the 4-SE image-mean test per channel, no NaN/Inf on either film.
pub fn assert_same_image(name: &str, a: &spektral::ir::Scene, b: &spektral::ir::Scene, spp: u32) {
    let (_, ra) = render_scene(a, spp, 21);
    let (_, rb) = render_scene(b, spp, 22);
    assert_eq!(ra.stats.nonfinite, 0, "{name}: NaN/Inf in the original");
    assert_eq!(rb.stats.nonfinite, 0, "{name}: NaN/Inf reached the film");
    let (ma, va) = rgb_planes(&ra.image);
    let (mb, vb) = rgb_planes(&rb.image);
    let v = stats::value_test(&ma, &va, Some(K), &mb, &vb, Some(K));
    let (ia, ib) = (image_mean_rgb(&ra.image), image_mean_rgb(&rb.image));
    let means: Vec<stats::MeanTestReport> = (0..3)
        .map(|c| stats::mean_test(ia[c].0, ia[c].1, ib[c].0, ib[c].1, 4.0))
        .collect();
    eprintln!(
        "{name}: rejected {} of {} (allowed {}); means {:?} vs {:?}",
        v.rejected,
        v.n,
        v.allowed,
        means.iter().map(|m| m.mean_a).collect::<Vec<_>>(),
        means.iter().map(|m| m.mean_b).collect::<Vec<_>>()
    );
    assert!(
        v.passed,
        "{name}: per-value test rejected {} of {}",
        v.rejected, v.n
    );
    for (c, m) in means.iter().enumerate() {
        assert!(
            m.passed,
            "{name}: channel {c} image mean {} vs {} ({:.1} SE)",
            m.mean_a, m.mean_b, m.sigmas
        );
    }
}

/// A white furnace: a unit sphere with `bsdf` (an XML `<bsdf>` element) in a constant
/// environment of radiance 1 and nothing else, seen by a 24×24 camera at 64 spp. An object
/// that loses no energy is invisible in it. `max_depth` None keeps the path default.
pub fn render_furnace(bsdf: &str, max_depth: Option<u32>, seed: u64) -> RenderResult {
    let integrator = match max_depth {
        Some(d) => format!(
            r#"<integrator type="path"><integer name="max_depth" value="{d}"/></integrator>"#
        ),
        None => r#"<integrator type="path"/>"#.to_string(),
    };
    let xml = format!(
        r#"<scene version="3.0.0">
            {integrator}
            <sensor type="perspective">
                <float name="fov" value="40"/>
                <transform name="to_world"><lookat origin="0, 0, -4" target="0, 0, 0" up="0, 1, 0"/></transform>
                <sampler type="independent"><integer name="sample_count" value="64"/></sampler>
                <film type="hdrfilm"><integer name="width" value="24"/><integer name="height" value="24"/></film>
            </sensor>
            <emitter type="constant"><spectrum name="radiance" value="1"/></emitter>
            <shape type="sphere">{bsdf}</shape>
        </scene>"#
    );
    render_scene(&load_xml(&xml), 64, seed).1
}
