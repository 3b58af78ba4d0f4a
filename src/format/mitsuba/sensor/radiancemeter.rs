//! `radiancemeter`: the radiance arriving along one ray, on a film of 1×1 pixels.
//!
//! | property | Mitsuba 3.9.1 | spektral |
//! |---|---|---|
//! | `to_world` | places the meter: the ray starts at its origin and runs along its +z | same; beside it `origin` and `direction` are read and ignored, as in Mitsuba |
//! | `origin`, `direction` | together, a look-at from `origin` along `direction` | same; one without the other is an error, as in Mitsuba |
//! | film | 1×1 pixels (Mitsuba refuses any other size, its default 768×576 too) | same, a located error |
//! | `srf`, `shutter_open/close`, sampler, medium | the sensor base | same |
//!
//! The film's one pixel holds the mean of the radiance along the ray (the film position
//! does not move the ray, so the reconstruction filter changes nothing).

use super::super::props::Props;
use super::super::transform::look_at;
use super::{BASE_READS, base, one_pixel_film};
use crate::diag::{Diagnostic, Result};
use crate::ir::{Sensor, SensorKind};
use glam::DMat4;

pub(super) fn read(props: &Props) -> Result<Sensor> {
    let base = base(props)?;
    let to_world = match props.transform("to_world")? {
        Some((m, _)) => {
            // Mitsuba marks both as read and uses to_world.
            props.take("origin");
            props.take("direction");
            m
        }
        None => {
            let origin = props.vector("origin")?;
            let direction = props.vector("direction")?;
            match (origin, direction) {
                (None, None) => DMat4::IDENTITY,
                (Some(o), Some(d)) => look_at(o, o + d, None).ok_or_else(|| {
                    let p = props.find("direction").unwrap();
                    Diagnostic::at(
                        &p.value_span,
                        "the direction of sensor \"radiancemeter\" is zero",
                    )
                    .with_hint("give the direction the meter looks along, e.g. value=\"0, 0, 1\"")
                })?,
                (o, _) => {
                    let (have, missing) = if o.is_some() {
                        ("origin", "direction")
                    } else {
                        ("direction", "origin")
                    };
                    let p = props.find(have).unwrap();
                    return Err(Diagnostic::at(
                        &p.span,
                        format!("sensor \"radiancemeter\" has an {have} but no {missing}"),
                    )
                    .with_hint(format!(
                        "give both origin and direction, or a to_world (Mitsuba 3.9.1 requires both too); the {missing} is missing"
                    )));
                }
            }
        }
    };
    one_pixel_film(props, &base.film)?;
    props.finish(&[&["to_world", "origin", "direction"][..], BASE_READS].concat())?;
    Ok(base.sensor(SensorKind::RadianceMeter, to_world, props))
}
