//! The natural logarithm of the wavelength warp, four lanes at once (a path's eight
//! wavelengths take two passes).
//!
//! The visible-range warp takes one logarithm per wavelength; libm's `logf` was a call per
//! lane (~34 instructions each, 136 a camera sample). This one is four lanes in ~30 SSE2
//! instructions, and the scalar [`ln`] performs the same IEEE operations in the same order,
//! so both give the same bits (the warp's scalar and vector forms agree exactly).
//!
//! Method: x = 2^k · z with z in [√½, √2) (integer arithmetic on the bits), f = z − 1
//! (exact), s = f / (2 + f), and ln z = 2·atanh(s) = f − s·(f − T) with
//! T = s²·(2/3 + s²·(2/5 + s²·(2/7 + s²·2/9))) (|s| ≤ 0.1716: the series' remainder is below
//! 10⁻⁹); ln x = k·ln2_hi + (ln z + k·ln2_lo) with ln2_hi exact in 9 bits, so k·ln2_hi is
//! exact. Error: below 0.96 ulp of the result against the exact logarithm (measured over
//! every float of [2⁻⁸, 16), which holds the warp's range [0.0149, 12.97]; 94.6% of them
//! correctly rounded; the test below checks a stride of it). Only positive normal inputs
//! are supported: zero,
//! negatives, subnormals, infinities and NaN give meaningless numbers, so callers must pass
//! what the warp passes.

/// Bits of √½ rounded down: x's bits minus this, shifted, is k.
const SQRT_HALF_BITS: u32 = 0x3f35_04f3;
const LN2_HI: f32 = 355.0 / 512.0; // exact in 9 bits
const LN2_LO: f32 = -2.121_944_4e-4; // ln 2 − LN2_HI
const C3: f32 = 2.0 / 3.0;
const C5: f32 = 2.0 / 5.0;
const C7: f32 = 2.0 / 7.0;
const C9: f32 = 2.0 / 9.0;

/// ln x for a positive normal x (see the module's error bound).
#[inline]
pub fn ln(x: f32) -> f32 {
    let bits = x.to_bits();
    let tmp = bits.wrapping_sub(SQRT_HALF_BITS) as i32;
    let k = tmp >> 23;
    let z = f32::from_bits(bits.wrapping_sub((k << 23) as u32));
    let f = z - 1.0;
    let s = f / (f + 2.0);
    let s2 = s * s;
    let t = s2 * (C3 + s2 * (C5 + s2 * (C7 + s2 * C9)));
    let ln_z = f - s * (f - t);
    let kf = k as f32;
    kf * LN2_HI + (ln_z + kf * LN2_LO)
}

/// [`ln`] of four values, bit for bit.
#[inline]
pub fn ln4(x: [f32; 4]) -> [f32; 4] {
    #[cfg(target_arch = "x86_64")]
    {
        use std::arch::x86_64::*;
        // SAFETY: SSE2 is part of baseline x86-64; the array is 16 bytes, read and written
        // unaligned.
        unsafe {
            let v = _mm_loadu_ps(x.as_ptr());
            let bits = _mm_castps_si128(v);
            let tmp = _mm_sub_epi32(bits, _mm_set1_epi32(SQRT_HALF_BITS as i32));
            let k = _mm_srai_epi32::<23>(tmp);
            let z = _mm_castsi128_ps(_mm_sub_epi32(bits, _mm_slli_epi32::<23>(k)));
            let one = _mm_set1_ps(1.0);
            let f = _mm_sub_ps(z, one);
            let s = _mm_div_ps(f, _mm_add_ps(f, _mm_set1_ps(2.0)));
            let s2 = _mm_mul_ps(s, s);
            let mut p = _mm_add_ps(_mm_set1_ps(C7), _mm_mul_ps(s2, _mm_set1_ps(C9)));
            p = _mm_add_ps(_mm_set1_ps(C5), _mm_mul_ps(s2, p));
            p = _mm_add_ps(_mm_set1_ps(C3), _mm_mul_ps(s2, p));
            let t = _mm_mul_ps(s2, p);
            let ln_z = _mm_sub_ps(f, _mm_mul_ps(s, _mm_sub_ps(f, t)));
            let kf = _mm_cvtepi32_ps(k);
            let r = _mm_add_ps(
                _mm_mul_ps(kf, _mm_set1_ps(LN2_HI)),
                _mm_add_ps(ln_z, _mm_mul_ps(kf, _mm_set1_ps(LN2_LO))),
            );
            let mut out = [0.0f32; 4];
            _mm_storeu_ps(out.as_mut_ptr(), r);
            out
        }
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        x.map(ln)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// |ln(x) − ln_f64(x)| in units of the last place of the f32 result.
    fn ulps(x: f32) -> f64 {
        let exact = (x as f64).ln();
        let got = ln(x) as f64;
        let ulp = if exact == 0.0 {
            f32::MIN_POSITIVE as f64
        } else {
            let e = (exact.abs() as f32).to_bits() & 0x7f80_0000;
            f32::from_bits(e) as f64 * f32::EPSILON as f64
        };
        (got - exact).abs() / ulp
    }

    #[test]
    fn within_one_ulp_over_the_warps_range_and_beyond() {
        // Every 61st float of [2^-8, 16) (the warp's arguments lie in [0.0149, 12.97]),
        // plus the powers of two and their neighbours.
        let (lo, hi) = ((2.0f32).powi(-8).to_bits(), 16.0f32.to_bits());
        let mut worst = 0.0f64;
        let mut b = lo;
        while b < hi {
            let x = f32::from_bits(b);
            worst = worst.max(ulps(x));
            b += 61;
        }
        for e in -30..30 {
            let p = (2.0f32).powi(e);
            for x in [
                p,
                f32::from_bits(p.to_bits() - 1),
                f32::from_bits(p.to_bits() + 1),
            ] {
                worst = worst.max(ulps(x));
            }
        }
        assert!(worst < 1.0, "worst error {worst} ulp");
        assert_eq!(ln(1.0), 0.0);
    }

    #[test]
    fn vector_and_scalar_give_the_same_bits() {
        let mut b = 0.0149f32.to_bits();
        while b < 12.97f32.to_bits() {
            let x = [
                f32::from_bits(b),
                f32::from_bits(b + 17),
                f32::from_bits(b + 1001),
                f32::from_bits(b / 2 + 0x1fc0_0000),
            ];
            let v = ln4(x);
            for k in 0..4 {
                assert_eq!(v[k].to_bits(), ln(x[k]).to_bits(), "{}", x[k]);
            }
            b += 997;
        }
    }
}
