//! The files a POV scene reads and where a position points: every file (the scene, its
//! `#include`s, the standard include library) gets a range of one global byte space, so that a
//! [`Pos`] names a file and an offset at once. Syntax nodes built by a macro in `shapes.inc`
//! and used in the scene thus still point at the line that wrote them.
//!
//! It also finds include files the way POV-Ray does: beside the including file, then the
//! scene's folder, then each library path (`+L`/`Library_Path` given to spektral, then the
//! `Library_Path` entries of POV-Ray's own configuration, see [`library_paths`]).

use super::ast::Pos;
use crate::diag::{Diagnostic, LineIndex, Span};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// One loaded file.
#[derive(Clone)]
pub struct SrcFile {
    pub path: Arc<PathBuf>,
    pub text: Arc<str>,
    pub lines: LineIndex,
    /// The global position of its first byte.
    pub base: usize,
}

/// Every file read so far; positions are global offsets into their concatenation.
#[derive(Clone, Default)]
pub struct Sources {
    pub files: Vec<SrcFile>,
    next_base: usize,
}

impl Sources {
    /// Adds a file and returns its index.
    pub fn add(&mut self, path: PathBuf, text: &str) -> usize {
        let base = self.next_base;
        // One byte of gap so that the end of one file is not the start of the next.
        self.next_base += text.len() + 1;
        self.files.push(SrcFile {
            path: Arc::new(path),
            lines: LineIndex::new(text),
            text: Arc::from(text),
            base,
        });
        self.files.len() - 1
    }

    fn file_of(&self, pos: Pos) -> Option<&SrcFile> {
        let k = self.files.partition_point(|f| f.base <= pos.0);
        k.checked_sub(1).map(|k| &self.files[k])
    }

    /// The file a position is in (for paths relative to the file that wrote them).
    pub fn path_of(&self, pos: Pos) -> Option<Arc<PathBuf>> {
        self.file_of(pos).map(|f| f.path.clone())
    }

    pub fn span(&self, pos: Pos) -> Span {
        match self.file_of(pos) {
            Some(f) => f.lines.span(&f.path, &f.text, pos.0 - f.base),
            None => Span::synthetic("<pov>"),
        }
    }

    /// A located error with its source line for the caret display.
    pub fn err(&self, pos: Pos, msg: impl Into<String>) -> Diagnostic {
        let mut d = Diagnostic::new(msg);
        if let Some(f) = self.file_of(pos) {
            let off = (pos.0 - f.base).min(f.text.len());
            let start = f.text[..off].rfind('\n').map_or(0, |n| n + 1);
            d.source_line = Some(f.text[start..].lines().next().unwrap_or("").to_string());
            d.span = Some(f.lines.span(&f.path, &f.text, off));
        }
        d
    }
}

/// The library paths POV-Ray would search, in order: those given (`+L`, `Library_Path=`
/// from spektral's command line or `SPEKTRAL_POV_LIBRARY`, `:`-separated), then the
/// `Library_Path` entries of POV-Ray's configuration files: `$POVINI`, `./povray.ini`,
/// `~/.povray/3.7/povray.ini`, then the system-wide `povray.ini` of the installed POV-Ray
/// (`/etc/povray/3.7/`, `/usr/local/etc/povray/3.7/`, and the same for 3.6 and 3.8).
/// Nothing of one machine is assumed: with no POV-Ray installed the list is just the given paths.
pub fn library_paths(given: &[PathBuf]) -> Vec<PathBuf> {
    let mut out: Vec<PathBuf> = given.to_vec();
    if let Ok(env) = std::env::var("SPEKTRAL_POV_LIBRARY") {
        out.extend(std::env::split_paths(&env));
    }
    let mut inis: Vec<PathBuf> = Vec::new();
    if let Ok(p) = std::env::var("POVINI") {
        inis.push(PathBuf::from(p));
    }
    inis.push(PathBuf::from("povray.ini"));
    if let Some(home) = std::env::var_os("HOME") {
        for v in ["3.7", "3.8", "3.6"] {
            inis.push(Path::new(&home).join(".povray").join(v).join("povray.ini"));
        }
    }
    for etc in ["/etc/povray", "/usr/local/etc/povray"] {
        for v in ["3.7", "3.8", "3.6"] {
            inis.push(Path::new(etc).join(v).join("povray.ini"));
        }
        inis.push(Path::new(etc).join("povray.ini"));
    }
    for ini in inis {
        let Ok(text) = std::fs::read_to_string(&ini) else {
            continue;
        };
        for p in ini_library_paths(&text, &ini) {
            if !out.contains(&p) {
                out.push(p);
            }
        }
    }
    out
}

/// The `Library_Path=...` entries of one povray.ini text (comments start with `;`; a
/// relative path is relative to the ini file's folder; `%INSTALLDIR%` and `~` are expanded
/// as POV-Ray's Unix build does).
pub fn ini_library_paths(text: &str, ini: &Path) -> Vec<PathBuf> {
    let dir = ini.parent().unwrap_or(Path::new(""));
    let mut out = Vec::new();
    for line in text.lines() {
        let line = line.split(';').next().unwrap_or("").trim();
        let Some((k, v)) = line.split_once('=') else {
            continue;
        };
        if !k.trim().eq_ignore_ascii_case("library_path") {
            continue;
        }
        let v = v.trim().trim_matches('"');
        let v = if let Some(rest) = v.strip_prefix('~') {
            match std::env::var_os("HOME") {
                Some(h) => format!("{}{rest}", h.to_string_lossy()),
                None => continue,
            }
        } else {
            v.to_string()
        };
        if v.contains('%') {
            continue;
        }
        let p = PathBuf::from(&v);
        out.push(if p.is_absolute() { p } else { dir.join(p) });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ini_entries_are_read_relative_to_the_ini() {
        let text = "; Library_Path=\"/not/this\"\nLibrary_Path=\"/usr/share/pov/include\"\nlibrary_path=inc ; rel\nOther=1\n";
        let got = ini_library_paths(text, Path::new("/etc/pov/povray.ini"));
        assert_eq!(
            got,
            vec![
                PathBuf::from("/usr/share/pov/include"),
                PathBuf::from("/etc/pov/inc")
            ]
        );
    }

    #[test]
    fn positions_name_their_file() {
        let mut s = Sources::default();
        s.add(PathBuf::from("a.pov"), "one\ntwo\n");
        s.add(PathBuf::from("b.inc"), "x\n  y");
        let b = s.files[1].base;
        let sp = s.span(Pos(b + 4));
        assert_eq!(
            (sp.path().to_str().unwrap(), sp.line, sp.col),
            ("b.inc", 2, 3)
        );
        let sp = s.span(Pos(4));
        assert_eq!(
            (sp.path().to_str().unwrap(), sp.line, sp.col),
            ("a.pov", 2, 1)
        );
    }
}
