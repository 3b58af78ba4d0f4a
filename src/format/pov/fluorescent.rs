//! spektral's `fluorescent` finish both ways (grammar/pov.ebnf, rule `fluorescent`): a
//! BFC-450 file or the parametric re-radiation model, read into an `ir::Fluorescence`
//! and written back in the form the reader takes.

use super::ast::*;
use super::eval::{Ctx, Lowerer, Num};
use super::write::{W, num, pov_string, rgbs};
use crate::diag::{Diagnostic, Result, Span};
use crate::ir::{self, SpectrumDesc};
use std::collections::HashMap;
use std::path::Path;
use std::sync::Arc;

impl<'o> Lowerer<'o> {
    /// `fluorescent "dye.bfc"`: a BFC-450 re-radiation matrix, relative to this file.
    pub(super) fn fluorescent_file(&self, ctx: &Ctx, e: &Expr) -> Result<ir::Fluorescence> {
        let ExprKind::Str(name) = &e.kind else {
            return Err(self
                .err(
                    ctx,
                    e.pos,
                    "`fluorescent` takes a quoted BFC-450 file name or a `{ ... }` block",
                )
                .with_hint("fluorescent \"dye.bfc\" or fluorescent { excitation 380 emission 450 quantum_yield 0.8 }; see grammar/pov.ebnf"));
        };
        let file = ctx.file_of(e.pos);
        let dir = file.parent().unwrap_or(Path::new(""));
        let path = dir.join(name);
        if !path.is_file() {
            return Err(self
                .err(ctx, e.pos, format!("BFC file \"{name}\" not found"))
                .with_hint(format!(
                    "the name is relative to the folder of {} ({})",
                    file.display(),
                    path.display()
                )));
        }
        let text = crate::files::read_string(&path).map_err(|err| {
            self.err(
                ctx,
                e.pos,
                format!("cannot read the BFC file {}: {err}", path.display()),
            )
        })?;
        let matrix = crate::spectral::bfc::parse_bfc(&text).map_err(|be| {
            let at = Span::new(Arc::new(path.clone()), be.line as u32, be.col as u32);
            Diagnostic::at(&at, format!("BFC-450 matrix: {}", be.message)).with_hint(format!(
                "read for the fluorescent finish at {}",
                self.span(ctx, e.pos)
            ))
        })?;
        // Checked here for its located errors; bind parses it again into the runtime matrix.
        Ok(ir::Fluorescence::File {
            filename: name.clone(),
            path,
            n_emission: matrix.n_emission,
            n_excitation: matrix.n_excitation,
        })
    }

    /// `fluorescent { excitation .. emission .. quantum_yield .. reflectance .. }`: the
    /// parametric model with the XML bsdf's parameters and defaults, checked where written.
    pub(super) fn fluorescent_model(&mut self, ctx: &Ctx, b: &Block) -> Result<ir::Fluorescence> {
        use crate::spectral::bfc;
        let mut params = bfc::Parametric::default();
        let mut reflectance = ir::SpectrumDesc::Uniform(bfc::DEFAULT_REFLECTANCE);
        let mut at: HashMap<&str, Pos> = HashMap::new();
        for p in &b.props {
            match (p.name.as_str(), &p.value) {
                ("reflectance", v) => reflectance = self.fluorescent_reflectance(ctx, p, v)?,
                (name, PropValue::Expr(e)) => {
                    let v = self.float(ctx, e)? as f32;
                    if !v.is_finite() {
                        return Err(self.err(ctx, e.pos, format!("{name} {v} is out of range")));
                    }
                    match name {
                        "excitation" => params.excitation = v,
                        "excitation_width" => params.excitation_width = v,
                        "emission" => params.emission = v,
                        "emission_width" => params.emission_width = v,
                        _ => params.quantum_yield = v,
                    }
                    at.insert(
                        match name {
                            "excitation" => "excitation",
                            "excitation_width" => "excitation_width",
                            "emission" => "emission",
                            "emission_width" => "emission_width",
                            _ => "quantum_yield",
                        },
                        e.pos,
                    );
                }
                _ => {}
            }
        }
        let pos = |k: &str| at.get(k).copied().unwrap_or(b.pos);
        for (name, w) in [
            ("excitation_width", params.excitation_width),
            ("emission_width", params.emission_width),
        ] {
            if !(w > 0.0) {
                return Err(self
                    .err(ctx, pos(name), format!("{name} must be > 0, got {w}"))
                    .with_hint("the band's standard deviation in nm, e.g. 10"));
            }
        }
        let q = params.quantum_yield;
        if !(0.0..=1.0).contains(&q) {
            return Err(self
                .err(
                    ctx,
                    pos("quantum_yield"),
                    format!("quantum_yield must be in [0, 1], got {q}"),
                )
                .with_hint("the fraction of the absorbed energy that is re-emitted"));
        }
        if params.emission <= params.excitation {
            let p = at
                .get("emission")
                .or(at.get("excitation"))
                .copied()
                .unwrap_or(b.pos);
            return Err(self
                .err(
                    ctx,
                    p,
                    format!(
                        "emission ({} nm) must be Stokes-shifted to a longer wavelength than excitation ({} nm)",
                        params.emission, params.excitation
                    ),
                )
                .with_hint("fluorescence re-emits at longer wavelengths than it absorbs, e.g. excitation 380 emission 450"));
        }
        if let Err(msg) = params.validate() {
            return Err(self.err(ctx, b.pos, format!("fluorescent: {msg}")));
        }
        Ok(ir::Fluorescence::Parametric {
            params,
            reflectance,
        })
    }

    /// The `reflectance` of a `fluorescent { }` block: a float (flat), a colour (linear
    /// sRGB), `spectrum "name"` (a catalogue reflectance) or `spectrum { <λ, v>, ... }`
    /// (points, linear in between). Every value lies in [0, 1].
    pub(super) fn fluorescent_reflectance(
        &mut self,
        ctx: &Ctx,
        p: &Prop,
        v: &PropValue,
    ) -> Result<ir::SpectrumDesc> {
        use ir::SpectrumDesc as S;
        const HINT: &str = "a reflectance lies in [0, 1] (re-radiation is separate: quantum_yield)";
        match v {
            PropValue::Expr(e) => {
                if let ExprKind::Str(name) = &e.kind {
                    return Err(self
                        .err(ctx, e.pos, format!("a reflectance name needs `spectrum`: reflectance spectrum \"{name}\""))
                        .with_hint("reflectance 0.5, reflectance rgb <r, g, b>, reflectance spectrum \"colorchecker:3\" or reflectance spectrum { <400, 0.1>, <700, 0.8> }"));
                }
                match self.eval(ctx, e)? {
                    Num::F(x) => {
                        if !(0.0..=1.0).contains(&x) {
                            return Err(self
                                .err(ctx, e.pos, format!("reflectance {x} is outside [0, 1]"))
                                .with_hint(HINT));
                        }
                        Ok(S::Uniform(x))
                    }
                    Num::V(c) => {
                        if c.len() < 3 || c[3..].iter().any(|&x| x != 0.0) {
                            return Err(self
                                .err(ctx, e.pos, format!("a reflectance colour has 3 components (red, green, blue), found {}", c.len()))
                                .with_hint("rgb <r, g, b> (filter and transmit have no meaning here)"));
                        }
                        let rgb = [c[0], c[1], c[2]];
                        if rgb.iter().any(|x| !(0.0..=1.0).contains(x)) {
                            return Err(self
                                .err(
                                    ctx,
                                    e.pos,
                                    format!(
                                        "reflectance rgb <{}, {}, {}> is outside [0, 1]",
                                        rgb[0], rgb[1], rgb[2]
                                    ),
                                )
                                .with_hint(HINT));
                        }
                        Ok(S::Rgb(rgb))
                    }
                }
            }
            PropValue::List(list) => {
                if let [e] = list.as_slice() {
                    if let ExprKind::Str(name) = &e.kind {
                        if crate::spectral::named::lookup(name).is_none() {
                            return Err(self
                                .err(ctx, e.pos, format!("unknown spectrum \"{name}\""))
                                .with_hint("colorchecker:<patch> (1–24 or a name such as \"dark skin\"), or a CIE illuminant; see grammar/pov.ebnf"));
                        }
                        return Ok(S::Named(name.clone()));
                    }
                }
                if list.len() < 2 {
                    return Err(self
                        .err(ctx, p.pos, format!("a spectrum needs at least 2 points <λ, value>, found {}", list.len()))
                        .with_hint("spectrum { <400, 0.1>, <700, 0.8> } (λ in nm, ascending; linear in between)"));
                }
                let (mut wavelengths, mut values) = (Vec::new(), Vec::new());
                for e in list {
                    let (l, x) = match self.eval(ctx, e)? {
                        Num::V(v) if v.len() == 2 => (v[0], v[1]),
                        _ => {
                            return Err(self
                                .err(ctx, e.pos, "a spectrum point is a 2-vector <λ, value>")
                                .with_hint("spectrum { <400, 0.1>, <700, 0.8> } (λ in nm)"));
                        }
                    };
                    if !(l > 0.0) {
                        return Err(self
                            .err(ctx, e.pos, format!("wavelength {l} nm must be > 0"))
                            .with_hint("λ in nm, e.g. <550, 0.5>"));
                    }
                    if let Some(&prev) = wavelengths.last() {
                        if l <= prev {
                            return Err(self
                                .err(
                                    ctx,
                                    e.pos,
                                    format!("wavelengths must ascend: {l} nm after {prev} nm"),
                                )
                                .with_hint("write the points in increasing λ, each λ once"));
                        }
                    }
                    if !(0.0..=1.0).contains(&x) {
                        return Err(self
                            .err(
                                ctx,
                                e.pos,
                                format!("reflectance {x} at {l} nm is outside [0, 1]"),
                            )
                            .with_hint(HINT));
                    }
                    wavelengths.push(l);
                    values.push(x);
                }
                Ok(S::Pointwise {
                    wavelengths,
                    values,
                })
            }
            _ => Err(self.err(ctx, p.pos, "expected a reflectance")),
        }
    }
}

/// The argument of spektral's `fluorescent` finish for `f` (grammar/pov.ebnf): the BFC file
/// name as the scene gave it, or the parametric block (numbers in their shortest exact
/// form, so the POV front end reads back the same IR).
pub(super) fn fluorescent_sdl(f: &crate::ir::Fluorescence, span: &Span) -> Result<String> {
    use crate::ir::Fluorescence;
    Ok(match f {
        Fluorescence::File { filename, .. } => pov_string(filename),
        Fluorescence::Parametric {
            params: p,
            reflectance,
        } => {
            let r = match reflectance {
                SpectrumDesc::Uniform(v) => num(*v),
                SpectrumDesc::Rgb(c) => format!("rgb {}", rgbs(*c)),
                SpectrumDesc::Pointwise {
                    wavelengths,
                    values,
                } => {
                    let pts: Vec<String> = wavelengths
                        .iter()
                        .zip(values)
                        .map(|(l, v)| format!("<{}, {}>", num(*l), num(*v)))
                        .collect();
                    format!("spectrum {{ {} }}", pts.join(", "))
                }
                SpectrumDesc::Named(n) => format!("spectrum {}", pov_string(n)),
                SpectrumDesc::Blackbody { .. } | SpectrumDesc::Texture(_) => {
                    return Err(Diagnostic::at(
                        span,
                        "a fluorescent bsdf with a blackbody or textured reflectance has no POV form (spektral's `fluorescent` finish takes a float, a colour or a spectrum)",
                    ));
                }
            };
            format!(
                "{{ excitation {} excitation_width {} emission {} emission_width {} quantum_yield {} reflectance {r} }}",
                p.excitation, p.excitation_width, p.emission, p.emission_width, p.quantum_yield
            )
        }
    })
}

impl W {
    /// A fluorescent BSDF as spektral's `finish { fluorescent … }`.
    pub(super) fn fluorescent(&mut self, f: &ir::Fluorescence, span: &Span) -> Result<String> {
        // spektral's extension, exactly what the reader above takes back; POV-Ray itself
        // has no re-radiation, so a diffuse stand-in is given in a comment.
        let diagonal = crate::format::fluorescence_diagonal(f, span)?;
        let c = self.rgb(&diagonal, span, true, "fluorescent reflectance")?;
        self.note(format!(
            "{span}: the fluorescent bsdf ({}) is written as spektral's `finish {{ fluorescent }}` extension, which POV-Ray 3.7 does not read: for POV-Ray, use the diffuse stand-in in the comment beside it (its ordinary reflectance)",
            f.describe()
        ));
        Ok(format!(
            "  // for POV-Ray 3.7: pigment {{ color rgb {} }} finish {{ ambient 0 diffuse 1 }}\n  finish {{ fluorescent {} }}\n",
            rgbs(c),
            fluorescent_sdl(f, span)?
        ))
    }
}
