//! Texture plugins: `bitmap` (a file path and how it is sampled; the image is read at bind
//! time), `checkerboard`, `rawconstant`, `mesh_attribute`, `volume` (a nested
//! `constvolume` or `gridvolume` read at the surface point's world position).

use super::props::{Object, Props, SpecUse, Value};
use super::scene::Reader;
use super::write::{Use, Writer, esc};
use super::xml::{Node, resolve_file};
use crate::diag::{Diagnostic, Result};
use crate::ir::{RawValue, TexFilter, TexWrap, Texture};
use glam::{DMat3, DMat4};
use std::path::PathBuf;

/// The texture types spektral reads, by XML name.
pub(crate) const PLUGINS: &[(&str, Reader<Texture>)] = &[
    ("bitmap", |p, s| {
        texture(p, s.node, "bitmap", s.search_paths)
    }),
    ("checkerboard", |p, s| {
        texture(p, s.node, "checkerboard", s.search_paths)
    }),
    ("rawconstant", |p, s| {
        texture(p, s.node, "rawconstant", s.search_paths)
    }),
    ("mesh_attribute", |p, s| {
        texture(p, s.node, "mesh_attribute", s.search_paths)
    }),
    ("volume", |p, s| {
        texture(p, s.node, "volume", s.search_paths)
    }),
];

fn texture(props: &Props, node: &Node, ty: &str, search_paths: &[PathBuf]) -> Result<Texture> {
    let span = node.span.clone();
    let t = match ty {
        "bitmap" => {
            let Some((name, p)) = props.string("filename")? else {
                return Err(
                    Diagnostic::at(&node.span, "texture \"bitmap\" needs a filename")
                        .with_hint("add <string name=\"filename\" value=\"image.png\"/>"),
                );
            };
            let path = resolve_file(name, &p.base_dir, search_paths).ok_or_else(|| {
                Diagnostic::at(&p.value_span, format!("image file \"{name}\" not found"))
                    .with_hint(super::xml::looked_in(name, &p.base_dir, search_paths))
            })?;
            let filter = match props.string("filter_type")? {
                None | Some(("bilinear", _)) => TexFilter::Bilinear,
                Some(("nearest", _)) => TexFilter::Nearest,
                Some((other, p)) => {
                    return Err(Diagnostic::at(
                        &p.value_span,
                        format!("unknown filter_type \"{other}\""),
                    )
                    .with_hint("Mitsuba's filter types: bilinear, nearest"));
                }
            };
            let wrap = match props.string("wrap_mode")? {
                None | Some(("repeat", _)) => TexWrap::Repeat,
                Some(("mirror", _)) => TexWrap::Mirror,
                Some(("clamp", _)) => TexWrap::Clamp,
                Some((other, p)) => {
                    return Err(Diagnostic::at(
                        &p.value_span,
                        format!("unknown wrap_mode \"{other}\""),
                    )
                    .with_hint("Mitsuba's wrap modes: repeat, mirror, clamp"));
                }
            };
            // Spectral variants store every format at the variant's precision.
            match props.string("format")? {
                None | Some(("auto", _)) | Some(("variant", _)) => {}
                Some((other, p)) => {
                    return Err(Diagnostic::at(
                        &p.value_span,
                        format!("texture format \"{other}\" is not supported"),
                    )
                    .with_hint("spektral stores textures as 32-bit floats (auto, variant)"));
                }
            }
            let raw = props.boolean("raw", false)?;
            // Hardware interpolation only exists on CUDA; it changes nothing here.
            props.boolean("accel", true)?;
            let to_uv = props.uv_transform()?;
            props.finish(&[
                "filename",
                "filter_type",
                "wrap_mode",
                "format",
                "raw",
                "accel",
                "to_uv",
            ])?;
            Texture::Bitmap {
                path,
                filter,
                wrap,
                raw,
                to_uv,
                span,
            }
        }
        "checkerboard" => {
            let color0 = props.spectrum_or_texture("color0", 0.4, SpecUse::Reflectance)?;
            let color1 = props.spectrum_or_texture("color1", 0.2, SpecUse::Reflectance)?;
            let to_uv = props.uv_transform()?;
            props.finish(&["color0", "color1", "to_uv"])?;
            Texture::Checkerboard {
                color0,
                color1,
                to_uv,
                span,
            }
        }
        "rawconstant" => {
            let value = match props.take("value") {
                None => RawValue::Float(1.0),
                Some(p) => match &p.value {
                    Value::Float(v) => RawValue::Float(*v),
                    Value::Integer(v) => RawValue::Float(*v as f64),
                    // Mitsuba takes three values as a <vector> (it refuses <rgb>).
                    Value::Vector(v) => RawValue::Rgb(v.to_array()),
                    _ => return Err(props.wrong_type(p, "<float> or <vector>")),
                },
            };
            props.finish(&["value"])?;
            Texture::RawConstant { value, span }
        }
        "mesh_attribute" => {
            let Some((name, p)) = props.string("name")? else {
                return Err(
                    Diagnostic::at(&node.span, "texture \"mesh_attribute\" needs a name")
                        .with_hint("add <string name=\"name\" value=\"vertex_color\"/>"),
                );
            };
            if !(name.starts_with("vertex_") || name.starts_with("face_")) {
                return Err(Diagnostic::at(
                    &p.value_span,
                    format!("mesh attribute name \"{name}\" must start with \"vertex_\" or \"face_\""),
                )
                .with_hint("Mitsuba names a PLY file's extra vertex properties vertex_NAME, face properties face_NAME"));
            }
            let name = name.to_string();
            let scale = props.float("scale")?.map_or(1.0, |(v, _)| v);
            props.finish(&["name", "scale"])?;
            Texture::MeshAttribute { name, scale, span }
        }
        "volume" => {
            // Mitsuba 3.9.1 reads `volume` as an object only (a float or colour there is
            // "the wrong type (expected object)"), and has no usable default.
            let volume = match props.find("volume") {
                Some(p) => match &p.value {
                    Value::Object(Object::Volume(v)) => {
                        p.used.set(true);
                        v.clone()
                    }
                    _ => {
                        return Err(props.wrong_type(
                            p,
                            "a nested <volume> (Mitsuba 3.9.1 takes no float, <rgb> or <spectrum> here: wrap it in a constvolume)",
                        ));
                    }
                },
                None => {
                    return Err(Diagnostic::at(
                        &node.span,
                        "texture \"volume\" needs a nested volume",
                    )
                    .with_hint("add <volume type=\"gridvolume\" name=\"volume\"> (or a constvolume) inside it"));
                }
            };
            props.finish(&["volume"])?;
            Texture::Volume {
                volume: Box::new(volume),
                span,
            }
        }
        _ => unreachable!(),
    };
    Ok(t)
}

// ---------------------------------------------------------------------------------------------
// Writing.

impl Writer<'_> {
    /// `<texture type=... name=...>`; `to_uv` as a 4×4 matrix whose z row and column are
    /// the identity's (Mitsuba drops them again).
    pub(crate) fn texture(&mut self, name: &str, t: &Texture) -> Result<()> {
        let span = t.span();
        self.open(&format!(
            "<texture type=\"{}\" name=\"{}\">",
            t.plugin(),
            esc(name)
        ));
        let to_uv = |s: &mut Self, m: &DMat3| -> Result<()> {
            if *m == DMat3::IDENTITY {
                return Ok(());
            }
            let (c0, c1, c2) = (m.x_axis, m.y_axis, m.z_axis);
            let m4 = DMat4::from_cols(
                glam::DVec4::new(c0.x, c0.y, 0.0, c0.z),
                glam::DVec4::new(c1.x, c1.y, 0.0, c1.z),
                glam::DVec4::new(0.0, 0.0, 1.0, 0.0),
                glam::DVec4::new(c2.x, c2.y, 0.0, c2.z),
            );
            s.matrix("to_uv", &m4, span, "the texture's to_uv")
        };
        match t {
            Texture::Bitmap {
                path,
                filter,
                wrap,
                raw,
                to_uv: m,
                span,
            } => {
                let file = self.file_name(path, span)?;
                self.line(&format!(
                    "<string name=\"filename\" value=\"{}\"/>",
                    esc(&file)
                ));
                if *filter == TexFilter::Nearest || self.opts.explicit_defaults {
                    let f = match filter {
                        TexFilter::Bilinear => "bilinear",
                        TexFilter::Nearest => "nearest",
                    };
                    self.line(&format!("<string name=\"filter_type\" value=\"{f}\"/>"));
                }
                if *wrap != TexWrap::Repeat || self.opts.explicit_defaults {
                    let w = match wrap {
                        TexWrap::Repeat => "repeat",
                        TexWrap::Mirror => "mirror",
                        TexWrap::Clamp => "clamp",
                    };
                    self.line(&format!("<string name=\"wrap_mode\" value=\"{w}\"/>"));
                }
                if *raw {
                    self.line("<boolean name=\"raw\" value=\"true\"/>");
                }
                to_uv(self, m)?;
            }
            Texture::Checkerboard {
                color0,
                color1,
                to_uv: m,
                span,
            } => {
                self.spectrum("color0", color0, Use::Reflectance, span)?;
                self.spectrum("color1", color1, Use::Reflectance, span)?;
                to_uv(self, m)?;
            }
            Texture::RawConstant { value, span } => match value {
                RawValue::Float(v) => self.float("value", *v, span, "the rawconstant value")?,
                RawValue::Rgb(c) => {
                    let v = self.nums(c, ", ", span, "the rawconstant value")?;
                    self.line(&format!("<vector name=\"value\" value=\"{v}\"/>"));
                }
            },
            Texture::MeshAttribute { name, scale, span } => {
                self.line(&format!("<string name=\"name\" value=\"{}\"/>", esc(name)));
                if *scale != 1.0 || self.opts.explicit_defaults {
                    self.float("scale", *scale, span, "the mesh_attribute scale")?;
                }
            }
            Texture::Volume { volume, span } => self.volume("volume", volume, span)?,
            // `spectrum` writes a pattern as its average colour before reaching here.
            Texture::Pattern { span, .. } => {
                return Err(Diagnostic::at(
                    span,
                    "a procedural pattern has no Mitsuba texture form",
                ));
            }
            Texture::ImageMap { span, .. } => {
                return Err(Diagnostic::at(
                    span,
                    "a POV-Ray image_map (an image projected in 3-D) has no Mitsuba texture form",
                )
                .with_hint("map the image by uv instead: image_map { … } with uv_mapping"));
            }
        }
        self.close("texture");
        Ok(())
    }
}
