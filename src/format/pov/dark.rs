//! A scene whose only light was left out is an error, not a black image.
//!
//! Some constructs carry light that spektral cannot render yet: the glow (`emission`,
//! `ambient`) of CSG members and of implicit surfaces. Elsewhere their loss
//! is a warning (the scene is still lit by its light sources). When nothing else lights the
//! scene — no light source, no emitting shape, no sky — the render would be all black, so
//! the first such construct is reported as a located error naming it.

use super::eval::Lowerer;
use crate::diag::{Diagnostic, Result, Span};
use crate::ir;

impl Lowerer<'_> {
    /// Remembers a construct whose light is left out (the first one is the one reported).
    pub(super) fn light_left_out(&mut self, span: &Span, what: &str) {
        if self.light_left_out.is_none() {
            self.light_left_out = Some((span.clone(), what.to_string()));
        }
    }

    /// An error when `scene` has nothing that emits light and a construct that would have
    /// lit it was left out.
    pub(super) fn check_lit(&self, scene: &ir::Scene) -> Result<()> {
        let lit = !scene.emitters.is_empty()
            || scene.shapes.iter().any(|s| s.emitter.is_some())
            || scene.media().iter().any(|m| m.emission.is_some());
        match &self.light_left_out {
            Some((span, what)) if !lit => {
                let mut d = Diagnostic::new(format!(
                    "{what} is not supported, and nothing else lights this scene (no light_source, no glowing object or emitting media spektral renders, no sky_sphere): the image would be black"
                ))
                .with_hint("add a light_source, or give the glow to an object outside CSG (a sphere or box with finish { emission … })");
                d.span = Some(span.clone());
                Err(d)
            }
            _ => Ok(()),
        }
    }
}
