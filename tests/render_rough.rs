//! Rough and layered BSDFs in the white furnace (a constant environment of 1 and nothing
//! else): lossless ones must not gain energy (single-scattering microfacets lose some, which
//! is expected), a thin dielectric without absorption is invisible, and the roughness sweep
//! of tests/stress/rough-furnace.xml (α from 1e-4 to 1) brings no NaN/Inf and no gain.

mod common;
use common::*;

fn furnace(bsdf: &str) -> spektral::render::RenderResult {
    render_furnace(bsdf, Some(64), 3)
}

/// No channel's image mean above the environment (beyond 4 standard errors).
fn assert_no_gain(name: &str, r: &spektral::render::RenderResult, env: [f64; 3]) -> [f64; 3] {
    assert_eq!(r.stats.nonfinite, 0, "{name}: NaN/Inf reached the film");
    let m = image_mean_rgb(&r.image);
    eprintln!(
        "{name}: furnace reads {:?} (environment {env:?})",
        m.map(|x| x.0)
    );
    for c in 0..3 {
        assert!(
            m[c].0 < env[c] + 4.0 * m[c].1,
            "{name}: channel {c} gains energy: {} > {}",
            m[c].0,
            env[c]
        );
    }
    m.map(|x| x.0)
}

#[test]
fn rough_bsdfs_gain_no_energy_in_the_furnace() {
    let env = expected_srgb(|_| 1.0);
    for d in ["beckmann", "ggx"] {
        for a in ["0.0001", "0.05", "0.3", "1"] {
            let cases = [
                format!(
                    r#"<bsdf type="roughconductor"><string name="distribution" value="{d}"/><float name="alpha" value="{a}"/></bsdf>"#
                ),
                format!(
                    r#"<bsdf type="roughconductor"><string name="distribution" value="{d}"/><float name="alpha_u" value="{a}"/><float name="alpha_v" value="0.2"/><boolean name="sample_visible" value="false"/></bsdf>"#
                ),
                format!(
                    r#"<bsdf type="roughdielectric"><string name="distribution" value="{d}"/><float name="alpha" value="{a}"/></bsdf>"#
                ),
                format!(
                    r#"<bsdf type="roughdielectric"><string name="distribution" value="{d}"/><float name="alpha" value="{a}"/><float name="int_ior" value="1.9"/><boolean name="sample_visible" value="false"/></bsdf>"#
                ),
            ];
            for b in cases {
                let m = assert_no_gain(&b, &furnace(&b), env);
                // Nearly smooth: nearly lossless.
                if a == "0.0001" {
                    for c in 0..3 {
                        assert!(m[c] > 0.97 * env[c], "{b}: {m:?}");
                    }
                }
            }
        }
    }
}

#[test]
fn lossless_thin_dielectric_is_invisible_in_the_furnace() {
    let env = expected_srgb(|_| 1.0);
    for b in [
        r#"<bsdf type="thindielectric"/>"#,
        r#"<bsdf type="thindielectric"><float name="int_ior" value="2.4"/></bsdf>"#,
        r#"<bsdf type="thindielectric"><string name="int_ior" value="N-SF11"/></bsdf>"#,
    ] {
        let r = furnace(b);
        assert_eq!(r.stats.nonfinite, 0, "{b}");
        assert_matches_constant(b, &r.image, env);
    }
    // A dispersive rough dielectric, lossless too: no gain.
    let b = r#"<bsdf type="roughdielectric"><string name="int_ior" value="N-BK7"/><float name="alpha" value="0.2"/></bsdf>"#;
    assert_no_gain(b, &furnace(b), env);
}

#[test]
fn plastic_and_blend_gain_no_energy() {
    let env = expected_srgb(|_| 1.0);
    for b in [
        r#"<bsdf type="plastic"><float name="diffuse_reflectance" value="1"/></bsdf>"#,
        r#"<bsdf type="roughplastic"><float name="diffuse_reflectance" value="1"/><float name="alpha" value="0.5"/></bsdf>"#,
        r#"<bsdf type="roughplastic"><float name="diffuse_reflectance" value="0.9"/><boolean name="nonlinear" value="true"/></bsdf>"#,
        r#"<bsdf type="blendbsdf"><float name="weight" value="0.4"/><bsdf type="diffuse"><float name="reflectance" value="1"/></bsdf><bsdf type="roughconductor"/></bsdf>"#,
    ] {
        assert_no_gain(b, &furnace(b), env);
    }
}

#[test]
fn roughness_sweep_furnace_is_clean() {
    let scene = spektral::load_scene(std::path::Path::new("tests/stress/rough-furnace.xml"), &[])
        .unwrap_or_else(|e| panic!("{e}"));
    let (_, r) = render_scene(&scene, 32, 11);
    assert_no_gain("rough-furnace.xml", &r, expected_srgb(|_| 1.0));
    let scene = spektral::load_scene(
        std::path::Path::new("tests/stress/rough-alpha-sweep.xml"),
        &[],
    )
    .unwrap_or_else(|e| panic!("{e}"));
    let (_, r) = render_scene(&scene, 32, 12);
    assert_eq!(
        r.stats.nonfinite, 0,
        "rough-alpha-sweep.xml: NaN/Inf reached the film"
    );
}
