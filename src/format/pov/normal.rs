//! Normals both ways: a POV `normal { }` (a pattern with its bump size, `normal_map`,
//! `slope_map`, `accuracy`, `no_bump_scale`, modifiers and placement) read into a `Nor`,
//! and the IR's pattern normal written back as normal text. The tilt itself is
//! `pattern::normal`'s; the BSDF it wraps is `material`'s.

use super::ast::*;
use super::eval::{Ctx, Lowerer, Value};
use super::pigment::PovPattern;
use super::write::{W, finite, num};
use crate::diag::{Diagnostic, Result, Span};
use crate::pattern::normal::{DEFAULT_ACCURACY, Normal, Perturb};
use crate::pattern::{Kind, Pattern};
use glam::{DMat4, DVec3};

/// A normal as read: the pattern normal (its own `to_pattern` the identity; a map entry's
/// is relative to the map's space), its placement and where it was written.
#[derive(Clone, Debug)]
pub(super) struct Nor {
    pub(super) normal: Normal,
    /// Pattern space → the enclosing space, POV coordinates (as a pigment pattern's).
    pub(super) transform: DMat4,
    pub(super) span: Span,
}

impl Nor {
    /// Moves the normal by `m` (POV space, applied after its own transforms).
    pub(super) fn transform(&mut self, m: DMat4) {
        self.transform = m * self.transform;
    }

    /// Whether the normal tilts anything (a zero bump size of a plain pattern does not).
    pub(super) fn is_flat(&self) -> bool {
        self.normal.amount == 0.0 && !matches!(self.normal.perturb, Perturb::Map(_))
    }

    /// The IR wrapper of `nested` with this normal, the normal placed by `outer` (POV
    /// space) in the right-handed world.
    pub(super) fn wrap(&self, nested: crate::ir::Bsdf, outer: DMat4) -> crate::ir::Bsdf {
        let flip = DMat4::from_scale(DVec3::new(1.0, 1.0, -1.0));
        crate::ir::Bsdf::PatternNormal {
            normal: Box::new(self.normal.clone()),
            to_pattern: (outer * self.transform).inverse() * flip,
            span: self.span.clone(),
            nested: Box::new(nested),
        }
    }
}

/// A normal that tilts nothing (a texture_map entry without a normal).
fn flat() -> Normal {
    let mut n = Normal::new(
        Pattern::new(Kind::Bozo),
        Perturb::Slope {
            accuracy: DEFAULT_ACCURACY,
            slope_map: Vec::new(),
        },
    );
    n.amount = 0.0;
    n
}

/// A blend of the textures' normals by the texture pattern `pp` (`texture_map`, or
/// textures listed after checker, hexagon, brick): None when none of them has a normal.
pub(super) fn texture_map_normal(pp: &PovPattern, normals: &[(f64, Option<Nor>)]) -> Option<Nor> {
    if normals.iter().all(|(_, n)| n.is_none()) {
        return None;
    }
    let entries = normals
        .iter()
        .map(|(v, n)| {
            let e = match n {
                Some(n) => {
                    let mut e = n.normal.clone();
                    e.to_pattern = e.to_pattern * n.transform.inverse();
                    e
                }
                None => flat(),
            };
            (*v, e)
        })
        .collect();
    Some(Nor {
        normal: Normal::new(pp.pattern.clone(), Perturb::Map(entries)),
        transform: pp.transform,
        span: pp.span.clone(),
    })
}

impl<'o> Lowerer<'o> {
    pub(super) fn normal(&mut self, ctx: &Ctx, b: &Block, base: Option<Nor>) -> Result<Nor> {
        let span = self.span(ctx, b.pos);
        let mut nor = base.unwrap_or_else(|| Nor {
            normal: flat(),
            transform: DMat4::IDENTITY,
            span: span.clone(),
        });
        if let Some(e) = &b.base {
            match self.ident_value(ctx, e)? {
                Some(Value::Normal(n)) => nor = n,
                Some(v) => {
                    let k = v.kind();
                    return Err(self.err(ctx, e.pos, format!("expected a normal, found a {k}")));
                }
                None => return Err(self.err(ctx, e.pos, "expected a normal name")),
            }
        }
        let mut tf = DMat4::IDENTITY;
        let mut accuracy: Option<(f64, Pos)> = None;
        let mut slope_map: Option<Vec<(f64, f64, f64)>> = None;
        let mut normal_map: Option<Vec<(f64, Normal)>> = None;
        for prop in &b.props {
            match (prop.name.as_str(), &prop.value) {
                (
                    name,
                    PropValue::NormalPattern {
                        arg,
                        normals,
                        bump_size,
                    },
                ) => {
                    let kind = if name == "checker" {
                        Some(Kind::Checker)
                    } else {
                        let v = arg.clone().map_or(PropValue::Flag, PropValue::Expr);
                        // POV-Ray's quilted normal is a function of its own, not the
                        // pattern's slope (not evaluated yet).
                        self.pattern_kind(ctx, name, &v)?
                            .filter(|k| !matches!(k, Kind::Quilted { .. }))
                    };
                    let Some(kind) = kind else {
                        let s = self.span(ctx, prop.pos);
                        self.warn(&s, format!("normal pattern `{name}` is left out: the surface is smooth there (spektral tilts normals by bumps, dents, wrinkles, ripples, waves and the patterns it evaluates as pigments)"));
                        nor.normal = flat();
                        nor.span = s;
                        continue;
                    };
                    let perturb = if !normals.is_empty() {
                        let mut entries = Vec::with_capacity(normals.len());
                        for (i, nb) in normals.iter().enumerate() {
                            let n = self.normal(ctx, nb, None)?;
                            entries.push((i as f64, placed(n)));
                        }
                        Perturb::Map(entries)
                    } else if Normal::has_own_function(&kind) && !matches!(name, "bozo" | "spotted")
                    {
                        Perturb::Own
                    } else {
                        Perturb::Slope {
                            accuracy: DEFAULT_ACCURACY,
                            slope_map: Vec::new(),
                        }
                    };
                    let amount = nor.normal.amount;
                    nor.normal = Normal::new(Pattern::new(kind), perturb);
                    // A declared normal's bump size is kept when only the pattern changes.
                    if amount != 0.0 {
                        nor.normal.amount = amount;
                    }
                    if let Some(e) = bump_size {
                        nor.normal.amount = self.float(ctx, e)?;
                    }
                    nor.span = self.span(ctx, prop.pos);
                }
                ("bump_size", PropValue::Expr(e)) => nor.normal.amount = self.float(ctx, e)?,
                ("accuracy", PropValue::Expr(e)) => {
                    let v = self.float(ctx, e)?;
                    if !(v > 0.0 && v.is_finite()) {
                        return Err(self.err(
                            ctx,
                            e.pos,
                            format!("accuracy is the slope's sample spacing and must be positive, found {v}"),
                        ));
                    }
                    accuracy = Some((v, e.pos));
                }
                ("no_bump_scale", _) => nor.normal.bump_scale = false,
                ("normal_map", PropValue::Map(m)) => {
                    let mut entries = Vec::with_capacity(m.len());
                    for (v, nb) in m {
                        let n = self.normal(ctx, nb, None)?;
                        entries.push((*v, placed(n)));
                    }
                    entries.sort_by(|a, b| a.0.total_cmp(&b.0));
                    normal_map = Some(entries);
                }
                ("slope_map", PropValue::Map(m)) => {
                    let mut entries = Vec::with_capacity(m.len());
                    for (v, eb) in m {
                        let e = eb.base.as_ref().unwrap();
                        let hs = match self.eval(ctx, e)? {
                            super::eval::Num::V(c) if c.len() >= 2 => (c[0], c[1]),
                            _ => {
                                return Err(self
                                    .err(
                                        ctx,
                                        e.pos,
                                        "a slope_map entry is `[value <height, slope>]`",
                                    )
                                    .with_hint("e.g. slope_map { [0 <0, 1>] [1 <1, 0>] }"));
                            }
                        };
                        entries.push((*v, hs.0, hs.1));
                    }
                    entries.sort_by(|a, b| a.0.total_cmp(&b.0));
                    slope_map = Some(entries);
                }
                (_, PropValue::Noted) => self.note(ctx, &prop.name, prop.pos),
                (_, PropValue::Unsupported) => self.unsupported(ctx, &prop.name, prop.pos, "")?,
                (name, _) if super::pigment::is_pattern_modifier(name) => {}
                _ => {
                    if let Some(t) = self.transform_prop(ctx, prop)? {
                        tf = t * tf;
                    }
                }
            }
        }
        if let Some(entries) = normal_map {
            if !nor.normal.pattern.is_discrete() {
                nor.normal.perturb = Perturb::Map(entries);
            }
        }
        if let Perturb::Slope {
            accuracy: a,
            slope_map: sm,
        } = &mut nor.normal.perturb
        {
            if let Some((v, _)) = accuracy {
                *a = v;
            }
            if let Some(m) = slope_map {
                *sm = m;
            }
        }
        // The pattern's modifiers (turbulence, waves, frequency, ...), read as a pigment's.
        let mut pp = PovPattern {
            pattern: nor.normal.pattern.clone(),
            entries: Vec::new(),
            transform: DMat4::IDENTITY,
            span: nor.span.clone(),
            image: None,
        };
        self.pattern_modifiers(ctx, &mut pp, &b.props)?;
        nor.normal.pattern = pp.pattern;
        if !nor.normal.amount.is_finite() {
            return Err(Diagnostic::at(&nor.span, "the bump size is not finite"));
        }
        nor.transform = tf * nor.transform;
        self.count_patterns(ctx, b.pos, super::budget::normal(&nor))?;
        Ok(nor)
    }
}

/// A normal as a map entry: its placement folded into its own `to_pattern`.
fn placed(n: Nor) -> Normal {
    let mut e = n.normal;
    e.to_pattern = e.to_pattern * n.transform.inverse();
    e
}

impl W {
    /// A pattern normal as the body of POV's `normal { }`: its pattern, bump size, maps and
    /// modifiers, and its placement as a matrix (`place`: its pattern space → the enclosing
    /// space, POV coordinates).
    pub(super) fn normal_body(&mut self, n: &Normal, place: DMat4, span: &Span) -> Result<String> {
        let p = &n.pattern;
        // `bumps` is bozo's noise with its own normal function; `bozo` as a normal is a slope.
        let name = match (&p.kind, &n.perturb) {
            (Kind::Bozo, Perturb::Own) => "bumps",
            _ => p.name(),
        };
        let mut out = String::from(name);
        if let Kind::Gradient(g) = &p.kind {
            out.push_str(&format!(" <{}, {}, {}>", num(g.x), num(g.y), num(g.z)));
        }
        match &n.perturb {
            Perturb::Map(entries) if p.is_discrete() => {
                let mut items = Vec::new();
                for (_, e) in entries {
                    let body = self.normal_body(e, e.to_pattern.inverse(), span)?;
                    items.push(format!("normal {{ {body} }}"));
                }
                out.push(' ');
                out.push_str(&items.join(", "));
            }
            Perturb::Map(entries) => {
                out.push_str(" normal_map {");
                for (v, e) in entries {
                    let body = self.normal_body(e, e.to_pattern.inverse(), span)?;
                    out.push_str(&format!(" [{} {body}]", num(*v)));
                }
                out.push_str(" }");
            }
            Perturb::Own => {}
            Perturb::Slope {
                accuracy,
                slope_map,
            } => {
                if *accuracy != DEFAULT_ACCURACY {
                    out.push_str(&format!(" accuracy {}", num(*accuracy)));
                }
                if !slope_map.is_empty() {
                    out.push_str(" slope_map {");
                    for (v, h, s) in slope_map {
                        out.push_str(&format!(" [{} <{}, {}>]", num(*v), num(*h), num(*s)));
                    }
                    out.push_str(" }");
                }
            }
        }
        if !matches!(n.perturb, Perturb::Map(_)) {
            out.push_str(&format!(" bump_size {}", num(n.amount)));
        }
        out.push_str(&super::pigment::brick_text(p));
        out.push_str(&super::pigment::modifiers_text(p));
        out.push_str(&format!(" noise_generator {}", p.noise_generator));
        if !n.bump_scale {
            out.push_str(" no_bump_scale");
        }
        finite(span, "the normal's placement", &place.to_cols_array())?;
        let c = [place.x_axis, place.y_axis, place.z_axis, place.w_axis];
        let v: Vec<String> = c.iter().flat_map(|c| [c.x, c.y, c.z]).map(num).collect();
        out.push_str(&format!(" matrix <{}>", v.join(", ")));
        Ok(out)
    }

    /// The `normal { }` line of an IR pattern normal (`to_pattern`: the right-handed world
    /// → its top space).
    pub(super) fn normal_text(
        &mut self,
        n: &Normal,
        to_pattern: &DMat4,
        span: &Span,
    ) -> Result<String> {
        let flip = DMat4::from_scale(DVec3::new(1.0, 1.0, -1.0));
        let place = flip * (n.to_pattern * *to_pattern).inverse();
        let mut top = n.clone();
        top.to_pattern = DMat4::IDENTITY;
        Ok(format!(
            "  normal {{ {} }}\n",
            self.normal_body(&top, place, span)?
        ))
    }
}
