//! Mitsuba's `hair` BSDF, both directions: `read` turns `<bsdf type="hair">` into
//! `ir::Bsdf::Hair`, `write` turns that back into XML.
//!
//! Chiang et al. 2016, "A practical and controllable hair and fur model for production path
//! tracing": a fibre of circular cross-section whose scattering is the sum of the light
//! reflected at the cuticle (R), transmitted through the fibre (TT), reflected once inside
//! it (TRT) and the rest (every longer path, one term), each with d'Eon et al. 2011's
//! longitudinal lobe and a trimmed logistic azimuthal lobe. The offset h across the fibre is
//! read, as Mitsuba reads it, from the incident direction in the shading frame (whose y axis
//! must be the fibre's direction and z its normal: a `bsplinecurve`'s frame is; on other
//! shapes the result is as unexpected as in Mitsuba).
//!
//! Parameters: eumelanin, pheomelanin (pigment concentrations, defaults 1.3 and 0.2) or
//! sigma_a (a spectrum or texture, in inverse units of the fibre's radius) with scale
//! (default 1), not both; longitudinal_roughness β_m and azimuthal_roughness β_n (in
//! [0, 1], defaults 0.3), scale_tilt (the cuticle's tilt α in degrees, default 2), int_ior
//! (default amber, 1.55) and ext_ior (default air). As Mitsuba's: σ_a of the pigments is the
//! concentration times the upsampled (clamped) RGB coefficients (0.419, 0.697, 1.37) and
//! (0.187, 0.4, 1.05).
//!
//! Not supported (an error naming it): a catalogue glass as an index (hair's index is a
//! number). POV export is refused.
//!
//! Reference scenes: golden/hair. (README.md, the plugin table, row `bsdf | hair`.)

use super::super::props::{Props, SpecUse};
use super::super::write::{Use, Writer};
use super::common::number_ior;
use crate::diag::{Diagnostic, Result, Span};
use crate::ir::{Bsdf, Hair, HairAbsorption};

const READS: [&str; 9] = [
    "eumelanin",
    "pheomelanin",
    "sigma_a",
    "scale",
    "longitudinal_roughness",
    "azimuthal_roughness",
    "scale_tilt",
    "int_ior",
    "ext_ior",
];

/// Reads `<bsdf type="hair">`.
pub(crate) fn read(props: &Props) -> Result<Bsdf> {
    let roughness = |name: &str| -> Result<f64> {
        match props.float(name)? {
            None => Ok(0.3),
            Some((v, _)) if (0.0..=1.0).contains(&v) => Ok(v),
            Some((v, p)) => Err(Diagnostic::at(
                &p.value_span,
                format!("{name} of {} must lie in [0, 1], found {v}", props.what),
            )
            .with_hint("Mitsuba rejects a hair roughness outside [0, 1] too")),
        }
    };
    let longitudinal_roughness = roughness("longitudinal_roughness")?;
    let azimuthal_roughness = roughness("azimuthal_roughness")?;
    let scale_tilt = props.float("scale_tilt")?.map_or(2.0, |(v, _)| v);
    let int_ior = number_ior(props, "int_ior", "amber")?;
    let ext_ior = number_ior(props, "ext_ior", "air")?;
    if int_ior == ext_ior {
        let span = props
            .find("int_ior")
            .or(props.find("ext_ior"))
            .map_or_else(|| props.span.clone(), |p| p.value_span.clone());
        return Err(Diagnostic::at(
            &span,
            format!(
                "{}: the interior and exterior indices of refraction must differ",
                props.what
            ),
        ));
    }
    let pigment = |name: &str, default: f64| props.float(name).map(|v| v.map_or(default, |v| v.0));
    let absorption = if let Some(p) = props.find("sigma_a") {
        if let Some(q) = props.find("eumelanin").or(props.find("pheomelanin")) {
            return Err(Diagnostic::at(
                &q.span,
                format!(
                    "{}: give either the pigments (eumelanin, pheomelanin) or sigma_a, not both",
                    props.what
                ),
            )
            .with_hint(format!(
                "sigma_a is given at line {}; Mitsuba rejects both too",
                p.span.line
            )));
        }
        HairAbsorption::SigmaA {
            sigma_a: props.spectrum_or_texture("sigma_a", 0.0, SpecUse::Reflectance)?,
            scale: props.float("scale")?.map_or(1.0, |(v, _)| v),
        }
    } else {
        let eumelanin = pigment("eumelanin", 1.3)?;
        let pheomelanin = pigment("pheomelanin", 0.2)?;
        // Mitsuba reads `scale` with the pigments too (and ignores it).
        props.float("scale")?;
        HairAbsorption::Pigments {
            eumelanin,
            pheomelanin,
        }
    };
    props.finish(&READS)?;
    Ok(Bsdf::Hair(Box::new(Hair {
        absorption,
        longitudinal_roughness,
        azimuthal_roughness,
        scale_tilt,
        int_ior,
        ext_ior,
    })))
}

/// Writes `ir::Bsdf::Hair` as `<bsdf type="hair">`.
pub(crate) fn write(w: &mut Writer, b: &Bsdf, span: &Span) -> Result<()> {
    let Bsdf::Hair(h) = b else {
        unreachable!("dispatched by variant")
    };
    w.open_bsdf(b);
    match &h.absorption {
        HairAbsorption::Pigments {
            eumelanin,
            pheomelanin,
        } => {
            w.float("eumelanin", *eumelanin, span, "eumelanin")?;
            w.float("pheomelanin", *pheomelanin, span, "pheomelanin")?;
        }
        HairAbsorption::SigmaA { sigma_a, scale } => {
            w.spectrum("sigma_a", sigma_a, Use::Reflectance, span)?;
            if *scale != 1.0 || w.opts.explicit_defaults {
                w.float("scale", *scale, span, "scale")?;
            }
        }
    }
    for (name, v, default) in [
        ("longitudinal_roughness", h.longitudinal_roughness, 0.3),
        ("azimuthal_roughness", h.azimuthal_roughness, 0.3),
        ("scale_tilt", h.scale_tilt, 2.0),
    ] {
        if v != default || w.opts.explicit_defaults {
            w.float(name, v, span, name)?;
        }
    }
    w.float("int_ior", h.int_ior, span, "int_ior")?;
    w.float("ext_ior", h.ext_ior, span, "ext_ior")?;
    w.close("bsdf");
    Ok(())
}
