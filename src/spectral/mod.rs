//! Spectral core: the value types every ray carries (`Wavelengths`, `SampledSpectrum`),
//! colour-matching functions and colour spaces, and the spectra a scene can describe.
//!
//! The integrators only ever see `SampledSpectrum`s at the four wavelengths of their
//! camera ray; the film turns those into XYZ (it owns colour).

mod sampled;
pub use sampled::{N_WAVELENGTHS, SampledSpectrum, Wavelengths};

pub mod bfc;
pub mod blackbody;
pub mod cie;
pub mod color;
pub mod colorimetry;
pub mod curve;
pub mod glass;
pub mod jakob_hanika;
pub mod metals;
pub mod named;
pub mod rgb_table;
pub mod smits;

pub use curve::Spectrum;

/// The visible range Mitsuba samples and tabulates, in nm.
pub const LAMBDA_MIN: f32 = 360.0;
pub const LAMBDA_MAX: f32 = 830.0;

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
