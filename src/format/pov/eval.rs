//! Runs a parsed POV-Ray file (directives in order), evaluates expressions and lowers the
//! scene into the IR. The conventions (handedness, camera, lights, materials) are described
//! in the module documentation of `parse::pov`.

use super::ast::*;
use super::{Loaded, PovOptions, colors, grammar};
use crate::diag::{Diagnostic, LineIndex, Result, Span};
use crate::ir;
use glam::{DMat3, DMat4, DVec3, DVec4};
use std::collections::{HashMap, HashSet};
use std::f64::consts::PI;
use std::path::{Path, PathBuf};
use std::sync::Arc;

pub const DEFAULT_FILM_SIZE: (u32, u32) = (320, 240);
pub const MAX_INCLUDE_DEPTH: usize = 32;
/// Segments around cylinders, cones and the torus's main circle.
pub const SEGMENTS: usize = 64;
/// Segments around the torus's tube.
pub const TORUS_TUBE_SEGMENTS: usize = 32;
/// Radius of the disc of triangles that stands in for an infinite plane.
pub const PLANE_RADIUS: f64 = 1e4;
/// Rings of the plane's disc grow by this factor outward.
pub const PLANE_RING_GROWTH: f64 = 1.25;
/// POV-Ray's default `diffuse`.
pub const DEFAULT_DIFFUSE: f64 = 0.6;
pub const SAMPLE_COUNT: u32 = 4;
pub const NEAR_CLIP: f64 = 1e-3;
pub const FAR_CLIP: f64 = 1e5;

/// POV-Ray 3.7's spotlight profile at angle `theta` (degrees) off the axis:
/// cos^tightness θ, times a cubic smoothstep in cos θ from 0 at `falloff` to 1 at `radius`.
pub fn pov_spot_profile(radius: f64, falloff: f64, tightness: f64, theta: f64) -> f64 {
    let falloff = falloff.max(radius);
    let c = theta.to_radians().cos();
    let (lo, hi) = (falloff.to_radians().cos(), radius.to_radians().cos());
    if c < lo || c <= 0.0 {
        return 0.0;
    }
    let mut a = if tightness > 0.0 {
        c.powf(tightness)
    } else {
        1.0
    };
    if c < hi {
        let t = (c - lo) / (hi - lo);
        a *= t * t * (3.0 - 2.0 * t);
    }
    a
}

/// Mitsuba `spot` cone (beam_width, cutoff_angle) for a POV spotlight: the cutoff is the
/// falloff (or, for a tight light, where cos^tightness θ drops below 10⁻³ if that comes
/// first), and the beam is placed so that the linear ramp halves at the angle where POV-Ray's
/// profile halves: beam = 2·θ½ − cutoff, clamped to [0, cutoff].
pub fn spot_cone(radius: f64, falloff: f64, tightness: f64) -> (f64, f64) {
    let falloff = falloff.max(radius);
    let mut cutoff = falloff;
    if tightness > 0.0 {
        cutoff = cutoff.min(1e-3f64.powf(1.0 / tightness).acos().to_degrees());
    }
    if cutoff <= 0.0 {
        return (0.0, 1e-6);
    }
    if falloff == radius && tightness == 0.0 {
        return (cutoff, cutoff);
    }
    let (mut lo, mut hi) = (0.0, cutoff);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if pov_spot_profile(radius, falloff, tightness, mid) > 0.5 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let half = 0.5 * (lo + hi);
    ((2.0 * half - cutoff).clamp(0.0, cutoff), cutoff)
}

/// F = diag(1, 1, −1): POV's left-handed coordinates ↔ the IR's right-handed ones.
fn flip() -> DMat4 {
    DMat4::from_diagonal(DVec4::new(1.0, 1.0, -1.0, 1.0))
}
fn fv(v: DVec3) -> DVec3 {
    DVec3::new(v.x, v.y, -v.z)
}

/// POV's `rotate <a,b,c>` in POV coordinates: about x, then y, then z (degrees).
pub fn pov_rotate(deg: DVec3) -> DMat4 {
    DMat4::from_rotation_z(deg.z.to_radians())
        * DMat4::from_rotation_y(deg.y.to_radians())
        * DMat4::from_rotation_x(deg.x.to_radians())
}

/// POV's `matrix <a,b,c, d,e,f, g,h,i, j,k,l>` (row form: x' = a·x + d·y + g·z + j).
pub fn pov_matrix(m: &[f64; 12]) -> DMat4 {
    DMat4::from_cols(
        DVec4::new(m[0], m[1], m[2], 0.0),
        DVec4::new(m[3], m[4], m[5], 0.0),
        DVec4::new(m[6], m[7], m[8], 0.0),
        DVec4::new(m[9], m[10], m[11], 1.0),
    )
}

/// A POV-space transform as the IR's right-handed one: F·M·F.
pub fn to_right_handed(m: DMat4) -> DMat4 {
    flip() * m * flip()
}

// ---------------------------------------------------------------------------------------
// Values
// ---------------------------------------------------------------------------------------

/// An evaluated float or vector (colours are 5-vectors r, g, b, filter, transmit).
#[derive(Clone, Debug, PartialEq)]
pub enum Num {
    F(f64),
    V(Vec<f64>),
}

#[derive(Clone, Debug, Default)]
struct Pig {
    colour: [f64; 5],
    /// `spectrum "colorchecker:dark skin"`: a measured reflectance (spektral extension).
    spectrum: Option<String>,
}

#[derive(Clone, Debug, Default)]
struct Fin {
    ambient: Option<[f64; 3]>,
    emission: Option<[f64; 3]>,
    diffuse: Option<f64>,
    highlights: Option<Span>,
    reflection: Option<[f64; 3]>,
    metallic: Option<f64>,
    /// `conductor "Au"`: one of Mitsuba's conductor presets (spektral extension).
    conductor: Option<String>,
    /// `fluorescent "dye.bfc"` or `fluorescent { ... }` (spektral extension): the XML
    /// `fluorescent` bsdf; like `conductor` it replaces the pigment and the other items.
    fluorescent: Option<Box<ir::Fluorescence>>,
}

#[derive(Clone, Debug, Default)]
struct Tex {
    pigment: Option<Pig>,
    finish: Fin,
}

#[derive(Clone, Debug, Default)]
struct Int {
    ior: Option<f64>,
    /// `ior "N-BK7"`: a catalogue glass (spektral extension); it replaces a numeric ior.
    glass: Option<String>,
    dispersion: Option<(f64, Span)>,
}

#[derive(Clone, Debug, Default)]
struct Mat {
    texture: Option<Tex>,
    interior: Option<Int>,
}

#[derive(Clone, Debug)]
struct CamVal {
    location: DVec3,
    direction: DVec3,
    right: DVec3,
    up: DVec3,
    sky: DVec3,
    angle: Option<f64>,
    look_at: Option<DVec3>,
    transform: DMat4,
    span: Span,
}

#[derive(Clone, Debug)]
enum LightKind {
    Point,
    Spot,
    Parallel,
}

#[derive(Clone, Debug)]
struct LightVal {
    position: DVec3,
    colour: [f64; 3],
    kind: LightKind,
    fade_distance: Option<f64>,
    fade_power: Option<f64>,
    /// Where a spotlight or parallel light points (POV's default: the origin).
    point_at: DVec3,
    /// Spotlight cone (degrees) and exponent; POV-Ray 3.7's defaults are 30, 45, 0.
    radius: Option<f64>,
    falloff: Option<f64>,
    tightness: Option<f64>,
}

#[derive(Clone, Debug)]
enum ObjKind {
    Sphere {
        c: DVec3,
        r: f64,
    },
    Box {
        a: DVec3,
        b: DVec3,
    },
    Plane {
        n: DVec3,
        d: f64,
    },
    Cylinder {
        a: DVec3,
        b: DVec3,
        r: f64,
    },
    Cone {
        a: DVec3,
        ra: f64,
        b: DVec3,
        rb: f64,
    },
    Torus {
        major: f64,
        minor: f64,
    },
    Disc {
        c: DVec3,
        n: DVec3,
        r: f64,
        hole: f64,
    },
    /// In POV coordinates; `normals` empty or one per position.
    Mesh {
        positions: Vec<DVec3>,
        normals: Vec<DVec3>,
        indices: Vec<u32>,
    },
    Union(Vec<Obj>),
    Light(LightVal),
}

/// The most objects (a mesh counts once) and triangles a whole scene may build, counting
/// every copy of a declared object: beyond them memory, not the file, is the limit (a few
/// kilobytes per object and about a hundred bytes per triangle until the BVH is built).
const MAX_OBJECTS: usize = 500_000;
const MAX_TRIANGLES: usize = 20_000_000;

impl Obj {
    /// (objects, mesh triangles) below and including this one.
    fn size(&self) -> (usize, usize) {
        match &self.kind {
            ObjKind::Union(children) => children
                .iter()
                .map(Obj::size)
                .fold((1, 0), |(a, b), (c, d)| (a + c, b + d)),
            ObjKind::Mesh { indices, .. } => (1, indices.len() / 3),
            // Tessellated at the end of lowering: count what they will become (side and
            // both caps; a torus has SEGMENTS × TORUS_TUBE_SEGMENTS quads).
            ObjKind::Cylinder { .. } | ObjKind::Cone { .. } => (1, 4 * SEGMENTS),
            ObjKind::Torus { .. } => (1, 2 * SEGMENTS * TORUS_TUBE_SEGMENTS),
            _ => (1, 0),
        }
    }
}

#[derive(Clone, Debug)]
struct Obj {
    kind: ObjKind,
    /// POV-space transform, applied after the shape's own placement.
    transform: DMat4,
    texture: Option<Tex>,
    interior: Option<Int>,
    no_shadow: bool,
    open: bool,
    span: Span,
}

#[derive(Clone, Debug)]
enum Value {
    Num(Num),
    Object(Box<Obj>),
    Texture(Tex),
    Pigment(Pig),
    Finish(Fin),
    Interior(Int),
    Material(Mat),
    Transform(DMat4),
    Camera(Box<CamVal>),
}

impl Value {
    fn kind(&self) -> &'static str {
        match self {
            Value::Num(Num::F(_)) => "float",
            Value::Num(Num::V(_)) => "vector or colour",
            Value::Object(_) => "object",
            Value::Texture(_) => "texture",
            Value::Pigment(_) => "pigment",
            Value::Finish(_) => "finish",
            Value::Interior(_) => "interior",
            Value::Material(_) => "material",
            Value::Transform(_) => "transform",
            Value::Camera(_) => "camera",
        }
    }
}

/// The file being run.
#[derive(Clone)]
struct Ctx {
    file: Arc<PathBuf>,
    text: Arc<str>,
    lines: Arc<LineIndex>,
}

impl Ctx {
    fn new(file: Arc<PathBuf>, text: &str) -> Ctx {
        Ctx {
            file,
            lines: Arc::new(LineIndex::new(text)),
            text: Arc::from(text),
        }
    }
}

struct Lowerer<'o> {
    opts: &'o PovOptions,
    warnings: Vec<Diagnostic>,
    warned: HashSet<String>,
    globals: HashMap<String, Value>,
    /// `#local` names, one table per open file (the main file is the first).
    locals: Vec<HashMap<String, Value>>,
    /// Canonical paths of the open files, outermost first.
    include_stack: Vec<PathBuf>,
    colors_inc: bool,
    camera: Option<CamVal>,
    objects: Vec<Obj>,
    /// (objects, triangles) built so far, declarations and their copies included.
    built: (usize, usize),
    ambient_light: [f64; 3],
    width: u32,
    height: u32,
    root: Span,
}

/// Loads `text` (read from `path`) into a scene.
pub fn lower(
    text: &str,
    path: &Path,
    defines: &[(String, String)],
    opts: &PovOptions,
) -> Result<Loaded> {
    let ctx = Ctx::new(Arc::new(path.to_path_buf()), text);
    let mut l = Lowerer {
        opts,
        warnings: Vec::new(),
        warned: HashSet::new(),
        globals: HashMap::new(),
        locals: vec![HashMap::new()],
        include_stack: vec![path.canonicalize().unwrap_or_else(|_| path.to_path_buf())],
        colors_inc: false,
        camera: None,
        objects: Vec::new(),
        built: (0, 0),
        ambient_light: [1.0; 3],
        width: DEFAULT_FILM_SIZE.0,
        height: DEFAULT_FILM_SIZE.1,
        root: Span::new(ctx.file.clone(), 1, 1),
    };
    for (k, v) in defines {
        let bad = || {
            Diagnostic::new(format!(
                "-D {k}={v}: the film size must be a positive whole number"
            ))
        };
        match k.as_str() {
            "width" => l.width = v.trim().parse().ok().filter(|&w| w > 0).ok_or_else(bad)?,
            "height" => l.height = v.trim().parse().ok().filter(|&h| h > 0).ok_or_else(bad)?,
            _ => {
                if let Ok(f) = v.trim().parse::<f64>() {
                    if f.is_finite() {
                        l.globals.insert(k.clone(), Value::Num(Num::F(f)));
                    }
                }
            }
        }
    }
    // POV-Ray's built-in identifiers of the subset.
    l.globals
        .insert("image_width".into(), Value::Num(Num::F(l.width as f64)));
    l.globals
        .insert("image_height".into(), Value::Num(Num::F(l.height as f64)));
    l.globals
        .entry("clock".into())
        .or_insert(Value::Num(Num::F(0.0)));
    let file = grammar::parse_file(text, &ctx.file)?;
    l.run(&ctx, &file)?;
    let scene = l.scene()?;
    Ok(Loaded {
        scene,
        warnings: l.warnings,
    })
}

impl<'o> Lowerer<'o> {
    // ---- diagnostics ---------------------------------------------------------------

    fn span(&self, ctx: &Ctx, pos: Pos) -> Span {
        ctx.lines.span(&ctx.file, &ctx.text, pos.offset(&ctx.text))
    }

    fn err(&self, ctx: &Ctx, pos: Pos, msg: impl Into<String>) -> Diagnostic {
        let off = pos.offset(&ctx.text);
        let span = self.span(ctx, pos);
        let mut d = Diagnostic::new(msg);
        let start = ctx.text[..off].rfind('\n').map_or(0, |n| n + 1);
        d.source_line = Some(ctx.text[start..].lines().next().unwrap_or("").to_string());
        d.span = Some(span);
        d
    }

    /// A warning, once per distinct message.
    fn warn(&mut self, span: &Span, msg: impl Into<String>) {
        let msg = msg.into();
        if self.warned.insert(msg.clone()) {
            let mut d = Diagnostic::new(msg);
            d.span = Some(span.clone());
            self.warnings.push(d);
        }
    }

    /// A construct outside the subset: an error, or with `skip_unsupported` a warning.
    fn unsupported(&mut self, ctx: &Ctx, what: &str, pos: Pos, why: &str) -> Result<()> {
        let msg = if why.is_empty() {
            format!("`{what}` is not in spektral's POV subset; see grammar/pov.ebnf")
        } else {
            format!("`{what}` is not yet supported ({why}); see grammar/pov.ebnf")
        };
        let hint = match what {
            "difference" | "intersection" => {
                "spektral renders union and merge only; constructive solid geometry is not in the subset"
            }
            w if w.starts_with('#') => {
                "spektral has no macros or control flow: write the objects out, or load with skip_unsupported to leave this out"
            }
            _ => "load with skip_unsupported to leave it out with a warning",
        };
        let d = self.err(ctx, pos, msg).with_hint(hint);
        if self.opts.skip_unsupported {
            self.warnings.push(d);
            Ok(())
        } else {
            Err(d)
        }
    }

    // ---- directives ----------------------------------------------------------------

    fn run(&mut self, ctx: &Ctx, file: &File) -> Result<()> {
        for item in &file.items {
            self.item(ctx, item)?;
        }
        Ok(())
    }

    fn item(&mut self, ctx: &Ctx, item: &Item) -> Result<()> {
        match item {
            Item::Declare {
                name, local, value, ..
            } => {
                if let Some(v) = self.decl_value(ctx, value)? {
                    if *local {
                        self.locals.last_mut().unwrap().insert(name.clone(), v);
                    } else {
                        self.globals.insert(name.clone(), v);
                    }
                }
                Ok(())
            }
            Item::Include { file, pos } => self.include(ctx, file, *pos),
            Item::Version(_) => Ok(()),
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
                if c[..3].iter().any(|&v| v != 0.0) {
                    self.warn(
                        &span,
                        "background is left out: the IR has no colour seen only by camera rays (a constant emitter would also light the scene)",
                    );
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
            Item::Object(o) => {
                if let Some(obj) = self.object(ctx, o)? {
                    self.objects.push(obj);
                }
                Ok(())
            }
            Item::Unsupported { what, pos } => self.unsupported(ctx, what, *pos, ""),
        }
    }

    fn include(&mut self, ctx: &Ctx, name: &str, pos: Pos) -> Result<()> {
        if name == "colors.inc" {
            self.colors_inc = true;
            return Ok(());
        }
        let dir = ctx.file.parent().unwrap_or(Path::new(""));
        let path = dir.join(name);
        if !path.is_file() {
            const STANDARD: &[&str] = &[
                "textures.inc",
                "metals.inc",
                "glass.inc",
                "woods.inc",
                "stones.inc",
                "shapes.inc",
                "functions.inc",
                "math.inc",
                "transforms.inc",
                "finish.inc",
                "golds.inc",
                "skies.inc",
                "consts.inc",
                "strings.inc",
                "stdinc.inc",
                "shapes2.inc",
                "arrays.inc",
                "rand.inc",
                "glass_old.inc",
                "stars.inc",
            ];
            if STANDARD.contains(&name) {
                return self.unsupported(
                    ctx,
                    &format!("#include \"{name}\""),
                    pos,
                    "of POV-Ray's standard include files only colors.inc is built in",
                );
            }
            return Err(self
                .err(ctx, pos, format!("include file \"{name}\" not found"))
                .with_hint(format!("looked for {}", path.display())));
        }
        let canon = path.canonicalize().unwrap_or_else(|_| path.clone());
        if let Some(k) = self.include_stack.iter().position(|p| *p == canon) {
            let chain: Vec<String> = self.include_stack[k..]
                .iter()
                .chain(std::iter::once(&canon))
                .map(|p| {
                    p.file_name()
                        .map_or(String::new(), |f| f.to_string_lossy().into_owned())
                })
                .collect();
            return Err(self
                .err(ctx, pos, format!("include cycle: {}", chain.join(" → ")))
                .with_hint("a file cannot include itself, directly or through others"));
        }
        if self.include_stack.len() > MAX_INCLUDE_DEPTH {
            return Err(self.err(
                ctx,
                pos,
                format!("#include nests deeper than {MAX_INCLUDE_DEPTH} files"),
            ));
        }
        let text = std::fs::read_to_string(&path).map_err(|e| {
            self.err(
                ctx,
                pos,
                format!("cannot read include file \"{name}\": {e}"),
            )
        })?;
        let sub = Ctx::new(Arc::new(path), &text);
        let parsed = grammar::parse_file(&text, &sub.file)?;
        self.include_stack.push(canon);
        self.locals.push(HashMap::new());
        let r = self.run(&sub, &parsed);
        self.locals.pop();
        self.include_stack.pop();
        r
    }

    fn lookup(&self, name: &str) -> Option<&Value> {
        self.locals
            .iter()
            .rev()
            .find_map(|t| t.get(name))
            .or_else(|| self.globals.get(name))
    }

    fn decl_value(&mut self, ctx: &Ctx, v: &DeclValue) -> Result<Option<Value>> {
        Ok(Some(match v {
            DeclValue::Object(o) => match self.object(ctx, o)? {
                Some(o) => Value::Object(Box::new(o)),
                None => return Ok(None),
            },
            DeclValue::Texture(b) => Value::Texture(self.texture(ctx, b, None)?),
            DeclValue::Pigment(b) => Value::Pigment(self.pigment(ctx, b, None)?),
            DeclValue::Finish(b) => Value::Finish(self.finish(ctx, b, Fin::default())?),
            DeclValue::Interior(b) => Value::Interior(self.interior(ctx, b, None)?),
            DeclValue::Material(b) => Value::Material(self.material(ctx, b)?),
            DeclValue::Transform(b) => Value::Transform(self.transform_block(ctx, b)?),
            DeclValue::Camera(b) => Value::Camera(Box::new(self.camera_block(ctx, b)?)),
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
            DeclValue::Unsupported { what, pos } => {
                self.unsupported(ctx, what, *pos, "")?;
                return Ok(None);
            }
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

    fn eval_inner(&mut self, ctx: &Ctx, e: &Expr) -> Result<Num> {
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

    fn call(&mut self, ctx: &Ctx, pos: Pos, name: &str, args: &[Expr]) -> Result<Num> {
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

    fn float(&mut self, ctx: &Ctx, e: &Expr) -> Result<f64> {
        match self.eval(ctx, e)? {
            Num::F(f) => Ok(f),
            Num::V(_) => Err(self.err(ctx, e.pos, "expected a float, found a vector or colour")),
        }
    }

    /// A 3-vector; a float is promoted to <f, f, f>, a 2-vector gets z = 0.
    fn vec3(&mut self, ctx: &Ctx, e: &Expr) -> Result<DVec3> {
        Ok(match self.eval(ctx, e)? {
            Num::F(f) => DVec3::splat(f),
            Num::V(v) => DVec3::new(v[0], v[1], *v.get(2).unwrap_or(&0.0)),
        })
    }

    /// A colour <r, g, b, filter, transmit>; a float fills all five (POV-Ray's rule).
    fn colour(&mut self, ctx: &Ctx, e: &Expr) -> Result<[f64; 5]> {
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
    fn colour3(&mut self, ctx: &Ctx, e: &Expr) -> Result<[f64; 3]> {
        Ok(match self.eval(ctx, e)? {
            Num::F(f) => [f; 3],
            Num::V(v) => [v[0], v[1], *v.get(2).unwrap_or(&0.0)],
        })
    }

    fn prop_expr<'p>(&self, ctx: &Ctx, p: &'p Prop) -> Result<&'p Expr> {
        match &p.value {
            PropValue::Expr(e) => Ok(e),
            _ => Err(self.err(ctx, p.pos, format!("`{}` needs a value", p.name))),
        }
    }

    // ---- transforms ----------------------------------------------------------------

    /// A transform modifier, or `None` if `p` is not one.
    fn transform_prop(&mut self, ctx: &Ctx, p: &Prop) -> Result<Option<DMat4>> {
        Ok(Some(match p.name.as_str() {
            "translate" => DMat4::from_translation(self.vec3(ctx, self.prop_expr(ctx, p)?)?),
            "rotate" => pov_rotate(self.vec3(ctx, self.prop_expr(ctx, p)?)?),
            "scale" => {
                let e = self.prop_expr(ctx, p)?;
                let s = self.vec3(ctx, e)?;
                if s.x == 0.0 || s.y == 0.0 || s.z == 0.0 {
                    return Err(self.err(ctx, e.pos, "scale by zero flattens the object"));
                }
                DMat4::from_scale(s)
            }
            "matrix" => {
                let e = self.prop_expr(ctx, p)?;
                let ExprKind::Vector(comps) = &e.kind else {
                    return Err(self.err(
                        ctx,
                        e.pos,
                        "matrix takes <a,b,c, d,e,f, g,h,i, j,k,l> (12 numbers)",
                    ));
                };
                if comps.len() != 12 {
                    return Err(self.err(
                        ctx,
                        e.pos,
                        format!(
                            "matrix takes 12 numbers <a,b,c, d,e,f, g,h,i, j,k,l>, found {}",
                            comps.len()
                        ),
                    ));
                }
                let mut m = [0.0; 12];
                for (k, c) in comps.iter().enumerate() {
                    m[k] = self.float(ctx, c)?;
                }
                pov_matrix(&m)
            }
            "transform" => match &p.value {
                PropValue::Ident(n) => match self.lookup(n) {
                    Some(Value::Transform(m)) => *m,
                    Some(v) => {
                        let k = v.kind();
                        return Err(self.err(
                            ctx,
                            p.pos,
                            format!("`{n}` is a {k}, not a transform"),
                        ));
                    }
                    None => {
                        return Err(self.err(ctx, p.pos, format!("undefined identifier `{n}`")));
                    }
                },
                PropValue::Block(b) => self.transform_block(ctx, b)?,
                _ => unreachable!(),
            },
            _ => return Ok(None),
        }))
    }

    fn transform_block(&mut self, ctx: &Ctx, b: &Block) -> Result<DMat4> {
        let mut m = DMat4::IDENTITY;
        if let Some(e) = &b.base {
            m = match &e.kind {
                ExprKind::Ident(n) => match self.lookup(n) {
                    Some(Value::Transform(t)) => *t,
                    Some(v) => {
                        let k = v.kind();
                        return Err(self.err(
                            ctx,
                            e.pos,
                            format!("`{n}` is a {k}, not a transform"),
                        ));
                    }
                    None => {
                        return Err(self.err(ctx, e.pos, format!("undefined identifier `{n}`")));
                    }
                },
                _ => return Err(self.err(ctx, e.pos, "expected a transform name")),
            };
        }
        let mut inverse = false;
        for p in &b.props {
            if p.name == "inverse" {
                inverse = true;
            } else if let Some(t) = self.transform_prop(ctx, p)? {
                m = t * m;
            }
        }
        if inverse {
            if m.determinant() == 0.0 {
                return Err(self.err(ctx, b.pos, "this transform has no inverse"));
            }
            m = m.inverse();
        }
        Ok(m)
    }

    // ---- textures ------------------------------------------------------------------

    fn ident_value(&self, ctx: &Ctx, e: &Expr) -> Result<Option<Value>> {
        if let ExprKind::Ident(n) = &e.kind {
            match self.lookup(n) {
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

    fn pigment(&mut self, ctx: &Ctx, b: &Block, base: Option<Pig>) -> Result<Pig> {
        let mut p = base.unwrap_or_default();
        if let Some(e) = &b.base {
            match self.ident_value(ctx, e)? {
                Some(Value::Pigment(q)) => p = q,
                Some(Value::Num(_)) | None => p.colour = self.colour(ctx, e)?,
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
        for prop in &b.props {
            match (prop.name.as_str(), &prop.value) {
                ("checker", PropValue::List(list)) => {
                    let span = self.span(ctx, prop.pos);
                    if list.len() > 2 {
                        return Err(self.err(
                            ctx,
                            list[2].pos,
                            format!("checker takes at most 2 colours, found {}", list.len()),
                        ));
                    }
                    // POV-Ray's default checker colours are blue and green.
                    p.colour = match list.first() {
                        Some(e) => self.colour(ctx, e)?,
                        None => [0.0, 0.0, 1.0, 0.0, 0.0],
                    };
                    for e in list.iter().skip(1) {
                        self.colour(ctx, e)?;
                    }
                    self.warn(
                        &span,
                        "checker pigment is lowered as its first colour (the IR has no textures)",
                    );
                }
                (_, PropValue::Unsupported) => self.unsupported(ctx, &prop.name, prop.pos, "")?,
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
                }
                _ => {
                    // Pattern transforms: a flat colour does not change.
                    self.transform_prop(ctx, prop)?;
                }
            }
        }
        Ok(p)
    }

    fn finish(&mut self, ctx: &Ctx, b: &Block, base: Fin) -> Result<Fin> {
        let mut f = base;
        if let Some(e) = &b.base {
            match self.ident_value(ctx, e)? {
                Some(Value::Finish(g)) => f = g,
                Some(v) => {
                    let k = v.kind();
                    return Err(self.err(ctx, e.pos, format!("expected a finish, found a {k}")));
                }
                None => return Err(self.err(ctx, e.pos, "expected a finish name")),
            }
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
                (_, PropValue::Unsupported) => self.unsupported(ctx, &p.name, p.pos, "")?,
                _ => {}
            }
        }
        Ok(f)
    }

    /// `fluorescent "dye.bfc"`: a BFC-450 re-radiation matrix, relative to this file.
    fn fluorescent_file(&self, ctx: &Ctx, e: &Expr) -> Result<ir::Fluorescence> {
        let ExprKind::Str(name) = &e.kind else {
            return Err(self
                .err(
                    ctx,
                    e.pos,
                    "`fluorescent` takes a quoted BFC-450 file name or a `{ ... }` block",
                )
                .with_hint("fluorescent \"dye.bfc\" or fluorescent { excitation 380 emission 450 quantum_yield 0.8 }; see grammar/pov.ebnf"));
        };
        let dir = ctx.file.parent().unwrap_or(Path::new(""));
        let path = dir.join(name);
        if !path.is_file() {
            return Err(self
                .err(ctx, e.pos, format!("BFC file \"{name}\" not found"))
                .with_hint(format!(
                    "the name is relative to the folder of {} ({})",
                    ctx.file.display(),
                    path.display()
                )));
        }
        let text = std::fs::read_to_string(&path).map_err(|err| {
            self.err(
                ctx,
                e.pos,
                format!("cannot read the BFC file {}: {err}", path.display()),
            )
        })?;
        let matrix = crate::spectral::bfc::parse_bfc(&text).map_err(|be| {
            let at = Span::new(Arc::new(path.clone()), be.line as u32, be.col as u32);
            Diagnostic::at(&at, format!("BFC-450 matrix: {}", be.message)).with_hint(format!(
                "read for the fluorescent finish at {}",
                self.span(ctx, e.pos)
            ))
        })?;
        Ok(ir::Fluorescence::File {
            filename: name.clone(),
            matrix: Arc::new(matrix),
        })
    }

    /// `fluorescent { excitation .. emission .. quantum_yield .. reflectance .. }`: the
    /// parametric model with the XML bsdf's parameters and defaults, checked where written.
    fn fluorescent_model(&mut self, ctx: &Ctx, b: &Block) -> Result<ir::Fluorescence> {
        use crate::spectral::bfc;
        let mut params = bfc::Parametric::default();
        let mut reflectance = ir::SpectrumDesc::Uniform(bfc::DEFAULT_REFLECTANCE);
        let mut at: HashMap<&str, Pos> = HashMap::new();
        for p in &b.props {
            match (p.name.as_str(), &p.value) {
                ("reflectance", v) => reflectance = self.fluorescent_reflectance(ctx, p, v)?,
                (name, PropValue::Expr(e)) => {
                    let v = self.float(ctx, e)? as f32;
                    if !v.is_finite() {
                        return Err(self.err(ctx, e.pos, format!("{name} {v} is out of range")));
                    }
                    match name {
                        "excitation" => params.excitation = v,
                        "excitation_width" => params.excitation_width = v,
                        "emission" => params.emission = v,
                        "emission_width" => params.emission_width = v,
                        _ => params.quantum_yield = v,
                    }
                    at.insert(
                        match name {
                            "excitation" => "excitation",
                            "excitation_width" => "excitation_width",
                            "emission" => "emission",
                            "emission_width" => "emission_width",
                            _ => "quantum_yield",
                        },
                        e.pos,
                    );
                }
                _ => {}
            }
        }
        let pos = |k: &str| at.get(k).copied().unwrap_or(b.pos);
        for (name, w) in [
            ("excitation_width", params.excitation_width),
            ("emission_width", params.emission_width),
        ] {
            if !(w > 0.0) {
                return Err(self
                    .err(ctx, pos(name), format!("{name} must be > 0, got {w}"))
                    .with_hint("the band's standard deviation in nm, e.g. 10"));
            }
        }
        let q = params.quantum_yield;
        if !(0.0..=1.0).contains(&q) {
            return Err(self
                .err(
                    ctx,
                    pos("quantum_yield"),
                    format!("quantum_yield must be in [0, 1], got {q}"),
                )
                .with_hint("the fraction of the absorbed energy that is re-emitted"));
        }
        if params.emission <= params.excitation {
            let p = at
                .get("emission")
                .or(at.get("excitation"))
                .copied()
                .unwrap_or(b.pos);
            return Err(self
                .err(
                    ctx,
                    p,
                    format!(
                        "emission ({} nm) must be Stokes-shifted to a longer wavelength than excitation ({} nm)",
                        params.emission, params.excitation
                    ),
                )
                .with_hint("fluorescence re-emits at longer wavelengths than it absorbs, e.g. excitation 380 emission 450"));
        }
        if let Err(msg) = params.validate() {
            return Err(self.err(ctx, b.pos, format!("fluorescent: {msg}")));
        }
        Ok(ir::Fluorescence::Parametric {
            params,
            reflectance,
        })
    }

    /// The `reflectance` of a `fluorescent { }` block: a float (flat), a colour (linear
    /// sRGB), `spectrum "name"` (a catalogue reflectance) or `spectrum { <λ, v>, ... }`
    /// (points, linear in between). Every value lies in [0, 1].
    fn fluorescent_reflectance(
        &mut self,
        ctx: &Ctx,
        p: &Prop,
        v: &PropValue,
    ) -> Result<ir::SpectrumDesc> {
        use ir::SpectrumDesc as S;
        const HINT: &str = "a reflectance lies in [0, 1] (re-radiation is separate: quantum_yield)";
        match v {
            PropValue::Expr(e) => {
                if let ExprKind::Str(name) = &e.kind {
                    return Err(self
                        .err(ctx, e.pos, format!("a reflectance name needs `spectrum`: reflectance spectrum \"{name}\""))
                        .with_hint("reflectance 0.5, reflectance rgb <r, g, b>, reflectance spectrum \"colorchecker:3\" or reflectance spectrum { <400, 0.1>, <700, 0.8> }"));
                }
                match self.eval(ctx, e)? {
                    Num::F(x) => {
                        if !(0.0..=1.0).contains(&x) {
                            return Err(self
                                .err(ctx, e.pos, format!("reflectance {x} is outside [0, 1]"))
                                .with_hint(HINT));
                        }
                        Ok(S::Uniform(x))
                    }
                    Num::V(c) => {
                        if c.len() < 3 || c[3..].iter().any(|&x| x != 0.0) {
                            return Err(self
                                .err(ctx, e.pos, format!("a reflectance colour has 3 components (red, green, blue), found {}", c.len()))
                                .with_hint("rgb <r, g, b> (filter and transmit have no meaning here)"));
                        }
                        let rgb = [c[0], c[1], c[2]];
                        if rgb.iter().any(|x| !(0.0..=1.0).contains(x)) {
                            return Err(self
                                .err(
                                    ctx,
                                    e.pos,
                                    format!(
                                        "reflectance rgb <{}, {}, {}> is outside [0, 1]",
                                        rgb[0], rgb[1], rgb[2]
                                    ),
                                )
                                .with_hint(HINT));
                        }
                        Ok(S::Rgb(rgb))
                    }
                }
            }
            PropValue::List(list) => {
                if let [e] = list.as_slice() {
                    if let ExprKind::Str(name) = &e.kind {
                        if crate::spectral::named::lookup(name).is_none() {
                            return Err(self
                                .err(ctx, e.pos, format!("unknown spectrum \"{name}\""))
                                .with_hint("colorchecker:<patch> (1–24 or a name such as \"dark skin\"), or a CIE illuminant; see grammar/pov.ebnf"));
                        }
                        return Ok(S::Named(name.clone()));
                    }
                }
                if list.len() < 2 {
                    return Err(self
                        .err(ctx, p.pos, format!("a spectrum needs at least 2 points <λ, value>, found {}", list.len()))
                        .with_hint("spectrum { <400, 0.1>, <700, 0.8> } (λ in nm, ascending; linear in between)"));
                }
                let (mut wavelengths, mut values) = (Vec::new(), Vec::new());
                for e in list {
                    let (l, x) = match self.eval(ctx, e)? {
                        Num::V(v) if v.len() == 2 => (v[0], v[1]),
                        _ => {
                            return Err(self
                                .err(ctx, e.pos, "a spectrum point is a 2-vector <λ, value>")
                                .with_hint("spectrum { <400, 0.1>, <700, 0.8> } (λ in nm)"));
                        }
                    };
                    if !(l > 0.0) {
                        return Err(self
                            .err(ctx, e.pos, format!("wavelength {l} nm must be > 0"))
                            .with_hint("λ in nm, e.g. <550, 0.5>"));
                    }
                    if let Some(&prev) = wavelengths.last() {
                        if l <= prev {
                            return Err(self
                                .err(
                                    ctx,
                                    e.pos,
                                    format!("wavelengths must ascend: {l} nm after {prev} nm"),
                                )
                                .with_hint("write the points in increasing λ, each λ once"));
                        }
                    }
                    if !(0.0..=1.0).contains(&x) {
                        return Err(self
                            .err(
                                ctx,
                                e.pos,
                                format!("reflectance {x} at {l} nm is outside [0, 1]"),
                            )
                            .with_hint(HINT));
                    }
                    wavelengths.push(l);
                    values.push(x);
                }
                Ok(S::Pointwise {
                    wavelengths,
                    values,
                })
            }
            _ => Err(self.err(ctx, p.pos, "expected a reflectance")),
        }
    }

    fn texture(&mut self, ctx: &Ctx, b: &Block, base: Option<Tex>) -> Result<Tex> {
        let mut t = base.unwrap_or_default();
        if let Some(e) = &b.base {
            match self.ident_value(ctx, e)? {
                Some(Value::Texture(u)) => t = u,
                Some(v) => {
                    let k = v.kind();
                    return Err(self.err(ctx, e.pos, format!("expected a texture, found a {k}")));
                }
                None => return Err(self.err(ctx, e.pos, "expected a texture name")),
            }
        }
        for p in &b.props {
            match (p.name.as_str(), &p.value) {
                ("pigment", PropValue::Block(pb)) => {
                    let old = t.pigment.take();
                    t.pigment = Some(self.pigment(ctx, pb, old)?);
                }
                ("finish", PropValue::Block(fb)) => {
                    let old = std::mem::take(&mut t.finish);
                    t.finish = self.finish(ctx, fb, old)?;
                }
                (_, PropValue::Unsupported) => self.unsupported(ctx, &p.name, p.pos, "")?,
                _ => {
                    self.transform_prop(ctx, p)?;
                }
            }
        }
        Ok(t)
    }

    fn interior(&mut self, ctx: &Ctx, b: &Block, base: Option<Int>) -> Result<Int> {
        let mut it = base.unwrap_or_default();
        if let Some(e) = &b.base {
            match self.ident_value(ctx, e)? {
                Some(Value::Interior(j)) => it = j,
                Some(v) => {
                    let k = v.kind();
                    return Err(self.err(ctx, e.pos, format!("expected an interior, found a {k}")));
                }
                None => return Err(self.err(ctx, e.pos, "expected an interior name")),
            }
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

    fn material(&mut self, ctx: &Ctx, b: &Block) -> Result<Mat> {
        let mut m = Mat::default();
        if let Some(e) = &b.base {
            match self.ident_value(ctx, e)? {
                Some(Value::Material(n)) => m = n,
                Some(v) => {
                    let k = v.kind();
                    return Err(self.err(ctx, e.pos, format!("expected a material, found a {k}")));
                }
                None => return Err(self.err(ctx, e.pos, "expected a material name")),
            }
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
                    self.transform_prop(ctx, p)?;
                }
            }
        }
        Ok(m)
    }

    // ---- camera --------------------------------------------------------------------

    fn camera_block(&mut self, ctx: &Ctx, b: &Block) -> Result<CamVal> {
        let mut c = CamVal {
            location: DVec3::ZERO,
            direction: DVec3::Z,
            right: DVec3::new(1.33, 0.0, 0.0),
            up: DVec3::Y,
            sky: DVec3::Y,
            angle: None,
            look_at: None,
            transform: DMat4::IDENTITY,
            span: self.span(ctx, b.pos),
        };
        if let Some(e) = &b.base {
            match self.ident_value(ctx, e)? {
                Some(Value::Camera(d)) => c = *d,
                _ => return Err(self.err(ctx, e.pos, "expected a camera name")),
            }
            c.span = self.span(ctx, b.pos);
        }
        for p in &b.props {
            match p.name.as_str() {
                "perspective" => {}
                "location" => c.location = self.vec3(ctx, self.prop_expr(ctx, p)?)?,
                "look_at" => c.look_at = Some(self.vec3(ctx, self.prop_expr(ctx, p)?)?),
                "right" => c.right = self.vec3(ctx, self.prop_expr(ctx, p)?)?,
                "up" => c.up = self.vec3(ctx, self.prop_expr(ctx, p)?)?,
                "direction" => c.direction = self.vec3(ctx, self.prop_expr(ctx, p)?)?,
                "sky" => c.sky = self.vec3(ctx, self.prop_expr(ctx, p)?)?,
                "angle" => {
                    let e = self.prop_expr(ctx, p)?;
                    let a = self.float(ctx, e)?;
                    if !(a > 0.0 && a < 180.0) {
                        return Err(self.err(
                            ctx,
                            e.pos,
                            format!("camera angle must lie in (0, 180) degrees, found {a}"),
                        ));
                    }
                    c.angle = Some(a);
                }
                _ if matches!(p.value, PropValue::Unsupported) => self.unsupported(
                    ctx,
                    &p.name,
                    p.pos,
                    "spektral has a perspective camera only",
                )?,
                _ => {
                    if let Some(t) = self.transform_prop(ctx, p)? {
                        c.transform = t * c.transform;
                    }
                }
            }
        }
        for (v, what) in [(c.right, "right"), (c.up, "up"), (c.direction, "direction")] {
            if v.length() == 0.0 {
                return Err(Diagnostic::at(
                    &c.span,
                    format!("the camera's {what} vector is zero"),
                ));
            }
        }
        Ok(c)
    }

    /// The camera in POV space after POV's fixed order (right, direction, angle, up, sky,
    /// location, look_at) and the camera's transforms: (location, direction, right, up,
    /// target for light intensities).
    fn camera_frame(&self, c: &CamVal) -> Result<(DVec3, DVec3, DVec3, DVec3, DVec3)> {
        let mut right = c.right;
        let mut up = c.up;
        let mut dir = c.direction;
        if let Some(a) = c.angle {
            dir = dir.normalize() * (0.5 * right.length() / (a.to_radians() * 0.5).tan());
        }
        let mut target = c.location;
        if let Some(la) = c.look_at {
            let d = la - c.location;
            if d.length() < 1e-12 {
                return Err(Diagnostic::at(
                    &c.span,
                    "the camera's look_at is its location",
                ));
            }
            // POV keeps the handedness of (up, direction, right) through look_at.
            let handed = if up.cross(dir).dot(right) < 0.0 {
                -1.0
            } else {
                1.0
            };
            dir = d.normalize() * dir.length();
            let r = c.sky.cross(dir);
            if r.length() < 1e-12 * dir.length() * c.sky.length().max(1e-300) {
                return Err(Diagnostic::at(
                    &c.span,
                    "the camera's sky is parallel to its view direction",
                )
                .with_hint("give a sky vector (e.g. sky z) that is not along location → look_at"));
            }
            right = r.normalize() * right.length() * handed;
            up = dir.cross(right).normalize() * up.length() * handed;
            target = la;
        }
        let t = c.transform;
        Ok((
            t.transform_point3(c.location),
            t.transform_vector3(dir),
            t.transform_vector3(right),
            t.transform_vector3(up),
            t.transform_point3(target),
        ))
    }

    // ---- objects -------------------------------------------------------------------

    fn object(&mut self, ctx: &Ctx, o: &Object) -> Result<Option<Obj>> {
        let span = self.span(ctx, o.pos);
        let Some(mut obj) = self.object_kind(ctx, o, span)? else {
            return Ok(None);
        };
        // Declared unions of unions double at every step and many declared meshes add up
        // (both found by fuzzing): stop before memory does, counting what is built now (a
        // copy of a declared object costs its whole size; a union only itself, its children
        // were counted as they were built).
        let cost = match (&o.kind, &obj.kind) {
            (ObjectKind::Ident(_), _) => obj.size(),
            (_, ObjKind::Union(_)) => (1, 0),
            _ => obj.size(),
        };
        self.built = (self.built.0 + cost.0, self.built.1 + cost.1);
        if self.built.0 > MAX_OBJECTS || self.built.1 > MAX_TRIANGLES {
            return Err(self
                .err(
                    ctx,
                    o.pos,
                    format!(
                        "the scene has grown to {} objects and {} triangles here, more than spektral accepts ({MAX_OBJECTS} objects, {MAX_TRIANGLES} triangles, counting every copy of a declared object)",
                        self.built.0, self.built.1
                    ),
                )
                .with_hint("a mesh counts as one object: merge many small objects into a mesh2"));
        }
        self.modifiers(ctx, &mut obj, &o.mods)?;
        Ok(Some(obj))
    }

    fn object_kind(&mut self, ctx: &Ctx, o: &Object, span: Span) -> Result<Option<Obj>> {
        Ok(Some(match &o.kind {
            ObjectKind::Primitive { name, args } => Obj {
                kind: self.primitive(ctx, o.pos, name, args)?,
                transform: DMat4::IDENTITY,
                texture: None,
                interior: None,
                no_shadow: false,
                open: false,
                span,
            },
            ObjectKind::Ident(n) => match self.lookup(n) {
                Some(Value::Object(b)) => {
                    let mut b = (**b).clone();
                    b.span = span;
                    b
                }
                Some(v) => {
                    let k = v.kind();
                    return Err(self.err(ctx, o.pos, format!("`{n}` is a {k}, not an object")));
                }
                None => {
                    return Err(self
                        .err(ctx, o.pos, format!("undefined identifier `{n}`"))
                        .with_hint(format!("declare it first: #declare {n} = sphere {{ ... }}")));
                }
            },
            ObjectKind::Union { children, .. } => {
                let mut kids = Vec::new();
                for c in children {
                    if let Some(k) = self.object(ctx, c)? {
                        kids.push(k);
                    }
                }
                self.bare(ObjKind::Union(kids), span)
            }
            ObjectKind::Mesh(tris) => {
                let mut positions = Vec::new();
                let mut normals = Vec::new();
                let mut smooth = false;
                for t in tris {
                    if let Some(m) = t.mods.first() {
                        return Err(self.err(ctx, m.pos, format!("`{}` on a single triangle of a mesh is not in spektral's POV subset; see grammar/pov.ebnf", m.name))
                            .with_hint("give the texture to the whole mesh"));
                    }
                    let ObjectKind::Primitive { name, args } = &t.kind else {
                        unreachable!()
                    };
                    let k = self.primitive(ctx, t.pos, name, args)?;
                    let ObjKind::Mesh {
                        positions: p,
                        normals: n,
                        ..
                    } = k
                    else {
                        unreachable!()
                    };
                    if !n.is_empty() {
                        smooth = true;
                    }
                    let face = (p[1] - p[0]).cross(p[2] - p[0]).normalize_or_zero();
                    normals.extend(if n.is_empty() { vec![face; 3] } else { n });
                    positions.extend(p);
                }
                if !smooth {
                    normals.clear();
                }
                let indices = (0..positions.len() as u32).collect();
                self.bare(
                    ObjKind::Mesh {
                        positions,
                        normals,
                        indices,
                    },
                    span,
                )
            }
            ObjectKind::Mesh2 {
                vertices,
                normals,
                faces,
                normal_indices,
            } => self.mesh2(ctx, o.pos, vertices, normals, faces, normal_indices, span)?,
            ObjectKind::Light { position } => {
                let position = self.vec3(ctx, position)?;
                self.bare(
                    ObjKind::Light(LightVal {
                        position,
                        colour: [1.0; 3],
                        kind: LightKind::Point,
                        fade_distance: None,
                        fade_power: None,
                        point_at: DVec3::ZERO,
                        radius: None,
                        falloff: None,
                        tightness: None,
                    }),
                    span,
                )
            }
            ObjectKind::Unsupported(what) => {
                self.unsupported(ctx, what, o.pos, "")?;
                return Ok(None);
            }
        }))
    }

    /// The string of `keyword "NAME"`.
    fn catalogue_name(&self, ctx: &Ctx, e: &Expr, keyword: &str) -> Result<String> {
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

    fn bare(&self, kind: ObjKind, span: Span) -> Obj {
        Obj {
            kind,
            transform: DMat4::IDENTITY,
            texture: None,
            interior: None,
            no_shadow: false,
            open: false,
            span,
        }
    }

    fn primitive(&mut self, ctx: &Ctx, pos: Pos, name: &str, args: &[Expr]) -> Result<ObjKind> {
        let (counts, names): (&[usize], &str) = match name {
            "sphere" => (&[2], "center, radius"),
            "box" => (&[2], "corner1, corner2"),
            "plane" => (&[2], "normal, distance"),
            "cylinder" => (&[3], "base point, cap point, radius"),
            "cone" => (&[4], "base point, base radius, cap point, cap radius"),
            "torus" => (&[2], "major radius, minor radius"),
            "disc" => (&[3, 4], "center, normal, radius [, hole radius]"),
            "triangle" => (&[3], "three corners"),
            "smooth_triangle" => (&[6], "corner1, normal1, corner2, normal2, corner3, normal3"),
            _ => unreachable!("{name}"),
        };
        if !counts.contains(&args.len()) {
            let n = counts
                .iter()
                .map(|c| c.to_string())
                .collect::<Vec<_>>()
                .join(" or ");
            return Err(self
                .err(
                    ctx,
                    pos,
                    format!(
                        "`{name}` takes {n} arguments ({names}), found {}",
                        args.len()
                    ),
                )
                .with_hint(GRAMMAR_OBJECT_HINT));
        }
        let positive = |l: &Self, v: f64, e: &Expr, what: &str| -> Result<f64> {
            if v > 0.0 {
                Ok(v)
            } else {
                Err(l.err(
                    ctx,
                    e.pos,
                    format!("{name}: the {what} must be positive, found {v}"),
                ))
            }
        };
        let nonneg = |l: &Self, v: f64, e: &Expr, what: &str| -> Result<f64> {
            if v >= 0.0 {
                Ok(v)
            } else {
                Err(l.err(
                    ctx,
                    e.pos,
                    format!("{name}: the {what} must not be negative, found {v}"),
                ))
            }
        };
        Ok(match name {
            "sphere" => {
                let c = self.vec3(ctx, &args[0])?;
                let r = self.float(ctx, &args[1])?;
                ObjKind::Sphere {
                    c,
                    r: positive(self, r, &args[1], "radius")?,
                }
            }
            "box" => {
                let a = self.vec3(ctx, &args[0])?;
                let b = self.vec3(ctx, &args[1])?;
                let d = (b - a).abs();
                if d.x == 0.0 || d.y == 0.0 || d.z == 0.0 {
                    return Err(self.err(ctx, pos, "box: the corners give it zero thickness"));
                }
                ObjKind::Box { a, b }
            }
            "plane" => {
                let n = self.vec3(ctx, &args[0])?;
                if n.length() == 0.0 {
                    return Err(self.err(ctx, args[0].pos, "plane: the normal is zero"));
                }
                ObjKind::Plane {
                    n,
                    d: self.float(ctx, &args[1])?,
                }
            }
            "cylinder" => {
                let a = self.vec3(ctx, &args[0])?;
                let b = self.vec3(ctx, &args[1])?;
                let r = self.float(ctx, &args[2])?;
                if (b - a).length() == 0.0 {
                    return Err(self.err(ctx, pos, "cylinder: base and cap are the same point"));
                }
                ObjKind::Cylinder {
                    a,
                    b,
                    r: positive(self, r, &args[2], "radius")?,
                }
            }
            "cone" => {
                let a = self.vec3(ctx, &args[0])?;
                let ra = self.float(ctx, &args[1])?;
                let b = self.vec3(ctx, &args[2])?;
                let rb = self.float(ctx, &args[3])?;
                let ra = nonneg(self, ra, &args[1], "base radius")?;
                let rb = nonneg(self, rb, &args[3], "cap radius")?;
                if (b - a).length() == 0.0 {
                    return Err(self.err(ctx, pos, "cone: base and cap are the same point"));
                }
                if ra == 0.0 && rb == 0.0 {
                    return Err(self.err(ctx, pos, "cone: both radii are zero"));
                }
                ObjKind::Cone { a, ra, b, rb }
            }
            "torus" => {
                let major = self.float(ctx, &args[0])?;
                let minor = self.float(ctx, &args[1])?;
                ObjKind::Torus {
                    major: positive(self, major, &args[0], "major radius")?,
                    minor: positive(self, minor, &args[1], "minor radius")?,
                }
            }
            "disc" => {
                let c = self.vec3(ctx, &args[0])?;
                let n = self.vec3(ctx, &args[1])?;
                if n.length() == 0.0 {
                    return Err(self.err(ctx, args[1].pos, "disc: the normal is zero"));
                }
                let r = self.float(ctx, &args[2])?;
                let r = positive(self, r, &args[2], "radius")?;
                let hole = match args.get(3) {
                    Some(e) => {
                        let h = self.float(ctx, e)?;
                        let h = nonneg(self, h, e, "hole radius")?;
                        if h >= r {
                            return Err(self.err(
                                ctx,
                                e.pos,
                                "disc: the hole is as large as the disc",
                            ));
                        }
                        h
                    }
                    None => 0.0,
                };
                ObjKind::Disc { c, n, r, hole }
            }
            "triangle" => {
                let mut p = Vec::new();
                for a in args {
                    p.push(self.vec3(ctx, a)?);
                }
                ObjKind::Mesh {
                    positions: p,
                    normals: Vec::new(),
                    indices: vec![0, 1, 2],
                }
            }
            _ => {
                let mut p = Vec::new();
                let mut n = Vec::new();
                for (k, a) in args.iter().enumerate() {
                    let v = self.vec3(ctx, a)?;
                    if k % 2 == 0 {
                        p.push(v);
                    } else {
                        n.push(v.normalize_or_zero());
                    }
                }
                ObjKind::Mesh {
                    positions: p,
                    normals: n,
                    indices: vec![0, 1, 2],
                }
            }
        })
    }

    #[allow(clippy::too_many_arguments)]
    fn mesh2(
        &mut self,
        ctx: &Ctx,
        pos: Pos,
        vertices: &[Expr],
        normals: &[Expr],
        faces: &[Expr],
        normal_indices: &[Expr],
        span: Span,
    ) -> Result<Obj> {
        let list = |l: &mut Self, items: &[Expr], what: &str| -> Result<Vec<DVec3>> {
            let Some((count, rest)) = items.split_first() else {
                return Err(l.err(
                    ctx,
                    pos,
                    format!("{what} is empty: it starts with the number of entries"),
                ));
            };
            let n = l.float(ctx, count)?;
            if n != rest.len() as f64 {
                return Err(l.err(
                    ctx,
                    count.pos,
                    format!("{what} says {n} entries but lists {}", rest.len()),
                ));
            }
            rest.iter().map(|e| l.vec3(ctx, e)).collect()
        };
        let v = list(self, vertices, "vertex_vectors")?;
        let n = if normals.is_empty() {
            Vec::new()
        } else {
            list(self, normals, "normal_vectors")?
        };
        let check = |l: &Self,
                     idx: &[DVec3],
                     bound: usize,
                     what: &str,
                     items: &[Expr]|
         -> Result<Vec<u32>> {
            let mut out = Vec::new();
            for (k, t) in idx.iter().enumerate() {
                for c in [t.x, t.y, t.z] {
                    if c < 0.0 || c.fract() != 0.0 || c as usize >= bound {
                        return Err(l.err(
                            ctx,
                            items[k + 1].pos,
                            format!("{what}: index {c} is not one of the {bound} vectors"),
                        ));
                    }
                    out.push(c as u32);
                }
            }
            Ok(out)
        };
        let f = list(self, faces, "face_indices")?;
        let fi = check(self, &f, v.len(), "face_indices", faces)?;
        let (positions, normals, indices) = if n.is_empty() {
            (v, Vec::new(), fi)
        } else if normal_indices.is_empty() {
            if n.len() != v.len() {
                return Err(self.err(
                    ctx,
                    pos,
                    format!(
                        "mesh2 has {} normal_vectors for {} vertex_vectors: give normal_indices",
                        n.len(),
                        v.len()
                    ),
                ));
            }
            (v, n.iter().map(|x| x.normalize_or_zero()).collect(), fi)
        } else {
            let ni = list(self, normal_indices, "normal_indices")?;
            if ni.len() != f.len() {
                return Err(self.err(
                    ctx,
                    pos,
                    format!(
                        "mesh2 has {} normal_indices for {} face_indices",
                        ni.len(),
                        f.len()
                    ),
                ));
            }
            let nidx = check(self, &ni, n.len(), "normal_indices", normal_indices)?;
            // Different indices for positions and normals: one vertex per corner.
            let p: Vec<DVec3> = fi.iter().map(|&k| v[k as usize]).collect();
            let nn: Vec<DVec3> = nidx
                .iter()
                .map(|&k| n[k as usize].normalize_or_zero())
                .collect();
            (p, nn, (0..fi.len() as u32).collect())
        };
        Ok(self.bare(
            ObjKind::Mesh {
                positions,
                normals,
                indices,
            },
            span,
        ))
    }

    fn modifiers(&mut self, ctx: &Ctx, obj: &mut Obj, mods: &[Prop]) -> Result<()> {
        for p in mods {
            if let Some(t) = self.transform_prop(ctx, p)? {
                obj.transform = t * obj.transform;
                continue;
            }
            let is_light = matches!(obj.kind, ObjKind::Light(_));
            let span = self.span(ctx, p.pos);
            match (p.name.as_str(), &p.value) {
                (_, PropValue::Unsupported) => self.unsupported(ctx, &p.name, p.pos, "")?,
                (
                    "color" | "spotlight" | "parallel" | "shadowless" | "point_at" | "radius"
                    | "falloff" | "tightness" | "fade_distance" | "fade_power"
                    | "media_interaction" | "media_attenuation",
                    v,
                ) => {
                    let ObjKind::Light(l) = &mut obj.kind else {
                        return Err(self.err(
                            ctx,
                            p.pos,
                            format!("`{}` is a light_source property", p.name),
                        ));
                    };
                    let mut l = l.clone();
                    match (p.name.as_str(), v) {
                        ("color", PropValue::Expr(e)) => l.colour = self.colour3(ctx, e)?,
                        ("spotlight", _) => l.kind = LightKind::Spot,
                        ("parallel", _) => l.kind = LightKind::Parallel,
                        ("fade_distance", PropValue::Expr(e)) => {
                            let v = self.float(ctx, e)?;
                            if v <= 0.0 {
                                return Err(self.err(
                                    ctx,
                                    e.pos,
                                    format!("fade_distance must be positive, found {v}"),
                                ));
                            }
                            l.fade_distance = Some(v);
                        }
                        ("fade_power", PropValue::Expr(e)) => {
                            l.fade_power = Some(self.float(ctx, e)?)
                        }
                        ("point_at", PropValue::Expr(e)) => l.point_at = self.vec3(ctx, e)?,
                        ("radius" | "falloff" | "tightness", PropValue::Expr(e)) => {
                            let v = self.float(ctx, e)?;
                            let ok = match p.name.as_str() {
                                "tightness" => v >= 0.0,
                                _ => (0.0..=90.0).contains(&v),
                            };
                            if !ok {
                                return Err(self.err(
                                    ctx,
                                    e.pos,
                                    format!(
                                        "{} {v} is out of range ({})",
                                        p.name,
                                        if p.name == "tightness" {
                                            "≥ 0"
                                        } else {
                                            "0 to 90 degrees"
                                        }
                                    ),
                                ));
                            }
                            match p.name.as_str() {
                                "radius" => l.radius = Some(v),
                                "falloff" => l.falloff = Some(v),
                                _ => l.tightness = Some(v),
                            }
                        }
                        ("shadowless", _) => {
                            self.warn(
                                &span,
                                "shadowless lights are lowered as ordinary point lights",
                            );
                        }
                        (_, PropValue::Expr(e)) => {
                            self.eval(ctx, e)?;
                        }
                        _ => {}
                    }
                    obj.kind = ObjKind::Light(l);
                }
                _ if is_light => {
                    return Err(self.err(
                        ctx,
                        p.pos,
                        format!("`{}` does not apply to a light_source", p.name),
                    ));
                }
                ("texture", PropValue::Block(b)) => obj.texture = Some(self.texture(ctx, b, None)?),
                ("pigment", PropValue::Block(b)) => {
                    let mut t = obj.texture.take().unwrap_or_default();
                    let old = t.pigment.take();
                    t.pigment = Some(self.pigment(ctx, b, old)?);
                    obj.texture = Some(t);
                }
                ("finish", PropValue::Block(b)) => {
                    let mut t = obj.texture.take().unwrap_or_default();
                    let old = std::mem::take(&mut t.finish);
                    t.finish = self.finish(ctx, b, old)?;
                    obj.texture = Some(t);
                }
                ("interior", PropValue::Block(b)) => {
                    let old = obj.interior.take();
                    obj.interior = Some(self.interior(ctx, b, old)?);
                }
                ("material", PropValue::Block(b)) => {
                    let m = self.material(ctx, b)?;
                    if m.texture.is_some() {
                        obj.texture = m.texture;
                    }
                    if m.interior.is_some() {
                        obj.interior = m.interior;
                    }
                }
                ("no_shadow", _) => obj.no_shadow = true,
                ("open", _) => {
                    if !matches!(obj.kind, ObjKind::Cylinder { .. } | ObjKind::Cone { .. }) {
                        return Err(self.err(
                            ctx,
                            p.pos,
                            "`open` applies to cylinder and cone only",
                        ));
                    }
                    obj.open = true;
                }
                ("hollow" | "sturm", v) => {
                    if let PropValue::Expr(e) = v {
                        self.eval(ctx, e)?;
                    }
                }
                ("inside_vector", PropValue::Expr(e)) => {
                    if !matches!(obj.kind, ObjKind::Mesh { .. }) {
                        return Err(self.err(
                            ctx,
                            p.pos,
                            "`inside_vector` applies to mesh and mesh2 only",
                        ));
                    }
                    self.vec3(ctx, e)?;
                }
                _ => return Err(self.err(ctx, p.pos, format!("`{}` cannot be used here", p.name))),
            }
        }
        Ok(())
    }

    // ---- the scene -----------------------------------------------------------------

    fn scene(&mut self) -> Result<ir::Scene> {
        let cam = match self.camera.clone() {
            Some(c) => c,
            None => {
                let span = self.root.clone();
                self.warn(
                    &span,
                    "no camera: POV-Ray's default camera at the origin looking along +z",
                );
                CamVal {
                    location: DVec3::ZERO,
                    direction: DVec3::Z,
                    right: DVec3::new(1.33, 0.0, 0.0),
                    up: DVec3::Y,
                    sky: DVec3::Y,
                    angle: None,
                    look_at: None,
                    transform: DMat4::IDENTITY,
                    span,
                }
            }
        };
        let (loc, dir, right, up, target) = self.camera_frame(&cam)?;
        let (o, d, r, u) = (fv(loc), fv(dir), fv(right), fv(up));
        let dir_n = d.normalize();
        let left = u.cross(d);
        if left.length() < 1e-12 * u.length() * d.length() {
            return Err(Diagnostic::at(
                &cam.span,
                "the camera's up is parallel to its direction",
            ));
        }
        let left = left.normalize();
        let up_n = dir_n.cross(left);
        if left.dot(-r.normalize()) < 0.0 {
            self.warn(&cam.span, "the camera is mirrored (a right-handed right vector): spektral renders it unmirrored");
        }
        if u.dot(d).abs() > 1e-6 * u.length() * d.length()
            || r.dot(d).abs() > 1e-6 * r.length() * d.length()
        {
            self.warn(&cam.span, "the camera's up or right is not perpendicular to its direction: spektral uses a perpendicular frame");
        }
        let aspect = u.length() / r.length();
        let film_aspect = self.height as f64 / self.width as f64;
        if (aspect / film_aspect - 1.0).abs() > 0.01 {
            self.warn(
                &cam.span,
                format!(
                    "|up|/|right| = {aspect:.4} but the film is {}×{} ({film_aspect:.4}): POV-Ray would stretch the image, spektral keeps square pixels (use right x*image_width/image_height)",
                    self.width, self.height
                ),
            );
        }
        let fov_x = 2.0 * (0.5 * r.length() / d.length()).atan().to_degrees();
        let sensor = ir::Sensor {
            kind: ir::SensorKind::Perspective { fov_x },
            to_world: DMat4::from_cols(
                left.extend(0.0),
                up_n.extend(0.0),
                dir_n.extend(0.0),
                o.extend(1.0),
            ),
            near_clip: NEAR_CLIP,
            far_clip: FAR_CLIP,
            film: ir::Film {
                width: self.width,
                height: self.height,
                pixel_format: ir::PixelFormat::Rgb,
                component_format: ir::ComponentFormat::Float32,
                filter: ir::Filter::Box { radius: 0.5 },
            },
            sampler: ir::Sampler {
                kind: ir::SamplerKind::Independent,
                sample_count: SAMPLE_COUNT,
                seed: 0,
            },
            span: cam.span.clone(),
        };
        let mut out = Out {
            shapes: Vec::new(),
            emitters: Vec::new(),
            camera: o,
            target: fv(target),
        };
        let objects = std::mem::take(&mut self.objects);
        for obj in &objects {
            self.flatten(obj, DMat4::IDENTITY, None, None, &mut out)?;
        }
        Ok(ir::Scene {
            integrator: ir::Integrator::Path {
                max_depth: -1,
                rr_depth: 5,
                hide_emitters: false,
            },
            sensor,
            shapes: out.shapes,
            emitters: out.emitters,
        })
    }

    fn flatten(
        &mut self,
        obj: &Obj,
        parent: DMat4,
        tex: Option<&Tex>,
        int: Option<&Int>,
        out: &mut Out,
    ) -> Result<()> {
        let tf = parent * obj.transform;
        let tex = obj.texture.as_ref().or(tex);
        let int = obj.interior.as_ref().or(int);
        let det = DMat3::from_mat4(tf).determinant();
        if det.abs() < 1e-300 {
            return Err(Diagnostic::at(
                &obj.span,
                "the transforms of this object are singular (they flatten it)",
            ));
        }
        let rh = to_right_handed(tf);
        if obj.no_shadow {
            self.warn(
                &obj.span,
                "no_shadow has no counterpart in the IR: the object casts shadows",
            );
        }
        let (kind, placement, open) = match &obj.kind {
            ObjKind::Union(children) => {
                for c in children {
                    self.flatten(c, tf, tex, int, out)?;
                }
                return Ok(());
            }
            ObjKind::Light(l) => {
                let span = obj.span.clone();
                let p = fv(tf.transform_point3(l.position));
                let at = fv(tf.transform_point3(l.point_at));
                if let LightKind::Parallel = l.kind {
                    let Some(direction) = (at - p).try_normalize() else {
                        return Err(Diagnostic::at(
                            &span,
                            "a parallel light's point_at equals its location: no direction",
                        ));
                    };
                    if l.fade_distance.is_some() || l.fade_power.is_some() {
                        self.warn(
                            &span,
                            "fade_distance/fade_power of a parallel light are ignored (a directional light has no distance)",
                        );
                    }
                    // E = π·colour: what a point light of the same colour gives at the
                    // look_at distance (see the point light below), so a surface facing the
                    // light is as bright as in POV-Ray.
                    out.emitters.push(ir::Emitter::Directional {
                        direction,
                        irradiance: ir::SpectrumDesc::Rgb(l.colour.map(|c| c * PI)),
                        span,
                    });
                    return Ok(());
                }
                let dist = (p - out.target).length();
                let dist = if dist > 0.0 { dist } else { 1.0 };
                let mut scale = PI * dist * dist;
                if let Some(fd) = l.fade_distance {
                    let fp = l.fade_power.unwrap_or(1.0);
                    scale *= 2.0 / (1.0 + (dist / fd).powf(fp));
                } else if l.fade_power.is_some() {
                    self.warn(
                        &span,
                        "fade_power without fade_distance has no effect (as in POV-Ray)",
                    );
                }
                let intensity = ir::SpectrumDesc::Rgb(l.colour.map(|c| c * scale));
                if let LightKind::Spot = l.kind {
                    let to_world =
                        crate::parse::mitsuba::lower::look_at(p, at, None).ok_or_else(|| {
                            Diagnostic::at(
                                &span,
                                "a spotlight's point_at equals its location: no direction",
                            )
                        })?;
                    let (radius, falloff, tightness) = (
                        l.radius.unwrap_or(30.0),
                        l.falloff.unwrap_or(45.0),
                        l.tightness.unwrap_or(0.0),
                    );
                    if falloff < radius {
                        self.warn(
                            &span,
                            "falloff is smaller than radius: the cone ends at the radius",
                        );
                    }
                    let (beam_width, cutoff_angle) = spot_cone(radius, falloff, tightness);
                    if tightness > 0.0 {
                        self.warn(
                            &span,
                            format!(
                                "tightness {tightness} is approximated: cone {beam_width:.2}°–{cutoff_angle:.2}° with the half-intensity angle of POV-Ray's profile"
                            ),
                        );
                    }
                    out.emitters.push(ir::Emitter::Spot {
                        to_world,
                        intensity,
                        cutoff_angle,
                        beam_width,
                        texture: None,
                        span,
                    });
                    return Ok(());
                }
                out.emitters.push(ir::Emitter::Point {
                    position: p,
                    intensity,
                    span,
                });
                return Ok(());
            }
            ObjKind::Sphere { c, r } => (
                ir::ShapeKind::Sphere,
                DMat4::from_translation(fv(*c)) * DMat4::from_scale(DVec3::splat(*r)),
                false,
            ),
            ObjKind::Box { a, b } => {
                let (a, b) = (fv(*a), fv(*b));
                (
                    ir::ShapeKind::Cube,
                    DMat4::from_translation((a + b) * 0.5) * DMat4::from_scale((b - a).abs() * 0.5),
                    false,
                )
            }
            ObjKind::Plane { n, d } => {
                let n = fv(n.normalize());
                // Centre the rings where the camera looks: the look_at point projected onto
                // the plane (in the plane's own space, before the object's transforms).
                let inv = rh.inverse();
                let t = inv.transform_point3(out.target);
                let c = t - n * (t.dot(n) - *d);
                let scale = (out.target - out.camera).length().max(1e-6)
                    / DMat3::from_mat4(rh).determinant().abs().cbrt();
                (
                    ir::ShapeKind::Mesh(plane_mesh(c, n, scale)),
                    DMat4::IDENTITY,
                    true,
                )
            }
            ObjKind::Disc { c, n, r, hole } => {
                let (c, n) = (fv(*c), fv(n.normalize()));
                if *hole > 0.0 {
                    (
                        ir::ShapeKind::Mesh(annulus(c, n, *r, *hole)),
                        DMat4::IDENTITY,
                        true,
                    )
                } else {
                    (
                        ir::ShapeKind::Disk,
                        DMat4::from_translation(c)
                            * frame_z(n)
                            * DMat4::from_scale(DVec3::new(*r, *r, 1.0)),
                        true,
                    )
                }
            }
            ObjKind::Cylinder { a, b, r } => (
                ir::ShapeKind::Mesh(frustum(fv(*a), *r, fv(*b), *r, obj.open)),
                DMat4::IDENTITY,
                obj.open,
            ),
            ObjKind::Cone { a, ra, b, rb } => (
                ir::ShapeKind::Mesh(frustum(fv(*a), *ra, fv(*b), *rb, obj.open)),
                DMat4::IDENTITY,
                obj.open,
            ),
            ObjKind::Torus { major, minor } => (
                ir::ShapeKind::Mesh(torus(*major, *minor)),
                DMat4::IDENTITY,
                false,
            ),
            ObjKind::Mesh {
                positions,
                normals,
                indices,
            } => {
                let mut idx = indices.clone();
                // F reverses orientation: swap the winding to keep each face's sense.
                for t in idx.chunks_mut(3) {
                    t.swap(1, 2);
                }
                (
                    ir::ShapeKind::Mesh(ir::InlineMesh {
                        positions: positions.iter().map(|&p| fv(p)).collect(),
                        normals: normals.iter().map(|&n| fv(n)).collect(),
                        indices: idx,
                    }),
                    DMat4::IDENTITY,
                    true,
                )
            }
        };
        let to_world = rh * placement;
        let (bsdf, emitter) = self.bsdf_of(tex, int, &obj.span);
        // One-sided surfaces (emitters, fluorescent finishes) on open shapes face the camera.
        let one_sided = emitter.is_some() || matches!(bsdf, ir::Bsdf::Fluorescent(_));
        let mut kind = kind;
        let mut flip_normals = false;
        if let ir::ShapeKind::Mesh(m) = &mut kind {
            if det < 0.0 && m.normals.is_empty() {
                // A mirroring transform turns triangle faces inside out (a mesh with vertex
                // normals keeps their side: bind puts its geometric normal there).
                for t in m.indices.chunks_mut(3) {
                    t.swap(1, 2);
                }
            }
            if one_sided && open {
                face_camera(m, &to_world, out.camera);
            }
        } else if one_sided && open {
            // Disk, rectangle: emit toward the camera.
            let nm = DMat3::from_mat4(to_world).inverse().transpose();
            let n = nm * DVec3::Z;
            let c = to_world.transform_point3(DVec3::ZERO);
            flip_normals = n.dot(out.camera - c) < 0.0;
        }
        out.shapes.push(ir::Shape {
            kind,
            to_world,
            flip_normals,
            bsdf: Some(bsdf),
            emitter,
            id: None,
            span: obj.span.clone(),
        });
        Ok(())
    }

    /// The BSDF (wrapped in TwoSided, dielectrics aside) and area emitter of a texture and interior.
    fn bsdf_of(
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
                eta: S::Named(format!("mitsuba-ior:{name}.eta")),
                k: S::Named(format!("mitsuba-ior:{name}.k")),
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
                eta: S::Uniform(0.0),
                k: S::Uniform(1.0),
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
                None => {
                    if max3(diffuse) > 1.0 {
                        self.warn(span, "pigment × diffuse is above 1: clamped to 1");
                    }
                    ir::Bsdf::Diffuse {
                        reflectance: S::Rgb(diffuse.map(|x| x.min(1.0))),
                    }
                }
            }
        };
        let glow = fin.emission.filter(|e| max3(*e) > 0.0).or_else(|| {
            fin.ambient
                .map(|a| [0, 1, 2].map(|j| a[j] * self.ambient_light[j]))
                .filter(|a| max3(*a) > 0.0)
        });
        let emitter = glow.map(|g| ir::Emitter::Area {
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
        (bsdf, emitter)
    }
}

const GRAMMAR_FUNCTIONS_HINT: &str = "see the rule `call` in grammar/pov.ebnf";
const GRAMMAR_OBJECT_HINT: &str = "see the rule `primitive` in grammar/pov.ebnf";

struct Out {
    shapes: Vec<ir::Shape>,
    emitters: Vec<ir::Emitter>,
    /// Camera location and look_at target, right-handed.
    camera: DVec3,
    target: DVec3,
}

/// A rotation taking +z to `n` (unit), right-handed.
fn frame_z(n: DVec3) -> DMat4 {
    let t = if n.x.abs() < 0.9 { DVec3::X } else { DVec3::Y };
    let u = t.cross(n).normalize();
    let v = n.cross(u);
    DMat4::from_cols(u.extend(0.0), v.extend(0.0), n.extend(0.0), DVec4::W)
}

/// Appends triangle (a, b, c), wound so that its geometric normal agrees with `outward`.
fn push_tri(m: &mut ir::InlineMesh, a: u32, b: u32, c: u32, outward: DVec3) {
    let p = &m.positions;
    let ng = (p[b as usize] - p[a as usize]).cross(p[c as usize] - p[a as usize]);
    if ng.dot(outward) >= 0.0 {
        m.indices.extend([a, b, c]);
    } else {
        m.indices.extend([a, c, b]);
    }
}

fn vertex(m: &mut ir::InlineMesh, p: DVec3, n: DVec3) -> u32 {
    m.positions.push(p);
    m.normals.push(n);
    m.positions.len() as u32 - 1
}

/// A cylinder or cone from p0 (radius r0) to p1 (radius r1), SEGMENTS around, with flat
/// caps (where the radius is not zero) unless `open`. Normals point outward.
pub fn frustum(p0: DVec3, r0: f64, p1: DVec3, r1: f64, open: bool) -> ir::InlineMesh {
    let axis = p1 - p0;
    let h = axis.length();
    let w = axis / h;
    let fr = frame_z(w);
    let (u, v) = (fr.x_axis.truncate(), fr.y_axis.truncate());
    let mut m = ir::InlineMesh {
        positions: Vec::new(),
        normals: Vec::new(),
        indices: Vec::new(),
    };
    let dirs: Vec<DVec3> = (0..=SEGMENTS)
        .map(|i| {
            let a = 2.0 * PI * (i % SEGMENTS) as f64 / SEGMENTS as f64;
            u * a.cos() + v * a.sin()
        })
        .collect();
    let side: Vec<(u32, u32)> = dirs
        .iter()
        .map(|&d| {
            let n = (d * h + w * (r0 - r1)).normalize();
            (
                vertex(&mut m, p0 + d * r0, n),
                vertex(&mut m, p1 + d * r1, n),
            )
        })
        .collect();
    for i in 0..SEGMENTS {
        let (a0, a1) = side[i];
        let (b0, b1) = side[i + 1];
        let out = dirs[i] + dirs[i + 1];
        if r0 > 0.0 {
            push_tri(&mut m, a0, b0, b1, out);
        }
        if r1 > 0.0 {
            push_tri(&mut m, a0, b1, a1, out);
        }
    }
    if !open {
        for (p, r, n) in [(p0, r0, -w), (p1, r1, w)] {
            if r <= 0.0 {
                continue;
            }
            let c = vertex(&mut m, p, n);
            let ring: Vec<u32> = dirs[..SEGMENTS]
                .iter()
                .map(|&d| vertex(&mut m, p + d * r, n))
                .collect();
            for i in 0..SEGMENTS {
                push_tri(&mut m, c, ring[i], ring[(i + 1) % SEGMENTS], n);
            }
        }
    }
    m
}

/// POV's torus: in the x–z plane around the y axis (symmetric under z → −z, so the same in
/// both handednesses).
pub fn torus(major: f64, minor: f64) -> ir::InlineMesh {
    let mut m = ir::InlineMesh {
        positions: Vec::new(),
        normals: Vec::new(),
        indices: Vec::new(),
    };
    let (nu, nv) = (SEGMENTS, TORUS_TUBE_SEGMENTS);
    for i in 0..nu {
        let a = 2.0 * PI * i as f64 / nu as f64;
        for j in 0..nv {
            let b = 2.0 * PI * j as f64 / nv as f64;
            let n = DVec3::new(b.cos() * a.cos(), b.sin(), b.cos() * a.sin());
            let c = DVec3::new(major * a.cos(), 0.0, major * a.sin());
            vertex(&mut m, c + n * minor, n);
        }
    }
    let id = |i: usize, j: usize| ((i % nu) * nv + (j % nv)) as u32;
    for i in 0..nu {
        for j in 0..nv {
            let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
            let out = m.normals[a as usize] + m.normals[c as usize];
            push_tri(&mut m, a, b, c, out);
            push_tri(&mut m, a, c, d, out);
        }
    }
    m
}

/// An "infinite" plane through `c` with normal `n`: a disc of radius PLANE_RADIUS made of
/// rings of triangles that grow geometrically from 1% of `scale` (the camera's distance to
/// its target) at `c`. Small triangles near the centre keep the renderer's ray offsets
/// (which scale with a primitive's size) small where the camera looks; a single 1e4
/// rectangle loses every contact shadow.
pub fn plane_mesh(c: DVec3, n: DVec3, scale: f64) -> ir::InlineMesh {
    let fr = frame_z(n);
    let (u, v) = (fr.x_axis.truncate(), fr.y_axis.truncate());
    let mut m = ir::InlineMesh {
        positions: Vec::new(),
        normals: Vec::new(),
        indices: Vec::new(),
    };
    let centre = vertex(&mut m, c, n);
    let mut prev: Vec<u32> = Vec::new();
    let mut r = 0.01 * scale;
    loop {
        let ring: Vec<u32> = (0..SEGMENTS)
            .map(|i| {
                let a = 2.0 * PI * i as f64 / SEGMENTS as f64;
                vertex(&mut m, c + (u * a.cos() + v * a.sin()) * r, n)
            })
            .collect();
        for i in 0..SEGMENTS {
            let j = (i + 1) % SEGMENTS;
            if prev.is_empty() {
                push_tri(&mut m, centre, ring[i], ring[j], n);
            } else {
                push_tri(&mut m, prev[i], ring[i], ring[j], n);
                push_tri(&mut m, prev[i], ring[j], prev[j], n);
            }
        }
        prev = ring;
        if r >= PLANE_RADIUS {
            return m;
        }
        r = (r * PLANE_RING_GROWTH).min(PLANE_RADIUS);
    }
}

/// A disc with a hole, as a ring of SEGMENTS quads, facing `n`.
pub fn annulus(c: DVec3, n: DVec3, r: f64, hole: f64) -> ir::InlineMesh {
    let fr = frame_z(n);
    let (u, v) = (fr.x_axis.truncate(), fr.y_axis.truncate());
    let mut m = ir::InlineMesh {
        positions: Vec::new(),
        normals: Vec::new(),
        indices: Vec::new(),
    };
    let ring: Vec<(u32, u32)> = (0..SEGMENTS)
        .map(|i| {
            let a = 2.0 * PI * i as f64 / SEGMENTS as f64;
            let d = u * a.cos() + v * a.sin();
            (
                vertex(&mut m, c + d * hole, n),
                vertex(&mut m, c + d * r, n),
            )
        })
        .collect();
    for i in 0..SEGMENTS {
        let (a0, a1) = ring[i];
        let (b0, b1) = ring[(i + 1) % SEGMENTS];
        push_tri(&mut m, a0, a1, b1, n);
        push_tri(&mut m, a0, b1, b0, n);
    }
    m
}

/// Winds every triangle of an emitting open mesh to face the camera (area emitters are
/// one-sided in the IR; POV's glowing surfaces are seen from both sides).
fn face_camera(m: &mut ir::InlineMesh, to_world: &DMat4, camera: DVec3) {
    for t in m.indices.chunks_mut(3) {
        let p: Vec<DVec3> = t
            .iter()
            .map(|&k| to_world.transform_point3(m.positions[k as usize]))
            .collect();
        let ng = (p[1] - p[0]).cross(p[2] - p[0]);
        let centre = (p[0] + p[1] + p[2]) / 3.0;
        if ng.dot(camera - centre) < 0.0 {
            t.swap(1, 2);
        }
    }
}

/// For tests: evaluates a float or vector expression with no declarations.
pub fn eval_str(text: &str) -> Result<Num> {
    let file = Arc::new(PathBuf::from("<expr>"));
    let (rest, e) =
        grammar::expr(text).map_err(|_| Diagnostic::new(format!("cannot parse `{text}`")))?;
    if !rest.trim().is_empty() {
        return Err(Diagnostic::new(format!(
            "trailing text after the expression: `{rest}`"
        )));
    }
    let opts = PovOptions::default();
    let mut l = Lowerer {
        opts: &opts,
        warnings: Vec::new(),
        warned: HashSet::new(),
        globals: HashMap::new(),
        locals: vec![HashMap::new()],
        include_stack: Vec::new(),
        colors_inc: true,
        camera: None,
        objects: Vec::new(),
        built: (0, 0),
        ambient_light: [1.0; 3],
        width: DEFAULT_FILM_SIZE.0,
        height: DEFAULT_FILM_SIZE.1,
        root: Span::synthetic("<expr>"),
    };
    let ctx = Ctx::new(file, text);
    l.eval(&ctx, &e)
}
