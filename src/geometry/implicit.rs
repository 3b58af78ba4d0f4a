//! Implicit surfaces as true ray intersections: the zero set of f(p) in a shape's local
//! space, seen where every clip region holds the point (POV-Ray's polynomial shapes and
//! superellipsoid, with `clipped_by`/`bounded_by` regions).
//!
//! A polynomial restricted to a ray segment is a polynomial of one variable; its roots are
//! isolated exactly by the roots of its derivatives (between two consecutive critical
//! points it is monotonic) and polished by bisection in f64, so no root with a sign change
//! is missed, whatever the degree. A superellipsoid is not polynomial: its segment is
//! sampled for the first sign change, then bisected.

pub use super::blob::Blob;
use super::{AreaSample, Frame, Ray, SurfaceHit};
use glam::{DAffine3, DMat3, DVec3, Vec2, Vec3};

/// The highest polynomial degree solved (POV-Ray's `poly` goes to 15 as well).
pub const MAX_DEGREE: usize = 15;

#[derive(Clone, Debug)]
pub enum Surface {
    /// Σ c·x^i·y^j·z^k over ([i, j, k], c), negative inside.
    Polynomial { terms: Vec<([u8; 3], f64)> },
    /// (|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n) − 1, within [-1, 1]³.
    Superellipsoid { e: f64, n: f64 },
    /// POV-Ray's blob (`blob.rs`), negative inside.
    Blob(super::blob::Blob),
    /// POV-Ray's isosurface (`isosurface.rs`), negative inside.
    Field(Box<super::isosurface::Isosurface>),
    /// POV-Ray's julia_fractal (`julia.rs`), −1 inside and 1 outside.
    Julia(Box<super::julia::Julia>),
}

impl Surface {
    fn degree(&self) -> usize {
        match self {
            Surface::Polynomial { terms } => terms
                .iter()
                .map(|(p, _)| p.iter().map(|&e| e as usize).sum())
                .max()
                .unwrap_or(0),
            Surface::Superellipsoid { .. }
            | Surface::Blob(_)
            | Surface::Field(_)
            | Surface::Julia(_) => 0,
        }
    }

    pub fn value(&self, p: DVec3) -> f64 {
        match self {
            Surface::Polynomial { terms } => terms
                .iter()
                .map(|&([i, j, k], c)| {
                    c * p.x.powi(i as i32) * p.y.powi(j as i32) * p.z.powi(k as i32)
                })
                .sum(),
            &Surface::Superellipsoid { e, n } => {
                let xy = p.x.abs().powf(2.0 / e) + p.y.abs().powf(2.0 / e);
                xy.powf(e / n) + p.z.abs().powf(2.0 / n) - 1.0
            }
            Surface::Blob(b) => b.value(p),
            Surface::Field(f) => f.value(p),
            Surface::Julia(j) => j.value(p),
        }
    }

    /// ∇f at `p` (analytic for polynomials, central differences for the superellipsoid).
    pub fn gradient(&self, p: DVec3) -> DVec3 {
        match self {
            Surface::Polynomial { terms } => {
                let mut g = DVec3::ZERO;
                let pw = |v: f64, e: u8| if e == 0 { 1.0 } else { v.powi(e as i32) };
                for &([i, j, k], c) in terms {
                    let (x, y, z) = (pw(p.x, i), pw(p.y, j), pw(p.z, k));
                    if i > 0 {
                        g.x += c * i as f64 * pw(p.x, i - 1) * y * z;
                    }
                    if j > 0 {
                        g.y += c * j as f64 * x * pw(p.y, j - 1) * z;
                    }
                    if k > 0 {
                        g.z += c * k as f64 * x * y * pw(p.z, k - 1);
                    }
                }
                g
            }
            Surface::Blob(b) => b.gradient(p),
            Surface::Field(f) => f.gradient(p),
            Surface::Julia(j) => j.normal(p),
            Surface::Superellipsoid { .. } => {
                let h = 1e-6;
                let d = |a: DVec3| (self.value(p + a * h) - self.value(p - a * h)) / (2.0 * h);
                DVec3::new(d(DVec3::X), d(DVec3::Y), d(DVec3::Z))
            }
        }
    }
}

/// A convex clip region: the unit cube, unit sphere or half-space z ≤ 0 of its own space.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RegionShape {
    Cube,
    Sphere,
    HalfSpace,
}

#[derive(Clone, Debug)]
pub struct Region {
    pub shape: RegionShape,
    /// Local point → the region's space.
    pub to_region: DAffine3,
}

impl Region {
    /// Whether the local point `p` is in the region (closed).
    pub fn holds(&self, p: DVec3) -> bool {
        let q = self.to_region.transform_point3(p);
        match self.shape {
            RegionShape::Cube => q.abs().max_element() <= 1.0,
            RegionShape::Sphere => q.length_squared() <= 1.0,
            RegionShape::HalfSpace => q.z <= 0.0,
        }
    }

    /// The parameter interval of the local ray o + t·d inside the region.
    pub(super) fn interval(&self, o: DVec3, d: DVec3) -> Option<(f64, f64)> {
        let o = self.to_region.transform_point3(o);
        let d = self.to_region.transform_vector3(d);
        match self.shape {
            RegionShape::Cube => {
                let (mut t0, mut t1) = (f64::NEG_INFINITY, f64::INFINITY);
                for k in 0..3 {
                    if d[k] == 0.0 {
                        if o[k].abs() > 1.0 {
                            return None;
                        }
                    } else {
                        let (a, b) = ((-1.0 - o[k]) / d[k], (1.0 - o[k]) / d[k]);
                        t0 = t0.max(a.min(b));
                        t1 = t1.min(a.max(b));
                    }
                }
                (t0 <= t1).then_some((t0, t1))
            }
            RegionShape::Sphere => {
                let a = d.length_squared();
                let b = o.dot(d);
                let c = o.length_squared() - 1.0;
                let disc = b * b - a * c;
                if a == 0.0 || disc < 0.0 {
                    return (a == 0.0 && c <= 0.0).then_some((f64::NEG_INFINITY, f64::INFINITY));
                }
                let s = disc.sqrt();
                Some(((-b - s) / a, (-b + s) / a))
            }
            RegionShape::HalfSpace => {
                if d.z == 0.0 {
                    return (o.z <= 0.0).then_some((f64::NEG_INFINITY, f64::INFINITY));
                }
                let t = -o.z / d.z;
                Some(if d.z > 0.0 {
                    (f64::NEG_INFINITY, t)
                } else {
                    (t, f64::INFINITY)
                })
            }
        }
    }

    /// The region's corners in local space, if it is bounded.
    fn local_corners(&self) -> Option<[DVec3; 8]> {
        if self.shape == RegionShape::HalfSpace {
            return None;
        }
        let back = self.to_region.inverse();
        Some(std::array::from_fn(|k| {
            let c = DVec3::new(
                if k & 1 == 0 { -1.0 } else { 1.0 },
                if k & 2 == 0 { -1.0 } else { 1.0 },
                if k & 4 == 0 { -1.0 } else { 1.0 },
            );
            back.transform_point3(c)
        }))
    }
}

#[derive(Clone, Debug)]
pub struct ImplicitPrim {
    surface: Surface,
    regions: Vec<Region>,
    to_local: DAffine3,
    to_world: DAffine3,
    normal_matrix: DMat3,
    lo: Vec3,
    hi: Vec3,
    pub shape: u32,
    orientation: f64,
}

impl ImplicitPrim {
    /// The surface placed by `to_world`, clipped by `regions` (a superellipsoid adds its
    /// own cube). An error when nothing bounds it or the polynomial is of too high a degree.
    pub fn new(
        surface: Surface,
        mut regions: Vec<Region>,
        to_world: DAffine3,
        shape: u32,
        flip: bool,
    ) -> Result<Self, String> {
        if surface.degree() > MAX_DEGREE {
            return Err(format!(
                "a polynomial of degree {} (spektral solves up to {MAX_DEGREE})",
                surface.degree()
            ));
        }
        if matches!(surface, Surface::Superellipsoid { .. }) {
            regions.push(Region {
                shape: RegionShape::Cube,
                to_region: DAffine3::IDENTITY,
            });
        }
        if let Surface::Julia(j) = &surface {
            let (r, to_fractal) = j.bounding_sphere();
            regions.push(Region {
                shape: RegionShape::Sphere,
                to_region: DAffine3::from_scale(DVec3::splat(1.0 / r)) * to_fractal,
            });
        }
        if let Surface::Blob(b) = &surface {
            // The box of the components that add to the field.
            let Some((lo, hi)) = b.local_bounds() else {
                return Err("a blob with no component of positive strength is empty".into());
            };
            let half = ((hi - lo) * 0.5).max(DVec3::splat(1e-9));
            regions.push(Region {
                shape: RegionShape::Cube,
                to_region: DAffine3::from_scale(1.0 / half)
                    * DAffine3::from_translation(-(lo + hi) * 0.5),
            });
        }
        // The world box: the intersection of the boxes of the bounded regions.
        let (mut lo, mut hi) = (DVec3::splat(f64::NEG_INFINITY), DVec3::splat(f64::INFINITY));
        for r in &regions {
            if let Some(c) = r.local_corners() {
                let (a, b) = c.iter().fold(
                    (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
                    |(a, b), &p| {
                        let w = to_world.transform_point3(p);
                        (a.min(w), b.max(w))
                    },
                );
                lo = lo.max(a);
                hi = hi.min(b);
            }
        }
        if !(lo.is_finite() && hi.is_finite()) {
            return Err("the surface is unbounded: nothing clips it to a finite region".into());
        }
        let pad = (hi - lo).max_element() * 1e-6;
        let normal_matrix = DMat3::from(to_world.matrix3).inverse().transpose();
        Ok(ImplicitPrim {
            surface,
            regions,
            to_local: to_world.inverse(),
            to_world,
            normal_matrix,
            lo: (lo - pad).as_vec3(),
            hi: (hi + pad).as_vec3(),
            shape,
            orientation: if flip { -1.0 } else { 1.0 },
        })
    }

    pub fn bounds(&self) -> (Vec3, Vec3) {
        (self.lo, self.hi)
    }

    fn local_ray(&self, ray: &Ray) -> (DVec3, DVec3) {
        (
            self.to_local.transform_point3(ray.o.as_dvec3()),
            self.to_local.transform_vector3(ray.d.as_dvec3()),
        )
    }

    /// Distance along the ray to the first hit in (0, tmax), or infinity.
    pub fn intersect(&self, ray: &Ray) -> f32 {
        self.intersect_after(ray, 0.0)
    }

    /// Distance along the ray to the first hit in (tmin, tmax), or infinity (CSG walks a
    /// surface's crossings one after the other).
    pub fn intersect_after(&self, ray: &Ray, tmin: f64) -> f32 {
        let (o, d) = self.local_ray(ray);
        let (mut lo, mut hi) = (tmin, ray.tmax as f64);
        for r in &self.regions {
            let Some((a, b)) = r.interval(o, d) else {
                return f32::INFINITY;
            };
            lo = lo.max(a);
            hi = hi.min(b);
        }
        if !(lo < hi) || !hi.is_finite() {
            return f32::INFINITY;
        }
        let t = match &self.surface {
            Surface::Polynomial { terms } => first_polynomial_root(terms, o, d, lo, hi),
            Surface::Superellipsoid { .. } => self.first_sampled_root(o, d, lo, hi),
            Surface::Blob(b) => b.first_root(o, d, lo, hi),
            Surface::Field(f) => f.first_root(o, d, tmin, lo, hi),
            Surface::Julia(j) => j.first_root(o, d, lo, hi),
        };
        match t {
            Some(t) if t > tmin && t < ray.tmax as f64 => t as f32,
            _ => f32::INFINITY,
        }
    }

    /// The first sign change of f along [lo, hi], sampled then bisected.
    fn first_sampled_root(&self, o: DVec3, d: DVec3, lo: f64, hi: f64) -> Option<f64> {
        const STEPS: usize = 96;
        let f = |t: f64| self.surface.value(o + d * t);
        let (mut a, mut fa) = (lo, f(lo));
        for k in 1..=STEPS {
            let b = lo + (hi - lo) * k as f64 / STEPS as f64;
            let fb = f(b);
            if fa == 0.0 {
                return Some(a);
            }
            if (fa < 0.0) != (fb < 0.0) {
                return Some(bisect(f, a, b, fa));
            }
            (a, fa) = (b, fb);
        }
        None
    }

    pub fn surface_hit(&self, ray: &Ray, t: f32) -> SurfaceHit {
        let (o, d) = self.local_ray(ray);
        let pl = o + d * t as f64;
        let g = match &self.surface {
            Surface::Field(f) => f.normal(pl, o, d, t as f64),
            Surface::Julia(j) => j.hit_normal(o, d, t as f64),
            s => s.gradient(pl),
        };
        let nw = self.normal_matrix * g;
        let ng = if nw.length_squared() > 0.0 && nw.is_finite() {
            (nw.normalize() * self.orientation).as_vec3()
        } else {
            -ray.d.normalize()
        };
        let frame = Frame::from_normal(ng);
        // uv: the local point's direction as longitude and colatitude, as on a sphere.
        let dir = pl.normalize_or_zero();
        let phi = dir.y.atan2(dir.x);
        let uv = Vec2::new(
            ((phi + std::f64::consts::TAU) % std::f64::consts::TAU / std::f64::consts::TAU) as f32,
            (dir.z.clamp(-1.0, 1.0).acos() / std::f64::consts::PI) as f32,
        );
        SurfaceHit {
            t,
            p: self.to_world.transform_point3(pl).as_vec3(),
            ng,
            frame,
            uv,
            dp_du: frame.s,
            dp_dv: frame.t,
            shape: self.shape,
            face: 0,
            bary: Vec2::ZERO,
        }
    }

    /// Never drawn (an implicit surface carries no emitter): a zero density says so.
    pub fn sample_area(&self, _u: Vec2) -> AreaSample {
        AreaSample {
            p: self.lo,
            n: Vec3::Z,
            pdf_area: 0.0,
            uv: Vec2::ZERO,
            face: 0,
            bary: Vec2::ZERO,
        }
    }
}

/// The first root of f(o + t·d) in [lo, hi] for the polynomial `terms`: the polynomial in
/// s ∈ [0, 1] (t = lo + s·(hi − lo)) has coefficients whose size is what each power
/// contributes over the segment, so negligible leading ones can be dropped safely.
fn first_polynomial_root(
    terms: &[([u8; 3], f64)],
    o: DVec3,
    d: DVec3,
    lo: f64,
    hi: f64,
) -> Option<f64> {
    let len = hi - lo;
    let start = o + d * lo;
    let step = d * len;
    // Powers of each coordinate as polynomials in s.
    let mut pows = [[[0.0f64; MAX_DEGREE + 1]; MAX_DEGREE + 1]; 3];
    let degree = terms
        .iter()
        .map(|(p, _)| p.iter().map(|&e| e as usize).sum::<usize>())
        .max()
        .unwrap_or(0);
    for axis in 0..3 {
        pows[axis][0][0] = 1.0;
        for e in 1..=degree {
            let (prev, cur) = pows[axis].split_at_mut(e);
            let prev = &prev[e - 1];
            let cur = &mut cur[0];
            for k in 0..e {
                cur[k] += prev[k] * start[axis];
                cur[k + 1] += prev[k] * step[axis];
            }
        }
    }
    let mut c = [0.0f64; MAX_DEGREE + 1];
    let mut xy = [0.0f64; MAX_DEGREE + 1];
    for &([i, j, k], coef) in terms {
        let (i, j, k) = (i as usize, j as usize, k as usize);
        xy.fill(0.0);
        for a in 0..=i {
            for b in 0..=j {
                xy[a + b] += pows[0][i][a] * pows[1][j][b];
            }
        }
        for ab in 0..=(i + j) {
            if xy[ab] == 0.0 {
                continue;
            }
            for g in 0..=k {
                c[ab + g] += coef * xy[ab] * pows[2][k][g];
            }
        }
    }
    let mut roots = [0.0f64; MAX_DEGREE + 1];
    let n = roots_in_unit(&c, degree, &mut roots);
    (n > 0).then(|| lo + roots[0] * len)
}

/// p(s) by Horner.
fn eval(c: &[f64], deg: usize, s: f64) -> f64 {
    c[..=deg].iter().rev().fold(0.0, |acc, &k| acc * s + k)
}

/// The roots in [0, 1] of the polynomial c[0] + c[1]·s + … + c[deg]·s^deg where it changes
/// sign (or is exactly zero), ascending, written to `out`; how many.
pub(super) fn roots_in_unit(c: &[f64], deg: usize, out: &mut [f64]) -> usize {
    let scale = c[..=deg].iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let mut deg = deg;
    while deg > 0 && c[deg].abs() <= 1e-14 * scale {
        deg -= 1;
    }
    if deg == 0 || scale == 0.0 {
        return 0;
    }
    if deg == 1 {
        let r = -c[0] / c[1];
        if (0.0..=1.0).contains(&r) {
            out[0] = r;
            return 1;
        }
        return 0;
    }
    // Critical points: the derivative's roots; p is monotonic between them.
    let mut dc = [0.0f64; MAX_DEGREE + 1];
    for k in 0..deg {
        dc[k] = (k + 1) as f64 * c[k + 1];
    }
    let mut crit = [0.0f64; MAX_DEGREE + 1];
    let nc = roots_in_unit(&dc, deg - 1, &mut crit);
    let mut n = 0;
    let mut a = 0.0;
    let mut fa = eval(c, deg, a);
    for k in 0..=nc {
        let b = if k < nc { crit[k] } else { 1.0 };
        let fb = eval(c, deg, b);
        if fa == 0.0 {
            if n == 0 || out[n - 1] != a {
                out[n] = a;
                n += 1;
            }
        } else if (fa < 0.0) != (fb < 0.0) && fb != 0.0 {
            out[n] = bisect(|s| eval(c, deg, s), a, b, fa);
            n += 1;
        }
        (a, fa) = (b, fb);
    }
    if fa == 0.0 && (n == 0 || out[n - 1] != a) {
        out[n] = a;
        n += 1;
    }
    n
}

/// A root of f in [a, b], where f(a) = fa and f(b) has the other sign, to f64 precision.
fn bisect(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64, mut fa: f64) -> f64 {
    for _ in 0..64 {
        let m = 0.5 * (a + b);
        if m <= a || m >= b {
            break;
        }
        let fm = f(m);
        if fm == 0.0 {
            return m;
        }
        if (fm < 0.0) == (fa < 0.0) {
            (a, fa) = (m, fm);
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn prim(surface: Surface, regions: Vec<Region>) -> ImplicitPrim {
        ImplicitPrim::new(surface, regions, DAffine3::IDENTITY, 0, false).unwrap()
    }

    fn cube(half: f64) -> Region {
        Region {
            shape: RegionShape::Cube,
            to_region: DAffine3::from_scale(DVec3::splat(1.0 / half)),
        }
    }

    /// A torus of radii R, r about the y axis as POV's quartic writes it:
    /// (x²+y²+z²+R²−r²)² − 4R²(x²+z²).
    fn torus(big: f64, small: f64) -> Surface {
        let k = big * big - small * small;
        let mut terms = Vec::new();
        // (x²+y²+z²)² expanded
        for (p, c) in [
            ([4, 0, 0], 1.0),
            ([0, 4, 0], 1.0),
            ([0, 0, 4], 1.0),
            ([2, 2, 0], 2.0),
            ([2, 0, 2], 2.0),
            ([0, 2, 2], 2.0),
        ] {
            terms.push((p, c));
        }
        terms.push(([2, 0, 0], 2.0 * k - 4.0 * big * big));
        terms.push(([0, 2, 0], 2.0 * k));
        terms.push(([0, 0, 2], 2.0 * k - 4.0 * big * big));
        terms.push(([0, 0, 0], k * k));
        Surface::Polynomial { terms }
    }

    #[test]
    fn quartic_torus_hits_where_the_torus_is() {
        let p = prim(torus(2.0, 0.5), vec![cube(3.0)]);
        // Down the y axis through the tube at x = 2: the tube's top at y = 0.5.
        let ray = Ray::new(Vec3::new(2.0, 5.0, 0.0), Vec3::new(0.0, -1.0, 0.0), 100.0);
        let t = p.intersect(&ray);
        assert!((t - 4.5).abs() < 1e-5, "t = {t}");
        let h = p.surface_hit(&ray, t);
        assert!((h.ng - Vec3::Y).length() < 1e-4, "normal {:?}", h.ng);
        // Through the hole: a miss.
        let ray = Ray::new(Vec3::new(0.0, 5.0, 0.0), Vec3::new(0.0, -1.0, 0.0), 100.0);
        assert_eq!(p.intersect(&ray), f32::INFINITY);
        // Along x through both sides of the ring: first the outer wall at x = 2.5.
        let ray = Ray::new(Vec3::new(-10.0, 0.0, 0.0), Vec3::X, 100.0);
        assert!((p.intersect(&ray) - 7.5).abs() < 1e-5);
        // From inside the tube: the inner wall at x = 1.5, 0.3 ahead.
        let ray = Ray::new(Vec3::new(1.8, 0.0, 0.0), Vec3::new(-1.0, 0.0, 0.0), 100.0);
        assert!((p.intersect(&ray) - 0.3).abs() < 1e-5);
    }

    #[test]
    fn clips_cut_the_surface() {
        // The unit sphere x²+y²+z²−1 clipped to z ≤ 0.5 by a half-space: a ray down the z
        // axis from above passes the cut-off cap and meets the inside of the far wall at
        // z = −1.
        let sphere = Surface::Polynomial {
            terms: vec![
                ([2, 0, 0], 1.0),
                ([0, 2, 0], 1.0),
                ([0, 0, 2], 1.0),
                ([0, 0, 0], -1.0),
            ],
        };
        let half = Region {
            shape: RegionShape::HalfSpace,
            to_region: DAffine3::from_translation(DVec3::new(0.0, 0.0, -0.5)),
        };
        let p = prim(sphere, vec![half, cube(2.0)]);
        let ray = Ray::new(Vec3::new(0.0, 0.0, 5.0), Vec3::new(0.0, 0.0, -1.0), 100.0);
        assert!((p.intersect(&ray) - 6.0).abs() < 1e-5);
        // Off the axis below the cut, the outside wall is there.
        let ray = Ray::new(Vec3::new(-5.0, 0.0, 0.0), Vec3::X, 100.0);
        assert!((p.intersect(&ray) - 4.0).abs() < 1e-5);
        // tmax short of the wall: no hit.
        let ray = Ray::new(Vec3::new(-5.0, 0.0, 0.0), Vec3::X, 3.9);
        assert_eq!(p.intersect(&ray), f32::INFINITY);
    }

    #[test]
    fn superellipsoid_round_and_boxy() {
        // e = n = 1 is the unit sphere.
        let p = prim(Surface::Superellipsoid { e: 1.0, n: 1.0 }, vec![]);
        let ray = Ray::new(Vec3::new(0.6, 0.0, -5.0), Vec3::Z, 100.0);
        let expect = 5.0 - (1.0f32 - 0.36).sqrt();
        assert!((p.intersect(&ray) - expect).abs() < 1e-5);
        // e = n = 0.1 is nearly the cube: a ray at x = 0.9 meets the face at z = −1 almost.
        let p = prim(Surface::Superellipsoid { e: 0.1, n: 0.1 }, vec![]);
        let t = p.intersect(&Ray::new(Vec3::new(0.9, 0.0, -5.0), Vec3::Z, 100.0));
        assert!((t - 4.0).abs() < 0.01, "t = {t}");
        // Beyond the cube: a miss.
        let t = p.intersect(&Ray::new(Vec3::new(1.1, 0.0, -5.0), Vec3::Z, 100.0));
        assert_eq!(t, f32::INFINITY);
    }

    #[test]
    fn unbounded_polynomial_is_an_error() {
        let plane = Surface::Polynomial {
            terms: vec![([0, 1, 0], 1.0)],
        };
        assert!(ImplicitPrim::new(plane, vec![], DAffine3::IDENTITY, 0, false).is_err());
    }

    #[test]
    fn roots_of_a_quartic_with_four_close_roots() {
        // (s − 0.1)(s − 0.11)(s − 0.5)(s − 0.9)
        let r = [0.1, 0.11, 0.5, 0.9];
        let mut c = [0.0f64; MAX_DEGREE + 1];
        c[0] = 1.0;
        for (k, root) in r.iter().enumerate() {
            for m in (0..=k + 1).rev() {
                c[m] = (if m > 0 { c[m - 1] } else { 0.0 }) - root * c[m];
            }
        }
        let mut out = [0.0; MAX_DEGREE + 1];
        assert_eq!(roots_in_unit(&c, 4, &mut out), 4);
        for (a, b) in out.iter().zip(r) {
            assert!((a - b).abs() < 1e-12, "{a} vs {b}");
        }
    }
}

#[cfg(test)]
mod agreement {
    use super::*;

    /// The first sign change of f along the ray by dense sampling (the slow truth).
    fn dense_first(p: &ImplicitPrim, ray: &Ray) -> f64 {
        let (o, d) = p.local_ray(ray);
        let n = 200_000;
        let tmax = 20.0;
        let f = |t: f64| p.surface.value(o + d * t);
        let mut fa = f(0.0);
        for k in 1..=n {
            let t = tmax * k as f64 / n as f64;
            let fb = f(t);
            if (fa < 0.0) != (fb < 0.0) {
                return t;
            }
            fa = fb;
        }
        f64::INFINITY
    }

    #[test]
    fn first_root_agrees_with_dense_sampling_on_a_piriform() {
        // 4x⁴ − 4x³ + y² + z² (POV-Ray's piriform), within a sphere of radius 2.
        let surface = Surface::Polynomial {
            terms: vec![
                ([4, 0, 0], 4.0),
                ([3, 0, 0], -4.0),
                ([0, 2, 0], 1.0),
                ([0, 0, 2], 1.0),
            ],
        };
        let region = Region {
            shape: RegionShape::Sphere,
            to_region: DAffine3::from_scale(DVec3::splat(0.5)),
        };
        let p = ImplicitPrim::new(surface, vec![region], DAffine3::IDENTITY, 0, false).unwrap();
        let mut rng = 12345u64;
        let mut next = || {
            rng = rng
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (rng >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut hits = 0;
        for _ in 0..400 {
            let o = Vec3::new(0.5, 0.0, -5.0);
            let target = Vec3::new(
                (next() * 1.4 - 0.2) as f32,
                (next() * 1.0 - 0.5) as f32,
                0.0,
            );
            let ray = Ray::new(o, (target - o).normalize(), 100.0);
            let t = p.intersect(&ray) as f64;
            let truth = dense_first(&p, &ray);
            if truth.is_finite() {
                hits += 1;
                // A shadow ray from the hit toward a light in front leaves the surface.
                let h = p.surface_hit(&ray, t as f32);
                let light = Vec3::new(0.0, 0.0, -10.0);
                if h.ng.dot(light - h.p) > 0.0 {
                    let s = h.spawn_ray_to(light);
                    let ts = p.intersect(&s);
                    let back = dense_first(&p, &s);
                    assert!(
                        (ts as f64 - back).abs() < 1e-3 || (ts.is_infinite() && back.is_infinite()),
                        "shadow ray from {:?}: {ts} vs {back}",
                        h.p
                    );
                }
                assert!(
                    (t - truth).abs() < 1e-3,
                    "ray to {target:?}: {t} vs {truth}"
                );
            } else {
                assert!(t.is_infinite(), "ray to {target:?}: {t}, none expected");
            }
        }
        assert!(hits > 50, "{hits}");
    }
}
