//! POV constructs that once left a scene black, read as POV-Ray reads them (always runs; the
//! comparisons with POV-Ray's renders are `sky_sphere_matches_povray`,
//! `declared_sky_sphere_matches_povray` and `normals_match_povray` in tests/pov_crosscheck.rs):
//! a declared sky_sphere, `background`, an object's `normal` over `#default`'s texture, and
//! media emission kept on its medium, and the located error for a scene whose only light was
//! left out.

use spektral::ir::{Bsdf, Emitter, Scene, SpectrumDesc};
use std::path::PathBuf;

fn write(text: &str, name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("spektral-pov-closing-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

fn load(text: &str, name: &str) -> Scene {
    spektral::load_scene(&write(text, name), &[]).unwrap_or_else(|e| panic!("{e}"))
}

/// The error of a scene that must not load, as printed (location, message, hint).
fn error(text: &str, name: &str) -> String {
    match spektral::load_scene(&write(text, name), &[]) {
        Ok(_) => panic!("{name} loaded, expected an error"),
        Err(e) => e.to_string(),
    }
}

fn backgrounds(s: &Scene) -> Vec<&SpectrumDesc> {
    s.emitters
        .iter()
        .filter_map(|e| match e {
            Emitter::Background { radiance, .. } => Some(radiance),
            _ => None,
        })
        .collect()
}

const CAMERA: &str = "camera { location <0, 0, -5> look_at <0, 0, 0> }\n";

#[test]
fn a_declared_sky_sphere_is_its_declaration_then_the_additions() {
    let s = load(
        &format!(
            "{CAMERA}#declare S_Plain = sky_sphere {{ pigment {{ color rgb <0.2, 0.4, 0.6> }} }}\n\
             sky_sphere {{ S_Plain }}\n"
        ),
        "declared_sky.pov",
    );
    assert_eq!(backgrounds(&s), [&SpectrumDesc::Rgb([0.2, 0.4, 0.6])]);
    // A pigment added where it is used comes after the declaration's (POV-Ray layers them;
    // spektral keeps the last, with a warning).
    let s = load(
        &format!(
            "{CAMERA}#declare S_Plain = sky_sphere {{ pigment {{ color rgb <0.2, 0.4, 0.6> }} }}\n\
             sky_sphere {{ S_Plain pigment {{ color rgb <0.5, 0.1, 0.1> }} }}\n"
        ),
        "declared_sky_added.pov",
    );
    assert_eq!(backgrounds(&s), [&SpectrumDesc::Rgb([0.5, 0.1, 0.1])]);
    let e = error(
        &format!("{CAMERA}#declare Not_Sky = 3;\nsky_sphere {{ Not_Sky }}\n"),
        "not_sky.pov",
    );
    assert!(
        e.contains(":3:14:") && e.contains("`Not_Sky`") && e.contains("sky_sphere"),
        "{e}"
    );
}

#[test]
fn background_is_seen_unless_a_sky_sphere_is() {
    let s = load(
        &format!("{CAMERA}background {{ color rgb <0.1, 0.2, 0.3> }}\n"),
        "background.pov",
    );
    assert_eq!(backgrounds(&s), [&SpectrumDesc::Rgb([0.1, 0.2, 0.3])]);
    let s = load(
        &format!(
            "{CAMERA}sky_sphere {{ pigment {{ color rgb 0.5 }} }}\nbackground {{ color rgb <0.1, 0.2, 0.3> }}\n"
        ),
        "background_and_sky.pov",
    );
    assert_eq!(backgrounds(&s), [&SpectrumDesc::Rgb([0.5, 0.5, 0.5])]);
    // Black is no background at all.
    let s = load(
        &format!("{CAMERA}background {{ color rgb 0 }}\n"),
        "black_background.pov",
    );
    assert!(backgrounds(&s).is_empty());
}

#[test]
fn an_objects_normal_keeps_the_default_pigment() {
    let scene = |default: &str, object: &str| {
        format!(
            "{CAMERA}light_source {{ <2, 3, -4> color rgb 1 }}\n{default}\nsphere {{ 0, 1 {object} }}\n"
        )
    };
    // The BSDF under the tilted normal (the spans differ from file to file).
    let bsdf = |text: String, name: &str| match load(&text, name).shapes[0].bsdf.clone() {
        Some(Bsdf::PatternNormal { nested, .. }) => Some(*nested),
        other => panic!("{name}: expected a pattern normal, found {other:?}"),
    };
    let from_default = bsdf(
        scene(
            "#default { pigment { color rgb 0.7 } }",
            "normal { bumps 0.5 }",
        ),
        "default_normal.pov",
    );
    let written = bsdf(
        scene("", "pigment { color rgb 0.7 } normal { bumps 0.5 }"),
        "written_normal.pov",
    );
    let black = bsdf(scene("", "normal { bumps 0.5 }"), "black_normal.pov");
    assert_eq!(from_default, written, "the sphere lost #default's pigment");
    assert_ne!(from_default, black);
}

/// The emission of an interior's medium (written there or declared).
fn medium_emission(s: &Scene) -> Option<spektral::ir::Volume> {
    s.shapes[0]
        .media
        .interior
        .as_ref()
        .and_then(|m| m.emission.clone())
}

#[test]
fn media_emission_is_kept_on_the_medium() {
    // A medium that mostly glows (once a located error) carries its emission, and lights
    // a scene that has no light source.
    let s = load(
        &format!(
            "{CAMERA}box {{ -1, 1 pigment {{ rgbt 1 }} hollow\n  interior {{ media {{ emission 0.5 absorption 0.1 }} }} }}\n"
        ),
        "emitting_media.pov",
    );
    assert_eq!(
        medium_emission(&s),
        Some(spektral::ir::Volume::Value(SpectrumDesc::Rgb([0.5; 3])))
    );
    // Declared, and faint beside its absorption: kept too.
    let s = load(
        &format!(
            "{CAMERA}light_source {{ <2, 3, -4> color rgb 1 }}\n\
             #declare M_Glow = media {{ emission 0.05 absorption 0.5 }}\n\
             box {{ -1, 1 pigment {{ rgbt 1 }} hollow interior {{ media {{ M_Glow }} }} }}\n"
        ),
        "declared_emitting_media.pov",
    );
    assert_eq!(
        medium_emission(&s),
        Some(spektral::ir::Volume::Value(SpectrumDesc::Rgb([0.05; 3])))
    );
    // A negative emission is a located error.
    let e = error(
        &format!(
            "{CAMERA}box {{ -1, 1 pigment {{ rgbt 1 }} hollow interior {{ media {{ emission -1 }} }} }}\n"
        ),
        "negative_emission.pov",
    );
    assert!(
        e.contains("negative_emission.pov:2:") && e.contains("non-negative"),
        "{e}"
    );
}

#[test]
fn a_scene_lit_only_by_what_is_left_out_is_an_error() {
    // The glow of a CSG member is left out; with no light the image would be black.
    let scene = format!(
        "{CAMERA}intersection {{ sphere {{ 0, 1 }} box {{ -0.8, 0.8 }}\n  finish {{ emission 1 }} pigment {{ color rgb 1 }} }}\n"
    );
    let e = error(&scene, "dark_csg.pov");
    assert!(
        e.contains("dark_csg.pov:2:") && e.contains("CSG member"),
        "{e}"
    );
    assert!(e.contains("nothing else lights"), "{e}");
    // With a light the same scene loads (the glow left out with a warning).
    let lit = scene.replace(
        CAMERA,
        &format!("{CAMERA}light_source {{ <2, 3, -4> color rgb 1 }}\n"),
    );
    load(&lit, "lit_csg.pov");
}
