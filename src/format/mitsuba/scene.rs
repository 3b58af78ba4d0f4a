//! The scene walk: the located node tree → `ir::Scene`.
//!
//! Each plugin is lowered bottom-up, as Mitsuba instantiates them: the children of an element
//! become its properties (named values and nested objects), the plugin reads the ones it
//! knows (with Mitsuba's defaults), and the first property it did not read is an error.
//! This module owns what is not a plugin: objects with an `id` and `<ref>`s to them,
//! property elements, and the dispatch of a plugin element to its category's table.

use super::props::{Object, Prop, Props, Value, parse_number, parse_xyz, required};
use super::xml::{Attr, Document, Node, check_attrs};
use super::{
    alias, bsdf, emitter, film, integrator, medium, phase, rfilter, sampler, sensor, shape,
    spectrum, texture, transform, volume,
};
use crate::diag::{Diagnostic, Result, Span};
use crate::ir::{Emitter, Integrator, Scene, Sensor};
use std::cell::Cell;
use std::collections::HashMap;
use std::path::PathBuf;

/// What a plugin's reader gets beside its properties: its element (where errors about the
/// whole plugin point) and the folders files are looked up in.
pub(crate) struct Site<'a> {
    pub(crate) node: &'a Node,
    pub(crate) search_paths: &'a [PathBuf],
}

/// A category's reader of one plugin type.
pub(crate) type Reader<T> = fn(&Props, &Site) -> Result<T>;

/// The plugin elements, in the order hints list them.
const CATEGORIES: &[&str] = &[
    "integrator",
    "sensor",
    "film",
    "sampler",
    "rfilter",
    "shape",
    "bsdf",
    "emitter",
    "texture",
    "medium",
    "phase",
    "volume",
];

/// The types spektral supports for a plugin element, from its category's table.
fn plugin_types(tag: &str) -> Vec<&'static str> {
    fn names<T>(table: &[(&'static str, T)]) -> Vec<&'static str> {
        table.iter().map(|(n, _)| *n).collect()
    }
    match tag {
        "integrator" => names(integrator::PLUGINS),
        "sensor" => names(sensor::PLUGINS),
        "film" => names(film::PLUGINS),
        "sampler" => names(sampler::PLUGINS),
        "rfilter" => names(rfilter::PLUGINS),
        "shape" => names(shape::PLUGINS),
        "bsdf" => names(bsdf::PLUGINS),
        "emitter" => names(emitter::PLUGINS),
        "texture" => names(texture::PLUGINS),
        "medium" => names(medium::PLUGINS),
        "phase" => names(phase::PLUGINS),
        "volume" => names(volume::PLUGINS),
        _ => Vec::new(),
    }
}

/// Every plugin element and the types spektral supports for it, for documentation checks
/// (README).
pub fn supported_plugins() -> Vec<(&'static str, Vec<&'static str>)> {
    CATEGORIES.iter().map(|&c| (c, plugin_types(c))).collect()
}

/// The reader of `ty` in a category's table (the type was checked against it).
fn reader<T: Copy>(table: &[(&str, T)], ty: &str) -> T {
    table
        .iter()
        .find(|(n, _)| *n == ty)
        .map(|(_, f)| *f)
        .expect("the type was checked against the table")
}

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

/// The most plugin objects a scene may expand to, counting every copy that a `<ref>` or a
/// one-BSDF `twosided` makes (each copies the whole tree it names): chains of such copies
/// grow exponentially, and this stops them long before memory runs out.
pub const MAX_EXPANDED_OBJECTS: u64 = 1 << 20;

/// The most objects one object may expand to (its whole tree, every copy counted): no real
/// BSDF or shape tree comes near, and an exponential chain stops here in a fraction of a
/// second, before it has cloned much.
pub const MAX_OBJECT_WEIGHT: u64 = 1 << 16;

pub struct Lowerer<'d> {
    doc: &'d Document,
    /// Every plugin element with an `id` in the document (includes expanded), found before
    /// lowering: a `<ref>` may name an object defined later, as in Mitsuba.
    defs: HashMap<String, &'d Node>,
    /// `<alias>` ids and the id each stands for.
    aliases: HashMap<String, String>,
    /// Objects lowered so far by id: the object, where it is defined, and how many objects
    /// it expands to (its weight, what each copy of it costs).
    ids: HashMap<String, (Object, Span, u64)>,
    /// Ids whose objects are being lowered, outermost first (a `<ref>` to one of them is
    /// circular).
    resolving: Vec<String>,
    /// Objects expanded so far, every copy counted.
    expanded: u64,
}

pub fn lower(doc: &Document) -> Result<Scene> {
    let mut defs = HashMap::new();
    let mut aliases = HashMap::new();
    collect_defs(&doc.root, &mut defs, &mut aliases)?;
    let mut l = Lowerer {
        doc,
        defs,
        aliases,
        ids: HashMap::new(),
        resolving: Vec::new(),
        expanded: 0,
    };
    l.scene(&doc.root)
}

/// Finds every plugin element with an id below `node`, and the aliases, in document order;
/// a second definition of an id is an error (Mitsuba: "duplicate ID").
fn collect_defs<'d>(
    node: &'d Node,
    defs: &mut HashMap<String, &'d Node>,
    aliases: &mut HashMap<String, String>,
) -> Result<()> {
    for child in &node.children {
        if child.tag == "alias" {
            alias::record(child, defs, aliases)?;
        } else if CATEGORIES.contains(&child.tag.as_str()) || is_spectrum_plugin(child) {
            if let Some(id) = child.attr("id") {
                if aliases.contains_key(&id.value) {
                    return Err(
                        Diagnostic::at(&id.span, format!("duplicate id \"{}\"", id.value))
                            .with_hint("an <alias> before it gave this id already"),
                    );
                }
                if let Some(first) = defs.get(&id.value) {
                    return Err(
                        Diagnostic::at(&id.span, format!("duplicate id \"{}\"", id.value))
                            .with_hint(format!("it was first defined at {}", first.span)),
                    );
                }
                defs.insert(id.value.clone(), child);
            }
        }
        collect_defs(child, defs, aliases)?;
    }
    Ok(())
}

/// A `<spectrum type="...">` plugin element: Mitsuba 3.9.1 lets it carry an `id` and be
/// named by a `<ref>` (a `<spectrum value=...>`, `<rgb>` or `<float>` takes no id there).
fn is_spectrum_plugin(node: &Node) -> bool {
    node.tag == "spectrum" && node.attr("type").is_some()
}

/// Adds a scene-level emitter; a scene takes one environment emitter.
fn add_emitter(emitters: &mut Vec<Emitter>, e: Emitter) -> Result<()> {
    if e.is_environment() {
        if let Some(first) = emitters.iter().find(|x: &&Emitter| x.is_environment()) {
            let first = first.span();
            return Err(Diagnostic::at(
                e.span(),
                "a scene takes one environment emitter (constant or envmap), found a second one",
            )
            .with_hint(format!(
                "the first is at {first} (Mitsuba rejects this too)"
            )));
        }
    }
    emitters.push(e);
    Ok(())
}

/// Plugins of Mitsuba 3.9.1 that spektral does not read yet, by element and name, with
/// what stands in the way (an unknown name that Mitsuba has gets this, not "unknown").
const NOT_YET: &[(&str, &str, &str)] = &[
    (
        "bsdf",
        "measured",
        "RGL's tabulated .bsdf files (warped tensor data) are not read",
    ),
    (
        "bsdf",
        "measured_polarized",
        "pBRDF tensor files are not read",
    ),
    (
        "phase",
        "sggx",
        "SGGX microflake phase functions (and the six-channel volumes they read) are not implemented",
    ),
    (
        "shape",
        "ellipsoidsmesh",
        "Mitsuba draws each ellipsoid as a tessellated shell, which spektral does not reproduce; `ellipsoids` reads the same table as exact ellipsoids",
    ),
    (
        "emitter",
        "sunsky",
        "its sky radiance comes from Hosek and Wilkie's fitted coefficient datasets and Mitsuba's sun tables, which spektral does not ship",
    ),
    (
        "shape",
        "blender",
        "it reads its mesh from the memory of a running Blender (addresses the Blender add-on hands over), which a scene file cannot carry; export the mesh as PLY or OBJ",
    ),
    (
        "emitter",
        "timed_sunsky",
        "its sky radiance comes from Hosek and Wilkie's fitted coefficient datasets and Mitsuba's sun tables, which spektral does not ship",
    ),
];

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
                    if self.spectrum_ref(child)?.is_some() {
                        continue; // a spectrum is no part of the scene by itself
                    }
                    let (o, _) = self.lookup_ref(child, MAX_OBJECT_WEIGHT)?;
                    (o, child.span.clone())
                }
                tag if CATEGORIES.contains(&tag) => {
                    let has_id = child.attr("id").is_some();
                    let (o, _) = self.object(child)?;
                    if has_id
                        && !matches!(
                            o,
                            Object::Shape(_)
                                | Object::SensorShape(..)
                                | Object::Instances(_)
                                | Object::Merged(..)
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
                // An alias only names an object (collected with the ids).
                "alias" => continue,
                // A spectrum plugin standing alone (`<spectrum type="d65"/>`): Mitsuba makes
                // the object and leaves it unused; it is read for its errors and dropped.
                "spectrum" if child.attr("type").is_some() => {
                    check_attrs(child, &["type", "id", "name"])?;
                    self.spectrum_object(child)?;
                    continue;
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
                    sensor::check_placed(&s)?;
                    // Mitsuba renders the first sensor unless told otherwise.
                    if sensor.is_none() {
                        sensor = Some(*s);
                    }
                }
                Object::SensorShape(mut shape, s) => {
                    // Sensors count in file order, a shape's among them.
                    if sensor.is_none() {
                        sensor = Some(*s);
                    }
                    if matches!(&shape.emitter, Some(e) if !matches!(e, Emitter::Area { .. })) {
                        add_emitter(&mut emitters, shape.emitter.take().unwrap())?;
                    }
                    shapes.push(*shape)
                }
                Object::Shape(mut s) => {
                    // A non-area emitter inside a shape lights the scene on its own (Mitsuba).
                    if matches!(&s.emitter, Some(e) if !matches!(e, Emitter::Area { .. })) {
                        add_emitter(&mut emitters, s.emitter.take().unwrap())?;
                    }
                    shapes.push(*s)
                }
                Object::Instances(v) | Object::Merged(v, _) => shapes.extend(v),
                Object::Emitter(e) => {
                    if let Emitter::Area { span, .. } = &e {
                        return Err(Diagnostic::at(
                            span,
                            "an area emitter must be a child of a <shape>",
                        )
                        .with_hint("put <emitter type=\"area\"> inside the shape that emits"));
                    }
                    add_emitter(&mut emitters, e)?;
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
            None => sensor::default_sensor(root.span.clone()),
        };
        if matches!(integrator.traced(), Some(Integrator::ParticleTracer { .. })) {
            let directional = shapes.iter().find_map(|s| match &s.emitter {
                Some(Emitter::Area {
                    directional: true,
                    span,
                    ..
                }) => Some(span),
                _ => None,
            });
            if let Some(span) = directional {
                return Err(Diagnostic::at(
                    span,
                    "emitter \"directionalarea\" with the ptracer integrator is not supported in spektral",
                )
                .with_hint("Mitsuba's particle tracer alone renders its light (along the normal), and spektral traces ptracer's image from the camera, which receives none of it; use path to get Mitsuba's path-traced image (without that light)"));
            }
        }
        Ok(Scene {
            integrator,
            sensor,
            shapes,
            emitters,
        })
    }

    /// The object a `<ref id>` names, defined before or after it, and its weight. The copy
    /// is counted against [`MAX_EXPANDED_OBJECTS`] before it is made.
    /// `room` is how much more the object holding the reference may grow.
    fn lookup_ref(&mut self, node: &Node, room: u64) -> Result<(Object, u64)> {
        let id = required(node, "id")?;
        let key = self.aliases.get(&id.value).unwrap_or(&id.value).clone();
        if let Some(k) = self.resolving.iter().position(|r| *r == key) {
            let chain: Vec<&str> = self.resolving[k..]
                .iter()
                .map(String::as_str)
                .chain(std::iter::once(key.as_str()))
                .collect();
            return Err(Diagnostic::at(
                &id.span,
                format!("circular reference: {}", chain.join(" → ")),
            )
            .with_hint("an object cannot contain a reference to itself, directly or through others (Mitsuba refuses this too)"));
        }
        if let Some((_, _, w)) = self.ids.get(&key) {
            if *w > room {
                return Err(too_heavy(&id.span));
            }
            self.charge(*w, &id.span)?;
            let (o, _, w) = &self.ids[&key];
            return Ok((o.clone(), *w));
        }
        match self.defs.get(key.as_str()).copied() {
            Some(def) => {
                let (o, w) = self.object(def)?;
                if w > room {
                    return Err(too_heavy(&id.span));
                }
                Ok((o, w))
            }
            None => {
                let mut known: Vec<&str> = self
                    .defs
                    .keys()
                    .chain(self.aliases.keys())
                    .map(String::as_str)
                    .collect();
                known.sort();
                let hint = if known.is_empty() {
                    "the scene defines no object with an id".to_string()
                } else {
                    format!("ids defined in the scene: {}", known.join(", "))
                };
                Err(Diagnostic::at(
                    &id.span,
                    format!("<ref>: no object with id \"{}\"", id.value),
                )
                .with_hint(hint))
            }
        }
    }

    /// Counts `weight` more expanded objects (checked before the copy is made); an error at
    /// `span` past the budget.
    fn charge(&mut self, weight: u64, span: &Span) -> Result<()> {
        self.expanded = self.expanded.saturating_add(weight);
        if self.expanded > MAX_EXPANDED_OBJECTS {
            return Err(Diagnostic::at(
                span,
                format!(
                    "the scene expands to more than {MAX_EXPANDED_OBJECTS} objects here, counting every copy that a <ref> or a one-BSDF twosided makes"
                ),
            )
            .with_hint("objects that each use the one before several times grow exponentially; use each object fewer times"));
        }
        Ok(())
    }

    /// Lowers a plugin element (`<bsdf type=...>` etc.) and records its id; returns the
    /// object and its weight. An element already lowered (through a `<ref>` before its
    /// definition) is not lowered twice: its object is copied.
    fn object(&mut self, node: &Node) -> Result<(Object, u64)> {
        let id = node.attr("id").map(|a| a.value.clone());
        if let Some(id) = &id {
            if let Some((o, span, w)) = self.ids.get(id) {
                if *span == node.span {
                    let (o, w) = (o.clone(), *w);
                    self.charge(w, &node.span)?;
                    return Ok((o, w));
                }
            }
            self.resolving.push(id.clone());
        }
        let lowered = self.lower_object(node);
        if id.is_some() {
            self.resolving.pop();
        }
        let (obj, weight) = lowered?;
        if let Some(id) = id {
            self.ids
                .insert(id, (obj.clone(), node.span.clone(), weight));
        }
        Ok((obj, weight))
    }

    fn lower_object(&mut self, node: &Node) -> Result<(Object, u64)> {
        let tag = node.tag.as_str();
        let supported = plugin_types(tag);
        check_attrs(node, &["type", "id", "name"])?;
        let ty = required(node, "type")?;
        if !supported.contains(&ty.value.as_str()) {
            let hint = if supported.is_empty() {
                format!("spektral supports no {tag} plugins yet")
            } else {
                format!("supported {tag} types: {}", supported.join(", "))
            };
            let message = match NOT_YET
                .iter()
                .find(|(t, name, _)| *t == tag && *name == ty.value)
            {
                Some((_, name, why)) => format!(
                    "Mitsuba 3.9.1's {tag} \"{name}\" is not supported by spektral yet: {why}"
                ),
                None => format!("unknown {tag} type \"{}\"", ty.value),
            };
            return Err(Diagnostic::at(&ty.span, message).with_hint(hint));
        }
        let (props, weights) = self.props(node, format!("{tag} \"{}\"", ty.value))?;
        self.charge(1, &node.span)?;
        let mut weight =
            1u64.saturating_add(weights.iter().fold(0u64, |a, &w| a.saturating_add(w)));
        if tag == "bsdf" && ty.value == "twosided" && weights.len() == 1 {
            // One nested BSDF becomes both sides: a copy.
            weight = weight.saturating_add(weights[0]);
            if weight > MAX_OBJECT_WEIGHT {
                return Err(too_heavy(&node.span));
            }
            self.charge(weights[0], &node.span)?;
        }
        let site = Site {
            node,
            search_paths: &self.doc.search_paths,
        };
        let ty = ty.value.as_str();
        let obj = match tag {
            "integrator" => Object::Integrator(reader(integrator::PLUGINS, ty)(&props, &site)?),
            "sensor" => Object::Sensor(Box::new(reader(sensor::PLUGINS, ty)(&props, &site)?)),
            "film" => Object::Film(reader(film::PLUGINS, ty)(&props, &site)?),
            "sampler" => Object::Sampler(reader(sampler::PLUGINS, ty)(&props, &site)?),
            "rfilter" => Object::Filter(reader(rfilter::PLUGINS, ty)(&props, &site)?),
            "shape" => reader(shape::PLUGINS, ty)(&props, &site)?,
            "bsdf" => Object::Bsdf(reader(bsdf::PLUGINS, ty)(&props)?),
            "emitter" => Object::Emitter(reader(emitter::PLUGINS, ty)(&props, &site)?),
            "texture" => Object::Texture(reader(texture::PLUGINS, ty)(&props, &site)?),
            "medium" => Object::Medium(reader(medium::PLUGINS, ty)(&props, &site)?),
            "phase" => Object::Phase(reader(phase::PLUGINS, ty)(&props, &site)?),
            "volume" => Object::Volume(reader(volume::PLUGINS, ty)(&props, &site)?),
            _ => unreachable!("every plugin tag is handled"),
        };
        Ok((obj, weight))
    }

    /// Collects a plugin element's children as properties, with the weight of each nested
    /// object (in order).
    fn props(&mut self, node: &Node, what: String) -> Result<(Props, Vec<u64>)> {
        let mut list: Vec<Prop> = Vec::new();
        let mut weights = Vec::new();
        let room = |weights: &Vec<u64>| {
            MAX_OBJECT_WEIGHT
                .saturating_sub(1 + weights.iter().fold(0u64, |a, &w| a.saturating_add(w)))
        };
        for child in &node.children {
            let tag = child.tag.as_str();
            if tag == "alias" {
                continue;
            }
            let (name, anonymous, value, value_span) = if tag == "ref" {
                check_attrs(child, &["id", "name"])?;
                let name = child.attr_value("name").map(str::to_string);
                let value = match self.spectrum_ref(child)? {
                    Some(v) => v,
                    None => {
                        let (o, w) = self.lookup_ref(child, room(&weights))?;
                        weights.push(w);
                        Value::Object(o)
                    }
                };
                (
                    name.clone().unwrap_or_default(),
                    name.is_none(),
                    value,
                    child.span.clone(),
                )
            } else if CATEGORIES.contains(&tag) {
                let name = child.attr_value("name").map(str::to_string);
                let (o, w) = self.object(child)?;
                if w > room(&weights) {
                    return Err(too_heavy(&child.span));
                }
                weights.push(w);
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
            // Mitsuba 3.9.1 counts the unnamed objects only (`_arg_0` after any number of
            // named properties; measured on `aov`).
            let name = if anonymous {
                format!("_arg_{}", list.iter().filter(|p| p.anonymous).count())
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
        Ok((
            Props {
                what,
                span: node.span.clone(),
                list,
            },
            weights,
        ))
    }

    /// `<spectrum type="..." name="...">` with nested properties (see `spectrum::plugin`).
    fn spectrum_plugin(&mut self, node: &Node) -> Result<Value> {
        check_attrs(node, &["type", "name", "id"])?;
        self.spectrum_object(node)
    }

    /// The value of a `<ref>` naming a spectrum plugin (`<spectrum type=... id=...>`,
    /// anywhere in the scene), or `None` when it names something else.
    fn spectrum_ref(&mut self, node: &Node) -> Result<Option<Value>> {
        let id = required(node, "id")?;
        let key = self.aliases.get(&id.value).unwrap_or(&id.value).clone();
        let Some(def) = self
            .defs
            .get(key.as_str())
            .copied()
            .filter(|d| is_spectrum_plugin(d))
        else {
            return Ok(None);
        };
        if self.resolving.contains(&key) {
            return Err(Diagnostic::at(
                &id.span,
                format!("circular reference: spectrum \"{key}\" refers to itself"),
            ));
        }
        self.charge(1, &id.span)?;
        self.resolving.push(key);
        let v = self.spectrum_object(def);
        self.resolving.pop();
        v.map(Some)
    }

    /// A `<spectrum type="...">` element's value (its attributes checked by the caller).
    fn spectrum_object(&mut self, node: &Node) -> Result<Value> {
        let ty = required(node, "type")?;
        let (props, _) = self.props(node, format!("spectrum \"{}\"", ty.value))?;
        spectrum::plugin(ty, &props, node)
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
            "rgb" => spectrum::rgb_value(node)?,
            "spectrum" => spectrum::spectrum_value(node, &self.doc.search_paths)?,
            "point" | "vector" => {
                check_attrs(node, &["name", "value", "x", "y", "z"])?;
                (
                    Value::Vector(parse_xyz(node, None, false)?),
                    node.span.clone(),
                )
            }
            "transform" => {
                check_attrs(node, &["name"])?;
                (
                    Value::Transform(transform::transform(node)?),
                    node.span.clone(),
                )
            }
            _ => unreachable!(),
        })
    }
}

fn too_heavy(span: &Span) -> Diagnostic {
    Diagnostic::at(
        span,
        format!(
            "an object here expands to more than {MAX_OBJECT_WEIGHT} objects, counting every copy that a <ref> or a one-BSDF twosided makes"
        ),
    )
    .with_hint("objects that each use the one before several times grow exponentially; use each object fewer times")
}

pub(crate) fn missing_file(f: &Attr, what: &str) -> Diagnostic {
    Diagnostic::at(&f.span, format!("{what} \"{}\" not found", f.value)).with_hint(
        "looked in the scene's <path> folders, the scene's folder and the current folder",
    )
}

fn unknown_tag(node: &Node, tag: &str, top_level: bool) -> Diagnostic {
    let plugins = CATEGORIES;
    let hint = if top_level {
        format!(
            "a scene holds {}, ref, alias, include, default and path elements",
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
