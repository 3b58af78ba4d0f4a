//! The call `trace(Object, Start, Direction [, Normal])` (rule `call` of grammar/pov.ebnf):
//! the arguments read and the ray asked of the probe (`probe.rs`, `trace.rs`).

use super::*;
use glam::DVec3;

/// A float or vector argument as a 3-vector (a float is promoted to <f, f, f>, a 2-vector
/// gets z = 0, as POV-Ray promotes them).
fn vec3_of(v: &Val) -> Option<DVec3> {
    match v {
        Val::F(f) => Some(DVec3::splat(*f)),
        Val::V(c) if c.len() >= 3 => Some(DVec3::new(c[0], c[1], c[2])),
        Val::V(c) if c.len() == 2 => Some(DVec3::new(c[0], c[1], 0.0)),
        _ => None,
    }
}

impl Interp {
    /// After the word `trace`: the hit point (<0, 0, 0> when the ray misses); the normal
    /// variable, if named, is set to the hit's normal (<0, 0, 0> on a miss).
    pub(super) fn trace_call(&mut self) -> Result<Val> {
        self.expect_sym('(', "after `trace`")?;
        let op = self.here()?;
        let obj = self.value()?;
        let Val::Decl {
            name: decl,
            kind: "object",
        } = obj
        else {
            return Err(self.err(
                op,
                format!(
                    "`trace` takes a declared object first, found a {}",
                    obj.kind()
                ),
            ));
        };
        let mut ray = [DVec3::ZERO; 2];
        for (k, what) in ["start point", "direction"].iter().enumerate() {
            self.expect_sym(',', &format!("before the {what} of `trace`"))?;
            let p = self.here()?;
            let v = self.value()?;
            ray[k] = vec3_of(&v).ok_or_else(|| {
                self.err(
                    p,
                    format!("the {what} of `trace` is a vector, found a {}", v.kind()),
                )
            })?;
        }
        if ray[1].length_squared() == 0.0 || !ray[1].is_finite() || !ray[0].is_finite() {
            return Err(self.err(
                op,
                "the ray of `trace` needs a finite start and a non-zero direction",
            ));
        }
        let normal_var = if self.eat_sym(',')? {
            let p = self.here()?;
            match self.need("the normal's variable of `trace`")?.tok {
                Tok::Word(w) if !super::block::is_reserved(&w) => Some(w),
                t => {
                    return Err(self.err(
                        p,
                        format!(
                            "the fourth argument of `trace` is a variable for the normal, found {}",
                            describe(&t)
                        ),
                    ));
                }
            }
        } else {
            None
        };
        self.expect_sym(')', "to close trace()")?;
        let Some(tracer) = self.tracer.clone() else {
            return Err(self
                .err(op, "`trace` needs the renderer's geometry, which this reader was not given")
                .with_hint("load the scene through spektral (`spektral render`, `spektral convert`, spektral::load_scene)"));
        };
        let probe = crate::format::pov::probe::Probe::of(&mut self.probe, &self.src);
        let hit = probe.trace(
            &self.items,
            &self.src,
            &decl,
            op,
            tracer.as_ref(),
            ray[0],
            ray[1],
        )?;
        let (point, normal) = hit.unwrap_or((DVec3::ZERO, DVec3::ZERO));
        if let Some(w) = normal_var {
            let v = Val::V(vec![normal.x, normal.y, normal.z]);
            // Set where the name is visible (a macro's parameter, a #local), else declared.
            match self.lookup_mut(&w) {
                Some(slot) => *slot = v,
                None => self.set(&w, v, false),
            }
        }
        Ok(Val::V(vec![point.x, point.y, point.z]))
    }
}
