//! Golden images: judging spektral's render of a reference scene against what Mitsuba
//! rendered from the same file (`reference/manifest.json`, made by `reference/render.py`),
//! and the HTML report of `spektral compare --references`.
//!
//! The judgement is design notes §5: the per-value test (Welch t, Šidák-corrected, at most
//! 0.25% rejected) and the image-mean test (4 standard errors from sub-image means).

use crate::files;
use crate::film::io::{png_to, write_png};
use crate::film::stats::{self, MeanTestReport, ValueTestReport};
use crate::image::read_exr;
use crate::render::{self, RenderOptions};
use serde_json::Value;
use sha2::{Digest, Sha256};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Scenes whose Mitsuba reference is known to be wrong, and what tests them instead.
pub const NOT_COMPARED: &[(&str, &str)] = &[(
    "furnace-sphere",
    "Mitsuba 3.9.1's sphere MIS pdf disagrees with its own sampling (it renders 2.0177 where the closed form is 2.0); the closed-form tests cover this scene",
)];

/// One scene of the manifest.
#[derive(Clone, Debug)]
pub struct ReferenceScene {
    pub name: String,
    pub scene_file: PathBuf,
    pub scene_sha256: String,
    pub channels: Vec<String>,
    pub k: u32,
    pub spp_per_subrender: u32,
    pub image_mean: Vec<f64>,
    pub image_mean_stderr: Vec<f64>,
    /// (path relative to the root, SHA-256) of every stored output.
    pub files: Vec<(PathBuf, String)>,
    pub mean_exr: PathBuf,
    pub var_exr: PathBuf,
}

/// The manifest, with paths resolved against the repository root (the folder above
/// `reference/`).
pub struct Manifest {
    pub root: PathBuf,
    pub scenes: Vec<ReferenceScene>,
}

fn field<'a>(v: &'a Value, key: &str, scene: &str) -> Result<&'a Value, String> {
    v.get(key)
        .ok_or_else(|| format!("reference/manifest.json: scene '{scene}' has no '{key}'"))
}

fn floats(v: &Value) -> Vec<f64> {
    v.as_array()
        .map(|a| a.iter().filter_map(|x| x.as_f64()).collect())
        .unwrap_or_default()
}

pub fn load_manifest(reference_dir: &Path) -> Result<Manifest, String> {
    let path = reference_dir.join("manifest.json");
    let text = std::fs::read_to_string(&path)
        .map_err(|e| format!("cannot read '{}': {e}", path.display()))?;
    let json: Value = serde_json::from_str(&text)
        .map_err(|e| format!("'{}' is not valid JSON: {e}", path.display()))?;
    let root = reference_dir
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_default();
    let root = if root.as_os_str().is_empty() {
        PathBuf::from(".")
    } else {
        root
    };
    let mut scenes = Vec::new();
    let entries = json
        .get("scenes")
        .and_then(Value::as_object)
        .ok_or("reference/manifest.json has no 'scenes' object")?;
    for (name, e) in entries {
        let mean = field(e, "mean", name)?;
        let channels: Vec<String> = match e.get("channels").and_then(Value::as_array) {
            Some(a) => a
                .iter()
                .filter_map(|c| c.as_str().map(str::to_string))
                .collect(),
            None => vec!["R".into(), "G".into(), "B".into()],
        };
        let files = field(e, "files", name)?
            .as_object()
            .map(|o| {
                o.iter()
                    .map(|(f, h)| (PathBuf::from(f), h.as_str().unwrap_or_default().to_string()))
                    .collect()
            })
            .unwrap_or_default();
        scenes.push(ReferenceScene {
            name: name.clone(),
            scene_file: PathBuf::from(field(e, "scene_file", name)?.as_str().unwrap_or_default()),
            scene_sha256: field(e, "scene_sha256", name)?
                .as_str()
                .unwrap_or_default()
                .to_string(),
            k: field(mean, "k", name)?.as_u64().unwrap_or(0) as u32,
            spp_per_subrender: field(mean, "spp_per_subrender", name)?
                .as_u64()
                .unwrap_or(0) as u32,
            image_mean: floats(
                mean.get("image_mean")
                    .or(mean.get("image_mean_rgb"))
                    .unwrap_or(&Value::Null),
            ),
            image_mean_stderr: floats(
                mean.get("image_mean_stderr")
                    .or(mean.get("image_mean_stderr_rgb"))
                    .unwrap_or(&Value::Null),
            ),
            files,
            mean_exr: PathBuf::from(format!("reference/{name}/mean.exr")),
            var_exr: PathBuf::from(format!("reference/{name}/var.exr")),
            channels,
        });
    }
    Ok(Manifest { root, scenes })
}

pub fn sha256_hex(path: &Path) -> Result<String, String> {
    let bytes =
        std::fs::read(path).map_err(|e| format!("cannot read '{}': {e}", path.display()))?;
    Ok(Sha256::digest(&bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect())
}

impl Manifest {
    /// A reference is stale when its scene file (or a stored output) changed since Mitsuba
    /// rendered it.
    pub fn check_fresh(&self, s: &ReferenceScene) -> Result<(), String> {
        let hint =
            "regenerate with `python3 reference/render.py --only NAME` (see reference/README.md)"
                .replace("NAME", &s.name);
        if sha256_hex(&self.root.join(&s.scene_file))? != s.scene_sha256 {
            return Err(format!(
                "reference for {} is stale: {} changed since Mitsuba rendered it; {hint}",
                s.name,
                s.scene_file.display()
            ));
        }
        for (f, hash) in &s.files {
            if &sha256_hex(&self.root.join(f))? != hash {
                return Err(format!(
                    "{} does not match reference/manifest.json; {hint}",
                    f.display()
                ));
            }
        }
        Ok(())
    }
}

/// Interleaved values of the named channels of an EXR.
pub fn read_channels(path: &Path, names: &[String]) -> Result<(u32, u32, Vec<f64>), String> {
    let img = read_exr(path)?;
    let mut planes = Vec::new();
    for n in names {
        planes.push(
            img.channel(n)
                .ok_or_else(|| format!("{} has no channel {n}", path.display()))?,
        );
    }
    let count = (img.width * img.height) as usize;
    Ok((
        img.width,
        img.height,
        (0..count)
            .flat_map(|i| planes.iter().map(move |p| p[i] as f64))
            .collect(),
    ))
}

pub struct Verdict {
    pub name: String,
    pub spp: u32,
    pub width: u32,
    pub height: u32,
    pub channels: Vec<String>,
    pub value: ValueTestReport,
    pub means: Vec<MeanTestReport>,
    pub nonfinite: u64,
    pub seconds: f64,
    pub ours: Vec<f64>,
    pub ours_var: Vec<f64>,
    pub reference: Vec<f64>,
    pub reference_var: Vec<f64>,
}

impl Verdict {
    pub fn passed(&self) -> bool {
        self.value.passed && self.means.iter().all(|m| m.passed) && self.nonfinite == 0
    }

    /// Each channel's mean test, `R{after_name} 0.12345 vs 0.12340 (0.4 SE)`.
    fn channel_means(&self, after_name: &str) -> Vec<String> {
        self.channels
            .iter()
            .zip(&self.means)
            .map(|(c, m)| {
                format!(
                    "{c}{after_name} {:.5} vs {:.5} ({:.1} SE)",
                    m.mean_a, m.mean_b, m.sigmas
                )
            })
            .collect()
    }

    pub fn summary(&self) -> String {
        let means = self.channel_means("");
        format!(
            "{}: {} spp, rejected {} of {} (allowed {}); {}{}",
            self.name,
            self.spp,
            self.value.rejected,
            self.value.n,
            self.value.allowed,
            means.join(", "),
            if self.passed() { "" } else { "  FAIL" }
        )
    }

    /// The most significant differences, to see what went wrong.
    pub fn worst(&self, count: usize) -> Vec<String> {
        let nc = self.channels.len();
        let mut z: Vec<(f64, usize)> = (0..self.ours.len())
            .map(|i| {
                (
                    (self.ours[i] - self.reference[i]).abs()
                        / (self.ours_var[i] + self.reference_var[i]).sqrt(),
                    i,
                )
            })
            .collect();
        z.sort_by(|a, b| b.0.total_cmp(&a.0));
        z.iter()
            .take(count)
            .map(|&(z, i)| {
                let px = (i / nc) as u32;
                format!(
                    "{} at ({}, {}): ours {:.5} ± {:.2e}, Mitsuba {:.5} ± {:.2e}, z = {z:.1}",
                    self.channels[i % nc],
                    px % self.width,
                    px / self.width,
                    self.ours[i],
                    self.ours_var[i].sqrt(),
                    self.reference[i],
                    self.reference_var[i].sqrt()
                )
            })
            .collect()
    }
}

/// Renders `s` with spektral (K = 32 batches) and judges it against Mitsuba's mean and
/// variance; `scale` multiplies our image (1 normally; 1.02 for the test of the test).
pub fn judge(
    manifest: &Manifest,
    s: &ReferenceScene,
    spp: u32,
    seed: u64,
    scale: f64,
) -> Result<Verdict, String> {
    judge_with(manifest, s, spp, seed, scale, false)
}

/// [`judge`], with `adaptive` sampling on (render::adaptive): the same 32 batches of
/// spp/32, the first 8 a uniform pilot, the others spread over the pixels by their
/// estimated perceptual error (spp is then the mean per pixel).
pub fn judge_with(
    manifest: &Manifest,
    s: &ReferenceScene,
    spp: u32,
    seed: u64,
    scale: f64,
    adaptive: bool,
) -> Result<Verdict, String> {
    manifest.check_fresh(s)?;
    let (w, h, reference) = read_channels(&manifest.root.join(&s.mean_exr), &s.channels)?;
    let (_, _, reference_var) = read_channels(&manifest.root.join(&s.var_exr), &s.channels)?;
    let scene =
        crate::load_scene(&manifest.root.join(&s.scene_file), &[]).map_err(|d| d.to_string())?;
    let format = scene.sensor.film.pixel_format;
    let world = render::bind(&scene).map_err(|d| d.to_string())?;
    let budget = render::adaptive::Budget {
        batch_spp: (spp / 32).max(1),
        max_batches: 32,
        min_batches: render::adaptive::Budget::MIN_BATCHES,
        deadline: None,
        target: None,
        adaptive: true,
        // Both halves: samples move between pixels and between wavelengths.
        adaptive_wavelengths: true,
    };
    let r = render::render_to(
        &world,
        &RenderOptions {
            spp,
            seed,
            batches: 32,
            progress: false,
        },
        adaptive.then_some(&budget),
    );
    if (r.image.width, r.image.height) != (w, h) {
        return Err(format!(
            "{}: spektral renders {}×{}, the reference is {w}×{h}",
            s.name, r.image.width, r.image.height
        ));
    }
    let (names, ours) = r.develop(format);
    if names.iter().map(|n| n.to_string()).collect::<Vec<_>>() != s.channels {
        return Err(format!(
            "{}: spektral writes channels {names:?}, the reference has {:?}",
            s.name, s.channels
        ));
    }
    let (_, var) = r.develop_variance(format);
    let ours: Vec<f64> = ours.iter().flatten().map(|&v| v as f64 * scale).collect();
    let ours_var: Vec<f64> = var
        .iter()
        .flatten()
        .map(|&v| v as f64 * scale * scale)
        .collect();
    let value = stats::value_test(
        &ours,
        &ours_var,
        Some(r.image.batches),
        &reference,
        &reference_var,
        Some(s.k),
    );
    let batch_means = r.batch_image_means(format);
    let means = (0..s.channels.len())
        .map(|c| {
            let (m, se) = stats::mean_and_standard_error(
                &batch_means
                    .iter()
                    .map(|b| b[c] as f64 * scale)
                    .collect::<Vec<_>>(),
            );
            stats::mean_test(
                m,
                se,
                s.image_mean.get(c).copied().unwrap_or(f64::NAN),
                s.image_mean_stderr.get(c).copied().unwrap_or(f64::NAN),
                4.0,
            )
        })
        .collect();
    Ok(Verdict {
        name: s.name.clone(),
        spp,
        width: w,
        height: h,
        channels: s.channels.clone(),
        value,
        means,
        nonfinite: r.stats.nonfinite,
        seconds: r.stats.elapsed.as_secs_f64(),
        ours,
        ours_var,
        reference,
        reference_var,
    })
}

/// spp for judging a scene: twice Mitsuba's per-sub-render spp, within 64..=256.
pub fn default_spp(s: &ReferenceScene) -> u32 {
    (s.spp_per_subrender * 2).clamp(64, 256)
}

/// Displayable linear RGB of a verdict's image (grey for luminance films).
fn display_rgb(values: &[f64], channels: &[String]) -> Vec<[f32; 3]> {
    let nc = channels.len();
    values
        .chunks(nc)
        .map(|px| match channels.first().map(String::as_str) {
            Some("X") => crate::spectral::color::xyz_to_linear_srgb([
                px[0] as f32,
                px[1] as f32,
                px[2] as f32,
            ]),
            Some("Y") => [px[0] as f32; 3],
            _ => [px[0] as f32, px[1] as f32, px[2] as f32],
        })
        .collect()
}

/// A false-colour map of z = (ours − Mitsuba)/σ averaged over channels: blue where ours is
/// darker, red where brighter, full colour at 5σ.
fn z_map(v: &Verdict) -> Vec<[f32; 3]> {
    let nc = v.channels.len();
    (0..v.ours.len() / nc)
        .map(|p| {
            let z = (0..nc)
                .map(|c| {
                    let i = p * nc + c;
                    (v.ours[i] - v.reference[i])
                        / (v.ours_var[i] + v.reference_var[i]).sqrt().max(1e-12)
                })
                .sum::<f64>()
                / nc as f64;
            let t = (z / 5.0).clamp(-1.0, 1.0) as f32;
            if t > 0.0 {
                [t, 0.0, 0.0]
            } else {
                [0.0, 0.0, -t]
            }
        })
        .collect()
}

/// The three PNGs of a verdict (spektral, Mitsuba, error map) in `dir`, each written
/// whole or not at all (a folder of failure images for tests).
pub fn write_images(v: &Verdict, dir: &Path) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create '{}': {e}", dir.display()))?;
    for (what, rgb) in verdict_images(v) {
        write_png(
            &dir.join(format!("{}-{what}.png", v.name)),
            v.width,
            v.height,
            &rgb,
        )?;
    }
    Ok(())
}

/// A verdict's images by file-name suffix: spektral's, Mitsuba's, and the error map.
fn verdict_images(v: &Verdict) -> [(&'static str, Vec<[f32; 3]>); 3] {
    [
        ("spektral", display_rgb(&v.ours, &v.channels)),
        ("mitsuba", display_rgb(&v.reference, &v.channels)),
        ("error", z_map(v)),
    ]
}

/// An HTML page: per scene the two images and the error map side by side, and the numbers.
/// The page and its images are one transaction ([`files::Outputs`]): all of them replace
/// what the folder held, or none does; none may be an input of this run.
pub fn write_report(
    dir: &Path,
    verdicts: &[Verdict],
    skipped: &[(String, String)],
) -> Result<PathBuf, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create '{}': {e}", dir.display()))?;
    let inputs = files::inputs_read();
    let mut outputs = files::Outputs::new();
    for v in verdicts {
        for (what, rgb) in verdict_images(v) {
            let i = outputs.plan(
                &dir.join(format!("{}-{what}.png", v.name)),
                "report image",
                &inputs,
            )?;
            outputs.write(i, |tmp| png_to(tmp, v.width, v.height, &rgb))?;
        }
    }
    let mut html = String::from(
        "<!doctype html><meta charset=\"utf-8\"><title>spektral vs Mitsuba</title>\n<style>body{font-family:sans-serif;margin:2em}td,th{padding:4px 8px;border-bottom:1px solid #ddd;text-align:left}img{width:192px;image-rendering:pixelated}.fail{color:#b00}</style>\n<h1>spektral against Mitsuba 3 references</h1>\n",
    );
    let passed = verdicts.iter().filter(|v| v.passed()).count();
    let _ = writeln!(
        html,
        "<p>{passed} of {} scenes pass the per-value and image-mean tests (design notes §5). Error maps: z = (spektral − Mitsuba)/σ, blue darker, red brighter, full colour at 5σ.</p>",
        verdicts.len()
    );
    html.push_str("<table><tr><th>scene</th><th>spektral</th><th>Mitsuba</th><th>error</th><th>numbers</th></tr>\n");
    for v in verdicts {
        let means = v.channel_means(":");
        let _ = writeln!(
            html,
            "<tr><td><b>{n}</b><br>{spp} spp, {s:.2} s</td><td><img src=\"{n}-spektral.png\"></td><td><img src=\"{n}-mitsuba.png\"></td><td><img src=\"{n}-error.png\"></td><td class=\"{cls}\">{verdict}<br>rejected {r} of {t} values (allowed {a})<br>{m}</td></tr>",
            n = v.name,
            spp = v.spp,
            s = v.seconds,
            cls = if v.passed() { "" } else { "fail" },
            verdict = if v.passed() { "PASS" } else { "FAIL" },
            r = v.value.rejected,
            t = v.value.n,
            a = v.value.allowed,
            m = means.join("<br>")
        );
    }
    html.push_str("</table>\n");
    for (name, why) in skipped {
        let _ = writeln!(html, "<p>{name}: not compared ({why}).</p>");
    }
    let path = dir.join("index.html");
    let page = outputs.plan(&path, "report", &inputs)?;
    outputs.write_bytes(page, html.as_bytes())?;
    outputs.commit()?;
    Ok(path)
}
