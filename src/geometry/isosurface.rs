//! POV-Ray's isosurface as a true ray intersection: the surface f(p) = threshold of any
//! function of the local point inside a container (a box or sphere region), inside where
//! f < threshold. The function is opaque here ([`ScalarField`], which the binder implements
//! for the IR's function trees), so roots are found as POV-Ray documents: along the ray in
//! steps no root can hide in while |∇f| ≤ `max_gradient` (a step of |f − threshold| /
//! max_gradient cannot cross the surface), then bisected to a tenth of `accuracy`. Unless
//! `open`, the container closes the solid: where f < threshold on its boundary the ray meets
//! the container's face, as in POV-Ray. Normals are f's gradient by central differences.

use super::implicit::{Region, RegionShape};
use glam::DVec3;
use std::sync::Arc;

/// A function of a point in the shape's local space.
pub trait ScalarField: Send + Sync + std::fmt::Debug {
    fn value(&self, p: DVec3) -> f64;
}

/// The fewest steps a segment is cut into at most: the smallest step is the accuracy, or
/// the segment over this many where a tiny accuracy would make that finer (a bound on the
/// work per ray; the crossing is still refined to the accuracy).
const MAX_STEPS: f64 = 4096.0;

#[derive(Clone, Debug)]
pub struct Isosurface {
    pub field: Arc<dyn ScalarField>,
    pub threshold: f64,
    pub max_gradient: f64,
    pub accuracy: f64,
    /// The container, whose faces close the solid where f < threshold; `None` when open.
    pub cap: Option<Region>,
}

impl Isosurface {
    /// f − threshold: negative inside.
    pub fn value(&self, p: DVec3) -> f64 {
        let v = self.field.value(p) - self.threshold;
        // A NaN (sqrt of a negative, 0/0) counts as outside, never as a crossing.
        if v.is_nan() { f64::INFINITY } else { v }
    }

    /// ∇f by central differences, at a step below the accuracy.
    pub fn gradient(&self, p: DVec3) -> DVec3 {
        let h = (self.accuracy * 0.1).clamp(1e-7, 1e-3);
        let d = |a: DVec3| (self.value(p + a * h) - self.value(p - a * h)) / (2.0 * h);
        DVec3::new(d(DVec3::X), d(DVec3::Y), d(DVec3::Z))
    }

    /// The first crossing of the solid's boundary along o + t·d in (tmin, hi], where
    /// [lo, hi] is the ray's interval inside every clip (lo ≥ tmin).
    pub fn first_root(&self, o: DVec3, d: DVec3, tmin: f64, lo: f64, hi: f64) -> Option<f64> {
        let dl = d.length();
        if !(dl > 0.0) {
            return None;
        }
        let f = |t: f64| self.value(o + d * t);
        let cap = self.cap.as_ref().and_then(|c| c.interval(o, d));
        // Entering through the container's face into the inside.
        let mut f0 = f(lo);
        if let Some((c0, _)) = cap {
            if c0 > tmin && (c0 - lo).abs() <= 1e-9 * (1.0 + lo.abs()) && f0 < 0.0 {
                return Some(lo);
            }
        }
        let min_step = (self.accuracy / dl).max((hi - lo) / MAX_STEPS);
        let tol = self.accuracy / dl * 0.1;
        let grad = self.max_gradient * dl;
        let mut t = lo;
        while t < hi {
            let step = if f0.is_finite() {
                (f0.abs() / grad).max(min_step)
            } else {
                min_step
            };
            let t1 = (t + step).min(hi);
            if t1 <= t {
                // Below the resolution of t: nothing more to step through.
                break;
            }
            let f1 = f(t1);
            if (f0 < 0.0) != (f1 < 0.0) {
                return Some(self.refine(&f, t, t1, f0, tol));
            }
            (t, f0) = (t1, f1);
        }
        // Leaving through the container's face from the inside.
        match cap {
            Some((_, c1))
                if f0 < 0.0 && (c1 - hi).abs() <= 1e-9 * (1.0 + hi.abs()) && hi > tmin =>
            {
                Some(hi)
            }
            _ => None,
        }
    }

    /// Bisection of [a, b] (f(a) = fa, f(b) of the other sign) to width `tol`.
    fn refine(
        &self,
        f: &impl Fn(f64) -> f64,
        mut a: f64,
        mut b: f64,
        mut fa: f64,
        tol: f64,
    ) -> f64 {
        for _ in 0..60 {
            if b - a <= tol {
                break;
            }
            let m = 0.5 * (a + b);
            let fm = f(m);
            if (fm < 0.0) == (fa < 0.0) {
                (a, fa) = (m, fm);
            } else {
                b = m;
            }
        }
        0.5 * (a + b)
    }

    /// The outward normal (local space, unnormalized) at the local point `p` of a hit at
    /// `t` along o + t·d: the container's face normal where the hit is on it, else ∇f.
    pub fn normal(&self, p: DVec3, o: DVec3, d: DVec3, t: f64) -> DVec3 {
        if let Some(c) = &self.cap {
            if let Some((c0, c1)) = c.interval(o, d) {
                let near = |a: f64| (a - t).abs() <= 1e-6 * (1.0 + t.abs());
                if (near(c0) || near(c1)) && self.value(p) < 0.0 {
                    return c.outward_normal(p);
                }
            }
        }
        self.gradient(p)
    }
}

impl Region {
    /// The outward normal of the region's boundary nearest the local point `p`.
    fn outward_normal(&self, p: DVec3) -> DVec3 {
        let q = self.to_region.transform_point3(p);
        let nq = match self.shape {
            RegionShape::Cube => {
                let a = q.abs();
                let k = if a.x >= a.y && a.x >= a.z {
                    0
                } else if a.y >= a.z {
                    1
                } else {
                    2
                };
                let mut n = DVec3::ZERO;
                n[k] = q[k].signum();
                n
            }
            RegionShape::Sphere => q,
            RegionShape::HalfSpace => DVec3::Z,
        };
        // Normals go through the transpose of the point's map.
        self.to_region.matrix3.transpose() * nq
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DAffine3;

    #[derive(Debug)]
    struct SphereField;
    impl ScalarField for SphereField {
        fn value(&self, p: DVec3) -> f64 {
            p.length() - 0.5
        }
    }

    fn cube() -> Region {
        Region {
            shape: RegionShape::Cube,
            to_region: DAffine3::IDENTITY,
        }
    }

    fn iso(threshold: f64, open: bool) -> Isosurface {
        Isosurface {
            field: Arc::new(SphereField),
            threshold,
            max_gradient: 1.1,
            accuracy: 1e-4,
            cap: (!open).then(cube),
        }
    }

    #[test]
    fn finds_the_sphere_and_its_far_side() {
        let s = iso(0.0, false);
        let (o, d) = (DVec3::new(0.0, 0.0, -3.0), DVec3::new(0.0, 0.0, 2.0));
        // The cube spans t in [1, 2]; the sphere of radius 0.5: t = 1.25 and 1.75.
        let t = s.first_root(o, d, 0.0, 1.0, 2.0).unwrap();
        assert!((t - 1.25).abs() < 1e-4, "{t}");
        let t2 = s.first_root(o, d, t + 1e-6, t + 1e-6, 2.0).unwrap();
        assert!((t2 - 1.75).abs() < 1e-4, "{t2}");
        let n = s.normal(o + d * t, o, d, t);
        assert!(n.normalize().dot(DVec3::NEG_Z) > 0.999);
    }

    #[test]
    fn the_container_closes_the_solid_unless_open() {
        // Threshold 1: the sphere of radius 1.5 sticks out of the unit cube.
        let closed = iso(1.0, false);
        let (o, d) = (DVec3::new(0.0, 0.0, -3.0), DVec3::Z);
        let t = closed.first_root(o, d, 0.0, 2.0, 4.0).unwrap();
        assert_eq!(t, 2.0);
        let n = closed.normal(o + d * t, o, d, t);
        assert_eq!(n, DVec3::NEG_Z);
        // Open: no surface inside the cube at all along this ray.
        assert_eq!(iso(1.0, true).first_root(o, d, 0.0, 2.0, 4.0), None);
    }
}
