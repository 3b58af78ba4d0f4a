//! `polarizer` and `retarder` (Mitsuba 3's ideal linear polarizer and linear retarder):
//! sheets that light passes straight through (a null interaction: a forward delta), which
//! change only its polarization. Their polarized behaviour is in
//! `render::polarization::bsdf`; in the scalar mode (never used for a scene that has one,
//! as these switch the polarized mode on) they behave as Mitsuba's unpolarized variants
//! do: a polarizer passes half the light, a retarder all of it (times `transmittance`).

use super::{BsdfFlags, BsdfModel, BsdfSample, ShadingPoint};
use crate::render::texture::Tex;
use crate::spectral::{SampledSpectrum, Wavelengths};
use glam::{Vec2, Vec3};

#[derive(Clone, Debug)]
pub struct Polarizer {
    /// Rotation of the transmission axis about the optical axis, radians.
    pub theta: f32,
    pub transmittance: Tex,
    /// false: a neutral density filter passing half the light, even in polarized mode.
    pub polarizing: bool,
    /// The surface's U direction in world space (the transmission axis at θ = 0; the
    /// absorbing axis is V).
    pub u_axis: Vec3,
}

#[derive(Clone, Debug)]
pub struct Retarder {
    /// Rotation of the fast axis about the optical axis, radians.
    pub theta: f32,
    /// Retardance at normal incidence, radians (falls off with |cos θi|, as in Mitsuba).
    pub delta: f32,
    pub transmittance: Tex,
    /// The surface's U direction in world space (the fast axis at θ = 0).
    pub u_axis: Vec3,
}

/// Both sheets: a null interaction, only sampled.
macro_rules! null_model {
    ($t:ty, $factor:expr) => {
        impl BsdfModel for $t {
            fn flags(&self) -> BsdfFlags {
                BsdfFlags::DELTA_TRANSMISSION
            }

            fn eval(&self, _: &ShadingPoint, _: Vec3, _: Vec3, _: &Wavelengths) -> SampledSpectrum {
                SampledSpectrum::ZERO
            }

            fn pdf(&self, _: &ShadingPoint, _: Vec3, _: Vec3, _: &Wavelengths) -> f32 {
                0.0
            }

            fn sample(
                &self,
                sp: &ShadingPoint,
                wi: Vec3,
                _u_lobe: f32,
                _u_dir: Vec2,
                wl: &mut Wavelengths,
            ) -> Option<BsdfSample> {
                Some(sample_null(sp, wi, &self.transmittance, $factor, wl))
            }
        }
    };
}

null_model!(Polarizer, 0.5);
null_model!(Retarder, 1.0);

/// Straight through, with the unpolarized weight.
fn sample_null(sp: &ShadingPoint, wi: Vec3, t: &Tex, factor: f32, wl: &Wavelengths) -> BsdfSample {
    BsdfSample {
        wo: -wi,
        pdf: 1.0,
        weight: t.eval(sp, wl) * factor,
        delta: true,
        eta: 1.0,
    }
}
