//! The one plain scene description that every front end (Mitsuba XML, POV) lowers into
//! and every back end (the renderer's `bind`, the emitters of `convert`) reads.
//!
//! It holds *descriptions*: an RGB triple, a list of (λ, value) points, a blackbody
//! temperature, a preset name, a file path. Turning them into runtime spectra is `bind`'s job.
//! Every node that can be wrong at bind time carries the `Span` it came from.

use crate::diag::Span;
use glam::{DMat3, DMat4, DVec3};
use std::path::PathBuf;

#[derive(Clone, Debug)]
pub struct Scene {
    pub integrator: Integrator,
    pub sensor: Sensor,
    pub shapes: Vec<Shape>,
    /// Emitters that are not attached to a shape (point, constant, ...).
    pub emitters: Vec<Emitter>,
}

#[derive(Clone, Debug, PartialEq)]
pub enum Integrator {
    /// Unidirectional path tracing with next-event estimation and MIS.
    Path {
        /// Longest path in segments; -1 is unbounded (Mitsuba's default).
        max_depth: i32,
        /// Depth from which Russian roulette starts (Mitsuba: 5).
        rr_depth: u32,
        /// Camera rays pass through emitters (they still light the scene).
        hide_emitters: bool,
    },
}

#[derive(Clone, Debug)]
pub struct Sensor {
    pub kind: SensorKind,
    /// Camera to world. Camera space: +z forward, +y up, +x to the image's left (Mitsuba).
    pub to_world: DMat4,
    pub near_clip: f64,
    pub far_clip: f64,
    pub film: Film,
    pub sampler: Sampler,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub enum SensorKind {
    /// Pinhole camera; `fov_x` is the full horizontal field of view in degrees, already
    /// resolved from Mitsuba's fov/fov_axis/focal_length and the film's aspect ratio.
    Perspective { fov_x: f64 },
}

#[derive(Clone, Debug, PartialEq)]
pub struct Film {
    pub width: u32,
    pub height: u32,
    pub pixel_format: PixelFormat,
    pub component_format: ComponentFormat,
    pub filter: Filter,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PixelFormat {
    Rgb,
    Rgba,
    Xyz,
    Xyza,
    Luminance,
    LuminanceAlpha,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ComponentFormat {
    Float16,
    Float32,
}

/// Reconstruction filters, radii in pixels (Mitsuba's defaults in the comments).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Filter {
    /// radius 0.5
    Box { radius: f64 },
    /// radius 1
    Tent { radius: f64 },
    /// stddev 0.5, radius 4·stddev
    Gaussian { stddev: f64, radius: f64 },
}

#[derive(Clone, Debug, PartialEq)]
pub struct Sampler {
    pub kind: SamplerKind,
    pub sample_count: u32,
    pub seed: u64,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SamplerKind {
    Independent,
}

#[derive(Clone, Debug)]
pub struct Shape {
    pub kind: ShapeKind,
    pub to_world: DMat4,
    pub flip_normals: bool,
    /// `None` means Mitsuba's default: diffuse 0.5, or black if the shape emits.
    pub bsdf: Option<Bsdf>,
    pub emitter: Option<Emitter>,
    pub id: Option<String>,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub enum ShapeKind {
    /// Local unit sphere, placed by `to_world` (center and radius are already folded in).
    Sphere,
    /// The square [-1,1]² at z = 0, normal +z.
    Rectangle,
    /// The cube [-1,1]³ as 12 triangles with outward normals.
    Cube,
    /// The unit disk at z = 0, normal +z.
    Disk,
    /// A Wavefront OBJ mesh, read at bind time. `flip_tex_coords` (Mitsuba's default)
    /// turns v into 1 − v.
    Obj {
        path: PathBuf,
        face_normals: bool,
        flip_tex_coords: bool,
    },
    /// A triangle mesh given inline (POV-Ray's triangle, mesh, mesh2; tessellated
    /// primitives), in local space. `normals` is empty or one per position.
    Mesh(InlineMesh),
}

#[derive(Clone, Debug, PartialEq)]
pub struct InlineMesh {
    pub positions: Vec<DVec3>,
    pub normals: Vec<DVec3>,
    /// Three indices into `positions` per triangle.
    pub indices: Vec<u32>,
}

#[derive(Clone, Debug, PartialEq)]
pub enum Bsdf {
    Diffuse {
        reflectance: SpectrumDesc,
    },
    Dielectric {
        int_ior: Ior,
        ext_ior: Ior,
        specular_reflectance: SpectrumDesc,
        specular_transmittance: SpectrumDesc,
    },
    Conductor {
        eta: SpectrumDesc,
        k: SpectrumDesc,
        specular_reflectance: SpectrumDesc,
    },
    /// Front side uses `front`, back side uses `back` (the same BSDF if given once).
    TwoSided {
        front: Box<Bsdf>,
        back: Box<Bsdf>,
    },
    /// Mitsuba's `mask`: `nested` where opaque, a straight pass-through elsewhere.
    /// `opacity` is a float or a texture (read with `eval_1`).
    Mask {
        opacity: SpectrumDesc,
        nested: Box<Bsdf>,
    },
    /// Mitsuba's `bumpmap`: the shading frame is tilted by the gradient of
    /// `scale · height(uv)`.
    BumpMap {
        height: Box<Texture>,
        scale: f64,
        perturb: Perturb,
        nested: Box<Bsdf>,
    },
    /// Mitsuba's `normalmap`: the shading normal is read from an RGB texture (tangent space,
    /// 2·rgb − 1).
    NormalMap {
        normalmap: Box<Texture>,
        perturb: Perturb,
        nested: Box<Bsdf>,
    },
}

/// Options shared by `bumpmap` and `normalmap` (Mitsuba 3.9: both true by default).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Perturb {
    /// Keep the perturbed normal on the incident side (Schüssler et al. 2017).
    pub flip_invalid_normals: bool,
    /// Attenuate with the shadow-terminator term of Conty Estevez et al. 2019.
    pub use_shadowing_function: bool,
}

impl Default for Perturb {
    fn default() -> Self {
        Perturb {
            flip_invalid_normals: true,
            use_shadowing_function: true,
        }
    }
}

/// A texture: a value that varies over the surface, read at the hit's `uv`.
#[derive(Clone, Debug, PartialEq)]
pub enum Texture {
    /// An image file (PNG, JPEG, BMP, OpenEXR).
    Bitmap {
        path: PathBuf,
        filter: TexFilter,
        wrap: TexWrap,
        /// No sRGB decoding and no spectral upsampling (normal maps, linear data).
        raw: bool,
        /// Applied to uv before the lookup (Mitsuba's 3×3 `to_uv`).
        to_uv: DMat3,
        span: Span,
    },
    /// `color0` where the fractional parts of u and v are both above or both at most ½.
    Checkerboard {
        color0: SpectrumDesc,
        color1: SpectrumDesc,
        to_uv: DMat3,
        span: Span,
    },
    /// A value used as it is (no upsampling): a float, or an RGB triple for `eval_3`
    /// (normal maps).
    RawConstant { value: RawValue, span: Span },
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RawValue {
    Float(f64),
    Rgb([f64; 3]),
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TexFilter {
    Bilinear,
    Nearest,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TexWrap {
    Repeat,
    Mirror,
    Clamp,
}

impl Texture {
    pub fn span(&self) -> &Span {
        match self {
            Texture::Bitmap { span, .. }
            | Texture::Checkerboard { span, .. }
            | Texture::RawConstant { span, .. } => span,
        }
    }

    /// Mitsuba's plugin name.
    pub fn plugin(&self) -> &'static str {
        match self {
            Texture::Bitmap { .. } => "bitmap",
            Texture::Checkerboard { .. } => "checkerboard",
            Texture::RawConstant { .. } => "rawconstant",
        }
    }
}

/// An index of refraction: a number (Mitsuba's named IORs are resolved to theirs), or a
/// catalogue glass whose n(λ) makes the material dispersive.
#[derive(Clone, Debug, PartialEq)]
pub enum Ior {
    Value(f64),
    /// A Schott catalogue glass by its catalogue name, e.g. "N-BK7".
    Glass(String),
}

#[derive(Clone, Debug, PartialEq)]
pub enum Emitter {
    /// Attached to a shape; emits on the side its normal faces.
    Area { radiance: SpectrumDesc, span: Span },
    Point {
        position: DVec3,
        intensity: SpectrumDesc,
        span: Span,
    },
    /// Uniform radiance from every direction at infinity.
    Constant { radiance: SpectrumDesc, span: Span },
}

/// How a spectrum was written in the scene. What it becomes depends on where it is used
/// (a reflectance, an emission scaled by D65, or an unbounded quantity such as η), which
/// `bind` decides.
#[derive(Clone, Debug, PartialEq)]
pub enum SpectrumDesc {
    /// A single number, constant over wavelength (an emitter's float means grey D65).
    Uniform(f64),
    /// Linear sRGB triple.
    Rgb([f64; 3]),
    /// (λ in nm, value) points, ascending in λ; linear in between, zero outside.
    Pointwise {
        wavelengths: Vec<f64>,
        values: Vec<f64>,
    },
    /// Planck's law at this temperature in kelvin, unnormalised radiance.
    Blackbody { temperature: f64 },
    /// A catalogue entry, e.g. `mitsuba-ior:Au.eta` for Mitsuba's conductor presets.
    Named(String),
    /// A texture, where Mitsuba accepts one (reflectances, opacity, checkerboard colours).
    Texture(Box<Texture>),
}
