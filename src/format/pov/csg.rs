//! CSG: `difference`, `intersection`, `merge`, `inverse` and `clipped_by` become an IR
//! region (`ir::CsgRegion`, whose doc states the rule) with one piece per surface of each
//! member, kept by the renderer where it bounds the region.
//!
//! - Every member is a solid with POV-Ray's inside: sphere, box, cylinder and cone (an
//!   `open` one keeps the inside of the closed one, as in POV-Ray; its caps are not drawn),
//!   torus, plane and disc (the half-space behind the normal), the implicit surfaces (where
//!   the function is negative, within their clips), text and closed prisms and meshes with
//!   an `inside_vector` (closed meshes). Triangles and other meshes have no inside.
//! - The surfaces are exact: cylinders are tubes with disc caps, cones and tori implicit
//!   surfaces, a plane a disc far larger than what the region lets be seen.
//! - `difference { A B C }` is `intersection { A, inverse B, inverse C }`; `inverse` is
//!   pushed to the solids by De Morgan; `clipped_by { C }` on an object O is an intersection
//!   of O with C's solids, whose surfaces are not drawn (and which O's `inverse` leaves
//!   alone, as in POV-Ray).
//! - Textures: each member keeps its own texture, or the one it inherits from the CSG
//!   (POV-Ray's default, without `cutaway_textures`).
//! - Lights inside a CSG light the scene as elsewhere; a glowing member's emission is left out
//!   (the visible part of a cut surface cannot be sampled), with a warning.

use super::convention::{flip_z, to_right_handed};
use super::eval::Lowerer;
use super::flatten::Out;
use super::material::{Int, Tex};
use super::object::{Obj, ObjKind};
use crate::diag::{Diagnostic, Result};
use crate::geometry::tessellate;
use crate::ir;
use glam::{DMat3, DMat4, DVec3};
use std::sync::Arc;

/// How much farther than the camera–target distance a plane's disc reaches (the region's
/// box, not the disc, decides what is seen).
const PLANE_REACH: f64 = 1e5;

/// A surface waiting for its region.
struct Piece {
    kind: ir::ShapeKind,
    to_world: DMat4,
    flip: bool,
    solid: u32,
    bsdf: ir::Bsdf,
    media: ir::ShapeMedia,
    /// The member or an object around it has `no_shadow`.
    no_shadow: bool,
    span: crate::diag::Span,
}

#[derive(Default)]
struct Build {
    solids: Vec<ir::Solid>,
    pieces: Vec<Piece>,
}

impl Lowerer<'_> {
    /// Whether `obj` must be placed as a CSG region rather than as plain shapes.
    pub(super) fn is_region(obj: &Obj) -> bool {
        obj.inverse || !obj.clips.is_empty() || matches!(obj.kind, ObjKind::Csg { .. })
    }

    /// Places the region `obj` under the POV-space transform `parent`.
    pub(super) fn csg_region(
        &mut self,
        obj: &Obj,
        parent: DMat4,
        tex: Option<&Tex>,
        int: Option<&Int>,
        out: &mut Out,
    ) -> Result<()> {
        let mut b = Build::default();
        let Some(root) = self.csg_node(obj, parent, tex, int, false, true, &mut b, out)? else {
            return Ok(());
        };
        let region = Arc::new(ir::CsgRegion {
            solids: b.solids,
            root,
        });
        for p in b.pieces {
            out.shapes.push(ir::Shape {
                kind: ir::ShapeKind::Csg(ir::CsgPiece {
                    surface: Box::new(p.kind),
                    region: region.clone(),
                    solid: p.solid,
                }),
                to_world: p.to_world,
                flip_normals: p.flip,
                bsdf: Some(p.bsdf),
                emitter: None,
                media: p.media,
                no_shadow: p.no_shadow,
                id: None,
                span: p.span,
            });
        }
        Ok(())
    }

    /// The node of `obj` (`None` for a light), its solids and (with `surfaces`) its
    /// pieces added to `b`; `inverted` says whether an odd number of inversions is above.
    #[allow(clippy::too_many_arguments)]
    fn csg_node(
        &mut self,
        obj: &Obj,
        parent: DMat4,
        tex: Option<&Tex>,
        int: Option<&Int>,
        inverted: bool,
        surfaces: bool,
        b: &mut Build,
        out: &mut Out,
    ) -> Result<Option<ir::CsgNode>> {
        let tf = parent * obj.transform;
        let tex = obj.texture.as_ref().or(tex);
        // Media densities placed in POV's world (an inherited interior already is).
        let own_int = obj.interior.as_ref().map(|i| i.placed(parent));
        let int = own_int.as_ref().or(int);
        if DMat3::from_mat4(tf).determinant().abs() < 1e-300 {
            return Err(Diagnostic::at(
                &obj.span,
                "the transforms of this object are singular (they flatten it)",
            ));
        }
        let inverted = inverted ^ obj.inverse;
        let first_piece = b.pieces.len();
        let core = match &obj.kind {
            ObjKind::Light(l) => {
                self.light(l, tf, obj.span.clone(), out)?;
                // Its looks_like shape stands beside the region, as a shape of its own.
                self.looks_like(obj, parent, tex, int, out)?;
                return Ok(None);
            }
            ObjKind::Union(children) | ObjKind::Csg { children, .. } => {
                let op = match &obj.kind {
                    ObjKind::Csg { op, .. } => *op,
                    _ => ir::CsgOp::Union,
                };
                // De Morgan, as POV-Ray inverts a CSG: the members inverted, a union (or
                // merge) becomes an intersection and an intersection a merge.
                let op = match (op, inverted) {
                    (op, false) => op,
                    (ir::CsgOp::Intersection, true) => ir::CsgOp::Merge,
                    (_, true) => ir::CsgOp::Intersection,
                };
                let mut kids = Vec::with_capacity(children.len());
                for c in children {
                    if let Some(n) = self.csg_node(c, tf, tex, int, inverted, surfaces, b, out)? {
                        kids.push(n);
                    }
                }
                ir::CsgNode::Op { op, children: kids }
            }
            _ => self.csg_leaf(obj, tf, tex, int, inverted, surfaces, b, out),
        };
        // `no_shadow` on a CSG holds for all its members' surfaces, as in POV-Ray.
        if obj.no_shadow {
            for p in &mut b.pieces[first_piece..] {
                p.no_shadow = true;
            }
        }
        if obj.clips.is_empty() {
            return Ok(Some(core));
        }
        // Clips are solids without surfaces, untouched by the object's inversion.
        let mut kids = vec![core];
        for c in &obj.clips {
            if let Some(n) = self.csg_node(c, tf, None, None, false, false, b, out)? {
                kids.push(n);
            }
        }
        Ok(Some(ir::CsgNode::Op {
            op: ir::CsgOp::Intersection,
            children: kids,
        }))
    }

    /// A primitive's solid, and its surfaces as pieces.
    #[allow(clippy::too_many_arguments)]
    fn csg_leaf(
        &mut self,
        obj: &Obj,
        tf: DMat4,
        tex: Option<&Tex>,
        int: Option<&Int>,
        inverted: bool,
        surfaces: bool,
        b: &mut Build,
        out: &mut Out,
    ) -> ir::CsgNode {
        let rh = to_right_handed(tf);
        let (solid, placement, parts) = self.solid_and_surfaces(obj, rh, out);
        let index = b.solids.len() as u32;
        b.solids.push(ir::Solid {
            kind: solid,
            to_world: rh * placement,
        });
        if surfaces && !parts.is_empty() {
            let (bsdf, emitter) = self.bsdf_of(tex, int, &obj.span);
            let bsdf = match &obj.interior_texture {
                Some(inner) => {
                    self.with_interior_texture(bsdf, inner, DMat4::IDENTITY, int, &obj.span)
                }
                None => bsdf,
            };
            if emitter.is_some() {
                self.warn(
                    &obj.span,
                    "the glow (emission or ambient) of a CSG member is left out: spektral cannot sample light from a cut surface",
                );
                self.light_left_out(&obj.span, "the glow (emission or ambient) of a CSG member");
            }
            let media = match int.and_then(|i| i.media.clone()) {
                Some(m) => ir::ShapeMedia {
                    interior: Some(m),
                    exterior: self.atmosphere.clone().map(Box::new),
                },
                None => ir::ShapeMedia::default(),
            };
            let mirrored = DMat3::from_mat4(tf).determinant() < 0.0;
            for (mut kind, at) in parts {
                if let ir::ShapeKind::Mesh(m) = &mut kind {
                    if mirrored && m.normals.is_empty() {
                        for t in m.indices.chunks_mut(3) {
                            t.swap(1, 2);
                        }
                    }
                }
                b.pieces.push(Piece {
                    kind,
                    to_world: rh * at,
                    flip: inverted,
                    solid: index,
                    bsdf: bsdf.clone(),
                    media: media.clone(),
                    no_shadow: false,
                    span: obj.span.clone(),
                });
            }
        }
        ir::CsgNode::Solid { index, inverted }
    }

    /// A primitive's solid (kind and placement before the object's right-handed transform
    /// `rh`) and its surfaces (kind and placement each).
    fn solid_and_surfaces(
        &mut self,
        obj: &Obj,
        rh: DMat4,
        out: &Out,
    ) -> (ir::SolidKind, DMat4, Vec<(ir::ShapeKind, DMat4)>) {
        match &obj.kind {
            ObjKind::Sphere { .. } | ObjKind::Box { .. } => {
                let (kind, at, _) = obj.shape(rh, out.camera, out.target);
                let solid = match kind {
                    ir::ShapeKind::Sphere => ir::SolidKind::Sphere,
                    _ => ir::SolidKind::Cube,
                };
                (solid, at, vec![(kind, at)])
            }
            ObjKind::Plane { n, d } => {
                let n = flip_z(n.normalize());
                let at = DMat4::from_translation(n * *d) * tessellate::frame_z(n);
                let reach = PLANE_REACH * (out.target - out.camera).length().max(1.0)
                    / DMat3::from_mat4(rh).determinant().abs().cbrt();
                let disc = at * DMat4::from_scale(DVec3::new(reach, reach, 1.0));
                (
                    ir::SolidKind::HalfSpace,
                    at,
                    vec![(ir::ShapeKind::Disk, disc)],
                )
            }
            ObjKind::Disc { c, n, .. } => {
                let (c, n) = (flip_z(*c), flip_z(n.normalize()));
                let at = DMat4::from_translation(c) * tessellate::frame_z(n);
                let (kind, placement, _) = obj.shape(rh, out.camera, out.target);
                (ir::SolidKind::HalfSpace, at, vec![(kind, placement)])
            }
            ObjKind::Cylinder { a, b, r } => self.frustum_solid(obj, *a, *r, *b, *r),
            ObjKind::Cone { a, ra, b, rb } => self.frustum_solid(obj, *a, *ra, *b, *rb),
            &ObjKind::Torus { major, minor } => {
                let k = major * major - minor * minor;
                let r4 = 4.0 * major * major;
                let terms = vec![
                    ([4, 0, 0], 1.0),
                    ([0, 4, 0], 1.0),
                    ([0, 0, 4], 1.0),
                    ([2, 2, 0], 2.0),
                    ([2, 0, 2], 2.0),
                    ([0, 2, 2], 2.0),
                    ([2, 0, 0], 2.0 * k - r4),
                    ([0, 2, 0], 2.0 * k),
                    ([0, 0, 2], 2.0 * k - r4),
                    ([0, 0, 0], k * k),
                ];
                let (w, h) = ((major + minor) * 1.001, minor * 1.001);
                let imp = ir::Implicit {
                    surface: ir::ImplicitSurface::Polynomial { terms },
                    clips: vec![ir::Clip {
                        kind: ir::ClipKind::Cube,
                        to_clip: DMat4::from_scale(DVec3::new(1.0 / w, 1.0 / h, 1.0 / w)),
                    }],
                };
                (
                    ir::SolidKind::Implicit(imp.clone()),
                    DMat4::IDENTITY,
                    vec![(ir::ShapeKind::Implicit(imp), DMat4::IDENTITY)],
                )
            }
            ObjKind::Implicit { .. } => {
                let (kind, at, _) = obj.shape(rh, out.camera, out.target);
                let ir::ShapeKind::Implicit(imp) = &kind else {
                    unreachable!("an implicit object's shape is implicit")
                };
                (ir::SolidKind::Implicit(imp.clone()), at, vec![(kind, at)])
            }
            // A height field is an open surface here (no inside below it).
            ObjKind::Mesh { .. } | ObjKind::HeightField(_) => {
                let (kind, at, _) = obj.shape(rh, out.camera, out.target);
                let solid = match (&kind, obj.closed) {
                    (ir::ShapeKind::Mesh(m), true) => ir::SolidKind::Mesh(m.clone()),
                    _ => ir::SolidKind::Empty,
                };
                (solid, at, vec![(kind, at)])
            }
            ObjKind::Union(_) | ObjKind::Csg { .. } | ObjKind::Light(_) => {
                unreachable!("nodes, not leaves")
            }
        }
    }

    /// A cylinder or cone (POV coordinates): the frustum solid in the frame from `a` to
    /// `b`, a tube (a cone's as an implicit quadric) and its caps unless `open`.
    fn frustum_solid(
        &mut self,
        obj: &Obj,
        a: DVec3,
        ra: f64,
        b: DVec3,
        rb: f64,
    ) -> (ir::SolidKind, DMat4, Vec<(ir::ShapeKind, DMat4)>) {
        let (a, b) = (flip_z(a), flip_z(b));
        let axis = b - a;
        let len = axis.length();
        let w = axis / len;
        let frame = DMat4::from_translation(a) * tessellate::frame_z(w);
        let at = frame * DMat4::from_scale(DVec3::new(1.0, 1.0, len));
        let mut parts = Vec::new();
        if ra == rb {
            parts.push((
                ir::ShapeKind::Cylinder,
                frame * DMat4::from_scale(DVec3::new(ra, ra, len)),
            ));
        } else {
            // x² + y² − (ra + k·z)², k = rb − ra, within the frustum's box.
            let k = rb - ra;
            let m = ra.max(rb) * 1.001;
            let terms = vec![
                ([2, 0, 0], 1.0),
                ([0, 2, 0], 1.0),
                ([0, 0, 2], -k * k),
                ([0, 0, 1], -2.0 * ra * k),
                ([0, 0, 0], -ra * ra),
            ];
            parts.push((
                ir::ShapeKind::Implicit(ir::Implicit {
                    surface: ir::ImplicitSurface::Polynomial {
                        terms: terms.into_iter().filter(|t| t.1 != 0.0).collect(),
                    },
                    clips: vec![ir::Clip {
                        kind: ir::ClipKind::Cube,
                        to_clip: DMat4::from_scale(DVec3::new(1.0 / m, 1.0 / m, 2.0))
                            * DMat4::from_translation(DVec3::new(0.0, 0.0, -0.5)),
                    }],
                }),
                at,
            ));
        }
        if !obj.open {
            for (c, n, r) in [(a, -w, ra), (b, w, rb)] {
                if r > 0.0 {
                    parts.push((
                        ir::ShapeKind::Disk,
                        DMat4::from_translation(c)
                            * tessellate::frame_z(n)
                            * DMat4::from_scale(DVec3::new(r, r, 1.0)),
                    ));
                }
            }
        }
        (ir::SolidKind::Frustum { r0: ra, r1: rb }, at, parts)
    }
}
