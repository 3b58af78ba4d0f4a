//! Mitsuba 3 XML scenes → `ir::Scene`, with Mitsuba 3.9's semantics and defaults.
//!
//! Two stages: `xml` reads the text into a located node tree (and applies `<default>`,
//! `$name`, `<include>` and `<path>`), `lower` turns plugins into the IR. Every error is a
//! `Diagnostic` pointing at the offending element or attribute.

pub mod lower;
pub mod xml;

use crate::diag::Result;
use crate::ir::Scene;
use std::path::Path;

/// Loads a scene file. `defines` are `-D name=value` from the command line; they override
/// the file's `<default>`s.
pub fn load_file(path: &Path, defines: &[(String, String)]) -> Result<Scene> {
    let doc = xml::parse_file(path, defines)?;
    lower::lower(&doc)
}

/// Loads a scene from text, as if read from `path` (which locates errors, includes and
/// relative file names).
pub fn load_str(text: &str, path: &Path, defines: &[(String, String)]) -> Result<Scene> {
    let doc = xml::parse_str(text, path, defines)?;
    lower::lower(&doc)
}
