//! `dielectric`: a smooth interface between two dielectrics (both lobes delta). `eta` is
//! interior / exterior; with `dispersion` (η as a function of λ) the interaction keeps only
//! the hero wavelength, pbrt-v4's scheme: one refracted direction serves one λ.

use super::{BsdfFlags, BsdfModel, BsdfSample, ShadingPoint};
use crate::optics::fresnel::fresnel_dielectric;
use crate::render::texture::Tex;
use crate::spectral::{SampledSpectrum, Spectrum, Wavelengths};
use glam::{Vec2, Vec3};

/// `Bsdf::Dielectric`'s fields, borrowed (bind builds the variant; this is its model).
#[derive(Clone, Copy, Debug)]
pub struct Dielectric<'a> {
    pub eta: f32,
    pub dispersion: Option<&'a Spectrum>,
    pub reflectance: &'a Tex,
    pub transmittance: &'a Tex,
}

impl BsdfModel for Dielectric<'_> {
    fn flags(&self) -> BsdfFlags {
        let f = BsdfFlags::DELTA_REFLECTION | BsdfFlags::DELTA_TRANSMISSION;
        if self.dispersion.is_some() {
            f | BsdfFlags::DISPERSIVE
        } else {
            f
        }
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
        u_lobe: f32,
        _u_dir: Vec2,
        wl: &mut Wavelengths,
    ) -> Option<BsdfSample> {
        let eta = match self.dispersion {
            Some(curve) => {
                wl.terminate_secondary();
                curve.eval_at(wl.lambda[0])
            }
            None => self.eta,
        };
        let f = fresnel_dielectric(wi.z, eta);
        if u_lobe <= f.reflectance {
            let wo = Vec3::new(-wi.x, -wi.y, wi.z);
            Some(BsdfSample {
                wo,
                pdf: f.reflectance,
                weight: self.reflectance.eval(sp, wl),
                delta: true,
                eta: 1.0,
            })
        } else {
            let wo = Vec3::new(-f.eta_ti * wi.x, -f.eta_ti * wi.y, f.cos_theta_t).normalize();
            // Radiance is compressed entering a denser medium: scale by (η_t/η_i)⁻².
            let factor = f.eta_ti * f.eta_ti;
            Some(BsdfSample {
                wo,
                pdf: 1.0 - f.reflectance,
                weight: self.transmittance.eval(sp, wl) * factor,
                delta: true,
                eta: f.eta_it,
            })
        }
    }
}
