//! POV-Ray's `isosurface`, lowered to the IR's implicit `Function` surface (solved per ray
//! by `geometry::isosurface`): the surface where the function reaches `threshold`
//! (default 0), inside where it is below, within `contained_by` (a box or sphere, default
//! POV-Ray's box {-1, 1}), closed by the container's faces unless `open`. Roots are sought
//! in steps bounded by `max_gradient` (default 1.1) and refined to `accuracy` (default
//! 0.001), as POV-Ray documents. The function is sampled over the container once, here: a
//! gradient above max_gradient is warned about (POV-Ray warns while it renders), as parts
//! of the surface may then be missed. `evaluate` (POV-Ray's adaptive gradient) is read and
//! left out with a warning (the given `max_gradient` is used); `max_trace` and
//! `all_intersections` are read (every crossing is found anyway).

use super::ast::{Isosurface, Pos};
use super::eval::{Ctx, Lowerer};
use super::object::ObjKind;
use crate::diag::Result;
use crate::ir;
use glam::DVec3;

/// Samples per container axis for the gradient check.
const GRADIENT_SAMPLES: usize = 24;

impl Lowerer<'_> {
    pub(super) fn isosurface(&mut self, ctx: &Ctx, pos: Pos, iso: &Isosurface) -> Result<ObjKind> {
        let value = |l: &mut Self, e: &Option<super::ast::Expr>, default: f64| match e {
            Some(e) => l.float(ctx, e),
            None => Ok(default),
        };
        let threshold = value(self, &iso.threshold, 0.0)?;
        let accuracy = value(self, &iso.accuracy, 0.001)?;
        let max_gradient = value(self, &iso.max_gradient, 1.1)?;
        for (what, v, e) in [
            ("accuracy", accuracy, &iso.accuracy),
            ("max_gradient", max_gradient, &iso.max_gradient),
        ] {
            if !(v > 0.0 && v.is_finite()) {
                let at = e.as_ref().map_or(pos, |e| e.pos);
                return Err(self.err(
                    ctx,
                    at,
                    format!("an isosurface's {what} must be a positive number, found {v}"),
                ));
            }
        }
        if !threshold.is_finite() {
            return Err(self.err(ctx, pos, "an isosurface's threshold must be finite"));
        }
        let mut clips = Vec::new();
        match &iso.container {
            None => clips.push(ir::Clip {
                kind: ir::ClipKind::Cube,
                to_clip: glam::DMat4::IDENTITY,
            }),
            Some(o) => {
                let c = self.object(ctx, o)?;
                let Some(c) =
                    c.filter(|c| matches!(c.kind, ObjKind::Box { .. } | ObjKind::Sphere { .. }))
                else {
                    return Err(self
                        .err(
                            ctx,
                            o.pos,
                            "an isosurface is contained by a box or a sphere",
                        )
                        .with_hint("contained_by { box { <-1, -1, -1>, <1, 1, 1> } }"));
                };
                self.clip_of(
                    ctx,
                    &c,
                    glam::DMat4::IDENTITY,
                    o.pos,
                    "contained_by",
                    &mut clips,
                )?;
            }
        }
        let container = clips[0].clone();
        if let Some(at) = iso.evaluate {
            let span = self.span(ctx, at);
            self.warn(
                &span,
                format!("`evaluate` (POV-Ray's adaptive max_gradient) is left out: the isosurface is searched with max_gradient {max_gradient}"),
            );
        }
        if let Some(g) = sampled_gradient(&iso.function, &container) {
            if g > max_gradient {
                let span = self.span(ctx, iso.function_pos);
                self.warn(
                    &span,
                    format!("this isosurface's function reaches a gradient of {g:.3}, above its max_gradient {max_gradient}: parts of the surface may be missed (POV-Ray warns too)"),
                );
            }
        }
        Ok(ObjKind::Implicit {
            surface: ir::ImplicitSurface::Function {
                function: iso.function.clone(),
                threshold,
                max_gradient,
                accuracy,
                container,
                open: iso.open,
            },
            clips,
        })
    }
}

/// The largest gradient of `f` seen between neighbours of a grid over the container's box
/// (finite differences along each axis), `None` when nothing finite is seen.
fn sampled_gradient(f: &crate::pattern::function::Function, container: &ir::Clip) -> Option<f64> {
    let to_local = container.to_clip.inverse();
    let n = GRADIENT_SAMPLES;
    let at = |i: usize, j: usize, k: usize| {
        let u = |a: usize| -1.0 + 2.0 * a as f64 / (n - 1) as f64;
        to_local.transform_point3(DVec3::new(u(i), u(j), u(k)))
    };
    let mut grid = vec![f64::NAN; n * n * n];
    let mut pts = vec![DVec3::ZERO; n * n * n];
    for i in 0..n {
        for j in 0..n {
            for k in 0..n {
                let p = at(i, j, k);
                pts[(i * n + j) * n + k] = p;
                grid[(i * n + j) * n + k] = f.at(p);
            }
        }
    }
    let mut best: Option<f64> = None;
    for i in 0..n {
        for j in 0..n {
            for k in 0..n {
                let a = (i * n + j) * n + k;
                for b in [
                    (i + 1 < n).then(|| ((i + 1) * n + j) * n + k),
                    (j + 1 < n).then(|| (i * n + j + 1) * n + k),
                    (k + 1 < n).then(|| (i * n + j) * n + k + 1),
                ]
                .into_iter()
                .flatten()
                {
                    let g = (grid[b] - grid[a]).abs() / (pts[b] - pts[a]).length();
                    if g.is_finite() {
                        best = Some(best.map_or(g, |m: f64| m.max(g)));
                    }
                }
            }
        }
    }
    best
}
