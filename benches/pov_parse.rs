//! Parse + lower speed of the POV-Ray front end on a big mesh2 (harness = false):
//!   cargo bench --bench pov_parse
//! Generates a 224 × 224-quad grid (100 352 triangles, 50 625 vertices, with normals) as POV
//! text, then times `format::pov::load_str` (grammar + lowering into the IR) over a few runs
//! and prints the best and median seconds. Target: under 1 s in release.

use spektral::format::pov::load_str;
use std::fmt::Write as _;
use std::path::Path;
use std::time::Instant;

const N: usize = 224;
const RUNS: usize = 7;

fn scene_text() -> String {
    let v = N + 1;
    let mut s = String::with_capacity(8 << 20);
    s.push_str("#version 3.7;\ncamera { location <0, 3, -4> look_at <0, 0, 0> angle 50 }\n");
    s.push_str("light_source { <2, 6, -3> color rgb 1 }\nmesh2 {\n  vertex_vectors { ");
    let _ = write!(s, "{}", v * v);
    let h = |x: f64, z: f64| 0.2 * (3.0 * x).sin() * (2.0 * z).cos();
    for j in 0..v {
        for i in 0..v {
            let (x, z) = (
                i as f64 / N as f64 * 4.0 - 2.0,
                j as f64 / N as f64 * 4.0 - 2.0,
            );
            let _ = write!(s, ",\n    <{x:.6}, {:.6}, {z:.6}>", h(x, z));
        }
    }
    s.push_str("\n  }\n  normal_vectors { ");
    let _ = write!(s, "{}", v * v);
    for j in 0..v {
        for i in 0..v {
            let (x, z) = (
                i as f64 / N as f64 * 4.0 - 2.0,
                j as f64 / N as f64 * 4.0 - 2.0,
            );
            let (dx, dz) = (
                0.6 * (3.0 * x).cos() * (2.0 * z).cos(),
                -0.4 * (3.0 * x).sin() * (2.0 * z).sin(),
            );
            let _ = write!(s, ",\n    <{:.6}, 1, {:.6}>", -dx, -dz);
        }
    }
    s.push_str("\n  }\n  face_indices { ");
    let _ = write!(s, "{}", 2 * N * N);
    for j in 0..N {
        for i in 0..N {
            let a = j * v + i;
            let (b, c, d) = (a + 1, a + v, a + v + 1);
            let _ = write!(s, ",\n    <{a}, {b}, {d}>, <{a}, {d}, {c}>");
        }
    }
    s.push_str(
        "\n  }\n  pigment { color rgb <0.6, 0.6, 0.5> }\n  finish { ambient 0 diffuse 0.8 }\n}\n",
    );
    s
}

fn main() {
    let text = scene_text();
    println!(
        "pov_parse: mesh2 of {} triangles, {} vertices, {:.1} MB of POV text",
        2 * N * N,
        (N + 1) * (N + 1),
        text.len() as f64 / 1e6
    );
    let mut times = Vec::new();
    for run in 0..RUNS {
        let t0 = Instant::now();
        let scene =
            load_str(&text, Path::new("bench-mesh2.pov"), &[]).unwrap_or_else(|e| panic!("{e}"));
        let dt = t0.elapsed().as_secs_f64();
        if run == 0 {
            let tris: usize = scene
                .shapes
                .iter()
                .map(|s| match &s.kind {
                    spektral::ir::ShapeKind::Mesh(m) => m.indices.len() / 3,
                    _ => 0,
                })
                .sum();
            assert_eq!(tris, 2 * N * N, "triangles lowered");
        }
        std::hint::black_box(&scene);
        times.push(dt);
    }
    times.sort_by(f64::total_cmp);
    println!(
        "pov_parse: parse + lower over {RUNS} runs: best {:.3} s, median {:.3} s (target < 1 s)",
        times[0],
        times[RUNS / 2]
    );
}
