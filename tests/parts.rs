//! Split renders: `render --part K/N` then `merge` gives the single render bit for bit
//! (design §5.1), and merge refuses parts that are not one render's, each once.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn spektral(args: &[&str], dir: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_spektral"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("spektral runs")
}

fn ok(args: &[&str], dir: &Path) {
    let out = spektral(args, dir);
    assert!(
        out.status.success(),
        "spektral {args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// A failed merge: exit code 2, one error naming `expect`, no output written.
fn refused(args: &[&str], dir: &Path, expect: &str) {
    let out = spektral(args, dir);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "spektral {args:?}: {err}");
    assert!(err.contains(expect), "expected '{expect}' in: {err}");
    assert!(!err.contains("panicked"), "{err}");
    for f in ["out.exr", "out.png", "out_var.exr"] {
        assert!(!dir.join(f).exists(), "{f} written by a refused merge");
    }
}

fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("parts-{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn scene() -> String {
    format!("{}/scenes/cornell-box.xml", env!("CARGO_MANIFEST_DIR"))
}

const FILM: [&str; 6] = ["--width", "40", "--height", "30", "--spp", "16"];

fn render_parts(dir: &Path, n: u32, extra: &[&str]) -> Vec<String> {
    let s = scene();
    (0..n)
        .map(|k| {
            let name = format!("p{k}of{n}.spkpart");
            let part = format!("{k}/{n}");
            let mut args = vec!["render", s.as_str()];
            args.extend(FILM);
            args.extend(extra);
            args.extend(["--part", &part, "-o", &name]);
            ok(&args, dir);
            name
        })
        .collect()
}

fn read(dir: &Path, f: &str) -> Vec<u8> {
    std::fs::read(dir.join(f)).unwrap()
}

/// N parts merged equal, byte for byte (EXR, PNG, variance EXR), the single render with N
/// batches; parts rendered out of order and listed in any order.
#[test]
fn parts_merge_to_the_single_render_bit_for_bit() {
    for (n, sampler) in [(1, "independent"), (2, "stratified"), (8, "independent")] {
        let dir = scratch(&format!("{n}"));
        let s = scene();
        let batches = n.to_string();
        let common = ["--sampler", sampler, "--batches", &batches];
        let mut args = vec!["render", s.as_str()];
        args.extend(FILM);
        args.extend(common);
        args.extend(["-o", "single.exr", "--variance", "single_var.exr"]);
        ok(&args, &dir);
        let mut parts = render_parts(&dir, n, &common);
        parts.reverse();
        let mut args = vec!["merge"];
        args.extend(parts.iter().map(String::as_str));
        args.extend(["-o", "merged.exr", "--variance", "merged_var.exr"]);
        ok(&args, &dir);
        for (a, b) in [
            ("single.exr", "merged.exr"),
            ("single.png", "merged.png"),
            ("single_var.exr", "merged_var.exr"),
        ] {
            assert!(
                read(&dir, a) == read(&dir, b),
                "{n} parts: {b} differs from {a}"
            );
        }
    }
}

/// Without --batches, parts take the render's own batch count (16 for the independent
/// sampler): 4 parts merge to the default render; a part of another split is not the same.
#[test]
fn parts_default_to_the_unsplit_batches() {
    let dir = scratch("default");
    let s = scene();
    let mut args = vec!["render", s.as_str()];
    args.extend(FILM);
    args.extend(["-o", "single.exr", "--variance", "single_var.exr"]);
    ok(&args, &dir);
    let parts = render_parts(&dir, 4, &[]);
    let mut args = vec!["merge"];
    args.extend(parts.iter().map(String::as_str));
    args.extend(["-o", "merged.exr", "--variance", "merged_var.exr"]);
    ok(&args, &dir);
    assert!(read(&dir, "single.exr") == read(&dir, "merged.exr"));
    assert!(read(&dir, "single_var.exr") == read(&dir, "merged_var.exr"));
}

#[test]
fn merge_refuses_parts_of_another_render_duplicates_and_gaps() {
    let dir = scratch("refuse");
    let p = render_parts(&dir, 2, &[]);
    let (p0, p1) = (p[0].as_str(), p[1].as_str());
    let other = |name: &str, extra: &[&str]| {
        let s = scene();
        let mut args = vec!["render", s.as_str()];
        args.extend(FILM);
        args.extend(extra);
        args.extend(["--part", "1/2", "-o", name]);
        ok(&args, &dir);
    };
    other("seed.spkpart", &["--seed", "7"]);
    other("scene.spkpart", &["-D", "spp=8"]);
    other("spp.spkpart", &["--batches", "4"]);
    let s = scene();
    let mut args = vec![
        "render",
        s.as_str(),
        "--width",
        "40",
        "--height",
        "30",
        "--spp",
        "32",
    ];
    args.extend(["--part", "1/2", "-o", "spp32.spkpart"]);
    ok(&args, &dir);
    let merge = |parts: &[&str], expect: &str| {
        let mut args = vec!["merge"];
        args.extend(parts);
        args.extend(["-o", "out.exr", "--variance", "out_var.exr"]);
        refused(&args, &dir, expect);
    };
    merge(&[p0, "seed.spkpart"], "another seed");
    merge(&[p0, "scene.spkpart"], "another scene");
    merge(&[p0, "spp.spkpart"], "another settings");
    merge(&[p0, "spp32.spkpart"], "another settings");
    merge(&[p0, p0], "both part 0/2");
    merge(&[p0, p1, p1], "both part 1/2");
    merge(&[p1], "part 0/2 of the render missing");
    // Another spektral version: the header says so (the payload's checksum still holds).
    let bytes = read(&dir, p1);
    let text = String::from_utf8_lossy(&bytes).into_owned();
    let version = format!("\"spektral\":\"{}\"", env!("CARGO_PKG_VERSION"));
    let at = text.find(&version).expect("the header names the version");
    let other_version = format!(
        "\"spektral\":\"{}\"",
        "9".repeat(env!("CARGO_PKG_VERSION").len())
    );
    let mut changed = bytes.clone();
    changed[at..at + version.len()].copy_from_slice(other_version.as_bytes());
    std::fs::write(dir.join("version.spkpart"), &changed).unwrap();
    merge(&[p0, "version.spkpart"], "another spektral version");
    // A cut-off part and a damaged one.
    std::fs::write(dir.join("cut.spkpart"), &bytes[..bytes.len() - 100]).unwrap();
    merge(&[p0, "cut.spkpart"], "cut off or damaged");
    let mut flipped = bytes.clone();
    let last = flipped.len() - 5;
    flipped[last] ^= 0x40;
    std::fs::write(dir.join("flip.spkpart"), &flipped).unwrap();
    merge(&[p0, "flip.spkpart"], "cut off or damaged");
    std::fs::write(dir.join("junk.spkpart"), b"hello").unwrap();
    merge(&[p0, "junk.spkpart"], "not a spektral part file");
    // An output that is one of the parts.
    let args = ["merge", p0, p1, "-o", "out.exr", "--variance", p0];
    refused(&args, &dir, "input");
    // A part that is not whole batches.
    let s = scene();
    let args = [
        "render",
        s.as_str(),
        "--spp",
        "4",
        "--width",
        "8",
        "--height",
        "8",
        "--part",
        "0/8",
    ];
    let out = spektral(&args, &dir);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("parts of whole batches"));
    for bad in ["2/2", "1/0", "a/3", "3"] {
        let out = spektral(&["render", s.as_str(), "--part", bad], &dir);
        assert_eq!(out.status.code(), Some(2), "--part {bad}");
    }
}
