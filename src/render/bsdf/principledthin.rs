//! `principledthin`: the thin-surface variant of the Disney BSDF (Burley 2015 §5.4) as
//! Mitsuba 3.9.1 implements it, for sheets without an inside (leaves, paper, curtains). Both
//! sides behave alike (the model is evaluated with wi turned to the front).
//!
//! | parameter | default | meaning |
//! |---|---|---|
//! | base_color | 0.5 | spectrum or texture |
//! | roughness | 0.5 | GGX roughness of the reflection, α = max(0.001, roughness²) |
//! | anisotropic | 0 | as in `principled` |
//! | spec_trans | 0 | weight of the specular lobes (reflection and transmission) against the diffuse ones |
//! | eta | 1.5 | the sheet's relative index (float or texture): Fresnel of both specular lobes, and the transmission's roughness (0.65·η − 0.35)·roughness (Burley 2015, fig. 15) |
//! | spec_tint | 0 | tints the specular reflection towards base_color / luminance |
//! | diff_trans | 0 | 0–2: the share of diffuse light transmitted, diff_trans / 2 |
//! | sheen, sheen_tint, flatness | 0 | as in `principled` |
//! | specular_reflectance_sampling_rate, specular_transmittance_sampling_rate, diffuse_reflectance_sampling_rate, diffuse_transmittance_sampling_rate | 1 | lobe-selection weights |
//!
//! The specular transmission is a GGX reflection mirrored to the other side (no bending),
//! tinted by base_color, weighted by 1 − F; the diffuse transmission is Lambertian. As in
//! Mitsuba, the transmitted half vector must satisfy the same facet-side test as Mitsuba's
//! (which drops part of that lobe), so the images agree. All floats except the sampling
//! rates may be textures.

use super::principled::{
    Guarded, Lobe, compatible, diffuse_shape, dist_params, ggx, luminance, r0_of_eta,
    schlick_spectrum, schlick_weight, sheen_color, tint_color,
};
use super::{BsdfFlags, BsdfModel, BsdfSample, ShadingPoint};
use crate::optics::fresnel::fresnel_dielectric;
use crate::render::bsdf::microfacet::{Microfacet, reflect};
use crate::render::texture::Tex;
use crate::sample::square_to_cosine_hemisphere;
use crate::spectral::{SampledSpectrum, Wavelengths};
use glam::{Vec2, Vec3};
use std::f32::consts::FRAC_1_PI;

#[derive(Clone, Debug)]
pub struct PrincipledThin {
    pub base_color: Tex,
    pub roughness: Tex,
    pub anisotropic: Lobe,
    pub spec_trans: Lobe,
    pub spec_tint: Lobe,
    pub sheen: Lobe,
    pub sheen_tint: Lobe,
    pub flatness: Lobe,
    pub diff_trans: Lobe,
    pub eta: Tex,
    pub spec_refl_srate: f32,
    pub spec_trans_srate: f32,
    pub diff_refl_srate: f32,
    pub diff_trans_srate: f32,
}

#[derive(Clone, Copy, Debug)]
struct Params {
    anisotropic: f32,
    roughness: f32,
    spec_trans: f32,
    /// diff_trans / 2, in [0, 1].
    diff_trans: f32,
    eta: f32,
}

/// Normalised probabilities of specular reflection, specular transmission, diffuse
/// reflection and diffuse transmission.
struct Probs {
    spec_reflect: f32,
    spec_trans: f32,
    diff_reflect: f32,
    diff_trans: f32,
}

fn read(t: &Lobe, uv: Vec2) -> f32 {
    t.as_ref().map_or(0.0, |t| t.eval_1(uv))
}

fn up(v: Vec3, cos: f32) -> Vec3 {
    if cos < 0.0 { -v } else { v }
}

impl PrincipledThin {
    /// This BSDF at one shading point: every texture read once.
    pub fn at(&self, sp: &ShadingPoint, wl: &Wavelengths) -> PrincipledThinAt<'_> {
        let uv = sp.uv;
        let p = self.params(uv);
        PrincipledThinAt {
            m: self,
            reflect_d: self.reflect_distr(&p),
            trans_d: self.trans_distr(&p),
            p,
            base: self.base_color.eval(uv, wl),
            spec_tint: read(&self.spec_tint, uv),
            flatness: self.flatness.as_ref().map(|t| t.eval_1(uv)),
            sheen: read(&self.sheen, uv),
            sheen_tint: self.sheen_tint.as_ref().map(|t| t.eval_1(uv)),
        }
    }

    pub fn flags(&self) -> BsdfFlags {
        BsdfFlags::DIFFUSE_REFLECTION
            | BsdfFlags::GLOSSY_REFLECTION
            | BsdfFlags::GLOSSY_TRANSMISSION
            | BsdfFlags::DIFFUSE_TRANSMISSION
    }

    fn params(&self, uv: Vec2) -> Params {
        Params {
            anisotropic: read(&self.anisotropic, uv),
            roughness: self.roughness.eval_1(uv),
            spec_trans: read(&self.spec_trans, uv),
            diff_trans: read(&self.diff_trans, uv) / 2.0,
            eta: self.eta.eval_1(uv),
        }
    }

    fn distr(&self, anisotropic: f32, roughness: f32) -> Microfacet {
        let (ax, ay) = if self.anisotropic.is_some() {
            dist_params(anisotropic, roughness)
        } else {
            let a = (roughness * roughness).max(0.001);
            (a, a)
        };
        ggx(ax, ay)
    }

    /// The reflection lobe's distribution.
    fn reflect_distr(&self, p: &Params) -> Microfacet {
        self.distr(p.anisotropic, p.roughness)
    }

    /// The transmission lobe's: roughness scaled by 0.65·η − 0.35.
    fn trans_distr(&self, p: &Params) -> Microfacet {
        self.distr(p.anisotropic, (0.65 * p.eta - 0.35) * p.roughness)
    }

    fn probs(&self, p: &Params) -> Probs {
        let has_st = self.spec_trans.is_some();
        let sr = if has_st {
            p.spec_trans * self.spec_refl_srate / 2.0
        } else {
            0.0
        };
        let st = if has_st {
            p.spec_trans * self.spec_trans_srate / 2.0
        } else {
            0.0
        };
        let dr = self.diff_refl_srate * (1.0 - p.spec_trans) * (1.0 - p.diff_trans);
        let dt = if self.diff_trans.is_some() {
            self.diff_trans_srate * (1.0 - p.spec_trans) * p.diff_trans
        } else {
            0.0
        };
        let inv = 1.0 / (sr + st + dr + dt);
        Probs {
            spec_reflect: sr * inv,
            spec_trans: st * inv,
            diff_reflect: dr * inv,
            diff_trans: dt * inv,
        }
    }
}

/// A `PrincipledThin` at one shading point: its parameters and colours read.
#[derive(Clone, Copy, Debug)]
pub struct PrincipledThinAt<'a> {
    pub m: &'a PrincipledThin,
    p: Params,
    reflect_d: Microfacet,
    trans_d: Microfacet,
    base: SampledSpectrum,
    spec_tint: f32,
    flatness: Option<f32>,
    sheen: f32,
    sheen_tint: Option<f32>,
}

impl Guarded for PrincipledThinAt<'_> {
    /// Nothing: eval and pdf share no work.
    type Pair = ();

    fn pair(&self, _wi: Vec3, _wo: Vec3) {}

    /// `eval` (wi.z ≠ 0), before the finiteness check.
    fn value(&self, _: &(), wi: Vec3, wo: Vec3, wl: &Wavelengths) -> SampledSpectrum {
        let p = &self.p;
        let base = self.base;
        // Turn both directions so that wi is on the front.
        let (wi, wo) = (up(wi, wi.z), up(wo, wi.z));
        let ci = wi.z;
        let co = wo.z;
        let reflect = co > 0.0;
        let refract = co < 0.0;
        let wo_r = Vec3::new(wo.x, wo.y, wo.z.abs());
        let h = (wi + wo_r).normalize();
        let st = p.spec_trans;
        let dt = p.diff_trans;
        let mut value = SampledSpectrum::ZERO;

        if self.m.spec_trans.is_some() {
            let fr = fresnel_dielectric(wi.dot(h), p.eta).reflectance;
            if st > 0.0 && reflect && compatible(h, wi, wo, ci, true) {
                let d = self.reflect_d;
                let spec_tint = self.spec_tint;
                let f_schlick = if self.m.spec_tint.is_some() {
                    let f0 = tint_color(base, luminance(base, wl)) * r0_of_eta(p.eta);
                    schlick_spectrum(f0, wi.dot(h), p.eta)
                } else {
                    SampledSpectrum::ZERO
                };
                let f = SampledSpectrum::splat(fr * (1.0 - spec_tint)) + f_schlick * spec_tint;
                value = value + f * (st * d.d(h) * d.g(wi, wo, h) / (4.0 * ci));
            }
            if st > 0.0 && refract && compatible(h, wi, wo, ci, false) {
                let d = self.trans_d;
                value = value + base * (st * (1.0 - fr) * d.d(h) * d.g(wi, wo, h) / (4.0 * ci));
            }
        }

        if reflect && st < 1.0 && dt < 1.0 {
            let cos_d = h.dot(wo);
            let flat = self.flatness;
            let shape = diffuse_shape(ci, co.abs(), cos_d, p.roughness, flat);
            value = value + base * ((1.0 - st) * co * FRAC_1_PI * (1.0 - dt) * shape);
            let sheen = self.sheen;
            if self.m.sheen.is_some() && sheen > 0.0 {
                let fd = schlick_weight(cos_d.abs());
                let tint = self.sheen_tint;
                value = value
                    + sheen_color(base, tint, wl)
                        * (sheen * (1.0 - st) * fd * (1.0 - dt) * co.abs());
            }
        }

        if self.m.diff_trans.is_some() && refract && st < 1.0 && dt > 0.0 {
            value = value + base * ((1.0 - st) * dt * FRAC_1_PI * co.abs());
        }
        value
    }

    /// `pdf` (wi.z ≠ 0), before the finiteness check.
    fn density(&self, _: &(), wi: Vec3, wo: Vec3) -> f32 {
        let p = &self.p;
        let (wi, wo) = (up(wi, wi.z), up(wo, wi.z));
        let co = wo.z;
        let reflect = co > 0.0;
        let refract = co < 0.0;
        let pr = self.m.probs(p);
        let mut pdf = 0.0;
        if self.m.spec_trans.is_some() {
            let wo_r = Vec3::new(wo.x, wo.y, wo.z.abs());
            let h = (wi + wo_r).normalize();
            let dwh_dwo = (1.0 / (4.0 * wo_r.dot(h))).abs();
            if compatible(h, wi, wo, wi.z, true) && reflect {
                pdf += pr.spec_reflect * self.reflect_d.pdf(wi, h) * dwh_dwo;
            }
            if compatible(h, wi, wo, wi.z, false) && refract {
                pdf += pr.spec_trans * self.trans_d.pdf(wi, h) * dwh_dwo;
            }
        }
        if reflect {
            pdf += pr.diff_reflect * co * FRAC_1_PI;
        }
        if self.m.diff_trans.is_some() && refract {
            pdf += pr.diff_trans * (-co) * FRAC_1_PI;
        }
        pdf
    }
}

impl BsdfModel for PrincipledThinAt<'_> {
    fn flags(&self) -> BsdfFlags {
        self.m.flags()
    }

    guarded_eval_pdf!();

    fn sample(
        &self,
        sp: &ShadingPoint,
        wi_in: Vec3,
        u1: f32,
        u2: Vec2,
        wl: &mut Wavelengths,
    ) -> Option<BsdfSample> {
        let ci = wi_in.z;
        if ci == 0.0 {
            return None;
        }
        let p = self.p;
        let wi = up(wi_in, ci);
        let pr = self.m.probs(&p);
        let has_st = self.m.spec_trans.is_some();
        let wo = if has_st && u1 < pr.spec_reflect {
            let (m, _) = self.reflect_d.sample(wi, u2);
            let wo = reflect(wi, m);
            if !(wo.z > 0.0 && compatible(m, wi, wo, wi.z, true)) {
                return None;
            }
            wo
        } else if has_st && u1 < pr.spec_reflect + pr.spec_trans {
            let (m, _) = self.trans_d.sample(wi, u2);
            let r = reflect(wi, m);
            let wo = Vec3::new(r.x, r.y, -r.z);
            if !(wo.z < 0.0 && compatible(m, wi, wo, wi.z, false)) {
                return None;
            }
            wo
        } else if u1 < pr.spec_reflect + pr.spec_trans + pr.diff_reflect {
            square_to_cosine_hemisphere(u2)
        } else if self.m.diff_trans.is_some() {
            -square_to_cosine_hemisphere(u2)
        } else {
            return None;
        };
        let wo = up(wo, ci);
        let (value, pdf) = self.eval_pdf(sp, wi_in, wo, wl);
        BsdfSample::from_eval(wo, pdf, value, 1.0)
    }
}
