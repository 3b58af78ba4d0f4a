//! RGB → spectrum upsampling after Jakob & Hanika, "A Low-Dimensional Function Space for
//! Efficient Spectral Upsampling" (Eurographics 2019).
//!
//! A reflectance is modelled as s(λ) = max(0, ½ + ½·x/√(1+x²)) with x = (c0·λ + c1)·λ + c2
//! (λ in nm). The three coefficients for a linear sRGB colour are found by a Newton solve
//! (3 residuals, 3 unknowns) on the CIELAB difference, under D65, between the sigmoid's
//! reflectance and the target colour, as the paper does. During the solve the polynomial is
//! in the normalised wavelength t = (λ − 360)/470; the result is converted to nm.
//!
//! The solver here is this crate's own; its objective (CIE 1931 2° at 5 nm, D65, 283
//! Simpson-3/8 samples over 360–830 nm, Lab relative to the illuminant's white) is the same
//! one Mitsuba's precomputed sRGB table was built with, so the fitted spectra agree with that
//! table's nodes (see `tests/spectral_jakob_hanika.rs`).

use std::collections::HashMap;
use std::sync::{Mutex, OnceLock};

use super::cie;

/// Coefficient used for an exact 0 or 1 grey (the sigmoid's limits).
pub const GREY_LIMIT: f64 = 8192.0;

const LAMBDA_MIN: f64 = 360.0;
const LAMBDA_RANGE: f64 = 470.0;
/// Fine integration samples: 3 per 5 nm CMF interval, Simpson's 3/8 rule.
const N_FINE: usize = 3 * (cie::N_CMF - 1) + 1;
/// Steps that would take a coefficient (normalised domain) beyond this are refused. The
/// table Mitsuba ships has no clamp (its normalised coefficients reach ±1150 for dark
/// saturated colours), so this only guards against divergence.
const COEFF_LIMIT: f64 = 1e5;

/// Evaluate the sigmoid polynomial at `lambda` nm (no range check).
#[inline]
pub fn sigmoid_eval(c: [f32; 3], lambda: f32) -> f32 {
    let x = super::fmadd(super::fmadd(c[0], lambda, c[1]), lambda, c[2]);
    sigmoid(x)
}

/// ½ + ½·x/√(1+x²), clamped to ≥ 0; ±∞ give 1 and 0.
#[inline]
pub fn sigmoid(x: f32) -> f32 {
    // Computed for every x and the infinities selected after, so four lanes in a row
    // need no branch.
    let y = 1.0 / super::fmadd(x, x, 1.0).sqrt();
    let v = super::fmadd(0.5 * x, y, 0.5).max(0.0);
    if x.is_infinite() {
        (x > 0.0) as u8 as f32
    } else {
        v
    }
}

#[inline]
fn sigmoid64(x: f64) -> f64 {
    if x.is_infinite() {
        return if x > 0.0 { 1.0 } else { 0.0 };
    }
    (0.5 + 0.5 * x / (1.0 + x * x).sqrt()).max(0.0)
}

const XYZ_TO_RGB: [[f64; 3]; 3] = [
    [3.240479, -1.537150, -0.498535],
    [-0.969256, 1.875991, 0.041556],
    [0.055648, -0.204043, 1.057311],
];
const RGB_TO_XYZ: [[f64; 3]; 3] = [
    [0.412453, 0.357580, 0.180423],
    [0.212671, 0.715160, 0.072169],
    [0.019334, 0.119193, 0.950227],
];

/// Precomputed integration tables of the objective.
struct Tables {
    /// Normalised wavelength of each fine sample.
    t: [f64; N_FINE],
    /// Per sample, the linear sRGB weights (CMF·D65·quadrature weight, normalised so that a
    /// unit reflectance has Y = 1).
    rgb: [[f64; 3]; N_FINE],
    /// XYZ of the white (unit reflectance under D65), Y = 1.
    white: [f64; 3],
}

fn tables() -> &'static Tables {
    static T: OnceLock<Tables> = OnceLock::new();
    T.get_or_init(|| {
        let h = LAMBDA_RANGE / (N_FINE - 1) as f64;
        let mut t = [0.0; N_FINE];
        let mut rgb = [[0.0; 3]; N_FINE];
        let mut white = [0.0; 3];
        let mut norm = 0.0;
        for i in 0..N_FINE {
            // Samples sit on and between the 5 nm nodes: node i/3 plus (i%3)/3 of a step.
            let node = i / 3;
            let frac = (i % 3) as f64 / 3.0;
            let (a, b) = if node + 1 < cie::N_CMF {
                (cie::cmf_node(node), cie::cmf_node(node + 1))
            } else {
                (cie::cmf_node(node), cie::cmf_node(node))
            };
            let lambda = LAMBDA_MIN + i as f64 * h;
            let xyz: [f64; 3] =
                std::array::from_fn(|k| (1.0 - frac) * a[k] as f64 + frac * b[k] as f64);
            let illum = d65_f64(lambda);
            let mut w = 3.0 / 8.0 * h;
            if i != 0 && i != N_FINE - 1 {
                w *= if (i - 1) % 3 == 2 { 2.0 } else { 3.0 };
            }
            t[i] = i as f64 / (N_FINE - 1) as f64;
            for k in 0..3 {
                let v = xyz[k] * illum * w;
                white[k] += v;
                for j in 0..3 {
                    rgb[i][j] += XYZ_TO_RGB[j][k] * v;
                }
            }
            norm += xyz[1] * illum * w;
        }
        for row in rgb.iter_mut() {
            for v in row.iter_mut() {
                *v /= norm;
            }
        }
        for v in white.iter_mut() {
            *v /= norm;
        }
        Tables { t, rgb, white }
    })
}

/// D65 linearly interpolated in f64 from the same 5 nm table.
fn d65_f64(lambda: f64) -> f64 {
    let x = (lambda - cie::D65_MIN as f64) / 5.0;
    let i = (x.floor().max(0.0) as usize).min(cie::N_D65 - 2);
    let w = x - i as f64;
    let a = cie::d65(cie::D65_MIN + 5.0 * i as f32) as f64;
    let b = cie::d65(cie::D65_MIN + 5.0 * (i + 1) as f32) as f64;
    (1.0 - w) * a + w * b
}

fn lab(rgb: [f64; 3], white: &[f64; 3]) -> [f64; 3] {
    let xyz: [f64; 3] = std::array::from_fn(|k| {
        RGB_TO_XYZ[k][0] * rgb[0] + RGB_TO_XYZ[k][1] * rgb[1] + RGB_TO_XYZ[k][2] * rgb[2]
    });
    let f = |t: f64| {
        const D: f64 = 6.0 / 29.0;
        if t > D * D * D {
            t.cbrt()
        } else {
            t / (3.0 * D * D) + 4.0 / 29.0
        }
    };
    let fx = f(xyz[0] / white[0]);
    let fy = f(xyz[1] / white[1]);
    let fz = f(xyz[2] / white[2]);
    [116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)]
}

/// Linear sRGB (under D65, white = 1) of the sigmoid reflectance with normalised-domain
/// coefficients `c`.
fn reflectance_rgb(c: [f64; 3]) -> [f64; 3] {
    let tb = tables();
    let mut out = [0.0; 3];
    for i in 0..N_FINE {
        let t = tb.t[i];
        let s = sigmoid64((c[0] * t + c[1]) * t + c[2]);
        for k in 0..3 {
            out[k] += tb.rgb[i][k] * s;
        }
    }
    out
}

fn residual(c: [f64; 3], target_lab: &[f64; 3]) -> [f64; 3] {
    let l = lab(reflectance_rgb(c), &tables().white);
    [
        l[0] - target_lab[0],
        l[1] - target_lab[1],
        l[2] - target_lab[2],
    ]
}

/// Solve the 3×3 system `a·x = b` (Gaussian elimination with partial pivoting).
fn solve3(mut a: [[f64; 3]; 3], mut b: [f64; 3]) -> Option<[f64; 3]> {
    for col in 0..3 {
        let p = (col..3).max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))?;
        if a[p][col].abs() < 1e-300 || !a[p][col].is_finite() {
            return None;
        }
        a.swap(col, p);
        b.swap(col, p);
        for r in col + 1..3 {
            let f = a[r][col] / a[col][col];
            for k in col..3 {
                a[r][k] -= f * a[col][k];
            }
            b[r] -= f * b[col];
        }
    }
    let mut x = [0.0; 3];
    for r in (0..3).rev() {
        let mut s = b[r];
        for k in r + 1..3 {
            s -= a[r][k] * x[k];
        }
        x[r] = s / a[r][r];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}

/// One Newton step from `c` with residual `r` there: the Jacobian by central differences of
/// half-width `eps`, solved; None when the system is singular or the step leaves the
/// coefficients' valid range.
fn newton_step(c: [f64; 3], r: [f64; 3], target_lab: &[f64; 3], eps: f64) -> Option<[f64; 3]> {
    let mut j = [[0.0; 3]; 3];
    for k in 0..3 {
        let (mut lo, mut hi) = (c, c);
        lo[k] -= eps;
        hi[k] += eps;
        let (r0, r1) = (residual(lo, target_lab), residual(hi, target_lab));
        for row in 0..3 {
            j[row][k] = (r1[row] - r0[row]) / (2.0 * eps);
        }
    }
    let dx = solve3(j, r)?;
    let next = [c[0] - dx[0], c[1] - dx[1], c[2] - dx[2]];
    next.iter()
        .all(|v| v.is_finite() && v.abs() < COEFF_LIMIT)
        .then_some(next)
}

/// Newton iterations from `c` towards `target_lab` (3 equations, 3 unknowns, central
/// finite-difference Jacobian). Stops when the squared residual drops below `tol2`.
/// Returns the coefficients and the squared residual at them.
fn newton(mut c: [f64; 3], target_lab: &[f64; 3], iters: usize, tol2: f64) -> ([f64; 3], f64) {
    const EPS: f64 = 1e-5;
    let sq = |r: [f64; 3]| r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
    let mut r = residual(c, target_lab);
    for _ in 0..iters {
        if sq(r) < tol2 {
            break;
        }
        let Some(next) = newton_step(c, r, target_lab, EPS) else {
            break;
        };
        c = next;
        r = residual(c, target_lab);
    }
    (c, sq(r))
}

/// One Newton run as the Jakob–Hanika table was built: each iteration takes the step
/// (central differences of width 1e-4) and stops once the squared residual *before* that
/// step was below 1e-6; at most 15 iterations.
fn newton_table(mut c: [f64; 3], target_lab: &[f64; 3]) -> [f64; 3] {
    const EPS: f64 = 1e-4;
    for _ in 0..15 {
        let r = residual(c, target_lab);
        let Some(next) = newton_step(c, r, target_lab, EPS) else {
            break;
        };
        c = next;
        if r[0] * r[0] + r[1] * r[1] + r[2] * r[2] < 1e-6 {
            break;
        }
    }
    c
}

/// The residual and its exact Jacobian (∂ residual / ∂ c, normalised domain) in one pass
/// over the quadrature: the table build's inner loop, 7 times cheaper than central
/// differences and as accurate (the differences agree to ~1e-8).
fn residual_and_jacobian(c: [f64; 3], target_lab: &[f64; 3]) -> ([f64; 3], [[f64; 3]; 3]) {
    let tb = tables();
    let mut rgb = [0.0; 3];
    let mut drgb = [[0.0; 3]; 3];
    for i in 0..N_FINE {
        let t = tb.t[i];
        let x = (c[0] * t + c[1]) * t + c[2];
        let q = 1.0 / (1.0 + x * x).sqrt();
        let s = (0.5 + 0.5 * x * q).max(0.0);
        // d s / d x = ½ (1 + x²)^(−3/2)
        let ds = 0.5 * q * q * q;
        let basis = [t * t, t, 1.0];
        for k in 0..3 {
            let w = tb.rgb[i][k];
            rgb[k] += w * s;
            for (j, b) in basis.iter().enumerate() {
                drgb[k][j] += w * ds * b;
            }
        }
    }
    let white = &tb.white;
    let lab_now = lab(rgb, white);
    // d Lab / d XYZ: f'(u)/white per axis, then L = 116 fy − 16, a = 500 (fx − fy),
    // b = 200 (fy − fz).
    let xyz: [f64; 3] = std::array::from_fn(|k| (0..3).map(|j| RGB_TO_XYZ[k][j] * rgb[j]).sum());
    let df = |v: f64, w: f64| {
        const D: f64 = 6.0 / 29.0;
        let u = v / w;
        (if u > D * D * D {
            u.cbrt() / (3.0 * u)
        } else {
            1.0 / (3.0 * D * D)
        }) / w
    };
    let (fx, fy, fz) = (
        df(xyz[0], white[0]),
        df(xyz[1], white[1]),
        df(xyz[2], white[2]),
    );
    let mut jac = [[0.0; 3]; 3];
    for j in 0..3 {
        let dxyz: [f64; 3] =
            std::array::from_fn(|k| (0..3).map(|m| RGB_TO_XYZ[k][m] * drgb[m][j]).sum());
        jac[0][j] = 116.0 * fy * dxyz[1];
        jac[1][j] = 500.0 * (fx * dxyz[0] - fy * dxyz[1]);
        jac[2][j] = 200.0 * (fy * dxyz[1] - fz * dxyz[2]);
    }
    let r = std::array::from_fn(|k| lab_now[k] - target_lab[k]);
    (r, jac)
}

/// The table's Gauss–Newton run ([`newton_table`]'s stopping rule: at most 15 steps, stop
/// after a step taken from a squared residual below 1e-6) with the exact Jacobian.
fn newton_table_exact(mut c: [f64; 3], target_lab: &[f64; 3]) -> [f64; 3] {
    for _ in 0..15 {
        let (r, j) = residual_and_jacobian(c, target_lab);
        let Some(dx) = solve3(j, r) else {
            break;
        };
        let next = [c[0] - dx[0], c[1] - dx[1], c[2] - dx[2]];
        if !next.iter().all(|v| v.is_finite() && v.abs() < COEFF_LIMIT) {
            break;
        }
        c = next;
        if r[0] * r[0] + r[1] * r[1] + r[2] * r[2] < 1e-6 {
            break;
        }
    }
    c
}

/// One column of an RGB → coefficient table (see `spectral::rgb_table`): the nm-domain
/// coefficients of the colours `ratios · levels[k]` for every k, solved by continuation as
/// Jakob and Hanika build their table: from flat coefficients at level `start`, each level
/// warm-started from the one before, once upwards to the last level and once downwards to 0.
pub(crate) fn table_column(ratios: [f64; 3], levels: &[f64], start: usize) -> Vec<[f64; 3]> {
    let white = &tables().white;
    let mut out = vec![[0.0; 3]; levels.len()];
    let solve = |c: [f64; 3], k: usize| {
        let col = ratios.map(|v| v * levels[k]);
        newton_table_exact(c, &lab(col, white))
    };
    let mut c = [0.0; 3];
    for k in start..levels.len() {
        c = solve(c, k);
        out[k] = to_nm(c);
    }
    let mut c = [0.0; 3];
    for k in (0..=start).rev() {
        c = solve(c, k);
        out[k] = to_nm(c);
    }
    out
}

/// The brightness level `k` of a table of `res` levels: smoothstep(smoothstep(k/(res−1))),
/// rounded to f32 as the table stores it.
pub(crate) fn table_level(k: usize, res: usize) -> f32 {
    let s = |x: f64| x * x * (3.0 - 2.0 * x);
    s(s(k as f64 / (res - 1) as f64)) as f32
}

/// Normalised-domain coefficients (polynomial in t = (λ−360)/470) → nm-domain.
fn to_nm(c: [f64; 3]) -> [f64; 3] {
    let (a, b, cc) = (c[0], c[1], c[2]);
    let r = 1.0 / LAMBDA_RANGE;
    let m = LAMBDA_MIN;
    [
        a * r * r,
        b * r - 2.0 * a * m * r * r,
        cc - b * m * r + a * m * m * r * r,
    ]
}

/// The closed form for a grey `v` ∈ [0, 1] (nm domain = normalised domain: constant).
pub fn grey_coefficients(v: f64) -> [f64; 3] {
    let c2 = if v <= 0.0 {
        -GREY_LIMIT
    } else if v >= 1.0 {
        GREY_LIMIT
    } else {
        (v - 0.5) / (v * (1.0 - v)).sqrt()
    };
    [0.0, 0.0, c2]
}

/// The smoothstep²-spaced brightness levels of a 64-level table (continuation path).
/// (The table stores them as f32; rounding the same way makes a table node's own colour land
/// exactly on its level.)
fn continuation_level(k: usize) -> f64 {
    table_level(k, 64) as f64
}

/// Fit nm-domain sigmoid coefficients to a linear sRGB reflectance in [0, 1]³ (values
/// outside are clamped; NaN is treated as 0).
pub fn fit(rgb: [f64; 3]) -> [f64; 3] {
    let rgb = rgb.map(|v| if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) });
    if rgb[0] == rgb[1] && rgb[1] == rgb[2] {
        return grey_coefficients(rgb[0]);
    }
    let white = &tables().white;
    let target = lab(rgb, white);

    // 1) Direct Newton solve from the flat ½ spectrum: enough for every colour the
    //    sigmoid can reach.
    let (direct, r2) = newton([0.0; 3], &target, 40, 1e-14);
    if r2 < 1e-10 {
        return to_nm(direct);
    }

    // 2) Colours out of the sigmoid's reach (channels at 0 or 1, saturated edges) have no
    //    exact solution, so the answer depends on the path. Follow the one the
    //    Jakob–Hanika table is built along: at fixed ratios to the largest channel, start
    //    with flat coefficients at brightness level 12 of 64 and step level by level towards
    //    the target, 15 iterations per level, each level starting from the previous result.
    let m = rgb[0].max(rgb[1]).max(rgb[2]);
    let start = 12;
    let mut c = [0.0; 3];
    let up = continuation_level(start) <= m;
    let mut k = start;
    loop {
        let b = continuation_level(k);
        let last = if up { b >= m } else { b <= m };
        let b = if last { m } else { b };
        let col = rgb.map(|v| v / m * b);
        c = newton_table(c, &lab(col, white));
        if last || k == 0 || k == 63 {
            break;
        }
        if up {
            k += 1;
        } else {
            k -= 1;
        }
    }
    // Near black (brightness ~1e-6 with zero channels) both can stall far away. Also try
    // Newton from the grey of the same luminance, and the grey itself, and keep whichever
    // reproduces the colour best.
    let y = RGB_TO_XYZ[1][0] * rgb[0] + RGB_TO_XYZ[1][1] * rgb[1] + RGB_TO_XYZ[1][2] * rgb[2];
    let grey = grey_coefficients(y.clamp(0.0, 1.0));
    let r2_of = |c: [f64; 3]| {
        if c.iter().all(|v| v.is_finite()) {
            let r = residual(c, &target);
            r[0] * r[0] + r[1] * r[1] + r[2] * r[2]
        } else {
            f64::INFINITY
        }
    };
    let mut best = (grey, r2_of(grey));
    for cand in [direct, c, newton(grey, &target, 40, 1e-14).0] {
        let r2 = r2_of(cand);
        if r2 < best.1 {
            best = (cand, r2);
        }
    }
    to_nm(best.0)
}

/// Squared CIELAB distance (the fit's objective) between the reflectance with nm-domain
/// coefficients `c_nm` and the linear sRGB colour `rgb`, both under D65.
pub fn lab_residual2(c_nm: [f64; 3], rgb: [f64; 3]) -> f64 {
    let white = &tables().white;
    let a = lab(coefficients_to_rgb(c_nm), white);
    let b = lab(rgb, white);
    (0..3).map(|k| (a[k] - b[k]).powi(2)).sum()
}

/// Linear sRGB (under D65, Y of white = 1) of a nm-domain coefficient triple, by the same
/// quadrature the fit uses (for tests and diagnostics).
pub fn coefficients_to_rgb(c_nm: [f64; 3]) -> [f64; 3] {
    let tb = tables();
    let mut out = [0.0; 3];
    for i in 0..N_FINE {
        let l = LAMBDA_MIN + tb.t[i] * LAMBDA_RANGE;
        let s = sigmoid64((c_nm[0] * l + c_nm[1]) * l + c_nm[2]);
        for k in 0..3 {
            out[k] += tb.rgb[i][k] * s;
        }
    }
    out
}

/// Cached [`fit`], as f32 nm-domain coefficients (what the renderer evaluates).
pub fn coefficients(rgb: [f64; 3]) -> [f32; 3] {
    static CACHE: OnceLock<Mutex<HashMap<[u64; 3], [f32; 3]>>> = OnceLock::new();
    let key = rgb.map(f64::to_bits);
    let cache = CACHE.get_or_init(|| Mutex::new(HashMap::new()));
    if let Some(c) = cache.lock().unwrap_or_else(|e| e.into_inner()).get(&key) {
        return *c;
    }
    let c = fit(rgb).map(|v| v as f32);
    cache
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .insert(key, c);
    c
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: [f64; 3], b: [f64; 3], tol: f64) -> bool {
        (0..3).all(|k| (a[k] - b[k]).abs() <= tol)
    }

    #[test]
    fn sigmoid_limits_and_centre() {
        assert_eq!(sigmoid(0.0), 0.5);
        assert_eq!(sigmoid(f32::INFINITY), 1.0);
        assert_eq!(sigmoid(f32::NEG_INFINITY), 0.0);
        assert!(sigmoid(-8192.0) < 1e-7);
        assert!(sigmoid(8192.0) > 1.0 - 1e-7);
        // x = 1: ½ + ½/√2
        assert!((sigmoid(1.0) - 0.853_553_4).abs() < 1e-7);
        // c = (0, 0, 1) at any λ; c = (1e-4, -0.1, 25) at 500 nm: x = 25 - 50 + 25 = 0.
        assert!((sigmoid_eval([0.0, 0.0, 1.0], 612.0) - 0.853_553_4).abs() < 1e-7);
        assert!((sigmoid_eval([1e-4, -0.1, 25.0], 500.0) - 0.5).abs() < 1e-4);
    }

    #[test]
    fn grey_closed_form() {
        assert_eq!(grey_coefficients(0.5), [0.0, 0.0, 0.0]);
        assert_eq!(grey_coefficients(0.0), [0.0, 0.0, -GREY_LIMIT]);
        assert_eq!(grey_coefficients(1.0), [0.0, 0.0, GREY_LIMIT]);
        for &v in &[0.01, 0.18, 0.5, 0.73, 0.99] {
            let c = grey_coefficients(v);
            let s = sigmoid64(c[2]);
            assert!((s - v).abs() < 1e-12, "{v}: {s}");
            assert_eq!(fit([v, v, v]), c);
        }
    }

    #[test]
    fn white_under_d65_is_one() {
        // White integrates to Y = 1 exactly; R and B are off by ~1e-4 because the rounded
        // sRGB matrix's white is not exactly the tabulated D65's.
        let w = coefficients_to_rgb([0.0, 0.0, GREY_LIMIT * 1e6]);
        assert!(close(w, [1.0; 3], 1.5e-4), "{w:?}");
        let y: f64 = (0..3).map(|k| RGB_TO_XYZ[1][k] * w[k]).sum();
        assert!((y - 1.0).abs() < 1e-6, "{y}");
    }

    #[test]
    fn fits_reproduce_their_colour() {
        for rgb in [
            [0.8, 0.2, 0.1],
            [0.1, 0.6, 0.3],
            [0.2, 0.3, 0.9],
            [0.05, 0.02, 0.01],
            [0.9, 0.9, 0.1],
            [0.5, 0.4, 0.45],
        ] {
            let c = fit(rgb);
            let back = coefficients_to_rgb(c);
            assert!(close(back, rgb, 1e-6), "{rgb:?} -> {back:?}");
        }
    }

    #[test]
    fn normalised_to_nm_conversion() {
        let cn = [3.0, -2.0, 0.5];
        let c = to_nm(cn);
        for &l in &[360.0, 455.5, 600.0, 830.0] {
            let t = (l - 360.0) / 470.0;
            let a = (cn[0] * t + cn[1]) * t + cn[2];
            let b = (c[0] * l + c[1]) * l + c[2];
            assert!((a - b).abs() < 1e-12, "{l}: {a} {b}");
        }
    }

    #[test]
    fn extreme_channels_are_finite() {
        for rgb in [
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
            [1.0, 1.0, 0.0],
            [0.0, 1.0, 1.0],
            [1.0, 0.0, 1.0],
            [1e-6, 0.0, 0.0],
            [1.0, 1.0, 0.999],
            [0.0, 0.0, 0.0],
            [1.0, 1.0, 1.0],
        ] {
            let c = fit(rgb);
            assert!(c.iter().all(|v| v.is_finite()), "{rgb:?}: {c:?}");
            for l in (360..=830).step_by(10) {
                let s = sigmoid_eval(c.map(|v| v as f32), l as f32);
                assert!((0.0..=1.0).contains(&s), "{rgb:?} {l}: {s}");
            }
        }
        // pure primaries are out of reach, but the fit gets the dominant channel right
        let c = fit([1.0, 0.0, 0.0]);
        let back = coefficients_to_rgb(c);
        assert!(back[0] > back[1] && back[0] > back[2], "{back:?}");
    }

    #[test]
    fn cache_returns_the_fit() {
        let rgb = [0.3, 0.6, 0.2];
        let a = coefficients(rgb);
        let b = coefficients(rgb);
        assert_eq!(a, b);
        assert_eq!(a, fit(rgb).map(|v| v as f32));
    }

    #[test]
    fn exact_jacobian_matches_central_differences() {
        let target = lab([0.7, 0.2, 0.4], &tables().white);
        for c in [[0.0, 0.0, 0.0], [3.0, -2.0, 0.5], [-20.0, 15.0, -1.0]] {
            let (r, j) = residual_and_jacobian(c, &target);
            let r0 = residual(c, &target);
            for k in 0..3 {
                assert!((r[k] - r0[k]).abs() < 1e-9, "{r:?} vs {r0:?}");
                let (mut lo, mut hi) = (c, c);
                lo[k] -= 1e-5;
                hi[k] += 1e-5;
                let (a, b) = (residual(lo, &target), residual(hi, &target));
                for row in 0..3 {
                    let fd = (b[row] - a[row]) / 2e-5;
                    assert!(
                        (fd - j[row][k]).abs() <= 1e-5 * (1.0 + fd.abs()),
                        "c {c:?} d{row}/dc{k}: {} vs {fd}",
                        j[row][k]
                    );
                }
            }
        }
    }

    #[test]
    fn fit_is_fast() {
        let t0 = std::time::Instant::now();
        let n = 200;
        for i in 0..n {
            let f = i as f64 / n as f64;
            let _ = fit([0.1 + 0.8 * f, 0.9 - 0.7 * f, 0.3 + 0.2 * (f * 7.0).sin()]);
        }
        let per = t0.elapsed().as_secs_f64() / n as f64;
        assert!(per < 1e-3, "{per} s per fit");
    }
}
