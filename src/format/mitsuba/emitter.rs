//! Emitter plugins: `area` and `directionalarea` (inside a shape; the latter emits only
//! along the normal, so Mitsuba's path tracers never see its light: see `ir::Emitter`), `point`, `constant`, `spot`, `directional`,
//! `envmap` (a file path), `projector` (its field of view as written: the image that sets
//! its aspect is read at bind time). Each also takes the medium it stands in, which
//! changes nothing in the image (see `emitter`).

use super::props::{Object, Props, SpecUse, Value};
use super::scene::Reader;
use super::sensor::read_fov;
use super::write::{Use, Writer, esc};
use super::xml::resolve_file;
use crate::diag::{Diagnostic, Result, Span};
use crate::ir::{Emitter, Fov, FovAxis};
use glam::{DMat3, DMat4, DVec3};
use std::path::PathBuf;

/// The emitter types spektral reads, by XML name.
pub(crate) const PLUGINS: &[(&str, Reader<Emitter>)] = &[
    ("area", |p, s| emitter(p, "area", s.search_paths)),
    ("directionalarea", |p, s| {
        emitter(p, "directionalarea", s.search_paths)
    }),
    ("point", |p, s| emitter(p, "point", s.search_paths)),
    ("constant", |p, s| emitter(p, "constant", s.search_paths)),
    ("spot", |p, s| emitter(p, "spot", s.search_paths)),
    ("directional", |p, s| {
        emitter(p, "directional", s.search_paths)
    }),
    ("envmap", |p, s| emitter(p, "envmap", s.search_paths)),
    ("projector", |p, s| emitter(p, "projector", s.search_paths)),
];

fn emitter(props: &Props, ty: &str, search_paths: &[PathBuf]) -> Result<Emitter> {
    let span = props.span.clone();
    // Every Mitsuba emitter reads how often next-event estimation picks it: it changes the
    // noise, not the image, and spektral picks emitters uniformly.
    props.positive_float("sampling_weight", 1.0, true)?;
    // Every Mitsuba emitter also reads the medium it stands in (nested or by <ref>, any
    // name); only a particle tracer starting at the emitter would use it. Mitsuba's
    // camera-side tracers, like spektral's, go by the medium the path is in: no effect.
    props.single_object("medium")?;
    let e = match ty {
        // `directionalarea` reads what `area` reads; it emits only along the normal.
        "area" | "directionalarea" => {
            let radiance = props.spectrum_or_texture("radiance", 1.0, SpecUse::Emission)?;
            if let Some(p) = props.find("to_world") {
                let what = if ty == "area" {
                    "an area emitter".to_string()
                } else {
                    format!("emitter \"{ty}\"")
                };
                return Err(Diagnostic::at(
                    &p.span,
                    format!(
                        "{what} takes no to_world: it inherits its shape's (Mitsuba rejects it too)"
                    ),
                )
                .with_hint("move the transform to the shape"));
            }
            props.finish(&["sampling_weight", "radiance"])?;
            Emitter::Area {
                radiance,
                directional: ty == "directionalarea",
                span,
            }
        }
        "point" => {
            let position = if props.has("position") {
                if let Some(p) = props.find("to_world") {
                    return Err(Diagnostic::at(
                        &p.span,
                        "emitter \"point\": give either position or to_world, not both",
                    ));
                }
                props.vector("position")?.unwrap()
            } else {
                let m = to_world_or_identity(props)?;
                m.transform_point3(DVec3::ZERO)
            };
            let intensity = props.spectrum("intensity", 1.0, SpecUse::Emission)?;
            props.finish(&["sampling_weight", "position", "to_world", "intensity"])?;
            Emitter::Point {
                position,
                intensity,
                span,
            }
        }
        "constant" => {
            let radiance = props.spectrum("radiance", 1.0, SpecUse::Emission)?;
            // Mitsuba reads a to_world; a uniform environment looks the same any way round.
            props.transform("to_world")?;
            props.finish(&["sampling_weight", "radiance", "to_world"])?;
            Emitter::Constant { radiance, span }
        }
        "spot" => {
            let intensity = props.spectrum("intensity", 1.0, SpecUse::Emission)?;
            let to_world = to_world_or_identity(props)?;
            let cutoff_span = props.find("cutoff_angle").map(|p| p.value_span.clone());
            let cutoff_angle = props.positive_float("cutoff_angle", 20.0, false)?;
            if cutoff_angle > 180.0 {
                return Err(Diagnostic::at(
                    cutoff_span.as_ref().unwrap_or(&span),
                    format!(
                        "cutoff_angle of emitter \"spot\" must be at most 180 degrees, found {cutoff_angle}"
                    ),
                ));
            }
            let beam_span = props.find("beam_width").map(|p| p.value_span.clone());
            let beam_width = props.positive_float("beam_width", cutoff_angle * 0.75, true)?;
            if beam_width > cutoff_angle {
                return Err(Diagnostic::at(
                    beam_span.as_ref().unwrap_or(&span),
                    format!(
                        "beam_width ({beam_width}) of emitter \"spot\" exceeds its cutoff_angle ({cutoff_angle})"
                    ),
                )
                .with_hint("the beam is the fully lit core of the cone: beam_width ≤ cutoff_angle (Mitsuba asserts this)"));
            }
            let texture = match props.find("texture") {
                None => None,
                Some(p) => match &p.value {
                    Value::Object(Object::Texture(t)) => {
                        p.used.set(true);
                        Some(Box::new(t.clone()))
                    }
                    _ => {
                        return Err(
                            props.wrong_type(p, "a <texture> (Mitsuba: it must vary spatially)")
                        );
                    }
                },
            };
            props.finish(&[
                "sampling_weight",
                "intensity",
                "cutoff_angle",
                "beam_width",
                "texture",
                "to_world",
            ])?;
            check_invertible(&to_world, "spot", &span)?;
            Emitter::Spot {
                to_world,
                intensity,
                cutoff_angle,
                beam_width,
                texture,
                span,
            }
        }
        "directional" => {
            let direction = if props.has("direction") {
                if let Some(p) = props.find("to_world") {
                    return Err(Diagnostic::at(
                        &p.span,
                        "emitter \"directional\": give either direction or to_world, not both",
                    ));
                }
                let vspan = props
                    .find("direction")
                    .map(|p| p.value_span.clone())
                    .unwrap();
                let d = props.vector("direction")?.unwrap();
                d.try_normalize().ok_or_else(|| {
                    Diagnostic::at(&vspan, "the direction of emitter \"directional\" is zero")
                })?
            } else {
                let m = to_world_or_identity(props)?;
                m.transform_vector3(DVec3::Z)
                    .try_normalize()
                    .ok_or_else(|| {
                        Diagnostic::at(
                            &span,
                            "the to_world of emitter \"directional\" maps +z to zero",
                        )
                    })?
            };
            let irradiance = props.spectrum("irradiance", 1.0, SpecUse::Emission)?;
            props.finish(&["sampling_weight", "irradiance", "direction", "to_world"])?;
            Emitter::Directional {
                direction,
                irradiance,
                span,
            }
        }
        "projector" => {
            // Mitsuba reads the irradiance as a texture: an RGB is a reflectance-like colour
            // in [0, 1], a float a flat spectrum (default 1, a 1×1 image); D65·scale
            // multiplies it. A bitmap gives its
            // texels times scale, and its resolution sets the aspect ratio (bind reads it).
            let irradiance = props.spectrum_or_texture("irradiance", 1.0, SpecUse::Reflectance)?;
            let scale = props.positive_float("scale", 1.0, true)?;
            let to_world = to_world_or_identity(props)?;
            let fov = read_fov(props)?;
            props.finish(&[
                "sampling_weight",
                "irradiance",
                "scale",
                "to_world",
                "fov",
                "fov_axis",
                "focal_length",
            ])?;
            check_invertible(&to_world, "projector", &span)?;
            Emitter::Projector {
                to_world,
                irradiance,
                scale,
                fov,
                span,
            }
        }
        "envmap" => {
            let Some((name, p)) = props.string("filename")? else {
                return Err(Diagnostic::at(&span, "emitter \"envmap\" needs a filename")
                    .with_hint("add <string name=\"filename\" value=\"sky.exr\"/>"));
            };
            let filename = resolve_file(name, &p.base_dir, search_paths).ok_or_else(|| {
                Diagnostic::at(
                    &p.value_span,
                    format!("environment map \"{name}\" not found"),
                )
                .with_hint(super::xml::looked_in(name, &p.base_dir, search_paths))
            })?;
            let scale = match props.float("scale")? {
                None => 1.0,
                Some((v, _)) if v >= 0.0 => v,
                Some((v, p)) => {
                    return Err(Diagnostic::at(
                        &p.value_span,
                        format!("scale of emitter \"envmap\" must be ≥ 0, found {v}"),
                    ));
                }
            };
            let to_world = to_world_or_identity(props)?;
            // Mitsuba's default; spektral's sampling has no compensation term to turn on.
            props.boolean("mis_compensation", false)?;
            props.finish(&[
                "sampling_weight",
                "filename",
                "scale",
                "to_world",
                "mis_compensation",
            ])?;
            check_invertible(&to_world, "envmap", &span)?;
            Emitter::Envmap {
                filename,
                scale,
                to_world,
                span,
            }
        }
        _ => unreachable!(),
    };
    Ok(e)
}

/// An emitter's `to_world`, the identity when absent.
fn to_world_or_identity(props: &Props) -> Result<DMat4> {
    Ok(props
        .transform("to_world")?
        .map_or(DMat4::IDENTITY, |(m, _)| m))
}

/// A spot, projector or envmap frame must be invertible (its rays are mapped back through it).
fn check_invertible(to_world: &DMat4, ty: &str, span: &Span) -> Result<()> {
    if DMat3::from_mat4(*to_world).determinant() == 0.0 {
        return Err(Diagnostic::at(
            span,
            format!("the to_world of emitter \"{ty}\" is singular"),
        ));
    }
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// Writing.

impl Writer<'_> {
    pub(crate) fn emitter(&mut self, e: &Emitter) -> Result<()> {
        match e {
            Emitter::PovFog { span, .. } => {
                return Err(Diagnostic::at(
                    span,
                    "POV-Ray's fog (a blend toward the fog colour along camera rays) has no Mitsuba form",
                )
                .with_hint("render the POV scene with spektral, or replace the fog by a `media` (a scattering medium Mitsuba keeps)"));
            }
            Emitter::Area {
                radiance,
                directional,
                span,
            } => {
                self.open(if *directional {
                    "<emitter type=\"directionalarea\">"
                } else {
                    "<emitter type=\"area\">"
                });
                self.spectrum("radiance", radiance, Use::Emission, span)?;
            }
            Emitter::Point {
                position,
                intensity,
                span,
            } => {
                self.open("<emitter type=\"point\">");
                let p = self.nums(
                    &position.to_array(),
                    ", ",
                    span,
                    "the point light's position",
                )?;
                self.line(&format!("<point name=\"position\" value=\"{p}\"/>"));
                self.spectrum("intensity", intensity, Use::Emission, span)?;
            }
            Emitter::Constant { radiance, span } => {
                self.open("<emitter type=\"constant\">");
                self.spectrum("radiance", radiance, Use::Emission, span)?;
            }
            Emitter::Background { radiance, span } => {
                // Mitsuba has no environment that only camera rays and mirrors see.
                let (radiance, what) = match radiance {
                    crate::ir::SpectrumDesc::Texture(t) => match &**t {
                        crate::ir::Texture::Pattern { average, .. } => (
                            crate::ir::SpectrumDesc::Rgb(*average),
                            "its pattern's average colour, uniform",
                        ),
                        other => {
                            return Err(Diagnostic::at(
                                span,
                                format!(
                                    "a background of a {} texture has no Mitsuba form",
                                    other.plugin()
                                ),
                            ));
                        }
                    },
                    d => (d.clone(), "its colour"),
                };
                self.note(
                    span,
                    format!("POV-Ray's sky_sphere becomes a constant emitter of {what}: Mitsuba's also lights the scene (POV-Ray's sky_sphere lights nothing without radiosity)"),
                );
                self.open("<emitter type=\"constant\">");
                self.spectrum("radiance", &radiance, Use::Emission, span)?;
            }
            Emitter::Spot {
                to_world,
                intensity,
                cutoff_angle,
                beam_width,
                texture,
                span,
            } => {
                self.open("<emitter type=\"spot\">");
                if *to_world != DMat4::IDENTITY {
                    self.matrix("to_world", to_world, span, "the spot light's to_world")?;
                }
                self.spectrum("intensity", intensity, Use::Emission, span)?;
                self.float(
                    "cutoff_angle",
                    *cutoff_angle,
                    span,
                    "the spot's cutoff_angle",
                )?;
                self.float("beam_width", *beam_width, span, "the spot's beam_width")?;
                if let Some(t) = texture {
                    self.texture("texture", t)?;
                }
            }
            Emitter::Projector {
                to_world,
                irradiance,
                scale,
                fov,
                span,
            } => {
                self.open("<emitter type=\"projector\">");
                if *to_world != DMat4::IDENTITY {
                    self.matrix("to_world", to_world, span, "the projector's to_world")?;
                }
                self.spectrum("irradiance", irradiance, Use::Reflectance, span)?;
                if *scale != 1.0 {
                    self.float("scale", *scale, span, "the projector's scale")?;
                }
                // As written: the horizontal angle depends on the image's aspect, which only
                // bind reads (`resolve_projector_fovs` turns it into fov along x first).
                match *fov {
                    Fov::Angle { degrees, axis } => {
                        self.float("fov", degrees, span, "the projector's fov")?;
                        if axis != FovAxis::X {
                            let a = match axis {
                                FovAxis::X => "x",
                                FovAxis::Y => "y",
                                FovAxis::Diagonal => "diagonal",
                                FovAxis::Smaller => "smaller",
                                FovAxis::Larger => "larger",
                            };
                            self.line(&format!("<string name=\"fov_axis\" value=\"{a}\"/>"));
                        }
                    }
                    Fov::FocalLength { mm } => {
                        let v = self.num(mm, span, "the projector's focal_length")?;
                        self.line(&format!("<string name=\"focal_length\" value=\"{v}mm\"/>"));
                    }
                }
            }
            Emitter::Directional {
                direction,
                irradiance,
                span,
            } => {
                self.open("<emitter type=\"directional\">");
                let d = self.nums(
                    &direction.to_array(),
                    ", ",
                    span,
                    "the directional light's direction",
                )?;
                self.line(&format!("<vector name=\"direction\" value=\"{d}\"/>"));
                self.spectrum("irradiance", irradiance, Use::Emission, span)?;
            }
            Emitter::Envmap {
                filename,
                scale,
                to_world,
                span,
            } => {
                self.open("<emitter type=\"envmap\">");
                let name = self.file_name(filename, span)?;
                self.line(&format!(
                    "<string name=\"filename\" value=\"{}\"/>",
                    esc(&name)
                ));
                if *scale != 1.0 {
                    self.float("scale", *scale, span, "the envmap's scale")?;
                }
                if *to_world != DMat4::IDENTITY {
                    self.matrix("to_world", to_world, span, "the envmap's to_world")?;
                }
            }
        }
        self.close("emitter");
        Ok(())
    }
}
