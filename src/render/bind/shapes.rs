//! Shapes: each `ir::Shape` becomes primitives of the one BVH (affine patches, triangles,
//! SDF voxels, curve segments), with its BSDF and, if it emits, its area emitter. Mesh, SDF
//! and curve files that several shapes (instances) use are read once. Also the checks every transform passes.

use super::Cx;
use super::bsdfs::bind_bsdf;
use super::budget::room;
use super::emitters::area_emitter;
use crate::diag::{Diagnostic, Result, Span};
use crate::geometry::{
    AffinePatch, Meshes, PatchKind, Primitive, TriMesh, TriangleRef, csg, curve, implicit, mesh,
    sdfgrid,
};
use crate::ir;
use crate::render::bsdf::Bsdf;
use crate::render::emitter::Emitter;
use crate::render::texture::Tex;
use glam::{Affine3A, DMat4, Mat3, Vec3};
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// What the shapes of a scene become, in scene order.
#[derive(Default)]
pub(super) struct BoundShapes {
    pub prims: Vec<Primitive>,
    /// The vertices the triangles of `prims` refer to.
    pub meshes: Meshes,
    /// Per shape: its BSDF, and the index of its emitter in `emitters`.
    pub bsdfs: Vec<Bsdf>,
    pub emitter: Vec<Option<u32>>,
    /// The area emitters, each with the shape it samples (their tables are filled in
    /// once the BVH holds the primitives: `emitters::sample_by_area`).
    pub emitters: Vec<(Emitter, u32)>,
    pub triangle_count: usize,
}

/// Binds every shape, placed by `recentre · to_world` (the camera at the origin).
pub(super) fn bind_shapes(
    shapes: &[ir::Shape],
    recentre: DMat4,
    cx: &mut Cx,
) -> Result<BoundShapes> {
    let mut out = BoundShapes::default();
    let mut files = SharedFiles::default();
    for (index, shape) in shapes.iter().enumerate() {
        let id = index as u32;
        let to_world = affine_of(&(recentre * shape.to_world), &shape.span)?;
        let (triangles, with_attributes) = geometry(
            shape,
            id,
            to_world,
            recentre,
            &mut files,
            &mut out.prims,
            &mut out.meshes,
        )?;
        out.triangle_count += triangles;
        room(&out.prims, 0, shape)?;
        cx.shape_mesh = with_attributes;
        let bsdf = match (&shape.bsdf, &shape.emitter) {
            (Some(b), _) => bind_bsdf(b, &shape.span, cx)?,
            // Mitsuba: a shape without a BSDF is diffuse 0.5, or black if it emits.
            (None, Some(_)) => Bsdf::Diffuse {
                reflectance: Tex::constant(0.0),
            },
            (None, None) => Bsdf::Diffuse {
                reflectance: Tex::constant(0.5),
            },
        };
        out.bsdfs.push(bsdf);
        match &shape.emitter {
            // Mitsuba's directionalarea emits along the normal only: no camera path meets
            // that direction (Mitsuba's `eval` and direction sampling give 0), so the
            // integrators spektral runs receive nothing from it, as Mitsuba's do.
            Some(ir::Emitter::Area {
                directional: true,
                span,
                ..
            }) => {
                cx.note(format!(
                    "{span}: emitter directionalarea emits only along its shape's normal: path tracing from the camera receives none of its light (as in Mitsuba, whose particle tracer alone renders it)"
                ));
                out.emitter.push(None);
            }
            Some(e) => {
                out.emitter.push(Some(out.emitters.len() as u32));
                out.emitters.push((area_emitter(e, cx)?, id));
            }
            None => out.emitter.push(None),
        }
    }
    // What a shape lends its BSDF and emitter is not the scene emitters' to use.
    cx.shape_mesh = None;
    Ok(out)
}

/// Files that instances of one group share, read once: meshes (with whether the file
/// asks for face normals and whether normals were computed on load) and SDF grids.
#[derive(Default)]
struct SharedFiles {
    meshes: HashMap<MeshFileKey, (Arc<TriMesh>, bool, bool)>,
    sdf: HashMap<PathBuf, Arc<sdfgrid::SdfGrid>>,
    curves: HashMap<(PathBuf, bool), Arc<curve::CurveFile>>,
    /// CSG regions by their IR region: their pieces share one.
    regions: HashMap<*const ir::CsgRegion, Arc<csg::Region>>,
}

/// A mesh file read one way: its loader with the settings that change what it loads, and
/// `face_normals` (which decides whether normals are computed on load).
#[derive(Clone, PartialEq, Eq, Hash)]
enum MeshFileKey {
    Obj {
        path: PathBuf,
        flip_tex_coords: bool,
        face_normals: bool,
    },
    Ply {
        path: PathBuf,
        face_normals: bool,
        flip_tex_coords: bool,
    },
    Serialized {
        path: PathBuf,
        shape_index: u32,
        face_normals: bool,
    },
}

impl MeshFileKey {
    /// The key of a mesh-file shape; `None` for other shapes.
    fn of(kind: &ir::ShapeKind) -> Option<MeshFileKey> {
        Some(match kind {
            ir::ShapeKind::Obj {
                path,
                face_normals,
                flip_tex_coords,
                ..
            } => MeshFileKey::Obj {
                path: path.clone(),
                flip_tex_coords: *flip_tex_coords,
                face_normals: *face_normals,
            },
            ir::ShapeKind::Ply {
                path,
                face_normals,
                flip_tex_coords,
                ..
            } => MeshFileKey::Ply {
                path: path.clone(),
                face_normals: *face_normals,
                flip_tex_coords: *flip_tex_coords,
            },
            ir::ShapeKind::Serialized {
                path,
                shape_index,
                face_normals,
                ..
            } => MeshFileKey::Serialized {
                path: path.clone(),
                shape_index: *shape_index,
                face_normals: *face_normals,
            },
            _ => return None,
        })
    }
}

/// The primitives of one shape on its own (a sensor's surface: an irradiance meter's
/// shape, a distant sensor's target), placed by `recentre · to_world`.
pub(super) fn shape_primitives(
    shape: &ir::Shape,
    recentre: DMat4,
) -> Result<(Vec<Primitive>, Meshes)> {
    let to_world = affine_of(&(recentre * shape.to_world), &shape.span)?;
    let mut prims = Vec::new();
    let mut meshes = Meshes::default();
    geometry(
        shape,
        0,
        to_world,
        recentre,
        &mut SharedFiles::default(),
        &mut prims,
        &mut meshes,
    )?;
    Ok((prims, meshes))
}

/// A shape's primitives, pushed onto `prims`: the number of triangles, and the mesh when
/// it carries attributes (for `mesh_attribute` textures).
fn geometry(
    shape: &ir::Shape,
    id: u32,
    to_world: Affine3A,
    recentre: DMat4,
    files: &mut SharedFiles,
    prims: &mut Vec<Primitive>,
    meshes: &mut Meshes,
) -> Result<(usize, Option<Arc<TriMesh>>)> {
    let mut triangles = 0;
    let located = |e: String| Diagnostic::at(&shape.span, e);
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
            triangles += push_mesh(
                prims,
                meshes,
                &mesh::cube(),
                to_world,
                id,
                shape.flip_normals,
                MeshNormals::Given,
            )
            .map_err(located)?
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
            room(prims, m.indices.len() / 3, shape)?;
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
            triangles += push_mesh(
                prims,
                meshes,
                &tri,
                to_world,
                id,
                shape.flip_normals,
                MeshNormals::Given,
            )
            .map_err(located)?;
        }
        ir::ShapeKind::HeightField(hf) => {
            let tri = super::heightfield::mesh(hf).map_err(|e| {
                located(e).with_hint(
                    "a height field is an image (or function grid) of 2×2 to 16 M points",
                )
            })?;
            room(prims, tri.indices.len() / 3, shape)?;
            triangles += push_mesh(
                prims,
                meshes,
                &tri,
                to_world,
                id,
                shape.flip_normals,
                MeshNormals::Given,
            )
            .map_err(located)?;
        }
        ir::ShapeKind::SdfGrid { path, smooth } => {
            sdf_voxels(shape, path, *smooth, id, recentre, files, prims)?
        }
        ir::ShapeKind::Curve {
            path,
            bspline,
            points_to_world,
        } => curves(
            shape,
            path,
            *bspline,
            *points_to_world,
            id,
            recentre,
            files,
            prims,
        )?,
        ir::ShapeKind::Ellipsoids {
            path,
            scale_factor,
            extent,
            points_to_world,
        } => super::ellipsoids::push(
            shape,
            path,
            *scale_factor,
            *extent,
            *points_to_world,
            recentre * shape.to_world,
            id,
            prims,
        )?,
        ir::ShapeKind::Implicit(imp) => prims.push(implicit_prim(shape, imp, id, recentre)?),
        ir::ShapeKind::Cylinder => prims.push(Primitive::Patch(Box::new(AffinePatch::new(
            PatchKind::Cylinder,
            to_world,
            id,
            shape.flip_normals,
        )))),
        ir::ShapeKind::Csg(piece) => {
            return csg_piece(shape, piece, id, to_world, recentre, files, prims, meshes);
        }
        ir::ShapeKind::Obj { face_normals, .. }
        | ir::ShapeKind::Ply { face_normals, .. }
        | ir::ShapeKind::Serialized { face_normals, .. } => {
            return mesh_file(shape, *face_normals, id, to_world, files, prims, meshes);
        }
    }
    Ok((triangles, None))
}

/// The triangles of a mesh-file shape (OBJ, PLY, serialized), its file read once for all
/// shapes that use it the same way.
fn mesh_file(
    shape: &ir::Shape,
    face_normals: bool,
    id: u32,
    to_world: Affine3A,
    files: &mut SharedFiles,
    prims: &mut Vec<Primitive>,
    meshes: &mut Meshes,
) -> Result<(usize, Option<Arc<TriMesh>>)> {
    // Instances of one group share the file: read it once.
    let key = MeshFileKey::of(&shape.kind).expect("a mesh-file shape");
    let (m, file_face_normals, computed) = match files.meshes.get(&key) {
        Some(v) => v.clone(),
        None => {
            let (mut m, f) = load_shape_mesh(&shape.kind)
                .expect("a mesh-file shape")
                .map_err(|e| Diagnostic::at(&shape.span, e))?;
            let computed = m.normals.is_empty() && !(face_normals || f);
            if computed {
                m.compute_vertex_normals();
            }
            let v = (Arc::new(m), f, computed);
            files.meshes.insert(key, v.clone());
            v
        }
    };
    let normals = if face_normals || file_face_normals {
        MeshNormals::Face
    } else if computed {
        MeshNormals::Computed
    } else {
        MeshNormals::Given
    };
    room(prims, m.indices.len() / 3, shape)?;
    // Winding normals of a mesh a mirroring instance placed keep the group's side
    // (format/mitsuba/shape.rs, `mirrored_by_instance`): turned back here.
    let turned = normals != MeshNormals::Given && shape.kind.mirrored_by_instance();
    let triangles = push_mesh(
        prims,
        meshes,
        &m,
        to_world,
        id,
        shape.flip_normals ^ turned,
        normals,
    )
    .map_err(|e| Diagnostic::at(&shape.span, e))?;
    Ok((triangles, (!m.attributes.is_empty()).then_some(m)))
}

/// A CSG piece: its surface's primitives, each kept where it bounds the region (one
/// runtime region for all pieces of an IR region).
#[allow(clippy::too_many_arguments)]
fn csg_piece(
    shape: &ir::Shape,
    piece: &ir::CsgPiece,
    id: u32,
    to_world: Affine3A,
    recentre: DMat4,
    files: &mut SharedFiles,
    prims: &mut Vec<Primitive>,
    meshes: &mut Meshes,
) -> Result<(usize, Option<Arc<TriMesh>>)> {
    let key = Arc::as_ptr(&piece.region);
    let region = match files.regions.get(&key) {
        Some(r) => r.clone(),
        None => {
            let r = Arc::new(
                super::csg::region(&piece.region, recentre)
                    .map_err(|e| Diagnostic::at(&shape.span, e))?,
            );
            files.regions.insert(key, r.clone());
            r
        }
    };
    if piece.solid as usize >= region.solid_count() {
        return Err(Diagnostic::at(
            &shape.span,
            "a CSG piece names a solid its region does not have",
        ));
    }
    let surface = ir::Shape {
        kind: (*piece.surface).clone(),
        to_world: shape.to_world,
        flip_normals: shape.flip_normals,
        bsdf: None,
        emitter: None,
        media: ir::ShapeMedia::default(),
        no_shadow: false,
        id: None,
        span: shape.span.clone(),
    };
    let mut inner = Vec::new();
    let (triangles, _) = geometry(&surface, id, to_world, recentre, files, &mut inner, meshes)?;
    for p in inner {
        if let Some(c) = csg::CsgPiece::new(p, region.clone(), piece.solid, meshes) {
            prims.push(Primitive::Csg(Box::new(c)));
        }
    }
    Ok((triangles, None))
}

/// The runtime surface and clip regions of an implicit shape.
pub(super) fn implicit_parts(imp: &ir::Implicit) -> (implicit::Surface, Vec<implicit::Region>) {
    let surface = match &imp.surface {
        ir::ImplicitSurface::Polynomial { terms } => implicit::Surface::Polynomial {
            terms: terms.clone(),
        },
        &ir::ImplicitSurface::Superellipsoid { e, n } => implicit::Surface::Superellipsoid { e, n },
        ir::ImplicitSurface::Blob {
            threshold,
            components,
        } => implicit::Surface::Blob(implicit::Blob::new(
            *threshold,
            components
                .iter()
                .map(|c| (c.strength, c.length, glam::DAffine3::from_mat4(c.to_unit)))
                .collect(),
        )),
        ir::ImplicitSurface::Function {
            function,
            threshold,
            max_gradient,
            accuracy,
            container,
            open,
        } => implicit::Surface::Field(Box::new(crate::geometry::isosurface::Isosurface {
            field: Arc::new(FunctionField(function.clone())),
            threshold: *threshold,
            max_gradient: *max_gradient,
            accuracy: *accuracy,
            cap: (!open).then(|| region(container)),
        })),
        ir::ImplicitSurface::Julia(j) => julia(j),
    };
    let regions = imp.clips.iter().map(region).collect();
    (surface, regions)
}

/// The runtime julia fractal of its IR description.
fn julia(j: &ir::JuliaFractal) -> implicit::Surface {
    use crate::geometry::julia::{Algebra, Julia, Power};
    let fractal = Julia::new(
        j.c,
        if j.hypercomplex {
            Algebra::Hypercomplex
        } else {
            Algebra::Quaternion
        },
        if j.cube { Power::Cube } else { Power::Sqr },
        j.max_iteration,
        j.precision,
        j.slice,
        j.slice_distance,
        glam::DAffine3::from_mat4(j.to_fractal),
    );
    implicit::Surface::Julia(Box::new(fractal))
}

/// An IR function tree as the isosurface's field.
#[derive(Debug)]
struct FunctionField(Arc<crate::pattern::function::Function>);

impl crate::geometry::isosurface::ScalarField for FunctionField {
    fn value(&self, p: glam::DVec3) -> f64 {
        self.0.at(p)
    }
}

fn region(c: &ir::Clip) -> implicit::Region {
    implicit::Region {
        shape: match c.kind {
            ir::ClipKind::Cube => implicit::RegionShape::Cube,
            ir::ClipKind::Sphere => implicit::RegionShape::Sphere,
            ir::ClipKind::HalfSpace => implicit::RegionShape::HalfSpace,
        },
        to_region: glam::DAffine3::from_mat4(c.to_clip),
    }
}

/// An implicit surface as one primitive, solved in f64 in its local space.
fn implicit_prim(
    shape: &ir::Shape,
    imp: &ir::Implicit,
    id: u32,
    recentre: DMat4,
) -> Result<Primitive> {
    let (surface, regions) = implicit_parts(imp);
    let to_world = glam::DAffine3::from_mat4(recentre * shape.to_world);
    let p = implicit::ImplicitPrim::new(surface, regions, to_world, id, shape.flip_normals)
        .map_err(|e| Diagnostic::at(&shape.span, e))?;
    Ok(Primitive::Implicit(Box::new(p)))
}

/// An SDF grid's occupied voxels, each a primitive of the BVH.
fn sdf_voxels(
    shape: &ir::Shape,
    path: &Path,
    smooth: bool,
    id: u32,
    recentre: DMat4,
    files: &mut SharedFiles,
    prims: &mut Vec<Primitive>,
) -> Result<()> {
    // Instances of one group share the grid: read it once.
    let grid = match files.sdf.get(path) {
        Some(g) => Arc::clone(g),
        None => {
            let g = sdfgrid::load_vol(path).map_err(|e| Diagnostic::at(&shape.span, e))?;
            let g = Arc::new(g);
            files.sdf.insert(path.to_path_buf(), g.clone());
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
    let sdf = Arc::new(sdfgrid::SdfShape::new(
        grid,
        glam::DAffine3::from_mat4(recentre * shape.to_world),
        smooth,
        id,
    ));
    prims.extend(voxels.into_iter().map(|corner| {
        Primitive::SdfVoxel(Box::new(sdfgrid::SdfVoxel {
            sdf: sdf.clone(),
            corner,
        }))
    }));
    Ok(())
}

/// A curve shape's segments, each a primitive of the BVH (a B-spline segment in pieces).
#[allow(clippy::too_many_arguments)]
fn curves(
    shape: &ir::Shape,
    path: &Path,
    bspline: bool,
    points_to_world: DMat4,
    id: u32,
    recentre: DMat4,
    files: &mut SharedFiles,
    prims: &mut Vec<Primitive>,
) -> Result<()> {
    let basis = if bspline {
        curve::Basis::BSpline
    } else {
        curve::Basis::Linear
    };
    let key = (path.to_path_buf(), bspline);
    let file = match files.curves.get(&key) {
        Some(f) => Arc::clone(f),
        None => {
            let bytes = crate::files::read_capped(path, mesh::MAX_MESH_FILE_BYTES, "curve file")
                .map_err(|e| Diagnostic::at(&shape.span, e))?;
            let f = curve::parse(&bytes, basis).map_err(|e| {
                let at = Span::new(Arc::new(path.to_path_buf()), e.line, e.col);
                Diagnostic::at(&at, format!("{} file: {}", basis.plugin(), e.message))
                    .with_hint(e.hint)
            })?;
            let f = Arc::new(f);
            files.curves.insert(key, f.clone());
            f
        }
    };
    // The tubes are round whatever the shape's to_world (it moves the points only); an
    // instance's placement moves and scales them whole, which stays a tube only if it is a
    // rotation and a uniform scale.
    let place = recentre * shape.to_world;
    let lin = glam::DMat3::from_mat4(place);
    let scale = lin.x_axis.length();
    let similar = [lin.x_axis, lin.y_axis, lin.z_axis]
        .iter()
        .all(|c| ((c.length() - scale) / scale).abs() < 1e-6)
        && (lin.x_axis.dot(lin.y_axis).abs()
            + lin.x_axis.dot(lin.z_axis).abs()
            + lin.y_axis.dot(lin.z_axis).abs())
            < 1e-6 * scale * scale;
    if !similar {
        return Err(Diagnostic::at(
            &shape.span,
            format!("a {} placed by an instance that scales it unevenly or shears it (its tubes would no longer be round)", basis.plugin()),
        )
        .with_hint("give the instance a uniform scale, or move the control points instead"));
    }
    if !points_to_world.is_finite() {
        return Err(Diagnostic::at(
            &shape.span,
            "the curve's to_world has a NaN or infinite entry",
        ));
    }
    let set = Arc::new(curve::CurveSet::new(
        &file,
        basis,
        |p| place.transform_point3(points_to_world.transform_point3(p)),
        scale,
        id,
    ));
    prims.extend(set.primitives().into_iter().map(Primitive::Curve));
    Ok(())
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
        ir::ShapeKind::Ply {
            path,
            flip_tex_coords,
            ..
        } => crate::geometry::ply::load_ply(path).map(|mut m| {
            if *flip_tex_coords {
                m.uvs.iter_mut().for_each(|uv| uv.y = 1.0 - uv.y);
            }
            (m, false)
        }),
        ir::ShapeKind::Serialized {
            path, shape_index, ..
        } => crate::geometry::serialized::load_serialized(path, *shape_index)
            .map(|s| (s.mesh, s.face_normals)),
        _ => return None,
    })
}

pub(super) fn affine_of(m: &DMat4, span: &Span) -> Result<Affine3A> {
    let f = m.as_mat4();
    if !f.is_finite() {
        return Err(
            Diagnostic::at(span, "transform has a NaN or infinite entry").with_hint(
                "spektral computes in 32-bit floats: keep positions, scales and rotations below 3.4e38 and free of 0/0",
            ),
        );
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
    meshes: &mut Meshes,
    m: &TriMesh,
    to_world: Affine3A,
    shape: u32,
    flip: bool,
    normals: MeshNormals,
) -> std::result::Result<usize, String> {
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
    let orientation = if flip { -ng_sign } else { ng_sign };
    let use_normals = normals != MeshNormals::Face && m.normals.len() == pos.len();
    let nrm: Vec<Vec3> = if use_normals {
        m.normals
            .iter()
            .map(|&n| (normal_matrix * n).normalize_or_zero() * n_sign)
            .collect()
    } else {
        Vec::new()
    };
    let uvs = if m.uvs.len() == pos.len() {
        m.uvs.clone()
    } else {
        Vec::new()
    };
    let (mesh, base) = meshes.add(pos, nrm, uvs, shape, orientation)?;
    let before = prims.len();
    for (face, t) in m.indices.chunks_exact(3).enumerate() {
        let v = [t[0], t[1], t[2]].map(|i| base + i);
        let p = v.map(|i| meshes.position(i));
        if (p[1] - p[0]).cross(p[2] - p[0]).length_squared() == 0.0 {
            continue; // zero-area triangles can neither be hit nor sampled
        }
        prims.push(Primitive::Triangle(TriangleRef {
            v,
            mesh,
            face: face as u32,
        }));
    }
    Ok(prims.len() - before)
}
