//! `blendbsdf`: (1 − w)·first + w·second, w a float or texture clamped to [0, 1]. Sampling
//! picks the second BSDF with probability w and returns its sample unchanged, as Mitsuba 3
//! does (so the sample's pdf is the chosen BSDF's own, not the mixture's).

use super::{Bsdf, BsdfSample, ShadingPoint};
use crate::render::texture::Tex;
use crate::spectral::{SampledSpectrum, Wavelengths};
use glam::{Vec2, Vec3};

#[derive(Clone, Debug)]
pub struct Blend {
    pub weight: Tex,
    pub first: Bsdf,
    pub second: Bsdf,
}

impl Blend {
    pub fn weight(&self, sp: &ShadingPoint) -> f32 {
        let w = self.weight.eval_1(sp.uv);
        if w.is_nan() { 0.0 } else { w.clamp(0.0, 1.0) }
    }

    pub fn eval(&self, sp: &ShadingPoint, wi: Vec3, wo: Vec3, wl: &Wavelengths) -> SampledSpectrum {
        let w = self.weight(sp);
        self.first.eval(sp, wi, wo, wl) * (1.0 - w) + self.second.eval(sp, wi, wo, wl) * w
    }

    pub fn pdf(&self, sp: &ShadingPoint, wi: Vec3, wo: Vec3) -> f32 {
        let w = self.weight(sp);
        self.first.pdf(sp, wi, wo) * (1.0 - w) + self.second.pdf(sp, wi, wo) * w
    }

    pub fn sample(
        &self,
        sp: &ShadingPoint,
        wi: Vec3,
        u1: f32,
        u2: Vec2,
        wl: &mut Wavelengths,
    ) -> Option<BsdfSample> {
        let w = self.weight(sp);
        if u1 > w {
            self.first.sample(sp, wi, (u1 - w) / (1.0 - w), u2, wl)
        } else {
            self.second.sample(sp, wi, u1 / w, u2, wl)
        }
    }
}
