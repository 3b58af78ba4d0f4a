//! Keyword blocks (rules `camera`, `texture`, `pigment`, `finish`, `interior`, `material`,
//! `transform`, `global_settings`, ... of grammar/pov.ebnf): a table per block of the
//! properties spektral renders and how each is written. A POV-Ray keyword the table does not
//! hold is read over (its braces or values) and recorded as `Unsupported`, so that `eval`
//! reports it located (or, with `skip_unsupported`, warns); a word that is no POV keyword is
//! an error here.

use super::*;
use crate::format::pov::lex::Tok;

#[derive(Clone, Copy)]
pub(super) enum Arg {
    Flag,
    Expr,
    OptExpr,
    Sub(fn(&mut Interp, Pos) -> Result<Block>),
    Transform,
    Reflection,
    List,
    Fluorescent,
    Reflectance,
    /// `color_map { [v colour] ... }` (or a declared map).
    ColorMap,
    /// `pigment_map` / `texture_map { [v body] ... }` (bodies as in `pigment { }`).
    BodyMap(&'static str),
    /// Read over and left out with a note (see `eval::note`).
    Noted,
    /// A pattern inside `texture { }`: its own argument, then the textures it picks
    /// between (`checker texture {..} texture {..}`), as a map.
    TexPattern,
    /// A pattern inside `normal { }`: its own argument, the normals listed after checker,
    /// hexagon or brick, then the bump size.
    NormalPattern,
    /// `clipped_by { objects }` / `bounded_by { objects }`, or the other one's name
    /// (`clipped_by { bounded_by }`).
    Objects,
    /// `function [(params)] { body }` as a pattern.
    Function,
    Unsupported,
}

#[derive(Clone, Copy, PartialEq)]
pub(super) enum Base {
    None,
    /// A declared name of the block's kind may come first.
    Ident,
    /// A declared name or an expression (a colour) may come first.
    Expr,
}

pub(super) const TRANSFORM_PROPS: &[(&str, Arg)] = &[
    ("translate", Arg::Expr),
    ("rotate", Arg::Expr),
    ("scale", Arg::Expr),
    ("matrix", Arg::Expr),
    ("transform", Arg::Transform),
];

pub use super::reserved::is_reserved;

impl Interp {
    /// An evaluated value as a constant syntax node.
    pub(super) fn const_expr(&self, v: Val, pos: Pos) -> Result<Expr> {
        let finite = match &v {
            Val::F(f) => f.is_finite(),
            Val::V(v) => v.iter().all(|f| f.is_finite()),
            _ => true,
        };
        if !finite {
            return Err(self.err(
                pos,
                "this expression is not a finite number (NaN or infinity)",
            ));
        }
        let kind = match v {
            Val::F(f) => ExprKind::Num(f),
            Val::V(v) => ExprKind::Vector(
                v.into_iter()
                    .map(|f| Expr {
                        kind: ExprKind::Num(f),
                        pos,
                    })
                    .collect(),
            ),
            Val::S(s) => ExprKind::Str(s),
            Val::Decl { name, .. } => ExprKind::Ident(name),
            o => return Err(self.err(pos, format!("a {} cannot be used here", o.kind()))),
        };
        Ok(Expr { kind, pos })
    }

    /// An expression, evaluated, as a constant node.
    pub(super) fn expr_node(&mut self, context: &str) -> Result<Expr> {
        let p = self.here()?;
        let declared = matches!(self.peek_word()?, Some(w) if matches!(self.lookup(&w), Some(Val::Decl { .. })));
        if !declared && !self.starts_expr()? {
            let found = match self.peek()? {
                Some(t) => describe(&t.tok),
                None => "the end of the file".into(),
            };
            return Err(self.err(p, format!("expected a value {context}, found {found}")));
        }
        let v = self.value()?;
        self.const_expr(v, p)
    }

    /// Reads a block `{ ... }` after its keyword.
    pub(super) fn block(
        &mut self,
        keyword: &'static str,
        pos: Pos,
        base: Base,
        props: &[(&str, Arg)],
        transforms: bool,
    ) -> Result<Block> {
        self.expect_sym('{', &format!("after `{keyword}`"))?;
        let b = self.block_body(keyword, pos, base, props, transforms)?;
        self.expect_sym('}', &format!("or a property of `{keyword}`"))?;
        Ok(b)
    }

    /// A block's inside (without its braces): for map entries `[v body]` too.
    pub(super) fn block_body(
        &mut self,
        keyword: &'static str,
        pos: Pos,
        base: Base,
        props: &[(&str, Arg)],
        transforms: bool,
    ) -> Result<Block> {
        self.enter(pos)?;
        let base = match base {
            Base::None => None,
            Base::Ident => match self.peek_word()? {
                Some(w) if matches!(self.lookup(&w), Some(Val::Decl { .. } | Val::Arr(_))) => {
                    Some(self.expr_node(&format!("in `{keyword}`"))?)
                }
                _ => None,
            },
            Base::Expr => {
                let is_value = self.starts_expr()?
                    || matches!(self.peek_word()?, Some(w) if matches!(self.lookup(&w), Some(Val::Decl { .. })));
                if is_value {
                    let mut e = self.expr_node(&format!("in `{keyword}`"))?;
                    // `pigment { White filter 0.9 }`: components after a colour name.
                    if let ExprKind::Vector(comps) = &mut e.kind {
                        while let Some(w) = self.peek_word()? {
                            let k = match w.as_str() {
                                "red" => 0,
                                "green" => 1,
                                "blue" => 2,
                                "filter" => 3,
                                "transmit" => 4,
                                _ => break,
                            };
                            self.next()?;
                            let f = self.float_expr()?;
                            while comps.len() < 5 {
                                comps.push(Expr {
                                    kind: ExprKind::Num(0.0),
                                    pos: e.pos,
                                });
                            }
                            comps[k] = Expr {
                                kind: ExprKind::Num(f),
                                pos: e.pos,
                            };
                        }
                    }
                    Some(e)
                } else {
                    None
                }
            }
        };
        let props = self.prop_list(keyword, props, transforms)?;
        self.leave();
        Ok(Block {
            keyword,
            pos,
            base,
            props,
        })
    }

    pub(super) fn prop_list(
        &mut self,
        keyword: &str,
        table: &[(&str, Arg)],
        transforms: bool,
    ) -> Result<Vec<Prop>> {
        let mut props = Vec::new();
        loop {
            let Some(t) = self.peek()? else {
                return Ok(props);
            };
            let pos = t.pos;
            let w = match &t.tok {
                Tok::Sym('}' | ']') => return Ok(props),
                Tok::Word(w) => w.clone(),
                other => {
                    let f = describe(other);
                    return Err(self.err(
                        pos,
                        format!("expected a property of `{keyword}` or `}}`, found {f}"),
                    ));
                }
            };
            let arg = table
                .iter()
                .chain(if transforms { TRANSFORM_PROPS } else { &[] })
                .find(|(n, _)| *n == w)
                .map(|(_, a)| *a);
            // POV-Ray takes a fog's colour anywhere among its properties, with or
            // without `color`: `fog { distance 200 Wheat*.5 }`.
            if arg.is_none() && keyword == "fog" && self.starts_expr()? {
                let value = PropValue::Expr(self.expr_node("in `fog`")?);
                props.push(Prop {
                    name: "color".into(),
                    pos,
                    value,
                });
                continue;
            }
            let arg = match arg {
                Some(a) => a,
                None if is_reserved(&w) && !self.is_declared(&w) => Arg::Unsupported,
                None => {
                    if self.is_declared(&w) {
                        let k = self.lookup(&w).map_or("", |v| v.kind());
                        return Err(self.err(
                            pos,
                            format!("`{w}` (a declared {k}) cannot stand here in `{keyword}`"),
                        ));
                    }
                    if crate::format::pov::colors::lookup(&w).is_some() {
                        return Err(self
                            .err(pos, format!("undefined identifier `{w}`"))
                            .with_hint(format!(
                                "`{w}` is defined in colors.inc: add #include \"colors.inc\""
                            )));
                    }
                    // POV-Ray's keywords are lower case; a capitalised word is a name.
                    if w.starts_with(|c: char| c.is_ascii_uppercase()) {
                        return Err(self
                            .err(pos, format!("undefined identifier `{w}`"))
                            .with_hint(format!("declare it first, e.g. #declare {w} = 1;")));
                    }
                    return Err(self.err(
                        pos,
                        format!("`{w}` is not a property of `{keyword}` in spektral's POV subset"),
                    ));
                }
            };
            self.next()?;
            let value = match arg {
                // `average`'s map entries may leave out their weight (1).
                Arg::BodyMap(kind) if props.iter().any(|p| p.name == "average") => {
                    PropValue::Map(self.body_map(kind, pos, true)?)
                }
                _ => self.prop_value(pos, &w, arg)?,
            };
            props.push(Prop {
                name: w,
                pos,
                value,
            });
        }
    }

    pub(super) fn prop_value(&mut self, pos: Pos, w: &str, arg: Arg) -> Result<PropValue> {
        if w == "slope" && self.peek_sym('{')? {
            // POV-Ray 3.7's `slope { <v> [, lo, hi] [altitude <v> [, lo, hi]] }`: read and
            // checked; the pattern is lowered by name, as `slope <v>` is.
            self.slope_block()?;
            return Ok(PropValue::Flag);
        }
        Ok(match arg {
            Arg::Flag => PropValue::Flag,
            Arg::Expr if w == "matrix" => {
                self.long_vector = true;
                let e = self.expr_node("after `matrix`");
                self.long_vector = false;
                PropValue::Expr(e?)
            }
            Arg::Expr => PropValue::Expr(self.expr_node(&format!("after `{w}`"))?),
            Arg::OptExpr => {
                if self.starts_expr()? {
                    PropValue::Expr(self.expr_node("")?)
                } else {
                    PropValue::Flag
                }
            }
            Arg::Sub(f) => PropValue::Block(f(self, pos)?),
            Arg::Function => {
                let Val::Func(f) = self.function_value(pos)? else {
                    unreachable!("function_value gives a function")
                };
                self.keep_warnings(f.deferred.clone());
                match &f.compiled {
                    Ok(c) => PropValue::Function(c.clone()),
                    Err(e) => return Err(e.clone()),
                }
            }
            Arg::Transform => {
                if let Some(n) = self.peek_word()? {
                    if let Some(Val::Decl { name, .. }) = self.lookup(&n).cloned() {
                        self.next()?;
                        return Ok(PropValue::Ident(name));
                    }
                }
                PropValue::Block(transform(self, pos)?)
            }
            Arg::Reflection => {
                if self.peek_sym('{')? {
                    PropValue::Block(reflection(self, pos)?)
                } else {
                    PropValue::Expr(self.expr_node("after `reflection`")?)
                }
            }
            Arg::List => {
                let mut list = Vec::new();
                while self.starts_expr()?
                    || matches!(self.peek_word()?, Some(w) if matches!(self.lookup(&w), Some(Val::Decl{..})))
                {
                    list.push(self.expr_node("")?);
                    self.eat_sym(',')?;
                }
                PropValue::List(list)
            }
            Arg::Fluorescent => {
                if self.peek_sym('{')? {
                    PropValue::Block(fluorescent(self, pos)?)
                } else {
                    PropValue::Expr(
                        self.expr_node("after `fluorescent` (a quoted BFC file name or `{`)")?,
                    )
                }
            }
            Arg::Reflectance => self.reflectance()?,
            Arg::Unsupported => {
                self.skip_args()?;
                PropValue::Unsupported
            }
            Arg::Noted => {
                self.skip_args()?;
                PropValue::Noted
            }
            Arg::Objects => {
                self.expect_sym('{', &format!("after `{w}`"))?;
                let other = if w == "clipped_by" {
                    "bounded_by"
                } else {
                    "clipped_by"
                };
                if self.peek_word()?.as_deref() == Some(other) {
                    self.next()?;
                    self.expect_sym('}', &format!("after `{other}`"))?;
                    return Ok(PropValue::Ident(other.to_string()));
                }
                let mut objects = Vec::new();
                while let Some(c) = self.peek_word()? {
                    if !super::object::is_object_start(&c) {
                        break;
                    }
                    objects.push(self.object()?);
                }
                self.expect_sym('}', &format!("or an object in `{w}`"))?;
                PropValue::Objects(objects)
            }
            Arg::ColorMap => PropValue::Map(self.color_map(pos)?),
            Arg::TexPattern => {
                // The pattern's own argument (gradient's vector) is kept when a
                // texture_map follows instead of listed textures.
                let mut arg = None;
                match PATTERNS.iter().find(|(n, _)| *n == w).map(|(_, a)| *a) {
                    Some(Arg::Expr) => {
                        arg = Some(self.expr_node(&format!("after `{w}`"))?);
                    }
                    Some(Arg::OptExpr | Arg::List) if self.starts_expr()? => {
                        self.value()?;
                    }
                    _ => {}
                }
                let mut textures = Vec::new();
                while matches!(self.peek_cont()?, Some(Tok::Word(t)) if t == "texture") {
                    let tp = self.next()?.unwrap().pos;
                    textures.push(texture(self, tp)?);
                    self.eat_sym(',')?;
                }
                if let (Some(e), true) = (arg, textures.is_empty()) {
                    return Ok(PropValue::Expr(e));
                }
                let n = textures.len().max(2) as f64 - 1.0;
                PropValue::Map(
                    textures
                        .into_iter()
                        .enumerate()
                        .map(|(k, b)| (k as f64 / n, b))
                        .collect(),
                )
            }
            Arg::BodyMap(kind) => PropValue::Map(self.body_map(kind, pos, false)?),
            Arg::NormalPattern => {
                let mut arg = None;
                if matches!(
                    w,
                    "function" | "pigment_pattern" | "image_pattern" | "bump_map"
                ) {
                    // Patterns with a block of their own (left out where they are lowered).
                    self.skip_braces()?;
                    self.eat_sym(',')?;
                } else if let Some((_, Arg::Expr)) = PATTERNS.iter().find(|(n, _)| *n == w) {
                    arg = Some(self.expr_node(&format!("after `{w}`"))?);
                    self.eat_sym(',')?;
                }
                let mut normals = Vec::new();
                while matches!(self.peek_cont()?, Some(Tok::Word(t)) if t == "normal") {
                    let np = self.next()?.unwrap().pos;
                    normals.push(normal(self, np)?);
                    self.eat_sym(',')?;
                }
                let bump_size = if self.starts_expr()? {
                    Some(self.expr_node(&format!("after `{w}` (its bump size)"))?)
                } else {
                    None
                };
                PropValue::NormalPattern {
                    arg,
                    normals,
                    bump_size,
                }
            }
        })
    }

    /// Reads over an unsupported keyword's arguments: a brace block, or the values that
    /// follow (directives inside still run, as POV-Ray would run them).
    pub(super) fn skip_args(&mut self) -> Result<()> {
        if self.peek_sym('{')? {
            return self.skip_braces();
        }
        while self.starts_expr()? {
            self.value()?;
            self.eat_sym(',')?;
        }
        Ok(())
    }

    pub(super) fn skip_braces(&mut self) -> Result<()> {
        let open = self.expect_sym('{', "")?;
        let mut depth = 1usize;
        loop {
            let Some(t) = self.next()? else {
                return Err(self.err(open, "this `{` is never closed"));
            };
            match t.tok {
                Tok::Sym('{') => depth += 1,
                Tok::Sym('}') => {
                    depth -= 1;
                    if depth == 0 {
                        return Ok(());
                    }
                }
                _ => {}
            }
        }
    }

    /// `{ [v colour] ... }`, `{ [v1, v2 colour colour] ... }` (POV 3.1's form), or
    /// `{ Declared_Map }`.
    pub(super) fn color_map(&mut self, pos: Pos) -> Result<Vec<(f64, Block)>> {
        self.expect_sym('{', "after `color_map`")?;
        let mut out = Vec::new();
        if let Some(w) = self.peek_word()? {
            if let Some(Val::Map(m)) = self.lookup(&w).cloned() {
                self.next()?;
                self.expect_sym('}', "after the colour map's name")?;
                return Ok((*m).clone());
            }
        }
        while self.eat_sym('[')? {
            let p = self.here()?;
            // `[v colour]` or POV 3.1's `[v1 v2 colour1 colour2]`, commas optional.
            let mut vals: Vec<(Val, Pos)> = Vec::new();
            while !self.peek_sym(']')? {
                let vp = self.here()?;
                // `[0.5 <1, 0>]` (a slope map's entry) is a value and a vector, as in
                // POV-Ray, where `<` compares only inside parentheses.
                let no_less = std::mem::replace(&mut self.no_less, true);
                let v = self.value();
                self.no_less = no_less;
                vals.push((v?, vp));
                self.eat_sym(',')?;
                if vals.len() > 4 {
                    break;
                }
            }
            self.expect_sym(']', "after the colour map entry")?;
            let entry = |s: &Interp, v: &(Val, Pos), c: &(Val, Pos)| -> Result<(f64, Block)> {
                let Val::F(f) = v.0 else {
                    return Err(s.err(v.1, "a colour map entry starts with its value (a float)"));
                };
                Ok((
                    f,
                    Block {
                        keyword: "color",
                        pos: p,
                        base: Some(s.const_expr(c.0.clone(), c.1)?),
                        props: Vec::new(),
                    },
                ))
            };
            match vals.len() {
                2 => out.push(entry(self, &vals[0], &vals[1])?),
                4 => {
                    out.push(entry(self, &vals[0], &vals[2])?);
                    out.push(entry(self, &vals[1], &vals[3])?);
                }
                n => return Err(self.err(p, format!("a colour map entry is `[value colour]` (or `[v1 v2 colour1 colour2]`), found {n} values"))),
            }
        }
        self.expect_sym('}', "or `[` in `color_map`")?;
        if out.is_empty() {
            return Err(self.err(pos, "a color_map needs entries `[value colour]`"));
        }
        Ok(out)
    }

    /// `pigment_map { [v pigment_body] ... }`, `texture_map { [v texture_body] ... }`.
    /// `{ [v body] ... }` of a pigment, normal or texture map; with `weights_optional`
    /// (an `average` map) an entry without its value weighs 1.
    fn body_map(
        &mut self,
        kind: &'static str,
        pos: Pos,
        weights_optional: bool,
    ) -> Result<Vec<(f64, Block)>> {
        self.expect_sym('{', &format!("after `{kind}_map`"))?;
        let mut out = Vec::new();
        while self.eat_sym('[')? {
            let p = self.here()?;
            let weighted = !weights_optional || self.entry_has_weight()?;
            let v = if weighted { self.float_expr()? } else { 1.0 };
            self.eat_sym(',')?;
            let b = match kind {
                "pigment" => self.block_body("pigment", p, Base::Expr, &pigment_props(), true)?,
                "normal" => self.block_body("normal", p, Base::Ident, &normal_props(), true)?,
                _ => self.block_body("texture", p, Base::Ident, TEXTURE_PROPS, true)?,
            };
            self.expect_sym(']', "after the map entry")?;
            out.push((v, b));
        }
        self.expect_sym('}', &format!("or `[` in `{kind}_map`"))?;
        if out.is_empty() {
            return Err(self.err(pos, format!("a {kind}_map needs entries `[value ...]`")));
        }
        Ok(out)
    }

    /// Does an `average` map's entry begin with its weight? As in POV-Ray, whatever can
    /// begin an expression is read as the weight; a pattern or a declared pigment cannot.
    fn entry_has_weight(&mut self) -> Result<bool> {
        self.starts_expr()
    }

    /// The inside of `slope { … }`: the slope direction with its optional range, then
    /// optionally `altitude` with its direction and range.
    fn slope_block(&mut self) -> Result<()> {
        self.expect_sym('{', "after `slope`")?;
        self.expr_node("in `slope { }` (the slope direction)")?;
        let mut altitude = false;
        loop {
            self.eat_sym(',')?;
            if self.eat_sym('}')? {
                return Ok(());
            }
            if !altitude && self.peek_word()?.as_deref() == Some("altitude") {
                self.next()?;
                altitude = true;
            }
            self.expr_node("in `slope { }` (a range value, or `altitude <direction>`)")?;
        }
    }

    fn reflectance(&mut self) -> Result<PropValue> {
        if self.peek_word()?.as_deref() != Some("spectrum") {
            return Ok(PropValue::Expr(self.expr_node("after `reflectance`")?));
        }
        self.next()?;
        if !self.peek_sym('{')? {
            let e = self.expr_node("after `spectrum` (a quoted name or `{ <λ, value>, ... }`)")?;
            return Ok(PropValue::List(vec![e]));
        }
        self.next()?;
        let mut points = Vec::new();
        while !self.peek_sym('}')? {
            points.push(self.expr_node("in `spectrum { }` (points `<λ, value>`)")?);
            self.eat_sym(',')?;
        }
        self.expect_sym('}', "after the points of `spectrum { }`")?;
        Ok(PropValue::List(points))
    }

    /// What follows `#declare Name =`.
    pub(super) fn decl_value(&mut self, name: &str) -> Result<Val> {
        let p = self.here()?;
        let Some(w) = self.peek_word()? else {
            return self.value();
        };
        let emit = |s: &mut Interp, kind: &'static str, value: DeclValue| {
            let n = s.emit_name(name);
            s.items.push(Item::Declare {
                name: n.clone(),
                local: false,
                value,
                pos: p,
            });
            Val::Decl { name: n, kind }
        };
        if super::object::is_object_start(&w) {
            let o = self.object()?;
            return Ok(emit(self, "object", DeclValue::Object(o)));
        }
        let block_fn: Option<(&'static str, fn(&mut Interp, Pos) -> Result<Block>)> =
            match w.as_str() {
                "texture" => Some(("texture", texture)),
                "pigment" => Some(("pigment", pigment)),
                "normal" => Some(("normal", normal)),
                "finish" => Some(("finish", finish)),
                "interior" => Some(("interior", interior)),
                "media" => Some(("media", media)),
                "density" => Some(("density", density)),
                "material" => Some(("material", material)),
                "transform" => Some(("transform", transform)),
                "camera" => Some(("camera", super::object::camera)),
                "sky_sphere" => Some(("sky_sphere", sky_sphere)),
                _ => None,
            };
        if let Some((kind, f)) = block_fn {
            self.next()?;
            let mut b = f(self, p)?;
            let layered = |s: &mut Interp| -> Result<bool> {
                Ok(matches!(s.peek_cont()?, Some(Tok::Word(w)) if w == "texture"))
            };
            // A layered texture: the layers on top ride along as `texture` properties of
            // the first, which the lowering lays over it (`layers.rs`).
            while kind == "texture" && layered(self)? {
                let lp = self.here()?;
                self.next()?;
                let layer = texture(self, lp)?;
                b.props.push(Prop {
                    name: "texture".into(),
                    pos: lp,
                    value: PropValue::Block(layer),
                });
            }
            let value = match kind {
                "texture" => DeclValue::Texture(b),
                "pigment" => DeclValue::Pigment(b),
                "normal" => DeclValue::Normal(b),
                "finish" => DeclValue::Finish(b),
                "interior" => DeclValue::Interior(b),
                "media" => DeclValue::Media(b),
                // A density is read as a pigment is (a pattern and its colours).
                "density" => DeclValue::Pigment(b),
                "material" => DeclValue::Material(b),
                "transform" => DeclValue::Transform(b),
                "sky_sphere" => DeclValue::SkySphere(b),
                _ => DeclValue::Camera(b),
            };
            return Ok(emit(self, kind, value));
        }
        match w.as_str() {
            "array" => {
                self.next()?;
                return self.array_value(p);
            }
            "function" => {
                self.next()?;
                return self.function_value(p);
            }
            "color_map" | "colour_map" => {
                self.next()?;
                let m = self.color_map(p)?;
                return Ok(Val::Map(Rc::new(m)));
            }
            "pigment_map" | "normal_map" | "texture_map" | "slope_map" | "density_map" | "fog"
            | "rainbow" | "spline" | "photons" | "light_group" | "material_map"
            | "interior_texture" => {
                // Kinds that only unsupported constructs use: kept by name, an error where used.
                self.next()?;
                let kind: &'static str = KIND_NAMES
                    .iter()
                    .find(|k| **k == w)
                    .copied()
                    .unwrap_or("value");
                self.skip_args()?;
                let n = self.emit_name(name);
                self.items.push(Item::Declare {
                    name: n.clone(),
                    local: false,
                    value: DeclValue::Unsupported {
                        what: kind.to_string(),
                        pos: p,
                    },
                    pos: p,
                });
                return Ok(Val::Decl { name: n, kind });
            }
            _ => {}
        }
        self.value()
    }

    /// `array [n][m]... [ { values } ]` after `array`.
    fn array_value(&mut self, p: Pos) -> Result<Val> {
        let mut dims = Vec::new();
        while self.cont_is('[')? {
            self.next()?;
            if self.peek_sym(']')? {
                return Err(self.err(p, "an array needs its size (`array[N]`)"));
            }
            let dp = self.here()?;
            let n = self.float_expr()?;
            if !(n >= 1.0 && n <= 1e7) {
                return Err(self.err(dp, format!("an array size must be 1 to 10⁷, found {n}")));
            }
            dims.push(n as usize);
            self.expect_sym(']', "after the array size")?;
        }
        if dims.is_empty() {
            return Err(self.err(p, "expected `[` and the array's size after `array`"));
        }
        let total: usize = dims.iter().product();
        if total > 10_000_000 {
            return Err(self.err(p, "this array has more than 10⁷ elements"));
        }
        let mut flat = Vec::new();
        if self.cont_is('{')? {
            self.array_init(&mut flat)?;
            if flat.len() > total {
                return Err(self.err(
                    p,
                    format!(
                        "the array has {total} elements, its initializer {}",
                        flat.len()
                    ),
                ));
            }
        }
        let held =
            super::array::slots_bytes(total) + flat.iter().map(super::array::weight).sum::<usize>();
        if let Err(e) = super::array::fits(held, total) {
            return Err(self.err(p, e).with_hint(
                "an array made in a loop grows without end: check the loop, or reuse one array",
            ));
        }
        Ok(Val::Arr(Rc::new(super::expr::Array::new(dims, flat))))
    }

    /// `{ v, v, ... }` and nested `{ {..}, {..} }`, flattened in order.
    fn array_init(&mut self, out: &mut Vec<Val>) -> Result<()> {
        self.expect_sym('{', "")?;
        loop {
            if self.eat_sym('}')? {
                return Ok(());
            }
            if self.peek_sym('{')? {
                self.array_init(out)?;
            } else {
                let p = self.here()?;
                let w = self.peek_word()?;
                match w {
                    Some(w)
                        if super::object::is_object_start(&w)
                            || matches!(
                                w.as_str(),
                                "texture"
                                    | "pigment"
                                    | "finish"
                                    | "material"
                                    | "interior"
                                    | "normal"
                            ) =>
                    {
                        let v = self.decl_value(&format!("array element {}", out.len()))?;
                        out.push(v);
                    }
                    _ => {
                        let v = self.value()?;
                        let _ = p;
                        out.push(v);
                    }
                }
            }
            if self.eat_sym(',')? {
                continue;
            }
            // POV-Ray takes values without commas between them too: { "a" "b" <1, 2> <3, 4> }.
            let next_value = self.peek_sym('{')?
                || self.starts_expr()?
                || matches!(self.peek_word()?, Some(w) if matches!(self.lookup(&w), Some(Val::Decl { .. })));
            if !next_value {
                self.expect_sym('}', "or `,` in the array's values")?;
                return Ok(());
            }
        }
    }

    /// `function [ (params) ] { body }` after `function`: the body is kept as tokens and
    /// evaluated when called. A pattern or pigment function has no float body.
    pub(super) fn function_value(&mut self, p: Pos) -> Result<Val> {
        let mut params = Vec::new();
        if self.eat_sym('(')? {
            loop {
                match self.next()? {
                    Some(Token {
                        tok: Tok::Sym(')'), ..
                    }) => break,
                    Some(Token {
                        tok: Tok::Sym(','), ..
                    }) => {}
                    Some(Token {
                        tok: Tok::Word(w), ..
                    }) => params.push(w),
                    _ => return Err(self.err(p, "expected the function's parameter names")),
                }
            }
        }
        let open = self.expect_sym('{', "after `function`")?;
        // The body's tokens, raw: a function body is an expression of its own language.
        let mut body = Vec::new();
        let mut depth = 1usize;
        let mut first_raw = self.raw()?;
        if let Some(Token {
            tok: Tok::Word(w),
            pos: wp,
        }) = &first_raw
        {
            if w == "pigment" || w == "pattern" {
                let (w, wp) = (w.clone(), *wp);
                return self.colour_function(params, &w, wp, p);
            }
        }
        loop {
            let Some(t) = (match first_raw.take() {
                Some(t) => Some(t),
                None => self.raw()?,
            }) else {
                return Err(self.err(open, "this function's `{` is never closed"));
            };
            match t.tok {
                Tok::Sym('{') => depth += 1,
                Tok::Sym('}') => {
                    depth -= 1;
                    if depth == 0 {
                        break;
                    }
                }
                _ => {}
            }
            body.push(t);
        }
        let first = match body.first() {
            Some(Token {
                tok: Tok::Word(w), ..
            }) => w.as_str(),
            _ => "",
        };
        let is_float = !matches!(
            first,
            "pigment" | "pattern" | "internal" | "spline" | "transform"
        );
        let compiled = if is_float || first == "internal" {
            self.compile_function(&params, &body, open).map(Arc::new)
        } else {
            Err(self.err(
                p,
                format!("a `function {{ {first} {{ … }} }}` is not in spektral's POV subset"),
            ))
        };
        Ok(Val::Func(Rc::new(super::expr::Function {
            params,
            body: is_float.then(|| Arc::new(body)),
            pos: p,
            compiled,
            colour: None,
            deferred: Vec::new(),
        })))
    }

    /// `#default { texture {..} | pigment {..} | finish {..} | normal {..} }`
    pub(super) fn default_block(&mut self, pos: Pos) -> Result<()> {
        let b = self.block(
            "#default",
            pos,
            Base::None,
            &[
                ("texture", Arg::Sub(texture)),
                ("pigment", Arg::Sub(pigment)),
                ("finish", Arg::Sub(finish)),
                ("normal", Arg::Sub(normal)),
            ],
            false,
        )?;
        self.items.push(Item::Default(b));
        Ok(())
    }
}

const KIND_NAMES: &[&str] = &[
    "normal",
    "color_map",
    "colour_map",
    "pigment_map",
    "normal_map",
    "texture_map",
    "slope_map",
    "density_map",
    "media",
    "density",
    "fog",
    "rainbow",
    "sky_sphere",
    "spline",
    "photons",
    "light_group",
    "material_map",
    "interior_texture",
];

pub fn transform(s: &mut Interp, pos: Pos) -> Result<Block> {
    s.block(
        "transform",
        pos,
        Base::Ident,
        &[("inverse", Arg::Flag)],
        true,
    )
}

const TEXTURE_PROPS: &[(&str, Arg)] = &[
    ("pigment", Arg::Sub(pigment)),
    ("finish", Arg::Sub(finish)),
    ("normal", Arg::Sub(normal)),
    ("texture_map", Arg::BodyMap("texture")),
    ("tiles", Arg::Sub(tiles)),
    ("uv_mapping", Arg::Noted),
];

/// `tiles { texture { … } tile2 texture { … } }`: POV-Ray's older checker of two
/// textures (`format::pov::material` reads it as one).
fn tiles(s: &mut Interp, pos: Pos) -> Result<Block> {
    s.block(
        "tiles",
        pos,
        Base::None,
        &[("texture", Arg::Sub(texture)), ("tile2", Arg::Flag)],
        false,
    )
}

pub fn texture(s: &mut Interp, pos: Pos) -> Result<Block> {
    let mut props: Vec<(&str, Arg)> = TEXTURE_PROPS.to_vec();
    props.push(("checker", Arg::TexPattern));
    for (n, _) in PATTERNS {
        props.push((n, Arg::TexPattern));
    }
    props.extend_from_slice(PATTERN_ARGS);
    for n in PATTERN_MODIFIERS {
        props.push((n, Arg::Noted));
    }
    s.block("texture", pos, Base::Ident, &props, true)
}

/// Pattern modifiers that shape a procedural pattern (`format::pov::material` reads them).
const PATTERN_ARGS: &[(&str, Arg)] = &[
    ("turbulence", Arg::Expr),
    ("octaves", Arg::Expr),
    ("omega", Arg::Expr),
    ("lambda", Arg::Expr),
    ("frequency", Arg::Expr),
    ("phase", Arg::Expr),
    ("noise_generator", Arg::Expr),
    ("ramp_wave", Arg::Flag),
    ("triangle_wave", Arg::Flag),
    ("sine_wave", Arg::Flag),
    ("scallop_wave", Arg::Flag),
    ("cubic_wave", Arg::Flag),
    ("poly_wave", Arg::OptExpr),
    ("agate_turb", Arg::Expr),
    ("brick_size", Arg::Expr),
    ("mortar", Arg::Expr),
    ("form", Arg::Expr),
    ("metric", Arg::Expr),
    ("offset", Arg::Expr),
    ("solid", Arg::Flag),
    ("exponent", Arg::Expr),
    ("control0", Arg::Expr),
    ("control1", Arg::Expr),
];

/// Pattern modifiers of patterns spektral does not evaluate (read and unused: such a
/// pattern is rendered as its average colour).
const PATTERN_MODIFIERS: &[&str] = &[
    "warp",
    "repeat",
    "orientation",
    "accuracy",
    "map_type",
    "once",
    "interpolate",
    "use_index",
    "use_color",
    "use_colour",
    "coords",
    "flip",
    "tolerance",
];

/// Patterns: (name, how its argument is written).
pub const PATTERNS: &[(&str, Arg)] = &[
    ("gradient", Arg::Expr),
    ("bozo", Arg::Flag),
    ("spotted", Arg::Flag),
    ("marble", Arg::Flag),
    ("agate", Arg::Flag),
    ("granite", Arg::Flag),
    ("wood", Arg::Flag),
    ("leopard", Arg::Flag),
    ("onion", Arg::Flag),
    ("crackle", Arg::Flag),
    ("ripples", Arg::Flag),
    ("waves", Arg::Flag),
    ("wrinkles", Arg::Flag),
    ("bumps", Arg::Flag),
    ("dents", Arg::Flag),
    ("radial", Arg::Flag),
    ("spiral1", Arg::Expr),
    ("spiral2", Arg::Expr),
    ("mandel", Arg::Expr),
    ("julia", Arg::List),
    ("magnet", Arg::List),
    ("cells", Arg::Flag),
    ("boxed", Arg::Flag),
    ("cylindrical", Arg::Flag),
    ("spherical", Arg::Flag),
    ("planar", Arg::Flag),
    ("quilted", Arg::Flag),
    ("facets", Arg::Flag),
    ("hexagon", Arg::List),
    ("brick", Arg::List),
    ("square", Arg::List),
    ("triangular", Arg::List),
    ("tiling", Arg::Expr),
    ("pavement", Arg::Flag),
    ("average", Arg::Flag),
    ("slope", Arg::Expr),
    ("aoi", Arg::OptExpr),
    ("cubic", Arg::Flag),
    ("dents", Arg::Flag),
];

const PIGMENT_PROPS: &[(&str, Arg)] = &[
    ("checker", Arg::List),
    ("quick_color", Arg::Expr),
    ("quick_colour", Arg::Expr),
    ("spectrum", Arg::Expr),
    ("color_map", Arg::ColorMap),
    ("colour_map", Arg::ColorMap),
    ("pigment_map", Arg::BodyMap("pigment")),
    ("uv_mapping", Arg::Noted),
    ("function", Arg::Function),
    ("pigment_pattern", Arg::Sub(pigment)),
    ("image_map", Arg::Sub(super::image_map::image_map)),
    // mandel's and julia's `interior TYPE, FACTOR` and `exterior TYPE, FACTOR`.
    ("interior", Arg::List),
    ("exterior", Arg::List),
];

fn pigment_props() -> Vec<(&'static str, Arg)> {
    let mut props: Vec<(&str, Arg)> = PIGMENT_PROPS.to_vec();
    for (n, a) in PATTERNS {
        props.push((n, *a));
    }
    props.extend_from_slice(PATTERN_ARGS);
    for n in PATTERN_MODIFIERS {
        props.push((n, Arg::Noted));
    }
    props
}

pub fn pigment(s: &mut Interp, pos: Pos) -> Result<Block> {
    s.block("pigment", pos, Base::Expr, &pigment_props(), true)
}

/// `density { [Declared] pattern [color_map | density_map] modifiers }` in `media`: a
/// pigment's body (`format::pov::media_density` reads it), its `density_map` entries
/// density bodies as a pigment_map's are pigment bodies.
pub fn density(s: &mut Interp, pos: Pos) -> Result<Block> {
    let mut props = pigment_props();
    props.push(("density_map", Arg::BodyMap("pigment")));
    props.push(("density_file", Arg::Unsupported));
    s.block("density", pos, Base::Expr, &props, true)
}

/// `normal { [Declared] pattern [bump_size] modifiers }` (`format::pov::normal` reads it).
pub fn normal(s: &mut Interp, pos: Pos) -> Result<Block> {
    s.block("normal", pos, Base::Ident, &normal_props(), true)
}

fn normal_props() -> Vec<(&'static str, Arg)> {
    let mut props: Vec<(&str, Arg)> = vec![
        ("checker", Arg::NormalPattern),
        ("function", Arg::NormalPattern),
        ("pigment_pattern", Arg::NormalPattern),
        ("image_pattern", Arg::NormalPattern),
        ("bump_map", Arg::NormalPattern),
        ("bump_size", Arg::Expr),
        ("accuracy", Arg::Expr),
        ("no_bump_scale", Arg::Flag),
        ("normal_map", Arg::BodyMap("normal")),
        ("slope_map", Arg::ColorMap),
        ("uv_mapping", Arg::Noted),
    ];
    for (n, _) in PATTERNS {
        props.push((n, Arg::NormalPattern));
    }
    props.extend_from_slice(PATTERN_ARGS);
    for n in PATTERN_MODIFIERS {
        props.push((n, Arg::Noted));
    }
    props
}

pub fn finish(s: &mut Interp, pos: Pos) -> Result<Block> {
    s.block(
        "finish",
        pos,
        Base::Ident,
        &[
            ("ambient", Arg::Expr),
            ("diffuse", Arg::Expr),
            ("emission", Arg::Expr),
            ("specular", Arg::Expr),
            ("roughness", Arg::Expr),
            ("phong", Arg::Expr),
            ("phong_size", Arg::Expr),
            ("brilliance", Arg::Expr),
            ("metallic", Arg::OptExpr),
            ("reflection", Arg::Reflection),
            ("conserve_energy", Arg::Flag),
            ("conductor", Arg::Expr),
            ("fluorescent", Arg::Fluorescent),
            ("irid", Arg::Noted),
            ("crand", Arg::Noted),
            ("reflection_exponent", Arg::Noted),
            ("specular_albedo", Arg::Noted),
        ],
        false,
    )
}

pub fn fluorescent(s: &mut Interp, pos: Pos) -> Result<Block> {
    s.expect_sym('{', "after `fluorescent`")?;
    let props = s.prop_list(
        "fluorescent",
        &[
            ("excitation", Arg::Expr),
            ("excitation_width", Arg::Expr),
            ("emission", Arg::Expr),
            ("emission_width", Arg::Expr),
            ("quantum_yield", Arg::Expr),
            ("reflectance", Arg::Reflectance),
        ],
        false,
    )?;
    s.expect_sym('}', "or a property of `fluorescent`")?;
    Ok(Block {
        keyword: "fluorescent",
        pos,
        base: None,
        props,
    })
}

pub fn reflection(s: &mut Interp, pos: Pos) -> Result<Block> {
    s.expect_sym('{', "after `reflection`")?;
    let first = s.expr_node("in `reflection { }`")?;
    s.eat_sym(',')?;
    let mut props = Vec::new();
    if s.starts_expr()? {
        let p = s.here()?;
        let e = s.expr_node("")?;
        props.push(Prop {
            name: "max".into(),
            pos: p,
            value: PropValue::Expr(e),
        });
    }
    let mut more = s.prop_list(
        "reflection",
        &[
            ("metallic", Arg::OptExpr),
            ("fresnel", Arg::OptExpr),
            ("falloff", Arg::Expr),
            ("exponent", Arg::Expr),
        ],
        false,
    )?;
    props.append(&mut more);
    s.expect_sym('}', "or a property of `reflection`")?;
    Ok(Block {
        keyword: "reflection",
        pos,
        base: Some(first),
        props,
    })
}

pub fn interior(s: &mut Interp, pos: Pos) -> Result<Block> {
    s.block(
        "interior",
        pos,
        Base::Ident,
        &[
            ("ior", Arg::Expr),
            ("dispersion", Arg::Expr),
            ("dispersion_samples", Arg::Expr),
            ("caustics", Arg::Expr),
            ("fade_distance", Arg::Expr),
            ("fade_power", Arg::Expr),
            ("fade_color", Arg::Expr),
            ("fade_colour", Arg::Expr),
            ("media", Arg::Sub(media)),
        ],
        false,
    )
}

/// `sky_sphere { [declared sky] pigment { ... } emission c transforms }`.
pub fn sky_sphere(s: &mut Interp, pos: Pos) -> Result<Block> {
    s.block(
        "sky_sphere",
        pos,
        Base::Ident,
        &[("pigment", Arg::Sub(pigment)), ("emission", Arg::Expr)],
        true,
    )
}

/// `fog { [colour] fog_type, distance, colour, fog_offset, fog_alt, turbulence ... }`.
pub fn fog(s: &mut Interp, pos: Pos) -> Result<Block> {
    s.block(
        "fog",
        pos,
        Base::Expr,
        &[
            ("fog_type", Arg::Expr),
            ("distance", Arg::Expr),
            ("color", Arg::Expr),
            ("colour", Arg::Expr),
            ("fog_offset", Arg::Expr),
            ("fog_alt", Arg::Expr),
            ("up", Arg::Expr),
            ("turbulence", Arg::Expr),
            ("turb_depth", Arg::Expr),
            ("octaves", Arg::Expr),
            ("omega", Arg::Expr),
            ("lambda", Arg::Expr),
        ],
        true,
    )
}

/// `media { absorption c emission c scattering { type, c ... } density { ... } ... }`
/// (the sampling settings are read and have no meaning for a path tracer).
pub fn media(s: &mut Interp, pos: Pos) -> Result<Block> {
    s.block(
        "media",
        pos,
        Base::Ident,
        &[
            ("absorption", Arg::Expr),
            ("emission", Arg::Expr),
            ("scattering", Arg::Sub(scattering)),
            ("density", Arg::Sub(density)),
            ("method", Arg::Expr),
            ("intervals", Arg::Expr),
            ("samples", Arg::List),
            ("confidence", Arg::Expr),
            ("variance", Arg::Expr),
            ("ratio", Arg::Expr),
            ("jitter", Arg::Expr),
            ("aa_level", Arg::Expr),
            ("aa_threshold", Arg::Expr),
        ],
        true,
    )
}

/// `scattering { type, colour [eccentricity e] [extinction x] }`: the type is the block's
/// base, the colour a `color` property.
pub fn scattering(s: &mut Interp, pos: Pos) -> Result<Block> {
    s.expect_sym('{', "after `scattering`")?;
    let kind = s.expr_node("as the scattering type")?;
    s.expect_sym(',', "between the scattering type and its colour")?;
    let cp = s.here()?;
    let colour = s.expr_node("as the scattering colour")?;
    let mut b = s.block_body(
        "scattering",
        pos,
        Base::None,
        &[("eccentricity", Arg::Expr), ("extinction", Arg::Expr)],
        false,
    )?;
    s.expect_sym('}', "or a property of `scattering`")?;
    b.base = Some(kind);
    b.props.insert(
        0,
        Prop {
            name: "color".into(),
            pos: cp,
            value: PropValue::Expr(colour),
        },
    );
    Ok(b)
}

pub fn material(s: &mut Interp, pos: Pos) -> Result<Block> {
    s.block(
        "material",
        pos,
        Base::Ident,
        &[
            ("texture", Arg::Sub(texture)),
            ("interior", Arg::Sub(interior)),
        ],
        true,
    )
}
