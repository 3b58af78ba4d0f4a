//! Polarized Fresnel equations: complex amplitudes of the s- and p-polarized reflected
//! waves (the p sign is the Verdet convention, as in Mitsuba 3) and the Mueller matrices of
//! specular reflection and transmission, expressed in the basis whose x axis is the s
//! direction (perpendicular to the plane of incidence).

use super::Mueller;
use crate::optics::complex::Complex as C;

/// Complex reflection amplitudes (a_s, a_p) for light meeting the interface with signed
/// `cos_theta_i` (positive on the normal's side) and relative index η + ik (interior over
/// exterior; k ≥ 0 absorbs). Under total internal reflection the roots are chosen so that
/// the phase difference comes out right (Clarke, "Stellar Polarimetry", A.2).
pub fn fresnel_polarized(cos_theta_i: f32, eta: f32, k: f32) -> (C2, C2) {
    let ci = cos_theta_i as f64;
    // The equations below want the absorbing part negative (n − iκ).
    let eta_c = C::new(eta as f64, -(k as f64).abs());
    let (eta_it, eta_ti) = if ci >= 0.0 {
        (eta_c, eta_c.recip())
    } else {
        (eta_c.recip(), eta_c)
    };
    let cos_t_sqr = C::new(1.0, 0.0) - (eta_ti * eta_ti).scale(1.0 - ci * ci);
    let ci_abs = ci.abs();
    let mut cos_t = cos_t_sqr.sqrt();
    if cos_t_sqr.re < 0.0 {
        cos_t = cos_t.scale(-1.0);
    }
    let cia = C::new(ci_abs, 0.0);
    let a_s = (cia - eta_it * cos_t) / (cia + eta_it * cos_t);
    let a_p = (eta_it * cia - cos_t) / (eta_it * cia + cos_t);
    let matched = (eta as f64 - 1.0).abs() == 0.0 && k == 0.0;
    let invalid = eta_c.norm_sqr() == 0.0;
    if matched || invalid || !a_s.re.is_finite() || !a_p.re.is_finite() {
        return (C2::ZERO, C2::ZERO);
    }
    (C2(a_s), C2(a_p))
}

/// A complex amplitude (opaque outside this module except for its modulus and phase).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct C2(C);

impl C2 {
    pub const ZERO: C2 = C2(C::new(0.0, 0.0));
    pub fn re(&self) -> f64 {
        self.0.re
    }
    pub fn im(&self) -> f64 {
        self.0.im
    }
    pub fn norm_sqr(&self) -> f64 {
        self.0.norm_sqr()
    }
}

/// Mueller matrix of specular reflection (s axis as the basis' x on both sides): the s and p
/// reflectances and the retardance δ = arg a_p − arg a_s.
pub fn specular_reflection(cos_theta_i: f32, eta: f32, k: f32) -> Mueller {
    let (a_s, a_p) = fresnel_polarized(cos_theta_i, eta, k);
    let (r_s, r_p) = (a_s.norm_sqr(), a_p.norm_sqr());
    let a = 0.5 * (r_s + r_p);
    let b = 0.5 * (r_s - r_p);
    let c = (r_s * r_p).sqrt();
    // a_p · conj(a_s) has the phase δ.
    let z = a_p.0 * a_s.0.conj();
    let zn = z.norm_sqr().sqrt();
    let (cos_d, sin_d) = if c == 0.0 || zn == 0.0 {
        (0.0, 0.0)
    } else {
        (z.re / zn, z.im / zn)
    };
    let (a, b, cc, cs) = (a as f32, b as f32, (c * cos_d) as f32, (c * sin_d) as f32);
    Mueller([
        [a, b, 0.0, 0.0],
        [b, a, 0.0, 0.0],
        [0.0, 0.0, cc, -cs],
        [0.0, 0.0, cs, cc],
    ])
}

/// Mueller matrix of specular transmission through a dielectric interface (relative index
/// `eta`), light incident with signed `cos_theta_i`: the s and p transmittances (in power,
/// before the η² radiance scaling), no retardance.
pub fn specular_transmission(cos_theta_i: f32, eta: f32) -> Mueller {
    let (a_s, a_p) = fresnel_polarized(cos_theta_i, eta, 0.0);
    let ci = cos_theta_i as f64;
    let eta = eta as f64;
    let (eta_it, eta_ti) = if ci >= 0.0 {
        (eta, 1.0 / eta)
    } else {
        (1.0 / eta, eta)
    };
    let cos_t_sqr = 1.0 - eta_ti * eta_ti * (1.0 - ci * ci);
    if cos_t_sqr <= 0.0 || ci == 0.0 {
        return Mueller::ZERO;
    }
    let cos_t = cos_t_sqr.sqrt();
    let factor = eta_it * cos_t / ci.abs();
    let t_s = (1.0 + a_s.re()).powi(2);
    let t_p = ((1.0 + a_p.re()) * eta_ti).powi(2);
    let a = (0.5 * factor * (t_s + t_p)) as f32;
    let b = (0.5 * factor * (t_s - t_p)) as f32;
    let c = (factor * (t_s * t_p).sqrt()) as f32;
    Mueller([
        [a, b, 0.0, 0.0],
        [b, a, 0.0, 0.0],
        [0.0, 0.0, c, 0.0],
        [0.0, 0.0, 0.0, c],
    ])
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(m: &Mueller, e: [[f32; 4]; 4]) {
        for r in 0..4 {
            for c in 0..4 {
                assert!((m.0[r][c] - e[r][c]).abs() < 2e-6, "{m:?}\n vs {e:?}");
            }
        }
    }

    fn rt(a: f32, b: f32, c: f32, d: f32) -> [[f32; 4]; 4] {
        [
            [a, b, 0.0, 0.0],
            [b, a, 0.0, 0.0],
            [0.0, 0.0, c, -d],
            [0.0, 0.0, d, c],
        ]
    }

    /// Numbers printed by Mitsuba 3.9.1 `mueller.specular_reflection/transmission`.
    #[test]
    fn matches_mitsuba_dielectric() {
        close(
            &specular_reflection(0.5, 1.5, 0.0),
            rt(0.089186698, 0.08738476, 0.017837336, 0.0),
        );
        close(
            &specular_transmission(0.5, 1.5),
            rt(0.91081333, -0.087384708, 0.90661168, 0.0),
        );
        close(
            &specular_reflection(0.9, 1.5, 0.0),
            rt(0.040791888, 0.011745886, -0.039064206, 0.0),
        );
        close(
            &specular_transmission(-0.9, 1.5),
            rt(0.95366740, -0.033001717, 0.95309621, 0.0),
        );
        // Total internal reflection: full reflectance with a phase shift.
        close(
            &specular_reflection(-0.5, 1.5, 0.0),
            rt(1.0, 0.0, 0.76086962, 0.64890480),
        );
        close(&specular_transmission(-0.5, 1.5), [[0.0; 4]; 4]);
        close(
            &specular_reflection(0.3, 1.0 / 1.5, 0.0),
            rt(1.0, 0.0, 0.90367806, 0.42821231),
        );
    }

    #[test]
    fn matches_mitsuba_conductor() {
        close(
            &specular_reflection(0.5, 0.2, 3.0),
            rt(0.91841108, 0.044001937, -0.57497627, 0.71480417),
        );
        close(
            &specular_reflection(0.9, 0.2, 3.0),
            rt(0.92313051, 0.0083195269, -0.91425693, 0.12741663),
        );
        close(
            &specular_reflection(0.1, 0.2, 3.0),
            rt(0.95908284, 0.033374965, 0.78113520, 0.55547607),
        );
    }

    #[test]
    fn brewster_angle_kills_p_reflectance() {
        let n = 1.5f32;
        let theta_b = n.atan();
        let m = specular_reflection(theta_b.cos(), n, 0.0);
        let r_p = m.0[0][0] - m.0[0][1];
        let r_s = m.0[0][0] + m.0[0][1];
        assert!(r_p.abs() < 1e-7, "R_p at Brewster = {r_p}");
        assert!((r_s - 0.1479290).abs() < 1e-5, "R_s = {r_s}");
        // Unpolarized reflectance agrees with the scalar Fresnel.
        for c in [0.1f32, 0.5, 0.9, -0.3, -0.9] {
            let scalar = crate::optics::fresnel::fresnel_dielectric(c, n).reflectance;
            assert!((specular_reflection(c, n, 0.0).0[0][0] - scalar).abs() < 1e-5);
        }
    }
}
