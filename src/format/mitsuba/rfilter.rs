//! Reconstruction filter plugins: `box`, `tent`, `gaussian`.

use super::defaults::{BOX_RADIUS, DEFAULT_GAUSSIAN_STDDEV, DEFAULT_TENT_RADIUS};
use super::props::Props;
use super::scene::Reader;
use super::write::{Writer, fmt_f64};
use crate::diag::{Result, Span};
use crate::ir::Filter;

/// The filter types spektral reads, by XML name.
pub(crate) const PLUGINS: &[(&str, Reader<Filter>)] = &[
    ("box", |p, _| rfilter(p, "box")),
    ("tent", |p, _| rfilter(p, "tent")),
    ("gaussian", |p, _| rfilter(p, "gaussian")),
];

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
        _ => unreachable!(),
    };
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
        }
        Ok(())
    }
}
