//! Lights both ways: `light_source` (point, spotlight, parallel) into IR point, spot and
//! directional emitters with the intensities of `convention`, and those emitters back into
//! `light_source`s.

use super::ast::*;
use super::convention::{
    flip_z, parallel_colour, parallel_irradiance, point_light_colour, point_light_scale, pov_fade,
    pov_radius_for, spot_cone,
};
use super::eval::{Ctx, Lowerer};
use super::flatten::Out;
use super::write::{W, finite, num, rgbs, vec3s};
use crate::diag::{Diagnostic, Result, Span};
use crate::ir::{self, Emitter};
use glam::{DMat4, DVec3};
use std::fmt::Write as _;

/// The kind of a `light_source`.
#[derive(Clone, Debug)]
pub(super) enum LightKind {
    Point,
    Spot,
    Parallel,
}

/// A `light_source` in POV space, with what of its properties was written.
#[derive(Clone, Debug)]
pub(super) struct LightVal {
    pub(super) position: DVec3,
    pub(super) colour: [f64; 3],
    pub(super) kind: LightKind,
    pub(super) fade_distance: Option<f64>,
    pub(super) fade_power: Option<f64>,
    /// Where a spotlight or parallel light points (POV's default: the origin).
    pub(super) point_at: DVec3,
    /// Spotlight cone (degrees) and exponent; POV-Ray 3.7's defaults are 30, 45, 0.
    pub(super) radius: Option<f64>,
    pub(super) falloff: Option<f64>,
    pub(super) tightness: Option<f64>,
    /// `looks_like { OBJECT }`: the light's visible shape (`no_shadow`, as POV-Ray implies),
    /// its transform after the light's transforms written before it are undone.
    pub(super) looks_like: Option<Box<super::object::Obj>>,
}

impl LightVal {
    /// A point light at `position` with POV-Ray's defaults (white, no fading, aimed at the
    /// origin once it becomes a spotlight or parallel light).
    pub(super) fn at(position: DVec3) -> LightVal {
        LightVal {
            position,
            colour: [1.0; 3],
            kind: LightKind::Point,
            fade_distance: None,
            fade_power: None,
            point_at: DVec3::ZERO,
            radius: None,
            falloff: None,
            tightness: None,
            looks_like: None,
        }
    }
}

impl<'o> Lowerer<'o> {
    /// One `light_source` property (`color`, `spotlight`, `point_at`, `radius`, ...), checked
    /// where it is written.
    pub(super) fn light_property(
        &mut self,
        ctx: &Ctx,
        l: &mut LightVal,
        p: &Prop,
        v: &PropValue,
        span: &Span,
    ) -> Result<()> {
        match (p.name.as_str(), v) {
            ("color", PropValue::Expr(e)) => l.colour = self.colour3(ctx, e)?,
            ("spotlight", _) => l.kind = LightKind::Spot,
            ("parallel", _) => l.kind = LightKind::Parallel,
            ("fade_distance", PropValue::Expr(e)) => {
                let v = self.float(ctx, e)?;
                if v <= 0.0 {
                    return Err(self.err(
                        ctx,
                        e.pos,
                        format!("fade_distance must be positive, found {v}"),
                    ));
                }
                l.fade_distance = Some(v);
            }
            ("fade_power", PropValue::Expr(e)) => l.fade_power = Some(self.float(ctx, e)?),
            ("point_at", PropValue::Expr(e)) => l.point_at = self.vec3(ctx, e)?,
            ("radius" | "falloff" | "tightness", PropValue::Expr(e)) => {
                let mut v = self.float(ctx, e)?;
                if p.name != "tightness" && v.is_finite() && !(0.0..=90.0).contains(&v) {
                    // POV-Ray uses these angles through their cosine: −90 is 90, and a cone
                    // wider than a hemisphere is kept at the hemisphere (spektral's spot
                    // cones end at 90°).
                    let folded = v.to_radians().cos().clamp(-1.0, 1.0).acos().to_degrees();
                    let at = self.span(ctx, e.pos);
                    self.warn(
                        &at,
                        format!(
                            "spotlight {} {v}° acts as {:.0}° in POV-Ray{}",
                            p.name,
                            folded,
                            if folded > 90.0 {
                                "; spektral's spot cone ends at 90°"
                            } else {
                                ""
                            }
                        ),
                    );
                    v = folded.min(90.0);
                }
                let ok = match p.name.as_str() {
                    "tightness" => v >= 0.0,
                    _ => (0.0..=90.0).contains(&v),
                };
                if !ok {
                    return Err(self.err(
                        ctx,
                        e.pos,
                        format!(
                            "{} {v} is out of range ({})",
                            p.name,
                            if p.name == "tightness" {
                                "≥ 0"
                            } else {
                                "0 to 90 degrees"
                            }
                        ),
                    ));
                }
                match p.name.as_str() {
                    "radius" => l.radius = Some(v),
                    "falloff" => l.falloff = Some(v),
                    _ => l.tightness = Some(v),
                }
            }
            ("shadowless", _) => {
                self.warn(
                    span,
                    "shadowless lights are lowered as ordinary point lights",
                );
            }
            (_, PropValue::Expr(e)) => {
                self.eval(ctx, e)?;
            }
            _ => {}
        }
        Ok(())
    }

    /// A light source placed by the POV-space transform `tf`: a point light of intensity
    /// I = π·c·d² (faded as POV fades it), a spot of the same I, or a directional light of
    /// irradiance π·c (`convention`).
    pub(super) fn light(
        &mut self,
        l: &LightVal,
        tf: DMat4,
        span: Span,
        out: &mut Out,
    ) -> Result<()> {
        let p = flip_z(tf.transform_point3(l.position));
        let at = flip_z(tf.transform_point3(l.point_at));
        if let LightKind::Parallel = l.kind {
            let Some(direction) = (at - p).try_normalize() else {
                return Err(Diagnostic::at(
                    &span,
                    "a parallel light's point_at equals its location: no direction",
                ));
            };
            if l.fade_distance.is_some() || l.fade_power.is_some() {
                self.warn(
                    &span,
                    "fade_distance/fade_power of a parallel light are ignored (a directional light has no distance)",
                );
            }
            // E = π·colour: what a point light of the same colour gives at the
            // look_at distance (see the point light below), so a surface facing the
            // light is as bright as in POV-Ray.
            out.emitters.push(ir::Emitter::Directional {
                direction,
                irradiance: ir::SpectrumDesc::Rgb(parallel_irradiance(l.colour)),
                span,
            });
            return Ok(());
        }
        let dist = (p - out.target).length();
        let dist = if dist > 0.0 { dist } else { 1.0 };
        let mut scale = point_light_scale(dist);
        if let Some(fd) = l.fade_distance {
            let fp = l.fade_power.unwrap_or(1.0);
            scale *= pov_fade(dist, fd, fp);
        } else if l.fade_power.is_some() {
            self.warn(
                &span,
                "fade_power without fade_distance has no effect (as in POV-Ray)",
            );
        }
        let intensity = ir::SpectrumDesc::Rgb(l.colour.map(|c| c * scale));
        if let LightKind::Spot = l.kind {
            let to_world =
                crate::format::mitsuba::transform::look_at(p, at, None).ok_or_else(|| {
                    Diagnostic::at(
                        &span,
                        "a spotlight's point_at equals its location: no direction",
                    )
                })?;
            let (radius, falloff, tightness) = (
                l.radius.unwrap_or(30.0),
                l.falloff.unwrap_or(45.0),
                l.tightness.unwrap_or(0.0),
            );
            if falloff < radius {
                self.warn(
                    &span,
                    "falloff is smaller than radius: the cone ends at the radius",
                );
            }
            let (beam_width, cutoff_angle) = spot_cone(radius, falloff, tightness);
            if tightness > 0.0 {
                self.warn(
                    &span,
                    format!(
                        "tightness {tightness} is approximated: cone {beam_width:.2}°–{cutoff_angle:.2}° with the half-intensity angle of POV-Ray's profile"
                    ),
                );
            }
            out.emitters.push(ir::Emitter::Spot {
                to_world,
                intensity,
                cutoff_angle,
                beam_width,
                texture: None,
                span,
            });
            return Ok(());
        }
        out.emitters.push(ir::Emitter::Point {
            position: p,
            intensity,
            span,
        });
        Ok(())
    }
}

impl W {
    /// The POV colour of a light of intensity `i` (W/sr per unit) at POV position `p`.
    pub(super) fn light_colour(&self, i: [f64; 3], p: DVec3) -> [f64; 3] {
        let d2 = (p - self.target).length_squared().max(1e-12);
        point_light_colour(i, d2)
    }

    pub(super) fn emitter(&mut self, e: &Emitter) -> Result<()> {
        match e {
            Emitter::PovFog { fog, .. } => self.fog(fog)?,
            Emitter::Point {
                position,
                intensity,
                span,
            } => {
                finite(span, "the light's position", &position.to_array())?;
                let i = self.rgb(intensity, span, false, "point light intensity")?;
                let p = flip_z(*position);
                let c = self.light_colour(i, p);
                let _ = writeln!(
                    self.out,
                    "// point light, intensity {} = colour · π · d², d = {} (distance to look_at)\nlight_source {{ {} color rgb {} }}\n",
                    rgbs(i),
                    num((p - self.target).length()),
                    vec3s(p),
                    rgbs(c)
                );
            }
            Emitter::Background { radiance, span } => {
                let pigment = match radiance {
                    crate::ir::SpectrumDesc::Texture(t) => self.texture_pigment(t)?,
                    d => format!(
                        "color rgb {}",
                        rgbs(self.rgb(d, span, false, "sky_sphere colour")?)
                    ),
                };
                let _ = writeln!(self.out, "sky_sphere {{ pigment {{ {pigment} }} }}\n");
            }
            Emitter::Constant { radiance, span } => {
                let c = self.rgb(radiance, span, false, "constant emitter radiance")?;
                self.note(format!(
                    "{span}: the constant emitter becomes background {}: seen by rays that miss, but it lights nothing in POV-Ray",
                    rgbs(c)
                ));
                let _ = writeln!(self.out, "background {{ color rgb {} }}\n", rgbs(c));
            }
            Emitter::Spot {
                to_world,
                intensity,
                cutoff_angle,
                beam_width,
                texture,
                span,
            } => {
                if texture.is_some() {
                    return Err(Diagnostic::at(
                        span,
                        "a `spot` emitter with a texture has no POV-Ray form (POV-Ray's spotlights project no image)",
                    )
                    .with_hint("remove the spot's texture to translate it"));
                }
                let pos = to_world.transform_point3(DVec3::ZERO);
                let axis = to_world.transform_vector3(DVec3::Z);
                finite(
                    span,
                    "the spot light's frame",
                    &[pos, axis].map(|v| v.to_array()).concat(),
                )?;
                let i = self.rgb(intensity, span, false, "spot light intensity")?;
                let p = flip_z(pos);
                let c = self.light_colour(i, p);
                let radius = pov_radius_for(*beam_width, *cutoff_angle);
                self.note(format!(
                    "{span}: spot light: POV-Ray's falloff is smooth in cos θ between radius and falloff, Mitsuba's linear in θ between beam_width and cutoff_angle; radius {} makes both halve at the same angle",
                    num(radius)
                ));
                let _ = writeln!(
                    self.out,
                    "// spot light, intensity {} = colour · π · d², d = {} (distance to look_at)\nlight_source {{ {} color rgb {} spotlight radius {} falloff {} tightness 0 point_at {} }}\n",
                    rgbs(i),
                    num((p - self.target).length()),
                    vec3s(p),
                    rgbs(c),
                    num(radius),
                    num(*cutoff_angle),
                    vec3s(flip_z(pos + axis.normalize()))
                );
            }
            Emitter::Directional {
                direction,
                irradiance,
                span,
            } => {
                finite(span, "the light's direction", &direction.to_array())?;
                let e = self.rgb(irradiance, span, false, "directional irradiance")?;
                let c = parallel_colour(e);
                // POV-Ray's parallel rays start on the plane through the light's location:
                // put it far away so every object casts its shadow.
                let from = self.target - flip_z(*direction) * 1e5;
                let _ = writeln!(
                    self.out,
                    "// directional light, irradiance {} = colour · π\nlight_source {{ {} color rgb {} parallel point_at {} }}\n",
                    rgbs(e),
                    vec3s(from),
                    rgbs(c),
                    vec3s(self.target)
                );
            }
            Emitter::Projector { span, .. } => {
                return Err(Diagnostic::at(
                    span,
                    "a `projector` emitter has no POV-Ray form in spektral",
                ));
            }
            Emitter::Envmap { span, .. } => {
                return Err(Diagnostic::at(
                    span,
                    "an `envmap` emitter has no POV-Ray form in spektral (POV-Ray's sky_sphere lights nothing)",
                ));
            }
            Emitter::Area { span, .. } => {
                return Err(Diagnostic::at(
                    span,
                    "an area emitter outside a shape has no POV-Ray form",
                ));
            }
        }
        Ok(())
    }
}
