//! Mitsuba 3's own render test suite (the `tests/scenes` folder of mitsuba-data), judged the
//! way Mitsuba judges itself in `src/render/tests/test_renders.py`:
//!
//! - the integrator is the file name's last `_` token, passed as `-D integrator=NAME`;
//! - spp = 2,000,000 // (width·height) of the reference (spektral may use more), seed 0;
//! - reference and variance (RGB) become XYZ by the plain sRGB→XYZ matrix, and so does the
//!   rendered RGB image;
//! - per value z = |img − ref|·√(spp / max(var, 1e-4)), p = 2(1 − Φ(z)); Šidák
//!   α = 1 − 0.99^(1/pixels); a scene passes when at most 0.25% of the 3·W·H values have
//!   p ≤ α (a NaN counts as rejected).
//!
//! The suite's data is not part of spektral: point `discover` at a checkout of it.

use crate::diag::Result;
use crate::film::stats::normal_two_sided_p;
use crate::image::read_exr;
use crate::ir::PixelFormat;
use crate::render::{self, RenderOptions};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Mitsuba's budget: this many samples over the whole image.
pub const SAMPLE_BUDGET: u64 = 2_000_000;

/// One scene of the suite.
#[derive(Clone, Debug)]
pub struct SuiteScene {
    /// File stem, e.g. `test_arealight_path`.
    pub name: String,
    /// Folder under `scenes/`, e.g. `bsdf_spheres`.
    pub group: String,
    pub file: PathBuf,
    pub integrator: String,
    pub reference: PathBuf,
    pub variance: PathBuf,
}

/// Every scene under `root/tests/scenes` (or `root` itself if it is the scenes folder) whose
/// name starts with `test_` or `scene_`, outside the groups in `exclude`, sorted by path.
pub fn discover(root: &Path, exclude: &[&str]) -> std::io::Result<Vec<SuiteScene>> {
    let scenes_dir = if root.join("tests/scenes").is_dir() {
        root.join("tests/scenes")
    } else {
        root.to_path_buf()
    };
    let mut found = Vec::new();
    let mut groups: Vec<_> = std::fs::read_dir(&scenes_dir)?
        .filter_map(|e| e.ok())
        .filter(|e| e.path().is_dir())
        .collect();
    groups.sort_by_key(|e| e.file_name());
    for g in groups {
        let group = g.file_name().to_string_lossy().into_owned();
        if exclude.contains(&group.as_str()) {
            continue;
        }
        let mut files: Vec<_> = std::fs::read_dir(g.path())?
            .filter_map(|e| e.ok())
            .map(|e| e.path())
            .filter(|p| p.extension().is_some_and(|x| x == "xml"))
            .collect();
        files.sort();
        for file in files {
            let name = file
                .file_stem()
                .unwrap_or_default()
                .to_string_lossy()
                .into_owned();
            if !(name.starts_with("test_") || name.starts_with("scene_")) {
                continue;
            }
            let Some((base, integrator)) = name.rsplit_once('_') else {
                continue;
            };
            let refs = g.path().join("refs");
            found.push(SuiteScene {
                reference: refs.join(format!("{base}_ref_spectral.exr")),
                variance: refs.join(format!("{base}_ref_spectral_var.exr")),
                integrator: integrator.to_string(),
                name,
                group: group.clone(),
                file,
            });
        }
    }
    Ok(found)
}

/// The outcome of one scene.
#[derive(Clone, Debug)]
pub struct SuiteResult {
    pub width: u32,
    pub height: u32,
    /// Mitsuba's spp for this film, and the spp spektral rendered with.
    pub mitsuba_spp: u32,
    pub spp: u32,
    pub values: usize,
    pub rejected: usize,
    pub allowed: usize,
    pub passed: bool,
    /// Wall time of binding and rendering.
    pub seconds: f64,
    /// NaN/Inf samples the film dropped.
    pub nonfinite: u64,
    /// Image means in XYZ (spektral, Mitsuba's reference) and their difference in standard
    /// errors of spektral's mean (from the reference's per-sample variance, pixels taken as
    /// independent). Not part of Mitsuba's criterion, which can miss a few-percent bias.
    pub mean_xyz: [f64; 3],
    pub reference_mean_xyz: [f64; 3],
    pub mean_sigmas: [f64; 3],
}

/// linear sRGB → XYZ, the plain matrix of Mitsuba's test.
const RGB_TO_XYZ: [[f64; 3]; 3] = [
    [0.412453, 0.357580, 0.180423],
    [0.212671, 0.715160, 0.072169],
    [0.019334, 0.119193, 0.950227],
];

fn to_xyz(rgb: [f64; 3]) -> [f64; 3] {
    RGB_TO_XYZ.map(|row| row[0] * rgb[0] + row[1] * rgb[1] + row[2] * rgb[2])
}

/// Renders one scene with `spp_factor` × Mitsuba's spp and judges it. A scene spektral
/// cannot read or bind is an `Err` with the located diagnostic.
pub fn run(scene: &SuiteScene, spp_factor: u32) -> Result<SuiteResult> {
    let reference = read_exr(&scene.reference).map_err(crate::diag::Diagnostic::new)?;
    let variance = read_exr(&scene.variance).map_err(crate::diag::Diagnostic::new)?;
    let (w, h) = (reference.width, reference.height);
    let pixels = w as u64 * h as u64;
    let mitsuba_spp = (SAMPLE_BUDGET / pixels.max(1)).max(1) as u32;
    let spp = mitsuba_spp * spp_factor.max(1);
    let defines = vec![
        ("integrator".to_string(), scene.integrator.clone()),
        ("spp".to_string(), spp.to_string()),
    ];
    let start = Instant::now();
    let ir = crate::format::mitsuba::load_file(&scene.file, &defines)?;
    let world = render::bind(&ir)?;
    if (world.film.width, world.film.height) != (w, h) {
        return Err(crate::diag::Diagnostic::new(format!(
            "{}: the scene's film is {}×{} but its reference is {w}×{h}",
            scene.name, world.film.width, world.film.height
        )));
    }
    let result = render::render(
        &world,
        &RenderOptions {
            spp,
            seed: 0,
            batches: 1,
            progress: false,
        },
    );
    let seconds = start.elapsed().as_secs_f64();
    let (_, img) = result.image.develop(PixelFormat::Rgb);
    let ref_rgb = reference.rgb().map_err(crate::diag::Diagnostic::new)?;
    let var_rgb = variance.rgb().map_err(crate::diag::Diagnostic::new)?;
    let alpha = 1.0 - 0.99f64.powf(1.0 / pixels as f64);
    let mut rejected = 0;
    let (mut sum_ours, mut sum_theirs, mut sum_var) = ([0.0f64; 3], [0.0f64; 3], [0.0f64; 3]);
    for (i, px) in img.iter().enumerate() {
        let ours = to_xyz([px[0] as f64, px[1] as f64, px[2] as f64]);
        let theirs = to_xyz(std::array::from_fn(|c| ref_rgb[c][i] as f64));
        let var = to_xyz(std::array::from_fn(|c| var_rgb[c][i] as f64));
        for c in 0..3 {
            sum_ours[c] += ours[c];
            sum_theirs[c] += theirs[c];
            sum_var[c] += var[c].max(0.0);
            let z = (ours[c] - theirs[c]).abs() * (spp as f64 / var[c].max(1e-4)).sqrt();
            let p = normal_two_sided_p(z);
            if !(p > alpha) {
                rejected += 1; // also NaN
            }
        }
    }
    let n = pixels as f64;
    let mean_xyz = sum_ours.map(|s| s / n);
    let reference_mean_xyz = sum_theirs.map(|s| s / n);
    let mean_sigmas = std::array::from_fn(|c| {
        let se = (sum_var[c] / spp as f64).sqrt() / n;
        let d = mean_xyz[c] - reference_mean_xyz[c];
        if se > 0.0 {
            d / se
        } else if d == 0.0 {
            0.0
        } else {
            // No variance to judge by: any difference is infinitely many standard errors.
            f64::INFINITY.copysign(d)
        }
    });
    let values = 3 * pixels as usize;
    let allowed = (0.0025 * values as f64) as usize;
    Ok(SuiteResult {
        width: w,
        height: h,
        mitsuba_spp,
        spp,
        values,
        rejected,
        allowed,
        passed: rejected <= allowed,
        seconds,
        nonfinite: result.stats.nonfinite,
        mean_xyz,
        reference_mean_xyz,
        mean_sigmas,
    })
}
