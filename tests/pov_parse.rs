//! Tests of the POV-Ray front end.
//!
//! - every `tests/corpus/pov/ok/*.pov` must load; `format!("{:#?}", scene)` must equal the
//!   snapshot `*.ir.txt` next to it. Meshes with more than 12 vertices (tessellated
//!   cylinders, planes, ...) are cut to their first 12 vertices and 12 indices in the
//!   snapshot, and a summary line (vertex and triangle counts, bounds) is added for each;
//! - every `tests/corpus/pov/err/*.pov` must fail with exactly the text in `*.err.txt`;
//! - the parser never panics on mutated corpus files (proptest);
//! - unit tests of expressions, transforms and the camera.
//!
//! `UPDATE_SNAPSHOTS=1 cargo test --test pov_parse` (re)writes the expected files. Paths are
//! relative to the crate root (cargo runs tests there), so snapshots are stable.

use glam::{DMat4, DVec3};
use proptest::prelude::*;
use spektral::format::pov::convention::{pov_matrix, pov_rotate, to_right_handed};
use spektral::format::pov::eval::{Num, eval_str};
use spektral::format::pov::{PovOptions, load_file, load_file_with, load_str, load_str_with};
use spektral::ir;
use std::fs;
use std::path::{Path, PathBuf};

const OK_DIR: &str = "tests/corpus/pov/ok";
const ERR_DIR: &str = "tests/corpus/pov/err";
const MESH_SHOWN: usize = 12;

fn update() -> bool {
    std::env::var_os("UPDATE_SNAPSHOTS").is_some_and(|v| v != "0")
}

fn inputs(dir: &str) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{dir}: {e}"))
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "pov"))
        .collect();
    v.sort();
    v
}

fn check(expected: &Path, got: &str, failures: &mut Vec<String>) {
    if update() {
        fs::write(expected, got).unwrap();
        return;
    }
    match fs::read_to_string(expected) {
        Ok(want) if want == got => {}
        Ok(want) => failures.push(format!(
            "{}: output differs\n--- expected\n{want}\n--- got\n{got}\n",
            expected.display()
        )),
        Err(_) => failures.push(format!(
            "{}: missing (run with UPDATE_SNAPSHOTS=1)\n--- got\n{got}\n",
            expected.display()
        )),
    }
}

/// The snapshot text: the scene's Debug form with large meshes cut, then their summaries.
fn snapshot(scene: &ir::Scene) -> String {
    let mut s = scene.clone();
    let mut summary = String::new();
    for (k, shape) in s.shapes.iter_mut().enumerate() {
        if let ir::ShapeKind::Mesh(m) = &mut shape.kind {
            if m.positions.len() > MESH_SHOWN {
                let (lo, hi) = m.positions.iter().fold(
                    (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
                    |(lo, hi), p| (lo.min(*p), hi.max(*p)),
                );
                summary += &format!(
                    "shape {k}: mesh of {} vertices, {} normals, {} triangles, bounds [{:.6}, {:.6}, {:.6}] .. [{:.6}, {:.6}, {:.6}] (cut to {MESH_SHOWN} in the snapshot)\n",
                    m.positions.len(),
                    m.normals.len(),
                    m.indices.len() / 3,
                    lo.x,
                    lo.y,
                    lo.z,
                    hi.x,
                    hi.y,
                    hi.z
                );
                m.positions.truncate(MESH_SHOWN);
                m.normals.truncate(MESH_SHOWN);
                m.indices.truncate(MESH_SHOWN);
            }
        }
    }
    format!("{s:#?}\n{summary}")
}

#[test]
fn ok_corpus() {
    let mut failures = Vec::new();
    let files = inputs(OK_DIR);
    assert!(!files.is_empty());
    for f in files {
        match load_file(&f, &[]) {
            Ok(scene) => check(
                &f.with_extension("ir.txt"),
                &snapshot(&scene),
                &mut failures,
            ),
            Err(d) => failures.push(format!("{}: should load, failed with\n{d}\n", f.display())),
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn err_corpus() {
    let mut failures = Vec::new();
    let files = inputs(ERR_DIR);
    assert!(!files.is_empty());
    for f in files {
        match load_file(&f, &[]) {
            Ok(_) => failures.push(format!("{}: should fail, loaded", f.display())),
            Err(d) => check(
                &f.with_extension("err.txt"),
                &format!("{d}\n"),
                &mut failures,
            ),
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn skip_unsupported_turns_errors_into_warnings() {
    let opts = PovOptions {
        skip_unsupported: true,
        ..PovOptions::default()
    };
    for name in ["unsupported-object"] {
        let path = PathBuf::from(format!("{ERR_DIR}/{name}.pov"));
        let loaded = load_file_with(&path, &[], &opts)
            .unwrap_or_else(|d| panic!("{name}: should load with skip_unsupported:\n{d}"));
        assert!(
            loaded.warnings.iter().any(|w| w.message.contains("not")),
            "{name}: no warning in {:?}",
            loaded.warnings
        );
    }
    let loaded = load_file_with(
        Path::new(&format!("{ERR_DIR}/unsupported-object.pov")),
        &[],
        &opts,
    )
    .unwrap();
    assert_eq!(
        loaded.scene.shapes.len(),
        1,
        "the julia_fractal is left out, the sphere kept"
    );
}

// ---- mutation: the parser never panics ------------------------------------------------

fn corpus_texts() -> Vec<(PathBuf, String)> {
    inputs(OK_DIR)
        .into_iter()
        .chain(inputs(ERR_DIR))
        .map(|p| {
            let t = fs::read_to_string(&p).unwrap();
            (p, t)
        })
        .collect()
}

#[derive(Clone, Debug)]
enum Edit {
    Flip(usize, u8),
    Insert(usize, u8),
    Delete(usize, usize),
}

fn edit() -> impl Strategy<Value = Edit> {
    let interesting = prop::sample::select(b"{}<>(),;#\"/*-+.0123456789xyz \n".to_vec());
    prop_oneof![
        (any::<usize>(), any::<u8>()).prop_map(|(i, b)| Edit::Flip(i, b)),
        (any::<usize>(), interesting).prop_map(|(i, b)| Edit::Insert(i, b)),
        (any::<usize>(), 1usize..8).prop_map(|(i, n)| Edit::Delete(i, n)),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]
    #[test]
    fn parser_never_panics(which in any::<usize>(), edits in prop::collection::vec(edit(), 1..6)) {
        let texts = corpus_texts();
        let (path, text) = &texts[which % texts.len()];
        let mut bytes = text.clone().into_bytes();
        for e in edits {
            let n = bytes.len().max(1);
            match e {
                Edit::Flip(i, b) => { if !bytes.is_empty() { bytes[i % n] ^= b | 1; } }
                Edit::Insert(i, b) => bytes.insert(i % (bytes.len() + 1), b),
                Edit::Delete(i, k) => {
                    if !bytes.is_empty() {
                        let s = i % n;
                        let e = (s + k).min(bytes.len());
                        bytes.drain(s..e);
                    }
                }
            }
        }
        let mutated = String::from_utf8_lossy(&bytes).into_owned();
        let _ = load_str(&mutated, path, &[]);
    }
}

// ---- expressions ----------------------------------------------------------------------

fn f(text: &str) -> f64 {
    match eval_str(text).unwrap_or_else(|d| panic!("{text}: {d}")) {
        Num::F(v) => v,
        v => panic!("{text}: expected a float, got {v:?}"),
    }
}

fn v(text: &str) -> Vec<f64> {
    match eval_str(text).unwrap_or_else(|d| panic!("{text}: {d}")) {
        Num::V(v) => v,
        x => panic!("{text}: expected a vector, got {x:?}"),
    }
}

#[test]
fn expressions() {
    assert_eq!(f("1 + 2 * 3"), 7.0);
    assert_eq!(f("(1 + 2) * 3"), 9.0);
    assert_eq!(f("-2 * -3"), 6.0);
    assert_eq!(f("10 / 4 - 1"), 1.5);
    assert_eq!(f("sqrt(16) + abs(-1) + pow(2, 3)"), 13.0);
    assert!((f("sin(pi / 2)") - 1.0).abs() < 1e-12);
    assert!((f("cos(radians(180))") + 1.0).abs() < 1e-12);
    assert!((f("degrees(pi)") - 180.0).abs() < 1e-12);
    assert!((f("tan(pi / 4)") - 1.0).abs() < 1e-12);
    assert_eq!(f("min(3, 1, 2) + max(3, 1, 2)"), 4.0);
    assert_eq!(f("1e2 + .5"), 100.5);
    assert_eq!(v("<1, 2, 3> * 2"), vec![2.0, 4.0, 6.0]);
    assert_eq!(v("x + y * 2 - z"), vec![1.0, 2.0, -1.0]);
    // float-to-vector promotion
    assert_eq!(v("<1, 2, 3> + 1"), vec![2.0, 3.0, 4.0]);
    assert_eq!(v("2 - <1, 1, 1>"), vec![1.0, 1.0, 1.0]);
    assert_eq!(f("<4, 5, 6>.y"), 5.0);
    // colours: rgb pads filter/transmit with 0; a bare float fills all five components
    assert_eq!(v("rgb <1, 0.5, 0>"), vec![1.0, 0.5, 0.0, 0.0, 0.0]);
    assert_eq!(v("rgbt <1, 1, 1, 0.5>"), vec![1.0, 1.0, 1.0, 0.0, 0.5]);
    assert_eq!(v("color 1"), vec![1.0; 5]);
    assert_eq!(v("color Gray50"), vec![0.5, 0.5, 0.5, 0.0, 0.0]);
    assert_eq!(v("color red 1 green 0.5"), vec![1.0, 0.5, 0.0, 0.0, 0.0]);
    assert_eq!(v("White * 0.5"), vec![0.5, 0.5, 0.5, 0.0, 0.0]);
    // errors
    assert!(eval_str("1 / 0").is_err());
    assert!(eval_str("sqrt(-1)").is_err());
    let d = eval_str("pow(1)").unwrap_err();
    assert!(
        d.message.contains("`pow` takes 2 arguments, found 1"),
        "{}",
        d.message
    );
    let d = eval_str("Nope + 1").unwrap_err();
    assert!(
        d.message.contains("undefined identifier `Nope`"),
        "{}",
        d.message
    );
}

// ---- transforms -----------------------------------------------------------------------

fn close(a: DVec3, b: DVec3) -> bool {
    (a - b).length() < 1e-12
}

fn fv(v: DVec3) -> DVec3 {
    DVec3::new(v.x, v.y, -v.z)
}

#[test]
fn rotate_order_and_sense() {
    // In POV terms: rotate z*90 sends +x to +y; rotate y*90 sends +x to -z.
    assert!(close(
        pov_rotate(DVec3::new(0.0, 0.0, 90.0)).transform_vector3(DVec3::X),
        DVec3::Y
    ));
    assert!(close(
        pov_rotate(DVec3::new(0.0, 90.0, 0.0)).transform_vector3(DVec3::X),
        DVec3::NEG_Z
    ));
    assert!(close(
        pov_rotate(DVec3::new(90.0, 0.0, 0.0)).transform_vector3(DVec3::Y),
        DVec3::Z
    ));
    // x first, then y, then z: <90, 90, 0> sends +y to +z (by x), then to -x... (by y).
    let r = pov_rotate(DVec3::new(90.0, 90.0, 0.0));
    let by_steps = pov_rotate(DVec3::new(0.0, 90.0, 0.0)) * pov_rotate(DVec3::new(90.0, 0.0, 0.0));
    assert!(r.abs_diff_eq(by_steps, 1e-12));
    assert!(close(r.transform_vector3(DVec3::Y), DVec3::X));
    // The right-handed version maps flipped vectors to flipped images, with x and y angles
    // negated and z kept.
    for deg in [DVec3::new(30.0, -50.0, 70.0), DVec3::new(0.0, 90.0, 0.0)] {
        let m = to_right_handed(pov_rotate(deg));
        for p in [DVec3::X, DVec3::Y, DVec3::Z, DVec3::new(1.0, -2.0, 3.0)] {
            assert!(close(
                m.transform_vector3(fv(p)),
                fv(pov_rotate(deg).transform_vector3(p))
            ));
        }
        let negated = DMat4::from_rotation_z(deg.z.to_radians())
            * DMat4::from_rotation_y(-deg.y.to_radians())
            * DMat4::from_rotation_x(-deg.x.to_radians());
        assert!(m.abs_diff_eq(negated, 1e-12));
        assert!(m.determinant() > 0.0);
    }
}

#[test]
fn matrix_is_row_form() {
    // x' = a·x + d·y + g·z + j, y' = b·x + e·y + h·z + k, z' = c·x + f·y + i·z + l
    let m = pov_matrix(&[
        1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0,
    ]);
    let p = m.transform_point3(DVec3::new(1.0, 0.0, 0.0));
    assert!(close(p, DVec3::new(1.0 + 10.0, 2.0 + 11.0, 3.0 + 12.0)));
    let p = m.transform_point3(DVec3::new(0.0, 1.0, 0.0));
    assert!(close(p, DVec3::new(4.0 + 10.0, 5.0 + 11.0, 6.0 + 12.0)));
    // The same through the parser: a shear matrix on a sphere.
    let scene = load_str(
        "camera { location -5*z look_at 0 } sphere { 0, 1 matrix <1,0,0, 2,1,0, 0,0,1, 0,0,3> pigment { rgb 1 } }",
        Path::new("matrix.pov"),
        &[],
    )
    .unwrap();
    let tw = scene.shapes[0].to_world;
    // POV: (0,1,0) → (2,1,3); right-handed: (0,1,-0) → (2,1,-3).
    assert!(close(
        tw.transform_point3(DVec3::Y),
        DVec3::new(2.0, 1.0, -3.0)
    ));
}

// ---- camera ---------------------------------------------------------------------------

/// The camera-space position of a POV point (Mitsuba's frame: +x is the image's left).
fn to_camera(scene: &ir::Scene, pov: DVec3) -> DVec3 {
    scene.sensor.to_world.inverse().transform_point3(fv(pov))
}

#[test]
fn camera_centre_ray_goes_to_look_at() {
    let scene = load_str(
        "camera { location <3, 2, -5> look_at <1, 0.5, 2> angle 50 }",
        Path::new("cam.pov"),
        &[],
    )
    .unwrap();
    let c = to_camera(&scene, DVec3::new(1.0, 0.5, 2.0));
    assert!(c.z > 0.0 && c.x.abs() < 1e-9 && c.y.abs() < 1e-9, "{c:?}");
    let ir::SensorKind::Perspective { fov_x, .. } = scene.sensor.kind else {
        panic!("not a perspective sensor")
    };
    assert!((fov_x - 50.0).abs() < 1e-9, "{fov_x}");
    assert_eq!(
        (scene.sensor.film.width, scene.sensor.film.height),
        (320, 240)
    );
    assert!((scene.sensor.to_world.determinant() - 1.0).abs() < 1e-9);
}

#[test]
fn camera_pov_right_is_image_right() {
    let scene = load_str(
        "camera { location <0, 0, -5> look_at 0 }",
        Path::new("cam.pov"),
        &[],
    )
    .unwrap();
    // A point at POV +x appears on the image's right, i.e. at camera-space -x (Mitsuba).
    let c = to_camera(&scene, DVec3::new(1.0, 0.0, 0.0));
    assert!(c.x < 0.0 && c.y.abs() < 1e-9, "{c:?}");
    // Up stays up.
    let c = to_camera(&scene, DVec3::new(0.0, 1.0, 0.0));
    assert!(c.y > 0.0, "{c:?}");
    // The default fov: 2·atan(1.33/2 / 1).
    let ir::SensorKind::Perspective { fov_x, .. } = scene.sensor.kind else {
        panic!("not a perspective sensor")
    };
    assert!((fov_x - 2.0 * (0.665f64).atan().to_degrees()).abs() < 1e-9);
}

#[test]
fn camera_default_and_defines() {
    let defines = [
        ("width".to_string(), "64".to_string()),
        ("height".to_string(), "48".to_string()),
    ];
    let scene = load_str(
        "sphere { z*5, 1 pigment { rgb 1 } }",
        Path::new("d.pov"),
        &defines,
    )
    .unwrap();
    assert_eq!(
        (scene.sensor.film.width, scene.sensor.film.height),
        (64, 48)
    );
    // The default camera looks along POV +z: the sphere at z = 5 is straight ahead.
    let c = to_camera(&scene, DVec3::new(0.0, 0.0, 5.0));
    assert!(c.z > 0.0 && c.x.abs() < 1e-12, "{c:?}");
}

#[test]
fn point_light_matches_pov_brightness_at_look_at() {
    let scene = load_str(
        "camera { location <0,0,-5> look_at 0 } light_source { <0, 3, -4> color rgb <1, 0.5, 0.25> }",
        Path::new("l.pov"),
        &[],
    )
    .unwrap();
    let ir::Emitter::Point {
        position,
        intensity,
        ..
    } = &scene.emitters[0]
    else {
        panic!()
    };
    assert!(close(*position, DVec3::new(0.0, 3.0, 4.0)));
    let ir::SpectrumDesc::Rgb(i) = intensity else {
        panic!()
    };
    let k = std::f64::consts::PI * 25.0;
    assert!(
        (i[0] - k).abs() < 1e-9 && (i[1] - 0.5 * k).abs() < 1e-9 && (i[2] - 0.25 * k).abs() < 1e-9
    );
}

#[test]
fn array_element_set_from_an_array_element_before_the_next_directive() {
    // html_gen.inc's pattern: `#local A[H]=Data[I]` followed by directives that use A.
    // Reading past `Data[I]` must not run `#local K=K+1` (and the loop's #end) before A[H] is set.
    let scene = load_str(
        "#macro M(Data, N)
           #local A = array[N]
           #local K = 0;
           #while (K < N)
             #local A[K]=Data[N-1-K]
             #local K = K + 1;
           #end
           #local K = 0;
           #while (K < N)
             sphere { <A[K], 0, 0>, 0.25 pigment { rgb 1 } }
             #local K = K + 1;
           #end
         #end
         #declare D = array[3] {1, 2, 3}
         M(D, 3)
         camera { location <0,0,-5> look_at 0 }",
        Path::new("a.pov"),
        &[],
    )
    .unwrap();
    let xs: Vec<f64> = scene
        .shapes
        .iter()
        .map(|s| match &s.kind {
            ir::ShapeKind::Sphere => s.to_world.w_axis.x,
            k => panic!("{k:?}"),
        })
        .collect();
    assert_eq!(xs, vec![3.0, 2.0, 1.0]);
}

#[test]
fn fog_is_povray_fog_and_media_homogeneous_media() {
    let scene = load_str(
        "camera { location <0,0,-5> look_at 0 }
         fog { distance 4 color rgb <0.5, 0.25, 0> }
         #declare M = media { absorption 0.5 scattering { 1, rgb <1.5, 0, 0> } }
         sphere { 0, 1 hollow pigment { rgbt 1 } interior { media { M } } }",
        Path::new("f.pov"),
        &[],
    )
    .unwrap();
    assert!(matches!(scene.integrator, ir::Integrator::VolPath { .. }));
    // The fog is POV-Ray's blend along camera rays, not a medium around the camera.
    assert!(scene.sensor.medium.is_none());
    let fog = scene
        .emitters
        .iter()
        .find_map(|e| match e {
            ir::Emitter::PovFog { fog, .. } => Some(fog),
            _ => None,
        })
        .expect("the fog");
    assert_eq!(fog.colour, [0.5, 0.25, 0.0]);
    assert_eq!(fog.distance, 4.0);
    assert_eq!(fog.kind, ir::FogKind::Constant);
    let inside = scene.shapes[0]
        .media
        .interior
        .as_ref()
        .expect("interior media");
    // σt = absorption + scattering = <2, 0.5, 0.5>, as an RGB within [0, 1] (which bind
    // upsamples) times scale; albedo = scattering / σt.
    assert_eq!(
        inside.sigma_t,
        ir::Volume::Value(ir::SpectrumDesc::Rgb([1.0, 0.25, 0.25]))
    );
    assert_eq!(inside.scale, 2.0);
    assert_eq!(
        inside.albedo,
        ir::Volume::Value(ir::SpectrumDesc::Rgb([0.75, 0.0, 0.0]))
    );
    assert!(scene.shapes[0].media.exterior.is_none());
}

#[test]
fn a_flat_box_is_a_thin_slab_with_a_warning() {
    // screen.inc's screen plane: box { <0,0,0>, <1,1,0> } is a visible rectangle in POV-Ray.
    let l = load_str_with(
        "camera { location <0.5,0.5,-3> look_at <0.5,0.5,0> }
         box { <0,0,0>, <1,1,0> pigment { rgb 1 } }",
        Path::new("b.pov"),
        &[],
        &PovOptions::default(),
    )
    .unwrap();
    assert_eq!(l.scene.shapes.len(), 1);
    let m = l.scene.shapes[0].to_world;
    // The cube is placed with its full x and y extent and a thickness far below either.
    let (sx, sz) = (m.x_axis.length(), m.z_axis.length());
    assert!(sx > 0.4 && sz > 0.0 && sz < 1e-5 * sx, "{m:?}");
    assert!(
        l.warnings
            .iter()
            .any(|w| w.to_string().contains("zero thickness")),
        "{:?}",
        l.warnings
    );
    // Two flat axes stay an error.
    assert!(load_str("box { <0,0,0>, <1,0,0> }", Path::new("b.pov"), &[]).is_err());
}

/// The pattern texture of a scene's `i`-th shape (through the two-sided wrapper).
fn pattern_of(scene: &ir::Scene, i: usize) -> (DMat4, Vec<(f64, ir::SpectrumDesc)>) {
    let mut b = scene.shapes[i].bsdf.as_ref().expect("a bsdf");
    if let ir::Bsdf::TwoSided { front, .. } = b {
        b = front;
    }
    let ir::Bsdf::Diffuse {
        reflectance: ir::SpectrumDesc::Texture(t),
    } = b
    else {
        panic!("not a textured diffuse: {b:?}");
    };
    let ir::Texture::Pattern {
        to_pattern, map, ..
    } = &**t
    else {
        panic!("not a pattern: {t:?}");
    };
    (*to_pattern, map.clone())
}

/// A pattern sits where POV-Ray puts it: the pigment's own transforms, then the object's
/// written after the texture (not those before it), a union's texture moved with the union,
/// all in POV's left-handed pattern space (the IR world's z negated).
#[test]
fn patterns_follow_the_transforms_written_after_them() {
    let scene = load_str(
        "camera { location <0,0,-9> look_at 0 }
         sphere { 0, 1 translate <5, 0, 0> pigment { checker rgb <1,0,0>, rgb <0,0,1> scale 2 } translate <0, 3, 0> finish { diffuse 0.5 } }
         union { sphere { 0, 1 } sphere { <2,0,0>, 1 } pigment { gradient y color_map { [0 rgb 0] [1 rgb 1] } } rotate <0, 0, 90> }",
        Path::new("p.pov"),
        &[],
    )
    .unwrap();
    let (m, map) = pattern_of(&scene, 0);
    // IR (x, y, z) → POV (x, y, −z) → undo translate <0,3,0> → undo scale 2.
    let want = DMat4::from_scale(DVec3::splat(0.5))
        * DMat4::from_translation(DVec3::new(0.0, -3.0, 0.0))
        * DMat4::from_scale(DVec3::new(1.0, 1.0, -1.0));
    assert!(m.abs_diff_eq(want, 1e-12), "{m:?}");
    // Checker colours at 0 and 1, times diffuse 0.5.
    assert_eq!(map.len(), 2);
    assert_eq!(map[0], (0.0, ir::SpectrumDesc::Rgb([0.5, 0.0, 0.0])));
    assert_eq!(map[1], (1.0, ir::SpectrumDesc::Rgb([0.0, 0.0, 0.5])));
    // Both union members carry the union's pattern, turned with it: the IR point (0, 1, 0)
    // is POV (0, 1, 0), which the inverse of rotate z 90° takes to (1, 0, 0).
    for i in [1, 2] {
        let (m, map) = pattern_of(&scene, i);
        let q = m.transform_point3(DVec3::new(0.0, 1.0, 0.0));
        assert!(q.abs_diff_eq(DVec3::new(1.0, 0.0, 0.0), 1e-12), "{q}");
        // POV's default diffuse 0.6 scales the map's white.
        assert_eq!(map[1], (1.0, ir::SpectrumDesc::Rgb([0.6, 0.6, 0.6])));
    }
}

/// A texture_map blends the textures' pigments (the finish is the first texture's); a
/// pattern spektral does not evaluate keeps its map's average colour with a warning.
#[test]
fn texture_maps_blend_pigments_and_unknown_patterns_average() {
    let l = load_str_with(
        "camera { location <0,0,-9> look_at 0 }
         plane { y, -1 texture { gradient x texture_map { [0 pigment { rgb <1,0,0> } finish { diffuse 1 }] [1 pigment { rgb <0,1,0> }] } } }
         sphere { 0, 1 pigment { pavement color_map { [0 rgb 0] [1 rgb 1] } } }",
        Path::new("t.pov"),
        &[],
        &PovOptions::default(),
    )
    .unwrap();
    let (_, map) = pattern_of(&l.scene, 0);
    assert_eq!(
        map,
        vec![
            (0.0, ir::SpectrumDesc::Rgb([1.0, 0.0, 0.0])),
            (1.0, ir::SpectrumDesc::Rgb([0.0, 1.0, 0.0]))
        ]
    );
    let mut b = l.scene.shapes[1].bsdf.as_ref().unwrap();
    if let ir::Bsdf::TwoSided { front, .. } = b {
        b = front;
    }
    assert_eq!(
        *b,
        ir::Bsdf::Diffuse {
            reflectance: ir::SpectrumDesc::Rgb([0.3, 0.3, 0.3])
        }
    );
    let w: Vec<String> = l.warnings.iter().map(|w| w.to_string()).collect();
    assert!(
        w.iter()
            .any(|w| w.contains("`pavement` is rendered as its average colour")),
        "{w:?}"
    );
    assert!(
        w.iter()
            .any(|w| w.contains("finishes are the first texture's")),
        "{w:?}"
    );
}

/// The POV writer writes a pattern back: read again, the same pattern, map and placement.
#[test]
fn patterns_round_trip_through_the_pov_writer() {
    let src = "camera { location <0,0,-9> look_at 0 }
         sphere { 0, 1 pigment { marble turbulence 0.6 octaves 4 frequency 2 color_map { [0 rgb <1,0,0>] [0.5 rgb <0,1,0>] [1 rgb 0] } scale 0.5 rotate <10, 20, 30> } translate <1, 2, 3> }
         sphere { <3,0,0>, 1 pigment { brick rgb <0.2,0.2,0.2>, rgb <0.8,0.2,0.1> brick_size <1, 0.5, 0.7> mortar 0.05 } }
         sphere { <-3,0,0>, 1 pigment { gradient y pigment_map { [0 checker rgb 1, rgb 0 scale 0.1] [1 rgb <0,0,1>] } } }";
    let scene = load_str(src, Path::new("r.pov"), &[]).unwrap();
    let out = std::env::temp_dir().join(format!("spektral-pattern-rt-{}.pov", std::process::id()));
    let sdl = spektral::format::pov::to_pov(&scene, &out).unwrap().sdl;
    let back = load_str(&sdl, &out, &[]).unwrap_or_else(|e| panic!("{e}\n{sdl}"));
    for i in 0..3 {
        let get = |s: &ir::Scene| {
            let mut b = s.shapes[i].bsdf.clone().unwrap();
            if let ir::Bsdf::TwoSided { front, .. } = b {
                b = *front;
            }
            b
        };
        let (a, b) = (get(&scene), get(&back));
        let (ir::Bsdf::Diffuse { reflectance: ra }, ir::Bsdf::Diffuse { reflectance: rb }) =
            (&a, &b)
        else {
            panic!("{a:?} / {b:?}");
        };
        let (ir::SpectrumDesc::Texture(ta), ir::SpectrumDesc::Texture(tb)) = (ra, rb) else {
            panic!("{ra:?} / {rb:?}");
        };
        let (
            ir::Texture::Pattern {
                pattern: pa,
                to_pattern: ma,
                map: mapa,
                ..
            },
            ir::Texture::Pattern {
                pattern: pb,
                to_pattern: mb,
                map: mapb,
                ..
            },
        ) = (&**ta, &**tb)
        else {
            panic!("not patterns");
        };
        assert_eq!(pa, pb, "shape {i}");
        assert!(ma.abs_diff_eq(*mb, 1e-9), "shape {i}: {ma:?} vs {mb:?}");
        assert_eq!(mapa.len(), mapb.len(), "shape {i}");
        for ((va, da), (vb, db)) in mapa.iter().zip(mapb) {
            assert_eq!(va, vb);
            match (da, db) {
                (ir::SpectrumDesc::Rgb(x), ir::SpectrumDesc::Rgb(y)) => {
                    assert!((0..3).all(|k| (x[k] - y[k]).abs() < 1e-9), "{x:?} vs {y:?}")
                }
                (ir::SpectrumDesc::Texture(x), ir::SpectrumDesc::Texture(y)) => {
                    let (
                        ir::Texture::Pattern { to_pattern: x, .. },
                        ir::Texture::Pattern { to_pattern: y, .. },
                    ) = (&**x, &**y)
                    else {
                        panic!("nested entries are not patterns");
                    };
                    assert!(x.abs_diff_eq(*y, 1e-9), "nested: {x:?} vs {y:?}");
                }
                other => panic!("entries differ: {other:?}"),
            }
        }
    }
}

// ---- user functions and isosurfaces ---------------------------------------------------

/// A declared function called while the scene is read (`grammar/function.rs` compiles it
/// where it is declared): parameters, a declared constant read then, select, min/max, a
/// call of another function, `?:`, and a value out of the function's domain (an error).
#[test]
fn functions_compile_and_evaluate_where_called() {
    let scene = load_str(
        "#declare K = 2;\n\
         #declare G = function(a, b) { select(a - 1, 10, 20) + max(a, b, 3) }\n\
         #declare F = function(a, b) { a*b + K + G(a, b) + (a > b ? 100 : 0) }\n\
         #declare K = 1000;\n\
         #declare R = F(2, 3) / 100;\n\
         camera { location -5*z look_at 0 } sphere { 0, R pigment { rgb 1 } }",
        Path::new("function.pov"),
        &[],
    )
    .unwrap();
    // F(2, 3) = 6 + 2 + (20 + 3) + 0 = 31: K is the value when F was declared.
    let r = scene.shapes[0]
        .to_world
        .transform_vector3(DVec3::X)
        .length();
    assert!((r - 0.31).abs() < 1e-12, "{r}");
    let err = load_str(
        "#declare F = function { ln(x) }\n#declare A = F(0, 0, 0);",
        Path::new("domain.pov"),
        &[],
    )
    .unwrap_err();
    assert!(err.to_string().contains("domain.pov:"), "{err}");
}

/// An isosurface lowers to the IR's function surface with POV-Ray's defaults and its
/// container as a clip; functions.inc's f_sphere reads its radius argument.
#[test]
fn isosurface_lowers_with_povray_defaults() {
    let scene = load_str(
        "#declare f_sphere = function { internal(61) }\n\
         camera { location -5*z look_at 0 }\n\
         isosurface { function { f_sphere(x, y, z, 0.8) } contained_by { sphere { 0, 1 } } pigment { rgb 1 } }",
        Path::new("iso.pov"),
        &[],
    )
    .unwrap();
    let ir::ShapeKind::Implicit(imp) = &scene.shapes[0].kind else {
        panic!("not implicit: {:?}", scene.shapes[0].kind)
    };
    let ir::ImplicitSurface::Function {
        function,
        threshold,
        max_gradient,
        accuracy,
        container,
        open,
    } = &imp.surface
    else {
        panic!("not a function surface")
    };
    assert_eq!(
        (*threshold, *max_gradient, *accuracy, *open),
        (0.0, 1.1, 0.001, false)
    );
    assert_eq!(container.kind, ir::ClipKind::Sphere);
    assert_eq!(imp.clips.len(), 1);
    assert!((function.at(DVec3::new(0.0, 0.5, 0.0)) + 0.3).abs() < 1e-12);
}

/// Forms POV-Ray accepts that spektral once refused, each checked by what it lowers to.
#[test]
fn language_forms_povray_accepts() {
    let load = |text: &str| {
        load_str(text, Path::new("forms.pov"), &[]).unwrap_or_else(|d| panic!("{text}: {d}"))
    };
    const CAM: &str = "camera { location -5*z look_at 0 }\n";
    // A trailing comma in a vector; a colour given by its components without `color`.
    assert_eq!(v("<0.2, 0.1, 0.5,>"), vec![0.2, 0.1, 0.5]);
    assert_eq!(v("red 1 green 0.5"), vec![1.0, 0.5, 0.0, 0.0, 0.0]);
    let s = load(&format!(
        "{CAM}sphere {{ 0, 1 pigment {{ red 0.75 green 0.5 blue 0.25 }} finish {{ diffuse 1 }} }}"
    ));
    let ir::Bsdf::TwoSided { front, .. } = s.shapes[0].bsdf.as_ref().unwrap() else {
        panic!("{:?}", s.shapes[0].bsdf)
    };
    assert!(
        format!("{front:?}").contains("0.75, 0.5, 0.25"),
        "{front:?}"
    );
    // A fog's colour among its properties, without `color`.
    let s = load(&format!(
        "{CAM}#declare Wheat = rgb <0.96, 0.87, 0.7>; fog {{ distance 200 Wheat*.5 }} sphere {{ 0, 1 pigment {{ rgb 1 }} }}"
    ));
    assert!(s.emitters.iter().any(|e| matches!(
        e,
        ir::Emitter::PovFog { fog, .. } if fog.colour == [0.48, 0.435, 0.35] && fog.distance == 200.0
    )));
    // `#default`'s finish reaches objects that only give a pigment (ambient 1: a glow).
    let s = load(&format!(
        "{CAM}#default {{ finish {{ ambient 1 diffuse 0 }} }} sphere {{ 0, 1 pigment {{ rgb 1 }} }}"
    ));
    assert!(s.shapes[0].emitter.is_some());
    let s = load(&format!("{CAM}sphere {{ 0, 1 pigment {{ rgb 1 }} }}"));
    assert!(s.shapes[0].emitter.is_none());
    // A glowing sphere around the camera (a sky made of an object) glows inward.
    let s = load(&format!(
        "{CAM}sphere {{ 0, 100 pigment {{ rgb 1 }} finish {{ emission 1 }} }} sphere {{ 0, 1 pigment {{ rgb 1 }} finish {{ emission 1 }} }}"
    ));
    assert!(s.shapes[0].flip_normals && !s.shapes[1].flip_normals);
    // A sky along the view keeps the given right vector, as POV-Ray does: looking down
    // with the default right (x), the image's right is +x.
    let s = load("camera { location 6*y look_at 0 } sphere { 0, 1 pigment { rgb 1 } }");
    let left = s.sensor.to_world.col(0).truncate().normalize();
    assert!(
        (left - DVec3::new(-1.0, 0.0, 0.0)).length() < 1e-9,
        "{left}"
    );
    // Spotlight angles act through their cosine: falloff −90 is 90.
    let a = load(&format!(
        "{CAM}light_source {{ 0, 1 spotlight point_at z radius 30 falloff -90 }} sphere {{ 0, 1 pigment {{ rgb 1 }} }}"
    ));
    let b = load(&format!(
        "{CAM}light_source {{ 0, 1 spotlight point_at z radius 30 falloff 90 }} sphere {{ 0, 1 pigment {{ rgb 1 }} }}"
    ));
    assert_eq!(format!("{:?}", a.emitters), format!("{:?}", b.emitters));
}

/// Array initialisers take values without commas between them, as POV-Ray does.
#[test]
fn array_values_without_commas() {
    let s = load_str(
        "#declare A = array[4] { \"a\" \"bc\", \"d\" \"e\" }\n#declare B = array[3] { <1, 2> <3, 4>, <5, 6> }\n\
         #if (strlen(A[1]) != 2 | B[1].x != 3 | B[2].y != 6) #error \"wrong values\" #end\n\
         camera { location -5*z look_at 0 } sphere { 0, 1 pigment { rgb 1 } }",
        Path::new("arrays.pov"),
        &[],
    );
    assert!(s.is_ok(), "{}", s.unwrap_err());
}

/// A directive's condition inside a prism's list of points compares with `<`.
#[test]
fn directive_condition_inside_a_point_list() {
    let s = load_str(
        "camera { location -5*z look_at 0 }\n\
         prism { linear_sweep linear_spline 0, 1, 4,\n\
           #declare J = 0; #while (J<4) <cos(J*pi/2), sin(J*pi/2)> #declare J = J + 1; #end\n\
           pigment { rgb 1 } }",
        Path::new("prism-while.pov"),
        &[],
    );
    assert!(s.is_ok(), "{}", s.unwrap_err());
}
