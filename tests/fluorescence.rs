//! Fluorescence (re-radiation): closed forms for the parametric model, a furnace, the
//! measured Ciba optical-brightener white (BFC fixture from ../shared, read here only),
//! the BFC reader on every fixture and the showcase scene.

mod common;
use common::*;
use spektral::film::stats;
use spektral::ir::PixelFormat;
use spektral::render::{self, BindOptions, RenderOptions};
use spektral::spectral::bfc::{self, Parametric, Reradiation};
use spektral::spectral::colorimetry::{ciede2000, white_xyz, xyz_to_lab};
use spektral::spectral::{cie, named};
use std::path::{Path, PathBuf};

fn fixtures() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/data/fluorescence")
}

/// A patch filling the view, facing the camera, under a uniform environment of
/// `radiance` (a Mitsuba spectrum value) and nothing else.
fn patch_scene(bsdf: &str, radiance: &str, spp: u32) -> String {
    format!(
        r#"<scene version="3.0.0">
            <integrator type="path"/>
            <sensor type="perspective">
                <float name="fov" value="40"/>
                <transform name="to_world"><lookat origin="0, 0, 3" target="0, 0, 0" up="0, 1, 0"/></transform>
                <sampler type="independent"><integer name="sample_count" value="{spp}"/></sampler>
                <film type="hdrfilm"><integer name="width" value="16"/><integer name="height" value="16"/></film>
            </sensor>
            <emitter type="constant"><spectrum name="radiance" value="{radiance}"/></emitter>
            <shape type="rectangle">
                <transform name="to_world"><scale value="100"/></transform>
                {bsdf}
            </shape>
        </scene>"#
    )
}

fn parametric_bsdf(p: &Parametric, reflectance: f64) -> String {
    format!(
        r#"<bsdf type="fluorescent">
            <float name="excitation" value="{}"/><float name="excitation_width" value="{}"/>
            <float name="emission" value="{}"/><float name="emission_width" value="{}"/>
            <float name="quantum_yield" value="{}"/><float name="reflectance" value="{reflectance}"/>
        </bsdf>"#,
        p.excitation, p.excitation_width, p.emission, p.emission_width, p.quantum_yield
    )
}

/// Radiance leaving a Lambertian re-radiating surface under uniform incident radiance
/// `l_in`: L(λ_o) = R(λ_o)·L(λ_o) + Σ_x f(λ_o, λ_x)·∫_bin x L (the matrix is constant
/// over each excitation bin, which is what the renderer samples).
fn outgoing(m: &Reradiation, l_in: &dyn Fn(f64) -> f64, lambda_o: f32) -> f64 {
    let mut s = m.reflectance(lambda_o) as f64 * l_in(lambda_o as f64);
    for x in 0..m.n_excitation {
        let lx = m.excitation_lambda(x);
        let d = m.fluorescence_density(lambda_o, lx) as f64;
        if d == 0.0 {
            continue;
        }
        let (a, b) = (
            (lx - 0.5 * m.excitation_step) as f64,
            (lx + 0.5 * m.excitation_step) as f64,
        );
        let n = 40;
        let h = (b - a) / n as f64;
        let bin: f64 = (0..n).map(|i| l_in(a + (i as f64 + 0.5) * h) * h).sum();
        s += d * bin;
    }
    s
}

fn band(l: f64) -> f64 {
    if (370.0..=390.0).contains(&l) {
        1.0
    } else {
        0.0
    }
}

fn image_mean_xyz(r: &render::RenderResult) -> [(f64, f64); 3] {
    let per_batch = r.image.batch_image_means(PixelFormat::Xyz);
    std::array::from_fn(|c| {
        stats::mean_and_standard_error(&per_batch.iter().map(|m| m[c] as f64).collect::<Vec<_>>())
    })
}

const UV_PATCH: Parametric = Parametric {
    excitation: 380.0,
    excitation_width: 10.0,
    emission: 520.0,
    emission_width: 20.0,
    quantum_yield: 0.8,
};

/// A fluorescent patch (excitation 380±10 nm, emission 520±20 nm, q = 0.8, reflectance 0)
/// lit only by 370–390 nm light: it glows only in its emission band, with the total the
/// quantum yield predicts, and the render matches the quadrature.
#[test]
fn near_uv_band_reemitted_in_emission_band_with_quantum_yield() {
    let m = UV_PATCH.matrix(|_| 0.0);
    // Energy bookkeeping (quadrature): re-emitted = q × absorbed.
    let absorbed: f64 = (0..47_000)
        .map(|i| {
            let l = 360.0 + (i as f64 + 0.5) * 0.01;
            band(l) * UV_PATCH.absorption(l as f32) as f64 * 0.01
        })
        .sum();
    let lo: Vec<f64> = (0..4700)
        .map(|i| outgoing(&m, &band, 360.0 + (i as f32 + 0.5) * 0.1))
        .collect();
    let emitted: f64 = lo.iter().sum::<f64>() * 0.1;
    eprintln!(
        "absorbed {absorbed:.4} nm, re-emitted {emitted:.4} nm, ratio {:.4} (q = 0.8)",
        emitted / absorbed
    );
    assert!((emitted / absorbed - 0.8).abs() < 0.01);
    // Only in the emission band: nothing below 430 nm or above 650 nm.
    let outside: f64 = lo
        .iter()
        .enumerate()
        .filter(|(i, _)| {
            let l = 360.0 + (*i as f64 + 0.5) * 0.1;
            !(430.0..650.0).contains(&l)
        })
        .map(|(_, v)| v * 0.1)
        .sum();
    assert!(outside < 1e-3 * emitted, "{outside} of {emitted}");

    let xml = patch_scene(&parametric_bsdf(&UV_PATCH, 0.0), "370:1, 390:1", 64);
    let (world, r) = render_scene(&load_xml(&xml), 64, 11);
    assert!(world.fluorescent);
    assert_eq!(r.stats.nonfinite, 0);
    let expected = expected_srgb(|l| outgoing(&m, &band, l) as f32);
    assert_matches_constant("near-UV lit fluorescent patch", &r.image, expected);
    // In XYZ, against the quadrature of the CIE functions.
    let mut xyz = [0.0f64; 3];
    for i in 0..4700 {
        let l = 360.0 + (i as f32 + 0.5) * 0.1;
        let c = cie::cmf(l);
        for k in 0..3 {
            xyz[k] += c[k] as f64 * lo[i] * 0.1 / cie::CIE_Y_INTEGRAL as f64;
        }
    }
    let got = image_mean_xyz(&r);
    for k in 0..3 {
        let t = stats::mean_test(got[k].0, got[k].1, xyz[k], 0.0, 4.0);
        eprintln!(
            "XYZ[{k}]: rendered {:.5} ± {:.5}, expected {:.5} ({:.2} SE)",
            got[k].0, got[k].1, xyz[k], t.sigmas
        );
        assert!(t.passed);
    }
    // Without fluorescence (q = 0) the same patch is black: the band is invisible to it.
    let dark = Parametric {
        quantum_yield: 0.0,
        ..UV_PATCH
    };
    let xml = patch_scene(&parametric_bsdf(&dark, 0.0), "370:1, 390:1", 16);
    let (_, r) = render_scene(&load_xml(&xml), 16, 12);
    assert!(image_mean_xyz(&r)[1].0 == 0.0);
}

/// White furnace: under a uniform radiance 1, an energy-conserving fluorescent surface
/// (column sums ≤ 1; emission band at least as wide as the excitation band, so every row
/// sum is ≤ 1 too) reads at most 1 at every wavelength: Y ≤ 1 (an sRGB channel of a
/// spectrum ≤ 1 may exceed 1, so Y is the one to bound), its spectral energy out is at
/// most what comes in, and the render matches the quadrature of its row totals.
#[test]
fn furnace_gains_no_energy() {
    let p = Parametric {
        excitation: 450.0,
        excitation_width: 15.0,
        emission: 540.0,
        emission_width: 25.0,
        quantum_yield: 1.0,
    };
    let m = p.matrix(|_| 0.9);
    // Spectral energy: out (∫ of the row totals) ≤ in (470 nm of radiance 1).
    let energy_out: f64 = (0..4700)
        .map(|i| m.row_total(360.0 + (i as f32 + 0.5) * 0.1) as f64 * 0.1)
        .sum();
    eprintln!("furnace: energy out / in = {:.5}", energy_out / 470.0);
    assert!(energy_out <= 470.0);
    let max_row = (0..4700)
        .map(|i| m.row_total(360.0 + i as f32 * 0.1))
        .fold(0.0f32, f32::max);
    assert!(max_row <= 1.0, "{max_row}");
    let xml = patch_scene(&parametric_bsdf(&p, 0.9), "1", 64);
    let (_, r) = render_scene(&load_xml(&xml), 64, 13);
    assert_eq!(r.stats.nonfinite, 0);
    let expected = expected_srgb(|l| m.row_total(l));
    assert_matches_constant("fluorescent furnace", &r.image, expected);
    let y = image_mean_xyz(&r)[1];
    eprintln!(
        "furnace: Y = {:.5} ± {:.5} (max row total {max_row:.4})",
        y.0, y.1
    );
    assert!(y.0 <= 1.0 + 4.0 * y.1, "Y {} ± {}", y.0, y.1);
}

fn ciba_lab(ill: &'static str, spp: u32) -> ([f64; 3], [f64; 3]) {
    let file = fixtures().join("CIBA12.BFC");
    let bsdf = format!(
        r#"<bsdf type="fluorescent"><string name="filename" value="{}"/></bsdf>"#,
        file.display()
    );
    let scene = load_xml(&patch_scene(&bsdf, "1", spp));
    let world = render::bind_with(
        &scene,
        &BindOptions {
            illuminant: Some(ill),
            ..Default::default()
        },
    )
    .unwrap();
    let r = render::render(
        &world,
        &RenderOptions {
            spp,
            seed: 21,
            batches: K,
            progress: false,
        },
    );
    let got_se = image_mean_xyz(&r);
    let got = got_se.map(|m| m.0);
    // The environment re-lit at the luminance of radiance 1 (Y = 1): the perfect white.
    let w = white_xyz(&named::illuminant(ill).unwrap());
    let w = w.map(|v| v / w[1]);
    // Quadrature of the matrix under the illuminant, for comparison.
    let m = bfc::parse_bfc(&std::fs::read_to_string(&file).unwrap()).unwrap();
    let s = named::illuminant(ill).unwrap();
    let mut xyz = [0.0f64; 3];
    let mut norm = 0.0;
    for i in 0..4700 {
        let l = 360.0 + (i as f32 + 0.5) * 0.1;
        let c = cie::cmf(l);
        let lo = outgoing(&m, &|x| s.eval_at(x as f32) as f64, l);
        for k in 0..3 {
            xyz[k] += c[k] as f64 * lo;
        }
        norm += c[1] as f64 * s.eval_at(l) as f64;
    }
    let xyz = xyz.map(|v| v / norm);
    for k in 0..3 {
        let t = stats::mean_test(got_se[k].0, got_se[k].1, xyz[k], 0.0, 4.0);
        eprintln!(
            "Ciba under {ill}: XYZ[{k}] rendered {:.5} ± {:.5}, quadrature {:.5} ({:.2} SE)",
            got_se[k].0, got_se[k].1, xyz[k], t.sigmas
        );
        assert!(t.passed, "Ciba under {ill}: XYZ[{k}]");
    }
    (xyz_to_lab(got, w), xyz_to_lab(xyz, w))
}

/// The Ciba optical-brightener white looks bluer-whiter under D65 (rich in near-UV,
/// which it re-emits in the blue) than under A: b* lower, and CIE whiteness higher.
#[test]
fn ciba_brightener_white_d65_vs_a() {
    let (d65, d65_q) = ciba_lab("D65", 256);
    let (a, a_q) = ciba_lab("A", 256);
    let de = ciede2000(d65, a);
    eprintln!(
        "Ciba white: D65 Lab {d65:.2?} (quadrature {d65_q:.2?}), A Lab {a:.2?} (quadrature {a_q:.2?}); ΔE2000 D65 vs A = {de:.2} (quadrature {:.2})",
        ciede2000(d65_q, a_q)
    );
    assert!(d65[2] < a[2] - 1.0, "b* under D65 {} vs A {}", d65[2], a[2]);
    assert!(d65_q[2] < a_q[2] - 1.0);
}

/// Every BFC fixture reads; diagonals look like reflectances.
#[test]
fn reads_every_bfc_fixture() {
    let mut n = 0;
    for e in std::fs::read_dir(fixtures()).unwrap().flatten() {
        let p = e.path();
        if p.extension().is_some_and(|x| x.eq_ignore_ascii_case("bfc")) {
            let m = bfc::parse_bfc(&std::fs::read_to_string(&p).unwrap())
                .unwrap_or_else(|err| panic!("{}: {err}", p.display()));
            assert!(m.m.iter().all(|&v| v >= 0.0 && v.is_finite()));
            let r = m.reflectance(550.0);
            assert!((0.0..1.5).contains(&r), "{}: {r}", p.display());
            n += 1;
        }
    }
    assert!(n >= 8, "{n} fixtures");
}

#[test]
fn located_errors() {
    let bad = patch_scene(
        r#"<bsdf type="fluorescent"><float name="quantum_yield" value="1.5"/></bsdf>"#,
        "1",
        4,
    );
    let e = spektral::format::mitsuba::load_str(&bad, Path::new("t.xml"), &[]).unwrap_err();
    assert!(e.to_string().contains("quantum_yield"), "{e}");
    assert!(e.to_string().contains("t.xml:"), "{e}");
    let bad = patch_scene(
        r#"<bsdf type="fluorescent"><float name="emission" value="300"/></bsdf>"#,
        "1",
        4,
    );
    let e = spektral::format::mitsuba::load_str(&bad, Path::new("t.xml"), &[]).unwrap_err();
    assert!(e.to_string().contains("Stokes"), "{e}");
    let bad = patch_scene(
        r#"<bsdf type="fluorescent"><string name="filename" value="nope.BFC"/></bsdf>"#,
        "1",
        4,
    );
    let e = spektral::format::mitsuba::load_str(&bad, Path::new("t.xml"), &[]).unwrap_err();
    assert!(e.to_string().contains("nope.BFC"), "{e}");
}

#[test]
fn showcase_scene_loads_and_renders() {
    let scene = spektral::load_scene(Path::new("scenes/fluorescence.xml"), &[]).unwrap();
    let world = render::bind(&scene).unwrap();
    assert!(world.fluorescent);
    let r = render::render(
        &world,
        &RenderOptions {
            spp: 2,
            seed: 1,
            batches: 1,
            progress: false,
        },
    );
    assert_eq!(r.stats.nonfinite, 0);
    let info = spektral::info::describe(&scene, &world);
    assert!(info.contains("fluorescence: yes"), "{info}");
}

/// The fluorescent BSDFs of a scene, in shape order.
fn fluorescent_bsdfs(scene: &spektral::ir::Scene) -> Vec<spektral::ir::Fluorescence> {
    scene
        .shapes
        .iter()
        .filter_map(|s| match &s.bsdf {
            Some(spektral::ir::Bsdf::Fluorescent(f)) => Some((**f).clone()),
            _ => None,
        })
        .collect()
}

/// scenes/fluorescence.pov (spektral's `finish { fluorescent }`) lowers to exactly the
/// fluorescent BSDFs of scenes/fluorescence.xml, and renders with re-radiation.
#[test]
fn pov_showcase_has_the_xml_materials() {
    let xml = spektral::load_scene(Path::new("scenes/fluorescence.xml"), &[]).unwrap();
    let pov = spektral::load_scene(Path::new("scenes/fluorescence.pov"), &[]).unwrap();
    let (a, b) = (fluorescent_bsdfs(&xml), fluorescent_bsdfs(&pov));
    assert_eq!(a.len(), 2);
    assert_eq!(a, b);
    let world = render::bind(&pov).unwrap();
    assert!(world.fluorescent);
}

/// `spektral convert` to POV writes the `fluorescent` finish that the POV front end reads
/// back into the same IR: every form of the parametric reflectance, and a BFC file.
#[test]
fn pov_export_round_trips_fluorescent() {
    let dir = std::env::temp_dir().join(format!("spektral-fluo-pov-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("dye.bfc"),
        "VEC_01\t1\nBFC-450 Matrix File\n400\t420\t10\t3\t390\t10\nr:c:\t390\t400\t410\n\
         400\t0.1\t0.5\t0.0\n410\t0.2\t0.3\t0.6\n420\t0\t0.1\t0.05\nEOD\n",
    )
    .unwrap();
    let bsdfs = [
        r#"<string name="filename" value="dye.bfc"/>"#.to_string(),
        String::new(),
        r#"<float name="excitation" value="371.3"/><float name="excitation_width" value="7.25"/>
           <float name="emission" value="455.1"/><float name="emission_width" value="0.3"/>
           <float name="quantum_yield" value="0.123456"/><float name="reflectance" value="0.0625"/>"#
            .to_string(),
        r#"<rgb name="reflectance" value="0.1, 0.25, 0.7"/>"#.to_string(),
        r#"<spectrum name="reflectance" value="360:0.1, 500:0.1, 560:0.6, 830:0.7"/>"#.to_string(),
        r#"<float name="quantum_yield" value="1"/><spectrum name="reflectance" value="0.3"/>"#
            .to_string(),
    ];
    let mut xml = String::from(
        r#"<scene version="3.0.0"><integrator type="path"/>
        <sensor type="perspective"><transform name="to_world"><lookat origin="0, 0, 5" target="0, 0, 0" up="0, 1, 0"/></transform>
        <film type="hdrfilm"><integer name="width" value="8"/><integer name="height" value="8"/></film></sensor>
        <emitter type="constant"><spectrum name="radiance" value="1"/></emitter>"#,
    );
    for (k, b) in bsdfs.iter().enumerate() {
        xml += &format!(
            r#"<shape type="sphere"><point name="center" x="{}" y="0" z="0"/><float name="radius" value="0.3"/>
               <bsdf type="fluorescent">{b}</bsdf></shape>"#,
            k as f64 - 2.5
        );
    }
    xml += "</scene>";
    let src = dir.join("fluo.xml");
    std::fs::write(&src, &xml).unwrap();
    let scene = spektral::load_scene(&src, &[]).unwrap();
    let out = dir.join("fluo.pov");
    let emitted = spektral::format::pov::to_pov(&scene, &out).unwrap();
    emitted.write(&out).unwrap();
    let text = std::fs::read_to_string(&out).unwrap();
    assert!(text.contains("fluorescent \"dye.bfc\""), "{text}");
    assert!(text.contains("reflectance spectrum { <360, 0.1>"), "{text}");
    let back = spektral::load_scene(&out, &[]).unwrap_or_else(|e| panic!("{e}\n{text}"));
    let (a, b) = (fluorescent_bsdfs(&scene), fluorescent_bsdfs(&back));
    assert_eq!(a.len(), bsdfs.len());
    assert_eq!(a, b, "{text}");
    let _ = std::fs::remove_dir_all(&dir);
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(24))]
    /// Any valid parametric fluorescent bsdf survives XML → POV → IR unchanged.
    #[test]
    fn pov_round_trip_of_random_parametric_models(
        x in 300.0f64..600.0,
        xw in 0.01f64..80.0,
        shift in 0.5f64..200.0,
        ew in 0.01f64..80.0,
        q in 0.0f64..=1.0,
        form in 0usize..3,
        r in proptest::collection::vec(0.0f64..=1.0, 3),
    ) {
        let refl = match form {
            0 => format!(r#"<float name="reflectance" value="{}"/>"#, r[0]),
            1 => format!(r#"<rgb name="reflectance" value="{}, {}, {}"/>"#, r[0], r[1], r[2]),
            _ => format!(r#"<spectrum name="reflectance" value="380:{}, 555.5:{}, 790:{}"/>"#, r[0], r[1], r[2]),
        };
        let bsdf = format!(
            r#"<bsdf type="fluorescent"><float name="excitation" value="{x}"/><float name="excitation_width" value="{xw}"/>
               <float name="emission" value="{}"/><float name="emission_width" value="{ew}"/>
               <float name="quantum_yield" value="{q}"/>{refl}</bsdf>"#,
            x + shift
        );
        let scene = load_xml(&patch_scene(&bsdf, "1", 4));
        let dir = std::env::temp_dir().join(format!("spektral-fluo-prop-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let out = dir.join("p.pov");
        spektral::format::pov::to_pov(&scene, &out).unwrap().write(&out).unwrap();
        let back = spektral::load_scene(&out, &[]).unwrap();
        proptest::prop_assert_eq!(fluorescent_bsdfs(&scene), fluorescent_bsdfs(&back));
    }
}
