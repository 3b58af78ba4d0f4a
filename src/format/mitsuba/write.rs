//! `ir::Scene` → Mitsuba 3 XML that Mitsuba 3.9 loads and renders as spektral does.
//!
//! The output is written so that `parse::mitsuba` reads it back into the same IR: numbers are
//! written with Rust's shortest round-trip formatting (the same f64 comes back), transforms
//! as one row-major `<matrix>`, spectra in the element that lowers to the same
//! `SpectrumDesc` for the place they are used in:
//!
//! | IR                                   | reflectance, η, k        | emitter                       |
//! |--------------------------------------|--------------------------|-------------------------------|
//! | `Uniform(v)`                         | `<float>`                | `<float>` (grey D65)          |
//! | `Rgb`                                | `<rgb>`                  | `<rgb>`                       |
//! | `Pointwise` `[360, 830]`, `[v, v]`   | `<spectrum value="λ:v">` | `<spectrum value="v">`        |
//! | `Pointwise`                          | `<spectrum value="λ:v, ...">` (both)                     |
//! | `Blackbody`                          | `<spectrum type="blackbody">` (both)                     |
//! | `Named("mitsuba-ior:X.eta"/".k")`    | conductor `material="X"` |                               |
//!
//! What Mitsuba cannot express is either an error located at the IR node (`Named` spectra
//! other than conductor presets, an area emitter outside a shape, an RGB reflectance outside
//! [0, 1], malformed spectra or meshes, non-finite numbers), or an approximation reported in
//! [`Emitted::notes`] and in an XML comment beside the value: a catalogue glass becomes its
//! n(λ_d) (Mitsuba has no dispersion), a filter radius Mitsuba derives itself, a sphere whose
//! `to_world` is not a similarity (Mitsuba keeps a sphere round), a duplicate shape id.
//!
//! Inline meshes (`ShapeKind::Mesh`) have no XML form in Mitsuba: they become OBJ files
//! beside the XML ([`Emitted::files`]), named `<stem>_mesh<K>.obj`.

use super::defaults::BOX_RADIUS;
use crate::diag::{Diagnostic, Result, Span};
use crate::ir::{
    ComponentFormat, Emitter, Filter, Fov, FovAxis, Integrator, PixelFormat, RawValue, SamplerKind,
    Scene, Sensor, SensorKind, Shape, ShapeKind, SpectrumDesc, TexFilter, TexWrap, Texture,
};
use glam::{DMat3, DMat4};
use std::collections::HashSet;
use std::fmt::Write as _;
use std::path::{Component, Path, PathBuf};

/// Choices the caller can make about the output.
#[derive(Clone, Debug)]
pub struct EmitOptions {
    /// Write inline meshes (`ShapeKind::Mesh`) as OBJ files beside the XML. When false, an
    /// inline mesh is an error (Mitsuba's XML has no inline triangles).
    pub meshes_as_obj: bool,
    /// Folder, relative to the XML's folder, for those OBJ files ("" = beside the XML).
    pub mesh_dir: PathBuf,
    /// Also write properties that equal Mitsuba's defaults (a dielectric's or conductor's
    /// `specular_reflectance` of 1, ...). Integrator, sensor, film and sampler settings are
    /// always written out.
    pub explicit_defaults: bool,
}

impl Default for EmitOptions {
    fn default() -> Self {
        EmitOptions {
            meshes_as_obj: true,
            mesh_dir: PathBuf::new(),
            explicit_defaults: false,
        }
    }
}

/// The translation of one scene.
#[derive(Clone, Debug, Default)]
pub struct Emitted {
    pub xml: String,
    /// Extra files to write beside the XML (path relative to the XML's folder, bytes),
    /// e.g. inline meshes as OBJ.
    pub files: Vec<(PathBuf, Vec<u8>)>,
    /// Approximations made, one per entry (each is also an XML comment in `xml`).
    pub notes: Vec<String>,
}

impl Emitted {
    /// Writes the XML to `out_path` and every extra file relative to its folder (creating
    /// folders as needed).
    pub fn write(&self, out_path: &Path) -> std::io::Result<()> {
        let dir = out_path.parent().unwrap_or(Path::new(""));
        if !dir.as_os_str().is_empty() {
            std::fs::create_dir_all(dir)?;
        }
        for (rel, bytes) in &self.files {
            crate::format::write_atomically(&dir.join(rel), bytes)?;
        }
        // The scene file last, through a temporary name.
        crate::format::write_atomically(out_path, self.xml.as_bytes())
    }
}

/// Translates `scene` into Mitsuba 3 XML to be written at `out_path` (which decides how
/// mesh file names are written: relative to its folder where possible).
pub fn to_mitsuba_xml(scene: &Scene, out_path: &Path) -> Result<Emitted> {
    to_mitsuba_xml_with(scene, out_path, &EmitOptions::default())
}

/// [`to_mitsuba_xml`] with options.
pub fn to_mitsuba_xml_with(scene: &Scene, out_path: &Path, opts: &EmitOptions) -> Result<Emitted> {
    let out_dir = absolute_dir(out_path);
    let stem = out_path
        .file_stem()
        .and_then(|s| s.to_str())
        .filter(|s| !s.is_empty())
        .unwrap_or("scene")
        .to_string();
    let mut w = Writer {
        out: String::new(),
        depth: 0,
        opts,
        out_dir,
        stem,
        files: Vec::new(),
        notes: Vec::new(),
        mesh_count: 0,
        ids: HashSet::new(),
    };
    w.scene(scene)?;
    Ok(Emitted {
        xml: w.out,
        files: w.files,
        notes: w.notes,
    })
}

// ---------------------------------------------------------------------------------------------
// Text helpers.

/// A number as text that parses back to the same f64 (shortest round-trip digits; an
/// exponent for very large or small magnitudes so the text stays short).
pub(crate) fn fmt_f64(x: f64) -> String {
    let a = x.abs();
    if x == 0.0 || (1e-5..1e16).contains(&a) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// Escapes text for an attribute value in double quotes.
pub(crate) fn esc(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            '\'' => o.push_str("&apos;"),
            '\n' => o.push_str("&#10;"),
            '\t' => o.push_str("&#9;"),
            '\r' => o.push_str("&#13;"),
            c => o.push(c),
        }
    }
    o
}

/// Text safe inside `<!-- -->` (no "--", no trailing '-').
fn comment_text(s: &str) -> String {
    let mut t = s.replace("--", "- -");
    while t.contains("--") {
        t = t.replace("--", "- -");
    }
    if t.ends_with('-') {
        t.push(' ');
    }
    t
}

/// How a spectrum is used: decides which element carries it and which checks apply.
#[derive(Clone, Copy, PartialEq, Eq)]
pub(crate) enum Use {
    /// Reflectance or transmittance: an RGB must lie in [0, 1] (Mitsuba rejects it otherwise).
    Reflectance,
    /// η, k.
    Unbounded,
    /// Radiance or intensity: `<float>` is grey D65, `<spectrum value="v">` is flat.
    Emission,
}

pub(crate) struct Writer<'a> {
    pub(crate) out: String,
    pub(crate) depth: usize,
    pub(crate) opts: &'a EmitOptions,
    /// The XML's folder, absolute.
    pub(crate) out_dir: PathBuf,
    pub(crate) stem: String,
    pub(crate) files: Vec<(PathBuf, Vec<u8>)>,
    pub(crate) notes: Vec<String>,
    pub(crate) mesh_count: usize,
    pub(crate) ids: HashSet<String>,
}

impl Writer<'_> {
    pub(crate) fn line(&mut self, s: &str) {
        for _ in 0..self.depth {
            self.out.push_str("    ");
        }
        self.out.push_str(s);
        self.out.push('\n');
    }

    pub(crate) fn open(&mut self, s: &str) {
        self.line(s);
        self.depth += 1;
    }

    pub(crate) fn close(&mut self, tag: &str) {
        self.depth -= 1;
        self.line(&format!("</{tag}>"));
    }

    pub(crate) fn comment(&mut self, s: &str) {
        self.line(&format!("<!-- {} -->", comment_text(s)));
    }

    /// Records an approximation: a note for the caller and a comment in the XML.
    pub(crate) fn note(&mut self, span: &Span, s: String) {
        self.comment(&s);
        self.notes.push(format!("{span}: {s}"));
    }

    /// A finite number as text, or an error at `span` naming `what`.
    pub(crate) fn num(&self, x: f64, span: &Span, what: &str) -> Result<String> {
        if x.is_finite() {
            Ok(fmt_f64(x))
        } else {
            Err(Diagnostic::at(
                span,
                format!("{what} is {x}: Mitsuba XML needs a finite number"),
            ))
        }
    }

    pub(crate) fn nums(&self, xs: &[f64], sep: &str, span: &Span, what: &str) -> Result<String> {
        let v: Result<Vec<String>> = xs.iter().map(|&x| self.num(x, span, what)).collect();
        Ok(v?.join(sep))
    }

    pub(crate) fn float(&mut self, name: &str, x: f64, span: &Span, what: &str) -> Result<()> {
        let v = self.num(x, span, what)?;
        self.line(&format!("<float name=\"{}\" value=\"{v}\"/>", esc(name)));
        Ok(())
    }

    pub(crate) fn matrix(&mut self, name: &str, m: &DMat4, span: &Span, what: &str) -> Result<()> {
        // Row-major: the rows of the matrix one after the other.
        let rows = m.transpose().to_cols_array();
        let v = self.nums(&rows, " ", span, what)?;
        self.open(&format!("<transform name=\"{name}\">"));
        self.line(&format!("<matrix value=\"{v}\"/>"));
        self.close("transform");
        Ok(())
    }

    // -----------------------------------------------------------------------------------------
    // Scene.

    fn scene(&mut self, scene: &Scene) -> Result<()> {
        self.out
            .push_str("<?xml version=\"1.0\" encoding=\"utf-8\"?>\n");
        self.comment("Mitsuba 3 scene written by spektral (convert)");
        self.open("<scene version=\"3.0.0\">");
        self.integrator(&scene.integrator)?;
        self.sensor(&scene.sensor)?;
        let mut constant: Option<&Span> = None;
        for e in &scene.emitters {
            match e {
                Emitter::Area { span, .. } => {
                    return Err(Diagnostic::at(
                        span,
                        "an area emitter that is not attached to a shape has no Mitsuba form",
                    )
                    .with_hint("attach it to the shape that emits"));
                }
                Emitter::Constant { span, .. } | Emitter::Envmap { span, .. } => {
                    if let Some(first) = constant {
                        return Err(Diagnostic::at(
                            span,
                            "a second environment emitter (constant or envmap): Mitsuba takes one",
                        )
                        .with_hint(format!("the first is at {first}")));
                    }
                    constant = Some(span);
                }
                Emitter::Point { .. }
                | Emitter::Spot { .. }
                | Emitter::Directional { .. }
                | Emitter::Projector { .. } => {}
            }
            self.emitter(e)?;
        }
        for s in &scene.shapes {
            self.shape(s)?;
        }
        self.close("scene");
        Ok(())
    }

    fn integrator(&mut self, i: &Integrator) -> Result<()> {
        self.open(&format!("<integrator type=\"{}\">", i.plugin_name()));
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
        }
        self.close("integrator");
        Ok(())
    }

    fn sensor(&mut self, s: &Sensor) -> Result<()> {
        let span = &s.span;
        match &s.kind {
            SensorKind::Perspective { fov_x } => {
                if !(*fov_x > 0.0 && *fov_x < 180.0) {
                    return Err(Diagnostic::at(
                        span,
                        format!(
                            "a horizontal field of view of {fov_x}° has no Mitsuba form (it must lie in (0, 180))"
                        ),
                    ));
                }
                self.open("<sensor type=\"perspective\">");
                self.float("fov", *fov_x, span, "the field of view")?;
                self.line("<string name=\"fov_axis\" value=\"x\"/>");
            }
            SensorKind::Orthographic => self.open("<sensor type=\"orthographic\">"),
            SensorKind::ThinLens {
                fov_x,
                aperture_radius,
                focus_distance,
            } => {
                self.open("<sensor type=\"thinlens\">");
                self.float("fov", *fov_x, span, "the field of view")?;
                self.line("<string name=\"fov_axis\" value=\"x\"/>");
                self.float("aperture_radius", *aperture_radius, span, "aperture_radius")?;
                self.float("focus_distance", *focus_distance, span, "focus_distance")?;
            }
        }
        self.float("near_clip", s.near_clip, span, "near_clip")?;
        self.float("far_clip", s.far_clip, span, "far_clip")?;
        self.matrix("to_world", &s.to_world, span, "the camera's to_world")?;

        let sm = &s.sampler;
        match sm.kind {
            SamplerKind::Independent => self.open("<sampler type=\"independent\">"),
            SamplerKind::Stratified { .. } => self.open("<sampler type=\"stratified\">"),
            SamplerKind::MultiJitter { .. } => self.open("<sampler type=\"multijitter\">"),
        }
        if let SamplerKind::Stratified { jitter: false }
        | SamplerKind::MultiJitter { jitter: false } = sm.kind
        {
            self.line("<boolean name=\"jitter\" value=\"false\"/>");
        }
        self.line(&format!(
            "<integer name=\"sample_count\" value=\"{}\"/>",
            sm.sample_count
        ));
        if sm.seed > u32::MAX as u64 {
            return Err(Diagnostic::at(
                span,
                format!(
                    "sampler seed {} is out of Mitsuba's range [0, {}]",
                    sm.seed,
                    u32::MAX
                ),
            ));
        }
        self.line(&format!("<integer name=\"seed\" value=\"{}\"/>", sm.seed));
        self.close("sampler");

        let f = &s.film;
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
        match f.filter {
            Filter::Box { radius } => {
                if radius != BOX_RADIUS {
                    let r = self.num(radius, span, "the box filter's radius")?;
                    self.note(
                        span,
                        format!("box filter radius {r} px written as Mitsuba's box, whose radius is always 0.5 px"),
                    );
                }
                self.line("<rfilter type=\"box\"/>");
            }
            Filter::Tent { radius } => {
                self.open("<rfilter type=\"tent\">");
                self.float("radius", radius, span, "the tent filter's radius")?;
                self.close("rfilter");
            }
            Filter::Gaussian { stddev, radius } => {
                let sd = self.num(stddev, span, "the gaussian filter's stddev")?;
                if radius != 4.0 * stddev {
                    let r = self.num(radius, span, "the gaussian filter's radius")?;
                    self.note(
                        span,
                        format!(
                            "gaussian filter radius {r} px: Mitsuba always cuts its gaussian at 4 stddev = {} px",
                            fmt_f64(4.0 * stddev)
                        ),
                    );
                }
                self.open("<rfilter type=\"gaussian\">");
                self.line(&format!("<float name=\"stddev\" value=\"{sd}\"/>"));
                self.close("rfilter");
            }
        }
        self.close("film");
        self.close("sensor");
        Ok(())
    }

    // -----------------------------------------------------------------------------------------
    // Spectra.

    pub(crate) fn spectrum(
        &mut self,
        name: &str,
        s: &SpectrumDesc,
        usage: Use,
        span: &Span,
    ) -> Result<()> {
        let what = format!("\"{name}\"");
        match s {
            SpectrumDesc::Texture(t) => self.texture(name, t),
            SpectrumDesc::Uniform(v) => self.float(name, *v, span, &what),
            SpectrumDesc::Rgb(c) => {
                if usage == Use::Reflectance && c.iter().any(|x| !(0.0..=1.0).contains(x)) {
                    return Err(Diagnostic::at(
                        span,
                        format!(
                            "RGB {what} [{}, {}, {}] lies outside [0, 1], which Mitsuba rejects for a reflectance",
                            c[0], c[1], c[2]
                        ),
                    ));
                }
                let v = self.nums(c, ", ", span, &what)?;
                self.line(&format!("<rgb name=\"{}\" value=\"{v}\"/>", esc(name)));
                Ok(())
            }
            SpectrumDesc::Pointwise {
                wavelengths,
                values,
            } => {
                if wavelengths.len() != values.len() || wavelengths.len() < 2 {
                    return Err(Diagnostic::at(
                        span,
                        format!(
                            "spectrum {what} has {} wavelengths and {} values: Mitsuba needs two or more (λ, value) pairs",
                            wavelengths.len(),
                            values.len()
                        ),
                    ));
                }
                if wavelengths.windows(2).any(|w| w[0] >= w[1]) {
                    return Err(Diagnostic::at(
                        span,
                        format!("spectrum {what}: the wavelengths must increase"),
                    ));
                }
                if usage == Use::Emission
                    && wavelengths[..] == [360.0, 830.0]
                    && values[0] == values[1]
                {
                    // Flat over Mitsuba's whole sampled range: Mitsuba's uniform spectrum.
                    let v = self.num(values[0], span, &what)?;
                    self.line(&format!("<spectrum name=\"{}\" value=\"{v}\"/>", esc(name)));
                    return Ok(());
                }
                let mut text = String::new();
                for (i, (l, v)) in wavelengths.iter().zip(values).enumerate() {
                    if i > 0 {
                        text.push_str(", ");
                    }
                    let _ = write!(
                        text,
                        "{}:{}",
                        self.num(*l, span, &what)?,
                        self.num(*v, span, &what)?
                    );
                }
                self.line(&format!(
                    "<spectrum name=\"{}\" value=\"{text}\"/>",
                    esc(name)
                ));
                Ok(())
            }
            SpectrumDesc::Blackbody { temperature } => {
                if temperature.is_nan() || *temperature <= 0.0 {
                    return Err(Diagnostic::at(
                        span,
                        format!("blackbody {what} at {temperature} K: the temperature must be > 0"),
                    ));
                }
                self.open(&format!(
                    "<spectrum type=\"blackbody\" name=\"{}\">",
                    esc(name)
                ));
                self.float(
                    "temperature",
                    *temperature,
                    span,
                    "the blackbody temperature",
                )?;
                self.close("spectrum");
                Ok(())
            }
            SpectrumDesc::Named(n) => match crate::spectral::named::lookup(n) {
                // Mitsuba knows no catalogue names: write the values at 5 nm, and say so.
                Some(curve) => {
                    let wavelengths: Vec<f64> = (0..=94).map(|i| 360.0 + 5.0 * i as f64).collect();
                    let values: Vec<f64> = wavelengths
                        .iter()
                        .map(|&l| curve.eval_at(l as f32) as f64)
                        .collect();
                    self.notes.push(format!("{span}: the catalogue spectrum \"{n}\" is written as its values at 5 nm over 360-830 nm"));
                    self.spectrum(
                        name,
                        &SpectrumDesc::Pointwise {
                            wavelengths,
                            values,
                        },
                        usage,
                        span,
                    )
                }
                None => Err(Diagnostic::at(
                    span,
                    format!("the catalogue spectrum \"{n}\" used as {what} has no Mitsuba form"),
                )
                .with_hint(
                    "Mitsuba names spectra only as conductor presets (material=\"Au\", ...)",
                )),
            },
        }
    }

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
        }
        self.close("texture");
        Ok(())
    }

    fn emitter(&mut self, e: &Emitter) -> Result<()> {
        match e {
            Emitter::Area { radiance, span } => {
                self.open("<emitter type=\"area\">");
                self.spectrum("radiance", radiance, Use::Emission, span)?;
            }
            Emitter::Point {
                position,
                intensity,
                span,
            } => {
                self.open("<emitter type=\"point\">");
                let p = self.nums(
                    &position.to_array(),
                    ", ",
                    span,
                    "the point light's position",
                )?;
                self.line(&format!("<point name=\"position\" value=\"{p}\"/>"));
                self.spectrum("intensity", intensity, Use::Emission, span)?;
            }
            Emitter::Constant { radiance, span } => {
                self.open("<emitter type=\"constant\">");
                self.spectrum("radiance", radiance, Use::Emission, span)?;
            }
            Emitter::Spot {
                to_world,
                intensity,
                cutoff_angle,
                beam_width,
                texture,
                span,
            } => {
                self.open("<emitter type=\"spot\">");
                if *to_world != DMat4::IDENTITY {
                    self.matrix("to_world", to_world, span, "the spot light's to_world")?;
                }
                self.spectrum("intensity", intensity, Use::Emission, span)?;
                self.float(
                    "cutoff_angle",
                    *cutoff_angle,
                    span,
                    "the spot's cutoff_angle",
                )?;
                self.float("beam_width", *beam_width, span, "the spot's beam_width")?;
                if let Some(t) = texture {
                    self.texture("texture", t)?;
                }
            }
            Emitter::Projector {
                to_world,
                irradiance,
                scale,
                fov,
                span,
            } => {
                self.open("<emitter type=\"projector\">");
                if *to_world != DMat4::IDENTITY {
                    self.matrix("to_world", to_world, span, "the projector's to_world")?;
                }
                self.spectrum("irradiance", irradiance, Use::Reflectance, span)?;
                if *scale != 1.0 {
                    self.float("scale", *scale, span, "the projector's scale")?;
                }
                // As written: the horizontal angle depends on the image's aspect, which only
                // bind reads (`resolve_projector_fovs` turns it into fov along x first).
                match *fov {
                    Fov::Angle { degrees, axis } => {
                        self.float("fov", degrees, span, "the projector's fov")?;
                        if axis != FovAxis::X {
                            let a = match axis {
                                FovAxis::X => "x",
                                FovAxis::Y => "y",
                                FovAxis::Diagonal => "diagonal",
                                FovAxis::Smaller => "smaller",
                                FovAxis::Larger => "larger",
                            };
                            self.line(&format!("<string name=\"fov_axis\" value=\"{a}\"/>"));
                        }
                    }
                    Fov::FocalLength { mm } => {
                        let v = self.num(mm, span, "the projector's focal_length")?;
                        self.line(&format!("<string name=\"focal_length\" value=\"{v}mm\"/>"));
                    }
                }
            }
            Emitter::Directional {
                direction,
                irradiance,
                span,
            } => {
                self.open("<emitter type=\"directional\">");
                let d = self.nums(
                    &direction.to_array(),
                    ", ",
                    span,
                    "the directional light's direction",
                )?;
                self.line(&format!("<vector name=\"direction\" value=\"{d}\"/>"));
                self.spectrum("irradiance", irradiance, Use::Emission, span)?;
            }
            Emitter::Envmap {
                filename,
                scale,
                to_world,
                span,
            } => {
                self.open("<emitter type=\"envmap\">");
                let name = self.file_name(filename, span)?;
                self.line(&format!(
                    "<string name=\"filename\" value=\"{}\"/>",
                    esc(&name)
                ));
                if *scale != 1.0 {
                    self.float("scale", *scale, span, "the envmap's scale")?;
                }
                if *to_world != DMat4::IDENTITY {
                    self.matrix("to_world", to_world, span, "the envmap's to_world")?;
                }
            }
        }
        self.close("emitter");
        Ok(())
    }

    // -----------------------------------------------------------------------------------------
    // Shapes.

    fn shape(&mut self, s: &Shape) -> Result<()> {
        let span = &s.span;
        let ty = match &s.kind {
            ShapeKind::Sphere => "sphere",
            ShapeKind::Rectangle => "rectangle",
            ShapeKind::Cube => "cube",
            ShapeKind::Disk => "disk",
            ShapeKind::Obj { .. } | ShapeKind::Mesh(_) => "obj",
            ShapeKind::Ply { .. } => "ply",
            ShapeKind::Serialized { .. } => "serialized",
            ShapeKind::Cylinder => "cylinder",
            ShapeKind::SdfGrid { .. } => "sdfgrid",
        };
        let mut head = format!("<shape type=\"{ty}\"");
        let mut dropped_id = None;
        if let Some(id) = &s.id {
            if self.ids.insert(id.clone()) {
                let _ = write!(head, " id=\"{}\"", esc(id));
            } else {
                dropped_id = Some(id.clone());
            }
        }
        head.push('>');
        self.open(&head);
        if let Some(id) = dropped_id {
            self.note(
                span,
                format!(
                    "a second shape with id \"{id}\": the id is left out (Mitsuba ids are unique)"
                ),
            );
        }
        match &s.kind {
            ShapeKind::Obj {
                path, face_normals, ..
            }
            | ShapeKind::Ply { path, face_normals }
            | ShapeKind::Serialized {
                path, face_normals, ..
            } => {
                let name = self.file_name(path, span)?;
                self.line(&format!(
                    "<string name=\"filename\" value=\"{}\"/>",
                    esc(&name)
                ));
                if *face_normals {
                    self.line("<boolean name=\"face_normals\" value=\"true\"/>");
                }
                match &s.kind {
                    ShapeKind::Obj {
                        flip_tex_coords: false,
                        ..
                    } => self.line("<boolean name=\"flip_tex_coords\" value=\"false\"/>"),
                    ShapeKind::Serialized { shape_index, .. } if *shape_index != 0 => self.line(
                        &format!("<integer name=\"shape_index\" value=\"{shape_index}\"/>"),
                    ),
                    _ => {}
                }
            }
            ShapeKind::Mesh(m) => {
                if !self.opts.meshes_as_obj {
                    return Err(Diagnostic::at(
                        span,
                        "an inline triangle mesh has no Mitsuba XML form",
                    )
                    .with_hint("let convert write it as an OBJ file beside the XML"));
                }
                let (rel, bytes, face_normals) = self.mesh_obj(m, span)?;
                let name = path_text(&rel, span)?;
                self.line(&format!(
                    "<string name=\"filename\" value=\"{}\"/>",
                    esc(&name)
                ));
                if face_normals {
                    self.line("<boolean name=\"face_normals\" value=\"true\"/>");
                }
                self.files.push((rel, bytes));
            }
            ShapeKind::SdfGrid { path, smooth } => {
                let name = self.file_name(path, span)?;
                self.line(&format!(
                    "<string name=\"filename\" value=\"{}\"/>",
                    esc(&name)
                ));
                if !*smooth {
                    self.line("<string name=\"normals\" value=\"analytic\"/>");
                }
                let lin = glam::DMat3::from_mat4(s.to_world);
                let off_diagonal = [
                    lin.x_axis.y,
                    lin.x_axis.z,
                    lin.y_axis.x,
                    lin.y_axis.z,
                    lin.z_axis.x,
                    lin.z_axis.y,
                ];
                if off_diagonal.iter().any(|v| {
                    v.abs()
                        > 1e-9
                            * lin
                                .abs()
                                .to_cols_array()
                                .iter()
                                .fold(0.0f64, |a, b| a.max(*b))
                }) {
                    self.note(
                        span,
                        "sdfgrid with a rotating to_world (instances are written flattened): Mitsuba 3.9.1 warns that an sdfgrid's to_world should not rotate and asks for a shapegroup + instance instead".to_string(),
                    );
                }
            }
            ShapeKind::Sphere if !is_similarity(&s.to_world) => {
                self.note(
                    span,
                    "sphere with a non-uniform scale or shear: Mitsuba keeps spheres round (it warns and uses the centre and one axis length)".to_string(),
                );
            }
            _ => {}
        }
        if s.to_world != DMat4::IDENTITY {
            self.matrix("to_world", &s.to_world, span, "the shape's to_world")?;
        }
        if s.flip_normals {
            self.line("<boolean name=\"flip_normals\" value=\"true\"/>");
        }
        if let Some(b) = &s.bsdf {
            super::bsdf::write(self, b, span)?;
        }
        if let Some(e) = &s.emitter {
            match e {
                Emitter::Area { .. } => self.emitter(e)?,
                other => {
                    return Err(Diagnostic::at(
                        other.span(),
                        "only an area emitter can be attached to a shape in Mitsuba",
                    ));
                }
            }
        }
        self.close("shape");
        Ok(())
    }

    /// How a mesh file is named in the XML: relative to the XML's folder if possible,
    /// absolute otherwise.
    pub(crate) fn file_name(&self, path: &Path, span: &Span) -> Result<String> {
        let abs = absolute(path);
        let abs = abs.canonicalize().unwrap_or(abs);
        match relative_to(&abs, &self.out_dir) {
            Some(rel) if !rel.as_os_str().is_empty() => path_text(&rel, span),
            _ => path_text(&abs, span),
        }
    }

    /// An inline mesh as OBJ text: its file name (relative to the XML), bytes, and whether
    /// Mitsuba must shade it with face normals (the IR mesh has no per-vertex normals).
    fn mesh_obj(
        &mut self,
        m: &crate::ir::InlineMesh,
        span: &Span,
    ) -> Result<(PathBuf, Vec<u8>, bool)> {
        if m.indices.is_empty() || !m.indices.len().is_multiple_of(3) {
            return Err(Diagnostic::at(
                span,
                format!(
                    "inline mesh with {} indices: a mesh needs three per triangle and at least one triangle",
                    m.indices.len()
                ),
            ));
        }
        if let Some(&bad) = m.indices.iter().find(|&&i| i as usize >= m.positions.len()) {
            return Err(Diagnostic::at(
                span,
                format!(
                    "inline mesh index {bad} is past its {} vertices",
                    m.positions.len()
                ),
            ));
        }
        // As in `bind`: normals count only if there is one per position.
        let normals = m.normals.len() == m.positions.len();
        let mut t = String::new();
        let _ = writeln!(
            t,
            "# inline mesh written by spektral (convert), from {span}"
        );
        for p in &m.positions {
            let v = self.nums(&p.to_array(), " ", span, "a mesh vertex")?;
            let _ = writeln!(t, "v {v}");
        }
        if normals {
            for n in &m.normals {
                let v = self.nums(&n.to_array(), " ", span, "a mesh normal")?;
                let _ = writeln!(t, "vn {v}");
            }
        }
        for tri in m.indices.chunks_exact(3) {
            let [a, b, c] = [tri[0] + 1, tri[1] + 1, tri[2] + 1];
            if normals {
                let _ = writeln!(t, "f {a}//{a} {b}//{b} {c}//{c}");
            } else {
                let _ = writeln!(t, "f {a} {b} {c}");
            }
        }
        let name = format!("{}_mesh{}.obj", self.stem, self.mesh_count);
        self.mesh_count += 1;
        let rel = self.opts.mesh_dir.join(name);
        Ok((rel, t.into_bytes(), !normals))
    }
}

/// Whether the linear part of `m` is a rotation times a uniform scale (up to rounding).
fn is_similarity(m: &DMat4) -> bool {
    let l = DMat3::from_mat4(*m);
    let c = [l.x_axis, l.y_axis, l.z_axis];
    let len = c.map(|v| v.length());
    let s = len[0];
    if s.is_nan() || s <= 0.0 {
        return false;
    }
    let tol = 1e-6;
    len.iter().all(|&x| ((x - s) / s).abs() < tol)
        && (c[0].dot(c[1]) / (s * s)).abs() < tol
        && (c[0].dot(c[2]) / (s * s)).abs() < tol
        && (c[1].dot(c[2]) / (s * s)).abs() < tol
}

/// A path as XML text (forward slashes), or an error if it is not valid Unicode.
fn path_text(p: &Path, span: &Span) -> Result<String> {
    let s = p.to_str().ok_or_else(|| {
        Diagnostic::at(
            span,
            format!("the file name \"{}\" is not valid Unicode", p.display()),
        )
    })?;
    Ok(if std::path::MAIN_SEPARATOR == '\\' {
        s.replace('\\', "/")
    } else {
        s.to_string()
    })
}

fn absolute(p: &Path) -> PathBuf {
    if p.is_absolute() {
        p.to_path_buf()
    } else {
        std::env::current_dir()
            .map(|d| d.join(p))
            .unwrap_or_else(|_| p.to_path_buf())
    }
}

/// The folder `out_path` lies in, absolute and canonical where it exists.
fn absolute_dir(out_path: &Path) -> PathBuf {
    let dir = match out_path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let abs = absolute(&dir);
    abs.canonicalize().unwrap_or_else(|_| normalise(&abs))
}

/// Removes `.` and resolves `..` lexically.
fn normalise(p: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for c in p.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir => {
                out.pop();
            }
            c => out.push(c.as_os_str()),
        }
    }
    out
}

/// `path` relative to the folder `base` (both absolute), with `..` where needed; `None` if
/// they share nothing below the root (other drives, or /tmp beside /work).
fn relative_to(path: &Path, base: &Path) -> Option<PathBuf> {
    let (path, base) = (normalise(path), normalise(base));
    let p: Vec<Component> = path.components().collect();
    let b: Vec<Component> = base.components().collect();
    if p.first() != b.first() {
        return None;
    }
    let common = p.iter().zip(&b).take_while(|(x, y)| x == y).count();
    // Sharing only the root (or a drive) means a path up to the root and down again: the
    // absolute path says the same more plainly.
    if p[..common]
        .iter()
        .all(|c| matches!(c, Component::RootDir | Component::Prefix(_)))
    {
        return None;
    }
    let mut out = PathBuf::new();
    for _ in common..b.len() {
        out.push("..");
    }
    for c in &p[common..] {
        out.push(c.as_os_str());
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_round_trip() {
        for x in [
            0.0,
            -0.0,
            1.0,
            0.1,
            1.0 / 3.0,
            1e-7,
            6.02e23,
            -2.5e-300,
            f64::MAX,
            f64::MIN_POSITIVE,
            5e-324,
            123456.789,
        ] {
            let t = fmt_f64(x);
            let y: f64 = t.parse().unwrap();
            assert_eq!(x.to_bits(), y.to_bits(), "{x} → {t}");
        }
    }

    #[test]
    fn relative_paths() {
        assert_eq!(
            relative_to(Path::new("/a/b/c.obj"), Path::new("/a/d")),
            Some(PathBuf::from("../b/c.obj"))
        );
        assert_eq!(
            relative_to(Path::new("/a/b/c.obj"), Path::new("/a")),
            Some(PathBuf::from("b/c.obj"))
        );
        assert_eq!(relative_to(Path::new("/a/b.obj"), Path::new("/c")), None);
    }

    #[test]
    fn comments_never_hold_double_dashes() {
        assert!(!comment_text("a -- b --- c-").contains("--"));
        assert!(!comment_text("-").ends_with('-'));
    }
}
