//! Mitsuba's `twosided` BSDF, both directions: `read` turns `<bsdf type="twosided">` into
//! `ir::Bsdf::TwoSided`, `write` turns that back into XML.
//!
//! Parameters: one or two nested BSDFs.
//!
//! Not supported: nothing (no parameter of it is refused).
//!
//! Reference scenes: golden/twosided-disk. (README.md, the plugin table, row `bsdf |
//! twosided`.)

use super::super::props::{Object, Props};
use super::super::write::Writer;
use crate::diag::{Diagnostic, Result, Span};
use crate::ir::Bsdf;

/// Reads `<bsdf type="twosided">`.
pub(crate) fn read(props: &Props) -> Result<Bsdf> {
    let inner: Vec<Bsdf> = props
        .objects("bsdf")
        .into_iter()
        .filter_map(|(o, _)| {
            if let Object::Bsdf(b) = o {
                Some(b.clone())
            } else {
                None
            }
        })
        .collect();
    props.finish(&["one or two bsdfs"])?;
    match inner.len() {
        1 => Ok(Bsdf::TwoSided {
            front: Box::new(inner[0].clone()),
            back: Box::new(inner[0].clone()),
        }),
        2 => Ok(Bsdf::TwoSided {
            front: Box::new(inner[0].clone()),
            back: Box::new(inner[1].clone()),
        }),
        n => Err(Diagnostic::at(
            &props.span,
            format!("bsdf \"twosided\" needs one or two nested bsdfs, found {n}"),
        )),
    }
}

/// Writes `ir::Bsdf::TwoSided` as `<bsdf type="twosided">`.
pub(crate) fn write(w: &mut Writer, b: &Bsdf, span: &Span) -> Result<()> {
    let Bsdf::TwoSided { front, back } = b else {
        unreachable!("dispatched by variant")
    };
    w.open_bsdf(b);
    super::write(w, front, span)?;
    if front != back {
        super::write(w, back, span)?;
    }
    w.close("bsdf");
    Ok(())
}
