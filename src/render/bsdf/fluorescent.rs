//! `fluorescent` (a re-radiating Lambertian surface) as a BSDF: everywhere but in the
//! path integrator, which changes the wavelength at it instead (`Bsdf::fluorescence`,
//! render/path.rs), it is the diffuse surface of its matrix's diagonal reflectance.

use super::diffuse::Diffuse;
use crate::spectral::bfc::Reradiation;
use crate::spectral::{SampledSpectrum, Wavelengths};

/// `Bsdf::Fluorescent` at the wavelengths `wl` as every integrator but `path` sees it: a
/// Lambertian surface whose albedo is the re-radiation matrix's diagonal.
pub fn at(matrix: &Reradiation, wl: &Wavelengths) -> Diffuse {
    Diffuse {
        reflectance: SampledSpectrum::from_lanes(&wl.lambda, |l| matrix.reflectance(l)),
    }
}
