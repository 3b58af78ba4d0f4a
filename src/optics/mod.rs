//! Optics that both the renderer and the scene writers need: Fresnel equations for
//! dielectrics and conductors, complex arithmetic for them, and the scalar formulas a
//! writer uses to approximate a material in a target without it. Imports nothing above
//! `spectral`, so `format/` and `render/` can share it (ARCHITECTURE.md).

pub mod complex;
pub mod fresnel;

/// A thin dielectric sheet's total reflectance R' = 2R / (1 + R) (every internal
/// reflection summed), from the single-interface Fresnel reflectance at `cos_theta`.
pub fn thin_reflectance(cos_theta: f32, eta: f32) -> f32 {
    let r = fresnel::fresnel_dielectric(cos_theta.abs(), eta).reflectance;
    r * 2.0 / (1.0 + r)
}

/// Burley's `specular` to η (Mitsuba's mapping in `principled`).
pub fn eta_from_specular(specular: f64) -> f64 {
    2.0 / (1.0 - (0.08 * specular).sqrt()) - 1.0
}
