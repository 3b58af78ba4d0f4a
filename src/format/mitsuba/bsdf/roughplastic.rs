//! Mitsuba's `roughplastic` BSDF, both directions: `read` turns `<bsdf type="roughplastic">`
//! into `ir::Bsdf::Plastic` with a microfacet, `write` turns that back into XML.
//!
//! Parameters: as plastic, plus distribution, alpha (float), sample_visible (Mitsuba's
//! tabulated rough transmittance and internal reflectance).
//!
//! Not supported (an error naming it): anisotropic or textured alpha (Mitsuba rejects
//! anisotropy too).
//!
//! Reference scenes: golden/rough-plastic. (README.md, the plugin table, row `bsdf |
//! roughplastic`.)

use super::super::props::Props;
use super::super::write::Writer;
use super::common::{MICROFACET_READS, iors_differ, microfacet, number_ior};
use super::plastic;
use crate::diag::{Result, Span};
use crate::ir::{Bsdf, Ior};

/// Reads `<bsdf type="roughplastic">`.
pub(crate) fn read(props: &Props) -> Result<Bsdf> {
    let int_ior = number_ior(props, "int_ior", "polypropylene")?;
    let ext_ior = number_ior(props, "ext_ior", "air")?;
    iors_differ(props, &Ior::Value(int_ior), &Ior::Value(ext_ior))?;
    let microfacet = microfacet(props, false, false)?;
    let mut reads = vec!["int_ior", "ext_ior"];
    reads.extend(MICROFACET_READS);
    plastic::read_layers(props, Some(microfacet), int_ior, ext_ior, &reads)
}

/// Writes `ir::Bsdf::Plastic` with a microfacet as `<bsdf type="roughplastic">`.
pub(crate) fn write(w: &mut Writer, b: &Bsdf, span: &Span) -> Result<()> {
    let Bsdf::Plastic {
        microfacet: Some(m),
        ..
    } = b
    else {
        unreachable!("dispatched by variant")
    };
    w.open("<bsdf type=\"roughplastic\">");
    w.microfacet(m, span)?;
    plastic::write_layers(w, b, span)
}
