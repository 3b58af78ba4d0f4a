//! `roughconductor`: a metal with a rough surface, Mitsuba 3's single-scattering microfacet
//! model: f = F(wi·m) D(m) G(wi, wo, m) / (4 cos θi cos θo) with m the half vector, F the
//! conductor Fresnel term of η + ik. Beckmann (default) or GGX, isotropic `alpha` (default
//! 0.1) or anisotropic `alpha_u`/`alpha_v`, visible-normal sampling unless
//! `sample_visible` is false. One-sided; energy lost to multiple scattering between the
//! facets is not restored (as in Mitsuba), so very rough metals look darker.

use super::microfacet::{Microfacet, TexturedMicrofacet, reflect};
use super::{BsdfFlags, BsdfModel, BsdfSample, ShadingPoint, conductor};
use crate::render::texture::Tex;
use crate::spectral::{SampledSpectrum, Wavelengths};
use glam::{Vec2, Vec3};

pub const FLAGS: BsdfFlags = BsdfFlags::GLOSSY_REFLECTION;

#[derive(Clone, Debug)]
pub struct RoughConductor {
    pub microfacet: TexturedMicrofacet,
    pub eta: Tex,
    pub k: Tex,
    pub reflectance: Tex,
}

impl RoughConductor {
    pub fn at(&self, sp: &ShadingPoint, wl: &Wavelengths) -> RoughConductorAt<'_> {
        RoughConductorAt {
            m: self,
            d: self.microfacet.at(sp),
            eta: self.eta.eval(sp, wl),
            k: self.k.eval(sp, wl),
            reflectance: self.reflectance.eval(sp, wl),
        }
    }
}

/// A `RoughConductor` at one shading point: its roughness, η, k and reflectance evaluated.
#[derive(Clone, Copy, Debug)]
pub struct RoughConductorAt<'a> {
    pub m: &'a RoughConductor,
    pub d: Microfacet,
    pub eta: SampledSpectrum,
    pub k: SampledSpectrum,
    pub reflectance: SampledSpectrum,
}

impl RoughConductorAt<'_> {
    fn fresnel(&self, cos: f32) -> SampledSpectrum {
        conductor::fresnel(cos, self.eta, self.k)
    }

    /// `eval` for the half vector `h` (both directions above the surface).
    fn eval_half(&self, h: Vec3, wi: Vec3, wo: Vec3) -> SampledSpectrum {
        let d = &self.d;
        let dv = d.d(h);
        if dv == 0.0 {
            return SampledSpectrum::ZERO;
        }
        let v = dv * d.g(wi, wo, h) / (4.0 * wi.z);
        if !v.is_finite() {
            return SampledSpectrum::ZERO;
        }
        self.fresnel(wi.dot(h)) * self.reflectance * v
    }

    /// `pdf` for the half vector `m`.
    fn pdf_half(&self, m: Vec3, wi: Vec3, wo: Vec3) -> f32 {
        if wi.z <= 0.0 || wo.z <= 0.0 || wi.dot(m) <= 0.0 || wo.dot(m) <= 0.0 {
            return 0.0;
        }
        let p = self.d.reflection_pdf(wi, wo, m);
        if p.is_finite() { p } else { 0.0 }
    }
}

impl BsdfModel for RoughConductorAt<'_> {
    fn flags(&self) -> BsdfFlags {
        FLAGS
    }

    fn eval(&self, _sp: &ShadingPoint, wi: Vec3, wo: Vec3, _wl: &Wavelengths) -> SampledSpectrum {
        if wi.z <= 0.0 || wo.z <= 0.0 {
            return SampledSpectrum::ZERO;
        }
        self.eval_half((wi + wo).normalize(), wi, wo)
    }

    fn pdf(&self, _sp: &ShadingPoint, wi: Vec3, wo: Vec3, _wl: &Wavelengths) -> f32 {
        self.pdf_half((wi + wo).normalize(), wi, wo)
    }

    fn eval_pdf(
        &self,
        _sp: &ShadingPoint,
        wi: Vec3,
        wo: Vec3,
        _wl: &Wavelengths,
    ) -> (SampledSpectrum, f32) {
        if wi.z <= 0.0 || wo.z <= 0.0 {
            return (SampledSpectrum::ZERO, 0.0);
        }
        let h = (wi + wo).normalize();
        (self.eval_half(h, wi, wo), self.pdf_half(h, wi, wo))
    }

    fn sample(
        &self,
        _sp: &ShadingPoint,
        wi: Vec3,
        _u_lobe: f32,
        u2: Vec2,
        _wl: &mut Wavelengths,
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
            weight: self.fresnel(wi.dot(m)) * self.reflectance * w,
            delta: false,
            eta: 1.0,
        })
    }
}
