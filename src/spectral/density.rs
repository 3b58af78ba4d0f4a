//! A learned wavelength density: adaptive sampling in wavelength (the survey's §9.4, Iehl's
//! progressive spectral rendering that refines the wavelengths with the largest error).
//!
//! Mitsuba's visible-range density p(λ) ([`Wavelengths::warp_visible`]) is reweighted by a
//! factor that is constant on each of [`BINS`] bins of equal probability under p: bin j
//! gets probability W_j instead of 1/BINS, so the density is p(λ)·BINS·W_j. Sampling stays
//! one uniform number per camera sample: its four stratified numbers u_k are mapped
//! through the piecewise-linear CDF of the W_j, then warped as before, so the four
//! wavelengths stay stratified under the new density.
//!
//! W_j mixes the uniform 1/BINS with the share of the bin in the measured colour signal
//! ∫_bin |L(λ)|·‖cmf(λ)‖ dλ (estimated from earlier batches by [`Energy`]): a defensive
//! mixture, so no wavelength's density drops below (1 − mix)·p and the estimate keeps a
//! bounded weight everywhere. The estimate is unbiased for any density fixed before the
//! samples that use it (its pdf is in each wavelength's weight).

use super::{N_WAVELENGTHS, SampledSpectrum, Wavelengths, cie};

/// Bins of equal probability under the visible density (about 5 nm wide near 540 nm,
/// 60 nm at the ends of the range).
pub const BINS: usize = 32;

/// A reweighted visible density: the CDF over the bins, cdf[0] = 0, cdf[BINS] = 1.
#[derive(Clone, Debug, PartialEq)]
pub struct WavelengthDensity {
    cdf: [f32; BINS + 1],
}

impl WavelengthDensity {
    /// The density whose bin j has probability (1 − mix)/BINS + mix·energy_j/Σ energy;
    /// `None` when there is no signal to follow (all zero, or not finite).
    pub fn from_energy(energy: &[f64; BINS], mix: f64) -> Option<WavelengthDensity> {
        let total: f64 = energy.iter().sum();
        if !(total > 0.0 && total.is_finite()) || energy.iter().any(|&e| e < 0.0) {
            return None;
        }
        let mix = mix.clamp(0.0, 1.0);
        let mut cdf = [0.0f32; BINS + 1];
        let mut acc = 0.0f64;
        for (j, &e) in energy.iter().enumerate() {
            acc += (1.0 - mix) / BINS as f64 + mix * e / total;
            cdf[j + 1] = acc as f32;
        }
        cdf[BINS] = 1.0;
        Some(WavelengthDensity { cdf })
    }

    /// Bin j's probability.
    pub fn weight(&self, j: usize) -> f32 {
        self.cdf[j + 1] - self.cdf[j]
    }

    /// Four stratified wavelengths from one uniform number, with their densities.
    pub fn sample(&self, u: f32) -> Wavelengths {
        let mut lambda = [0.0; N_WAVELENGTHS];
        let mut pdf = [0.0; N_WAVELENGTHS];
        for k in 0..N_WAVELENGTHS {
            let uk = Wavelengths::stratum(u, k);
            // The bin whose CDF interval holds uk (every bin has width > 0: the mixture).
            let j = (self.cdf.partition_point(|&c| c <= uk) - 1).min(BINS - 1);
            let w = self.weight(j);
            let within = ((uk - self.cdf[j]) / w).clamp(0.0, 1.0);
            let v = ((j as f32 + within) / BINS as f32).min(1.0);
            let (l, p) = Wavelengths::warp_visible(v);
            lambda[k] = l;
            pdf[k] = p * BINS as f32 * w;
        }
        Wavelengths { lambda, pdf }
    }
}

/// The bin of λ under the visible density.
pub fn visible_bin(lambda: f32) -> usize {
    ((Wavelengths::visible_cdf(lambda) * BINS as f32) as usize).min(BINS - 1)
}

/// The colour signal per bin, summed over samples: each wavelength of a sample adds
/// |L(λ)|·‖cmf(λ)‖ / (4·pdf(λ)) to its bin, an unbiased estimate of the bin's integral per
/// sample whatever density drew the wavelengths.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Energy(pub [f32; BINS]);

impl Default for Energy {
    fn default() -> Self {
        Energy([0.0; BINS])
    }
}

impl Energy {
    pub fn add(&mut self, l: &SampledSpectrum, wl: &Wavelengths) {
        for k in 0..N_WAVELENGTHS {
            if wl.pdf[k] > 0.0 && l.0[k] != 0.0 {
                let [x, y, z] = cie::cmf(wl.lambda[k]);
                let c = (x * x + y * y + z * z).sqrt();
                let e = l.0[k].abs() * c / (N_WAVELENGTHS as f32 * wl.pdf[k]);
                if e.is_finite() {
                    self.0[visible_bin(wl.lambda[k])] += e;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn no_signal_gives_no_density() {
        assert!(WavelengthDensity::from_energy(&[0.0; BINS], 0.5).is_none());
        let mut e = [0.0; BINS];
        e[3] = f64::NAN;
        assert!(WavelengthDensity::from_energy(&e, 0.5).is_none());
    }

    /// The reweighted density integrates to one and its pdf is p_visible·BINS·W_j: checked
    /// by estimating ∫ 1 dλ over 360–830 with its own samples.
    #[test]
    fn samples_are_weighted_by_their_density() {
        let mut e = [0.0; BINS];
        e[20] = 10.0;
        e[5] = 1.0;
        let d = WavelengthDensity::from_energy(&e, 0.5).unwrap();
        let n = 20_000;
        let mut width = 0.0f64;
        let mut in_bin = 0usize;
        for i in 0..n {
            let wl = d.sample((i as f32 + 0.5) / n as f32);
            for k in 0..N_WAVELENGTHS {
                assert!((360.0..=830.0).contains(&wl.lambda[k]), "{}", wl.lambda[k]);
                width += 1.0 / wl.pdf[k] as f64 / (n * N_WAVELENGTHS) as f64;
                in_bin += (visible_bin(wl.lambda[k]) == 20) as usize;
            }
        }
        assert!((width / 470.0 - 1.0).abs() < 2e-3, "{width}");
        // Bin 20 holds 0.5/32 + 0.5·10/11 of the probability.
        let want = 0.5 / 32.0 + 0.5 * 10.0 / 11.0;
        let got = in_bin as f64 / (n * N_WAVELENGTHS) as f64;
        assert!((got / want - 1.0).abs() < 5e-3, "{got} vs {want}");
    }

    /// A flat signal gives back the visible density itself.
    #[test]
    fn a_flat_signal_is_the_visible_density() {
        let d = WavelengthDensity::from_energy(&[1.0; BINS], 0.7).unwrap();
        for i in 0..100 {
            let u = i as f32 / 100.0;
            let (a, b) = (d.sample(u), Wavelengths::sample_visible(u));
            for k in 0..N_WAVELENGTHS {
                assert!((a.lambda[k] - b.lambda[k]).abs() < 1e-2);
                assert!((a.pdf[k] / b.pdf[k] - 1.0).abs() < 1e-4);
            }
        }
    }

    #[test]
    fn bins_follow_the_cdf() {
        for j in 0..BINS {
            let (l, _) = Wavelengths::warp_visible((j as f32 + 0.5) / BINS as f32);
            assert_eq!(visible_bin(l), j);
        }
    }
}
