//! Planck's law as Mitsuba 3's `blackbody` spectrum evaluates it: unnormalised spectral
//! radiance in W·m⁻²·sr⁻¹·nm⁻¹, zero outside 360–830 nm, computed in f32 with the CODATA
//! 2014 constants (h = 6.62607004e-34 J·s, k = 1.38064852e-23 J/K, c = 299 792 458 m/s).

use super::{LAMBDA_MAX, LAMBDA_MIN};

const C: f64 = 2.997_924_58e8;
const H: f64 = 6.626_070_04e-34;
const K: f64 = 1.380_648_52e-23;
/// 2hc² (W·m²/sr), computed in f32 as Mitsuba does.
const C0: f32 = 2.0 * (H as f32) * (C as f32) * (C as f32);
/// hc/k (m·K), computed in f32 as Mitsuba does (0.014387772, one ulp below the f64 value).
const C1: f32 = (H as f32) * (C as f32) / (K as f32);

/// Spectral radiance of a black body at `temperature_k` kelvin and `lambda` nm, in
/// W·m⁻²·sr⁻¹·nm⁻¹; zero outside 360–830 nm and for non-positive temperatures.
#[inline]
pub fn planck(lambda: f32, temperature_k: f32) -> f32 {
    if !(LAMBDA_MIN..=LAMBDA_MAX).contains(&lambda) || !(temperature_k > 0.0) {
        return 0.0;
    }
    let l = lambda * 1e-9;
    let l2 = l * l;
    let l5 = l2 * l2 * l;
    let d = l5 * (C1 / (l * temperature_k)).exp_m1();
    if !(d > 0.0) || d.is_infinite() {
        return 0.0;
    }
    1e-9 * C0 / d
}

#[cfg(test)]
mod tests {
    use super::*;

    /// (temperature K, λ nm, Mitsuba 3.9.1 scalar_spectral `blackbody` eval as f32)
    const MITSUBA: &[(f32, f32, f32)] = &[
        (1000.0, 360.0, 8.657388e-11),
        (1000.0, 450.0, 8.399282e-08),
        (1000.0, 600.0, 5.9013833e-05),
        (1000.0, 830.0, 0.008957514),
        (3000.0, 360.0, 32.26557),
        (3000.0, 555.0, 399.63934),
        (3000.0, 600.0, 517.5021),
        (3000.0, 700.0, 750.5964),
        (3000.0, 830.0, 938.4971),
        (5500.0, 450.0, 19342.191),
        (5500.0, 555.0, 20481.27),
        (6504.0, 450.0, 47656.68),
        (6504.0, 700.0, 31390.78),
        (10000.0, 360.0, 368780.34),
        (10000.0, 830.0, 64882.65),
    ];

    #[test]
    fn matches_mitsuba() {
        for &(t, l, want) in MITSUBA {
            let got = planck(l, t);
            let rel = (got / want - 1.0).abs();
            assert!(rel < 5e-7, "{t} K {l} nm: {got} vs {want} ({rel:e})");
        }
    }

    #[test]
    fn zero_outside_visible_and_for_bad_temperatures() {
        assert_eq!(planck(359.9, 3000.0), 0.0);
        assert_eq!(planck(830.1, 3000.0), 0.0);
        assert_eq!(planck(500.0, 0.0), 0.0);
        assert_eq!(planck(500.0, -5.0), 0.0);
        assert_eq!(planck(500.0, f32::NAN), 0.0);
        // exp overflows in f32: radiance underflows to 0, never NaN
        assert_eq!(planck(360.0, 50.0), 0.0);
    }

    #[test]
    fn wien_peak() {
        // Peak at b/T with b = 2.897771955e-3 m·K: 3000 K → 965.9 nm (outside), 6000 K → 483 nm.
        let t = 6000.0;
        let peak = (3600..=8300)
            .map(|i| i as f32 / 10.0)
            .max_by(|a, b| planck(*a, t).total_cmp(&planck(*b, t)))
            .unwrap();
        assert!((peak - 482.96).abs() < 0.3, "{peak}");
        // monotonic over the visible range at 3000 K
        assert!(planck(829.0, 3000.0) > planck(700.0, 3000.0));
    }
}
