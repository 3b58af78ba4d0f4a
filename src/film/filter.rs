//! Reconstruction filters as Mitsuba defines them: box (radius ½), tent (radius 1) and
//! gaussian (stddev ½, radius 4σ, shifted so it reaches zero at the radius).
//!
//! Splatting evaluates the filter ~10 times a sample, so it reads a table (linear
//! interpolation over 2048 intervals; the largest deviation from the gaussian is < 1e-6).

use crate::ir::Filter;

const TABLE: usize = 2048;

#[derive(Clone, Debug)]
pub struct ReconstructionFilter {
    kind: Filter,
    radius: f32,
    /// The filter at |x| = i·radius/TABLE.
    table: Vec<f32>,
    scale: f32,
}

/// The filter's exact value at |x| (pixels).
fn exact(kind: Filter, x: f64) -> f64 {
    match kind {
        Filter::Box { radius } => (x <= radius) as u8 as f64,
        Filter::Tent { radius } => (1.0 - x / radius).max(0.0),
        Filter::Gaussian { stddev, radius } => {
            let alpha = -1.0 / (2.0 * stddev * stddev);
            if x > radius {
                0.0
            } else {
                ((alpha * x * x).exp() - (alpha * radius * radius).exp()).max(0.0)
            }
        }
    }
}

impl ReconstructionFilter {
    pub fn new(kind: Filter) -> Self {
        let radius = match kind {
            Filter::Box { radius } | Filter::Tent { radius } | Filter::Gaussian { radius, .. } => {
                radius
            }
        };
        let table = (0..=TABLE)
            .map(|i| exact(kind, radius * i as f64 / TABLE as f64) as f32)
            .collect();
        ReconstructionFilter {
            kind,
            radius: radius as f32,
            table,
            scale: TABLE as f32 / radius as f32,
        }
    }

    pub fn radius(&self) -> f32 {
        self.radius
    }

    /// Pixels a block needs beyond its tile so every splat lands somewhere.
    pub fn border(&self) -> u32 {
        (self.radius - 0.5).max(0.0).ceil() as u32
    }

    pub fn is_box(&self) -> bool {
        matches!(self.kind, Filter::Box { .. }) && self.radius <= 0.5
    }

    /// The 1D filter at offset x (pixels); the 2D filter is separable.
    #[inline]
    pub fn eval(&self, x: f32) -> f32 {
        let ax = x.abs();
        if !(ax <= self.radius) {
            return 0.0;
        }
        if matches!(self.kind, Filter::Box { .. }) {
            return 1.0;
        }
        let t = ax * self.scale;
        let i = (t as usize).min(TABLE - 1);
        let w = t - i as f32;
        self.table[i] * (1.0 - w) + self.table[i + 1] * w
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_matches_the_exact_filters() {
        for kind in [
            Filter::Gaussian {
                stddev: 0.5,
                radius: 2.0,
            },
            Filter::Tent { radius: 1.0 },
            Filter::Gaussian {
                stddev: 1.0,
                radius: 4.0,
            },
        ] {
            let f = ReconstructionFilter::new(kind);
            let r = f.radius() as f64;
            for i in 0..=10_000 {
                let x = -1.1 * r + 2.2 * r * i as f64 / 10_000.0;
                let got = f.eval(x as f32) as f64;
                assert!(
                    (got - exact(kind, x.abs())).abs() < 2e-6,
                    "{kind:?} at {x}: {got}"
                );
            }
        }
        let b = ReconstructionFilter::new(Filter::Box { radius: 0.5 });
        assert_eq!((b.eval(0.49), b.eval(0.51)), (1.0, 0.0));
    }
}
