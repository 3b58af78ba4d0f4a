//! The film plugin `hdrfilm` (size, pixel and component format, its reconstruction filter)
//! and the film of a sensor that has none.

use super::defaults::{DEFAULT_FILM_SIZE, DEFAULT_GAUSSIAN_STDDEV};
use super::props::{Object, Props};
use super::scene::Reader;
use super::write::Writer;
use crate::diag::{Diagnostic, Result, Span};
use crate::ir::{ComponentFormat, Film, Filter, PixelFormat};

/// The film types spektral reads, by XML name.
pub(crate) const PLUGINS: &[(&str, Reader<Film>)] = &[("hdrfilm", |p, _| film(p))];

pub(crate) fn default_film() -> Film {
    Film {
        width: DEFAULT_FILM_SIZE.0,
        height: DEFAULT_FILM_SIZE.1,
        pixel_format: PixelFormat::Rgb,
        component_format: ComponentFormat::Float16,
        filter: Filter::Gaussian {
            stddev: DEFAULT_GAUSSIAN_STDDEV,
            radius: 4.0 * DEFAULT_GAUSSIAN_STDDEV,
        },
    }
}

fn film(props: &Props) -> Result<Film> {
    let width = props.int_in("width", DEFAULT_FILM_SIZE.0 as i64, 1, 1 << 16)? as u32;
    let height = props.int_in("height", DEFAULT_FILM_SIZE.1 as i64, 1, 1 << 16)? as u32;
    let pixel_format = match props.string("pixel_format")? {
        None => PixelFormat::Rgb,
        Some((s, p)) => match s.to_ascii_lowercase().as_str() {
            "rgb" => PixelFormat::Rgb,
            "rgba" => PixelFormat::Rgba,
            "xyz" => PixelFormat::Xyz,
            "xyza" => PixelFormat::Xyza,
            "luminance" => PixelFormat::Luminance,
            "luminance_alpha" => PixelFormat::LuminanceAlpha,
            _ => {
                return Err(Diagnostic::at(&p.value_span, format!("unknown pixel_format \"{s}\""))
                    .with_hint("pixel_format is one of rgb, rgba, xyz, xyza, luminance, luminance_alpha"));
            }
        },
    };
    let component_format = match props.string("component_format")? {
        None => ComponentFormat::Float16,
        Some((s, p)) => match s.to_ascii_lowercase().as_str() {
            "float16" => ComponentFormat::Float16,
            "float32" => ComponentFormat::Float32,
            _ => {
                return Err(Diagnostic::at(
                    &p.value_span,
                    format!("unsupported component_format \"{s}\""),
                )
                .with_hint("component_format is float16 or float32"));
            }
        },
    };
    if let Some((s, p)) = props.string("file_format")? {
        if !matches!(s.to_ascii_lowercase().as_str(), "openexr" | "exr") {
            return Err(
                Diagnostic::at(&p.value_span, format!("unsupported file_format \"{s}\""))
                    .with_hint("spektral writes OpenEXR: file_format \"openexr\""),
            );
        }
    }
    let filter = match props.single_object("rfilter")? {
        Some((Object::Filter(f), _)) => *f,
        _ => default_film().filter,
    };
    props.finish(&[
        "width",
        "height",
        "pixel_format",
        "component_format",
        "file_format",
        "an rfilter",
    ])?;
    Ok(Film {
        width,
        height,
        pixel_format,
        component_format,
        filter,
    })
}

// ---------------------------------------------------------------------------------------------
// Writing.

impl Writer<'_> {
    /// The film, inside the sensor (`span`, where its errors point).
    pub(crate) fn film(&mut self, f: &Film, span: &Span) -> Result<()> {
        self.open("<film type=\"hdrfilm\">");
        self.line(&format!("<integer name=\"width\" value=\"{}\"/>", f.width));
        self.line(&format!(
            "<integer name=\"height\" value=\"{}\"/>",
            f.height
        ));
        let pf = match f.pixel_format {
            PixelFormat::Rgb => "rgb",
            PixelFormat::Rgba => "rgba",
            PixelFormat::Xyz => "xyz",
            PixelFormat::Xyza => "xyza",
            PixelFormat::Luminance => "luminance",
            PixelFormat::LuminanceAlpha => "luminance_alpha",
        };
        self.line(&format!("<string name=\"pixel_format\" value=\"{pf}\"/>"));
        let cf = match f.component_format {
            ComponentFormat::Float16 => "float16",
            ComponentFormat::Float32 => "float32",
        };
        self.line(&format!(
            "<string name=\"component_format\" value=\"{cf}\"/>"
        ));
        self.rfilter(f.filter, span)?;
        self.close("film");
        Ok(())
    }
}
