//! `Spectrum`: the runtime description of a spectral quantity (reflectance, radiance, IOR…)
//! that a scene gives, evaluated at the wavelengths of a ray.
//!
//! Semantics follow Mitsuba 3's spectrum plugins: `srgb` (Jakob–Hanika sigmoid, bounded or
//! unbounded), `d65` (RGB or scalar emitters), `regular`/`irregular` pointwise spectra (zero
//! outside their range), `blackbody`.

use std::sync::Arc;

use super::{SampledSpectrum, Wavelengths, blackbody, cie, jakob_hanika, rgb_table};

/// A spectrum, cheap to clone (tables are shared) and to evaluate.
#[derive(Clone, Debug, PartialEq)]
pub enum Spectrum {
    /// The same value at every wavelength.
    Constant(f32),
    /// `scale · sigmoid(c, λ)` (Mitsuba's `srgb`; scale 1 for a bounded reflectance, 2·max(rgb)
    /// for an unbounded one).
    Sigmoid { coeffs: [f32; 3], scale: f32 },
    /// `D65(λ)/D65_NORMALIZATION · scale · sigmoid(c, λ)` (Mitsuba's `d65` with an RGB colour).
    D65Sigmoid { coeffs: [f32; 3], scale: f32 },
    /// `D65(λ)/D65_NORMALIZATION · scale` (Mitsuba's `d65` with a float, or no, value).
    D65 { scale: f32 },
    /// Evenly spaced samples from `lambda_min` to `lambda_max`, linear in between.
    Regular {
        lambda_min: f32,
        lambda_max: f32,
        inv_step: f32,
        values: Arc<[f32]>,
        /// Outside the range: extend the end values (true) or zero (false).
        clamp: bool,
        scale: f32,
    },
    /// Samples at ascending wavelengths, linear in between.
    Irregular {
        lambdas: Arc<[f32]>,
        values: Arc<[f32]>,
        clamp: bool,
        scale: f32,
    },
    /// `scale · Planck(λ, T)` in W·m⁻²·sr⁻¹·nm⁻¹, zero outside 360–830 nm.
    Blackbody { temperature: f32, scale: f32 },
}

impl Spectrum {
    pub fn constant(v: f32) -> Spectrum {
        Spectrum::Constant(v)
    }

    /// Mitsuba's bounded `srgb` reflectance. The caller has checked 0 ≤ rgb ≤ 1. The
    /// coefficients come from the coefficient table, read as Mitsuba reads its own
    /// (`rgb_table::fetch`: greys exact, other colours interpolated).
    pub fn srgb_reflectance(rgb: [f64; 3]) -> Spectrum {
        Spectrum::Sigmoid {
            coeffs: rgb_table::fetch(rgb.map(|v| v as f32)),
            scale: 1.0,
        }
    }

    /// Mitsuba's unbounded `srgb`: factor = 2·max(rgb), coefficients of rgb/factor,
    /// value = factor·sigmoid. All-zero (or non-positive) rgb gives the constant 0.
    pub fn srgb_unbounded(rgb: [f64; 3]) -> Spectrum {
        match split_factor(rgb) {
            None => Spectrum::Constant(0.0),
            Some((coeffs, scale)) => Spectrum::Sigmoid { coeffs, scale },
        }
    }

    /// Mitsuba's `d65` emitter spectrum for an RGB colour: factor = 2·max(rgb), coefficients
    /// of rgb/factor, value = D65(λ)/D65_NORMALIZATION · factor · sigmoid(λ).
    pub fn srgb_emitter(rgb: [f64; 3]) -> Spectrum {
        match split_factor(rgb) {
            None => Spectrum::Constant(0.0),
            Some((coeffs, scale)) => Spectrum::D65Sigmoid { coeffs, scale },
        }
    }

    /// Grey D65 (what Mitsuba makes of a float emitter value): D65(λ)/D65_NORMALIZATION·scale.
    pub fn d65(scale: f32) -> Spectrum {
        Spectrum::D65 { scale }
    }

    /// A pointwise spectrum as Mitsuba reads `value="λ1:v1, λ2:v2, ..."`: at least two
    /// points, strictly ascending λ; evenly spaced → regular, else irregular; linear
    /// interpolation; zero outside [first, last].
    pub fn pointwise(lambdas: Vec<f32>, values: Vec<f32>) -> Result<Spectrum, String> {
        Self::tabulated(lambdas, values, false)
    }

    /// Like [`Spectrum::pointwise`] but outside the range the nearest end value is kept (for
    /// catalogue data that stops inside the visible range).
    pub fn pointwise_clamped(lambdas: Vec<f32>, values: Vec<f32>) -> Result<Spectrum, String> {
        Self::tabulated(lambdas, values, true)
    }

    fn tabulated(lambdas: Vec<f32>, values: Vec<f32>, clamp: bool) -> Result<Spectrum, String> {
        if lambdas.len() != values.len() {
            return Err(format!(
                "spectrum has {} wavelengths but {} values",
                lambdas.len(),
                values.len()
            ));
        }
        if lambdas.len() < 2 {
            return Err("a spectrum must have at least two entries".to_string());
        }
        if let Some(i) = lambdas.iter().position(|l| !l.is_finite()) {
            return Err(format!("spectrum wavelength #{} is not finite", i + 1));
        }
        if let Some(i) = values.iter().position(|v| !v.is_finite()) {
            return Err(format!("spectrum value #{} is not finite", i + 1));
        }
        if let Some(i) = lambdas.windows(2).position(|w| !(w[1] > w[0])) {
            return Err(format!(
                "spectrum wavelengths must be strictly ascending ({} nm is followed by {} nm)",
                lambdas[i],
                lambdas[i + 1]
            ));
        }
        let n = lambdas.len();
        let (lo, hi) = (lambdas[0], lambdas[n - 1]);
        let step = (hi - lo) / (n - 1) as f32;
        let regular = lambdas
            .iter()
            .enumerate()
            .all(|(i, &l)| (l - (lo + step * i as f32)).abs() <= 1e-4 * step);
        Ok(if regular {
            Spectrum::Regular {
                lambda_min: lo,
                lambda_max: hi,
                inv_step: (n - 1) as f32 / (hi - lo),
                values: values.into(),
                clamp,
                scale: 1.0,
            }
        } else {
            Spectrum::Irregular {
                lambdas: lambdas.into(),
                values: values.into(),
                clamp,
                scale: 1.0,
            }
        })
    }

    /// Mitsuba's `blackbody` spectrum (unnormalised radiance).
    pub fn blackbody(temperature_k: f32) -> Spectrum {
        Spectrum::Blackbody {
            temperature: temperature_k,
            scale: 1.0,
        }
    }

    /// The spectrum times `s`.
    pub fn scaled(mut self, s: f32) -> Spectrum {
        *self.factor_mut() *= s;
        self
    }

    /// The factor every variant is multiplied by (a constant's value).
    fn factor_mut(&mut self) -> &mut f32 {
        match self {
            Spectrum::Constant(v) => v,
            Spectrum::Sigmoid { scale, .. }
            | Spectrum::D65Sigmoid { scale, .. }
            | Spectrum::D65 { scale }
            | Spectrum::Regular { scale, .. }
            | Spectrum::Irregular { scale, .. }
            | Spectrum::Blackbody { scale, .. } => scale,
        }
    }

    /// Values at the wavelengths of `wl`.
    #[inline]
    pub fn eval(&self, wl: &Wavelengths) -> SampledSpectrum {
        // One match per spectrum, then the same formula on every lane (no per-lane
        // dispatch, and no `array::map`, which does not inline here): the common curves
        // become straight-line code over the wavelengths.
        match self {
            Spectrum::Constant(v) => SampledSpectrum::splat(*v),
            // A grey sigmoid (c0 = c1 = 0, what every grey RGB becomes) is sigmoid(c2) at
            // every finite λ, bit for bit: 0·λ + 0 and 0·λ + c2 are exact.
            Spectrum::Sigmoid { coeffs, scale } if is_grey(coeffs) => {
                SampledSpectrum::splat(jakob_hanika::sigmoid(coeffs[2]) * scale)
            }
            Spectrum::Sigmoid { coeffs, scale } => {
                lanes(wl, |l| jakob_hanika::sigmoid_eval(*coeffs, l) * scale)
            }
            // D65's table positions are found four wavelengths at once.
            Spectrum::D65Sigmoid { coeffs, scale } if is_grey(coeffs) => {
                let k = jakob_hanika::sigmoid(coeffs[2]);
                let d65 = cie::d65_normalized_lanes(&wl.lambda);
                SampledSpectrum::from_lanes(&d65, |d| d * scale * k)
            }
            Spectrum::D65Sigmoid { coeffs, scale } => {
                // The sigmoids as one vector (the same products in the same order:
                // (D65·scale)·sigmoid).
                let d65 = cie::d65_normalized_lanes(&wl.lambda);
                let d65 = SampledSpectrum::from_lanes(&d65, |d| d * scale);
                d65 * lanes(wl, |l| jakob_hanika::sigmoid_eval(*coeffs, l))
            }
            Spectrum::D65 { scale } => {
                let d65 = cie::d65_normalized_lanes(&wl.lambda);
                SampledSpectrum::from_lanes(&d65, |d| d * scale)
            }
            _ => lanes(wl, |l| self.value_at(l)),
        }
    }

    /// Value at `lambda` nm.
    pub fn eval_at(&self, lambda: f32) -> f32 {
        self.value_at(lambda)
    }

    #[inline(always)]
    fn value_at(&self, lambda: f32) -> f32 {
        match self {
            Spectrum::Constant(v) => *v,
            Spectrum::Sigmoid { coeffs, scale } => {
                jakob_hanika::sigmoid_eval(*coeffs, lambda) * scale
            }
            Spectrum::D65Sigmoid { coeffs, scale } => {
                d65_normalised(lambda) * scale * jakob_hanika::sigmoid_eval(*coeffs, lambda)
            }
            Spectrum::D65 { scale } => d65_normalised(lambda) * scale,
            Spectrum::Regular {
                lambda_min,
                lambda_max,
                inv_step,
                values,
                clamp,
                scale,
            } => {
                let n = values.len();
                let v = if lambda < *lambda_min || !(lambda <= *lambda_max) {
                    if !*clamp || lambda.is_nan() {
                        0.0
                    } else if lambda < *lambda_min {
                        values[0]
                    } else {
                        values[n - 1]
                    }
                } else {
                    let t = (lambda - lambda_min) * inv_step;
                    // t ≥ 0 here: truncation is the floor (and `as` saturates; see
                    // cie::lerp5 for the i32).
                    let i = super::trunc_i32(t).clamp(0, n as i32 - 2) as usize;
                    let w1 = t - i as f32;
                    super::fmadd(1.0 - w1, values[i], w1 * values[i + 1])
                };
                v * scale
            }
            Spectrum::Irregular {
                lambdas,
                values,
                clamp,
                scale,
            } => {
                let n = values.len();
                let v = if lambda < lambdas[0] || !(lambda <= lambdas[n - 1]) {
                    if !*clamp || lambda.is_nan() {
                        0.0
                    } else if lambda < lambdas[0] {
                        values[0]
                    } else {
                        values[n - 1]
                    }
                } else {
                    // Largest i with lambdas[i] <= lambda, kept to [0, n-2].
                    let i = lambdas.partition_point(|&x| x <= lambda).clamp(1, n - 1) - 1;
                    let (x0, x1) = (lambdas[i], lambdas[i + 1]);
                    let w1 = (lambda - x0) / (x1 - x0);
                    super::fmadd(1.0 - w1, values[i], w1 * values[i + 1])
                };
                v * scale
            }
            Spectrum::Blackbody { temperature, scale } => {
                blackbody::planck(lambda, *temperature) * scale
            }
        }
    }

    /// `Some(v)` if the spectrum has the same value `v` at every wavelength of the visible
    /// range (a constant, or a grey sigmoid).
    pub fn is_constant(&self) -> Option<f32> {
        match self {
            Spectrum::Constant(v) => Some(*v),
            Spectrum::Sigmoid { coeffs, scale } if is_grey(coeffs) => {
                Some(jakob_hanika::sigmoid(coeffs[2]) * scale)
            }
            _ => None,
        }
    }
}

/// Sigmoid coefficients of a spectrum flat in λ.
#[inline(always)]
fn is_grey(coeffs: &[f32; 3]) -> bool {
    coeffs[0] == 0.0 && coeffs[1] == 0.0
}

/// `f` at each wavelength of `wl`, lane by lane.
#[inline(always)]
fn lanes(wl: &Wavelengths, f: impl Fn(f32) -> f32) -> SampledSpectrum {
    SampledSpectrum::from_lanes(&wl.lambda, f)
}

/// D65(λ)/D65_NORMALIZATION, zero outside 360–830 nm, as Mitsuba's `d65` spectrum.
#[inline]
fn d65_normalised(lambda: f32) -> f32 {
    cie::d65_normalized(lambda)
}

/// factor = 2·max(rgb) and the sigmoid coefficients of rgb/factor; None for black.
fn split_factor(rgb: [f64; 3]) -> Option<([f32; 3], f32)> {
    let m = rgb[0].max(rgb[1]).max(rgb[2]);
    if !(m > 0.0) {
        return None;
    }
    let factor = 2.0 * m;
    let coeffs = rgb_table::fetch(rgb.map(|v| (v / factor).max(0.0) as f32));
    Some((coeffs, factor as f32))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spectral::color;

    /// Mean linear sRGB of `s` seen directly, over a fine stratified grid of the visible
    /// sampler (the film's estimator with u on a grid).
    fn srgb_of(s: &Spectrum, n: usize) -> [f64; 3] {
        let mut acc = [0.0f64; 3];
        for j in 0..n {
            let wl = Wavelengths::sample_visible((j as f32 + 0.5) / n as f32);
            let xyz = cie::spectrum_to_xyz(s.eval(&wl), &wl);
            let rgb = color::xyz_to_linear_srgb(xyz);
            for k in 0..3 {
                acc[k] += rgb[k] as f64;
            }
        }
        acc.map(|v| v / n as f64)
    }

    #[test]
    fn uniform_spectrum_looks_like_mitsuba() {
        let rgb = srgb_of(&Spectrum::constant(1.0), 40_000);
        let want = [1.2061, 0.9492, 0.9102];
        for k in 0..3 {
            assert!((rgb[k] - want[k]).abs() < 5e-4, "{rgb:?}");
        }
    }

    #[test]
    fn unit_y_of_uniform_spectrum() {
        let y = cie::mean_y_of_unit_spectrum(40_000);
        assert!((y - 1.0010).abs() < 1e-4, "{y}");
    }

    #[test]
    fn white_emitter_looks_like_mitsuba() {
        let rgb = srgb_of(&Spectrum::srgb_emitter([1.0, 1.0, 1.0]), 40_000);
        let want = [0.99992, 0.99988, 0.99990];
        for k in 0..3 {
            assert!((rgb[k] - want[k]).abs() < 5e-4, "{rgb:?}");
        }
        // the grey D65 is the same spectrum
        let a = Spectrum::srgb_emitter([1.0, 1.0, 1.0]);
        let b = Spectrum::d65(1.0);
        for l in (360..=830).step_by(5) {
            let (x, y) = (a.eval_at(l as f32), b.eval_at(l as f32));
            assert!((x - y).abs() <= 1e-6 * y, "{l}: {x} {y}");
        }
    }

    #[test]
    fn coloured_emitter_reproduces_its_rgb() {
        for target in [[0.8, 0.3, 0.1], [2.0, 5.0, 1.0], [0.1, 0.2, 0.7]] {
            let rgb = srgb_of(&Spectrum::srgb_emitter(target), 40_000);
            for k in 0..3 {
                assert!(
                    (rgb[k] - target[k]).abs() < 2e-3 * target[k].max(1.0),
                    "{target:?}: {rgb:?}"
                );
            }
        }
    }

    #[test]
    fn reflectance_under_d65_reproduces_its_rgb() {
        // A reflectance lit by unit D65 and seen directly gives back its RGB (to the
        // 0.1 % the film constants leave).
        for target in [[0.8, 0.3, 0.1], [0.18, 0.18, 0.18], [0.1, 0.6, 0.7]] {
            let s = Spectrum::srgb_reflectance(target);
            let n = 40_000;
            let mut acc = [0.0f64; 3];
            for j in 0..n {
                let wl = Wavelengths::sample_visible((j as f32 + 0.5) / n as f32);
                let v = s.eval(&wl) * Spectrum::d65(1.0).eval(&wl);
                let rgb = color::xyz_to_linear_srgb(cie::spectrum_to_xyz(v, &wl));
                for k in 0..3 {
                    acc[k] += rgb[k] as f64 / n as f64;
                }
            }
            for k in 0..3 {
                assert!((acc[k] - target[k]).abs() < 2e-3, "{target:?}: {acc:?}");
            }
        }
    }

    #[test]
    fn d65_matches_mitsuba() {
        // mitsuba 3.9.1 `d65` spectrum evaluated at λ (float32)
        for (l, want) in [
            (360.0, 0.471_106_26),
            (500.0, 1.104_614_6),
            (557.3, 1.021_162_2),
            (701.17, 0.726_581_16),
            (830.0, 0.609_233_1),
        ] {
            assert_eq!(Spectrum::d65(1.0).eval_at(l), want, "{l}");
        }
        assert_eq!(Spectrum::d65(1.0).eval_at(355.0), 0.0);
        assert_eq!(Spectrum::d65(1.0).eval_at(831.0), 0.0);
        assert!((Spectrum::d65(3.0).eval_at(560.0) - 3.0 * 100.0 / 98.997_42).abs() < 1e-5);
    }

    #[test]
    fn pointwise_regular_and_irregular() {
        // Mitsuba 3.9.1: "400:0.1, 500:0.5, 600:0.9" is regular, 425 nm → 0.2,
        // 600.1 nm → 0; "400:0.1, 450:0.5, 600:0.9" is irregular, 500 nm → 0.63333.
        let r = Spectrum::pointwise(vec![400.0, 500.0, 600.0], vec![0.1, 0.5, 0.9]).unwrap();
        assert!(matches!(r, Spectrum::Regular { .. }));
        assert!((r.eval_at(425.0) - 0.2).abs() < 1e-7);
        assert!((r.eval_at(400.0) - 0.1).abs() < 1e-7);
        assert!((r.eval_at(600.0) - 0.9).abs() < 1e-7);
        assert_eq!(r.eval_at(399.9), 0.0);
        assert_eq!(r.eval_at(600.1), 0.0);
        let ir = Spectrum::pointwise(vec![400.0, 450.0, 600.0], vec![0.1, 0.5, 0.9]).unwrap();
        assert!(matches!(ir, Spectrum::Irregular { .. }));
        assert!((ir.eval_at(500.0) - 0.633_333_3).abs() < 1e-6);
        assert!((ir.eval_at(450.0) - 0.5).abs() < 1e-7);
        assert!((ir.eval_at(425.0) - 0.3).abs() < 1e-6);
        assert!((ir.eval_at(600.0) - 0.9).abs() < 1e-7);
        assert_eq!(ir.eval_at(360.0), 0.0);
        assert_eq!(ir.eval_at(f32::NAN), 0.0);
        let c =
            Spectrum::pointwise_clamped(vec![400.0, 450.0, 600.0], vec![0.1, 0.5, 0.9]).unwrap();
        assert_eq!(c.eval_at(360.0), 0.1);
        assert_eq!(c.eval_at(830.0), 0.9);
        let c = Spectrum::pointwise_clamped(vec![400.0, 500.0], vec![0.1, 0.5]).unwrap();
        assert_eq!(c.eval_at(300.0), 0.1);
        assert_eq!(c.eval_at(700.0), 0.5);
        assert!((c.scaled(2.0).eval_at(450.0) - 0.6).abs() < 1e-6);
    }

    #[test]
    fn pointwise_errors() {
        // Mitsuba: "Spectrum must have at least two entries" for value="500:1"
        assert!(Spectrum::pointwise(vec![500.0], vec![1.0]).is_err());
        assert!(Spectrum::pointwise(vec![], vec![]).is_err());
        assert!(Spectrum::pointwise(vec![500.0, 400.0], vec![1.0, 2.0]).is_err());
        assert!(Spectrum::pointwise(vec![500.0, 500.0], vec![1.0, 2.0]).is_err());
        assert!(Spectrum::pointwise(vec![400.0, 500.0], vec![1.0]).is_err());
        assert!(Spectrum::pointwise(vec![400.0, 500.0], vec![1.0, f32::NAN]).is_err());
    }

    #[test]
    fn srgb_variants() {
        let s = Spectrum::srgb_reflectance([0.5, 0.5, 0.5]);
        assert_eq!(s.is_constant(), Some(0.5));
        assert_eq!(s.eval_at(700.0), 0.5);
        assert_eq!(Spectrum::srgb_unbounded([0.0; 3]), Spectrum::Constant(0.0));
        assert_eq!(Spectrum::srgb_emitter([0.0; 3]), Spectrum::Constant(0.0));
        // unbounded grey 3 = 6 · sigmoid(coeffs of 0.5) = 6 · 0.5
        let u = Spectrum::srgb_unbounded([3.0, 3.0, 3.0]);
        assert_eq!(u.is_constant(), Some(3.0));
        assert_eq!(u.eval_at(512.0), 3.0);
        // unbounded colour: scale is 2·max
        match Spectrum::srgb_unbounded([4.0, 1.0, 2.0]) {
            Spectrum::Sigmoid { scale, coeffs } => {
                assert_eq!(scale, 8.0);
                assert_eq!(coeffs, rgb_table::fetch([0.5, 0.125, 0.25]));
            }
            other => panic!("{other:?}"),
        }
        assert_eq!(Spectrum::constant(2.0).scaled(1.5), Spectrum::Constant(3.0));
        assert_eq!(Spectrum::d65(1.0).is_constant(), None);
    }

    #[test]
    fn blackbody_spectrum() {
        let b = Spectrum::blackbody(3000.0);
        assert!((b.eval_at(600.0) - 517.5021).abs() < 1e-3);
        assert_eq!(b.eval_at(350.0), 0.0);
        assert!((b.clone().scaled(2.0).eval_at(600.0) - 2.0 * b.eval_at(600.0)).abs() < 1e-3);
    }

    #[test]
    fn eval_is_pointwise() {
        // Greys take their own branch in `eval` (one value for all lanes): it must
        // give the per-wavelength formula's bits.
        for s in [
            Spectrum::srgb_reflectance([0.2, 0.7, 0.4]),
            Spectrum::srgb_reflectance([0.5, 0.5, 0.5]),
            Spectrum::srgb_reflectance([0.03, 0.03, 0.03]),
            Spectrum::srgb_reflectance([1.0, 1.0, 1.0]),
            Spectrum::srgb_unbounded([2.0, 2.0, 2.0]),
            Spectrum::srgb_emitter([0.2, 0.7, 0.4]),
            Spectrum::srgb_emitter([0.1, 0.1, 0.1]),
            Spectrum::srgb_emitter([5.0, 5.0, 5.0]),
            Spectrum::d65(3.0),
            Spectrum::blackbody(5000.0),
            Spectrum::pointwise(vec![360.0, 600.0, 830.0], vec![1.0, 0.0, 2.0]).unwrap(),
        ] {
            for k in 0..64 {
                let wl = Wavelengths::sample_visible((k as f32 + 0.123) / 64.0);
                let v = s.eval(&wl);
                for i in 0..4 {
                    assert_eq!(
                        v[i].to_bits(),
                        s.eval_at(wl.lambda[i]).to_bits(),
                        "{s:?} at {} nm",
                        wl.lambda[i]
                    );
                }
            }
        }
    }

    #[test]
    fn send_sync_clone() {
        fn check<T: Send + Sync + Clone + 'static>() {}
        check::<Spectrum>();
    }
}
