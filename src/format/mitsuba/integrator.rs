//! Integrator plugins: `path`, `direct`, `ptracer`, `volpath`, `volpathmis` (media), the
//! differentiable integrators of Mitsuba's JIT variants read as the image they render
//! (`prb`, `prb_basic`, `prb_projective` as `path`, `prbvolpath` as `volpath`,
//! `direct_projective` as `direct`: their primal images are those integrators' own; only
//! their gradients differ, which spektral does not compute), and the wrappers `moment` (the nested integrator's image plus its first and second moments as
//! extra channels, as Mitsuba writes them; Mitsuba's test suite uses it for variance images)
//! and `stokes` (polarization), and `aov` (its nested integrators' images and the
//! arbitrary output variables listed in `aovs` as extra channels, in Mitsuba's layout), and
//! `depth` (the distance to the first surface as the film's value; see `render::depth`).

use super::props::{Object, Prop, Props};
use super::scene::Reader;
use super::write::{Writer, esc};
use crate::diag::{Diagnostic, Result};
use crate::ir::{AovKind, AovOutput, Integrator};

/// The integrator types spektral reads, by XML name.
pub(crate) const PLUGINS: &[(&str, Reader<Integrator>)] = &[
    ("path", |p, _| integrator(p, "path")),
    ("direct", |p, _| integrator(p, "direct")),
    ("ptracer", |p, _| integrator(p, "ptracer")),
    ("volpath", |p, _| integrator(p, "volpath")),
    ("volpathmis", |p, _| integrator(p, "volpathmis")),
    ("prb", |p, _| differentiable(p, "prb")),
    ("prb_basic", |p, _| differentiable(p, "prb_basic")),
    ("prb_projective", |p, _| differentiable(p, "prb_projective")),
    ("prbvolpath", |p, _| differentiable(p, "prbvolpath")),
    ("direct_projective", |p, _| {
        differentiable(p, "direct_projective")
    }),
    ("moment", |p, _| {
        let (inner, name) = nested(p)?;
        Ok(Integrator::Moment {
            inner: Box::new(inner),
            name,
        })
    }),
    ("stokes", |p, _| {
        Ok(Integrator::Stokes {
            inner: Box::new(nested(p)?.0),
        })
    }),
    ("aov", |p, _| aov(p)),
    ("depth", |p, _| {
        // Mitsuba's depth reads what its sampling base reads and nothing more.
        props_of_sampling_base(p, "depth")?;
        Ok(Integrator::Depth)
    }),
];

/// The properties every sampling integrator of Mitsuba 3.9.1 reads (hide_emitters and the
/// scheduling ones), for one that reads no others.
fn props_of_sampling_base(props: &Props, ty: &str) -> Result<()> {
    props.boolean("hide_emitters", false)?;
    let scheduling = scheduling(props, ty)?;
    props.finish(&[&["hide_emitters"][..], &scheduling].concat())
}

/// Mitsuba 3.9.1's `aov`: `aovs` (required) lists `name:type` pairs separated by commas or
/// spaces; any number of nested integrators (sampling ones: not `ptracer`).
fn aov(props: &Props) -> Result<Integrator> {
    let Some((list, prop)) = props.string("aovs")? else {
        return Err(Diagnostic::at(
            &props.span,
            "integrator \"aov\" needs the string \"aovs\" (Mitsuba 3.9.1 requires it too)",
        )
        .with_hint("e.g. <string name=\"aovs\" value=\"dd:depth, nn:sh_normal\"/>"));
    };
    let mut outputs = Vec::new();
    for item in list.split([',', ' ']).filter(|t| !t.is_empty()) {
        let parts: Vec<&str> = item.split(':').filter(|t| !t.is_empty()).collect();
        let [name, kind] = parts[..] else {
            return Err(Diagnostic::at(
                &prop.value_span,
                format!("AOV \"{item}\" of integrator \"aov\" is not a <name>:<type> pair"),
            )
            .with_hint(
                "e.g. \"dd:depth\"; Mitsuba 3.9.1 warns on it and then misreads it or crashes",
            ));
        };
        let kind = AovKind::from_name(kind).ok_or_else(|| {
            Diagnostic::at(
                &prop.value_span,
                format!("invalid AOV type \"{kind}\" in \"{item}\" (Mitsuba 3.9.1 refuses it too)"),
            )
            .with_hint(if kind == "duv_dx" || kind == "duv_dy" {
                "spektral does not write the uv screen-space partials (duv_dx, duv_dy) yet".to_string()
            } else {
                "types: albedo, depth, position, uv, geo_normal, sh_normal, dp_du, dp_dv, prim_index, shape_index".to_string()
            })
        })?;
        outputs.push(AovOutput {
            name: name.to_string(),
            kind,
        });
    }
    props.boolean("hide_emitters", false)?;
    let scheduling = scheduling(props, "aov")?;
    let mut integrators = Vec::new();
    for (o, p) in props.objects("integrator") {
        match o {
            Object::Integrator(Integrator::ParticleTracer { .. }) => {
                return Err(Diagnostic::at(
                    &p.span,
                    "integrator \"aov\" nests sampling integrators only, not ptracer (as in Mitsuba 3.9.1)",
                ));
            }
            Object::Integrator(
                i
                @ (Integrator::Moment { .. } | Integrator::Stokes { .. } | Integrator::Aov { .. }),
            ) => {
                return Err(Diagnostic::at(
                    &p.span,
                    format!(
                        "integrator \"aov\" cannot nest a {} integrator in spektral",
                        i.plugin_name()
                    ),
                ));
            }
            Object::Integrator(i) => integrators.push((p.name.clone(), i.clone())),
            _ => unreachable!("objects of the integrator category are integrators"),
        }
    }
    props.finish(
        &[
            &["aovs", "hide_emitters", "nested integrators"][..],
            &scheduling,
        ]
        .concat(),
    )?;
    Ok(Integrator::Aov {
        outputs,
        integrators,
    })
}

/// What Mitsuba 3.9.1's sampling integrators read beside their own parameters, none of
/// which changes the expected image: `samples_per_pass` (how the samples are split into
/// passes; Mitsuba deprecates it), `block_size` (the tile size; not on `ptracer`) and `timeout` (a wall-clock
/// limit in seconds, −1 none, after which Mitsuba stops early and keeps a noisier image;
/// spektral always takes every sample).
fn scheduling(props: &Props, ty: &str) -> Result<Vec<&'static str>> {
    props.int_in("samples_per_pass", 0, 0, u32::MAX as i64)?;
    props.float("timeout")?;
    let mut reads = vec!["samples_per_pass", "timeout"];
    if ty != "ptracer" {
        props.int_in("block_size", 0, 0, u32::MAX as i64)?;
        reads.push("block_size");
    }
    Ok(reads)
}

fn integrator(props: &Props, ty: &str) -> Result<Integrator> {
    let hide_emitters = props.boolean("hide_emitters", false)?;
    let scheduling = scheduling(props, ty)?;
    if ty == "direct" {
        // Mitsuba: `shading_samples` sets both counts and excludes the other two.
        let shading = props.int_in("shading_samples", 1, 0, 1 << 20)? as u32;
        if props.has("shading_samples")
            && (props.has("emitter_samples") || props.has("bsdf_samples"))
        {
            return Err(Diagnostic::at(
                &props.span,
                "integrator \"direct\": give either shading_samples or emitter_samples/bsdf_samples, not both",
            ));
        }
        let emitter_samples = props.int_in("emitter_samples", shading as i64, 0, 1 << 20)? as u32;
        let bsdf_samples = props.int_in("bsdf_samples", shading as i64, 0, 1 << 20)? as u32;
        props.finish(
            &[
                &[
                    "shading_samples",
                    "emitter_samples",
                    "bsdf_samples",
                    "hide_emitters",
                ][..],
                &scheduling,
            ]
            .concat(),
        )?;
        return Ok(Integrator::Direct {
            emitter_samples,
            bsdf_samples,
            hide_emitters,
        });
    }
    let max_depth = props.int_in("max_depth", -1, -1, i32::MAX as i64)? as i32;
    let rr_depth = props.int_in("rr_depth", 5, 1, u32::MAX as i64)? as u32;
    if ty == "ptracer" {
        props.finish(&[&["max_depth", "rr_depth", "hide_emitters"][..], &scheduling].concat())?;
        return Ok(Integrator::ParticleTracer {
            max_depth,
            rr_depth,
            hide_emitters,
        });
    }
    if ty == "volpath" || ty == "volpathmis" {
        // volpathmis's `use_spectral_mis` (default true) switches its spectral MIS off,
        // which makes it volpath's estimator.
        let spectral_mis = ty == "volpathmis" && props.boolean("use_spectral_mis", true)?;
        let mut reads = vec!["max_depth", "rr_depth", "hide_emitters"];
        if ty == "volpathmis" {
            reads.push("use_spectral_mis");
        }
        props.finish(&[&reads[..], &scheduling].concat())?;
        return Ok(Integrator::VolPath {
            max_depth,
            rr_depth,
            hide_emitters,
            spectral_mis,
        });
    }
    props.finish(&[&["max_depth", "rr_depth", "hide_emitters"][..], &scheduling].concat())?;
    Ok(Integrator::Path {
        max_depth,
        rr_depth,
        hide_emitters,
    })
}

/// Mitsuba 3.9.1's differentiable integrators (Python plugins of its `llvm_ad_*` and
/// `cuda_ad_*` variants). Their defaults differ from `path`'s: max_depth 6, rr_depth 5. The
/// projective ones also read how many samples estimate each gradient term (`sppc`, `sppp`,
/// `sppi`) and how silhouettes are guided (`guiding`, `guiding_proj`, `guiding_rounds`),
/// none of which changes the image; `direct_projective` reads max_depth and rr_depth but
/// always renders direct light (Mitsuba sets both to 2).
fn differentiable(props: &Props, ty: &str) -> Result<Integrator> {
    let hide_emitters = props.boolean("hide_emitters", false)?;
    let max_depth = props.int_in("max_depth", 6, -1, i32::MAX as i64)? as i32;
    let rr_depth = props.int_in("rr_depth", 5, 1, u32::MAX as i64)? as u32;
    let mut reads = vec!["max_depth", "rr_depth", "hide_emitters"];
    reads.extend(scheduling(props, ty)?);
    if ty.ends_with("_projective") {
        for n in ["sppc", "sppp", "sppi", "guiding_rounds"] {
            props.int_in(n, 0, 0, u32::MAX as i64)?;
        }
        props.boolean("guiding_proj", true)?;
        if let Some((g, p)) = props.string("guiding")? {
            if !["none", "grid", "octree"].contains(&g) {
                return Err(Diagnostic::at(
                    &p.value_span,
                    format!("integrator \"{ty}\": unknown guiding \"{g}\""),
                )
                .with_hint("Mitsuba's guiding modes are none, grid and octree"));
            }
        }
        reads.extend([
            "sppc",
            "sppp",
            "sppi",
            "guiding",
            "guiding_proj",
            "guiding_rounds",
        ]);
    }
    props.finish(&reads)?;
    Ok(match ty {
        "prbvolpath" => Integrator::VolPath {
            max_depth,
            rr_depth,
            hide_emitters,
            spectral_mis: false,
        },
        "direct_projective" => Integrator::Direct {
            emitter_samples: 1,
            bsdf_samples: 1,
            hide_emitters,
        },
        _ => Integrator::Path {
            max_depth,
            rr_depth,
            hide_emitters,
        },
    })
}

/// The one integrator a wrapper (`moment`, `stokes`) holds, and its name (Mitsuba names
/// the moments' channels after it; an unnamed one is `_arg_N`). Mitsuba's `moment` takes
/// several; spektral one.
fn nested(props: &Props) -> Result<(Integrator, String)> {
    let inner: Vec<(&Object, &Prop)> = props.objects("integrator");
    props.finish(&["one nested integrator"])?;
    match inner.as_slice() {
        [(Object::Integrator(Integrator::Moment { .. } | Integrator::Stokes { .. }), p)] => {
            Err(Diagnostic::at(
                &p.span,
                format!(
                    "{} cannot wrap another moment or stokes integrator in spektral",
                    props.what
                ),
            ))
        }
        [(Object::Integrator(i), p)] => Ok((i.clone(), p.name.clone())),
        [] => Err(Diagnostic::at(
            &props.span,
            format!("{} needs a nested integrator", props.what),
        )
        .with_hint("e.g. <integrator type=\"moment\"><integrator type=\"path\"/></integrator>")),
        [_, (_, p), ..] => Err(Diagnostic::at(
            &p.span,
            format!(
                "{} takes one nested integrator, found a second one",
                props.what
            ),
        )),
        _ => unreachable!(),
    }
}

// ---------------------------------------------------------------------------------------------
// Writing.

impl Writer<'_> {
    pub(crate) fn integrator(&mut self, i: &Integrator) -> Result<()> {
        self.integrator_named(i, None)
    }

    /// An integrator element, with a `name` unless it is none or Mitsuba's automatic one.
    fn integrator_named(&mut self, i: &Integrator, name: Option<&str>) -> Result<()> {
        match name.filter(|n| !n.starts_with("_arg_")) {
            Some(n) => self.open(&format!(
                "<integrator type=\"{}\" name=\"{}\">",
                i.plugin_name(),
                esc(n)
            )),
            None => self.open(&format!("<integrator type=\"{}\">", i.plugin_name())),
        }
        match i {
            Integrator::Path {
                max_depth,
                rr_depth,
                hide_emitters,
            }
            | Integrator::ParticleTracer {
                max_depth,
                rr_depth,
                hide_emitters,
            }
            | Integrator::VolPath {
                max_depth,
                rr_depth,
                hide_emitters,
                ..
            } => {
                self.line(&format!(
                    "<integer name=\"max_depth\" value=\"{max_depth}\"/>"
                ));
                if *rr_depth > i32::MAX as u32 {
                    return Err(Diagnostic::new(format!(
                        "rr_depth {rr_depth} is out of Mitsuba's range (a 32-bit signed integer)"
                    )));
                }
                self.line(&format!(
                    "<integer name=\"rr_depth\" value=\"{rr_depth}\"/>"
                ));
                self.line(&format!(
                    "<boolean name=\"hide_emitters\" value=\"{hide_emitters}\"/>"
                ));
            }
            Integrator::Direct {
                emitter_samples,
                bsdf_samples,
                hide_emitters,
            } => {
                self.line(&format!(
                    "<integer name=\"emitter_samples\" value=\"{emitter_samples}\"/>"
                ));
                self.line(&format!(
                    "<integer name=\"bsdf_samples\" value=\"{bsdf_samples}\"/>"
                ));
                self.line(&format!(
                    "<boolean name=\"hide_emitters\" value=\"{hide_emitters}\"/>"
                ));
            }
            Integrator::Stokes { inner } => self.integrator(inner)?,
            Integrator::Depth => {}
            Integrator::Aov {
                outputs,
                integrators,
            } => {
                let list: Vec<String> = outputs
                    .iter()
                    .map(|o| format!("{}:{}", o.name, o.kind.name()))
                    .collect();
                self.line(&format!(
                    "<string name=\"aovs\" value=\"{}\"/>",
                    esc(&list.join(","))
                ));
                for (name, i) in integrators {
                    self.integrator_named(i, Some(name))?;
                }
            }
            // The nested integrator's name keeps the moments' channel names.
            Integrator::Moment { inner, name } => self.integrator_named(inner, Some(name))?,
        }
        self.close("integrator");
        Ok(())
    }
}
