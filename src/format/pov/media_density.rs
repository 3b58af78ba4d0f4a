//! Media `density { … }` blocks: each a pigment body (a colour, or a pattern with its
//! `color_map` / `density_map`, turbulence and transforms) whose colour at a point scales
//! the medium's absorption, scattering and emission there; several blocks multiply (as
//! POV-Ray defines). Without a map a density pattern runs from black at 0 to white at 1
//! (POV-Ray's default density map, whatever the pattern; measured). The densities become
//! an `ir::Volume::Density` in spektral's world; the transforms written after the media
//! (the object's) move them as they move a pigment (`move_medium`).

use super::ast::*;
use super::eval::{Ctx, Lowerer};
use super::pigment::{Pig, PovPattern};
use crate::diag::Result;
use crate::ir::{self, SpectrumDesc};
use glam::{DMat4, DVec3};

/// POV space ↔ spektral's world (z negated).
fn flip() -> DMat4 {
    DMat4::from_scale(DVec3::new(1.0, 1.0, -1.0))
}

/// Whether a density block gives its pattern colours of its own.
fn has_map(b: &Block) -> bool {
    b.props.iter().any(|p| {
        matches!(
            p.name.as_str(),
            "color_map" | "colour_map" | "density_map" | "pigment_map"
        ) || matches!(p.value, PropValue::List(_))
    })
}

impl<'o> Lowerer<'o> {
    /// One `density { … }` block as a density description (POV transforms `outer`, the
    /// media's own, applied after the block's).
    pub(super) fn density(&mut self, ctx: &Ctx, b: &Block) -> Result<Pig> {
        let mut pig = self.pigment(ctx, b, None)?;
        let own_pattern = b.props.iter().any(|p| super::grammar::is_pattern(&p.name));
        if let Some(pp) = pig.pattern.as_mut() {
            if own_pattern && !has_map(b) && !pp.pattern.is_discrete() {
                let grey = |v: f64| Pig {
                    colour: [v, v, v, 0.0, 0.0],
                    ..Pig::default()
                };
                pp.entries = vec![(0.0, grey(0.0)), (1.0, grey(1.0))];
            }
        }
        Ok(pig)
    }

    /// A density's description in spektral's world: its colour, or its pattern read
    /// through its placement (`outer`: POV transforms applied after its own).
    pub(super) fn density_desc(&mut self, pig: &Pig, outer: DMat4) -> SpectrumDesc {
        match &pig.pattern {
            None => SpectrumDesc::Rgb([0, 1, 2].map(|k| pig.colour[k].max(0.0))),
            Some(pp) => self.density_pattern(pp, outer),
        }
    }

    fn density_pattern(&mut self, pp: &PovPattern, outer: DMat4) -> SpectrumDesc {
        let abs = outer * pp.transform;
        let map = pp
            .entries
            .iter()
            .map(|(v, q)| (*v, self.density_desc(q, abs)))
            .collect();
        let avg = super::pigment::pattern_average(pp);
        SpectrumDesc::Texture(Box::new(ir::Texture::Pattern {
            pattern: pp.pattern.clone(),
            to_pattern: abs.inverse() * flip(),
            map,
            average: [avg[0], avg[1], avg[2]],
            span: pp.span.clone(),
        }))
    }
}

/// Moves a medium's densities by the POV transform `t` written after it.
pub(super) fn move_medium(m: &mut ir::Medium, t: DMat4) {
    // World → pattern space was (T)⁻¹·F; after t it is (t·T)⁻¹·F = (T)⁻¹·F · (F·t⁻¹·F).
    let post = flip() * t.inverse() * flip();
    for v in std::iter::once(&mut m.sigma_t).chain(m.emission.as_mut()) {
        if let ir::Volume::Density(d) = v {
            for desc in &mut d.densities {
                move_desc(desc, post);
            }
        }
    }
}

fn move_desc(d: &mut SpectrumDesc, post: DMat4) {
    if let SpectrumDesc::Texture(t) = d {
        if let ir::Texture::Pattern {
            to_pattern, map, ..
        } = &mut **t
        {
            *to_pattern = *to_pattern * post;
            for (_, e) in map {
                move_desc(e, post);
            }
        }
    }
}

/// Whether a medium varies over space (then transforms move it).
pub(super) fn has_density(m: &ir::Medium) -> bool {
    matches!(m.sigma_t, ir::Volume::Density(_))
        || matches!(m.emission, Some(ir::Volume::Density(_)))
}

impl super::material::Int {
    /// Moves the densities of its media by `t` (a transform written after the interior).
    pub(super) fn transform(&mut self, t: DMat4) {
        if let Some(m) = self.media.as_mut().filter(|m| has_density(m)) {
            move_medium(m, t);
        }
    }

    /// The interior seen from a frame placed by `m` (POV space).
    pub(super) fn placed(&self, m: DMat4) -> super::material::Int {
        let mut i = self.clone();
        i.transform(m);
        i
    }
}
