//! spektral's `fluorescent` BSDF, both directions: `read` turns `<bsdf type="fluorescent">` into
//! `ir::Bsdf::Fluorescent` (spektral's own: a BFC-450 matrix from `filename`, or the parametric
//! model), `write` turns that back into XML.
//!
//! Parameters: spektral-only (Mitsuba has none): filename (a BFC-450 re-radiation matrix), or
//! the parametric model excitation, excitation_width, emission, emission_width (nm, Gaussian
//! bands, emission Stokes-shifted), quantum_yield, reflectance (spectrum); the path integrator
//! samples the excitation wavelength from the matrix row (hero wavelength only); written to
//! Mitsuba XML as a diffuse BSDF with the diagonal reflectance (documented approximation), to
//! POV as spektral's `finish { fluorescent }` extension (read back exactly; POV-Ray 3.7 does
//! not read it, a comment gives the diffuse stand-in).
//!
//! Not supported (an error naming it): textured reflectance; nested inside other BSDFs or other
//! integrators than path (there it is its diagonal reflectance).
//!
//! Reference scenes: spektral/fluorescence. (README.md, the plugin table, row `bsdf |
//! fluorescent`.)

use super::super::props::{Props, SpecUse};
use super::super::write::{Use, Writer};
use super::super::xml::resolve_file;
use crate::diag::{Diagnostic, Result, Span};
use crate::ir::Bsdf;

/// Reads `<bsdf type="fluorescent">`.
pub(crate) fn read(props: &Props) -> Result<Bsdf> {
    use crate::ir::Fluorescence;
    use crate::spectral::bfc;
    const PARAMS: [&str; 6] = [
        "excitation",
        "excitation_width",
        "emission",
        "emission_width",
        "quantum_yield",
        "reflectance",
    ];
    if let Some((name, p)) = props.string("filename")? {
        props.finish(&["filename"])?;
        let path = resolve_file(name, &p.base_dir, &[]).ok_or_else(|| {
            Diagnostic::at(&p.value_span, format!("BFC file \"{name}\" not found"))
        })?;
        let text = crate::files::read_string(&path).map_err(|e| {
            Diagnostic::at(
                &p.value_span,
                format!("cannot read {}: {e}", path.display()),
            )
        })?;
        let matrix = bfc::parse_bfc(&text).map_err(|e| {
            let at = crate::diag::Span::new(
                std::sync::Arc::new(path.clone()),
                e.line as u32,
                e.col as u32,
            );
            Diagnostic::at(&at, format!("BFC-450 matrix: {}", e.message))
                .with_hint(format!("read for the fluorescent bsdf at {}", p.value_span))
        })?;
        // Checked here for its located errors; bind parses it again into the runtime matrix.
        return Ok(Bsdf::Fluorescent(Box::new(Fluorescence::File {
            filename: name.to_string(),
            path,
            n_emission: matrix.n_emission,
            n_excitation: matrix.n_excitation,
        })));
    }
    let get = |name: &str, default: f64| -> Result<(f32, Option<Span>)> {
        Ok(match props.float(name)? {
            Some((v, p)) => (v as f32, Some(p.value_span.clone())),
            None => (default as f32, None),
        })
    };
    let d = bfc::Parametric::default();
    let (excitation, s_x) = get("excitation", d.excitation as f64)?;
    let (excitation_width, _) = get("excitation_width", d.excitation_width as f64)?;
    let (emission, s_e) = get("emission", d.emission as f64)?;
    let (emission_width, _) = get("emission_width", d.emission_width as f64)?;
    let (quantum_yield, s_q) = get("quantum_yield", d.quantum_yield as f64)?;
    let reflectance = props.spectrum(
        "reflectance",
        bfc::DEFAULT_REFLECTANCE,
        SpecUse::Reflectance,
    )?;
    props.finish(&PARAMS)?;
    let params = bfc::Parametric {
        excitation,
        excitation_width,
        emission,
        emission_width,
        quantum_yield,
    };
    if let Err(msg) = params.validate() {
        let span = s_q.or(s_e).or(s_x).unwrap_or_else(|| props.span.clone());
        return Err(Diagnostic::at(&span, format!("fluorescent: {msg}")));
    }
    Ok(Bsdf::Fluorescent(Box::new(Fluorescence::Parametric {
        params,
        reflectance,
    })))
}

/// Writes `ir::Bsdf::Fluorescent` as Mitsuba can take it: a `diffuse` with the diagonal
/// reflectance, and a note.
pub(crate) fn write(w: &mut Writer, b: &Bsdf, span: &Span) -> Result<()> {
    let Bsdf::Fluorescent(f) = b else {
        unreachable!("dispatched by variant")
    };
    // Documented approximation: Mitsuba has no re-radiating BSDF (the note is
    // also written into the XML as a comment).
    w.note(
        span,
        format!(
            "spektral fluorescent bsdf ({}) written as diffuse with its ordinary (diagonal) reflectance: Mitsuba has no re-radiation, so the wavelength-shifted emission is lost",
            f.describe()
        ),
    );
    w.open("<bsdf type=\"diffuse\">");
    let diagonal = crate::format::fluorescence_diagonal(f, span)?;
    w.spectrum("reflectance", &diagonal, Use::Reflectance, span)?;
    w.close("bsdf");
    Ok(())
}
