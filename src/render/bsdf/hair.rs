//! `hair`: Chiang et al. 2016's fibre model ("A practical and controllable hair and fur
//! model for production path tracing"), as Mitsuba 3.9.1 evaluates it.
//!
//! The local frame is the fibre's: y along the fibre, z its normal at the hit, x across it.
//! A direction's longitudinal angle θ is its angle to the fibre's normal plane (sin θ = y),
//! its azimuth φ = atan2(z, x). The offset across the fibre is h = sin γ_i, where γ_i is the
//! incident direction's angle to the normal in the normal plane (so it comes from where the
//! ray met the fibre, as in Mitsuba, with no uv involved).
//!
//! Scattering is the sum over p = 0 (R), 1 (TT), 2 (TRT) of M_p · A_p · N_p and a remainder
//! M_3 · A_3 / 2π for every longer path: M_p is d'Eon et al. 2011's longitudinal lobe of
//! variance v_p about the incident direction tilted by the cuticle's scales (−2α, α, 4α),
//! A_p the Fresnel and absorption attenuation of the path, N_p a logistic of scale s trimmed
//! to [−π, π] about the azimuth of the perfectly specular path. The value is f·|cos θo|
//! already (the model is defined per projected solid angle), as Mitsuba's eval returns it.

use super::{BsdfFlags, BsdfModel, BsdfSample, ShadingPoint};
use crate::optics::fresnel::fresnel_dielectric;
use crate::render::texture::Tex;
use crate::spectral::{SampledSpectrum, Spectrum, Wavelengths};
use glam::{Vec2, Vec3};
use std::f32::consts::{PI, TAU};

/// Glossy light both reflected and sent through the fibre.
pub const FLAGS: BsdfFlags = BsdfFlags::GLOSSY_REFLECTION.union(BsdfFlags::GLOSSY_TRANSMISSION);

/// The three explicit paths (R, TT, TRT); the remainder is the fourth term.
const P_MAX: usize = 3;

/// The absorption coefficient inside the fibre (per unit of its radius).
#[derive(Clone, Debug)]
pub enum Absorption {
    /// Pigment concentrations times each pigment's upsampled absorption spectrum.
    Pigments {
        eumelanin: f32,
        pheomelanin: f32,
        eumelanin_sigma_a: Spectrum,
        pheomelanin_sigma_a: Spectrum,
    },
    /// A texture times a scale.
    SigmaA { sigma_a: Tex, scale: f32 },
}

/// `Bsdf::Hair`: the model's constants, derived once from Mitsuba's parameters.
#[derive(Clone, Debug)]
pub struct Hair {
    pub absorption: Absorption,
    /// Interior over exterior index.
    pub eta: f32,
    /// Longitudinal variances v_0 … v_3.
    pub v: [f32; P_MAX + 1],
    /// The azimuthal logistic's scale.
    pub s: f32,
    /// sin and cos of 2^k·α for k = 0, 1, 2 (α the scales' tilt).
    pub sin_2k_alpha: [f32; 3],
    pub cos_2k_alpha: [f32; 3],
}

impl Hair {
    /// From Mitsuba's parameters: roughnesses β_m, β_n in [0, 1], the tilt α in degrees.
    pub fn new(absorption: Absorption, eta: f32, beta_m: f32, beta_n: f32, alpha_deg: f32) -> Hair {
        let mut sin_2k_alpha = [0.0; 3];
        let mut cos_2k_alpha = [0.0; 3];
        sin_2k_alpha[0] = alpha_deg.to_radians().sin();
        cos_2k_alpha[0] = (1.0 - sin_2k_alpha[0] * sin_2k_alpha[0]).max(0.0).sqrt();
        for k in 1..3 {
            sin_2k_alpha[k] = 2.0 * cos_2k_alpha[k - 1] * sin_2k_alpha[k - 1];
            cos_2k_alpha[k] = cos_2k_alpha[k - 1] * cos_2k_alpha[k - 1]
                - sin_2k_alpha[k - 1] * sin_2k_alpha[k - 1];
        }
        // Chiang et al.'s fits of the lobe widths to the perceptual roughnesses.
        let s = (PI / 8.0).sqrt()
            * (0.265 * beta_n + 1.194 * beta_n * beta_n + 5.372 * beta_n.powi(22));
        let v0 = (0.726 * beta_m + 0.812 * beta_m * beta_m + 3.7 * beta_m.powi(20)).powi(2);
        Hair {
            absorption,
            eta,
            v: [v0, 0.25 * v0, 4.0 * v0, 4.0 * v0],
            s,
            sin_2k_alpha,
            cos_2k_alpha,
        }
    }

    pub fn flags(&self) -> BsdfFlags {
        FLAGS
    }

    pub fn at<'a>(&'a self, sp: &ShadingPoint, wl: &Wavelengths) -> HairAt<'a> {
        let sigma_a = match &self.absorption {
            Absorption::Pigments {
                eumelanin,
                pheomelanin,
                eumelanin_sigma_a,
                pheomelanin_sigma_a,
            } => {
                eumelanin_sigma_a.eval(wl) * *eumelanin
                    + pheomelanin_sigma_a.eval(wl) * *pheomelanin
            }
            Absorption::SigmaA { sigma_a, scale } => sigma_a.eval(sp, wl) * *scale,
        };
        HairAt {
            hair: self,
            sigma_a,
        }
    }
}

/// `Hair` at one shading point: its absorption read.
#[derive(Clone, Copy, Debug)]
pub struct HairAt<'a> {
    hair: &'a Hair,
    sigma_a: SampledSpectrum,
}

/// What eval, pdf and sample share about the incident direction.
struct Incident {
    sin_theta: f32,
    cos_theta: f32,
    phi: f32,
    gamma: f32,
    gamma_t: f32,
    /// A_0 … A_3.
    a: [SampledSpectrum; P_MAX + 1],
    /// The probability of each term (A_p's average over the wavelengths, normalised).
    a_pdf: [f32; P_MAX + 1],
}

fn safe_sqrt(x: f32) -> f32 {
    x.max(0.0).sqrt()
}

/// The modified Bessel function I_0 by its power series (ten terms, as Mitsuba sums it).
fn i0(x: f32) -> f32 {
    let q = x * x * 0.25;
    let (mut sum, mut term) = (1.0f32, 1.0f32);
    for i in 1..=10 {
        term *= q / (i * i) as f32;
        sum += term;
    }
    sum
}

/// ln I_0, by its asymptotic expansion for large x.
fn log_i0(x: f32) -> f32 {
    if x > 12.0 {
        x + 0.5 * (-(TAU.ln()) + (1.0 / x).ln() + 1.0 / (8.0 * x))
    } else {
        i0(x).ln()
    }
}

/// d'Eon et al. 2011's longitudinal lobe M_p (with the log form for narrow lobes).
fn longitudinal(sin_i: f32, cos_i: f32, sin_o: f32, cos_o: f32, v: f32) -> f32 {
    let kappa = 1.0 / v;
    let c = cos_i * cos_o * kappa;
    let s = sin_i * sin_o * kappa;
    if kappa > 10.0 {
        (-s + log_i0(c) - kappa + std::f32::consts::LN_2 + (0.5 * kappa).ln()).exp()
    } else {
        (-s).exp() * i0(c) * kappa / (2.0 * kappa.sinh())
    }
}

fn logistic(x: f32, s: f32) -> f32 {
    let e = (-x.abs() / s).exp();
    e / (s * (1.0 + e) * (1.0 + e))
}

fn logistic_cdf(x: f32, s: f32) -> f32 {
    1.0 / (1.0 + (-x / s).exp())
}

/// The logistic of scale `s` restricted to [−π, π], at `phi` (wrapped into that range).
fn trimmed_logistic(phi: f32, s: f32) -> f32 {
    let phi = (phi + PI).rem_euclid(TAU) - PI;
    logistic(phi, s) / (logistic_cdf(PI, s) - logistic_cdf(-PI, s))
}

fn sample_trimmed_logistic(u: f32, s: f32) -> f32 {
    let k = logistic_cdf(PI, s) - logistic_cdf(-PI, s);
    let x = -s * (1.0 / (u * k + logistic_cdf(-PI, s)) - 1.0).ln();
    x.clamp(-PI, PI)
}

/// γ: the angle between the normal and `w` projected into the normal plane, signed so that
/// h = sin γ.
fn gamma(w: Vec3) -> f32 {
    let proj = safe_sqrt(w.x * w.x + w.z * w.z);
    if proj == 0.0 {
        return 0.0;
    }
    let g = (w.z / proj).clamp(-1.0, 1.0).acos();
    if w.x < 0.0 { g } else { -g }
}

impl HairAt<'_> {
    fn incident(&self, wi: Vec3) -> Incident {
        let eta = self.hair.eta;
        let gamma_i = gamma(wi);
        let h = gamma_i.sin();
        let sin_theta = wi.y;
        let cos_theta = safe_sqrt(1.0 - sin_theta * sin_theta);
        let phi = wi.z.atan2(wi.x);
        // Refraction: longitudinally by Snell's law, azimuthally by Bravais' index.
        let sin_theta_t = sin_theta / eta;
        let cos_theta_t = safe_sqrt(1.0 - sin_theta_t * sin_theta_t);
        let eta_p = safe_sqrt(eta * eta - sin_theta * sin_theta) / cos_theta;
        let sin_gamma_t = h / eta_p;
        let cos_gamma_t = safe_sqrt(1.0 - sin_gamma_t * sin_gamma_t);
        let gamma_t = sin_gamma_t.clamp(-1.0, 1.0).asin();
        let length = 2.0 * cos_gamma_t / cos_theta_t;
        let t = (self.sigma_a * -length).map(f32::exp);
        // The Fresnel factor at the actual angle to the fibre's normal.
        let f = fresnel_dielectric(cos_theta * safe_sqrt(1.0 - h * h), eta).reflectance;
        let mut a = [SampledSpectrum::ZERO; P_MAX + 1];
        a[0] = SampledSpectrum::splat(f);
        a[1] = t * ((1.0 - f) * (1.0 - f));
        for p in 2..P_MAX {
            a[p] = a[p - 1] * t * f;
        }
        // Every longer path, summed as a geometric series.
        a[P_MAX] = a[P_MAX - 1] * t * f / (SampledSpectrum::ONE - t * f);
        let weights = a.map(|ap| ap.average());
        let total: f32 = weights.iter().sum();
        let a_pdf = weights.map(|w| w / total);
        Incident {
            sin_theta,
            cos_theta,
            phi,
            gamma: gamma_i,
            gamma_t,
            a,
            a_pdf,
        }
    }

    /// sin and |cos| of the incident longitudinal angle tilted by the scales for path `p`.
    fn tilted(&self, inc: &Incident, p: usize) -> (f32, f32) {
        let (s, c) = (inc.sin_theta, inc.cos_theta);
        let (sa, ca) = (&self.hair.sin_2k_alpha, &self.hair.cos_2k_alpha);
        let (sin, cos) = match p {
            0 => (s * ca[1] - c * sa[1], c * ca[1] + s * sa[1]),
            1 => (s * ca[0] + c * sa[0], c * ca[0] - s * sa[0]),
            2 => (s * ca[2] + c * sa[2], c * ca[2] - s * sa[2]),
            _ => (s, c),
        };
        (sin, cos.abs())
    }

    /// The azimuth of path `p`'s perfectly specular exit, relative to the incident one.
    fn specular_azimuth(inc: &Incident, p: usize) -> f32 {
        2.0 * p as f32 * inc.gamma_t - 2.0 * inc.gamma + p as f32 * PI
    }

    /// Value and density of `wo`, each term weighted by A_p and by its probability.
    fn value_and_pdf(&self, inc: &Incident, wo: Vec3) -> (SampledSpectrum, f32) {
        let sin_o = wo.y;
        let cos_o = safe_sqrt(1.0 - sin_o * sin_o);
        let delta_phi = wo.z.atan2(wo.x) - inc.phi;
        let mut value = SampledSpectrum::ZERO;
        let mut pdf = 0.0;
        for p in 0..P_MAX {
            let (sin_i, cos_i) = self.tilted(inc, p);
            let m = longitudinal(sin_i, cos_i, sin_o, cos_o, self.hair.v[p]);
            let n = trimmed_logistic(delta_phi - Self::specular_azimuth(inc, p), self.hair.s);
            value += inc.a[p] * (m * n);
            pdf += m * n * inc.a_pdf[p];
        }
        let m = longitudinal(
            inc.sin_theta,
            inc.cos_theta,
            sin_o,
            cos_o,
            self.hair.v[P_MAX],
        ) / TAU;
        value += inc.a[P_MAX] * m;
        pdf += m * inc.a_pdf[P_MAX];
        let value = value.finite_or_zero();
        let pdf = if pdf.is_finite() { pdf } else { 0.0 };
        (value, pdf)
    }
}

impl BsdfModel for HairAt<'_> {
    fn flags(&self) -> BsdfFlags {
        FLAGS
    }

    fn eval(&self, _sp: &ShadingPoint, wi: Vec3, wo: Vec3, _wl: &Wavelengths) -> SampledSpectrum {
        self.value_and_pdf(&self.incident(wi), wo).0
    }

    fn pdf(&self, _sp: &ShadingPoint, wi: Vec3, wo: Vec3, _wl: &Wavelengths) -> f32 {
        self.value_and_pdf(&self.incident(wi), wo).1
    }

    fn eval_pdf(
        &self,
        _sp: &ShadingPoint,
        wi: Vec3,
        wo: Vec3,
        _wl: &Wavelengths,
    ) -> (SampledSpectrum, f32) {
        self.value_and_pdf(&self.incident(wi), wo)
    }

    fn sample(
        &self,
        _sp: &ShadingPoint,
        wi: Vec3,
        u_lobe: f32,
        u_dir: Vec2,
        _wl: &mut Wavelengths,
    ) -> Option<BsdfSample> {
        let inc = self.incident(wi);
        if !inc.a_pdf.iter().all(|w| w.is_finite()) {
            return None;
        }
        // Pick the term, and rescale what is left of u_lobe for its azimuth.
        let mut u = u_lobe;
        let mut p = 0;
        while p < P_MAX && u >= inc.a_pdf[p] {
            u -= inc.a_pdf[p];
            p += 1;
        }
        let u_phi = (u / inc.a_pdf[p]).clamp(0.0, 1.0);
        // The longitudinal lobe about the tilted incident direction's specular cone.
        let (sin_i, cos_i) = self.tilted(&inc, p);
        let v = self.hair.v[p];
        let cos_theta = 1.0 + v * (u_dir.x + (1.0 - u_dir.x) * (-2.0 / v).exp()).ln();
        let sin_theta = safe_sqrt(1.0 - cos_theta * cos_theta);
        let cos_phi = (TAU * u_dir.y).cos();
        let sin_o = -cos_theta * sin_i + sin_theta * cos_phi * cos_i;
        let cos_o = safe_sqrt(1.0 - sin_o * sin_o);
        let delta_phi = if p < P_MAX {
            Self::specular_azimuth(&inc, p) + sample_trimmed_logistic(u_phi, self.hair.s)
        } else {
            TAU * u_phi
        };
        let phi_o = inc.phi + delta_phi;
        let wo = Vec3::new(cos_o * phi_o.cos(), sin_o, cos_o * phi_o.sin()).normalize();
        if !wo.is_finite() {
            return None;
        }
        let (value, pdf) = self.value_and_pdf(&inc, wo);
        // The fibre is crossed completely: no change of medium index.
        BsdfSample::from_eval(wo, pdf, value, 1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sample::SampleStream as Rng;

    fn hair(sigma: f32, beta_m: f32, beta_n: f32, alpha: f32) -> Hair {
        Hair::new(
            Absorption::SigmaA {
                sigma_a: Tex::Uniform(Spectrum::Constant(sigma)),
                scale: 1.0,
            },
            1.55,
            beta_m,
            beta_n,
            alpha,
        )
    }

    fn uniform_sphere(u: Vec2) -> Vec3 {
        let z = 1.0 - 2.0 * u.x;
        let r = safe_sqrt(1.0 - z * z);
        Vec3::new(r * (TAU * u.y).cos(), r * (TAU * u.y).sin(), z)
    }

    fn incoming(rng: &mut Rng) -> Vec3 {
        // Directions on the normal's side, as a hit on a fibre sees them.
        loop {
            let w = uniform_sphere(Vec2::new(rng.next_1d(), rng.next_1d()));
            if w.z > 0.05 {
                return w;
            }
        }
    }

    #[test]
    fn bessel_forms_agree() {
        for x in [0.0f32, 0.5, 3.0, 11.9] {
            let direct = i0(x).ln();
            assert!(
                (log_i0(x) - direct).abs() < 1e-3,
                "x {x}: {} vs {direct}",
                log_i0(x)
            );
        }
        // I_0(1) = 1.2660658…, I_0(5) = 27.239872…; past x = 12 the asymptotic form, whose
        // last term Mitsuba halves (1/16x for 1/8x): 0.33% low at x = 20 (ln I_0(20) =
        // 17.58961), kept because it is what Mitsuba renders with.
        assert!((i0(1.0) - 1.266_066).abs() < 1e-5);
        assert!((i0(5.0) / 27.239_872 - 1.0).abs() < 1e-5);
        let expected = 20.0 - 0.5 * (TAU * 20.0).ln() + 1.0 / 320.0;
        assert!((log_i0(20.0) - expected).abs() < 1e-5);
        assert!((log_i0(20.0) - 17.589_61).abs() < 4e-3);
    }

    #[test]
    fn longitudinal_lobe_integrates_to_one() {
        // ∫ M_p cos θ_o dθ_o over [−π/2, π/2] = 1 for every variance and incident angle, up
        // to Mitsuba's ten-term series for I_0, which falls short by up to 2% just below
        // x = 12 (where the asymptotic form takes over): narrow lobes at grazing incidence
        // lose up to 0.4% of their mass there, in Mitsuba as here.
        for v in [0.02f32, 0.09, 0.5, 2.0] {
            for theta_i in [-1.0f32, 0.0, 0.7] {
                let n = 4000;
                let mut sum = 0.0f64;
                for k in 0..n {
                    let t = -PI / 2.0 + PI * (k as f32 + 0.5) / n as f32;
                    let m = longitudinal(theta_i.sin(), theta_i.cos(), t.sin(), t.cos(), v);
                    sum += (m * t.cos()) as f64 * (PI / n as f32) as f64;
                }
                assert!((sum - 1.0).abs() < 5e-3, "v {v} θi {theta_i}: {sum}");
            }
        }
    }

    #[test]
    fn white_furnace_without_absorption() {
        // No absorption and no tilt: all light leaves the fibre, ∫ eval dω = 1.
        let h = hair(0.0, 0.3, 0.3, 0.0);
        let at = h.at(&ShadingPoint::FLAT, &Wavelengths::sample_visible(0.37));
        let mut rng = Rng::new(7, 0, 0);
        for _ in 0..4 {
            let wi = incoming(&mut rng);
            let n = 200_000;
            let mut sum = 0.0f64;
            for _ in 0..n {
                let wo = uniform_sphere(Vec2::new(rng.next_1d(), rng.next_1d()));
                let v = at.eval(
                    &ShadingPoint::FLAT,
                    wi,
                    wo,
                    &Wavelengths::sample_visible(0.37),
                );
                sum += v.average() as f64 * (4.0 * std::f64::consts::PI);
            }
            let mean = sum / n as f64;
            assert!((mean - 1.0).abs() < 0.02, "wi {wi}: albedo {mean}");
        }
    }

    #[test]
    fn sampling_matches_pdf_and_eval() {
        // The sampled directions' weights average to the albedo that eval integrates to,
        // and pdf integrates to 1.
        for (sigma, bm, bn, alpha) in [(0.5f32, 0.3f32, 0.3f32, 2.0f32), (0.1, 0.15, 0.6, -3.0)] {
            let h = hair(sigma, bm, bn, alpha);
            let wl = Wavelengths::sample_visible(0.37);
            let at = h.at(&ShadingPoint::FLAT, &wl);
            let mut rng = Rng::new(11, 0, 0);
            for _ in 0..3 {
                let wi = incoming(&mut rng);
                let n = 200_000;
                let (mut by_eval, mut by_pdf, mut by_sample) = (0.0f64, 0.0f64, 0.0f64);
                for _ in 0..n {
                    let wo = uniform_sphere(Vec2::new(rng.next_1d(), rng.next_1d()));
                    let (v, p) = at.eval_pdf(&ShadingPoint::FLAT, wi, wo, &wl);
                    by_eval += v.average() as f64 * 4.0 * std::f64::consts::PI;
                    by_pdf += p as f64 * 4.0 * std::f64::consts::PI;
                    let mut wl2 = wl;
                    if let Some(s) = at.sample(
                        &ShadingPoint::FLAT,
                        wi,
                        rng.next_1d(),
                        Vec2::new(rng.next_1d(), rng.next_1d()),
                        &mut wl2,
                    ) {
                        let (v2, p2) = at.eval_pdf(&ShadingPoint::FLAT, wi, s.wo, &wl);
                        assert!(
                            (s.pdf - p2).abs() <= 1e-3 * p2.max(1.0),
                            "{} vs {p2}",
                            s.pdf
                        );
                        assert!(
                            (s.weight - v2 / p2).average().abs()
                                <= 1e-3 * (v2 / p2).average().max(1.0)
                        );
                        by_sample += s.weight.average() as f64;
                    }
                }
                let (e, p, s) = (by_eval / n as f64, by_pdf / n as f64, by_sample / n as f64);
                assert!((p - 1.0).abs() < 0.03, "pdf integrates to {p}");
                assert!(
                    (e - s).abs() < 0.03 * e.max(0.05),
                    "eval {e} vs sampled {s}"
                );
                assert!(e < 1.0 && e > 0.0, "albedo {e}");
            }
        }
    }
}
