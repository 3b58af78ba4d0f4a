//! The primitives shapes are made of: mesh triangles (by reference into the scene's
//! [`Meshes`]), and "patches" — a unit square, unit disk or unit sphere under an affine map.
//! Patches are intersected in their local space, so any affine `to_world` (including
//! non-uniform scale) is exact.

use super::csg::CsgPiece;
use super::curve::CurvePiece;
use super::implicit::ImplicitPrim;
use super::meshes::{Meshes, TriangleRef};
use super::sdfgrid::SdfVoxel;
use super::{AreaSample, Frame, Ray, SurfaceHit};
use crate::sample::{
    square_to_uniform_disk_concentric, square_to_uniform_sphere, square_to_uniform_triangle,
};
use glam::{Affine3A, Mat3, Vec2, Vec3, Vec3A};
use std::f32::consts::PI;

/// 24 bytes: a million-triangle mesh pays for its triangles' references only.
#[derive(Clone, Debug)]
pub enum Primitive {
    /// A triangle of one of the scene's [`Meshes`].
    Triangle(TriangleRef),
    /// Boxed: a patch (two affine maps) is many triangle references' size, and a
    /// million-triangle mesh should not pay for the few patches a scene has.
    Patch(Box<AffinePatch>),
    /// One voxel of an `sdfgrid` that holds surface (src/geometry/sdfgrid.rs); boxed for
    /// the same reason.
    SdfVoxel(Box<SdfVoxel>),
    /// A segment (or a piece of one) of a `linearcurve` or `bsplinecurve`
    /// (src/geometry/curve.rs).
    Curve(CurvePiece),
    /// An implicit surface, whole (src/geometry/implicit.rs).
    Implicit(Box<ImplicitPrim>),
    /// A surface kept where it bounds a CSG region (src/geometry/csg.rs).
    Csg(Box<CsgPiece>),
}

/// A triangle with its own corners, normals and uvs: what a [`TriangleRef`] resolves to
/// where a hit or an area sample needs all of it.
#[derive(Clone, Debug)]
pub struct Triangle {
    pub p: [Vec3; 3],
    /// Per-vertex shading normals (world space, unit), if the mesh has them.
    pub n: Option<[Vec3; 3]>,
    pub uv: [Vec2; 3],
    pub shape: u32,
    /// -1 when the shape's normals are flipped.
    pub orientation: f32,
    /// Index of this triangle in its mesh (for mesh attributes).
    pub face: u32,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PatchKind {
    /// [-1,1]² at z = 0
    Rectangle,
    /// unit disk at z = 0
    Disk,
    /// unit sphere
    Sphere,
    /// unit sphere met from outside only (a ray starting inside passes through), as
    /// Mitsuba's `ellipsoids` culls back faces; an ellipsoid by its affine map
    Ellipsoid,
    /// Mitsuba's cylinder: the open tube x² + y² = 1, 0 ≤ z ≤ 1 (no caps)
    Cylinder,
}

#[derive(Clone, Debug)]
pub struct AffinePatch {
    pub kind: PatchKind,
    pub to_world: Affine3A,
    pub to_local: Affine3A,
    /// Inverse transpose of the linear part: maps local normals to world normals.
    pub normal_matrix: Mat3,
    pub shape: u32,
    pub orientation: f32,
    /// Surface area in world space.
    pub area: f32,
    /// A rectangle's normal, ∂p/∂u, ∂p/∂v and frame: the same at every hit, so made once
    /// (by the expressions a hit would use, so the same bits).
    pub flat: Option<FlatFrame>,
}

/// What every hit of a rectangle shares.
#[derive(Clone, Copy, Debug)]
pub struct FlatFrame {
    pub ng: Vec3,
    pub dp_du: Vec3,
    pub dp_dv: Vec3,
    pub frame: Frame,
}

impl AffinePatch {
    pub fn new(kind: PatchKind, to_world: Affine3A, shape: u32, flip: bool) -> Self {
        let to_local = to_world.inverse();
        let lin = Mat3::from(to_world.matrix3);
        let normal_matrix = lin.inverse().transpose();
        let area = match kind {
            PatchKind::Rectangle => 4.0 * lin.x_axis.cross(lin.y_axis).length(),
            PatchKind::Disk => PI * lin.x_axis.cross(lin.y_axis).length(),
            // Exact for uniform scale (the supported case); Mitsuba only warns otherwise.
            // (for an ellipsoid, that of the sphere of the same volume: an ellipsoid
            // carries no emitter, so its area is never sampled)
            PatchKind::Sphere | PatchKind::Ellipsoid => {
                let r = (lin.determinant().abs()).cbrt();
                4.0 * PI * r * r
            }
            // 2π·r·h: exact for a round cross-section (Mitsuba's case), the mean radius
            // otherwise.
            PatchKind::Cylinder => {
                let base = lin.x_axis.cross(lin.y_axis);
                let r = base.length().sqrt();
                let h = lin.z_axis.dot(base.normalize()).abs();
                2.0 * PI * r * h
            }
        };
        let orientation = if flip { -1.0 } else { 1.0 };
        let flat = (kind == PatchKind::Rectangle).then(|| {
            let ng = (normal_matrix * Vec3::Z).normalize() * orientation;
            let dp_du = Vec3::from(to_world.transform_vector3a(Vec3A::new(2.0, 0.0, 0.0)));
            FlatFrame {
                ng,
                dp_du,
                dp_dv: Vec3::from(to_world.transform_vector3a(Vec3A::new(0.0, 2.0, 0.0))),
                frame: Frame::from_normal_tangent(ng, dp_du),
            }
        });
        AffinePatch {
            kind,
            to_world,
            to_local,
            normal_matrix,
            shape,
            orientation,
            area,
            flat,
        }
    }

    fn local_ray(&self, ray: &Ray) -> (Vec3, Vec3) {
        let o = Vec3::from(self.to_local.transform_point3a(Vec3A::from(ray.o)));
        let d = Vec3::from(self.to_local.transform_vector3a(Vec3A::from(ray.d)));
        (o, d)
    }

    /// Distance along the ray to the first hit in (0, tmax), or infinity. Always inlined:
    /// the BVH's leaves test it without a call (and the x86-64-v3 copy with its instructions).
    #[inline(always)]
    pub fn intersect(&self, ray: &Ray) -> f32 {
        let (o, d) = self.local_ray(ray);
        match self.kind {
            PatchKind::Rectangle | PatchKind::Disk => {
                if d.z == 0.0 {
                    return f32::INFINITY;
                }
                let t = -o.z / d.z;
                if !(t > 0.0 && t < ray.tmax) {
                    return f32::INFINITY;
                }
                let x = o.x + t * d.x;
                let y = o.y + t * d.y;
                let inside = match self.kind {
                    PatchKind::Rectangle => x.abs() <= 1.0 && y.abs() <= 1.0,
                    _ => x * x + y * y <= 1.0,
                };
                if inside { t } else { f32::INFINITY }
            }
            PatchKind::Sphere | PatchKind::Ellipsoid => {
                // Solve in f64: the quadratic loses half its digits near grazing hits.
                let (o, d) = (o.as_dvec3(), d.as_dvec3());
                let Some((t0, t1)) =
                    quadratic_roots(d.length_squared(), 2.0 * o.dot(d), o.length_squared() - 1.0)
                else {
                    return f32::INFINITY;
                };
                let tmax = ray.tmax as f64;
                let t = if t0 > 0.0 && t0 < tmax {
                    t0
                } else if self.kind == PatchKind::Ellipsoid {
                    return f32::INFINITY;
                } else if t1 > 0.0 && t1 < tmax {
                    t1
                } else {
                    return f32::INFINITY;
                };
                t as f32
            }
            PatchKind::Cylinder => {
                let (o, d) = (o.as_dvec3(), d.as_dvec3());
                let a = d.x * d.x + d.y * d.y;
                if a == 0.0 {
                    return f32::INFINITY;
                }
                let b = 2.0 * (o.x * d.x + o.y * d.y);
                let c = o.x * o.x + o.y * o.y - 1.0;
                let Some((t0, t1)) = quadratic_roots(a, b, c) else {
                    return f32::INFINITY;
                };
                let tmax = ray.tmax as f64;
                for t in [t0, t1] {
                    let z = o.z + t * d.z;
                    if t > 0.0 && t < tmax && (0.0..=1.0).contains(&z) {
                        return t as f32;
                    }
                }
                f32::INFINITY
            }
        }
    }

    pub fn surface_hit(&self, ray: &Ray, t: f32) -> SurfaceHit {
        let (o, d) = self.local_ray(ray);
        let mut pl = o + t * d;
        if let Some(f) = &self.flat {
            return SurfaceHit {
                t,
                p: Vec3::from(self.to_world.transform_point3a(Vec3A::from(pl))),
                ng: f.ng,
                frame: f.frame,
                uv: Vec2::new(0.5 * (pl.x + 1.0), 0.5 * (pl.y + 1.0)),
                dp_du: f.dp_du,
                dp_dv: f.dp_dv,
                shape: self.shape,
                face: 0,
                bary: Vec2::ZERO,
            };
        }
        // Local ∂p/∂u, ∂p/∂v as Mitsuba's rectangle, disk and sphere define them.
        let (nl, uv, du, dv) = match self.kind {
            PatchKind::Rectangle => (
                Vec3::Z,
                Vec2::new(0.5 * (pl.x + 1.0), 0.5 * (pl.y + 1.0)),
                Vec3::new(2.0, 0.0, 0.0),
                Vec3::new(0.0, 2.0, 0.0),
            ),
            PatchKind::Disk => {
                let r = pl.truncate().length();
                let phi = pl.y.atan2(pl.x);
                let (sin_phi, cos_phi) = if r > 0.0 {
                    (pl.y / r, pl.x / r)
                } else {
                    (0.0, 1.0)
                };
                (
                    Vec3::Z,
                    Vec2::new(
                        r,
                        (if phi < 0.0 { phi + 2.0 * PI } else { phi }) / (2.0 * PI),
                    ),
                    Vec3::new(cos_phi, sin_phi, 0.0),
                    Vec3::new(-pl.y, pl.x, 0.0) * (2.0 * PI),
                )
            }
            PatchKind::Sphere | PatchKind::Ellipsoid => {
                pl = pl.normalize(); // reproject onto the surface: removes the hit's error
                let phi = pl.y.atan2(pl.x);
                let uv = Vec2::new(
                    (if phi < 0.0 { phi + 2.0 * PI } else { phi }) / (2.0 * PI),
                    pl.z.clamp(-1.0, 1.0).acos() / PI,
                );
                let sin_theta = pl.truncate().length();
                let (sin_phi, cos_phi) = if sin_theta > 0.0 {
                    (pl.y / sin_theta, pl.x / sin_theta)
                } else {
                    (0.0, 1.0)
                };
                let du = Vec3::new(-pl.y, pl.x, 0.0) * (2.0 * PI);
                let dv = Vec3::new(pl.z * cos_phi, pl.z * sin_phi, -sin_theta) * PI;
                (pl, uv, du, dv)
            }
            PatchKind::Cylinder => {
                // Reproject onto the tube, as for the sphere.
                let r = pl.truncate().length();
                if r > 0.0 {
                    pl.x /= r;
                    pl.y /= r;
                }
                let phi = pl.y.atan2(pl.x);
                let uv = Vec2::new(
                    (if phi < 0.0 { phi + 2.0 * PI } else { phi }) / (2.0 * PI),
                    pl.z,
                );
                // Mitsuba's cylinder: u = φ/2π, v = z.
                let du = Vec3::new(-pl.y, pl.x, 0.0) * (2.0 * PI);
                (Vec3::new(pl.x, pl.y, 0.0), uv, du, Vec3::Z)
            }
        };
        let p = Vec3::from(self.to_world.transform_point3a(Vec3A::from(pl)));
        let ng = (self.normal_matrix * nl).normalize() * self.orientation;
        let dp_du = Vec3::from(self.to_world.transform_vector3a(Vec3A::from(du)));
        let dp_dv = Vec3::from(self.to_world.transform_vector3a(Vec3A::from(dv)));
        SurfaceHit {
            t,
            p,
            ng,
            frame: Frame::from_normal_tangent(ng, dp_du),
            uv,
            dp_du,
            dp_dv,
            shape: self.shape,
            face: 0,
            bary: Vec2::ZERO,
        }
    }

    /// A point drawn uniformly by area (exact for any affine map of square and disk, and
    /// for spheres under uniform scale).
    pub fn sample_area(&self, u: Vec2) -> AreaSample {
        let (pl, nl) = match self.kind {
            PatchKind::Rectangle => (Vec3::new(2.0 * u.x - 1.0, 2.0 * u.y - 1.0, 0.0), Vec3::Z),
            PatchKind::Disk => {
                let d = square_to_uniform_disk_concentric(u);
                (d.extend(0.0), Vec3::Z)
            }
            PatchKind::Sphere | PatchKind::Ellipsoid => {
                let s = square_to_uniform_sphere(u);
                (s, s)
            }
            PatchKind::Cylinder => {
                let (sin, cos) = (2.0 * PI * u.y).sin_cos();
                (Vec3::new(cos, sin, u.x), Vec3::new(cos, sin, 0.0))
            }
        };
        let p = Vec3::from(self.to_world.transform_point3a(Vec3A::from(pl)));
        let n = match &self.flat {
            Some(f) => f.ng,
            None => (self.normal_matrix * nl).normalize() * self.orientation,
        };
        AreaSample {
            p,
            n,
            pdf_area: 1.0 / self.area,
            uv: self.local_uv(pl),
            face: 0,
            bary: Vec2::ZERO,
        }
    }

    /// Mitsuba's uv of a local point on the patch (as `surface_hit` computes it).
    fn local_uv(&self, pl: Vec3) -> Vec2 {
        let turn = |phi: f32| (if phi < 0.0 { phi + 2.0 * PI } else { phi }) / (2.0 * PI);
        match self.kind {
            PatchKind::Rectangle => Vec2::new(0.5 * (pl.x + 1.0), 0.5 * (pl.y + 1.0)),
            PatchKind::Disk => Vec2::new(pl.truncate().length(), turn(pl.y.atan2(pl.x))),
            PatchKind::Sphere | PatchKind::Ellipsoid => {
                Vec2::new(turn(pl.y.atan2(pl.x)), pl.z.clamp(-1.0, 1.0).acos() / PI)
            }
            PatchKind::Cylinder => Vec2::new(turn(pl.y.atan2(pl.x)), pl.z),
        }
    }

    pub fn world_bounds(&self) -> (Vec3, Vec3) {
        let corners: Vec<Vec3> = match self.kind {
            PatchKind::Rectangle | PatchKind::Disk => {
                vec![
                    Vec3::new(-1.0, -1.0, 0.0),
                    Vec3::new(1.0, -1.0, 0.0),
                    Vec3::new(-1.0, 1.0, 0.0),
                    Vec3::new(1.0, 1.0, 0.0),
                ]
            }
            PatchKind::Sphere | PatchKind::Ellipsoid | PatchKind::Cylinder => (0..8)
                .map(|i| {
                    let z_lo = if self.kind == PatchKind::Cylinder {
                        0.0
                    } else {
                        -1.0
                    };
                    Vec3::new(
                        if i & 1 == 0 { -1.0 } else { 1.0 },
                        if i & 2 == 0 { -1.0 } else { 1.0 },
                        if i & 4 == 0 { z_lo } else { 1.0 },
                    )
                })
                .collect(),
        };
        bounds_of(
            corners
                .iter()
                .map(|&c| Vec3::from(self.to_world.transform_point3a(Vec3A::from(c)))),
        )
    }
}

/// A triangle's area from its corners.
pub(crate) fn triangle_area(p: &[Vec3; 3]) -> f32 {
    0.5 * (p[1] - p[0]).cross(p[2] - p[0]).length()
}

/// Möller–Trumbore; returns (t, b1, b2) for a hit in (0, tmax). Always inlined: the BVH's
/// x86-64-v3 traversal then runs it with its instructions too.
#[inline(always)]
pub(crate) fn intersect_triangle(p: &[Vec3; 3], ray: &Ray) -> Option<(f32, f32, f32)> {
    intersect_triangle_within(p, ray.o, ray.d, ray.tmax)
}

/// [`intersect_triangle`] for the ray from `o` along `d` up to `tmax`.
#[inline(always)]
pub(crate) fn intersect_triangle_within(
    p: &[Vec3; 3],
    o: Vec3,
    d: Vec3,
    tmax: f32,
) -> Option<(f32, f32, f32)> {
    let ray = Ray { o, d, tmax };
    let e1 = p[1] - p[0];
    let e2 = p[2] - p[0];
    let pv = ray.d.cross(e2);
    let det = e1.dot(pv);
    if det == 0.0 || !det.is_finite() {
        return None;
    }
    let inv = 1.0 / det;
    let tv = ray.o - p[0];
    let b1 = tv.dot(pv) * inv;
    if !(0.0..=1.0).contains(&b1) {
        return None;
    }
    let qv = tv.cross(e1);
    let b2 = ray.d.dot(qv) * inv;
    if b2 < 0.0 || b1 + b2 > 1.0 {
        return None;
    }
    let t = e2.dot(qv) * inv;
    if t > 0.0 && t < ray.tmax {
        Some((t, b1, b2))
    } else {
        None
    }
}

impl Triangle {
    pub fn area(&self) -> f32 {
        triangle_area(&self.p)
    }

    /// Möller–Trumbore ([`intersect_triangle`]): (t, b1, b2) for a hit in (0, tmax).
    #[inline(always)]
    pub fn intersect_bary(&self, ray: &Ray) -> Option<(f32, f32, f32)> {
        intersect_triangle(&self.p, ray)
    }

    pub fn surface_hit(&self, ray: &Ray, t: f32, b1: f32, b2: f32) -> SurfaceHit {
        let b0 = 1.0 - b1 - b2;
        // From the ray, not the barycentrics: its error is that of |o| + t, whatever the
        // triangle's size (a 1e4-unit triangle interpolated near its middle is off by 1e-3).
        let p = ray.o + ray.d * t;
        let ng = (self.p[1] - self.p[0])
            .cross(self.p[2] - self.p[0])
            .normalize()
            * self.orientation;
        let mut ns = match self.n {
            Some(n) => (n[0] * b0 + n[1] * b1 + n[2] * b2).normalize() * self.orientation,
            None => ng,
        };
        if !ns.is_finite() {
            ns = ng;
        }
        let uv = self.uv[0] * b0 + self.uv[1] * b1 + self.uv[2] * b2;
        let (dp_du, dp_dv) = self.dp_duv();
        SurfaceHit {
            t,
            p,
            ng,
            frame: Frame::from_normal_tangent(ns, dp_du),
            uv,
            dp_du,
            dp_dv,
            shape: self.shape,
            face: self.face,
            bary: Vec2::new(b1, b2),
        }
    }

    /// ∂p/∂u, ∂p/∂v from the vertex uvs (Mitsuba's mesh); the edges when the uvs are
    /// degenerate.
    pub fn dp_duv(&self) -> (Vec3, Vec3) {
        let (e1, e2) = (self.p[1] - self.p[0], self.p[2] - self.p[0]);
        let (d1, d2) = (self.uv[1] - self.uv[0], self.uv[2] - self.uv[0]);
        let det = d1.x * d2.y - d1.y * d2.x;
        if det == 0.0 || !det.is_finite() {
            return (e1, e2);
        }
        let inv = 1.0 / det;
        ((e1 * d2.y - e2 * d1.y) * inv, (e2 * d1.x - e1 * d2.x) * inv)
    }

    pub fn sample_area(&self, u: Vec2) -> AreaSample {
        let b = square_to_uniform_triangle(u);
        let p = self.p[0] * (1.0 - b.x - b.y) + self.p[1] * b.x + self.p[2] * b.y;
        let n = (self.p[1] - self.p[0])
            .cross(self.p[2] - self.p[0])
            .normalize()
            * self.orientation;
        AreaSample {
            p,
            n,
            pdf_area: 1.0 / self.area(),
            uv: self.uv[0] * (1.0 - b.x - b.y) + self.uv[1] * b.x + self.uv[2] * b.y,
            face: self.face,
            bary: b,
        }
    }
}

/// What a primitive is and where: each needs the scene's meshes to resolve a triangle.
impl Primitive {
    pub fn shape(&self, meshes: &Meshes) -> u32 {
        match self {
            Primitive::Triangle(t) => meshes.shape(t),
            Primitive::Patch(p) => p.shape,
            Primitive::SdfVoxel(v) => v.sdf.shape,
            Primitive::Curve(c) => c.shape(),
            Primitive::Implicit(s) => s.shape,
            Primitive::Csg(c) => c.shape(meshes),
        }
    }

    pub fn area(&self, meshes: &Meshes) -> f32 {
        match self {
            Primitive::Triangle(t) => meshes.area(t),
            // Mitsuba's sdfgrid and curves report no area and cannot emit.
            Primitive::SdfVoxel(_) | Primitive::Curve(_) => 0.0,
            // Implicit surfaces cannot emit either (bind refuses an emitter on them).
            Primitive::Implicit(_) | Primitive::Csg(_) => 0.0,
            Primitive::Patch(p) => p.area,
        }
    }

    pub fn sample_area(&self, meshes: &Meshes, u: Vec2) -> AreaSample {
        match self {
            Primitive::Triangle(t) => meshes.sample_area(t, u),
            Primitive::Patch(p) => p.sample_area(u),
            Primitive::Implicit(s) => s.sample_area(u),
            Primitive::Csg(c) => c.sample_area(),
            // Never drawn (neither an sdfgrid nor a curve carries an emitter): a zero
            // density says so.
            Primitive::SdfVoxel(_) | Primitive::Curve(_) => {
                let (lo, _) = self.bounds(meshes);
                let _ = u;
                AreaSample {
                    p: lo,
                    n: Vec3::Z,
                    pdf_area: 0.0,
                    uv: Vec2::ZERO,
                    face: 0,
                    bary: Vec2::ZERO,
                }
            }
        }
    }

    pub fn bounds(&self, meshes: &Meshes) -> (Vec3, Vec3) {
        match self {
            Primitive::Triangle(t) => bounds_of(meshes.corners(t).into_iter()),
            Primitive::Patch(p) => p.world_bounds(),
            Primitive::SdfVoxel(v) => v.bounds(),
            Primitive::Curve(c) => c.bounds(),
            Primitive::Implicit(s) => s.bounds(),
            Primitive::Csg(c) => c.bounds(),
        }
    }
}

pub(crate) fn bounds_of(points: impl Iterator<Item = Vec3>) -> (Vec3, Vec3) {
    points.fold(
        (Vec3::splat(f32::INFINITY), Vec3::splat(f32::NEG_INFINITY)),
        |(lo, hi), p| (lo.min(p), hi.max(p)),
    )
}

/// The real roots t0 ≤ t1 of a·t² + b·t + c (a ≠ 0), computed without the cancellation of
/// the textbook formula (q = −½(b ± √disc) with the sign of b; t = q/a and c/q).
fn quadratic_roots(a: f64, b: f64, c: f64) -> Option<(f64, f64)> {
    let disc = b * b - 4.0 * a * c;
    if disc < 0.0 {
        return None;
    }
    let sq = disc.sqrt();
    let q = if b < 0.0 {
        -0.5 * (b - sq)
    } else {
        -0.5 * (b + sq)
    };
    let (t0, t1) = (q / a, c / q);
    Some(if t0 <= t1 { (t0, t1) } else { (t1, t0) })
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Quat;

    fn ray(o: Vec3, d: Vec3) -> Ray {
        Ray::new(o, d.normalize(), f32::INFINITY)
    }

    /// A rectangle's precomputed frame gives the bits the per-hit formulas give.
    #[test]
    fn rectangle_flat_frame_is_the_per_hit_one() {
        let maps = [
            Affine3A::from_scale_rotation_translation(
                Vec3::new(0.24, 0.19, 1.0),
                Quat::from_rotation_x(1.3),
                Vec3::new(0.1, 0.99, -0.2),
            ),
            Affine3A::from_scale_rotation_translation(
                Vec3::new(3.0, 0.5, 2.0),
                Quat::from_euler(glam::EulerRot::XYZ, 0.3, -1.1, 2.0),
                Vec3::new(-4.0, 2.0, 7.0),
            ),
        ];
        for (k, m) in maps.into_iter().enumerate() {
            let flat = AffinePatch::new(PatchKind::Rectangle, m, 3, k == 1);
            assert!(flat.flat.is_some());
            let mut general = flat.clone();
            general.flat = None;
            let target = m.transform_point3(Vec3::new(0.3, -0.4, 0.0));
            let r = ray(
                Vec3::new(1.0, 2.0, 10.0),
                target - Vec3::new(1.0, 2.0, 10.0),
            );
            let t = flat.intersect(&r);
            assert!(t.is_finite());
            let (a, b) = (flat.surface_hit(&r, t), general.surface_hit(&r, t));
            assert_eq!(format!("{a:?}"), format!("{b:?}"));
            let u = Vec2::new(0.7, 0.2);
            let (a, b) = (flat.sample_area(u), general.sample_area(u));
            assert_eq!(a.n.to_array(), b.n.to_array());
            assert_eq!(a.p.to_array(), b.p.to_array());
        }
    }

    #[test]
    fn sphere_under_translate_and_scale() {
        let m = Affine3A::from_scale_rotation_translation(
            Vec3::splat(2.0),
            Quat::IDENTITY,
            Vec3::new(0.0, 0.0, 5.0),
        );
        let s = AffinePatch::new(PatchKind::Sphere, m, 0, false);
        let r = ray(Vec3::ZERO, Vec3::Z);
        let t = s.intersect(&r);
        assert!((t - 3.0).abs() < 1e-5, "{t}");
        let h = s.surface_hit(&r, t);
        assert!((h.ng - Vec3::NEG_Z).length() < 1e-5);
        assert!((s.area - 16.0 * PI).abs() < 1e-3);
        // From inside, the far side.
        let inside = ray(Vec3::new(0.0, 0.0, 5.0), Vec3::X);
        assert!((s.intersect(&inside) - 2.0).abs() < 1e-5);
    }

    /// Mitsuba 3.9.1's cylinder p0 = (0,0,1), p1 = (1,2,3), radius 0.5, hit from (5,1,2)
    /// along −x: t = 3.96967, uv = (0.977416, 0.558926), n = (0.942809, −0.235702, −0.235702),
    /// area 3π. (The frame is the one spektral's lowering builds, as Mitsuba's.)
    #[test]
    fn cylinder_matches_mitsuba() {
        let cols = [
            Vec3::new(0.466667, -0.0666667, -0.166667),
            Vec3::new(-0.0666667, 0.366667, -0.333333),
            Vec3::new(1.0, 2.0, 2.0),
        ];
        let m = Affine3A::from_mat3_translation(
            Mat3::from_cols(cols[0], cols[1], cols[2]),
            Vec3::new(0.0, 0.0, 1.0),
        );
        let c = AffinePatch::new(PatchKind::Cylinder, m, 0, false);
        assert!((c.area - 3.0 * PI).abs() < 1e-3, "{}", c.area);
        let r = ray(Vec3::new(5.0, 1.0, 2.0), Vec3::NEG_X);
        let t = c.intersect(&r);
        assert!((t - 3.969670).abs() < 1e-4, "{t}");
        let h = c.surface_hit(&r, t);
        assert!(
            (h.uv - Vec2::new(0.977416, 0.558926)).length() < 1e-4,
            "{:?}",
            h.uv
        );
        assert!((h.ng - Vec3::new(0.942809, -0.235702, -0.235702)).length() < 1e-4);
        // Open ends: a ray along the axis misses.
        let axial = ray(Vec3::new(-2.0, -4.0, -3.0), Vec3::new(1.0, 2.0, 2.0));
        assert_eq!(c.intersect(&axial), f32::INFINITY);
    }

    #[test]
    fn rectangle_bounds_and_normal() {
        let m = Affine3A::from_rotation_x(std::f32::consts::FRAC_PI_2); // normal +z → -y
        let r = AffinePatch::new(PatchKind::Rectangle, m, 0, false);
        let t = r.intersect(&ray(Vec3::new(0.5, -3.0, 0.5), Vec3::Y));
        assert!((t - 3.0).abs() < 1e-6);
        let h = r.surface_hit(&ray(Vec3::new(0.5, -3.0, 0.5), Vec3::Y), t);
        assert!((h.ng - Vec3::NEG_Y).length() < 1e-6, "{:?}", h.ng);
        assert_eq!(
            r.intersect(&ray(Vec3::new(1.5, -3.0, 0.0), Vec3::Y)),
            f32::INFINITY
        );
        assert!((r.area - 4.0).abs() < 1e-6);
    }

    /// uv, ∂p/∂u, ∂p/∂v and the shading tangent as Mitsuba 3.9.1 reports them for the same
    /// rays (`ray_intersect` on the same shapes).
    #[test]
    fn uv_and_derivatives_match_mitsuba() {
        let close = |a: Vec3, b: Vec3| (a - b).length() < 1e-3 * (1.0 + b.length());
        let s = AffinePatch::new(PatchKind::Sphere, Affine3A::IDENTITY, 0, false);
        let r = ray(Vec3::new(0.3, -3.0, 0.4), Vec3::Y);
        let h = s.surface_hit(&r, s.intersect(&r));
        assert!(
            (h.uv - Vec2::new(0.803074, 0.36901)).length() < 1e-4,
            "{}",
            h.uv
        );
        assert!(
            close(h.dp_du, Vec3::new(5.4414, 1.88496, 0.0)),
            "{}",
            h.dp_du
        );
        assert!(
            close(h.dp_dv, Vec3::new(0.411331, -1.18741, -2.87932)),
            "{}",
            h.dp_dv
        );
        assert!(close(h.frame.s, Vec3::new(0.944911, 0.327327, 0.0)));
        let m = Affine3A::from_scale(Vec3::new(2.0, 3.0, 1.0));
        let rect = AffinePatch::new(PatchKind::Rectangle, m, 0, false);
        let r = ray(Vec3::new(0.3, 0.4, 3.0), Vec3::NEG_Z);
        let h = rect.surface_hit(&r, rect.intersect(&r));
        assert!((h.uv - Vec2::new(0.575, 0.566667)).length() < 1e-4);
        assert!(
            close(h.dp_du, Vec3::new(4.0, 0.0, 0.0)) && close(h.dp_dv, Vec3::new(0.0, 6.0, 0.0))
        );
        let disk = AffinePatch::new(PatchKind::Disk, Affine3A::IDENTITY, 0, false);
        let h = disk.surface_hit(&r, disk.intersect(&r));
        assert!(
            (h.uv - Vec2::new(0.5, 0.147584)).length() < 1e-4,
            "{}",
            h.uv
        );
        assert!(close(h.dp_du, Vec3::new(0.6, 0.8, 0.0)));
        assert!(close(h.dp_dv, Vec3::new(-2.51327, 1.88496, 0.0)));
        // OBJ triangle with vt (0.1, 0.2), (0.9, 0.2), (0.1, 0.7), v flipped on load.
        let tri = Triangle {
            p: [Vec3::ZERO, Vec3::X, Vec3::Y],
            n: None,
            uv: [
                Vec2::new(0.1, 0.8),
                Vec2::new(0.9, 0.8),
                Vec2::new(0.1, 0.3),
            ],
            shape: 0,
            orientation: 1.0,
            face: 0,
        };
        let r = ray(Vec3::new(0.2, 0.3, 3.0), Vec3::NEG_Z);
        let (t, b1, b2) = tri.intersect_bary(&r).unwrap();
        let h = tri.surface_hit(&r, t, b1, b2);
        assert!((h.uv - Vec2::new(0.26, 0.65)).length() < 1e-5, "{}", h.uv);
        assert!(
            close(h.dp_du, Vec3::new(1.25, 0.0, 0.0)) && close(h.dp_dv, Vec3::new(0.0, -2.0, 0.0))
        );
    }

    /// A mesh triangle costs 24 bytes in the BVH's primitive list (its corners, normals and
    /// uvs live in the shared vertex arrays); it was 112 when each triangle held its own.
    #[test]
    fn a_primitive_is_24_bytes() {
        assert_eq!(std::mem::size_of::<Primitive>(), 24);
    }

    #[test]
    fn triangle_hit_and_miss() {
        let tri = Triangle {
            p: [Vec3::ZERO, Vec3::X, Vec3::Y],
            n: None,
            uv: [Vec2::ZERO; 3],
            shape: 0,
            orientation: 1.0,
            face: 0,
        };
        let r = ray(Vec3::new(0.2, 0.2, 1.0), Vec3::NEG_Z);
        let (t, b1, b2) = tri.intersect_bary(&r).unwrap();
        assert!((t - 1.0).abs() < 1e-6 && (b1 - 0.2).abs() < 1e-6 && (b2 - 0.2).abs() < 1e-6);
        assert!(
            tri.intersect_bary(&ray(Vec3::new(0.8, 0.8, 1.0), Vec3::NEG_Z))
                .is_none()
        );
        // Degenerate triangles never hit and never produce NaN.
        let degenerate = Triangle {
            p: [Vec3::ZERO, Vec3::X, Vec3::X * 2.0],
            ..tri.clone()
        };
        assert!(degenerate.intersect_bary(&r).is_none());
    }
}
