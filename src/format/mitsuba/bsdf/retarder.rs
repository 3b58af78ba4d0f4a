//! Mitsuba's `retarder` BSDF, both directions: `read` turns `<bsdf type="retarder">` into
//! `ir::Bsdf::Retarder`, `write` turns that back into XML.
//!
//! Parameters: theta, delta, transmittance; on any shape (the fast axis at θ = 0 is the
//! shading frame's first axis: ∂p/∂u made perpendicular to the normal, as Mitsuba's frame).
//!
//! Not supported (an error naming it): textured theta/delta.
//!
//! Reference scenes: golden/polarized-crossed golden/polarized-shapes. (README.md, the plugin table, row `bsdf |
//! retarder`.)

use super::super::props::{Props, SpecUse};
use super::super::write::Writer;
use crate::diag::{Result, Span};
use crate::ir::Bsdf;

/// Reads `<bsdf type="retarder">`.
pub(crate) fn read(props: &Props) -> Result<Bsdf> {
    let theta = props.angle("theta", 0.0)?;
    let delta = props.angle("delta", 90.0)?;
    let transmittance = props.spectrum_or_texture("transmittance", 1.0, SpecUse::Reflectance)?;
    props.finish(&["theta", "delta", "transmittance"])?;
    Ok(Bsdf::Retarder {
        theta,
        delta,
        transmittance,
    })
}

/// Writes `ir::Bsdf::Retarder` as `<bsdf type="retarder">`.
pub(crate) fn write(w: &mut Writer, b: &Bsdf, span: &Span) -> Result<()> {
    let Bsdf::Retarder {
        theta,
        delta,
        transmittance,
    } = b
    else {
        unreachable!("dispatched by variant")
    };
    w.open_bsdf(b);
    let t = w.nums(&[*theta], "", span, "the retarder's theta")?;
    w.line(&format!("<float name=\"theta\" value=\"{t}\"/>"));
    let d = w.nums(&[*delta], "", span, "the retarder's delta")?;
    w.line(&format!("<float name=\"delta\" value=\"{d}\"/>"));
    w.spectrum_unless_one("transmittance", transmittance, span)?;
    w.close("bsdf");
    Ok(())
}
