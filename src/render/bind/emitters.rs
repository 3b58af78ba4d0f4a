//! Emitters: a shape's area emitter (sampled by area once the BVH is built) and the
//! scene's other emitters (point, constant, spot, projector, directional, envmap), with
//! their spectra bound as emission.

use super::Cx;
use super::shapes::affine_of;
use super::spectra::{bind_emission, bind_spectrum, checked_scale};
use super::textures::emitter_tex;
use crate::diag::{Diagnostic, Result};
use crate::geometry::Accel;
use crate::ir;
use crate::ir::resolve::Role;
use crate::render::emitter::{Emitter, directional, envmap, projector, spot};
use crate::render::texture::Tex;
use crate::spectral::Spectrum;
use glam::{DMat4, DVec3, Mat3, Vec3};

/// A shape's emitter: its `area` emitter, whose sampling tables [`sample_by_area`] fills
/// in once the BVH holds the shape's primitives.
pub(super) fn area_emitter(e: &ir::Emitter, cx: &mut Cx) -> Result<Emitter> {
    match e {
        ir::Emitter::Area {
            radiance,
            span,
            directional: false,
        } => {
            let radiance = match radiance {
                ir::SpectrumDesc::Texture(t) => emitter_tex(t, cx)?,
                d => Tex::Uniform(bind_emission(d, span, cx)?),
            };
            Ok(Emitter::Area {
                radiance,
                prims: Vec::new(),
                cdf: Vec::new(),
                area: 0.0,
            })
        }
        other => Err(Diagnostic::at(
            other.span(),
            "only an `area` emitter can be attached to a shape",
        )),
    }
}

/// Gives each area emitter its sampling table (its shape's primitives, by area) and drops
/// those that cannot be sampled (every primitive degenerate); `shape_emitter` is renumbered
/// to match. Returns the emitters kept, in order.
pub(super) fn sample_by_area(
    accel: &Accel,
    area_emitters: Vec<(Emitter, u32)>,
    shape_emitter: &mut [Option<u32>],
) -> Vec<Emitter> {
    let mut emitters = Vec::with_capacity(area_emitters.len());
    // The primitives of each emitting shape, in one pass (a scene of thousands of glowing
    // objects made this quadratic).
    let mut by_shape: std::collections::HashMap<u32, Vec<u32>> = area_emitters
        .iter()
        .map(|(_, s)| (*s, Vec::new()))
        .collect();
    for i in 0..accel.primitives().len() as u32 {
        if let Some(v) = by_shape.get_mut(&accel.shape_of(i)) {
            v.push(i);
        }
    }
    for (mut emitter, shape) in area_emitters {
        let mut ids = Vec::new();
        let mut cdf = Vec::new();
        let mut total = 0.0;
        for &i in by_shape.get(&shape).map_or(&[][..], |v| v.as_slice()) {
            let area = accel.area_of(i);
            if area > 0.0 {
                total += area;
                ids.push(i);
                cdf.push(total);
            }
        }
        if let Emitter::Area {
            prims,
            cdf: c,
            area,
            ..
        } = &mut emitter
        {
            *prims = ids;
            *c = cdf;
            *area = total;
        }
        emitters.push(emitter);
    }
    // An emitting shape with no area (all degenerate) cannot be sampled: drop it from sampling.
    let mut remap = vec![None; emitters.len()];
    let mut kept = Vec::new();
    for (i, e) in emitters.into_iter().enumerate() {
        if let Emitter::Area { area, .. } = &e {
            if *area <= 0.0 {
                continue;
            }
        }
        remap[i] = Some(kept.len() as u32);
        kept.push(e);
    }
    for e in shape_emitter.iter_mut() {
        *e = e.and_then(|i| remap[i as usize]);
    }
    kept
}

/// The radius of a sphere around the camera that holds the scene: where infinite
/// emitters aim their shadow rays from.
pub(super) fn scene_radius(accel: &Accel) -> f32 {
    let (lo, hi) = accel.bounds();
    if lo.x.is_finite() {
        0.5 * (hi - lo).length() + (0.5 * (hi + lo)).length() + 1.0
    } else {
        1.0
    }
}

/// A background (POV's sky_sphere): a uniform radiance as an RGB emitter's, or a pattern
/// whose colours are upsampled as reflectances and lit by D65 where it is read.
pub(super) fn bind_background(
    radiance: &ir::SpectrumDesc,
    span: &crate::diag::Span,
    camera_origin: DVec3,
    cx: &mut Cx,
) -> Result<crate::render::emitter::background::Background> {
    use crate::render::emitter::background::Background;
    let camera = camera_origin.as_vec3();
    Ok(match radiance {
        ir::SpectrumDesc::Texture(_) => Background {
            radiance: background_tex(radiance, span, cx)?,
            textured: true,
            camera,
        },
        d => Background {
            radiance: Tex::Uniform(bind_emission(d, span, cx)?),
            textured: false,
            camera,
        },
    })
}

/// A background's pattern, each colour an RGB emission (D65-relative, as a uniform one):
/// unlike an emitter's bitmap, whose texels Mitsuba reads as reflectances.
fn background_tex(d: &ir::SpectrumDesc, span: &crate::diag::Span, cx: &mut Cx) -> Result<Tex> {
    let ir::SpectrumDesc::Texture(t) = d else {
        return Ok(Tex::Uniform(bind_emission(d, span, cx)?));
    };
    match &**t {
        ir::Texture::Pattern {
            pattern,
            to_pattern,
            map,
            span,
            ..
        } => {
            let mut entries = Vec::with_capacity(map.len());
            for (_, e) in map {
                entries.push(background_tex(e, span, cx)?);
            }
            Ok(super::textures::bind_pattern(
                pattern, to_pattern, map, entries, cx,
            ))
        }
        other => Err(crate::diag::Diagnostic::at(
            other.span(),
            format!(
                "a background of a {} texture is not supported",
                other.plugin()
            ),
        )),
    }
}

/// An emitter of the scene that is not attached to a shape, placed by `recentre` (the
/// camera, at `camera_origin`, moved to the origin).
pub(super) fn bind_emitter(
    e: &ir::Emitter,
    recentre: DMat4,
    camera_origin: DVec3,
    scene_radius: f32,
    cx: &mut Cx,
) -> Result<Emitter> {
    Ok(match e {
        ir::Emitter::Point {
            position,
            intensity,
            span,
        } => {
            let intensity = bind_emission(intensity, span, cx)?;
            Emitter::Point {
                position: (*position - camera_origin).as_vec3(),
                intensity,
            }
        }
        ir::Emitter::Background { span, .. } | ir::Emitter::PovFog { span, .. } => {
            return Err(crate::diag::Diagnostic::at(
                span,
                "internal: a background or fog is bound apart from the emitters",
            ));
        }
        ir::Emitter::Constant { radiance, span } => {
            let radiance = bind_emission(radiance, span, cx)?;
            Emitter::Constant {
                radiance,
                radius: scene_radius,
            }
        }
        ir::Emitter::Spot {
            to_world,
            intensity,
            cutoff_angle,
            beam_width,
            texture,
            span,
        } => {
            let intensity = bind_spectrum(intensity, Role::Emission, span, cx)?;
            let m = affine_of(&(recentre * *to_world), span)?;
            let to_local = Mat3::from(m.matrix3).inverse();
            let mut s = spot::Spot::new(
                Vec3::from(m.translation),
                to_local,
                intensity,
                *cutoff_angle as f32,
                *beam_width as f32,
            );
            if let Some(t) = texture {
                s.texture = Some(emitter_tex(t, cx)?);
            }
            Emitter::Spot(s)
        }
        ir::Emitter::Projector {
            to_world,
            irradiance,
            scale,
            fov,
            span,
        } => {
            // A uniform irradiance is relative to D65 (times scale); a bitmap's texels
            // are used as they are, times scale (Mitsuba 3.9.1). The image's size sets
            // the aspect and, with the fov as written, the horizontal field of view.
            let (irradiance, emission, (width, height)) = match irradiance {
                ir::SpectrumDesc::Texture(t) => {
                    let tex = emitter_tex(t, cx)?;
                    let size = match &tex {
                        Tex::Bitmap(b) => (b.width, b.height),
                        _ => (1, 1),
                    };
                    (tex, Spectrum::constant(checked_scale(*scale, span)?), size)
                }
                d => (
                    Tex::Uniform(bind_spectrum(d, Role::Reflectance, span, cx)?),
                    Spectrum::d65(checked_scale(*scale, span)?),
                    (1, 1),
                ),
            };
            let aspect = width as f32 / height as f32;
            let fov_x = fov.x_degrees(width as u32, height as u32);
            let m = affine_of(&(recentre * *to_world), span)?;
            let tan_half = (0.5 * fov_x.to_radians()).tan() as f32;
            Emitter::Projector(projector::Projector {
                position: Vec3::from(m.translation),
                to_local: m.inverse(),
                axis: Vec3::from(m.matrix3.z_axis),
                tan_half,
                tan_half_y: tan_half / aspect,
                irradiance,
                emission,
            })
        }
        ir::Emitter::Directional {
            direction,
            irradiance,
            span,
        } => {
            let irradiance = bind_spectrum(irradiance, Role::Emission, span, cx)?;
            Emitter::Directional(directional::Directional {
                direction: direction.as_vec3().normalize(),
                irradiance,
                radius: scene_radius,
            })
        }
        ir::Emitter::Envmap {
            filename,
            scale,
            to_world,
            span,
        } => {
            // The coefficient table loads while the image decodes.
            let (image, _) = rayon::join(
                || crate::image::read_linear_rgb(filename),
                crate::spectral::rgb_table::table,
            );
            let (w, h, rgb) = image.map_err(|e| Diagnostic::at(span, e))?;
            let m = Mat3::from(affine_of(to_world, span)?.matrix3);
            let mut map = envmap::EnvMap::new(w, h, &rgb, checked_scale(*scale, span)?, m)
                .map_err(|e| {
                    Diagnostic::at(span, format!("{}: {e}", filename.display())).with_hint(
                        "an environment map needs at least 2×3 finite pixels, each at most 1e30 times its scale",
                    )
                })?;
            map.radius = scene_radius;
            Emitter::Envmap(Box::new(map))
        }
        ir::Emitter::Area { span, .. } => {
            return Err(Diagnostic::at(
                span,
                "an `area` emitter must be a child of a shape",
            ));
        }
    })
}
