//! `fluorescent` (a re-radiating Lambertian surface) as a BSDF: everywhere but in the
//! path integrator, which changes the wavelength at it instead (`Bsdf::fluorescence`,
//! render/path.rs), it is the diffuse surface of its matrix's diagonal reflectance.

use super::diffuse::{lambertian_eval, lambertian_pdf};
use super::{BsdfFlags, BsdfModel, BsdfSample, ShadingPoint};
use crate::spectral::bfc::Reradiation;
use crate::spectral::{SampledSpectrum, Wavelengths};
use glam::{Vec2, Vec3};

/// `Bsdf::Fluorescent` as every integrator but `path` sees it: a Lambertian surface whose
/// albedo is the re-radiation matrix's diagonal (the path integrator changes the
/// wavelength at it instead, render/path.rs).
#[derive(Clone, Copy, Debug)]
pub struct Fluorescent<'a> {
    pub matrix: &'a Reradiation,
}

impl Fluorescent<'_> {
    fn albedo(&self, wl: &Wavelengths) -> SampledSpectrum {
        SampledSpectrum(wl.lambda.map(|l| self.matrix.reflectance(l)))
    }
}

impl BsdfModel for Fluorescent<'_> {
    fn flags(&self) -> BsdfFlags {
        super::diffuse::FLAGS
    }

    fn eval(&self, _sp: &ShadingPoint, wi: Vec3, wo: Vec3, wl: &Wavelengths) -> SampledSpectrum {
        if wi.z <= 0.0 || wo.z <= 0.0 {
            return SampledSpectrum::ZERO;
        }
        lambertian_eval(self.albedo(wl), wo)
    }

    fn pdf(&self, _sp: &ShadingPoint, wi: Vec3, wo: Vec3, _wl: &Wavelengths) -> f32 {
        lambertian_pdf(wi, wo)
    }

    fn sample(
        &self,
        _sp: &ShadingPoint,
        wi: Vec3,
        _u_lobe: f32,
        u_dir: Vec2,
        wl: &mut Wavelengths,
    ) -> Option<BsdfSample> {
        if wi.z <= 0.0 {
            return None;
        }
        BsdfSample::lambertian(u_dir, self.albedo(wl))
    }
}
