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

/// How deep a function body's expressions may nest.
const MAX_DEPTH: u32 = 96;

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
                format!("a function takes at most {MAX_ARGS} parameters, this one {}", params.len()),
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
                });
            }
        }
        let body = c.ternary()?;
        if let Some(t) = c.toks.get(c.at) {
            return Err(c.interp.err(
                t.pos,
                format!("unexpected {} in a function body", describe(&t.tok)),
            ));
        }
        Ok(Function { arity, body })
    }
}

fn bin(op: BinOp, a: Node, b: Node) -> Node {
    let n = Node::Bin(op, Box::new(a), Box::new(b));
    fold(n)
}

/// A node that reads no argument becomes its value.
fn fold(n: Node) -> Node {
    if !matches!(n, Node::Const(_)) && n.is_const() {
        Node::Const(n.eval(&[]))
    } else {
        n
    }
}

impl Compiler<'_> {
    fn peek(&self) -> Option<&Tok> {
        self.toks.get(self.at).map(|t| &t.tok)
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

    fn ternary(&mut self) -> Result<Node> {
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
            // cond ? a : b is select(cond ≠ 0 …): a when the condition is nonzero.
            let cond = bin(BinOp::Ne, c, Node::Const(0.0));
            Ok(fold(Node::Select(vec![
                Node::Neg(Box::new(cond)),
                a,
                b,
            ])))
        } else {
            Ok(c)
        };
        self.depth -= 1;
        r
    }

    fn or(&mut self) -> Result<Node> {
        let mut a = self.and()?;
        while self.eat('|') {
            let b = self.and()?;
            a = bin(BinOp::Or, a, b);
        }
        Ok(a)
    }

    fn and(&mut self) -> Result<Node> {
        let mut a = self.compare()?;
        while self.eat('&') {
            let b = self.compare()?;
            a = bin(BinOp::And, a, b);
        }
        Ok(a)
    }

    fn compare(&mut self) -> Result<Node> {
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
        }
    }

    fn add(&mut self) -> Result<Node> {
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
        }
    }

    fn mul(&mut self) -> Result<Node> {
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
        }
    }

    fn unary(&mut self) -> Result<Node> {
        if self.eat('-') {
            let a = self.unary()?;
            return Ok(fold(Node::Neg(Box::new(a))));
        }
        if self.eat('+') {
            return self.unary();
        }
        if self.eat('!') {
            let a = self.unary()?;
            return Ok(fold(Node::Not(Box::new(a))));
        }
        self.primary()
    }

    /// `( a, b, … )` after a function's name.
    fn args(&mut self, name: &str) -> Result<Vec<Node>> {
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

    fn primary(&mut self) -> Result<Node> {
        let p = self.pos();
        let Some(t) = self.toks.get(self.at).cloned() else {
            return Err(self
                .interp
                .err(self.end, "the function body ends where a value was expected"));
        };
        self.at += 1;
        match t.tok {
            Tok::Num(v) => Ok(Node::Const(v)),
            Tok::Sym('(') => {
                let n = self.ternary()?;
                self.expect(')', "to close `(`")?;
                Ok(n)
            }
            Tok::Word(w) => self.word(&w, p),
            other => Err(self.interp.err(
                p,
                format!("expected a value in the function body, found {}", describe(&other)),
            )),
        }
    }

    fn word(&mut self, w: &str, p: Pos) -> Result<Node> {
        if let Some(k) = self.params.iter().position(|q| q == w) {
            return Ok(Node::Arg(k));
        }
        // u and v are x and y of a function without parameters.
        let xyz = self.params.len() == 3 && self.params[0] == "x";
        match w {
            "u" if xyz => return Ok(Node::Arg(0)),
            "v" if xyz => return Ok(Node::Arg(1)),
            _ => {}
        }
        if let Some(v) = self.interp.lookup(w).cloned() {
            return self.declared(w, v, p);
        }
        if let Some(f) = Math1::by_name(w) {
            let a = self.args(w)?;
            return match <[Node; 1]>::try_from(a) {
                Ok([a]) => Ok(fold(Node::Math1(f, Box::new(a)))),
                Err(a) => Err(self.arg_count(w, "1", a.len(), p)),
            };
        }
        if let Some(f) = Math2::by_name(w) {
            let a = self.args(w)?;
            return match <[Node; 2]>::try_from(a) {
                Ok([a, b]) => Ok(fold(Node::Math2(f, Box::new(a), Box::new(b)))),
                Err(a) => Err(self.arg_count(w, "2", a.len(), p)),
            };
        }
        match w {
            "min" | "max" => {
                let a = self.args(w)?;
                if a.len() < 2 {
                    return Err(self.arg_count(w, "2 or more", a.len(), p));
                }
                return Ok(fold(Node::MinMax(w == "max", a)));
            }
            "select" => {
                let a = self.args(w)?;
                if !(3..=4).contains(&a.len()) {
                    return Err(self.arg_count(w, "3 or 4", a.len(), p));
                }
                return Ok(fold(Node::Select(a)));
            }
            "pi" => return Ok(Node::Const(std::f64::consts::PI)),
            "tau" => return Ok(Node::Const(std::f64::consts::TAU)),
            "true" | "yes" | "on" => return Ok(Node::Const(1.0)),
            "false" | "no" | "off" => return Ok(Node::Const(0.0)),
            "clock" | "clock_delta" | "initial_clock" | "final_clock" | "frame_number"
            | "version" | "image_width" | "image_height" | "clock_on" => {
                // The interpreter's value of the constant (no tokens read).
                return match self.interp.constant_value(w, p)? {
                    Val::F(v) => Ok(Node::Const(v)),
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

    fn arg_count(&self, w: &str, want: &str, got: usize, p: Pos) -> Diagnostic {
        self.interp
            .err(p, format!("`{w}` takes {want} arguments, found {got}"))
    }

    /// A declared name in a function body.
    fn declared(&mut self, w: &str, v: Val, p: Pos) -> Result<Node> {
        match v {
            Val::F(f) => Ok(Node::Const(f)),
            Val::V(comps) => {
                // `V.x`: one component.
                if self.eat('.') {
                    let cp = self.pos();
                    let name = match self.toks.get(self.at).map(|t| &t.tok) {
                        Some(Tok::Word(c)) => c.clone(),
                        _ => return Err(self.interp.err(cp, "expected a component name after `.`")),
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
                        Some(&c) => Ok(Node::Const(c)),
                        None => Err(self.interp.err(
                            cp,
                            format!("`{w}` has {} components, no `.{name}`", comps.len()),
                        )),
                    };
                }
                Err(self
                    .interp
                    .err(p, format!("`{w}` is a vector: a function body takes floats"))
                    .with_hint(format!("use one component, e.g. {w}.x")))
            }
            Val::Func(f) => {
                let compiled = match &f.compiled {
                    Ok(c) => c.clone(),
                    Err(e) => {
                        return Err(self
                            .interp
                            .err(p, format!("`{w}` cannot be called here: {}", e.message)));
                    }
                };
                let args = if matches!(self.peek(), Some(Tok::Sym('('))) {
                    self.args(w)?
                } else {
                    // A function named without arguments reads the caller's x, y, z.
                    (0..compiled.arity.min(3)).map(Node::Arg).collect()
                };
                if args.len() > MAX_ARGS {
                    return Err(self.arg_count(w, &format!("at most {MAX_ARGS}"), args.len(), p));
                }
                Ok(Node::Call(compiled, args))
            }
            o => Err(self.interp.err(
                p,
                format!("`{w}` is a {}: a function body takes floats and functions", o.kind()),
            )),
        }
    }
}
