//! What several BSDF plugins share, in both directions: indices of refraction (numbers,
//! Mitsuba's names, catalogue glasses), a conductor's η and k (a preset or two spectra),
//! microfacet roughness, the perturbation options of bumpmap and normalmap, the nested BSDF
//! of an adapter, and the Disney BSDFs' sampling rates.

use super::super::defaults::{NAMED_IORS, named_ior};
use super::super::props::{Object, Props, SpecUse, Value};
use super::super::write::{Use, Writer, esc};
use crate::diag::{Diagnostic, Result, Span};
use crate::ir::{
    Bsdf, ConductorIor, Ior, MicrofacetDesc, MicrofacetKind, Perturb, Roughness, SpectrumDesc,
};

// ---------------------------------------------------------------------------------------------
// Reading.

/// An index of refraction given as a number, one of Mitsuba's names (a constant, as in
/// Mitsuba), or a Schott catalogue glass (`N-BK7`, `schott:N-BK7`: dispersive).
pub(crate) fn ior(props: &Props, name: &str, default: &str) -> Result<Ior> {
    let Some(p) = props.take(name) else {
        return Ok(Ior::Value(named_ior(default).unwrap()));
    };
    if let Value::Str(s) = &p.value {
        if named_ior(s).is_none() {
            if let Some(g) = crate::spectral::glass::lookup(s) {
                return Ok(Ior::Glass(g.name.clone()));
            }
        }
    }
    let v = match &p.value {
        Value::Float(v) => *v,
        Value::Integer(v) => *v as f64,
        Value::Str(s) => named_ior(s).ok_or_else(|| {
            Diagnostic::at(
                &p.value_span,
                format!("unknown IOR name \"{s}\" for {} of {}", name, props.what),
            )
            .with_hint(format!(
                "known names: {}, or a Schott glass such as N-BK7 (`spektral glass` lists them); or give a number with <float>",
                NAMED_IORS
                    .iter()
                    .map(|(n, _)| *n)
                    .collect::<Vec<_>>()
                    .join(", ")
            ))
        })?,
        _ => return Err(props.wrong_type(p, "<float> or <string> (a named IOR)")),
    };
    if v <= 0.0 {
        return Err(Diagnostic::at(
            &p.value_span,
            format!("{name} of {} must be > 0, found {v}", props.what),
        ));
    }
    Ok(Ior::Value(v))
}

/// A dielectric's `int_ior` and `ext_ior`, with Mitsuba's defaults (BK7 inside, air
/// outside): dielectric, thindielectric and roughdielectric read them alike.
pub(crate) fn dielectric_iors(props: &Props) -> Result<(Ior, Ior)> {
    let int_ior = ior(props, "int_ior", "bk7")?;
    let ext_ior = ior(props, "ext_ior", "air")?;
    Ok((int_ior, ext_ior))
}

pub(crate) fn perturb_options(props: &Props) -> Result<Perturb> {
    Ok(Perturb {
        flip_invalid_normals: props.boolean("flip_invalid_normals", true)?,
        use_shadowing_function: props.boolean("use_shadowing_function", true)?,
    })
}

/// The one nested BSDF of an adapter (mask, bumpmap, normalmap).
pub(crate) fn nested_bsdf(props: &Props) -> Result<Bsdf> {
    match props.single_object("bsdf")? {
        Some((Object::Bsdf(b), _)) => Ok(b.clone()),
        _ => Err(Diagnostic::at(
            &props.span,
            format!("{} needs a nested bsdf", props.what),
        )),
    }
}

/// A conductor's (η, k): `material` (a Mitsuba preset, default "none") or explicit eta/k.
/// Returns them and whether eta/k were read (the explicit form).
pub(crate) fn conductor_ior(props: &Props) -> Result<(ConductorIor, bool)> {
    let material = match props.string("material")? {
        None => None,
        Some((s, p)) => Some((s.to_string(), p)),
    };
    let is_none = material.as_ref().is_none_or(|(m, _)| m == "none");
    if props.has("eta") || is_none {
        if let (Some((m, p)), false) = (&material, is_none) {
            return Err(Diagnostic::at(
                &p.span,
                format!(
                    "{}: give either material \"{m}\" or eta/k, not both",
                    props.what
                ),
            ));
        }
        let ior = ConductorIor::Explicit {
            eta: props.spectrum_or_texture("eta", 0.0, SpecUse::Unbounded)?,
            k: props.spectrum_or_texture("k", 1.0, SpecUse::Unbounded)?,
        };
        return Ok((ior, true));
    }
    let (m, p) = material.as_ref().unwrap();
    if !crate::spectral::metals::mitsuba_preset_names().contains(&m.as_str()) {
        return Err(
            Diagnostic::at(&p.value_span, format!("unknown conductor material \"{m}\"")).with_hint(
                format!(
                    "Mitsuba's presets: none, {}",
                    crate::spectral::metals::mitsuba_preset_names().join(", ")
                ),
            ),
        );
    }
    Ok((ConductorIor::Preset(m.clone()), false))
}

/// Mitsuba's microfacet properties: distribution (beckmann default, or ggx), alpha (0.1) or
/// both alpha_u and alpha_v, sample_visible (true). `textured`: alpha may be a texture;
/// `aniso`: alpha_u/alpha_v are allowed.
pub(crate) fn microfacet(props: &Props, textured: bool, aniso: bool) -> Result<MicrofacetDesc> {
    let distribution = match props.string("distribution")? {
        None => MicrofacetKind::Beckmann,
        Some((s, p)) => match s.to_lowercase().as_str() {
            "beckmann" => MicrofacetKind::Beckmann,
            "ggx" => MicrofacetKind::Ggx,
            _ => {
                return Err(Diagnostic::at(
                    &p.value_span,
                    format!(
                        "invalid distribution \"{s}\" for {}: must be \"beckmann\" or \"ggx\"",
                        props.what
                    ),
                ));
            }
        },
    };
    let alpha_of = |name: &str| -> Result<SpectrumDesc> {
        if textured {
            props.spectrum_or_texture(name, 0.1, SpecUse::Unbounded)
        } else {
            Ok(SpectrumDesc::Uniform(
                props.float(name)?.map(|(v, _)| v).unwrap_or(0.1),
            ))
        }
    };
    let (hu, hv) = (props.find("alpha_u"), props.find("alpha_v"));
    let alpha = if hu.is_some() || hv.is_some() {
        if let Some(p) = props.find("alpha") {
            return Err(Diagnostic::at(
                &p.span,
                format!(
                    "{}: give either alpha or alpha_u/alpha_v, not both",
                    props.what
                ),
            ));
        }
        if hu.is_none() || hv.is_none() {
            let p = hu.or(hv).unwrap();
            return Err(Diagnostic::at(
                &p.span,
                format!("{}: both alpha_u and alpha_v must be given", props.what),
            ));
        }
        let (u, v) = (alpha_of("alpha_u")?, alpha_of("alpha_v")?);
        if !aniso && u != v {
            return Err(Diagnostic::at(
                &hu.unwrap().span,
                format!(
                    "{} does not support anisotropic roughness (alpha_u ≠ alpha_v), as in Mitsuba",
                    props.what
                ),
            ));
        }
        if aniso {
            Roughness::Anisotropic { u, v }
        } else {
            Roughness::Isotropic(u)
        }
    } else {
        Roughness::Isotropic(alpha_of("alpha")?)
    };
    let sample_visible = props.boolean("sample_visible", true)?;
    Ok(MicrofacetDesc {
        distribution,
        alpha,
        sample_visible,
    })
}

/// An IOR that must be a number (plastic): a catalogue glass is an error.
pub(crate) fn number_ior(props: &Props, name: &str, default: &str) -> Result<f64> {
    match ior(props, name, default)? {
        Ior::Value(v) => Ok(v),
        Ior::PovDispersion { .. } => unreachable!("Mitsuba XML has no POV dispersion"),
        Ior::Glass(g) => {
            let span = props.find(name).map(|p| p.value_span.clone()).unwrap();
            Err(Diagnostic::at(
                &span,
                format!(
                    "{name} of {}: the catalogue glass {g} is dispersive, which {} does not support",
                    props.what, props.what
                ),
            )
            .with_hint("give a number or one of Mitsuba's IOR names"))
        }
    }
}

/// Mitsuba rejects int_ior == ext_ior for the rough interfaces.
pub(crate) fn iors_differ(props: &Props, int: &Ior, ext: &Ior) -> Result<()> {
    if int == ext {
        let span = props
            .find("int_ior")
            .or(props.find("ext_ior"))
            .map(|p| p.value_span.clone())
            .unwrap_or_else(|| props.span.clone());
        return Err(Diagnostic::at(
            &span,
            format!(
                "{}: the interior and exterior indices of refraction must differ",
                props.what
            ),
        ));
    }
    Ok(())
}

pub(crate) const MICROFACET_READS: [&str; 5] = [
    "distribution",
    "alpha",
    "alpha_u",
    "alpha_v",
    "sample_visible",
];

/// A sampling rate of the Disney BSDFs: a float ≥ 0 (default 1).
pub(crate) fn sampling_rate(props: &Props, name: &str) -> Result<f64> {
    props.positive_float(name, 1.0, true)
}

// ---------------------------------------------------------------------------------------------
// Writing.

impl Writer<'_> {
    /// Opens `<bsdf type="…">` with the plugin name of `b`'s variant.
    pub(crate) fn open_bsdf(&mut self, b: &Bsdf) {
        self.open(&format!("<bsdf type=\"{}\">", b.plugin_name()));
    }

    /// A reflectance that is written only when it differs from Mitsuba's default of 1
    /// (or when the options ask for every default).
    pub(crate) fn spectrum_unless_one(
        &mut self,
        name: &str,
        s: &SpectrumDesc,
        span: &Span,
    ) -> Result<()> {
        if !self.opts.explicit_defaults && *s == SpectrumDesc::Uniform(1.0) {
            return Ok(());
        }
        self.spectrum(name, s, Use::Reflectance, span)
    }

    /// What the three dielectrics write alike: both indices, then the specular
    /// reflectance and transmittance unless they are 1.
    pub(crate) fn dielectric_iors_and_specular(
        &mut self,
        int_ior: &Ior,
        ext_ior: &Ior,
        specular_reflectance: &SpectrumDesc,
        specular_transmittance: &SpectrumDesc,
        span: &Span,
    ) -> Result<()> {
        self.ior("int_ior", int_ior, span)?;
        self.ior("ext_ior", ext_ior, span)?;
        self.spectrum_unless_one("specular_reflectance", specular_reflectance, span)?;
        self.spectrum_unless_one("specular_transmittance", specular_transmittance, span)
    }

    pub(crate) fn ior(&mut self, name: &str, ior: &Ior, span: &Span) -> Result<()> {
        match ior {
            Ior::Value(v) => {
                if v.is_nan() || *v <= 0.0 {
                    return Err(Diagnostic::at(
                        span,
                        format!("{name} {v}: an index of refraction must be > 0"),
                    ));
                }
                self.float(name, *v, span, name)
            }
            Ior::Glass(g) => {
                let (glass, nd) = crate::format::glass_at_d_line(g, span)?;
                let v = self.num(nd, span, name)?;
                self.note(
                    span,
                    format!(
                        "{name}: Schott {} written as its n(λd = {} nm) = {v}; Mitsuba has no dispersion",
                        glass.name,
                        crate::spectral::glass::LAMBDA_D
                    ),
                );
                self.line(&format!("<float name=\"{name}\" value=\"{v}\"/>"));
                Ok(())
            }
            Ior::PovDispersion { ior, dispersion } => {
                let lambda_d = crate::spectral::glass::LAMBDA_D;
                let nd = crate::spectral::glass::pov_dispersion_n(*ior, *dispersion, lambda_d);
                let v = self.num(nd, span, name)?;
                self.note(
                    span,
                    format!(
                        "{name}: POV-Ray ior {ior} dispersion {dispersion} written as its n(λd = {lambda_d} nm) = {v}; Mitsuba has no dispersion"
                    ),
                );
                self.line(&format!("<float name=\"{name}\" value=\"{v}\"/>"));
                Ok(())
            }
        }
    }

    pub(crate) fn perturb(&mut self, p: &Perturb) {
        let d = Perturb::default();
        if p.flip_invalid_normals != d.flip_invalid_normals || self.opts.explicit_defaults {
            self.line(&format!(
                "<boolean name=\"flip_invalid_normals\" value=\"{}\"/>",
                p.flip_invalid_normals
            ));
        }
        if p.use_shadowing_function != d.use_shadowing_function || self.opts.explicit_defaults {
            self.line(&format!(
                "<boolean name=\"use_shadowing_function\" value=\"{}\"/>",
                p.use_shadowing_function
            ));
        }
    }

    /// A conductor's η and k: one of Mitsuba's presets by name, or two spectra.
    pub(crate) fn conductor_ior(&mut self, ior: &ConductorIor, span: &Span) -> Result<()> {
        let (eta, k) = match ior {
            ConductorIor::Preset(m) => {
                self.line(&format!("<string name=\"material\" value=\"{}\"/>", esc(m)));
                return Ok(());
            }
            ConductorIor::Explicit { eta, k } => (eta, k),
        };
        match (eta, k) {
            (SpectrumDesc::Named(a), SpectrumDesc::Named(b)) => {
                return Err(Diagnostic::at(
                    span,
                    format!(
                        "conductor with eta \"{a}\" and k \"{b}\": Mitsuba names only its own presets, with eta and k of the same one"
                    ),
                ));
            }
            (SpectrumDesc::Named(n), _) | (_, SpectrumDesc::Named(n)) => {
                return Err(Diagnostic::at(
                    span,
                    format!(
                        "conductor with the catalogue spectrum \"{n}\" beside an explicit one: Mitsuba takes a preset for both eta and k, or neither"
                    ),
                ));
            }
            _ => {
                self.spectrum("eta", eta, Use::Unbounded, span)?;
                self.spectrum("k", k, Use::Unbounded, span)?;
            }
        }
        Ok(())
    }

    pub(crate) fn microfacet(&mut self, m: &MicrofacetDesc, span: &Span) -> Result<()> {
        let d = match m.distribution {
            MicrofacetKind::Beckmann => "beckmann",
            MicrofacetKind::Ggx => "ggx",
        };
        self.line(&format!("<string name=\"distribution\" value=\"{d}\"/>"));
        match &m.alpha {
            Roughness::Isotropic(a) => self.spectrum("alpha", a, Use::Unbounded, span)?,
            Roughness::Anisotropic { u, v } => {
                self.spectrum("alpha_u", u, Use::Unbounded, span)?;
                self.spectrum("alpha_v", v, Use::Unbounded, span)?;
            }
        }
        if !m.sample_visible {
            self.line("<boolean name=\"sample_visible\" value=\"false\"/>");
        }
        Ok(())
    }

    /// A parameter of the Disney BSDFs, left out when it is the number `default`.
    pub(crate) fn disney_param(
        &mut self,
        name: &str,
        d: &SpectrumDesc,
        default: f64,
        usage: Use,
        span: &Span,
    ) -> Result<()> {
        if matches!(d, SpectrumDesc::Uniform(v) if *v == default) && !self.opts.explicit_defaults {
            return Ok(());
        }
        self.spectrum(name, d, usage, span)
    }
}
