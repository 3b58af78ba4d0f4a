//! POV-Ray's non-perspective cameras (`fisheye`, `ultra_wide_angle`, `omnimax`,
//! `panoramic`, `cylinder 1`–`4`, `spherical`): the ray for a film position by POV-Ray 3.7's
//! documented mappings (the numbers are POV-Ray's).
//!
//! Camera space as everywhere in spektral: +z POV's direction, +y up, +x the image's left
//! (so POV's right is −x). u ∈ [0, 1] runs across the image left to right, v ∈ [0, 1] top
//! to bottom, as POV-Ray's x/width and y/height. POV-Ray normalises right, up and direction
//! for all of these but `panoramic` (and `spherical`, which only turns the direction);
//! the lengths still set a cylinder's height, the fisheye's circle and the aspect ratio.
//! Where POV-Ray traces no ray (outside the fisheye's or omnimax's circle) the pixel gets
//! weight 0: black, as POV-Ray's background-free pixel there.

use crate::geometry::Ray;
use glam::{Affine3A, Vec2, Vec3, Vec3A};
use std::f32::consts::{FRAC_PI_2, PI};

/// Which mapping (the IR's `PovProjection`, kept free of the IR).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Projection {
    Fisheye,
    UltraWideAngle,
    Omnimax,
    Panoramic,
    Cylinder(u8),
    Spherical,
}

#[derive(Clone, Debug)]
pub struct PovCamera {
    to_world: Affine3A,
    projection: Projection,
    /// Horizontal and vertical angle in radians.
    angle: [f32; 2],
    /// |right|, |up|, |direction|.
    lengths: [f32; 3],
    width: f32,
    height: f32,
    far_clip: f32,
    pub(super) film_offset: Vec2,
}

/// POV's right, up and direction in camera space (unit).
const RIGHT: Vec3 = Vec3::new(-1.0, 0.0, 0.0);
const UP: Vec3 = Vec3::Y;
const DIR: Vec3 = Vec3::Z;

impl PovCamera {
    pub fn new(
        to_world: Affine3A,
        projection: Projection,
        angle_deg: [f32; 2],
        lengths: [f32; 3],
        (width, height): (u32, u32),
        far_clip: f32,
    ) -> Self {
        PovCamera {
            to_world,
            projection,
            angle: angle_deg.map(f32::to_radians),
            lengths,
            width: width as f32,
            height: height as f32,
            far_clip,
            film_offset: Vec2::ZERO,
        }
    }

    pub(super) fn to_world(&self) -> &Affine3A {
        &self.to_world
    }

    /// The ray through window position `film` (pixels) and its weight (0 where POV-Ray
    /// traces none).
    pub fn sample_ray(&self, film: Vec2) -> (Ray, f32) {
        let film = film + self.film_offset;
        let (u, v) = (film.x / self.width, film.y / self.height);
        let (origin, dir, weight) = match self.local_ray(u, v) {
            Some((o, d)) if d.is_finite() && d.length_squared() > 0.0 => (o, d, 1.0),
            _ => (Vec3::ZERO, DIR, 0.0),
        };
        let o = Vec3::from(self.to_world.transform_point3a(Vec3A::from(origin)));
        let d = Vec3::from(self.to_world.transform_vector3a(Vec3A::from(dir))).normalize();
        (Ray::new(o, d, self.far_clip), weight)
    }

    /// Camera-space origin and (unnormalised) direction for image position (u, v), or
    /// `None` where POV-Ray traces no ray.
    pub fn local_ray(&self, u: f32, v: f32) -> Option<(Vec3, Vec3)> {
        let [h_angle, v_angle] = self.angle;
        let [len_right, len_up, len_dir] = self.lengths;
        // x0, y0 ∈ [-0.5, 0.5]: right and up of the image centre.
        let (x0, y0) = (u - 0.5, 0.5 - v);
        let forward = |x: f32, y: f32, polar: f32| {
            // A direction `polar` from the axis, at angle atan2(y, x) around it.
            let phi = y.atan2(x);
            (RIGHT * phi.cos() + UP * phi.sin()) * polar.sin() + DIR * polar.cos()
        };
        Some(match self.projection {
            Projection::Fisheye => {
                let (x, y) = (2.0 * x0 * len_right, 2.0 * y0 * len_up);
                let rad = (x * x + y * y).sqrt();
                if rad > 1.0 {
                    return None;
                }
                (Vec3::ZERO, forward(x, y, rad * 0.5 * h_angle))
            }
            Projection::Omnimax => {
                let aspect = len_right / len_up;
                let (mut x, mut y) = (2.0 * x0, 2.0 * y0);
                // The dome's circle fitted to the frame, its centre low (POV-Ray's numbers).
                if aspect > 1.0 {
                    if aspect > 1.283458 {
                        x *= aspect / 1.283458;
                        y = (y - 1.0) / 1.283458 + 1.0;
                    } else {
                        y = (y - 1.0) / aspect + 1.0;
                    }
                } else {
                    y /= aspect;
                }
                let rad = (x * x + y * y).sqrt();
                if rad > 1.0 {
                    return None;
                }
                let polar = 1.411269 * rad - 0.09439 * rad.powi(3) + 0.25674 * rad.powi(5);
                let phi = y.atan2(x);
                // Nothing more than 45° below the projection axis.
                if phi.sin() * polar.sin() < (135.0f32).to_radians().tan() * polar.cos() {
                    return None;
                }
                (Vec3::ZERO, forward(x, y, polar))
            }
            Projection::Panoramic => {
                // Right, up and direction as given (not normalised).
                let lon = (1.0 - u) * PI;
                let lat = FRAC_PI_2 * 2.0 * y0;
                let ty = if (FRAC_PI_2 - lat.abs()).abs() < 1e-6 {
                    1e10f32.copysign(lat)
                } else {
                    lat.tan()
                };
                (
                    Vec3::ZERO,
                    RIGHT * (lon.cos() * len_right)
                        + UP * (ty * len_up)
                        + DIR * (lon.sin() * len_dir),
                )
            }
            Projection::UltraWideAngle => {
                let aspect = len_up / len_right;
                let (a, b) = (x0 * h_angle, y0 * h_angle * aspect);
                (
                    Vec3::ZERO,
                    RIGHT * a.sin() + UP * b.sin() + DIR * (a.cos() * b.cos()),
                )
            }
            Projection::Cylinder(k) => {
                // 1, 3: the axis along up (the angle spans the width, the height is |up|);
                // 2, 4: along right. 3 and 4 are orthographic along the axis.
                let along_up = k == 1 || k == 3;
                let (turn, offset) = if along_up {
                    (x0 * h_angle, y0 * len_up)
                } else {
                    (y0 * h_angle, x0 * len_right)
                };
                let (axis, across) = if along_up { (UP, RIGHT) } else { (RIGHT, UP) };
                let round = across * turn.sin() + DIR * turn.cos();
                if k <= 2 {
                    (Vec3::ZERO, round + axis * offset)
                } else {
                    (axis * offset, round)
                }
            }
            Projection::Spherical => {
                // Latitude toward up, then longitude toward right.
                let (lon, lat) = (x0 * h_angle, y0 * v_angle);
                let meridian = DIR * lat.cos() + UP * lat.sin();
                let d = Vec3::new(0.0, meridian.y, 0.0)
                    + (DIR * lon.cos() + RIGHT * lon.sin()) * meridian.z;
                (Vec3::ZERO, d)
            }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn camera(p: Projection, angle: [f32; 2], lengths: [f32; 3]) -> PovCamera {
        PovCamera::new(Affine3A::IDENTITY, p, angle, lengths, (100, 100), 1e5)
    }

    #[test]
    fn centres_look_forward() {
        for p in [
            Projection::Fisheye,
            Projection::UltraWideAngle,
            Projection::Omnimax,
            Projection::Cylinder(1),
            Projection::Cylinder(2),
            Projection::Cylinder(3),
            Projection::Cylinder(4),
            Projection::Spherical,
        ] {
            let c = camera(p, [180.0, 90.0], [1.0, 1.0, 1.0]);
            let (o, d) = c.local_ray(0.5, 0.5).unwrap_or_else(|| panic!("{p:?}"));
            if p != Projection::Omnimax {
                // omnimax's axis sits low in the frame
                assert!((d.normalize() - DIR).length() < 1e-5, "{p:?}: {d}");
            }
            assert!(o.length() < 1e-6, "{p:?}");
        }
    }

    #[test]
    fn right_of_the_image_looks_right() {
        // Right is −x in camera space.
        for p in [
            Projection::Fisheye,
            Projection::UltraWideAngle,
            Projection::Cylinder(1),
            Projection::Spherical,
            Projection::Panoramic,
        ] {
            let c = camera(p, [180.0, 90.0], [1.0, 1.0, 1.0]);
            let (_, d) = c.local_ray(0.75, 0.5).unwrap();
            assert!(d.x < -0.1, "{p:?}: {d}");
            let (_, d) = c.local_ray(0.5, 0.2).unwrap();
            assert!(d.y > 0.1, "{p:?} (top looks up): {d}");
        }
    }

    #[test]
    fn fisheye_edge_is_half_the_angle_and_outside_is_dark() {
        let c = camera(Projection::Fisheye, [180.0, 0.0], [1.0, 1.0, 1.0]);
        let (_, d) = c.local_ray(1.0, 0.5).unwrap();
        assert!(d.z.abs() < 1e-5 && d.x < -0.99, "{d}");
        assert!(c.local_ray(0.99, 0.01).is_none());
        let (ray, w) = c.sample_ray(Vec2::new(1.0, 1.0));
        assert_eq!(w, 0.0);
        assert!(ray.d.is_finite());
    }

    #[test]
    fn orthographic_cylinders_move_the_origin() {
        let c = camera(Projection::Cylinder(3), [90.0, 0.0], [1.0, 2.0, 1.0]);
        let (o, d) = c.local_ray(0.5, 0.0).unwrap();
        assert!((o - Vec3::new(0.0, 1.0, 0.0)).length() < 1e-6, "{o}");
        assert!((d - DIR).length() < 1e-6);
        let c = camera(Projection::Cylinder(4), [90.0, 0.0], [2.0, 1.0, 1.0]);
        let (o, _) = c.local_ray(1.0, 0.5).unwrap();
        assert!((o - RIGHT).length() < 1e-6, "{o}");
    }

    #[test]
    fn spherical_spans_its_angles() {
        let c = camera(Projection::Spherical, [360.0, 180.0], [1.0, 1.0, 1.0]);
        // The left and right edges look backward, the top straight up.
        let (_, d) = c.local_ray(1.0, 0.5).unwrap();
        assert!((d.normalize() + DIR).length() < 1e-5, "{d}");
        let (_, d) = c.local_ray(0.5, 0.0).unwrap();
        assert!((d.normalize() - UP).length() < 1e-5, "{d}");
    }
}
