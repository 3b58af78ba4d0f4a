//! `mask`: the nested BSDF with probability `opacity` (clamped to [0, 1], NaN as 0), else
//! a straight pass-through (a delta event with weight 1, Mitsuba's null component).

use super::{Bsdf, BsdfFlags, BsdfModel, BsdfSample, ShadingPoint};
use crate::render::texture::Tex;
use crate::spectral::{SampledSpectrum, Wavelengths};
use glam::{Vec2, Vec3};

/// `Bsdf::Mask`'s fields, borrowed (bind builds the variant; this is its model).
#[derive(Clone, Copy, Debug)]
pub struct Mask<'a> {
    pub opacity: &'a Tex,
    pub nested: &'a Bsdf,
}

impl Mask<'_> {
    fn opacity(&self, sp: &ShadingPoint) -> f32 {
        let a = self.opacity.eval_1(sp);
        if a.is_nan() { 0.0 } else { a.clamp(0.0, 1.0) }
    }
}

impl BsdfModel for Mask<'_> {
    fn flags(&self) -> BsdfFlags {
        self.nested.flags() | BsdfFlags::DELTA_TRANSMISSION
    }

    fn eval(&self, sp: &ShadingPoint, wi: Vec3, wo: Vec3, wl: &Wavelengths) -> SampledSpectrum {
        self.nested.eval(sp, wi, wo, wl) * self.opacity(sp)
    }

    fn pdf(&self, sp: &ShadingPoint, wi: Vec3, wo: Vec3, wl: &Wavelengths) -> f32 {
        self.nested.pdf(sp, wi, wo, wl) * self.opacity(sp)
    }

    fn eval_pdf(
        &self,
        sp: &ShadingPoint,
        wi: Vec3,
        wo: Vec3,
        wl: &Wavelengths,
    ) -> (SampledSpectrum, f32) {
        let (f, pdf) = self.nested.eval_pdf(sp, wi, wo, wl);
        let a = self.opacity(sp);
        (f * a, pdf * a)
    }

    fn sample(
        &self,
        sp: &ShadingPoint,
        wi: Vec3,
        u_lobe: f32,
        u_dir: Vec2,
        wl: &mut Wavelengths,
    ) -> Option<BsdfSample> {
        let a = self.opacity(sp);
        if u_lobe >= a {
            // The transparent part: straight through, weight (1 − a)/(1 − a).
            Some(BsdfSample {
                wo: -wi,
                pdf: 1.0 - a,
                weight: SampledSpectrum::ONE,
                delta: true,
                eta: 1.0,
            })
        } else {
            let mut s = self.nested.sample(sp, wi, u_lobe / a, u_dir, wl)?;
            s.pdf *= a;
            Some(s)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mask_weights_and_pass_through() {
        let b = Bsdf::Mask {
            opacity: Tex::constant(0.3),
            nested: Box::new(Bsdf::Diffuse {
                reflectance: Tex::constant(0.5),
            }),
        };
        let sp = ShadingPoint::default();
        let wi = Vec3::new(0.2, 0.1, 0.9).normalize();
        let mut wl = Wavelengths::sample_visible(0.3);
        let s = b
            .sample(&sp, wi, 0.9, glam::Vec2::new(0.2, 0.7), &mut wl)
            .unwrap();
        assert!(s.delta && s.wo == -wi && (s.pdf - 0.7).abs() < 1e-6 && s.weight.0[0] == 1.0);
        let s = b
            .sample(&sp, wi, 0.1, glam::Vec2::new(0.2, 0.7), &mut wl)
            .unwrap();
        assert!(!s.delta && (s.weight.0[0] - 0.5).abs() < 1e-6);
        let f = b.eval(&sp, wi, s.wo, &wl).0[0];
        assert!((f / b.pdf(&sp, wi, s.wo, &wl) - s.weight.0[0]).abs() < 1e-5);
        assert!((s.pdf - b.pdf(&sp, wi, s.wo, &wl)).abs() < 1e-5);
    }
}
