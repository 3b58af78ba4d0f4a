//! Writing image files (reading them is `crate::image`'s). Every output is written to a temporary file beside its target and renamed
//! over it only when complete, so a failed write never destroys a good image.

use exr::prelude::*;
use std::path::{Path, PathBuf};

/// Writes `rows` (one Vec per pixel, row-major from the top) as an EXR with the given
/// channel names, float32 or float16.
pub fn write_exr(
    path: &Path,
    width: u32,
    height: u32,
    names: &[&str],
    rows: &[Vec<f32>],
    half: bool,
) -> std::result::Result<(), String> {
    let n = (width * height) as usize;
    if rows.len() != n {
        return Err(format!(
            "internal: {} pixels for a {width}×{height} image",
            rows.len()
        ));
    }
    let channels: Vec<AnyChannel<FlatSamples>> = names
        .iter()
        .enumerate()
        .map(|(c, name)| {
            let values: Vec<f32> = rows.iter().map(|r| r[c]).collect();
            let samples = if half {
                FlatSamples::F16(values.iter().map(|&v| f16::from_f32(v)).collect())
            } else {
                FlatSamples::F32(values)
            };
            AnyChannel::new(*name, samples)
        })
        .collect();
    let layer = Layer::new(
        (width as usize, height as usize),
        LayerAttributes::default(),
        Encoding::SMALL_LOSSLESS,
        AnyChannels::sort(channels.into()),
    );
    let image = Image::from_layer(layer);
    atomic_write(path, |tmp| {
        image.write().to_file(tmp).map_err(|e| e.to_string())
    })
}

/// Writes 8-bit sRGB-encoded PNG from linear sRGB values (clamped to [0, 1]).
pub fn write_png(
    path: &Path,
    width: u32,
    height: u32,
    linear_rgb: &[[f32; 3]],
) -> std::result::Result<(), String> {
    let mut bytes = Vec::with_capacity(linear_rgb.len() * 3);
    for p in linear_rgb {
        for &c in p {
            let v = if c.is_finite() {
                crate::spectral::color::srgb_encode(c.clamp(0.0, 1.0))
            } else {
                0.0
            };
            bytes.push((v * 255.0 + 0.5).clamp(0.0, 255.0) as u8);
        }
    }
    let img = image::RgbImage::from_raw(width, height, bytes).ok_or("internal: PNG buffer size")?;
    atomic_write(path, |tmp| {
        img.save_with_format(tmp, image::ImageFormat::Png)
            .map_err(|e| e.to_string())
    })
}

fn atomic_write(
    path: &Path,
    write: impl FnOnce(&Path) -> std::result::Result<(), String>,
) -> std::result::Result<(), String> {
    let tmp = temp_path(path);
    match write(&tmp) {
        Ok(()) => std::fs::rename(&tmp, path).map_err(|e| {
            let _ = std::fs::remove_file(&tmp);
            format!(
                "cannot move the finished image to '{}': {e}",
                path.display()
            )
        }),
        Err(e) => {
            let _ = std::fs::remove_file(&tmp);
            Err(format!("cannot write '{}': {e}", path.display()))
        }
    }
}

fn temp_path(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    path.with_file_name(format!(".{name}.{}.tmp", std::process::id()))
}
