//! The Mitsuba emitter (`format::mitsuba`): parse → emit → parse gives back the same IR.
//!
//! - every scene in `scenes/*.xml`, `scenes/golden/*.xml` and `tests/corpus/mitsuba/ok/*.xml`
//!   round-trips exactly (f64 for f64, spans aside; mesh paths compared canonicalised;
//!   matrix zeros compared without their sign, since `-0.0 == 0.0` and Mitsuba's composition
//!   with an identity turns −0 into +0);
//! - an inline `ShapeKind::Mesh` becomes an OBJ file that reads back as the same triangles;
//! - a catalogue glass becomes its n(λ_d), with a note;
//! - what Mitsuba cannot express is a located error;
//! - (ignored, needs Mitsuba 3 in /work/venv or .venv) Mitsuba loads every emitted golden scene.

use glam::{DMat4, DVec3};
use spektral::diag::Span;
use spektral::format::mitsuba::{Emitted, to_mitsuba_xml};
use spektral::format::mitsuba::{load_file, load_str};
use spektral::ir::visit::ItemMut;
use spektral::ir::{
    Bsdf, ConductorIor, Emitter, InlineMesh, Ior, Scene, Shape, ShapeKind, SpectrumDesc,
};
use std::fs;
use std::path::{Path, PathBuf};

fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("spektral-convert-{}-{name}", std::process::id()));
    let _ = fs::remove_dir_all(&d);
    fs::create_dir_all(&d).unwrap();
    d
}

fn inputs(dir: &str) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{dir}: {e}"))
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "xml"))
        .collect();
    v.sort();
    v
}

/// `name=value` lines of a `*.defines` file beside a corpus input (as in mitsuba_parse.rs).
fn defines_for(xml: &Path) -> Vec<(String, String)> {
    let Ok(text) = fs::read_to_string(xml.with_extension("defines")) else {
        return Vec::new();
    };
    text.lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .filter_map(|l| l.split_once('='))
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect()
}

fn unsigned_zeros(m: DMat4) -> DMat4 {
    DMat4::from_cols_array(&m.to_cols_array().map(|x| x + 0.0))
}

/// Glasses as their n_d, fluorescent BSDFs as what the writer makes of them, texture spans
/// and image paths (canonicalised), wherever they sit.
fn normalise_bsdf(b: &mut Bsdf) {
    b.visit_mut(&mut |item| match item {
        ItemMut::Bsdf(b) => match b {
            Bsdf::Dielectric {
                int_ior, ext_ior, ..
            }
            | Bsdf::RoughDielectric {
                int_ior, ext_ior, ..
            }
            | Bsdf::ThinDielectric {
                int_ior, ext_ior, ..
            } => {
                for ior in [int_ior, ext_ior] {
                    if let Ior::Glass(g) = ior {
                        *ior = Ior::Value(spektral::spectral::glass::schott(g).unwrap().n_d());
                    }
                }
            }
            // Mitsuba has no re-radiation: the emitter writes a fluorescent BSDF as a diffuse
            // one with its diagonal reflectance (documented approximation).
            Bsdf::Fluorescent(f) => {
                let reflectance =
                    spektral::format::fluorescence_diagonal(f, &Span::synthetic("test"))
                        .expect("the BFC file reads");
                *b = Bsdf::Diffuse { reflectance };
            }
            _ => {}
        },
        ItemMut::Texture(t) => normalise_texture(t),
        ItemMut::Spectrum(..) => {}
    });
}

/// A texture's span and image path (its nested colours are reached by the walk).
fn normalise_texture(t: &mut spektral::ir::Texture) {
    use spektral::ir::Texture;
    match t {
        Texture::Bitmap { path, span, .. } => {
            *path = path
                .canonicalize()
                .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            *span = Span::synthetic("-");
        }
        Texture::Checkerboard { span, .. }
        | Texture::RawConstant { span, .. }
        | Texture::MeshAttribute { span, .. }
        | Texture::Pattern { span, .. } => *span = Span::synthetic("-"),
        Texture::Volume { volume, span } => {
            *span = Span::synthetic("-");
            normalise_volume(volume);
        }
        Texture::ImageMap { image, span, .. } => {
            *span = Span::synthetic("-");
            normalise_texture(image);
        }
    }
}

fn normalise_emitter(e: &mut Emitter) {
    let s = Span::synthetic("-");
    e.visit_mut(&mut |item| {
        if let ItemMut::Texture(t) = item {
            normalise_texture(t)
        }
    });
    match e {
        Emitter::Area { span, .. }
        | Emitter::Point { span, .. }
        | Emitter::Constant { span, .. }
        | Emitter::Spot { span, .. }
        | Emitter::Directional { span, .. }
        | Emitter::Projector { span, .. }
        | Emitter::Background { span, .. }
        | Emitter::PovFog { span, .. } => *span = s,
        Emitter::Envmap { span, filename, .. } => {
            *span = s;
            *filename = filename.canonicalize().unwrap_or(filename.clone());
        }
    }
}

fn normalise_medium(m: &mut spektral::ir::Medium) {
    m.span = Span::synthetic("-");
    // The writer defines each medium once at the top level and refers to it, so it names
    // the unnamed ones ("medium", "medium_2", …): a label, not part of what is rendered.
    m.id = None;
    normalise_volume(&mut m.sigma_t);
    normalise_volume(&mut m.albedo);
}

fn normalise_volume(v: &mut spektral::ir::Volume) {
    use spektral::ir::Volume;
    match v {
        Volume::Value(_) => {}
        Volume::Const { span, to_world, .. } => {
            *span = Span::synthetic("-");
            *to_world = unsigned_zeros(*to_world);
        }
        Volume::Grid(g) => {
            g.span = Span::synthetic("-");
            g.to_world = unsigned_zeros(g.to_world);
            g.path = g
                .path
                .canonicalize()
                .unwrap_or_else(|e| panic!("{}: {e}", g.path.display()));
        }
        // POV-Ray's densities: never in a Mitsuba scene.
        Volume::Density(d) => d.span = Span::synthetic("-"),
    }
}

/// The IR with spans cleared, mesh paths canonicalised, signed matrix zeros unsigned, and
/// catalogue glasses replaced by the n(λ_d) the emitter writes (a documented approximation).
/// A sensor's spans (and those of the sensors and shapes it holds), and signed zeros.
fn normalise_sensor(sensor: &mut spektral::ir::Sensor) {
    use spektral::ir::{DistantTarget, SensorKind};
    sensor.span = Span::synthetic("-");
    sensor.to_world = unsigned_zeros(sensor.to_world);
    if let Some((_, span)) = &mut sensor.srf {
        *span = Span::synthetic("-");
    }
    for b in &mut sensor.film.bands {
        b.span = Span::synthetic("-");
    }
    match &mut sensor.kind {
        SensorKind::Batch { sensors } => sensors.iter_mut().for_each(normalise_sensor),
        SensorKind::IrradianceMeter { shape }
        | SensorKind::Distant {
            target: DistantTarget::Shape(shape),
        } => {
            shape.span = Span::synthetic("-");
            shape.to_world = unsigned_zeros(shape.to_world);
        }
        _ => {}
    }
}

fn normalised(scene: &Scene) -> String {
    let mut s = scene.clone();
    normalise_sensor(&mut s.sensor);
    for sh in &mut s.shapes {
        sh.span = Span::synthetic("-");
        sh.to_world = unsigned_zeros(sh.to_world);
        if let ShapeKind::Obj { path, .. }
        | ShapeKind::Ply { path, .. }
        | ShapeKind::Serialized { path, .. }
        | ShapeKind::SdfGrid { path, .. }
        | ShapeKind::Ellipsoids { path, .. }
        | ShapeKind::Curve { path, .. } = &mut sh.kind
        {
            *path = path
                .canonicalize()
                .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        }
        if let Some(b) = &mut sh.bsdf {
            normalise_bsdf(b);
        }
        if let Some(e) = &mut sh.emitter {
            normalise_emitter(e);
        }
        for m in [&mut sh.media.interior, &mut sh.media.exterior]
            .into_iter()
            .flatten()
        {
            normalise_medium(m);
        }
    }
    if let Some(m) = &mut s.sensor.medium {
        normalise_medium(m);
    }
    for e in &mut s.emitters {
        normalise_emitter(e);
    }
    format!("{s:#?}")
}

fn emit_and_write(scene: &Scene, out: &Path) -> Emitted {
    let e = to_mitsuba_xml(scene, out)
        .unwrap_or_else(|d| panic!("{}: emit failed: {d}", out.display()));
    e.write(out).unwrap();
    e
}

/// Parses every input, emits it, parses the emitted file, and compares.
fn round_trip_dir(dir: &str, tag: &str) {
    let tmp = temp_dir(tag);
    let mut failures = Vec::new();
    let mut checked = 0;
    for input in inputs(dir) {
        let first = match load_file(&input, &defines_for(&input)) {
            Ok(s) => s,
            Err(d) => {
                failures.push(format!(
                    "{}: the input does not parse: {d}",
                    input.display()
                ));
                continue;
            }
        };
        let out = tmp.join(input.file_name().unwrap());
        let emitted = match to_mitsuba_xml(&first, &out) {
            Ok(e) => e,
            Err(d) => {
                failures.push(format!("{}: emit failed: {d}", input.display()));
                continue;
            }
        };
        emitted.write(&out).unwrap();
        let second = match load_file(&out, &[]) {
            Ok(s) => s,
            Err(d) => {
                failures.push(format!(
                    "{}: the emitted XML does not parse: {d}\n{}",
                    input.display(),
                    emitted.xml
                ));
                continue;
            }
        };
        let (a, b) = (normalised(&first), normalised(&second));
        if a != b {
            let diff: Vec<String> = a
                .lines()
                .zip(b.lines())
                .filter(|(x, y)| x != y)
                .take(8)
                .map(|(x, y)| format!("  - {x}\n  + {y}"))
                .collect();
            failures.push(format!(
                "{}: the IR differs after the round trip\n{}",
                input.display(),
                diff.join("\n")
            ));
        }
        checked += 1;
    }
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
    assert!(checked > 0, "no scenes in {dir}");
    let _ = fs::remove_dir_all(&tmp);
}

#[test]
fn round_trip_scenes() {
    round_trip_dir("scenes", "scenes");
}

#[test]
fn round_trip_golden_scenes() {
    round_trip_dir("scenes/golden", "golden");
}

#[test]
fn round_trip_parser_corpus() {
    round_trip_dir("tests/corpus/mitsuba/ok", "corpus");
}

const BASE: &str = r#"<scene version="3.0.0">
    <sensor type="perspective"><float name="fov" value="40"/></sensor>
</scene>"#;

fn base_scene() -> Scene {
    load_str(BASE, Path::new("base.xml"), &[]).unwrap()
}

fn shape(kind: ShapeKind) -> Shape {
    Shape {
        kind,
        to_world: DMat4::from_translation(DVec3::new(0.5, -1.0, 2.0)),
        flip_normals: false,
        bsdf: None,
        emitter: None,
        media: Default::default(),
        no_shadow: false,
        id: None,
        span: Span::synthetic("test"),
    }
}

/// Triangles as position (and normal) triples in f32, as a mesh loader sees them.
fn triangles(positions: &[glam::Vec3], normals: &[glam::Vec3], indices: &[u32]) -> Vec<String> {
    indices
        .chunks_exact(3)
        .map(|t| {
            let p: Vec<_> = t.iter().map(|&i| positions[i as usize]).collect();
            let n: Vec<_> = t
                .iter()
                .map(|&i| normals.get(i as usize).copied())
                .collect();
            format!("{p:?} {n:?}")
        })
        .collect()
}

/// A scene with two inline meshes: one with per-vertex normals, one flat and flipped.
fn mesh_scene() -> (Scene, InlineMesh, InlineMesh) {
    let smooth = InlineMesh {
        positions: vec![
            DVec3::new(0.0, 0.0, 0.0),
            DVec3::new(1.0, 0.0, 0.0),
            DVec3::new(0.0, 1.0, 0.1),
            DVec3::new(1.0 / 3.0, 0.7, -0.25),
        ],
        normals: vec![
            DVec3::Z,
            DVec3::new(0.0, 0.6, 0.8),
            DVec3::new(0.6, 0.0, 0.8),
            DVec3::new(0.0, 0.0, 1.0),
        ],
        // Out of order on purpose: the loader renumbers vertices, triangles must survive.
        indices: vec![3, 1, 2, 0, 1, 2],
    };
    let flat = InlineMesh {
        positions: vec![
            DVec3::new(-1.0, -1.0, 0.0),
            DVec3::new(1.0, -1.0, 0.0),
            DVec3::new(0.0, 1e-7, 1.5),
        ],
        normals: Vec::new(),
        indices: vec![0, 1, 2],
    };
    let mut scene = base_scene();
    scene.shapes.push(shape(ShapeKind::Mesh(smooth.clone())));
    let mut s = shape(ShapeKind::Mesh(flat.clone()));
    s.flip_normals = true;
    s.bsdf = Some(Bsdf::Diffuse {
        reflectance: SpectrumDesc::Rgb([0.2, 0.4, 0.6]),
    });
    scene.shapes.push(s);

    (scene, smooth, flat)
}

#[test]
fn inline_mesh_becomes_an_obj_file() {
    let tmp = temp_dir("mesh");
    let out = tmp.join("meshy.xml");
    let (scene, smooth, flat) = mesh_scene();
    let emitted = emit_and_write(&scene, &out);
    let names: Vec<_> = emitted.files.iter().map(|(p, _)| p.clone()).collect();
    assert_eq!(
        names,
        [
            PathBuf::from("meshy_mesh0.obj"),
            PathBuf::from("meshy_mesh1.obj")
        ]
    );
    assert!(
        emitted.xml.contains("value=\"meshy_mesh0.obj\""),
        "{}",
        emitted.xml
    );

    let back = load_file(&out, &[]).unwrap();
    assert_eq!(back.shapes.len(), 2);
    for (k, (orig, want_face_normals)) in [(&smooth, false), (&flat, true)].into_iter().enumerate()
    {
        let sh = &back.shapes[k];
        let ShapeKind::Obj {
            path, face_normals, ..
        } = &sh.kind
        else {
            panic!("shape {k} is {:?}", sh.kind)
        };
        assert_eq!(*face_normals, want_face_normals, "shape {k}");
        assert_eq!(
            path.canonicalize().unwrap(),
            tmp.join(format!("meshy_mesh{k}.obj"))
                .canonicalize()
                .unwrap()
        );
        assert_eq!(sh.to_world, scene.shapes[k].to_world);
        assert_eq!(sh.flip_normals, scene.shapes[k].flip_normals);
        assert_eq!(sh.bsdf, scene.shapes[k].bsdf);
        let m = spektral::geometry::mesh::load_obj(path).unwrap();
        let pos: Vec<_> = orig.positions.iter().map(|p| p.as_vec3()).collect();
        let nrm: Vec<_> = orig.normals.iter().map(|n| n.as_vec3()).collect();
        assert_eq!(
            triangles(&m.positions, &m.normals, &m.indices),
            triangles(&pos, &nrm, &orig.indices),
            "shape {k}"
        );
    }
    let _ = fs::remove_dir_all(&tmp);
}

const GLASS_XML: &str = r#"<scene version="3.0.0">
    <shape type="sphere">
        <bsdf type="dielectric"><string name="int_ior" value="N-BK7"/></bsdf>
    </shape>
</scene>"#;

#[test]
fn glass_becomes_its_d_line_index() {
    let scene = load_str(GLASS_XML, Path::new("glass.xml"), &[]).unwrap();
    let Some(Bsdf::Dielectric { int_ior, .. }) = &scene.shapes[0].bsdf else {
        panic!()
    };
    assert_eq!(*int_ior, Ior::Glass("N-BK7".into()));
    let tmp = temp_dir("glass");
    let out = tmp.join("glass.xml");
    let e = emit_and_write(&scene, &out);
    assert_eq!(e.notes.len(), 1, "{:?}", e.notes);
    assert!(e.notes[0].contains("N-BK7") && e.notes[0].contains("dispersion"));
    assert!(e.xml.contains("<!-- int_ior: Schott N-BK7"), "{}", e.xml);
    let back = load_file(&out, &[]).unwrap();
    let nd = spektral::spectral::glass::schott("N-BK7").unwrap().n_d();
    assert!((nd - 1.5168).abs() < 1e-4, "{nd}");
    let Some(Bsdf::Dielectric { int_ior, .. }) = &back.shapes[0].bsdf else {
        panic!()
    };
    assert_eq!(*int_ior, Ior::Value(nd));
    assert_eq!(normalised(&scene), normalised(&back));
    let _ = fs::remove_dir_all(&tmp);
}

#[test]
fn what_mitsuba_cannot_express_is_a_located_error() {
    let out = std::env::temp_dir().join("never-written.xml");
    let at = Span::new(std::sync::Arc::new(PathBuf::from("src.pov")), 7, 3);

    let mut scene = base_scene();
    let mut s = shape(ShapeKind::Sphere);
    s.span = at.clone();
    s.bsdf = Some(Bsdf::Diffuse {
        reflectance: SpectrumDesc::Named("measured:macbeth-3".into()),
    });
    scene.shapes.push(s);
    let d = to_mitsuba_xml(&scene, &out).unwrap_err();
    assert_eq!(d.span.as_ref(), Some(&at));
    assert!(d.message.contains("measured:macbeth-3"), "{}", d.message);

    let mut scene = base_scene();
    scene.emitters.push(Emitter::Area {
        directional: false,
        radiance: SpectrumDesc::Uniform(1.0),
        span: at.clone(),
    });
    let d = to_mitsuba_xml(&scene, &out).unwrap_err();
    assert_eq!(d.span.as_ref(), Some(&at));

    let mut scene = base_scene();
    let mut s = shape(ShapeKind::Rectangle);
    s.span = at.clone();
    s.bsdf = Some(Bsdf::Diffuse {
        reflectance: SpectrumDesc::Rgb([1.5, 0.0, 0.0]),
    });
    scene.shapes.push(s);
    let d = to_mitsuba_xml(&scene, &out).unwrap_err();
    assert_eq!(d.span.as_ref(), Some(&at));

    let mut scene = base_scene();
    let mut s = shape(ShapeKind::Mesh(InlineMesh {
        positions: vec![DVec3::ZERO; 3],
        normals: Vec::new(),
        indices: vec![0, 1, 5],
    }));
    s.span = at.clone();
    scene.shapes.push(s);
    let d = to_mitsuba_xml(&scene, &out).unwrap_err();
    assert_eq!(d.span.as_ref(), Some(&at));
    assert!(d.message.contains("index 5"), "{}", d.message);
}

/// The Python of a Mitsuba 3 install: /work/venv or .venv in the crate.
fn mitsuba_python() -> Option<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    [
        PathBuf::from("/work/venv/bin/python"),
        root.join(".venv/bin/python"),
    ]
    .into_iter()
    .find(|p| p.is_file())
}

#[test]
#[ignore = "needs Mitsuba in /work/venv or .venv; run with --ignored"]
fn mitsuba_loads_every_emitted_golden_scene() {
    let python = mitsuba_python().expect("no Python with Mitsuba in /work/venv or .venv");
    // SPEKTRAL_CONVERT_KEEP=dir keeps the emitted scenes there for a look.
    let keep = std::env::var_os("SPEKTRAL_CONVERT_KEEP").map(PathBuf::from);
    let tmp = match &keep {
        Some(d) => {
            fs::create_dir_all(d).unwrap();
            d.clone()
        }
        None => temp_dir("mitsuba-load"),
    };
    let mut outs = Vec::new();
    for input in inputs("scenes/golden") {
        let scene = load_file(&input, &[]).unwrap();
        let out = tmp.join(input.file_name().unwrap());
        emit_and_write(&scene, &out);
        outs.push(out);
    }
    // Inline meshes (as OBJ beside the XML) and a catalogue glass (as its n_d).
    let out = tmp.join("inline-meshes.xml");
    emit_and_write(&mesh_scene().0, &out);
    outs.push(out);
    let glass = load_str(GLASS_XML, Path::new("glass.xml"), &[]).unwrap();
    let out = tmp.join("glass.xml");
    emit_and_write(&glass, &out);
    outs.push(out);
    let script = r#"
import sys
import mitsuba as mi
bad = 0
for p in sys.argv[1:]:
    # Mitsuba loads polarizing plugins and the stokes integrator only in a polarized variant.
    text = open(p).read()
    polarized = any(f'"{t}"' in text for t in ('stokes', 'polarizer', 'retarder'))
    mi.set_variant('scalar_spectral_polarized' if polarized else 'scalar_spectral')
    try:
        mi.load_file(p)
        print('spektral-load-ok', p)
    except Exception as e:
        bad += 1
        print('FAIL', p, e)
sys.exit(1 if bad else 0)
"#;
    let res = std::process::Command::new(python)
        .arg("-c")
        .arg(script)
        .args(&outs)
        .output()
        .unwrap();
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&res.stdout),
        String::from_utf8_lossy(&res.stderr)
    );
    assert!(res.status.success(), "Mitsuba failed to load:\n{text}");
    assert_eq!(
        // Mitsuba's warnings go to stdout too, ending in a colour code on the same line.
        text.lines()
            .filter(|l| l.contains("spektral-load-ok "))
            .count(),
        outs.len(),
        "{text}"
    );
    if keep.is_none() {
        let _ = fs::remove_dir_all(&tmp);
    }
}

/// IR built in code (as another front end would), with numbers and cases the corpus lacks.
#[test]
fn extreme_numbers_and_approximations_round_trip() {
    use spektral::ir::Filter;
    let mut scene = base_scene();
    scene.sensor.film.filter = Filter::Tent { radius: 1.0 / 3.0 };
    scene.sensor.to_world = DMat4::from_cols_array(&[
        1e-300,
        0.1,
        0.2,
        0.0,
        -0.3,
        1.0 / 7.0,
        6.02e23,
        0.0,
        2.5e-17,
        3.0,
        1.0,
        0.0,
        1e16,
        -1e-5,
        123456.789,
        1.0,
    ]);
    let mut s = shape(ShapeKind::Disk);
    s.id = Some("a \"quoted\" <id> & more".into());
    s.bsdf = Some(Bsdf::TwoSided {
        front: Box::new(Bsdf::Diffuse {
            reflectance: SpectrumDesc::Pointwise {
                wavelengths: vec![360.0, 400.5, 830.0],
                values: vec![0.1, 1.0 / 3.0, 0.9],
            },
        }),
        back: Box::new(Bsdf::Conductor {
            ior: ConductorIor::Explicit {
                eta: SpectrumDesc::Rgb([0.2, 0.9, 1.1]),
                k: SpectrumDesc::Blackbody {
                    temperature: 5000.5,
                },
            },
            specular_reflectance: SpectrumDesc::Uniform(0.75),
        }),
    });
    s.emitter = Some(Emitter::Area {
        directional: false,
        radiance: SpectrumDesc::Pointwise {
            wavelengths: vec![360.0, 830.0],
            values: vec![2.5, 2.5],
        },
        span: Span::synthetic("test"),
    });
    scene.shapes.push(s);
    scene.emitters.push(Emitter::Point {
        position: DVec3::new(-0.0, 1e-310, -7.25),
        intensity: SpectrumDesc::Blackbody {
            temperature: 2700.0,
        },
        span: Span::synthetic("test"),
    });
    scene.emitters.push(Emitter::Constant {
        radiance: SpectrumDesc::Uniform(0.125),
        span: Span::synthetic("test"),
    });
    let tmp = temp_dir("extreme");
    let out = tmp.join("x.xml");
    let e = emit_and_write(&scene, &out);
    assert!(e.notes.is_empty(), "{:?}", e.notes);
    let back = load_file(&out, &[]).unwrap_or_else(|d| panic!("{d}\n{}", e.xml));
    assert_eq!(normalised(&scene), normalised(&back), "{}", e.xml);
    assert_eq!(back.shapes[0].id, scene.shapes[0].id);

    // Approximations are notes (and comments), not silent.
    let mut scene = base_scene();
    scene.sensor.film.filter = Filter::Gaussian {
        stddev: 0.5,
        radius: 1.5,
    };
    let mut a = shape(ShapeKind::Sphere);
    a.to_world = DMat4::from_scale(DVec3::new(1.0, 2.0, 1.0));
    a.id = Some("twin".into());
    let mut b = shape(ShapeKind::Cube);
    b.id = Some("twin".into());
    scene.shapes.extend([a, b]);
    let e = to_mitsuba_xml(&scene, &out).unwrap();
    assert_eq!(e.notes.len(), 3, "{:?}", e.notes);
    assert_eq!(e.xml.matches("<!--").count(), 4, "{}", e.xml);
    let _ = fs::remove_dir_all(&tmp);
}
