//! Helpers shared by the POV-Ray cross-checks: luminance, mask overlap, a picture of where
//! two masks differ, and numbers POV-Ray printed with `#debug`.

use std::path::Path;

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
