//! Mitsuba's `mask` BSDF, both directions: `read` turns `<bsdf type="mask">` into
//! `ir::Bsdf::Mask`, `write` turns that back into XML.
//!
//! Parameters: opacity (float or texture), one nested BSDF (the transparent part is a null
//! pass-through; shadow rays stop at it, as in Mitsuba's path).
//!
//! Not supported: nothing (no parameter of it is refused).
//!
//! Reference scenes: golden/mask. (README.md, the plugin table, row `bsdf | mask`.)

use super::super::props::Props;
use super::super::write::{Use, Writer};
use super::common::nested_bsdf;
use crate::diag::{Result, Span};
use crate::ir::Bsdf;

/// Reads `<bsdf type="mask">`.
pub(crate) fn read(props: &Props) -> Result<Bsdf> {
    let opacity = props.float_or_texture("opacity", 0.5)?;
    let nested = nested_bsdf(props)?;
    props.finish(&["opacity", "a bsdf"])?;
    Ok(Bsdf::Mask {
        opacity,
        nested: Box::new(nested),
    })
}

/// Writes `ir::Bsdf::Mask` as `<bsdf type="mask">`.
pub(crate) fn write(w: &mut Writer, b: &Bsdf, span: &Span) -> Result<()> {
    let Bsdf::Mask { opacity, nested } = b else {
        unreachable!("dispatched by variant")
    };
    w.open_bsdf(b);
    w.spectrum("opacity", opacity, Use::Unbounded, span)?;
    super::write(w, nested, span)?;
    w.close("bsdf");
    Ok(())
}
