//! Light a medium emits along a ray (POV-Ray's media `emission`: radiance added per unit
//! length, dimmed by the medium's extinction in front of it; Mitsuba 3.9.1 has no
//! emitting media). The integrator adds ∫₀ᴸ T(0, t)·ε(t) dt over each segment it
//! travels in such a medium, independently of how it samples the segment's scattering:
//! in closed form where σt and ε are constant, ε·(1 − e^(−σt·L))/σt; otherwise by ratio
//! tracking, which at each tentative collision of a Poisson process of rate μ adds the
//! transmittance weight so far times ε/μ (its expectation is the integral whatever μ; μ is
//! the majorant, raised so that a thin medium still gets several points per segment).

use super::Medium;
use crate::sample::SampleStream;
use crate::spectral::{SampledSpectrum, Wavelengths};
use glam::Vec3;

/// Tentative collisions a segment gets at least (in expectation) in a heterogeneous
/// emitting medium.
const MIN_POINTS: f32 = 8.0;
/// A guard against runaway tracking (as volpath's own).
const MAX_STEPS: u32 = 1_000_000;

/// ∫ T·ε over [0, t_end] of `o + t·d` in `m` (zero if it does not emit).
pub fn emitted(
    m: &Medium,
    o: Vec3,
    d: Vec3,
    t_end: f32,
    wl: &Wavelengths,
    rng: &mut SampleStream,
) -> SampledSpectrum {
    let Some(e) = &m.emission else {
        return SampledSpectrum::ZERO;
    };
    let Some((t0, t1)) = m.interval(o, d, t_end) else {
        return SampledSpectrum::ZERO;
    };
    let len = t1 - t0;
    if m.homogeneous {
        let eps = e.eval(o, wl);
        let sigma = m.combined_extinction(wl);
        let sigma = if m.spectral {
            sigma
        } else {
            SampledSpectrum::splat(sigma.0[0])
        };
        return closed_form(eps, sigma, len);
    }
    let mu = if len.is_finite() && len > 0.0 {
        m.majorant.max(MIN_POINTS / len)
    } else {
        m.majorant
    };
    if !(mu > 0.0 && mu.is_finite()) {
        return SampledSpectrum::ZERO;
    }
    let mut sum = SampledSpectrum::ZERO;
    let mut w = SampledSpectrum::ONE;
    let mut t = t0;
    for _ in 0..MAX_STEPS {
        t -= (1.0 - rng.next_1d()).ln() / mu;
        if !(t < t1) {
            return sum.finite_or_zero();
        }
        let p = o + d * t;
        sum += w * e.eval(p, wl) * (1.0 / mu);
        let sigma_t = m.coefficients(p, wl).sigma_t;
        let sigma_t = if m.spectral {
            sigma_t
        } else {
            SampledSpectrum::splat(sigma_t.0[0])
        };
        w = w * (SampledSpectrum::splat(mu) - sigma_t) * (1.0 / mu);
        // Russian roulette once little light can still come through.
        let big = w.0.iter().fold(0.0f32, |a, v| a.max(v.abs()));
        if big == 0.0 {
            break;
        }
        if big < 0.1 {
            let q = big / 0.1;
            if rng.next_1d() >= q {
                break;
            }
            w = w * (1.0 / q);
        }
    }
    sum.finite_or_zero()
}

/// ε·(1 − e^(−σ·L))/σ per wavelength (ε·L where σ·L is tiny; 0 over an infinite length
/// without extinction, which would be unbounded).
fn closed_form(eps: SampledSpectrum, sigma: SampledSpectrum, len: f32) -> SampledSpectrum {
    let mut out = SampledSpectrum::ZERO;
    for k in 0..out.0.len() {
        let (e, s) = (eps.0[k], sigma.0[k]);
        let x = s * len;
        out.0[k] = if x.is_nan() || e == 0.0 {
            0.0
        } else if x < 1e-4 {
            if len.is_finite() {
                e * len * (1.0 - 0.5 * x)
            } else {
                0.0
            }
        } else {
            e * (-(-x).exp_m1()) / s
        };
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn closed_form_limits() {
        let e = SampledSpectrum::splat(2.0);
        // No extinction: ε·L.
        let a = closed_form(e, SampledSpectrum::ZERO, 3.0);
        assert!((a.0[0] - 6.0).abs() < 1e-6);
        // Thick: ε/σ.
        let b = closed_form(e, SampledSpectrum::splat(4.0), 1e6);
        assert!((b.0[1] - 0.5).abs() < 1e-6);
        let c = closed_form(e, SampledSpectrum::splat(0.5), 2.0);
        assert!((c.0[2] - 2.0 * (1.0 - (-1.0f32).exp()) / 0.5).abs() < 1e-5);
        assert_eq!(
            closed_form(e, SampledSpectrum::ZERO, f32::INFINITY).0[0],
            0.0
        );
    }
}
