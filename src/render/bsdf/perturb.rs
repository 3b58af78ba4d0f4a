//! Mitsuba's `mask`, `bumpmap` and `normalmap` adapters (3.9 semantics).
//!
//! `bumpmap` and `normalmap` compute a perturbed normal relative to the shading frame, keep
//! it on the incident side (`flip_invalid_normals`, on by default), build a frame whose
//! tangent follows the shading frame's s (Gram–Schmidt on (1, 0, 0)), hand the nested BSDF
//! the directions in that frame, refuse directions that change side, and weight the result
//! with the shadowing term of Conty Estevez et al. 2019 (`use_shadowing_function`, on).

use super::ShadingPoint;
use crate::geometry::Frame;
use glam::Vec3;

/// `flip_invalid_normals` and `use_shadowing_function` (Mitsuba's defaults: both on).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Options {
    pub flip_invalid_normals: bool,
    pub use_shadowing_function: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            flip_invalid_normals: true,
            use_shadowing_function: true,
        }
    }
}

/// The perturbed frame, in the coordinates of the unperturbed shading frame.
pub fn perturbed_frame(mut n: Vec3, wi: Vec3, flip_invalid: bool) -> Frame {
    if flip_invalid && wi.z * wi.dot(n) <= 0.0 {
        n = Vec3::new(-n.x, -n.y, n.z);
    }
    let len2 = n.length_squared();
    let n = if len2 > 0.0 && len2.is_finite() {
        n / len2.sqrt()
    } else {
        Vec3::Z
    };
    let s = Vec3::X - n * n.x;
    let s2 = s.length_squared();
    let s = if s2 > 0.0 && s2.is_finite() {
        s / s2.sqrt()
    } else {
        Vec3::Y
    };
    Frame {
        s,
        t: n.cross(s),
        n,
    }
}

/// The bump-mapped normal (unnormalised, local): `grad` is scale · ∇height in uv.
pub fn bump_normal(sp: &ShadingPoint, grad: glam::Vec2) -> Vec3 {
    // In the shading frame n = +z, so dp_du + n·(g_u − n·dp_du) just replaces z by g_u.
    let du = Vec3::new(sp.dp_du.x, sp.dp_du.y, grad.x);
    let dv = Vec3::new(sp.dp_dv.x, sp.dp_dv.y, grad.y);
    let c = du.cross(dv);
    if c.dot(sp.ng) < 0.0 { -c } else { c }
}

/// The normal a normal map encodes: 2·rgb − 1.
pub fn map_normal(rgb: Vec3) -> Vec3 {
    rgb * 2.0 - Vec3::ONE
}

/// Conty Estevez et al.'s microfacet shadowing for bump terminators (Mitsuba's
/// `eval_shadow_terminator`): `n` the perturbed normal and `wo` in the unperturbed frame.
pub fn shadow_terminator(n: Vec3, wo: Vec3) -> f32 {
    let tan2 = |v: Vec3| {
        let c2 = v.z * v.z;
        ((1.0 - c2).max(0.0) / c2).max(0.0)
    };
    let alpha2 = (0.125 * tan2(n)).min(1.0);
    let t = alpha2 * tan2(wo);
    if !t.is_finite() {
        return 0.0;
    }
    2.0 / (1.0 + (1.0 + t).sqrt())
}

/// The shading point as the nested BSDF sees it (its vectors in the perturbed frame).
pub fn nested_point(sp: &ShadingPoint, f: &Frame) -> ShadingPoint {
    ShadingPoint {
        uv: sp.uv,
        dp_du: f.to_local(sp.dp_du),
        dp_dv: f.to_local(sp.dp_dv),
        ng: f.to_local(sp.ng),
        face: sp.face,
        bary: sp.bary,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unperturbed_normal_gives_the_shading_frame() {
        let f = perturbed_frame(Vec3::Z, Vec3::new(0.3, 0.1, 0.9).normalize(), true);
        assert!((f.n - Vec3::Z).length() < 1e-6);
        assert!((f.s - Vec3::X).length() < 1e-6);
        assert!((f.t - Vec3::Y).length() < 1e-6);
        assert_eq!(shadow_terminator(Vec3::Z, Vec3::new(0.6, 0.0, 0.8)), 1.0);
    }

    #[test]
    fn mask_weights_and_pass_through() {
        use crate::render::bsdf::Bsdf;
        use crate::render::texture::Tex;
        use crate::spectral::Wavelengths;
        let b = Bsdf::Mask {
            opacity: Tex::constant(0.3),
            nested: Box::new(Bsdf::Diffuse {
                reflectance: Tex::constant(0.5),
            }),
        };
        let sp = ShadingPoint::default();
        let wi = Vec3::new(0.2, 0.1, 0.9).normalize();
        let mut wl = Wavelengths::sample_visible(0.3);
        let s = b
            .sample(&sp, wi, 0.9, glam::Vec2::new(0.2, 0.7), &mut wl)
            .unwrap();
        assert!(s.delta && s.wo == -wi && (s.pdf - 0.7).abs() < 1e-6 && s.weight.0[0] == 1.0);
        let s = b
            .sample(&sp, wi, 0.1, glam::Vec2::new(0.2, 0.7), &mut wl)
            .unwrap();
        assert!(!s.delta && (s.weight.0[0] - 0.5).abs() < 1e-6);
        let f = b.eval(&sp, wi, s.wo, &wl).0[0];
        assert!((f / b.pdf(&sp, wi, s.wo) - s.weight.0[0]).abs() < 1e-5);
        assert!((s.pdf - b.pdf(&sp, wi, s.wo)).abs() < 1e-5);
    }

    #[test]
    fn flat_normal_map_is_the_nested_bsdf() {
        use crate::render::bsdf::Bsdf;
        use crate::render::texture::Tex;
        use crate::spectral::Wavelengths;
        let d = Bsdf::Diffuse {
            reflectance: Tex::constant(0.5),
        };
        let b = Bsdf::NormalMap {
            normalmap: Tex::RawRgb(Vec3::new(0.5, 0.5, 1.0)),
            opts: Options::default(),
            nested: Box::new(d.clone()),
        };
        let sp = ShadingPoint::default();
        let wi = Vec3::new(0.2, 0.1, 0.9).normalize();
        let wo = Vec3::new(-0.5, 0.3, 0.7).normalize();
        let wl = Wavelengths::sample_visible(0.3);
        assert!((b.eval(&sp, wi, wo, &wl).0[0] - d.eval(&sp, wi, wo, &wl).0[0]).abs() < 1e-6);
        // A tilted map: sample weight = eval / pdf (shadow term included in both).
        let b = Bsdf::NormalMap {
            normalmap: Tex::RawRgb(Vec3::new(0.8, 0.5, 0.9)),
            opts: Options::default(),
            nested: Box::new(d),
        };
        let mut w = wl;
        let s = b
            .sample(&sp, wi, 0.5, glam::Vec2::new(0.3, 0.6), &mut w)
            .unwrap();
        let f = b.eval(&sp, wi, s.wo, &wl).0[0];
        let pdf = b.pdf(&sp, wi, s.wo);
        assert!(
            (f / pdf - s.weight.0[0]).abs() < 1e-4,
            "{f} {pdf} {:?}",
            s.weight
        );
    }

    #[test]
    fn flat_height_keeps_the_normal() {
        let sp = ShadingPoint {
            dp_du: Vec3::new(2.0, 0.0, 0.0),
            dp_dv: Vec3::new(0.0, 3.0, 0.0),
            ng: Vec3::Z,
            ..Default::default()
        };
        let n = bump_normal(&sp, glam::Vec2::ZERO).normalize();
        assert!((n - Vec3::Z).length() < 1e-6);
        // A slope up in u tilts the normal towards −u.
        let n = bump_normal(&sp, glam::Vec2::new(1.0, 0.0)).normalize();
        assert!(n.x < 0.0 && n.z > 0.0);
    }
}
