//! Mitsuba's `pplastic` BSDF (polarized plastic), both directions: `read` turns
//! `<bsdf type="pplastic">` into `ir::Bsdf::PolarizedPlastic`, `write` turns that back into
//! XML.
//!
//! Parameters: diffuse_reflectance (default 0.5) and specular_reflectance (default 1),
//! spectra or textures; int_ior (default polypropylene) and ext_ior (default air), numbers
//! or Mitsuba's names; distribution (beckmann, ggx), alpha or alpha_u/alpha_v (floats,
//! default 0.1), sample_visible. The model: render/bsdf/pplastic.rs.
//!
//! Not supported (an error naming it): textured roughness (Mitsuba reads numbers too).
//!
//! Reference scenes: golden/pplastic. (README.md, the plugin table, row `bsdf | pplastic`.)

use super::super::defaults::DEFAULT_DIFFUSE_REFLECTANCE;
use super::super::props::{Props, SpecUse};
use super::super::write::Writer;
use super::common::{MICROFACET_READS, iors_differ, microfacet};
use super::plastic;
use crate::diag::{Result, Span};
use crate::ir::{Bsdf, Ior};

/// Reads `<bsdf type="pplastic">`.
pub(crate) fn read(props: &Props) -> Result<Bsdf> {
    let (int_ior, ext_ior) = plastic::read_iors(props)?;
    iors_differ(props, &Ior::Value(int_ior), &Ior::Value(ext_ior))?;
    let microfacet = microfacet(props, false, true)?;
    let diffuse_reflectance = props.spectrum_or_texture(
        "diffuse_reflectance",
        DEFAULT_DIFFUSE_REFLECTANCE,
        SpecUse::Reflectance,
    )?;
    let specular_reflectance =
        props.spectrum_or_texture("specular_reflectance", 1.0, SpecUse::Reflectance)?;
    let mut reads = vec![
        "int_ior",
        "ext_ior",
        "diffuse_reflectance",
        "specular_reflectance",
    ];
    reads.extend(MICROFACET_READS);
    props.finish(&reads)?;
    Ok(Bsdf::PolarizedPlastic {
        microfacet,
        int_ior,
        ext_ior,
        diffuse_reflectance,
        specular_reflectance,
    })
}

/// Writes `ir::Bsdf::PolarizedPlastic` as `<bsdf type="pplastic">`.
pub(crate) fn write(w: &mut Writer, b: &Bsdf, span: &Span) -> Result<()> {
    let Bsdf::PolarizedPlastic {
        microfacet,
        int_ior,
        ext_ior,
        diffuse_reflectance,
        specular_reflectance,
    } = b
    else {
        unreachable!("dispatched by variant")
    };
    w.open_bsdf(b);
    w.microfacet(microfacet, span)?;
    plastic::write_coating(
        w,
        *int_ior,
        *ext_ior,
        diffuse_reflectance,
        specular_reflectance,
        span,
    )?;
    w.close("bsdf");
    Ok(())
}
