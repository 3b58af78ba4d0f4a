//! `irradiancemeter`: the irradiance over the surface of the shape it is a child of.
//!
//! | property | Mitsuba 3.9.1 | spektral |
//! |---|---|---|
//! | placement | a `<sensor>` inside a `<shape>`; it takes the shape's transform | same; one anywhere else is a located error (Mitsuba loads it and crashes when rendering) |
//! | `to_world` | refused ("the irradiance meter inherits this transformation from its parent shape") | same, a located error |
//! | film | any size (its docs say 1×1): the film position, as a fraction of the film, picks the point on the surface | same |
//! | `srf`, `shutter_open/close`, sampler, medium | the sensor base | same |
//!
//! Each sample draws a point uniformly by area on the shape, a direction about its normal
//! cosine-weighted, and weighs the radiance arriving along it by π: the pixel's mean is
//! the irradiance averaged over the surface (on the side the normal faces).

use super::super::props::Props;
use super::{BASE_READS, base};
use crate::diag::{Diagnostic, Result};
use crate::ir::{Sensor, SensorKind, Shape, ShapeKind, ShapeMedia};
use glam::DMat4;

pub(super) fn read(props: &Props) -> Result<Sensor> {
    let base = base(props)?;
    if let Some(p) = props.find("to_world") {
        return Err(Diagnostic::at(
            &p.span,
            "sensor \"irradiancemeter\" takes no to_world: it measures on its parent shape, where that shape is",
        )
        .with_hint("move the transform to the shape (Mitsuba 3.9.1 refuses it too)"));
    }
    props.finish(BASE_READS)?;
    // The shape it stands in fills this in (`shape_object`); until then it is a stand-in
    // with the sensor's own span, which `check_placed` recognises.
    let stand_in = Shape {
        kind: ShapeKind::Rectangle,
        to_world: DMat4::IDENTITY,
        flip_normals: false,
        bsdf: None,
        emitter: None,
        media: ShapeMedia::default(),
        no_shadow: false,
        id: None,
        span: props.span.clone(),
    };
    Ok(base.sensor(
        SensorKind::IrradianceMeter {
            shape: Box::new(stand_in),
        },
        DMat4::IDENTITY,
        props,
    ))
}
