//! Tessellation: the primitives a scene format describes analytically and the renderer
//! has no shape for (cylinders and cones with caps, the torus, an annulus, a large disc
//! standing in for an infinite plane) as triangle meshes with vertex normals.

use glam::{DMat4, DVec3, DVec4};
use std::f64::consts::PI;

/// A triangle mesh in double precision: one normal per position, three indices per
/// triangle (a scene format wraps it into its own mesh type).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Tessellation {
    pub positions: Vec<DVec3>,
    pub normals: Vec<DVec3>,
    pub indices: Vec<u32>,
}

/// Segments around cylinders, cones and the torus's main circle.
pub const SEGMENTS: usize = 64;

/// Segments around the torus's tube.
pub const TORUS_TUBE_SEGMENTS: usize = 32;

/// Radius of the disc of triangles that stands in for an infinite plane.
pub const PLANE_RADIUS: f64 = 1e4;

/// Rings of the plane's disc grow by this factor outward.
pub const PLANE_RING_GROWTH: f64 = 1.25;

/// A rotation taking +z to `n` (unit), right-handed.
pub fn frame_z(n: DVec3) -> DMat4 {
    let t = if n.x.abs() < 0.9 { DVec3::X } else { DVec3::Y };
    let u = t.cross(n).normalize();
    let v = n.cross(u);
    DMat4::from_cols(u.extend(0.0), v.extend(0.0), n.extend(0.0), DVec4::W)
}

/// Appends triangle (a, b, c), wound so that its geometric normal agrees with `outward`.
fn push_tri(m: &mut Tessellation, a: u32, b: u32, c: u32, outward: DVec3) {
    let p = &m.positions;
    let ng = (p[b as usize] - p[a as usize]).cross(p[c as usize] - p[a as usize]);
    if ng.dot(outward) >= 0.0 {
        m.indices.extend([a, b, c]);
    } else {
        m.indices.extend([a, c, b]);
    }
}

fn vertex(m: &mut Tessellation, p: DVec3, n: DVec3) -> u32 {
    m.positions.push(p);
    m.normals.push(n);
    m.positions.len() as u32 - 1
}

/// A cylinder or cone from p0 (radius r0) to p1 (radius r1), SEGMENTS around, with flat
/// caps (where the radius is not zero) unless `open`. Normals point outward.
pub fn frustum(p0: DVec3, r0: f64, p1: DVec3, r1: f64, open: bool) -> Tessellation {
    let axis = p1 - p0;
    let h = axis.length();
    let w = axis / h;
    let fr = frame_z(w);
    let (u, v) = (fr.x_axis.truncate(), fr.y_axis.truncate());
    let mut m = Tessellation::default();
    let dirs: Vec<DVec3> = (0..=SEGMENTS)
        .map(|i| {
            let a = 2.0 * PI * (i % SEGMENTS) as f64 / SEGMENTS as f64;
            u * a.cos() + v * a.sin()
        })
        .collect();
    let side: Vec<(u32, u32)> = dirs
        .iter()
        .map(|&d| {
            let n = (d * h + w * (r0 - r1)).normalize();
            (
                vertex(&mut m, p0 + d * r0, n),
                vertex(&mut m, p1 + d * r1, n),
            )
        })
        .collect();
    for i in 0..SEGMENTS {
        let (a0, a1) = side[i];
        let (b0, b1) = side[i + 1];
        let out = dirs[i] + dirs[i + 1];
        if r0 > 0.0 {
            push_tri(&mut m, a0, b0, b1, out);
        }
        if r1 > 0.0 {
            push_tri(&mut m, a0, b1, a1, out);
        }
    }
    if !open {
        for (p, r, n) in [(p0, r0, -w), (p1, r1, w)] {
            if r <= 0.0 {
                continue;
            }
            let c = vertex(&mut m, p, n);
            let ring: Vec<u32> = dirs[..SEGMENTS]
                .iter()
                .map(|&d| vertex(&mut m, p + d * r, n))
                .collect();
            for i in 0..SEGMENTS {
                push_tri(&mut m, c, ring[i], ring[(i + 1) % SEGMENTS], n);
            }
        }
    }
    m
}

/// POV's torus: in the x–z plane around the y axis (symmetric under z → −z, so the same in
/// both handednesses).
pub fn torus(major: f64, minor: f64) -> Tessellation {
    let mut m = Tessellation::default();
    let (nu, nv) = (SEGMENTS, TORUS_TUBE_SEGMENTS);
    for i in 0..nu {
        let a = 2.0 * PI * i as f64 / nu as f64;
        for j in 0..nv {
            let b = 2.0 * PI * j as f64 / nv as f64;
            let n = DVec3::new(b.cos() * a.cos(), b.sin(), b.cos() * a.sin());
            let c = DVec3::new(major * a.cos(), 0.0, major * a.sin());
            vertex(&mut m, c + n * minor, n);
        }
    }
    let id = |i: usize, j: usize| ((i % nu) * nv + (j % nv)) as u32;
    for i in 0..nu {
        for j in 0..nv {
            let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
            let out = m.normals[a as usize] + m.normals[c as usize];
            push_tri(&mut m, a, b, c, out);
            push_tri(&mut m, a, c, d, out);
        }
    }
    m
}

/// An "infinite" plane through `c` with normal `n`: a disc of radius PLANE_RADIUS made of
/// rings of triangles that grow geometrically from 1% of `scale` (the camera's distance to
/// its target) at `c`. Small triangles near the centre keep the renderer's ray offsets
/// (which scale with a primitive's size) small where the camera looks; a single 1e4
/// rectangle loses every contact shadow.
pub fn plane_mesh(c: DVec3, n: DVec3, scale: f64) -> Tessellation {
    let fr = frame_z(n);
    let (u, v) = (fr.x_axis.truncate(), fr.y_axis.truncate());
    let mut m = Tessellation::default();
    let centre = vertex(&mut m, c, n);
    let mut prev: Vec<u32> = Vec::new();
    let mut r = 0.01 * scale;
    loop {
        let ring: Vec<u32> = (0..SEGMENTS)
            .map(|i| {
                let a = 2.0 * PI * i as f64 / SEGMENTS as f64;
                vertex(&mut m, c + (u * a.cos() + v * a.sin()) * r, n)
            })
            .collect();
        for i in 0..SEGMENTS {
            let j = (i + 1) % SEGMENTS;
            if prev.is_empty() {
                push_tri(&mut m, centre, ring[i], ring[j], n);
            } else {
                push_tri(&mut m, prev[i], ring[i], ring[j], n);
                push_tri(&mut m, prev[i], ring[j], prev[j], n);
            }
        }
        prev = ring;
        if r >= PLANE_RADIUS {
            return m;
        }
        r = (r * PLANE_RING_GROWTH).min(PLANE_RADIUS);
    }
}

/// A disc with a hole, as a ring of SEGMENTS quads, facing `n`.
pub fn annulus(c: DVec3, n: DVec3, r: f64, hole: f64) -> Tessellation {
    let fr = frame_z(n);
    let (u, v) = (fr.x_axis.truncate(), fr.y_axis.truncate());
    let mut m = Tessellation::default();
    let ring: Vec<(u32, u32)> = (0..SEGMENTS)
        .map(|i| {
            let a = 2.0 * PI * i as f64 / SEGMENTS as f64;
            let d = u * a.cos() + v * a.sin();
            (
                vertex(&mut m, c + d * hole, n),
                vertex(&mut m, c + d * r, n),
            )
        })
        .collect();
    for i in 0..SEGMENTS {
        let (a0, a1) = ring[i];
        let (b0, b1) = ring[(i + 1) % SEGMENTS];
        push_tri(&mut m, a0, a1, b1, n);
        push_tri(&mut m, a0, b1, b0, n);
    }
    m
}
