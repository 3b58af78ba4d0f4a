//! The `direct` integrator: emission seen from the camera plus light that arrives at the
//! first hit straight from an emitter, estimated with `emitter_samples` emitter samples and
//! `bsdf_samples` BSDF samples per hit, combined by the power heuristic over the two
//! sampling fractions (Mitsuba's `direct`). No interreflection, no Russian roulette.

use super::bsdf::{BsdfModel, ShadingPoint};
use super::emitter::RadianceMemo;
use super::path::power_heuristic;
use super::world::World;
use crate::geometry::Ray;
use crate::sample::SampleStream;
use crate::spectral::{SampledSpectrum, Wavelengths};

#[derive(Clone, Copy, Debug)]
pub struct DirectSettings {
    pub emitter_samples: u32,
    pub bsdf_samples: u32,
    pub hide_emitters: bool,
}

/// Radiance along `ray` and alpha; like `path::li`, a dispersive BSDF sample may terminate
/// the secondary wavelengths of `wl`.
pub fn li(
    world: &World,
    settings: &DirectSettings,
    ray: Ray,
    wl: &mut Wavelengths,
    rng: &mut SampleStream,
) -> (SampledSpectrum, f32) {
    let n_emitters = world.emitters.len();
    let select_pdf = world.emitter_select_pdf();
    let mut result = SampledSpectrum::ZERO;
    let Some(hit) = world.accel.intersect(&ray) else {
        if !settings.hide_emitters {
            for e in world.emitters.iter().filter(|e| e.is_infinite()) {
                result += e.eval_infinite(ray.d, &*wl, select_pdf).0;
            }
            if let Some(bg) = &world.background {
                result += bg.eval(ray.d, &*wl);
            }
        }
        // Mitsuba 3.9.1's direct integrator: alpha is 1 where the camera ray hits a
        // surface only (an environment seen directly leaves it 0, unlike `path`).
        return (result, 0.0);
    };
    let shape = hit.shape as usize;
    let emitter_of = |shape: usize| world.shape_emitter[shape].map(|i| &world.emitters[i as usize]);
    if !settings.hide_emitters {
        if let Some(e) = emitter_of(shape) {
            result += e.eval_hit(&hit, ray.d, &*wl);
        }
    }
    let wi = hit.frame.to_local(-ray.d);
    let sp = ShadingPoint::at(&hit);
    // The BSDF's textures, read once for all emitter and BSDF samples.
    let bsdf = world.shape_bsdf[shape].at(&sp, &*wl);
    let (ne, nb) = (settings.emitter_samples, settings.bsdf_samples);
    let total = (ne + nb).max(1) as f32;
    let (frac_emitter, frac_bsdf) = (ne as f32 / total, nb as f32 / total);

    if n_emitters > 0 && !bsdf.flags().is_delta() {
        let mut radiance_memo = RadianceMemo::default();
        for _ in 0..ne {
            let u_sel = rng.next_1d();
            let u_pos = rng.next_2d();
            let Some(es) = world.sample_emitter(&hit, u_sel, u_pos, &*wl, &mut radiance_memo)
            else {
                continue;
            };
            let wo = hit.frame.to_local(es.dir);
            let (f, pdf) = bsdf.eval_pdf(&sp, wi, wo, &*wl);
            if f.is_black() || !world.reaches(&hit, &es) {
                continue;
            }
            // Mitsuba 3.9.1 averages the emitter samples of area and environment lights but
            // sums those of delta lights (point, spot, directional, projector): their light
            // comes out `emitter_samples` times as bright, and so it does here (FACTS.md).
            let w = if es.delta {
                1.0
            } else {
                power_heuristic(es.pdf * frac_emitter, pdf * frac_bsdf) / ne as f32
            };
            result += f * es.weight * w;
        }
    }

    // A BSDF ray that can see no emitter adds nothing: with no emitting shape and no sky
    // (delta lights only), its numbers are passed over unread, unless a dispersive sample
    // would still terminate secondary wavelengths.
    let seen = world.emitters_seen;
    if !seen.on_surfaces && !seen.at_infinity && !bsdf.flags().is_dispersive() {
        for _ in 0..nb {
            rng.skip_1d();
            rng.skip_2d();
        }
        return (result, 1.0);
    }
    for _ in 0..nb {
        let u1 = rng.next_1d();
        let u2 = rng.next_2d();
        let Some(bs) = bsdf.sample(&sp, wi, u1, u2, wl) else {
            continue;
        };
        let wo_world = hit.frame.to_world(bs.wo);
        if wo_world.dot(hit.ng) * bs.wo.z <= 0.0 && !bs.delta {
            continue;
        }
        let next = hit.spawn_ray(wo_world);
        let scale = 1.0 / nb as f32;
        // With no emitting shape, a BSDF ray can only see the sky: whether it escapes is
        // an any-hit question (and with no sky either, it sees nothing).
        let found = if seen.on_surfaces {
            world.accel.intersect(&next)
        } else if seen.at_infinity && world.accel.unoccluded(&next) {
            None
        } else {
            continue;
        };
        match found {
            Some(h2) => {
                if let Some(e) = emitter_of(h2.shape as usize) {
                    let le = e.eval_hit(&h2, next.d, &*wl);
                    if !le.is_black() {
                        let pdf_e = if bs.delta {
                            0.0
                        } else {
                            e.pdf_hit(&h2, hit.p, select_pdf)
                        };
                        let w = power_heuristic(bs.pdf * frac_bsdf, pdf_e * frac_emitter);
                        result += bs.weight * le * (w * scale);
                    }
                }
            }
            None => {
                for e in world.emitters.iter().filter(|e| e.is_infinite()) {
                    let (le, pdf) = e.eval_infinite(next.d, &*wl, select_pdf);
                    let pdf_e = if bs.delta { 0.0 } else { pdf };
                    let w = power_heuristic(bs.pdf * frac_bsdf, pdf_e * frac_emitter);
                    result += bs.weight * le * (w * scale);
                }
                if let Some(bg) = world.background.as_ref().filter(|_| bs.delta) {
                    result += bs.weight * bg.eval(next.d, &*wl) * scale;
                }
            }
        }
    }
    (result, 1.0)
}
