//! spektral: a spectral path tracer and scene translator.
//!
//! Data flows one way: `parse` (syntax only) → `ir::Scene` (a plain description) →
//! `render::bind` (descriptions become spectra, BSDFs, a BVH) → `render` (the spectral path
//! tracer) → `film` (XYZ per pixel, variance) → EXR / PNG.

pub mod bake;
pub mod bindings;
pub mod diag;
pub mod files;
pub mod film;
pub mod format;
pub mod geometry;
pub mod image;
pub mod info;
pub mod ir;
pub mod optics;
pub mod pattern;
pub mod raster;
pub mod reference;
pub mod render;
pub mod sample;
pub mod spectral;
pub mod suite;

use diag::{Diagnostic, Result};
use std::path::Path;

/// The scene `spektral render` renders when given none: built into the binary.
pub const SHOWCASE_XML: &str = include_str!("../scenes/showcase.xml");

/// Largest film and sample budget accepted before any allocation (spektral refuses what
/// cannot fit in memory rather than dying half-way); the film's memory is checked against
/// `--max-film-memory` too ([`DEFAULT_FILM_MEMORY`]).
pub const MAX_PIXELS: u64 = 1 << 26;
pub const MAX_SAMPLES: u64 = 1 << 40;

/// Options for reading scenes.
#[derive(Clone, Debug, Default)]
pub struct LoadOptions {
    /// POV constructs outside spektral's subset become warnings and are left out.
    pub skip_unsupported: bool,
    /// POV scenes: folders searched for include files after the scene's own (`-L`).
    pub pov_library_paths: Vec<std::path::PathBuf>,
}

/// Reads a scene file of any supported format, chosen by its extension.
pub fn load_scene(path: &Path, defines: &[(String, String)]) -> Result<ir::Scene> {
    load_scene_with(path, defines, &LoadOptions::default()).map(|(scene, _)| scene)
}

/// [`load_scene`], also returning the located warnings (approximations, skipped constructs).
pub fn load_scene_with(
    path: &Path,
    defines: &[(String, String)],
    opts: &LoadOptions,
) -> Result<(ir::Scene, Vec<Diagnostic>)> {
    match path.extension().and_then(|e| e.to_str()).map(|e| e.to_ascii_lowercase()).as_deref() {
        Some("xml") => format::mitsuba::load_file_with_notes(path, defines),
        Some("pov") => {
            let loaded = format::pov::load_file_with(path, defines, &format::pov::PovOptions {
                skip_unsupported: opts.skip_unsupported,
                library_paths: opts.pov_library_paths.clone(),
                tracer: Some(std::sync::Arc::new(RenderTracer)),
            })?;
            Ok((loaded.scene, loaded.warnings))
        }
        _ => Err(Diagnostic::new(format!("cannot tell the format of '{}'", path.display()))
            .with_hint("spektral reads Mitsuba 3 scenes (.xml) and its POV-Ray subset (.pov, see grammar/pov.ebnf)")),
    }
}

/// POV's `trace()` answered by the renderer's own geometry: the shapes bound as a scene
/// with a camera at the origin (so the world is not recentred) and intersected by its BVH.
#[derive(Debug)]
struct RenderTracer;

/// A camera at the origin, the one thing a scene of traced shapes needs besides them.
const TRACE_SCENE_XML: &str = r#"<scene version="3.0.0"><sensor type="perspective"><film type="hdrfilm"><integer name="width" value="1"/><integer name="height" value="1"/></film></sensor></scene>"#;

impl format::pov::trace::ShapeTracer for RenderTracer {
    fn prepare(&self, shapes: &[ir::Shape]) -> Result<Box<dyn format::pov::trace::TracedShapes>> {
        let mut scene =
            format::mitsuba::load_str(TRACE_SCENE_XML, Path::new("trace (built in)"), &[])?;
        scene.shapes = shapes.to_vec();
        Ok(Box::new(render::bind(&scene)?))
    }
}

impl format::pov::trace::TracedShapes for render::World {
    fn first_hit(
        &self,
        origin: glam::DVec3,
        dir: glam::DVec3,
    ) -> Option<(glam::DVec3, glam::DVec3)> {
        let d = dir.normalize();
        let ray = geometry::Ray::new(origin.as_vec3(), d.as_vec3(), f32::INFINITY);
        let hit = self.accel.intersect(&ray)?;
        // The point along the ray in f64 from the hit distance (the hit's own point is f32);
        // the shading normal, which on a tessellated surface (a torus, a lathe) is the
        // smooth surface's rather than the facet's, on the side of the geometric one.
        let n = hit.frame.n.as_dvec3().normalize();
        let n = if n.dot(hit.ng.as_dvec3()) < 0.0 {
            -n
        } else {
            n
        };
        Some((origin + d * hit.t as f64, n))
    }
}

/// The built-in showcase scene.
pub fn showcase_scene(defines: &[(String, String)]) -> Result<ir::Scene> {
    format::mitsuba::load_str(SHOWCASE_XML, Path::new("showcase.xml (built in)"), defines)
}

/// Gives every projector of `scene` its horizontal field of view for its image (a bitmap's
/// pixel size read from the file, 1×1 for a uniform irradiance), as `fov` along x. The IR
/// keeps a projector's fov as written because the parser decodes no image; `convert`
/// resolves it here so that the Mitsuba writer writes one `fov`, as Mitsuba reads it.
pub fn resolve_projector_fovs(scene: &mut ir::Scene) -> Result<()> {
    for e in &mut scene.emitters {
        if let ir::Emitter::Projector {
            irradiance, fov, ..
        } = e
        {
            let (width, height) = match irradiance {
                ir::SpectrumDesc::Texture(t) => match &**t {
                    ir::Texture::Bitmap { path, span, .. } => image_size(path, span)?,
                    _ => (1, 1),
                },
                _ => (1, 1),
            };
            *fov = ir::Fov::Angle {
                degrees: fov.x_degrees(width, height),
                axis: ir::FovAxis::X,
            };
        }
    }
    Ok(())
}

/// The pixel size of an image file (for a projector's aspect ratio).
fn image_size(path: &Path, span: &diag::Span) -> Result<(u32, u32)> {
    let img = image::decode(path).map_err(|e| Diagnostic::at(span, e))?;
    if img.width == 0 || img.height == 0 {
        return Err(Diagnostic::at(
            span,
            format!("image '{}' has no pixels", path.display()),
        ));
    }
    Ok((img.width as u32, img.height as u32))
}

/// The scene hash a part file carries (`render --part`): SHA-256 over the contents of the
/// files the load read (scene, includes, meshes, textures, catalogues: their bytes, not
/// their paths, so machines that mount the scene elsewhere agree), the scene's own text when
/// it has no file (`source`), and the `-D` parameters.
pub fn scene_hash(
    inputs: &[std::path::PathBuf],
    source: Option<&str>,
    defines: &[(String, String)],
) -> std::result::Result<String, String> {
    let mut extra: Vec<String> = source.map(String::from).into_iter().collect();
    extra.extend(defines.iter().map(|(k, v)| format!("-D {k}={v}")));
    render::parts::content_hash(inputs, &extra)
}

/// The settings of a render that change its image beyond the scene's files, as part files
/// carry them (merging refuses parts whose settings differ).
pub fn part_settings(
    scene: &ir::Scene,
    world: &render::World,
    spp: u32,
    batches: u32,
    upsample: &str,
    illuminant: Option<&str>,
) -> serde_json::Value {
    let film = &scene.sensor.film;
    serde_json::json!({
        "spp": spp,
        "batches": batches,
        "sampler": format!("{:?}", world.sampler),
        "width": film.width,
        "height": film.height,
        "crop": format!("{:?}", film.crop),
        "upsample": upsample,
        "illuminant": illuminant,
    })
}

/// The default of `--max-film-memory`: what a render's film may need (see
/// [`film::memory_bytes`]); a 4096×4096 RGB film fits, an 8192×8192 one needs the flag.
pub const DEFAULT_FILM_MEMORY: u64 = 4 << 30;

/// The memory a render of `scene` with `spp` samples in `batches` batches needs for its
/// film ([`film::memory_bytes`] over every image the integrator keeps: `stokes` four,
/// `moment` two, each with the film's channels, and Stokes' twelve extra channels).
pub fn film_memory(scene: &ir::Scene, spp: u32, batches: u32) -> u64 {
    let film = &scene.sensor.film;
    let window = film.window();
    let pixels = window.width as u64 * window.height as u64;
    // Stokes S1..S3, a second moment, AOV images: kept beside the film's own.
    let (mut extra_images, extra_channels) = scene.integrator.extra_images_and_channels();
    let mut channels = film::channel_names(film.pixel_format).len() as u64 + extra_channels;
    if !film.bands.is_empty() {
        // A specfilm: its bands, three to an image, in place of the pixel format's channels.
        extra_images += film.bands.len().div_ceil(3) as u64;
        channels = film.bands.len() as u64;
    }
    let images = 1 + extra_images;
    let border = film::ReconstructionFilter::new(film.filter).border();
    let batches = batches.clamp(1, spp.max(1)) as u64;
    film::memory_bytes(pixels, images, channels, batches, render::TILE, border)
}

/// Checks that a film and sample count are within what can be allocated and finished:
/// at most [`MAX_PIXELS`] pixels, [`MAX_SAMPLES`] samples and `max_film_bytes` of film
/// memory (every per-pixel buffer counted, see [`film::memory_bytes`]).
pub fn check_budget(scene: &ir::Scene, spp: u32, batches: u32, max_film_bytes: u64) -> Result<()> {
    check_budget_with(scene, spp, batches, max_film_bytes, 0)
}

/// [`check_budget`] with `extra_per_pixel` bytes more per pixel (a budget render's tracker,
/// [`render::adaptive::TRACKER_BYTES_PER_PIXEL`]).
pub fn check_budget_with(
    scene: &ir::Scene,
    spp: u32,
    batches: u32,
    max_film_bytes: u64,
    extra_per_pixel: u64,
) -> Result<()> {
    let film = &scene.sensor.film;
    // The pixels written: the crop window of the film.
    let window = film.window();
    let pixels = window.width as u64 * window.height as u64;
    if window.width == 0 || window.height == 0 || pixels > MAX_PIXELS {
        return Err(Diagnostic::at(
            &scene.sensor.span,
            format!(
                "a {}×{} film is outside what spektral renders (1 to {MAX_PIXELS} pixels)",
                window.width, window.height
            ),
        ));
    }
    if spp == 0 || pixels * spp as u64 > MAX_SAMPLES {
        return Err(Diagnostic::at(
            &scene.sensor.span,
            format!(
                "{spp} samples per pixel on {pixels} pixels is outside what spektral renders (1 to {MAX_SAMPLES} samples in all)"
            ),
        ));
    }
    let need = film_memory(scene, spp, batches);
    let stokes = scene.integrator.is_stokes();
    let need = need.saturating_add(pixels.saturating_mul(extra_per_pixel));
    let extra_images = scene.integrator.extra_images_and_channels().0;
    if need > max_film_bytes {
        return Err(Diagnostic::at(
            &scene.sensor.span,
            format!(
                "a {}×{} film{} needs {} of memory, more than the {} allowed",
                window.width,
                window.height,
                if stokes {
                    " with Stokes images"
                } else if extra_images > 0 {
                    " with its integrator's extra images"
                } else {
                    ""
                },
                files::human_bytes(need),
                files::human_bytes(max_film_bytes)
            ),
        )
        .with_hint("render a smaller film (--width, --height), or allow more with --max-film-memory SIZE (e.g. 16G)"));
    }
    Ok(())
}
