//! Mitsuba's `twosided` BSDF, both directions: `read` turns `<bsdf type="twosided">` into
//! `ir::Bsdf::TwoSided`, `write` turns that back into XML.
//!
//! Parameters: one or two nested BSDFs.
//!
//! Not supported: a nested BSDF that transmits light (dielectrics, thindielectric, null,
//! mask, polarizers, hair, principledthin, principled with spec_trans, a blend or bump
//! map holding one): Mitsuba 3.9.1 refuses those too ("Only materials without a
//! transmission component can be nested").
//!
//! Reference scenes: golden/twosided-disk. (README.md, the plugin table, row `bsdf |
//! twosided`.)

use super::super::props::{Object, Props};
use super::super::write::Writer;
use crate::diag::{Diagnostic, Result, Span};
use crate::ir::{Bsdf, SpectrumDesc};

/// Reads `<bsdf type="twosided">`.
pub(crate) fn read(props: &Props) -> Result<Bsdf> {
    let mut inner: Vec<Bsdf> = Vec::new();
    for (o, p) in props.objects("bsdf") {
        if let Object::Bsdf(b) = o {
            if transmits(b) {
                return Err(Diagnostic::at(
                    &p.span,
                    format!(
                        "bsdf \"twosided\" cannot hold a \"{}\", which transmits light (Mitsuba 3.9.1 refuses it too: only materials without a transmission component can be nested)",
                        b.plugin_name()
                    ),
                )
                .with_hint("use the transmissive BSDF on its own: it already scatters on both sides"));
            }
            inner.push(b.clone());
        }
    }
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

/// Whether Mitsuba's flags of this BSDF have a transmission component (its `Transmission`
/// flag, which includes `Null`): what its twosided refuses to wrap.
fn transmits(b: &Bsdf) -> bool {
    match b {
        Bsdf::Dielectric { .. }
        | Bsdf::RoughDielectric { .. }
        | Bsdf::ThinDielectric { .. }
        | Bsdf::Null
        | Bsdf::Mask { .. }
        | Bsdf::Polarizer { .. }
        | Bsdf::Retarder { .. }
        | Bsdf::Circular { .. }
        | Bsdf::Hair(_)
        | Bsdf::PrincipledThin(_) => true,
        // Mitsuba's principled has a transmission lobe unless spec_trans is the number 0.
        Bsdf::Principled(p) => p.spec_trans != SpectrumDesc::Uniform(0.0),
        Bsdf::Blend { first, second, .. } => transmits(first) || transmits(second),
        Bsdf::TwoSided { front, back } => transmits(front) || transmits(back),
        Bsdf::BumpMap { nested, .. }
        | Bsdf::NormalMap { nested, .. }
        | Bsdf::PatternNormal { nested, .. } => transmits(nested),
        Bsdf::Diffuse { .. }
        | Bsdf::Conductor { .. }
        | Bsdf::RoughConductor { .. }
        | Bsdf::Plastic { .. }
        | Bsdf::RoughPlastic { .. }
        | Bsdf::PolarizedPlastic { .. }
        | Bsdf::Fluorescent(_) => false,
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
