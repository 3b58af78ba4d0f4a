//! Parse-time questions about declared objects: `min_extent(O)` and `max_extent(O)`, the
//! corners of an object's bounding box, and `trace(O, …)` (`trace.rs`), which scenes use to place things (text centred
//! on a block, a row of objects side by side) while the language still runs.
//!
//! The grammar evaluates as it reads, so the answer is needed before the scene is lowered.
//! A probe keeps a second `Lowerer` beside the interpreter, fed the declarations emitted so
//! far, and lowers the one object asked about exactly as the scene will be lowered (text
//! laid out from its font, prisms swept, CSG regions built); the box is that of its IR
//! shapes, mapped back into POV's left-handed space. Its warnings are dropped: the real
//! lowering repeats them where the object is used.

use super::PovOptions;
use super::ast::{Item, Pos};
use super::eval::{Ctx, Lowerer, Value};
use super::flatten::Out;
use super::source::Sources;
use super::trace::{ShapeTracer, TracedShapes, flip_z};
use crate::diag::{Result, Span};
use crate::ir;
use glam::{DMat4, DVec3};
use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::Arc;

/// A probe's lowering stops at errors like the scene's (no construct is skipped).
static PROBE_OPTIONS: PovOptions = PovOptions {
    skip_unsupported: false,
    library_paths: Vec::new(),
    tracer: None,
};

pub struct Probe {
    lowerer: Lowerer<'static>,
    /// How many of the interpreter's items the lowerer has seen.
    fed: usize,
    /// The sources as of the last question (rebuilt when a file was added since).
    ctx: Option<(usize, Ctx)>,
    /// Boxes asked for before, by declared name (a declaration never changes).
    boxes: HashMap<String, (DVec3, DVec3)>,
    /// Objects prepared for `trace`, by declared name.
    traced: HashMap<String, Box<dyn TracedShapes>>,
}

impl Probe {
    /// The probe in `slot`, made for the scene's main file when first asked.
    pub fn of<'a>(slot: &'a mut Option<Box<Probe>>, src: &Sources) -> &'a mut Probe {
        slot.get_or_insert_with(|| {
            let main = src
                .files
                .first()
                .map_or_else(std::path::PathBuf::new, |f| f.path.to_path_buf());
            Box::new(Probe::new(main))
        })
    }

    pub fn new(file: PathBuf) -> Probe {
        let root = Span::new(Arc::new(file), 1, 1);
        Probe {
            lowerer: Lowerer::new(&PROBE_OPTIONS, false, root),
            fed: 0,
            ctx: None,
            boxes: HashMap::new(),
            traced: HashMap::new(),
        }
    }

    /// The IR shapes of the object declared as `name`, lowered from the declarations
    /// among `items` as the scene will lower them; `pos` locates errors.
    fn shapes_of(
        &mut self,
        items: &[Item],
        src: &Sources,
        name: &str,
        pos: Pos,
    ) -> Result<(Ctx, Vec<ir::Shape>)> {
        let ctx = self.fed_ctx(items, src);
        let obj = match self.lowerer.lookup(name) {
            Some(Value::Object(o)) => o.clone(),
            Some(Value::Failed(d)) => return Err((**d).clone()),
            _ => {
                return Err(ctx
                    .src
                    .err(pos, format!("`{name}` is not a declared object")));
            }
        };
        let mut out = Out {
            shapes: Vec::new(),
            emitters: Vec::new(),
            camera: DVec3::ZERO,
            target: DVec3::Z,
        };
        self.lowerer
            .flatten(&obj, DMat4::IDENTITY, None, None, &mut out)?;
        self.lowerer.warnings.clear();
        Ok((ctx, out.shapes))
    }

    /// The context of the sources read so far, with the lowerer fed every declaration
    /// among `items` (warnings dropped: the scene's lowering repeats them).
    fn fed_ctx(&mut self, items: &[Item], src: &Sources) -> Ctx {
        let ctx = match &self.ctx {
            Some((n, c)) if *n == src.files.len() => c.clone(),
            _ => {
                let file = src
                    .files
                    .first()
                    .map_or_else(|| Arc::new(PathBuf::new()), |f| f.path.clone());
                let c = Ctx {
                    file,
                    src: Arc::new(src.clone()),
                };
                self.ctx = Some((src.files.len(), c.clone()));
                c
            }
        };
        for item in &items[self.fed.min(items.len())..] {
            if let Item::Declare { .. } = item {
                // A failed declaration is stored as failed and reported where it is used.
                let _ = self.lowerer.item(&ctx, item);
            }
        }
        self.fed = items.len();
        self.lowerer.warnings.clear();
        ctx
    }

    /// A pigment block lowered as the scene lowers pigments, with the warnings its
    /// lowering gave (the block is used only here, so they are its own).
    pub(super) fn pigment(
        &mut self,
        items: &[Item],
        src: &Sources,
        block: &super::ast::Block,
    ) -> Result<(super::pigment::Pig, Vec<crate::diag::Diagnostic>)> {
        let ctx = self.fed_ctx(items, src);
        let pig = self.lowerer.pigment(&ctx, block, None)?;
        Ok((pig, std::mem::take(&mut self.lowerer.warnings)))
    }

    /// `trace(name, start, dir)` in POV space: the first hit's point and normal, or `None`.
    /// The object's geometry is built once per name (a declaration never changes).
    #[allow(clippy::too_many_arguments)]
    pub fn trace(
        &mut self,
        items: &[Item],
        src: &Sources,
        name: &str,
        pos: Pos,
        tracer: &dyn ShapeTracer,
        start: DVec3,
        dir: DVec3,
    ) -> Result<Option<(DVec3, DVec3)>> {
        if !self.traced.contains_key(name) {
            let (ctx, shapes) = self.shapes_of(items, src, name, pos)?;
            let traced = tracer.prepare(&shapes).map_err(|e| {
                ctx.src
                    .err(pos, format!("cannot trace `{name}`: {}", e.message))
            })?;
            self.traced.insert(name.to_string(), traced);
        }
        let traced = &self.traced[name];
        Ok(traced
            .first_hit(flip_z(start), flip_z(dir))
            .map(|(p, n)| (flip_z(p), flip_z(n))))
    }

    /// The POV-space bounding box (min, max) of the object declared as `name`, lowered
    /// from the declarations among `items`; `pos` locates errors.
    pub fn bounding_box(
        &mut self,
        items: &[Item],
        src: &Sources,
        name: &str,
        pos: Pos,
    ) -> Result<(DVec3, DVec3)> {
        if let Some(b) = self.boxes.get(name) {
            return Ok(*b);
        }
        let (ctx, shapes) = self.shapes_of(items, src, name, pos)?;
        let mut lo = DVec3::splat(f64::INFINITY);
        let mut hi = DVec3::splat(f64::NEG_INFINITY);
        for s in &shapes {
            let Some((a, b)) = shape_box(s) else {
                return Err(ctx
                    .src
                    .err(pos, format!("the bounding box of `{name}` is not known to spektral"))
                    .with_hint("min_extent and max_extent take objects made of spheres, boxes, cylinders, cones, tori, discs, meshes, text, prisms, lathes and their CSG"));
            };
            lo = lo.min(a);
            hi = hi.max(b);
        }
        if !(lo.is_finite() && hi.is_finite()) {
            // An object without geometry (a light, the text " "): an empty box at the origin.
            lo = DVec3::ZERO;
            hi = DVec3::ZERO;
        }
        // Back to POV's left-handed space: z negated.
        let bx = (DVec3::new(lo.x, lo.y, -hi.z), DVec3::new(hi.x, hi.y, -lo.z));
        self.boxes.insert(name.to_string(), bx);
        Ok(bx)
    }
}

/// A shape's world box (right-handed), from the corners of its local box or its vertices.
fn shape_box(s: &ir::Shape) -> Option<(DVec3, DVec3)> {
    kind_box(&s.kind, &s.to_world)
}

/// The box of a local box's corners under `m`.
fn corners(m: &DMat4, lo: DVec3, hi: DVec3) -> (DVec3, DVec3) {
    let mut a = DVec3::splat(f64::INFINITY);
    let mut b = DVec3::splat(f64::NEG_INFINITY);
    for k in 0..8 {
        let c = DVec3::new(
            if k & 1 == 0 { lo.x } else { hi.x },
            if k & 2 == 0 { lo.y } else { hi.y },
            if k & 4 == 0 { lo.z } else { hi.z },
        );
        let w = m.transform_point3(c);
        a = a.min(w);
        b = b.max(w);
    }
    (a, b)
}

/// `None`: no finite box is known (an unclipped polynomial, a half-space).
fn kind_box(kind: &ir::ShapeKind, m: &DMat4) -> Option<(DVec3, DVec3)> {
    let unit = (-DVec3::ONE, DVec3::ONE);
    match kind {
        ir::ShapeKind::Sphere | ir::ShapeKind::Cube => Some(corners(m, unit.0, unit.1)),
        ir::ShapeKind::Rectangle | ir::ShapeKind::Disk => Some(corners(
            m,
            DVec3::new(-1.0, -1.0, 0.0),
            DVec3::new(1.0, 1.0, 0.0),
        )),
        ir::ShapeKind::Cylinder => Some(corners(
            m,
            DVec3::new(-1.0, -1.0, 0.0),
            DVec3::new(1.0, 1.0, 1.0),
        )),
        ir::ShapeKind::Mesh(mesh) => {
            let mut a = DVec3::splat(f64::INFINITY);
            let mut b = DVec3::splat(f64::NEG_INFINITY);
            for &p in &mesh.positions {
                let w = m.transform_point3(p);
                a = a.min(w);
                b = b.max(w);
            }
            // A mesh without triangles (the text " ") adds nothing.
            Some((a, b))
        }
        ir::ShapeKind::Implicit(imp) => {
            // The surface's own bound, as POV-Ray's (which `clipped_by` does not shrink;
            // its superellipsoid box is 1e-4 larger than the unit cube); an unbounded
            // polynomial is bounded by its spheres and boxes.
            let bx = match &imp.surface {
                ir::ImplicitSurface::Superellipsoid { .. } => {
                    let r = DVec3::splat(1.0 + 1e-4);
                    Some(corners(m, -r, r))
                }
                ir::ImplicitSurface::Blob { components, .. } => {
                    let mut a = DVec3::splat(f64::INFINITY);
                    let mut b = DVec3::splat(f64::NEG_INFINITY);
                    for c in components {
                        let (lo, hi) = corners(
                            &(*m * c.to_unit.inverse()),
                            DVec3::new(-1.0, -1.0, -1.0),
                            DVec3::new(1.0, 1.0, c.length + 1.0),
                        );
                        a = a.min(lo);
                        b = b.max(hi);
                    }
                    Some((a, b))
                }
                // The bounding sphere's box (POV-Ray's box for the fractal).
                ir::ImplicitSurface::Julia(j) => {
                    let r = crate::geometry::julia::bounding_radius(j.hypercomplex, j.c);
                    let r = DVec3::splat(r);
                    Some(corners(&(*m * j.to_fractal.inverse()), -r, r))
                }
                // An isosurface's container is among its clips: the box comes from them.
                ir::ImplicitSurface::Polynomial { .. } | ir::ImplicitSurface::Function { .. } => {
                    None
                }
            };
            if bx.is_some() {
                return bx;
            }
            let mut bx: Option<(DVec3, DVec3)> = None;
            for c in &imp.clips {
                if c.kind == ir::ClipKind::HalfSpace {
                    continue;
                }
                let (lo, hi) = corners(&(*m * c.to_clip.inverse()), unit.0, unit.1);
                bx = Some(match bx {
                    Some((a, b)) => (a.max(lo), b.min(hi)),
                    None => (lo, hi),
                });
            }
            bx
        }
        // A piece of a CSG region lies on its member's surface: that surface's box holds it.
        ir::ShapeKind::Csg(piece) => kind_box(&piece.surface, m),
        _ => None,
    }
}
