//! Tests of the rough and layered BSDFs: sample/eval/pdf consistency, energy, dispersion,
//! and numbers measured with Mitsuba 3.9.1 (scalar_spectral, Python API).

use super::microfacet::{MicrofacetType, TexturedMicrofacet};
use super::plastic::RoughPlastic;
use super::pplastic::PolarizedPlastic;
use super::roughconductor::RoughConductor;
use super::roughdielectric::RoughDielectric;
use super::thindielectric::ThinDielectric;
use super::{Bsdf, BsdfModel, ShadingPoint};
use crate::render::texture::Tex;
use crate::sample::SampleStream;
use crate::spectral::{Spectrum, Wavelengths};
use glam::{Vec2, Vec3};

const SP: ShadingPoint = ShadingPoint::FLAT;

fn wl() -> Wavelengths {
    Wavelengths::sample_visible(0.37)
}

fn rough_conductor(kind: MicrofacetType, au: f32, av: f32, visible: bool) -> Bsdf {
    Bsdf::RoughConductor(Box::new(RoughConductor {
        microfacet: TexturedMicrofacet {
            kind,
            alpha_u: Tex::constant(au),
            alpha_v: Some(Tex::constant(av)),
            sample_visible: visible,
        },
        eta: Tex::constant(0.0),
        k: Tex::constant(1.0),
        reflectance: Tex::constant(1.0),
    }))
}

fn rough_dielectric(
    kind: MicrofacetType,
    a: f32,
    visible: bool,
    dispersion: Option<Spectrum>,
) -> Bsdf {
    Bsdf::RoughDielectric(Box::new(RoughDielectric {
        microfacet: TexturedMicrofacet {
            kind,
            alpha_u: Tex::constant(a),
            alpha_v: None,
            sample_visible: visible,
        },
        eta: 1.5,
        dispersion,
        reflectance: Tex::constant(1.0),
        transmittance: Tex::constant(1.0),
    }))
}

fn rough_plastic(kind: MicrofacetType, a: f32, int_ior: f32, rho: f32, nonlinear: bool) -> Bsdf {
    Bsdf::RoughPlastic(Box::new(RoughPlastic::new(
        kind,
        a,
        true,
        int_ior / 1.000277,
        Tex::constant(rho),
        Tex::constant(1.0),
        nonlinear,
        rho,
        1.0,
    )))
}

fn pplastic(kind: MicrofacetType, au: f32, av: f32, eta: f32, rho: f32) -> Bsdf {
    Bsdf::PolarizedPlastic(Box::new(PolarizedPlastic {
        microfacet: TexturedMicrofacet {
            kind,
            alpha_u: Tex::constant(au),
            alpha_v: Some(Tex::constant(av)),
            sample_visible: true,
        },
        eta,
        diffuse: Tex::constant(rho),
        specular: Tex::constant(1.0),
        specular_sampling_weight: 1.0 / (1.0 + rho),
    }))
}

/// For non-delta samples, weight = eval / pdf and the sample's pdf = pdf().
fn check_consistency(b: &Bsdf, wi: Vec3) {
    let mut rng = SampleStream::new(3, 4, 5);
    let mut checked = 0;
    for _ in 0..2000 {
        let mut w = wl();
        let Some(s) = b.sample(&SP, wi, rng.next_1d(), rng.next_2d(), &mut w) else {
            continue;
        };
        assert!(s.weight.is_finite() && s.pdf.is_finite(), "{b:?}: {s:?}");
        if s.delta {
            continue;
        }
        let f = b.eval(&SP, wi, s.wo, &w);
        let p = b.pdf(&SP, wi, s.wo, &w);
        assert!(
            (p - s.pdf).abs() <= 2e-3 * p.max(1e-3),
            "{b:?} wi={wi} wo={}: pdf {p} vs {}",
            s.wo,
            s.pdf
        );
        for i in 0..4 {
            let e = f.0[i] / p;
            assert!(
                (e - s.weight.0[i]).abs() <= 3e-3 * e.abs().max(1e-2),
                "{wi}: eval/pdf {e} vs weight {}",
                s.weight.0[i]
            );
        }
        checked += 1;
    }
    assert!(checked > 100, "only {checked} samples");
}

#[test]
fn sample_weights_are_eval_over_pdf() {
    let wis = [
        Vec3::new(0.0, 0.0, 1.0),
        Vec3::new(0.6, 0.0, 0.8),
        Vec3::new(-0.5, 0.7, 0.3).normalize(),
    ];
    for kind in [MicrofacetType::Beckmann, MicrofacetType::Ggx] {
        for visible in [true, false] {
            for wi in wis {
                check_consistency(&rough_conductor(kind, 0.3, 0.3, visible), wi);
                check_consistency(&rough_conductor(kind, 0.05, 0.5, visible), wi);
                check_consistency(&rough_dielectric(kind, 0.3, visible, None), wi);
                // From inside the dielectric.
                check_consistency(&rough_dielectric(kind, 0.3, visible, None), -wi);
            }
        }
        for wi in wis {
            check_consistency(&rough_plastic(kind, 0.2, 1.49, 0.6, false), wi);
            check_consistency(&pplastic(kind, 0.2, 0.2, 1.5, 0.5), wi);
            check_consistency(&pplastic(kind, 0.05, 0.4, 1.49, 0.3), wi);
        }
    }
}

/// Single-scattering microfacets lose energy, never gain it: the albedo of a perfect-mirror
/// rough conductor and of a non-absorbing rough dielectric is ≤ 1 (and close to 1 when smooth).
#[test]
fn albedo_never_exceeds_one() {
    let mut rng = SampleStream::new(9, 9, 9);
    let n = 20000;
    for kind in [MicrofacetType::Beckmann, MicrofacetType::Ggx] {
        for a in [1e-4f32, 0.01, 0.1, 0.5, 1.0] {
            for wi in [
                Vec3::new(0.0, 0.0, 1.0),
                Vec3::new(0.8, 0.0, 0.6),
                Vec3::new(0.99, 0.0, 0.141),
            ] {
                for b in [
                    rough_conductor(kind, a, a, true),
                    rough_dielectric(kind, a, true, None),
                ] {
                    for wi in [wi, -wi] {
                        let mut sum = 0.0f64;
                        for _ in 0..n {
                            let mut w = wl();
                            if let Some(s) = b.sample(&SP, wi, rng.next_1d(), rng.next_2d(), &mut w)
                            {
                                // Energy, not radiance: undo the (η_t/η_i)⁻² scaling of refraction.
                                sum += (s.weight.0[0] * s.eta * s.eta) as f64;
                            }
                        }
                        let albedo = sum / n as f64;
                        let conductor_below = matches!(b, Bsdf::RoughConductor(_)) && wi.z < 0.0;
                        assert!(
                            albedo <= 1.0 + 0.01,
                            "{kind:?} α={a} wi={wi}: albedo {albedo}"
                        );
                        if a <= 0.01 && !conductor_below && matches!(b, Bsdf::RoughConductor(_)) {
                            assert!(albedo > 0.98, "{kind:?} α={a} wi={wi}: albedo {albedo}");
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn thin_dielectric_conserves_energy_per_wavelength_and_keeps_all_four() {
    let curve = Spectrum::pointwise(vec![360.0, 830.0], vec![1.7, 1.4]).unwrap();
    let b = ThinDielectric {
        eta: 1.5,
        dispersion: Some(curve.clone()),
        reflectance: Tex::constant(1.0),
        transmittance: Tex::constant(1.0),
    };
    let bsdf = Bsdf::ThinDielectric(Box::new(b.clone()));
    let wi = Vec3::new(0.6, 0.0, 0.8);
    let w0 = wl();
    // R' + T' = 1 at each λ, R' = 2R/(1+R) from the λ's own η.
    let r = b.reflectance_per_lambda(wi.z, &w0);
    for i in 0..4 {
        let f = crate::optics::fresnel::fresnel_dielectric(0.8, curve.eval_at(w0.lambda[i]))
            .reflectance;
        assert!((r.0[i] - 2.0 * f / (1.0 + f)).abs() < 1e-6);
    }
    // Expected weight over the lobe choice is R' + T' = 1 for every λ; the direction does
    // not depend on λ, so no wavelength is terminated.
    let mut sum = [0.0f64; 4];
    let n = 4000;
    for k in 0..n {
        let mut w = w0;
        let s = bsdf
            .sample(&SP, wi, (k as f32 + 0.5) / n as f32, Vec2::ZERO, &mut w)
            .unwrap();
        assert!(
            !w.secondary_terminated(),
            "thindielectric must keep all its wavelengths"
        );
        assert!(s.delta);
        assert!(s.wo == Vec3::new(-0.6, 0.0, 0.8) || s.wo == -wi);
        for i in 0..4 {
            sum[i] += s.weight.0[i] as f64;
        }
    }
    for v in sum {
        assert!((v / n as f64 - 1.0).abs() < 1e-3, "{}", v / n as f64);
    }
    // Mitsuba's closed form at normal incidence for bk7 (1.5046 / 1.000277).
    let f = crate::optics::fresnel::fresnel_dielectric(1.0, 1.5046 / 1.000277).reflectance;
    let rt = super::thindielectric::thin_reflectance(1.0, 1.5046 / 1.000277);
    assert!((rt - (f + (1.0 - f).powi(2) * f / (1.0 - f * f))).abs() < 1e-6);
}

#[test]
fn dispersive_rough_dielectric_terminates_the_secondaries() {
    let curve = Spectrum::pointwise(vec![360.0, 830.0], vec![1.7, 1.4]).unwrap();
    let b = rough_dielectric(MicrofacetType::Ggx, 0.2, true, Some(curve));
    assert!(
        b.is_delta(),
        "a dispersive rough dielectric is not connected to emitters"
    );
    assert!(b.is_dispersive());
    let mut w = wl();
    let s = b
        .sample(
            &SP,
            Vec3::new(0.6, 0.0, 0.8),
            0.99,
            Vec2::new(0.3, 0.4),
            &mut w,
        )
        .unwrap();
    assert!(w.secondary_terminated());
    assert!(s.delta && s.wo.z < 0.0);
    // Non-dispersive: all stay.
    let b = rough_dielectric(MicrofacetType::Ggx, 0.2, true, None);
    let mut w = wl();
    b.sample(
        &SP,
        Vec3::new(0.6, 0.0, 0.8),
        0.99,
        Vec2::new(0.3, 0.4),
        &mut w,
    )
    .unwrap();
    assert!(!w.secondary_terminated());
}

/// roughplastic's diffuse part (tables of rough transmittance and internal reflectance)
/// against Mitsuba 3.9.1: `eval` of component 1 at wi = (0.6, 0, 0.8).
#[test]
fn rough_plastic_diffuse_matches_mitsuba() {
    let wi = Vec3::new(0.6, 0.0, 0.8);
    let wos = [
        Vec3::new(0.0, -0.6, 0.8),
        Vec3::new(0.1, 0.1, 0.989_949_5),
        Vec3::new(-0.95, 0.0, 0.312_249_9),
    ];
    let cases: [(Bsdf, [f32; 3]); 3] = [
        (
            rough_plastic(MicrofacetType::Beckmann, 0.1, 1.49, 0.5, false),
            [0.123_569_43, 0.153_588_86, 0.040_654_667],
        ),
        (
            rough_plastic(MicrofacetType::Ggx, 0.3, 1.49, 0.8, true),
            [0.120_706_04, 0.151_515_29, 0.041_278_37],
        ),
        (
            rough_plastic(MicrofacetType::Beckmann, 0.6, 1.9, 0.5, false),
            [0.065_080_79, 0.082_014_07, 0.023_650_477],
        ),
    ];
    for (b, expect) in cases {
        let Bsdf::RoughPlastic(p) = &b else {
            unreachable!()
        };
        for (wo, e) in wos.iter().zip(expect) {
            // The diffuse part alone: the total minus the specular microfacet term.
            let rho = p.diffuse.eval(Vec2::ZERO, &wl()).0[0];
            let ri = p.tables.internal_reflectance;
            let d = if p.nonlinear {
                rho / (1.0 - rho * ri)
            } else {
                rho / (1.0 - ri)
            };
            let v = d * std::f32::consts::FRAC_1_PI / (p.eta * p.eta)
                * wo.z
                * p.transmittance(wi.z)
                * p.transmittance(wo.z);
            assert!((v / e - 1.0).abs() < 2e-3, "{wo}: {v} vs Mitsuba {e}");
        }
    }
}

/// pplastic's eval (f·cos θo) and pdf against Mitsuba 3.9.1 (`scalar_spectral`,
/// `mi.load_dict({'type': 'pplastic', …}).eval/pdf`) at wi 30° from the normal.
#[test]
fn pplastic_matches_mitsuba() {
    let dir = |t: f32, p: f32| {
        let (t, p) = (t.to_radians(), p.to_radians());
        Vec3::new(t.sin() * p.cos(), t.sin() * p.sin(), t.cos())
    };
    let wi = dir(30.0, 0.0);
    let wos = [
        (30.0, 180.0),
        (60.0, 180.0),
        (10.0, 90.0),
        (75.0, 30.0),
        (45.0, 200.0),
    ];
    let cases: [(Bsdf, [(f32, f32); 5]); 2] = [
        (
            // ggx, alpha 0.2, int_ior 1.5 / ext_ior 1, diffuse 0.5
            pplastic(MicrofacetType::Ggx, 0.2, 0.2, 1.5, 0.5),
            [
                (0.221_378_83, 1.618_286_4),
                (0.085_907_39, 0.277_519_6),
                (0.155_804_62, 0.297_197_76),
                (0.029_824_51, 0.033_610_59),
                (0.133_098_66, 0.545_185_15),
            ],
        ),
        (
            // beckmann, alpha_u 0.1, alpha_v 0.3, defaults (polypropylene / air), diffuse 0.3
            pplastic(MicrofacetType::Beckmann, 0.1, 0.3, 1.49 / 1.000_277, 0.3),
            [
                (0.199_235_59, 2.419_721_8),
                (0.041_951_35, 0.038_790_24),
                (0.086_857_41, 0.074_032_57),
                (0.017_766_34, 0.019_011_84),
                (0.097_578_33, 0.702_061_7),
            ],
        ),
    ];
    for (b, expect) in &cases {
        let Bsdf::PolarizedPlastic(p) = b else {
            unreachable!()
        };
        let at = p.at(&SP, &wl());
        for (&(t, ph), &(e, pdf)) in wos.iter().zip(expect) {
            let wo = dir(t, ph);
            let (v, q) = at.eval_pdf(&SP, wi, wo, &wl());
            assert!(
                (v.0[0] / e - 1.0).abs() < 2e-3,
                "{t}° {ph}°: {} vs Mitsuba {e}",
                v.0[0]
            );
            assert!(
                (q / pdf - 1.0).abs() < 2e-3,
                "{t}° {ph}°: pdf {q} vs Mitsuba {pdf}"
            );
        }
    }
}

/// plastic's lobe choice uses the mean diffuse reflectance; for RGB (0.8, 0.2, 0.1) Mitsuba's
/// `srgb` texture reports mean() = 0.56147 (its specular_sampling_weight 0.640421 = 1/(1 + mean)).
/// spektral's 1 nm mean over 360–830 nm (`Tex::mean`, what plastic uses) is
/// 0.5550, 1.2 % lower: Mitsuba averages the curve differently. It only steers which lobe is
/// sampled, never the expected value; the test pins spektral's value and the known gap.
#[test]
fn mean_of_an_rgb_reflectance_is_within_1_2_percent_of_mitsubas() {
    let t = Tex::Uniform(Spectrum::srgb_reflectance([0.8, 0.2, 0.1]));
    let mean = t.mean();
    assert!((mean - 0.5550).abs() < 5e-4, "{mean}");
    assert!((mean / 0.561_471_9 - 1.0).abs() < 0.012, "{mean}");
}
