//! The perspective (pinhole) camera. Camera space follows Mitsuba: +z forward, +y up, +x
//! toward the image's left; film position (0,0) is the top-left corner.

use crate::geometry::Ray;
use glam::{Affine3A, Vec2, Vec3, Vec3A};

#[derive(Clone, Debug)]
pub struct PerspectiveCamera {
    to_world: Affine3A,
    tan_half_x: f32,
    tan_half_y: f32,
    width: f32,
    height: f32,
    near_clip: f32,
    far_clip: f32,
}

impl PerspectiveCamera {
    pub fn new(
        to_world: Affine3A,
        fov_x_deg: f32,
        width: u32,
        height: u32,
        near_clip: f32,
        far_clip: f32,
    ) -> Self {
        let tan_half_x = (0.5 * fov_x_deg.to_radians()).tan();
        let tan_half_y = tan_half_x * height as f32 / width as f32;
        PerspectiveCamera {
            to_world,
            tan_half_x,
            tan_half_y,
            width: width as f32,
            height: height as f32,
            near_clip,
            far_clip,
        }
    }

    /// The camera's up direction (+y of camera space) in world space, not normalised.
    pub fn up(&self) -> Vec3 {
        Vec3::from(self.to_world.transform_vector3a(Vec3A::Y))
    }

    /// The ray through continuous film position `film` (in pixels).
    pub fn generate_ray(&self, film: Vec2) -> Ray {
        let sx = film.x / self.width;
        let sy = film.y / self.height;
        let local = Vec3::new(
            (1.0 - 2.0 * sx) * self.tan_half_x,
            (1.0 - 2.0 * sy) * self.tan_half_y,
            1.0,
        )
        .normalize();
        let origin = Vec3::from(self.to_world.transform_point3a(Vec3A::ZERO));
        let d = Vec3::from(self.to_world.transform_vector3a(Vec3A::from(local))).normalize();
        let near_t = self.near_clip / local.z;
        let far_t = self.far_clip / local.z;
        Ray::new(origin + d * near_t, d, far_t - near_t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn centre_ray_looks_forward_and_left_is_plus_x() {
        let cam = PerspectiveCamera::new(Affine3A::IDENTITY, 90.0, 100, 50, 0.01, 1e4);
        let r = cam.generate_ray(Vec2::new(50.0, 25.0));
        assert!((r.d - Vec3::Z).length() < 1e-6);
        let left = cam.generate_ray(Vec2::new(0.0, 25.0));
        assert!((left.d.x / left.d.z - 1.0).abs() < 1e-5, "{:?}", left.d);
        let top = cam.generate_ray(Vec2::new(50.0, 0.0));
        assert!((top.d.y / top.d.z - 0.5).abs() < 1e-5);
    }
}
