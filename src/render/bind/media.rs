//! Media: `ir::Medium` → `render::medium::Medium`, each distinct medium once (shapes and
//! the sensor that name the same one share it), grids read and upsampled here, volumes
//! placed in the camera-centred world. What Mitsuba 3.9.1 computes once per medium is
//! computed the same way: a heterogeneous medium's majorant is `scale · sigma_t.max()`
//! (an RGB value's `max()` is the mean of its spectrum over 16 wavelengths from 360 to
//! 830 nm, a grid's the largest voxel, an RGB grid's the largest 2·max(rgb)), and it lives
//! inside the bounds of its σt volume (the unit cube placed by the volume's `to_world`).

use super::Cx;
use super::spectra::bind_spectrum;
use crate::diag::{Diagnostic, Result, Span};
use crate::geometry::volgrid;
use crate::ir;
use crate::ir::resolve::Role;
use crate::render::medium::density::DensityField;
use crate::render::medium::grid::{Grid, GridData, Wrap};
use crate::render::medium::phase::{PhaseFunction, Tabulated};
use crate::render::medium::{Field, Medium};
use crate::render::texture::Tex;
use crate::render::world::ShapeMedia;
use crate::spectral::{Spectrum, rgb_table};
use glam::{DMat4, DVec3, Vec3};
use rayon::prelude::*;
use std::sync::Arc;

/// The media of a scene, as the world holds them.
#[derive(Default)]
pub(super) struct BoundMedia {
    pub media: Vec<Medium>,
    /// Per shape, or empty when the scene has no media.
    pub shape_media: Vec<ShapeMedia>,
    pub camera: Option<u32>,
}

pub(super) fn bind_media(scene: &ir::Scene, recentre: DMat4, cx: &mut Cx) -> Result<BoundMedia> {
    let mut out = BoundMedia::default();
    if scene.media().is_empty() {
        return Ok(out);
    }
    let mut known: Vec<&ir::Medium> = Vec::new();
    out.camera = index(&scene.sensor.medium, &mut known, &mut out, recentre, cx)?;
    let mut shape_media = Vec::with_capacity(scene.shapes.len());
    for s in &scene.shapes {
        let interior = index(&s.media.interior, &mut known, &mut out, recentre, cx)?;
        let exterior = index(&s.media.exterior, &mut known, &mut out, recentre, cx)?;
        shape_media.push(ShapeMedia { interior, exterior });
    }
    out.shape_media = shape_media;
    if !matches!(
        scene.integrator.traced(),
        Some(ir::Integrator::VolPath { .. })
    ) {
        cx.note(format!(
            "the scene has participating media, which the {} integrator ignores (as Mitsuba's does); use volpath or volpathmis",
            scene.integrator.traced().unwrap_or(&scene.integrator).plugin_name()
        ));
    }
    Ok(out)
}

/// The index of medium `m` in `out`, binding it the first time it is met.
fn index<'a>(
    m: &'a Option<Box<ir::Medium>>,
    known: &mut Vec<&'a ir::Medium>,
    out: &mut BoundMedia,
    recentre: DMat4,
    cx: &mut Cx,
) -> Result<Option<u32>> {
    let Some(m) = m else { return Ok(None) };
    if let Some(i) = known.iter().position(|k| **k == **m) {
        return Ok(Some(i as u32));
    }
    out.media.push(bind_medium(m, recentre, cx)?);
    known.push(m);
    Ok(Some((out.media.len() - 1) as u32))
}

fn bind_medium(m: &ir::Medium, recentre: DMat4, cx: &mut Cx) -> Result<Medium> {
    let homogeneous = m.kind == ir::MediumKind::Homogeneous;
    let (sigma_t, sigma_max, bounds) = bind_volume(&m.sigma_t, recentre, &m.span, cx)?;
    if homogeneous && matches!(sigma_t, Field::Grid(_)) {
        return Err(Diagnostic::at(
            &m.span,
            "a homogeneous medium needs a constant sigma_t",
        ));
    }
    let (albedo, _, _) = bind_volume(&m.albedo, recentre, &m.span, cx)?;
    let scale = m.scale as f32;
    let phase = bind_phase(&m.phase, &m.span)?;
    let description = format!(
        "{} (sigma_t {}, albedo {}, scale {}), phase {}{}",
        m.kind.plugin_name(),
        m.sigma_t.plugin_name(),
        m.albedo.plugin_name(),
        m.scale,
        m.phase.plugin_name(),
        if m.sample_emitters {
            ""
        } else {
            ", no emitter sampling"
        }
    ) + if m.emission.is_some() {
        ", emitting (POV-Ray's media emission)"
    } else {
        ""
    };
    // POV-Ray's densities fill all space: the shape holding the medium bounds it.
    let unbounded = homogeneous || matches!(m.sigma_t, ir::Volume::Density(_));
    let emission = match &m.emission {
        Some(v) => Some(bind_emission(v, &m.span, cx)?),
        None => None,
    };
    Ok(Medium {
        homogeneous,
        sigma_t,
        albedo,
        scale,
        majorant: if homogeneous { 0.0 } else { scale * sigma_max },
        bounds: if unbounded { None } else { Some(bounds) },
        emission,
        spectral: m.spectral_extinction,
        sample_emitters: m.sample_emitters,
        phase,
        description,
    })
}

/// The world AABB of the unit cube placed by `to_world` (recentred).
fn unit_cube_bounds(to_world: DMat4) -> (Vec3, Vec3) {
    let mut lo = DVec3::splat(f64::INFINITY);
    let mut hi = DVec3::splat(f64::NEG_INFINITY);
    for c in 0..8 {
        let p = DVec3::new((c & 1) as f64, ((c >> 1) & 1) as f64, ((c >> 2) & 1) as f64);
        let q = to_world.transform_point3(p);
        lo = lo.min(q);
        hi = hi.max(q);
    }
    (lo.as_vec3(), hi.as_vec3())
}

/// Mitsuba's `max()` of a constant value: the mean of an RGB's spectrum over 16
/// wavelengths (360..830 nm, both ends included), the value of anything else's largest.
fn constant_max(d: &ir::SpectrumDesc, s: &Spectrum) -> f32 {
    if let ir::SpectrumDesc::Rgb(_) = d {
        (0..16)
            .map(|i| s.eval_at(360.0 + 470.0 * i as f32 / 15.0))
            .sum::<f32>()
            / 16.0
    } else if let Some(v) = s.is_constant() {
        v
    } else {
        (360..=830).map(|l| s.eval_at(l as f32)).fold(0.0, f32::max)
    }
}

/// The field of a `volume` texture: the volume as a medium would see it (placed in the
/// camera-centred world).
pub(super) fn bind_field(v: &ir::Volume, span: &Span, cx: &mut Cx) -> Result<Field> {
    Ok(bind_volume(v, cx.recentre, span, cx)?.0)
}

/// A volume: its field, its largest value (Mitsuba's `max()`) and its world bounds.
fn bind_volume(
    v: &ir::Volume,
    recentre: DMat4,
    span: &Span,
    cx: &mut Cx,
) -> Result<(Field, f32, (Vec3, Vec3))> {
    Ok(match v {
        ir::Volume::Value(d) => {
            let s = bind_spectrum(d, Role::Reflectance, span, cx)?;
            let max = constant_max(d, &s);
            (Field::Constant(s), max, unit_cube_bounds(recentre))
        }
        ir::Volume::Const {
            value,
            to_world,
            span,
        } => {
            let s = bind_spectrum(value, Role::Reflectance, span, cx)?;
            let max = constant_max(value, &s);
            (
                Field::Constant(s),
                max,
                unit_cube_bounds(recentre * *to_world),
            )
        }
        ir::Volume::Grid(g) => {
            let (grid, to_world) = bind_grid(g, recentre)?;
            let max = grid.max;
            (Field::Grid(Arc::new(grid)), max, unit_cube_bounds(to_world))
        }
        ir::Volume::Density(d) => {
            let f = bind_density(d, Role::Reflectance, cx)?;
            let max = f.max();
            (Field::Density(Arc::new(f)), max, unit_cube_bounds(recentre))
        }
    })
}

/// POV-Ray's densities: the value as `role` says, each density as a texture whose
/// entries are unbounded RGB (a density may exceed 1).
fn bind_density(d: &ir::DensityVolume, role: Role, cx: &mut Cx) -> Result<DensityField> {
    let value = bind_spectrum(&d.value, role, &d.span, cx)?;
    let mut densities = Vec::with_capacity(d.densities.len());
    for desc in &d.densities {
        densities.push(density_tex(desc, &d.span, cx)?);
    }
    Ok(DensityField { value, densities })
}

fn density_tex(desc: &ir::SpectrumDesc, span: &Span, cx: &mut Cx) -> Result<Tex> {
    Ok(match desc {
        ir::SpectrumDesc::Texture(t) => match &**t {
            ir::Texture::Pattern {
                pattern,
                to_pattern,
                map,
                span,
                ..
            } => {
                let mut entries = Vec::with_capacity(map.len());
                for (_, e) in map {
                    entries.push(density_tex(e, span, cx)?);
                }
                super::textures::bind_pattern(pattern, to_pattern, map, entries, cx)
            }
            other => {
                return Err(Diagnostic::at(
                    other.span(),
                    "a media density is a colour or a pattern of colours",
                ));
            }
        },
        ir::SpectrumDesc::Rgb(c) => Tex::Uniform(unbounded_rgb(*c, span, cx)?),
        other => Tex::Uniform(bind_spectrum(other, Role::Reflectance, span, cx)?),
    })
}

/// An RGB that may exceed 1: s = max(rgb), the reflectance of rgb/s, times s (grey stays
/// flat; an RGB within [0, 1] is the reflectance itself).
fn unbounded_rgb(c: [f64; 3], span: &Span, cx: &mut Cx) -> Result<Spectrum> {
    let c = c.map(|v| v.max(0.0));
    let s = c[0].max(c[1]).max(c[2]);
    if s <= 1.0 {
        return bind_spectrum(&ir::SpectrumDesc::Rgb(c), Role::Reflectance, span, cx);
    }
    let unit = ir::SpectrumDesc::Rgb(c.map(|v| v / s));
    Ok(bind_spectrum(&unit, Role::Reflectance, span, cx)?.scaled(s as f32))
}

/// A medium's emission: RGB relative to D65 (as an emitter's), constant or by densities.
fn bind_emission(v: &ir::Volume, span: &Span, cx: &mut Cx) -> Result<Field> {
    Ok(match v {
        ir::Volume::Density(d) => Field::Density(Arc::new(bind_density(d, Role::Emission, cx)?)),
        ir::Volume::Value(d) | ir::Volume::Const { value: d, .. } => {
            Field::Constant(bind_spectrum(d, Role::Emission, span, cx)?)
        }
        ir::Volume::Grid(g) => {
            return Err(Diagnostic::at(&g.span, "an emission grid is not supported"));
        }
    })
}

fn bind_grid(g: &ir::GridVolume, recentre: DMat4) -> Result<(Grid, DMat4)> {
    let file = volgrid::load(&g.path).map_err(|e| {
        Diagnostic::at(&g.span, e)
            .with_hint("gridvolume reads Mitsuba's .vol format (version 3, float32)")
    })?;
    let mut to_world = recentre * g.to_world;
    if g.use_grid_bbox {
        // The file's box, not the unit cube, is what to_world places.
        let (lo, hi) = file.bbox;
        let (lo, hi) = (
            DVec3::new(lo[0] as f64, lo[1] as f64, lo[2] as f64),
            DVec3::new(hi[0] as f64, hi[1] as f64, hi[2] as f64),
        );
        let ext = hi - lo;
        if !(ext.min_element() > 0.0) {
            return Err(Diagnostic::at(
                &g.span,
                format!(
                    "{}: use_grid_bbox, but the file's bounding box {lo:?}..{hi:?} is empty",
                    g.path.display()
                ),
            ));
        }
        to_world = to_world * DMat4::from_translation(lo) * DMat4::from_scale(ext);
    }
    if to_world.determinant() == 0.0 || !to_world.is_finite() {
        return Err(Diagnostic::at(
            &g.span,
            "the gridvolume's to_world is singular or not finite",
        ));
    }
    let to_local = to_world.inverse().as_mat4();
    let n = (file.dims[0] * file.dims[1] * file.dims[2]) as usize;
    let (data, max) = match (file.channels, g.raw) {
        (1, _) => {
            let max = file.values.iter().cloned().fold(0.0, f32::max);
            (GridData::Scalar(file.values), max)
        }
        (3, false) => {
            // Mitsuba: per voxel s = 2·max(rgb), the coefficients of rgb / max(s, 1e-8).
            let voxels: Vec<([f32; 3], f32)> = (0..n)
                .into_par_iter()
                .map(|i| {
                    let rgb = [
                        file.values[3 * i] as f64,
                        file.values[3 * i + 1] as f64,
                        file.values[3 * i + 2] as f64,
                    ];
                    let s = 2.0 * rgb[0].max(rgb[1]).max(rgb[2]);
                    let norm = rgb.map(|c| (c / s.max(1e-8)) as f32);
                    (rgb_table::fetch(norm), s as f32)
                })
                .collect();
            let max = voxels.iter().map(|v| v.1).fold(0.0, f32::max);
            (GridData::Spectral(voxels), max)
        }
        (3, true) => {
            return Err(Diagnostic::at(
                &g.span,
                "a raw three-channel gridvolume cannot give a spectrum (Mitsuba refuses it too)",
            )
            .with_hint("remove raw, or use a one-channel grid"));
        }
        (c, _) => {
            return Err(Diagnostic::at(
                &g.span,
                format!("a {c}-channel gridvolume cannot give a medium's spectrum"),
            )
            .with_hint("media take one-channel (density) or three-channel (RGB) grids"));
        }
    };
    let wrap = match g.wrap {
        ir::GridWrap::Clamp => Wrap::Clamp,
        ir::GridWrap::Repeat => Wrap::Repeat,
        ir::GridWrap::Mirror => Wrap::Mirror,
    };
    let max = g.max_value.map_or(max, |m| m as f32);
    Ok((
        Grid {
            to_local,
            dims: file.dims,
            trilinear: g.trilinear,
            wrap,
            data,
            max,
        },
        to_world,
    ))
}

fn bind_phase(p: &ir::Phase, span: &Span) -> Result<PhaseFunction> {
    Ok(match p {
        ir::Phase::Isotropic => PhaseFunction::Isotropic,
        ir::Phase::HenyeyGreenstein { g } => PhaseFunction::HenyeyGreenstein(*g as f32),
        ir::Phase::Rayleigh => PhaseFunction::Rayleigh,
        ir::Phase::Blend {
            weight,
            first,
            second,
        } => PhaseFunction::Blend {
            weight: *weight as f32,
            first: Box::new(bind_phase(first, span)?),
            second: Box::new(bind_phase(second, span)?),
        },
        ir::Phase::Tabulated { values } => PhaseFunction::Tabulated(
            Tabulated::new(values)
                .ok_or_else(|| Diagnostic::at(span, "tabphase: its values cannot be normalised"))?,
        ),
    })
}
