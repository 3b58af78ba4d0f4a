//! Measured materials in renders: ColorChecker patches lit flat by D65 reproduce the colour
//! their measured reflectance predicts, and named spectra work wherever a spectrum does.

mod common;
use common::*;
use spektral::ir::PixelFormat;
use spektral::spectral::{Spectrum, colorimetry, named};

/// A patch filling the view under a uniform D65 sky: every pixel reads ρ(λ)·D65(λ).
fn patch_scene(reflectance: &str) -> String {
    format!(
        r#"<scene version="3.0.0">
            <integrator type="path"><integer name="max_depth" value="2"/></integrator>
            <sensor type="perspective"><float name="fov" value="20"/>
                <transform name="to_world"><lookat origin="0, 0, 3" target="0, 0, 0" up="0, 1, 0"/></transform>
                <film type="hdrfilm"><integer name="width" value="8"/><integer name="height" value="8"/>
                    <string name="pixel_format" value="xyz"/></film></sensor>
            <emitter type="constant"><float name="radiance" value="1"/></emitter>
            <shape type="rectangle"><bsdf type="diffuse">{reflectance}</bsdf></shape>
        </scene>"#
    )
}

fn rendered_xyz(reflectance: &str) -> [f64; 3] {
    let (_, r) = render_scene(&load_xml(&patch_scene(reflectance)), 256, 31);
    let (_, v) = r.image.develop(PixelFormat::Xyz);
    let n = v.len() as f64;
    std::array::from_fn(|c| v.iter().map(|p| p[c] as f64).sum::<f64>() / n)
}

#[test]
fn colorchecker_under_d65_matches_its_measured_colour() {
    let d65 = named::illuminant("D65").unwrap();
    let white_render = rendered_xyz(r#"<float name="reflectance" value="1"/>"#);
    let white_ref = colorimetry::white_xyz(&d65);
    let mut worst: (f64, &str) = (0.0, "");
    for patch in named::colorchecker_patches() {
        let measured = named::colorchecker(patch).unwrap();
        let lab_ref = colorimetry::xyz_to_lab(
            colorimetry::spectrum_to_xyz_under(&measured, &d65),
            white_ref,
        );
        let xyz = rendered_xyz(&format!(
            r#"<spectrum name="reflectance" value="colorchecker:{patch}"/>"#
        ));
        let lab = colorimetry::xyz_to_lab(xyz, white_render);
        let de = colorimetry::ciede2000(lab, lab_ref);
        eprintln!("{patch:>24}: ΔE2000 {de:.3}");
        if de > worst.0 {
            worst = (de, patch);
        }
        assert!(
            de < 1.0,
            "{patch}: rendered colour is ΔE2000 {de:.3} from its measured reflectance under D65"
        );
    }
    eprintln!("worst ΔE2000 {:.3} ({})", worst.0, worst.1);
}

/// Named illuminants light a scene at the luminance of Mitsuba's D65.
#[test]
fn named_illuminants_have_d65_luminance() {
    let y = |s: &Spectrum| colorimetry::luminance_integral(s);
    let d65 = y(&Spectrum::d65(1.0));
    for name in ["A", "FL11", "D50", "LED-B1"] {
        let s = named::illuminant(name).unwrap();
        assert!(
            (y(&s) / d65 - 1.0).abs() < 1e-3,
            "{name}: {} vs {d65}",
            y(&s)
        );
    }
    let xml = patch_scene(r#"<float name="reflectance" value="1"/>"#).replace(
        r#"<float name="radiance" value="1"/>"#,
        r#"<spectrum name="radiance" value="cie:A"/>"#,
    );
    let (_, r) = render_scene(&load_xml(&xml), 64, 2);
    let (_, v) = r.image.develop(PixelFormat::Xyz);
    let mean_y = v.iter().map(|p| p[1] as f64).sum::<f64>() / v.len() as f64;
    let white = rendered_xyz(r#"<float name="reflectance" value="1"/>"#);
    assert!(
        (mean_y / white[1] - 1.0).abs() < 0.01,
        "illuminant A renders Y {mean_y} where D65 gives {}",
        white[1]
    );
}

#[test]
fn unknown_named_spectrum_is_a_located_error() {
    let xml = patch_scene(r#"<spectrum name="reflectance" value="colorchecker:mauve"/>"#);
    let e =
        spektral::format::mitsuba::load_str(&xml, std::path::Path::new("t.xml"), &[]).unwrap_err();
    let text = e.to_string();
    assert!(
        text.starts_with("t.xml:")
            && text.contains("unknown named spectrum")
            && text.contains("colorchecker:"),
        "{text}"
    );
}

/// `convert --upsample jakob-hanika` writes spectra that render like the RGB original (the
/// 5 nm samples of the sigmoid); Smits' spectra render a different, nearby image.
#[test]
fn rgb_rewritten_as_spectra_renders_the_same() {
    use spektral::format::upsample::rgb_to_spectra;
    use spektral::spectral::colorimetry::Upsampling;
    let mut base = load_xml(&std::fs::read_to_string("scenes/cornell-box.xml").unwrap());
    base.sensor.film.width = 48;
    base.sensor.film.height = 48;
    let mut jh = base.clone();
    let log = rgb_to_spectra(&mut jh, Upsampling::JakobHanika);
    // The spectra are the coefficient table's (trilinear over 64³ nodes, as Mitsuba reads
    // its own), not an exact fit per colour: greys come back exactly, saturated colours
    // within the table's interpolation error (ΔE2000 0.024 for the Cornell box's red;
    // 1 is a just-noticeable difference).
    for r in &log {
        if let Some(d) = r.round_trip_de2000 {
            let grey = r.rgb[0] == r.rgb[1] && r.rgb[1] == r.rgb[2];
            assert!(d < if grey { 1e-3 } else { 0.05 }, "{r:?}");
        }
    }
    assert!(
        jh.shapes
            .iter()
            .all(|s| !format!("{:?}", s.bsdf).contains("Rgb("))
    );
    // What is written is the curve the renderer makes of that RGB, node for node.
    use spektral::ir::{Bsdf, SpectrumDesc};
    let mut compared = 0;
    for (a, b) in base.shapes.iter().zip(&jh.shapes) {
        if let (
            Some(Bsdf::Diffuse {
                reflectance: SpectrumDesc::Rgb(rgb),
            }),
            Some(Bsdf::Diffuse {
                reflectance:
                    SpectrumDesc::Pointwise {
                        wavelengths,
                        values,
                    },
            }),
        ) = (&a.bsdf, &b.bsdf)
        {
            let curve = Spectrum::srgb_reflectance(*rgb);
            for (&l, &v) in wavelengths.iter().zip(values) {
                assert!(
                    (curve.eval_at(l as f32) as f64 - v).abs() < 1e-6,
                    "{rgb:?} at {l} nm"
                );
            }
            compared += 1;
        }
    }
    assert!(compared >= 3, "only {compared} diffuse RGB shapes compared");
    assert_same_image("Jakob–Hanika spectra vs RGB", &base, &jh, 128);
}
