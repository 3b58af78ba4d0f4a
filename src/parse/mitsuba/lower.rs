//! Stage 2 of the Mitsuba front end: the located node tree → `ir::Scene`.
//!
//! Each plugin is lowered bottom-up, as Mitsuba instantiates them: the children of an element
//! become its properties (named values and nested objects), the plugin reads the ones it
//! knows (with Mitsuba's defaults), and the first property it did not read is an error.

use super::xml::{Attr, Document, Node, check_attrs, resolve_file};
use crate::diag::{Diagnostic, Result, Span};
use crate::ir::{
    Bsdf, ComponentFormat, Emitter, Film, Filter, Integrator, Ior, MicrofacetDesc, MicrofacetKind,
    PixelFormat, PrincipledIor, RawValue, Roughness, Sampler, SamplerKind, Scene, Sensor,
    SensorKind, Shape, ShapeKind, SpectrumDesc, TexFilter, TexWrap, Texture,
};
use glam::{DMat3, DMat4, DVec3, DVec4};
use std::cell::Cell;
use std::collections::HashMap;
use std::path::{Path, PathBuf};

// ---------------------------------------------------------------------------------------------
// Mitsuba's defaults and tables (Mitsuba 3.9, checked against the `scalar_spectral` variant).

/// Film size when none is given.
pub const DEFAULT_FILM_SIZE: (u32, u32) = (768, 576);
/// `independent` sampler.
pub const DEFAULT_SAMPLE_COUNT: u32 = 4;
/// `perspective` without `fov`: this focal length on a 36 × 24 mm frame, along the diagonal.
pub const DEFAULT_FOCAL_LENGTH_MM: f64 = 50.0;
pub const DEFAULT_NEAR_CLIP: f64 = 0.01;
pub const DEFAULT_FAR_CLIP: f64 = 1e4;
pub const DEFAULT_GAUSSIAN_STDDEV: f64 = 0.5;
pub const DEFAULT_TENT_RADIUS: f64 = 1.0;
pub const BOX_RADIUS: f64 = 0.5;
pub const DEFAULT_DIFFUSE_REFLECTANCE: f64 = 0.5;

/// Mitsuba's table of named indices of refraction (its `dielectric` documentation).
pub const NAMED_IORS: &[(&str, f64)] = &[
    ("vacuum", 1.0),
    ("helium", 1.000036),
    ("hydrogen", 1.000132),
    ("air", 1.000277),
    ("carbon dioxide", 1.00045),
    ("water", 1.3330),
    ("acetone", 1.36),
    ("ethanol", 1.361),
    ("carbon tetrachloride", 1.461),
    ("glycerol", 1.4729),
    ("benzene", 1.501),
    ("silicone oil", 1.52045),
    ("bromine", 1.661),
    ("water ice", 1.31),
    ("fused quartz", 1.458),
    ("pyrex", 1.470),
    ("acrylic glass", 1.49),
    ("polypropylene", 1.49),
    ("bk7", 1.5046),
    ("sodium chloride", 1.544),
    ("amber", 1.55),
    ("pet", 1.5750),
    ("diamond", 2.419),
];

pub fn named_ior(name: &str) -> Option<f64> {
    NAMED_IORS.iter().find(|(n, _)| *n == name).map(|&(_, v)| v)
}

/// Sensor frame of Mitsuba's `perspective` camera for `focal_length`.
const FRAME_MM: (f64, f64) = (36.0, 24.0);

// ---------------------------------------------------------------------------------------------
// Field of view conversions.

/// The diagonal field of view (degrees) of a lens of `focal_mm` on a 36 × 24 mm frame.
pub fn focal_length_to_diagonal_fov(focal_mm: f64) -> f64 {
    let diag = (FRAME_MM.0 * FRAME_MM.0 + FRAME_MM.1 * FRAME_MM.1).sqrt();
    2.0 * (diag / (2.0 * focal_mm)).atan().to_degrees()
}

/// Mitsuba's `fov_axis` values.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FovAxis {
    X,
    Y,
    Diagonal,
    Smaller,
    Larger,
}

/// Converts a field of view along `axis` into the horizontal one, for a film of
/// `width` × `height` pixels (degrees in, degrees out).
pub fn fov_to_x(fov: f64, axis: FovAxis, width: u32, height: u32) -> f64 {
    let (w, h) = (width as f64, height as f64);
    let axis = match axis {
        FovAxis::Smaller => {
            if w <= h {
                FovAxis::X
            } else {
                FovAxis::Y
            }
        }
        FovAxis::Larger => {
            if w >= h {
                FovAxis::X
            } else {
                FovAxis::Y
            }
        }
        a => a,
    };
    let t = (fov.to_radians() * 0.5).tan();
    let tx = match axis {
        FovAxis::X => return fov,
        FovAxis::Y => t * w / h,
        FovAxis::Diagonal => t * w / (w * w + h * h).sqrt(),
        _ => unreachable!(),
    };
    2.0 * tx.atan().to_degrees()
}

// ---------------------------------------------------------------------------------------------
// Transforms.

/// `translate`.
pub fn translate(v: DVec3) -> DMat4 {
    DMat4::from_translation(v)
}

/// `scale`.
pub fn scale(v: DVec3) -> DMat4 {
    DMat4::from_scale(v)
}

/// `rotate` about `axis` by `angle_deg`, as Mitsuba builds it: Rodrigues' formula
/// c·I + s·[a]ₓ + (1 − c)·a·aᵀ with the axis as given (Mitsuba does not normalise it).
pub fn rotate(axis: DVec3, angle_deg: f64) -> DMat4 {
    let (s, c) = angle_deg.to_radians().sin_cos();
    let a = axis;
    let m = 1.0 - c;
    let rows = [
        [
            a.x * a.x * m + c,
            a.x * a.y * m - a.z * s,
            a.x * a.z * m + a.y * s,
        ],
        [
            a.y * a.x * m + a.z * s,
            a.y * a.y * m + c,
            a.y * a.z * m - a.x * s,
        ],
        [
            a.z * a.x * m - a.y * s,
            a.z * a.y * m + a.x * s,
            a.z * a.z * m + c,
        ],
    ];
    let r = DMat3::from_cols(
        DVec3::new(rows[0][0], rows[1][0], rows[2][0]),
        DVec3::new(rows[0][1], rows[1][1], rows[2][1]),
        DVec3::new(rows[0][2], rows[1][2], rows[2][2]),
    );
    DMat4::from_mat3(r)
}

/// A 4×4 matrix from 16 numbers in row-major order.
pub fn matrix_row_major(v: &[f64; 16]) -> DMat4 {
    DMat4::from_cols_array(v).transpose()
}

/// Mitsuba's `coordinate_system` (Duff et al. 2017): the first tangent of a frame around `n`.
fn coordinate_system_first(n: DVec3) -> DVec3 {
    let sign = 1f64.copysign(n.z);
    let a = -1.0 / (sign + n.z);
    let b = n.x * n.y * a;
    DVec3::new(1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x)
}

/// `lookat`: columns left = normalize(up × dir), up' = dir × left, dir, origin. `None` if
/// the frame is degenerate (target = origin, or up parallel to the view direction).
pub fn look_at(origin: DVec3, target: DVec3, up: Option<DVec3>) -> Option<DMat4> {
    let dir = (target - origin).try_normalize()?;
    let up = match up {
        Some(u) => u,
        None => coordinate_system_first(dir),
    };
    let left = up.cross(dir).try_normalize()?;
    let new_up = dir.cross(left);
    Some(DMat4::from_cols(
        left.extend(0.0),
        new_up.extend(0.0),
        dir.extend(0.0),
        DVec4::new(origin.x, origin.y, origin.z, 1.0),
    ))
}

// ---------------------------------------------------------------------------------------------
// Values.

/// What a property element holds.
#[derive(Clone, Debug)]
enum Value {
    Float(f64),
    Integer(i64),
    Boolean(bool),
    Str(String),
    Rgb([f64; 3]),
    /// `<spectrum value="v">`: constant over wavelength, taken as it is (no D65 for emitters).
    UniformSpectrum(f64),
    Spectrum(SpectrumDesc),
    Vector(DVec3),
    Transform(DMat4),
    Object(Object),
}

impl Value {
    fn kind(&self) -> String {
        match self {
            Value::Float(_) => "<float>".into(),
            Value::Integer(_) => "<integer>".into(),
            Value::Boolean(_) => "<boolean>".into(),
            Value::Str(_) => "<string>".into(),
            Value::Rgb(_) => "<rgb>".into(),
            Value::UniformSpectrum(_) | Value::Spectrum(_) => "<spectrum>".into(),
            Value::Vector(_) => "<point>/<vector>".into(),
            Value::Transform(_) => "<transform>".into(),
            Value::Object(o) => format!("a {} object", o.category()),
        }
    }
}

/// A lowered plugin instance.
#[derive(Clone, Debug)]
enum Object {
    Bsdf(Bsdf),
    Emitter(Emitter),
    Shape(Box<Shape>),
    /// A `shapegroup`: shapes that only appear through instances.
    ShapeGroup(Vec<Shape>),
    /// An `instance` of a shape group: the group's shapes, placed (flattened).
    Instances(Vec<Shape>),
    Film(Film),
    Sampler(Sampler),
    Filter(Filter),
    Sensor(Box<Sensor>),
    Integrator(Integrator),
    Texture(Texture),
}

impl Object {
    fn category(&self) -> &'static str {
        match self {
            Object::Bsdf(_) => "bsdf",
            Object::Emitter(_) => "emitter",
            Object::Shape(_) | Object::Instances(_) => "shape",
            Object::ShapeGroup(_) => "shapegroup",
            Object::Film(_) => "film",
            Object::Sampler(_) => "sampler",
            Object::Filter(_) => "rfilter",
            Object::Sensor(_) => "sensor",
            Object::Integrator(_) => "integrator",
            Object::Texture(_) => "texture",
        }
    }
}

/// The plugin table below, for documentation checks (README).
pub fn supported_plugins() -> &'static [(&'static str, &'static [&'static str])] {
    PLUGIN_TAGS
}

/// Plugin element names and the types spektral supports for each.
const PLUGIN_TAGS: &[(&str, &[&str])] = &[
    (
        "integrator",
        &["path", "direct", "ptracer", "moment", "stokes"],
    ),
    ("sensor", &["perspective", "orthographic", "thinlens"]),
    ("film", &["hdrfilm"]),
    ("sampler", &["independent", "stratified", "multijitter"]),
    ("rfilter", &["box", "tent", "gaussian"]),
    (
        "shape",
        &[
            "sphere",
            "rectangle",
            "cube",
            "disk",
            "obj",
            "ply",
            "serialized",
            "cylinder",
            "sdfgrid",
            "shapegroup",
            "instance",
        ],
    ),
    (
        "bsdf",
        &[
            "diffuse",
            "dielectric",
            "conductor",
            "twosided",
            "mask",
            "bumpmap",
            "normalmap",
            "roughconductor",
            "roughdielectric",
            "thindielectric",
            "plastic",
            "roughplastic",
            "blendbsdf",
            "polarizer",
            "retarder",
            "fluorescent",
            "principled",
            "principledthin",
        ],
    ),
    (
        "emitter",
        &[
            "area",
            "point",
            "constant",
            "spot",
            "directional",
            "envmap",
            "projector",
        ],
    ),
    (
        "texture",
        &["bitmap", "checkerboard", "rawconstant", "mesh_attribute"],
    ),
];

const PROPERTY_TAGS: &[&str] = &[
    "float",
    "integer",
    "boolean",
    "string",
    "rgb",
    "spectrum",
    "point",
    "vector",
    "transform",
];

/// How a spectrum property is used, which decides the checks applied to it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum SpecUse {
    /// A reflectance or transmittance: RGB must lie in [0, 1].
    Reflectance,
    /// An unbounded quantity (η, k).
    Unbounded,
    /// Emitted radiance or intensity: a float is grey D65, a `<spectrum>` is taken as it is.
    Emission,
}

struct Prop {
    name: String,
    /// Nested objects without a `name` get one (`_arg_N`), as in Mitsuba.
    anonymous: bool,
    value: Value,
    /// The property element.
    span: Span,
    /// The `value` attribute (or the element if there is none), where value errors point.
    value_span: Span,
    base_dir: PathBuf,
    used: Cell<bool>,
}

/// The properties of one plugin instance, with a record of which ones it read.
struct Props {
    /// e.g. `bsdf "diffuse"`.
    what: String,
    span: Span,
    list: Vec<Prop>,
}

fn fmt_names(names: &[&str]) -> String {
    if names.is_empty() {
        "none".to_string()
    } else {
        names.join(", ")
    }
}

impl Props {
    fn find(&self, name: &str) -> Option<&Prop> {
        self.list.iter().find(|p| !p.anonymous && p.name == name)
    }

    fn has(&self, name: &str) -> bool {
        self.find(name).is_some()
    }

    fn take(&self, name: &str) -> Option<&Prop> {
        let p = self.find(name)?;
        p.used.set(true);
        Some(p)
    }

    fn wrong_type(&self, p: &Prop, expected: &str) -> Diagnostic {
        Diagnostic::at(
            &p.span,
            format!(
                "property \"{}\" of {} has the wrong type: expected {expected}, found {}",
                p.name,
                self.what,
                p.value.kind()
            ),
        )
    }

    fn float(&self, name: &str) -> Result<Option<(f64, &Prop)>> {
        let Some(p) = self.take(name) else {
            return Ok(None);
        };
        match p.value {
            Value::Float(v) => Ok(Some((v, p))),
            Value::Integer(v) => Ok(Some((v as f64, p))),
            _ => Err(self.wrong_type(p, "<float>")),
        }
    }

    /// A float that must be > 0 (or ≥ 0 if `allow_zero`).
    fn positive_float(&self, name: &str, default: f64, allow_zero: bool) -> Result<f64> {
        match self.float(name)? {
            None => Ok(default),
            Some((v, p)) => {
                if v > 0.0 || (allow_zero && v == 0.0) {
                    Ok(v)
                } else {
                    let bound = if allow_zero { "≥ 0" } else { "> 0" };
                    Err(Diagnostic::at(
                        &p.value_span,
                        format!(
                            "property \"{name}\" of {} must be {bound}, found {v}",
                            self.what
                        ),
                    ))
                }
            }
        }
    }

    fn int(&self, name: &str) -> Result<Option<(i64, &Prop)>> {
        let Some(p) = self.take(name) else {
            return Ok(None);
        };
        match p.value {
            Value::Integer(v) => Ok(Some((v, p))),
            _ => Err(self.wrong_type(p, "<integer>")),
        }
    }

    /// An integer in `[min, max]`.
    fn int_in(&self, name: &str, default: i64, min: i64, max: i64) -> Result<i64> {
        match self.int(name)? {
            None => Ok(default),
            Some((v, p)) => {
                if v < min || v > max {
                    Err(Diagnostic::at(
                        &p.value_span,
                        format!(
                            "property \"{name}\" of {} must lie in [{min}, {max}], found {v}",
                            self.what
                        ),
                    ))
                } else {
                    Ok(v)
                }
            }
        }
    }

    /// An angle in degrees: a `<float>` or a uniform `<spectrum>` (Mitsuba takes a texture;
    /// spektral a constant).
    fn angle(&self, name: &str, default: f64) -> Result<f64> {
        let Some(p) = self.take(name) else {
            return Ok(default);
        };
        match p.value {
            Value::Float(v) | Value::UniformSpectrum(v) => Ok(v),
            Value::Integer(v) => Ok(v as f64),
            _ => Err(self
                .wrong_type(p, "<float> or a uniform <spectrum>")
                .with_hint("spektral takes a constant angle here (no textures or spectra)")),
        }
    }

    fn boolean(&self, name: &str, default: bool) -> Result<bool> {
        let Some(p) = self.take(name) else {
            return Ok(default);
        };
        match p.value {
            Value::Boolean(v) => Ok(v),
            _ => Err(self.wrong_type(p, "<boolean>")),
        }
    }

    fn string(&self, name: &str) -> Result<Option<(&str, &Prop)>> {
        let Some(p) = self.take(name) else {
            return Ok(None);
        };
        match &p.value {
            Value::Str(v) => Ok(Some((v.as_str(), p))),
            _ => Err(self.wrong_type(p, "<string>")),
        }
    }

    fn vector(&self, name: &str) -> Result<Option<DVec3>> {
        let Some(p) = self.take(name) else {
            return Ok(None);
        };
        match p.value {
            Value::Vector(v) => Ok(Some(v)),
            _ => Err(self.wrong_type(p, "<point> or <vector>")),
        }
    }

    fn transform(&self, name: &str) -> Result<Option<(DMat4, &Prop)>> {
        let Some(p) = self.take(name) else {
            return Ok(None);
        };
        match p.value {
            Value::Transform(m) => Ok(Some((m, p))),
            _ => Err(self.wrong_type(p, "<transform>")),
        }
    }

    fn spectrum(&self, name: &str, default: f64, usage: SpecUse) -> Result<SpectrumDesc> {
        let Some(p) = self.take(name) else {
            return Ok(SpectrumDesc::Uniform(default));
        };
        match &p.value {
            Value::Float(v) => Ok(SpectrumDesc::Uniform(*v)),
            Value::Integer(v) => Ok(SpectrumDesc::Uniform(*v as f64)),
            Value::Rgb(c) => {
                if usage == SpecUse::Reflectance && c.iter().any(|&x| !(0.0..=1.0).contains(&x)) {
                    return Err(Diagnostic::at(
                        &p.value_span,
                        format!(
                            "invalid RGB reflectance [{}, {}, {}] for \"{}\" of {}: each component must lie in [0, 1]",
                            c[0], c[1], c[2], p.name, self.what
                        ),
                    )
                    .with_hint("a reflectance cannot exceed 1 (Mitsuba rejects it too)"));
                }
                Ok(SpectrumDesc::Rgb(*c))
            }
            Value::UniformSpectrum(v) => Ok(match usage {
                // The IR's Uniform means grey D65 for an emitter; a `<spectrum>` is flat over
                // the visible range instead, which a two-point 360–830 nm curve says exactly
                // (Mitsuba samples only 360–830 nm).
                SpecUse::Emission => SpectrumDesc::Pointwise {
                    wavelengths: vec![360.0, 830.0],
                    values: vec![*v, *v],
                },
                _ => SpectrumDesc::Uniform(*v),
            }),
            Value::Spectrum(s) => Ok(s.clone()),
            Value::Object(Object::Texture(t)) => Err(Diagnostic::at(
                &p.span,
                format!(
                    "\"{}\" of {} cannot take a texture in spektral (a {} texture was given)",
                    p.name,
                    self.what,
                    t.plugin()
                ),
            )
            .with_hint("give a constant spectrum (<rgb>, <spectrum> or <float>)")),
            _ => Err(self.wrong_type(p, "a spectrum (<rgb>, <spectrum> or <float>)")),
        }
    }

    /// A spectrum property that may also be a `<texture>` (or a `<ref>` to one).
    fn spectrum_or_texture(
        &self,
        name: &str,
        default: f64,
        usage: SpecUse,
    ) -> Result<SpectrumDesc> {
        if let Some(p) = self.find(name) {
            if let Value::Object(Object::Texture(t)) = &p.value {
                p.used.set(true);
                return Ok(SpectrumDesc::Texture(Box::new(t.clone())));
            }
        }
        self.spectrum(name, default, usage)
    }

    /// A float property that may also be a `<texture>` (Mitsuba's `eval_1` readings).
    fn float_or_texture(&self, name: &str, default: f64) -> Result<SpectrumDesc> {
        if let Some(p) = self.find(name) {
            match &p.value {
                Value::Object(Object::Texture(t)) => {
                    p.used.set(true);
                    return Ok(SpectrumDesc::Texture(Box::new(t.clone())));
                }
                Value::Float(_) | Value::Integer(_) => {}
                _ => return Err(self.wrong_type(p, "a <float> or a <texture>")),
            }
        }
        Ok(SpectrumDesc::Uniform(
            self.float(name)?.map_or(default, |(v, _)| v),
        ))
    }

    /// `to_uv`: Mitsuba makes a 3×3 uv transform of a 4×4 one by dropping the z row and
    /// column (so `<translate x=.. y=..>` moves uv).
    fn uv_transform(&self) -> Result<DMat3> {
        Ok(match self.transform("to_uv")? {
            None => DMat3::IDENTITY,
            Some((m, _)) => {
                let r = |i: usize| {
                    let row = m.row(i);
                    DVec3::new(row.x, row.y, row.w)
                };
                let (r0, r1, r3) = (r(0), r(1), r(3));
                DMat3::from_cols(
                    DVec3::new(r0.x, r1.x, r3.x),
                    DVec3::new(r0.y, r1.y, r3.y),
                    DVec3::new(r0.z, r1.z, r3.z),
                )
            }
        })
    }

    /// The one nested texture of a plugin (bumpmap, normalmap), whatever its name.
    fn nested_texture(&self, preferred: &str) -> Result<Option<Texture>> {
        if let Some(p) = self.find(preferred) {
            return match &p.value {
                Value::Object(Object::Texture(t)) => {
                    p.used.set(true);
                    Ok(Some(t.clone()))
                }
                _ => Err(self.wrong_type(p, "a <texture>")),
            };
        }
        let mut found = None;
        for p in &self.list {
            if let Value::Object(Object::Texture(t)) = &p.value {
                if found.is_some() {
                    return Err(Diagnostic::at(
                        &p.span,
                        format!("{} takes one texture, found a second one", self.what),
                    ));
                }
                p.used.set(true);
                found = Some(t.clone());
            }
        }
        Ok(found)
    }

    /// All nested objects of one category, in file order.
    fn objects(&self, category: &str) -> Vec<(&Object, &Prop)> {
        let mut out = Vec::new();
        for p in &self.list {
            if let Value::Object(o) = &p.value {
                if o.category() == category {
                    p.used.set(true);
                    out.push((o, p));
                }
            }
        }
        out
    }

    /// At most one nested object of a category.
    fn single_object(&self, category: &str) -> Result<Option<(&Object, &Prop)>> {
        let objs = self.objects(category);
        if objs.len() > 1 {
            return Err(Diagnostic::at(
                &objs[1].1.span,
                format!(
                    "{} takes at most one {category}, found a second one",
                    self.what
                ),
            ));
        }
        Ok(objs.into_iter().next())
    }

    /// The first property the plugin did not read is an error (Mitsuba's "unused property").
    fn finish(&self, reads: &[&str]) -> Result<()> {
        for p in &self.list {
            if p.used.get() {
                continue;
            }
            let msg = if p.anonymous {
                let cat = match &p.value {
                    Value::Object(o) => o.category(),
                    _ => "object",
                };
                format!("unused nested {cat} in {}", self.what)
            } else {
                format!("unused property \"{}\" in {}", p.name, self.what)
            };
            let hint = format!("{} reads: {}", self.what, fmt_names(reads));
            return Err(Diagnostic::at(&p.span, msg).with_hint(hint));
        }
        Ok(())
    }
}

// ---------------------------------------------------------------------------------------------
// Parsing attribute text.

fn parse_number(text: &str, attr: &Attr) -> Result<f64> {
    let t = text.trim();
    match t.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(_) => Err(Diagnostic::at(
            &attr.span,
            format!(
                "attribute \"{}\": \"{t}\" is not a finite number",
                attr.name
            ),
        )
        .with_hint("NaN and infinite values are rejected")),
        Err(_) => Err(Diagnostic::at(
            &attr.span,
            format!(
                "attribute \"{}\": expected a number, found \"{t}\"",
                attr.name
            ),
        )),
    }
}

fn split_list(text: &str) -> Vec<&str> {
    text.split(|c: char| c == ',' || c.is_whitespace())
        .filter(|t| !t.is_empty())
        .collect()
}

fn parse_numbers(attr: &Attr) -> Result<Vec<f64>> {
    split_list(&attr.value)
        .into_iter()
        .map(|t| parse_number(t, attr))
        .collect()
}

fn attr_number(node: &Node, name: &str) -> Result<Option<f64>> {
    node.attr(name)
        .map(|a| parse_number(&a.value, a))
        .transpose()
}

fn required<'a>(node: &'a Node, name: &str) -> Result<&'a Attr> {
    node.attr(name).ok_or_else(|| {
        Diagnostic::at(
            &node.span,
            format!("<{}> needs a \"{name}\" attribute", node.tag),
        )
    })
}

/// Three numbers from `value="x, y, z"` (`value` may also be one number if `allow_single`)
/// or from `x`, `y`, `z` attributes with `default` for the missing ones (`None`: required).
fn parse_xyz(node: &Node, default: Option<f64>, allow_single: bool) -> Result<DVec3> {
    if let Some(a) = node.attr("value") {
        if let Some(other) = ["x", "y", "z"].iter().find_map(|k| node.attr(k)) {
            return Err(Diagnostic::at(
                &other.span,
                format!("<{}>: give either \"value\" or x/y/z, not both", node.tag),
            ));
        }
        let v = parse_numbers(a)?;
        return match v.len() {
            3 => Ok(DVec3::new(v[0], v[1], v[2])),
            1 if allow_single => Ok(DVec3::splat(v[0])),
            n => Err(Diagnostic::at(
                &a.span,
                format!(
                    "<{}>: \"value\" must hold {}3 numbers, found {n}",
                    node.tag,
                    if allow_single { "1 or " } else { "" }
                ),
            )),
        };
    }
    let mut out = [0.0; 3];
    for (i, k) in ["x", "y", "z"].iter().enumerate() {
        out[i] = match (attr_number(node, k)?, default) {
            (Some(v), _) => v,
            (None, Some(d)) => d,
            (None, None) => {
                return Err(Diagnostic::at(
                    &node.span,
                    format!(
                        "<{}> needs x, y and z attributes (or value=\"x, y, z\")",
                        node.tag
                    ),
                ));
            }
        };
    }
    Ok(DVec3::from_array(out))
}

fn parse_vec_attr(attr: &Attr) -> Result<DVec3> {
    let v = parse_numbers(attr)?;
    if v.len() != 3 {
        return Err(Diagnostic::at(
            &attr.span,
            format!(
                "attribute \"{}\" must hold 3 numbers \"x, y, z\", found {}",
                attr.name,
                v.len()
            ),
        ));
    }
    Ok(DVec3::new(v[0], v[1], v[2]))
}

/// `value="400:0.1, 500:0.5"` (λ strictly ascending).
fn parse_pointwise(attr: &Attr) -> Result<SpectrumDesc> {
    let mut wavelengths = Vec::new();
    let mut values = Vec::new();
    for item in attr
        .value
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
    {
        let Some((l, v)) = item.split_once(':') else {
            return Err(Diagnostic::at(
                &attr.span,
                format!("spectrum entry \"{item}\" is not of the form wavelength:value"),
            )
            .with_hint("write value=\"400:0.1, 500:0.5, 600:0.8\""));
        };
        let l = parse_number(l, attr)?;
        let v = parse_number(v, attr)?;
        if let Some(&prev) = wavelengths.last() {
            if l <= prev {
                return Err(Diagnostic::at(
                    &attr.span,
                    format!("spectrum wavelengths must increase: {l} follows {prev}"),
                ));
            }
        }
        wavelengths.push(l);
        values.push(v);
    }
    if wavelengths.len() < 2 {
        return Err(Diagnostic::at(
            &attr.span,
            "a spectrum needs at least two wavelength:value pairs",
        ));
    }
    Ok(SpectrumDesc::Pointwise {
        wavelengths,
        values,
    })
}

/// A `.spd` file: lines of `wavelength value`, `#` comments.
fn read_spd(path: &std::path::Path, attr: &Attr) -> Result<SpectrumDesc> {
    let text = std::fs::read_to_string(path).map_err(|e| {
        Diagnostic::at(
            &attr.span,
            format!("cannot read spectrum file \"{}\": {e}", attr.value),
        )
    })?;
    let mut wavelengths = Vec::new();
    let mut values = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let line = line.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let nums: Vec<Option<f64>> = split_list(line)
            .iter()
            .map(|t| t.parse::<f64>().ok().filter(|v| v.is_finite()))
            .collect();
        match nums.as_slice() {
            [Some(l), Some(v)] if wavelengths.last().is_none_or(|&p| *l > p) => {
                wavelengths.push(*l);
                values.push(*v);
            }
            _ => {
                return Err(Diagnostic::at(
                    &attr.span,
                    format!(
                        "spectrum file \"{}\", line {}: expected \"wavelength value\" with increasing wavelengths",
                        attr.value,
                        i + 1
                    ),
                ));
            }
        }
    }
    if wavelengths.len() < 2 {
        return Err(Diagnostic::at(
            &attr.span,
            format!(
                "spectrum file \"{}\" holds fewer than two points",
                attr.value
            ),
        ));
    }
    Ok(SpectrumDesc::Pointwise {
        wavelengths,
        values,
    })
}

// ---------------------------------------------------------------------------------------------
// The lowering pass.

pub struct Lowerer<'d> {
    doc: &'d Document,
    /// Objects with an `id`, in definition order.
    ids: HashMap<String, (Object, Span)>,
}

pub fn lower(doc: &Document) -> Result<Scene> {
    let mut l = Lowerer {
        doc,
        ids: HashMap::new(),
    };
    l.scene(&doc.root)
}

impl<'d> Lowerer<'d> {
    fn scene(&mut self, root: &Node) -> Result<Scene> {
        check_attrs(root, &["version"])?;
        let mut integrator: Option<(Integrator, Span)> = None;
        let mut sensor: Option<Sensor> = None;
        let mut shapes = Vec::new();
        let mut emitters = Vec::new();
        for child in &root.children {
            let (obj, span) = match child.tag.as_str() {
                "ref" => {
                    check_attrs(child, &["id"])?;
                    let (o, _) = self.lookup_ref(child)?;
                    (o, child.span.clone())
                }
                tag if PLUGIN_TAGS.iter().any(|(t, _)| *t == tag) => {
                    let has_id = child.attr("id").is_some();
                    let o = self.object(child)?;
                    if has_id
                        && !matches!(
                            o,
                            Object::Shape(_)
                                | Object::Instances(_)
                                | Object::Sensor(_)
                                | Object::Integrator(_)
                        )
                    {
                        // A named bsdf, emitter, ... at the top level is only a definition
                        // (except non-area emitters, which are part of the scene).
                        if !matches!(&o, Object::Emitter(e) if !matches!(e, Emitter::Area { .. })) {
                            continue;
                        }
                    }
                    (o, child.span.clone())
                }
                tag if PROPERTY_TAGS.contains(&tag) => {
                    return Err(Diagnostic::at(
                        &child.span,
                        format!("<{tag}> cannot stand at the top level of a scene"),
                    )
                    .with_hint("properties go inside a plugin element such as <bsdf> or <shape>"));
                }
                other => return Err(unknown_tag(child, other, true)),
            };
            match obj {
                Object::Integrator(i) => {
                    if let Some((_, first)) = &integrator {
                        return Err(Diagnostic::at(
                            &span,
                            "a scene takes one <integrator>, found a second one",
                        )
                        .with_hint(format!("the first is at {first}")));
                    }
                    integrator = Some((i, span));
                }
                Object::Sensor(s) => {
                    // Mitsuba renders the first sensor unless told otherwise.
                    if sensor.is_none() {
                        sensor = Some(*s);
                    }
                }
                Object::Shape(s) => shapes.push(*s),
                Object::Instances(v) => shapes.extend(v),
                Object::Emitter(e) => {
                    if let Emitter::Area { span, .. } = &e {
                        return Err(Diagnostic::at(
                            span,
                            "an area emitter must be a child of a <shape>",
                        )
                        .with_hint("put <emitter type=\"area\"> inside the shape that emits"));
                    }
                    if e.is_environment() {
                        if let Some(first) = emitters.iter().find(|x: &&Emitter| x.is_environment())
                        {
                            let first = first.span();
                            return Err(Diagnostic::at(
                                e.span(),
                                "a scene takes one environment emitter (constant or envmap), found a second one",
                            )
                            .with_hint(format!("the first is at {first} (Mitsuba rejects this too)")));
                        }
                    }
                    emitters.push(e)
                }
                // Unnamed films, samplers, bsdfs ... at the top level are ignored, as in Mitsuba.
                _ => {}
            }
        }
        let integrator = integrator.map_or(
            Integrator::Path {
                max_depth: -1,
                rr_depth: 5,
                hide_emitters: false,
            },
            |(i, _)| i,
        );
        let sensor = match sensor {
            Some(s) => s,
            None => default_sensor(root.span.clone()),
        };
        Ok(Scene {
            integrator,
            sensor,
            shapes,
            emitters,
        })
    }

    fn lookup_ref(&self, node: &Node) -> Result<(Object, Span)> {
        let id = required(node, "id")?;
        match self.ids.get(&id.value) {
            Some((o, s)) => Ok((o.clone(), s.clone())),
            None => {
                let mut known: Vec<&str> = self.ids.keys().map(String::as_str).collect();
                known.sort();
                let hint = if known.is_empty() {
                    "no object with an id is defined before this point".to_string()
                } else {
                    format!("ids defined before this point: {}", known.join(", "))
                };
                Err(Diagnostic::at(
                    &id.span,
                    format!("<ref>: no object with id \"{}\"", id.value),
                )
                .with_hint(hint))
            }
        }
    }

    /// Lowers a plugin element (`<bsdf type=...>` etc.) and records its id.
    fn object(&mut self, node: &Node) -> Result<Object> {
        let tag = node.tag.as_str();
        let supported = PLUGIN_TAGS
            .iter()
            .find(|(t, _)| *t == tag)
            .map(|(_, s)| *s)
            .unwrap_or(&[]);
        check_attrs(node, &["type", "id", "name"])?;
        let ty = required(node, "type")?;
        if !supported.contains(&ty.value.as_str()) {
            let hint = if supported.is_empty() {
                format!("spektral supports no {tag} plugins yet")
            } else {
                format!("supported {tag} types: {}", supported.join(", "))
            };
            return Err(
                Diagnostic::at(&ty.span, format!("unknown {tag} type \"{}\"", ty.value))
                    .with_hint(hint),
            );
        }
        let props = self.props(node, format!("{tag} \"{}\"", ty.value))?;
        let obj = match tag {
            "integrator" if ty.value == "moment" => Object::Integrator(moment(&props)?),
            "integrator" if ty.value == "stokes" => Object::Integrator(Integrator::Stokes {
                inner: Box::new(moment(&props)?),
            }),
            "integrator" => Object::Integrator(integrator(&props, &ty.value)?),
            "sensor" => Object::Sensor(Box::new(sensor(&props, &ty.value)?)),
            "film" => Object::Film(film(&props)?),
            "sampler" => Object::Sampler(sampler(&props, &ty.value)?),
            "shape" if ty.value == "shapegroup" => Object::ShapeGroup(shapegroup(&props)?),
            "shape" if ty.value == "instance" => Object::Instances(instance(&props, node)?),
            "rfilter" => Object::Filter(rfilter(&props, &ty.value)?),
            "shape" => Object::Shape(Box::new(self.shape(&props, node, &ty.value)?)),
            "bsdf" => Object::Bsdf(bsdf(&props, &ty.value)?),
            "emitter" => Object::Emitter(emitter(&props, &ty.value, &self.doc.search_paths)?),
            "texture" => Object::Texture(self.texture(&props, node, &ty.value)?),
            _ => unreachable!("every plugin tag is handled"),
        };
        if let Some(id) = node.attr("id") {
            if let Some((_, first)) = self.ids.get(&id.value) {
                return Err(
                    Diagnostic::at(&id.span, format!("duplicate id \"{}\"", id.value))
                        .with_hint(format!("it was first defined at {first}")),
                );
            }
            self.ids
                .insert(id.value.clone(), (obj.clone(), node.span.clone()));
        }
        Ok(obj)
    }

    /// Collects a plugin element's children as properties.
    fn props(&mut self, node: &Node, what: String) -> Result<Props> {
        let mut list: Vec<Prop> = Vec::new();
        for child in &node.children {
            let tag = child.tag.as_str();
            let (name, anonymous, value, value_span) = if tag == "ref" {
                check_attrs(child, &["id", "name"])?;
                let (o, _) = self.lookup_ref(child)?;
                let name = child.attr_value("name").map(str::to_string);
                (
                    name.clone().unwrap_or_default(),
                    name.is_none(),
                    Value::Object(o),
                    child.span.clone(),
                )
            } else if PLUGIN_TAGS.iter().any(|(t, _)| *t == tag) {
                let name = child.attr_value("name").map(str::to_string);
                let o = self.object(child)?;
                (
                    name.clone().unwrap_or_default(),
                    name.is_none(),
                    Value::Object(o),
                    child.span.clone(),
                )
            } else if tag == "spectrum" && child.attr("type").is_some() {
                let name = required(child, "name")?.value.clone();
                let v = self.spectrum_plugin(child)?;
                (name, false, v, child.span.clone())
            } else if PROPERTY_TAGS.contains(&tag) {
                let name = required(child, "name")?.value.clone();
                let (v, vs) = self.property_value(child)?;
                (name, false, v, vs)
            } else {
                return Err(unknown_tag(child, tag, false));
            };
            let name = if anonymous {
                format!("_arg_{}", list.len())
            } else {
                name
            };
            if !anonymous {
                if let Some(prev) = list.iter().find(|p| !p.anonymous && p.name == name) {
                    return Err(Diagnostic::at(
                        &child.span,
                        format!("property \"{name}\" of {what} is given twice"),
                    )
                    .with_hint(format!("the first is at {}", prev.span)));
                }
            }
            list.push(Prop {
                name,
                anonymous,
                value,
                span: child.span.clone(),
                value_span,
                base_dir: child.base_dir.clone(),
                used: Cell::new(false),
            });
        }
        Ok(Props {
            what,
            span: node.span.clone(),
            list,
        })
    }

    /// `<spectrum type="blackbody" name="..."><float name="temperature" .../></spectrum>`.
    fn spectrum_plugin(&mut self, node: &Node) -> Result<Value> {
        check_attrs(node, &["type", "name"])?;
        let ty = required(node, "type")?;
        if ty.value != "blackbody" {
            return Err(Diagnostic::at(
                &ty.span,
                format!("unknown spectrum type \"{}\"", ty.value),
            )
            .with_hint(
                "supported spectrum types: blackbody; or give value=\"...\" without a type",
            ));
        }
        let props = self.props(node, "spectrum \"blackbody\"".to_string())?;
        let Some((t, p)) = props.float("temperature")? else {
            return Err(
                Diagnostic::at(&node.span, "spectrum \"blackbody\" needs a temperature")
                    .with_hint("add <float name=\"temperature\" value=\"3000\"/> (kelvin)"),
            );
        };
        if t <= 0.0 {
            return Err(Diagnostic::at(
                &p.value_span,
                format!("blackbody temperature must be > 0 K, found {t}"),
            ));
        }
        props.finish(&["temperature"])?;
        Ok(Value::Spectrum(SpectrumDesc::Blackbody { temperature: t }))
    }

    /// A property element's value, and the span value errors point at.
    fn property_value(&mut self, node: &Node) -> Result<(Value, Span)> {
        let tag = node.tag.as_str();
        let value_attr = || required(node, "value");
        let vspan = |a: &Attr| a.span.clone();
        Ok(match tag {
            "float" => {
                check_attrs(node, &["name", "value"])?;
                let a = value_attr()?;
                (Value::Float(parse_number(&a.value, a)?), vspan(a))
            }
            "integer" => {
                check_attrs(node, &["name", "value"])?;
                let a = value_attr()?;
                let t = a.value.trim();
                let v = t.parse::<i64>().map_err(|_| {
                    Diagnostic::at(
                        &a.span,
                        format!("attribute \"value\": expected an integer, found \"{t}\""),
                    )
                })?;
                (Value::Integer(v), vspan(a))
            }
            "boolean" => {
                check_attrs(node, &["name", "value"])?;
                let a = value_attr()?;
                let v = match a.value.trim().to_ascii_lowercase().as_str() {
                    "true" => true,
                    "false" => false,
                    _ => {
                        return Err(Diagnostic::at(
                            &a.span,
                            format!(
                                "attribute \"value\": expected true or false, found \"{}\"",
                                a.value
                            ),
                        ));
                    }
                };
                (Value::Boolean(v), vspan(a))
            }
            "string" => {
                check_attrs(node, &["name", "value"])?;
                let a = value_attr()?;
                (Value::Str(a.value.clone()), vspan(a))
            }
            "rgb" => {
                check_attrs(node, &["name", "value"])?;
                let a = value_attr()?;
                let v = parse_numbers(a)?;
                let c = match v.len() {
                    1 => [v[0]; 3],
                    3 => [v[0], v[1], v[2]],
                    n => {
                        return Err(Diagnostic::at(
                            &a.span,
                            format!(
                                "<rgb>: \"value\" must hold 3 numbers \"r, g, b\" (or 1), found {n}"
                            ),
                        ));
                    }
                };
                (Value::Rgb(c), vspan(a))
            }
            "spectrum" => {
                check_attrs(node, &["name", "value", "filename"])?;
                match (node.attr("value"), node.attr("filename")) {
                    (Some(a), None) => {
                        let text = a.value.trim();
                        if text.starts_with(|c: char| c.is_ascii_alphabetic()) {
                            // A catalogue spectrum by name (spektral's extension).
                            if crate::spectral::named::lookup(text).is_none() {
                                return Err(Diagnostic::at(&a.span, format!("unknown named spectrum \"{text}\""))
                                    .with_hint("named spectra are colorchecker:<patch 1-24 or name, e.g. dark skin>, cie:<illuminant, e.g. D65, A, FL11, LED-B1>"));
                            }
                            (
                                Value::Spectrum(SpectrumDesc::Named(text.to_string())),
                                vspan(a),
                            )
                        } else if a.value.contains(':') {
                            (Value::Spectrum(parse_pointwise(a)?), vspan(a))
                        } else {
                            let v = parse_numbers(a)?;
                            if v.len() != 1 {
                                return Err(Diagnostic::at(
                                    &a.span,
                                    "<spectrum>: \"value\" must be one number or wavelength:value pairs",
                                ));
                            }
                            (Value::UniformSpectrum(v[0]), vspan(a))
                        }
                    }
                    (None, Some(f)) => {
                        let path = resolve_file(&f.value, &node.base_dir, &self.doc.search_paths)
                            .ok_or_else(|| missing_file(f, "spectrum file", node))?;
                        (Value::Spectrum(read_spd(&path, f)?), vspan(f))
                    }
                    (Some(_), Some(f)) => {
                        return Err(Diagnostic::at(
                            &f.span,
                            "<spectrum>: give either \"value\" or \"filename\", not both",
                        ));
                    }
                    (None, None) => {
                        return Err(Diagnostic::at(
                            &node.span,
                            "<spectrum> needs a \"value\" attribute",
                        )
                        .with_hint("e.g. value=\"0.5\" or value=\"400:0.1, 700:0.9\""));
                    }
                }
            }
            "point" | "vector" => {
                check_attrs(node, &["name", "value", "x", "y", "z"])?;
                (
                    Value::Vector(parse_xyz(node, None, false)?),
                    node.span.clone(),
                )
            }
            "transform" => {
                check_attrs(node, &["name"])?;
                (Value::Transform(transform(node)?), node.span.clone())
            }
            _ => unreachable!(),
        })
    }

    fn texture(&mut self, props: &Props, node: &Node, ty: &str) -> Result<Texture> {
        let span = node.span.clone();
        let t = match ty {
            "bitmap" => {
                let Some((name, p)) = props.string("filename")? else {
                    return Err(
                        Diagnostic::at(&node.span, "texture \"bitmap\" needs a filename")
                            .with_hint("add <string name=\"filename\" value=\"image.png\"/>"),
                    );
                };
                let path =
                    resolve_file(name, &p.base_dir, &self.doc.search_paths).ok_or_else(|| {
                        Diagnostic::at(&p.value_span, format!("image file \"{name}\" not found"))
                            .with_hint(format!(
                                "looked in {}, the scene's folder and the <path> folders",
                                display_dir(&p.base_dir)
                            ))
                    })?;
                let filter = match props.string("filter_type")? {
                    None | Some(("bilinear", _)) => TexFilter::Bilinear,
                    Some(("nearest", _)) => TexFilter::Nearest,
                    Some((other, p)) => {
                        return Err(Diagnostic::at(
                            &p.value_span,
                            format!("unknown filter_type \"{other}\""),
                        )
                        .with_hint("Mitsuba's filter types: bilinear, nearest"));
                    }
                };
                let wrap = match props.string("wrap_mode")? {
                    None | Some(("repeat", _)) => TexWrap::Repeat,
                    Some(("mirror", _)) => TexWrap::Mirror,
                    Some(("clamp", _)) => TexWrap::Clamp,
                    Some((other, p)) => {
                        return Err(Diagnostic::at(
                            &p.value_span,
                            format!("unknown wrap_mode \"{other}\""),
                        )
                        .with_hint("Mitsuba's wrap modes: repeat, mirror, clamp"));
                    }
                };
                // Spectral variants store every format at the variant's precision.
                match props.string("format")? {
                    None | Some(("auto", _)) | Some(("variant", _)) => {}
                    Some((other, p)) => {
                        return Err(Diagnostic::at(
                            &p.value_span,
                            format!("texture format \"{other}\" is not supported"),
                        )
                        .with_hint("spektral stores textures as 32-bit floats (auto, variant)"));
                    }
                }
                let raw = props.boolean("raw", false)?;
                // Hardware interpolation only exists on CUDA; it changes nothing here.
                props.boolean("accel", true)?;
                let to_uv = props.uv_transform()?;
                props.finish(&[
                    "filename",
                    "filter_type",
                    "wrap_mode",
                    "format",
                    "raw",
                    "accel",
                    "to_uv",
                ])?;
                Texture::Bitmap {
                    path,
                    filter,
                    wrap,
                    raw,
                    to_uv,
                    span,
                }
            }
            "checkerboard" => {
                let color0 = props.spectrum_or_texture("color0", 0.4, SpecUse::Reflectance)?;
                let color1 = props.spectrum_or_texture("color1", 0.2, SpecUse::Reflectance)?;
                let to_uv = props.uv_transform()?;
                props.finish(&["color0", "color1", "to_uv"])?;
                Texture::Checkerboard {
                    color0,
                    color1,
                    to_uv,
                    span,
                }
            }
            "rawconstant" => {
                let value = match props.take("value") {
                    None => RawValue::Float(1.0),
                    Some(p) => match &p.value {
                        Value::Float(v) => RawValue::Float(*v),
                        Value::Integer(v) => RawValue::Float(*v as f64),
                        // Mitsuba takes three values as a <vector> (it refuses <rgb>).
                        Value::Vector(v) => RawValue::Rgb(v.to_array()),
                        _ => return Err(props.wrong_type(p, "<float> or <vector>")),
                    },
                };
                props.finish(&["value"])?;
                Texture::RawConstant { value, span }
            }
            "mesh_attribute" => {
                let Some((name, p)) = props.string("name")? else {
                    return Err(Diagnostic::at(
                        &node.span,
                        "texture \"mesh_attribute\" needs a name",
                    )
                    .with_hint("add <string name=\"name\" value=\"vertex_color\"/>"));
                };
                if !(name.starts_with("vertex_") || name.starts_with("face_")) {
                    return Err(Diagnostic::at(
                        &p.value_span,
                        format!("mesh attribute name \"{name}\" must start with \"vertex_\" or \"face_\""),
                    )
                    .with_hint("Mitsuba names a PLY file's extra vertex properties vertex_NAME, face properties face_NAME"));
                }
                let name = name.to_string();
                let scale = props.float("scale")?.map_or(1.0, |(v, _)| v);
                props.finish(&["name", "scale"])?;
                Texture::MeshAttribute { name, scale, span }
            }
            _ => unreachable!(),
        };
        Ok(t)
    }

    fn shape(&mut self, props: &Props, node: &Node, ty: &str) -> Result<Shape> {
        let mut to_world = DMat4::IDENTITY;
        let mut to_world_span = props.span.clone();
        if let Some((m, p)) = props.transform("to_world")? {
            to_world = m;
            to_world_span = p.span.clone();
        }
        let flip_normals = props.boolean("flip_normals", false)?;
        let bsdf = match props.single_object("bsdf")? {
            Some((Object::Bsdf(b), _)) => Some(b.clone()),
            _ => None,
        };
        let emitter = match props.single_object("emitter")? {
            Some((Object::Emitter(e), p)) => {
                if !matches!(e, Emitter::Area { .. }) {
                    return Err(Diagnostic::at(
                        &p.span,
                        format!("{} can only carry an area emitter", props.what),
                    )
                    .with_hint("move point and constant emitters to the top level of the scene"));
                }
                Some(e.clone())
            }
            _ => None,
        };
        let mut reads = vec!["to_world", "flip_normals", "a bsdf", "an area emitter"];
        let kind = match ty {
            "sphere" => {
                reads.extend(["center", "radius"]);
                let center = props.vector("center")?.unwrap_or(DVec3::ZERO);
                let radius = match props.float("radius")? {
                    None => 1.0,
                    Some((r, p)) => {
                        if r <= 0.0 {
                            let msg = if r < 0.0 {
                                format!("negative sphere radius {r}")
                            } else {
                                "sphere radius 0".to_string()
                            };
                            return Err(Diagnostic::at(&p.value_span, msg).with_hint(
                                "the radius must be > 0 (use flip_normals to turn a sphere inside out)",
                            ));
                        }
                        r
                    }
                };
                to_world = to_world * translate(center) * scale(DVec3::splat(radius));
                ShapeKind::Sphere
            }
            "rectangle" => ShapeKind::Rectangle,
            "cube" => ShapeKind::Cube,
            "disk" => ShapeKind::Disk,
            "obj" | "ply" | "serialized" => {
                reads.extend(["filename", "face_normals"]);
                let face_normals = props.boolean("face_normals", false)?;
                let Some((name, p)) = props.string("filename")? else {
                    let ext = if ty == "serialized" { "serialized" } else { ty };
                    return Err(Diagnostic::at(
                        &node.span,
                        format!("shape \"{ty}\" needs a filename"),
                    )
                    .with_hint(format!(
                        "add <string name=\"filename\" value=\"mesh.{ext}\"/>"
                    )));
                };
                let path =
                    resolve_file(name, &p.base_dir, &self.doc.search_paths).ok_or_else(|| {
                        Diagnostic::at(&p.value_span, format!("mesh file \"{name}\" not found"))
                            .with_hint(format!(
                                "looked in {}, the scene's folder and the <path> folders",
                                display_dir(&p.base_dir)
                            ))
                    })?;
                match ty {
                    "obj" => {
                        reads.push("flip_tex_coords");
                        let flip_tex_coords = props.boolean("flip_tex_coords", true)?;
                        ShapeKind::Obj {
                            path,
                            face_normals,
                            flip_tex_coords,
                        }
                    }
                    "ply" => ShapeKind::Ply { path, face_normals },
                    _ => {
                        reads.push("shape_index");
                        let shape_index =
                            props.int_in("shape_index", 0, 0, u32::MAX as i64)? as u32;
                        ShapeKind::Serialized {
                            path,
                            shape_index,
                            face_normals,
                        }
                    }
                }
            }
            "sdfgrid" => {
                // Mitsuba's sdfgrid reads neither flip_normals nor an emitter.
                if let Some(p) = props.find("flip_normals") {
                    return Err(
                        Diagnostic::at(&p.span, "Mitsuba's sdfgrid has no flip_normals")
                            .with_hint("negate the grid's values to turn the surface inside out"),
                    );
                }
                if let Some((_, p)) = props.single_object("emitter")? {
                    return Err(Diagnostic::at(
                        &p.span,
                        "an sdfgrid cannot carry an area emitter (Mitsuba's cannot either)",
                    ));
                }
                reads.extend(["filename", "normals"]);
                let smooth = match props.string("normals")? {
                    None | Some(("smooth", _)) => true,
                    Some(("analytic", _)) => false,
                    Some((other, p)) => {
                        return Err(Diagnostic::at(
                            &p.value_span,
                            format!("sdfgrid normals \"{other}\""),
                        )
                        .with_hint("Mitsuba's modes: smooth (the default), analytic"));
                    }
                };
                let Some((name, p)) = props.string("filename")? else {
                    return Err(Diagnostic::at(&node.span, "shape \"sdfgrid\" needs a filename")
                        .with_hint("add <string name=\"filename\" value=\"grid.vol\"/> (a Mitsuba grid volume)"));
                };
                let path =
                    resolve_file(name, &p.base_dir, &self.doc.search_paths).ok_or_else(|| {
                        Diagnostic::at(&p.value_span, format!("SDF grid file \"{name}\" not found"))
                            .with_hint(format!(
                                "looked in {}, the scene's folder and the <path> folders",
                                display_dir(&p.base_dir)
                            ))
                    })?;
                ShapeKind::SdfGrid { path, smooth }
            }
            "cylinder" => {
                reads.extend(["p0", "p1", "radius"]);
                let p0 = props.vector("p0")?.unwrap_or(DVec3::ZERO);
                let p1 = props.vector("p1")?.unwrap_or(DVec3::Z);
                let radius = match props.float("radius")? {
                    None => 1.0,
                    Some((r, p)) if r > 0.0 => {
                        let _ = p;
                        r
                    }
                    Some((r, p)) => {
                        return Err(Diagnostic::at(
                            &p.value_span,
                            format!("cylinder radius must be > 0, found {r}"),
                        ));
                    }
                };
                let axis = p1 - p0;
                let length = axis.length();
                if !(length > 0.0) {
                    return Err(Diagnostic::at(
                        &props.span,
                        "cylinder: p0 and p1 coincide (the cylinder has no length)",
                    ));
                }
                // As Mitsuba: to_world · translate(p0) · frame(axis) · scale(r, r, length),
                // the frame's tangents from Duff et al.'s construction.
                let n = axis / length;
                let sx = coordinate_system_first(n);
                let sy = n.cross(sx);
                let frame =
                    DMat4::from_cols(sx.extend(0.0), sy.extend(0.0), n.extend(0.0), DVec4::W);
                to_world =
                    to_world * translate(p0) * frame * scale(DVec3::new(radius, radius, length));
                ShapeKind::Cylinder
            }
            _ => unreachable!(),
        };
        props.finish(&reads)?;
        let det = DMat3::from_mat4(to_world).determinant();
        if det == 0.0 {
            return Err(Diagnostic::at(
                &to_world_span,
                format!(
                    "the to_world of {} is singular (it flattens the shape)",
                    props.what
                ),
            ));
        }
        // A mirroring to_world (negative determinant) is accepted as Mitsuba accepts it;
        // bind.rs reproduces what each of Mitsuba's shapes then does with its normals.
        Ok(Shape {
            kind,
            to_world,
            flip_normals,
            bsdf,
            emitter,
            id: node.attr_value("id").map(str::to_string),
            span: node.span.clone(),
        })
    }
}

/// `shapegroup`: its nested shapes, which only appear through instances. Mitsuba forbids
/// nesting groups and instances, and emitters inside a group.
fn shapegroup(props: &Props) -> Result<Vec<Shape>> {
    let mut out = Vec::new();
    for (o, p) in props.objects("shape") {
        match o {
            Object::Shape(s) => {
                if s.emitter.is_some() {
                    return Err(Diagnostic::at(
                        &p.span,
                        "a shapegroup cannot hold an emitting shape (Mitsuba does not instance emitters)",
                    ));
                }
                out.push((**s).clone())
            }
            _ => {
                return Err(Diagnostic::at(
                    &p.span,
                    "a shapegroup cannot hold instances or other shapegroups (Mitsuba forbids nested instancing)",
                ));
            }
        }
    }
    if let Some((_, p)) = props.objects("shapegroup").first() {
        return Err(Diagnostic::at(
            &p.span,
            "a shapegroup cannot hold other shapegroups (Mitsuba forbids nested instancing)",
        ));
    }
    props.finish(&["shapes"])?;
    Ok(out)
}

/// `instance`: a `<ref>` to a shapegroup and a `to_world`. Flattened here: each shape of
/// the group becomes its own shape with `to_world · shape.to_world` (a mesh is read once
/// per instance at bind time, and its triangles are stored once per instance).
fn instance(props: &Props, node: &Node) -> Result<Vec<Shape>> {
    let (to_world, tw_span) = props
        .transform("to_world")?
        .map_or((DMat4::IDENTITY, props.span.clone()), |(m, p)| {
            (m, p.span.clone())
        });
    let groups = props.objects("shapegroup");
    let shapes = props.objects("shape");
    if let Some((_, p)) = shapes.first() {
        return Err(Diagnostic::at(
            &p.span,
            "an instance takes a shapegroup (by <ref>), not a shape",
        ));
    }
    props.finish(&["to_world", "one shapegroup"])?;
    let group = match groups.as_slice() {
        [(Object::ShapeGroup(g), _)] => g,
        [] => {
            return Err(Diagnostic::at(&node.span, "an instance needs a shapegroup")
                .with_hint("add <ref id=\"...\"/> naming a <shape type=\"shapegroup\">"));
        }
        [_, (_, p), ..] => {
            return Err(Diagnostic::at(
                &p.span,
                "an instance takes one shapegroup, found a second one",
            ));
        }
        _ => unreachable!(),
    };
    let det = DMat3::from_mat4(to_world).determinant();
    if det == 0.0 {
        return Err(Diagnostic::at(
            &tw_span,
            "the to_world of the instance is singular",
        ));
    }
    if det < 0.0 {
        // Mitsuba carries an instance's hits through its to_world (normals by the inverse
        // transpose), which differs from a mirrored to_world on the shape itself (spheres
        // stay outward, face-normal meshes turn): flattening cannot tell the two apart yet.
        return Err(Diagnostic::at(
            &tw_span,
            "a mirroring instance to_world (negative determinant) is not supported yet",
        )
        .with_hint("mirror the shapes' own to_world inside the shapegroup instead"));
    }
    // Errors about a shape (e.g. its mesh file) keep pointing at the shape in the group.
    Ok(group
        .iter()
        .map(|s| {
            let mut s = s.clone();
            s.to_world = to_world * s.to_world;
            s.id = None;
            s
        })
        .collect())
}

fn display_dir(d: &std::path::Path) -> String {
    if d.as_os_str().is_empty() {
        "the current folder".into()
    } else {
        d.display().to_string()
    }
}

fn missing_file(f: &Attr, what: &str, node: &Node) -> Diagnostic {
    Diagnostic::at(&f.span, format!("{what} \"{}\" not found", f.value)).with_hint(format!(
        "looked in {}, the scene's folder and the <path> folders",
        display_dir(&node.base_dir)
    ))
}

fn unknown_tag(node: &Node, tag: &str, top_level: bool) -> Diagnostic {
    let plugins: Vec<&str> = PLUGIN_TAGS.iter().map(|(t, _)| *t).collect();
    let hint = if top_level {
        format!(
            "a scene holds {}, ref, include, default and path elements",
            plugins.join(", ")
        )
    } else {
        format!(
            "inside a plugin: properties ({}), nested plugins ({}) or <ref>",
            PROPERTY_TAGS.join(", "),
            plugins.join(", ")
        )
    };
    let msg = match tag {
        "blackbody" => "unknown element <blackbody>".to_string(),
        _ => format!("unknown element <{tag}>"),
    };
    let d = Diagnostic::at(&node.span, msg);
    if tag == "blackbody" {
        d.with_hint("write <spectrum type=\"blackbody\" name=\"...\"><float name=\"temperature\" value=\"...\"/></spectrum>")
    } else {
        d.with_hint(hint)
    }
}

/// `<transform>`: operations composed in file order, each applied after the previous ones.
fn transform(node: &Node) -> Result<DMat4> {
    let mut m = DMat4::IDENTITY;
    for op in &node.children {
        let t = match op.tag.as_str() {
            "translate" => {
                check_attrs(op, &["value", "x", "y", "z"])?;
                translate(parse_xyz(op, Some(0.0), false)?)
            }
            "scale" => {
                check_attrs(op, &["value", "x", "y", "z"])?;
                scale(parse_xyz(op, Some(1.0), true)?)
            }
            "rotate" => {
                check_attrs(op, &["value", "x", "y", "z", "angle"])?;
                let axis = parse_xyz(op, Some(0.0), false)?;
                let angle = attr_number(op, "angle")?.ok_or_else(|| {
                    Diagnostic::at(&op.span, "<rotate> needs an \"angle\" attribute (degrees)")
                })?;
                if axis == DVec3::ZERO {
                    return Err(Diagnostic::at(&op.span, "<rotate> needs a non-zero axis")
                        .with_hint("e.g. <rotate y=\"1\" angle=\"45\"/>"));
                }
                rotate(axis, angle)
            }
            "matrix" => {
                check_attrs(op, &["value"])?;
                let a = required(op, "value")?;
                let v = parse_numbers(a)?;
                match v.len() {
                    16 => matrix_row_major(&v.try_into().unwrap()),
                    9 => {
                        let r = DMat3::from_cols_array(&v.try_into().unwrap()).transpose();
                        DMat4::from_mat3(r)
                    }
                    n => {
                        return Err(Diagnostic::at(
                            &a.span,
                            format!(
                                "<matrix>: \"value\" must hold 16 numbers (row-major 4×4) or 9 (3×3), found {n}"
                            ),
                        ));
                    }
                }
            }
            "lookat" => {
                check_attrs(op, &["origin", "target", "up"])?;
                let origin = parse_vec_attr(required(op, "origin")?)?;
                let target = parse_vec_attr(required(op, "target")?)?;
                let up = op.attr("up").map(parse_vec_attr).transpose()?;
                look_at(origin, target, up).ok_or_else(|| {
                    Diagnostic::at(&op.span, "<lookat>: degenerate frame")
                        .with_hint("target must differ from origin, and up must not be parallel to target − origin")
                })?
            }
            other => {
                return Err(Diagnostic::at(
                    &op.span,
                    format!("unknown transform operation <{other}>"),
                )
                .with_hint("a <transform> holds translate, rotate, scale, matrix and lookat"));
            }
        };
        m = t * m;
    }
    if !m.is_finite() {
        return Err(Diagnostic::at(&node.span, "the transform is not finite"));
    }
    Ok(m)
}

fn integrator(props: &Props, ty: &str) -> Result<Integrator> {
    let hide_emitters = props.boolean("hide_emitters", false)?;
    if ty == "direct" {
        // Mitsuba: `shading_samples` sets both counts and excludes the other two.
        let shading = props.int_in("shading_samples", 1, 0, 1 << 20)? as u32;
        if props.has("shading_samples")
            && (props.has("emitter_samples") || props.has("bsdf_samples"))
        {
            return Err(Diagnostic::at(
                &props.span,
                "integrator \"direct\": give either shading_samples or emitter_samples/bsdf_samples, not both",
            ));
        }
        let emitter_samples = props.int_in("emitter_samples", shading as i64, 0, 1 << 20)? as u32;
        let bsdf_samples = props.int_in("bsdf_samples", shading as i64, 0, 1 << 20)? as u32;
        props.finish(&[
            "shading_samples",
            "emitter_samples",
            "bsdf_samples",
            "hide_emitters",
        ])?;
        return Ok(Integrator::Direct {
            emitter_samples,
            bsdf_samples,
            hide_emitters,
        });
    }
    let max_depth = props.int_in("max_depth", -1, -1, i32::MAX as i64)? as i32;
    let rr_depth = props.int_in("rr_depth", 5, 1, u32::MAX as i64)? as u32;
    if ty == "ptracer" {
        // Mitsuba's ptracer also has samples_per_pass and a timeout; neither changes the image.
        props.finish(&["max_depth", "rr_depth", "hide_emitters"])?;
        return Ok(Integrator::ParticleTracer {
            max_depth,
            rr_depth,
            hide_emitters,
        });
    }
    props.finish(&["max_depth", "rr_depth", "hide_emitters"])?;
    Ok(Integrator::Path {
        max_depth,
        rr_depth,
        hide_emitters,
    })
}

/// `moment` wraps one integrator and also outputs its second moment (Mitsuba's test suite
/// uses it to get variance images). The IR has no such wrapper: this lowers to the nested
/// integrator, and the renderer's variance output stands in for the moments.
fn moment(props: &Props) -> Result<Integrator> {
    let inner: Vec<(&Object, &Prop)> = props.objects("integrator");
    props.finish(&["one nested integrator"])?;
    match inner.as_slice() {
        [(Object::Integrator(i), _)] => Ok(i.clone()),
        [] => Err(Diagnostic::at(
            &props.span,
            format!("{} needs a nested integrator", props.what),
        )
        .with_hint("e.g. <integrator type=\"moment\"><integrator type=\"path\"/></integrator>")),
        [_, (_, p), ..] => Err(Diagnostic::at(
            &p.span,
            format!(
                "{} takes one nested integrator, found a second one",
                props.what
            ),
        )),
        _ => unreachable!(),
    }
}

fn default_film() -> Film {
    Film {
        width: DEFAULT_FILM_SIZE.0,
        height: DEFAULT_FILM_SIZE.1,
        pixel_format: PixelFormat::Rgb,
        component_format: ComponentFormat::Float16,
        filter: Filter::Gaussian {
            stddev: DEFAULT_GAUSSIAN_STDDEV,
            radius: 4.0 * DEFAULT_GAUSSIAN_STDDEV,
        },
    }
}

fn default_sampler() -> Sampler {
    Sampler {
        kind: SamplerKind::Independent,
        sample_count: DEFAULT_SAMPLE_COUNT,
        seed: 0,
    }
}

/// The sensor of a scene that has none: Mitsuba's `perspective` defaults.
fn default_sensor(span: Span) -> Sensor {
    let film = default_film();
    let fov_x = fov_to_x(
        focal_length_to_diagonal_fov(DEFAULT_FOCAL_LENGTH_MM),
        FovAxis::Diagonal,
        film.width,
        film.height,
    );
    Sensor {
        kind: SensorKind::Perspective { fov_x },
        to_world: DMat4::IDENTITY,
        near_clip: DEFAULT_NEAR_CLIP,
        far_clip: DEFAULT_FAR_CLIP,
        film,
        sampler: default_sampler(),
        span,
    }
}

fn sensor(props: &Props, ty: &str) -> Result<Sensor> {
    let film = match props.single_object("film")? {
        Some((Object::Film(f), _)) => f.clone(),
        _ => default_film(),
    };
    let sampler = match props.single_object("sampler")? {
        Some((Object::Sampler(s), _)) => s.clone(),
        _ => default_sampler(),
    };
    let (to_world, to_world_span) = props
        .transform("to_world")?
        .map_or((DMat4::IDENTITY, props.span.clone()), |(m, p)| {
            (m, p.span.clone())
        });
    let near_clip = props.positive_float("near_clip", DEFAULT_NEAR_CLIP, false)?;
    let far_clip = props.positive_float("far_clip", DEFAULT_FAR_CLIP, false)?;
    if far_clip <= near_clip {
        return Err(Diagnostic::at(
            &props.span,
            format!(
                "{}: far_clip ({far_clip}) must exceed near_clip ({near_clip})",
                props.what
            ),
        ));
    }
    if ty == "orthographic" {
        props.finish(&["to_world", "near_clip", "far_clip", "a film", "a sampler"])?;
        return Ok(Sensor {
            kind: SensorKind::Orthographic,
            to_world,
            near_clip,
            far_clip,
            film,
            sampler,
            span: props.span.clone(),
        });
    }
    let fov_x = sensor_fov_x(props, &film)?;
    let kind = if ty == "thinlens" {
        let Some((aperture_radius, p)) = props.float("aperture_radius")? else {
            return Err(Diagnostic::at(
                &props.span,
                "sensor \"thinlens\" needs an aperture_radius",
            )
            .with_hint(
                "add <float name=\"aperture_radius\" value=\"0.1\"/> (Mitsuba requires it too)",
            ));
        };
        if aperture_radius < 0.0 {
            return Err(Diagnostic::at(
                &p.value_span,
                format!("aperture_radius must be ≥ 0, found {aperture_radius}"),
            ));
        }
        let focus_distance = props.positive_float("focus_distance", far_clip, false)?;
        // Mitsuba: "Scale factors in the camera-to-world transformation are not allowed!"
        let lin = DMat3::from_mat4(to_world);
        let scaled = [lin.x_axis, lin.y_axis, lin.z_axis]
            .iter()
            .any(|c| (c.length() - 1.0).abs() > 1e-3);
        if scaled {
            return Err(Diagnostic::at(
                &to_world_span,
                "the to_world of sensor \"thinlens\" scales (Mitsuba does not allow that)",
            )
            .with_hint("use only rotations, translations and lookat"));
        }
        SensorKind::ThinLens {
            fov_x,
            aperture_radius,
            focus_distance,
        }
    } else {
        SensorKind::Perspective { fov_x }
    };
    let mut reads = vec![
        "to_world",
        "fov",
        "fov_axis",
        "focal_length",
        "near_clip",
        "far_clip",
        "a film",
        "a sampler",
    ];
    if ty == "thinlens" {
        reads.extend(["aperture_radius", "focus_distance"]);
    }
    props.finish(&reads)?;
    Ok(Sensor {
        kind,
        to_world,
        near_clip,
        far_clip,
        film,
        sampler,
        span: props.span.clone(),
    })
}

/// The horizontal field of view of a perspective or thin-lens camera, from Mitsuba's
/// `fov`/`fov_axis`/`focal_length`.
fn sensor_fov_x(props: &Props, film: &Film) -> Result<f64> {
    fov_x(props, film.width, film.height)
}

/// The horizontal field of view of an image of `width`×`height` from fov and fov_axis, or
/// focal_length (default 50 mm), read as Mitsuba's perspective sensor and projector do.
fn fov_x(props: &Props, width: u32, height: u32) -> Result<f64> {
    // Mitsuba reads fov_axis only together with fov: beside focal_length it is unused.
    let fov_axis = if props.has("fov") {
        props.string("fov_axis")?
    } else {
        None
    };
    let axis = match fov_axis {
        None => FovAxis::X,
        Some((s, p)) => match s.to_ascii_lowercase().as_str() {
            "x" => FovAxis::X,
            "y" => FovAxis::Y,
            "diagonal" => FovAxis::Diagonal,
            "smaller" => FovAxis::Smaller,
            "larger" => FovAxis::Larger,
            _ => {
                return Err(
                    Diagnostic::at(&p.value_span, format!("unknown fov_axis \"{s}\""))
                        .with_hint("fov_axis is one of x, y, diagonal, smaller, larger"),
                );
            }
        },
    };
    Ok(if props.has("fov") && props.has("focal_length") {
        let p = props.find("focal_length").unwrap();
        return Err(Diagnostic::at(
            &p.span,
            format!("{}: give either fov or focal_length, not both", props.what),
        ));
    } else if let Some((fov, p)) = props.float("fov")? {
        if !(fov > 0.0 && fov < 180.0) {
            return Err(Diagnostic::at(
                &p.value_span,
                format!("fov must lie in (0, 180) degrees, found {fov}"),
            ));
        }
        fov_to_x(fov, axis, width, height)
    } else {
        let f = match props.string("focal_length")? {
            None => DEFAULT_FOCAL_LENGTH_MM,
            Some((s, p)) => {
                let t = s.trim();
                let t = t.strip_suffix("mm").unwrap_or(t).trim();
                match t.parse::<f64>() {
                    Ok(v) if v.is_finite() && v > 0.0 => v,
                    _ => {
                        return Err(Diagnostic::at(
                            &p.value_span,
                            format!("focal_length \"{s}\" is not a positive length in millimetres"),
                        )
                        .with_hint("e.g. value=\"50mm\""));
                    }
                }
            }
        };
        fov_to_x(
            focal_length_to_diagonal_fov(f),
            FovAxis::Diagonal,
            width,
            height,
        )
    })
}

fn film(props: &Props) -> Result<Film> {
    let width = props.int_in("width", DEFAULT_FILM_SIZE.0 as i64, 1, 1 << 16)? as u32;
    let height = props.int_in("height", DEFAULT_FILM_SIZE.1 as i64, 1, 1 << 16)? as u32;
    let pixel_format = match props.string("pixel_format")? {
        None => PixelFormat::Rgb,
        Some((s, p)) => match s.to_ascii_lowercase().as_str() {
            "rgb" => PixelFormat::Rgb,
            "rgba" => PixelFormat::Rgba,
            "xyz" => PixelFormat::Xyz,
            "xyza" => PixelFormat::Xyza,
            "luminance" => PixelFormat::Luminance,
            "luminance_alpha" => PixelFormat::LuminanceAlpha,
            _ => {
                return Err(Diagnostic::at(&p.value_span, format!("unknown pixel_format \"{s}\""))
                    .with_hint("pixel_format is one of rgb, rgba, xyz, xyza, luminance, luminance_alpha"));
            }
        },
    };
    let component_format = match props.string("component_format")? {
        None => ComponentFormat::Float16,
        Some((s, p)) => match s.to_ascii_lowercase().as_str() {
            "float16" => ComponentFormat::Float16,
            "float32" => ComponentFormat::Float32,
            _ => {
                return Err(Diagnostic::at(
                    &p.value_span,
                    format!("unsupported component_format \"{s}\""),
                )
                .with_hint("component_format is float16 or float32"));
            }
        },
    };
    if let Some((s, p)) = props.string("file_format")? {
        if !matches!(s.to_ascii_lowercase().as_str(), "openexr" | "exr") {
            return Err(
                Diagnostic::at(&p.value_span, format!("unsupported file_format \"{s}\""))
                    .with_hint("spektral writes OpenEXR: file_format \"openexr\""),
            );
        }
    }
    let filter = match props.single_object("rfilter")? {
        Some((Object::Filter(f), _)) => *f,
        _ => default_film().filter,
    };
    props.finish(&[
        "width",
        "height",
        "pixel_format",
        "component_format",
        "file_format",
        "an rfilter",
    ])?;
    Ok(Film {
        width,
        height,
        pixel_format,
        component_format,
        filter,
    })
}

fn sampler(props: &Props, ty: &str) -> Result<Sampler> {
    let requested = props.int_in(
        "sample_count",
        DEFAULT_SAMPLE_COUNT as i64,
        1,
        u32::MAX as i64,
    )? as u32;
    let seed = props.int_in("seed", 0, 0, i64::MAX)? as u64;
    let mut reads = vec!["sample_count", "seed"];
    let (kind, sample_count) = match ty {
        "stratified" | "multijitter" => {
            reads.push("jitter");
            let jitter = props.boolean("jitter", true)?;
            let n = requested as u64;
            let rounded = if ty == "stratified" {
                // Mitsuba rounds up to the next square.
                let r = (n as f64).sqrt().ceil() as u64;
                let r = if (r - 1) * (r - 1) >= n { r - 1 } else { r };
                r * r
            } else {
                // Mitsuba: ⌊√n⌋ columns, as many rows as needed.
                let a = ((n as f64).sqrt().floor() as u64).max(1);
                let a = if (a + 1) * (a + 1) <= n { a + 1 } else { a };
                n.div_ceil(a) * a
            };
            let rounded = u32::try_from(rounded).map_err(|_| {
                Diagnostic::at(&props.span, format!("sample_count {n} is too large"))
            })?;
            let kind = if ty == "stratified" {
                SamplerKind::Stratified { jitter }
            } else {
                SamplerKind::MultiJitter { jitter }
            };
            (kind, rounded)
        }
        _ => (SamplerKind::Independent, requested),
    };
    props.finish(&reads)?;
    Ok(Sampler {
        kind,
        sample_count,
        seed,
    })
}

fn rfilter(props: &Props, ty: &str) -> Result<Filter> {
    let f = match ty {
        "box" => {
            props.finish(&[])?;
            Filter::Box { radius: BOX_RADIUS }
        }
        "tent" => {
            let radius = props.positive_float("radius", DEFAULT_TENT_RADIUS, false)?;
            props.finish(&["radius"])?;
            Filter::Tent { radius }
        }
        "gaussian" => {
            let stddev = props.positive_float("stddev", DEFAULT_GAUSSIAN_STDDEV, false)?;
            props.finish(&["stddev"])?;
            Filter::Gaussian {
                stddev,
                radius: 4.0 * stddev,
            }
        }
        _ => unreachable!(),
    };
    Ok(f)
}

/// An index of refraction given as a number, one of Mitsuba's names (a constant, as in
/// Mitsuba), or a Schott catalogue glass (`N-BK7`, `schott:N-BK7`: dispersive).
fn ior(props: &Props, name: &str, default: &str) -> Result<Ior> {
    let Some(p) = props.take(name) else {
        return Ok(Ior::Value(named_ior(default).unwrap()));
    };
    if let Value::Str(s) = &p.value {
        if named_ior(s).is_none() {
            if let Some(g) = crate::spectral::glass::lookup(s) {
                return Ok(Ior::Glass(g.name.clone()));
            }
        }
    }
    let v = match &p.value {
        Value::Float(v) => *v,
        Value::Integer(v) => *v as f64,
        Value::Str(s) => named_ior(s).ok_or_else(|| {
            Diagnostic::at(
                &p.value_span,
                format!("unknown IOR name \"{s}\" for {} of {}", name, props.what),
            )
            .with_hint(format!(
                "known names: {}, or a Schott glass such as N-BK7 (`spektral glass` lists them); or give a number with <float>",
                NAMED_IORS
                    .iter()
                    .map(|(n, _)| *n)
                    .collect::<Vec<_>>()
                    .join(", ")
            ))
        })?,
        _ => return Err(props.wrong_type(p, "<float> or <string> (a named IOR)")),
    };
    if v <= 0.0 {
        return Err(Diagnostic::at(
            &p.value_span,
            format!("{name} of {} must be > 0, found {v}", props.what),
        ));
    }
    Ok(Ior::Value(v))
}

fn bsdf(props: &Props, ty: &str) -> Result<Bsdf> {
    let b = match ty {
        "diffuse" => {
            let reflectance = props.spectrum_or_texture(
                "reflectance",
                DEFAULT_DIFFUSE_REFLECTANCE,
                SpecUse::Reflectance,
            )?;
            props.finish(&["reflectance"])?;
            Bsdf::Diffuse { reflectance }
        }
        "dielectric" => {
            let int_ior = ior(props, "int_ior", "bk7")?;
            let ext_ior = ior(props, "ext_ior", "air")?;
            let specular_reflectance =
                props.spectrum_or_texture("specular_reflectance", 1.0, SpecUse::Reflectance)?;
            let specular_transmittance =
                props.spectrum_or_texture("specular_transmittance", 1.0, SpecUse::Reflectance)?;
            props.finish(&[
                "int_ior",
                "ext_ior",
                "specular_reflectance",
                "specular_transmittance",
            ])?;
            Bsdf::Dielectric {
                int_ior,
                ext_ior,
                specular_reflectance,
                specular_transmittance,
            }
        }
        "roughconductor" | "roughdielectric" | "thindielectric" | "plastic" | "roughplastic"
        | "blendbsdf" => return rough_bsdf(props, ty),
        "conductor" => {
            let material = match props.string("material")? {
                None => None,
                Some((s, p)) => Some((s.to_string(), p)),
            };
            let is_none = material.as_ref().is_none_or(|(m, _)| m == "none");
            let (eta, k) = if props.has("eta") || is_none {
                if let (Some((m, p)), false) = (&material, is_none) {
                    return Err(Diagnostic::at(
                        &p.span,
                        format!(
                            "{}: give either material \"{m}\" or eta/k, not both",
                            props.what
                        ),
                    ));
                }
                (
                    props.spectrum("eta", 0.0, SpecUse::Unbounded)?,
                    props.spectrum("k", 1.0, SpecUse::Unbounded)?,
                )
            } else {
                let (m, p) = material.as_ref().unwrap();
                if !crate::spectral::metals::mitsuba_preset_names().contains(&m.as_str()) {
                    return Err(Diagnostic::at(
                        &p.value_span,
                        format!("unknown conductor material \"{m}\""),
                    )
                    .with_hint(format!(
                        "Mitsuba's presets: none, {}",
                        crate::spectral::metals::mitsuba_preset_names().join(", ")
                    )));
                }
                (
                    SpectrumDesc::Named(format!("mitsuba-ior:{m}.eta")),
                    SpectrumDesc::Named(format!("mitsuba-ior:{m}.k")),
                )
            };
            let specular_reflectance =
                props.spectrum_or_texture("specular_reflectance", 1.0, SpecUse::Reflectance)?;
            let reads: &[&str] = if is_none {
                &["material", "eta", "k", "specular_reflectance"]
            } else {
                &["material", "specular_reflectance"]
            };
            props.finish(reads)?;
            Bsdf::Conductor {
                eta,
                k,
                specular_reflectance,
            }
        }
        "polarizer" => {
            let theta = props.angle("theta", 0.0)?;
            let transmittance = props.spectrum("transmittance", 1.0, SpecUse::Reflectance)?;
            let polarizing = props.boolean("polarizing", true)?;
            props.finish(&["theta", "transmittance", "polarizing"])?;
            Bsdf::Polarizer {
                theta,
                transmittance,
                polarizing,
            }
        }
        "retarder" => {
            let theta = props.angle("theta", 0.0)?;
            let delta = props.angle("delta", 90.0)?;
            let transmittance = props.spectrum("transmittance", 1.0, SpecUse::Reflectance)?;
            props.finish(&["theta", "delta", "transmittance"])?;
            Bsdf::Retarder {
                theta,
                delta,
                transmittance,
            }
        }
        "fluorescent" => fluorescent(props)?,
        "principled" => principled(props)?,
        "principledthin" => principled_thin(props)?,
        "twosided" => {
            let inner: Vec<Bsdf> = props
                .objects("bsdf")
                .into_iter()
                .filter_map(|(o, _)| {
                    if let Object::Bsdf(b) = o {
                        Some(b.clone())
                    } else {
                        None
                    }
                })
                .collect();
            props.finish(&["one or two bsdfs"])?;
            match inner.len() {
                1 => Bsdf::TwoSided {
                    front: Box::new(inner[0].clone()),
                    back: Box::new(inner[0].clone()),
                },
                2 => Bsdf::TwoSided {
                    front: Box::new(inner[0].clone()),
                    back: Box::new(inner[1].clone()),
                },
                n => {
                    return Err(Diagnostic::at(
                        &props.span,
                        format!("bsdf \"twosided\" needs one or two nested bsdfs, found {n}"),
                    ));
                }
            }
        }
        "mask" => {
            let opacity = props.float_or_texture("opacity", 0.5)?;
            let nested = nested_bsdf(props)?;
            props.finish(&["opacity", "a bsdf"])?;
            Bsdf::Mask {
                opacity,
                nested: Box::new(nested),
            }
        }
        "bumpmap" => {
            let scale = props.float("scale")?.map_or(1.0, |(v, _)| v);
            let Some(height) = props.nested_texture("arbitrary")? else {
                return Err(Diagnostic::at(
                    &props.span,
                    "bsdf \"bumpmap\" needs a nested height texture",
                )
                .with_hint("add e.g. <texture type=\"bitmap\"> with a grey or raw image"));
            };
            let nested = nested_bsdf(props)?;
            let perturb = perturb_options(props)?;
            props.finish(&[
                "scale",
                "flip_invalid_normals",
                "use_shadowing_function",
                "a texture",
                "a bsdf",
            ])?;
            Bsdf::BumpMap {
                height: Box::new(height),
                scale,
                perturb,
                nested: Box::new(nested),
            }
        }
        "normalmap" => {
            let Some(normalmap) = props.nested_texture("normalmap")? else {
                return Err(Diagnostic::at(
                    &props.span,
                    "bsdf \"normalmap\" needs a nested normal map texture",
                )
                .with_hint("add <texture type=\"bitmap\" name=\"normalmap\"> with <boolean name=\"raw\" value=\"true\"/>"));
            };
            let nested = nested_bsdf(props)?;
            let perturb = perturb_options(props)?;
            props.finish(&[
                "normalmap",
                "flip_invalid_normals",
                "use_shadowing_function",
                "a bsdf",
            ])?;
            Bsdf::NormalMap {
                normalmap: Box::new(normalmap),
                perturb,
                nested: Box::new(nested),
            }
        }
        _ => unreachable!(),
    };
    Ok(b)
}

fn perturb_options(props: &Props) -> Result<crate::ir::Perturb> {
    Ok(crate::ir::Perturb {
        flip_invalid_normals: props.boolean("flip_invalid_normals", true)?,
        use_shadowing_function: props.boolean("use_shadowing_function", true)?,
    })
}

/// The one nested BSDF of an adapter (mask, bumpmap, normalmap).
/// spektral's `fluorescent`: `filename` (a BFC-450 matrix) or the parametric model.
fn fluorescent(props: &Props) -> Result<Bsdf> {
    use crate::ir::Fluorescence;
    use crate::spectral::bfc;
    const PARAMS: [&str; 6] = [
        "excitation",
        "excitation_width",
        "emission",
        "emission_width",
        "quantum_yield",
        "reflectance",
    ];
    if let Some((name, p)) = props.string("filename")? {
        props.finish(&["filename"])?;
        let path = resolve_file(name, &p.base_dir, &[]).ok_or_else(|| {
            Diagnostic::at(&p.value_span, format!("BFC file \"{name}\" not found"))
        })?;
        let text = std::fs::read_to_string(&path).map_err(|e| {
            Diagnostic::at(
                &p.value_span,
                format!("cannot read {}: {e}", path.display()),
            )
        })?;
        let matrix = bfc::parse_bfc(&text).map_err(|e| {
            let at = crate::diag::Span::new(
                std::sync::Arc::new(path.clone()),
                e.line as u32,
                e.col as u32,
            );
            Diagnostic::at(&at, format!("BFC-450 matrix: {}", e.message))
                .with_hint(format!("read for the fluorescent bsdf at {}", p.value_span))
        })?;
        return Ok(Bsdf::Fluorescent(Box::new(Fluorescence::File {
            filename: name.to_string(),
            matrix: std::sync::Arc::new(matrix),
        })));
    }
    let get = |name: &str, default: f64| -> Result<(f32, Option<Span>)> {
        Ok(match props.float(name)? {
            Some((v, p)) => (v as f32, Some(p.value_span.clone())),
            None => (default as f32, None),
        })
    };
    let d = bfc::Parametric::default();
    let (excitation, s_x) = get("excitation", d.excitation as f64)?;
    let (excitation_width, _) = get("excitation_width", d.excitation_width as f64)?;
    let (emission, s_e) = get("emission", d.emission as f64)?;
    let (emission_width, _) = get("emission_width", d.emission_width as f64)?;
    let (quantum_yield, s_q) = get("quantum_yield", d.quantum_yield as f64)?;
    let reflectance = props.spectrum(
        "reflectance",
        bfc::DEFAULT_REFLECTANCE,
        SpecUse::Reflectance,
    )?;
    props.finish(&PARAMS)?;
    let params = bfc::Parametric {
        excitation,
        excitation_width,
        emission,
        emission_width,
        quantum_yield,
    };
    if let Err(msg) = params.validate() {
        let span = s_q.or(s_e).or(s_x).unwrap_or_else(|| props.span.clone());
        return Err(Diagnostic::at(&span, format!("fluorescent: {msg}")));
    }
    Ok(Bsdf::Fluorescent(Box::new(Fluorescence::Parametric {
        params,
        reflectance,
    })))
}

fn nested_bsdf(props: &Props) -> Result<Bsdf> {
    match props.single_object("bsdf")? {
        Some((Object::Bsdf(b), _)) => Ok(b.clone()),
        _ => Err(Diagnostic::at(
            &props.span,
            format!("{} needs a nested bsdf", props.what),
        )),
    }
}

/// A projector's horizontal field of view, read like a perspective camera's (fov with
/// fov_axis, or focal_length, default 50 mm) for its texture's resolution: 1×1 for the
/// constant irradiance spektral supports.
/// Emitters take bitmap textures only (what Mitsuba's test scenes use; a checkerboard or
/// mesh attribute in an emitter is refused).
fn emitter_bitmap_only(d: &SpectrumDesc, what: &str) -> Result<()> {
    if let SpectrumDesc::Texture(t) = d {
        if !matches!(**t, Texture::Bitmap { .. }) {
            return Err(Diagnostic::at(
                t.span(),
                format!("{what} cannot be a {} texture in spektral", t.plugin()),
            )
            .with_hint("use a bitmap texture or a constant spectrum"));
        }
    }
    Ok(())
}

/// The pixel size of an image file (for a projector's aspect ratio).
fn image_size(path: &Path, span: &Span) -> Result<(u32, u32)> {
    let img = crate::render::texture::decode_image(path).map_err(|e| Diagnostic::at(span, e))?;
    if img.width == 0 || img.height == 0 {
        return Err(Diagnostic::at(
            span,
            format!("image '{}' has no pixels", path.display()),
        ));
    }
    Ok((img.width as u32, img.height as u32))
}

/// A conductor's (η, k): `material` (a Mitsuba preset, default "none") or explicit eta/k.
/// Returns them and the names read.
fn conductor_ior(props: &Props) -> Result<(SpectrumDesc, SpectrumDesc, bool)> {
    let material = match props.string("material")? {
        None => None,
        Some((s, p)) => Some((s.to_string(), p)),
    };
    let is_none = material.as_ref().is_none_or(|(m, _)| m == "none");
    if props.has("eta") || is_none {
        if let (Some((m, p)), false) = (&material, is_none) {
            return Err(Diagnostic::at(
                &p.span,
                format!(
                    "{}: give either material \"{m}\" or eta/k, not both",
                    props.what
                ),
            ));
        }
        return Ok((
            props.spectrum("eta", 0.0, SpecUse::Unbounded)?,
            props.spectrum("k", 1.0, SpecUse::Unbounded)?,
            true,
        ));
    }
    let (m, p) = material.as_ref().unwrap();
    if !crate::spectral::metals::mitsuba_preset_names().contains(&m.as_str()) {
        return Err(
            Diagnostic::at(&p.value_span, format!("unknown conductor material \"{m}\"")).with_hint(
                format!(
                    "Mitsuba's presets: none, {}",
                    crate::spectral::metals::mitsuba_preset_names().join(", ")
                ),
            ),
        );
    }
    Ok((
        SpectrumDesc::Named(format!("mitsuba-ior:{m}.eta")),
        SpectrumDesc::Named(format!("mitsuba-ior:{m}.k")),
        false,
    ))
}

/// Mitsuba's microfacet properties: distribution (beckmann default, or ggx), alpha (0.1) or
/// both alpha_u and alpha_v, sample_visible (true). `textured`: alpha may be a texture;
/// `aniso`: alpha_u/alpha_v are allowed.
fn microfacet(props: &Props, textured: bool, aniso: bool) -> Result<MicrofacetDesc> {
    let distribution = match props.string("distribution")? {
        None => MicrofacetKind::Beckmann,
        Some((s, p)) => match s.to_lowercase().as_str() {
            "beckmann" => MicrofacetKind::Beckmann,
            "ggx" => MicrofacetKind::Ggx,
            _ => {
                return Err(Diagnostic::at(
                    &p.value_span,
                    format!(
                        "invalid distribution \"{s}\" for {}: must be \"beckmann\" or \"ggx\"",
                        props.what
                    ),
                ));
            }
        },
    };
    let alpha_of = |name: &str| -> Result<SpectrumDesc> {
        if textured {
            props.spectrum_or_texture(name, 0.1, SpecUse::Unbounded)
        } else {
            Ok(SpectrumDesc::Uniform(
                props.float(name)?.map(|(v, _)| v).unwrap_or(0.1),
            ))
        }
    };
    let (hu, hv) = (props.find("alpha_u"), props.find("alpha_v"));
    let alpha = if hu.is_some() || hv.is_some() {
        if let Some(p) = props.find("alpha") {
            return Err(Diagnostic::at(
                &p.span,
                format!(
                    "{}: give either alpha or alpha_u/alpha_v, not both",
                    props.what
                ),
            ));
        }
        if hu.is_none() || hv.is_none() {
            let p = hu.or(hv).unwrap();
            return Err(Diagnostic::at(
                &p.span,
                format!("{}: both alpha_u and alpha_v must be given", props.what),
            ));
        }
        let (u, v) = (alpha_of("alpha_u")?, alpha_of("alpha_v")?);
        if !aniso && u != v {
            return Err(Diagnostic::at(
                &hu.unwrap().span,
                format!(
                    "{} does not support anisotropic roughness (alpha_u ≠ alpha_v), as in Mitsuba",
                    props.what
                ),
            ));
        }
        if aniso {
            Roughness::Anisotropic { u, v }
        } else {
            Roughness::Isotropic(u)
        }
    } else {
        Roughness::Isotropic(alpha_of("alpha")?)
    };
    let sample_visible = props.boolean("sample_visible", true)?;
    Ok(MicrofacetDesc {
        distribution,
        alpha,
        sample_visible,
    })
}

/// An IOR that must be a number (plastic): a catalogue glass is an error.
fn number_ior(props: &Props, name: &str, default: &str) -> Result<f64> {
    match ior(props, name, default)? {
        Ior::Value(v) => Ok(v),
        Ior::PovDispersion { .. } => unreachable!("Mitsuba XML has no POV dispersion"),
        Ior::Glass(g) => {
            let span = props.find(name).map(|p| p.value_span.clone()).unwrap();
            Err(Diagnostic::at(
                &span,
                format!(
                    "{name} of {}: the catalogue glass {g} is dispersive, which {} does not support",
                    props.what, props.what
                ),
            )
            .with_hint("give a number or one of Mitsuba's IOR names"))
        }
    }
}

/// Mitsuba rejects int_ior == ext_ior for the rough interfaces.
fn iors_differ(props: &Props, int: &Ior, ext: &Ior) -> Result<()> {
    if int == ext {
        let span = props
            .find("int_ior")
            .or(props.find("ext_ior"))
            .map(|p| p.value_span.clone())
            .unwrap_or_else(|| props.span.clone());
        return Err(Diagnostic::at(
            &span,
            format!(
                "{}: the interior and exterior indices of refraction must differ",
                props.what
            ),
        ));
    }
    Ok(())
}

const MICROFACET_READS: [&str; 5] = [
    "distribution",
    "alpha",
    "alpha_u",
    "alpha_v",
    "sample_visible",
];

/// A sampling rate of the Disney BSDFs: a float ≥ 0 (default 1).
fn sampling_rate(props: &Props, name: &str) -> Result<f64> {
    props.positive_float(name, 1.0, true)
}

/// Mitsuba's `principled` (Mitsuba 3.9.1's defaults; floats may be textures except eta,
/// specular and the sampling rates).
fn principled(props: &Props) -> Result<Bsdf> {
    let f = |name: &str, default: f64| props.float_or_texture(name, default);
    let base_color = props.spectrum_or_texture("base_color", 0.5, SpecUse::Reflectance)?;
    let roughness = f("roughness", 0.5)?;
    let anisotropic = f("anisotropic", 0.0)?;
    let metallic = f("metallic", 0.0)?;
    let spec_trans = f("spec_trans", 0.0)?;
    let ior = match (props.find("eta"), props.find("specular")) {
        (Some(_), Some(p)) => {
            return Err(Diagnostic::at(
                &p.span,
                "bsdf \"principled\": give either eta or specular, not both (Mitsuba rejects both)",
            )
            .with_hint("specular s means eta = 2 / (1 - sqrt(0.08 s)) - 1"));
        }
        (Some(_), None) => {
            let eta = props.positive_float("eta", 1.5, false)?;
            PrincipledIor::Eta(eta)
        }
        (None, _) => {
            let s = props.positive_float("specular", 0.5, true)?;
            if 0.08 * s >= 1.0 {
                let p = props.find("specular").unwrap();
                return Err(Diagnostic::at(
                    &p.value_span,
                    format!(
                        "specular {s} of bsdf \"principled\" has no index of refraction: it must be below 12.5"
                    ),
                ));
            }
            PrincipledIor::Specular(s)
        }
    };
    let spec_tint = f("spec_tint", 0.0)?;
    let sheen = f("sheen", 0.0)?;
    let sheen_tint = f("sheen_tint", 0.0)?;
    let flatness = f("flatness", 0.0)?;
    let clearcoat = f("clearcoat", 0.0)?;
    let clearcoat_gloss = f("clearcoat_gloss", 0.0)?;
    let main_specular_sampling_rate = sampling_rate(props, "main_specular_sampling_rate")?;
    let clearcoat_sampling_rate = sampling_rate(props, "clearcoat_sampling_rate")?;
    let diffuse_reflectance_sampling_rate =
        sampling_rate(props, "diffuse_reflectance_sampling_rate")?;
    props.finish(&[
        "base_color",
        "roughness",
        "anisotropic",
        "metallic",
        "spec_trans",
        "eta",
        "specular",
        "spec_tint",
        "sheen",
        "sheen_tint",
        "flatness",
        "clearcoat",
        "clearcoat_gloss",
        "main_specular_sampling_rate",
        "clearcoat_sampling_rate",
        "diffuse_reflectance_sampling_rate",
    ])?;
    Ok(Bsdf::Principled(Box::new(crate::ir::Principled {
        base_color,
        roughness,
        anisotropic,
        metallic,
        spec_trans,
        ior,
        spec_tint,
        sheen,
        sheen_tint,
        flatness,
        clearcoat,
        clearcoat_gloss,
        main_specular_sampling_rate,
        clearcoat_sampling_rate,
        diffuse_reflectance_sampling_rate,
    })))
}

/// Mitsuba's `principledthin` (every float but the sampling rates may be a texture, eta too).
fn principled_thin(props: &Props) -> Result<Bsdf> {
    let f = |name: &str, default: f64| props.float_or_texture(name, default);
    let base_color = props.spectrum_or_texture("base_color", 0.5, SpecUse::Reflectance)?;
    let roughness = f("roughness", 0.5)?;
    let anisotropic = f("anisotropic", 0.0)?;
    let spec_trans = f("spec_trans", 0.0)?;
    let eta = f("eta", 1.5)?;
    if let SpectrumDesc::Uniform(v) = eta {
        if v <= 0.0 {
            let p = props.find("eta").unwrap();
            return Err(Diagnostic::at(
                &p.value_span,
                format!("eta of bsdf \"principledthin\" must be > 0, found {v}"),
            ));
        }
    }
    let spec_tint = f("spec_tint", 0.0)?;
    let sheen = f("sheen", 0.0)?;
    let sheen_tint = f("sheen_tint", 0.0)?;
    let flatness = f("flatness", 0.0)?;
    let diff_trans = f("diff_trans", 0.0)?;
    let specular_reflectance_sampling_rate =
        sampling_rate(props, "specular_reflectance_sampling_rate")?;
    let specular_transmittance_sampling_rate =
        sampling_rate(props, "specular_transmittance_sampling_rate")?;
    let diffuse_reflectance_sampling_rate =
        sampling_rate(props, "diffuse_reflectance_sampling_rate")?;
    let diffuse_transmittance_sampling_rate =
        sampling_rate(props, "diffuse_transmittance_sampling_rate")?;
    props.finish(&[
        "base_color",
        "roughness",
        "anisotropic",
        "spec_trans",
        "eta",
        "spec_tint",
        "sheen",
        "sheen_tint",
        "flatness",
        "diff_trans",
        "specular_reflectance_sampling_rate",
        "specular_transmittance_sampling_rate",
        "diffuse_reflectance_sampling_rate",
        "diffuse_transmittance_sampling_rate",
    ])?;
    Ok(Bsdf::PrincipledThin(Box::new(crate::ir::PrincipledThin {
        base_color,
        roughness,
        anisotropic,
        spec_trans,
        eta,
        spec_tint,
        sheen,
        sheen_tint,
        flatness,
        diff_trans,
        specular_reflectance_sampling_rate,
        specular_transmittance_sampling_rate,
        diffuse_reflectance_sampling_rate,
        diffuse_transmittance_sampling_rate,
    })))
}

fn rough_bsdf(props: &Props, ty: &str) -> Result<Bsdf> {
    let refl = |name: &str| props.spectrum(name, 1.0, SpecUse::Reflectance);
    let b = match ty {
        "roughconductor" => {
            let (eta, k, explicit) = conductor_ior(props)?;
            let microfacet = microfacet(props, true, true)?;
            let specular_reflectance = refl("specular_reflectance")?;
            let mut reads = vec!["material"];
            if explicit {
                reads.extend(["eta", "k"]);
            }
            reads.extend(MICROFACET_READS);
            reads.push("specular_reflectance");
            props.finish(&reads)?;
            Bsdf::RoughConductor {
                microfacet,
                eta,
                k,
                specular_reflectance,
            }
        }
        "roughdielectric" | "thindielectric" => {
            let int_ior = ior(props, "int_ior", "bk7")?;
            let ext_ior = ior(props, "ext_ior", "air")?;
            let microfacet = if ty == "roughdielectric" {
                iors_differ(props, &int_ior, &ext_ior)?;
                Some(microfacet(props, true, true)?)
            } else {
                None
            };
            let specular_reflectance = refl("specular_reflectance")?;
            let specular_transmittance = refl("specular_transmittance")?;
            let mut reads = vec!["int_ior", "ext_ior"];
            if microfacet.is_some() {
                reads.extend(MICROFACET_READS);
            }
            reads.extend(["specular_reflectance", "specular_transmittance"]);
            props.finish(&reads)?;
            match microfacet {
                Some(microfacet) => Bsdf::RoughDielectric {
                    microfacet,
                    int_ior,
                    ext_ior,
                    specular_reflectance,
                    specular_transmittance,
                },
                None => Bsdf::ThinDielectric {
                    int_ior,
                    ext_ior,
                    specular_reflectance,
                    specular_transmittance,
                },
            }
        }
        "plastic" | "roughplastic" => {
            let int_ior = number_ior(props, "int_ior", "polypropylene")?;
            let ext_ior = number_ior(props, "ext_ior", "air")?;
            let microfacet = if ty == "roughplastic" {
                iors_differ(props, &Ior::Value(int_ior), &Ior::Value(ext_ior))?;
                Some(microfacet(props, false, false)?)
            } else {
                None
            };
            let diffuse_reflectance = props.spectrum(
                "diffuse_reflectance",
                DEFAULT_DIFFUSE_REFLECTANCE,
                SpecUse::Reflectance,
            )?;
            let specular_reflectance = refl("specular_reflectance")?;
            let nonlinear = props.boolean("nonlinear", false)?;
            let mut reads = vec!["int_ior", "ext_ior"];
            if microfacet.is_some() {
                reads.extend(MICROFACET_READS);
            }
            reads.extend(["diffuse_reflectance", "specular_reflectance", "nonlinear"]);
            props.finish(&reads)?;
            Bsdf::Plastic {
                microfacet,
                int_ior,
                ext_ior,
                diffuse_reflectance,
                specular_reflectance,
                nonlinear,
            }
        }
        "blendbsdf" => {
            let inner: Vec<Bsdf> = props
                .objects("bsdf")
                .into_iter()
                .filter_map(|(o, _)| match o {
                    Object::Bsdf(b) => Some(b.clone()),
                    _ => None,
                })
                .collect();
            if !props.has("weight") {
                return Err(Diagnostic::at(
                    &props.span,
                    "bsdf \"blendbsdf\" needs a \"weight\" (a float or texture in [0, 1])",
                ));
            }
            let weight = props.float_or_texture("weight", 0.5)?;
            props.finish(&["weight", "two bsdfs"])?;
            if inner.len() != 2 {
                return Err(Diagnostic::at(
                    &props.span,
                    format!(
                        "bsdf \"blendbsdf\" needs exactly two nested bsdfs, found {}",
                        inner.len()
                    ),
                ));
            }
            let mut it = inner.into_iter();
            Bsdf::Blend {
                weight,
                first: Box::new(it.next().unwrap()),
                second: Box::new(it.next().unwrap()),
            }
        }
        _ => unreachable!(),
    };
    Ok(b)
}

fn emitter(props: &Props, ty: &str, search_paths: &[PathBuf]) -> Result<Emitter> {
    let span = props.span.clone();
    let e = match ty {
        "area" => {
            let radiance = props.spectrum_or_texture("radiance", 1.0, SpecUse::Emission)?;
            emitter_bitmap_only(&radiance, "the radiance of emitter \"area\"")?;
            props.finish(&["radiance"])?;
            Emitter::Area { radiance, span }
        }
        "point" => {
            let position = if props.has("position") {
                if let Some(p) = props.find("to_world") {
                    return Err(Diagnostic::at(
                        &p.span,
                        "emitter \"point\": give either position or to_world, not both",
                    ));
                }
                props.vector("position")?.unwrap()
            } else {
                let m = props
                    .transform("to_world")?
                    .map_or(DMat4::IDENTITY, |(m, _)| m);
                m.transform_point3(DVec3::ZERO)
            };
            let intensity = props.spectrum("intensity", 1.0, SpecUse::Emission)?;
            props.finish(&["position", "to_world", "intensity"])?;
            Emitter::Point {
                position,
                intensity,
                span,
            }
        }
        "constant" => {
            let radiance = props.spectrum("radiance", 1.0, SpecUse::Emission)?;
            props.finish(&["radiance"])?;
            Emitter::Constant { radiance, span }
        }
        "spot" => {
            let intensity = props.spectrum("intensity", 1.0, SpecUse::Emission)?;
            let to_world = props
                .transform("to_world")?
                .map_or(DMat4::IDENTITY, |(m, _)| m);
            let cutoff_span = props.find("cutoff_angle").map(|p| p.value_span.clone());
            let cutoff_angle = props.positive_float("cutoff_angle", 20.0, false)?;
            if cutoff_angle > 180.0 {
                return Err(Diagnostic::at(
                    cutoff_span.as_ref().unwrap_or(&span),
                    format!(
                        "cutoff_angle of emitter \"spot\" must be at most 180 degrees, found {cutoff_angle}"
                    ),
                ));
            }
            let beam_span = props.find("beam_width").map(|p| p.value_span.clone());
            let beam_width = props.positive_float("beam_width", cutoff_angle * 0.75, true)?;
            if beam_width > cutoff_angle {
                return Err(Diagnostic::at(
                    beam_span.as_ref().unwrap_or(&span),
                    format!(
                        "beam_width ({beam_width}) of emitter \"spot\" exceeds its cutoff_angle ({cutoff_angle})"
                    ),
                )
                .with_hint("the beam is the fully lit core of the cone: beam_width ≤ cutoff_angle (Mitsuba asserts this)"));
            }
            let texture = match props.find("texture") {
                None => None,
                Some(p) => match &p.value {
                    Value::Object(Object::Texture(t)) => {
                        p.used.set(true);
                        let d = SpectrumDesc::Texture(Box::new(t.clone()));
                        emitter_bitmap_only(&d, "the texture of emitter \"spot\"")?;
                        Some(Box::new(t.clone()))
                    }
                    _ => {
                        return Err(
                            props.wrong_type(p, "a <texture> (Mitsuba: it must vary spatially)")
                        );
                    }
                },
            };
            props.finish(&[
                "intensity",
                "cutoff_angle",
                "beam_width",
                "texture",
                "to_world",
            ])?;
            if DMat3::from_mat4(to_world).determinant() == 0.0 {
                return Err(Diagnostic::at(
                    &span,
                    "the to_world of emitter \"spot\" is singular",
                ));
            }
            Emitter::Spot {
                to_world,
                intensity,
                cutoff_angle,
                beam_width,
                texture,
                span,
            }
        }
        "directional" => {
            let direction = if props.has("direction") {
                if let Some(p) = props.find("to_world") {
                    return Err(Diagnostic::at(
                        &p.span,
                        "emitter \"directional\": give either direction or to_world, not both",
                    ));
                }
                let vspan = props
                    .find("direction")
                    .map(|p| p.value_span.clone())
                    .unwrap();
                let d = props.vector("direction")?.unwrap();
                d.try_normalize().ok_or_else(|| {
                    Diagnostic::at(&vspan, "the direction of emitter \"directional\" is zero")
                })?
            } else {
                let m = props
                    .transform("to_world")?
                    .map_or(DMat4::IDENTITY, |(m, _)| m);
                m.transform_vector3(DVec3::Z)
                    .try_normalize()
                    .ok_or_else(|| {
                        Diagnostic::at(
                            &span,
                            "the to_world of emitter \"directional\" maps +z to zero",
                        )
                    })?
            };
            let irradiance = props.spectrum("irradiance", 1.0, SpecUse::Emission)?;
            props.finish(&["irradiance", "direction", "to_world"])?;
            Emitter::Directional {
                direction,
                irradiance,
                span,
            }
        }
        "projector" => {
            if !props.has("irradiance") {
                return Err(Diagnostic::at(&span, "emitter \"projector\" needs an irradiance")
                    .with_hint("add e.g. <rgb name=\"irradiance\" value=\"1\"/> or a bitmap <texture name=\"irradiance\">"));
            }
            // Mitsuba reads the irradiance as a texture: an RGB is a reflectance-like colour
            // in [0, 1], a float a flat spectrum; D65·scale multiplies it. A bitmap gives its
            // texels times scale, and its resolution sets the aspect ratio.
            let irradiance = props.spectrum_or_texture("irradiance", 1.0, SpecUse::Reflectance)?;
            emitter_bitmap_only(&irradiance, "the irradiance of emitter \"projector\"")?;
            let (img_w, img_h) = match &irradiance {
                SpectrumDesc::Texture(t) => match &**t {
                    Texture::Bitmap { path, span, .. } => image_size(path, span)?,
                    _ => unreachable!("checked above"),
                },
                _ => (1, 1),
            };
            let scale = props.positive_float("scale", 1.0, true)?;
            let to_world = props
                .transform("to_world")?
                .map_or(DMat4::IDENTITY, |(m, _)| m);
            let fov_x = fov_x(props, img_w, img_h)?;
            props.finish(&[
                "irradiance",
                "scale",
                "to_world",
                "fov",
                "fov_axis",
                "focal_length",
            ])?;
            if DMat3::from_mat4(to_world).determinant() == 0.0 {
                return Err(Diagnostic::at(
                    &span,
                    "the to_world of emitter \"projector\" is singular",
                ));
            }
            Emitter::Projector {
                to_world,
                irradiance,
                scale,
                fov_x,
                span,
            }
        }
        "envmap" => {
            let Some((name, p)) = props.string("filename")? else {
                return Err(Diagnostic::at(&span, "emitter \"envmap\" needs a filename")
                    .with_hint("add <string name=\"filename\" value=\"sky.exr\"/>"));
            };
            let filename = resolve_file(name, &p.base_dir, search_paths).ok_or_else(|| {
                Diagnostic::at(
                    &p.value_span,
                    format!("environment map \"{name}\" not found"),
                )
                .with_hint(format!(
                    "looked in {}, the scene's folder and the <path> folders",
                    display_dir(&p.base_dir)
                ))
            })?;
            let scale = match props.float("scale")? {
                None => 1.0,
                Some((v, _)) if v >= 0.0 => v,
                Some((v, p)) => {
                    return Err(Diagnostic::at(
                        &p.value_span,
                        format!("scale of emitter \"envmap\" must be ≥ 0, found {v}"),
                    ));
                }
            };
            let to_world = props
                .transform("to_world")?
                .map_or(DMat4::IDENTITY, |(m, _)| m);
            // Mitsuba's default; spektral's sampling has no compensation term to turn on.
            props.boolean("mis_compensation", false)?;
            props.finish(&["filename", "scale", "to_world", "mis_compensation"])?;
            if DMat3::from_mat4(to_world).determinant() == 0.0 {
                return Err(Diagnostic::at(
                    &span,
                    "the to_world of emitter \"envmap\" is singular",
                ));
            }
            Emitter::Envmap {
                filename,
                scale,
                to_world,
                span,
            }
        }
        _ => unreachable!(),
    };
    Ok(e)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol
    }

    #[test]
    fn translate_then_rotate_z90() {
        // <translate x="1"/><rotate z="1" angle="90"/>: M = R · T.
        let m = rotate(DVec3::Z, 90.0) * translate(DVec3::X);
        let p = m.transform_point3(DVec3::ZERO);
        assert!(p.distance(DVec3::new(0.0, 1.0, 0.0)) < 1e-12, "{p}");
        let q = m.transform_point3(DVec3::X);
        assert!(q.distance(DVec3::new(0.0, 2.0, 0.0)) < 1e-12, "{q}");
    }

    #[test]
    fn rotate_axis_is_not_normalised() {
        // Mitsuba: rotate([0,0,2], 90) = [[0,-2,0],[2,0,0],[0,0,4]].
        let m = rotate(DVec3::new(0.0, 0.0, 2.0), 90.0);
        let c = m.to_cols_array_2d();
        assert!(
            close(c[1][0], -2.0, 1e-12) && close(c[0][1], 2.0, 1e-12) && close(c[2][2], 4.0, 1e-12)
        );
    }

    #[test]
    fn lookat_matches_mitsuba() {
        // Mitsuba 3.9, lookat origin (1,2,3) target 0 up y.
        let m = look_at(DVec3::new(1.0, 2.0, 3.0), DVec3::ZERO, Some(DVec3::Y)).unwrap();
        let want = [
            [-0.948683, -0.169031, -0.267261, 1.0],
            [0.0, 0.845154, -0.534522, 2.0],
            [0.316228, -0.507093, -0.801784, 3.0],
        ];
        for (r, row) in want.iter().enumerate() {
            for (c, &v) in row.iter().enumerate() {
                assert!(
                    close(m.row(r)[c], v, 1e-6),
                    "({r},{c}) {} vs {v}",
                    m.row(r)[c]
                );
            }
        }
        // Without up: origin (0,0,5) → 0 gives columns (0,1,0), (1,0,0), (0,0,-1).
        let m = look_at(DVec3::new(0.0, 0.0, 5.0), DVec3::ZERO, None).unwrap();
        assert!(m.x_axis.truncate().distance(DVec3::Y) < 1e-12);
        assert!(m.y_axis.truncate().distance(DVec3::X) < 1e-12);
    }

    #[test]
    fn fov_conversions_match_mitsuba() {
        // x_fov measured from Mitsuba 3.9 (mi.traverse(sensor)['x_fov']).
        let d50 = focal_length_to_diagonal_fov(50.0);
        assert!(close(
            fov_to_x(d50, FovAxis::Diagonal, 768, 576),
            38.18484115600586,
            1e-4
        ));
        assert!(close(
            fov_to_x(d50, FovAxis::Diagonal, 128, 128),
            34.022056579589844,
            1e-4
        ));
        assert!(close(
            fov_to_x(d50, FovAxis::Diagonal, 100, 200),
            21.902137756347656,
            1e-4
        ));
        let d35 = focal_length_to_diagonal_fov(35.0);
        assert!(close(
            fov_to_x(d35, FovAxis::Diagonal, 768, 576),
            52.62254333496094,
            1e-4
        ));
        let cases = [
            (FovAxis::X, 200, 100, 40.0),
            (FovAxis::X, 100, 200, 40.0),
            (FovAxis::Y, 200, 100, 72.10477447509766),
            (FovAxis::Y, 100, 200, 20.628210067749023),
            (FovAxis::Diagonal, 200, 100, 36.064788818359375),
            (FovAxis::Diagonal, 100, 200, 18.49018669128418),
            (FovAxis::Smaller, 200, 100, 72.10477447509766),
            (FovAxis::Smaller, 100, 200, 40.0),
            (FovAxis::Larger, 200, 100, 40.0),
            (FovAxis::Larger, 100, 200, 20.628210067749023),
        ];
        for (axis, w, h, want) in cases {
            let got = fov_to_x(40.0, axis, w, h);
            assert!(close(got, want, 1e-4), "{axis:?} {w}x{h}: {got} vs {want}");
        }
    }

    #[test]
    fn named_iors() {
        assert_eq!(named_ior("bk7"), Some(1.5046));
        assert_eq!(named_ior("air"), Some(1.000277));
        assert_eq!(named_ior("diamond"), Some(2.419));
        assert_eq!(NAMED_IORS.len(), 23);
        // Mitsuba 3.9 (scalar_spectral): traverse(dielectric{int_ior: name, ext_ior: vacuum})['eta'].
        let measured = [
            1.0,
            1.0000360012054443,
            1.0001319646835327,
            1.000277042388916,
            1.0004500150680542,
            1.3329999446868896,
            1.3600000143051147,
            1.3609999418258667,
            1.4609999656677246,
            1.4729000329971313,
            1.5010000467300415,
            1.5204499959945679,
            1.6610000133514404,
            1.309999942779541,
            1.4579999446868896,
            1.4700000286102295,
            1.4900000095367432,
            1.4900000095367432,
            1.5046000480651855,
            1.5440000295639038,
            1.5499999523162842,
            1.5750000476837158,
            2.4189999103546143,
        ];
        for ((name, v), m) in NAMED_IORS.iter().zip(measured) {
            assert!(close(*v, m, 1e-6), "{name}: {v} vs {m}");
        }
        assert_eq!(crate::spectral::metals::mitsuba_preset_names().len(), 71);
    }
}
