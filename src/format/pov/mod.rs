//! POV-Ray SDL both ways: a documented subset of POV-Ray 3.7 (`grammar/pov.ebnf`) is read
//! into an `ir::Scene`, and an `ir::Scene` is written back as POV-Ray 3.7 SDL.
//!
//! # Layout
//!
//! Reading has two stages. `grammar` is POV-Ray's language as POV-Ray runs it: `lex` turns
//! each file into tokens once, and a recursive-descent parser (one function per rule of the
//! EBNF) reads a token stream in which directives (`#declare`, `#local`, `#if`, `#while`,
//! `#for`, `#switch`, `#macro` calls, `#include` found through `source`'s library paths, ...)
//! act where they stand, evaluating expressions as it reads. It emits a flat `ast` whose
//! expressions are values and whose declared objects and textures are `Declare` items under
//! unique names. `eval` runs those items in order, and the modules by meaning lower them:
//!
//! - `pigment`: pigments (colours, catalogue reflectances, patterns with their maps) both
//!   ways; `material`: finish, texture, interior, material → one IR BSDF and emitter;
//!   `fluorescent`: spektral's fluorescent finish;
//! - `camera`: the camera block → the IR sensor;
//! - `light`: `light_source` → point, spot and directional emitters;
//! - `object`: primitives, meshes, unions and their modifiers → POV-space objects, and
//!   their IR shapes (tessellated by `geometry::tessellate`); `implicit`: quadric, cubic,
//!   quartic, poly, superellipsoid and their clips → `ir::Implicit`; `blob`: blobs →
//!   `ir::Implicit`; `prism`: prisms as meshes (swept by `text`'s extrusion); `lathe`:
//!   lathe and sor as meshes of revolution; `bicubic`: bicubic_patch as a mesh;
//!   `polygon`: polygons as flat meshes (even–odd, exact); `julia`: julia_fractal →
//!   `ir::Implicit`; `interior_texture`: the back side's texture;
//! - `flatten`: transforms, and the object tree → the IR's shapes and emitters; `csg`:
//!   difference, intersection, merge, inverse and clipped_by → CSG regions and their pieces;
//! - `convention`: the POV ↔ physical conventions below that reader and writer share;
//! - `probe`: `min_extent`/`max_extent` and `trace` while the language runs, from the
//!   declared object lowered as the scene will be (`trace`: the renderer's geometry, handed
//!   in as a `trace::ShapeTracer`).
//!
//! Writing (`write`, entry point [`to_pov`]) inverts the reader: `write` holds the scene,
//! shapes and meshes, and `camera`, `light`, `material` and `fluorescent` write their own
//! parts beside the code that reads them. Every error is a `Diagnostic` with file:line:col.
//!
//! # Conventions (how POV-Ray's meaning is kept)
//!
//! - **Handedness.** POV-Ray is left-handed (+x right, +y up, +z into the screen); the IR is
//!   right-handed. Everything is first computed in POV coordinates with POV's own formulas,
//!   then mapped by F = diag(1, 1, −1): points and vectors get their z negated, and an
//!   object transform M becomes F·M·F (a rotation `rotate <a,b,c>` thus turns into one with
//!   the x and y angles negated and z kept). Shapes are placed in right-handed space from
//!   their flipped parameters, so determinants stay positive and normals keep their sense.
//!   The rendered image is the same as POV-Ray's, not its mirror.
//! - **Transforms** apply in the order written; `rotate <a,b,c>` is about x, then y, then z
//!   (degrees); `matrix <a..l>` is row form, x' = a·x + d·y + g·z + j.
//! - **Camera**: POV's defaults (location 0, direction z, right 1.33·x, up y, sky y); `angle`
//!   sets |direction| = ½|right| / tan(angle/2); `look_at` rebuilds direction, right =
//!   normalize(sky × direction)·|right| and up = normalize(direction × right)·|up|; camera
//!   transforms apply afterwards. The IR sensor gets columns (left, up, dir, origin) with
//!   left = −right (Mitsuba's +x is the image's left) and `fov_x` = 2·atan(½|right| /
//!   |direction|). The film is 320 × 240 unless `-D width=W -D height=H` are given; when
//!   |up|/|right| differs from H/W POV-Ray would stretch the image, spektral keeps square
//!   pixels and says so in a warning.
//! - **Lights.** A point `light_source` has no distance falloff in POV-Ray; a physical point
//!   light falls off as 1/r². spektral picks intensity I = π·c·d² for colour c, where d is
//!   the distance from the light to the camera's `look_at` point (the camera location when
//!   there is no look_at). A diffuse surface at distance d then has POV-Ray's brightness
//!   (POV: pigment·diffuse·c·cosθ; physical: (ρ/π)·I·cosθ/d² with ρ = pigment·diffuse);
//!   nearer surfaces come out brighter, farther ones dimmer. With `fade_distance` fd and
//!   `fade_power` p, POV's factor 2/(1 + (d/fd)^p) at the same d multiplies I. A
//!   `spotlight` becomes a `spot` of the same I aimed at point_at, cutoff_angle = falloff
//!   and beam_width = 2·θ½ − cutoff with θ½ the angle where POV's profile (cos^tightness θ
//!   times a smoothstep in cos θ from falloff to radius) halves ([`convention::spot_cone`]); a
//!   `parallel` light becomes a `directional` along point_at − location with irradiance π·c.
//! - **Materials.** Every BSDF but a dielectric (which already refracts from both sides) is
//!   wrapped in `TwoSided` (POV surfaces are two-sided).
//!   pigment colour c (filter f, transmit t), finish diffuse k (default 0.6):
//!   1. f + t > 0.5 → `Dielectric` with int_ior = interior ior (default 1.0, POV's),
//!      ext_ior 1, specular_transmittance c·f/(f+t) + t/(f+t) (filter tints, transmit
//!      doesn't), specular_reflectance 1;
//!   2. else a `reflection` r whose largest channel is at least that of c·k → a mirror
//!      `Conductor` (η 0, k 1) with specular_reflectance r (times c with `metallic`);
//!   3. else `Diffuse` with reflectance c·k, clamped to ≤ 1 (a warning says so).
//!
//!   The parts that the IR cannot hold (a weaker reflection beside a diffuse layer, phong
//!   and specular highlights, roughness, brilliance, POV's ambient term 0.1, dispersion)
//!   are dropped with a warning.
//! - **Emission.** `finish { emission e }` or an explicitly written `ambient a` (times
//!   global `ambient_light`) > 0 makes the object an area emitter with radiance c·e (c·a).
//!   POV's default ambient 0.1 is *not* turned into light. Area emitters in the IR are
//!   one-sided; for open surfaces (disc, plane, triangles, meshes, open cylinders) the faces
//!   are turned toward the camera location so that they are seen lit as in POV-Ray.
//! - **Objects without a texture** are black (POV-Ray's default pigment), with a warning.
//! - **Shapes**: sphere → `Sphere`; box → `Cube` scaled and moved; disc → `Disk` (a disc
//!   with a hole → an annulus mesh); plane → a `Mesh` disc of radius 1e4 in rings of
//!   triangles that grow by 1.25 per ring from 1% of the camera–target distance, centred
//!   where the look_at point projects onto the plane (an approximation of an infinite plane;
//!   keeps triangles near the camera small, so hit points stay precise); cylinder,
//!   cone (64 segments, with caps unless `open`), torus (64 × 32) and triangle,
//!   smooth_triangle, mesh, mesh2 → `Mesh`. union and merge → their members.
//! - **Pigment patterns** (checker, hexagon, brick, gradient, radial, onion, leopard, bozo,
//!   spotted, bumps, dents, granite, wrinkles, marble, wood, agate, ripples, waves) become
//!   `ir::Texture::Pattern` (a `crate::pattern::Pattern` with its map): evaluated in POV's own
//!   left-handed pattern space, reached from the IR world by F and the inverse of the
//!   pattern's transforms (the pigment's, then the texture's and the object's written after
//!   the texture; a union's texture seen from each member's frame). Colour and pigment maps
//!   keep their entries (pigment-map entries may be patterns; their transforms are relative
//!   to the outer pattern), colours times finish diffuse. A `texture_map` blends the
//!   textures' pigments under the first texture's finish. `Pig::colour` stays the pattern's
//!   average: it decides glass or mirror, where the pattern is dropped with a warning.
//!   Patterns spektral does not evaluate keep their map's average colour with a warning.
//! - **CSG**: difference, intersection, merge, inverse and clipped_by (on all but the
//!   implicit surfaces, which clip themselves) become an `ir::CsgRegion` with one
//!   `ShapeKind::Csg` piece per member surface (`csg`, which states the rules: POV-Ray's
//!   insides, its per-node filter, De Morgan for inverse, textures per member); a plane there
//!   is a true half-space. A top-level union still dissolves into its members.
//! - **normal** (`normal`: bumps, dents, wrinkles, ripples, waves with their own normal
//!   functions, any evaluated pattern by its slope, `normal_map`, `slope_map`, declared
//!   normals, texture maps' normals) wraps the BSDF in an `ir::Bsdf::PatternNormal`, whose
//!   tilt `pattern::normal` computes per hit.
//! - **sky_sphere** becomes an `ir::Emitter::Background`: seen by camera rays and specular
//!   bounces only, lighting nothing, its pigment read at the direction (`atmosphere`); a
//!   declared one (`sky_sphere { S_Cloud1 rotate … }`) is its declaration then the additions.
//! - **no_shadow** becomes `ir::Shape::no_shadow` (on every member of a union or CSG that
//!   has it): shadow rays toward the lights pass through the shape, as POV-Ray's shadow
//!   test rays do; its radiosity rays see it, and so do spektral's indirect rays. A light's
//!   `looks_like` shape is placed at the light with an implied no_shadow (`flatten`).
//! - Constructs read and left out with a note (`PropValue::Noted`, `eval::note_reason`):
//!   `area_light` (a point light), `photons`, `radiosity`, ....
//! - **background** is what camera rays see when they miss: a constant
//!   `ir::Emitter::Background` (seen as a sky_sphere is, lighting nothing), unless the scene
//!   has a sky_sphere, which POV-Ray shows instead.
//! - A scene whose only light was left out (media emission, the glow of CSG members or
//!   implicit surfaces) is an error rather than a black image (`dark`).
//! - `global_settings`: assumed_gamma, ambient_light (see Emission), max_trace_level: parsed;
//!   the path tracer is unbounded (max_depth −1) and includes indirect diffuse light, which
//!   POV-Ray without radiosity doesn't.

pub mod ast;
mod atmosphere;
mod bicubic;
mod blob;
mod budget;
mod camera;
pub mod colors;
pub mod convention;
mod csg;
mod dark;
pub mod eval;
mod flatten;
mod fluorescent;
mod fog;
pub mod grammar;
mod implicit;
mod interior_texture;
mod isosurface;
mod julia;
mod lathe;
mod layers;
pub mod lex;
mod light;
mod material;
mod media_density;
mod normal;
mod object;
mod pigment;
mod pigment_fn;
mod polygon;
mod prism;
mod probe;
pub mod source;
mod text;
pub mod trace;
pub mod write;

pub use write::{EmittedPov, to_pov};

use crate::diag::{Diagnostic, Result};
use crate::ir::Scene;
use std::path::Path;

/// Options of the POV front end.
#[derive(Clone, Debug, Default)]
pub struct PovOptions {
    /// Constructs outside the subset (isosurfaces, blobs, lathes, ...) become warnings
    /// and are left out, instead of errors.
    pub skip_unsupported: bool,
    /// Folders searched for `#include` files, images and fonts after the scene's own
    /// folder (`-L` / POV-Ray's `+L`); POV-Ray's configured `Library_Path`s follow.
    pub library_paths: Vec<std::path::PathBuf>,
    /// The renderer's geometry for `trace()` (see `trace.rs`); `None`: `trace` is an error.
    pub tracer: Option<std::sync::Arc<dyn trace::ShapeTracer>>,
}

/// A loaded scene and what was approximated or left out on the way.
#[derive(Clone, Debug)]
pub struct Loaded {
    pub scene: Scene,
    /// Located warnings: skipped constructs (with `skip_unsupported`) and approximations.
    pub warnings: Vec<Diagnostic>,
}

/// Loads a POV-Ray file. `defines` are `-D name=value`: `width` and `height` set the film
/// size, every other numeric value is declared as a float (like `#declare name = value;`).
pub fn load_file(path: &Path, defines: &[(String, String)]) -> Result<Scene> {
    load_file_with(path, defines, &PovOptions::default()).map(|l| l.scene)
}

/// Loads a POV-Ray scene from text, as if read from `path` (which locates errors and
/// `#include`s).
pub fn load_str(text: &str, path: &Path, defines: &[(String, String)]) -> Result<Scene> {
    load_str_with(text, path, defines, &PovOptions::default()).map(|l| l.scene)
}

/// `load_file` with options; also returns the warnings.
pub fn load_file_with(
    path: &Path,
    defines: &[(String, String)],
    opts: &PovOptions,
) -> Result<Loaded> {
    let text = crate::files::read_text(path, "scene file", crate::files::Encodings::Utf8)?;
    load_str_with(&text, path, defines, opts)
}

/// `load_str` with options; also returns the warnings.
pub fn load_str_with(
    text: &str,
    path: &Path,
    defines: &[(String, String)],
    opts: &PovOptions,
) -> Result<Loaded> {
    eval::lower(text, path, defines, opts)
}
