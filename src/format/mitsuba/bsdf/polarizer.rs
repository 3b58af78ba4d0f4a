//! Mitsuba's `polarizer` BSDF, both directions: `read` turns `<bsdf type="polarizer">` into
//! `ir::Bsdf::Polarizer`, `write` turns that back into XML.
//!
//! Parameters: theta (float or uniform spectrum), transmittance, polarizing; on any shape
//! (the absorbing axis is the surface's V turned by θ within the sheet, U being the shading
//! frame's first axis: ∂p/∂u made perpendicular to the normal, as Mitsuba's frame; seen obliquely the
//! light is analysed across its projection, the tilted-sheet model of Korger et al. 2013 that
//! Mitsuba 3.9.1 uses, so crossed sheets leak off the normal); Malus's law and the oblique
//! closed form are tests (tests/polarization.rs).
//!
//! Not supported (an error naming it): theta as a texture.
//!
//! Reference scenes: golden/polarized-crossed golden/polarized-shapes. (README.md, the plugin table, row `bsdf |
//! polarizer`.)

use super::super::props::{Props, SpecUse};
use super::super::write::Writer;
use crate::diag::{Result, Span};
use crate::ir::Bsdf;

/// Reads `<bsdf type="polarizer">`.
pub(crate) fn read(props: &Props) -> Result<Bsdf> {
    let theta = props.angle("theta", 0.0)?;
    let transmittance = props.spectrum_or_texture("transmittance", 1.0, SpecUse::Reflectance)?;
    let polarizing = props.boolean("polarizing", true)?;
    props.finish(&["theta", "transmittance", "polarizing"])?;
    Ok(Bsdf::Polarizer {
        theta,
        transmittance,
        polarizing,
    })
}

/// Writes `ir::Bsdf::Polarizer` as `<bsdf type="polarizer">`.
pub(crate) fn write(w: &mut Writer, b: &Bsdf, span: &Span) -> Result<()> {
    let Bsdf::Polarizer {
        theta,
        transmittance,
        polarizing,
    } = b
    else {
        unreachable!("dispatched by variant")
    };
    w.open_bsdf(b);
    let t = w.nums(&[*theta], "", span, "the polarizer's theta")?;
    w.line(&format!("<float name=\"theta\" value=\"{t}\"/>"));
    w.spectrum_unless_one("transmittance", transmittance, span)?;
    if !polarizing {
        w.line("<boolean name=\"polarizing\" value=\"false\"/>");
    }
    w.close("bsdf");
    Ok(())
}
