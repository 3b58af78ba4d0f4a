//! Random numbers and warps.
//!
//! Every random number is a pure function of (seed, pixel, sample index, dimension), so an
//! image depends only on its seed, never on the thread count or the tile order.

use glam::{Vec2, Vec3};
use std::f32::consts::{FRAC_PI_2, FRAC_PI_4, PI};

/// A counter-based stream for one camera sample: `next_1d` hashes (key, dimension).
#[derive(Clone, Debug)]
pub struct SampleStream {
    key: u64,
    dimension: u64,
}

impl SampleStream {
    pub fn new(seed: u64, pixel_index: u64, sample_index: u64) -> Self {
        let key = mix64(
            mix64(seed ^ 0x9E37_79B9_7F4A_7C15).wrapping_add(pixel_index)
                ^ mix64(sample_index.wrapping_mul(0xD6E8_FEB8_6659_FD93)),
        );
        SampleStream { key, dimension: 0 }
    }

    /// A uniform number in [0, 1).
    #[inline]
    pub fn next_1d(&mut self) -> f32 {
        let h = mix64(self.key ^ mix64(self.dimension.wrapping_add(0x632B_E59B_D9B4_E019)));
        self.dimension += 1;
        // 24 high bits: every value exactly representable, strictly below 1.
        (h >> 40) as f32 * (1.0 / 16_777_216.0)
    }

    #[inline]
    pub fn next_2d(&mut self) -> Vec2 {
        let x = self.next_1d();
        Vec2::new(x, self.next_1d())
    }
}

/// SplitMix64's finaliser: a bijective 64-bit mix with full avalanche.
#[inline]
fn mix64(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// Concentric (Shirley–Chiu) map from the unit square to the unit disk.
pub fn square_to_uniform_disk_concentric(u: Vec2) -> Vec2 {
    let o = 2.0 * u - Vec2::ONE;
    if o.x == 0.0 && o.y == 0.0 {
        return Vec2::ZERO;
    }
    let (r, theta) = if o.x.abs() > o.y.abs() {
        (o.x, FRAC_PI_4 * (o.y / o.x))
    } else {
        (o.y, FRAC_PI_2 - FRAC_PI_4 * (o.x / o.y))
    };
    r * Vec2::new(theta.cos(), theta.sin())
}

/// Cosine-weighted hemisphere around +z; pdf = cos θ / π.
pub fn square_to_cosine_hemisphere(u: Vec2) -> Vec3 {
    let d = square_to_uniform_disk_concentric(u);
    let z = (1.0 - d.length_squared()).max(0.0).sqrt();
    Vec3::new(d.x, d.y, z)
}

pub fn cosine_hemisphere_pdf(v: Vec3) -> f32 {
    v.z.max(0.0) / PI
}

/// Uniform directions on the unit sphere; pdf = 1 / 4π.
pub fn square_to_uniform_sphere(u: Vec2) -> Vec3 {
    let z = 1.0 - 2.0 * u.y;
    let r = (1.0 - z * z).max(0.0).sqrt();
    let phi = 2.0 * PI * u.x;
    Vec3::new(r * phi.cos(), r * phi.sin(), z)
}

/// Uniform barycentrics (b1, b2) on a triangle.
pub fn square_to_uniform_triangle(u: Vec2) -> Vec2 {
    let t = (1.0 - u.x).max(0.0).sqrt();
    Vec2::new(1.0 - t, u.y * t)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stream_is_deterministic_and_uniform() {
        let mut a = SampleStream::new(7, 123, 5);
        let mut b = SampleStream::new(7, 123, 5);
        let xa: Vec<f32> = (0..16).map(|_| a.next_1d()).collect();
        let xb: Vec<f32> = (0..16).map(|_| b.next_1d()).collect();
        assert_eq!(xa, xb);
        let mut c = SampleStream::new(8, 123, 5);
        assert_ne!(xa[0], c.next_1d());
        // Mean and variance of many streams' first dimensions.
        let n = 200_000;
        let v: Vec<f64> = (0..n)
            .map(|i| SampleStream::new(1, i, 0).next_1d() as f64)
            .collect();
        let mean = v.iter().sum::<f64>() / n as f64;
        let var = v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64;
        assert!(
            (mean - 0.5).abs() < 4.0 * (1.0 / 12.0f64 / n as f64).sqrt(),
            "{mean}"
        );
        assert!((var - 1.0 / 12.0).abs() < 2e-3, "{var}");
        assert!(v.iter().all(|&x| (0.0..1.0).contains(&x)));
    }

    #[test]
    fn cosine_hemisphere_is_normalised_and_upper() {
        let n = 64;
        for i in 0..n {
            for j in 0..n {
                let u = Vec2::new((i as f32 + 0.5) / n as f32, (j as f32 + 0.5) / n as f32);
                let v = square_to_cosine_hemisphere(u);
                assert!((v.length() - 1.0).abs() < 1e-5);
                assert!(v.z >= 0.0);
            }
        }
    }

    #[test]
    fn uniform_triangle_stays_inside() {
        for i in 0..100 {
            let b = square_to_uniform_triangle(Vec2::new(i as f32 / 100.0, 1.0 - i as f32 / 100.0));
            assert!(b.x >= 0.0 && b.y >= 0.0 && b.x + b.y <= 1.0 + 1e-6);
        }
    }
}
