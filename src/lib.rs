//! spektral: a spectral path tracer and scene translator.
//!
//! Data flows one way: `parse` (syntax only) → `ir::Scene` (a plain description) →
//! `render::bind` (descriptions become spectra, BSDFs, a BVH) → `render` (the spectral path
//! tracer) → `film` (XYZ per pixel, variance) → EXR / PNG.

pub mod bindings;
pub mod diag;
pub mod emit;
pub mod film;
pub mod format;
pub mod geometry;
pub mod info;
pub mod ir;
pub mod optics;
pub mod parse;
pub mod reference;
pub mod render;
pub mod sample;
pub mod spectral;
pub mod suite;

use diag::{Diagnostic, Result};
use std::path::Path;

/// The scene `spektral render` renders when given none: built into the binary.
pub const SHOWCASE_XML: &str = include_str!("../scenes/showcase.xml");

/// Largest film and sample budget accepted before any allocation (spektral refuses what
/// cannot fit in memory rather than dying half-way): 2^26 pixels (8192×8192) need 8 GiB
/// of film statistics (`info::FILM_BYTES_PER_PIXEL`).
pub const MAX_PIXELS: u64 = 1 << 26;
pub const MAX_SAMPLES: u64 = 1 << 40;

/// Options for reading scenes.
#[derive(Clone, Debug, Default)]
pub struct LoadOptions {
    /// POV constructs outside spektral's subset become warnings and are left out.
    pub skip_unsupported: bool,
}

/// Reads a scene file of any supported format, chosen by its extension.
pub fn load_scene(path: &Path, defines: &[(String, String)]) -> Result<ir::Scene> {
    load_scene_with(path, defines, &LoadOptions::default()).map(|(scene, _)| scene)
}

/// [`load_scene`], also returning the located warnings (approximations, skipped constructs).
pub fn load_scene_with(
    path: &Path,
    defines: &[(String, String)],
    opts: &LoadOptions,
) -> Result<(ir::Scene, Vec<Diagnostic>)> {
    match path.extension().and_then(|e| e.to_str()).map(|e| e.to_ascii_lowercase()).as_deref() {
        Some("xml") => Ok((parse::mitsuba::load_file(path, defines)?, Vec::new())),
        Some("pov") => {
            let loaded = format::pov::load_file_with(path, defines, &format::pov::PovOptions { skip_unsupported: opts.skip_unsupported })?;
            Ok((loaded.scene, loaded.warnings))
        }
        _ => Err(Diagnostic::new(format!("cannot tell the format of '{}'", path.display()))
            .with_hint("spektral reads Mitsuba 3 scenes (.xml) and its POV-Ray subset (.pov, see grammar/pov.ebnf)")),
    }
}

/// The built-in showcase scene.
pub fn showcase_scene(defines: &[(String, String)]) -> Result<ir::Scene> {
    parse::mitsuba::load_str(SHOWCASE_XML, Path::new("showcase.xml (built in)"), defines)
}

/// Checks that a film and sample count are within what can be allocated and finished.
pub fn check_budget(scene: &ir::Scene, spp: u32) -> Result<()> {
    let film = &scene.sensor.film;
    let pixels = film.width as u64 * film.height as u64;
    if film.width == 0 || film.height == 0 || pixels > MAX_PIXELS {
        return Err(Diagnostic::at(
            &scene.sensor.span,
            format!(
                "a {}×{} film is outside what spektral renders (1 to {MAX_PIXELS} pixels)",
                film.width, film.height
            ),
        ));
    }
    if spp == 0 || pixels * spp as u64 > MAX_SAMPLES {
        return Err(Diagnostic::at(
            &scene.sensor.span,
            format!(
                "{spp} samples per pixel on {pixels} pixels is outside what spektral renders (1 to {MAX_SAMPLES} samples in all)"
            ),
        ));
    }
    Ok(())
}
