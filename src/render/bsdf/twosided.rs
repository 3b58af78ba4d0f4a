//! `twosided`: a BSDF on each side of the surface; the back one sees mirrored directions
//! (its +z is the surface's −z).

use super::{Bsdf, BsdfFlags, BsdfModel, BsdfSample, ShadingPoint};
use crate::spectral::{SampledSpectrum, Wavelengths};
use glam::{Vec2, Vec3};

/// `Bsdf::TwoSided`'s fields, borrowed (bind builds the variant; this is its model).
#[derive(Clone, Copy, Debug)]
pub struct TwoSided<'a> {
    pub front: &'a Bsdf,
    pub back: &'a Bsdf,
}

pub(crate) enum Side {
    Front,
    Back,
}

/// The side `wi` arrives from (grazing counts as the front).
pub(crate) fn side(wi: Vec3) -> Side {
    if wi.z >= 0.0 { Side::Front } else { Side::Back }
}

pub(crate) fn mirror(v: Vec3) -> Vec3 {
    Vec3::new(v.x, v.y, -v.z)
}

impl BsdfModel for TwoSided<'_> {
    fn flags(&self) -> BsdfFlags {
        self.front.flags() | self.back.flags()
    }

    fn eval(&self, sp: &ShadingPoint, wi: Vec3, wo: Vec3, wl: &Wavelengths) -> SampledSpectrum {
        match side(wi) {
            Side::Front => self.front.eval(sp, wi, wo, wl),
            Side::Back => self.back.eval(sp, mirror(wi), mirror(wo), wl),
        }
    }

    fn pdf(&self, sp: &ShadingPoint, wi: Vec3, wo: Vec3, wl: &Wavelengths) -> f32 {
        match side(wi) {
            Side::Front => self.front.pdf(sp, wi, wo, wl),
            Side::Back => self.back.pdf(sp, mirror(wi), mirror(wo), wl),
        }
    }

    fn eval_pdf(
        &self,
        sp: &ShadingPoint,
        wi: Vec3,
        wo: Vec3,
        wl: &Wavelengths,
    ) -> (SampledSpectrum, f32) {
        match side(wi) {
            Side::Front => self.front.eval_pdf(sp, wi, wo, wl),
            Side::Back => self.back.eval_pdf(sp, mirror(wi), mirror(wo), wl),
        }
    }

    fn sample(
        &self,
        sp: &ShadingPoint,
        wi: Vec3,
        u_lobe: f32,
        u_dir: Vec2,
        wl: &mut Wavelengths,
    ) -> Option<BsdfSample> {
        match side(wi) {
            Side::Front => self.front.sample(sp, wi, u_lobe, u_dir, wl),
            Side::Back => self
                .back
                .sample(sp, mirror(wi), u_lobe, u_dir, wl)
                .map(|mut s| {
                    s.wo = mirror(s.wo);
                    s
                }),
        }
    }
}
