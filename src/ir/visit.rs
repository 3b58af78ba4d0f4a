//! One walk over every spectrum and texture of a scene, with the role each spectrum plays
//! where it sits (a reflectance, an emission, a conductor's η or k, a scalar parameter), so
//! passes that only want to reach spectra (the RGB → spectral rewrite, `info`'s texture list)
//! need no match over every BSDF variant of their own.
//!
//! The order is the order of the fields in the IR. A spectrum that is a texture is reported
//! as a spectrum, then its texture, then (a checkerboard's) colours in the same role. The
//! read-only walk reports a two-sided BSDF given once (front == back) once; the mutable one
//! visits both sides, so both stay the same.

use super::{
    Bsdf, ConductorIor, Emitter, Fluorescence, HairAbsorption, Roughness, Scene, SpectrumDesc,
    Texture, Volume,
};
use crate::diag::Span;

/// What a spectrum stands for where it sits.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Role {
    /// A bounded colour: reflectances, transmittances, a projector's irradiance.
    Reflectance,
    /// Light an emitter gives off (RGB and floats relative to D65).
    Emission,
    /// A conductor's η or k.
    ComplexIor,
    /// A number or grey texture: roughness, opacity, a blend weight, a Disney parameter.
    Scalar,
}

/// What the read-only walk reports: each BSDF node (before its contents), each spectrum
/// with its role, each texture.
pub enum Item<'a> {
    Bsdf(&'a Bsdf),
    Spectrum(&'a SpectrumDesc, Role),
    Texture(&'a Texture),
}

/// What the mutable walk reports (see [`Item`]).
pub enum ItemMut<'a> {
    Bsdf(&'a mut Bsdf),
    Spectrum(&'a mut SpectrumDesc, Role),
    Texture(&'a mut Texture),
}

/// The walk, written once for both `&` and `&mut` (`$m` is empty or `mut`; `$skip_same`
/// says whether a two-sided BSDF with equal sides is walked once).
macro_rules! walkers {
    ($item:ident, $bsdf:ident, $emitter:ident, $spectrum:ident, $texture:ident, $skip_same:expr, $($m:tt)?) => {
        fn $spectrum(d: &$($m)? SpectrumDesc, role: Role, f: &mut dyn FnMut($item<'_>)) {
            f($item::Spectrum(&$($m)? *d, role));
            if let SpectrumDesc::Texture(t) = d {
                $texture(&$($m)? **t, role, f);
            }
        }

        fn $texture(t: &$($m)? Texture, role: Role, f: &mut dyn FnMut($item<'_>)) {
            f($item::Texture(&$($m)? *t));
            match t {
                Texture::Checkerboard { color0, color1, .. } => {
                    $spectrum(color0, role, f);
                    $spectrum(color1, role, f);
                }
                Texture::Volume { volume, .. } => match &$($m)? **volume {
                    Volume::Value(value) | Volume::Const { value, .. } => {
                        $spectrum(value, role, f)
                    }
                    Volume::Grid(_) | Volume::Density(_) => {}
                },
                Texture::Pattern { map, .. } => {
                    for (_, entry) in map {
                        $spectrum(entry, role, f);
                    }
                }
                _ => {}
            }
        }

        fn $bsdf(b: &$($m)? Bsdf, f: &mut dyn FnMut($item<'_>)) {
            use Role::{ComplexIor, Reflectance, Scalar};
            f($item::Bsdf(&$($m)? *b));
            let alpha = |a: &$($m)? Roughness, f: &mut dyn FnMut($item<'_>)| match a {
                Roughness::Isotropic(a) => $spectrum(a, Scalar, f),
                Roughness::Anisotropic { u, v } => {
                    $spectrum(u, Scalar, f);
                    $spectrum(v, Scalar, f);
                }
            };
            let ior = |i: &$($m)? ConductorIor, f: &mut dyn FnMut($item<'_>)| {
                if let ConductorIor::Explicit { eta, k } = i {
                    $spectrum(eta, ComplexIor, f);
                    $spectrum(k, ComplexIor, f);
                }
            };
            match b {
                Bsdf::Diffuse { reflectance } => $spectrum(reflectance, Reflectance, f),
                Bsdf::Fluorescent(fl) => {
                    if let Fluorescence::Parametric { reflectance, .. } = &$($m)? **fl {
                        $spectrum(reflectance, Reflectance, f);
                    }
                }
                Bsdf::Dielectric {
                    specular_reflectance,
                    specular_transmittance,
                    ..
                }
                | Bsdf::ThinDielectric {
                    specular_reflectance,
                    specular_transmittance,
                    ..
                } => {
                    $spectrum(specular_reflectance, Reflectance, f);
                    $spectrum(specular_transmittance, Reflectance, f);
                }
                Bsdf::Conductor {
                    ior: i,
                    specular_reflectance,
                } => {
                    ior(i, f);
                    $spectrum(specular_reflectance, Reflectance, f);
                }
                Bsdf::TwoSided { front, back } => {
                    let same = $skip_same && front == back;
                    $bsdf(front, f);
                    if !same {
                        $bsdf(back, f);
                    }
                }
                Bsdf::Mask { opacity, nested } => {
                    $spectrum(opacity, Scalar, f);
                    $bsdf(nested, f);
                }
                Bsdf::BumpMap { height, nested, .. } => {
                    $texture(height, Scalar, f);
                    $bsdf(nested, f);
                }
                Bsdf::NormalMap {
                    normalmap, nested, ..
                } => {
                    $texture(normalmap, Scalar, f);
                    $bsdf(nested, f);
                }
                Bsdf::PatternNormal { nested, .. } => $bsdf(nested, f),
                Bsdf::RoughConductor {
                    microfacet,
                    ior: i,
                    specular_reflectance,
                } => {
                    alpha(&$($m)? microfacet.alpha, f);
                    ior(i, f);
                    $spectrum(specular_reflectance, Reflectance, f);
                }
                Bsdf::RoughDielectric {
                    microfacet,
                    specular_reflectance,
                    specular_transmittance,
                    ..
                } => {
                    alpha(&$($m)? microfacet.alpha, f);
                    $spectrum(specular_reflectance, Reflectance, f);
                    $spectrum(specular_transmittance, Reflectance, f);
                }
                Bsdf::Plastic {
                    diffuse_reflectance,
                    specular_reflectance,
                    ..
                }
                | Bsdf::RoughPlastic {
                    diffuse_reflectance,
                    specular_reflectance,
                    ..
                } => {
                    $spectrum(diffuse_reflectance, Reflectance, f);
                    $spectrum(specular_reflectance, Reflectance, f);
                }
                Bsdf::PolarizedPlastic {
                    microfacet,
                    diffuse_reflectance,
                    specular_reflectance,
                    ..
                } => {
                    alpha(&$($m)? microfacet.alpha, f);
                    $spectrum(diffuse_reflectance, Reflectance, f);
                    $spectrum(specular_reflectance, Reflectance, f);
                }
                Bsdf::Blend {
                    weight,
                    first,
                    second,
                } => {
                    $spectrum(weight, Scalar, f);
                    $bsdf(first, f);
                    $bsdf(second, f);
                }
                Bsdf::Polarizer { transmittance, .. }
                | Bsdf::Retarder { transmittance, .. }
                | Bsdf::Circular { transmittance, .. } => {
                    $spectrum(transmittance, Reflectance, f)
                }
                Bsdf::Principled(p) => {
                    $spectrum(&$($m)? p.base_color, Reflectance, f);
                    for d in [
                        &$($m)? p.roughness,
                        &$($m)? p.anisotropic,
                        &$($m)? p.metallic,
                        &$($m)? p.spec_trans,
                        &$($m)? p.spec_tint,
                        &$($m)? p.sheen,
                        &$($m)? p.sheen_tint,
                        &$($m)? p.flatness,
                        &$($m)? p.clearcoat,
                        &$($m)? p.clearcoat_gloss,
                    ] {
                        $spectrum(d, Scalar, f);
                    }
                }
                Bsdf::Null => {}
                Bsdf::Hair(h) => {
                    if let HairAbsorption::SigmaA { sigma_a, .. } = &$($m)? h.absorption {
                        $spectrum(sigma_a, Reflectance, f);
                    }
                }
                Bsdf::PrincipledThin(p) => {
                    $spectrum(&$($m)? p.base_color, Reflectance, f);
                    for d in [
                        &$($m)? p.roughness,
                        &$($m)? p.anisotropic,
                        &$($m)? p.spec_trans,
                        &$($m)? p.eta,
                        &$($m)? p.spec_tint,
                        &$($m)? p.sheen,
                        &$($m)? p.sheen_tint,
                        &$($m)? p.flatness,
                        &$($m)? p.diff_trans,
                    ] {
                        $spectrum(d, Scalar, f);
                    }
                }
            }
        }

        fn $emitter(e: &$($m)? Emitter, f: &mut dyn FnMut($item<'_>)) {
            match e {
                Emitter::Area { radiance, .. }
                | Emitter::Constant { radiance, .. }
                | Emitter::Background { radiance, .. } => $spectrum(radiance, Role::Emission, f),
                Emitter::Point { intensity, .. } => $spectrum(intensity, Role::Emission, f),
                Emitter::Spot {
                    intensity, texture, ..
                } => {
                    $spectrum(intensity, Role::Emission, f);
                    if let Some(t) = texture {
                        $texture(t, Role::Emission, f);
                    }
                }
                Emitter::Directional { irradiance, .. } => {
                    $spectrum(irradiance, Role::Emission, f)
                }
                // A reflectance-like colour (times D65·scale in the emitter).
                Emitter::Projector { irradiance, .. } => {
                    $spectrum(irradiance, Role::Reflectance, f)
                }
                // The map is a file: its texels have no description here; a fog's colour is
                // POV-Ray's RGB, read as it is.
                Emitter::Envmap { .. } | Emitter::PovFog { .. } => {}
            }
        }
    };
}

walkers!(
    Item,
    walk_bsdf,
    walk_emitter,
    walk_spectrum,
    walk_texture,
    true,
);
walkers!(
    ItemMut,
    walk_bsdf_mut,
    walk_emitter_mut,
    walk_spectrum_mut,
    walk_texture_mut,
    false,
    mut
);

impl Bsdf {
    /// Every BSDF node, spectrum and texture of this BSDF (nested ones included).
    pub fn visit(&self, f: &mut dyn FnMut(Item<'_>)) {
        walk_bsdf(self, f)
    }

    /// [`Bsdf::visit`], mutably (both sides of a two-sided BSDF).
    pub fn visit_mut(&mut self, f: &mut dyn FnMut(ItemMut<'_>)) {
        walk_bsdf_mut(self, f)
    }
}

impl Emitter {
    /// Every spectrum and texture of this emitter.
    pub fn visit(&self, f: &mut dyn FnMut(Item<'_>)) {
        walk_emitter(self, f)
    }

    /// [`Emitter::visit`], mutably.
    pub fn visit_mut(&mut self, f: &mut dyn FnMut(ItemMut<'_>)) {
        walk_emitter_mut(self, f)
    }
}

impl Scene {
    /// Every spectrum of the scene with its role and the span of the shape or emitter that
    /// holds it: shapes in order (BSDF, then emitter), then the free emitters.
    pub fn for_each_spectrum(&self, f: &mut impl FnMut(&SpectrumDesc, Role, &Span)) {
        for shape in &self.shapes {
            if let Some(b) = &shape.bsdf {
                b.visit(&mut |i| {
                    if let Item::Spectrum(d, role) = i {
                        f(d, role, &shape.span)
                    }
                });
            }
            if let Some(e) = &shape.emitter {
                e.visit(&mut |i| {
                    if let Item::Spectrum(d, role) = i {
                        f(d, role, e.span())
                    }
                });
            }
        }
        for e in &self.emitters {
            e.visit(&mut |i| {
                if let Item::Spectrum(d, role) = i {
                    f(d, role, e.span())
                }
            });
        }
    }

    /// [`Scene::for_each_spectrum`], mutably (the span is the holder's, as it was before
    /// the walk).
    pub fn for_each_spectrum_mut(&mut self, f: &mut impl FnMut(&mut SpectrumDesc, Role, &Span)) {
        for shape in &mut self.shapes {
            let span = shape.span.clone();
            if let Some(b) = &mut shape.bsdf {
                b.visit_mut(&mut |i| {
                    if let ItemMut::Spectrum(d, role) = i {
                        f(d, role, &span)
                    }
                });
            }
            if let Some(e) = &mut shape.emitter {
                let span = e.span().clone();
                e.visit_mut(&mut |i| {
                    if let ItemMut::Spectrum(d, role) = i {
                        f(d, role, &span)
                    }
                });
            }
        }
        for e in &mut self.emitters {
            let span = e.span().clone();
            e.visit_mut(&mut |i| {
                if let ItemMut::Spectrum(d, role) = i {
                    f(d, role, &span)
                }
            });
        }
    }
}
