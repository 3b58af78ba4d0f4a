//! POV-Ray's lexemes (rule `ws`, `ident`, `number`, `string` of grammar/pov.ebnf): a file's
//! text becomes a vector of tokens once, so that `#while` loops and macro calls replay
//! tokens by index instead of re-reading text.

use super::ast::Pos;
use crate::diag::Diagnostic;

#[derive(Clone, Debug, PartialEq)]
pub enum Tok {
    Num(f64),
    Str(String),
    /// A word: keyword or identifier.
    Word(String),
    /// `#declare`, `#if`, ...: the word after `#` (white space between is allowed).
    Directive(String),
    /// One-character symbols: { } ( ) [ ] < > , ; + - * / = ! ? : & | .
    Sym(char),
    /// `<=`, `>=`, `!=`.
    Op(&'static str),
}

#[derive(Clone, Debug, PartialEq)]
pub struct Token {
    pub tok: Tok,
    pub pos: Pos,
}

/// Tokenizes `text`; positions are `base` + byte offset. Errors (an unclosed comment or
/// string, a stray character) are located by `err`.
pub fn tokenize(
    text: &str,
    base: usize,
    err: &dyn Fn(Pos, String) -> Diagnostic,
) -> Result<Vec<Token>, Diagnostic> {
    let b = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    let pos = |i: usize| Pos(base + i);
    while i < b.len() {
        let c = b[i];
        if c.is_ascii_whitespace() || c == 0x1a {
            i += 1;
            continue;
        }
        if c == b'/' && b.get(i + 1) == Some(&b'/') {
            while i < b.len() && b[i] != b'\n' {
                i += 1;
            }
            continue;
        }
        if c == b'/' && b.get(i + 1) == Some(&b'*') {
            // Block comments nest, as in POV-Ray.
            let start = i;
            let mut depth = 0usize;
            loop {
                if i >= b.len() {
                    return Err(err(
                        pos(start),
                        "this comment is never closed (`*/`)".into(),
                    ));
                }
                if b[i] == b'/' && b.get(i + 1) == Some(&b'*') {
                    depth += 1;
                    i += 2;
                } else if b[i] == b'*' && b.get(i + 1) == Some(&b'/') {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    i += 1;
                }
            }
            continue;
        }
        let start = i;
        if c.is_ascii_digit() || (c == b'.' && b.get(i + 1).is_some_and(|d| d.is_ascii_digit())) {
            while i < b.len() && b[i].is_ascii_digit() {
                i += 1;
            }
            if i < b.len()
                && b[i] == b'.'
                && !b
                    .get(i + 1)
                    .is_some_and(|d| d.is_ascii_alphabetic() && *d != b'e' && *d != b'E')
            {
                i += 1;
                while i < b.len() && b[i].is_ascii_digit() {
                    i += 1;
                }
            }
            if i < b.len() && (b[i] == b'e' || b[i] == b'E') {
                let mut j = i + 1;
                if j < b.len() && (b[j] == b'+' || b[j] == b'-') {
                    j += 1;
                }
                if j < b.len() && b[j].is_ascii_digit() {
                    i = j;
                    while i < b.len() && b[i].is_ascii_digit() {
                        i += 1;
                    }
                }
            }
            let v: f64 = text[start..i]
                .parse()
                .map_err(|_| err(pos(start), format!("bad number `{}`", &text[start..i])))?;
            out.push(Token {
                tok: Tok::Num(v),
                pos: pos(start),
            });
            continue;
        }
        if c.is_ascii_alphabetic() || c == b'_' {
            while i < b.len() && (b[i].is_ascii_alphanumeric() || b[i] == b'_') {
                i += 1;
            }
            out.push(Token {
                tok: Tok::Word(text[start..i].to_string()),
                pos: pos(start),
            });
            continue;
        }
        if c == b'#' {
            i += 1;
            while i < b.len() && (b[i] == b' ' || b[i] == b'\t') {
                i += 1;
            }
            let w = i;
            while i < b.len() && (b[i].is_ascii_alphanumeric() || b[i] == b'_') {
                i += 1;
            }
            if w == i {
                return Err(err(
                    pos(start),
                    "`#` must be followed by a directive name (#declare, #if, ...)".into(),
                ));
            }
            out.push(Token {
                tok: Tok::Directive(text[w..i].to_string()),
                pos: pos(start),
            });
            continue;
        }
        if c == b'"' {
            i += 1;
            let mut s = String::new();
            loop {
                if i >= b.len() {
                    return Err(err(pos(start), "this string is never closed (`\"`)".into()));
                }
                let ch = text[i..].chars().next().unwrap();
                if ch == '"' {
                    i += 1;
                    break;
                }
                if ch == '\\' && i + 1 < b.len() {
                    let n = text[i + 1..].chars().next().unwrap();
                    // POV-Ray's escapes; `\\` is a backslash (Windows paths are written so).
                    let c = match n {
                        'n' => '\n',
                        't' => '\t',
                        'r' => '\r',
                        'a' | 'b' | 'f' | 'v' => ' ',
                        '"' => '"',
                        '\\' => '\\',
                        '\'' => '\'',
                        other => {
                            s.push('\\');
                            other
                        }
                    };
                    s.push(c);
                    i += 1 + n.len_utf8();
                    continue;
                }
                s.push(ch);
                i += ch.len_utf8();
            }
            out.push(Token {
                tok: Tok::Str(s),
                pos: pos(start),
            });
            continue;
        }
        let two = |a: u8, bb: u8| c == a && b.get(i + 1) == Some(&bb);
        if two(b'<', b'=') || two(b'>', b'=') || two(b'!', b'=') {
            let op = match c {
                b'<' => "<=",
                b'>' => ">=",
                _ => "!=",
            };
            out.push(Token {
                tok: Tok::Op(op),
                pos: pos(start),
            });
            i += 2;
            continue;
        }
        if b"{}()[]<>,;+-*/=!?:&|.".contains(&c) {
            out.push(Token {
                tok: Tok::Sym(c as char),
                pos: pos(start),
            });
            i += 1;
            continue;
        }
        let ch = text[i..].chars().next().unwrap();
        return Err(err(pos(start), format!("unexpected character `{ch}`")));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn toks(s: &str) -> Vec<Tok> {
        tokenize(s, 0, &|_, m| Diagnostic::new(m))
            .unwrap()
            .into_iter()
            .map(|t| t.tok)
            .collect()
    }

    #[test]
    fn lexemes() {
        assert_eq!(
            toks("#declare A=.5e1;// c\n/* a /* nested */ */ <1,2> =b.x \"q\\\"\" # end <= 1.x"),
            vec![
                Tok::Directive("declare".into()),
                Tok::Word("A".into()),
                Tok::Sym('='),
                Tok::Num(5.0),
                Tok::Sym(';'),
                Tok::Sym('<'),
                Tok::Num(1.0),
                Tok::Sym(','),
                Tok::Num(2.0),
                Tok::Sym('>'),
                Tok::Sym('='),
                Tok::Word("b".into()),
                Tok::Sym('.'),
                Tok::Word("x".into()),
                Tok::Str("q\"".into()),
                Tok::Directive("end".into()),
                Tok::Op("<="),
                Tok::Num(1.0),
                Tok::Sym('.'),
                Tok::Word("x".into()),
            ]
        );
    }

    #[test]
    fn unclosed_comment_is_an_error() {
        assert!(tokenize("/* /* */", 0, &|_, m| Diagnostic::new(m)).is_err());
    }
}
