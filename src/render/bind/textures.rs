//! Textures: bitmaps (each file loaded once per way it is read), mesh attributes of the
//! shape being bound, checkerboards and raw constants, bound as spectra (by role), as single
//! numbers (Mitsuba's `eval_1`) or as raw RGB (normal maps).

use super::Cx;
use super::spectra::bind_spectrum;
use crate::diag::{Diagnostic, Result, Span};
use crate::ir;
use crate::ir::resolve::Role;
use crate::raster::{TexFilter, TexWrap};
use crate::render::medium::Field;
use crate::render::medium::grid::GridData;
use crate::render::texture::{self, Tex};
use crate::spectral::colorimetry::Upsampling;
use glam::Vec3;
use std::sync::Arc;

/// A bitmap read the same way: BSDFs that share one are given the same `Arc`.
#[derive(Clone, PartialEq)]
pub(super) struct BitmapKey {
    path: std::path::PathBuf,
    raw: bool,
    filter: TexFilter,
    wrap: TexWrap,
    to_uv: [f64; 9],
}

/// A mesh attribute bound once: (the mesh's address, the attribute's name, its scale's bits).
pub(super) type MeshAttrKey = (usize, String, u64);

/// A parameter that may vary over the surface (Mitsuba lets a `<texture>` stand for it).
pub(super) fn bind_tex(d: &ir::SpectrumDesc, role: Role, span: &Span, cx: &mut Cx) -> Result<Tex> {
    let ir::SpectrumDesc::Texture(t) = d else {
        return Ok(Tex::Uniform(bind_spectrum(d, role, span, cx)?));
    };
    // A texture's texels are read as reflectances (upsampled, clamped to [0, 1]) in every
    // role: Mitsuba reads a conductor's textured η and k so, and an emitter's texels
    // without D65 (`emitter_tex`).
    let role = match role {
        Role::Emission => Role::Reflectance,
        r => r,
    };
    Ok(match &**t {
        ir::Texture::Bitmap { raw, span, .. } => {
            let b = load_bitmap(t, cx)?;
            if *raw && b.kind == texture::TexelKind::RawRgb {
                return Err(Diagnostic::at(
                    span,
                    "a raw RGB bitmap cannot be read as a spectrum (Mitsuba refuses this too)",
                )
                .with_hint("drop raw=\"true\" so the colours are upsampled, or use a grey image"));
            }
            Tex::Bitmap(b)
        }
        ir::Texture::Checkerboard {
            color0,
            color1,
            to_uv,
            span,
        } => Tex::Checkerboard(Arc::new(texture::Checkerboard {
            color0: bind_tex(color0, role, span, cx)?,
            color1: bind_tex(color1, role, span, cx)?,
            to_uv: texture::UvTransform::from_mat3(to_uv),
        })),
        ir::Texture::RawConstant { value, span } => match value {
            ir::RawValue::Float(v) => Tex::constant(*v as f32),
            ir::RawValue::Rgb(_) => {
                return Err(Diagnostic::at(
                    span,
                    "a three-valued rawconstant cannot be read as a spectrum (Mitsuba refuses this too)",
                ));
            }
        },
        ir::Texture::MeshAttribute { name, scale, span } => {
            bind_mesh_attribute(name, *scale, span, false, cx)?
        }
        ir::Texture::Volume { volume, span } => {
            Tex::Volume(Arc::new(super::media::bind_field(volume, span, cx)?))
        }
        ir::Texture::Pattern {
            pattern,
            to_pattern,
            map,
            span,
            ..
        } => {
            let mut entries = Vec::with_capacity(map.len());
            for (_, d) in map {
                entries.push(bind_tex(d, role, span, cx)?);
            }
            bind_pattern(pattern, to_pattern, map, entries, cx)
        }
        ir::Texture::ImageMap {
            image,
            projection,
            to_pattern,
            scale,
            ..
        } => {
            let bitmap = load_bitmap(image, cx)?;
            let m = *to_pattern * cx.recentre.inverse();
            Tex::ImageMap(Arc::new(texture::ImageMapTex {
                bitmap,
                projection: *projection,
                to_pattern: glam::DAffine3::from_mat4(m),
                scale: *scale as f32,
            }))
        }
    })
}

/// A pattern with its entries bound: its map from the camera-centred world.
pub(super) fn bind_pattern(
    pattern: &crate::pattern::Pattern,
    to_pattern: &glam::DMat4,
    map: &[(f64, ir::SpectrumDesc)],
    entries: Vec<Tex>,
    cx: &Cx,
) -> Tex {
    let m = *to_pattern * cx.recentre.inverse();
    Tex::Pattern(Arc::new(texture::PatternTex {
        pattern: pattern.clone(),
        to_pattern: glam::DAffine3::from_mat4(m),
        values: map.iter().map(|(v, _)| *v).collect(),
        entries,
    }))
}

/// A texture on an emitter (area radiance, spot texture, projector irradiance): its
/// upsampled values Mitsuba 3.9.1 uses as they are (no D65), as for a reflectance.
/// `--illuminant` does not re-light it.
pub(super) fn emitter_tex(t: &ir::Texture, cx: &mut Cx) -> Result<Tex> {
    if cx.opts.illuminant.is_some() {
        cx.note(format!(
            "{}: a textured emitter keeps its own colours under --illuminant",
            t.span()
        ));
    }
    bind_tex(
        &ir::SpectrumDesc::Texture(Box::new(t.clone())),
        Role::Reflectance,
        t.span(),
        cx,
    )
}

/// Binds a `mesh_attribute` texture to the mesh of the shape being bound.
fn bind_mesh_attribute(
    name: &str,
    scale: f64,
    span: &Span,
    scalar: bool,
    cx: &mut Cx,
) -> Result<Tex> {
    let Some(mesh) = cx.shape_mesh.clone() else {
        return Err(Diagnostic::at(
            span,
            format!("mesh_attribute \"{name}\": the shape has no mesh attributes"),
        )
        .with_hint("mesh attributes come from the extra vertex_/face_ properties of a PLY file"));
    };
    let key: MeshAttrKey = (
        Arc::as_ptr(&mesh) as usize,
        name.to_string(),
        scale.to_bits(),
    );
    if let Some((_, a)) = cx.mesh_attrs.iter().find(|(k, _)| *k == key) {
        return Ok(Tex::MeshAttribute(a.clone()));
    }
    let Some(attr) = mesh.attributes.iter().find(|a| a.name == name) else {
        let names: Vec<&str> = mesh.attributes.iter().map(|a| a.name.as_str()).collect();
        return Err(
            Diagnostic::at(span, format!("the mesh has no attribute \"{name}\""))
                .with_hint(format!("its attributes: {}", names.join(", "))),
        );
    };
    if attr.dim != 1 && attr.dim != 3 {
        return Err(Diagnostic::at(
            span,
            format!(
                "mesh attribute \"{name}\" has {} components; mesh_attribute reads 1 or 3",
                attr.dim
            ),
        ));
    }
    if scalar && attr.dim != 1 {
        return Err(Diagnostic::at(
            span,
            format!("mesh attribute \"{name}\" has 3 components, but a single number is read here"),
        )
        .with_hint("use a one-component attribute (e.g. face_weight)"));
    }
    let data = if attr.dim == 3 && name.contains("color") {
        // Mitsuba's PLY loader stores colour attributes as upsampling coefficients. A
        // lookup is ~20 ns: only a mesh of many colours is worth the worker threads (for a
        // few thousand, starting them and their contention on the table's first reads
        // cost more than the lookups).
        use rayon::prelude::*;
        let table = crate::spectral::rgb_table::table();
        let fetch = |c: &[f32]| table.fetch([c[0], c[1], c[2]]);
        if attr.data.len() < 3 * 100_000 {
            attr.data.chunks_exact(3).flat_map(fetch).collect()
        } else {
            attr.data.par_chunks_exact(3).flat_map_iter(fetch).collect()
        }
    } else {
        attr.data.clone()
    };
    let a = Arc::new(texture::MeshAttr {
        indices: Arc::new(mesh.indices.clone()),
        per_face: attr.per_face,
        dim: attr.dim,
        data,
        scale: scale as f32,
    });
    cx.mesh_attrs.push((key, a.clone()));
    Ok(Tex::MeshAttribute(a))
}

/// A scalar parameter (Mitsuba's `eval_1`): a float, or a grey or raw texture.
pub(super) fn bind_float_tex(
    d: &ir::SpectrumDesc,
    what: &str,
    span: &Span,
    cx: &mut Cx,
) -> Result<Tex> {
    match d {
        ir::SpectrumDesc::Uniform(v) => Ok(Tex::constant(*v as f32)),
        ir::SpectrumDesc::Texture(t) => match &**t {
            ir::Texture::Bitmap { span, .. } => {
                let b = load_bitmap(t, cx)?;
                if b.kind == texture::TexelKind::Coefficients {
                    return Err(Diagnostic::at(
                        span,
                        format!("{what} reads one number per texel, but this bitmap is an RGB image upsampled to spectra (Mitsuba refuses this too)"),
                    )
                    .with_hint("add <boolean name=\"raw\" value=\"true\"/> (its luminance is used) or use a grey image"));
                }
                Ok(Tex::Bitmap(b))
            }
            ir::Texture::Checkerboard {
                color0,
                color1,
                to_uv,
                span,
            } => Ok(Tex::Checkerboard(Arc::new(texture::Checkerboard {
                color0: bind_float_tex(color0, what, span, cx)?,
                color1: bind_float_tex(color1, what, span, cx)?,
                to_uv: texture::UvTransform::from_mat3(to_uv),
            }))),
            ir::Texture::RawConstant { value, span } => match value {
                ir::RawValue::Float(v) => Ok(Tex::constant(*v as f32)),
                ir::RawValue::Rgb(_) => Err(Diagnostic::at(
                    span,
                    format!("{what} reads one number, but this rawconstant has three"),
                )),
            },
            ir::Texture::MeshAttribute { name, scale, span } => {
                bind_mesh_attribute(name, *scale, span, true, cx)
            }
            ir::Texture::Volume { volume, span } => {
                let field = super::media::bind_field(volume, span, cx)?;
                if let Field::Grid(g) = &field {
                    if let GridData::Spectral(_) = g.data {
                        return Err(Diagnostic::at(
                            span,
                            format!("{what} reads one number, but this volume texture's grid has three channels"),
                        )
                        .with_hint("use a one-channel gridvolume"));
                    }
                }
                Ok(Tex::Volume(Arc::new(field)))
            }
            ir::Texture::Pattern {
                pattern,
                to_pattern,
                map,
                span,
                ..
            } => {
                let mut entries = Vec::with_capacity(map.len());
                for (_, d) in map {
                    entries.push(bind_float_tex(d, what, span, cx)?);
                }
                Ok(bind_pattern(pattern, to_pattern, map, entries, cx))
            }
            ir::Texture::ImageMap { span, .. } => Err(Diagnostic::at(
                span,
                format!("{what} cannot be an image_map in spektral (it is read as a colour)"),
            )),
        },
        _ => Err(Diagnostic::at(
            span,
            format!("{what} must be a float or a texture"),
        )),
    }
}

/// An RGB triple per point, used as it is (normal maps): a raw bitmap or a rawconstant.
pub(super) fn bind_rgb_tex(t: &ir::Texture, cx: &mut Cx) -> Result<Tex> {
    match t {
        ir::Texture::Bitmap { raw, span, .. } => {
            if !*raw {
                return Err(Diagnostic::at(
                    span,
                    "a normal map must be read raw: its colours are directions, not sRGB (Mitsuba cannot read an upsampled bitmap as RGB either)",
                )
                .with_hint("add <boolean name=\"raw\" value=\"true\"/>"));
            }
            Ok(Tex::Bitmap(load_bitmap(t, cx)?))
        }
        ir::Texture::RawConstant { value, .. } => Ok(match value {
            ir::RawValue::Rgb(c) => Tex::RawRgb(Vec3::new(c[0] as f32, c[1] as f32, c[2] as f32)),
            ir::RawValue::Float(v) => Tex::RawRgb(Vec3::splat(*v as f32)),
        }),
        ir::Texture::Checkerboard { span, .. } => Err(Diagnostic::at(
            span,
            "a checkerboard cannot serve as a normal map (Mitsuba reads it as a spectrum)",
        )),
        ir::Texture::MeshAttribute { span, .. } => Err(Diagnostic::at(
            span,
            "a mesh_attribute cannot serve as a normal map in spektral",
        )),
        ir::Texture::Volume { span, .. } => Err(Diagnostic::at(
            span,
            "a volume texture cannot serve as a normal map in spektral",
        )),
        ir::Texture::Pattern { span, .. } => Err(Diagnostic::at(
            span,
            "a procedural pattern cannot serve as a normal map in spektral",
        )),
        ir::Texture::ImageMap { span, .. } => Err(Diagnostic::at(
            span,
            "an image_map cannot serve as a normal map in spektral",
        )),
    }
}

/// Loads (once per file and settings) the image of a bitmap texture.
fn load_bitmap(t: &ir::Texture, cx: &mut Cx) -> Result<Arc<texture::Bitmap>> {
    let ir::Texture::Bitmap {
        path,
        filter,
        wrap,
        raw,
        to_uv,
        span,
    } = t
    else {
        unreachable!("load_bitmap takes bitmaps");
    };
    let key = BitmapKey {
        path: path.clone(),
        raw: *raw,
        filter: *filter,
        wrap: *wrap,
        to_uv: to_uv.to_cols_array(),
    };
    if let Some((_, b)) = cx.bitmaps.iter().find(|(k, _)| *k == key) {
        return Ok(b.clone());
    }
    let img = crate::image::decode(path).map_err(|e| Diagnostic::at(span, e))?;
    if img.width == 0 || img.height == 0 {
        return Err(Diagnostic::at(
            span,
            format!("image '{}' has no pixels", path.display()),
        ));
    }
    let upsample = cx.opts.upsample;
    if upsample == Upsampling::Smits {
        cx.note(format!(
            "{span}: bitmap texels are upsampled with Jakob–Hanika (Smits' basis has no per-texel form)"
        ));
    }
    let b = Arc::new(texture::make_bitmap(
        img,
        *raw,
        *filter,
        *wrap,
        texture::UvTransform::from_mat3(to_uv),
    ));
    cx.bitmaps.push((key, b.clone()));
    Ok(b)
}
