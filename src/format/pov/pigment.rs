//! Pigments both ways: a POV `pigment` (a colour, a catalogue reflectance, or a pattern
//! with its colour or pigment map, modifiers and placement) read into a `Pig`, and the IR's
//! textures and patterns written back as pigment text. How a pigment becomes a BSDF's
//! reflectance is `material`'s business.

use super::ast::*;
use super::eval::{Ctx, Lowerer, Value};
use super::write::{W, finite, num, rgbs};
use crate::diag::{Diagnostic, Result, Span};
use crate::ir::{self, SpectrumDesc};
use crate::pattern::Kind;
use glam::DMat4;

/// A pigment: its colour <r, g, b, filter, transmit>, or a catalogue reflectance, or a
/// pattern (then `colour` is the pattern's average, which decides glass or not).
#[derive(Clone, Debug, Default)]
pub(super) struct Pig {
    pub(super) colour: [f64; 5],
    /// `spectrum "colorchecker:dark skin"`: a measured reflectance (spektral extension).
    pub(super) spectrum: Option<String>,
    pub(super) pattern: Option<Box<PovPattern>>,
}

/// A procedural pattern of a pigment: the pattern, its entries (a colour map's or pigment
/// map's, or a discrete pattern's list at 0, 1, 2), and where it sits.
#[derive(Clone, Debug)]
pub(super) struct PovPattern {
    pub(super) pattern: crate::pattern::Pattern,
    /// (value, pigment), values ascending; entries may be patterns of their own.
    pub(super) entries: Vec<(f64, Pig)>,
    /// Pattern space → the enclosing space, POV coordinates: the transforms written after
    /// the pattern, then those of the texture and of the object that come after it. A
    /// pigment-map entry's is relative to the outer pattern's space.
    pub(super) transform: DMat4,
    pub(super) span: Span,
    /// An `image_map` in place of the pattern (`pattern` and `entries` then only stand in
    /// for its average colour).
    pub(super) image: Option<Box<PovImage>>,
}

/// POV-Ray's `image_map { [type] "file" map_type N once interpolate N }`.
#[derive(Clone, Debug)]
pub(super) struct PovImage {
    pub(super) path: std::path::PathBuf,
    pub(super) projection: ir::ImageProjection,
    pub(super) once: bool,
    pub(super) interpolate: bool,
}

impl Pig {
    /// Moves the pigment's pattern by `m` (POV space, applied after its own transforms).
    pub(super) fn transform(&mut self, m: DMat4) {
        if let Some(p) = self.pattern.as_mut() {
            p.transform = m * p.transform;
        }
    }
}

/// Modifiers that shape a pattern (read by `pattern_modifiers`).
pub(super) fn is_pattern_modifier(name: &str) -> bool {
    matches!(
        name,
        "turbulence"
            | "octaves"
            | "omega"
            | "lambda"
            | "frequency"
            | "phase"
            | "noise_generator"
            | "ramp_wave"
            | "triangle_wave"
            | "sine_wave"
            | "scallop_wave"
            | "cubic_wave"
            | "poly_wave"
            | "agate_turb"
            | "brick_size"
            | "mortar"
            | "form"
            | "metric"
            | "offset"
            | "solid"
            | "exponent"
            | "control0"
            | "control1"
            | "interior"
            | "exterior"
    )
}

/// The average colour of a map over pattern values 0 to 1 (linear between its entries,
/// constant beyond the first and last).
pub(super) fn map_average(entries: &[(f64, Pig)]) -> [f64; 5] {
    let mut avg = [0.0; 5];
    let Some(first) = entries.first() else {
        return avg;
    };
    let mut add = |w: f64, c: &[f64; 5]| {
        for k in 0..5 {
            avg[k] += w * c[k];
        }
    };
    add(first.0.clamp(0.0, 1.0), &first.1.colour);
    for w in entries.windows(2) {
        let (a, b) = (&w[0], &w[1]);
        let len = (b.0.clamp(0.0, 1.0) - a.0.clamp(0.0, 1.0)).max(0.0);
        let mid: [f64; 5] = std::array::from_fn(|k| 0.5 * (a.1.colour[k] + b.1.colour[k]));
        add(len, &mid);
    }
    let last = entries.last().unwrap();
    add(1.0 - last.0.clamp(0.0, 1.0), &last.1.colour);
    avg
}

/// The mean of a map's colours weighed by their values (`average`), weights of 0 or less
/// counting as none; all-zero weights give black, as a sum over nothing.
pub(super) fn weighted_mean(entries: &[(f64, Pig)]) -> [f64; 5] {
    let mut sum = [0.0; 5];
    let mut total = 0.0;
    for (w, q) in entries {
        let w = w.max(0.0);
        for k in 0..5 {
            sum[k] += w * q.colour[k];
        }
        total += w;
    }
    if total > 0.0 {
        sum.map(|c| c / total)
    } else {
        sum
    }
}

/// A pattern's average colour: a discrete pattern's colours weighed equally, a continuous
/// one's map averaged over 0 to 1.
pub(super) fn pattern_average(pp: &PovPattern) -> [f64; 5] {
    if pp.pattern.is_discrete() {
        let n = pp.entries.len().max(1) as f64;
        let mut avg = [0.0; 5];
        for (_, q) in &pp.entries {
            for k in 0..5 {
                avg[k] += q.colour[k] / n;
            }
        }
        avg
    } else {
        map_average(&pp.entries)
    }
}

/// POV-Ray 3.7's default colours of a pattern given none: checker blue and green, hexagon
/// blue, green and red, brick grey mortar and red brick, agate, bozo, marble, radial,
/// wood and mandel their own maps, every other pattern black to white.
pub(super) fn default_map(p: &crate::pattern::Pattern) -> Vec<(f64, Pig)> {
    let pig = |c: [f64; 3]| Pig {
        colour: [c[0], c[1], c[2], 0.0, 0.0],
        ..Pig::default()
    };
    let m: &[(f64, [f64; 3])] = match p.kind {
        Kind::Checker => &[(0.0, [0.0, 0.0, 1.0]), (1.0, [0.0, 1.0, 0.0])],
        Kind::Hexagon => &[
            (0.0, [0.0, 0.0, 1.0]),
            (1.0, [0.0, 1.0, 0.0]),
            (2.0, [1.0, 0.0, 0.0]),
        ],
        Kind::Brick { .. } => &[(0.0, [0.5, 0.5, 0.5]), (1.0, [0.6, 0.15, 0.15])],
        Kind::Agate { .. } => &[
            (0.0, [1.0, 1.0, 1.0]),
            (0.5, [0.95, 0.75, 0.5]),
            (0.5, [0.9, 0.7, 0.5]),
            (0.6, [0.9, 0.7, 0.4]),
            (0.6, [1.0, 0.7, 0.4]),
            (1.0, [0.6, 0.3, 0.0]),
        ],
        Kind::Bozo => &[
            (0.4, [1.0, 1.0, 1.0]),
            (0.4, [0.0, 1.0, 0.0]),
            (0.6, [0.0, 1.0, 0.0]),
            (0.6, [0.0, 0.0, 1.0]),
            (0.8, [0.0, 0.0, 1.0]),
            (0.8, [1.0, 0.0, 0.0]),
        ],
        Kind::Marble => &[
            (0.0, [0.9, 0.8, 0.8]),
            (0.9, [0.9, 0.08, 0.08]),
            (0.9, [0.0, 0.0, 0.0]),
        ],
        Kind::Radial => &[
            (0.0, [0.0, 1.0, 1.0]),
            (0.333, [1.0, 1.0, 0.0]),
            (0.666, [1.0, 0.0, 1.0]),
            (1.0, [0.0, 1.0, 1.0]),
        ],
        Kind::Wood => &[(0.6, [0.666, 0.312, 0.2]), (0.6, [0.4, 0.1333, 0.066])],
        // mandel of exponent 2 only (julia and the other powers are black to white).
        Kind::Fractal(f) if f.julia.is_none() && f.exponent == 2 => &[
            (0.001, [0.0, 0.0, 0.0]),
            (0.001, [0.0, 1.0, 1.0]),
            (0.012, [1.0, 1.0, 0.0]),
            (0.015, [1.0, 0.0, 1.0]),
            (0.1, [0.0, 1.0, 1.0]),
        ],
        _ => &[(0.0, [0.0, 0.0, 0.0]), (1.0, [1.0, 1.0, 1.0])],
    };
    m.iter().map(|(v, c)| (*v, pig(*c))).collect()
}

impl<'o> Lowerer<'o> {
    pub(super) fn pigment(&mut self, ctx: &Ctx, b: &Block, base: Option<Pig>) -> Result<Pig> {
        let mut p = base.unwrap_or_default();
        if let Some(e) = &b.base {
            match self.ident_value(ctx, e)? {
                Some(Value::Pigment(q)) => p = q,
                Some(Value::Num(_)) | None => {
                    p.colour = self.colour(ctx, e)?;
                    p.pattern = None;
                }
                Some(v) => {
                    let k = v.kind();
                    return Err(self.err(
                        ctx,
                        e.pos,
                        format!("expected a pigment or colour, found a {k}"),
                    ));
                }
            }
        }
        // An unsupported pattern: rendered as its map's average colour (as before patterns).
        let mut unsupported: Option<(String, Pos)> = None;
        let mut pattern_map = false;
        let mut kind: Option<(Kind, Pos)> = None;
        let mut image: Option<(PovImage, Pos)> = None;
        let mut list: Option<Vec<Pig>> = None;
        let mut map: Option<Vec<(f64, Pig)>> = None;
        let mut tf = DMat4::IDENTITY;
        for prop in &b.props {
            match (prop.name.as_str(), &prop.value) {
                ("checker", PropValue::List(l)) => {
                    if l.len() > 2 {
                        return Err(self.err(
                            ctx,
                            l[2].pos,
                            format!("checker takes at most 2 colours, found {}", l.len()),
                        ));
                    }
                    kind = Some((Kind::Checker, prop.pos));
                    list = self.pattern_list(ctx, l)?;
                    unsupported = None;
                }
                ("image_map", PropValue::Block(ib)) => {
                    image = Some((self.image_map(ctx, ib)?, prop.pos));
                    kind = None;
                    list = None;
                    unsupported = None;
                }
                ("pigment_pattern", PropValue::Block(pb)) => {
                    let inner = self.pigment(ctx, pb, None)?;
                    let c = super::pigment_fn::colour_fn(&inner, DMat4::IDENTITY)
                        .map_err(|s| super::pigment_fn::image_in_function(&s))?;
                    kind = Some((Kind::Pigment(std::sync::Arc::new(c)), prop.pos));
                    list = None;
                    unsupported = None;
                }
                ("function", PropValue::Function(f)) => {
                    kind = Some((Kind::Function(f.clone()), prop.pos));
                    list = None;
                    unsupported = None;
                }
                (_, PropValue::Unsupported) => self.unsupported(ctx, &prop.name, prop.pos, "")?,
                (_, PropValue::Noted) => {}
                ("color_map" | "colour_map" | "pigment_map" | "density_map", PropValue::Map(m)) => {
                    let mut entries = Vec::with_capacity(m.len());
                    for (v, eb) in m {
                        let pig = if eb.keyword == "color" {
                            Pig {
                                colour: self.colour(ctx, eb.base.as_ref().unwrap())?,
                                ..Pig::default()
                            }
                        } else {
                            self.pigment(ctx, eb, None)?
                        };
                        entries.push((*v, pig));
                    }
                    // POV-Ray sorts a map's entries by value.
                    entries.sort_by(|a, b| a.0.total_cmp(&b.0));
                    p.colour = map_average(&entries);
                    map = Some(entries);
                    pattern_map = true;
                }
                (name, v) if super::grammar::is_pattern(name) => {
                    match self.pattern_kind(ctx, name, v)? {
                        Some(k) => {
                            // Only the discrete patterns list colours (julia lists its own
                            // arguments).
                            let discrete = crate::pattern::Pattern::new(k.clone()).is_discrete();
                            kind = Some((k, prop.pos));
                            list = match v {
                                PropValue::List(l) if discrete => self.pattern_list(ctx, l)?,
                                _ => None,
                            };
                            unsupported = None;
                        }
                        None => {
                            kind = None;
                            if let PropValue::List(l) = v {
                                // checker-like patterns with their colours listed
                                if !l.is_empty() && name != "julia" && name != "magnet" {
                                    let mut sum = [0.0; 5];
                                    for e in l {
                                        let c = self.colour(ctx, e)?;
                                        for k in 0..5 {
                                            sum[k] += c[k] / l.len() as f64;
                                        }
                                    }
                                    p.colour = sum;
                                    pattern_map = true;
                                }
                            }
                            unsupported = Some((name.to_string(), prop.pos));
                        }
                    }
                }
                ("quick_color" | "quick_colour", PropValue::Expr(e)) => {
                    self.colour(ctx, e)?;
                }
                ("spectrum", PropValue::Expr(e)) => {
                    let name = self.catalogue_name(ctx, e, "spectrum")?;
                    if crate::spectral::named::lookup(&name).is_none() {
                        return Err(self
                            .err(ctx, e.pos, format!("unknown spectrum \"{name}\""))
                            .with_hint("colorchecker:<patch> (1–24 or a name such as \"dark skin\"), or a CIE illuminant; see grammar/pov.ebnf"));
                    }
                    // Opaque white stands in for the colour wherever a colour decides (the
                    // reflectance itself is the spectrum).
                    p.colour = [1.0, 1.0, 1.0, 0.0, 0.0];
                    p.spectrum = Some(name);
                    p.pattern = None;
                }
                (name, _) if is_pattern_modifier(name) => {}
                _ => {
                    if let Some(t) = self.transform_prop(ctx, prop)? {
                        tf = t * tf;
                    }
                }
            }
        }
        if let (Some((name, pos)), Some(m)) = (&unsupported, &map) {
            if name == "average" {
                // POV-Ray's `average`: the entries' colours weighed by their values. Exact
                // for plain colours; a patterned entry counts by its average colour.
                let patterned = m.iter().any(|(_, q)| q.pattern.is_some());
                p.colour = weighted_mean(m);
                p.pattern = None;
                if patterned {
                    let span = self.span(ctx, *pos);
                    self.warn(&span, "an `average` of patterned pigments is rendered as the weighted mean of their average colours (spektral does not blend patterns)");
                }
                return Ok(p);
            }
        }
        if let Some((name, pos)) = unsupported {
            p.pattern = None;
            if !pattern_map {
                // POV-Ray's default colour map runs from black to white.
                p.colour = [0.5, 0.5, 0.5, 0.0, 0.0];
            }
            let span = self.span(ctx, pos);
            let c = p.colour;
            self.warn(
                &span,
                format!("pigment pattern `{name}` is rendered as its average colour <{:.3}, {:.3}, {:.3}> (spektral evaluates checker, hexagon, brick, gradient, radial, onion, leopard, bozo, spotted, bumps, dents, granite, wrinkles, marble, wood, agate, ripples, waves, crackle, cells, spiral1, spiral2, quilted, mandel, julia, spherical, boxed, cylindrical and planar)", c[0], c[1], c[2]),
            );
            return Ok(p);
        }
        if let Some((img, pos)) = image {
            // The image's average is unknown until it is read: mid grey stands in for it
            // where an average decides (glass or not, Mitsuba's uniform colour).
            let grey = Pig {
                colour: [0.5, 0.5, 0.5, 0.0, 0.0],
                ..Pig::default()
            };
            p.pattern = Some(Box::new(PovPattern {
                pattern: crate::pattern::Pattern::new(Kind::Gradient(glam::DVec3::X)),
                entries: vec![(0.0, grey)],
                transform: DMat4::IDENTITY,
                span: self.span(ctx, pos),
                image: Some(Box::new(img)),
            }));
        } else if let Some((k, pos)) = kind {
            let pattern = crate::pattern::Pattern::new(k);
            let entries = match (list, map.take()) {
                (Some(l), _) => l
                    .into_iter()
                    .enumerate()
                    .map(|(i, q)| (i as f64, q))
                    .collect(),
                (None, Some(m)) if !pattern.is_discrete() => m,
                _ => default_map(&pattern),
            };
            p.pattern = Some(Box::new(PovPattern {
                pattern,
                entries,
                transform: DMat4::IDENTITY,
                span: self.span(ctx, pos),
                image: None,
            }));
        } else if let (Some(m), Some(pp)) = (map, p.pattern.as_mut()) {
            // A declared pigment's pattern given a new map.
            if !pp.pattern.is_discrete() {
                pp.entries = m;
            }
        }
        if let Some(pp) = p.pattern.as_mut() {
            self.pattern_modifiers(ctx, pp, &b.props)?;
            pp.transform = tf * pp.transform;
            p.colour = pattern_average(pp);
        }
        self.count_patterns(ctx, b.pos, super::budget::pigment(&p))?;
        Ok(p)
    }

    /// `image_map { "file" … }` as read by the grammar (its file found, its settings).
    fn image_map(&mut self, ctx: &Ctx, b: &Block) -> Result<PovImage> {
        let path = match b.base.as_ref().map(|e| &e.kind) {
            Some(ExprKind::Str(s)) => std::path::PathBuf::from(s),
            _ => return Err(self.err(ctx, b.pos, "image_map needs an image file")),
        };
        let mut img = PovImage {
            path,
            projection: ir::ImageProjection::Planar,
            once: false,
            interpolate: false,
        };
        for prop in &b.props {
            match (prop.name.as_str(), &prop.value) {
                ("map_type", PropValue::Expr(e)) => {
                    let t = self.float(ctx, e)?;
                    img.projection = match t as i64 {
                        0 => ir::ImageProjection::Planar,
                        1 => ir::ImageProjection::Spherical,
                        2 => ir::ImageProjection::Cylindrical,
                        5 => ir::ImageProjection::Torus,
                        _ => {
                            return Err(self
                                .err(ctx, e.pos, format!("image_map: map_type {t} is not one spektral projects"))
                                .with_hint("map_type 0 (planar), 1 (spherical), 2 (cylindrical) or 5 (torus)"));
                        }
                    };
                }
                ("interpolate", PropValue::Expr(e)) => {
                    // 2 (bilinear) and 4 (normalised distance) blend; spektral's blend is bilinear.
                    img.interpolate = self.float(ctx, e)? >= 1.0;
                }
                ("once", _) => img.once = true,
                ("gamma", PropValue::Expr(e)) => {
                    self.float(ctx, e)?;
                    let span = self.span(ctx, prop.pos);
                    self.warn(&span, "image_map gamma is left out: the image is decoded as its file says (sRGB for 8-bit images)");
                }
                (name, _) => {
                    let span = self.span(ctx, prop.pos);
                    self.warn(&span, format!("image_map `{name}` is left out (spektral draws the image opaque, by its own colours)"));
                }
            }
        }
        Ok(img)
    }

    /// The IR texture of an image map seen through `to_pattern` (world → its pattern
    /// space), its texels times the finish's diffuse `k`.
    fn image_desc(
        &mut self,
        img: &PovImage,
        k: f64,
        to_pattern: DMat4,
        span: &Span,
    ) -> ir::SpectrumDesc {
        use crate::raster::{TexFilter, TexWrap};
        if img.once && img.projection != ir::ImageProjection::Spherical {
            self.warn(span, "image_map `once`: outside the image POV-Ray is transparent; spektral repeats the image's edge");
        }
        let image = ir::Texture::Bitmap {
            path: img.path.clone(),
            filter: if img.interpolate {
                TexFilter::Bilinear
            } else {
                TexFilter::Nearest
            },
            wrap: if img.once {
                TexWrap::Clamp
            } else {
                TexWrap::Repeat
            },
            raw: false,
            to_uv: glam::DMat3::IDENTITY,
            span: span.clone(),
        };
        ir::SpectrumDesc::Texture(Box::new(ir::Texture::ImageMap {
            image: Box::new(image),
            projection: img.projection,
            to_pattern,
            scale: k.clamp(0.0, 1.0),
            span: span.clone(),
        }))
    }

    /// The pattern a pigment keyword names, or None for one spektral does not evaluate.
    pub(super) fn pattern_kind(
        &mut self,
        ctx: &Ctx,
        name: &str,
        v: &PropValue,
    ) -> Result<Option<Kind>> {
        Ok(Some(match name {
            "gradient" => {
                let PropValue::Expr(e) = v else {
                    return Ok(None);
                };
                let g = self.vec3(ctx, e)?;
                if !(g.is_finite() && g.length() > 0.0) {
                    return Err(self.err(ctx, e.pos, "gradient needs a non-zero direction"));
                }
                // POV-Ray normalises the direction (measured: gradient <1, 0.5, 0> and
                // <2, 0, 0> ramp once per unit along it).
                Kind::Gradient(g.normalize())
            }
            "bozo" | "spotted" | "bumps" => Kind::Bozo,
            "dents" => Kind::Dents,
            "granite" => Kind::Granite,
            "wrinkles" => Kind::Wrinkles,
            "marble" => Kind::Marble,
            "wood" => Kind::Wood,
            "agate" => Kind::Agate { turb: 1.0 },
            "leopard" => Kind::Leopard,
            "onion" => Kind::Onion,
            "radial" => Kind::Radial,
            "ripples" => Kind::Ripples,
            "waves" => Kind::Waves,
            "hexagon" => Kind::Hexagon,
            "crackle" => Kind::Crackle(crate::pattern::cells::Crackle::default()),
            "cells" => Kind::Cells,
            "spiral1" | "spiral2" => {
                let PropValue::Expr(e) = v else {
                    return Ok(None);
                };
                // POV-Ray reads the arms as a short integer.
                let arms = self.float(ctx, e)?;
                if !arms.is_finite() || arms.abs() > 32767.0 {
                    return Err(self.err(
                        ctx,
                        e.pos,
                        format!("{name}: {arms} arms is not a number of arms"),
                    ));
                }
                if name == "spiral1" {
                    Kind::Spiral1(arms.trunc())
                } else {
                    Kind::Spiral2(arms.trunc())
                }
            }
            "quilted" => Kind::Quilted {
                control0: 0.0,
                control1: 1.0,
            },
            "mandel" | "julia" => {
                use crate::pattern::fractal::Fractal;
                let (julia, it) = match (name, v) {
                    ("mandel", PropValue::Expr(e)) => (None, e),
                    ("julia", PropValue::List(l)) if l.len() == 2 => {
                        let c = self.vec3(ctx, &l[0])?;
                        (Some([c.x, c.y]), &l[1])
                    }
                    _ => return Ok(None),
                };
                let n = self.float(ctx, it)?;
                if !(1.0..=1e5).contains(&n) {
                    return Err(self
                        .err(
                            ctx,
                            it.pos,
                            format!("{name}: {n} iterations is not between 1 and 100000 (spektral caps it: every hit runs up to this many steps)"),
                        )
                        .with_hint("e.g. mandel 50"));
                }
                Kind::Fractal(Fractal::new(julia, n as u32))
            }
            "spherical" => Kind::Spherical,
            "boxed" => Kind::Boxed,
            "cylindrical" => Kind::Cylindrical,
            "planar" => Kind::Planar,
            "brick" => Kind::Brick {
                size: glam::DVec3::new(8.0, 3.0, 4.5),
                mortar: 0.5,
            },
            _ => return Ok(None),
        }))
    }

    /// The colours listed after checker, hexagon or brick (None: the pattern's defaults).
    pub(super) fn pattern_list(&mut self, ctx: &Ctx, l: &[Expr]) -> Result<Option<Vec<Pig>>> {
        if l.is_empty() {
            return Ok(None);
        }
        let mut out = Vec::with_capacity(l.len());
        for e in l {
            out.push(match self.ident_value(ctx, e)? {
                Some(Value::Pigment(q)) => q,
                _ => Pig {
                    colour: self.colour(ctx, e)?,
                    ..Pig::default()
                },
            });
        }
        Ok(Some(out))
    }

    /// turbulence, octaves, omega, lambda, frequency, phase, the waves, noise_generator,
    /// agate_turb, brick_size and mortar of a pattern's block.
    pub(super) fn pattern_modifiers(
        &mut self,
        ctx: &Ctx,
        pp: &mut PovPattern,
        props: &[Prop],
    ) -> Result<()> {
        use crate::pattern::{Turbulence, Wave};
        let mut pat = pp.pattern.clone();
        let mut fbm = pat.turbulence.map(|t| t.fbm).unwrap_or_default();
        let mut amount = pat.turbulence.map(|t| t.amount);
        for prop in props {
            let PropValue::Expr(e) = &prop.value else {
                match prop.name.as_str() {
                    "ramp_wave" => pat.wave = Wave::Ramp,
                    "triangle_wave" => pat.wave = Wave::Triangle,
                    "sine_wave" => pat.wave = Wave::Sine,
                    "scallop_wave" => pat.wave = Wave::Scallop,
                    "cubic_wave" => pat.wave = Wave::Cubic,
                    "poly_wave" => pat.wave = Wave::Poly(1.0),
                    "solid" => {
                        if let Kind::Crackle(c) = &mut pat.kind {
                            c.solid = true;
                        }
                    }
                    "interior" | "exterior" => {
                        if let PropValue::List(l) = &prop.value {
                            let max = if prop.name == "interior" { 6.0 } else { 8.0 };
                            let (kind, factor) = match l.as_slice() {
                                [k, f] => (self.float(ctx, k)?, self.float(ctx, f)?),
                                _ => {
                                    return Err(self
                                        .err(
                                            ctx,
                                            prop.pos,
                                            format!("`{}` takes a type and a factor", prop.name),
                                        )
                                        .with_hint(format!("e.g. {} 1, 0.5", prop.name)));
                                }
                            };
                            if !(0.0..=max).contains(&kind) || !factor.is_finite() {
                                return Err(self.err(
                                    ctx,
                                    prop.pos,
                                    format!(
                                        "`{}` type {kind} is not 0 to {max} with a finite factor",
                                        prop.name
                                    ),
                                ));
                            }
                            if let Kind::Fractal(f) = &mut pat.kind {
                                let v = (kind as u8, factor);
                                if prop.name == "interior" {
                                    f.interior = v;
                                } else {
                                    f.exterior = v;
                                }
                            }
                        }
                    }
                    "warp" => {
                        let span = self.span(ctx, prop.pos);
                        self.warn(&span, "`warp { }` is left out: the pattern is evaluated unwarped (spektral reads turbulence given directly in the pattern)");
                    }
                    _ => {}
                }
                continue;
            };
            match prop.name.as_str() {
                "turbulence" => amount = Some(self.vec3(ctx, e)?),
                "octaves" => {
                    let v = self.float(ctx, e)?;
                    if !(v >= 1.0) {
                        return Err(self.err(ctx, e.pos, "octaves must be at least 1"));
                    }
                    // POV-Ray caps octaves at 10.
                    fbm.octaves = v.min(10.0) as u32;
                }
                "omega" => fbm.omega = self.float(ctx, e)?,
                "lambda" => fbm.lambda = self.float(ctx, e)?,
                "frequency" => pat.frequency = self.float(ctx, e)?,
                "phase" => pat.phase = self.float(ctx, e)?,
                "poly_wave" => pat.wave = Wave::Poly(self.float(ctx, e)?),
                "noise_generator" => {
                    let v = self.float(ctx, e)?;
                    if !(1.0..=3.0).contains(&v) {
                        return Err(self.err(ctx, e.pos, "noise_generator is 1, 2 or 3"));
                    }
                    pat.noise_generator = v as u8;
                }
                "agate_turb" => {
                    let v = self.float(ctx, e)?;
                    if let Kind::Agate { turb } = &mut pat.kind {
                        *turb = v;
                    }
                }
                "brick_size" => {
                    let v = self.vec3(ctx, e)?;
                    if !(v.min_element() > 0.0) || !v.is_finite() {
                        return Err(self.err(ctx, e.pos, "brick_size must be positive"));
                    }
                    if let Kind::Brick { size, .. } = &mut pat.kind {
                        *size = v;
                    }
                }
                "mortar" => {
                    let v = self.float(ctx, e)?;
                    if let Kind::Brick { mortar, .. } = &mut pat.kind {
                        *mortar = v;
                    }
                }
                "exponent" => {
                    let v = self.float(ctx, e)?;
                    if !(2.0..=33.0).contains(&v) {
                        return Err(self.err(
                            ctx,
                            e.pos,
                            format!("a fractal's exponent is 2 to 33, found {v}"),
                        ));
                    }
                    if let Kind::Fractal(f) = &mut pat.kind {
                        f.exponent = v as u32;
                    }
                }
                "control0" | "control1" => {
                    let v = self.float(ctx, e)?;
                    if !v.is_finite() {
                        return Err(self.err(
                            ctx,
                            e.pos,
                            format!("quilted's {} must be finite", prop.name),
                        ));
                    }
                    if let Kind::Quilted { control0, control1 } = &mut pat.kind {
                        if prop.name == "control0" {
                            *control0 = v;
                        } else {
                            *control1 = v;
                        }
                    }
                }
                "form" | "metric" | "offset" => {
                    let name = prop.name.as_str();
                    let form = if name == "form" {
                        self.vec3(ctx, e)?
                    } else {
                        glam::DVec3::ZERO
                    };
                    let v = if name == "form" {
                        0.0
                    } else {
                        self.float(ctx, e)?
                    };
                    if !(form.is_finite() && v.is_finite()) {
                        return Err(self.err(
                            ctx,
                            e.pos,
                            format!("crackle's {name} must be finite"),
                        ));
                    }
                    if name == "metric" && !(v > 0.0) {
                        return Err(self
                            .err(ctx, e.pos, format!("crackle's metric must be positive, found {v}"))
                            .with_hint("metric 2 (Euclidean, the default), 1 (Manhattan) or another exponent"));
                    }
                    if let Kind::Crackle(c) = &mut pat.kind {
                        match name {
                            "form" => c.form = form,
                            "metric" => c.metric = v,
                            _ => c.offset = v,
                        }
                    } else {
                        let span = self.span(ctx, prop.pos);
                        self.warn(&span, format!("`{name}` is left out: it shapes only crackle among the patterns spektral evaluates"));
                    }
                }
                _ => {}
            }
        }
        let finite = [fbm.omega, fbm.lambda, pat.frequency, pat.phase]
            .iter()
            .all(|v| v.is_finite())
            && amount.is_none_or(|a| a.is_finite());
        if !finite {
            return Err(Diagnostic::at(
                &pp.span,
                "a modifier of this pattern is not finite",
            ));
        }
        let agate = matches!(pat.kind, Kind::Agate { .. });
        pat.turbulence = match amount {
            Some(a) if a != glam::DVec3::ZERO || agate => Some(Turbulence { amount: a, fbm }),
            None if agate => Some(Turbulence {
                amount: glam::DVec3::ZERO,
                fbm,
            }),
            _ => None,
        };
        pp.pattern = pat;
        Ok(())
    }

    /// The IR texture of a pattern placed by `outer` (POV space), its colours times the
    /// finish's diffuse `k` (clamped to [0, 1]).
    pub(super) fn pattern_desc(
        &mut self,
        pp: &PovPattern,
        k: f64,
        outer: DMat4,
    ) -> ir::SpectrumDesc {
        let abs = outer * pp.transform;
        let flip = DMat4::from_scale(glam::DVec3::new(1.0, 1.0, -1.0));
        if let Some(img) = &pp.image {
            return self.image_desc(img, k, abs.inverse() * flip, &pp.span);
        }
        let mut clamped = false;
        let mut see_through = false;
        let mut map = Vec::with_capacity(pp.entries.len());
        for (v, pig) in &pp.entries {
            let d = match &pig.pattern {
                Some(q) => self.pattern_desc(q, k, abs),
                None => {
                    let c = [0, 1, 2].map(|j| (pig.colour[j] * k).max(0.0));
                    clamped |= c.iter().any(|x| *x > 1.0);
                    see_through |= pig.colour[3] > 0.0 || pig.colour[4] > 0.0;
                    ir::SpectrumDesc::Rgb(c.map(|x| x.min(1.0)))
                }
            };
            map.push((*v, d));
        }
        if clamped {
            self.warn(
                &pp.span,
                "pattern colours times diffuse exceed 1 and are clamped to 1 (a reflectance cannot exceed 1)",
            );
        }
        if see_through {
            self.warn(
                &pp.span,
                "the pattern's filter and transmit are dropped: its colours are drawn opaque (spektral decides glass or not by the pattern's average colour)",
            );
        }
        let avg = pattern_average(pp);
        ir::SpectrumDesc::Texture(Box::new(ir::Texture::Pattern {
            pattern: pp.pattern.clone(),
            to_pattern: abs.inverse() * flip,
            map,
            average: [0, 1, 2].map(|j| (avg[j] * k).clamp(0.0, 1.0)),
            span: pp.span.clone(),
        }))
    }
}

impl W {
    /// A procedural pattern as POV pigment text: the pattern, its colours (a list for
    /// checker, hexagon and brick, else a colour or pigment map), its modifiers and its
    /// placement (relative to `outer`, the enclosing pattern's space → POV world, or the
    /// identity at the top).
    pub(super) fn pattern_pigment(
        &mut self,
        pattern: &crate::pattern::Pattern,
        to_pattern: &DMat4,
        map: &[(f64, SpectrumDesc)],
        outer: DMat4,
        span: &Span,
    ) -> Result<String> {
        use crate::pattern::Kind;
        let flip = DMat4::from_scale(glam::DVec3::new(1.0, 1.0, -1.0));
        // Pattern space → POV world, and relative to the enclosing space.
        let abs = flip * to_pattern.inverse();
        let rel = outer.inverse() * abs;
        let mut out = String::from(pattern.name());
        match &pattern.kind {
            Kind::Gradient(g) => {
                out.push_str(&format!(" <{}, {}, {}>", num(g.x), num(g.y), num(g.z)))
            }
            Kind::Spiral1(arms) | Kind::Spiral2(arms) => out.push_str(&format!(" {}", num(*arms))),
            Kind::Fractal(f) => match f.julia {
                Some([r, i]) => {
                    out.push_str(&format!(" <{}, {}>, {}", num(r), num(i), f.iterations))
                }
                None => out.push_str(&format!(" {}", f.iterations)),
            },
            Kind::Function(_) | Kind::Pigment(_) => {
                return Err(Diagnostic::at(
                    span,
                    format!(
                        "a `{}` pattern cannot be written as POV text (spektral keeps the compiled function, not its source)",
                        pattern.name()
                    ),
                ));
            }
            _ => {}
        }
        let entry = |s: &mut Self, d: &SpectrumDesc| -> Result<String> {
            match d {
                SpectrumDesc::Texture(t) => match &**t {
                    crate::ir::Texture::Pattern {
                        pattern,
                        to_pattern,
                        map,
                        ..
                    } => s.pattern_pigment(pattern, to_pattern, map, abs, span),
                    other => Err(Diagnostic::at(
                        other.span(),
                        format!(
                            "a {} texture inside a pattern has no POV-Ray form",
                            other.plugin()
                        ),
                    )),
                },
                _ => Ok(format!(
                    "color rgb {}",
                    rgbs(s.rgb(d, span, true, "a pattern colour")?)
                )),
            }
        };
        if pattern.is_discrete() {
            let mut items = Vec::new();
            for (_, d) in map {
                if matches!(d, SpectrumDesc::Texture(_)) {
                    return Err(Diagnostic::at(
                        span,
                        format!(
                            "a {} of patterns has no POV-Ray form in spektral's writer",
                            pattern.name()
                        ),
                    ));
                }
                items.push(entry(self, d)?);
            }
            out.push(' ');
            out.push_str(&items.join(", "));
            // POV-Ray reads brick's colours right after the keyword, its sizes after them.
            out.push_str(&brick_text(pattern));
        } else {
            let nested = map
                .iter()
                .any(|(_, d)| matches!(d, SpectrumDesc::Texture(_)));
            out.push_str(if nested {
                " pigment_map {"
            } else {
                " color_map {"
            });
            for (v, d) in map {
                // A pigment map's entries are pigment bodies (a colour or a pattern), a
                // colour map's bare colours.
                let e = entry(self, d)?;
                let e = if nested {
                    e
                } else {
                    e.trim_start_matches("color ").to_string()
                };
                out.push_str(&format!(" [{} {}]", num(*v), e));
            }
            out.push_str(" }");
        }
        out.push_str(&modifiers_text(pattern));
        out.push_str(&format!(" noise_generator {}", pattern.noise_generator));
        finite(span, "the pattern's placement", &rel.to_cols_array())?;
        let c = [rel.x_axis, rel.y_axis, rel.z_axis, rel.w_axis];
        let v: Vec<String> = c.iter().flat_map(|c| [c.x, c.y, c.z]).map(num).collect();
        out.push_str(&format!(" matrix <{}>", v.join(", ")));
        Ok(out)
    }

    /// A diffuse texture as a POV pigment in the object's uv coordinates: a checkerboard
    /// becomes `checker` (Mitsuba's squares are ½ uv wide), a plain bitmap an `image_map`
    /// (v flipped: Mitsuba's v = 0 is the image's top row, POV's its bottom).
    pub(super) fn texture_pigment(&mut self, t: &crate::ir::Texture) -> Result<String> {
        use crate::ir::{TexFilter, TexWrap, Texture};
        let span = t.span().clone();
        let unsupported = |why: &str| {
            Err(Diagnostic::at(
                &span,
                format!("a {} texture {why} has no POV-Ray form", t.plugin()),
            ))
        };
        let out = match t {
            Texture::Checkerboard {
                color0,
                color1,
                to_uv,
                ..
            } => {
                if *to_uv != glam::DMat3::IDENTITY {
                    return unsupported("with a to_uv transform");
                }
                let c0 = self.rgb(color0, &span, true, "checkerboard color0")?;
                let c1 = self.rgb(color1, &span, true, "checkerboard color1")?;
                format!(
                    "uv_mapping checker color rgb {}, color rgb {} scale 0.5",
                    rgbs(c0),
                    rgbs(c1)
                )
            }
            Texture::Bitmap {
                path,
                filter,
                wrap,
                raw,
                to_uv,
                ..
            } => {
                let ext = path
                    .extension()
                    .and_then(|e| e.to_str())
                    .map(|e| e.to_ascii_lowercase());
                let kind = match ext.as_deref() {
                    Some("png") => "png",
                    Some("jpg") | Some("jpeg") => "jpeg",
                    Some("bmp") => "sys",
                    Some("exr") => "exr",
                    _ => return unsupported("of this file type"),
                };
                if *raw || *wrap != TexWrap::Repeat || *to_uv != glam::DMat3::IDENTITY {
                    return unsupported("with raw, a wrap mode other than repeat, or to_uv");
                }
                let interpolate = match filter {
                    TexFilter::Bilinear => " interpolate 2",
                    TexFilter::Nearest => "",
                };
                // Absolute: the .pov may be written elsewhere than the scene.
                let abs = std::fs::canonicalize(path).unwrap_or_else(|_| path.clone());
                let file = abs
                    .to_string_lossy()
                    .replace('\\', "/")
                    .replace('"', "\\\"");
                format!(
                    "uv_mapping image_map {{ {kind} \"{file}\"{interpolate} }} scale <1, -1, 1>"
                )
            }
            Texture::RawConstant { .. } => return unsupported("as a reflectance"),
            Texture::MeshAttribute { .. } => {
                return unsupported("as a reflectance (spektral writes no POV-Ray vertex colours)");
            }
            Texture::Volume { .. } => {
                return unsupported(
                    "(a volume read at world positions; POV-Ray's density files are for media)",
                );
            }
            Texture::Pattern {
                pattern,
                to_pattern,
                map,
                span,
                ..
            } => {
                return self.pattern_pigment(pattern, to_pattern, map, DMat4::IDENTITY, span);
            }
            Texture::ImageMap { .. } => {
                return unsupported("(an image_map read back is not written yet)");
            }
        };
        self.note(format!(
            "{span}: the {} texture is mapped with POV-Ray's uv_mapping, whose uv on spheres and boxes differs from Mitsuba's",
            t.plugin()
        ));
        Ok(out)
    }
}

/// A brick's sizes as POV-Ray writes them after its entries ("" for other patterns).
pub(super) fn brick_text(pattern: &crate::pattern::Pattern) -> String {
    match &pattern.kind {
        Kind::Brick { size, mortar } => format!(
            " brick_size <{}, {}, {}> mortar {}",
            num(size.x),
            num(size.y),
            num(size.z),
            num(*mortar)
        ),
        _ => String::new(),
    }
}

/// What modifies a pattern's value, as POV-Ray writes it after the map: turbulence, agate's
/// own turbulence, and (for the patterns with a continuous value) the wave, frequency and phase.
pub(super) fn modifiers_text(pattern: &crate::pattern::Pattern) -> String {
    use crate::pattern::Wave;
    let mut out = String::new();
    if let Some(t) = &pattern.turbulence {
        let a = t.amount;
        out.push_str(&format!(
            " turbulence <{}, {}, {}> octaves {} omega {} lambda {}",
            num(a.x),
            num(a.y),
            num(a.z),
            t.fbm.octaves,
            num(t.fbm.omega),
            num(t.fbm.lambda)
        ));
    }
    if let Kind::Agate { turb } = pattern.kind {
        out.push_str(&format!(" agate_turb {}", num(turb)));
    }
    match &pattern.kind {
        Kind::Quilted { control0, control1 } => out.push_str(&format!(
            " control0 {} control1 {}",
            num(*control0),
            num(*control1)
        )),
        Kind::Fractal(f) => out.push_str(&format!(
            " exponent {} interior {}, {} exterior {}, {}",
            f.exponent,
            f.interior.0,
            num(f.interior.1),
            f.exterior.0,
            num(f.exterior.1)
        )),
        _ => {}
    }
    if let Kind::Crackle(c) = &pattern.kind {
        out.push_str(&format!(
            " form <{}, {}, {}> metric {} offset {}{}",
            num(c.form.x),
            num(c.form.y),
            num(c.form.z),
            num(c.metric),
            num(c.offset),
            if c.solid { " solid" } else { "" }
        ));
    }
    if !pattern.is_discrete() {
        let wave = match pattern.wave {
            Wave::Ramp => "ramp_wave".to_string(),
            Wave::Triangle => "triangle_wave".to_string(),
            Wave::Sine => "sine_wave".to_string(),
            Wave::Scallop => "scallop_wave".to_string(),
            Wave::Cubic => "cubic_wave".to_string(),
            Wave::Poly(e) => format!("poly_wave {}", num(e)),
        };
        out.push_str(&format!(
            " {wave} frequency {} phase {}",
            num(pattern.frequency),
            num(pattern.phase)
        ));
    }
    out
}
