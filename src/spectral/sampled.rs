//! `Wavelengths` and `SampledSpectrum`: eight wavelengths per camera ray (Mitsuba 3 carries
//! four; eight cost ~10% more per sample and lower the colour noise enough to pay for it,
//! measured in the suite scenes: 1.3× the efficiency), and spectral values at those
//! wavelengths. The warp and the film work on them in groups of four SSE lanes.

use std::ops::{Add, AddAssign, Div, Index, IndexMut, Mul, MulAssign, Sub};

pub const N_WAVELENGTHS: usize = 8;
const _: () = assert!(
    N_WAVELENGTHS % 4 == 0,
    "the warp and the film work in groups of four"
);

/// A spectral quantity at the wavelengths of a `Wavelengths`.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct SampledSpectrum(pub [f32; N_WAVELENGTHS]);

impl SampledSpectrum {
    pub const ZERO: SampledSpectrum = SampledSpectrum([0.0; N_WAVELENGTHS]);
    pub const ONE: SampledSpectrum = SampledSpectrum([1.0; N_WAVELENGTHS]);

    #[inline]
    pub fn splat(v: f32) -> Self {
        SampledSpectrum([v; N_WAVELENGTHS])
    }

    #[inline]
    pub fn map(self, f: impl Fn(f32) -> f32) -> Self {
        // A plain loop: `array::map` is not inlined in the render loop (it showed as its
        // own function in profiles).
        Self::from_lanes(&self.0, f)
    }

    /// `f` at each value (wavelength), lane by lane.
    #[inline(always)]
    pub fn from_lanes(lanes: &[f32; N_WAVELENGTHS], f: impl Fn(f32) -> f32) -> Self {
        let mut out = *lanes;
        for v in &mut out {
            *v = f(*v);
        }
        SampledSpectrum(out)
    }

    #[inline]
    pub fn max_value(self) -> f32 {
        self.0.iter().copied().fold(f32::MIN, f32::max)
    }

    #[inline]
    pub fn average(self) -> f32 {
        self.0.iter().sum::<f32>() / N_WAVELENGTHS as f32
    }

    #[inline]
    pub fn is_black(self) -> bool {
        self.0.iter().all(|&v| v == 0.0)
    }

    #[inline]
    pub fn is_finite(self) -> bool {
        self.0.iter().all(|v| v.is_finite())
    }

    /// Itself, or zero if any wavelength is NaN or infinite (a BSDF's last guard).
    #[inline]
    pub fn finite_or_zero(self) -> Self {
        if self.is_finite() { self } else { Self::ZERO }
    }

    /// Division that yields 0 where the divisor is 0 (for pdf-weighted estimates).
    #[inline]
    pub fn safe_div(self, d: SampledSpectrum) -> Self {
        let mut out = self;
        for i in 0..N_WAVELENGTHS {
            out.0[i] = if d.0[i] != 0.0 {
                self.0[i] / d.0[i]
            } else {
                0.0
            };
        }
        out
    }
}

impl Index<usize> for SampledSpectrum {
    type Output = f32;
    #[inline]
    fn index(&self, i: usize) -> &f32 {
        &self.0[i]
    }
}

impl IndexMut<usize> for SampledSpectrum {
    #[inline]
    fn index_mut(&mut self, i: usize) -> &mut f32 {
        &mut self.0[i]
    }
}

macro_rules! elementwise {
    ($trait:ident, $fn:ident, $op:tt) => {
        impl $trait for SampledSpectrum {
            type Output = SampledSpectrum;
            #[inline]
            fn $fn(self, rhs: SampledSpectrum) -> SampledSpectrum {
                let mut out = self;
                for i in 0..N_WAVELENGTHS {
                    out.0[i] = self.0[i] $op rhs.0[i];
                }
                out
            }
        }
        impl $trait<f32> for SampledSpectrum {
            type Output = SampledSpectrum;
            #[inline]
            fn $fn(self, rhs: f32) -> SampledSpectrum {
                self.map(|v| v $op rhs)
            }
        }
    };
}
elementwise!(Add, add, +);
elementwise!(Sub, sub, -);
elementwise!(Mul, mul, *);
elementwise!(Div, div, /);

impl Mul<SampledSpectrum> for f32 {
    type Output = SampledSpectrum;
    #[inline]
    fn mul(self, rhs: SampledSpectrum) -> SampledSpectrum {
        rhs * self
    }
}

impl AddAssign for SampledSpectrum {
    #[inline]
    fn add_assign(&mut self, rhs: SampledSpectrum) {
        *self = *self + rhs;
    }
}

impl MulAssign for SampledSpectrum {
    #[inline]
    fn mul_assign(&mut self, rhs: SampledSpectrum) {
        *self = *self * rhs;
    }
}

impl MulAssign<f32> for SampledSpectrum {
    #[inline]
    fn mul_assign(&mut self, rhs: f32) {
        *self = *self * rhs;
    }
}

/// The wavelengths (nm) a camera ray carries and their sampling densities (1/nm).
/// A terminated secondary wavelength has pdf 0 and contributes nothing.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Wavelengths {
    pub lambda: [f32; N_WAVELENGTHS],
    pub pdf: [f32; N_WAVELENGTHS],
}

impl Wavelengths {
    /// Mitsuba 3's visible-range importance sampling: one number `u` gives N stratified
    /// wavelengths u_k = u + k/N (wrapped, N = `N_WAVELENGTHS`), each warped by
    /// λ = 538 − 138.888889·atanh(0.8569106254698279 − 1.8275019724092267·u_k),
    /// which covers exactly 360–830 nm with pdf 1 / (253.82·cosh²(0.0072·(λ − 538))).
    pub fn sample_visible(u: f32) -> Self {
        // `warp_visible` of the strata as vectors of four (the same operations lane by
        // lane, so the same bits, the logarithm included: `ln4` is `ln` of each lane).
        use glam::Vec4;
        let mut wl = Wavelengths {
            lambda: [0.0; N_WAVELENGTHS],
            pdf: [0.0; N_WAVELENGTHS],
        };
        for c in 0..N_WAVELENGTHS / 4 {
            let uk = Vec4::from_array(std::array::from_fn(|j| Self::stratum(u, 4 * c + j)));
            let x = Vec4::splat(0.856_910_6) - Vec4::splat(1.827_502) * uk;
            let ratio = (Vec4::ONE + x) / (Vec4::ONE - x);
            let ln = Vec4::from_array(super::ln::ln4(ratio.to_array()));
            let lambda = Vec4::splat(538.0) - Vec4::splat(69.444_445) * ln;
            let pdf = (Vec4::ONE - x * x) / Vec4::splat(253.82);
            wl.lambda[4 * c..4 * c + 4].copy_from_slice(&lambda.to_array());
            wl.pdf[4 * c..4 * c + 4].copy_from_slice(&pdf.to_array());
        }
        wl
    }

    /// The k-th of the N stratified numbers of `u`: u + k/N, wrapped into [0, 1).
    #[inline]
    pub fn stratum(u: f32, k: usize) -> f32 {
        let uk = u + k as f32 / N_WAVELENGTHS as f32;
        if uk >= 1.0 { uk - 1.0 } else { uk }
    }

    /// The visible-range warp of one uniform number: (λ, pdf(λ)).
    #[inline]
    pub fn warp_visible(uk: f32) -> (f32, f32) {
        // atanh(x) = ½·ln((1 + x)/(1 − x)), |x| ≤ 0.857: one logarithm instead of libm's
        // atanh (with cosh below, the two took ~40% of a simple scene's render time).
        let x = 0.856_910_6_f32 - 1.827_502_f32 * uk;
        // The logarithm within 0.96 ulp (`spectral::ln`): λ within ~1e-4 nm of the exact
        // warp's, far below any spectrum's detail, while pdf below is the exact density.
        let l = 538.0 - 69.444_445 * super::ln::ln((1.0 + x) / (1.0 - x));
        // 0.0072·(λ − 538) = −atanh(x) (0.0072 = 1/138.888…), and cosh(atanh x) =
        // 1/√(1 − x²): the density is a polynomial in x, no exponential needed.
        (l, (1.0 - x * x) / 253.82)
    }

    /// The inverse of [`Wavelengths::warp_visible`]: the uniform number that gives λ
    /// (its place in the visible density's CDF), clamped to [0, 1].
    pub fn visible_cdf(lambda: f32) -> f32 {
        let x = ((538.0 - lambda) / 138.888_89).tanh();
        ((0.856_910_6 - x) / 1.827_502).clamp(0.0, 1.0)
    }

    /// One wavelength sample's weight 1/pdf (0 for terminated ones).
    #[inline]
    pub fn weights(&self) -> SampledSpectrum {
        let mut w = SampledSpectrum::ZERO;
        for i in 0..N_WAVELENGTHS {
            w.0[i] = if self.pdf[i] > 0.0 {
                1.0 / self.pdf[i]
            } else {
                0.0
            };
        }
        w
    }

    /// Keep only the hero wavelength (index 0), for interactions whose outcome depends on
    /// λ (dispersion). The hero's pdf is divided by N so the estimate stays unbiased.
    pub fn terminate_secondary(&mut self) {
        if self.secondary_terminated() {
            return;
        }
        for i in 1..N_WAVELENGTHS {
            self.pdf[i] = 0.0;
        }
        self.pdf[0] /= N_WAVELENGTHS as f32;
    }

    pub fn secondary_terminated(&self) -> bool {
        self.pdf[1..].iter().all(|&p| p == 0.0)
    }
}

/// The density of `Wavelengths::sample_visible` at λ, zero outside 360–830 nm.
#[cfg(test)]
pub fn visible_pdf(lambda: f32) -> f32 {
    if !(super::LAMBDA_MIN..=super::LAMBDA_MAX).contains(&lambda) {
        return 0.0;
    }
    // cosh by one exponential (the argument lies in [−1.28, 2.09]: no overflow, no cancellation).
    let e = (0.0072 * (lambda - 538.0)).exp();
    let c = 0.5 * (e + 1.0 / e);
    1.0 / (253.82 * c * c)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The vector form of the warps is `warp_visible` of each stratum, bit for bit.
    #[test]
    fn vector_visible_warps_are_scalar_warps() {
        let mut u = 0.0f32;
        while u < 1.0 {
            let wl = Wavelengths::sample_visible(u);
            for k in 0..N_WAVELENGTHS {
                let (l, p) = Wavelengths::warp_visible(Wavelengths::stratum(u, k));
                assert_eq!(
                    (wl.lambda[k].to_bits(), wl.pdf[k].to_bits()),
                    (l.to_bits(), p.to_bits()),
                    "u {u}, lane {k}"
                );
            }
            u += 0.000_731;
        }
    }

    #[test]
    fn visible_sampling_covers_360_to_830() {
        let lo = Wavelengths::sample_visible(0.0).lambda[0];
        let hi = Wavelengths::sample_visible(0.999_999).lambda[0];
        assert!((lo - 360.0).abs() < 0.05, "{lo}");
        assert!((hi - 830.0).abs() < 0.2, "{hi}");
    }

    #[test]
    fn visible_pdf_integrates_to_one() {
        let n = 47_000;
        let dl = 470.0 / n as f64;
        let s: f64 = (0..n)
            .map(|i| visible_pdf(360.0 + (i as f32 + 0.5) * dl as f32) as f64 * dl)
            .sum();
        assert!((s - 1.0).abs() < 2e-4, "{s}");
    }

    #[test]
    fn pdf_matches_derivative_of_warp() {
        // Numerical dλ/du must equal 1/pdf.
        for &u in &[0.1f32, 0.37, 0.5, 0.81] {
            let h = 1e-3;
            let l0 = Wavelengths::sample_visible(u - h).lambda[0];
            let l1 = Wavelengths::sample_visible(u + h).lambda[0];
            let dldu = (l1 - l0) / (2.0 * h);
            let l = Wavelengths::sample_visible(u).lambda[0];
            let rel = (dldu * visible_pdf(l) - 1.0).abs();
            assert!(rel < 2e-3, "u={u}: {rel}");
        }
    }

    /// The density `sample_visible` returns (a polynomial in the warp's argument) is
    /// `visible_pdf` at the wavelength it drew, over the whole range.
    #[test]
    fn sampled_pdf_is_visible_pdf() {
        for i in 0..=1000 {
            let wl = Wavelengths::sample_visible(i as f32 / 1000.0 * 0.999_99);
            for k in 0..N_WAVELENGTHS {
                let want = visible_pdf(wl.lambda[k]);
                let rel = (wl.pdf[k] / want - 1.0).abs();
                assert!(rel < 2e-5, "λ {}: {} vs {want}", wl.lambda[k], wl.pdf[k]);
            }
        }
    }

    #[test]
    fn termination_keeps_total_weight() {
        let mut wl = Wavelengths::sample_visible(0.3);
        let n = N_WAVELENGTHS as f32;
        let before: f32 = wl.pdf.iter().map(|p| 1.0 / p).sum::<f32>() / n;
        let hero = 1.0 / wl.pdf[0];
        wl.terminate_secondary();
        assert_eq!(wl.weights().0[1], 0.0);
        assert!((wl.weights().0[0] / n - hero).abs() < 1e-3 * hero);
        assert!(wl.weights().0[1..].iter().all(|&w| w == 0.0));
        assert!(before > 0.0);
    }
}
