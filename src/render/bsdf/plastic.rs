//! `plastic` and `roughplastic`: a diffuse base under a dielectric coating (Mitsuba 3's
//! layered approximation, not a simulation of the layer).
//!
//! Smooth `plastic`: a delta specular reflection weighted by Fresnel F(θi), plus a diffuse
//! part ρ/(1 − F_dr,int)·(1 − F(θi))(1 − F(θo))/(η² π) where F_dr,int is the diffuse Fresnel
//! reflectance from inside (Mitsuba's fit); `nonlinear` uses ρ/(1 − ρ·F_dr,int) instead,
//! which darkens and saturates colours as real coated surfaces do.
//!
//! `roughplastic`: the coating is a rough interface (Beckmann/GGX, isotropic `alpha`).
//! The specular part is the microfacet reflection F·D·G/(4 cos θi); the diffuse part uses
//! Mitsuba's tables instead of F: the rough transmittance T(θ) of the coating (64 cosines,
//! linear interpolation) and its internal reflectance 2∫R(μ)μ dμ for light from inside,
//! both computed at bind time by the same Gauss–Legendre quadrature Mitsuba uses.
//!
//! Both sample the specular lobe with probability ∝ (1 − T or F)·s/(s + d), s and d the
//! mean specular and diffuse reflectances, as Mitsuba does.

use super::microfacet::{
    Microfacet, MicrofacetType, reflect, rough_reflectance, rough_transmittance,
};
use super::{BsdfFlags, BsdfModel, BsdfSample, ShadingPoint};
use crate::optics::fresnel::fresnel_dielectric;
use crate::render::texture::Tex;
use crate::sample::{cosine_hemisphere_pdf, square_to_cosine_hemisphere};
use crate::spectral::{SampledSpectrum, Wavelengths};
use glam::{Vec2, Vec3};
use std::sync::Arc;

/// Mitsuba's diffuse Fresnel reflectance fit (Egan–Hilgeman for η < 1, d'Eon–Irving above).
pub fn fresnel_diffuse_reflectance(eta: f32) -> f32 {
    let inv = 1.0 / eta;
    if eta < 1.0 {
        0.0636 * inv + eta * (eta * -1.4399 + 0.7099) + 0.6681
    } else {
        let c = [0.919317f32, -3.4793, 6.75335, -7.80989, 4.98554, -1.36881];
        c.iter().rev().fold(0.0, |acc, &k| acc * inv + k)
    }
}

/// The diffuse base's albedo under the coating for the evaluated diffuse reflectance `rho`
/// and the coating's internal reflectance: ρ/(1 − ρ·internal) when `nonlinear`, else
/// ρ/(1 − internal).
fn diffuse_term(rho: SampledSpectrum, internal: f32, nonlinear: bool) -> SampledSpectrum {
    if nonlinear {
        rho.map(|r| r / (1.0 - r * internal))
    } else {
        rho * (1.0 / (1.0 - internal))
    }
}

pub const PLASTIC_FLAGS: BsdfFlags =
    BsdfFlags::DELTA_REFLECTION.union(BsdfFlags::DIFFUSE_REFLECTION);
pub const ROUGH_PLASTIC_FLAGS: BsdfFlags =
    BsdfFlags::GLOSSY_REFLECTION.union(BsdfFlags::DIFFUSE_REFLECTION);

#[derive(Clone, Debug)]
pub struct Plastic {
    pub eta: f32,
    pub diffuse: Tex,
    pub specular: Tex,
    pub nonlinear: bool,
    /// s / (d + s) from the mean reflectances.
    pub specular_sampling_weight: f32,
    pub fdr_int: f32,
}

impl Plastic {
    pub fn new(
        eta: f32,
        diffuse: Tex,
        specular: Tex,
        nonlinear: bool,
        d_mean: f32,
        s_mean: f32,
    ) -> Self {
        Plastic {
            eta,
            diffuse,
            specular,
            nonlinear,
            specular_sampling_weight: s_mean / (d_mean + s_mean),
            fdr_int: fresnel_diffuse_reflectance(1.0 / eta),
        }
    }

    pub fn at(&self, sp: &ShadingPoint, wl: &Wavelengths) -> PlasticAt<'_> {
        Coated::at(self, &self.diffuse, &self.specular, sp, wl)
    }

    fn prob_specular(&self, f_i: f32) -> f32 {
        let ps = f_i * self.specular_sampling_weight;
        let pd = (1.0 - f_i) * (1.0 - self.specular_sampling_weight);
        ps / (ps + pd)
    }
}

/// A `Plastic` or `RoughPlastic` (`M`) at one shading point: its diffuse and specular
/// reflectances evaluated.
#[derive(Clone, Copy, Debug)]
pub struct Coated<'a, M> {
    pub m: &'a M,
    pub diffuse: SampledSpectrum,
    pub specular: SampledSpectrum,
}

impl<'a, M> Coated<'a, M> {
    fn at(m: &'a M, diffuse: &Tex, specular: &Tex, sp: &ShadingPoint, wl: &Wavelengths) -> Self {
        Coated {
            m,
            diffuse: diffuse.eval(sp, wl),
            specular: specular.eval(sp, wl),
        }
    }
}

pub type PlasticAt<'a> = Coated<'a, Plastic>;
pub type RoughPlasticAt<'a> = Coated<'a, RoughPlastic>;

impl BsdfModel for PlasticAt<'_> {
    fn flags(&self) -> BsdfFlags {
        PLASTIC_FLAGS
    }

    fn eval(&self, _sp: &ShadingPoint, wi: Vec3, wo: Vec3, _wl: &Wavelengths) -> SampledSpectrum {
        if wi.z <= 0.0 || wo.z <= 0.0 {
            return SampledSpectrum::ZERO;
        }
        let f_i = fresnel_dielectric(wi.z, self.m.eta).reflectance;
        let f_o = fresnel_dielectric(wo.z, self.m.eta).reflectance;
        diffuse_term(self.diffuse, self.m.fdr_int, self.m.nonlinear)
            * (cosine_hemisphere_pdf(wo) / (self.m.eta * self.m.eta) * (1.0 - f_i) * (1.0 - f_o))
    }

    fn pdf(&self, _sp: &ShadingPoint, wi: Vec3, wo: Vec3, _wl: &Wavelengths) -> f32 {
        if wi.z <= 0.0 || wo.z <= 0.0 {
            return 0.0;
        }
        let f_i = fresnel_dielectric(wi.z, self.m.eta).reflectance;
        cosine_hemisphere_pdf(wo) * (1.0 - self.m.prob_specular(f_i))
    }

    fn sample(
        &self,
        _sp: &ShadingPoint,
        wi: Vec3,
        u1: f32,
        u2: Vec2,
        _wl: &mut Wavelengths,
    ) -> Option<BsdfSample> {
        if wi.z <= 0.0 {
            return None;
        }
        let f_i = fresnel_dielectric(wi.z, self.m.eta).reflectance;
        let ps = self.m.prob_specular(f_i);
        if u1 < ps {
            return Some(BsdfSample {
                wo: Vec3::new(-wi.x, -wi.y, wi.z),
                pdf: ps,
                weight: self.specular * (f_i / ps),
                delta: true,
                eta: 1.0,
            });
        }
        let pd = 1.0 - ps;
        let wo = square_to_cosine_hemisphere(u2);
        let pdf = pd * cosine_hemisphere_pdf(wo);
        if !(pdf > 0.0) {
            return None;
        }
        let f_o = fresnel_dielectric(wo.z, self.m.eta).reflectance;
        let w = diffuse_term(self.diffuse, self.m.fdr_int, self.m.nonlinear)
            * ((1.0 - f_i) * (1.0 - f_o) / (self.m.eta * self.m.eta * pd));
        Some(BsdfSample {
            wo,
            pdf,
            weight: w,
            delta: false,
            eta: 1.0,
        })
    }
}

/// Number of cosines in the rough transmittance table (Mitsuba's MI_ROUGH_TRANSMITTANCE_RES).
pub const TRANSMITTANCE_RES: usize = 64;

#[derive(Clone, Debug)]
pub struct RoughPlastic {
    pub distr: Microfacet,
    pub eta: f32,
    pub diffuse: Tex,
    pub specular: Tex,
    pub nonlinear: bool,
    pub specular_sampling_weight: f32,
    /// The coating's tables, shared by every roughplastic with the same coating.
    pub tables: Arc<CoatingTables>,
}

/// A rough coating's transmittance table and internal reflectance, which depend on the
/// distribution, roughness and relative index only (bind shares them between BSDFs).
#[derive(Debug)]
pub struct CoatingTables {
    /// T(μ) at μ = i/63 (μ ≥ 1e-6), for light entering from outside.
    pub external_transmittance: Vec<f32>,
    pub internal_reflectance: f32,
}

impl CoatingTables {
    pub fn new(kind: MicrofacetType, alpha: f32, eta: f32) -> Self {
        let table_distr = Microfacet::new(kind, alpha, alpha, true);
        // 64 cosines × (32² + 128²) quadrature nodes: over a million microfacet samples, the
        // bulk of a suite scene's load time when done on one core.
        use rayon::prelude::*;
        let rows: Vec<(f32, f64)> = (0..TRANSMITTANCE_RES)
            .into_par_iter()
            .map(|i| {
                let mu = (i as f32 / (TRANSMITTANCE_RES - 1) as f32).max(1e-6);
                let wi = Vec3::new((1.0 - mu * mu).sqrt(), 0.0, mu);
                (
                    rough_transmittance(&table_distr, wi, eta),
                    (rough_reflectance(&table_distr, wi, 1.0 / eta) * mu) as f64,
                )
            })
            .collect();
        let internal: f64 = rows.iter().map(|r| r.1).sum();
        CoatingTables {
            external_transmittance: rows.iter().map(|r| r.0).collect(),
            internal_reflectance: (internal / TRANSMITTANCE_RES as f64 * 2.0) as f32,
        }
    }

    /// The tables of [`CoatingTables::new`], read from the user's cache when an earlier
    /// run computed them (each costs ~1 G instructions, more than loading the rest of most
    /// scenes), else computed and cached. The cached values are the computed floats, bit
    /// for bit; a cache from another build of this code is recomputed.
    pub fn cached(kind: MicrofacetType, alpha: f32, eta: f32) -> Self {
        let name = format!(
            "coating-{kind:?}-{:08x}-{:08x}.bin",
            alpha.to_bits(),
            eta.to_bits()
        )
        .to_lowercase();
        let path = crate::files::cache_path(&name);
        if let Some(t) = path
            .as_ref()
            .and_then(|p| crate::files::read_cache(p, 4096))
            .and_then(|b| CoatingTables::from_bytes(&b))
        {
            return t;
        }
        let t = CoatingTables::new(kind, alpha, eta);
        if let Some(p) = path {
            crate::files::write_cache(&p, &t.to_bytes());
        }
        t
    }

    fn to_bytes(&self) -> Vec<u8> {
        let mut out = coating_cache_header().to_vec();
        for v in self
            .external_transmittance
            .iter()
            .chain([&self.internal_reflectance])
        {
            out.extend_from_slice(&v.to_le_bytes());
        }
        out
    }

    fn from_bytes(bytes: &[u8]) -> Option<CoatingTables> {
        let body = bytes.strip_prefix(coating_cache_header().as_slice())?;
        if body.len() != 4 * (TRANSMITTANCE_RES + 1) {
            return None;
        }
        let mut v: Vec<f32> = body
            .chunks_exact(4)
            .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
            .collect();
        let internal_reflectance = v.pop()?;
        (v.iter().all(|x| x.is_finite()) && internal_reflectance.is_finite()).then_some(
            CoatingTables {
                external_transmittance: v,
                internal_reflectance,
            },
        )
    }
}

/// A cached coating's header: its format and a hash of the code that computes it (this
/// file, the microfacet model, the Fresnel equations) and the crate's version, so that a
/// build that computes other numbers never reads an older build's.
fn coating_cache_header() -> [u8; 24] {
    const fn fnv1a(mut h: u64, bytes: &[u8]) -> u64 {
        let mut i = 0;
        while i < bytes.len() {
            h = (h ^ bytes[i] as u64).wrapping_mul(0x100_0000_01b3);
            i += 1;
        }
        h
    }
    const HASH: u64 = {
        let h = fnv1a(0xcbf2_9ce4_8422_2325, include_bytes!("plastic.rs"));
        let h = fnv1a(h, include_bytes!("microfacet.rs"));
        let h = fnv1a(h, include_bytes!("../../optics/fresnel.rs"));
        fnv1a(h, env!("CARGO_PKG_VERSION").as_bytes())
    };
    let mut out = [0u8; 24];
    out[..16].copy_from_slice(b"spektral-coat-v1");
    out[16..].copy_from_slice(&HASH.to_le_bytes());
    out
}

impl RoughPlastic {
    /// A roughplastic with its own coating tables.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        kind: MicrofacetType,
        alpha: f32,
        sample_visible: bool,
        eta: f32,
        diffuse: Tex,
        specular: Tex,
        nonlinear: bool,
        d_mean: f32,
        s_mean: f32,
    ) -> Self {
        let tables = Arc::new(CoatingTables::new(kind, alpha, eta));
        let distr = Microfacet::new(kind, alpha, alpha, sample_visible);
        Self::with_tables(
            distr, eta, diffuse, specular, nonlinear, d_mean, s_mean, tables,
        )
    }

    /// A roughplastic whose coating `tables` were made for `distr`'s kind and roughness
    /// and `eta`.
    #[allow(clippy::too_many_arguments)]
    pub fn with_tables(
        distr: Microfacet,
        eta: f32,
        diffuse: Tex,
        specular: Tex,
        nonlinear: bool,
        d_mean: f32,
        s_mean: f32,
        tables: Arc<CoatingTables>,
    ) -> Self {
        RoughPlastic {
            distr,
            eta,
            diffuse,
            specular,
            nonlinear,
            specular_sampling_weight: s_mean / (d_mean + s_mean),
            tables,
        }
    }

    /// Linear interpolation in the transmittance table.
    pub fn transmittance(&self, mu: f32) -> f32 {
        let n = TRANSMITTANCE_RES;
        let x = mu * (n - 1) as f32;
        let i = (x.max(0.0) as usize).min(n - 2);
        let t = x - i as f32;
        let (a, b) = (
            self.tables.external_transmittance[i],
            self.tables.external_transmittance[i + 1],
        );
        a + (b - a) * t
    }

    fn prob_specular(&self, t_i: f32) -> f32 {
        let ps = (1.0 - t_i) * self.specular_sampling_weight;
        let pd = t_i * (1.0 - self.specular_sampling_weight);
        ps / (ps + pd)
    }

    pub fn at(&self, sp: &ShadingPoint, wl: &Wavelengths) -> RoughPlasticAt<'_> {
        Coated::at(self, &self.diffuse, &self.specular, sp, wl)
    }
}

impl RoughPlasticAt<'_> {
    /// `eval` for the half vector `h` (both directions above the surface).
    fn eval_with(
        &self,
        _sp: &ShadingPoint,
        h: Vec3,
        wi: Vec3,
        wo: Vec3,
        _wl: &Wavelengths,
    ) -> SampledSpectrum {
        let d = &self.m.distr;
        let f = fresnel_dielectric(wi.dot(h), self.m.eta).reflectance;
        let spec = f * d.d(h) * d.g(wi, wo, h) / (4.0 * wi.z);
        let mut out = SampledSpectrum::ZERO;
        if spec.is_finite() && spec > 0.0 {
            out = self.specular * spec;
        }
        let (t_i, t_o) = (self.m.transmittance(wi.z), self.m.transmittance(wo.z));
        let diff = diffuse_term(
            self.diffuse,
            self.m.tables.internal_reflectance,
            self.m.nonlinear,
        );
        out + diff * (std::f32::consts::FRAC_1_PI / (self.m.eta * self.m.eta) * wo.z * t_i * t_o)
    }

    /// `pdf` for the half vector `h` (both directions above the surface).
    fn pdf_with(&self, h: Vec3, wi: Vec3, wo: Vec3) -> f32 {
        let ps = self.m.prob_specular(self.m.transmittance(wi.z));
        let spec = self.m.distr.reflection_pdf(wi, wo, h);
        let spec = if spec.is_finite() { spec } else { 0.0 };
        ps * spec + (1.0 - ps) * cosine_hemisphere_pdf(wo)
    }
}

impl BsdfModel for RoughPlasticAt<'_> {
    fn flags(&self) -> BsdfFlags {
        ROUGH_PLASTIC_FLAGS
    }

    fn eval(&self, sp: &ShadingPoint, wi: Vec3, wo: Vec3, wl: &Wavelengths) -> SampledSpectrum {
        if wi.z <= 0.0 || wo.z <= 0.0 {
            return SampledSpectrum::ZERO;
        }
        self.eval_with(sp, (wo + wi).normalize(), wi, wo, wl)
    }

    fn pdf(&self, _sp: &ShadingPoint, wi: Vec3, wo: Vec3, _wl: &Wavelengths) -> f32 {
        if wi.z <= 0.0 || wo.z <= 0.0 {
            return 0.0;
        }
        self.pdf_with((wo + wi).normalize(), wi, wo)
    }

    fn eval_pdf(
        &self,
        sp: &ShadingPoint,
        wi: Vec3,
        wo: Vec3,
        wl: &Wavelengths,
    ) -> (SampledSpectrum, f32) {
        if wi.z <= 0.0 || wo.z <= 0.0 {
            return (SampledSpectrum::ZERO, 0.0);
        }
        let h = (wo + wi).normalize();
        (self.eval_with(sp, h, wi, wo, wl), self.pdf_with(h, wi, wo))
    }

    fn sample(
        &self,
        sp: &ShadingPoint,
        wi: Vec3,
        u1: f32,
        u2: Vec2,
        wl: &mut Wavelengths,
    ) -> Option<BsdfSample> {
        if wi.z <= 0.0 {
            return None;
        }
        let ps = self.m.prob_specular(self.m.transmittance(wi.z));
        let wo = if u1 < ps {
            let (m, _) = self.m.distr.sample(wi, u2);
            reflect(wi, m)
        } else {
            square_to_cosine_hemisphere(u2)
        };
        let (value, pdf) = self.eval_pdf(sp, wi, wo, wl);
        BsdfSample::from_eval(wo, pdf, value, 1.0)
    }
}

#[cfg(test)]
mod cache_tests {
    use super::*;

    fn bits(t: &CoatingTables) -> Vec<u32> {
        t.external_transmittance
            .iter()
            .chain([&t.internal_reflectance])
            .map(|v| v.to_bits())
            .collect()
    }

    /// What the cache gives back is what was computed, bit for bit (a first call may
    /// compute it, a second reads it), and a damaged or foreign cache file is not read.
    #[test]
    fn cached_coating_tables_are_the_computed_ones() {
        let (kind, alpha, eta) = (MicrofacetType::Ggx, 0.3125, 1.4375);
        let computed = CoatingTables::new(kind, alpha, eta);
        assert_eq!(
            bits(&CoatingTables::cached(kind, alpha, eta)),
            bits(&computed)
        );
        assert_eq!(
            bits(&CoatingTables::cached(kind, alpha, eta)),
            bits(&computed)
        );
        let bytes = computed.to_bytes();
        let back = CoatingTables::from_bytes(&bytes).expect("round trip");
        assert_eq!(bits(&back), bits(&computed));
        assert!(CoatingTables::from_bytes(&bytes[..bytes.len() - 4]).is_none());
        let mut other = bytes.clone();
        other[20] ^= 1; // another build's hash
        assert!(CoatingTables::from_bytes(&other).is_none());
        let mut nan = bytes;
        let at = nan.len() - 8;
        nan[at..at + 4].copy_from_slice(&f32::NAN.to_le_bytes());
        assert!(CoatingTables::from_bytes(&nan).is_none());
    }
}
