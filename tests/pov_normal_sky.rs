//! POV `normal { }` and `sky_sphere` through the reader and the writers (always runs; the
//! comparisons with POV-Ray's renders are `normals_match_povray` and
//! `sky_sphere_matches_povray` in tests/pov_crosscheck.rs).

use spektral::ir::{Bsdf, Emitter, Scene, SpectrumDesc, Texture};
use spektral::pattern::normal::Perturb;
use std::path::PathBuf;

const SCENE: &str = "#declare N_Ripple = normal { ripples 0.7 frequency 3 }\n\
    #declare T_Stone = texture { pigment { color rgb 0.6 } normal { onion 0.8 slope_map { [0 <0, 1>] [1 <1, 0>] } scale 2 } }\n\
    camera { location <0, 1, -5> look_at <0, 1, 0> }\n\
    light_source { <3, 5, -4> color rgb 1 }\n\
    sky_sphere { pigment { gradient y color_map { [0 color rgb <1, 0.8, 0.6>] [1 color rgb <0.1, 0.2, 0.7>] } } }\n\
    sphere { <0, 1, 0>, 1 texture { T_Stone } }\n\
    box { <-3, -0.1, -3>, <3, 0, 3> pigment { color rgb 0.5 } normal { N_Ripple scale 0.5 } }\n\
    sphere { <2, 1, 0>, 0.5 pigment { color rgb 0.5 } normal { bumps bump_size 0.4 no_bump_scale accuracy 0.01 } }\n";

fn load(text: &str, name: &str) -> Scene {
    let dir = std::env::temp_dir().join(format!("spektral-pov-normal-sky-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path: PathBuf = dir.join(name);
    std::fs::write(&path, text).unwrap();
    spektral::load_scene(&path, &[]).unwrap_or_else(|e| panic!("{e}"))
}

/// The pattern normals of the scene's shapes, in order.
fn normals(s: &Scene) -> Vec<(String, Perturb, f64, bool)> {
    s.shapes
        .iter()
        .filter_map(|sh| match sh.bsdf.as_ref()? {
            Bsdf::PatternNormal { normal, nested, .. } => {
                assert!(matches!(**nested, Bsdf::TwoSided { .. }), "{nested:?}");
                Some((
                    normal.pattern.name().to_string(),
                    normal.perturb.clone(),
                    normal.amount,
                    normal.bump_scale,
                ))
            }
            _ => None,
        })
        .collect()
}

fn background(s: &Scene) -> Option<&SpectrumDesc> {
    s.emitters.iter().find_map(|e| match e {
        Emitter::Background { radiance, .. } => Some(radiance),
        _ => None,
    })
}

#[test]
fn normals_and_sky_are_read() {
    let s = load(SCENE, "read.pov");
    let n = normals(&s);
    assert_eq!(n.len(), 3, "{n:?}");
    assert_eq!(n[0].0, "onion");
    assert!(
        matches!(&n[0].1, Perturb::Slope { slope_map, .. } if slope_map.len() == 2),
        "{:?}",
        n[0].1
    );
    assert!((n[0].2 - 0.8).abs() < 1e-12);
    assert_eq!(
        (n[1].0.as_str(), &n[1].1, n[1].2),
        ("ripples", &Perturb::Own, 0.7)
    );
    assert_eq!(n[2].0, "bozo");
    assert_eq!((&n[2].1, n[2].2, n[2].3), (&Perturb::Own, 0.4, false));
    match background(&s) {
        Some(SpectrumDesc::Texture(t)) => {
            assert!(matches!(**t, Texture::Pattern { .. }), "{t:?}")
        }
        other => panic!("the sky is {other:?}"),
    }
    // The sky lights nothing: it is no environment emitter.
    assert!(!s.emitters.iter().any(Emitter::is_environment));
}

#[test]
fn normals_and_sky_are_written_back_to_pov() {
    let s = load(SCENE, "round.pov");
    let dir = std::env::temp_dir().join(format!("spektral-pov-normal-sky-{}", std::process::id()));
    let out = dir.join("written.pov");
    let e = spektral::format::pov::to_pov(&s, &out).unwrap_or_else(|e| panic!("{e}"));
    assert!(
        e.sdl.contains("normal {") && e.sdl.contains("sky_sphere {"),
        "{}",
        e.sdl
    );
    assert!(
        e.sdl.contains("bumps") && e.sdl.contains("slope_map"),
        "{}",
        e.sdl
    );
    let back = load(&e.sdl, "reread.pov");
    let (a, b) = (normals(&s), normals(&back));
    assert_eq!(a.len(), b.len());
    for (x, y) in a.iter().zip(&b) {
        assert_eq!((&x.0, &x.1, x.3), (&y.0, &y.1, y.3));
        assert!((x.2 - y.2).abs() < 1e-9, "{x:?} {y:?}");
    }
    assert!(background(&back).is_some());
}

#[test]
fn mitsuba_gets_the_smooth_surface_and_a_constant_sky_with_notes() {
    let s = load(SCENE, "mitsuba.pov");
    let dir = std::env::temp_dir().join(format!("spektral-pov-normal-sky-{}", std::process::id()));
    let out = dir.join("scene.xml");
    let e = spektral::format::mitsuba::to_mitsuba_xml(&s, &out).unwrap_or_else(|e| panic!("{e}"));
    assert!(!e.xml.contains("pattern_normal"), "{}", e.xml);
    assert!(e.xml.contains("type=\"constant\""), "{}", e.xml);
    let notes = e.notes.join("\n");
    assert!(
        notes.contains("normal { onion }") && notes.contains("sky_sphere"),
        "{notes}"
    );
    // The notes are located in the scene file.
    for what in ["normal {", "sky_sphere"] {
        let n = e.notes.iter().find(|n| n.contains(what)).unwrap();
        assert!(n.contains("mitsuba.pov:"), "{n}");
    }
}
