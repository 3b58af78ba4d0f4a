//! The volumetric path integrator: Mitsuba 3.9.1's `volpath` and `volpathmis`, spectrally.
//!
//! What it reproduces of Mitsuba's semantics:
//! - a path carries the medium it is in (the camera's, then whatever each crossed shape
//!   names on the side the path leaves to: `interior` against the normal, `exterior`
//!   along it; a shape naming neither changes nothing);
//! - a bounce is a real scattering in a medium or a surface event that is not a straight
//!   pass-through (`null`, a `mask`'s transparent part, `thindielectric`'s transmission):
//!   those are crossed without counting toward `max_depth`, and shadow rays pass them,
//!   weighted by what they let through (`bsdf::null::null_transmission`);
//! - next-event estimation from surfaces with a smooth lobe and from medium scatterings
//!   (when the medium's `sample_emitters` is on), MIS by the power heuristic on the
//!   directional densities; an emitter reached after a chain of delta events (or a medium
//!   without emitter sampling) counts in full.
//!
//! Distances are sampled at the hero wavelength (index 0 of the eight). Heterogeneous
//! media are tracked against a constant majorant μ (null collisions), homogeneous ones in
//! closed form. With `volpath` each event is weighted by its value over the hero's density
//! alone, exactly as Mitsuba's volpath does (the same events, the same weights: where
//! Mitsuba's majorant falls below σt, e.g. an RGB `constvolume`, whose `max()` is the mean
//! of its spectrum, its result is what spektral reproduces). With `volpathmis` the
//! wavelengths' path densities are combined by the balance heuristic (spectral MIS, as
//! Mitsuba's volpathmis and pbrt-v4 do): wavelength k's value over the mean of all
//! its wavelengths' path densities, with densities clamped to valid probabilities; chromatic media then do
//! not drive the hero's colour noise up, and a wavelength the hero cannot scatter at is
//! still estimated. Shadow rays use the closed-form transmittance in homogeneous media
//! and ratio tracking against the majorant in heterogeneous ones (Mitsuba's expectation,
//! less noise).

use super::bsdf::null::{is_pass_through, null_transmission};
use super::bsdf::{BsdfModel, ShadingPoint};
use super::emitter::EmitterSample;
use super::medium::emission::emitted;
use super::medium::{Coefficients, Medium};
use super::path::power_heuristic;
use super::world::{ShapeMedia, World};
use crate::geometry::{Ray, SHADOW_EPSILON, SurfaceHit};
use crate::sample::SampleStream;
use crate::spectral::{N_WAVELENGTHS, SampledSpectrum, Wavelengths};
use glam::Vec3;

/// Settings of `volpath` / `volpathmis`.
#[derive(Clone, Copy, Debug)]
pub struct VolPathSettings {
    /// Longest path in bounces + 1 (`u32::MAX` for unbounded); null crossings do not count.
    pub max_depth: u32,
    pub rr_depth: u32,
    pub hide_emitters: bool,
    /// `volpathmis`: weight the wavelengths by the spectral MIS of their densities.
    pub spectral_mis: bool,
}

/// Straight crossings (null surfaces) a path or shadow ray may make in a row before it is
/// given up: a guard against rays trapped between coincident surfaces.
const MAX_CROSSINGS: u32 = 1024;
/// Tentative collisions one segment may take in a heterogeneous medium before the path
/// is given up (a majorant of 10⁶ per unit over a unit-length box is 10⁶ steps).
const MAX_NULL_COLLISIONS: u32 = 4_000_000;

/// What a path has gathered: `beta` = f/p of the events so far with p the density they
/// were sampled with (the hero's), and, with spectral MIS, `ratio` = p_k/p_hero, the other
/// wavelengths' path densities relative to it. Wavelength k's estimate is beta_k over the
/// mean of the ratios (the balance heuristic over the hero choices).
#[derive(Clone, Copy, Debug)]
struct Throughput {
    beta: SampledSpectrum,
    ratio: SampledSpectrum,
    mis: bool,
}

impl Throughput {
    fn new(mis: bool) -> Self {
        Throughput {
            beta: SampledSpectrum::ONE,
            ratio: SampledSpectrum::ONE,
            mis,
        }
    }

    /// The path's weight at its wavelengths (`wl` tells whether the secondary ones
    /// were terminated: then only the hero's own density counts).
    #[inline]
    fn value(&self, wl: &Wavelengths) -> SampledSpectrum {
        if !self.mis || wl.secondary_terminated() {
            return self.beta;
        }
        let m = self.ratio.average();
        if m > 0.0 && m.is_finite() {
            self.beta * (1.0 / m)
        } else {
            SampledSpectrum::ZERO
        }
    }

    /// An event whose integrand is `f` and whose density was `p_used` (what it was
    /// sampled with); `p_all` is each wavelength's density of the same event.
    #[inline]
    fn event(&mut self, f: SampledSpectrum, p_used: f32, p_all: SampledSpectrum) {
        if !(p_used > 0.0 && p_used.is_finite()) {
            self.beta = SampledSpectrum::ZERO;
            return;
        }
        self.beta = (self.beta * f * (1.0 / p_used)).finite_or_zero();
        if self.mis {
            self.ratio = (self.ratio * p_all * (1.0 / p_used)).finite_or_zero();
            // Keep the ratios near 1 (the estimate is invariant to scaling both).
            let m = self.ratio.max_value();
            if m > 0.0 && !(1e-8..=1e8).contains(&m) {
                self.ratio = self.ratio * (1.0 / m);
                self.beta = self.beta * (1.0 / m);
            }
        }
    }

    fn scale(&mut self, s: SampledSpectrum) {
        self.beta = self.beta * s;
    }
}

#[inline]
fn exp_neg(sigma: SampledSpectrum, t: f32) -> SampledSpectrum {
    // σ = 0 over an infinite distance transmits nothing in Mitsuba (exp(NaN) fails its
    // density test); ∞·0 is made 0 here and the caller sees a zero density.
    sigma.map(|s| {
        let x = s * t;
        if x.is_nan() { 0.0 } else { (-x).exp() }
    })
}

/// Samples the segment [0, t_end] of `o + t·d` in medium `m`: a real scattering (its
/// position) or None when the path reaches the segment's end; `thr` takes the events'
/// weights. Heterogeneous media take null collisions until one is real.
fn track(
    m: &Medium,
    thr: &mut Throughput,
    o: Vec3,
    d: Vec3,
    t_end: f32,
    wl: &Wavelengths,
    rng: &mut SampleStream,
) -> Option<Vec3> {
    let mu = m.combined_extinction(wl);
    let mut t_start = 0.0f32;
    for _ in 0..MAX_NULL_COLLISIONS {
        let (t0, t1) = m.interval(o + d * t_start, d, t_end - t_start)?;
        let (t0, t1) = (t_start + t0, t_start + t1);
        let u = rng.next_1d();
        let t = t0 - (1.0 - u).ln() / mu.0[0];
        if !(t < t1) {
            free_flight(m, thr, mu, t_end - t0);
            return None;
        }
        let p = o + d * t;
        let c = m.coefficients(p, wl);
        let real = m.homogeneous || rng.next_1d() < c.sigma_t.0[0] / mu.0[0];
        collision(m, thr, mu, exp_neg(mu, t - t0), c, real);
        if real {
            return Some(p);
        }
        if thr.beta.is_black() {
            return None;
        }
        t_start = t;
    }
    thr.beta = SampledSpectrum::ZERO;
    None
}

/// No collision over `len`: the free-flight probability e^(−μ·len), at every wavelength.
#[inline]
fn free_flight(m: &Medium, thr: &mut Throughput, mu: SampledSpectrum, len: f32) {
    if m.spectral {
        let tr = exp_neg(mu, len);
        thr.event(tr, tr.0[0], tr);
    }
}

/// A tentative collision after the free flight `tr` with coefficients `c`, real or null
/// (`real` the hero's choice), weighted as the integrator's estimator says.
fn collision(
    m: &Medium,
    thr: &mut Throughput,
    mu: SampledSpectrum,
    tr: SampledSpectrum,
    c: Coefficients,
    real: bool,
) {
    let sigma_n = if m.homogeneous {
        SampledSpectrum::ZERO
    } else {
        mu - c.sigma_t
    };
    if !m.spectral {
        // Mitsuba's shortcut for a medium without spectral extinction: σs/σt.
        if real {
            thr.scale(c.sigma_s.safe_div(c.sigma_t));
        }
    } else if thr.mis {
        // Clamped probabilities: what the hero's choice really was, and each wavelength's
        // density of the same event.
        let mut prob_real = SampledSpectrum::ONE;
        for k in 0..N_WAVELENGTHS {
            if mu.0[k] > 0.0 {
                prob_real.0[k] = (c.sigma_t.0[k] / mu.0[k]).clamp(0.0, 1.0);
            }
        }
        let prob = if real {
            prob_real
        } else {
            SampledSpectrum::ONE - prob_real
        };
        let p_all = mu * tr * prob;
        let f = tr * if real { c.sigma_s } else { sigma_n };
        thr.event(f, p_all.0[0], p_all);
    } else {
        // Mitsuba's volpath: tr/(tr₀·μ₀), then σs·μ₀/σt₀ or σn·μ₀/σn₀.
        let (f, p0) = if real {
            (tr * c.sigma_s, tr.0[0] * c.sigma_t.0[0])
        } else {
            (tr * sigma_n, tr.0[0] * sigma_n.0[0])
        };
        thr.event(f, p0, SampledSpectrum::ONE);
    }
}

/// A homogeneous medium's segment: the collision distance is drawn first and the scene
/// intersected only up to it (as Mitsuba does), which keeps short segments cheap. Returns
/// the surface reached (if any) and the scattering point (if any).
fn homogeneous_segment(
    world: &World,
    m: &Medium,
    thr: &mut Throughput,
    ray: &Ray,
    wl: &Wavelengths,
    rng: &mut SampleStream,
) -> (Option<SurfaceHit>, Option<Vec3>) {
    let mu = m.combined_extinction(wl);
    let t = -(1.0 - rng.next_1d()).ln() / mu.0[0];
    let hit = world
        .accel
        .intersect(&Ray::new(ray.o, ray.d, t.min(ray.tmax)));
    if let Some(h) = hit {
        free_flight(m, thr, mu, h.t);
        return (Some(h), None);
    }
    if !(t < ray.tmax) {
        free_flight(m, thr, mu, f32::INFINITY);
        return (None, None);
    }
    let p = ray.o + ray.d * t;
    let c = m.coefficients(p, wl);
    collision(m, thr, mu, exp_neg(mu, t), c, true);
    (None, Some(p))
}

/// The transmittance of `m` along [0, len] of `o + t·d`: closed form when homogeneous,
/// ratio tracking against the majorant otherwise (unbiased whatever the majorant).
fn transmittance(
    m: &Medium,
    o: Vec3,
    d: Vec3,
    len: f32,
    wl: &Wavelengths,
    rng: &mut SampleStream,
) -> SampledSpectrum {
    let Some((t0, t1)) = m.interval(o, d, len) else {
        return SampledSpectrum::ONE;
    };
    if m.homogeneous {
        let sigma = m.combined_extinction(wl);
        let sigma = if m.spectral {
            sigma
        } else {
            SampledSpectrum::splat(sigma.0[0])
        };
        return exp_neg(sigma, t1 - t0);
    }
    let mu = m.majorant;
    if !(mu > 0.0) {
        return SampledSpectrum::ONE;
    }
    let mut w = SampledSpectrum::ONE;
    let mut t = t0;
    for _ in 0..MAX_NULL_COLLISIONS {
        t -= (1.0 - rng.next_1d()).ln() / mu;
        if !(t < t1) {
            return w;
        }
        let sigma_t = m.coefficients(o + d * t, wl).sigma_t;
        let sigma_t = if m.spectral {
            sigma_t
        } else {
            SampledSpectrum::splat(sigma_t.0[0])
        };
        w = w * (SampledSpectrum::splat(mu) - sigma_t) * (1.0 / mu);
        // Russian roulette once little is left (|w| may exceed 1 where σt > μ).
        let big = w.0.iter().fold(0.0f32, |a, v| a.max(v.abs()));
        if big == 0.0 {
            return SampledSpectrum::ZERO;
        }
        if big < 0.1 {
            let q = big / 0.1;
            if rng.next_1d() >= q {
                return SampledSpectrum::ZERO;
            }
            w = w * (1.0 / q);
        }
    }
    SampledSpectrum::ZERO
}

/// What arrives along the shadow ray of `es` from `from` (in `medium`): transmittance
/// through media and across pass-through surfaces; zero at any other surface.
fn shadow(
    world: &World,
    from: Vec3,
    mut medium: Option<u32>,
    es: &EmitterSample,
    wl: &Wavelengths,
    rng: &mut SampleStream,
) -> SampledSpectrum {
    // Aimed at the emitter's point from `from` itself (an offset surface point), not along
    // `es.dir` (drawn from the unoffset point): off by the offset, a ray grazing the
    // emitter's face would end inside it and be blocked by the emitter itself.
    let (d, mut remaining) = if es.infinite {
        (es.dir, f32::INFINITY)
    } else {
        let to = es.target - from;
        let dist = to.length();
        if !(dist > 0.0) {
            return SampledSpectrum::ZERO;
        }
        (to / dist, dist * (1.0 - SHADOW_EPSILON))
    };
    let mut o = from;
    let mut tr = SampledSpectrum::ONE;
    for _ in 0..MAX_CROSSINGS {
        let hit = world.accel.intersect(&Ray::new(o, d, remaining));
        let t_hit = hit.as_ref().map_or(remaining, |h| h.t);
        if let Some(mi) = medium {
            tr = tr * transmittance(&world.media[mi as usize], o, d, t_hit, wl, rng);
            if tr.is_black() {
                return tr;
            }
        }
        let Some(h) = hit else {
            return tr;
        };
        let shape = h.shape as usize;
        if !world.passes_shadow(es, shape) {
            let sp = ShadingPoint::at(&h);
            let wi = h.frame.to_local(-d);
            tr = tr * null_transmission(&world.shape_bsdf[shape], &sp, wi, wl);
            if tr.is_black() {
                return tr;
            }
        }
        let sm = shape_media(world, shape);
        if sm.is_transition() {
            medium = sm.target(d, h.ng);
        }
        let next = h.offset_origin(d);
        remaining -= (next - o).length();
        o = next;
        if !(remaining > 0.0) {
            return tr;
        }
    }
    SampledSpectrum::ZERO
}

#[inline]
fn shape_media(world: &World, shape: usize) -> ShapeMedia {
    world.shape_media.get(shape).copied().unwrap_or_default()
}

/// An emitter sample toward point `p` (uniform choice of emitter, as `path`).
fn sample_emitter(
    world: &World,
    p: Vec3,
    wl: &Wavelengths,
    rng: &mut SampleStream,
) -> Option<EmitterSample> {
    let n = world.emitters.len();
    let u_sel = rng.next_1d();
    let u_pos = rng.next_2d();
    if n == 0 {
        return None;
    }
    let idx = ((u_sel * n as f32) as usize).min(n - 1);
    world.emitters[idx].sample(&world.accel, p, u_pos, wl, world.emitter_select_pdf())
}

/// Radiance and alpha along a camera ray.
pub fn li(
    world: &World,
    settings: &VolPathSettings,
    mut ray: Ray,
    wl: &mut Wavelengths,
    rng: &mut SampleStream,
) -> (SampledSpectrum, f32) {
    let select_pdf = world.emitter_select_pdf();
    let has_env = world.emitters.iter().any(|e| e.is_infinite());
    let mut result = SampledSpectrum::ZERO;
    let mut thr = Throughput::new(settings.spectral_mis);
    let mut medium = world.camera_medium;
    let mut eta = 1.0f32;
    let mut depth = 0u32;
    // Mitsuba's `specular_chain`: an emitter reached now counts in full (no NEE could
    // have found it).
    let mut specular_chain = !settings.hide_emitters;
    // Every bounce so far a delta one (no medium scattering): a background is seen.
    let mut all_delta = true;
    let mut prev_p = ray.o;
    let mut prev_pdf = 1.0f32;
    let mut valid = !settings.hide_emitters && has_env;
    let mut crossings = 0u32;

    while depth < settings.max_depth {
        // POV-Ray's fog is applied after the media, in front of them (as POV-Ray does).
        let fog_from = (all_delta && !world.fogs.is_empty()).then(|| (ray, thr.value(wl)));
        // An emitting medium's light along the segment (its own estimate: the scattering
        // sampled below estimates the rest of the segment's integral).
        if let Some(m) = medium
            .map(|mi| &world.media[mi as usize])
            .filter(|m| m.emission.is_some() && !(depth == 0 && settings.hide_emitters))
        {
            let t_end = world.accel.intersect(&ray).map_or(ray.tmax, |h| h.t);
            result += thr.value(wl) * emitted(m, ray.o, ray.d, t_end, wl, rng);
        }
        // ---------------- The medium the ray travels in, and the surface it reaches.
        let (hit, scatter) = match medium.map(|mi| &world.media[mi as usize]) {
            None => (world.accel.intersect(&ray), None),
            Some(m) if m.homogeneous => homogeneous_segment(world, m, &mut thr, &ray, wl, rng),
            Some(m) => {
                let hit = world.accel.intersect(&ray);
                let t_surface = hit.as_ref().map_or(f32::INFINITY, |h| h.t);
                (hit, track(m, &mut thr, ray.o, ray.d, t_surface, wl, rng))
            }
        };
        if let Some((seg, before)) = fog_from {
            let t = match (scatter, &hit) {
                (Some(p), _) => (p - seg.o).length() / seg.d.length(),
                (None, Some(h)) => h.t,
                (None, None) => f32::INFINITY,
            };
            let (added, kept) = world.fogs.along(seg.o, seg.d, t, wl);
            result += before * added;
            thr.beta = thr.beta * kept;
        }
        if let Some(mi) = medium {
            let m = &world.media[mi as usize];
            if thr.beta.is_black() {
                break;
            }
            if let Some(p) = scatter {
                depth += 1;
                valid = true;
                if depth >= settings.max_depth {
                    break;
                }
                specular_chain = !m.sample_emitters;
                all_delta = false;
                if m.sample_emitters {
                    if let Some(es) = sample_emitter(world, p, wl, rng) {
                        let phase_pdf = m.phase.pdf(ray.d, es.dir);
                        let tr = shadow(world, p, medium, &es, wl, rng);
                        if !tr.is_black() {
                            let w = if es.delta {
                                1.0
                            } else {
                                power_heuristic(es.pdf, phase_pdf)
                            };
                            result += thr.value(wl) * es.weight * tr * (phase_pdf * w);
                        }
                    }
                }
                let u1 = rng.next_1d();
                let u2 = rng.next_2d();
                let Some((wo, pdf)) = m.phase.sample(ray.d, u1, u2) else {
                    break;
                };
                prev_p = p;
                prev_pdf = pdf;
                ray = Ray::new(p, wo, f32::INFINITY);
                crossings = 0;
                if !roulette(&mut thr, eta, depth, settings, wl, rng) {
                    break;
                }
                continue;
            }
        }

        // ---------------- The surface (or the environment) at the segment's end.
        let count_direct = depth == 0 || specular_chain;
        let hidden = depth == 0 && settings.hide_emitters;
        let Some(h) = hit else {
            if !hidden {
                for e in world.emitters.iter().filter(|e| e.is_infinite()) {
                    let (le, pdf) = e.eval_infinite(ray.d, wl, select_pdf);
                    let w = if count_direct {
                        1.0
                    } else {
                        power_heuristic(prev_pdf, pdf)
                    };
                    result += thr.value(wl) * le * w;
                }
                if let Some(bg) = world.background.as_ref().filter(|_| all_delta) {
                    result += thr.value(wl) * bg.eval(ray.d, wl);
                }
            }
            break;
        };
        let shape = h.shape as usize;
        if let Some(ei) = world.shape_emitter[shape] {
            if !hidden {
                let e = &world.emitters[ei as usize];
                let le = e.eval_hit(&h, ray.d, wl);
                if !le.is_black() {
                    let w = if count_direct {
                        1.0
                    } else {
                        power_heuristic(prev_pdf, e.pdf_hit(&h, prev_p, select_pdf))
                    };
                    result += thr.value(wl) * le * w;
                }
            }
        }

        let sm = shape_media(world, shape);
        let sp = ShadingPoint::at(&h);
        let bsdf = world.shape_bsdf[shape].at(&sp, wl);
        let wi = h.frame.to_local(-ray.d);

        // Next-event estimation, from surfaces with a smooth lobe.
        if !bsdf.flags().is_delta() && depth + 1 < settings.max_depth {
            if let Some(es) = sample_emitter(world, h.p, wl, rng) {
                let wo = h.frame.to_local(es.dir);
                let (f, pdf) = bsdf.eval_pdf(&sp, wi, wo, wl);
                if !f.is_black() {
                    let start = if sm.is_transition() {
                        sm.target(es.dir, h.ng)
                    } else {
                        medium
                    };
                    let tr = shadow(world, h.offset_origin(es.dir), start, &es, wl, rng);
                    if !tr.is_black() {
                        let w = if es.delta {
                            1.0
                        } else {
                            power_heuristic(es.pdf, pdf)
                        };
                        result += thr.value(wl) * f * es.weight * tr * w;
                    }
                }
            }
        }

        // BSDF sampling.
        let u1 = rng.next_1d();
        let u2 = rng.next_2d();
        let Some(bs) = bsdf.sample(&sp, wi, u1, u2, wl) else {
            break;
        };
        let wo_world = h.frame.to_world(bs.wo);
        if wo_world.dot(h.ng) * bs.wo.z <= 0.0 && !bs.delta {
            break;
        }
        thr.scale(bs.weight);
        eta *= bs.eta;
        if sm.is_transition() {
            medium = sm.target(wo_world, h.ng);
        }
        ray = h.spawn_ray(wo_world);
        if is_pass_through(&bs, wi) {
            crossings += 1;
            if crossings > MAX_CROSSINGS {
                break;
            }
            continue;
        }
        crossings = 0;
        depth += 1;
        valid = true;
        // From the ray's offset origin, as in `path` (`bs.pdf` is its direction's density).
        prev_p = ray.o;
        prev_pdf = bs.pdf;
        specular_chain = bs.delta;
        all_delta &= bs.delta;
        if !roulette(&mut thr, eta, depth, settings, wl, rng) {
            break;
        }
    }
    (result, if valid { 1.0 } else { 0.0 })
}

/// Russian roulette after a bounce (Mitsuba: beyond `rr_depth`, survival
/// min(max(throughput)·η², 0.95)); false when the path ends.
fn roulette(
    thr: &mut Throughput,
    eta: f32,
    depth: u32,
    settings: &VolPathSettings,
    wl: &Wavelengths,
    rng: &mut SampleStream,
) -> bool {
    let m = thr.value(wl).max_value();
    if !(m > 0.0 && m.is_finite()) {
        return false;
    }
    if depth > settings.rr_depth {
        let q = (m * eta * eta).min(0.95);
        if rng.next_1d() >= q {
            return false;
        }
        thr.scale(SampledSpectrum::splat(1.0 / q));
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::medium::Field;
    use crate::render::medium::grid::{Grid, GridData, Wrap};
    use crate::render::medium::phase::PhaseFunction;
    use crate::spectral::Spectrum;
    use glam::Mat4;
    use std::sync::Arc;

    /// A heterogeneous medium over the unit cube: a 4×3×2 density grid times `scale`.
    fn grid_medium(scale: f32) -> Medium {
        let values: Vec<f32> = (0..24).map(|i| 0.2 + (i % 7) as f32 * 0.3).collect();
        let max = values.iter().cloned().fold(0.0, f32::max);
        Medium {
            homogeneous: false,
            sigma_t: Field::Grid(Arc::new(Grid {
                to_local: Mat4::IDENTITY,
                dims: [4, 3, 2],
                trilinear: true,
                wrap: Wrap::Clamp,
                data: GridData::Scalar(values),
                max,
            })),
            albedo: Field::Constant(Spectrum::constant(0.0)),
            scale,
            majorant: scale * max,
            bounds: Some((Vec3::ZERO, Vec3::ONE)),
            spectral: true,
            sample_emitters: true,
            phase: PhaseFunction::Isotropic,
            emission: None,
            description: String::new(),
        }
    }

    /// ∫σt along the ray by the midpoint rule (the grid's own interpolation), inside the
    /// unit cube.
    fn optical_depth(m: &Medium, o: Vec3, d: Vec3, len: f32, wl: &Wavelengths) -> f32 {
        let n = 20_000;
        (0..n)
            .map(|i| {
                let p = o + d * (i as f32 + 0.5) * len / n as f32;
                // The medium is only inside its bounds.
                let inside = p.cmpge(Vec3::ZERO).all() && p.cmple(Vec3::ONE).all();
                if inside {
                    m.coefficients(p, wl).sigma_t.0[0] * len / n as f32
                } else {
                    0.0
                }
            })
            .sum()
    }

    /// Ratio tracking (shadow rays) and delta tracking (a path through an absorbing medium:
    /// the fraction that gets through) both estimate exp(−∫σt): they agree with it and with
    /// each other, within 4 standard errors.
    #[test]
    fn ratio_and_delta_tracking_agree_with_the_optical_depth() {
        let m = grid_medium(1.7);
        let wl = Wavelengths::sample_visible(0.4);
        let o = Vec3::new(-0.5, 0.3, 0.4);
        let d = Vec3::new(1.0, 0.2, 0.1).normalize();
        let len = 3.0;
        let exact = (-optical_depth(&m, o, d, len, &wl)).exp() as f64;
        let n = 40_000;
        let mut rng = SampleStream::new(11, 0, 0);
        let (mut ratio, mut ratio2, mut delta) = (0.0f64, 0.0f64, 0.0f64);
        for _ in 0..n {
            let r = transmittance(&m, o, d, len, &wl, &mut rng).0[0] as f64;
            ratio += r;
            ratio2 += r * r;
            let mut thr = Throughput::new(false);
            let scattered = track(&m, &mut thr, o, d, len, &wl, &mut rng);
            if scattered.is_none() {
                delta += thr.beta.0[0] as f64;
            }
        }
        let (ratio, delta) = (ratio / n as f64, delta / n as f64);
        let se_ratio = ((ratio2 / n as f64 - ratio * ratio) / n as f64).sqrt();
        let se_delta = (delta * (1.0 - delta) / n as f64).sqrt();
        assert!(
            (ratio - exact).abs() < 4.0 * se_ratio + 1e-4,
            "ratio {ratio} vs {exact}"
        );
        assert!(
            (delta - exact).abs() < 4.0 * se_delta + 1e-4,
            "delta {delta} vs {exact}"
        );
        assert!(
            exact > 0.05 && exact < 0.6,
            "a useful optical depth: {exact}"
        );
    }

    /// Homogeneous transmittance is exp(−σt(λ)·d) at each wavelength, exactly.
    #[test]
    fn homogeneous_transmittance_per_wavelength() {
        let sigma = Spectrum::pointwise(vec![360.0, 830.0], vec![0.5, 3.0]).unwrap();
        let m = Medium {
            homogeneous: true,
            sigma_t: Field::Constant(sigma.clone()),
            albedo: Field::Constant(Spectrum::constant(0.5)),
            scale: 2.0,
            majorant: 0.0,
            bounds: None,
            spectral: true,
            sample_emitters: true,
            phase: PhaseFunction::Isotropic,
            emission: None,
            description: String::new(),
        };
        let wl = Wavelengths::sample_visible(0.77);
        let mut rng = SampleStream::new(1, 2, 3);
        let t = transmittance(&m, Vec3::ZERO, Vec3::X, 0.4, &wl, &mut rng);
        for k in 0..N_WAVELENGTHS {
            let e = (-2.0 * sigma.eval_at(wl.lambda[k]) * 0.4).exp();
            assert!(
                (t.0[k] - e).abs() < 1e-6,
                "λ {}: {} vs {e}",
                wl.lambda[k],
                t.0[k]
            );
        }
        // Nothing to cross: nothing lost; an infinite distance through it: all lost.
        assert_eq!(
            transmittance(&m, Vec3::ZERO, Vec3::X, 0.0, &wl, &mut rng),
            SampledSpectrum::ONE
        );
        assert!(transmittance(&m, Vec3::ZERO, Vec3::X, f32::INFINITY, &wl, &mut rng).is_black());
    }

    /// The spectral-MIS weight is the balance heuristic: beta over the mean of the
    /// wavelengths' density ratios, and the hero's own weight once the others are gone.
    #[test]
    fn throughput_weights() {
        let mut t = Throughput::new(true);
        // Four densities repeated over the lanes (the means below are those of the four).
        let lanes = |four: [f32; 4]| SampledSpectrum(std::array::from_fn(|k| four[k % 4]));
        let p = lanes([2.0, 1.0, 4.0, 1.0]);
        t.event(SampledSpectrum::splat(3.0), 2.0, p);
        // beta = 3/2; ratios p/p₀ = (1, ½, 2, ½), mean 1: value 1.5.
        let mut wl = Wavelengths::sample_visible(0.2);
        assert!((t.value(&wl).0[1] - 1.5).abs() < 1e-6);
        t.event(SampledSpectrum::ONE, 1.0, lanes([1.0, 4.0, 1.0, 2.0]));
        // ratios (1, 2, 2, 1): mean 1.5.
        assert!((t.value(&wl).0[0] - 1.0).abs() < 1e-6);
        wl.terminate_secondary();
        assert!((t.value(&wl).0[0] - 1.5).abs() < 1e-6);
        // A zero density kills the path rather than dividing by it.
        t.event(SampledSpectrum::ONE, 0.0, SampledSpectrum::ONE);
        assert!(t.value(&wl).is_black());
    }
}
