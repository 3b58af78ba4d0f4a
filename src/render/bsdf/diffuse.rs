//! `diffuse`: Lambertian reflection, one-sided (the back is black unless wrapped in
//! `twosided`).

use super::{BsdfFlags, BsdfModel, BsdfSample, ShadingPoint};
use crate::render::texture::Tex;
use crate::sample::cosine_hemisphere_pdf;
use crate::spectral::{SampledSpectrum, Wavelengths};
use glam::{Vec2, Vec3};

/// The lobes of a Lambertian surface.
pub const FLAGS: BsdfFlags = BsdfFlags::DIFFUSE_REFLECTION;

/// `Bsdf::Diffuse` at one shading point: its reflectance texture evaluated.
#[derive(Clone, Copy, Debug)]
pub struct Diffuse {
    pub reflectance: SampledSpectrum,
}

impl Diffuse {
    pub fn at(reflectance: &Tex, sp: &ShadingPoint, wl: &Wavelengths) -> Diffuse {
        Diffuse {
            reflectance: reflectance.eval(sp, wl),
        }
    }
}

impl BsdfModel for Diffuse {
    fn flags(&self) -> BsdfFlags {
        FLAGS
    }

    fn eval(&self, _sp: &ShadingPoint, wi: Vec3, wo: Vec3, _wl: &Wavelengths) -> SampledSpectrum {
        if wi.z <= 0.0 || wo.z <= 0.0 {
            return SampledSpectrum::ZERO;
        }
        self.reflectance * (wo.z * std::f32::consts::FRAC_1_PI)
    }

    fn pdf(&self, _sp: &ShadingPoint, wi: Vec3, wo: Vec3, _wl: &Wavelengths) -> f32 {
        if wi.z <= 0.0 || wo.z <= 0.0 {
            0.0
        } else {
            cosine_hemisphere_pdf(wo)
        }
    }

    fn sample(
        &self,
        _sp: &ShadingPoint,
        wi: Vec3,
        _u_lobe: f32,
        u_dir: Vec2,
        _wl: &mut Wavelengths,
    ) -> Option<BsdfSample> {
        if wi.z <= 0.0 {
            return None;
        }
        BsdfSample::lambertian(u_dir, self.reflectance)
    }
}
