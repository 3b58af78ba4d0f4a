//! POV-Ray's shape patterns, which media densities use most: 1 at the centre (the origin,
//! the y axis, the y = 0 plane) falling linearly to 0 at distance 1 and staying 0 beyond,
//! the distance measured as each pattern's name says (POV-Ray 3.7's documented
//! definitions).

use glam::DVec3;

/// 1 − the distance from the origin, 0 at and beyond 1.
pub fn spherical(p: DVec3) -> f64 {
    falloff(p.length())
}

/// 1 − the largest of |x|, |y|, |z| (a box's distance), 0 at and beyond 1.
pub fn boxed(p: DVec3) -> f64 {
    falloff(p.abs().max_element())
}

/// 1 − the distance from the y axis, 0 at and beyond 1.
pub fn cylindrical(p: DVec3) -> f64 {
    falloff((p.x * p.x + p.z * p.z).sqrt())
}

/// 1 − the distance from the plane y = 0, 0 at and beyond 1.
pub fn planar(p: DVec3) -> f64 {
    falloff(p.y.abs())
}

fn falloff(d: f64) -> f64 {
    if d < 1.0 { 1.0 - d } else { 0.0 }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linear_from_the_centre_to_zero_at_one() {
        assert_eq!(spherical(DVec3::ZERO), 1.0);
        assert!((spherical(DVec3::new(0.3, 0.4, 0.0)) - 0.5).abs() < 1e-12);
        assert_eq!(spherical(DVec3::new(0.0, 2.0, 0.0)), 0.0);
        assert!((boxed(DVec3::new(0.2, -0.7, 0.5)) - 0.3).abs() < 1e-12);
        assert_eq!(boxed(DVec3::new(0.2, 1.5, 0.0)), 0.0);
        // The y coordinate does not count for the cylinder, only it for the plane.
        assert!((cylindrical(DVec3::new(0.6, 9.0, 0.0)) - 0.4).abs() < 1e-12);
        assert!((planar(DVec3::new(9.0, -0.25, 9.0)) - 0.75).abs() < 1e-12);
        assert_eq!(planar(DVec3::new(0.0, 1.0, 0.0)), 0.0);
    }
}
