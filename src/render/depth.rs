//! Mitsuba's `depth` integrator: the distance along the camera ray to the first surface it
//! meets, 0 where it meets none. Mitsuba returns it as a spectrum of that constant value,
//! which the film then colour-matches like radiance (in its spectral variants a pixel at
//! distance d is d times the colour of a uniform unit spectrum, about (1.206, 0.949,
//! 0.910) in sRGB, with the wavelength sampling's noise); alpha is 1 on a hit, 0 on a miss.

use super::world::World;
use crate::geometry::Ray;
use crate::spectral::SampledSpectrum;

/// The distance to the first surface along `ray` as a uniform spectrum, and the alpha.
pub fn li(world: &World, ray: Ray) -> (SampledSpectrum, f32) {
    match world.accel.intersect(&ray) {
        Some(hit) => (SampledSpectrum::splat(hit.t), 1.0),
        None => (SampledSpectrum::splat(0.0), 0.0),
    }
}
