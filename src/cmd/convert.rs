//! `spektral convert`: a scene read into the IR and written as Mitsuba XML or POV-Ray SDL,
//! optionally with its RGB colours rewritten as spectra.

use super::load_with_warnings;
use crate::Upsample;
use spektral::diag::Diagnostic;
use std::path::Path;

pub fn cmd_convert(
    input: &Path,
    output: &Path,
    defines: &[(String, String)],
    skip_unsupported: bool,
    upsample: Option<Upsample>,
    bake: bool,
) -> Result<(), Diagnostic> {
    let ext = output
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    if !matches!(ext.as_deref(), Some("xml") | Some("pov")) {
        return Err(Diagnostic::new(format!(
            "cannot write '{}': spektral convert writes Mitsuba 3 XML (.xml) or POV-Ray SDL (.pov)",
            output.display()
        )));
    }
    let mut scene = load_with_warnings(input, defines, skip_unsupported)?;
    if let Some(method) = upsample {
        let log = spektral::format::upsample::rgb_to_spectra(&mut scene, method.into());
        let mut unique: Vec<&spektral::format::upsample::Rewritten> = Vec::new();
        for r in &log {
            if !unique
                .iter()
                .any(|u| u.rgb == r.rgb && u.emission == r.emission)
            {
                unique.push(r);
            }
        }
        eprintln!(
            "{} RGB colour(s) rewritten as spectra ({method:?}):",
            unique.len()
        );
        for r in unique {
            match r.round_trip_de2000 {
                Some(de) => eprintln!(
                    "  reflectance {:?}: round trip under D65 ΔE2000 {de:.4}",
                    r.rgb
                ),
                None => eprintln!("  emission {:?}", r.rgb),
            }
        }
    }
    // Every input has been read: no file written may replace one.
    let inputs = spektral::files::inputs_read();
    if ext.as_deref() == Some("pov") {
        let emitted = spektral::format::pov::to_pov(&scene, output)?;
        for note in &emitted.notes {
            eprintln!("note: {note}");
        }
        emitted
            .write_checked(output, &inputs)
            .map_err(spektral::files::output_failed)?;
        eprintln!("wrote {}", output.display());
        return Ok(());
    }
    spektral::resolve_projector_fovs(&mut scene)?;
    // Media densities have no Mitsuba plugin: always baked into grid volumes.
    let media = spektral::bake::density::bake_media(&mut scene, output)?;
    let baked = if bake {
        let t0 = std::time::Instant::now();
        let b = spektral::bake::bake(&mut scene, output, &Default::default())?;
        if !b.bitmaps.is_empty() {
            let texels: u64 = b
                .bitmaps
                .iter()
                .map(|m| m.width as u64 * m.height as u64)
                .sum();
            eprintln!(
                "baked {} texture(s) into bitmaps ({texels} texels) in {:.2}s",
                b.bitmaps.len(),
                t0.elapsed().as_secs_f64()
            );
        }
        b
    } else {
        Default::default()
    };
    let mut emitted = spektral::format::mitsuba::to_mitsuba_xml(&scene, output)?;
    for note in baked.notes.iter().chain(&emitted.notes) {
        eprintln!("note: {note}");
    }
    for note in &media.notes {
        eprintln!("note: {note}");
    }
    emitted.files.extend(baked.files);
    emitted.files.extend(media.files);
    emitted
        .write_checked(output, &inputs)
        .map_err(spektral::files::output_failed)?;
    eprintln!(
        "wrote {} ({} mesh or baked file(s) beside it)",
        output.display(),
        emitted.files.len()
    );
    Ok(())
}
