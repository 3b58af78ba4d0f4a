//! Triangle meshes, the mesh-file reads (OBJ through `geometry::obj`) and the built-in cube.

use glam::{Vec2, Vec3};
use std::path::Path;

/// An indexed triangle mesh in its local space.
#[derive(Clone, Debug, Default)]
pub struct TriMesh {
    pub positions: Vec<Vec3>,
    pub normals: Vec<Vec3>,
    pub uvs: Vec<Vec2>,
    /// Three vertex indices per triangle (positions, normals and uvs share indices).
    pub indices: Vec<u32>,
    /// Mitsuba's mesh attributes (`vertex_color`, `face_weight`, ...), from PLY files.
    pub attributes: Vec<MeshAttribute>,
}

/// A named per-vertex or per-triangle value with `dim` components.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MeshAttribute {
    pub name: String,
    pub dim: usize,
    /// Per triangle (`face_*`) rather than per vertex (`vertex_*`).
    pub per_face: bool,
    /// `dim` values per vertex or per triangle.
    pub data: Vec<f32>,
}

impl TriMesh {
    pub fn triangle_count(&self) -> usize {
        self.indices.len() / 3
    }

    /// Smooth normals for a mesh that has none, as Mitsuba computes them on load: each
    /// face's normal weighted by its angle at the vertex (Thürmer and Wüthrich).
    pub fn compute_vertex_normals(&mut self) {
        let mut normals = vec![Vec3::ZERO; self.positions.len()];
        for t in self.indices.chunks_exact(3) {
            let p = [0, 1, 2].map(|k| self.positions[t[k] as usize]);
            let n = (p[1] - p[0]).cross(p[2] - p[0]);
            if n.length_squared() == 0.0 || !n.is_finite() {
                continue;
            }
            let n = n.normalize();
            for k in 0..3 {
                let e1 = (p[(k + 1) % 3] - p[k]).normalize_or_zero();
                let e2 = (p[(k + 2) % 3] - p[k]).normalize_or_zero();
                let angle = e1.dot(e2).clamp(-1.0, 1.0).acos();
                normals[t[k] as usize] += n * angle;
            }
        }
        self.normals = normals.into_iter().map(|n| n.normalize_or_zero()).collect();
    }
}

impl TriMesh {
    /// Mesh attribute `name` at triangle `face` and barycentrics `bary` = (b1, b2): a
    /// `face_*` attribute's value for the triangle, a `vertex_*` attribute interpolated
    /// (Mitsuba's `mesh_attribute` texture). Up to 4 components, the rest zero.
    pub fn attribute_at(&self, name: &str, face: u32, bary: Vec2) -> Option<[f32; 4]> {
        let a = self.attributes.iter().find(|a| a.name == name)?;
        let d = a.dim.min(4);
        let mut out = [0.0; 4];
        if a.per_face {
            let v = a
                .data
                .get(face as usize * a.dim..face as usize * a.dim + d)?;
            out[..d].copy_from_slice(v);
        } else {
            let t = self.indices.get(3 * face as usize..3 * face as usize + 3)?;
            let w = [1.0 - bary.x - bary.y, bary.x, bary.y];
            for k in 0..3 {
                let base = t[k] as usize * a.dim;
                let v = a.data.get(base..base + d)?;
                for c in 0..d {
                    out[c] += w[k] * v[c];
                }
            }
        }
        Some(out)
    }
}

/// The largest mesh file spektral reads (4 GiB).
pub const MAX_MESH_FILE_BYTES: u64 = 4 << 30;

/// The bytes of a mesh file: only regular files of a sane size (`filename="/dev/zero"` must
/// not read forever).
pub fn read_mesh_file(path: &Path, what: &str) -> Result<Vec<u8>, String> {
    check_mesh_file(path, what)?;
    crate::files::read_capped(path, MAX_MESH_FILE_BYTES, &format!("{what} file"))
}

/// Refuses a mesh file that is not a regular file or is larger than spektral reads.
fn check_mesh_file(path: &Path, what: &str) -> Result<(), String> {
    let meta = std::fs::metadata(path)
        .map_err(|e| format!("cannot read {what} file '{}': {e}", path.display()))?;
    if !meta.is_file() {
        return Err(format!(
            "{what} file '{}' is not a regular file",
            path.display()
        ));
    }
    if meta.len() > MAX_MESH_FILE_BYTES {
        return Err(format!(
            "{what} file '{}' is {} bytes, more than the {MAX_MESH_FILE_BYTES} spektral reads",
            path.display(),
            meta.len()
        ));
    }
    Ok(())
}

/// Reads an OBJ file (`geometry::obj`): polygons are triangulated, all groups become one
/// mesh. Errors name the file, line and column.
pub fn load_obj(path: &Path) -> Result<TriMesh, String> {
    // Only regular files of a sane size: `filename="/dev/zero"` must not read forever.
    // Materials (mtllib) are not read: `mtllib /dev/zero` stays out (found by fuzzing).
    let bytes = read_mesh_file(path, "OBJ")?;
    super::obj::parse(&bytes).map_err(|e| {
        format!(
            "{}:{}:{}: {} (hint: {})",
            path.display(),
            e.line,
            e.col,
            e.message,
            e.hint
        )
    })
}

/// The uv Mitsuba's `cube` gives point `p` of the face with normal `n` (checked against
/// Mitsuba 3.9.1 on every face).
fn cube_uv(p: Vec3, n: Vec3) -> Vec2 {
    let (a, b) = if n.z > 0.5 {
        (p.y, p.x)
    } else if n.z < -0.5 {
        (-p.y, p.x)
    } else if n.x > 0.5 {
        (p.y, -p.z)
    } else if n.x < -0.5 {
        (p.y, p.z)
    } else if n.y > 0.5 {
        (-p.x, -p.z)
    } else {
        (p.z, p.x)
    };
    Vec2::new(0.5 * (a + 1.0), 0.5 * (b + 1.0))
}

/// Mitsuba's `cube`: [-1,1]³, 12 triangles, 4 vertices a face with face normals.
pub fn cube() -> TriMesh {
    let mut mesh = TriMesh::default();
    // (normal, tangent u, tangent v) with u × v = normal, so triangles wind outward.
    let faces = [
        (Vec3::X, Vec3::Y, Vec3::Z),
        (Vec3::NEG_X, Vec3::Z, Vec3::Y),
        (Vec3::Y, Vec3::Z, Vec3::X),
        (Vec3::NEG_Y, Vec3::X, Vec3::Z),
        (Vec3::Z, Vec3::X, Vec3::Y),
        (Vec3::NEG_Z, Vec3::Y, Vec3::X),
    ];
    for (n, u, v) in faces {
        let base = mesh.positions.len() as u32;
        for (su, sv) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
            mesh.positions.push(n + u * su + v * sv);
            mesh.normals.push(n);
            mesh.uvs.push(cube_uv(n + u * su + v * sv, n));
        }
        mesh.indices
            .extend_from_slice(&[base, base + 1, base + 2, base, base + 2, base + 3]);
    }
    mesh
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn vertex_normals_of_a_tetrahedron_corner_point_outward() {
        let mut m = TriMesh {
            positions: vec![Vec3::ZERO, Vec3::X, Vec3::Y, Vec3::Z],
            indices: vec![0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3],
            ..Default::default()
        };
        m.compute_vertex_normals();
        // The corner at the origin sees three right angles: the normal is the diagonal.
        assert!(
            (m.normals[0] - Vec3::splat(-1.0).normalize()).length() < 1e-6,
            "{:?}",
            m.normals[0]
        );
        for (p, n) in m.positions.iter().zip(&m.normals).skip(1) {
            assert!(n.dot(*p - Vec3::splat(0.25)) > 0.0);
        }
    }

    #[test]
    fn cube_uvs_match_mitsuba() {
        // (point, normal, Mitsuba 3.9.1's uv there)
        let cases = [
            (Vec3::new(0.2, 0.3, 1.0), Vec3::Z, (0.65, 0.6)),
            (Vec3::new(0.2, 0.3, -1.0), Vec3::NEG_Z, (0.35, 0.6)),
            (Vec3::new(1.0, 0.2, 0.3), Vec3::X, (0.6, 0.35)),
            (Vec3::new(-1.0, 0.2, 0.3), Vec3::NEG_X, (0.6, 0.65)),
            (Vec3::new(0.2, 1.0, 0.3), Vec3::Y, (0.4, 0.35)),
            (Vec3::new(0.2, -1.0, 0.3), Vec3::NEG_Y, (0.65, 0.6)),
        ];
        for (p, n, (u, v)) in cases {
            let uv = cube_uv(p, n);
            assert!((uv - Vec2::new(u, v)).length() < 1e-6, "{n}: {uv}");
        }
    }

    #[test]
    fn cube_faces_wind_outward() {
        let c = cube();
        assert_eq!(c.triangle_count(), 12);
        for t in c.indices.chunks(3) {
            let [a, b, d] = [t[0], t[1], t[2]].map(|i| c.positions[i as usize]);
            let n = (b - a).cross(d - a);
            let centre = (a + b + d) / 3.0;
            assert!(n.dot(centre) > 0.0, "inward triangle at {centre}");
        }
    }
}
