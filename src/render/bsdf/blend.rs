//! `blendbsdf`: (1 − w)·first + w·second, w a float or texture clamped to [0, 1]. Sampling
//! picks the second BSDF with probability w; as Mitsuba 3.9 does (measured through its Python
//! API), the sample's pdf and value are then those of the mixture: the chosen BSDF enters
//! with its own sample (value = weight·pdf, a delta lobe with its discrete probability), the
//! other with its eval and pdf at the sampled direction.

use super::{Bsdf, BsdfFlags, BsdfModel, BsdfSample, ShadingPoint};
use crate::render::texture::Tex;
use crate::spectral::{SampledSpectrum, Wavelengths};
use glam::{Vec2, Vec3};

#[derive(Clone, Debug)]
pub struct Blend {
    pub weight: Tex,
    pub first: Bsdf,
    pub second: Bsdf,
}

/// A blend's lobes: those of both.
pub fn flags(first: BsdfFlags, second: BsdfFlags) -> BsdfFlags {
    first | second
}

/// A `Blend` at one shading point: its weight read (clamped to [0, 1], NaN as 0), and the
/// two BSDFs' shaded values (or, nested deeper than [`Bsdf::at`] shades, the BSDFs).
#[derive(Clone, Copy, Debug)]
pub struct BlendAt<B> {
    pub weight: f32,
    pub first: B,
    pub second: B,
}

impl Blend {
    pub fn at<B>(&self, sp: &ShadingPoint, first: B, second: B) -> BlendAt<B> {
        let w = self.weight.eval_1(sp);
        BlendAt {
            weight: if w.is_nan() { 0.0 } else { w.clamp(0.0, 1.0) },
            first,
            second,
        }
    }
}

impl<B: BsdfModel> BsdfModel for BlendAt<B> {
    fn flags(&self) -> BsdfFlags {
        flags(self.first.flags(), self.second.flags())
    }

    fn eval(&self, sp: &ShadingPoint, wi: Vec3, wo: Vec3, wl: &Wavelengths) -> SampledSpectrum {
        let w = self.weight;
        self.first.eval(sp, wi, wo, wl) * (1.0 - w) + self.second.eval(sp, wi, wo, wl) * w
    }

    fn pdf(&self, sp: &ShadingPoint, wi: Vec3, wo: Vec3, wl: &Wavelengths) -> f32 {
        let w = self.weight;
        self.first.pdf(sp, wi, wo, wl) * (1.0 - w) + self.second.pdf(sp, wi, wo, wl) * w
    }

    fn eval_pdf(
        &self,
        sp: &ShadingPoint,
        wi: Vec3,
        wo: Vec3,
        wl: &Wavelengths,
    ) -> (SampledSpectrum, f32) {
        let w = self.weight;
        let (f1, p1) = self.first.eval_pdf(sp, wi, wo, wl);
        let (f2, p2) = self.second.eval_pdf(sp, wi, wo, wl);
        (f1 * (1.0 - w) + f2 * w, p1 * (1.0 - w) + p2 * w)
    }

    fn sample(
        &self,
        sp: &ShadingPoint,
        wi: Vec3,
        u1: f32,
        u2: Vec2,
        wl: &mut Wavelengths,
    ) -> Option<BsdfSample> {
        let w = self.weight;
        let (s, other, w_s, w_o) = if u1 > w {
            let s = self.first.sample(sp, wi, (u1 - w) / (1.0 - w), u2, wl)?;
            (s, &self.second, 1.0 - w, w)
        } else {
            let s = self.second.sample(sp, wi, u1 / w, u2, wl)?;
            (s, &self.first, w, 1.0 - w)
        };
        let mut value = s.weight * (s.pdf * w_s);
        let mut pdf = s.pdf * w_s;
        if w_o > 0.0 {
            let (f, p) = other.eval_pdf(sp, wi, s.wo, wl);
            value += f * w_o;
            pdf += p * w_o;
        }
        if !(pdf > 0.0 && pdf.is_finite()) {
            return None;
        }
        Some(BsdfSample {
            weight: value * (1.0 / pdf),
            pdf,
            ..s
        })
    }
}
