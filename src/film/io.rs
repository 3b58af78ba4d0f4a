//! Writing image files (reading them is `crate::image`'s). `write_exr` and `write_png` write
//! a temporary file beside their target and rename it over the target only when complete,
//! so a failed write never destroys a good image; `exr_to` and `png_to` write straight to a
//! path, for a run whose outputs are one `files::Outputs` transaction.

use crate::files;
use exr::prelude::*;
use std::path::Path;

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
    files::write_atomically(path, "image", |tmp| {
        exr_to(tmp, width, height, names, rows, half)
    })
}

/// [`write_exr`] without the temporary: writes `path` directly.
pub fn exr_to(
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
    image.write().to_file(path).map_err(|e| e.to_string())
}

/// Writes 8-bit sRGB-encoded PNG from linear sRGB values (clamped to [0, 1]).
pub fn write_png(
    path: &Path,
    width: u32,
    height: u32,
    linear_rgb: &[[f32; 3]],
) -> std::result::Result<(), String> {
    files::write_atomically(path, "image", |tmp| png_to(tmp, width, height, linear_rgb))
}

/// [`write_png`] without the temporary: writes `path` directly.
pub fn png_to(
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
    img.save_with_format(path, image::ImageFormat::Png)
        .map_err(|e| e.to_string())
}
