//! Mitsuba's `projector`: a pinhole at the origin of its frame projecting along +z an image
//! on the plane z = 1, `fov_x` wide and as high as the image's aspect ratio says (a
//! constant irradiance is a 1×1 image). A delta position, reached by next-event estimation
//! only.
//!
//! As in Mitsuba, the value arriving at a point p (local coordinates x, y, z with z > 0,
//! |x| ≤ z·tan(fov_x/2), |y| ≤ z·tan(fov_x/2)/aspect) from the pinhole is
//! π·E(uv, λ)·S(λ) / (z²·cos θ), θ the angle between the axis and the direction to p, uv =
//! ½ − ½·(x/(z·tan_x), y/(z·tan_y)) (Mitsuba's perspective mapping: u grows toward local
//! −x), and S = D65·scale for a uniform irradiance, scale alone for a bitmap (Mitsuba
//! 3.9.1 multiplies a bitmap's upsampled texels by no illuminant). A surface facing the
//! projector at z = 1 then receives the image's value, whatever the field of view.

use crate::render::texture::Tex;
use crate::spectral::{SampledSpectrum, Spectrum, Wavelengths};
use glam::{Affine3A, Vec2, Vec3};

#[derive(Clone, Debug)]
pub struct Projector {
    pub position: Vec3,
    /// World to the projector's frame.
    pub to_local: Affine3A,
    /// to_world's +z (not normalised, as in Mitsuba).
    pub axis: Vec3,
    /// tan(fov_x / 2).
    pub tan_half: f32,
    /// tan_half / aspect (width / height of the image).
    pub tan_half_y: f32,
    pub irradiance: Tex,
    /// D65 times scale (uniform irradiance), or scale (bitmap).
    pub emission: Spectrum,
}

impl Projector {
    /// The unit direction from `p` to the pinhole and the value arriving along it.
    pub fn arriving(&self, p: Vec3, wl: &Wavelengths) -> Option<(Vec3, SampledSpectrum)> {
        let local = self.to_local.transform_point3(p);
        if !(local.z > 0.0) {
            return None;
        }
        let (lx, ly) = (local.z * self.tan_half, local.z * self.tan_half_y);
        if local.x.abs() > lx || local.y.abs() > ly {
            return None;
        }
        let uv = Vec2::new(0.5 - 0.5 * local.x / lx, 0.5 - 0.5 * local.y / ly);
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
        Some((
            dir,
            self.irradiance.eval(uv, wl) * self.emission.eval(wl) * k,
        ))
    }
}
