//! Replays fuzz inputs through the fuzz targets' own entry points (`fuzz/entry.rs`) as a
//! plain test, so that the main suite needs neither nightly nor cargo-fuzz:
//!
//! - `fuzz/regressions/<target>/*`: inputs that once crashed, hung or blew up memory and
//!   have since been fixed; each must now return normally.
//! - `fuzz/corpus/<target>/*`: the seed corpus, each file once (a smoke run of the
//!   targets, a few hundred small files: seconds).
//!
//! A failing input is named with its path; `cargo +nightly fuzz run <target> <file>` (in
//! `fuzz/`) replays it under the fuzzer.

#[path = "../fuzz/entry.rs"]
mod entry;

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};

fn fuzz_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz")
}

/// Regular files directly in `dir`, sorted (a missing folder is empty). Dotfiles and
/// README files are not inputs.
fn inputs(dir: &Path) -> Vec<PathBuf> {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return Vec::new();
    };
    let mut files: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.is_file())
        .filter(|p| {
            let name = p.file_name().unwrap_or_default().to_string_lossy();
            !name.starts_with('.') && !name.starts_with("README")
        })
        .collect();
    files.sort();
    files
}

fn entry_point(target: &str) -> fn(&[u8]) {
    entry::TARGETS
        .iter()
        .find(|(name, _)| *name == target)
        .map(|(_, f)| *f)
        .unwrap_or_else(|| panic!("no fuzz target named {target}"))
}

/// Runs every input of `target` in `kind` (`regressions` or `corpus`); returns how many
/// ran, and fails naming each input that panicked.
fn replay(target: &str, kind: &str) -> usize {
    let run = entry_point(target);
    let files = inputs(&fuzz_dir().join(kind).join(target));
    let mut failures = Vec::new();
    for file in &files {
        let data = std::fs::read(file).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
        if let Err(payload) = catch_unwind(AssertUnwindSafe(|| run(&data))) {
            let msg = payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "(non-string panic)".into());
            failures.push(format!("{}: panicked: {msg}", file.display()));
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {} {kind} input(s) of fuzz target {target} panicked:\n{}",
        failures.len(),
        files.len(),
        failures.join("\n")
    );
    files.len()
}

macro_rules! target_tests {
    ($($target:ident),* $(,)?) => {
        mod regressions {
            $(#[test]
            fn $target() {
                super::replay(stringify!($target), "regressions");
            })*
        }
        mod corpus_smoke {
            $(#[test]
            fn $target() {
                let n = super::replay(stringify!($target), "corpus");
                assert!(n > 0, "fuzz/corpus/{} has no seed inputs", stringify!($target));
            })*
        }
    };
}

target_tests!(
    mitsuba_xml,
    pov,
    obj,
    agf,
    exr,
    spectrum_file,
    ply,
    serialized,
    bfc,
    vol,
    curves,
    text
);

/// Every folder under `fuzz/corpus/` and `fuzz/regressions/` names a target (a typo would
/// silently skip its inputs), and every target has a test above.
#[test]
fn folders_name_targets() {
    assert_eq!(
        entry::TARGETS.len(),
        12,
        "add the new target to target_tests! above"
    );
    for kind in ["corpus", "regressions"] {
        let Ok(entries) = std::fs::read_dir(fuzz_dir().join(kind)) else {
            continue;
        };
        for e in entries.flatten() {
            if e.path().is_dir() {
                let name = e.file_name().to_string_lossy().into_owned();
                assert!(
                    entry::TARGETS.iter().any(|(t, _)| *t == name),
                    "fuzz/{kind}/{name} is not a fuzz target"
                );
            }
        }
    }
}
