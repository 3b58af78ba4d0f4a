//! `principled` and `principledthin` against Mitsuba 3.9.1: eval and pdf at fixed direction
//! pairs (reference/principled_points.json, made by reference/principled_points.py), the
//! consistency of sampling with eval/pdf, and white-furnace albedos.

mod common;

use glam::{Vec2, Vec3};
use spektral::render::bsdf::{Bsdf, ShadingPoint};
use spektral::spectral::{N_WAVELENGTHS, Wavelengths};
use std::path::Path;

fn points() -> serde_json::Value {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("reference/principled_points.json");
    serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap()
}

fn param_xml(name: &str, v: &serde_json::Value) -> String {
    format!("<float name=\"{name}\" value=\"{}\"/>", v.as_f64().unwrap())
}

/// The runtime BSDF of `<bsdf type=plugin>` with `base` as base_color and `params` as floats.
fn bind(plugin: &str, base: &str, params: &[(String, String)]) -> Bsdf {
    let mut inner = base.to_string();
    for (_, x) in params {
        inner.push_str(x);
    }
    let xml = format!(
        r#"<scene version="3.0.0">
  <integrator type="path"/>
  <sensor type="perspective"><film type="hdrfilm"><integer name="width" value="4"/><integer name="height" value="4"/></film></sensor>
  <shape type="sphere"><bsdf type="{plugin}">{inner}</bsdf></shape>
  <emitter type="constant"/>
</scene>"#
    );
    let scene = common::load_xml(&xml);
    let world = spektral::render::bind(&scene).unwrap_or_else(|e| panic!("{e}"));
    world.shape_bsdf[0].clone()
}

fn v3(v: &serde_json::Value) -> Vec3 {
    let a: Vec<f32> = v
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap() as f32)
        .collect();
    Vec3::new(a[0], a[1], a[2])
}

/// Four fixed wavelengths (Mitsuba's test points hold four), repeated over a path's lanes.
fn repeated(four: [f32; 4]) -> Wavelengths {
    Wavelengths {
        lambda: std::array::from_fn(|k| four[k % 4]),
        pdf: [1.0; N_WAVELENGTHS],
    }
}

const SP: ShadingPoint = ShadingPoint {
    uv: Vec2::new(0.3, 0.6),
    dp_du: Vec3::X,
    dp_dv: Vec3::Y,
    ng: Vec3::Z,
    face: 0,
    bary: Vec2::ZERO,
    p: Vec3::ZERO,
    frame: spektral::geometry::Frame {
        s: Vec3::X,
        t: Vec3::Y,
        n: Vec3::Z,
    },
};

#[test]
fn eval_and_pdf_match_mitsuba() {
    let data = points();
    let base: String = data["base_color"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| format!("{}:{}", p[0].as_f64().unwrap(), p[1].as_f64().unwrap()))
        .collect::<Vec<_>>()
        .join(", ");
    let base = format!("<spectrum name=\"base_color\" value=\"{base}\"/>");
    let lambda: Vec<f32> = data["wavelengths"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap() as f32)
        .collect();
    let wl = repeated([lambda[0], lambda[1], lambda[2], lambda[3]]);
    let (mut n, mut worst) = (0, 0.0f64);
    for case in data["cases"].as_array().unwrap() {
        let plugin = case["plugin"].as_str().unwrap();
        let params: Vec<(String, String)> = case["params"]
            .as_object()
            .unwrap()
            .iter()
            .map(|(k, v)| (k.clone(), param_xml(k, v)))
            .collect();
        let b = bind(plugin, &base, &params);
        for p in case["points"].as_array().unwrap() {
            let (wi, wo) = (v3(&p["wi"]), v3(&p["wo"]));
            let f = b.eval(&SP, wi, wo, &wl);
            let pdf = b.pdf(&SP, wi, wo, &wl);
            let want_pdf = p["pdf"].as_f64().unwrap();
            let close = |got: f64, want: f64| (got - want).abs() <= 1e-4 * want.abs().max(1.0);
            assert!(
                close(pdf as f64, want_pdf),
                "{plugin} {:?} wi {wi} wo {wo}: pdf {pdf}, Mitsuba {want_pdf}",
                case["params"]
            );
            for k in 0..4 {
                let want = p["eval"][k].as_f64().unwrap();
                assert!(
                    close(f.0[k] as f64, want),
                    "{plugin} {:?} wi {wi} wo {wo}: eval[{k}] {}, Mitsuba {want}",
                    case["params"],
                    f.0[k]
                );
                worst = worst.max((f.0[k] as f64 - want).abs() / want.abs().max(1e-3));
            }
            n += 1;
        }
    }
    assert_eq!(n, 520);
    eprintln!("{n} points, worst relative eval difference {worst:.2e}");
}

/// ∫ eval dω over the sphere for incident `wi` (stratified uniform directions), in white
/// light, as (estimate, standard error), at four fixed wavelengths.
fn albedo(b: &Bsdf, wi: Vec3, n: u32) -> (f64, f64) {
    let wl = repeated([450.0, 520.0, 580.0, 640.0]);
    let m = (n as f64).sqrt() as u32;
    let (mut s, mut s2) = (0.0f64, 0.0f64);
    let mut rng = 0x9e3779b97f4a7c15u64;
    let mut next = || {
        rng ^= rng << 13;
        rng ^= rng >> 7;
        rng ^= rng << 17;
        (rng >> 40) as f32 / (1u64 << 24) as f32
    };
    for i in 0..m {
        for j in 0..m {
            let u = Vec2::new(
                (i as f32 + next()) / m as f32,
                (j as f32 + next()) / m as f32,
            );
            let z = 1.0 - 2.0 * u.x;
            let r = (1.0 - z * z).max(0.0).sqrt();
            let phi = 2.0 * std::f32::consts::PI * u.y;
            let wo = Vec3::new(r * phi.cos(), r * phi.sin(), z);
            let f = b.eval(&SP, wi, wo, &wl);
            let v = f.average() as f64 * 4.0 * std::f64::consts::PI;
            s += v;
            s2 += v * v;
        }
    }
    let k = (m * m) as f64;
    let mean = s / k;
    (mean, ((s2 / k - mean * mean) / k).sqrt())
}

fn white(plugin: &str, params: &[(&str, f64)]) -> Bsdf {
    let p: Vec<(String, String)> = params
        .iter()
        .map(|(k, v)| {
            (
                k.to_string(),
                format!("<float name=\"{k}\" value=\"{v}\"/>"),
            )
        })
        .collect();
    bind(plugin, "<float name=\"base_color\" value=\"1\"/>", &p)
}

/// Burley's diffuse with retro-reflection at normal incidence, white: 2∫₀¹ [1 − ½(1−μ)⁵ +
/// r(1+μ)(1−μ)⁵] μ dμ = 1 − 1/42 + 5r/84 (cos θd² = (1 + μ)/2 there). It exceeds 1 for
/// r > 0.4: the model's retro-reflection gains energy, in Mitsuba as in the paper.
fn diffuse_normal_albedo(r: f64) -> f64 {
    1.0 - 1.0 / 42.0 + 5.0 * r / 84.0
}

const ANGLES: [f32; 7] = [1.0, 0.7, 0.4, 0.15, 0.05, -0.5, -0.9];

fn wi_at(ct: f32) -> Vec3 {
    Vec3::new((1.0 - ct * ct).sqrt(), 0.0, ct)
}

#[test]
fn furnace_albedos() {
    let n = 250_000;
    // Closed forms: the diffuse base alone (principled with specular 0 has η = 1 and so no
    // specular lobe; principledthin with no spec_trans and no diff_trans).
    for r in [0.0, 0.5, 1.0] {
        for (plugin, extra) in [
            ("principled", vec![("specular", 0.0)]),
            ("principledthin", vec![]),
        ] {
            let mut ps = extra.clone();
            ps.push(("roughness", r));
            let (a, se) = albedo(&white(plugin, &ps), Vec3::Z, n);
            let want = diffuse_normal_albedo(r);
            assert!(
                (a - want).abs() < 4.0 * se + 1e-3,
                "{plugin} roughness {r}: albedo {a} ± {se}, closed form {want}"
            );
        }
    }
    // Lambertian transmission of a thin sheet (diff_trans 2, white): exactly 1 everywhere.
    let b = white("principledthin", &[("diff_trans", 2.0)]);
    for ct in ANGLES {
        let (a, se) = albedo(&b, wi_at(ct), n);
        assert!(
            (a - 1.0).abs() < 4.0 * se + 1e-3,
            "diff_trans 2 at cos {ct}: {a} ± {se}"
        );
    }
    // The lobes that conserve energy by construction gain none.
    let lossless: Vec<(&str, Vec<(&str, f64)>)> = vec![
        ("principled", vec![("metallic", 1.0), ("roughness", 0.3)]),
        (
            "principled",
            vec![("metallic", 1.0), ("roughness", 0.8), ("anisotropic", 0.7)],
        ),
        ("principled", vec![("spec_trans", 1.0), ("roughness", 0.3)]),
        (
            "principled",
            vec![("spec_trans", 1.0), ("roughness", 0.1), ("eta", 1.33)],
        ),
        (
            "principledthin",
            vec![("spec_trans", 1.0), ("roughness", 0.3)],
        ),
        (
            "principledthin",
            vec![("spec_trans", 0.5), ("diff_trans", 1.0)],
        ),
        (
            "principledthin",
            vec![("spec_trans", 0.8), ("diff_trans", 2.0), ("eta", 1.6)],
        ),
    ];
    for (plugin, ps) in &lossless {
        let b = white(plugin, ps);
        for ct in ANGLES {
            let (a, se) = albedo(&b, wi_at(ct), n);
            // Transmission out of the denser side carries η² more radiance (radiance, not
            // energy: the solid angle shrinks by as much).
            let eta = ps
                .iter()
                .find(|(k, _)| *k == "eta")
                .map_or(1.5, |(_, v)| *v);
            let bound = if *plugin == "principled" && ct < 0.0 && ps[0].0 == "spec_trans" {
                eta * eta
            } else {
                1.0
            };
            assert!(
                a <= bound + 4.0 * se,
                "{plugin} {ps:?} at cos {ct}: albedo {a} ± {se} exceeds {bound}"
            );
            eprintln!("{plugin} {ps:?} cos {ct}: {a:.4} ± {se:.4}");
        }
    }
}

/// Samples follow the pdf that `pdf` reports and weigh eval/pdf: the mean sample weight is the
/// albedo that quadrature of `eval` gives (with Mitsuba's default sampling rates the lobe
/// choice is a proper mixture, so both estimate the same integral).
#[test]
fn sampling_agrees_with_eval_and_pdf() {
    let sets: Vec<(&str, Vec<(&str, f64)>)> = vec![
        ("principled", vec![]),
        (
            "principled",
            vec![
                ("metallic", 0.3),
                ("roughness", 0.25),
                ("anisotropic", 0.6),
                ("clearcoat", 0.8),
                ("clearcoat_gloss", 0.5),
                ("sheen", 0.5),
                ("spec_trans", 0.5),
                ("spec_tint", 0.3),
                ("flatness", 0.4),
            ],
        ),
        ("principled", vec![("spec_trans", 1.0), ("roughness", 0.4)]),
        (
            "principledthin",
            vec![
                ("spec_trans", 0.5),
                ("diff_trans", 1.4),
                ("sheen", 0.8),
                ("anisotropic", 0.5),
            ],
        ),
        (
            "principledthin",
            vec![("spec_trans", 0.9), ("roughness", 0.3), ("eta", 1.33)],
        ),
    ];
    let wl0 = repeated([450.0, 520.0, 580.0, 640.0]);
    let mut rng = 0x2545f4914f6cdd1du64;
    let mut next = move || {
        rng ^= rng << 13;
        rng ^= rng >> 7;
        rng ^= rng << 17;
        (rng >> 40) as f32 / (1u64 << 24) as f32
    };
    for (plugin, ps) in &sets {
        let b = white(plugin, ps);
        for ct in [0.9f32, 0.5, 0.2, -0.6] {
            let wi = wi_at(ct);
            let n = 200_000;
            let (mut s, mut s2) = (0.0f64, 0.0f64);
            for _ in 0..n {
                let mut wl = wl0;
                let (u1, u2) = (next(), Vec2::new(next(), next()));
                let Some(smp) = b.sample(&SP, wi, u1, u2, &mut wl) else {
                    continue;
                };
                let pdf = b.pdf(&SP, wi, smp.wo, &wl);
                assert!(
                    (pdf - smp.pdf).abs() <= 1e-4 * pdf.max(1.0),
                    "{plugin} {ps:?}: sample pdf {} vs pdf() {pdf}",
                    smp.pdf
                );
                let f = b.eval(&SP, wi, smp.wo, &wl);
                for k in 0..N_WAVELENGTHS {
                    let w = f.0[k] / pdf;
                    assert!((w - smp.weight.0[k]).abs() <= 1e-4 * w.max(1.0));
                }
                let v = smp.weight.average() as f64;
                s += v;
                s2 += v * v;
            }
            let mean = s / n as f64;
            let se = ((s2 / n as f64 - mean * mean) / n as f64).sqrt();
            let (a, ase) = albedo(&b, wi, 490_000);
            let sd = (se * se + ase * ase).sqrt();
            let z = if sd > 0.0 { (mean - a) / sd } else { 0.0 };
            eprintln!(
                "{plugin} {ps:?} cos {ct}: sampled {mean:.4} ± {se:.4}, quadrature {a:.4} ± {ase:.4}"
            );
            assert!(
                z.abs() < 5.0 && (sd > 0.0 || (mean - a).abs() < 1e-9),
                "{plugin} {ps:?} cos {ct}: sampled {mean} ± {se}, quadrature {a} ± {ase} ({z:+.1} SE)"
            );
        }
    }
}

/// Rendered white furnaces: a sphere of Lambertian thin transmission (diff_trans 2, white)
/// is invisible; metal and glass never read brighter than the environment.
#[test]
fn rendered_white_furnace() {
    use common::*;
    let env = expected_srgb(|_| 1.0);
    let furnace = |bsdf: &str| render_furnace(bsdf, None, 5);
    let r = furnace(
        r#"<bsdf type="principledthin"><float name="base_color" value="1"/><float name="diff_trans" value="2"/></bsdf>"#,
    );
    assert_eq!(r.stats.nonfinite, 0);
    assert_matches_constant("principledthin diff_trans 2", &r.image, env);
    for (name, bsdf) in [
        (
            "principled metal",
            r#"<bsdf type="principled"><float name="base_color" value="1"/><float name="metallic" value="1"/><float name="roughness" value="0.3"/></bsdf>"#,
        ),
        (
            "principled glass",
            r#"<bsdf type="principled"><float name="base_color" value="1"/><float name="spec_trans" value="1"/><float name="roughness" value="0.3"/></bsdf>"#,
        ),
        (
            "principledthin glass",
            r#"<bsdf type="principledthin"><float name="base_color" value="1"/><float name="spec_trans" value="1"/><float name="roughness" value="0.3"/></bsdf>"#,
        ),
    ] {
        let r = furnace(bsdf);
        assert_eq!(r.stats.nonfinite, 0, "{name}");
        let m = image_mean_rgb(&r.image);
        eprintln!("{name}: image mean {:?} (environment {env:?})", m);
        for c in 0..3 {
            assert!(
                m[c].0 < env[c] + 4.0 * m[c].1,
                "{name}: channel {c} gains energy: {} > {}",
                m[c].0,
                env[c]
            );
        }
    }
}

/// What spektral does not take is an error at the property, as for the other plugins.
#[test]
fn unsupported_parameters_are_located_errors() {
    let load = |bsdf: &str| {
        let xml = format!(
            "<scene version=\"3.0.0\">\n<shape type=\"sphere\">\n{bsdf}\n</shape>\n</scene>"
        );
        spektral::format::mitsuba::load_str(&xml, Path::new("p.xml"), &[])
            .err()
            .map(|e| e.to_string())
            .unwrap_or_default()
    };
    for (bsdf, want) in [
        (
            r#"<bsdf type="principled"><float name="eta" value="1.5"/><float name="specular" value="0.5"/></bsdf>"#,
            "either eta or specular",
        ),
        (
            r#"<bsdf type="principled"><rgb name="metallic" value="0.5, 0.5, 0.5"/></bsdf>"#,
            "wrong type",
        ),
        (
            r#"<bsdf type="principled"><float name="subsurface" value="0.5"/></bsdf>"#,
            "unused property \"subsurface\"",
        ),
        (
            r#"<bsdf type="principled"><float name="specular" value="13"/></bsdf>"#,
            "below 12.5",
        ),
        (
            r#"<bsdf type="principled"><texture name="eta" type="checkerboard"/></bsdf>"#,
            "wrong type",
        ),
        (
            r#"<bsdf type="principledthin"><float name="clearcoat" value="0.5"/></bsdf>"#,
            "unused property \"clearcoat\"",
        ),
        (
            r#"<bsdf type="principledthin"><float name="eta" value="-1"/></bsdf>"#,
            "must be > 0",
        ),
    ] {
        let err = load(bsdf);
        assert!(err.contains(want), "{bsdf}: {err}");
        assert!(err.contains("p.xml:3:"), "{bsdf}: not located: {err}");
    }
}
