//! `spektral convert --upsample`: every RGB reflectance and emission of a scene rewritten
//! as a `<spectrum>` (5 nm samples over 360–830 nm), by Jakob–Hanika or Smits, with the
//! round-trip error of each colour (RGB → spectrum → RGB under D65, CIEDE2000).

use crate::ir::{Bsdf, Emitter, Scene, SpectrumDesc};
use crate::spectral::Spectrum;
use crate::spectral::colorimetry::{self, Upsampling};

/// One rewritten colour and how well its spectrum reproduces it.
#[derive(Clone, Debug)]
pub struct Rewritten {
    pub rgb: [f64; 3],
    pub emission: bool,
    /// CIEDE2000 between the colour and its spectrum seen under D65 (reflectances only).
    pub round_trip_de2000: Option<f64>,
}

fn sampled(curve: impl Fn(f32) -> f32) -> SpectrumDesc {
    let wavelengths: Vec<f64> = (0..=94).map(|i| 360.0 + 5.0 * i as f64).collect();
    let values = wavelengths
        .iter()
        .map(|&l| curve(l as f32) as f64)
        .collect();
    SpectrumDesc::Pointwise {
        wavelengths,
        values,
    }
}

fn reflectance(desc: &mut SpectrumDesc, method: Upsampling, log: &mut Vec<Rewritten>) {
    if let SpectrumDesc::Texture(t) = desc {
        if let crate::ir::Texture::Checkerboard { color0, color1, .. } = &mut **t {
            reflectance(color0, method, log);
            reflectance(color1, method, log);
        }
        return;
    }
    if let SpectrumDesc::Rgb(rgb) = *desc {
        let curve = colorimetry::upsample(rgb, method);
        *desc = sampled(|l| curve.eval_at(l));
        let back = colorimetry::round_trip_srgb(rgb, method);
        let de = colorimetry::ciede2000(
            colorimetry::linear_srgb_to_lab(rgb),
            colorimetry::linear_srgb_to_lab(back),
        );
        log.push(Rewritten {
            rgb,
            emission: false,
            round_trip_de2000: Some(de),
        });
    }
}

fn emission(desc: &mut SpectrumDesc, method: Upsampling, log: &mut Vec<Rewritten>) {
    let d65 = Spectrum::d65(1.0);
    match *desc {
        SpectrumDesc::Rgb(rgb) => {
            *desc = match method {
                Upsampling::JakobHanika => {
                    let curve = Spectrum::srgb_emitter(rgb);
                    sampled(|l| curve.eval_at(l))
                }
                // Smits is linear in the colour, so any brightness works; relative to D65
                // like every RGB emitter.
                Upsampling::Smits => {
                    let curve = colorimetry::upsample(rgb, Upsampling::Smits);
                    sampled(|l| curve.eval_at(l) * d65.eval_at(l))
                }
            };
            log.push(Rewritten {
                rgb,
                emission: true,
                round_trip_de2000: None,
            });
        }
        // A float emitter means grey D65: write that spectrum out too.
        SpectrumDesc::Uniform(v) => *desc = sampled(|l| d65.eval_at(l) * v as f32),
        _ => {}
    }
}

fn bsdf(b: &mut Bsdf, method: Upsampling, log: &mut Vec<Rewritten>) {
    match b {
        Bsdf::Diffuse { reflectance: r } => reflectance(r, method, log),
        Bsdf::Fluorescent(f) => {
            if let crate::ir::Fluorescence::Parametric { reflectance: r, .. } = &mut **f {
                reflectance(r, method, log);
            }
        }
        Bsdf::Dielectric {
            specular_reflectance,
            specular_transmittance,
            ..
        } => {
            reflectance(specular_reflectance, method, log);
            reflectance(specular_transmittance, method, log);
        }
        // η and k keep Mitsuba's RGB semantics (a clamped reflectance upsampling).
        Bsdf::Conductor {
            specular_reflectance,
            ..
        } => reflectance(specular_reflectance, method, log),
        Bsdf::TwoSided { front, back } => {
            bsdf(front, method, log);
            bsdf(back, method, log);
        }
        // Textures stay textures; opacity is a float.
        Bsdf::Mask { nested, .. }
        | Bsdf::BumpMap { nested, .. }
        | Bsdf::NormalMap { nested, .. } => bsdf(nested, method, log),
        Bsdf::RoughConductor {
            specular_reflectance,
            ..
        } => reflectance(specular_reflectance, method, log),
        Bsdf::RoughDielectric {
            specular_reflectance,
            specular_transmittance,
            ..
        }
        | Bsdf::ThinDielectric {
            specular_reflectance,
            specular_transmittance,
            ..
        } => {
            reflectance(specular_reflectance, method, log);
            reflectance(specular_transmittance, method, log);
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
            reflectance(diffuse_reflectance, method, log);
            reflectance(specular_reflectance, method, log);
        }
        Bsdf::Blend { first, second, .. } => {
            bsdf(first, method, log);
            bsdf(second, method, log);
        }
        Bsdf::Polarizer { transmittance, .. } | Bsdf::Retarder { transmittance, .. } => {
            reflectance(transmittance, method, log)
        }
        // The other parameters are floats.
        Bsdf::Principled(p) => reflectance(&mut p.base_color, method, log),
        Bsdf::PrincipledThin(p) => reflectance(&mut p.base_color, method, log),
    }
}

fn emitter(e: &mut Emitter, method: Upsampling, log: &mut Vec<Rewritten>) {
    match e {
        Emitter::Area { radiance, .. } | Emitter::Constant { radiance, .. } => {
            emission(radiance, method, log)
        }
        Emitter::Point { intensity, .. } | Emitter::Spot { intensity, .. } => {
            emission(intensity, method, log)
        }
        Emitter::Directional { irradiance, .. } => emission(irradiance, method, log),
        // The map's texels stay RGB: Mitsuba upsamples them itself.
        Emitter::Envmap { .. } => {}
        // A reflectance-like colour (times D65·scale in the emitter).
        Emitter::Projector { irradiance, .. } => reflectance(irradiance, method, log),
    }
}

/// Rewrites the scene in place and returns what was rewritten.
pub fn rgb_to_spectra(scene: &mut Scene, method: Upsampling) -> Vec<Rewritten> {
    let mut log = Vec::new();
    for shape in &mut scene.shapes {
        if let Some(b) = &mut shape.bsdf {
            bsdf(b, method, &mut log);
        }
        if let Some(e) = &mut shape.emitter {
            emitter(e, method, &mut log);
        }
    }
    for e in &mut scene.emitters {
        emitter(e, method, &mut log);
    }
    log
}
