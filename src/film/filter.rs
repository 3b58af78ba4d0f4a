//! Reconstruction filters as Mitsuba defines them: box (radius ½), tent (radius 1) and
//! gaussian (stddev ½, radius 4σ, shifted so it reaches zero at the radius).

use crate::ir::Filter;

#[derive(Clone, Copy, Debug)]
pub struct ReconstructionFilter {
    kind: Filter,
    radius: f32,
    /// −1/(2σ²) and the gaussian's value at the radius, for the gaussian.
    alpha: f32,
    offset: f32,
}

impl ReconstructionFilter {
    pub fn new(kind: Filter) -> Self {
        match kind {
            Filter::Box { radius } => ReconstructionFilter {
                kind,
                radius: radius as f32,
                alpha: 0.0,
                offset: 0.0,
            },
            Filter::Tent { radius } => ReconstructionFilter {
                kind,
                radius: radius as f32,
                alpha: 0.0,
                offset: 0.0,
            },
            Filter::Gaussian { stddev, radius } => {
                let alpha = (-1.0 / (2.0 * stddev * stddev)) as f32;
                let r = radius as f32;
                ReconstructionFilter {
                    kind,
                    radius: r,
                    alpha,
                    offset: (alpha * r * r).exp(),
                }
            }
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
        if ax > self.radius {
            return 0.0;
        }
        match self.kind {
            Filter::Box { .. } => 1.0,
            Filter::Tent { .. } => 1.0 - ax / self.radius,
            Filter::Gaussian { .. } => ((self.alpha * x * x).exp() - self.offset).max(0.0),
        }
    }
}
