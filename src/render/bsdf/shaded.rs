//! A BSDF at one shading point ([`Bsdf::at`], pbrt-v4's material → BxDF step): its
//! textures read once, so that eval, pdf and sample read plain numbers. A BSDF that nests
//! no other becomes a [`Leaf`]; an adapter (`twosided`, `mask`, `bumpmap`/`normalmap`,
//! `blendbsdf`) becomes an [`Adapter`] of the shaded values of what it nests, one or two
//! levels deep; deeper nesting keeps its nested BSDFs as they are (each shaded per call).
//! The matches over the variants are the macros here; the values are plain, no allocation.

use super::blend::BlendAt;
use super::mask::Mask;
use super::perturb::Perturbed;
use super::twosided::TwoSided;
use super::{
    Bsdf, BsdfFlags, BsdfModel, BsdfSample, ShadingPoint, conductor, dielectric, diffuse,
    fluorescent, hair, null, plastic, polarizer, pplastic, principled, principledthin,
    roughconductor, roughdielectric, thindielectric,
};
use crate::geometry::Frame;
use crate::render::polarization::bsdf::PolarizedModel;
use crate::spectral::{SampledSpectrum, Wavelengths};
use glam::{Vec2, Vec3};

/// A BSDF at one shading point: what [`Bsdf::at`] makes.
#[derive(Clone, Debug)]
pub enum ShadedBsdf<'a> {
    Leaf(Leaf<'a>),
    /// An adapter of BSDFs that nest no other (`twosided diffuse`, `mask roughconductor`).
    Adapter(Adapter<Leaf<'a>>),
    /// An adapter of those, or of leaves and those (`twosided mask diffuse`).
    Nested(Adapter<Layer<'a>>),
    /// Deeper: the adapter's own textures read, its nested BSDFs shaded per call.
    Composite(Adapter<&'a Bsdf>),
}

/// A BSDF that nests no other, at one shading point.
#[derive(Clone, Debug)]
pub enum Leaf<'a> {
    /// `diffuse`, and `fluorescent` as every integrator but `path` sees it.
    Diffuse(diffuse::Diffuse),
    Dielectric(dielectric::Dielectric<'a>),
    Conductor(conductor::Conductor),
    RoughConductor(roughconductor::RoughConductorAt<'a>),
    RoughDielectric(roughdielectric::RoughDielectricAt<'a>),
    ThinDielectric(thindielectric::ThinDielectricAt<'a>),
    Plastic(plastic::PlasticAt<'a>),
    RoughPlastic(plastic::RoughPlasticAt<'a>),
    PolarizedPlastic(pplastic::PolarizedPlasticAt<'a>),
    Principled(principled::PrincipledAt<'a>),
    PrincipledThin(principledthin::PrincipledThinAt<'a>),
    Hair(hair::HairAt<'a>),
    Polarizer(polarizer::SheetAt<'a, polarizer::Polarizer>),
    Retarder(polarizer::SheetAt<'a, polarizer::Retarder>),
    Circular(polarizer::SheetAt<'a, polarizer::Circular>),
    Null(null::Null),
}

/// A leaf or an adapter of leaves: what a two-level adapter nests.
#[derive(Clone, Debug)]
pub enum Layer<'a> {
    Leaf(Leaf<'a>),
    Adapter(Adapter<Leaf<'a>>),
}

/// An adapter at one shading point, its own textures read, nesting `B`s.
#[derive(Clone, Copy, Debug)]
pub enum Adapter<B> {
    TwoSided(TwoSided<B>),
    Mask(Mask<B>),
    /// `bumpmap` or `normalmap`.
    Perturbed(Perturbed<B>),
    Blend(BlendAt<B>),
}

impl<'a, B> Adapter<B> {
    /// The adapter `bsdf` at `sp`, what it nests made by `nested` (None when `bsdf` is no
    /// adapter or `nested` cannot make one of its BSDFs).
    fn at(
        bsdf: &'a Bsdf,
        sp: &ShadingPoint,
        nested: impl Fn(&'a Bsdf) -> Option<B>,
    ) -> Option<Self> {
        Some(match bsdf {
            Bsdf::TwoSided { front, back } => Adapter::TwoSided(TwoSided {
                front: nested(front)?,
                back: nested(back)?,
            }),
            Bsdf::Mask { opacity, nested: n } => Adapter::Mask(Mask::at(opacity, sp, nested(n)?)),
            Bsdf::BumpMap {
                height,
                scale,
                opts,
                nested: n,
            } => Adapter::Perturbed(Perturbed::bump(height, *scale, *opts, sp, nested(n)?)),
            Bsdf::NormalMap {
                normalmap,
                opts,
                nested: n,
            } => Adapter::Perturbed(Perturbed::map(normalmap, *opts, sp, nested(n)?)),
            Bsdf::PatternNormal { normal, nested: n } => {
                Adapter::Perturbed(Perturbed::pattern(normal, sp, nested(n)?))
            }
            Bsdf::Blend(b) => Adapter::Blend(b.at(sp, nested(&b.first)?, nested(&b.second)?)),
            _ => return None,
        })
    }
}

impl Bsdf {
    /// This BSDF at the shading point `sp` and wavelengths `wl`, its textures evaluated
    /// (pbrt-v4's material → BxDF step): integrators make it once per hit and use it for
    /// emitter sampling, MIS and BSDF sampling. Textures draw no random numbers, so this
    /// changes no image. Adapters nested more than two deep read the textures of what they
    /// nest per call.
    pub fn at<'a>(&'a self, sp: &ShadingPoint, wl: &Wavelengths) -> ShadedBsdf<'a> {
        // Most BSDFs nest no other: shaded straight into the result, no `Option` of a
        // leaf made and moved (the enum is ~400 bytes).
        if !self.is_adapter() {
            return ShadedBsdf::Leaf(self.leaf(sp, wl));
        }
        let leaf = |b: &'a Bsdf| b.leaf_at(sp, wl);
        let shaded = match self.depth() {
            0 => leaf(self).map(ShadedBsdf::Leaf),
            1 => Adapter::at(self, sp, leaf).map(ShadedBsdf::Adapter),
            2 => Adapter::at(self, sp, |b| b.layer_at(sp, wl)).map(ShadedBsdf::Nested),
            _ => Adapter::at(self, sp, Some).map(ShadedBsdf::Composite),
        };
        shaded.expect("a BSDF's depth says how it is shaded")
    }

    /// How many adapters deep it nests (0 for a BSDF that nests no other).
    fn depth(&self) -> usize {
        match self {
            Bsdf::TwoSided { front, back } => 1 + front.depth().max(back.depth()),
            Bsdf::Blend(b) => 1 + b.first.depth().max(b.second.depth()),
            Bsdf::Mask { nested, .. }
            | Bsdf::BumpMap { nested, .. }
            | Bsdf::NormalMap { nested, .. }
            | Bsdf::PatternNormal { nested, .. } => 1 + nested.depth(),
            _ => 0,
        }
    }

    /// A leaf, or an adapter of leaves, shaded (None for deeper nesting).
    fn layer_at<'a>(&'a self, sp: &ShadingPoint, wl: &Wavelengths) -> Option<Layer<'a>> {
        match self.leaf_at(sp, wl) {
            Some(l) => Some(Layer::Leaf(l)),
            None => Adapter::at(self, sp, |b| b.leaf_at(sp, wl)).map(Layer::Adapter),
        }
    }

    /// Whether it nests other BSDFs.
    #[inline]
    fn is_adapter(&self) -> bool {
        matches!(
            self,
            Bsdf::TwoSided { .. }
                | Bsdf::Mask { .. }
                | Bsdf::BumpMap { .. }
                | Bsdf::NormalMap { .. }
                | Bsdf::PatternNormal { .. }
                | Bsdf::Blend(_)
        )
    }

    /// The shaded value of a BSDF that nests no other (None for the adapters).
    fn leaf_at<'a>(&'a self, sp: &ShadingPoint, wl: &Wavelengths) -> Option<Leaf<'a>> {
        (!self.is_adapter()).then(|| self.leaf(sp, wl))
    }

    /// The shaded value of a BSDF that nests no other (an adapter is a caller's error).
    #[inline]
    fn leaf<'a>(&'a self, sp: &ShadingPoint, wl: &Wavelengths) -> Leaf<'a> {
        match self {
            Bsdf::Diffuse { reflectance } => {
                Leaf::Diffuse(diffuse::Diffuse::at(reflectance, sp, wl))
            }
            Bsdf::Fluorescent(matrix) => Leaf::Diffuse(fluorescent::at(matrix, wl)),
            Bsdf::Dielectric {
                eta,
                dispersion,
                reflectance,
                transmittance,
            } => Leaf::Dielectric(dielectric::Dielectric::at(
                *eta,
                dispersion.as_ref(),
                reflectance,
                transmittance,
                sp,
                wl,
            )),
            Bsdf::Conductor {
                eta,
                k,
                reflectance,
            } => Leaf::Conductor(conductor::Conductor::at(eta, k, reflectance, sp, wl)),
            Bsdf::RoughConductor(b) => Leaf::RoughConductor(b.at(sp, wl)),
            Bsdf::RoughDielectric(b) => Leaf::RoughDielectric(b.at(sp, wl)),
            Bsdf::ThinDielectric(b) => Leaf::ThinDielectric(b.at(sp, wl)),
            Bsdf::Plastic(b) => Leaf::Plastic(b.at(sp, wl)),
            Bsdf::RoughPlastic(b) => Leaf::RoughPlastic(b.at(sp, wl)),
            Bsdf::PolarizedPlastic(b) => Leaf::PolarizedPlastic(b.at(sp, wl)),
            Bsdf::Principled(b) => Leaf::Principled(b.at(sp, wl)),
            Bsdf::PrincipledThin(b) => Leaf::PrincipledThin(b.at(sp, wl)),
            Bsdf::Hair(b) => Leaf::Hair(b.at(sp, wl)),
            Bsdf::Polarizer(p) => Leaf::Polarizer(p.at(sp, wl)),
            Bsdf::Retarder(r) => Leaf::Retarder(r.at(sp, wl)),
            Bsdf::Circular(c) => Leaf::Circular(c.at(sp, wl)),
            Bsdf::Null => Leaf::Null(null::Null),
            Bsdf::TwoSided { .. }
            | Bsdf::Mask { .. }
            | Bsdf::BumpMap { .. }
            | Bsdf::NormalMap { .. }
            | Bsdf::PatternNormal { .. }
            | Bsdf::Blend(_) => unreachable!("an adapter is no leaf"),
        }
    }
}

/// `$body` with `$m` bound to the value in the variant of `$s` (an enum `$e` whose
/// variants `$v` each hold one model).
macro_rules! variants {
    ($s:expr, [$e:ident: $($v:ident),+], $m:ident => $body:expr) => {
        match $s {
            $($e::$v($m) => $body,)+
        }
    };
}

/// `$m` is `$s` itself (for the enum, whose inherent methods shade it per call).
macro_rules! itself {
    ($s:expr, $m:ident => $body:expr) => {{
        let $m = $s;
        $body
    }};
}

/// `$m` is the model `$s` refers to.
macro_rules! deref_model {
    ($s:expr, $m:ident => $body:expr) => {{
        let $m = &**$s;
        $body
    }};
}

/// Every method of [`BsdfModel`], written once: bodies `$dispatch!(self, [$list,] m =>
/// m.method(…))`, `m` the model `$dispatch` binds.
macro_rules! forwarded_methods {
    ($dispatch:ident $(, $list:tt)?) => {
        fn flags(&self) -> BsdfFlags {
            $dispatch!(self, $($list,)? m => m.flags())
        }
        fn eval(&self, sp: &ShadingPoint, wi: Vec3, wo: Vec3, wl: &Wavelengths) -> SampledSpectrum {
            $dispatch!(self, $($list,)? m => m.eval(sp, wi, wo, wl))
        }
        fn pdf(&self, sp: &ShadingPoint, wi: Vec3, wo: Vec3, wl: &Wavelengths) -> f32 {
            $dispatch!(self, $($list,)? m => m.pdf(sp, wi, wo, wl))
        }
        fn eval_pdf(
            &self,
            sp: &ShadingPoint,
            wi: Vec3,
            wo: Vec3,
            wl: &Wavelengths,
        ) -> (SampledSpectrum, f32) {
            $dispatch!(self, $($list,)? m => m.eval_pdf(sp, wi, wo, wl))
        }
        fn sample(
            &self,
            sp: &ShadingPoint,
            wi: Vec3,
            u_lobe: f32,
            u_dir: Vec2,
            wl: &mut Wavelengths,
        ) -> Option<BsdfSample> {
            $dispatch!(self, $($list,)? m => m.sample(sp, wi, u_lobe, u_dir, wl))
        }
        fn polarized_model(
            &self,
            sp: &ShadingPoint,
            frame: &Frame,
            wi: Vec3,
            wo: Vec3,
            wl: &Wavelengths,
        ) -> PolarizedModel {
            $dispatch!(self, $($list,)? m => m.polarized_model(sp, frame, wi, wo, wl))
        }
    };
}

impl BsdfModel for Leaf<'_> {
    forwarded_methods!(
        variants,
        [Leaf: Diffuse, Dielectric, Conductor, RoughConductor, RoughDielectric, ThinDielectric,
            Plastic, RoughPlastic, PolarizedPlastic, Principled, PrincipledThin, Hair, Polarizer, Retarder, Circular, Null]
    );
}

impl BsdfModel for Layer<'_> {
    forwarded_methods!(variants, [Layer: Leaf, Adapter]);
}

impl<B: BsdfModel> BsdfModel for Adapter<B> {
    forwarded_methods!(variants, [Adapter: TwoSided, Mask, Perturbed, Blend]);
}

impl BsdfModel for ShadedBsdf<'_> {
    forwarded_methods!(variants, [ShadedBsdf: Leaf, Adapter, Nested, Composite]);
}

/// The enum is a model too (deeply nested BSDFs are called through it).
impl BsdfModel for Bsdf {
    forwarded_methods!(itself);
}

/// A reference to a model is the model (the deepest adapters hold `&Bsdf`).
impl<T: BsdfModel + ?Sized> BsdfModel for &T {
    forwarded_methods!(deref_model);
}

/// The enum's own methods shade it at every call (for tests and one-off queries; the
/// integrators shade once per hit with [`Bsdf::at`]).
impl Bsdf {
    pub fn eval(&self, sp: &ShadingPoint, wi: Vec3, wo: Vec3, wl: &Wavelengths) -> SampledSpectrum {
        self.at(sp, wl).eval(sp, wi, wo, wl)
    }

    pub fn pdf(&self, sp: &ShadingPoint, wi: Vec3, wo: Vec3, wl: &Wavelengths) -> f32 {
        self.at(sp, wl).pdf(sp, wi, wo, wl)
    }

    pub fn eval_pdf(
        &self,
        sp: &ShadingPoint,
        wi: Vec3,
        wo: Vec3,
        wl: &Wavelengths,
    ) -> (SampledSpectrum, f32) {
        self.at(sp, wl).eval_pdf(sp, wi, wo, wl)
    }

    /// Samples an outgoing direction. A dispersive interface terminates the secondary
    /// wavelengths of `wl` (pbrt-v4's scheme): one refracted direction serves one λ.
    pub fn sample(
        &self,
        sp: &ShadingPoint,
        wi: Vec3,
        u_lobe: f32,
        u_dir: Vec2,
        wl: &mut Wavelengths,
    ) -> Option<BsdfSample> {
        self.at(sp, wl).sample(sp, wi, u_lobe, u_dir, wl)
    }

    pub fn polarized_model(
        &self,
        sp: &ShadingPoint,
        frame: &Frame,
        wi: Vec3,
        wo: Vec3,
        wl: &Wavelengths,
    ) -> PolarizedModel {
        self.at(sp, wl).polarized_model(sp, frame, wi, wo, wl)
    }
}
