//! A grid volume at runtime, evaluated as Mitsuba 3.9.1's `gridvolume` evaluates it in its
//! spectral variants: a point is taken to the grid's local [0, 1]³, `p·res − ½` locates it
//! between voxel centres, and the wrap mode maps indices outside the grid (clamp by
//! default). One channel is interpolated trilinearly (or taken from the nearest voxel).
//! Three channels are RGB: each voxel stores the Jakob–Hanika coefficients of rgb/s and
//! s = 2·max(rgb); a lookup interpolates the eight voxels' spectra and, separately, their
//! s, and multiplies the two (Mitsuba's order), so the majorant is the largest s.

use crate::spectral::jakob_hanika::sigmoid_eval;
use crate::spectral::{N_WAVELENGTHS, SampledSpectrum, Wavelengths};
use glam::{Mat4, Vec3};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Wrap {
    Clamp,
    Repeat,
    Mirror,
}

#[derive(Clone, Debug)]
pub struct Grid {
    /// World (the bound, camera-centred frame) to the grid's [0, 1]³.
    pub to_local: Mat4,
    pub dims: [u32; 3],
    pub trilinear: bool,
    pub wrap: Wrap,
    pub data: GridData,
    /// The largest value the grid can give (Mitsuba's `max()`, or `max_value`).
    pub max: f32,
}

#[derive(Clone, Debug)]
pub enum GridData {
    /// One value per voxel.
    Scalar(Vec<f32>),
    /// Per voxel: the sigmoid coefficients of rgb/s, and s.
    Spectral(Vec<([f32; 3], f32)>),
}

fn wrap_index(i: i64, n: i64, wrap: Wrap) -> usize {
    (match wrap {
        Wrap::Clamp => i.clamp(0, n - 1),
        Wrap::Repeat => i.rem_euclid(n),
        Wrap::Mirror => {
            let m = i.rem_euclid(2 * n);
            if m < n { m } else { 2 * n - 1 - m }
        }
    }) as usize
}

impl Grid {
    fn index(&self, x: usize, y: usize, z: usize) -> usize {
        (z * self.dims[1] as usize + y) * self.dims[0] as usize + x
    }

    /// The eight (or, nearest, one) voxels around `p` (world) and their weights.
    fn stencil(&self, p: Vec3) -> ([usize; 8], [f32; 8], usize) {
        let q = self.to_local.transform_point3(p);
        let res = Vec3::new(
            self.dims[0] as f32,
            self.dims[1] as f32,
            self.dims[2] as f32,
        );
        let n = [
            self.dims[0] as i64,
            self.dims[1] as i64,
            self.dims[2] as i64,
        ];
        if !self.trilinear {
            let v = (q * res).floor();
            let ix = [v.x as i64, v.y as i64, v.z as i64];
            let w = |a: usize| wrap_index(ix[a], n[a], self.wrap);
            return (
                [self.index(w(0), w(1), w(2)), 0, 0, 0, 0, 0, 0, 0],
                [1.0; 8],
                1,
            );
        }
        let s = q * res - Vec3::splat(0.5);
        let f = s.floor();
        let w1 = s - f;
        let i0 = [f.x as i64, f.y as i64, f.z as i64];
        let mut idx = [0usize; 8];
        let mut wt = [0f32; 8];
        for c in 0..8 {
            let (dx, dy, dz) = (c & 1, (c >> 1) & 1, (c >> 2) & 1);
            let x = wrap_index(i0[0] + dx as i64, n[0], self.wrap);
            let y = wrap_index(i0[1] + dy as i64, n[1], self.wrap);
            let z = wrap_index(i0[2] + dz as i64, n[2], self.wrap);
            idx[c] = self.index(x, y, z);
            let pick = |d: usize, w: f32| if d == 1 { w } else { 1.0 - w };
            wt[c] = pick(dx, w1.x) * pick(dy, w1.y) * pick(dz, w1.z);
        }
        (idx, wt, 8)
    }

    /// The grid's value at `p` (world) at the path's wavelengths.
    pub fn eval(&self, p: Vec3, wl: &Wavelengths) -> SampledSpectrum {
        let (idx, wt, n) = self.stencil(p);
        match &self.data {
            GridData::Scalar(v) => {
                let mut s = 0.0;
                for c in 0..n {
                    s += wt[c] * v[idx[c]];
                }
                SampledSpectrum::splat(s)
            }
            GridData::Spectral(v) => {
                let mut spec = SampledSpectrum::ZERO;
                let mut scale = 0.0;
                for c in 0..n {
                    let (coeffs, s) = v[idx[c]];
                    scale += wt[c] * s;
                    for k in 0..N_WAVELENGTHS {
                        spec.0[k] += wt[c] * sigmoid_eval(coeffs, wl.lambda[k]);
                    }
                }
                spec * scale
            }
        }
    }

    /// One number at `p` (world), as a scalar texture reads it (`eval_1`): a one-channel
    /// grid's value (an RGB grid's at 550 nm; bind refuses RGB grids where one number is read).
    pub fn eval_1(&self, p: Vec3) -> f32 {
        let wl = Wavelengths {
            lambda: [550.0; N_WAVELENGTHS],
            pdf: [1.0; N_WAVELENGTHS],
        };
        self.eval(p, &wl).0[0]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid(values: Vec<f32>, dims: [u32; 3], trilinear: bool) -> Grid {
        let max = values.iter().cloned().fold(0.0, f32::max);
        Grid {
            to_local: Mat4::IDENTITY,
            dims,
            trilinear,
            wrap: Wrap::Clamp,
            data: GridData::Scalar(values),
            max,
        }
    }

    #[test]
    fn trilinear_between_voxel_centres_and_clamped_outside() {
        let g = grid(vec![1.0, 3.0], [2, 1, 1], true);
        let wl = Wavelengths::sample_visible(0.5);
        // Voxel centres at x = 0.25 and 0.75.
        assert!((g.eval(Vec3::new(0.25, 0.5, 0.5), &wl).0[0] - 1.0).abs() < 1e-6);
        assert!((g.eval(Vec3::new(0.5, 0.5, 0.5), &wl).0[0] - 2.0).abs() < 1e-6);
        assert!((g.eval(Vec3::new(0.75, 0.2, 0.9), &wl).0[0] - 3.0).abs() < 1e-6);
        assert!((g.eval(Vec3::new(0.9, 0.5, 0.5), &wl).0[0] - 3.0).abs() < 1e-6);
        assert!((g.eval(Vec3::new(-2.0, 0.5, 0.5), &wl).0[0] - 1.0).abs() < 1e-6);
        let n = grid(vec![1.0, 3.0], [2, 1, 1], false);
        assert_eq!(n.eval(Vec3::new(0.49, 0.5, 0.5), &wl).0[0], 1.0);
        assert_eq!(n.eval(Vec3::new(0.51, 0.5, 0.5), &wl).0[0], 3.0);
    }

    #[test]
    fn wrap_modes() {
        assert_eq!(wrap_index(-1, 4, Wrap::Clamp), 0);
        assert_eq!(wrap_index(5, 4, Wrap::Repeat), 1);
        assert_eq!(wrap_index(-1, 4, Wrap::Repeat), 3);
        assert_eq!(wrap_index(4, 4, Wrap::Mirror), 3);
        assert_eq!(wrap_index(-1, 4, Wrap::Mirror), 0);
    }
}
