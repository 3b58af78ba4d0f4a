//! `polarizer`, `retarder` and `circular` (Mitsuba 3's ideal linear polarizer, linear
//! retarder and circular polarizer): sheets that light passes straight through (a null interaction: a forward delta), which
//! change only its polarization (their polarized models are Mitsuba's ideal elements, about
//! the shading frame's first axis, which is the surface's ∂p/∂u made perpendicular to the
//! shading normal, as Mitsuba's Gram–Schmidt frame is: on any shape); in the scalar mode (never used for a scene that has one,
//! as these switch the polarized mode on) they behave as Mitsuba's unpolarized variants
//! do: a polarizer passes half the light, a retarder all of it (times `transmittance`), a
//! circular polarizer half. A circular polarizer's matrix is the same in every basis
//! perpendicular to the light (it is invariant to rotations about it), so it needs no axis:
//! it passes right-handed light (S3 > 0 in Mitsuba's convention, light travelling along wi)
//! or, `left_handed`, left-handed light.

use super::{BsdfFlags, BsdfModel, BsdfSample, ShadingPoint};
use crate::geometry::Frame;
use crate::render::polarization::bsdf::{LocalMueller, PolarizedModel};
use crate::render::polarization::{Mueller, MuellerSpectrum, stokes_basis};
use crate::render::texture::Tex;
use crate::spectral::{N_WAVELENGTHS, SampledSpectrum, Wavelengths};
use glam::{Vec2, Vec3};

#[derive(Clone, Debug)]
pub struct Polarizer {
    /// Rotation of the transmission axis about the optical axis, radians.
    pub theta: f32,
    pub transmittance: Tex,
    /// false: a neutral density filter passing half the light, even in polarized mode.
    /// At θ = 0 the transmission axis is the surface's U direction, the absorbing one V.
    pub polarizing: bool,
}

#[derive(Clone, Debug)]
pub struct Retarder {
    /// Rotation of the fast axis about the optical axis, radians.
    pub theta: f32,
    /// Retardance at normal incidence, radians (falls off with |cos θi|, as in Mitsuba).
    /// At θ = 0 the fast axis is the surface's U direction.
    pub delta: f32,
    pub transmittance: Tex,
}

#[derive(Clone, Debug)]
pub struct Circular {
    pub transmittance: Tex,
    /// false: passes right-handed circular polarization (Mitsuba's default).
    pub left_handed: bool,
}

/// A sheet is a null interaction: only sampled, straight through.
pub const FLAGS: BsdfFlags = BsdfFlags::DELTA_TRANSMISSION;

/// A sheet at one shading point: its transmittance texture evaluated.
#[derive(Clone, Copy, Debug)]
pub struct SheetAt<'a, T> {
    pub sheet: &'a T,
    pub transmittance: SampledSpectrum,
}

/// Both sheets: a null interaction, only sampled.
macro_rules! null_model {
    ($t:ty, $factor:expr) => {
        impl $t {
            pub fn at(&self, sp: &ShadingPoint, wl: &Wavelengths) -> SheetAt<'_, $t> {
                SheetAt {
                    sheet: self,
                    transmittance: self.transmittance.eval(sp, wl),
                }
            }
        }

        impl BsdfModel for SheetAt<'_, $t> {
            fn flags(&self) -> BsdfFlags {
                FLAGS
            }

            delta_lobes_only!();

            fn sample(
                &self,
                _sp: &ShadingPoint,
                wi: Vec3,
                _u_lobe: f32,
                _u_dir: Vec2,
                _wl: &mut Wavelengths,
            ) -> Option<BsdfSample> {
                Some(sample_null(wi, self.transmittance, $factor))
            }

            fn polarized_model(
                &self,
                sp: &ShadingPoint,
                _frame: &Frame,
                wi: Vec3,
                _wo: Vec3,
                _wl: &Wavelengths,
            ) -> PolarizedModel {
                self.sheet.model(u_axis(sp), wi)
            }
        }
    };
}

/// Mitsuba's shading frame's first axis in the local shading frame: ∂p/∂u made
/// perpendicular to the normal (x where ∂p/∂u is along the normal or zero).
fn u_axis(sp: &ShadingPoint) -> Vec3 {
    tangent(Vec3::new(sp.dp_du.x, sp.dp_du.y, 0.0), Vec3::Z).unwrap_or(Vec3::X)
}

impl Polarizer {
    /// The polarized model for light travelling along `wi` (local), `u` the surface's U
    /// direction (local, in the tangent plane).
    fn model(&self, u: Vec3, wi: Vec3) -> PolarizedModel {
        if !self.polarizing {
            // A neutral density filter: the identity times the scalar weight.
            return PolarizedModel::Normalised(LocalMueller {
                m: MuellerSpectrum::IDENTITY,
                in_basis: Vec3::X,
                out_basis: Vec3::X,
            });
        }
        // A tilted sheet (Korger et al. 2013, as Mitsuba 3.9.1 models it): θ turns the
        // absorbing axis within the sheet, from V towards U (a = U sin θ + V cos θ);
        // the light sees its projection onto the wavefront, and transmits the direction
        // across it. At normal incidence this is the polarizer turned by θ about the
        // ray; obliquely, crossed sheets leak ½((a₁·f)(a₂·f))²/(|a₁⊥|²|a₂⊥|²), as
        // real crossed sheets do.
        let f = wi; // light travels along wi (= −wo)
        let v = Vec3::Z.cross(u);
        let (sin_t, cos_t) = self.theta.sin_cos();
        let Some(a) = tangent(u * sin_t + v * cos_t, f) else {
            return PolarizedModel::Depolarizing;
        };
        let t_axis = f.cross(a);
        PolarizedModel::Normalised(LocalMueller {
            m: MuellerSpectrum([Mueller::linear_polarizer().scale(2.0); N_WAVELENGTHS]),
            in_basis: t_axis,
            out_basis: t_axis,
        })
    }
}

impl Retarder {
    /// The polarized model for light travelling along `wi` (local), `u` the surface's U
    /// direction (local, in the tangent plane).
    fn model(&self, u: Vec3, wi: Vec3) -> PolarizedModel {
        // Mitsuba's shading frame (s along U, t = n × s) in local coordinates.
        let mframe = Frame {
            s: u,
            t: Vec3::Z.cross(u),
            n: Vec3::Z,
        };
        let f_m = mframe.to_local(wi);
        let basis = mframe.to_world(mitsuba_retarder_basis(Vec3::X, f_m));
        // Met from the back, the element is turned by −θ (as Mitsuba 3.9.1 does).
        let theta = if wi.z < 0.0 { -self.theta } else { self.theta };
        let m = Mueller::rotated_element(theta, &Mueller::linear_retarder(self.delta * wi.z.abs()));
        PolarizedModel::Normalised(LocalMueller {
            m: MuellerSpectrum([m; N_WAVELENGTHS]),
            in_basis: basis,
            out_basis: basis,
        })
    }
}

impl Circular {
    /// The polarized model for light travelling along `wi` (local); the surface's axes do
    /// not enter (the element is rotation invariant).
    fn model(&self, _u: Vec3, wi: Vec3) -> PolarizedModel {
        let basis = stokes_basis(wi);
        PolarizedModel::Normalised(LocalMueller {
            m: MuellerSpectrum(
                [Mueller::circular_polarizer(self.left_handed).scale(2.0); N_WAVELENGTHS],
            ),
            in_basis: basis,
            out_basis: basis,
        })
    }
}

/// The fast-axis basis of a retarder as Mitsuba 3 takes it: the surface's U direction is
/// used as a Stokes basis even when it is not perpendicular to the light (oblique
/// incidence), its angle to the implicit basis being the 3D angle between the two. Kept so
/// that images agree with Mitsuba's; at normal incidence it is exactly U.
fn mitsuba_retarder_basis(u: Vec3, f: Vec3) -> Vec3 {
    let tgt = stokes_basis(f);
    let mut theta = u.dot(tgt).clamp(-1.0, 1.0).acos();
    if f.dot(u.cross(tgt)) < 0.0 {
        theta = -theta;
    }
    let (s, c) = (-theta).sin_cos();
    tgt * c + f.cross(tgt) * s
}

/// `u` projected perpendicular to the unit vector `f`, normalised (None if parallel).
fn tangent(u: Vec3, f: Vec3) -> Option<Vec3> {
    let t = u - f * u.dot(f);
    (t.length_squared() > 1e-12).then(|| t.normalize())
}

null_model!(Polarizer, 0.5);
null_model!(Retarder, 1.0);
null_model!(Circular, 0.5);

/// Straight through, with the unpolarized weight.
fn sample_null(wi: Vec3, t: SampledSpectrum, factor: f32) -> BsdfSample {
    BsdfSample {
        wo: -wi,
        pdf: 1.0,
        weight: t * factor,
        delta: true,
        eta: 1.0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::polarization::rotate_stokes_basis;

    /// A circular polarizer makes unpolarized light circular with half its intensity:
    /// right-handed S3 = +S0 (Mitsuba's convention), left-handed S3 = −S0, whatever the
    /// direction and the basis; light already of the other hand is blocked.
    #[test]
    fn circular_polarizer_passes_one_hand() {
        for (left, sign) in [(false, 1.0f32), (true, -1.0)] {
            let c = Circular {
                transmittance: Tex::constant(1.0),
                left_handed: left,
            };
            for wi in [Vec3::Z, Vec3::new(0.3, -0.4, 0.866).normalize(), -Vec3::Z] {
                let PolarizedModel::Normalised(l) = c.model(Vec3::X, wi) else {
                    panic!("a circular polarizer has a polarized model");
                };
                // The normalised matrix times the scalar weight ½.
                let m = l.m.0[0].scale(0.5);
                let out = m.apply([1.0, 0.0, 0.0, 0.0]);
                assert!((out[0] - 0.5).abs() < 1e-6 && (out[3] - 0.5 * sign).abs() < 1e-6);
                assert!(out[1].abs() < 1e-6 && out[2].abs() < 1e-6);
                let blocked = m.apply([1.0, 0.0, 0.0, -sign]);
                assert!(blocked.iter().all(|v| v.abs() < 1e-6), "{blocked:?}");
                // A rotated basis changes nothing.
                let rot = crate::render::polarization::rotate_stokes_basis(
                    wi,
                    l.in_basis,
                    l.in_basis.cross(wi).normalize(),
                );
                let turned = rot.mul(&m).mul(&rot.transpose());
                for i in 0..4 {
                    for j in 0..4 {
                        assert!((turned.0[i][j] - m.0[i][j]).abs() < 1e-5);
                    }
                }
            }
        }
    }

    /// A retarder (θ = −25°, δ = 60°) met from the front and from the back at the same
    /// oblique angle: its Mueller matrix in the local implicit Stokes basis of the light's
    /// direction, as Mitsuba 3.9.1's `retarder.sample` gives it (scalar_spectral_polarized,
    /// shading frame = the local axes). From the back the element is turned by −θ.
    #[test]
    fn retarder_matches_mitsuba_on_both_sides() {
        let cases = [
            (
                Vec3::new(0.3, 0.1, 0.948_683_3),
                [
                    [0.5493, -0.0397, 0.8347],
                    [-0.0397, 0.9965, 0.0736],
                    [-0.8347, -0.0736, 0.5458],
                ],
            ),
            (
                Vec3::new(0.3, 0.1, -0.948_683_3),
                [
                    [0.5493, 0.0397, -0.8347],
                    [0.0397, 0.9965, 0.0736],
                    [0.8347, -0.0736, 0.5458],
                ],
            ),
        ];
        let r = Retarder {
            theta: (-25.0f32).to_radians(),
            delta: 60f32.to_radians(),
            transmittance: Tex::constant(1.0),
        };
        for (wi, want) in cases {
            let PolarizedModel::Normalised(l) = r.model(Vec3::X, wi) else {
                panic!("a retarder has a polarized model");
            };
            // Re-expressed from the model's basis in the implicit one.
            let rot = rotate_stokes_basis(wi, l.in_basis, stokes_basis(wi));
            let m = rot.mul(&l.m.0[0]).mul(&rot.transpose());
            for (i, row) in want.iter().enumerate() {
                for (j, w) in row.iter().enumerate() {
                    let got = m.0[i + 1][j + 1];
                    assert!(
                        (got - w).abs() < 2e-4,
                        "wi {wi:?}: M[{}][{}] = {got}, Mitsuba {w}",
                        i + 1,
                        j + 1
                    );
                }
            }
        }
    }
}
