//! `twosided`: a BSDF on each side of the surface; the back one sees mirrored directions
//! (its +z is the surface's −z), and polarized, mirrored Stokes bases.

use super::{BsdfFlags, BsdfModel, BsdfSample, ShadingPoint};
use crate::geometry::Frame;
use crate::render::polarization::bsdf::{LocalMueller, PolarizedModel};
use crate::spectral::{SampledSpectrum, Wavelengths};
use glam::{Vec2, Vec3};

/// `Bsdf::TwoSided` at one shading point: the two sides' shaded values (or, nested deeper
/// than [`super::Bsdf::at`] shades, the sides themselves).
#[derive(Clone, Copy, Debug)]
pub struct TwoSided<B> {
    pub front: B,
    pub back: B,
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

/// The back side's Mueller matrix seen from the front: mirroring turns y = f × x into −y,
/// which flips S2 and S3: conjugate by diag(1, 1, −1, −1).
fn mirror_local(l: LocalMueller) -> LocalMueller {
    let d = [1.0f32, 1.0, -1.0, -1.0];
    let mut m = l.m;
    for mm in m.0.iter_mut() {
        for r in 0..4 {
            for c in 0..4 {
                mm.0[r][c] *= d[r] * d[c];
            }
        }
    }
    LocalMueller {
        m,
        in_basis: mirror(l.in_basis),
        out_basis: mirror(l.out_basis),
    }
}

impl<B> TwoSided<B> {
    /// `call` on the side `wi` arrives from, with the directions that side sees.
    fn on_side<R>(&self, wi: Vec3, wo: Vec3, call: impl FnOnce(&B, Vec3, Vec3) -> R) -> R {
        match side(wi) {
            Side::Front => call(&self.front, wi, wo),
            Side::Back => call(&self.back, mirror(wi), mirror(wo)),
        }
    }
}

impl<B: BsdfModel> BsdfModel for TwoSided<B> {
    fn flags(&self) -> BsdfFlags {
        self.front.flags() | self.back.flags()
    }

    fn eval(&self, sp: &ShadingPoint, wi: Vec3, wo: Vec3, wl: &Wavelengths) -> SampledSpectrum {
        self.on_side(wi, wo, |b, wi, wo| b.eval(sp, wi, wo, wl))
    }

    fn pdf(&self, sp: &ShadingPoint, wi: Vec3, wo: Vec3, wl: &Wavelengths) -> f32 {
        self.on_side(wi, wo, |b, wi, wo| b.pdf(sp, wi, wo, wl))
    }

    fn eval_pdf(
        &self,
        sp: &ShadingPoint,
        wi: Vec3,
        wo: Vec3,
        wl: &Wavelengths,
    ) -> (SampledSpectrum, f32) {
        self.on_side(wi, wo, |b, wi, wo| b.eval_pdf(sp, wi, wo, wl))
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

    fn polarized_model(
        &self,
        sp: &ShadingPoint,
        frame: &Frame,
        wi: Vec3,
        wo: Vec3,
        wl: &Wavelengths,
    ) -> PolarizedModel {
        if wi.z >= 0.0 {
            self.front.polarized_model(sp, frame, wi, wo, wl)
        } else {
            // The back BSDF sees mirrored directions.
            let mframe = Frame {
                s: frame.s,
                t: frame.t,
                n: -frame.n,
            };
            match self
                .back
                .polarized_model(sp, &mframe, mirror(wi), mirror(wo), wl)
            {
                PolarizedModel::Normalised(l) => PolarizedModel::Normalised(mirror_local(l)),
                PolarizedModel::Depolarizing => PolarizedModel::Depolarizing,
            }
        }
    }
}
