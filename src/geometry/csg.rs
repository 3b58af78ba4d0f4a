//! Ray–CSG: a surface of a solid kept only where it bounds a boolean region of solids
//! (POV-Ray's difference, intersection, merge, inverse, clipped_by; the IR's `ir/csg.rs`
//! states the rule).
//!
//! Each piece is an ordinary primitive (a triangle, a patch, an implicit surface) in the BVH
//! with its region beside it. Its crossings along a ray are walked in order and the first
//! one the region keeps is the hit: a rejected crossing lets the ray go on to the next root
//! of the same surface, and, since the piece reports no hit, the traversal to the next
//! primitive, for closest-hit and shadow rays alike. Scenes without CSG never meet this
//! code (one more arm in the primitive match).

use super::implicit::{Region as Clip, Surface};
use super::meshes::Meshes;
use super::primitive::{PatchKind, Primitive};
use super::{AreaSample, Ray, SurfaceHit};
use glam::{DAffine3, DVec3, Vec2, Vec3};
use std::sync::Arc;

/// A solid's inside, in its own space.
#[derive(Clone, Debug)]
pub enum SolidShape {
    /// |p| ≤ 1
    Sphere,
    /// [-1, 1]³
    Cube,
    /// z ≤ 0
    HalfSpace,
    /// 0 ≤ z ≤ 1, x² + y² ≤ (r0 + (r1 − r0)·z)²
    Frustum { r0: f64, r1: f64 },
    /// f ≤ 0 where every clip holds the point.
    Implicit { surface: Surface, clips: Vec<Clip> },
    /// A closed mesh (triangles in the solid's space): inside by the parity of crossings.
    Mesh { triangles: Vec<[DVec3; 3]> },
    /// Nothing inside.
    Empty,
}

#[derive(Clone, Debug)]
pub struct Solid {
    pub shape: SolidShape,
    /// World point → the solid's space.
    pub to_local: DAffine3,
}

/// A direction no mesh edge or face is likely aligned with (the parity test's ray).
const PARITY_DIR: DVec3 = DVec3::new(0.5773502691896258, 0.5773502691896257, 0.5773502691896259);

impl Solid {
    /// Whether the world point `p` is inside (closed).
    pub fn inside(&self, p: DVec3) -> bool {
        let q = self.to_local.transform_point3(p);
        match &self.shape {
            SolidShape::Sphere => q.length_squared() <= 1.0,
            SolidShape::Cube => q.abs().max_element() <= 1.0,
            SolidShape::HalfSpace => q.z <= 0.0,
            &SolidShape::Frustum { r0, r1 } => {
                let r = r0 + (r1 - r0) * q.z;
                (0.0..=1.0).contains(&q.z) && q.x * q.x + q.y * q.y <= r * r
            }
            SolidShape::Implicit { surface, clips } => {
                clips.iter().all(|c| c.holds(q)) && surface.value(q) <= 0.0
            }
            SolidShape::Mesh { triangles } => {
                triangles
                    .iter()
                    .filter(|t| crosses(t, q, PARITY_DIR))
                    .count()
                    % 2
                    == 1
            }
            SolidShape::Empty => false,
        }
    }

    /// The world box around the inside, `None` when it is unbounded.
    fn bounds(&self) -> Option<(DVec3, DVec3)> {
        let to_world = self.to_local.inverse();
        let local: Vec<DVec3> = match &self.shape {
            SolidShape::Sphere | SolidShape::Cube => box_corners(DVec3::splat(-1.0), DVec3::ONE),
            SolidShape::HalfSpace => return None,
            &SolidShape::Frustum { r0, r1 } => {
                let m = r0.max(r1);
                box_corners(DVec3::new(-m, -m, 0.0), DVec3::new(m, m, 1.0))
            }
            SolidShape::Implicit { surface, clips } => {
                let mut b = match surface {
                    Surface::Superellipsoid { .. } => Some((DVec3::splat(-1.0), DVec3::ONE)),
                    Surface::Polynomial { .. } => None,
                    Surface::Blob(b) => b.local_bounds(),
                    // An isosurface's container is one of its clips.
                    Surface::Field(_) => None,
                    Surface::Julia(j) => Some(j.local_bounds()),
                };
                for c in clips {
                    if c.shape == super::implicit::RegionShape::HalfSpace {
                        continue;
                    }
                    let back = c.to_region.inverse();
                    let cb = span_of(
                        box_corners(DVec3::splat(-1.0), DVec3::ONE)
                            .into_iter()
                            .map(|p| back.transform_point3(p)),
                    );
                    b = Some(match b {
                        Some(a) => meet(a, cb),
                        None => cb,
                    });
                }
                let (lo, hi) = b?;
                box_corners(lo, hi)
            }
            SolidShape::Mesh { triangles } => triangles.iter().flatten().copied().collect(),
            SolidShape::Empty => {
                return Some((DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)));
            }
        };
        Some(span_of(
            local.into_iter().map(|p| to_world.transform_point3(p)),
        ))
    }
}

/// Whether the ray q + t·d, t > 0, crosses the triangle (Möller–Trumbore in f64).
fn crosses(t: &[DVec3; 3], q: DVec3, d: DVec3) -> bool {
    let e1 = t[1] - t[0];
    let e2 = t[2] - t[0];
    let pv = d.cross(e2);
    let det = e1.dot(pv);
    if det == 0.0 {
        return false;
    }
    let inv = 1.0 / det;
    let tv = q - t[0];
    let b1 = tv.dot(pv) * inv;
    if !(0.0..=1.0).contains(&b1) {
        return false;
    }
    let qv = tv.cross(e1);
    let b2 = d.dot(qv) * inv;
    if b2 < 0.0 || b1 + b2 > 1.0 {
        return false;
    }
    e2.dot(qv) * inv > 0.0
}

fn box_corners(lo: DVec3, hi: DVec3) -> Vec<DVec3> {
    (0..8)
        .map(|k| {
            DVec3::new(
                if k & 1 == 0 { lo.x } else { hi.x },
                if k & 2 == 0 { lo.y } else { hi.y },
                if k & 4 == 0 { lo.z } else { hi.z },
            )
        })
        .collect()
}

fn span_of(points: impl Iterator<Item = DVec3>) -> (DVec3, DVec3) {
    points.fold(
        (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
        |(lo, hi), p| (lo.min(p), hi.max(p)),
    )
}

fn meet(a: (DVec3, DVec3), b: (DVec3, DVec3)) -> (DVec3, DVec3) {
    (a.0.max(b.0), a.1.min(b.1))
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Op {
    Union,
    Merge,
    Intersection,
}

/// The tree a region is built from (inversion already on the solids).
#[derive(Clone, Debug)]
pub enum Tree {
    Solid { index: u32, inverted: bool },
    Op { op: Op, children: Vec<Tree> },
}

#[derive(Clone, Debug)]
enum NodeKind {
    Solid { index: u32, inverted: bool },
    Op { op: Op, children: Vec<u32> },
}

#[derive(Clone, Debug)]
struct Node {
    kind: NodeKind,
    parent: u32,
}

const NO_PARENT: u32 = u32::MAX;

/// A boolean region of solids, shared by all its pieces.
#[derive(Clone, Debug)]
pub struct Region {
    solids: Vec<Solid>,
    nodes: Vec<Node>,
    /// Per solid, its leaf in `nodes`.
    leaf: Vec<u32>,
    /// World box of the region (infinite where it is unbounded).
    lo: DVec3,
    hi: DVec3,
}

impl Region {
    /// An error when a solid is named twice or not at all by the tree.
    pub fn new(solids: Vec<Solid>, tree: &Tree) -> Result<Self, String> {
        let mut r = Region {
            leaf: vec![u32::MAX; solids.len()],
            solids,
            nodes: Vec::new(),
            lo: DVec3::ZERO,
            hi: DVec3::ZERO,
        };
        r.add(tree, NO_PARENT)?;
        if r.leaf.contains(&u32::MAX) {
            return Err("a CSG solid is outside its region's tree".into());
        }
        (r.lo, r.hi) = r
            .node_bounds(0)
            .unwrap_or((DVec3::splat(f64::NEG_INFINITY), DVec3::splat(f64::INFINITY)));
        Ok(r)
    }

    fn add(&mut self, t: &Tree, parent: u32) -> Result<u32, String> {
        let id = self.nodes.len() as u32;
        match t {
            &Tree::Solid { index, inverted } => {
                let slot = self
                    .leaf
                    .get_mut(index as usize)
                    .ok_or_else(|| format!("CSG solid {index} does not exist"))?;
                if *slot != u32::MAX {
                    return Err(format!("CSG solid {index} appears twice in its region"));
                }
                *slot = id;
                self.nodes.push(Node {
                    kind: NodeKind::Solid { index, inverted },
                    parent,
                });
            }
            Tree::Op { op, children } => {
                self.nodes.push(Node {
                    kind: NodeKind::Op {
                        op: *op,
                        children: Vec::new(),
                    },
                    parent,
                });
                let mut ids = Vec::with_capacity(children.len());
                for c in children {
                    ids.push(self.add(c, id)?);
                }
                self.nodes[id as usize].kind = NodeKind::Op {
                    op: *op,
                    children: ids,
                };
            }
        }
        Ok(id)
    }

    /// The world box of node `n`, `None` when unbounded.
    fn node_bounds(&self, n: u32) -> Option<(DVec3, DVec3)> {
        match &self.nodes[n as usize].kind {
            NodeKind::Solid { inverted: true, .. } => None,
            &NodeKind::Solid { index, .. } => self.solids[index as usize].bounds(),
            NodeKind::Op {
                op: Op::Intersection,
                children,
            } => children
                .iter()
                .filter_map(|&c| self.node_bounds(c))
                .reduce(meet),
            NodeKind::Op { children, .. } => {
                let mut b = (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY));
                for &c in children {
                    let (lo, hi) = self.node_bounds(c)?;
                    b = (b.0.min(lo), b.1.max(hi));
                }
                Some(b)
            }
        }
    }

    /// Whether the world point is inside node `n`.
    fn inside(&self, n: u32, p: DVec3) -> bool {
        match &self.nodes[n as usize].kind {
            &NodeKind::Solid { index, inverted } => {
                self.solids[index as usize].inside(p) != inverted
            }
            NodeKind::Op {
                op: Op::Intersection,
                children,
            } => children.iter().all(|&c| self.inside(c, p)),
            NodeKind::Op { children, .. } => children.iter().any(|&c| self.inside(c, p)),
        }
    }

    /// Whether the world point `p`, on the surface of `solid`, is a surface of the region:
    /// at every node above the solid, inside all other members of an intersection and
    /// inside none of a merge's.
    pub fn keeps(&self, solid: u32, p: DVec3) -> bool {
        let mut node = self.leaf[solid as usize];
        loop {
            let parent = self.nodes[node as usize].parent;
            if parent == NO_PARENT {
                return true;
            }
            if let NodeKind::Op { op, children } = &self.nodes[parent as usize].kind {
                let others = children.iter().filter(|&&c| c != node);
                let ok = match op {
                    Op::Union => true,
                    Op::Merge => others.into_iter().all(|&c| !self.inside(c, p)),
                    Op::Intersection => others.into_iter().all(|&c| self.inside(c, p)),
                };
                if !ok {
                    return false;
                }
            }
            node = parent;
        }
    }

    /// Whether the world point is inside the region.
    pub fn contains(&self, p: DVec3) -> bool {
        self.inside(0, p)
    }

    pub fn solid_count(&self) -> usize {
        self.solids.len()
    }
}

/// One surface of a region's solid, as a primitive of the BVH.
#[derive(Clone, Debug)]
pub struct CsgPiece {
    inner: Primitive,
    region: Arc<Region>,
    solid: u32,
    lo: Vec3,
    hi: Vec3,
}

impl CsgPiece {
    /// `inner` as a surface of `solid` of `region`; `None` when its box misses the region's.
    pub fn new(inner: Primitive, region: Arc<Region>, solid: u32, meshes: &Meshes) -> Option<Self> {
        let (lo, hi) = inner.bounds(meshes);
        let clamp = |v: DVec3| {
            v.clamp(
                DVec3::splat(-f32::MAX as f64),
                DVec3::splat(f32::MAX as f64),
            )
            .as_vec3()
        };
        let lo = lo.max(clamp(region.lo));
        let hi = hi.min(clamp(region.hi));
        if !(lo.cmple(hi).all()) {
            return None;
        }
        Some(CsgPiece {
            inner,
            region,
            solid,
            lo,
            hi,
        })
    }

    pub fn bounds(&self) -> (Vec3, Vec3) {
        (self.lo, self.hi)
    }

    pub fn shape(&self, meshes: &Meshes) -> u32 {
        self.inner.shape(meshes)
    }

    fn keeps(&self, ray: &Ray, t: f64) -> bool {
        let p = ray.o.as_dvec3() + ray.d.as_dvec3() * t;
        self.region.keeps(self.solid, p)
    }

    /// The first crossing in (0, tmax) that the region keeps: its distance and (for a
    /// triangle) barycentrics, or infinity. Never inlined: the BVH's traversal of scenes
    /// without CSG stays as small as it was.
    #[inline(never)]
    pub fn intersect(&self, meshes: &Meshes, ray: &Ray) -> (f32, Vec2) {
        const MISS: (f32, Vec2) = (f32::INFINITY, Vec2::ZERO);
        match &self.inner {
            Primitive::Triangle(tri) => match meshes.intersect(tri, ray) {
                Some((t, b1, b2)) if self.keeps(ray, t as f64) => (t, Vec2::new(b1, b2)),
                _ => MISS,
            },
            Primitive::Patch(p) if matches!(p.kind, PatchKind::Sphere | PatchKind::Cylinder) => {
                let o = p.to_local.transform_point3(ray.o).as_dvec3();
                let d = p.to_local.transform_vector3(ray.d).as_dvec3();
                let (a, b, c) = if p.kind == PatchKind::Sphere {
                    (d.length_squared(), 2.0 * o.dot(d), o.length_squared() - 1.0)
                } else {
                    (
                        d.x * d.x + d.y * d.y,
                        2.0 * (o.x * d.x + o.y * d.y),
                        o.x * o.x + o.y * o.y - 1.0,
                    )
                };
                let Some(roots) = quadratic_roots(a, b, c) else {
                    return MISS;
                };
                for t in roots {
                    if !(t > 0.0 && t < ray.tmax as f64) {
                        continue;
                    }
                    if p.kind == PatchKind::Cylinder && !(0.0..=1.0).contains(&(o.z + t * d.z)) {
                        continue;
                    }
                    if self.keeps(ray, t) {
                        return (t as f32, Vec2::ZERO);
                    }
                }
                MISS
            }
            Primitive::Implicit(s) => {
                let mut tmin = 0.0f64;
                loop {
                    let t = s.intersect_after(ray, tmin);
                    if !t.is_finite() {
                        return MISS;
                    }
                    if self.keeps(ray, t as f64) {
                        return (t, Vec2::ZERO);
                    }
                    // Past this root (f32 resolution), on to the next.
                    tmin = t as f64 * (1.0 + 4.0 * f32::EPSILON as f64) + 1e-9;
                }
            }
            // One crossing at most (rectangles, disks; sdf voxels and curves are never CSG
            // pieces, but keep their single hit honest).
            other => {
                let t = match other {
                    Primitive::Patch(p) => p.intersect(ray),
                    Primitive::SdfVoxel(v) => v.intersect(ray),
                    Primitive::Curve(c) => c.intersect(ray),
                    _ => f32::INFINITY,
                };
                if t.is_finite() && self.keeps(ray, t as f64) {
                    (t, Vec2::ZERO)
                } else {
                    MISS
                }
            }
        }
    }

    /// The hit at `t`, which `intersect` found along `ray` (a triangle's barycentrics found
    /// again: its one crossing, computed the same way).
    #[inline(never)]
    pub fn closest_hit(&self, meshes: &Meshes, ray: &Ray, t: f32) -> SurfaceHit {
        let bary = match &self.inner {
            Primitive::Triangle(tri) => {
                let longer = Ray {
                    tmax: f32::INFINITY,
                    ..*ray
                };
                meshes
                    .intersect(tri, &longer)
                    .map_or(Vec2::ZERO, |(_, b1, b2)| Vec2::new(b1, b2))
            }
            _ => Vec2::ZERO,
        };
        self.surface_hit(meshes, ray, t, bary)
    }

    pub fn surface_hit(&self, meshes: &Meshes, ray: &Ray, t: f32, bary: Vec2) -> SurfaceHit {
        match &self.inner {
            Primitive::Triangle(tri) => meshes.triangle(tri).surface_hit(ray, t, bary.x, bary.y),
            Primitive::Patch(p) => {
                let mut h = p.surface_hit(ray, t);
                if matches!(p.kind, PatchKind::Disk | PatchKind::Rectangle) {
                    // A plane's piece is a huge disk: from the ray, the point keeps the
                    // digits the disk's local space would lose.
                    h.p = ray.o + ray.d * t;
                }
                h
            }
            Primitive::Implicit(s) => s.surface_hit(ray, t),
            Primitive::SdfVoxel(v) => v.surface_hit(ray, t),
            Primitive::Curve(c) => c.surface_hit(ray, t),
            Primitive::Csg(c) => c.surface_hit(meshes, ray, t, bary),
        }
    }

    /// Never drawn: a piece carries no emitter (its visible part is not known in advance).
    pub fn sample_area(&self) -> AreaSample {
        AreaSample {
            p: self.lo,
            n: Vec3::Z,
            pdf_area: 0.0,
            uv: Vec2::ZERO,
            face: 0,
            bary: Vec2::ZERO,
        }
    }
}

/// The real roots t0 ≤ t1 of a·t² + b·t + c, without cancellation; none when a = 0.
fn quadratic_roots(a: f64, b: f64, c: f64) -> Option<[f64; 2]> {
    let disc = b * b - 4.0 * a * c;
    if a == 0.0 || disc < 0.0 {
        return None;
    }
    let sq = disc.sqrt();
    let q = if b < 0.0 {
        -0.5 * (b - sq)
    } else {
        -0.5 * (b + sq)
    };
    let (t0, t1) = (q / a, c / q);
    Some(if t0 <= t1 { [t0, t1] } else { [t1, t0] })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::AffinePatch;
    use glam::Affine3A;

    fn solid(shape: SolidShape, centre: DVec3, scale: f64) -> Solid {
        Solid {
            shape,
            to_local: DAffine3::from_scale_rotation_translation(
                DVec3::splat(scale),
                glam::DQuat::IDENTITY,
                centre,
            )
            .inverse(),
        }
    }

    fn leaf(index: u32, inverted: bool) -> Tree {
        Tree::Solid { index, inverted }
    }

    fn op(op: Op, children: Vec<Tree>) -> Tree {
        Tree::Op { op, children }
    }

    /// Sphere A (radius 1 at the origin) minus sphere B (radius 1 at x = 1).
    fn two_spheres(tree: Tree) -> Region {
        Region::new(
            vec![
                solid(SolidShape::Sphere, DVec3::ZERO, 1.0),
                solid(SolidShape::Sphere, DVec3::X, 1.0),
            ],
            &tree,
        )
        .unwrap()
    }

    #[test]
    fn a_difference_keeps_the_outer_surface_outside_and_the_cut_inside() {
        let r = two_spheres(op(Op::Intersection, vec![leaf(0, false), leaf(1, true)]));
        // A's surface at x = −1 is outside B: kept; at x = +1 it is inside B: cut away.
        assert!(r.keeps(0, DVec3::new(-1.0, 0.0, 0.0)));
        assert!(!r.keeps(0, DVec3::new(1.0, 0.0, 0.0)));
        // B's surface at x = 0 (inside A): the cut face; at x = 2 (outside A): not there.
        assert!(r.keeps(1, DVec3::ZERO));
        assert!(!r.keeps(1, DVec3::new(2.0, 0.0, 0.0)));
        assert!(r.contains(DVec3::new(-0.5, 0.0, 0.0)));
        assert!(!r.contains(DVec3::new(0.5, 0.0, 0.0)));
    }

    #[test]
    fn an_intersection_of_a_box_and_a_sphere_keeps_each_inside_the_other() {
        // The cube [-1, 1]³ and the sphere of radius 1.3: rounded corners.
        let r = Region::new(
            vec![
                solid(SolidShape::Cube, DVec3::ZERO, 1.0),
                solid(SolidShape::Sphere, DVec3::ZERO, 1.3),
            ],
            &op(Op::Intersection, vec![leaf(0, false), leaf(1, false)]),
        )
        .unwrap();
        // A face's middle is inside the sphere, a corner is not.
        assert!(r.keeps(0, DVec3::new(1.0, 0.0, 0.0)));
        assert!(!r.keeps(0, DVec3::new(1.0, 1.0, 1.0)));
        // The sphere on the diagonal (|p| = 1.3, each coordinate 0.75) is inside the cube;
        // on an axis (x = 1.3) it is not.
        let d = DVec3::splat(1.3 / 3f64.sqrt());
        assert!(r.keeps(1, d));
        assert!(!r.keeps(1, DVec3::new(1.3, 0.0, 0.0)));
    }

    #[test]
    fn a_merge_drops_inner_surfaces_and_a_union_keeps_them() {
        let inner = DVec3::new(0.5, 0.0, 0.0); // inside both spheres
        let on_a_inside_b = DVec3::new(1.0, 0.0, 0.0);
        let merge = two_spheres(op(Op::Merge, vec![leaf(0, false), leaf(1, false)]));
        let union = two_spheres(op(Op::Union, vec![leaf(0, false), leaf(1, false)]));
        assert!(!merge.keeps(0, on_a_inside_b));
        assert!(union.keeps(0, on_a_inside_b));
        assert!(merge.keeps(0, DVec3::new(-1.0, 0.0, 0.0)));
        assert!(merge.contains(inner) && union.contains(inner));
    }

    #[test]
    fn inverse_and_nesting() {
        // inverse(A ∩ ¬B) = merge(¬A, B) by De Morgan: the same surfaces as A − B.
        let inverted = two_spheres(op(Op::Merge, vec![leaf(0, true), leaf(1, false)]));
        let diff = two_spheres(op(Op::Intersection, vec![leaf(0, false), leaf(1, true)]));
        for p in [
            DVec3::new(-1.0, 0.0, 0.0),
            DVec3::new(1.0, 0.0, 0.0),
            DVec3::ZERO,
            DVec3::new(2.0, 0.0, 0.0),
            DVec3::new(0.5, 0.0, 0.8660254037844386),
        ] {
            for s in 0..2 {
                assert_eq!(inverted.keeps(s, p), diff.keeps(s, p), "solid {s} at {p}");
            }
            assert_eq!(inverted.contains(p), !diff.contains(p), "at {p}");
        }
        // Nested: (A − B) ∩ C with C the half-space z ≤ 0.5: A's surface at the top
        // (z = 1) is cut by C, at the side (x = −1) kept.
        let r = Region::new(
            vec![
                solid(SolidShape::Sphere, DVec3::ZERO, 1.0),
                solid(SolidShape::Sphere, DVec3::X, 1.0),
                solid(SolidShape::HalfSpace, DVec3::new(0.0, 0.0, 0.5), 1.0),
            ],
            &op(
                Op::Intersection,
                vec![
                    op(Op::Intersection, vec![leaf(0, false), leaf(1, true)]),
                    leaf(2, false),
                ],
            ),
        )
        .unwrap();
        assert!(!r.keeps(0, DVec3::new(0.0, 0.0, 1.0)) && !r.keeps(0, DVec3::new(-0.6, 0.0, 0.8)));
        assert!(r.keeps(0, DVec3::new(-1.0, 0.0, 0.0)));
        // The plane's face: inside A and outside B at (−0.5, 0, 0.5), inside B at (0.9, 0, 0.5).
        assert!(r.keeps(2, DVec3::new(-0.5, 0.0, 0.5)));
        assert!(!r.keeps(2, DVec3::new(0.9, 0.0, 0.5)));
        // A region whose tree misses a solid is refused.
        assert!(
            Region::new(
                vec![
                    solid(SolidShape::Sphere, DVec3::ZERO, 1.0),
                    solid(SolidShape::Sphere, DVec3::X, 1.0)
                ],
                &leaf(0, false)
            )
            .is_err()
        );
    }

    #[test]
    fn frustum_and_mesh_insides() {
        let cone = solid(SolidShape::Frustum { r0: 1.0, r1: 0.0 }, DVec3::ZERO, 1.0);
        assert!(cone.inside(DVec3::new(0.4, 0.0, 0.5)));
        assert!(!cone.inside(DVec3::new(0.6, 0.0, 0.5)));
        assert!(!cone.inside(DVec3::new(0.0, 0.0, 1.1)));
        // The unit cube as 12 triangles: inside by parity.
        let m = crate::geometry::mesh::cube();
        let p = |i: u32| m.positions[i as usize].as_dvec3();
        let triangles = m
            .indices
            .chunks_exact(3)
            .map(|t| [p(t[0]), p(t[1]), p(t[2])])
            .collect();
        let cube = solid(SolidShape::Mesh { triangles }, DVec3::ZERO, 1.0);
        assert!(cube.inside(DVec3::new(0.3, -0.2, 0.9)));
        assert!(!cube.inside(DVec3::new(1.3, -0.2, 0.1)));
        assert!(!cube.inside(DVec3::new(-0.3, -0.2, -1.2)));
    }

    /// Rays against a unit sphere minus the box [0, 2]³ (its positive octant), in closed
    /// form: each piece reports the first crossing the region keeps, or none.
    #[test]
    fn rays_against_a_sphere_minus_a_box() {
        let region = Arc::new(
            Region::new(
                vec![
                    solid(SolidShape::Sphere, DVec3::ZERO, 1.0),
                    solid(SolidShape::Cube, DVec3::ONE, 1.0),
                ],
                &op(Op::Intersection, vec![leaf(0, false), leaf(1, true)]),
            )
            .unwrap(),
        );
        let meshes = Meshes::default();
        let sphere = CsgPiece::new(
            Primitive::Patch(Box::new(AffinePatch::new(
                PatchKind::Sphere,
                Affine3A::IDENTITY,
                0,
                false,
            ))),
            region.clone(),
            0,
            &meshes,
        )
        .unwrap();
        // The box's face x = 0 (a rectangle [-1, 1]² placed on it, its normal −x: out of
        // the box), as its piece, flipped as the POV reader flips an inverted solid's.
        let face = CsgPiece::new(
            Primitive::Patch(Box::new(AffinePatch::new(
                PatchKind::Rectangle,
                Affine3A::from_translation(Vec3::new(0.0, 1.0, 1.0))
                    * Affine3A::from_rotation_y(-std::f32::consts::FRAC_PI_2),
                1,
                true,
            ))),
            region.clone(),
            1,
            &meshes,
        )
        .unwrap();
        let ray = |o: Vec3, d: Vec3| Ray::new(o, d.normalize(), 100.0);
        // Along −x at y = z = −0.5 (outside the octant): the sphere's near side at
        // x = √0.5.
        let r = ray(Vec3::new(5.0, -0.5, -0.5), Vec3::NEG_X);
        let t = sphere.intersect(&meshes, &r).0;
        assert!((t - (5.0 - 0.5f32.sqrt())).abs() < 1e-5, "{t}");
        // Along −x at y = z = 0.5 (in the octant): the sphere's near side is cut away; the
        // ray goes on to the face x = 0 (inside the sphere: kept), at t = 5, and the
        // sphere's far side at x = −√0.5 is kept too (its next root).
        let r = ray(Vec3::new(5.0, 0.5, 0.5), Vec3::NEG_X);
        assert!((face.intersect(&meshes, &r).0 - 5.0).abs() < 1e-5);
        let t = sphere.intersect(&meshes, &r).0;
        assert!((t - (5.0 + 0.5f32.sqrt())).abs() < 1e-5, "{t}");
        // The face outside the sphere (y = z = 0.9, |p| > 1) is not a surface.
        let r = ray(Vec3::new(5.0, 0.9, 0.9), Vec3::NEG_X);
        assert_eq!(face.intersect(&meshes, &r).0, f32::INFINITY);
        // Entirely in the cut-away octant, from above: no hit on the sphere until z < 0.
        let r = ray(Vec3::new(0.3, 0.3, 5.0), Vec3::NEG_Z);
        let t = sphere.intersect(&meshes, &r).0;
        let far = 5.0 + (1.0f32 - 0.18).sqrt();
        assert!((t - far).abs() < 1e-5, "{t} vs {far}");
        // The cut face's normal points out of the region (the region is on the face's −x
        // side, so +x: the box's own normal flipped).
        let r = ray(Vec3::new(5.0, 0.5, 0.5), Vec3::NEG_X);
        let h = face.surface_hit(&meshes, &r, 5.0, Vec2::ZERO);
        assert!((h.ng - Vec3::X).length() < 1e-5, "{:?}", h.ng);
        // A short ray stops before the far side: nothing.
        let short = Ray::new(Vec3::new(5.0, 0.5, 0.5), Vec3::NEG_X, 5.5);
        assert_eq!(sphere.intersect(&meshes, &short).0, f32::INFINITY);
    }
}
