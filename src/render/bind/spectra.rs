//! Spectra by the role they play: reflectances, emission (re-lit with `--illuminant`) and
//! the relative index of refraction of an interface (a constant, or a dispersive table when
//! a side is a catalogue glass). What a description means in each role is decided in
//! `ir::resolve`; this module calls it and adds what only binding knows.

use super::Cx;
use super::textures::bind_tex;
use crate::diag::{Diagnostic, Result, Span};
use crate::ir;
use crate::ir::resolve::Role;
use crate::render::texture::Tex;
use crate::spectral::{LAMBDA_MAX, LAMBDA_MIN, Spectrum, glass, named};

pub(super) fn bind_spectrum(
    d: &ir::SpectrumDesc,
    role: Role,
    span: &Span,
    cx: &mut Cx,
) -> Result<Spectrum> {
    let upsample = cx.opts.upsample;
    ir::resolve::spectrum(d, role, upsample, span, &mut |note| cx.note(note))
}

/// A conductor's (η, k): a preset resolved once (both curves), or two complex IORs, each
/// a spectrum or a texture.
pub(super) fn bind_conductor_ior(
    ior: &ir::ConductorIor,
    span: &Span,
    cx: &mut Cx,
) -> Result<(Tex, Tex)> {
    if let ir::ConductorIor::Explicit { eta, k } = ior {
        if matches!(eta, ir::SpectrumDesc::Texture(_)) || matches!(k, ir::SpectrumDesc::Texture(_))
        {
            return Ok((
                bind_tex(eta, Role::ComplexIor, span, cx)?,
                bind_tex(k, Role::ComplexIor, span, cx)?,
            ));
        }
    }
    let upsample = cx.opts.upsample;
    let (eta, k) = ir::resolve::conductor_ior(ior, upsample, span, &mut |note| cx.note(note))?;
    Ok((Tex::Uniform(eta), Tex::Uniform(k)))
}

/// An emitter's spectrum; with `--illuminant`, that illuminant at the same luminance
/// (Y = ∫ S ȳ dλ over 360–830 nm), so the scene is as bright but lit in another colour.
pub(super) fn bind_emission(d: &ir::SpectrumDesc, span: &Span, cx: &mut Cx) -> Result<Spectrum> {
    let s = bind_spectrum(d, Role::Emission, span, cx)?;
    let Some(name) = cx.opts.illuminant else {
        return Ok(s);
    };
    let ill = named::illuminant(name)
        .ok_or_else(|| Diagnostic::new(format!("unknown illuminant '{name}'")))?;
    let (y, yi) = (
        crate::spectral::colorimetry::luminance_integral(&s),
        crate::spectral::colorimetry::luminance_integral(&ill),
    );
    cx.note(format!(
        "every emitter re-lit with illuminant {name} at its own luminance"
    ));
    Ok(if yi > 0.0 {
        ill.scaled((y / yi) as f32)
    } else {
        Spectrum::constant(0.0)
    })
}

/// The relative index int/ext: a constant, or (when either side is a catalogue glass) a
/// 1 nm table of n_int(λ)/n_ext(λ) over 360–830 nm, which makes the interface dispersive.
pub(super) fn bind_eta(
    int: &ir::Ior,
    ext: &ir::Ior,
    span: &Span,
    cx: &mut Cx,
) -> Result<(f32, Option<Spectrum>)> {
    let curve = |ior: &ir::Ior, cx: &mut Cx| -> Result<Box<dyn Fn(f64) -> f64>> {
        match ior {
            ir::Ior::Value(v) => {
                let v = *v;
                Ok(Box::new(move |_| v))
            }
            ir::Ior::Glass(name) => {
                let g = glass::lookup(name)
                    .ok_or_else(|| Diagnostic::at(span, format!("unknown glass '{name}'")))?;
                if g.extends_range(LAMBDA_MIN as f64, LAMBDA_MAX as f64) {
                    let note = format!(
                        "glass {} is specified over {:.0}–{:.0} nm: extended by its nearest value to 360–830 nm",
                        g.name, g.range_nm.0, g.range_nm.1
                    );
                    cx.note(note);
                }
                Ok(Box::new(move |l| g.n(l)))
            }
            ir::Ior::PovDispersion { ior, dispersion } => {
                let (i, d) = (*ior, *dispersion);
                Ok(Box::new(move |l| glass::pov_dispersion_n(i, d, l)))
            }
        }
    };
    let (n_int, n_ext) = (curve(int, cx)?, curve(ext, cx)?);
    let ratio = |l: f64| (n_int(l) / n_ext(l)) as f32;
    if matches!((int, ext), (ir::Ior::Value(_), ir::Ior::Value(_))) {
        return Ok((ratio(550.0), None));
    }
    let lambdas: Vec<f32> = (360..=830).map(|l| l as f32).collect();
    let values: Vec<f32> = lambdas.iter().map(|&l| ratio(l as f64)).collect();
    let table = Spectrum::pointwise(lambdas, values).map_err(|e| Diagnostic::at(span, e))?;
    Ok((ratio(587.5618), Some(table)))
}
