//! Mitsuba's `directional`: parallel light from infinity along one direction. A delta in
//! direction: only next-event estimation sees it; shadow rays go to infinity, so like
//! `constant` it needs no more of the scene than "unoccluded".

use crate::spectral::{SampledSpectrum, Spectrum, Wavelengths};
use glam::Vec3;

#[derive(Clone, Debug)]
pub struct Directional {
    /// Unit direction the light travels in (world space).
    pub direction: Vec3,
    /// Irradiance on a surface facing the light.
    pub irradiance: Spectrum,
    /// Bounds the scene, for the point a shadow ray aims at.
    pub radius: f32,
}

impl Directional {
    pub fn irradiance(&self, wl: &Wavelengths) -> SampledSpectrum {
        self.irradiance.eval(wl)
    }
}
