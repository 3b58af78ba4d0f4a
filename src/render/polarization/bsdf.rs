//! Polarized BSDFs: the Mueller matrix of each runtime BSDF, built on the scalar BSDF's
//! sampling (the same directions, pdfs, lobe choices and spectral factors), so the
//! polarized mode differs from the scalar one only in what a path carries.
//!
//! - `diffuse` (and any BSDF without a polarized model: see [`has_polarized_model`]) is an
//!   ideal depolarizer with the scalar value.
//! - `conductor` and `dielectric`: Fresnel's s/p reflectances, the retardance of reflection
//!   (conductors, total internal reflection) and the s/p transmittances, in the basis of the
//!   s direction, normalised by their unpolarized value and multiplied by the scalar weight
//!   (which already holds the specular reflectance/transmittance and the η² of refraction).
//! - `polarizer`, `retarder`: Mitsuba's ideal elements, about the surface's U direction.

use super::fresnel::{specular_reflection, specular_transmission};
use super::{Mueller, MuellerSpectrum, stokes_basis};
use crate::geometry::Frame;
use crate::render::bsdf::{Bsdf, BsdfSample, ShadingPoint};
use crate::spectral::{N_WAVELENGTHS, SampledSpectrum, Wavelengths};
use glam::{Vec2, Vec3};

/// Whether the BSDF has a polarized model; those that do not are depolarizing in the
/// polarized mode (bind writes a note in the render log).
pub fn has_polarized_model(b: &Bsdf) -> bool {
    match b {
        Bsdf::Diffuse { .. }
        | Bsdf::Dielectric { .. }
        | Bsdf::Conductor { .. }
        | Bsdf::Polarizer(_)
        | Bsdf::Retarder(_) => true,
        Bsdf::TwoSided { front, back } => has_polarized_model(front) && has_polarized_model(back),
        #[allow(unreachable_patterns)]
        _ => false,
    }
}

/// A Mueller matrix in the local frame with explicit bases: it maps Stokes vectors of light
/// arriving along −wo (basis `in_basis`) to light leaving along wi (basis `out_basis`).
struct Local {
    m: MuellerSpectrum,
    in_basis: Vec3,
    out_basis: Vec3,
}

enum Pol {
    /// An ideal depolarizer (any basis).
    Depolarizing,
    /// A unit-intensity-normalised Mueller matrix (multiply by the scalar weight).
    Normalised(Local),
}

fn s_axis(w: Vec3) -> Vec3 {
    let s = Vec3::Z.cross(w);
    if s.length_squared() < 1e-12 {
        Vec3::X
    } else {
        s.normalize()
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

fn tangent(u: Vec3, f: Vec3) -> Option<Vec3> {
    let t = u - f * u.dot(f);
    (t.length_squared() > 1e-12).then(|| t.normalize())
}

/// The polarization model of `b` for the local directions (`wi` toward the camera side,
/// `wo` toward the light side), given the frame (for polarizer axes).
fn model(b: &Bsdf, frame: &Frame, wi: Vec3, wo: Vec3, wl: &Wavelengths) -> Pol {
    match b {
        Bsdf::Conductor { eta, k, .. } => {
            if wi.z <= 0.0 {
                return Pol::Depolarizing;
            }
            let (e, kk) = (eta.eval(wl), k.eval(wl));
            let m = MuellerSpectrum(std::array::from_fn(|i| {
                normalised(specular_reflection(wo.z, e.0[i], kk.0[i]))
            }));
            Pol::Normalised(Local {
                m,
                in_basis: s_axis(-wo),
                out_basis: s_axis(wi),
            })
        }
        Bsdf::Dielectric {
            eta, dispersion, ..
        } => {
            let m = MuellerSpectrum(std::array::from_fn(|i| {
                let eta = match dispersion {
                    Some(c) => c.eval_at(wl.lambda[i]),
                    None => *eta,
                };
                let reflect = wi.z * wo.z > 0.0;
                normalised(if reflect {
                    specular_reflection(wo.z, eta, 0.0)
                } else {
                    specular_transmission(wo.z, eta)
                })
            }));
            Pol::Normalised(Local {
                m,
                in_basis: s_axis(-wo),
                out_basis: s_axis(wi),
            })
        }
        Bsdf::Polarizer(p) => {
            if !p.polarizing {
                // A neutral density filter: the identity times the scalar weight.
                return Pol::Normalised(Local {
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
            let u = frame.to_local(p.u_axis);
            let u = tangent(Vec3::new(u.x, u.y, 0.0), Vec3::Z).unwrap_or(Vec3::X);
            let v = Vec3::Z.cross(u);
            let (sin_t, cos_t) = p.theta.sin_cos();
            let Some(a) = tangent(u * sin_t + v * cos_t, f) else {
                return Pol::Depolarizing;
            };
            let t_axis = f.cross(a);
            Pol::Normalised(Local {
                m: MuellerSpectrum([Mueller::linear_polarizer().scale(2.0); N_WAVELENGTHS]),
                in_basis: t_axis,
                out_basis: t_axis,
            })
        }
        Bsdf::Retarder(r) => {
            // Mitsuba's shading frame: s along U, t = n × s.
            let n = frame.n;
            let s = tangent(r.u_axis, n).unwrap_or(frame.s);
            let mframe = Frame {
                s,
                t: n.cross(s),
                n,
            };
            let f_m = mframe.to_local(frame.to_world(wi));
            let basis = frame.to_local(mframe.to_world(mitsuba_retarder_basis(Vec3::X, f_m)));
            let m =
                Mueller::rotated_element(r.theta, &Mueller::linear_retarder(r.delta * wi.z.abs()));
            Pol::Normalised(Local {
                m: MuellerSpectrum([m; N_WAVELENGTHS]),
                in_basis: basis,
                out_basis: basis,
            })
        }
        Bsdf::TwoSided { front, back } => {
            if wi.z >= 0.0 {
                model(front, frame, wi, wo, wl)
            } else {
                // The back BSDF sees mirrored directions; mirroring turns y = f × x into
                // −y, which flips S2 and S3: conjugate by diag(1, 1, −1, −1).
                let mirror = |v: Vec3| Vec3::new(v.x, v.y, -v.z);
                let mframe = Frame {
                    s: frame.s,
                    t: frame.t,
                    n: -frame.n,
                };
                match model(back, &mframe, mirror(wi), mirror(wo), wl) {
                    Pol::Normalised(l) => Pol::Normalised(mirror_local(l, mirror)),
                    Pol::Depolarizing => Pol::Depolarizing,
                }
            }
        }
        _ => Pol::Depolarizing,
    }
}

fn mirror_local(l: Local, mirror: impl Fn(Vec3) -> Vec3) -> Local {
    let d = [1.0f32, 1.0, -1.0, -1.0];
    let mut m = l.m;
    for mm in m.0.iter_mut() {
        for r in 0..4 {
            for c in 0..4 {
                mm.0[r][c] *= d[r] * d[c];
            }
        }
    }
    Local {
        m,
        in_basis: mirror(l.in_basis),
        out_basis: mirror(l.out_basis),
    }
}

fn normalised(m: Mueller) -> Mueller {
    let a = m.0[0][0];
    if a > 0.0 {
        m.scale(1.0 / a)
    } else {
        Mueller::ZERO
    }
}

/// The world-space Mueller matrix for `pol` and the scalar value `v`: from the implicit
/// basis of the light arriving along −wo to that of the light leaving along wi.
fn to_world(pol: Pol, v: SampledSpectrum, frame: &Frame, wi: Vec3, wo: Vec3) -> MuellerSpectrum {
    let local = match pol {
        Pol::Depolarizing => return MuellerSpectrum::depolarizer(v),
        Pol::Normalised(l) => l,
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

/// Polarized `eval` (f·|cos θo| as a Mueller matrix in implicit world bases).
pub fn eval(
    b: &Bsdf,
    sp: &ShadingPoint,
    frame: &Frame,
    wi: Vec3,
    wo: Vec3,
    wl: &Wavelengths,
) -> MuellerSpectrum {
    let v = b.eval(sp, wi, wo, wl);
    if v.is_black() {
        return MuellerSpectrum::ZERO;
    }
    to_world(model(b, frame, wi, wo, wl), v, frame, wi, wo)
}

/// Polarized `sample`: the scalar sample and its weight as a Mueller matrix.
pub fn sample(
    b: &Bsdf,
    sp: &ShadingPoint,
    frame: &Frame,
    wi: Vec3,
    u1: f32,
    u2: Vec2,
    wl: &mut Wavelengths,
) -> Option<(BsdfSample, MuellerSpectrum)> {
    let bs = b.sample(sp, wi, u1, u2, wl)?;
    let m = to_world(model(b, frame, wi, bs.wo, wl), bs.weight, frame, wi, bs.wo);
    Some((bs, m))
}
