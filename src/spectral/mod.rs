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
/// The largest magnitude of a spectral value (radiance, intensity, reflectance, a matrix
/// entry) spektral accepts. The renderer computes in f32 (largest 3.4e38): a value is
/// multiplied by wavelength weights up to ~4300 (1/pdf at 830 nm), the colour matching
/// functions (up to 1.8) and path throughputs, and summed over a pixel's samples; 1e30
/// leaves room for all of that with up to ~10^7 samples per pixel.
pub const MAX_VALUE: f64 = 1e30;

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
