//! Mitsuba's `circular` BSDF, both directions: `read` turns `<bsdf type="circular">` into
//! `ir::Bsdf::Circular`, `write` turns that back into XML.
//!
//! An ideal circular polarizer sheet: light passes straight through (a null interaction)
//! and leaves right-handed circularly polarized (or left-handed with left_handed true),
//! with half its unpolarized intensity times transmittance. It has no axis (the element is
//! rotation invariant), so it works on any shape. In unpolarized renders it is a clear sheet
//! passing half the light, as in Mitsuba's unpolarized variants.
//!
//! Parameters: transmittance (spectrum or texture, default 1), left_handed (default false).
//!
//! Not supported: nothing (no parameter of it is refused).
//!
//! Reference scenes: golden/polarized-circular. (README.md, the plugin table, row `bsdf |
//! circular`.)

use super::super::props::{Props, SpecUse};
use super::super::write::Writer;
use crate::diag::{Result, Span};
use crate::ir::Bsdf;

/// Reads `<bsdf type="circular">`.
pub(crate) fn read(props: &Props) -> Result<Bsdf> {
    let transmittance = props.spectrum_or_texture("transmittance", 1.0, SpecUse::Reflectance)?;
    let left_handed = props.boolean("left_handed", false)?;
    props.finish(&["transmittance", "left_handed"])?;
    Ok(Bsdf::Circular {
        transmittance,
        left_handed,
    })
}

/// Writes `ir::Bsdf::Circular` as `<bsdf type="circular">`.
pub(crate) fn write(w: &mut Writer, b: &Bsdf, span: &Span) -> Result<()> {
    let Bsdf::Circular {
        transmittance,
        left_handed,
    } = b
    else {
        unreachable!("dispatched by variant")
    };
    w.open_bsdf(b);
    if *left_handed || w.opts.explicit_defaults {
        w.line(&format!(
            "<boolean name=\"left_handed\" value=\"{left_handed}\"/>"
        ));
    }
    w.spectrum_unless_one("transmittance", transmittance, span)?;
    w.close("bsdf");
    Ok(())
}
