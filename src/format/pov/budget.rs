//! The budget of pigments, textures and normals as a scene builds them. A declared pigment
//! is copied wherever it is used, maps hold whole pigments, and pigments nest through
//! `pigment_pattern` and functions: `P1 = pigment { gradient x pigment_map { [0 P0] [1 P0] } }`
//! declared forty times over is 2⁴⁰ pigments, and a chain of ten thousand, each made of the
//! one before, is fifty million nodes (all found by hand). So every pigment, texture and
//! normal lowered counts its pattern nodes into a running total for the scene (copies
//! included, as the objects' budget counts them), and none may nest deeper than the
//! renderer's stack allows.

use super::ast::Pos;
use super::eval::{Ctx, Lowerer};
use super::normal::Nor;
use super::pigment::Pig;
use crate::diag::Result;
use crate::pattern::colour::ColourFn;
use crate::pattern::normal::{Normal, Perturb};
use crate::pattern::{Kind, Pattern};

/// The most pattern nodes (a pattern, a map entry) the scene's pigments, textures and
/// normals may hold in all, copies included (a few hundred bytes each: about 1 GB).
pub(super) const MAX_PATTERN_NODES: usize = 2_000_000;

/// How deep pigments, maps and pattern functions may nest (each level a few stack frames
/// when the renderer evaluates them).
pub(super) const MAX_PATTERN_DEPTH: u32 = 400;

/// Pattern nodes and nesting depth.
#[derive(Clone, Copy, Default)]
pub(super) struct Size {
    nodes: usize,
    depth: u32,
}

impl Size {
    fn leaf() -> Size {
        Size { nodes: 1, depth: 1 }
    }

    /// `self` holding `inner` one level down.
    fn holding(self, inner: Size) -> Size {
        Size {
            nodes: self.nodes.saturating_add(inner.nodes),
            depth: self.depth.max(inner.depth.saturating_add(1)),
        }
    }
}

pub(super) fn pigment(p: &Pig) -> Size {
    let Some(pp) = &p.pattern else {
        return Size::leaf();
    };
    pp.entries
        .iter()
        .fold(pattern(&pp.pattern), |s, (_, e)| s.holding(pigment(e)))
}

pub(super) fn normal(n: &Nor) -> Size {
    normal_tree(&n.normal)
}

fn normal_tree(n: &Normal) -> Size {
    let own = pattern(&n.pattern);
    match &n.perturb {
        Perturb::Map(entries) => entries
            .iter()
            .fold(own, |s, (_, e)| s.holding(normal_tree(e))),
        Perturb::Slope { slope_map, .. } => Size {
            nodes: own.nodes.saturating_add(slope_map.len()),
            ..own
        },
        Perturb::Own => own,
    }
}

fn pattern(p: &Pattern) -> Size {
    match &p.kind {
        Kind::Pigment(c) => Size::leaf().holding(colour(c)),
        Kind::Function(f) => Size {
            nodes: 1,
            depth: f.depth.saturating_add(1),
        },
        _ => Size::leaf(),
    }
}

fn colour(c: &ColourFn) -> Size {
    match c {
        ColourFn::Solid(_) => Size::leaf(),
        ColourFn::Pattern {
            pattern: p,
            entries,
            ..
        } => entries.iter().fold(pattern(p), |s, e| s.holding(colour(e))),
    }
}

impl Lowerer<'_> {
    /// Counts a pigment, texture or normal just lowered (written at `pos`) into the
    /// scene's budget; refuses it past [`MAX_PATTERN_NODES`] in all or nested deeper
    /// than [`MAX_PATTERN_DEPTH`].
    pub(super) fn count_patterns(&mut self, ctx: &Ctx, pos: Pos, size: Size) -> Result<()> {
        if size.depth > MAX_PATTERN_DEPTH {
            return Err(self
                .err(
                    ctx,
                    pos,
                    format!(
                        "this {} nests pigments, maps and pattern functions more than {MAX_PATTERN_DEPTH} deep",
                        "pigment, texture or normal"
                    ),
                )
                .with_hint("a chain of declarations each made of the one before grows deeper with every step: shorten it"));
        }
        self.pattern_nodes = self.pattern_nodes.saturating_add(size.nodes);
        if self.pattern_nodes > MAX_PATTERN_NODES {
            return Err(self
                .err(
                    ctx,
                    pos,
                    format!(
                        "the scene's pigments, textures and normals have grown to {} pattern nodes here, more than the {MAX_PATTERN_NODES} spektral builds (counting every copy of a declared one)",
                        self.pattern_nodes
                    ),
                )
                .with_hint("a declared pigment used twice in the next one doubles at every step: declare fewer levels, or reuse one pigment"));
        }
        Ok(())
    }
}
