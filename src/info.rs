//! `spektral info`: what a scene uses, and which paths the renderer takes because of it.

use crate::ir::visit::Item;
use crate::ir::{self, Scene};
use crate::render::World;
use crate::render::bsdf::Bsdf;
use crate::render::emitter::Emitter;
use std::collections::BTreeMap;
use std::fmt::Write as _;

fn count<'a>(items: impl Iterator<Item = &'a str>) -> String {
    let mut m: BTreeMap<&str, usize> = BTreeMap::new();
    for i in items {
        *m.entry(i).or_default() += 1;
    }
    if m.is_empty() {
        return "none".into();
    }
    m.iter()
        .map(|(k, n)| format!("{n} {k}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Every texture of the scene's BSDFs, as "bitmap 'file'" / "checkerboard" / "rawconstant",
/// and "BFC matrix" for a fluorescent BSDF read from a file.
fn textures(scene: &Scene) -> Vec<String> {
    let mut out = Vec::new();
    for sh in &scene.shapes {
        let Some(b) = &sh.bsdf else { continue };
        b.visit(&mut |item| match item {
            Item::Texture(t) => out.push(match t {
                ir::Texture::Bitmap { path, raw, .. } => format!(
                    "bitmap '{}'{}",
                    path.file_name()
                        .map(|n| n.to_string_lossy().into_owned())
                        .unwrap_or_default(),
                    if *raw { " (raw)" } else { "" }
                ),
                ir::Texture::MeshAttribute { name, .. } => format!("mesh_attribute '{name}'"),
                other => other.plugin().to_string(),
            }),
            Item::Bsdf(ir::Bsdf::Fluorescent(f)) => {
                if let ir::Fluorescence::File { .. } = **f {
                    out.push("BFC matrix".into());
                }
            }
            _ => {}
        });
    }
    out
}

fn human_bytes(b: u64) -> String {
    let b = b as f64;
    if b >= 1024.0 * 1024.0 * 1024.0 {
        format!("{:.1} GiB", b / (1024.0 * 1024.0 * 1024.0))
    } else if b >= 1024.0 * 1024.0 {
        format!("{:.1} MiB", b / (1024.0 * 1024.0))
    } else {
        format!("{:.1} KiB", b / 1024.0)
    }
}

/// The report, one `key  value` line each.
pub fn describe(scene: &Scene, world: &World) -> String {
    let mut s = String::new();
    let film = &scene.sensor.film;
    let _ = writeln!(
        s,
        "film        {}×{}, {:?}, {:?}, {:?}",
        film.width, film.height, film.pixel_format, film.component_format, film.filter
    );
    if !film.bands.is_empty() {
        let names: Vec<&str> = film.bands.iter().map(|b| b.name.as_str()).collect();
        let _ = writeln!(
            s,
            "film        specfilm: the channels are the bands {} (each ∫ L(λ)·S(λ) dλ for its sensitivity), not the pixel format's",
            names.join(", ")
        );
    }
    if let Some(c) = film.crop {
        let _ = writeln!(
            s,
            "crop        {}×{} at ({}, {}): the image written",
            c.width, c.height, c.x, c.y
        );
    }
    if film.sample_border {
        let _ = writeln!(
            s,
            "film        sample_border: samples also outside the window"
        );
    }
    let kind = scene.sensor.sampler.kind;
    let sampler = if kind == ir::SamplerKind::Independent {
        "independent (16 batches by default, the variance from their spread)".to_string()
    } else {
        format!(
            "{} (one randomization of all samples by default; --variance splits them into 16, \
             keeping only each batch's stratification)",
            kind.name()
        )
    };
    let sensor = match scene.sensor.kind {
        ir::SensorKind::Perspective {
            fov_x,
            principal_point_offset: [x, y],
        } => {
            if x == 0.0 && y == 0.0 {
                format!("perspective, fov_x {fov_x:.3}°")
            } else {
                format!("perspective, fov_x {fov_x:.3}°, principal point offset ({x}, {y})")
            }
        }
        ir::SensorKind::Orthographic => "orthographic".to_string(),
        ir::SensorKind::ThinLens {
            fov_x,
            aperture_radius,
            focus_distance,
        } => format!(
            "thinlens, fov_x {fov_x:.3}°, aperture_radius {aperture_radius}, focus_distance {focus_distance}"
        ),
        ir::SensorKind::RadianceMeter => {
            let o = scene.sensor.to_world.w_axis.truncate();
            let d = scene.sensor.to_world.z_axis.truncate().normalize();
            format!(
                "radiancemeter at ({}, {}, {}) looking along ({:.4}, {:.4}, {:.4})",
                o.x, o.y, o.z, d.x, d.y, d.z
            )
        }
        ir::SensorKind::IrradianceMeter { ref shape } => format!(
            "irradiancemeter on shape {} ({})",
            shape.kind.plugin_name(),
            shape.span
        ),
        ir::SensorKind::Distant { ref target } => {
            let d = scene.sensor.to_world.z_axis.truncate().normalize();
            let aim = match target {
                ir::DistantTarget::BoundingSphere => "the scene's bounding sphere".to_string(),
                ir::DistantTarget::Point(p) => format!("the point ({}, {}, {})", p.x, p.y, p.z),
                ir::DistantTarget::Shape(s) => format!("shape {}", s.kind.plugin_name()),
            };
            format!(
                "distant, rays along ({:.4}, {:.4}, {:.4}) aimed at {aim}",
                d.x, d.y, d.z
            )
        }
        ir::SensorKind::PovProjection {
            projection,
            angle: [h, v],
            ..
        } => match projection {
            ir::PovProjection::Spherical => format!("POV-Ray spherical camera, angles {h}° × {v}°"),
            ir::PovProjection::Omnimax | ir::PovProjection::Panoramic => {
                format!("POV-Ray {} camera", projection.keyword())
            }
            _ => format!("POV-Ray {} camera, angle {h}°", projection.keyword()),
        },
        ir::SensorKind::Batch { ref sensors } => {
            let names: Vec<&str> = sensors.iter().map(|s| s.kind.plugin_name()).collect();
            format!(
                "batch of {} side by side: {}",
                sensors.len(),
                names.join(", ")
            )
        }
    };
    let _ = writeln!(s, "sensor      {sensor}");
    let _ = writeln!(
        s,
        "sampler     {sampler}, {} spp, seed {}",
        scene.sensor.sampler.sample_count, scene.sensor.sampler.seed
    );
    let (max_depth, rr_depth, hide_emitters) = scene.integrator.as_path();
    let depth = if max_depth < 0 {
        "unbounded".to_string()
    } else {
        max_depth.to_string()
    };
    let _ = match &scene.integrator {
        ir::Integrator::Depth => writeln!(
            s,
            "integrator  depth: the distance along each camera ray to the first surface (0 on a miss) as a uniform spectrum on the film, alpha 1 on a hit"
        ),
        ir::Integrator::Stokes { inner } => writeln!(
            s,
            "integrator  stokes around {}: the polarized mode, S0..S3 written after the film's channels; max_depth {depth}, Russian roulette from depth {rr_depth}, hide_emitters {hide_emitters}",
            inner.plugin_name()
        ),
        ir::Integrator::Moment { inner, name } => writeln!(
            s,
            "integrator  moment around {}: the image, then its first and second moments as {name}.X/Y/Z and m2_{name}.X/Y/Z; max_depth {depth}, Russian roulette from depth {rr_depth}, hide_emitters {hide_emitters}",
            inner.plugin_name()
        ),
        ir::Integrator::Aov {
            outputs,
            integrators,
        } => {
            let nested: Vec<String> = integrators
                .iter()
                .map(|(n, i)| format!("{n} ({})", i.plugin_name()))
                .collect();
            let outs: Vec<String> = outputs
                .iter()
                .map(|o| format!("{}:{}", o.name, o.kind.name()))
                .collect();
            writeln!(
                s,
                "integrator  aov: the film is {}; then each nested integrator's R/G/B/A ({}), then {}; max_depth {depth}, Russian roulette from depth {rr_depth}, hide_emitters {hide_emitters}",
                if integrators.is_empty() {
                    "black (no nested integrator)"
                } else {
                    "the first nested integrator's image"
                },
                if nested.is_empty() {
                    "none".to_string()
                } else {
                    nested.join(", ")
                },
                if outs.is_empty() {
                    "no AOV".to_string()
                } else {
                    outs.join(", ")
                }
            )
        }
        ir::Integrator::Path { .. } => writeln!(
            s,
            "integrator  path: max_depth {depth}, Russian roulette from depth {rr_depth}, hide_emitters {hide_emitters}"
        ),
        ir::Integrator::VolPath { spectral_mis, .. } => writeln!(
            s,
            "integrator  {}: path tracing through media, {}; max_depth {depth} (null interfaces not counted), Russian roulette from depth {rr_depth}, hide_emitters {hide_emitters}",
            scene.integrator.plugin_name(),
            if *spectral_mis {
                "distances sampled at the hero wavelength, all wavelengths weighted by the spectral MIS (balance heuristic) of their path densities"
            } else {
                "distances sampled at the hero wavelength and weighted by its density alone (Mitsuba's volpath estimator)"
            }
        ),
        ir::Integrator::ParticleTracer { .. } => writeln!(
            s,
            "integrator  ptracer, rendered by path tracing (the same expected image): max_depth {depth}, Russian roulette from depth {rr_depth}, hide_emitters {hide_emitters}"
        ),
        ir::Integrator::Direct {
            emitter_samples,
            bsdf_samples,
            ..
        } => writeln!(
            s,
            "integrator  direct: {emitter_samples} emitter and {bsdf_samples} BSDF samples per hit (MIS), hide_emitters {hide_emitters}"
        ),
    };
    let shape_kinds = scene.shapes.iter().map(|sh| match sh.kind {
        ir::ShapeKind::Sphere => "sphere",
        ir::ShapeKind::Rectangle => "rectangle",
        ir::ShapeKind::Cube => "cube",
        ir::ShapeKind::Disk => "disk",
        ir::ShapeKind::Obj { .. } => "obj",
        ir::ShapeKind::Ply { .. } => "ply",
        ir::ShapeKind::Serialized { .. } => "serialized",
        ir::ShapeKind::Cylinder => "cylinder",
        ir::ShapeKind::SdfGrid { .. } => "sdfgrid",
        ir::ShapeKind::Ellipsoids { .. } => "ellipsoids",
        ir::ShapeKind::Curve { bspline: false, .. } => "linearcurve",
        ir::ShapeKind::Curve { bspline: true, .. } => "bsplinecurve",
        ir::ShapeKind::Implicit(ref i) => match i.surface {
            ir::ImplicitSurface::Polynomial { .. } => "implicit polynomial",
            ir::ImplicitSurface::Superellipsoid { .. } => "superellipsoid",
            ir::ImplicitSurface::Blob { .. } => "blob",
            ir::ImplicitSurface::Function { .. } => "isosurface",
            ir::ImplicitSurface::Julia(_) => "julia fractal",
        },
        ir::ShapeKind::Mesh(_) => "inline mesh",
        ir::ShapeKind::HeightField(_) => "height field",
        ir::ShapeKind::Csg(_) => "csg piece",
    });
    let _ = writeln!(s, "shapes      {}", count(shape_kinds));
    // Only scenes with POV's no_shadow get this line (earlier reports stay byte for byte).
    let no_shadow = scene.shapes.iter().filter(|sh| sh.no_shadow).count();
    if no_shadow > 0 {
        let _ = writeln!(
            s,
            "no_shadow   {no_shadow} shape(s): shadow rays toward point, spot and directional lights pass through them; camera, reflected, refracted and indirect rays see them"
        );
    }
    // CSG regions (shared by their pieces) and their solids.
    let mut regions: Vec<&ir::CsgRegion> = Vec::new();
    for sh in &scene.shapes {
        if let ir::ShapeKind::Csg(p) = &sh.kind {
            if !regions.iter().any(|r| std::ptr::eq(*r, &*p.region)) {
                regions.push(&p.region);
            }
        }
    }
    if !regions.is_empty() {
        let (solids, inverted) = regions.iter().fold((0, 0), |(a, b), r| {
            let (s, i) = r.counts();
            (a + s, b + i)
        });
        let _ = writeln!(
            s,
            "csg         {} regions of {solids} solids ({inverted} inverted or subtracted)",
            regions.len()
        );
    }
    let _ = writeln!(
        s,
        "geometry    {} primitives ({} triangles) in a BVH",
        world.accel.primitives().len(),
        world.triangle_count
    );
    let kinds: Vec<String> = world.shape_bsdf.iter().map(Bsdf::describe).collect();
    let _ = writeln!(s, "bsdfs       {}", count(kinds.iter().map(String::as_str)));
    let emitter_kinds = world.emitters.iter().map(|e| match e {
        Emitter::Area { .. } => "area",
        Emitter::Point { .. } => "point",
        Emitter::Constant { .. } => "constant",
        Emitter::Spot(_) => "spot",
        Emitter::Projector(_) => "projector",
        Emitter::Directional(_) => "directional",
        Emitter::Envmap(_) => "envmap",
    });
    let _ = writeln!(s, "emitters    {}", count(emitter_kinds));
    // Only scenes with one get this line (earlier reports stay byte for byte).
    if let Some(bg) = &world.background {
        let what = if bg.textured { "a pattern" } else { "uniform" };
        let _ = writeln!(
            s,
            "background  {what}, seen by camera rays and specular bounces only; it lights nothing (POV-Ray's sky_sphere)"
        );
    }
    // Only scenes with one get this line (earlier reports stay byte for byte).
    let directional_areas = scene
        .shapes
        .iter()
        .filter(|sh| {
            matches!(
                sh.emitter,
                Some(ir::Emitter::Area {
                    directional: true,
                    ..
                })
            )
        })
        .count();
    if directional_areas > 0 {
        let _ = writeln!(
            s,
            "            {directional_areas} directionalarea (light along the normal only: none reaches paths traced from the camera, as in Mitsuba)"
        );
    }
    let tex = textures(scene);
    let _ = writeln!(s, "textures    {}", count(tex.iter().map(String::as_str)));
    // Only scenes with media get these lines (earlier reports stay byte for byte).
    for (i, m) in world.media.iter().enumerate() {
        let i = i as u32;
        let inside = world
            .shape_media
            .iter()
            .filter(|sm| sm.interior == Some(i))
            .count();
        let outside = world
            .shape_media
            .iter()
            .filter(|sm| sm.exterior == Some(i))
            .count();
        let mut at = Vec::new();
        if world.camera_medium == Some(i) {
            at.push("the camera's".to_string());
        }
        if inside > 0 {
            at.push(format!("inside {inside} shape(s)"));
        }
        if outside > 0 {
            at.push(format!("outside {outside} shape(s)"));
        }
        let _ = writeln!(s, "medium      {}; {}", m.description, at.join(", "));
    }
    let dispersive = world
        .shape_bsdf
        .iter()
        .filter(|b| b.is_dispersive())
        .count();
    let _ = writeln!(
        s,
        "features    dispersion: {}; polarization: {}; fluorescence: {}",
        if dispersive > 0 { "yes" } else { "no" },
        if world.stokes {
            "yes (Stokes output)"
        } else if world.polarized {
            "yes (polarizing elements)"
        } else {
            "no"
        },
        if world.fluorescent {
            "yes (fluorescent bsdf)"
        } else {
            "no"
        }
    );
    let _ = writeln!(s, "paths taken:");
    if world.fluorescent {
        let _ = writeln!(
            s,
            "  fluorescence at a fluorescent surface the path keeps only the hero wavelength, draws the excitation wavelength from the matrix row of its emission wavelength (the diagonal: plain reflection) and goes on at it; the film keeps the camera wavelength (integrator path only; other integrators see the diagonal reflectance)"
        );
    }
    if dispersive > 0 {
        let _ = writeln!(
            s,
            "  wavelengths  4 per camera ray; at the first dispersive interface only the hero wavelength goes on"
        );
    } else {
        let _ = writeln!(
            s,
            "  wavelengths  4 per camera ray, all carried to the film (no dispersive material)"
        );
    }
    let _ = writeln!(
        s,
        "  transport    {}",
        if world.polarized {
            "polarized: a Mueller matrix per wavelength along each path, Stokes vectors at the camera"
        } else {
            "scalar spectra (no polarizing element: no Stokes vectors, no Mueller matrices)"
        }
    );
    if let crate::render::world::Integrator::VolPath(v) = &world.integrator {
        let homogeneous = world.media.iter().filter(|m| m.homogeneous).count();
        let heterogeneous = world.media.len() - homogeneous;
        let _ = writeln!(
            s,
            "  media        {} homogeneous (distances in closed form, shadow rays exp(−σt·d)), {} heterogeneous (delta tracking against the majorant scale·max σt, shadow rays by ratio tracking); distances drawn at the hero wavelength, {}; null surfaces crossed without counting a bounce",
            homogeneous,
            heterogeneous,
            if v.spectral_mis {
                "the wavelengths weighted by spectral MIS (balance heuristic over their path densities)"
            } else {
                "each event weighted by the hero's density alone (Mitsuba's volpath)"
            }
        );
    }
    let all_delta = !world.shape_bsdf.is_empty() && world.shape_bsdf.iter().all(|b| b.is_delta());
    let _ = writeln!(
        s,
        "  emitters     {}",
        if world.emitters.is_empty() {
            "none: the image is black"
        } else if all_delta {
            "no emitter sampling (every surface is a delta BSDF): BSDF sampling only"
        } else {
            "next-event estimation + BSDF sampling, power-heuristic MIS (emitters chosen uniformly)"
        }
    );
    let prim_bytes = world.accel.geometry_bytes();
    let _ = writeln!(
        s,
        "memory      film {} ({} spp in up to 16 batches; `--max-film-memory` bounds it) + geometry {} (primitives, meshes and BVH)",
        human_bytes(crate::film_memory(
            scene,
            scene.sensor.sampler.sample_count,
            16
        )),
        scene.sensor.sampler.sample_count,
        human_bytes(prim_bytes)
    );
    for note in &world.notes {
        let _ = writeln!(s, "note        {note}");
    }
    s
}
