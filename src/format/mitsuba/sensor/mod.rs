//! Sensor plugins: `perspective`, `thinlens` and `orthographic` (here), the measuring
//! sensors `radiancemeter`, `irradiancemeter` and `distant` and the `batch` of sensors (one
//! file each), with their film and sampler, and the sensor of a scene that has none
//! (Mitsuba's defaults).
//!
//! Every property Mitsuba 3.9.1 reads on these is read: its sensor base (`shutter_open`,
//! `shutter_close`, `srf`), its projective-camera base (`near_clip`, `far_clip`, and
//! `focus_distance`, which only the thin lens uses: Mitsuba reads it on all three), the
//! field of view (`fov`, `fov_axis`, `focal_length`), `principal_point_offset_x/y` on
//! `perspective` (the thin lens and orthographic cameras do not read it) and `aperture_radius`
//! on `thinlens`. The shutter times only matter for animated transforms, which neither
//! Mitsuba's XML nor spektral has: they are checked (open ≤ close, as Mitsuba) and change
//! nothing.

mod batch;
mod distant;
mod irradiancemeter;
mod radiancemeter;

use super::defaults::{DEFAULT_FAR_CLIP, DEFAULT_FOCAL_LENGTH_MM, DEFAULT_NEAR_CLIP};
use super::film::default_film;
use super::props::{Object, Props, SpecUse};
use super::sampler::default_sampler;
use super::scene::Reader;
use super::write::Writer;
use crate::diag::{Diagnostic, Result, Span};
use crate::ir::fov::{focal_length_to_diagonal_fov, fov_to_x};
use crate::ir::{DistantTarget, Film, Fov, FovAxis, Sensor, SensorKind, SpectrumDesc};
use glam::{DMat3, DMat4};

/// The sensor types spektral reads, by XML name.
pub(crate) const PLUGINS: &[(&str, Reader<Sensor>)] = &[
    ("perspective", |p, _| sensor(p, "perspective")),
    ("orthographic", |p, _| sensor(p, "orthographic")),
    ("thinlens", |p, _| sensor(p, "thinlens")),
    ("radiancemeter", |p, _| radiancemeter::read(p)),
    ("irradiancemeter", |p, _| irradiancemeter::read(p)),
    ("distant", |p, _| distant::read(p)),
    ("batch", |p, _| batch::read(p)),
];

/// What every sensor reads (Mitsuba's sensor base): its film, sampler and medium, the
/// shutter times and the response curve.
struct Base {
    film: Film,
    sampler: crate::ir::Sampler,
    medium: Option<Box<crate::ir::Medium>>,
    srf: Option<(SpectrumDesc, Span)>,
}

/// The names [`base`] reads, for the list of what a sensor reads.
const BASE_READS: &[&str] = &[
    "shutter_open",
    "shutter_close",
    "srf",
    "a film",
    "a sampler",
    "a medium",
];

fn base(props: &Props) -> Result<Base> {
    let medium = super::medium::sensor_medium(props)?;
    let film = match props.single_object("film")? {
        Some((Object::Film(f), _)) => f.clone(),
        _ => default_film(),
    };
    let sampler = match props.single_object("sampler")? {
        Some((Object::Sampler(s), _)) => s.clone(),
        _ => default_sampler(),
    };
    shutter(props)?;
    let srf = srf(props)?;
    if let (Some((_, span)), false) = (&srf, film.bands.is_empty()) {
        return Err(Diagnostic::at(
            span,
            format!("{}: a sensor srf beside a specfilm's sensitivity curves", props.what),
        )
        .with_hint("Mitsuba 3.9.1 refuses it too (\"Spectral response function defined previously in sensor, but another was found in film\"); fold the srf into the bands"));
    }
    Ok(Base {
        film,
        sampler,
        medium,
        srf,
    })
}

impl Base {
    fn sensor(self, kind: SensorKind, to_world: DMat4, props: &Props) -> Sensor {
        Sensor {
            kind,
            to_world,
            // Only the projective cameras clip; the others never read these.
            near_clip: DEFAULT_NEAR_CLIP,
            far_clip: DEFAULT_FAR_CLIP,
            film: self.film,
            sampler: self.sampler,
            medium: self.medium,
            srf: self.srf,
            span: props.span.clone(),
        }
    }
}

/// Mitsuba's check of the meters and the distant sensor: a film of one pixel.
fn one_pixel_film(props: &Props, film: &Film) -> Result<()> {
    if (film.width, film.height) == (1, 1) {
        return Ok(());
    }
    let at = props
        .objects("film")
        .first()
        .map_or(&props.span, |(_, p)| &p.span);
    Err(Diagnostic::at(
        at,
        format!(
            "{} records on a film of 1×1 pixels, found {}×{}",
            props.what, film.width, film.height
        ),
    )
    .with_hint("give it <film type=\"hdrfilm\"> with width and height 1 (Mitsuba 3.9.1 requires it too: \"This sensor only supports films of size 1x1 Pixels!\"; without a film it is 768×576)"))
}

/// An irradiance meter stands inside the shape it measures on: one anywhere else (at the
/// top level, in a batch, by reference) is refused (Mitsuba 3.9.1 loads it and crashes
/// when it renders).
pub(crate) fn check_placed(s: &Sensor) -> Result<()> {
    match &s.kind {
        SensorKind::IrradianceMeter { shape } if shape.span == s.span => Err(Diagnostic::at(
            &s.span,
            "an irradiancemeter must be a child of the <shape> it measures on",
        )
        .with_hint("put <sensor type=\"irradiancemeter\"> inside a <shape>")),
        _ => Ok(()),
    }
}

/// The sensor of a scene that has none: Mitsuba's `perspective` defaults.
pub(crate) fn default_sensor(span: Span) -> Sensor {
    let film = default_film();
    let fov_x = fov_to_x(
        focal_length_to_diagonal_fov(DEFAULT_FOCAL_LENGTH_MM),
        FovAxis::Diagonal,
        film.width,
        film.height,
    );
    Sensor {
        kind: SensorKind::Perspective {
            fov_x,
            principal_point_offset: [0.0; 2],
        },
        to_world: DMat4::IDENTITY,
        near_clip: DEFAULT_NEAR_CLIP,
        far_clip: DEFAULT_FAR_CLIP,
        film,
        sampler: default_sampler(),
        medium: None,
        srf: None,
        span,
    }
}

fn sensor(props: &Props, ty: &str) -> Result<Sensor> {
    let Base {
        film,
        sampler,
        medium,
        srf,
    } = base(props)?;
    let (to_world, to_world_span) = props
        .transform("to_world")?
        .map_or((DMat4::IDENTITY, props.span.clone()), |(m, p)| {
            (m, p.span.clone())
        });
    let near_clip = props.positive_float("near_clip", DEFAULT_NEAR_CLIP, false)?;
    let far_clip = props.positive_float("far_clip", DEFAULT_FAR_CLIP, false)?;
    if far_clip <= near_clip {
        return Err(Diagnostic::at(
            &props.span,
            format!(
                "{}: far_clip ({far_clip}) must exceed near_clip ({near_clip})",
                props.what
            ),
        ));
    }
    // The projective base reads focus_distance on every camera; only the thin lens uses it.
    let focus_distance = props.positive_float("focus_distance", far_clip, false)?;
    if ty == "orthographic" {
        props.finish(&[
            "to_world",
            "near_clip",
            "far_clip",
            "focus_distance",
            "shutter_open",
            "shutter_close",
            "a film",
            "a sampler",
            "a medium",
        ])?;
        return Ok(Sensor {
            kind: SensorKind::Orthographic,
            to_world,
            near_clip,
            far_clip,
            film,
            sampler,
            medium,
            srf,
            span: props.span.clone(),
        });
    }
    let fov_x = sensor_fov_x(props, &film)?;
    let kind = if ty == "thinlens" {
        let Some((aperture_radius, p)) = props.float("aperture_radius")? else {
            return Err(Diagnostic::at(
                &props.span,
                "sensor \"thinlens\" needs an aperture_radius",
            )
            .with_hint(
                "add <float name=\"aperture_radius\" value=\"0.1\"/> (Mitsuba requires it too)",
            ));
        };
        if aperture_radius < 0.0 {
            return Err(Diagnostic::at(
                &p.value_span,
                format!("aperture_radius must be ≥ 0, found {aperture_radius}"),
            ));
        }
        // Mitsuba: "Scale factors in the camera-to-world transformation are not allowed!"
        let lin = DMat3::from_mat4(to_world);
        let scaled = [lin.x_axis, lin.y_axis, lin.z_axis]
            .iter()
            .any(|c| (c.length() - 1.0).abs() > 1e-3);
        if scaled {
            return Err(Diagnostic::at(
                &to_world_span,
                "the to_world of sensor \"thinlens\" scales (Mitsuba does not allow that)",
            )
            .with_hint("use only rotations, translations and lookat"));
        }
        SensorKind::ThinLens {
            fov_x,
            aperture_radius,
            focus_distance,
        }
    } else {
        let offset = |name| props.float(name).map(|v| v.map_or(0.0, |(v, _)| v));
        SensorKind::Perspective {
            fov_x,
            principal_point_offset: [
                offset("principal_point_offset_x")?,
                offset("principal_point_offset_y")?,
            ],
        }
    };
    let mut reads = vec![
        "to_world",
        "fov",
        "fov_axis",
        "focal_length",
        "near_clip",
        "far_clip",
        "focus_distance",
        "shutter_open",
        "shutter_close",
        "a film",
        "a sampler",
        "a medium",
    ];
    if ty == "thinlens" {
        reads.push("aperture_radius");
    } else {
        reads.extend(["principal_point_offset_x", "principal_point_offset_y"]);
    }
    props.finish(&reads)?;
    Ok(Sensor {
        kind,
        to_world,
        near_clip,
        far_clip,
        film,
        sampler,
        medium,
        srf,
        span: props.span.clone(),
    })
}

/// `shutter_open` and `shutter_close` (default 0, 0): read and checked as Mitsuba does.
fn shutter(props: &Props) -> Result<()> {
    let open = props.float("shutter_open")?.map_or(0.0, |(v, _)| v);
    if let Some((close, p)) = props.float("shutter_close")? {
        if close < open {
            return Err(Diagnostic::at(
                &p.value_span,
                format!("shutter_close ({close}) is before shutter_open ({open})"),
            )
            .with_hint("the shutter must open before it closes (Mitsuba rejects it too)"));
        }
    } else if open > 0.0 {
        let p = props.find("shutter_open").unwrap();
        return Err(Diagnostic::at(
            &p.value_span,
            format!("shutter_open ({open}) is after the default shutter_close (0)"),
        )
        .with_hint("give shutter_close too (Mitsuba rejects this as well)"));
    }
    Ok(())
}

/// `srf`, a sensor response curve: Mitsuba 3.9.1 (spectral variants) weights the radiance
/// at each wavelength by it before the film's colour matching (measured: a curve of 2
/// everywhere doubles the image, a 400–500 nm box keeps only that light).
fn srf(props: &Props) -> Result<Option<(SpectrumDesc, Span)>> {
    let Some(p) = props.find("srf") else {
        return Ok(None);
    };
    let span = p.span.clone();
    Ok(Some((
        props.spectrum("srf", 1.0, SpecUse::Unbounded)?,
        span,
    )))
}

/// The horizontal field of view of a perspective or thin-lens camera, from Mitsuba's
/// `fov`/`fov_axis`/`focal_length`.
fn sensor_fov_x(props: &Props, film: &Film) -> Result<f64> {
    Ok(read_fov(props)?.x_degrees(film.width, film.height))
}

/// The field of view as written: fov and fov_axis, or focal_length (default 50 mm), read
/// as Mitsuba's perspective sensor and projector do.
pub(crate) fn read_fov(props: &Props) -> Result<Fov> {
    // Mitsuba reads fov_axis only together with fov: beside focal_length it is unused.
    let fov_axis = if props.has("fov") {
        props.string("fov_axis")?
    } else {
        None
    };
    let axis = match fov_axis {
        None => FovAxis::X,
        Some((s, p)) => match s.to_ascii_lowercase().as_str() {
            "x" => FovAxis::X,
            "y" => FovAxis::Y,
            "diagonal" => FovAxis::Diagonal,
            "smaller" => FovAxis::Smaller,
            "larger" => FovAxis::Larger,
            _ => {
                return Err(
                    Diagnostic::at(&p.value_span, format!("unknown fov_axis \"{s}\""))
                        .with_hint("fov_axis is one of x, y, diagonal, smaller, larger"),
                );
            }
        },
    };
    Ok(if props.has("fov") && props.has("focal_length") {
        let p = props.find("focal_length").unwrap();
        return Err(Diagnostic::at(
            &p.span,
            format!("{}: give either fov or focal_length, not both", props.what),
        ));
    } else if let Some((fov, p)) = props.float("fov")? {
        if !(fov > 0.0 && fov < 180.0) {
            return Err(Diagnostic::at(
                &p.value_span,
                format!("fov must lie in (0, 180) degrees, found {fov}"),
            ));
        }
        Fov::Angle { degrees: fov, axis }
    } else {
        let f = match props.string("focal_length")? {
            None => DEFAULT_FOCAL_LENGTH_MM,
            Some((s, p)) => {
                let t = s.trim();
                let t = t.strip_suffix("mm").unwrap_or(t).trim();
                match t.parse::<f64>() {
                    Ok(v) if v.is_finite() && v > 0.0 => v,
                    _ => {
                        return Err(Diagnostic::at(
                            &p.value_span,
                            format!("focal_length \"{s}\" is not a positive length in millimetres"),
                        )
                        .with_hint("e.g. value=\"50mm\""));
                    }
                }
            }
        };
        Fov::FocalLength { mm: f }
    })
}

// ---------------------------------------------------------------------------------------------
// Writing.

impl Writer<'_> {
    pub(crate) fn sensor(&mut self, s: &Sensor) -> Result<()> {
        let span = &s.span;
        match &s.kind {
            SensorKind::Perspective {
                fov_x,
                principal_point_offset: [ppx, ppy],
            } => {
                if !(*fov_x > 0.0 && *fov_x < 180.0) {
                    return Err(Diagnostic::at(
                        span,
                        format!(
                            "a horizontal field of view of {fov_x}° has no Mitsuba form (it must lie in (0, 180))"
                        ),
                    ));
                }
                self.open("<sensor type=\"perspective\">");
                self.float("fov", *fov_x, span, "the field of view")?;
                self.line("<string name=\"fov_axis\" value=\"x\"/>");
                if *ppx != 0.0 || *ppy != 0.0 {
                    self.float(
                        "principal_point_offset_x",
                        *ppx,
                        span,
                        "the principal point offset",
                    )?;
                    self.float(
                        "principal_point_offset_y",
                        *ppy,
                        span,
                        "the principal point offset",
                    )?;
                }
            }
            SensorKind::Orthographic => self.open("<sensor type=\"orthographic\">"),
            SensorKind::ThinLens {
                fov_x,
                aperture_radius,
                focus_distance,
            } => {
                self.open("<sensor type=\"thinlens\">");
                self.float("fov", *fov_x, span, "the field of view")?;
                self.line("<string name=\"fov_axis\" value=\"x\"/>");
                self.float("aperture_radius", *aperture_radius, span, "aperture_radius")?;
                self.float("focus_distance", *focus_distance, span, "focus_distance")?;
            }
            SensorKind::RadianceMeter => self.open("<sensor type=\"radiancemeter\">"),
            // Written inside its shape (`shape_with_sensor`), which places it.
            SensorKind::IrradianceMeter { .. } => self.open("<sensor type=\"irradiancemeter\">"),
            SensorKind::Distant { target } => {
                self.open("<sensor type=\"distant\">");
                match target {
                    DistantTarget::BoundingSphere => {}
                    DistantTarget::Point(p) => {
                        let v = self.nums(&p.to_array(), ", ", span, "the distant target")?;
                        self.line(&format!("<point name=\"target\" value=\"{v}\"/>"));
                    }
                    DistantTarget::Shape(shape) => self.shape_named(shape, Some("target"), None)?,
                }
            }
            SensorKind::PovProjection { projection, .. } => {
                return Err(Diagnostic::at(
                    span,
                    format!(
                        "POV-Ray's `{}` camera has no Mitsuba sensor (Mitsuba has perspective, thinlens and orthographic projections)",
                        projection.keyword()
                    ),
                )
                .with_hint("give the POV scene a perspective or orthographic camera to translate it"));
            }
            SensorKind::Batch { sensors } => {
                self.open("<sensor type=\"batch\">");
                for sub in sensors {
                    if let SensorKind::IrradianceMeter { shape } = &sub.kind {
                        self.shape_named(shape, None, Some(sub))?;
                    } else {
                        self.sensor(sub)?;
                    }
                }
            }
        }
        if matches!(
            s.kind,
            SensorKind::Perspective { .. } | SensorKind::Orthographic | SensorKind::ThinLens { .. }
        ) {
            self.float("near_clip", s.near_clip, span, "near_clip")?;
            self.float("far_clip", s.far_clip, span, "far_clip")?;
        }
        if !matches!(
            s.kind,
            SensorKind::IrradianceMeter { .. } | SensorKind::Batch { .. }
        ) {
            self.matrix("to_world", &s.to_world, span, "the camera's to_world")?;
        }

        self.sampler(&s.sampler, span)?;
        if let Some((srf, srf_span)) = &s.srf {
            self.spectrum("srf", srf, super::write::Use::Unbounded, srf_span)?;
        }
        self.film(&s.film, span)?;
        self.sensor_medium_ref(&s.medium);
        self.close("sensor");
        Ok(())
    }
}
