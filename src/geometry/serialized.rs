//! Mitsuba's `.serialized` meshes (format versions 3 and 4, single or double precision).
//!
//! A file is a sequence of meshes, each a little-endian header (`u16` 0x041C, `u16`
//! version) followed by a zlib stream: `u32` flags (0x1 normals, 0x2 texture coordinates,
//! 0x8 vertex colours, 0x10 face normals, 0x1000 single / 0x2000 double precision), in
//! version 4 a NUL-terminated name, `u64` vertex and triangle counts, then positions,
//! normals, uvs, colours and `u32` triangle indices (`u64` when there are more than 2^32
//! vertices). The file ends with the offset of every mesh (`u64` in version 4, `u32` in
//! version 3) and the `u32` mesh count, which `shape_index` uses to find its mesh.
//!
//! Vertex colours become the `vertex_color` attribute; the face-normals flag is honoured
//! (as `face_normals = true` would be). Counts are checked against what the compressed
//! stream can hold (zlib expands at most ~1032×) before anything is allocated, and the
//! decompressed size is capped at what the counts need.

use super::mesh::{MeshAttribute, TriMesh};
use glam::{Vec2, Vec3};
use std::io::Read;

const HEADER: u16 = 0x041C;
const HAS_NORMALS: u32 = 0x0001;
const HAS_TEXCOORDS: u32 = 0x0002;
const HAS_COLORS: u32 = 0x0008;
const FACE_NORMALS: u32 = 0x0010;
const DOUBLE: u32 = 0x2000;
/// DEFLATE's largest expansion ratio is about 1032:1.
const MAX_RATIO: u128 = 1100;

/// The most bytes one mesh may decompress to (about 40 million vertices with normals and
/// texture coordinates): a small file that claims more is a zlib bomb, refused before
/// anything is inflated.
pub const MAX_DECOMPRESSED_BYTES: u128 = 1 << 30;

/// A mesh read from a `.serialized` file, and whether its flags ask for face normals.
pub struct SerializedMesh {
    pub mesh: TriMesh,
    pub face_normals: bool,
    pub name: String,
}

/// Reads mesh number `shape_index` of a `.serialized` file.
pub fn load_serialized(path: &std::path::Path, shape_index: u32) -> Result<SerializedMesh, String> {
    let bytes = super::mesh::read_mesh_file(path, "serialized")?;
    parse_serialized(&bytes, shape_index)
        .map_err(|e| format!("serialized file '{}': {e}", path.display()))
}

fn u16_at(b: &[u8], at: usize) -> Option<u16> {
    Some(u16::from_le_bytes(b.get(at..at + 2)?.try_into().ok()?))
}

fn u32_at(b: &[u8], at: usize) -> Option<u32> {
    Some(u32::from_le_bytes(b.get(at..at + 4)?.try_into().ok()?))
}

fn u64_at(b: &[u8], at: usize) -> Option<u64> {
    Some(u64::from_le_bytes(b.get(at..at + 8)?.try_into().ok()?))
}

/// Parses the bytes of a `.serialized` file and returns mesh `shape_index`.
pub fn parse_serialized(bytes: &[u8], shape_index: u32) -> Result<SerializedMesh, String> {
    let (Some(format), Some(version)) = (u16_at(bytes, 0), u16_at(bytes, 2)) else {
        return Err("too short to be a serialized mesh".into());
    };
    if format != HEADER {
        return Err(format!(
            "not a serialized mesh (starts with 0x{format:04X}, 0x041C expected)"
        ));
    }
    if version != 3 && version != 4 {
        return Err(format!(
            "unsupported format version {version} (3 or 4 expected)"
        ));
    }
    let mut start = 0usize;
    let mut end = bytes.len();
    // Mesh 0 starts the file (its zlib stream ends by itself); others need the table.
    if shape_index != 0 {
        // The end-of-file dictionary: offsets of every mesh, then their count.
        let count = u32_at(bytes, bytes.len().saturating_sub(4)).unwrap_or(0) as usize;
        let width = if version == 4 { 8 } else { 4 };
        let table = count
            .checked_mul(width)
            .and_then(|t| t.checked_add(4))
            .filter(|&t| t + 4 <= bytes.len());
        match table {
            Some(t) if count > 0 => {
                if shape_index as usize >= count {
                    return Err(format!(
                        "shape_index {shape_index} is out of range: the file holds {count} mesh{}",
                        if count == 1 { "" } else { "es" }
                    ));
                }
                let base = bytes.len() - t;
                let offset = |k: usize| -> Option<usize> {
                    let at = base + k * width;
                    if version == 4 {
                        u64_at(bytes, at).map(|v| v as usize)
                    } else {
                        u32_at(bytes, at).map(|v| v as usize)
                    }
                };
                start = offset(shape_index as usize).unwrap_or(usize::MAX);
                end = if (shape_index as usize) + 1 < count {
                    offset(shape_index as usize + 1).unwrap_or(usize::MAX)
                } else {
                    base
                };
                if start >= end || end > base {
                    return Err(format!(
                        "the end-of-file table gives mesh {shape_index} the byte range {start}..{end}, outside the file's data"
                    ));
                }
            }
            _ => {
                return Err(format!(
                    "shape_index {shape_index} asked for, but the file has no valid mesh table at its end"
                ));
            }
        }
    }
    let chunk = &bytes[start..end];
    if u16_at(chunk, 0) != Some(HEADER) || u16_at(chunk, 2) != Some(version) {
        return Err(format!(
            "mesh {shape_index} at byte {start} does not start with the 0x041C header"
        ));
    }
    let compressed = &chunk[4..];
    let mut z = flate2::read::ZlibDecoder::new(compressed);
    let mut head = Vec::new();
    let zerr = |e: std::io::Error| {
        if e.kind() == std::io::ErrorKind::UnexpectedEof {
            format!("mesh {shape_index}: the zlib stream ends before the mesh header does")
        } else {
            format!("mesh {shape_index}: the zlib stream is corrupt ({e})")
        }
    };
    // Flags, name (at most 64 KiB) and the counts come first.
    let mut b4 = [0u8; 4];
    z.read_exact(&mut b4).map_err(zerr)?;
    let flags = u32::from_le_bytes(b4);
    let mut name = String::new();
    if version == 4 {
        let mut byte = [0u8; 1];
        loop {
            z.read_exact(&mut byte).map_err(zerr)?;
            if byte[0] == 0 {
                break;
            }
            head.push(byte[0]);
            if head.len() > 1 << 16 {
                return Err(format!("mesh {shape_index}: the name is not terminated"));
            }
        }
        name = String::from_utf8_lossy(&head).into_owned();
    }
    let mut b8 = [0u8; 8];
    z.read_exact(&mut b8).map_err(zerr)?;
    let nv = u64::from_le_bytes(b8);
    z.read_exact(&mut b8).map_err(zerr)?;
    let nt = u64::from_le_bytes(b8);
    let fsize: u128 = if flags & DOUBLE != 0 { 8 } else { 4 };
    let per_vertex = 3
        + if flags & HAS_NORMALS != 0 { 3 } else { 0 }
        + if flags & HAS_TEXCOORDS != 0 { 2 } else { 0 }
        + if flags & HAS_COLORS != 0 { 3 } else { 0 };
    let isize: u128 = if nv > u32::MAX as u64 { 8 } else { 4 };
    let need = nv as u128 * per_vertex * fsize + nt as u128 * 3 * isize;
    if need > compressed.len() as u128 * MAX_RATIO {
        return Err(format!(
            "mesh {shape_index} claims {nv} vertices and {nt} triangles ({need} bytes), more than its {} compressed bytes can hold",
            compressed.len()
        ));
    }
    if need > MAX_DECOMPRESSED_BYTES {
        return Err(format!(
            "mesh {shape_index} claims {nv} vertices and {nt} triangles: {need} bytes once decompressed from {} bytes, more than the {MAX_DECOMPRESSED_BYTES} bytes spektral inflates for one mesh (a zlib bomb, or a file that is not a Mitsuba mesh)",
            compressed.len()
        ));
    }
    if nv > u32::MAX as u64 {
        return Err(format!(
            "mesh {shape_index} has {nv} vertices, more than 2^32"
        ));
    }
    let mut data = Vec::new();
    z.take(need as u64).read_to_end(&mut data).map_err(zerr)?;
    if (data.len() as u128) < need {
        return Err(format!(
            "mesh {shape_index}: the data ends after {} of its {need} bytes ({nv} vertices, {nt} triangles)",
            data.len()
        ));
    }
    let nv = nv as usize;
    let mut at = 0usize;
    let mut floats = |count: usize| -> Vec<f32> {
        let out: Vec<f32> = if fsize == 8 {
            data[at..at + 8 * count]
                .chunks_exact(8)
                .map(|c| f64::from_le_bytes(c.try_into().unwrap()) as f32)
                .collect()
        } else {
            data[at..at + 4 * count]
                .chunks_exact(4)
                .map(|c| f32::from_le_bytes(c.try_into().unwrap()))
                .collect()
        };
        at += fsize as usize * count;
        out
    };
    let mut mesh = TriMesh::default();
    mesh.positions = vec3s(&floats(3 * nv));
    if flags & HAS_NORMALS != 0 {
        mesh.normals = vec3s(&floats(3 * nv));
    }
    if flags & HAS_TEXCOORDS != 0 {
        let t = floats(2 * nv);
        mesh.uvs = t.chunks_exact(2).map(|c| Vec2::new(c[0], c[1])).collect();
    }
    if flags & HAS_COLORS != 0 {
        mesh.attributes.push(MeshAttribute {
            name: "vertex_color".into(),
            dim: 3,
            per_face: false,
            data: floats(3 * nv),
        });
    }
    if let Some(v) = mesh.positions.iter().position(|p| !p.is_finite()) {
        return Err(format!("mesh {shape_index}: vertex {v} is NaN or infinite"));
    }
    let idx = &data[at..];
    mesh.indices = if isize == 8 {
        idx.chunks_exact(8)
            .map(|c| u64::from_le_bytes(c.try_into().unwrap()) as u32)
            .collect()
    } else {
        idx.chunks_exact(4)
            .map(|c| u32::from_le_bytes(c.try_into().unwrap()))
            .collect()
    };
    if let Some(k) = mesh.indices.iter().position(|&i| i as usize >= nv) {
        return Err(format!(
            "mesh {shape_index}: triangle {} refers to vertex {}, but there are {nv} vertices",
            k / 3,
            mesh.indices[k]
        ));
    }
    Ok(SerializedMesh {
        mesh,
        face_normals: flags & FACE_NORMALS != 0,
        name,
    })
}

/// Consecutive (x, y, z) triples as vectors.
fn vec3s(xyz: &[f32]) -> Vec<Vec3> {
    xyz.chunks_exact(3)
        .map(|c| Vec3::new(c[0], c[1], c[2]))
        .collect()
}

/// Writes meshes as a version-4 `.serialized` file (single precision), for tests and for
/// generating benchmark scenes.
pub fn write_serialized(meshes: &[&TriMesh]) -> Vec<u8> {
    use std::io::Write;
    let mut out = Vec::new();
    let mut offsets = Vec::new();
    for m in meshes {
        offsets.push(out.len() as u64);
        out.extend(HEADER.to_le_bytes());
        out.extend(4u16.to_le_bytes());
        let mut flags = 0x1000;
        if m.normals.len() == m.positions.len() && !m.normals.is_empty() {
            flags |= HAS_NORMALS;
        }
        if m.uvs.len() == m.positions.len() && !m.uvs.is_empty() {
            flags |= HAS_TEXCOORDS;
        }
        let mut raw = Vec::new();
        raw.extend((flags as u32).to_le_bytes());
        raw.extend(b"mesh\0");
        raw.extend((m.positions.len() as u64).to_le_bytes());
        raw.extend((m.triangle_count() as u64).to_le_bytes());
        for p in &m.positions {
            for c in p.to_array() {
                raw.extend(c.to_le_bytes());
            }
        }
        if flags & HAS_NORMALS != 0 {
            for n in &m.normals {
                for c in n.to_array() {
                    raw.extend(c.to_le_bytes());
                }
            }
        }
        if flags & HAS_TEXCOORDS != 0 {
            for t in &m.uvs {
                for c in t.to_array() {
                    raw.extend(c.to_le_bytes());
                }
            }
        }
        for i in &m.indices {
            raw.extend(i.to_le_bytes());
        }
        let mut z = flate2::write::ZlibEncoder::new(Vec::new(), flate2::Compression::default());
        z.write_all(&raw).expect("writing to memory");
        out.extend(z.finish().expect("writing to memory"));
    }
    for o in &offsets {
        out.extend(o.to_le_bytes());
    }
    out.extend((meshes.len() as u32).to_le_bytes());
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn quad() -> TriMesh {
        TriMesh {
            positions: vec![Vec3::ZERO, Vec3::X, Vec3::new(1.0, 1.0, 0.0), Vec3::Y],
            uvs: vec![Vec2::ZERO, Vec2::X, Vec2::ONE, Vec2::Y],
            indices: vec![0, 1, 2, 0, 2, 3],
            ..Default::default()
        }
    }

    #[test]
    fn round_trip_and_shape_index() {
        let a = quad();
        let mut b = quad();
        b.positions.iter_mut().for_each(|p| *p += Vec3::Z);
        b.normals = vec![Vec3::Z; 4];
        let bytes = write_serialized(&[&a, &b]);
        let m0 = parse_serialized(&bytes, 0).unwrap();
        assert_eq!(m0.mesh.positions, a.positions);
        assert_eq!(m0.mesh.uvs, a.uvs);
        assert!(m0.mesh.normals.is_empty());
        let m1 = parse_serialized(&bytes, 1).unwrap();
        assert_eq!(m1.mesh.positions[0], Vec3::Z);
        assert_eq!(m1.mesh.normals.len(), 4);
        assert_eq!(m1.mesh.indices, a.indices);
        let e = parse_serialized(&bytes, 2).err().unwrap();
        assert!(e.contains("out of range"), "{e}");
    }

    #[test]
    fn hostile_counts_are_clean_errors() {
        use std::io::Write;
        let mut raw = Vec::new();
        raw.extend(0x1000u32.to_le_bytes());
        raw.extend(b"\0");
        raw.extend(1_000_000_000_000u64.to_le_bytes());
        raw.extend(1u64.to_le_bytes());
        let mut z = flate2::write::ZlibEncoder::new(Vec::new(), flate2::Compression::default());
        z.write_all(&raw).unwrap();
        let mut bytes = vec![0x1C, 0x04, 4, 0];
        bytes.extend(z.finish().unwrap());
        let e = parse_serialized(&bytes, 0).err().unwrap();
        assert!(e.contains("more than its"), "{e}");
        assert!(parse_serialized(&[0x1C, 0x04, 9, 0], 0).is_err());
        assert!(parse_serialized(&[0x1C, 0x04, 4, 0, 1, 2, 3], 0).is_err());
        // A triangle index past the vertices.
        let mut q = quad();
        q.indices[4] = 7;
        let e = parse_serialized(&write_serialized(&[&q]), 0).err().unwrap();
        assert!(e.contains("vertex 7"), "{e}");
    }
}
