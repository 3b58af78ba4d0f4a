//! The measuring sensors of Mitsuba 3.9.1: `radiancemeter` (the radiance along one ray),
//! `irradiancemeter` (the irradiance over a shape's surface) and `distant` (the radiance
//! leaving the scene in one direction). Each turns its samples into a ray and a weight,
//! as Mitsuba's `sample_ray` does; the film averages what the rays bring back.

use crate::geometry::{AreaSample, Frame, Meshes, Primitive, RAY_EPSILON, Ray};
use crate::sample::{square_to_cosine_hemisphere, square_to_uniform_disk_concentric};
use glam::{Affine3A, Vec2, Vec3, Vec3A};

/// A surface to draw points on uniformly by area: a shape's primitives with their
/// cumulative areas (and the meshes its triangles index).
#[derive(Clone, Debug)]
pub struct Surface {
    prims: Vec<Primitive>,
    meshes: Meshes,
    cdf: Vec<f32>,
}

impl Surface {
    /// The surface made of `prims` (those with no area are left out); `None` if nothing is
    /// left to sample.
    pub fn new(prims: Vec<Primitive>, meshes: Meshes) -> Option<Self> {
        let prims: Vec<Primitive> = prims
            .into_iter()
            .filter(|p| p.area(&meshes) > 0.0)
            .collect();
        let mut total = 0.0;
        let cdf: Vec<f32> = prims
            .iter()
            .map(|p| {
                total += p.area(&meshes);
                total
            })
            .collect();
        (total > 0.0).then_some(Surface { prims, meshes, cdf })
    }

    /// A point drawn uniformly by area with `u` ∈ [0,1)² (u.x picks the primitive and is
    /// reused within it).
    pub fn sample(&self, u: Vec2) -> AreaSample {
        let total = self.cdf[self.cdf.len() - 1];
        let x = u.x * total;
        let i = self
            .cdf
            .partition_point(|&c| c <= x)
            .min(self.cdf.len() - 1);
        let lo = if i == 0 { 0.0 } else { self.cdf[i - 1] };
        let ux = ((x - lo) / (self.cdf[i] - lo)).clamp(0.0, 1.0 - f32::EPSILON / 2.0);
        self.prims[i].sample_area(&self.meshes, Vec2::new(ux, u.y))
    }
}

/// Mitsuba's `radiancemeter`: one ray from the origin along +z of its to_world.
#[derive(Clone, Debug)]
pub struct RadianceMeter {
    origin: Vec3,
    dir: Vec3,
    up: Vec3,
}

impl RadianceMeter {
    pub fn new(to_world: Affine3A) -> Self {
        RadianceMeter {
            origin: Vec3::from(to_world.transform_point3a(Vec3A::ZERO)),
            dir: Vec3::from(to_world.transform_vector3a(Vec3A::Z)).normalize(),
            up: Vec3::from(to_world.transform_vector3a(Vec3A::Y)),
        }
    }

    pub fn sample_ray(&self) -> (Ray, f32) {
        (Ray::new(self.origin, self.dir, f32::INFINITY), 1.0)
    }

    /// The up direction of its frame (+y of to_world).
    pub fn up(&self) -> Vec3 {
        self.up
    }
}

/// Mitsuba's `irradiancemeter`: a point on the surface drawn by area from the film
/// position (as a fraction of the film), a direction about the surface normal drawn
/// cosine-weighted from the aperture sample, and the weight π, so that the film's mean is
/// the irradiance averaged over the surface.
#[derive(Clone, Debug)]
pub struct IrradianceMeter {
    surface: Surface,
    /// The rendered window's size in pixels (the film position is taken relative to it).
    window: Vec2,
}

impl IrradianceMeter {
    pub fn new(surface: Surface, width: u32, height: u32) -> Self {
        IrradianceMeter {
            surface,
            window: Vec2::new(width as f32, height as f32),
        }
    }

    pub fn sample_ray(&self, film: Vec2, aperture: Vec2) -> (Ray, f32) {
        let u = (film / self.window).clamp(Vec2::ZERO, Vec2::splat(1.0 - f32::EPSILON / 2.0));
        let s = self.surface.sample(u);
        let d = Frame::from_normal(s.n).to_world(square_to_cosine_hemisphere(aperture));
        // Leave the surface on the side the ray goes, as a path vertex's rays do.
        let o = s.p + s.n * (s.p.abs().max_element() * RAY_EPSILON);
        (Ray::new(o, d, f32::INFINITY), std::f32::consts::PI)
    }
}

/// Where a distant sensor's rays aim, bound.
#[derive(Clone, Debug)]
pub enum DistantAim {
    /// The cross-section of the scene's bounding sphere.
    BoundingSphere,
    Point(Vec3),
    Surface(Surface),
}

/// Mitsuba's `distant`: parallel rays along +z of its to_world, starting outside the
/// scene's bounding sphere (centre, radius) and aimed as `aim` says; weight 1 (a shape
/// target is sampled uniformly by area, whose weight 1/(pdf·area) is 1).
#[derive(Clone, Debug)]
pub struct Distant {
    to_world: Affine3A,
    /// to_world's +z as Mitsuba uses it (not normalised: a scaling to_world moves the
    /// origins as in Mitsuba) and its unit direction.
    axis: Vec3,
    dir: Vec3,
    centre: Vec3,
    radius: f32,
    aim: DistantAim,
}

impl Distant {
    /// `bounds`: the scene's bounding box (lo, hi), empty if lo > hi.
    pub fn new(to_world: Affine3A, bounds: (Vec3, Vec3), aim: DistantAim) -> Self {
        let axis = Vec3::from(to_world.transform_vector3a(Vec3A::Z));
        let (lo, hi) = bounds;
        // Mitsuba's bounding sphere of the scene's box, grown by its ray epsilon.
        let (centre, radius) = if lo.x <= hi.x {
            (0.5 * (lo + hi), 0.5 * (hi - lo).length())
        } else {
            (Vec3::ZERO, 0.0)
        };
        let eps = 89.0 * f32::EPSILON / 2.0;
        Distant {
            to_world,
            axis,
            dir: axis.normalize(),
            centre,
            radius: (radius * (1.0 + eps)).max(eps),
            aim,
        }
    }

    pub fn sample_ray(&self, aperture: Vec2) -> (Ray, f32) {
        let o = match &self.aim {
            DistantAim::Point(p) => *p - 2.0 * self.radius * self.axis,
            DistantAim::Surface(s) => s.sample(aperture).p - 2.0 * self.radius * self.axis,
            DistantAim::BoundingSphere => {
                let d = square_to_uniform_disk_concentric(aperture);
                let perp = Vec3::from(self.to_world.transform_vector3a(Vec3A::new(d.x, d.y, 0.0)));
                self.centre + (perp - self.axis) * self.radius
            }
        };
        (Ray::new(o, self.dir, f32::INFINITY), 1.0)
    }

    /// The up direction of its frame (+y of to_world).
    pub fn up(&self) -> Vec3 {
        Vec3::from(self.to_world.transform_vector3a(Vec3A::Y))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::AffinePatch;

    fn unit_square() -> Surface {
        let p = Primitive::Patch(Box::new(AffinePatch::new(
            crate::geometry::PatchKind::Rectangle,
            Affine3A::IDENTITY,
            0,
            false,
        )));
        Surface::new(vec![p], Meshes::default()).expect("a square has area")
    }

    /// The irradiance meter's rays leave the surface into the hemisphere of its normal
    /// with the weight π; their mean cosine is 2/3 (cosine-weighted directions).
    #[test]
    fn irradiance_meter_rays_are_cosine_weighted() {
        let m = IrradianceMeter::new(unit_square(), 1, 1);
        let mut mean_cos = 0.0;
        // Directions on a midpoint grid over the aperture square, the point fixed.
        let n = 256;
        for i in 0..n {
            for j in 0..n {
                let u = Vec2::new((i as f32 + 0.5) / n as f32, (j as f32 + 0.5) / n as f32);
                let (r, w) = m.sample_ray(Vec2::new(0.3, 0.7), u);
                assert_eq!(w, std::f32::consts::PI);
                assert!(r.o.x.abs() <= 1.0 && r.o.y.abs() <= 1.0 && r.o.z >= 0.0);
                assert!(r.d.z > 0.0);
                mean_cos += r.d.z;
            }
        }
        mean_cos /= (n * n) as f32;
        assert!((mean_cos - 2.0 / 3.0).abs() < 2e-4, "{mean_cos}");
    }

    /// Without a target, a distant sensor's origins cover the disk of the bounding
    /// sphere's radius across the direction, one radius behind the centre.
    #[test]
    fn distant_origins_cover_the_bounding_disk() {
        let bounds = (Vec3::splat(-1.0), Vec3::splat(1.0));
        let s = Distant::new(Affine3A::IDENTITY, bounds, DistantAim::BoundingSphere);
        let r3 = 3f32.sqrt();
        let (r, w) = s.sample_ray(Vec2::splat(0.5));
        assert_eq!(w, 1.0);
        assert!(
            (r.o - Vec3::new(0.0, 0.0, -r3)).length() < 1e-4,
            "{:?}",
            r.o
        );
        let (r, _) = s.sample_ray(Vec2::new(1.0, 0.5));
        assert!((r.o - Vec3::new(r3, 0.0, -r3)).length() < 1e-4, "{:?}", r.o);
        let (r, _) = s.sample_ray(Vec2::new(0.3, 0.9));
        assert!(r.d == Vec3::Z && r.o.truncate().length() <= r3 * 1.0001);
    }
}
