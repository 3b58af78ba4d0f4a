//! Helpers shared by the POV-Ray cross-checks: luminance, mask overlap, a picture of where
//! two masks differ, numbers POV-Ray printed with `#debug`, and both renderers' images of
//! one scene file.
#![allow(dead_code)]

use spektral::ir::PixelFormat;
use spektral::render::{self, RenderOptions};
use std::path::{Path, PathBuf};
use std::process::Command;

pub const POVRAY_MISSING: &str = "POV-Ray is not on PATH: install it with `apt-get install -y povray` (this test needs it; it is never skipped)";

/// A fresh scratch folder for one check of one suite. Debian's povray.conf lets POV-Ray read
/// and write under /tmp and the working directory.
pub fn tmp_dir(suite: &str, what: &str) -> PathBuf {
    let d = PathBuf::from("/tmp").join(format!(
        "spektral-pov-xcheck-{suite}-{}-{what}",
        std::process::id()
    ));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Runs POV-Ray on `pov` (copied into `dir`) at w×h with linear output and `extra`
/// options; returns the PNG's path.
pub fn povray_png(
    dir: &Path,
    pov: &Path,
    w: u32,
    h: u32,
    extra: &[&str],
) -> Result<PathBuf, String> {
    let name = pov.file_name().unwrap().to_string_lossy().into_owned();
    let local = dir.join(&name);
    if pov != local {
        std::fs::copy(pov, &local).map_err(|e| e.to_string())?;
    }
    let png = local.with_extension("png");
    let out = Command::new("povray")
        .current_dir(dir)
        .arg(format!("+I{name}"))
        .arg(format!("+O{}", png.file_name().unwrap().to_string_lossy()))
        .arg(format!("+W{w}"))
        .arg(format!("+H{h}"))
        // Linear PNG values (POV-Ray 3.7 writes sRGB-encoded files by default).
        .args(["-D", "+FN", "-P", "-GA", "File_Gamma=1.0"])
        .args(extra)
        .output()
        .map_err(|e| format!("{POVRAY_MISSING} ({e})"))?;
    if !out.status.success() {
        return Err(format!(
            "povray failed on {name} ({}):\n{}",
            out.status,
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    Ok(png)
}

/// POV-Ray's render of `pov` at w×h with `extra` options as linear RGB, three numbers a
/// pixel.
pub fn povray_rgb_with(dir: &Path, pov: &Path, w: u32, h: u32, extra: &[&str]) -> Vec<f64> {
    let png = povray_png(dir, pov, w, h, extra).unwrap_or_else(|e| panic!("{e}"));
    let img = image::open(&png)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", png.display()))
        .to_rgb32f();
    assert_eq!((img.width(), img.height()), (w, h), "{}", png.display());
    img.pixels().flat_map(|p| p.0.map(|v| v as f64)).collect()
}

/// POV-Ray's render of `pov` at w×h as linear RGB: every pixel that differs from a
/// neighbour supersampled on a fixed `grid`×`grid` pattern (`+AM1 +R`), so that a pixel is
/// its coverage, as in spektral's box-filtered render.
pub fn povray_rgb(dir: &Path, pov: &Path, w: u32, h: u32, grid: u32) -> Vec<f64> {
    povray_rgb_with(
        dir,
        pov,
        w,
        h,
        &["+A0.0", "+AM1", &format!("+R{grid}"), "-J"],
    )
}

/// spektral's render of the scene file at w×h: linear RGB, three numbers a pixel.
pub fn spektral_rgb(pov: &Path, w: u32, h: u32, spp: u32) -> Vec<f64> {
    let defines = [
        ("width".to_string(), w.to_string()),
        ("height".to_string(), h.to_string()),
    ];
    let scene = spektral::load_scene(pov, &defines).unwrap_or_else(|e| panic!("{e}"));
    let world = render::bind(&scene).unwrap_or_else(|e| panic!("{e}"));
    let r = render::render(
        &world,
        &RenderOptions {
            spp,
            seed: 7,
            batches: 2,
            progress: false,
        },
    );
    let (_, mean) = r.image.develop(PixelFormat::Rgb);
    mean.iter().flatten().map(|&v| v as f64).collect()
}

/// Rec. 709 luminance of linear RGB, three numbers a pixel.
pub fn luminance(rgb: &[f64]) -> Vec<f64> {
    rgb.chunks_exact(3)
        .map(|c| 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2])
        .collect()
}

/// Intersection over union of two masks, with the intersection and union counts.
pub fn iou(a: &[bool], b: &[bool]) -> (f64, usize, usize) {
    let inter = a.iter().zip(b).filter(|(x, y)| **x && **y).count();
    let union = a.iter().zip(b).filter(|(x, y)| **x || **y).count();
    (inter as f64 / union.max(1) as f64, inter, union)
}

/// Red: POV-Ray only, green: spektral only, white: both.
pub fn write_mask_png(path: &Path, w: u32, h: u32, a: &[bool], b: &[bool]) {
    let mut img = image::RgbImage::new(w, h);
    for (i, p) in img.pixels_mut().enumerate() {
        *p = match (a[i], b[i]) {
            (true, true) => image::Rgb([255, 255, 255]),
            (true, false) => image::Rgb([255, 0, 0]),
            (false, true) => image::Rgb([0, 255, 0]),
            _ => image::Rgb([0, 0, 0]),
        };
    }
    let _ = img.save(path);
}

/// The six numbers POV-Ray printed after `tag` (a `#debug` line of the check scene), with
/// the rest of that line for messages.
pub fn printed_six(text: &str, tag: &str) -> (String, Vec<f64>) {
    let line = text
        .lines()
        .find_map(|l| l.split(tag).nth(1))
        .unwrap_or_else(|| panic!("POV-Ray printed no {tag}:\n{text}"));
    let n: Vec<f64> = line
        .split_whitespace()
        .take(6)
        .map(|s| s.parse().unwrap())
        .collect();
    assert_eq!(n.len(), 6, "{line}");
    (line.to_string(), n)
}

/// The Python with Mitsuba 3 for the translation checks: `SPEKTRAL_MITSUBA_PYTHON`, else
/// `.venv` or `/work/venv`; never a silent skip.
pub fn mitsuba_python() -> PathBuf {
    if let Some(p) = std::env::var_os("SPEKTRAL_MITSUBA_PYTHON") {
        return PathBuf::from(p);
    }
    for p in [".venv/bin/python", "/work/venv/bin/python"] {
        if Path::new(p).exists() {
            return PathBuf::from(p);
        }
    }
    panic!(
        "no Python with Mitsuba 3: set SPEKTRAL_MITSUBA_PYTHON, or make .venv with `python3 reference/render.py --manifest-only` (it pip-installs mitsuba==3.9.1 and numpy); this test is never skipped"
    );
}

/// The mean RGB of each block of a `grid`×`grid` split of the image, row by row.
pub fn block_means(rgb: &[f64], w: u32, h: u32, grid: u32) -> Vec<[f64; 3]> {
    let mut out = Vec::new();
    for by in 0..grid {
        for bx in 0..grid {
            let (y0, y1) = (by * h / grid, (by + 1) * h / grid);
            let (x0, x1) = (bx * w / grid, (bx + 1) * w / grid);
            let mut sum = [0.0; 3];
            for y in y0..y1 {
                for x in x0..x1 {
                    let i = 3 * (y * w + x) as usize;
                    for c in 0..3 {
                        sum[c] += rgb[i + c];
                    }
                }
            }
            out.push(sum.map(|s| s / ((y1 - y0) * (x1 - x0)) as f64));
        }
    }
    out
}
