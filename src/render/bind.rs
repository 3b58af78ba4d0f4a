//! `bind`: the one place where scene descriptions become runtime objects. RGB and named
//! spectra become `Spectrum`s (by the role they play), shapes become primitives in one BVH,
//! emitters get their sampling tables.

use super::bsdf::Bsdf;
use super::camera::{Camera, OrthographicCamera, PerspectiveCamera, ThinLensCamera};
use super::emitter::Emitter;
use super::texture::Tex;
use crate::diag::{Diagnostic, Result, Span};
use crate::geometry::{Accel, AffinePatch, PatchKind, Primitive, TriMesh, Triangle, mesh};
use crate::ir;
use crate::spectral::colorimetry::Upsampling;
use crate::spectral::{LAMBDA_MAX, LAMBDA_MIN, Spectrum, glass, metals, named, smits};
use glam::{Affine3A, DMat4, Mat3, Vec2, Vec3};

/// Everything the integrator needs, with no trace of the file it came from.
pub struct World {
    pub accel: Accel,
    pub camera: Camera,
    /// Per shape: its BSDF and the index of its emitter, if any.
    pub shape_bsdf: Vec<Bsdf>,
    pub shape_emitter: Vec<Option<u32>>,
    pub emitters: Vec<Emitter>,
    pub integrator: ir::Integrator,
    pub film: ir::Film,
    pub spp: u32,
    pub seed: u64,
    /// Messages for the render log (e.g. catalogue data extended past its range).
    pub notes: Vec<String>,
    pub triangle_count: usize,
    /// Per shape: its mesh if the mesh file carried attributes (`vertex_*`/`face_*`), for
    /// `TriMesh::attribute_at(name, hit.face, hit.bary)` (the `mesh_attribute` texture).
    pub shape_mesh: Vec<Option<std::sync::Arc<TriMesh>>>,
}

/// Choices that shape how descriptions become spectra.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct BindOptions {
    /// How RGB reflectances become spectra (emitters always use Jakob–Hanika: Smits' basis
    /// is for reflectances).
    pub upsample: Upsampling,
}

/// What binding carries along: the options and the notes for the render log.
struct Cx {
    opts: BindOptions,
    notes: Vec<String>,
}

impl Cx {
    fn note(&mut self, note: String) {
        if !self.notes.contains(&note) {
            self.notes.push(note);
        }
    }
}

/// What a spectrum means where it is used.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Role {
    /// Bounded reflectance in [0, 1]: Jakob–Hanika sigmoid.
    Reflectance,
    /// Emission: RGB and floats are relative to D65, like Mitsuba's `d65`.
    Emission,
    /// η and k given as RGB (Mitsuba clamps these to reflectances).
    ComplexIor,
}

pub fn bind(scene: &ir::Scene) -> Result<World> {
    bind_with(scene, &BindOptions::default())
}

pub fn bind_with(scene: &ir::Scene, opts: &BindOptions) -> Result<World> {
    // The world is bound relative to the camera, in f64 before rounding to f32: a scene
    // 1e6 units from the origin keeps the precision it has near the camera.
    affine_of(&scene.sensor.to_world, &scene.sensor.span)?;
    let camera_origin = scene.sensor.to_world.w_axis.truncate();
    let recentre = DMat4::from_translation(-camera_origin);
    let mut cx = Cx {
        opts: *opts,
        notes: Vec::new(),
    };
    let mut prims = Vec::new();
    let mut shape_bsdf = Vec::new();
    let mut shape_emitter = Vec::new();
    let mut emitters = Vec::new();
    let mut area_emitter_shapes = Vec::new();
    let mut triangle_count = 0;
    let mut shape_mesh: Vec<Option<std::sync::Arc<TriMesh>>> = Vec::new();
    let mut mesh_cache: std::collections::HashMap<String, (std::sync::Arc<TriMesh>, bool)> =
        std::collections::HashMap::new();

    for (index, shape) in scene.shapes.iter().enumerate() {
        let id = index as u32;
        let to_world = affine_of(&(recentre * shape.to_world), &shape.span)?;
        match &shape.kind {
            ir::ShapeKind::Sphere => prims.push(Primitive::Patch(Box::new(AffinePatch::new(
                PatchKind::Sphere,
                to_world,
                id,
                shape.flip_normals,
            )))),
            ir::ShapeKind::Rectangle => prims.push(Primitive::Patch(Box::new(AffinePatch::new(
                PatchKind::Rectangle,
                to_world,
                id,
                shape.flip_normals,
            )))),
            ir::ShapeKind::Disk => prims.push(Primitive::Patch(Box::new(AffinePatch::new(
                PatchKind::Disk,
                to_world,
                id,
                shape.flip_normals,
            )))),
            ir::ShapeKind::Cube => {
                triangle_count += push_mesh(
                    &mut prims,
                    &mesh::cube(),
                    to_world,
                    id,
                    shape.flip_normals,
                    false,
                )
            }
            ir::ShapeKind::Mesh(m) => {
                if let Some(&bad) = m.indices.iter().find(|&&i| i as usize >= m.positions.len()) {
                    return Err(Diagnostic::at(
                        &shape.span,
                        format!(
                            "mesh index {bad} is past its {} vertices",
                            m.positions.len()
                        ),
                    ));
                }
                if m.positions.iter().chain(&m.normals).any(|p| !p.is_finite()) {
                    return Err(Diagnostic::at(
                        &shape.span,
                        "mesh has a NaN or infinite vertex",
                    ));
                }
                let tri = TriMesh {
                    positions: m.positions.iter().map(|p| p.as_vec3()).collect(),
                    normals: if m.normals.len() == m.positions.len() {
                        m.normals.iter().map(|n| n.as_vec3()).collect()
                    } else {
                        Vec::new()
                    },
                    uvs: Vec::new(),
                    indices: m.indices.clone(),
                    attributes: Vec::new(),
                };
                triangle_count +=
                    push_mesh(&mut prims, &tri, to_world, id, shape.flip_normals, false);
            }
            ir::ShapeKind::Cylinder => prims.push(Primitive::Patch(Box::new(AffinePatch::new(
                PatchKind::Cylinder,
                to_world,
                id,
                shape.flip_normals,
            )))),
            ir::ShapeKind::Obj { face_normals, .. }
            | ir::ShapeKind::Ply { face_normals, .. }
            | ir::ShapeKind::Serialized { face_normals, .. } => {
                // Instances of one group share the file: read it once.
                let key = format!("{:?}", shape.kind);
                let (m, file_face_normals) = match mesh_cache.get(&key) {
                    Some(v) => v.clone(),
                    None => {
                        let (mut m, f) = load_shape_mesh(&shape.kind)
                            .expect("a mesh-file shape")
                            .map_err(|e| Diagnostic::at(&shape.span, e))?;
                        if m.normals.is_empty() && !(*face_normals || f) {
                            m.compute_vertex_normals();
                        }
                        let v = (std::sync::Arc::new(m), f);
                        mesh_cache.insert(key, v.clone());
                        v
                    }
                };
                triangle_count += push_mesh(
                    &mut prims,
                    &m,
                    to_world,
                    id,
                    shape.flip_normals,
                    *face_normals || file_face_normals,
                );
                if !m.attributes.is_empty() {
                    shape_mesh.resize(index + 1, None);
                    shape_mesh[index] = Some(m.clone());
                }
            }
        }
        let bsdf = match (&shape.bsdf, &shape.emitter) {
            (Some(b), _) => bind_bsdf(b, &shape.span, &mut cx)?,
            // Mitsuba: a shape without a BSDF is diffuse 0.5, or black if it emits.
            (None, Some(_)) => Bsdf::Diffuse {
                reflectance: Tex::constant(0.0),
            },
            (None, None) => Bsdf::Diffuse {
                reflectance: Tex::constant(0.5),
            },
        };
        shape_bsdf.push(bsdf);
        match &shape.emitter {
            Some(ir::Emitter::Area { radiance, span }) => {
                let radiance = bind_spectrum(radiance, Role::Emission, span, &mut cx)?;
                shape_emitter.push(Some(emitters.len() as u32));
                area_emitter_shapes.push((emitters.len(), id));
                emitters.push(Emitter::Area {
                    radiance,
                    prims: Vec::new(),
                    cdf: Vec::new(),
                    area: 0.0,
                });
            }
            Some(other) => {
                return Err(Diagnostic::at(
                    emitter_span(other),
                    "only an `area` emitter can be attached to a shape",
                ));
            }
            None => shape_emitter.push(None),
        }
    }

    let accel = Accel::build(prims);
    let (lo, hi) = accel.primitives().iter().fold(
        (Vec3::splat(f32::INFINITY), Vec3::splat(f32::NEG_INFINITY)),
        |(lo, hi), p| {
            let (a, b) = p.bounds();
            (lo.min(a), hi.max(b))
        },
    );
    let scene_radius = if lo.x.is_finite() {
        0.5 * (hi - lo).length() + (0.5 * (hi + lo)).length() + 1.0
    } else {
        1.0
    };

    // Area emitters sample their shape's primitives by area.
    for (emitter_index, shape) in area_emitter_shapes {
        let mut ids = Vec::new();
        let mut cdf = Vec::new();
        let mut total = 0.0;
        for (i, p) in accel.primitives().iter().enumerate() {
            if p.shape() == shape && p.area() > 0.0 {
                total += p.area();
                ids.push(i as u32);
                cdf.push(total);
            }
        }
        if let Emitter::Area {
            prims,
            cdf: c,
            area,
            ..
        } = &mut emitters[emitter_index]
        {
            *prims = ids;
            *c = cdf;
            *area = total;
        }
    }
    // An emitting shape with no area (all degenerate) cannot be sampled: drop it from sampling.
    let mut remap = vec![None; emitters.len()];
    let mut kept = Vec::new();
    for (i, e) in emitters.into_iter().enumerate() {
        if let Emitter::Area { area, .. } = &e {
            if *area <= 0.0 {
                continue;
            }
        }
        remap[i] = Some(kept.len() as u32);
        kept.push(e);
    }
    let mut emitters = kept;
    for e in shape_emitter.iter_mut() {
        *e = e.and_then(|i| remap[i as usize]);
    }

    for e in &scene.emitters {
        match e {
            ir::Emitter::Point {
                position,
                intensity,
                span,
            } => {
                let intensity = bind_spectrum(intensity, Role::Emission, span, &mut cx)?;
                emitters.push(Emitter::Point {
                    position: (*position - camera_origin).as_vec3(),
                    intensity,
                });
            }
            ir::Emitter::Constant { radiance, span } => {
                let radiance = bind_spectrum(radiance, Role::Emission, span, &mut cx)?;
                emitters.push(Emitter::Constant {
                    radiance,
                    radius: scene_radius,
                });
            }
            ir::Emitter::Area { span, .. } => {
                return Err(Diagnostic::at(
                    span,
                    "an `area` emitter must be a child of a shape",
                ));
            }
        }
    }

    let sensor = &scene.sensor;
    let cam_to_world = affine_of(&(recentre * sensor.to_world), &sensor.span)?;
    let (w, h) = (sensor.film.width, sensor.film.height);
    let (near, far) = (sensor.near_clip as f32, sensor.far_clip as f32);
    let camera = match sensor.kind {
        ir::SensorKind::Perspective { fov_x } => Camera::Perspective(PerspectiveCamera::new(
            cam_to_world,
            fov_x as f32,
            w,
            h,
            near,
            far,
        )),
        ir::SensorKind::Orthographic => {
            Camera::Orthographic(OrthographicCamera::new(cam_to_world, w, h, near, far))
        }
        ir::SensorKind::ThinLens {
            fov_x,
            aperture_radius,
            focus_distance,
        } => Camera::ThinLens(ThinLensCamera::new(
            cam_to_world,
            fov_x as f32,
            w,
            h,
            near,
            far,
            aperture_radius as f32,
            focus_distance as f32,
        )),
    };
    if !matches!(sensor.sampler.kind, ir::SamplerKind::Independent) {
        cx.note(format!(
            "{}: the {} sampler is rendered with independent samples (the same mean, somewhat more noise)",
            sensor.span,
            match sensor.sampler.kind {
                ir::SamplerKind::Stratified { .. } => "stratified",
                _ => "multijitter",
            }
        ));
    }

    Ok(World {
        accel,
        camera,
        shape_bsdf,
        shape_emitter,
        emitters,
        integrator: scene.integrator.clone(),
        film: sensor.film.clone(),
        spp: sensor.sampler.sample_count,
        seed: sensor.sampler.seed,
        notes: cx.notes,
        triangle_count,
        shape_mesh: {
            shape_mesh.resize(scene.shapes.len(), None);
            shape_mesh
        },
    })
}

/// The triangle mesh of a mesh-file shape (OBJ, PLY, serialized) and whether the file asks
/// for face normals; `None` for other shapes. Errors name the file and what is wrong in it.
pub fn load_shape_mesh(
    kind: &ir::ShapeKind,
) -> Option<std::result::Result<(TriMesh, bool), String>> {
    Some(match kind {
        ir::ShapeKind::Obj {
            path,
            flip_tex_coords,
            ..
        } => mesh::load_obj(path).map(|mut m| {
            if *flip_tex_coords {
                m.uvs.iter_mut().for_each(|uv| uv.y = 1.0 - uv.y);
            }
            (m, false)
        }),
        ir::ShapeKind::Ply { path, .. } => crate::geometry::ply::load_ply(path).map(|m| (m, false)),
        ir::ShapeKind::Serialized {
            path, shape_index, ..
        } => crate::geometry::serialized::load_serialized(path, *shape_index)
            .map(|s| (s.mesh, s.face_normals)),
        _ => return None,
    })
}

fn emitter_span(e: &ir::Emitter) -> &Span {
    match e {
        ir::Emitter::Area { span, .. }
        | ir::Emitter::Point { span, .. }
        | ir::Emitter::Constant { span, .. } => span,
    }
}

fn affine_of(m: &DMat4, span: &Span) -> Result<Affine3A> {
    let f = m.as_mat4();
    if !f.is_finite() {
        return Err(Diagnostic::at(
            span,
            "transform has a NaN or infinite entry",
        ));
    }
    let row3 = f.row(3);
    if (row3 - glam::Vec4::new(0.0, 0.0, 0.0, 1.0))
        .abs()
        .max_element()
        > 1e-6
    {
        return Err(Diagnostic::at(
            span,
            "projective transforms are not supported for shapes and cameras",
        ));
    }
    let a = Affine3A::from_mat4(f);
    if Mat3::from(a.matrix3).determinant() == 0.0 {
        return Err(
            Diagnostic::at(span, "transform is singular (it flattens the object)")
                .with_hint("check for a zero scale"),
        );
    }
    Ok(a)
}

fn push_mesh(
    prims: &mut Vec<Primitive>,
    m: &TriMesh,
    to_world: Affine3A,
    shape: u32,
    flip: bool,
    face_normals: bool,
) -> usize {
    let normal_matrix = Mat3::from(to_world.matrix3).inverse().transpose();
    let pos: Vec<Vec3> = m
        .positions
        .iter()
        .map(|&p| to_world.transform_point3(p))
        .collect();
    let nrm: Vec<Vec3> = m
        .normals
        .iter()
        .map(|&n| (normal_matrix * n).normalize_or_zero())
        .collect();
    let use_normals = !face_normals && nrm.len() == pos.len();
    let has_uv = m.uvs.len() == pos.len();
    let mut count = 0;
    for (face, t) in m.indices.chunks_exact(3).enumerate() {
        let [a, b, c] = [t[0] as usize, t[1] as usize, t[2] as usize];
        let p = [pos[a], pos[b], pos[c]];
        if (p[1] - p[0]).cross(p[2] - p[0]).length_squared() == 0.0 {
            continue; // zero-area triangles can neither be hit nor sampled
        }
        let n = if use_normals {
            Some([nrm[a], nrm[b], nrm[c]])
        } else {
            None
        };
        let uv = if has_uv {
            [m.uvs[a], m.uvs[b], m.uvs[c]]
        } else {
            [Vec2::ZERO, Vec2::X, Vec2::Y]
        };
        prims.push(Primitive::Triangle(Triangle {
            p,
            n,
            uv,
            shape,
            orientation: if flip { -1.0 } else { 1.0 },
            face: face as u32,
        }));
        count += 1;
    }
    count
}

fn bind_bsdf(b: &ir::Bsdf, span: &Span, cx: &mut Cx) -> Result<Bsdf> {
    Ok(match b {
        ir::Bsdf::Diffuse { reflectance } => Bsdf::Diffuse {
            reflectance: bind_tex(reflectance, Role::Reflectance, span, cx)?,
        },
        ir::Bsdf::Dielectric {
            int_ior,
            ext_ior,
            specular_reflectance,
            specular_transmittance,
        } => {
            let (eta, dispersion) = bind_eta(int_ior, ext_ior, span, cx)?;
            Bsdf::Dielectric {
                eta,
                dispersion,
                reflectance: bind_spectrum(specular_reflectance, Role::Reflectance, span, cx)?
                    .into(),
                transmittance: bind_spectrum(specular_transmittance, Role::Reflectance, span, cx)?
                    .into(),
            }
        }
        ir::Bsdf::Conductor {
            eta,
            k,
            specular_reflectance,
        } => Bsdf::Conductor {
            eta: bind_spectrum(eta, Role::ComplexIor, span, cx)?,
            k: bind_spectrum(k, Role::ComplexIor, span, cx)?,
            reflectance: bind_tex(specular_reflectance, Role::Reflectance, span, cx)?,
        },
        ir::Bsdf::TwoSided { front, back } => Bsdf::TwoSided {
            front: Box::new(bind_bsdf(front, span, cx)?),
            back: Box::new(bind_bsdf(back, span, cx)?),
        },
    })
}

/// The relative index int/ext: a constant, or (when either side is a catalogue glass) a
/// 1 nm table of n_int(λ)/n_ext(λ) over 360–830 nm, which makes the interface dispersive.
fn bind_eta(
    int: &ir::Ior,
    ext: &ir::Ior,
    span: &Span,
    cx: &mut Cx,
) -> Result<(f32, Option<Spectrum>)> {
    let curve = |ior: &ir::Ior, cx: &mut Cx| -> Result<Box<dyn Fn(f64) -> f64>> {
        match ior {
            ir::Ior::Value(v) => {
                let v = *v;
                Ok(Box::new(move |_| v))
            }
            ir::Ior::Glass(name) => {
                let g = glass::lookup(name)
                    .ok_or_else(|| Diagnostic::at(span, format!("unknown glass '{name}'")))?;
                if g.extends_range(LAMBDA_MIN as f64, LAMBDA_MAX as f64) {
                    let note = format!(
                        "glass {} is specified over {:.0}–{:.0} nm: extended by its nearest value to 360–830 nm",
                        g.name, g.range_nm.0, g.range_nm.1
                    );
                    cx.note(note);
                }
                Ok(Box::new(move |l| g.n(l)))
            }
        }
    };
    let (n_int, n_ext) = (curve(int, cx)?, curve(ext, cx)?);
    let ratio = |l: f64| (n_int(l) / n_ext(l)) as f32;
    if matches!((int, ext), (ir::Ior::Value(_), ir::Ior::Value(_))) {
        return Ok((ratio(550.0), None));
    }
    let lambdas: Vec<f32> = (360..=830).map(|l| l as f32).collect();
    let values: Vec<f32> = lambdas.iter().map(|&l| ratio(l as f64)).collect();
    let table = Spectrum::pointwise(lambdas, values).map_err(|e| Diagnostic::at(span, e))?;
    Ok((ratio(587.5618), Some(table)))
}

/// A parameter that may vary over the surface (Mitsuba lets a `<texture>` stand for it).
fn bind_tex(d: &ir::SpectrumDesc, role: Role, span: &Span, cx: &mut Cx) -> Result<Tex> {
    Ok(Tex::Uniform(bind_spectrum(d, role, span, cx)?))
}

/// The runtime spectrum a description stands for in `role` (with Jakob–Hanika
/// upsampling), for translators that need the curve itself.
pub fn runtime_spectrum(d: &ir::SpectrumDesc, role: Role, span: &Span) -> Result<Spectrum> {
    bind_spectrum(
        d,
        role,
        span,
        &mut Cx {
            opts: BindOptions::default(),
            notes: Vec::new(),
        },
    )
}

fn bind_spectrum(d: &ir::SpectrumDesc, role: Role, span: &Span, cx: &mut Cx) -> Result<Spectrum> {
    use ir::SpectrumDesc as S;
    Ok(match d {
        S::Uniform(v) => match role {
            Role::Emission => Spectrum::d65(*v as f32),
            _ => Spectrum::constant(*v as f32),
        },
        S::Rgb(rgb) => match role {
            Role::Reflectance => {
                if rgb.iter().any(|&c| !(0.0..=1.0).contains(&c)) {
                    return Err(Diagnostic::at(
                        span,
                        format!("reflectance RGB {rgb:?} is outside [0, 1]"),
                    ));
                }
                match cx.opts.upsample {
                    Upsampling::JakobHanika => Spectrum::srgb_reflectance(*rgb),
                    Upsampling::Smits => smits::smits_reflectance(*rgb),
                }
            }
            Role::Emission => Spectrum::srgb_emitter(*rgb),
            // Mitsuba 3.9 upsamples an RGB η or k like a reflectance, clamped to [0, 1]
            // (k = 3.9 becomes 1): do the same, so files render alike, and say so.
            Role::ComplexIor => {
                if rgb.iter().any(|&c| !(0.0..=1.0).contains(&c)) {
                    let note = format!(
                        "{span}: RGB {rgb:?} for a conductor's η or k is clamped to [0, 1], as Mitsuba does; give a <spectrum> for physical values"
                    );
                    cx.note(note);
                }
                Spectrum::srgb_reflectance(rgb.map(|c| c.clamp(0.0, 1.0)))
            }
        },
        S::Pointwise {
            wavelengths,
            values,
        } => Spectrum::pointwise(
            wavelengths.iter().map(|&x| x as f32).collect(),
            values.iter().map(|&x| x as f32).collect(),
        )
        .map_err(|e| Diagnostic::at(span, e))?,
        S::Blackbody { temperature } => Spectrum::blackbody(*temperature as f32),
        S::Named(name) => {
            if let Some(rest) = name.strip_prefix("mitsuba-ior:") {
                let (material, which) = rest.rsplit_once('.').unwrap_or((rest, "eta"));
                let (eta, k) = metals::mitsuba_preset(material).ok_or_else(|| {
                    Diagnostic::at(span, format!("unknown conductor preset '{material}'"))
                })?;
                if metals::preset_is_extended(material) {
                    let note = format!(
                        "conductor preset '{material}' ends inside 360–830 nm: extended by its nearest value"
                    );
                    cx.note(note);
                }
                if which == "k" { k } else { eta }
            } else {
                named::lookup(name).ok_or_else(|| {
                    Diagnostic::at(span, format!("unknown named spectrum '{name}'"))
                })?
            }
        }
    })
}
