//! `function { pigment { … } }` and `function { pattern { … } }`: the block is read as a
//! pigment, lowered on the spot by the probe (as the scene lowers pigments: declared
//! pigments, maps, patterns and their placement), and kept as `pattern`'s functions of a
//! point. A pigment function's calls read one channel (`F(x, y, z).red`, `.gray`, …); a
//! pattern function is the pattern's value (POV-Ray's `function { pattern { bozo } }`).

use super::expr::Val;
use super::*;
use crate::format::pov::pigment_fn::{colour_fn, pattern_fn};
use crate::pattern::colour::Channel;
use crate::pattern::function::{Function, Node};
use glam::DMat4;

/// The most points along a side of a function height field (POV-Ray's image limit).
const MAX_HF_SIDE: usize = 65_535;
/// The most points a function height field samples (its mesh's size).
const MAX_HF_POINTS: usize = 16_000_000;
/// The most operations sampling a function height field may take (seconds of work).
const MAX_HF_WORK: u128 = 20_000_000_000;

impl Interp {
    /// After `function [(params)] {` when the body starts with `pigment` or `pattern`
    /// (`kw` at `kw_pos`); `p` is the `function` keyword.
    pub(super) fn colour_function(
        &mut self,
        params: Vec<String>,
        kw: &str,
        kw_pos: Pos,
        p: Pos,
    ) -> Result<Val> {
        let b = block::pigment(self, kw_pos)?;
        self.expect_sym('}', &format!("to close `function {{ {kw} {{ … }} }}`"))?;
        let probe = crate::format::pov::probe::Probe::of(&mut self.probe, &self.src);
        let (pig, warnings) = probe.pigment(&self.items, &self.src, &b)?;
        let xyz = || Box::new([Node::Arg(0), Node::Arg(1), Node::Arg(2)]);
        // A pattern spektral does not evaluate stands at its average, and its warning waits
        // for the function's first use (functions.inc declares a function for every
        // pattern; most scenes use none).
        let mut deferred = Vec::new();
        let (body, colour) = if kw == "pattern" {
            match &pig.pattern {
                Some(pp) => {
                    self.keep_warnings(warnings);
                    (Node::Pattern(Arc::new(pattern_fn(pp)), xyz()), None)
                }
                None => {
                    deferred = warnings;
                    (Node::Const(Channel::Gray.of(pig.colour)), None)
                }
            }
        } else {
            self.keep_warnings(warnings);
            let c = colour_fn(&pig, DMat4::IDENTITY)
                .map_err(|s| crate::format::pov::pigment_fn::image_in_function(&s))?;
            let c = Arc::new(c);
            (Node::Colour(c.clone(), Channel::Gray, xyz()), Some(c))
        };
        // Evaluation recurses into the pigment's patterns, maps and the functions they
        // hold: the function is as deep as they are.
        let inner = match (&colour, &body) {
            (Some(c), _) => c.depth(),
            (None, Node::Pattern(pf, _)) => pf.pattern.depth(),
            _ => 0,
        };
        let f = Function {
            arity: 3,
            body,
            depth: inner.saturating_add(2),
        };
        self.affordable(&f, p)?;
        let f = Arc::new(f);
        Ok(Val::Func(Rc::new(super::expr::Function {
            params,
            body: None,
            pos: p,
            compiled: Ok(f),
            colour,
            deferred,
        })))
    }

    /// `W, H { body }` after a height field's `function` (at `fp`): the function and its
    /// grid (POV-Ray's `height_field { function 300, 300 { pigment { … } } }`, a pigment's
    /// grey or a float function).
    pub(super) fn height_function(&mut self, fp: Pos) -> Result<crate::ir::HeightSource> {
        let mut size = [0usize; 2];
        for (k, what) in ["width", "height"].iter().enumerate() {
            let at = self.here()?;
            let v = self.float_expr()?;
            if !(2.0..=MAX_HF_SIDE as f64).contains(&v) {
                return Err(self.err(
                    at,
                    format!("a function height field's {what} must be from 2 to {MAX_HF_SIDE} points, found {v}"),
                ));
            }
            size[k] = v as usize;
            if k == 0 {
                self.eat_sym(',')?;
            }
        }
        if size[0] * size[1] > MAX_HF_POINTS {
            return Err(self.err(
                fp,
                format!(
                    "a function height field of {}×{} points: spektral samples at most {MAX_HF_POINTS}",
                    size[0], size[1]
                ),
            ));
        }
        let Val::Func(f) = self.function_value(fp)? else {
            unreachable!("function_value gives a function")
        };
        self.keep_warnings(f.deferred.clone());
        let function = f.compiled.clone()?;
        // Sampled at every point of the grid when the scene is bound.
        let work = (function.cost() as u128) * (size[0] * size[1]) as u128;
        if work > MAX_HF_WORK {
            return Err(self
                .err(fp, format!("sampling this function at {}×{} points takes {work} operations, more than the {MAX_HF_WORK} spektral runs", size[0], size[1]))
                .with_hint("sample a simpler function, or at fewer points"));
        }
        Ok(crate::ir::HeightSource::Function {
            function,
            width: size[0],
            height: size[1],
        })
    }

    /// Warnings kept as the scene's (each message once).
    pub(super) fn keep_warnings(&mut self, warnings: Vec<Diagnostic>) {
        for w in warnings {
            if !self.warnings.iter().any(|x| x.message == w.message) {
                self.warnings.push(w);
            }
        }
    }
}
