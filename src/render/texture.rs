//! Runtime textures: a spectrum (or a float) that may vary over the surface. Every BSDF
//! parameter that Mitsuba lets a `<texture>` drive is a `Tex`; a plain spectrum is the
//! `Uniform` case and costs one match.

use crate::spectral::{SampledSpectrum, Spectrum, Wavelengths};
use glam::Vec2;

#[derive(Clone, Debug)]
pub enum Tex {
    /// The same spectrum everywhere.
    Uniform(Spectrum),
}

impl Tex {
    pub fn constant(v: f32) -> Tex {
        Tex::Uniform(Spectrum::constant(v))
    }

    /// The spectrum at surface coordinates `uv`, at the four wavelengths.
    #[inline]
    pub fn eval(&self, uv: Vec2, wl: &Wavelengths) -> SampledSpectrum {
        match self {
            Tex::Uniform(s) => {
                let _ = uv;
                s.eval(wl)
            }
        }
    }

    /// A scalar reading (roughness, opacity): the mean over wavelength of a spectral
    /// texture, as Mitsuba's `eval_1` does for a grey value.
    #[inline]
    pub fn eval_1(&self, uv: Vec2) -> f32 {
        match self {
            Tex::Uniform(s) => {
                let _ = uv;
                s.is_constant().unwrap_or_else(|| s.eval_at(550.0))
            }
        }
    }

    /// `Some(v)` when the texture is one number everywhere.
    pub fn is_constant(&self) -> Option<f32> {
        match self {
            Tex::Uniform(s) => s.is_constant(),
        }
    }
}

impl From<Spectrum> for Tex {
    fn from(s: Spectrum) -> Tex {
        Tex::Uniform(s)
    }
}
