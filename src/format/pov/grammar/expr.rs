//! Expressions: operators by precedence, vectors, function calls and colours (the
//! `expr` … `colour` rules of grammar/pov.ebnf).

use super::*;

pub(super) fn is_keyword(w: &str) -> bool {
    KEYWORDS.contains(&w) || UNSUPPORTED_OBJECTS.contains(&w)
}

/// True if the input (after white space) can start an expression.
pub(super) fn starts_expr(i: &str) -> bool {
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
pub(super) fn cut_expr<'a>(i: &'a str, p: fn(&'a str) -> R<'a, Expr>, after: &str) -> R<'a, Expr> {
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
