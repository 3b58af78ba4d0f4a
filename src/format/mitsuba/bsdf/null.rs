//! Mitsuba's `null` BSDF, both directions: `read` turns `<bsdf type="null"/>` into
//! `ir::Bsdf::Null`, `write` turns that back into XML.
//!
//! Parameters: none. A `null` surface is no surface: light passes straight through it
//! unchanged. It marks the boundary of a participating medium whose index matches its
//! surroundings (`volpath` and `volpathmis` cross it without counting a bounce and shadow
//! rays pass it); `path` sees it as a pass-through that counts as a bounce, as Mitsuba does.
//!
//! Not supported: nothing (it has no parameter).
//!
//! Reference scenes: golden/media-phases, Mitsuba's participating_media suite. (README.md,
//! the plugin table, row `bsdf | null`.)

use super::super::props::Props;
use super::super::write::Writer;
use crate::diag::{Result, Span};
use crate::ir::Bsdf;

/// Reads `<bsdf type="null">`.
pub(crate) fn read(props: &Props) -> Result<Bsdf> {
    props.finish(&[])?;
    Ok(Bsdf::Null)
}

/// Writes `ir::Bsdf::Null` as `<bsdf type="null"/>`.
pub(crate) fn write(w: &mut Writer, b: &Bsdf, _span: &Span) -> Result<()> {
    w.line(&format!("<bsdf type=\"{}\"/>", b.plugin_name()));
    Ok(())
}
