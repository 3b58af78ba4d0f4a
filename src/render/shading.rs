//! What a BSDF and a texture may read about a surface point besides the directions. It lives
//! below both, so textures do not import BSDFs (ARCHITECTURE.md).

use glam::{Vec2, Vec3};

/// What a BSDF may read about the surface point besides the directions: texture
/// coordinates and the local geometry, in the shading frame's coordinates.
#[derive(Clone, Copy, Debug, Default)]
pub struct ShadingPoint {
    pub uv: Vec2,
    /// ∂p/∂u and ∂p/∂v (unnormalised, Mitsuba's conventions), in the shading frame.
    pub dp_du: Vec3,
    pub dp_dv: Vec3,
    /// The geometric normal in the shading frame.
    pub ng: Vec3,
    /// The mesh triangle and barycentrics (b1, b2), for `mesh_attribute` textures.
    pub face: u32,
    pub bary: Vec2,
    /// The point in the (camera-centred) world, for `volume` textures.
    pub p: Vec3,
    /// The shading frame in the world (for POV-Ray's normal patterns, which tilt the normal
    /// in world space).
    pub frame: crate::geometry::Frame,
}

impl ShadingPoint {
    /// A point at the origin of a flat surface facing +z, its frame the axes (for tests of
    /// BSDFs and textures).
    #[cfg(test)]
    pub const FLAT: ShadingPoint = ShadingPoint {
        uv: Vec2::ZERO,
        dp_du: Vec3::X,
        dp_dv: Vec3::Y,
        ng: Vec3::Z,
        face: 0,
        bary: Vec2::ZERO,
        p: Vec3::ZERO,
        frame: crate::geometry::Frame {
            s: Vec3::X,
            t: Vec3::Y,
            n: Vec3::Z,
        },
    };

    /// What a BSDF at `hit` may read, in the hit's shading frame.
    pub fn at(hit: &crate::geometry::SurfaceHit) -> ShadingPoint {
        ShadingPoint {
            uv: hit.uv,
            dp_du: hit.frame.to_local(hit.dp_du),
            dp_dv: hit.frame.to_local(hit.dp_dv),
            ng: hit.frame.to_local(hit.ng),
            face: hit.face,
            bary: hit.bary,
            p: hit.p,
            frame: hit.frame,
        }
    }
}
