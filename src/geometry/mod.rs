//! Geometry in world space: rays, local frames, the primitives every shape is made of,
//! their intersection and area sampling, the BVH over all of them, the mesh and curve file loaders
//! and the tessellation of analytic primitives into triangles.

mod blob;
mod bvh;
mod collapse;
pub mod csg;
pub mod curve;
pub mod ellipsoids;
pub mod implicit;
pub mod isosurface;
pub mod julia;
pub mod mesh;
mod meshes;
pub mod obj;
pub mod ply;
mod primitive;
mod sah_build;
pub mod sdfgrid;
pub mod serialized;
pub mod tessellate;
mod traverse;
pub mod volgrid;

pub use bvh::Accel;
pub use mesh::TriMesh;
pub use meshes::{Meshes, TriangleRef};
pub use primitive::{AffinePatch, PatchKind, Primitive, Triangle};

use glam::{Vec2, Vec3};

/// Mitsuba's ray epsilon for f32 (machine epsilon · 1500): self-intersection offsets scale it
/// by the magnitude of the position, so huge and tiny scenes both stay clean.
pub const RAY_EPSILON: f32 = f32::EPSILON * 0.5 * 1500.0;
pub const SHADOW_EPSILON: f32 = RAY_EPSILON * 10.0;

#[derive(Clone, Copy, Debug)]
pub struct Ray {
    pub o: Vec3,
    pub d: Vec3,
    pub tmax: f32,
}

impl Ray {
    pub fn new(o: Vec3, d: Vec3, tmax: f32) -> Self {
        Ray { o, d, tmax }
    }
}

/// An orthonormal frame; `to_local` / `to_world` convert directions.
#[derive(Clone, Copy, Debug)]
pub struct Frame {
    pub s: Vec3,
    pub t: Vec3,
    pub n: Vec3,
}

/// The axes themselves (s = x, t = y, n = z).
impl Default for Frame {
    fn default() -> Self {
        Frame {
            s: Vec3::X,
            t: Vec3::Y,
            n: Vec3::Z,
        }
    }
}

impl Frame {
    /// A frame around unit vector `n` (Duff et al. 2017, branchless and continuous).
    pub fn from_normal(n: Vec3) -> Self {
        let sign = 1.0f32.copysign(n.z);
        let a = -1.0 / (sign + n.z);
        let b = n.x * n.y * a;
        let s = Vec3::new(1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x);
        let t = Vec3::new(b, sign + n.y * n.y * a, -n.y);
        Frame { s, t, n }
    }

    /// Mitsuba's shading frame: normal `n`, tangent s along `dp_du` made orthogonal to
    /// it (Gram–Schmidt), t = n × s; the branchless frame when `dp_du` is degenerate.
    pub fn from_normal_tangent(n: Vec3, dp_du: Vec3) -> Self {
        let s = dp_du - n * n.dot(dp_du);
        let len2 = s.length_squared();
        if !(len2 > 1e-20 * dp_du.length_squared().max(f32::MIN_POSITIVE)) || !len2.is_finite() {
            return Frame::from_normal(n);
        }
        let s = s / len2.sqrt();
        Frame {
            s,
            t: n.cross(s),
            n,
        }
    }

    #[inline]
    pub fn to_local(&self, v: Vec3) -> Vec3 {
        Vec3::new(v.dot(self.s), v.dot(self.t), v.dot(self.n))
    }

    #[inline]
    pub fn to_world(&self, v: Vec3) -> Vec3 {
        self.s * v.x + self.t * v.y + self.n * v.z
    }
}

/// What a ray hit, resolved to a point with normals.
#[derive(Clone, Copy, Debug)]
pub struct SurfaceHit {
    pub t: f32,
    pub p: Vec3,
    /// Geometric normal, on the side the shape's emitter and BSDF face (after flip_normals).
    pub ng: Vec3,
    /// Shading frame (interpolated normals for meshes), on the same side as `ng`.
    pub frame: Frame,
    pub uv: Vec2,
    /// ∂p/∂u and ∂p/∂v in world space (Mitsuba's parameterisations; unnormalised).
    pub dp_du: Vec3,
    pub dp_dv: Vec3,
    pub shape: u32,
    /// The triangle's index in its mesh and the hit's barycentrics (b1, b2), for mesh
    /// attributes (`TriMesh::attribute_at`); 0 and (0, 0) on analytic shapes.
    pub face: u32,
    pub bary: Vec2,
}

impl SurfaceHit {
    /// An origin for a ray leaving this point in direction `d`, offset along the normal to
    /// the side `d` leaves on. The hit point was computed as o + t·d from numbers no larger
    /// than |p| + t, so its rounding error, and the offset, scale with that (Mitsuba uses
    /// 1 + |p|, which is too large for scenes much smaller than a unit): a scene scaled by
    /// 1e-4 or 1e4 renders like the original, and huge primitives keep contact shadows.
    #[inline]
    pub fn offset_origin(&self, d: Vec3) -> Vec3 {
        let mag = (self.t + self.p.abs().max_element()) * RAY_EPSILON;
        let side = if d.dot(self.ng) >= 0.0 { 1.0 } else { -1.0 };
        self.p + self.ng * (mag * side)
    }

    pub fn spawn_ray(&self, d: Vec3) -> Ray {
        Ray::new(self.offset_origin(d), d, f32::INFINITY)
    }

    /// A shadow ray from this point to `target`, stopping just short of it.
    pub fn spawn_ray_to(&self, target: Vec3) -> Ray {
        let o = self.offset_origin(target - self.p);
        let d = target - o;
        let dist = d.length();
        Ray::new(o, d / dist, dist * (1.0 - SHADOW_EPSILON))
    }
}

/// A point sampled on a surface, with the area density it was drawn with.
#[derive(Clone, Copy, Debug)]
pub struct AreaSample {
    pub p: Vec3,
    pub n: Vec3,
    pub pdf_area: f32,
    /// The surface's uv there, and the triangle and barycentrics (0 on analytic shapes).
    pub uv: Vec2,
    pub face: u32,
    pub bary: Vec2,
}
