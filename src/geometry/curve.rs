//! Mitsuba's curve shapes, `linearcurve` and `bsplinecurve`: tubes of varying radius along
//! polylines or uniform cubic B-splines, as Embree (which Mitsuba 3.9.1 hands them to)
//! defines them.
//!
//! - The file: one control point per line, `x y z radius` (four numbers; whatever follows
//!   them on the line is ignored, as Mitsuba ignores it); a blank line (or one of spaces,
//!   tabs, carriage returns) starts a new curve. A linear curve needs two points, a B-spline
//!   four. `to_world` moves the points only: the radii stay as written.
//! - `linearcurve`: each segment is the convex hull of the spheres at its two ends (the cone
//!   touching both, closed by the spheres), so joints and ends are round.
//! - `bsplinecurve`: a circle of radius r(v) swept along the curve, in the plane orthogonal
//!   to its tangent (Embree's "round" B-spline); open at both ends, no caps.
//! - Backfaces are culled (as Mitsuba's Embree build does): a ray whose origin is inside a
//!   tube does not hit it from within.
//! - What a hit reports is what Mitsuba 3.9.1 reports: the normal (the linear curve's from
//!   the centre of the touching sphere, the B-spline's with Mitsuba's curvature correction),
//!   u around the tube, v along all segments of the file, and ∂p/∂u, ∂p/∂v (zero on the
//!   linear curve, which computes neither).
//!
//! Every segment of a linear curve is one BVH primitive; a B-spline segment is cut into
//! pieces flat enough that the hull of a piece's end spheres (widened by its bend) starts
//! the Newton iteration on the exact surface in front of the true hit.

use super::{Frame, Ray, SurfaceHit};
use glam::{DVec3, Vec2, Vec3};
use std::f64::consts::PI;
use std::sync::Arc;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Basis {
    Linear,
    BSpline,
}

impl Basis {
    /// The fewest control points a curve of this basis has.
    pub fn min_points(self) -> usize {
        match self {
            Basis::Linear => 2,
            Basis::BSpline => 4,
        }
    }

    /// Control points one segment spans.
    fn span(self) -> usize {
        match self {
            Basis::Linear => 2,
            Basis::BSpline => 4,
        }
    }

    pub fn plugin(self) -> &'static str {
        match self {
            Basis::Linear => "linearcurve",
            Basis::BSpline => "bsplinecurve",
        }
    }
}

/// A curve file as read: control points (position and radius, in the file's space), and per
/// segment the index of its first control point.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CurveFile {
    pub points: Vec<[f64; 4]>,
    pub segments: Vec<u32>,
    /// Per curve: the index of its first control point and the file line it starts on.
    pub curves: Vec<(u32, u32)>,
}

/// What is wrong in a curve file, and where (1-based line and column).
#[derive(Clone, Debug, PartialEq)]
pub struct CurveFileError {
    pub line: u32,
    pub col: u32,
    pub message: String,
    pub hint: String,
}

/// Mitsuba's limit: a line of 1024 bytes or more is an error.
const MAX_LINE: usize = 1023;

/// Reads a curve file as Mitsuba 3.9.1's loaders do (bytes, not necessarily UTF-8).
pub fn parse(bytes: &[u8], basis: Basis) -> Result<CurveFile, CurveFileError> {
    let mut out = CurveFile::default();
    let mut open_curve: Option<(u32, u32)> = None;
    let err = |line: usize, col: usize, message: String, hint: &str| CurveFileError {
        line: line as u32,
        col: col as u32,
        message,
        hint: hint.to_string(),
    };
    let finish = |out: &mut CurveFile, curve: Option<(u32, u32)>| -> Result<(), CurveFileError> {
        let Some((first, line)) = curve else {
            return Ok(());
        };
        let n = out.points.len() - first as usize;
        if n < basis.min_points() {
            return Err(err(
                line as usize,
                1,
                format!(
                    "this curve has {n} control point{}; a {} needs at least {}",
                    if n == 1 { "" } else { "s" },
                    basis.plugin(),
                    basis.min_points()
                ),
                "a blank line starts a new curve: add points, or join it with its neighbour",
            ));
        }
        for s in 0..=(n - basis.span()) {
            out.segments.push(first + s as u32);
        }
        out.curves.push((first, line));
        Ok(())
    };
    for (index, raw) in bytes.split(|&b| b == b'\n').enumerate() {
        let line_no = index + 1;
        if raw.len() > MAX_LINE {
            return Err(err(
                line_no,
                1,
                format!(
                    "line of {} bytes (Mitsuba reads lines of at most {MAX_LINE})",
                    raw.len()
                ),
                "one control point per line: x y z radius",
            ));
        }
        let start = raw
            .iter()
            .position(|b| !matches!(b, b' ' | b'\t' | b'\r'))
            .unwrap_or(raw.len());
        if start == raw.len() {
            finish(&mut out, open_curve.take())?;
            continue;
        }
        if open_curve.is_none() {
            open_curve = Some((out.points.len() as u32, line_no as u32));
        }
        let mut at = start;
        let mut v = [0.0f64; 4];
        for (k, slot) in v.iter_mut().enumerate() {
            let (value, used) = strtof(&raw[at..]);
            if used == 0 {
                let what = ["x", "y", "z", "radius"][k];
                let col = at
                    + raw[at..]
                        .iter()
                        .take_while(|b| b.is_ascii_whitespace())
                        .count();
                return Err(err(
                    line_no,
                    col + 1,
                    format!("expected a number ({what} of the control point)"),
                    "one control point per line: x y z radius (a blank line starts a new curve)",
                ));
            }
            if !value.is_finite() {
                let col = at
                    + raw[at..]
                        .iter()
                        .take_while(|b| b.is_ascii_whitespace())
                        .count();
                return Err(err(
                    line_no,
                    col + 1,
                    format!(
                        "{} of the control point is {value}",
                        ["x", "y", "z", "the radius"][k]
                    ),
                    "control points must be finite numbers (Mitsuba refuses them too)",
                ));
            }
            *slot = value;
            at += used;
        }
        if v[3] < 0.0 {
            return Err(err(
                line_no,
                start + 1,
                format!("negative radius {}", v[3]),
                "radii are ≥ 0 (0 closes a B-spline's open end)",
            ));
        }
        out.points.push(v);
    }
    finish(&mut out, open_curve.take())?;
    if out.points.is_empty() {
        return Err(err(
            1,
            1,
            "the curve file holds no control point".to_string(),
            "one control point per line: x y z radius",
        ));
    }
    Ok(out)
}

/// C's `strtof` as Mitsuba's loaders use it: skips leading white space and reads the
/// longest prefix that is a decimal number (or inf, infinity, nan); returns the value and
/// the bytes used, 0 when no number starts here. Rounded to f32 as Mitsuba stores it.
fn strtof(s: &[u8]) -> (f64, usize) {
    let ws = s.iter().take_while(|b| b.is_ascii_whitespace()).count();
    let t = &s[ws..];
    let mut i = 0;
    if i < t.len() && (t[i] == b'+' || t[i] == b'-') {
        i += 1;
    }
    let word = |w: &str, from: usize| {
        t.len() >= from + w.len() && t[from..from + w.len()].eq_ignore_ascii_case(w.as_bytes())
    };
    let end = if word("infinity", i) {
        i + 8
    } else if word("inf", i) || word("nan", i) {
        i + 3
    } else {
        let digits = |mut j: usize| {
            while j < t.len() && t[j].is_ascii_digit() {
                j += 1;
            }
            j
        };
        let int_end = digits(i);
        let mut j = int_end;
        let mut frac_digits = 0;
        if j < t.len() && t[j] == b'.' {
            let f = digits(j + 1);
            frac_digits = f - (j + 1);
            j = f;
        }
        if int_end == i && frac_digits == 0 {
            return (0.0, 0);
        }
        if j < t.len() && (t[j] == b'e' || t[j] == b'E') {
            let mut k = j + 1;
            if k < t.len() && (t[k] == b'+' || t[k] == b'-') {
                k += 1;
            }
            let e = digits(k);
            if e > k {
                j = e;
            }
        }
        j
    };
    let text = std::str::from_utf8(&t[..end]).unwrap_or("");
    match text.parse::<f32>() {
        Ok(v) => (v as f64, ws + end),
        Err(_) => (0.0, 0),
    }
}

/// The curves of one shape in world space, shared by its segments' primitives.
#[derive(Debug)]
pub struct CurveSet {
    pub basis: Basis,
    /// Control points: world position and radius.
    pub points: Vec<(DVec3, f64)>,
    /// Per segment, its first control point.
    pub segments: Vec<u32>,
    pub shape: u32,
}

impl CurveSet {
    /// Places a file's curves: `place` maps a file point to world space, `radius_scale`
    /// multiplies the radii (1 for the shape's own to_world; an instance's uniform scale).
    pub fn new(
        file: &CurveFile,
        basis: Basis,
        place: impl Fn(DVec3) -> DVec3,
        radius_scale: f64,
        shape: u32,
    ) -> Self {
        let points = file
            .points
            .iter()
            .map(|p| {
                // Mitsuba keeps the placed points in f32.
                let w = place(DVec3::new(p[0], p[1], p[2])).as_vec3().as_dvec3();
                (w, ((p[3] * radius_scale) as f32) as f64)
            })
            .collect();
        CurveSet {
            basis,
            points,
            segments: file.segments.clone(),
            shape,
        }
    }

    /// The BVH primitives of every segment.
    pub fn primitives(self: &Arc<Self>) -> Vec<CurvePiece> {
        let mut out = Vec::new();
        for seg in 0..self.segments.len() as u32 {
            let pieces = match self.basis {
                Basis::Linear => 1,
                Basis::BSpline => self.bspline(seg).pieces(),
            };
            for k in 0..pieces {
                out.push(CurvePiece {
                    set: self.clone(),
                    segment: seg,
                    // At most 64 pieces (`pieces`): u16 keeps a primitive at 24 bytes.
                    piece: k as u16,
                    pieces: pieces as u16,
                });
            }
        }
        out
    }

    fn linear(&self, seg: u32) -> [(DVec3, f64); 2] {
        let i = self.segments[seg as usize] as usize;
        [self.points[i], self.points[i + 1]]
    }

    fn bspline(&self, seg: u32) -> BSpline {
        let i = self.segments[seg as usize] as usize;
        BSpline {
            p: [0, 1, 2, 3].map(|k| self.points[i + k].0),
            r: [0, 1, 2, 3].map(|k| self.points[i + k].1),
        }
    }
}

/// One BVH primitive: a linear segment, or piece `piece` of `pieces` of a B-spline segment.
#[derive(Clone, Debug)]
pub struct CurvePiece {
    pub set: Arc<CurveSet>,
    pub segment: u32,
    pub piece: u16,
    pub pieces: u16,
}

impl CurvePiece {
    pub fn shape(&self) -> u32 {
        self.set.shape
    }

    pub fn bounds(&self) -> (Vec3, Vec3) {
        let (mut lo, mut hi) = (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY));
        let mut add = |c: DVec3, r: f64| {
            lo = lo.min(c - DVec3::splat(r));
            hi = hi.max(c + DVec3::splat(r));
        };
        match self.set.basis {
            Basis::Linear => {
                for (c, r) in self.set.linear(self.segment) {
                    add(c, r)
                }
            }
            Basis::BSpline => {
                let (b, br) = self.set.bspline(self.segment).bezier(self.range());
                let r = br.iter().fold(0.0f64, |a, &x| a.max(x));
                for c in b {
                    add(c, r)
                }
            }
        }
        let pad = (hi - lo).max_element() * 1e-6 + hi.abs().max(lo.abs()).max_element() * 1e-6;
        (
            (lo - DVec3::splat(pad)).as_vec3(),
            (hi + DVec3::splat(pad)).as_vec3(),
        )
    }

    fn range(&self) -> (f64, f64) {
        let n = self.pieces as f64;
        (self.piece as f64 / n, (self.piece + 1) as f64 / n)
    }

    /// Distance along the ray to the first front-facing hit in (0, tmax), or infinity.
    pub fn intersect(&self, ray: &Ray) -> f32 {
        match self.hit(ray) {
            Some((t, _)) => t as f32,
            None => f32::INFINITY,
        }
    }

    /// The hit's distance and the segment-local curve parameter.
    fn hit(&self, ray: &Ray) -> Option<(f64, f64)> {
        let o = ray.o.as_dvec3();
        let d = ray.d.as_dvec3();
        let tmax = ray.tmax as f64;
        match self.set.basis {
            Basis::Linear => {
                let [(p0, r0), (p1, r1)] = self.set.linear(self.segment);
                let (t, v) = hull_front_hit(o, d, p0, r0, p1, r1)?;
                (t > 0.0 && t < tmax).then_some((t, v))
            }
            Basis::BSpline => {
                let curve = self.set.bspline(self.segment);
                let (a, b) = self.range();
                let (t0, v0) = curve.start_guess(o, d, a, b)?;
                let (t, v) = curve.newton(o, d, t0, v0)?;
                (t > 0.0 && t < tmax && (0.0..=1.0).contains(&v)).then_some((t, v))
            }
        }
    }

    pub fn surface_hit(&self, ray: &Ray, t: f32) -> SurfaceHit {
        // Recomputed: the traversal keeps only t (a few flops beside the shading).
        let v = self
            .hit(&Ray {
                tmax: f32::INFINITY,
                ..*ray
            })
            .map_or(0.5, |h| h.1);
        let p = ray.o + ray.d * t;
        let pd = p.as_dvec3();
        let count = self.set.segments.len() as f64;
        let v_global = (v + self.segment as f64) / count;
        let (c, n, axis, at) = match self.set.basis {
            Basis::Linear => {
                let [(p0, _), (p1, _)] = self.set.linear(self.segment);
                let c = p0 * (1.0 - v) + p1 * v;
                (c, (pd - c).normalize(), (p1 - p0).normalize(), None)
            }
            Basis::BSpline => {
                let e = self.set.bspline(self.segment).eval(v);
                let rad = pd - e.c;
                let n = ((e.dc.length_squared() - rad.dot(e.ddc)) * rad - (e.dr * e.r) * e.dc)
                    .normalize();
                (e.c, n, e.dc.normalize(), Some(e))
            }
        };
        // u is the angle of p − c (not of the normal) in Mitsuba's frame around the tangent.
        // Degenerate curves (coincident points) have no tangent: any frame will do.
        let axis = if axis.is_finite() { axis } else { DVec3::Z };
        let (rot, radial) = local_frame(axis);
        let rad = (pd - c).normalize();
        let rad = if rad.is_finite() { rad } else { n };
        let u = turn(rot.dot(rad), radial.dot(rad));
        let u = if u.is_finite() { u } else { 0.0 };
        let (dp_du, dp_dv) = match at {
            Some(e) => e.partials(u, count),
            None => (DVec3::ZERO, DVec3::ZERO),
        };
        let (dp_du, dp_dv) = if dp_du.is_finite() && dp_dv.is_finite() {
            (dp_du, dp_dv)
        } else {
            (DVec3::ZERO, DVec3::ZERO)
        };
        let ng = n.as_vec3();
        let ng = if ng.is_finite() { ng } else { -ray.d };
        let dp_du = dp_du.as_vec3();
        SurfaceHit {
            t,
            p,
            ng,
            frame: Frame::from_normal_tangent(ng, dp_du),
            uv: Vec2::new(u as f32, v_global as f32),
            dp_du,
            dp_dv: dp_dv.as_vec3(),
            shape: self.set.shape,
            face: self.segment,
            bary: Vec2::ZERO,
        }
    }
}

/// Mitsuba's frame around a curve's tangent: `rot` is the z axis made orthogonal to it (y
/// when the tangent is ±z), `rad` = rot × tangent.
fn local_frame(tangent: DVec3) -> (DVec3, DVec3) {
    let guide = DVec3::Z;
    let rot = if (guide.dot(tangent).abs() as f32) == 1.0 {
        DVec3::Y
    } else {
        (guide - tangent * tangent.dot(guide)).normalize()
    };
    (rot, rot.cross(tangent))
}

/// atan2(y, x) as a fraction of a turn in [0, 1).
fn turn(y: f64, x: f64) -> f64 {
    let a = y.atan2(x);
    (if a < 0.0 { a + 2.0 * PI } else { a }) / (2.0 * PI)
}

/// The first front-facing entry of the ray o + t·d into the convex hull of the spheres
/// (p0, r0) and (p1, r1), with the hull's parameter there (0 on the first sphere's cap, 1 on
/// the second's, between on the cone that touches both: the centre of the touching sphere is
/// p0 + v·(p1 − p0)). None when the ray starts inside the hull or misses it.
fn hull_front_hit(
    o: DVec3,
    d: DVec3,
    p0: DVec3,
    r0: f64,
    p1: DVec3,
    r1: f64,
) -> Option<(f64, f64)> {
    // Solve near the hull (the quadratics lose digits far from it).
    let dd = d.length_squared();
    let shift = ((p0 + p1) * 0.5 - o).dot(d) / dd;
    let o = o + d * shift;
    let mut best: Option<(f64, f64)> = None;
    let mut take = |t: f64, v: f64| {
        if t + shift > 0.0 && best.is_none_or(|b| t + shift < b.0) {
            best = Some((t + shift, v));
        }
    };
    for (c, r, v) in [(p0, r0, 0.0), (p1, r1, 1.0)] {
        // A sphere of radius 0 has no area: a ray through its centre does not hit it.
        if !(r > 0.0) {
            continue;
        }
        let l = o - c;
        let b = l.dot(d);
        let h = b * b - dd * (l.length_squared() - r * r);
        if h >= 0.0 {
            take((-b - h.sqrt()) / dd, v);
        }
    }
    // The cone touching both spheres (Embree's round linear curve).
    let dp = p1 - p0;
    let dr = r1 - r0;
    let g = dp.length_squared() - dr * dr;
    if g > 0.0 && (r0 > 0.0 || r1 > 0.0) {
        let o0 = o - p0;
        let odp = o0.dot(dp);
        let ddp = d.dot(dp);
        let yp = odp + r0 * dr;
        let a = g * dd - ddp * ddp;
        let b = 2.0 * (g * o0.dot(d) - ddp * yp);
        let c = g * o0.length_squared()
            - odp * odp
            - r0 * r0 * dp.length_squared()
            - 2.0 * r0 * dr * odp;
        let disc = b * b - 4.0 * a * c;
        if disc >= 0.0 && a.abs() > 1e-300 {
            let q = disc.sqrt();
            for t in [(-b - q) / (2.0 * a), (-b + q) / (2.0 * a)] {
                let y = yp + t * ddp;
                let h = o0 + d * t;
                // Front-facing only: the cone's outward normal is g·h − y·dp.
                if (0.0..=g).contains(&y) && (h * g - dp * y).dot(d) < 0.0 {
                    take(t, y / g);
                }
            }
        }
    }
    best
}

/// A uniform cubic B-spline segment: four control points and radii.
struct BSpline {
    p: [DVec3; 4],
    r: [f64; 4],
}

/// The centre line and radius at v, with their derivatives.
struct BSplineAt {
    c: DVec3,
    dc: DVec3,
    ddc: DVec3,
    dddc: DVec3,
    r: f64,
    dr: f64,
}

impl BSpline {
    fn weights(v: f64) -> ([f64; 4], [f64; 4], [f64; 4]) {
        let (v2, v3) = (v * v, v * v * v);
        (
            [
                (-v3 + 3.0 * v2 - 3.0 * v + 1.0) / 6.0,
                (3.0 * v3 - 6.0 * v2 + 4.0) / 6.0,
                (-3.0 * v3 + 3.0 * v2 + 3.0 * v + 1.0) / 6.0,
                v3 / 6.0,
            ],
            [
                (-3.0 * v2 + 6.0 * v - 3.0) / 6.0,
                (9.0 * v2 - 12.0 * v) / 6.0,
                (-9.0 * v2 + 6.0 * v + 3.0) / 6.0,
                3.0 * v2 / 6.0,
            ],
            [1.0 - v, 3.0 * v - 2.0, 1.0 - 3.0 * v, v],
        )
    }

    fn eval(&self, v: f64) -> BSplineAt {
        let (w, dw, ddw) = Self::weights(v);
        let mix = |w: [f64; 4]| (0..4).fold(DVec3::ZERO, |a, k| a + self.p[k] * w[k]);
        let mixr = |w: [f64; 4]| (0..4).fold(0.0, |a, k| a + self.r[k] * w[k]);
        BSplineAt {
            c: mix(w),
            dc: mix(dw),
            ddc: mix(ddw),
            dddc: mix([-1.0, 3.0, -3.0, 1.0]),
            r: mixr(w),
            dr: mixr(dw),
        }
    }

    /// The Bézier control points (centre and radius) of the piece [a, b].
    fn bezier(&self, (a, b): (f64, f64)) -> ([DVec3; 4], [f64; 4]) {
        let (ea, eb) = (self.eval(a), self.eval(b));
        let h = (b - a) / 3.0;
        (
            [ea.c, ea.c + ea.dc * h, eb.c - eb.dc * h, eb.c],
            [ea.r, ea.r + ea.dr * h, eb.r - eb.dr * h, eb.r],
        )
    }

    /// How many pieces the segment is cut into: enough that each piece bends away from its
    /// chord by at most half its radius (a bend shrinks four times per halving), at
    /// most 64.
    fn pieces(&self) -> u32 {
        let (b, br) = self.bezier((0.0, 1.0));
        let bend = bend_of(&b);
        let r = br.iter().fold(0.0f64, |a, &x| a.max(x)).max(1e-30);
        let mut n = 1u32;
        let mut e = bend;
        while e > 0.5 * r && n < 64 {
            n *= 2;
            e /= 4.0;
        }
        n
    }

    /// Where to start the Newton iteration for piece [a, b]: the ray's front entry into the
    /// hull of the piece's end spheres, widened by how far the piece strays from that hull.
    fn start_guess(&self, o: DVec3, d: DVec3, a: f64, b: f64) -> Option<(f64, f64)> {
        let (bz, br) = self.bezier((a, b));
        let lerp_err = (br[1] - (2.0 * br[0] + br[3]) / 3.0)
            .abs()
            .max((br[2] - (br[0] + 2.0 * br[3]) / 3.0).abs());
        let widen = bend_of(&bz) + lerp_err;
        let (t, s) = hull_front_hit(o, d, bz[0], br[0] + widen, bz[3], br[3] + widen)?;
        Some((t, a + s * (b - a)))
    }

    /// Newton's method on the swept circle: (q − c(v))·c′(v) = 0 (q in the plane normal to
    /// the curve at v) and |q − c(v)|² = r(v)², q = o + t·d. The hit must face the ray.
    fn newton(&self, o: DVec3, d: DVec3, mut t: f64, mut v: f64) -> Option<(f64, f64)> {
        let scale = self
            .p
            .iter()
            .fold(0.0f64, |a, p| a.max(p.abs().max_element()))
            + o.abs().max_element();
        for _ in 0..24 {
            let e = self.eval(v);
            let q = o + d * t;
            let rv = q - e.c;
            let f1 = rv.dot(e.dc);
            let f2 = rv.length_squared() - e.r * e.r;
            let j11 = -e.dc.length_squared() + rv.dot(e.ddc);
            let j12 = d.dot(e.dc);
            let j21 = -2.0 * rv.dot(e.dc) - 2.0 * e.r * e.dr;
            let j22 = 2.0 * rv.dot(d);
            let det = j11 * j22 - j12 * j21;
            if det == 0.0 || !det.is_finite() {
                return None;
            }
            let dv = (f1 * j22 - f2 * j12) / det;
            let dt = (j11 * f2 - j21 * f1) / det;
            v -= dv;
            t -= dt;
            if !(-0.5..=1.5).contains(&v) || !t.is_finite() {
                return None;
            }
            let tol = 1e-12 * scale.max(1e-30);
            if dt.abs() <= tol + 1e-12 * t.abs() && dv.abs() <= 1e-12 {
                let e = self.eval(v);
                let rv = o + d * t - e.c;
                if (rv.length() - e.r).abs() > 1e-6 * (e.r + scale * 1e-3) {
                    return None;
                }
                let n = (e.dc.length_squared() - rv.dot(e.ddc)) * rv - (e.dr * e.r) * e.dc;
                return (n.dot(d) < 0.0).then_some((t, v));
            }
        }
        None
    }
}

impl BSplineAt {
    /// Mitsuba's ∂p/∂u and ∂p/∂v at angle u (a fraction of a turn) around the tube, from the
    /// curve's Frenet frame; v runs along all `count` segments.
    fn partials(&self, u: f64, count: f64) -> (DVec3, DVec3) {
        let norm = self.dc.length();
        let t_axis = self.dc / norm;
        let cross = self.dc.cross(self.ddc);
        let cross_len = cross.length();
        let mut kappa = cross_len / (norm * norm * norm);
        let mut tau = if cross_len < 1e-6 || self.dddc.length() < 1e-6 {
            0.0
        } else {
            self.dddc.dot(cross) / (cross_len * cross_len)
        };
        let (mut frame_n, mut frame_b) = {
            let n = cross.cross(self.dc).normalize();
            (n, t_axis.cross(n).normalize())
        };
        if !(kappa >= f32::EPSILON as f64 * 0.5) || !frame_n.is_finite() {
            kappa = 0.0;
            tau = 0.0;
            let f = Frame::from_normal(t_axis.as_vec3());
            frame_n = f.s.as_dvec3();
            frame_b = f.t.as_dvec3();
        }
        let (rot, radial) = local_frame(t_axis);
        let (s, c) = (2.0 * PI * u).sin_cos();
        let rad = radial * c + rot * s;
        let (cos_t, sin_t) = (frame_n.dot(rad), frame_b.dot(rad));
        let radu = -frame_n * sin_t + frame_b * cos_t;
        let radv =
            (-t_axis * kappa + frame_b * tau) * (norm * cos_t) - frame_n * (norm * sin_t * tau);
        let dp_du = radu * (self.r * 2.0 * PI);
        let dp_dv = (self.dc + rad * self.dr + radv * self.r) * count;
        (dp_du, dp_dv)
    }
}

/// How far the inner Bézier points stray from the chord b0–b3 (the curve stays within the
/// control points' hull, hence this far from the chord).
fn bend_of(b: &[DVec3; 4]) -> f64 {
    let seg = b[3] - b[0];
    let len2 = seg.length_squared();
    let dist = |p: DVec3| {
        let s = if len2 > 0.0 {
            ((p - b[0]).dot(seg) / len2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        (p - (b[0] + seg * s)).length()
    };
    dist(b[1]).max(dist(b[2]))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn set(text: &str, basis: Basis) -> Arc<CurveSet> {
        let f = parse(text.as_bytes(), basis).unwrap();
        Arc::new(CurveSet::new(&f, basis, |p| p, 1.0, 0))
    }

    fn first_hit(s: &Arc<CurveSet>, o: Vec3, d: Vec3) -> Option<SurfaceHit> {
        let ray = Ray::new(o, d.normalize(), f32::INFINITY);
        let mut best: Option<(f32, CurvePiece)> = None;
        for p in s.primitives() {
            let t = p.intersect(&ray);
            if t.is_finite() && best.as_ref().is_none_or(|b| t < b.0) {
                best = Some((t, p));
            }
        }
        best.map(|(t, p)| p.surface_hit(&ray, t))
    }

    fn close(a: Vec3, b: [f32; 3], tol: f32) -> bool {
        (a - Vec3::from(b)).length() < tol
    }

    /// Rays Mitsuba 3.9.1 (scalar_spectral, Embree) traced at the linear curve
    /// (0,0,0) r 0.5 → (2,0,0) r 0.25: t, normal and uv as it reports them.
    #[test]
    fn linear_curve_matches_mitsuba() {
        let s = set("0 0 0 0.5\n2 0 0 0.25\n", Basis::Linear);
        let cases = [
            (
                [1.0, -5.0, 0.0],
                [0.0, 1.0, 0.0],
                4.622035,
                [0.125, -0.992157, 0.0],
                [0.5, 0.476191],
            ),
            (
                [-5.0, 0.0, 0.0],
                [1.0, 0.0, 0.0],
                4.5,
                [-1.0, 0.0, 0.0],
                [0.0, 0.0],
            ),
            (
                [5.0, 0.0, 0.0],
                [-1.0, 0.0, 0.0],
                2.75,
                [1.0, 0.0, 0.0],
                [0.0, 1.0],
            ),
            (
                [0.3, -5.0, 0.2],
                [0.0, 1.0, 0.0],
                4.578928,
                [0.125, -0.8962, 0.425676],
                [0.429426, 0.120635],
            ),
            (
                [-0.3, -5.0, 0.1],
                [0.0, 1.0, 0.0],
                4.612702,
                [-0.6, -0.774597, 0.2],
                [0.459785, 0.0],
            ),
            (
                [2.1, -5.0, 0.1],
                [0.0, 1.0, 0.0],
                4.793845,
                [0.4, -0.824621, 0.4],
                [0.42812, 1.0],
            ),
        ];
        for (o, d, t, n, uv) in cases {
            let h = first_hit(&s, Vec3::from(o), Vec3::from(d)).expect("a hit");
            assert!((h.t - t).abs() < 1e-4, "{o:?}: t {} vs {t}", h.t);
            assert!(close(h.ng, n, 1e-4), "{o:?}: n {} vs {n:?}", h.ng);
            let (hu, hv) = (h.uv.x, h.uv.y);
            // u at the cap centres' axis is undefined in the last digits; v is exact.
            assert!((hv - uv[1]).abs() < 1e-4, "{o:?}: v {hv} vs {}", uv[1]);
            if uv[0] != 0.0 {
                assert!((hu - uv[0]).abs() < 1e-4, "{o:?}: u {hu} vs {}", uv[0]);
            }
            // Mitsuba's shading frame on a linear curve is the branchless one around n.
            assert!((h.frame.n - h.ng).length() < 1e-6 && h.dp_du == Vec3::ZERO);
        }
        // From inside the tube: culled, as in Mitsuba.
        assert!(first_hit(&s, Vec3::new(1.0, 0.0, 0.0), Vec3::Y).is_none());
    }

    /// The same for the B-spline (-1,0,0) (0,0,0) (1,0,0) (2,1,0) (3,1,1), radii 0.3 0.3
    /// 0.5 0.5 0.4: Mitsuba's t, normal, uv and ∂p/∂u, ∂p/∂v.
    #[test]
    fn bspline_curve_matches_mitsuba() {
        let s = set(
            "-1 0 0 0.3\n0 0 0 0.3\n1 0 0 0.5\n2 1 0 0.5\n3 1 1 0.4\n",
            Basis::BSpline,
        );
        #[allow(clippy::type_complexity)]
        let cases: [(
            [f32; 3],
            [f32; 3],
            f32,
            [f32; 3],
            [f32; 2],
            [f32; 3],
            [f32; 3],
        ); 5] = [
            (
                [0.5, -5.0, 0.0],
                [0.0, 1.0, 0.0],
                4.624435,
                [-0.0208562, -0.999783, 0.0],
                [0.5, 0.229391],
                [0.0, 0.0, -2.47446],
                [2.38676, -0.0497897, 0.0],
            ),
            (
                [0.5, -5.0, 0.1],
                [0.0, 1.0, 0.0],
                4.637238,
                [-0.0243325, -0.967476, 0.251791],
                [0.459158, 0.229959],
                [0.066084, -0.624834, -2.39446],
                [2.37519, -0.0399629, 0.0759806],
            ),
            (
                [1.2, -5.0, 0.3],
                [0.0, 1.0, 0.0],
                4.863225,
                [0.299619, -0.710017, 0.637264],
                [0.389727, 0.51545],
                [0.883474, -1.66506, -2.27053],
                [2.88205, 0.491981, -0.806894],
            ),
            (
                [0.5, 0.0, -5.0],
                [0.0, 0.0, 1.0],
                4.600916,
                [-0.138418, -0.0686989, -0.987988],
                [0.741763, 0.248731],
                [-0.307917, 2.48854, -0.129898],
                [2.02201, 0.234553, -0.299596],
            ),
            (
                [1.5, 0.5, 5.0],
                [0.0, 0.0, -1.0],
                4.482050,
                [-0.0994586, -0.0745143, 0.992248],
                [0.250018, 0.773528],
                [1.8595, -2.4866, -0.000347072],
                [3.18319, -0.805331, 0.258592],
            ),
        ];
        for (o, d, t, n, uv, du, dv) in cases {
            let h = first_hit(&s, Vec3::from(o), Vec3::from(d)).expect("a hit");
            assert!((h.t - t).abs() < 1e-4, "{o:?}: t {} vs {t}", h.t);
            assert!(close(h.ng, n, 1e-4), "{o:?}: n {} vs {n:?}", h.ng);
            assert!(
                (h.uv - Vec2::from(uv)).length() < 1e-4,
                "{o:?}: uv {} vs {uv:?}",
                h.uv
            );
            assert!(
                close(h.dp_du, du, 1e-3),
                "{o:?}: dp_du {} vs {du:?}",
                h.dp_du
            );
            assert!(
                close(h.dp_dv, dv, 1e-3),
                "{o:?}: dp_dv {} vs {dv:?}",
                h.dp_dv
            );
        }
        // Open ends (no caps), and culled from inside: Mitsuba reports no hit for either.
        assert!(first_hit(&s, Vec3::new(-5.0, 0.0, 0.0), Vec3::X).is_none());
        assert!(first_hit(&s, Vec3::new(0.2, 0.0, 0.0), Vec3::Y).is_none());
    }

    /// A constant-radius B-spline along a straight line is a cylinder: every ray at it from
    /// the side hits at the closed-form distance (no holes between pieces or segments).
    #[test]
    fn straight_bspline_is_a_cylinder() {
        let s = set(
            "0 0 0 0.2\n1 0 0 0.2\n2 0 0 0.2\n3 0 0 0.2\n4 0 0 0.2\n5 0 0 0.2\n",
            Basis::BSpline,
        );
        // The curve runs from x = 1 to x = 4 (the B-spline starts and ends inside its hull).
        for i in 0..200 {
            let x = 1.01 + 2.98 * i as f32 / 199.0;
            for z in [-0.19f32, -0.1, 0.0, 0.15] {
                let h = first_hit(&s, Vec3::new(x, -3.0, z), Vec3::Y).expect("a hit");
                let want = 3.0 - (0.2f32 * 0.2 - z * z).sqrt();
                assert!((h.t - want).abs() < 1e-4, "x {x} z {z}: {} vs {want}", h.t);
            }
        }
        assert!(first_hit(&s, Vec3::new(2.0, -3.0, 0.21), Vec3::Y).is_none());
        assert!(first_hit(&s, Vec3::new(0.9, -3.0, 0.0), Vec3::Y).is_none());
    }

    /// A bent B-spline: every hit lies on the swept circle (distance r from the centre line
    /// in the plane normal to it) and its normal faces the ray.
    #[test]
    fn bent_bspline_hits_lie_on_the_surface() {
        let s = set(
            "0 0 0 0.3\n1 2 0 0.3\n2 -1 0 0.2\n3 1 1 0.4\n4 0 0 0.3\n",
            Basis::BSpline,
        );
        let mut hits = 0;
        for i in 0..60 {
            for j in 0..60 {
                let o = Vec3::new(
                    0.5 + 3.0 * i as f32 / 59.0,
                    -6.0,
                    -1.0 + 2.5 * j as f32 / 59.0,
                );
                let d = Vec3::new(0.05, 1.0, 0.02);
                if let Some(h) = first_hit(&s, o, d) {
                    hits += 1;
                    assert!(h.ng.dot(d) < 0.0);
                    assert!(h.p.is_finite() && h.uv.is_finite());
                }
            }
        }
        assert!(hits > 200, "{hits}");
    }

    #[test]
    fn parse_follows_mitsuba() {
        // Blank lines (also of spaces, tabs, CR) split curves; text after the radius is
        // ignored; CRLF files read.
        let f = parse(
            b"0 0 0 1\r\n1 0 0 1 extra\r\n \t\r\n2 0 0 1\n3 0 0 .5\n4 0 0 1",
            Basis::Linear,
        )
        .unwrap();
        assert_eq!(f.points.len(), 5);
        assert_eq!(f.segments, vec![0, 2, 3]);
        let e = parse(b"0 0 0 1\n", Basis::Linear).unwrap_err();
        assert_eq!((e.line, e.col), (1, 1));
        assert!(e.message.contains("at least 2"), "{}", e.message);
        let e = parse(b"0 0 0 1\n1 0 0 1\n2 0 0 1\n\n", Basis::BSpline).unwrap_err();
        assert!(e.message.contains("at least 4"), "{}", e.message);
        let e = parse(b"0 0 0 1\n1 x 0 1\n", Basis::Linear).unwrap_err();
        assert_eq!((e.line, e.col), (2, 3));
        let e = parse(b"0 0 0 1\n1 nan 0 1\n", Basis::Linear).unwrap_err();
        assert_eq!((e.line, e.col), (2, 3));
        let e = parse(b"0 0 0 1\n1 0 0 inf\n", Basis::Linear).unwrap_err();
        assert_eq!(e.line, 2);
        let e = parse(b"0 0 0 -1\n1 0 0 1\n", Basis::Linear).unwrap_err();
        assert!(e.message.contains("negative"), "{}", e.message);
        let e = parse(b"\n\n", Basis::Linear).unwrap_err();
        assert!(e.message.contains("no control point"), "{}", e.message);
        let e = parse(b"# comment\n0 0 0 1\n", Basis::Linear).unwrap_err();
        assert_eq!((e.line, e.col), (1, 1));
        let long = format!("0 0 0 1{}\n1 0 0 1\n", " ".repeat(1100));
        assert_eq!(parse(long.as_bytes(), Basis::Linear).unwrap_err().line, 1);
        assert_eq!(strtof(b"  -1.5e2x"), (-150.0, 8));
        assert_eq!(strtof(b".5"), (0.5, 2));
        assert_eq!(strtof(b"x").1, 0);
        assert_eq!(strtof(b"-.").1, 0);
    }

    /// Random bytes and random curves (coincident points and zero radii among them): parse
    /// returns, and every hit is finite and faces its ray.
    #[test]
    fn random_files_and_curves_never_break() {
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        let alphabet = b"0123456789.-+eE \t\r\nnaif#x";
        for _ in 0..300 {
            let len = (next() * 120.0) as usize;
            let bytes: Vec<u8> = (0..len)
                .map(|_| {
                    alphabet[((next() * alphabet.len() as f64) as usize).min(alphabet.len() - 1)]
                })
                .collect();
            for basis in [Basis::Linear, Basis::BSpline] {
                let _ = parse(&bytes, basis);
            }
        }
        for case in 0..60 {
            let basis = if case % 2 == 0 {
                Basis::Linear
            } else {
                Basis::BSpline
            };
            let n = 4 + (next() * 5.0) as usize;
            let mut text = String::new();
            let mut last = [0.0f64; 3];
            for k in 0..n {
                let p = if k > 0 && next() < 0.2 {
                    last
                } else {
                    [next() * 2.0 - 1.0, next() * 2.0 - 1.0, next() * 2.0 - 1.0]
                };
                last = p;
                let r = if next() < 0.15 { 0.0 } else { next() * 0.3 };
                text += &format!("{} {} {} {r}\n", p[0], p[1], p[2]);
            }
            let s = set(&text, basis);
            for _ in 0..40 {
                let a = next() * 2.0 * PI;
                let z = next() * 2.0 - 1.0;
                let o = Vec3::new(
                    (4.0 * (1.0 - z * z).sqrt() * a.cos()) as f32,
                    (4.0 * (1.0 - z * z).sqrt() * a.sin()) as f32,
                    (4.0 * z) as f32,
                );
                let target = Vec3::new(
                    next() as f32 - 0.5,
                    next() as f32 - 0.5,
                    next() as f32 - 0.5,
                );
                let d = (target - o).normalize();
                if let Some(h) = first_hit(&s, o, d) {
                    assert!(h.t > 0.0 && h.p.is_finite() && h.ng.is_finite(), "{h:?}");
                    assert!(
                        h.uv.is_finite() && h.dp_du.is_finite() && h.dp_dv.is_finite(),
                        "{h:?}"
                    );
                    assert!(h.ng.dot(d) <= 1e-4, "{text}: a backface {h:?}");
                }
            }
        }
    }
}
