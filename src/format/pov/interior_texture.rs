//! POV-Ray's `interior_texture { … }`: the texture seen where a ray meets the surface from
//! its inner side (the back of the surface's normal), the object's texture staying on the
//! outer side. In the IR it is the back of a `twosided` BSDF, whose front is the outer
//! texture's BSDF (a glass front included: the ray through it meets the back of the far
//! side). Only an object's own `interior_texture` is used (a union's is not handed down).

use super::eval::Lowerer;
use super::material::{Int, Tex};
use crate::diag::Span;
use crate::ir;
use glam::DMat4;

impl Lowerer<'_> {
    /// `outer` (the object's BSDF) with `inner` on its back; `parent` places the inner
    /// texture's pattern in POV's world, as the outer one's.
    pub(super) fn with_interior_texture(
        &mut self,
        outer: ir::Bsdf,
        inner: &Tex,
        parent: DMat4,
        int: Option<&Int>,
        span: &Span,
    ) -> ir::Bsdf {
        let placed = inner.placed(parent);
        let (back, glow) = self.bsdf_of(Some(placed.as_ref().unwrap_or(inner)), int, span);
        if glow.is_some() {
            self.warn(
                span,
                "the glow (emission or ambient) of an interior_texture is left out: the object's emitter is its outer texture's",
            );
        }
        let front = match outer {
            ir::Bsdf::TwoSided { front, .. } => *front,
            b => b,
        };
        let back = match back {
            ir::Bsdf::TwoSided { back, .. } => *back,
            b => b,
        };
        ir::Bsdf::TwoSided {
            front: Box::new(front),
            back: Box::new(back),
        }
    }
}
