//! Medium plugins, both directions: `homogeneous` and `heterogeneous` (`<medium>` →
//! `ir::Medium`), the `interior`/`exterior` media of shapes and the sensor's medium, and
//! writing media back as top-level definitions that shapes and the sensor reference.
//!
//! Parameters (both types, Mitsuba 3.9.1's defaults): `sigma_t` (1; a float, `<rgb>` (a
//! reflectance-like RGB in [0, 1], as Mitsuba requires) or `<spectrum>`, or for
//! `heterogeneous` a `<volume>`), `albedo` (0.75; also a `<volume>` for both), `scale`
//! (1), `sample_emitters` (true), `has_spectral_extinction` (true) and one nested
//! `<phase>` (isotropic when none).
//!
//! Reference scenes: golden/media-*, Mitsuba's participating_media suite. (README.md, the
//! plugin table, rows `medium | homogeneous`, `medium | heterogeneous`.)

use super::props::{Object, Props, SpecUse, Value};
use super::scene::{Reader, Site};
use super::write::Writer;
use crate::diag::{Diagnostic, Result};
use crate::ir::{Medium, MediumKind, Phase, ShapeMedia, SpectrumDesc, Volume};

/// The medium types spektral reads, by XML name.
pub(crate) const PLUGINS: &[(&str, Reader<Medium>)] = &[
    ("homogeneous", |p, s| read(p, s, MediumKind::Homogeneous)),
    ("heterogeneous", |p, s| {
        read(p, s, MediumKind::Heterogeneous)
    }),
];

fn read(props: &Props, site: &Site, kind: MediumKind) -> Result<Medium> {
    let sigma_t = volume_property(props, "sigma_t", 1.0)?;
    if kind == MediumKind::Homogeneous {
        if let Volume::Grid(g) = &sigma_t {
            return Err(Diagnostic::at(
                &g.span,
                "a homogeneous medium needs a constant sigma_t, not a grid",
            )
            .with_hint("use <medium type=\"heterogeneous\"> for a sigma_t that varies in space"));
        }
    }
    let albedo = volume_property(props, "albedo", 0.75)?;
    let scale = match props.float("scale")? {
        None => 1.0,
        Some((s, p)) if s >= 0.0 => {
            let _ = p;
            s
        }
        Some((s, p)) => {
            return Err(Diagnostic::at(
                &p.value_span,
                format!("{}: scale must be ≥ 0, found {s}", props.what),
            ));
        }
    };
    let sample_emitters = props.boolean("sample_emitters", true)?;
    let spectral_extinction = props.boolean("has_spectral_extinction", true)?;
    let phase = match props.single_object("phase")? {
        Some((Object::Phase(ph), _)) => ph.clone(),
        _ => Phase::Isotropic,
    };
    props.finish(&[
        "sigma_t",
        "albedo",
        "scale",
        "sample_emitters",
        "has_spectral_extinction",
        "a phase",
    ])?;
    Ok(Medium {
        kind,
        sigma_t,
        albedo,
        scale,
        sample_emitters,
        spectral_extinction,
        phase,
        emission: None,
        id: site.node.attr_value("id").map(str::to_string),
        span: site.node.span.clone(),
    })
}

/// A property Mitsuba reads with `props.volume`: a nested `<volume>`, or a float, `<rgb>`
/// or `<spectrum>` (which Mitsuba wraps in a `constvolume`).
pub(crate) fn volume_property(props: &Props, name: &str, default: f64) -> Result<Volume> {
    if let Some(p) = props.find(name) {
        if let Value::Object(o) = &p.value {
            return match o {
                Object::Volume(v) => {
                    p.used.set(true);
                    Ok(v.clone())
                }
                _ => Err(props.wrong_type(p, "a float, <rgb>, <spectrum> or <volume>")),
            };
        }
    }
    let s = props.spectrum(name, default, SpecUse::Reflectance)?;
    check_non_negative(&s, props, name)?;
    Ok(Volume::Value(s))
}

/// Negative extinctions and albedos have no meaning: a located error (Mitsuba takes them
/// silently and renders NaN).
pub(crate) fn check_non_negative(s: &SpectrumDesc, props: &Props, name: &str) -> Result<()> {
    let negative = match s {
        SpectrumDesc::Uniform(v) => *v < 0.0,
        SpectrumDesc::Pointwise { values, .. } => values.iter().any(|v| *v < 0.0),
        _ => false,
    };
    if negative {
        let span = props.find(name).map_or(&props.span, |p| &p.value_span);
        return Err(
            Diagnostic::at(span, format!("\"{name}\" of {} is negative", props.what))
                .with_hint("extinction and albedo must be ≥ 0"),
        );
    }
    Ok(())
}

/// A shape's `interior` and `exterior` media (any other nested medium is an error).
pub(crate) fn shape_media(props: &Props) -> Result<ShapeMedia> {
    let mut media = ShapeMedia::default();
    for (o, p) in props.objects("medium") {
        let Object::Medium(m) = o else { continue };
        let slot = match p.name.as_str() {
            "interior" if !p.anonymous => &mut media.interior,
            "exterior" if !p.anonymous => &mut media.exterior,
            _ => {
                return Err(Diagnostic::at(
                    &p.span,
                    format!(
                        "a medium of {} must be named interior or exterior",
                        props.what
                    ),
                )
                .with_hint("e.g. <ref id=\"fog\" name=\"interior\"/>"));
            }
        };
        *slot = Some(Box::new(m.clone()));
    }
    Ok(media)
}

/// The sensor's medium: its one nested medium, whatever its name (as Mitsuba reads it).
pub(crate) fn sensor_medium(props: &Props) -> Result<Option<Box<Medium>>> {
    Ok(match props.single_object("medium")? {
        Some((Object::Medium(m), _)) => Some(Box::new(m.clone())),
        _ => None,
    })
}

// ---------------------------------------------------------------------------------------------
// Writing.

impl Writer<'_> {
    /// Writes every distinct medium of the scene once, at the top level with an id, so
    /// that shapes and the sensor can reference it (two shapes sharing a medium keep
    /// sharing it).
    pub(crate) fn media(&mut self, scene: &crate::ir::Scene) -> Result<()> {
        for m in scene.media() {
            if self.media.iter().any(|(known, _)| known == m) {
                continue;
            }
            let mut id = m.id.clone().unwrap_or_else(|| "medium".to_string());
            if self.ids.contains(&id) || self.media.iter().any(|(_, i)| *i == id) {
                let base = id.clone();
                let mut n = 1;
                while self.ids.contains(&id) || self.media.iter().any(|(_, i)| *i == id) {
                    n += 1;
                    id = format!("{base}_{n}");
                }
            }
            self.medium(m, &id)?;
            self.ids.insert(id.clone());
            self.media.push((m.clone(), id));
        }
        Ok(())
    }

    fn medium(&mut self, m: &Medium, id: &str) -> Result<()> {
        let span = &m.span;
        self.open(&format!(
            "<medium type=\"{}\" id=\"{}\">",
            m.kind.plugin_name(),
            super::write::esc(id)
        ));
        if m.emission.is_some() {
            self.notes.push(format!(
                "{span}: Mitsuba 3.9.1 has no emitting media: the emission of medium `{id}` is dropped"
            ));
        }
        self.volume("sigma_t", &m.sigma_t, span)?;
        self.volume("albedo", &m.albedo, span)?;
        self.float("scale", m.scale, span, "the medium's scale")?;
        self.line(&format!(
            "<boolean name=\"sample_emitters\" value=\"{}\"/>",
            m.sample_emitters
        ));
        if !m.spectral_extinction {
            self.line("<boolean name=\"has_spectral_extinction\" value=\"false\"/>");
        }
        self.phase(&m.phase, None, span)?;
        self.close("medium");
        Ok(())
    }

    /// `<ref>`s to the media written by [`Writer::media`], inside a shape.
    pub(crate) fn shape_media_refs(&mut self, media: &ShapeMedia) {
        for (name, m) in [("interior", &media.interior), ("exterior", &media.exterior)] {
            if let Some(m) = m {
                let id = self.medium_id(m);
                self.line(&format!(
                    "<ref id=\"{}\" name=\"{name}\"/>",
                    super::write::esc(&id)
                ));
            }
        }
    }

    /// The `<ref>` to the sensor's medium, inside the sensor.
    pub(crate) fn sensor_medium_ref(&mut self, m: &Option<Box<Medium>>) {
        if let Some(m) = m {
            let id = self.medium_id(m);
            self.line(&format!(
                "<ref id=\"{}\" name=\"medium\"/>",
                super::write::esc(&id)
            ));
        }
    }

    fn medium_id(&self, m: &Medium) -> String {
        self.media
            .iter()
            .find(|(known, _)| known == m)
            .map(|(_, id)| id.clone())
            .expect("every medium was written by Writer::media first")
    }
}
