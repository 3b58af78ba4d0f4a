//! Phase functions: the angular density of light scattered in a medium. Each is sampled
//! exactly (the sample's weight, value over density, is 1), so only `sample` and `pdf` are
//! needed. Directions are world-space unit vectors: `d` the direction the light travelled
//! before scattering (the ray's), `wo` after; cos θ = d·wo (θ = 0 is straight on).

use crate::geometry::Frame;
use crate::sample::square_to_uniform_sphere;
use glam::{Vec2, Vec3};
use std::f32::consts::PI;

#[derive(Clone, Debug)]
pub enum PhaseFunction {
    Isotropic,
    /// Henyey–Greenstein with mean cosine g (|g| < 1).
    HenyeyGreenstein(f32),
    Rayleigh,
    /// (1 − weight)·first + weight·second.
    Blend {
        weight: f32,
        first: Box<PhaseFunction>,
        second: Box<PhaseFunction>,
    },
    Tabulated(Tabulated),
}

/// A phase function tabulated over cos θ ∈ [−1, 1] at evenly spaced nodes, linear in
/// between, normalised to integrate to 1 over the sphere.
#[derive(Clone, Debug)]
pub struct Tabulated {
    /// Node values divided by the integral (2π·∫ v dμ): the density at the nodes.
    density: Vec<f32>,
    /// Cumulative probability at each node (first 0, last 1).
    cdf: Vec<f32>,
}

impl Tabulated {
    /// None when every value is 0 (or one is negative or not finite).
    pub fn new(values: &[f64]) -> Option<Tabulated> {
        let n = values.len();
        if n < 2 || values.iter().any(|v| !(v.is_finite() && *v >= 0.0)) {
            return None;
        }
        let dmu = 2.0 / (n - 1) as f64;
        let mut cdf = vec![0.0f64; n];
        for i in 1..n {
            cdf[i] = cdf[i - 1] + 0.5 * (values[i - 1] + values[i]) * dmu;
        }
        let total = cdf[n - 1];
        if !(total > 0.0) {
            return None;
        }
        Some(Tabulated {
            density: values
                .iter()
                .map(|v| (v / (2.0 * std::f64::consts::PI * total)) as f32)
                .collect(),
            cdf: cdf.iter().map(|c| (c / total) as f32).collect(),
        })
    }

    fn pdf(&self, mu: f32) -> f32 {
        let n = self.density.len();
        let x = ((mu.clamp(-1.0, 1.0) + 1.0) * 0.5 * (n - 1) as f32).min((n - 1) as f32);
        let i = (x as usize).min(n - 2);
        let t = x - i as f32;
        self.density[i] * (1.0 - t) + self.density[i + 1] * t
    }

    /// cos θ drawn with the tabulated density, by inverting the piecewise-quadratic CDF.
    fn sample_mu(&self, u: f32) -> f32 {
        let n = self.cdf.len();
        let i = self.cdf.partition_point(|&c| c <= u).clamp(1, n - 1) - 1;
        let dmu = 2.0 / (n - 1) as f32;
        // Within the segment the (unnormalised) density is linear from a to b; the mass
        // up to t·dmu is dmu·(a·t + (b − a)·t²/2).
        let (a, b) = (self.density[i], self.density[i + 1]);
        let mass = (u - self.cdf[i]) / (2.0 * PI * dmu);
        let t = if (b - a).abs() < 1e-6 * (a + b) {
            if a > 0.0 { mass / a } else { 0.5 }
        } else {
            let disc = (a * a + 2.0 * (b - a) * mass).max(0.0);
            (disc.sqrt() - a) / (b - a)
        };
        (-1.0 + (i as f32 + t.clamp(0.0, 1.0)) * dmu).clamp(-1.0, 1.0)
    }
}

/// A direction at angle acos(`cos_theta`) from `axis`, at azimuth 2π·`u`.
fn around(axis: Vec3, cos_theta: f32, u: f32) -> Vec3 {
    let sin_theta = (1.0 - cos_theta * cos_theta).max(0.0).sqrt();
    let (s, c) = (2.0 * PI * u).sin_cos();
    Frame::from_normal(axis).to_world(Vec3::new(sin_theta * c, sin_theta * s, cos_theta))
}

fn hg_pdf(g: f32, cos_theta: f32) -> f32 {
    let denom = 1.0 + g * g - 2.0 * g * cos_theta;
    (1.0 - g * g) / (4.0 * PI * denom * denom.max(0.0).sqrt())
}

impl PhaseFunction {
    /// The density of scattering from direction `d` into `wo` (per steradian).
    pub fn pdf(&self, d: Vec3, wo: Vec3) -> f32 {
        let mu = d.dot(wo).clamp(-1.0, 1.0);
        match self {
            PhaseFunction::Isotropic => 1.0 / (4.0 * PI),
            PhaseFunction::HenyeyGreenstein(g) => hg_pdf(*g, mu),
            PhaseFunction::Rayleigh => 3.0 / (16.0 * PI) * (1.0 + mu * mu),
            PhaseFunction::Blend {
                weight,
                first,
                second,
            } => (1.0 - weight) * first.pdf(d, wo) + weight * second.pdf(d, wo),
            PhaseFunction::Tabulated(t) => t.pdf(mu),
        }
    }

    /// A scattered direction and its density; its weight (value over density) is 1.
    pub fn sample(&self, d: Vec3, u1: f32, u2: Vec2) -> Option<(Vec3, f32)> {
        let wo = match self {
            PhaseFunction::Isotropic => square_to_uniform_sphere(u2),
            PhaseFunction::HenyeyGreenstein(g) => {
                let g = *g;
                let mu = if g.abs() < 1e-3 {
                    1.0 - 2.0 * u2.x
                } else {
                    let s = (1.0 - g * g) / (1.0 - g + 2.0 * g * u2.x);
                    ((1.0 + g * g - s * s) / (2.0 * g)).clamp(-1.0, 1.0)
                };
                around(d, mu, u2.y)
            }
            PhaseFunction::Rayleigh => {
                // Inverse of the CDF (3/8)(μ + μ³/3 + 4/3): Cardano's root of μ³ + 3μ = 2z.
                let z = 4.0 * u2.x - 2.0;
                let r = (z * z + 1.0).sqrt();
                let mu = ((z + r).cbrt() + (z - r).cbrt()).clamp(-1.0, 1.0);
                around(d, mu, u2.y)
            }
            PhaseFunction::Blend {
                weight,
                first,
                second,
            } => {
                // u1 picks the component and is reused, rescaled, by it.
                let (pick, u1) = if u1 < *weight {
                    (second, u1 / weight)
                } else {
                    (first, (u1 - weight) / (1.0 - weight))
                };
                pick.sample(d, u1.min(0.999_999_94), u2)?.0
            }
            PhaseFunction::Tabulated(t) => around(d, t.sample_mu(u2.x), u2.y),
        };
        let pdf = self.pdf(d, wo);
        (pdf > 0.0 && pdf.is_finite()).then_some((wo, pdf))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sample::SampleStream;

    fn all() -> Vec<PhaseFunction> {
        vec![
            PhaseFunction::Isotropic,
            PhaseFunction::HenyeyGreenstein(0.7),
            PhaseFunction::HenyeyGreenstein(-0.4),
            PhaseFunction::Rayleigh,
            PhaseFunction::Blend {
                weight: 0.3,
                first: Box::new(PhaseFunction::HenyeyGreenstein(0.9)),
                second: Box::new(PhaseFunction::Rayleigh),
            },
            PhaseFunction::Tabulated(Tabulated::new(&[0.5, 1.0, 3.0, 0.2]).unwrap()),
        ]
    }

    /// The density integrates to 1 over the sphere (midpoint rule in μ and φ).
    #[test]
    fn densities_are_normalised() {
        let d = Vec3::new(0.3, -0.5, 0.8).normalize();
        for p in all() {
            let n = 2000;
            let mut sum = 0.0f64;
            for i in 0..n {
                let mu = -1.0 + (i as f32 + 0.5) * 2.0 / n as f32;
                sum += p.pdf(d, around(d, mu, 0.37)) as f64 * 2.0 / n as f64;
            }
            let total = sum * 2.0 * std::f64::consts::PI;
            assert!((total - 1.0).abs() < 2e-3, "{p:?}: {total}");
        }
    }

    /// Sampling follows the density: chi-square over 20 bins of cos θ (19 degrees of
    /// freedom; 50 is beyond the 99.99th percentile, so a correct sampler fails 1 in 10⁴).
    #[test]
    fn sampling_matches_the_density_chi_square() {
        let d = Vec3::new(-0.2, 0.9, 0.1).normalize();
        for p in all() {
            let bins = 20;
            let n = 200_000;
            let mut counts = vec![0u32; bins];
            let mut rng = SampleStream::new(7, 3, 1);
            for _ in 0..n {
                let (u1, u2) = (rng.next_1d(), rng.next_2d());
                let (wo, pdf) = p.sample(d, u1, u2).expect("a sample");
                assert!((pdf - p.pdf(d, wo)).abs() <= 1e-4 * pdf.max(1.0));
                let mu = d.dot(wo).clamp(-1.0, 1.0);
                counts[(((mu + 1.0) * 0.5 * bins as f32) as usize).min(bins - 1)] += 1;
            }
            let mut chi2 = 0.0f64;
            for (b, &c) in counts.iter().enumerate() {
                // Expected mass of the bin: 2π∫ p dμ, by the midpoint rule on 50 sub-steps.
                let (lo, w) = (-1.0 + 2.0 * b as f32 / bins as f32, 2.0 / bins as f32);
                let mut mass = 0.0f64;
                for k in 0..50 {
                    let mu = lo + (k as f32 + 0.5) * w / 50.0;
                    mass += p.pdf(d, around(d, mu, 0.1)) as f64 * (w / 50.0) as f64;
                }
                let expected = mass * 2.0 * std::f64::consts::PI * n as f64;
                chi2 += (c as f64 - expected).powi(2) / expected;
            }
            assert!(chi2 < 50.0, "{p:?}: chi² = {chi2:.1} over {bins} bins");
        }
    }

    #[test]
    fn hg_scatters_forward_for_positive_g() {
        let d = Vec3::Z;
        let p = PhaseFunction::HenyeyGreenstein(0.5);
        // Mitsuba 3.9.1: 0.477465 straight on, 0.0176839 straight back.
        assert!((p.pdf(d, d) - 0.477465).abs() < 1e-5);
        assert!((p.pdf(d, -d) - 0.0176839).abs() < 1e-6);
        let t = PhaseFunction::Tabulated(Tabulated::new(&[0.5, 1.0, 1.5]).unwrap());
        // Mitsuba 3.9.1's tabphase "0.5, 1.0, 1.5": 0.119366 straight on, 0.0397887 back.
        assert!((t.pdf(d, d) - 0.119366).abs() < 1e-5);
        assert!((t.pdf(d, -d) - 0.0397887).abs() < 1e-6);
    }
}
