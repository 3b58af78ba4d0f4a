//! The geometry budget of a scene: how many primitives bind builds before memory, not the
//! file, is the limit. Every front end meets it here (a POV scene's declared copies, a
//! Mitsuba scene's many instances of one mesh file, height fields sampled from images).

use crate::diag::{Diagnostic, Result};
use crate::geometry::Primitive;
use crate::ir;

/// The most primitives (triangles, patches, voxels, curve pieces) a scene builds: with the
/// BVH about 180 bytes a triangle (measured on a 2000×2000 height field: 8 M triangles,
/// 1.45 GB), some 6 GB here.
pub(super) const MAX_PRIMITIVES: usize = 1 << 25;

/// Refuses `shape` when `more` primitives after `prims` would pass [`MAX_PRIMITIVES`]:
/// called before a shape's triangles are placed, and after each shape for the rest.
pub(super) fn room(prims: &[Primitive], more: usize, shape: &ir::Shape) -> Result<()> {
    let total = prims.len().saturating_add(more);
    if total <= MAX_PRIMITIVES {
        return Ok(());
    }
    Err(Diagnostic::at(
        &shape.span,
        format!(
            "with this shape the scene has {total} primitives (triangles, patches, voxels), more than the {MAX_PRIMITIVES} spektral builds"
        ),
    )
    .with_hint(
        "memory is the limit: use coarser meshes or height fields, or fewer copies of a large one",
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_budget_refuses_past_its_limit_at_the_shape() {
        let shape = ir::Shape {
            kind: ir::ShapeKind::Sphere,
            to_world: glam::DMat4::IDENTITY,
            flip_normals: false,
            bsdf: None,
            emitter: None,
            media: ir::ShapeMedia::default(),
            id: None,
            no_shadow: false,
            span: crate::diag::Span::new(std::sync::Arc::new("t.xml".into()), 3, 7),
        };
        assert!(room(&[], MAX_PRIMITIVES, &shape).is_ok());
        let e = room(&[], MAX_PRIMITIVES + 1, &shape).unwrap_err();
        assert!(
            e.message.contains(&format!("{}", MAX_PRIMITIVES + 1)),
            "{e}"
        );
        assert!(e.hint.is_some());
        assert!(room(&[], usize::MAX, &shape).is_err(), "no overflow");
    }
}
