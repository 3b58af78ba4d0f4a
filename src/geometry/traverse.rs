//! The CWBVH traversal kernel: obvhs' node layout and visiting order, with a node test that
//! costs less per node. Every node's box test computes the same floats as obvhs'
//! `intersect_ray_simd` (the same products, sums, min/max in the same operand order), the
//! children are visited in the same order, so hits are the same bits; what changes is how
//! the work is done:
//! - the eight children's 8-bit planes are widened to floats by vector unpacks (obvhs
//!   converts them byte by byte, 48 scalar conversions a node);
//! - which of a child's planes is near and which far depends only on the ray's octant, so
//!   it is chosen once per ray as byte offsets into the node, not per node;
//! - the traversal hit mask is built from the eight-bit box mask: the internal children by
//!   one table lookup (a child in slot s goes to bit 24 + (s ^ octant)), the leaves by a
//!   loop over the few that were hit, where obvhs loops over all eight lanes;
//! - on x86-64-v3 one 8-wide AVX test replaces the two 4-wide SSE ones.

use glam::Vec3A;
use obvhs::cwbvh::node::CwBvhNode;
#[cfg(target_arch = "x86_64")]
use std::arch::x86_64::*;

/// obvhs' node test clamps a box's entry distance to at least this (BVH units).
const EPSILON: f32 = 0.0001;

/// Deepest traversal stack; as obvhs', a push beyond it overwrites the top entry.
pub(crate) const STACK_SIZE: usize = 32;

/// What every node test of one ray needs, fixed before traversal.
#[derive(Clone, Copy, Debug)]
pub(crate) struct NodeRay {
    pub origin: Vec3A,
    pub inv_direction: Vec3A,
    /// Far end in BVH units (the closest hit so far shortens it).
    pub tmax: f32,
    /// obvhs' `oct_inv4` (the octant's inverse in every byte).
    pub oct_inv4: u32,
    /// Byte offsets into a node of the near and far plane arrays of x, y, z.
    near: [usize; 3],
    far: [usize; 3],
}

impl NodeRay {
    pub fn new(ray: &obvhs::ray::Ray) -> Self {
        let d = ray.direction;
        let oct_inv4 = (if d.x < 0.0 { 0 } else { 0x0404_0404 })
            | (if d.y < 0.0 { 0 } else { 0x0202_0202 })
            | (if d.z < 0.0 { 0 } else { 0x0101_0101 });
        let (min_x, max_x) = (
            std::mem::offset_of!(CwBvhNode, child_min_x),
            std::mem::offset_of!(CwBvhNode, child_max_x),
        );
        let (min_y, max_y) = (
            std::mem::offset_of!(CwBvhNode, child_min_y),
            std::mem::offset_of!(CwBvhNode, child_max_y),
        );
        let (min_z, max_z) = (
            std::mem::offset_of!(CwBvhNode, child_min_z),
            std::mem::offset_of!(CwBvhNode, child_max_z),
        );
        let pick = |neg: bool, lo: usize, hi: usize| if neg { (hi, lo) } else { (lo, hi) };
        let (nx, fx) = pick(d.x < 0.0, min_x, max_x);
        let (ny, fy) = pick(d.y < 0.0, min_y, max_y);
        let (nz, fz) = pick(d.z < 0.0, min_z, max_z);
        NodeRay {
            origin: ray.origin,
            inv_direction: ray.inv_direction,
            tmax: ray.tmax,
            oct_inv4,
            near: [nx, ny, nz],
            far: [fx, fy, fz],
        }
    }
}

/// `INNER_BITS[oct][m]`: bit s ^ oct set for every bit s of m (the traversal order of a
/// node's internal children, which obvhs encodes as 24 + (slot ^ octant)).
static INNER_BITS: [[u8; 256]; 8] = {
    let mut t = [[0u8; 256]; 8];
    let mut oct = 0;
    while oct < 8 {
        let mut m = 0;
        while m < 256 {
            let mut bits = 0u8;
            let mut s = 0;
            while s < 8 {
                if m & (1 << s) != 0 {
                    bits |= 1 << (s ^ oct);
                }
                s += 1;
            }
            t[oct][m] = bits;
            m += 1;
        }
        oct += 1;
    }
    t
};

/// The traversal hit mask of a node from the mask of children whose boxes the ray meets
/// (bit i: child i): the internal children in the top byte in visiting order, the hit
/// leaves' primitives (each leaf's unary count at its offset) in the low 24 bits.
#[inline(always)]
fn hit_mask(node: &CwBvhNode, ray: &NodeRay, boxes: u32) -> u32 {
    let imask = node.imask as u32;
    let inner = INNER_BITS[(ray.oct_inv4 & 7) as usize][(boxes & imask) as usize] as u32;
    let mut mask = inner << 24;
    let mut leaves = boxes & !imask;
    while leaves != 0 {
        let meta = node.child_meta[leaves.trailing_zeros() as usize] as u32;
        mask |= (meta >> 5) << (meta & 31);
        leaves &= leaves - 1;
    }
    mask
}

/// The ray's offset and inverse direction in the node's quantised frame (obvhs' formulas).
#[inline(always)]
fn node_frame(node: &CwBvhNode, ray: &NodeRay) -> (Vec3A, Vec3A) {
    let e = node.compute_extent();
    let adj_dir = e * ray.inv_direction;
    let adj_orig = (Vec3A::from(node.p) - ray.origin) * ray.inv_direction;
    (adj_dir, adj_orig)
}

/// The node test with SSE2 (baseline x86-64): two groups of four children.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
pub(crate) fn node_hits_sse(node: &CwBvhNode, ray: &NodeRay) -> u32 {
    let (adj_dir, adj_orig) = node_frame(node, ray);
    let base = node as *const CwBvhNode as *const u8;
    // SAFETY: SSE2 is part of baseline x86-64; every offset is one of a node's 8-byte plane
    // arrays, so each 8-byte load stays inside the node.
    unsafe {
        let zero = _mm_setzero_si128();
        let planes = |off: usize| -> (__m128, __m128) {
            let b = _mm_loadl_epi64(base.add(off) as *const __m128i);
            let w = _mm_unpacklo_epi8(b, zero);
            (
                _mm_cvtepi32_ps(_mm_unpacklo_epi16(w, zero)),
                _mm_cvtepi32_ps(_mm_unpackhi_epi16(w, zero)),
            )
        };
        let dir = [
            _mm_set1_ps(adj_dir.x),
            _mm_set1_ps(adj_dir.y),
            _mm_set1_ps(adj_dir.z),
        ];
        let orig = [
            _mm_set1_ps(adj_orig.x),
            _mm_set1_ps(adj_orig.y),
            _mm_set1_ps(adj_orig.z),
        ];
        let mut tmin = [[_mm_setzero_ps(); 3]; 2];
        let mut tmax = [[_mm_setzero_ps(); 3]; 2];
        for a in 0..3 {
            let (n0, n1) = planes(ray.near[a]);
            let (f0, f1) = planes(ray.far[a]);
            tmin[0][a] = _mm_add_ps(_mm_mul_ps(n0, dir[a]), orig[a]);
            tmin[1][a] = _mm_add_ps(_mm_mul_ps(n1, dir[a]), orig[a]);
            tmax[0][a] = _mm_add_ps(_mm_mul_ps(f0, dir[a]), orig[a]);
            tmax[1][a] = _mm_add_ps(_mm_mul_ps(f1, dir[a]), orig[a]);
        }
        let eps = _mm_set1_ps(EPSILON);
        let far = _mm_set1_ps(ray.tmax);
        let mut boxes = 0u32;
        for h in 0..2 {
            let [x, y, z] = tmin[h];
            let t0 = _mm_max_ps(_mm_max_ps(x, _mm_max_ps(y, z)), eps);
            let [x, y, z] = tmax[h];
            let t1 = _mm_min_ps(_mm_min_ps(x, _mm_min_ps(y, z)), far);
            boxes |= (_mm_movemask_ps(_mm_cmple_ps(t0, t1)) as u32) << (4 * h);
        }
        hit_mask(node, ray, boxes)
    }
}

/// The node test with AVX2: all eight children at once (the same floats as the SSE test).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma,bmi1,bmi2,lzcnt,popcnt")]
#[inline]
pub(crate) fn node_hits_avx2(node: &CwBvhNode, ray: &NodeRay) -> u32 {
    let (adj_dir, adj_orig) = node_frame(node, ray);
    let base = node as *const CwBvhNode as *const u8;
    // SAFETY: as in `node_hits_sse`; this copy runs only where AVX2 was detected.
    unsafe {
        let planes = |off: usize| -> __m256 {
            _mm256_cvtepi32_ps(_mm256_cvtepu8_epi32(_mm_loadl_epi64(
                base.add(off) as *const __m128i
            )))
        };
        let dir = [
            _mm256_set1_ps(adj_dir.x),
            _mm256_set1_ps(adj_dir.y),
            _mm256_set1_ps(adj_dir.z),
        ];
        let orig = [
            _mm256_set1_ps(adj_orig.x),
            _mm256_set1_ps(adj_orig.y),
            _mm256_set1_ps(adj_orig.z),
        ];
        let near = |a: usize| _mm256_add_ps(_mm256_mul_ps(planes(ray.near[a]), dir[a]), orig[a]);
        let far = |a: usize| _mm256_add_ps(_mm256_mul_ps(planes(ray.far[a]), dir[a]), orig[a]);
        let t0 = _mm256_max_ps(
            _mm256_max_ps(near(0), _mm256_max_ps(near(1), near(2))),
            _mm256_set1_ps(EPSILON),
        );
        let t1 = _mm256_min_ps(
            _mm256_min_ps(far(0), _mm256_min_ps(far(1), far(2))),
            _mm256_set1_ps(ray.tmax),
        );
        let boxes = _mm256_movemask_ps(_mm256_cmp_ps::<_CMP_LE_OS>(t0, t1)) as u32;
        hit_mask(node, ray, boxes)
    }
}

/// The portable node test (the same floats, one child at a time).
#[cfg(not(target_arch = "x86_64"))]
#[inline(always)]
pub(crate) fn node_hits_sse(node: &CwBvhNode, ray: &NodeRay) -> u32 {
    let (adj_dir, adj_orig) = node_frame(node, ray);
    let bytes = bytemuck::bytes_of(node);
    let mut boxes = 0u32;
    for i in 0..8 {
        let plane = |off: usize, a: usize| {
            let (d, o) = (
                [adj_dir.x, adj_dir.y, adj_dir.z][a],
                [adj_orig.x, adj_orig.y, adj_orig.z][a],
            );
            bytes[off + i] as f32 * d + o
        };
        let t0 = plane(ray.near[0], 0)
            .max(plane(ray.near[1], 1).max(plane(ray.near[2], 2)))
            .max(EPSILON);
        let t1 = plane(ray.far[0], 0)
            .min(plane(ray.far[1], 1).min(plane(ray.far[2], 2)))
            .min(ray.tmax);
        boxes |= u32::from(t0 <= t1) << i;
    }
    hit_mask(node, ray, boxes)
}

/// The node test of a compiled copy: `AVX2` only in the copy built for x86-64-v3.
#[inline(always)]
pub(crate) fn node_hits<const AVX2: bool>(node: &CwBvhNode, ray: &NodeRay) -> u32 {
    #[cfg(target_arch = "x86_64")]
    if AVX2 {
        // SAFETY: the AVX2 copy is only reached from the x86-64-v3 traversal, which runs
        // only on a CPU that has these features.
        return unsafe { node_hits_avx2(node, ray) };
    }
    node_hits_sse(node, ray)
}

/// A traversal stack of (node group, hit bits) pairs, as obvhs' (no initialisation).
pub(crate) struct Stack {
    data: [std::mem::MaybeUninit<(u32, u32)>; STACK_SIZE],
    len: usize,
}

impl Stack {
    #[inline(always)]
    pub fn new() -> Self {
        Stack {
            data: [std::mem::MaybeUninit::uninit(); STACK_SIZE],
            len: 0,
        }
    }

    /// Beyond the last slot a push overwrites it (obvhs' behaviour, kept for equal hits).
    #[inline(always)]
    pub fn push(&mut self, v: (u32, u32)) {
        // SAFETY: `len` stays below STACK_SIZE (it is capped at STACK_SIZE − 1 here and
        // only decremented elsewhere), so the slot exists; no bounds check in the loop.
        unsafe {
            *self.data.get_unchecked_mut(self.len) = std::mem::MaybeUninit::new(v);
        }
        self.len = (self.len + 1).min(STACK_SIZE - 1);
    }

    #[inline(always)]
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The top entry; only called on a non-empty stack.
    #[inline(always)]
    pub fn pop(&mut self) -> (u32, u32) {
        self.len -= 1;
        // SAFETY: slots below `len` (< STACK_SIZE) were written by `push`.
        unsafe { self.data.get_unchecked(self.len).assume_init() }
    }
}

/// True when every index the traversal kernel can form from `nodes` stays in range: each
/// node's internal children lie below `nodes.len()`, and each leaf's primitive slots below
/// `prims` within the 24 bits the hit mask gives them (so none spills into the byte of
/// internal children). [`traverse_cwbvh!`] reads nodes unchecked, and its callers their
/// primitives, only on trees this accepts.
pub(crate) fn indices_in_range(nodes: &[CwBvhNode], prims: usize) -> bool {
    !nodes.is_empty()
        && nodes.iter().all(|node| {
            let internal = node.imask.count_ones() as usize;
            let children_fit =
                internal == 0 || node.child_base_idx as usize + internal <= nodes.len();
            children_fit
                && (0..8).filter(|&i| node.imask & (1 << i) == 0).all(|i| {
                    let meta = node.child_meta[i] as u32;
                    let count_bits = meta >> 5;
                    if count_bits == 0 {
                        return true;
                    }
                    // The highest slot the hit mask sets for this leaf.
                    let top = (meta & 31) + (31 - count_bits.leading_zeros());
                    top < 24 && (node.primitive_base_idx as usize + top as usize) < prims
                })
        })
}

/// Visits a CWBVH's nodes in obvhs' order (its `traverse!`): `$node_test` (an expression of
/// `$node`) gives a node's hit mask, `$body` runs for each primitive slot `$prim` (a `u32`)
/// of the leaves hit and may `break` out of a labelled block around the macro. `$nodes`
/// must be a tree [`indices_in_range`] accepts: its nodes are read without bounds checks,
/// and each `$prim` is then below the primitive count it was checked with.
macro_rules! traverse_cwbvh {
    ($nodes:expr, $oct_inv4:expr, $node:ident, $node_test:expr, $prim:ident, $body:block) => {{
        let nodes: &[obvhs::cwbvh::node::CwBvhNode] = $nodes;
        let oct_inv4: u32 = $oct_inv4;
        let mut stack = $crate::geometry::traverse::Stack::new();
        let (mut group_base, mut group_bits) = (0u32, 0x8000_0000u32);
        let (mut prim_base, mut prim_bits) = (0u32, 0u32);
        loop {
            while prim_bits != 0 {
                let local = 31 - prim_bits.leading_zeros();
                prim_bits &= !(1u32 << local);
                let $prim = prim_base + local;
                $body
            }
            if group_bits & 0xff00_0000 != 0 {
                let hits_imask = group_bits;
                let offset = 31 - hits_imask.leading_zeros();
                group_bits &= !(1u32 << offset);
                if group_bits & 0xff00_0000 != 0 {
                    stack.push((group_base, group_bits));
                }
                let slot = (offset - 24) ^ (oct_inv4 & 0xff);
                let relative = (hits_imask & !(0xffff_ffffu32 << slot)).count_ones();
                // SAFETY: `relative` counts the internal children below this one, so it is
                // below the node's internal count, and `indices_in_range` (the macro's
                // contract) put child_base_idx + that count within `nodes`.
                let $node = unsafe { nodes.get_unchecked((group_base + relative) as usize) };
                let mask: u32 = $node_test;
                group_base = $node.child_base_idx;
                prim_base = $node.primitive_base_idx;
                group_bits = (mask & 0xff00_0000) | $node.imask as u32;
                prim_bits = mask & 0x00ff_ffff;
            } else {
                group_bits = 0;
            }
            if prim_bits == 0 && group_bits & 0xff00_0000 == 0 {
                if stack.is_empty() {
                    break;
                }
                (group_base, group_bits) = stack.pop();
            }
        }
    }};
}
pub(crate) use traverse_cwbvh;

#[cfg(test)]
mod tests {
    use super::*;

    /// The index check accepts obvhs' trees and refuses one whose children or leaf slots
    /// point past the node or primitive arrays.
    #[test]
    fn index_check_refuses_out_of_range_trees() {
        use obvhs::{BvhBuildParams, aabb::Aabb, cwbvh::builder::build_cwbvh};
        let boxes: Vec<Aabb> = (0..500)
            .map(|i| {
                let c = Vec3A::new((i % 10) as f32, (i / 10 % 10) as f32, (i / 100) as f32);
                Aabb::new(c, c + Vec3A::splat(0.5))
            })
            .collect();
        let bvh = build_cwbvh(
            &boxes,
            BvhBuildParams::medium_build(),
            &mut std::time::Duration::default(),
        );
        assert!(indices_in_range(&bvh.nodes, boxes.len()));
        assert!(!indices_in_range(&bvh.nodes, boxes.len() - 1));
        assert!(!indices_in_range(&[], 0));
        let mut bad = bvh.nodes.clone();
        let inner = bad
            .iter()
            .position(|n| n.imask != 0)
            .expect("an inner node");
        bad[inner].child_base_idx = bad.len() as u32;
        assert!(!indices_in_range(&bad, boxes.len()));
        let mut spill = bvh.nodes.clone();
        let (node, slot) = spill
            .iter()
            .enumerate()
            .find_map(|(k, n)| {
                (0..8)
                    .find(|&i| n.imask & (1 << i) == 0 && n.child_meta[i] != 0)
                    .map(|i| (k, i))
            })
            .expect("a leaf");
        // A leaf whose slots would run into the hit mask's byte of internal children.
        spill[node].child_meta[slot] = 0b1110_0000 | 22;
        spill[node].primitive_base_idx = 0;
        assert!(!indices_in_range(&spill, usize::MAX));
    }

    #[test]
    fn inner_bits_permute_slots_by_the_octant() {
        for oct in 0..8usize {
            for s in 0..8usize {
                assert_eq!(INNER_BITS[oct][1 << s], 1 << (s ^ oct));
            }
            assert_eq!(INNER_BITS[oct][0xff], 0xff);
        }
    }
}

/// The kernel visits exactly what obvhs' `traverse!` with its own node test visits, in the
/// same order, with the far end shortened along the way as a closest-hit search does: on
/// boxes of every size (deep and shallow trees), rays from inside and outside, along axes
/// and with negative zeros.
#[cfg(all(test, target_arch = "x86_64"))]
mod same_as_obvhs {
    use super::*;
    use glam::UVec2;
    use obvhs::{BvhBuildParams, aabb::Aabb, cwbvh::builder::build_cwbvh, ray::Ray};

    #[test]
    fn visits_the_same_primitives_in_the_same_order() {
        let state = std::cell::Cell::new(0x2545_f491_4f6c_dd1du64);
        let next = || {
            let mut x = state.get();
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            state.set(x);
            (x >> 40) as f32 / (1u64 << 24) as f32
        };
        let point = |s: f32| Vec3A::new(next(), next(), next()) * s - Vec3A::splat(s / 2.0);
        let boxes: Vec<Aabb> = (0..3000)
            .map(|i| {
                let c = point(20.0);
                let e = if i % 50 == 0 { 8.0 } else { 0.6 };
                Aabb::new(c - point(e).abs(), c + point(e).abs())
            })
            .collect();
        let bvh = build_cwbvh(
            &boxes,
            BvhBuildParams::medium_build(),
            &mut std::time::Duration::default(),
        );
        assert!(indices_in_range(&bvh.nodes, boxes.len()));
        let avx2 = std::arch::is_x86_feature_detected!("avx2")
            && std::arch::is_x86_feature_detected!("fma")
            && std::arch::is_x86_feature_detected!("bmi1")
            && std::arch::is_x86_feature_detected!("bmi2")
            && std::arch::is_x86_feature_detected!("lzcnt")
            && std::arch::is_x86_feature_detected!("popcnt");
        // A stand-in for a primitive's hit distance, the same on both sides.
        let t_of = |prim: u32, len: f32| {
            ((prim.wrapping_mul(2_654_435_761) >> 8) as f32) / (1u32 << 24) as f32 * len
        };
        let (mut visits, mut rays_with_visits) = (0usize, 0usize);
        for k in 0..4000 {
            let o = if k % 3 == 0 { point(10.0) } else { point(60.0) };
            let mut d = (point(20.0) - o).normalize();
            match k % 7 {
                0 => d = Vec3A::new(0.0, 0.0, if k % 2 == 0 { 1.0 } else { -1.0 }),
                1 => d = Vec3A::new(-0.0, 1.0, -0.0),
                _ => {}
            }
            let tmax = if k % 2 == 0 {
                f32::INFINITY
            } else {
                80.0 * next()
            };
            let ray = Ray::new(o, d, 0.0, tmax);

            let mut expect = Vec::new();
            let mut traverse_ray = ray;
            let mut state = bvh.new_traversal(ray.direction);
            let mut node;
            obvhs::traverse!(
                bvh,
                node,
                state,
                node.intersect_ray(&traverse_ray, state.oct_inv4),
                {
                    let p = state.primitive_id;
                    expect.push(p);
                    let t = t_of(p, 80.0);
                    if t < traverse_ray.tmax {
                        traverse_ray.tmax = t;
                    }
                }
            );

            let copies: &[bool] = if avx2 { &[false, true] } else { &[false] };
            for &wide in copies {
                let mut got = Vec::new();
                let mut nr = NodeRay::new(&ray);
                traverse_cwbvh!(
                    &bvh.nodes,
                    nr.oct_inv4,
                    node,
                    if wide {
                        // SAFETY: only when the CPU has the features (checked above).
                        unsafe { node_hits_avx2(node, &nr) }
                    } else {
                        node_hits_sse(node, &nr)
                    },
                    prim,
                    {
                        got.push(prim);
                        let t = t_of(prim, 80.0);
                        if t < nr.tmax {
                            nr.tmax = t;
                        }
                    }
                );
                assert_eq!(got, expect, "ray {k} (avx2: {wide})");
            }
            visits += expect.len();
            rays_with_visits += usize::from(!expect.is_empty());
        }
        // The rays met enough of the tree for the comparison to mean something.
        assert!(
            rays_with_visits > 2000 && visits > 8000,
            "{rays_with_visits} rays, {visits} visits"
        );
    }
}
