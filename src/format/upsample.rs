//! `spektral convert --upsample`: every RGB reflectance and emission of a scene rewritten
//! as a `<spectrum>` (5 nm samples over 360–830 nm), by Jakob–Hanika or Smits, with the
//! round-trip error of each colour (RGB → spectrum → RGB under D65, CIEDE2000).

use crate::ir::visit::Role;
use crate::ir::{Scene, SpectrumDesc};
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

/// Rewrites the scene in place and returns what was rewritten.
pub fn rgb_to_spectra(scene: &mut Scene, method: Upsampling) -> Vec<Rewritten> {
    let mut log = Vec::new();
    // η and k keep Mitsuba's RGB semantics (a clamped reflectance upsampling); scalar
    // parameters are floats; a texture stays a texture (the walk reaches a checkerboard's
    // colours in the texture's role).
    scene.for_each_spectrum_mut(&mut |d, role, _| match role {
        Role::Reflectance => reflectance(d, method, &mut log),
        Role::Emission => emission(d, method, &mut log),
        Role::ComplexIor | Role::Scalar => {}
    });
    log
}
