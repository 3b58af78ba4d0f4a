//! BSDFs: each `ir::Bsdf` becomes a `render::bsdf::Bsdf`, its spectra and textures bound
//! by role; the microfacet distributions, the principled models, and the axis a polarizer
//! turns about (its rectangle's).

use super::Cx;
use super::spectra::{bind_conductor_ior, bind_eta, bind_spectrum};
use super::textures::{bind_float_tex, bind_rgb_tex, bind_tex};
use crate::diag::{Diagnostic, Result, Span};
use crate::ir;
use crate::ir::resolve::Role;
use crate::render::bsdf::{self, Bsdf};
use crate::render::texture::Tex;

pub(super) fn bind_bsdf(b: &ir::Bsdf, span: &Span, cx: &mut Cx) -> Result<Bsdf> {
    Ok(match b {
        ir::Bsdf::Fluorescent(f) => Bsdf::Fluorescent(match &**f {
            ir::Fluorescence::File { path, .. } => bind_reradiation(path, span, cx)?,
            ir::Fluorescence::Parametric {
                params,
                reflectance,
            } => {
                let r = bind_spectrum(reflectance, Role::Reflectance, span, cx)?;
                std::sync::Arc::new(params.matrix(|l| r.eval_at(l)))
            }
        }),
        ir::Bsdf::Diffuse { reflectance } => Bsdf::Diffuse {
            reflectance: bind_tex(reflectance, Role::Reflectance, span, cx)?,
        },
        ir::Bsdf::Dielectric {
            int_ior,
            ext_ior,
            specular_reflectance,
            specular_transmittance,
        } => {
            let (eta, dispersion) = bind_eta(int_ior, ext_ior, span, cx)?;
            let (reflectance, transmittance) =
                bind_specular_pair(specular_reflectance, specular_transmittance, span, cx)?;
            Bsdf::Dielectric {
                eta,
                dispersion,
                reflectance,
                transmittance,
            }
        }
        ir::Bsdf::Conductor {
            ior,
            specular_reflectance,
        } => {
            let (eta, k) = bind_conductor_ior(ior, span, cx)?;
            Bsdf::Conductor {
                eta,
                k,
                reflectance: bind_tex(specular_reflectance, Role::Reflectance, span, cx)?,
            }
        }
        ir::Bsdf::TwoSided { front, back } => Bsdf::TwoSided {
            front: Box::new(bind_bsdf(front, span, cx)?),
            back: Box::new(bind_bsdf(back, span, cx)?),
        },
        ir::Bsdf::Mask { opacity, nested } => Bsdf::Mask {
            opacity: bind_float_tex(opacity, "the mask's opacity", span, cx)?,
            nested: Box::new(bind_bsdf(nested, span, cx)?),
        },
        ir::Bsdf::BumpMap {
            height,
            scale,
            perturb,
            nested,
        } => Bsdf::BumpMap {
            opts: perturb_options(perturb),
            height: bind_float_tex(
                &ir::SpectrumDesc::Texture(height.clone()),
                "the bump map's height",
                span,
                cx,
            )?,
            scale: *scale as f32,
            nested: Box::new(bind_bsdf(nested, span, cx)?),
        },
        ir::Bsdf::NormalMap {
            normalmap,
            perturb,
            nested,
        } => Bsdf::NormalMap {
            opts: perturb_options(perturb),
            normalmap: bind_rgb_tex(normalmap, cx)?,
            nested: Box::new(bind_bsdf(nested, span, cx)?),
        },
        ir::Bsdf::PatternNormal {
            normal,
            to_pattern,
            nested,
            ..
        } => {
            // The normal's pattern space from the camera-centred world, in one map.
            let mut n = (**normal).clone();
            n.to_pattern = n.to_pattern * *to_pattern * cx.recentre.inverse();
            Bsdf::PatternNormal {
                normal: std::sync::Arc::new(n),
                nested: Box::new(bind_bsdf(nested, span, cx)?),
            }
        }
        ir::Bsdf::Polarizer {
            theta,
            transmittance,
            polarizing,
        } => Bsdf::Polarizer(bsdf::polarizer::Polarizer {
            theta: theta.to_radians() as f32,
            transmittance: bind_tex(transmittance, Role::Reflectance, span, cx)?,
            polarizing: *polarizing,
        }),
        ir::Bsdf::Retarder {
            theta,
            delta,
            transmittance,
        } => Bsdf::Retarder(bsdf::polarizer::Retarder {
            theta: theta.to_radians() as f32,
            delta: delta.to_radians() as f32,
            transmittance: bind_tex(transmittance, Role::Reflectance, span, cx)?,
        }),
        ir::Bsdf::Circular {
            transmittance,
            left_handed,
        } => Bsdf::Circular(bsdf::polarizer::Circular {
            transmittance: bind_tex(transmittance, Role::Reflectance, span, cx)?,
            left_handed: *left_handed,
        }),
        ir::Bsdf::Principled(p) => Bsdf::Principled(Box::new(bind_principled(p, span, cx)?)),
        ir::Bsdf::PrincipledThin(p) => {
            Bsdf::PrincipledThin(Box::new(bind_principled_thin(p, span, cx)?))
        }
        ir::Bsdf::Null => Bsdf::Null,
        ir::Bsdf::Hair(h) => Bsdf::Hair(Box::new(bind_hair(h, span, cx)?)),
        other => bind_rough_bsdf(other, span, cx)?,
    })
}

/// A BFC file's re-radiation matrix, parsed once per file (the reader has checked it, so
/// an error here means the file changed since the scene loaded).
fn bind_reradiation(
    path: &std::path::Path,
    span: &Span,
    cx: &mut Cx,
) -> Result<std::sync::Arc<crate::spectral::bfc::Reradiation>> {
    if let Some((_, m)) = cx.reradiation.iter().find(|(p, _)| p == path) {
        return Ok(m.clone());
    }
    let matrix = crate::files::read_string(path)
        .and_then(|text| crate::spectral::bfc::parse_bfc(&text).map_err(|e| e.to_string()))
        .map_err(|e| Diagnostic::at(span, format!("BFC-450 matrix {}: {e}", path.display())))?;
    let matrix = std::sync::Arc::new(matrix);
    cx.reradiation.push((path.to_path_buf(), matrix.clone()));
    Ok(matrix)
}

/// The microfacet distribution's type, roughness textures and sampling switch.
fn bind_microfacet(
    m: &ir::MicrofacetDesc,
    span: &Span,
    cx: &mut Cx,
) -> Result<bsdf::microfacet::TexturedMicrofacet> {
    let kind = microfacet_type(m.distribution);
    // Roughness is one number per point (Mitsuba's `eval_1`).
    let (u, v) = match &m.alpha {
        ir::Roughness::Isotropic(a) => (bind_float_tex(a, "the roughness alpha", span, cx)?, None),
        ir::Roughness::Anisotropic { u, v } => (
            bind_float_tex(u, "the roughness alpha_u", span, cx)?,
            Some(bind_float_tex(v, "the roughness alpha_v", span, cx)?),
        ),
    };
    Ok(bsdf::microfacet::TexturedMicrofacet {
        kind,
        alpha_u: u,
        alpha_v: v,
        sample_visible: m.sample_visible,
    })
}

fn microfacet_type(k: ir::MicrofacetKind) -> bsdf::microfacet::MicrofacetType {
    match k {
        ir::MicrofacetKind::Beckmann => bsdf::microfacet::MicrofacetType::Beckmann,
        ir::MicrofacetKind::Ggx => bsdf::microfacet::MicrofacetType::Ggx,
    }
}

fn bind_rough_bsdf(b: &ir::Bsdf, span: &Span, cx: &mut Cx) -> Result<Bsdf> {
    use bsdf::{blend, plastic, pplastic, roughconductor, roughdielectric, thindielectric};
    Ok(match b {
        ir::Bsdf::RoughConductor {
            microfacet,
            ior,
            specular_reflectance,
        } => {
            let microfacet = bind_microfacet(microfacet, span, cx)?;
            let (eta, k) = bind_conductor_ior(ior, span, cx)?;
            Bsdf::RoughConductor(Box::new(roughconductor::RoughConductor {
                microfacet,
                eta,
                k,
                reflectance: bind_tex(specular_reflectance, Role::Reflectance, span, cx)?,
            }))
        }
        ir::Bsdf::RoughDielectric {
            microfacet,
            int_ior,
            ext_ior,
            specular_reflectance,
            specular_transmittance,
        } => {
            let microfacet = bind_microfacet(microfacet, span, cx)?;
            let (eta, dispersion) = bind_eta(int_ior, ext_ior, span, cx)?;
            let (reflectance, transmittance) =
                bind_specular_pair(specular_reflectance, specular_transmittance, span, cx)?;
            Bsdf::RoughDielectric(Box::new(roughdielectric::RoughDielectric {
                microfacet,
                eta,
                dispersion,
                reflectance,
                transmittance,
            }))
        }
        ir::Bsdf::ThinDielectric {
            int_ior,
            ext_ior,
            specular_reflectance,
            specular_transmittance,
        } => {
            let (eta, dispersion) = bind_eta(int_ior, ext_ior, span, cx)?;
            let (reflectance, transmittance) =
                bind_specular_pair(specular_reflectance, specular_transmittance, span, cx)?;
            Bsdf::ThinDielectric(Box::new(thindielectric::ThinDielectric {
                eta,
                dispersion,
                reflectance,
                transmittance,
            }))
        }
        ir::Bsdf::Plastic {
            int_ior,
            ext_ior,
            diffuse_reflectance,
            specular_reflectance,
            nonlinear,
        } => {
            let (eta, diffuse, specular, d_mean, s_mean) = bind_plastic_lobes(
                *int_ior,
                *ext_ior,
                diffuse_reflectance,
                specular_reflectance,
                span,
                cx,
            )?;
            Bsdf::Plastic(Box::new(plastic::Plastic::new(
                eta, diffuse, specular, *nonlinear, d_mean, s_mean,
            )))
        }
        ir::Bsdf::RoughPlastic {
            distribution,
            alpha,
            sample_visible,
            int_ior,
            ext_ior,
            diffuse_reflectance,
            specular_reflectance,
            nonlinear,
        } => {
            let (eta, diffuse, specular, d_mean, s_mean) = bind_plastic_lobes(
                *int_ior,
                *ext_ior,
                diffuse_reflectance,
                specular_reflectance,
                span,
                cx,
            )?;
            let kind = microfacet_type(*distribution);
            let alpha = *alpha as f32;
            let tables = coating_tables(kind, alpha, eta, cx);
            let distr = bsdf::microfacet::Microfacet::new(kind, alpha, alpha, *sample_visible);
            Bsdf::RoughPlastic(Box::new(plastic::RoughPlastic::with_tables(
                distr, eta, diffuse, specular, *nonlinear, d_mean, s_mean, tables,
            )))
        }
        ir::Bsdf::PolarizedPlastic {
            microfacet,
            int_ior,
            ext_ior,
            diffuse_reflectance,
            specular_reflectance,
        } => {
            let (eta, diffuse, specular, d_mean, s_mean) = bind_plastic_lobes(
                *int_ior,
                *ext_ior,
                diffuse_reflectance,
                specular_reflectance,
                span,
                cx,
            )?;
            Bsdf::PolarizedPlastic(Box::new(pplastic::PolarizedPlastic {
                microfacet: bind_microfacet(microfacet, span, cx)?,
                eta,
                diffuse,
                specular,
                specular_sampling_weight: s_mean / (d_mean + s_mean),
            }))
        }
        ir::Bsdf::Blend {
            weight,
            first,
            second,
        } => Bsdf::Blend(Box::new(blend::Blend {
            weight: bind_float_tex(weight, "the weight of blendbsdf", span, cx)?,
            first: bind_bsdf(first, span, cx)?,
            second: bind_bsdf(second, span, cx)?,
        })),
        ir::Bsdf::Diffuse { .. }
        | ir::Bsdf::Dielectric { .. }
        | ir::Bsdf::Conductor { .. }
        | ir::Bsdf::TwoSided { .. }
        | ir::Bsdf::Mask { .. }
        | ir::Bsdf::BumpMap { .. }
        | ir::Bsdf::NormalMap { .. }
        | ir::Bsdf::PatternNormal { .. }
        | ir::Bsdf::Polarizer { .. }
        | ir::Bsdf::Retarder { .. }
        | ir::Bsdf::Circular { .. }
        | ir::Bsdf::Fluorescent(_)
        | ir::Bsdf::Principled(_)
        | ir::Bsdf::PrincipledThin(_)
        | ir::Bsdf::Hair(_)
        | ir::Bsdf::Null => unreachable!("bound by bind_bsdf"),
    })
}

/// A rough coating's tables, computed once per (distribution, roughness, index): shapes
/// and instances that share a roughplastic share them.
fn coating_tables(
    kind: bsdf::microfacet::MicrofacetType,
    alpha: f32,
    eta: f32,
    cx: &mut Cx,
) -> std::sync::Arc<bsdf::plastic::CoatingTables> {
    let key = (kind, alpha.to_bits(), eta.to_bits());
    if let Some((_, t)) = cx.coatings.iter().find(|(k, _)| *k == key) {
        return t.clone();
    }
    let t = std::sync::Arc::new(bsdf::plastic::CoatingTables::cached(kind, alpha, eta));
    cx.coatings.push((key, t.clone()));
    t
}

/// A dielectric's specular reflectance and transmittance, both bound as reflectances
/// (reflectance first, so an error in both reports the reflectance).
fn bind_specular_pair(
    reflectance: &ir::SpectrumDesc,
    transmittance: &ir::SpectrumDesc,
    span: &Span,
    cx: &mut Cx,
) -> Result<(Tex, Tex)> {
    let reflectance = bind_tex(reflectance, Role::Reflectance, span, cx)?;
    let transmittance = bind_tex(transmittance, Role::Reflectance, span, cx)?;
    Ok((reflectance, transmittance))
}

/// What plastic and roughplastic share: the relative index, the diffuse and specular
/// textures, and their means (which weight the lobes when sampling).
fn bind_plastic_lobes(
    int_ior: f64,
    ext_ior: f64,
    diffuse_reflectance: &ir::SpectrumDesc,
    specular_reflectance: &ir::SpectrumDesc,
    span: &Span,
    cx: &mut Cx,
) -> Result<(f32, Tex, Tex, f32, f32)> {
    let eta = (int_ior / ext_ior) as f32;
    let diffuse = bind_tex(diffuse_reflectance, Role::Reflectance, span, cx)?;
    let specular = bind_tex(specular_reflectance, Role::Reflectance, span, cx)?;
    let (d_mean, s_mean) = (diffuse.mean(), specular.mean());
    Ok((eta, diffuse, specular, d_mean, s_mean))
}

/// A Disney-model parameter: `None` when Mitsuba switches its lobe off (absent or 0).
fn bind_lobe(d: &ir::SpectrumDesc, what: &str, span: &Span, cx: &mut Cx) -> Result<Option<Tex>> {
    if d.lobe_on() {
        Ok(Some(bind_float_tex(d, what, span, cx)?))
    } else {
        Ok(None)
    }
}

fn bind_principled(
    p: &ir::Principled,
    span: &Span,
    cx: &mut Cx,
) -> Result<bsdf::principled::Principled> {
    let spec_trans = bind_lobe(&p.spec_trans, "principled's spec_trans", span, cx)?;
    // Mitsuba nudges the index off 1 when there is transmission (η = 1 cannot refract).
    let eta = match p.ior {
        ir::PrincipledIor::Eta(e) => {
            if spec_trans.is_some() && e == 1.0 {
                1.001
            } else {
                e
            }
        }
        ir::PrincipledIor::Specular(s) => {
            let s = if spec_trans.is_some() && s == 0.0 {
                1e-3
            } else {
                s
            };
            bsdf::principled::eta_from_specular(s)
        }
    } as f32;
    Ok(bsdf::principled::Principled {
        base_color: bind_tex(&p.base_color, Role::Reflectance, span, cx)?,
        roughness: bind_float_tex(&p.roughness, "principled's roughness", span, cx)?,
        anisotropic: bind_lobe(&p.anisotropic, "principled's anisotropic", span, cx)?,
        metallic: bind_lobe(&p.metallic, "principled's metallic", span, cx)?,
        spec_trans,
        spec_tint: bind_lobe(&p.spec_tint, "principled's spec_tint", span, cx)?,
        sheen: bind_lobe(&p.sheen, "principled's sheen", span, cx)?,
        sheen_tint: bind_lobe(&p.sheen_tint, "principled's sheen_tint", span, cx)?,
        flatness: bind_lobe(&p.flatness, "principled's flatness", span, cx)?,
        clearcoat: bind_lobe(&p.clearcoat, "principled's clearcoat", span, cx)?,
        clearcoat_gloss: bind_float_tex(
            &p.clearcoat_gloss,
            "principled's clearcoat_gloss",
            span,
            cx,
        )?,
        eta,
        spec_srate: p.main_specular_sampling_rate as f32,
        clearcoat_srate: p.clearcoat_sampling_rate as f32,
        diff_refl_srate: p.diffuse_reflectance_sampling_rate as f32,
    })
}

fn bind_principled_thin(
    p: &ir::PrincipledThin,
    span: &Span,
    cx: &mut Cx,
) -> Result<bsdf::principledthin::PrincipledThin> {
    Ok(bsdf::principledthin::PrincipledThin {
        base_color: bind_tex(&p.base_color, Role::Reflectance, span, cx)?,
        roughness: bind_float_tex(&p.roughness, "principledthin's roughness", span, cx)?,
        anisotropic: bind_lobe(&p.anisotropic, "principledthin's anisotropic", span, cx)?,
        spec_trans: bind_lobe(&p.spec_trans, "principledthin's spec_trans", span, cx)?,
        spec_tint: bind_lobe(&p.spec_tint, "principledthin's spec_tint", span, cx)?,
        sheen: bind_lobe(&p.sheen, "principledthin's sheen", span, cx)?,
        sheen_tint: bind_lobe(&p.sheen_tint, "principledthin's sheen_tint", span, cx)?,
        flatness: bind_lobe(&p.flatness, "principledthin's flatness", span, cx)?,
        diff_trans: bind_lobe(&p.diff_trans, "principledthin's diff_trans", span, cx)?,
        eta: bind_float_tex(&p.eta, "principledthin's eta", span, cx)?,
        spec_refl_srate: p.specular_reflectance_sampling_rate as f32,
        spec_trans_srate: p.specular_transmittance_sampling_rate as f32,
        diff_refl_srate: p.diffuse_reflectance_sampling_rate as f32,
        diff_trans_srate: p.diffuse_transmittance_sampling_rate as f32,
    })
}

fn perturb_options(p: &ir::Perturb) -> bsdf::perturb::Options {
    bsdf::perturb::Options {
        flip_invalid_normals: p.flip_invalid_normals,
        use_shadowing_function: p.use_shadowing_function,
    }
}

/// Mitsuba's `hair`: the pigments' absorption spectra are their RGB coefficients upsampled
/// as reflectances (so clamped to [0, 1], as Mitsuba's spectral variants upsample them).
fn bind_hair(h: &ir::Hair, span: &Span, cx: &mut Cx) -> Result<bsdf::hair::Hair> {
    use bsdf::hair::{Absorption, Hair};
    let absorption = match &h.absorption {
        ir::HairAbsorption::Pigments {
            eumelanin,
            pheomelanin,
        } => {
            let pigment = |rgb: [f64; 3], cx: &mut Cx| {
                bind_spectrum(&ir::SpectrumDesc::Rgb(rgb), Role::Reflectance, span, cx)
            };
            Absorption::Pigments {
                eumelanin: *eumelanin as f32,
                pheomelanin: *pheomelanin as f32,
                eumelanin_sigma_a: pigment([0.419, 0.697, 1.0], cx)?,
                pheomelanin_sigma_a: pigment([0.187, 0.4, 1.0], cx)?,
            }
        }
        ir::HairAbsorption::SigmaA { sigma_a, scale } => Absorption::SigmaA {
            sigma_a: bind_tex(sigma_a, Role::Reflectance, span, cx)?,
            scale: *scale as f32,
        },
    };
    Ok(Hair::new(
        absorption,
        (h.int_ior / h.ext_ior) as f32,
        h.longitudinal_roughness as f32,
        h.azimuthal_roughness as f32,
        h.scale_tilt as f32,
    ))
}
