//! The POV-Ray subset's grammar, one nom function per rule of `grammar/pov.ebnf` (the rule
//! is in each function's doc comment). The parser produces an `ast::File`; it knows syntax
//! only: identifiers are resolved and numbers evaluated by `eval`.
//!
//! Constructs outside the subset are *skipped* (their braces, or a directive up to its
//! `#end`) and recorded as `Unsupported` nodes, so that `eval` can either report them with
//! their location or, with `skip_unsupported`, warn and leave them out.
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

fn is_keyword(w: &str) -> bool {
    KEYWORDS.contains(&w) || UNSUPPORTED_OBJECTS.contains(&w)
}

/// True if the input (after white space) can start an expression.
fn starts_expr(i: &str) -> bool {
    let i = skip_ws_lenient(i);
    match i.chars().next() {
        Some(c) if c.is_ascii_digit() || "<(-+\"".contains(c) => true,
        Some('.') => i[1..].starts_with(|c: char| c.is_ascii_digit()),
        _ => peek_word(i).is_some_and(|w| !is_keyword(w)),
    }
}

// ---------------------------------------------------------------------------------------
// Expressions
// ---------------------------------------------------------------------------------------

/// expr = term { ( "+" | "-" ) term } ;
pub fn expr(i: &str) -> R<'_, Expr> {
    let (mut i, mut acc) = term(i)?;
    loop {
        let Ok((r, op)) = alt((sym('+'), sym('-'))).parse(i) else {
            return Ok((i, acc));
        };
        let (r, rhs) = cut_expr(r, term, "after `+`/`-`")?;
        let pos = acc.pos;
        let op = if op == '+' { BinOp::Add } else { BinOp::Sub };
        acc = Expr {
            kind: ExprKind::Bin(op, Box::new(acc), Box::new(rhs)),
            pos,
        };
        i = r;
    }
}

/// Runs an operand parser; a missing operand is an error.
fn cut_expr<'a>(i: &'a str, p: fn(&'a str) -> R<'a, Expr>, after: &str) -> R<'a, Expr> {
    match p(i) {
        Err(nom::Err::Error(_)) => {
            let at = skip_ws_lenient(i);
            fail(
                at,
                format!(
                    "expected a float or vector expression {after}, found {}",
                    found(at)
                ),
            )
        }
        x => x,
    }
}

/// Parses an expression where one is required.
pub fn required_expr<'a>(i: &'a str, context: &str) -> R<'a, Expr> {
    cut_expr(i, expr, context)
}

/// term = unary { ( "*" | "/" ) unary } ;
pub fn term(i: &str) -> R<'_, Expr> {
    let (mut i, mut acc) = unary(i)?;
    loop {
        let Ok((r, op)) = alt((sym('*'), sym('/'))).parse(i) else {
            return Ok((i, acc));
        };
        let (r, rhs) = cut_expr(r, unary, "after `*`/`/`")?;
        let pos = acc.pos;
        let op = if op == '*' { BinOp::Mul } else { BinOp::Div };
        acc = Expr {
            kind: ExprKind::Bin(op, Box::new(acc), Box::new(rhs)),
            pos,
        };
        i = r;
    }
}

/// unary = ( "-" | "+" ) unary | postfix ;
pub fn unary(i: &str) -> R<'_, Expr> {
    let _depth = nest(i)?;
    let (i, ()) = ws(i)?;
    let pos = Pos::of(i);
    if let Ok((r, c)) = one_of::<_, _, PErr>("-+").parse(i) {
        let (r, e) = cut_expr(r, unary, "after unary sign")?;
        if c == '+' {
            return Ok((r, e));
        }
        return Ok((
            r,
            Expr {
                kind: ExprKind::Neg(Box::new(e)),
                pos,
            },
        ));
    }
    postfix(i)
}

/// postfix = primary [ "." ( "x" | "y" | "z" | "red" | "green" | "blue" | "filter" | "transmit" ) ] ;
pub fn postfix(i: &str) -> R<'_, Expr> {
    let (i, e) = primary(i)?;
    // A '.' directly after the primary (no number may follow: `.5` is a number).
    if let Some(r) = i.strip_prefix('.') {
        if let Ok((r2, w)) =
            take_while1::<_, _, PErr>(|c: char| c.is_ascii_alphanumeric() || c == '_')(r)
        {
            let pos = e.pos;
            return Ok((
                r2,
                Expr {
                    kind: ExprKind::Dot(Box::new(e), w.to_string()),
                    pos,
                },
            ));
        }
    }
    Ok((i, e))
}

/// primary = number | vector | "(" expr ")" | call | colour | "x" | "y" | "z" | "pi"
///         | "true" | "false" | "yes" | "no" | "on" | "off" | string | ident ;
pub fn primary(i: &str) -> R<'_, Expr> {
    let (i, ()) = ws(i)?;
    let pos = Pos::of(i);
    let mk = |kind| Expr { kind, pos };
    if i.starts_with('"') {
        let (r, s) = string(i)?;
        return Ok((r, mk(ExprKind::Str(s))));
    }
    if i.starts_with(|c: char| c.is_ascii_digit() || c == '.') {
        let (r, v) = number(i)?;
        return Ok((r, mk(ExprKind::Num(v))));
    }
    if i.starts_with('<') {
        return vector(i);
    }
    if let Some(r) = i.strip_prefix('(') {
        let (r, e) = required_expr(r, "after `(`")?;
        let (r, _) = expect_sym(r, ')', "to close `(`")?;
        return Ok((r, e));
    }
    let Ok((r, w)) = ident(i) else {
        return backtrack(i);
    };
    let num = |v: f64| Ok((r, mk(ExprKind::Num(v))));
    let vecn = |v: [f64; 3]| {
        let comps = v
            .iter()
            .map(|&c| Expr {
                kind: ExprKind::Num(c),
                pos,
            })
            .collect();
        Ok((r, mk(ExprKind::Vector(comps))))
    };
    match w {
        "x" => vecn([1.0, 0.0, 0.0]),
        "y" => vecn([0.0, 1.0, 0.0]),
        "z" => vecn([0.0, 0.0, 1.0]),
        "pi" => num(std::f64::consts::PI),
        "true" | "yes" | "on" => num(1.0),
        "false" | "no" | "off" => num(0.0),
        "color" | "colour" | "rgb" | "rgbf" | "rgbt" | "rgbft" => colour(i),
        "srgb" | "srgbf" | "srgbt" | "srgbft" => fail(
            i,
            format!("`{w}` is not in spektral's POV subset; see grammar/pov.ebnf"),
        ),
        w if FUNCTIONS.contains(&w) => call(i),
        w if is_keyword(w) => backtrack(i),
        w => Ok((r, mk(ExprKind::Ident(w.to_string())))),
    }
}

/// vector = "<" expr { "," expr } ">" ;
pub fn vector(i: &str) -> R<'_, Expr> {
    let (i, ()) = ws(i)?;
    let pos = Pos::of(i);
    let (mut r, _) = char('<').parse(i)?;
    let mut comps = Vec::new();
    loop {
        let (r2, e) = required_expr(
            r,
            if comps.is_empty() {
                "after `<`"
            } else {
                "after `,`"
            },
        )?;
        comps.push(e);
        if let Ok((r3, _)) = sym(',')(r2) {
            r = r3;
            continue;
        }
        let (r3, _) = expect_sym(r2, '>', "or `,` in a vector")?;
        return Ok((
            r3,
            Expr {
                kind: ExprKind::Vector(comps),
                pos,
            },
        ));
    }
}

/// call = function "(" [ expr { "," expr } ] ")" ;
/// function = "sqrt" | "sin" | "cos" | "tan" | "asin" | "acos" | "atan" | "atan2" | "abs"
///          | "pow" | "radians" | "degrees" | "min" | "max" | "exp" | "log" | "ln"
///          | "floor" | "ceil" | "int" | "mod" | "vlength" | "vnormalize" | "vcross" | "vdot" ;
pub fn call(i: &str) -> R<'_, Expr> {
    let (i, ()) = ws(i)?;
    let pos = Pos::of(i);
    let (r, name) = ident(i)?;
    let (mut r, _) = expect_sym(r, '(', &format!("after the function `{name}`"))?;
    let mut args = Vec::new();
    if let Ok((r2, _)) = sym(')')(r) {
        return Ok((
            r2,
            Expr {
                kind: ExprKind::Call(name.to_string(), args),
                pos,
            },
        ));
    }
    loop {
        let (r2, e) = required_expr(r, &format!("as an argument of `{name}`"))?;
        args.push(e);
        if let Ok((r3, _)) = sym(',')(r2) {
            r = r3;
            continue;
        }
        let (r3, _) = expect_sym(r2, ')', &format!("or `,` in the arguments of `{name}`"))?;
        return Ok((
            r3,
            Expr {
                kind: ExprKind::Call(name.to_string(), args),
                pos,
            },
        ));
    }
}

/// colour = ( "color" | "colour" ) [ colour_kw ] [ expr ] { colour_part }
///        | colour_kw expr { colour_part } ;
/// colour_kw = "rgb" | "rgbf" | "rgbt" | "rgbft" ;
/// colour_part = ( "red" | "green" | "blue" | "filter" | "transmit" ) expr ;
pub fn colour(i: &str) -> R<'_, Expr> {
    let (i, ()) = ws(i)?;
    let pos = Pos::of(i);
    let (mut r, w) = ident(i)?;
    let mut had_color = false;
    let mut word = w;
    if w == "color" || w == "colour" {
        had_color = true;
        match peek_word(r) {
            Some(k @ ("rgb" | "rgbf" | "rgbt" | "rgbft")) => {
                word = k;
                r = ident(r)?.0;
            }
            Some(k @ ("srgb" | "srgbf" | "srgbt" | "srgbft")) => {
                return fail(
                    skip_ws_lenient(r),
                    format!("`{k}` is not in spektral's POV subset; see grammar/pov.ebnf"),
                );
            }
            _ => {}
        }
    }
    let kw = match word {
        "rgb" => ColorKw::Rgb,
        "rgbf" => ColorKw::Rgbf,
        "rgbt" => ColorKw::Rgbt,
        "rgbft" => ColorKw::Rgbft,
        _ => ColorKw::Plain,
    };
    let is_part = |r: &str| {
        matches!(
            peek_word(r),
            Some("red" | "green" | "blue" | "filter" | "transmit")
        )
    };
    let value = if kw == ColorKw::Plain && had_color && is_part(r) {
        None
    } else {
        let (r2, e) = required_expr(r, &format!("after `{word}`"))?;
        r = r2;
        Some(Box::new(e))
    };
    let mut overrides = Vec::new();
    while is_part(r) {
        let (r2, part) = ident(r)?;
        let (r2, e) = required_expr(r2, &format!("after `{part}`"))?;
        overrides.push((part.to_string(), e));
        r = r2;
    }
    Ok((
        r,
        Expr {
            kind: ExprKind::Color {
                kw,
                value,
                overrides,
            },
            pos,
        },
    ))
}

// ---------------------------------------------------------------------------------------
// Skipping unsupported constructs
// ---------------------------------------------------------------------------------------

/// Skips from `{` (after white space) to its matching `}`, over strings and comments.
fn skip_braces(i: &str) -> R<'_, ()> {
    let (i, ()) = ws(i)?;
    let start = i;
    let Some(mut r) = i.strip_prefix('{') else {
        return backtrack(i);
    };
    let mut depth = 1usize;
    loop {
        let (r2, ()) = ws(r)?;
        r = r2;
        let mut chars = r.chars();
        match chars.next() {
            None => return fail(start, "this `{` is never closed"),
            Some('"') => {
                r = string(r)?.0;
                continue;
            }
            Some('{') => depth += 1,
            Some('}') => {
                depth -= 1;
                if depth == 0 {
                    return Ok((chars.as_str(), ()));
                }
            }
            Some(_) => {}
        }
        r = chars.as_str();
    }
}

/// Skips an unsupported keyword's arguments: everything up to and including a brace block,
/// or, without braces, the expressions that follow.
fn skip_unsupported_args(i: &str) -> R<'_, ()> {
    if let Ok(x) = skip_braces(i) {
        return Ok(x);
    }
    let mut r = i;
    loop {
        if let Ok((r2, _)) = sym(',')(r) {
            r = r2;
            continue;
        }
        if starts_expr(r) {
            r = expr(r)?.0;
            continue;
        }
        return Ok((r, ()));
    }
}

/// Skips a block directive (`#macro`, `#if`, ...) to its matching `#end`.
fn skip_to_end<'a>(start: &'a str, mut r: &'a str) -> R<'a, ()> {
    let mut depth = 1usize;
    loop {
        let (r2, ()) = ws(r)?;
        r = r2;
        let mut chars = r.chars();
        match chars.next() {
            None => {
                return fail(start, "this directive has no matching #end");
            }
            Some('"') => {
                r = string(r)?.0;
                continue;
            }
            Some('#') => {
                let (r3, w) = opt(ident).parse(chars.as_str())?;
                match w {
                    Some(w) if BLOCK_DIRECTIVES.contains(&w) => depth += 1,
                    Some("end") => {
                        depth -= 1;
                        if depth == 0 {
                            return Ok((r3, ()));
                        }
                    }
                    _ => {}
                }
                r = r3;
                continue;
            }
            Some(_) => {}
        }
        r = chars.as_str();
    }
}

// ---------------------------------------------------------------------------------------
// Items
// ---------------------------------------------------------------------------------------

/// file = { item } ;
pub fn file_rule(i: &str) -> R<'_, File> {
    let mut items = Vec::new();
    let mut r = i;
    loop {
        let (r2, ()) = ws(r)?;
        if r2.is_empty() {
            return Ok((r2, File { items }));
        }
        let (r3, it) = item(r2)?;
        items.push(it);
        r = r3;
    }
}

/// item = directive | camera | background | global_settings | object | unsupported_item ;
/// unsupported_item = ( "fog" | "media" | "rainbow" | "sky_sphere" | "photons" | "radiosity" | ... ) "{" ... "}" ;
pub fn item(i: &str) -> R<'_, Item> {
    let (i, ()) = ws(i)?;
    if i.starts_with('#') {
        return directive(i);
    }
    match peek_word(i) {
        Some("camera") => camera(i).map(|(r, b)| (r, Item::Camera(b))),
        Some("background") => background(i).map(|(r, b)| (r, Item::Background(b))),
        Some("global_settings") => global_settings(i).map(|(r, b)| (r, Item::GlobalSettings(b))),
        Some(w) if is_object_start(w) => {
            let (r, o) = object(i)?;
            Ok((r, Item::Object(o)))
        }
        Some(w) => fail(
            i,
            format!(
                "unknown `{w}`: expected an object, camera, light_source, background, global_settings or a directive"
            ),
        ),
        None => fail(
            i,
            format!(
                "expected an object, camera, light_source or a directive, found {}",
                found(i)
            ),
        ),
    }
}

fn is_object_start(w: &str) -> bool {
    PRIMITIVES.contains(&w)
        || UNSUPPORTED_OBJECTS.contains(&w)
        || matches!(
            w,
            "union" | "merge" | "mesh" | "mesh2" | "light_source" | "object"
        )
}

/// directive = declare | include | version | unsupported_directive ;
pub fn directive(i: &str) -> R<'_, Item> {
    let (i, ()) = ws(i)?;
    let pos = Pos::of(i);
    let (r, _) = char('#').parse(i)?;
    let Ok((r, w)) = ident(r) else {
        return fail(i, "expected a directive name after `#`");
    };
    match w {
        "declare" | "local" => declare(r, w, pos),
        "include" => include(r, pos),
        "version" => version(r, pos),
        w => unsupported_directive(i, r, w, pos),
    }
}

/// declare = ( "#declare" | "#local" ) ident "=" decl_value [ ";" ] ;
/// (after the directive word `w`, "declare" or "local")
fn declare<'a>(r: &'a str, w: &str, pos: Pos) -> R<'a, Item> {
    let Ok((r, name)) = ident(r) else {
        let at = skip_ws_lenient(r);
        return fail(
            at,
            format!("expected a name after #{w}, found {}", found(at)),
        );
    };
    if is_keyword(name) || FUNCTIONS.contains(&name) || matches!(name, "x" | "y" | "z" | "pi") {
        return fail(
            skip_ws_lenient(r),
            format!("`{name}` is a POV-Ray keyword and cannot be declared"),
        );
    }
    let (r, _) = expect_sym(r, '=', &format!("after `#{w} {name}`"))?;
    let (r, value) = decl_value(r)?;
    let (r, _) = opt(sym(';')).parse(r)?;
    Ok((
        r,
        Item::Declare {
            name: name.to_string(),
            local: w == "local",
            value,
            pos,
        },
    ))
}

/// include = "#include" string ;
/// (after the directive word)
fn include(r: &str, pos: Pos) -> R<'_, Item> {
    let Ok((r, file)) = string(r) else {
        let at = skip_ws_lenient(r);
        return fail(
            at,
            format!(
                "expected a file name in quotes after #include, found {}",
                found(at)
            ),
        );
    };
    Ok((r, Item::Include { file, pos }))
}

/// version = "#version" expr [ ";" ] ;
/// (after the directive word)
fn version(r: &str, pos: Pos) -> R<'_, Item> {
    let (r, _) = required_expr(r, "after #version")?;
    let (r, _) = opt(sym(';')).parse(r)?;
    Ok((r, Item::Version(pos)))
}

/// unsupported_directive = ( "#macro" | "#while" | "#if" | "#ifdef" | "#ifndef" | "#for" | "#switch" ) ... "#end"
///                       | "#" ident ... ;
/// (`i` at the `#`, `r` after the directive word `w`)
fn unsupported_directive<'a>(i: &'a str, r: &'a str, w: &str, pos: Pos) -> R<'a, Item> {
    if BLOCK_DIRECTIVES.contains(&w) {
        let (r, ()) = skip_to_end(i, r)?;
        Ok((
            r,
            Item::Unsupported {
                what: format!("#{w}"),
                pos,
            },
        ))
    } else {
        // Other directives (#debug, #undef, #default, ...): skip a brace block or the
        // rest of the line.
        let r = match skip_braces(r) {
            Ok((r, ())) => r,
            Err(nom::Err::Failure(e)) => return Err(nom::Err::Failure(e)),
            Err(_) => r.find('\n').map_or("", |n| &r[n..]),
        };
        Ok((
            r,
            Item::Unsupported {
                what: format!("#{w}"),
                pos,
            },
        ))
    }
}

/// decl_value = object | texture | pigment | finish | interior | material | transform
///            | camera | expr ;
pub fn decl_value(i: &str) -> R<'_, DeclValue> {
    let (i, ()) = ws(i)?;
    match peek_word(i) {
        Some(w) if is_object_start(w) => object(i).map(|(r, o)| (r, DeclValue::Object(o))),
        Some("texture") => texture(i).map(|(r, b)| (r, DeclValue::Texture(b))),
        Some("pigment") => pigment(i).map(|(r, b)| (r, DeclValue::Pigment(b))),
        Some("finish") => finish(i).map(|(r, b)| (r, DeclValue::Finish(b))),
        Some("interior") => interior(i).map(|(r, b)| (r, DeclValue::Interior(b))),
        Some("material") => material(i).map(|(r, b)| (r, DeclValue::Material(b))),
        Some("transform") => transform(i).map(|(r, b)| (r, DeclValue::Transform(b))),
        Some("camera") => camera(i).map(|(r, b)| (r, DeclValue::Camera(b))),
        Some(
            w @ ("normal" | "function" | "spline" | "array" | "color_map" | "colour_map"
            | "pigment_map" | "density"),
        ) => {
            let pos = Pos::of(i);
            let (r, _) = ident(i)?;
            let (r, ()) = skip_unsupported_args(r)?;
            Ok((
                r,
                DeclValue::Unsupported {
                    what: w.to_string(),
                    pos,
                },
            ))
        }
        _ => {
            let (r, e) = required_expr(i, "after `=`")?;
            Ok((r, DeclValue::Expr(e)))
        }
    }
}

// ---------------------------------------------------------------------------------------
// Keyword blocks
// ---------------------------------------------------------------------------------------

/// How a property keyword inside a block takes its value.
#[derive(Clone, Copy)]
enum Arg {
    Flag,
    Expr,
    OptExpr,
    /// A nested block parsed by this rule.
    Sub(for<'a> fn(&'a str) -> R<'a, Block>),
    /// `transform { ... }` or `transform Name`.
    Transform,
    /// `reflection 0.5` or `reflection { ... }`.
    Reflection,
    /// `checker c1, c2` (the colours are optional).
    List,
    /// `fluorescent "dye.bfc"` or `fluorescent { ... }`.
    Fluorescent,
    /// `reflectance 0.5`, `reflectance rgb <..>`, `reflectance spectrum "name"` or
    /// `reflectance spectrum { <λ, v>, ... }`.
    Reflectance,
    /// Outside the subset: skipped.
    Unsupported,
}

/// What may stand before the properties.
#[derive(Clone, Copy, PartialEq)]
enum Base {
    None,
    /// An identifier to start from (`finish { F_Shiny phong 1 }`).
    Ident,
    /// An expression (a colour for `pigment` and `background`).
    Expr,
}

const TRANSFORM_PROPS: &[(&str, Arg)] = &[
    ("translate", Arg::Expr),
    ("rotate", Arg::Expr),
    ("scale", Arg::Expr),
    ("matrix", Arg::Expr),
    ("transform", Arg::Transform),
];

/// Parses `keyword { [base] { prop } }` with the given property table (plus the transform
/// modifiers when `transforms`).
fn block<'a>(
    i: &'a str,
    keyword: &'static str,
    base: Base,
    props: &[(&str, Arg)],
    transforms: bool,
) -> R<'a, Block> {
    let (i, ()) = ws(i)?;
    let pos = Pos::of(i);
    let (r, _) = kw(keyword)(i)?;
    let (r, _) = expect_sym(r, '{', &format!("after `{keyword}`"))?;
    let (r, base) = match base {
        Base::None => (r, None),
        Base::Ident => match ident(r) {
            Ok((_, w)) if !is_keyword(w) => {
                let (r2, e) = primary(r)?;
                (r2, Some(e))
            }
            _ => (r, None),
        },
        Base::Expr => {
            if starts_expr(r)
                || matches!(
                    peek_word(r),
                    Some("color" | "colour" | "rgb" | "rgbf" | "rgbt" | "rgbft")
                )
            {
                let (r2, e) = required_expr(r, &format!("in `{keyword}`"))?;
                (r2, Some(e))
            } else {
                (r, None)
            }
        }
    };
    let (r, props) = prop_list(r, keyword, props, transforms)?;
    let (r, _) = expect_sym(r, '}', &format!("or a property of `{keyword}`"))?;
    Ok((
        r,
        Block {
            keyword,
            pos,
            base,
            props,
        },
    ))
}

/// Properties until `}` (not consumed). Unknown keywords are errors naming the block.
fn prop_list<'a>(
    mut r: &'a str,
    keyword: &str,
    table: &[(&str, Arg)],
    transforms: bool,
) -> R<'a, Vec<Prop>> {
    let mut props = Vec::new();
    loop {
        let (r1, ()) = ws(r)?;
        r = r1;
        if r.starts_with('}') || r.is_empty() {
            return Ok((r, props));
        }
        let pos = Pos::of(r);
        let Some(w) = peek_word(r) else {
            return fail(
                r,
                format!(
                    "expected a property of `{keyword}` or `}}`, found {}",
                    found(r)
                ),
            );
        };
        let arg = table
            .iter()
            .chain(if transforms { TRANSFORM_PROPS } else { &[] })
            .find(|(n, _)| *n == w)
            .map(|(_, a)| *a);
        let Some(arg) = arg else {
            return fail(
                r,
                format!("`{w}` is not a property of `{keyword}` in spektral's POV subset"),
            );
        };
        let (r2, _) = ident(r)?;
        let (r2, value) = prop_value(r, r2, w, arg)?;
        props.push(Prop {
            name: w.to_string(),
            pos,
            value,
        });
        r = r2;
    }
}

/// `before` starts at the keyword `w`, `r` just after it.
fn prop_value<'a>(before: &'a str, r: &'a str, w: &str, arg: Arg) -> R<'a, PropValue> {
    Ok(match arg {
        Arg::Flag => (r, PropValue::Flag),
        Arg::Expr => {
            let (r, e) = required_expr(r, &format!("after `{w}`"))?;
            (r, PropValue::Expr(e))
        }
        Arg::OptExpr => {
            if starts_expr(r) {
                let (r, e) = expr(r)?;
                (r, PropValue::Expr(e))
            } else {
                (r, PropValue::Flag)
            }
        }
        Arg::Sub(f) => {
            // The sub-rule reads its keyword itself.
            let (r, b) = f(before)?;
            (r, PropValue::Block(b))
        }
        Arg::Transform => {
            if let Ok((r2, name)) = ident(r) {
                if !is_keyword(name) {
                    return Ok((r2, PropValue::Ident(name.to_string())));
                }
            }
            let (r, b) = transform(before)?;
            (r, PropValue::Block(b))
        }
        Arg::Reflection => {
            if skip_ws_lenient(r).starts_with('{') {
                let (r, b) = reflection(r)?;
                (r, PropValue::Block(b))
            } else {
                let (r, e) = required_expr(r, "after `reflection`")?;
                (r, PropValue::Expr(e))
            }
        }
        Arg::List => {
            let mut list = Vec::new();
            let mut r = r;
            while starts_expr(r)
                || matches!(
                    peek_word(r),
                    Some("color" | "colour" | "rgb" | "rgbf" | "rgbt" | "rgbft")
                )
            {
                let (r2, e) = expr(r)?;
                list.push(e);
                r = opt(sym(',')).parse(r2)?.0;
            }
            (r, PropValue::List(list))
        }
        Arg::Fluorescent => {
            if skip_ws_lenient(r).starts_with('{') {
                let (r, b) = fluorescent(r)?;
                (r, PropValue::Block(b))
            } else {
                let (r, e) =
                    required_expr(r, "after `fluorescent` (a quoted BFC file name or `{`)")?;
                (r, PropValue::Expr(e))
            }
        }
        Arg::Reflectance => reflectance(r)?,
        Arg::Unsupported => {
            let (r, ()) = skip_unsupported_args(r)?;
            (r, PropValue::Unsupported)
        }
    })
}

/// camera = "camera" "{" [ ident ] { camera_item } "}" ;
/// camera_item = "perspective" | ( "location" | "look_at" | "angle" | "right" | "up"
///             | "direction" | "sky" ) expr | transform_item
///             | ( "orthographic" | "fisheye" | "panoramic" | "spherical" | "cylinder"
///             | "aperture" | "blur_samples" | "focal_point" ) unsupported ;
pub fn camera(i: &str) -> R<'_, Block> {
    block(
        i,
        "camera",
        Base::Ident,
        &[
            ("perspective", Arg::Flag),
            ("location", Arg::Expr),
            ("look_at", Arg::Expr),
            ("angle", Arg::Expr),
            ("right", Arg::Expr),
            ("up", Arg::Expr),
            ("direction", Arg::Expr),
            ("sky", Arg::Expr),
            ("orthographic", Arg::Unsupported),
            ("fisheye", Arg::Unsupported),
            ("panoramic", Arg::Unsupported),
            ("spherical", Arg::Unsupported),
            ("cylinder", Arg::Unsupported),
            ("ultra_wide_angle", Arg::Unsupported),
            ("omnimax", Arg::Unsupported),
            ("aperture", Arg::Unsupported),
            ("blur_samples", Arg::Unsupported),
            ("focal_point", Arg::Unsupported),
            ("normal", Arg::Unsupported),
        ],
        true,
    )
}

/// background = "background" "{" colour "}" ;
pub fn background(i: &str) -> R<'_, Block> {
    block(i, "background", Base::Expr, &[], false)
}

/// global_settings = "global_settings" "{" { ( "assumed_gamma" | "ambient_light"
///                 | "max_trace_level" | "adc_bailout" | "number_of_waves" ) expr
///                 | ( "radiosity" | "photons" | "subsurface" ) unsupported } "}" ;
pub fn global_settings(i: &str) -> R<'_, Block> {
    block(
        i,
        "global_settings",
        Base::None,
        &[
            ("assumed_gamma", Arg::Expr),
            ("ambient_light", Arg::Expr),
            ("max_trace_level", Arg::Expr),
            ("adc_bailout", Arg::Expr),
            ("number_of_waves", Arg::Expr),
            ("charset", Arg::Unsupported),
            ("radiosity", Arg::Unsupported),
            ("photons", Arg::Unsupported),
            ("subsurface", Arg::Unsupported),
            ("irid_wavelength", Arg::Unsupported),
        ],
        false,
    )
}

/// transform = "transform" "{" [ ident ] { transform_item | "inverse" } "}" ;
/// transform_item = "translate" expr | "rotate" expr | "scale" expr | "matrix" expr
///                | "transform" ( ident | transform ) ;
pub fn transform(i: &str) -> R<'_, Block> {
    block(i, "transform", Base::Ident, &[("inverse", Arg::Flag)], true)
}

/// texture = "texture" "{" [ ident ] { "pigment" pigment | "finish" finish
///         | transform_item | "normal" unsupported } "}" ;
pub fn texture(i: &str) -> R<'_, Block> {
    block(
        i,
        "texture",
        Base::Ident,
        &[
            ("pigment", Arg::Sub(pigment)),
            ("finish", Arg::Sub(finish)),
            ("normal", Arg::Unsupported),
            ("uv_mapping", Arg::Unsupported),
        ],
        true,
    )
}

/// pigment = "pigment" "{" [ colour | ident ] { "checker" [ colour [ "," ] colour ]
///         | "quick_color" colour | "spectrum" string | transform_item
///         | pattern unsupported } "}" ;
/// pattern = "gradient" | "bozo" | "marble" | "agate" | "image_map" | "color_map" | ... ;
pub fn pigment(i: &str) -> R<'_, Block> {
    block(
        i,
        "pigment",
        Base::Expr,
        &[
            ("checker", Arg::List),
            ("quick_color", Arg::Expr),
            ("spectrum", Arg::Expr),
            ("quick_colour", Arg::Expr),
            ("color_map", Arg::Unsupported),
            ("colour_map", Arg::Unsupported),
            ("pigment_map", Arg::Unsupported),
            ("image_map", Arg::Unsupported),
            ("gradient", Arg::Unsupported),
            ("bozo", Arg::Unsupported),
            ("spotted", Arg::Unsupported),
            ("marble", Arg::Unsupported),
            ("agate", Arg::Unsupported),
            ("granite", Arg::Unsupported),
            ("wood", Arg::Unsupported),
            ("leopard", Arg::Unsupported),
            ("onion", Arg::Unsupported),
            ("hexagon", Arg::Unsupported),
            ("brick", Arg::Unsupported),
            ("radial", Arg::Unsupported),
            ("wrinkles", Arg::Unsupported),
            ("bumps", Arg::Unsupported),
            ("ripples", Arg::Unsupported),
            ("waves", Arg::Unsupported),
            ("crackle", Arg::Unsupported),
            ("turbulence", Arg::Unsupported),
            ("warp", Arg::Unsupported),
            ("uv_mapping", Arg::Unsupported),
        ],
        true,
    )
}

/// finish = "finish" "{" [ ident ] { finish_item } "}" ;
/// finish_item = ( "ambient" | "diffuse" | "emission" | "specular" | "roughness" | "phong"
///             | "phong_size" | "brilliance" ) expr | "metallic" [ expr ]
///             | "reflection" ( expr | reflection ) | "conserve_energy"
///             | "conductor" string | "fluorescent" fluorescent
///             | ( "irid" | "crand" | "subsurface" ) unsupported ;
pub fn finish(i: &str) -> R<'_, Block> {
    block(
        i,
        "finish",
        Base::Ident,
        &[
            ("ambient", Arg::Expr),
            ("diffuse", Arg::Expr),
            ("emission", Arg::Expr),
            ("specular", Arg::Expr),
            ("roughness", Arg::Expr),
            ("phong", Arg::Expr),
            ("phong_size", Arg::Expr),
            ("brilliance", Arg::Expr),
            ("metallic", Arg::OptExpr),
            ("reflection", Arg::Reflection),
            ("conserve_energy", Arg::Flag),
            ("conductor", Arg::Expr),
            ("fluorescent", Arg::Fluorescent),
            ("irid", Arg::Unsupported),
            ("crand", Arg::Unsupported),
            ("subsurface", Arg::Unsupported),
        ],
        false,
    )
}

/// fluorescent = string
///             | "{" { ( "excitation" | "excitation_width" | "emission" | "emission_width"
///             | "quantum_yield" ) expr | "reflectance" reflectance } "}" ;
/// (after the keyword `fluorescent`; spektral extension: a BFC-450 file, or the
/// parametric re-radiation model with the parameters of the XML `fluorescent` bsdf. The
/// string form is read by the caller as an expression.)
pub fn fluorescent(i: &str) -> R<'_, Block> {
    let (i, ()) = ws(i)?;
    let pos = Pos::of(i);
    let (r, _) = expect_sym(i, '{', "after `fluorescent`")?;
    let (r, props) = prop_list(
        r,
        "fluorescent",
        &[
            ("excitation", Arg::Expr),
            ("excitation_width", Arg::Expr),
            ("emission", Arg::Expr),
            ("emission_width", Arg::Expr),
            ("quantum_yield", Arg::Expr),
            ("reflectance", Arg::Reflectance),
        ],
        false,
    )?;
    let (r, _) = expect_sym(r, '}', "or a property of `fluorescent`")?;
    Ok((
        r,
        Block {
            keyword: "fluorescent",
            pos,
            base: None,
            props,
        },
    ))
}

/// reflectance = expr | "spectrum" ( string | "{" expr { [ "," ] expr } "}" ) ;
/// (after the keyword `reflectance`: a float or colour is an `Expr`; the `spectrum`
/// forms are a `List`, of one string (a catalogue name) or of `<λ, value>` points.)
fn reflectance(i: &str) -> R<'_, PropValue> {
    if peek_word(i) != Some("spectrum") {
        let (r, e) = required_expr(i, "after `reflectance`")?;
        return Ok((r, PropValue::Expr(e)));
    }
    let (r, _) = kw("spectrum")(i)?;
    if !skip_ws_lenient(r).starts_with('{') {
        let (r, e) = required_expr(
            r,
            "after `spectrum` (a quoted name or `{ <λ, value>, ... }`)",
        )?;
        return Ok((r, PropValue::List(vec![e])));
    }
    let (mut r, _) = expect_sym(r, '{', "after `spectrum`")?;
    let mut points = Vec::new();
    loop {
        if skip_ws_lenient(r).starts_with('}') {
            break;
        }
        let (r2, e) = required_expr(r, "in `spectrum { }` (points `<λ, value>`)")?;
        points.push(e);
        r = opt(sym(',')).parse(r2)?.0;
    }
    let (r, _) = expect_sym(r, '}', "after the points of `spectrum { }`")?;
    Ok((r, PropValue::List(points)))
}

/// reflection = "{" colour [ [ "," ] colour ] { "metallic" [ expr ] | "fresnel" expr
///            | "falloff" expr | "exponent" expr } "}" ;
/// (the block form, after the keyword `reflection`)
pub fn reflection(i: &str) -> R<'_, Block> {
    let (i, ()) = ws(i)?;
    let pos = Pos::of(i);
    let (r, _) = expect_sym(i, '{', "after `reflection`")?;
    let (r, first) = required_expr(r, "in `reflection { }`")?;
    let (r, _) = opt(sym(',')).parse(r)?;
    let mut props = Vec::new();
    let mut r = r;
    if starts_expr(r)
        || matches!(
            peek_word(r),
            Some("color" | "colour" | "rgb" | "rgbf" | "rgbt" | "rgbft")
        )
    {
        // `reflection { min, max }`: the second colour is the one seen at grazing angles.
        let p = Pos::of(skip_ws_lenient(r));
        let (r2, e) = expr(r)?;
        props.push(Prop {
            name: "max".into(),
            pos: p,
            value: PropValue::Expr(e),
        });
        r = r2;
    }
    let (r, mut more) = prop_list(
        r,
        "reflection",
        &[
            ("metallic", Arg::OptExpr),
            ("fresnel", Arg::Expr),
            ("falloff", Arg::Expr),
            ("exponent", Arg::Expr),
        ],
        false,
    )?;
    props.append(&mut more);
    let (r, _) = expect_sym(r, '}', "or a property of `reflection`")?;
    Ok((
        r,
        Block {
            keyword: "reflection",
            pos,
            base: Some(first),
            props,
        },
    ))
}

/// interior = "interior" "{" [ ident ] { ( "ior" | "dispersion" | "dispersion_samples"
///          | "caustics" | "fade_distance" | "fade_power" | "fade_color" ) expr
///          | "ior" string | "media" unsupported } "}" ;
pub fn interior(i: &str) -> R<'_, Block> {
    block(
        i,
        "interior",
        Base::Ident,
        &[
            ("ior", Arg::Expr),
            ("dispersion", Arg::Expr),
            ("dispersion_samples", Arg::Expr),
            ("caustics", Arg::Expr),
            ("fade_distance", Arg::Expr),
            ("fade_power", Arg::Expr),
            ("fade_color", Arg::Expr),
            ("fade_colour", Arg::Expr),
            ("media", Arg::Unsupported),
        ],
        false,
    )
}

/// material = "material" "{" [ ident ] { "texture" texture | "interior" interior
///          | transform_item } "}" ;
pub fn material(i: &str) -> R<'_, Block> {
    block(
        i,
        "material",
        Base::Ident,
        &[
            ("texture", Arg::Sub(texture)),
            ("interior", Arg::Sub(interior)),
            ("interior_texture", Arg::Unsupported),
        ],
        true,
    )
}

// ---------------------------------------------------------------------------------------
// Objects
// ---------------------------------------------------------------------------------------

/// Object modifiers (and light_source properties).
const MODIFIERS: &[(&str, Arg)] = &[
    ("texture", Arg::Sub(texture)),
    ("pigment", Arg::Sub(pigment)),
    ("finish", Arg::Sub(finish)),
    ("interior", Arg::Sub(interior)),
    ("material", Arg::Sub(material)),
    ("no_shadow", Arg::Flag),
    ("hollow", Arg::OptExpr),
    ("open", Arg::Flag),
    ("sturm", Arg::OptExpr),
    // light_source
    ("spotlight", Arg::Flag),
    ("parallel", Arg::Flag),
    ("shadowless", Arg::Flag),
    ("point_at", Arg::Expr),
    ("radius", Arg::Expr),
    ("falloff", Arg::Expr),
    ("tightness", Arg::Expr),
    ("fade_distance", Arg::Expr),
    ("fade_power", Arg::Expr),
    ("media_interaction", Arg::OptExpr),
    ("media_attenuation", Arg::OptExpr),
    ("area_light", Arg::Unsupported),
    ("adaptive", Arg::Unsupported),
    ("jitter", Arg::Unsupported),
    ("circular", Arg::Unsupported),
    ("orient", Arg::Unsupported),
    ("area_illumination", Arg::Unsupported),
    ("looks_like", Arg::Unsupported),
    ("projected_through", Arg::Unsupported),
    ("cylinder", Arg::Unsupported),
    // mesh
    ("inside_vector", Arg::Expr),
    // outside the subset
    ("normal", Arg::Unsupported),
    ("photons", Arg::Unsupported),
    ("radiosity", Arg::Unsupported),
    ("clipped_by", Arg::Unsupported),
    ("bounded_by", Arg::Unsupported),
    ("interior_texture", Arg::Unsupported),
    ("no_image", Arg::Unsupported),
    ("no_reflection", Arg::Unsupported),
    ("no_radiosity", Arg::Unsupported),
    ("double_illuminate", Arg::Unsupported),
    ("inverse", Arg::Unsupported),
    ("uv_mapping", Arg::Unsupported),
    ("split_union", Arg::Unsupported),
];

/// modifier = transform_item | "texture" texture | "pigment" pigment | "finish" finish
///          | "interior" interior | "material" material | "no_shadow" | "hollow" [ expr ]
///          | "open" | "sturm" [ expr ] | light_item | "inside_vector" expr
///          | ( "normal" | "photons" | "clipped_by" | "bounded_by" | "no_image" | ... ) unsupported ;
/// light_item = "spotlight" | "parallel" | "shadowless" | ( "point_at" | "radius" | "falloff"
///            | "tightness" | "fade_distance" | "fade_power" ) expr
///            | ( "area_light" | "looks_like" | "projected_through" ) unsupported ;
fn modifiers<'a>(r: &'a str, keyword: &str) -> R<'a, Vec<Prop>> {
    prop_list(r, keyword, MODIFIERS, true)
}

/// object = primitive | union | mesh | mesh2 | light_source | object_ref | unsupported_object ;
/// unsupported_object = ( "difference" | "intersection" | "isosurface" | "text" | "blob"
///                    | "lathe" | "sor" | "prism" | "height_field" | ... ) "{" ... "}" ;
pub fn object(i: &str) -> R<'_, Object> {
    let _depth = nest(i)?;
    let (i, ()) = ws(i)?;
    let pos = Pos::of(i);
    let Some(w) = peek_word(i) else {
        return fail(i, format!("expected an object, found {}", found(i)));
    };
    match w {
        w if PRIMITIVES.contains(&w) => primitive(i),
        "union" | "merge" => union(i),
        "mesh" => mesh(i),
        "mesh2" => mesh2(i),
        "light_source" => light_source(i),
        "object" => object_ref(i),
        w if UNSUPPORTED_OBJECTS.contains(&w) => {
            let (r, _) = ident(i)?;
            let (r, ()) = skip_unsupported_args(r)?;
            Ok((
                r,
                Object {
                    kind: ObjectKind::Unsupported(w.to_string()),
                    pos,
                    mods: Vec::new(),
                },
            ))
        }
        w => fail(i, format!("expected an object, found `{w}`")),
    }
}

/// primitive = ( "sphere" | "box" | "plane" | "cylinder" | "cone" | "torus" | "disc"
///           | "triangle" | "smooth_triangle" ) "{" expr { [ "," ] expr } { modifier } "}" ;
pub fn primitive(i: &str) -> R<'_, Object> {
    let (i, ()) = ws(i)?;
    let pos = Pos::of(i);
    let (r, w) = ident(i)?;
    let name = *PRIMITIVES
        .iter()
        .find(|p| **p == w)
        .ok_or_else(|| nom::Err::Error(PErr { at: i, msg: None }))?;
    let (mut r, _) = expect_sym(r, '{', &format!("after `{name}`"))?;
    let mut args = Vec::new();
    while starts_expr(r) {
        let (r2, e) = expr(r)?;
        args.push(e);
        r = opt(sym(',')).parse(r2)?.0;
    }
    let (r, mods) = modifiers(r, name)?;
    let (r, _) = expect_sym(r, '}', &format!("or a modifier of `{name}`"))?;
    Ok((
        r,
        Object {
            kind: ObjectKind::Primitive { name, args },
            pos,
            mods,
        },
    ))
}

/// union = ( "union" | "merge" ) "{" { object } { modifier } "}" ;
pub fn union(i: &str) -> R<'_, Object> {
    let (i, ()) = ws(i)?;
    let pos = Pos::of(i);
    let (r, w) = ident(i)?;
    let (mut r, _) = expect_sym(r, '{', &format!("after `{w}`"))?;
    let mut children = Vec::new();
    while let Some(c) = peek_word(r).filter(|c| is_object_start(c)) {
        let _ = c;
        let (r2, o) = object(r)?;
        children.push(o);
        r = r2;
    }
    let (r, mods) = modifiers(r, w)?;
    let (r, _) = expect_sym(r, '}', &format!("or an object or modifier in `{w}`"))?;
    Ok((
        r,
        Object {
            kind: ObjectKind::Union {
                merge: w == "merge",
                children,
            },
            pos,
            mods,
        },
    ))
}

/// mesh = "mesh" "{" { triangle | smooth_triangle } { modifier } "}" ;
pub fn mesh(i: &str) -> R<'_, Object> {
    let (i, ()) = ws(i)?;
    let pos = Pos::of(i);
    let (r, _) = kw("mesh")(i)?;
    let (mut r, _) = expect_sym(r, '{', "after `mesh`")?;
    let mut tris = Vec::new();
    while matches!(peek_word(r), Some("triangle" | "smooth_triangle")) {
        let (r2, t) = primitive(r)?;
        tris.push(t);
        r = r2;
    }
    let (r, mods) = modifiers(r, "mesh")?;
    let (r, _) = expect_sym(r, '}', "or a triangle or modifier in `mesh`")?;
    Ok((
        r,
        Object {
            kind: ObjectKind::Mesh(tris),
            pos,
            mods,
        },
    ))
}

/// mesh2 = "mesh2" "{" "vertex_vectors" list [ "normal_vectors" list ]
///         "face_indices" list [ "normal_indices" list ] { modifier } "}" ;
pub fn mesh2(i: &str) -> R<'_, Object> {
    let (i, ()) = ws(i)?;
    let pos = Pos::of(i);
    let (r, _) = kw("mesh2")(i)?;
    let (mut r, _) = expect_sym(r, '{', "after `mesh2`")?;
    let mut lists: [Option<Vec<Expr>>; 4] = [None, None, None, None];
    const NAMES: [&str; 4] = [
        "vertex_vectors",
        "normal_vectors",
        "face_indices",
        "normal_indices",
    ];
    loop {
        let Some(w) = peek_word(r) else { break };
        if let Some(k) = NAMES.iter().position(|n| *n == w) {
            let at = skip_ws_lenient(r);
            if lists[k].is_some() {
                return fail(at, format!("`{w}` is given twice in this mesh2"));
            }
            let (r2, _) = ident(r)?;
            let (r2, l) = list(r2, w)?;
            lists[k] = Some(l);
            r = r2;
        } else if matches!(w, "uv_vectors" | "uv_indices" | "texture_list") {
            let at = skip_ws_lenient(r);
            let (r2, _) = ident(r)?;
            let (r2, ()) = skip_braces(r2)?;
            let _ = r2;
            return fail(
                at,
                format!("`{w}` is not in spektral's POV subset; see grammar/pov.ebnf"),
            );
        } else {
            break;
        }
    }
    let [v, n, f, ni] = lists;
    let Some(v) = v else {
        return fail(skip_ws_lenient(r), "a mesh2 needs vertex_vectors");
    };
    let Some(f) = f else {
        return fail(skip_ws_lenient(r), "a mesh2 needs face_indices");
    };
    let (r, mods) = modifiers(r, "mesh2")?;
    let (r, _) = expect_sym(r, '}', "or a modifier in `mesh2`")?;
    Ok((
        r,
        Object {
            kind: ObjectKind::Mesh2 {
                vertices: v,
                normals: n.unwrap_or_default(),
                faces: f,
                normal_indices: ni.unwrap_or_default(),
            },
            pos,
            mods,
        },
    ))
}

/// list = "{" expr { "," expr } "}" ;   (the first expr is the count)
/// (after the list's keyword `w`, which names it in errors)
fn list<'a>(r: &'a str, w: &str) -> R<'a, Vec<Expr>> {
    let (mut r, _) = expect_sym(r, '{', &format!("after `{w}`"))?;
    let mut items = Vec::new();
    loop {
        if let Ok((r2, _)) = sym('}')(r) {
            return Ok((r2, items));
        }
        let (r2, e) = required_expr(r, &format!("in `{w}`"))?;
        items.push(e);
        r = r2;
        if let Ok((r2, _)) = sym(',')(r) {
            r = r2;
        } else {
            let (r2, _) = expect_sym(r, '}', &format!("or `,` in `{w}`"))?;
            return Ok((r2, items));
        }
    }
}

/// light_source = "light_source" "{" expr [ "," ] colour { modifier } "}" ;
pub fn light_source(i: &str) -> R<'_, Object> {
    let (i, ()) = ws(i)?;
    let pos = Pos::of(i);
    let (r, _) = kw("light_source")(i)?;
    let (r, _) = expect_sym(r, '{', "after `light_source`")?;
    let (r, position) = required_expr(r, "(the light's position)")?;
    let (r, _) = opt(sym(',')).parse(r)?;
    let mut mods = Vec::new();
    let at = skip_ws_lenient(r);
    let r = if starts_expr(r)
        || matches!(
            peek_word(r),
            Some("color" | "colour" | "rgb" | "rgbf" | "rgbt" | "rgbft")
        ) {
        let (r2, c) = expr(r)?;
        mods.push(Prop {
            name: "color".into(),
            pos: Pos::of(at),
            value: PropValue::Expr(c),
        });
        r2
    } else {
        r
    };
    let (r, mut more) = modifiers(r, "light_source")?;
    mods.append(&mut more);
    let (r, _) = expect_sym(r, '}', "or a modifier of `light_source`")?;
    Ok((
        r,
        Object {
            kind: ObjectKind::Light { position },
            pos,
            mods,
        },
    ))
}

/// object_ref = "object" "{" ident { modifier } "}" ;
pub fn object_ref(i: &str) -> R<'_, Object> {
    let (i, ()) = ws(i)?;
    let pos = Pos::of(i);
    let (r, _) = kw("object")(i)?;
    let (r, _) = expect_sym(r, '{', "after `object`")?;
    let (r, kind) = match ident(r) {
        Ok((r2, w)) if !is_keyword(w) => (r2, ObjectKind::Ident(w.to_string())),
        Ok((_, w)) if is_object_start(w) => {
            // `object { sphere { ... } modifiers }` wraps an object.
            let (r2, o) = object(r)?;
            (
                r2,
                ObjectKind::Union {
                    merge: false,
                    children: vec![o],
                },
            )
        }
        _ => {
            let at = skip_ws_lenient(r);
            return fail(
                at,
                format!(
                    "expected the name of a declared object, found {}",
                    found(at)
                ),
            );
        }
    };
    let (r, mods) = modifiers(r, "object")?;
    let (r, _) = expect_sym(r, '}', "or a modifier of `object`")?;
    Ok((r, Object { kind, pos, mods }))
}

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
