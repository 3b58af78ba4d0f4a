//! POV-Ray's language as POV-Ray runs it: a token stream in which directives act where they
//! stand (`#declare`, `#local`, `#if`/`#elseif`/`#else`, `#ifdef`, `#switch`/`#case`/`#range`,
//! `#while`, `#for`, `#macro` and macro calls, `#include`, `#default`, `#version`, `#debug`,
//! `#warning`, `#error`, `#undef`), read by a recursive-descent parser with one function per
//! rule of `grammar/pov.ebnf` that evaluates as it reads, as POV-Ray's own parser does.
//!
//! Its output is an `ast::File` whose expressions are already values (numbers, vectors,
//! strings, and names of declared objects, textures, ... which are emitted as `Declare`
//! items under unique names), so that `eval` and the lowering modules see a flat scene.
//!
//! By section: this file holds the interpreter's state, the token stream and the
//! directives; `expr.rs` the expressions and built-in functions; `block.rs` the keyword
//! blocks (textures, pigments, camera, ...); `object.rs` the objects and top-level items.

use super::ast::*;
use super::lex::{Tok, Token, tokenize};
use super::source::Sources;
use crate::diag::{Diagnostic, Result};
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::rc::Rc;
use std::sync::Arc;

mod array;
mod block;
mod budget;
mod colour_fn;
mod expr;
mod function;
mod image_map;
mod object;
mod reserved;
mod scope;
mod shapes;
mod trace;

pub use expr::Val;

/// Is `name` a pigment pattern (`gradient`, `bozo`, `wood`, ...)?
pub fn is_pattern(name: &str) -> bool {
    block::PATTERNS.iter().any(|(n, _)| *n == name)
}

/// How deep macro calls (and nested includes) may go: POV-Ray stops runaway recursion too.
pub const MAX_CALL_DEPTH: usize = 200;
/// How deep expressions and blocks may nest before the parser's stack would be at risk.
pub const MAX_NESTING: u32 = 128;

pub const GRAMMAR_HINT: &str = "see grammar/pov.ebnf for the POV-Ray language spektral reads";

/// A macro: its parameters and where its body starts.
pub struct Macro {
    pub name: String,
    pub toks: Arc<Vec<Token>>,
    pub file: usize,
    pub body_at: usize,
    /// (name, optional)
    pub params: Vec<(String, bool)>,
}

#[derive(Clone, Debug)]
enum Cond {
    If,
    While {
        cond_at: usize,
    },
    For {
        var: String,
        end: f64,
        step: f64,
        body_at: usize,
    },
    Switch,
}

#[derive(PartialEq)]
enum FrameKind {
    File,
    Macro,
    /// A user function's body being evaluated.
    Function,
}

struct Frame {
    toks: Arc<Vec<Token>>,
    at: usize,
    end: usize,
    kind: FrameKind,
    conds: Vec<Cond>,
    /// The file's folder (for `#include` relative to it).
    dir: PathBuf,
}

/// The interpreter: files, token frames, scopes and what has been emitted.
pub struct Interp {
    pub src: Sources,
    /// Tokens of each file read, by canonical path (a file included in a loop is read once).
    files: HashMap<PathBuf, (usize, Arc<Vec<Token>>)>,
    frames: Vec<Frame>,
    /// Tokens read ahead (already expanded), last first.
    back: Vec<Token>,
    /// `scopes[0]` is global; each include file and macro call adds one.
    pub(crate) scopes: Vec<scope::Scope<Val>>,
    pub items: Vec<Item>,
    decl_names: HashMap<String, usize>,
    pub(crate) rng: Vec<u32>,
    lib: Vec<PathBuf>,
    pub warnings: Vec<Diagnostic>,
    steps: u64,
    /// What the parse may still spend (`budget.rs`).
    budget: budget::Budget,
    pub(crate) version: f64,
    nesting: u32,
    /// Inside `matrix < ... >`: a vector may have 12 components.
    pub(crate) long_vector: bool,
    /// In a list of numbers followed by vectors (`prism { 0, 1, 4 <0, 0> … }`): `<` after
    /// a number starts the next vector, as in POV-Ray, instead of comparing.
    pub(crate) no_less: bool,
    /// Where the main file is.
    scene_dir: PathBuf,
    /// Files a scene writes with `#fopen … write` (kept in memory: spektral writes no
    /// file while reading a scene), readable again by `#include` and `#read`.
    written: HashMap<String, String>,
    /// Open `#fopen` handles: (file name, read position in its tokens if reading).
    open_files: HashMap<String, (String, Option<(Arc<Vec<Token>>, usize)>)>,
    memory_files: usize,
    /// `colors.inc` was included (used when it is not found on disk: built in).
    pub colors_inc: bool,
    /// Lowers declared objects for `min_extent`/`max_extent` (made when first asked).
    probe: Option<Box<super::probe::Probe>>,
    /// The renderer's geometry for `trace()` (`trace.rs`), when the loader was given it.
    pub(crate) tracer: Option<Arc<dyn super::trace::ShapeTracer>>,
}

impl Interp {
    pub fn new(lib: Vec<PathBuf>, scene_dir: PathBuf) -> Interp {
        array::start_run();
        Interp {
            src: Sources::default(),
            files: HashMap::new(),
            frames: Vec::new(),
            back: Vec::new(),
            scopes: vec![scope::Scope::default()],
            items: Vec::new(),
            decl_names: HashMap::new(),
            rng: Vec::new(),
            lib,
            warnings: Vec::new(),
            steps: 0,
            budget: budget::Budget::default(),
            version: 3.7,
            nesting: 0,
            long_vector: false,
            no_less: false,
            scene_dir,
            written: HashMap::new(),
            open_files: HashMap::new(),
            memory_files: 0,
            colors_inc: false,
            probe: None,
            tracer: None,
        }
    }

    // ---- diagnostics -----------------------------------------------------------------

    pub fn err(&self, pos: Pos, msg: impl Into<String>) -> Diagnostic {
        self.src.err(pos, msg).with_hint(GRAMMAR_HINT)
    }

    pub fn warn(&mut self, pos: Pos, msg: impl Into<String>) {
        let d = self.src.err(pos, msg);
        if !self.warnings.iter().any(|w| w.message == d.message) {
            self.warnings.push(d);
        }
    }

    /// The position of the next token (or the end of the input).
    pub fn here(&mut self) -> Result<Pos> {
        Ok(match self.peek()? {
            Some(t) => t.pos,
            None => self.end_pos(),
        })
    }

    fn end_pos(&self) -> Pos {
        self.src
            .files
            .first()
            .map_or(Pos(0), |f| Pos(f.base + f.text.len()))
    }

    pub(crate) fn enter(&mut self, pos: Pos) -> Result<()> {
        self.nesting += 1;
        if self.nesting > MAX_NESTING {
            self.nesting = 0;
            return Err(self.err(
                pos,
                format!("expressions or objects nest more than {MAX_NESTING} deep"),
            ));
        }
        Ok(())
    }

    pub(crate) fn leave(&mut self) {
        self.nesting = self.nesting.saturating_sub(1);
    }

    // ---- files -----------------------------------------------------------------------

    /// Reads and tokenizes a file (once), returning its index and tokens.
    fn load(&mut self, path: &Path, text: Option<&str>) -> Result<(usize, Arc<Vec<Token>>)> {
        let canon = path.canonicalize().unwrap_or_else(|_| path.to_path_buf());
        if let Some(f) = self.files.get(&canon) {
            return Ok(f.clone());
        }
        let owned;
        let text = match text {
            Some(t) => t,
            None => {
                // Capped and remembered as an input (no output may replace it). Bytes that
                // are not UTF-8 are read leniently: POV-Ray's own include files carry
                // Latin-1 comments (makegrass.inc), which POV-Ray reads as bytes.
                let bytes =
                    crate::files::read_capped(path, crate::files::MAX_TEXT_BYTES, "include file")
                        .map_err(Diagnostic::new)?;
                owned = String::from_utf8(bytes)
                    .unwrap_or_else(|e| String::from_utf8_lossy(e.as_bytes()).into_owned());
                &owned
            }
        };
        let k = self.src.add(path.to_path_buf(), text);
        let base = self.src.files[k].base;
        let src = &self.src;
        let toks = tokenize(text, base, &|p, m| src.err(p, m).with_hint(GRAMMAR_HINT))?;
        let toks = Arc::new(toks);
        self.files.insert(canon, (k, toks.clone()));
        Ok((k, toks))
    }

    /// Runs a whole scene file.
    pub fn run_main(&mut self, path: &Path, text: &str) -> Result<()> {
        let (_, toks) = self.load(path, Some(text))?;
        let dir = path.parent().unwrap_or(Path::new("")).to_path_buf();
        self.frames.push(Frame {
            end: toks.len(),
            toks,
            at: 0,
            kind: FrameKind::File,
            conds: Vec::new(),
            dir,
        });
        let base = self.frames.len();
        while let Some(t) = self.peek()? {
            let _ = t;
            self.item()?;
            if self.frames.len() < base && self.back.is_empty() {
                break;
            }
        }
        Ok(())
    }

    /// Finds an include file as POV-Ray does: beside the including file, the scene's folder,
    /// then the library paths.
    fn find_include(&self, name: &str) -> Option<PathBuf> {
        let p = Path::new(name);
        if p.is_absolute() {
            return p.is_file().then(|| p.to_path_buf());
        }
        let here = self
            .frames
            .iter()
            .rev()
            .find(|f| f.kind == FrameKind::File)
            .map(|f| f.dir.clone());
        let mut dirs: Vec<PathBuf> = here.into_iter().collect();
        dirs.push(self.scene_dir.clone());
        dirs.extend(self.lib.iter().cloned());
        dirs.into_iter().map(|d| d.join(name)).find(|c| c.is_file())
    }

    /// A file of the scene's folder or library, for image maps, fonts, height fields.
    pub fn find_file(&self, name: &str) -> Option<PathBuf> {
        self.find_include(name)
    }

    fn include(&mut self, pos: Pos) -> Result<()> {
        let name = self.string_expr()?;
        if let Some(text) = self.written.get(&name).cloned() {
            // A file the scene wrote itself (strings.inc's Parse_String does so).
            self.memory_files += 1;
            let label = PathBuf::from(format!(
                "{name} (written by the scene, #{})",
                self.memory_files
            ));
            let k = self.src.add(label, &text);
            let base = self.src.files[k].base;
            let src = &self.src;
            let toks = Arc::new(tokenize(&text, base, &|p, m| {
                src.err(p, m).with_hint(GRAMMAR_HINT)
            })?);
            if self
                .frames
                .iter()
                .filter(|f| f.kind == FrameKind::File)
                .count()
                > 32
            {
                return Err(self.err(pos, "#include nests deeper than 32 files"));
            }
            self.frames.push(Frame {
                end: toks.len(),
                toks,
                at: 0,
                kind: FrameKind::File,
                conds: Vec::new(),
                dir: self.scene_dir.clone(),
            });
            self.scopes.push(scope::Scope::default());
            return Ok(());
        }
        let Some(path) = self.find_include(&name) else {
            if name.eq_ignore_ascii_case("colors.inc") {
                // POV-Ray is not installed: its colour names are built in.
                self.colors_inc_builtin();
                return Ok(());
            }
            let mut looked: Vec<String> = vec![self.scene_dir.display().to_string()];
            looked.extend(self.lib.iter().map(|p| p.display().to_string()));
            return Err(self
                .err(pos, format!("include file \"{name}\" not found"))
                .with_hint(format!(
                    "looked beside the scene and in the library paths: {}; give POV-Ray's include folder with +L<dir> (or install POV-Ray, whose povray.ini names it)",
                    looked.join(", ")
                )));
        };
        let depth = self
            .frames
            .iter()
            .filter(|f| f.kind == FrameKind::File)
            .count();
        if depth > 32 {
            return Err(self.err(pos, "#include nests deeper than 32 files"));
        }
        let canon = path.canonicalize().unwrap_or_else(|_| path.clone());
        let open: Vec<PathBuf> = self
            .frames
            .iter()
            .filter(|f| f.kind == FrameKind::File)
            .map(|f| {
                let k = self.file_index_of(&f.toks);
                self.src.files[k].path.canonicalize().unwrap_or_default()
            })
            .collect();
        if let Some(k) = open.iter().position(|p| *p == canon) {
            let chain: Vec<String> = open[k..]
                .iter()
                .chain(std::iter::once(&canon))
                .map(|p| {
                    p.file_name()
                        .map_or(String::new(), |f| f.to_string_lossy().into_owned())
                })
                .collect();
            return Err(self
                .err(pos, format!("include cycle: {}", chain.join(" → ")))
                .with_hint("a file cannot include itself, directly or through others"));
        }
        let (_, toks) = self.load(&path, None).map_err(|e| {
            if e.span.is_some() {
                e
            } else {
                self.err(
                    pos,
                    format!("cannot read include file \"{name}\": {}", e.message),
                )
            }
        })?;
        self.frames.push(Frame {
            end: toks.len(),
            toks,
            at: 0,
            kind: FrameKind::File,
            conds: Vec::new(),
            dir: path.parent().unwrap_or(Path::new("")).to_path_buf(),
        });
        self.scopes.push(scope::Scope::default());
        Ok(())
    }

    /// Declares colors.inc's names from the built-in table.
    pub fn colors_inc_builtin(&mut self) {
        self.colors_inc = true;
        for n in super::colors::names() {
            if let Some(c) = super::colors::lookup(n) {
                self.scopes[0]
                    .entry(n.to_string())
                    .or_insert(Val::V(c.to_vec()));
            }
        }
    }

    fn file_index_of(&self, toks: &Arc<Vec<Token>>) -> usize {
        self.files
            .values()
            .find(|(_, t)| Arc::ptr_eq(t, toks))
            .map_or(0, |(k, _)| *k)
    }

    // ---- the token stream -----------------------------------------------------------

    /// The next token of the current frame, without running directives.
    fn raw(&mut self) -> Result<Option<Token>> {
        loop {
            let Some(f) = self.frames.last_mut() else {
                return Ok(None);
            };
            if f.at < f.end {
                let t = f.toks[f.at].clone();
                f.at += 1;
                self.steps += 1;
                if self.steps % budget::CHECK_EVERY == 0 {
                    if let Some(why) = self.budget.exceeded(self.steps, self.items.len()) {
                        return Err(self.err(t.pos, why));
                    }
                }
                return Ok(Some(t));
            }
            match f.kind {
                FrameKind::File => {
                    if let Some(c) = f.conds.last() {
                        let what = match c {
                            Cond::If => "#if",
                            Cond::While { .. } => "#while",
                            Cond::For { .. } => "#for",
                            Cond::Switch => "#switch",
                        };
                        let p = f.toks.last().map_or(Pos(0), |t| t.pos);
                        return Err(self.err(
                            p,
                            format!("this file ends inside a {what} (a missing #end)"),
                        ));
                    }
                    let main = self.frames.len() == 1;
                    self.frames.pop();
                    if !main {
                        self.scopes.pop();
                    }
                    if main {
                        return Ok(None);
                    }
                }
                FrameKind::Macro => {
                    let p = f.toks.last().map_or(Pos(0), |t| t.pos);
                    return Err(self.err(p, "this macro's body is never closed by #end"));
                }
                FrameKind::Function => return Ok(None),
            }
        }
    }

    /// The next token with directives run and macros expanded.
    pub fn next(&mut self) -> Result<Option<Token>> {
        if let Some(t) = self.back.pop() {
            return Ok(Some(t));
        }
        loop {
            // A directive may have read a token ahead (the end of a `#declare`'s value).
            if let Some(t) = self.back.pop() {
                return Ok(Some(t));
            }
            let Some(t) = self.raw()? else {
                return Ok(None);
            };
            match &t.tok {
                Tok::Directive(d) => {
                    let d = d.clone();
                    self.directive(&d, t.pos)?;
                }
                Tok::Word(w) => {
                    if let Some(Val::Macro(m)) = self.lookup(w) {
                        let m = m.clone();
                        self.call_macro(&m, t.pos)?;
                    } else {
                        return Ok(Some(t));
                    }
                }
                _ => return Ok(Some(t)),
            }
        }
    }

    pub fn peek(&mut self) -> Result<Option<Token>> {
        if let Some(t) = self.back.last() {
            return Ok(Some(t.clone()));
        }
        let t = self.next()?;
        if let Some(t) = &t {
            self.back.push(t.clone());
        }
        Ok(t)
    }

    pub fn unread(&mut self, t: Token) {
        self.back.push(t);
    }

    pub fn peek_word(&mut self) -> Result<Option<String>> {
        Ok(match self.peek()? {
            Some(Token {
                tok: Tok::Word(w), ..
            }) => Some(w),
            _ => None,
        })
    }

    pub fn peek_sym(&mut self, c: char) -> Result<bool> {
        Ok(matches!(self.peek()?, Some(Token { tok: Tok::Sym(s), .. }) if s == c))
    }

    /// Consumes `c` if it is next.
    pub fn eat_sym(&mut self, c: char) -> Result<bool> {
        if self.peek_sym(c)? {
            self.next()?;
            Ok(true)
        } else {
            Ok(false)
        }
    }

    pub fn expect_sym(&mut self, c: char, context: &str) -> Result<Pos> {
        match self.next()? {
            Some(Token {
                tok: Tok::Sym(s),
                pos,
            }) if s == c => Ok(pos),
            Some(t) => {
                let p = t.pos;
                let f = describe(&t.tok);
                Err(self.err(p, format!("expected `{c}` {context}, found {f}")))
            }
            None => {
                let p = self.end_pos();
                Err(self.err(
                    p,
                    format!("expected `{c}` {context}, found the end of the file"),
                ))
            }
        }
    }

    /// The next token, which must exist.
    pub fn need(&mut self, context: &str) -> Result<Token> {
        match self.next()? {
            Some(t) => Ok(t),
            None => {
                let p = self.end_pos();
                Err(self.err(p, format!("unexpected end of the file {context}")))
            }
        }
    }

    // ---- scopes ----------------------------------------------------------------------

    pub fn lookup(&self, name: &str) -> Option<&Val> {
        self.scopes.iter().rev().find_map(|s| s.get(name))
    }

    fn lookup_mut(&mut self, name: &str) -> Option<&mut Val> {
        self.scopes.iter_mut().rev().find_map(|s| s.get_mut(name))
    }

    pub fn is_declared(&self, name: &str) -> bool {
        self.lookup(name).is_some()
    }

    fn set(&mut self, name: &str, v: Val, local: bool) {
        if local {
            self.scopes.last_mut().unwrap().insert(name.to_string(), v);
        } else {
            self.scopes[0].insert(name.to_string(), v);
        }
    }

    /// A unique name for a declared value emitted to the scene (`Name`, then `Name#2`, ...).
    pub fn emit_name(&mut self, name: &str) -> String {
        let n = self.decl_names.entry(name.to_string()).or_insert(0);
        *n += 1;
        if *n == 1 {
            name.to_string()
        } else {
            format!("{name}#{n}")
        }
    }

    // ---- directives ------------------------------------------------------------------

    fn raw_word(&mut self, what: &str, pos: Pos) -> Result<(String, Pos)> {
        match self.raw()? {
            Some(Token {
                tok: Tok::Word(w),
                pos,
            }) => Ok((w, pos)),
            Some(t) => {
                let f = describe(&t.tok);
                Err(self.err(t.pos, format!("expected {what}, found {f}")))
            }
            None => Err(self.err(pos, format!("expected {what}, found the end of the file"))),
        }
    }

    fn frame(&mut self) -> &mut Frame {
        self.frames.last_mut().unwrap()
    }

    /// `( float )` of #if, #while, #case: true when non-zero.
    fn condition(&mut self, what: &str) -> Result<bool> {
        self.expect_sym(
            '(',
            &format!("after {what} (the condition is written in parentheses)"),
        )?;
        let p = self.here()?;
        // A directive inside a list of points (`prism { … #while (J<24) … }`): `<` compares.
        let no_less = std::mem::replace(&mut self.no_less, false);
        let v = self.float_expr();
        self.no_less = no_less;
        let v = v?;
        self.expect_sym(')', &format!("to close the condition of {what}"))?;
        if !v.is_finite() {
            return Err(self.err(p, format!("the condition of {what} is not a finite number")));
        }
        Ok(v.abs() > 1e-10)
    }

    /// The next token if it is a symbol that continues an expression (an operator, `.`, `[`,
    /// `;`), looked at without running a directive that follows: `#declare A = 1` then
    /// `#declare B = A` must assign A before B is read. The end of a macro's body is crossed
    /// (`M() + 1` continues after the call).
    pub fn peek_cont(&mut self) -> Result<Option<Tok>> {
        loop {
            if let Some(t) = self.back.last() {
                return Ok(Some(t.tok.clone()));
            }
            let Some(f) = self.frames.last() else {
                return Ok(None);
            };
            if f.at >= f.end {
                // An expression does not continue past the end of its file.
                return Ok(None);
            }
            match &f.toks[f.at].tok {
                Tok::Directive(d)
                    if d == "end" && f.kind == FrameKind::Macro && f.conds.is_empty() =>
                {
                    self.frames.pop();
                    self.scopes.pop();
                }
                Tok::Directive(_) => return Ok(None),
                // A word is returned as written (a macro's name is not expanded here).
                t => return Ok(Some(t.clone())),
            }
        }
    }

    pub fn cont_is(&mut self, c: char) -> Result<bool> {
        Ok(matches!(self.peek_cont()?, Some(Tok::Sym(s)) if s == c))
    }

    fn directive(&mut self, d: &str, pos: Pos) -> Result<()> {
        match d {
            "declare" | "local" => self.declare(d == "local", pos),
            "include" => self.include(pos),
            "version" => {
                self.version = self.float_expr()?;
                if self.cont_is(';')? {
                    self.next()?;
                }
                Ok(())
            }
            "if" => {
                let c = self.condition("#if")?;
                self.frame().conds.push(Cond::If);
                if !c {
                    self.skip_to_else(pos)?;
                }
                Ok(())
            }
            "ifdef" | "ifndef" => {
                self.expect_sym('(', &format!("after #{d}"))?;
                let (name, _) = self.raw_word("an identifier", pos)?;
                let mut defined = self.is_declared(&name);
                if self.peek_sym('[')? {
                    // #ifdef (A[i]): is that element set?
                    let idx = self.array_indices()?;
                    defined = match self.lookup(&name) {
                        Some(Val::Arr(a)) => a.get(&idx).is_some_and(|v| v.is_some()),
                        _ => false,
                    };
                }
                self.expect_sym(')', &format!("after the name in #{d}"))?;
                self.frame().conds.push(Cond::If);
                if defined != (d == "ifdef") {
                    self.skip_to_else(pos)?;
                }
                Ok(())
            }
            "elseif" | "else" => {
                // Reached at the end of a branch that ran: skip to the #end.
                match self.frame().conds.last() {
                    Some(Cond::If) => {
                        self.frame().conds.pop();
                        self.skip_to_end(pos, 1)
                    }
                    // In a #switch, #else after a case that ran falls through, as #case does.
                    Some(Cond::Switch) if d == "else" => Ok(()),
                    _ => Err(self.err(pos, format!("#{d} without #if"))),
                }
            }
            "while" => {
                let cond_at = self.frame().at;
                let c = self.condition("#while")?;
                if c {
                    self.frame().conds.push(Cond::While { cond_at });
                    Ok(())
                } else {
                    self.skip_to_end(pos, 1)
                }
            }
            "for" => {
                self.expect_sym('(', "after #for")?;
                let (var, _) = self.raw_word("the loop variable", pos)?;
                self.expect_sym(',', "after the #for variable")?;
                let start = self.float_expr()?;
                self.expect_sym(',', "after the #for start")?;
                let end = self.float_expr()?;
                let step = if self.eat_sym(',')? {
                    self.float_expr()?
                } else {
                    1.0
                };
                self.expect_sym(')', "to close #for")?;
                if step == 0.0 || !step.is_finite() {
                    return Err(self.err(pos, "#for with a step of 0 never ends"));
                }
                let local = self.scopes.len() > 1;
                self.set(&var, Val::F(start), local);
                let within = if step > 0.0 {
                    start <= end
                } else {
                    start >= end
                };
                if within {
                    let body_at = self.frame().at;
                    self.frame().conds.push(Cond::For {
                        var,
                        end,
                        step,
                        body_at,
                    });
                    Ok(())
                } else {
                    self.skip_to_end(pos, 1)
                }
            }
            "switch" => {
                self.expect_sym('(', "after #switch")?;
                let v = self.float_expr()?;
                self.expect_sym(')', "to close #switch")?;
                self.frame().conds.push(Cond::Switch);
                self.switch_scan(v, pos)
            }
            "case" | "range" => match self.frame().conds.last() {
                // A case reached while running the previous one: fall through.
                Some(Cond::Switch) => {
                    self.expect_sym('(', &format!("after #{d}"))?;
                    self.float_expr()?;
                    if d == "range" {
                        self.expect_sym(',', "in #range")?;
                        self.float_expr()?;
                    }
                    self.expect_sym(')', &format!("to close #{d}"))?;
                    Ok(())
                }
                _ => Err(self.err(pos, format!("#{d} outside #switch"))),
            },
            "break" => {
                let conds = &self.frame().conds;
                let Some(k) = conds.iter().rposition(|c| !matches!(c, Cond::If)) else {
                    return Err(self.err(pos, "#break outside #switch, #while or #for"));
                };
                let n = conds.len() - k;
                self.frame().conds.truncate(k);
                self.skip_to_end(pos, n)
            }
            "end" => self.end(pos),
            "macro" => self.define_macro(pos),
            "default" => self.default_block(pos),
            "debug" | "warning" | "error" => {
                let s = self.string_expr()?;
                match d {
                    "warning" => {
                        self.warn(pos, format!("#warning: {}", s.trim_end()));
                        Ok(())
                    }
                    "error" => Err(self.err(pos, format!("#error: {}", s.trim_end()))),
                    _ => Ok(()),
                }
            }
            "undef" => {
                let (name, _) = self.raw_word("an identifier", pos)?;
                for s in self.scopes.iter_mut().rev() {
                    if s.remove(&name).is_some() {
                        break;
                    }
                }
                Ok(())
            }
            "fopen" => self.fopen(pos),
            "fclose" => {
                let (h, _) = self.raw_word("a file handle", pos)?;
                self.open_files.remove(&h);
                for s in self.scopes.iter_mut() {
                    s.remove(&h);
                }
                Ok(())
            }
            "write" => self.write_file(pos),
            "read" => self.read_file(pos),
            _ => Err(self.err(pos, format!("unknown directive `#{d}`"))),
        }
    }

    fn end(&mut self, pos: Pos) -> Result<()> {
        let Some(c) = self.frame().conds.pop() else {
            if self.frame().kind == FrameKind::Macro {
                self.frames.pop();
                self.scopes.pop();
                return Ok(());
            }
            return Err(self.err(pos, "#end without #if, #while, #for, #switch or #macro"));
        };
        match c {
            Cond::If | Cond::Switch => Ok(()),
            Cond::While { cond_at } => {
                self.back.clear();
                self.frame().at = cond_at;
                if self.condition("#while")? {
                    self.frame().conds.push(Cond::While { cond_at });
                    Ok(())
                } else {
                    self.skip_to_end(pos, 1)
                }
            }
            Cond::For {
                var,
                end,
                step,
                body_at,
            } => {
                let v = match self.lookup(&var) {
                    Some(Val::F(f)) => *f + step,
                    _ => {
                        return Err(self.err(
                            pos,
                            format!("the #for variable `{var}` is no longer a float"),
                        ));
                    }
                };
                let within = if step > 0.0 { v <= end } else { v >= end };
                if within {
                    match self.lookup_mut(&var) {
                        Some(slot) => *slot = Val::F(v),
                        None => unreachable!(),
                    }
                    self.frame().at = body_at;
                    self.frame().conds.push(Cond::For {
                        var,
                        end,
                        step,
                        body_at,
                    });
                } else if let Some(slot) = self.lookup_mut(&var) {
                    *slot = Val::F(v);
                }
                Ok(())
            }
        }
    }

    /// Skips raw tokens of the current frame until `n` open blocks are closed by `#end`.
    fn skip_to_end(&mut self, pos: Pos, n: usize) -> Result<()> {
        self.back.clear();
        let mut depth = n;
        loop {
            let Some(t) = self.raw_in_frame() else {
                return Err(self.err(pos, "this block is never closed by #end"));
            };
            if let Tok::Directive(d) = &t.tok {
                match d.as_str() {
                    d if opens_block(d) => depth += 1,
                    "end" => {
                        depth -= 1;
                        if depth == 0 {
                            return Ok(());
                        }
                    }
                    _ => {}
                }
            }
        }
    }

    /// A raw token of the current frame only (skipping never leaves its frame).
    fn raw_in_frame(&mut self) -> Option<Token> {
        let f = self.frames.last_mut()?;
        if f.at < f.end {
            f.at += 1;
            self.steps += 1;
            Some(f.toks[f.at - 1].clone())
        } else {
            None
        }
    }

    /// The next directive at the current block's own level (nested blocks are skipped
    /// whole), or None at the block's #end, whose condition is then popped. `unclosed` is
    /// the error when the frame ends first.
    fn next_branch(&mut self, pos: Pos, unclosed: &str) -> Result<Option<String>> {
        let mut depth = 0usize;
        loop {
            if self.steps % budget::CHECK_EVERY == 0 {
                if let Some(why) = self.budget.exceeded(self.steps, self.items.len()) {
                    return Err(self.err(pos, why));
                }
            }
            let Some(t) = self.raw_in_frame() else {
                return Err(self.err(pos, unclosed.to_string()));
            };
            let Tok::Directive(d) = t.tok else { continue };
            match d.as_str() {
                d if opens_block(d) => depth += 1,
                "end" if depth > 0 => depth -= 1,
                "end" => {
                    self.frame().conds.pop();
                    return Ok(None);
                }
                _ if depth == 0 => return Ok(Some(d)),
                _ => {}
            }
        }
    }

    /// After a false #if / #elseif: skips to the branch that runs (#else, a true #elseif) or
    /// to the #end.
    fn skip_to_else(&mut self, pos: Pos) -> Result<()> {
        self.back.clear();
        loop {
            match self
                .next_branch(pos, "this #if is never closed by #end")?
                .as_deref()
            {
                None | Some("else") => return Ok(()),
                Some("elseif") => {
                    if self.condition("#elseif")? {
                        return Ok(());
                    }
                }
                _ => {}
            }
        }
    }

    /// In a #switch on `v`: skips to the first #case / #range that holds, or #else, or #end.
    fn switch_scan(&mut self, v: f64, pos: Pos) -> Result<()> {
        self.back.clear();
        loop {
            match self
                .next_branch(pos, "this #switch is never closed by #end")?
                .as_deref()
            {
                None | Some("else") => return Ok(()),
                Some("case") => {
                    self.expect_sym('(', "after #case")?;
                    let c = self.float_expr()?;
                    self.expect_sym(')', "to close #case")?;
                    if (c - v).abs() < 1e-10 {
                        return Ok(());
                    }
                }
                Some("range") => {
                    self.expect_sym('(', "after #range")?;
                    let a = self.float_expr()?;
                    self.expect_sym(',', "in #range")?;
                    let b = self.float_expr()?;
                    self.expect_sym(')', "to close #range")?;
                    if a <= v && v <= b {
                        return Ok(());
                    }
                }
                _ => {}
            }
        }
    }

    fn define_macro(&mut self, pos: Pos) -> Result<()> {
        let (name, _) = self.raw_word("the macro's name", pos)?;
        self.expect_sym('(', "after the macro's name")?;
        let mut params = Vec::new();
        loop {
            match self.raw()? {
                Some(Token {
                    tok: Tok::Sym(')'), ..
                }) => break,
                Some(Token {
                    tok: Tok::Sym(','), ..
                }) => {}
                Some(Token {
                    tok: Tok::Word(w),
                    pos: wp,
                }) => {
                    if w == "optional" {
                        let (p, _) = self.raw_word("a parameter name", wp)?;
                        params.push((p, true));
                    } else {
                        params.push((w, false));
                    }
                }
                Some(t) => {
                    let f = describe(&t.tok);
                    return Err(self.err(t.pos, format!("expected a parameter name, found {f}")));
                }
                None => return Err(self.err(pos, "this macro's parameters are never closed")),
            }
        }
        let f = self.frames.last().unwrap();
        let toks = f.toks.clone();
        let body_at = f.at;
        let file = self.file_index_of(&toks);
        self.skip_to_end(pos, 1)?;
        let m = Macro {
            name: name.clone(),
            toks,
            file,
            body_at,
            params,
        };
        self.scopes[0].insert(name, Val::Macro(Rc::new(m)));
        Ok(())
    }

    fn call_macro(&mut self, m: &Rc<Macro>, pos: Pos) -> Result<()> {
        let depth = self
            .frames
            .iter()
            .filter(|f| f.kind == FrameKind::Macro)
            .count();
        if depth >= MAX_CALL_DEPTH {
            return Err(self
                .err(
                    pos,
                    format!(
                        "macro `{}` calls nest more than {MAX_CALL_DEPTH} deep",
                        m.name
                    ),
                )
                .with_hint("a recursive macro needs a condition that ends the recursion"));
        }
        self.expect_sym('(', &format!("after the macro name `{}`", m.name))?;
        let mut scope = scope::Scope::default();
        let mut k = 0;
        loop {
            if self.eat_sym(')')? {
                break;
            }
            if k > 0 {
                self.expect_sym(',', &format!("between the arguments of `{}`", m.name))?;
            }
            if self.peek_sym(',')? || self.peek_sym(')')? {
                // An empty optional argument.
                k += 1;
                continue;
            }
            let ap = self.here()?;
            // An argument is anything #declare takes (a pigment block too).
            let pname = m.params.get(k).map_or("arg".to_string(), |p| p.0.clone());
            let v = self.decl_value(&pname)?;
            if k >= m.params.len() {
                return Err(self.err(
                    ap,
                    format!(
                        "macro `{}` takes {} arguments, found more",
                        m.name,
                        m.params.len()
                    ),
                ));
            }
            scope.insert(m.params[k].0.clone(), v);
            k += 1;
        }
        for (p, optional) in &m.params[k.min(m.params.len())..] {
            if !optional {
                return Err(self.err(
                    pos,
                    format!(
                        "macro `{}` takes {} arguments, found {k} (`{p}` is missing)",
                        m.name,
                        m.params.len()
                    ),
                ));
            }
        }
        let dir = self.src.files[m.file]
            .path
            .parent()
            .unwrap_or(Path::new(""))
            .to_path_buf();
        self.scopes.push(scope);
        self.frames.push(Frame {
            end: m.toks.len(),
            toks: m.toks.clone(),
            at: m.body_at,
            kind: FrameKind::Macro,
            conds: Vec::new(),
            dir,
        });
        let _ = &self.frames.last().unwrap().dir;
        Ok(())
    }

    /// Evaluates a user function's body (tokens) with its parameters bound.
    pub(crate) fn call_function(
        &mut self,
        body: &Arc<Vec<Token>>,
        params: &[String],
        args: &[f64],
        pos: Pos,
    ) -> Result<f64> {
        let depth = self
            .frames
            .iter()
            .filter(|f| f.kind == FrameKind::Function)
            .count();
        if depth >= MAX_CALL_DEPTH {
            return Err(self.err(
                pos,
                format!("function calls nest more than {MAX_CALL_DEPTH} deep"),
            ));
        }
        let mut scope = scope::Scope::default();
        for (k, p) in params.iter().enumerate() {
            scope.insert(p.clone(), Val::F(args.get(k).copied().unwrap_or(0.0)));
        }
        let saved_back = std::mem::take(&mut self.back);
        self.scopes.push(scope);
        self.frames.push(Frame {
            end: body.len(),
            toks: body.clone(),
            at: 0,
            kind: FrameKind::Function,
            conds: Vec::new(),
            dir: PathBuf::new(),
        });
        let n = self.frames.len();
        let r = self.float_expr();
        // The whole body must be one expression.
        let rest = if r.is_ok() { self.peek() } else { Ok(None) };
        while self.frames.len() >= n {
            self.frames.pop();
        }
        self.scopes.pop();
        self.back = saved_back;
        let v = r?;
        if let Some(t) = rest? {
            return Err(self.err(
                t.pos,
                format!("unexpected {} in a function body", describe(&t.tok)),
            ));
        }
        Ok(v)
    }

    /// `#fopen Handle "name" read | write | append`
    fn fopen(&mut self, pos: Pos) -> Result<()> {
        let (h, _) = self.raw_word("a file handle", pos)?;
        let name = self.string_expr()?;
        let (mode, mp) = self.raw_word("read, write or append", pos)?;
        match mode.as_str() {
            "write" => {
                self.written.insert(name.clone(), String::new());
                self.open_files.insert(h.clone(), (name.clone(), None));
            }
            "append" => {
                self.written.entry(name.clone()).or_default();
                self.open_files.insert(h.clone(), (name.clone(), None));
            }
            "read" => {
                let text = match self.written.get(&name) {
                    Some(t) => t.clone(),
                    None => {
                        let Some(path) = self.find_file(&name) else {
                            return Err(self.err(pos, format!("#fopen: file \"{name}\" not found")));
                        };
                        crate::files::read_string(&path).map_err(|e| {
                            self.err(pos, format!("#fopen: cannot read \"{name}\": {e}"))
                        })?
                    }
                };
                let k = self.src.add(PathBuf::from(&name), &text);
                let base = self.src.files[k].base;
                let src = &self.src;
                let toks = Arc::new(tokenize(&text, base, &|p, m| src.err(p, m))?);
                let at_end = toks.is_empty();
                self.open_files
                    .insert(h.clone(), (name.clone(), Some((toks, 0))));
                if at_end {
                    return Ok(());
                }
            }
            _ => {
                return Err(self.err(
                    mp,
                    format!("expected read, write or append after the file name, found `{mode}`"),
                ));
            }
        }
        self.scopes[0].insert(h, Val::S(name));
        Ok(())
    }

    /// `#write (Handle, value, ...)`: into the scene's in-memory file.
    fn write_file(&mut self, pos: Pos) -> Result<()> {
        self.expect_sym('(', "after #write")?;
        let (h, hp) = self.raw_word("a file handle", pos)?;
        let Some((name, None)) = self.open_files.get(&h).cloned() else {
            return Err(self.err(hp, format!("`{h}` is not a file opened for writing")));
        };
        let mut out = String::new();
        loop {
            let comma = self.eat_sym(',')?;
            if !comma && !self.starts_expr()? {
                break;
            }
            let p = self.here()?;
            match self.value()? {
                Val::S(s) => out += &s,
                Val::F(f) => out += &format!("{f}"),
                Val::V(v) => {
                    let parts: Vec<String> = v.iter().map(|f| format!("{f}")).collect();
                    out += &format!("<{}>", parts.join(","));
                }
                o => {
                    return Err(self.err(
                        p,
                        format!(
                            "#write writes strings, floats and vectors, found a {}",
                            o.kind()
                        ),
                    ));
                }
            }
        }
        self.expect_sym(')', "to close #write")?;
        if let Some(t) = self.written.get_mut(&name) {
            if t.len() + out.len() > 64 << 20 {
                return Err(self.err(pos, "the scene writes more than 64 MiB to a file"));
            }
            t.push_str(&out);
        }
        Ok(())
    }

    /// `#read (Handle, Var, ...)`: values separated by commas, as #write writes them.
    fn read_file(&mut self, pos: Pos) -> Result<()> {
        self.expect_sym('(', "after #read")?;
        let (h, hp) = self.raw_word("a file handle", pos)?;
        let Some((_, Some((toks, mut at)))) = self.open_files.get(&h).cloned() else {
            return Err(self.err(hp, format!("`{h}` is not a file opened for reading")));
        };
        while self.eat_sym(',')? {
            let (var, vp) = self.raw_word("a variable name", pos)?;
            let tok = |k: usize| toks.get(k).map(|t| t.tok.clone());
            let mut sign = 1.0;
            if tok(at) == Some(Tok::Sym('-')) {
                sign = -1.0;
                at += 1;
            }
            let v = match tok(at) {
                Some(Tok::Num(f)) => {
                    at += 1;
                    Val::F(sign * f)
                }
                Some(Tok::Str(s)) => {
                    at += 1;
                    Val::S(s)
                }
                Some(Tok::Sym('<')) => {
                    at += 1;
                    let mut comps = Vec::new();
                    loop {
                        let mut sg = 1.0;
                        if tok(at) == Some(Tok::Sym('-')) {
                            sg = -1.0;
                            at += 1;
                        }
                        match tok(at) {
                            Some(Tok::Num(f)) => comps.push(sg * f),
                            _ => return Err(self.err(vp, "#read: a malformed vector in the file")),
                        }
                        at += 1;
                        match tok(at) {
                            Some(Tok::Sym(',')) => at += 1,
                            Some(Tok::Sym('>')) => {
                                at += 1;
                                break;
                            }
                            _ => return Err(self.err(vp, "#read: a malformed vector in the file")),
                        }
                    }
                    Val::V(comps)
                }
                None => break,
                Some(t) => {
                    return Err(self.err(
                        vp,
                        format!(
                            "#read: expected a number, vector or string in the file, found {}",
                            describe(&t)
                        ),
                    ));
                }
            };
            if tok(at) == Some(Tok::Sym(',')) {
                at += 1;
            }
            self.set(&var, v, false);
        }
        self.expect_sym(')', "to close #read")?;
        if at >= toks.len() {
            // At the end of the file the handle is undefined, as in POV-Ray.
            self.open_files.remove(&h);
            for s in self.scopes.iter_mut() {
                s.remove(&h);
            }
        } else if let Some(f) = self.open_files.get_mut(&h) {
            f.1 = Some((toks, at));
        }
        Ok(())
    }

    /// `#declare Name [ [i]... ] = value [;]`
    fn declare(&mut self, local: bool, pos: Pos) -> Result<()> {
        let (mut name, mut npos) = self.raw_word("an identifier after #declare", pos)?;
        if name == "deprecated" {
            // `#declare deprecated [once] "message" Name = ...` (POV-Ray 3.7).
            let mut t = self.raw()?;
            if matches!(&t, Some(Token { tok: Tok::Word(w), .. }) if w == "once") {
                t = self.raw()?;
            }
            if !matches!(
                t,
                Some(Token {
                    tok: Tok::Str(_),
                    ..
                })
            ) {
                return Err(self.err(
                    npos,
                    "expected the deprecation message (a string) after `deprecated`",
                ));
            }
            (name, npos) = self.raw_word("an identifier after the deprecation message", pos)?;
        }
        if super::grammar::block::is_reserved(&name) {
            return Err(self
                .err(
                    npos,
                    format!("`{name}` is a POV-Ray keyword and cannot be declared"),
                )
                .with_hint("choose another name (POV-Ray's style: names with a capital letter)"));
        }
        let idx = if self.peek_sym('[')? {
            Some(self.array_indices()?)
        } else {
            None
        };
        self.expect_sym('=', &format!("after #declare {name}"))?;
        // The scope the name belongs to: a macro called for the value may still be running
        // when the value is complete (`Q;` before its `#else … #end`).
        let depth = self.scopes.len();
        let v = self.decl_value(&name)?;
        if self.cont_is(';')? {
            self.next()?;
        }
        match idx {
            None => {
                // #declare of a name a macro holds as a parameter or #local changes that one.
                if !local {
                    if let Some(slot) = self.scopes[1..]
                        .iter_mut()
                        .rev()
                        .find_map(|s| s.get_mut(&name))
                    {
                        *slot = v;
                        return Ok(());
                    }
                }
                if local {
                    let d = depth.min(self.scopes.len()).max(1);
                    self.scopes[d - 1].insert(name, v);
                } else {
                    self.set(&name, v, false);
                }
                Ok(())
            }
            Some(idx) => {
                // An element is set in the array wherever it is visible.
                let found = self.lookup_mut(&name);
                match found {
                    Some(Val::Arr(a)) => {
                        let n = a.dims.clone();
                        match array::set(a, &idx, v) {
                            Ok(true) => Ok(()),
                            Ok(false) => Err(self.err(
                                npos,
                                format!("index {idx:?} is outside `{name}` (dimensions {n:?})"),
                            )),
                            Err(e) => Err(self
                                .err(npos, e)
                                .with_hint("an array made or copied in a loop grows without end: check the loop, or reuse one array")),
                        }
                    }
                    Some(_) => Err(self.err(npos, format!("`{name}` is not an array"))),
                    None => Err(self.err(npos, format!("undefined array `{name}`"))),
                }
            }
        }
    }

    /// `[i][j]...` after an array's name.
    pub(crate) fn array_indices(&mut self) -> Result<Vec<usize>> {
        let mut idx = Vec::new();
        // `cont_is`, not `peek_sym`: peeking past the last `]` must not run the directive
        // that follows (`#local A[i] = B[j]` then `#local ...` would run before A is set).
        while self.cont_is('[')? {
            self.next()?;
            let p = self.here()?;
            let f = self.float_expr()?;
            if !(f >= 0.0 && f < 1e9) {
                return Err(self.err(p, format!("array index {f} is negative or too large")));
            }
            idx.push(f as usize);
            self.expect_sym(']', "after the array index")?;
        }
        Ok(idx)
    }
}

/// How a token is named in an error.
pub fn describe(t: &Tok) -> String {
    match t {
        Tok::Num(v) => format!("the number {v}"),
        Tok::Str(s) => format!("the string \"{s}\""),
        Tok::Word(w) => format!("`{w}`"),
        Tok::Directive(d) => format!("`#{d}`"),
        Tok::Sym(c) => format!("`{c}`"),
        Tok::Op(o) => format!("`{o}`"),
    }
}

/// The directives that open a block closed by `#end`.
fn opens_block(d: &str) -> bool {
    matches!(
        d,
        "if" | "ifdef" | "ifndef" | "while" | "for" | "switch" | "macro"
    )
}
