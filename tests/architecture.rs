//! ARCHITECTURE.md's import rules, checked: every `crate::…` and `super::…` path in `src/`
//! is resolved to the module it names, and each module may only reach the layers its row of
//! the table allows. A file in a folder the table does not know fails too, so the table
//! grows with the tree. Comments and string literals are skipped; inline `mod x { … }`
//! blocks (tests) are followed so that `super::` resolves as rustc resolves it.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

/// The layers of ARCHITECTURE.md's table, from the bottom up.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Layer {
    Diag,
    /// Capped reads, remembered inputs, output transactions: below everything that reads or
    /// writes a file.
    Files,
    /// Plain image enums (pixel format, filters, wrap modes) shared by ir, film and render.
    Raster,
    Pattern,
    Spectral,
    Optics,
    Sample,
    Image,
    Geometry,
    Film,
    Ir,
    Format,
    Render,
    Bind,
    /// The library root and the application around it: lib.rs, main.rs and cmd/ (the CLI), info, suite,
    /// reference, bindings, bake. May import anything.
    App,
}

use Layer::*;

/// Which layers a module of each layer may import (its own always). ARCHITECTURE.md has
/// the same table in prose.
fn allowed(from: Layer) -> &'static [Layer] {
    match from {
        Diag => &[],
        Files => &[Diag],
        Raster => &[],
        Pattern => &[],
        Spectral => &[Files, Diag],
        Optics => &[Spectral, Diag],
        Sample => &[Spectral, Diag],
        Image => &[Spectral, Files, Diag],
        Geometry => &[Sample, Spectral, Files, Diag],
        Film => &[Raster, Image, Spectral, Files, Diag],
        Ir => &[Raster, Pattern, Spectral, Diag],
        Format => &[Ir, Raster, Pattern, Geometry, Optics, Spectral, Files, Diag],
        Render => &[
            Film, Raster, Pattern, Image, Geometry, Sample, Optics, Spectral, Files, Diag,
        ],
        Bind => &[
            Render, Ir, Film, Raster, Pattern, Image, Geometry, Sample, Optics, Spectral, Files,
            Diag,
        ],
        App => &[
            Bind, Render, Format, Ir, Film, Geometry, Image, Raster, Pattern, Sample, Optics,
            Spectral, Files, Diag,
        ],
    }
}

/// The layer of a module path (its segments below `crate`), or None for a module the
/// table does not know.
fn layer_of(module: &[String]) -> Option<Layer> {
    let seg = |i: usize| module.get(i).map(String::as_str);
    Some(match seg(0) {
        None => App,
        Some("diag") => Diag,
        Some("files") => Files,
        Some("raster") => Raster,
        Some("pattern") => Pattern,
        Some("spectral") => Spectral,
        Some("optics") => Optics,
        Some("sample") => Sample,
        Some("image") => Image,
        Some("geometry") => Geometry,
        Some("film") => Film,
        Some("ir") => Ir,
        Some("format") => Format,
        Some("render") if seg(1) == Some("bind") => Bind,
        Some("render") => Render,
        Some("main" | "cmd" | "info" | "suite" | "reference" | "bindings" | "bake") => App,
        Some(_) => return None,
    })
}

/// The module a file under `src/` defines: src/render/bind/mod.rs → [render, bind].
fn file_module(rel: &Path) -> Vec<String> {
    let mut parts: Vec<String> = rel
        .components()
        .map(|c| c.as_os_str().to_string_lossy().into_owned())
        .collect();
    let last = parts.pop().unwrap_or_default();
    let stem = last.trim_end_matches(".rs");
    if !matches!(stem, "mod" | "lib") {
        parts.push(stem.to_string());
    }
    parts
}

/// The text with comments and string/char literals blanked (newlines kept).
fn strip(src: &str) -> String {
    let b: Vec<char> = src.chars().collect();
    let mut out = String::with_capacity(src.len());
    let mut i = 0;
    while i < b.len() {
        let c = b[i];
        let next = b.get(i + 1).copied();
        if c == '/' && next == Some('/') {
            while i < b.len() && b[i] != '\n' {
                i += 1;
            }
        } else if c == '/' && next == Some('*') {
            let mut depth = 0;
            while i < b.len() {
                if b[i] == '/' && b.get(i + 1) == Some(&'*') {
                    depth += 1;
                    i += 2;
                } else if b[i] == '*' && b.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    if b[i] == '\n' {
                        out.push('\n');
                    }
                    i += 1;
                }
            }
        } else if c == 'r'
            && (next == Some('"') || next == Some('#'))
            && !ident_char(b.get(i.wrapping_sub(1)).copied())
        {
            // Raw string r"…" or r#"…"#.
            let mut j = i + 1;
            let mut hashes = 0;
            while b.get(j) == Some(&'#') {
                hashes += 1;
                j += 1;
            }
            if b.get(j) != Some(&'"') {
                out.push(c);
                i += 1;
                continue;
            }
            j += 1;
            'raw: while j < b.len() {
                if b[j] == '"' && (0..hashes).all(|h| b.get(j + 1 + h) == Some(&'#')) {
                    j += 1 + hashes;
                    break 'raw;
                }
                if b[j] == '\n' {
                    out.push('\n');
                }
                j += 1;
            }
            out.push_str("\"\"");
            i = j;
        } else if c == '"' {
            i += 1;
            while i < b.len() && b[i] != '"' {
                if b[i] == '\\' {
                    i += 1;
                }
                if b.get(i) == Some(&'\n') {
                    out.push('\n');
                }
                i += 1;
            }
            out.push_str("\"\"");
            i += 1;
        } else if c == '\'' {
            // A char literal ('x', '\n', '\u{..}') or a lifetime ('a): skip only the former.
            let close = if next == Some('\\') {
                (i + 2..b.len().min(i + 12)).find(|&k| b[k] == '\'')
            } else if b.get(i + 2) == Some(&'\'') {
                Some(i + 2)
            } else {
                None
            };
            match close {
                Some(k) => {
                    out.push_str("' '");
                    i = k + 1;
                }
                None => {
                    out.push(c);
                    i += 1;
                }
            }
        } else {
            out.push(c);
            i += 1;
        }
    }
    out
}

fn ident_char(c: Option<char>) -> bool {
    c.is_some_and(|c| c.is_alphanumeric() || c == '_')
}

#[derive(Clone, Debug, PartialEq)]
enum Tok {
    Ident(String),
    PathSep,
    Open,
    Close,
    Comma,
    Semi,
    Other,
}

fn tokens(text: &str) -> Vec<(Tok, usize)> {
    let b: Vec<char> = text.chars().collect();
    let mut line = 1;
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        let c = b[i];
        if c == '\n' {
            line += 1;
            i += 1;
        } else if c.is_whitespace() {
            i += 1;
        } else if c.is_alphabetic() || c == '_' {
            let s = i;
            while i < b.len() && (b[i].is_alphanumeric() || b[i] == '_') {
                i += 1;
            }
            out.push((Tok::Ident(b[s..i].iter().collect()), line));
        } else if c == ':' && b.get(i + 1) == Some(&':') {
            out.push((Tok::PathSep, line));
            i += 2;
        } else {
            out.push((
                match c {
                    '{' => Tok::Open,
                    '}' => Tok::Close,
                    ',' => Tok::Comma,
                    ';' => Tok::Semi,
                    _ => Tok::Other,
                },
                line,
            ));
            i += 1;
        }
    }
    out
}

/// One path a file reaches: the line and the absolute module segments it names.
#[derive(Debug)]
struct Reach {
    line: usize,
    target: Vec<String>,
}

/// Expands a use tree starting at `toks[i]` with `prefix` already read; returns the index
/// after it. Every leaf path is pushed to `out`.
fn use_tree(
    toks: &[(Tok, usize)],
    mut i: usize,
    prefix: Vec<String>,
    out: &mut Vec<Vec<String>>,
) -> usize {
    let mut path = prefix;
    loop {
        match toks.get(i).map(|t| &t.0) {
            Some(Tok::Ident(s)) => {
                path.push(s.clone());
                i += 1;
                if toks.get(i).map(|t| &t.0) == Some(&Tok::PathSep) {
                    i += 1;
                    continue;
                }
                // `as name` ends the tree.
                if matches!(toks.get(i).map(|t| &t.0), Some(Tok::Ident(a)) if a == "as") {
                    i += 2;
                }
                out.push(path);
                return i;
            }
            Some(Tok::Open) => {
                i += 1;
                loop {
                    match toks.get(i).map(|t| &t.0) {
                        Some(Tok::Close) => {
                            return i + 1;
                        }
                        Some(Tok::Comma) => i += 1,
                        None => return i,
                        _ => i = use_tree(toks, i, path.clone(), out),
                    }
                }
            }
            Some(Tok::Other) => {
                // `*` glob: the path so far.
                out.push(path);
                return i + 1;
            }
            _ => {
                out.push(path);
                return i;
            }
        }
    }
}

/// Resolves `crate::`/`super::`/`self::` heads to an absolute module path, from `module`.
fn resolve(module: &[String], path: &[String]) -> Option<Vec<String>> {
    let mut base: Vec<String> = match path.first().map(String::as_str) {
        Some("crate") => Vec::new(),
        Some("super") | Some("self") => module.to_vec(),
        _ => return None,
    };
    let mut rest = &path[..];
    if rest[0] == "crate" {
        rest = &rest[1..];
    }
    while let Some(head) = rest.first() {
        match head.as_str() {
            "super" => {
                base.pop()?;
            }
            "self" => {}
            _ => break,
        }
        rest = &rest[1..];
    }
    base.extend(rest.iter().cloned());
    Some(base)
}

/// Every module path a source file reaches through `crate::`/`super::`.
fn reaches(module: &[String], src: &str) -> Vec<Reach> {
    let toks = tokens(&strip(src));
    let mut out = Vec::new();
    // Inline modules: (name, brace depth inside it).
    let mut inline: Vec<(String, usize)> = Vec::new();
    let mut depth = 0usize;
    let mut i = 0;
    let here = |inline: &Vec<(String, usize)>| {
        let mut m = module.to_vec();
        m.extend(inline.iter().map(|(n, _)| n.clone()));
        m
    };
    while i < toks.len() {
        let (t, line) = (&toks[i].0, toks[i].1);
        match t {
            Tok::Open => depth += 1,
            Tok::Close => {
                if inline.last().is_some_and(|(_, d)| *d == depth) {
                    inline.pop();
                }
                depth = depth.saturating_sub(1);
            }
            Tok::Ident(k) if k == "mod" => {
                if let (Some((Tok::Ident(name), _)), Some((Tok::Open, _))) =
                    (toks.get(i + 1), toks.get(i + 2))
                {
                    inline.push((name.clone(), depth + 1));
                    depth += 1;
                    i += 3;
                    continue;
                }
            }
            Tok::Ident(k) if k == "use" => {
                let mut leaves = Vec::new();
                let end = use_tree(&toks, i + 1, Vec::new(), &mut leaves);
                let m = here(&inline);
                for leaf in leaves {
                    if let Some(target) = resolve(&m, &leaf) {
                        out.push(Reach { line, target });
                    }
                }
                i = end.max(i + 1);
                continue;
            }
            Tok::Ident(k)
                if (k == "crate" || k == "super")
                    && toks.get(i + 1).map(|t| &t.0) == Some(&Tok::PathSep) =>
            {
                // An expression or type path: crate::a::b… / super::super::x…
                let prev_sep = i > 0 && toks[i - 1].0 == Tok::PathSep;
                if !prev_sep {
                    let mut path = vec![k.clone()];
                    let mut j = i + 1;
                    while toks.get(j).map(|t| &t.0) == Some(&Tok::PathSep) {
                        match toks.get(j + 1) {
                            Some((Tok::Ident(s), _)) => {
                                path.push(s.clone());
                                j += 2;
                            }
                            _ => break,
                        }
                    }
                    if let Some(target) = resolve(&here(&inline), &path) {
                        out.push(Reach { line, target });
                    }
                    i = j;
                    continue;
                }
            }
            _ => {}
        }
        i += 1;
    }
    out
}

/// The rule breaks of one file, as "file:line: from → to (path)".
fn violations(rel: &Path, src: &str) -> Vec<String> {
    let module = file_module(rel);
    let Some(from) = layer_of(&module) else {
        return vec![format!(
            "src/{}: module {:?} is in no row of ARCHITECTURE.md's import table (tests/architecture.rs `layer_of`)",
            rel.display(),
            module.join("::")
        )];
    };
    let mut out = Vec::new();
    for r in reaches(&module, src) {
        // A path into the crate root's own items (crate::load_scene) is the App layer.
        let to = layer_of(&r.target).unwrap_or(App);
        if to != from && !allowed(from).contains(&to) {
            out.push(format!(
                "src/{}:{}: {:?} may not import {:?} (crate::{})",
                rel.display(),
                r.line,
                from,
                to,
                r.target.join("::")
            ));
        }
    }
    out
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).expect("src/ is readable") {
        let p = e.expect("dir entry").path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

#[test]
fn imports_follow_the_flow() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    files.sort();
    assert!(
        files.len() > 50,
        "found only {} files under src/",
        files.len()
    );
    let mut all = Vec::new();
    let mut reached = 0;
    for f in &files {
        let rel = f.strip_prefix(&src).unwrap();
        let text = std::fs::read_to_string(f).unwrap();
        reached += reaches(&file_module(rel), &text).len();
        all.extend(violations(rel, &text));
    }
    // The checker must have seen the crate's imports, not skipped them.
    assert!(
        reached > 300,
        "only {reached} crate paths found: the scanner is broken"
    );
    assert!(
        all.is_empty(),
        "{} imports against ARCHITECTURE.md's table:\n{}",
        all.len(),
        all.join("\n")
    );
}

#[test]
fn every_layer_of_the_table_is_documented() {
    let doc =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("ARCHITECTURE.md"))
            .expect("ARCHITECTURE.md");
    for (name, layer) in [
        ("diag", Diag),
        ("files", Files),
        ("raster", Raster),
        ("pattern", Pattern),
        ("spectral", Spectral),
        ("optics", Optics),
        ("sample", Sample),
        ("image", Image),
        ("geometry", Geometry),
        ("film", Film),
        ("ir", Ir),
        ("format", Format),
        ("render", Render),
        ("render/bind", Bind),
    ] {
        let table = &doc[doc
            .find("## Who may import whom")
            .expect("the import table's heading")..];
        let row = table
            .lines()
            .find(|l| l.starts_with(&format!("| `{name}")))
            .unwrap_or_else(|| panic!("ARCHITECTURE.md has no table row for `{name}`"));
        let may: BTreeSet<&str> = row
            .split('|')
            .nth(2)
            .unwrap_or("")
            .split('`')
            .skip(1)
            .step_by(2)
            .collect();
        let expect: BTreeSet<&str> = allowed(layer)
            .iter()
            .map(|l| match l {
                Diag => "diag",
                Files => "files",
                Raster => "raster",
                Pattern => "pattern",
                Spectral => "spectral",
                Optics => "optics",
                Sample => "sample",
                Image => "image",
                Geometry => "geometry",
                Film => "film",
                Ir => "ir",
                Format => "format",
                Render => "render",
                Bind => "render/bind",
                App => "app",
            })
            .collect();
        assert_eq!(
            may, expect,
            "ARCHITECTURE.md's row for `{name}` and the checked table differ"
        );
    }
}

// The checker itself: each rule break below must be found, and legal paths must pass.

#[test]
fn checker_finds_a_renderer_reading_the_ir() {
    let v = violations(
        Path::new("render/path.rs"),
        "use crate::ir::Integrator;\nfn f() {}",
    );
    assert_eq!(v.len(), 1, "{v:?}");
    assert!(
        v[0].contains("render/path.rs:1") && v[0].contains("Ir"),
        "{v:?}"
    );
}

#[test]
fn checker_finds_grouped_and_expression_paths() {
    let src = "use crate::{diag::Span, render::{bsdf::Bsdf, texture}};\nfn f() { let x = crate::render::bind::bind(); }";
    let v = violations(Path::new("format/mitsuba/bsdf/diffuse.rs"), src);
    assert_eq!(v.len(), 3, "{v:?}");
    assert!(v[2].contains(":2:") && v[2].contains("Bind"), "{v:?}");
}

#[test]
fn checker_resolves_super_across_folders() {
    // From film/io.rs, super is film and super::super the crate root: render::World.
    let v = violations(Path::new("film/io.rs"), "use super::super::render::World;");
    assert_eq!(v.len(), 1, "{v:?}");
    // An integrator taking World from the builder.
    let v = violations(Path::new("render/direct.rs"), "use super::bind::World;");
    assert_eq!(v.len(), 1, "{v:?}");
    let ok = violations(
        Path::new("render/bind/shapes.rs"),
        "use super::super::bsdf::Bsdf; use super::Cx;",
    );
    assert!(ok.is_empty(), "{ok:?}");
}

#[test]
fn checker_follows_inline_modules_and_skips_comments() {
    let src = "//! see crate::render::World\nfn f() { let s = \"crate::render::x\"; }\n#[cfg(test)]\nmod tests {\n    use super::*;\n    use super::super::spectral::Spectrum;\n}\n";
    let v = violations(Path::new("ir/mod.rs"), src);
    assert!(v.is_empty(), "{v:?}");
    let v = violations(
        Path::new("ir/mod.rs"),
        "mod tests { use super::super::render::World; }",
    );
    assert_eq!(v.len(), 1, "{v:?}");
}

#[test]
fn checker_refuses_unknown_folders() {
    let v = violations(Path::new("emit/pov.rs"), "fn f() {}");
    assert_eq!(v.len(), 1);
    assert!(v[0].contains("no row"), "{v:?}");
}
