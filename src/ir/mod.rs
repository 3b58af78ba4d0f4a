//! The one plain scene description that every front end (Mitsuba XML, POV) lowers into
//! and every back end (the renderer's `bind`, the emitters of `convert`) reads.
//!
//! It holds *descriptions*: an RGB triple, a list of (λ, value) points, a blackbody
//! temperature, a preset name, a file path. Turning them into runtime spectra is `bind`'s job.
//! Every node that can be wrong at bind time carries the `Span` it came from.

pub mod csg;
pub mod density;
pub mod fog;
pub mod fov;
pub mod hair;
pub mod implicit;
pub mod medium;
pub mod resolve;
pub mod visit;

pub use csg::{CsgNode, CsgOp, CsgPiece, CsgRegion, Solid, SolidKind};
pub use density::DensityVolume;
pub use fog::{Fog, FogKind, FogTurbulence};
pub use fov::{Fov, FovAxis};
pub use hair::{Hair, HairAbsorption};
pub use implicit::{BlobComponent, Clip, ClipKind, Implicit, ImplicitSurface, JuliaFractal};
pub use medium::{GridVolume, GridWrap, Medium, MediumKind, Phase, ShapeMedia, Volume};

use crate::diag::Span;
/// How the film and bitmaps sample and store images: plain enums the runtime shares.
pub use crate::raster::{
    AovKind, ComponentFormat, FileFormat, Filter, ImageProjection, PixelFormat, TexFilter, TexWrap,
};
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
    /// Mitsuba's `ptracer` (light tracing). Its image has the same expectation as path
    /// tracing's, so spektral renders it with the path tracer and says so; the settings keep
    /// the file's meaning for translation.
    ParticleTracer {
        max_depth: i32,
        rr_depth: u32,
        hide_emitters: bool,
    },
    /// Direct illumination only: emission seen by the camera plus one bounce, estimated with
    /// `emitter_samples` emitter samples and `bsdf_samples` BSDF samples combined by MIS.
    Direct {
        emitter_samples: u32,
        bsdf_samples: u32,
        hide_emitters: bool,
    },
    /// Mitsuba's `stokes`: the nested integrator in the polarized mode, writing the Stokes
    /// vector S0..S3 as extra channels.
    Stokes { inner: Box<Integrator> },
    /// Mitsuba's `moment`: the nested integrator's image, plus its first and second moments
    /// (the filtered mean of each sample's X, Y, Z and of their squares) as extra channels
    /// `{name}.X/Y/Z` and `m2_{name}.X/Y/Z`, `name` being the nested integrator's (`_arg_0`
    /// when it has none, as in Mitsuba).
    Moment {
        inner: Box<Integrator>,
        name: String,
    },
    /// Mitsuba's `volpath` (`spectral_mis` false) and `volpathmis` (true): path tracing
    /// through participating media. Null interfaces are crossed without counting a bounce.
    VolPath {
        max_depth: i32,
        rr_depth: u32,
        hide_emitters: bool,
        spectral_mis: bool,
    },
    /// Mitsuba's `aov`: the film's channels are the first nested integrator's image (black,
    /// alpha 0, without one), then `{name}.R/G/B/A` of each nested integrator (by its name,
    /// `_arg_N` when unnamed), then the `outputs` in the order written.
    Aov {
        outputs: Vec<AovOutput>,
        integrators: Vec<(String, Integrator)>,
    },
    /// Mitsuba's `depth`: the distance along the camera ray to the first surface, 0 where
    /// it meets none, put on the film as a spectrum of that constant value (alpha 1 on a
    /// hit, 0 on a miss), as Mitsuba does.
    Depth,
}

/// One arbitrary output variable of the `aov` integrator: its channel prefix and what it
/// holds at the surface the camera ray sees first (0 where it sees none).
#[derive(Clone, Debug, PartialEq)]
pub struct AovOutput {
    pub name: String,
    pub kind: AovKind,
}

impl Integrator {
    /// The path-tracing settings this integrator amounts to: (max_depth, rr_depth,
    /// hide_emitters), through any `stokes` wrapper. Direct illumination is a path of two
    /// segments without roulette.
    pub fn as_path(&self) -> (i32, u32, bool) {
        match self {
            Integrator::Path {
                max_depth,
                rr_depth,
                hide_emitters,
            }
            | Integrator::ParticleTracer {
                max_depth,
                rr_depth,
                hide_emitters,
            } => (*max_depth, *rr_depth, *hide_emitters),
            Integrator::Direct { hide_emitters, .. } => (2, u32::MAX, *hide_emitters),
            Integrator::Stokes { inner } | Integrator::Moment { inner, .. } => inner.as_path(),
            Integrator::Aov { integrators, .. } => match integrators.first() {
                Some((_, inner)) => inner.as_path(),
                None => (-1, 5, false),
            },
            Integrator::VolPath {
                max_depth,
                rr_depth,
                hide_emitters,
                ..
            } => (*max_depth, *rr_depth, *hide_emitters),
            // One segment: the camera ray (no light is gathered).
            Integrator::Depth => (1, u32::MAX, false),
        }
    }

    /// Mitsuba's plugin name.
    pub fn plugin_name(&self) -> &'static str {
        match self {
            Integrator::Path { .. } => "path",
            Integrator::ParticleTracer { .. } => "ptracer",
            Integrator::Direct { .. } => "direct",
            Integrator::Stokes { .. } => "stokes",
            Integrator::Moment { .. } => "moment",
            Integrator::Aov { .. } => "aov",
            Integrator::VolPath {
                spectral_mis: false,
                ..
            } => "volpath",
            Integrator::VolPath { .. } => "volpathmis",
            Integrator::Depth => "depth",
        }
    }

    /// True when the scene asks for Stokes output.
    pub fn is_stokes(&self) -> bool {
        matches!(self, Integrator::Stokes { .. })
    }

    /// The integrator that traces the film's image: the one inside a wrapper (the first of
    /// `aov`'s; None when `aov` nests none).
    pub fn traced(&self) -> Option<&Integrator> {
        match self {
            Integrator::Stokes { inner } | Integrator::Moment { inner, .. } => Some(inner),
            Integrator::Aov { integrators, .. } => integrators.first().map(|(_, i)| i),
            _ => Some(self),
        }
    }

    /// The images a render keeps beside the film's own, and the channels they add to the
    /// output: Stokes S1..S3, a moment's second moment, an AOV's per output and per nested
    /// integrator beyond the first.
    pub fn extra_images_and_channels(&self) -> (u64, u64) {
        match self {
            Integrator::Stokes { .. } => (3, 12),
            Integrator::Moment { .. } => (1, 6),
            Integrator::Aov {
                outputs,
                integrators,
            } => (
                (outputs.len() + integrators.len().saturating_sub(1)) as u64,
                (4 * integrators.len()
                    + outputs
                        .iter()
                        .map(|o| o.kind.components().len())
                        .sum::<usize>()) as u64,
            ),
            _ => (0, 0),
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Sensor {
    pub kind: SensorKind,
    /// Camera to world. Camera space: +z forward, +y up, +x to the image's left (Mitsuba).
    pub to_world: DMat4,
    pub near_clip: f64,
    pub far_clip: f64,
    pub film: Film,
    pub sampler: Sampler,
    /// The medium the camera sits in (Mitsuba's sensor `medium`), if any.
    pub medium: Option<Box<Medium>>,
    /// Mitsuba's sensor `srf`: a response curve that weights the radiance at each
    /// wavelength before the film's colour matching (1 everywhere without one), and where
    /// it was written.
    pub srf: Option<(SpectrumDesc, Span)>,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub enum SensorKind {
    /// Pinhole camera; `fov_x` is the full horizontal field of view in degrees, already
    /// resolved from Mitsuba's fov/fov_axis/focal_length and the film's aspect ratio.
    /// `principal_point_offset` (Mitsuba's `principal_point_offset_x/y`) moves the point the
    /// optical axis meets the film, in fractions of the full film's width and height: film
    /// position (u, v) ∈ [0, 1]² sees what (u + x, v + y) sees without the offset.
    Perspective {
        fov_x: f64,
        principal_point_offset: [f64; 2],
    },
    /// Parallel projection along +z: the film covers camera-space x ∈ [-1, 1] and
    /// y ∈ [-h/w, h/w] on the near plane (Mitsuba's `orthographic`; `to_world` may scale
    /// the view volume). Rays start on the near plane and run `far_clip − near_clip`.
    Orthographic,
    /// A perspective camera with a thin lens (Mitsuba's `thinlens`): `fov_x` as for
    /// `Perspective`, a disk aperture of `aperture_radius` and the plane in focus at
    /// `focus_distance` along +z (camera units).
    ThinLens {
        fov_x: f64,
        aperture_radius: f64,
        focus_distance: f64,
    },
    /// Mitsuba's `radiancemeter`: the radiance arriving at the camera-space origin along
    /// +z (`to_world` places it; Mitsuba's `origin`/`direction` are read into it), on a 1×1 film.
    RadianceMeter,
    /// Mitsuba's `irradiancemeter`: the irradiance on `shape`'s surface, a point drawn
    /// uniformly by area per sample (the film position picks it) and a cosine-weighted
    /// direction about its normal; `shape` is the shape the meter is a child of (its
    /// geometry only matters here; a scene-level one is also among the scene's shapes).
    IrradianceMeter { shape: Box<Shape> },
    /// Mitsuba's `distant`: the radiance leaving the scene along −z of `to_world` (the
    /// sensor looks along +z), averaged over where its parallel rays aim; on a 1×1 film.
    Distant { target: DistantTarget },
    /// Mitsuba's `batch`: the film split into `sensors.len()` equal columns, the k-th
    /// rendered by the k-th sensor as if its film were one column wide (its own film,
    /// sampler and shutter are superseded by the batch's).
    Batch { sensors: Vec<Sensor> },
    /// POV-Ray's projections beyond the pinhole, which Mitsuba has no sensor for:
    /// `to_world` is the orthonormal camera frame (+z POV's direction, +y up, +x the
    /// image's left), `angle` the horizontal and vertical angles in degrees (the vertical
    /// one only for `spherical`), `lengths` POV's |right|, |up|, |direction|, which some
    /// projections scale by (`render::pov_camera` has the mappings).
    PovProjection {
        projection: PovProjection,
        angle: [f64; 2],
        lengths: [f64; 3],
    },
}

/// Which of POV-Ray's non-perspective cameras.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PovProjection {
    Fisheye,
    UltraWideAngle,
    Omnimax,
    Panoramic,
    /// `cylinder 1` to `4`: the axis along up (1, 3) or right (2, 4); 3 and 4 are
    /// orthographic along the axis.
    Cylinder(u8),
    Spherical,
}

impl PovProjection {
    /// POV-Ray's keyword (with its number for a cylinder).
    pub fn keyword(&self) -> String {
        match self {
            PovProjection::Fisheye => "fisheye".into(),
            PovProjection::UltraWideAngle => "ultra_wide_angle".into(),
            PovProjection::Omnimax => "omnimax".into(),
            PovProjection::Panoramic => "panoramic".into(),
            PovProjection::Cylinder(k) => format!("cylinder {k}"),
            PovProjection::Spherical => "spherical".into(),
        }
    }
}

impl SensorKind {
    /// Mitsuba's plugin name.
    pub fn plugin_name(&self) -> &'static str {
        match self {
            SensorKind::Perspective { .. } => "perspective",
            SensorKind::Orthographic => "orthographic",
            SensorKind::ThinLens { .. } => "thinlens",
            SensorKind::RadianceMeter => "radiancemeter",
            SensorKind::IrradianceMeter { .. } => "irradiancemeter",
            SensorKind::Distant { .. } => "distant",
            SensorKind::Batch { .. } => "batch",
            SensorKind::PovProjection { .. } => "pov_projection",
        }
    }
}

/// Where a `distant` sensor's rays aim.
#[derive(Clone, Debug, PartialEq)]
pub enum DistantTarget {
    /// Uniformly over the cross-section of the scene's bounding sphere.
    BoundingSphere,
    /// Every ray through this point (world space).
    Point(DVec3),
    /// Points drawn uniformly by area on this shape (not part of the scene).
    Shape(Box<Shape>),
}

#[derive(Clone, Debug, PartialEq)]
pub struct Film {
    /// The full film, which the camera's field of view spans.
    pub width: u32,
    pub height: u32,
    /// The part of the film that is rendered and written (Mitsuba's crop window); `None`
    /// is the whole film.
    pub crop: Option<CropWindow>,
    /// Mitsuba's `sample_border`: also trace samples in the ring of pixels just outside the
    /// crop window whose filter reaches into it, so edge pixels get their full support.
    pub sample_border: bool,
    pub pixel_format: PixelFormat,
    pub component_format: ComponentFormat,
    /// The file the film is written to when no output is named.
    pub file_format: FileFormat,
    pub filter: Filter,
    /// Mitsuba's `specfilm`: the film's channels are these bands instead of the pixel
    /// format's, each pixel the filtered ∫ L(λ)·S(λ) dλ of its samples for the band's
    /// sensitivity S (a curve of (λ, value) points, nonzero within 360–830 nm). Empty for
    /// `hdrfilm`.
    pub bands: Vec<SpectralBand>,
}

/// One channel of a `specfilm`: its name (the property's) and sensitivity curve.
#[derive(Clone, Debug, PartialEq)]
pub struct SpectralBand {
    pub name: String,
    pub sensitivity: SpectrumDesc,
    pub span: Span,
}

/// A rectangle of the film in pixels: `x`, `y` its top-left corner.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CropWindow {
    pub x: u32,
    pub y: u32,
    pub width: u32,
    pub height: u32,
}

impl Film {
    /// The rendered window: the crop, or the whole film.
    pub fn window(&self) -> CropWindow {
        self.crop.unwrap_or(CropWindow {
            x: 0,
            y: 0,
            width: self.width,
            height: self.height,
        })
    }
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
    /// Mitsuba's `stratified`: sample_count rounded up to a square.
    Stratified {
        jitter: bool,
    },
    /// Mitsuba's `multijitter` (correlated multi-jittered): ⌊√n⌋ rows, as many columns as
    /// needed.
    MultiJitter {
        jitter: bool,
    },
    /// Mitsuba's `orthogonal` (orthogonal array of strength 2): the square of a prime.
    Orthogonal {
        jitter: bool,
    },
    /// Mitsuba's `ldsampler` ((0,2)-sequence): a power of four, at least 4.
    LowDiscrepancy,
    /// spektral's own Owen-scrambled Sobol sampler (any count; `--sampler sobol`).
    Sobol,
}

impl SamplerKind {
    /// Every kind by name (the Mitsuba plugin names, then `sobol`), with jitter on.
    pub const NAMED: [(&'static str, SamplerKind); 6] = [
        ("independent", SamplerKind::Independent),
        ("stratified", SamplerKind::Stratified { jitter: true }),
        ("multijitter", SamplerKind::MultiJitter { jitter: true }),
        ("orthogonal", SamplerKind::Orthogonal { jitter: true }),
        ("ldsampler", SamplerKind::LowDiscrepancy),
        ("sobol", SamplerKind::Sobol),
    ];

    pub fn name(self) -> &'static str {
        match self {
            SamplerKind::Independent => "independent",
            SamplerKind::Stratified { .. } => "stratified",
            SamplerKind::MultiJitter { .. } => "multijitter",
            SamplerKind::Orthogonal { .. } => "orthogonal",
            SamplerKind::LowDiscrepancy => "ldsampler",
            SamplerKind::Sobol => "sobol",
        }
    }

    /// The sample count Mitsuba 3.9.1 uses for a requested `n` (checked against it):
    /// stratified rounds up to a square, multijitter to ⌊√n⌋ rows of ⌈n/rows⌉, orthogonal
    /// to the square of the smallest prime p with p² ≥ n, ldsampler to a power of four ≥ 4.
    pub fn round_sample_count(self, n: u32) -> u64 {
        let n = n.max(1) as u64;
        let floor_sqrt = |n: u64| {
            let mut r = (n as f64).sqrt() as u64;
            while (r + 1) * (r + 1) <= n {
                r += 1;
            }
            while r * r > n {
                r -= 1;
            }
            r
        };
        match self {
            SamplerKind::Independent | SamplerKind::Sobol => n,
            SamplerKind::Stratified { .. } => {
                let r = floor_sqrt(n);
                let r = if r * r == n { r } else { r + 1 };
                r * r
            }
            SamplerKind::MultiJitter { .. } => {
                let rows = floor_sqrt(n).max(1);
                n.div_ceil(rows) * rows
            }
            SamplerKind::Orthogonal { .. } => {
                let is_prime = |x: u64| (2..).take_while(|i| i * i <= x).all(|i| x % i != 0);
                let mut p = 2u64;
                while p * p < n || !is_prime(p) {
                    p += 1;
                }
                p * p
            }
            SamplerKind::LowDiscrepancy => {
                let mut r = 2u64;
                while r * r < n {
                    r = (r + 1).next_power_of_two();
                }
                r * r
            }
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Shape {
    pub kind: ShapeKind,
    pub to_world: DMat4,
    pub flip_normals: bool,
    /// `None` means Mitsuba's default: diffuse 0.5, or black if the shape emits.
    pub bsdf: Option<Bsdf>,
    pub emitter: Option<Emitter>,
    /// The media inside and outside its surface (Mitsuba's `interior`/`exterior`).
    pub media: ShapeMedia,
    /// POV-Ray's `no_shadow`: shadow rays toward point, spot and directional lights pass
    /// through it; every other ray sees it (camera, reflection, refraction, and the rays
    /// that find glowing surfaces and the sky, as POV-Ray's radiosity rays see it).
    /// Mitsuba has no counterpart: always false from Mitsuba's XML.
    pub no_shadow: bool,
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
        /// Placed by a mirroring `instance` (its to_world is in `Shape::to_world`): Mitsuba
        /// builds the mesh in the group, so normals from the winding (computed on load, face
        /// normals) keep the side they had there; the mirror turns them here (bind).
        mirrored_by_instance: bool,
    },
    /// A Stanford PLY mesh, read at bind time (texture coordinates as stored unless
    /// `flip_tex_coords`, which Mitsuba's `ply` defaults to false; extra vertex/face
    /// properties as mesh attributes).
    Ply {
        path: PathBuf,
        face_normals: bool,
        flip_tex_coords: bool,
        /// As for `Obj`.
        mirrored_by_instance: bool,
    },
    /// Mesh number `shape_index` of a Mitsuba `.serialized` file, read at bind time.
    Serialized {
        path: PathBuf,
        shape_index: u32,
        face_normals: bool,
        /// As for `Obj`.
        mirrored_by_instance: bool,
    },
    /// Mitsuba's `sdfgrid`: the zero level set of a signed distance grid over [0, 1]³,
    /// read from a `.vol` file at bind time (src/geometry/sdfgrid.rs); `smooth` selects
    /// the smooth shading normals (Mitsuba's default), else the analytic gradient.
    SdfGrid { path: PathBuf, smooth: bool },
    /// Mitsuba's `linearcurve` (`bspline: false`) or `bsplinecurve`: tubes along the curves
    /// of a text file of control points, read at bind time (src/geometry/curve.rs).
    /// `points_to_world` is the shape's own to_world, which moves the control points only
    /// (Mitsuba leaves the radii as written); `Shape::to_world` is the identity unless an
    /// instance placed the shape, and then scales the tubes as a whole.
    Curve {
        path: PathBuf,
        bspline: bool,
        points_to_world: DMat4,
    },
    /// Mitsuba's `cylinder`: the open tube x² + y² = 1, 0 ≤ z ≤ 1, no caps, normals
    /// outward (p0, p1 and radius are folded into `to_world`).
    Cylinder,
    /// Mitsuba's `ellipsoids`: a PLY table of centres, log scales and quaternions, read
    /// at bind time (src/geometry/ellipsoids.rs), each drawn at `extent` times its scales
    /// (times `scale_factor`), met from outside only. `points_to_world` is the shape's own
    /// to_world, which Mitsuba applies to the data (`Shape::to_world` as for curves).
    Ellipsoids {
        path: PathBuf,
        scale_factor: f64,
        extent: f64,
        points_to_world: DMat4,
    },
    /// A triangle mesh given inline (POV-Ray's triangle, mesh, mesh2; tessellated
    /// primitives), in local space. `normals` is empty or one per position.
    Mesh(InlineMesh),
    /// An implicit surface in local space, clipped (POV-Ray's quadric, cubic, quartic, poly,
    /// superellipsoid; `ir/implicit.rs`).
    Implicit(Implicit),
    /// A surface kept where it bounds a CSG region (POV-Ray's difference, intersection,
    /// merge, inverse, clipped_by; `ir/csg.rs`).
    Csg(CsgPiece),
    /// POV-Ray's height field: an image's heights as a triangle mesh, read at bind time.
    HeightField(HeightField),
}

/// POV-Ray's `height_field` of an image file in local space: the image spans x ∈ [0, 1]
/// (its columns, left to right) and POV-Ray's z ∈ [0, 1] (its rows, the bottom row at
/// z = 0, the top at z = 1), which in the IR's right-handed space is z ∈ [−1, 0]; a pixel's
/// first channel (grey, or red), as a fraction of its full scale, is the height y ∈ [0, 1).
#[derive(Clone, Debug, PartialEq)]
pub struct HeightField {
    pub source: HeightSource,
    /// Vertex normals from the heights' slopes (POV-Ray's `smooth`), else flat triangles.
    pub smooth: bool,
    /// Triangles all of whose corners lie below it are left out.
    pub water_level: f64,
}

/// Where a height field's heights come from.
#[derive(Clone, Debug, PartialEq)]
pub enum HeightSource {
    Image(PathBuf),
    /// POV-Ray's `height_field { function W, H { … } }`: a grid of `width` × `height`
    /// points, point (i, j) at x = i/(W−1) and POV's z = j/(H−1), its height the function's
    /// value at (x, 1 − z, 0) wrapped into [0, 1) (as POV-Ray stores it).
    Function {
        function: std::sync::Arc<crate::pattern::function::Function>,
        width: usize,
        height: usize,
    },
}

impl ShapeKind {
    /// Whether this is a mesh file placed by a mirroring instance (see `Obj`).
    pub fn mirrored_by_instance(&self) -> bool {
        matches!(
            self,
            ShapeKind::Obj {
                mirrored_by_instance: true,
                ..
            } | ShapeKind::Ply {
                mirrored_by_instance: true,
                ..
            } | ShapeKind::Serialized {
                mirrored_by_instance: true,
                ..
            }
        )
    }

    /// Mitsuba's plugin name (an inline mesh is written as `obj`).
    pub fn plugin_name(&self) -> &'static str {
        match self {
            ShapeKind::Sphere => "sphere",
            ShapeKind::Rectangle => "rectangle",
            ShapeKind::Cube => "cube",
            ShapeKind::Disk => "disk",
            ShapeKind::Obj { .. } | ShapeKind::Mesh(_) => "obj",
            ShapeKind::Ply { .. } => "ply",
            ShapeKind::Serialized { .. } => "serialized",
            ShapeKind::Cylinder => "cylinder",
            ShapeKind::Ellipsoids { .. } => "ellipsoids",
            ShapeKind::SdfGrid { .. } => "sdfgrid",
            ShapeKind::Curve { bspline: false, .. } => "linearcurve",
            ShapeKind::Curve { bspline: true, .. } => "bsplinecurve",
            // POV-Ray's implicit surfaces have no Mitsuba plugin (the writer refuses them).
            ShapeKind::Implicit(_) => "implicit surface",
            // Mitsuba has no CSG: the writer keeps the triangles of the cut surface.
            ShapeKind::Csg(_) => "obj",
            // POV-Ray's height field has no Mitsuba plugin (the writer refuses it).
            ShapeKind::HeightField(_) => "height field",
        }
    }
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
        ior: ConductorIor,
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
    /// POV-Ray's `normal { }`: `nested` with its shading normal tilted by a 3-D pattern
    /// (`pattern::normal`) read at the world point through `to_pattern` (right-handed world
    /// → POV's pattern space, as a pattern texture's).
    PatternNormal {
        normal: Box<crate::pattern::normal::Normal>,
        to_pattern: DMat4,
        span: Span,
        nested: Box<Bsdf>,
    },
    RoughConductor {
        microfacet: MicrofacetDesc,
        ior: ConductorIor,
        specular_reflectance: SpectrumDesc,
    },
    RoughDielectric {
        microfacet: MicrofacetDesc,
        int_ior: Ior,
        ext_ior: Ior,
        specular_reflectance: SpectrumDesc,
        specular_transmittance: SpectrumDesc,
    },
    ThinDielectric {
        int_ior: Ior,
        ext_ior: Ior,
        specular_reflectance: SpectrumDesc,
        specular_transmittance: SpectrumDesc,
    },
    /// Mitsuba's `plastic`: a diffuse base under a smooth dielectric coating; the IORs are
    /// numbers.
    Plastic {
        int_ior: f64,
        ext_ior: f64,
        diffuse_reflectance: SpectrumDesc,
        specular_reflectance: SpectrumDesc,
        nonlinear: bool,
    },
    /// Mitsuba's `roughplastic`: `plastic` with an isotropic microfacet coating. `alpha` is
    /// a number: Mitsuba's roughplastic takes no texture there (it tabulates the coating's
    /// transmittance for one roughness).
    RoughPlastic {
        distribution: MicrofacetKind,
        alpha: f64,
        sample_visible: bool,
        int_ior: f64,
        ext_ior: f64,
        diffuse_reflectance: SpectrumDesc,
        specular_reflectance: SpectrumDesc,
        nonlinear: bool,
    },
    /// Mitsuba's `pplastic`: a rough dielectric reflection plus a Lambertian term reached and
    /// left through two smooth refractions (render/bsdf/pplastic.rs).
    PolarizedPlastic {
        microfacet: MicrofacetDesc,
        int_ior: f64,
        ext_ior: f64,
        diffuse_reflectance: SpectrumDesc,
        specular_reflectance: SpectrumDesc,
    },
    /// (1 − weight)·first + weight·second.
    Blend {
        weight: SpectrumDesc,
        first: Box<Bsdf>,
        second: Box<Bsdf>,
    },
    /// Mitsuba's ideal linear polarizer (transmission axis along U at θ = 0).
    Polarizer {
        /// Degrees about the optical axis.
        theta: f64,
        transmittance: SpectrumDesc,
        /// false: a neutral density filter passing half the light.
        polarizing: bool,
    },
    /// Mitsuba's ideal circular polarizer (right-handed unless `left_handed`).
    Circular {
        transmittance: SpectrumDesc,
        left_handed: bool,
    },
    /// Mitsuba's ideal linear retarder (fast axis along U at θ = 0).
    Retarder {
        /// Degrees about the optical axis.
        theta: f64,
        /// Retardance in degrees (360 = one wavelength); 90 is a quarter-wave plate.
        delta: f64,
        transmittance: SpectrumDesc,
    },
    /// spektral's `fluorescent` (Mitsuba has none): a diffuse surface that re-radiates
    /// light at other wavelengths (a Donaldson matrix).
    Fluorescent(Box<Fluorescence>),

    /// Mitsuba's `principled` (the Disney BSDF).
    Principled(Box<Principled>),
    /// Mitsuba's `principledthin` (the Disney BSDF for thin sheets).
    PrincipledThin(Box<PrincipledThin>),
    /// Mitsuba's `hair` (Chiang et al. 2016's fibre model).
    Hair(Box<Hair>),
    /// Mitsuba's `null`: no surface at all, light passes straight through (an index-matched
    /// boundary of a medium).
    Null,
}

/// A conductor's complex index of refraction (η, k).
#[derive(Clone, Debug, PartialEq)]
pub enum ConductorIor {
    /// One of Mitsuba's conductor presets by its name (already checked against
    /// `spectral::metals::mitsuba_preset_names`), e.g. "Au": both curves come from it.
    Preset(String),
    /// η and k given as spectra (Mitsuba's `material="none"` is η 0, k 1).
    Explicit { eta: SpectrumDesc, k: SpectrumDesc },
}

/// How `principled` was given its index of refraction (exactly one of the two; Mitsuba
/// rejects both).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PrincipledIor {
    /// Burley's `specular` (default 0.5): η = 2 / (1 − √(0.08·specular)) − 1.
    Specular(f64),
    /// Interior / exterior index.
    Eta(f64),
}

/// The parameters of Mitsuba's `principled`, as written. Every float parameter is a
/// `Uniform` or a `Texture` (read with `eval_1`); `base_color` is a reflectance. A float
/// parameter that is the number 0 switches its lobe off (Mitsuba's `get_flag`).
#[derive(Clone, Debug, PartialEq)]
pub struct Principled {
    pub base_color: SpectrumDesc,
    pub roughness: SpectrumDesc,
    pub anisotropic: SpectrumDesc,
    pub metallic: SpectrumDesc,
    pub spec_trans: SpectrumDesc,
    pub ior: PrincipledIor,
    pub spec_tint: SpectrumDesc,
    pub sheen: SpectrumDesc,
    pub sheen_tint: SpectrumDesc,
    pub flatness: SpectrumDesc,
    pub clearcoat: SpectrumDesc,
    pub clearcoat_gloss: SpectrumDesc,
    pub main_specular_sampling_rate: f64,
    pub clearcoat_sampling_rate: f64,
    pub diffuse_reflectance_sampling_rate: f64,
}

/// The parameters of Mitsuba's `principledthin`, as written (see [`Principled`]).
#[derive(Clone, Debug, PartialEq)]
pub struct PrincipledThin {
    pub base_color: SpectrumDesc,
    pub roughness: SpectrumDesc,
    pub anisotropic: SpectrumDesc,
    pub spec_trans: SpectrumDesc,
    /// The sheet's relative index (float or texture, default 1.5).
    pub eta: SpectrumDesc,
    pub spec_tint: SpectrumDesc,
    pub sheen: SpectrumDesc,
    pub sheen_tint: SpectrumDesc,
    pub flatness: SpectrumDesc,
    /// 0–2: twice the transmitted share of the diffuse light.
    pub diff_trans: SpectrumDesc,
    pub specular_reflectance_sampling_rate: f64,
    pub specular_transmittance_sampling_rate: f64,
    pub diffuse_reflectance_sampling_rate: f64,
    pub diffuse_transmittance_sampling_rate: f64,
}

impl SpectrumDesc {
    /// Whether a Disney-model parameter switches its lobe on: anything but an absent value
    /// or the number 0 (Mitsuba's `get_flag`; a texture counts even if it is 0 everywhere).
    pub fn lobe_on(&self) -> bool {
        !matches!(self, SpectrumDesc::Uniform(v) if *v == 0.0)
    }
}

impl Fluorescence {
    /// A short description, e.g. for `spektral info` and emitter comments.
    pub fn describe(&self) -> String {
        match self {
            Fluorescence::File {
                filename,
                n_emission,
                n_excitation,
                ..
            } => format!(
                "BFC matrix {filename} ({n_emission} emission × {n_excitation} excitation wavelengths)"
            ),
            Fluorescence::Parametric { params: p, .. } => format!(
                "parametric: excitation {}±{} nm, emission {}±{} nm, quantum yield {}",
                p.excitation, p.excitation_width, p.emission, p.emission_width, p.quantum_yield
            ),
        }
    }
}

/// Where a `fluorescent` BSDF's re-radiation matrix comes from.
#[derive(Clone, Debug, PartialEq)]
pub enum Fluorescence {
    /// A BFC-450 file (`filename` as the scene wrote it, `path` where it was found). The
    /// reader checked that it parses, so its errors are located when the scene loads; bind
    /// parses it into the runtime matrix (`spectral::bfc`), and so do the writers that need
    /// its diagonal.
    File {
        filename: String,
        path: PathBuf,
        /// The matrix's size, for descriptions.
        n_emission: usize,
        n_excitation: usize,
    },
    /// The parametric model (bands, quantum yield) plus a diffuse reflectance.
    Parametric {
        params: crate::spectral::bfc::Parametric,
        reflectance: SpectrumDesc,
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
    /// Mitsuba's `mesh_attribute`: a `vertex_*` (interpolated) or `face_*` attribute of the
    /// mesh the BSDF sits on, times `scale`.
    MeshAttribute {
        name: String,
        scale: f64,
        span: Span,
    },
    /// Mitsuba's `volume`: a volume (`constvolume`, `gridvolume`, or a bare value) read at
    /// the surface point's world position (a 3D texture on a 2D surface).
    Volume { volume: Box<Volume>, span: Span },
    /// A procedural 3-D pattern (POV-Ray's pigment patterns): the pattern, evaluated at the
    /// world point mapped by `to_pattern`, picks and blends the entries of `map` (values
    /// ascending, clamped below the first and above the last; a discrete pattern's entries
    /// sit at 0, 1, 2). Entries are colours or patterns of their own. `average` is the map's
    /// mean colour over the values 0–1, for writers that have no procedural textures.
    Pattern {
        pattern: crate::pattern::Pattern,
        to_pattern: DMat4,
        map: Vec<(f64, SpectrumDesc)>,
        average: [f64; 3],
        span: Span,
    },
    /// POV-Ray's `image_map`: `image` (a `Bitmap`, read as its uv) projected onto the world
    /// point mapped by `to_pattern` (see [`ImageProjection`]).
    ImageMap {
        image: Box<Texture>,
        projection: ImageProjection,
        to_pattern: DMat4,
        /// The texels times this (a POV finish's diffuse).
        scale: f64,
        span: Span,
    },
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RawValue {
    Float(f64),
    Rgb([f64; 3]),
}

impl Texture {
    pub fn span(&self) -> &Span {
        match self {
            Texture::Bitmap { span, .. }
            | Texture::Checkerboard { span, .. }
            | Texture::RawConstant { span, .. }
            | Texture::MeshAttribute { span, .. }
            | Texture::Volume { span, .. }
            | Texture::Pattern { span, .. }
            | Texture::ImageMap { span, .. } => span,
        }
    }

    /// Mitsuba's plugin name.
    pub fn plugin(&self) -> &'static str {
        match self {
            Texture::Bitmap { .. } => "bitmap",
            Texture::Checkerboard { .. } => "checkerboard",
            Texture::RawConstant { .. } => "rawconstant",
            Texture::MeshAttribute { .. } => "mesh_attribute",
            Texture::Volume { .. } => "volume",
            Texture::Pattern { .. } => "pattern",
            Texture::ImageMap { .. } => "image_map",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MicrofacetKind {
    Beckmann,
    Ggx,
}

/// A microfacet distribution as Mitsuba's rough plugins take it.
#[derive(Clone, Debug, PartialEq)]
pub struct MicrofacetDesc {
    pub distribution: MicrofacetKind,
    /// `alpha` (isotropic) or (`alpha_u`, `alpha_v`); floats or textures.
    pub alpha: Roughness,
    pub sample_visible: bool,
}

#[derive(Clone, Debug, PartialEq)]
pub enum Roughness {
    Isotropic(SpectrumDesc),
    Anisotropic { u: SpectrumDesc, v: SpectrumDesc },
}

impl Bsdf {
    /// Mitsuba's plugin name for this BSDF (`fluorescent` for spektral's own).
    pub fn plugin_name(&self) -> &'static str {
        match self {
            Bsdf::Diffuse { .. } => "diffuse",
            Bsdf::Dielectric { .. } => "dielectric",
            Bsdf::Conductor { .. } => "conductor",
            Bsdf::TwoSided { .. } => "twosided",
            Bsdf::Mask { .. } => "mask",
            Bsdf::BumpMap { .. } => "bumpmap",
            Bsdf::NormalMap { .. } => "normalmap",
            Bsdf::PatternNormal { .. } => "pattern_normal",
            Bsdf::RoughConductor { .. } => "roughconductor",
            Bsdf::RoughDielectric { .. } => "roughdielectric",
            Bsdf::ThinDielectric { .. } => "thindielectric",
            Bsdf::Plastic { .. } => "plastic",
            Bsdf::RoughPlastic { .. } => "roughplastic",
            Bsdf::PolarizedPlastic { .. } => "pplastic",
            Bsdf::Blend { .. } => "blendbsdf",
            Bsdf::Polarizer { .. } => "polarizer",
            Bsdf::Retarder { .. } => "retarder",
            Bsdf::Circular { .. } => "circular",
            Bsdf::Fluorescent(_) => "fluorescent",
            Bsdf::Principled(_) => "principled",
            Bsdf::PrincipledThin(_) => "principledthin",
            Bsdf::Hair(_) => "hair",
            Bsdf::Null => "null",
        }
    }

    /// True for the elements that make the renderer trace polarization.
    pub fn is_polarizing(&self) -> bool {
        match self {
            Bsdf::Polarizer { polarizing, .. } => *polarizing,
            Bsdf::Retarder { .. } | Bsdf::Circular { .. } => true,
            Bsdf::TwoSided { front, back } => front.is_polarizing() || back.is_polarizing(),
            Bsdf::Blend { first, second, .. } => first.is_polarizing() || second.is_polarizing(),
            Bsdf::Mask { nested, .. }
            | Bsdf::BumpMap { nested, .. }
            | Bsdf::NormalMap { nested, .. }
            | Bsdf::PatternNormal { nested, .. } => nested.is_polarizing(),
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
    /// POV-Ray's `interior { ior I dispersion D }`: n(λ) = I·D^(t(λ) − ½) with t linear in λ
    /// from 0 at red (Fraunhofer B) to 1 at violet (G), so n_violet / n_red = D
    /// (`spectral::glass::pov_dispersion_n`).
    PovDispersion {
        ior: f64,
        dispersion: f64,
    },
}

#[derive(Clone, Debug, PartialEq)]
pub enum Emitter {
    /// Attached to a shape; emits on the side its normal faces. `radiance` may be a bitmap
    /// texture read at the surface's uv (its upsampled texels as they are, no D65, as
    /// Mitsuba 3.9.1 does). `directional` is Mitsuba's `directionalarea`: it emits only
    /// along the normal, which no path traced from the camera can meet (its `eval` and
    /// direction sampling are zero in Mitsuba): only Mitsuba's particle tracer sees its light.
    Area {
        radiance: SpectrumDesc,
        directional: bool,
        span: Span,
    },
    Point {
        position: DVec3,
        intensity: SpectrumDesc,
        span: Span,
    },
    /// Uniform radiance from every direction at infinity.
    Constant { radiance: SpectrumDesc, span: Span },
    /// Mitsuba's `spot`: a point at `to_world`'s origin shining along its +z; full
    /// `intensity` within `beam_width` of the axis, falling linearly in angle to zero at
    /// `cutoff_angle` (both in degrees, 0 < beam_width ≤ cutoff_angle).
    Spot {
        to_world: DMat4,
        intensity: SpectrumDesc,
        cutoff_angle: f64,
        beam_width: f64,
        /// An image projected along the cone (`texture`, a bitmap): uv spans
        /// ±tan(cutoff_angle) of the local x/z and y/z.
        texture: Option<Box<Texture>>,
        span: Span,
    },
    /// Mitsuba's `directional`: light from infinity travelling along `direction` (unit,
    /// world space), `irradiance` on a surface facing it.
    Directional {
        direction: DVec3,
        irradiance: SpectrumDesc,
        span: Span,
    },
    /// Mitsuba's `projector`: a pinhole at `to_world`'s origin projecting along its +z an
    /// image over a field of view `fov` (as written; its horizontal angle, and the height,
    /// follow from the image's aspect ratio, which bind learns when it loads the image): a
    /// uniform `irradiance` (a reflectance-like spectrum, times D65·`scale`, a 1×1 image),
    /// or a bitmap texture (its upsampled texels times `scale`, no D65, as Mitsuba 3.9.1
    /// does).
    Projector {
        to_world: DMat4,
        irradiance: SpectrumDesc,
        scale: f64,
        fov: Fov,
        span: Span,
    },
    /// Mitsuba's `envmap`: radiance from infinity read from a latitude–longitude image
    /// (RGB, linear), times `scale`; `to_world` turns the map (only its 3×3 part counts).
    Envmap {
        filename: PathBuf,
        scale: f64,
        to_world: DMat4,
        span: Span,
    },
    /// POV-Ray's `sky_sphere`: radiance from infinity that camera rays and specular
    /// (delta) bounces see, lighting nothing (POV-Ray without radiosity). `radiance` is an
    /// RGB emission, or a pattern texture read at the unit direction through its
    /// `to_pattern` (its colours lit by D65).
    Background { radiance: SpectrumDesc, span: Span },
    /// POV-Ray's `fog` (`ir::fog`): a blend toward its colour along camera and specular
    /// rays, lighting nothing. Several are applied together, in the order written.
    PovFog { fog: Fog, span: Span },
}

impl Emitter {
    /// Where the emitter was written.
    pub fn span(&self) -> &Span {
        match self {
            Emitter::Area { span, .. }
            | Emitter::Point { span, .. }
            | Emitter::Constant { span, .. }
            | Emitter::Spot { span, .. }
            | Emitter::Directional { span, .. }
            | Emitter::Projector { span, .. }
            | Emitter::Envmap { span, .. }
            | Emitter::Background { span, .. }
            | Emitter::PovFog { span, .. } => span,
        }
    }

    /// An environment emitter (Mitsuba allows one per scene): constant or envmap.
    pub fn is_environment(&self) -> bool {
        matches!(self, Emitter::Constant { .. } | Emitter::Envmap { .. })
    }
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
    /// A catalogue entry by name (`spectral::named`), e.g. a measured reflectance or an
    /// illuminant.
    Named(String),
    /// A texture, where Mitsuba accepts one (reflectances, opacity, checkerboard colours).
    Texture(Box<Texture>),
}
