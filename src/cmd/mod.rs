//! The commands behind the CLI's subcommands, one module per command (or family of small
//! ones); `main.rs` parses the arguments and calls them. What they share lives here.

mod catalogue;
mod compare;
mod convert;
mod merge;
mod render;
mod suite;

pub use catalogue::{cmd_glass, cmd_metamer};
pub use compare::{cmd_compare, cmd_compare_references};
pub use convert::cmd_convert;
pub use merge::cmd_merge;
pub use render::cmd_render;
pub use suite::{cmd_bench, cmd_suite};

use spektral::diag::Diagnostic;
use std::path::{Path, PathBuf};

/// `--materials bind.toml`, applied to every scene a command loads.
/// `-L DIR`: POV-Ray library folders, set once by `main`.
pub static POV_LIBRARY: std::sync::OnceLock<Vec<PathBuf>> = std::sync::OnceLock::new();
pub static MATERIALS: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();

/// Sets the worker pool's size (`--threads`, checked to 1..=1024 by the argument parser).
/// A pool that cannot be started (the system refuses that many threads) is an error here,
/// not a panic later.
pub fn set_threads(threads: Option<usize>) -> Result<(), Diagnostic> {
    let Some(n) = threads else { return Ok(()) };
    rayon::ThreadPoolBuilder::new()
        .num_threads(n.max(1))
        .build_global()
        .map_err(|e| {
            Diagnostic::new(format!("cannot start {n} worker threads: {e}"))
                .with_hint("ask for fewer with --threads")
        })
}

/// Loads a scene, applies `--materials`, and prints its located warnings (approximations,
/// skipped constructs) and the bindings applied.
pub fn load_with_warnings(
    path: &Path,
    defines: &[(String, String)],
    skip_unsupported: bool,
) -> Result<spektral::ir::Scene, Diagnostic> {
    let (mut scene, warnings) = spektral::load_scene_with(
        path,
        defines,
        &spektral::LoadOptions {
            skip_unsupported,
            pov_library_paths: POV_LIBRARY.get().cloned().unwrap_or_default(),
        },
    )?;
    for w in &warnings {
        eprintln!("{}", w.to_string().replacen("error:", "warning:", 1));
    }
    if let Some(bind) = MATERIALS.get() {
        let text =
            spektral::files::read_text(bind, "materials file", spektral::files::Encodings::Utf8)?;
        for line in spektral::bindings::apply(&mut scene, &text, bind)? {
            eprintln!("note: {line}");
        }
    }
    Ok(scene)
}

pub fn cmd_info(path: &Path, defines: &[(String, String)]) -> Result<(), Diagnostic> {
    let scene = load_with_warnings(path, defines, false)?;
    let world = spektral::render::bind(&scene)?;
    outln!("scene       {}", path.display());
    out!("{}", spektral::info::describe(&scene, &world));
    Ok(())
}
