//! The translator's second half: `ir::Scene` → scene text for another renderer.
//!
//! `convert` is parse + emit: a front end (`parse::mitsuba`) reads a file into the IR, an
//! emitter here writes the IR back out. What a target cannot express is either an error
//! located at the IR node that holds it, or an approximation listed in the result's notes
//! (and in a comment beside the value in the text).

pub mod mitsuba;
pub mod pov;
pub mod upsample;

/// Writes `bytes` to `path` through a temporary name beside it, so a failed write never
/// leaves a half-written scene over a good one.
pub fn write_atomically(path: &std::path::Path, bytes: &[u8]) -> std::io::Result<()> {
    if let Some(d) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(d)?;
    }
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let tmp = path.with_file_name(format!(".{name}.{}.tmp", std::process::id()));
    std::fs::write(&tmp, bytes)
        .and_then(|_| std::fs::rename(&tmp, path))
        .inspect_err(|_| {
            let _ = std::fs::remove_file(&tmp);
        })
}

/// A catalogue glass for a target without dispersion: the glass and its n at the d line
/// (587.56 nm), or a located error. Both emitters write glasses this way.
pub(crate) fn glass_at_d_line(
    name: &str,
    span: &crate::diag::Span,
) -> crate::diag::Result<(crate::spectral::glass::Glass, f64)> {
    let glass = crate::spectral::glass::lookup(name).ok_or_else(|| {
        crate::diag::Diagnostic::at(span, format!("unknown catalogue glass \"{name}\""))
            .with_hint("`spektral glass --list` lists the catalogue")
    })?;
    let nd = glass.n_d();
    Ok((glass, nd))
}

pub use mitsuba::{EmitOptions, Emitted, to_mitsuba_xml, to_mitsuba_xml_with};
