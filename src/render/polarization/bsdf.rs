//! What every polarized BSDF shares: a BSDF's polarized model ([`PolarizedModel`], written
//! beside its scalar model in its own file under `render/bsdf/`) is built on the scalar
//! BSDF's sampling (the same directions, pdfs, lobe choices and spectral factors), so the
//! polarized mode differs from the scalar one only in what a path carries. This module turns
//! such a model and the scalar value into a world-space Mueller matrix.
//!
//! - `diffuse` (and any BSDF without a polarized model: see [`has_polarized_model`]) is an
//!   ideal depolarizer with the scalar value.
//! - `conductor` and `dielectric`: Fresnel's s/p reflectances, the retardance of reflection
//!   (conductors, total internal reflection) and the s/p transmittances, in the basis of the
//!   s direction, normalised by their unpolarized value and multiplied by the scalar weight
//!   (which already holds the specular reflectance/transmittance and the η² of refraction).
//! - `polarizer`, `retarder`: Mitsuba's ideal elements, about the surface's U direction.

use super::{Mueller, MuellerSpectrum, stokes_basis};
use crate::geometry::Frame;
use crate::render::bsdf::Bsdf;
use crate::spectral::SampledSpectrum;
use glam::Vec3;

/// Whether the BSDF has a polarized model; those that do not are depolarizing in the
/// polarized mode (bind writes a note in the render log).
pub fn has_polarized_model(b: &Bsdf) -> bool {
    b.has_polarized_model()
}

/// A Mueller matrix in the local frame with explicit bases: it maps Stokes vectors of light
/// arriving along −wo (basis `in_basis`) to light leaving along wi (basis `out_basis`).
pub struct LocalMueller {
    pub m: MuellerSpectrum,
    pub in_basis: Vec3,
    pub out_basis: Vec3,
}

/// How a BSDF changes polarization for one pair of directions.
pub enum PolarizedModel {
    /// An ideal depolarizer (any basis).
    Depolarizing,
    /// A unit-intensity-normalised Mueller matrix (multiply by the scalar weight).
    Normalised(LocalMueller),
}

/// The s direction (perpendicular to the plane of incidence) of light along `w`: the basis
/// of the Fresnel matrices.
pub fn s_axis(w: Vec3) -> Vec3 {
    let s = Vec3::Z.cross(w);
    if s.length_squared() < 1e-12 {
        Vec3::X
    } else {
        s.normalize()
    }
}

/// The model of a smooth interface from its Fresnel matrix at each wavelength index (in
/// the basis of the s direction, see [`s_axis`]), normalised to unit intensity.
pub fn fresnel_model(fresnel: impl Fn(usize) -> Mueller, wi: Vec3, wo: Vec3) -> PolarizedModel {
    PolarizedModel::Normalised(LocalMueller {
        m: MuellerSpectrum(std::array::from_fn(|i| normalised(fresnel(i)))),
        in_basis: s_axis(-wo),
        out_basis: s_axis(wi),
    })
}

/// `m` scaled to unit intensity (zero where it passes nothing).
pub fn normalised(m: Mueller) -> Mueller {
    let a = m.0[0][0];
    if a > 0.0 {
        m.scale(1.0 / a)
    } else {
        Mueller::ZERO
    }
}

/// The world-space Mueller matrix for `pol` and the scalar value `v`: from the implicit
/// basis of the light arriving along −wo to that of the light leaving along wi.
pub fn to_world(
    pol: PolarizedModel,
    v: SampledSpectrum,
    frame: &Frame,
    wi: Vec3,
    wo: Vec3,
) -> MuellerSpectrum {
    let local = match pol {
        PolarizedModel::Depolarizing => return MuellerSpectrum::depolarizer(v),
        PolarizedModel::Normalised(l) => l,
    };
    let m = local.m.scale(v);
    let in_fwd = -frame.to_world(wo);
    let out_fwd = frame.to_world(wi);
    m.rebased(
        in_fwd,
        frame.to_world(local.in_basis),
        stokes_basis(in_fwd),
        out_fwd,
        frame.to_world(local.out_basis),
        stokes_basis(out_fwd),
    )
}
