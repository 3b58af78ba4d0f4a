//! Files in and out, safely, whatever the user names.
//!
//! - **Reads are capped**: a scene, include, catalogue or mesh is read through
//!   [`read_capped`], which stops after its cap (a scene named `/dev/zero` must not read
//!   forever) and says so. Text is decoded by [`read_text`]: invalid UTF-8 or UTF-16 is a
//!   located error (line:col of the first bad byte).
//! - **Every input is remembered** ([`inputs_read`]), so that a command can refuse an output
//!   path that names one of its inputs.
//! - **A run's outputs are one transaction** ([`Outputs`]): each is written to a temporary
//!   beside its target, and only when all are written are they renamed into place; if a
//!   rename fails, the targets already replaced get their old contents back. An error
//!   leaves every pre-existing output byte for byte and no temporary behind.
//! - **Derived data is cached** under the user's cache directory ([`cache_path`],
//!   [`write_cache`]): tables that cost seconds to compute and are the same in every run.

use crate::diag::{Diagnostic, Span};
use std::io::Read;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

/// The largest text input read (scene files and their includes, POV files, `--materials`,
/// `--glass-catalog`, spectrum and matrix files): 256 MiB.
pub const MAX_TEXT_BYTES: u64 = 256 << 20;

static INPUTS: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());
/// Every read in order, repeats included, so that one load's inputs can be told apart from
/// an earlier load's in a long-lived process (the Python package): see [`inputs_since`].
static READS: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

/// Remembers `path` as an input of this process.
pub fn note_input(path: &Path) {
    let canon = canonical_target(path).unwrap_or_else(|_| path.to_path_buf());
    READS
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .push(canon.clone());
    let mut inputs = INPUTS.lock().unwrap_or_else(|e| e.into_inner());
    if !inputs.contains(&canon) {
        inputs.push(canon);
    }
}

/// A mark in the log of reads, for [`inputs_since`].
pub fn reads_mark() -> usize {
    READS.lock().unwrap_or_else(|e| e.into_inner()).len()
}

/// The files read since `mark` (canonical paths, each once, in the order first read).
pub fn inputs_since(mark: usize) -> Vec<PathBuf> {
    let reads = READS.lock().unwrap_or_else(|e| e.into_inner());
    let mut seen = Vec::new();
    for p in reads.iter().skip(mark) {
        if !seen.contains(p) {
            seen.push(p.clone());
        }
    }
    seen
}

/// Every file read so far through this module (canonical paths).
pub fn inputs_read() -> Vec<PathBuf> {
    INPUTS.lock().unwrap_or_else(|e| e.into_inner()).clone()
}

/// The bytes of `path`, at most `cap` of them (`what` names the file in errors: "scene
/// file", "glass catalogue", …). A folder, or a file (or device) longer than the cap, is an
/// error that says so.
pub fn read_capped(path: &Path, cap: u64, what: &str) -> Result<Vec<u8>, String> {
    let cannot =
        |e: &dyn std::fmt::Display| format!("cannot read {what} '{}': {e}", path.display());
    let meta = std::fs::metadata(path).map_err(|e| cannot(&e))?;
    if meta.is_dir() {
        return Err(format!(
            "{what} '{}' is a folder, not a file",
            path.display()
        ));
    }
    if meta.is_file() && meta.len() > cap {
        return Err(too_long(path, what, Some(meta.len()), cap));
    }
    let file = std::fs::File::open(path).map_err(|e| cannot(&e))?;
    let mut bytes = Vec::with_capacity(if meta.is_file() {
        meta.len() as usize
    } else {
        0
    });
    // Devices and pipes have no length: read one byte past the cap to know it is exceeded.
    file.take(cap + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| cannot(&e))?;
    if bytes.len() as u64 > cap {
        return Err(too_long(path, what, None, cap));
    }
    note_input(path);
    Ok(bytes)
}

fn too_long(path: &Path, what: &str, len: Option<u64>, cap: u64) -> String {
    let size = match len {
        Some(n) => format!("is {n} bytes"),
        None => "goes on".to_string(),
    };
    format!(
        "{what} '{}' {size}, past the {} spektral reads from a {what}",
        path.display(),
        human_bytes(cap)
    )
}

/// A UTF-8 text file of at most [`MAX_TEXT_BYTES`], as a drop-in for
/// `std::fs::read_to_string`: the error is the bare reason (the caller names the file).
pub fn read_string(path: &Path) -> Result<String, String> {
    let bytes = read_capped(path, MAX_TEXT_BYTES, "file").map_err(|e| {
        // read_capped's message names the file; keep what follows it.
        let shown = format!("'{}'", path.display());
        match e.split_once(&shown) {
            Some((_, rest)) => rest.trim_start_matches(':').trim().to_string(),
            None => e,
        }
    })?;
    String::from_utf8(bytes).map_err(|e| {
        let at = e.utf8_error().valid_up_to();
        let prefix = std::str::from_utf8(&e.as_bytes()[..at]).unwrap_or_default();
        let (line, col) = line_col(prefix);
        format!("not valid UTF-8 text (line {line}, column {col}, byte offset {at})")
    })
}

/// The first `n` bytes of `path` (fewer if it is shorter): enough to check a magic number
/// without reading the file.
pub fn read_head(path: &Path, n: usize, what: &str) -> Result<Vec<u8>, String> {
    let cannot =
        |e: &dyn std::fmt::Display| format!("cannot read {what} '{}': {e}", path.display());
    let meta = std::fs::metadata(path).map_err(|e| cannot(&e))?;
    if meta.is_dir() {
        return Err(format!(
            "{what} '{}' is a folder, not a file",
            path.display()
        ));
    }
    let mut head = Vec::with_capacity(n);
    std::fs::File::open(path)
        .and_then(|f| f.take(n as u64).read_to_end(&mut head))
        .map_err(|e| cannot(&e))?;
    note_input(path);
    Ok(head)
}

/// Which encodings [`read_text`] accepts besides UTF-8.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Encodings {
    /// UTF-8 only (POV-Ray files, TOML, catalogues).
    Utf8,
    /// UTF-8, or UTF-16 with a byte-order mark or a leading `<` (XML, as Mitsuba's parser
    /// reads it).
    Utf8OrUtf16,
}

/// A text file, at most [`MAX_TEXT_BYTES`], decoded. A byte sequence that is not valid in
/// the file's encoding is an error at its line and column.
pub fn read_text(path: &Path, what: &str, encodings: Encodings) -> Result<String, Diagnostic> {
    let bytes = read_capped(path, MAX_TEXT_BYTES, what).map_err(Diagnostic::new)?;
    decode_text(bytes, &Arc::new(path.to_path_buf()), what, encodings)
}

/// [`read_text`]'s decoding, for bytes read elsewhere; `file` locates errors.
pub fn decode_text(
    bytes: Vec<u8>,
    file: &Arc<PathBuf>,
    what: &str,
    encodings: Encodings,
) -> Result<String, Diagnostic> {
    if let Some(big_endian) = utf16_order(&bytes) {
        if encodings == Encodings::Utf8OrUtf16 {
            return decode_utf16(&bytes, big_endian, file, what);
        }
        return Err(Diagnostic::at(
            &Span::new(file.clone(), 1, 1),
            format!("the {what} is UTF-16 text; spektral reads this kind of file as UTF-8"),
        )
        .with_hint("save it as UTF-8"));
    }
    String::from_utf8(bytes).map_err(|e| {
        let bytes = e.as_bytes();
        let at = e.utf8_error().valid_up_to();
        let prefix = std::str::from_utf8(&bytes[..at]).unwrap_or_default();
        let (line, col) = line_col(prefix);
        Diagnostic::at(
            &Span::new(file.clone(), line, col),
            format!(
                "the {what} is not valid UTF-8: byte 0x{:02X} at offset {at} starts no character",
                bytes[at]
            ),
        )
        .with_hint("save the file as UTF-8")
    })
}

/// `Some(big_endian)` when `bytes` look like UTF-16: a byte-order mark, or `<` as the first
/// code unit.
fn utf16_order(bytes: &[u8]) -> Option<bool> {
    match bytes {
        [0xFF, 0xFE, ..] | [b'<', 0, ..] => Some(false),
        [0xFE, 0xFF, ..] | [0, b'<', ..] => Some(true),
        _ => None,
    }
}

fn decode_utf16(
    bytes: &[u8],
    big_endian: bool,
    file: &Arc<PathBuf>,
    what: &str,
) -> Result<String, Diagnostic> {
    let units = bytes.chunks(2).map(|c| match (c, big_endian) {
        ([a, b], false) => u16::from_le_bytes([*a, *b]),
        ([a, b], true) => u16::from_be_bytes([*a, *b]),
        // An odd byte at the end cannot be a code unit; decoded as an unpaired surrogate.
        _ => 0xD800,
    });
    let mut text = String::with_capacity(bytes.len() / 2);
    for (k, c) in char::decode_utf16(units).enumerate() {
        match c {
            Ok(c) => text.push(c),
            Err(e) => {
                let (line, col) = line_col(&text);
                return Err(Diagnostic::at(
                    &Span::new(file.clone(), line, col),
                    format!(
                        "the {what} is not valid UTF-16: code unit 0x{:04X} at byte offset {} is an unpaired surrogate",
                        e.unpaired_surrogate(),
                        2 * k
                    ),
                )
                .with_hint("save the file as UTF-8 or valid UTF-16"));
            }
        }
    }
    Ok(text
        .strip_prefix('\u{feff}')
        .map(str::to_string)
        .unwrap_or(text))
}

/// Line and column (1-based, in characters) just after `prefix`.
fn line_col(prefix: &str) -> (u32, u32) {
    let line = prefix.matches('\n').count() + 1;
    let last = prefix.rfind('\n').map_or(prefix, |i| &prefix[i + 1..]);
    (line as u32, last.chars().count() as u32 + 1)
}

pub fn human_bytes(b: u64) -> String {
    const UNITS: [(&str, u64); 3] = [("GiB", 1 << 30), ("MiB", 1 << 20), ("KiB", 1 << 10)];
    for (name, size) in UNITS {
        if b >= size && b % size == 0 {
            return format!("{} {name}", b / size);
        }
    }
    for (name, size) in UNITS {
        if b >= size {
            return format!("{:.1} {name}", b as f64 / size as f64);
        }
    }
    format!("{b} bytes")
}

/// The canonical path a write to `path` would replace: `path` itself resolved if it exists,
/// else its folder resolved joined with its name (an error if the folder does not exist).
pub fn canonical_target(path: &Path) -> Result<PathBuf, String> {
    if let Ok(p) = std::fs::canonicalize(path) {
        return Ok(p);
    }
    let name = path
        .file_name()
        .ok_or_else(|| format!("'{}' names no file", path.display()))?;
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let dir = std::fs::canonicalize(dir).map_err(|e| {
        format!(
            "cannot write '{}': folder '{}': {e}",
            path.display(),
            dir.display()
        )
    })?;
    Ok(dir.join(name))
}

/// An output of a run that cannot be planned, written or committed ([`Outputs`]), as a
/// diagnostic with what to do about it. Nothing was replaced: the old files are all kept.
pub fn output_failed(message: String) -> Diagnostic {
    let hint = if message.contains("would replace an input") {
        "write to another name: a run never overwrites its inputs (the scene, its includes, images and meshes)"
    } else if message.contains("same file as output") {
        "give each output of the run its own file"
    } else {
        "check that the output's folder exists and can be written; nothing was replaced"
    };
    Diagnostic::new(message).with_hint(hint)
}

/// Whether two existing paths are one file under two names (a hard link), which their
/// canonical paths do not show.
fn same_file(a: &Path, b: &Path) -> bool {
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        match (std::fs::metadata(a), std::fs::metadata(b)) {
            (Ok(a), Ok(b)) => a.dev() == b.dev() && a.ino() == b.ino(),
            _ => false,
        }
    }
    #[cfg(not(unix))]
    {
        let _ = (a, b);
        false
    }
}

/// One output of a run: where it goes and its temporary beside it.
struct Staged {
    target: PathBuf,
    tmp: PathBuf,
    written: bool,
}

/// A run's outputs as one transaction (see the module's doc). Dropped without
/// [`Outputs::commit`], it removes its temporaries and leaves every target as it was.
#[derive(Default)]
pub struct Outputs {
    staged: Vec<Staged>,
    canonical: Vec<PathBuf>,
}

impl Outputs {
    pub fn new() -> Self {
        Self::default()
    }

    /// Plans an output at `target` (`what` names it in errors: "image", "variance", …) and
    /// returns its index for [`Outputs::write`]. Refused, before anything is written: a
    /// target in a folder that does not exist, a folder, one of `inputs`, or a target
    /// another output of this run already has.
    pub fn plan(&mut self, target: &Path, what: &str, inputs: &[PathBuf]) -> Result<usize, String> {
        let canon = canonical_target(target)?;
        if canon.is_dir() {
            return Err(format!(
                "cannot write the {what} to '{}': it is a folder",
                target.display()
            ));
        }
        if inputs.contains(&canon) || inputs.iter().any(|i| same_file(i, &canon)) {
            return Err(format!(
                "the {what} '{}' would replace an input of this run",
                target.display()
            ));
        }
        if let Some(k) = self.canonical.iter().position(|c| *c == canon) {
            return Err(format!(
                "the {what} '{}' is the same file as output '{}' of this run",
                target.display(),
                self.staged[k].target.display()
            ));
        }
        self.canonical.push(canon);
        self.staged.push(Staged {
            target: target.to_path_buf(),
            tmp: temp_path(target, "tmp"),
            written: false,
        });
        Ok(self.staged.len() - 1)
    }

    /// Writes output `index` through `write`, which is given the temporary's path.
    pub fn write(
        &mut self,
        index: usize,
        write: impl FnOnce(&Path) -> Result<(), String>,
    ) -> Result<(), String> {
        let s = &mut self.staged[index];
        s.written = true;
        write(&s.tmp).map_err(|e| format!("cannot write '{}': {e}", s.target.display()))
    }

    /// Writes `bytes` as output `index`.
    pub fn write_bytes(&mut self, index: usize, bytes: &[u8]) -> Result<(), String> {
        self.write(index, |tmp| {
            std::fs::write(tmp, bytes).map_err(|e| e.to_string())
        })
    }

    /// Renames every written output into place. If one rename fails, the outputs already
    /// renamed get their previous contents back (or are removed if they did not exist).
    pub fn commit(mut self) -> Result<(), String> {
        let staged = std::mem::take(&mut self.staged);
        // (target, backup of its previous contents if it had any)
        let mut done: Vec<(PathBuf, Option<PathBuf>)> = Vec::new();
        let mut failure = None;
        for s in staged.iter().filter(|s| s.written) {
            let backup = temp_path(&s.target, "old");
            let had_old = match std::fs::symlink_metadata(&s.target) {
                Ok(m) if m.is_dir() => {
                    failure = Some(format!(
                        "cannot write '{}': it is a folder",
                        s.target.display()
                    ));
                    break;
                }
                Ok(_) => match std::fs::rename(&s.target, &backup) {
                    Ok(()) => true,
                    Err(e) => {
                        failure = Some(format!("cannot replace '{}': {e}", s.target.display()));
                        break;
                    }
                },
                Err(_) => false,
            };
            match std::fs::rename(&s.tmp, &s.target) {
                Ok(()) => done.push((s.target.clone(), had_old.then_some(backup))),
                Err(e) => {
                    if had_old {
                        let _ = std::fs::rename(&backup, &s.target);
                    }
                    failure = Some(format!(
                        "cannot move the finished file to '{}': {e}",
                        s.target.display()
                    ));
                    break;
                }
            }
        }
        match failure {
            None => {
                for (_, backup) in done {
                    if let Some(b) = backup {
                        let _ = std::fs::remove_file(b);
                    }
                }
                Ok(())
            }
            Some(e) => {
                for (target, backup) in done.into_iter().rev() {
                    match backup {
                        Some(b) => {
                            let _ = std::fs::rename(b, &target);
                        }
                        None => {
                            let _ = std::fs::remove_file(&target);
                        }
                    }
                }
                for s in &staged {
                    let _ = std::fs::remove_file(&s.tmp);
                }
                Err(e)
            }
        }
    }
}

impl Drop for Outputs {
    fn drop(&mut self) {
        for s in &self.staged {
            if s.written {
                let _ = std::fs::remove_file(&s.tmp);
            }
        }
    }
}

/// Writes one file as a transaction of one output.
pub fn write_atomically(
    target: &Path,
    what: &str,
    write: impl FnOnce(&Path) -> Result<(), String>,
) -> Result<(), String> {
    let mut out = Outputs::new();
    let k = out.plan(target, what, &[])?;
    out.write(k, write)?;
    out.commit()
}

/// Where the cache file `name` lives: `$SPEKTRAL_CACHE_DIR`, else `$XDG_CACHE_HOME/spektral`,
/// else `~/.cache/spektral` (None when no directory is known). What is cached there is
/// derived data a process can always recompute: a file that is missing, damaged or from
/// another build is recomputed, never trusted.
pub fn cache_path(name: &str) -> Option<PathBuf> {
    let dir = if let Some(d) = std::env::var_os("SPEKTRAL_CACHE_DIR") {
        PathBuf::from(d)
    } else if let Some(d) = std::env::var_os("XDG_CACHE_HOME").filter(|d| !d.is_empty()) {
        PathBuf::from(d).join("spektral")
    } else {
        PathBuf::from(std::env::var_os("HOME")?).join(".cache/spektral")
    };
    Some(dir.join(name))
}

/// The bytes of a small cache file (None when it is missing or longer than `cap`). Not an
/// input of the run: [`inputs_read`] does not list it.
pub fn read_cache(path: &Path, cap: u64) -> Option<Vec<u8>> {
    let mut bytes = Vec::new();
    std::fs::File::open(path)
        .ok()?
        .take(cap + 1)
        .read_to_end(&mut bytes)
        .ok()?;
    (bytes.len() as u64 <= cap).then_some(bytes)
}

/// Writes a cache file: to a temporary beside it, renamed into place, so a concurrent
/// reader never sees half of it. A cache that cannot be written only costs recomputing.
pub fn write_cache(path: &Path, bytes: &[u8]) {
    let tmp = temp_path(path, "tmp");
    let written = path
        .parent()
        .map_or(Ok(()), std::fs::create_dir_all)
        .and_then(|_| std::fs::write(&tmp, bytes))
        .and_then(|_| std::fs::rename(&tmp, path));
    if written.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
}

/// A hidden sibling of `path` for this process: `.NAME.PID.KIND`.
fn temp_path(path: &Path, kind: &str) -> PathBuf {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    path.with_file_name(format!(".{name}.{}.{kind}", std::process::id()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dir(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("spektral-files-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    fn listing(d: &Path) -> Vec<String> {
        let mut v: Vec<String> = std::fs::read_dir(d)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    }

    #[test]
    fn a_failed_rename_restores_the_outputs_already_replaced() {
        let d = dir("rollback");
        let (a, b) = (d.join("a.exr"), d.join("b.png"));
        std::fs::write(&a, b"old a").unwrap();
        let mut out = Outputs::new();
        let ka = out.plan(&a, "image", &[]).unwrap();
        let kb = out.plan(&b, "image", &[]).unwrap();
        out.write_bytes(ka, b"new a").unwrap();
        out.write_bytes(kb, b"new b").unwrap();
        // A folder appears where the second output goes after planning.
        std::fs::create_dir(&b).unwrap();
        assert!(out.commit().is_err());
        assert_eq!(std::fs::read(&a).unwrap(), b"old a");
        assert!(b.is_dir());
        assert_eq!(listing(&d), vec!["a.exr", "b.png"]);
    }

    #[test]
    fn dropped_without_commit_leaves_no_temporary() {
        let d = dir("drop");
        let a = d.join("a.exr");
        {
            let mut out = Outputs::new();
            let k = out.plan(&a, "image", &[]).unwrap();
            out.write_bytes(k, b"x").unwrap();
        }
        assert!(listing(&d).is_empty());
    }

    #[test]
    fn outputs_may_not_name_inputs_or_each_other() {
        let d = dir("names");
        let scene = d.join("scene.xml");
        std::fs::write(&scene, "<scene/>").unwrap();
        let inputs = vec![canonical_target(&scene).unwrap()];
        let mut out = Outputs::new();
        let e = out
            .plan(&d.join("./scene.xml"), "variance", &inputs)
            .unwrap_err();
        assert!(e.contains("would replace an input"), "{e}");
        // A hard link is the input under another name.
        let link = d.join("link.xml");
        std::fs::hard_link(&scene, &link).unwrap();
        let e = out.plan(&link, "converted file", &inputs).unwrap_err();
        assert!(e.contains("would replace an input"), "{e}");
        out.plan(&d.join("x.exr"), "image", &inputs).unwrap();
        let e = out.plan(&d.join("sub/../x.exr"), "variance", &inputs);
        // sub does not exist: refused either way, never accepted.
        assert!(e.is_err());
        std::fs::create_dir(d.join("sub")).unwrap();
        let e = out
            .plan(&d.join("sub/../x.exr"), "variance", &inputs)
            .unwrap_err();
        assert!(e.contains("same file as output"), "{e}");
        let e = out.plan(&d.join("sub"), "image", &inputs).unwrap_err();
        assert!(e.contains("is a folder"), "{e}");
    }

    #[test]
    fn reads_stop_at_the_cap() {
        let e = read_capped(Path::new("/dev/zero"), 1 << 10, "scene file").unwrap_err();
        assert!(e.contains("past the 1 KiB"), "{e}");
        let d = dir("cap");
        let f = d.join("big.xml");
        std::fs::write(&f, vec![b' '; 2048]).unwrap();
        let e = read_capped(&f, 1 << 10, "scene file").unwrap_err();
        assert!(e.contains("is 2048 bytes"), "{e}");
        let e = read_capped(&d, 1 << 10, "scene file").unwrap_err();
        assert!(e.contains("is a folder"), "{e}");
    }

    #[test]
    fn bad_text_is_located() {
        let file = Arc::new(PathBuf::from("t.xml"));
        let e = decode_text(
            b"ab\ncd\xffe".to_vec(),
            &file,
            "scene file",
            Encodings::Utf8,
        )
        .unwrap_err();
        assert_eq!(
            e.span.as_ref().map(|s| (s.line, s.col)),
            Some((2, 3)),
            "{e}"
        );
        // UTF-16LE with a BOM: "<a\n>" then an unpaired high surrogate.
        let mut b = vec![0xFF, 0xFE];
        for u in [
            '<' as u16,
            'a' as u16,
            '\n' as u16,
            '>' as u16,
            0xD800,
            'x' as u16,
        ] {
            b.extend(u.to_le_bytes());
        }
        let e = decode_text(b.clone(), &file, "scene file", Encodings::Utf8OrUtf16).unwrap_err();
        assert_eq!(
            e.span.as_ref().map(|s| (s.line, s.col)),
            Some((2, 2)),
            "{e}"
        );
        let e = decode_text(b, &file, "scene file", Encodings::Utf8).unwrap_err();
        assert!(e.message.contains("UTF-16"), "{e}");
        let mut good = vec![0xFE, 0xFF];
        for u in "<scene/>".encode_utf16() {
            good.extend(u.to_be_bytes());
        }
        assert_eq!(
            decode_text(good, &file, "scene file", Encodings::Utf8OrUtf16).unwrap(),
            "<scene/>"
        );
    }
}
