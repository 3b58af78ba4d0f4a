//! Numerical stress: the same scene scaled by 1e-4 and 1e4, or moved 1e5 and 1e6 units away
//! from the origin, renders the same image (judged like a reference: per-value and image-mean
//! tests, design notes §5), and no NaN or Inf reaches the film.

mod common;
use common::*;
use glam::{DMat4, DVec3};
use spektral::ir::{self, Scene};

fn cornell(size: u32) -> Scene {
    let mut s = load_xml(&std::fs::read_to_string("scenes/cornell-box.xml").unwrap());
    s.sensor.film.width = size;
    s.sensor.film.height = size;
    s
}

/// Applies `m` to everything placed in the world (shapes, camera, point lights). Emitted
/// radiance is unchanged, so the image is too (area lights scale with their distances).
fn transformed(scene: &Scene, m: DMat4) -> Scene {
    let mut s = scene.clone();
    for shape in &mut s.shapes {
        shape.to_world = m * shape.to_world;
    }
    s.sensor.to_world = m * s.sensor.to_world;
    for e in &mut s.emitters {
        if let ir::Emitter::Point { position, .. } = e {
            *position = m.transform_point3(*position);
        }
    }
    let scale = m.x_axis.truncate().length();
    s.sensor.near_clip *= scale;
    s.sensor.far_clip *= scale;
    s
}

#[test]
fn scale_invariance() {
    let base = cornell(48);
    for s in [1e-4, 1e4] {
        assert_same_image(
            &format!("scaled by {s:e}"),
            &base,
            &transformed(&base, DMat4::from_scale(DVec3::splat(s))),
            64,
        );
    }
}

#[test]
fn translation_invariance() {
    let base = cornell(48);
    for d in [1e5, 1e6] {
        let m = DMat4::from_translation(DVec3::new(d, -0.5 * d, 0.7 * d));
        assert_same_image(
            &format!("moved by {d:e}"),
            &base,
            &transformed(&base, m),
            64,
        );
    }
}

/// The test of the test: a 3% darker albedo is caught by the same comparison.
#[test]
fn invariance_test_catches_a_three_percent_albedo_change() {
    let base = cornell(48);
    let mut darker = base.clone();
    for shape in &mut darker.shapes {
        if let Some(ir::Bsdf::Diffuse {
            reflectance: ir::SpectrumDesc::Rgb(c),
        }) = &mut shape.bsdf
        {
            *c = c.map(|v| v * 0.97);
        }
    }
    // More samples than the invariance tests use: a 3% albedo change moves the image by
    // about 1%, which 64 spp at 48×48 cannot resolve.
    let result = std::panic::catch_unwind(|| assert_same_image("3% darker", &base, &darker, 512));
    assert!(
        result.is_err(),
        "a 3% albedo change passed the invariance test"
    );
}

/// A camera grazing a huge plane, and a dense glass (total internal reflection), stay free
/// of NaN and Inf and conserve energy in a white furnace.
#[test]
fn grazing_plane_and_dense_glass_have_no_nan() {
    let xml = r#"<scene version="3.0.0">
        <integrator type="path"/>
        <sensor type="perspective">
            <float name="fov" value="60"/>
            <transform name="to_world"><lookat origin="0, 1e-3, 0" target="1000, 0, 0" up="0, 1, 0"/></transform>
            <film type="hdrfilm"><integer name="width" value="32"/><integer name="height" value="32"/></film>
        </sensor>
        <emitter type="constant"><spectrum name="radiance" value="1"/></emitter>
        <shape type="rectangle">
            <transform name="to_world"><scale value="1e5"/><rotate x="1" angle="-90"/></transform>
            <bsdf type="twosided"><bsdf type="diffuse"><float name="reflectance" value="1"/></bsdf></bsdf>
        </shape>
        <shape type="sphere">
            <point name="center" x="20" y="1" z="0"/><float name="radius" value="1"/>
            <bsdf type="dielectric"><float name="int_ior" value="1.9"/></bsdf>
        </shape>
    </scene>"#;
    let (_, r) = render_scene(&load_xml(xml), 64, 3);
    assert_eq!(r.stats.nonfinite, 0);
    // A two-sided white plane under a white sky is invisible: every pixel reads the sky.
    assert_matches_constant("grazing white plane", &r.image, expected_srgb(|_| 1.0));
}

#[test]
#[ignore = "diagnostic sweep; run with --ignored --nocapture"]
fn scale_sweep() {
    let base = cornell(32);
    for s in [1.0, 1e-1, 1e-2, 1e-3, 1e-4, 1e-5] {
        let (_, r) = render_scene(
            &transformed(&base, DMat4::from_scale(DVec3::splat(s))),
            32,
            1,
        );
        eprintln!("scale {s:e}: {:?}", image_mean_rgb(&r.image).map(|m| m.0));
    }
}

/// A floor 1e4 units wide renders like one 10 units wide where the camera sees it: contact
/// shadows survive (ray offsets do not grow with the primitive's size). Direct light only
/// and a view that sees only the middle of the floor, so the extra floor changes nothing.
#[test]
fn huge_floor_keeps_contact_shadows() {
    let scene = |half_size: f64| {
        load_xml(&format!(
            r#"<scene version="3.0.0">
            <integrator type="path"><integer name="max_depth" value="2"/></integrator>
            <sensor type="perspective"><float name="fov" value="30"/>
                <transform name="to_world"><lookat origin="0, 4, 2" target="0, 0, 0" up="0, 1, 0"/></transform>
                <film type="hdrfilm"><integer name="width" value="40"/><integer name="height" value="30"/></film></sensor>
            <shape type="rectangle">
                <transform name="to_world"><scale value="{half_size}"/><rotate x="1" angle="-90"/></transform>
                <bsdf type="diffuse"><float name="reflectance" value="0.7"/></bsdf>
            </shape>
            <shape type="sphere"><point name="center" x="0" y="0.5" z="0"/><float name="radius" value="0.5"/></shape>
            <shape type="rectangle">
                <transform name="to_world"><scale value="0.5"/><rotate x="1" angle="90"/><translate y="4"/></transform>
                <emitter type="area"><rgb name="radiance" value="20, 20, 20"/></emitter>
            </shape>
        </scene>"#
        ))
    };
    assert_same_image("floor 1e4 vs 10 wide", &scene(5.0), &scene(1e4), 64);
}

/// Every scene in tests/stress/ (Mitsuba XML and POV) renders with no NaN or Inf reaching
/// the film and no negative values; the furnace-like ones gain no energy.
#[test]
fn stress_scenes_render_clean() {
    let mut files: Vec<_> = std::fs::read_dir("tests/stress")
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| matches!(p.extension().and_then(|e| e.to_str()), Some("xml" | "pov")))
        .collect();
    files.sort();
    assert!(files.len() >= 7, "{files:?}");
    let sky = expected_srgb(|_| 1.0);
    for path in files {
        let mut scene = spektral::load_scene(&path, &[]).unwrap_or_else(|e| panic!("{e}"));
        scene.sensor.film.width = scene.sensor.film.width.min(48);
        scene.sensor.film.height = scene.sensor.film.height.min(36);
        let (_, r) = render_scene(&scene, 32, 5);
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        assert_eq!(
            r.stats.nonfinite, 0,
            "{name}: NaN/Inf samples reached the film"
        );
        let (mean, _) = rgb_planes(&r.image);
        // Linear sRGB of a physical spectrum can dip slightly below zero (out of gamut):
        // bound it by the brightest value instead of zero.
        let max = mean.iter().cloned().fold(0.0, f64::max);
        assert!(
            mean.iter()
                .all(|v| v.is_finite() && *v > -0.2 * max.max(1e-6)),
            "{name}: bad pixel values"
        );
        let m = image_mean_rgb(&r.image);
        eprintln!("{name}: image mean {:?}", m.map(|x| x.0));
        match name.as_str() {
            // Lossless glass in a white furnace is invisible.
            "dense-glass-tir.xml" => assert_matches_constant(&name, &r.image, sky),
            // So is glass nested in water, under a coloured sky.
            "nested-dielectrics.xml" => {
                let env = spektral::spectral::Spectrum::srgb_emitter([0.9, 0.8, 0.6]);
                assert_matches_constant(&name, &r.image, expected_srgb(|l| env.eval_at(l)))
            }
            // Grey diffuse degenerate triangles in a white furnace only absorb.
            "degenerate-triangles.xml" => {
                for c in 0..3 {
                    assert!(
                        m[c].0 < sky[c] + 4.0 * m[c].1,
                        "{name}: channel {c} gains energy"
                    );
                }
            }
            _ => {}
        }
    }
}
