//! Mitsuba's `sdfgrid` shape: a surface given as the zero level set of a signed distance
//! grid.
//!
//! # For users
//!
//! ```xml
//! <shape type="sdfgrid">
//!     <string name="filename" value="torus.vol"/>   <!-- required -->
//!     <string name="normals" value="smooth"/>       <!-- or "analytic"; default smooth -->
//!     <transform name="to_world"> ... </transform>
//!     <bsdf type="diffuse"/>
//! </shape>
//! ```
//!
//! The file is a Mitsuba grid volume (`.vol`): the bytes `VOL`, version 3, the data type
//! (1 = float32, the only one accepted), the resolution nx, ny, nz (each ≥ 2), the channel
//! count (must be 1), a bounding box of six floats (ignored, as Mitsuba ignores it here),
//! then nx·ny·nz little-endian float32 values, x fastest. Sample (i, j, k) sits at
//! (i/(nx−1), j/(ny−1), k/(nz−1)) of the unit cube [0, 1]³, which `to_world` places in the
//! scene. Negative values are inside. Within each voxel the distance is the trilinear
//! interpolation of its eight corner samples, and the surface is where that is zero; the
//! grid's outer boundary is no surface (a shape cut open by the grid is open there).
//!
//! Normals: the geometric normal is the gradient of the voxel's trilinear interpolant
//! (pointing to positive distances). Shading normals are that gradient with `analytic`,
//! and with `smooth` (the default, as in Mitsuba) Hansson-Söderlund et al.'s continuous
//! blend (JCGT 11(3), 2022): per voxel around the grid vertex nearest the hit, the
//! gradient by finite differences across the voxel, blended trilinearly by the hit's
//! position relative to the voxel centres; voxels outside the grid get no weight and
//! differences that would reach past the grid are zero.
//!
//! As in Mitsuba 3.9.1 the shape has no uv (textures see (0, 0)), cannot carry an area
//! emitter, has no `flip_normals`, and may be instanced (`shapegroup`/`instance`). A file
//! whose grid has no voxel with a sign change is an error (Mitsuba's too).
//!
//! # How it is traced
//!
//! Every voxel whose corners include both a value ≥ 0 and one ≤ 0 is a primitive in the
//! scene's BVH (the other voxels cannot hold surface). A ray is taken into the voxel's
//! local coordinates in double precision; the slab test gives the segment inside the voxel.
//! The values where the ray crosses the voxel's faces are evaluated with the crossed
//! coordinate set exactly to 0 or 1, so two neighbouring voxels agree bit for bit on their
//! shared face and no ray slips between them. Along the segment the interpolant is a cubic
//! in the ray parameter; its coefficients come from four samples, the roots of its
//! derivative cut the segment into monotonic pieces, and the first piece whose ends differ
//! in sign holds the hit, refined by the Illinois variant of regula falsi (a bisection step
//! whenever it stalls) on the interpolant itself. Nothing here can loop without bound or
//! index outside the grid, whatever the file holds.

use super::{Frame, Ray, SurfaceHit};
use glam::{DAffine3, DVec3, Mat3, Vec2, Vec3};
use std::path::Path;
use std::sync::Arc;

/// Bytes before the samples: "VOL", version, type, nx, ny, nz, channels, 6 floats.
pub const VOL_HEADER_LEN: usize = 48;

/// A scalar grid read from a `.vol` file.
#[derive(Clone, Debug, PartialEq)]
pub struct SdfGrid {
    /// Samples along x, y, z (each ≥ 2).
    pub dims: [u32; 3],
    /// nx·ny·nz values, x fastest, then y, then z.
    pub values: Vec<f32>,
}

fn read_u32(b: &[u8], at: usize) -> u32 {
    u32::from_le_bytes([b[at], b[at + 1], b[at + 2], b[at + 3]])
}

/// Reads a Mitsuba grid volume holding one float32 channel. Errors say what is wrong and at
/// which byte; the length is checked against the header before anything is allocated.
pub fn parse_vol(bytes: &[u8]) -> Result<SdfGrid, String> {
    super::volgrid::check_header(bytes)?;
    let dims = [read_u32(bytes, 8), read_u32(bytes, 12), read_u32(bytes, 16)];
    for (axis, &n) in ["x", "y", "z"].iter().zip(&dims) {
        if !(2..=1 << 20).contains(&n) {
            return Err(format!(
                "byte {}: {n} samples along {axis}; an SDF grid needs at least 2 (one voxel) and at most 2^20",
                8 + 4 * ["x", "y", "z"].iter().position(|a| a == axis).unwrap()
            ));
        }
    }
    let channels = read_u32(bytes, 20);
    if channels != 1 {
        return Err(format!(
            "byte 20: {channels} channels, an SDF grid has exactly 1"
        ));
    }
    let count = (dims[0] as u64) * (dims[1] as u64) * (dims[2] as u64);
    if count > u32::MAX as u64 {
        return Err(format!(
            "{}×{}×{} samples: more than 2^32",
            dims[0], dims[1], dims[2]
        ));
    }
    let expected = VOL_HEADER_LEN as u64 + 4 * count;
    if bytes.len() as u64 != expected {
        return Err(format!(
            "a {}×{}×{} float32 grid takes {expected} bytes, the file has {}",
            dims[0],
            dims[1],
            dims[2],
            bytes.len()
        ));
    }
    let mut values = Vec::with_capacity(count as usize);
    for (i, c) in bytes[VOL_HEADER_LEN..].chunks_exact(4).enumerate() {
        let v = f32::from_le_bytes([c[0], c[1], c[2], c[3]]);
        if !v.is_finite() {
            let n = dims[0] as usize;
            let nn = n * dims[1] as usize;
            return Err(format!(
                "sample ({}, {}, {}) (byte {}) is {v}: SDF values must be finite",
                i % n,
                (i / n) % dims[1] as usize,
                i / nn,
                VOL_HEADER_LEN + 4 * i
            ));
        }
        values.push(v);
    }
    Ok(SdfGrid { dims, values })
}

/// Reads and parses a `.vol` file; errors name the file.
pub fn load_vol(path: &Path) -> Result<SdfGrid, String> {
    let bytes = crate::files::read_capped(path, super::mesh::MAX_MESH_FILE_BYTES, "volume file")?;
    parse_vol(&bytes).map_err(|e| format!("{}: {e}", path.display()))
}

/// The `.vol` bytes of a grid (bounding box the unit cube), as Mitsuba writes them.
pub fn write_vol(grid: &SdfGrid) -> Vec<u8> {
    let mut out = Vec::with_capacity(VOL_HEADER_LEN + 4 * grid.values.len());
    out.extend_from_slice(b"VOL");
    out.push(3);
    out.extend_from_slice(&1u32.to_le_bytes());
    for n in grid.dims {
        out.extend_from_slice(&n.to_le_bytes());
    }
    out.extend_from_slice(&1u32.to_le_bytes());
    for v in [0.0f32, 0.0, 0.0, 1.0, 1.0, 1.0] {
        out.extend_from_slice(&v.to_le_bytes());
    }
    for v in &grid.values {
        out.extend_from_slice(&v.to_le_bytes());
    }
    out
}

impl SdfGrid {
    /// A grid sampled from `f` over the unit cube (for tests and generated scenes).
    pub fn from_fn(dims: [u32; 3], f: impl Fn(DVec3) -> f64) -> Self {
        let mut values = Vec::new();
        for k in 0..dims[2] {
            for j in 0..dims[1] {
                for i in 0..dims[0] {
                    let p = DVec3::new(
                        i as f64 / (dims[0] - 1) as f64,
                        j as f64 / (dims[1] - 1) as f64,
                        k as f64 / (dims[2] - 1) as f64,
                    );
                    values.push(f(p) as f32);
                }
            }
        }
        SdfGrid { dims, values }
    }

    /// Sample (i, j, k), indices clamped to the grid.
    #[inline]
    fn at(&self, i: i64, j: i64, k: i64) -> f64 {
        let [nx, ny, nz] = self.dims.map(|n| n as i64);
        let (i, j, k) = (i.clamp(0, nx - 1), j.clamp(0, ny - 1), k.clamp(0, nz - 1));
        self.values[(i + nx * (j + ny * k)) as usize] as f64
    }

    /// The eight corners of voxel (i, j, k), indexed x + 2y + 4z.
    fn corners(&self, v: [i64; 3]) -> [f64; 8] {
        std::array::from_fn(|c| {
            self.at(
                v[0] + (c & 1) as i64,
                v[1] + ((c >> 1) & 1) as i64,
                v[2] + (c >> 2) as i64,
            )
        })
    }

    /// Lower corners of the voxels that can hold surface: some corner ≥ 0 and some ≤ 0.
    pub fn occupied_voxels(&self) -> Vec<[u32; 3]> {
        let mut out = Vec::new();
        let [nx, ny, nz] = self.dims;
        for k in 0..nz - 1 {
            for j in 0..ny - 1 {
                for i in 0..nx - 1 {
                    let c = self.corners([i as i64, j as i64, k as i64]);
                    if c.iter().any(|&v| v >= 0.0) && c.iter().any(|&v| v <= 0.0) {
                        out.push([i, j, k]);
                    }
                }
            }
        }
        out
    }

    /// Voxels along each axis (samples − 1).
    fn resolution(&self) -> DVec3 {
        DVec3::new(
            (self.dims[0] - 1) as f64,
            (self.dims[1] - 1) as f64,
            (self.dims[2] - 1) as f64,
        )
    }

    /// Smooth normal (object space, unnormalised) at grid coordinates `s` (object × res).
    fn smooth_normal(&self, s: DVec3) -> DVec3 {
        let res = self.resolution();
        let max_cell = res - DVec3::ONE;
        let cell = s.floor().clamp(DVec3::ZERO, max_cell);
        let w = s - cell;
        let cell = [cell.x as i64, cell.y as i64, cell.z as i64];
        let w = [w.x, w.y, w.z];
        let s = [s.x, s.y, s.z];
        let res = [res.x, res.y, res.z];
        // The interpolant on sample plane q across axis a, at the hit's position along
        // the other two axes (bilinear in the cell holding the hit).
        let plane = |a: usize, q: i64| {
            let (b, c) = ((a + 1) % 3, (a + 2) % 3);
            let f = |db: i64, dc: i64| {
                let mut idx = [0i64; 3];
                idx[a] = q;
                idx[b] = cell[b] + db;
                idx[c] = cell[c] + dc;
                self.at(idx[0], idx[1], idx[2])
            };
            let lo = lerp(f(0, 0), f(1, 0), w[b]);
            let hi = lerp(f(0, 1), f(1, 1), w[b]);
            lerp(lo, hi, w[c])
        };
        // The grid vertex nearest the hit; the eight voxels around it have indices
        // vertex − 1 and vertex along each axis.
        let vertex: [i64; 3] = std::array::from_fn(|a| s[a].round() as i64);
        // Finite difference across voxel k along axis a, per object unit.
        let diff = |a: usize, k: i64| (plane(a, k + 1) - plane(a, k)) * res[a];
        let d: [[f64; 2]; 3] =
            std::array::from_fn(|a| [diff(a, vertex[a] - 1), diff(a, vertex[a])]);
        // Blend weights: the hit relative to the lower voxels' centres; a voxel below the
        // grid (index −1) gets none.
        let t: [f64; 3] = std::array::from_fn(|a| {
            if vertex[a] >= 1 {
                s[a] - vertex[a] as f64 + 0.5
            } else {
                1.0
            }
        });
        let mut n = DVec3::ZERO;
        for c in 0..8usize {
            let hi = [c & 1 != 0, c & 2 != 0, c & 4 != 0];
            let mut weight = 1.0;
            let mut g = [0.0; 3];
            let mut outside = false;
            for a in 0..3 {
                weight *= if hi[a] { t[a] } else { 1.0 - t[a] };
                g[a] = d[a][hi[a] as usize];
                outside |= !hi[a] && vertex[a] < 1;
            }
            if outside || weight == 0.0 {
                continue;
            }
            let g = DVec3::from_array(g);
            let len = g.length();
            if len > 0.0 && len.is_finite() {
                n += g / len * weight;
            }
        }
        n
    }
}

#[inline]
fn lerp(a: f64, b: f64, t: f64) -> f64 {
    // Exact at t = 0 and t = 1, which the face-consistent evaluation relies on.
    (1.0 - t) * a + t * b
}

/// The trilinear interpolant of corners `f` (x + 2y + 4z) at `p` (not clamped: outside
/// [0, 1]³ it is the same polynomial).
#[inline]
fn trilerp(f: &[f64; 8], p: DVec3) -> f64 {
    let x00 = lerp(f[0], f[1], p.x);
    let x10 = lerp(f[2], f[3], p.x);
    let x01 = lerp(f[4], f[5], p.x);
    let x11 = lerp(f[6], f[7], p.x);
    lerp(lerp(x00, x10, p.y), lerp(x01, x11, p.y), p.z)
}

/// Gradient of the trilinear interpolant at `p`, per voxel unit.
fn trilerp_grad(f: &[f64; 8], p: DVec3) -> DVec3 {
    let bl = |a: f64, b: f64, c: f64, d: f64, u: f64, v: f64| lerp(lerp(a, b, u), lerp(c, d, u), v);
    DVec3::new(
        bl(f[1] - f[0], f[3] - f[2], f[5] - f[4], f[7] - f[6], p.y, p.z),
        bl(f[2] - f[0], f[3] - f[1], f[6] - f[4], f[7] - f[5], p.x, p.z),
        bl(f[4] - f[0], f[5] - f[1], f[6] - f[2], f[7] - f[3], p.x, p.y),
    )
}

/// One placement of a grid in the world (an sdfgrid shape, or one instance of it).
#[derive(Debug)]
pub struct SdfShape {
    pub grid: Arc<SdfGrid>,
    /// Object space ([0, 1]³) to world.
    pub to_world: DAffine3,
    /// World to grid coordinates (object × resolution).
    pub world_to_grid: DAffine3,
    /// Object-space normals to world (inverse transpose of to_world's linear part).
    pub normal_matrix: Mat3,
    pub smooth: bool,
    pub shape: u32,
}

impl SdfShape {
    pub fn new(grid: Arc<SdfGrid>, to_world: DAffine3, smooth: bool, shape: u32) -> Self {
        let res = grid.resolution();
        let world_to_grid = DAffine3::from_scale(res) * to_world.inverse();
        let normal_matrix = to_world.matrix3.inverse().transpose().as_mat3();
        SdfShape {
            grid,
            to_world,
            world_to_grid,
            normal_matrix,
            smooth,
            shape,
        }
    }
}

/// One voxel of an sdfgrid that holds surface: a BVH primitive.
#[derive(Clone, Debug)]
pub struct SdfVoxel {
    pub sdf: Arc<SdfShape>,
    /// The voxel's lower corner (sample indices).
    pub corner: [u32; 3],
}

/// Iterations of the root refinement (each halves the bracket at worst).
const MAX_ITER: usize = 64;

impl SdfVoxel {
    fn corner_f(&self) -> DVec3 {
        DVec3::new(
            self.corner[0] as f64,
            self.corner[1] as f64,
            self.corner[2] as f64,
        )
    }

    /// World-space bounds of the voxel (its eight corners through to_world).
    pub fn bounds(&self) -> (Vec3, Vec3) {
        let res = self.sdf.grid.resolution();
        let c = self.corner_f();
        let mut lo = DVec3::splat(f64::INFINITY);
        let mut hi = DVec3::splat(f64::NEG_INFINITY);
        for i in 0..8 {
            let g = c + DVec3::new((i & 1) as f64, ((i >> 1) & 1) as f64, (i >> 2) as f64);
            let p = self.sdf.to_world.transform_point3(g / res);
            lo = lo.min(p);
            hi = hi.max(p);
        }
        let pad = (hi - lo).max_element() * 1e-5 + hi.abs().max(lo.abs()).max_element() * 1e-6;
        (
            (lo - DVec3::splat(pad)).as_vec3(),
            (hi + DVec3::splat(pad)).as_vec3(),
        )
    }

    /// Distance along the ray to the first surface crossing inside this voxel, in
    /// (0, tmax), or infinity.
    pub fn intersect(&self, ray: &Ray) -> f32 {
        match self.intersect_f64(ray) {
            Some(t) => t as f32,
            None => f32::INFINITY,
        }
    }

    fn intersect_f64(&self, ray: &Ray) -> Option<f64> {
        let g = &self.sdf.world_to_grid;
        let o = g.transform_point3(ray.o.as_dvec3()) - self.corner_f();
        let d = g.transform_vector3(ray.d.as_dvec3());
        // Slab test against [0, 1]³, remembering which face the ray enters and leaves by.
        let (mut t_beg, mut t_end) = (0.0f64, f64::INFINITY);
        let (mut beg_axis, mut end_axis) = (None, None);
        for a in 0..3 {
            if d[a] == 0.0 {
                if !(0.0..=1.0).contains(&o[a]) {
                    return None;
                }
                continue;
            }
            let (t0, t1) = ((0.0 - o[a]) / d[a], (1.0 - o[a]) / d[a]);
            let (near, far) = if t0 <= t1 { (t0, t1) } else { (t1, t0) };
            if near > t_beg {
                t_beg = near;
                beg_axis = Some(a);
            }
            if far < t_end {
                t_end = far;
                end_axis = Some(a);
            }
        }
        if !(t_beg < t_end) || !(t_beg < ray.tmax as f64) || !t_end.is_finite() {
            return None;
        }
        let f = self.sdf.grid.corners(self.corner.map(|c| c as i64));
        let point = |t: f64, face: Option<usize>, entering: bool| {
            let mut p = (o + d * t).clamp(DVec3::ZERO, DVec3::ONE);
            if let Some(a) = face {
                p[a] = if (d[a] > 0.0) == entering { 0.0 } else { 1.0 };
            }
            p
        };
        let p_beg = point(t_beg, beg_axis, true);
        let p_end = point(t_end, end_axis, false);
        let f_beg = trilerp(&f, p_beg);
        let f_end = trilerp(&f, p_end);
        // The interpolant along the segment, s ∈ [0, 1]; the ends are the face values.
        let seg = p_end - p_beg;
        let eval = |s: f64| {
            if s <= 0.0 {
                f_beg
            } else if s >= 1.0 {
                f_end
            } else {
                trilerp(&f, p_beg + seg * s)
            }
        };
        // The cubic through four samples (power basis in s), for its turning points.
        let (y0, y1, y2, y3) = (f_beg, eval(1.0 / 3.0), eval(2.0 / 3.0), f_end);
        let c1 = (-11.0 * y0 + 18.0 * y1 - 9.0 * y2 + 2.0 * y3) / 2.0;
        let c2 = (18.0 * y0 - 45.0 * y1 + 36.0 * y2 - 9.0 * y3) / 2.0;
        let c3 = (-9.0 * y0 + 27.0 * y1 - 27.0 * y2 + 9.0 * y3) / 2.0;
        let mut cuts = [0.0, 2.0, 2.0, 1.0];
        for (k, r) in derivative_roots(3.0 * c3, 2.0 * c2, c1)
            .into_iter()
            .enumerate()
        {
            if let Some(r) = r.filter(|r| *r > 0.0 && *r < 1.0) {
                cuts[1 + k] = r;
            }
        }
        cuts.sort_by(|a, b| a.total_cmp(b));
        let cuts: Vec<f64> = cuts.into_iter().filter(|&c| c <= 1.0).collect();
        let mut a = 0.0;
        let mut fa = f_beg;
        for &b in &cuts[1..] {
            let fb = eval(b);
            if fa * fb <= 0.0 {
                let s = refine(&eval, a, b, fa, fb);
                let t = t_beg + s * (t_end - t_beg);
                return (t > 0.0 && t < ray.tmax as f64).then_some(t);
            }
            a = b;
            fa = fb;
        }
        None
    }

    /// The hit at distance `t` (found by `intersect`).
    pub fn surface_hit(&self, ray: &Ray, t: f32) -> SurfaceHit {
        let sdf = &*self.sdf;
        let p = ray.o + ray.d * t;
        let pd = ray.o.as_dvec3() + ray.d.as_dvec3() * t as f64;
        let s = sdf.world_to_grid.transform_point3(pd);
        let local = (s - self.corner_f()).clamp(DVec3::ZERO, DVec3::ONE);
        let f = sdf.grid.corners(self.corner.map(|c| c as i64));
        let res = sdf.grid.resolution();
        let grad = trilerp_grad(&f, local) * res;
        let to_world_n = |n: DVec3| (sdf.normal_matrix * n.as_vec3()).normalize();
        let mut ng = to_world_n(grad);
        if !ng.is_finite() {
            // A vanishing gradient (a saddle exactly at the hit): any direction will do.
            ng = (ray.d * -1.0).normalize();
        }
        let mut ns = if sdf.smooth {
            to_world_n(sdf.grid.smooth_normal(s))
        } else {
            ng
        };
        if !ns.is_finite() {
            ns = ng;
        }
        SurfaceHit {
            t,
            p,
            ng,
            frame: Frame::from_normal(ns),
            uv: Vec2::ZERO,
            dp_du: Vec3::ZERO,
            dp_dv: Vec3::ZERO,
            shape: sdf.shape,
            face: 0,
            bary: Vec2::ZERO,
        }
    }
}

/// Real roots of a·x² + b·x + c (the stable form; a linear equation when a = 0).
fn derivative_roots(a: f64, b: f64, c: f64) -> [Option<f64>; 2] {
    if a == 0.0 {
        return [(b != 0.0).then(|| -c / b), None];
    }
    let disc = b * b - 4.0 * a * c;
    if !(disc >= 0.0) {
        return [None, None];
    }
    let q = -0.5 * (b + disc.sqrt().copysign(b));
    let r0 = q / a;
    let r1 = if q != 0.0 { c / q } else { r0 };
    [Some(r0), Some(r1)]
}

/// A root of `f` in [a, b], where f(a)·f(b) ≤ 0: Illinois regula falsi, bisecting when a
/// step would leave the bracket or the bracket stops shrinking.
fn refine(f: &impl Fn(f64) -> f64, mut a: f64, mut b: f64, mut fa: f64, mut fb: f64) -> f64 {
    if fa == 0.0 {
        return a;
    }
    if fb == 0.0 {
        return b;
    }
    let mut side = 0i8;
    for _ in 0..MAX_ITER {
        let width = b - a;
        if width <= 1e-12 {
            break;
        }
        let mut m = (a * fb - b * fa) / (fb - fa);
        if !(m > a && m < b) {
            m = 0.5 * (a + b);
        }
        let fm = f(m);
        if fm == 0.0 {
            return m;
        }
        if (fm < 0.0) == (fa < 0.0) {
            a = m;
            fa = fm;
            if side == -1 {
                fb *= 0.5;
            }
            side = -1;
        } else {
            b = m;
            fb = fm;
            if side == 1 {
                fa *= 0.5;
            }
            side = 1;
        }
        // Regula falsi that keeps one end: fall back to bisection for the next step.
        if b - a > 0.75 * width {
            let mid = 0.5 * (a + b);
            let fmid = f(mid);
            if fmid == 0.0 {
                return mid;
            }
            if (fmid < 0.0) == (fa < 0.0) {
                a = mid;
                fa = fmid;
            } else {
                b = mid;
                fb = fmid;
            }
            side = 0;
        }
    }
    0.5 * (a + b)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sphere_grid(n: u32) -> Arc<SdfGrid> {
        Arc::new(SdfGrid::from_fn([n; 3], |p| {
            (p - DVec3::splat(0.5)).length() - 0.3
        }))
    }

    fn voxels(grid: &Arc<SdfGrid>, to_world: DAffine3, smooth: bool) -> Vec<SdfVoxel> {
        let sdf = Arc::new(SdfShape::new(grid.clone(), to_world, smooth, 0));
        grid.occupied_voxels()
            .into_iter()
            .map(|corner| SdfVoxel {
                sdf: sdf.clone(),
                corner,
            })
            .collect()
    }

    fn first_hit(vs: &[SdfVoxel], ray: &Ray) -> Option<(f32, SurfaceHit)> {
        let mut best: Option<(f32, usize)> = None;
        for (i, v) in vs.iter().enumerate() {
            let t = v.intersect(ray);
            if t.is_finite() && best.is_none_or(|(b, _)| t < b) {
                best = Some((t, i));
            }
        }
        best.map(|(t, i)| (t, vs[i].surface_hit(ray, t)))
    }

    #[test]
    fn vol_round_trips_and_rejects_bad_files() {
        let g = SdfGrid::from_fn([3, 4, 5], |p| p.x + 2.0 * p.y - p.z);
        let bytes = write_vol(&g);
        assert_eq!(parse_vol(&bytes).unwrap(), g);
        let mut short = bytes.clone();
        short.pop();
        assert!(parse_vol(&short).unwrap_err().contains("takes"));
        let mut bad = bytes.clone();
        bad[3] = 2;
        assert!(parse_vol(&bad).unwrap_err().contains("version"));
        let mut bad = bytes.clone();
        bad[20] = 3;
        assert!(parse_vol(&bad).unwrap_err().contains("channels"));
        let mut bad = bytes.clone();
        bad[8..12].copy_from_slice(&1u32.to_le_bytes());
        assert!(parse_vol(&bad).unwrap_err().contains("at least 2"));
        // Huge dimensions are rejected by the length check, before any allocation.
        let mut bad = bytes.clone();
        for at in [8, 12, 16] {
            bad[at..at + 4].copy_from_slice(&(1u32 << 20).to_le_bytes());
        }
        assert!(parse_vol(&bad).is_err());
        let mut bad = bytes.clone();
        bad[VOL_HEADER_LEN + 8..VOL_HEADER_LEN + 12].copy_from_slice(&f32::NAN.to_le_bytes());
        assert!(parse_vol(&bad).unwrap_err().contains("sample (2, 0, 0)"));
        assert!(parse_vol(b"VOL").is_err());
        assert!(parse_vol(&[0u8; 60]).is_err());
    }

    /// A sphere's distance sampled on a grid: hits lie on the sphere within the
    /// interpolation error, the normal points outward, and no ray through the middle of the
    /// grid misses (no cracks between voxels, in particular along the voxel faces).
    #[test]
    fn sampled_sphere_is_hit_where_the_sphere_is() {
        let grid = sphere_grid(17);
        let vs = voxels(&grid, DAffine3::IDENTITY, true);
        let mut hits = 0;
        for i in 0..41 {
            for j in 0..41 {
                // Rays at and between voxel faces (multiples of 1/16 included).
                let x = 0.5 + (i as f32 - 20.0) / 80.0;
                let y = 0.5 + (j as f32 - 20.0) / 80.0;
                let ray = Ray::new(Vec3::new(x, y, -1.0), Vec3::Z, f32::INFINITY);
                let r2 = (x - 0.5).powi(2) + (y - 0.5).powi(2);
                let hit = first_hit(&vs, &ray);
                if r2 < 0.28f32.powi(2) {
                    let (t, h) = hit.unwrap_or_else(|| panic!("a crack at ({x}, {y})"));
                    hits += 1;
                    // Trilinear interpolation of |p − c| − r misses the sphere by up to
                    // about 3h²/(8r) = 5e-3 here (h = 1/16).
                    let r = (h.p - Vec3::splat(0.5)).length();
                    assert!((r - 0.3).abs() < 6e-3, "hit at radius {r}");
                    assert!((h.p - ray.o - ray.d * t).length() < 1e-5);
                    let radial = (h.p - Vec3::splat(0.5)).normalize();
                    // The analytic normal is each voxel's own gradient: on a voxel face
                    // next to the symmetry plane it leans by about h/2r.
                    assert!(h.ng.dot(radial) > 0.98, "{:?} at {:?}", h.ng, h.p);
                    assert!(h.frame.n.dot(radial) > 0.99, "{:?}", h.frame.n);
                } else if r2 > 0.32f32.powi(2) {
                    assert!(hit.is_none(), "({x}, {y}) should miss");
                }
            }
        }
        assert!(hits > 500);
    }

    /// The placement is an affine map: a scaled, rotated, translated and mirrored grid is
    /// hit at the mapped point, with normals by the inverse transpose.
    #[test]
    fn placement_maps_hits_and_normals() {
        let grid = sphere_grid(17);
        let m = DAffine3::from_translation(DVec3::new(3.0, -1.0, 2.0))
            * DAffine3::from_rotation_y(0.7)
            * DAffine3::from_scale(DVec3::new(-2.0, 2.0, 2.0));
        let vs = voxels(&grid, m, false);
        let centre = m.transform_point3(DVec3::splat(0.5)).as_vec3();
        let o = centre + Vec3::new(0.0, 0.0, -5.0);
        let (t, h) = first_hit(&vs, &Ray::new(o, Vec3::Z, f32::INFINITY)).unwrap();
        assert!((t - (5.0 - 0.6)).abs() < 0.02, "t {t}");
        assert!(h.ng.dot(-Vec3::Z) > 0.98, "{:?}", h.ng);
        // tmax is respected.
        assert!(first_hit(&vs, &Ray::new(o, Vec3::Z, 4.0)).is_none());
        // From inside, the ray finds the far wall, normal still outward.
        let (t, h) = first_hit(&vs, &Ray::new(centre, Vec3::Z, f32::INFINITY)).unwrap();
        assert!(
            (t - 0.6).abs() < 0.02 && h.ng.dot(Vec3::Z) > 0.98,
            "{t} {:?}",
            h.ng
        );
    }

    /// Hostile grids (all equal, huge, tiny, alternating signs) never panic and give finite
    /// hits or none.
    #[test]
    fn odd_grids_do_not_panic() {
        let cases: Vec<SdfGrid> = vec![
            SdfGrid {
                dims: [2, 2, 2],
                values: vec![0.0; 8],
            },
            SdfGrid {
                dims: [2, 2, 2],
                values: vec![1e30, -1e30, 1e-30, -1e-30, 0.0, 3.0, -3.0, 1e30],
            },
            SdfGrid::from_fn([5, 5, 5], |p| {
                if ((p.x * 4.0) as i32 + (p.y * 4.0) as i32) % 2 == 0 {
                    1.0
                } else {
                    -1.0
                }
            }),
        ];
        for g in cases {
            let g = Arc::new(g);
            let vs = voxels(&g, DAffine3::IDENTITY, true);
            for k in 0..50 {
                let a = k as f32 * 0.37;
                let o = Vec3::new(
                    0.5 + 2.0 * a.cos(),
                    0.5 + 2.0 * a.sin(),
                    0.5 + (a * 1.7).sin(),
                );
                let d = (Vec3::splat(0.5) - o + Vec3::new(0.1 * a.sin(), 0.0, 0.05)).normalize();
                if let Some((t, h)) = first_hit(&vs, &Ray::new(o, d, f32::INFINITY)) {
                    assert!(t.is_finite() && h.ng.is_finite() && h.frame.n.is_finite());
                }
            }
        }
    }
}
