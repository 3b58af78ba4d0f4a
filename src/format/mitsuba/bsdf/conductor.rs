//! Mitsuba's `conductor` BSDF, both directions: `read` turns `<bsdf type="conductor">` into
//! `ir::Bsdf::Conductor`, `write` turns that back into XML.
//!
//! Parameters: material (Mitsuba's 71 presets), eta, k, specular_reflectance (eta, k and
//! specular_reflectance spectra or textures).
//!
//! Not supported: nothing (no parameter of it is refused).
//!
//! Reference scenes: golden/conductor-presets, golden/conductor-etak,
//! golden/textured-conductor. (README.md, the plugin
//! table, row `bsdf | conductor`.)

use super::super::props::{Props, SpecUse};
use super::super::write::Writer;
use super::common::conductor_ior;
use crate::diag::{Result, Span};
use crate::ir::Bsdf;

/// Reads `<bsdf type="conductor">`.
pub(crate) fn read(props: &Props) -> Result<Bsdf> {
    let (ior, explicit) = conductor_ior(props)?;
    let specular_reflectance =
        props.spectrum_or_texture("specular_reflectance", 1.0, SpecUse::Reflectance)?;
    let reads: &[&str] = if explicit {
        &["material", "eta", "k", "specular_reflectance"]
    } else {
        &["material", "specular_reflectance"]
    };
    props.finish(reads)?;
    Ok(Bsdf::Conductor {
        ior,
        specular_reflectance,
    })
}

/// Writes `ir::Bsdf::Conductor` as `<bsdf type="conductor">`.
pub(crate) fn write(w: &mut Writer, b: &Bsdf, span: &Span) -> Result<()> {
    let Bsdf::Conductor {
        ior,
        specular_reflectance,
    } = b
    else {
        unreachable!("dispatched by variant")
    };
    w.open_bsdf(b);
    w.conductor_ior(ior, span)?;
    w.spectrum_unless_one("specular_reflectance", specular_reflectance, span)?;
    w.close("bsdf");
    Ok(())
}
