//! Mitsuba's `principledthin` BSDF, both directions: `read` turns `<bsdf
//! type="principledthin">` into `ir::Bsdf::PrincipledThin` (every float but the sampling rates
//! may be a texture, eta too), `write` turns that back into XML.
//!
//! Parameters: base_color (spectrum or texture), roughness, anisotropic, spec_trans, eta,
//! spec_tint, sheen, sheen_tint, flatness, diff_trans (floats or textures),
//! specular_reflectance_sampling_rate, specular_transmittance_sampling_rate,
//! diffuse_reflectance_sampling_rate, diffuse_transmittance_sampling_rate; as Mitsuba
//! implements it; POV export is an approximation with a warning.
//!
//! Not supported (an error naming it): RGB or spectra for the float parameters; textured
//! parameters in POV export.
//!
//! Reference scenes: golden/principledthin,
//! suite/bsdf_spheres/test_texturedprincipledthin_path. (README.md, the plugin table, row `bsdf
//! | principledthin`.)

use super::super::props::{Props, SpecUse};
use super::super::write::{Use, Writer};
use super::common::sampling_rate;
use crate::diag::{Diagnostic, Result, Span};
use crate::ir::{Bsdf, SpectrumDesc};

/// Reads `<bsdf type="principledthin">`.
pub(crate) fn read(props: &Props) -> Result<Bsdf> {
    let f = |name: &str, default: f64| props.float_or_texture(name, default);
    let base_color = props.spectrum_or_texture("base_color", 0.5, SpecUse::Reflectance)?;
    let roughness = f("roughness", 0.5)?;
    let anisotropic = f("anisotropic", 0.0)?;
    let spec_trans = f("spec_trans", 0.0)?;
    let eta = f("eta", 1.5)?;
    if let SpectrumDesc::Uniform(v) = eta {
        if v <= 0.0 {
            let p = props.find("eta").unwrap();
            return Err(Diagnostic::at(
                &p.value_span,
                format!("eta of bsdf \"principledthin\" must be > 0, found {v}"),
            ));
        }
    }
    let spec_tint = f("spec_tint", 0.0)?;
    let sheen = f("sheen", 0.0)?;
    let sheen_tint = f("sheen_tint", 0.0)?;
    let flatness = f("flatness", 0.0)?;
    let diff_trans = f("diff_trans", 0.0)?;
    let specular_reflectance_sampling_rate =
        sampling_rate(props, "specular_reflectance_sampling_rate")?;
    let specular_transmittance_sampling_rate =
        sampling_rate(props, "specular_transmittance_sampling_rate")?;
    let diffuse_reflectance_sampling_rate =
        sampling_rate(props, "diffuse_reflectance_sampling_rate")?;
    let diffuse_transmittance_sampling_rate =
        sampling_rate(props, "diffuse_transmittance_sampling_rate")?;
    props.finish(&[
        "base_color",
        "roughness",
        "anisotropic",
        "spec_trans",
        "eta",
        "spec_tint",
        "sheen",
        "sheen_tint",
        "flatness",
        "diff_trans",
        "specular_reflectance_sampling_rate",
        "specular_transmittance_sampling_rate",
        "diffuse_reflectance_sampling_rate",
        "diffuse_transmittance_sampling_rate",
    ])?;
    Ok(Bsdf::PrincipledThin(Box::new(crate::ir::PrincipledThin {
        base_color,
        roughness,
        anisotropic,
        spec_trans,
        eta,
        spec_tint,
        sheen,
        sheen_tint,
        flatness,
        diff_trans,
        specular_reflectance_sampling_rate,
        specular_transmittance_sampling_rate,
        diffuse_reflectance_sampling_rate,
        diffuse_transmittance_sampling_rate,
    })))
}

/// Writes `ir::Bsdf::PrincipledThin` as `<bsdf type="principledthin">`.
pub(crate) fn write(w: &mut Writer, b: &Bsdf, span: &Span) -> Result<()> {
    let Bsdf::PrincipledThin(p) = b else {
        unreachable!("dispatched by variant")
    };
    w.open_bsdf(b);
    w.disney_param("base_color", &p.base_color, 0.5, Use::Reflectance, span)?;
    for (name, d, default) in [
        ("roughness", &p.roughness, 0.5),
        ("anisotropic", &p.anisotropic, 0.0),
        ("spec_trans", &p.spec_trans, 0.0),
        ("eta", &p.eta, 1.5),
        ("spec_tint", &p.spec_tint, 0.0),
        ("sheen", &p.sheen, 0.0),
        ("sheen_tint", &p.sheen_tint, 0.0),
        ("flatness", &p.flatness, 0.0),
        ("diff_trans", &p.diff_trans, 0.0),
    ] {
        w.disney_param(name, d, default, Use::Unbounded, span)?;
    }
    for (name, v) in [
        (
            "specular_reflectance_sampling_rate",
            p.specular_reflectance_sampling_rate,
        ),
        (
            "specular_transmittance_sampling_rate",
            p.specular_transmittance_sampling_rate,
        ),
        (
            "diffuse_reflectance_sampling_rate",
            p.diffuse_reflectance_sampling_rate,
        ),
        (
            "diffuse_transmittance_sampling_rate",
            p.diffuse_transmittance_sampling_rate,
        ),
    ] {
        if v != 1.0 || w.opts.explicit_defaults {
            w.float(name, v, span, name)?;
        }
    }
    w.close("bsdf");
    Ok(())
}
