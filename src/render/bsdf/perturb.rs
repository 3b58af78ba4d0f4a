//! Mitsuba's `bumpmap` and `normalmap` adapters (3.9 semantics).
//!
//! `bumpmap` and `normalmap` compute a perturbed normal relative to the shading frame, keep
//! it on the incident side (`flip_invalid_normals`, on by default), build a frame whose
//! tangent follows the shading frame's s (Gram–Schmidt on (1, 0, 0)), hand the nested BSDF
//! the directions in that frame, refuse directions that change side, and weight the result
//! with the shadowing term of Conty Estevez et al. 2019 (`use_shadowing_function`, on).

use super::{BsdfFlags, BsdfModel, BsdfSample, ShadingPoint};
use crate::geometry::Frame;
use crate::render::texture::Tex;
use crate::spectral::{SampledSpectrum, Wavelengths};
use glam::{Vec2, Vec3};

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
        p: sp.p,
        frame: Frame {
            s: sp.frame.to_world(f.s),
            t: sp.frame.to_world(f.t),
            n: sp.frame.to_world(f.n),
        },
    }
}

/// `Bsdf::BumpMap` or `Bsdf::NormalMap` at one shading point: the perturbed normal read
/// from its texture, and the nested BSDF's shaded value (or, nested deeper than
/// [`super::Bsdf::at`] shades, the nested BSDF itself), evaluated in the perturbed frame.
#[derive(Clone, Copy, Debug)]
pub struct Perturbed<B> {
    /// The perturbed normal (unnormalised, in the shading frame), before it is kept on the
    /// incident side.
    pub normal: Vec3,
    pub opts: Options,
    /// The normal tilted on the back side (local, pointing to −z), for incident directions
    /// there: POV-Ray's normals tilt the normal turned towards the ray (Mitsuba's adapters
    /// keep one normal: None).
    pub back: Option<Vec3>,
    pub nested: B,
}

impl<B> Perturbed<B> {
    /// `bumpmap`: the normal from the gradient of `scale · height`.
    pub fn bump(height: &Tex, scale: f32, opts: Options, sp: &ShadingPoint, nested: B) -> Self {
        Perturbed {
            normal: bump_normal(sp, height.eval_1_grad(sp) * scale),
            opts,
            back: None,
            nested,
        }
    }

    /// `normalmap`: 2·rgb − 1 of the texture, in the shading frame.
    pub fn map(normalmap: &Tex, opts: Options, sp: &ShadingPoint, nested: B) -> Self {
        Perturbed {
            normal: map_normal(normalmap.eval_3(sp)),
            opts,
            back: None,
            nested,
        }
    }

    /// POV-Ray's `normal { }`: the world normal tilted by the pattern at the world point,
    /// in the shading frame. POV-Ray has no shadow-terminator term; a normal tilted away
    /// from the incident side is kept on it, as for the other adapters.
    pub fn pattern(normal: &crate::pattern::normal::Normal, sp: &ShadingPoint, nested: B) -> Self {
        let n = sp.frame.n.as_dvec3();
        let [front, back] = normal.perturb_both([n, -n], sp.p.as_dvec3());
        Perturbed {
            normal: sp.frame.to_local(front.as_vec3()),
            opts: Options {
                flip_invalid_normals: true,
                use_shadowing_function: false,
            },
            back: Some(sp.frame.to_local(back.as_vec3())),
            nested,
        }
    }

    /// The perturbed frame for incident `wi` (local).
    fn frame(&self, wi: Vec3) -> Frame {
        let n = self.normal;
        // The back's tilted normal, turned over to the side the nested BSDF's frame has.
        let n = match self.back {
            Some(b) if wi.z < 0.0 => -b,
            _ => n,
        };
        perturbed_frame(n, wi, self.opts.flip_invalid_normals)
    }

    /// The perturbed frame, the point and the directions as the nested BSDF sees them;
    /// None when `wo` changes side in the perturbed frame.
    fn nested_view(
        &self,
        sp: &ShadingPoint,
        wi: Vec3,
        wo: Vec3,
    ) -> Option<(Frame, ShadingPoint, Vec3, Vec3)> {
        let f = self.frame(wi);
        let (pwi, pwo) = (f.to_local(wi), f.to_local(wo));
        if wo.z * pwo.z <= 0.0 {
            return None;
        }
        Some((f, nested_point(sp, &f), pwi, pwo))
    }

    /// The shadow-terminator weight (1 when switched off).
    fn shadowing(&self, n: Vec3, wo: Vec3) -> f32 {
        if self.opts.use_shadowing_function {
            shadow_terminator(n, wo)
        } else {
            1.0
        }
    }
}

impl<B: BsdfModel> BsdfModel for Perturbed<B> {
    fn flags(&self) -> BsdfFlags {
        self.nested.flags()
    }

    fn eval(&self, sp: &ShadingPoint, wi: Vec3, wo: Vec3, wl: &Wavelengths) -> SampledSpectrum {
        let Some((f, psp, pwi, pwo)) = self.nested_view(sp, wi, wo) else {
            return SampledSpectrum::ZERO;
        };
        self.nested.eval(&psp, pwi, pwo, wl) * self.shadowing(f.n, wo)
    }

    fn pdf(&self, sp: &ShadingPoint, wi: Vec3, wo: Vec3, wl: &Wavelengths) -> f32 {
        let Some((_, psp, pwi, pwo)) = self.nested_view(sp, wi, wo) else {
            return 0.0;
        };
        self.nested.pdf(&psp, pwi, pwo, wl)
    }

    fn eval_pdf(
        &self,
        sp: &ShadingPoint,
        wi: Vec3,
        wo: Vec3,
        wl: &Wavelengths,
    ) -> (SampledSpectrum, f32) {
        let Some((f, psp, pwi, pwo)) = self.nested_view(sp, wi, wo) else {
            return (SampledSpectrum::ZERO, 0.0);
        };
        let (v, pdf) = self.nested.eval_pdf(&psp, pwi, pwo, wl);
        (v * self.shadowing(f.n, wo), pdf)
    }

    fn sample(
        &self,
        sp: &ShadingPoint,
        wi: Vec3,
        u_lobe: f32,
        u_dir: Vec2,
        wl: &mut Wavelengths,
    ) -> Option<BsdfSample> {
        let f = self.frame(wi);
        let mut s = self
            .nested
            .sample(&nested_point(sp, &f), f.to_local(wi), u_lobe, u_dir, wl)?;
        let pwo = s.wo;
        s.wo = f.to_world(pwo);
        if pwo.z * s.wo.z <= 0.0 {
            return None;
        }
        s.weight = s.weight * self.shadowing(f.n, s.wo);
        Some(s)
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
        let pdf = b.pdf(&sp, wi, s.wo, &wl);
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
