//! POV-Ray's `polygon { N, <p1>, … <pN> }`: a flat surface bounded by closed loops of
//! points, as POV-Ray defines it:
//!
//! - a loop ends at the point that repeats its first point; the point after it starts the
//!   next loop; a last loop left open is closed (with a warning, as POV-Ray warns);
//! - a point of the surface is inside by the even–odd rule over all loops' edges (a loop
//!   inside another is a hole, loops that cross alternate);
//! - 2-D points lie in the z = 0 plane; 3-D points must be coplanar (POV-Ray ignores a
//!   polygon whose points are not, or are all on one line: so does spektral, with a warning).
//!
//! A left-out polygon is an empty union.
//!
//! The surface is triangulated exactly: the plane is cut into horizontal slabs at every
//! vertex and every crossing of two edges, and within a slab the edges, sorted by x, bound
//! inside and outside trapezoids in turn. The result is an open (two-sided) mesh.

use super::ast::*;
use super::eval::{Ctx, Lowerer};
use super::object::ObjKind;
use crate::diag::Result;
use glam::{DVec2, DVec3};

/// Points of a loop closer than this (per coordinate) to its first point close it
/// (POV-Ray's EPSILON).
const CLOSE_EPSILON: f64 = 1e-10;

/// The most triangles one polygon may become (slabs × edges in the worst case).
const MAX_POLYGON_TRIANGLES: usize = 4_000_000;

/// Above this many edges, crossings between edges are not searched for (pairs grow as
/// the square): slabs are cut at vertices only, exact unless edges cross.
const MAX_CROSSING_SEARCH_EDGES: usize = 4096;

impl Lowerer<'_> {
    pub(super) fn polygon(&mut self, ctx: &Ctx, pos: Pos, args: &[Expr]) -> Result<ObjKind> {
        let Some((count, pts)) = args.split_first() else {
            return Err(self.err(
                ctx,
                pos,
                "polygon takes the number of points and the points",
            ));
        };
        let n = self.float(ctx, count)?.trunc();
        if n < 3.0 {
            return Err(self.err(
                ctx,
                count.pos,
                format!("a polygon needs at least three points, found {n}"),
            ));
        }
        if n != pts.len() as f64 {
            return Err(self.err(
                ctx,
                count.pos,
                format!("polygon says {n} points but lists {}", pts.len()),
            ));
        }
        let mut points = Vec::with_capacity(pts.len());
        for e in pts {
            points.push(self.vec3(ctx, e)?);
        }
        let (loops, closed) = loops(&points);
        let span = self.span(ctx, pos);
        if !closed {
            self.warn(
                &span,
                "polygon: the last loop does not end on its first point: closed as POV-Ray closes it",
            );
        }
        let Some(plane) = Plane::through(&points) else {
            self.warn(
                &span,
                "polygon: its points are not coplanar or all lie on one line: left out, as POV-Ray leaves it out",
            );
            return Ok(ObjKind::Union(Vec::new()));
        };
        let flat: Vec<Vec<DVec2>> = loops
            .iter()
            .map(|l| l.iter().map(|&p| plane.project(p)).collect())
            .collect();
        let tris = even_odd_triangles(&flat).ok_or_else(|| {
            self.err(
                ctx,
                pos,
                format!("polygon: its loops cut the plane into more than {MAX_POLYGON_TRIANGLES} triangles"),
            )
        })?;
        let mut positions = Vec::with_capacity(tris.len() * 3);
        for t in &tris {
            // Each triangle wound counter-clockwise in the plane's (u, v): its normal is w.
            positions.extend(t.iter().map(|&q| plane.lift(q)));
        }
        let indices = (0..positions.len() as u32).collect();
        Ok(ObjKind::Mesh {
            positions,
            normals: Vec::new(),
            indices,
        })
    }
}

/// The loops of the point list (each without its repeated closing point) and whether the
/// last one was closed in the list.
fn loops(points: &[DVec3]) -> (Vec<Vec<DVec3>>, bool) {
    let mut out = Vec::new();
    let mut cur: Vec<DVec3> = Vec::new();
    for &p in points {
        let closes = cur
            .first()
            .is_some_and(|f| (p - *f).abs().max_element() < CLOSE_EPSILON);
        if closes && cur.len() > 1 {
            out.push(std::mem::take(&mut cur));
        } else if closes {
            // A loop of one point repeated: nothing to keep.
            cur.clear();
        } else {
            cur.push(p);
        }
    }
    let closed = cur.is_empty();
    if !closed {
        out.push(cur);
    }
    (out, closed)
}

/// The polygon's plane: origin and two in-plane axes (u, v, with u × v the normal), as
/// POV-Ray picks them
/// (the first point, the first point apart from it, the first point off their line).
struct Plane {
    o: DVec3,
    u: DVec3,
    v: DVec3,
}

impl Plane {
    fn through(points: &[DVec3]) -> Option<Plane> {
        let o = points[0];
        let size = points.iter().map(|p| (*p - o).length()).fold(0.0, f64::max);
        if size == 0.0 {
            return None;
        }
        let tiny = 1e-12 * size * size;
        let mut rest = points[1..].iter();
        let u = rest
            .by_ref()
            .map(|p| *p - o)
            .find(|d| d.length_squared() > tiny)?;
        let w = rest
            .map(|p| u.cross(*p - o))
            .find(|c| c.length_squared() > tiny * tiny)?
            .normalize();
        let u = u.normalize();
        let v = w.cross(u);
        // Coplanar within a part in a million of the polygon's size.
        if points.iter().any(|p| (*p - o).dot(w).abs() > 1e-6 * size) {
            return None;
        }
        Some(Plane { o, u, v })
    }

    fn project(&self, p: DVec3) -> DVec2 {
        let d = p - self.o;
        DVec2::new(d.dot(self.u), d.dot(self.v))
    }

    fn lift(&self, q: DVec2) -> DVec3 {
        self.o + self.u * q.x + self.v * q.y
    }
}

/// Triangles (counter-clockwise) covering the even–odd interior of the loops; None past
/// `MAX_POLYGON_TRIANGLES`.
fn even_odd_triangles(loops: &[Vec<DVec2>]) -> Option<Vec<[DVec2; 3]>> {
    // Every non-horizontal edge, lower end first.
    let mut edges: Vec<(DVec2, DVec2)> = Vec::new();
    for l in loops {
        for k in 0..l.len() {
            let (a, b) = (l[k], l[(k + 1) % l.len()]);
            if a.y < b.y {
                edges.push((a, b));
            } else if b.y < a.y {
                edges.push((b, a));
            }
        }
    }
    let mut ys: Vec<f64> = edges.iter().flat_map(|(a, b)| [a.y, b.y]).collect();
    if edges.len() <= MAX_CROSSING_SEARCH_EDGES {
        for i in 0..edges.len() {
            for j in i + 1..edges.len() {
                if let Some(y) = crossing_y(edges[i], edges[j]) {
                    ys.push(y);
                }
            }
        }
    }
    ys.sort_by(f64::total_cmp);
    ys.dedup();
    let x_at = |(a, b): (DVec2, DVec2), y: f64| a.x + (b.x - a.x) * (y - a.y) / (b.y - a.y);
    let mut out = Vec::new();
    let mut across: Vec<(f64, f64, f64)> = Vec::new();
    for s in ys.windows(2) {
        let (y0, y1) = (s[0], s[1]);
        let ym = 0.5 * (y0 + y1);
        across.clear();
        across.extend(
            edges
                .iter()
                .filter(|(a, b)| a.y <= y0 && b.y >= y1)
                .map(|&e| (x_at(e, ym), x_at(e, y0), x_at(e, y1))),
        );
        across.sort_by(|p, q| p.0.total_cmp(&q.0));
        for pair in across.chunks_exact(2) {
            let (l, r) = (pair[0], pair[1]);
            let (a, b) = (DVec2::new(l.1, y0), DVec2::new(r.1, y0));
            let (c, d) = (DVec2::new(r.2, y1), DVec2::new(l.2, y1));
            if b.x > a.x {
                out.push([a, b, c]);
            }
            if c.x > d.x {
                out.push([a, c, d]);
            }
        }
        if out.len() > MAX_POLYGON_TRIANGLES {
            return None;
        }
    }
    Some(out)
}

/// The height where two edges cross strictly inside both (None when they do not).
fn crossing_y((a, b): (DVec2, DVec2), (c, d): (DVec2, DVec2)) -> Option<f64> {
    let r = b - a;
    let s = d - c;
    let den = r.perp_dot(s);
    if den == 0.0 {
        return None;
    }
    let t = (c - a).perp_dot(s) / den;
    let u = (c - a).perp_dot(r) / den;
    (t > 0.0 && t < 1.0 && u > 0.0 && u < 1.0).then(|| a.y + t * r.y)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn area(tris: &[[DVec2; 3]]) -> f64 {
        tris.iter()
            .map(|t| 0.5 * (t[1] - t[0]).perp_dot(t[2] - t[0]))
            .sum()
    }

    fn inside(tris: &[[DVec2; 3]], p: DVec2) -> bool {
        tris.iter().any(|t| {
            let s = |a: DVec2, b: DVec2| (b - a).perp_dot(p - a) >= 0.0;
            s(t[0], t[1]) && s(t[1], t[2]) && s(t[2], t[0])
        })
    }

    fn v(x: f64, y: f64) -> DVec2 {
        DVec2::new(x, y)
    }

    #[test]
    fn a_letter_p_with_its_hole() {
        // POV-Ray's own P of six corners with a square hole, as loops.
        let outer = vec![
            v(0., 0.),
            v(0., 6.),
            v(4., 6.),
            v(4., 3.),
            v(1., 3.),
            v(1., 0.),
        ];
        let hole = vec![v(1., 4.), v(1., 5.), v(3., 5.), v(3., 4.)];
        let t = even_odd_triangles(&[outer, hole]).unwrap();
        // 4·3 + 1·3 − 2·1.
        assert!((area(&t) - 13.0).abs() < 1e-9, "{}", area(&t));
        assert!(t.iter().all(|t| (t[1] - t[0]).perp_dot(t[2] - t[0]) > 0.0));
        assert!(inside(&t, v(0.5, 0.5)));
        assert!(!inside(&t, v(2.0, 4.5)), "the hole");
        assert!(!inside(&t, v(2.0, 1.0)), "below the bowl");
    }

    #[test]
    fn crossing_loops_alternate() {
        // Two overlapping squares: the overlap is outside by the even–odd rule.
        let a = vec![v(0., 0.), v(2., 0.), v(2., 2.), v(0., 2.)];
        let b = vec![v(1., 1.), v(3., 1.), v(3., 3.), v(1., 3.)];
        let t = even_odd_triangles(&[a, b]).unwrap();
        assert!((area(&t) - 6.0).abs() < 1e-9, "{}", area(&t));
        assert!(!inside(&t, v(1.5, 1.5)));
        // A self-crossing bow tie: both halves inside.
        let bow = vec![v(0., 0.), v(2., 2.), v(2., 0.), v(0., 2.)];
        let t = even_odd_triangles(&[bow]).unwrap();
        assert!((area(&t) - 2.0).abs() < 1e-9, "{}", area(&t));
    }

    #[test]
    fn loops_close_where_the_first_point_comes_again() {
        let p = |x: f64, y: f64| DVec3::new(x, y, 0.0);
        let pts = [
            p(0., 0.),
            p(1., 0.),
            p(1., 1.),
            p(0., 0.),
            p(5., 5.),
            p(6., 5.),
            p(6., 6.),
        ];
        let (l, closed) = loops(&pts);
        assert!(!closed);
        assert_eq!(l.len(), 2);
        assert_eq!(l[0].len(), 3);
        assert_eq!(l[1].len(), 3);
    }

    #[test]
    fn a_tilted_polygon_keeps_its_plane() {
        let pts = [
            DVec3::new(0., 0., 0.),
            DVec3::new(1., 0., 1.),
            DVec3::new(1., 1., 1.),
            DVec3::new(0., 1., 0.),
        ];
        let pl = Plane::through(&pts).unwrap();
        for p in pts {
            assert!((pl.lift(pl.project(p)) - p).length() < 1e-12);
        }
        let off = [pts[0], pts[1], pts[2], DVec3::new(0., 1., 0.5)];
        assert!(Plane::through(&off).is_none(), "not coplanar");
        let line = [pts[0], pts[1], DVec3::new(2., 0., 2.)];
        assert!(Plane::through(&line).is_none(), "colinear");
    }
}
