//! Runs a parsed POV-Ray file: the directives in order (`#declare`, `#local`, `#include`),
//! the symbol table they fill, and the expression interpreter (floats, vectors, colours,
//! functions). What it evaluates is lowered by `material`, `camera`, `light` and `object`;
//! `flatten` turns the object tree into the IR scene at the end.

use super::ast::*;
use super::camera::CamVal;
use super::grammar::{Interp, Val};
use super::material::{Fin, Int, Mat, Tex};
use super::object::Obj;
use super::pigment::Pig;
use super::source::{Sources, library_paths};
use super::{Loaded, PovOptions, colors};
use crate::diag::{Diagnostic, Result, Span};
use glam::{DMat4, DVec3};
use std::collections::{HashMap, HashSet};
use std::path::{Path, PathBuf};
use std::sync::Arc;

pub const DEFAULT_FILM_SIZE: (u32, u32) = (320, 240);

pub const MAX_INCLUDE_DEPTH: usize = 32;

// ---------------------------------------------------------------------------------------
// Values
// ---------------------------------------------------------------------------------------

/// An evaluated float or vector (colours are 5-vectors r, g, b, filter, transmit).
#[derive(Clone, Debug, PartialEq)]
pub enum Num {
    F(f64),
    V(Vec<f64>),
}

#[derive(Clone, Debug)]
pub(super) enum Value {
    Num(Num),
    Object(Box<Obj>),
    Texture(Tex),
    Pigment(Pig),
    Normal(super::normal::Nor),
    Finish(Fin),
    Interior(Int),
    Material(Mat),
    Transform(DMat4),
    Camera(Box<CamVal>),
    Media(Box<crate::ir::Medium>),
    /// A declared sky_sphere, as written: lowered where it is used.
    SkySphere(Box<Block>),
    /// A declared normal, color_map, media, ...: kinds only unsupported constructs use.
    Other,
    /// A declaration whose lowering failed: the error is reported where it is used.
    Failed(Box<Diagnostic>),
}

impl Value {
    pub(super) fn kind(&self) -> &'static str {
        match self {
            Value::Num(Num::F(_)) => "float",
            Value::Num(Num::V(_)) => "vector or colour",
            Value::Object(_) => "object",
            Value::Texture(_) => "texture",
            Value::Pigment(_) => "pigment",
            Value::Normal(_) => "normal",
            Value::Finish(_) => "finish",
            Value::Interior(_) => "interior",
            Value::Media(_) => "media",
            Value::SkySphere(_) => "sky_sphere",
            Value::Material(_) => "material",
            Value::Transform(_) => "transform",
            Value::Camera(_) => "camera",
            Value::Other => "declared value of a kind spektral does not render",
            Value::Failed(_) => "declaration with an error",
        }
    }
}

/// The files the scene was read from: positions are located through them.
#[derive(Clone)]
pub(super) struct Ctx {
    /// The main scene file.
    pub(super) file: Arc<PathBuf>,
    pub(super) src: Arc<Sources>,
}

impl Ctx {
    /// The file a position is in (for paths written relative to it).
    pub(super) fn file_of(&self, pos: Pos) -> Arc<PathBuf> {
        self.src.path_of(pos).unwrap_or_else(|| self.file.clone())
    }
}

pub(super) struct Lowerer<'o> {
    pub(super) opts: &'o PovOptions,
    pub(super) warnings: Vec<Diagnostic>,
    pub(super) warned: HashSet<String>,
    pub(super) globals: HashMap<String, Value>,
    /// `#default { texture { ... } }`: the texture of objects that have none.
    pub(super) default: Option<Tex>,
    pub(super) colors_inc: bool,
    pub(super) camera: Option<CamVal>,
    pub(super) objects: Vec<Obj>,
    /// (objects, triangles) built so far, declarations and their copies included.
    pub(super) built: (usize, usize),
    /// Pattern nodes of the pigments, textures and normals lowered so far (`budget.rs`).
    pub(super) pattern_nodes: usize,
    pub(super) ambient_light: [f64; 3],
    /// The medium around the camera (`media` at the top level).
    pub(super) atmosphere: Option<crate::ir::Medium>,
    /// Every `fog`, in the order written (`fog.rs`).
    pub(super) fogs: Vec<crate::ir::Emitter>,
    /// `sky_sphere`: the last one written (as POV-Ray keeps it).
    pub(super) sky: Option<crate::ir::Emitter>,
    /// `background { colour }`: the last one, used when there is no sky_sphere.
    pub(super) background: Option<crate::ir::Emitter>,
    /// The first construct whose light was left out (`dark.rs`).
    pub(super) light_left_out: Option<(Span, String)>,
    pub(super) width: u32,
    pub(super) height: u32,
    pub(super) root: Span,
}

impl<'o> Lowerer<'o> {
    /// A lowerer with nothing declared or built yet.
    pub(super) fn new(opts: &'o PovOptions, colors_inc: bool, root: Span) -> Self {
        Lowerer {
            opts,
            warnings: Vec::new(),
            warned: HashSet::new(),
            globals: HashMap::new(),
            default: None,
            colors_inc,
            camera: None,
            objects: Vec::new(),
            built: (0, 0),
            pattern_nodes: 0,
            ambient_light: [1.0; 3],
            atmosphere: None,
            fogs: Vec::new(),
            sky: None,
            background: None,
            light_left_out: None,
            width: DEFAULT_FILM_SIZE.0,
            height: DEFAULT_FILM_SIZE.1,
            root,
        }
    }
}

/// Loads `text` (read from `path`) into a scene.
pub fn lower(
    text: &str,
    path: &Path,
    defines: &[(String, String)],
    opts: &PovOptions,
) -> Result<Loaded> {
    let file = Arc::new(path.to_path_buf());
    let mut width = DEFAULT_FILM_SIZE.0;
    let mut height = DEFAULT_FILM_SIZE.1;
    let mut floats: Vec<(String, f64)> = Vec::new();
    for (k, v) in defines {
        let bad = || {
            Diagnostic::new(format!(
                "-D {k}={v}: the film size must be a positive whole number"
            ))
        };
        match k.as_str() {
            "width" => width = v.trim().parse().ok().filter(|&w| w > 0).ok_or_else(bad)?,
            "height" => height = v.trim().parse().ok().filter(|&h| h > 0).ok_or_else(bad)?,
            _ => {
                if let Ok(f) = v.trim().parse::<f64>() {
                    if f.is_finite() {
                        floats.push((k.clone(), f));
                    }
                }
            }
        }
    }
    let scene_dir = path.parent().unwrap_or(Path::new("")).to_path_buf();
    let mut interp = Interp::new(library_paths(&opts.library_paths), scene_dir);
    interp.tracer = opts.tracer.clone();
    // POV-Ray's built-in identifiers that depend on the run.
    let globals = &mut interp.scopes[0];
    globals.insert("image_width".into(), Val::F(width as f64));
    globals.insert("image_height".into(), Val::F(height as f64));
    for (k, f) in floats {
        globals.insert(k, Val::F(f));
    }
    let run = interp.run_main(path, text);
    let src = Arc::new(std::mem::take(&mut interp.src));
    let ctx = Ctx {
        file: file.clone(),
        src,
    };
    run?;
    let mut l = Lowerer::new(opts, interp.colors_inc, Span::new(file, 1, 1));
    l.width = width;
    l.height = height;
    l.warnings.append(&mut interp.warnings);
    let items = std::mem::take(&mut interp.items);
    drop(interp);
    l.run(&ctx, &items)?;
    let scene = l.scene()?;
    Ok(Loaded {
        scene,
        warnings: l.warnings,
    })
}

impl<'o> Lowerer<'o> {
    // ---- diagnostics ---------------------------------------------------------------

    pub(super) fn span(&self, ctx: &Ctx, pos: Pos) -> Span {
        ctx.src.span(pos)
    }

    pub(super) fn err(&self, ctx: &Ctx, pos: Pos, msg: impl Into<String>) -> Diagnostic {
        ctx.src.err(pos, msg)
    }

    /// A warning, once per distinct message.
    pub(super) fn warn(&mut self, span: &Span, msg: impl Into<String>) {
        let msg = msg.into();
        if self.warned.insert(msg.clone()) {
            let mut d = Diagnostic::new(msg);
            d.span = Some(span.clone());
            self.warnings.push(d);
        }
    }

    /// A construct outside the subset: an error, or with `skip_unsupported` a warning.
    pub(super) fn unsupported(&mut self, ctx: &Ctx, what: &str, pos: Pos, why: &str) -> Result<()> {
        let msg = if why.is_empty() {
            format!("`{what}` is not in spektral's POV subset; see grammar/pov.ebnf")
        } else {
            format!("`{what}` is not yet supported ({why}); see grammar/pov.ebnf")
        };
        let hint = "load with skip_unsupported to leave it out with a warning";
        let d = self.err(ctx, pos, msg).with_hint(hint);
        if self.opts.skip_unsupported {
            self.warnings.push(d);
            Ok(())
        } else {
            Err(d)
        }
    }

    /// A construct read and left out (`PropValue::Noted`): a warning saying what is lost.
    pub(super) fn note(&mut self, ctx: &Ctx, name: &str, pos: Pos) {
        let span = self.span(ctx, pos);
        self.warn(
            &span,
            format!("`{name}` is left out: {}", note_reason(name)),
        );
    }

    // ---- directives ----------------------------------------------------------------

    pub(super) fn run(&mut self, ctx: &Ctx, items: &[Item]) -> Result<()> {
        for item in items {
            self.item(ctx, item)?;
        }
        Ok(())
    }

    pub(super) fn item(&mut self, ctx: &Ctx, item: &Item) -> Result<()> {
        match item {
            Item::Declare { name, value, .. } => {
                // A declaration is lowered where it stands (its warnings belong there), but
                // an error in it (a construct outside the subset, say) only counts where
                // the name is used: include files declare much that a scene never uses.
                match self.decl_value(ctx, value) {
                    Ok(Some(v)) => {
                        self.globals.insert(name.clone(), v);
                    }
                    Ok(None) => {}
                    Err(d) => {
                        self.globals
                            .insert(name.clone(), Value::Failed(Box::new(d)));
                    }
                }
                Ok(())
            }
            Item::Default(b) => {
                let mut t = self.default.clone().unwrap_or_default();
                for p in &b.props {
                    match (p.name.as_str(), &p.value) {
                        ("texture", PropValue::Block(tb)) => t = self.texture(ctx, tb, Some(t))?,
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
                        _ => self.unsupported(ctx, &p.name, p.pos, "")?,
                    }
                }
                self.default = Some(t);
                Ok(())
            }
            Item::Camera(b) => {
                let c = self.camera_block(ctx, b)?;
                if let Some(prev) = &self.camera {
                    let s = prev.span.clone();
                    self.warn(
                        &c.span,
                        format!("a second camera: POV-Ray uses the last one (the first is at {s})"),
                    );
                }
                self.camera = Some(c);
                Ok(())
            }
            Item::Background(b) => {
                let span = self.span(ctx, b.pos);
                let c = match &b.base {
                    Some(e) => self.colour(ctx, e)?,
                    None => return Err(self.err(ctx, b.pos, "background needs a colour")),
                };
                // Seen by camera rays and mirrors only, like a sky_sphere (which wins).
                self.background = c[..3].iter().any(|&v| v != 0.0).then(|| {
                    let radiance =
                        crate::ir::SpectrumDesc::Rgb([c[0], c[1], c[2]].map(|v| v.max(0.0)));
                    crate::ir::Emitter::Background { radiance, span }
                });
                Ok(())
            }
            Item::SkySphere(b) => {
                if let Some(sky) = self.sky_sphere(ctx, b)? {
                    self.sky = Some(sky);
                }
                Ok(())
            }
            Item::GlobalSettings(b) => {
                for p in &b.props {
                    let span = self.span(ctx, p.pos);
                    match (p.name.as_str(), &p.value) {
                        ("ambient_light", PropValue::Expr(e)) => {
                            self.ambient_light = self.colour3(ctx, e)?;
                        }
                        ("assumed_gamma", PropValue::Expr(e)) => {
                            let g = self.float(ctx, e)?;
                            if g != 1.0 {
                                self.warn(&span, format!("assumed_gamma {g}: spektral works in linear colour (as assumed_gamma 1)"));
                            }
                        }
                        (_, PropValue::Unsupported) => self.unsupported(ctx, &p.name, p.pos, "")?,
                        (_, PropValue::Noted) => self.note(ctx, &p.name, p.pos),
                        (_, PropValue::Expr(e)) => {
                            self.eval(ctx, e)?;
                            self.warn(
                                &span,
                                format!("global_settings {} is parsed and has no effect", p.name),
                            );
                        }
                        _ => {}
                    }
                }
                Ok(())
            }
            Item::Fog(b) => {
                let fog = self.fog(ctx, b)?;
                self.fogs.extend(fog);
                Ok(())
            }
            Item::Media(b) => {
                let m = self.media(ctx, b)?;
                if self.atmosphere.is_some() {
                    let span = self.span(ctx, b.pos);
                    self.warn(&span, "a second atmospheric media replaces the first (spektral keeps one medium around the camera)");
                }
                self.atmosphere = Some(m);
                Ok(())
            }
            Item::Object(o) => {
                if let Some(obj) = self.object(ctx, o)? {
                    self.objects.push(obj);
                }
                Ok(())
            }
            Item::Unsupported { what, pos } => self.unsupported(ctx, what, *pos, ""),
        }
    }

    pub(super) fn lookup(&self, name: &str) -> Option<&Value> {
        self.globals.get(name)
    }

    pub(super) fn decl_value(&mut self, ctx: &Ctx, v: &DeclValue) -> Result<Option<Value>> {
        Ok(Some(match v {
            DeclValue::Object(o) => match self.object(ctx, o)? {
                Some(o) => Value::Object(Box::new(o)),
                None => return Ok(None),
            },
            DeclValue::Texture(b) => Value::Texture(self.texture(ctx, b, None)?),
            DeclValue::Pigment(b) => Value::Pigment(self.pigment(ctx, b, None)?),
            DeclValue::Normal(b) => Value::Normal(self.normal(ctx, b, None)?),
            DeclValue::Finish(b) => Value::Finish(self.finish(ctx, b, Fin::default())?),
            DeclValue::Interior(b) => Value::Interior(self.interior(ctx, b, None)?),
            DeclValue::Media(b) => Value::Media(Box::new(self.media(ctx, b)?)),
            DeclValue::Material(b) => Value::Material(self.material(ctx, b)?),
            DeclValue::Transform(b) => Value::Transform(self.transform_block(ctx, b)?),
            DeclValue::Camera(b) => Value::Camera(Box::new(self.camera_block(ctx, b)?)),
            DeclValue::SkySphere(b) => Value::SkySphere(Box::new(b.clone())),
            DeclValue::Expr(e) => {
                if let ExprKind::Ident(n) = &e.kind {
                    if let Some(v) = self.lookup(n) {
                        if !matches!(v, Value::Num(_)) {
                            return Ok(Some(v.clone()));
                        }
                    }
                }
                Value::Num(self.eval(ctx, e)?)
            }
            DeclValue::Unsupported { .. } => Value::Other,
        }))
    }

    // ---- expressions ---------------------------------------------------------------

    pub fn eval(&mut self, ctx: &Ctx, e: &Expr) -> Result<Num> {
        let v = self.eval_inner(ctx, e)?;
        let finite = match &v {
            Num::F(f) => f.is_finite(),
            Num::V(v) => v.iter().all(|f| f.is_finite()),
        };
        if !finite {
            return Err(self.err(
                ctx,
                e.pos,
                "this expression is not a finite number (NaN or infinity)",
            ));
        }
        Ok(v)
    }

    pub(super) fn eval_inner(&mut self, ctx: &Ctx, e: &Expr) -> Result<Num> {
        Ok(match &e.kind {
            ExprKind::Num(v) => Num::F(*v),
            ExprKind::Str(s) => {
                return Err(self
                    .err(ctx, e.pos, format!("expected a number, found the string \"{s}\""))
                    .with_hint("strings name catalogue materials: interior { ior \"N-BK7\" }, pigment { spectrum \"colorchecker:dark skin\" }, finish { conductor \"Au\" }"));
            }
            ExprKind::Vector(comps) => {
                if comps.len() > 5 {
                    return Err(self.err(
                        ctx,
                        e.pos,
                        format!(
                            "a vector has at most 5 components, this one has {}",
                            comps.len()
                        ),
                    ));
                }
                let mut v = Vec::with_capacity(comps.len());
                for c in comps {
                    v.push(self.float(ctx, c)?);
                }
                if v.len() == 1 {
                    Num::F(v[0])
                } else {
                    Num::V(v)
                }
            }
            ExprKind::Ident(n) => match self.lookup(n) {
                Some(Value::Num(v)) => v.clone(),
                Some(other) => {
                    return Err(self.err(
                        ctx,
                        e.pos,
                        format!("`{n}` is a {}, not a float or vector", other.kind()),
                    ));
                }
                None => match colors::lookup(n) {
                    Some(c) if self.colors_inc => Num::V(c.to_vec()),
                    Some(_) => {
                        return Err(self
                            .err(ctx, e.pos, format!("undefined identifier `{n}`"))
                            .with_hint(format!(
                                "`{n}` is defined in colors.inc: add #include \"colors.inc\""
                            )));
                    }
                    None => {
                        return Err(self
                            .err(ctx, e.pos, format!("undefined identifier `{n}`"))
                            .with_hint(format!("declare it first, e.g. #declare {n} = 1;")));
                    }
                },
            },
            ExprKind::Neg(a) => match self.eval(ctx, a)? {
                Num::F(f) => Num::F(-f),
                Num::V(v) => Num::V(v.iter().map(|x| -x).collect()),
            },
            ExprKind::Bin(op, a, b) => {
                let a = self.eval(ctx, a)?;
                let bv = self.eval(ctx, b)?;
                let f = |x: f64, y: f64| match op {
                    BinOp::Add => x + y,
                    BinOp::Sub => x - y,
                    BinOp::Mul => x * y,
                    BinOp::Div => x / y,
                };
                let zero_div = match (&bv, op) {
                    (Num::F(y), BinOp::Div) => *y == 0.0,
                    (Num::V(v), BinOp::Div) => v.contains(&0.0),
                    _ => false,
                };
                if zero_div {
                    return Err(self.err(ctx, b.pos, "division by zero"));
                }
                match (a, bv) {
                    (Num::F(x), Num::F(y)) => Num::F(f(x, y)),
                    (Num::V(v), Num::F(y)) => Num::V(v.iter().map(|&x| f(x, y)).collect()),
                    (Num::F(x), Num::V(w)) => Num::V(w.iter().map(|&y| f(x, y)).collect()),
                    (Num::V(v), Num::V(w)) => {
                        let n = v.len().max(w.len());
                        Num::V(
                            (0..n)
                                .map(|k| f(*v.get(k).unwrap_or(&0.0), *w.get(k).unwrap_or(&0.0)))
                                .collect(),
                        )
                    }
                }
            }
            ExprKind::Call(name, args) => self.call(ctx, e.pos, name, args)?,
            ExprKind::Dot(a, c) => {
                let v = self.eval(ctx, a)?;
                let k = match c.as_str() {
                    "x" | "red" | "u" => 0,
                    "y" | "green" | "v" => 1,
                    "z" | "blue" => 2,
                    "filter" | "t" => 3,
                    "transmit" => 4,
                    _ => {
                        return Err(self.err(ctx, e.pos, format!("unknown component `.{c}`"))
                            .with_hint("components are .x .y .z (.u .v .t) or .red .green .blue .filter .transmit"));
                    }
                };
                match v {
                    Num::V(v) => Num::F(*v.get(k).unwrap_or(&0.0)),
                    Num::F(_) => {
                        return Err(self.err(
                            ctx,
                            e.pos,
                            format!("`.{c}` of a float: it has no components"),
                        ));
                    }
                }
            }
            ExprKind::Color {
                kw,
                value,
                overrides,
            } => {
                let mut c = [0.0; 5];
                if let Some(v) = value {
                    let v = self.eval(ctx, v)?;
                    let (n, idx): (usize, &[usize]) = match kw {
                        ColorKw::Rgb => (3, &[0, 1, 2]),
                        ColorKw::Rgbf => (4, &[0, 1, 2, 3]),
                        ColorKw::Rgbt => (4, &[0, 1, 2, 4]),
                        ColorKw::Rgbft => (5, &[0, 1, 2, 3, 4]),
                        ColorKw::Plain => (5, &[0, 1, 2, 3, 4]),
                    };
                    match v {
                        // A float fills every component (in POV-Ray, `color 1` is rgbft 1).
                        Num::F(f) => {
                            for &k in idx {
                                c[k] = f;
                            }
                        }
                        Num::V(v) => {
                            for (j, &k) in idx.iter().enumerate().take(n) {
                                c[k] = *v.get(j).unwrap_or(&0.0);
                            }
                        }
                    }
                }
                for (part, e2) in overrides {
                    let k = ["red", "green", "blue", "filter", "transmit"]
                        .iter()
                        .position(|p| p == part)
                        .unwrap();
                    c[k] = self.float(ctx, e2)?;
                }
                Num::V(c.to_vec())
            }
        })
    }

    pub(super) fn call(&mut self, ctx: &Ctx, pos: Pos, name: &str, args: &[Expr]) -> Result<Num> {
        let want: (usize, usize) = match name {
            "atan2" | "pow" | "mod" | "vcross" | "vdot" => (2, 2),
            "min" | "max" => (2, usize::MAX),
            _ => (1, 1),
        };
        if args.len() < want.0 || args.len() > want.1 {
            let expect = if want.1 == usize::MAX {
                format!("at least {} arguments", want.0)
            } else if want.0 == 1 {
                "1 argument".to_string()
            } else {
                format!("{} arguments", want.0)
            };
            return Err(self
                .err(
                    ctx,
                    pos,
                    format!("`{name}` takes {expect}, found {}", args.len()),
                )
                .with_hint(GRAMMAR_FUNCTIONS_HINT));
        }
        let vector_fn = matches!(name, "vlength" | "vnormalize" | "vcross" | "vdot");
        if vector_fn {
            let mut vs = Vec::new();
            for a in args {
                vs.push(self.vec3(ctx, a)?);
            }
            return Ok(match name {
                "vlength" => Num::F(vs[0].length()),
                "vnormalize" => {
                    if vs[0].length() == 0.0 {
                        return Err(self.err(ctx, pos, "vnormalize of a zero vector"));
                    }
                    let n = vs[0].normalize();
                    Num::V(vec![n.x, n.y, n.z])
                }
                "vcross" => {
                    let c = vs[0].cross(vs[1]);
                    Num::V(vec![c.x, c.y, c.z])
                }
                _ => Num::F(vs[0].dot(vs[1])),
            });
        }
        let mut xs = Vec::new();
        for a in args {
            xs.push(self.float(ctx, a)?);
        }
        let x = xs[0];
        let domain = |ok: bool, l: &Self| -> Result<()> {
            if ok {
                Ok(())
            } else {
                Err(l.err(ctx, pos, format!("`{name}` of {x} is undefined")))
            }
        };
        let v = match name {
            "sqrt" => {
                domain(x >= 0.0, self)?;
                x.sqrt()
            }
            "sin" => x.sin(),
            "cos" => x.cos(),
            "tan" => x.tan(),
            "asin" => {
                domain((-1.0..=1.0).contains(&x), self)?;
                x.asin()
            }
            "acos" => {
                domain((-1.0..=1.0).contains(&x), self)?;
                x.acos()
            }
            "atan" => x.atan(),
            "atan2" => x.atan2(xs[1]),
            "abs" => x.abs(),
            "pow" => x.powf(xs[1]),
            "radians" => x.to_radians(),
            "degrees" => x.to_degrees(),
            "min" => xs.iter().copied().fold(f64::INFINITY, f64::min),
            "max" => xs.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            "exp" => x.exp(),
            "log" => {
                domain(x > 0.0, self)?;
                x.log10()
            }
            "ln" => {
                domain(x > 0.0, self)?;
                x.ln()
            }
            "floor" => x.floor(),
            "ceil" => x.ceil(),
            "int" => x.trunc(),
            "mod" => {
                if xs[1] == 0.0 {
                    return Err(self.err(ctx, pos, "mod by zero"));
                }
                x % xs[1]
            }
            _ => unreachable!("{name}"),
        };
        Ok(Num::F(v))
    }

    pub(super) fn float(&mut self, ctx: &Ctx, e: &Expr) -> Result<f64> {
        match self.eval(ctx, e)? {
            Num::F(f) => Ok(f),
            Num::V(_) => Err(self.err(ctx, e.pos, "expected a float, found a vector or colour")),
        }
    }

    /// A 3-vector; a float is promoted to <f, f, f>, a 2-vector gets z = 0.
    pub(super) fn vec3(&mut self, ctx: &Ctx, e: &Expr) -> Result<DVec3> {
        Ok(match self.eval(ctx, e)? {
            Num::F(f) => DVec3::splat(f),
            Num::V(v) => DVec3::new(v[0], v[1], *v.get(2).unwrap_or(&0.0)),
        })
    }

    /// A colour <r, g, b, filter, transmit>; a float fills all five (POV-Ray's rule).
    pub(super) fn colour(&mut self, ctx: &Ctx, e: &Expr) -> Result<[f64; 5]> {
        Ok(match self.eval(ctx, e)? {
            Num::F(f) => [f; 5],
            Num::V(v) => {
                let mut c = [0.0; 5];
                for (k, x) in v.iter().enumerate().take(5) {
                    c[k] = *x;
                }
                c
            }
        })
    }

    /// An RGB colour; a float is grey.
    pub(super) fn colour3(&mut self, ctx: &Ctx, e: &Expr) -> Result<[f64; 3]> {
        Ok(match self.eval(ctx, e)? {
            Num::F(f) => [f; 3],
            Num::V(v) => [v[0], v[1], *v.get(2).unwrap_or(&0.0)],
        })
    }

    pub(super) fn prop_expr<'p>(&self, ctx: &Ctx, p: &'p Prop) -> Result<&'p Expr> {
        match &p.value {
            PropValue::Expr(e) => Ok(e),
            _ => Err(self.err(ctx, p.pos, format!("`{}` needs a value", p.name))),
        }
    }

    // ---- textures ------------------------------------------------------------------

    pub(super) fn ident_value(&self, ctx: &Ctx, e: &Expr) -> Result<Option<Value>> {
        if let ExprKind::Ident(n) = &e.kind {
            match self.lookup(n) {
                Some(Value::Failed(d)) => return Err((**d).clone()),
                Some(v) => return Ok(Some(v.clone())),
                None if colors::lookup(n).is_some() && self.colors_inc => return Ok(None),
                None if colors::lookup(n).is_some() => return Ok(None),
                None => {
                    return Err(self
                        .err(ctx, e.pos, format!("undefined identifier `{n}`"))
                        .with_hint(format!(
                            "declare it first, e.g. #declare {n} = texture {{ ... }}"
                        )));
                }
            }
        }
        Ok(None)
    }

    /// The string of `keyword "NAME"`.
    pub(super) fn catalogue_name(&self, ctx: &Ctx, e: &Expr, keyword: &str) -> Result<String> {
        match &e.kind {
            ExprKind::Str(s) => Ok(s.clone()),
            _ => Err(self
                .err(
                    ctx,
                    e.pos,
                    format!("`{keyword}` takes a quoted catalogue name"),
                )
                .with_hint(format!("e.g. {keyword} \"...\"; see grammar/pov.ebnf"))),
        }
    }
}

/// What leaving out a noted construct costs (the README's POV table says the same).
fn note_reason(name: &str) -> &'static str {
    match name {
        "area_light" | "adaptive" | "jitter" | "circular" | "orient" | "area_illumination" => {
            "an area light is rendered as a point light at its centre (hard shadows)"
        }
        "radiosity" => "spektral's path tracer computes indirect light itself",
        "photons" => "spektral's path tracer renders caustics without a photon map",
        "no_image" | "no_reflection" | "no_radiosity" | "double_illuminate" => {
            "spektral renders every object for every ray"
        }
        "bounded_by" | "split_union" => "a bounding hint only",
        "irid" | "crand" | "reflection_exponent" | "specular_albedo" => {
            "this finish effect is not rendered"
        }
        "uv_mapping" => "the pattern is rendered as its average colour, mapping does not change it",
        "blur_samples" | "variance" | "confidence" => {
            "spektral's sampler sets its own sample counts"
        }
        "charset" | "max_intersections" | "noise_generator" | "irid_wavelength" => {
            "it has no effect in spektral"
        }
        "hf_gray_16" => "it sets POV-Ray's output image format; spektral writes its own",
        _ => {
            "a pattern is rendered as its average colour, so what changes its layout does not matter"
        }
    }
}

pub(super) const GRAMMAR_FUNCTIONS_HINT: &str = "see the rule `call` in grammar/pov.ebnf";

/// For tests: evaluates a float or vector expression with no declarations (colors.inc's
/// names are known).
pub fn eval_str(text: &str) -> Result<Num> {
    let path = PathBuf::from("<expr>");
    let src = format!("#declare Spektral_Expr_Value = {text};");
    let mut interp = Interp::new(Vec::new(), PathBuf::new());
    interp.colors_inc_builtin();
    interp.run_main(&path, &src)?;
    match interp.lookup("Spektral_Expr_Value") {
        Some(Val::F(f)) => Ok(Num::F(*f)),
        Some(Val::V(v)) => Ok(Num::V(v.clone())),
        Some(v) => Err(Diagnostic::new(format!(
            "`{text}` is a {}, not a number",
            v.kind()
        ))),
        None => Err(Diagnostic::new(format!("cannot evaluate `{text}`"))),
    }
}
