//! The BVH's mesh triangles ready for the hit test: per primitive, in the BVH's leaf order,
//! the first corner and the two edges Möller–Trumbore starts from. A test then reads 36
//! contiguous bytes where it read a triangle reference and gathered three corners from the
//! vertex pool (three index checks, three scattered loads and two subtractions a test, ~5
//! tests a ray on a 32k-triangle sphere). The edges are the floats the test computed
//! itself (`p1 − p0`, `p2 − p0`), so every hit is the same bits.

use super::primitive::intersect_triangle_edges;
use super::{Meshes, Primitive, Ray};
use glam::Vec3;

/// A triangle's first corner and its edges to the other two.
#[derive(Clone, Copy, Debug, Default)]
struct Edges {
    p0: Vec3,
    e1: Vec3,
    e2: Vec3,
}

/// [`Edges`] of primitive i at index i (zeros, never read, for primitives that are not
/// triangles).
#[derive(Clone, Debug, Default)]
pub(crate) struct LeafTriangles(Vec<Edges>);

impl LeafTriangles {
    pub fn new(prims: &[Primitive], meshes: &Meshes) -> Self {
        LeafTriangles(
            prims
                .iter()
                .map(|p| match p {
                    Primitive::Triangle(t) => {
                        let [p0, p1, p2] = meshes.corners(t);
                        Edges {
                            p0,
                            e1: p1 - p0,
                            e2: p2 - p0,
                        }
                    }
                    _ => Edges::default(),
                })
                .collect(),
        )
    }

    /// Möller–Trumbore on triangle primitive `i` with the ray's far end at `tmax`: (t, b1,
    /// b2) as [`Meshes::intersect`] gives them.
    #[inline(always)]
    pub fn intersect(&self, i: usize, ray: &Ray) -> Option<(f32, f32, f32)> {
        let e = &self.0[i];
        intersect_triangle_edges(e.p0, e.e1, e.e2, ray)
    }

    /// Bytes held, for `spektral info`.
    pub fn bytes(&self) -> u64 {
        (self.0.capacity() * size_of::<Edges>()) as u64
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::meshes::triangle_soup;

    /// The edge form hits what the pooled triangle hits, with the same bits, and misses
    /// what it misses.
    #[test]
    fn the_same_hits_as_the_pooled_triangles() {
        let tris = [
            [
                Vec3::new(0.1, 0.2, 3.0),
                Vec3::new(1.7, -0.3, 2.9),
                Vec3::new(0.4, 1.9, 3.3),
            ],
            [
                Vec3::new(-1e3, -1e3, 7.0),
                Vec3::new(1e3, -1e3, 7.5),
                Vec3::new(0.0, 2e3, 6.5),
            ],
        ];
        let (prims, meshes) = triangle_soup(&tris, 0);
        let leaf = LeafTriangles::new(&prims, &meshes);
        let (mut hits, mut misses) = (0, 0);
        for k in 0..400 {
            let (x, y) = ((k % 20) as f32 * 0.11 - 0.5, (k / 20) as f32 * 0.12 - 0.6);
            let ray = Ray::new(
                Vec3::new(x, y, 0.0),
                Vec3::new(0.01 * x, -0.02, 1.0).normalize(),
                if k % 3 == 0 { 5.0 } else { f32::INFINITY },
            );
            for (i, p) in prims.iter().enumerate() {
                let Primitive::Triangle(t) = p else {
                    unreachable!()
                };
                let want = meshes.intersect(t, &ray);
                let got = leaf.intersect(i, &ray);
                let bits =
                    |h: Option<(f32, f32, f32)>| h.map(|(a, b, c)| [a, b, c].map(f32::to_bits));
                assert_eq!(bits(got), bits(want), "ray {k}, triangle {i}");
                if want.is_some() {
                    hits += 1
                } else {
                    misses += 1
                }
            }
        }
        assert!(hits > 100 && misses > 100, "{hits} hits, {misses} misses");
    }
}
