//! `--materials bind.toml`: attach spectral materials to an existing scene by shape id,
//! without editing the scene file.
//!
//! ```toml
//! [shape.ball]
//! glass = "N-BK7"                       # a dispersive dielectric (catalogue glass)
//! [shape.wall]
//! reflectance = "colorchecker:dark skin" # a diffuse surface with a measured reflectance
//! [shape.ring]
//! conductor = "Au"                       # one of Mitsuba's measured conductor presets
//! [shape.lamp]
//! emission = "cie:FL11"                  # an area light with a CIE illuminant, at D65's luminance
//! [shape.ball2]
//! glass = "N-SF11"
//! absorption = "0.1, 0.6, 0.9"           # an absorbing interior (σt per scene unit: RGB in
//!                                        # [0, 1], or one number): Beer–Lambert colour with
//!                                        # volpath or volpathmis
//! ```
//!
//! Each value is checked where it is used; a mistake is an error naming the file, the line
//! and what is known.

use crate::diag::{Diagnostic, Result, Span};
use crate::ir::{Bsdf, Emitter, Ior, Scene, SpectrumDesc};
use std::path::Path;
use std::sync::Arc;

const KEYS: &[&str] = &[
    "glass",
    "reflectance",
    "conductor",
    "emission",
    "absorption",
];

/// The span of the first line of `text` containing `needle` (for located errors).
fn find(file: &Arc<std::path::PathBuf>, text: &str, needle: &str) -> Span {
    match text.find(needle) {
        Some(off) => Span::from_offset(file, text, off),
        None => Span::new(file.clone(), 1, 1),
    }
}

/// Applies the bindings in `text` (read from `path`) to `scene`; returns one line per change.
pub fn apply(scene: &mut Scene, text: &str, path: &Path) -> Result<Vec<String>> {
    let file = Arc::new(path.to_path_buf());
    let table: toml::Table = text.parse().map_err(|e: toml::de::Error| {
        let span = e.span().map_or(Span::new(file.clone(), 1, 1), |r| {
            Span::from_offset(&file, text, r.start)
        });
        Diagnostic::at(&span, format!("not a valid binding file: {}", e.message()))
    })?;
    let mut log = Vec::new();
    for (section, value) in &table {
        if section != "shape" {
            return Err(Diagnostic::at(
                &find(&file, text, section),
                format!("unknown section [{section}]"),
            )
            .with_hint("bindings go in [shape.ID] sections"));
        }
        let Some(shapes) = value.as_table() else {
            return Err(Diagnostic::at(
                &find(&file, text, section),
                "expected [shape.ID] sections",
            ));
        };
        for (id, entry) in shapes {
            let here = find(&file, text, &format!("shape.{id}"));
            let Some(index) = scene
                .shapes
                .iter()
                .position(|s| s.id.as_deref() == Some(id))
            else {
                let known: Vec<&str> = scene
                    .shapes
                    .iter()
                    .filter_map(|s| s.id.as_deref())
                    .collect();
                return Err(Diagnostic::at(
                    &here,
                    format!("no shape with id \"{id}\" in the scene"),
                )
                .with_hint(if known.is_empty() {
                    "the scene names no shapes (give them an id attribute)".to_string()
                } else {
                    format!("shapes with ids: {}", known.join(", "))
                }));
            };
            let Some(entry) = entry.as_table() else {
                return Err(Diagnostic::at(
                    &here,
                    format!("[shape.{id}] must be a table of {}", KEYS.join(", ")),
                ));
            };
            for (key, v) in entry {
                let at = find(
                    &file,
                    &text[text.find(&format!("shape.{id}")).unwrap_or(0)..],
                    key,
                );
                let at = Span::new(file.clone(), here.line + at.line - 1, at.col);
                if key == "absorption" {
                    let sigma_t = absorption(v, &at)?;
                    let shape = &mut scene.shapes[index];
                    shape.media.interior = Some(Box::new(crate::ir::Medium {
                        kind: crate::ir::MediumKind::Homogeneous,
                        sigma_t: crate::ir::Volume::Value(sigma_t),
                        albedo: crate::ir::Volume::Value(SpectrumDesc::Uniform(0.0)),
                        scale: 1.0,
                        sample_emitters: true,
                        spectral_extinction: true,
                        phase: crate::ir::Phase::Isotropic,
                        emission: None,
                        id: Some(format!("{id}-absorption")),
                        span: at.clone(),
                    }));
                    log.push(format!("shape \"{id}\": absorption = {v}"));
                    continue;
                }
                let Some(name) = v.as_str() else {
                    return Err(Diagnostic::at(&at, format!("{key} must be a string")));
                };
                let shape = &mut scene.shapes[index];
                match key.as_str() {
                    "glass" => {
                        let g = crate::spectral::glass::lookup(name).ok_or_else(|| {
                            Diagnostic::at(&at, format!("unknown glass \"{name}\""))
                                .with_hint("`spektral glass --list` lists the catalogue")
                        })?;
                        shape.bsdf = Some(Bsdf::Dielectric {
                            int_ior: Ior::Glass(g.name.clone()),
                            ext_ior: Ior::Value(1.000277),
                            specular_reflectance: SpectrumDesc::Uniform(1.0),
                            specular_transmittance: SpectrumDesc::Uniform(1.0),
                        });
                    }
                    "reflectance" => {
                        named_spectrum(name, &at)?;
                        shape.bsdf = Some(Bsdf::Diffuse {
                            reflectance: SpectrumDesc::Named(name.to_string()),
                        });
                    }
                    "conductor" => {
                        if crate::spectral::metals::mitsuba_preset(name).is_none() {
                            return Err(Diagnostic::at(
                                &at,
                                format!("unknown conductor \"{name}\""),
                            )
                            .with_hint(format!(
                                "Mitsuba's presets: {}",
                                crate::spectral::metals::mitsuba_preset_names().join(", ")
                            )));
                        }
                        shape.bsdf = Some(Bsdf::Conductor {
                            ior: crate::ir::ConductorIor::Preset(name.to_string()),
                            specular_reflectance: SpectrumDesc::Uniform(1.0),
                        });
                    }
                    "emission" => {
                        named_spectrum(name, &at)?;
                        shape.emitter = Some(Emitter::Area {
                            directional: false,
                            radiance: SpectrumDesc::Named(name.to_string()),
                            span: at.clone(),
                        });
                    }
                    other => {
                        return Err(Diagnostic::at(&at, format!("unknown binding \"{other}\""))
                            .with_hint(format!("a shape takes {}", KEYS.join(", "))));
                    }
                }
                log.push(format!("shape \"{id}\": {key} = \"{name}\""));
            }
        }
    }
    Ok(log)
}

/// An absorption coefficient: one non-negative number, or "r, g, b" in [0, 1].
fn absorption(v: &toml::Value, at: &Span) -> Result<SpectrumDesc> {
    let bad = || {
        Diagnostic::at(
            at,
            "absorption must be a number ≥ 0 or \"r, g, b\" in [0, 1]",
        )
        .with_hint("e.g. absorption = 0.5 or absorption = \"0.1, 0.6, 0.9\" (per scene unit)")
    };
    if let Some(x) = v.as_float().or(v.as_integer().map(|i| i as f64)) {
        return if x >= 0.0 && x.is_finite() {
            Ok(SpectrumDesc::Uniform(x))
        } else {
            Err(bad())
        };
    }
    let text = v.as_str().ok_or_else(bad)?;
    let c: Vec<f64> = text
        .split(',')
        .map(|t| t.trim().parse::<f64>())
        .collect::<std::result::Result<_, _>>()
        .map_err(|_| bad())?;
    match c.as_slice() {
        [r, g, b] if c.iter().all(|x| (0.0..=1.0).contains(x)) => {
            Ok(SpectrumDesc::Rgb([*r, *g, *b]))
        }
        _ => Err(bad()),
    }
}

fn named_spectrum(name: &str, at: &Span) -> Result<()> {
    if crate::spectral::named::lookup(name).is_none() {
        return Err(Diagnostic::at(at, format!("unknown named spectrum \"{name}\""))
            .with_hint("named spectra are colorchecker:<patch>, cie:<illuminant> (D65, A, FL11, LED-B1, ...)"));
    }
    Ok(())
}
