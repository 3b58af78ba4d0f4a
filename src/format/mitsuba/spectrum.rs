//! Spectrum properties: `<rgb>`, `<spectrum value="...">` (a number, wavelength:value pairs
//! or a catalogue name), `<spectrum filename="x.spd">`, `<spectrum type="blackbody">`, and
//! how a plugin reads one (with the checks its use asks for: a reflectance RGB lies in
//! [0, 1], an emitter's `<spectrum value="v">` is flat rather than grey D65).

use super::props::{
    Object, Props, SpecUse, Value, parse_number, parse_numbers, required, split_list,
};
use super::scene::missing_file;
use super::write::{Use, Writer, esc};
use super::xml::{Attr, Node, check_attrs, resolve_file};
use crate::diag::{Diagnostic, Result, Span};
use crate::ir::SpectrumDesc;
use std::fmt::Write as _;
use std::path::PathBuf;

impl Props {
    pub(crate) fn spectrum(
        &self,
        name: &str,
        default: f64,
        usage: SpecUse,
    ) -> Result<SpectrumDesc> {
        let Some(p) = self.take(name) else {
            return Ok(SpectrumDesc::Uniform(default));
        };
        match &p.value {
            Value::Float(v) => Ok(SpectrumDesc::Uniform(*v)),
            Value::Integer(v) => Ok(SpectrumDesc::Uniform(*v as f64)),
            Value::Rgb(c) => {
                if usage == SpecUse::Reflectance && c.iter().any(|&x| !(0.0..=1.0).contains(&x)) {
                    return Err(Diagnostic::at(
                        &p.value_span,
                        format!(
                            "invalid RGB reflectance [{}, {}, {}] for \"{}\" of {}: each component must lie in [0, 1]",
                            c[0], c[1], c[2], p.name, self.what
                        ),
                    )
                    .with_hint("a reflectance cannot exceed 1 (Mitsuba rejects it too)"));
                }
                Ok(SpectrumDesc::Rgb(*c))
            }
            Value::UniformSpectrum(v) => Ok(match usage {
                // The IR's Uniform means grey D65 for an emitter; a `<spectrum>` is flat over
                // the visible range instead, which a two-point 360–830 nm curve says exactly
                // (Mitsuba samples only 360–830 nm).
                SpecUse::Emission => SpectrumDesc::Pointwise {
                    wavelengths: vec![360.0, 830.0],
                    values: vec![*v, *v],
                },
                _ => SpectrumDesc::Uniform(*v),
            }),
            Value::Spectrum(s) => Ok(s.clone()),
            // Every parameter Mitsuba 3.9.1 reads as a texture is read with
            // `spectrum_or_texture`; the others want a value that does not vary in space.
            Value::Object(Object::Texture(t)) => Err(Diagnostic::at(
                &p.span,
                format!(
                    "\"{}\" of {} takes no texture (a {} texture was given): it is one value for the whole plugin, as in Mitsuba",
                    p.name,
                    self.what,
                    t.plugin()
                ),
            )
            .with_hint("give a constant spectrum (<rgb>, <spectrum> or <float>)")),
            _ => Err(self.wrong_type(p, "a spectrum (<rgb>, <spectrum> or <float>)")),
        }
    }

    /// A spectrum property that may also be a `<texture>` (or a `<ref>` to one).
    pub(crate) fn spectrum_or_texture(
        &self,
        name: &str,
        default: f64,
        usage: SpecUse,
    ) -> Result<SpectrumDesc> {
        if let Some(p) = self.find(name) {
            if let Value::Object(Object::Texture(t)) = &p.value {
                p.used.set(true);
                return Ok(SpectrumDesc::Texture(Box::new(t.clone())));
            }
        }
        self.spectrum(name, default, usage)
    }
}

/// `<rgb value="r, g, b">` (or one number for grey).
pub(crate) fn rgb_value(node: &Node) -> Result<(Value, Span)> {
    check_attrs(node, &["name", "value"])?;
    let a = required(node, "value")?;
    let v = parse_numbers(a)?;
    let c = match v.len() {
        1 => [v[0]; 3],
        3 => [v[0], v[1], v[2]],
        n => {
            return Err(Diagnostic::at(
                &a.span,
                format!("<rgb>: \"value\" must hold 3 numbers \"r, g, b\" (or 1), found {n}"),
            ));
        }
    };
    Ok((Value::Rgb(c), a.span.clone()))
}

/// `<spectrum value="...">` or `<spectrum filename="...">`.
pub(crate) fn spectrum_value(node: &Node, search_paths: &[PathBuf]) -> Result<(Value, Span)> {
    check_attrs(node, &["name", "value", "filename"])?;
    let vspan = |a: &Attr| a.span.clone();
    Ok(match (node.attr("value"), node.attr("filename")) {
        (Some(a), None) => {
            let text = a.value.trim();
            if text.starts_with(|c: char| c.is_ascii_alphabetic()) {
                // A catalogue spectrum by name (spektral's extension).
                if crate::spectral::named::lookup(text).is_none() {
                    return Err(Diagnostic::at(&a.span, format!("unknown named spectrum \"{text}\""))
                        .with_hint("named spectra are colorchecker:<patch 1-24 or name, e.g. dark skin>, cie:<illuminant, e.g. D65, A, FL11, LED-B1>"));
                }
                (
                    Value::Spectrum(SpectrumDesc::Named(text.to_string())),
                    vspan(a),
                )
            } else if a.value.contains(':') {
                (Value::Spectrum(parse_pointwise(a)?), vspan(a))
            } else {
                let v = parse_numbers(a)?;
                if v.len() != 1 {
                    return Err(Diagnostic::at(
                        &a.span,
                        "<spectrum>: \"value\" must be one number or wavelength:value pairs",
                    ));
                }
                (Value::UniformSpectrum(v[0]), vspan(a))
            }
        }
        (None, Some(f)) => {
            let path = resolve_file(&f.value, &node.base_dir, search_paths)
                .ok_or_else(|| missing_file(f, "spectrum file", node))?;
            (Value::Spectrum(read_spd(&path, f)?), vspan(f))
        }
        (Some(_), Some(f)) => {
            return Err(Diagnostic::at(
                &f.span,
                "<spectrum>: give either \"value\" or \"filename\", not both",
            ));
        }
        (None, None) => {
            return Err(
                Diagnostic::at(&node.span, "<spectrum> needs a \"value\" attribute")
                    .with_hint("e.g. value=\"0.5\" or value=\"400:0.1, 700:0.9\""),
            );
        }
    })
}

/// The properties of `<spectrum type="blackbody">`: a temperature in kelvin.
pub(crate) fn blackbody(props: &Props, node: &Node) -> Result<Value> {
    let Some((t, p)) = props.float("temperature")? else {
        return Err(
            Diagnostic::at(&node.span, "spectrum \"blackbody\" needs a temperature")
                .with_hint("add <float name=\"temperature\" value=\"3000\"/> (kelvin)"),
        );
    };
    if t <= 0.0 {
        return Err(Diagnostic::at(
            &p.value_span,
            format!("blackbody temperature must be > 0 K, found {t}"),
        ));
    }
    props.finish(&["temperature"])?;
    Ok(Value::Spectrum(SpectrumDesc::Blackbody { temperature: t }))
}

/// `value="400:0.1, 500:0.5"` (λ strictly ascending).
pub(crate) fn parse_pointwise(attr: &Attr) -> Result<SpectrumDesc> {
    let mut wavelengths = Vec::new();
    let mut values = Vec::new();
    for item in attr
        .value
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
    {
        let Some((l, v)) = item.split_once(':') else {
            return Err(Diagnostic::at(
                &attr.span,
                format!("spectrum entry \"{item}\" is not of the form wavelength:value"),
            )
            .with_hint("write value=\"400:0.1, 500:0.5, 600:0.8\""));
        };
        let l = parse_number(l, attr)?;
        let v = parse_number(v, attr)?;
        if let Some(&prev) = wavelengths.last() {
            if l <= prev {
                return Err(Diagnostic::at(
                    &attr.span,
                    format!("spectrum wavelengths must increase: {l} follows {prev}"),
                ));
            }
        }
        wavelengths.push(l);
        values.push(v);
    }
    if wavelengths.len() < 2 {
        return Err(Diagnostic::at(
            &attr.span,
            "a spectrum needs at least two wavelength:value pairs",
        ));
    }
    Ok(SpectrumDesc::Pointwise {
        wavelengths,
        values,
    })
}

/// A `.spd` file: lines of `wavelength value`, `#` comments.
pub(crate) fn read_spd(path: &std::path::Path, attr: &Attr) -> Result<SpectrumDesc> {
    let text = std::fs::read_to_string(path).map_err(|e| {
        Diagnostic::at(
            &attr.span,
            format!("cannot read spectrum file \"{}\": {e}", attr.value),
        )
    })?;
    let mut wavelengths = Vec::new();
    let mut values = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let line = line.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let nums: Vec<Option<f64>> = split_list(line)
            .iter()
            .map(|t| t.parse::<f64>().ok().filter(|v| v.is_finite()))
            .collect();
        match nums.as_slice() {
            [Some(l), Some(v)] if wavelengths.last().is_none_or(|&p| *l > p) => {
                wavelengths.push(*l);
                values.push(*v);
            }
            _ => {
                return Err(Diagnostic::at(
                    &attr.span,
                    format!(
                        "spectrum file \"{}\", line {}: expected \"wavelength value\" with increasing wavelengths",
                        attr.value,
                        i + 1
                    ),
                ));
            }
        }
    }
    if wavelengths.len() < 2 {
        return Err(Diagnostic::at(
            &attr.span,
            format!(
                "spectrum file \"{}\" holds fewer than two points",
                attr.value
            ),
        ));
    }
    Ok(SpectrumDesc::Pointwise {
        wavelengths,
        values,
    })
}

// ---------------------------------------------------------------------------------------------
// Writing.

impl Writer<'_> {
    pub(crate) fn spectrum(
        &mut self,
        name: &str,
        s: &SpectrumDesc,
        usage: Use,
        span: &Span,
    ) -> Result<()> {
        let what = format!("\"{name}\"");
        match s {
            SpectrumDesc::Texture(t) => self.texture(name, t),
            SpectrumDesc::Uniform(v) => self.float(name, *v, span, &what),
            SpectrumDesc::Rgb(c) => {
                if usage == Use::Reflectance && c.iter().any(|x| !(0.0..=1.0).contains(x)) {
                    return Err(Diagnostic::at(
                        span,
                        format!(
                            "RGB {what} [{}, {}, {}] lies outside [0, 1], which Mitsuba rejects for a reflectance",
                            c[0], c[1], c[2]
                        ),
                    ));
                }
                let v = self.nums(c, ", ", span, &what)?;
                self.line(&format!("<rgb name=\"{}\" value=\"{v}\"/>", esc(name)));
                Ok(())
            }
            SpectrumDesc::Pointwise {
                wavelengths,
                values,
            } => {
                if wavelengths.len() != values.len() || wavelengths.len() < 2 {
                    return Err(Diagnostic::at(
                        span,
                        format!(
                            "spectrum {what} has {} wavelengths and {} values: Mitsuba needs two or more (λ, value) pairs",
                            wavelengths.len(),
                            values.len()
                        ),
                    ));
                }
                if wavelengths.windows(2).any(|w| w[0] >= w[1]) {
                    return Err(Diagnostic::at(
                        span,
                        format!("spectrum {what}: the wavelengths must increase"),
                    ));
                }
                if usage == Use::Emission
                    && wavelengths[..] == [360.0, 830.0]
                    && values[0] == values[1]
                {
                    // Flat over Mitsuba's whole sampled range: Mitsuba's uniform spectrum.
                    let v = self.num(values[0], span, &what)?;
                    self.line(&format!("<spectrum name=\"{}\" value=\"{v}\"/>", esc(name)));
                    return Ok(());
                }
                let mut text = String::new();
                for (i, (l, v)) in wavelengths.iter().zip(values).enumerate() {
                    if i > 0 {
                        text.push_str(", ");
                    }
                    let _ = write!(
                        text,
                        "{}:{}",
                        self.num(*l, span, &what)?,
                        self.num(*v, span, &what)?
                    );
                }
                self.line(&format!(
                    "<spectrum name=\"{}\" value=\"{text}\"/>",
                    esc(name)
                ));
                Ok(())
            }
            SpectrumDesc::Blackbody { temperature } => {
                if temperature.is_nan() || *temperature <= 0.0 {
                    return Err(Diagnostic::at(
                        span,
                        format!("blackbody {what} at {temperature} K: the temperature must be > 0"),
                    ));
                }
                self.open(&format!(
                    "<spectrum type=\"blackbody\" name=\"{}\">",
                    esc(name)
                ));
                self.float(
                    "temperature",
                    *temperature,
                    span,
                    "the blackbody temperature",
                )?;
                self.close("spectrum");
                Ok(())
            }
            SpectrumDesc::Named(n) => match crate::spectral::named::lookup(n) {
                // Mitsuba knows no catalogue names: write the values at 5 nm, and say so.
                Some(curve) => {
                    let wavelengths: Vec<f64> = (0..=94).map(|i| 360.0 + 5.0 * i as f64).collect();
                    let values: Vec<f64> = wavelengths
                        .iter()
                        .map(|&l| curve.eval_at(l as f32) as f64)
                        .collect();
                    self.notes.push(format!("{span}: the catalogue spectrum \"{n}\" is written as its values at 5 nm over 360-830 nm"));
                    self.spectrum(
                        name,
                        &SpectrumDesc::Pointwise {
                            wavelengths,
                            values,
                        },
                        usage,
                        span,
                    )
                }
                None => Err(Diagnostic::at(
                    span,
                    format!("the catalogue spectrum \"{n}\" used as {what} has no Mitsuba form"),
                )
                .with_hint(
                    "Mitsuba names spectra only as conductor presets (material=\"Au\", ...)",
                )),
            },
        }
    }
}
