//! Implicit surfaces (POV-Ray's `quadric`, `cubic`, `quartic`, `poly`, `superellipsoid`, `blob`
//! `isosurface` and `julia_fractal`):
//! the zero set of a function of the shape's local point, inside where it is negative, seen
//! only where every clip of the shape holds the point (POV's `clipped_by`, and `bounded_by`
//! around a surface that would otherwise be infinite).

use glam::{DMat4, DVec3};

#[derive(Clone, Debug, PartialEq)]
pub struct Implicit {
    pub surface: ImplicitSurface,
    /// The point is kept where all of them hold it; an empty list leaves only the bound of
    /// the surface itself (a superellipsoid's unit cube; a polynomial's is unbounded and
    /// must be clipped).
    pub clips: Vec<Clip>,
}

#[derive(Clone, Debug, PartialEq)]
pub enum ImplicitSurface {
    /// Σ c·x^i·y^j·z^k over the terms ([i, j, k], c).
    Polynomial { terms: Vec<([u8; 3], f64)> },
    /// POV-Ray's superellipsoid { <e, n> }: (|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n) − 1
    /// within the cube [-1, 1]³.
    Superellipsoid { e: f64, n: f64 },
    /// POV-Ray's blob: threshold − Σ strength·(1 − d²)² over its components (d < 1), where
    /// d is a point's distance, in the component's unit space, to its axis segment.
    Blob {
        threshold: f64,
        components: Vec<BlobComponent>,
    },
    /// POV-Ray's isosurface: f(p) − threshold, inside where negative, within `container`
    /// (also one of the shape's clips), which closes the surface where f < threshold on it
    /// unless `open`. Roots are sought in steps no root can hide in while |∇f| ≤
    /// `max_gradient`, then refined to `accuracy` (both in the shape's local units).
    Function {
        function: std::sync::Arc<crate::pattern::function::Function>,
        threshold: f64,
        max_gradient: f64,
        accuracy: f64,
        container: Clip,
        open: bool,
    },
    /// POV-Ray's julia_fractal (`geometry/julia.rs`): inside where the orbit stays bounded.
    Julia(JuliaFractal),
}

/// POV-Ray's `julia_fractal` as written: the Julia parameter, the algebra and function,
/// `max_iteration`, `precision`, the `slice` hyperplane, and the map from the shape's
/// local point into the fractal's space.
#[derive(Clone, Debug, PartialEq)]
pub struct JuliaFractal {
    pub c: [f64; 4],
    pub hypercomplex: bool,
    /// `cube` (z³ + c) instead of `sqr` (z² + c).
    pub cube: bool,
    pub max_iteration: u32,
    pub precision: f64,
    pub slice: [f64; 4],
    pub slice_distance: f64,
    pub to_fractal: DMat4,
}

/// A blob component in its unit space: radius 1 around the segment from the origin to
/// (0, 0, `length`) (a sphere has length 0, a cylinder's ends are hemispheres).
#[derive(Clone, Debug, PartialEq)]
pub struct BlobComponent {
    pub strength: f64,
    pub length: f64,
    /// The shape's local point → the component's unit space.
    pub to_unit: DMat4,
}

impl ImplicitSurface {
    /// The polynomial's degree (0 for a superellipsoid).
    pub fn degree(&self) -> u32 {
        match self {
            ImplicitSurface::Polynomial { terms } => terms
                .iter()
                .map(|(p, _)| p.iter().map(|&e| e as u32).sum())
                .max()
                .unwrap_or(0),
            ImplicitSurface::Superellipsoid { .. }
            | ImplicitSurface::Blob { .. }
            | ImplicitSurface::Function { .. }
            | ImplicitSurface::Julia(_) => 0,
        }
    }
}

/// A convex region of the shape's local space: `to_clip` maps a local point into the
/// region's own space, where it is the unit cube, the unit sphere or the half-space z ≤ 0.
#[derive(Clone, Debug, PartialEq)]
pub struct Clip {
    pub kind: ClipKind,
    pub to_clip: DMat4,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ClipKind {
    /// [-1, 1]³
    Cube,
    /// |p| ≤ 1
    Sphere,
    /// z ≤ 0
    HalfSpace,
}

impl Clip {
    /// Whether the local point `p` is in the region.
    pub fn holds(&self, p: DVec3) -> bool {
        let q = self.to_clip.transform_point3(p);
        match self.kind {
            ClipKind::Cube => q.abs().max_element() <= 1.0,
            ClipKind::Sphere => q.length_squared() <= 1.0,
            ClipKind::HalfSpace => q.z <= 0.0,
        }
    }
}
