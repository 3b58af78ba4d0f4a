//! Mitsuba's `bumpmap` BSDF, both directions: `read` turns `<bsdf type="bumpmap">` into
//! `ir::Bsdf::BumpMap`, `write` turns that back into XML.
//!
//! Parameters: one nested texture (grey or raw: the height), scale, flip_invalid_normals,
//! use_shadowing_function, one nested BSDF.
//!
//! Not supported: nothing (no parameter of it is refused).
//!
//! Reference scenes: golden/bump-normal. (README.md, the plugin table, row `bsdf | bumpmap`.)

use super::super::props::Props;
use super::super::write::Writer;
use super::common::{nested_bsdf, perturb_options};
use crate::diag::{Diagnostic, Result, Span};
use crate::ir::Bsdf;

/// Reads `<bsdf type="bumpmap">`.
pub(crate) fn read(props: &Props) -> Result<Bsdf> {
    let scale = props.float("scale")?.map_or(1.0, |(v, _)| v);
    let Some(height) = props.nested_texture("arbitrary")? else {
        return Err(Diagnostic::at(
            &props.span,
            "bsdf \"bumpmap\" needs a nested height texture",
        )
        .with_hint("add e.g. <texture type=\"bitmap\"> with a grey or raw image"));
    };
    let nested = nested_bsdf(props)?;
    let perturb = perturb_options(props)?;
    props.finish(&[
        "scale",
        "flip_invalid_normals",
        "use_shadowing_function",
        "a texture",
        "a bsdf",
    ])?;
    Ok(Bsdf::BumpMap {
        height: Box::new(height),
        scale,
        perturb,
        nested: Box::new(nested),
    })
}

/// Writes `ir::Bsdf::BumpMap` as `<bsdf type="bumpmap">`.
pub(crate) fn write(w: &mut Writer, b: &Bsdf, span: &Span) -> Result<()> {
    let Bsdf::BumpMap {
        height,
        scale,
        perturb,
        nested,
    } = b
    else {
        unreachable!("dispatched by variant")
    };
    w.open_bsdf(b);
    w.texture("height", height)?;
    if *scale != 1.0 || w.opts.explicit_defaults {
        w.float("scale", *scale, span, "the bump scale")?;
    }
    w.perturb(perturb);
    super::write(w, nested, span)?;
    w.close("bsdf");
    Ok(())
}
