//! How much work one evaluation of a function, pattern or pigment colour takes (an upper
//! bound in operations, counted through every function, pattern and pigment it calls), and
//! how deep it recurses.
//!
//! Evaluation repeats a callee at every call site (`F1 = F0(x) + F0(y)`, declared forty
//! times over, is 2⁴⁰ operations a point), so a reader bounds this before the renderer
//! runs it. Each callee's cost is computed once per question (memoised by its `Arc`), so
//! asking is linear in the distinct nodes reachable.

use super::colour::ColourFn;
use super::function::{Function, Node};
use super::{Kind, Pattern};
use std::collections::HashMap;
use std::sync::Arc;

/// What an `internal(N)` function or a pattern's own formula counts as (a noise lookup,
/// a few dozen operations).
const BUILT_IN: u64 = 32;

/// Costs of the callees met so far, by their address.
type Memo = HashMap<usize, u64>;

impl Function {
    /// An upper bound of the operations one evaluation takes.
    pub fn cost(&self) -> u64 {
        node(&self.body, &mut Memo::new())
    }
}

impl ColourFn {
    /// An upper bound of the operations one colour lookup takes.
    pub fn cost(&self) -> u64 {
        colour(self, &mut Memo::new())
    }

    /// How deep one colour lookup recurses (maps in maps, patterns made of functions and
    /// pigments), counted as [`Function::depth`] counts: a bound on the renderer's stack.
    pub fn depth(&self) -> u32 {
        colour_depth(self, &mut Memo::new())
    }
}

impl Pattern {
    /// How deep evaluating the pattern recurses through the functions and pigments it
    /// holds (1 for a pattern of its own formula).
    pub fn depth(&self) -> u32 {
        pattern_depth(self, &mut Memo::new())
    }
}

fn pattern_depth(p: &Pattern, memo: &mut Memo) -> u32 {
    match &p.kind {
        Kind::Function(f) => f.depth.saturating_add(1),
        Kind::Pigment(c) => {
            let key = Arc::as_ptr(c) as usize;
            if let Some(&d) = memo.get(&key) {
                return d as u32;
            }
            let d = colour_depth(c, memo).saturating_add(1);
            memo.insert(key, d as u64);
            d
        }
        _ => 1,
    }
}

fn colour_depth(c: &ColourFn, memo: &mut Memo) -> u32 {
    match c {
        ColourFn::Solid(_) => 1,
        ColourFn::Pattern {
            pattern: p,
            entries,
            ..
        } => entries
            .iter()
            .fold(pattern_depth(p, memo), |a, e| a.max(colour_depth(e, memo)))
            .saturating_add(1),
    }
}

fn function(f: &Arc<Function>, memo: &mut Memo) -> u64 {
    let key = Arc::as_ptr(f) as usize;
    if let Some(&c) = memo.get(&key) {
        return c;
    }
    let c = node(&f.body, memo);
    memo.insert(key, c);
    c
}

fn shared_colour(c: &Arc<ColourFn>, memo: &mut Memo) -> u64 {
    let key = Arc::as_ptr(c) as usize;
    if let Some(&v) = memo.get(&key) {
        return v;
    }
    let v = colour(c, memo);
    memo.insert(key, v);
    v
}

fn all(xs: &[Node], memo: &mut Memo) -> u64 {
    xs.iter().fold(0u64, |a, x| a.saturating_add(node(x, memo)))
}

fn node(n: &Node, memo: &mut Memo) -> u64 {
    let own = match n {
        Node::Const(_) | Node::Arg(_) => 0,
        Node::Neg(a) | Node::Not(a) | Node::Math1(_, a) => node(a, memo),
        Node::Bin(_, a, b) | Node::Math2(_, a, b) => node(a, memo).saturating_add(node(b, memo)),
        Node::MinMax(_, xs) | Node::Select(xs) => all(xs, memo),
        Node::Call(f, xs) => all(xs, memo).saturating_add(function(f, memo)),
        Node::Internal(_, xs) => all(xs, memo).saturating_add(BUILT_IN),
        Node::Pattern(p, xyz) => all(&xyz[..], memo).saturating_add(pattern(&p.pattern, memo)),
        Node::Colour(c, _, xyz) => all(&xyz[..], memo).saturating_add(shared_colour(c, memo)),
    };
    own.saturating_add(1)
}

/// A pattern's cost: its formula, its turbulence's octaves, and what it holds.
fn pattern(p: &Pattern, memo: &mut Memo) -> u64 {
    let turbulence = p
        .turbulence
        .as_ref()
        .map_or(0, |t| BUILT_IN.saturating_mul(t.fbm.octaves as u64));
    let kind = match &p.kind {
        Kind::Function(f) => function(f, memo),
        Kind::Pigment(c) => shared_colour(c, memo),
        // crackle measures 81 nuclei; a fractal runs up to its iterations.
        Kind::Crackle(_) => 81 * 16,
        Kind::Fractal(f) => 8 * f.iterations as u64,
        _ => BUILT_IN,
    };
    kind.saturating_add(turbulence)
}

fn colour(c: &ColourFn, memo: &mut Memo) -> u64 {
    match c {
        ColourFn::Solid(_) => 1,
        ColourFn::Pattern {
            pattern: p,
            entries,
            ..
        } => entries
            .iter()
            .fold(pattern(p, memo).saturating_add(1), |a, e| {
                a.saturating_add(colour(e, memo))
            }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pattern::function::BinOp;

    fn f(body: Node) -> Arc<Function> {
        Arc::new(Function {
            arity: 3,
            body,
            depth: 1,
        })
    }

    #[test]
    fn a_callee_counts_at_every_call_site_and_is_computed_once() {
        // F0 = x; Fk = Fk−1(x, y, z) + Fk−1(y, z, x): 2^k calls of F0.
        let mut g = f(Node::Arg(0));
        for _ in 0..60 {
            let call = |g: &Arc<Function>| {
                Box::new(Node::Call(
                    g.clone(),
                    vec![Node::Arg(0), Node::Arg(1), Node::Arg(2)],
                ))
            };
            g = f(Node::Bin(BinOp::Add, call(&g), call(&g)));
        }
        // 2^60 calls: the bound saturates rather than wrapping, and is found at once.
        assert!(g.cost() > 1u64 << 60);
        let small = f(Node::Bin(
            BinOp::Mul,
            Box::new(Node::Arg(0)),
            Box::new(Node::Const(2.0)),
        ));
        assert_eq!(small.cost(), 3);
    }
}
