//! `bind`: the one place where scene descriptions become runtime objects. RGB and named
//! spectra become `Spectrum`s (by the role they play), shapes become primitives in one BVH,
//! emitters get their sampling tables. This module walks the scene; what each part becomes
//! is decided in the module named after it.

mod bsdfs;
mod budget;
mod camera;
mod csg;
mod ellipsoids;
mod emitters;
mod fog;
mod heightfield;
mod integrator;
mod media;
mod shapes;
mod spectra;
mod textures;

use super::bsdf::Bsdf;
use super::texture::{self, Tex};
use super::world::{EmittersSeen, World};
use crate::diag::Result;
use crate::geometry::{Accel, TriMesh};
use crate::ir;
use crate::ir::resolve::Role;
use crate::spectral::colorimetry::Upsampling;
use glam::DMat4;
use std::sync::Arc;

/// Choices that shape how descriptions become spectra.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct BindOptions<'a> {
    /// How RGB reflectances become spectra (emitters always use Jakob–Hanika: Smits' basis
    /// is for reflectances).
    pub upsample: Upsampling,
    /// Re-light: every emitter's spectrum becomes this named CIE illuminant
    /// (`spectral::named::illuminant`), scaled to the emitter's original luminance.
    pub illuminant: Option<&'a str>,
}

/// What binding carries along: the options, the notes for the render log, what is shared
/// between BSDFs, and what the shape being bound lends its BSDF.
struct Cx<'a> {
    opts: BindOptions<'a>,
    notes: Vec<String>,
    /// Bitmaps already loaded: BSDFs that use the same image the same way share it.
    bitmaps: Vec<(textures::BitmapKey, Arc<texture::Bitmap>)>,
    /// The mesh (with its attributes) of the shape being bound, for `mesh_attribute`.
    shape_mesh: Option<Arc<TriMesh>>,
    /// Mesh attributes already bound.
    mesh_attrs: Vec<(textures::MeshAttrKey, Arc<texture::MeshAttr>)>,
    /// BFC re-radiation matrices already parsed, by file: shapes that use one share it.
    reradiation: Vec<(std::path::PathBuf, Arc<crate::spectral::bfc::Reradiation>)>,
    /// World → the camera-centred frame the world is bound in (volume textures place
    /// their volumes with it).
    recentre: DMat4,
    /// Rough coatings already tabulated, by (distribution, α bits, η bits).
    coatings: Vec<(
        (super::bsdf::microfacet::MicrofacetType, u32, u32),
        Arc<super::bsdf::plastic::CoatingTables>,
    )>,
}

impl Cx<'_> {
    fn note(&mut self, note: String) {
        if !self.notes.contains(&note) {
            self.notes.push(note);
        }
    }
}

pub fn bind(scene: &ir::Scene) -> Result<World> {
    bind_with(scene, &BindOptions::default())
}

pub fn bind_with(scene: &ir::Scene, opts: &BindOptions) -> Result<World> {
    // The world is bound relative to the camera, in f64 before rounding to f32: a scene
    // 1e6 units from the origin keeps the precision it has near the camera.
    shapes::affine_of(&scene.sensor.to_world, &scene.sensor.span)?;
    let camera_origin = scene.sensor.to_world.w_axis.truncate();
    let recentre = DMat4::from_translation(-camera_origin);
    let mut cx = Cx {
        opts: *opts,
        notes: Vec::new(),
        bitmaps: Vec::new(),
        shape_mesh: None,
        mesh_attrs: Vec::new(),
        reradiation: Vec::new(),
        recentre,
        coatings: Vec::new(),
    };

    let shapes = shapes::bind_shapes(&scene.shapes, recentre, &mut cx)?;
    let accel = Accel::build(shapes.prims, shapes.meshes);
    let scene_radius = emitters::scene_radius(&accel);
    let mut shape_emitter = shapes.emitter;
    let mut emitters = emitters::sample_by_area(&accel, shapes.emitters, &mut shape_emitter);
    let mut background = None;
    for e in &scene.emitters {
        if let ir::Emitter::PovFog { .. } = e {
            continue;
        }
        if let ir::Emitter::Background { radiance, span } = e {
            background = Some(emitters::bind_background(
                radiance,
                span,
                camera_origin,
                &mut cx,
            )?);
            continue;
        }
        emitters.push(emitters::bind_emitter(
            e,
            recentre,
            camera_origin,
            scene_radius,
            &mut cx,
        )?);
    }

    let media = media::bind_media(scene, recentre, &mut cx)?;
    let fogs = fog::bind_fogs(scene, camera_origin, &mut cx)?;
    let camera = camera::bind_camera(&scene.sensor, recentre, &accel)?;
    let stokes = scene.integrator.is_stokes();
    let polarized = stokes
        || scene
            .shapes
            .iter()
            .any(|s| s.bsdf.as_ref().is_some_and(ir::Bsdf::is_polarizing));
    if polarized {
        note_depolarizing(&shapes.bsdfs, &mut cx);
        if !media.media.is_empty() {
            cx.note(
                "the polarized mode traces paths without media: the scene's media are ignored"
                    .to_string(),
            );
        }
    }

    let fluorescent = shapes.bsdfs.iter().any(|b| b.fluorescence().is_some());
    Ok(World {
        fluorescent,
        fluorescence_white: Bsdf::Diffuse {
            reflectance: Tex::constant(1.0),
        },
        polarized,
        stokes,
        moment: match &scene.integrator {
            ir::Integrator::Moment { name, .. } => Some(name.clone()),
            _ => None,
        },
        aov: integrator::bind_aov(&scene.integrator, camera_origin),
        srf: match &scene.sensor.srf {
            None => None,
            Some((_, span)) if matches!(scene.integrator, ir::Integrator::Aov { .. }) => {
                return Err(crate::diag::Diagnostic::at(
                    span,
                    "a sensor srf with the aov integrator is not supported in spektral (Mitsuba weights the film's channels by it but not the nested integrators' own)",
                ));
            }
            Some((d, span)) => Some(spectra::bind_spectrum(d, Role::Reflectance, span, &mut cx)?),
        },
        bands: scene
            .sensor
            .film
            .bands
            .iter()
            .map(|b| {
                let s =
                    spectra::bind_spectrum(&b.sensitivity, Role::Reflectance, &b.span, &mut cx)?;
                Ok((b.name.clone(), s))
            })
            .collect::<Result<_>>()?,
        accel,
        camera,
        background,
        fogs,
        shape_bsdf: shapes.bsdfs,
        emitters_seen: EmittersSeen::of(&shape_emitter, &emitters),
        shape_emitter,
        shape_no_shadow: if scene.shapes.iter().any(|s| s.no_shadow) {
            scene.shapes.iter().map(|s| s.no_shadow).collect()
        } else {
            Vec::new()
        },
        emitters,
        integrator: integrator::lower_integrator(&scene.integrator),
        film: camera::film_settings(&scene.sensor.film),
        sampler: camera::bind_sampler(&scene.sensor.sampler),
        notes: cx.notes,
        triangle_count: shapes.triangle_count,
        media: media.media,
        shape_media: media.shape_media,
        camera_medium: media.camera,
    })
}

/// In the polarized mode, names each BSDF that has no polarized model (it depolarizes).
fn note_depolarizing(bsdfs: &[Bsdf], cx: &mut Cx) {
    for b in bsdfs {
        if !super::polarization::bsdf::has_polarized_model(b) {
            // Named by plugin, not by Debug: a bitmap's Debug prints all its texels.
            let kind = b.describe();
            cx.note(format!(
                "polarized mode: bsdf {kind} has no polarized model yet: it depolarizes light"
            ));
        }
    }
}
