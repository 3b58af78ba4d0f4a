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
    /// The image coordinates of a point in the projector's frame, if the image reaches it.
    pub fn local_uv(&self, local: Vec3) -> Option<Vec2> {
        if !(local.z > 0.0) {
            return None;
        }
        let (lx, ly) = (local.z * self.tan_half, local.z * self.tan_half_y);
        if local.x.abs() > lx || local.y.abs() > ly {
            return None;
        }
        Some(Vec2::new(
            0.5 - 0.5 * local.x / lx,
            0.5 - 0.5 * local.y / ly,
        ))
    }

    /// The unit direction from `p` to the pinhole and the value arriving along it.
    pub fn arriving(&self, p: Vec3, wl: &Wavelengths) -> Option<(Vec3, SampledSpectrum)> {
        let local = self.to_local.transform_point3(p);
        if !(local.z > 0.0) {
            return None;
        }
        let uv = self.local_uv(local)?;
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

#[cfg(test)]
mod tests {
    use super::*;

    /// uv and value of a bitmap-like projector against what Mitsuba 3.9.1 returned for
    /// flower.bmp (100×67, default 50 mm: fov_x 39.5415°) at local (0.1, 0.05, 1):
    /// uv (0.360897, 0.396192).
    #[test]
    fn uv_matches_mitsuba() {
        let tan_half = (0.5 * 39.5415f32.to_radians()).tan();
        let p = Projector {
            position: Vec3::ZERO,
            to_local: Affine3A::IDENTITY,
            axis: Vec3::Z,
            tan_half,
            tan_half_y: tan_half / (100.0 / 67.0),
            irradiance: Tex::constant(1.0),
            emission: Spectrum::constant(2.0),
        };
        let uv = p.local_uv(Vec3::new(0.1, 0.05, 1.0)).unwrap();
        assert!((uv - Vec2::new(0.360897, 0.396192)).length() < 2e-4, "{uv}");
        // Outside the image's height (but inside its width): nothing arrives.
        assert!(p.local_uv(Vec3::new(0.0, 0.3, 1.0)).is_none());
        // On the axis at z = 1 a facing surface receives π·E·scale.
        let wl = Wavelengths::sample_visible(0.3);
        let (_, v) = p.arriving(Vec3::new(0.0, 0.0, 1.0), &wl).unwrap();
        assert!((v.0[0] - 2.0 * std::f32::consts::PI).abs() < 1e-4);
    }
}
