//! `bind`: the one place where scene descriptions become runtime objects. RGB and named
//! spectra become `Spectrum`s (by the role they play), shapes become primitives in one BVH,
//! emitters get their sampling tables.

use super::bsdf::{self, Bsdf};
use super::camera::{Camera, OrthographicCamera, PerspectiveCamera, ThinLensCamera};
use super::emitter::{Emitter, directional, envmap, projector, spot};
use super::texture::{self, Tex};
use crate::diag::{Diagnostic, Result, Span};
use crate::geometry::{Accel, AffinePatch, PatchKind, Primitive, TriMesh, Triangle, mesh, sdfgrid};
use crate::ir;
use crate::ir::resolve::Role;
use crate::spectral::colorimetry::Upsampling;
use crate::spectral::{LAMBDA_MAX, LAMBDA_MIN, Spectrum, glass, named};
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
    /// Trace polarization (a polarizing element, or Stokes output asked for).
    pub polarized: bool,
    /// Some shape has a `fluorescent` BSDF: the path integrator carries a transport
    /// wavelength apart from the film's (render/path.rs).
    pub fluorescent: bool,
    /// The angular part of a fluorescent surface (white Lambertian) that the path
    /// integrator uses once it has applied the re-radiation weight.
    pub fluorescence_white: Bsdf,
    /// Write the Stokes vector S0..S3 (the `stokes` integrator).
    pub stokes: bool,
}

/// Choices that shape how descriptions become spectra.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct BindOptions {
    /// How RGB reflectances become spectra (emitters always use Jakob–Hanika: Smits' basis
    /// is for reflectances).
    pub upsample: Upsampling,
    /// Re-light: every emitter's spectrum becomes this named CIE illuminant
    /// (`spectral::named::illuminant`), scaled to the emitter's original luminance.
    pub illuminant: Option<&'static str>,
}

/// What binding carries along: the options and the notes for the render log.
struct Cx {
    opts: BindOptions,
    notes: Vec<String>,
    /// Bitmaps already loaded, by (file, raw, filter, wrap, to_uv): BSDFs that use the same
    /// image the same way share it.
    bitmaps: Vec<(BitmapKey, std::sync::Arc<texture::Bitmap>)>,
    /// The U direction (world) of the shape being bound, where it has a constant one
    /// (rectangles): the axis of polarizers and retarders.
    shape_u: Option<Vec3>,
    /// The mesh (with its attributes) of the shape being bound, for `mesh_attribute`.
    shape_mesh: Option<std::sync::Arc<TriMesh>>,
    /// Mesh attributes already bound, by (mesh, name, scale bits).
    mesh_attrs: Vec<(MeshAttrKey, std::sync::Arc<texture::MeshAttr>)>,
}

type MeshAttrKey = (usize, String, u64);

type BitmapKey = (
    std::path::PathBuf,
    bool,
    ir::TexFilter,
    ir::TexWrap,
    [f64; 9],
);

impl Cx {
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
    affine_of(&scene.sensor.to_world, &scene.sensor.span)?;
    let camera_origin = scene.sensor.to_world.w_axis.truncate();
    let recentre = DMat4::from_translation(-camera_origin);
    let mut cx = Cx {
        opts: *opts,
        notes: Vec::new(),
        bitmaps: Vec::new(),
        shape_u: None,
        shape_mesh: None,
        mesh_attrs: Vec::new(),
    };
    let mut prims = Vec::new();
    let mut shape_bsdf = Vec::new();
    let mut shape_emitter = Vec::new();
    let mut emitters = Vec::new();
    let mut area_emitter_shapes = Vec::new();
    let mut triangle_count = 0;
    let mut shape_mesh: Vec<Option<std::sync::Arc<TriMesh>>> = Vec::new();
    let mut mesh_cache: std::collections::HashMap<String, (std::sync::Arc<TriMesh>, bool, bool)> =
        std::collections::HashMap::new();
    let mut sdf_cache: std::collections::HashMap<
        std::path::PathBuf,
        std::sync::Arc<sdfgrid::SdfGrid>,
    > = std::collections::HashMap::new();

    for (index, shape) in scene.shapes.iter().enumerate() {
        let id = index as u32;
        let to_world = affine_of(&(recentre * shape.to_world), &shape.span)?;
        match &shape.kind {
            // Mitsuba's sphere (src/shapes/sphere.cpp, `update`) turns its normals inward
            // when to_world mirrors it, as if flip_normals were toggled; its disk and
            // cylinder, and spektral's patches, carry the normal through the inverse
            // transpose, which keeps them outward.
            ir::ShapeKind::Sphere => prims.push(Primitive::Patch(Box::new(AffinePatch::new(
                PatchKind::Sphere,
                to_world,
                id,
                shape.flip_normals ^ mirrors(&to_world),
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
                    MeshNormals::Given,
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
                triangle_count += push_mesh(
                    &mut prims,
                    &tri,
                    to_world,
                    id,
                    shape.flip_normals,
                    MeshNormals::Given,
                );
            }
            ir::ShapeKind::SdfGrid { path, smooth } => {
                // Instances of one group share the grid: read it once.
                let grid = match sdf_cache.get(path) {
                    Some(g) => std::sync::Arc::clone(g),
                    None => {
                        let g =
                            sdfgrid::load_vol(path).map_err(|e| Diagnostic::at(&shape.span, e))?;
                        let g = std::sync::Arc::new(g);
                        sdf_cache.insert(path.clone(), g.clone());
                        g
                    }
                };
                let voxels = grid.occupied_voxels();
                if voxels.is_empty() {
                    return Err(Diagnostic::at(
                        &shape.span,
                        format!(
                            "{}: no voxel of the SDF grid changes sign, so it has no surface",
                            path.display()
                        ),
                    ));
                }
                let sdf = std::sync::Arc::new(sdfgrid::SdfShape::new(
                    grid,
                    glam::DAffine3::from_mat4(recentre * shape.to_world),
                    *smooth,
                    id,
                ));
                prims.extend(voxels.into_iter().map(|corner| {
                    Primitive::SdfVoxel(sdfgrid::SdfVoxel {
                        sdf: sdf.clone(),
                        corner,
                    })
                }));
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
                let (m, file_face_normals, computed) = match mesh_cache.get(&key) {
                    Some(v) => v.clone(),
                    None => {
                        let (mut m, f) = load_shape_mesh(&shape.kind)
                            .expect("a mesh-file shape")
                            .map_err(|e| Diagnostic::at(&shape.span, e))?;
                        let computed = m.normals.is_empty() && !(*face_normals || f);
                        if computed {
                            m.compute_vertex_normals();
                        }
                        let v = (std::sync::Arc::new(m), f, computed);
                        mesh_cache.insert(key, v.clone());
                        v
                    }
                };
                let normals = if *face_normals || file_face_normals {
                    MeshNormals::Face
                } else if computed {
                    MeshNormals::Computed
                } else {
                    MeshNormals::Given
                };
                triangle_count +=
                    push_mesh(&mut prims, &m, to_world, id, shape.flip_normals, normals);
                if !m.attributes.is_empty() {
                    shape_mesh.resize(index + 1, None);
                    shape_mesh[index] = Some(m.clone());
                }
            }
        }
        cx.shape_mesh = shape_mesh.get(index).cloned().flatten();
        cx.shape_u = match shape.kind {
            ir::ShapeKind::Rectangle => Some(Vec3::from(to_world.matrix3.x_axis).normalize()),
            _ => None,
        };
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
                let radiance = match radiance {
                    ir::SpectrumDesc::Texture(t) => emitter_tex(t, &mut cx)?,
                    d => Tex::Uniform(bind_emission(d, span, &mut cx)?),
                };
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
                let intensity = bind_emission(intensity, span, &mut cx)?;
                emitters.push(Emitter::Point {
                    position: (*position - camera_origin).as_vec3(),
                    intensity,
                });
            }
            ir::Emitter::Constant { radiance, span } => {
                let radiance = bind_emission(radiance, span, &mut cx)?;
                emitters.push(Emitter::Constant {
                    radiance,
                    radius: scene_radius,
                });
            }
            ir::Emitter::Spot {
                to_world,
                intensity,
                cutoff_angle,
                beam_width,
                texture,
                span,
            } => {
                let intensity = bind_spectrum(intensity, Role::Emission, span, &mut cx)?;
                let m = affine_of(&(recentre * *to_world), span)?;
                let to_local = Mat3::from(m.matrix3).inverse();
                let mut s = spot::Spot::new(
                    Vec3::from(m.translation),
                    to_local,
                    intensity,
                    *cutoff_angle as f32,
                    *beam_width as f32,
                );
                if let Some(t) = texture {
                    s.texture = Some(emitter_tex(t, &mut cx)?);
                }
                emitters.push(Emitter::Spot(s));
            }
            ir::Emitter::Projector {
                to_world,
                irradiance,
                scale,
                fov,
                span,
            } => {
                // A uniform irradiance is relative to D65 (times scale); a bitmap's texels
                // are used as they are, times scale (Mitsuba 3.9.1). The image's size sets
                // the aspect and, with the fov as written, the horizontal field of view.
                let (irradiance, emission, (width, height)) = match irradiance {
                    ir::SpectrumDesc::Texture(t) => {
                        let tex = emitter_tex(t, &mut cx)?;
                        let size = match &tex {
                            Tex::Bitmap(b) => (b.width, b.height),
                            _ => (1, 1),
                        };
                        (tex, Spectrum::constant(*scale as f32), size)
                    }
                    d => (
                        Tex::Uniform(bind_spectrum(d, Role::Reflectance, span, &mut cx)?),
                        Spectrum::d65(*scale as f32),
                        (1, 1),
                    ),
                };
                let aspect = width as f32 / height as f32;
                let fov_x = fov.x_degrees(width as u32, height as u32);
                let m = affine_of(&(recentre * *to_world), span)?;
                let tan_half = (0.5 * fov_x.to_radians()).tan() as f32;
                emitters.push(Emitter::Projector(projector::Projector {
                    position: Vec3::from(m.translation),
                    to_local: m.inverse(),
                    axis: Vec3::from(m.matrix3.z_axis),
                    tan_half,
                    tan_half_y: tan_half / aspect,
                    irradiance,
                    emission,
                }));
            }
            ir::Emitter::Directional {
                direction,
                irradiance,
                span,
            } => {
                let irradiance = bind_spectrum(irradiance, Role::Emission, span, &mut cx)?;
                emitters.push(Emitter::Directional(directional::Directional {
                    direction: direction.as_vec3().normalize(),
                    irradiance,
                    radius: scene_radius,
                }));
            }
            ir::Emitter::Envmap {
                filename,
                scale,
                to_world,
                span,
            } => {
                let (w, h, rgb) =
                    envmap::load_rgb(filename).map_err(|e| Diagnostic::at(span, e))?;
                let m = Mat3::from(affine_of(to_world, span)?.matrix3);
                let mut map = envmap::EnvMap::new(w, h, &rgb, *scale as f32, m)
                    .map_err(|e| Diagnostic::at(span, format!("{}: {e}", filename.display())))?;
                map.radius = scene_radius;
                emitters.push(Emitter::Envmap(Box::new(map)));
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

    let stokes = scene.integrator.is_stokes();
    let polarized = stokes
        || scene
            .shapes
            .iter()
            .any(|s| s.bsdf.as_ref().is_some_and(ir::Bsdf::is_polarizing));
    if polarized {
        for b in &shape_bsdf {
            if !super::polarization::bsdf::has_polarized_model(b) {
                // Named by plugin, not by Debug: a bitmap's Debug prints all its texels.
                let kind = b.describe();
                cx.note(format!(
                    "polarized mode: bsdf {kind} has no polarized model yet: it depolarizes light"
                ));
            }
        }
    }

    let fluorescent = shape_bsdf.iter().any(|b| b.fluorescence().is_some());
    Ok(World {
        fluorescent,
        fluorescence_white: Bsdf::Diffuse {
            reflectance: Tex::constant(1.0),
        },
        polarized,
        stokes,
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
    e.span()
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

/// Does this to_world mirror space (negative determinant)?
fn mirrors(to_world: &Affine3A) -> bool {
    Mat3::from(to_world.matrix3).determinant() < 0.0
}

/// Where a mesh's shading normals come from.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum MeshNormals {
    /// From the file (or the built-in cube): object space, carried by the inverse transpose.
    Given,
    /// Computed on load because the file has none (Mitsuba computes them from the
    /// world-space positions).
    Computed,
    /// None: the face normal shades (face_normals, or a PLY with face normals only).
    Face,
}

/// A mesh's triangles in world space, as Mitsuba 3.9.1 builds them (src/render/mesh.cpp,
/// src/shapes/{obj,ply,serialized}.cpp): positions through to_world, face indices kept,
/// file normals through the inverse transpose, missing normals computed from the
/// world-space positions. Under a mirroring to_world the winding therefore turns inside
/// out while file normals keep their sense, so Mitsuba's geometric normal (the winding's)
/// and its shading normal point to opposite sides; only the shading normal is observable
/// there (BSDFs and area emitters read the shading frame; the geometric normal only picks
/// the side a ray is offset to, which follows the ray). spektral's geometric normal also
/// decides which BSDF samples leave through the surface (path.rs), so for given normals it
/// is put on the shading normal's side: the same image, and no sample is discarded that
/// Mitsuba keeps. With computed or face normals both follow the world-space winding, as in
/// Mitsuba (a mirrored mesh without normals is seen from its other side).
fn push_mesh(
    prims: &mut Vec<Primitive>,
    m: &TriMesh,
    to_world: Affine3A,
    shape: u32,
    flip: bool,
    normals: MeshNormals,
) -> usize {
    let mirror = mirrors(&to_world);
    let normal_matrix = Mat3::from(to_world.matrix3).inverse().transpose();
    let pos: Vec<Vec3> = m
        .positions
        .iter()
        .map(|&p| to_world.transform_point3(p))
        .collect();
    // The stored normals are multiplied by the orientation (as is the winding normal), so a
    // sign on both moves the geometric normal to the other side and keeps the shading one.
    let (ng_sign, n_sign) = match (mirror, normals) {
        (true, MeshNormals::Given) => (-1.0, -1.0),
        (true, MeshNormals::Computed) => (1.0, -1.0),
        _ => (1.0, 1.0),
    };
    let nrm: Vec<Vec3> = m
        .normals
        .iter()
        .map(|&n| (normal_matrix * n).normalize_or_zero() * n_sign)
        .collect();
    let orientation = if flip { -ng_sign } else { ng_sign };
    let use_normals = normals != MeshNormals::Face && nrm.len() == pos.len();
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
            orientation,
            face: face as u32,
        }));
        count += 1;
    }
    count
}

fn bind_bsdf(b: &ir::Bsdf, span: &Span, cx: &mut Cx) -> Result<Bsdf> {
    Ok(match b {
        ir::Bsdf::Fluorescent(f) => Bsdf::Fluorescent(match &**f {
            ir::Fluorescence::File { matrix, .. } => matrix.clone(),
            ir::Fluorescence::Parametric {
                params,
                reflectance,
            } => {
                let r = bind_spectrum(reflectance, Role::Reflectance, span, cx)?;
                std::sync::Arc::new(params.matrix(|l| r.eval_at(l)))
            }
        }),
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
                reflectance: bind_tex(specular_reflectance, Role::Reflectance, span, cx)?,
                transmittance: bind_tex(specular_transmittance, Role::Reflectance, span, cx)?,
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
        ir::Bsdf::Mask { opacity, nested } => Bsdf::Mask {
            opacity: bind_float_tex(opacity, "the mask's opacity", span, cx)?,
            nested: Box::new(bind_bsdf(nested, span, cx)?),
        },
        ir::Bsdf::BumpMap {
            height,
            scale,
            perturb,
            nested,
        } => Bsdf::BumpMap {
            opts: perturb_options(perturb),
            height: bind_float_tex(
                &ir::SpectrumDesc::Texture(height.clone()),
                "the bump map's height",
                span,
                cx,
            )?,
            scale: *scale as f32,
            nested: Box::new(bind_bsdf(nested, span, cx)?),
        },
        ir::Bsdf::NormalMap {
            normalmap,
            perturb,
            nested,
        } => Bsdf::NormalMap {
            opts: perturb_options(perturb),
            normalmap: bind_rgb_tex(normalmap, cx)?,
            nested: Box::new(bind_bsdf(nested, span, cx)?),
        },
        ir::Bsdf::Polarizer {
            theta,
            transmittance,
            polarizing,
        } => Bsdf::Polarizer(super::bsdf::polarizer::Polarizer {
            theta: theta.to_radians() as f32,
            transmittance: bind_tex(transmittance, Role::Reflectance, span, cx)?,
            polarizing: *polarizing,
            u_axis: polarizer_axis(span, cx, "polarizer")?,
        }),
        ir::Bsdf::Retarder {
            theta,
            delta,
            transmittance,
        } => Bsdf::Retarder(super::bsdf::polarizer::Retarder {
            theta: theta.to_radians() as f32,
            delta: delta.to_radians() as f32,
            transmittance: bind_tex(transmittance, Role::Reflectance, span, cx)?,
            u_axis: polarizer_axis(span, cx, "retarder")?,
        }),
        ir::Bsdf::Principled(p) => Bsdf::Principled(Box::new(bind_principled(p, span, cx)?)),
        ir::Bsdf::PrincipledThin(p) => {
            Bsdf::PrincipledThin(Box::new(bind_principled_thin(p, span, cx)?))
        }
        other => bind_rough_bsdf(other, span, cx)?,
    })
}

/// The microfacet distribution's type, roughness textures and sampling switch.
fn bind_microfacet(
    m: &ir::MicrofacetDesc,
    span: &Span,
    cx: &mut Cx,
) -> Result<bsdf::microfacet::TexturedMicrofacet> {
    let kind = match m.distribution {
        ir::MicrofacetKind::Beckmann => bsdf::microfacet::MicrofacetType::Beckmann,
        ir::MicrofacetKind::Ggx => bsdf::microfacet::MicrofacetType::Ggx,
    };
    let (u, v) = match &m.alpha {
        ir::Roughness::Isotropic(a) => (bind_tex(a, Role::Reflectance, span, cx)?, None),
        ir::Roughness::Anisotropic { u, v } => (
            bind_tex(u, Role::Reflectance, span, cx)?,
            Some(bind_tex(v, Role::Reflectance, span, cx)?),
        ),
    };
    Ok(bsdf::microfacet::TexturedMicrofacet {
        kind,
        alpha_u: u,
        alpha_v: v,
        sample_visible: m.sample_visible,
    })
}

/// The mean of a reflectance over 360–830 nm (Mitsuba's `Texture::mean`, which steers
/// plastic's choice between its lobes).
pub(crate) fn mean_reflectance(t: &Tex) -> f32 {
    if let Some(v) = t.is_constant() {
        return v;
    }
    let n = 471;
    (0..n)
        .map(|i| {
            let wl = crate::spectral::Wavelengths {
                lambda: [360.0 + i as f32; 4],
                pdf: [1.0; 4],
            };
            t.eval(glam::Vec2::ZERO, &wl).0[0]
        })
        .sum::<f32>()
        / n as f32
}

fn bind_rough_bsdf(b: &ir::Bsdf, span: &Span, cx: &mut Cx) -> Result<Bsdf> {
    use bsdf::{blend, plastic, roughconductor, roughdielectric, thindielectric};
    Ok(match b {
        ir::Bsdf::RoughConductor {
            microfacet,
            eta,
            k,
            specular_reflectance,
        } => {
            let microfacet = bind_microfacet(microfacet, span, cx)?;
            Bsdf::RoughConductor(Box::new(roughconductor::RoughConductor {
                microfacet,
                eta: bind_spectrum(eta, Role::ComplexIor, span, cx)?,
                k: bind_spectrum(k, Role::ComplexIor, span, cx)?,
                reflectance: bind_tex(specular_reflectance, Role::Reflectance, span, cx)?,
            }))
        }
        ir::Bsdf::RoughDielectric {
            microfacet,
            int_ior,
            ext_ior,
            specular_reflectance,
            specular_transmittance,
        } => {
            let microfacet = bind_microfacet(microfacet, span, cx)?;
            let (eta, dispersion) = bind_eta(int_ior, ext_ior, span, cx)?;
            Bsdf::RoughDielectric(Box::new(roughdielectric::RoughDielectric {
                microfacet,
                eta,
                dispersion,
                reflectance: bind_tex(specular_reflectance, Role::Reflectance, span, cx)?,
                transmittance: bind_tex(specular_transmittance, Role::Reflectance, span, cx)?,
            }))
        }
        ir::Bsdf::ThinDielectric {
            int_ior,
            ext_ior,
            specular_reflectance,
            specular_transmittance,
        } => {
            let (eta, dispersion) = bind_eta(int_ior, ext_ior, span, cx)?;
            Bsdf::ThinDielectric(Box::new(thindielectric::ThinDielectric {
                eta,
                dispersion,
                reflectance: bind_tex(specular_reflectance, Role::Reflectance, span, cx)?,
                transmittance: bind_tex(specular_transmittance, Role::Reflectance, span, cx)?,
            }))
        }
        ir::Bsdf::Plastic {
            microfacet,
            int_ior,
            ext_ior,
            diffuse_reflectance,
            specular_reflectance,
            nonlinear,
        } => {
            let eta = (int_ior / ext_ior) as f32;
            let diffuse = bind_tex(diffuse_reflectance, Role::Reflectance, span, cx)?;
            let specular = bind_tex(specular_reflectance, Role::Reflectance, span, cx)?;
            let (d_mean, s_mean) = (mean_reflectance(&diffuse), mean_reflectance(&specular));
            match microfacet {
                None => Bsdf::Plastic(Box::new(plastic::Plastic::new(
                    eta, diffuse, specular, *nonlinear, d_mean, s_mean,
                ))),
                Some(m) => {
                    let m = bind_microfacet(m, span, cx)?;
                    let alpha = m.alpha_u.is_constant().ok_or_else(|| {
                        Diagnostic::at(span, "roughplastic's alpha must be a number")
                    })?;
                    Bsdf::RoughPlastic(Box::new(plastic::RoughPlastic::new(
                        m.kind,
                        alpha,
                        m.sample_visible,
                        eta,
                        diffuse,
                        specular,
                        *nonlinear,
                        d_mean,
                        s_mean,
                    )))
                }
            }
        }
        ir::Bsdf::Blend {
            weight,
            first,
            second,
        } => Bsdf::Blend(Box::new(blend::Blend {
            weight: bind_float_tex(weight, "the weight of blendbsdf", span, cx)?,
            first: bind_bsdf(first, span, cx)?,
            second: bind_bsdf(second, span, cx)?,
        })),
        ir::Bsdf::Diffuse { .. }
        | ir::Bsdf::Dielectric { .. }
        | ir::Bsdf::Conductor { .. }
        | ir::Bsdf::TwoSided { .. }
        | ir::Bsdf::Mask { .. }
        | ir::Bsdf::BumpMap { .. }
        | ir::Bsdf::NormalMap { .. }
        | ir::Bsdf::Polarizer { .. }
        | ir::Bsdf::Retarder { .. }
        | ir::Bsdf::Fluorescent(_)
        | ir::Bsdf::Principled(_)
        | ir::Bsdf::PrincipledThin(_) => unreachable!("bound by bind_bsdf"),
    })
}

/// A Disney-model parameter: `None` when Mitsuba switches its lobe off (absent or 0).
fn bind_lobe(d: &ir::SpectrumDesc, what: &str, span: &Span, cx: &mut Cx) -> Result<Option<Tex>> {
    if d.lobe_on() {
        Ok(Some(bind_float_tex(d, what, span, cx)?))
    } else {
        Ok(None)
    }
}

fn bind_principled(
    p: &ir::Principled,
    span: &Span,
    cx: &mut Cx,
) -> Result<bsdf::principled::Principled> {
    let spec_trans = bind_lobe(&p.spec_trans, "principled's spec_trans", span, cx)?;
    // Mitsuba nudges the index off 1 when there is transmission (η = 1 cannot refract).
    let eta = match p.ior {
        ir::PrincipledIor::Eta(e) => {
            if spec_trans.is_some() && e == 1.0 {
                1.001
            } else {
                e
            }
        }
        ir::PrincipledIor::Specular(s) => {
            let s = if spec_trans.is_some() && s == 0.0 {
                1e-3
            } else {
                s
            };
            bsdf::principled::eta_from_specular(s)
        }
    } as f32;
    Ok(bsdf::principled::Principled {
        base_color: bind_tex(&p.base_color, Role::Reflectance, span, cx)?,
        roughness: bind_float_tex(&p.roughness, "principled's roughness", span, cx)?,
        anisotropic: bind_lobe(&p.anisotropic, "principled's anisotropic", span, cx)?,
        metallic: bind_lobe(&p.metallic, "principled's metallic", span, cx)?,
        spec_trans,
        spec_tint: bind_lobe(&p.spec_tint, "principled's spec_tint", span, cx)?,
        sheen: bind_lobe(&p.sheen, "principled's sheen", span, cx)?,
        sheen_tint: bind_lobe(&p.sheen_tint, "principled's sheen_tint", span, cx)?,
        flatness: bind_lobe(&p.flatness, "principled's flatness", span, cx)?,
        clearcoat: bind_lobe(&p.clearcoat, "principled's clearcoat", span, cx)?,
        clearcoat_gloss: bind_float_tex(
            &p.clearcoat_gloss,
            "principled's clearcoat_gloss",
            span,
            cx,
        )?,
        eta,
        spec_srate: p.main_specular_sampling_rate as f32,
        clearcoat_srate: p.clearcoat_sampling_rate as f32,
        diff_refl_srate: p.diffuse_reflectance_sampling_rate as f32,
    })
}

fn bind_principled_thin(
    p: &ir::PrincipledThin,
    span: &Span,
    cx: &mut Cx,
) -> Result<bsdf::principledthin::PrincipledThin> {
    Ok(bsdf::principledthin::PrincipledThin {
        base_color: bind_tex(&p.base_color, Role::Reflectance, span, cx)?,
        roughness: bind_float_tex(&p.roughness, "principledthin's roughness", span, cx)?,
        anisotropic: bind_lobe(&p.anisotropic, "principledthin's anisotropic", span, cx)?,
        spec_trans: bind_lobe(&p.spec_trans, "principledthin's spec_trans", span, cx)?,
        spec_tint: bind_lobe(&p.spec_tint, "principledthin's spec_tint", span, cx)?,
        sheen: bind_lobe(&p.sheen, "principledthin's sheen", span, cx)?,
        sheen_tint: bind_lobe(&p.sheen_tint, "principledthin's sheen_tint", span, cx)?,
        flatness: bind_lobe(&p.flatness, "principledthin's flatness", span, cx)?,
        diff_trans: bind_lobe(&p.diff_trans, "principledthin's diff_trans", span, cx)?,
        eta: bind_float_tex(&p.eta, "principledthin's eta", span, cx)?,
        spec_refl_srate: p.specular_reflectance_sampling_rate as f32,
        spec_trans_srate: p.specular_transmittance_sampling_rate as f32,
        diff_refl_srate: p.diffuse_reflectance_sampling_rate as f32,
        diff_trans_srate: p.diffuse_transmittance_sampling_rate as f32,
    })
}

/// The U axis a polarizer or retarder turns about: its rectangle's.
fn polarizer_axis(span: &Span, cx: &Cx, kind: &str) -> Result<Vec3> {
    cx.shape_u.ok_or_else(|| {
        Diagnostic::at(
            span,
            format!("bsdf \"{kind}\" is supported on rectangles only (its axis follows the rectangle's U direction)"),
        )
        .with_hint("put the polarizing sheet on a <shape type=\"rectangle\">")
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
            ir::Ior::PovDispersion { ior, dispersion } => {
                let (i, d) = (*ior, *dispersion);
                Ok(Box::new(move |l| glass::pov_dispersion_n(i, d, l)))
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

/// An emitter's spectrum; with `--illuminant`, that illuminant at the same luminance
/// (Y = ∫ S ȳ dλ over 360–830 nm), so the scene is as bright but lit in another colour.
fn bind_emission(d: &ir::SpectrumDesc, span: &Span, cx: &mut Cx) -> Result<Spectrum> {
    let s = bind_spectrum(d, Role::Emission, span, cx)?;
    let Some(name) = cx.opts.illuminant else {
        return Ok(s);
    };
    let ill = named::illuminant(name)
        .ok_or_else(|| Diagnostic::new(format!("unknown illuminant '{name}'")))?;
    let (y, yi) = (
        crate::spectral::colorimetry::luminance_integral(&s),
        crate::spectral::colorimetry::luminance_integral(&ill),
    );
    cx.note(format!(
        "every emitter re-lit with illuminant {name} at its own luminance"
    ));
    Ok(if yi > 0.0 {
        ill.scaled((y / yi) as f32)
    } else {
        Spectrum::constant(0.0)
    })
}

/// A parameter that may vary over the surface (Mitsuba lets a `<texture>` stand for it).
fn bind_tex(d: &ir::SpectrumDesc, role: Role, span: &Span, cx: &mut Cx) -> Result<Tex> {
    let ir::SpectrumDesc::Texture(t) = d else {
        return Ok(Tex::Uniform(bind_spectrum(d, role, span, cx)?));
    };
    if role != Role::Reflectance {
        return Err(Diagnostic::at(
            t.span(),
            format!("a {} texture cannot be used here", t.plugin()),
        ));
    }
    Ok(match &**t {
        ir::Texture::Bitmap { raw, span, .. } => {
            let b = load_bitmap(t, cx)?;
            if *raw && b.kind == texture::TexelKind::RawRgb {
                return Err(Diagnostic::at(
                    span,
                    "a raw RGB bitmap cannot be read as a spectrum (Mitsuba refuses this too)",
                )
                .with_hint("drop raw=\"true\" so the colours are upsampled, or use a grey image"));
            }
            Tex::Bitmap(b)
        }
        ir::Texture::Checkerboard {
            color0,
            color1,
            to_uv,
            span,
        } => Tex::Checkerboard(std::sync::Arc::new(texture::Checkerboard {
            color0: bind_tex(color0, role, span, cx)?,
            color1: bind_tex(color1, role, span, cx)?,
            to_uv: texture::UvTransform::from_mat3(to_uv),
        })),
        ir::Texture::RawConstant { value, span } => match value {
            ir::RawValue::Float(v) => Tex::constant(*v as f32),
            ir::RawValue::Rgb(_) => {
                return Err(Diagnostic::at(
                    span,
                    "a three-valued rawconstant cannot be read as a spectrum (Mitsuba refuses this too)",
                ));
            }
        },
        ir::Texture::MeshAttribute { name, scale, span } => {
            bind_mesh_attribute(name, *scale, span, false, cx)?
        }
    })
}

/// A texture on an emitter (area radiance, spot texture, projector irradiance): a bitmap,
/// whose upsampled texels Mitsuba 3.9.1 uses as they are (no D65). `--illuminant` does not
/// re-light it.
fn emitter_tex(t: &ir::Texture, cx: &mut Cx) -> Result<Tex> {
    if cx.opts.illuminant.is_some() {
        cx.note(format!(
            "{}: a textured emitter keeps its own colours under --illuminant",
            t.span()
        ));
    }
    match t {
        ir::Texture::Bitmap { .. } => bind_tex(
            &ir::SpectrumDesc::Texture(Box::new(t.clone())),
            Role::Reflectance,
            t.span(),
            cx,
        ),
        other => Err(Diagnostic::at(
            other.span(),
            format!(
                "an emitter cannot take a {} texture in spektral",
                other.plugin()
            ),
        )),
    }
}

/// Binds a `mesh_attribute` texture to the mesh of the shape being bound.
fn bind_mesh_attribute(
    name: &str,
    scale: f64,
    span: &Span,
    scalar: bool,
    cx: &mut Cx,
) -> Result<Tex> {
    let Some(mesh) = cx.shape_mesh.clone() else {
        return Err(Diagnostic::at(
            span,
            format!("mesh_attribute \"{name}\": the shape has no mesh attributes"),
        )
        .with_hint("mesh attributes come from the extra vertex_/face_ properties of a PLY file"));
    };
    let key: MeshAttrKey = (
        std::sync::Arc::as_ptr(&mesh) as usize,
        name.to_string(),
        scale.to_bits(),
    );
    if let Some((_, a)) = cx.mesh_attrs.iter().find(|(k, _)| *k == key) {
        return Ok(Tex::MeshAttribute(a.clone()));
    }
    let Some(attr) = mesh.attributes.iter().find(|a| a.name == name) else {
        let names: Vec<&str> = mesh.attributes.iter().map(|a| a.name.as_str()).collect();
        return Err(
            Diagnostic::at(span, format!("the mesh has no attribute \"{name}\""))
                .with_hint(format!("its attributes: {}", names.join(", "))),
        );
    };
    if attr.dim != 1 && attr.dim != 3 {
        return Err(Diagnostic::at(
            span,
            format!(
                "mesh attribute \"{name}\" has {} components; mesh_attribute reads 1 or 3",
                attr.dim
            ),
        ));
    }
    if scalar && attr.dim != 1 {
        return Err(Diagnostic::at(
            span,
            format!("mesh attribute \"{name}\" has 3 components, but a single number is read here"),
        )
        .with_hint("use a one-component attribute (e.g. face_weight)"));
    }
    let data = if attr.dim == 3 && name.contains("color") {
        // Mitsuba's PLY loader stores colour attributes as upsampling coefficients.
        use rayon::prelude::*;
        attr.data
            .par_chunks_exact(3)
            .flat_map_iter(|c| {
                crate::spectral::jakob_hanika::coefficients(
                    [c[0], c[1], c[2]].map(|v| (v as f64).clamp(0.0, 1.0)),
                )
            })
            .collect()
    } else {
        attr.data.clone()
    };
    let a = std::sync::Arc::new(texture::MeshAttr {
        indices: std::sync::Arc::new(mesh.indices.clone()),
        per_face: attr.per_face,
        dim: attr.dim,
        data,
        scale: scale as f32,
    });
    cx.mesh_attrs.push((key, a.clone()));
    Ok(Tex::MeshAttribute(a))
}

fn perturb_options(p: &ir::Perturb) -> super::bsdf::perturb::Options {
    super::bsdf::perturb::Options {
        flip_invalid_normals: p.flip_invalid_normals,
        use_shadowing_function: p.use_shadowing_function,
    }
}

/// A scalar parameter (Mitsuba's `eval_1`): a float, or a grey or raw texture.
fn bind_float_tex(d: &ir::SpectrumDesc, what: &str, span: &Span, cx: &mut Cx) -> Result<Tex> {
    match d {
        ir::SpectrumDesc::Uniform(v) => Ok(Tex::constant(*v as f32)),
        ir::SpectrumDesc::Texture(t) => match &**t {
            ir::Texture::Bitmap { span, .. } => {
                let b = load_bitmap(t, cx)?;
                if b.kind == texture::TexelKind::Coefficients {
                    return Err(Diagnostic::at(
                        span,
                        format!("{what} reads one number per texel, but this bitmap is an RGB image upsampled to spectra (Mitsuba refuses this too)"),
                    )
                    .with_hint("add <boolean name=\"raw\" value=\"true\"/> (its luminance is used) or use a grey image"));
                }
                Ok(Tex::Bitmap(b))
            }
            ir::Texture::Checkerboard {
                color0,
                color1,
                to_uv,
                span,
            } => Ok(Tex::Checkerboard(std::sync::Arc::new(
                texture::Checkerboard {
                    color0: bind_float_tex(color0, what, span, cx)?,
                    color1: bind_float_tex(color1, what, span, cx)?,
                    to_uv: texture::UvTransform::from_mat3(to_uv),
                },
            ))),
            ir::Texture::RawConstant { value, span } => match value {
                ir::RawValue::Float(v) => Ok(Tex::constant(*v as f32)),
                ir::RawValue::Rgb(_) => Err(Diagnostic::at(
                    span,
                    format!("{what} reads one number, but this rawconstant has three"),
                )),
            },
            ir::Texture::MeshAttribute { name, scale, span } => {
                bind_mesh_attribute(name, *scale, span, true, cx)
            }
        },
        _ => Err(Diagnostic::at(
            span,
            format!("{what} must be a float or a texture"),
        )),
    }
}

/// An RGB triple per point, used as it is (normal maps): a raw bitmap or a rawconstant.
fn bind_rgb_tex(t: &ir::Texture, cx: &mut Cx) -> Result<Tex> {
    match t {
        ir::Texture::Bitmap { raw, span, .. } => {
            if !*raw {
                return Err(Diagnostic::at(
                    span,
                    "a normal map must be read raw: its colours are directions, not sRGB (Mitsuba cannot read an upsampled bitmap as RGB either)",
                )
                .with_hint("add <boolean name=\"raw\" value=\"true\"/>"));
            }
            Ok(Tex::Bitmap(load_bitmap(t, cx)?))
        }
        ir::Texture::RawConstant { value, .. } => Ok(match value {
            ir::RawValue::Rgb(c) => Tex::RawRgb(Vec3::new(c[0] as f32, c[1] as f32, c[2] as f32)),
            ir::RawValue::Float(v) => Tex::RawRgb(Vec3::splat(*v as f32)),
        }),
        ir::Texture::Checkerboard { span, .. } => Err(Diagnostic::at(
            span,
            "a checkerboard cannot serve as a normal map (Mitsuba reads it as a spectrum)",
        )),
        ir::Texture::MeshAttribute { span, .. } => Err(Diagnostic::at(
            span,
            "a mesh_attribute cannot serve as a normal map in spektral",
        )),
    }
}

/// Loads (once per file and settings) the image of a bitmap texture.
fn load_bitmap(t: &ir::Texture, cx: &mut Cx) -> Result<std::sync::Arc<texture::Bitmap>> {
    let ir::Texture::Bitmap {
        path,
        filter,
        wrap,
        raw,
        to_uv,
        span,
    } = t
    else {
        unreachable!("load_bitmap takes bitmaps");
    };
    let key: BitmapKey = (path.clone(), *raw, *filter, *wrap, to_uv.to_cols_array());
    if let Some((_, b)) = cx.bitmaps.iter().find(|(k, _)| *k == key) {
        return Ok(b.clone());
    }
    let img = texture::decode_image(path).map_err(|e| Diagnostic::at(span, e))?;
    if img.width == 0 || img.height == 0 {
        return Err(Diagnostic::at(
            span,
            format!("image '{}' has no pixels", path.display()),
        ));
    }
    let upsample = cx.opts.upsample;
    if upsample == Upsampling::Smits {
        cx.note(format!(
            "{span}: bitmap texels are upsampled with Jakob–Hanika (Smits' basis has no per-texel form)"
        ));
    }
    let b = std::sync::Arc::new(texture::make_bitmap(
        img,
        *raw,
        *filter,
        *wrap,
        texture::UvTransform::from_mat3(to_uv),
        crate::spectral::jakob_hanika::coefficients,
    ));
    cx.bitmaps.push((key, b.clone()));
    Ok(b)
}

fn bind_spectrum(d: &ir::SpectrumDesc, role: Role, span: &Span, cx: &mut Cx) -> Result<Spectrum> {
    let upsample = cx.opts.upsample;
    ir::resolve::spectrum(d, role, upsample, span, &mut |note| cx.note(note))
}
