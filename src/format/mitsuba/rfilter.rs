//! Reconstruction filter plugins: `box`, `tent`, `gaussian`.

use super::defaults::{BOX_RADIUS, DEFAULT_GAUSSIAN_STDDEV, DEFAULT_TENT_RADIUS};
use super::props::Props;
use super::scene::Reader;
use crate::diag::Result;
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
