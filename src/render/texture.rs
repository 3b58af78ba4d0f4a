//! Runtime textures: a spectrum (or a float) that may vary over the surface. Every BSDF
//! parameter that Mitsuba lets a `<texture>` drive is a `Tex`; a plain spectrum is the
//! `Uniform` case and costs one match.
//!
//! Bitmaps follow Mitsuba 3.9's `bitmap` plugin in its spectral variants: texel (0, 0) is the
//! image's top-left pixel and uv (0, 0) its top-left corner (v grows downwards, no flip);
//! bilinear lookups read the four texels around uv·size − ½; an sRGB texel becomes
//! Jakob–Hanika coefficients (from the table) when the image is loaded, and a bilinear lookup evaluates the
//! four texels' spectra and interpolates those (not the RGB); `raw` keeps the stored numbers.

use super::medium::Field;
use crate::raster::{TexFilter, TexWrap};
use crate::spectral::jakob_hanika::sigmoid_eval;
use crate::spectral::{SampledSpectrum, Spectrum, Wavelengths, floor};
use glam::{DMat3, Vec2, Vec3};
use std::sync::Arc;

#[derive(Clone, Debug)]
pub enum Tex {
    /// The same spectrum everywhere.
    Uniform(Spectrum),
    /// An image, shared by every BSDF that uses the same file the same way.
    Bitmap(Arc<Bitmap>),
    /// Mitsuba's `checkerboard`.
    Checkerboard(Arc<Checkerboard>),
    /// Mitsuba's `rawconstant` with three values (only `eval_3` reads them).
    RawRgb(Vec3),
    /// Mitsuba's `mesh_attribute`, bound to the mesh of the shape that carries the BSDF.
    MeshAttribute(Arc<MeshAttr>),
    /// Mitsuba's `volume`: a volume (constant or grid) read at the point's world position.
    Volume(Arc<Field>),
    /// A procedural 3-D pattern (POV-Ray's pigment patterns) read at the world position.
    Pattern(Arc<PatternTex>),
    /// POV-Ray's `image_map`: a bitmap projected from the world position.
    ImageMap(Arc<ImageMapTex>),
}

/// An image projected in 3-D (POV-Ray's `image_map`): the bitmap, how it wraps, and the map
/// from the camera-centred world to its pattern space.
#[derive(Debug)]
pub struct ImageMapTex {
    pub bitmap: Arc<Bitmap>,
    pub projection: crate::raster::ImageProjection,
    pub to_pattern: glam::DAffine3,
    pub scale: f32,
}

impl ImageMapTex {
    #[inline]
    fn uv(&self, p: Vec3) -> Vec2 {
        let q = self.to_pattern.transform_point3(p.as_dvec3());
        let [u, v] = self.projection.uv(q);
        Vec2::new(u as f32, v as f32)
    }
}

/// A procedural pattern bound: the pattern, the map from the camera-centred world to its
/// space, and the map's entries (values ascending) as textures of their own.
#[derive(Debug)]
pub struct PatternTex {
    pub pattern: crate::pattern::Pattern,
    pub to_pattern: glam::DAffine3,
    pub values: Vec<f64>,
    pub entries: Vec<Tex>,
}

impl PatternTex {
    /// The two entries to blend at the point and the second one's weight.
    #[inline]
    fn pick(&self, p: Vec3) -> (usize, usize, f32) {
        let q = self.to_pattern.transform_point3(p.as_dvec3());
        let v = self.pattern.value(q);
        let (i, j, w) = crate::pattern::search(&self.values, v);
        (i, j, w as f32)
    }

    fn eval(&self, tc: TexCoord, wl: &Wavelengths) -> SampledSpectrum {
        let (i, j, w) = self.pick(tc.p);
        let a = self.entries[i].eval(tc, wl);
        if i == j || w == 0.0 {
            return a;
        }
        a * (1.0 - w) + self.entries[j].eval(tc, wl) * w
    }

    fn eval_1(&self, tc: TexCoord) -> f32 {
        let (i, j, w) = self.pick(tc.p);
        let a = self.entries[i].eval_1(tc);
        if i == j || w == 0.0 {
            return a;
        }
        a * (1.0 - w) + self.entries[j].eval_1(tc) * w
    }
}

/// Where a texture is read: the surface's uv, for mesh attributes the triangle and its
/// barycentrics (b1, b2), for volumes the point in the (camera-centred) world.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TexCoord {
    pub uv: Vec2,
    pub face: u32,
    pub bary: Vec2,
    pub p: Vec3,
}

impl From<Vec2> for TexCoord {
    fn from(uv: Vec2) -> TexCoord {
        TexCoord {
            uv,
            ..Default::default()
        }
    }
}

impl From<&super::shading::ShadingPoint> for TexCoord {
    fn from(sp: &super::shading::ShadingPoint) -> TexCoord {
        TexCoord {
            uv: sp.uv,
            face: sp.face,
            bary: sp.bary,
            p: sp.p,
        }
    }
}

impl From<&crate::geometry::SurfaceHit> for TexCoord {
    fn from(h: &crate::geometry::SurfaceHit) -> TexCoord {
        TexCoord {
            uv: h.uv,
            face: h.face,
            bary: h.bary,
            p: h.p,
        }
    }
}

/// One attribute of one mesh, as Mitsuba 3.9.1's `mesh_attribute` reads it in a spectral
/// variant: one number per vertex or face (a flat spectrum, or the float of `eval_1`), or
/// three. Three numbers are Jakob–Hanika coefficients: Mitsuba's PLY loader turns an
/// attribute whose name contains "color" from RGB (clamped to [0, 1]) into coefficients,
/// and reads any other three-number attribute as coefficients as they are. A vertex
/// attribute evaluates the three vertices' spectra and interpolates those (not the RGB).
#[derive(Debug)]
pub struct MeshAttr {
    /// The mesh's triangles (three vertex indices each).
    pub indices: Arc<Vec<u32>>,
    pub per_face: bool,
    /// 1 or 3.
    pub dim: usize,
    pub data: Vec<f32>,
    pub scale: f32,
}

impl MeshAttr {
    fn value(&self, i: usize, wl: &Wavelengths) -> SampledSpectrum {
        if self.dim == 1 {
            return SampledSpectrum::splat(self.data.get(i).copied().unwrap_or(0.0));
        }
        let Some(c) = self.data.get(3 * i..3 * i + 3) else {
            return SampledSpectrum::ZERO;
        };
        let mut out = SampledSpectrum::ZERO;
        for (o, &l) in out.0.iter_mut().zip(&wl.lambda) {
            *o = sigmoid_eval([c[0], c[1], c[2]], l);
        }
        out
    }

    fn corners(&self, tc: &TexCoord) -> Option<([usize; 3], [f32; 3])> {
        let f = tc.face as usize;
        let t = self.indices.get(3 * f..3 * f + 3)?;
        let (b1, b2) = (tc.bary.x, tc.bary.y);
        Some((
            [t[0] as usize, t[1] as usize, t[2] as usize],
            [1.0 - b1 - b2, b1, b2],
        ))
    }

    pub fn eval(&self, tc: &TexCoord, wl: &Wavelengths) -> SampledSpectrum {
        let v = if self.per_face {
            self.value(tc.face as usize, wl)
        } else {
            let Some((idx, w)) = self.corners(tc) else {
                return SampledSpectrum::ZERO;
            };
            (0..3).fold(SampledSpectrum::ZERO, |acc, k| {
                acc + self.value(idx[k], wl) * w[k]
            })
        };
        v * self.scale
    }

    /// The one-number reading (bind allows it for one-number attributes only).
    pub fn eval_1(&self, tc: &TexCoord) -> f32 {
        let get = |i: usize| self.data.get(i * self.dim).copied().unwrap_or(0.0);
        let v = if self.per_face {
            get(tc.face as usize)
        } else {
            match self.corners(tc) {
                Some((idx, w)) => (0..3).map(|k| w[k] * get(idx[k])).sum(),
                None => 0.0,
            }
        };
        v * self.scale
    }
}

/// What a bitmap's texels hold.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TexelKind {
    /// One value per texel (grey images; decoded from sRGB unless `raw`).
    Grey,
    /// Three Jakob–Hanika coefficients (nm domain) per texel.
    Coefficients,
    /// Three stored numbers per texel, used as they are (`raw`).
    RawRgb,
}

#[derive(Debug)]
pub struct Bitmap {
    pub width: usize,
    pub height: usize,
    pub kind: TexelKind,
    /// Row-major from the top row, `channels()` floats per texel.
    pub data: Vec<f32>,
    pub filter: TexFilter,
    pub wrap: TexWrap,
    pub to_uv: UvTransform,
}

#[derive(Debug)]
pub struct Checkerboard {
    pub color0: Tex,
    pub color1: Tex,
    pub to_uv: UvTransform,
}

/// A 2D affine map of texture coordinates (the first two rows of Mitsuba's 3×3 `to_uv`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UvTransform {
    pub m: [[f32; 3]; 2],
}

impl UvTransform {
    pub const IDENTITY: UvTransform = UvTransform {
        m: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
    };

    /// From a 3×3 matrix acting on (u, v, 1) (its last row is ignored, as Mitsuba's
    /// `transform_affine` does).
    pub fn from_mat3(m: &DMat3) -> UvTransform {
        let r = |i: usize| {
            let row = m.row(i);
            [row.x as f32, row.y as f32, row.z as f32]
        };
        UvTransform { m: [r(0), r(1)] }
    }

    #[inline]
    pub fn apply(&self, uv: Vec2) -> Vec2 {
        if *self == Self::IDENTITY {
            return uv;
        }
        let [a, b] = self.m;
        Vec2::new(
            a[0] * uv.x + a[1] * uv.y + a[2],
            b[0] * uv.x + b[1] * uv.y + b[2],
        )
    }

    /// The linear part (for chain-rule derivatives).
    pub fn linear(&self) -> [[f32; 2]; 2] {
        [[self.m[0][0], self.m[0][1]], [self.m[1][0], self.m[1][1]]]
    }
}

/// Wraps an integer texel coordinate into [0, n) the way Dr.Jit's textures do.
#[inline]
pub fn wrap_index(i: i64, n: usize, mode: TexWrap) -> usize {
    let n = n as i64;
    match mode {
        TexWrap::Clamp => i.clamp(0, n - 1) as usize,
        TexWrap::Repeat => i.rem_euclid(n) as usize,
        TexWrap::Mirror => {
            let p = i.rem_euclid(2 * n);
            (if p >= n { 2 * n - 1 - p } else { p }) as usize
        }
    }
}

/// Rec. 709 luminance of linear RGB (Mitsuba's `luminance`).
#[inline]
fn luminance(c: Vec3) -> f32 {
    c.x * 0.212671 + c.y * 0.715160 + c.z * 0.072169
}

/// The texels a lookup reads and their weights.
struct Footprint {
    idx: [usize; 4],
    w: [f32; 4],
    n: usize,
}

impl Bitmap {
    pub fn channels(&self) -> usize {
        match self.kind {
            TexelKind::Grey => 1,
            _ => 3,
        }
    }

    fn footprint(&self, uv: Vec2) -> Footprint {
        let uv = self.to_uv.apply(uv);
        let (w, h) = (self.width, self.height);
        let bad = !uv.is_finite();
        let uv = if bad { Vec2::ZERO } else { uv };
        match self.filter {
            TexFilter::Nearest => {
                let x = wrap_index(floor(uv.x * w as f32) as i64, w, self.wrap);
                let y = wrap_index(floor(uv.y * h as f32) as i64, h, self.wrap);
                Footprint {
                    idx: [y * w + x, 0, 0, 0],
                    w: [1.0, 0.0, 0.0, 0.0],
                    n: 1,
                }
            }
            TexFilter::Bilinear => {
                let px = uv.x * w as f32 - 0.5;
                let py = uv.y * h as f32 - 0.5;
                let (fx, fy) = (floor(px), floor(py));
                let (ix, iy) = (fx as i64, fy as i64);
                let (wx, wy) = (px - fx, py - fy);
                let x0 = wrap_index(ix, w, self.wrap);
                let x1 = wrap_index(ix + 1, w, self.wrap);
                let y0 = wrap_index(iy, h, self.wrap);
                let y1 = wrap_index(iy + 1, h, self.wrap);
                Footprint {
                    idx: [y0 * w + x0, y0 * w + x1, y1 * w + x0, y1 * w + x1],
                    w: [
                        (1.0 - wx) * (1.0 - wy),
                        wx * (1.0 - wy),
                        (1.0 - wx) * wy,
                        wx * wy,
                    ],
                    n: 4,
                }
            }
        }
    }

    fn texel3(&self, i: usize) -> Vec3 {
        Vec3::new(self.data[3 * i], self.data[3 * i + 1], self.data[3 * i + 2])
    }

    /// The spectrum at `uv` (grey or upsampled texels; never a raw RGB bitmap, which bind
    /// refuses, as Mitsuba does).
    pub fn eval(&self, uv: Vec2, wl: &Wavelengths) -> SampledSpectrum {
        let f = self.footprint(uv);
        match self.kind {
            TexelKind::Grey => SampledSpectrum::splat(self.grey(&f)),
            TexelKind::Coefficients => {
                let mut out = SampledSpectrum::ZERO;
                for k in 0..f.n {
                    let c = self.texel3(f.idx[k]);
                    for (o, &l) in out.0.iter_mut().zip(&wl.lambda) {
                        *o += f.w[k] * sigmoid_eval([c.x, c.y, c.z], l);
                    }
                }
                out
            }
            TexelKind::RawRgb => SampledSpectrum::splat(luminance(self.rgb(&f))),
        }
    }

    fn grey(&self, f: &Footprint) -> f32 {
        (0..f.n).map(|k| f.w[k] * self.data[f.idx[k]]).sum()
    }

    fn rgb(&self, f: &Footprint) -> Vec3 {
        (0..f.n).map(|k| f.w[k] * self.texel3(f.idx[k])).sum()
    }

    /// A scalar reading: the grey value, or the luminance of raw RGB.
    pub fn eval_1(&self, uv: Vec2) -> f32 {
        let f = self.footprint(uv);
        match self.kind {
            TexelKind::Grey => self.grey(&f),
            // bind refuses scalar readings of upsampled bitmaps (Mitsuba throws).
            TexelKind::Coefficients => 0.0,
            TexelKind::RawRgb => luminance(self.rgb(&f)),
        }
    }

    /// The stored RGB (normal maps); a grey texel is repeated.
    pub fn eval_3(&self, uv: Vec2) -> Vec3 {
        let f = self.footprint(uv);
        match self.kind {
            TexelKind::Grey => Vec3::splat(self.grey(&f)),
            _ => self.rgb(&f),
        }
    }

    /// d/du and d/dv of `eval_1` (Mitsuba's `eval_1_grad`: zero for nearest lookups).
    pub fn eval_1_grad(&self, uv: Vec2) -> Vec2 {
        if self.filter == TexFilter::Nearest {
            return Vec2::ZERO;
        }
        let f = self.footprint(uv);
        let v = |k: usize| match self.kind {
            TexelKind::Grey => self.data[f.idx[k]],
            _ => luminance(self.texel3(f.idx[k])),
        };
        let (f00, f10, f01, f11) = (v(0), v(1), v(2), v(3));
        // Weights: w[1] = wx(1−wy), w[2] = (1−wx)wy, so wx = w1 + w3, wy = w2 + w3.
        let wx = f.w[1] + f.w[3];
        let wy = f.w[2] + f.w[3];
        let dx = (1.0 - wy) * (f10 - f00) + wy * (f11 - f01);
        let dy = (1.0 - wx) * (f01 - f00) + wx * (f11 - f10);
        let m = self.to_uv.linear();
        let du = m[0][0] * dx + m[1][0] * dy;
        let dv = m[0][1] * dx + m[1][1] * dy;
        Vec2::new(du * self.width as f32, dv * self.height as f32)
    }
}

impl Checkerboard {
    /// True where `color0` shows in `eval` (fractional parts of u and v on the same side
    /// of ½).
    fn first(&self, uv: Vec2) -> bool {
        let uv = self.to_uv.apply(uv);
        let mx = uv.x - floor(uv.x) > 0.5;
        let my = uv.y - floor(uv.y) > 0.5;
        mx == my
    }
}

impl Tex {
    pub fn constant(v: f32) -> Tex {
        Tex::Uniform(Spectrum::constant(v))
    }

    /// The spectrum at a surface point (uv, or the triangle for mesh attributes), at the
    /// path's wavelengths.
    #[inline]
    pub fn eval(&self, at: impl Into<TexCoord>, wl: &Wavelengths) -> SampledSpectrum {
        let tc = at.into();
        match self {
            Tex::Uniform(s) => s.eval(wl),
            Tex::Bitmap(b) => b.eval(tc.uv, wl),
            Tex::Checkerboard(c) => {
                if c.first(tc.uv) {
                    c.color0.eval(tc, wl)
                } else {
                    c.color1.eval(tc, wl)
                }
            }
            Tex::RawRgb(v) => SampledSpectrum::splat(luminance(*v)),
            Tex::MeshAttribute(m) => m.eval(&tc, wl),
            Tex::Volume(f) => f.eval(tc.p, wl),
            Tex::Pattern(p) => p.eval(tc, wl),
            Tex::ImageMap(m) => m.bitmap.eval(m.uv(tc.p), wl) * m.scale,
        }
    }

    /// A scalar reading (roughness, opacity, height), as Mitsuba's `eval_1`.
    #[inline]
    pub fn eval_1(&self, at: impl Into<TexCoord>) -> f32 {
        let tc = at.into();
        match self {
            Tex::Uniform(s) => s.is_constant().unwrap_or_else(|| s.eval_at(550.0)),
            Tex::Bitmap(b) => b.eval_1(tc.uv),
            // Mitsuba 3.9.1's checkerboard swaps its colours in `eval_1` (checked: uv
            // (0.25, 0.25) gives color0 from `eval`, color1 from `eval_1`); so does spektral.
            Tex::Checkerboard(c) => {
                if c.first(tc.uv) {
                    c.color1.eval_1(tc)
                } else {
                    c.color0.eval_1(tc)
                }
            }
            Tex::RawRgb(v) => luminance(*v),
            Tex::MeshAttribute(m) => m.eval_1(&tc),
            Tex::Volume(f) => f.eval_1(tc.p),
            Tex::Pattern(p) => p.eval_1(tc),
            Tex::ImageMap(m) => m.bitmap.eval_1(m.uv(tc.p)) * m.scale,
        }
    }

    /// Three stored numbers (normal maps).
    pub fn eval_3(&self, at: impl Into<TexCoord>) -> Vec3 {
        let tc = at.into();
        match self {
            Tex::Bitmap(b) => b.eval_3(tc.uv),
            Tex::RawRgb(v) => *v,
            other => Vec3::splat(other.eval_1(tc)),
        }
    }

    /// d/du, d/dv of `eval_1` (bump maps). Piecewise-constant textures have none.
    pub fn eval_1_grad(&self, at: impl Into<TexCoord>) -> Vec2 {
        match self {
            Tex::Bitmap(b) => b.eval_1_grad(at.into().uv),
            _ => Vec2::ZERO,
        }
    }

    /// `Some(v)` when the texture is one number everywhere.
    pub fn is_constant(&self) -> Option<f32> {
        match self {
            Tex::Uniform(s) => s.is_constant(),
            _ => None,
        }
    }

    /// The mean over 360–830 nm at 1 nm steps, read at uv (0, 0) (Mitsuba's
    /// `Texture::mean`, which steers plastic's choice between its lobes).
    pub fn mean(&self) -> f32 {
        if let Some(v) = self.is_constant() {
            return v;
        }
        let n = 471;
        (0..n)
            .map(|i| {
                let wl = crate::spectral::Wavelengths {
                    lambda: [360.0 + i as f32; crate::spectral::N_WAVELENGTHS],
                    pdf: [1.0; crate::spectral::N_WAVELENGTHS],
                };
                self.eval(glam::Vec2::ZERO, &wl).0[0]
            })
            .sum::<f32>()
            / n as f32
    }
}

/// Mitsuba's `bitmap` conversions for a spectral variant: sRGB-encoded texels are decoded
/// (unless `raw`), RGB texels become Jakob–Hanika coefficients (unless `raw`), looked up
/// in the coefficient table (`spectral::rgb_table`, clamped to [0, 1] as Mitsuba's lookup
/// does).
pub fn make_bitmap(
    img: crate::image::DecodedImage,
    raw: bool,
    filter: TexFilter,
    wrap: TexWrap,
    to_uv: UvTransform,
) -> Bitmap {
    use rayon::prelude::*;
    let mut data = img.data;
    if img.srgb && !raw {
        // 8-bit values (k/255 exactly) from a table of their 256 decodings, others computed.
        let lut: [f32; 256] =
            std::array::from_fn(|k| crate::spectral::color::srgb_decode(k as f32 / 255.0));
        // The nearest k by a cast (`round` is a libm call on baseline x86-64: 24
        // instructions a channel); a wrong k only misses the table, never changes a value.
        data.par_iter_mut().for_each(|v| {
            let k = (*v * 255.0 + 0.5) as usize;
            *v = if k <= 255 && k as f32 / 255.0 == *v {
                lut[k]
            } else {
                crate::spectral::color::srgb_decode(*v)
            };
        });
    }
    let kind = match (img.channels, raw) {
        (1, _) => TexelKind::Grey,
        (_, true) => TexelKind::RawRgb,
        _ => {
            let table = crate::spectral::rgb_table::table();
            data.par_chunks_exact_mut(3).for_each(|px| {
                let c = table.fetch([px[0], px[1], px[2]]);
                px.copy_from_slice(&c);
            });
            TexelKind::Coefficients
        }
    };
    Bitmap {
        width: img.width,
        height: img.height,
        kind,
        data,
        filter,
        wrap,
        to_uv,
    }
}

impl From<Spectrum> for Tex {
    fn from(s: Spectrum) -> Tex {
        Tex::Uniform(s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// 3 × 2 grey texels (rows from the top): 0, .1, .2 / .5, .7, 1.
    fn bitmap(filter: TexFilter, wrap: TexWrap) -> Bitmap {
        Bitmap {
            width: 3,
            height: 2,
            kind: TexelKind::Grey,
            data: vec![0.0, 0.1, 0.2, 0.5, 0.7, 1.0],
            filter,
            wrap,
            to_uv: UvTransform::IDENTITY,
        }
    }

    const UVS: [(f32, f32); 7] = [
        (0.1, 0.1),
        (0.5, 0.25),
        (0.9, 0.9),
        (-0.2, 0.3),
        (1.3, -0.4),
        (2.7, 1.6),
        (-1.1, -0.7),
    ];

    /// Values Mitsuba 3.9.1 returns (`eval_1`, scalar_rgb, raw EXR of the same texels) at UVS.
    #[test]
    fn filtering_and_wrapping_match_mitsuba() {
        use TexFilter::*;
        use TexWrap::*;
        let expected: [(TexWrap, TexFilter, [f32; 7]); 6] = [
            (
                Repeat,
                Bilinear,
                [0.208, 0.1, 0.678, 0.268, 0.418, 0.664, 0.234],
            ),
            (Repeat, Nearest, [0.0, 0.1, 1.0, 0.2, 0.5, 1.0, 0.2]),
            (Mirror, Bilinear, [0.0, 0.1, 1.0, 0.061, 0.376, 0.376, 0.92]),
            (Mirror, Nearest, [0.0, 0.1, 1.0, 0.0, 0.2, 0.2, 1.0]),
            (Clamp, Bilinear, [0.0, 0.1, 1.0, 0.05, 0.2, 1.0, 0.0]),
            (Clamp, Nearest, [0.0, 0.1, 1.0, 0.0, 0.2, 1.0, 0.0]),
        ];
        for (wrap, filter, want) in expected {
            let b = bitmap(filter, wrap);
            for (k, &(u, v)) in UVS.iter().enumerate() {
                let got = b.eval_1(Vec2::new(u, v));
                assert!(
                    (got - want[k]).abs() < 2e-3,
                    "{wrap:?} {filter:?} at ({u}, {v}): {got} vs Mitsuba {}",
                    want[k]
                );
            }
        }
    }

    #[test]
    fn gradient_matches_finite_differences() {
        let b = bitmap(TexFilter::Bilinear, TexWrap::Repeat);
        let uv = Vec2::new(0.4, 0.6);
        let g = b.eval_1_grad(uv);
        let h = 1e-3;
        let du = (b.eval_1(uv + Vec2::new(h, 0.0)) - b.eval_1(uv - Vec2::new(h, 0.0))) / (2.0 * h);
        let dv = (b.eval_1(uv + Vec2::new(0.0, h)) - b.eval_1(uv - Vec2::new(0.0, h))) / (2.0 * h);
        assert!(
            (g.x - du).abs() < 1e-2 && (g.y - dv).abs() < 1e-2,
            "{g} vs {du} {dv}"
        );
    }

    #[test]
    fn checkerboard_like_mitsuba() {
        let c = Tex::Checkerboard(Arc::new(Checkerboard {
            color0: Tex::constant(0.4),
            color1: Tex::constant(0.2),
            to_uv: UvTransform::IDENTITY,
        }));
        let wl = Wavelengths::sample_visible(0.5);
        let at = |u, v| c.eval(Vec2::new(u, v), &wl).0[0];
        assert_eq!(at(0.25, 0.25), 0.4);
        assert_eq!(at(0.75, 0.25), 0.2);
        assert_eq!(at(0.25, 0.75), 0.2);
        assert_eq!(at(0.75, 0.75), 0.4);
        // eval_1 swaps the colours, as Mitsuba 3.9.1 does.
        assert_eq!(c.eval_1(Vec2::new(0.25, 0.25)), 0.2);
    }

    #[test]
    fn bmp_and_png_decode_as_srgb_and_upsample_per_texel() {
        let dir = std::env::temp_dir().join(format!("spektral-tex-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let img = image::RgbImage::from_fn(2, 1, |x, _| {
            if x == 0 {
                image::Rgb([255, 0, 0])
            } else {
                image::Rgb([128, 128, 128])
            }
        });
        for ext in ["bmp", "png"] {
            let path = dir.join(format!("t.{ext}"));
            img.save(&path).unwrap();
            let d = crate::image::decode(&path).unwrap();
            assert!(d.srgb && d.channels == 3 && d.width == 2 && d.height == 1);
            assert!((d.data[3] - 128.0 / 255.0).abs() < 1e-6);
            let b = make_bitmap(
                d,
                false,
                TexFilter::Nearest,
                TexWrap::Clamp,
                UvTransform::IDENTITY,
            );
            assert_eq!(b.kind, TexelKind::Coefficients);
            // The grey texel: sRGB 128 decodes to 0.2158, a flat spectrum.
            let wl = Wavelengths::sample_visible(0.4);
            let v = b.eval(Vec2::new(0.75, 0.5), &wl);
            for x in v.0 {
                assert!((x - 0.21586).abs() < 1e-3, "{x}");
            }
        }
        let _ = std::fs::remove_dir_all(&dir);
    }

    /// A vertex colour attribute interpolates the three vertices' spectra (Mitsuba 3.9.1),
    /// a face attribute is the triangle's own; one-number attributes read with scale.
    #[test]
    fn mesh_attributes_interpolate_spectra() {
        let c = [[1e-4f32, -0.1, 20.0], [-2e-4, 0.2, -40.0], [0.0, 0.0, 0.5]];
        let vert = MeshAttr {
            indices: Arc::new(vec![0, 1, 2]),
            per_face: false,
            dim: 3,
            data: c.concat(),
            scale: 0.5,
        };
        let wl = Wavelengths::sample_visible(0.6);
        let tc = TexCoord {
            uv: Vec2::ZERO,
            face: 0,
            bary: Vec2::new(0.2, 0.3),
            p: Vec3::ZERO,
        };
        let got = vert.eval(&tc, &wl);
        for (i, &l) in wl.lambda.iter().enumerate() {
            let want = 0.5
                * (0.5 * sigmoid_eval(c[0], l)
                    + 0.2 * sigmoid_eval(c[1], l)
                    + 0.3 * sigmoid_eval(c[2], l));
            assert!((got.0[i] - want).abs() < 1e-6, "{} vs {want}", got.0[i]);
        }
        let face = MeshAttr {
            indices: Arc::new(vec![0, 1, 2, 2, 1, 0]),
            per_face: true,
            dim: 1,
            data: vec![0.25, 0.75],
            scale: 2.0,
        };
        let tc1 = TexCoord { face: 1, ..tc };
        assert_eq!(face.eval_1(&tc1), 1.5);
        assert_eq!(face.eval(&tc1, &wl), SampledSpectrum::splat(1.5));
    }

    #[test]
    fn uv_transform_uses_translation_column() {
        // Mitsuba turns a 4×4 `to_uv` into 3×3 by dropping z: translate x by .5, scale 2.
        let m = DMat3::from_cols_array(&[2.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.5, 0.0, 1.0]);
        let t = UvTransform::from_mat3(&m);
        assert_eq!(t.apply(Vec2::new(0.25, 0.5)), Vec2::new(1.0, 0.5));
    }
}
