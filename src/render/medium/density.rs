//! POV-Ray's media densities at runtime: a coefficient (σt before `scale`, or an emission)
//! times the product of density textures read at the world point. Its largest value, the
//! majorant heterogeneous tracking needs, is bounded from the textures' entries: a pattern
//! blends its map's entries linearly, so it never exceeds the largest of them.

use super::super::texture::{Tex, TexCoord};
use crate::spectral::{SampledSpectrum, Spectrum, Wavelengths};
use glam::Vec3;

#[derive(Clone, Debug)]
pub struct DensityField {
    pub value: Spectrum,
    pub densities: Vec<Tex>,
}

impl DensityField {
    #[inline]
    pub fn eval(&self, p: Vec3, wl: &Wavelengths) -> SampledSpectrum {
        let mut s = self.value.eval(wl);
        let tc = TexCoord {
            p,
            ..Default::default()
        };
        for d in &self.densities {
            if s.is_black() {
                break;
            }
            s = s * d.eval(tc, wl);
        }
        s
    }

    /// An upper bound of the field over space and the visible wavelengths.
    pub fn max(&self) -> f32 {
        self.densities
            .iter()
            .fold(spectrum_max(&self.value), |m, d| m * tex_max(d))
    }
}

/// The largest value over 360–830 nm, from 1 nm steps with a margin for what lies between
/// (the curves here are smooth sigmoids or piecewise linear at whole nanometres).
fn spectrum_max(s: &Spectrum) -> f32 {
    if let Some(v) = s.is_constant() {
        return v.max(0.0);
    }
    (360..=830).map(|l| s.eval_at(l as f32)).fold(0.0, f32::max) * 1.001
}

fn tex_max(t: &Tex) -> f32 {
    match t {
        Tex::Uniform(s) => spectrum_max(s),
        Tex::Pattern(p) => p.entries.iter().map(tex_max).fold(0.0, f32::max),
        // Not made by bind for densities; a loose bound keeps tracking correct.
        _ => f32::INFINITY,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn product_of_densities_and_its_bound() {
        let f = DensityField {
            value: Spectrum::constant(2.0),
            densities: vec![
                Tex::Uniform(Spectrum::constant(0.5)),
                Tex::Uniform(Spectrum::constant(0.25)),
            ],
        };
        let wl = Wavelengths::sample_visible(0.3);
        assert_eq!(f.eval(Vec3::ZERO, &wl), SampledSpectrum::splat(0.25));
        assert_eq!(f.max(), 0.25);
    }
}
