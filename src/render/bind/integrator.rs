//! The integrator, lowered once to the settings the tracer reads (`render::world::Integrator`).

use crate::ir;
use crate::render::aov::AovSetup;
use crate::render::world::Integrator;
use crate::render::{direct, path, volpath};
use glam::DVec3;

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
        // The film's image is the first nested integrator's; without one it is black and
        // nothing is traced but the AOVs' camera rays.
        ir::Integrator::Aov { integrators, .. } => match integrators.first() {
            Some((_, inner)) => lower_integrator(inner),
            None => lower_integrator(&ir::Integrator::Path {
                max_depth: -1,
                rr_depth: 5,
                hide_emitters: false,
            }),
        },
        ir::Integrator::Depth => Integrator::Depth,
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

/// The `aov` integrator's nested integrators and outputs, with their channel names.
pub(super) fn bind_aov(i: &ir::Integrator, camera_origin: DVec3) -> Option<AovSetup> {
    let ir::Integrator::Aov {
        outputs,
        integrators,
    } = i
    else {
        return None;
    };
    Some(AovSetup {
        integrators: integrators
            .iter()
            .map(|(name, i)| (name.clone(), lower_integrator(i)))
            .collect(),
        outputs: outputs
            .iter()
            .map(|o| {
                let names = o
                    .kind
                    .components()
                    .iter()
                    .map(|c| format!("{}.{c}", o.name))
                    .collect();
                (names, o.kind)
            })
            .collect(),
        scene_origin: camera_origin.as_vec3(),
    })
}
