//! `World`: everything the integrators need to trace a scene, in runtime types only. `bind`
//! builds it (the one place that reads the scene description); the integrators and the
//! tile loop read it and never see the file it came from.

use super::bsdf::Bsdf;
use super::camera::Camera;
use super::emitter::{self, Emitter};
use super::medium::Medium;
use super::{direct, path, volpath};
use crate::film::FilmSettings;
use crate::geometry::{Accel, Ray, SurfaceHit};
use crate::sample::{Pattern, SampleStream};
use crate::spectral::{SampledSpectrum, Wavelengths};
use glam::{Vec2, Vec3};

/// Everything the integrator needs, with no trace of the file it came from.
pub struct World {
    pub accel: Accel,
    pub camera: Camera,
    /// Per shape: its BSDF and the index of its emitter, if any.
    pub shape_bsdf: Vec<Bsdf>,
    pub shape_emitter: Vec<Option<u32>>,
    /// Per shape, POV-Ray's `no_shadow`: shadow rays toward delta lights pass through it.
    /// Empty when no shape has it (then shadow rays test nothing more).
    pub shape_no_shadow: Vec<bool>,
    pub emitters: Vec<Emitter>,
    /// Seen by camera rays and specular bounces only, lighting nothing (POV's sky_sphere).
    pub background: Option<super::emitter::background::Background>,
    /// POV-Ray's fogs, over the segments camera rays and specular bounces trace.
    pub fogs: super::pov_fog::Fogs,
    /// What a ray can find of the emitters: some shape emits (a closest hit is needed to
    /// see it), some emitter lies at infinity (an escaping ray sees it). Delta lights are
    /// neither. Set with `emitters` (bind).
    pub emitters_seen: EmittersSeen,
    /// The integrator that traces camera rays (`stokes` is the flag below, around it).
    pub integrator: Integrator,
    pub film: FilmSettings,
    /// The sensor's sampler: how each batch lays out a pixel's samples.
    pub sampler: Pattern,
    /// Messages for the render log (e.g. catalogue data extended past its range).
    pub notes: Vec<String>,
    pub triangle_count: usize,
    /// Trace polarization (a polarizing element, or Stokes output asked for).
    pub polarized: bool,
    /// Some shape has a `fluorescent` BSDF: the path integrator carries a transport
    /// wavelength apart from the film's (render/path.rs).
    pub fluorescent: bool,
    /// The angular part of a fluorescent surface (white Lambertian) that the path
    /// integrator uses once it has applied the re-radiation weight.
    pub fluorescence_white: Bsdf,
    /// Write the Stokes vector S0..S3 (the `stokes` integrator).
    pub stokes: bool,
    /// Write the first and second moments under this name (the `moment` integrator).
    pub moment: Option<String>,
    /// The `aov` integrator's nested integrators and outputs (`integrator` is then its first
    /// nested one).
    pub aov: Option<super::aov::AovSetup>,
    /// The sensor's response curve (Mitsuba's `srf`), weighting the radiance per wavelength.
    pub srf: Option<crate::spectral::Spectrum>,
    /// Mitsuba's `specfilm`: the film's channels are these bands (name, sensitivity).
    pub bands: Vec<(String, crate::spectral::Spectrum)>,
    /// The participating media (empty in a scene without any: nothing else is paid).
    pub media: Vec<Medium>,
    /// Per shape (empty when the scene has no media): the media inside and outside it.
    pub shape_media: Vec<ShapeMedia>,
    /// The medium the camera sits in.
    pub camera_medium: Option<u32>,
}

/// Which emitters a ray (not next-event estimation) can reach: see `World::emitters_seen`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct EmittersSeen {
    pub on_surfaces: bool,
    pub at_infinity: bool,
}

impl EmittersSeen {
    pub fn of(shape_emitter: &[Option<u32>], emitters: &[Emitter]) -> EmittersSeen {
        EmittersSeen {
            on_surfaces: shape_emitter.iter().any(Option::is_some),
            at_infinity: emitters.iter().any(Emitter::is_infinite),
        }
    }
}

/// The media on the two sides of a shape's surface, as indices into `World::media`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ShapeMedia {
    pub interior: Option<u32>,
    pub exterior: Option<u32>,
}

impl ShapeMedia {
    /// A ray crossing the surface changes medium only if the shape names one.
    #[inline]
    pub fn is_transition(&self) -> bool {
        self.interior.is_some() || self.exterior.is_some()
    }

    /// The medium a ray leaving the surface in direction `d` enters (`ng` its normal).
    #[inline]
    pub fn target(&self, d: Vec3, ng: Vec3) -> Option<u32> {
        if d.dot(ng) > 0.0 {
            self.exterior
        } else {
            self.interior
        }
    }
}

/// The scene's integrator with its settings, lowered once by `bind` (so no sample matches
/// a description).
#[derive(Clone, Copy, Debug)]
pub enum Integrator {
    /// Path tracing (Mitsuba's `path`, and `ptracer`, whose image has the same expectation).
    Path(path::PathSettings),
    /// Direct illumination only.
    Direct(direct::DirectSettings),
    /// Path tracing through participating media (`volpath`, `volpathmis`).
    VolPath(volpath::VolPathSettings),
    /// The distance to the first surface (`depth`).
    Depth,
}

impl Integrator {
    /// The path-tracing settings this integrator amounts to (the polarized modes trace
    /// paths only). Direct illumination is a path of two segments without roulette.
    pub fn path_settings(&self) -> path::PathSettings {
        match *self {
            Integrator::Path(settings) => settings,
            Integrator::Direct(d) => path::PathSettings {
                max_depth: 2,
                rr_depth: u32::MAX,
                hide_emitters: d.hide_emitters,
            },
            Integrator::VolPath(v) => path::PathSettings {
                max_depth: v.max_depth,
                rr_depth: v.rr_depth,
                hide_emitters: v.hide_emitters,
            },
            // Never traced as a path ([`World::radiance`] answers it first).
            Integrator::Depth => path::PathSettings {
                max_depth: 1,
                rr_depth: u32::MAX,
                hide_emitters: false,
            },
        }
    }
}

impl World {
    /// The probability with which next-event estimation picks each emitter (uniform).
    pub(crate) fn emitter_select_pdf(&self) -> f32 {
        if self.emitters.is_empty() {
            0.0
        } else {
            1.0 / self.emitters.len() as f32
        }
    }

    /// Next-event estimation's emitter sample from `hit`: an emitter chosen uniformly with
    /// `u_sel`, a direction toward it with `u_pos` (visibility is [`World::reaches`], asked
    /// only when the BSDF lets the light through). `memo` keeps the path's last light
    /// radiance.
    pub(crate) fn sample_emitter(
        &self,
        hit: &SurfaceHit,
        u_sel: f32,
        u_pos: Vec2,
        wl: &Wavelengths,
        memo: &mut emitter::RadianceMemo,
    ) -> Option<emitter::EmitterSample> {
        let n = self.emitters.len();
        if n == 0 {
            return None;
        }
        // Through i32 (one instruction; f32 → usize is ~20): the same index, since
        // u_sel ≥ 0 and both casts saturate.
        let idx = ((crate::spectral::trunc_i32(u_sel * n as f32).max(0)) as usize).min(n - 1);
        self.emitters[idx].sample_with(
            &self.accel,
            hit.p,
            u_pos,
            wl,
            self.emitter_select_pdf(),
            |radiance, tc| memo.eval(idx, radiance, tc, wl),
        )
    }

    /// True when nothing blocks the light of `es` on its way to `hit`.
    pub(crate) fn reaches(&self, hit: &SurfaceHit, es: &emitter::EmitterSample) -> bool {
        let shadow = if es.infinite {
            hit.spawn_ray(es.dir)
        } else {
            hit.spawn_ray_to(es.target)
        };
        if es.delta && !self.shape_no_shadow.is_empty() {
            self.accel.unoccluded_except(&shadow, &self.shape_no_shadow)
        } else {
            self.accel.unoccluded(&shadow)
        }
    }

    /// Whether a shadow ray of `es` passes through shape `shape` (POV-Ray's `no_shadow`,
    /// which only POV's light sources, the delta lights, honour).
    #[inline]
    pub(crate) fn passes_shadow(&self, es: &emitter::EmitterSample, shape: usize) -> bool {
        es.delta && self.shape_no_shadow.get(shape) == Some(&true)
    }

    /// Radiance and alpha along a camera ray by `integrator` (scalar mode).
    fn li_by(
        &self,
        integrator: &Integrator,
        ray: Ray,
        wl: &mut Wavelengths,
        rng: &mut SampleStream,
    ) -> (SampledSpectrum, f32) {
        match integrator {
            Integrator::Direct(settings) => direct::li(self, settings, ray, wl, rng),
            Integrator::Path(settings) => path::li(self, settings, ray, wl, rng),
            Integrator::VolPath(settings) => volpath::li(self, settings, ray, wl, rng),
            Integrator::Depth => super::depth::li(self, ray),
        }
    }

    /// Radiance (S0 in the polarized mode, whose paths follow `integrator`'s path
    /// settings) and alpha along a camera ray by `integrator`.
    pub(crate) fn radiance(
        &self,
        integrator: &Integrator,
        ray: Ray,
        wl: &mut Wavelengths,
        rng: &mut SampleStream,
    ) -> (SampledSpectrum, f32) {
        let (l, alpha) = if self.polarized && !matches!(integrator, Integrator::Depth) {
            let (s, alpha) = path::li_generic::<super::polarization::MuellerSpectrum>(
                self,
                &integrator.path_settings(),
                ray,
                wl,
                rng,
            );
            (s.0[0], alpha)
        } else {
            self.li_by(integrator, ray, wl, rng)
        };
        (self.sensor_response(l, wl), alpha)
    }

    /// `l` weighted by the sensor's response curve at `wl`, if it has one.
    #[inline]
    pub(crate) fn sensor_response(&self, l: SampledSpectrum, wl: &Wavelengths) -> SampledSpectrum {
        match &self.srf {
            Some(srf) => l * srf.eval(wl),
            None => l,
        }
    }
}
