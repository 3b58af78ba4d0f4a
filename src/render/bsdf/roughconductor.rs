//! `roughconductor`: a metal with a rough surface, Mitsuba 3's single-scattering microfacet
//! model: f = F(wi·m) D(m) G(wi, wo, m) / (4 cos θi cos θo) with m the half vector, F the
//! conductor Fresnel term of η + ik. Beckmann (default) or GGX, isotropic `alpha` (default
//! 0.1) or anisotropic `alpha_u`/`alpha_v`, visible-normal sampling unless
//! `sample_visible` is false. One-sided; energy lost to multiple scattering between the
//! facets is not restored (as in Mitsuba), so very rough metals look darker.

use super::microfacet::{Microfacet, TexturedMicrofacet, reflect};
use super::{BsdfFlags, BsdfModel, BsdfSample, ShadingPoint};
use crate::optics::fresnel::fresnel_conductor;
use crate::render::texture::Tex;
use crate::spectral::{SampledSpectrum, Spectrum, Wavelengths};
use glam::{Vec2, Vec3};

pub const FLAGS: BsdfFlags = BsdfFlags::GLOSSY_REFLECTION;

#[derive(Clone, Debug)]
pub struct RoughConductor {
    pub microfacet: TexturedMicrofacet,
    pub eta: Spectrum,
    pub k: Spectrum,
    pub reflectance: Tex,
}

impl RoughConductor {
    pub fn at(&self, sp: &ShadingPoint, wl: &Wavelengths) -> RoughConductorAt<'_> {
        RoughConductorAt {
            m: self,
            d: self.microfacet.at(sp),
            reflectance: self.reflectance.eval(sp, wl),
        }
    }

    fn fresnel(&self, cos: f32, wl: &Wavelengths) -> SampledSpectrum {
        let (e, k) = (self.eta.eval(wl), self.k.eval(wl));
        let mut f = SampledSpectrum::ZERO;
        for i in 0..f.0.len() {
            f.0[i] = fresnel_conductor(cos, e.0[i], k.0[i]);
        }
        f
    }
}

/// A `RoughConductor` at one shading point: its roughness and reflectance evaluated.
#[derive(Clone, Copy, Debug)]
pub struct RoughConductorAt<'a> {
    pub m: &'a RoughConductor,
    pub d: Microfacet,
    pub reflectance: SampledSpectrum,
}

impl RoughConductorAt<'_> {
    /// `eval` for the half vector `h` and the distribution `d` at the point.
    fn eval_with(
        &self,
        d: &Microfacet,
        h: Vec3,
        wi: Vec3,
        wo: Vec3,
        wl: &Wavelengths,
    ) -> SampledSpectrum {
        if wi.z <= 0.0 || wo.z <= 0.0 {
            return SampledSpectrum::ZERO;
        }
        let dv = d.d(h);
        if dv == 0.0 {
            return SampledSpectrum::ZERO;
        }
        let v = dv * d.g(wi, wo, h) / (4.0 * wi.z);
        if !v.is_finite() {
            return SampledSpectrum::ZERO;
        }
        self.m.fresnel(wi.dot(h), wl) * self.reflectance * v
    }

    /// `pdf` for the half vector `m` and the distribution `d` at the point.
    fn pdf_with(d: &Microfacet, m: Vec3, wi: Vec3, wo: Vec3) -> f32 {
        if wi.z <= 0.0 || wo.z <= 0.0 || wi.dot(m) <= 0.0 || wo.dot(m) <= 0.0 {
            return 0.0;
        }
        let p = if d.sample_visible {
            d.d(m) * d.g1(wi, m) / (4.0 * wi.z)
        } else {
            d.pdf(wi, m) / (4.0 * wo.dot(m))
        };
        if p.is_finite() { p } else { 0.0 }
    }
}

impl BsdfModel for RoughConductorAt<'_> {
    fn flags(&self) -> BsdfFlags {
        FLAGS
    }

    fn eval(&self, _sp: &ShadingPoint, wi: Vec3, wo: Vec3, wl: &Wavelengths) -> SampledSpectrum {
        if wi.z <= 0.0 || wo.z <= 0.0 {
            return SampledSpectrum::ZERO;
        }
        let h = (wi + wo).normalize();
        self.eval_with(&self.d, h, wi, wo, wl)
    }

    fn pdf(&self, _sp: &ShadingPoint, wi: Vec3, wo: Vec3, _wl: &Wavelengths) -> f32 {
        let m = (wi + wo).normalize();
        if wi.z <= 0.0 || wo.z <= 0.0 || wi.dot(m) <= 0.0 || wo.dot(m) <= 0.0 {
            return 0.0;
        }
        Self::pdf_with(&self.d, m, wi, wo)
    }

    fn eval_pdf(
        &self,
        _sp: &ShadingPoint,
        wi: Vec3,
        wo: Vec3,
        wl: &Wavelengths,
    ) -> (SampledSpectrum, f32) {
        if wi.z <= 0.0 || wo.z <= 0.0 {
            return (SampledSpectrum::ZERO, 0.0);
        }
        let h = (wi + wo).normalize();
        (
            self.eval_with(&self.d, h, wi, wo, wl),
            Self::pdf_with(&self.d, h, wi, wo),
        )
    }

    fn sample(
        &self,
        _sp: &ShadingPoint,
        wi: Vec3,
        _u_lobe: f32,
        u2: Vec2,
        wl: &mut Wavelengths,
    ) -> Option<BsdfSample> {
        if wi.z <= 0.0 {
            return None;
        }
        let d = self.d;
        let (m, pdf_m) = d.sample(wi, u2);
        let wo = reflect(wi, m);
        if pdf_m == 0.0 || wo.z <= 0.0 {
            return None;
        }
        let w = if d.sample_visible {
            d.g1(wo, m)
        } else {
            d.g(wi, wo, m) * wi.dot(m) / (wi.z * m.z)
        };
        let pdf = pdf_m / (4.0 * wo.dot(m));
        if !(pdf > 0.0 && pdf.is_finite() && w.is_finite() && w > 0.0) {
            return None;
        }
        Some(BsdfSample {
            wo,
            pdf,
            weight: self.m.fresnel(wi.dot(m), wl) * self.reflectance * w,
            delta: false,
            eta: 1.0,
        })
    }
}
