//! The acceleration structure: obvhs' compressed wide BVH (CWBVH) over every primitive of
//! the scene, with primitives reordered into the BVH's leaf order so traversal reads them
//! sequentially.

use super::{Primitive, Ray, SurfaceHit};
use glam::Vec3A;
use obvhs::{BvhBuildParams, aabb::Aabb, cwbvh::CwBvh, cwbvh::builder::build_cwbvh, ray::RayHit};
use std::time::Duration;

pub struct Accel {
    bvh: Option<CwBvh>,
    /// Primitives in BVH order (`bvh.primitive_indices` already applied).
    prims: Vec<Primitive>,
}

impl Accel {
    pub fn build(prims: Vec<Primitive>) -> Self {
        if prims.is_empty() {
            return Accel { bvh: None, prims };
        }
        let aabbs: Vec<Aabb> = prims
            .iter()
            .map(|p| {
                let (lo, hi) = p.bounds();
                // Pad flat boxes (axis-aligned rectangles) so the slab test sees a volume.
                let pad = (hi - lo).max_element().max(1e-20) * 1e-6;
                Aabb::new(Vec3A::from(lo) - pad, Vec3A::from(hi) + pad)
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
        }
    }

    pub fn primitives(&self) -> &[Primitive] {
        &self.prims
    }

    /// Closest hit along the ray.
    pub fn intersect(&self, ray: &Ray) -> Option<SurfaceHit> {
        let bvh = self.bvh.as_ref()?;
        let oray = obvhs::ray::Ray::new(Vec3A::from(ray.o), Vec3A::from(ray.d), 0.0, ray.tmax);
        let mut hit = RayHit::none();
        let mut bary = (0.0f32, 0.0f32);
        let mut best_t = ray.tmax;
        let mut best_prim = u32::MAX;
        bvh.ray_traverse(oray, &mut hit, |r, id| {
            let local = Ray {
                o: ray.o,
                d: ray.d,
                tmax: r.tmax.min(best_t),
            };
            match &self.prims[id] {
                Primitive::Triangle(tri) => match tri.intersect_bary(&local) {
                    Some((t, b1, b2)) => {
                        best_t = t;
                        best_prim = id as u32;
                        bary = (b1, b2);
                        t
                    }
                    None => f32::INFINITY,
                },
                Primitive::Patch(p) => {
                    let t = p.intersect(&local);
                    if t < local.tmax {
                        best_t = t;
                        best_prim = id as u32;
                    }
                    t
                }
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
        })
    }

    /// True when nothing blocks the ray before its tmax.
    pub fn unoccluded(&self, ray: &Ray) -> bool {
        let Some(bvh) = self.bvh.as_ref() else {
            return true;
        };
        let oray = obvhs::ray::Ray::new(Vec3A::from(ray.o), Vec3A::from(ray.d), 0.0, ray.tmax);
        bvh.ray_traverse_miss(oray, |_, id| match &self.prims[id] {
            Primitive::Triangle(tri) => tri.intersect_bary(ray).map_or(f32::INFINITY, |h| h.0),
            Primitive::Patch(p) => p.intersect(ray),
        })
    }
}
