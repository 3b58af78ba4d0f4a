//! Every triangle mesh of a scene in world space, stored indexed: one pool of vertex
//! positions that the BVH's triangles index (three `u32` each), and per mesh its shading
//! normals, uvs, shape and orientation. A triangle is turned into a full [`Triangle`] (its
//! corners, normals and uvs copied out) only where one is needed: at the closest hit and
//! when an emitter samples it. A million-triangle mesh so costs a few bytes per vertex and
//! 24 per triangle instead of 112 per triangle.

use super::primitive::{Triangle, intersect_triangle, intersect_triangle_within};
use super::{AreaSample, Ray};
use glam::{Vec2, Vec3};

/// A mesh triangle by reference: its corners in the pool, its mesh and its index in the
/// mesh as loaded (for mesh attributes; zero-area triangles are left out of the pool).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TriangleRef {
    pub v: [u32; 3],
    pub mesh: u32,
    pub face: u32,
}

/// The meshes of a scene (see the module doc).
#[derive(Clone, Debug, Default)]
pub struct Meshes {
    /// World-space positions of every mesh's vertices, one mesh after another.
    positions: Vec<Vec3>,
    meshes: Vec<MeshInfo>,
}

#[derive(Clone, Debug)]
struct MeshInfo {
    /// Index of the mesh's first vertex in the pool.
    base: u32,
    /// World-space unit shading normals per vertex; empty when the face normal shades.
    normals: Vec<Vec3>,
    /// Per-vertex uvs; empty when the mesh has none (each triangle then gets (0,0), (1,0),
    /// (0,1), as Mitsuba's).
    uvs: Vec<Vec2>,
    shape: u32,
    /// -1 when the shape's normals are flipped.
    orientation: f32,
}

impl Meshes {
    /// Adds a mesh's world-space vertices; returns its id and the index of its first vertex
    /// in the pool. `normals` and `uvs` are per vertex or empty. Errors when the pool would
    /// pass 2³² vertices.
    pub fn add(
        &mut self,
        positions: Vec<Vec3>,
        normals: Vec<Vec3>,
        uvs: Vec<Vec2>,
        shape: u32,
        orientation: f32,
    ) -> Result<(u32, u32), String> {
        debug_assert!(normals.is_empty() || normals.len() == positions.len());
        debug_assert!(uvs.is_empty() || uvs.len() == positions.len());
        let base = self.positions.len();
        if base + positions.len() > u32::MAX as usize || self.meshes.len() >= u32::MAX as usize {
            return Err(format!(
                "the scene's meshes have more than {} vertices",
                u32::MAX
            ));
        }
        if self.positions.is_empty() {
            self.positions = positions; // the common case of one mesh: no copy
        } else {
            self.positions.extend_from_slice(&positions);
        }
        self.meshes.push(MeshInfo {
            base: base as u32,
            normals,
            uvs,
            shape,
            orientation,
        });
        Ok((self.meshes.len() as u32 - 1, base as u32))
    }

    /// A world-space vertex position.
    #[inline(always)]
    pub fn position(&self, v: u32) -> Vec3 {
        self.positions[v as usize]
    }

    /// The triangle's corners.
    #[inline(always)]
    pub fn corners(&self, t: &TriangleRef) -> [Vec3; 3] {
        t.v.map(|v| self.position(v))
    }

    /// Möller–Trumbore on the pooled corners (the same arithmetic as
    /// [`Triangle::intersect_bary`]).
    #[inline(always)]
    pub fn intersect(&self, t: &TriangleRef, ray: &Ray) -> Option<(f32, f32, f32)> {
        intersect_triangle(&self.corners(t), ray)
    }

    /// True when the triangle's corners are in the pool.
    pub fn holds(&self, t: &TriangleRef) -> bool {
        t.v.iter().all(|&v| (v as usize) < self.positions.len())
    }

    /// [`Self::intersect`] for the ray (o, d) up to `tmax`, the corners read unchecked (the
    /// traversal's primitive test, where the ray is not copied per triangle).
    ///
    /// # Safety
    /// `self.holds(t)`.
    #[inline(always)]
    pub unsafe fn intersect_unchecked(
        &self,
        t: &TriangleRef,
        o: Vec3,
        d: Vec3,
        tmax: f32,
    ) -> Option<(f32, f32, f32)> {
        // SAFETY: the caller's contract: every corner index is below the pool's length.
        let p =
            t.v.map(|v| unsafe { *self.positions.get_unchecked(v as usize) });
        intersect_triangle_within(&p, o, d, tmax)
    }

    /// The triangle with its corners, normals and uvs copied out.
    pub fn triangle(&self, t: &TriangleRef) -> Triangle {
        let m = &self.meshes[t.mesh as usize];
        let local = t.v.map(|v| (v - m.base) as usize);
        Triangle {
            p: self.corners(t),
            n: (!m.normals.is_empty()).then(|| local.map(|i| m.normals[i])),
            uv: if m.uvs.is_empty() {
                [Vec2::ZERO, Vec2::X, Vec2::Y]
            } else {
                local.map(|i| m.uvs[i])
            },
            shape: m.shape,
            orientation: m.orientation,
            face: t.face,
        }
    }

    pub fn shape(&self, t: &TriangleRef) -> u32 {
        self.meshes[t.mesh as usize].shape
    }

    pub fn area(&self, t: &TriangleRef) -> f32 {
        super::primitive::triangle_area(&self.corners(t))
    }

    pub fn sample_area(&self, t: &TriangleRef, u: Vec2) -> AreaSample {
        self.triangle(t).sample_area(u)
    }

    /// Bytes held (positions, normals, uvs), for `spektral info`.
    pub fn bytes(&self) -> u64 {
        let per_mesh: usize = self
            .meshes
            .iter()
            .map(|m| {
                m.normals.capacity() * size_of::<Vec3>()
                    + m.uvs.capacity() * size_of::<Vec2>()
                    + size_of::<MeshInfo>()
            })
            .sum();
        (self.positions.capacity() * size_of::<Vec3>() + per_mesh) as u64
    }
}

/// Unconnected triangles as one mesh of `shape` (no normals, default uvs) and their
/// primitives, face k for triangle k: for tests.
#[cfg(test)]
pub(crate) fn triangle_soup(tris: &[[Vec3; 3]], shape: u32) -> (Vec<super::Primitive>, Meshes) {
    let mut meshes = Meshes::default();
    let positions = tris.iter().flatten().copied().collect();
    let (mesh, base) = meshes.add(positions, vec![], vec![], shape, 1.0).unwrap();
    let prims = (0..tris.len() as u32)
        .map(|k| {
            super::Primitive::Triangle(TriangleRef {
                v: [base + 3 * k, base + 3 * k + 1, base + 3 * k + 2],
                mesh,
                face: k,
            })
        })
        .collect();
    (prims, meshes)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A pooled triangle is the triangle it was made from: the same corners, normals, uvs,
    /// shape, orientation and face, and the same intersection bits.
    #[test]
    fn a_pooled_triangle_is_the_triangle() {
        let mut meshes = Meshes::default();
        // A first mesh without normals or uvs, a second with both: indices are pool-wide.
        meshes
            .add(vec![Vec3::ZERO; 5], vec![], vec![], 7, 1.0)
            .unwrap();
        let p = vec![
            Vec3::new(0.1, 0.2, 3.0),
            Vec3::new(1.7, -0.3, 2.9),
            Vec3::new(0.4, 1.9, 3.3),
        ];
        let n = vec![Vec3::Z, Vec3::new(0.0, 0.6, 0.8), Vec3::new(0.6, 0.0, 0.8)];
        let uv = vec![
            Vec2::new(0.1, 0.2),
            Vec2::new(0.9, 0.3),
            Vec2::new(0.2, 0.8),
        ];
        let (mesh, base) = meshes
            .add(p.clone(), n.clone(), uv.clone(), 3, -1.0)
            .unwrap();
        assert_eq!((mesh, base), (1, 5));
        let r = TriangleRef {
            v: [base + 2, base, base + 1],
            mesh,
            face: 11,
        };
        let tri = meshes.triangle(&r);
        assert_eq!(tri.p, [p[2], p[0], p[1]]);
        assert_eq!(tri.n, Some([n[2], n[0], n[1]]));
        assert_eq!(tri.uv, [uv[2], uv[0], uv[1]]);
        assert_eq!((tri.shape, tri.orientation, tri.face), (3, -1.0, 11));
        assert_eq!(meshes.shape(&r), 3);
        assert_eq!(meshes.area(&r).to_bits(), tri.area().to_bits());
        let ray = Ray::new(Vec3::new(0.6, 0.5, 0.0), Vec3::Z, f32::INFINITY);
        let a = meshes.intersect(&r, &ray).expect("a hit");
        let b = tri.intersect_bary(&ray).expect("a hit");
        assert_eq!(
            [a.0, a.1, a.2].map(f32::to_bits),
            [b.0, b.1, b.2].map(f32::to_bits)
        );
        // The first mesh's triangles get Mitsuba's default uvs and no shading normals.
        let first = meshes.triangle(&TriangleRef {
            v: [0, 1, 2],
            mesh: 0,
            face: 0,
        });
        assert_eq!(first.n, None);
        assert_eq!(first.uv, [Vec2::ZERO, Vec2::X, Vec2::Y]);
        assert_eq!(first.shape, 7);
    }
}
