//! POV-Ray's `internal(N)` functions (functions.inc names them `f_…`), each from the formula
//! POV-Ray's documentation gives; arguments are x, y, z, then the extra parameters in the
//! order functions.inc lists them. Only the ones listed in [`IMPLEMENTED`] are here: a reader
//! refuses the others by name ([`internal_name`]).

use super::noise;
use glam::DVec3;

/// (N, functions.inc name, arguments including x, y, z).
const IMPLEMENTED: &[(u16, &str, usize)] = &[
    (17, "f_ellipsoid", 6),
    (25, "f_helix1", 10),
    (47, "f_ph", 3),
    (57, "f_r", 3),
    (60, "f_rounded_box", 7),
    (61, "f_sphere", 4),
    (68, "f_superellipsoid", 5),
    (69, "f_th", 3),
    (70, "f_torus", 5),
    (76, "f_noise3d", 3),
    (78, "f_noise_generator", 4),
];

/// functions.inc's names of internal(0) … internal(78), for diagnostics.
const NAMES: &[&str] = &[
    "f_algbr_cyl1",
    "f_algbr_cyl2",
    "f_algbr_cyl3",
    "f_algbr_cyl4",
    "f_bicorn",
    "f_bifolia",
    "f_blob",
    "f_blob2",
    "f_boy_surface",
    "f_comma",
    "f_cross_ellipsoids",
    "f_crossed_trough",
    "f_cubic_saddle",
    "f_cushion",
    "f_devils_curve",
    "f_devils_curve_2d",
    "f_dupin_cyclid",
    "f_ellipsoid",
    "f_enneper",
    "f_flange_cover",
    "f_folium_surface",
    "f_folium_surface_2d",
    "f_glob",
    "f_heart",
    "f_helical_torus",
    "f_helix1",
    "f_helix2",
    "f_hex_x",
    "f_hex_y",
    "f_hetero_mf",
    "f_hunt_surface",
    "f_hyperbolic_torus",
    "f_isect_ellipsoids",
    "f_kampyle_of_eudoxus",
    "f_kampyle_of_eudoxus_2d",
    "f_klein_bottle",
    "f_kummer_surface_v1",
    "f_kummer_surface_v2",
    "f_lemniscate_of_gerono",
    "f_lemniscate_of_gerono_2d",
    "f_mesh1",
    "f_mitre",
    "f_nodal_cubic",
    "f_odd",
    "f_ovals_of_cassini",
    "f_paraboloid",
    "f_parabolic_torus",
    "f_ph",
    "f_pillow",
    "f_piriform",
    "f_piriform_2d",
    "f_poly4",
    "f_polytubes",
    "f_quantum",
    "f_quartic_paraboloid",
    "f_quartic_saddle",
    "f_quartic_cylinder",
    "f_r",
    "f_ridge",
    "f_ridged_mf",
    "f_rounded_box",
    "f_sphere",
    "f_spikes",
    "f_spikes_2d",
    "f_spiral",
    "f_steiners_roman",
    "f_strophoid",
    "f_strophoid_2d",
    "f_superellipsoid",
    "f_th",
    "f_torus",
    "f_torus2",
    "f_torus_gumdrop",
    "f_umbrella",
    "f_witch_of_agnesi",
    "f_witch_of_agnesi_2d",
    "f_noise3d",
    "f_snoise3d",
    "f_noise_generator",
];

/// How many arguments internal(N) takes, `None` when spektral does not implement it.
pub fn internal_arity(n: u16) -> Option<usize> {
    IMPLEMENTED.iter().find(|e| e.0 == n).map(|e| e.2)
}

/// functions.inc's name of internal(N).
pub fn internal_name(n: u16) -> Option<&'static str> {
    NAMES.get(n as usize).copied()
}

/// internal(N) at the arguments `a` (x, y, z, P0, P1, …; missing ones are 0).
pub(super) fn eval(n: u16, a: &[f64]) -> f64 {
    let (x, y, z) = (a[0], a[1], a[2]);
    let p = |k: usize| a.get(3 + k).copied().unwrap_or(0.0);
    match n {
        // sqrt((P0·x)² + (P1·y)² + (P2·z)²) − 1: P0…P2 are inverse scales.
        17 => ((p(0) * x).powi(2) + (p(1) * y).powi(2) + (p(2) * z).powi(2)).sqrt() - 1.0,
        25 => helix1(x, y, z, [p(0), p(1), p(2), p(3), p(4), p(5), p(6)]),
        // The polar angle from +y.
        47 => (x * x + z * z).sqrt().atan2(y),
        57 => (x * x + y * y + z * z).sqrt(),
        60 => {
            // A box of half-sizes P1…P3 with edges rounded by radius P0: the distance to
            // the box shrunk by P0, less P0.
            let r = p(0);
            let q = DVec3::new(x, y, z).abs() - DVec3::new(p(1), p(2), p(3)) + DVec3::splat(r);
            q.max(DVec3::ZERO).length() + q.max_element().min(0.0) - r
        }
        61 => (x * x + y * y + z * z).sqrt() - p(0),
        68 => {
            let (e, nn) = (p(0), p(1));
            let xy = x.abs().powf(2.0 / e) + y.abs().powf(2.0 / e);
            xy.powf(e / nn) + z.abs().powf(2.0 / nn) - 1.0
        }
        // The azimuth about +y.
        69 => x.atan2(z),
        70 => (((x * x + z * z).sqrt() - p(0)).powi(2) + y * y).sqrt() - p(1),
        76 => noise::noise(DVec3::new(x, y, z)),
        78 => noise::noise(DVec3::new(x, y, z)),
        _ => 0.0,
    }
}

/// f_helix1: P0 helixes of period P1 (radians of turn per unit of y), minor radius P2 at
/// major radius P3 about the y axis, the tube's section stretched in y by P4, its section
/// shape by P5 (1 round; other values a superellipse of exponent 2/P5), rotated by P6
/// degrees.
fn helix1(x: f64, y: f64, z: f64, p: [f64; 7]) -> f64 {
    let [count, period, minor, major, shape, section, rot] = p;
    let count = count.max(1.0).round();
    let r = (x * x + z * z).sqrt();
    let theta = z.atan2(x);
    // The helixes' heights at this angle repeat every 2π/(period·count) in y.
    let step = std::f64::consts::TAU / (period * count);
    let dy = if step.is_finite() && step != 0.0 {
        let y0 = theta / period;
        let k = ((y - y0) / step).round();
        y - y0 - k * step
    } else {
        y
    };
    let (s, c) = rot.to_radians().sin_cos();
    let (u, v) = (r - major, dy);
    let (u, v) = (u * c - v * s, u * s + v * c);
    let v = v * shape.max(1e-6);
    let e = if section > 0.0 { 2.0 / section } else { 2.0 };
    (u.abs().powf(e) + v.abs().powf(e)).powf(1.0 / e) - minor
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_named_formulas() {
        // f_sphere at distance 2 from the origin with radius 1.5.
        assert!((eval(61, &[0.0, 2.0, 0.0, 1.5]) - 0.5).abs() < 1e-12);
        // f_torus (major 2, minor 0.5) at a point of the tube's core.
        assert!((eval(70, &[2.0, 0.0, 0.0, 2.0, 0.5]) + 0.5).abs() < 1e-12);
        // f_rounded_box: on the face centre of a box of half-size 1 it is 0, outside the
        // corner by the rounded distance.
        assert!(eval(60, &[1.0, 0.0, 0.0, 0.1, 1.0, 1.0, 1.0]).abs() < 1e-12);
        let corner = eval(60, &[1.0, 1.0, 1.0, 0.1, 1.0, 1.0, 1.0]);
        assert!((corner - (0.1 * 3f64.sqrt() - 0.1)).abs() < 1e-12);
        assert!(eval(60, &[0.0, 0.0, 0.0, 0.1, 1.0, 1.0, 1.0]) < 0.0);
        // f_noise3d stays in [0, 1].
        for k in 0..100 {
            let v = eval(76, &[k as f64 * 0.37, k as f64 * 0.11, 1.3]);
            assert!((0.0..=1.0).contains(&v));
        }
        assert_eq!(internal_name(61), Some("f_sphere"));
        assert_eq!(internal_name(78), Some("f_noise_generator"));
        assert_eq!(internal_arity(61), Some(4));
        assert_eq!(internal_arity(0), None);
    }
}
