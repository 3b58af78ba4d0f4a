//! POV-Ray's `julia_fractal`: a 3-D slice of a 4-D Julia set, z ↦ f(z) + c iterated in the
//! quaternions or the hypercomplex numbers, found along a ray as POV-Ray finds it (its
//! published algorithm; these are its numbers, the code is spektral's):
//!
//! - a point (x, y, z) of the fractal's space is the 4-D point (x, y, z, w) on the slice
//!   hyperplane n·q = d (n normalized, its fourth component not zero);
//! - the point is inside when none of z₀ … z_{N−1} leaves the exit sphere |z|² > E, with
//!   N = `max_iteration`; E = R² for the quaternions, R = min(1 + |c|, 2) (the radius of
//!   the set's bounding sphere), and E = 16 (R = 4) for the hypercomplex numbers;
//! - the ray is marched from where it enters the bounding sphere in steps of the distance
//!   estimate (POV-Ray's: for the quaternions ln|z_k|² / (p^{k+1} Π_{j<k}|z_j|) with p the
//!   power 2 or 3 and k where the orbit left; for the hypercomplex numbers |z_k|² over twice
//!   the rate at which |z_k|²/2 falls along the ray, when that lies within 1 to 30 minimum
//!   steps), never shorter than 1/`precision`; the first step across the set's boundary
//!   is bisected to 10⁻⁷. So a thin part smaller than the step can be stepped over, as in
//!   POV-Ray.
//! - POV-Ray's hypercomplex `cube` iterates z² + c, as its `sqr` (only its step estimate
//!   differs, by a factor 2^k in the gradient): so does spektral's, to draw the same set;
//! - the normal is the gradient of |z_N|² at the inside point (POV-Ray's, with w's
//!   dependence on x, y, z through the slice left out as POV-Ray leaves it).

use glam::{DAffine3, DMat3, DVec3};

/// A quaternion or hypercomplex number (1, i, j, k parts).
type Q = [f64; 4];

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Algebra {
    Quaternion,
    Hypercomplex,
}

/// The iterated function (with c added).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Power {
    Sqr,
    Cube,
}

/// The smallest fourth component of a normalized slice (POV-Ray's EPSILON).
pub const SLICE_EPSILON: f64 = 1e-10;

/// Where the bisection of a boundary crossing stops (POV-Ray's tolerance).
const TOLERANCE: f64 = 1e-7;

#[derive(Clone, Debug)]
pub struct Julia {
    c: Q,
    algebra: Algebra,
    power: Power,
    iterations: u32,
    /// The shortest march step, 1/precision.
    min_step: f64,
    slice: Q,
    slice_distance: f64,
    exit: f64,
    radius: f64,
    /// The shape's local space → the fractal's space.
    to_fractal: DAffine3,
    /// The transpose of to_fractal's linear part: a fractal-space gradient to local space.
    jt: DMat3,
}

/// The orbit of a point: inside, or where it left (k, |z_k|²) with Π_{j<k}|z_j|.
enum Orbit {
    Inside,
    Left { k: u32, norm: f64, product: f64 },
}

fn qdot(a: Q, b: Q) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]
}

/// The hypercomplex product (commutative: ij = k, i² = j² = −1, k² = 1).
fn hmul(a: Q, b: Q) -> Q {
    [
        a[0] * b[0] - a[1] * b[1] - a[2] * b[2] + a[3] * b[3],
        a[1] * b[0] + a[0] * b[1] - a[3] * b[2] - a[2] * b[3],
        a[2] * b[0] - a[3] * b[1] + a[0] * b[2] - a[1] * b[3],
        a[3] * b[0] + a[2] * b[1] + a[1] * b[2] + a[0] * b[3],
    ]
}

/// The radius of the set's bounding sphere about the fractal's origin (POV-Ray's).
pub fn bounding_radius(hypercomplex: bool, c: [f64; 4]) -> f64 {
    if hypercomplex {
        4.0
    } else {
        (1.0 + qdot(c, c).sqrt() + TOLERANCE).min(2.0)
    }
}

impl Julia {
    /// `c` the Julia parameter, `slice` (normalized here) and `slice_distance` the
    /// hyperplane, `precision` POV-Ray's (below 1 is taken as 1, as POV-Ray does). A slice
    /// POV-Ray refuses (zero, or zero in its fourth component; the reader refuses it too)
    /// is taken as <0, 0, 0, 1>.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        c: Q,
        algebra: Algebra,
        power: Power,
        iterations: u32,
        precision: f64,
        slice: Q,
        slice_distance: f64,
        to_fractal: DAffine3,
    ) -> Julia {
        let len = qdot(slice, slice).sqrt();
        let slice = match slice.map(|v| v / len) {
            s if len.is_finite() && s[3].abs() >= SLICE_EPSILON => s,
            _ => [0.0, 0.0, 0.0, 1.0],
        };
        let radius = bounding_radius(algebra == Algebra::Hypercomplex, c);
        let exit = match algebra {
            Algebra::Quaternion => radius * radius + TOLERANCE,
            Algebra::Hypercomplex => 16.0,
        };
        Julia {
            c,
            algebra,
            power,
            iterations: iterations.max(1),
            min_step: 1.0 / precision.max(1.0),
            slice,
            slice_distance,
            exit,
            radius,
            to_fractal,
            jt: DMat3::from(to_fractal.matrix3).transpose(),
        }
    }

    /// The bounding sphere: its radius in the fractal's space (centred on the origin) and
    /// the map into that space.
    pub fn bounding_sphere(&self) -> (f64, DAffine3) {
        (self.radius, self.to_fractal)
    }

    /// The local box of the bounding sphere.
    pub fn local_bounds(&self) -> (DVec3, DVec3) {
        let back = self.to_fractal.inverse();
        let r = self.radius;
        let (mut lo, mut hi) = (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY));
        for k in 0..8 {
            let c = DVec3::new(
                if k & 1 == 0 { -r } else { r },
                if k & 2 == 0 { -r } else { r },
                if k & 4 == 0 { -r } else { r },
            );
            let p = back.transform_point3(c);
            lo = lo.min(p);
            hi = hi.max(p);
        }
        (lo, hi)
    }

    fn point4(&self, p: DVec3) -> Q {
        let s = self.slice;
        let w = (self.slice_distance - s[0] * p.x - s[1] * p.y - s[2] * p.z) / s[3];
        [p.x, p.y, p.z, w]
    }

    /// f(z) without c.
    fn power_of(&self, z: Q) -> Q {
        match (self.algebra, self.power) {
            (Algebra::Quaternion, Power::Sqr) => {
                let x2 = 2.0 * z[0];
                [
                    z[0] * z[0] - (z[1] * z[1] + z[2] * z[2] + z[3] * z[3]),
                    x2 * z[1],
                    x2 * z[2],
                    x2 * z[3],
                ]
            }
            (Algebra::Quaternion, Power::Cube) => {
                // q³ = (x(x² − 3|v|²), v(3x² − |v|²)).
                let v2 = z[1] * z[1] + z[2] * z[2] + z[3] * z[3];
                let x2 = z[0] * z[0];
                let s = 3.0 * x2 - v2;
                [z[0] * (x2 - 3.0 * v2), z[1] * s, z[2] * s, z[3] * s]
            }
            // POV-Ray's hypercomplex `cube` iterates z² + c as its `sqr` does.
            (Algebra::Hypercomplex, _) => hmul(z, z),
        }
    }

    /// The derivative of f at z along dz.
    fn derivative(&self, z: Q, dz: Q) -> Q {
        match (self.algebra, self.power) {
            (Algebra::Quaternion, Power::Sqr) => {
                // d(q²) = q·dq + dq·q = 2(x·dx − v·dv, x·dv + dx·v).
                let vdv = z[1] * dz[1] + z[2] * dz[2] + z[3] * dz[3];
                [
                    2.0 * (z[0] * dz[0] - vdv),
                    2.0 * (z[0] * dz[1] + dz[0] * z[1]),
                    2.0 * (z[0] * dz[2] + dz[0] * z[2]),
                    2.0 * (z[0] * dz[3] + dz[0] * z[3]),
                ]
            }
            (Algebra::Quaternion, Power::Cube) => {
                let (x, v2) = (z[0], z[1] * z[1] + z[2] * z[2] + z[3] * z[3]);
                let vdv = z[1] * dz[1] + z[2] * dz[2] + z[3] * dz[3];
                let s = 3.0 * x * x - v2;
                let ds = 6.0 * x * dz[0] - 2.0 * vdv;
                [
                    3.0 * dz[0] * (x * x - v2) - 6.0 * x * vdv,
                    dz[1] * s + z[1] * ds,
                    dz[2] * s + z[2] * ds,
                    dz[3] * s + z[3] * ds,
                ]
            }
            (Algebra::Hypercomplex, _) => hmul(z, dz).map(|v| 2.0 * v),
        }
    }

    fn step(&self, z: Q) -> Q {
        let f = self.power_of(z);
        [0, 1, 2, 3].map(|k| f[k] + self.c[k])
    }

    fn orbit(&self, p: DVec3) -> Orbit {
        let mut z = self.point4(p);
        let mut product = 1.0;
        for k in 0..self.iterations {
            let norm = qdot(z, z);
            if norm > self.exit {
                return Orbit::Left { k, norm, product };
            }
            product *= norm.sqrt();
            z = self.step(z);
        }
        Orbit::Inside
    }

    fn inside_fractal(&self, p: DVec3) -> bool {
        matches!(self.orbit(p), Orbit::Inside)
    }

    /// The gradient of |z_k|² / 2 in the fractal's space with k = `upto` (or where the
    /// orbit leaves, if sooner), w's slice dependence left out; with `direction_only` its
    /// length is not kept (so that deep orbits cannot overflow it).
    fn gradient_at(&self, p: DVec3, upto: u32, direction_only: bool) -> DVec3 {
        let mut z = self.point4(p);
        let mut t = [
            [1.0, 0.0, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
        ];
        for _ in 0..upto {
            if qdot(z, z) > self.exit {
                break;
            }
            for tk in &mut t {
                *tk = self.derivative(z, *tk);
            }
            // Only the direction counts: keep the tangents' common scale near 1 (deep
            // orbits would overflow it).
            let m = t.iter().map(|tk| qdot(*tk, *tk)).fold(0.0, f64::max).sqrt();
            if direction_only && m > 0.0 && m.is_finite() {
                for tk in &mut t {
                    *tk = tk.map(|v| v / m);
                }
            }
            z = self.step(z);
        }
        DVec3::new(qdot(t[0], z), qdot(t[1], z), qdot(t[2], z))
    }

    /// POV-Ray's distance estimate at p (in the fractal's space) for a march along the
    /// unit direction `dir`: whether p is inside, and the step to take.
    fn estimate(&self, p: DVec3, dir: DVec3) -> (bool, f64) {
        let Orbit::Left { k, norm, product } = self.orbit(p) else {
            return (true, self.min_step);
        };
        let d = match self.algebra {
            Algebra::Quaternion => {
                let base: f64 = match self.power {
                    Power::Sqr => 2.0,
                    Power::Cube => 3.0,
                };
                norm.ln() / (base.powi(k as i32 + 1) * product)
            }
            Algebra::Hypercomplex => {
                // |z_k|² over twice the rate at which |z_k|²/2 falls along the ray, when
                // that is between 1 and 30 minimum steps; else the minimum step.
                let mut rate = self.gradient_at(p, k, false).dot(dir);
                if self.power == Power::Cube {
                    // POV-Ray's `cube` leaves the factor 2^k out of this gradient.
                    rate /= 2f64.powi(k.max(1) as i32);
                }
                let fall = -2.0 * rate;
                if rate < -1e-8 && norm > self.min_step * fall && norm < 30.0 * self.min_step * fall
                {
                    norm / fall
                } else {
                    self.min_step
                }
            }
        };
        (false, if d.is_nan() { self.min_step } else { d })
    }

    /// −1 inside, 1 outside (at a local point).
    pub fn value(&self, p: DVec3) -> f64 {
        if self.inside_fractal(self.to_fractal.transform_point3(p)) {
            -1.0
        } else {
            1.0
        }
    }

    /// The outward normal direction at a local point on (or just inside) the surface.
    pub fn normal(&self, p: DVec3) -> DVec3 {
        let g = self.gradient_at(self.to_fractal.transform_point3(p), self.iterations, true);
        // |z_N|² grows outward: its gradient points out of the set.
        self.jt * g
    }

    /// The normal where the local ray o + t·d hit: at the inside point the march found
    /// (t, rounded to f32 by the caller, may have put the point a hair outside, where the
    /// orbit leaves early and its gradient is another level set's), as POV-Ray takes it.
    pub fn hit_normal(&self, o: DVec3, d: DVec3, t: f64) -> DVec3 {
        let p = o + d * t;
        let inside = |q: DVec3| self.inside_fractal(self.to_fractal.transform_point3(q));
        let len = self.to_fractal.transform_vector3(d).length();
        if inside(p) || !(len > 0.0 && len.is_finite()) {
            return self.normal(p);
        }
        // The nearest inside point along the ray, either way (an entry's is ahead, an
        // exit's behind).
        let mut step = TOLERANCE / len;
        for _ in 0..24 {
            for q in [p + d * step, p - d * step] {
                if inside(q) {
                    return self.normal(q);
                }
            }
            step *= 2.0;
        }
        self.normal(p)
    }

    /// The first crossing of the set's boundary by the local ray o + t·d with t in
    /// [lo, hi] (the bounding sphere's part of the ray), marched and bisected as POV-Ray does.
    pub fn first_root(&self, o: DVec3, d: DVec3, lo: f64, hi: f64) -> Option<f64> {
        let of = self.to_fractal.transform_point3(o);
        let df = self.to_fractal.transform_vector3(d);
        let len = df.length();
        if !(len > 0.0) || !len.is_finite() {
            return None;
        }
        let dir = df / len;
        let at = |depth: f64| of + dir * depth;
        let mut depth = (lo * len).max(TOLERANCE);
        let depth_max = hi * len;
        if !(depth_max > TOLERANCE) {
            return None;
        }
        let (mut inside, mut dist) = self.estimate(at(depth), dir);
        if inside {
            // Starting inside: a step past the start, as POV-Ray steps.
            depth += 2.0 * TOLERANCE;
            if depth > depth_max {
                return None;
            }
            (inside, dist) = self.estimate(at(depth), dir);
        }
        // March until the state changes between depth and depth + dist.
        loop {
            dist = dist.max(self.min_step);
            if depth + dist > depth_max {
                return None;
            }
            let (next_inside, next_dist) = self.estimate(at(depth + dist), dir);
            if next_inside != inside {
                break;
            }
            depth += dist;
            dist = next_dist;
        }
        // Bisect: depth stays on the starting side.
        while dist > TOLERANCE {
            dist *= 0.5;
            if self.inside_fractal(at(depth + dist)) == inside {
                depth += dist;
            }
        }
        // The hit is the point on the inside of the boundary.
        if !inside {
            depth += dist;
        }
        (depth <= depth_max).then_some(depth / len)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn julia(c: Q, algebra: Algebra, power: Power, n: u32) -> Julia {
        Julia::new(
            c,
            algebra,
            power,
            n,
            100.0,
            [0.0, 0.0, 0.0, 1.0],
            0.0,
            DAffine3::IDENTITY,
        )
    }

    #[test]
    fn c_zero_squares_to_the_unit_ball() {
        // z ↦ z²: the orbit stays bounded exactly where |z| ≤ 1 (within the tolerance).
        let j = julia([0.0; 4], Algebra::Quaternion, Power::Sqr, 8);
        assert!(j.inside_fractal(DVec3::new(0.0, 0.99, 0.0)));
        assert!(!j.inside_fractal(DVec3::new(0.0, 0.0, 1.01)));
        let t = j
            .first_root(DVec3::new(0.0, 0.0, -3.0), DVec3::Z, 0.0, 6.0)
            .unwrap();
        assert!((t - 2.0).abs() < 0.02, "{t}");
        let n = j.normal(DVec3::new(0.0, 0.0, -1.0 + 1e-4)).normalize();
        assert!((n - DVec3::NEG_Z).length() < 1e-6, "{n}");
        // The hypercomplex square of a real number is real too: the same ball along x.
        let h = julia([0.0; 4], Algebra::Hypercomplex, Power::Sqr, 8);
        let t = h
            .first_root(DVec3::new(-3.0, 0.0, 0.0), DVec3::X, 0.0, 6.0)
            .unwrap();
        assert!((t - 2.0).abs() < 0.02, "{t}");
    }

    #[test]
    fn the_closed_forms_are_the_algebras_products() {
        let z = [0.3, -0.7, 0.2, 0.5];
        let dz = [0.1, 0.4, -0.3, 0.2];
        // Quaternion product, written out.
        let qmul = |a: Q, b: Q| -> Q {
            [
                a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
                a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
                a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
                a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0],
            ]
        };
        let close = |a: Q, b: Q| (0..4).all(|k| (a[k] - b[k]).abs() < 1e-12);
        for (algebra, power) in [
            (Algebra::Quaternion, Power::Sqr),
            (Algebra::Quaternion, Power::Cube),
            (Algebra::Hypercomplex, Power::Sqr),
            (Algebra::Hypercomplex, Power::Cube),
        ] {
            let j = julia([0.0; 4], algebra, power, 5);
            let mul = match algebra {
                Algebra::Quaternion => qmul,
                Algebra::Hypercomplex => hmul,
            };
            let want = match (algebra, power) {
                (Algebra::Quaternion, Power::Cube) => mul(mul(z, z), z),
                _ => mul(z, z),
            };
            assert!(close(j.power_of(z), want), "{algebra:?} {power:?}");
            // The derivative against a central difference.
            let h = 1e-6;
            let plus = j.power_of([0, 1, 2, 3].map(|k| z[k] + h * dz[k]));
            let minus = j.power_of([0, 1, 2, 3].map(|k| z[k] - h * dz[k]));
            let fd = [0, 1, 2, 3].map(|k| (plus[k] - minus[k]) / (2.0 * h));
            let d = j.derivative(z, dz);
            assert!(
                (0..4).all(|k| (d[k] - fd[k]).abs() < 1e-7),
                "{algebra:?} {power:?}: {d:?} {fd:?}"
            );
        }
    }

    #[test]
    fn a_thin_step_finds_what_the_inside_test_finds() {
        // Along many rays, the hit point is inside and a point just before it outside.
        let j = julia(
            [-0.083, 0.0, -0.83, -0.025],
            Algebra::Quaternion,
            Power::Sqr,
            8,
        );
        let mut hits = 0;
        for k in 0..200 {
            let a = k as f64 * 0.1;
            let o = DVec3::new(3.0 * a.cos(), 0.3 * (a * 1.7).sin(), 3.0 * a.sin());
            let d = (-o + DVec3::new(0.1 * (a * 3.1).cos(), 0.0, 0.1)).normalize();
            let (r, _) = j.bounding_sphere();
            let b = o.dot(d);
            let disc = b * b - (o.length_squared() - r * r);
            if disc < 0.0 {
                continue;
            }
            let (lo, hi) = (-b - disc.sqrt(), -b + disc.sqrt());
            if let Some(t) = j.first_root(o, d, lo, hi) {
                hits += 1;
                assert!(j.inside_fractal(o + d * t));
                assert!(!j.inside_fractal(o + d * (t - 3e-7)));
            }
        }
        assert!(hits > 100, "{hits}");
    }
}
