//! `fog { }` ↔ `ir::Fog` (an `Emitter::PovFog`): POV-Ray's fog as POV-Ray renders it, a
//! blend toward the fog colour by the optical depth along the rays the camera traces, not
//! a medium lit by the lights (see `ir::fog`). Every fog block applies (POV-Ray keeps a
//! list); a fog of `distance` 0 is none, as in POV-Ray.
//!
//! Reader: `fog_type` 1 (constant) or 2 (ground: `fog_offset`, `fog_alt`, `up`), the colour
//! with its filter and transmit, `turbulence` with `turb_depth`, `octaves`, `omega` and
//! `lambda`; transforms turn the `up` vector (POV-Ray's rule). Writer: the same block back.

use super::ast::*;
use super::convention::flip_z;
use super::eval::{Ctx, Lowerer};
use super::write::{W, num, rgbs, vec3s};
use crate::diag::Result;
use crate::ir;
use crate::pattern::noise::Fbm;
use glam::DVec3;
use std::fmt::Write as _;

impl<'o> Lowerer<'o> {
    /// The fog a `fog { }` block describes, or None for one of zero distance.
    pub(super) fn fog(&mut self, ctx: &Ctx, b: &Block) -> Result<Option<ir::Emitter>> {
        let span = self.span(ctx, b.pos);
        let mut colour = [0.0; 5];
        if let Some(e) = &b.base {
            colour = self.colour(ctx, e)?;
        }
        let mut distance = 0.0;
        let mut ground = false;
        let (mut offset, mut alt) = (0.0, 1.0);
        let mut up = DVec3::Y;
        let mut turb: Option<DVec3> = None;
        let mut turb_depth = 0.5;
        let mut fbm = Fbm::default();
        for p in &b.props {
            if let Some(t) = self.transform_prop(ctx, p)? {
                up = t.transform_vector3(up);
                continue;
            }
            let PropValue::Expr(e) = &p.value else {
                if let PropValue::Unsupported = p.value {
                    self.unsupported(ctx, &p.name, p.pos, "")?;
                }
                continue;
            };
            match p.name.as_str() {
                "color" | "colour" => colour = self.colour(ctx, e)?,
                "distance" => distance = self.float(ctx, e)?,
                "fog_type" => {
                    let t = self.float(ctx, e)?;
                    ground = match t as i64 {
                        1 => false,
                        2 => true,
                        _ => {
                            return Err(self
                                .err(ctx, e.pos, format!("unknown fog_type {t}"))
                                .with_hint("fog_type 1 is constant fog, 2 ground fog"));
                        }
                    };
                }
                "fog_offset" => offset = self.float(ctx, e)?,
                "fog_alt" => alt = self.float(ctx, e)?,
                "up" => up = self.vec3(ctx, e)?,
                "turbulence" => turb = Some(self.vec3(ctx, e)?),
                "turb_depth" => turb_depth = self.float(ctx, e)?,
                "octaves" => fbm.octaves = self.float(ctx, e)?.clamp(1.0, 10.0) as u32,
                "omega" => fbm.omega = self.float(ctx, e)?,
                "lambda" => fbm.lambda = self.float(ctx, e)?,
                _ => {
                    self.eval(ctx, e)?;
                }
            }
        }
        if !distance.is_finite() || distance < 0.0 {
            return Err(self
                .err(
                    ctx,
                    b.pos,
                    format!("fog distance must be positive, found {distance}"),
                )
                .with_hint("fog { distance 50 color rgb <0.7, 0.7, 0.8> }"));
        }
        if distance == 0.0 {
            self.warn(
                &span,
                "a fog without a `distance` (or of distance 0) does nothing, as in POV-Ray",
            );
            return Ok(None);
        }
        let kind = if ground {
            if !(alt > 0.0 && alt.is_finite()) {
                return Err(self
                    .err(ctx, b.pos, format!("fog_alt must be positive, found {alt}"))
                    .with_hint("fog_alt is the height over fog_offset at which ground fog is half as dense"));
            }
            let n = up.length();
            if !(n > 0.0 && n.is_finite()) {
                return Err(self
                    .err(ctx, b.pos, "the fog's `up` vector must not be zero")
                    .with_hint(
                        "`up` is the direction ground fog's height is measured along, e.g. up y",
                    ));
            }
            ir::FogKind::Ground {
                offset,
                alt,
                up: flip_z(up / n),
            }
        } else {
            ir::FogKind::Constant
        };
        let turbulence = turb.map(|scale| ir::FogTurbulence {
            scale,
            depth: turb_depth,
            fbm,
            noise_generator: 2,
        });
        let clamp01 = |v: f64| v.clamp(0.0, 1.0);
        let fog = ir::Fog {
            colour: [0, 1, 2].map(|k| colour[k].max(0.0)),
            filter: clamp01(colour[3]),
            transmit: clamp01(colour[4]),
            distance,
            kind,
            turbulence,
        };
        Ok(Some(ir::Emitter::PovFog { fog, span }))
    }
}

impl W {
    /// A fog block back in POV's coordinates.
    pub(super) fn fog(&mut self, f: &ir::Fog) -> Result<()> {
        let c = f.colour;
        let mut s = format!(
            "fog {{\n  distance {}\n  color rgbft <{}, {}, {}>\n",
            num(f.distance),
            rgbs(c).trim_start_matches('<').trim_end_matches('>'),
            num(f.filter),
            num(f.transmit)
        );
        if let ir::FogKind::Ground { offset, alt, up } = &f.kind {
            let _ = write!(
                s,
                "  fog_type 2\n  fog_offset {}\n  fog_alt {}\n  up {}\n",
                num(*offset),
                num(*alt),
                vec3s(flip_z(*up))
            );
        }
        if let Some(t) = &f.turbulence {
            let _ = write!(
                s,
                "  turbulence {}\n  turb_depth {}\n  octaves {}\n  omega {}\n  lambda {}\n",
                vec3s(t.scale),
                num(t.depth),
                t.fbm.octaves,
                num(t.fbm.omega),
                num(t.fbm.lambda)
            );
        }
        s.push_str("}\n\n");
        self.out.push_str(&s);
        Ok(())
    }
}
