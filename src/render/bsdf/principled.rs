//! `principled`: the Disney BSDF (Burley 2012, 2015) as Mitsuba 3.9.1 implements it.
//!
//! Parameters (all floats may be textures except `eta`, `specular` and the sampling rates;
//! `base_color` is a spectrum or texture):
//!
//! | parameter | default | meaning |
//! |---|---|---|
//! | base_color | 0.5 | colour of the diffuse, metallic and transmitted light |
//! | roughness | 0.5 | GGX roughness of the main lobes, α = max(0.001, roughness²) |
//! | anisotropic | 0 | αu = α / √(1 − 0.9·a), αv = α·√(1 − 0.9·a) (each at least 0.001) |
//! | metallic | 0 | blends towards a Schlick metal whose F0 is base_color |
//! | spec_trans | 0 | blends the diffuse base towards rough glass (transmission tinted by √base_color) |
//! | eta or specular | specular 0.5 | interior/exterior index, or Burley's `specular`: η = 2 / (1 − √(0.08·specular)) − 1 (not both) |
//! | spec_tint | 0 | tints the dielectric reflection towards base_color / luminance |
//! | sheen, sheen_tint | 0 | Schlick-weighted grazing sheen, tinted towards base_color |
//! | flatness | 0 | blends the diffuse towards Hanrahan–Krueger-like fake subsurface |
//! | clearcoat, clearcoat_gloss | 0 | a GTR1 coat, α from 0.1 (gloss 0) to 0.001 (gloss 1), Schlick F0 = 0.04 |
//! | main_specular_sampling_rate, clearcoat_sampling_rate, diffuse_reflectance_sampling_rate | 1 | lobe-selection weights |
//!
//! The lobes: diffuse with retro-reflection (and fake subsurface), weight
//! (1 − metallic)(1 − spec_trans), front side only; sheen, weight (1 − metallic); the main
//! GGX reflection with a Fresnel term that mixes the dielectric Fresnel of η (weight
//! (1 − metallic)(1 − spec_tint)), a Schlick metal and a Schlick tinted dielectric; GGX
//! transmission, weight (1 − metallic)·spec_trans; the clearcoat, ¼·clearcoat, reflection on
//! the front side only. Seen from inside, only the dielectric reflection and transmission
//! are left. Sampling picks diffuse, clearcoat, transmission or reflection with Mitsuba's
//! probabilities (the reflection/transmission split by the Fresnel term at the sampled
//! normal) and its visible-normal GGX sampling; the weight is eval / pdf of the whole
//! mixture, as in Mitsuba. The model follows Mitsuba's formulas where they differ from the
//! papers (e.g. the clearcoat has no 1/(4 cos θi cos θo)), since its images are the
//! reference. Not energy conserving by construction, but it gains no energy in a furnace
//! (tests/principled.rs). Luminance for the tints is Mitsuba's: the mean of ȳ(λ)·c(λ)
//! over the sampled wavelengths. Radiance is scaled by (ηi/ηt)² on transmission.
//!
//! The model's building blocks that `principledthin` shares live here too.

use super::microfacet::{Microfacet, MicrofacetType, reflect};
use super::{BsdfFlags, BsdfModel, BsdfSample, ShadingPoint};
use crate::optics::fresnel::fresnel_dielectric;
use crate::render::texture::Tex;
use crate::sample::square_to_cosine_hemisphere;
use crate::spectral::{SampledSpectrum, Wavelengths};
use glam::{Vec2, Vec3};
use std::f32::consts::{FRAC_1_PI, PI};

/// A parameter that Mitsuba switches off when it is absent or the float 0 (its `get_flag`):
/// `None` then, and the lobe's code is skipped exactly as Mitsuba skips it.
pub type Lobe = Option<Tex>;

fn read(t: &Lobe, uv: Vec2) -> f32 {
    t.as_ref().map_or(0.0, |t| t.eval_1(uv))
}

#[derive(Clone, Debug)]
pub struct Principled {
    pub base_color: Tex,
    pub roughness: Tex,
    pub anisotropic: Lobe,
    pub metallic: Lobe,
    pub spec_trans: Lobe,
    pub spec_tint: Lobe,
    pub sheen: Lobe,
    pub sheen_tint: Lobe,
    pub flatness: Lobe,
    pub clearcoat: Lobe,
    pub clearcoat_gloss: Tex,
    /// Interior / exterior index, after Mitsuba's adjustments (1.001 for 1 with spec_trans).
    pub eta: f32,
    pub spec_srate: f32,
    pub clearcoat_srate: f32,
    pub diff_refl_srate: f32,
}

pub use crate::optics::eta_from_specular;

/// Schlick's weight (1 − cos)⁵, the argument clamped to [0, 1].
pub fn schlick_weight(cos: f32) -> f32 {
    let m = (1.0 - cos).clamp(0.0, 1.0);
    let m2 = m * m;
    m2 * m2 * m
}

/// Schlick's Fresnel with F0 = `r0` at the microfacet cosine `cos_i` (signed: negative
/// inside) for the relative index `eta`; seen from the optically thinner side the
/// refracted angle is used (Mitsuba's `calc_schlick`).
pub fn schlick(r0: f32, cos_i: f32, eta: f32) -> f32 {
    let outside = cos_i >= 0.0;
    let (eta_it, eta_ti) = if outside {
        (eta, 1.0 / eta)
    } else {
        (1.0 / eta, eta)
    };
    let w = if eta_it > 1.0 {
        schlick_weight(cos_i.abs())
    } else {
        let ct2 = 1.0 - (1.0 - cos_i * cos_i) * eta_ti * eta_ti;
        schlick_weight(ct2.max(0.0).sqrt())
    };
    r0 + (1.0 - r0) * w
}

pub fn schlick_spectrum(r0: SampledSpectrum, cos_i: f32, eta: f32) -> SampledSpectrum {
    r0.map(|r| schlick(r, cos_i, eta))
}

/// F0 of a dielectric of relative index `eta`.
pub fn r0_of_eta(eta: f32) -> f32 {
    ((eta - 1.0) / (eta + 1.0)).powi(2)
}

/// Mitsuba's luminance of a sampled spectrum: mean over the wavelengths of ȳ(λ)·c(λ).
pub fn luminance(c: SampledSpectrum, wl: &Wavelengths) -> f32 {
    let mut s = 0.0;
    for i in 0..c.0.len() {
        s += crate::spectral::cie::cmf(wl.lambda[i])[1] * c.0[i];
    }
    s / c.0.len() as f32
}

/// base_color / luminance (1 where the luminance is not positive).
pub fn tint_color(base: SampledSpectrum, lum: f32) -> SampledSpectrum {
    if lum > 0.0 {
        base * (1.0 / lum)
    } else {
        SampledSpectrum::ONE
    }
}

/// (αu, αv) from roughness and anisotropy (Burley's mapping, floored at 0.001).
pub fn dist_params(anisotropic: f32, roughness: f32) -> (f32, f32) {
    let r2 = roughness * roughness;
    let aspect = (1.0 - 0.9 * anisotropic).sqrt();
    ((r2 / aspect).max(0.001), (r2 * aspect).max(0.001))
}

pub fn ggx(ax: f32, ay: f32) -> Microfacet {
    Microfacet::new(MicrofacetType::Ggx, ax, ay, true)
}

/// wi and wo lie on the sides a facet `m` allows: both in front of m (reflection), or wi in
/// front and wo behind (transmission); m is first turned to wi's side of the macro surface.
pub fn compatible(m: Vec3, wi: Vec3, wo: Vec3, cos_i: f32, reflection: bool) -> bool {
    let mm = if cos_i < 0.0 { -m } else { m };
    wi.dot(mm) > 0.0
        && if reflection {
            wo.dot(mm) > 0.0
        } else {
            wo.dot(-mm) > 0.0
        }
}

/// Lambertian-like diffuse with retro-reflection and optional fake subsurface (Burley 2015
/// §5.3), per unit base colour and without 1/π: `cos_d` = h·wo.
pub fn diffuse_shape(
    cos_i: f32,
    cos_o: f32,
    cos_d: f32,
    roughness: f32,
    flatness: Option<f32>,
) -> f32 {
    let fo = schlick_weight(cos_o);
    let fi = schlick_weight(cos_i);
    let f_diff = (1.0 - 0.5 * fi) * (1.0 - 0.5 * fo);
    let rr = 2.0 * roughness * cos_d * cos_d;
    let f_retro = rr * (fo + fi + fo * fi * (rr - 1.0));
    match flatness {
        None => f_diff + f_retro,
        Some(flat) => {
            let fss90 = rr / 2.0;
            let fss = (1.0 + fo * (fss90 - 1.0)) * (1.0 + fi * (fss90 - 1.0));
            let f_ss = 1.25 * (fss * (1.0 / (cos_o + cos_i) - 0.5) + 0.5);
            let base = f_diff + f_retro;
            base + flat * (f_ss - base)
        }
    }
}

/// The sheen colour: 1 lerped towards base_color / luminance by `sheen_tint`.
pub fn sheen_color(
    base: SampledSpectrum,
    sheen_tint: Option<f32>,
    wl: &Wavelengths,
) -> SampledSpectrum {
    match sheen_tint {
        None => SampledSpectrum::ONE,
        Some(t) => {
            let c = tint_color(base, luminance(base, wl));
            c.map(|v| 1.0 + t * (v - 1.0))
        }
    }
}

/// Burley's GTR1 (γ = 1) distribution of the clearcoat, isotropic, sampled as D·cos θ.
#[derive(Clone, Copy, Debug)]
pub struct Gtr1 {
    pub alpha: f32,
}

impl Gtr1 {
    pub fn d(&self, m: Vec3) -> f32 {
        let a2 = self.alpha * self.alpha;
        let c2 = m.z * m.z;
        let r = (a2 - 1.0) / (PI * a2.ln() * (1.0 + (a2 - 1.0) * c2));
        if r * m.z > 1e-20 { r } else { 0.0 }
    }

    pub fn pdf(&self, m: Vec3) -> f32 {
        if m.z < 0.0 { 0.0 } else { m.z * self.d(m) }
    }

    pub fn sample(&self, u: Vec2) -> Vec3 {
        let (s, c) = (2.0 * PI * u.x).sin_cos();
        let a2 = self.alpha * self.alpha;
        let ct2 = (1.0 - a2.powf(1.0 - u.y)) / (1.0 - a2);
        let st = (1.0 - ct2).max(0.0).sqrt();
        Vec3::new(c * st, s * st, ct2.max(0.0).sqrt())
    }
}

/// Separable Smith G1 of GGX with a fixed α (the clearcoat's masking, α = 0.25).
fn smith_ggx1(v: Vec3, m: Vec3, alpha: f32) -> f32 {
    if v.dot(m) * v.z <= 0.0 {
        return 0.0;
    }
    if v.z == 1.0 {
        return 1.0;
    }
    let c2 = v.z * v.z;
    let t2 = (1.0 - c2) / c2;
    2.0 / (1.0 + (1.0 + alpha * alpha * t2).sqrt())
}

/// The guards `principled` and `principledthin` share around their eval and pdf (as
/// Mitsuba has them): nothing when wi lies in the surface (wi.z = 0), a value or density
/// that is not finite counts as 0. `eval_pdf` computes their shared part once.
pub(super) trait Guarded {
    /// What eval and pdf share for one pair of directions.
    type Pair;
    fn pair(&self, wi: Vec3, wo: Vec3) -> Self::Pair;
    fn value(&self, pair: &Self::Pair, wi: Vec3, wo: Vec3, wl: &Wavelengths) -> SampledSpectrum;
    fn density(&self, pair: &Self::Pair, wi: Vec3, wo: Vec3) -> f32;

    fn guarded_eval(&self, wi: Vec3, wo: Vec3, wl: &Wavelengths) -> SampledSpectrum {
        if wi.z == 0.0 {
            return SampledSpectrum::ZERO;
        }
        self.value(&self.pair(wi, wo), wi, wo, wl).finite_or_zero()
    }

    fn guarded_pdf(&self, wi: Vec3, wo: Vec3) -> f32 {
        if wi.z == 0.0 {
            return 0.0;
        }
        let v = self.density(&self.pair(wi, wo), wi, wo);
        if v.is_finite() { v } else { 0.0 }
    }

    fn guarded_eval_pdf(&self, wi: Vec3, wo: Vec3, wl: &Wavelengths) -> (SampledSpectrum, f32) {
        if wi.z == 0.0 {
            return (SampledSpectrum::ZERO, 0.0);
        }
        let pair = self.pair(wi, wo);
        let v = self.value(&pair, wi, wo, wl).finite_or_zero();
        let pdf = self.density(&pair, wi, wo);
        (v, if pdf.is_finite() { pdf } else { 0.0 })
    }
}

/// Per-point parameters of `principled`.
#[derive(Clone, Copy, Debug)]
struct Params {
    anisotropic: f32,
    roughness: f32,
    spec_trans: f32,
    metallic: f32,
    clearcoat: f32,
}

/// What `eval` and `pdf` share for one pair of directions (wi.z ≠ 0).
pub(super) struct Pair {
    p: Params,
    front: bool,
    h: Vec3,
    reflect: bool,
    refract: bool,
    eta_path: f32,
    d: Microfacet,
    fr: f32,
}

/// The lobe-selection probabilities (diffuse, clearcoat, transmission, reflection),
/// normalised, for the dielectric Fresnel `f`.
struct Probs {
    diffuse: f32,
    clearcoat: f32,
    trans: f32,
    reflect: f32,
}

impl Principled {
    /// This BSDF at one shading point: every texture read once.
    pub fn at(&self, sp: &ShadingPoint, wl: &Wavelengths) -> PrincipledAt<'_> {
        let uv = sp.uv;
        let p = self.params(uv);
        PrincipledAt {
            m: self,
            d: self.distr(&p),
            p,
            base: self.base_color.eval(uv, wl),
            spec_tint: read(&self.spec_tint, uv),
            coat: self.coat(uv),
            flatness: self.flatness.as_ref().map(|t| t.eval_1(uv)),
            sheen: read(&self.sheen, uv),
            sheen_tint: self.sheen_tint.as_ref().map(|t| t.eval_1(uv)),
        }
    }

    pub fn flags(&self) -> BsdfFlags {
        let f = BsdfFlags::DIFFUSE_REFLECTION | BsdfFlags::GLOSSY_REFLECTION;
        if self.spec_trans.is_some() {
            f | BsdfFlags::GLOSSY_TRANSMISSION
        } else {
            f
        }
    }

    fn params(&self, uv: Vec2) -> Params {
        Params {
            anisotropic: read(&self.anisotropic, uv),
            roughness: self.roughness.eval_1(uv),
            spec_trans: read(&self.spec_trans, uv),
            metallic: read(&self.metallic, uv),
            clearcoat: read(&self.clearcoat, uv),
        }
    }

    fn distr(&self, p: &Params) -> Microfacet {
        let (ax, ay) = if self.anisotropic.is_some() {
            dist_params(p.anisotropic, p.roughness)
        } else {
            let a = (p.roughness * p.roughness).max(0.001);
            (a, a)
        };
        ggx(ax, ay)
    }

    fn coat(&self, uv: Vec2) -> Gtr1 {
        let g = self.clearcoat_gloss.eval_1(uv);
        Gtr1 {
            alpha: 0.1 + g * (0.001 - 0.1),
        }
    }

    fn probs(&self, p: &Params, front: bool, f: f32) -> Probs {
        let brdf = (1.0 - p.metallic) * (1.0 - p.spec_trans);
        let bsdf = if self.spec_trans.is_some() {
            (1.0 - p.metallic) * p.spec_trans
        } else {
            0.0
        };
        let (mut r, mut t, mut c, mut d);
        if front {
            r = self.spec_srate * (1.0 - bsdf * (1.0 - f));
            t = self.spec_srate * bsdf * (1.0 - f);
            c = 0.25 * p.clearcoat * self.clearcoat_srate;
            d = brdf * self.diff_refl_srate;
        } else {
            r = f;
            t = 1.0 - f;
            c = 0.0;
            d = 0.0;
        }
        if self.spec_trans.is_none() {
            t = 0.0;
        }
        if self.clearcoat.is_none() {
            c = 0.0;
        }
        let inv = 1.0 / (r + t + c + d);
        r *= inv;
        t *= inv;
        c *= inv;
        d *= inv;
        Probs {
            diffuse: d,
            clearcoat: c,
            trans: t,
            reflect: r,
        }
    }

    /// The half vector of (wi, wo) on the macro normal's side, reflection or refraction.
    fn half(&self, wi: Vec3, wo: Vec3) -> (Vec3, bool, bool, f32) {
        let front = wi.z > 0.0;
        let eta_path = if front { self.eta } else { 1.0 / self.eta };
        let reflect = wi.z * wo.z > 0.0;
        let refract = wi.z * wo.z < 0.0;
        let h = (wi + wo * if reflect { 1.0 } else { eta_path }).normalize();
        let h = if h.z.is_sign_negative() { -h } else { h };
        (h, reflect, refract, eta_path)
    }
}

/// A `Principled` at one shading point: its parameters and colours read.
#[derive(Clone, Copy, Debug)]
pub struct PrincipledAt<'a> {
    pub m: &'a Principled,
    p: Params,
    d: Microfacet,
    base: SampledSpectrum,
    spec_tint: f32,
    coat: Gtr1,
    flatness: Option<f32>,
    sheen: f32,
    sheen_tint: Option<f32>,
}

impl Guarded for PrincipledAt<'_> {
    type Pair = Pair;

    /// The shared part of `eval` and `pdf` (wi.z ≠ 0).
    fn pair(&self, wi: Vec3, wo: Vec3) -> Pair {
        let p = self.p;
        let front = wi.z > 0.0;
        let (h, reflect, refract, eta_path) = self.m.half(wi, wo);
        let d = self.d;
        let fr = fresnel_dielectric(wi.dot(h), self.m.eta).reflectance;
        Pair {
            p,
            front,
            h,
            reflect,
            refract,
            eta_path,
            d,
            fr,
        }
    }

    fn value(&self, pair: &Pair, wi: Vec3, wo: Vec3, wl: &Wavelengths) -> SampledSpectrum {
        let ci = wi.z;
        let Pair {
            ref p,
            front,
            h,
            reflect,
            refract,
            eta_path,
            ref d,
            fr,
        } = *pair;
        let base = self.base;
        let brdf = (1.0 - p.metallic) * (1.0 - p.spec_trans);
        let bsdf = (1.0 - p.metallic) * p.spec_trans;
        let co = wo.z;
        let refl_ok = compatible(h, wi, wo, ci, true);
        let refr_ok = compatible(h, wi, wo, ci, false);

        let dv = d.d(h);
        let g = d.g(wi, wo, h);
        let mut value = SampledSpectrum::ZERO;

        // Main reflection.
        if reflect && refl_ok && fr > 0.0 {
            let spec_tint = self.spec_tint;
            let cos = wi.dot(h);
            let f = if front {
                let mut f_schlick = SampledSpectrum::ZERO;
                if self.m.metallic.is_some() {
                    f_schlick = f_schlick + schlick_spectrum(base, cos, self.m.eta) * p.metallic;
                }
                if self.m.spec_tint.is_some() {
                    let eta_it = if cos >= 0.0 {
                        self.m.eta
                    } else {
                        1.0 / self.m.eta
                    };
                    let f0 = tint_color(base, luminance(base, wl)) * r0_of_eta(eta_it);
                    f_schlick = f_schlick
                        + schlick_spectrum(f0, cos, self.m.eta) * ((1.0 - p.metallic) * spec_tint);
                }
                f_schlick + SampledSpectrum::splat((1.0 - p.metallic) * (1.0 - spec_tint) * fr)
            } else {
                SampledSpectrum::splat(bsdf * fr)
            };
            value = value + f * (dv * g / (4.0 * ci.abs()));
        }

        // Main transmission.
        if self.m.spec_trans.is_some() && bsdf > 0.0 && refract && refr_ok && fr < 1.0 {
            let scale = 1.0 / (eta_path * eta_path);
            let (dih, doh) = (wi.dot(h), wo.dot(h));
            let t = (scale * (1.0 - fr) * dv * g * eta_path * eta_path * dih * doh
                / (ci * (dih + eta_path * doh).powi(2)))
            .abs();
            value = value + base.map(|b| b.sqrt()) * (bsdf * t);
        }

        // Clearcoat.
        if self.m.clearcoat.is_some() && p.clearcoat > 0.0 && reflect && refl_ok && front {
            let fcc = schlick(0.04, wi.dot(h), self.m.eta);
            let dcc = self.coat.d(h);
            let gcc = smith_ggx1(wi, h, 0.25) * smith_ggx1(wo, h, 0.25);
            value = value + SampledSpectrum::splat(p.clearcoat * 0.25 * fcc * dcc * gcc * co.abs());
        }

        // Diffuse, retro-reflection, fake subsurface and sheen.
        if brdf > 0.0 && reflect && front {
            let cos_d = h.dot(wo);
            let flat = self.flatness;
            let shape = diffuse_shape(ci.abs(), co.abs(), cos_d, p.roughness, flat);
            value = value + base * (brdf * co.abs() * FRAC_1_PI * shape);
            let sheen = self.sheen;
            if self.m.sheen.is_some() && sheen > 0.0 && 1.0 - p.metallic > 0.0 {
                let fd = schlick_weight(cos_d.abs());
                let tint = self.sheen_tint;
                value = value
                    + sheen_color(base, tint, wl) * (sheen * (1.0 - p.metallic) * fd * co.abs());
            }
        }
        value
    }

    fn density(&self, pair: &Pair, wi: Vec3, wo: Vec3) -> f32 {
        let ci = wi.z;
        let Pair {
            ref p,
            front,
            h,
            reflect,
            refract,
            eta_path,
            ref d,
            fr,
        } = *pair;
        let pr = self.m.probs(p, front, fr);
        let (dih, doh) = (wi.dot(h), wo.dot(h));
        let dwh_dwo = if self.m.spec_trans.is_some() && !reflect {
            (eta_path * eta_path * doh / (dih + eta_path * doh).powi(2)).abs()
        } else {
            (1.0 / (4.0 * doh)).abs()
        };
        let wi_up = if ci < 0.0 { -wi } else { wi };
        let refl_ok = compatible(h, wi, wo, ci, true) && reflect;
        let mut pdf = 0.0;
        if refl_ok {
            pdf += pr.reflect * d.pdf(wi_up, h) * dwh_dwo;
        }
        if reflect {
            // Mitsuba's cosine pdf, unclamped (its weight is 0 where wo.z < 0).
            pdf += pr.diffuse * wo.z * FRAC_1_PI;
        }
        if self.m.spec_trans.is_some() && compatible(h, wi, wo, ci, false) && refract {
            pdf += pr.trans * d.pdf(wi_up, h) * dwh_dwo;
        }
        if self.m.clearcoat.is_some() && refl_ok {
            pdf += pr.clearcoat * self.coat.pdf(h) * dwh_dwo;
        }
        pdf
    }
}

impl BsdfModel for PrincipledAt<'_> {
    fn flags(&self) -> BsdfFlags {
        self.m.flags()
    }

    guarded_eval_pdf!();

    fn sample(
        &self,
        sp: &ShadingPoint,
        wi: Vec3,
        u1: f32,
        u2: Vec2,
        wl: &mut Wavelengths,
    ) -> Option<BsdfSample> {
        let ci = wi.z;
        if ci == 0.0 {
            return None;
        }
        let p = self.p;
        let bsdf = if self.m.spec_trans.is_some() {
            (1.0 - p.metallic) * p.spec_trans
        } else {
            0.0
        };
        let front = ci > 0.0;
        if !(front || bsdf > 0.0) {
            return None;
        }
        let d = self.d;
        let wi_up = if ci < 0.0 { -wi } else { wi };
        let (m, _) = d.sample(wi_up, u2);
        let fr = fresnel_dielectric(wi.dot(m), self.m.eta);
        let pr = self.m.probs(&p, front, fr.reflectance);

        let (wo, eta) = if u1 < pr.diffuse {
            let wo = square_to_cosine_hemisphere(u2);
            if ci * wo.z <= 0.0 {
                return None;
            }
            (wo, 1.0)
        } else if self.m.clearcoat.is_some() && u1 < pr.diffuse + pr.clearcoat {
            let mc = self.coat.sample(u2);
            let wo = reflect(wi, mc);
            if !(compatible(mc, wi, wo, ci, true) && ci * wo.z > 0.0) {
                return None;
            }
            (wo, 1.0)
        } else if self.m.spec_trans.is_some() && u1 < pr.diffuse + pr.clearcoat + pr.trans {
            let c = wi.dot(m);
            let wo = m * (c * fr.eta_ti + fr.cos_theta_t) - wi * fr.eta_ti;
            if !(compatible(m, wi, wo, ci, false) && ci * wo.z < 0.0) {
                return None;
            }
            (wo, fr.eta_it)
        } else {
            let wo = reflect(wi, m);
            if !(compatible(m, wi, wo, ci, true) && ci * wo.z > 0.0) {
                return None;
            }
            (wo, 1.0)
        };
        let (value, pdf) = self.eval_pdf(sp, wi, wo, wl);
        BsdfSample::from_eval(wo, pdf, value, eta)
    }
}
