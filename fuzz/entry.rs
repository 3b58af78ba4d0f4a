//! The entry points every fuzz target drives, shared with `tests/fuzz_regressions.rs`
//! (which includes this file with `#[path]`), so that a crash input replays through
//! exactly the same calls in the plain test suite.
//!
//! Each function takes the raw fuzzer bytes and must return normally for every input:
//! a panic, a hang or a runaway allocation inside is a finding.

#![allow(dead_code)]

use std::borrow::Cow;
use std::path::{Path, PathBuf};

/// All targets, with the function that drives each (by the name of its fuzz target and
/// its folders under `fuzz/corpus/` and `fuzz/regressions/`).
pub const TARGETS: &[(&str, fn(&[u8]))] = &[
    ("mitsuba_xml", mitsuba_xml),
    ("pov", pov),
    ("obj", obj),
    ("agf", agf),
    ("exr", exr),
    ("spectrum_file", spectrum_file),
    ("ply", ply),
    ("serialized", serialized),
    ("bfc", bfc),
    ("vol", vol),
    ("curves", curves),
    ("text", text_file),
];

/// `geometry::sdfgrid::parse_vol`; a grid that parses (up to 32³) is placed in the unit
/// cube and traced by a fan of rays through every voxel that holds surface, each hit
/// resolved with both normal modes.
pub fn vol(data: &[u8]) {
    use spektral::geometry::Ray;
    use spektral::geometry::sdfgrid::{SdfShape, SdfVoxel, parse_vol};
    use std::sync::Arc;
    let Ok(grid) = parse_vol(data) else {
        return;
    };
    if grid.dims.iter().product::<u32>() > 32 * 32 * 32 {
        return;
    }
    let grid = Arc::new(grid);
    let voxels = grid.occupied_voxels();
    for smooth in [false, true] {
        let sdf = Arc::new(SdfShape::new(
            grid.clone(),
            glam::DAffine3::IDENTITY,
            smooth,
            0,
        ));
        for &corner in voxels.iter().take(256) {
            let v = SdfVoxel {
                sdf: sdf.clone(),
                corner,
            };
            let (lo, hi) = v.bounds();
            let c = 0.5 * (lo + hi);
            for k in 0..8 {
                let a = k as f32 * 0.9;
                let o = c + glam::Vec3::new(a.cos(), a.sin(), 0.3 * (a * 2.0).sin()) * 3.0;
                let ray = Ray::new(o, (c - o).normalize(), f32::INFINITY);
                let t = v.intersect(&ray);
                if t.is_finite() {
                    let _ = v.surface_hit(&ray, t);
                }
            }
        }
    }
}

/// `geometry::curve::parse` as a linear and as a B-spline curve file; curves that parse (up
/// to 64 control points) are placed as they are and traced by a fan of rays at every
/// primitive, each hit resolved.
pub fn curves(data: &[u8]) {
    use spektral::geometry::Ray;
    use spektral::geometry::curve::{Basis, CurveSet, parse};
    use std::sync::Arc;
    for basis in [Basis::Linear, Basis::BSpline] {
        let Ok(file) = parse(data, basis) else {
            continue;
        };
        if file.points.len() > 64 {
            continue;
        }
        let set = Arc::new(CurveSet::new(&file, basis, |p| p, 1.0, 0));
        for piece in set.primitives().iter().take(256) {
            let (lo, hi) = piece.bounds();
            let c = 0.5 * (lo + hi);
            let size = (hi - lo).length().max(1e-3);
            for k in 0..8 {
                let a = k as f32 * 0.9;
                let o = c + glam::Vec3::new(a.cos(), a.sin(), 0.3 * (a * 2.0).sin()) * size * 2.0;
                let ray = Ray::new(o, (c - o).normalize(), f32::INFINITY);
                let t = piece.intersect(&ray);
                if t.is_finite() {
                    let h = piece.surface_hit(&ray, t);
                    assert!(h.ng.is_finite() && h.uv.is_finite(), "{h:?}");
                }
            }
        }
    }
}

/// Text parsers take `&str`: invalid UTF-8 is replaced rather than thrown away, so that
/// mutations which break one byte still reach the parser.
fn text(data: &[u8]) -> Cow<'_, str> {
    String::from_utf8_lossy(data)
}

/// `format::mitsuba::load_str`, then `render::bind` on what loads (never rendered).
pub fn mitsuba_xml(data: &[u8]) {
    let text = text(data);
    if let Ok(scene) = spektral::format::mitsuba::load_str(&text, Path::new("fuzz.xml"), &[]) {
        let _ = spektral::render::bind(&scene);
    }
}

/// `format::pov::load_str`, then `render::bind` on what loads (never rendered).
pub fn pov(data: &[u8]) {
    let text = text(data);
    if let Ok(scene) = spektral::format::pov::load_str(&text, Path::new("fuzz.pov"), &[]) {
        let _ = spektral::render::bind(&scene);
    }
}

/// `geometry::mesh::load_obj` on the bytes written to a temporary `.obj` file.
pub fn obj(data: &[u8]) {
    let path = temp_file("obj", data);
    let _ = spektral::geometry::mesh::load_obj(&path);
}

/// `spectral::glass::parse_agf`, and the glasses it returns described and evaluated.
pub fn agf(data: &[u8]) {
    let text = text(data);
    if let Ok(glasses) = spektral::spectral::glass::parse_agf(&text) {
        for g in glasses.iter().take(16) {
            let _ = spektral::spectral::glass::describe(g);
            for lambda in [380.0, 550.0, 830.0] {
                let _ = g.n(lambda);
            }
        }
    }
}

/// `image::read_exr` on the bytes written to a temporary `.exr` file; what reads is
/// also run through `film::compare::compare_files` (the `compare` command) against itself.
pub fn exr(data: &[u8]) {
    let path = temp_file("exr", data);
    if let Ok(img) = spektral::image::read_exr(&path) {
        let _ = img.rgb();
        let _ = spektral::film::compare::compare_files(&path, &path, None, None);
    }
}

/// `spectral::named::load_spectrum_file` on the bytes written to a temporary `.spd` file
/// and to a temporary `.csv` file (the extension picks the syntax).
pub fn spectrum_file(data: &[u8]) {
    for ext in ["spd", "csv"] {
        let path = temp_file(ext, data);
        let _ = spektral::spectral::named::load_spectrum_file(&path);
    }
}

/// `geometry::ply::parse_ply` on the bytes (what `load_ply` does after reading the file).
pub fn ply(data: &[u8]) {
    let _ = spektral::geometry::ply::parse_ply(data);
}

/// `geometry::serialized::parse_serialized` on the bytes, for meshes 0, 1 and 2.
pub fn serialized(data: &[u8]) {
    for index in 0..3 {
        let _ = spektral::geometry::serialized::parse_serialized(data, index);
    }
}

/// Writes `data` to this thread's temporary file with extension `ext` and returns its path.
/// One path per (process, thread, extension), made once and overwritten on every call.
fn temp_file(ext: &str, data: &[u8]) -> PathBuf {
    use std::cell::RefCell;
    use std::collections::HashMap;
    thread_local! {
        static PATHS: RefCell<HashMap<String, PathBuf>> = RefCell::new(HashMap::new());
    }
    let path = PATHS.with(|p| {
        p.borrow_mut()
            .entry(ext.to_string())
            .or_insert_with(|| {
                let dir = std::env::temp_dir().join(format!(
                    "spektral-fuzz-{}-{:?}",
                    std::process::id(),
                    std::thread::current().id()
                ));
                std::fs::create_dir_all(&dir).expect("cannot create the fuzz temp folder");
                dir.join(format!("input.{ext}"))
            })
            .clone()
    });
    std::fs::write(&path, data).expect("cannot write the fuzz temp file");
    path
}

/// `spectral::bfc::parse_bfc`, and on what parses, the row totals, reflectance and
/// excitation sampling at a few wavelengths.
pub fn bfc(data: &[u8]) {
    let text = text(data);
    if let Ok(m) = spektral::spectral::bfc::parse_bfc(&text) {
        for lambda in [300.0, 380.0, 555.0, 830.0] {
            let _ = m.row_total(lambda);
            let _ = m.reflectance(lambda);
            let _ = m.sample_excitation(lambda, [0.3, 0.7]);
            let _ = m.sample_excitation(lambda, [0.999, 0.0]);
        }
    }
}

/// `files::decode_text` (how every scene, include, catalogue and materials file is read), in
/// both its encodings: bytes decode, or the error points at a line and column inside them
/// (never past the end, never 0).
pub fn text_file(data: &[u8]) {
    use spektral::files::{Encodings, decode_text};
    let file = std::sync::Arc::new(PathBuf::from("fuzz.txt"));
    for enc in [Encodings::Utf8, Encodings::Utf8OrUtf16] {
        if let Err(d) = decode_text(data.to_vec(), &file, "fuzz input", enc) {
            let span = d.span.as_ref().expect("a decoding error is located");
            let lines = data.iter().filter(|&&b| b == b'\n').count() as u32 + 1;
            assert!(span.line >= 1 && span.col >= 1, "{d}");
            assert!(span.line <= lines.max(1) + data.len() as u32 / 2, "{d}");
        }
    }
}
