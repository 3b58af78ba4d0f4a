//! `ir::Scene` → POV-Ray 3.7 SDL, for the part of the IR that POV-Ray can express.
//!
//! The output reads in POV-Ray 3.7 (`povray +Iout.pov +W.. +H..`) and in spektral's own POV
//! front end (`format::pov`'s reader), which reads it back into an IR with the same shapes.
//! The mapping is the inverse of the reader's wherever that one is invertible (the shared
//! formulas are in `convention`). This file holds the entry point, the scene, the shapes
//! and meshes and the number formatting; `camera`, `light`, `material` and `fluorescent`
//! write their own parts.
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
//!   renderers (the reader maps c back to I = π·c·d², `convention`). A shape's area emitter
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

use super::convention::{flip_z, to_right_handed};
use super::material::is_black;
use crate::diag::{Diagnostic, Result, Span};
use crate::geometry::{self, TriMesh};
use crate::ir::{Bsdf, Emitter, Scene, Shape, ShapeKind, SpectrumDesc};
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
        self.write_checked(out_path, &[])
            .map_err(std::io::Error::other)
    }

    /// [`EmittedPov::write`], refusing to replace one of `inputs` (canonical paths).
    pub fn write_checked(
        &self,
        out_path: &Path,
        inputs: &[std::path::PathBuf],
    ) -> std::result::Result<(), String> {
        crate::format::write_all(&[(out_path.to_path_buf(), self.sdl.as_bytes())], inputs)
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

pub(super) struct W {
    pub(super) out: String,
    pub(super) notes: Vec<String>,
    /// The look_at point, in POV coordinates.
    pub(super) target: DVec3,
}

/// A number as POV reads it: shortest round-trip decimal, no "-0".
pub(super) fn num(x: f64) -> String {
    if x == 0.0 { "0".into() } else { format!("{x}") }
}

pub(super) fn vec3s(v: DVec3) -> String {
    format!("<{}, {}, {}>", num(v.x), num(v.y), num(v.z))
}

pub(super) fn rgbs(c: [f64; 3]) -> String {
    format!("<{}, {}, {}>", num(c[0]), num(c[1]), num(c[2]))
}

/// A POV string literal (the escapes `grammar::string` reads).
pub(super) fn pov_string(s: &str) -> String {
    format!("\"{}\"", s.replace('\\', "\\\\").replace('"', "\\\""))
}

pub(super) fn finite(span: &Span, what: &str, xs: &[f64]) -> Result<()> {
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
pub(super) fn spectrum_srgb(s: &Spectrum, reflectance: bool) -> [f64; 3] {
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
    pub(super) fn note(&mut self, msg: impl Into<String>) {
        let msg = msg.into();
        if !self.notes.contains(&msg) {
            let _ = writeln!(self.out, "// note: {msg}");
            self.notes.push(msg);
        }
    }

    /// A spectrum for a non-emitter role (η, k, specular_reflectance), as a curve: the
    /// renderer's own reading of it (RGB η and k clamped as Mitsuba does).
    pub(super) fn curve(&mut self, d: &SpectrumDesc, span: &Span) -> Result<Spectrum> {
        crate::ir::resolve::curve(d, crate::ir::resolve::Role::ComplexIor, span)
    }

    /// An RGB colour for a spectrum; `reflectance` picks D65 weighting for non-RGB spectra.
    pub(super) fn rgb(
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

    pub(super) fn scene(&mut self, scene: &Scene, out_path: &Path) -> Result<()> {
        if let Some(m) = scene.media().first() {
            return Err(Diagnostic::at(
                &m.span,
                format!(
                    "the {} medium{} has no POV-Ray form in spektral's writer yet",
                    m.kind.plugin_name(),
                    m.id.as_ref().map_or(String::new(), |id| format!(" \"{id}\""))
                ),
            )
            .with_hint("POV-Ray's media/fog are not mapped yet: convert to Mitsuba XML to keep the medium, or remove it"));
        }
        if matches!(
            scene.integrator.traced(),
            Some(crate::ir::Integrator::Depth)
        ) {
            return Err(Diagnostic::new(
                "integrator \"depth\" (the distance to the first surface as the image) has no POV-Ray form",
            )
            .with_hint("POV-Ray renders light only; convert with a path integrator instead"));
        }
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

    pub(super) fn shape(&mut self, s: &Shape) -> Result<()> {
        let span = &s.span;
        finite(span, "the shape's transform", &s.to_world.to_cols_array())?;
        let mut body = String::new();
        // Geometry; `area` (IR world units), centre and planar normal for an emitter.
        let m = s.to_world;
        let lin = DMat3::from_mat4(m);
        let mut centre = m.transform_point3(DVec3::ZERO);
        let (area, planar_normal): (f64, Option<DVec3>) = match &s.kind {
            ShapeKind::Implicit(imp) if super::blob::writable(imp) => {
                super::blob::write(&mut body, imp, m);
                (0.0, None)
            }
            ShapeKind::HeightField(_) => {
                return Err(Diagnostic::at(
                    span,
                    "a height field read from POV-Ray is not written back to POV by spektral",
                )
                .with_hint("render the original POV scene"));
            }
            ShapeKind::Implicit(_) => {
                return Err(Diagnostic::at(
                    span,
                    "an implicit surface read from POV-Ray is not written back to POV by spektral",
                )
                .with_hint("render the original POV scene, or convert it to Mitsuba XML first"));
            }
            ShapeKind::Csg(_) => {
                return Err(Diagnostic::at(
                    span,
                    "a CSG surface read from POV-Ray is not written back to POV by spektral yet",
                )
                .with_hint("render the original POV scene with spektral (it cuts CSG), or convert it to Mitsuba XML (which writes each member's whole surface)"));
            }
            ShapeKind::SdfGrid { .. } => {
                return Err(Diagnostic::at(
                    span,
                    "an sdfgrid has no POV-Ray form (an isosurface of a density file is outside what spektral writes)",
                )
                .with_hint("leave the sdfgrid out, or convert it to a mesh first"));
            }
            ShapeKind::Ellipsoids { .. } => {
                return Err(Diagnostic::at(
                    span,
                    "Mitsuba's ellipsoids (a PLY table of ellipsoids) have no POV-Ray form in spektral's writer yet",
                )
                .with_hint("leave the ellipsoids out, or convert to Mitsuba XML"));
            }
            ShapeKind::Curve { bspline, .. } => {
                // POV-Ray's sphere_sweep (linear_spline, b_spline) is the counterpart, but
                // spektral's POV reader does not read sphere sweeps back yet.
                return Err(Diagnostic::at(
                    span,
                    format!(
                        "a {} has no POV-Ray form in spektral's writer yet",
                        if *bspline { "bsplinecurve" } else { "linearcurve" }
                    ),
                )
                .with_hint("POV-Ray's sphere_sweep is its counterpart, which spektral does not read or write yet: leave the curves out, or convert to Mitsuba XML"));
            }
            ShapeKind::Sphere => {
                let _ = writeln!(body, "sphere {{ <0, 0, 0>, 1\n  matrix {}", matrix_sdl(m));
                // Surface of an ellipsoid ≈ that of the sphere of mean radius.
                let r = (lin.x_axis.length() + lin.y_axis.length() + lin.z_axis.length()) / 3.0;
                (4.0 * std::f64::consts::PI * r * r, None)
            }
            ShapeKind::Cube => {
                let _ = writeln!(
                    body,
                    "box {{ <-1, -1, -1>, <1, 1, 1>\n  matrix {}",
                    matrix_sdl(m)
                );
                let (a, b, c) = (lin.x_axis, lin.y_axis, lin.z_axis);
                (
                    8.0 * (a.cross(b).length() + b.cross(c).length() + c.cross(a).length()),
                    None,
                )
            }
            ShapeKind::Rectangle => {
                let p = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
                    .map(|(x, y)| flip_z(m.transform_point3(DVec3::new(x, y, 0.0))));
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
                    matrix_sdl(mm)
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
                    matrix_sdl(m)
                );
                let base = lin.x_axis.cross(lin.y_axis);
                let h = lin.z_axis.dot(base.normalize_or_zero()).abs();
                (2.0 * std::f64::consts::PI * base.length().sqrt() * h, None)
            }
            ShapeKind::Obj { .. } | ShapeKind::Ply { .. } | ShapeKind::Serialized { .. } => {
                let tm = mesh_file(&s.kind).map_err(|e| Diagnostic::at(span, e))?;
                let pos: Vec<DVec3> = tm.positions.iter().map(|p| p.as_dvec3()).collect();
                let nor: Vec<DVec3> = tm.normals.iter().map(|p| p.as_dvec3()).collect();
                let a = self.mesh2(&mut body, &pos, &nor, &tm.indices, m, span)?;
                centre = mesh_centre(&pos, m).unwrap_or(centre);
                (a, None)
            }
        };
        if let Some(Emitter::Area {
            directional: true,
            span: es,
            ..
        }) = &s.emitter
        {
            return Err(Diagnostic::at(
                es,
                "emitter \"directionalarea\" (light along the normal only) has no POV-Ray form",
            )
            .with_hint(
                "POV-Ray has no collimated area light; convert with an area or directional emitter",
            ));
        }
        if let Some(Emitter::Area {
            radiance, span: es, ..
        }) = &s.emitter
        {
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
            let p = flip_z(pos);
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
            let flag = if s.no_shadow { "  no_shadow\n" } else { "" };
            let _ = writeln!(self.out, "{body}{mat}{flag}}}\n");
        }
        Ok(())
    }

    /// Writes `mesh2 {` with vertices and normals in POV world space; returns the area.
    pub(super) fn mesh2(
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
            body.push_str(&vec3s(flip_z(*p)));
        }
        body.push_str("\n  }\n");
        if normals.len() == positions.len() && nm.is_finite() {
            let _ = write!(body, "  normal_vectors {{ {}", normals.len());
            for (i, n) in normals.iter().enumerate() {
                let n = (nm * *n).normalize_or_zero();
                body.push_str(if i % 4 == 0 { ",\n    " } else { ", " });
                body.push_str(&vec3s(flip_z(n)));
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

/// The triangles of a mesh-file shape (OBJ, PLY, Mitsuba serialized), read with
/// `geometry`'s loaders: the positions, normals and indices that mesh2 holds.
fn mesh_file(kind: &ShapeKind) -> std::result::Result<TriMesh, String> {
    match kind {
        ShapeKind::Obj { path, .. } => geometry::mesh::load_obj(path),
        ShapeKind::Ply { path, .. } => geometry::ply::load_ply(path),
        ShapeKind::Serialized {
            path, shape_index, ..
        } => geometry::serialized::load_serialized(path, *shape_index).map(|s| s.mesh),
        _ => unreachable!("a mesh-file shape"),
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

/// An IR (right-handed) transform as POV's row-form `matrix <a..l>` of F·M·F.
pub(super) fn matrix_sdl(m: DMat4) -> String {
    let p = to_right_handed(m);
    let c = [p.x_axis, p.y_axis, p.z_axis, p.w_axis];
    let v: Vec<String> = c.iter().flat_map(|c| [c.x, c.y, c.z]).map(num).collect();
    format!("<{}>", v.join(", "))
}

#[cfg(test)]
mod tests {
    use super::*;

    use super::super::convention::pov_matrix as parse_matrix;

    #[test]
    fn matrix_inverts_the_front_end() {
        let m = DMat4::from_cols_array(&[
            1.0, 0.5, -0.25, 0.0, 0.0, 2.0, 0.3, 0.0, 0.1, 0.0, 3.0, 0.0, 4.0, -5.0, 6.0, 1.0,
        ]);
        let text = matrix_sdl(m);
        let vals: Vec<f64> = text
            .trim_matches(|c| c == '<' || c == '>')
            .split(", ")
            .map(|s| s.parse().unwrap())
            .collect();
        let back = to_right_handed(parse_matrix(&vals.try_into().unwrap()));
        assert!(back.abs_diff_eq(m, 1e-15), "{back:?} vs {m:?}");
    }
}
