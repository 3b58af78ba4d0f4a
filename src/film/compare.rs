//! `spektral compare`: two EXR images (and optionally the variances of their means) side by
//! side: relMSE, MAE and mean bias per channel, the per-value test, a false-colour error map.

use super::stats;
use crate::image::{ExrImage, read_exr};
use std::fmt::Write as _;
use std::path::Path;

pub struct ChannelReport {
    pub name: String,
    pub relmse: f64,
    pub mae: f64,
    /// mean(a) − mean(b)
    pub bias: f64,
    pub mean_a: f64,
    pub mean_b: f64,
}

pub struct CompareReport {
    pub width: u32,
    pub height: u32,
    pub channels: Vec<ChannelReport>,
    /// Present when both variances were given.
    pub value_test: Option<stats::ValueTestReport>,
    pub relmse: f64,
}

fn load(path: &Path, what: &str) -> Result<ExrImage, String> {
    if !path.exists() {
        return Err(format!("{what} '{}' does not exist", path.display()));
    }
    // Only the magic number: the EXR reader checks the header's size before the pixels.
    let magic = crate::files::read_head(path, 4, what)?;
    if magic.len() < 4 || magic[..4] != [0x76, 0x2f, 0x31, 0x01] {
        return Err(format!(
            "{what} '{}' is not an OpenEXR file",
            path.display()
        ));
    }
    read_exr(path)
}

fn same_shape(a: &ExrImage, b: &ExrImage, an: &str, bn: &str) -> Result<(), String> {
    if (a.width, a.height) != (b.width, b.height) {
        return Err(format!(
            "{an} is {}×{} but {bn} is {}×{}",
            a.width, a.height, b.width, b.height
        ));
    }
    let names = |i: &ExrImage| i.channels.iter().map(|c| c.0.clone()).collect::<Vec<_>>();
    if names(a) != names(b) {
        return Err(format!(
            "{an} has channels {} but {bn} has {}",
            names(a).join(","),
            names(b).join(",")
        ));
    }
    Ok(())
}

fn interleave(img: &ExrImage) -> Vec<f64> {
    let n = (img.width * img.height) as usize;
    (0..n)
        .flat_map(|i| img.channels.iter().map(move |c| c.1[i] as f64))
        .collect()
}

/// Compares `a` against `b`; variances, if given, must have the same size and channels.
pub fn compare_files(
    a: &Path,
    b: &Path,
    var_a: Option<&Path>,
    var_b: Option<&Path>,
) -> Result<CompareReport, String> {
    let ia = load(a, "image A")?;
    let ib = load(b, "image B")?;
    same_shape(&ia, &ib, "image A", "image B")?;
    let mut channels = Vec::new();
    for ((name, ca), (_, cb)) in ia.channels.iter().zip(&ib.channels) {
        let av: Vec<f64> = ca.iter().map(|&v| v as f64).collect();
        let bv: Vec<f64> = cb.iter().map(|&v| v as f64).collect();
        let n = av.len() as f64;
        let mean_a = av.iter().sum::<f64>() / n;
        let mean_b = bv.iter().sum::<f64>() / n;
        channels.push(ChannelReport {
            name: name.clone(),
            relmse: stats::relmse(&av, &bv),
            mae: av.iter().zip(&bv).map(|(x, y)| (x - y).abs()).sum::<f64>() / n,
            bias: mean_a - mean_b,
            mean_a,
            mean_b,
        });
    }
    let (fa, fb) = (interleave(&ia), interleave(&ib));
    let value_test = match (var_a, var_b) {
        (Some(va), Some(vb)) => {
            let iva = load(va, "variance of A")?;
            let ivb = load(vb, "variance of B")?;
            same_shape(&ia, &iva, "image A", "its variance")?;
            same_shape(&ib, &ivb, "image B", "its variance")?;
            Some(stats::value_test(
                &fa,
                &interleave(&iva),
                None,
                &fb,
                &interleave(&ivb),
                None,
            ))
        }
        (None, None) => None,
        _ => return Err("give both --var-a and --var-b, or neither".into()),
    };
    Ok(CompareReport {
        width: ia.width,
        height: ia.height,
        relmse: stats::relmse(&fa, &fb),
        channels,
        value_test,
    })
}

impl CompareReport {
    pub fn to_text(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(
            s,
            "{}×{}, relMSE {:.4e}",
            self.width, self.height, self.relmse
        );
        let _ = writeln!(
            s,
            "{:<8} {:>12} {:>12} {:>12} {:>12} {:>12}",
            "channel", "mean A", "mean B", "bias", "MAE", "relMSE"
        );
        for c in &self.channels {
            let _ = writeln!(
                s,
                "{:<8} {:>12.6} {:>12.6} {:>12.4e} {:>12.4e} {:>12.4e}",
                c.name, c.mean_a, c.mean_b, c.bias, c.mae, c.relmse
            );
        }
        if let Some(v) = &self.value_test {
            let _ = writeln!(
                s,
                "per-value test (Šidák α = {:.3e}): {} of {} values rejected, {} allowed, {:.3}% pass → {}",
                v.alpha,
                v.rejected,
                v.n,
                v.allowed,
                100.0 * (1.0 - v.rejected as f64 / v.n as f64),
                if v.passed { "PASS" } else { "FAIL" }
            );
        }
        s
    }
}

/// A false-colour map of the relative error per pixel (mean over channels of
/// (a − b)/(|b| + 0.1)): blue where A is darker, red where brighter, full colour at ±10%.
pub fn error_map(a: &Path, b: &Path, out: &Path) -> Result<(), String> {
    let (w, h, px) = error_map_pixels(a, b)?;
    super::io::write_png(out, w, h, &px)
}

/// [`error_map`]'s pixels (width, height, linear RGB), for a caller that writes them itself.
pub fn error_map_pixels(a: &Path, b: &Path) -> Result<(u32, u32, Vec<[f32; 3]>), String> {
    let ia = load(a, "image A")?;
    let ib = load(b, "image B")?;
    same_shape(&ia, &ib, "image A", "image B")?;
    let n = (ia.width * ia.height) as usize;
    let px: Vec<[f32; 3]> = (0..n)
        .map(|i| {
            let e = ia
                .channels
                .iter()
                .zip(&ib.channels)
                .map(|(ca, cb)| (ca.1[i] - cb.1[i]) / (cb.1[i].abs() + 0.1))
                .sum::<f32>()
                / ia.channels.len() as f32;
            let t = (e / 0.1).clamp(-1.0, 1.0);
            if t >= 0.0 {
                [t, 0.0, 0.0]
            } else {
                [0.0, 0.0, -t]
            }
        })
        .collect();
    Ok((ia.width, ia.height, px))
}
