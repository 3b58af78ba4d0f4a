//! Participating media at runtime (Mitsuba's `homogeneous` and `heterogeneous`): their
//! coefficients at a point and wavelengths, the majorant distance sampling is done
//! against, and the bounds a heterogeneous medium lives in. The volumetric integrator
//! (`render/volpath.rs`) samples and weights the events; this module answers what the
//! medium is where.

pub mod density;
pub mod emission;
pub mod grid;
pub mod phase;

use crate::spectral::{SampledSpectrum, Spectrum, Wavelengths};
use glam::Vec3;
use grid::Grid;
use phase::PhaseFunction;
use std::sync::Arc;

/// A quantity over space.
#[derive(Clone, Debug)]
pub enum Field {
    /// The same spectrum everywhere.
    Constant(Spectrum),
    Grid(Arc<Grid>),
    /// POV-Ray's media densities: a value times density patterns at the point.
    Density(Arc<density::DensityField>),
}

impl Field {
    #[inline]
    pub fn eval(&self, p: Vec3, wl: &Wavelengths) -> SampledSpectrum {
        match self {
            Field::Constant(s) => s.eval(wl),
            Field::Grid(g) => g.eval(p, wl),
            Field::Density(d) => d.eval(p, wl),
        }
    }

    /// One number at `p` (a scalar texture's `eval_1`).
    #[inline]
    pub fn eval_1(&self, p: Vec3) -> f32 {
        match self {
            Field::Constant(s) => s.is_constant().unwrap_or_else(|| s.eval_at(550.0)),
            Field::Grid(g) => g.eval_1(p),
            Field::Density(d) => {
                let wl = Wavelengths {
                    lambda: [550.0; crate::spectral::N_WAVELENGTHS],
                    pdf: [1.0; crate::spectral::N_WAVELENGTHS],
                };
                d.eval(p, &wl).0[0]
            }
        }
    }
}

#[derive(Clone, Debug)]
pub struct Medium {
    /// σt constant in space: distances are sampled per wavelength in closed form, with no
    /// null collisions.
    pub homogeneous: bool,
    /// σt before `scale`.
    pub sigma_t: Field,
    pub albedo: Field,
    pub scale: f32,
    /// Heterogeneous media: the constant majorant (scale times the largest σt, as Mitsuba's
    /// `scale · sigma_t.max()`; where σt exceeds it, Mitsuba's estimator is what spektral
    /// reproduces).
    pub majorant: f32,
    /// Heterogeneous media live only inside the bounds of their σt volume (world AABB).
    pub bounds: Option<(Vec3, Vec3)>,
    /// Mitsuba's `has_spectral_extinction`.
    pub spectral: bool,
    pub sample_emitters: bool,
    pub phase: PhaseFunction,
    /// Radiance emitted per unit length (POV-Ray's media emission), if any.
    pub emission: Option<Field>,
    /// For `info` and notes: the plugin and what its volumes are.
    pub description: String,
}

/// The coefficients at a point.
#[derive(Clone, Copy, Debug)]
pub struct Coefficients {
    pub sigma_t: SampledSpectrum,
    pub sigma_s: SampledSpectrum,
}

impl Medium {
    /// σt and σs = σt·albedo at `p`.
    #[inline]
    pub fn coefficients(&self, p: Vec3, wl: &Wavelengths) -> Coefficients {
        let sigma_t = self.sigma_t.eval(p, wl) * self.scale;
        let sigma_s = sigma_t * self.albedo.eval(p, wl);
        Coefficients { sigma_t, sigma_s }
    }

    /// The extinction distances are sampled against, per wavelength: σt itself for a
    /// homogeneous medium (it is the same everywhere), the constant majorant otherwise.
    #[inline]
    pub fn combined_extinction(&self, wl: &Wavelengths) -> SampledSpectrum {
        if self.homogeneous {
            self.sigma_t.eval(Vec3::ZERO, wl) * self.scale
        } else {
            SampledSpectrum::splat(self.majorant)
        }
    }

    /// The part [t0, t1] of the ray `o + t·d`, t ∈ [0, tmax], where the medium can
    /// interact (None if the ray misses the bounds).
    pub fn interval(&self, o: Vec3, d: Vec3, tmax: f32) -> Option<(f32, f32)> {
        let Some((lo, hi)) = self.bounds else {
            return Some((0.0, tmax));
        };
        let inv = d.recip();
        let a = (lo - o) * inv;
        let b = (hi - o) * inv;
        // NaN (0·∞ on an axis-parallel ray in a face) counts as no constraint.
        let (mut t0, mut t1) = (0.0f32, tmax);
        for k in 0..3 {
            let (near, far) = if a[k] <= b[k] {
                (a[k], b[k])
            } else {
                (b[k], a[k])
            };
            if !near.is_nan() {
                t0 = t0.max(near);
            }
            if !far.is_nan() {
                t1 = t1.min(far);
            }
        }
        (t0 <= t1).then_some((t0, t1))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn hetero(bounds: Option<(Vec3, Vec3)>) -> Medium {
        Medium {
            homogeneous: bounds.is_none(),
            sigma_t: Field::Constant(Spectrum::constant(2.0)),
            albedo: Field::Constant(Spectrum::constant(0.5)),
            scale: 1.5,
            majorant: 3.0,
            bounds,
            spectral: true,
            sample_emitters: true,
            phase: PhaseFunction::Isotropic,
            emission: None,
            description: String::new(),
        }
    }

    #[test]
    fn coefficients_and_bounds() {
        let wl = Wavelengths::sample_visible(0.1);
        let m = hetero(Some((Vec3::ZERO, Vec3::ONE)));
        let c = m.coefficients(Vec3::splat(0.5), &wl);
        assert!((c.sigma_t.0[1] - 3.0).abs() < 1e-6 && (c.sigma_s.0[3] - 1.5).abs() < 1e-6);
        assert_eq!(m.combined_extinction(&wl), SampledSpectrum::splat(3.0));
        let (t0, t1) = m
            .interval(Vec3::new(-1.0, 0.5, 0.5), Vec3::X, 10.0)
            .unwrap();
        assert!((t0 - 1.0).abs() < 1e-6 && (t1 - 2.0).abs() < 1e-6);
        assert!(
            m.interval(Vec3::new(-1.0, 2.0, 0.5), Vec3::X, 10.0)
                .is_none()
        );
        // Stopped short of the box: nothing.
        assert!(
            m.interval(Vec3::new(-1.0, 0.5, 0.5), Vec3::X, 0.5)
                .is_none()
        );
        let h = hetero(None);
        assert_eq!(h.interval(Vec3::ZERO, Vec3::Y, 4.0), Some((0.0, 4.0)));
        assert_eq!(h.combined_extinction(&wl), SampledSpectrum::splat(3.0));
    }
}
