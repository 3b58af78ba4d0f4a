//! Reconstruction filter plugins: `box`, `tent`, `gaussian`, `mitchell` (B, C),
//! `catmullrom` (Mitchell with B = 0, C = ½) and `lanczos` (lobes), as Mitsuba 3.9.1
//! reads them. Mitsuba's filters have no other parameters: `mitchell` and `catmullrom`
//! always reach 2 px, `lanczos` its number of lobes, `gaussian` 4 stddev.

use super::defaults::{BOX_RADIUS, DEFAULT_GAUSSIAN_STDDEV, DEFAULT_TENT_RADIUS};
use super::props::Props;
use super::scene::Reader;
use super::write::{Writer, fmt_f64};
use crate::diag::{Diagnostic, Result, Span};
use crate::ir::Filter;
use crate::raster::MAX_FILTER_RADIUS;

/// The filter types spektral reads, by XML name.
pub(crate) const PLUGINS: &[(&str, Reader<Filter>)] = &[
    ("box", |p, _| rfilter(p, "box")),
    ("tent", |p, _| rfilter(p, "tent")),
    ("gaussian", |p, _| rfilter(p, "gaussian")),
    ("mitchell", |p, _| rfilter(p, "mitchell")),
    ("catmullrom", |p, _| rfilter(p, "catmullrom")),
    ("lanczos", |p, _| rfilter(p, "lanczos")),
];

/// Mitsuba's Mitchell–Netravali default B and C.
const MITCHELL_DEFAULT: f64 = 1.0 / 3.0;
/// Catmull–Rom as Mitsuba's `catmullrom` sets it.
const CATMULL_ROM: (f64, f64) = (0.0, 0.5);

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
        "mitchell" => {
            let b = props.float("B")?.map_or(MITCHELL_DEFAULT, |(v, _)| v);
            let c = props.float("C")?.map_or(MITCHELL_DEFAULT, |(v, _)| v);
            props.finish(&["B", "C"])?;
            Filter::Mitchell { b, c }
        }
        "catmullrom" => {
            props.finish(&[])?;
            Filter::Mitchell {
                b: CATMULL_ROM.0,
                c: CATMULL_ROM.1,
            }
        }
        "lanczos" => {
            let lobes = props.int_in("lobes", 3, 1, i32::MAX as i64)? as u32;
            props.finish(&["lobes"])?;
            Filter::Lanczos { lobes }
        }
        _ => unreachable!(),
    };
    if f.radius() > MAX_FILTER_RADIUS {
        return Err(Diagnostic::at(
            &props.span,
            format!(
                "{}: a radius of {} px is wider than spektral's widest filter ({MAX_FILTER_RADIUS} px)",
                props.what,
                fmt_f64(f.radius())
            ),
        )
        .with_hint("Mitsuba accepts it; a filter this wide blurs the image beyond use"));
    }
    Ok(f)
}

// ---------------------------------------------------------------------------------------------
// Writing.

impl Writer<'_> {
    /// The film's reconstruction filter (`span`, the sensor's, where its errors point).
    pub(crate) fn rfilter(&mut self, filter: Filter, span: &Span) -> Result<()> {
        match filter {
            Filter::Box { radius } => {
                if radius != BOX_RADIUS {
                    let r = self.num(radius, span, "the box filter's radius")?;
                    self.note(
                        span,
                        format!("box filter radius {r} px written as Mitsuba's box, whose radius is always 0.5 px"),
                    );
                }
                self.line("<rfilter type=\"box\"/>");
            }
            Filter::Tent { radius } => {
                self.open("<rfilter type=\"tent\">");
                self.float("radius", radius, span, "the tent filter's radius")?;
                self.close("rfilter");
            }
            Filter::Gaussian { stddev, radius } => {
                let sd = self.num(stddev, span, "the gaussian filter's stddev")?;
                if radius != 4.0 * stddev {
                    let r = self.num(radius, span, "the gaussian filter's radius")?;
                    self.note(
                        span,
                        format!(
                            "gaussian filter radius {r} px: Mitsuba always cuts its gaussian at 4 stddev = {} px",
                            fmt_f64(4.0 * stddev)
                        ),
                    );
                }
                self.open("<rfilter type=\"gaussian\">");
                self.line(&format!("<float name=\"stddev\" value=\"{sd}\"/>"));
                self.close("rfilter");
            }
            Filter::Mitchell { b, c } if (b, c) == CATMULL_ROM => {
                self.line("<rfilter type=\"catmullrom\"/>");
            }
            Filter::Mitchell { b, c } => {
                self.open("<rfilter type=\"mitchell\">");
                self.float("B", b, span, "the mitchell filter's B")?;
                self.float("C", c, span, "the mitchell filter's C")?;
                self.close("rfilter");
            }
            Filter::Lanczos { lobes } => {
                self.open("<rfilter type=\"lanczos\">");
                self.line(&format!("<integer name=\"lobes\" value=\"{lobes}\"/>"));
                self.close("rfilter");
            }
        }
        Ok(())
    }
}
