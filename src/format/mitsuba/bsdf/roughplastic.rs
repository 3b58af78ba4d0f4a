//! Mitsuba's `roughplastic` BSDF, both directions: `read` turns `<bsdf type="roughplastic">`
//! into `ir::Bsdf::RoughPlastic`, `write` turns that back into XML.
//!
//! Parameters: as plastic (diffuse_reflectance and specular_reflectance spectra or
//! textures), plus distribution, alpha (float), sample_visible (Mitsuba's tabulated rough
//! transmittance and internal reflectance).
//!
//! Not supported (an error naming it): anisotropic or textured alpha (Mitsuba rejects both:
//! its tables are for one roughness).
//!
//! Reference scenes: golden/rough-plastic, golden/textured-roughplastic. (README.md, the plugin table, row `bsdf |
//! roughplastic`.)

use super::super::props::Props;
use super::super::write::Writer;
use super::common::{MICROFACET_READS, iors_differ, microfacet};
use super::plastic;
use crate::diag::{Result, Span};
use crate::ir::{Bsdf, Ior, MicrofacetDesc, Roughness, SpectrumDesc};

/// Reads `<bsdf type="roughplastic">`.
pub(crate) fn read(props: &Props) -> Result<Bsdf> {
    let (int_ior, ext_ior) = plastic::read_iors(props)?;
    iors_differ(props, &Ior::Value(int_ior), &Ior::Value(ext_ior))?;
    // Read as floats only (`textured` false): a texture is a located error here.
    let m = microfacet(props, false, false)?;
    let Roughness::Isotropic(SpectrumDesc::Uniform(alpha)) = m.alpha else {
        unreachable!("an untextured isotropic microfacet is read as a number")
    };
    let mut reads = vec!["int_ior", "ext_ior"];
    reads.extend(MICROFACET_READS);
    let l = plastic::read_layers(props, &reads)?;
    Ok(Bsdf::RoughPlastic {
        distribution: m.distribution,
        alpha,
        sample_visible: m.sample_visible,
        int_ior,
        ext_ior,
        diffuse_reflectance: l.diffuse_reflectance,
        specular_reflectance: l.specular_reflectance,
        nonlinear: l.nonlinear,
    })
}

/// Writes `ir::Bsdf::RoughPlastic` as `<bsdf type="roughplastic">`.
pub(crate) fn write(w: &mut Writer, b: &Bsdf, span: &Span) -> Result<()> {
    let Bsdf::RoughPlastic {
        distribution,
        alpha,
        sample_visible,
        ..
    } = b
    else {
        unreachable!("dispatched by variant")
    };
    w.open_bsdf(b);
    // Written as the other rough plugins write theirs (the same reader reads it back).
    let m = MicrofacetDesc {
        distribution: *distribution,
        alpha: Roughness::Isotropic(SpectrumDesc::Uniform(*alpha)),
        sample_visible: *sample_visible,
    };
    w.microfacet(&m, span)?;
    plastic::write_layers(w, b, span)
}
