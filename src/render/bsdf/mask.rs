//! `mask`: the nested BSDF with probability `opacity` (clamped to [0, 1], NaN as 0), else
//! a straight pass-through (a delta event with weight 1, Mitsuba's null component).

use super::{BsdfFlags, BsdfModel, BsdfSample, ShadingPoint};
use crate::render::texture::Tex;
use crate::spectral::{SampledSpectrum, Wavelengths};
use glam::{Vec2, Vec3};

/// `Bsdf::Mask` at one shading point: its opacity read, and its nested BSDF's shaded value
/// (or, nested deeper than [`super::Bsdf::at`] shades, the nested BSDF itself).
#[derive(Clone, Copy, Debug)]
pub struct Mask<B> {
    /// In [0, 1].
    pub opacity: f32,
    pub nested: B,
}

impl<B> Mask<B> {
    pub fn at(opacity: &Tex, sp: &ShadingPoint, nested: B) -> Self {
        let a = opacity.eval_1(sp);
        Mask {
            opacity: if a.is_nan() { 0.0 } else { a.clamp(0.0, 1.0) },
            nested,
        }
    }
}

/// A mask's lobes: the nested ones and the pass-through.
pub fn flags(nested: BsdfFlags) -> BsdfFlags {
    nested | BsdfFlags::DELTA_TRANSMISSION
}

impl<B: BsdfModel> BsdfModel for Mask<B> {
    fn flags(&self) -> BsdfFlags {
        flags(self.nested.flags())
    }

    fn eval(&self, sp: &ShadingPoint, wi: Vec3, wo: Vec3, wl: &Wavelengths) -> SampledSpectrum {
        self.nested.eval(sp, wi, wo, wl) * self.opacity
    }

    fn pdf(&self, sp: &ShadingPoint, wi: Vec3, wo: Vec3, wl: &Wavelengths) -> f32 {
        self.nested.pdf(sp, wi, wo, wl) * self.opacity
    }

    fn eval_pdf(
        &self,
        sp: &ShadingPoint,
        wi: Vec3,
        wo: Vec3,
        wl: &Wavelengths,
    ) -> (SampledSpectrum, f32) {
        let (f, pdf) = self.nested.eval_pdf(sp, wi, wo, wl);
        let a = self.opacity;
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
        let a = self.opacity;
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
    use crate::render::bsdf::Bsdf;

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
