//! Mitsuba's `hair` BSDF as written: Chiang et al. 2016's fibre model, its absorption given
//! either by pigment concentrations or by an absorption coefficient.

use super::SpectrumDesc;

/// The parameters of Mitsuba's `hair`, as written (validated against Mitsuba's ranges).
#[derive(Clone, Debug, PartialEq)]
pub struct Hair {
    pub absorption: HairAbsorption,
    /// β_m ∈ [0, 1] (Mitsuba's `longitudinal_roughness`, default 0.3).
    pub longitudinal_roughness: f64,
    /// β_n ∈ [0, 1] (Mitsuba's `azimuthal_roughness`, default 0.3).
    pub azimuthal_roughness: f64,
    /// α, the tilt of the cuticle scales in degrees (Mitsuba's `scale_tilt`, default 2).
    pub scale_tilt: f64,
    /// Interior and exterior index (numbers; Mitsuba's names already looked up).
    pub int_ior: f64,
    pub ext_ior: f64,
}

/// How a `hair` absorbs inside the fibre (per unit of the fibre's radius).
#[derive(Clone, Debug, PartialEq)]
pub enum HairAbsorption {
    /// Eumelanin and pheomelanin concentrations (defaults 1.3 and 0.2): σ_a is their sum
    /// weighted by d'Eon et al. 2011's per-pigment RGB coefficients, upsampled as Mitsuba does.
    Pigments { eumelanin: f64, pheomelanin: f64 },
    /// `sigma_a` (a reflectance-like spectrum or texture, as Mitsuba reads it) times `scale`.
    SigmaA { sigma_a: SpectrumDesc, scale: f64 },
}
