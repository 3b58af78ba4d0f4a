//! Shape plugins: `sphere`, `rectangle`, `cube`, `disk`, the mesh files (`obj`, `ply`,
//! `serialized`; paths only, read at bind time), `cylinder`, `sdfgrid`, the curves
//! (`linearcurve`, `bsplinecurve`; their files read at bind time) and instancing
//! (`shapegroup`, `instance`, flattened here).

use super::props::{Object, Props};
use super::scene::{Reader, Site};
use super::transform::{coordinate_system_first, scale, translate};
use super::write::{Writer, esc, path_text};
use super::xml::{Node, resolve_file};
use crate::diag::{Diagnostic, Result, Span};
use crate::ir::{Bsdf, Emitter, SensorKind, Shape, ShapeKind, SpectrumDesc};
use glam::{DMat3, DMat4, DVec3, DVec4};
use std::fmt::Write as _;
use std::path::PathBuf;

/// The shape types spektral reads, by XML name.
pub(crate) const PLUGINS: &[(&str, Reader<Object>)] = &[
    ("sphere", |p, s| shape_object(p, s, "sphere")),
    ("rectangle", |p, s| shape_object(p, s, "rectangle")),
    ("cube", |p, s| shape_object(p, s, "cube")),
    ("disk", |p, s| shape_object(p, s, "disk")),
    ("obj", |p, s| shape_object(p, s, "obj")),
    ("ply", |p, s| shape_object(p, s, "ply")),
    ("serialized", |p, s| shape_object(p, s, "serialized")),
    ("cylinder", |p, s| shape_object(p, s, "cylinder")),
    ("sdfgrid", |p, s| shape_object(p, s, "sdfgrid")),
    ("linearcurve", |p, s| shape_object(p, s, "linearcurve")),
    ("bsplinecurve", |p, s| shape_object(p, s, "bsplinecurve")),
    ("ellipsoids", |p, s| shape_object(p, s, "ellipsoids")),
    ("shapegroup", |p, _| Ok(Object::ShapeGroup(shapegroup(p)?))),
    ("instance", |p, s| {
        Ok(Object::Instances(instance(p, s.node)?))
    }),
    ("merge", |p, _| merge(p)),
];

fn shape_object(props: &Props, site: &Site, ty: &str) -> Result<Object> {
    // Mitsuba 3.9.1: a shape holds at most one sensor; an irradiance meter measures on it.
    let sensor = match props.single_object("sensor")? {
        Some((Object::Sensor(s), _)) => Some(s.clone()),
        _ => None,
    };
    let shape = shape(props, site.node, ty, site.search_paths)?;
    Ok(match sensor {
        None => Object::Shape(Box::new(shape)),
        Some(mut sensor) => {
            if let SensorKind::IrradianceMeter { shape: on } = &mut sensor.kind {
                **on = Shape {
                    // The meter needs the surface only.
                    bsdf: None,
                    emitter: None,
                    ..shape.clone()
                };
            }
            Object::SensorShape(Box::new(shape), sensor)
        }
    })
}

fn shape(props: &Props, node: &Node, ty: &str, search_paths: &[PathBuf]) -> Result<Shape> {
    let mut to_world = DMat4::IDENTITY;
    let mut to_world_span = props.span.clone();
    if let Some((m, p)) = props.transform("to_world")? {
        to_world = m;
        to_world_span = p.span.clone();
    }
    let flip_normals = props.boolean("flip_normals", false)?;
    silhouette_sampling_weight(props)?;
    let bsdf = match props.single_object("bsdf")? {
        Some((Object::Bsdf(b), _)) => Some(b.clone()),
        _ => None,
    };
    // Mitsuba 3.9.1 takes any emitter inside a shape. Only an area emitter is attached to
    // it; any other (a spot, a point, ...) keeps its own to_world and lights the scene as if
    // it stood at the top level (the scene moves it there), but the shape still counts as
    // emitting: its default BSDF is black.
    let emitter = match props.single_object("emitter")? {
        Some((Object::Emitter(e), _)) => Some(e.clone()),
        _ => None,
    };
    let bsdf = match (&bsdf, &emitter) {
        (None, Some(e)) if !matches!(e, Emitter::Area { .. }) => Some(Bsdf::Diffuse {
            reflectance: SpectrumDesc::Uniform(0.0),
        }),
        _ => bsdf,
    };
    let media = super::medium::shape_media(props)?;
    let mut reads = vec![
        "to_world",
        "flip_normals",
        "silhouette_sampling_weight",
        "a bsdf",
        "an emitter",
        "a sensor",
        "interior",
        "exterior",
    ];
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
        "rectangle" | "cube" => {
            // Mitsuba reads face_normals on both; their faces are flat either way.
            reads.push("face_normals");
            props.boolean("face_normals", false)?;
            if ty == "rectangle" {
                ShapeKind::Rectangle
            } else {
                ShapeKind::Cube
            }
        }
        "disk" => ShapeKind::Disk,
        "obj" | "ply" | "serialized" => {
            reads.extend(["filename", "face_normals"]);
            let face_normals = props.boolean("face_normals", false)?;
            let Some((name, p)) = props.string("filename")? else {
                let ext = if ty == "serialized" { "serialized" } else { ty };
                return Err(
                    Diagnostic::at(&node.span, format!("shape \"{ty}\" needs a filename"))
                        .with_hint(format!(
                            "add <string name=\"filename\" value=\"mesh.{ext}\"/>"
                        )),
                );
            };
            let path = resolve_file(name, &p.base_dir, search_paths).ok_or_else(|| {
                Diagnostic::at(&p.value_span, format!("mesh file \"{name}\" not found"))
                    .with_hint(super::xml::looked_in(name, &p.base_dir, search_paths))
            })?;
            match ty {
                "obj" => {
                    reads.push("flip_tex_coords");
                    let flip_tex_coords = props.boolean("flip_tex_coords", true)?;
                    ShapeKind::Obj {
                        path,
                        face_normals,
                        flip_tex_coords,
                        mirrored_by_instance: false,
                    }
                }
                "ply" => {
                    reads.push("flip_tex_coords");
                    ShapeKind::Ply {
                        path,
                        face_normals,
                        flip_tex_coords: props.boolean("flip_tex_coords", false)?,
                        mirrored_by_instance: false,
                    }
                }
                _ => {
                    reads.push("shape_index");
                    let shape_index = props.int_in("shape_index", 0, 0, u32::MAX as i64)? as u32;
                    ShapeKind::Serialized {
                        path,
                        shape_index,
                        face_normals,
                        mirrored_by_instance: false,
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
            let path = resolve_file(name, &p.base_dir, search_paths).ok_or_else(|| {
                Diagnostic::at(&p.value_span, format!("SDF grid file \"{name}\" not found"))
                    .with_hint(super::xml::looked_in(name, &p.base_dir, search_paths))
            })?;
            ShapeKind::SdfGrid { path, smooth }
        }
        "linearcurve" | "bsplinecurve" => {
            // Mitsuba's curves read only filename and to_world (and the shape's children):
            // flip_normals is an unreferenced property there.
            if let Some(p) = props.find("flip_normals") {
                return Err(
                    Diagnostic::at(&p.span, format!("Mitsuba's {ty} has no flip_normals"))
                        .with_hint(
                            "a curve is shaded from outside only (its backfaces are culled)",
                        ),
                );
            }
            // Mitsuba 3.9.1 loads an area emitter on a curve but fails when it renders
            // (Shape::sample_position is not implemented for curves); another emitter
            // nested here lights the scene on its own, as for every shape.
            if let Some((Object::Emitter(Emitter::Area { .. }), p)) =
                props.single_object("emitter")?
            {
                return Err(Diagnostic::at(
                    &p.span,
                    format!("a {ty} cannot carry an area emitter (Mitsuba 3.9.1 cannot sample points on curves and fails when it renders one)"),
                )
                .with_hint("light the curves with another emitter"));
            }
            reads.push("filename");
            let Some((name, p)) = props.string("filename")? else {
                return Err(Diagnostic::at(&node.span, format!("shape \"{ty}\" needs a filename"))
                    .with_hint("add <string name=\"filename\" value=\"curves.txt\"/> (one control point \"x y z radius\" per line)"));
            };
            let path = resolve_file(name, &p.base_dir, search_paths).ok_or_else(|| {
                Diagnostic::at(&p.value_span, format!("curve file \"{name}\" not found"))
                    .with_hint(super::xml::looked_in(name, &p.base_dir, search_paths))
            })?;
            // The shape's to_world moves the points only; no singular check (Mitsuba
            // flattens the points and keeps the tubes round).
            let points_to_world = std::mem::replace(&mut to_world, DMat4::IDENTITY);
            ShapeKind::Curve {
                path,
                bspline: ty == "bsplinecurve",
                points_to_world,
            }
        }
        "ellipsoids" => {
            // Mitsuba 3.9.1's ellipsoids read filename (the tensors data, centers, scales
            // and quaternions exist only in Python dictionaries), scale_factor, extent,
            // extent_adaptive_clamping and to_world; flip_normals is not theirs.
            if let Some(p) = props.find("flip_normals") {
                return Err(
                    Diagnostic::at(&p.span, "Mitsuba's ellipsoids have no flip_normals").with_hint(
                        "an ellipsoid is met from outside only (its backfaces are culled)",
                    ),
                );
            }
            // Shape::sample_position is not implemented for ellipsoids in Mitsuba 3.9.1.
            if let Some((Object::Emitter(Emitter::Area { .. }), p)) =
                props.single_object("emitter")?
            {
                return Err(Diagnostic::at(
                    &p.span,
                    "ellipsoids cannot carry an area emitter (Mitsuba 3.9.1 cannot sample points on them)",
                )
                .with_hint("light the ellipsoids with another emitter"));
            }
            reads.extend([
                "filename",
                "scale_factor",
                "extent",
                "extent_adaptive_clamping",
            ]);
            let positive = |name: &str, default: f64| -> Result<f64> {
                match props.float(name)? {
                    None => Ok(default),
                    Some((v, _)) if v > 0.0 => Ok(v),
                    Some((v, p)) => Err(Diagnostic::at(
                        &p.value_span,
                        format!("ellipsoids {name} {v} must be > 0"),
                    )),
                }
            };
            let scale_factor = positive("scale_factor", 1.0)?;
            let extent = positive("extent", 3.0)?;
            // Adaptive clamping changes only the per-ellipsoid "extent" attribute (for the
            // volumetric-primitive integrators), never the surface the path tracer meets;
            // without opacities Mitsuba switches it off with a warning.
            props.boolean("extent_adaptive_clamping", false)?;
            let Some((name, p)) = props.string("filename")? else {
                return Err(Diagnostic::at(&node.span, "shape \"ellipsoids\" needs a filename")
                    .with_hint("add <string name=\"filename\" value=\"ellipsoids.ply\"/> (a PLY table: x y z nx ny nz … scale_0 scale_1 scale_2 rot_0 rot_1 rot_2 rot_3)"));
            };
            let path = resolve_file(name, &p.base_dir, search_paths).ok_or_else(|| {
                Diagnostic::at(
                    &p.value_span,
                    format!("ellipsoids file \"{name}\" not found"),
                )
                .with_hint(super::xml::looked_in(name, &p.base_dir, search_paths))
            })?;
            let points_to_world = std::mem::replace(&mut to_world, DMat4::IDENTITY);
            ShapeKind::Ellipsoids {
                path,
                scale_factor,
                extent,
                points_to_world,
            }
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
            let frame = DMat4::from_cols(sx.extend(0.0), sy.extend(0.0), n.extend(0.0), DVec4::W);
            to_world = to_world * translate(p0) * frame * scale(DVec3::new(radius, radius, length));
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
        media,
        no_shadow: false,
        id: node.attr_value("id").map(str::to_string),
        span: node.span.clone(),
    })
}

/// Mitsuba 3.9.1's shape base reads `silhouette_sampling_weight` on every shape (merge
/// aside): how often its silhouette is sampled for projective derivatives, which an image
/// does not depend on. Read and checked, no effect.
fn silhouette_sampling_weight(props: &Props) -> Result<()> {
    props.float("silhouette_sampling_weight")?;
    Ok(())
}

/// `shapegroup`: its nested shapes, which only appear through instances. Mitsuba forbids
/// nesting groups and instances, and emitters inside a group.
fn shapegroup(props: &Props) -> Result<Vec<Shape>> {
    let mut out = Vec::new();
    for (o, p) in props.objects("shape") {
        let shapes = match o {
            Object::Shape(s) => std::slice::from_ref(&**s),
            // A merge is one shape to Mitsuba's group (its meshes merged).
            Object::Merged(v, false) => v.as_slice(),
            Object::SensorShape(..) => {
                return Err(Diagnostic::at(
                    &p.span,
                    "a shapegroup cannot hold a shape with a sensor (Mitsuba does not instance sensors)",
                ));
            }
            _ => {
                return Err(Diagnostic::at(
                    &p.span,
                    "a shapegroup cannot hold instances or other shapegroups (Mitsuba forbids nested instancing)",
                ));
            }
        };
        for s in shapes {
            if s.emitter.is_some() {
                return Err(Diagnostic::at(
                    &p.span,
                    "a shapegroup cannot hold an emitting shape (Mitsuba does not instance emitters)",
                ));
            }
            out.push(s.clone());
        }
    }
    if let Some((_, p)) = props.objects("shapegroup").first() {
        return Err(Diagnostic::at(
            &p.span,
            "a shapegroup cannot hold other shapegroups (Mitsuba forbids nested instancing)",
        ));
    }
    silhouette_sampling_weight(props)?;
    props.finish(&["shapes", "silhouette_sampling_weight"])?;
    Ok(out)
}

/// `merge` (Mitsuba 3.5 and later): its nested shapes, which Mitsuba merges into one mesh
/// per BSDF to save memory; each keeps its own BSDF and emitter, so the image is that of the
/// shapes side by side, which is how spektral reads it. Nested instances and merges are
/// flattened too; a shapegroup defined inside is not drawn (as anywhere else).
fn merge(props: &Props) -> Result<Object> {
    let mut out = Vec::new();
    let mut holds_instance = false;
    for (o, _) in props.objects("shape") {
        match o {
            Object::Shape(s) => out.push((**s).clone()),
            Object::Instances(v) => {
                holds_instance = true;
                out.extend(v.iter().cloned())
            }
            Object::Merged(v, h) => {
                holds_instance |= h;
                out.extend(v.iter().cloned())
            }
            Object::SensorShape(_, sensor) => {
                return Err(Diagnostic::at(
                    &sensor.span,
                    "a sensor inside a merged shape is not supported in spektral",
                )
                .with_hint("move the shape with the sensor out of the merge"));
            }
            _ => {}
        }
    }
    props.objects("shapegroup");
    props.finish(&["shapes"])?;
    Ok(Object::Merged(out, holds_instance))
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
    silhouette_sampling_weight(props)?;
    props.finish(&["to_world", "one shapegroup", "silhouette_sampling_weight"])?;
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
    // Errors about a shape (e.g. its mesh file) keep pointing at the shape in the group.
    Ok(group
        .iter()
        .map(|s| {
            let mut s = s.clone();
            s.to_world = to_world * s.to_world;
            s.id = None;
            if det < 0.0 {
                mirrored_by_instance(&mut s);
            }
            s
        })
        .collect())
}

/// A shape of a group placed by a mirroring instance, flattened. Mitsuba 3.9.1 carries the
/// instance's hits through its to_world, normals by the inverse transpose, which is what
/// flattening gives for normals that are carried that way (rectangle, disk, cylinder, a
/// mesh's file normals, sdfgrid, curves, ellipsoids). Normals a shape derives from a
/// mirror in its own to_world are decided in the group, before the instance: its sphere
/// turns inward only under its own mirror (spektral's sphere turns under the whole
/// to_world, so the flag is toggled back), and a mesh's winding normals (computed on load,
/// face normals) are those of the group's vertices (bind reads the mesh's flag).
fn mirrored_by_instance(s: &mut Shape) {
    match &mut s.kind {
        ShapeKind::Sphere => s.flip_normals = !s.flip_normals,
        ShapeKind::Obj {
            mirrored_by_instance,
            ..
        }
        | ShapeKind::Ply {
            mirrored_by_instance,
            ..
        }
        | ShapeKind::Serialized {
            mirrored_by_instance,
            ..
        } => *mirrored_by_instance = !*mirrored_by_instance,
        _ => {}
    }
}

// ---------------------------------------------------------------------------------------------
// Writing.

impl Writer<'_> {
    pub(crate) fn shape(&mut self, s: &Shape) -> Result<()> {
        // A curve or ellipsoids an instance placed is written as one: their own to_world
        // moves the points only, and the IR reads back the same.
        if matches!(
            s.kind,
            ShapeKind::Curve { .. } | ShapeKind::Ellipsoids { .. }
        ) && s.to_world != DMat4::IDENTITY
        {
            let inner = Shape {
                to_world: DMat4::IDENTITY,
                ..s.clone()
            };
            return self.instance_of(&inner, &s.to_world, s);
        }
        if matches!(s.kind, ShapeKind::SdfGrid { .. })
            && DMat3::from_mat4(s.to_world).determinant() < 0.0
        {
            // Mitsuba 3.9.1 draws nothing for an sdfgrid whose own to_world mirrors (measured),
            // but draws one a mirroring instance places, as spektral draws it.
            let inner = Shape {
                to_world: DMat4::IDENTITY,
                ..s.clone()
            };
            return self.instance_of(&inner, &s.to_world, s);
        }
        if s.kind.mirrored_by_instance() {
            // Written back as a mirroring instance of a group holding the mesh, its own
            // to_world mirroring only where the whole one does not.
            let mut inner = s.clone();
            mirrored_by_instance(&mut inner);
            let mirror = DMat4::from_scale(DVec3::new(1.0, 1.0, -1.0));
            let own = if DMat3::from_mat4(s.to_world).determinant() < 0.0 {
                DMat4::IDENTITY
            } else {
                mirror
            };
            inner.to_world = own;
            return self.instance_of(&inner, &(s.to_world * own), s);
        }
        self.shape_named(s, None, None)
    }

    /// A shape element, with a `name` (a distant sensor's target) and the sensor it
    /// carries (an irradiance meter), if any.
    pub(crate) fn shape_named(
        &mut self,
        s: &Shape,
        name: Option<&str>,
        sensor: Option<&crate::ir::Sensor>,
    ) -> Result<()> {
        let span = &s.span;
        if s.no_shadow {
            self.note(
                span,
                "Mitsuba has no no_shadow: this shape casts shadows in the Mitsuba scene".into(),
            );
        }
        if let ShapeKind::Csg(piece) = &s.kind {
            // Mitsuba has no CSG: the solid's whole surface is written.
            self.note(
                span,
                "Mitsuba has no CSG: this surface of a difference/intersection/merge/clipped_by is written uncut (subtracted and clipped parts stay visible)".into(),
            );
            let whole = Shape {
                kind: (*piece.surface).clone(),
                ..s.clone()
            };
            return self.shape_named(&whole, name, sensor);
        }
        if let ShapeKind::HeightField(_) = &s.kind {
            return Err(Diagnostic::at(span, "a height field has no Mitsuba form")
                .with_hint("Mitsuba has no height fields: model it as a mesh for Mitsuba, or render the POV scene with spektral"));
        }
        if let ShapeKind::Implicit(i) = &s.kind {
            let what = match i.surface {
                crate::ir::ImplicitSurface::Polynomial { .. } => format!(
                    "a polynomial surface of degree {} (POV-Ray's quadric/cubic/quartic/poly)",
                    i.surface.degree()
                ),
                crate::ir::ImplicitSurface::Superellipsoid { .. } => "a superellipsoid".into(),
                crate::ir::ImplicitSurface::Blob { .. } => "a blob".into(),
                crate::ir::ImplicitSurface::Function { .. } => "an isosurface".into(),
                crate::ir::ImplicitSurface::Julia(_) => "a julia_fractal".into(),
            };
            return Err(Diagnostic::at(span, format!("{what} has no Mitsuba form"))
                .with_hint("Mitsuba has no implicit surfaces: model it as a mesh for Mitsuba, or render the POV scene with spektral"));
        }
        let ty = s.kind.plugin_name();
        let mut head = format!("<shape type=\"{ty}\"");
        if let Some(name) = name {
            let _ = write!(head, " name=\"{}\"", esc(name));
        }
        let mut dropped_id = None;
        if let Some(id) = &s.id {
            if self.ids.insert(id.clone()) {
                let _ = write!(head, " id=\"{}\"", esc(id));
            } else {
                dropped_id = Some(id.clone());
            }
        }
        head.push('>');
        self.open(&head);
        if let Some(id) = dropped_id {
            self.note(
                span,
                format!(
                    "a second shape with id \"{id}\": the id is left out (Mitsuba ids are unique)"
                ),
            );
        }
        match &s.kind {
            ShapeKind::Obj {
                path, face_normals, ..
            }
            | ShapeKind::Ply {
                path, face_normals, ..
            }
            | ShapeKind::Serialized {
                path, face_normals, ..
            } => {
                let name = self.file_name(path, span)?;
                self.line(&format!(
                    "<string name=\"filename\" value=\"{}\"/>",
                    esc(&name)
                ));
                if *face_normals {
                    self.line("<boolean name=\"face_normals\" value=\"true\"/>");
                }
                match &s.kind {
                    ShapeKind::Obj {
                        flip_tex_coords: false,
                        ..
                    } => self.line("<boolean name=\"flip_tex_coords\" value=\"false\"/>"),
                    ShapeKind::Ply {
                        flip_tex_coords: true,
                        ..
                    } => self.line("<boolean name=\"flip_tex_coords\" value=\"true\"/>"),
                    ShapeKind::Serialized { shape_index, .. } if *shape_index != 0 => self.line(
                        &format!("<integer name=\"shape_index\" value=\"{shape_index}\"/>"),
                    ),
                    _ => {}
                }
            }
            ShapeKind::Mesh(m) => {
                if !self.opts.meshes_as_obj {
                    return Err(Diagnostic::at(
                        span,
                        "an inline triangle mesh has no Mitsuba XML form",
                    )
                    .with_hint("let convert write it as an OBJ file beside the XML"));
                }
                let (rel, bytes, face_normals) = self.mesh_obj(m, span)?;
                let name = path_text(&rel, span)?;
                self.line(&format!(
                    "<string name=\"filename\" value=\"{}\"/>",
                    esc(&name)
                ));
                if face_normals {
                    self.line("<boolean name=\"face_normals\" value=\"true\"/>");
                }
                self.files.push((rel, bytes));
            }
            ShapeKind::SdfGrid { path, smooth } => {
                let name = self.file_name(path, span)?;
                self.line(&format!(
                    "<string name=\"filename\" value=\"{}\"/>",
                    esc(&name)
                ));
                if !*smooth {
                    self.line("<string name=\"normals\" value=\"analytic\"/>");
                }
                let lin = glam::DMat3::from_mat4(s.to_world);
                let off_diagonal = [
                    lin.x_axis.y,
                    lin.x_axis.z,
                    lin.y_axis.x,
                    lin.y_axis.z,
                    lin.z_axis.x,
                    lin.z_axis.y,
                ];
                if off_diagonal.iter().any(|v| {
                    v.abs()
                        > 1e-9
                            * lin
                                .abs()
                                .to_cols_array()
                                .iter()
                                .fold(0.0f64, |a, b| a.max(*b))
                }) {
                    self.note(
                        span,
                        "sdfgrid with a rotating to_world (instances are written flattened): Mitsuba 3.9.1 warns that an sdfgrid's to_world should not rotate and asks for a shapegroup + instance instead".to_string(),
                    );
                }
            }
            ShapeKind::Ellipsoids {
                path,
                scale_factor,
                extent,
                points_to_world,
            } => {
                let name = self.file_name(path, span)?;
                self.line(&format!(
                    "<string name=\"filename\" value=\"{}\"/>",
                    esc(&name)
                ));
                if *scale_factor != 1.0 {
                    self.line(&format!(
                        "<float name=\"scale_factor\" value=\"{scale_factor}\"/>"
                    ));
                }
                if *extent != 3.0 {
                    self.line(&format!("<float name=\"extent\" value=\"{extent}\"/>"));
                }
                let m = s.to_world * *points_to_world;
                return self.close_point_shape(s, &m, span, "the ellipsoids' to_world");
            }
            ShapeKind::Curve {
                path,
                points_to_world,
                ..
            } => {
                let name = self.file_name(path, span)?;
                self.line(&format!(
                    "<string name=\"filename\" value=\"{}\"/>",
                    esc(&name)
                ));
                // The shape's own to_world moves the points (an instance's placement is
                // written as an instance, see `shape`).
                let m = s.to_world * *points_to_world;
                return self.close_point_shape(s, &m, span, "the curve's to_world");
            }
            ShapeKind::Sphere if !is_similarity(&s.to_world) => {
                self.note(
                    span,
                    "sphere with a non-uniform scale or shear: Mitsuba keeps spheres round (it warns and uses the centre and one axis length)".to_string(),
                );
            }
            _ => {}
        }
        if s.to_world != DMat4::IDENTITY {
            self.matrix("to_world", &s.to_world, span, "the shape's to_world")?;
        }
        if s.flip_normals {
            self.line("<boolean name=\"flip_normals\" value=\"true\"/>");
        }
        if let Some(b) = &s.bsdf {
            super::bsdf::write(self, b, span)?;
        }
        if let Some(e) = &s.emitter {
            match e {
                Emitter::Area { .. } => self.emitter(e)?,
                other => {
                    return Err(Diagnostic::at(
                        other.span(),
                        "only an area emitter can be attached to a shape in Mitsuba",
                    ));
                }
            }
        }
        self.shape_media_refs(&s.media);
        if let Some(sensor) = sensor {
            self.sensor(sensor)?;
        }
        self.close("shape");
        Ok(())
    }

    /// The end of a shape whose points a file holds (curves, ellipsoids): the to_world `m`
    /// that moves them, the BSDF, the media.
    fn close_point_shape(&mut self, s: &Shape, m: &DMat4, span: &Span, what: &str) -> Result<()> {
        if *m != DMat4::IDENTITY {
            self.matrix("to_world", m, span, what)?;
        }
        if let Some(b) = &s.bsdf {
            super::bsdf::write(self, b, span)?;
        }
        self.shape_media_refs(&s.media);
        self.close("shape");
        Ok(())
    }

    /// A curve that an instance scales: a shape's to_world cannot scale a curve's radii, an
    /// instance's does, so it is written as a shapegroup of the curve and an instance
    /// (which reads back as the same shape).
    /// `inner` in a shapegroup of its own, placed by an instance with `to_world`.
    fn instance_of(&mut self, inner: &Shape, to_world: &DMat4, s: &Shape) -> Result<()> {
        let mut n = self.ids.len();
        let id = loop {
            let id = format!("curve_group_{n}");
            if self.ids.insert(id.clone()) {
                break id;
            }
            n += 1;
        };
        self.open(&format!("<shape type=\"shapegroup\" id=\"{id}\">"));
        self.shape(inner)?;
        self.close("shape");
        self.open("<shape type=\"instance\">");
        self.line(&format!("<ref id=\"{id}\"/>"));
        self.matrix("to_world", to_world, &s.span, "the instance's to_world")?;
        self.close("shape");
        Ok(())
    }

    /// An inline mesh as OBJ text: its file name (relative to the XML), bytes, and whether
    /// Mitsuba must shade it with face normals (the IR mesh has no per-vertex normals).
    pub(crate) fn mesh_obj(
        &mut self,
        m: &crate::ir::InlineMesh,
        span: &Span,
    ) -> Result<(PathBuf, Vec<u8>, bool)> {
        if m.indices.is_empty() || !m.indices.len().is_multiple_of(3) {
            return Err(Diagnostic::at(
                span,
                format!(
                    "inline mesh with {} indices: a mesh needs three per triangle and at least one triangle",
                    m.indices.len()
                ),
            ));
        }
        if let Some(&bad) = m.indices.iter().find(|&&i| i as usize >= m.positions.len()) {
            return Err(Diagnostic::at(
                span,
                format!(
                    "inline mesh index {bad} is past its {} vertices",
                    m.positions.len()
                ),
            ));
        }
        // As in `bind`: normals count only if there is one per position.
        let normals = m.normals.len() == m.positions.len();
        let mut t = String::new();
        let _ = writeln!(
            t,
            "# inline mesh written by spektral (convert), from {span}"
        );
        for p in &m.positions {
            let v = self.nums(&p.to_array(), " ", span, "a mesh vertex")?;
            let _ = writeln!(t, "v {v}");
        }
        if normals {
            for n in &m.normals {
                let v = self.nums(&n.to_array(), " ", span, "a mesh normal")?;
                let _ = writeln!(t, "vn {v}");
            }
        }
        for tri in m.indices.chunks_exact(3) {
            let [a, b, c] = [tri[0] + 1, tri[1] + 1, tri[2] + 1];
            if normals {
                let _ = writeln!(t, "f {a}//{a} {b}//{b} {c}//{c}");
            } else {
                let _ = writeln!(t, "f {a} {b} {c}");
            }
        }
        let name = format!("{}_mesh{}.obj", self.stem, self.mesh_count);
        self.mesh_count += 1;
        let rel = self.opts.mesh_dir.join(name);
        Ok((rel, t.into_bytes(), !normals))
    }
}

/// Whether the linear part of `m` is a rotation times a uniform scale (up to rounding).
fn is_similarity(m: &DMat4) -> bool {
    let l = DMat3::from_mat4(*m);
    let c = [l.x_axis, l.y_axis, l.z_axis];
    let len = c.map(|v| v.length());
    let s = len[0];
    if s.is_nan() || s <= 0.0 {
        return false;
    }
    let tol = 1e-6;
    len.iter().all(|&x| ((x - s) / s).abs() < tol)
        && (c[0].dot(c[1]) / (s * s)).abs() < tol
        && (c[0].dot(c[2]) / (s * s)).abs() < tol
        && (c[1].dot(c[2]) / (s * s)).abs() < tol
}
