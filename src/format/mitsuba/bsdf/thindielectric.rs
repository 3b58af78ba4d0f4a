//! Mitsuba's `thindielectric` BSDF, both directions: `read` turns `<bsdf
//! type="thindielectric">` into `ir::Bsdf::ThinDielectric`, `write` turns that back into XML.
//!
//! Parameters: int_ior, ext_ior (a Schott glass keeps all four wavelengths: only R and T depend
//! on λ), specular_reflectance, specular_transmittance.
//!
//! Not supported: nothing (no parameter of it is refused).
//!
//! Reference scenes: golden/thin-dielectric. (README.md, the plugin table, row `bsdf |
//! thindielectric`.)

use super::super::props::{Props, SpecUse};
use super::super::write::Writer;
use super::common::ior;
use crate::diag::{Result, Span};
use crate::ir::Bsdf;

/// Reads `<bsdf type="thindielectric">`.
pub(crate) fn read(props: &Props) -> Result<Bsdf> {
    let int_ior = ior(props, "int_ior", "bk7")?;
    let ext_ior = ior(props, "ext_ior", "air")?;
    let specular_reflectance = props.spectrum("specular_reflectance", 1.0, SpecUse::Reflectance)?;
    let specular_transmittance =
        props.spectrum("specular_transmittance", 1.0, SpecUse::Reflectance)?;
    props.finish(&[
        "int_ior",
        "ext_ior",
        "specular_reflectance",
        "specular_transmittance",
    ])?;
    Ok(Bsdf::ThinDielectric {
        int_ior,
        ext_ior,
        specular_reflectance,
        specular_transmittance,
    })
}

/// Writes `ir::Bsdf::ThinDielectric` as `<bsdf type="thindielectric">`.
pub(crate) fn write(w: &mut Writer, b: &Bsdf, span: &Span) -> Result<()> {
    let Bsdf::ThinDielectric {
        int_ior,
        ext_ior,
        specular_reflectance,
        specular_transmittance,
    } = b
    else {
        unreachable!("dispatched by variant")
    };
    w.open_bsdf(b);
    w.ior("int_ior", int_ior, span)?;
    w.ior("ext_ior", ext_ior, span)?;
    w.spectrum_unless_one("specular_reflectance", specular_reflectance, span)?;
    w.spectrum_unless_one("specular_transmittance", specular_transmittance, span)?;
    w.close("bsdf");
    Ok(())
}
