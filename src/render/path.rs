//! The path integrator: unidirectional path tracing with next-event estimation, MIS with
//! the power heuristic, and Mitsuba's Russian roulette. It sees spectra only.
//!
//! The loop is generic over what a path carries ([`Carrier`]): a `SampledSpectrum`
//! throughput in the scalar mode, or one Mueller matrix per wavelength in the polarized
//! mode (like Mitsuba's templated Spectrum). The scalar instance is the same code as
//! before the polarized mode existed.

use super::bsdf::{BsdfModel, BsdfSample, ShadedBsdf, ShadingPoint};
use super::emitter::RadianceMemo;
use super::polarization::{self, MuellerSpectrum, StokesSpectrum};
use super::world::World;
use crate::geometry::{Frame, Ray};
use crate::sample::SampleStream;
use crate::spectral::{SampledSpectrum, Wavelengths};
use glam::{Vec2, Vec3};

/// What a path carries from the camera to its current vertex.
pub trait Carrier: Copy {
    /// What the path accumulates: radiance, or a Stokes vector per wavelength.
    type Radiance: Copy + Default + std::ops::AddAssign;
    fn one() -> Self;
    /// Unpolarized radiance `l` arriving through this throughput, times `w`.
    fn add_unpolarized(&self, l: SampledSpectrum, w: f32) -> Self::Radiance;
    /// This throughput followed by an interaction of value `m`.
    fn then(&self, m: &Self) -> Self;
    fn scaled(&self, s: f32) -> Self;
    /// This throughput through a depolarizing filter of value `s` per wavelength.
    fn filtered(&self, s: SampledSpectrum) -> Self;
    /// The largest intensity over the wavelengths (for Russian roulette).
    fn max_intensity(&self) -> f32;
    fn is_black(&self) -> bool;
    /// The BSDF's value as this carrier, and its pdf.
    fn bsdf_eval_pdf(
        b: &ShadedBsdf,
        sp: &ShadingPoint,
        frame: &Frame,
        wi: Vec3,
        wo: Vec3,
        wl: &Wavelengths,
    ) -> (Self, f32);
    fn bsdf_sample(
        b: &ShadedBsdf,
        sp: &ShadingPoint,
        frame: &Frame,
        wi: Vec3,
        u1: f32,
        u2: Vec2,
        wl: &mut Wavelengths,
    ) -> Option<(BsdfSample, Self)>;
}

impl Carrier for SampledSpectrum {
    type Radiance = SampledSpectrum;
    #[inline]
    fn one() -> Self {
        SampledSpectrum::ONE
    }
    #[inline]
    fn add_unpolarized(&self, l: SampledSpectrum, w: f32) -> SampledSpectrum {
        *self * l * w
    }
    #[inline]
    fn then(&self, m: &Self) -> Self {
        *self * *m
    }
    #[inline]
    fn scaled(&self, s: f32) -> Self {
        *self * s
    }
    #[inline]
    fn filtered(&self, s: SampledSpectrum) -> Self {
        *self * s
    }
    #[inline]
    fn max_intensity(&self) -> f32 {
        self.max_value()
    }
    #[inline]
    fn is_black(&self) -> bool {
        SampledSpectrum::is_black(*self)
    }
    #[inline]
    fn bsdf_eval_pdf(
        b: &ShadedBsdf,
        sp: &ShadingPoint,
        _frame: &Frame,
        wi: Vec3,
        wo: Vec3,
        wl: &Wavelengths,
    ) -> (Self, f32) {
        b.eval_pdf(sp, wi, wo, wl)
    }
    #[inline]
    fn bsdf_sample(
        b: &ShadedBsdf,
        sp: &ShadingPoint,
        _frame: &Frame,
        wi: Vec3,
        u1: f32,
        u2: Vec2,
        wl: &mut Wavelengths,
    ) -> Option<(BsdfSample, Self)> {
        b.sample(sp, wi, u1, u2, wl).map(|bs| (bs, bs.weight))
    }
}

impl Carrier for MuellerSpectrum {
    type Radiance = StokesSpectrum;
    fn one() -> Self {
        MuellerSpectrum::IDENTITY
    }
    fn add_unpolarized(&self, l: SampledSpectrum, w: f32) -> StokesSpectrum {
        self.apply_unpolarized(l * w)
    }
    fn then(&self, m: &Self) -> Self {
        self.mul(m)
    }
    fn scaled(&self, s: f32) -> Self {
        self.scale(SampledSpectrum::splat(s))
    }
    fn filtered(&self, s: SampledSpectrum) -> Self {
        self.scale(s)
    }
    fn max_intensity(&self) -> f32 {
        self.intensity().max_value()
    }
    fn is_black(&self) -> bool {
        self.intensity().is_black()
    }
    fn bsdf_eval_pdf(
        b: &ShadedBsdf,
        sp: &ShadingPoint,
        frame: &Frame,
        wi: Vec3,
        wo: Vec3,
        wl: &Wavelengths,
    ) -> (Self, f32) {
        (
            b.eval_polarized(sp, frame, wi, wo, wl),
            b.pdf(sp, wi, wo, wl),
        )
    }
    fn bsdf_sample(
        b: &ShadedBsdf,
        sp: &ShadingPoint,
        frame: &Frame,
        wi: Vec3,
        u1: f32,
        u2: Vec2,
        wl: &mut Wavelengths,
    ) -> Option<(BsdfSample, Self)> {
        b.sample_polarized(sp, frame, wi, u1, u2, wl)
    }
}

/// Settings of the `path` integrator.
#[derive(Clone, Copy, Debug)]
pub struct PathSettings {
    /// Longest path in segments; `u32::MAX` for unbounded.
    pub max_depth: u32,
    pub rr_depth: u32,
    pub hide_emitters: bool,
}

#[inline]
pub(crate) fn power_heuristic(a: f32, b: f32) -> f32 {
    let (a2, b2) = (a * a, b * b);
    if a2 + b2 == 0.0 || !a2.is_finite() {
        return if a2.is_infinite() { 1.0 } else { 0.0 };
    }
    a2 / (a2 + b2)
}

/// Radiance arriving along `ray` at the path's wavelengths, and alpha (did the camera ray
/// hit anything).
///
/// A dispersive interface may terminate the secondary wavelengths of `wl`; the caller must
/// weight the result with `wl` as it is afterwards.
pub fn li(
    world: &World,
    settings: &PathSettings,
    ray: Ray,
    wl: &mut Wavelengths,
    rng: &mut SampleStream,
) -> (SampledSpectrum, f32) {
    li_generic::<SampledSpectrum>(world, settings, ray, wl, rng)
}

/// Polarized [`li`]: the Stokes vector per wavelength arriving along `ray`, in the basis
/// whose x axis is `ray.d × up` (Mitsuba's `stokes` integrator, `up` the camera's +y).
pub fn li_stokes(
    world: &World,
    settings: &PathSettings,
    ray: Ray,
    up: Vec3,
    wl: &mut Wavelengths,
    rng: &mut SampleStream,
) -> (StokesSpectrum, f32) {
    let d = ray.d;
    let (s, alpha) = li_generic::<MuellerSpectrum>(world, settings, ray, wl, rng);
    let fwd = -d;
    let r = polarization::rotate_stokes_basis(fwd, polarization::stokes_basis(fwd), d.cross(up));
    (s.transformed(&r), alpha)
}

/// The path loop for either carrier.
pub fn li_generic<T: Carrier>(
    world: &World,
    settings: &PathSettings,
    mut ray: Ray,
    wl: &mut Wavelengths,
    rng: &mut SampleStream,
) -> (T::Radiance, f32) {
    let n_emitters = world.emitters.len();
    let select_pdf = world.emitter_select_pdf();
    let mut result = T::Radiance::default();
    let mut throughput = T::one();
    let mut eta = 1.0f32;
    let mut depth = 0u32;
    let mut prev_p = ray.o;
    let mut prev_pdf = 1.0f32;
    let mut prev_delta = true;
    // Every bounce so far a delta one: a background is seen (POV-Ray's sky_sphere shows in
    // mirrors and through glass, never by light that met a diffuse surface).
    let mut specular_chain = true;
    let mut alpha = 0.0;
    // The wavelengths light travels at. The film keeps `wl` (the camera sample's
    // wavelengths: radiance is converted to XYZ with those); a fluorescent surface changes
    // the transport wavelength to the excitation one it samples, so emitters and BSDFs
    // beyond it are evaluated at `twl`. Without fluorescence the two stay equal.
    let mut twl = *wl;
    let mut radiance_memo = RadianceMemo::default();

    loop {
        let hit = world.accel.intersect(&ray);
        let visible_emitters = !(settings.hide_emitters && depth == 0);
        // POV-Ray's fog, on the segments POV-Ray traces (camera and specular rays).
        if specular_chain && !world.fogs.is_empty() {
            let t = hit.as_ref().map_or(f32::INFINITY, |h| h.t);
            let (added, kept) = world.fogs.along(ray.o, ray.d, t, &twl);
            result += throughput.add_unpolarized(added, 1.0);
            throughput = throughput.filtered(kept);
        }
        let Some(hit) = hit else {
            // Escaped: infinite emitters.
            if visible_emitters {
                for e in world.emitters.iter().filter(|e| e.is_infinite()) {
                    let (le, pdf) = e.eval_infinite(ray.d, &twl, select_pdf);
                    let w = if prev_delta {
                        1.0
                    } else {
                        power_heuristic(prev_pdf, pdf)
                    };
                    result += throughput.add_unpolarized(le, w);
                }
                if let Some(bg) = world.background.as_ref().filter(|_| specular_chain) {
                    result += throughput.add_unpolarized(bg.eval(ray.d, &twl), 1.0);
                }
            }
            if depth == 0
                && !settings.hide_emitters
                && (world.emitters.iter().any(|e| e.is_infinite()) || world.background.is_some())
            {
                alpha = 1.0;
            }
            break;
        };
        if depth == 0 {
            alpha = 1.0;
        }
        let shape = hit.shape as usize;

        // Emission hit by this segment.
        if let Some(ei) = world.shape_emitter[shape] {
            if visible_emitters {
                let e = &world.emitters[ei as usize];
                let le = e.eval_hit(&hit, ray.d, &twl);
                if !le.is_black() {
                    let w = if prev_delta {
                        1.0
                    } else {
                        power_heuristic(prev_pdf, e.pdf_hit(&hit, prev_p, select_pdf))
                    };
                    result += throughput.add_unpolarized(le, w);
                }
            } else if settings.hide_emitters && depth == 0 {
                // Camera rays pass through hidden emitters and see what lies behind them.
                alpha = 0.0;
                ray = Ray::new(hit.offset_origin(ray.d), ray.d, ray.tmax - hit.t);
                continue;
            }
        }

        if depth + 1 >= settings.max_depth {
            break;
        }
        let mut bsdf = &world.shape_bsdf[shape];
        let wi = hit.frame.to_local(-ray.d);
        if world.fluorescent {
            if let Some(m) = bsdf.fluorescence() {
                // Re-radiation: light leaving at the emission wavelength λ_o came in at an
                // excitation λ_i drawn from the row M(λ_o, ·) (the diagonal keeps λ_o).
                // One bundle cannot follow eight excitations: keep the hero only.
                twl.terminate_secondary();
                let u = rng.next_2d();
                let Some(s) = m.sample_excitation(twl.lambda[0], [u.x, u.y]) else {
                    break;
                };
                throughput = throughput.scaled(s.weight);
                twl.lambda = [s.lambda; crate::spectral::N_WAVELENGTHS];
                // The angular part: Lambertian; the spectral weight is applied above.
                bsdf = &world.fluorescence_white;
            }
        }
        let sp = ShadingPoint::at(&hit);
        // The BSDF's textures, read once for emitter sampling, MIS and BSDF sampling.
        let bsdf = bsdf.at(&sp, &twl);

        // Next-event estimation.
        if n_emitters > 0 && !bsdf.flags().is_delta() {
            let u_sel = rng.next_1d();
            let u_pos = rng.next_2d();
            if let Some(es) = world.sample_emitter(&hit, u_sel, u_pos, &twl, &mut radiance_memo) {
                let wo = hit.frame.to_local(es.dir);
                let (f, pdf) = T::bsdf_eval_pdf(&bsdf, &sp, &hit.frame, wi, wo, &twl);
                if !f.is_black() && world.reaches(&hit, &es) {
                    let w = if es.delta {
                        1.0
                    } else {
                        power_heuristic(es.pdf, pdf)
                    };
                    result += throughput.then(&f).add_unpolarized(es.weight, w);
                }
            }
        }

        // BSDF sampling.
        let u1 = rng.next_1d();
        let u2 = rng.next_2d();
        let Some((bs, weight)) = T::bsdf_sample(&bsdf, &sp, &hit.frame, wi, u1, u2, &mut twl)
        else {
            break;
        };
        let wo_world = hit.frame.to_world(bs.wo);
        // Shading normals can send a sample through the geometric surface: drop it.
        if wo_world.dot(hit.ng) * bs.wo.z <= 0.0 && !bs.delta {
            break;
        }
        throughput = throughput.then(&weight);
        eta *= bs.eta;
        prev_pdf = bs.pdf;
        prev_delta = bs.delta;
        specular_chain &= bs.delta;
        ray = hit.spawn_ray(wo_world);
        // MIS at the next hit measures the emitter's density from where this ray starts
        // (the offset origin), as `bs.pdf` is the density of its direction: measured from
        // the unoffset point, the direction to the hit tilts off `wo` by the offset, and in
        // a closed emitting sphere the BSDF weight fell 0.07% short of 1 − the NEE weight.
        prev_p = ray.o;
        depth += 1;

        // Russian roulette (Mitsuba: on the throughput times η², capped at 0.95).
        let tmax = throughput.max_intensity();
        if tmax <= 0.0 || !tmax.is_finite() {
            break;
        }
        if depth >= settings.rr_depth {
            let q = (tmax * eta * eta).min(0.95);
            if rng.next_1d() >= q {
                break;
            }
            throughput = throughput.scaled(1.0 / q);
        }
    }
    if twl.secondary_terminated() {
        wl.terminate_secondary();
    }
    (result, alpha)
}
