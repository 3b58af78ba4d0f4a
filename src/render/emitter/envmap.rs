//! Mitsuba's `envmap`: radiance from infinity, read from a latitude–longitude image.
//!
//! Conventions (Mitsuba 3's): in the emitter's frame a direction is
//! d = (sin φ sin θ, cos θ, −cos φ sin θ) with φ = 2π·u and θ = π·v; +y is up (the image's
//! top row), the image centre (u = ½) looks along +z, u = ¼ along +x. `to_world` turns that
//! frame. Texel (i, j) is a vertex of a bilinear grid at u = (i + ½)/W, v = j/(H − 1): the
//! first and last rows sit on the poles, and column W wraps to column 0.
//!
//! Spectra as in Mitsuba's spectral variants: each texel's linear RGB becomes Jakob–Hanika
//! coefficients of rgb/(2·max rgb) and the factor 2·max rgb; a lookup interpolates the four
//! sigmoid values and, separately, the four factors bilinearly, and multiplies both with
//! D65(λ)/98.997 and `scale`.
//!
//! Sampling: a piecewise-constant 2D distribution over the W × (H − 1) grid cells, each cell
//! weighted by the largest luminance of its four corners times its solid angle (this is
//! the sin θ factor, integrated exactly); inside a cell, φ and cos θ are uniform. The
//! density is positive wherever the radiance is, so MIS with BSDF sampling stays unbiased
//! (it need not be Mitsuba's density, only its radiance).

use super::{angle, pick};
use crate::spectral::{SampledSpectrum, Wavelengths, cie, floor, jakob_hanika, trunc_i32};
use glam::{Mat3, Vec2, Vec3};
use rayon::prelude::*;
use std::f32::consts::PI;

#[derive(Clone, Copy, Debug)]
struct Texel {
    coeffs: [f32; 3],
    factor: f32,
}

#[derive(Clone, Debug)]
pub struct EnvMap {
    width: usize,
    height: usize,
    texels: Vec<Texel>,
    scale: f32,
    to_world: Mat3,
    to_local: Mat3,
    /// Cumulative row weights (H − 1 rows of cells), and per row the cumulative cell weights.
    row_cdf: Vec<f32>,
    cell_cdf: Vec<f32>,
    /// Each cell's weight divided by the total (its probability).
    cell_prob: Vec<f32>,
    /// cos θ of each grid row.
    cos_theta: Vec<f32>,
    /// Bounds the scene, for the point a shadow ray aims at.
    pub radius: f32,
}

impl EnvMap {
    /// `rgb` holds `width × height` linear RGB values, row 0 at the top (θ = 0). Negative
    /// components count as 0. `width` ≥ 2 and `height` ≥ 3 (Mitsuba's minimum).
    pub fn new(
        width: usize,
        height: usize,
        rgb: &[[f32; 3]],
        scale: f32,
        to_world: Mat3,
    ) -> Result<EnvMap, String> {
        if width < 2 || height < 3 {
            return Err(format!(
                "an environment map must be at least 2×3 pixels, found {width}×{height}"
            ));
        }
        if rgb.len() != width * height {
            return Err("internal: envmap size".into());
        }
        if let Some(i) = rgb
            .par_iter()
            .position_first(|c| c.iter().any(|v| !v.is_finite()))
        {
            return Err(format!(
                "pixel ({}, {}) of the environment map is not finite",
                i % width,
                i / width
            ));
        }
        // Finite but too large for the f32 renderer once weighted (3e38): every sample
        // that meets it would be dropped as infinite.
        let max = crate::spectral::MAX_VALUE;
        let too_large = |v: f32| (v.abs() as f64) * (scale.abs() as f64) > max;
        if let Some(i) = rgb
            .par_iter()
            .position_first(|c| c.iter().any(|&v| too_large(v)))
        {
            let v = rgb[i].iter().fold(0.0f32, |a, v| a.max(v.abs()));
            return Err(format!(
                "pixel ({}, {}) of the environment map is {v:e} (times scale {scale}): the largest value spektral renders is {max:e}",
                i % width,
                i / width
            ));
        }
        let det = to_world.determinant();
        if !(det.abs() > 1e-12) || !det.is_finite() {
            return Err("the envmap's to_world is singular".into());
        }
        let table = crate::spectral::rgb_table::table();
        let texels: Vec<Texel> = rgb
            .par_iter()
            .map(|c| {
                let c = c.map(|v| v.max(0.0) as f64);
                let m = c[0].max(c[1]).max(c[2]);
                if m > 0.0 {
                    let f = 2.0 * m;
                    Texel {
                        coeffs: table.fetch(c.map(|v| (v / f) as f32)),
                        factor: f as f32,
                    }
                } else {
                    Texel {
                        coeffs: [0.0, 0.0, f32::NEG_INFINITY],
                        factor: 0.0,
                    }
                }
            })
            .collect();
        let lum =
            |c: &[f32; 3]| 0.2126 * c[0].max(0.0) + 0.7152 * c[1].max(0.0) + 0.0722 * c[2].max(0.0);
        let cos_theta: Vec<f32> = (0..height)
            .map(|j| (PI * j as f32 / (height - 1) as f32).cos())
            .collect();
        let rows = height - 1;
        let dphi = 2.0 * PI / width as f32;
        // A cell's weight (the brightest of its corners times its solid angle) is an f32;
        // it is kept where its probability goes, and summed in f64.
        let mut cell_prob = vec![0f32; width * rows];
        let mut cell_cdf = vec![0f32; width * rows];
        // Rows in parallel; within a row, and across rows, sums in the same order as ever.
        let row_sums: Vec<f64> = cell_prob
            .par_chunks_mut(width)
            .zip(cell_cdf.par_chunks_mut(width))
            .enumerate()
            .map(|(j, (weights, cdf))| {
                let omega = dphi * (cos_theta[j] - cos_theta[j + 1]).max(0.0);
                let (top, bottom) = (&rgb[j * width..][..width], &rgb[(j + 1) * width..][..width]);
                let mut acc = 0f64;
                for i in 0..width {
                    let i1 = (i + 1) % width;
                    let l = lum(&top[i])
                        .max(lum(&top[i1]))
                        .max(lum(&bottom[i]))
                        .max(lum(&bottom[i1]));
                    weights[i] = l * omega;
                    acc += weights[i] as f64;
                    cdf[i] = acc as f32;
                }
                acc
            })
            .collect();
        let total: f64 = cell_prob.iter().map(|&w| w as f64).sum();
        let mut acc_rows = 0f64;
        let row_cdf = row_sums
            .iter()
            .map(|s| {
                acc_rows += s;
                acc_rows as f32
            })
            .collect();
        cell_prob.par_iter_mut().for_each(|w| {
            *w = if total > 0.0 {
                (*w as f64 / total) as f32
            } else {
                0.0
            };
        });
        Ok(EnvMap {
            width,
            height,
            texels,
            scale,
            to_world,
            to_local: to_world.inverse(),
            row_cdf,
            cell_cdf,
            cell_prob,
            cos_theta,
            radius: 1.0,
        })
    }

    /// Grid coordinates (x in [0, W), y in [0, H − 1]) of a world direction.
    fn grid(&self, dir_world: Vec3) -> (f32, f32) {
        let d = (self.to_local * dir_world).normalize_or_zero();
        // The angles by spektral's polynomial (within 4e-7 rad: `emitter::angle`).
        let u = angle::atan2(d.x, -d.z) / (2.0 * PI) - 0.5 / self.width as f32;
        let u = u - floor(u);
        let v = angle::acos(d.y) / PI;
        (u * self.width as f32, v * (self.height - 1) as f32)
    }

    /// Radiance arriving from (travelling against) the world direction `dir`.
    pub fn eval(&self, dir: Vec3, wl: &Wavelengths) -> SampledSpectrum {
        self.eval_grid(self.grid(dir), wl)
    }

    /// Solid-angle density of `sample` producing the world direction `dir`.
    pub fn pdf(&self, dir: Vec3) -> f32 {
        self.pdf_grid(self.grid(dir))
    }

    /// `eval` and `pdf` together, the direction mapped to the grid once (escaped rays).
    pub fn eval_pdf(&self, dir: Vec3, wl: &Wavelengths) -> (SampledSpectrum, f32) {
        let g = self.grid(dir);
        (self.eval_grid(g, wl), self.pdf_grid(g))
    }

    fn eval_grid(&self, (x, y): (f32, f32), wl: &Wavelengths) -> SampledSpectrum {
        let (px, py) = self.cell((x, y));
        let (wx, wy) = (x - px as i32 as f32, y - py as i32 as f32);
        // Column W wraps to 0 (px < W: no division needed).
        let px1 = if px + 1 == self.width { 0 } else { px + 1 };
        let w = self.width;
        let corners = [
            (self.texels[py * w + px], (1.0 - wx) * (1.0 - wy)),
            (self.texels[py * w + px1], wx * (1.0 - wy)),
            (self.texels[(py + 1) * w + px], (1.0 - wx) * wy),
            (self.texels[(py + 1) * w + px1], wx * wy),
        ];
        let factor: f32 = corners.iter().map(|(t, k)| t.factor * k).sum();
        if !(factor > 0.0) {
            return SampledSpectrum::ZERO;
        }
        // `Spectrum::d65(factor · scale).eval(wl)`, inline.
        let d65 = SampledSpectrum::from_lanes(&cie::d65_normalized_lanes(&wl.lambda), |d| {
            d * (factor * self.scale)
        });
        let sig = SampledSpectrum::from_lanes(&wl.lambda, |l| {
            corners
                .iter()
                .map(|(t, k)| k * jakob_hanika::sigmoid_eval(t.coeffs, l))
                .sum()
        });
        d65 * sig
    }

    /// The grid cell (column, row) holding grid coordinates (x, y): `(x as usize).min(W −
    /// 1)` and `(y as usize).min(H − 2)`, by an i32 truncation (the float-to-usize
    /// conversion's saturation costs ~12 instructions a coordinate).
    #[inline(always)]
    fn cell(&self, (x, y): (f32, f32)) -> (usize, usize) {
        (
            (trunc_i32(x).max(0) as usize).min(self.width - 1),
            (trunc_i32(y).max(0) as usize).min(self.height - 2),
        )
    }

    fn pdf_grid(&self, (x, y): (f32, f32)) -> f32 {
        let (i, j) = self.cell((x, y));
        let omega =
            2.0 * PI / self.width as f32 * (self.cos_theta[j] - self.cos_theta[j + 1]).max(0.0);
        let p = self.cell_prob[j * self.width + i];
        if p > 0.0 && omega > 0.0 {
            p / omega
        } else {
            0.0
        }
    }

    /// A world direction toward the map and its solid-angle density.
    pub fn sample(&self, u: Vec2) -> Option<(Vec3, f32)> {
        let total = *self.row_cdf.last()?;
        if !(total > 0.0) {
            return None;
        }
        let (j, vy) = pick(&self.row_cdf, u.y * total);
        let row = &self.cell_cdf[j * self.width..(j + 1) * self.width];
        let (i, vx) = pick(row, u.x * row[self.width - 1]);
        let (c0, c1) = (self.cos_theta[j], self.cos_theta[j + 1]);
        let cos_t = (c0 - vy * (c0 - c1)).clamp(-1.0, 1.0);
        let sin_t = (1.0 - cos_t * cos_t).max(0.0).sqrt();
        let u_grid = (i as f32 + vx) / self.width as f32;
        let phi = 2.0 * PI * (u_grid + 0.5 / self.width as f32);
        let local = Vec3::new(phi.sin() * sin_t, cos_t, -phi.cos() * sin_t);
        let dir = (self.to_world * local).normalize_or_zero();
        let omega = 2.0 * PI / self.width as f32 * (c0 - c1);
        let pdf = self.cell_prob[j * self.width + i] / omega;
        if !(pdf > 0.0 && pdf.is_finite()) || dir == Vec3::ZERO {
            return None;
        }
        Some((dir, pdf))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spectral::Spectrum;

    fn gradient_map() -> EnvMap {
        let (w, h) = (8, 5);
        let rgb: Vec<[f32; 3]> = (0..w * h)
            .map(|k| {
                let (i, j) = (k % w, k / w);
                [0.1 + i as f32, 0.5 + j as f32 * 0.3, 0.2]
            })
            .collect();
        EnvMap::new(w, h, &rgb, 1.0, Mat3::IDENTITY).unwrap()
    }

    #[test]
    fn sample_and_pdf_agree_and_integrate_to_one() {
        let m = gradient_map();
        let n = 64;
        for a in 0..n {
            for b in 0..n {
                let u = Vec2::new((a as f32 + 0.5) / n as f32, (b as f32 + 0.5) / n as f32);
                let (d, pdf) = m.sample(u).unwrap();
                let p2 = m.pdf(d);
                assert!((pdf - p2).abs() <= 2e-3 * pdf, "{pdf} vs {p2} at {u:?}");
            }
        }
        // ∫ pdf dω = 1 by a uniform-sphere estimate.
        let mut s = 0.0f64;
        let k = 400;
        for a in 0..k {
            for b in 0..k {
                let u = Vec2::new((a as f32 + 0.5) / k as f32, (b as f32 + 0.5) / k as f32);
                let d = crate::sample::square_to_uniform_sphere(u);
                s += m.pdf(d) as f64 * 4.0 * std::f64::consts::PI;
            }
        }
        let s = s / (k * k) as f64;
        assert!((s - 1.0).abs() < 5e-3, "∫pdf = {s}");
    }

    #[test]
    fn hdr_and_png_files_load_as_linear_rgb() {
        let dir = std::env::temp_dir().join(format!("spektral-envmap-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let px = [[0.25f32, 1.5, 6.0], [0.0, 0.5, 1.0], [2.0, 2.0, 2.0]];
        let hdr = dir.join("t.hdr");
        let img = image::Rgb32FImage::from_fn(3, 1, |x, _| image::Rgb(px[x as usize]));
        image::DynamicImage::ImageRgb32F(img).save(&hdr).unwrap();
        let (w, h, rgb) = crate::image::read_linear_rgb(&hdr).unwrap();
        assert_eq!((w, h), (3, 1));
        for (a, b) in rgb.iter().zip(&px) {
            for k in 0..3 {
                assert!(
                    (a[k] - b[k]).abs() <= 0.01 * b[k].max(0.1),
                    "{a:?} vs {b:?}"
                );
            }
        }
        // 8-bit files are sRGB-encoded: 188/255 decodes to about 0.5.
        let png = dir.join("t.png");
        image::RgbImage::from_pixel(2, 1, image::Rgb([188, 0, 255]))
            .save(&png)
            .unwrap();
        let (_, _, rgb) = crate::image::read_linear_rgb(&png).unwrap();
        assert!((rgb[0][0] - 0.5029).abs() < 1e-3 && rgb[0][1] == 0.0 && rgb[0][2] == 1.0);
    }

    #[test]
    fn orientation_matches_mitsuba() {
        // A texel centre at u = (i + ½)/W, v = j/(H−1) is returned exactly there.
        let (w, h) = (4, 3);
        let mut rgb = vec![[0.0f32; 3]; w * h];
        rgb[w + 1] = [1.0, 1.0, 1.0]; // u = 3/8, v = ½: φ = 135°, on the equator
        let m = EnvMap::new(w, h, &rgb, 1.0, Mat3::IDENTITY).unwrap();
        let phi = 2.0 * PI * 0.375;
        let d = Vec3::new(phi.sin(), 0.0, -phi.cos());
        let wl = Wavelengths::sample_visible(0.3);
        let at = m.eval(d, &wl);
        // White is 2·D65 times the grey ½, whose spectrum comes from the coefficient table
        // (within ~1e-4 of the exact ½ that `srgb_emitter` uses).
        let expect = Spectrum::srgb_emitter([1.0, 1.0, 1.0]).eval(&wl);
        let grey = crate::spectral::rgb_table::fetch([0.5; 3]);
        for k in 0..4 {
            let want = expect.0[k] * jakob_hanika::sigmoid_eval(grey, wl.lambda[k]) / 0.5;
            assert!(
                (at.0[k] - want).abs() < 1e-4 * want,
                "{} vs {want}",
                at.0[k]
            );
            assert!((want - expect.0[k]).abs() < 1e-3 * expect.0[k]);
        }
        assert!(m.eval(-d, &wl).is_black());
    }
}
