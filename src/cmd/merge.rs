//! `spektral merge`: the part files of a split render into its image and variance.

use super::render::{plan_images, write_images};
use spektral::diag::Diagnostic;
use spektral::files::Outputs;
use spektral::render::parts;
use std::path::{Path, PathBuf};

pub fn cmd_merge(
    paths: &[PathBuf],
    output: &Path,
    variance: Option<&Path>,
) -> Result<(), Diagnostic> {
    // Headers first: mismatched, duplicate or missing parts are refused before any output
    // is planned or any payload read.
    for p in paths {
        parts::read_header(p)?;
    }
    let mut outputs = Outputs::new();
    let planned = plan_images(&mut outputs, output, variance)?;
    let (result, header) = parts::merge(paths)?;
    let written = write_images(
        outputs,
        &planned,
        &result,
        header.pixel_format,
        header.half,
        None,
    )?;
    let spp = header
        .settings
        .get("spp")
        .and_then(|v| v.as_u64())
        .unwrap_or(0);
    eprintln!(
        "merged {} parts ({} batches, {spp} spp) of {}×{} → {written}",
        header.part.count, result.image.batches, header.width, header.height
    );
    if result.stats.nonfinite > 0 {
        eprintln!(
            "warning: {} samples were NaN or infinite and were left out",
            result.stats.nonfinite
        );
    }
    Ok(())
}
