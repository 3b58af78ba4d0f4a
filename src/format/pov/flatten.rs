//! Object transforms and flattening: transform items evaluate to POV-space matrices that
//! compose down the object tree; at the end of the run unions and merges dissolve into
//! their members, each placed in the IR's right-handed space with its BSDF and emitter.

use super::ast::*;
use super::convention::{pov_matrix, pov_rotate, to_right_handed};
use super::eval::{Ctx, Lowerer, Value};
use super::material::{Int, Tex};
use super::object::{Obj, ObjKind};
use crate::diag::{Diagnostic, Result};
use crate::ir;
use glam::{DMat3, DMat4, DVec3};

impl<'o> Lowerer<'o> {
    // ---- transforms ----------------------------------------------------------------

    /// A transform modifier, or `None` if `p` is not one.
    pub(super) fn transform_prop(&mut self, ctx: &Ctx, p: &Prop) -> Result<Option<DMat4>> {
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
                PropValue::Ident(n) => self.declared_transform(ctx, n, p.pos)?,
                PropValue::Block(b) => self.transform_block(ctx, b)?,
                _ => unreachable!(),
            },
            _ => return Ok(None),
        }))
    }

    /// The transform declared as `n` (`transform { T_Name }` or `transform T_Name`); an
    /// error at `pos` when `n` is undefined or not a transform.
    fn declared_transform(&self, ctx: &Ctx, n: &str, pos: Pos) -> Result<DMat4> {
        match self.lookup(n) {
            Some(Value::Transform(t)) => Ok(*t),
            Some(v) => {
                let k = v.kind();
                Err(self.err(ctx, pos, format!("`{n}` is a {k}, not a transform")))
            }
            None => Err(self.err(ctx, pos, format!("undefined identifier `{n}`"))),
        }
    }

    pub(super) fn transform_block(&mut self, ctx: &Ctx, b: &Block) -> Result<DMat4> {
        let mut m = DMat4::IDENTITY;
        if let Some(e) = &b.base {
            m = match &e.kind {
                ExprKind::Ident(n) => self.declared_transform(ctx, n, e.pos)?,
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

    // ---- the scene -----------------------------------------------------------------

    pub(super) fn scene(&mut self) -> Result<ir::Scene> {
        let (sensor, camera, target) = self.sensor()?;
        let mut out = Out {
            shapes: Vec::new(),
            emitters: Vec::new(),
            camera,
            target,
        };
        let objects = std::mem::take(&mut self.objects);
        // Objects without a texture of their own or from a union get the `#default` one.
        let default = self.default.clone();
        for obj in &objects {
            self.flatten(obj, DMat4::IDENTITY, default.as_ref(), None, &mut out)?;
        }
        let mut sensor = sensor;
        sensor.medium = self.atmosphere.clone().map(Box::new);
        let has_media =
            sensor.medium.is_some() || out.shapes.iter().any(|s| s.media.is_transition());
        // Media need the volumetric path tracer; without them the plain one (same image).
        let integrator = if has_media {
            ir::Integrator::VolPath {
                max_depth: -1,
                rr_depth: 5,
                hide_emitters: false,
                spectral_mis: false,
            }
        } else {
            ir::Integrator::Path {
                max_depth: -1,
                rr_depth: 5,
                hide_emitters: false,
            }
        };
        let mut emitters = out.emitters;
        emitters.extend(self.sky.take().or(self.background.take()));
        emitters.append(&mut self.fogs);
        let scene = ir::Scene {
            integrator,
            sensor,
            shapes: out.shapes,
            emitters,
        };
        self.check_lit(&scene)?;
        Ok(scene)
    }

    /// Places `obj` under the POV-space transform `parent`, with the texture and interior
    /// it inherits from enclosing unions (its own win): unions recurse, lights become
    /// emitters, every other object one IR shape.
    pub(super) fn flatten(
        &mut self,
        obj: &Obj,
        parent: DMat4,
        tex: Option<&Tex>,
        int: Option<&Int>,
        out: &mut Out,
    ) -> Result<()> {
        if Self::is_region(obj) {
            let first = out.shapes.len();
            self.csg_region(obj, parent, tex, int, out)?;
            mark_no_shadow(obj, &mut out.shapes[first..]);
            return Ok(());
        }
        let tf = parent * obj.transform;
        let tex = obj.texture.as_ref().or(tex);
        // Media densities placed in POV's world (an inherited interior already is).
        let own_int = obj.interior.as_ref().map(|i| i.placed(parent));
        let int = own_int.as_ref().or(int);
        let det = DMat3::from_mat4(tf).determinant();
        if det.abs() < 1e-300 {
            return Err(Diagnostic::at(
                &obj.span,
                "the transforms of this object are singular (they flatten it)",
            ));
        }
        let rh = to_right_handed(tf);
        let (kind, placement, open) = match &obj.kind {
            ObjKind::Union(children) => {
                // The children see the texture from their parent frame, `tf`.
                let inner = tex.and_then(|t| t.placed(obj.transform.inverse()));
                let tex = inner.as_ref().or(tex);
                let first = out.shapes.len();
                for c in children {
                    self.flatten(c, tf, tex, int, out)?;
                }
                mark_no_shadow(obj, &mut out.shapes[first..]);
                return Ok(());
            }
            ObjKind::Light(l) => {
                self.light(l, tf, obj.span.clone(), out)?;
                return self.looks_like(obj, parent, tex, int, out);
            }
            _ => obj.shape(rh, out.camera, out.target),
        };
        let to_world = rh * placement;
        // A pattern is placed in POV's world: the texture is in the parent frame.
        let placed = tex.and_then(|t| t.placed(parent));
        let (bsdf, mut emitter) = self.bsdf_of(placed.as_ref().or(tex), int, &obj.span);
        let bsdf = match &obj.interior_texture {
            Some(inner) => self.with_interior_texture(bsdf, inner, parent, int, &obj.span),
            None => bsdf,
        };
        if emitter.is_some() && matches!(kind, ir::ShapeKind::Implicit(_)) {
            // An implicit surface has no area to draw emission samples from.
            self.warn(
                &obj.span,
                "the glow (emission or ambient) of an implicit surface is left out: spektral cannot sample light from it",
            );
            self.light_left_out(
                &obj.span,
                "the glow (emission or ambient) of an implicit surface",
            );
            emitter = None;
        }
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
        } else if emitter.is_some() && camera_inside(&kind, &to_world, out.camera) {
            // A glowing sphere or box around the camera (a sky made of an object): its
            // light goes inward, where POV-Ray's two-sided glow is seen.
            flip_normals = true;
        }
        out.shapes.push(ir::Shape {
            kind,
            to_world,
            flip_normals,
            bsdf: Some(bsdf),
            emitter,
            // A medium inside: the atmosphere (if any) is outside.
            media: match int.and_then(|i| i.media.clone()) {
                Some(m) => ir::ShapeMedia {
                    interior: Some(m),
                    exterior: self.atmosphere.clone().map(Box::new),
                },
                None => ir::ShapeMedia::default(),
            },
            no_shadow: obj.no_shadow,
            id: None,
            span: obj.span.clone(),
        });
        Ok(())
    }

    /// A light's `looks_like` shape (if `obj` is a light that has one), at the light's
    /// location and with an implied `no_shadow`, as POV-Ray places it.
    pub(super) fn looks_like(
        &mut self,
        obj: &Obj,
        parent: DMat4,
        tex: Option<&Tex>,
        int: Option<&Int>,
        out: &mut Out,
    ) -> Result<()> {
        let ObjKind::Light(l) = &obj.kind else {
            return Ok(());
        };
        let Some(shape) = &l.looks_like else {
            return Ok(());
        };
        let centre = obj.transform.transform_point3(l.position);
        let placed = parent * DMat4::from_translation(centre) * obj.transform;
        let first = out.shapes.len();
        self.flatten(shape, placed, tex, int, out)?;
        for s in &mut out.shapes[first..] {
            s.no_shadow = true;
        }
        Ok(())
    }
}

/// What flattening builds: the IR's shapes and emitters.
pub(super) struct Out {
    pub(super) shapes: Vec<ir::Shape>,
    pub(super) emitters: Vec<ir::Emitter>,
    /// Camera location and look_at target, right-handed.
    pub(super) camera: DVec3,
    pub(super) target: DVec3,
}

/// `no_shadow` on a union or CSG holds for every shape made of its members (POV-Ray sets
/// it on the children).
fn mark_no_shadow(obj: &Obj, shapes: &mut [ir::Shape]) {
    if obj.no_shadow {
        for s in shapes {
            s.no_shadow = true;
        }
    }
}

/// Is `camera` inside a closed sphere or box (the IR's one-sided emitters face out)?
fn camera_inside(kind: &ir::ShapeKind, to_world: &DMat4, camera: DVec3) -> bool {
    let local = to_world.inverse().transform_point3(camera);
    match kind {
        ir::ShapeKind::Sphere => local.length() < 1.0,
        ir::ShapeKind::Cube => local.abs().max_element() < 1.0,
        _ => false,
    }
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
