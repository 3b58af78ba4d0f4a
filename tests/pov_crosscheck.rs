//! Cross-checks of the POV-Ray side against POV-Ray 3.7 and Mitsuba 3:
//!
//! - `silhouettes_match_povray` (ignored: needs `povray`): flat-lit scenes on black rendered
//!   by POV-Ray and by spektral, thresholded to lit-pixel masks; IoU ≥ 0.98 per scene;
//! - `pov_to_mitsuba_translation_matches` (ignored: needs Mitsuba): `convert` of a .pov to
//!   Mitsuba XML, rendered by Mitsuba (`tests/pov_mitsuba_render.py`, K = 16 seeds) against
//!   spektral's native render of the .pov (K = 32 batches), with the per-value and
//!   image-mean tests of design.md §5;
//! - `ir_to_pov_round_trips` (always runs): `format::pov::to_pov` of every golden scene and the
//!   Cornell box, read back by spektral's POV front end with the same number of shapes;
//! - `povray_parses_emitted_pov` (ignored: needs `povray`): POV-Ray reads every one of them.
//!
//! The ignored tests fail (never skip) when their tool is missing:
//!   cargo test --test pov_crosscheck -- --ignored

use spektral::film::stats;
use spektral::ir::PixelFormat;
use spektral::render::{self, RenderOptions};
use std::path::{Path, PathBuf};
use std::process::Command;

#[path = "common/pov_check.rs"]
mod pov_check;
use pov_check::{
    POVRAY_MISSING, iou, luminance, mitsuba_python, povray_png, povray_rgb_with, printed_six,
    tmp_dir, write_mask_png,
};

fn require_povray() {
    let ok = Command::new("povray")
        .arg("--version")
        .output()
        .map(|o| o.status.success() || !o.stdout.is_empty() || !o.stderr.is_empty())
        .unwrap_or(false);
    assert!(ok, "{POVRAY_MISSING}");
}

fn defines(w: u32, h: u32) -> Vec<(String, String)> {
    vec![
        ("width".into(), w.to_string()),
        ("height".into(), h.to_string()),
    ]
}

/// spektral's render: per-pixel linear sRGB means and variances, and per-batch image means.
struct Native {
    mean: Vec<f64>,
    var: Vec<f64>,
    batch_means: Vec<[f64; 3]>,
}

fn render_native(scene: &spektral::ir::Scene, spp: u32, batches: u32, seed: u64) -> Native {
    let world = render::bind(scene).unwrap_or_else(|e| panic!("{e}"));
    let r = render::render(
        &world,
        &RenderOptions {
            spp,
            seed,
            batches,
            progress: false,
        },
    );
    let (_, mean) = r.image.develop(PixelFormat::Rgb);
    let (_, var) = r.image.develop_variance(PixelFormat::Rgb);
    Native {
        mean: mean.iter().flatten().map(|&v| v as f64).collect(),
        var: var.iter().flatten().map(|&v| v as f64).collect(),
        batch_means: r
            .image
            .batch_image_means(PixelFormat::Rgb)
            .iter()
            .map(|m| [m[0] as f64, m[1] as f64, m[2] as f64])
            .collect(),
    }
}

fn mask(lum: &[f64]) -> Vec<bool> {
    let max = lum.iter().cloned().fold(0.0, f64::max);
    lum.iter().map(|&v| v > 0.5 * max).collect()
}

/// The pixels lit above 3% of the brightest: a silhouette's mask.
fn lit_mask(lum: &[f64]) -> Vec<bool> {
    let max = lum.iter().cloned().fold(0.0, f64::max);
    lum.iter().map(|&v| v > 0.03 * max).collect()
}

/// Flat-lit scenes on black: POV-Ray's and spektral's lit-pixel masks overlap with IoU ≥ 0.98.
#[test]
#[ignore = "needs POV-Ray: apt-get install -y povray; run with cargo test --test pov_crosscheck -- --ignored"]
fn silhouettes_match_povray() {
    require_povray();
    let (w, h) = (128u32, 96u32);
    let dir = tmp_dir("base", "silhouettes");
    let mut failures = Vec::new();
    for name in [
        "pov-silhouettes",
        "pov-transforms",
        "pov-meshes",
        "pov-spotlight",
        "pov-parallel",
        "pov-language",
        "pov-text",
        "pov-prism",
        "pov-lathe",
        "pov-bicubic",
        "pov-prism-splines",
    ] {
        let pov = PathBuf::from(format!("scenes/{name}.pov"));
        // Every pixel that differs from a neighbour is supersampled on a fixed 5×5 grid
        // (threshold 0, no jitter): like spektral's box-filtered render, a pixel's value is
        // then its lit coverage, and both masks cut it at one half.
        let pov_rgb = povray_rgb_with(&dir, &pov, w, h, &["+A0.0", "+AM1", "+R5", "-J"]);
        let scene = spektral::load_scene(&pov, &defines(w, h)).unwrap_or_else(|e| panic!("{e}"));
        let ours = render_native(&scene, 64, 2, 7);
        let (ma, mb) = (mask(&luminance(&pov_rgb)), mask(&luminance(&ours.mean)));
        let (v, inter, union) = iou(&ma, &mb);
        eprintln!(
            "{name}: IoU {v:.4} ({inter} / {union} lit pixels; POV-Ray {}, spektral {})",
            ma.iter().filter(|x| **x).count(),
            mb.iter().filter(|x| **x).count()
        );
        if v < 0.98 {
            let p = dir.join(format!("{name}-masks.png"));
            write_mask_png(&p, w, h, &ma, &mb);
            failures.push(format!(
                "{name}: IoU {v:.4} < 0.98 (masks in {})",
                p.display()
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// POV-Ray's implicit shapes (quartic, superellipsoid, quadric, poly; clipped_by a box, a
/// sphere and a plane) and blobs (spheres, cylinders, a negative and a transformed
/// component), lit from the camera: every visible point is lit, so a mask at a low
/// threshold is the silhouette; both renderers shade by the same cosine, so even where
/// it is cut the masks agree (IoU ≥ 0.98, as the other silhouettes; measured 0.988 and
/// 0.992).
#[test]
#[ignore = "needs POV-Ray: apt-get install -y povray; run with cargo test --test pov_crosscheck -- --ignored"]
fn implicit_surfaces_match_povray() {
    require_povray();
    let (w, h) = (128u32, 96u32);
    let dir = tmp_dir("base", "implicit");
    let mut failures = Vec::new();
    // (scene, the fewest lit pixels: its shapes fill a good part of the frame, so a shape
    // left out or uncut would cost far more than the bound allows)
    for (name, least) in [
        ("pov-implicit", 1500),
        ("pov-blob", 1500),
        ("pov-isosurface", 1500),
    ] {
        let pov = PathBuf::from(format!("scenes/{name}.pov"));
        let pov_rgb = povray_rgb_with(&dir, &pov, w, h, &["+A0.0", "+AM1", "+R5", "-J"]);
        let scene = spektral::load_scene(&pov, &defines(w, h)).unwrap_or_else(|e| panic!("{e}"));
        let ours = render_native(&scene, 32, 2, 7);
        let (ma, mb) = (
            lit_mask(&luminance(&pov_rgb)),
            lit_mask(&luminance(&ours.mean)),
        );
        let (v, inter, union) = iou(&ma, &mb);
        eprintln!("{name}: IoU {v:.4} ({inter} / {union} lit pixels)");
        assert!(union > least, "{name}: only {union} lit pixels");
        if v < 0.98 {
            let p = dir.join(format!("{name}-masks.png"));
            write_mask_png(&p, w, h, &ma, &mb);
            failures.push(format!(
                "{name}: IoU {v:.4} < 0.98 (masks in {})",
                p.display()
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// POV-Ray's render of `scenes/{name}.pov` against spektral's, as lit-pixel masks cut at
/// `cut` of the bright level (the 99th percentile, so that a few noisy pixels of the path
/// tracer do not set it): the IoU, and the union's size.
fn masks_iou(name: &str, cut: f64, spp: u32) -> (f64, usize) {
    let (w, h) = (128u32, 96u32);
    let dir = tmp_dir("base", name);
    let pov = PathBuf::from(format!("scenes/{name}.pov"));
    let pov_rgb = povray_rgb_with(&dir, &pov, w, h, &["+A0.0", "+AM1", "+R5", "-J"]);
    let scene = spektral::load_scene(&pov, &defines(w, h)).unwrap_or_else(|e| panic!("{e}"));
    let ours = render_native(&scene, spp, 2, 7);
    let cut_mask = |lum: &[f64]| -> Vec<bool> {
        let mut sorted = lum.to_vec();
        sorted.sort_by(f64::total_cmp);
        let bright = sorted[sorted.len() * 99 / 100];
        lum.iter().map(|&v| v > cut * bright).collect()
    };
    let (ma, mb) = (
        cut_mask(&luminance(&pov_rgb)),
        cut_mask(&luminance(&ours.mean)),
    );
    let (v, inter, union) = iou(&ma, &mb);
    eprintln!("{name}: IoU {v:.4} ({inter} / {union} lit pixels)");
    if v < 0.98 {
        write_mask_png(&dir.join(format!("{name}-masks.png")), w, h, &ma, &mb);
    }
    (v, union)
}

/// POV-Ray's CSG (a box minus a sphere, a sphere ∩ a cylinder, a sphere minus a plane's
/// half-space, a sphere clipped by a box, a merge minus a cylinder, a box minus an inverse
/// sphere), lit from the camera: the cut surfaces sit where POV-Ray puts them (IoU ≥ 0.98
/// of the low-threshold silhouettes, as for the implicit surfaces; measured 0.99). Uncut,
/// the box would be whole and the clipped sphere closed: far below the bound.
#[test]
#[ignore = "needs POV-Ray: apt-get install -y povray; run with cargo test --test pov_crosscheck -- --ignored"]
fn csg_matches_povray() {
    require_povray();
    let (v, union) = masks_iou("pov-csg", 0.03, 32);
    assert!(union > 1500, "only {union} lit pixels");
    assert!(v >= 0.98, "pov-csg: IoU {v:.4} < 0.98");
}

/// Glass CSG against glowing stripes: where the stripes appear through a difference (a
/// slab with a spherical hollow) and an intersection (a lens) depends on which way each
/// cut face's normal points (a subtracted sphere's faces outward from the glass), so a
/// mask of the bright stripes matches POV-Ray's only with the normals right (measured:
/// IoU 0.957; with the subtracted faces' normals left unflipped, 0.016).
#[test]
#[ignore = "needs POV-Ray: apt-get install -y povray; run with cargo test --test pov_crosscheck -- --ignored"]
fn csg_glass_matches_povray() {
    require_povray();
    let (v, union) = masks_iou("pov-csg-glass", 0.5, 32);
    assert!(union > 3000, "only {union} lit pixels");
    assert!(v >= 0.95, "pov-csg-glass: IoU {v:.4} < 0.95");
}

/// `convert` (POV → Mitsuba XML) keeps the picture: Mitsuba's render of the translation
/// matches spektral's render of the .pov under the per-value and image-mean tests.
#[test]
#[ignore = "needs Mitsuba in .venv or /work/venv (or SPEKTRAL_MITSUBA_PYTHON); run with cargo test --test pov_crosscheck -- --ignored"]
fn pov_to_mitsuba_translation_matches() {
    let python = mitsuba_python();
    let (w, h) = (80u32, 60u32);
    let (k_mi, spp_mi) = (16u32, 16u32);
    let (k_ours, spp_ours) = (32u32, 16u32 * 32);
    let mut failures = Vec::new();
    for name in ["pov-spheres", "pov-glass", "pov-spotlight", "pov-parallel"] {
        let pov = PathBuf::from(format!("scenes/{name}.pov"));
        let scene = spektral::load_scene(&pov, &defines(w, h)).unwrap_or_else(|e| panic!("{e}"));
        let dir = tmp_dir("base", &format!("mitsuba-{name}"));
        let xml = dir.join(format!("{name}.xml"));
        let emitted = spektral::format::mitsuba::to_mitsuba_xml(&scene, &xml)
            .unwrap_or_else(|e| panic!("{e}"));
        emitted.write(&xml).unwrap();
        let out = Command::new(&python)
            .arg("tests/pov_mitsuba_render.py")
            .arg(&xml)
            .arg(&dir)
            .arg(k_mi.to_string())
            .arg(spp_mi.to_string())
            .arg("0")
            .output()
            .unwrap_or_else(|e| {
                panic!(
                    "cannot run {}: {e} (set SPEKTRAL_MITSUBA_PYTHON)",
                    python.display()
                )
            });
        assert!(
            out.status.success(),
            "Mitsuba render of {} failed ({}):\n{}",
            xml.display(),
            out.status,
            String::from_utf8_lossy(&out.stderr)
        );
        let read = |f: &str| {
            let img = spektral::image::read_exr(&dir.join(f)).unwrap_or_else(|e| panic!("{e}"));
            let [r, g, b] = img.rgb().unwrap_or_else(|e| panic!("{e}"));
            (0..r.len())
                .flat_map(|i| [r[i] as f64, g[i] as f64, b[i] as f64])
                .collect::<Vec<f64>>()
        };
        let (mi_mean, mi_var) = (read("mean.exr"), read("var.exr"));
        let json: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(dir.join("means.json")).unwrap())
                .unwrap();
        let mi_batches: Vec<Vec<f64>> = json["image_means"]
            .as_array()
            .unwrap()
            .iter()
            .map(|m| {
                m.as_array()
                    .unwrap()
                    .iter()
                    .map(|v| v.as_f64().unwrap())
                    .collect()
            })
            .collect();
        let ours = render_native(&scene, spp_ours, k_ours, 1234);
        assert_eq!(ours.mean.len(), mi_mean.len(), "image sizes differ");
        let v = stats::value_test(
            &ours.mean,
            &ours.var,
            Some(k_ours),
            &mi_mean,
            &mi_var,
            Some(k_mi),
        );
        let mut line = format!(
            "{name} ({w}×{h}; spektral {k_ours}×{} spp, Mitsuba {k_mi}×{spp_mi} spp in {:.1}s): value test {} of {} rejected (allowed {}, α {:.2e})",
            spp_ours / k_ours,
            json["seconds"].as_f64().unwrap_or(f64::NAN),
            v.rejected,
            v.n,
            v.allowed,
            v.alpha
        );
        let mut ok = v.passed;
        for (c, ch) in ["R", "G", "B"].iter().enumerate() {
            let (ma, sa) = stats::mean_and_standard_error(
                &ours.batch_means.iter().map(|m| m[c]).collect::<Vec<_>>(),
            );
            let (mb, sb) = stats::mean_and_standard_error(
                &mi_batches.iter().map(|m| m[c]).collect::<Vec<_>>(),
            );
            let m = stats::mean_test(ma, sa, mb, sb, 4.0);
            line += &format!(
                "; {ch} mean {:.5} vs {:.5} ({:.2} SE)",
                m.mean_a, m.mean_b, m.sigmas
            );
            ok &= m.passed;
        }
        eprintln!("{line}");
        if !ok {
            failures.push(line);
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Every golden scene and the Cornell box, as (name, path).
fn ir_sources() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir("scenes/golden")
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "xml"))
        .collect();
    v.sort();
    v.push(PathBuf::from("scenes/cornell-box.xml"));
    v
}

/// Golden scenes that use what the POV writer refuses (an error naming it), and that error.
const POV_INEXPRESSIBLE: &[(&str, &str)] = &[
    ("media-camera.xml", "medium \"fog\" has no POV-Ray form"),
    (
        "instance-mirrored-primitives.xml",
        "an sdfgrid has no POV-Ray form",
    ),
    (
        "obj-partial-uv.xml",
        "a checkerboard texture with a to_uv transform has no POV-Ray form",
    ),
    (
        "ellipsoids.xml",
        "ellipsoids (a PLY table of ellipsoids) have no POV-Ray form",
    ),
    ("media-glass.xml", "medium \"ink\" has no POV-Ray form"),
    ("media-grid.xml", "medium \"smoke\" has no POV-Ray form"),
    ("media-phases.xml", "medium \"hg\" has no POV-Ray form"),
    (
        "integrator-prbvolpath.xml",
        "homogeneous medium has no POV-Ray form",
    ),
    (
        "aov.xml",
        "a checkerboard texture with a to_uv transform has no POV-Ray form",
    ),
    (
        "pplastic.xml",
        "a checkerboard texture has no POV-Ray form here",
    ),
    (
        "texture-volume.xml",
        "a volume texture (a volume read at world positions; POV-Ray's density files are for media) has no POV-Ray form",
    ),
    (
        "sensor-radiancemeter.xml",
        "sensor \"radiancemeter\" has no POV-Ray form",
    ),
    (
        "sensor-irradiancemeter.xml",
        "sensor \"irradiancemeter\" has no POV-Ray form",
    ),
    (
        "sensor-distant.xml",
        "sensor \"distant\" has no POV-Ray form",
    ),
    (
        "sensor-distant-sphere.xml",
        "sensor \"distant\" has no POV-Ray form",
    ),
    ("sensor-batch.xml", "sensor \"batch\" has no POV-Ray form"),
    (
        "emitter-directionalarea.xml",
        "emitter \"directionalarea\" (light along the normal only) has no POV-Ray form",
    ),
    (
        "integrator-depth.xml",
        "integrator \"depth\" (the distance to the first surface as the image) has no POV-Ray form",
    ),
    (
        "camera-offset.xml",
        "a principal point offset (an off-centre image plane) has no POV-Ray translation yet",
    ),
    (
        "film-crop.xml",
        "a film crop window has no POV-Ray translation yet",
    ),
    (
        "rfilter-lanczos.xml",
        "an orthographic sensor has no POV-Ray translation yet",
    ),
    (
        "legacy-upgrade.xml",
        "bitmap texture with raw, a wrap mode other than repeat, or to_uv has no POV-Ray form",
    ),
    (
        "textures-diffuse.xml",
        "bitmap texture with raw, a wrap mode other than repeat, or to_uv has no POV-Ray form",
    ),
    (
        "orthographic.xml",
        "an orthographic sensor has no POV-Ray translation yet",
    ),
    ("envmap.xml", "an `envmap` emitter has no POV-Ray form"),
    (
        "envmap-rotated.xml",
        "an `envmap` emitter has no POV-Ray form",
    ),
    ("projector.xml", "a `projector` emitter has no POV-Ray form"),
    (
        "area-textured.xml",
        "area emitter radiance: a bitmap texture has no POV-Ray form",
    ),
    (
        "textured-plastic.xml",
        "diffuse reflectance: a bitmap texture has no POV-Ray form here",
    ),
    (
        "textured-conductor.xml",
        "a bitmap texture cannot be used here",
    ),
    (
        "textured-dielectric-emitter.xml",
        "specular transmittance: a checkerboard texture has no POV-Ray form here",
    ),
    (
        "mesh-attribute.xml",
        "a mesh_attribute texture as a reflectance",
    ),
    (
        "spot-textured.xml",
        "a `spot` emitter with a texture has no POV-Ray form",
    ),
    (
        "projector-textured.xml",
        "a `projector` emitter has no POV-Ray form",
    ),
    ("sdfgrid.xml", "an sdfgrid has no POV-Ray form"),
    ("curves-linear.xml", "a linearcurve has no POV-Ray form"),
    ("curves-bspline.xml", "a bsplinecurve has no POV-Ray form"),
    ("hair.xml", "a bsplinecurve has no POV-Ray form"),
];

/// The hair BSDF on a shape POV-Ray has: refused with a located error, not approximated.
#[test]
fn hair_bsdf_is_refused_in_pov() {
    let xml = r#"<scene version="3.0.0"><shape type="sphere"><bsdf type="hair"/></shape></scene>"#;
    let scene =
        spektral::format::mitsuba::load_str(xml, Path::new("hair-sphere.xml"), &[]).unwrap();
    let dir = tmp_dir("base", "hair");
    let err = spektral::format::pov::to_pov(&scene, &dir.join("hair.pov"))
        .err()
        .expect("hair has no POV-Ray form");
    let text = err.to_string();
    assert!(
        text.contains("hair-sphere.xml:1:") && text.contains("no fibre scattering model"),
        "{text}"
    );
}

fn emit_all(dir: &Path) -> Vec<(PathBuf, spektral::ir::Scene, PathBuf)> {
    // The list must stay true: every entry names a scene that exists (and so is checked below).
    let sources = ir_sources();
    for (name, _) in POV_INEXPRESSIBLE {
        assert!(
            sources.iter().any(|p| p.ends_with(name)),
            "POV_INEXPRESSIBLE names {name}, which is not a golden scene"
        );
    }
    sources
        .into_iter()
        .filter_map(|src| {
            let scene = spektral::load_scene(&src, &[])
                .unwrap_or_else(|e| panic!("{}: {e}", src.display()));
            let name = src.file_name().unwrap().to_string_lossy().into_owned();
            if let Some((_, msg)) = POV_INEXPRESSIBLE.iter().find(|(n, _)| *n == name) {
                let out = dir.join(src.with_extension("pov").file_name().unwrap());
                let err = spektral::format::pov::to_pov(&scene, &out)
                    .err()
                    .unwrap_or_else(|| panic!("{name}: POV emission should fail"));
                assert!(err.to_string().contains(msg), "{name}: {err}");
                return None;
            }
            let out = dir.join(src.with_extension("pov").file_name().unwrap());
            let e = spektral::format::pov::to_pov(&scene, &out)
                .unwrap_or_else(|e| panic!("{}: to_pov: {e}", src.display()));
            e.write(&out).unwrap();
            Some((src, scene, out))
        })
        .collect()
}

/// IR → POV SDL → spektral's POV front end: the text parses, with the same shapes; the
/// lights are the scene's point lights plus one stand-in per area-emitting shape.
#[test]
fn ir_to_pov_round_trips() {
    let dir = tmp_dir("base", "round-trip");
    for (src, scene, out) in emit_all(&dir) {
        let back = spektral::load_scene(&out, &[]).unwrap_or_else(|e| {
            panic!("{}: the POV translation does not parse: {e}", src.display())
        });
        assert_eq!(
            back.shapes.len(),
            scene.shapes.len(),
            "{}: shape count",
            src.display()
        );
        let points = scene
            .emitters
            .iter()
            .filter(|e| {
                use spektral::ir::Emitter as E;
                matches!(e, E::Point { .. } | E::Spot { .. } | E::Directional { .. })
            })
            .count();
        let areas = scene.shapes.iter().filter(|s| s.emitter.is_some()).count();
        // A constant environment is written as `background`, read back as one: no light.
        let lights = back
            .emitters
            .iter()
            .filter(|e| !matches!(e, spektral::ir::Emitter::Background { .. }))
            .count();
        assert_eq!(lights, points + areas, "{}: light count", src.display());
        assert_eq!(
            back.shapes.iter().filter(|s| s.emitter.is_some()).count(),
            areas,
            "{}: emitting shapes",
            src.display()
        );
        let (a, b) = (&scene.sensor, &back.sensor);
        // A thin lens is written as a pinhole of the same field of view.
        let (spektral::ir::SensorKind::Perspective { fov_x: fa, .. }
        | spektral::ir::SensorKind::ThinLens { fov_x: fa, .. }) = a.kind
        else {
            panic!("not a perspective sensor")
        };
        let spektral::ir::SensorKind::Perspective { fov_x: fb, .. } = b.kind else {
            panic!("not a perspective sensor")
        };
        assert!(
            (fa - fb).abs() < 1e-6 * fa,
            "{}: fov {fa} vs {fb}",
            src.display()
        );
        for c in 1..3 {
            let (ca, cb) = (
                a.to_world.col(c).truncate().normalize(),
                b.to_world.col(c).truncate().normalize(),
            );
            assert!(
                (ca - cb).length() < 1e-6,
                "{}: camera axis {c}: {ca:?} vs {cb:?}",
                src.display()
            );
        }
        let (oa, ob) = (a.to_world.col(3).truncate(), b.to_world.col(3).truncate());
        assert!(
            (oa - ob).length() < 1e-9 * oa.length().max(1.0),
            "{}: camera origin {oa:?} vs {ob:?}",
            src.display()
        );
    }
}

/// POV-Ray itself reads every emitted file (parse and a tiny render, exit status 0).
#[test]
#[ignore = "needs POV-Ray: apt-get install -y povray; run with cargo test --test pov_crosscheck -- --ignored"]
fn povray_parses_emitted_pov() {
    require_povray();
    let dir = tmp_dir("base", "povray-parses");
    let mut failures = Vec::new();
    for (src, _, out) in emit_all(&dir) {
        if let Err(e) = povray_png(&dir, &out, 16, 12, &["-A"]) {
            failures.push(format!("{}: {e}", src.display()));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Black fog and absorbing interior media (scenes/pov-fog.pov, scenes/pov-media.pov) keep
/// what POV-Ray keeps of a glowing surface behind them: per band of 8 rows, the mean
/// luminance within 5% (or 0.01 where dark) of POV-Ray's, and the image mean within 2%.
#[test]
#[ignore = "needs POV-Ray: apt-get install -y povray; run with cargo test --test pov_crosscheck -- --ignored"]
fn fog_and_media_absorb_as_povray() {
    require_povray();
    let (w, h) = (128u32, 96u32);
    let dir = tmp_dir("base", "fog-media");
    let mut failures = Vec::new();
    for name in ["pov-fog", "pov-media"] {
        let pov = PathBuf::from(format!("scenes/{name}.pov"));
        let pov_lum = luminance(&povray_rgb_with(
            &dir,
            &pov,
            w,
            h,
            &["+A0.0", "+AM1", "+R3", "-J"],
        ));
        let scene = spektral::load_scene(&pov, &defines(w, h)).unwrap_or_else(|e| panic!("{e}"));
        let ours = luminance(&render_native(&scene, 32, 2, 11).mean);
        let band = |l: &[f64], b: usize| -> f64 {
            let rows = (b * 8 * w as usize)..((b + 1) * 8 * w as usize);
            l[rows].iter().sum::<f64>() / (8 * w) as f64
        };
        for b in 0..(h as usize / 8) {
            let (p, o) = (band(&pov_lum, b), band(&ours, b));
            if (o - p).abs() > (0.05 * p).max(0.01) {
                failures.push(format!(
                    "{name}: rows {}..{}: POV-Ray {p:.4}, spektral {o:.4}",
                    b * 8,
                    b * 8 + 8
                ));
            }
        }
        let mean = |l: &[f64]| l.iter().sum::<f64>() / l.len() as f64;
        let (p, o) = (mean(&pov_lum), mean(&ours));
        eprintln!("{name}: image mean POV-Ray {p:.4}, spektral {o:.4}");
        if (o - p).abs() > 0.02 * p {
            failures.push(format!(
                "{name}: image mean POV-Ray {p:.4}, spektral {o:.4}"
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// A flat plane facing the camera, lit from the camera, with `pigment` (POV-Ray sees the
/// same linear colours: assumed_gamma 1).
fn pattern_scene(pigment: &str) -> String {
    format!(
        "global_settings {{ assumed_gamma 1.0 }}\n\
         camera {{ location <0, 0, -10> look_at <0, 0, 0> angle 50 }}\n\
         light_source {{ <0, 0, -10> color rgb 1 }}\n\
         plane {{ z, 0 pigment {{ {pigment} }} finish {{ diffuse 0.8 }} }}\n"
    )
}

/// POV-Ray's and spektral's linear RGB of a pattern scene.
fn render_pattern_both(dir: &Path, name: &str, pigment: &str) -> (Vec<f64>, Vec<f64>) {
    let (w, h) = (96u32, 72u32);
    let pov = dir.join(format!("{name}.pov"));
    std::fs::write(&pov, pattern_scene(pigment)).unwrap();
    let pov_rgb = povray_rgb_with(dir, &pov, w, h, &["+A0.0", "+AM1", "+R3", "-J"]);
    let scene = spektral::load_scene(&pov, &defines(w, h)).unwrap_or_else(|e| panic!("{e}"));
    let ours = render_native(&scene, 16, 2, 3);
    (pov_rgb, ours.mean)
}

/// The pattern's value read back from a red (0.8, 0.1, 0.1) → green (0.1, 0.8, 0.1) map:
/// g / (r + g) is (0.1 + 0.7v) / 0.9 whatever the lighting.
fn map_value(rgb: &[f64]) -> Vec<f64> {
    rgb.chunks_exact(3)
        .map(|c| ((c[1] / (c[0] + c[1]).max(1e-9)) * 0.9 - 0.1) / 0.7)
        .collect()
}

fn mean_std(v: &[f64]) -> (f64, f64) {
    let m = v.iter().sum::<f64>() / v.len() as f64;
    let s = (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / v.len() as f64).sqrt();
    (m, s)
}

const RED_GREEN: &str = "color_map { [0 color rgb <0.8, 0.1, 0.1>] [1 color rgb <0.1, 0.8, 0.1>] }";

/// Patterns that decide the image, POV-Ray against spektral on a lit plane: the discrete
/// patterns (checker, hexagon, brick) pixel by pixel by their nearest palette colour; the
/// geometric ramps (gradient, radial, onion, leopard, wood and marble without turbulence)
/// by the value read back from a red → green map; the noise patterns (bozo, granite,
/// wrinkles, marble and wood with turbulence, agate), whose noise is spektral's own, by the
/// mean and spread of that value over the image.
#[test]
#[ignore = "needs POV-Ray: apt-get install -y povray; run with cargo test --test pov_crosscheck -- --ignored"]
fn patterns_match_povray() {
    require_povray();
    let dir = tmp_dir("base", "patterns");
    let palette = [[0.8, 0.1, 0.1], [0.1, 0.8, 0.1], [0.1, 0.1, 0.8]];
    let classify = |rgb: &[f64]| -> Vec<usize> {
        rgb.chunks_exact(3)
            .map(|c| {
                let s = (c[0] + c[1] + c[2]).max(1e-9);
                let q = [c[0] / s, c[1] / s, c[2] / s];
                (0..3)
                    .min_by(|&a, &b| {
                        let d = |k: usize| {
                            let t: f64 = palette[k].iter().sum();
                            (0..3)
                                .map(|j| (q[j] - palette[k][j] / t).powi(2))
                                .sum::<f64>()
                        };
                        d(a).total_cmp(&d(b))
                    })
                    .unwrap()
            })
            .collect()
    };
    let mut failures = Vec::new();
    for (name, pigment) in [
        (
            "checker",
            "checker color rgb <0.8, 0.1, 0.1>, color rgb <0.1, 0.1, 0.8> scale 1.3 rotate <0, 0, 20> translate <0.3, 0.2, 0>",
        ),
        (
            "hexagon",
            "hexagon color rgb <0.8, 0.1, 0.1>, color rgb <0.1, 0.8, 0.1>, color rgb <0.1, 0.1, 0.8> rotate <-90, 0, 0> scale 0.9 rotate <0, 0, 10>",
        ),
        (
            "brick",
            "brick color rgb <0.1, 0.1, 0.8>, color rgb <0.8, 0.1, 0.1> scale 0.25 translate <0.1, 0.3, 0>",
        ),
    ] {
        let (a, b) = render_pattern_both(&dir, name, pigment);
        let (ca, cb) = (classify(&a), classify(&b));
        let agree = ca.iter().zip(&cb).filter(|(x, y)| x == y).count() as f64 / ca.len() as f64;
        eprintln!("{name}: {:.4} of pixels the same colour", agree);
        // Edge pixels are the disagreement (anti-aliased differently); brick's thin
        // mortar lines have the most of them (measured 0.957; checker 0.984, hexagon 0.988).
        let floor = if name == "brick" { 0.94 } else { 0.97 };
        if agree < floor {
            failures.push(format!("{name}: agreement {agree:.4} < {floor}"));
        }
    }
    for (name, pattern) in [
        ("gradient", "gradient <1, 0.5, 0> scale 3"),
        ("radial", "radial frequency 3"),
        ("onion", "onion scale 2.5 translate <1, 0.5, 0>"),
        ("leopard", "leopard scale 0.5"),
        ("wood", "wood scale 1.5"),
        ("marble", "marble scale 2 rotate <0, 0, 30>"),
        ("sine", "gradient y sine_wave frequency 0.7 phase 0.2"),
    ] {
        let (a, b) = render_pattern_both(&dir, name, &format!("{pattern} {RED_GREEN}"));
        let (va, vb) = (map_value(&a), map_value(&b));
        let close = va
            .iter()
            .zip(&vb)
            .filter(|(x, y)| (*x - *y).abs() < 0.05)
            .count() as f64
            / va.len() as f64;
        eprintln!("{name}: {close:.4} of pixels within 0.05 of POV-Ray's value");
        if close < 0.9 {
            failures.push(format!("{name}: {close:.4} of pixels within 0.05 < 0.9"));
        }
    }
    for (name, pattern) in [
        ("bozo", "bozo scale 0.7"),
        ("granite", "granite scale 3"),
        ("wrinkles", "wrinkles scale 0.8"),
        ("marble_turb", "marble turbulence 0.8 scale 2"),
        ("wood_turb", "wood turbulence 0.1 scale 1.5"),
        ("agate", "agate scale 2"),
        ("dents", "dents scale 0.7"),
    ] {
        let (a, b) = render_pattern_both(&dir, name, &format!("{pattern} {RED_GREEN}"));
        let ((ma, sa), (mb, sb)) = (mean_std(&map_value(&a)), mean_std(&map_value(&b)));
        eprintln!("{name}: mean {ma:.3} (POV-Ray) vs {mb:.3}, spread {sa:.3} vs {sb:.3}");
        if (ma - mb).abs() > 0.08 || !(0.6..=1.6).contains(&(sb / sa.max(1e-9))) {
            failures.push(format!(
                "{name}: mean {ma:.3} vs {mb:.3}, spread {sa:.3} vs {sb:.3}"
            ));
        }
    }
    assert!(
        failures.is_empty(),
        "patterns differ from POV-Ray's:\n{}",
        failures.join("\n")
    );
}

/// A plane facing the camera, lit from the upper left, with `normal` (or none).
fn normal_scene(normal: &str) -> String {
    format!(
        "global_settings {{ assumed_gamma 1.0 }}\n\
         camera {{ location <0, 0, -10> look_at <0, 0, 0> angle 50 }}\n\
         light_source {{ <-6, 6, -10> color rgb 1 }}\n\
         plane {{ z, 0 pigment {{ color rgb 0.8 }} finish {{ diffuse 0.8 ambient 0 }} {normal} }}\n"
    )
}

/// How much a normal changes the shading, per pixel: the luminance with it over the
/// luminance of the same smooth plane, POV-Ray's and spektral's (the ratio cancels the
/// two renderers' different light falloff).
fn normal_ratio_both(dir: &Path, name: &str, normal: &str) -> (Vec<f64>, Vec<f64>) {
    let (w, h) = (96u32, 72u32);
    let render_pair = |file: &str, text: String| {
        let pov = dir.join(file);
        std::fs::write(&pov, text).unwrap();
        let pov_rgb = povray_rgb_with(dir, &pov, w, h, &["+A0.0", "+AM1", "+R3", "-J"]);
        let scene = spektral::load_scene(&pov, &defines(w, h)).unwrap_or_else(|e| panic!("{e}"));
        (
            luminance(&pov_rgb),
            luminance(&render_native(&scene, 16, 2, 3).mean),
        )
    };
    let (pov_flat, ours_flat) = render_pair(&format!("{name}-flat.pov"), normal_scene(""));
    let (pov_n, ours_n) = render_pair(&format!("{name}.pov"), normal_scene(normal));
    let ratio = |a: &[f64], b: &[f64]| -> Vec<f64> {
        a.iter().zip(b).map(|(x, y)| x / y.max(1e-6)).collect()
    };
    (ratio(&pov_n, &pov_flat), ratio(&ours_n, &ours_flat))
}

/// `normal { }` against POV-Ray on a lit plane: the geometric patterns' tilt decides the
/// shading pixel by pixel (the ratio to the smooth plane within 0.05 of POV-Ray's); the
/// noise normals (bumps, wrinkles, granite), whose noise is spektral's own, by the mean and
/// spread of that ratio (`dents` too: its tilt is noise³ times a vector noise whose x
/// component is that same noise, as in POV-Ray).
#[test]
#[ignore = "needs POV-Ray: apt-get install -y povray; run with cargo test --test pov_crosscheck -- --ignored"]
fn normals_match_povray() {
    require_povray();
    let dir = tmp_dir("base", "normals");
    let mut failures = Vec::new();
    for (name, normal) in [
        ("onion", "normal { onion 2 scale 1.3 }"),
        ("gradient", "normal { gradient <1, 1, 0>, 1.5 scale 2 }"),
        ("radial", "normal { radial 3 frequency 12 rotate x*90 }"),
        ("leopard", "normal { leopard 3 scale 0.4 }"),
        (
            "slope_map",
            "normal { onion 1 slope_map { [0, <0, 1>] [0.5, <1, 0>] [1, <0, -1>] } scale 2 }",
        ),
        (
            "normal_map",
            "normal { gradient x normal_map { [0 gradient y 1 scale 0.5] [1 onion 2] } scale 3 }",
        ),
        (
            "checker",
            "normal { checker normal { gradient x 2 scale 0.7 }, normal { onion 1.5 } scale 2 }",
        ),
    ] {
        let (a, b) = normal_ratio_both(&dir, name, normal);
        let close = a
            .iter()
            .zip(&b)
            .filter(|(x, y)| (*x - *y).abs() < 0.05)
            .count() as f64
            / a.len() as f64;
        let moved = a.iter().filter(|x| (*x - 1.0).abs() > 0.05).count() as f64 / a.len() as f64;
        eprintln!(
            "{name}: {close:.4} of pixels within 0.05 of POV-Ray's shading ratio ({moved:.3} changed by the normal)"
        );
        if close < 0.9 || moved < 0.2 {
            failures.push(format!(
                "{name}: {close:.4} within 0.05 (< 0.9), {moved:.3} changed"
            ));
        }
    }
    for (name, normal) in [
        ("bumps", "normal { bumps 0.6 scale 0.4 }"),
        ("wrinkles", "normal { wrinkles 0.8 scale 0.6 }"),
        ("granite", "normal { granite 0.4 scale 2 }"),
        ("dents", "normal { dents 1.5 scale 0.5 }"),
    ] {
        let (a, b) = normal_ratio_both(&dir, name, normal);
        let ((ma, sa), (mb, sb)) = (mean_std(&a), mean_std(&b));
        eprintln!(
            "{name}: shading ratio mean {ma:.3} (POV-Ray) vs {mb:.3}, spread {sa:.3} vs {sb:.3}"
        );
        if (ma - mb).abs() > 0.05 || !(0.7..=1.4).contains(&(sb / sa.max(1e-9))) || sa < 0.02 {
            failures.push(format!(
                "{name}: mean {ma:.3} vs {mb:.3}, spread {sa:.3} vs {sb:.3}"
            ));
        }
    }
    assert!(
        failures.is_empty(),
        "normals differ from POV-Ray's:\n{}",
        failures.join("\n")
    );
}

/// `sky_sphere` against POV-Ray: a gradient sky over a mirror sphere on a diffuse floor,
/// with no light, so that what POV-Ray shows is the sky seen directly and in the mirror,
/// and a black floor (the sky lights nothing without radiosity). Pixel by pixel; and the
/// floor stays black in spektral too, also where the mirror would bounce the sky onto it.
#[test]
#[ignore = "needs POV-Ray: apt-get install -y povray; run with cargo test --test pov_crosscheck -- --ignored"]
fn sky_sphere_matches_povray() {
    sky_matches_povray(
        "sky",
        "sky_sphere { pigment { gradient y color_map { [0 color rgb <0.9, 0.6, 0.3>] [0.5 color rgb <0.2, 0.4, 0.9>] [1 color rgb <0.05, 0.1, 0.5>] } rotate z*10 } }",
        512,
    );
}

/// A declared sky_sphere used with more transforms (`sky_sphere { Name rotate … }`, as
/// skies.inc's are): the declaration's properties, then the ones added where it is used.
#[test]
#[ignore = "needs POV-Ray: apt-get install -y povray; run with cargo test --test pov_crosscheck -- --ignored"]
fn declared_sky_sphere_matches_povray() {
    sky_matches_povray(
        "declared_sky",
        "#declare S_Dusk = sky_sphere { pigment { gradient y color_map { [0 color rgb <0.9, 0.6, 0.35>] [0.4 color rgb <0.3, 0.35, 0.8>] [1 color rgb <0.05, 0.05, 0.4>] } } rotate z*-15 }\n\
         sky_sphere { S_Dusk rotate x*10 scale <1, 1.5, 1> }",
        // Its brighter blue is noisier: at 512 spp 0.949 of pixels agree, the rest off by
        // the spectral noise (±0.02, no bias); at 1024, 0.977.
        1024,
    );
}

/// The sky `sky` over a mirror sphere on a diffuse floor with no light, against POV-Ray,
/// spektral's render at `spp`.
fn sky_matches_povray(name: &str, sky: &str, spp: u32) {
    require_povray();
    let dir = tmp_dir("base", name);
    let (w, h) = (96u32, 72u32);
    let pov = dir.join(format!("{name}.pov"));
    std::fs::write(
        &pov,
        format!(
            "global_settings {{ assumed_gamma 1.0 }}\n\
             camera {{ location <0, 1.5, -6> look_at <0, 1, 0> angle 60 }}\n\
             {sky}\n\
             sphere {{ <0, 1, 0>, 1 pigment {{ color rgb 0 }} finish {{ reflection 1 ambient 0 diffuse 0 }} }}\n\
             plane {{ y, 0 pigment {{ color rgb 0.7 }} finish {{ diffuse 0.7 ambient 0 }} }}\n"
        ),
    )
    .unwrap();
    let a = povray_rgb_with(&dir, &pov, w, h, &["+A0.0", "+AM1", "+R3", "-J"]);
    let scene = spektral::load_scene(&pov, &defines(w, h)).unwrap_or_else(|e| panic!("{e}"));
    // Enough samples that the spectral estimate of the saturated sky settles (16 spp leave
    // a colour noise of about ±0.1 per pixel in blue).
    let b = render_native(&scene, spp, 4, 3).mean;
    let px = |v: &[f64], i: usize| [v[3 * i], v[3 * i + 1], v[3 * i + 2]];
    let n = (w * h) as usize;
    let close = (0..n)
        .filter(|&i| {
            let (p, q) = (px(&a, i), px(&b, i));
            (0..3).all(|k| (p[k] - q[k]).abs() < 0.03)
        })
        .count() as f64
        / n as f64;
    // The floor: POV-Ray's black pixels in the lower third (the mirror's are coloured).
    let floor: Vec<usize> = (2 * n / 3..n)
        .filter(|&i| px(&a, i).iter().all(|v| *v < 0.01))
        .collect();
    let floor_max = floor
        .iter()
        .map(|&i| px(&b, i).iter().cloned().fold(0.0, f64::max))
        .fold(0.0, f64::max);
    let sky_lum = mean_std(&luminance(&a[..3 * w as usize * 10])).0;
    eprintln!(
        "{name}: {close:.4} of pixels within 0.03 of POV-Ray's; {} floor pixels, brightest {floor_max:.4} in spektral; sky luminance {sky_lum:.3}",
        floor.len()
    );
    assert!(
        close > 0.95,
        "{name}: only {close:.4} of pixels agree with POV-Ray's"
    );
    assert!(
        floor.len() > n / 8 && floor_max < 0.01,
        "the floor is lit: {floor_max}"
    );
    assert!(sky_lum > 0.1, "POV-Ray's sky is dark: {sky_lum}");
}

/// The heights the height-field test writes: a steep bump near one corner on a tilted ramp,
/// so that a field mirrored in x or z, or read bottom row first, lands elsewhere.
fn bump_heights(w: u32, h: u32) -> Vec<f64> {
    let mut v = Vec::new();
    for j in 0..h {
        for i in 0..w {
            let (x, z) = (i as f64 / (w - 1) as f64, j as f64 / (h - 1) as f64);
            let bump = 0.7 * (-((x - 0.25).powi(2) + (z - 0.3).powi(2)) / 0.01).exp();
            v.push((0.15 + bump + 0.3 * x * (1.0 - z)).clamp(0.0, 0.999));
        }
    }
    v
}

/// POV-Ray's height_field against spektral's mesh of it, from images the test writes (an
/// 8-bit grey PNG, smooth, with a water level; a 16-bit grey PNG, faceted, rotated and
/// scaled), lit from the camera: the silhouettes match (IoU ≥ 0.98 of the low-threshold
/// masks, as the other shapes; measured 0.983). Read with its rows in the other order the
/// bump sits on the far side instead (as an early version of the mesh did).
#[test]
#[ignore = "needs POV-Ray: apt-get install -y povray; run with cargo test --test pov_crosscheck -- --ignored"]
fn height_field_matches_povray() {
    require_povray();
    let (w, h) = (128u32, 96u32);
    let dir = tmp_dir("base", "heightfield");
    let (iw, ih) = (64u32, 48u32);
    let heights = bump_heights(iw, ih);
    let grey8 = image::GrayImage::from_fn(iw, ih, |i, j| {
        image::Luma([(heights[(j * iw + i) as usize] * 256.0) as u8])
    });
    grey8.save(dir.join("bump8.png")).unwrap();
    let grey16 = image::ImageBuffer::<image::Luma<u16>, Vec<u16>>::from_fn(iw, ih, |i, j| {
        image::Luma([(heights[(j * iw + i) as usize] * 65536.0) as u16])
    });
    grey16.save(dir.join("bump16.png")).unwrap();
    let pov = dir.join("heightfield.pov");
    std::fs::write(
        &pov,
        "#version 3.7;\n\
         global_settings { assumed_gamma 1.0 }\n\
         background { color rgb 0 }\n\
         camera { location <0, 2.6, -2.2> look_at <0, 0.2, 0.4> right x*image_width/image_height angle 60 }\n\
         light_source { <0, 2.6, -2.2> color rgb 1 }\n\
         #declare White = texture { pigment { color rgb 1 } finish { ambient 0 diffuse 1 } }\n\
         height_field { png \"bump8.png\" smooth water_level 0.2 texture { White } translate <-1.1, 0, 0> }\n\
         height_field { png \"bump16.png\" texture { White } scale <1, 0.6, 1.2> rotate <0, 30, 0> translate <0.3, 0, -0.2> }\n",
    )
    .unwrap();
    let pov_rgb = povray_rgb_with(&dir, &pov, w, h, &["+A0.0", "+AM1", "+R5", "-J"]);
    let scene = spektral::load_scene(&pov, &defines(w, h)).unwrap_or_else(|e| panic!("{e}"));
    let ours = render_native(&scene, 16, 2, 7);
    let (ma, mb) = (
        lit_mask(&luminance(&pov_rgb)),
        lit_mask(&luminance(&ours.mean)),
    );
    let (v, inter, union) = iou(&ma, &mb);
    eprintln!("height_field: IoU {v:.4} ({inter} / {union} lit pixels)");
    assert!(union > 1200, "only {union} lit pixels");
    if v < 0.98 {
        write_mask_png(&dir.join("heightfield-masks.png"), w, h, &ma, &mb);
    }
    assert!(v >= 0.98, "height_field: IoU {v:.4} < 0.98");
}

/// `min_extent`/`max_extent` at parse time give POV-Ray's boxes: a scaled sphere, a
/// rotated box, a union, text laid out from POV-Ray's own font, a blob and a clipped
/// superellipsoid. POV-Ray prints its numbers with `#debug`; spektral must load a scene
/// that checks its own against them.
#[test]
fn extents_match_povray() {
    require_povray();
    let dir = tmp_dir("base", "extents");
    let objects = r#"
#declare O1 = sphere { <1, 2, 3>, 0.5 scale 2 }
#declare O2 = box { <-1, -0.5, -0.25>, <1, 0.5, 0.25> rotate 30*y translate x }
#declare O3 = union { object { O1 } object { O2 } translate -z }
#declare O4 = text { ttf "timrom.ttf" "Hi!" 1, 0 rotate 30*y translate x }
#declare O5 = blob { threshold 0.5 sphere { 0, 1, 1 } sphere { <1.5, 0, 0>, 0.75, 1 } scale 2 }
#declare O6 = superellipsoid { <0.5, 0.5> clipped_by { box { -2, <2, 0.5, 2> } } }
"#;
    let mut pov = String::from(objects);
    for k in 1..=6 {
        pov += &format!(
            "#debug concat(\"EXT{k} \", vstr(3, min_extent(O{k}), \" \", 0, 6), \" \", vstr(3, max_extent(O{k}), \" \", 0, 6), \"\\n\")\n"
        );
    }
    pov += "camera { location -5*z look_at 0 }\n";
    let file = dir.join("extents.pov");
    std::fs::write(&file, &pov).unwrap();
    let out = Command::new("povray")
        .current_dir(&dir)
        .args(["+Iextents.pov", "-Oextents.png", "+W8", "+H8", "-D", "-P"])
        .output()
        .expect(POVRAY_MISSING);
    let text =
        String::from_utf8_lossy(&out.stderr).into_owned() + &String::from_utf8_lossy(&out.stdout);
    let mut check = String::from(objects);
    for k in 1..=6 {
        let (line, n) = printed_six(&text, &format!("EXT{k} "));
        check += &format!(
            "#if (vlength(min_extent(O{k}) - <{}, {}, {}>) > 1e-4 | vlength(max_extent(O{k}) - <{}, {}, {}>) > 1e-4)\n  #error concat(\"O{k}: \", vstr(3, min_extent(O{k}), \", \", 0, 6), \" \", vstr(3, max_extent(O{k}), \", \", 0, 6), \" (POV-Ray: {line})\")\n#end\n",
            n[0], n[1], n[2], n[3], n[4], n[5]
        );
    }
    check += "camera { location -5*z look_at 0 }\n";
    spektral::format::pov::load_str(&check, &file, &[])
        .unwrap_or_else(|d| panic!("spektral's extents differ from POV-Ray's: {d}"));
}
