//! Where each texel of a baked bitmap lies on its shape: Mitsuba's own uv of its analytic
//! shapes (checked against Mitsuba 3.9.1's `si.uv`), and for meshes a uv atlas of one chart
//! per triangle; and how many texels the shape's size on the film asks for.
//!
//! Mitsuba's uv: sphere (φ/2π, θ/π) with φ = atan2(y, x) in [0, 2π) and θ = acos z;
//! rectangle ((x + 1)/2, (y + 1)/2); disk (r, φ/2π); cylinder (φ/2π, z). Its cube maps
//! every face onto the same [0, 1]², so a cube is baked as a mesh. A bitmap's uv (0, 0) is
//! its top-left corner, so texel (i, j) covers [i/W, (i+1)/W] × [j/H, (j+1)/H].
//!
//! An atlas chart is a square cell of (s + 2) texels holding one triangle as the right
//! triangle A = (1, 1), B = (1 + s, 1), C = (1, 1 + s) in texel units; a texel of the
//! cell past the triangle's edges holds the triangle's own pigment mirrored across the edge
//! (`Chart::bary_inside`), so bilinear filtering never reads another triangle's texels nor
//! the pigment beyond the edge: a pattern edge along a mesh edge (a checker's along a
//! plane's or box's) stays sharp instead of bleeding into the chart on either side.

use crate::ir::{Sensor, SensorKind};
use glam::{DMat3, DMat4, DVec3};
use std::f64::consts::{PI, TAU};

/// Film pixels per scene unit at a distance from the camera.
pub struct View {
    eye: DVec3,
    /// World → camera space, and tan of the half angles (x, y) of a pinhole's view, for
    /// telling what lies outside it.
    frustum: Option<(DMat4, f64, f64)>,
    /// Perspective: pixels per unit at distance 1; orthographic: pixels per unit.
    scale: f64,
    perspective: bool,
}

impl View {
    pub fn from_sensor(s: &Sensor) -> View {
        let eye = s.to_world.transform_point3(DVec3::ZERO);
        let w = s.film.width.max(1) as f64;
        let fov = |deg: f64| w / (2.0 * (deg.to_radians() * 0.5).tan().max(1e-6));
        let frustum = match &s.kind {
            SensorKind::Perspective { fov_x, .. } | SensorKind::ThinLens { fov_x, .. } => {
                // Camera space with unit axes (a POV camera's frame may carry lengths).
                let m = s.to_world;
                let frame = DMat4::from_cols(
                    m.x_axis.normalize(),
                    m.y_axis.normalize(),
                    m.z_axis.normalize(),
                    m.w_axis,
                );
                let tx = (fov_x.to_radians() * 0.5).tan();
                let ty = tx * s.film.height.max(1) as f64 / w;
                // 25% wider than the film, for the pixel filter and rounding.
                Some((frame.inverse(), 1.25 * tx, 1.25 * ty))
            }
            _ => None,
        };
        let (scale, perspective) = match &s.kind {
            SensorKind::Perspective { fov_x, .. } | SensorKind::ThinLens { fov_x, .. } => {
                (fov(*fov_x), true)
            }
            SensorKind::Orthographic => {
                let half = s.to_world.x_axis.truncate().length().max(1e-12);
                (w / (2.0 * half), false)
            }
            // POV-Ray's wide projections and the meters: as a 90° pinhole.
            _ => (fov(90.0), true),
        };
        View {
            eye,
            frustum,
            scale,
            perspective,
        }
    }

    /// Film pixels per scene unit on a surface `d` from the camera.
    pub fn pixels_per_unit(&self, d: f64) -> f64 {
        if self.perspective {
            self.scale / d.max(1e-9)
        } else {
            self.scale
        }
    }

    /// Whether the camera cannot see any of the convex hull of `points` directly (all of
    /// them beyond one plane of its view); false for cameras other than pinholes.
    pub fn outside(&self, points: &[DVec3]) -> bool {
        let Some((to_camera, tx, ty)) = &self.frustum else {
            return false;
        };
        let c: Vec<DVec3> = points
            .iter()
            .map(|p| to_camera.transform_point3(*p))
            .collect();
        let all = |f: &dyn Fn(&DVec3) -> bool| c.iter().all(f);
        all(&|p| p.z <= 0.0)
            || all(&|p| p.x > tx * p.z)
            || all(&|p| p.x < -tx * p.z)
            || all(&|p| p.y > ty * p.z)
            || all(&|p| p.y < -ty * p.z)
    }

    pub fn distance(&self, p: DVec3) -> f64 {
        (p - self.eye).length()
    }
}

/// Mitsuba's analytic shapes whose uv a bitmap can follow.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Param {
    Sphere,
    Rectangle,
    Disk,
    Cylinder,
}

impl Param {
    /// The local point at Mitsuba's uv.
    pub fn point(self, u: f64, v: f64) -> DVec3 {
        match self {
            Param::Sphere => {
                let (phi, theta) = (TAU * u, PI * v);
                DVec3::new(
                    theta.sin() * phi.cos(),
                    theta.sin() * phi.sin(),
                    theta.cos(),
                )
            }
            Param::Rectangle => DVec3::new(2.0 * u - 1.0, 2.0 * v - 1.0, 0.0),
            Param::Disk => {
                let phi = TAU * v;
                DVec3::new(u * phi.cos(), u * phi.sin(), 0.0)
            }
            Param::Cylinder => {
                let phi = TAU * u;
                DVec3::new(phi.cos(), phi.sin(), v)
            }
        }
    }

    /// Mitsuba's uv of a local point on the shape (the inverse of [`Param::point`]).
    pub fn uv(self, p: DVec3) -> [f64; 2] {
        let turn = |phi: f64| (if phi < 0.0 { phi + TAU } else { phi }) / TAU;
        match self {
            Param::Sphere => {
                let q = p.normalize();
                [turn(q.y.atan2(q.x)), q.z.clamp(-1.0, 1.0).acos() / PI]
            }
            Param::Rectangle => [0.5 * (p.x + 1.0), 0.5 * (p.y + 1.0)],
            Param::Disk => [p.truncate().length(), turn(p.y.atan2(p.x))],
            Param::Cylinder => [turn(p.y.atan2(p.x)), p.z],
        }
    }

    /// The world lengths of the u and v lines at their longest, and a bounding sphere.
    pub fn extent(self, to_world: &DMat4) -> (f64, f64, DVec3, f64) {
        let m = DMat3::from_mat4(*to_world);
        let (lx, ly, lz) = (m.x_axis.length(), m.y_axis.length(), m.z_axis.length());
        let at = |p: DVec3| to_world.transform_point3(p);
        match self {
            Param::Sphere => {
                let r = lx.max(ly).max(lz);
                (TAU * lx.max(ly), PI * r, at(DVec3::ZERO), r)
            }
            Param::Rectangle => (2.0 * lx, 2.0 * ly, at(DVec3::ZERO), lx.hypot(ly)),
            Param::Disk => (lx.max(ly), TAU * lx.max(ly), at(DVec3::ZERO), lx.max(ly)),
            Param::Cylinder => (
                TAU * lx.max(ly),
                lz,
                at(DVec3::new(0.0, 0.0, 0.5)),
                lx.max(ly).hypot(0.5 * lz),
            ),
        }
    }

    /// Whether u wraps around (repeat), else the bitmap clamps.
    pub fn periodic(self) -> bool {
        !matches!(self, Param::Rectangle)
    }
}

/// One triangle's square cell in the atlas: its top-left texel and inner size `s`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Chart {
    pub x: u32,
    pub y: u32,
    pub size: u32,
}

/// Texels of gutter around each chart's triangle.
pub const GUTTER: u32 = 1;

impl Chart {
    pub fn cell(&self) -> u32 {
        self.size + 2 * GUTTER
    }

    /// The barycentrics (of B and C) of a point at texel coordinates relative to the cell.
    pub fn bary(&self, cx: f64, cy: f64) -> (f64, f64) {
        let s = self.size as f64;
        ((cx - GUTTER as f64) / s, (cy - GUTTER as f64) / s)
    }

    /// [`Chart::bary`] mirrored into the triangle across each edge the point lies beyond
    /// (in texel space, where the triangle is right-angled and isosceles: a true mirror).
    pub fn bary_inside(&self, cx: f64, cy: f64) -> (f64, f64) {
        let (mut b1, mut b2) = self.bary(cx, cy);
        // A gutter point lies at most one texel out, less than a side (at least 4 texels):
        // a few folds bring it in.
        for _ in 0..4 {
            b1 = b1.abs();
            b2 = b2.abs();
            if b1 + b2 > 1.0 {
                (b1, b2) = (1.0 - b2, 1.0 - b1);
            } else {
                break;
            }
        }
        (b1.clamp(0.0, 1.0), b2.clamp(0.0, 1.0))
    }

    /// The atlas uv (top-left origin, as bitmaps read it) of the triangle's corners.
    pub fn corner_uvs(&self, width: u32, height: u32) -> [[f64; 2]; 3] {
        let (x, y, s, g) = (
            self.x as f64,
            self.y as f64,
            self.size as f64,
            GUTTER as f64,
        );
        let (w, h) = (width as f64, height as f64);
        [
            [(x + g) / w, (y + g) / h],
            [(x + g + s) / w, (y + g) / h],
            [(x + g) / w, (y + g + s) / h],
        ]
    }
}

/// Charts packed into rows (tallest first), `width` texels wide: the charts in the order
/// given and the atlas height.
pub fn pack(sizes: &[u32], width: u32) -> (Vec<Chart>, u32) {
    let mut order: Vec<usize> = (0..sizes.len()).collect();
    order.sort_by(|&a, &b| sizes[b].cmp(&sizes[a]).then(a.cmp(&b)));
    let mut charts = vec![
        Chart {
            x: 0,
            y: 0,
            size: 0
        };
        sizes.len()
    ];
    let (mut x, mut y, mut row) = (0u32, 0u32, 0u32);
    for i in order {
        let c = sizes[i] + 2 * GUTTER;
        if x + c > width && x > 0 {
            y += row;
            x = 0;
            row = 0;
        }
        charts[i] = Chart {
            x,
            y,
            size: sizes[i],
        };
        x += c;
        row = row.max(c);
    }
    (charts, y + row)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn uv_inverts_point_and_matches_mitsuba() {
        // (kind, local point, Mitsuba 3.9.1's si.uv there)
        let cases = [
            (
                Param::Sphere,
                DVec3::new(0.9327, 0.3, 0.2),
                [0.0495, 0.4359],
            ),
            (
                Param::Sphere,
                DVec3::new(0.2, -0.6, -0.7746),
                [0.8012, 0.782],
            ),
            (Param::Rectangle, DVec3::new(0.2, -0.6, 0.0), [0.6, 0.2]),
            (Param::Disk, DVec3::new(0.2, -0.6, 0.0), [0.6325, 0.8012]),
            (
                Param::Cylinder,
                DVec3::new(-0.4, 0.9165, 0.5),
                [0.3155, 0.5],
            ),
        ];
        for (k, p, want) in cases {
            let uv = k.uv(p);
            assert!(
                (uv[0] - want[0]).abs() < 2e-4 && (uv[1] - want[1]).abs() < 2e-4,
                "{k:?} {p}: {uv:?} vs Mitsuba's {want:?}"
            );
            let back = k.point(uv[0], uv[1]);
            // On the surface: the unit sphere, or the unit circle of the tube.
            let p = match k {
                Param::Sphere => p.normalize(),
                Param::Cylinder => p.truncate().normalize().extend(p.z),
                _ => p,
            };
            assert!((back - p).length() < 1e-9, "{k:?}: {back} vs {p}");
        }
    }

    #[test]
    fn gutter_points_mirror_into_their_triangle() {
        let c = Chart {
            x: 3,
            y: 5,
            size: 8,
        };
        // Inside: unchanged.
        assert_eq!(c.bary_inside(3.0, 2.0), c.bary(3.0, 2.0));
        // Past the legs (b1 < 0, b2 < 0) and the hypotenuse, and in a corner.
        let near =
            |a: (f64, f64), b: (f64, f64)| (a.0 - b.0).abs() < 1e-12 && (a.1 - b.1).abs() < 1e-12;
        assert!(near(c.bary_inside(0.5, 3.0), c.bary(1.5, 3.0)));
        assert!(near(c.bary_inside(3.0, 0.5), c.bary(3.0, 1.5)));
        assert!(near(c.bary_inside(6.0, 5.0), c.bary(5.0, 4.0)));
        assert!(near(c.bary_inside(0.5, 0.5), c.bary(1.5, 1.5)));
        for (x, y) in [(0.0, 10.0), (10.0, 0.0), (9.5, 9.5), (0.2, 9.9)] {
            let (b1, b2) = c.bary_inside(x, y);
            assert!(
                b1 >= 0.0 && b2 >= 0.0 && b1 + b2 <= 1.0 + 1e-12,
                "{x} {y}: {b1} {b2}"
            );
        }
    }

    #[test]
    fn packed_charts_do_not_overlap() {
        let sizes = [5, 3, 9, 3, 3, 7, 2, 2, 2, 11];
        let (charts, h) = pack(&sizes, 24);
        for (i, a) in charts.iter().enumerate() {
            assert_eq!(a.size, sizes[i]);
            assert!(a.x + a.cell() <= 24 && a.y + a.cell() <= h);
            for b in &charts[i + 1..] {
                let apart = a.x + a.cell() <= b.x
                    || b.x + b.cell() <= a.x
                    || a.y + a.cell() <= b.y
                    || b.y + b.cell() <= a.y;
                assert!(apart, "{a:?} overlaps {b:?}");
            }
        }
    }
}
