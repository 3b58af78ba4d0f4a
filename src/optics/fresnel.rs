//! Fresnel reflectance of dielectric and conductor interfaces (unpolarised).

use super::complex::Complex as C;

/// The outcome of light meeting a dielectric interface.
#[derive(Clone, Copy, Debug)]
pub struct DielectricFresnel {
    pub reflectance: f32,
    /// Cosine of the refracted direction, on the side opposite to the incident one.
    pub cos_theta_t: f32,
    /// Relative index of the side entered over the side left, and its inverse.
    pub eta_it: f32,
    pub eta_ti: f32,
}

/// `cos_theta_i` is signed: positive outside (the normal's side); `eta` = interior/exterior.
pub fn fresnel_dielectric(cos_theta_i: f32, eta: f32) -> DielectricFresnel {
    let outside = cos_theta_i >= 0.0;
    let (eta_it, eta_ti) = if outside {
        (eta, 1.0 / eta)
    } else {
        (1.0 / eta, eta)
    };
    let ci = cos_theta_i.abs().min(1.0);
    let cos_t_sqr = 1.0 - eta_ti * eta_ti * (1.0 - ci * ci);
    if cos_t_sqr <= 0.0 {
        // Total internal reflection.
        return DielectricFresnel {
            reflectance: 1.0,
            cos_theta_t: 0.0,
            eta_it,
            eta_ti,
        };
    }
    let ct = cos_t_sqr.sqrt();
    let reflectance = if eta == 1.0 {
        0.0
    } else if ci == 0.0 {
        1.0
    } else {
        let rs = (ci - eta_it * ct) / (ci + eta_it * ct);
        let rp = (eta_it * ci - ct) / (eta_it * ci + ct);
        0.5 * (rs * rs + rp * rp)
    };
    let cos_theta_t = if outside { -ct } else { ct };
    DielectricFresnel {
        reflectance,
        cos_theta_t,
        eta_it,
        eta_ti,
    }
}

/// Unpolarised reflectance of a conductor with complex relative index η + ik.
pub fn fresnel_conductor(cos_theta_i: f32, eta: f32, k: f32) -> f32 {
    let ci = cos_theta_i.clamp(0.0, 1.0) as f64;
    let (eta, k) = (eta as f64, k as f64);
    if eta * eta + k * k < 1e-12 {
        return 1.0; // |n| → 0 reflects everything; the formula below would divide by zero
    }
    let n = C::new(eta, k);
    let sin2_i = 1.0 - ci * ci;
    // cos θt = sqrt(1 − sin²θi / n²)
    let cos_t = (C::new(1.0, 0.0) - C::new(sin2_i, 0.0) / (n * n)).sqrt();
    let ci_c = C::new(ci, 0.0);
    let r_parallel = (n * ci_c - cos_t) / (n * ci_c + cos_t);
    let r_perp = (ci_c - n * cos_t) / (ci_c + n * cos_t);
    let r = 0.5 * (r_parallel.norm_sqr() + r_perp.norm_sqr());
    if r.is_finite() {
        r.clamp(0.0, 1.0) as f32
    } else {
        1.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dielectric_normal_incidence() {
        let f = fresnel_dielectric(1.0, 1.5);
        assert!((f.reflectance - 0.04).abs() < 1e-6);
        assert!((f.cos_theta_t + 1.0).abs() < 1e-6);
        // Same from inside.
        assert!((fresnel_dielectric(-1.0, 1.5).reflectance - 0.04).abs() < 1e-6);
    }

    #[test]
    fn dielectric_total_internal_reflection_and_grazing() {
        // Critical angle of n = 1.9 from inside: sin θc = 1/1.9.
        let sin_c = 1.0f32 / 1.9;
        let beyond = (1.0 - (sin_c + 0.01).powi(2)).sqrt();
        assert_eq!(fresnel_dielectric(-beyond, 1.9).reflectance, 1.0);
        assert_eq!(fresnel_dielectric(0.0, 1.5).reflectance, 1.0);
        assert_eq!(fresnel_dielectric(0.5, 1.0).reflectance, 0.0);
    }

    #[test]
    fn conductor_limits() {
        // k → 0 is a dielectric.
        let r = fresnel_conductor(1.0, 1.5, 0.0);
        assert!((r - 0.04).abs() < 1e-6, "{r}");
        let ci = 0.6f32;
        let d = fresnel_dielectric(ci, 1.5).reflectance;
        assert!((fresnel_conductor(ci, 1.5, 0.0) - d).abs() < 1e-5);
        // Mitsuba's material "none": η = 0, k = 1 is a perfect mirror at every angle.
        for c in [0.05f32, 0.5, 1.0] {
            assert!((fresnel_conductor(c, 0.0, 1.0) - 1.0).abs() < 1e-6);
        }
        // Gold-like normal incidence: ((n−1)² + k²) / ((n+1)² + k²).
        let (n, k) = (0.2f32, 3.0f32);
        let expect = ((n - 1.0).powi(2) + k * k) / ((n + 1.0).powi(2) + k * k);
        assert!((fresnel_conductor(1.0, n, k) - expect).abs() < 1e-6);
        assert_eq!(fresnel_conductor(0.5, 0.0, 0.0), 1.0);
    }
}
