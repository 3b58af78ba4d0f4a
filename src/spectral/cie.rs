//! CIE 1931 2° colour matching functions and the CIE D65 illuminant, tabulated at 5 nm
//! and linearly interpolated exactly the way Mitsuba 3's `scalar_spectral` film does.
//!
//! Table values: CIE 1931 2° observer (via colour-science 0.4.7, every 5th nm of the 1 nm
//! table) and CIE standard illuminant D65 (300–830 nm). Checked against
//! `mitsuba.cie1931_xyz` (3.9.1): bit-identical at the nodes and (with the fused
//! multiply-add below) at 20 000 random wavelengths.

use super::{N_WAVELENGTHS, SampledSpectrum, Wavelengths};
use glam::Vec4;

/// Number of 5 nm nodes over 360..=830 nm.
pub const N_CMF: usize = 95;
/// First and last CMF node (nm).
pub const CMF_MIN: f32 = 360.0;
pub const CMF_MAX: f32 = 830.0;

/// Mitsuba's normaliser of the film's XYZ (hard-coded; it is *not* ∫ȳ over this table,
/// which is ≈106.857).
pub const CIE_Y_INTEGRAL: f32 = 106.750_259_399_414_062_5;

/// Mitsuba divides its D65 table by this so that the D65 emitter has unit luminance.
pub const D65_NORMALIZATION: f32 = 98.997_417_518_762_55;

/// Number of 5 nm D65 nodes over 300..=830 nm.
pub const N_D65: usize = 107;
pub const D65_MIN: f32 = 300.0;
pub const D65_MAX: f32 = 830.0;

#[rustfmt::skip]
const CMF_X: [f32; N_CMF] = [
    0.0001299, 0.0002321, 0.0004149, 0.0007416, 0.001368, 0.002236,
    0.004243, 0.00765, 0.01431, 0.02319, 0.04351, 0.07763,
    0.13438, 0.21477, 0.2839, 0.3285, 0.34828, 0.34806,
    0.3362, 0.3187, 0.2908, 0.2511, 0.19536, 0.1421,
    0.09564, 0.05795001, 0.03201, 0.0147, 0.0049, 0.0024,
    0.0093, 0.0291, 0.06327, 0.1096, 0.1655, 0.2257499,
    0.2904, 0.3597, 0.4334499, 0.5120501, 0.5945, 0.6784,
    0.7621, 0.8425, 0.9163, 0.9786, 1.0263, 1.0567,
    1.0622, 1.0456, 1.0026, 0.9384, 0.8544499, 0.7514,
    0.6424, 0.5419, 0.4479, 0.3608, 0.2835, 0.2187,
    0.1649, 0.1212, 0.0874, 0.0636, 0.04677, 0.0329,
    0.0227, 0.01584, 0.01135916, 0.008110916, 0.005790346, 0.004109457,
    0.002899327, 0.00204919, 0.001439971, 0.0009999493, 0.0006900786, 0.0004760213,
    0.0003323011, 0.0002348261, 0.0001661505, 0.000117413, 8.307527e-05, 5.870652e-05,
    4.150994e-05, 2.935326e-05, 2.067383e-05, 1.455977e-05, 1.025398e-05, 7.221456e-06,
    5.085868e-06, 3.581652e-06, 2.522525e-06, 1.776509e-06, 1.251141e-06,
];

const CMF_Y: [f32; N_CMF] = [
    3.917e-06, 6.965e-06, 1.239e-05, 2.202e-05, 3.9e-05, 6.4e-05, 0.00012, 0.000217, 0.000396,
    0.00064, 0.00121, 0.00218, 0.004, 0.0073, 0.0116, 0.01684, 0.023, 0.0298, 0.038, 0.048, 0.06,
    0.0739, 0.09098, 0.1126, 0.13902, 0.1693, 0.20802, 0.2586, 0.323, 0.4073, 0.503, 0.6082, 0.71,
    0.7932, 0.862, 0.9148501, 0.954, 0.9803, 0.9949501, 1.0, 0.995, 0.9786, 0.952, 0.9154, 0.87,
    0.8163, 0.757, 0.6949, 0.631, 0.5668, 0.503, 0.4412, 0.381, 0.321, 0.265, 0.217, 0.175, 0.1382,
    0.107, 0.0816, 0.061, 0.04458, 0.032, 0.0232, 0.017, 0.01192, 0.00821, 0.005723, 0.004102,
    0.002929, 0.002091, 0.001484, 0.001047, 0.00074, 0.00052, 0.0003611, 0.0002492, 0.0001719,
    0.00012, 8.48e-05, 6e-05, 4.24e-05, 3e-05, 2.12e-05, 1.499e-05, 1.06e-05, 7.4657e-06,
    5.2578e-06, 3.7029e-06, 2.6078e-06, 1.8366e-06, 1.2934e-06, 9.1093e-07, 6.4153e-07, 4.5181e-07,
];

const CMF_Z: [f32; N_CMF] = [
    0.0006061,
    0.001086,
    0.001946,
    0.003486,
    0.006450001,
    0.01054999,
    0.02005001,
    0.03621,
    0.06785001,
    0.1102,
    0.2074,
    0.3713,
    0.6456,
    1.0390501,
    1.3856,
    1.62296,
    1.74706,
    1.7826,
    1.77211,
    1.7441,
    1.6692,
    1.5281,
    1.28764,
    1.0419,
    0.8129501,
    0.6162,
    0.46518,
    0.3533,
    0.272,
    0.2123,
    0.1582,
    0.1117,
    0.07824999,
    0.05725001,
    0.04216,
    0.02984,
    0.0203,
    0.0134,
    0.008749999,
    0.005749999,
    0.0039,
    0.002749999,
    0.0021,
    0.0018,
    0.001650001,
    0.0014,
    0.0011,
    0.001,
    0.0008,
    0.0006,
    0.00034,
    0.00024,
    0.00019,
    0.0001,
    4.999999e-05,
    3e-05,
    2e-05,
    1e-05,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
];

#[rustfmt::skip]
const D65_TABLE: [f32; N_D65] = [
    0.0341, 1.6643, 3.2945, 11.7652, 20.236, 28.6447, 37.0535, 38.5011,
    39.9488, 42.4302, 44.9117, 45.775, 46.6383, 49.3637, 52.0891, 51.0323,
    49.9755, 52.3118, 54.6482, 68.7015, 82.7549, 87.1204, 91.486, 92.4589,
    93.4318, 90.057, 86.6823, 95.7736, 104.865, 110.936, 117.008, 117.41,
    117.812, 116.336, 114.861, 115.392, 115.923, 112.367, 108.811, 109.082,
    109.354, 108.578, 107.802, 106.296, 104.79, 106.239, 107.689, 106.047,
    104.405, 104.225, 104.046, 102.023, 100.0, 98.1671, 96.3342, 96.0611,
    95.788, 92.2368, 88.6856, 89.3459, 90.0062, 89.8026, 89.5991, 88.6489,
    87.6987, 85.4936, 83.2886, 83.4939, 83.6992, 81.863, 80.0268, 80.1207,
    80.2146, 81.2462, 82.2778, 80.281, 78.2842, 74.0027, 69.7213, 70.6652,
    71.6091, 72.979, 74.349, 67.9765, 61.604, 65.7448, 69.8856, 72.4863,
    75.087, 69.3398, 63.5927, 55.0054, 46.4182, 56.6118, 66.8054, 65.0941,
    63.3828, 63.8434, 64.304, 61.8779, 59.4519, 55.7054, 51.959, 54.6998,
    57.4406, 58.8765, 60.3125,
];

/// Linear interpolation on a regular 5 nm grid starting at `lo`, as Mitsuba does it:
/// t = (λ − lo)·0.2, i = clamp(⌊t⌋, 0, n−2), w1 = t − i, value = fma(1 − w1, v[i], w1·v[i+1]).
#[inline]
fn lerp5(table: &[f32], lo: f32, lambda: f32) -> (usize, f32, f32) {
    let t = (lambda - lo) * 0.2;
    // ⌊t⌋ clamped to [0, n−2]: truncation toward zero is the floor for t ≥ 0 and gives 0
    // for t in (−1, 0), `as` saturates and turns NaN into 0 (an i32, not a usize: the
    // float-to-u64 conversion costs four times the instructions on x86-64).
    let i = super::trunc_i32(t).clamp(0, table.len() as i32 - 2) as usize;
    let w1 = t - i as f32;
    (i, 1.0 - w1, w1)
}

/// The CIE 1931 2° colour matching functions (x̄, ȳ, z̄) at `lambda` nm; zero outside
/// 360–830 nm (and for NaN).
#[inline]
pub fn cmf(lambda: f32) -> [f32; 3] {
    if !(CMF_MIN..=CMF_MAX).contains(&lambda) {
        return [0.0; 3];
    }
    let (i, w0, w1) = lerp5(&CMF_Y, CMF_MIN, lambda);
    [
        super::fmadd(w0, CMF_X[i], w1 * CMF_X[i + 1]),
        super::fmadd(w0, CMF_Y[i], w1 * CMF_Y[i + 1]),
        super::fmadd(w0, CMF_Z[i], w1 * CMF_Z[i + 1]),
    ]
}

/// The tabulated CMF node `i` (λ = 360 + 5i nm).
pub fn cmf_node(i: usize) -> [f32; 3] {
    [CMF_X[i], CMF_Y[i], CMF_Z[i]]
}

/// CIE D65 relative spectral power (100 at 560 nm) at `lambda` nm, linear between the
/// 5 nm nodes over 300–830 nm, zero outside. Not normalised: divide by
/// [`D65_NORMALIZATION`] for Mitsuba's `d65` spectrum. (Mitsuba's `d65` plugin itself is
/// also zero below 360 nm; spectral rendering never asks there.)
#[inline]
pub fn d65(lambda: f32) -> f32 {
    if !(D65_MIN..=D65_MAX).contains(&lambda) {
        return 0.0;
    }
    let (i, w0, w1) = lerp5(&D65_TABLE, D65_MIN, lambda);
    super::fmadd(w0, D65_TABLE[i], w1 * D65_TABLE[i + 1])
}

/// D65 divided by [`D65_NORMALIZATION`] on the 95 nodes of 360..=830 nm, each node divided
/// in f64 and rounded to f32: this is the table Mitsuba's `d65` spectrum interpolates.
const D65_NORMALIZED_TABLE: [f32; N_CMF] = {
    let mut t = [0.0f32; N_CMF];
    let first = ((CMF_MIN - D65_MIN) / 5.0) as usize;
    let mut i = 0;
    while i < N_CMF {
        t[i] = (D65_TABLE[first + i] as f64 / D65_NORMALIZATION_F64) as f32;
        i += 1;
    }
    t
};
const D65_NORMALIZATION_F64: f64 = 98.997_417_518_762_55;

/// Mitsuba's `d65` spectrum: D65(λ)/[`D65_NORMALIZATION`], linear between the 5 nm nodes,
/// zero outside 360–830 nm. Bit-identical to Mitsuba 3.9.1's (normalises the nodes, then
/// interpolates; differs from `d65(λ)/D65_NORMALIZATION` by an ulp at most).
#[inline]
pub fn d65_normalized(lambda: f32) -> f32 {
    if !(CMF_MIN..=CMF_MAX).contains(&lambda) {
        return 0.0;
    }
    let (i, w0, w1) = lerp5(&D65_NORMALIZED_TABLE, CMF_MIN, lambda);
    super::fmadd(
        w0,
        D65_NORMALIZED_TABLE[i],
        w1 * D65_NORMALIZED_TABLE[i + 1],
    )
}

/// [`d65_normalized`] at a path's wavelengths, their table positions found four at once
/// (the same bits lane by lane).
#[inline(always)]
pub fn d65_normalized_lanes(lambda: &[f32; N_WAVELENGTHS]) -> [f32; N_WAVELENGTHS] {
    let mut out = [0.0; N_WAVELENGTHS];
    for c in 0..N_WAVELENGTHS / 4 {
        let quad: [f32; 4] = std::array::from_fn(|j| lambda[4 * c + j]);
        let (index, w0, w1) = lerp5_x4(Vec4::from_array(quad));
        let (w0, w1) = (w0.to_array(), w1.to_array());
        for k in 0..4 {
            if (CMF_MIN..=CMF_MAX).contains(&quad[k]) {
                let i = index[k];
                out[4 * c + k] = super::fmadd(
                    w0[k],
                    D65_NORMALIZED_TABLE[i],
                    w1[k] * D65_NORMALIZED_TABLE[i + 1],
                );
            }
        }
    }
    out
}

/// The film's estimate of XYZ from one spectral sample: the mean over the
/// wavelengths of cmf(λ_i)·s_i/pdf_i, divided by [`CIE_Y_INTEGRAL`]. Terminated
/// wavelengths (pdf 0) contribute nothing.
#[inline(always)]
pub fn spectrum_to_xyz(s: SampledSpectrum, wl: &Wavelengths) -> [f32; 3] {
    let w = wl.weights();
    // x̄, ȳ, z̄ as the lanes of one vector: each lane computes what `cmf` and the sum over
    // wavelengths compute for its component, in the same order (the same bits); the
    // wavelengths' table positions are found four at once.
    let mut xyz = Vec4::ZERO;
    for c in 0..N_WAVELENGTHS / 4 {
        let quad: [f32; 4] = std::array::from_fn(|j| wl.lambda[4 * c + j]);
        let (index, w0, w1) = lerp5_x4(Vec4::from_array(quad));
        let (w0, w1) = (w0.to_array(), w1.to_array());
        for k in 0..4 {
            let i = 4 * c + k;
            if w[i] != 0.0 {
                let c = if (CMF_MIN..=CMF_MAX).contains(&quad[k]) {
                    cmf_lerp(index[k], w0[k], w1[k])
                } else {
                    Vec4::ZERO
                };
                let v = s[i] * w[i];
                xyz += c * Vec4::splat(v);
            }
        }
    }
    let norm = 1.0 / (super::N_WAVELENGTHS as f32 * CIE_Y_INTEGRAL);
    let xyz = xyz * Vec4::splat(norm);
    [xyz.x, xyz.y, xyz.z]
}

/// The CMF nodes as (x̄, ȳ, z̄, 0) vectors.
static CMF_XYZ0: [Vec4; N_CMF] = {
    let mut t = [Vec4::ZERO; N_CMF];
    let mut i = 0;
    while i < N_CMF {
        t[i] = Vec4::new(CMF_X[i], CMF_Y[i], CMF_Z[i], 0.0);
        i += 1;
    }
    t
};

/// [`cmf`] as a vector (x̄, ȳ, z̄, 0), lane for lane the same bits (what
/// `spectrum_to_xyz` computes per wavelength, kept for the tests).
#[cfg(test)]
fn cmf_xyz0(lambda: f32) -> Vec4 {
    if !(CMF_MIN..=CMF_MAX).contains(&lambda) {
        return Vec4::ZERO;
    }
    let (i, w0, w1) = lerp5(&CMF_Y, CMF_MIN, lambda);
    cmf_lerp(i, w0, w1)
}

/// The CMF vector between nodes `i` and `i + 1` with weights `w0`, `w1`.
#[inline(always)]
fn cmf_lerp(i: usize, w0: f32, w1: f32) -> Vec4 {
    let (a, b) = (CMF_XYZ0[i], CMF_XYZ0[i + 1]);
    if cfg!(target_feature = "fma") {
        Vec4::splat(w0).mul_add(a, Vec4::splat(w1) * b)
    } else {
        Vec4::splat(w0) * a + Vec4::splat(w1) * b
    }
}

/// [`lerp5`] on the CMF grid for four wavelengths at once: lane k is what `lerp5` gives for
/// `lambda[k]` whenever that lies in 360–830 nm (other lanes are left for the caller to
/// skip; their index is still in the table). In range t = (λ − 360)·0.2 lies in [0, 94],
/// where truncation is the floor and needs no saturation.
#[inline(always)]
fn lerp5_x4(lambda: Vec4) -> ([usize; 4], Vec4, Vec4) {
    let t = (lambda - Vec4::splat(CMF_MIN)) * Vec4::splat(0.2);
    let last = N_CMF as i32 - 2;
    #[cfg(target_arch = "x86_64")]
    let found = {
        use std::arch::x86_64::*;
        // SAFETY: SSE2 is part of baseline x86-64.
        // (Out-of-range lanes, NaN or far outside the table, convert to i32::MIN: the
        // clamp keeps their index inside the table too.)
        unsafe {
            let i = _mm_cvttps_epi32(t.into());
            let i = _mm_andnot_si128(_mm_cmpgt_epi32(_mm_setzero_si128(), i), i);
            let hi = _mm_set1_epi32(last);
            let over = _mm_cmpgt_epi32(i, hi);
            let i = _mm_or_si128(_mm_andnot_si128(over, i), _mm_and_si128(over, hi));
            let w1 = t - Vec4::from(_mm_cvtepi32_ps(i));
            let i = std::mem::transmute::<__m128i, [i32; 4]>(i);
            let index = [i[0] as usize, i[1] as usize, i[2] as usize, i[3] as usize];
            (index, Vec4::ONE - w1, w1)
        }
    };
    #[cfg(not(target_arch = "x86_64"))]
    let found = {
        let i = t.to_array().map(|t| (t as i32).clamp(0, last));
        let w1 = t - Vec4::from_array(i.map(|i| i as f32));
        (i.map(|i| i as usize), Vec4::ONE - w1, w1)
    };
    found
}

/// The film's estimate of Y for the spectrum 1 everywhere, over a stratified grid of `n`
/// visible-range wavelength samples (for tests).
#[cfg(test)]
pub(super) fn mean_y_of_unit_spectrum(n: usize) -> f64 {
    let mut y = 0.0f64;
    for j in 0..n {
        let wl = Wavelengths::sample_visible((j as f32 + 0.5) / n as f32);
        y += spectrum_to_xyz(SampledSpectrum::ONE, &wl)[1] as f64;
    }
    y / n as f64
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The vector CMF is the scalar one, lane for lane, between and outside the nodes.
    #[test]
    fn vector_cmf_is_the_scalar_cmf() {
        let mut l = 355.0f32;
        while l < 835.0 {
            let v = cmf_xyz0(l);
            let c = cmf(l);
            assert_eq!(
                [v.x, v.y, v.z].map(f32::to_bits),
                c.map(f32::to_bits),
                "{l}"
            );
            assert_eq!(v.w, 0.0);
            l += 0.37;
        }
        assert_eq!(cmf_xyz0(f32::NAN), Vec4::ZERO);
    }

    /// Four wavelengths' positions at once are each one's `lerp5`, bit for bit, at the
    /// nodes, the ends and between; lanes out of range keep an index inside the table.
    #[test]
    fn four_lerps_are_four_scalar_lerps() {
        let mut l = 360.0f32;
        while l <= 830.0 {
            let lanes = [
                l,
                830.0,
                360.0 + 5.0 * ((l as i32) % 94) as f32,
                (l + 237.3).min(830.0),
            ];
            let (i, w0, w1) = lerp5_x4(Vec4::from_array(lanes));
            for k in 0..4 {
                let (si, sw0, sw1) = lerp5(&CMF_Y, CMF_MIN, lanes[k]);
                assert_eq!(
                    (i[k], w0[k].to_bits(), w1[k].to_bits()),
                    (si, sw0.to_bits(), sw1.to_bits()),
                    "{}",
                    lanes[k]
                );
            }
            l += 0.173;
        }
        let (i, _, _) = lerp5_x4(Vec4::new(f32::NAN, -1e30, 1e30, 100.0));
        assert!(i.iter().all(|&i| i <= N_CMF - 2), "{i:?}");
    }

    /// D65 at a path's wavelengths is D65 at each, bit for bit, in range and out of it.
    #[test]
    fn lane_d65_lookups_are_scalar_lookups() {
        let mut l = 350.0f32;
        while l <= 840.0 {
            let edge = [l, 360.0, 830.0, f32::NAN, 829.9, l + 1.0, 359.0, 1e30];
            let lanes: [f32; N_WAVELENGTHS] = std::array::from_fn(|k| edge[k % edge.len()]);
            let v = d65_normalized_lanes(&lanes);
            for k in 0..N_WAVELENGTHS {
                assert_eq!(
                    v[k].to_bits(),
                    d65_normalized(lanes[k]).to_bits(),
                    "{}",
                    lanes[k]
                );
            }
            l += 0.29;
        }
    }

    #[test]
    fn nodes_are_the_table() {
        assert_eq!(cmf(360.0), [0.0001299, 3.917e-06, 0.0006061]);
        assert_eq!(cmf(555.0), [0.5120501, 1.0, 0.005749999]);
        assert_eq!(cmf(830.0), [1.251141e-06, 4.5181e-07, 0.0]);
        for i in 0..N_CMF {
            assert_eq!(cmf(360.0 + 5.0 * i as f32), cmf_node(i), "node {i}");
        }
    }

    /// Bit for bit where the target fuses multiply-adds like Mitsuba; otherwise within one
    /// ulp (see `fmadd`).
    #[test]
    fn matches_mitsuba_between_nodes_bit_for_bit() {
        let ulps = |a: f32, b: f32| (a.to_bits() as i64 - b.to_bits() as i64).abs();
        let allowed = if cfg!(target_feature = "fma") { 0 } else { 1 };
        // mitsuba 3.9.1 scalar_spectral, mi.cie1931_xyz(λ) as float32.
        for (l, want) in [
            (362.5, [0.00018100001, 5.441e-06, 0.00084605]),
            (557.3, [0.54997694, 0.9977, 0.004899001]),
            (701.17, [0.010599067, 0.0038275167, 0.0]),
            (829.9, [1.2616466e-06, 4.5560375e-07, 0.0]),
        ] {
            let got = cmf(l);
            for c in 0..3 {
                assert!(
                    ulps(got[c], want[c]) <= allowed,
                    "{l} nm: {got:?} vs Mitsuba {want:?}"
                );
            }
        }
    }

    #[test]
    fn zero_outside_the_range() {
        assert_eq!(cmf(359.999), [0.0; 3]);
        assert_eq!(cmf(830.001), [0.0; 3]);
        assert_eq!(cmf(f32::NAN), [0.0; 3]);
        assert_eq!(d65(299.9), 0.0);
        assert_eq!(d65(830.1), 0.0);
    }

    #[test]
    fn y_integral_of_the_table_is_not_mitsubas_constant() {
        // Trapezoid over the 5 nm table (exact for the linear interpolant).
        let s: f64 = (0..N_CMF - 1)
            .map(|i| 2.5 * (CMF_Y[i] as f64 + CMF_Y[i + 1] as f64))
            .sum();
        assert!((s - 106.857).abs() < 1e-3, "{s}");
        assert!((s / CIE_Y_INTEGRAL as f64 - 1.0010).abs() < 1e-4);
    }

    #[test]
    fn d65_matches_mitsuba() {
        // Mitsuba 3.9.1 `d65` spectrum value × 98.99741751876255 at the nodes.
        assert_eq!(d65(560.0), 100.0);
        assert_eq!(d65(360.0), 46.6383);
        assert_eq!(d65(830.0), 60.3125);
        assert_eq!(d65(300.0), 0.0341);
        assert!((d65(362.5) - 48.001).abs() < 1e-5);
        // mitsuba d65.eval at these λ (already normalised), bit for bit
        assert_eq!(d65_normalized(557.3), 1.0211622);
        assert_eq!(d65_normalized(701.17), 0.72658116);
        assert_eq!(d65_normalized(360.0), 0.471_106_26);
        assert_eq!(d65_normalized(830.0), 0.609_233_1);
        assert_eq!(d65_normalized(362.5), 0.484_871_27);
        assert_eq!(d65_normalized(359.9), 0.0);
        assert_eq!(d65_normalized(830.1), 0.0);
        for i in 0..=470 {
            let l = 360.0 + i as f32;
            let a = d65_normalized(l);
            let b = d65(l) / D65_NORMALIZATION;
            assert!((a - b).abs() <= 3e-7 * b, "{l}");
        }
    }

    #[test]
    fn xyz_of_a_unit_spectrum() {
        // Exact quadrature over all wavelengths with weight 1/pdf = 470/4 nm... use a
        // fine stratified grid of the visible-range sampler.
        let y = mean_y_of_unit_spectrum(20_000);
        assert!((y - 1.0010).abs() < 2e-4, "{y}");
    }

    #[test]
    fn terminated_wavelengths_contribute_nothing() {
        let mut wl = Wavelengths::sample_visible(0.3);
        let mut s = SampledSpectrum::splat(7.0);
        s.0[0] = 1.0;
        wl.terminate_secondary();
        let xyz = spectrum_to_xyz(s, &wl);
        let c = cmf(wl.lambda[0]);
        let w = 1.0 / wl.pdf[0];
        for k in 0..3 {
            let expect = c[k] * w / (N_WAVELENGTHS as f32 * CIE_Y_INTEGRAL);
            assert!(
                (xyz[k] - expect).abs() <= 1e-6 * expect.abs().max(1e-6),
                "{k}"
            );
        }
    }
}
