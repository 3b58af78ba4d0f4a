//! Stage 1 of the Mitsuba front end: XML text → a located node tree.
//!
//! This stage knows XML and the scene-file directives that are pure text processing:
//! `<scene version>`, `<default>`, `$name` substitution, `<include>`, `<path>`. It knows
//! nothing about plugins; `scene.rs` and the category modules do.

use crate::diag::{Diagnostic, LineIndex, Result, Span};
use quick_xml::events::Event;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Deepest chain of nested `<include>`s accepted.
pub const MAX_INCLUDE_DEPTH: usize = 32;

/// The most `<include>`s one scene expands (every inclusion of a file counted) and the most
/// bytes they read in all: a file that includes the next one twice per level would
/// otherwise be read 2^depth times.
pub const MAX_INCLUDES: usize = 10_000;
pub const MAX_INCLUDED_BYTES: u64 = crate::files::MAX_TEXT_BYTES;

/// One attribute, with the span of its name (where errors about it point).
#[derive(Clone, Debug)]
pub struct Attr {
    pub name: String,
    pub value: String,
    pub span: Span,
}

/// One element. `span` points at its `<`.
#[derive(Clone, Debug)]
pub struct Node {
    pub tag: String,
    pub attrs: Vec<Attr>,
    pub children: Vec<Node>,
    pub span: Span,
    /// Folder of the file this element was read from (relative file names start here).
    pub base_dir: PathBuf,
}

impl Node {
    pub fn attr(&self, name: &str) -> Option<&Attr> {
        self.attrs.iter().find(|a| a.name == name)
    }

    pub fn attr_value(&self, name: &str) -> Option<&str> {
        self.attr(name).map(|a| a.value.as_str())
    }
}

/// A whole scene after includes and substitution: the `<scene>` element and the folders
/// searched for the files plugins read, in order, as Mitsuba's file resolver holds them when
/// its plugins are made: the main scene's `<path>` folders (latest first), the main scene's
/// folder, the current folder. A file named in an included file is looked for there too,
/// not beside the included file (as in Mitsuba 3.9.1).
#[derive(Clone, Debug)]
pub struct Document {
    pub root: Node,
    pub version: (u32, u32, u32),
    pub search_paths: Vec<PathBuf>,
    /// What was mapped from older Mitsuba versions, one note per file (`upgrade.rs`).
    pub notes: Vec<Diagnostic>,
}

/// Reads `path` and everything it includes.
pub fn parse_file(path: &Path, defines: &[(String, String)]) -> Result<Document> {
    let text = crate::files::read_text(path, "scene file", crate::files::Encodings::Utf8OrUtf16)?;
    parse_str(&text, path, defines)
}

/// Parses `text` as if it had been read from `path` (which locates errors and includes).
pub fn parse_str(text: &str, path: &Path, defines: &[(String, String)]) -> Result<Document> {
    let file = Arc::new(path.to_path_buf());
    let raw = parse_raw(text, &file)?;
    if raw.tag != "scene" {
        return Err(Diagnostic::at(
            &raw.span,
            format!("the root element must be <scene>, found <{}>", raw.tag),
        ));
    }
    // The main scene's folder, then the current folder (an empty path).
    let root_dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
    let mut ctx = Ctx {
        params: Vec::new(),
        defined: HashMap::new(),
        used: Vec::new(),
        search_paths: vec![root_dir, PathBuf::new()],
        includes: 0,
        included_bytes: 0,
        notes: Vec::new(),
    };
    for (name, value) in defines {
        ctx.set_param(name, value);
    }
    let from_command_line = ctx.params.len();
    let mut stack = vec![canonical(path)];
    let mut raw = raw;
    let mut notes = Vec::new();
    upgrade_raw(&mut raw, &mut notes);
    let root = ctx.process(raw, &mut stack)?;
    ctx.check_all_used(from_command_line, &root.span)?;
    let version_attr = root.attr("version").ok_or_else(|| {
        Diagnostic::at(&root.span, "<scene> needs a version attribute")
            .with_hint("write <scene version=\"3.0.0\">")
    })?;
    let version = parse_version(&version_attr.value).ok_or_else(|| {
        Diagnostic::at(
            &version_attr.span,
            format!("invalid scene version \"{}\"", version_attr.value),
        )
        .with_hint("expected major.minor.patch, e.g. \"3.0.0\"")
    })?;
    notes.append(&mut ctx.notes);
    Ok(Document {
        root,
        version,
        search_paths: ctx.search_paths,
        notes,
    })
}

pub use super::upgrade::camel_to_snake;

fn parse_version(s: &str) -> Option<(u32, u32, u32)> {
    let parts: Vec<&str> = s.trim().split('.').collect();
    if parts.is_empty() || parts.len() > 3 {
        return None;
    }
    let mut v = [0u32; 3];
    for (i, p) in parts.iter().enumerate() {
        v[i] = p.parse().ok()?;
    }
    Some((v[0], v[1], v[2]))
}

fn canonical(p: &Path) -> PathBuf {
    std::fs::canonicalize(p).unwrap_or_else(|_| p.to_path_buf())
}

/// An element as written, before any directive was applied.
pub(super) struct RawNode {
    pub(super) tag: String,
    pub(super) attrs: Vec<Attr>,
    pub(super) children: Vec<RawNode>,
    pub(super) span: Span,
}

impl RawNode {
    /// An attribute made by an upgrade, located at `span`.
    pub(super) fn attr_at(name: &str, value: String, span: &Span) -> Attr {
        Attr {
            name: name.to_string(),
            value,
            span: span.clone(),
        }
    }
}

/// Upgrades one file's raw tree by its own `version` attribute (left for the reader to
/// check when it is missing or malformed), noting what was mapped beyond Mitsuba.
fn upgrade_raw(raw: &mut RawNode, notes: &mut Vec<Diagnostic>) {
    let Some(version) = raw
        .attrs
        .iter()
        .find(|a| a.name == "version")
        .and_then(|a| parse_version(&a.value))
    else {
        return;
    };
    let mapped = super::upgrade::upgrade(raw, version);
    if !mapped.is_empty() {
        notes.push(Diagnostic::at(
            &raw.span,
            format!(
                "a version {}.{}.{} file, read as Mitsuba 0.6 defined it: {}",
                version.0,
                version.1,
                version.2,
                mapped.join("; ")
            ),
        ));
    }
}

/// How deep elements may nest in one file.
const MAX_NESTING: usize = 64;

/// Reads the XML of one file into raw elements. Any syntax error becomes a located
/// diagnostic.
fn parse_raw(text: &str, file: &Arc<PathBuf>) -> Result<RawNode> {
    // quick-xml skips a byte-order mark without counting it, which put every span of such
    // a file 3 bytes early (found by fuzzing): strip it here so offsets agree.
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut reader = quick_xml::Reader::from_str(text);
    {
        let cfg = reader.config_mut();
        cfg.check_end_names = true;
        cfg.expand_empty_elements = false;
        cfg.trim_text(false);
    }
    let lines = LineIndex::new(text);
    let span_at = |off: usize| lines.span(file, text, off);
    let mut stack: Vec<RawNode> = Vec::new();
    let mut root: Option<RawNode> = None;
    loop {
        let start = reader.buffer_position() as usize;
        let event = match reader.read_event() {
            Ok(e) => e,
            Err(e) => {
                let pos = reader.error_position() as usize;
                return Err(Diagnostic::at(&span_at(pos), format!("malformed XML: {e}")));
            }
        };
        match event {
            Event::Start(e) => {
                let node = raw_element(&e, text, start, file, &lines)?;
                // Deeper nesting than any scene needs would overflow the stack of the
                // recursive passes that follow (found by fuzzing).
                if stack.len() >= MAX_NESTING {
                    return Err(Diagnostic::at(
                        &node.span,
                        format!("elements nest more than {MAX_NESTING} deep"),
                    ));
                }
                if root.is_some() && stack.is_empty() {
                    return Err(Diagnostic::at(
                        &node.span,
                        "malformed XML: a second root element; a scene file has one <scene>",
                    ));
                }
                stack.push(node);
            }
            Event::Empty(e) => {
                let node = raw_element(&e, text, start, file, &lines)?;
                match stack.last_mut() {
                    Some(parent) => parent.children.push(node),
                    None if root.is_none() => root = Some(node),
                    None => {
                        return Err(Diagnostic::at(
                            &node.span,
                            "malformed XML: a second root element; a scene file has one <scene>",
                        ));
                    }
                }
            }
            Event::End(_) => {
                let node = stack.pop().expect("quick-xml checks end tags");
                match stack.last_mut() {
                    Some(parent) => parent.children.push(node),
                    None => root = Some(node),
                }
            }
            Event::Text(t) => {
                let raw: &str = t.as_ref();
                let raw = raw.as_bytes();
                if let Some(i) = raw.iter().position(|b| !b.is_ascii_whitespace()) {
                    return Err(Diagnostic::at(
                        &span_at(start + i),
                        "unexpected text; Mitsuba scene files hold only elements and attributes",
                    )
                    .with_hint(
                        "values go in attributes, e.g. <float name=\"radius\" value=\"1\"/>",
                    ));
                }
            }
            Event::CData(_) | Event::GeneralRef(_) => {
                return Err(Diagnostic::at(
                    &span_at(start),
                    "unexpected text; Mitsuba scene files hold only elements and attributes",
                ));
            }
            Event::Comment(_) | Event::Decl(_) | Event::PI(_) | Event::DocType(_) => {}
            Event::Eof => break,
        }
    }
    if let Some(open) = stack.last() {
        return Err(Diagnostic::at(
            &open.span,
            format!("malformed XML: <{}> is never closed", open.tag),
        ));
    }
    root.ok_or_else(|| {
        Diagnostic::at(
            &span_at(text.len()),
            "malformed XML: the file holds no element",
        )
        .with_hint("a scene file looks like <scene version=\"3.0.0\"> ... </scene>")
    })
}

/// Splits a start tag's content (`name a="1" b='2'`, which begins one byte after `<` at
/// `start`) into its name and located attributes.
fn raw_element(
    e: &quick_xml::events::BytesStart<'_>,
    text: &str,
    start: usize,
    file: &Arc<PathBuf>,
    lines: &LineIndex,
) -> Result<RawNode> {
    let content: &str = e;
    let base = start + 1;
    let span_at = |off: usize| lines.span(file, text, base + off);
    let bytes = content.as_bytes();
    let is_ws = |b: u8| b == b' ' || b == b'\t' || b == b'\n' || b == b'\r';
    let mut i = 0;
    while i < bytes.len() && !is_ws(bytes[i]) {
        i += 1;
    }
    let tag = content[..i].to_string();
    let mut attrs: Vec<Attr> = Vec::new();
    // Names seen, to find a repeated one in O(1) (80k attributes took 23 s with a scan).
    let mut seen: std::collections::HashSet<&str> = std::collections::HashSet::new();
    loop {
        while i < bytes.len() && is_ws(bytes[i]) {
            i += 1;
        }
        if i >= bytes.len() {
            break;
        }
        let name_start = i;
        while i < bytes.len() && !is_ws(bytes[i]) && bytes[i] != b'=' {
            i += 1;
        }
        let name = &content[name_start..i];
        while i < bytes.len() && is_ws(bytes[i]) {
            i += 1;
        }
        if i >= bytes.len() || bytes[i] != b'=' {
            return Err(Diagnostic::at(
                &span_at(name_start),
                format!("malformed XML: attribute \"{name}\" has no value"),
            )
            .with_hint(format!("write {name}=\"...\"")));
        }
        i += 1;
        while i < bytes.len() && is_ws(bytes[i]) {
            i += 1;
        }
        let quote = bytes.get(i).copied();
        if quote != Some(b'"') && quote != Some(b'\'') {
            return Err(Diagnostic::at(
                &span_at(i.min(bytes.len())),
                format!("malformed XML: the value of attribute \"{name}\" must be quoted"),
            ));
        }
        let quote = quote.unwrap();
        i += 1;
        let value_start = i;
        while i < bytes.len() && bytes[i] != quote {
            i += 1;
        }
        if i >= bytes.len() {
            return Err(Diagnostic::at(
                &span_at(value_start - 1),
                format!("malformed XML: the value of attribute \"{name}\" is not closed"),
            ));
        }
        let raw_value = &content[value_start..i];
        i += 1;
        let value = quick_xml::escape::unescape(raw_value).map_err(|err| {
            Diagnostic::at(&span_at(value_start), format!("malformed XML: {err}"))
        })?;
        let span = span_at(name_start);
        if !seen.insert(name) {
            return Err(Diagnostic::at(
                &span,
                format!("malformed XML: attribute \"{name}\" is given twice"),
            ));
        }
        attrs.push(Attr {
            name: name.to_string(),
            value: value.into_owned(),
            span,
        });
    }
    Ok(RawNode {
        tag,
        attrs,
        children: Vec::new(),
        span: lines.span(file, text, start),
    })
}

/// The state of directive processing, threaded through includes in document order.
struct Ctx {
    /// Parameters in definition order (command line first).
    params: Vec<(String, String)>,
    defined: HashMap<String, usize>,
    /// Whether each of `params` has been substituted somewhere.
    used: Vec<bool>,
    /// Mitsuba's file resolver while a file is read: the folders an `<include>` or `<path>`
    /// not found beside its own file is looked for in, in order. An included file's folder
    /// and the `<path>` folders named in it are put in front while it is read and dropped
    /// after it; what the main scene leaves here is what plugins search.
    search_paths: Vec<PathBuf>,
    /// `<include>`s expanded so far and the bytes they read (see [`MAX_INCLUDES`]).
    includes: usize,
    included_bytes: u64,
    /// Upgrade notes of included files.
    notes: Vec<Diagnostic>,
}

impl Ctx {
    fn set_param(&mut self, name: &str, value: &str) {
        match self.defined.get(name) {
            Some(&i) => self.params[i].1 = value.to_string(),
            None => {
                self.defined.insert(name.to_string(), self.params.len());
                self.params.push((name.to_string(), value.to_string()));
                self.used.push(false);
            }
        }
    }

    /// Mitsuba 3.9.1 refuses a `-D` parameter the scene never substitutes ("Found unused
    /// parameters"; a `<default>` of the same name is no use of it): the first
    /// `from_command_line` parameters are the command line's.
    fn check_all_used(&self, from_command_line: usize, scene: &Span) -> Result<()> {
        let unused: Vec<String> = (0..from_command_line)
            .filter(|&i| !self.used[i])
            .map(|i| format!("-D {}={}", self.params[i].0, self.params[i].1))
            .collect();
        if unused.is_empty() {
            return Ok(());
        }
        let names: Vec<String> = (0..from_command_line)
            .filter(|&i| !self.used[i])
            .map(|i| format!("${}", self.params[i].0))
            .collect();
        Err(Diagnostic::at(
            scene,
            format!(
                "unused parameter{} {}: the scene never writes {}",
                if unused.len() > 1 { "s" } else { "" },
                unused.join(", "),
                names.join(", ")
            ),
        )
        .with_hint("Mitsuba 3.9.1 refuses parameters a scene does not use: drop them, or write $name where the value belongs"))
    }

    /// Replaces every `$name` in an attribute value. A name is the longest run of
    /// letters, digits and `_` after `$`; an undefined one is an error at the attribute.
    fn substitute(&mut self, attr: &mut Attr) -> Result<()> {
        const MAX_SUBSTITUTED_LEN: usize = 1 << 20;
        if !attr.value.contains('$') {
            return Ok(());
        }
        let mut out = String::new();
        let mut rest = attr.value.as_str();
        while let Some(pos) = rest.find('$') {
            out.push_str(&rest[..pos]);
            let after = &rest[pos + 1..];
            let len = after
                .char_indices()
                .find(|(_, c)| !(c.is_ascii_alphanumeric() || *c == '_'))
                .map_or(after.len(), |(i, _)| i);
            let name = &after[..len];
            if name.is_empty() {
                return Err(Diagnostic::at(
                    &attr.span,
                    format!(
                        "attribute \"{}\": `$` must be followed by a parameter name",
                        attr.name
                    ),
                ));
            }
            match self.defined.get(name) {
                Some(&i) => {
                    self.used[i] = true;
                    out.push_str(&self.params[i].1);
                    // Defaults that expand each other can grow exponentially (found by
                    // fuzzing): refuse before the memory is gone.
                    if out.len() > MAX_SUBSTITUTED_LEN {
                        return Err(Diagnostic::at(
                            &attr.span,
                            format!("attribute \"{}\" grows past {MAX_SUBSTITUTED_LEN} bytes through $-substitution", attr.name),
                        )
                        .with_hint("a <default> that repeats other parameters many times over"));
                    }
                }
                None => {
                    return Err(Diagnostic::at(
                        &attr.span,
                        format!("undefined parameter ${name} in attribute \"{}\"", attr.name),
                    )
                    .with_hint(format!(
                        "define it with <default name=\"{name}\" value=\"...\"/> or on the command line with -D {name}=..."
                    )));
                }
            }
            rest = &after[len..];
        }
        out.push_str(rest);
        attr.value = out;
        Ok(())
    }

    /// Applies directives to `raw` and its subtree, in document order.
    fn process(&mut self, raw: RawNode, stack: &mut Vec<PathBuf>) -> Result<Node> {
        let file = raw.span.path().to_path_buf();
        let base_dir = file.parent().map(Path::to_path_buf).unwrap_or_default();
        let mut attrs = raw.attrs;
        for a in &mut attrs {
            if !(raw.tag == "default" && a.name == "name") {
                self.substitute(a)?;
            }
        }
        let mut node = Node {
            tag: raw.tag,
            attrs,
            children: Vec::new(),
            span: raw.span,
            base_dir,
        };
        for child in raw.children {
            match child.tag.as_str() {
                "default" => {
                    let d = self.process(child, stack)?;
                    check_attrs(&d, &["name", "value"])?;
                    let name = require_attr(&d, "name")?;
                    let value = require_attr(&d, "value")?;
                    if name.value.is_empty() {
                        return Err(Diagnostic::at(&name.span, "<default>: the name is empty"));
                    }
                    if !self.defined.contains_key(&name.value) {
                        self.set_param(&name.value.clone(), &value.value.clone());
                    }
                }
                "path" => {
                    let p = self.process(child, stack)?;
                    check_attrs(&p, &["value"])?;
                    let value = require_attr(&p, "value")?;
                    let dir = find(&value.value, &p.base_dir, &self.search_paths, Path::is_dir)
                        .ok_or_else(|| {
                            Diagnostic::at(
                                &value.span,
                                format!("<path>: folder \"{}\" does not exist", value.value),
                            )
                            .with_hint(format!(
                                "looked in {}, the folders searched for includes and the current folder",
                                display_dir(&p.base_dir)
                            ))
                        })?;
                    // Searched first from here on (in an included file, until its end).
                    self.search_paths.insert(0, dir);
                }
                "include" => {
                    let inc = self.process(child, stack)?;
                    check_attrs(&inc, &["filename"])?;
                    let fname = require_attr(&inc, "filename")?;
                    let path = find(&fname.value, &inc.base_dir, &self.search_paths, Path::is_file)
                        .ok_or_else(|| {
                            Diagnostic::at(
                                &fname.span,
                                format!("<include>: file \"{}\" not found", fname.value),
                            )
                            .with_hint(format!(
                                "looked in {}, the including files' folders, the <path> folders, the scene's folder and the current folder",
                                display_dir(&inc.base_dir)
                            ))
                        })?;
                    let canon = canonical(&path);
                    if stack.contains(&canon) {
                        return Err(Diagnostic::at(
                            &fname.span,
                            format!("include cycle: \"{}\" is already being read", fname.value),
                        )
                        .with_hint(format!(
                            "the chain is {}",
                            stack
                                .iter()
                                .chain(std::iter::once(&canon))
                                .map(|p| p.file_name().map_or_else(
                                    || p.display().to_string(),
                                    |f| f.to_string_lossy().into_owned()
                                ))
                                .collect::<Vec<_>>()
                                .join(" → ")
                        )));
                    }
                    if stack.len() > MAX_INCLUDE_DEPTH {
                        return Err(Diagnostic::at(
                            &fname.span,
                            format!("includes nested deeper than {MAX_INCLUDE_DEPTH} levels"),
                        ));
                    }
                    let bytes = crate::files::read_capped(
                        &path,
                        crate::files::MAX_TEXT_BYTES,
                        "included file",
                    )
                    .map_err(|e| Diagnostic::at(&fname.span, format!("<include>: {e}")))?;
                    self.includes += 1;
                    self.included_bytes += bytes.len() as u64;
                    if self.includes > MAX_INCLUDES || self.included_bytes > MAX_INCLUDED_BYTES {
                        return Err(Diagnostic::at(
                            &fname.span,
                            format!(
                                "the scene has expanded {} includes ({}) here, more than spektral reads ({MAX_INCLUDES} includes, {} in all, every inclusion of a file counted)",
                                self.includes,
                                crate::files::human_bytes(self.included_bytes),
                                crate::files::human_bytes(MAX_INCLUDED_BYTES)
                            ),
                        )
                        .with_hint("a file included several times by each of several levels is read exponentially often"));
                    }
                    let text = crate::files::decode_text(
                        bytes,
                        &Arc::new(path.clone()),
                        "included file",
                        crate::files::Encodings::Utf8OrUtf16,
                    )?;
                    // Keep the path as the user would see it (the including folder joined
                    // with the relative name), so diagnostics stay relative.
                    let inc_file = Arc::new(path.clone());
                    let raw_inc = parse_raw(&text, &inc_file)?;
                    if raw_inc.tag != "scene" {
                        return Err(Diagnostic::at(
                            &raw_inc.span,
                            format!(
                                "an included file's root element must be <scene>, found <{}>",
                                raw_inc.tag
                            ),
                        ));
                    }
                    stack.push(canon);
                    let mut raw_inc = raw_inc;
                    upgrade_raw(&mut raw_inc, &mut self.notes);
                    // Mitsuba reads an included file with its folder in front of the file
                    // resolver and restores the resolver after it.
                    let outer = self.search_paths.clone();
                    let inc_dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
                    self.search_paths.insert(0, inc_dir);
                    let inc_root = self.process(raw_inc, stack)?;
                    self.search_paths = outer;
                    stack.pop();
                    check_attrs(&inc_root, &["version"])?;
                    node.children.extend(inc_root.children);
                }
                _ => {
                    let c = self.process(child, stack)?;
                    node.children.push(c);
                }
            }
        }
        Ok(node)
    }
}

fn display_dir(d: &Path) -> String {
    if d.as_os_str().is_empty() {
        "the current folder".into()
    } else {
        d.display().to_string()
    }
}

/// Finds what an `<include>` or `<path>` names: an absolute name as it is, a relative one
/// beside the file it is written in (`base_dir`), then in `search_paths` in order.
fn find(
    name: &str,
    base_dir: &Path,
    search_paths: &[PathBuf],
    exists: fn(&Path) -> bool,
) -> Option<PathBuf> {
    let p = Path::new(name);
    if p.is_absolute() {
        return exists(p).then(|| p.to_path_buf());
    }
    std::iter::once(base_dir)
        .chain(search_paths.iter().map(PathBuf::as_path))
        .map(|d| d.join(p))
        .find(|c| exists(c))
}

/// Finds a file a plugin reads as Mitsuba 3.9.1's file resolver does: an absolute name as
/// it is, a relative one in `search_paths` in order ([`Document::search_paths`]). The file's
/// own folder (`base_dir`) is searched only when `search_paths` is empty.
pub fn resolve_file(name: &str, base_dir: &Path, search_paths: &[PathBuf]) -> Option<PathBuf> {
    let p = Path::new(name);
    if p.is_absolute() {
        return p.is_file().then(|| p.to_path_buf());
    }
    if search_paths.is_empty() {
        let c = base_dir.join(p);
        return c.is_file().then_some(c);
    }
    search_paths.iter().map(|d| d.join(p)).find(|c| c.is_file())
}

/// The hint of a plugin's file not found: where it was looked for, and a file of that name
/// beside the included file that names it, which Mitsuba does not look at.
pub fn looked_in(name: &str, base_dir: &Path, search_paths: &[PathBuf]) -> String {
    let mut hint = String::from(
        "looked in the scene's <path> folders, the scene's folder and the current folder",
    );
    let beside = base_dir.join(name);
    if !Path::new(name).is_absolute() && beside.is_file() {
        let scene_dir = search_paths
            .iter()
            .rev()
            .nth(1)
            .map_or(Path::new(""), PathBuf::as_path);
        hint.push_str(&format!(
            "; {} exists, but Mitsuba looks for a file named in an included file from the scene's folder ({}), not the included file's: name it relative to the scene's folder",
            beside.display(),
            display_dir(scene_dir)
        ));
    }
    hint
}

/// Errors on any attribute of `node` not in `allowed`.
pub fn check_attrs(node: &Node, allowed: &[&str]) -> Result<()> {
    for a in &node.attrs {
        if !allowed.contains(&a.name.as_str()) {
            let expected = if allowed.is_empty() {
                "it takes no attributes".to_string()
            } else {
                format!(
                    "it takes {}",
                    allowed
                        .iter()
                        .map(|s| format!("\"{s}\""))
                        .collect::<Vec<_>>()
                        .join(", ")
                )
            };
            return Err(Diagnostic::at(
                &a.span,
                format!(
                    "unexpected attribute \"{}\" on <{}>; {expected}",
                    a.name, node.tag
                ),
            ));
        }
    }
    Ok(())
}

pub fn require_attr<'a>(node: &'a Node, name: &str) -> Result<&'a Attr> {
    node.attr(name).ok_or_else(|| {
        Diagnostic::at(
            &node.span,
            format!("<{}> needs a \"{name}\" attribute", node.tag),
        )
    })
}
