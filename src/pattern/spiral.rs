//! POV-Ray's `spiral1` and `spiral2` (arms winding about the z axis) and `quilted` (a
//! cushion in every unit cube), as POV-Ray 3.7 documents and computes them.

use glam::DVec3;
use std::f64::consts::{FRAC_PI_2, TAU};

/// The angle about the z axis POV-Ray's spirals read: π/2 + asin(y/r) for x ≥ 0, 3π/2 −
/// asin(y/r) for x < 0 (0 on the axis), and the distance r from the axis.
fn polar(p: DVec3) -> (f64, f64) {
    let r = (p.x * p.x + p.y * p.y).sqrt();
    if r == 0.0 {
        return (r, 0.0);
    }
    let s = (p.y / r).clamp(-1.0, 1.0).asin();
    let phi = if p.x < 0.0 {
        3.0 * FRAC_PI_2 - s
    } else {
        FRAC_PI_2 + s
    };
    (r, phi)
}

/// `spiral1 arms`: z + r + arms·φ/2π (+ the turbulence `turb`), before the wave.
pub fn spiral1(p: DVec3, arms: f64, turb: f64) -> f64 {
    let (r, phi) = polar(p);
    p.z + r + arms * phi / TAU + turb
}

/// `spiral2 arms`: triangle(r) + triangle(z + r + arms·φ/2π + turb), before the wave.
pub fn spiral2(p: DVec3, arms: f64, turb: f64) -> f64 {
    let (r, phi) = polar(p);
    super::triangle(r) + super::triangle(p.z + r + arms * phi / TAU + turb)
}

/// `quilted control0 c0 control1 c1`: the point's offset from its cube's centre, scaled by
/// a cubic Bézier (0, c0, c1, 1) of its length over √(3/4), as the mean of its |components|.
pub fn quilted(p: DVec3, control0: f64, control1: f64) -> f64 {
    let v = p - p.floor() - DVec3::splat(0.5);
    let t = v.length();
    let it = 1.0 - t;
    let s =
        (t * t * t + 3.0 * t * it * it * control0 + 3.0 * t * t * it * control1) * 1.154_700_538;
    let v = v * s;
    (v.x.abs() + v.y.abs() + v.z.abs()) / 3.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spiral_angles_by_hand() {
        // +x: φ = π/2 → a quarter of an arm turn per arm.
        assert!((spiral1(DVec3::new(1.0, 0.0, 0.0), 1.0, 0.0) - 1.25).abs() < 1e-12);
        // +y: φ = π; −x: φ = 3π/2; −y: φ = 0 (x ≥ 0 branch at x = 0).
        assert!((spiral1(DVec3::new(0.0, 1.0, 0.0), 2.0, 0.0) - 2.0).abs() < 1e-12);
        assert!((spiral1(DVec3::new(-1.0, 0.0, 0.5), 1.0, 0.0) - 2.25).abs() < 1e-12);
        assert!((spiral1(DVec3::new(0.0, -1.0, 0.0), 3.0, 0.0) - 1.0).abs() < 1e-12);
        assert_eq!(spiral1(DVec3::new(0.0, 0.0, 0.3), 5.0, 0.0), 0.3);
        // spiral2 at r = 0.25: triangle(0.25) = 0.5, plus triangle(z + r + …).
        let p = DVec3::new(0.25, 0.0, 0.0);
        let want = 0.5 + crate::pattern::triangle(0.25 + 0.25);
        assert!((spiral2(p, 1.0, 0.0) - want).abs() < 1e-12);
    }

    #[test]
    fn quilted_is_zero_at_cube_centres_and_repeats() {
        assert_eq!(quilted(DVec3::splat(0.5), 0.0, 1.0), 0.0);
        let a = quilted(DVec3::new(0.1, 0.7, 0.3), 0.0, 1.0);
        let b = quilted(DVec3::new(3.1, -1.3, 5.3), 0.0, 1.0);
        assert!((a - b).abs() < 1e-9);
        // At a cube corner: offset (½, ½, ½), length √¾, Bézier (0, 0, 1, 1) there.
        let t: f64 = 0.75f64.sqrt();
        let s = (t.powi(3) + 3.0 * t * t * (1.0 - t)) * 1.154_700_538;
        assert!((quilted(DVec3::ZERO, 0.0, 1.0) - 0.5 * s).abs() < 1e-9);
    }
}
