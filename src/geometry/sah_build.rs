//! A BVH2 for scenes of few primitives, built top-down by binned SAH on the calling thread.
//!
//! obvhs' PLOC build asks rayon for its thread count and runs its reinsertion pass as a
//! parallel iterator, so even a scene of two spheres started the worker pool: two threads
//! created, each with its stack and malloc arena, spinning while the main thread built a
//! tree of two leaves (~0.5 ms of CPU of a small scene's ~2 ms `spektral info`). Below
//! [`SMALL_SCENE`] primitives PLOC's searches run sequentially anyway, and a binned SAH tree
//! is at least as good as PLOC's there, so the tree is built here and no thread is started.
//! The CWBVH collapse that follows is sequential below 100k nodes.

use obvhs::aabb::Aabb;
use obvhs::bvh2::{Bvh2, node::Bvh2Node};

/// Primitive count below which [`sah_bvh2`] builds the tree (obvhs' PLOC searches for pairs
/// sequentially below 4,000 nodes).
pub(super) const SMALL_SCENE: usize = 4096;

/// Centroid bins per axis of a split search.
const BINS: usize = 16;

/// A BVH2 with one primitive per leaf (the CWBVH collapse gathers leaves), children of a
/// node side by side at `first_index`, every child after its parent. Each node splits its
/// boxes where the surface area heuristic is lowest among `BINS` centroid bins on the three
/// axes; a node whose centroids coincide splits at its median (ties are broken by index, so
/// the tree depends on the boxes alone).
pub(super) fn sah_bvh2(aabbs: &[Aabb]) -> Bvh2 {
    let n = aabbs.len();
    assert!(n > 0, "no boxes to build a BVH over");
    let centers: Vec<glam::Vec3A> = aabbs.iter().map(Aabb::center).collect();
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
            bounds = bounds.union(&aabbs[i as usize]);
            cbounds.extend(centers[i as usize]);
        }
        if slice.len() == 1 {
            nodes[node] = Bvh2Node::new(bounds, 1, first as u32);
            continue;
        }
        let mid = match best_split(slice, aabbs, &centers, &cbounds) {
            Some((axis, plane)) => {
                partition(slice, |i| bin_of(centers[i][axis], axis, &cbounds) < plane)
            }
            None => 0,
        };
        let mid = if mid == 0 || mid == slice.len() {
            // Coincident centroids (or no cheaper split): halve in index order.
            let mid = slice.len() / 2;
            let e = cbounds.max - cbounds.min;
            let axis = if e.x >= e.y && e.x >= e.z {
                0
            } else if e.y >= e.z {
                1
            } else {
                2
            };
            slice.select_nth_unstable_by(mid, |&a, &b| {
                centers[a as usize][axis]
                    .total_cmp(&centers[b as usize][axis])
                    .then(a.cmp(&b))
            });
            mid
        } else {
            mid
        };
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

/// The centroid bin of coordinate `c` on `axis` within the centroid bounds.
fn bin_of(c: f32, axis: usize, cbounds: &Aabb) -> usize {
    let lo = cbounds.min[axis];
    let extent = cbounds.max[axis] - lo;
    if extent <= 0.0 {
        return 0;
    }
    (((c - lo) / extent * BINS as f32) as usize).min(BINS - 1)
}

/// The (axis, first bin of the right side) of the cheapest binned SAH split, or None when
/// every centroid falls in one bin on every axis.
fn best_split(
    slice: &[u32],
    aabbs: &[Aabb],
    centers: &[glam::Vec3A],
    cbounds: &Aabb,
) -> Option<(usize, usize)> {
    let mut best: Option<(f32, usize, usize)> = None;
    for axis in 0..3 {
        if cbounds.max[axis] - cbounds.min[axis] <= 0.0 {
            continue;
        }
        let mut count = [0u32; BINS];
        let mut boxes = [Aabb::empty(); BINS];
        for &i in slice {
            let b = bin_of(centers[i as usize][axis], axis, cbounds);
            count[b] += 1;
            boxes[b] = boxes[b].union(&aabbs[i as usize]);
        }
        // Areas and counts of bins [plane, BINS), swept from the right.
        let mut right_area = [0.0f32; BINS];
        let mut right_count = [0u32; BINS];
        let (mut acc, mut c) = (Aabb::empty(), 0u32);
        for b in (1..BINS).rev() {
            acc = acc.union(&boxes[b]);
            c += count[b];
            right_area[b] = if c > 0 { acc.half_area() } else { 0.0 };
            right_count[b] = c;
        }
        let (mut acc, mut c) = (Aabb::empty(), 0u32);
        for plane in 1..BINS {
            acc = acc.union(&boxes[plane - 1]);
            c += count[plane - 1];
            if c == 0 || right_count[plane] == 0 {
                continue;
            }
            let cost = acc.half_area() * c as f32 + right_area[plane] * right_count[plane] as f32;
            if best.is_none_or(|(b, _, _)| cost < b) {
                best = Some((cost, axis, plane));
            }
        }
    }
    best.map(|(_, axis, plane)| (axis, plane))
}

/// Moves the entries for which `left` holds to the front, keeping each side's order; returns
/// how many there are.
fn partition(slice: &mut [u32], left: impl Fn(usize) -> bool) -> usize {
    let (l, r): (Vec<u32>, Vec<u32>) = slice.iter().partition(|&&i| left(i as usize));
    let mid = l.len();
    slice[..mid].copy_from_slice(&l);
    slice[mid..].copy_from_slice(&r);
    mid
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
        let spread: Vec<Aabb> = (0..500)
            .map(|i| {
                let f = (i as f32 * 0.618_034).fract();
                let o = Vec3A::new(f * 100.0, (f * 7.3).fract() * 50.0, i as f32 * 0.01);
                Aabb::new(o, o + Vec3A::splat(0.5 + f))
            })
            .collect();
        let coincident = vec![Aabb::new(Vec3A::ZERO, Vec3A::ONE); 300];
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
