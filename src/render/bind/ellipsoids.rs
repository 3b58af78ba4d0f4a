//! Mitsuba's `ellipsoids` bound: each row of the PLY table one sphere patch under the
//! affine map onto its ellipsoid (`PatchKind::Ellipsoid`: met from outside only, as
//! Mitsuba culls the back faces), the shape's normal the ellipsoid's gradient.

use super::shapes::affine_of;
use crate::diag::{Diagnostic, Result, Span};
use crate::geometry::{AffinePatch, PatchKind, Primitive, ellipsoids, mesh};
use crate::ir;
use glam::DMat4;
use std::path::Path;
use std::sync::Arc;

/// Pushes one primitive per ellipsoid of `path`; `place` is the instance's placement
/// (with the scene's recentring), applied to the data as a whole.
pub(super) fn push(
    shape: &ir::Shape,
    path: &Path,
    scale_factor: f64,
    extent: f64,
    points_to_world: DMat4,
    place: DMat4,
    id: u32,
    prims: &mut Vec<Primitive>,
) -> Result<()> {
    let bytes = crate::files::read_capped(path, mesh::MAX_MESH_FILE_BYTES, "ellipsoids file")
        .map_err(|e| Diagnostic::at(&shape.span, e))?;
    let file_span = Span::new(Arc::new(path.to_path_buf()), 1, 1);
    let placements = ellipsoids::placements(&bytes, scale_factor, extent, points_to_world)
        .map_err(|e| {
            Diagnostic::at(&file_span, format!("ellipsoids file: {e}")).with_hint(
                "Mitsuba's ellipsoids read a PLY table of 32-bit floats: x y z nx ny nz, any extra attributes, then scale_0 scale_1 scale_2 (logarithms) rot_0 rot_1 rot_2 rot_3 (a quaternion, real part first)",
            )
        })?;
    for m in placements {
        let to_world = affine_of(&(place * m), &shape.span)?;
        prims.push(Primitive::Patch(Box::new(AffinePatch::new(
            PatchKind::Ellipsoid,
            to_world,
            id,
            false,
        ))));
    }
    Ok(())
}
