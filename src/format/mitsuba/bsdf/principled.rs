//! Mitsuba's `principled` BSDF, both directions: `read` turns `<bsdf type="principled">` into
//! `ir::Bsdf::Principled` (Mitsuba 3.9.1's defaults; floats may be textures except eta,
//! specular and the sampling rates), `write` turns that back into XML.
//!
//! Parameters: Mitsuba 3.9.1's Disney BSDF: base_color (spectrum or texture), roughness,
//! anisotropic, metallic, spec_trans, spec_tint, sheen, sheen_tint, flatness, clearcoat,
//! clearcoat_gloss (floats or textures), eta or specular (floats), main_specular_sampling_rate,
//! clearcoat_sampling_rate, diffuse_reflectance_sampling_rate; Mitsuba's formulas and sampling
//! (eval/pdf equal to Mitsuba's to 6e-5, tests/principled.rs); the model is not energy
//! conserving (diffuse + specular, sheen and clearcoat add up: white albedo up to 1.19 with the
//! defaults, as in Mitsuba); POV export is an approximation with a warning.
//!
//! Not supported (an error naming it): RGB or spectra for the float parameters; textured
//! eta/specular (Mitsuba has none); textured parameters in POV export.
//!
//! Reference scenes: golden/principled, suite/bsdf_spheres/test_texturedprincipled1_path,
//! suite/bsdf_spheres/test_texturedprincipled2_path. (README.md, the plugin table, row `bsdf |
//! principled`.)

use super::super::props::{Props, SpecUse};
use super::super::write::{Use, Writer};
use super::common::sampling_rate;
use crate::diag::{Diagnostic, Result, Span};
use crate::ir::{Bsdf, PrincipledIor};

/// Reads `<bsdf type="principled">`.
pub(crate) fn read(props: &Props) -> Result<Bsdf> {
    let f = |name: &str, default: f64| props.float_or_texture(name, default);
    let base_color = props.spectrum_or_texture("base_color", 0.5, SpecUse::Reflectance)?;
    let roughness = f("roughness", 0.5)?;
    let anisotropic = f("anisotropic", 0.0)?;
    let metallic = f("metallic", 0.0)?;
    let spec_trans = f("spec_trans", 0.0)?;
    let ior = match (props.find("eta"), props.find("specular")) {
        (Some(_), Some(p)) => {
            return Err(Diagnostic::at(
                &p.span,
                "bsdf \"principled\": give either eta or specular, not both (Mitsuba rejects both)",
            )
            .with_hint("specular s means eta = 2 / (1 - sqrt(0.08 s)) - 1"));
        }
        (Some(_), None) => {
            let eta = props.positive_float("eta", 1.5, false)?;
            PrincipledIor::Eta(eta)
        }
        (None, _) => {
            let s = props.positive_float("specular", 0.5, true)?;
            if 0.08 * s >= 1.0 {
                let p = props.find("specular").unwrap();
                return Err(Diagnostic::at(
                    &p.value_span,
                    format!(
                        "specular {s} of bsdf \"principled\" has no index of refraction: it must be below 12.5"
                    ),
                ));
            }
            PrincipledIor::Specular(s)
        }
    };
    let spec_tint = f("spec_tint", 0.0)?;
    let sheen = f("sheen", 0.0)?;
    let sheen_tint = f("sheen_tint", 0.0)?;
    let flatness = f("flatness", 0.0)?;
    let clearcoat = f("clearcoat", 0.0)?;
    let clearcoat_gloss = f("clearcoat_gloss", 0.0)?;
    let main_specular_sampling_rate = sampling_rate(props, "main_specular_sampling_rate")?;
    let clearcoat_sampling_rate = sampling_rate(props, "clearcoat_sampling_rate")?;
    let diffuse_reflectance_sampling_rate =
        sampling_rate(props, "diffuse_reflectance_sampling_rate")?;
    props.finish(&[
        "base_color",
        "roughness",
        "anisotropic",
        "metallic",
        "spec_trans",
        "eta",
        "specular",
        "spec_tint",
        "sheen",
        "sheen_tint",
        "flatness",
        "clearcoat",
        "clearcoat_gloss",
        "main_specular_sampling_rate",
        "clearcoat_sampling_rate",
        "diffuse_reflectance_sampling_rate",
    ])?;
    Ok(Bsdf::Principled(Box::new(crate::ir::Principled {
        base_color,
        roughness,
        anisotropic,
        metallic,
        spec_trans,
        ior,
        spec_tint,
        sheen,
        sheen_tint,
        flatness,
        clearcoat,
        clearcoat_gloss,
        main_specular_sampling_rate,
        clearcoat_sampling_rate,
        diffuse_reflectance_sampling_rate,
    })))
}

/// Writes `ir::Bsdf::Principled` as `<bsdf type="principled">`.
pub(crate) fn write(w: &mut Writer, b: &Bsdf, span: &Span) -> Result<()> {
    let Bsdf::Principled(p) = b else {
        unreachable!("dispatched by variant")
    };
    w.open_bsdf(b);
    w.disney_param("base_color", &p.base_color, 0.5, Use::Reflectance, span)?;
    for (name, d, default) in [
        ("roughness", &p.roughness, 0.5),
        ("anisotropic", &p.anisotropic, 0.0),
        ("metallic", &p.metallic, 0.0),
        ("spec_trans", &p.spec_trans, 0.0),
        ("spec_tint", &p.spec_tint, 0.0),
        ("sheen", &p.sheen, 0.0),
        ("sheen_tint", &p.sheen_tint, 0.0),
        ("flatness", &p.flatness, 0.0),
        ("clearcoat", &p.clearcoat, 0.0),
        ("clearcoat_gloss", &p.clearcoat_gloss, 0.0),
    ] {
        w.disney_param(name, d, default, Use::Unbounded, span)?;
    }
    match p.ior {
        crate::ir::PrincipledIor::Eta(e) => w.float("eta", e, span, "principled's eta")?,
        crate::ir::PrincipledIor::Specular(v) => {
            if v != 0.5 || w.opts.explicit_defaults {
                w.float("specular", v, span, "principled's specular")?;
            }
        }
    }
    for (name, v) in [
        ("main_specular_sampling_rate", p.main_specular_sampling_rate),
        ("clearcoat_sampling_rate", p.clearcoat_sampling_rate),
        (
            "diffuse_reflectance_sampling_rate",
            p.diffuse_reflectance_sampling_rate,
        ),
    ] {
        if v != 1.0 || w.opts.explicit_defaults {
            w.float(name, v, span, name)?;
        }
    }
    w.close("bsdf");
    Ok(())
}
