//! Polarized light transport: Stokes vectors and Mueller matrices per wavelength.
//!
//! Conventions (Mitsuba 3's, so that `stokes` images agree with its `*_polarized` variants):
//! a Stokes vector (S0, S1, S2, S3) is expressed in a reference basis: a unit vector `x`
//! perpendicular to the direction `f` the light travels, with `y = f × x`; S1 is x-minus-y
//! linear polarization, S2 is +45°-minus-−45° (the +45° axis is (x + y)/√2), S3 is
//! circular. Every direction has an implicit basis, [`stokes_basis`]; a Mueller matrix of
//! the path maps the Stokes vector of light arriving at a vertex (in the implicit basis of
//! its direction of travel) to the Stokes vector that reaches the camera.

pub mod bsdf;
pub mod fresnel;

use crate::geometry::Frame;
use crate::spectral::{N_WAVELENGTHS, SampledSpectrum};
use glam::Vec3;

/// A 4×4 Mueller matrix, row-major: `m[row][col]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mueller(pub [[f32; 4]; 4]);

impl Mueller {
    pub const ZERO: Mueller = Mueller([[0.0; 4]; 4]);
    pub const IDENTITY: Mueller = Mueller([
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ]);

    /// An ideal depolarizer passing `v` of the intensity.
    pub fn depolarizer(v: f32) -> Mueller {
        let mut m = Mueller::ZERO;
        m.0[0][0] = v;
        m
    }

    /// A linear polarizer transmitting the basis' x direction (Collett's form).
    pub fn linear_polarizer() -> Mueller {
        let a = 0.5;
        Mueller([[a, a, 0.0, 0.0], [a, a, 0.0, 0.0], [0.0; 4], [0.0; 4]])
    }

    /// An ideal circular polarizer (Chipman et al., Table 6.2): passes right-handed light
    /// (S3 = +S0), or left-handed (S3 = −S0) if `left_handed`.
    pub fn circular_polarizer(left_handed: bool) -> Mueller {
        let a = if left_handed { -0.5 } else { 0.5 };
        Mueller([[0.5, 0.0, 0.0, a], [0.0; 4], [0.0; 4], [a, 0.0, 0.0, 0.5]])
    }

    /// A linear retarder with its fast axis along x and phase difference `delta` (radians).
    pub fn linear_retarder(delta: f32) -> Mueller {
        let (s, c) = delta.sin_cos();
        Mueller([
            [1.0, 0.0, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, c, s],
            [0.0, 0.0, -s, c],
        ])
    }

    /// Re-expresses a Stokes vector in a basis turned by θ toward y, given cos 2θ, sin 2θ.
    pub fn rotator2(cos2: f32, sin2: f32) -> Mueller {
        Mueller([
            [1.0, 0.0, 0.0, 0.0],
            [0.0, cos2, sin2, 0.0],
            [0.0, -sin2, cos2, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ])
    }

    /// [`Mueller::rotator2`] for the angle `theta` (radians).
    pub fn rotator(theta: f32) -> Mueller {
        let (s, c) = (2.0 * theta).sin_cos();
        Mueller::rotator2(c, s)
    }

    /// The element `m` turned by θ about the direction of travel (toward y).
    pub fn rotated_element(theta: f32, m: &Mueller) -> Mueller {
        let r = Mueller::rotator(theta);
        r.transpose().mul(m).mul(&r)
    }

    pub fn transpose(&self) -> Mueller {
        let mut t = Mueller::ZERO;
        for (r, row) in self.0.iter().enumerate() {
            for (c, v) in row.iter().enumerate() {
                t.0[c][r] = *v;
            }
        }
        t
    }

    #[inline]
    pub fn mul(&self, o: &Mueller) -> Mueller {
        let mut out = Mueller::ZERO;
        for r in 0..4 {
            for c in 0..4 {
                out.0[r][c] = (0..4).map(|k| self.0[r][k] * o.0[k][c]).sum();
            }
        }
        out
    }

    #[inline]
    pub fn scale(&self, s: f32) -> Mueller {
        Mueller(self.0.map(|row| row.map(|v| v * s)))
    }

    #[inline]
    pub fn apply(&self, s: [f32; 4]) -> [f32; 4] {
        std::array::from_fn(|r| (0..4).map(|k| self.0[r][k] * s[k]).sum())
    }
}

/// The implicit Stokes basis of light travelling along unit vector `forward`.
#[inline]
pub fn stokes_basis(forward: Vec3) -> Vec3 {
    Frame::from_normal(forward).s
}

/// The rotator that re-expresses a Stokes vector given in basis `cur` in basis `tgt`
/// (both perpendicular to `forward`).
pub fn rotate_stokes_basis(forward: Vec3, cur: Vec3, tgt: Vec3) -> Mueller {
    let c = cur.dot(tgt);
    let s = forward.dot(cur.cross(tgt));
    let r2 = c * c + s * s;
    if !(r2 > 0.0) {
        return Mueller::IDENTITY;
    }
    Mueller::rotator2((c * c - s * s) / r2, 2.0 * c * s / r2)
}

/// One Mueller matrix per wavelength: what a polarized path carries.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MuellerSpectrum(pub [Mueller; N_WAVELENGTHS]);

impl MuellerSpectrum {
    pub const IDENTITY: MuellerSpectrum = MuellerSpectrum([Mueller::IDENTITY; N_WAVELENGTHS]);
    pub const ZERO: MuellerSpectrum = MuellerSpectrum([Mueller::ZERO; N_WAVELENGTHS]);

    pub fn depolarizer(v: SampledSpectrum) -> Self {
        MuellerSpectrum(std::array::from_fn(|i| Mueller::depolarizer(v.0[i])))
    }

    /// The same matrix at every wavelength, times a spectral factor.
    pub fn uniform(m: &Mueller, v: SampledSpectrum) -> Self {
        MuellerSpectrum(std::array::from_fn(|i| m.scale(v.0[i])))
    }

    #[inline]
    pub fn mul(&self, o: &MuellerSpectrum) -> Self {
        MuellerSpectrum(std::array::from_fn(|i| self.0[i].mul(&o.0[i])))
    }

    #[inline]
    pub fn scale(&self, v: SampledSpectrum) -> Self {
        MuellerSpectrum(std::array::from_fn(|i| self.0[i].scale(v.0[i])))
    }

    /// The intensity part (element 0,0) per wavelength.
    #[inline]
    pub fn intensity(&self) -> SampledSpectrum {
        SampledSpectrum(std::array::from_fn(|i| self.0[i].0[0][0]))
    }

    /// This matrix applied to unpolarized light of radiance `l`: its first column times l.
    #[inline]
    pub fn apply_unpolarized(&self, l: SampledSpectrum) -> StokesSpectrum {
        StokesSpectrum(std::array::from_fn(|k| {
            SampledSpectrum(std::array::from_fn(|i| self.0[i].0[k][0] * l.0[i]))
        }))
    }

    /// Mitsuba's `rotate_mueller_basis`: `self` maps Stokes vectors in basis `in_cur`
    /// (light travelling along `in_fwd`) to basis `out_cur` (along `out_fwd`); the result
    /// does the same between `in_tgt` and `out_tgt`.
    pub fn rebased(
        &self,
        in_fwd: Vec3,
        in_cur: Vec3,
        in_tgt: Vec3,
        out_fwd: Vec3,
        out_cur: Vec3,
        out_tgt: Vec3,
    ) -> Self {
        let r_in = rotate_stokes_basis(in_fwd, in_cur, in_tgt).transpose();
        let r_out = rotate_stokes_basis(out_fwd, out_cur, out_tgt);
        MuellerSpectrum(std::array::from_fn(|i| r_out.mul(&self.0[i]).mul(&r_in)))
    }
}

/// A Stokes vector per wavelength: `0[k]` is S_k at the path's wavelengths.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct StokesSpectrum(pub [SampledSpectrum; 4]);

impl StokesSpectrum {
    pub const ZERO: StokesSpectrum = StokesSpectrum([SampledSpectrum::ZERO; 4]);

    /// Re-expressed by the (wavelength-independent) Mueller matrix `m`.
    pub fn transformed(&self, m: &Mueller) -> StokesSpectrum {
        let mut out = StokesSpectrum::ZERO;
        for i in 0..N_WAVELENGTHS {
            let s = m.apply([
                self.0[0].0[i],
                self.0[1].0[i],
                self.0[2].0[i],
                self.0[3].0[i],
            ]);
            for k in 0..4 {
                out.0[k].0[i] = s[k];
            }
        }
        out
    }
}

impl std::ops::AddAssign for StokesSpectrum {
    #[inline]
    fn add_assign(&mut self, o: StokesSpectrum) {
        for k in 0..4 {
            self.0[k] += o.0[k];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: &Mueller, b: [[f32; 4]; 4], tol: f32) {
        for r in 0..4 {
            for c in 0..4 {
                assert!(
                    (a.0[r][c] - b[r][c]).abs() < tol,
                    "{a:?} vs {b:?} at {r},{c}"
                );
            }
        }
    }

    #[test]
    fn rotator_matches_mitsubas_examples() {
        // Horizontal light [1,1,0,0] seen in a frame turned by +45° is −45° light.
        let s = Mueller::rotator(45f32.to_radians()).apply([1.0, 1.0, 0.0, 0.0]);
        assert!((s[2] + 1.0).abs() < 1e-6 && s[1].abs() < 1e-6);
        // Basis [1,0,0] → [0.707,−0.707,0] about +z turns horizontal into +45°.
        let r = rotate_stokes_basis(Vec3::Z, Vec3::X, Vec3::new(1.0, -1.0, 0.0).normalize());
        let s = r.apply([1.0, 1.0, 0.0, 0.0]);
        assert!((s[2] - 1.0).abs() < 1e-6 && s[1].abs() < 1e-6, "{s:?}");
    }

    #[test]
    fn rotated_polarizer_and_retarder_match_mitsuba() {
        // Values printed by Mitsuba 3.9.1 (mueller.rotated_element(0.3, linear_polarizer())).
        let m = Mueller::rotated_element(0.3, &Mueller::linear_polarizer());
        close(
            &m,
            [
                [0.5, 0.41266781, 0.28232124, 0.0],
                [0.41266781, 0.34058943, 0.23300979, 0.0],
                [0.28232124, 0.23300979, 0.15941057, 0.0],
                [0.0; 4],
            ],
            1e-6,
        );
        close(
            &Mueller::linear_retarder(0.7),
            [
                [1.0, 0.0, 0.0, 0.0],
                [0.0, 1.0, 0.0, 0.0],
                [0.0, 0.0, 0.76484215, 0.64421767],
                [0.0, 0.0, -0.64421767, 0.76484215],
            ],
            1e-6,
        );
    }

    #[test]
    fn malus_law_on_matrices() {
        let p0 = Mueller::linear_polarizer();
        for deg in [0.0f32, 30.0, 45.0, 60.0, 90.0] {
            let p1 = Mueller::rotated_element(deg.to_radians(), &p0);
            let s = p1.mul(&p0).apply([1.0, 0.0, 0.0, 0.0]);
            let expect = 0.5 * deg.to_radians().cos().powi(2);
            assert!((s[0] - expect).abs() < 1e-6, "{deg}: {} vs {expect}", s[0]);
        }
    }
}
