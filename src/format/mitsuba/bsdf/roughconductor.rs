//! Mitsuba's `roughconductor` BSDF, both directions: `read` turns `<bsdf
//! type="roughconductor">` into `ir::Bsdf::RoughConductor`, `write` turns that back into XML.
//!
//! Parameters: material (presets, "none"), eta, k, distribution (beckmann, ggx), alpha or
//! alpha_u/alpha_v (float or texture), specular_reflectance, sample_visible; eta, k and
//! specular_reflectance may be textures.
//!
//! Not supported: nothing (no parameter of it is refused).
//!
//! Reference scenes: golden/rough-conductor, golden/textured-conductor,
//! suite/bsdf_spheres/test_textured_roughconductor_path. (README.md, the plugin table, row
//! `bsdf | roughconductor`.)

use super::super::props::{Props, SpecUse};
use super::super::write::Writer;
use super::common::{MICROFACET_READS, conductor_ior, microfacet};
use crate::diag::{Result, Span};
use crate::ir::Bsdf;

/// Reads `<bsdf type="roughconductor">`.
pub(crate) fn read(props: &Props) -> Result<Bsdf> {
    let (ior, explicit) = conductor_ior(props)?;
    let microfacet = microfacet(props, true, true)?;
    let specular_reflectance =
        props.spectrum_or_texture("specular_reflectance", 1.0, SpecUse::Reflectance)?;
    let mut reads = vec!["material"];
    if explicit {
        reads.extend(["eta", "k"]);
    }
    reads.extend(MICROFACET_READS);
    reads.push("specular_reflectance");
    props.finish(&reads)?;
    Ok(Bsdf::RoughConductor {
        microfacet,
        ior,
        specular_reflectance,
    })
}

/// Writes `ir::Bsdf::RoughConductor` as `<bsdf type="roughconductor">`.
pub(crate) fn write(w: &mut Writer, b: &Bsdf, span: &Span) -> Result<()> {
    let Bsdf::RoughConductor {
        microfacet,
        ior,
        specular_reflectance,
    } = b
    else {
        unreachable!("dispatched by variant")
    };
    w.open_bsdf(b);
    w.microfacet(microfacet, span)?;
    w.conductor_ior(ior, span)?;
    w.spectrum_unless_one("specular_reflectance", specular_reflectance, span)?;
    w.close("bsdf");
    Ok(())
}
