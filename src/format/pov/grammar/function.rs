//! POV-Ray's function language (rule `function` of grammar/pov.ebnf): a `function { … }`
//! body compiled, where it is declared, into `pattern::function`'s expression tree over
//! the function's parameters (x, y, z when it names none). Names in the body are resolved
//! then, as POV-Ray does: a parameter, a declared float (or a vector's component), another
//! declared function (called), a built-in, or `internal(N)` of functions.inc.
//!
//! Precedence, lowest first: `?:`, `|`, `&`, comparisons (`<  <=  =  !=  >=  >`), `+ -`,
//! `* /`, unary `- + !`.

use super::expr::Val;
use super::*;
use crate::format::pov::lex::Tok;
use crate::pattern::function::{
    BinOp, Function, MAX_ARGS, Math1, Math2, Node, internal_arity, internal_name,
};

/// How deep a function body's expressions may nest as written.
const MAX_DEPTH: u32 = 96;
/// How deep evaluating a function may recurse (its tree through the functions it calls):
/// a bound on the renderer's stack.
pub(super) const MAX_EVAL_DEPTH: u32 = 1000;
/// The most operations one evaluation may take, through the functions, patterns and
/// pigments it calls (`pattern::cost`): a function calling another twice, declared forty
/// times over, would otherwise take 2⁴⁰ operations at every point.
pub(super) const MAX_EVAL_COST: u64 = 100_000;

/// A node and the depth of its tree.
type D = (Node, u32);

struct Compiler<'a> {
    interp: &'a mut Interp,
    toks: &'a [Token],
    at: usize,
    params: Vec<String>,
    /// Where the body ends (for "unexpected end" errors).
    end: Pos,
    depth: u32,
}

impl Interp {
    /// Compiles a function body (its tokens, without the braces) with `params` (x, y, z
    /// when empty); `open` is the body's `{`.
    pub(super) fn compile_function(
        &mut self,
        params: &[String],
        body: &[Token],
        open: Pos,
    ) -> Result<Function> {
        let params: Vec<String> = if params.is_empty() {
            vec!["x".into(), "y".into(), "z".into()]
        } else {
            params.to_vec()
        };
        if params.len() > MAX_ARGS {
            return Err(self.err(
                open,
                format!(
                    "a function takes at most {MAX_ARGS} parameters, this one {}",
                    params.len()
                ),
            ));
        }
        let end = body.last().map_or(open, |t| t.pos);
        let arity = params.len();
        let mut c = Compiler {
            interp: self,
            toks: body,
            at: 0,
            params,
            end,
            depth: 0,
        };
        // `internal(N)` alone is a built-in with its own parameters.
        if let [
            Token {
                tok: Tok::Word(w), ..
            },
            Token {
                tok: Tok::Sym('('), ..
            },
            Token {
                tok: Tok::Num(n),
                pos,
            },
            Token {
                tok: Tok::Sym(')'), ..
            },
        ] = body
        {
            if w == "internal" {
                let n = *n as u16;
                let Some(arity) = internal_arity(n) else {
                    let name = internal_name(n).unwrap_or("an unknown function");
                    return Err(c.interp.err(
                        *pos,
                        format!("internal({n}) ({name} of functions.inc) is not in spektral's POV subset"),
                    ).with_hint("spektral implements f_sphere, f_torus, f_rounded_box, f_ellipsoid, f_superellipsoid, f_helix1, f_r, f_th, f_ph, f_noise3d and f_noise_generator"));
                };
                return Ok(Function {
                    arity,
                    body: Node::Internal(n, (0..arity).map(Node::Arg).collect()),
                    depth: 2,
                });
            }
        }
        let (body, depth) = c.ternary()?;
        if let Some(t) = c.toks.get(c.at) {
            return Err(c.interp.err(
                t.pos,
                format!("unexpected {} in a function body", describe(&t.tok)),
            ));
        }
        let f = Function { arity, body, depth };
        c.interp.affordable(&f, open)?;
        Ok(f)
    }

    /// Refuses a function (declared at `pos`) whose evaluation takes more than
    /// [`MAX_EVAL_COST`] operations or recurses deeper than [`MAX_EVAL_DEPTH`].
    pub(super) fn affordable(&self, f: &Function, pos: Pos) -> Result<()> {
        if f.depth > MAX_EVAL_DEPTH {
            return Err(self.err(
                pos,
                format!("this function nests more than {MAX_EVAL_DEPTH} operations deep (through the functions and pigments it calls)"),
            ).with_hint("a chain of functions each made of the one before grows deeper with every declaration: shorten the chain"));
        }
        let cost = f.cost();
        if cost > MAX_EVAL_COST {
            return Err(self.err(
                pos,
                format!("evaluating this function takes {} operations at every point, more than the {MAX_EVAL_COST} spektral runs", if cost == u64::MAX { "more than 10¹⁹".to_string() } else { cost.to_string() }),
            ).with_hint("a function that calls another several times, declared over and over, doubles its work at every step: call each function once and reuse its value"));
        }
        Ok(())
    }
}

fn bin(op: BinOp, a: D, b: D) -> D {
    fold(
        Node::Bin(op, Box::new(a.0), Box::new(b.0)),
        a.1.max(b.1) + 1,
    )
}

fn un(f: impl FnOnce(Box<Node>) -> Node, a: D) -> D {
    fold(f(Box::new(a.0)), a.1 + 1)
}

/// The depth of a node over its children's.
fn over(xs: &[D]) -> u32 {
    xs.iter().map(|x| x.1).max().unwrap_or(0) + 1
}

fn nodes(xs: Vec<D>) -> Vec<Node> {
    xs.into_iter().map(|x| x.0).collect()
}

/// A node whose children are constants becomes its value (children are folded first, so
/// looking one level down is enough, and never recurses down a long chain).
fn fold(n: Node, depth: u32) -> D {
    let c = |x: &Node| matches!(x, Node::Const(_));
    let folds = match &n {
        Node::Neg(a) | Node::Not(a) | Node::Math1(_, a) => c(a),
        Node::Bin(_, a, b) | Node::Math2(_, a, b) => c(a) && c(b),
        Node::MinMax(_, xs) | Node::Select(xs) => xs.iter().all(c),
        _ => false,
    };
    if folds {
        (Node::Const(n.eval(&[])), 1)
    } else {
        (n, depth)
    }
}

fn leaf(n: Node) -> D {
    (n, 1)
}

impl Compiler<'_> {
    fn peek(&self) -> Option<&Tok> {
        self.toks.get(self.at).map(|t| &t.tok)
    }

    /// An error when a tree grows deeper than the renderer may recurse.
    fn check(&self, d: &D) -> Result<()> {
        if d.1 > MAX_EVAL_DEPTH {
            return Err(self.interp.err(
                self.pos(),
                format!("this function nests more than {MAX_EVAL_DEPTH} operations deep (through the functions it calls)"),
            ));
        }
        Ok(())
    }

    fn pos(&self) -> Pos {
        self.toks.get(self.at).map_or(self.end, |t| t.pos)
    }

    fn eat(&mut self, c: char) -> bool {
        if self.peek() == Some(&Tok::Sym(c)) {
            self.at += 1;
            true
        } else {
            false
        }
    }

    fn expect(&mut self, c: char, what: &str) -> Result<()> {
        if self.eat(c) {
            return Ok(());
        }
        let found = match self.peek() {
            Some(t) => describe(t),
            None => "the end of the function".into(),
        };
        Err(self
            .interp
            .err(self.pos(), format!("expected `{c}` {what}, found {found}")))
    }

    fn ternary(&mut self) -> Result<D> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            return Err(self.interp.err(
                self.pos(),
                format!("a function body nests more than {MAX_DEPTH} deep"),
            ));
        }
        let c = self.or()?;
        let r = if self.eat('?') {
            let a = self.ternary()?;
            self.expect(':', "in `cond ? a : b`")?;
            let b = self.ternary()?;
            // cond ? a : b is select(−(cond ≠ 0), a, b): a when the condition is nonzero.
            let cond = un(Node::Neg, bin(BinOp::Ne, c, leaf(Node::Const(0.0))));
            let xs = vec![cond, a, b];
            let d = over(&xs);
            Ok(fold(Node::Select(nodes(xs)), d))
        } else {
            Ok(c)
        };
        self.depth -= 1;
        r
    }

    fn or(&mut self) -> Result<D> {
        let mut a = self.and()?;
        while self.eat('|') {
            let b = self.and()?;
            a = bin(BinOp::Or, a, b);
            self.check(&a)?;
        }
        Ok(a)
    }

    fn and(&mut self) -> Result<D> {
        let mut a = self.compare()?;
        while self.eat('&') {
            let b = self.compare()?;
            a = bin(BinOp::And, a, b);
            self.check(&a)?;
        }
        Ok(a)
    }

    fn compare(&mut self) -> Result<D> {
        let mut a = self.add()?;
        loop {
            let op = match self.peek() {
                Some(Tok::Sym('<')) => BinOp::Lt,
                Some(Tok::Sym('>')) => BinOp::Gt,
                Some(Tok::Sym('=')) => BinOp::Eq,
                Some(Tok::Op("<=")) => BinOp::Le,
                Some(Tok::Op(">=")) => BinOp::Ge,
                Some(Tok::Op("!=")) => BinOp::Ne,
                _ => return Ok(a),
            };
            self.at += 1;
            let b = self.add()?;
            a = bin(op, a, b);
            self.check(&a)?;
        }
    }

    fn add(&mut self) -> Result<D> {
        let mut a = self.mul()?;
        loop {
            let op = match self.peek() {
                Some(Tok::Sym('+')) => BinOp::Add,
                Some(Tok::Sym('-')) => BinOp::Sub,
                _ => return Ok(a),
            };
            self.at += 1;
            let b = self.mul()?;
            a = bin(op, a, b);
            self.check(&a)?;
        }
    }

    fn mul(&mut self) -> Result<D> {
        let mut a = self.unary()?;
        loop {
            let op = match self.peek() {
                Some(Tok::Sym('*')) => BinOp::Mul,
                Some(Tok::Sym('/')) => BinOp::Div,
                _ => return Ok(a),
            };
            self.at += 1;
            let b = self.unary()?;
            a = bin(op, a, b);
            self.check(&a)?;
        }
    }

    fn unary(&mut self) -> Result<D> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            return Err(self.interp.err(
                self.pos(),
                format!("a function body nests more than {MAX_DEPTH} deep"),
            ));
        }
        let r = if self.eat('-') {
            self.unary().map(|a| un(Node::Neg, a))
        } else if self.eat('+') {
            self.unary()
        } else if self.eat('!') {
            self.unary().map(|a| un(Node::Not, a))
        } else {
            self.primary()
        };
        self.depth -= 1;
        let r = r?;
        self.check(&r)?;
        Ok(r)
    }

    /// `( a, b, … )` after a function's name.
    fn args(&mut self, name: &str) -> Result<Vec<D>> {
        self.expect('(', &format!("after `{name}`"))?;
        let mut out = Vec::new();
        if self.eat(')') {
            return Ok(out);
        }
        loop {
            out.push(self.ternary()?);
            if self.eat(',') {
                continue;
            }
            self.expect(')', &format!("or `,` in the arguments of `{name}`"))?;
            return Ok(out);
        }
    }

    fn primary(&mut self) -> Result<D> {
        let p = self.pos();
        let Some(t) = self.toks.get(self.at).cloned() else {
            return Err(self.interp.err(
                self.end,
                "the function body ends where a value was expected",
            ));
        };
        self.at += 1;
        match t.tok {
            Tok::Num(v) => Ok(leaf(Node::Const(v))),
            Tok::Sym('(') => {
                let n = self.ternary()?;
                self.expect(')', "to close `(`")?;
                Ok(n)
            }
            Tok::Word(w) => self.word(&w, p),
            other => Err(self.interp.err(
                p,
                format!(
                    "expected a value in the function body, found {}",
                    describe(&other)
                ),
            )),
        }
    }

    fn word(&mut self, w: &str, p: Pos) -> Result<D> {
        if let Some(k) = self.params.iter().position(|q| q == w) {
            return Ok(leaf(Node::Arg(k)));
        }
        // u and v are x and y of a function without parameters.
        let xyz = self.params.len() == 3 && self.params[0] == "x";
        match w {
            "u" if xyz => return Ok(leaf(Node::Arg(0))),
            "v" if xyz => return Ok(leaf(Node::Arg(1))),
            _ => {}
        }
        if let Some(v) = self.interp.lookup(w).cloned() {
            return self.declared(w, v, p);
        }
        if let Some(f) = Math1::by_name(w) {
            let a = self.args(w)?;
            return match <[D; 1]>::try_from(a) {
                Ok([a]) => Ok(un(|a| Node::Math1(f, a), a)),
                Err(a) => Err(self.arg_count(w, "1", a.len(), p)),
            };
        }
        if let Some(f) = Math2::by_name(w) {
            let a = self.args(w)?;
            return match <[D; 2]>::try_from(a) {
                Ok([a, b]) => {
                    let d = a.1.max(b.1) + 1;
                    Ok(fold(Node::Math2(f, Box::new(a.0), Box::new(b.0)), d))
                }
                Err(a) => Err(self.arg_count(w, "2", a.len(), p)),
            };
        }
        match w {
            "min" | "max" => {
                let a = self.args(w)?;
                if a.len() < 2 {
                    return Err(self.arg_count(w, "2 or more", a.len(), p));
                }
                let d = over(&a);
                return Ok(fold(Node::MinMax(w == "max", nodes(a)), d));
            }
            "select" => {
                let a = self.args(w)?;
                if !(3..=4).contains(&a.len()) {
                    return Err(self.arg_count(w, "3 or 4", a.len(), p));
                }
                let d = over(&a);
                return Ok(fold(Node::Select(nodes(a)), d));
            }
            "pi" => return Ok(leaf(Node::Const(std::f64::consts::PI))),
            "tau" => return Ok(leaf(Node::Const(std::f64::consts::TAU))),
            "true" | "yes" | "on" => return Ok(leaf(Node::Const(1.0))),
            "false" | "no" | "off" => return Ok(leaf(Node::Const(0.0))),
            "clock" | "clock_delta" | "initial_clock" | "final_clock" | "frame_number"
            | "version" | "image_width" | "image_height" | "clock_on" => {
                // The interpreter's value of the constant (no tokens read).
                return match self.interp.constant_value(w, p)? {
                    Val::F(v) => Ok(leaf(Node::Const(v))),
                    o => Err(self.interp.err(
                        p,
                        format!("`{w}` is a {} here, a function needs a float", o.kind()),
                    )),
                };
            }
            _ => {}
        }
        Err(self
            .interp
            .err(p, format!("`{w}` is not a value a function body can use"))
            .with_hint(
                "a function body reads its parameters (x, y, z), declared floats, declared functions and the math built-ins",
            ))
    }

    /// `F(x, y, z).red` of a pigment function `F`: the channel named after the call.
    fn channel(
        &mut self,
        w: &str,
        colour: std::sync::Arc<crate::pattern::colour::ColourFn>,
        args: Vec<D>,
        p: Pos,
    ) -> Result<D> {
        use crate::pattern::colour::Channel;
        let hint = || {
            format!(
                "a pigment function gives a colour: read one channel, e.g. {w}(x, y, z).red (or .green, .blue, .filter, .transmit, .gray)"
            )
        };
        if !self.eat('.') {
            return Err(self
                .interp
                .err(
                    p,
                    format!("`{w}` is a pigment function: a function body takes floats"),
                )
                .with_hint(hint()));
        }
        let cp = self.pos();
        let ch = match self.toks.get(self.at).map(|t| &t.tok) {
            Some(Tok::Word(c)) => Channel::by_name(c),
            _ => None,
        };
        let Some(ch) = ch else {
            return Err(self
                .interp
                .err(cp, "expected a colour channel after `.`")
                .with_hint(hint()));
        };
        self.at += 1;
        // Reading the colour recurses into the pigment's patterns and functions.
        let d = over(&args).max(colour.depth().saturating_add(1)) + 1;
        let mut xyz = nodes(args).into_iter();
        let mut arg = || xyz.next().unwrap_or(Node::Const(0.0));
        let xyz = Box::new([arg(), arg(), arg()]);
        Ok((Node::Colour(colour, ch, xyz), d))
    }

    fn arg_count(&self, w: &str, want: &str, got: usize, p: Pos) -> Diagnostic {
        self.interp
            .err(p, format!("`{w}` takes {want} arguments, found {got}"))
    }

    /// A declared name in a function body.
    fn declared(&mut self, w: &str, v: Val, p: Pos) -> Result<D> {
        match v {
            Val::F(f) => Ok(leaf(Node::Const(f))),
            Val::V(comps) => {
                // `V.x`: one component.
                if self.eat('.') {
                    let cp = self.pos();
                    let name = match self.toks.get(self.at).map(|t| &t.tok) {
                        Some(Tok::Word(c)) => c.clone(),
                        _ => {
                            return Err(self.interp.err(cp, "expected a component name after `.`"));
                        }
                    };
                    self.at += 1;
                    let k = match name.as_str() {
                        "x" | "u" | "red" => 0,
                        "y" | "v" | "green" => 1,
                        "z" | "blue" => 2,
                        "t" | "filter" => 3,
                        "transmit" => 4,
                        _ => {
                            return Err(self
                                .interp
                                .err(cp, format!("`.{name}` is not a vector component")));
                        }
                    };
                    return match comps.get(k) {
                        Some(&c) => Ok(leaf(Node::Const(c))),
                        None => Err(self.interp.err(
                            cp,
                            format!("`{w}` has {} components, no `.{name}`", comps.len()),
                        )),
                    };
                }
                Err(self
                    .interp
                    .err(
                        p,
                        format!("`{w}` is a vector: a function body takes floats"),
                    )
                    .with_hint(format!("use one component, e.g. {w}.x")))
            }
            Val::Func(f) => {
                self.interp.keep_warnings(f.deferred.clone());
                let compiled = match &f.compiled {
                    Ok(c) => c.clone(),
                    // Why the declaration could not be compiled, where it is.
                    Err(e) => return Err(e.clone()),
                };
                let args = if matches!(self.peek(), Some(Tok::Sym('('))) {
                    self.args(w)?
                } else {
                    // A function named without arguments reads the caller's x, y, z.
                    (0..compiled.arity.min(3))
                        .map(|k| leaf(Node::Arg(k)))
                        .collect()
                };
                if args.len() > MAX_ARGS {
                    return Err(self.arg_count(w, &format!("at most {MAX_ARGS}"), args.len(), p));
                }
                if let Some(colour) = &f.colour {
                    return self.channel(w, colour.clone(), args, p);
                }
                let d = over(&args).max(compiled.depth + 1);
                Ok((Node::Call(compiled, nodes(args)), d))
            }
            o => Err(self.interp.err(
                p,
                format!(
                    "`{w}` is a {}: a function body takes floats and functions",
                    o.kind()
                ),
            )),
        }
    }
}
