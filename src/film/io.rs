//! Image files. Every output is written to a temporary file beside its target and renamed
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

/// An EXR read back: channel names and planar float data.
pub struct ExrImage {
    pub width: u32,
    pub height: u32,
    pub channels: Vec<(String, Vec<f32>)>,
}

impl ExrImage {
    pub fn channel(&self, name: &str) -> Option<&[f32]> {
        self.channels
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| v.as_slice())
    }

    /// R, G, B planes (or an error naming what is there).
    pub fn rgb(&self) -> std::result::Result<[&[f32]; 3], String> {
        match (self.channel("R"), self.channel("G"), self.channel("B")) {
            (Some(r), Some(g), Some(b)) => Ok([r, g, b]),
            _ => Err(format!(
                "expected channels R, G, B; found {}",
                self.channels
                    .iter()
                    .map(|c| c.0.as_str())
                    .collect::<Vec<_>>()
                    .join(", ")
            )),
        }
    }
}

/// The largest EXR `read_exr` accepts (pixels × channels), checked from the header before
/// the pixels are read.
pub const MAX_EXR_VALUES: usize = 1 << 26;

/// Reads the first valid layer of an EXR. Malformed files are an error, never a panic or
/// an unbounded allocation: the header's size is checked first, and a panic inside the
/// decoder (found by fuzzing) is caught and reported.
pub fn read_exr(path: &Path) -> std::result::Result<ExrImage, String> {
    let bad = |e: String| format!("cannot read EXR '{}': {e}", path.display());
    let path_owned = path.to_path_buf();
    match std::panic::catch_unwind(move || read_exr_unguarded(&path_owned)) {
        Ok(result) => result,
        Err(_) => Err(bad("the file is malformed (the decoder gave up)".into())),
    }
}

fn read_exr_unguarded(path: &Path) -> std::result::Result<ExrImage, String> {
    let meta = exr::meta::MetaData::read_from_file(path, false)
        .map_err(|e| format!("cannot read EXR '{}': {e}", path.display()))?;
    for h in meta.headers.iter() {
        let values = h
            .layer_size
            .0
            .saturating_mul(h.layer_size.1)
            .saturating_mul(h.channels.list.len().max(1));
        if values > MAX_EXR_VALUES {
            return Err(format!(
                "EXR '{}' declares {}×{} pixels with {} channels, more than spektral reads ({MAX_EXR_VALUES} values)",
                path.display(),
                h.layer_size.0,
                h.layer_size.1,
                h.channels.list.len()
            ));
        }
    }
    let image = read()
        .no_deep_data()
        .largest_resolution_level()
        .all_channels()
        .first_valid_layer()
        .all_attributes()
        .from_file(path)
        .map_err(|e| format!("cannot read EXR '{}': {e}", path.display()))?;
    let size = image.layer_data.size;
    let channels = image
        .layer_data
        .channel_data
        .list
        .iter()
        .map(|c| {
            (
                c.name.to_string(),
                c.sample_data.values_as_f32().collect::<Vec<f32>>(),
            )
        })
        .collect();
    Ok(ExrImage {
        width: size.0 as u32,
        height: size.1 as u32,
        channels,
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
