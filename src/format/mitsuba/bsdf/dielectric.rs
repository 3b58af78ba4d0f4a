//! Mitsuba's `dielectric` BSDF, both directions: `read` turns `<bsdf type="dielectric">` into
//! `ir::Bsdf::Dielectric`, `write` turns that back into XML.
//!
//! Parameters: int_ior, ext_ior (numbers, Mitsuba's named IORs, or a Schott glass such as
//! `N-BK7` / `schott:N-SF11`, which is dispersive), specular_reflectance,
//! specular_transmittance.
//!
//! Not supported: nothing (no parameter of it is refused).
//!
//! Reference scenes: golden/dielectric-sphere. (README.md, the plugin table, row `bsdf |
//! dielectric`.)

use super::super::props::{Props, SpecUse};
use super::super::write::Writer;
use super::common::dielectric_iors;
use crate::diag::{Result, Span};
use crate::ir::Bsdf;

/// Reads `<bsdf type="dielectric">`.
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
    Ok(Bsdf::Dielectric {
        int_ior,
        ext_ior,
        specular_reflectance,
        specular_transmittance,
    })
}

/// Writes `ir::Bsdf::Dielectric` as `<bsdf type="dielectric">`.
pub(crate) fn write(w: &mut Writer, b: &Bsdf, span: &Span) -> Result<()> {
    let Bsdf::Dielectric {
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
