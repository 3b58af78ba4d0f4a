//! Expressions (rules `expr` … `primary`, `call`, `colour` of grammar/pov.ebnf), evaluated as
//! they are read: floats, vectors of 2 to 5 components (colours are 5-vectors r, g, b,
//! filter, transmit), strings, arrays, and names of declared objects and textures. The
//! built-in functions are POV-Ray's (float, vector and string functions, `rand`/`seed` with
//! POV-Ray's generator, so random placements match POV-Ray's).

use super::*;
use crate::format::pov::lex::Tok;

/// An evaluated value.
#[derive(Clone)]
pub enum Val {
    F(f64),
    V(Vec<f64>),
    S(String),
    /// Shared until written (`array.rs`).
    Arr(Rc<Array>),
    /// A declared object, texture, pigment, ...: the name it is emitted under and its kind.
    Decl {
        name: String,
        kind: &'static str,
    },
    Macro(Rc<Macro>),
    /// A user function: its parameters and body tokens; `None` body: a built-in
    /// (`internal(N)`) or pattern function, which only isosurfaces and patterns use.
    Func(Rc<Function>),
    /// A declared `color_map`: its entries.
    Map(Rc<Vec<(f64, Block)>>),
}

pub struct Function {
    pub params: Vec<String>,
    pub body: Option<Arc<Vec<Token>>>,
    pub pos: Pos,
    /// The body compiled where it was declared (`function.rs`), or why it could not be.
    pub compiled: std::result::Result<Arc<crate::pattern::function::Function>, Diagnostic>,
    /// A pigment function's colour (`function { pigment { … } }`), whose channels a call
    /// reads (`F(x, y, z).red`); `compiled` is then its grey.
    pub colour: Option<Arc<crate::pattern::colour::ColourFn>>,
    /// Warnings given where the function is first used (a pattern function of a pattern
    /// spektral renders as its average).
    pub deferred: Vec<Diagnostic>,
}

pub use super::array::Array;

impl Val {
    pub fn kind(&self) -> &'static str {
        match self {
            Val::F(_) => "float",
            Val::V(_) => "vector or colour",
            Val::S(_) => "string",
            Val::Arr(_) => "array",
            Val::Decl { kind, .. } => kind,
            Val::Macro(_) => "macro",
            Val::Func(_) => "function",
            Val::Map(_) => "color_map",
        }
    }
}

/// The most components of a vector where a long one is allowed (a `matrix`, or the 816
/// coefficients of a `poly` of order 15).
const MAX_LONG_VECTOR: usize = 816;

const COLOR_KWS: &[&str] = &[
    "color", "colour", "rgb", "rgbf", "rgbt", "rgbft", "srgb", "srgbf", "srgbt", "srgbft",
];

/// Words that begin an expression whatever is declared.
pub fn starts_expr_word(w: &str) -> bool {
    COLOR_KWS.contains(&w)
        || FLOAT_CONSTANTS.contains(&w)
        || FUNCTIONS.contains(&w)
        || matches!(w, "x" | "y" | "z" | "t" | "u" | "v")
        // A colour may start with its components: `pigment { red 1 green 0.5 }`.
        || COLOUR_COMPONENTS.contains(&w)
}

/// The component keywords that begin a colour without `color` (not `filter`/`transmit`,
/// which follow a value in `image_map` and elsewhere).
const COLOUR_COMPONENTS: &[&str] = &["red", "green", "blue"];

const FLOAT_CONSTANTS: &[&str] = &[
    "pi",
    "tau",
    "true",
    "false",
    "yes",
    "no",
    "on",
    "off",
    "clock",
    "clock_delta",
    "clock_on",
    "initial_clock",
    "final_clock",
    "initial_frame",
    "final_frame",
    "frame_number",
    "image_width",
    "image_height",
    "version",
    "now",
    "input_file_name",
];

const FUNCTIONS: &[&str] = &[
    "abs",
    "acos",
    "acosh",
    "asin",
    "asinh",
    "atan",
    "atanh",
    "atan2",
    "ceil",
    "cos",
    "cosh",
    "defined",
    "degrees",
    "dimensions",
    "dimension_size",
    "div",
    "exp",
    "floor",
    "int",
    "ln",
    "log",
    "max",
    "min",
    "mod",
    "pow",
    "radians",
    "rand",
    "seed",
    "select",
    "sin",
    "sinh",
    "sqrt",
    "tan",
    "tanh",
    "vdot",
    "vlength",
    "strlen",
    "strcmp",
    "val",
    "asc",
    "file_exists",
    "bitwise_and",
    "bitwise_or",
    "bitwise_xor",
    "vaxis_rotate",
    "vcross",
    "vnormalize",
    "vrotate",
    "concat",
    "chr",
    "str",
    "substr",
    "strupr",
    "strlwr",
    "vstr",
    "datetime",
    "min_extent",
    "max_extent",
    "trace",
    "inside",
    "vturbulence",
    "prod",
    "sum",
];

fn num_of(v: &Val) -> Option<Vec<f64>> {
    match v {
        Val::F(f) => Some(vec![*f]),
        Val::V(v) => Some(v.clone()),
        _ => None,
    }
}

impl Interp {
    /// Does the next token begin an expression?
    pub fn starts_expr(&mut self) -> Result<bool> {
        Ok(match self.peek()? {
            Some(t) => match &t.tok {
                Tok::Num(_) | Tok::Str(_) => true,
                Tok::Sym(c) => matches!(c, '<' | '(' | '-' | '+' | '!'),
                Tok::Word(w) => {
                    starts_expr_word(w)
                        || (self.colors_inc
                            && !self.is_declared(w)
                            && crate::format::pov::colors::lookup(w).is_some())
                        || matches!(
                            self.lookup(w),
                            Some(Val::F(_) | Val::V(_) | Val::S(_) | Val::Arr(_) | Val::Func(_))
                        )
                }
                _ => false,
            },
            None => false,
        })
    }

    pub fn float_expr(&mut self) -> Result<f64> {
        let p = self.here()?;
        match self.expr()? {
            Val::F(f) => Ok(f),
            Val::V(v) => Ok(v[0]),
            other => Err(self.err(p, format!("expected a float, found a {}", other.kind()))),
        }
    }

    /// A string: a literal, a string identifier or a string function.
    pub fn string_expr(&mut self) -> Result<String> {
        let p = self.here()?;
        match self.expr()? {
            Val::S(s) => Ok(s),
            other => Err(self.err(p, format!("expected a string, found a {}", other.kind()))),
        }
    }

    /// Any value an argument or `#declare` may take: an expression, or a declared name of
    /// any kind.
    pub fn value(&mut self) -> Result<Val> {
        if let Some(w) = self.peek_word()? {
            if let Some(v @ (Val::Decl { .. } | Val::Func(_))) = self.lookup(&w).cloned() {
                let t = self.next()?.unwrap();
                if matches!(v, Val::Func(_)) && self.cont_is('(')? {
                    self.unread(t);
                    return self.expr();
                }
                return Ok(v);
            }
            if matches!(self.lookup(&w), Some(Val::Arr(_))) {
                return self.expr();
            }
        }
        self.expr()
    }

    pub fn expr(&mut self) -> Result<Val> {
        let p = self.here()?;
        self.enter(p)?;
        let r = self.ternary(false);
        self.leave();
        r
    }

    /// `in_vector`: inside `< >`, where `>` closes the vector rather than compares.
    fn ternary(&mut self, in_vector: bool) -> Result<Val> {
        let c = self.or(in_vector)?;
        if self.cont_is('?')? {
            let p = self.next()?.unwrap().pos;
            let a = self.ternary(in_vector)?;
            self.expect_sym(':', "in `cond ? a : b`")?;
            let b = self.ternary(in_vector)?;
            let Val::F(c) = c else {
                return Err(self.err(p, "the condition of `? :` must be a float"));
            };
            return Ok(if c != 0.0 { a } else { b });
        }
        Ok(c)
    }

    fn or(&mut self, iv: bool) -> Result<Val> {
        let mut a = self.and(iv)?;
        while self.cont_is('|')? {
            let p = self.next()?.unwrap().pos;
            let b = self.and(iv)?;
            let (x, y) = (self.truth(&a, p)?, self.truth(&b, p)?);
            a = Val::F((x || y) as u8 as f64);
        }
        Ok(a)
    }

    fn and(&mut self, iv: bool) -> Result<Val> {
        let mut a = self.cmp(iv)?;
        while self.cont_is('&')? {
            let p = self.next()?.unwrap().pos;
            let b = self.cmp(iv)?;
            let (x, y) = (self.truth(&a, p)?, self.truth(&b, p)?);
            a = Val::F((x && y) as u8 as f64);
        }
        Ok(a)
    }

    fn truth(&self, v: &Val, p: Pos) -> Result<bool> {
        match v {
            Val::F(f) => Ok(f.abs() > 1e-10),
            _ => Err(self.err(
                p,
                format!("a logical operator needs floats, found a {}", v.kind()),
            )),
        }
    }

    fn cmp(&mut self, iv: bool) -> Result<Val> {
        let mut a = self.add(iv)?;
        loop {
            // `box { <a> <b> }`: after a vector, `<` starts the next one.
            let vector = matches!(a, Val::V(_));
            let op = match self.peek_cont()? {
                Some(Tok::Sym('<')) if !vector && !self.no_less => "<",
                Some(Tok::Sym('>')) if !iv => ">",
                Some(Tok::Sym('=')) => "=",
                Some(Tok::Op(o)) => o,
                _ => return Ok(a),
            };
            let p = self.next()?.unwrap().pos;
            let b = self.add(iv)?;
            // POV-Ray compares strings too, by their characters.
            if let (Val::S(x), Val::S(y)) = (&a, &b) {
                let r = match op {
                    "<" => x < y,
                    ">" => x > y,
                    "=" => x == y,
                    "<=" => x <= y,
                    ">=" => x >= y,
                    _ => x != y,
                };
                a = Val::F(r as u8 as f64);
                continue;
            }
            let (Val::F(x), Val::F(y)) = (&a, &b) else {
                // POV compares vectors by their first component only in some builds; here
                // a comparison of vectors is an error rather than a guess.
                return Err(self.err(
                    p,
                    format!(
                        "`{op}` compares two floats or two strings, found a {} and a {}",
                        a.kind(),
                        b.kind()
                    ),
                ));
            };
            let (x, y) = (*x, *y);
            let r = match op {
                "<" => x < y,
                ">" => x > y,
                "=" => (x - y).abs() < 1e-10,
                "<=" => x <= y,
                ">=" => x >= y,
                _ => (x - y).abs() >= 1e-10,
            };
            a = Val::F(r as u8 as f64);
        }
    }

    fn add(&mut self, iv: bool) -> Result<Val> {
        let mut a = self.mul(iv)?;
        loop {
            let op = match self.peek_cont()? {
                Some(Tok::Sym(c @ ('+' | '-'))) => c,
                _ => return Ok(a),
            };
            let p = self.next()?.unwrap().pos;
            let b = self.mul(iv)?;
            a = self.arith(op, a, b, p)?;
        }
    }

    fn mul(&mut self, iv: bool) -> Result<Val> {
        let mut a = self.unary(iv)?;
        loop {
            let op = match self.peek_cont()? {
                Some(Tok::Sym(c @ ('*' | '/'))) => c,
                _ => return Ok(a),
            };
            let p = self.next()?.unwrap().pos;
            let b = self.unary(iv)?;
            a = self.arith(op, a, b, p)?;
        }
    }

    fn arith(&self, op: char, a: Val, b: Val, p: Pos) -> Result<Val> {
        if op == '/' {
            let zero = match &b {
                Val::F(y) => *y == 0.0,
                Val::V(v) => v.contains(&0.0),
                _ => false,
            };
            if zero {
                return Err(self.err(p, "division by zero"));
            }
        }
        let f = |x: f64, y: f64| match op {
            '+' => x + y,
            '-' => x - y,
            '*' => x * y,
            _ => x / y,
        };
        Ok(match (a, b) {
            (Val::F(x), Val::F(y)) => Val::F(f(x, y)),
            (Val::V(v), Val::F(y)) => Val::V(v.iter().map(|&x| f(x, y)).collect()),
            (Val::F(x), Val::V(w)) => Val::V(w.iter().map(|&y| f(x, y)).collect()),
            (Val::V(v), Val::V(w)) => {
                let n = v.len().max(w.len());
                Val::V(
                    (0..n)
                        .map(|k| f(*v.get(k).unwrap_or(&0.0), *w.get(k).unwrap_or(&0.0)))
                        .collect(),
                )
            }
            (Val::S(s), Val::S(t)) if op == '+' => {
                self.string_fits(p, s.len() + t.len())?;
                Val::S(s + &t)
            }
            (a, b) => {
                return Err(self.err(
                    p,
                    format!(
                        "`{op}` needs numbers, found a {} and a {}",
                        a.kind(),
                        b.kind()
                    ),
                ));
            }
        })
    }

    fn unary(&mut self, iv: bool) -> Result<Val> {
        let p = self.here()?;
        if self.eat_sym('-')? {
            let v = self.unary(iv)?;
            return match v {
                Val::F(f) => Ok(Val::F(-f)),
                Val::V(v) => Ok(Val::V(v.iter().map(|x| -x).collect())),
                o => Err(self.err(p, format!("cannot negate a {}", o.kind()))),
            };
        }
        if self.eat_sym('+')? {
            return self.unary(iv);
        }
        if self.eat_sym('!')? {
            let v = self.unary(iv)?;
            let t = self.truth(&v, p)?;
            return Ok(Val::F((!t) as u8 as f64));
        }
        let v = self.primary()?;
        self.postfix(v)
    }

    /// `.x`, `.red`, ... after a value.
    fn postfix(&mut self, mut v: Val) -> Result<Val> {
        while self.cont_is('.')? {
            let p = self.next()?.unwrap().pos;
            let c = match self.next()? {
                Some(Token {
                    tok: Tok::Word(w), ..
                }) => w,
                _ => return Err(self.err(p, "expected a component name after `.`")),
            };
            let k = match c.as_str() {
                "x" | "red" | "u" => 0,
                "y" | "green" | "v" => 1,
                "z" | "blue" => 2,
                "t" | "filter" => 3,
                "transmit" => 4,
                "gray" | "grey" => {
                    let n = num_of(&v).unwrap_or_default();
                    let g = |k: usize| n.get(k).copied().unwrap_or(0.0);
                    v = Val::F(0.297 * g(0) + 0.589 * g(1) + 0.114 * g(2));
                    continue;
                }
                _ => {
                    return Err(self.err(p, format!("unknown component `.{c}`")).with_hint(
                        "components are .x .y .z (.u .v .t) or .red .green .blue .filter .transmit .gray",
                    ));
                }
            };
            v = match v {
                Val::V(w) => Val::F(*w.get(k).unwrap_or(&0.0)),
                Val::F(f) => Val::F(f),
                o => return Err(self.err(p, format!("`.{c}` of a {}", o.kind()))),
            };
        }
        Ok(v)
    }

    fn primary(&mut self) -> Result<Val> {
        let t = self.need("where a value was expected")?;
        let p = t.pos;
        match t.tok {
            Tok::Num(v) => Ok(Val::F(v)),
            Tok::Str(s) => Ok(Val::S(s)),
            Tok::Sym('(') => {
                // Inside parentheses `<` compares again.
                let no_less = std::mem::replace(&mut self.no_less, false);
                let v = self.expr();
                self.no_less = no_less;
                let v = v?;
                self.expect_sym(')', "to close `(`")?;
                Ok(v)
            }
            Tok::Sym('<') => {
                let mut comps = Vec::new();
                loop {
                    let cp = self.here()?;
                    self.enter(cp)?;
                    let c = self.ternary(true);
                    self.leave();
                    match c? {
                        Val::F(f) => comps.push(f),
                        o => {
                            return Err(self.err(
                                cp,
                                format!("a vector component must be a float, found a {}", o.kind()),
                            ));
                        }
                    }
                    // Commas between components are optional in POV-Ray: < -1 0 0 >, and
                    // one may end the list: <1, 0, 0,>.
                    if self.eat_sym(',')? {
                        if self.eat_sym('>')? {
                            break;
                        }
                        continue;
                    }
                    if !self.peek_sym('>')? && self.starts_expr()? {
                        continue;
                    }
                    self.expect_sym('>', "or `,` in a vector")?;
                    break;
                }
                if comps.len() > 5 && !(self.long_vector && comps.len() <= MAX_LONG_VECTOR) {
                    return Err(self.err(
                        p,
                        format!(
                            "a vector has at most 5 components, this one has {}",
                            comps.len()
                        ),
                    ));
                }
                Ok(if comps.len() == 1 {
                    Val::F(comps[0])
                } else {
                    Val::V(comps)
                })
            }
            Tok::Word(w) => self.word_value(&w, p),
            other => {
                let f = describe(&other);
                Err(self.err(p, format!("expected a value, found {f}")))
            }
        }
    }

    /// The value of a constant word (`clock`, `version`, ...): no tokens are read.
    pub(super) fn constant_value(&mut self, w: &str, p: Pos) -> Result<Val> {
        self.word_value(w, p)
    }

    fn word_value(&mut self, w: &str, p: Pos) -> Result<Val> {
        if let Some(v) = self.lookup(w).cloned() {
            return match v {
                Val::Arr(a) => {
                    if !self.cont_is('[')? {
                        return Ok(Val::Arr(a));
                    }
                    let idx = self.array_indices()?;
                    match a.get(&idx) {
                        Some(Some(v)) => Ok(v.clone()),
                        Some(None) => {
                            Err(self.err(p, format!("element {idx:?} of `{w}` was never set")))
                        }
                        None => Err(self.err(
                            p,
                            format!("index {idx:?} is outside `{w}` (dimensions {:?})", a.dims),
                        )),
                    }
                }
                Val::Func(f) => self.call_user(&f, w, p),
                v => Ok(v),
            };
        }
        if COLOR_KWS.contains(&w) {
            return self.colour_rest(w, p);
        }
        if COLOUR_COMPONENTS.contains(&w) {
            // `red 1 green 0.5` is `color red 1 green 0.5`.
            self.unread(Token {
                tok: Tok::Word(w.to_string()),
                pos: p,
            });
            return self.colour_rest("color", p);
        }
        Ok(match w {
            "x" => Val::V(vec![1.0, 0.0, 0.0]),
            "y" => Val::V(vec![0.0, 1.0, 0.0]),
            "z" => Val::V(vec![0.0, 0.0, 1.0]),
            "t" => Val::V(vec![0.0, 0.0, 0.0, 1.0]),
            "u" => Val::V(vec![1.0, 0.0]),
            "v" => Val::V(vec![0.0, 1.0]),
            "pi" => Val::F(std::f64::consts::PI),
            "tau" => Val::F(std::f64::consts::TAU),
            "true" | "yes" | "on" => Val::F(1.0),
            "false" | "no" | "off" => Val::F(0.0),
            "version" => Val::F(self.version),
            "clock" | "initial_clock" | "clock_delta" | "clock_on" | "initial_frame"
            | "final_frame" | "frame_number" | "final_clock" | "now" => Val::F(match w {
                "final_clock" => 1.0,
                "clock_delta" | "initial_frame" | "final_frame" | "frame_number" => 1.0,
                _ => 0.0,
            }),
            "input_file_name" => Val::S(
                self.src
                    .files
                    .first()
                    .and_then(|f| f.path.file_name())
                    .map_or(String::new(), |n| n.to_string_lossy().into_owned()),
            ),
            _ if FUNCTIONS.contains(&w) => return self.call(w, p),
            _ => {
                if super::block::is_reserved(w) {
                    return Err(self.err(p, format!("expected a value, found the keyword `{w}`")));
                }
                if self.colors_inc {
                    if let Some(c) = crate::format::pov::colors::lookup(w) {
                        return Ok(Val::V(c.to_vec()));
                    }
                }
                let hint = if crate::format::pov::colors::lookup(w).is_some() {
                    format!("`{w}` is defined in colors.inc: add #include \"colors.inc\"")
                } else {
                    format!("declare it first, e.g. #declare {w} = 1;")
                };
                return Err(self
                    .err(p, format!("undefined identifier `{w}`"))
                    .with_hint(hint));
            }
        })
    }

    /// `rgb <..>`, `color Red filter 0.5`, `color red 1 green 0.5`: a 5-vector.
    fn colour_rest(&mut self, kw: &str, p: Pos) -> Result<Val> {
        let mut kw = kw.to_string();
        if kw == "color" || kw == "colour" {
            if let Some(w) = self.peek_word()? {
                if COLOR_KWS[2..].contains(&w.as_str()) {
                    self.next()?;
                    kw = w;
                }
            }
        }
        let srgb = kw.starts_with("srgb");
        let base = kw.trim_start_matches('s');
        let mut c = [0.0; 5];
        let has_value = self.starts_expr()?
            && !matches!(
                self.peek_word()?.as_deref(),
                Some("red" | "green" | "blue" | "filter" | "transmit" | "gray")
            );
        if has_value {
            let vp = self.here()?;
            let v = self.add(false)?;
            let idx: &[usize] = match base {
                "rgb" => &[0, 1, 2],
                "rgbf" => &[0, 1, 2, 3],
                "rgbt" => &[0, 1, 2, 4],
                "rgbft" => &[0, 1, 2, 3, 4],
                _ => &[0, 1, 2, 3, 4],
            };
            match v {
                Val::F(f) => {
                    for &k in idx {
                        c[k] = f;
                    }
                }
                Val::V(v) => {
                    for (j, &k) in idx.iter().enumerate() {
                        c[k] = *v.get(j).unwrap_or(&0.0);
                    }
                }
                o => return Err(self.err(vp, format!("expected a colour, found a {}", o.kind()))),
            }
        } else if kw != "color" && kw != "colour" {
            return Err(self.err(p, format!("`{kw}` needs a value")));
        }
        if srgb {
            for v in &mut c[..3] {
                *v = if *v <= 0.04045 {
                    *v / 12.92
                } else {
                    ((*v + 0.055) / 1.055).powf(2.4)
                };
            }
        }
        while let Some(w) = self.peek_word()? {
            let k = match w.as_str() {
                "red" => 0,
                "green" => 1,
                "blue" => 2,
                "filter" => 3,
                "transmit" => 4,
                _ => break,
            };
            self.next()?;
            c[k] = self.float_expr()?;
        }
        Ok(Val::V(c.to_vec()))
    }

    fn args(&mut self, name: &str) -> Result<Vec<(Val, Pos)>> {
        self.expect_sym('(', &format!("after `{name}`"))?;
        let mut out = Vec::new();
        if self.eat_sym(')')? {
            return Ok(out);
        }
        loop {
            let p = self.here()?;
            out.push((self.value()?, p));
            if self.eat_sym(',')? {
                continue;
            }
            self.expect_sym(')', &format!("or `,` in the arguments of `{name}`"))?;
            return Ok(out);
        }
    }

    fn call_user(&mut self, f: &Rc<Function>, name: &str, p: Pos) -> Result<Val> {
        if !self.cont_is('(')? {
            return Ok(Val::Func(f.clone()));
        }
        let args = self.args(name)?;
        let mut xs = Vec::new();
        for (a, ap) in &args {
            match a {
                Val::F(v) => xs.push(*v),
                o => {
                    return Err(self.err(
                        *ap,
                        format!("a function argument must be a float, found a {}", o.kind()),
                    ));
                }
            }
        }
        if let Some(colour) = &f.colour {
            // A pigment function's call is its colour at the point.
            let at = |k: usize| xs.get(k).copied().unwrap_or(0.0);
            let c = colour.at(glam::DVec3::new(at(0), at(1), at(2)));
            return Ok(Val::V(c.to_vec()));
        }
        if let Ok(c) = &f.compiled {
            let v = c.call(&xs);
            if v.is_finite() {
                return Ok(Val::F(v));
            }
            // Out of a function's domain (a log of 0, a mod by 0): the token evaluation
            // below says where; a built-in has none.
            if f.body.is_none() {
                return Err(self.err(
                    p,
                    format!("`{name}` gives {v} at these arguments, not a finite number"),
                ));
            }
        }
        let Some(body) = &f.body else {
            if let Err(e) = &f.compiled {
                return Err(e.clone());
            }
            return Err(self
                .err(p, format!("function `{name}` is a pattern or built-in function, which spektral evaluates only inside isosurfaces and patterns"))
                .with_hint("use a float expression here"));
        };
        let params = if f.params.is_empty() {
            vec!["x".into(), "y".into(), "z".into()]
        } else {
            f.params.clone()
        };
        Ok(Val::F(self.call_function(body, &params, &xs, p)?))
    }

    /// A built-in function call.
    fn call(&mut self, name: &str, p: Pos) -> Result<Val> {
        // Functions whose first argument is an identifier, not a value.
        match name {
            "defined" => {
                self.expect_sym('(', "after `defined`")?;
                let t = self.need("in defined()")?;
                let d = match &t.tok {
                    Tok::Word(w) => self.is_declared(w),
                    _ => false,
                };
                if self.peek_sym('[')? {
                    self.array_indices()?;
                }
                self.expect_sym(')', "to close defined()")?;
                return Ok(Val::F(d as u8 as f64));
            }
            "min_extent" | "max_extent" => {
                self.expect_sym('(', &format!("after `{name}`"))?;
                let ap = self.here()?;
                let v = self.value()?;
                self.expect_sym(')', &format!("to close {name}()"))?;
                let Val::Decl {
                    name: decl,
                    kind: "object",
                } = v
                else {
                    return Err(self.err(
                        ap,
                        format!("`{name}` takes a declared object, found a {}", v.kind()),
                    ));
                };
                let probe = crate::format::pov::probe::Probe::of(&mut self.probe, &self.src);
                let (lo, hi) = probe.bounding_box(&self.items, &self.src, &decl, ap)?;
                let c = if name == "min_extent" { lo } else { hi };
                return Ok(Val::V(vec![c.x, c.y, c.z]));
            }
            "trace" => return self.trace_call(),
            "inside" | "vturbulence" | "prod" | "sum" => {
                return Err(self
                    .err(
                        p,
                        format!("the function `{name}` is not in spektral's POV subset"),
                    )
                    .with_hint("it needs the object's geometry or a pattern at parse time"));
            }
            _ => {}
        }
        let args = self.args(name)?;
        let n = args.len();
        let want = |lo: usize, hi: usize, s: &Self| -> Result<()> {
            if n < lo || n > hi {
                let expect = if lo == hi {
                    format!("{lo} argument{}", if lo == 1 { "" } else { "s" })
                } else if hi == usize::MAX {
                    format!("at least {lo} arguments")
                } else {
                    format!("{lo} to {hi} arguments")
                };
                Err(s
                    .err(p, format!("`{name}` takes {expect}, found {n}"))
                    .with_hint("see the rule `call` in grammar/pov.ebnf"))
            } else {
                Ok(())
            }
        };
        let fl = |k: usize, s: &Self| -> Result<f64> {
            match &args[k].0 {
                Val::F(f) => Ok(*f),
                Val::V(v) => Ok(v[0]),
                o => Err(s.err(
                    args[k].1,
                    format!("`{name}` needs a float, found a {}", o.kind()),
                )),
            }
        };
        let vec3 = |k: usize, s: &Self| -> Result<[f64; 3]> {
            match &args[k].0 {
                Val::F(f) => Ok([*f; 3]),
                Val::V(v) => Ok([v[0], v[1], *v.get(2).unwrap_or(&0.0)]),
                o => Err(s.err(
                    args[k].1,
                    format!("`{name}` needs a vector, found a {}", o.kind()),
                )),
            }
        };
        let st = |k: usize, s: &Self| -> Result<String> {
            match &args[k].0 {
                Val::S(x) => Ok(x.clone()),
                o => Err(s.err(
                    args[k].1,
                    format!("`{name}` needs a string, found a {}", o.kind()),
                )),
            }
        };
        let v3 = |a: [f64; 3]| Val::V(a.to_vec());
        let f1 = |s: &Self, g: fn(f64) -> f64| -> Result<Val> {
            want(1, 1, s)?;
            Ok(Val::F(g(fl(0, s)?)))
        };
        let dom = |ok: bool, s: &Self| -> Result<()> {
            if ok {
                Ok(())
            } else {
                Err(s.err(p, format!("`{name}` of this value is undefined")))
            }
        };
        Ok(match name {
            "abs" => f1(self, f64::abs)?,
            "acos" => {
                want(1, 1, self)?;
                let x = fl(0, self)?;
                dom((-1.0..=1.0).contains(&x), self)?;
                Val::F(x.acos())
            }
            "asin" => {
                want(1, 1, self)?;
                let x = fl(0, self)?;
                dom((-1.0..=1.0).contains(&x), self)?;
                Val::F(x.asin())
            }
            "acosh" => f1(self, f64::acosh)?,
            "asinh" => f1(self, f64::asinh)?,
            "atanh" => f1(self, f64::atanh)?,
            "atan" => f1(self, f64::atan)?,
            "ceil" => f1(self, f64::ceil)?,
            "cos" => f1(self, f64::cos)?,
            "cosh" => f1(self, f64::cosh)?,
            "degrees" => f1(self, f64::to_degrees)?,
            "exp" => f1(self, f64::exp)?,
            "floor" => f1(self, f64::floor)?,
            "int" => f1(self, f64::trunc)?,
            "radians" => f1(self, f64::to_radians)?,
            "sin" => f1(self, f64::sin)?,
            "sinh" => f1(self, f64::sinh)?,
            "tan" => f1(self, f64::tan)?,
            "tanh" => f1(self, f64::tanh)?,
            "sqrt" => {
                want(1, 1, self)?;
                let x = fl(0, self)?;
                dom(x >= 0.0, self)?;
                Val::F(x.sqrt())
            }
            "ln" | "log" => {
                want(1, 1, self)?;
                let x = fl(0, self)?;
                dom(x > 0.0, self)?;
                Val::F(if name == "ln" { x.ln() } else { x.log10() })
            }
            "atan2" => {
                want(2, 2, self)?;
                Val::F(fl(0, self)?.atan2(fl(1, self)?))
            }
            "pow" => {
                want(2, 2, self)?;
                Val::F(fl(0, self)?.powf(fl(1, self)?))
            }
            "mod" | "div" => {
                want(2, 2, self)?;
                let (a, b) = (fl(0, self)?, fl(1, self)?);
                if b == 0.0 {
                    return Err(self.err(p, format!("`{name}` by zero")));
                }
                Val::F(if name == "mod" {
                    a % b
                } else {
                    (a / b).trunc()
                })
            }
            "min" | "max" => {
                want(1, usize::MAX, self)?;
                let mut r = fl(0, self)?;
                for k in 1..n {
                    let v = fl(k, self)?;
                    r = if name == "min" { r.min(v) } else { r.max(v) };
                }
                Val::F(r)
            }
            "select" => {
                want(3, 4, self)?;
                let c = fl(0, self)?;
                if n == 3 {
                    if c < 0.0 {
                        args[1].0.clone()
                    } else {
                        args[2].0.clone()
                    }
                } else if c < 0.0 {
                    args[1].0.clone()
                } else if c == 0.0 {
                    args[2].0.clone()
                } else {
                    args[3].0.clone()
                }
            }
            "bitwise_and" | "bitwise_or" | "bitwise_xor" => {
                want(2, usize::MAX, self)?;
                let mut r = fl(0, self)? as i64;
                for k in 1..n {
                    let v = fl(k, self)? as i64;
                    r = match name {
                        "bitwise_and" => r & v,
                        "bitwise_or" => r | v,
                        _ => r ^ v,
                    };
                }
                Val::F(r as f64)
            }
            "seed" => {
                want(1, 1, self)?;
                // POV-Ray: a new stream whose state starts at the seed (as a 32-bit integer);
                // the value is the stream's number.
                let s = fl(0, self)?;
                self.rng.push(s as i64 as u32);
                Val::F((self.rng.len() - 1) as f64)
            }
            "rand" => {
                want(1, 1, self)?;
                let k = fl(0, self)?;
                if !(k >= 0.0 && (k as usize) < self.rng.len()) {
                    return Err(self.err(p, "rand() of a number that seed() did not return"));
                }
                // POV-Ray's generator: a 32-bit linear congruence, state·1812433253 + 12345,
                // the new state divided by 2³² − 1.
                let s = &mut self.rng[k as usize];
                *s = s.wrapping_mul(1_812_433_253).wrapping_add(12_345);
                Val::F(*s as f64 / u32::MAX as f64)
            }
            "dimensions" | "dimension_size" => {
                let Val::Arr(a) = &args.first().map(|a| a.0.clone()).unwrap_or(Val::F(0.0)) else {
                    return Err(self.err(p, format!("`{name}` needs an array")));
                };
                if name == "dimensions" {
                    Val::F(a.dims.len() as f64)
                } else {
                    want(2, 2, self)?;
                    let d = fl(1, self)? as usize;
                    if d == 0 || d > a.dims.len() {
                        return Err(self.err(
                            p,
                            format!("the array has {} dimensions, not {d}", a.dims.len()),
                        ));
                    }
                    Val::F(a.dims[d - 1] as f64)
                }
            }
            "vdot" => {
                want(2, 2, self)?;
                let (a, b) = (vec3(0, self)?, vec3(1, self)?);
                Val::F(a[0] * b[0] + a[1] * b[1] + a[2] * b[2])
            }
            "vlength" => {
                want(1, 1, self)?;
                let a = vec3(0, self)?;
                Val::F((a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt())
            }
            "vcross" => {
                want(2, 2, self)?;
                let (a, b) = (vec3(0, self)?, vec3(1, self)?);
                v3([
                    a[1] * b[2] - a[2] * b[1],
                    a[2] * b[0] - a[0] * b[2],
                    a[0] * b[1] - a[1] * b[0],
                ])
            }
            "vnormalize" => {
                want(1, 1, self)?;
                let a = vec3(0, self)?;
                let l = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
                if l == 0.0 {
                    return Err(self.err(p, "vnormalize of a zero vector"));
                }
                v3([a[0] / l, a[1] / l, a[2] / l])
            }
            "vrotate" => {
                want(2, 2, self)?;
                let (a, r) = (vec3(0, self)?, vec3(1, self)?);
                v3(pov_rotate(a, r))
            }
            "vaxis_rotate" => {
                want(3, 3, self)?;
                let (a, ax, ang) = (vec3(0, self)?, vec3(1, self)?, fl(2, self)?);
                let axis = glam::DVec3::from(ax).normalize_or_zero();
                // The same sense as vrotate (POV-Ray: vaxis_rotate(z, y, 90) = x).
                let m = glam::DMat3::from_axis_angle(axis, ang.to_radians());
                v3((m * glam::DVec3::from(a)).to_array())
            }
            "strlen" => {
                want(1, 1, self)?;
                Val::F(st(0, self)?.chars().count() as f64)
            }
            "strcmp" => {
                want(2, 2, self)?;
                Val::F(match st(0, self)?.cmp(&st(1, self)?) {
                    std::cmp::Ordering::Less => -1.0,
                    std::cmp::Ordering::Equal => 0.0,
                    std::cmp::Ordering::Greater => 1.0,
                })
            }
            "val" => {
                want(1, 1, self)?;
                let s = st(0, self)?;
                Val::F(leading_number(&s))
            }
            "asc" => {
                want(1, 1, self)?;
                Val::F(st(0, self)?.chars().next().map_or(0.0, |c| c as u32 as f64))
            }
            "file_exists" => {
                want(1, 1, self)?;
                let s = st(0, self)?;
                Val::F(self.find_file(&s).is_some() as u8 as f64)
            }
            "concat" => {
                let mut s = String::new();
                for k in 0..n {
                    let part = st(k, self)?;
                    self.string_fits(p, s.len() + part.len())?;
                    s += &part;
                }
                Val::S(s)
            }
            "chr" => {
                want(1, 1, self)?;
                Val::S(char::from_u32(fl(0, self)? as u32).map_or(String::new(), |c| c.to_string()))
            }
            "str" => {
                want(3, 3, self)?;
                let (v, w, d) = (fl(0, self)?, fl(1, self)?, fl(2, self)?);
                self.str_format_fits(p, w, d)?;
                Val::S(pov_str(v, w, d))
            }
            "vstr" => {
                want(5, 5, self)?;
                let Val::V(v) = &args[1].0 else {
                    return Err(self.err(p, "`vstr` needs a vector"));
                };
                let k = (fl(0, self)? as usize).clamp(2, 5);
                let sep = st(2, self)?;
                let (w, d) = (fl(3, self)?, fl(4, self)?);
                self.str_format_fits(p, w, d)?;
                self.string_fits(p, sep.len().saturating_mul(k))?;
                let parts: Vec<String> = (0..k)
                    .map(|i| pov_str(*v.get(i).unwrap_or(&0.0), w, d))
                    .collect();
                Val::S(parts.join(&sep))
            }
            "substr" => {
                want(3, 3, self)?;
                let s: Vec<char> = st(0, self)?.chars().collect();
                let (a, l) = (fl(1, self)? as i64, fl(2, self)? as i64);
                if a < 1 || l < 0 || (a - 1 + l) as usize > s.len() {
                    return Err(self.err(p, "substr: the range is outside the string"));
                }
                Val::S(s[(a - 1) as usize..(a - 1 + l) as usize].iter().collect())
            }
            "strupr" | "strlwr" => {
                want(1, 1, self)?;
                let s = st(0, self)?;
                // A character's other case may take more bytes (ß → SS, ı → I).
                self.string_fits(p, s.len().saturating_mul(3))?;
                Val::S(if name == "strupr" {
                    s.to_uppercase()
                } else {
                    s.to_lowercase()
                })
            }
            "datetime" => Val::S(String::new()),
            _ => unreachable!("{name}"),
        })
    }
}

/// The widest `str`/`vstr` field and the most decimals they print.
const MAX_STR_DIGITS: f64 = 1024.0;

impl Interp {
    /// Refuses a string of `len` bytes longer than [`super::budget::MAX_STRING`], at `p`.
    fn string_fits(&self, p: Pos, len: usize) -> Result<()> {
        if len <= super::budget::MAX_STRING {
            return Ok(());
        }
        Err(self
            .err(
                p,
                format!(
                    "this string would be {len} bytes long, more than the {} spektral makes",
                    super::budget::MAX_STRING
                ),
            )
            .with_hint(
                "a string that doubles in a loop grows without end: check the loop's condition",
            ))
    }

    /// Refuses a `str`/`vstr` width or decimal count outside ±[`MAX_STR_DIGITS`].
    fn str_format_fits(&self, p: Pos, width: f64, decimals: f64) -> Result<()> {
        if width.abs() <= MAX_STR_DIGITS && decimals <= MAX_STR_DIGITS {
            return Ok(());
        }
        Err(self
            .err(p, format!("a string's width {width} and decimals {decimals}: each must lie within ±{MAX_STR_DIGITS}"))
            .with_hint("str(value, width, decimals): width 0 takes as many characters as needed, decimals -1 up to 6"))
    }
}

/// POV-Ray's `rotate <a, b, c>` of a point (about x, then y, then z, left-handed: a positive
/// angle turns y toward z about x, z toward x about y, x toward y about z).
pub fn pov_rotate(p: [f64; 3], r: [f64; 3]) -> [f64; 3] {
    let (mut x, mut y, mut z) = (p[0], p[1], p[2]);
    let (s, c) = r[0].to_radians().sin_cos();
    (y, z) = (y * c - z * s, y * s + z * c);
    let (s, c) = r[1].to_radians().sin_cos();
    (x, z) = (x * c + z * s, -x * s + z * c);
    let (s, c) = r[2].to_radians().sin_cos();
    (x, y) = (x * c - y * s, x * s + y * c);
    [x, y, z]
}

/// `str(value, width, decimals)`: C's printf with `%0W.Df`-like rules (width 0: as
/// needed; negative width: zero-padded; decimals < 0: as many as needed, up to 6).
fn pov_str(v: f64, w: f64, d: f64) -> String {
    let d = if d < 0.0 { 6 } else { d as usize };
    let s = format!("{v:.d$}");
    let w = w as i64;
    if w < 0 {
        let n = (-w) as usize;
        if s.len() < n {
            let (sign, digits) = if let Some(r) = s.strip_prefix('-') {
                ("-", r)
            } else {
                ("", s.as_str())
            };
            return format!("{sign}{}{digits}", "0".repeat(n - s.len()));
        }
        s
    } else {
        format!("{s:>width$}", width = w as usize)
    }
}

fn leading_number(s: &str) -> f64 {
    let s = s.trim();
    let mut end = 0;
    for k in (1..=s.len()).rev() {
        if s.is_char_boundary(k) && s[..k].parse::<f64>().is_ok() {
            end = k;
            break;
        }
    }
    s[..end].parse().unwrap_or(0.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotation_is_left_handed() {
        // rotate y*90 takes +z to +x in POV-Ray (left-handed), as the camera convention says.
        let q = pov_rotate([0.0, 0.0, 1.0], [0.0, 90.0, 0.0]);
        assert!((q[0] - 1.0).abs() < 1e-12 && q[2].abs() < 1e-12, "{q:?}");
        let q = pov_rotate([1.0, 0.0, 0.0], [0.0, 0.0, 90.0]);
        assert!((q[1] - 1.0).abs() < 1e-12, "{q:?}");
    }

    #[test]
    fn rand_and_rotations_are_povrays() {
        use crate::format::pov::eval::{Num, eval_str};
        // POV-Ray 3.7 prints 0.735664 for rand(seed(1234)), and <1, 0, 0> for both
        // vrotate(z, y*90) and vaxis_rotate(z, y, 90).
        let Ok(Num::F(r)) = eval_str("rand(seed(1234))") else {
            panic!()
        };
        assert!((r - 0.735664).abs() < 1e-6, "{r}");
        for e in ["vrotate(z, y*90)", "vaxis_rotate(z, y, 90)"] {
            let Ok(Num::V(v)) = eval_str(e) else {
                panic!("{e}")
            };
            assert!(
                (v[0] - 1.0).abs() < 1e-12 && v[2].abs() < 1e-12,
                "{e}: {v:?}"
            );
        }
    }

    #[test]
    fn str_formats_as_pov() {
        assert_eq!(pov_str(3.14159, 0.0, 2.0), "3.14");
        assert_eq!(pov_str(7.0, -3.0, 0.0), "007");
        assert_eq!(pov_str(7.0, 3.0, 0.0), "  7");
    }
}
