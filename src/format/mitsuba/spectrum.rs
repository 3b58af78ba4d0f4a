//! Spectrum properties: `<rgb>`, `<spectrum value="...">` (a number, wavelength:value pairs
//! or a catalogue name), `<spectrum filename="x.spd">`, `<spectrum type="blackbody">`, and
//! how a plugin reads one (with the checks its use asks for: a reflectance RGB lies in
//! [0, 1], an emitter's `<spectrum value="v">` is flat rather than grey D65).

use super::props::Prop;
use super::props::{
    Object, Props, SpecUse, Value, parse_number, parse_numbers, required, split_list,
};
use super::scene::missing_file;
use super::write::{Use, Writer, esc, fmt_f64};
use super::xml::{Attr, Node, check_attrs, resolve_file};
use crate::diag::{Diagnostic, Result, Span};
use crate::ir::SpectrumDesc;
use crate::spectral::{Spectrum, cie};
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
            Value::SpectrumByUse { emission, other } => Ok(match usage {
                SpecUse::Emission => emission.clone(),
                _ => other.clone(),
            }),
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
                .ok_or_else(|| missing_file(f, "spectrum file"))?;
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

/// The spectrum plugins of Mitsuba 3.9.1, `<spectrum type="..." name="...">` with nested
/// properties:
/// - `uniform`: `value`, flat over wavelength (also for emitters: no D65);
/// - `regular`: `wavelength_min`, `wavelength_max`, `values` (a list evenly spread over the
///   range), and `irregular`: `wavelengths`, `values` — linear between the points, zero
///   outside, as `value="λ:v, …"`;
/// - `d65`: `scale`, optionally `color` (what Mitsuba makes of an emitter's `<rgb>`);
/// - `srgb`: `color` in [0, 1] (what Mitsuba makes of a reflectance's `<rgb>`), or any
///   colour with `unbounded`;
/// - `blackbody`: `temperature` in kelvin, optionally `wavelength_min`/`wavelength_max`
///   (zero outside; default 360–830 nm).
///
/// `d65` and `srgb` mean different curves for emitted light and for reflectances (an
/// emitter's RGB or float means a D65-relative colour in spektral's IR), so they become a
/// description for each use.
pub(crate) fn plugin(ty: &Attr, props: &Props, node: &Node) -> Result<Value> {
    let list = |name: &str| -> Result<Option<(Vec<f64>, &Prop)>> {
        match props.string(name)? {
            None => Ok(None),
            Some((text, p)) => split_list(text)
                .into_iter()
                .map(|t| {
                    t.parse::<f64>()
                        .ok()
                        .filter(|v| v.is_finite())
                        .ok_or_else(|| {
                            Diagnostic::at(
                                &p.value_span,
                                format!(
                                    "\"{name}\" of spectrum \"{}\": \"{t}\" is not a number",
                                    ty.value
                                ),
                            )
                        })
                })
                .collect::<Result<Vec<_>>>()
                .map(|v| Some((v, p))),
        }
    };
    let needs = |what: &str, example: &str| {
        Diagnostic::at(
            &node.span,
            format!("spectrum \"{}\" needs {what}", ty.value),
        )
        .with_hint(format!("add {example}"))
    };
    let color = |required: bool| -> Result<Option<([f64; 3], &Prop)>> {
        match props.take("color") {
            None if required => Err(needs(
                "a color",
                "<rgb name=\"color\" value=\"0.5, 0.5, 0.5\"/>",
            )),
            None => Ok(None),
            Some(p) => match p.value {
                Value::Rgb(c) => Ok(Some((c, p))),
                Value::Float(v) => Ok(Some(([v; 3], p))),
                _ => Err(props.wrong_type(p, "<rgb>")),
            },
        }
    };
    let value = match ty.value.as_str() {
        "uniform" => {
            let v = props.float("value")?.map_or(1.0, |(v, _)| v);
            props.finish(&["value"])?;
            Value::UniformSpectrum(v)
        }
        "regular" => {
            let (min, max) = match (
                props.float("wavelength_min")?,
                props.float("wavelength_max")?,
            ) {
                (Some((a, _)), Some((b, p))) => {
                    if !(a < b) {
                        return Err(Diagnostic::at(
                            &p.value_span,
                            format!(
                                "spectrum \"regular\": wavelength_max ({b}) must exceed wavelength_min ({a})"
                            ),
                        ));
                    }
                    (a, b)
                }
                _ => {
                    return Err(needs(
                        "wavelength_min and wavelength_max",
                        "<float name=\"wavelength_min\" value=\"400\"/> and <float name=\"wavelength_max\" value=\"700\"/>",
                    ));
                }
            };
            let Some((values, p)) = list("values")? else {
                return Err(needs(
                    "values",
                    "<string name=\"values\" value=\"0.1, 0.5, 0.9\"/>",
                ));
            };
            if values.len() < 2 {
                return Err(Diagnostic::at(
                    &p.value_span,
                    "spectrum \"regular\" needs at least two values",
                ));
            }
            props.finish(&["wavelength_min", "wavelength_max", "values"])?;
            let n = (values.len() - 1) as f64;
            let wavelengths = (0..values.len())
                .map(|i| min + (max - min) * i as f64 / n)
                .collect();
            Value::Spectrum(SpectrumDesc::Pointwise {
                wavelengths,
                values,
            })
        }
        "irregular" => {
            let (Some((wavelengths, pw)), Some((values, pv))) =
                (list("wavelengths")?, list("values")?)
            else {
                return Err(needs(
                    "wavelengths and values",
                    "<string name=\"wavelengths\" value=\"400, 500, 700\"/> and <string name=\"values\" value=\"0.1, 0.5, 0.9\"/>",
                ));
            };
            if wavelengths.len() != values.len() || values.len() < 2 {
                return Err(Diagnostic::at(
                    &pv.value_span,
                    format!(
                        "spectrum \"irregular\": {} wavelengths and {} values; give as many of each, at least two",
                        wavelengths.len(),
                        values.len()
                    ),
                ));
            }
            if let Some(w) = wavelengths.windows(2).find(|w| !(w[0] < w[1])) {
                return Err(Diagnostic::at(
                    &pw.value_span,
                    format!(
                        "spectrum \"irregular\": wavelengths must increase: {} follows {}",
                        w[1], w[0]
                    ),
                ));
            }
            props.finish(&["wavelengths", "values"])?;
            Value::Spectrum(SpectrumDesc::Pointwise {
                wavelengths,
                values,
            })
        }
        "d65" => {
            let scale = props.float("scale")?.map_or(1.0, |(v, _)| v);
            let color = color(false)?.map(|(c, _)| c);
            props.finish(&["scale", "color"])?;
            let emission = match color {
                Some(c) => SpectrumDesc::Rgb(c.map(|x| x * scale)),
                None => SpectrumDesc::Uniform(scale),
            };
            let other = match color {
                Some(c) => {
                    let curve = Spectrum::srgb_emitter(c.map(|x| x * scale));
                    sampled(
                        |l| curve.eval_at(l) as f64,
                        cie::CMF_MIN as f64,
                        cie::CMF_MAX as f64,
                    )
                }
                None => sampled(
                    |l| cie::d65_normalized(l) as f64 * scale,
                    cie::CMF_MIN as f64,
                    cie::CMF_MAX as f64,
                ),
            };
            Value::SpectrumByUse { emission, other }
        }
        "srgb" => {
            let (c, p) = color(true)?.expect("a required colour");
            let unbounded = props.boolean("unbounded", false)?;
            props.finish(&["color", "unbounded"])?;
            let inside = c.iter().all(|x| (0.0..=1.0).contains(x));
            if !inside && !unbounded {
                return Err(Diagnostic::at(
                    &p.value_span,
                    format!(
                        "spectrum \"srgb\": invalid RGB reflectance [{}, {}, {}]: each component must lie in [0, 1] (Mitsuba rejects it too)",
                        c[0], c[1], c[2]
                    ),
                )
                .with_hint("add <boolean name=\"unbounded\" value=\"true\"/> for a colour that is not a reflectance"));
            }
            let curve = if inside {
                Spectrum::srgb_reflectance(c)
            } else {
                Spectrum::srgb_unbounded(c)
            };
            let samples = sampled(
                |l| curve.eval_at(l) as f64,
                cie::CMF_MIN as f64,
                cie::CMF_MAX as f64,
            );
            Value::SpectrumByUse {
                emission: samples.clone(),
                other: if inside {
                    SpectrumDesc::Rgb(c)
                } else {
                    samples
                },
            }
        }
        "blackbody" => {
            let Some((t, p)) = props.float("temperature")? else {
                return Err(needs(
                    "a temperature",
                    "<float name=\"temperature\" value=\"3000\"/> (kelvin)",
                ));
            };
            if !(t > 0.0) {
                return Err(Diagnostic::at(
                    &p.value_span,
                    format!("blackbody temperature must be > 0 K, found {t}"),
                ));
            }
            let lo = props.float("wavelength_min")?.map(|(v, _)| v);
            let hi = props.float("wavelength_max")?.map(|(v, _)| v);
            props.finish(&["temperature", "wavelength_min", "wavelength_max"])?;
            let (min, max) = (
                lo.unwrap_or(cie::CMF_MIN as f64),
                hi.unwrap_or(cie::CMF_MAX as f64),
            );
            if lo.is_none() && hi.is_none() {
                Value::Spectrum(SpectrumDesc::Blackbody { temperature: t })
            } else if !(min < max) {
                return Err(Diagnostic::at(
                    &node.span,
                    format!(
                        "spectrum \"blackbody\": wavelength_max ({max}) must exceed wavelength_min ({min})"
                    ),
                ));
            } else {
                // Only 360–830 nm is ever sampled: tabulate the band's part of it.
                let (lo, hi) = (min.max(cie::CMF_MIN as f64), max.min(cie::CMF_MAX as f64));
                if lo >= hi {
                    Value::Spectrum(SpectrumDesc::Pointwise {
                        wavelengths: vec![cie::CMF_MIN as f64, cie::CMF_MAX as f64],
                        values: vec![0.0, 0.0],
                    })
                } else {
                    let planck = Spectrum::blackbody(t as f32);
                    Value::Spectrum(sampled(|l| planck.eval_at(l) as f64, lo, hi))
                }
            }
        }
        other => {
            return Err(Diagnostic::at(&ty.span, format!("unknown spectrum type \"{other}\""))
                .with_hint("Mitsuba's spectrum types: uniform, regular, irregular, d65, srgb, blackbody; or give value=\"...\" without a type"));
        }
    };
    Ok(value)
}

/// A curve given as a function, tabulated at 1 nm from `min` to `max` (and zero outside, as
/// Mitsuba's spectra are): linear interpolation of these smooth curves at 1 nm is within
/// 1e-4 of the function.
fn sampled(f: impl Fn(f32) -> f64, min: f64, max: f64) -> SpectrumDesc {
    let n = ((max - min).ceil() as usize).max(1);
    let wavelengths: Vec<f64> = (0..=n)
        .map(|i| min + (max - min) * i as f64 / n as f64)
        .collect();
    let values = wavelengths.iter().map(|&l| f(l as f32)).collect();
    SpectrumDesc::Pointwise {
        wavelengths,
        values,
    }
}

/// `value="400:0.1, 500:0.5"` (λ strictly ascending).
pub(crate) fn parse_pointwise(attr: &Attr) -> Result<SpectrumDesc> {
    let mut wavelengths = Vec::new();
    let mut values = Vec::new();
    // Pairs are separated by commas and/or whitespace, as Mitsuba 3.9.1 splits them.
    for item in split_list(&attr.value) {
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
    let text = crate::files::read_string(path).map_err(|e| {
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
            SpectrumDesc::Texture(t) => match &**t {
                // Mitsuba has no procedural 3-D textures: the pattern's mean colour.
                crate::ir::Texture::Pattern {
                    pattern,
                    average,
                    span,
                    ..
                } => {
                    self.note(
                        span,
                        format!(
                            "the `{}` pattern is written as its average colour [{}, {}, {}] (Mitsuba has no procedural 3-D textures)",
                            pattern.name(),
                            fmt_f64(average[0]),
                            fmt_f64(average[1]),
                            fmt_f64(average[2])
                        ),
                    );
                    self.spectrum(name, &SpectrumDesc::Rgb(*average), usage, span)
                }
                _ => self.texture(name, t),
            },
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
