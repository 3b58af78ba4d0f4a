//! `roughdielectric`: a rough interface between two dielectrics (Walter et al. 2007, as in
//! Mitsuba 3): microfacet reflection F·D·G / (4|cos θi|) and transmission with the
//! generalised half vector, the choice between them by F at the sampled normal.
//! Beckmann (default) or GGX, `alpha` (0.1) or `alpha_u`/`alpha_v`, `sample_visible`
//! (default true). Radiance is scaled by (η_t/η_i)⁻² on transmission, like the smooth one.
//! With `sample_visible` false, normals are drawn from Walter's widened lobe and weighted by
//! exactly f/pdf (Mitsuba 3.9.1 omits the D ratio there, a small bias).
//!
//! With a catalogue glass (`int_ior="N-BK7"`) the refracted direction depends on λ: the
//! first sampled interaction keeps only the hero wavelength (the others are terminated),
//! and such a surface is not connected to emitters (its value would differ per λ).

use super::microfacet::{Microfacet, TexturedMicrofacet, reflect};
use super::{BsdfFlags, BsdfModel, BsdfSample, ShadingPoint};
use crate::optics::fresnel::fresnel_dielectric;
use crate::render::texture::Tex;
use crate::spectral::{SampledSpectrum, Spectrum, Wavelengths};
use glam::{Vec2, Vec3};

#[derive(Clone, Debug)]
pub struct RoughDielectric {
    pub microfacet: TexturedMicrofacet,
    /// Interior / exterior index (at 587.6 nm when dispersive).
    pub eta: f32,
    /// η(λ) of a catalogue glass.
    pub dispersion: Option<Spectrum>,
    pub reflectance: Tex,
    pub transmittance: Tex,
}

impl RoughDielectric {
    pub fn at(&self, sp: &ShadingPoint, wl: &Wavelengths) -> RoughDielectricAt<'_> {
        RoughDielectricAt {
            m: self,
            d: self.microfacet.at(sp),
            reflectance: self.reflectance.eval(sp, wl),
            transmittance: self.transmittance.eval(sp, wl),
        }
    }

    pub fn flags(&self) -> BsdfFlags {
        if self.dispersion.is_some() {
            // Every sample is treated as a delta lobe (no emitter connection).
            BsdfFlags::DELTA_REFLECTION | BsdfFlags::DELTA_TRANSMISSION | BsdfFlags::DISPERSIVE
        } else {
            BsdfFlags::GLOSSY_REFLECTION | BsdfFlags::GLOSSY_TRANSMISSION
        }
    }

    /// The hero wavelength's η (the only one alive after a dispersive interaction).
    fn eta_for(&self, wl: &Wavelengths) -> f32 {
        match &self.dispersion {
            Some(c) => c.eval_at(wl.lambda[0]),
            None => self.eta,
        }
    }

    /// Walter's trick for plain D·cos sampling: a slightly wider lobe to sample from.
    fn sample_distr(&self, d: &Microfacet, cos_i: f32) -> Microfacet {
        if d.sample_visible {
            *d
        } else {
            let s = 1.2 - 0.2 * cos_i.abs().sqrt();
            Microfacet::new(d.kind, d.alpha_u * s, d.alpha_v * s, false)
        }
    }

    /// The half vector of (wi, wo), on the macro normal's side, and whether it is reflection.
    fn half(wi: Vec3, wo: Vec3, eta: f32) -> (Vec3, bool, f32) {
        let reflect = wi.z * wo.z > 0.0;
        let e = if wi.z > 0.0 { eta } else { 1.0 / eta };
        let m = (wi + wo * if reflect { 1.0 } else { e }).normalize();
        (if m.z < 0.0 { -m } else { m }, reflect, e)
    }
}

/// A `RoughDielectric` at one shading point: its roughness and tints evaluated.
#[derive(Clone, Copy, Debug)]
pub struct RoughDielectricAt<'a> {
    pub m: &'a RoughDielectric,
    pub d: Microfacet,
    pub reflectance: SampledSpectrum,
    pub transmittance: SampledSpectrum,
}

impl RoughDielectricAt<'_> {
    /// `eval` (non-dispersive, wi.z ≠ 0) for the half vector and the distribution.
    fn eval_with(
        &self,
        d: &Microfacet,
        (m, reflect, e): (Vec3, bool, f32),
        wi: Vec3,
        wo: Vec3,
    ) -> SampledSpectrum {
        let eta = self.m.eta;
        let dv = d.d(m);
        let f = fresnel_dielectric(wi.dot(m), eta).reflectance;
        let g = d.g(wi, wo, m);
        let v = if reflect {
            f * dv * g / (4.0 * wi.z.abs())
        } else {
            let (dim, dom) = (wi.dot(m), wo.dot(m));
            let scale = 1.0 / (e * e);
            (scale * (1.0 - f) * dv * g * e * e * dim * dom / (wi.z * (dim + e * dom).powi(2)))
                .abs()
        };
        if !v.is_finite() || v == 0.0 {
            return SampledSpectrum::ZERO;
        }
        let tint = if reflect {
            self.reflectance
        } else {
            self.transmittance
        };
        tint * v
    }

    /// `pdf` (non-dispersive, wi.z ≠ 0) for the half vector and the distribution.
    fn pdf_with(
        &self,
        d: &Microfacet,
        (m, reflect, e): (Vec3, bool, f32),
        wi: Vec3,
        wo: Vec3,
    ) -> f32 {
        let eta = self.m.eta;
        if wi.dot(m) * wi.z <= 0.0 || wo.dot(m) * wo.z <= 0.0 {
            return 0.0;
        }
        let dwh_dwo = if reflect {
            1.0 / (4.0 * wo.dot(m))
        } else {
            e * e * wo.dot(m) / (wi.dot(m) + e * wo.dot(m)).powi(2)
        };
        let sd = self.m.sample_distr(d, wi.z);
        let wi_up = if wi.z < 0.0 { -wi } else { wi };
        let f = fresnel_dielectric(wi.dot(m), eta).reflectance;
        let p = sd.pdf(wi_up, m) * if reflect { f } else { 1.0 - f } * dwh_dwo.abs();
        if p.is_finite() { p } else { 0.0 }
    }
}

impl BsdfModel for RoughDielectricAt<'_> {
    fn flags(&self) -> BsdfFlags {
        self.m.flags()
    }

    /// Zero for a dispersive surface: it is reached only through its own samples.
    fn eval(&self, _sp: &ShadingPoint, wi: Vec3, wo: Vec3, _wl: &Wavelengths) -> SampledSpectrum {
        if wi.z == 0.0 || self.m.dispersion.is_some() {
            return SampledSpectrum::ZERO;
        }
        let half = RoughDielectric::half(wi, wo, self.m.eta);
        self.eval_with(&self.d, half, wi, wo)
    }

    /// Zero for a dispersive surface: its samples act as delta lobes.
    fn pdf(&self, _sp: &ShadingPoint, wi: Vec3, wo: Vec3, _wl: &Wavelengths) -> f32 {
        if wi.z == 0.0 || self.m.dispersion.is_some() {
            return 0.0;
        }
        let half = RoughDielectric::half(wi, wo, self.m.eta);
        let (m, _, _) = half;
        if wi.dot(m) * wi.z <= 0.0 || wo.dot(m) * wo.z <= 0.0 {
            return 0.0;
        }
        self.pdf_with(&self.d, half, wi, wo)
    }

    fn eval_pdf(
        &self,
        _sp: &ShadingPoint,
        wi: Vec3,
        wo: Vec3,
        _wl: &Wavelengths,
    ) -> (SampledSpectrum, f32) {
        if wi.z == 0.0 || self.m.dispersion.is_some() {
            return (SampledSpectrum::ZERO, 0.0);
        }
        let half = RoughDielectric::half(wi, wo, self.m.eta);
        (
            self.eval_with(&self.d, half, wi, wo),
            self.pdf_with(&self.d, half, wi, wo),
        )
    }

    fn sample(
        &self,
        _sp: &ShadingPoint,
        wi: Vec3,
        u1: f32,
        u2: Vec2,
        wl: &mut Wavelengths,
    ) -> Option<BsdfSample> {
        if wi.z == 0.0 {
            return None;
        }
        if self.m.dispersion.is_some() {
            wl.terminate_secondary();
        }
        let eta = self.m.eta_for(wl);
        let d = self.d;
        let sd = self.m.sample_distr(&d, wi.z);
        let wi_up = if wi.z < 0.0 { -wi } else { wi };
        let (m, pdf_m) = sd.sample(wi_up, u2);
        if pdf_m == 0.0 {
            return None;
        }
        let fr = fresnel_dielectric(wi.dot(m), eta);
        let f = fr.reflectance;
        let reflect_lobe = u1 <= f;
        let (wo, mut weight, pdf_lobe, bs_eta, dwh_dwo) = if reflect_lobe {
            let wo = reflect(wi, m);
            (wo, self.reflectance, f, 1.0, 1.0 / (4.0 * wo.dot(m)))
        } else {
            let c = wi.dot(m);
            let wo = m * (c * fr.eta_ti + fr.cos_theta_t) - wi * fr.eta_ti;
            let factor = fr.eta_ti * fr.eta_ti;
            let e = fr.eta_it;
            let j = e * e * wo.dot(m) / (c + e * wo.dot(m)).powi(2);
            (wo, self.transmittance * factor, 1.0 - f, e, j)
        };
        let g = if d.sample_visible {
            d.g1(wo, m)
        } else {
            // Mitsuba 3.9.1 leaves out D(m)/D_sample(m) here, so its weight is not f/pdf
            // when it samples the widened lobe (biased by a few % per sample; measured with
            // its Python API). spektral keeps the estimator unbiased.
            d.g(wi, wo, m) * wi.dot(m) / (wi.z * m.z) * d.d(m) / sd.d(m)
        };
        if !(g > 0.0) {
            return None; // the sampled facet faces away from wi or wo: no contribution
        }
        weight *= g;
        let pdf = pdf_m * pdf_lobe * dwh_dwo.abs();
        // A sample must leave on the side its lobe says (reflection stays, refraction crosses).
        let crosses = wo.z * wi.z < 0.0;
        if crosses == reflect_lobe || !(pdf > 0.0 && pdf.is_finite()) || !weight.is_finite() {
            return None;
        }
        Some(BsdfSample {
            wo,
            pdf,
            weight,
            // A dispersive surface is not connected to emitters; its samples take all the weight.
            delta: self.m.dispersion.is_some(),
            eta: bs_eta,
        })
    }
}
