//! Mitsuba's `normalmap` BSDF, both directions: `read` turns `<bsdf type="normalmap">` into
//! `ir::Bsdf::NormalMap`, `write` turns that back into XML.
//!
//! Parameters: normalmap (raw bitmap or rawconstant vector), flip_invalid_normals,
//! use_shadowing_function, one nested BSDF.
//!
//! Not supported (an error naming it): non-raw bitmaps (Mitsuba refuses them too).
//!
//! Reference scenes: golden/bump-normal. (README.md, the plugin table, row `bsdf | normalmap`.)

use super::super::props::Props;
use super::super::write::Writer;
use super::common::{nested_bsdf, perturb_options};
use crate::diag::{Diagnostic, Result, Span};
use crate::ir::Bsdf;

/// Reads `<bsdf type="normalmap">`.
pub(crate) fn read(props: &Props) -> Result<Bsdf> {
    let Some(normalmap) = props.nested_texture("normalmap")? else {
        return Err(Diagnostic::at(
            &props.span,
            "bsdf \"normalmap\" needs a nested normal map texture",
        )
        .with_hint("add <texture type=\"bitmap\" name=\"normalmap\"> with <boolean name=\"raw\" value=\"true\"/>"));
    };
    let nested = nested_bsdf(props)?;
    let perturb = perturb_options(props)?;
    props.finish(&[
        "normalmap",
        "flip_invalid_normals",
        "use_shadowing_function",
        "a bsdf",
    ])?;
    Ok(Bsdf::NormalMap {
        normalmap: Box::new(normalmap),
        perturb,
        nested: Box::new(nested),
    })
}

/// Writes `ir::Bsdf::NormalMap` as `<bsdf type="normalmap">`.
pub(crate) fn write(w: &mut Writer, b: &Bsdf, span: &Span) -> Result<()> {
    let Bsdf::NormalMap {
        normalmap,
        perturb,
        nested,
    } = b
    else {
        unreachable!("dispatched by variant")
    };
    w.open_bsdf(b);
    w.texture("normalmap", normalmap)?;
    w.perturb(perturb);
    super::write(w, nested, span)?;
    w.close("bsdf");
    Ok(())
}
