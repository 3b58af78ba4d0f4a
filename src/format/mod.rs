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

/// Writes a converted scene's files (`(path, bytes)`, the scene file last) as one
/// transaction (`files::Outputs`): none may replace one of `inputs` or another of them, all
/// are written to temporaries first and renamed into place together, so a failure leaves
/// every old file as it was, no temporary, and no folder this call created.
pub fn write_all(
    outputs: &[(std::path::PathBuf, &[u8])],
    inputs: &[std::path::PathBuf],
) -> Result<(), String> {
    let mut created: Vec<std::path::PathBuf> = Vec::new();
    let result = (|| {
        let mut tx = crate::files::Outputs::new();
        let mut planned = Vec::new();
        for (path, bytes) in outputs {
            if let Some(d) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
                create_dirs(d, &mut created)?;
            }
            planned.push((tx.plan(path, "converted file", inputs)?, *bytes));
        }
        for (k, bytes) in planned {
            tx.write_bytes(k, bytes)?;
        }
        tx.commit()
    })();
    if result.is_err() {
        for d in created.iter().rev() {
            let _ = std::fs::remove_dir(d);
        }
    }
    result
}

/// `create_dir_all`, remembering every folder it made.
fn create_dirs(dir: &std::path::Path, created: &mut Vec<std::path::PathBuf>) -> Result<(), String> {
    if dir.is_dir() {
        return Ok(());
    }
    if let Some(parent) = dir.parent().filter(|d| !d.as_os_str().is_empty()) {
        create_dirs(parent, created)?;
    }
    std::fs::create_dir(dir)
        .map_err(|e| format!("cannot create folder '{}': {e}", dir.display()))?;
    created.push(dir.to_path_buf());
    Ok(())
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
            let matrix = crate::files::read_string(path)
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
