//! POV-Ray's `julia_fractal` read into `ir::JuliaFractal` (the set and how it is traced:
//! `geometry/julia.rs`), with POV-Ray's defaults and checks: the algebra `quaternion`
//! (or `hypercomplex`), the function `sqr` (quaternions take `sqr` and `cube` only),
//! `max_iteration` 20 (below 1 is 1), `precision` 20 (below 1 is 1), `slice <0, 0, 0, 1>, 0`
//! (normalized; zero, or zero in its fourth component, is an error). The hypercomplex
//! transcendental functions, `reciprocal` and `pwr` are refused with a located error.

use super::ast::*;
use super::eval::{Ctx, Lowerer, Num};
use super::object::ObjKind;
use crate::diag::Result;
use crate::ir;
use glam::DMat4;

impl Lowerer<'_> {
    #[allow(clippy::too_many_arguments)]
    pub(super) fn julia_fractal(
        &mut self,
        ctx: &Ctx,
        c: &Expr,
        algebra: &str,
        function: (&str, Pos),
        max_iteration: Option<&Expr>,
        precision: Option<&Expr>,
        slice: Option<&(Expr, Expr)>,
    ) -> Result<ObjKind> {
        let c = self.vec4(ctx, c, "the Julia parameter")?;
        let hypercomplex = algebra == "hypercomplex";
        let cube = match function.0 {
            "sqr" => false,
            "cube" => true,
            f if !hypercomplex => {
                return Err(self
                    .err(ctx, function.1, format!("julia_fractal: quaternions support only sqr and cube, found `{f}` (POV-Ray refuses it too)"))
                    .with_hint("write `hypercomplex` before the function, or use sqr or cube"));
            }
            f => {
                return Err(self
                    .err(ctx, function.1, format!("julia_fractal: the hypercomplex function `{f}` is not in spektral's POV subset (sqr and cube are)"))
                    .with_hint("use sqr or cube"));
            }
        };
        let max_iteration = match max_iteration {
            Some(e) => {
                let n = self.float(ctx, e)?.floor();
                if n > 100_000.0 {
                    return Err(self.err(
                        ctx,
                        e.pos,
                        format!("julia_fractal: max_iteration {n} is more than spektral iterates (100000)"),
                    ));
                }
                n.max(1.0) as u32
            }
            None => 20,
        };
        let precision = match precision {
            Some(e) => self.float(ctx, e)?.max(1.0),
            None => 20.0,
        };
        let (slice, slice_distance) = match slice {
            Some((n, d)) => {
                let v = self.vec4(ctx, n, "the slice's normal")?;
                let len = v.iter().map(|x| x * x).sum::<f64>().sqrt();
                if len == 0.0 {
                    return Err(self.err(ctx, n.pos, "julia_fractal: the slice vector is zero"));
                }
                if (v[3] / len).abs() < crate::geometry::julia::SLICE_EPSILON {
                    return Err(self
                        .err(ctx, n.pos, "julia_fractal: the slice's fourth (t) component is zero (POV-Ray refuses it too)")
                        .with_hint("slice <0, 0, 0, 1>, 0 is the x-y-z space"));
                }
                (v, self.float(ctx, d)?)
            }
            None => ([0.0, 0.0, 0.0, 1.0], 0.0),
        };
        Ok(ObjKind::Implicit {
            surface: ir::ImplicitSurface::Julia(ir::JuliaFractal {
                c,
                hypercomplex,
                cube,
                max_iteration,
                precision,
                slice,
                slice_distance,
                to_fractal: DMat4::IDENTITY,
            }),
            clips: Vec::new(),
        })
    }

    /// A 4-D vector; a float fills all four, a shorter vector is padded with zeros (as
    /// POV-Ray promotes vectors).
    fn vec4(&mut self, ctx: &Ctx, e: &Expr, what: &str) -> Result<[f64; 4]> {
        Ok(match self.eval(ctx, e)? {
            Num::F(f) => [f; 4],
            Num::V(v) if v.len() <= 4 => std::array::from_fn(|k| v.get(k).copied().unwrap_or(0.0)),
            Num::V(v) => {
                return Err(self.err(
                    ctx,
                    e.pos,
                    format!(
                        "julia_fractal: {what} is a 4-D vector, found {} components",
                        v.len()
                    ),
                ));
            }
        })
    }
}
