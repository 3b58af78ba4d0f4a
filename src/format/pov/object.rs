//! Objects: primitives, mesh, mesh2, union/merge, object references and light sources are
//! evaluated into POV-space `Obj`s with their modifiers (transforms, textures, interiors,
//! light properties); `flatten` later places them in the IR.

use super::ast::*;
use super::convention::flip_z;
use super::eval::{Ctx, Lowerer, Num, Value};
use super::light::LightVal;
use super::material::{Int, Tex};
use crate::diag::{Result, Span};
use crate::geometry::tessellate::{self, SEGMENTS, TORUS_TUBE_SEGMENTS, Tessellation};
use crate::ir;
use glam::{DMat3, DMat4, DVec3};

/// What an object is, with its arguments in POV coordinates.
#[derive(Clone, Debug)]
pub(super) enum ObjKind {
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
    /// POV-Ray's height field (the mesh is built where the image is read, at bind time).
    HeightField(ir::HeightField),
    /// A polynomial or superellipsoid in POV's local space, with its clips there.
    Implicit {
        surface: ir::ImplicitSurface,
        clips: Vec<ir::Clip>,
    },
    Union(Vec<Obj>),
    /// `intersection` (and `difference`, whose members after the first are inverted) and
    /// `merge`: a CSG region's node (format/pov/csg.rs).
    Csg {
        op: ir::CsgOp,
        children: Vec<Obj>,
    },
    Light(LightVal),
}

/// The most objects (a mesh counts once) and triangles a whole scene may build, counting
/// every copy of a declared object: beyond them memory, not the file, is the limit (a few
/// kilobytes per object and about a hundred bytes per triangle until the BVH is built).
pub(super) const MAX_OBJECTS: usize = 500_000;

pub(super) const MAX_TRIANGLES: usize = 20_000_000;

impl Obj {
    /// (objects, mesh triangles) below and including this one.
    pub(super) fn size(&self) -> (usize, usize) {
        match &self.kind {
            ObjKind::Union(children) | ObjKind::Csg { children, .. } => children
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

/// An evaluated object with its modifiers.
#[derive(Clone, Debug)]
pub(super) struct Obj {
    pub(super) kind: ObjKind,
    /// POV-space transform, applied after the shape's own placement.
    pub(super) transform: DMat4,
    pub(super) texture: Option<Tex>,
    /// `interior_texture`: the texture of the surface's back (inner) side.
    pub(super) interior_texture: Option<Tex>,
    pub(super) interior: Option<Int>,
    pub(super) no_shadow: bool,
    pub(super) open: bool,
    /// `inverse`: inside and outside swapped (seen in CSG and by interiors).
    pub(super) inverse: bool,
    /// `clipped_by` objects (on all but the implicit surfaces, which clip themselves),
    /// each placed in the object's space as it was when `clipped_by` was read.
    pub(super) clips: Vec<Obj>,
    /// A closed mesh (text, a closed prism, a mesh with `inside_vector`): it has an
    /// inside in CSG.
    pub(super) closed: bool,
    pub(super) span: Span,
}

impl Obj {
    /// A cylinder or cone (a cylinder is a cone with equal radii), tessellated in place
    /// (POV's left-handed ends flipped), open when the object says `open`.
    fn frustum(&self, a: DVec3, ra: f64, b: DVec3, rb: f64) -> (ir::ShapeKind, DMat4, bool) {
        (
            tessellated(tessellate::frustum(flip_z(a), ra, flip_z(b), rb, self.open)),
            DMat4::IDENTITY,
            self.open,
        )
    }

    /// The IR shape of a primitive, its placement (before the object's right-handed
    /// transform `rh`) and whether it is an open surface. `camera` and `target` (the look_at
    /// point), right-handed, centre the rings of a plane's disc.
    pub(super) fn shape(
        &self,
        rh: DMat4,
        camera: DVec3,
        target: DVec3,
    ) -> (ir::ShapeKind, DMat4, bool) {
        match &self.kind {
            ObjKind::Sphere { c, r } => (
                ir::ShapeKind::Sphere,
                DMat4::from_translation(flip_z(*c)) * DMat4::from_scale(DVec3::splat(*r)),
                false,
            ),
            ObjKind::Box { a, b } => {
                let (a, b) = (flip_z(*a), flip_z(*b));
                (
                    ir::ShapeKind::Cube,
                    DMat4::from_translation((a + b) * 0.5) * DMat4::from_scale((b - a).abs() * 0.5),
                    false,
                )
            }
            ObjKind::Plane { n, d } => {
                let n = flip_z(n.normalize());
                // Centre the rings where the camera looks: the look_at point projected onto
                // the plane (in the plane's own space, before the object's transforms).
                let inv = rh.inverse();
                let t = inv.transform_point3(target);
                let c = t - n * (t.dot(n) - *d);
                let scale = (target - camera).length().max(1e-6)
                    / DMat3::from_mat4(rh).determinant().abs().cbrt();
                (
                    tessellated(tessellate::plane_mesh(c, n, scale)),
                    DMat4::IDENTITY,
                    true,
                )
            }
            ObjKind::Disc { c, n, r, hole } => {
                let (c, n) = (flip_z(*c), flip_z(n.normalize()));
                if *hole > 0.0 {
                    (
                        tessellated(tessellate::annulus(c, n, *r, *hole)),
                        DMat4::IDENTITY,
                        true,
                    )
                } else {
                    (
                        ir::ShapeKind::Disk,
                        DMat4::from_translation(c)
                            * tessellate::frame_z(n)
                            * DMat4::from_scale(DVec3::new(*r, *r, 1.0)),
                        true,
                    )
                }
            }
            ObjKind::Cylinder { a, b, r } => self.frustum(*a, *r, *b, *r),
            ObjKind::Cone { a, ra, b, rb } => self.frustum(*a, *ra, *b, *rb),
            ObjKind::Torus { major, minor } => (
                tessellated(tessellate::torus(*major, *minor)),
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
                        positions: positions.iter().map(|&p| flip_z(p)).collect(),
                        normals: normals.iter().map(|&n| flip_z(n)).collect(),
                        indices: idx,
                    }),
                    DMat4::IDENTITY,
                    true,
                )
            }
            ObjKind::HeightField(hf) => (
                ir::ShapeKind::HeightField(hf.clone()),
                DMat4::IDENTITY,
                true,
            ),
            ObjKind::Implicit { surface, clips } => (
                super::implicit::implicit_shape(surface, clips, rh, camera, target),
                DMat4::IDENTITY,
                true,
            ),
            ObjKind::Union(_) | ObjKind::Csg { .. } | ObjKind::Light(_) => {
                unreachable!("flattened by the caller")
            }
        }
    }
}

impl<'o> Lowerer<'o> {
    // ---- objects -------------------------------------------------------------------

    pub(super) fn object(&mut self, ctx: &Ctx, o: &Object) -> Result<Option<Obj>> {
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
            (_, ObjKind::Union(_) | ObjKind::Csg { .. }) => (1, 0),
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

    pub(super) fn object_kind(&mut self, ctx: &Ctx, o: &Object, span: Span) -> Result<Option<Obj>> {
        Ok(Some(match &o.kind {
            ObjectKind::Primitive { name, args } => {
                let kind = self.primitive(ctx, o.pos, name, args)?;
                self.bare(kind, span)
            }
            ObjectKind::Ident(n) => match self.lookup(n) {
                Some(Value::Object(b)) => {
                    let mut b = (**b).clone();
                    b.span = span;
                    b
                }
                Some(Value::Failed(d)) => return Err((**d).clone()),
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
            ObjectKind::Union { children, merge } => {
                let mut kids = Vec::new();
                for c in children {
                    if let Some(k) = self.object(ctx, c)? {
                        kids.push(k);
                    }
                }
                if *merge {
                    self.bare(
                        ObjKind::Csg {
                            op: ir::CsgOp::Merge,
                            children: kids,
                        },
                        span,
                    )
                } else {
                    self.bare(ObjKind::Union(kids), span)
                }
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
                textures,
                face_textures,
            } => {
                let m = self.mesh2(ctx, o.pos, vertices, normals, faces, normal_indices, span)?;
                if face_textures.is_empty() {
                    m
                } else {
                    self.mesh2_by_texture(ctx, m, textures, face_textures)?
                }
            }
            ObjectKind::Prism {
                conic,
                spline,
                args,
                open,
            } => {
                let kind = self.prism(ctx, o.pos, *conic, spline, args, *open)?;
                let mut prism = self.bare(kind, span);
                prism.closed = !*open;
                prism
            }
            ObjectKind::Lathe {
                sor,
                spline,
                args,
                open,
            } => {
                let kind = self.lathe(ctx, o.pos, *sor, spline, args, *open)?;
                self.bare(kind, span)
            }
            ObjectKind::BicubicPatch {
                points,
                u_steps,
                v_steps,
            } => {
                let kind =
                    self.bicubic_patch(ctx, o.pos, points, u_steps.as_ref(), v_steps.as_ref())?;
                self.bare(kind, span)
            }
            ObjectKind::HeightField {
                source,
                smooth,
                water_level,
            } => {
                let water_level = match water_level {
                    Some(e) => self.float(ctx, e)?,
                    None => 0.0,
                };
                let hf = ir::HeightField {
                    source: source.clone(),
                    smooth: *smooth,
                    water_level,
                };
                self.bare(ObjKind::HeightField(hf), span)
            }
            ObjectKind::Isosurface(iso) => {
                let kind = self.isosurface(ctx, o.pos, iso)?;
                self.bare(kind, span)
            }
            ObjectKind::Blob {
                threshold,
                components,
            } => {
                let kind = self.blob(ctx, o.pos, threshold.as_ref(), components)?;
                self.bare(kind, span)
            }
            ObjectKind::Text {
                font,
                text,
                thickness,
                offset,
            } => {
                let thickness = self.float(ctx, thickness)?;
                let offset = match self.eval(ctx, offset)? {
                    Num::F(f) => DVec3::new(f, 0.0, 0.0),
                    Num::V(v) => DVec3::new(
                        v.first().copied().unwrap_or(0.0),
                        v.get(1).copied().unwrap_or(0.0),
                        v.get(2).copied().unwrap_or(0.0),
                    ),
                };
                let data = crate::files::read_capped(font, 64 << 20, "font")
                    .map_err(|e| self.err(ctx, o.pos, format!("{}: {e}", font.display())))?;
                let (positions, indices, missing) =
                    super::text::text_mesh(&data, text, thickness, offset)
                        .map_err(|e| self.err(ctx, o.pos, format!("{}: {e}", font.display())))?;
                if !missing.is_empty() {
                    let m: String = missing.iter().collect();
                    self.warn(
                        &span,
                        format!("{} has no glyphs for \"{m}\": left out", font.display()),
                    );
                }
                {
                    let mut text = self.bare(
                        ObjKind::Mesh {
                            positions,
                            normals: Vec::new(),
                            indices,
                        },
                        span,
                    );
                    text.closed = true;
                    text
                }
            }
            ObjectKind::Julia {
                c,
                algebra,
                function,
                max_iteration,
                precision,
                slice,
            } => {
                let kind = self.julia_fractal(
                    ctx,
                    c,
                    algebra,
                    *function,
                    max_iteration.as_ref(),
                    precision.as_ref(),
                    slice.as_ref(),
                )?;
                self.bare(kind, span)
            }
            ObjectKind::Light { position } => {
                let position = self.vec3(ctx, position)?;
                self.bare(ObjKind::Light(LightVal::at(position)), span)
            }
            ObjectKind::Csg { op, children } => {
                // A difference is the intersection of its first member with the others
                // inverted (as POV-Ray builds it).
                let mut kids = Vec::new();
                for (k, c) in children.iter().enumerate() {
                    if let Some(mut m) = self.object(ctx, c)? {
                        if *op == "difference" && k > 0 {
                            m.inverse = !m.inverse;
                        }
                        kids.push(m);
                    }
                }
                self.bare(
                    ObjKind::Csg {
                        op: ir::CsgOp::Intersection,
                        children: kids,
                    },
                    span,
                )
            }
            ObjectKind::Unsupported(what) => {
                self.unsupported(ctx, what, o.pos, "")?;
                return Ok(None);
            }
        }))
    }

    /// The texture a `pigment` or `finish` modifier starts from when the object has none:
    /// the `#default` one so far, as in POV-Ray.
    pub(super) fn default_texture(&self) -> Tex {
        self.default.clone().unwrap_or_default()
    }

    pub(super) fn bare(&self, kind: ObjKind, span: Span) -> Obj {
        Obj {
            kind,
            transform: DMat4::IDENTITY,
            texture: None,
            interior_texture: None,
            interior: None,
            no_shadow: false,
            open: false,
            inverse: false,
            clips: Vec::new(),
            closed: false,
            span,
        }
    }

    pub(super) fn primitive(
        &mut self,
        ctx: &Ctx,
        pos: Pos,
        name: &str,
        args: &[Expr],
    ) -> Result<ObjKind> {
        if name == "polygon" {
            return self.polygon(ctx, pos, args);
        }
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
            "quadric" => (&[4], "<A,B,C>, <D,E,F>, <G,H,I>, J"),
            "cubic" | "quartic" => (&[1], "one vector of the coefficients"),
            "poly" => (&[2], "order, <coefficients>"),
            "superellipsoid" => (&[1], "<e, n>"),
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
        if matches!(
            name,
            "quadric" | "cubic" | "quartic" | "poly" | "superellipsoid"
        ) {
            return self.implicit_primitive(ctx, pos, name, args);
        }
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
                let mut b = self.vec3(ctx, &args[1])?;
                let d = (b - a).abs();
                let flat = [d.x, d.y, d.z].iter().filter(|v| **v == 0.0).count();
                if flat > 1 {
                    return Err(self.err(
                        ctx,
                        pos,
                        "box: the corners give it zero extent along two axes (a line)",
                    ));
                }
                if flat == 1 {
                    // POV-Ray shows a flat box as a rectangle (screen.inc's screen plane is
                    // one): a slab a millionth of its size thick has the same silhouette.
                    let t = 1e-6 * d.max_element();
                    let span = self.span(ctx, pos);
                    self.warn(&span, format!("box: the corners give it zero thickness: rendered as a slab {t:.1e} thick (POV-Ray shows the rectangle)"));
                    for k in 0..3 {
                        if d[k] == 0.0 {
                            b[k] += t;
                        }
                    }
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
    pub(super) fn mesh2(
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

    /// A mesh2 whose faces name textures of its `texture_list`: one mesh per texture (faces
    /// without an index keep the object's texture). A face with three indices (POV-Ray
    /// blends them across the face) takes its first corner's, with a warning.
    fn mesh2_by_texture(
        &mut self,
        ctx: &Ctx,
        mesh: Obj,
        textures: &[Block],
        face_textures: &[Vec<Expr>],
    ) -> Result<Obj> {
        let ObjKind::Mesh {
            positions,
            normals,
            indices,
        } = &mesh.kind
        else {
            unreachable!("mesh2 builds a mesh")
        };
        let mut tex = Vec::with_capacity(textures.len());
        for b in textures {
            tex.push(self.texture(ctx, b, None)?);
        }
        // Faces by texture (None: the object's own).
        let mut groups: Vec<(Option<usize>, Vec<usize>)> = Vec::new();
        let mut blended = false;
        for (face, idx) in face_textures.iter().enumerate() {
            if !matches!(idx.len(), 0 | 1 | 3) {
                return Err(self.err(
                    ctx,
                    idx[0].pos,
                    format!(
                        "a face takes one texture index or three (one per corner), found {}",
                        idx.len()
                    ),
                ));
            }
            let t = match idx.first() {
                Some(e) => {
                    let v = self.float(ctx, e)?;
                    if v < 0.0 || v.fract() != 0.0 || v as usize >= tex.len() {
                        return Err(self.err(
                            ctx,
                            e.pos,
                            format!(
                                "texture index {v} is not one of the {} textures of texture_list",
                                tex.len()
                            ),
                        ));
                    }
                    blended |= idx.len() == 3;
                    Some(v as usize)
                }
                None => None,
            };
            match groups.iter_mut().find(|(g, _)| *g == t) {
                Some((_, faces)) => faces.push(face),
                None => groups.push((t, vec![face])),
            }
        }
        if blended {
            self.warn(&mesh.span, "mesh2 faces with three texture indices (blended across the face) take their first corner's texture");
        }
        let mut parts = Vec::with_capacity(groups.len());
        for (t, faces) in groups {
            let mut remap = std::collections::HashMap::new();
            let (mut p, mut n, mut ix) = (Vec::new(), Vec::new(), Vec::new());
            for f in faces {
                for &v in &indices[3 * f..3 * f + 3] {
                    let k = *remap.entry(v).or_insert_with(|| {
                        p.push(positions[v as usize]);
                        if !normals.is_empty() {
                            n.push(normals[v as usize]);
                        }
                        p.len() as u32 - 1
                    });
                    ix.push(k);
                }
            }
            let mut part = self.bare(
                ObjKind::Mesh {
                    positions: p,
                    normals: n,
                    indices: ix,
                },
                mesh.span.clone(),
            );
            part.texture = t.map(|t| tex[t].clone());
            parts.push(part);
        }
        Ok(self.bare(ObjKind::Union(parts), mesh.span))
    }

    pub(super) fn modifiers(&mut self, ctx: &Ctx, obj: &mut Obj, mods: &[Prop]) -> Result<()> {
        for p in mods {
            if let Some(t) = self.transform_prop(ctx, p)? {
                obj.transform = t * obj.transform;
                // A transform after the texture moves its pattern too (POV-Ray's rule).
                if let Some(tx) = obj.texture.as_mut() {
                    tx.transform(t);
                }
                if let Some(tx) = obj.interior_texture.as_mut() {
                    tx.transform(t);
                }
                if let Some(it) = obj.interior.as_mut() {
                    it.transform(t);
                }
                continue;
            }
            let is_light = matches!(obj.kind, ObjKind::Light(_));
            let span = self.span(ctx, p.pos);
            match (p.name.as_str(), &p.value) {
                (_, PropValue::Unsupported) => self.unsupported(ctx, &p.name, p.pos, "")?,
                (_, PropValue::Noted) => self.note(ctx, &p.name, p.pos),
                ("clipped_by" | "bounded_by", v)
                    if matches!(obj.kind, ObjKind::Implicit { .. }) =>
                {
                    let objects = match v {
                        PropValue::Objects(o) => o.clone(),
                        // `clipped_by { bounded_by }` and the reverse: the regions are
                        // already the shape's clips.
                        _ => Vec::new(),
                    };
                    self.clip_regions(ctx, obj, p, &objects)?;
                }
                ("inverse", _) => obj.inverse = !obj.inverse,
                ("looks_like", PropValue::Objects(objects)) if is_light => {
                    // POV-Ray moves the shape to the light's final location and turns it
                    // with the light's transforms written after `looks_like` only.
                    let back = obj.transform.inverse();
                    let mut shape = None;
                    for o in objects {
                        if let Some(mut c) = self.object(ctx, o)? {
                            if shape.is_some() {
                                let s = self.span(ctx, o.pos);
                                self.warn(&s, "a second object in looks_like: POV-Ray keeps one; spektral keeps the last");
                            }
                            c.transform = back * c.transform;
                            shape = Some(Box::new(c));
                        }
                    }
                    if let ObjKind::Light(l) = &mut obj.kind {
                        l.looks_like = shape;
                    }
                }
                ("bounded_by", _) => self.note(ctx, &p.name, p.pos),
                ("clipped_by", PropValue::Objects(objects)) => {
                    // Transforms after `clipped_by` move the clip too, those before don't.
                    let back = obj.transform.inverse();
                    for o in objects {
                        if let Some(mut c) = self.object(ctx, o)? {
                            c.transform = back * c.transform;
                            obj.clips.push(c);
                        }
                    }
                }
                // `clipped_by { bounded_by }`: the bound is not kept (bounded_by is only a
                // speed hint), so neither is the clip.
                ("clipped_by", _) => self.warn(
                    &span,
                    "`clipped_by { bounded_by }` is left out: spektral does not keep bounded_by objects",
                ),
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
                    self.light_property(ctx, &mut l, p, v, &span)?;
                    obj.kind = ObjKind::Light(l);
                }
                _ if is_light => {
                    return Err(self.err(
                        ctx,
                        p.pos,
                        format!("`{}` does not apply to a light_source", p.name),
                    ));
                }
                ("texture", PropValue::Block(b)) => {
                    let top = self.texture(ctx, b, None)?;
                    // A texture over one the object has: a layer on top (`layers.rs`).
                    obj.texture = Some(match obj.texture.take() {
                        Some(beneath) => self.layer(beneath, top, &self.span(ctx, p.pos)),
                        None => top,
                    });
                }
                ("pigment", PropValue::Block(b)) => {
                    let mut t = obj.texture.take().unwrap_or_else(|| self.default_texture());
                    let old = t.pigment.take();
                    t.pigment = Some(self.pigment(ctx, b, old)?);
                    obj.texture = Some(t);
                }
                ("finish", PropValue::Block(b)) => {
                    let mut t = obj.texture.take().unwrap_or_else(|| self.default_texture());
                    let old = std::mem::take(&mut t.finish);
                    t.finish = self.finish(ctx, b, old)?;
                    obj.texture = Some(t);
                }
                ("normal", PropValue::Block(b)) => {
                    // As for pigment and finish: the rest of the texture is `#default`'s.
                    let mut t = obj.texture.take().unwrap_or_else(|| self.default_texture());
                    let old = t.normal.take();
                    t.normal = Some(self.normal(ctx, b, old)?);
                    obj.texture = Some(t);
                }
                ("interior_texture", PropValue::Block(b)) => {
                    obj.interior_texture = Some(self.texture(ctx, b, None)?);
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
                // Hiding an object from some rays changes the image: refused, not dropped.
                ("no_image" | "no_reflection", _) => self.unsupported(
                    ctx,
                    &p.name,
                    p.pos,
                    "spektral shows every object to every ray; remove the flag to render the object everywhere",
                )?,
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
                    // A mesh2 with a texture_list is a union of meshes.
                    if !matches!(obj.kind, ObjKind::Mesh { .. } | ObjKind::Union(_)) {
                        return Err(self.err(
                            ctx,
                            p.pos,
                            "`inside_vector` applies to mesh and mesh2 only",
                        ));
                    }
                    self.vec3(ctx, e)?;
                    obj.closed = true;
                }
                _ => return Err(self.err(ctx, p.pos, format!("`{}` cannot be used here", p.name))),
            }
        }
        Ok(())
    }
}

pub(super) const GRAMMAR_OBJECT_HINT: &str = "see the rule `primitive` in grammar/pov.ebnf";

/// A tessellated primitive as an IR mesh.
fn tessellated(t: Tessellation) -> ir::ShapeKind {
    ir::ShapeKind::Mesh(ir::InlineMesh {
        positions: t.positions,
        normals: t.normals,
        indices: t.indices,
    })
}
