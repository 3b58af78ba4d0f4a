//! `text { ttf "font.ttf" "string" thickness, offset }`: the glyphs of a TrueType font (read
//! from the user's POV-Ray installation, found like an include; none is shipped) as a
//! closed mesh, as POV-Ray places them: one em is one unit, the baseline on y = 0 from
//! x = 0, the front face on z = 0 and the back on z = thickness; each glyph after the first
//! moves by its advance plus `offset`. Curves are flattened into `CURVE_STEPS` segments;
//! caps are triangulated by ear clipping (`earcutr`), holes bridged into their outline.

use glam::{DVec2, DVec3};

/// Line segments per quadratic or cubic curve of a glyph outline.
const CURVE_STEPS: usize = 16;

/// Contours of one glyph, in font units, closed implicitly.
#[derive(Default)]
struct Outline {
    contours: Vec<Vec<DVec2>>,
    at: DVec2,
}

impl Outline {
    fn push(&mut self, p: DVec2) {
        if let Some(c) = self.contours.last_mut() {
            if c.last() != Some(&p) {
                c.push(p);
            }
        }
        self.at = p;
    }
}

impl ttf_parser::OutlineBuilder for Outline {
    fn move_to(&mut self, x: f32, y: f32) {
        self.contours.push(Vec::new());
        self.push(DVec2::new(x as f64, y as f64));
    }
    fn line_to(&mut self, x: f32, y: f32) {
        self.push(DVec2::new(x as f64, y as f64));
    }
    fn quad_to(&mut self, x1: f32, y1: f32, x: f32, y: f32) {
        let (p0, c, p1) = (
            self.at,
            DVec2::new(x1 as f64, y1 as f64),
            DVec2::new(x as f64, y as f64),
        );
        for k in 1..=CURVE_STEPS {
            let t = k as f64 / CURVE_STEPS as f64;
            self.push(p0 * (1.0 - t) * (1.0 - t) + c * 2.0 * t * (1.0 - t) + p1 * t * t);
        }
    }
    fn curve_to(&mut self, x1: f32, y1: f32, x2: f32, y2: f32, x: f32, y: f32) {
        let p0 = self.at;
        let (c1, c2, p1) = (
            DVec2::new(x1 as f64, y1 as f64),
            DVec2::new(x2 as f64, y2 as f64),
            DVec2::new(x as f64, y as f64),
        );
        for k in 1..=CURVE_STEPS {
            let t = k as f64 / CURVE_STEPS as f64;
            let s = 1.0 - t;
            self.push(
                p0 * s * s * s + c1 * 3.0 * s * s * t + c2 * 3.0 * s * t * t + p1 * t * t * t,
            );
        }
    }
    fn close(&mut self) {
        if let Some(c) = self.contours.last_mut() {
            if c.len() > 1 && c.first() == c.last() {
                c.pop();
            }
        }
    }
}

pub(super) fn signed_area(c: &[DVec2]) -> f64 {
    let n = c.len();
    (0..n).map(|i| c[i].perp_dot(c[(i + 1) % n])).sum::<f64>() / 2.0
}

pub(super) fn inside(p: DVec2, c: &[DVec2]) -> bool {
    let mut odd = false;
    let n = c.len();
    for i in 0..n {
        let (a, b) = (c[i], c[(i + 1) % n]);
        if (a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x) {
            odd = !odd;
        }
    }
    odd
}

/// The mesh of `text` set in the font `data`: (positions in POV space, triangle indices).
/// Characters the font lacks are left out and named in the returned list.
pub(super) fn text_mesh(
    data: &[u8],
    text: &str,
    thickness: f64,
    offset: DVec3,
) -> Result<(Vec<DVec3>, Vec<u32>, Vec<char>), String> {
    let face =
        ttf_parser::Face::parse(data, 0).map_err(|e| format!("not a TrueType font ({e})"))?;
    let scale = 1.0 / face.units_per_em().max(1) as f64;
    let mut positions: Vec<DVec3> = Vec::new();
    let mut indices: Vec<u32> = Vec::new();
    let mut missing = Vec::new();
    // POV-Ray starts the string at the first glyph's left edge, not at its origin (its
    // left side bearing is dropped; measured against POV-Ray renders).
    let lsb = text
        .chars()
        .next()
        .and_then(|c| face.glyph_index(c))
        .and_then(|g| face.glyph_bounding_box(g))
        .map_or(0.0, |b| b.x_min as f64 * scale);
    let mut pen = DVec3::new(-lsb, 0.0, 0.0);
    for (k, ch) in text.chars().enumerate() {
        if k > 0 {
            pen += offset;
        }
        let Some(gid) = face.glyph_index(ch) else {
            if !ch.is_whitespace() {
                missing.push(ch);
            }
            let space = face
                .glyph_index(' ')
                .and_then(|g| face.glyph_hor_advance(g));
            pen.x += space.unwrap_or(0) as f64 * scale;
            continue;
        };
        let mut o = Outline::default();
        face.outline_glyph(gid, &mut o);
        let contours: Vec<Vec<DVec2>> = o
            .contours
            .into_iter()
            .filter(|c| c.len() >= 3 && signed_area(c).abs() > 1e-9)
            .map(|c| {
                c.into_iter()
                    .map(|p| DVec2::new(pen.x + p.x * scale, pen.y + p.y * scale))
                    .collect()
            })
            .collect();
        extrude(
            &contours,
            pen.z,
            thickness,
            false,
            &mut positions,
            &mut indices,
        );
        pen.x += face.glyph_hor_advance(gid).unwrap_or(0) as f64 * scale;
    }
    Ok((positions, indices, missing))
}

/// Extrudes contours (outlines and holes, told apart by their sense against the largest)
/// from z0 to z0 + thickness, closed by caps unless `open` (also used by `prism`).
pub(super) fn extrude(
    contours: &[Vec<DVec2>],
    z0: f64,
    thickness: f64,
    open: bool,
    positions: &mut Vec<DVec3>,
    indices: &mut Vec<u32>,
) {
    // Outlines are the contours whose sense is that of the largest one; the others are
    // holes of the smallest outline that contains them.
    let Some(biggest) = contours
        .iter()
        .max_by(|a, b| signed_area(a).abs().total_cmp(&signed_area(b).abs()))
    else {
        return;
    };
    let outer_sign = signed_area(biggest).signum();
    let (outers, holes): (Vec<usize>, Vec<usize>) =
        (0..contours.len()).partition(|&i| signed_area(&contours[i]).signum() == outer_sign);
    let mut holes_of: Vec<Vec<usize>> = vec![Vec::new(); outers.len()];
    for &h in &holes {
        let p = contours[h][0];
        let owner = outers
            .iter()
            .enumerate()
            .filter(|(_, o)| inside(p, &contours[**o]))
            .min_by(|a, b| {
                signed_area(&contours[*a.1])
                    .abs()
                    .total_cmp(&signed_area(&contours[*b.1]).abs())
            });
        if let Some((k, _)) = owner {
            holes_of[k].push(h);
        }
    }
    let z1 = z0 + thickness;
    // Caps: the front faces −z (toward a POV camera in front), the back +z.
    for (k, &o) in outers.iter().enumerate().filter(|_| !open) {
        let mut flat: Vec<f64> = Vec::new();
        let mut ring: Vec<DVec2> = Vec::new();
        let mut starts = Vec::new();
        for (n, &c) in std::iter::once(&o).chain(&holes_of[k]).enumerate() {
            if n > 0 {
                starts.push(ring.len());
            }
            for p in &contours[c] {
                flat.extend([p.x, p.y]);
                ring.push(*p);
            }
        }
        let Ok(tris) = earcutr::earcut(&flat, &starts, 2) else {
            continue;
        };
        for (z, facing) in [(z0, -1.0), (z1, 1.0)] {
            let base = positions.len() as u32;
            positions.extend(ring.iter().map(|p| DVec3::new(p.x, p.y, z)));
            for t in tris.chunks_exact(3) {
                let (a, b, c) = (ring[t[0]], ring[t[1]], ring[t[2]]);
                let up = (b - a).perp_dot(c - a) * facing >= 0.0;
                let t = if up {
                    [t[0], t[1], t[2]]
                } else {
                    [t[0], t[2], t[1]]
                };
                indices.extend(t.iter().map(|&i| base + i as u32));
            }
        }
    }
    // Sides: each edge a quad whose normal points away from the filled side.
    for c in contours {
        let outline = signed_area(c).signum() == outer_sign;
        let ccw = signed_area(c) > 0.0;
        // The glyph lies left of a counter-clockwise outline and of a clockwise hole.
        let filled_left = ccw == outline;
        let n = c.len();
        for i in 0..n {
            let (a, b) = (c[i], c[(i + 1) % n]);
            let base = positions.len() as u32;
            positions.extend([
                DVec3::new(a.x, a.y, z0),
                DVec3::new(b.x, b.y, z0),
                DVec3::new(b.x, b.y, z1),
                DVec3::new(a.x, a.y, z1),
            ]);
            let d = b - a;
            let right = DVec2::new(d.y, -d.x);
            let out = if filled_left { right } else { -right };
            // (b0 − a0) × (b1 − a0) for the winding 0, 1, 2.
            let nq = DVec3::new(d.x, d.y, 0.0).cross(DVec3::new(d.x, d.y, thickness));
            let tri = if nq.x * out.x + nq.y * out.y >= 0.0 {
                [0, 1, 2, 0, 2, 3]
            } else {
                [0, 2, 1, 0, 3, 2]
            };
            indices.extend(tri.iter().map(|&i| base + i));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_square_with_a_hole_is_closed() {
        let outer = vec![
            DVec2::new(0.0, 0.0),
            DVec2::new(1.0, 0.0),
            DVec2::new(1.0, 1.0),
            DVec2::new(0.0, 1.0),
        ];
        let hole = vec![
            DVec2::new(0.25, 0.25),
            DVec2::new(0.25, 0.75),
            DVec2::new(0.75, 0.75),
            DVec2::new(0.75, 0.25),
        ];
        let (mut p, mut i) = (Vec::new(), Vec::new());
        extrude(&[outer, hole], 0.0, 0.5, false, &mut p, &mut i);
        // Each cap covers 1 − 0.25 of area.
        let cap_area: f64 = i
            .chunks_exact(3)
            .map(|t| {
                (p[t[1] as usize] - p[t[0] as usize]).cross(p[t[2] as usize] - p[t[0] as usize])
            })
            .filter(|n| n.x == 0.0 && n.y == 0.0)
            .map(|n| n.length() / 2.0)
            .sum();
        assert!((cap_area - 2.0 * 0.75).abs() < 1e-9, "{cap_area}");
        // Enclosed volume by the divergence theorem: 0.75 · 0.5 (outward normals).
        let vol: f64 = i
            .chunks_exact(3)
            .map(|t| {
                let (a, b, c) = (p[t[0] as usize], p[t[1] as usize], p[t[2] as usize]);
                a.dot(b.cross(c)) / 6.0
            })
            .sum();
        assert!((vol - 0.375).abs() < 1e-9, "{vol}");
    }
}
