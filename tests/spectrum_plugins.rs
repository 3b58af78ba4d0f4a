//! Mitsuba 3.9.1's spectrum plugins (`<spectrum type="...">`): uniform, regular, irregular,
//! d65, srgb and blackbody, as reflectances and as emitted radiance. The expected values are
//! Mitsuba 3.9.1's own (`mi.load_dict({...}).eval(si)` in `scalar_spectral` at λ = 400, 550
//! and 650 nm), so each case fails if spektral reads the plugin differently.

use spektral::diag::Span;
use spektral::format::mitsuba::load_str;
use spektral::ir::resolve::{Role, spectrum};
use spektral::ir::{Bsdf, Emitter, SpectrumDesc};
use spektral::spectral::colorimetry::Upsampling;
use std::path::Path;

/// A sphere whose diffuse reflectance is `reflectance` and which emits `radiance`.
fn scene(reflectance: &str, radiance: &str) -> (SpectrumDesc, SpectrumDesc) {
    let xml = format!(
        r#"<scene version="3.0.0">
            <shape type="sphere">
                <bsdf type="diffuse">{reflectance}</bsdf>
                <emitter type="area">{radiance}</emitter>
            </shape>
        </scene>"#
    );
    let s = load_str(&xml, Path::new("spectra.xml"), &[]).unwrap_or_else(|e| panic!("{e:?}"));
    let shape = &s.shapes[0];
    let Some(Bsdf::Diffuse { reflectance }) = &shape.bsdf else {
        panic!("a diffuse BSDF")
    };
    let Some(Emitter::Area { radiance, .. }) = &shape.emitter else {
        panic!("an area emitter")
    };
    (reflectance.clone(), radiance.clone())
}

fn values(d: &SpectrumDesc, role: Role) -> [f32; 3] {
    let s = spectrum(
        d,
        role,
        Upsampling::JakobHanika,
        &Span::synthetic("t"),
        &mut |_| {},
    )
    .unwrap();
    [400.0, 550.0, 650.0].map(|l| s.eval_at(l))
}

fn close(got: [f32; 3], want: [f32; 3], tol: f32, what: &str) {
    for (g, w) in got.iter().zip(want) {
        assert!(
            (g - w).abs() <= tol * w.abs().max(1e-3),
            "{what}: got {got:?}, Mitsuba 3.9.1 gives {want:?}"
        );
    }
}

/// Both uses of one plugin: as a reflectance and as radiance.
fn both(plugin: &str, want: [f32; 3], tol: f32) {
    let (r, e) = scene(
        &plugin.replace("NAME", "reflectance"),
        &plugin.replace("NAME", "radiance"),
    );
    close(
        values(&r, Role::Reflectance),
        want,
        tol,
        &format!("{plugin} as a reflectance"),
    );
    close(
        values(&e, Role::Emission),
        want,
        tol,
        &format!("{plugin} as radiance"),
    );
}

#[test]
fn uniform_is_flat_for_reflectances_and_emitters() {
    both(
        r#"<spectrum type="uniform" name="NAME"><float name="value" value="0.3"/></spectrum>"#,
        [0.3; 3],
        1e-6,
    );
}

#[test]
fn regular_spreads_its_values_over_the_range() {
    both(
        r#"<spectrum type="regular" name="NAME"><float name="wavelength_min" value="400"/>
           <float name="wavelength_max" value="700"/><string name="values" value="0.1, 0.5, 0.9"/></spectrum>"#,
        [0.1, 0.5, 0.7666667],
        1e-5,
    );
}

#[test]
fn irregular_interpolates_between_its_points() {
    both(
        r#"<spectrum type="irregular" name="NAME"><string name="wavelengths" value="400, 500, 700"/>
           <string name="values" value="0.1, 0.5, 0.9"/></spectrum>"#,
        [0.1, 0.6, 0.8],
        1e-5,
    );
}

#[test]
fn d65_is_mitsubas_normalised_illuminant_with_scale_and_colour() {
    both(
        r#"<spectrum type="d65" name="NAME"><float name="scale" value="2"/></spectrum>"#,
        [1.6718597, 2.1019943, 1.6167452],
        1e-4,
    );
    // With a colour: D65 times the colour's sigmoid, the colour's brightness kept
    // (Mitsuba's own coefficient table against spektral's fit: within 0.5%).
    both(
        r#"<spectrum type="d65" name="NAME"><rgb name="color" value="0.4, 0.8, 1.2"/><float name="scale" value="2"/></spectrum>"#,
        [2.185568, 1.614662, 0.640198],
        5e-3,
    );
}

#[test]
fn srgb_is_a_reflectance_sigmoid_also_when_emitted() {
    both(
        r#"<spectrum type="srgb" name="NAME"><rgb name="color" value="0.2, 0.4, 0.6"/></spectrum>"#,
        [0.655889, 0.384266, 0.198079],
        5e-3,
    );
}

#[test]
fn blackbody_may_be_limited_to_a_band() {
    both(
        r#"<spectrum type="blackbody" name="NAME"><float name="temperature" value="3000"/></spectrum>"#,
        [72.197395, 386.54233, 641.59015],
        1e-3,
    );
    // A band; one far wider than the visible range is tabulated over 360–830 nm only (not
    // a trillion points), and one outside it is black.
    let band = |min: &str, max: &str| {
        let (r, _) = scene(
            &format!(
                r#"<spectrum type="blackbody" name="reflectance"><float name="temperature" value="3000"/>
                   <float name="wavelength_min" value="{min}"/><float name="wavelength_max" value="{max}"/></spectrum>"#
            ),
            "",
        );
        values(&r, Role::Emission)
    };
    close(
        band("500", "600"),
        [0.0, 386.54233, 0.0],
        1e-3,
        "500–600 nm",
    );
    close(
        band("0", "1e12"),
        [72.197395, 386.54233, 641.59015],
        1e-3,
        "0–1e12 nm",
    );
    close(band("900", "1e3"), [0.0; 3], 1e-3, "900–1000 nm");
}

fn error(plugin: &str) -> String {
    let xml = format!(
        r#"<scene version="3.0.0"><shape type="sphere"><bsdf type="diffuse">{plugin}</bsdf></shape></scene>"#
    );
    format!(
        "{:?}",
        load_str(&xml, Path::new("bad.xml"), &[]).unwrap_err()
    )
}

#[test]
fn bad_spectrum_plugins_are_located_errors() {
    let e = error(
        r#"<spectrum type="srgb" name="reflectance"><rgb name="color" value="0.4, 0.8, 1.2"/></spectrum>"#,
    );
    assert!(e.contains("[0, 1]") && e.contains("unbounded"), "{e}");
    let e = error(
        r#"<spectrum type="irregular" name="reflectance"><string name="wavelengths" value="400, 500"/><string name="values" value="0.1"/></spectrum>"#,
    );
    assert!(e.contains("2 wavelengths and 1 values"), "{e}");
    let e = error(
        r#"<spectrum type="irregular" name="reflectance"><string name="wavelengths" value="500, 400"/><string name="values" value="0.1, 0.2"/></spectrum>"#,
    );
    assert!(e.contains("must increase"), "{e}");
    let e = error(
        r#"<spectrum type="regular" name="reflectance"><float name="wavelength_min" value="400"/><string name="values" value="0.1, 0.2"/></spectrum>"#,
    );
    assert!(e.contains("wavelength_min and wavelength_max"), "{e}");
    let e = error(
        r#"<spectrum type="uniform" name="reflectance"><float name="value" value="0.3"/><integer name="foo" value="1"/></spectrum>"#,
    );
    assert!(e.contains("foo"), "{e}");
    let e = error(r#"<spectrum type="cie1931" name="reflectance"/>"#);
    assert!(
        e.contains("unknown spectrum type") && e.contains("irregular"),
        "{e}"
    );
}
