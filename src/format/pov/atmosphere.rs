//! `media` → IR media, and `sky_sphere` (`fog` is `fog.rs`).
//!
//! - **media** (in an `interior`, or at the top level for the atmosphere): σa = absorption,
//!   σs = the scattering colour, σt = σa + extinction·σs, albedo σs/σt. Scattering type 1 is
//!   isotropic, 4 Rayleigh, 5 Henyey–Greenstein with the eccentricity; the Mie types 2 and 3
//!   are approximated by Henyey–Greenstein (g 0.2 and 0.6, with a warning). `emission` is
//!   light added per unit length (attenuated by the medium in front of it, as POV-Ray
//!   integrates it). `density` blocks (`media_density.rs`) make the medium heterogeneous:
//!   their product scales σt and the emission at each point (the albedo stays);
//!   sampling settings (`method`, `intervals`, `samples`, ...) mean nothing to a path tracer.

use super::ast::*;
use super::eval::{Ctx, Lowerer, Value};
use crate::diag::{Result, Span};
use crate::ir;

/// Transforms move a homogeneous medium nowhere.
const TRANSFORM_NAMES: &[&str] = &["translate", "rotate", "scale", "matrix", "transform"];

/// A homogeneous medium of extinction `sigma_t` and albedo `albedo` (linear RGB).
fn homogeneous(sigma_t: [f64; 3], albedo: [f64; 3], phase: ir::Phase, span: Span) -> ir::Medium {
    ir::Medium {
        kind: ir::MediumKind::Homogeneous,
        sigma_t: ir::Volume::Value(ir::SpectrumDesc::Rgb(sigma_t)),
        albedo: ir::Volume::Value(ir::SpectrumDesc::Rgb(albedo)),
        scale: 1.0,
        sample_emitters: true,
        spectral_extinction: true,
        phase,
        emission: None,
        id: None,
        span,
    }
}

impl<'o> Lowerer<'o> {
    pub(super) fn media(&mut self, ctx: &Ctx, b: &Block) -> Result<ir::Medium> {
        let span = self.span(ctx, b.pos);
        if let Some(e) = &b.base {
            let ExprKind::Ident(n) = &e.kind else {
                return Err(self.err(ctx, e.pos, "expected a declared media"));
            };
            let mut m = match self.lookup(n) {
                Some(Value::Media(m)) => (**m).clone(),
                Some(Value::Failed(d)) => return Err((**d).clone()),
                Some(v) => {
                    let k = v.kind();
                    return Err(self.err(ctx, e.pos, format!("`{n}` is a {k}, not a media")));
                }
                None => return Err(self.err(ctx, e.pos, format!("undefined identifier `{n}`"))),
            };
            if b.props.iter().any(|p| {
                !matches!(p.value, PropValue::Noted) && TRANSFORM_NAMES.iter().all(|t| *t != p.name)
            }) {
                let span = self.span(ctx, b.pos);
                self.warn(
                    &span,
                    format!("the changes to the declared media `{n}` are left out"),
                );
            }
            for p in &b.props {
                if TRANSFORM_NAMES.contains(&p.name.as_str()) {
                    if let Some(t) = self.transform_prop(ctx, p)? {
                        super::media_density::move_medium(&mut m, t);
                    }
                }
            }
            return Ok(m);
        }
        let mut absorption = [0.0; 3];
        let mut scattering = [0.0; 3];
        let mut extinction = 1.0;
        let mut phase = ir::Phase::Isotropic;
        let mut emission = None;
        let mut densities = Vec::new();
        let mut tf = glam::DMat4::IDENTITY;
        for p in &b.props {
            let pspan = self.span(ctx, p.pos);
            match (p.name.as_str(), &p.value) {
                ("absorption", PropValue::Expr(e)) => absorption = self.colour3(ctx, e)?,
                ("emission", PropValue::Expr(e)) => {
                    let c = self.colour3(ctx, e)?;
                    if c.iter().any(|v| *v < 0.0 || !v.is_finite()) {
                        return Err(self.err(ctx, e.pos, "media emission must be non-negative"));
                    }
                    if c.iter().any(|&v| v != 0.0) {
                        emission = Some((c, p.pos));
                    }
                }
                ("scattering", PropValue::Block(s)) => {
                    let kind = match &s.base {
                        Some(e) => self.float(ctx, e)?,
                        None => 1.0,
                    };
                    let mut g = 0.0;
                    for sp in &s.props {
                        let PropValue::Expr(e) = &sp.value else {
                            continue;
                        };
                        match sp.name.as_str() {
                            "color" => scattering = self.colour3(ctx, e)?,
                            "eccentricity" => g = self.float(ctx, e)?,
                            "extinction" => extinction = self.float(ctx, e)?,
                            _ => {}
                        }
                    }
                    phase = match kind as i64 {
                        1 => ir::Phase::Isotropic,
                        2 | 3 => {
                            let g = if kind as i64 == 2 { 0.2 } else { 0.6 };
                            self.warn(&pspan, format!("Mie scattering (type {kind}) is approximated by Henyey–Greenstein with g = {g}"));
                            ir::Phase::HenyeyGreenstein { g }
                        }
                        4 => ir::Phase::Rayleigh,
                        5 => {
                            if !(g > -1.0 && g < 1.0) {
                                return Err(self.err(
                                    ctx,
                                    s.pos,
                                    format!("eccentricity must lie between -1 and 1, found {g}"),
                                ));
                            }
                            ir::Phase::HenyeyGreenstein { g }
                        }
                        _ => {
                            return Err(self
                                .err(ctx, s.pos, format!("unknown scattering type {kind}"))
                                .with_hint("1 isotropic, 2 Mie haze, 3 Mie murky, 4 Rayleigh, 5 Henyey–Greenstein"));
                        }
                    };
                }
                ("density", PropValue::Block(db)) => densities.push(self.density(ctx, db)?),
                (name, PropValue::Expr(_)) if TRANSFORM_NAMES.contains(&name) => {
                    if let Some(t) = self.transform_prop(ctx, p)? {
                        tf = t * tf;
                    }
                }
                (_, PropValue::Expr(e)) => {
                    self.eval(ctx, e)?;
                }
                _ => {}
            }
        }
        if absorption
            .iter()
            .chain(&scattering)
            .any(|v| *v < 0.0 || !v.is_finite())
            || extinction < 0.0
        {
            return Err(self.err(ctx, b.pos, "media coefficients must be non-negative"));
        }
        let sigma_t = [0, 1, 2].map(|k| absorption[k] + extinction * scattering[k]);
        let albedo = [0, 1, 2].map(|k| {
            if sigma_t[k] > 0.0 {
                (scattering[k] / sigma_t[k]).min(1.0)
            } else {
                0.0
            }
        });
        let emission = emission.map(|(c, _)| c);
        // σt as an RGB in [0, 1] (upsampled as a reflectance is) times `scale`.
        let big = sigma_t[0].max(sigma_t[1]).max(sigma_t[2]);
        let scale = if big > 1.0 { big } else { 1.0 };
        if densities.is_empty() {
            let mut m = homogeneous(sigma_t.map(|v| v / scale), albedo, phase, span);
            m.scale = scale;
            m.emission = emission.map(|c| ir::Volume::Value(ir::SpectrumDesc::Rgb(c)));
            return Ok(m);
        }
        let densities: Vec<ir::SpectrumDesc> =
            densities.iter().map(|d| self.density_desc(d, tf)).collect();
        let density = |value: [f64; 3]| {
            ir::Volume::Density(Box::new(ir::DensityVolume {
                value: ir::SpectrumDesc::Rgb(value),
                densities: densities.clone(),
                span: span.clone(),
            }))
        };
        let mut m = homogeneous(sigma_t, albedo, phase, span.clone());
        m.kind = ir::MediumKind::Heterogeneous;
        m.sigma_t = density(sigma_t.map(|v| v / scale));
        m.scale = scale;
        m.emission = emission.map(density);
        Ok(m)
    }
}

impl<'o> Lowerer<'o> {
    /// `sky_sphere { pigment { … } transforms }`: a background seen by camera rays and
    /// mirrors only (POV-Ray lights nothing with it without radiosity), its pigment read at
    /// the ray's direction through the sky's transforms.
    /// A declared sky_sphere (`sky_sphere { S_Cloud1 rotate y*30 }`) is its declaration's
    /// properties followed by the ones written here, as POV-Ray reads it.
    pub(super) fn sky_sphere(&mut self, ctx: &Ctx, b: &Block) -> Result<Option<ir::Emitter>> {
        let span = self.span(ctx, b.pos);
        if let Some(e) = &b.base {
            let ExprKind::Ident(n) = &e.kind else {
                return Err(self.err(ctx, e.pos, "expected a declared sky_sphere"));
            };
            let declared = match self.lookup(n) {
                Some(Value::SkySphere(d)) => (**d).clone(),
                Some(Value::Failed(d)) => return Err((**d).clone()),
                Some(v) => {
                    let k = v.kind();
                    return Err(self.err(ctx, e.pos, format!("`{n}` is a {k}, not a sky_sphere")));
                }
                None => return Err(self.err(ctx, e.pos, format!("undefined identifier `{n}`"))),
            };
            let mut merged = declared;
            merged.pos = b.pos;
            merged.props.extend(b.props.iter().cloned());
            return self.sky_sphere(ctx, &merged);
        }
        let mut pig: Option<super::pigment::Pig> = None;
        let mut tf = glam::DMat4::IDENTITY;
        for p in &b.props {
            match (p.name.as_str(), &p.value) {
                ("pigment", PropValue::Block(pb)) => {
                    if pig.is_some() {
                        let s = self.span(ctx, p.pos);
                        self.warn(&s, "a second pigment of sky_sphere: spektral keeps the last (POV-Ray layers them, the upper seen through the lower's transparency)");
                    }
                    pig = Some(self.pigment(ctx, pb, None)?);
                }
                ("emission", PropValue::Expr(e)) => {
                    self.colour3(ctx, e)?;
                    let s = self.span(ctx, p.pos);
                    self.warn(
                        &s,
                        "sky_sphere emission (POV-Ray 3.8) has no effect: the sky is its pigment",
                    );
                }
                (_, PropValue::Unsupported) => self.unsupported(ctx, &p.name, p.pos, "")?,
                _ => {
                    if let Some(t) = self.transform_prop(ctx, p)? {
                        tf = t * tf;
                    }
                }
            }
        }
        let radiance = match &pig {
            Some(q) => match &q.pattern {
                Some(pp) => self.pattern_desc(pp, 1.0, tf),
                None => ir::SpectrumDesc::Rgb([0, 1, 2].map(|j| q.colour[j].max(0.0))),
            },
            None => {
                self.warn(&span, "a sky_sphere without a pigment is black");
                ir::SpectrumDesc::Rgb([0.0; 3])
            }
        };
        Ok(Some(ir::Emitter::Background { radiance, span }))
    }
}
