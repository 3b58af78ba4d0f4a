//! POV-Ray's implicit shapes — `quadric`, `cubic`, `quartic`, `poly`, `superellipsoid` —
//! and the `clipped_by` / `bounded_by` regions that cut them, lowered to the IR's
//! `ShapeKind::Implicit` (solved as true ray intersections by `geometry::implicit`).
//!
//! - `poly { n, <c…> }` lists the (n+1)(n+2)(n+3)/6 coefficients of x^i·y^j·z^k for i from n
//!   down to 0, j from n − i down to 0, k from n − i − j down to 0 (POV-Ray's order);
//!   `cubic { <20> }` and `quartic { <35> }` are `poly` of order 3 and 4.
//! - `quadric { <A,B,C>, <D,E,F>, <G,H,I>, J }`: A·x² + B·y² + C·z² + D·xy + E·xz + F·yz +
//!   G·x + H·y + I·z + J.
//! - `superellipsoid { <e, n> }`: (|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n) − 1 within the
//!   unit cube.
//! - Inside is where the function is negative. `clipped_by` and (on these shapes, which
//!   POV-Ray's documentation asks to bound) `bounded_by` keep the surface inside spheres,
//!   boxes and planes' half-spaces, given in the object's space where they are written and
//!   moved by the transforms after them. A polynomial with neither is unbounded, as in
//!   POV-Ray: it is clipped to a cube 100 camera–target distances around the camera.

use super::ast::*;
use super::eval::{Ctx, Lowerer};
use super::object::{Obj, ObjKind};
use crate::diag::Result;
use crate::geometry::tessellate;
use crate::ir;
use glam::{DMat3, DMat4, DVec3};

/// POV-Ray's term order of a polynomial of order `n`.
pub(super) fn pov_terms(n: u8) -> Vec<[u8; 3]> {
    let mut out = Vec::new();
    for i in (0..=n).rev() {
        for j in (0..=n - i).rev() {
            for k in (0..=n - i - j).rev() {
                out.push([i, j, k]);
            }
        }
    }
    out
}

/// How far an unclipped polynomial reaches around the camera, in camera–target distances:
/// far enough to look infinite, near enough that the polynomial along a ray keeps its
/// digits (its coefficients grow as the segment's length to the degree).
const UNBOUNDED_REACH: f64 = 100.0;

/// The highest `poly` order read (POV-Ray's own limit).
const MAX_ORDER: u8 = 15;

impl Lowerer<'_> {
    /// The arguments of an implicit shape, already counted by `primitive`.
    pub(super) fn implicit_primitive(
        &mut self,
        ctx: &Ctx,
        pos: Pos,
        name: &str,
        args: &[Expr],
    ) -> Result<ObjKind> {
        let surface = match name {
            "superellipsoid" => {
                let v = self.eval(ctx, &args[0])?;
                let en = match v {
                    super::eval::Num::V(v) if v.len() >= 2 => [v[0], v[1]],
                    _ => {
                        return Err(self.err(
                            ctx,
                            args[0].pos,
                            "superellipsoid takes one vector <e, n> of its two exponents",
                        ));
                    }
                };
                for (k, what) in ["e (east-west)", "n (north-south)"].iter().enumerate() {
                    if !(en[k] > 0.0) {
                        return Err(self.err(
                            ctx,
                            args[0].pos,
                            format!(
                                "superellipsoid: the exponent {what} must be positive, found {}",
                                en[k]
                            ),
                        ));
                    }
                }
                ir::ImplicitSurface::Superellipsoid { e: en[0], n: en[1] }
            }
            "quadric" => {
                let a = self.vec3(ctx, &args[0])?;
                let d = self.vec3(ctx, &args[1])?;
                let g = self.vec3(ctx, &args[2])?;
                let j = self.float(ctx, &args[3])?;
                let terms = [
                    ([2, 0, 0], a.x),
                    ([0, 2, 0], a.y),
                    ([0, 0, 2], a.z),
                    ([1, 1, 0], d.x),
                    ([1, 0, 1], d.y),
                    ([0, 1, 1], d.z),
                    ([1, 0, 0], g.x),
                    ([0, 1, 0], g.y),
                    ([0, 0, 1], g.z),
                    ([0, 0, 0], j),
                ];
                polynomial(terms.into_iter())
            }
            _ => {
                let (order, coeffs) = match name {
                    "cubic" => (3.0, &args[0]),
                    "quartic" => (4.0, &args[0]),
                    _ => (self.float(ctx, &args[0])?, &args[1]),
                };
                if !(2.0..=MAX_ORDER as f64).contains(&order) || order.fract() != 0.0 {
                    return Err(self.err(
                        ctx,
                        args[0].pos,
                        format!("poly: the order must be a whole number from 2 to {MAX_ORDER}, found {order}"),
                    ));
                }
                let order = order as u8;
                // A long vector is read component by component (as `matrix` is): values
                // hold at most five.
                let c = match &coeffs.kind {
                    ExprKind::Vector(comps) => {
                        let mut c = Vec::with_capacity(comps.len());
                        for e in comps {
                            c.push(self.float(ctx, e)?);
                        }
                        c
                    }
                    _ => match self.eval(ctx, coeffs)? {
                        super::eval::Num::V(v) => v,
                        super::eval::Num::F(f) => vec![f],
                    },
                };
                let exps = pov_terms(order);
                if c.len() != exps.len() {
                    return Err(self
                        .err(
                            ctx,
                            coeffs.pos,
                            format!(
                                "{name} of order {order} takes {} coefficients, found {}",
                                exps.len(),
                                c.len()
                            ),
                        )
                        .with_hint("POV-Ray's order: x^i·y^j·z^k for i, j, k each counting down"));
                }
                polynomial(exps.into_iter().zip(c))
            }
        };
        if let ir::ImplicitSurface::Polynomial { terms } = &surface {
            if terms.is_empty() {
                return Err(self.err(ctx, pos, format!("{name}: every coefficient is zero")));
            }
        }
        Ok(ObjKind::Implicit {
            surface,
            clips: Vec::new(),
        })
    }

    /// `clipped_by { … }` or `bounded_by { … }` on an implicit shape: each object becomes a
    /// clip region of the shape's own space (where `obj.transform` has placed it so far).
    pub(super) fn clip_regions(
        &mut self,
        ctx: &Ctx,
        obj: &mut Obj,
        p: &Prop,
        objects: &[Object],
    ) -> Result<()> {
        let so_far = obj.transform;
        let mut regions = Vec::new();
        for o in objects {
            let Some(c) = self.object(ctx, o)? else {
                continue;
            };
            self.clip_of(ctx, &c, so_far, o.pos, &p.name, &mut regions)?;
        }
        if let ObjKind::Implicit { clips, .. } = &mut obj.kind {
            clips.extend(regions);
        }
        Ok(())
    }

    pub(super) fn clip_of(
        &mut self,
        ctx: &Ctx,
        c: &Obj,
        so_far: DMat4,
        pos: Pos,
        what: &str,
        out: &mut Vec<ir::Clip>,
    ) -> Result<()> {
        // The region's unit shape → the object's space at this point.
        let (kind, unit_to_obj) = match &c.kind {
            ObjKind::Sphere { c: centre, r } => (
                ir::ClipKind::Sphere,
                DMat4::from_translation(*centre) * DMat4::from_scale(DVec3::splat(*r)),
            ),
            ObjKind::Box { a, b } => (
                ir::ClipKind::Cube,
                DMat4::from_translation((*a + *b) * 0.5)
                    * DMat4::from_scale(((*b - *a) * 0.5).abs()),
            ),
            ObjKind::Plane { n, d } => {
                let n = n.normalize();
                (
                    ir::ClipKind::HalfSpace,
                    DMat4::from_translation(n * *d) * tessellate::frame_z(n),
                )
            }
            ObjKind::Union(kids) if kids.len() == 1 => {
                let mut k = kids[0].clone();
                k.transform = c.transform * k.transform;
                return self.clip_of(ctx, &k, so_far, pos, what, out);
            }
            ObjKind::Implicit { .. } => {
                return Err(self
                    .err(ctx, pos, format!("`{what}` by an implicit surface: spektral clips by spheres, boxes and planes"))
                    .with_hint("clip by a box or sphere around the part to keep"));
            }
            _ => {
                return Err(self
                    .err(
                        ctx,
                        pos,
                        format!(
                            "`{what}` by this object: spektral clips by spheres, boxes and planes"
                        ),
                    )
                    .with_hint("clip by a box or sphere around the part to keep"));
            }
        };
        let m = c.transform * unit_to_obj;
        if DMat3::from_mat4(m).determinant().abs() < 1e-300 {
            return Err(self.err(ctx, pos, format!("the `{what}` object is flat")));
        }
        out.push(ir::Clip {
            kind,
            to_clip: m.inverse() * so_far,
        });
        Ok(())
    }
}

/// The non-zero terms of a polynomial.
fn polynomial(terms: impl Iterator<Item = ([u8; 3], f64)>) -> ir::ImplicitSurface {
    ir::ImplicitSurface::Polynomial {
        terms: terms.filter(|(_, c)| *c != 0.0).collect(),
    }
}

/// The IR shape of an implicit surface given in POV's left-handed local space: the z
/// flip F applied to the function (odd powers of z change sign) and to each clip; a
/// polynomial with no clip is given a cube of `UNBOUNDED_REACH` camera–target distances around the
/// camera (`rh`: the object's right-handed transform; `camera`, `target` right-handed).
pub(super) fn implicit_shape(
    surface: &ir::ImplicitSurface,
    clips: &[ir::Clip],
    rh: DMat4,
    camera: DVec3,
    target: DVec3,
) -> ir::ShapeKind {
    let f = DMat4::from_scale(DVec3::new(1.0, 1.0, -1.0));
    let surface = match surface {
        ir::ImplicitSurface::Polynomial { terms } => ir::ImplicitSurface::Polynomial {
            terms: terms
                .iter()
                .map(|&(e, c)| (e, if e[2] % 2 == 1 { -c } else { c }))
                .collect(),
        },
        ir::ImplicitSurface::Blob {
            threshold,
            components,
        } => ir::ImplicitSurface::Blob {
            threshold: *threshold,
            components: components
                .iter()
                .map(|c| ir::BlobComponent {
                    to_unit: c.to_unit * f,
                    ..c.clone()
                })
                .collect(),
        },
        ir::ImplicitSurface::Function {
            function,
            threshold,
            max_gradient,
            accuracy,
            container,
            open,
        } => {
            use crate::pattern::function::{Function, Node};
            // f(F p): the function called with z negated.
            let flipped = Function {
                arity: 3,
                body: Node::Call(
                    function.clone(),
                    vec![
                        Node::Arg(0),
                        Node::Arg(1),
                        Node::Neg(Box::new(Node::Arg(2))),
                    ],
                ),
                depth: function.depth + 2,
            };
            ir::ImplicitSurface::Function {
                function: std::sync::Arc::new(flipped),
                threshold: *threshold,
                max_gradient: *max_gradient,
                accuracy: *accuracy,
                container: ir::Clip {
                    kind: container.kind,
                    to_clip: container.to_clip * f,
                },
                open: *open,
            }
        }
        // The fractal is evaluated at F p.
        ir::ImplicitSurface::Julia(j) => ir::ImplicitSurface::Julia(ir::JuliaFractal {
            to_fractal: j.to_fractal * f,
            ..j.clone()
        }),
        s => s.clone(),
    };
    let mut clips: Vec<ir::Clip> = clips
        .iter()
        .map(|c| ir::Clip {
            kind: c.kind,
            to_clip: c.to_clip * f,
        })
        .collect();
    let bounded = clips.iter().any(|c| c.kind != ir::ClipKind::HalfSpace);
    if matches!(surface, ir::ImplicitSurface::Polynomial { .. }) && !bounded {
        let half = UNBOUNDED_REACH * (target - camera).length().max(1.0);
        let around = DMat4::from_translation(camera) * DMat4::from_scale(DVec3::splat(half));
        clips.push(ir::Clip {
            kind: ir::ClipKind::Cube,
            to_clip: around.inverse() * rh,
        });
    }
    ir::ShapeKind::Implicit(ir::Implicit { surface, clips })
}
