//! `dielectric`: a smooth interface between two dielectrics (both lobes delta). `eta` is
//! interior / exterior; with `dispersion` (η as a function of λ) the interaction keeps only
//! the hero wavelength, pbrt-v4's scheme: one refracted direction serves one λ.
//! Polarized: Fresnel's s/p reflectances (with the retardance of total internal
//! reflection) and transmittances, in the basis of the s direction.

use super::{BsdfFlags, BsdfModel, BsdfSample, ShadingPoint};
use crate::geometry::Frame;
use crate::optics::fresnel::fresnel_dielectric;
use crate::render::polarization::bsdf::{PolarizedModel, fresnel_model};
use crate::render::polarization::fresnel::{specular_reflection, specular_transmission};
use crate::render::texture::Tex;
use crate::spectral::{SampledSpectrum, Spectrum, Wavelengths};
use glam::{Vec2, Vec3};

/// `Bsdf::Dielectric` at one shading point: its textures evaluated.
#[derive(Clone, Copy, Debug)]
pub struct Dielectric<'a> {
    pub eta: f32,
    pub dispersion: Option<&'a Spectrum>,
    pub reflectance: SampledSpectrum,
    pub transmittance: SampledSpectrum,
}

impl<'a> Dielectric<'a> {
    pub fn at(
        eta: f32,
        dispersion: Option<&'a Spectrum>,
        reflectance: &Tex,
        transmittance: &Tex,
        sp: &ShadingPoint,
        wl: &Wavelengths,
    ) -> Self {
        Dielectric {
            eta,
            dispersion,
            reflectance: reflectance.eval(sp, wl),
            transmittance: transmittance.eval(sp, wl),
        }
    }

    pub fn flags(dispersive: bool) -> BsdfFlags {
        let f = BsdfFlags::DELTA_REFLECTION | BsdfFlags::DELTA_TRANSMISSION;
        if dispersive {
            f | BsdfFlags::DISPERSIVE
        } else {
            f
        }
    }
}

impl BsdfModel for Dielectric<'_> {
    fn flags(&self) -> BsdfFlags {
        Self::flags(self.dispersion.is_some())
    }

    delta_lobes_only!();

    fn sample(
        &self,
        _sp: &ShadingPoint,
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
                weight: self.reflectance,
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
                weight: self.transmittance * factor,
                delta: true,
                eta: f.eta_it,
            })
        }
    }

    fn polarized_model(
        &self,
        _sp: &ShadingPoint,
        _frame: &Frame,
        wi: Vec3,
        wo: Vec3,
        wl: &Wavelengths,
    ) -> PolarizedModel {
        let fresnel = |i: usize| {
            let eta = match self.dispersion {
                Some(c) => c.eval_at(wl.lambda[i]),
                None => self.eta,
            };
            let reflect = wi.z * wo.z > 0.0;
            if reflect {
                specular_reflection(wo.z, eta, 0.0)
            } else {
                specular_transmission(wo.z, eta)
            }
        };
        fresnel_model(fresnel, wi, wo)
    }
}
