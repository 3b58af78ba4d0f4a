//! `distant`: the radiance leaving the scene in one direction (the adjoint of the
//! `directional` emitter), averaged over where its parallel rays aim, on a film of 1×1 pixels.
//!
//! | property | Mitsuba 3.9.1 | spektral |
//! |---|---|---|
//! | `to_world` | the rays run along its +z | same |
//! | `direction` | instead of `to_world`: the direction the rays run (a look-at frame around it); both together are refused | same, a located error; a zero direction is one too (Mitsuba makes NaN rays) |
//! | `target` | none: the rays cross the disk of the scene's bounding sphere uniformly; a `<point>`: every ray through it; a nested `<shape name="target">`: through points drawn by area on it (that shape is not part of the scene) | same |
//! | film | 1×1 pixels (any other size is refused, the default 768×576 too) | same, a located error |
//! | `srf`, `shutter_open/close`, sampler, medium | the sensor base | same |
//!
//! The rays start outside the scene's bounding sphere (two radii back from the target, or
//! one behind the disk), so what they meet first is the scene's surface, or nothing (then
//! they see only environment emitters).

use super::super::props::{Object, Props, Value};
use super::super::transform::look_at;
use super::{BASE_READS, base, one_pixel_film};
use crate::diag::{Diagnostic, Result};
use crate::ir::{DistantTarget, Sensor, SensorKind};
use glam::{DMat4, DVec3};

pub(super) fn read(props: &Props) -> Result<Sensor> {
    let base = base(props)?;
    let to_world = match (props.transform("to_world")?, props.find("direction")) {
        (Some(_), Some(p)) => {
            return Err(Diagnostic::at(
                &p.span,
                "sensor \"distant\" takes either a direction or a to_world, not both",
            )
            .with_hint("Mitsuba 3.9.1 refuses both together too"));
        }
        (Some((m, _)), None) => m,
        (None, Some(p)) => {
            let value_span = p.value_span.clone();
            let d = props.vector("direction")?.unwrap_or(DVec3::Z);
            let d = d.try_normalize().ok_or_else(|| {
                Diagnostic::at(&value_span, "the direction of sensor \"distant\" is zero")
                    .with_hint("give the direction its rays run along, e.g. value=\"0, 0, -1\"")
            })?;
            // Mitsuba's frame: a look-at toward the direction with the second tangent of
            // its coordinate system as up.
            look_at(DVec3::ZERO, d, Some(coordinate_system_second(d)))
                .expect("a unit direction and a tangent perpendicular to it")
        }
        (None, None) => DMat4::IDENTITY,
    };
    let target = match props.take("target") {
        None => DistantTarget::BoundingSphere,
        Some(p) => match &p.value {
            Value::Vector(v) => DistantTarget::Point(*v),
            Value::Object(Object::Shape(s) | Object::SensorShape(s, _)) => {
                DistantTarget::Shape(s.clone())
            }
            Value::Object(o) => {
                return Err(Diagnostic::at(
                    &p.span,
                    format!(
                        "the target of sensor \"distant\" is a point or a shape, found a {}",
                        o.category()
                    ),
                )
                .with_hint("Mitsuba 3.9.1 refuses it too (\"must be a Point3f or a Shape\")"));
            }
            _ => {
                return Err(props.wrong_type(p, "<point> or a nested <shape name=\"target\">"));
            }
        },
    };
    one_pixel_film(props, &base.film)?;
    props.finish(&[&["to_world", "direction", "target"][..], BASE_READS].concat())?;
    Ok(base.sensor(SensorKind::Distant { target }, to_world, props))
}

/// The second tangent of Mitsuba's `coordinate_system` (Duff et al. 2017) around `n`.
fn coordinate_system_second(n: DVec3) -> DVec3 {
    let sign = 1f64.copysign(n.z);
    let a = -1.0 / (sign + n.z);
    let b = n.x * n.y * a;
    DVec3::new(b, sign + n.y * n.y * a, -n.y)
}
