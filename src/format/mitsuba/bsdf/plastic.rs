//! Mitsuba's `plastic` BSDF, both directions: `read` turns `<bsdf type="plastic">` into
//! `ir::Bsdf::Plastic`, `write` turns that back into XML.
//!
//! Parameters: diffuse_reflectance, specular_reflectance (spectra or textures), int_ior,
//! ext_ior (numbers or names), nonlinear.
//!
//! Not supported (an error naming it): catalogue glasses.
//!
//! Reference scenes: golden/plastic, golden/textured-plastic. (README.md, the plugin table, row `bsdf | plastic`.)

use super::super::defaults::DEFAULT_DIFFUSE_REFLECTANCE;
use super::super::props::{Props, SpecUse};
use super::super::write::{Use, Writer};
use super::common::number_ior;
use crate::diag::{Result, Span};
use crate::ir::{Bsdf, Ior, SpectrumDesc};

/// Reads `<bsdf type="plastic">`.
pub(crate) fn read(props: &Props) -> Result<Bsdf> {
    let (int_ior, ext_ior) = read_iors(props)?;
    let l = read_layers(props, &["int_ior", "ext_ior"])?;
    Ok(Bsdf::Plastic {
        int_ior,
        ext_ior,
        diffuse_reflectance: l.diffuse_reflectance,
        specular_reflectance: l.specular_reflectance,
        nonlinear: l.nonlinear,
    })
}

/// Writes `ir::Bsdf::Plastic` as `<bsdf type="plastic">`.
pub(crate) fn write(w: &mut Writer, b: &Bsdf, span: &Span) -> Result<()> {
    let Bsdf::Plastic { .. } = b else {
        unreachable!("dispatched by variant")
    };
    w.open_bsdf(b);
    write_layers(w, b, span)
}

/// Both plastics' indices, numbers only, with Mitsuba's defaults (polypropylene inside,
/// air outside).
pub(super) fn read_iors(props: &Props) -> Result<(f64, f64)> {
    let int_ior = number_ior(props, "int_ior", "polypropylene")?;
    let ext_ior = number_ior(props, "ext_ior", "air")?;
    Ok((int_ior, ext_ior))
}

/// The diffuse and specular layers and `nonlinear`, which plastic and roughplastic share.
pub(super) struct Layers {
    pub(super) diffuse_reflectance: SpectrumDesc,
    pub(super) specular_reflectance: SpectrumDesc,
    pub(super) nonlinear: bool,
}

/// What plastic and roughplastic share after their IORs and microfacet: the diffuse and
/// specular layers, `nonlinear`, and the finish (`reads` are the names read before).
pub(super) fn read_layers(props: &Props, reads: &[&str]) -> Result<Layers> {
    let diffuse_reflectance = props.spectrum_or_texture(
        "diffuse_reflectance",
        DEFAULT_DIFFUSE_REFLECTANCE,
        SpecUse::Reflectance,
    )?;
    let specular_reflectance =
        props.spectrum_or_texture("specular_reflectance", 1.0, SpecUse::Reflectance)?;
    let nonlinear = props.boolean("nonlinear", false)?;
    let mut reads = reads.to_vec();
    reads.extend(["diffuse_reflectance", "specular_reflectance", "nonlinear"]);
    props.finish(&reads)?;
    Ok(Layers {
        diffuse_reflectance,
        specular_reflectance,
        nonlinear,
    })
}

/// The body both plastics write after their opening element (and microfacet).
pub(super) fn write_layers(w: &mut Writer, b: &Bsdf, span: &Span) -> Result<()> {
    let (Bsdf::Plastic {
        int_ior,
        ext_ior,
        diffuse_reflectance,
        specular_reflectance,
        nonlinear,
    }
    | Bsdf::RoughPlastic {
        int_ior,
        ext_ior,
        diffuse_reflectance,
        specular_reflectance,
        nonlinear,
        ..
    }) = b
    else {
        unreachable!("dispatched by variant")
    };
    write_coating(
        w,
        *int_ior,
        *ext_ior,
        diffuse_reflectance,
        specular_reflectance,
        span,
    )?;
    if *nonlinear {
        w.line("<boolean name=\"nonlinear\" value=\"true\"/>");
    }
    w.close("bsdf");
    Ok(())
}

/// The IORs and the two reflectances every plastic writes (plastic, roughplastic, pplastic).
pub(super) fn write_coating(
    w: &mut Writer,
    int_ior: f64,
    ext_ior: f64,
    diffuse_reflectance: &SpectrumDesc,
    specular_reflectance: &SpectrumDesc,
    span: &Span,
) -> Result<()> {
    w.ior("int_ior", &Ior::Value(int_ior), span)?;
    w.ior("ext_ior", &Ior::Value(ext_ior), span)?;
    w.spectrum(
        "diffuse_reflectance",
        diffuse_reflectance,
        Use::Reflectance,
        span,
    )?;
    w.spectrum_unless_one("specular_reflectance", specular_reflectance, span)
}
