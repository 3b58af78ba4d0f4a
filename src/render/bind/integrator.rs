//! The integrator, lowered once to the settings the tracer reads (`render::world::Integrator`).

use crate::ir;
use crate::render::world::Integrator;
use crate::render::{direct, path, volpath};

/// The integrator's settings as the tracer reads them; `stokes` (the world's flag) is
/// looked through.
pub(super) fn lower_integrator(i: &ir::Integrator) -> Integrator {
    match i {
        ir::Integrator::Path {
            max_depth,
            rr_depth,
            hide_emitters,
        }
        | ir::Integrator::ParticleTracer {
            max_depth,
            rr_depth,
            hide_emitters,
        } => Integrator::Path(path::PathSettings {
            // -1 (unbounded) becomes the largest depth.
            max_depth: u32::try_from(*max_depth).unwrap_or(u32::MAX),
            rr_depth: *rr_depth,
            hide_emitters: *hide_emitters,
        }),
        ir::Integrator::Direct {
            emitter_samples,
            bsdf_samples,
            hide_emitters,
        } => Integrator::Direct(direct::DirectSettings {
            emitter_samples: *emitter_samples,
            bsdf_samples: *bsdf_samples,
            hide_emitters: *hide_emitters,
        }),
        ir::Integrator::Stokes { inner } | ir::Integrator::Moment { inner, .. } => {
            lower_integrator(inner)
        }
        ir::Integrator::VolPath {
            max_depth,
            rr_depth,
            hide_emitters,
            spectral_mis,
        } => Integrator::VolPath(volpath::VolPathSettings {
            max_depth: u32::try_from(*max_depth).unwrap_or(u32::MAX),
            rr_depth: *rr_depth,
            hide_emitters: *hide_emitters,
            spectral_mis: *spectral_mis,
        }),
    }
}
