//! The film: owns colour. Samples arrive as XYZ at a continuous film position and are
//! splatted through the reconstruction filter (Mitsuba's normalisation: Σ w·v / Σ w per
//! pixel). A render is K independent batches; the film keeps their mean and the per-pixel
//! variance of that mean, which the statistical image tests need.

pub mod compare;
mod filter;
pub mod io;
pub mod stats;

pub use filter::ReconstructionFilter;

use crate::raster::{ComponentFormat, Filter, PixelFormat};
use crate::spectral::{ceil_i32, color, floor_i32};

/// Channels accumulated per pixel: X, Y, Z, alpha, filter weight.
const ACC: usize = 5;

/// A block of the film (a tile plus the filter's border) owned by one worker.
pub struct Block {
    pub x0: i32,
    pub y0: i32,
    pub w: i32,
    pub h: i32,
    data: Vec<[f32; ACC]>,
}

impl Block {
    /// A block for pixels [x0, x0+w) × [y0, y0+h), grown by the filter's border.
    pub fn for_tile(x0: i32, y0: i32, w: i32, h: i32, filter: &ReconstructionFilter) -> Self {
        let b = filter.border() as i32;
        let (bw, bh) = (w + 2 * b, h + 2 * b);
        Block {
            x0: x0 - b,
            y0: y0 - b,
            w: bw,
            h: bh,
            data: vec![[0.0; ACC]; (bw * bh) as usize],
        }
    }

    /// Adds one sample at film position (px, py) (pixels, continuous).
    #[inline]
    pub fn splat(
        &mut self,
        filter: &ReconstructionFilter,
        px: f32,
        py: f32,
        xyz: [f32; 3],
        alpha: f32,
    ) {
        self.splat_scaled(filter, px, py, xyz, alpha, 1.0);
    }

    /// [`Block::splat`] with the filter weight times `scale` (adaptive sampling divides it
    /// by the sample's pixel count, so neighbours with more samples do not weigh more).
    /// The box filter's case inline (the render loop's splats of one sample then share
    /// their pixel's index), every other filter out of line.
    #[inline(always)]
    pub fn splat_scaled(
        &mut self,
        filter: &ReconstructionFilter,
        px: f32,
        py: f32,
        xyz: [f32; 3],
        alpha: f32,
        scale: f32,
    ) {
        if filter.is_box() {
            // The box filter of radius ½ puts the whole sample in its pixel.
            let (ix, iy) = (floor_i32(px), floor_i32(py));
            if ix >= self.x0 && iy >= self.y0 && ix < self.x0 + self.w && iy < self.y0 + self.h {
                let acc = &mut self.data[((iy - self.y0) * self.w + (ix - self.x0)) as usize];
                add(acc, xyz, alpha, scale);
            }
            return;
        }
        self.splat_filtered(filter, px, py, xyz, alpha, scale);
    }

    #[inline(never)]
    fn splat_filtered(
        &mut self,
        filter: &ReconstructionFilter,
        px: f32,
        py: f32,
        xyz: [f32; 3],
        alpha: f32,
        scale: f32,
    ) {
        let r = filter.radius();
        // Pixels whose centres (i + 0.5) lie within the radius of the sample.
        let xa = ceil_i32(px - 0.5 - r).max(self.x0);
        let xb = floor_i32(px - 0.5 + r).min(self.x0 + self.w - 1);
        let ya = ceil_i32(py - 0.5 - r).max(self.y0);
        let yb = floor_i32(py - 0.5 + r).min(self.y0 + self.h - 1);
        if xa > xb {
            return;
        }
        // A radius ≤ raster::MAX_FILTER_RADIUS covers at most 64 columns.
        let n = ((xb - xa + 1) as usize).min(64);
        let mut wx = [0.0f32; 64];
        for (k, w) in wx[..n].iter_mut().enumerate() {
            *w = filter.eval((xa + k as i32) as f32 + 0.5 - px);
        }
        for y in ya..=yb {
            let wy = filter.eval(y as f32 + 0.5 - py);
            if wy == 0.0 {
                continue;
            }
            // The row's pixels under the filter as one slice: one bounds check a row.
            let first = ((y - self.y0) * self.w + (xa - self.x0)) as usize;
            for (acc, &wxk) in self.data[first..first + n].iter_mut().zip(&wx[..n]) {
                let w = wxk * wy * scale;
                if w != 0.0 {
                    add(acc, xyz, alpha, w);
                }
            }
        }
    }
}

#[inline]
fn add(acc: &mut [f32; ACC], xyz: [f32; 3], alpha: f32, w: f32) {
    acc[0] += xyz[0] * w;
    acc[1] += xyz[1] * w;
    acc[2] += xyz[2] * w;
    acc[3] += alpha * w;
    acc[4] += w;
}

/// One batch's whole film: blocks are added into it in a fixed order (deterministic).
pub struct BatchImage {
    pub width: u32,
    pub height: u32,
    data: Vec<[f32; ACC]>,
}

impl BatchImage {
    pub fn new(width: u32, height: u32) -> Self {
        BatchImage {
            width,
            height,
            data: vec![[0.0; ACC]; (width * height) as usize],
        }
    }

    pub fn add_block(&mut self, b: &Block) {
        for by in 0..b.h {
            let y = b.y0 + by;
            if y < 0 || y >= self.height as i32 {
                continue;
            }
            for bx in 0..b.w {
                let x = b.x0 + bx;
                if x < 0 || x >= self.width as i32 {
                    continue;
                }
                let src = &b.data[(by * b.w + bx) as usize];
                let dst = &mut self.data[(y as u32 * self.width + x as u32) as usize];
                for c in 0..ACC {
                    dst[c] += src[c];
                }
            }
        }
    }

    /// Normalised XYZA of a pixel (0 where no sample landed).
    pub fn pixel(&self, i: usize) -> [f32; 4] {
        let a = &self.data[i];
        if a[4] > 0.0 {
            [a[0] / a[4], a[1] / a[4], a[2] / a[4], a[3] / a[4]]
        } else {
            [0.0; 4]
        }
    }
}

/// Statistics kept per pixel across batches: X, Y, Z, alpha and linear sRGB. RGB is kept
/// separately because its variance is not a function of the per-channel XYZ variances
/// (X, Y and Z are strongly correlated).
const STATS: usize = 7;

/// The developed result of a render: per pixel the mean over batches and the variance of
/// that mean.
#[derive(Clone, Debug)]
pub struct FilmImage {
    pub width: u32,
    pub height: u32,
    pub batches: u32,
    /// X, Y, Z, A, R, G, B.
    mean: Vec<[f64; STATS]>,
    /// Sum of squared deviations across batches (Welford's M2).
    m2: Vec<[f64; STATS]>,
    /// Each batch's image mean of every statistic, for the image-mean test.
    pub batch_means: Vec<[f64; STATS]>,
    /// When kept (a part of a split render): each batch's normalised XYZA per pixel, in
    /// batch order, exactly what [`FilmImage::add_batch`] consumed, so that replaying them
    /// elsewhere gives the same bits.
    pub kept: Option<Vec<Vec<[f32; 4]>>>,
}

impl FilmImage {
    pub fn new(width: u32, height: u32) -> Self {
        let n = (width * height) as usize;
        FilmImage {
            width,
            height,
            batches: 0,
            mean: vec![[0.0; STATS]; n],
            m2: vec![[0.0; STATS]; n],
            batch_means: Vec::new(),
            kept: None,
        }
    }

    /// A film that also keeps every batch's pixels (see [`FilmImage::kept`]).
    pub fn keeping_batches(width: u32, height: u32) -> Self {
        FilmImage {
            kept: Some(Vec::new()),
            ..FilmImage::new(width, height)
        }
    }

    pub fn add_batch(&mut self, b: &BatchImage) {
        if let Some(kept) = &mut self.kept {
            kept.push((0..self.mean.len()).map(|i| b.pixel(i)).collect());
        }
        self.add_pixels(|i| b.pixel(i));
    }

    /// Adds one batch given as its normalised XYZA per pixel (a batch read back from a part
    /// file); the same arithmetic as [`FilmImage::add_batch`].
    pub fn add_batch_pixels(&mut self, pixels: &[[f32; 4]]) {
        assert_eq!(
            pixels.len(),
            self.mean.len(),
            "a batch of another film size"
        );
        self.add_pixels(|i| pixels[i]);
    }

    fn add_pixels(&mut self, pixel: impl Fn(usize) -> [f32; 4]) {
        self.batches += 1;
        let k = self.batches as f64;
        let mut sum = [0.0f64; STATS];
        for i in 0..self.mean.len() {
            let v = pixel(i);
            let rgb = color::xyz_to_linear_srgb([v[0], v[1], v[2]]);
            let x = [v[0], v[1], v[2], v[3], rgb[0], rgb[1], rgb[2]];
            for c in 0..STATS {
                let x = x[c] as f64;
                sum[c] += x;
                let d = x - self.mean[i][c];
                self.mean[i][c] += d / k;
                self.m2[i][c] += d * (x - self.mean[i][c]);
            }
        }
        self.batch_means
            .push(sum.map(|s| s / self.mean.len() as f64));
    }

    /// Per batch, the image mean of each channel of `format`.
    pub fn batch_image_means(&self, format: PixelFormat) -> Vec<Vec<f32>> {
        self.batch_means.iter().map(|m| select(m, format)).collect()
    }

    /// Per-pixel mean XYZA.
    pub fn xyza(&self, i: usize) -> [f64; 4] {
        let m = &self.mean[i];
        [m[0], m[1], m[2], m[3]]
    }

    /// Channel names and per-pixel values in the film's pixel format, linear.
    pub fn develop(&self, format: PixelFormat) -> (Vec<&'static str>, Vec<Vec<f32>>) {
        (
            channel_names(format),
            self.mean.iter().map(|m| select(m, format)).collect(),
        )
    }

    /// The image's relMSE estimated from its own variance: the mean over pixels and the
    /// channels of `format` of var / (max(mean² − var, 0) + 0.01) (design §5's relMSE
    /// against the limit, whose square mean² − var estimates); infinite with fewer than
    /// two batches.
    pub fn estimated_relmse(&self, format: PixelFormat) -> f64 {
        let k = self.batches as f64;
        if k < 2.0 || self.mean.is_empty() {
            return f64::INFINITY;
        }
        let channels = select(&[0.0; STATS], format).len();
        let idx: Vec<usize> = (0..STATS)
            .filter(|&c| {
                let mut probe = [0.0; STATS];
                probe[c] = 1.0;
                select(&probe, format).contains(&1.0)
            })
            .collect();
        let sum: f64 = self
            .mean
            .iter()
            .zip(&self.m2)
            .map(|(m, m2)| {
                idx.iter()
                    .map(|&c| {
                        let var = m2[c] / (k - 1.0) / k;
                        // mean² − var estimates the limit's square without the noise's
                        // part (mean² alone would shrink the term where noise dominates).
                        var / ((m[c] * m[c] - var).max(0.0) + 0.01)
                    })
                    .sum::<f64>()
            })
            .sum();
        sum / (self.mean.len() * channels) as f64
    }

    /// The variance of the per-pixel mean (sample variance over batches divided by their
    /// count) in the same channels; NaN with fewer than two batches.
    pub fn develop_variance(&self, format: PixelFormat) -> (Vec<&'static str>, Vec<Vec<f32>>) {
        let k = self.batches as f64;
        let rows = self
            .m2
            .iter()
            .map(|m| {
                let var = if k < 2.0 {
                    [f64::NAN; STATS]
                } else {
                    m.map(|v| v / (k - 1.0) / k)
                };
                select(&var, format)
            })
            .collect();
        (channel_names(format), rows)
    }
}

/// The channels of `format` out of a [X, Y, Z, A, R, G, B] record.
fn select(v: &[f64; STATS], format: PixelFormat) -> Vec<f32> {
    let idx: &[usize] = match format {
        PixelFormat::Rgb => &[4, 5, 6],
        PixelFormat::Rgba => &[4, 5, 6, 3],
        PixelFormat::Xyz => &[0, 1, 2],
        PixelFormat::Xyza => &[0, 1, 2, 3],
        PixelFormat::Luminance => &[1],
        PixelFormat::LuminanceAlpha => &[1, 3],
    };
    idx.iter().map(|&i| v[i] as f32).collect()
}

pub fn channel_names(format: PixelFormat) -> Vec<&'static str> {
    match format {
        PixelFormat::Rgb => vec!["R", "G", "B"],
        PixelFormat::Rgba => vec!["R", "G", "B", "A"],
        PixelFormat::Xyz => vec!["X", "Y", "Z"],
        PixelFormat::Xyza => vec!["X", "Y", "Z", "A"],
        PixelFormat::Luminance => vec!["Y"],
        PixelFormat::LuminanceAlpha => vec!["Y", "A"],
    }
}

/// Linear sRGB of every pixel, for PNG output and comparisons.
pub fn to_linear_srgb(img: &FilmImage) -> Vec<[f32; 3]> {
    img.mean
        .iter()
        .map(|m| [m[4] as f32, m[5] as f32, m[6] as f32])
        .collect()
}

/// The memory a render's film needs, in bytes, counted over every per-pixel buffer: per
/// image (one, or four for Stokes S0–S3) the statistics kept across batches (mean and M2 of
/// every statistic, f64), one batch's accumulation and the workers' blocks (tiles of
/// `tile`² pixels grown by the filter's `border`), each batch's image means, and when the
/// result is written the developed rows of one output (`channels` f32 per pixel in a row of
/// its own), its EXR planes, the linear sRGB copy and the PNG bytes.
pub fn memory_bytes(
    pixels: u64,
    images: u64,
    channels: u64,
    batches: u64,
    tile: u32,
    border: u32,
) -> u64 {
    let (tile, border) = (tile.max(1) as u64, border as u64);
    let stats = 2 * STATS as u64 * 8;
    let acc = ACC as u64 * 4;
    let blocks = (acc * (tile + 2 * border).pow(2)).div_ceil(tile * tile);
    // A Vec per row: its header and its allocation (rounded up to 16 bytes).
    let row = 24 + (4 * channels).div_ceil(16) * 16;
    let per_pixel = images * (stats + acc + blocks) + row + 4 * channels + 12 + 3;
    pixels.saturating_mul(per_pixel).saturating_add(
        images
            .saturating_mul(batches)
            .saturating_mul(STATS as u64 * 8),
    )
}

/// The film a world renders to: its size in pixels, the channels and precision it is
/// written with, and the filter samples are splatted through.
#[derive(Clone, Debug, PartialEq)]
pub struct FilmSettings {
    /// The pixels rendered and written (a crop window's size).
    pub width: u32,
    pub height: u32,
    /// Also trace the ring of pixels just outside, whose filter reaches in (Mitsuba's
    /// `sample_border`).
    pub sample_border: bool,
    pub pixel_format: PixelFormat,
    pub component_format: ComponentFormat,
    pub filter: Filter,
}

impl FilmSettings {
    pub fn reconstruction_filter(&self) -> ReconstructionFilter {
        ReconstructionFilter::new(self.filter)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One sample splatted at film position (8.25, 8.7) (gaussian) and (3.25, 3.7) (tent):
    /// the weights Mitsuba 3.9.1's `ImageBlock.put` stores (printed from an ImageBlock with
    /// the default gaussian and tent filters; pixel (x, y)).
    #[test]
    fn splat_weights_match_mitsuba_image_block() {
        let cases: [(Filter, (f32, f32), &[((i32, i32), f32)]); 2] = [
            (
                Filter::Gaussian {
                    stddev: 0.5,
                    radius: 2.0,
                },
                (8.25, 8.7),
                &[
                    ((6, 7), 0.000_132_079_05),
                    ((7, 7), 0.024_469_746),
                    ((8, 7), 0.062_197_82),
                    ((9, 7), 0.003_299_836_3),
                    ((6, 8), 0.001_826_190_2),
                    ((7, 8), 0.338_330_8),
                    ((8, 8), 0.859_977_8),
                    ((9, 8), 0.045_625_165),
                    ((6, 9), 0.000_593_032_4),
                    ((7, 9), 0.109_868_7),
                    ((8, 9), 0.279_267),
                    ((9, 9), 0.014_816_201),
                    ((6, 10), 3.877_972_6e-6),
                    ((7, 10), 0.000_718_456_2),
                    ((8, 10), 0.001_826_190_2),
                    ((9, 10), 9.688_649e-5),
                ],
            ),
            (
                Filter::Tent { radius: 1.0 },
                (3.25, 3.7),
                &[
                    ((2, 3), 0.208_116_55),
                    ((3, 3), 0.624_349_6),
                    ((2, 4), 0.058_272_637),
                    ((3, 4), 0.174_817_9),
                ],
            ),
        ];
        for (kind, (px, py), want) in cases {
            let f = ReconstructionFilter::new(kind);
            let mut b = Block::for_tile(0, 0, 16, 16, &f);
            b.splat(&f, px, py, [1.0, 0.0, 0.0], 1.0);
            let mut n = 0;
            for y in b.y0..b.y0 + b.h {
                for x in b.x0..b.x0 + b.w {
                    let got = b.data[((y - b.y0) * b.w + (x - b.x0)) as usize][4];
                    let m = want.iter().find(|(p, _)| *p == (x, y)).map_or(0.0, |w| w.1);
                    // Mitsuba's exp is a few 1e-4 off the exact one (see filter.rs)
                    assert!(
                        (got - m).abs() <= 2e-3 * m.max(0.005),
                        "{kind:?}: pixel ({x}, {y}) weight {got}, Mitsuba {m}"
                    );
                    n += (got != 0.0) as usize;
                }
            }
            assert_eq!(n, want.len(), "{kind:?}: pixels touched");
        }
    }
}
