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
}

impl TriMesh {
    pub fn triangle_count(&self) -> usize {
        self.indices.len() / 3
    }
}

/// Reads an OBJ file; polygons are triangulated, all groups become one mesh.
pub fn load_obj(path: &Path) -> Result<TriMesh, String> {
    let opts = tobj::LoadOptions {
        triangulate: true,
        single_index: true,
        ignore_points: true,
        ignore_lines: true,
    };
    let (models, _materials) = tobj::load_obj(path, &opts)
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
            mesh.uvs.push(Vec2::new(0.5 * (su + 1.0), 0.5 * (sv + 1.0)));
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
