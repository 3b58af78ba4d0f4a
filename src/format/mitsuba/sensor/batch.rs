//! `batch`: several sensors rendered side by side into one film.
//!
//! | property | Mitsuba 3.9.1 | spektral |
//! |---|---|---|
//! | nested sensors | at least one, in file order; a `<shape>` with a sensor counts as that sensor (a shape without one is refused) | same, located errors |
//! | film | its width a multiple of the number of sensors; sensor k renders the k-th column block, as if its film were that block (its own film, sampler and shutter are superseded) | same |
//! | `to_world` | read and unused | same |
//! | `srf`, `shutter_open/close`, sampler, medium | the batch's own apply to every ray | same; a nested sensor's `srf` is refused in spektral (Mitsuba would weight its columns by it) |
//!
//! A nested perspective camera keeps the horizontal field of view it has on its own film
//! (Mitsuba resolves `fov_axis` against that film before the batch resizes it) and takes
//! the block's aspect ratio for the vertical one, as in Mitsuba. The output is one image.

use super::super::props::{Object, Props, Value};
use super::{BASE_READS, base, check_placed};
use crate::diag::{Diagnostic, Result};
use crate::ir::{Sensor, SensorKind};
use glam::DMat4;

pub(super) fn read(props: &Props) -> Result<Sensor> {
    let base = base(props)?;
    props.transform("to_world")?;
    let mut sensors: Vec<Sensor> = Vec::new();
    for p in &props.list {
        let sensor = match &p.value {
            Value::Object(Object::Sensor(s)) => {
                check_placed(s)?;
                s
            }
            Value::Object(Object::SensorShape(_, s)) => s,
            Value::Object(Object::Shape(_) | Object::Instances(_) | Object::Merged(..)) => {
                return Err(Diagnostic::at(
                    &p.span,
                    "a shape inside sensor \"batch\" must carry a sensor",
                )
                .with_hint("Mitsuba 3.9.1 refuses it too (\"shapes can only be specified as children if a sensor is associated with them\")"));
            }
            _ => continue,
        };
        p.used.set(true);
        if let Some((_, span)) = &sensor.srf {
            return Err(Diagnostic::at(
                span,
                "an srf on a sensor inside a batch is not supported in spektral",
            )
            .with_hint("give the srf to the batch sensor, which applies it to every column"));
        }
        sensors.push((**sensor).clone());
    }
    if sensors.is_empty() {
        return Err(Diagnostic::at(
            &props.span,
            "sensor \"batch\" needs at least one nested sensor",
        )
        .with_hint(
            "e.g. two <sensor type=\"perspective\"> inside it (Mitsuba 3.9.1 requires one too)",
        ));
    }
    let n = sensors.len() as u32;
    if !base.film.width.is_multiple_of(n) {
        let at = props
            .objects("film")
            .first()
            .map_or(&props.span, |(_, p)| &p.span);
        return Err(Diagnostic::at(
            at,
            format!(
                "the film of sensor \"batch\" is {} pixels wide, not a multiple of its {n} sensors",
                base.film.width
            ),
        )
        .with_hint(format!(
            "make the width a multiple of {n}: each sensor gets an equal column block (Mitsuba 3.9.1 requires it too)"
        )));
    }
    props.finish(&[&["to_world", "nested sensors"][..], BASE_READS].concat())?;
    Ok(base.sensor(SensorKind::Batch { sensors }, DMat4::IDENTITY, props))
}
