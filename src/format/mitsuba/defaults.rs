//! Mitsuba's defaults and tables (Mitsuba 3.9, checked against the `scalar_spectral`
//! variant): film size, sample count, lens, clip planes, filters, the diffuse reflectance,
//! and the named indices of refraction. The reader fills in these values and the writer
//! leaves out what equals them.

/// Film size when none is given.
pub const DEFAULT_FILM_SIZE: (u32, u32) = (768, 576);
/// `independent` sampler.
pub const DEFAULT_SAMPLE_COUNT: u32 = 4;
/// `perspective` without `fov`: this focal length on a 36 × 24 mm frame, along the diagonal.
pub const DEFAULT_FOCAL_LENGTH_MM: f64 = 50.0;
pub const DEFAULT_NEAR_CLIP: f64 = 0.01;
pub const DEFAULT_FAR_CLIP: f64 = 1e4;
pub const DEFAULT_GAUSSIAN_STDDEV: f64 = 0.5;
pub const DEFAULT_TENT_RADIUS: f64 = 1.0;
/// Mitsuba's `box` filter always has this radius (pixels); the writer notes any other.
pub const BOX_RADIUS: f64 = 0.5;
pub const DEFAULT_DIFFUSE_REFLECTANCE: f64 = 0.5;

/// Mitsuba's table of named indices of refraction (its `dielectric` documentation).
pub const NAMED_IORS: &[(&str, f64)] = &[
    ("vacuum", 1.0),
    ("helium", 1.000036),
    ("hydrogen", 1.000132),
    ("air", 1.000277),
    ("carbon dioxide", 1.00045),
    ("water", 1.3330),
    ("acetone", 1.36),
    ("ethanol", 1.361),
    ("carbon tetrachloride", 1.461),
    ("glycerol", 1.4729),
    ("benzene", 1.501),
    ("silicone oil", 1.52045),
    ("bromine", 1.661),
    ("water ice", 1.31),
    ("fused quartz", 1.458),
    ("pyrex", 1.470),
    ("acrylic glass", 1.49),
    ("polypropylene", 1.49),
    ("bk7", 1.5046),
    ("sodium chloride", 1.544),
    ("amber", 1.55),
    ("pet", 1.5750),
    ("diamond", 2.419),
];

pub fn named_ior(name: &str) -> Option<f64> {
    NAMED_IORS.iter().find(|(n, _)| *n == name).map(|&(_, v)| v)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol
    }

    #[test]
    fn named_iors() {
        assert_eq!(named_ior("bk7"), Some(1.5046));
        assert_eq!(named_ior("air"), Some(1.000277));
        assert_eq!(named_ior("diamond"), Some(2.419));
        assert_eq!(NAMED_IORS.len(), 23);
        // Mitsuba 3.9 (scalar_spectral): traverse(dielectric{int_ior: name, ext_ior: vacuum})['eta'].
        let measured = [
            1.0,
            1.0000360012054443,
            1.0001319646835327,
            1.000277042388916,
            1.0004500150680542,
            1.3329999446868896,
            1.3600000143051147,
            1.3609999418258667,
            1.4609999656677246,
            1.4729000329971313,
            1.5010000467300415,
            1.5204499959945679,
            1.6610000133514404,
            1.309999942779541,
            1.4579999446868896,
            1.4700000286102295,
            1.4900000095367432,
            1.4900000095367432,
            1.5046000480651855,
            1.5440000295639038,
            1.5499999523162842,
            1.5750000476837158,
            2.4189999103546143,
        ];
        for ((name, v), m) in NAMED_IORS.iter().zip(measured) {
            assert!(close(*v, m, 1e-6), "{name}: {v} vs {m}");
        }
        assert_eq!(crate::spectral::metals::mitsuba_preset_names().len(), 71);
    }
}
