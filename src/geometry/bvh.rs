//! The acceleration structure: obvhs' compressed wide BVH (CWBVH) over every primitive of
//! the scene, with primitives reordered into the BVH's leaf order so traversal reads them
//! sequentially. Mesh triangles are references into the scene's [`Meshes`]
//! (indexed vertices): the build sees one box per primitive and copies nothing else.
//!
//! obvhs' CWBVH node test clamps the ray's t to ≥ 1e-4, an absolute distance: a Cornell box
//! scaled by 1e-5 rendered black. So the BVH lives in coordinates divided by `scale`, the
//! size of the smallest primitive: the clamp then culls only boxes closer than 1e-4 of the
//! smallest primitive, whatever the scene's units. Primitives are intersected in world
//! units; only the box tests see the scaled ray.
//!
//! obvhs' PLOC builder merges only mutual nearest neighbours, and on tied merge costs every
//! node picks its right-most candidate, so a run of k boxes whose neighbouring pairs cost
//! the same (coincident boxes, or equal boxes evenly spaced along a line) merges one pair
//! per pass: O(k²) (60,000 identical triangles took 225 s). Such runs are looked for first,
//! in O(n log n) ([`has_long_tie_run`]); a scene that has one gets a BVH built top-down by
//! median splits ([`median_split_bvh2`]) instead, which ties cannot slow down.

use super::collapse::bvh2_to_cwbvh;
use super::sah_build::{SMALL_SCENE, sah_bvh2};
use super::traverse::{NodeRay, node_hits, traverse_cwbvh};
use super::{AreaSample, Meshes, Primitive, Ray, SurfaceHit};
use glam::Vec3A;
use glam::{Vec2, Vec3};
use obvhs::bvh2::{Bvh2, node::Bvh2Node, reinsertion::ReinsertionOptimizer};
use obvhs::ploc::PlocBuilder;
use obvhs::{BvhBuildParams, aabb::Aabb, cwbvh::CwBvh};

/// Primitives per CWBVH leaf (obvhs' medium build asks for 8; its CWBVH holds 3 at most).
const MAX_PRIMS_PER_LEAF: u32 = 3;

pub struct Accel {
    bvh: Option<CwBvh>,
    /// Primitives in BVH order (`bvh.primitive_indices` already applied).
    prims: Vec<Primitive>,
    /// The vertices and shading data the triangles of `prims` refer to.
    meshes: Meshes,
    /// World units per BVH unit, and its inverse.
    scale: f32,
    inv_scale: f32,
    /// The compiled copy of the traversal this CPU runs.
    isa: Isa,
}

/// The instruction sets the traversal is compiled for. The binary targets baseline x86-64;
/// the traversal is compiled a second time for x86-64-v3 (AVX2, FMA, BMI1/2, LZCNT,
/// POPCNT: CWBVH traversal counts and scans bits at every node), and the copy is chosen
/// when the BVH is built. Both copies compute the same bits (no instruction here rounds
/// differently), so the choice never changes an image.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Isa {
    Baseline,
    V3,
}

impl Isa {
    /// The best copy this CPU runs; `SPEKTRAL_ISA=baseline` forces the baseline one (to
    /// time the two copies against each other in one binary).
    pub fn detect() -> Isa {
        static DETECTED: std::sync::OnceLock<Isa> = std::sync::OnceLock::new();
        *DETECTED.get_or_init(|| {
            if std::env::var_os("SPEKTRAL_ISA").is_some_and(|v| v == "baseline") {
                return Isa::Baseline;
            }
            #[cfg(target_arch = "x86_64")]
            if std::arch::is_x86_feature_detected!("avx2")
                && std::arch::is_x86_feature_detected!("fma")
                && std::arch::is_x86_feature_detected!("bmi1")
                && std::arch::is_x86_feature_detected!("bmi2")
                && std::arch::is_x86_feature_detected!("lzcnt")
                && std::arch::is_x86_feature_detected!("popcnt")
            {
                return Isa::V3;
            }
            Isa::Baseline
        })
    }
}

impl Accel {
    pub fn build(prims: Vec<Primitive>, meshes: Meshes) -> Self {
        // The build's parallel steps (obvhs' sort and reinsertion passes, the collapse) from
        // inside one job of the worker pool: called from outside it, each of them is a round
        // trip to a worker thread (~35 for any scene, even of two primitives), and on a busy
        // machine every round trip waits for a worker to be scheduled. A small scene's tree
        // is built on this thread and needs no pool at all (`sah_build.rs`).
        if rayon::current_thread_index().is_none() && prims.len() >= SMALL_SCENE {
            return rayon::join(|| Self::build_here(prims, meshes), || ()).0;
        }
        Self::build_here(prims, meshes)
    }

    fn build_here(mut prims: Vec<Primitive>, meshes: Meshes) -> Self {
        if prims.is_empty() {
            return Accel {
                bvh: None,
                prims,
                meshes,
                scale: 1.0,
                inv_scale: 1.0,
                isa: Isa::detect(),
            };
        }
        // Each world-space box straight into PLOC's leaf nodes (no list of boxes beside
        // them: 32 bytes a primitive), the scale from their sizes, then the boxes scaled in
        // place: one `bounds` per primitive.
        let mut largest = 0.0f32;
        let mut leaves: Vec<Bvh2Node> = prims
            .iter()
            .enumerate()
            .map(|(i, p)| {
                let (lo, hi) = p.bounds(&meshes);
                largest = largest.max((hi - lo).max_element());
                Bvh2Node::new(Aabb::new(lo.into(), hi.into()), 1, i as u32)
            })
            .collect();
        let largest = largest.max(f32::MIN_POSITIVE);
        let smallest = leaves
            .iter()
            .map(|n| (n.aabb().max - n.aabb().min).max_element())
            .filter(|&e| e > 0.0)
            .fold(largest, f32::min);
        // Keep BVH coordinates within ~1e12 of each other so nothing overflows.
        let scale = smallest.max(largest * 1e-12);
        let inv_scale = 1.0 / scale;
        let mut total = Aabb::empty();
        for n in &mut leaves {
            let (lo, hi) = (n.aabb().min * inv_scale, n.aabb().max * inv_scale);
            // Pad flat boxes (axis-aligned rectangles) so the slab test sees a volume.
            let pad = (hi - lo).max_element().max(1e-20) * 1e-6;
            n.set_aabb(Aabb::new(lo - pad, hi + pad));
            total.extend(n.aabb().min);
            total.extend(n.aabb().max);
        }
        let mut bvh = if leaves.len() < SMALL_SCENE {
            // Built here, no worker pool started (`sah_build.rs`).
            let boxes: Vec<Aabb> = leaves.iter().map(|n| *n.aabb()).collect();
            bvh2_to_cwbvh(&sah_bvh2(&boxes), MAX_PRIMS_PER_LEAF)
        } else if has_long_tie_run(&leaves) {
            bvh2_to_cwbvh(&median_split_bvh2(&leaves), MAX_PRIMS_PER_LEAF)
        } else {
            // obvhs' `build_cwbvh` with `BvhBuildParams::medium_build()`, step by step so
            // that the leaves are built here and every stage's memory is freed before the
            // next: PLOC (search distance 14, 64-bit Morton codes, distance 1 for the first
            // 3 passes), reinsertion of 5% of the nodes, collapse into the CWBVH
            // (ours, `collapse.rs`: obvhs' tree in a fraction of the memory).
            let params = BvhBuildParams::medium_build();
            debug_assert!(matches!(
                params.ploc_search_distance,
                obvhs::ploc::PlocSearchDistance::Medium
            ));
            let mut bvh2 = Bvh2::zeroed(prims.len());
            bvh2.reset_for_reuse(prims.len(), Some((0..prims.len() as u32).collect()));
            let mut ploc = PlocBuilder::new();
            ploc.current_nodes = leaves;
            ploc.build_ploc_from_leaves::<14, false>(
                &mut bvh2,
                total,
                params.sort_precision,
                params.search_depth_threshold,
            );
            drop(ploc);
            ReinsertionOptimizer::default().run(&mut bvh2, params.reinsertion_batch_ratio, None);
            bvh2_to_cwbvh(&bvh2, MAX_PRIMS_PER_LEAF)
        };
        // After reordering, leaf slot k holds primitive k.
        reorder(&mut prims, &mut bvh.primitive_indices);
        // What lets the traversal read nodes, primitives and corners unchecked (a failure
        // here is a bug in the build, not in the scene).
        assert!(
            super::traverse::indices_in_range(&bvh.nodes, prims.len())
                && prims.iter().all(|p| match p {
                    Primitive::Triangle(t) => meshes.holds(t),
                    _ => true,
                }),
            "BVH or mesh index out of range"
        );
        Accel {
            bvh: Some(bvh),
            prims,
            meshes,
            scale,
            inv_scale,
            isa: Isa::detect(),
        }
    }

    /// Which compiled copy of the traversal runs.
    pub fn isa(&self) -> Isa {
        self.isa
    }

    pub fn primitives(&self) -> &[Primitive] {
        &self.prims
    }

    /// The meshes the triangle primitives refer to.
    pub fn meshes(&self) -> &Meshes {
        &self.meshes
    }

    /// The shape primitive `i` belongs to.
    pub fn shape_of(&self, i: u32) -> u32 {
        self.prims[i as usize].shape(&self.meshes)
    }

    /// Primitive `i`'s surface area.
    pub fn area_of(&self, i: u32) -> f32 {
        self.prims[i as usize].area(&self.meshes)
    }

    /// A point drawn uniformly by area on primitive `i`.
    pub fn sample_area(&self, i: u32, u: Vec2) -> AreaSample {
        self.prims[i as usize].sample_area(&self.meshes, u)
    }

    /// World-space bounds of every primitive (infinite-empty when there are none).
    pub fn bounds(&self) -> (Vec3, Vec3) {
        self.prims.iter().fold(
            (Vec3::splat(f32::INFINITY), Vec3::splat(f32::NEG_INFINITY)),
            |(lo, hi), p| {
                let (a, b) = p.bounds(&self.meshes);
                (lo.min(a), hi.max(b))
            },
        )
    }

    /// Bytes the primitives, meshes and BVH hold, for `spektral info`.
    pub fn geometry_bytes(&self) -> u64 {
        let bvh = self.bvh.as_ref().map_or(0, |b| {
            b.nodes.len() * size_of::<obvhs::cwbvh::node::CwBvhNode>()
                + b.primitive_indices.len() * size_of::<u32>()
        });
        (self.prims.capacity() * size_of::<Primitive>() + bvh) as u64 + self.meshes.bytes()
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
    #[inline]
    pub fn intersect(&self, ray: &Ray) -> Option<SurfaceHit> {
        #[cfg(target_arch = "x86_64")]
        if self.isa == Isa::V3 {
            // SAFETY: `Isa::V3` is chosen only on a CPU that has these features.
            return unsafe { self.intersect_v3(ray) };
        }
        self.intersect_in::<false>(ray)
    }

    /// True when nothing blocks the ray before its tmax.
    #[inline]
    pub fn unoccluded(&self, ray: &Ray) -> bool {
        #[cfg(target_arch = "x86_64")]
        if self.isa == Isa::V3 {
            // SAFETY: as in `intersect`.
            return unsafe { self.unoccluded_v3(ray) };
        }
        self.unoccluded_in::<false>(ray, &[])
    }

    /// True when nothing but shapes `s` with `passed[s]` blocks the ray before its tmax
    /// (POV-Ray's `no_shadow`: a separate entry, so `unoccluded` pays nothing for it).
    #[inline]
    pub fn unoccluded_except(&self, ray: &Ray, passed: &[bool]) -> bool {
        #[cfg(target_arch = "x86_64")]
        if self.isa == Isa::V3 {
            // SAFETY: as in `intersect`.
            return unsafe { self.unoccluded_except_v3(ray, passed) };
        }
        self.unoccluded_in::<false>(ray, passed)
    }

    /// The traversal compiled for x86-64-v3: popcnt, lzcnt and VEX-encoded node tests.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma,bmi1,bmi2,lzcnt,popcnt")]
    fn intersect_v3(&self, ray: &Ray) -> Option<SurfaceHit> {
        self.intersect_in::<true>(ray)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma,bmi1,bmi2,lzcnt,popcnt")]
    fn unoccluded_v3(&self, ray: &Ray) -> bool {
        self.unoccluded_in::<true>(ray, &[])
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma,bmi1,bmi2,lzcnt,popcnt")]
    fn unoccluded_except_v3(&self, ray: &Ray, passed: &[bool]) -> bool {
        self.unoccluded_in::<true>(ray, passed)
    }

    /// The closest-hit traversal, inlined into each compiled copy (the traversal kernel
    /// expands here, so its bit scans and node tests get the copy's instructions; `AVX2`:
    /// the 8-wide node test, only in the x86-64-v3 copy).
    #[inline(always)]
    fn intersect_in<const AVX2: bool>(&self, ray: &Ray) -> Option<SurfaceHit> {
        let bvh = self.bvh.as_ref()?;
        let mut traverse_ray = NodeRay::new(&self.bvh_ray(ray));
        let mut bary = (0.0f32, 0.0f32);
        let mut best_t = ray.tmax;
        let mut best_prim = u32::MAX;
        traverse_cwbvh!(
            &bvh.nodes,
            traverse_ray.oct_inv4,
            node,
            node_hits::<AVX2>(node, &traverse_ray),
            prim,
            {
                let id = prim as usize;
                let local = Ray {
                    o: ray.o,
                    d: ray.d,
                    tmax: best_t,
                };
                // SAFETY: the build checked the tree's slots against `prims` and every
                // triangle's corners against the pool (`indices_in_range`, `Meshes::holds`).
                let t = match unsafe { self.prims.get_unchecked(id) } {
                    Primitive::Triangle(tri) => {
                        match unsafe { self.meshes.intersect_unchecked(tri, ray.o, ray.d, best_t) }
                        {
                            Some((t, b1, b2)) => {
                                bary = (b1, b2);
                                t
                            }
                            None => f32::INFINITY,
                        }
                    }
                    Primitive::Patch(p) => p.intersect(&local),
                    Primitive::SdfVoxel(v) => v.intersect(&local),
                    Primitive::Curve(c) => c.intersect(&local),
                    Primitive::Implicit(s) => s.intersect(&local),
                    // Its barycentrics are found again for the one closest hit (below):
                    // the loop keeps the state it has without CSG.
                    Primitive::Csg(c) => c.intersect(&self.meshes, &local).0,
                };
                if t < best_t {
                    best_t = t;
                    best_prim = id as u32;
                    let t_bvh = t * self.inv_scale;
                    if t_bvh < traverse_ray.tmax {
                        traverse_ray.tmax = t_bvh;
                    }
                }
            }
        );
        if best_prim == u32::MAX {
            return None;
        }
        let found = Ray {
            tmax: best_t,
            ..*ray
        };
        Some(match &self.prims[best_prim as usize] {
            Primitive::Triangle(tri) => self
                .meshes
                .triangle(tri)
                .surface_hit(&found, best_t, bary.0, bary.1),
            Primitive::Patch(p) => p.surface_hit(&found, best_t),
            Primitive::SdfVoxel(v) => v.surface_hit(&found, best_t),
            Primitive::Curve(c) => c.surface_hit(&found, best_t),
            Primitive::Implicit(s) => s.surface_hit(&found, best_t),
            Primitive::Csg(c) => c.closest_hit(&self.meshes, &found, best_t),
        })
    }

    /// The any-hit traversal of shadow rays, inlined into each compiled copy; hits on the
    /// shapes `passed` marks do not count (an empty `passed`, a constant in `unoccluded`,
    /// folds the test away).
    #[inline(always)]
    fn unoccluded_in<const AVX2: bool>(&self, ray: &Ray, passed: &[bool]) -> bool {
        let Some(bvh) = self.bvh.as_ref() else {
            return true;
        };
        let bvh_ray = NodeRay::new(&self.bvh_ray(ray));
        let mut miss = true;
        'outer: {
            traverse_cwbvh!(
                &bvh.nodes,
                bvh_ray.oct_inv4,
                node,
                node_hits::<AVX2>(node, &bvh_ray),
                prim,
                {
                    // SAFETY: as in `intersect_in`.
                    let t = match unsafe { self.prims.get_unchecked(prim as usize) } {
                        Primitive::Triangle(tri) => {
                            unsafe { self.meshes.intersect_unchecked(tri, ray.o, ray.d, ray.tmax) }
                                .map_or(f32::INFINITY, |h| h.0)
                        }
                        Primitive::Patch(p) => p.intersect(ray),
                        Primitive::SdfVoxel(v) => v.intersect(ray),
                        Primitive::Curve(c) => c.intersect(ray),
                        Primitive::Implicit(s) => s.intersect(ray),
                        Primitive::Csg(c) => c.intersect(&self.meshes, ray).0,
                    };
                    if t * self.inv_scale < bvh_ray.tmax
                        && (passed.is_empty()
                            || passed.get(self.shape_of(prim) as usize) != Some(&true))
                    {
                        miss = false;
                        break 'outer;
                    }
                }
            );
        }
        miss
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
        let accel = Accel::build(
            vec![
                sphere(Vec3::new(0.0, 0.0, 1.0)),
                sphere(Vec3::new(3.0, 0.0, 0.0)),
            ],
            Meshes::default(),
        );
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

#[cfg(all(test, target_arch = "x86_64"))]
mod isa_tests {
    use super::*;
    use crate::geometry::meshes::triangle_soup;
    use crate::geometry::{AffinePatch, PatchKind};
    use glam::{Affine3A, Quat, Vec3};

    /// The x86-64-v3 copy of the traversal finds the same hits, to the bit, as the baseline
    /// copy (on a CPU without it, there is nothing to compare: the test says so and checks
    /// the baseline copy is the one chosen).
    #[test]
    fn both_compiled_traversals_give_the_same_bits() {
        let state = std::cell::Cell::new(0x9e37_79b9_7f4a_7c15u64);
        let next = || {
            let mut x = state.get();
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            state.set(x);
            (x >> 40) as f32 / (1u64 << 24) as f32
        };
        let point = |s: f32| Vec3::new(next(), next(), next()) * s - Vec3::splat(s / 2.0);
        let tris: Vec<[Vec3; 3]> = (0..2000)
            .map(|_| {
                let c = point(10.0);
                [c + point(1.0), c + point(1.0), c + point(1.0)]
            })
            .collect();
        let (mut prims, meshes) = triangle_soup(&tris, 0);
        for k in 0..20 {
            prims.push(Primitive::Patch(Box::new(AffinePatch::new(
                [PatchKind::Sphere, PatchKind::Rectangle][k % 2],
                Affine3A::from_scale_rotation_translation(
                    Vec3::splat(0.5),
                    Quat::from_rotation_x(k as f32),
                    point(10.0),
                ),
                1,
                false,
            ))));
        }
        let mut accel = Accel::build(prims, meshes);
        if !std::arch::is_x86_feature_detected!("avx2")
            || !std::arch::is_x86_feature_detected!("bmi2")
        {
            assert_eq!(accel.isa(), Isa::Baseline);
            eprintln!("this CPU has no x86-64-v3: only the baseline traversal ran");
            return;
        }
        let (mut hits, mut blocked) = (0, 0);
        for _ in 0..20_000 {
            let o = point(16.0);
            let d = (point(10.0) - o).normalize();
            let tmax = if next() < 0.5 {
                f32::INFINITY
            } else {
                12.0 * next()
            };
            let ray = Ray::new(o, d, tmax);
            accel.isa = Isa::Baseline;
            let (a, a_free) = (accel.intersect(&ray), accel.unoccluded(&ray));
            accel.isa = Isa::V3;
            let (b, b_free) = (accel.intersect(&ray), accel.unoccluded(&ray));
            assert_eq!(a_free, b_free, "{ray:?}");
            assert_eq!(a.is_some(), b.is_some(), "{ray:?}");
            if let (Some(a), Some(b)) = (a, b) {
                assert_eq!(a.t.to_bits(), b.t.to_bits(), "{ray:?}");
                assert_eq!((a.face, a.shape, a.p, a.ng), (b.face, b.shape, b.p, b.ng));
                hits += 1;
            }
            blocked += usize::from(!a_free);
        }
        // The rays met geometry often enough for the comparison to mean something.
        assert!(
            hits > 5000 && blocked > 5000,
            "{hits} hits, {blocked} blocked"
        );
    }
}

/// Reorders `items` so that slot k holds what was at `order[k]`; `order` ends as the
/// identity. A gathering copy, made once the build has freed its nodes (far more than the
/// copy holds), so it never raises the peak: following the permutation's cycles in place
/// chains one cache miss after another and took 10% of loading a million triangles. An
/// `order` that is not a permutation of the slots (never, from obvhs' builders without
/// spatial splits) is gathered the same way.
fn reorder<T: Clone>(items: &mut Vec<T>, order: &mut [u32]) {
    *items = order.iter().map(|&i| items[i as usize].clone()).collect();
    for (k, idx) in order.iter_mut().enumerate() {
        *idx = k as u32;
    }
}

/// A box, or a BVH node's box.
trait HasBox {
    fn bbox(&self) -> &Aabb;
}

impl HasBox for Aabb {
    fn bbox(&self) -> &Aabb {
        self
    }
}

impl HasBox for Bvh2Node {
    fn bbox(&self) -> &Aabb {
        self.aabb()
    }
}

/// Longest run of equal neighbouring merge costs PLOC is left to handle (a run of k costs it
/// about k² box unions; 1024² is a few milliseconds).
const MAX_TIE_RUN: usize = 1024;

/// Whether, in Morton order of the box centres (as PLOC orders them), more than
/// [`MAX_TIE_RUN`] neighbouring pairs in a row have the same merge cost (the surface area of
/// their union).
/// Sorts words holding a 30-bit code above 32 bits of index, given in increasing index:
/// as `sort_unstable` would, but by a stable radix sort on the code alone, 10 bits a pass
/// (a comparison sort of a 1M-triangle mesh's codes took 340 M instructions).
fn sort_by_code(keys: &mut Vec<u64>) {
    const BITS: u32 = 10;
    let mut other = vec![0u64; keys.len()];
    for pass in 0..3 {
        let digit = |k: u64| ((k >> (32 + BITS * pass)) & ((1 << BITS) - 1)) as usize;
        let mut start = [0usize; 1 << BITS];
        for &k in keys.iter() {
            start[digit(k)] += 1;
        }
        let mut sum = 0;
        for s in start.iter_mut() {
            (*s, sum) = (sum, sum + *s);
        }
        for &k in keys.iter() {
            let d = digit(k);
            other[start[d]] = k;
            start[d] += 1;
        }
        std::mem::swap(keys, &mut other);
    }
}

fn has_long_tie_run(aabbs: &[impl HasBox]) -> bool {
    if aabbs.len() <= MAX_TIE_RUN {
        return false;
    }
    let mut bounds = Aabb::empty();
    for b in aabbs {
        bounds.extend(b.bbox().center());
    }
    let extent = (bounds.max - bounds.min).max(Vec3A::splat(f32::MIN_POSITIVE));
    let code = |b: &Aabb| -> u64 {
        let q =
            ((b.center() - bounds.min) / extent * 1023.0).clamp(Vec3A::ZERO, Vec3A::splat(1023.0));
        let spread = |v: f32| -> u64 {
            let mut x = v as u64;
            x = (x | (x << 16)) & 0x0300_00FF;
            x = (x | (x << 8)) & 0x0300_F00F;
            x = (x | (x << 4)) & 0x030C_30C3;
            (x | (x << 2)) & 0x0924_9249
        };
        spread(q.x) | (spread(q.y) << 1) | (spread(q.z) << 2)
    };
    // (code, index) packed in one word, sorted by code and then index.
    let mut order: Vec<u64> = aabbs
        .iter()
        .enumerate()
        .map(|(i, b)| code(b.bbox()) << 32 | i as u64)
        .collect();
    sort_by_code(&mut order);
    let at = |k: usize| aabbs[(order[k] & 0xffff_ffff) as usize].bbox();
    let cost = |k: usize| at(k).union(at(k + 1)).half_area();
    let mut run = 0;
    let mut last = f32::NAN;
    for k in 0..order.len() - 1 {
        let c = cost(k);
        run = if c == last { run + 1 } else { 0 };
        if run >= MAX_TIE_RUN {
            return true;
        }
        last = c;
    }
    false
}

/// A BVH2 built top-down: each node splits its boxes in two halves at the median of their
/// centres along the widest axis. O(n log n) whatever the boxes, one primitive per leaf (the
/// CWBVH conversion gathers leaves).
fn median_split_bvh2(aabbs: &[impl HasBox]) -> Bvh2 {
    let n = aabbs.len();
    let centers: Vec<Vec3A> = aabbs.iter().map(|b| b.bbox().center()).collect();
    let mut order: Vec<u32> = (0..n as u32).collect();
    let mut nodes = vec![Bvh2Node::default(); 2 * n - 1];
    let mut next = 1;
    let mut depth = 0;
    // (node, first, end, depth) of the boxes order[first..end]
    let mut stack = vec![(0usize, 0usize, n, 1usize)];
    while let Some((node, first, end, d)) = stack.pop() {
        depth = depth.max(d);
        let slice = &mut order[first..end];
        let mut bounds = Aabb::empty();
        let mut cbounds = Aabb::empty();
        for &i in slice.iter() {
            bounds = bounds.union(aabbs[i as usize].bbox());
            cbounds.extend(centers[i as usize]);
        }
        if slice.len() == 1 {
            nodes[node] = Bvh2Node::new(bounds, 1, first as u32);
            continue;
        }
        let e = cbounds.max - cbounds.min;
        let axis = if e.x >= e.y && e.x >= e.z {
            0
        } else if e.y >= e.z {
            1
        } else {
            2
        };
        let mid = slice.len() / 2;
        slice.select_nth_unstable_by(mid, |&a, &b| {
            centers[a as usize][axis]
                .total_cmp(&centers[b as usize][axis])
                .then(a.cmp(&b))
        });
        nodes[node] = Bvh2Node::new(bounds, 0, next as u32);
        stack.push((next, first, first + mid, d + 1));
        stack.push((next + 1, first + mid, end, d + 1));
        next += 2;
    }
    Bvh2 {
        nodes,
        primitive_indices: order,
        max_depth: obvhs::bvh2::DEFAULT_MAX_STACK_DEPTH.max(depth + 1),
        children_are_ordered_after_parents: true,
        ..Default::default()
    }
}

#[cfg(test)]
mod tie_tests {
    use super::*;

    fn boxes(n: usize, spacing: f32) -> Vec<Aabb> {
        (0..n)
            .map(|i| {
                let o = Vec3A::new(i as f32 * spacing, 0.0, 0.0);
                Aabb::new(o, o + Vec3A::ONE)
            })
            .collect()
    }

    #[test]
    fn coincident_and_evenly_spaced_boxes_are_found_and_built_fast() {
        for spacing in [0.0, 2.0] {
            let b = boxes(60_000, spacing);
            assert!(has_long_tie_run(&b), "spacing {spacing}");
            let start = std::time::Instant::now();
            let bvh = bvh2_to_cwbvh(&median_split_bvh2(&b), 3);
            assert!(start.elapsed().as_secs_f64() < 5.0, "{:?}", start.elapsed());
            let mut seen = bvh.primitive_indices.clone();
            seen.sort_unstable();
            assert_eq!(seen, (0..60_000u32).collect::<Vec<_>>());
        }
        // A few ties are left to PLOC.
        let random: Vec<Aabb> = (0..5000)
            .map(|i| {
                let f = (i as f32 * 0.618_034).fract();
                let o = Vec3A::new(f * 100.0, (f * 7.3).fract() * 50.0, i as f32 * 0.01);
                Aabb::new(o, o + Vec3A::splat(0.5 + f))
            })
            .collect();
        assert!(!has_long_tie_run(&random));
    }

    #[test]
    fn codes_sort_as_a_comparison_sort_sorts_them() {
        let mut s = 7u64;
        let keys: Vec<u64> = (0..50_000u64)
            .map(|i| {
                s ^= s << 13;
                s ^= s >> 7;
                s ^= s << 17;
                // Few distinct codes in the low half, so equal codes are common.
                let code = if i % 2 == 0 { s % 64 } else { s % (1 << 30) };
                code << 32 | i
            })
            .collect();
        let mut want = keys.clone();
        want.sort_unstable();
        let mut got = keys;
        sort_by_code(&mut got);
        assert_eq!(got, want);
    }

    #[test]
    fn reordering_gathers_by_the_order() {
        // Cycles of several lengths, fixed points, and an order that is no permutation.
        for order in [
            vec![2u32, 0, 1, 3, 5, 4, 9, 6, 7, 8],
            vec![0, 1, 2],
            vec![1, 1, 0],
        ] {
            let items: Vec<u32> = (0..order.len() as u32).map(|i| 100 + i).collect();
            let expect: Vec<u32> = order.iter().map(|&i| items[i as usize]).collect();
            let (mut got, mut o) = (items.clone(), order.clone());
            reorder(&mut got, &mut o);
            assert_eq!(got, expect, "{order:?}");
            assert_eq!(o, (0..order.len() as u32).collect::<Vec<_>>());
        }
    }

    #[test]
    fn the_median_split_bvh_finds_every_hit() {
        // Coincident triangles: every ray through them reports the nearest.
        use crate::geometry::Ray;
        let tri = |z: f32| {
            [
                glam::Vec3::new(-1.0, -1.0, z),
                glam::Vec3::new(1.0, -1.0, z),
                glam::Vec3::new(0.0, 1.0, z),
            ]
        };
        let mut tris = vec![tri(1.0); 3000];
        tris.push(tri(0.5));
        let (prims, meshes) = crate::geometry::meshes::triangle_soup(&tris, 0);
        let accel = Accel::build(prims, meshes);
        let hit = accel
            .intersect(&Ray {
                o: glam::Vec3::new(0.0, 0.0, -1.0),
                d: glam::Vec3::Z,
                tmax: f32::INFINITY,
            })
            .expect("hit");
        assert!((hit.t - 1.5).abs() < 1e-4, "t = {}", hit.t);
    }
}
