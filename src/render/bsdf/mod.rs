//! Runtime BSDFs, evaluated in the local shading frame (+z is the normal). Directions point
//! away from the surface: `wi` toward where the path came from, `wo` toward where it goes.
//! Like Mitsuba, `eval` returns f·|cos θo| and `sample` returns that divided by the pdf.
//!
//! One interface, [`BsdfModel`], that every BSDF implements with the same signatures; one
//! file per BSDF, holding its scalar and its polarized model. [`Bsdf`] is the material bind
//! builds (runtime polymorphism by enum, no `Box<dyn>` in the hot loop). At a hit,
//! [`Bsdf::at`] reads its textures once and gives a [`ShadedBsdf`] (pbrt-v4's material →
//! BxDF step, shaded.rs): each BSDF that nests no other has a texture-free value
//! (`diffuse::Diffuse`, `roughconductor::RoughConductorAt`, …) whose eval/pdf/sample read
//! plain numbers; the adapters (`twosided`, `mask`, `bumpmap`/`normalmap`, `blendbsdf`) are
//! generic over what they nest, so they hold their own texture values and their nested
//! BSDFs' shaded values, two levels deep. The method sets several BSDFs share are the
//! macros below.

/// `eval` and `pdf` of a BSDF whose lobes are all deltas: there is nothing to evaluate
/// between two given directions (it is only sampled).
macro_rules! delta_lobes_only {
    () => {
        fn eval(&self, _: &ShadingPoint, _: Vec3, _: Vec3, _: &Wavelengths) -> SampledSpectrum {
            SampledSpectrum::ZERO
        }

        fn pdf(&self, _: &ShadingPoint, _: Vec3, _: Vec3, _: &Wavelengths) -> f32 {
            0.0
        }
    };
}

/// `eval`, `pdf` and `eval_pdf` of a Disney model, through the guards it shares
/// (`principled::Guarded`).
macro_rules! guarded_eval_pdf {
    () => {
        fn eval(
            &self,
            _sp: &ShadingPoint,
            wi: Vec3,
            wo: Vec3,
            wl: &Wavelengths,
        ) -> SampledSpectrum {
            self.guarded_eval(wi, wo, wl)
        }

        fn pdf(&self, _sp: &ShadingPoint, wi: Vec3, wo: Vec3, _wl: &Wavelengths) -> f32 {
            self.guarded_pdf(wi, wo)
        }

        fn eval_pdf(
            &self,
            _sp: &ShadingPoint,
            wi: Vec3,
            wo: Vec3,
            wl: &Wavelengths,
        ) -> (SampledSpectrum, f32) {
            self.guarded_eval_pdf(wi, wo, wl)
        }
    };
}

pub mod blend;
pub mod conductor;
pub mod dielectric;
pub mod diffuse;
pub mod fluorescent;
pub mod hair;
pub mod mask;
pub mod microfacet;
pub mod null;
pub mod perturb;
pub mod plastic;
pub mod polarizer;
pub mod pplastic;
pub mod principled;
pub mod principledthin;
#[cfg(test)]
mod rough_tests;
pub mod roughconductor;
pub mod roughdielectric;
mod shaded;
pub mod thindielectric;
pub mod twosided;

use super::polarization::MuellerSpectrum;
use super::polarization::bsdf::{PolarizedModel, to_world};
use super::texture::Tex;
use crate::geometry::Frame;
use crate::sample::{cosine_hemisphere_pdf, square_to_cosine_hemisphere};
use crate::spectral::{SampledSpectrum, Spectrum, Wavelengths};
use glam::{Vec2, Vec3};

pub use super::shading::ShadingPoint;
pub use shaded::{Adapter, Layer, Leaf, ShadedBsdf};

/// What every BSDF answers. Directions are local to the shading frame; `wl` the
/// wavelengths the light travels at.
pub trait BsdfModel {
    /// Which lobes it has (and whether it is dispersive).
    fn flags(&self) -> BsdfFlags;

    /// f·|cos θo|.
    fn eval(&self, sp: &ShadingPoint, wi: Vec3, wo: Vec3, wl: &Wavelengths) -> SampledSpectrum;

    /// The solid-angle density with which `sample` picks `wo` (0 for delta lobes).
    fn pdf(&self, sp: &ShadingPoint, wi: Vec3, wo: Vec3, wl: &Wavelengths) -> f32;

    /// `eval` and `pdf` together; BSDFs whose two share work (the half vector, the
    /// roughness, the lobe weights) compute it once.
    fn eval_pdf(
        &self,
        sp: &ShadingPoint,
        wi: Vec3,
        wo: Vec3,
        wl: &Wavelengths,
    ) -> (SampledSpectrum, f32) {
        (self.eval(sp, wi, wo, wl), self.pdf(sp, wi, wo, wl))
    }

    /// Samples an outgoing direction: `u_lobe` picks the lobe, `u_dir` the direction in
    /// it. A dispersive interface terminates the secondary wavelengths of `wl`.
    fn sample(
        &self,
        sp: &ShadingPoint,
        wi: Vec3,
        u_lobe: f32,
        u_dir: Vec2,
        wl: &mut Wavelengths,
    ) -> Option<BsdfSample>;

    /// How it changes polarization between the local directions `wi` (toward the camera
    /// side) and `wo` (toward the light side); `frame` is the shading frame (for the axes
    /// of polarizers). Built on the scalar model: it only says how the scalar value is
    /// spread over the Stokes components.
    fn polarized_model(
        &self,
        _sp: &ShadingPoint,
        _frame: &Frame,
        _wi: Vec3,
        _wo: Vec3,
        _wl: &Wavelengths,
    ) -> PolarizedModel {
        PolarizedModel::Depolarizing
    }

    /// Polarized `eval` (f·|cos θo| as a Mueller matrix in implicit world bases).
    fn eval_polarized(
        &self,
        sp: &ShadingPoint,
        frame: &Frame,
        wi: Vec3,
        wo: Vec3,
        wl: &Wavelengths,
    ) -> MuellerSpectrum {
        let v = self.eval(sp, wi, wo, wl);
        if v.is_black() {
            return MuellerSpectrum::ZERO;
        }
        to_world(
            self.polarized_model(sp, frame, wi, wo, wl),
            v,
            frame,
            wi,
            wo,
        )
    }

    /// Polarized `sample`: the scalar sample and its weight as a Mueller matrix.
    fn sample_polarized(
        &self,
        sp: &ShadingPoint,
        frame: &Frame,
        wi: Vec3,
        u_lobe: f32,
        u_dir: Vec2,
        wl: &mut Wavelengths,
    ) -> Option<(BsdfSample, MuellerSpectrum)> {
        let bs = self.sample(sp, wi, u_lobe, u_dir, wl)?;
        let m = to_world(
            self.polarized_model(sp, frame, wi, bs.wo, wl),
            bs.weight,
            frame,
            wi,
            bs.wo,
        );
        Some((bs, m))
    }
}

/// The lobes of a BSDF (Mitsuba's BSDFFlags, reduced to what spektral asks).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct BsdfFlags(u8);

impl BsdfFlags {
    pub const NONE: BsdfFlags = BsdfFlags(0);
    pub const DIFFUSE_REFLECTION: BsdfFlags = BsdfFlags(1);
    pub const GLOSSY_REFLECTION: BsdfFlags = BsdfFlags(2);
    pub const DELTA_REFLECTION: BsdfFlags = BsdfFlags(4);
    pub const DIFFUSE_TRANSMISSION: BsdfFlags = BsdfFlags(8);
    pub const GLOSSY_TRANSMISSION: BsdfFlags = BsdfFlags(16);
    /// A delta transmission, including straight pass-through (null) events.
    pub const DELTA_TRANSMISSION: BsdfFlags = BsdfFlags(32);
    /// The outcome depends on the wavelength: sampling terminates the secondary ones.
    pub const DISPERSIVE: BsdfFlags = BsdfFlags(64);

    const SMOOTH: u8 = 1 | 2 | 8 | 16;

    pub const fn union(self, o: BsdfFlags) -> BsdfFlags {
        BsdfFlags(self.0 | o.0)
    }

    pub fn contains(self, other: BsdfFlags) -> bool {
        self.0 & other.0 == other.0
    }

    /// Every lobe is a delta: emitter sampling cannot help and is skipped.
    pub fn is_delta(self) -> bool {
        self.0 & Self::SMOOTH == 0
    }

    pub fn is_dispersive(self) -> bool {
        self.contains(BsdfFlags::DISPERSIVE)
    }
}

impl std::ops::BitOr for BsdfFlags {
    type Output = BsdfFlags;
    fn bitor(self, o: BsdfFlags) -> BsdfFlags {
        BsdfFlags(self.0 | o.0)
    }
}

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
        eta: Tex,
        k: Tex,
        reflectance: Tex,
    },
    /// Different BSDFs on the two sides; the back one sees mirrored directions.
    TwoSided {
        front: Box<Bsdf>,
        back: Box<Bsdf>,
    },
    /// `nested` with probability `opacity` (clamped to [0, 1]), else a straight
    /// pass-through (a delta event with weight 1, Mitsuba's null component; mask.rs).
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
    /// `nested` in the frame whose normal a POV-Ray normal pattern tilts (its map from the
    /// camera-centred world folded into the normal's `to_pattern`).
    PatternNormal {
        normal: std::sync::Arc<crate::pattern::normal::Normal>,
        nested: Box<Bsdf>,
    },
    RoughConductor(Box<roughconductor::RoughConductor>),
    RoughDielectric(Box<roughdielectric::RoughDielectric>),
    ThinDielectric(Box<thindielectric::ThinDielectric>),
    Plastic(Box<plastic::Plastic>),
    RoughPlastic(Box<plastic::RoughPlastic>),
    PolarizedPlastic(Box<pplastic::PolarizedPlastic>),
    Blend(Box<blend::Blend>),
    Principled(Box<principled::Principled>),
    PrincipledThin(Box<principledthin::PrincipledThin>),
    /// Chiang et al. 2016's fibre model (hair.rs).
    Hair(Box<hair::Hair>),
    /// Ideal linear polarizer sheet (a null interaction; polarizer.rs).
    Polarizer(polarizer::Polarizer),
    /// Ideal linear retarder sheet (a null interaction; polarizer.rs).
    Retarder(polarizer::Retarder),
    /// Ideal circular polarizer sheet (a null interaction; polarizer.rs).
    Circular(polarizer::Circular),
    /// Lambertian re-radiating surface. Evaluated here (and by every integrator but
    /// `path`), it is a diffuse surface with the matrix's diagonal reflectance; the path
    /// integrator changes the wavelength at it instead (`fluorescence()`, render/path.rs).
    Fluorescent(std::sync::Arc<crate::spectral::bfc::Reradiation>),
    /// No surface: light passes straight through (Mitsuba's `null`; null.rs).
    Null,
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
    pub(crate) fn lambertian(u2: Vec2, albedo: SampledSpectrum) -> Option<Self> {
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
            Bsdf::PolarizedPlastic(_) => "pplastic".into(),
            Bsdf::Blend(b) => format!(
                "blendbsdf({}, {})",
                Bsdf::describe(&b.first),
                Bsdf::describe(&b.second)
            ),
            Bsdf::Polarizer(_) => "polarizer".into(),
            Bsdf::Principled(_) => "principled".into(),
            Bsdf::PrincipledThin(_) => "principledthin".into(),
            Bsdf::Hair(_) => "hair".into(),
            Bsdf::Retarder(_) => "retarder".into(),
            Bsdf::Circular(c) if c.left_handed => "circular (left-handed)".into(),
            Bsdf::Circular(_) => "circular".into(),
            Bsdf::Null => "null".into(),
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
            Bsdf::PatternNormal { nested, .. } => {
                format!("pattern_normal {}", Bsdf::describe(nested))
            }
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

    /// Which lobes it has (known without a shading point).
    pub fn flags(&self) -> BsdfFlags {
        match self {
            Bsdf::Diffuse { .. } | Bsdf::Fluorescent(_) => diffuse::FLAGS,
            Bsdf::Dielectric { dispersion, .. } => {
                dielectric::Dielectric::flags(dispersion.is_some())
            }
            Bsdf::Conductor { .. } => conductor::FLAGS,
            Bsdf::RoughConductor(_) => roughconductor::FLAGS,
            Bsdf::RoughDielectric(b) => b.flags(),
            Bsdf::ThinDielectric(b) => b.flags(),
            Bsdf::Plastic(_) => plastic::PLASTIC_FLAGS,
            Bsdf::RoughPlastic(_) => plastic::ROUGH_PLASTIC_FLAGS,
            Bsdf::PolarizedPlastic(_) => pplastic::FLAGS,
            Bsdf::Principled(b) => b.flags(),
            Bsdf::PrincipledThin(b) => b.flags(),
            Bsdf::Hair(b) => b.flags(),
            Bsdf::Polarizer(_) | Bsdf::Retarder(_) | Bsdf::Circular(_) => polarizer::FLAGS,
            Bsdf::Null => null::FLAGS,
            Bsdf::TwoSided { front, back } => front.flags() | back.flags(),
            Bsdf::Mask { nested, .. } => mask::flags(nested.flags()),
            Bsdf::BumpMap { nested, .. }
            | Bsdf::NormalMap { nested, .. }
            | Bsdf::PatternNormal { nested, .. } => nested.flags(),
            Bsdf::Blend(b) => blend::flags(b.first.flags(), b.second.flags()),
        }
    }

    /// True when every lobe is a delta: emitter sampling cannot help and is skipped.
    pub fn is_delta(&self) -> bool {
        self.flags().is_delta()
    }

    /// True when the outcome depends on the wavelength (a dispersive interface).
    pub fn is_dispersive(&self) -> bool {
        self.flags().is_dispersive()
    }

    /// Whether it has a polarized model (the BSDFs whose files define `polarized_model`);
    /// the polarized mode depolarizes at the others (bind writes a note in the render log).
    pub fn has_polarized_model(&self) -> bool {
        match self {
            Bsdf::Diffuse { .. }
            | Bsdf::Dielectric { .. }
            | Bsdf::Conductor { .. }
            | Bsdf::Polarizer(_)
            | Bsdf::Retarder(_)
            | Bsdf::Circular(_)
            | Bsdf::Null => true,
            Bsdf::TwoSided { front, back } => {
                front.has_polarized_model() && back.has_polarized_model()
            }
            _ => false,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SP: ShadingPoint = ShadingPoint::FLAT;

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
        let pdf = b.pdf(&SP, wi, s.wo, &wl());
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
            "a constant IOR keeps all its wavelengths"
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
