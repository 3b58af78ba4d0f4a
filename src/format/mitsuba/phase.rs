//! Phase-function plugins, both directions: `isotropic`, `hg` (`g`, default 0.8),
//! `rayleigh`, `blendphase` (`weight` and two nested phases: (1 − weight)·first +
//! weight·second) and `tabphase` (`values`: a comma-separated list over the cosine of the
//! scattering angle from −1 (back) to 1 (straight on), evenly spaced, normalised).
//!
//! Reference scenes: golden/media-hg, golden/media-phases. (README.md, the plugin table,
//! rows `phase | ...`.)

use super::props::{Object, Props, Value, parse_numbers};
use super::scene::{Reader, Site};
use super::write::Writer;
use crate::diag::{Diagnostic, Result, Span};
use crate::ir::Phase;

/// The phase types spektral reads, by XML name.
pub(crate) const PLUGINS: &[(&str, Reader<Phase>)] = &[
    ("isotropic", |p, _| {
        p.finish(&[])?;
        Ok(Phase::Isotropic)
    }),
    ("hg", |p, _| hg(p)),
    ("rayleigh", |p, _| {
        p.finish(&[])?;
        Ok(Phase::Rayleigh)
    }),
    ("blendphase", blend),
    ("tabphase", tabulated),
];

fn hg(props: &Props) -> Result<Phase> {
    let g = match props.float("g")? {
        None => 0.8,
        Some((g, p)) => {
            if !(g > -1.0 && g < 1.0) {
                return Err(Diagnostic::at(
                    &p.value_span,
                    format!("phase \"hg\": g must lie in (−1, 1), found {g}"),
                )
                .with_hint(
                    "g is the mean cosine of the scattering angle (Mitsuba requires |g| < 1)",
                ));
            }
            g
        }
    };
    props.finish(&["g"])?;
    Ok(Phase::HenyeyGreenstein { g })
}

fn blend(props: &Props, _site: &Site) -> Result<Phase> {
    let weight = match props.float("weight")? {
        None => 0.5,
        Some((w, p)) => {
            if !(0.0..=1.0).contains(&w) {
                return Err(Diagnostic::at(
                    &p.value_span,
                    format!("phase \"blendphase\": weight must lie in [0, 1], found {w}"),
                ));
            }
            w
        }
    };
    let phases: Vec<Phase> = props
        .objects("phase")
        .into_iter()
        .filter_map(|(o, _)| match o {
            Object::Phase(ph) => Some(ph.clone()),
            _ => None,
        })
        .collect();
    props.finish(&["weight", "two phases"])?;
    let [first, second]: [Phase; 2] = phases.try_into().map_err(|v: Vec<Phase>| {
        Diagnostic::at(
            &props.span,
            format!(
                "phase \"blendphase\" takes two nested phase functions, found {}",
                v.len()
            ),
        )
    })?;
    Ok(Phase::Blend {
        weight,
        first: Box::new(first),
        second: Box::new(second),
    })
}

fn tabulated(props: &Props, _site: &Site) -> Result<Phase> {
    let Some(p) = props.take("values") else {
        return Err(
            Diagnostic::at(&props.span, "phase \"tabphase\" needs values").with_hint(
                "add <string name=\"values\" value=\"0.5, 1, 1.5\"/> (over cos θ from −1 to 1)",
            ),
        );
    };
    let Value::Str(text) = &p.value else {
        return Err(props.wrong_type(p, "a <string> of comma-separated numbers"));
    };
    let attr = super::xml::Attr {
        name: "values".to_string(),
        value: text.clone(),
        span: p.value_span.clone(),
    };
    let values = parse_numbers(&attr)?;
    if values.len() < 2 {
        return Err(Diagnostic::at(
            &p.value_span,
            "phase \"tabphase\" needs at least two values",
        ));
    }
    if let Some(v) = values.iter().find(|v| **v < 0.0) {
        return Err(Diagnostic::at(
            &p.value_span,
            format!("phase \"tabphase\": value {v} is negative"),
        ));
    }
    if values.iter().all(|v| *v == 0.0) {
        return Err(Diagnostic::at(
            &p.value_span,
            "phase \"tabphase\": every value is 0 (nothing to normalise)",
        ));
    }
    props.finish(&["values"])?;
    Ok(Phase::Tabulated { values })
}

// ---------------------------------------------------------------------------------------------
// Writing.

impl Writer<'_> {
    pub(crate) fn phase(&mut self, ph: &Phase, name: Option<&str>, span: &Span) -> Result<()> {
        let name = name.map_or(String::new(), |n| format!(" name=\"{n}\""));
        let ty = ph.plugin_name();
        match ph {
            Phase::Isotropic | Phase::Rayleigh => {
                self.line(&format!("<phase type=\"{ty}\"{name}/>"));
            }
            Phase::HenyeyGreenstein { g } => {
                self.open(&format!("<phase type=\"{ty}\"{name}>"));
                self.float("g", *g, span, "the phase's g")?;
                self.close("phase");
            }
            Phase::Blend {
                weight,
                first,
                second,
            } => {
                self.open(&format!("<phase type=\"{ty}\"{name}>"));
                self.float("weight", *weight, span, "the blend weight")?;
                self.phase(first, Some("phase1"), span)?;
                self.phase(second, Some("phase2"), span)?;
                self.close("phase");
            }
            Phase::Tabulated { values } => {
                self.open(&format!("<phase type=\"{ty}\"{name}>"));
                let v = self.nums(values, ", ", span, "a tabphase value")?;
                self.line(&format!("<string name=\"values\" value=\"{v}\"/>"));
                self.close("phase");
            }
        }
        Ok(())
    }
}
