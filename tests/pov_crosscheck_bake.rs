//! Procedural pigments baked into bitmaps by `convert` (src/bake): the pattern survives the
//! translation to Mitsuba.
//!
//! - `baked_texels_are_the_pattern_at_their_points` (fast): each baked texel of
//!   scenes/pov-baked.pov (spheres over Mitsuba's uv, a box, a floor plane and a lathe
//!   through uv atlases) is the pigment over the surface its footprint maps to (its colour,
//!   or across a pattern edge its mean);
//! - `spektral_renders_the_baked_xml_as_the_pov`: spektral's render of the written
//!   XML with its bitmaps and atlases matches its render of the .pov block by block, and
//!   the average-colour translation (`--no-bake`) fails the same test (a floor block
//!   under the vase, where a checker edge meets the block's edge, failed while texels were
//!   point samples: bilinear lookups put the edge midway between texel centres, and the
//!   gutter blended the pigment beyond a chart's edge into it; `src/bake/footprint.rs`);
//! - `mitsuba_renders_the_baked_xml_as_the_pov` (ignored: needs Mitsuba): Mitsuba's render
//!   of the written XML against spektral's render of the .pov, block by block.
//!
//! Blocks are 4×4 pixels; a block's variance is the sum of its pixels' variances of the
//! mean over 16² (the converted scenes use a box filter, so pixels are independent); the
//! per-value test of design.md §5 (Šidák α, at most 0.25% rejected) runs over the blocks.
//!   cargo test --test pov_crosscheck_bake -- --include-ignored

use spektral::bake::{self, BakeOptions};
use spektral::film::stats;
use spektral::ir::{self, PixelFormat, SpectrumDesc, Texture};
use spektral::render::{self, RenderOptions};
use std::path::{Path, PathBuf};
use std::process::Command;

#[path = "common/pov_check.rs"]
mod pov_check;
use pov_check::mitsuba_python;

const SCENE: &str = "scenes/pov-baked.pov";
const BLOCK: usize = 4;

fn defines(w: u32, h: u32) -> Vec<(String, String)> {
    vec![
        ("width".into(), w.to_string()),
        ("height".into(), h.to_string()),
    ]
}

fn tmp_dir(what: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("spektral-bake-{}-{what}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The first reflectance texture of a shape's BSDF.
fn first_texture(s: &ir::Shape) -> Option<Texture> {
    let mut found = None;
    s.bsdf.as_ref()?.visit(&mut |i| {
        if let ir::visit::Item::Spectrum(SpectrumDesc::Texture(t), ir::visit::Role::Reflectance) = i
        {
            if found.is_none() {
                found = Some((**t).clone());
            }
        }
    });
    found
}

fn encode(c: f64) -> f64 {
    spektral::spectral::color::srgb_encode(c.clamp(0.0, 1.0) as f32) as f64
}

/// Parses `v` and `vt` lines of an atlas OBJ (three corners a triangle, in order).
fn obj_corners(text: &str) -> (Vec<glam::DVec3>, Vec<[f64; 2]>) {
    let (mut v, mut vt) = (Vec::new(), Vec::new());
    for l in text.lines() {
        let f: Vec<f64> = l
            .split_whitespace()
            .skip(1)
            .filter_map(|x| x.parse().ok())
            .collect();
        if l.starts_with("v ") {
            v.push(glam::DVec3::new(f[0], f[1], f[2]));
        } else if l.starts_with("vt ") {
            // Mitsuba's OBJ reader flips v.
            vt.push([f[0], 1.0 - f[1]]);
        }
    }
    (v, vt)
}

#[test]
fn baked_texels_are_the_pattern_at_their_points() {
    let (w, h) = (96, 72);
    let original = spektral::load_scene(Path::new(SCENE), &defines(w, h)).unwrap();
    let mut scene = original.clone();
    let dir = tmp_dir("texels");
    let out = dir.join("baked.xml");
    let t0 = std::time::Instant::now();
    let baked = bake::bake(&mut scene, &out, &BakeOptions::default()).unwrap();
    let seconds = t0.elapsed().as_secs_f64();
    let texels: u64 = baked
        .bitmaps
        .iter()
        .map(|b| b.width as u64 * b.height as u64)
        .sum();
    eprintln!(
        "baked {} bitmaps, {texels} texels in {seconds:.2}s: {:?}",
        baked.bitmaps.len(),
        baked
            .bitmaps
            .iter()
            .map(|b| (b.width, b.height, b.charts))
            .collect::<Vec<_>>()
    );
    // The floor, two spheres, the box and the lathe.
    assert_eq!(baked.bitmaps.len(), 5, "{:?}", baked.notes);
    assert!(
        baked
            .bitmaps
            .iter()
            .all(|b| (16..=4096).contains(&b.width) && (16..=4096).contains(&b.height))
    );
    assert!(
        baked
            .notes
            .iter()
            .all(|n| n.contains("texels per scene unit") && n.contains("as Mitsuba holds it")),
        "{:?}",
        baked.notes
    );
    let images = bake::eval::Images::default();
    let file = |p: &Path| -> &[u8] {
        let name = p.file_name().unwrap();
        &baked
            .files
            .iter()
            .find(|(f, _)| f.as_os_str() == name)
            .unwrap_or_else(|| panic!("{} not among the baked files", p.display()))
            .1
    };
    let (mut checked, mut across, mut worst) = (0usize, 0usize, 0.0f64);
    for (before, after) in original.shapes.iter().zip(&scene.shapes) {
        let Some(pattern) = first_texture(before) else {
            continue;
        };
        let Some(Texture::Bitmap { path, .. }) = first_texture(after) else {
            panic!("a patterned shape at {} was not baked", before.span);
        };
        let img = image::load_from_memory(file(&path)).unwrap().to_rgb8();
        let (bw, bh) = (img.width() as usize, img.height() as usize);
        let texel = |i: usize, j: usize| {
            img.get_pixel(i as u32, j as u32)
                .0
                .map(|v| v as f64 / 255.0)
        };
        // A texel holds the pigment's mean over its footprint: where the pigment is one
        // colour over the texel, that colour; across an edge of the pattern, the mean (here
        // over a 16×16 grid: within an eighth of the colours' spread of the bake's own
        // 32-point mean, and never outside them).
        let mut check = |i: usize, j: usize, at: &dyn Fn(f64, f64) -> glam::DVec3| {
            let n = 16;
            let samples: Vec<[f64; 3]> = (0..n * n)
                .map(|k| {
                    let (sx, sy) = ((k % n) as f64 + 0.5, (k / n) as f64 + 0.5);
                    let p = at(i as f64 + sx / n as f64, j as f64 + sy / n as f64);
                    bake::eval::rgb_at(&pattern, p, &images)
                })
                .collect();
            let got = texel(i, j);
            let centre = at(i as f64 + 0.5, j as f64 + 0.5);
            if samples.iter().all(|s| s == &samples[0]) {
                let want = samples[0].map(encode);
                for k in 0..3 {
                    let d = (got[k] - want[k]).abs();
                    worst = worst.max(d);
                    assert!(
                        d <= 0.6 / 255.0,
                        "{}: texel ({i}, {j}) is {got:?}, the pattern over it is {want:?} (sRGB) at {centre}",
                        before.span
                    );
                }
                checked += 1;
            } else {
                let got = got.map(|c| spektral::spectral::color::srgb_decode(c as f32) as f64);
                let size = (at(i as f64 + 1.0, j as f64) - at(i as f64, j as f64))
                    .length()
                    .max((at(i as f64, j as f64 + 1.0) - at(i as f64, j as f64)).length());
                let coarse = size > 0.1;
                let mut spread = 0.0f64;
                for k in 0..3 {
                    let (lo, hi) = samples
                        .iter()
                        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), s| {
                            (a.min(s[k]), b.max(s[k]))
                        });
                    spread = spread.max(hi - lo);
                    let mean = samples.iter().map(|s| s[k]).sum::<f64>() / samples.len() as f64;
                    // The PNG's 8 bits, and a step too small for the bake to average
                    // (its centre value then stands).
                    let slack = 0.006;
                    let tol = if coarse {
                        // Far charts of a few texels over many units (what the camera
                        // cannot see, the floor's horizon): their centres may all miss an
                        // edge between them; only the colours' bounds hold.
                        hi - lo
                    } else if hi - lo <= 2.0 * bake::footprint::EDGE {
                        hi - lo
                    } else {
                        (hi - lo) / 8.0
                    };
                    assert!(
                        (got[k] - mean).abs() <= tol + slack
                            && got[k] >= lo - slack
                            && got[k] <= hi + slack,
                        "{}: texel ({i}, {j}) is {got:?} (linear), the pattern's mean over it {mean} (from {lo} to {hi}) in channel {k}, at {centre}",
                        before.span
                    );
                }
                if spread > 0.2 && !coarse {
                    across += 1;
                }
            }
        };
        match &after.kind {
            ir::ShapeKind::Sphere => {
                // Texels spread over the image, each over its footprint in Mitsuba's
                // sphere uv.
                let at = |x: f64, y: f64| {
                    let (u, v) = (x / bw as f64, y / bh as f64);
                    let (phi, theta) = (std::f64::consts::TAU * u, std::f64::consts::PI * v);
                    let local = glam::DVec3::new(
                        theta.sin() * phi.cos(),
                        theta.sin() * phi.sin(),
                        theta.cos(),
                    );
                    after.to_world.transform_point3(local)
                };
                for (i, j) in [
                    (0, 0),
                    (bw / 3, bh / 2),
                    (bw - 1, bh / 5),
                    (bw / 2, bh - 1),
                    (7, 9),
                ] {
                    check(i, j, &at);
                }
            }
            ir::ShapeKind::Obj { path, .. } => {
                let text = String::from_utf8(file(path).to_vec()).unwrap();
                let (v, vt) = obj_corners(&text);
                assert_eq!(v.len(), vt.len());
                let n = v.len() / 3;
                for t in (0..16).map(|k| k * (n - 1) / 15) {
                    let (p, uv) = (&v[3 * t..3 * t + 3], &vt[3 * t..3 * t + 3]);
                    // The point at atlas texel coordinates (x, y), by the triangle's plane.
                    let (e1, e2) = (
                        [uv[1][0] - uv[0][0], uv[1][1] - uv[0][1]],
                        [uv[2][0] - uv[0][0], uv[2][1] - uv[0][1]],
                    );
                    let det = e1[0] * e2[1] - e1[1] * e2[0];
                    let bary = |x: f64, y: f64| {
                        let r = [x / bw as f64 - uv[0][0], y / bh as f64 - uv[0][1]];
                        (
                            (r[0] * e2[1] - r[1] * e2[0]) / det,
                            (e1[0] * r[1] - e1[1] * r[0]) / det,
                        )
                    };
                    let at = |x: f64, y: f64| {
                        let (b1, b2) = bary(x, y);
                        after
                            .to_world
                            .transform_point3(p[0] + (p[1] - p[0]) * b1 + (p[2] - p[0]) * b2)
                    };
                    // The row of texels through the triangle's centroid, those wholly inside
                    // the triangle.
                    let c = [0, 1].map(|k| (uv[0][k] + uv[1][k] + uv[2][k]) / 3.0);
                    let (ci, j) = ((c[0] * bw as f64) as usize, (c[1] * bh as f64) as usize);
                    let inside = |x: f64, y: f64| {
                        let (b1, b2) = bary(x, y);
                        b1 >= -1e-9 && b2 >= -1e-9 && b1 + b2 <= 1.0 + 1e-9
                    };
                    let row = (0..bw).filter(|&i| {
                        [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (1.0, 1.0)]
                            .iter()
                            .all(|(dx, dy)| inside(i as f64 + dx, j as f64 + dy))
                    });
                    let row: Vec<usize> = row.collect();
                    assert!(
                        row.contains(&ci),
                        "triangle {t}'s centroid texel is not inside it"
                    );
                    for i in row {
                        check(i, j, &at);
                    }
                }
            }
            k => panic!("unexpected baked shape {k:?}"),
        }
    }
    eprintln!(
        "{checked} texels of one colour checked, worst difference {:.2}/255 (sRGB); {across} texels across a pattern edge",
        worst * 255.0
    );
    assert!(checked >= 20, "only {checked} texels checked");
    // The floor's checker and the vase's stripes have edges: some rows cross them.
    assert!(across >= 4, "only {across} texels across an edge checked");
}

/// Per-pixel means and variances of the mean (linear RGB) from `batches` batches.
struct Estimate {
    mean: Vec<f64>,
    var: Vec<f64>,
}

fn render_spektral(scene: &ir::Scene, spp: u32, batches: u32, seed: u64) -> Estimate {
    let world = render::bind(scene).unwrap_or_else(|e| panic!("{e}"));
    let r = render::render(
        &world,
        &RenderOptions {
            spp,
            seed,
            batches,
            progress: false,
        },
    );
    let (_, mean) = r.image.develop(PixelFormat::Rgb);
    let (_, var) = r.image.develop_variance(PixelFormat::Rgb);
    Estimate {
        mean: mean.iter().flatten().map(|&v| v as f64).collect(),
        var: var.iter().flatten().map(|&v| v as f64).collect(),
    }
}

/// Block means and their variances (pixels independent under the box filter).
fn blocks(e: &Estimate, w: usize, h: usize) -> Estimate {
    let (bw, bh) = (w / BLOCK, h / BLOCK);
    let n = (BLOCK * BLOCK) as f64;
    let mut out = Estimate {
        mean: vec![0.0; bw * bh * 3],
        var: vec![0.0; bw * bh * 3],
    };
    for y in 0..bh * BLOCK {
        for x in 0..bw * BLOCK {
            let b = (y / BLOCK) * bw + x / BLOCK;
            for c in 0..3 {
                out.mean[3 * b + c] += e.mean[3 * (y * w + x) + c] / n;
                out.var[3 * b + c] += e.var[3 * (y * w + x) + c] / (n * n);
            }
        }
    }
    out
}

/// The block test and a line of numbers: rejected blocks, and the mean relative
/// difference of the block means (the pattern's agreement).
fn compare(a: &Estimate, ka: u32, b: &Estimate, kb: u32) -> (bool, String) {
    let v = stats::value_test(&a.mean, &a.var, Some(ka), &b.mean, &b.var, Some(kb));
    // The worst blocks, for a failure's message.
    let mut z: Vec<(f64, usize)> = (0..a.mean.len())
        .map(|i| {
            (
                (a.mean[i] - b.mean[i]).abs() / (a.var[i] + b.var[i]).sqrt(),
                i,
            )
        })
        .collect();
    z.sort_by(|x, y| y.0.total_cmp(&x.0));
    let worst: Vec<String> = z[..3]
        .iter()
        .map(|&(z, i)| {
            format!(
                "block {} channel {}: {:.4} vs {:.4} (z {z:.1})",
                i / 3,
                i % 3,
                a.mean[i],
                b.mean[i]
            )
        })
        .collect();
    let rel: f64 = a
        .mean
        .iter()
        .zip(&b.mean)
        .map(|(x, y)| (x - y).abs() / (y.abs() + 0.01))
        .sum::<f64>()
        / a.mean.len() as f64;
    (
        v.passed,
        format!(
            "{} of {} block values rejected (allowed {}, α {:.2e}); mean relative block difference {:.4}; worst: {}",
            v.rejected,
            v.n,
            v.allowed,
            v.alpha,
            rel,
            worst.join(", ")
        ),
    )
}

/// The converted XML (baked unless `no_bake`) written into `dir`.
fn convert(pov_scene: &ir::Scene, dir: &Path, no_bake: bool) -> PathBuf {
    let mut scene = pov_scene.clone();
    let xml = dir.join("baked.xml");
    let baked = if no_bake {
        bake::Baked::default()
    } else {
        bake::bake(&mut scene, &xml, &BakeOptions::default()).unwrap_or_else(|e| panic!("{e}"))
    };
    let mut e =
        spektral::format::mitsuba::to_mitsuba_xml(&scene, &xml).unwrap_or_else(|e| panic!("{e}"));
    assert!(
        e.xml.contains("<rfilter type=\"box\"") || e.xml.contains("type=\"box\""),
        "the block variances assume a box filter:\n{}",
        e.xml
    );
    e.files.extend(baked.files);
    e.write(&xml).unwrap();
    xml
}

#[test]
fn spektral_renders_the_baked_xml_as_the_pov() {
    let (w, h) = (64usize, 48usize);
    let pov = spektral::load_scene(Path::new(SCENE), &defines(w as u32, h as u32)).unwrap();
    let k = 32;
    let ours = blocks(&render_spektral(&pov, 8 * k, k, 1), w, h);
    let mut lines = Vec::new();
    for no_bake in [false, true] {
        let dir = tmp_dir(if no_bake { "rt-average" } else { "rt-baked" });
        let xml = convert(&pov, &dir, no_bake);
        let back = spektral::load_scene(&xml, &[]).unwrap_or_else(|e| panic!("{e}"));
        let theirs = blocks(&render_spektral(&back, 8 * k, k, 2), w, h);
        let (passed, line) = compare(&ours, k, &theirs, k);
        eprintln!(
            "{}: {line}",
            if no_bake { "average colours" } else { "baked" }
        );
        lines.push(line);
        assert_eq!(
            passed,
            !no_bake,
            "{}: {}",
            if no_bake {
                "the average-colour translation passed the block test (the test cannot see patterns)"
            } else {
                "spektral's render of the baked XML differs from the .pov's"
            },
            lines.join("\n")
        );
    }
}

#[test]
#[ignore = "needs Mitsuba in .venv or /work/venv (or SPEKTRAL_MITSUBA_PYTHON; .ci/run runs it); run with cargo test --test pov_crosscheck_bake -- --include-ignored"]
fn mitsuba_renders_the_baked_xml_as_the_pov() {
    let python = mitsuba_python();
    let (w, h) = (64usize, 48usize);
    let pov = spektral::load_scene(Path::new(SCENE), &defines(w as u32, h as u32)).unwrap();
    let dir = tmp_dir("mitsuba");
    let xml = convert(&pov, &dir, false);
    let (k_mi, spp_mi) = (16u32, 16u32);
    let out = Command::new(&python)
        .arg("tests/pov_mitsuba_render.py")
        .arg(&xml)
        .arg(&dir)
        .arg(k_mi.to_string())
        .arg(spp_mi.to_string())
        .arg("0")
        .output()
        .unwrap_or_else(|e| panic!("cannot run {}: {e}", python.display()));
    assert!(
        out.status.success(),
        "Mitsuba render of {} failed:\n{}",
        xml.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    let read = |f: &str| {
        let img = spektral::image::read_exr(&dir.join(f)).unwrap_or_else(|e| panic!("{e}"));
        let [r, g, b] = img.rgb().unwrap_or_else(|e| panic!("{e}"));
        (0..r.len())
            .flat_map(|i| [r[i] as f64, g[i] as f64, b[i] as f64])
            .collect::<Vec<f64>>()
    };
    let mitsuba = blocks(
        &Estimate {
            mean: read("mean.exr"),
            var: read("var.exr"),
        },
        w,
        h,
    );
    let k = 32;
    let ours = blocks(&render_spektral(&pov, 16 * k, k, 1), w, h);
    let (passed, line) = compare(&ours, k, &mitsuba, k_mi);
    eprintln!("Mitsuba's render of the baked XML against spektral's of the .pov: {line}");
    assert!(passed, "{line}");
}
