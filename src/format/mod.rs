//! Scene formats: each reads a file into the `ir::Scene` and writes an `ir::Scene` back out
//! (Mitsuba 3 XML in `mitsuba/`, POV-Ray SDL in `pov/`). A format imports `ir`, `spectral`,
//! `optics`, `diag` and `geometry`'s loaders, never `render` (ARCHITECTURE.md). What a target
//! cannot express is either an error located at the IR node that holds it, or an
//! approximation listed in the writer's notes (and in a comment beside the value).
//!
//! This module holds what both writers share, and `upsample` (an IR → IR pass `convert` can
//! run before writing: RGB colours rewritten as spectra).

pub mod mitsuba;
pub mod upsample;

pub mod pov;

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

/// The ordinary (wavelength-keeping) reflectance of a fluorescent BSDF: its BFC matrix's
/// diagonal (the file read again through `spectral::bfc`), or the parametric model's
/// `reflectance`. Writers whose target cannot express re-radiation write a diffuse BSDF
/// with it (a documented approximation).
pub fn fluorescence_diagonal(
    f: &crate::ir::Fluorescence,
    span: &crate::diag::Span,
) -> crate::diag::Result<crate::ir::SpectrumDesc> {
    use crate::ir::{Fluorescence, SpectrumDesc};
    match f {
        Fluorescence::Parametric { reflectance, .. } => Ok(reflectance.clone()),
        Fluorescence::File { path, .. } => {
            let matrix = std::fs::read_to_string(path)
                .map_err(|e| e.to_string())
                .and_then(|text| crate::spectral::bfc::parse_bfc(&text).map_err(|e| e.to_string()))
                .map_err(|e| {
                    crate::diag::Diagnostic::at(
                        span,
                        format!("BFC-450 matrix {}: {e}", path.display()),
                    )
                })?;
            let (wavelengths, values) = (0..matrix.n_emission)
                .map(|e| {
                    let l = matrix.emission_lambda(e);
                    (l as f64, matrix.reflectance(l) as f64)
                })
                .unzip();
            Ok(SpectrumDesc::Pointwise {
                wavelengths,
                values,
            })
        }
    }
}
