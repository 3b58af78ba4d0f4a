//! `pplastic`: Mitsuba 3's "polarized plastic" (after Baek et al. 2018's pBRDF), a rough
//! dielectric reflection added to a Lambertian term that the light reaches and leaves by two
//! smooth refractions:
//!
//! f·cos θo = s·F(wi·h)·D(h)·G(wi, wo, h)/(4 cos θi) + ρ·(1 − F(θi))·(1 − F(θo))·cos θo/π
//!
//! with F the dielectric Fresnel reflectance of η = int_ior/ext_ior, h the half vector,
//! Beckmann (default) or GGX, isotropic or anisotropic `alpha` (default 0.1). Unlike
//! `roughplastic` there is no internal reflection between the layers (it is not energy
//! conserving, as Mitsuba says). The specular lobe is sampled with probability s/(s + ρ)
//! of the mean reflectances, the diffuse lobe by cosine. One-sided. The polarized mode
//! treats it as depolarizing (Mitsuba's Mueller form of both terms is not reproduced).

use super::microfacet::{Microfacet, TexturedMicrofacet, reflect};
use super::{BsdfFlags, BsdfModel, BsdfSample, ShadingPoint};
use crate::optics::fresnel::fresnel_dielectric;
use crate::render::texture::Tex;
use crate::sample::{cosine_hemisphere_pdf, square_to_cosine_hemisphere};
use crate::spectral::{SampledSpectrum, Wavelengths};
use glam::{Vec2, Vec3};

pub const FLAGS: BsdfFlags = BsdfFlags::GLOSSY_REFLECTION.union(BsdfFlags::DIFFUSE_REFLECTION);

#[derive(Clone, Debug)]
pub struct PolarizedPlastic {
    pub microfacet: TexturedMicrofacet,
    /// int_ior / ext_ior.
    pub eta: f32,
    pub diffuse: Tex,
    pub specular: Tex,
    /// s / (ρ + s) of the mean reflectances: how often the specular lobe is sampled.
    pub specular_sampling_weight: f32,
}

impl PolarizedPlastic {
    pub fn at(&self, sp: &ShadingPoint, wl: &Wavelengths) -> PolarizedPlasticAt<'_> {
        PolarizedPlasticAt {
            m: self,
            d: self.microfacet.at(sp),
            diffuse: self.diffuse.eval(sp, wl),
            specular: self.specular.eval(sp, wl),
        }
    }
}

/// A `PolarizedPlastic` at one shading point: roughness and reflectances evaluated.
#[derive(Clone, Copy, Debug)]
pub struct PolarizedPlasticAt<'a> {
    pub m: &'a PolarizedPlastic,
    pub d: Microfacet,
    pub diffuse: SampledSpectrum,
    pub specular: SampledSpectrum,
}

impl PolarizedPlasticAt<'_> {
    fn fresnel(&self, cos: f32) -> f32 {
        fresnel_dielectric(cos, self.m.eta).reflectance
    }

    /// Both lobes for directions above the surface, `h` their half vector.
    fn value(&self, wi: Vec3, wo: Vec3, h: Vec3) -> SampledSpectrum {
        let mut spec = self.d.d(h) * self.d.g(wi, wo, h) / (4.0 * wi.z);
        if !spec.is_finite() {
            spec = 0.0;
        }
        let spec = self.specular * (self.fresnel(wi.dot(h)) * spec);
        let through = (1.0 - self.fresnel(wi.z)) * (1.0 - self.fresnel(wo.z));
        spec + self.diffuse * (through * wo.z * std::f32::consts::FRAC_1_PI)
    }

    fn density(&self, wi: Vec3, wo: Vec3, h: Vec3) -> f32 {
        let specular = if wi.dot(h) <= 0.0 || wo.dot(h) <= 0.0 {
            0.0
        } else {
            self.d.reflection_pdf(wi, wo, h)
        };
        let specular = if specular.is_finite() { specular } else { 0.0 };
        let p = self.m.specular_sampling_weight;
        p * specular + (1.0 - p) * cosine_hemisphere_pdf(wo)
    }
}

impl BsdfModel for PolarizedPlasticAt<'_> {
    fn flags(&self) -> BsdfFlags {
        FLAGS
    }

    fn eval(&self, _sp: &ShadingPoint, wi: Vec3, wo: Vec3, _wl: &Wavelengths) -> SampledSpectrum {
        if wi.z <= 0.0 || wo.z <= 0.0 {
            return SampledSpectrum::ZERO;
        }
        self.value(wi, wo, (wi + wo).normalize())
    }

    fn pdf(&self, _sp: &ShadingPoint, wi: Vec3, wo: Vec3, _wl: &Wavelengths) -> f32 {
        if wi.z <= 0.0 || wo.z <= 0.0 {
            return 0.0;
        }
        self.density(wi, wo, (wi + wo).normalize())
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
        (self.value(wi, wo, h), self.density(wi, wo, h))
    }

    fn sample(
        &self,
        _sp: &ShadingPoint,
        wi: Vec3,
        u_lobe: f32,
        u2: Vec2,
        _wl: &mut Wavelengths,
    ) -> Option<BsdfSample> {
        if wi.z <= 0.0 {
            return None;
        }
        let wo = if u_lobe < self.m.specular_sampling_weight {
            let (m, pdf_m) = self.d.sample(wi, u2);
            if pdf_m == 0.0 {
                return None;
            }
            reflect(wi, m)
        } else {
            square_to_cosine_hemisphere(u2)
        };
        if wo.z <= 0.0 {
            return None;
        }
        let h = (wi + wo).normalize();
        let pdf = self.density(wi, wo, h);
        if !(pdf > 0.0 && pdf.is_finite()) {
            return None;
        }
        Some(BsdfSample {
            wo,
            pdf,
            weight: self.value(wi, wo, h) * (1.0 / pdf),
            delta: false,
            eta: 1.0,
        })
    }
}
