//! Triangle meshes: Wavefront OBJ files (through tobj) and the built-in cube.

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

/// Reads an OBJ file; polygons are triangulated, all groups become one mesh.
pub fn load_obj(path: &Path) -> Result<TriMesh, String> {
    let opts = tobj::LoadOptions {
        triangulate: true,
        single_index: true,
        ignore_points: true,
        ignore_lines: true,
    };
    // Only regular files of a sane size: `filename="/dev/zero"` must not read forever.
    check_mesh_file(path, "OBJ")?;
    // Materials (mtllib) are not used; not reading them also keeps `mtllib /dev/zero` out
    // (found by fuzzing).
    let bytes = crate::files::read_capped(path, MAX_MESH_FILE_BYTES, "OBJ file")?;
    let text = String::from_utf8(bytes).map_err(|e| {
        format!(
            "OBJ file '{}' is not UTF-8 text (byte offset {})",
            path.display(),
            e.utf8_error().valid_up_to()
        )
    })?;
    check_face_indices(&text).map_err(|(line, e)| format!("{}:{line}: {e}", path.display()))?;
    let (models, _materials) =
        tobj::load_obj_buf(&mut std::io::Cursor::new(text.as_bytes()), &opts, |_| {
            Err(tobj::LoadError::OpenFileFailed)
        })
        .map_err(|e| format!("cannot read OBJ file '{}': {e}", path.display()))?;
    let mut mesh = TriMesh::default();
    for model in models {
        let m = model.mesh;
        let base = mesh.positions.len() as u32;
        let nverts = m.positions.len() / 3;
        let has_normals = m.normals.len() == m.positions.len();
        let has_uvs = m.texcoords.len() / 2 == nverts;
        for v in 0..nverts {
            let p = Vec3::new(
                m.positions[3 * v],
                m.positions[3 * v + 1],
                m.positions[3 * v + 2],
            );
            mesh.positions.push(p);
            if has_normals {
                mesh.normals.push(Vec3::new(
                    m.normals[3 * v],
                    m.normals[3 * v + 1],
                    m.normals[3 * v + 2],
                ));
            }
            if has_uvs {
                mesh.uvs
                    .push(Vec2::new(m.texcoords[2 * v], m.texcoords[2 * v + 1]));
            }
        }
        for &i in &m.indices {
            if i as usize >= nverts {
                return Err(format!(
                    "OBJ file '{}' has a face index {} past its {} vertices",
                    path.display(),
                    i + 1,
                    nverts
                ));
            }
            mesh.indices.push(base + i);
        }
        // A model without normals/uvs mixed with others that have them: drop them all.
        if !has_normals {
            mesh.normals.clear();
        }
        if !has_uvs {
            mesh.uvs.clear();
        }
    }
    if mesh.positions.iter().any(|p| !p.is_finite()) {
        return Err(format!(
            "OBJ file '{}' has a vertex that is NaN or infinite",
            path.display()
        ));
    }
    Ok(mesh)
}

/// Every index of every face (`v`, `v/vt`, `v//vn`, `v/vt/vn`, 1-based or negative
/// relative) must name an element defined before it. tobj panics on some that don't (found
/// by fuzzing: `f 1//-9` with one normal), so they are checked first.
fn check_face_indices(text: &str) -> Result<(), (usize, String)> {
    let (mut nv, mut nt, mut nn) = (0i64, 0i64, 0i64);
    for (line_no, line) in text.lines().enumerate() {
        let mut words = line.split_whitespace();
        match words.next() {
            Some("v") => nv += 1,
            Some("vt") => nt += 1,
            Some("vn") => nn += 1,
            Some("f") | Some("l") | Some("p") => {
                for corner in words {
                    for (k, part) in corner.split('/').enumerate() {
                        if part.is_empty() {
                            continue;
                        }
                        let (what, count) = match k {
                            0 => ("vertex", nv),
                            1 => ("texture coordinate", nt),
                            _ => ("normal", nn),
                        };
                        let i: i64 = part.parse().map_err(|_| {
                            (line_no + 1, format!("face index `{part}` is not a number"))
                        })?;
                        let resolved = if i < 0 { count + i + 1 } else { i };
                        if resolved < 1 || resolved > count {
                            return Err((
                                line_no + 1,
                                format!(
                                    "face refers to {what} {i}, but {count} are defined before it"
                                ),
                            ));
                        }
                    }
                }
            }
            _ => {}
        }
    }
    Ok(())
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
