//! Spectral core: the value types every ray carries (`Wavelengths`, `SampledSpectrum`),
//! colour-matching functions and colour spaces, and the spectra a scene can describe.
//!
//! The integrators only ever see `SampledSpectrum`s at the wavelengths of their
//! camera ray; the film turns those into XYZ (it owns colour).

mod ln;
mod sampled;
pub use sampled::{N_WAVELENGTHS, SampledSpectrum, Wavelengths};

pub mod bfc;
pub mod blackbody;
pub mod cie;
pub mod color;
pub mod colorimetry;
pub mod curve;
pub mod density;
pub mod glass;
pub mod jakob_hanika;
pub mod metals;
pub mod named;
pub mod rgb_table;
pub mod smits;

pub use curve::Spectrum;

/// The visible range Mitsuba samples and tabulates, in nm.
/// The largest magnitude of a spectral value (radiance, intensity, reflectance, a matrix
/// entry) spektral accepts. The renderer computes in f32 (largest 3.4e38): a value is
/// multiplied by wavelength weights up to ~4300 (1/pdf at 830 nm), the colour matching
/// functions (up to 1.8) and path throughputs, and summed over a pixel's samples; 1e30
/// leaves room for all of that with up to ~10^7 samples per pixel.
pub const MAX_VALUE: f64 = 1e30;

pub const LAMBDA_MIN: f32 = 360.0;
pub const LAMBDA_MAX: f32 = 830.0;

/// ⌊x⌋, bit for bit what `f32::floor` returns (−0.0, NaN and infinities included), without
/// its call: baseline x86-64 has no rounding instruction (SSE4.1's `roundss`), so
/// `f32::floor` is a libm call, a few percent of the render loop's instructions in table
/// lookups, texel and pixel indices.
#[inline(always)]
pub fn floor(x: f32) -> f32 {
    // |x| ≥ 2^23 is already an integer (and NaN, ±inf are their own floor).
    if !(x.abs() < 8_388_608.0) {
        return x;
    }
    let t = x as i32 as f32; // exact: |x| < 2^23
    (if t > x { t - 1.0 } else { t }).copysign(x)
}

/// ⌈x⌉, bit for bit what `f32::ceil` returns, without its call (see [`floor`]).
#[inline(always)]
pub fn ceil(x: f32) -> f32 {
    -floor(-x)
}

/// `floor(x) as i32` for every x (saturating, NaN → 0) without going through a float
/// floor: a pixel or table index needs the integer only, and this is half the work.
#[inline(always)]
pub fn floor_i32(x: f32) -> i32 {
    // The hardware truncation gives i32::MIN for NaN and out of range: any other result is
    // `x as i32` and the step below cannot overflow; only i32::MIN needs Rust's saturating
    // conversion (a third of the instructions for every pixel and table index).
    #[cfg(target_arch = "x86_64")]
    {
        use std::arch::x86_64::*;
        // SAFETY: SSE is part of baseline x86-64.
        let t = unsafe { _mm_cvttss_si32(_mm_set_ss(x)) };
        if t != i32::MIN {
            return t - ((t as f32) > x) as i32;
        }
    }
    let t = x as i32; // truncates toward zero, saturates, NaN → 0
    // Below zero a non-integer truncated up: step down once (saturating at i32::MIN).
    t.saturating_sub(((t as f32) > x) as i32)
}

/// `x as i32` (truncation toward zero, saturating, NaN → 0) with the saturation's fix-ups
/// only where the hardware truncation reports a NaN or an overflow (see [`floor_i32`]).
#[inline(always)]
pub fn trunc_i32(x: f32) -> i32 {
    #[cfg(target_arch = "x86_64")]
    {
        use std::arch::x86_64::*;
        // SAFETY: SSE is part of baseline x86-64.
        let t = unsafe { _mm_cvttss_si32(_mm_set_ss(x)) };
        if t != i32::MIN {
            return t;
        }
    }
    x as i32
}

/// `ceil(x) as i32` for every x (saturating, NaN → 0), see [`floor_i32`].
#[inline(always)]
pub fn ceil_i32(x: f32) -> i32 {
    #[cfg(target_arch = "x86_64")]
    {
        use std::arch::x86_64::*;
        // SAFETY: as in `floor_i32`. Here t < 2^31 − 1 (floats below 2^31 stop at
        // 2^31 − 128), so the step up cannot overflow either.
        let t = unsafe { _mm_cvttss_si32(_mm_set_ss(x)) };
        if t != i32::MIN {
            return t + ((t as f32) < x) as i32;
        }
    }
    let t = x as i32;
    t.saturating_add(((t as f32) < x) as i32)
}

/// a·b + c, fused when the target has FMA (then bit-identical to Mitsuba's table lookups);
/// otherwise plain arithmetic, since a software fused multiply-add costs more than the
/// lookup itself (the results differ by at most one ulp).
#[inline(always)]
pub(crate) fn fmadd(a: f32, b: f32, c: f32) -> f32 {
    if cfg!(target_feature = "fma") {
        a.mul_add(b, c)
    } else {
        a * b + c
    }
}

#[cfg(test)]
mod rounding_tests {
    /// `floor` and `ceil` give `f32::floor`'s and `f32::ceil`'s bits on the edge cases and
    /// on two million bit patterns spread over the whole f32 range; `floor_i32` and
    /// `ceil_i32` give what `floor(x) as i32` and `ceil(x) as i32` give (saturation at ±2^31
    /// and NaN included).
    #[test]
    fn floor_and_ceil_match_the_standard_library_bit_for_bit() {
        // and floor_i32/ceil_i32 match `floor(x) as i32`/`ceil(x) as i32` {
        let mut values = vec![
            0.0f32,
            -0.0,
            0.5,
            -0.5,
            1.0,
            -1.0,
            0.999_999_94,
            -0.999_999_94,
            8_388_607.5,
            -8_388_607.5,
            8_388_608.0,
            -8_388_609.0,
            2.5e9,
            -2.5e9,
            2_147_483_648.0,
            -2_147_483_648.0,
            2_147_483_520.0,
            -2_147_483_520.0,
            -2_147_483_904.0,
            f32::MIN_POSITIVE,
            -f32::MIN_POSITIVE,
            f32::MAX,
            f32::MIN,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::NAN,
        ];
        let mut state = 0x2545_f491_4f6c_dd1du64;
        for _ in 0..2_000_000 {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            values.push(f32::from_bits(state as u32));
        }
        for x in values {
            assert_eq!(
                super::floor(x).to_bits(),
                x.floor().to_bits(),
                "floor({x:e})"
            );
            assert_eq!(super::ceil(x).to_bits(), x.ceil().to_bits(), "ceil({x:e})");
            assert_eq!(super::floor_i32(x), x.floor() as i32, "floor_i32({x:e})");
            assert_eq!(super::ceil_i32(x), x.ceil() as i32, "ceil_i32({x:e})");
            assert_eq!(super::trunc_i32(x), x as i32, "trunc_i32({x:e})");
        }
    }
}
