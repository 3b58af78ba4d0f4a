//! Runtime BSDFs, evaluated in the local shading frame (+z is the normal). Directions point
//! away from the surface: `wi` toward where the path came from, `wo` toward where it goes.
//! Like Mitsuba, `eval` returns f·|cos θo| and `sample` returns that divided by the pdf.

pub mod blend;
pub mod microfacet;
pub mod plastic;
pub mod polarizer;
pub mod principled;
pub mod principledthin;
#[cfg(test)]
mod rough_tests;
pub mod roughconductor;
pub mod roughdielectric;
pub mod thindielectric;

use super::texture::Tex;
use crate::optics::fresnel::{fresnel_conductor, fresnel_dielectric};
use crate::sample::{cosine_hemisphere_pdf, square_to_cosine_hemisphere};
use crate::spectral::{SampledSpectrum, Spectrum, Wavelengths};
use glam::{Vec2, Vec3};

pub mod perturb;

pub use super::shading::ShadingPoint;

#[derive(Clone, Debug)]
pub enum Bsdf {
    /// Lambertian, one-sided.
    Diffuse {
        reflectance: Tex,
    },
    /// Smooth dielectric interface; `eta` = interior / exterior index. With `dispersion`
    /// (η as a function of λ), the first interaction keeps only the hero wavelength.
    Dielectric {
        eta: f32,
        dispersion: Option<Spectrum>,
        reflectance: Tex,
        transmittance: Tex,
    },
    /// Smooth conductor with complex index η + ik (relative to the exterior), one-sided.
    Conductor {
        eta: Spectrum,
        k: Spectrum,
        reflectance: Tex,
    },
    /// Different BSDFs on the two sides; the back one sees mirrored directions.
    TwoSided {
        front: Box<Bsdf>,
        back: Box<Bsdf>,
    },
    /// `nested` with probability `opacity` (clamped to [0, 1]), else a straight
    /// pass-through (a delta event with weight 1, Mitsuba's null component).
    Mask {
        opacity: Tex,
        nested: Box<Bsdf>,
    },
    /// `nested` in the frame tilted by the gradient of `scale · height`.
    BumpMap {
        height: Tex,
        scale: f32,
        opts: perturb::Options,
        nested: Box<Bsdf>,
    },
    /// `nested` in the frame whose normal is 2·rgb − 1 of `normalmap` (shading frame).
    NormalMap {
        normalmap: Tex,
        opts: perturb::Options,
        nested: Box<Bsdf>,
    },
    RoughConductor(Box<roughconductor::RoughConductor>),
    RoughDielectric(Box<roughdielectric::RoughDielectric>),
    ThinDielectric(Box<thindielectric::ThinDielectric>),
    Plastic(Box<plastic::Plastic>),
    RoughPlastic(Box<plastic::RoughPlastic>),
    Blend(Box<blend::Blend>),
    Principled(Box<principled::Principled>),
    PrincipledThin(Box<principledthin::PrincipledThin>),
    /// Ideal linear polarizer sheet (a null interaction; polarizer.rs).
    Polarizer(polarizer::Polarizer),
    /// Ideal linear retarder sheet (a null interaction; polarizer.rs).
    Retarder(polarizer::Retarder),
    /// Lambertian re-radiating surface. Evaluated here (and by every integrator but
    /// `path`), it is a diffuse surface with the matrix's diagonal reflectance; the path
    /// integrator changes the wavelength at it instead (`fluorescence()`, render/path.rs).
    Fluorescent(std::sync::Arc<crate::spectral::bfc::Reradiation>),
}

#[derive(Clone, Copy, Debug)]
pub struct BsdfSample {
    pub wo: Vec3,
    /// Solid-angle density, or the discrete probability for delta lobes.
    pub pdf: f32,
    /// f·|cos θo| / pdf.
    pub weight: SampledSpectrum,
    pub delta: bool,
    /// Relative index of refraction crossed (1 for reflection).
    pub eta: f32,
}

impl BsdfSample {
    /// A non-delta sample whose weight is `value` (f·|cos θo|, what `eval` returns) over
    /// `pdf`; None when the density is not positive and finite or the weight not finite.
    pub fn from_eval(wo: Vec3, pdf: f32, value: SampledSpectrum, eta: f32) -> Option<Self> {
        if !(pdf > 0.0 && pdf.is_finite()) {
            return None;
        }
        let weight = value * (1.0 / pdf);
        weight.is_finite().then_some(BsdfSample {
            wo,
            pdf,
            weight,
            delta: false,
            eta,
        })
    }

    /// A cosine-distributed reflection off a Lambertian lobe of albedo `albedo` (the weight
    /// f·cos θ/pdf is the albedo itself).
    fn lambertian(u2: Vec2, albedo: SampledSpectrum) -> Option<Self> {
        let wo = square_to_cosine_hemisphere(u2);
        let pdf = cosine_hemisphere_pdf(wo);
        (pdf > 0.0).then_some(BsdfSample {
            wo,
            pdf,
            weight: albedo,
            delta: false,
            eta: 1.0,
        })
    }
}

impl Bsdf {
    /// The plugin name with what it wraps ("mask roughconductor"), for `spektral info`
    /// and bind's notes.
    pub fn describe(&self) -> String {
        match self {
            Bsdf::Diffuse { .. } => "diffuse".into(),
            Bsdf::Fluorescent(_) => "fluorescent".into(),
            Bsdf::Dielectric {
                dispersion: Some(_),
                ..
            } => "dielectric (dispersive)".into(),
            Bsdf::Dielectric { .. } => "dielectric".into(),
            Bsdf::Conductor { .. } => "conductor".into(),
            Bsdf::RoughConductor(_) => "roughconductor".into(),
            Bsdf::RoughDielectric(b) if b.dispersion.is_some() => {
                "roughdielectric (dispersive)".into()
            }
            Bsdf::RoughDielectric(_) => "roughdielectric".into(),
            Bsdf::ThinDielectric(b) if b.dispersion.is_some() => {
                "thindielectric (dispersive)".into()
            }
            Bsdf::ThinDielectric(_) => "thindielectric".into(),
            Bsdf::Plastic(_) => "plastic".into(),
            Bsdf::RoughPlastic(_) => "roughplastic".into(),
            Bsdf::Blend(b) => format!(
                "blendbsdf({}, {})",
                Bsdf::describe(&b.first),
                Bsdf::describe(&b.second)
            ),
            Bsdf::Polarizer(_) => "polarizer".into(),
            Bsdf::Principled(_) => "principled".into(),
            Bsdf::PrincipledThin(_) => "principledthin".into(),
            Bsdf::Retarder(_) => "retarder".into(),
            Bsdf::TwoSided { front, back } => {
                let (f, k) = (Bsdf::describe(front), Bsdf::describe(back));
                if f == k {
                    format!("twosided {f}")
                } else {
                    format!("twosided {f}/{k}")
                }
            }
            Bsdf::Mask { nested, .. } => format!("mask {}", Bsdf::describe(nested)),
            Bsdf::BumpMap { nested, .. } => format!("bumpmap {}", Bsdf::describe(nested)),
            Bsdf::NormalMap { nested, .. } => format!("normalmap {}", Bsdf::describe(nested)),
        }
    }

    /// True when every lobe is a delta: emitter sampling cannot help and is skipped.
    pub fn is_delta(&self) -> bool {
        match self {
            Bsdf::Diffuse { .. } | Bsdf::Fluorescent(_) => false,
            Bsdf::Dielectric { .. } | Bsdf::Conductor { .. } => true,
            Bsdf::Polarizer(_) | Bsdf::Retarder(_) => true,
            Bsdf::TwoSided { front, back } => front.is_delta() && back.is_delta(),
            Bsdf::Mask { nested, .. }
            | Bsdf::BumpMap { nested, .. }
            | Bsdf::NormalMap { nested, .. } => nested.is_delta(),
            Bsdf::ThinDielectric(_) => true,
            // Dispersive: every sample is treated as a delta lobe (no emitter connection).
            Bsdf::RoughDielectric(b) => b.dispersion.is_some(),
            Bsdf::RoughConductor(_) | Bsdf::Plastic(_) | Bsdf::RoughPlastic(_) => false,
            Bsdf::Principled(_) | Bsdf::PrincipledThin(_) => false,
            Bsdf::Blend(b) => b.first.is_delta() && b.second.is_delta(),
        }
    }

    /// The perturbed frame of a bump or normal map at `sp` for incident `wi` (local).
    fn perturbation(&self, sp: &ShadingPoint, wi: Vec3) -> Option<crate::geometry::Frame> {
        match self {
            Bsdf::BumpMap {
                height,
                scale,
                opts,
                ..
            } => {
                let g = height.eval_1_grad(sp) * *scale;
                Some(perturb::perturbed_frame(
                    perturb::bump_normal(sp, g),
                    wi,
                    opts.flip_invalid_normals,
                ))
            }
            Bsdf::NormalMap {
                normalmap, opts, ..
            } => Some(perturb::perturbed_frame(
                perturb::map_normal(normalmap.eval_3(sp)),
                wi,
                opts.flip_invalid_normals,
            )),
            _ => None,
        }
    }

    /// The shadow-terminator weight of a bump or normal map (1 when switched off).
    fn shadowing(&self, n: Vec3, wo: Vec3) -> f32 {
        match self {
            Bsdf::BumpMap { opts, .. } | Bsdf::NormalMap { opts, .. }
                if opts.use_shadowing_function =>
            {
                perturb::shadow_terminator(n, wo)
            }
            _ => 1.0,
        }
    }

    fn mask_opacity(opacity: &Tex, sp: &ShadingPoint) -> f32 {
        let a = opacity.eval_1(sp);
        if a.is_nan() { 0.0 } else { a.clamp(0.0, 1.0) }
    }

    pub fn eval(&self, sp: &ShadingPoint, wi: Vec3, wo: Vec3, wl: &Wavelengths) -> SampledSpectrum {
        match self {
            Bsdf::Diffuse { reflectance } => {
                if wi.z <= 0.0 || wo.z <= 0.0 {
                    return SampledSpectrum::ZERO;
                }
                reflectance.eval(sp, wl) * (wo.z * std::f32::consts::FRAC_1_PI)
            }
            Bsdf::Fluorescent(m) => {
                if wi.z <= 0.0 || wo.z <= 0.0 {
                    return SampledSpectrum::ZERO;
                }
                SampledSpectrum(wl.lambda.map(|l| m.reflectance(l)))
                    * (wo.z * std::f32::consts::FRAC_1_PI)
            }
            Bsdf::Dielectric { .. }
            | Bsdf::Conductor { .. }
            | Bsdf::Polarizer(_)
            | Bsdf::Retarder(_) => SampledSpectrum::ZERO,
            Bsdf::TwoSided { front, back } => match side(wi) {
                Side::Front => front.eval(sp, wi, wo, wl),
                Side::Back => back.eval(sp, mirror(wi), mirror(wo), wl),
            },
            Bsdf::Mask { opacity, nested } => {
                nested.eval(sp, wi, wo, wl) * Self::mask_opacity(opacity, sp)
            }
            Bsdf::BumpMap { nested, .. } | Bsdf::NormalMap { nested, .. } => {
                let f = self.perturbation(sp, wi).unwrap();
                let (pwi, pwo) = (f.to_local(wi), f.to_local(wo));
                if wo.z * pwo.z <= 0.0 {
                    return SampledSpectrum::ZERO;
                }
                nested.eval(&perturb::nested_point(sp, &f), pwi, pwo, wl) * self.shadowing(f.n, wo)
            }
            Bsdf::RoughConductor(b) => b.eval(sp, wi, wo, wl),
            Bsdf::RoughDielectric(b) => b.eval(sp, wi, wo, wl),
            Bsdf::ThinDielectric(_) => SampledSpectrum::ZERO,
            Bsdf::Plastic(b) => b.eval(sp, wi, wo, wl),
            Bsdf::RoughPlastic(b) => b.eval(sp, wi, wo, wl),
            Bsdf::Blend(b) => b.eval(sp, wi, wo, wl),
            Bsdf::Principled(b) => b.eval(sp, wi, wo, wl),
            Bsdf::PrincipledThin(b) => b.eval(sp, wi, wo, wl),
        }
    }

    pub fn pdf(&self, sp: &ShadingPoint, wi: Vec3, wo: Vec3) -> f32 {
        match self {
            Bsdf::Diffuse { .. } | Bsdf::Fluorescent(_) => {
                if wi.z <= 0.0 || wo.z <= 0.0 {
                    0.0
                } else {
                    cosine_hemisphere_pdf(wo)
                }
            }
            Bsdf::Dielectric { .. }
            | Bsdf::Conductor { .. }
            | Bsdf::Polarizer(_)
            | Bsdf::Retarder(_) => 0.0,
            Bsdf::TwoSided { front, back } => match side(wi) {
                Side::Front => front.pdf(sp, wi, wo),
                Side::Back => back.pdf(sp, mirror(wi), mirror(wo)),
            },
            Bsdf::Mask { opacity, nested } => {
                nested.pdf(sp, wi, wo) * Self::mask_opacity(opacity, sp)
            }
            Bsdf::BumpMap { nested, .. } | Bsdf::NormalMap { nested, .. } => {
                let f = self.perturbation(sp, wi).unwrap();
                let (pwi, pwo) = (f.to_local(wi), f.to_local(wo));
                if wo.z * pwo.z <= 0.0 {
                    return 0.0;
                }
                nested.pdf(&perturb::nested_point(sp, &f), pwi, pwo)
            }
            Bsdf::RoughConductor(b) => b.pdf(sp, wi, wo),
            Bsdf::RoughDielectric(b) => b.pdf(sp, wi, wo),
            Bsdf::ThinDielectric(_) => 0.0,
            Bsdf::Plastic(b) => b.pdf(wi, wo),
            Bsdf::RoughPlastic(b) => b.pdf(wi, wo),
            Bsdf::Blend(b) => b.pdf(sp, wi, wo),
            Bsdf::Principled(b) => b.pdf(sp, wi, wo),
            Bsdf::PrincipledThin(b) => b.pdf(sp, wi, wo),
        }
    }

    /// The re-radiation matrix of a fluorescent surface (top level only: nested in another
    /// BSDF it acts as its diagonal reflectance).
    pub fn fluorescence(&self) -> Option<&crate::spectral::bfc::Reradiation> {
        match self {
            Bsdf::Fluorescent(m) => Some(m),
            _ => None,
        }
    }

    /// True when the outcome depends on the wavelength (a dispersive interface).
    pub fn is_dispersive(&self) -> bool {
        match self {
            Bsdf::Dielectric { dispersion, .. } => dispersion.is_some(),
            Bsdf::TwoSided { front, back } => front.is_dispersive() || back.is_dispersive(),
            Bsdf::Mask { nested, .. }
            | Bsdf::BumpMap { nested, .. }
            | Bsdf::NormalMap { nested, .. } => nested.is_dispersive(),
            Bsdf::RoughDielectric(b) => b.dispersion.is_some(),
            Bsdf::ThinDielectric(b) => b.dispersion.is_some(),
            Bsdf::Blend(b) => b.first.is_dispersive() || b.second.is_dispersive(),
            _ => false,
        }
    }

    /// Samples an outgoing direction. A dispersive interface terminates the secondary
    /// wavelengths of `wl` (pbrt-v4's scheme): one refracted direction serves one λ.
    pub fn sample(
        &self,
        sp: &ShadingPoint,
        wi: Vec3,
        u1: f32,
        u2: Vec2,
        wl: &mut Wavelengths,
    ) -> Option<BsdfSample> {
        match self {
            Bsdf::Diffuse { reflectance } => {
                if wi.z <= 0.0 {
                    return None;
                }
                BsdfSample::lambertian(u2, reflectance.eval(sp, wl))
            }
            Bsdf::Fluorescent(m) => {
                if wi.z <= 0.0 {
                    return None;
                }
                BsdfSample::lambertian(u2, SampledSpectrum(wl.lambda.map(|l| m.reflectance(l))))
            }
            Bsdf::Dielectric {
                eta,
                dispersion,
                reflectance,
                transmittance,
            } => {
                let eta = match dispersion {
                    Some(curve) => {
                        wl.terminate_secondary();
                        curve.eval_at(wl.lambda[0])
                    }
                    None => *eta,
                };
                let f = fresnel_dielectric(wi.z, eta);
                if u1 <= f.reflectance {
                    let wo = Vec3::new(-wi.x, -wi.y, wi.z);
                    Some(BsdfSample {
                        wo,
                        pdf: f.reflectance,
                        weight: reflectance.eval(sp, wl),
                        delta: true,
                        eta: 1.0,
                    })
                } else {
                    let wo =
                        Vec3::new(-f.eta_ti * wi.x, -f.eta_ti * wi.y, f.cos_theta_t).normalize();
                    // Radiance is compressed entering a denser medium: scale by (η_t/η_i)⁻².
                    let factor = f.eta_ti * f.eta_ti;
                    Some(BsdfSample {
                        wo,
                        pdf: 1.0 - f.reflectance,
                        weight: transmittance.eval(sp, wl) * factor,
                        delta: true,
                        eta: f.eta_it,
                    })
                }
            }
            Bsdf::Conductor {
                eta,
                k,
                reflectance,
            } => {
                if wi.z <= 0.0 {
                    return None;
                }
                let (e, kk) = (eta.eval(wl), k.eval(wl));
                let mut f = SampledSpectrum::ZERO;
                for i in 0..f.0.len() {
                    f.0[i] = fresnel_conductor(wi.z, e.0[i], kk.0[i]);
                }
                let wo = Vec3::new(-wi.x, -wi.y, wi.z);
                Some(BsdfSample {
                    wo,
                    pdf: 1.0,
                    weight: f * reflectance.eval(sp, wl),
                    delta: true,
                    eta: 1.0,
                })
            }
            Bsdf::Polarizer(p) => Some(polarizer::sample_null(sp, wi, &p.transmittance, 0.5, wl)),
            Bsdf::Retarder(r) => Some(polarizer::sample_null(sp, wi, &r.transmittance, 1.0, wl)),
            Bsdf::TwoSided { front, back } => match side(wi) {
                Side::Front => front.sample(sp, wi, u1, u2, wl),
                Side::Back => back.sample(sp, mirror(wi), u1, u2, wl).map(|mut s| {
                    s.wo = mirror(s.wo);
                    s
                }),
            },
            Bsdf::Mask { opacity, nested } => {
                let a = Self::mask_opacity(opacity, sp);
                if u1 >= a {
                    // The transparent part: straight through, weight (1 − a)/(1 − a).
                    Some(BsdfSample {
                        wo: -wi,
                        pdf: 1.0 - a,
                        weight: SampledSpectrum::ONE,
                        delta: true,
                        eta: 1.0,
                    })
                } else {
                    let mut s = nested.sample(sp, wi, u1 / a, u2, wl)?;
                    s.pdf *= a;
                    Some(s)
                }
            }
            Bsdf::BumpMap { nested, .. } | Bsdf::NormalMap { nested, .. } => {
                let f = self.perturbation(sp, wi).unwrap();
                let mut s =
                    nested.sample(&perturb::nested_point(sp, &f), f.to_local(wi), u1, u2, wl)?;
                let pwo = s.wo;
                s.wo = f.to_world(pwo);
                if pwo.z * s.wo.z <= 0.0 {
                    return None;
                }
                s.weight = s.weight * self.shadowing(f.n, s.wo);
                Some(s)
            }
            Bsdf::RoughConductor(b) => b.sample(sp, wi, u2, wl),
            Bsdf::RoughDielectric(b) => b.sample(sp, wi, u1, u2, wl),
            Bsdf::ThinDielectric(b) => b.sample(sp, wi, u1, wl),
            Bsdf::Plastic(b) => b.sample(sp, wi, u1, u2, wl),
            Bsdf::RoughPlastic(b) => b.sample(sp, wi, u1, u2, wl),
            Bsdf::Blend(b) => b.sample(sp, wi, u1, u2, wl),
            Bsdf::Principled(b) => b.sample(sp, wi, u1, u2, wl),
            Bsdf::PrincipledThin(b) => b.sample(sp, wi, u1, u2, wl),
        }
    }
}

enum Side {
    Front,
    Back,
}

fn side(wi: Vec3) -> Side {
    if wi.z >= 0.0 { Side::Front } else { Side::Back }
}

fn mirror(v: Vec3) -> Vec3 {
    Vec3::new(v.x, v.y, -v.z)
}

#[cfg(test)]
mod tests {
    use super::*;

    const SP: ShadingPoint = ShadingPoint {
        uv: Vec2::ZERO,
        dp_du: Vec3::X,
        dp_dv: Vec3::Y,
        ng: Vec3::Z,
        face: 0,
        bary: Vec2::ZERO,
    };

    fn wl() -> Wavelengths {
        Wavelengths::sample_visible(0.25)
    }

    #[test]
    fn diffuse_eval_matches_sample_weight() {
        let b = Bsdf::Diffuse {
            reflectance: Tex::constant(0.7),
        };
        let wi = Vec3::new(0.3, 0.1, 0.9).normalize();
        let s = b
            .sample(&SP, wi, 0.5, Vec2::new(0.3, 0.8), &mut wl())
            .unwrap();
        let f = b.eval(&SP, wi, s.wo, &wl());
        let pdf = b.pdf(&SP, wi, s.wo);
        assert!((f.0[0] / pdf - s.weight.0[0]).abs() < 1e-5);
        assert!((s.weight.0[0] - 0.7).abs() < 1e-6);
        // One-sided: nothing from below.
        assert!(
            b.sample(&SP, -wi, 0.5, Vec2::new(0.3, 0.8), &mut wl())
                .is_none()
        );
    }

    #[test]
    fn twosided_diffuse_reflects_below() {
        let d = Bsdf::Diffuse {
            reflectance: Tex::constant(0.5),
        };
        let b = Bsdf::TwoSided {
            front: Box::new(d.clone()),
            back: Box::new(d),
        };
        let wi = Vec3::new(0.0, 0.0, -1.0);
        let s = b
            .sample(&SP, wi, 0.5, Vec2::new(0.3, 0.8), &mut wl())
            .unwrap();
        assert!(s.wo.z < 0.0);
        assert!(b.eval(&SP, wi, s.wo, &wl()).0[0] > 0.0);
    }

    #[test]
    fn dielectric_refraction_obeys_snell() {
        let b = Bsdf::Dielectric {
            eta: 1.5,
            dispersion: None,
            reflectance: Tex::constant(1.0),
            transmittance: Tex::constant(1.0),
        };
        let wi = Vec3::new(0.6, 0.0, 0.8);
        let mut w = wl();
        let s = b.sample(&SP, wi, 0.999, Vec2::ZERO, &mut w).unwrap();
        assert!(
            !w.secondary_terminated(),
            "a constant IOR keeps all four wavelengths"
        );
        assert!(s.wo.z < 0.0);
        let sin_i = 0.6f32;
        let sin_t = (s.wo.x * s.wo.x + s.wo.y * s.wo.y).sqrt();
        assert!((sin_i - 1.5 * sin_t).abs() < 1e-5, "{sin_t}");
        assert!((s.eta - 1.5).abs() < 1e-6);
        // From inside at a steep angle: total internal reflection, always.
        let inside = Vec3::new(0.9, 0.0, -(1.0f32 - 0.81).sqrt());
        let s = b.sample(&SP, inside, 0.999, Vec2::ZERO, &mut wl()).unwrap();
        assert!(s.wo.z < 0.0 && (s.pdf - 1.0).abs() < 1e-6);
    }

    #[test]
    fn dispersive_dielectric_keeps_only_the_hero() {
        let curve = Spectrum::pointwise(vec![360.0, 830.0], vec![1.6, 1.4]).unwrap();
        let b = Bsdf::Dielectric {
            eta: 1.5,
            dispersion: Some(curve.clone()),
            reflectance: Tex::constant(1.0),
            transmittance: Tex::constant(1.0),
        };
        let mut w = wl();
        let wi = Vec3::new(0.6, 0.0, 0.8);
        let s = b.sample(&SP, wi, 0.999, Vec2::ZERO, &mut w).unwrap();
        assert!(w.secondary_terminated());
        let sin_t = (s.wo.x * s.wo.x + s.wo.y * s.wo.y).sqrt();
        assert!((0.6 - curve.eval_at(w.lambda[0]) * sin_t).abs() < 1e-5);
    }
}
