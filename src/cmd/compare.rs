//! `spektral compare`: two images with their variances, or every golden scene against its
//! Mitsuba reference.

use spektral::diag::Diagnostic;
use std::path::Path;

pub fn cmd_compare(
    a: &Path,
    b: &Path,
    var_a: Option<&Path>,
    var_b: Option<&Path>,
    map: Option<&Path>,
) -> Result<(), Diagnostic> {
    use spektral::files::{Outputs, canonical_target};
    // The map may not replace any of the images compared.
    let inputs: Vec<_> = [Some(a), Some(b), var_a, var_b]
        .into_iter()
        .flatten()
        .filter_map(|p| canonical_target(p).ok())
        .collect();
    let mut outputs = Outputs::new();
    let map_out = match map {
        Some(m) => Some(
            outputs
                .plan(m, "error map", &inputs)
                .map_err(spektral::files::output_failed)?,
        ),
        None => None,
    };
    let report =
        spektral::film::compare::compare_files(a, b, var_a, var_b).map_err(Diagnostic::new)?;
    out!("{}", report.to_text());
    if let (Some(k), Some(map)) = (map_out, map) {
        let (w, h, px) =
            spektral::film::compare::error_map_pixels(a, b).map_err(Diagnostic::new)?;
        outputs
            .write(k, |tmp| spektral::film::io::png_to(tmp, w, h, &px))
            .map_err(spektral::files::output_failed)?;
        outputs.commit().map_err(spektral::files::output_failed)?;
        outln!("error map → {}", map.display());
    }
    Ok(())
}

pub fn cmd_compare_references(
    dir: &Path,
    report: Option<&Path>,
    spp: Option<u32>,
) -> Result<(), Diagnostic> {
    use spektral::reference;
    // A report folder that cannot be one is refused before anything renders.
    if let Some(out) = report.filter(|o| o.exists() && !o.is_dir()) {
        return Err(
            Diagnostic::new(format!("the report folder '{}' is a file", out.display()))
                .with_hint("--report names a folder: it receives index.html and the images"),
        );
    }
    let manifest = reference::load_manifest(dir).map_err(Diagnostic::new)?;
    let mut verdicts = Vec::new();
    let mut skipped = Vec::new();
    for s in &manifest.scenes {
        if let Some((_, why)) = reference::NOT_COMPARED.iter().find(|(n, _)| *n == s.name) {
            outln!("{}: not compared ({why})", s.name);
            skipped.push((s.name.clone(), why.to_string()));
            continue;
        }
        let v = reference::judge(
            &manifest,
            s,
            spp.unwrap_or_else(|| reference::default_spp(s)),
            17,
            1.0,
        )
        .map_err(Diagnostic::new)?;
        outln!("{}", v.summary());
        verdicts.push(v);
    }
    let passed = verdicts.iter().filter(|v| v.passed()).count();
    outln!("{passed} passed, {} failed", verdicts.len() - passed);
    if let Some(out) = report {
        let page = reference::write_report(out, &verdicts, &skipped).map_err(Diagnostic::new)?;
        outln!("report → {}", page.display());
    }
    if passed < verdicts.len() {
        return Err(Diagnostic::new(format!(
            "{} scene(s) do not match their Mitsuba reference",
            verdicts.len() - passed
        )));
    }
    Ok(())
}
