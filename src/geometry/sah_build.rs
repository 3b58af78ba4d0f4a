//! A BVH2 for scenes of few primitives, built top-down by a full SAH sweep on the calling
//! thread.
//!
//! obvhs' PLOC build asks rayon for its thread count and runs its reinsertion pass as a
//! parallel iterator, so even a scene of two spheres started the worker pool: two threads
//! created, each with its stack and malloc arena, spinning while the main thread built a
//! tree of two leaves (~0.7 ms of CPU of a small scene's ~2.9 ms `spektral info`; a render
//! starts the pool anyway, `info` and library loads need none). Below [`SMALL_SCENE`]
//! primitives the tree is built here instead: every split the surface area heuristic can
//! choose is tried (O(n log² n), a few µs at this size), which gives trees at least as
//! good as PLOC's. The CWBVH collapse that follows is sequential below 100k nodes.

use obvhs::aabb::Aabb;
use obvhs::bvh2::{Bvh2, node::Bvh2Node};

/// Primitive count below which [`sah_bvh2`] builds the tree. Small enough that the sweep
/// costs less than the worker pool it saves, and that every scene of meshes (where PLOC's
/// tree is the measured one) keeps it.
pub(super) const SMALL_SCENE: usize = 64;

/// A BVH2 with one primitive per leaf (the CWBVH collapse gathers leaves), children of a
/// node side by side at `first_index`, every child after its parent. Each node splits its
/// boxes, sorted by centroid on one axis, where the surface area heuristic is lowest over
/// all three axes and every position (ties broken by index, so the tree depends on the
/// boxes alone).
pub(super) fn sah_bvh2(aabbs: &[Aabb]) -> Bvh2 {
    let n = aabbs.len();
    assert!(n > 0, "no boxes to build a BVH over");
    let centers: Vec<glam::Vec3A> = aabbs.iter().map(Aabb::center).collect();
    let mut order: Vec<u32> = (0..n as u32).collect();
    let mut nodes = vec![Bvh2Node::default(); 2 * n - 1];
    let mut next = 1;
    let mut depth = 0;
    let mut right_area = vec![0.0f32; n];
    // (node, first, end, depth) of the boxes order[first..end]
    let mut stack = vec![(0usize, 0usize, n, 1usize)];
    while let Some((node, first, end, d)) = stack.pop() {
        depth = depth.max(d);
        let slice = &mut order[first..end];
        let bounds = slice
            .iter()
            .fold(Aabb::empty(), |b, &i| b.union(&aabbs[i as usize]));
        if slice.len() == 1 {
            nodes[node] = Bvh2Node::new(bounds, 1, first as u32);
            continue;
        }
        // (cost, axis, boxes on the left)
        let mut best = (f32::INFINITY, 0usize, slice.len() / 2);
        for axis in 0..3 {
            sort_on(slice, &centers, axis);
            let m = slice.len();
            let mut acc = Aabb::empty();
            for k in (1..m).rev() {
                acc = acc.union(&aabbs[slice[k] as usize]);
                right_area[k] = acc.half_area();
            }
            let mut acc = Aabb::empty();
            for k in 1..m {
                acc = acc.union(&aabbs[slice[k - 1] as usize]);
                let cost = acc.half_area() * k as f32 + right_area[k] * (m - k) as f32;
                if cost < best.0 {
                    best = (cost, axis, k);
                }
            }
        }
        let (_, axis, mid) = best;
        sort_on(slice, &centers, axis);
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

/// Sorts box indices by centroid along `axis`, ties by index.
fn sort_on(slice: &mut [u32], centers: &[glam::Vec3A], axis: usize) {
    slice.sort_unstable_by(|&a, &b| {
        centers[a as usize][axis]
            .total_cmp(&centers[b as usize][axis])
            .then(a.cmp(&b))
    });
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec3A;

    fn check_tree(bvh: &Bvh2, n: usize) {
        let mut seen = bvh.primitive_indices.clone();
        seen.sort_unstable();
        assert_eq!(seen, (0..n as u32).collect::<Vec<_>>());
        // Every node's box holds its children's; every child comes after its parent.
        let mut leaves = 0;
        for (i, node) in bvh.nodes.iter().enumerate() {
            if node.is_leaf() {
                leaves += 1;
                continue;
            }
            for c in [node.first_index, node.first_index + 1] {
                assert!(c as usize > i);
                let child = bvh.nodes[c as usize].aabb();
                assert!(
                    node.aabb().min.cmple(child.min).all()
                        && node.aabb().max.cmpge(child.max).all()
                );
            }
        }
        assert_eq!(leaves, n);
    }

    #[test]
    fn every_box_lands_in_one_leaf_whatever_their_layout() {
        let spread: Vec<Aabb> = (0..SMALL_SCENE - 1)
            .map(|i| {
                let f = (i as f32 * 0.618_034).fract();
                let o = Vec3A::new(f * 100.0, (f * 7.3).fract() * 50.0, i as f32 * 0.01);
                Aabb::new(o, o + Vec3A::splat(0.5 + f))
            })
            .collect();
        let coincident = vec![Aabb::new(Vec3A::ZERO, Vec3A::ONE); 40];
        let one = vec![Aabb::new(Vec3A::ZERO, Vec3A::ONE)];
        for boxes in [spread, coincident, one] {
            check_tree(&sah_bvh2(&boxes), boxes.len());
        }
    }

    #[test]
    fn two_clusters_are_split_apart_at_the_root() {
        // Four boxes near x = 0 and four near x = 100: the root's children hold one cluster each.
        let boxes: Vec<Aabb> = (0..8)
            .map(|i| {
                let x = if i % 2 == 0 { 0.0 } else { 100.0 } + i as f32 * 0.1;
                Aabb::new(Vec3A::new(x, 0.0, 0.0), Vec3A::new(x + 1.0, 1.0, 1.0))
            })
            .collect();
        let bvh = sah_bvh2(&boxes);
        check_tree(&bvh, 8);
        let left = bvh.nodes[bvh.nodes[0].first_index as usize].aabb();
        let right = bvh.nodes[bvh.nodes[0].first_index as usize + 1].aabb();
        assert!(left.max.x < 50.0 || left.min.x > 50.0, "{left:?}");
        assert!(right.max.x < 50.0 || right.min.x > 50.0, "{right:?}");
    }
}
