//! A learned wavelength density: adaptive sampling in wavelength (the survey's §9.4, Iehl's
//! progressive spectral rendering that refines the wavelengths with the largest error).
//!
//! Mitsuba's visible-range density p(λ) ([`Wavelengths::warp_visible`]) is reweighted by a
//! factor that is constant on each of [`BINS`] bins of equal probability under p: bin j
//! gets probability W_j instead of 1/BINS, so the density is p(λ)·BINS·W_j. Sampling stays
//! one uniform number per camera sample: its N stratified numbers u_k are mapped
//! through the piecewise-linear CDF of the W_j, then warped as before, so the N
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

/// Cells of the guide table that starts the bin search: every bin is at least
/// (1 − mix)/BINS wide, so with mix ≤ ½ a cell holds at most two bin edges.
const GUIDE: usize = 2 * BINS;

/// A reweighted visible density: the CDF over the bins, cdf[0] = 0, cdf[BINS] = 1.
#[derive(Clone, Debug, PartialEq)]
pub struct WavelengthDensity {
    cdf: [f32; BINS + 1],
    /// Per bin: 1/its probability, and BINS × its probability (the pdf's factor).
    inverse_weight: [f32; BINS],
    pdf_scale: [f32; BINS],
    /// guide[i]: the bin holding i/GUIDE, where the search for u ∈ [i/GUIDE, (i+1)/GUIDE)
    /// starts (a table walk instead of a binary search per wavelength).
    guide: [u8; GUIDE],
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
        let mut guide = [0u8; GUIDE];
        for (i, g) in guide.iter_mut().enumerate() {
            *g = Self::search(&cdf, i as f32 / GUIDE as f32) as u8;
        }
        let weight = |j: usize| cdf[j + 1] - cdf[j];
        Some(WavelengthDensity {
            cdf,
            inverse_weight: std::array::from_fn(|j| 1.0 / weight(j)),
            pdf_scale: std::array::from_fn(|j| BINS as f32 * weight(j)),
            guide,
        })
    }

    /// The bin whose CDF interval holds u (every bin has width > 0: the mixture).
    fn search(cdf: &[f32; BINS + 1], u: f32) -> usize {
        (cdf.partition_point(|&c| c <= u) - 1).min(BINS - 1)
    }

    /// [`WavelengthDensity::search`] from the guide table: the same bin.
    #[inline]
    pub fn bin(&self, u: f32) -> usize {
        // Through i32: a float-to-usize conversion costs several times the instructions.
        let cell = ((u * GUIDE as f32) as i32).clamp(0, GUIDE as i32 - 1) as usize;
        let mut j = self.guide[cell] as usize;
        while j < BINS - 1 && self.cdf[j + 1] <= u {
            j += 1;
        }
        j
    }

    /// Bin j's probability.
    pub fn weight(&self, j: usize) -> f32 {
        self.cdf[j + 1] - self.cdf[j]
    }

    /// A path's stratified wavelengths from one uniform number, with their densities.
    pub fn sample(&self, u: f32) -> Wavelengths {
        self.sample_binned(u).0
    }

    /// [`WavelengthDensity::sample`] and the bin each wavelength was drawn in.
    #[inline]
    pub fn sample_binned(&self, u: f32) -> (Wavelengths, [u8; N_WAVELENGTHS]) {
        let mut lambda = [0.0; N_WAVELENGTHS];
        let mut pdf = [0.0; N_WAVELENGTHS];
        let mut bins = [0u8; N_WAVELENGTHS];
        for k in 0..N_WAVELENGTHS {
            let uk = Wavelengths::stratum(u, k);
            let j = self.bin(uk);
            let within = ((uk - self.cdf[j]) * self.inverse_weight[j]).clamp(0.0, 1.0);
            let v = ((j as f32 + within) * (1.0 / BINS as f32)).min(1.0);
            let (l, p) = Wavelengths::warp_visible(v);
            lambda[k] = l;
            pdf[k] = p * self.pdf_scale[j];
            bins[k] = j as u8;
        }
        (Wavelengths { lambda, pdf }, bins)
    }
}

/// The bin of λ under the visible density.
pub fn visible_bin(lambda: f32) -> usize {
    ((Wavelengths::visible_cdf(lambda) * BINS as f32) as usize).min(BINS - 1)
}

/// The bins of the wavelengths [`Wavelengths::sample_visible`] draws from `u`: the
/// bins are equal slices of u, so learning needs no inverse warp (a learned density's
/// draw names its bins itself: [`WavelengthDensity::sample_binned`]).
#[inline]
pub fn visible_bins(u: f32) -> [u8; N_WAVELENGTHS] {
    std::array::from_fn(|k| {
        let uk = Wavelengths::stratum(u, k);
        // Through i32: a float-to-usize conversion costs several times the instructions.
        ((uk * BINS as f32) as i32).clamp(0, BINS as i32 - 1) as u8
    })
}

/// The colour signal per bin, summed over samples: each wavelength of a sample adds
/// |L(λ)|·‖cmf(λ)‖ / (4·pdf(λ)) to the bin it was drawn in, an unbiased estimate of the
/// bin's integral per sample whatever density drew the wavelengths.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Energy(pub [f32; BINS]);

impl Default for Energy {
    fn default() -> Self {
        Energy([0.0; BINS])
    }
}

impl Energy {
    /// A sample's radiance `l` at wavelengths `wl`, drawn in `bins`.
    #[inline]
    pub fn add(&mut self, l: &SampledSpectrum, wl: &Wavelengths, bins: [u8; N_WAVELENGTHS]) {
        for k in 0..N_WAVELENGTHS {
            if wl.pdf[k] > 0.0 && l.0[k] != 0.0 {
                let e = l.0[k].abs() * cmf_norm(wl.lambda[k]) / (N_WAVELENGTHS as f32 * wl.pdf[k]);
                if e.is_finite() {
                    self.0[bins[k] as usize % BINS] += e;
                }
            }
        }
    }
}

/// ‖cmf(λ)‖ interpolated between the CIE nodes (5 nm) of the norm, zero outside the
/// table: a third of the lookups and no root per wavelength.
#[inline]
fn cmf_norm(lambda: f32) -> f32 {
    static NORM: std::sync::LazyLock<[f32; cie::N_CMF]> = std::sync::LazyLock::new(|| {
        std::array::from_fn(|i| {
            let [x, y, z] = cie::cmf_node(i);
            (x * x + y * y + z * z).sqrt()
        })
    });
    let t = (lambda - cie::CMF_MIN) * 0.2;
    if !(t >= 0.0 && t <= (cie::N_CMF - 1) as f32) {
        return 0.0;
    }
    let i = (t as i32).min(cie::N_CMF as i32 - 2) as usize;
    let w = t - i as f32;
    let norm = &*NORM;
    norm[i] + w * (norm[i + 1] - norm[i])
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

    /// The guide table finds the binary search's bin, and a draw's bins are the bins its
    /// wavelengths fall in.
    #[test]
    fn drawn_bins_are_the_bins_of_the_wavelengths() {
        let mut e = [0.0; BINS];
        e[20] = 10.0;
        e[5] = 1.0;
        e[6] = 3.0;
        for mix in [0.5, 0.9] {
            let d = WavelengthDensity::from_energy(&e, mix).unwrap();
            let mut off = 0;
            for i in 0..20_000 {
                let u = (i as f32 + 0.37) / 20_000.0;
                assert_eq!(d.bin(u), WavelengthDensity::search(&d.cdf, u), "u = {u}");
                for (wl, bins) in [
                    d.sample_binned(u),
                    (Wavelengths::sample_visible(u), visible_bins(u)),
                ] {
                    for k in 0..N_WAVELENGTHS {
                        off += (bins[k] as usize != visible_bin(wl.lambda[k])) as usize;
                    }
                }
            }
            // Only a wavelength on a bin edge may round into its neighbour.
            assert!(off <= 8, "{off} of 160000 wavelengths in another bin");
        }
    }

    /// The interpolated norm is the norm of the interpolated CMFs to within 1% of the peak.
    #[test]
    fn cmf_norm_follows_the_cmfs() {
        for i in 0..4700 {
            let l = 360.0 + i as f32 * 0.1;
            let [x, y, z] = cie::cmf(l);
            let want = (x * x + y * y + z * z).sqrt();
            assert!(
                (cmf_norm(l) - want).abs() < 0.01 * 1.8,
                "{l}: {} vs {want}",
                cmf_norm(l)
            );
        }
        assert_eq!(cmf_norm(300.0), 0.0);
        assert_eq!(cmf_norm(900.0), 0.0);
        assert_eq!(cmf_norm(f32::NAN), 0.0);
    }

    #[test]
    fn bins_follow_the_cdf() {
        for j in 0..BINS {
            let (l, _) = Wavelengths::warp_visible((j as f32 + 0.5) / BINS as f32);
            assert_eq!(visible_bin(l), j);
        }
    }
}
