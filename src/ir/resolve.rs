//! What a spectrum description stands for where it is used: the one place that turns an
//! `ir::SpectrumDesc` into a curve by its role (reflectance, emission, complex IOR). Both
//! the renderer's `bind` and the scene writers (which sometimes need the curve, e.g. to
//! average it into a POV colour) call it, so the meaning is decided once.

use super::{ConductorIor, SpectrumDesc};
use crate::diag::{Diagnostic, Result, Span};
use crate::spectral::colorimetry::Upsampling;
use crate::spectral::{Spectrum, metals, named, smits};

/// What a spectrum means where it is used.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Role {
    /// Bounded reflectance in [0, 1]: Jakob–Hanika sigmoid.
    Reflectance,
    /// Emission: RGB and floats are relative to D65, like Mitsuba's `d65`.
    Emission,
    /// η and k given as RGB (Mitsuba clamps these to reflectances).
    ComplexIor,
}

pub fn spectrum(
    d: &SpectrumDesc,
    role: Role,
    upsample: Upsampling,
    span: &Span,
    note: &mut dyn FnMut(String),
) -> Result<Spectrum> {
    use SpectrumDesc as S;
    Ok(match d {
        S::Uniform(v) => match role {
            Role::Emission => Spectrum::d65(*v as f32),
            _ => Spectrum::constant(*v as f32),
        },
        S::Rgb(rgb) => match role {
            Role::Reflectance => {
                if rgb.iter().any(|&c| !(0.0..=1.0).contains(&c)) {
                    return Err(Diagnostic::at(
                        span,
                        format!("reflectance RGB {rgb:?} is outside [0, 1]"),
                    ));
                }
                match upsample {
                    Upsampling::JakobHanika => Spectrum::srgb_reflectance(*rgb),
                    Upsampling::Smits => smits::smits_reflectance(*rgb),
                }
            }
            Role::Emission => Spectrum::srgb_emitter(*rgb),
            // Mitsuba 3.9 upsamples an RGB η or k like a reflectance, clamped to [0, 1]
            // (k = 3.9 becomes 1): do the same, so files render alike, and say so.
            Role::ComplexIor => {
                if rgb.iter().any(|&c| !(0.0..=1.0).contains(&c)) {
                    // One note per value, not per use: a scene that gives many conductors
                    // the same RGB η hears of it once (the render log drops repeats).
                    let _ = span;
                    note(format!(
                        "RGB {rgb:?} given as a conductor's η or k is clamped to [0, 1], as Mitsuba does; give a <spectrum> for physical values"
                    ));
                }
                Spectrum::srgb_reflectance(rgb.map(|c| c.clamp(0.0, 1.0)))
            }
        },
        S::Pointwise {
            wavelengths,
            values,
        } => Spectrum::pointwise(
            wavelengths.iter().map(|&x| x as f32).collect(),
            values.iter().map(|&x| x as f32).collect(),
        )
        .map_err(|e| {
            Diagnostic::at(span, e).with_hint(
                "wavelength:value pairs in ascending wavelength, each value at most 1e30 (spektral computes in 32-bit floats)",
            )
        })?,
        S::Blackbody { temperature } => Spectrum::blackbody(*temperature as f32),
        S::Texture(t) => {
            return Err(Diagnostic::at(
                t.span(),
                format!("a {} texture cannot be used here", t.plugin()),
            )
            .with_hint("one curve is needed here, and a texture varies over the surface"));
        }
        S::Named(name) => named::lookup(name)
            .ok_or_else(|| Diagnostic::at(span, format!("unknown named spectrum '{name}'")))?,
    })
}

/// The curve `d` stands for in `role`, Jakob–Hanika upsampled, notes dropped: for writers
/// that need the curve itself.
pub fn curve(d: &SpectrumDesc, role: Role, span: &Span) -> Result<Spectrum> {
    spectrum(d, role, Upsampling::default(), span, &mut |_| {})
}

/// A conductor's (η, k) curves: a preset's two (noted once when its data is extended to
/// cover 360–830 nm), or the explicit spectra as complex IORs.
pub fn conductor_ior(
    ior: &ConductorIor,
    upsample: Upsampling,
    span: &Span,
    note: &mut dyn FnMut(String),
) -> Result<(Spectrum, Spectrum)> {
    match ior {
        ConductorIor::Preset(material) => {
            let (eta, k) = metals::mitsuba_preset(material).ok_or_else(|| {
                Diagnostic::at(span, format!("unknown conductor preset '{material}'"))
            })?;
            if metals::preset_is_extended(material) {
                note(format!(
                    "conductor preset '{material}' ends inside 360–830 nm: extended by its nearest value"
                ));
            }
            Ok((eta, k))
        }
        ConductorIor::Explicit { eta, k } => Ok((
            spectrum(eta, Role::ComplexIor, upsample, span, note)?,
            spectrum(k, Role::ComplexIor, upsample, span, note)?,
        )),
    }
}

/// A conductor's (η, k) curves, Jakob–Hanika upsampled, notes dropped: for writers.
pub fn conductor_curves(ior: &ConductorIor, span: &Span) -> Result<(Spectrum, Spectrum)> {
    conductor_ior(ior, Upsampling::default(), span, &mut |_| {})
}
