//! `thindielectric`: a thin slab of dielectric (a window pane), as in Mitsuba 3. Light is
//! reflected mirror-like or passes straight through (no refraction offset is modelled);
//! the reflectance sums the slab's internal bounces: R' = R + T²R/(1 − R²) = 2R/(1 + R),
//! T' = 1 − R'. Both lobes are delta.
//!
//! With a catalogue glass R depends on λ but the directions do not: all the wavelengths
//! continue, the lobe is chosen by the hero's R' and the others weighted by their own
//! R'/R'_hero or T'/T'_hero.

use super::{BsdfFlags, BsdfModel, BsdfSample, ShadingPoint};
use crate::render::texture::Tex;
use crate::spectral::{N_WAVELENGTHS, SampledSpectrum, Spectrum, Wavelengths};
use glam::{Vec2, Vec3};

#[derive(Clone, Debug)]
pub struct ThinDielectric {
    pub eta: f32,
    pub dispersion: Option<Spectrum>,
    pub reflectance: Tex,
    pub transmittance: Tex,
}

pub use crate::optics::thin_reflectance;

impl ThinDielectric {
    /// R' at each wavelength.
    pub fn reflectance_per_lambda(&self, cos_theta: f32, wl: &Wavelengths) -> SampledSpectrum {
        let mut r = SampledSpectrum::ZERO;
        for i in 0..N_WAVELENGTHS {
            let eta = match &self.dispersion {
                Some(c) => c.eval_at(wl.lambda[i]),
                None => self.eta,
            };
            r.0[i] = thin_reflectance(cos_theta, eta);
        }
        r
    }

    pub fn flags(&self) -> BsdfFlags {
        let f = BsdfFlags::DELTA_REFLECTION | BsdfFlags::DELTA_TRANSMISSION;
        if self.dispersion.is_some() {
            f | BsdfFlags::DISPERSIVE
        } else {
            f
        }
    }

    pub fn at(&self, sp: &ShadingPoint, wl: &Wavelengths) -> ThinDielectricAt<'_> {
        ThinDielectricAt {
            m: self,
            reflectance: self.reflectance.eval(sp, wl),
            transmittance: self.transmittance.eval(sp, wl),
        }
    }
}

/// A `ThinDielectric` at one shading point: its textures evaluated.
#[derive(Clone, Copy, Debug)]
pub struct ThinDielectricAt<'a> {
    pub m: &'a ThinDielectric,
    pub reflectance: SampledSpectrum,
    pub transmittance: SampledSpectrum,
}

impl BsdfModel for ThinDielectricAt<'_> {
    fn flags(&self) -> BsdfFlags {
        self.m.flags()
    }

    delta_lobes_only!();

    fn sample(
        &self,
        _sp: &ShadingPoint,
        wi: Vec3,
        u1: f32,
        _u_dir: Vec2,
        wl: &mut Wavelengths,
    ) -> Option<BsdfSample> {
        let wl = &*wl;
        let r = self.m.reflectance_per_lambda(wi.z, wl);
        let rh = r.0[0];
        let (wo, pdf, weight) = if u1 <= rh {
            (
                Vec3::new(-wi.x, -wi.y, wi.z),
                rh,
                r * (1.0 / rh) * self.reflectance,
            )
        } else {
            let t = SampledSpectrum::ONE - r;
            (-wi, 1.0 - rh, t * (1.0 / (1.0 - rh)) * self.transmittance)
        };
        if !(pdf > 0.0) || !weight.is_finite() {
            return None;
        }
        Some(BsdfSample {
            wo,
            pdf,
            weight,
            delta: true,
            eta: 1.0,
        })
    }
}
