//! `spektral glass` (the Schott catalogue) and `spektral metamer` (two materials under
//! several illuminants).

use spektral::diag::Diagnostic;
use std::path::Path;

pub fn cmd_glass(name: Option<&str>, plot: Option<&Path>, list: bool) -> Result<(), Diagnostic> {
    use spektral::spectral::glass;
    if list || name.is_none() {
        for n in glass::schott_names() {
            outln!("{n}");
        }
        return Ok(());
    }
    let name = name.unwrap_or_default();
    let g = glass::lookup(name).ok_or_else(|| {
        Diagnostic::new(format!("no glass named '{name}' in the Schott catalogue"))
            .with_hint("`spektral glass --list` lists the catalogue")
    })?;
    outln!("{}", glass::describe(&g).trim_end());
    if let Some(path) = plot {
        let svg = glass::plot_svg(&g, 360.0, 830.0);
        // A transaction of one file: its temporary never outlives a failed write or rename.
        let inputs = spektral::files::inputs_read();
        let mut out = spektral::files::Outputs::new();
        let k = out
            .plan(path, "plot", &inputs)
            .map_err(spektral::files::output_failed)?;
        out.write_bytes(k, svg.as_bytes())
            .map_err(spektral::files::output_failed)?;
        out.commit().map_err(spektral::files::output_failed)?;
        outln!("plot → {}", path.display());
    }
    Ok(())
}

fn material_spectrum(text: &str) -> Result<spektral::spectral::Spectrum, Diagnostic> {
    use spektral::spectral::{Spectrum, colorimetry, named};
    let rgb = |s: &str| -> Result<[f64; 3], Diagnostic> {
        let v: Vec<f64> = s
            .split(',')
            .map(|x| x.trim().parse::<f64>())
            .collect::<Result<_, _>>()
            .map_err(|_| Diagnostic::new(format!("'{text}': expected three numbers R,G,B")))?;
        match v.as_slice() {
            [r, g, b] if v.iter().all(|c| (0.0..=1.0).contains(c)) => Ok([*r, *g, *b]),
            _ => Err(Diagnostic::new(format!(
                "'{text}': expected three numbers R,G,B in [0, 1]"
            ))),
        }
    };
    if let Some(v) = text.strip_prefix("rgb:") {
        return Ok(Spectrum::srgb_reflectance(rgb(v)?));
    }
    if let Some(v) = text.strip_prefix("smits:") {
        return Ok(colorimetry::upsample(
            rgb(v)?,
            colorimetry::Upsampling::Smits,
        ));
    }
    if let Some(s) = named::lookup(text) {
        return Ok(s);
    }
    let path = Path::new(text);
    if path.is_file() {
        return named::load_spectrum_file(path).map_err(Diagnostic::new);
    }
    Err(Diagnostic::new(format!("'{text}' is neither a named spectrum, rgb:/smits: colour nor a file"))
        .with_hint("e.g. colorchecker:\"dark skin\", cie:FL11, rgb:0.2,0.1,0.05, smits:0.2,0.1,0.05, measured.spd"))
}

pub fn cmd_metamer(a: &str, b: &str) -> Result<(), Diagnostic> {
    let (sa, sb) = (material_spectrum(a)?, material_spectrum(b)?);
    outln!("CIEDE2000 between {a} and {b}:");
    for (illuminant, de) in spektral::spectral::colorimetry::metamerism(&sa, &sb) {
        outln!("  under {illuminant:<5} ΔE2000 = {de:.3}");
    }
    Ok(())
}
