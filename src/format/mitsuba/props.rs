//! Typed access to a plugin's properties: the values a property element holds, the nested
//! objects, the record of which properties a plugin read (the first one it did not read is
//! an error, as Mitsuba's "unused property"), and the parsing of numbers in attributes.

use super::xml::{Attr, Node};
use crate::diag::{Diagnostic, Result, Span};
use crate::ir::{
    Bsdf, Emitter, Film, Filter, Integrator, Medium, Phase, Sampler, Sensor, Shape, SpectrumDesc,
    Texture, Volume,
};
use glam::{DMat3, DMat4, DVec3};
use std::cell::Cell;
use std::path::PathBuf;

/// What a property element holds.
#[derive(Clone, Debug)]
pub(crate) enum Value {
    Float(f64),
    Integer(i64),
    Boolean(bool),
    Str(String),
    Rgb([f64; 3]),
    /// `<spectrum value="v">`: constant over wavelength, taken as it is (no D65 for emitters).
    UniformSpectrum(f64),
    Spectrum(SpectrumDesc),
    /// A spectrum plugin (`d65`, `srgb`) whose curve differs where it is emitted light:
    /// the description for emitters and the one for everything else.
    SpectrumByUse {
        emission: SpectrumDesc,
        other: SpectrumDesc,
    },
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
            Value::UniformSpectrum(_) | Value::Spectrum(_) | Value::SpectrumByUse { .. } => {
                "<spectrum>".into()
            }
            Value::Vector(_) => "<point>/<vector>".into(),
            Value::Transform(_) => "<transform>".into(),
            Value::Object(o) => format!("a {} object", o.category()),
        }
    }
}

/// A lowered plugin instance.
#[derive(Clone, Debug)]
pub(crate) enum Object {
    Bsdf(Bsdf),
    Emitter(Emitter),
    Shape(Box<Shape>),
    /// A shape with a `<sensor>` child (an `irradiancemeter`, whose kind holds a copy of
    /// the shape): the shape belongs to the scene, the sensor is one of the scene's sensors.
    SensorShape(Box<Shape>, Box<Sensor>),
    /// A `shapegroup`: shapes that only appear through instances.
    ShapeGroup(Vec<Shape>),
    /// An `instance` of a shape group: the group's shapes, placed (flattened).
    Instances(Vec<Shape>),
    /// A `merge`: its shapes, and whether one came from an instance (a shapegroup may hold
    /// a merge, as in Mitsuba 3.9.1, but not one holding an instance).
    Merged(Vec<Shape>, bool),
    Film(Film),
    Sampler(Sampler),
    Filter(Filter),
    Sensor(Box<Sensor>),
    Integrator(Integrator),
    Texture(Texture),
    Medium(Medium),
    Phase(Phase),
    Volume(Volume),
}

impl Object {
    pub(crate) fn category(&self) -> &'static str {
        match self {
            Object::Bsdf(_) => "bsdf",
            Object::Emitter(_) => "emitter",
            Object::Shape(_)
            | Object::SensorShape(..)
            | Object::Instances(_)
            | Object::Merged(..) => "shape",
            Object::ShapeGroup(_) => "shapegroup",
            Object::Film(_) => "film",
            Object::Sampler(_) => "sampler",
            Object::Filter(_) => "rfilter",
            Object::Sensor(_) => "sensor",
            Object::Integrator(_) => "integrator",
            Object::Texture(_) => "texture",
            Object::Medium(_) => "medium",
            Object::Phase(_) => "phase",
            Object::Volume(_) => "volume",
        }
    }
}

/// How a spectrum property is used, which decides the checks applied to it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum SpecUse {
    /// A reflectance or transmittance: RGB must lie in [0, 1].
    Reflectance,
    /// An unbounded quantity (η, k).
    Unbounded,
    /// Emitted radiance or intensity: a float is grey D65, a `<spectrum>` is taken as it is.
    Emission,
}

pub(crate) struct Prop {
    pub(crate) name: String,
    /// Nested objects without a `name` get one (`_arg_N`), as in Mitsuba.
    pub(crate) anonymous: bool,
    pub(crate) value: Value,
    /// The property element.
    pub(crate) span: Span,
    /// The `value` attribute (or the element if there is none), where value errors point.
    pub(crate) value_span: Span,
    pub(crate) base_dir: PathBuf,
    pub(crate) used: Cell<bool>,
}

/// The properties of one plugin instance, with a record of which ones it read.
pub(crate) struct Props {
    /// e.g. `bsdf "diffuse"`.
    pub(crate) what: String,
    pub(crate) span: Span,
    pub(crate) list: Vec<Prop>,
}

/// Plugins Mitsuba does not have, whose unused properties say nothing about Mitsuba.
const SPEKTRAL_ONLY: &[&str] = &["bsdf \"fluorescent\""];

pub(crate) fn fmt_names(names: &[&str]) -> String {
    if names.is_empty() {
        "none".to_string()
    } else {
        names.join(", ")
    }
}

impl Props {
    pub(crate) fn find(&self, name: &str) -> Option<&Prop> {
        self.list.iter().find(|p| !p.anonymous && p.name == name)
    }

    pub(crate) fn has(&self, name: &str) -> bool {
        self.find(name).is_some()
    }

    pub(crate) fn take(&self, name: &str) -> Option<&Prop> {
        let p = self.find(name)?;
        p.used.set(true);
        Some(p)
    }

    pub(crate) fn wrong_type(&self, p: &Prop, expected: &str) -> Diagnostic {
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

    pub(crate) fn float(&self, name: &str) -> Result<Option<(f64, &Prop)>> {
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
    pub(crate) fn positive_float(&self, name: &str, default: f64, allow_zero: bool) -> Result<f64> {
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

    pub(crate) fn int(&self, name: &str) -> Result<Option<(i64, &Prop)>> {
        let Some(p) = self.take(name) else {
            return Ok(None);
        };
        match p.value {
            Value::Integer(v) => Ok(Some((v, p))),
            _ => Err(self.wrong_type(p, "<integer>")),
        }
    }

    /// An integer in `[min, max]`.
    pub(crate) fn int_in(&self, name: &str, default: i64, min: i64, max: i64) -> Result<i64> {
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
                    )
                    .with_hint(format!("give \"{name}\" a value from {min} to {max}")))
                } else {
                    Ok(v)
                }
            }
        }
    }

    /// An angle in degrees: a `<float>` or a uniform `<spectrum>` (Mitsuba takes a texture;
    /// spektral a constant).
    pub(crate) fn angle(&self, name: &str, default: f64) -> Result<f64> {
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

    pub(crate) fn boolean(&self, name: &str, default: bool) -> Result<bool> {
        let Some(p) = self.take(name) else {
            return Ok(default);
        };
        match p.value {
            Value::Boolean(v) => Ok(v),
            _ => Err(self.wrong_type(p, "<boolean>")),
        }
    }

    pub(crate) fn string(&self, name: &str) -> Result<Option<(&str, &Prop)>> {
        let Some(p) = self.take(name) else {
            return Ok(None);
        };
        match &p.value {
            Value::Str(v) => Ok(Some((v.as_str(), p))),
            _ => Err(self.wrong_type(p, "<string>")),
        }
    }

    pub(crate) fn vector(&self, name: &str) -> Result<Option<DVec3>> {
        let Some(p) = self.take(name) else {
            return Ok(None);
        };
        match p.value {
            Value::Vector(v) => Ok(Some(v)),
            _ => Err(self.wrong_type(p, "<point> or <vector>")),
        }
    }

    pub(crate) fn transform(&self, name: &str) -> Result<Option<(DMat4, &Prop)>> {
        let Some(p) = self.take(name) else {
            return Ok(None);
        };
        match p.value {
            Value::Transform(m) => Ok(Some((m, p))),
            _ => Err(self.wrong_type(p, "<transform>")),
        }
    }

    /// A float property that may also be a `<texture>` (Mitsuba's `eval_1` readings).
    pub(crate) fn float_or_texture(&self, name: &str, default: f64) -> Result<SpectrumDesc> {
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
    pub(crate) fn uv_transform(&self) -> Result<DMat3> {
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
    pub(crate) fn nested_texture(&self, preferred: &str) -> Result<Option<Texture>> {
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
    pub(crate) fn objects(&self, category: &str) -> Vec<(&Object, &Prop)> {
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
    pub(crate) fn single_object(&self, category: &str) -> Result<Option<(&Object, &Prop)>> {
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
    pub(crate) fn finish(&self, reads: &[&str]) -> Result<()> {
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
            } else if SPEKTRAL_ONLY.contains(&self.what.as_str()) {
                format!("unused property \"{}\" in {}", p.name, self.what)
            } else {
                // Every name Mitsuba 3.9.1 reads on a plugin is read here (checked plugin by
                // plugin against its loader), so what is left Mitsuba rejects as well.
                format!(
                    "unused property \"{}\" in {} (Mitsuba 3.9.1 does not read it either)",
                    p.name, self.what
                )
            };
            let hint = format!("{} reads: {}", self.what, fmt_names(reads));
            return Err(Diagnostic::at(&p.span, msg).with_hint(hint));
        }
        Ok(())
    }
}

// ---------------------------------------------------------------------------------------------
// Parsing attribute text.

pub(crate) fn parse_number(text: &str, attr: &Attr) -> Result<f64> {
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

pub(crate) fn split_list(text: &str) -> Vec<&str> {
    text.split(|c: char| c == ',' || c.is_whitespace())
        .filter(|t| !t.is_empty())
        .collect()
}

pub(crate) fn parse_numbers(attr: &Attr) -> Result<Vec<f64>> {
    split_list(&attr.value)
        .into_iter()
        .map(|t| parse_number(t, attr))
        .collect()
}

pub(crate) fn attr_number(node: &Node, name: &str) -> Result<Option<f64>> {
    node.attr(name)
        .map(|a| parse_number(&a.value, a))
        .transpose()
}

pub(crate) fn required<'a>(node: &'a Node, name: &str) -> Result<&'a Attr> {
    node.attr(name).ok_or_else(|| {
        Diagnostic::at(
            &node.span,
            format!("<{}> needs a \"{name}\" attribute", node.tag),
        )
    })
}

/// Three numbers from `value="x, y, z"` (`value` may also be one number if `allow_single`)
/// or from `x`, `y`, `z` attributes with `default` for the missing ones (`None`: required).
pub(crate) fn parse_xyz(node: &Node, default: Option<f64>, allow_single: bool) -> Result<DVec3> {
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

pub(crate) fn parse_vec_attr(attr: &Attr) -> Result<DVec3> {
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
