//! `conductor`: a smooth metal (a delta reflection), one-sided, with the complex index
//! η + ik relative to the exterior. Polarized: Fresnel's s/p reflectances and the
//! retardance of reflection, in the basis of the s direction.

use super::{BsdfFlags, BsdfModel, BsdfSample, ShadingPoint};
use crate::geometry::Frame;
use crate::optics::fresnel::fresnel_conductor;
use crate::render::polarization::bsdf::{PolarizedModel, fresnel_model};
use crate::render::polarization::fresnel::specular_reflection;
use crate::render::texture::Tex;
use crate::spectral::{SampledSpectrum, Wavelengths};
use glam::{Vec2, Vec3};

pub const FLAGS: BsdfFlags = BsdfFlags::DELTA_REFLECTION;

/// `Bsdf::Conductor` at one shading point: η, k and the reflectance texture evaluated.
#[derive(Clone, Copy, Debug)]
pub struct Conductor {
    pub eta: SampledSpectrum,
    pub k: SampledSpectrum,
    pub reflectance: SampledSpectrum,
}

impl Conductor {
    pub fn at(eta: &Tex, k: &Tex, reflectance: &Tex, sp: &ShadingPoint, wl: &Wavelengths) -> Self {
        Conductor {
            eta: eta.eval(sp, wl),
            k: k.eval(sp, wl),
            reflectance: reflectance.eval(sp, wl),
        }
    }
}

/// The conductor Fresnel reflectance at cosine `cos` for η + ik, per wavelength.
pub fn fresnel(cos: f32, eta: SampledSpectrum, k: SampledSpectrum) -> SampledSpectrum {
    let mut f = SampledSpectrum::ZERO;
    for i in 0..f.0.len() {
        f.0[i] = fresnel_conductor(cos, eta.0[i], k.0[i]);
    }
    f
}

impl BsdfModel for Conductor {
    fn flags(&self) -> BsdfFlags {
        FLAGS
    }

    delta_lobes_only!();

    fn sample(
        &self,
        _sp: &ShadingPoint,
        wi: Vec3,
        _u_lobe: f32,
        _u_dir: Vec2,
        _wl: &mut Wavelengths,
    ) -> Option<BsdfSample> {
        if wi.z <= 0.0 {
            return None;
        }
        let f = fresnel(wi.z, self.eta, self.k);
        let wo = Vec3::new(-wi.x, -wi.y, wi.z);
        Some(BsdfSample {
            wo,
            pdf: 1.0,
            weight: f * self.reflectance,
            delta: true,
            eta: 1.0,
        })
    }

    fn polarized_model(
        &self,
        _sp: &ShadingPoint,
        _frame: &Frame,
        wi: Vec3,
        wo: Vec3,
        _wl: &Wavelengths,
    ) -> PolarizedModel {
        if wi.z <= 0.0 {
            return PolarizedModel::Depolarizing;
        }
        let (e, kk) = (self.eta, self.k);
        fresnel_model(|i| specular_reflection(wo.z, e.0[i], kk.0[i]), wi, wo)
    }
}
