//! Materials both ways: POV's pigment, finish, texture, interior and material blocks are
//! read into POV values and lowered to one IR BSDF (plus an area emitter for a glowing
//! finish); the writer turns each IR BSDF into pigment, finish and interior text. The
//! mapping is described in the module documentation of `format::pov`.

use super::ast::*;
use super::eval::{Ctx, Lowerer, Value};
use super::pigment::{Pig, PovPattern, map_average, pattern_average};
use super::write::{W, finite, num, rgbs, spectrum_srgb};
use crate::diag::{Diagnostic, Result, Span};
use crate::ir::{self, Bsdf, Ior, SpectrumDesc};
use crate::pattern::Kind;
use crate::spectral::Spectrum;
use glam::DMat4;

// ---------------------------------------------------------------------------------------
// Reading
// ---------------------------------------------------------------------------------------

/// POV-Ray's default `diffuse`.
pub const DEFAULT_DIFFUSE: f64 = 0.6;

impl Tex {
    /// Moves the texture's pattern by `m` (a transform written after the texture).
    pub(super) fn transform(&mut self, m: DMat4) {
        if let Some(p) = self.pigment.as_mut() {
            p.transform(m);
        }
        if let Some(n) = self.normal.as_mut() {
            n.transform(m);
        }
    }

    /// The texture seen from a frame placed by `m` (None when it has no pattern or normal,
    /// which no transform changes).
    pub(super) fn placed(&self, m: DMat4) -> Option<Tex> {
        let patterned = self.pigment.as_ref().is_some_and(|p| p.pattern.is_some());
        if !patterned && self.normal.is_none() {
            return None;
        }
        let mut t = self.clone();
        t.transform(m);
        Some(t)
    }
}

/// A finish: what of it was written (None: POV's default).
#[derive(Clone, Debug, Default)]
pub(super) struct Fin {
    pub(super) ambient: Option<[f64; 3]>,
    pub(super) emission: Option<[f64; 3]>,
    pub(super) diffuse: Option<f64>,
    pub(super) highlights: Option<Span>,
    pub(super) reflection: Option<[f64; 3]>,
    pub(super) metallic: Option<f64>,
    /// `conductor "Au"`: one of Mitsuba's conductor presets (spektral extension).
    pub(super) conductor: Option<String>,
    /// `fluorescent "dye.bfc"` or `fluorescent { ... }` (spektral extension): the XML
    /// `fluorescent` bsdf; like `conductor` it replaces the pigment and the other items.
    pub(super) fluorescent: Option<Box<ir::Fluorescence>>,
}

/// A texture: pigment, normal and finish.
#[derive(Clone, Debug, Default)]
pub(super) struct Tex {
    pub(super) pigment: Option<Pig>,
    pub(super) normal: Option<super::normal::Nor>,
    pub(super) finish: Fin,
}

/// An interior: the index of refraction (a number or a catalogue glass) and dispersion.
#[derive(Clone, Debug, Default)]
pub(super) struct Int {
    pub(super) ior: Option<f64>,
    /// `ior "N-BK7"`: a catalogue glass (spektral extension); it replaces a numeric ior.
    pub(super) glass: Option<String>,
    pub(super) dispersion: Option<(f64, Span)>,
    /// `media { ... }`: the medium inside the object.
    pub(super) media: Option<Box<crate::ir::Medium>>,
}

/// A material: texture and interior.
#[derive(Clone, Debug, Default)]
pub(super) struct Mat {
    pub(super) texture: Option<Tex>,
    pub(super) interior: Option<Int>,
}

impl<'o> Lowerer<'o> {
    /// The declared value a block starts from (`finish { F_Name … }`): `None` when the block
    /// names none; an error worded with `what` ("a finish") when the name is undeclared or
    /// of another kind. `pick` takes the value out of its kind.
    fn block_base<T>(
        &self,
        ctx: &Ctx,
        b: &Block,
        what: &str,
        pick: fn(Value) -> Option<T>,
    ) -> Result<Option<T>> {
        let Some(e) = &b.base else {
            return Ok(None);
        };
        match self.ident_value(ctx, e)? {
            Some(v) => {
                let k = v.kind();
                pick(v)
                    .map(Some)
                    .ok_or_else(|| self.err(ctx, e.pos, format!("expected {what}, found a {k}")))
            }
            None => Err(self.err(ctx, e.pos, format!("expected {what} name"))),
        }
    }

    pub(super) fn finish(&mut self, ctx: &Ctx, b: &Block, base: Fin) -> Result<Fin> {
        let mut f = base;
        if let Some(u) = self.block_base(ctx, b, "a finish", |v| match v {
            Value::Finish(u) => Some(u),
            _ => None,
        })? {
            f = u;
        }
        for p in &b.props {
            let span = self.span(ctx, p.pos);
            match (p.name.as_str(), &p.value) {
                ("ambient", PropValue::Expr(e)) => f.ambient = Some(self.colour3(ctx, e)?),
                ("emission", PropValue::Expr(e)) => f.emission = Some(self.colour3(ctx, e)?),
                ("diffuse", PropValue::Expr(e)) => f.diffuse = Some(self.float(ctx, e)?),
                (
                    "specular" | "phong" | "roughness" | "phong_size" | "brilliance",
                    PropValue::Expr(e),
                ) => {
                    let v = self.float(ctx, e)?;
                    if matches!(p.name.as_str(), "specular" | "phong") && v > 0.0 {
                        f.highlights = Some(span);
                    }
                }
                ("metallic", PropValue::Flag) => f.metallic = Some(1.0),
                ("metallic", PropValue::Expr(e)) => f.metallic = Some(self.float(ctx, e)?),
                ("reflection", PropValue::Expr(e)) => f.reflection = Some(self.colour3(ctx, e)?),
                ("reflection", PropValue::Block(rb)) => {
                    let first = rb.base.as_ref().unwrap();
                    f.reflection = Some(self.colour3(ctx, first)?);
                    for q in &rb.props {
                        match (q.name.as_str(), &q.value) {
                            ("metallic", PropValue::Flag) => f.metallic = Some(1.0),
                            ("metallic", PropValue::Expr(e)) => {
                                f.metallic = Some(self.float(ctx, e)?)
                            }
                            (name, PropValue::Expr(e)) => {
                                self.eval(ctx, e)?;
                                let s = self.span(ctx, q.pos);
                                self.warn(&s, format!("reflection {name} is parsed and has no effect (the mirror uses the first reflection colour)"));
                            }
                            _ => {}
                        }
                    }
                }
                ("conductor", PropValue::Expr(e)) => {
                    let name = self.catalogue_name(ctx, e, "conductor")?;
                    if crate::spectral::metals::mitsuba_preset(&name).is_none() {
                        return Err(self
                            .err(ctx, e.pos, format!("unknown conductor \"{name}\""))
                            .with_hint(format!(
                                "known: {}",
                                crate::spectral::metals::mitsuba_preset_names().join(", ")
                            )));
                    }
                    f.conductor = Some(name);
                    f.fluorescent = None;
                }
                ("fluorescent", PropValue::Expr(e)) => {
                    f.fluorescent = Some(Box::new(self.fluorescent_file(ctx, e)?));
                    f.conductor = None;
                }
                ("fluorescent", PropValue::Block(fb)) => {
                    f.fluorescent = Some(Box::new(self.fluorescent_model(ctx, fb)?));
                    f.conductor = None;
                }
                ("conserve_energy", _) => {}
                (_, PropValue::Noted) => self.note(ctx, &p.name, p.pos),
                (_, PropValue::Unsupported) => self.unsupported(ctx, &p.name, p.pos, "")?,
                _ => {}
            }
        }
        Ok(f)
    }

    pub(super) fn texture(&mut self, ctx: &Ctx, b: &Block, base: Option<Tex>) -> Result<Tex> {
        // A new texture starts as a copy of the `#default` one, as in POV-Ray.
        let mut t = base.unwrap_or_else(|| self.default.clone().unwrap_or_default());
        if let Some(u) = self.block_base(ctx, b, "a texture", |v| match v {
            Value::Texture(u) => Some(u),
            _ => None,
        })? {
            t = u;
        }
        // A pattern picking between textures: its keyword (with gradient's vector), then
        // its textures (listed after it, or a texture_map).
        let mut picker: Option<(&str, &PropValue, Pos)> = None;
        let mut textures: Option<(Vec<(f64, Tex)>, Pos)> = None;
        let mut tf = DMat4::IDENTITY;
        let mut layers = Vec::new();
        for p in &b.props {
            match (p.name.as_str(), &p.value) {
                // The layers over this one, of a declared layered texture.
                ("texture", PropValue::Block(lb)) => layers.push((lb, p.pos)),
                ("pigment", PropValue::Block(pb)) => {
                    let old = t.pigment.take();
                    t.pigment = Some(self.pigment(ctx, pb, old)?);
                }
                ("finish", PropValue::Block(fb)) => {
                    let old = std::mem::take(&mut t.finish);
                    t.finish = self.finish(ctx, fb, old)?;
                }
                ("normal", PropValue::Block(nb)) => {
                    let old = t.normal.take();
                    t.normal = Some(self.normal(ctx, nb, old)?);
                }
                (name, v)
                    if name == "texture_map"
                        || super::grammar::is_pattern(name)
                        || name == "checker" =>
                {
                    if name != "texture_map" {
                        picker = Some((name, v, p.pos));
                    }
                    if let PropValue::Map(m) = v {
                        if !m.is_empty() {
                            let mut entries = Vec::with_capacity(m.len());
                            for (k, (v, tb)) in m.iter().enumerate() {
                                let tx = self.texture(ctx, tb, None)?;
                                // Listed textures of a discrete pattern sit at 0, 1, 2.
                                let v = if name == "texture_map" { *v } else { k as f64 };
                                entries.push((v, tx));
                            }
                            entries.sort_by(|a, b| a.0.total_cmp(&b.0));
                            textures = Some((entries, p.pos));
                        }
                    }
                }
                ("tiles", PropValue::Block(tb)) => {
                    picker = Some(("checker", &p.value, p.pos));
                    textures = Some((self.tiles(ctx, tb)?, p.pos));
                }
                (_, PropValue::Noted) => self.note(ctx, &p.name, p.pos),
                (_, PropValue::Unsupported) => self.unsupported(ctx, &p.name, p.pos, "")?,
                _ => {
                    if let Some(m) = self.transform_prop(ctx, p)? {
                        tf = m * tf;
                    }
                }
            }
        }
        if let Some((entries, map_pos)) = textures {
            let span = self.span(ctx, map_pos);
            let (name, v, pos) = picker.unwrap_or(("texture_map", &PropValue::Flag, map_pos));
            let kind = match name {
                "checker" => Some(Kind::Checker),
                "texture_map" => None,
                _ => self.pattern_kind(ctx, name, v)?,
            };
            let pigs: Vec<(f64, Pig)> = entries
                .iter()
                .map(|(v, tx)| (*v, tx.pigment.clone().unwrap_or_default()))
                .collect();
            let normals: Vec<(f64, Option<super::normal::Nor>)> = entries
                .iter()
                .map(|(v, tx)| (*v, tx.normal.clone()))
                .collect();
            let mut first = entries.into_iter().next().map(|e| e.1).unwrap_or_default();
            match kind {
                Some(k) => {
                    let mut pp = PovPattern {
                        pattern: crate::pattern::Pattern::new(k),
                        entries: pigs,
                        transform: DMat4::IDENTITY,
                        span: self.span(ctx, pos),
                        image: None,
                    };
                    self.pattern_modifiers(ctx, &mut pp, &b.props)?;
                    // The textures' normals follow the same pattern.
                    first.normal = super::normal::texture_map_normal(&pp, &normals);
                    let colour = pattern_average(&pp);
                    first.pigment = Some(Pig {
                        colour,
                        spectrum: None,
                        pattern: Some(Box::new(pp)),
                    });
                    self.warn(&span, "the textures' pigments are blended by the pattern; their finishes are the first texture's (spektral holds one finish per object)");
                }
                None => {
                    let colour = map_average(&pigs);
                    first.pigment = Some(Pig {
                        colour,
                        ..Pig::default()
                    });
                    self.warn(&span, format!("texture pattern `{name}` is rendered as its first texture with the map's average colour (spektral does not evaluate this pattern)"));
                }
            }
            t = first;
        }
        t.transform(tf);
        for (lb, pos) in layers {
            let top = self.texture(ctx, lb, None)?;
            let span = self.span(ctx, pos);
            t = self.layer(t, top, &span);
        }
        let size = t
            .pigment
            .as_ref()
            .map(super::budget::pigment)
            .unwrap_or_default();
        self.count_patterns(ctx, b.pos, size)?;
        if let Some(n) = &t.normal {
            self.count_patterns(ctx, b.pos, super::budget::normal(n))?;
        }
        Ok(t)
    }

    /// The two textures of `tiles { texture { … } tile2 texture { … } }` at the checker's
    /// values 1 and 0 (several textures on one side are layered, as POV-Ray layers them).
    fn tiles(&mut self, ctx: &Ctx, b: &Block) -> Result<Vec<(f64, Tex)>> {
        let mut sides: [Option<Tex>; 2] = [None, None];
        let mut side = 0;
        let mut tile2_pos = None;
        for p in &b.props {
            match (p.name.as_str(), &p.value) {
                ("tile2", _) if tile2_pos.is_none() => {
                    side = 1;
                    tile2_pos = Some(p.pos);
                }
                ("tile2", _) => {
                    return Err(self.err(ctx, p.pos, "`tile2` is given twice in `tiles`"));
                }
                ("texture", PropValue::Block(tb)) => {
                    let tx = self.texture(ctx, tb, None)?;
                    let span = self.span(ctx, p.pos);
                    sides[side] = Some(match sides[side].take() {
                        Some(under) => self.layer(under, tx, &span),
                        None => tx,
                    });
                }
                _ => {}
            }
        }
        let [Some(first), Some(second)] = sides else {
            return Err(self
                .err(
                    ctx,
                    b.pos,
                    "`tiles` needs a texture on each side of `tile2`",
                )
                .with_hint("tiles { texture { T1 } tile2 texture { T2 } }"));
        };
        // POV-Ray shows tile2's texture where `checker T1 T2` shows T1 (measured).
        Ok(vec![(0.0, second), (1.0, first)])
    }

    pub(super) fn interior(&mut self, ctx: &Ctx, b: &Block, base: Option<Int>) -> Result<Int> {
        let mut it = base.unwrap_or_default();
        if let Some(u) = self.block_base(ctx, b, "an interior", |v| match v {
            Value::Interior(u) => Some(u),
            _ => None,
        })? {
            it = u;
        }
        for p in &b.props {
            let span = self.span(ctx, p.pos);
            match (p.name.as_str(), &p.value) {
                ("ior", PropValue::Expr(e)) if matches!(e.kind, ExprKind::Str(_)) => {
                    let name = self.catalogue_name(ctx, e, "ior")?;
                    let Some(g) = crate::spectral::glass::lookup(&name) else {
                        return Err(self
                            .err(ctx, e.pos, format!("unknown glass \"{name}\""))
                            .with_hint("a Schott catalogue name such as \"N-BK7\" (`spektral glass --list`), or a glass of --glass-catalog"));
                    };
                    it.glass = Some(g.name);
                    it.ior = None;
                }
                ("ior", PropValue::Expr(e)) => {
                    it.glass = None;
                    let v = self.float(ctx, e)?;
                    if v <= 0.0 {
                        return Err(self.err(
                            ctx,
                            e.pos,
                            format!("ior must be positive, found {v}"),
                        ));
                    }
                    it.ior = Some(v);
                }
                ("dispersion", PropValue::Expr(e)) => {
                    let v = self.float(ctx, e)?;
                    if v <= 0.0 {
                        return Err(self.err(
                            ctx,
                            e.pos,
                            format!(
                                "dispersion is a ratio of indices and must be positive, found {v}"
                            ),
                        ));
                    }
                    it.dispersion = Some((v, span));
                }
                ("media", PropValue::Block(mb)) => {
                    let m = self.media(ctx, mb)?;
                    if it.media.is_some() {
                        self.warn(&span, "a second media in this interior replaces the first (spektral keeps one medium per interior)");
                    }
                    it.media = Some(Box::new(m));
                }
                (_, PropValue::Unsupported) => self.unsupported(ctx, &p.name, p.pos, "")?,
                (name, PropValue::Expr(e)) => {
                    self.eval(ctx, e)?;
                    if name != "dispersion_samples" {
                        self.warn(
                            &span,
                            format!("interior {name} is parsed and has no effect"),
                        );
                    }
                }
                _ => {}
            }
        }
        Ok(it)
    }

    pub(super) fn material(&mut self, ctx: &Ctx, b: &Block) -> Result<Mat> {
        let mut m = Mat::default();
        if let Some(u) = self.block_base(ctx, b, "a material", |v| match v {
            Value::Material(u) => Some(u),
            _ => None,
        })? {
            m = u;
        }
        for p in &b.props {
            match (p.name.as_str(), &p.value) {
                ("texture", PropValue::Block(tb)) => m.texture = Some(self.texture(ctx, tb, None)?),
                ("interior", PropValue::Block(ib)) => {
                    let old = m.interior.take();
                    m.interior = Some(self.interior(ctx, ib, old)?)
                }
                (_, PropValue::Unsupported) => self.unsupported(ctx, &p.name, p.pos, "")?,
                _ => {
                    if let (Some(t), Some(tx)) = (self.transform_prop(ctx, p)?, m.texture.as_mut())
                    {
                        tx.transform(t);
                    }
                }
            }
        }
        Ok(m)
    }

    /// The BSDF (wrapped in TwoSided, dielectrics aside) and area emitter of a texture and interior.
    pub(super) fn bsdf_of(
        &mut self,
        tex: Option<&Tex>,
        int: Option<&Int>,
        span: &Span,
    ) -> (ir::Bsdf, Option<ir::Emitter>) {
        use ir::SpectrumDesc as S;
        let fluorescent = tex.and_then(|t| t.finish.fluorescent.clone());
        if fluorescent.is_none() && tex.is_none_or(|t| t.pigment.is_none()) {
            self.warn(
                span,
                "an object without a pigment is black (POV-Ray's default pigment)",
            );
        }
        let default = Tex::default();
        let tex = tex.unwrap_or(&default);
        let c = tex.pigment.as_ref().map_or([0.0; 5], |p| p.colour);
        let rgb = [c[0], c[1], c[2]];
        let (f, t) = (c[3].max(0.0), c[4].max(0.0));
        let fin = &tex.finish;
        let k = fin.diffuse.unwrap_or(DEFAULT_DIFFUSE);
        let diffuse = rgb.map(|x| (x * k).max(0.0));
        let max3 = |v: [f64; 3]| v[0].max(v[1]).max(v[2]);
        if fin.highlights.is_some() {
            let s = fin.highlights.clone().unwrap();
            self.warn(
                &s,
                "phong and specular highlights are dropped (the IR has no glossy BSDF)",
            );
        }
        let patterned = tex.pigment.as_ref().and_then(|p| p.pattern.as_deref());
        if let Some(pp) = patterned {
            let diffuse_kept = fluorescent.is_none()
                && fin.conductor.is_none()
                && f + t <= 0.5
                && !fin
                    .reflection
                    .is_some_and(|r| max3(r) > 0.0 && max3(r) >= max3(diffuse));
            if !diffuse_kept {
                self.warn(
                    &pp.span,
                    format!("the `{}` pattern of a glass, mirror or metal is rendered as its average colour (spektral evaluates patterns on diffuse surfaces)", pp.pattern.name()),
                );
            }
        }
        let bsdf = if let Some(f) = fluorescent {
            if tex.pigment.is_some() {
                self.warn(
                    span,
                    "the pigment is not used: a fluorescent finish has its own reflectance (`reflectance` in `fluorescent { }`)",
                );
            }
            ir::Bsdf::Fluorescent(f)
        } else if let Some(name) = &fin.conductor {
            ir::Bsdf::Conductor {
                ior: ir::ConductorIor::Preset(name.clone()),
                specular_reflectance: S::Uniform(1.0),
            }
        } else if f + t > 0.5 {
            let ior = int.and_then(|i| i.ior).unwrap_or(1.0);
            let dispersion = int.and_then(|i| i.dispersion.clone());
            let int_ior = match (int.and_then(|i| i.glass.clone()), dispersion) {
                (Some(glass), d) => {
                    if let Some((_, s)) = d {
                        self.warn(
                            &s,
                            "interior dispersion is ignored: the catalogue glass has its own n(λ)",
                        );
                    }
                    ir::Ior::Glass(glass)
                }
                (None, Some((d, _))) if d != 1.0 => ir::Ior::PovDispersion { ior, dispersion: d },
                _ => ir::Ior::Value(ior),
            };
            let w = f / (f + t);
            let trans = rgb.map(|x| (x * w + (1.0 - w)).clamp(0.0, 1.0));
            ir::Bsdf::Dielectric {
                int_ior,
                ext_ior: ir::Ior::Value(1.0),
                specular_reflectance: S::Uniform(1.0),
                specular_transmittance: S::Rgb(trans),
            }
        } else if let Some(r) = fin
            .reflection
            .filter(|r| max3(*r) > 0.0 && max3(*r) >= max3(diffuse))
        {
            let m = fin.metallic.unwrap_or(0.0);
            let refl = [0, 1, 2].map(|j| (r[j] * (1.0 - m + m * rgb[j])).clamp(0.0, 1.0));
            if max3(diffuse) > 0.0 {
                self.warn(span, "reflection and diffuse together: the IR holds one BSDF per shape, the mirror is kept");
            }
            ir::Bsdf::Conductor {
                ior: ir::ConductorIor::Explicit {
                    eta: S::Uniform(0.0),
                    k: S::Uniform(1.0),
                },
                specular_reflectance: S::Rgb(refl),
            }
        } else {
            if fin.reflection.is_some_and(|r| max3(r) > 0.0) {
                self.warn(span, "a reflection weaker than the diffuse colour is dropped (the IR holds one BSDF per shape)");
            }
            match tex.pigment.as_ref().and_then(|p| p.spectrum.clone()) {
                // A measured reflectance is the reflectance: finish diffuse does not scale it.
                Some(name) => {
                    if fin.diffuse.is_some_and(|k| k != 1.0) {
                        self.warn(span, "finish diffuse does not scale a measured `spectrum` pigment (it is the reflectance)");
                    }
                    ir::Bsdf::Diffuse {
                        reflectance: S::Named(name),
                    }
                }
                None => match tex.pigment.as_ref().and_then(|p| p.pattern.as_deref()) {
                    // The flattening placed the pattern in POV's world.
                    Some(pp) => ir::Bsdf::Diffuse {
                        reflectance: self.pattern_desc(pp, k, DMat4::IDENTITY),
                    },
                    None => {
                        if max3(diffuse) > 1.0 {
                            self.warn(span, "pigment × diffuse is above 1: clamped to 1");
                        }
                        ir::Bsdf::Diffuse {
                            reflectance: S::Rgb(diffuse.map(|x| x.min(1.0))),
                        }
                    }
                },
            }
        };
        let glow = fin.emission.filter(|e| max3(*e) > 0.0).or_else(|| {
            fin.ambient
                .map(|a| [0, 1, 2].map(|j| a[j] * self.ambient_light[j]))
                .filter(|a| max3(*a) > 0.0)
        });
        let emitter = glow.map(|g| ir::Emitter::Area {
            directional: false,
            radiance: S::Rgb([0, 1, 2].map(|j| (rgb[j] * g[j]).max(0.0))),
            span: span.clone(),
        });
        // POV surfaces are two-sided. A dielectric already is (it refracts from both
        // sides); wrapping it would treat every exit as an entry, and Mitsuba refuses a
        // transmissive BSDF inside twosided.
        // A fluorescent surface stays one-sided, as in the XML: the renderer re-radiates
        // only at a top-level `fluorescent` (nested, it is its diagonal reflectance).
        // Closed objects show their outside; planes and discs face the camera.
        let bsdf = match bsdf {
            ir::Bsdf::Dielectric { .. } | ir::Bsdf::Fluorescent(_) => bsdf,
            _ => ir::Bsdf::TwoSided {
                front: Box::new(bsdf.clone()),
                back: Box::new(bsdf),
            },
        };
        // The normal tilts both sides: outside the two-sided wrapper, the back sees the
        // tilted normal turned over (POV-Ray perturbs, then faces the normal to the ray).
        // The flattening placed the normal in POV's world, as the pattern.
        let bsdf = match tex.normal.as_ref().filter(|n| !n.is_flat()) {
            Some(n) if matches!(bsdf, ir::Bsdf::Fluorescent(_)) => {
                self.warn(
                    &n.span,
                    "the normal of a fluorescent finish is left out: the surface is smooth",
                );
                bsdf
            }
            Some(n) => n.wrap(bsdf, DMat4::IDENTITY),
            None => bsdf,
        };
        (bsdf, emitter)
    }
}

// ---------------------------------------------------------------------------------------
// Writing
// ---------------------------------------------------------------------------------------

impl W {
    /// A float parameter of the Disney BSDFs as one number: a checkerboard of two numbers
    /// becomes their mean (with a note); other textures are errors.
    fn disney_float(&mut self, d: &SpectrumDesc, span: &Span, what: &str) -> Result<f64> {
        if let SpectrumDesc::Texture(t) = d {
            if let crate::ir::Texture::Checkerboard {
                color0: SpectrumDesc::Uniform(a),
                color1: SpectrumDesc::Uniform(b),
                ..
            } = &**t
            {
                let m = 0.5 * (a + b);
                self.note(format!(
                    "{span}: {what} is a checkerboard of {} and {}: POV-Ray gets their mean {}",
                    num(*a),
                    num(*b),
                    num(m)
                ));
                return Ok(m);
            }
        }
        Ok(self.rgb(d, span, false, what)?[0])
    }

    /// Pigment, finish and interior text for a shape's BSDF (None = Mitsuba's default).
    pub(super) fn material(&mut self, bsdf: Option<&Bsdf>, span: &Span) -> Result<String> {
        let Some(mut b) = bsdf else {
            return Ok("  pigment { color rgb 0.5 }\n  finish { ambient 0 diffuse 1 }\n".into());
        };
        if let Bsdf::PatternNormal {
            normal,
            to_pattern,
            nested,
            ..
        } = b
        {
            let inner = self.material(Some(nested), span)?;
            return Ok(inner + &self.normal_text(normal, to_pattern, span)?);
        }
        while let Bsdf::TwoSided { front, back } = b {
            if front != back {
                self.note(format!(
                    "{span}: a two-sided BSDF with a different back side: POV-Ray uses the front on both"
                ));
            }
            b = front;
        }
        match b {
            Bsdf::Diffuse {
                reflectance: SpectrumDesc::Texture(t),
            } => self.textured_diffuse(t),
            Bsdf::Mask { nested, .. }
            | Bsdf::BumpMap { nested, .. }
            | Bsdf::NormalMap { nested, .. } => self.nested_only(b, nested, span),
            Bsdf::PatternNormal { .. } => unreachable!("written above"),
            Bsdf::Fluorescent(f) => self.fluorescent(f, span),
            Bsdf::Diffuse { reflectance } => self.diffuse(reflectance, span),
            Bsdf::Conductor {
                ior,
                specular_reflectance,
            } => self.conductor(ior, specular_reflectance, span),
            Bsdf::Dielectric {
                int_ior,
                ext_ior,
                specular_reflectance,
                specular_transmittance,
            } => self.dielectric(
                int_ior,
                ext_ior,
                specular_reflectance,
                specular_transmittance,
                span,
            ),
            Bsdf::RoughConductor {
                ior,
                specular_reflectance,
                ..
            } => self.rough_conductor(ior, specular_reflectance, span),
            Bsdf::RoughDielectric {
                int_ior,
                ext_ior,
                specular_reflectance,
                specular_transmittance,
                ..
            } => self.rough_dielectric(
                int_ior,
                ext_ior,
                specular_reflectance,
                specular_transmittance,
                span,
            ),
            Bsdf::Plastic {
                int_ior,
                ext_ior,
                diffuse_reflectance,
                ..
            } => self.plastic(b, int_ior, ext_ior, diffuse_reflectance, span),
            Bsdf::RoughPlastic {
                int_ior,
                ext_ior,
                diffuse_reflectance,
                ..
            }
            | Bsdf::PolarizedPlastic {
                int_ior,
                ext_ior,
                diffuse_reflectance,
                ..
            } => self.plastic(b, int_ior, ext_ior, diffuse_reflectance, span),
            Bsdf::ThinDielectric {
                int_ior,
                ext_ior,
                specular_transmittance,
                ..
            } => self.thin_dielectric(int_ior, ext_ior, specular_transmittance, span),
            Bsdf::Blend {
                weight,
                first,
                second,
            } => self.blend(weight, first, second, span),
            Bsdf::Polarizer { transmittance, .. }
            | Bsdf::Retarder { transmittance, .. }
            | Bsdf::Circular { transmittance, .. } => {
                self.polarizing(b, transmittance, span)
            }
            Bsdf::Principled(p) => self.principled(p, span),
            Bsdf::PrincipledThin(p) => self.principled_thin(p, span),
            Bsdf::Hair(_) => Err(Diagnostic::at(
                span,
                "Mitsuba's hair BSDF has no POV-Ray counterpart (POV-Ray has no fibre scattering model)",
            )
            .with_hint("give the curves another material before converting to POV-Ray")),
            // No surface: a clear filter with no interior passes light straight on.
            Bsdf::Null => {
                Ok("  pigment { color rgbf 1 }\n  finish { ambient 0 diffuse 0 }\n".into())
            }
            Bsdf::TwoSided { .. } => unreachable!(),
        }
    }

    /// A diffuse BSDF with a textured reflectance: the texture as a pigment.
    fn textured_diffuse(&mut self, t: &ir::Texture) -> Result<String> {
        let pigment = self.texture_pigment(t)?;
        Ok(format!(
            "  pigment {{ {pigment} }}\n  finish {{ ambient 0 diffuse 1 }}\n"
        ))
    }

    /// Documented approximations: POV renders the nested BSDF, without the
    /// cut-outs or the perturbed normals.
    fn nested_only(&mut self, b: &Bsdf, nested: &Bsdf, span: &Span) -> Result<String> {
        let what = match b {
            Bsdf::Mask { .. } => "its opacity",
            Bsdf::BumpMap { .. } => "its height texture",
            _ => "its normal texture",
        };
        let name = format!("{} ({what})", b.plugin_name());
        self.note(format!(
            "{span}: the {name} is dropped; POV-Ray renders the nested BSDF"
        ));
        self.material(Some(nested), span)
    }

    /// diffuse ρ → `pigment { rgb ρ } finish { ambient 0 diffuse 1 }`.
    fn diffuse(&mut self, reflectance: &SpectrumDesc, span: &Span) -> Result<String> {
        let c = self.rgb(reflectance, span, true, "diffuse reflectance")?;
        Ok(format!(
            "  pigment {{ color rgb {} }}\n  finish {{ ambient 0 diffuse 1 }}\n",
            rgbs(c)
        ))
    }

    /// A conductor → a mirror of its normal-incidence reflectance, reduced to linear sRGB.
    fn conductor(
        &mut self,
        ior: &ir::ConductorIor,
        specular_reflectance: &SpectrumDesc,
        span: &Span,
    ) -> Result<String> {
        let (eta, k) = crate::ir::resolve::conductor_curves(ior, span)?;
        let sr = self.curve(specular_reflectance, span)?;
        let mut ls = Vec::new();
        let mut vs = Vec::new();
        for l in (360..=830).step_by(5) {
            let l = l as f32;
            let (n, kk) = (eta.eval_at(l) as f64, k.eval_at(l) as f64);
            let f0 = ((n - 1.0).powi(2) + kk * kk) / ((n + 1.0).powi(2) + kk * kk);
            ls.push(l);
            vs.push((f0 * sr.eval_at(l) as f64) as f32);
        }
        let f0 = Spectrum::pointwise(ls, vs).map_err(|e| Diagnostic::at(span, e))?;
        let c = spectrum_srgb(&f0, true).map(|v| v.clamp(0.0, 1.0));
        finite(span, "conductor reflectance", &c)?;
        self.note(format!(
            "{span}: the conductor becomes a mirror with its normal-incidence reflectance {} (POV-Ray has no conductor Fresnel)",
            rgbs(c)
        ));
        Ok(format!(
            "  pigment {{ color rgb 0 }}\n  finish {{ ambient 0 diffuse 0 reflection {{ rgb {} }} }}\n",
            rgbs(c)
        ))
    }

    /// A dielectric → a filtering pigment, a Fresnel-weighted reflection and its ior.
    fn dielectric(
        &mut self,
        int_ior: &Ior,
        ext_ior: &Ior,
        specular_reflectance: &SpectrumDesc,
        specular_transmittance: &SpectrumDesc,
        span: &Span,
    ) -> Result<String> {
        let mut ior = |i: &Ior| -> Result<f64> {
            Ok(match i {
                Ior::Value(v) => *v,
                Ior::Glass(name) => {
                    let (_, nd) = crate::format::glass_at_d_line(name, span)?;
                    self.note(format!(
                        "{span}: glass {name} becomes its n_d = {nd} (no dispersion)"
                    ));
                    nd
                }
                // POV's own law: written back as it came (below).
                Ior::PovDispersion { ior, .. } => *ior,
            })
        };
        // POV-Ray's `dispersion` is a property of the interior's own index.
        let dispersion = match (int_ior, ext_ior) {
            (Ior::PovDispersion { dispersion, .. }, Ior::Value(e)) if *e == 1.0 => {
                format!(" dispersion {}", num(*dispersion))
            }
            _ => String::new(),
        };
        let n = ior(int_ior)? / ior(ext_ior)?;
        finite(span, "the index of refraction", &[n])?;
        if *ext_ior != Ior::Value(1.0) {
            self.note(format!(
                "{span}: the exterior IOR is folded into a relative IOR {n}"
            ));
        }
        if *specular_reflectance != SpectrumDesc::Uniform(1.0) {
            self.note(format!(
                "{span}: a dielectric's specular_reflectance is dropped (POV's reflection is Fresnel-weighted)"
            ));
        }
        let t = self.rgb(specular_transmittance, span, true, "specular transmittance")?;
        Ok(format!(
            "  pigment {{ color rgbf <{}, {}, {}, 1> }}\n  finish {{ ambient 0 diffuse 0 reflection {{ 0, 1 fresnel 1 }} conserve_energy }}\n  interior {{ ior {}{dispersion} }}\n",
            num(t[0]),
            num(t[1]),
            num(t[2]),
            num(n)
        ))
    }

    /// roughconductor → the smooth conductor (roughness dropped, with a note).
    fn rough_conductor(
        &mut self,
        ior: &ir::ConductorIor,
        specular_reflectance: &SpectrumDesc,
        span: &Span,
    ) -> Result<String> {
        self.note(format!(
            "{span}: roughconductor's roughness is dropped: POV-Ray has no microfacet reflection"
        ));
        let smooth = Bsdf::Conductor {
            ior: ior.clone(),
            specular_reflectance: specular_reflectance.clone(),
        };
        self.material(Some(&smooth), span)
    }

    /// roughdielectric → the smooth dielectric (roughness dropped, with a note).
    fn rough_dielectric(
        &mut self,
        int_ior: &Ior,
        ext_ior: &Ior,
        specular_reflectance: &SpectrumDesc,
        specular_transmittance: &SpectrumDesc,
        span: &Span,
    ) -> Result<String> {
        self.note(format!(
            "{span}: roughdielectric's roughness is dropped: POV-Ray has no microfacet refraction"
        ));
        let smooth = Bsdf::Dielectric {
            int_ior: int_ior.clone(),
            ext_ior: ext_ior.clone(),
            specular_reflectance: specular_reflectance.clone(),
            specular_transmittance: specular_transmittance.clone(),
        };
        self.material(Some(&smooth), span)
    }

    /// plastic, roughplastic → a diffuse pigment under a Fresnel-weighted mirror.
    fn plastic(
        &mut self,
        b: &Bsdf,
        int_ior: &f64,
        ext_ior: &f64,
        diffuse_reflectance: &SpectrumDesc,
        span: &Span,
    ) -> Result<String> {
        let n = int_ior / ext_ior;
        finite(span, "the index of refraction", &[n])?;
        let c = self.rgb(diffuse_reflectance, span, true, "diffuse reflectance")?;
        let what = match b {
            Bsdf::RoughPlastic { .. } | Bsdf::PolarizedPlastic { .. } => {
                format!("{} (roughness dropped)", b.plugin_name())
            }
            _ => b.plugin_name().to_string(),
        };
        self.note(format!(
            "{span}: {what} becomes a diffuse pigment under a Fresnel-weighted mirror of ior {n}; the coating's (1 − F) losses and internal reflections are not modelled"
        ));
        Ok(format!(
            "  pigment {{ color rgb {} }}\n  finish {{ ambient 0 diffuse 1 reflection {{ 0, 1 fresnel on }} }}\n  interior {{ ior {} }}\n",
            rgbs(c),
            num(n)
        ))
    }

    /// thindielectric → a filtering surface with ior 1 and a constant reflection.
    fn thin_dielectric(
        &mut self,
        int_ior: &Ior,
        ext_ior: &Ior,
        specular_transmittance: &SpectrumDesc,
        span: &Span,
    ) -> Result<String> {
        let ior = |i: &Ior| -> Result<f64> {
            Ok(match i {
                Ior::Value(v) => *v,
                Ior::Glass(name) => crate::format::glass_at_d_line(name, span)?.1,
                Ior::PovDispersion { ior, .. } => *ior,
            })
        };
        let n = (ior(int_ior)? / ior(ext_ior)?) as f32;
        finite(span, "the index of refraction", &[n as f64])?;
        let r = crate::optics::thin_reflectance(1.0, n) as f64;
        let t = self.rgb(specular_transmittance, span, true, "specular transmittance")?;
        self.note(format!(
            "{span}: thindielectric becomes a filtering surface with ior 1 (no refraction) and a constant reflection {} (its normal-incidence 2R/(1+R)); POV has no angle-dependent thin-slab reflectance",
            num(r)
        ));
        Ok(format!(
            "  pigment {{ color rgbf <{}, {}, {}, 1> }}\n  finish {{ ambient 0 diffuse 0 reflection {{ {} }} }}\n  interior {{ ior 1 }}\n",
            num(t[0] * (1.0 - r)),
            num(t[1] * (1.0 - r)),
            num(t[2] * (1.0 - r)),
            num(r)
        ))
    }

    /// blendbsdf → the BSDF of the larger weight.
    fn blend(
        &mut self,
        weight: &SpectrumDesc,
        first: &Bsdf,
        second: &Bsdf,
        span: &Span,
    ) -> Result<String> {
        let w = match weight {
            SpectrumDesc::Uniform(v) => v.clamp(0.0, 1.0),
            _ => 0.5,
        };
        let (pick, which) = if w > 0.5 {
            (second, "second")
        } else {
            (first, "first")
        };
        self.note(format!(
            "{span}: blendbsdf (weight {w}) becomes its {which} BSDF: a POV finish cannot mix two materials"
        ));
        self.material(Some(pick), span)
    }

    /// POV-Ray has no polarization: Mitsuba's unpolarized behaviour (a polarizer passes
    /// half the light, a retarder all of it, times the transmittance), as a clear
    /// sheet with that `transmit`.
    fn polarizing(
        &mut self,
        b: &Bsdf,
        transmittance: &SpectrumDesc,
        span: &Span,
    ) -> Result<String> {
        let kind = b.plugin_name();
        let factor = if matches!(b, Bsdf::Polarizer { .. } | Bsdf::Circular { .. }) {
            0.5
        } else {
            1.0
        };
        let t = self.rgb(transmittance, span, true, "transmittance")?;
        let tr = factor * (t[0] + t[1] + t[2]) / 3.0;
        self.note(format!(
            "{span}: bsdf \"{kind}\" becomes a clear sheet transmitting {} (POV-Ray has no polarization)",
            num(tr)
        ));
        Ok(format!(
            "  pigment {{ color rgbt <0, 0, 0, {}> }}\n  finish {{ ambient 0 diffuse 0 }}\n",
            num(tr)
        ))
    }

    /// Documented approximation: the Disney models' diffuse base, a Fresnel mirror
    /// (metallic: tinted, as POV's `metallic`) and their transmission as filter; the
    /// rough, sheen and clearcoat lobes are dropped. Textured parameters are errors.
    fn principled(&mut self, p: &ir::Principled, span: &Span) -> Result<String> {
        let c = self.rgb(&p.base_color, span, true, "principled's base_color")?;
        let num1 = |s: &mut Self, d: &SpectrumDesc, what: &str| s.disney_float(d, span, what);
        let m = num1(self, &p.metallic, "principled's metallic")?.clamp(0.0, 1.0);
        let t = num1(self, &p.spec_trans, "principled's spec_trans")?.clamp(0.0, 1.0);
        let n = match p.ior {
            crate::ir::PrincipledIor::Eta(e) => e,
            crate::ir::PrincipledIor::Specular(v) => crate::optics::eta_from_specular(v),
        };
        finite(span, "the index of refraction", &[n])?;
        let f = (1.0 - m) * t;
        self.note(format!(
            "{span}: principled becomes a diffuse pigment (weight (1 − metallic)(1 − spec_trans)) under a Fresnel mirror of ior {} (metallic {} tints it), filtering {} of the light; roughness, anisotropy, sheen, clearcoat, spec_tint and flatness are dropped (POV-Ray has no microfacet lobes)",
            num(n),
            num(m),
            num(f)
        ));
        Ok(format!(
            "  pigment {{ color rgbf <{}, {}, {}, {}> }}\n  finish {{ ambient 0 diffuse {} reflection {{ {}, 1 fresnel on metallic {} }} conserve_energy }}\n  interior {{ ior {} }}\n",
            num(c[0]),
            num(c[1]),
            num(c[2]),
            num(f),
            num((1.0 - m) * (1.0 - t)),
            num(m),
            num(m),
            num(n)
        ))
    }

    /// principledthin → a filtering sheet (ior 1) with a diffuse share.
    fn principled_thin(&mut self, p: &ir::PrincipledThin, span: &Span) -> Result<String> {
        let c = self.rgb(&p.base_color, span, true, "principledthin's base_color")?;
        let num1 = |s: &mut Self, d: &SpectrumDesc, what: &str| s.disney_float(d, span, what);
        let t = num1(self, &p.spec_trans, "principledthin's spec_trans")?.clamp(0.0, 1.0);
        let dt = (num1(self, &p.diff_trans, "principledthin's diff_trans")? / 2.0).clamp(0.0, 1.0);
        let f = t + (1.0 - t) * dt;
        self.note(format!(
            "{span}: principledthin becomes a filtering sheet (ior 1) passing {} of the light with a diffuse share {}; its specular, sheen and roughness lobes are dropped",
            num(f),
            num((1.0 - t) * (1.0 - dt))
        ));
        Ok(format!(
            "  pigment {{ color rgbf <{}, {}, {}, {}> }}\n  finish {{ ambient 0 diffuse {} }}\n  interior {{ ior 1 }}\n",
            num(c[0]),
            num(c[1]),
            num(c[2]),
            num(f),
            num((1.0 - t) * (1.0 - dt))
        ))
    }
}

pub(super) fn is_black(b: &Bsdf) -> bool {
    match b {
        Bsdf::Diffuse { reflectance } => {
            matches!(
                reflectance,
                SpectrumDesc::Uniform(v) if *v == 0.0
            ) || matches!(reflectance, SpectrumDesc::Rgb(c) if c.iter().all(|v| *v == 0.0))
        }
        Bsdf::TwoSided { front, back } => is_black(front) && is_black(back),
        _ => false,
    }
}
