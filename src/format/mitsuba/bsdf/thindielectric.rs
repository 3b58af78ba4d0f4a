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
use super::common::dielectric_iors;
use crate::diag::{Result, Span};
use crate::ir::Bsdf;

/// Reads `<bsdf type="thindielectric">`.
pub(crate) fn read(props: &Props) -> Result<Bsdf> {
    let (int_ior, ext_ior) = dielectric_iors(props)?;
    let specular_reflectance =
        props.spectrum_or_texture("specular_reflectance", 1.0, SpecUse::Reflectance)?;
    let specular_transmittance =
        props.spectrum_or_texture("specular_transmittance", 1.0, SpecUse::Reflectance)?;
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
    w.dielectric_iors_and_specular(
        int_ior,
        ext_ior,
        specular_reflectance,
        specular_transmittance,
        span,
    )?;
    w.close("bsdf");
    Ok(())
}
