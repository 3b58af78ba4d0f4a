//! `trace(Object, Start, Direction [, Normal])`: where a ray first meets a declared object,
//! asked while the scene is still being read (scenes use it to set plants on a ground,
//! wicker on a bottle, vines along a wall).
//!
//! The answer must be the renderer's own: the object is lowered by the probe exactly as the
//! scene will be (`probe.rs`), then intersected by the geometry the renderer builds from the
//! IR. `format` may not import the renderer, so the application hands that geometry in as a
//! [`ShapeTracer`] (`PovOptions::tracer`; `spektral::load_scene` sets it). Without one,
//! `trace` is a located error saying so.
//!
//! POV-Ray's rules: the direction need not be unit length; with no hit the result is
//! <0, 0, 0> and the normal variable, if given, is set to <0, 0, 0>.

use crate::diag::Result;
use crate::ir;
use glam::DVec3;
use std::fmt;

/// Builds ray-intersectable geometry from IR shapes (right-handed, as lowered).
pub trait ShapeTracer: Send + Sync + fmt::Debug {
    /// `shapes` ready for rays, or why they cannot be (a file that does not load, ...).
    fn prepare(&self, shapes: &[ir::Shape]) -> Result<Box<dyn TracedShapes>>;
}

/// Shapes ready for rays.
pub trait TracedShapes {
    /// The first hit along `origin + t·dir`, t > 0: the point and the unit geometric
    /// normal (the shape's outward side), both in IR (right-handed) space.
    fn first_hit(&self, origin: DVec3, dir: DVec3) -> Option<(DVec3, DVec3)>;
}

/// POV's left-handed coordinates to the IR's right-handed ones and back (z negated).
pub(super) fn flip_z(v: DVec3) -> DVec3 {
    DVec3::new(v.x, v.y, -v.z)
}
