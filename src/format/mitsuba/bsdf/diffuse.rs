//! Mitsuba's `diffuse` BSDF, both directions: `read` turns `<bsdf type="diffuse">` into
//! `ir::Bsdf::Diffuse`, `write` turns that back into XML.
//!
//! Parameters: reflectance.
//!
//! Not supported: nothing (no parameter of it is refused).
//!
//! Reference scenes: golden/diffuse-rgb-spheres, golden/diffuse-spectrum. (README.md, the
//! plugin table, row `bsdf | diffuse`.)

use super::super::defaults::DEFAULT_DIFFUSE_REFLECTANCE;
use super::super::props::{Props, SpecUse};
use super::super::write::{Use, Writer};
use crate::diag::{Result, Span};
use crate::ir::Bsdf;

/// Reads `<bsdf type="diffuse">`.
pub(crate) fn read(props: &Props) -> Result<Bsdf> {
    let reflectance = props.spectrum_or_texture(
        "reflectance",
        DEFAULT_DIFFUSE_REFLECTANCE,
        SpecUse::Reflectance,
    )?;
    props.finish(&["reflectance"])?;
    Ok(Bsdf::Diffuse { reflectance })
}

/// Writes `ir::Bsdf::Diffuse` as `<bsdf type="diffuse">`.
pub(crate) fn write(w: &mut Writer, b: &Bsdf, span: &Span) -> Result<()> {
    let Bsdf::Diffuse { reflectance } = b else {
        unreachable!("dispatched by variant")
    };
    w.open_bsdf(b);
    w.spectrum("reflectance", reflectance, Use::Reflectance, span)?;
    w.close("bsdf");
    Ok(())
}
