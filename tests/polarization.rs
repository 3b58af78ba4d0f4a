//! Polarized transport: closed forms (Malus's law, Brewster's angle) and the Mitsuba 3
//! `scalar_spectral_polarized` references with the `stokes` integrator, every Stokes channel.

mod common;
use common::*;
use spektral::ir::PixelFormat;
use spektral::reference;
use std::path::Path;

/// sRGB of a uniform unit spectrum seen directly (design notes §3).
const UNIT: [f64; 3] = [1.2061, 0.9492, 0.9102];

fn mean_rgb(img: &spektral::film::FilmImage) -> [f64; 3] {
    let (_, rows) = img.develop(PixelFormat::Rgb);
    let n = rows.len() as f64;
    std::array::from_fn(|c| rows.iter().map(|r| r[c] as f64).sum::<f64>() / n)
}

/// Two sheets seen head-on (fov 1°: every ray within 0.7° of the normal, where the tilted
/// polarizer's leak is below 1e-9).
fn sheets(front: &str, back: &str) -> String {
    sheets_seen_from(front, back, [0.0, 0.0, 4.0])
}

/// Two large sheets (U = world x, V = world y) in front of a uniform emitter, seen from
/// `eye` through a 1° field of view aimed at the origin.
fn sheets_seen_from(front: &str, back: &str, eye: [f64; 3]) -> String {
    format!(
        r#"<scene version="3.0.0">
  <integrator type="path"/>
  <sensor type="perspective"><float name="fov" value="1"/>
    <transform name="to_world"><lookat origin="{},{},{}" target="0,0,0" up="0,1,0"/></transform>
    <film type="hdrfilm"><integer name="width" value="8"/><integer name="height" value="8"/>
      <rfilter type="box"/></film></sensor>
  <shape type="rectangle"><transform name="to_world"><scale value="20"/><translate z="1"/></transform>{front}</shape>
  <shape type="rectangle"><transform name="to_world"><scale value="20"/></transform>{back}</shape>
  <shape type="rectangle"><transform name="to_world"><scale value="50"/><translate z="-1"/></transform>
    <emitter type="area"><spectrum name="radiance" value="1"/></emitter></shape>
</scene>"#,
        eye[0], eye[1], eye[2]
    )
}

fn polarizer(theta: f64) -> String {
    format!(r#"<bsdf type="polarizer"><float name="theta" value="{theta}"/></bsdf>"#)
}

/// Two ideal linear polarizers at θ pass cos²θ of what the first passes (half the light).
#[test]
fn malus_law() {
    // The same seed gives the same wavelengths and paths (all interactions are deltas):
    // the ratio to θ = 0 is exact, free of the spectral noise.
    let m0 = mean_rgb(
        &render_scene(&load_xml(&sheets(&polarizer(0.0), &polarizer(0.0))), 16, 1)
            .1
            .image,
    );
    for c in 0..3 {
        assert!(
            (m0[c] / (0.5 * UNIT[c]) - 1.0).abs() < 0.02,
            "aligned: {m0:?}"
        );
    }
    for theta in [30.0f64, 45.0, 60.0, 90.0] {
        let scene = load_xml(&sheets(&polarizer(theta), &polarizer(0.0)));
        let (world, r) = render_scene(&scene, 16, 1);
        assert!(world.polarized && !world.stokes);
        let m = mean_rgb(&r.image);
        let c2 = theta.to_radians().cos().powi(2);
        for c in 0..3 {
            eprintln!(
                "Malus θ={theta}: channel {c} ratio {:.6} vs cos²θ {c2:.6}",
                m[c] / m0[c]
            );
            assert!(
                (m[c] / m0[c] - c2).abs() < 1e-4,
                "θ = {theta}: {} vs {c2}",
                m[c] / m0[c]
            );
        }
    }
}

/// A sheet polarizer seen obliquely (Korger et al. 2013; Mitsuba 3.9.1's model): θ turns
/// the absorbing axis within the sheet, a = U sin θ + V cos θ, and light travelling along f
/// is analysed along f × a⊥, a⊥ = a − (a·f)f. Two sheets then pass cos²ψ of what the first
/// passes, cos ψ = (a₁·a₂ − (a₁·f)(a₂·f)) / √((1 − (a₁·f)²)(1 − (a₂·f)²)): crossed
/// sheets leak off the normal (the well-known off-axis leak of crossed polarizers), and
/// Malus's law holds only head-on.
#[test]
fn tilted_sheets_closed_form() {
    // The view 35° off the normal, 30° round from U (neither along U nor V).
    let (tilt, az) = (35f64.to_radians(), 30f64.to_radians());
    let f = [tilt.sin() * az.cos(), tilt.sin() * az.sin(), tilt.cos()];
    let eye = f.map(|c| 4.0 * c);
    let axis = |deg: f64| {
        let t = deg.to_radians();
        [t.sin(), t.cos(), 0.0]
    };
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let render = |t1: f64, t2: f64| {
        mean_rgb(
            &render_scene(
                &load_xml(&sheets_seen_from(&polarizer(t1), &polarizer(t2), eye)),
                16,
                1,
            )
            .1
            .image,
        )
    };
    for (t1, t2) in [
        (0.0, 90.0),
        (20.0, 110.0),
        (30.0, 0.0),
        (45.0, -45.0),
        (10.0, 70.0),
    ] {
        let (a1, a2) = (axis(t1), axis(t2));
        let (f1, f2) = (dot(a1, f), dot(a2, f));
        let cos_psi = (dot(a1, a2) - f1 * f2) / ((1.0 - f1 * f1) * (1.0 - f2 * f2)).sqrt();
        let want = cos_psi * cos_psi;
        // The same seed gives the same paths: the ratio to the aligned pair is exact.
        let (m, m0) = (render(t1, t2), render(t1, t1));
        for c in 0..3 {
            let got = m[c] / m0[c];
            eprintln!("tilted θ1={t1} θ2={t2}: channel {c} ratio {got:.6} vs {want:.6}");
            assert!(
                (got - want).abs() < 1e-4 + 1e-3 * want,
                "θ1 = {t1}, θ2 = {t2}: {got} vs closed form {want}"
            );
        }
    }
}

fn brewster_scene(theta: f64) -> String {
    let n: f64 = 1.5;
    let tb = n.atan(); // from the normal
    let (d, h) = (4.0 * tb.sin(), 4.0 * tb.cos());
    format!(
        r#"<scene version="3.0.0">
  <integrator type="path"/>
  <sensor type="perspective"><float name="fov" value="0.5"/>
    <transform name="to_world"><lookat origin="0,{h},{d}" target="0,0,0" up="0,1,0"/></transform>
    <film type="hdrfilm"><integer name="width" value="8"/><integer name="height" value="8"/>
      <rfilter type="box"/></film></sensor>
  <shape type="rectangle">
    <transform name="to_world"><scale value="0.3"/><rotate x="1" angle="{tilt}"/><translate y="{hy}" z="{hz}"/></transform>
    <bsdf type="polarizer"><float name="theta" value="{theta}"/></bsdf></shape>
  <shape type="rectangle"><transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/></transform>
    <bsdf type="dielectric"><float name="int_ior" value="1.5"/><float name="ext_ior" value="1"/></bsdf></shape>
  <shape type="rectangle"><transform name="to_world"><scale value="30"/><translate y="{wy}" z="-20"/></transform>
    <emitter type="area"><spectrum name="radiance" value="1"/></emitter></shape>
</scene>"#,
        tilt = -(90.0 - tb.to_degrees()),
        hy = 0.9 * h,
        hz = 0.9 * d,
        wy = 20.0 * tb.cos() / tb.sin(),
    )
}

/// At Brewster's angle arctan(n) the reflection off glass is purely s-polarized: a polarizer
/// passing p (vertical here) sees nothing, one passing s sees R_s/2 of the light, with
/// R_s = ((cos θi − n cos θt)/(cos θi + n cos θt))² = 0.147929 for n = 1.5.
#[test]
fn brewster_angle() {
    let r_s = 0.147929f64;
    // θ = 0: the transmission axis along the sheet's U = world x = horizontal = s.
    let s = render_scene(&load_xml(&brewster_scene(0.0)), 16, 1).1;
    let p = render_scene(&load_xml(&brewster_scene(90.0)), 16, 1).1;
    // The glass alone (no polarizer): (R_s + R_p)/2 = R_s/2 of the light, same paths.
    let g = render_scene(
        &load_xml(&brewster_scene(0.0).replace(
            "polarizer\"><float name=\"theta\" value=\"0\"/>",
            "polarizer\"><boolean name=\"polarizing\" value=\"false\"/>",
        )),
        16,
        1,
    )
    .1;
    let (ms, mp, mg) = (mean_rgb(&s.image), mean_rgb(&p.image), mean_rgb(&g.image));
    // The level itself against the closed form, within 4 standard errors (the only noise is
    // spectral: enough samples for a tight bound).
    let g_hi = render_scene(
        &load_xml(&brewster_scene(0.0).replace(
            "polarizer\"><float name=\"theta\" value=\"0\"/>",
            "polarizer\"><boolean name=\"polarizing\" value=\"false\"/>",
        )),
        512,
        2,
    )
    .1;
    let level = mean_test_against_constant(&g_hi.image, UNIT.map(|u| u * 0.25 * r_s));
    for t in &level {
        eprintln!(
            "Brewster level: {:.6} vs {:.6} ({:.1} SE)",
            t.mean_a, t.mean_b, t.sigmas
        );
        assert!(t.passed);
    }
    for c in 0..3 {
        let expect = UNIT[c] * 0.5 * r_s;
        eprintln!(
            "Brewster channel {c}: glass {:.6} (closed form R_s/2·L {expect:.6}), through s polarizer / glass {:.6} (1), p / glass {:.2e} (0)",
            2.0 * mg[c],
            ms[c] / (2.0 * mg[c]),
            mp[c] / (2.0 * mg[c])
        );
        assert!(
            (ms[c] / (2.0 * mg[c]) - 1.0).abs() < 1e-3,
            "s: {}",
            ms[c] / (2.0 * mg[c])
        );
        assert!(
            mp[c] / mg[c] < 1e-4,
            "p-polarized reflectance at Brewster: {}",
            mp[c]
        );
    }
}

/// Mitsuba's `stokes` images of the three polarized golden scenes, all 15 channels
/// (R, G, B, S0..S3 × RGB), pass the per-value and image-mean tests.
#[test]
fn stokes_references_match_mitsuba() {
    let m = reference::load_manifest(Path::new("reference")).unwrap();
    let mut failed = Vec::new();
    for name in ["polarized-brewster", "polarized-crossed", "polarized-metal"] {
        let s = m.scenes.iter().find(|s| s.name == name).expect(name);
        assert_eq!(s.channels.len(), 15, "{name}: {:?}", s.channels);
        let v = reference::judge(&m, s, reference::default_spp(s), 17, 1.0).unwrap();
        eprintln!("{}", v.summary());
        if !v.passed() {
            for line in v.worst(8) {
                eprintln!("  {line}");
            }
            failed.push(name);
        }
    }
    assert!(failed.is_empty(), "{failed:?}");
}
