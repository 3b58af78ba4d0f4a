//! A baked bitmap as file bytes: 8-bit sRGB PNG (Mitsuba decodes it as sRGB) when every
//! value lies in [0, 1], else linear float OpenEXR.

use exr::prelude::*;

/// Whether every channel lies in [0, 1], so an 8-bit sRGB PNG holds the bitmap.
pub fn fits_png(texels: &[[f32; 3]]) -> bool {
    texels.iter().flatten().all(|&c| (0.0..=1.0).contains(&c))
}

pub fn png(width: u32, height: u32, texels: &[[f32; 3]]) -> std::result::Result<Vec<u8>, String> {
    use image::ImageEncoder;
    let mut bytes = Vec::with_capacity(texels.len() * 3);
    for t in texels {
        for &c in t {
            let v = crate::spectral::color::srgb_encode(c.clamp(0.0, 1.0));
            bytes.push((v * 255.0 + 0.5).clamp(0.0, 255.0) as u8);
        }
    }
    let mut out = Vec::new();
    image::codecs::png::PngEncoder::new(&mut out)
        .write_image(&bytes, width, height, image::ExtendedColorType::Rgb8)
        .map_err(|e| e.to_string())?;
    Ok(out)
}

pub fn exr(width: u32, height: u32, texels: &[[f32; 3]]) -> std::result::Result<Vec<u8>, String> {
    let channel = |name: &str, k: usize| {
        AnyChannel::new(
            name,
            FlatSamples::F32(texels.iter().map(|t| t[k].max(0.0)).collect()),
        )
    };
    let channels: Vec<AnyChannel<FlatSamples>> =
        vec![channel("B", 2), channel("G", 1), channel("R", 0)];
    let layer = Layer::new(
        (width as usize, height as usize),
        LayerAttributes::default(),
        Encoding::SMALL_LOSSLESS,
        AnyChannels::sort(channels.into()),
    );
    let mut out = std::io::Cursor::new(Vec::new());
    Image::from_layer(layer)
        .write()
        .to_buffered(&mut out)
        .map_err(|e| e.to_string())?;
    Ok(out.into_inner())
}
