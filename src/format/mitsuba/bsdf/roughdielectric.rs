//! Mitsuba's `roughdielectric` BSDF, both directions: `read` turns `<bsdf
//! type="roughdielectric">` into `ir::Bsdf::RoughDielectric`, `write` turns that back into XML.
//!
//! Parameters: int_ior, ext_ior (numbers, names, or a Schott glass: dispersive, the first
//! interaction keeps only the hero wavelength), distribution, alpha or alpha_u/alpha_v,
//! specular_reflectance, specular_transmittance, sample_visible (sample_visible false is
//! unbiased here; Mitsuba's weight leaves out D/D_sample).
//!
//! Not supported: nothing (no parameter of it is refused).
//!
//! Reference scenes: golden/rough-dielectric. (README.md, the plugin table, row `bsdf |
//! roughdielectric`.)

use super::super::props::{Props, SpecUse};
use super::super::write::Writer;
use super::common::{MICROFACET_READS, dielectric_iors, iors_differ, microfacet};
use crate::diag::{Result, Span};
use crate::ir::Bsdf;

/// Reads `<bsdf type="roughdielectric">`.
pub(crate) fn read(props: &Props) -> Result<Bsdf> {
    let (int_ior, ext_ior) = dielectric_iors(props)?;
    iors_differ(props, &int_ior, &ext_ior)?;
    let microfacet = microfacet(props, true, true)?;
    let specular_reflectance =
        props.spectrum_or_texture("specular_reflectance", 1.0, SpecUse::Reflectance)?;
    let specular_transmittance =
        props.spectrum_or_texture("specular_transmittance", 1.0, SpecUse::Reflectance)?;
    let mut reads = vec!["int_ior", "ext_ior"];
    reads.extend(MICROFACET_READS);
    reads.extend(["specular_reflectance", "specular_transmittance"]);
    props.finish(&reads)?;
    Ok(Bsdf::RoughDielectric {
        microfacet,
        int_ior,
        ext_ior,
        specular_reflectance,
        specular_transmittance,
    })
}

/// Writes `ir::Bsdf::RoughDielectric` as `<bsdf type="roughdielectric">`.
pub(crate) fn write(w: &mut Writer, b: &Bsdf, span: &Span) -> Result<()> {
    let Bsdf::RoughDielectric {
        microfacet,
        int_ior,
        ext_ior,
        specular_reflectance,
        specular_transmittance,
    } = b
    else {
        unreachable!("dispatched by variant")
    };
    w.open_bsdf(b);
    w.microfacet(microfacet, span)?;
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
