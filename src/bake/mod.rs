//! Baking procedural textures into bitmaps for `convert` to Mitsuba: Mitsuba has no 3-D
//! procedural textures, so a POV-Ray pigment (a pattern with its colour map, nested
//! patterns, layered textures, an `image_map` with its projection) on a shape becomes a
//! bitmap over the uv Mitsuba gives that shape, each texel the pigment's colour over the
//! surface it maps to (`eval`: the renderer's pattern functions, in the pigment's own
//! space; `footprint`: a texel across a sharp edge of the pattern holds its mean over the
//! texel, so Mitsuba's bilinear lookup keeps the edge where the pattern has it). Spheres, rectangles, disks and cylinders keep their Mitsuba uv; meshes (and
//! boxes, whose Mitsuba cube maps every face onto one square) are written as OBJ files
//! with a uv atlas of one chart per triangle (`surface`).
//!
//! The resolution follows the shape's size on the film: `oversample` texels per film pixel
//! where the surface is nearest the camera (per triangle for meshes), each bitmap side in
//! `min_side..=max_side`, all bitmaps together within `budget` texels (scaled down evenly,
//! with a note, when the film asks for more). Each baked texture's note says what the
//! bitmap costs: its texels per scene unit, the smallest feature it holds (two texels) and
//! the memory Mitsuba takes for it.
//!
//! The pass edits the IR (a texture becomes a `Bitmap`, a mesh an `Obj`) and returns the
//! files, which the caller writes with the XML as one transaction; spektral reads the
//! written XML, bitmaps and atlases back like Mitsuba.

pub mod density;
pub mod encode;
pub mod eval;
pub mod footprint;
pub mod surface;

use crate::diag::{Diagnostic, Span};
use crate::ir::visit::{Item, ItemMut, Role};
use crate::ir::{Scene, Shape, ShapeKind, SpectrumDesc, Texture};
use crate::raster::{TexFilter, TexWrap};
use glam::{DMat3, DMat4, DVec3};
use rayon::prelude::*;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use surface::{Chart, Param, View};

/// How finely to bake.
#[derive(Clone, Debug)]
pub struct BakeOptions {
    /// Texels per film pixel where a surface is nearest the camera.
    pub oversample: f64,
    pub min_side: u32,
    pub max_side: u32,
    /// Texels of all baked bitmaps together.
    pub budget: u64,
}

impl Default for BakeOptions {
    fn default() -> Self {
        BakeOptions {
            oversample: 2.0,
            min_side: 16,
            max_side: 4096,
            budget: 16 << 20,
        }
    }
}

/// One baked bitmap.
#[derive(Clone, Debug)]
pub struct BakedBitmap {
    /// Relative to the output's folder.
    pub file: PathBuf,
    pub width: u32,
    pub height: u32,
    /// Texels per scene unit, least and most over the surface.
    pub texels_per_unit: (f64, f64),
    /// Triangle charts (0 for an analytic shape's own uv).
    pub charts: usize,
}

/// What the pass made: files to write beside the output (relative paths), notes, and the
/// bitmaps' sizes.
#[derive(Clone, Debug, Default)]
pub struct Baked {
    pub files: Vec<(PathBuf, Vec<u8>)>,
    pub notes: Vec<String>,
    pub bitmaps: Vec<BakedBitmap>,
}

/// Where a shape's texels lie.
enum Layout {
    Analytic {
        param: Param,
        to_world: DMat4,
        width: u32,
        height: u32,
        tpu: (f64, f64),
    },
    Atlas(Atlas),
}

/// A mesh's triangles (local corners, optional corner normals) and their charts.
struct Atlas {
    corners: Vec<[DVec3; 3]>,
    normals: Option<Vec<[DVec3; 3]>>,
    to_world: DMat4,
    charts: Vec<Chart>,
    width: u32,
    height: u32,
    tpu: (f64, f64),
}

impl Layout {
    fn size(&self) -> (u32, u32) {
        match self {
            Layout::Analytic { width, height, .. } => (*width, *height),
            Layout::Atlas(a) => (a.width, a.height),
        }
    }
}

/// A shape's surface as the bake sees it.
enum Surface {
    Analytic(Param),
    Mesh {
        corners: Vec<[DVec3; 3]>,
        normals: Option<Vec<[DVec3; 3]>>,
    },
}

fn surface_of(kind: &ShapeKind) -> Option<Surface> {
    Some(match kind {
        ShapeKind::Sphere => Surface::Analytic(Param::Sphere),
        ShapeKind::Rectangle => Surface::Analytic(Param::Rectangle),
        ShapeKind::Disk => Surface::Analytic(Param::Disk),
        ShapeKind::Cylinder => Surface::Analytic(Param::Cylinder),
        ShapeKind::Cube => {
            let m = crate::geometry::mesh::cube();
            let p = |i: u32| m.positions[i as usize].as_dvec3();
            Surface::Mesh {
                corners: m
                    .indices
                    .chunks_exact(3)
                    .map(|t| [p(t[0]), p(t[1]), p(t[2])])
                    .collect(),
                normals: None,
            }
        }
        ShapeKind::Mesh(m) => {
            if m.indices.is_empty()
                || !m.indices.len().is_multiple_of(3)
                || m.indices.iter().any(|&i| i as usize >= m.positions.len())
            {
                return None;
            }
            let p = |i: u32| m.positions[i as usize];
            let smooth = m.normals.len() == m.positions.len();
            let n = |i: u32| m.normals[i as usize];
            Surface::Mesh {
                corners: m
                    .indices
                    .chunks_exact(3)
                    .map(|t| [p(t[0]), p(t[1]), p(t[2])])
                    .collect(),
                normals: smooth.then(|| {
                    m.indices
                        .chunks_exact(3)
                        .map(|t| [n(t[0]), n(t[1]), n(t[2])])
                        .collect()
                }),
            }
        }
        ShapeKind::Csg(piece) => return surface_of(&piece.surface),
        _ => return None,
    })
}

/// The distinct textures of a shape's BSDF that are baked (reflectances only).
fn bakeable_textures(shape: &Shape) -> Vec<Texture> {
    let mut found: Vec<Texture> = Vec::new();
    if let Some(b) = &shape.bsdf {
        b.visit(&mut |i| {
            if let Item::Spectrum(SpectrumDesc::Texture(t), Role::Reflectance) = i {
                if eval::bakeable(t) && !found.contains(t) {
                    found.push((**t).clone());
                }
            }
        });
    }
    // A pattern's entries are baked with it.
    let all = found.clone();
    found.retain(|t| !all.iter().any(|o| o != t && nested_in(t, o)));
    found
}

/// Whether `t` is one of `outer`'s entries, or nested deeper.
fn nested_in(t: &Texture, outer: &Texture) -> bool {
    match outer {
        Texture::Pattern { map, .. } => map.iter().any(|(_, d)| match d {
            SpectrumDesc::Texture(inner) => **inner == *t || nested_in(t, inner),
            _ => false,
        }),
        _ => false,
    }
}

/// Plans a shape's layout at `scale` times the film's density.
fn plan(
    surface: &Surface,
    to_world: &DMat4,
    view: &View,
    opts: &BakeOptions,
    scale: f64,
) -> Option<Layout> {
    let density = |d: f64| opts.oversample * scale * view.pixels_per_unit(d);
    match surface {
        Surface::Analytic(param) => {
            let (lu, lv, centre, radius) = param.extent(to_world);
            if !(lu > 0.0 && lv > 0.0 && lu.is_finite() && lv.is_finite()) {
                return None;
            }
            let d = (view.distance(centre) - radius).max(1e-3 * radius);
            let k = density(d);
            let side = |l: f64| {
                ((l * k).ceil().min(opts.max_side as f64) as u32)
                    .clamp(opts.min_side, opts.max_side)
            };
            let (width, height) = (side(lu), side(lv));
            let tpu = (width as f64 / lu).min(height as f64 / lv);
            let tpu_max = (width as f64 / lu).max(height as f64 / lv);
            Some(Layout::Analytic {
                param: *param,
                to_world: *to_world,
                width,
                height,
                tpu: (tpu, tpu_max),
            })
        }
        Surface::Mesh { corners, normals } => {
            let mut scale_here = 1.0;
            loop {
                let size = |w: &[DVec3; 3]| -> (f64, f64) {
                    let long = (w[1] - w[0])
                        .length()
                        .max((w[2] - w[1]).length())
                        .max((w[0] - w[2]).length());
                    // What the camera cannot see directly gets the smallest chart.
                    if view.outside(w) {
                        return (0.0, long);
                    }
                    let centroid = (w[0] + w[1] + w[2]) / 3.0;
                    let d = w
                        .iter()
                        .chain(std::iter::once(&centroid))
                        .map(|p| view.distance(*p))
                        .fold(f64::INFINITY, f64::min)
                        .max(1e-3 * long);
                    ((long * density(d) * scale_here).ceil(), long)
                };
                let mut refined = Refined::default();
                for (i, c) in corners.iter().enumerate() {
                    let n = normals.as_ref().map(|n| n[i]);
                    refine(*c, n, to_world, &size, 0, &mut refined);
                }
                let (lo, hi) = refined.tpu;
                let sizes = &refined.sizes;
                let area: f64 = sizes
                    .iter()
                    .map(|&s| ((s + 2 * surface::GUTTER) as f64).powi(2))
                    .sum();
                let biggest = sizes.iter().max().copied().unwrap_or(2) + 2 * surface::GUTTER;
                let width = ((area.sqrt() * 1.05).ceil() as u32)
                    .max(biggest)
                    .clamp(opts.min_side, opts.max_side);
                let (charts, height) = surface::pack(sizes, width);
                let height = height.max(opts.min_side);
                if height <= opts.max_side {
                    return Some(Layout::Atlas(Atlas {
                        corners: refined.corners,
                        normals: normals.as_ref().map(|_| refined.normals),
                        to_world: *to_world,
                        charts,
                        width,
                        height,
                        tpu: (if lo.is_finite() { lo } else { 0.0 }, hi),
                    }));
                }
                if sizes.iter().all(|&s| s <= 2) {
                    return None;
                }
                scale_here *= 0.8;
            }
        }
    }
}

/// A mesh's triangles as charted: big triangles split until each chart is at most
/// [`SPLIT_ABOVE`] texels a side, so that what the camera sees of a large triangle (a
/// floor plane's) sets only its own part's resolution.
#[derive(Default)]
struct Refined {
    corners: Vec<[DVec3; 3]>,
    normals: Vec<[DVec3; 3]>,
    sizes: Vec<u32>,
    /// Texels per scene unit, least and most over the visible charts.
    tpu: (f64, f64),
}

const SPLIT_ABOVE: f64 = 64.0;
const MAX_SPLITS: u32 = 6;

fn refine(
    c: [DVec3; 3],
    n: Option<[DVec3; 3]>,
    to_world: &DMat4,
    size: &dyn Fn(&[DVec3; 3]) -> (f64, f64),
    depth: u32,
    out: &mut Refined,
) {
    if out.sizes.is_empty() {
        out.tpu = (f64::INFINITY, 0.0);
    }
    let w = c.map(|p| to_world.transform_point3(p));
    let (s, long) = size(&w);
    if s > SPLIT_ABOVE && depth < MAX_SPLITS {
        // Four triangles through the edges' midpoints, wound as the original.
        let mid = |a: DVec3, b: DVec3| (a + b) * 0.5;
        let m = [mid(c[0], c[1]), mid(c[1], c[2]), mid(c[2], c[0])];
        let nm = n.map(|n| [mid(n[0], n[1]), mid(n[1], n[2]), mid(n[2], n[0])]);
        let parts = [
            (
                [c[0], m[0], m[2]],
                n.zip(nm).map(|(n, k)| [n[0], k[0], k[2]]),
            ),
            (
                [m[0], c[1], m[1]],
                n.zip(nm).map(|(n, k)| [k[0], n[1], k[1]]),
            ),
            (
                [m[2], m[1], c[2]],
                n.zip(nm).map(|(n, k)| [k[2], k[1], n[2]]),
            ),
            ([m[0], m[1], m[2]], nm),
        ];
        for (pc, pn) in parts {
            refine(pc, pn, to_world, size, depth + 1, out);
        }
        return;
    }
    let visible = s > 0.0;
    // A visible triangle gets at least 4 texels a side: sharp pattern edges stay within a
    // texel of where they lie.
    let s = if !visible {
        2.0
    } else if s.is_finite() {
        s.clamp(4.0, 1024.0)
    } else {
        4.0
    };
    if long > 0.0 && visible {
        out.tpu.0 = out.tpu.0.min(s / long);
        out.tpu.1 = out.tpu.1.max(s / long);
    }
    out.corners.push(c);
    out.normals.push(n.unwrap_or([DVec3::ZERO; 3]));
    out.sizes.push(s as u32);
}

/// The texels of `t` over `layout`, rows from the top, each the pigment's mean over its
/// footprint (`footprint`).
fn bake_texels(t: &Texture, layout: &Layout, images: &eval::Images) -> Vec<[f32; 3]> {
    let rgb = |p: DVec3| eval::rgb_at(t, p, images);
    match layout {
        Layout::Analytic {
            param,
            to_world,
            width,
            height,
            ..
        } => {
            let (w, h) = (*width as usize, *height as usize);
            let at =
                |x: f64, y: f64| to_world.transform_point3(param.point(x / w as f64, y / h as f64));
            footprint::texels(w, h, &at, &rgb)
        }
        Layout::Atlas(a) => {
            let cells: Vec<Vec<[f32; 3]>> = a
                .charts
                .par_iter()
                .zip(&a.corners)
                .map(|(chart, c)| {
                    let w = c.map(|p| a.to_world.transform_point3(p));
                    let n = chart.cell() as usize;
                    let at = |x: f64, y: f64| {
                        let (b1, b2) = chart.bary_inside(x, y);
                        w[0] + (w[1] - w[0]) * b1 + (w[2] - w[0]) * b2
                    };
                    footprint::texels(n, n, &at, &rgb)
                })
                .collect();
            let (aw, ah) = (a.width as usize, a.height as usize);
            let mut img = vec![[0.0f32; 3]; aw * ah];
            for (chart, cell) in a.charts.iter().zip(cells) {
                let n = chart.cell() as usize;
                for y in 0..n {
                    let row = (chart.y as usize + y) * aw + chart.x as usize;
                    img[row..row + n].copy_from_slice(&cell[y * n..(y + 1) * n]);
                }
            }
            img
        }
    }
}

/// The atlas's mesh as OBJ text: three corners per triangle, each with its chart uv
/// (written as 1 − v: Mitsuba's OBJ reader flips v by default) and normal if smooth.
fn atlas_obj(a: &Atlas, span: &Span) -> Vec<u8> {
    let mut t = String::new();
    let _ = writeln!(
        t,
        "# mesh with a uv atlas for baked textures, written by spektral (convert), from {span}"
    );
    for c in &a.corners {
        for p in c {
            let _ = writeln!(t, "v {} {} {}", p.x, p.y, p.z);
        }
    }
    for chart in &a.charts {
        for [u, v] in chart.corner_uvs(a.width, a.height) {
            let _ = writeln!(t, "vt {} {}", u, 1.0 - v);
        }
    }
    if let Some(normals) = &a.normals {
        for c in normals {
            for n in c {
                let _ = writeln!(t, "vn {} {} {}", n.x, n.y, n.z);
            }
        }
    }
    for i in 0..a.corners.len() {
        let k = [3 * i + 1, 3 * i + 2, 3 * i + 3];
        if a.normals.is_some() {
            let _ = writeln!(t, "f {0}/{0}/{0} {1}/{1}/{1} {2}/{2}/{2}", k[0], k[1], k[2]);
        } else {
            let _ = writeln!(t, "f {0}/{0} {1}/{1} {2}/{2}", k[0], k[1], k[2]);
        }
    }
    t.into_bytes()
}

fn mib(bytes: f64) -> String {
    if bytes >= (1 << 20) as f64 {
        format!("{:.1} MiB", bytes / (1 << 20) as f64)
    } else {
        format!("{:.0} KiB", (bytes / 1024.0).max(1.0))
    }
}

/// Bakes every pattern and image_map reflectance on the scene's shapes into bitmaps named
/// after `out_path` (`<stem>_bake<K>.png`, meshes `<stem>_bake<K>.obj`), rewriting the IR
/// to read them. Shapes the bake cannot follow keep their textures (the XML writer then
/// writes a pattern's average colour, with its note).
pub fn bake(scene: &mut Scene, out_path: &Path, opts: &BakeOptions) -> Result<Baked, Diagnostic> {
    let view = View::from_sensor(&scene.sensor);
    let stem = out_path
        .file_stem()
        .and_then(|s| s.to_str())
        .filter(|s| !s.is_empty())
        .unwrap_or("scene")
        .to_string();
    let dir = out_path.parent().unwrap_or(Path::new("")).to_path_buf();
    // Which shapes, their surfaces and textures.
    let mut jobs: Vec<(usize, Surface, Vec<Texture>)> = Vec::new();
    for (i, s) in scene.shapes.iter().enumerate() {
        let textures = bakeable_textures(s);
        if textures.is_empty() {
            continue;
        }
        if let Some(surface) = surface_of(&s.kind) {
            jobs.push((i, surface, textures));
        }
    }
    let mut baked = Baked::default();
    if jobs.is_empty() {
        return Ok(baked);
    }
    let mut images = eval::Images::default();
    for (_, _, textures) in &jobs {
        for t in textures {
            images
                .load_for(t)
                .map_err(|e| Diagnostic::at(t.span(), e))?;
        }
    }
    // Plan at the film's density; scale down evenly to fit the budget.
    let plan_all = |scale: f64| -> Vec<Option<Layout>> {
        jobs.iter()
            .map(|(i, surface, _)| plan(surface, &scene.shapes[*i].to_world, &view, opts, scale))
            .collect()
    };
    let total = |layouts: &[Option<Layout>]| -> u64 {
        layouts
            .iter()
            .zip(&jobs)
            .filter_map(|(l, (_, _, t))| {
                l.as_ref().map(|l| {
                    let (w, h) = l.size();
                    w as u64 * h as u64 * t.len() as u64
                })
            })
            .sum()
    };
    let mut layouts = plan_all(1.0);
    let wanted = total(&layouts);
    let mut scale = 1.0;
    while total(&layouts) > opts.budget && scale > 1e-3 {
        scale *= (opts.budget as f64 / total(&layouts) as f64)
            .sqrt()
            .min(0.95);
        layouts = plan_all(scale);
    }
    if scale < 1.0 {
        let span = scene.sensor.span.clone();
        baked.notes.push(format!(
            "{span}: baked textures: the film asks for {wanted} texels, more than the budget of {}; every bitmap is baked at {:.0}% of its resolution ({} texels)",
            opts.budget,
            scale * 100.0,
            total(&layouts)
        ));
    }
    for (k, ((shape_index, _, textures), layout)) in jobs.iter().zip(layouts).enumerate() {
        let shape = &scene.shapes[*shape_index];
        let Some(layout) = layout else {
            continue;
        };
        let (width, height) = layout.size();
        let mut replaced: Vec<(Texture, Texture)> = Vec::new();
        for (n, t) in textures.iter().enumerate() {
            let texels = bake_texels(t, &layout, &images);
            let (bytes, ext) = if encode::fits_png(&texels) {
                (encode::png(width, height, &texels), "png")
            } else {
                (encode::exr(width, height, &texels), "exr")
            };
            let bytes = bytes.map_err(|e| {
                Diagnostic::at(t.span(), format!("cannot encode a baked bitmap: {e}"))
            })?;
            let name = if n == 0 {
                format!("{stem}_bake{k}.{ext}")
            } else {
                format!("{stem}_bake{k}_{n}.{ext}")
            };
            let (tpu, charts, wrap) = match &layout {
                Layout::Analytic { tpu, param, .. } => (
                    *tpu,
                    0,
                    if param.periodic() {
                        TexWrap::Repeat
                    } else {
                        TexWrap::Clamp
                    },
                ),
                Layout::Atlas(a) => (a.tpu, a.charts.len(), TexWrap::Clamp),
            };
            let what = match t {
                Texture::Pattern { pattern, .. } => format!("the `{}` pattern", pattern.name()),
                _ => "the image_map".to_string(),
            };
            let how = if charts > 0 {
                format!("a uv atlas of {charts} triangle charts, ")
            } else {
                String::new()
            };
            baked.notes.push(format!(
                "{}: {what} is baked into {name} ({width}×{height} texels, {how}{:.3} to {:.3} texels per scene unit: features down to {:.3} units; {ext} {} on disk, {} as Mitsuba holds it)",
                t.span(),
                tpu.0,
                tpu.1,
                2.0 / tpu.0,
                mib(bytes.len() as f64),
                mib(width as f64 * height as f64 * 12.0)
            ));
            baked.bitmaps.push(BakedBitmap {
                file: PathBuf::from(&name),
                width,
                height,
                texels_per_unit: tpu,
                charts,
            });
            replaced.push((
                t.clone(),
                Texture::Bitmap {
                    path: dir.join(&name),
                    filter: TexFilter::Bilinear,
                    wrap,
                    raw: false,
                    to_uv: DMat3::IDENTITY,
                    span: t.span().clone(),
                },
            ));
            baked.files.push((PathBuf::from(name), bytes));
        }
        let mesh = match &layout {
            Layout::Atlas(a) => {
                let name = format!("{stem}_bake{k}.obj");
                baked
                    .files
                    .push((PathBuf::from(&name), atlas_obj(a, &shape.span)));
                Some(ShapeKind::Obj {
                    path: dir.join(name),
                    face_normals: a.normals.is_none(),
                    flip_tex_coords: true,
                    mirrored_by_instance: false,
                })
            }
            Layout::Analytic { .. } => None,
        };
        let shape = &mut scene.shapes[*shape_index];
        if let Some(mesh) = mesh {
            match &mut shape.kind {
                ShapeKind::Csg(piece) => *piece.surface = mesh,
                kind => *kind = mesh,
            }
        }
        if let Some(b) = &mut shape.bsdf {
            b.visit_mut(&mut |i| {
                if let ItemMut::Spectrum(d, Role::Reflectance) = i {
                    let new = match &*d {
                        SpectrumDesc::Texture(t) => replaced
                            .iter()
                            .find(|(old, _)| **t == *old)
                            .map(|(_, n)| n.clone()),
                        _ => None,
                    };
                    if let Some(n) = new {
                        *d = SpectrumDesc::Texture(Box::new(n));
                    }
                }
            });
        }
    }
    Ok(baked)
}
