//! Closed-form and equivalence tests of the emitters beyond area/point/constant: envmap
//! (a uniform map is a constant emitter: the white furnace), spot (a cone of 180° is a point
//! light) and directional (a lit plane reads ρ·E·cos θ/π), with the tests of design.md §5.

mod common;
use common::*;
use spektral::spectral::Spectrum;
use std::path::PathBuf;

fn sensor(w: u32, spp: u32, origin: &str, target: &str) -> String {
    format!(
        r#"<sensor type="perspective">
            <float name="fov" value="60"/>
            <transform name="to_world"><lookat origin="{origin}" target="{target}" up="0, 1, 0"/></transform>
            <sampler type="independent"><integer name="sample_count" value="{spp}"/></sampler>
            <film type="hdrfilm"><integer name="width" value="{w}"/><integer name="height" value="{w}"/></film>
        </sensor>"#
    )
}

fn uniform_exr(rgb: [f32; 3]) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("spektral-emitters-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(format!("uniform-{}-{}-{}.exr", rgb[0], rgb[1], rgb[2]));
    let (w, h) = (8u32, 5u32);
    let rows = vec![rgb.to_vec(); (w * h) as usize];
    spektral::film::io::write_exr(&path, w, h, &["R", "G", "B"], &rows, false).unwrap();
    path
}

/// A uniform envmap of RGB c behaves exactly like `constant` with RGB c: a white diffuse
/// sphere in it (the furnace) and the background both read c's emitter spectrum.
#[test]
fn uniform_envmap_is_a_white_furnace() {
    let c = [0.6f32, 0.4, 0.3];
    let exr = uniform_exr(c);
    let xml = format!(
        r#"<scene version="3.0.0">
            <integrator type="path"><integer name="rr_depth" value="64"/></integrator>
            {}
            <shape type="sphere"><float name="radius" value="1"/>
                <bsdf type="diffuse"><float name="reflectance" value="1"/></bsdf></shape>
            <emitter type="envmap"><string name="filename" value="{}"/>
                <float name="scale" value="2"/>
                <transform name="to_world"><rotate y="1" angle="33"/></transform></emitter>
        </scene>"#,
        sensor(24, 64, "0, 0, -3", "0, 0, 0"),
        exr.display()
    );
    let scene = load_xml(&xml);
    let (_, r) = render_scene(&scene, 64, 3);
    let s = Spectrum::srgb_emitter(c.map(|v| 2.0 * v as f64));
    let expected = expected_srgb(|l| s.eval_at(l));
    assert_matches_constant("uniform envmap furnace", &r.image, expected);

    // And the same image as a constant emitter of the same colour.
    let constant = xml.replace(
        &xml[xml.find("<emitter").unwrap()..xml.find("</scene>").unwrap()],
        &format!(
            r#"<emitter type="constant"><rgb name="radiance" value="{}, {}, {}"/></emitter>"#,
            2.0 * c[0],
            2.0 * c[1],
            2.0 * c[2]
        ),
    );
    assert_same_image("envmap vs constant", &scene, &load_xml(&constant), 64);
}

/// A spot whose cutoff and beam are both 180° lights every direction fully: the point light.
#[test]
fn spot_of_180_degrees_is_a_point_light() {
    let scene = |light: &str| {
        load_xml(&format!(
            r#"<scene version="3.0.0">
                <integrator type="path"><integer name="max_depth" value="3"/></integrator>
                {}
                <shape type="rectangle"><transform name="to_world"><scale value="3"/>
                    <rotate x="1" angle="-90"/><translate y="-1"/></transform></shape>
                <shape type="sphere"><float name="radius" value="0.4"/></shape>
                {light}
            </scene>"#,
            sensor(24, 64, "0, 1, 4", "0, -0.5, 0")
        ))
    };
    let point = scene(
        r#"<emitter type="point"><point name="position" x="0.5" y="1.5" z="0.5"/><rgb name="intensity" value="5, 3, 2"/></emitter>"#,
    );
    let spot = scene(
        r#"<emitter type="spot"><transform name="to_world"><lookat origin="0.5, 1.5, 0.5" target="2, 1, 0"/></transform>
            <rgb name="intensity" value="5, 3, 2"/><float name="cutoff_angle" value="180"/><float name="beam_width" value="180"/></emitter>"#,
    );
    assert_same_image("spot 180° vs point", &point, &spot, 64);
}

/// A diffuse plane of albedo ρ under a directional light of irradiance E at angle θ reads
/// ρ·E·cos θ/π everywhere (direct light only).
#[test]
fn directional_light_on_a_plane() {
    let (rho, e, theta) = (0.7f32, 2.5f32, 50f32.to_radians());
    let (dy, dz) = (-theta.cos(), -theta.sin());
    let xml = format!(
        r#"<scene version="3.0.0">
            <integrator type="path"><integer name="max_depth" value="2"/></integrator>
            {}
            <shape type="rectangle"><transform name="to_world"><scale value="100"/>
                <rotate x="1" angle="-90"/></transform>
                <bsdf type="diffuse"><float name="reflectance" value="{rho}"/></bsdf></shape>
            <emitter type="directional"><vector name="direction" x="0" y="{dy}" z="{dz}"/>
                <spectrum name="irradiance" value="{e}"/></emitter>
        </scene>"#,
        sensor(16, 32, "0, 2, 0", "0, 0, 0.001")
    );
    let (_, r) = render_scene(&load_xml(&xml), 32, 5);
    let v = rho * e * theta.cos() / std::f32::consts::PI;
    let expected = expected_srgb(|l| if (360.0..=830.0).contains(&l) { v } else { 0.0 });
    assert_matches_constant("directional on a plane", &r.image, expected);
}

/// A projector facing a diffuse plane (albedo ρ) at distance z reads ρ·E·D65·scale / z²
/// across its image, whatever the angle off the axis (Mitsuba's normalisation).
#[test]
fn projector_on_a_facing_plane_is_uniform() {
    let (rho, e, scale) = (0.5f32, 0.8f32, 1.5f32);
    let xml = format!(
        r#"<scene version="3.0.0">
            <integrator type="path"><integer name="max_depth" value="2"/></integrator>
            {}
            <shape type="rectangle"><transform name="to_world"><scale value="10"/></transform>
                <bsdf type="diffuse"><float name="reflectance" value="{rho}"/></bsdf></shape>
            <emitter type="projector">
                <transform name="to_world"><lookat origin="0.1, 0, 2" target="0.1, 0, 0"/></transform>
                <float name="irradiance" value="{e}"/><float name="scale" value="{scale}"/>
                <float name="fov" value="90"/></emitter>
        </scene>"#,
        // The camera sees |x|, |y| ≤ 0.8 of the plane, the projector lights |x − 0.1| ≤ 2.
        sensor(16, 32, "0, 0, 3", "0, 0, 0").replace("value=\"60\"", "value=\"30\"")
    );
    let (_, r) = render_scene(&load_xml(&xml), 32, 9);
    let d65 = Spectrum::d65(1.0);
    let z2 = 4.0; // the projector is 2 from the plane
    let expected = expected_srgb(|l| rho * e * scale * d65.eval_at(l) / z2);
    assert_matches_constant("projector on a facing plane", &r.image, expected);
}
