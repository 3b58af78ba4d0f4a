//! The one plain scene description that every front end (Mitsuba XML, POV) lowers into
//! and every back end (the renderer's `bind`, the emitters of `convert`) reads.
//!
//! It holds *descriptions*: an RGB triple, a list of (λ, value) points, a blackbody
//! temperature, a preset name, a file path. Turning them into runtime spectra is `bind`'s job.
//! Every node that can be wrong at bind time carries the `Span` it came from.

use crate::diag::Span;
use glam::{DMat4, DVec3};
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
    /// Mitsuba's `stokes`: the nested integrator in the polarized mode, writing the Stokes
    /// vector S0..S3 as extra channels.
    Stokes { inner: Box<Integrator> },
}

impl Integrator {
    /// The path tracer's (max_depth, rr_depth, hide_emitters), through any `stokes` wrapper.
    pub fn path(&self) -> (i32, u32, bool) {
        match self {
            Integrator::Path {
                max_depth,
                rr_depth,
                hide_emitters,
            } => (*max_depth, *rr_depth, *hide_emitters),
            Integrator::Stokes { inner } => inner.path(),
        }
    }

    /// True when the scene asks for Stokes output.
    pub fn is_stokes(&self) -> bool {
        matches!(self, Integrator::Stokes { .. })
    }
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
    /// A Wavefront OBJ mesh, read at bind time.
    Obj { path: PathBuf, face_normals: bool },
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
    /// Mitsuba's ideal linear polarizer (transmission axis along U at θ = 0).
    Polarizer {
        /// Degrees about the optical axis.
        theta: f64,
        transmittance: SpectrumDesc,
        /// false: a neutral density filter passing half the light.
        polarizing: bool,
    },
    /// Mitsuba's ideal linear retarder (fast axis along U at θ = 0).
    Retarder {
        /// Degrees about the optical axis.
        theta: f64,
        /// Retardance in degrees (360 = one wavelength); 90 is a quarter-wave plate.
        delta: f64,
        transmittance: SpectrumDesc,
    },
}

impl Bsdf {
    /// True for the elements that make the renderer trace polarization.
    pub fn is_polarizing(&self) -> bool {
        match self {
            Bsdf::Polarizer { polarizing, .. } => *polarizing,
            Bsdf::Retarder { .. } => true,
            Bsdf::TwoSided { front, back } => front.is_polarizing() || back.is_polarizing(),
            _ => false,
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
}
