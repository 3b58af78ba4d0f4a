//! Mitsuba's `spot`: a point light at the origin of its frame, shining along +z.
//!
//! Intensity is full within `beam_width` of the axis, falls linearly in *angle* to zero at
//! `cutoff_angle`, and is zero beyond (Mitsuba 3's falloff curve; there is no cos^n term).
//! An optional `texture` multiplies the intensity, read at uv = ½ + ½·(x, y)/(z·tan
//! cutoff_angle) of the local direction (Mitsuba 3.9.1's `direction_to_uv`).
//! It is a delta light: only next-event estimation sees it, and it is invisible to camera
//! and BSDF rays.

use crate::render::texture::Tex;
use crate::spectral::{SampledSpectrum, Spectrum, Wavelengths};
use glam::{Mat3, Vec2, Vec3};

#[derive(Clone, Debug)]
pub struct Spot {
    pub position: Vec3,
    /// World to light directions (the inverse of to_world's 3×3 part).
    pub to_local: Mat3,
    pub intensity: Spectrum,
    /// Radians.
    pub cutoff: f32,
    pub cos_cutoff: f32,
    pub cos_beam: f32,
    pub inv_transition: f32,
    /// tan(cutoff): the local x/z (y/z) that maps to u (v) = 1.
    pub uv_factor: f32,
    pub texture: Option<Tex>,
}

impl Spot {
    /// `cutoff_deg` ≥ `beam_deg` > 0 (checked by the front end).
    pub fn new(
        position: Vec3,
        to_local: Mat3,
        intensity: Spectrum,
        cutoff_deg: f32,
        beam_deg: f32,
    ) -> Spot {
        let cutoff = cutoff_deg.to_radians();
        let beam = beam_deg.to_radians();
        Spot {
            position,
            to_local,
            intensity,
            cutoff,
            cos_cutoff: cutoff.cos(),
            cos_beam: beam.cos(),
            inv_transition: 1.0 / (cutoff - beam),
            uv_factor: cutoff.tan(),
            texture: None,
        }
    }

    /// The falloff factor in [0, 1] for a unit direction leaving the light, in its local frame.
    pub fn falloff(&self, local: Vec3) -> f32 {
        let cos_theta = local.z;
        if !(cos_theta > self.cos_cutoff) {
            return 0.0;
        }
        if cos_theta >= self.cos_beam {
            1.0
        } else {
            ((self.cutoff - cos_theta.clamp(-1.0, 1.0).acos()) * self.inv_transition).max(0.0)
        }
    }

    /// Intensity toward `p` divided by the squared distance (irradiance on a surface facing
    /// the light), and the unit direction from `p` to the light.
    pub fn arriving(&self, p: Vec3, wl: &Wavelengths) -> Option<(Vec3, SampledSpectrum)> {
        let to = self.position - p;
        let dist2 = to.length_squared();
        if !(dist2 > 0.0) {
            return None;
        }
        let dir = to / dist2.sqrt();
        let local = (self.to_local * -dir).normalize_or_zero();
        let f = self.falloff(local);
        if f <= 0.0 {
            return None;
        }
        let mut value = self.intensity.eval(wl) * (f / dist2);
        if let Some(t) = &self.texture {
            value = value * t.eval(self.uv(local), wl);
        }
        Some((dir, value))
    }

    /// The texture coordinates of a direction leaving the light (local frame, inside the cone).
    pub fn uv(&self, l: Vec3) -> Vec2 {
        let k = 0.5 / (l.z * self.uv_factor);
        Vec2::new(0.5 + l.x * k, 0.5 + l.y * k)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A unit spot at the origin facing +z: cutoff 20°, beam width 15°.
    fn spot_20_15() -> Spot {
        Spot::new(
            Vec3::ZERO,
            Mat3::IDENTITY,
            Spectrum::constant(1.0),
            20.0,
            15.0,
        )
    }

    #[test]
    fn falloff_is_linear_in_angle() {
        let s = spot_20_15();
        let at = |deg: f32| {
            let t = deg.to_radians();
            s.falloff(Vec3::new(t.sin(), 0.0, t.cos()))
        };
        assert_eq!(at(0.0), 1.0);
        assert_eq!(at(14.9), 1.0);
        assert!((at(17.5) - 0.5).abs() < 1e-4, "{}", at(17.5));
        assert!((at(19.0) - 0.2).abs() < 1e-4);
        assert_eq!(at(20.5), 0.0);
        assert_eq!(s.falloff(Vec3::new(0.0, 0.0, -1.0)), 0.0);
    }

    /// Mitsuba 3.9.1's `direction_to_uv`: ½ + ½·(x, y)/(z·tan cutoff).
    #[test]
    fn texture_uv_spans_the_cutoff_cone() {
        let s = spot_20_15();
        let t = 20f32.to_radians().tan();
        let uv = s.uv(Vec3::new(0.1, 0.05, 1.0).normalize());
        assert!((uv - Vec2::new(0.5 + 0.05 / t, 0.5 + 0.025 / t)).length() < 1e-6);
        // The cone's edge along +x reaches u = 1.
        let e = 20f32.to_radians();
        assert!((s.uv(Vec3::new(e.sin(), 0.0, e.cos())).x - 1.0).abs() < 1e-5);
    }
}
