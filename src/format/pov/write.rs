//! `ir::Scene` → POV-Ray 3.7 SDL, for the part of the IR that POV-Ray can express.
//!
//! The output reads in POV-Ray 3.7 (`povray +Iout.pov +W.. +H..`) and in spektral's own POV
//! front end (`parse::pov`), which reads it back into an IR with the same shapes. The
//! mapping is the inverse of `parse::pov::lower` wherever that one is invertible:
//!
//! - **Coordinates.** POV-Ray is left-handed; every point and vector gets its z negated
//!   (F = diag(1, 1, −1)) and an object transform M becomes F·M·F, written as one row-form
//!   `matrix <…>`. Inline and OBJ meshes are written as `mesh2` with their vertices already
//!   in POV world space (no matrix).
//! - **Camera.** The IR sensor's frame (left, up, dir, origin) becomes `location`, `right`
//!   (= −left, times `image_width/image_height`, so the film size comes from `+W`/`+H`),
//!   `up`, `sky` (= up) and `angle` (= fov_x, POV's `angle` is horizontal like `fov_x`).
//!   A `look_at` on the view axis is added: the point nearest the centre of the shapes'
//!   bounding box (it leaves the frame as it is, and it is the distance d below).
//!   Clip planes, the reconstruction filter and the sample count have no POV counterpart
//!   (a note says so when they are not Mitsuba's defaults); render with `+W` `+H` as in the
//!   header comment.
//! - **Lights.** A physical point light of intensity I falls off as 1/r²; POV's
//!   `light_source` doesn't. The colour is c = I / (π·d²), d the distance from the light
//!   to the `look_at` point: a diffuse surface at that distance looks as bright in both
//!   renderers (`parse::pov::lower` maps c back to I = π·c·d²). A shape's area emitter
//!   becomes `finish { emission L }` on a white pigment (seen, but POV does not light the
//!   scene with it) plus an approximating `light_source` at the shape's centre (nudged off
//!   a planar emitter along its normal) with intensity I = L·A/4 for closed shapes and
//!   meshes (a sphere's exact intensity) or L·A/2 for a one-sided rectangle or disk (its
//!   power spread over a hemisphere), then the same c = I/(π·d²); the emitting shape gets
//!   `no_shadow` so it does not block that light. A constant emitter becomes `background`
//!   (seen by missing rays, lights nothing).
//! - **Materials** (the front side of a `TwoSided`; POV surfaces are two-sided):
//!   diffuse ρ → `pigment { rgb ρ } finish { ambient 0 diffuse 1 }`; a conductor → a mirror
//!   `reflection { rgb F0 }` with F0 the normal-incidence Fresnel reflectance from η and k
//!   (times specular_reflectance), reduced to linear sRGB under D65 (an approximation: POV
//!   has no angle-dependent conductor Fresnel); a dielectric → `pigment { rgbf <T, 1> }`
//!   (the transmittance as a filter), Fresnel-weighted reflection, `conserve_energy` and
//!   `interior { ior int/ext }` (a catalogue glass by its n_d); a fluorescent BSDF →
//!   spektral's `finish { fluorescent … }` extension, exactly what the POV front end reads
//!   back (POV-Ray 3.7 does not read it: a comment beside it gives a diffuse stand-in).
//! - **Textures** on a diffuse reflectance, in POV's `uv_mapping` (whose uv on spheres and
//!   boxes differs from Mitsuba's; a note says so): a checkerboard → `checker` scaled by ½
//!   (Mitsuba's squares are ½ uv wide); a bitmap without raw, to_uv or a wrap mode other than
//!   repeat → `image_map` (absolute path, `interpolate 2` when bilinear, v flipped); other
//!   textures are an error naming them. `mask`, `bumpmap` and `normalmap` become their nested
//!   BSDF (the cut-out and the perturbed normals are dropped, with a note).
//! - **Spectra.** RGB and uniform values are written as they are; point-wise and blackbody
//!   spectra are reduced to linear sRGB (reflectances under D65), with a note.
//! - POV-Ray without radiosity has no diffuse interreflection: a note says so once.
//!
//! Anything else (an unknown named spectrum, a non-finite number, an unreadable OBJ) is an
//! error located at the IR node.

use crate::diag::{Diagnostic, Result, Span};
use crate::ir::{Bsdf, Emitter, Ior, Scene, SensorKind, Shape, ShapeKind, SpectrumDesc};
use crate::spectral::{Spectrum, cie, color};
use glam::{DMat3, DMat4, DVec3};
use std::fmt::Write as _;
use std::path::Path;

/// The translation of one scene into POV-Ray SDL.
#[derive(Clone, Debug, Default)]
pub struct EmittedPov {
    pub sdl: String,
    /// Approximations made, one per entry (each is also a `//` comment in `sdl`).
    pub notes: Vec<String>,
}

impl EmittedPov {
    /// Writes the SDL to `out_path` (creating its folder).
    pub fn write(&self, out_path: &Path) -> std::io::Result<()> {
        crate::format::write_atomically(out_path, self.sdl.as_bytes())
    }
}

/// Translates `scene` into POV-Ray 3.7 SDL meant to be written at `out_path` (only its
/// name is used, in the header comment).
pub fn to_pov(scene: &Scene, out_path: &Path) -> Result<EmittedPov> {
    let mut w = W {
        out: String::new(),
        notes: Vec::new(),
        target: DVec3::ZERO,
    };
    w.scene(scene, out_path)?;
    Ok(EmittedPov {
        sdl: w.out,
        notes: w.notes,
    })
}

struct W {
    out: String,
    notes: Vec<String>,
    /// The look_at point, in POV coordinates.
    target: DVec3,
}

fn fv(v: DVec3) -> DVec3 {
    DVec3::new(v.x, v.y, -v.z)
}

fn flip() -> DMat4 {
    DMat4::from_diagonal(glam::DVec4::new(1.0, 1.0, -1.0, 1.0))
}

/// A number as POV reads it: shortest round-trip decimal, no "-0".
fn num(x: f64) -> String {
    if x == 0.0 { "0".into() } else { format!("{x}") }
}

fn vec3s(v: DVec3) -> String {
    format!("<{}, {}, {}>", num(v.x), num(v.y), num(v.z))
}

fn rgbs(c: [f64; 3]) -> String {
    format!("<{}, {}, {}>", num(c[0]), num(c[1]), num(c[2]))
}

/// A POV string literal (the escapes `parse::pov` reads).
fn pov_string(s: &str) -> String {
    format!("\"{}\"", s.replace('\\', "\\\\").replace('"', "\\\""))
}

/// The argument of spektral's `fluorescent` finish for `f` (grammar/pov.ebnf): the BFC file
/// name as the scene gave it, or the parametric block (numbers in their shortest exact
/// form, so the POV front end reads back the same IR).
fn fluorescent_sdl(f: &crate::ir::Fluorescence, span: &Span) -> Result<String> {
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

/// The POV spotlight `radius` (falloff = cutoff, tightness 0) whose profile halves where
/// Mitsuba's linear ramp from `beam` to `cutoff` does, at (beam + cutoff)/2: the inverse of
/// the POV front end's `spot_cone`. A ramp wider than POV's widest (radius 0) gets radius 0.
fn pov_radius_for(beam: f64, cutoff: f64) -> f64 {
    use super::eval::pov_spot_profile;
    if beam >= cutoff {
        return cutoff;
    }
    let half = 0.5 * (beam + cutoff);
    let (mut lo, mut hi) = (0.0, cutoff);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if pov_spot_profile(mid, cutoff, 0.0, half) > 0.5 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    0.5 * (lo + hi)
}

fn finite(span: &Span, what: &str, xs: &[f64]) -> Result<()> {
    if xs.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(Diagnostic::at(
            span,
            format!("{what} is not finite: POV-Ray cannot hold it"),
        ))
    }
}

/// Linear sRGB of a spectrum: reflectances under D65 (white → 1), emission as radiance
/// relative to D65 of luminance 1 (what an RGB emitter value means).
fn spectrum_srgb(s: &Spectrum, reflectance: bool) -> [f64; 3] {
    let mut xyz = [0.0f64; 3];
    let mut norm = 0.0;
    let mut l = 360.0f32;
    while l <= 830.0 {
        let c = cie::cmf(l);
        let v = s.eval_at(l) as f64;
        let e = if reflectance { cie::d65(l) as f64 } else { 1.0 };
        for k in 0..3 {
            xyz[k] += c[k] as f64 * v * e;
        }
        norm += c[1] as f64 * e;
        l += 1.0;
    }
    if !reflectance {
        // 1 nm steps: ∫ S·ȳ dλ / ∫ ȳ dλ.
        norm = (360..=830).map(|l| cie::cmf(l as f32)[1] as f64).sum();
    }
    let xyz = xyz.map(|v| (v / norm) as f32);
    color::xyz_to_linear_srgb(xyz).map(|v| v as f64)
}

impl W {
    fn note(&mut self, msg: impl Into<String>) {
        let msg = msg.into();
        if !self.notes.contains(&msg) {
            let _ = writeln!(self.out, "// note: {msg}");
            self.notes.push(msg);
        }
    }

    /// A spectrum for a non-emitter role (η, k, specular_reflectance), as a curve: the
    /// renderer's own reading of it (RGB η and k clamped as Mitsuba does).
    fn curve(&mut self, d: &SpectrumDesc, span: &Span) -> Result<Spectrum> {
        crate::ir::resolve::curve(d, crate::ir::resolve::Role::ComplexIor, span)
    }

    /// An RGB colour for a spectrum; `reflectance` picks D65 weighting for non-RGB spectra.
    fn rgb(
        &mut self,
        d: &SpectrumDesc,
        span: &Span,
        reflectance: bool,
        what: &str,
    ) -> Result<[f64; 3]> {
        let c = match d {
            SpectrumDesc::Uniform(v) => [*v; 3],
            SpectrumDesc::Rgb(c) => *c,
            SpectrumDesc::Named(name) => {
                return Err(Diagnostic::at(
                    span,
                    format!("{what}: named spectrum '{name}' has no POV-Ray form"),
                ));
            }
            SpectrumDesc::Texture(t) => {
                return Err(Diagnostic::at(
                    t.span(),
                    format!("{what}: a {} texture has no POV-Ray form here", t.plugin()),
                ));
            }
            other => {
                let s = self.curve(other, span)?;
                self.note(format!(
                    "{span}: the {what} spectrum is reduced to linear sRGB (POV-Ray colours are RGB)"
                ));
                spectrum_srgb(&s, reflectance)
            }
        };
        finite(span, what, &c)?;
        Ok(c)
    }

    fn scene(&mut self, scene: &Scene, out_path: &Path) -> Result<()> {
        let film = &scene.sensor.film;
        let name = out_path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_else(|| "scene.pov".into());
        let _ = writeln!(
            self.out,
            "// Written by spektral (emit::pov). Render with\n//   povray +I{name} +W{} +H{} +FN\n#version 3.7;\n",
            film.width, film.height
        );
        let (max_depth, _, hide_emitters) = scene.integrator.as_path();
        // POV's trace level counts the camera ray's hits: a Mitsuba depth of d allows d−1
        // specular bounces after the first hit.
        let level = if max_depth < 0 {
            16
        } else {
            (max_depth - 1).max(1)
        };
        let _ = writeln!(
            self.out,
            "global_settings {{ assumed_gamma 1.0 max_trace_level {level} }}\n"
        );
        self.note("POV-Ray without radiosity has no diffuse interreflection: only direct light, mirrors and refraction");
        if hide_emitters {
            self.note("hide_emitters has no POV-Ray counterpart: emitters stay visible");
        }
        self.camera(scene)?;
        for e in &scene.emitters {
            self.emitter(e)?;
        }
        let mut one_sided = false;
        for s in &scene.shapes {
            if matches!(
                s.bsdf,
                Some(Bsdf::Diffuse { .. }) | Some(Bsdf::Conductor { .. })
            ) {
                one_sided = true;
            }
            self.shape(s)?;
        }
        if one_sided {
            self.note("one-sided BSDFs (black from the back in Mitsuba) are two-sided in POV-Ray");
        }
        Ok(())
    }

    /// World-space bounding box of the shapes, in IR coordinates.
    fn bounds(scene: &Scene) -> Option<(DVec3, DVec3)> {
        let mut lo = DVec3::splat(f64::INFINITY);
        let mut hi = DVec3::splat(f64::NEG_INFINITY);
        let mut add = |p: DVec3| {
            if p.is_finite() {
                lo = lo.min(p);
                hi = hi.max(p);
            }
        };
        for s in &scene.shapes {
            match &s.kind {
                ShapeKind::Mesh(m) => m
                    .positions
                    .iter()
                    .for_each(|&p| add(s.to_world.transform_point3(p))),
                _ => {
                    for i in 0..8 {
                        let c = DVec3::new(
                            if i & 1 == 0 { -1.0 } else { 1.0 },
                            if i & 2 == 0 { -1.0 } else { 1.0 },
                            if i & 4 == 0 { -1.0 } else { 1.0 },
                        );
                        add(s.to_world.transform_point3(c));
                    }
                }
            }
        }
        (lo.x <= hi.x).then_some((lo, hi))
    }

    fn camera(&mut self, scene: &Scene) -> Result<()> {
        let s = &scene.sensor;
        let fov_x = match s.kind {
            SensorKind::Perspective { fov_x } => fov_x,
            SensorKind::ThinLens { fov_x, .. } => {
                self.note(format!(
                    "{}: the thin lens is written as a pinhole camera (no depth of field)",
                    s.span
                ));
                fov_x
            }
            SensorKind::Orthographic => {
                return Err(Diagnostic::at(
                    &s.span,
                    "an orthographic sensor has no POV-Ray translation yet",
                ));
            }
        };
        let m = s.to_world;
        finite(&s.span, "the camera transform", &m.to_cols_array())?;
        let (left0, up0, dir0, o) = (
            m.x_axis.truncate(),
            m.y_axis.truncate(),
            m.z_axis.truncate(),
            m.w_axis.truncate(),
        );
        let dir = dir0.normalize_or_zero();
        let left = up0.cross(dir).normalize_or_zero();
        if dir == DVec3::ZERO || left == DVec3::ZERO {
            return Err(Diagnostic::at(&s.span, "the camera's frame is degenerate"));
        }
        if left0.dot(left) < 0.0 {
            self.note(format!(
                "{}: the camera is mirrored: POV-Ray's camera is written unmirrored",
                s.span
            ));
        }
        let up = dir.cross(left);
        if s.near_clip > 0.0101 || s.far_clip < 9999.0 {
            self.note(format!(
                "{}: clip planes (near {}, far {}) have no POV-Ray counterpart",
                s.span, s.near_clip, s.far_clip
            ));
        }
        // look_at on the view axis, nearest the centre of the shapes.
        let t = match Self::bounds(scene) {
            Some((lo, hi)) => {
                let c = 0.5 * (lo + hi);
                let t = (c - o).dot(dir);
                if t > 1e-6 * (c - o).length() {
                    t
                } else {
                    (c - o).length().max(1.0)
                }
            }
            None => 1.0,
        };
        let target = o + dir * t;
        self.target = fv(target);
        let _ = writeln!(
            self.out,
            "camera {{\n  perspective\n  location {}\n  right {}*image_width/image_height\n  up {}\n  direction {}\n  sky {}\n  angle {}\n  look_at {}\n}}\n",
            vec3s(fv(o)),
            vec3s(fv(-left)),
            vec3s(fv(up)),
            vec3s(fv(dir)),
            vec3s(fv(up)),
            num(fov_x),
            vec3s(self.target),
        );
        Ok(())
    }

    /// The POV colour of a light of intensity `i` (W/sr per unit) at POV position `p`.
    fn light_colour(&self, i: [f64; 3], p: DVec3) -> [f64; 3] {
        let d2 = (p - self.target).length_squared().max(1e-12);
        i.map(|v| v / (std::f64::consts::PI * d2))
    }

    fn emitter(&mut self, e: &Emitter) -> Result<()> {
        match e {
            Emitter::Point {
                position,
                intensity,
                span,
            } => {
                finite(span, "the light's position", &position.to_array())?;
                let i = self.rgb(intensity, span, false, "point light intensity")?;
                let p = fv(*position);
                let c = self.light_colour(i, p);
                let _ = writeln!(
                    self.out,
                    "// point light, intensity {} = colour · π · d², d = {} (distance to look_at)\nlight_source {{ {} color rgb {} }}\n",
                    rgbs(i),
                    num((p - self.target).length()),
                    vec3s(p),
                    rgbs(c)
                );
            }
            Emitter::Constant { radiance, span } => {
                let c = self.rgb(radiance, span, false, "constant emitter radiance")?;
                self.note(format!(
                    "{span}: the constant emitter becomes background {}: seen by rays that miss, but it lights nothing in POV-Ray",
                    rgbs(c)
                ));
                let _ = writeln!(self.out, "background {{ color rgb {} }}\n", rgbs(c));
            }
            Emitter::Spot {
                to_world,
                intensity,
                cutoff_angle,
                beam_width,
                texture,
                span,
            } => {
                if texture.is_some() {
                    return Err(Diagnostic::at(
                        span,
                        "a `spot` emitter with a texture has no POV-Ray form (POV-Ray's spotlights project no image)",
                    )
                    .with_hint("remove the spot's texture to translate it"));
                }
                let pos = to_world.transform_point3(DVec3::ZERO);
                let axis = to_world.transform_vector3(DVec3::Z);
                finite(
                    span,
                    "the spot light's frame",
                    &[pos, axis].map(|v| v.to_array()).concat(),
                )?;
                let i = self.rgb(intensity, span, false, "spot light intensity")?;
                let p = fv(pos);
                let c = self.light_colour(i, p);
                let radius = pov_radius_for(*beam_width, *cutoff_angle);
                self.note(format!(
                    "{span}: spot light: POV-Ray's falloff is smooth in cos θ between radius and falloff, Mitsuba's linear in θ between beam_width and cutoff_angle; radius {} makes both halve at the same angle",
                    num(radius)
                ));
                let _ = writeln!(
                    self.out,
                    "// spot light, intensity {} = colour · π · d², d = {} (distance to look_at)\nlight_source {{ {} color rgb {} spotlight radius {} falloff {} tightness 0 point_at {} }}\n",
                    rgbs(i),
                    num((p - self.target).length()),
                    vec3s(p),
                    rgbs(c),
                    num(radius),
                    num(*cutoff_angle),
                    vec3s(fv(pos + axis.normalize()))
                );
            }
            Emitter::Directional {
                direction,
                irradiance,
                span,
            } => {
                finite(span, "the light's direction", &direction.to_array())?;
                let e = self.rgb(irradiance, span, false, "directional irradiance")?;
                let c = e.map(|v| v / std::f64::consts::PI);
                // POV-Ray's parallel rays start on the plane through the light's location:
                // put it far away so every object casts its shadow.
                let from = self.target - fv(*direction) * 1e5;
                let _ = writeln!(
                    self.out,
                    "// directional light, irradiance {} = colour · π\nlight_source {{ {} color rgb {} parallel point_at {} }}\n",
                    rgbs(e),
                    vec3s(from),
                    rgbs(c),
                    vec3s(self.target)
                );
            }
            Emitter::Projector { span, .. } => {
                return Err(Diagnostic::at(
                    span,
                    "a `projector` emitter has no POV-Ray form in spektral",
                ));
            }
            Emitter::Envmap { span, .. } => {
                return Err(Diagnostic::at(
                    span,
                    "an `envmap` emitter has no POV-Ray form in spektral (POV-Ray's sky_sphere lights nothing)",
                ));
            }
            Emitter::Area { span, .. } => {
                return Err(Diagnostic::at(
                    span,
                    "an area emitter outside a shape has no POV-Ray form",
                ));
            }
        }
        Ok(())
    }

    /// A float parameter of the Disney BSDFs as one number: a checkerboard of two numbers
    /// becomes their mean (with a note); other textures are errors.
    fn disney_float(&mut self, d: &SpectrumDesc, span: &Span, what: &str) -> Result<f64> {
        if let SpectrumDesc::Texture(t) = d {
            if let crate::ir::Texture::Checkerboard {
                color0: SpectrumDesc::Uniform(a),
                color1: SpectrumDesc::Uniform(b),
                ..
            } = &**t
            {
                let m = 0.5 * (a + b);
                self.note(format!(
                    "{span}: {what} is a checkerboard of {} and {}: POV-Ray gets their mean {}",
                    num(*a),
                    num(*b),
                    num(m)
                ));
                return Ok(m);
            }
        }
        Ok(self.rgb(d, span, false, what)?[0])
    }

    /// Pigment, finish and interior text for a shape's BSDF (None = Mitsuba's default).
    fn material(&mut self, bsdf: Option<&Bsdf>, span: &Span) -> Result<String> {
        let Some(mut b) = bsdf else {
            return Ok("  pigment { color rgb 0.5 }\n  finish { ambient 0 diffuse 1 }\n".into());
        };
        while let Bsdf::TwoSided { front, back } = b {
            if front != back {
                self.note(format!(
                    "{span}: a two-sided BSDF with a different back side: POV-Ray uses the front on both"
                ));
            }
            b = front;
        }
        Ok(match b {
            Bsdf::Diffuse {
                reflectance: SpectrumDesc::Texture(t),
            } => {
                let pigment = self.texture_pigment(t)?;
                format!("  pigment {{ {pigment} }}\n  finish {{ ambient 0 diffuse 1 }}\n")
            }
            // Documented approximations: POV renders the nested BSDF, without the
            // cut-outs or the perturbed normals.
            Bsdf::Mask { nested, .. }
            | Bsdf::BumpMap { nested, .. }
            | Bsdf::NormalMap { nested, .. } => {
                let name = match b {
                    Bsdf::Mask { .. } => "mask (its opacity)",
                    Bsdf::BumpMap { .. } => "bumpmap (its height texture)",
                    _ => "normalmap (its normal texture)",
                };
                self.note(format!(
                    "{span}: the {name} is dropped; POV-Ray renders the nested BSDF"
                ));
                return self.material(Some(nested), span);
            }
            Bsdf::Fluorescent(f) => {
                // spektral's extension, exactly what `parse::pov` reads back; POV-Ray itself
                // has no re-radiation, so a diffuse stand-in is given in a comment.
                let c = self.rgb(&f.diagonal(), span, true, "fluorescent reflectance")?;
                self.note(format!(
                    "{span}: the fluorescent bsdf ({}) is written as spektral's `finish {{ fluorescent }}` extension, which POV-Ray 3.7 does not read: for POV-Ray, use the diffuse stand-in in the comment beside it (its ordinary reflectance)",
                    f.describe()
                ));
                format!(
                    "  // for POV-Ray 3.7: pigment {{ color rgb {} }} finish {{ ambient 0 diffuse 1 }}\n  finish {{ fluorescent {} }}\n",
                    rgbs(c),
                    fluorescent_sdl(f, span)?
                )
            }
            Bsdf::Diffuse { reflectance } => {
                let c = self.rgb(reflectance, span, true, "diffuse reflectance")?;
                format!(
                    "  pigment {{ color rgb {} }}\n  finish {{ ambient 0 diffuse 1 }}\n",
                    rgbs(c)
                )
            }
            Bsdf::Conductor {
                eta,
                k,
                specular_reflectance,
            } => {
                let (eta, k, sr) = (
                    self.curve(eta, span)?,
                    self.curve(k, span)?,
                    self.curve(specular_reflectance, span)?,
                );
                let mut ls = Vec::new();
                let mut vs = Vec::new();
                for l in (360..=830).step_by(5) {
                    let l = l as f32;
                    let (n, kk) = (eta.eval_at(l) as f64, k.eval_at(l) as f64);
                    let f0 = ((n - 1.0).powi(2) + kk * kk) / ((n + 1.0).powi(2) + kk * kk);
                    ls.push(l);
                    vs.push((f0 * sr.eval_at(l) as f64) as f32);
                }
                let f0 = Spectrum::pointwise(ls, vs).map_err(|e| Diagnostic::at(span, e))?;
                let c = spectrum_srgb(&f0, true).map(|v| v.clamp(0.0, 1.0));
                finite(span, "conductor reflectance", &c)?;
                self.note(format!(
                    "{span}: the conductor becomes a mirror with its normal-incidence reflectance {} (POV-Ray has no conductor Fresnel)",
                    rgbs(c)
                ));
                format!(
                    "  pigment {{ color rgb 0 }}\n  finish {{ ambient 0 diffuse 0 reflection {{ rgb {} }} }}\n",
                    rgbs(c)
                )
            }
            Bsdf::Dielectric {
                int_ior,
                ext_ior,
                specular_reflectance,
                specular_transmittance,
            } => {
                let mut ior = |i: &Ior| -> Result<f64> {
                    Ok(match i {
                        Ior::Value(v) => *v,
                        Ior::Glass(name) => {
                            let (_, nd) = crate::format::glass_at_d_line(name, span)?;
                            self.note(format!(
                                "{span}: glass {name} becomes its n_d = {nd} (no dispersion)"
                            ));
                            nd
                        }
                        // POV's own law: written back as it came (below).
                        Ior::PovDispersion { ior, .. } => *ior,
                    })
                };
                // POV-Ray's `dispersion` is a property of the interior's own index.
                let dispersion = match (int_ior, ext_ior) {
                    (Ior::PovDispersion { dispersion, .. }, Ior::Value(e)) if *e == 1.0 => {
                        format!(" dispersion {}", num(*dispersion))
                    }
                    _ => String::new(),
                };
                let n = ior(int_ior)? / ior(ext_ior)?;
                finite(span, "the index of refraction", &[n])?;
                if *ext_ior != Ior::Value(1.0) {
                    self.note(format!(
                        "{span}: the exterior IOR is folded into a relative IOR {n}"
                    ));
                }
                if *specular_reflectance != SpectrumDesc::Uniform(1.0) {
                    self.note(format!(
                        "{span}: a dielectric's specular_reflectance is dropped (POV's reflection is Fresnel-weighted)"
                    ));
                }
                let t = self.rgb(specular_transmittance, span, true, "specular transmittance")?;
                format!(
                    "  pigment {{ color rgbf <{}, {}, {}, 1> }}\n  finish {{ ambient 0 diffuse 0 reflection {{ 0, 1 fresnel 1 }} conserve_energy }}\n  interior {{ ior {}{dispersion} }}\n",
                    num(t[0]),
                    num(t[1]),
                    num(t[2]),
                    num(n)
                )
            }
            Bsdf::RoughConductor {
                eta,
                k,
                specular_reflectance,
                ..
            } => {
                self.note(format!(
                    "{span}: roughconductor's roughness is dropped: POV-Ray has no microfacet reflection"
                ));
                let smooth = Bsdf::Conductor {
                    eta: eta.clone(),
                    k: k.clone(),
                    specular_reflectance: specular_reflectance.clone(),
                };
                return self.material(Some(&smooth), span);
            }
            Bsdf::RoughDielectric {
                int_ior,
                ext_ior,
                specular_reflectance,
                specular_transmittance,
                ..
            } => {
                self.note(format!(
                    "{span}: roughdielectric's roughness is dropped: POV-Ray has no microfacet refraction"
                ));
                let smooth = Bsdf::Dielectric {
                    int_ior: int_ior.clone(),
                    ext_ior: ext_ior.clone(),
                    specular_reflectance: specular_reflectance.clone(),
                    specular_transmittance: specular_transmittance.clone(),
                };
                return self.material(Some(&smooth), span);
            }
            Bsdf::Plastic {
                microfacet,
                int_ior,
                ext_ior,
                diffuse_reflectance,
                ..
            } => {
                let n = int_ior / ext_ior;
                finite(span, "the index of refraction", &[n])?;
                let c = self.rgb(diffuse_reflectance, span, true, "diffuse reflectance")?;
                let what = if microfacet.is_some() {
                    "roughplastic (roughness dropped)"
                } else {
                    "plastic"
                };
                self.note(format!(
                    "{span}: {what} becomes a diffuse pigment under a Fresnel-weighted mirror of ior {n}; the coating's (1 − F) losses and internal reflections are not modelled"
                ));
                format!(
                    "  pigment {{ color rgb {} }}\n  finish {{ ambient 0 diffuse 1 reflection {{ 0, 1 fresnel on }} }}\n  interior {{ ior {} }}\n",
                    rgbs(c),
                    num(n)
                )
            }
            Bsdf::ThinDielectric {
                int_ior,
                ext_ior,
                specular_transmittance,
                ..
            } => {
                let ior = |i: &Ior| -> Result<f64> {
                    Ok(match i {
                        Ior::Value(v) => *v,
                        Ior::Glass(name) => crate::format::glass_at_d_line(name, span)?.1,
                        Ior::PovDispersion { ior, .. } => *ior,
                    })
                };
                let n = (ior(int_ior)? / ior(ext_ior)?) as f32;
                finite(span, "the index of refraction", &[n as f64])?;
                let r = crate::optics::thin_reflectance(1.0, n) as f64;
                let t = self.rgb(specular_transmittance, span, true, "specular transmittance")?;
                self.note(format!(
                    "{span}: thindielectric becomes a filtering surface with ior 1 (no refraction) and a constant reflection {} (its normal-incidence 2R/(1+R)); POV has no angle-dependent thin-slab reflectance",
                    num(r)
                ));
                format!(
                    "  pigment {{ color rgbf <{}, {}, {}, 1> }}\n  finish {{ ambient 0 diffuse 0 reflection {{ {} }} }}\n  interior {{ ior 1 }}\n",
                    num(t[0] * (1.0 - r)),
                    num(t[1] * (1.0 - r)),
                    num(t[2] * (1.0 - r)),
                    num(r)
                )
            }
            Bsdf::Blend {
                weight,
                first,
                second,
            } => {
                let w = match weight {
                    SpectrumDesc::Uniform(v) => v.clamp(0.0, 1.0),
                    _ => 0.5,
                };
                let (pick, which) = if w > 0.5 {
                    (second, "second")
                } else {
                    (first, "first")
                };
                self.note(format!(
                    "{span}: blendbsdf (weight {w}) becomes its {which} BSDF: a POV finish cannot mix two materials"
                ));
                return self.material(Some(pick), span);
            }
            // POV-Ray has no polarization: Mitsuba's unpolarized behaviour (a polarizer passes
            // half the light, a retarder all of it, times the transmittance), as a clear
            // sheet with that `transmit`.
            Bsdf::Polarizer { transmittance, .. } | Bsdf::Retarder { transmittance, .. } => {
                let (kind, factor) = if matches!(b, Bsdf::Polarizer { .. }) {
                    ("polarizer", 0.5)
                } else {
                    ("retarder", 1.0)
                };
                let t = self.rgb(transmittance, span, true, "transmittance")?;
                let tr = factor * (t[0] + t[1] + t[2]) / 3.0;
                self.note(format!(
                    "{span}: bsdf \"{kind}\" becomes a clear sheet transmitting {} (POV-Ray has no polarization)",
                    num(tr)
                ));
                format!(
                    "  pigment {{ color rgbt <0, 0, 0, {}> }}\n  finish {{ ambient 0 diffuse 0 }}\n",
                    num(tr)
                )
            }
            // Documented approximation: the Disney models' diffuse base, a Fresnel mirror
            // (metallic: tinted, as POV's `metallic`) and their transmission as filter; the
            // rough, sheen and clearcoat lobes are dropped. Textured parameters are errors.
            Bsdf::Principled(p) => {
                let c = self.rgb(&p.base_color, span, true, "principled's base_color")?;
                let num1 =
                    |s: &mut Self, d: &SpectrumDesc, what: &str| s.disney_float(d, span, what);
                let m = num1(self, &p.metallic, "principled's metallic")?.clamp(0.0, 1.0);
                let t = num1(self, &p.spec_trans, "principled's spec_trans")?.clamp(0.0, 1.0);
                let n = match p.ior {
                    crate::ir::PrincipledIor::Eta(e) => e,
                    crate::ir::PrincipledIor::Specular(v) => crate::optics::eta_from_specular(v),
                };
                finite(span, "the index of refraction", &[n])?;
                let f = (1.0 - m) * t;
                self.note(format!(
                    "{span}: principled becomes a diffuse pigment (weight (1 − metallic)(1 − spec_trans)) under a Fresnel mirror of ior {} (metallic {} tints it), filtering {} of the light; roughness, anisotropy, sheen, clearcoat, spec_tint and flatness are dropped (POV-Ray has no microfacet lobes)",
                    num(n),
                    num(m),
                    num(f)
                ));
                format!(
                    "  pigment {{ color rgbf <{}, {}, {}, {}> }}\n  finish {{ ambient 0 diffuse {} reflection {{ {}, 1 fresnel on metallic {} }} conserve_energy }}\n  interior {{ ior {} }}\n",
                    num(c[0]),
                    num(c[1]),
                    num(c[2]),
                    num(f),
                    num((1.0 - m) * (1.0 - t)),
                    num(m),
                    num(m),
                    num(n)
                )
            }
            Bsdf::PrincipledThin(p) => {
                let c = self.rgb(&p.base_color, span, true, "principledthin's base_color")?;
                let num1 =
                    |s: &mut Self, d: &SpectrumDesc, what: &str| s.disney_float(d, span, what);
                let t = num1(self, &p.spec_trans, "principledthin's spec_trans")?.clamp(0.0, 1.0);
                let dt = (num1(self, &p.diff_trans, "principledthin's diff_trans")? / 2.0)
                    .clamp(0.0, 1.0);
                let f = t + (1.0 - t) * dt;
                self.note(format!(
                    "{span}: principledthin becomes a filtering sheet (ior 1) passing {} of the light with a diffuse share {}; its specular, sheen and roughness lobes are dropped",
                    num(f),
                    num((1.0 - t) * (1.0 - dt))
                ));
                format!(
                    "  pigment {{ color rgbf <{}, {}, {}, {}> }}\n  finish {{ ambient 0 diffuse {} }}\n  interior {{ ior 1 }}\n",
                    num(c[0]),
                    num(c[1]),
                    num(c[2]),
                    num(f),
                    num((1.0 - t) * (1.0 - dt))
                )
            }
            Bsdf::TwoSided { .. } => unreachable!(),
        })
    }

    /// A diffuse texture as a POV pigment in the object's uv coordinates: a checkerboard
    /// becomes `checker` (Mitsuba's squares are ½ uv wide), a plain bitmap an `image_map`
    /// (v flipped: Mitsuba's v = 0 is the image's top row, POV's its bottom).
    fn texture_pigment(&mut self, t: &crate::ir::Texture) -> Result<String> {
        use crate::ir::{TexFilter, TexWrap, Texture};
        let span = t.span().clone();
        let unsupported = |why: &str| {
            Err(Diagnostic::at(
                &span,
                format!("a {} texture {why} has no POV-Ray form", t.plugin()),
            ))
        };
        let out = match t {
            Texture::Checkerboard {
                color0,
                color1,
                to_uv,
                ..
            } => {
                if *to_uv != glam::DMat3::IDENTITY {
                    return unsupported("with a to_uv transform");
                }
                let c0 = self.rgb(color0, &span, true, "checkerboard color0")?;
                let c1 = self.rgb(color1, &span, true, "checkerboard color1")?;
                format!(
                    "uv_mapping checker color rgb {}, color rgb {} scale 0.5",
                    rgbs(c0),
                    rgbs(c1)
                )
            }
            Texture::Bitmap {
                path,
                filter,
                wrap,
                raw,
                to_uv,
                ..
            } => {
                let ext = path
                    .extension()
                    .and_then(|e| e.to_str())
                    .map(|e| e.to_ascii_lowercase());
                let kind = match ext.as_deref() {
                    Some("png") => "png",
                    Some("jpg") | Some("jpeg") => "jpeg",
                    Some("bmp") => "sys",
                    Some("exr") => "exr",
                    _ => return unsupported("of this file type"),
                };
                if *raw || *wrap != TexWrap::Repeat || *to_uv != glam::DMat3::IDENTITY {
                    return unsupported("with raw, a wrap mode other than repeat, or to_uv");
                }
                let interpolate = match filter {
                    TexFilter::Bilinear => " interpolate 2",
                    TexFilter::Nearest => "",
                };
                // Absolute: the .pov may be written elsewhere than the scene.
                let abs = std::fs::canonicalize(path).unwrap_or_else(|_| path.clone());
                let file = abs
                    .to_string_lossy()
                    .replace('\\', "/")
                    .replace('"', "\\\"");
                format!(
                    "uv_mapping image_map {{ {kind} \"{file}\"{interpolate} }} scale <1, -1, 1>"
                )
            }
            Texture::RawConstant { .. } => return unsupported("as a reflectance"),
            Texture::MeshAttribute { .. } => {
                return unsupported("as a reflectance (spektral writes no POV-Ray vertex colours)");
            }
        };
        self.note(format!(
            "{span}: the {} texture is mapped with POV-Ray's uv_mapping, whose uv on spheres and boxes differs from Mitsuba's",
            t.plugin()
        ));
        Ok(out)
    }

    fn shape(&mut self, s: &Shape) -> Result<()> {
        let span = &s.span;
        finite(span, "the shape's transform", &s.to_world.to_cols_array())?;
        let mut body = String::new();
        // Geometry; `area` (IR world units), centre and planar normal for an emitter.
        let m = s.to_world;
        let lin = DMat3::from_mat4(m);
        let mut centre = m.transform_point3(DVec3::ZERO);
        let (area, planar_normal): (f64, Option<DVec3>) = match &s.kind {
            ShapeKind::SdfGrid { .. } => {
                return Err(Diagnostic::at(
                    span,
                    "an sdfgrid has no POV-Ray form (an isosurface of a density file is outside what spektral writes)",
                )
                .with_hint("leave the sdfgrid out, or convert it to a mesh first"));
            }
            ShapeKind::Sphere => {
                let _ = writeln!(body, "sphere {{ <0, 0, 0>, 1\n  matrix {}", pov_matrix(m));
                // Surface of an ellipsoid ≈ that of the sphere of mean radius.
                let r = (lin.x_axis.length() + lin.y_axis.length() + lin.z_axis.length()) / 3.0;
                (4.0 * std::f64::consts::PI * r * r, None)
            }
            ShapeKind::Cube => {
                let _ = writeln!(
                    body,
                    "box {{ <-1, -1, -1>, <1, 1, 1>\n  matrix {}",
                    pov_matrix(m)
                );
                let (a, b, c) = (lin.x_axis, lin.y_axis, lin.z_axis);
                (
                    8.0 * (a.cross(b).length() + b.cross(c).length() + c.cross(a).length()),
                    None,
                )
            }
            ShapeKind::Rectangle => {
                let p = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
                    .map(|(x, y)| fv(m.transform_point3(DVec3::new(x, y, 0.0))));
                let _ = writeln!(
                    body,
                    "mesh {{\n  triangle {{ {}, {}, {} }}\n  triangle {{ {}, {}, {} }}",
                    vec3s(p[0]),
                    vec3s(p[1]),
                    vec3s(p[2]),
                    vec3s(p[0]),
                    vec3s(p[2]),
                    vec3s(p[3])
                );
                let n = lin.x_axis.cross(lin.y_axis);
                (4.0 * n.length(), Some(n))
            }
            ShapeKind::Disk => {
                // A singular z column (a flat scale) would make POV reject the matrix; the
                // disc lies at z = 0, so any z column draws the same disc.
                let mut mm = m;
                let n = lin.x_axis.cross(lin.y_axis);
                if lin.determinant().abs()
                    < 1e-12 * n.length().max(1e-300) * lin.z_axis.length().max(1.0)
                {
                    mm.z_axis = n.normalize_or_zero().extend(0.0);
                }
                let _ = writeln!(
                    body,
                    "disc {{ <0, 0, 0>, <0, 0, 1>, 1\n  matrix {}",
                    pov_matrix(mm)
                );
                (std::f64::consts::PI * n.length(), Some(n))
            }
            ShapeKind::Mesh(mesh) => {
                let a = self.mesh2(
                    &mut body,
                    &mesh.positions,
                    &mesh.normals,
                    &mesh.indices,
                    m,
                    span,
                )?;
                centre = mesh_centre(&mesh.positions, m).unwrap_or(centre);
                (a, None)
            }
            ShapeKind::Cylinder => {
                let _ = writeln!(
                    body,
                    "cylinder {{ <0, 0, 0>, <0, 0, 1>, 1 open\n  matrix {}",
                    pov_matrix(m)
                );
                let base = lin.x_axis.cross(lin.y_axis);
                let h = lin.z_axis.dot(base.normalize_or_zero()).abs();
                (2.0 * std::f64::consts::PI * base.length().sqrt() * h, None)
            }
            ShapeKind::Obj { .. } | ShapeKind::Ply { .. } | ShapeKind::Serialized { .. } => {
                let (tm, _) = crate::render::bind::load_shape_mesh(&s.kind)
                    .expect("a mesh-file shape")
                    .map_err(|e| Diagnostic::at(span, e))?;
                let pos: Vec<DVec3> = tm.positions.iter().map(|p| p.as_dvec3()).collect();
                let nor: Vec<DVec3> = tm.normals.iter().map(|p| p.as_dvec3()).collect();
                let a = self.mesh2(&mut body, &pos, &nor, &tm.indices, m, span)?;
                centre = mesh_centre(&pos, m).unwrap_or(centre);
                (a, None)
            }
        };
        if let Some(Emitter::Area { radiance, span: es }) = &s.emitter {
            let l = self.rgb(radiance, es, false, "area emitter radiance")?;
            if let Some(b) = &s.bsdf
                && !is_black(b)
            {
                self.note(format!(
                    "{span}: the emitting shape's BSDF is dropped (its pigment carries the emission)"
                ));
            }
            body.push_str(&format!(
                "  pigment {{ color rgb 1 }}\n  finish {{ ambient 0 diffuse 0 emission rgb {} }}\n  no_shadow\n}}\n",
                rgbs(l)
            ));
            // The approximating point light.
            let (factor, pos) = match planar_normal {
                Some(n) => {
                    let n = n.normalize_or_zero() * if s.flip_normals { -1.0 } else { 1.0 };
                    (0.5, centre + n * 1e-3 * area.sqrt())
                }
                None => (0.25, centre),
            };
            let i = l.map(|v| v * area * factor);
            let p = fv(pos);
            let c = self.light_colour(i, p);
            self.note(format!(
                "{span}: the area emitter is seen (finish emission) but lights the scene through a point light_source at its centre with intensity L·A·{factor}"
            ));
            let _ = writeln!(
                self.out,
                "{body}// stands in for the area emitter above: intensity L·A·{factor} = {}, area {}\nlight_source {{ {} color rgb {} }}\n",
                rgbs(i),
                num(area),
                vec3s(p),
                rgbs(c)
            );
        } else {
            let mat = self.material(s.bsdf.as_ref(), span)?;
            let _ = writeln!(self.out, "{body}{mat}}}\n");
        }
        Ok(())
    }

    /// Writes `mesh2 {` with vertices and normals in POV world space; returns the area.
    fn mesh2(
        &mut self,
        body: &mut String,
        positions: &[DVec3],
        normals: &[DVec3],
        indices: &[u32],
        m: DMat4,
        span: &Span,
    ) -> Result<f64> {
        if indices.len() % 3 != 0 || indices.is_empty() {
            return Err(Diagnostic::at(span, "a mesh without whole triangles"));
        }
        if let Some(&i) = indices.iter().find(|&&i| i as usize >= positions.len()) {
            return Err(Diagnostic::at(
                span,
                format!(
                    "mesh index {i} is out of range ({} vertices)",
                    positions.len()
                ),
            ));
        }
        let world: Vec<DVec3> = positions.iter().map(|&p| m.transform_point3(p)).collect();
        for p in &world {
            finite(span, "a mesh vertex", &p.to_array())?;
        }
        let nm = DMat3::from_mat4(m).inverse().transpose();
        body.push_str("mesh2 {\n  vertex_vectors { ");
        let _ = write!(body, "{}", world.len());
        for (i, p) in world.iter().enumerate() {
            body.push_str(if i % 4 == 0 { ",\n    " } else { ", " });
            body.push_str(&vec3s(fv(*p)));
        }
        body.push_str("\n  }\n");
        if normals.len() == positions.len() && nm.is_finite() {
            let _ = write!(body, "  normal_vectors {{ {}", normals.len());
            for (i, n) in normals.iter().enumerate() {
                let n = (nm * *n).normalize_or_zero();
                body.push_str(if i % 4 == 0 { ",\n    " } else { ", " });
                body.push_str(&vec3s(fv(n)));
            }
            body.push_str("\n  }\n");
        }
        let _ = write!(body, "  face_indices {{ {}", indices.len() / 3);
        let mut area = 0.0;
        for (t, f) in indices.chunks_exact(3).enumerate() {
            body.push_str(if t % 6 == 0 { ",\n    " } else { ", " });
            let _ = write!(body, "<{}, {}, {}>", f[0], f[1], f[2]);
            let (a, b, c) = (
                world[f[0] as usize],
                world[f[1] as usize],
                world[f[2] as usize],
            );
            area += 0.5 * (b - a).cross(c - a).length();
        }
        body.push_str("\n  }\n");
        Ok(area)
    }
}

fn mesh_centre(positions: &[DVec3], m: DMat4) -> Option<DVec3> {
    let mut lo = DVec3::splat(f64::INFINITY);
    let mut hi = DVec3::splat(f64::NEG_INFINITY);
    for &p in positions {
        let p = m.transform_point3(p);
        lo = lo.min(p);
        hi = hi.max(p);
    }
    (lo.x <= hi.x).then(|| 0.5 * (lo + hi))
}

fn is_black(b: &Bsdf) -> bool {
    match b {
        Bsdf::Diffuse { reflectance } => {
            matches!(
                reflectance,
                SpectrumDesc::Uniform(v) if *v == 0.0
            ) || matches!(reflectance, SpectrumDesc::Rgb(c) if c.iter().all(|v| *v == 0.0))
        }
        Bsdf::TwoSided { front, back } => is_black(front) && is_black(back),
        _ => false,
    }
}

/// An IR (right-handed) transform as POV's row-form `matrix <a..l>` of F·M·F.
fn pov_matrix(m: DMat4) -> String {
    let p = flip() * m * flip();
    let c = [p.x_axis, p.y_axis, p.z_axis, p.w_axis];
    let v: Vec<String> = c.iter().flat_map(|c| [c.x, c.y, c.z]).map(num).collect();
    format!("<{}>", v.join(", "))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spot_cone_round_trips_through_pov() {
        use super::super::eval::spot_cone;
        // A ramp wider than POV's widest (radius 0) cannot be matched: radius 0 is nearest.
        assert!(pov_radius_for(10.0, 35.0) < 1e-6);
        for (beam, cutoff) in [(15.0, 20.0), (25.0, 35.0), (12.0, 12.0), (8.0, 10.0)] {
            let r = pov_radius_for(beam, cutoff);
            let (b2, c2) = spot_cone(r, cutoff, 0.0);
            assert!(
                (c2 - cutoff).abs() < 1e-9 && (b2 - beam).abs() < 1e-6,
                "{beam} {cutoff}: {r} → {b2} {c2}"
            );
        }
    }
    use super::super::eval::{pov_matrix as parse_matrix, to_right_handed};

    #[test]
    fn matrix_inverts_the_front_end() {
        let m = DMat4::from_cols_array(&[
            1.0, 0.5, -0.25, 0.0, 0.0, 2.0, 0.3, 0.0, 0.1, 0.0, 3.0, 0.0, 4.0, -5.0, 6.0, 1.0,
        ]);
        let text = pov_matrix(m);
        let vals: Vec<f64> = text
            .trim_matches(|c| c == '<' || c == '>')
            .split(", ")
            .map(|s| s.parse().unwrap())
            .collect();
        let back = to_right_handed(parse_matrix(&vals.try_into().unwrap()));
        assert!(back.abs_diff_eq(m, 1e-15), "{back:?} vs {m:?}");
    }
}
