//! The POV-Ray subset's grammar, one nom function per rule of `grammar/pov.ebnf` (the rule
//! is in each function's doc comment). The parser produces an `ast::File`; it knows syntax
//! only: identifiers are resolved and numbers evaluated by `eval`.
//!
//! Constructs outside the subset are *skipped* (their braces, or a directive up to its
//! `#end`) and recorded as `Unsupported` nodes, so that `eval` can either report them with
//! their location or, with `skip_unsupported`, warn and leave them out.
//!
//! By section: this file holds the error type, white space and the lexemes (numbers,
//! strings, identifiers); `expr.rs` the expressions, `directive.rs` the file and its
//! directives, `block.rs` the keyword blocks, `object.rs` the objects.
//!
//! Errors are `PErr`: the input where the problem is and a message; `parse_file` turns them
//! into a located `Diagnostic`.

use super::ast::*;
use crate::diag::{Diagnostic, Span};
use nom::branch::alt;
use nom::bytes::complete::take_while1;
use nom::character::complete::{char, one_of};
use nom::combinator::opt;
use nom::error::{ErrorKind, ParseError};
use nom::{IResult, Parser};
use std::path::PathBuf;
use std::sync::Arc;

mod block;
mod directive;
mod expr;
mod object;

pub use block::*;
pub use directive::*;
pub use expr::*;
pub use object::*;

/// A parse error: where (the remaining input) and what. `msg: None` is a plain
/// backtracking failure that an enclosing rule may recover from.
#[derive(Debug, Clone, PartialEq)]
pub struct PErr<'a> {
    pub at: &'a str,
    pub msg: Option<String>,
}

impl<'a> ParseError<&'a str> for PErr<'a> {
    fn from_error_kind(input: &'a str, _: ErrorKind) -> Self {
        PErr {
            at: input,
            msg: None,
        }
    }
    fn append(_: &'a str, _: ErrorKind, other: Self) -> Self {
        other
    }
}

pub type R<'a, T> = IResult<&'a str, T, PErr<'a>>;

pub const GRAMMAR_HINT: &str = "see grammar/pov.ebnf for the POV-Ray subset spektral reads";

/// A committed error (no backtracking past it).
fn fail<'a, T>(at: &'a str, msg: impl Into<String>) -> R<'a, T> {
    Err(nom::Err::Failure(PErr {
        at,
        msg: Some(msg.into()),
    }))
}

/// How deep expressions and objects may nest: deeper input would overflow the stack of
/// this recursive-descent parser (5000 nested parentheses did, found by fuzzing).
pub const MAX_NESTING: u32 = 128;

thread_local! {
    static NESTING: std::cell::Cell<u32> = const { std::cell::Cell::new(0) };
}

/// Held while a recursive rule runs; counts the nesting depth down again when dropped.
struct Nesting;

impl Drop for Nesting {
    fn drop(&mut self) {
        NESTING.with(|d| d.set(d.get().saturating_sub(1)));
    }
}

/// Enters one level of nesting, or fails (committed) past `MAX_NESTING`.
fn nest(at: &str) -> Result<Nesting, nom::Err<PErr<'_>>> {
    let depth = NESTING.with(|d| {
        d.set(d.get() + 1);
        d.get()
    });
    let guard = Nesting;
    if depth > MAX_NESTING {
        drop(guard);
        return Err(nom::Err::Failure(PErr {
            at,
            msg: Some(format!(
                "expressions or objects nest more than {MAX_NESTING} deep"
            )),
        }));
    }
    Ok(guard)
}

/// A backtracking error.
fn backtrack<'a, T>(at: &'a str) -> R<'a, T> {
    Err(nom::Err::Error(PErr { at, msg: None }))
}

/// Parses a whole file. `file` and `text` locate the diagnostic on error.
pub fn parse_file(text: &str, file: &Arc<PathBuf>) -> crate::diag::Result<File> {
    match file_rule(text) {
        Ok((_, f)) => Ok(f),
        Err(nom::Err::Error(e)) | Err(nom::Err::Failure(e)) => {
            let at = skip_ws_lenient(e.at);
            let offset = text.len() - at.len();
            let span = Span::from_offset(file, text, offset);
            let msg = e.msg.unwrap_or_else(|| format!("unexpected {}", found(at)));
            let mut d = Diagnostic::at(&span, msg).with_hint(GRAMMAR_HINT);
            // The file may be text given in memory: show the line from it.
            d.source_line = text
                [offset - (offset - text[..offset].rfind('\n').map_or(0, |n| n + 1))..]
                .lines()
                .next()
                .map(str::to_string)
                .or(Some(String::new()));
            Err(d)
        }
        Err(nom::Err::Incomplete(_)) => unreachable!("complete parsers only"),
    }
}

fn skip_ws_lenient(i: &str) -> &str {
    match ws(i) {
        Ok((r, ())) => r,
        Err(_) => i,
    }
}

// ---------------------------------------------------------------------------------------
// Lexical rules
// ---------------------------------------------------------------------------------------

/// ws = { white_space | "//" { any } newline | "/*" { any | comment } "*/" } ;
/// (block comments nest, as in POV-Ray)
pub fn ws(mut i: &str) -> R<'_, ()> {
    loop {
        let t = i.trim_start();
        if let Some(r) = t.strip_prefix("//") {
            i = r.find('\n').map_or("", |n| &r[n..]);
            continue;
        }
        if t.starts_with("/*") {
            let mut depth = 0usize;
            let mut r = t;
            loop {
                if r.is_empty() {
                    return fail(t, "unterminated /* comment");
                }
                if let Some(x) = r.strip_prefix("/*") {
                    depth += 1;
                    r = x;
                } else if let Some(x) = r.strip_prefix("*/") {
                    depth -= 1;
                    r = x;
                    if depth == 0 {
                        break;
                    }
                } else {
                    let n = r.chars().next().map_or(1, char::len_utf8);
                    r = &r[n..];
                }
            }
            i = r;
            continue;
        }
        return Ok((t, ()));
    }
}

/// ident = letter_ { letter_ | digit } ;   letter_ = "a".."z" | "A".."Z" | "_" ;
pub fn ident(i: &str) -> R<'_, &str> {
    let (i, ()) = ws(i)?;
    if !i.starts_with(|c: char| c.is_ascii_alphabetic() || c == '_') {
        return backtrack(i);
    }
    take_while1(|c: char| c.is_ascii_alphanumeric() || c == '_').parse(i)
}

/// The next word, if the input (after white space) starts with one.
fn peek_word(i: &str) -> Option<&str> {
    ident(i).ok().map(|(_, w)| w)
}

/// Matches the keyword `word` (a whole identifier).
fn kw<'a>(word: &'static str) -> impl Fn(&'a str) -> R<'a, &'a str> {
    move |i| {
        let (r, w) = ident(i)?;
        if w == word { Ok((r, w)) } else { backtrack(i) }
    }
}

/// A punctuation character after white space.
fn sym<'a>(c: char) -> impl Fn(&'a str) -> R<'a, char> {
    move |i| {
        let (i, ()) = ws(i)?;
        char(c).parse(i)
    }
}

/// Like `sym`, but a missing character is an error naming what was expected.
fn expect_sym<'a>(i: &'a str, c: char, context: &str) -> R<'a, char> {
    match sym(c)(i) {
        Ok(x) => Ok(x),
        Err(nom::Err::Failure(e)) => Err(nom::Err::Failure(e)),
        Err(_) => {
            let at = skip_ws_lenient(i);
            fail(at, format!("expected `{c}` {context}, found {}", found(at)))
        }
    }
}

/// Describes the token at the start of `i` for an error message.
pub fn found(i: &str) -> String {
    let i = skip_ws_lenient(i);
    if i.is_empty() {
        return "the end of the file".into();
    }
    if let Some(w) = peek_word(i) {
        return format!("`{w}`");
    }
    if let Ok((_, n)) = number_text(i) {
        return format!("`{n}`");
    }
    let c = i.chars().next().unwrap();
    format!("`{c}`")
}

fn number_text(i: &str) -> R<'_, &str> {
    let digits = |s: &str| s.bytes().take_while(u8::is_ascii_digit).count();
    let b = i.as_bytes();
    let mut n = digits(i);
    if b.get(n) == Some(&b'.') {
        let frac = digits(&i[n + 1..]);
        if n == 0 && frac == 0 {
            return backtrack(i);
        }
        n += 1 + frac;
    } else if n == 0 {
        return backtrack(i);
    }
    if matches!(b.get(n), Some(b'e' | b'E')) {
        let mut m = n + 1;
        if matches!(b.get(m), Some(b'+' | b'-')) {
            m += 1;
        }
        let e = digits(&i[m..]);
        if e > 0 {
            n = m + e;
        }
    }
    Ok((&i[n..], &i[..n]))
}

/// number = digits [ "." { digit } ] [ exponent ] | "." digits [ exponent ] ;
/// exponent = ( "e" | "E" ) [ "+" | "-" ] digits ;
pub fn number(i: &str) -> R<'_, f64> {
    let (i, ()) = ws(i)?;
    let (r, t) = number_text(i)?;
    if r.starts_with(|c: char| c.is_ascii_alphabetic() || c == '_') {
        return fail(
            r,
            format!(
                "a number cannot run into a name: `{t}{}`",
                peek_word(r).unwrap_or("")
            ),
        );
    }
    match t.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok((r, v)),
        _ => fail(i, format!("the number `{t}` is out of range")),
    }
}

/// string = '"' { character | "\" character } '"' ;
pub fn string(i: &str) -> R<'_, String> {
    let (i, ()) = ws(i)?;
    let (mut r, _) = char('"').parse(i)?;
    let mut s = String::new();
    loop {
        let mut chars = r.chars();
        match chars.next() {
            None | Some('\n') => return fail(i, "unterminated string"),
            Some('"') => return Ok((chars.as_str(), s)),
            Some('\\') => match chars.next() {
                Some('n') => s.push('\n'),
                Some('t') => s.push('\t'),
                Some(c) => s.push(c),
                None => return fail(i, "unterminated string"),
            },
            Some(c) => s.push(c),
        }
        r = chars.as_str();
    }
}

// ---------------------------------------------------------------------------------------
// Keyword tables
// ---------------------------------------------------------------------------------------

pub const FUNCTIONS: &[&str] = &[
    "sqrt",
    "sin",
    "cos",
    "tan",
    "asin",
    "acos",
    "atan",
    "atan2",
    "abs",
    "pow",
    "radians",
    "degrees",
    "min",
    "max",
    "exp",
    "log",
    "ln",
    "floor",
    "ceil",
    "int",
    "mod",
    "vlength",
    "vnormalize",
    "vcross",
    "vdot",
];

const PRIMITIVES: &[&str] = &[
    "sphere",
    "box",
    "plane",
    "cylinder",
    "cone",
    "torus",
    "disc",
    "triangle",
    "smooth_triangle",
];

/// Objects and scene items POV-Ray has and the subset does not.
pub const UNSUPPORTED_OBJECTS: &[&str] = &[
    "difference",
    "intersection",
    "isosurface",
    "text",
    "blob",
    "lathe",
    "sor",
    "prism",
    "height_field",
    "julia_fractal",
    "superellipsoid",
    "sphere_sweep",
    "polygon",
    "bicubic_patch",
    "quadric",
    "cubic",
    "quartic",
    "poly",
    "polynomial",
    "parametric",
    "ovus",
    "lemon",
    "fog",
    "media",
    "rainbow",
    "sky_sphere",
    "photons",
    "radiosity",
];

/// Block directives skipped to their `#end`.
const BLOCK_DIRECTIVES: &[&str] = &["macro", "while", "if", "ifdef", "ifndef", "for", "switch"];

/// Words that never start an expression (so that `sphere { 0, 1 translate x }` ends the
/// argument list at `translate`).
const KEYWORDS: &[&str] = &[
    "sphere",
    "box",
    "plane",
    "cylinder",
    "cone",
    "torus",
    "disc",
    "triangle",
    "smooth_triangle",
    "mesh",
    "mesh2",
    "union",
    "merge",
    "object",
    "light_source",
    "camera",
    "background",
    "global_settings",
    "translate",
    "rotate",
    "scale",
    "matrix",
    "transform",
    "texture",
    "pigment",
    "finish",
    "interior",
    "material",
    "no_shadow",
    "hollow",
    "open",
    "sturm",
    "inverse",
    "spotlight",
    "parallel",
    "shadowless",
    "point_at",
    "radius",
    "falloff",
    "tightness",
    "fade_distance",
    "fade_power",
    "area_light",
    "looks_like",
    "normal",
    "checker",
    "ambient",
    "diffuse",
    "specular",
    "roughness",
    "phong",
    "phong_size",
    "reflection",
    "metallic",
    "emission",
    "brilliance",
    "ior",
    "spectrum",
    "conductor",
    "fluorescent",
    "dispersion",
    "dispersion_samples",
    "location",
    "look_at",
    "angle",
    "right",
    "up",
    "direction",
    "sky",
    "perspective",
    "vertex_vectors",
    "normal_vectors",
    "face_indices",
    "normal_indices",
    "red",
    "green",
    "blue",
    "filter",
    "transmit",
    "photons",
    "no_image",
    "no_reflection",
    "double_illuminate",
    "clipped_by",
    "bounded_by",
    "uv_vectors",
    "uv_indices",
    "texture_list",
    "inside_vector",
    "quick_color",
    "quick_colour",
    "fresnel",
    "exponent",
    "conserve_energy",
    "caustics",
    "fade_color",
    "fade_colour",
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_and_vectors() {
        let (_, e) = expr("<1, -2.5, .5e1>").unwrap();
        assert!(matches!(e.kind, ExprKind::Vector(ref v) if v.len() == 3));
        assert!(expr("1 +").is_err());
    }

    #[test]
    fn args_stop_at_keywords() {
        let (_, o) = object("sphere { <0,1,0>, 1 translate x*2 }").unwrap();
        match o.kind {
            ObjectKind::Primitive { name, args } => {
                assert_eq!(name, "sphere");
                assert_eq!(args.len(), 2);
            }
            _ => panic!(),
        }
        assert_eq!(o.mods.len(), 1);
    }
}
