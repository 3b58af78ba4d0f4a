//! POV-Ray's height field (`ir::HeightField`) as a triangle mesh: the image's pixels as a
//! grid over the unit square (column i at x = i/(W−1); row j, counted from the image's top,
//! at POV-Ray's z = 1 − j/(H−1), the bottom row at z = 0; the IR's z is its negation), each
//! pixel's first channel as the height, two triangles per cell,
//! smooth normals from the heights' central differences when asked.

use crate::geometry::TriMesh;
use crate::ir;
use glam::{Vec2, Vec3};

/// The mesh of a height field, in its local space.
pub(super) fn mesh(hf: &ir::HeightField) -> Result<TriMesh, String> {
    let (w, h, heights) = match &hf.source {
        ir::HeightSource::Image(path) => {
            let (w, h, heights) = crate::image::read_heights(path)?;
            if w < 2 || h < 2 || w.saturating_mul(h) > MAX_SAMPLES {
                return Err(format!(
                    "height field image '{}' is {w}×{h}: it needs at least 2×2 and at most {MAX_SAMPLES} pixels",
                    path.display()
                ));
            }
            (w, h, heights)
        }
        ir::HeightSource::Function {
            function,
            width,
            height,
        } => (*width, *height, sampled(function, *width, *height)?),
    };
    let at = |i: usize, j: usize| heights[j * w + i];
    let (sx, sz) = (1.0 / (w - 1) as f32, 1.0 / (h - 1) as f32);
    let mut positions = Vec::with_capacity(w * h);
    let mut uvs = Vec::with_capacity(w * h);
    for j in 0..h {
        for i in 0..w {
            positions.push(Vec3::new(i as f32 * sx, at(i, j), j as f32 * sz - 1.0));
            uvs.push(Vec2::new(i as f32 * sx, j as f32 * sz));
        }
    }
    let normals = if hf.smooth {
        let mut n = Vec::with_capacity(w * h);
        for j in 0..h {
            for i in 0..w {
                // Slopes per unit of x and of the IR's z (which grows with j).
                let (i0, i1) = (i.saturating_sub(1), (i + 1).min(w - 1));
                let (j0, j1) = (j.saturating_sub(1), (j + 1).min(h - 1));
                let dx = (at(i1, j) - at(i0, j)) / ((i1 - i0) as f32 * sx);
                let dz = (at(i, j1) - at(i, j0)) / ((j1 - j0) as f32 * sz);
                n.push(Vec3::new(-dx, 1.0, -dz).normalize());
            }
        }
        n
    } else {
        Vec::new()
    };
    let level = hf.water_level as f32;
    let mut indices = Vec::with_capacity((w - 1) * (h - 1) * 6);
    let idx = |i: usize, j: usize| (j * w + i) as u32;
    for j in 0..h - 1 {
        for i in 0..w - 1 {
            let (a, b, c, d) = (idx(i, j), idx(i + 1, j), idx(i, j + 1), idx(i + 1, j + 1));
            // Counter-clockwise seen from above (+y) in the right-handed space.
            for t in [[a, c, b], [b, c, d]] {
                if t.iter().all(|&k| positions[k as usize].y < level) {
                    continue;
                }
                indices.extend_from_slice(&t);
            }
        }
    }
    Ok(TriMesh {
        positions,
        normals,
        uvs,
        indices,
        attributes: Vec::new(),
    })
}

/// The most points a height field has, sampled from a function or read from an image
/// (POV-Ray's own images stop at 65535 a side; this bounds memory at about 600 MB of mesh,
/// 3 GB with the BVH).
const MAX_SAMPLES: usize = 16_000_000;

/// A function's heights in image order: row j (from the top, POV's z = 1 − j/(H−1)) holds
/// the values at (i/(W−1), j/(H−1), 0), each wrapped into [0, 1) as POV-Ray stores them
/// (a NaN reads as 0).
fn sampled(f: &crate::pattern::function::Function, w: usize, h: usize) -> Result<Vec<f32>, String> {
    if w < 2 || h < 2 || w.saturating_mul(h) > MAX_SAMPLES {
        return Err(format!(
            "a function height field of {w}×{h} points: it needs at least 2×2 and at most {MAX_SAMPLES} points"
        ));
    }
    let mut out = Vec::with_capacity(w * h);
    for j in 0..h {
        for i in 0..w {
            let p = glam::DVec3::new(i as f64 / (w - 1) as f64, j as f64 / (h - 1) as f64, 0.0);
            let v = f.at(p);
            let v = if v.is_finite() { v - v.floor() } else { 0.0 };
            out.push(v as f32);
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_ramp_image_is_a_sloped_grid() {
        let dir = std::env::temp_dir().join(format!("spektral-hf-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("ramp.pgm");
        // 3 × 2 pixels, 8 bits: the left column 0, the right one 255 (maxval 255).
        std::fs::write(&path, b"P2\n3 2\n255\n0 128 255\n0 128 255\n").unwrap();
        let m = mesh(&ir::HeightField {
            source: ir::HeightSource::Image(path.clone()),
            smooth: true,
            water_level: 0.0,
        })
        .unwrap();
        assert_eq!(m.positions.len(), 6);
        assert_eq!(m.indices.len(), 2 * 2 * 3);
        // The top row is POV-Ray's z = 1 (the IR's −1), the bottom row z = 0.
        assert_eq!(m.positions[2], Vec3::new(1.0, 255.0 / 256.0, -1.0));
        assert_eq!(m.positions[3], Vec3::new(0.0, 0.0, 0.0));
        // Rising along +x: the normal leans to −x.
        assert!(m.normals[1].x < -0.5 && m.normals[1].y > 0.0);
        // Every triangle faces up.
        for t in m.indices.chunks(3) {
            let p = |k: usize| m.positions[t[k] as usize];
            assert!((p(1) - p(0)).cross(p(2) - p(0)).y > 0.0);
        }
        // A water level above the left half leaves out the cells all below it.
        let wet = mesh(&ir::HeightField {
            source: ir::HeightSource::Image(path),
            smooth: false,
            water_level: 0.6,
        })
        .unwrap();
        assert!(wet.indices.len() < m.indices.len() && !wet.indices.is_empty());
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_function_is_sampled_at_x_and_one_minus_z_and_wrapped() {
        use crate::pattern::function::{BinOp, Function, Node};
        // f = x + y: at POV's z = 0 (the bottom row, y = 1) the heights wrap to x.
        let f = Function {
            arity: 3,
            body: Node::Bin(BinOp::Add, Box::new(Node::Arg(0)), Box::new(Node::Arg(1))),
            depth: 2,
        };
        let m = mesh(&ir::HeightField {
            source: ir::HeightSource::Function {
                function: std::sync::Arc::new(f),
                width: 3,
                height: 3,
            },
            smooth: false,
            water_level: 0.0,
        })
        .unwrap();
        assert_eq!(m.positions.len(), 9);
        // The top row (POV's z = 1, the IR's −1) reads y = 0: heights 0, ½, 1 → 0, ½, 0.
        assert_eq!(m.positions[1], Vec3::new(0.5, 0.5, -1.0));
        assert_eq!(m.positions[2].y, 0.0);
        // The middle row reads y = ½: x + ½.
        assert_eq!(m.positions[3], Vec3::new(0.0, 0.5, -0.5));
        assert_eq!(m.positions[4].y, 0.0);
        // Too few points is an error, not a panic.
        let one = ir::HeightField {
            source: ir::HeightSource::Function {
                function: std::sync::Arc::new(Function {
                    arity: 3,
                    body: Node::Const(0.5),
                    depth: 1,
                }),
                width: 1,
                height: 5,
            },
            smooth: false,
            water_level: 0.0,
        };
        assert!(mesh(&one).is_err());
    }
}
