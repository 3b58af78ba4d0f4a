//! `conductor`: a smooth metal (a delta reflection), one-sided, with the complex index
//! η + ik relative to the exterior. Polarized: Fresnel's s/p reflectances and the
//! retardance of reflection, in the basis of the s direction.

use super::{BsdfFlags, BsdfModel, BsdfSample, ShadingPoint};
use crate::geometry::Frame;
use crate::optics::fresnel::fresnel_conductor;
use crate::render::polarization::MuellerSpectrum;
use crate::render::polarization::bsdf::{LocalMueller, PolarizedModel, normalised, s_axis};
use crate::render::polarization::fresnel::specular_reflection;
use crate::render::texture::Tex;
use crate::spectral::{SampledSpectrum, Spectrum, Wavelengths};
use glam::{Vec2, Vec3};

pub const FLAGS: BsdfFlags = BsdfFlags::DELTA_REFLECTION;

/// `Bsdf::Conductor` at one shading point: its reflectance texture evaluated.
#[derive(Clone, Copy, Debug)]
pub struct Conductor<'a> {
    pub eta: &'a Spectrum,
    pub k: &'a Spectrum,
    pub reflectance: SampledSpectrum,
}

impl<'a> Conductor<'a> {
    pub fn at(
        eta: &'a Spectrum,
        k: &'a Spectrum,
        reflectance: &Tex,
        sp: &ShadingPoint,
        wl: &Wavelengths,
    ) -> Self {
        Conductor {
            eta,
            k,
            reflectance: reflectance.eval(sp, wl),
        }
    }
}

impl BsdfModel for Conductor<'_> {
    fn flags(&self) -> BsdfFlags {
        FLAGS
    }

    fn eval(&self, _: &ShadingPoint, _: Vec3, _: Vec3, _: &Wavelengths) -> SampledSpectrum {
        SampledSpectrum::ZERO
    }

    fn pdf(&self, _: &ShadingPoint, _: Vec3, _: Vec3, _: &Wavelengths) -> f32 {
        0.0
    }

    fn sample(
        &self,
        _sp: &ShadingPoint,
        wi: Vec3,
        _u_lobe: f32,
        _u_dir: Vec2,
        wl: &mut Wavelengths,
    ) -> Option<BsdfSample> {
        if wi.z <= 0.0 {
            return None;
        }
        let (e, kk) = (self.eta.eval(wl), self.k.eval(wl));
        let mut f = SampledSpectrum::ZERO;
        for i in 0..f.0.len() {
            f.0[i] = fresnel_conductor(wi.z, e.0[i], kk.0[i]);
        }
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
        wl: &Wavelengths,
    ) -> PolarizedModel {
        if wi.z <= 0.0 {
            return PolarizedModel::Depolarizing;
        }
        let (e, kk) = (self.eta.eval(wl), self.k.eval(wl));
        let m = MuellerSpectrum(std::array::from_fn(|i| {
            normalised(specular_reflection(wo.z, e.0[i], kk.0[i]))
        }));
        PolarizedModel::Normalised(LocalMueller {
            m,
            in_basis: s_axis(-wo),
            out_basis: s_axis(wi),
        })
    }
}
