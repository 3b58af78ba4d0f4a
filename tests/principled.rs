//! `principled` and `principledthin` against Mitsuba 3.9.1: eval and pdf at fixed direction
//! pairs (reference/principled_points.json, made by reference/principled_points.py), the
//! consistency of sampling with eval/pdf, and white-furnace albedos.

mod common;

use glam::{Vec2, Vec3};
use spektral::render::bsdf::{Bsdf, ShadingPoint};
use spektral::spectral::Wavelengths;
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

const SP: ShadingPoint = ShadingPoint {
    uv: Vec2::new(0.3, 0.6),
    dp_du: Vec3::X,
    dp_dv: Vec3::Y,
    ng: Vec3::Z,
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
    let wl = Wavelengths {
        lambda: [lambda[0], lambda[1], lambda[2], lambda[3]],
        pdf: [1.0; 4],
    };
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
            let pdf = b.pdf(&SP, wi, wo);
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
