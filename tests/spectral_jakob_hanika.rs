//! Our Jakob–Hanika fit against Mitsuba 3's precomputed sRGB table (a test fixture read from
//! ../shared/data/rgb2spec, never copied into the project).

use spektral::spectral::jakob_hanika::{coefficients_to_rgb, fit, lab_residual2};

struct Table {
    res: usize,
    scale: Vec<f32>,
    data: Vec<f32>,
}

impl Table {
    fn load() -> Table {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../shared/data/rgb2spec/mitsuba3_srgb.coeff"
        );
        let bytes = std::fs::read(path).unwrap_or_else(|e| {
            panic!("fixture missing: cannot read Mitsuba's rgb2spec table at {path}: {e}")
        });
        assert_eq!(&bytes[..4], b"SPEC", "{path}: bad header");
        let res = u32::from_le_bytes(bytes[4..8].try_into().unwrap()) as usize;
        assert_eq!(res, 64, "{path}: resolution");
        let f = |i: usize| f32::from_le_bytes(bytes[i..i + 4].try_into().unwrap());
        let scale: Vec<f32> = (0..res).map(|i| f(8 + 4 * i)).collect();
        let off = 8 + 4 * res;
        let n = 3 * res * res * res * 3;
        assert!(bytes.len() >= off + 4 * n, "{path}: truncated");
        let data = (0..n).map(|i| f(off + 4 * i)).collect();
        Table { res, scale, data }
    }

    /// Coefficients (nm domain) of node [l][z][y][x].
    fn node(&self, l: usize, z: usize, y: usize, x: usize) -> [f64; 3] {
        let r = self.res;
        let i = 3 * (((l * r + z) * r + y) * r + x);
        [
            self.data[i] as f64,
            self.data[i + 1] as f64,
            self.data[i + 2] as f64,
        ]
    }

    /// The linear sRGB colour node [l][z][y][x] stands for: channel l is scale[z], channel
    /// (l+1)%3 is x/(res−1)·scale[z], channel (l+2)%3 is y/(res−1)·scale[z].
    fn colour(&self, l: usize, z: usize, y: usize, x: usize) -> [f64; 3] {
        let b = self.scale[z] as f64;
        let n = (self.res - 1) as f64;
        let mut c = [0.0; 3];
        c[l] = b;
        c[(l + 1) % 3] = x as f64 / n * b;
        c[(l + 2) % 3] = y as f64 / n * b;
        c
    }
}

fn sig(c: [f64; 3], l: f64) -> f64 {
    let x = (c[0] * l + c[1]) * l + c[2];
    (0.5 + 0.5 * x / (1.0 + x * x).sqrt()).max(0.0)
}

fn max_spectral_diff(a: [f64; 3], b: [f64; 3]) -> f64 {
    (360..=830)
        .step_by(5)
        .map(|l| (sig(a, l as f64) - sig(b, l as f64)).abs())
        .fold(0.0, f64::max)
}

#[test]
fn table_convention_reproduces_colours() {
    let t = Table::load();
    let mut worst = 0.0f64;
    for &(l, z, y, x) in &[
        (0, 40, 10, 50),
        (1, 55, 30, 20),
        (2, 30, 60, 5),
        (0, 63, 32, 32),
    ] {
        let want = t.colour(l, z, y, x);
        let got = coefficients_to_rgb(t.node(l, z, y, x));
        let d = (0..3).map(|k| (got[k] - want[k]).abs()).fold(0.0, f64::max);
        worst = worst.max(d);
        // the swapped convention (x ↔ y) must not fit
        let mut swapped = want;
        swapped.swap((l + 1) % 3, (l + 2) % 3);
        let ds = (0..3)
            .map(|k| (got[k] - swapped[k]).abs())
            .fold(0.0, f64::max);
        assert!(
            ds > 1e-2 || x == y,
            "swapped convention fits too at {l},{z},{y},{x}"
        );
    }
    assert!(
        worst < 1e-4,
        "table nodes don't reproduce their colour: {worst}"
    );
}

/// Every 7th node of each block (10×10×10 per block), skipping brightness < 0.02 and exact
/// greys (Mitsuba evaluates greys with the closed form, not the table: an `rgb` (1,1,1)
/// reflectance evaluates to 1.0 and (0,0,0) to 3e-8 in Mitsuba 3.9.1, while the table's
/// white node is a non-converged fit ≈ 0.999).
///
/// Mitsuba's table stops iterating at a squared Lab residual of 1e-6; near white with two
/// channels at 1 the problem is so ill-conditioned that such a stop leaves the spectrum
/// ~3e-3 away from the exact solution, which our fit finds (residual < 1e-10). Those nodes
/// (table residual > 1e-7 under the shared objective) get a 5e-3 bound; all others 1e-3.
#[test]
fn fit_matches_mitsuba_table_nodes() {
    let t = Table::load();
    const MIN_BRIGHTNESS: f64 = 0.02;
    let mut worst = (0.0f64, [0usize; 4], [0.0; 3]);
    let mut worst_converged = 0.0f64;
    let (mut n, mut loose, mut over) = (0, 0, 0);
    let mut hist = [0usize; 5]; // <1e-5, <1e-4, <1e-3, <1e-2, more
    for l in 0..3 {
        for z in (0..t.res).step_by(7).chain([12]) {
            if (t.scale[z] as f64) < MIN_BRIGHTNESS {
                continue;
            }
            for y in (0..t.res).step_by(7) {
                for x in (0..t.res).step_by(7) {
                    if x == t.res - 1 && y == t.res - 1 {
                        continue; // grey
                    }
                    let rgb = t.colour(l, z, y, x);
                    let ours = fit(rgb);
                    let theirs = t.node(l, z, y, x);
                    let d = max_spectral_diff(ours, theirs);
                    n += 1;
                    hist[match d {
                        d if d < 1e-5 => 0,
                        d if d < 1e-4 => 1,
                        d if d < 1e-3 => 2,
                        d if d < 1e-2 => 3,
                        _ => 4,
                    }] += 1;
                    let table_converged = lab_residual2(theirs, rgb) <= 1e-7;
                    let bound = if table_converged { 1e-3 } else { 5e-3 };
                    if !table_converged {
                        loose += 1;
                    } else {
                        worst_converged = worst_converged.max(d);
                    }
                    if d >= 1e-3 {
                        eprintln!(
                            "node [{l}][{z}][{y}][{x}] rgb {rgb:?}: max |Δs| = {d:.2e}; table Lab r² {:.2e}, ours {:.2e}",
                            lab_residual2(theirs, rgb),
                            lab_residual2(ours, rgb)
                        );
                    }
                    if d >= bound {
                        over += 1;
                    }
                    if d > worst.0 {
                        worst = (d, [l, z, y, x], rgb);
                    }
                }
            }
        }
    }
    eprintln!(
        "{n} nodes ({loose} where the table is not converged); max |Δs| = {:.3e} at {:?} rgb {:?}; \
         max over converged nodes {worst_converged:.3e}; histogram <1e-5,<1e-4,<1e-3,<1e-2,more: {hist:?}",
        worst.0, worst.1, worst.2
    );
    assert!(n > 2000, "{n}");
    assert_eq!(
        over, 0,
        "{over} of {n} nodes exceed their bound; worst {:.3e}",
        worst.0
    );
    assert!(worst_converged < 1e-3);
}

/// Mitsuba 3.9.1 `scalar_spectral`: a `diffuse` with an `rgb` reflectance, evaluated
/// (×π) at λ = 360, 407, …, 830 nm. Mitsuba interpolates the table's coefficients
/// trilinearly; we fit each colour exactly, so the two differ between table nodes.
const MITSUBA_RUNTIME: &[([f64; 3], [f64; 11])] = &[
    (
        [0.625, 0.897, 0.776],
        [
            0.123835, 0.504928, 0.806614, 0.878345, 0.877744, 0.803414, 0.494210, 0.119638,
            0.030756, 0.011180, 0.005074,
        ],
    ),
    (
        [0.225, 0.3, 0.874],
        [
            0.982907, 0.952466, 0.832904, 0.511675, 0.283437, 0.236736, 0.317110, 0.597305,
            0.877996, 0.963630, 0.986172,
        ],
    ),
    (
        [0.005, 0.821, 0.797],
        [
            0.048987, 0.376815, 0.821056, 0.882235, 0.810083, 0.335542, 0.043748, 0.010274,
            0.003654, 0.001634, 0.000843,
        ],
    ),
    (
        [0.468, 0.303, 0.278],
        [
            0.379764, 0.311158, 0.280697, 0.280637, 0.310961, 0.379386, 0.495625, 0.648512,
            0.789697, 0.882878, 0.934150,
        ],
    ),
    (
        [0.255, 0.445, 0.505],
        [
            0.401462, 0.469746, 0.498837, 0.486936, 0.434543, 0.347582, 0.245864, 0.157078,
            0.095454, 0.057887, 0.035974,
        ],
    ),
    (
        [0.553, 0.996, 0.793],
        [
            0.014973, 0.164900, 0.879297, 0.955465, 0.956164, 0.887291, 0.187102, 0.016035,
            0.003932, 0.001467, 0.000681,
        ],
    ),
    (
        [0.8, 0.3, 0.1],
        [
            0.094395, 0.103188, 0.128453, 0.186389, 0.318703, 0.568510, 0.806744, 0.918248,
            0.961176, 0.979218, 0.987794,
        ],
    ),
    (
        [1.0, 0.0, 0.0],
        [
            0.993458, 0.163306, 0.009715, 0.006497, 0.012753, 0.686364, 0.996223, 0.999288,
            0.999760, 0.999895, 0.999946,
        ],
    ),
    (
        [0.05, 0.5, 0.9],
        [
            0.951143, 0.920088, 0.854871, 0.711773, 0.464800, 0.240587, 0.123918, 0.070748,
            0.044639, 0.030423, 0.021966,
        ],
    ),
];

#[test]
fn fit_vs_mitsuba_runtime_reflectance() {
    use spektral::spectral::Spectrum;
    let mut worst = 0.0f64;
    for (rgb, want) in MITSUBA_RUNTIME {
        let s = Spectrum::srgb_reflectance(*rgb);
        let d = (0..11)
            .map(|i| (s.eval_at(360.0 + 47.0 * i as f32) as f64 - want[i]).abs())
            .fold(0.0, f64::max);
        eprintln!("rgb {rgb:?}: max |ours − Mitsuba| = {d:.2e}");
        worst = worst.max(d);
    }
    eprintln!("worst {worst:.3e}");
    assert!(worst < 1e-3, "{worst}");
}

/// Below brightness 0.02 Mitsuba's table is itself far from converged (squared Lab residual
/// up to ~5e-5 against < 1e-9 elsewhere) and the problem is so ill-conditioned that spectra
/// differing by up to 1.0 at the ends of the range (where the CMFs vanish) give the same
/// colour. There we only require that our fit reproduces the node's colour.
#[test]
fn dark_nodes_reproduce_their_colour() {
    let t = Table::load();
    let mut worst = 0.0f64;
    for l in 0..3 {
        for z in [1, 3, 5, 7, 9, 11] {
            for y in (0..t.res).step_by(7) {
                for x in (0..t.res).step_by(7) {
                    let rgb = t.colour(l, z, y, x);
                    let r2 = lab_residual2(fit(rgb), rgb);
                    assert!(
                        r2 < 1e-5,
                        "node [{l}][{z}][{y}][{x}] rgb {rgb:?}: Lab r² {r2:e}"
                    );
                    worst = worst.max(r2);
                }
            }
        }
    }
    eprintln!("dark nodes: worst squared Lab residual of our fit {worst:.2e}");
}

impl Table {
    /// The reference lookup (trilinear, keyed on the largest channel), for comparisons.
    fn fetch(&self, rgb: [f32; 3]) -> [f64; 3] {
        let rgb = rgb.map(|v| v.clamp(0.0, 1.0));
        let mut l = 0;
        for j in 1..3 {
            if rgb[j] >= rgb[l] {
                l = j;
            }
        }
        let z = rgb[l];
        let r = self.res;
        let x = rgb[(l + 1) % 3] / z * (r - 1) as f32;
        let y = rgb[(l + 2) % 3] / z * (r - 1) as f32;
        let (xi, yi) = ((x as usize).min(r - 2), (y as usize).min(r - 2));
        let zi = self
            .scale
            .partition_point(|&v| v <= z)
            .saturating_sub(1)
            .min(r - 2);
        let (x1, y1) = ((x - xi as f32) as f64, (y - yi as f32) as f64);
        let z1 = ((z - self.scale[zi]) / (self.scale[zi + 1] - self.scale[zi])) as f64;
        let mut out = [0.0; 3];
        for (dz, wz) in [(0, 1.0 - z1), (1, z1)] {
            for (dy, wy) in [(0, 1.0 - y1), (1, y1)] {
                for (dx, wx) in [(0, 1.0 - x1), (1, x1)] {
                    let n = self.node(l, zi + dz, yi + dy, xi + dx);
                    for k in 0..3 {
                        out[k] += wz * wy * wx * n[k];
                    }
                }
            }
        }
        out
    }
}

/// spektral's own table (built by its solver) read as Mitsuba reads its table: on colours
/// between the nodes, its spectra match Mitsuba's table lookups closely.
#[test]
fn own_table_lookups_match_mitsubas_table() {
    let theirs = Table::load();
    let ours = spektral::spectral::rgb_table::table();
    let mut s = 0x9e3779b9u32;
    let mut next = || {
        s ^= s << 13;
        s ^= s >> 17;
        s ^= s << 5;
        s as f32 / u32::MAX as f32
    };
    let mut diffs = Vec::new();
    for _ in 0..2000 {
        let rgb = [next(), next(), next()];
        if rgb.iter().cloned().fold(0.0, f32::max) < 0.02 {
            continue;
        }
        let a = ours.fetch(rgb).map(f64::from);
        let b = theirs.fetch(rgb);
        diffs.push((max_spectral_diff(a, b), rgb));
    }
    diffs.sort_by(|a, b| a.0.total_cmp(&b.0));
    let n = diffs.len();
    let (median, p99, worst) = (diffs[n / 2].0, diffs[n * 99 / 100].0, diffs[n - 1]);
    eprintln!(
        "own table vs Mitsuba's: median {median:.2e}, 99% {p99:.2e}, worst {:.2e} at {:?}",
        worst.0, worst.1
    );
    // The two are solved alike (the same objective and continuation), so they differ by
    // the solvers' convergence only, far below the table's interpolation error (~1e-2).
    assert!(median < 1e-5, "{median}");
    assert!(p99 < 1e-4, "{p99}");
    assert!(worst.0 < 1e-3, "{worst:?}");
}

/// Mitsuba's runtime reflectances (above) from spektral's table lookup.
#[test]
fn own_table_vs_mitsuba_runtime_reflectance() {
    use spektral::spectral::jakob_hanika::sigmoid_eval;
    let mut worst = 0.0f64;
    for (rgb, want) in MITSUBA_RUNTIME {
        let c = spektral::spectral::rgb_table::fetch(rgb.map(|v| v as f32));
        let d = (0..11)
            .map(|i| (sigmoid_eval(c, 360.0 + 47.0 * i as f32) as f64 - want[i]).abs())
            .fold(0.0, f64::max);
        eprintln!("rgb {rgb:?}: max |table − Mitsuba| = {d:.2e}");
        worst = worst.max(d);
    }
    // Closer than the exact fit (1e-3 above): both interpolate the same nodes.
    assert!(worst < 2e-5, "{worst}");
}
