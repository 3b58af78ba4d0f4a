//! The acceleration structure: obvhs' compressed wide BVH (CWBVH) over every primitive of
//! the scene, with primitives reordered into the BVH's leaf order so traversal reads them
//! sequentially.
//!
//! obvhs' CWBVH node test clamps the ray's t to ≥ 1e-4, an absolute distance: a Cornell box
//! scaled by 1e-5 rendered black. So the BVH lives in coordinates divided by `scale`, the
//! size of the smallest primitive: the clamp then culls only boxes closer than 1e-4 of the
//! smallest primitive, whatever the scene's units. Primitives are intersected in world
//! units; only the box tests see the scaled ray.

use super::{Primitive, Ray, SurfaceHit};
use glam::Vec3A;
use obvhs::{BvhBuildParams, aabb::Aabb, cwbvh::CwBvh, cwbvh::builder::build_cwbvh, ray::RayHit};
use std::time::Duration;

pub struct Accel {
    bvh: Option<CwBvh>,
    /// Primitives in BVH order (`bvh.primitive_indices` already applied).
    prims: Vec<Primitive>,
    /// World units per BVH unit, and its inverse.
    scale: f32,
    inv_scale: f32,
}

impl Accel {
    pub fn build(prims: Vec<Primitive>) -> Self {
        if prims.is_empty() {
            return Accel {
                bvh: None,
                prims,
                scale: 1.0,
                inv_scale: 1.0,
            };
        }
        let bounds: Vec<_> = prims.iter().map(|p| p.bounds()).collect();
        let extents: Vec<f32> = bounds
            .iter()
            .map(|(lo, hi)| (*hi - *lo).max_element())
            .collect();
        let largest = extents
            .iter()
            .copied()
            .fold(0.0f32, f32::max)
            .max(f32::MIN_POSITIVE);
        let smallest = extents
            .iter()
            .copied()
            .filter(|&e| e > 0.0)
            .fold(largest, f32::min);
        // Keep BVH coordinates within ~1e12 of each other so nothing overflows.
        let scale = smallest.max(largest * 1e-12);
        let inv_scale = 1.0 / scale;
        let aabbs: Vec<Aabb> = bounds
            .iter()
            .map(|&(lo, hi)| {
                let (lo, hi) = (Vec3A::from(lo) * inv_scale, Vec3A::from(hi) * inv_scale);
                // Pad flat boxes (axis-aligned rectangles) so the slab test sees a volume.
                let pad = (hi - lo).max_element().max(1e-20) * 1e-6;
                Aabb::new(lo - pad, hi + pad)
            })
            .collect();
        let mut build_time = Duration::ZERO;
        let mut bvh = build_cwbvh(&aabbs, BvhBuildParams::medium_build(), &mut build_time);
        let ordered: Vec<Primitive> = bvh
            .primitive_indices
            .iter()
            .map(|&i| prims[i as usize].clone())
            .collect();
        // After reordering, leaf slot k holds primitive k.
        for (k, idx) in bvh.primitive_indices.iter_mut().enumerate() {
            *idx = k as u32;
        }
        Accel {
            bvh: Some(bvh),
            prims: ordered,
            scale,
            inv_scale,
        }
    }

    pub fn primitives(&self) -> &[Primitive] {
        &self.prims
    }

    /// The ray in BVH coordinates.
    #[inline]
    fn bvh_ray(&self, ray: &Ray) -> obvhs::ray::Ray {
        // + 0.0 turns a negative zero into +0: obvhs picks the ray's octant with `d < 0`
        // (false for -0.0) but inverts it with signum (−1 for -0.0), and the two disagree,
        // so a ray along an axis with a -0.0 component missed every box (found: the shadow
        // rays of a directional light pointing straight down, -(0, 0, -1) = (-0, -0, 1)).
        obvhs::ray::Ray::new(
            Vec3A::from(ray.o) * self.inv_scale,
            Vec3A::from(ray.d) + Vec3A::ZERO,
            0.0,
            ray.tmax * self.inv_scale,
        )
    }

    /// Closest hit along the ray.
    pub fn intersect(&self, ray: &Ray) -> Option<SurfaceHit> {
        let bvh = self.bvh.as_ref()?;
        let mut hit = RayHit::none();
        let mut bary = (0.0f32, 0.0f32);
        let mut best_t = ray.tmax;
        let mut best_prim = u32::MAX;
        bvh.ray_traverse(self.bvh_ray(ray), &mut hit, |_, id| {
            let local = Ray {
                o: ray.o,
                d: ray.d,
                tmax: best_t,
            };
            let t = match &self.prims[id] {
                Primitive::Triangle(tri) => match tri.intersect_bary(&local) {
                    Some((t, b1, b2)) => {
                        bary = (b1, b2);
                        t
                    }
                    None => return f32::INFINITY,
                },
                Primitive::Patch(p) => p.intersect(&local),
                Primitive::SdfVoxel(v) => v.intersect(&local),
            };
            if t < best_t {
                best_t = t;
                best_prim = id as u32;
                t * self.inv_scale
            } else {
                f32::INFINITY
            }
        });
        if best_prim == u32::MAX {
            return None;
        }
        let found = Ray {
            tmax: best_t,
            ..*ray
        };
        Some(match &self.prims[best_prim as usize] {
            Primitive::Triangle(tri) => tri.surface_hit(&found, best_t, bary.0, bary.1),
            Primitive::Patch(p) => p.surface_hit(&found, best_t),
            Primitive::SdfVoxel(v) => v.surface_hit(&found, best_t),
        })
    }

    /// True when nothing blocks the ray before its tmax.
    pub fn unoccluded(&self, ray: &Ray) -> bool {
        let Some(bvh) = self.bvh.as_ref() else {
            return true;
        };
        bvh.ray_traverse_miss(self.bvh_ray(ray), |_, id| {
            let t = match &self.prims[id] {
                Primitive::Triangle(tri) => tri.intersect_bary(ray).map_or(f32::INFINITY, |h| h.0),
                Primitive::Patch(p) => p.intersect(ray),
                Primitive::SdfVoxel(v) => v.intersect(ray),
            };
            t * self.inv_scale
        })
    }

    /// World units per BVH unit (the smallest primitive's size).
    pub fn scale(&self) -> f32 {
        self.scale
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{AffinePatch, PatchKind};
    use glam::{Affine3A, Vec3};

    /// Rays along an axis whose other components are -0.0 hit what lies on that axis,
    /// like the same rays with +0.0 (obvhs's octant and its inverse direction disagree
    /// about -0.0; `bvh_ray` normalises the sign).
    #[test]
    fn axis_rays_with_negative_zeros_hit() {
        let sphere = |c: Vec3| {
            Primitive::Patch(Box::new(AffinePatch::new(
                PatchKind::Sphere,
                Affine3A::from_scale_rotation_translation(
                    Vec3::splat(0.1),
                    glam::Quat::IDENTITY,
                    c,
                ),
                0,
                false,
            )))
        };
        let accel = Accel::build(vec![
            sphere(Vec3::new(0.0, 0.0, 1.0)),
            sphere(Vec3::new(3.0, 0.0, 0.0)),
        ]);
        for d in [
            Vec3::new(0.0, 0.0, 1.0),
            Vec3::new(-0.0, -0.0, 1.0),
            Vec3::new(0.0, -0.0, 1.0),
        ] {
            for x in [0.0f32, 0.05] {
                let r = Ray::new(Vec3::new(x, 0.02, 0.0), d, f32::INFINITY);
                assert!(accel.intersect(&r).is_some(), "{d:?} from x = {x}");
                assert!(!accel.unoccluded(&r), "{d:?} from x = {x}");
            }
        }
    }
}
