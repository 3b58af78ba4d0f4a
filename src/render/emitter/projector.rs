//! Mitsuba's `projector` with a constant irradiance: a pinhole at the origin of its frame
//! projecting along +z through a square image plane at z = 1 (its texture is 1×1 pixels, so
//! the field of view is `fov_x` both ways). A delta position, reached by next-event
//! estimation only.
//!
//! As in Mitsuba, the value arriving at a point p (local coordinates x, y, z with z > 0 and
//! |x|, |y| ≤ z·tan(fov_x/2)) from the pinhole is π·E(λ)·D65(λ)·scale / (z²·cos θ), θ the
//! angle between the axis and the direction to p: a surface facing the projector at z = 1
//! then receives the same value everywhere on the image, whatever the field of view.

use crate::spectral::{SampledSpectrum, Spectrum, Wavelengths};
use glam::{Affine3A, Vec3};

#[derive(Clone, Debug)]
pub struct Projector {
    pub position: Vec3,
    /// World to the projector's frame.
    pub to_local: Affine3A,
    /// to_world's +z (not normalised, as in Mitsuba).
    pub axis: Vec3,
    /// tan(fov_x / 2).
    pub tan_half: f32,
    pub irradiance: Spectrum,
    /// D65 times scale.
    pub d65: Spectrum,
}

impl Projector {
    /// The unit direction from `p` to the pinhole and the value arriving along it.
    pub fn arriving(&self, p: Vec3, wl: &Wavelengths) -> Option<(Vec3, SampledSpectrum)> {
        let local = self.to_local.transform_point3(p);
        if !(local.z > 0.0) {
            return None;
        }
        let lim = local.z * self.tan_half;
        if local.x.abs() > lim || local.y.abs() > lim {
            return None;
        }
        let to = self.position - p;
        let dist = to.length();
        if !(dist > 0.0) {
            return None;
        }
        let dir = to / dist;
        let cos = -self.axis.dot(dir);
        if !(cos > 0.0) {
            return None;
        }
        let k = std::f32::consts::PI / (local.z * local.z * cos);
        Some((dir, self.irradiance.eval(wl) * self.d65.eval(wl) * k))
    }
}
