//! Mitsuba's `blendbsdf` BSDF, both directions: `read` turns `<bsdf type="blendbsdf">` into
//! `ir::Bsdf::Blend`, `write` turns that back into XML.
//!
//! Parameters: weight (float or texture read as one number: grey or raw bitmap, checkerboard,
//! one-number mesh_attribute), two nested BSDFs (the mixture's pdf and value, as the installed
//! Mitsuba 3.9.1 does).
//!
//! Not supported: nothing (no parameter of it is refused).
//!
//! Reference scenes: golden/blendbsdf, golden/mesh-attribute. (README.md, the plugin table, row
//! `bsdf | blendbsdf`.)

use super::super::props::{Object, Props};
use super::super::write::{Use, Writer};
use crate::diag::{Diagnostic, Result, Span};
use crate::ir::Bsdf;

/// Reads `<bsdf type="blendbsdf">`.
pub(crate) fn read(props: &Props) -> Result<Bsdf> {
    let inner: Vec<Bsdf> = props
        .objects("bsdf")
        .into_iter()
        .filter_map(|(o, _)| match o {
            Object::Bsdf(b) => Some(b.clone()),
            _ => None,
        })
        .collect();
    if !props.has("weight") {
        return Err(Diagnostic::at(
            &props.span,
            "bsdf \"blendbsdf\" needs a \"weight\" (a float or texture in [0, 1])",
        ));
    }
    let weight = props.float_or_texture("weight", 0.5)?;
    props.finish(&["weight", "two bsdfs"])?;
    if inner.len() != 2 {
        return Err(Diagnostic::at(
            &props.span,
            format!(
                "bsdf \"blendbsdf\" needs exactly two nested bsdfs, found {}",
                inner.len()
            ),
        ));
    }
    let mut it = inner.into_iter();
    Ok(Bsdf::Blend {
        weight,
        first: Box::new(it.next().unwrap()),
        second: Box::new(it.next().unwrap()),
    })
}

/// Writes `ir::Bsdf::Blend` as `<bsdf type="blendbsdf">`.
pub(crate) fn write(w: &mut Writer, b: &Bsdf, span: &Span) -> Result<()> {
    let Bsdf::Blend {
        weight,
        first,
        second,
    } = b
    else {
        unreachable!("dispatched by variant")
    };
    w.open_bsdf(b);
    w.spectrum("weight", weight, Use::Unbounded, span)?;
    super::write(w, first, span)?;
    super::write(w, second, span)?;
    w.close("bsdf");
    Ok(())
}
