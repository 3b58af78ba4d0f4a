//! Sample patterns: how a pixel's set of samples fills the unit hypercube.
//!
//! - `Independent`: every value its own hash (as before stratification existed).
//! - `Stratified`: each dimension cut into n strata (1D) or a ⌈√n⌉-column grid (2D), the
//!   strata shuffled per dimension, jittered inside (Mitsuba's `stratified`).
//! - `MultiJitter`: correlated multi-jittered sampling (Kensler 2013): a grid whose samples
//!   also form a Latin hypercube in each axis (Mitsuba's `multijitter`).
//! - `Orthogonal`: an orthogonal array of strength 2 by Bose's construction with the
//!   multi-jitter offsets of Jarosz et al. 2019: every pair of dimensions is stratified
//!   (Mitsuba's `orthogonal`).
//! - `LowDiscrepancy`: the (0,2)-sequence (van der Corput, Sobol's second dimension) per
//!   dimension pair, XOR-scrambled and shuffled per dimension (Kollig & Keller 2002;
//!   Mitsuba's `ldsampler`).
//! - `Sobol`: Owen-scrambled Sobol points (Burley 2020, the `sobol_burley` crate), spektral's
//!   own: stratified in every 4D block of dimensions at every power of two.
//!
//! A set may hold fewer samples than the pattern's grid (a batch of an uneven split): it
//! then draws its strata without repetition from the full grid, which keeps every sample
//! uniform (see [`permute`]) and the set as even as it can be.

use super::hash::{derive, mix64, unit};
use super::permute;
use glam::Vec2;

/// The largest f32 below 1: a stratum's last value must stay inside [0, 1).
const BELOW_ONE: f32 = 1.0 - f32::EPSILON / 2.0;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Pattern {
    Independent,
    Stratified { jitter: bool },
    MultiJitter { jitter: bool },
    Orthogonal { jitter: bool },
    LowDiscrepancy,
    Sobol,
}

impl Pattern {
    /// The sampler's name (Mitsuba's plugin name; `sobol` is spektral's own).
    pub fn name(self) -> &'static str {
        match self {
            Pattern::Independent => "independent",
            Pattern::Stratified { .. } => "stratified",
            Pattern::MultiJitter { .. } => "multijitter",
            Pattern::Orthogonal { .. } => "orthogonal",
            Pattern::LowDiscrepancy => "ldsampler",
            Pattern::Sobol => "sobol",
        }
    }

    /// Whether a set of n samples is better than n independent ones, so that splitting it
    /// into batches costs noise.
    pub fn stratifies(self) -> bool {
        self != Pattern::Independent
    }

    /// The set of batch `batch`: sample indices [first, first + count) of every pixel, one
    /// randomization of the pattern.
    pub fn set(self, seed: u64, batch: u32, first: u32, count: u32) -> SampleSet {
        let count = count.max(1);
        let (a, b) = match self {
            Pattern::Independent | Pattern::Sobol => (0, 0),
            Pattern::Stratified { .. } => {
                let cols = ceil_sqrt(count);
                (cols, count.div_ceil(cols))
            }
            Pattern::MultiJitter { .. } => {
                let rows = floor_sqrt(count).max(1);
                (count.div_ceil(rows), rows)
            }
            Pattern::Orthogonal { .. } => {
                let mut p = 2;
                while (p as u64 * p as u64) < count as u64 || !is_prime(p) {
                    p += 1;
                }
                (p, p * p)
            }
            Pattern::LowDiscrepancy => (count.next_power_of_two(), 0),
        };
        // The part of every pixel's key that depends on the seed and batch only, hashed
        // once per set instead of once per sample.
        let key = match self {
            Pattern::Independent => mix64(seed ^ 0x9E37_79B9_7F4A_7C15),
            _ => mix64(mix64(seed ^ 0x5851_F42D_4C95_7F2D).wrapping_add(batch as u64)),
        };
        SampleSet {
            pattern: self,
            key,
            first,
            count,
            a,
            b,
        }
    }
}

/// One batch's randomization of a pattern, shared by every pixel.
#[derive(Clone, Copy, Debug)]
pub struct SampleSet {
    pattern: Pattern,
    /// The seed's (and for the stratifying patterns the batch's) part of a pixel's key.
    key: u64,
    first: u32,
    count: u32,
    /// Layout: columns and rows (stratified, multijitter), the prime and its square
    /// (orthogonal), the enclosing power of two (ldsampler).
    a: u32,
    b: u32,
}

impl SampleSet {
    pub fn count(&self) -> u32 {
        self.count
    }

    /// The stream of sample `index` (0..count) of the set in pixel `pixel`.
    #[inline]
    pub fn stream(&self, pixel: u64, local: u32) -> SampleStream {
        if self.pattern == Pattern::Independent {
            return SampleStream::independent(*self, pixel, (self.first + local) as u64);
        }
        let pixel_key = mix64(self.key.wrapping_add(pixel));
        let sample_key = derive(pixel_key, 0x9E37_79B9_0000_0000 | local as u64);
        // The orthogonal array's row is the same in every dimension: draw it once.
        let index = match self.pattern {
            Pattern::Orthogonal { .. } => permute(local, self.b, derive(pixel_key, u64::MAX)),
            _ => local,
        };
        SampleStream {
            set: *self,
            pixel_key,
            sample_key,
            local,
            index,
            dimension: 0,
        }
    }
}

/// The random stream of one camera sample: `next_1d` and `next_2d` read its dimensions in
/// order.
#[derive(Clone, Debug)]
pub struct SampleStream {
    set: SampleSet,
    pixel_key: u64,
    /// Independent: the key of every value; otherwise the key of the jitters.
    sample_key: u64,
    /// The sample's index in its set.
    local: u32,
    /// The index the pattern reads: `local`, or for orthogonal its row of the array.
    index: u32,
    dimension: u32,
}

impl SampleStream {
    /// An independent stream: a counter-based hash of (seed, pixel, sample, dimension).
    pub fn new(seed: u64, pixel_index: u64, sample_index: u64) -> Self {
        Self::independent(
            Pattern::Independent.set(seed, 0, 0, 1),
            pixel_index,
            sample_index,
        )
    }

    /// The independent stream of an independent set (whose key holds the seed's hash).
    #[inline]
    fn independent(set: SampleSet, pixel_index: u64, sample_index: u64) -> Self {
        let key = mix64(
            set.key.wrapping_add(pixel_index)
                ^ mix64(sample_index.wrapping_mul(0xD6E8_FEB8_6659_FD93)),
        );
        SampleStream {
            set,
            pixel_key: 0,
            sample_key: key,
            local: 0,
            index: 0,
            dimension: 0,
        }
    }

    /// The next dimension's permutation key.
    #[inline]
    fn dimension_key(&self, d: u32, salt: u64) -> u64 {
        derive(self.pixel_key, ((d as u64) << 8) | salt)
    }

    #[inline]
    fn jitter(&self, jitter: bool, d: u32, axis: u64) -> f32 {
        if jitter {
            unit(derive(self.sample_key, ((d as u64) << 2) | axis))
        } else {
            0.5
        }
    }

    /// Dimensions drawn so far: a deterministic measure of the work a sample took (each
    /// bounce draws a few), which adaptive sampling weighs a pixel's samples by.
    #[inline]
    pub fn dimensions(&self) -> u32 {
        self.dimension
    }

    /// A uniform number in [0, 1).
    #[inline(always)]
    pub fn next_1d(&mut self) -> f32 {
        if self.set.pattern == Pattern::Independent {
            // The common case stays a few instructions inline.
            let d = self.dimension;
            self.dimension += 1;
            unit(derive(self.sample_key, d as u64))
        } else {
            self.next_1d_patterned()
        }
    }

    #[inline(always)]
    pub fn next_2d(&mut self) -> Vec2 {
        if self.set.pattern == Pattern::Independent {
            let x = self.next_1d();
            Vec2::new(x, self.next_1d())
        } else {
            self.next_2d_patterned()
        }
    }

    /// Passes over the dimension `next_1d` would read, leaving the stream where it would be
    /// (an independent stream only moves its counter: no hash is made).
    #[inline(always)]
    pub fn skip_1d(&mut self) {
        if self.set.pattern == Pattern::Independent {
            self.dimension += 1;
        } else {
            self.next_1d_patterned();
        }
    }

    /// Passes over the pair `next_2d` would read, as [`Self::skip_1d`].
    #[inline(always)]
    pub fn skip_2d(&mut self) {
        if self.set.pattern == Pattern::Independent {
            self.dimension += 2;
        } else {
            self.next_2d_patterned();
        }
    }

    #[inline(never)]
    fn next_1d_patterned(&mut self) -> f32 {
        let d = self.dimension;
        let set = self.set;
        let n = set.count;
        match set.pattern {
            Pattern::Independent => {
                self.dimension += 1;
                unit(derive(self.sample_key, d as u64))
            }
            Pattern::Stratified { jitter } | Pattern::MultiJitter { jitter } => {
                self.dimension += 1;
                let p = permute(self.index, n, self.dimension_key(d, 1));
                stratum(p, self.jitter(jitter, d, 0), n)
            }
            Pattern::Orthogonal { jitter } => {
                self.dimension += 1;
                self.orthogonal(d, jitter)
            }
            Pattern::LowDiscrepancy => {
                self.dimension += 1;
                let key = self.dimension_key(d, 2);
                let i = permute(self.index, set.a, key);
                bits_unit(i.reverse_bits() ^ (mix64(key) as u32))
            }
            Pattern::Sobol => {
                self.dimension += 1;
                self.sobol(d)
            }
        }
    }

    #[inline(never)]
    fn next_2d_patterned(&mut self) -> Vec2 {
        let d = self.dimension;
        let set = self.set;
        match set.pattern {
            Pattern::Independent | Pattern::Orthogonal { .. } => {
                let x = self.next_1d();
                Vec2::new(x, self.next_1d())
            }
            Pattern::Stratified { jitter } => {
                self.dimension += 1;
                let (cols, rows) = (set.a, set.b);
                let p = permute(self.index, cols * rows, self.dimension_key(d, 3));
                Vec2::new(
                    stratum(p % cols, self.jitter(jitter, d, 0), cols),
                    stratum(p / cols, self.jitter(jitter, d, 1), rows),
                )
            }
            Pattern::MultiJitter { jitter } => {
                self.dimension += 1;
                let (cols, rows) = (set.a, set.b);
                let s = permute(self.index, cols * rows, self.dimension_key(d, 4));
                let (x, y) = (s % cols, s / cols);
                // The sub-column of a sample follows its row and the sub-row its column, so
                // that each axis is also cut into cols·rows strata.
                let sx = permute(x, cols, self.dimension_key(d, 5));
                let sy = permute(y, rows, self.dimension_key(d, 6));
                let fx = (x as f32 + (sy as f32 + self.jitter(jitter, d, 0)) / rows as f32)
                    / cols as f32;
                let fy = (y as f32 + (sx as f32 + self.jitter(jitter, d, 1)) / cols as f32)
                    / rows as f32;
                Vec2::new(fx.min(BELOW_ONE), fy.min(BELOW_ONE))
            }
            Pattern::LowDiscrepancy => {
                self.dimension += 1;
                let key = self.dimension_key(d, 7);
                let i = permute(self.index, set.a, key);
                let scramble = mix64(key);
                Vec2::new(
                    bits_unit(i.reverse_bits() ^ scramble as u32),
                    bits_unit(sobol_second(i) ^ (scramble >> 32) as u32),
                )
            }
            Pattern::Sobol => {
                // A pair from one 4D block of the sequence: start it on an even dimension.
                let d = d.next_multiple_of(2);
                self.dimension = d + 2;
                Vec2::new(self.sobol(d), self.sobol(d + 1))
            }
        }
    }

    /// Bose's orthogonal array OA(p², p + 1, p, 2): row (a0, a1), column c is a0, a1 or
    /// a0 + (c − 1)·a1 mod p. Dimension d takes column d mod (p + 1) for its stratum and
    /// its pair column for the sub-stratum, so that both 1D and paired 2D projections are
    /// stratified. Each further run of p + 1 dimensions draws its own row order (padding):
    /// reusing the columns as they are would tie, say, every bounce's light sample to the
    /// first one's when a bounce reads p + 1 dimensions.
    fn orthogonal(&self, d: u32, jitter: bool) -> f32 {
        let p = self.set.a;
        let run = d / (p + 1);
        let row = if run == 0 {
            self.index
        } else {
            permute(
                self.local,
                self.set.b,
                derive(self.pixel_key, u64::MAX - run as u64),
            )
        };
        let (a0, a1) = (row / p, row % p);
        let column = |c: u32| match c {
            0 => a0,
            1 => a1,
            c => ((a0 as u64 + (c as u64 - 1) * a1 as u64) % p as u64) as u32,
        };
        let c = d % (p + 1);
        let partner = if (c ^ 1) <= p { c ^ 1 } else { 0 };
        let strat = permute(column(c), p, self.dimension_key(d, 8));
        let sub = permute(column(partner), p, self.dimension_key(d, 9));
        let v = (strat as f32 + (sub as f32 + self.jitter(jitter, d, 0)) / p as f32) / p as f32;
        v.min(BELOW_ONE)
    }

    /// Dimension d of the Owen-scrambled Sobol sequence, seeded per pixel and batch; past
    /// the crate's 256 dimensions and 2¹⁶ samples, further seeds (independent blocks).
    fn sobol(&self, d: u32) -> f32 {
        let (block, dim) = (
            d / sobol_burley::NUM_DIMENSIONS,
            d % sobol_burley::NUM_DIMENSIONS,
        );
        let (chunk, index) = (self.index >> 16, self.index & 0xFFFF);
        let key = if block == 0 && chunk == 0 {
            self.pixel_key
        } else {
            derive(self.pixel_key, ((block as u64) << 32) | chunk as u64)
        };
        sobol_burley::sample(index, dim, (key ^ (key >> 32)) as u32)
    }
}

/// Value in stratum `s` of `n`, at `jitter` inside it.
#[inline]
fn stratum(s: u32, jitter: f32, n: u32) -> f32 {
    ((s as f32 + jitter) / n as f32).min(BELOW_ONE)
}

/// The 24 high bits of a 32-bit fixed-point number in [0, 1).
#[inline]
fn bits_unit(x: u32) -> f32 {
    (x >> 8) as f32 * (1.0 / 16_777_216.0)
}

/// Sobol's second dimension in 32-bit fixed point: its generator matrix is Pascal's
/// triangle mod 2 (each direction number is the previous one xor itself shifted by one).
#[inline]
fn sobol_second(mut i: u32) -> u32 {
    let (mut r, mut v) = (0u32, 1u32 << 31);
    while i != 0 {
        if i & 1 != 0 {
            r ^= v;
        }
        i >>= 1;
        v ^= v >> 1;
    }
    r
}

fn floor_sqrt(n: u32) -> u32 {
    let mut r = (n as f64).sqrt() as u32;
    while (r as u64 + 1) * (r as u64 + 1) <= n as u64 {
        r += 1;
    }
    while r as u64 * r as u64 > n as u64 {
        r -= 1;
    }
    r
}

fn ceil_sqrt(n: u32) -> u32 {
    let r = floor_sqrt(n);
    if r * r == n { r } else { r + 1 }
}

fn is_prime(x: u32) -> bool {
    x >= 2 && (2..).take_while(|i| i * i <= x).all(|i| x % i != 0)
}

#[cfg(test)]
mod tests {
    use super::*;

    const ALL: [Pattern; 6] = [
        Pattern::Independent,
        Pattern::Stratified { jitter: true },
        Pattern::MultiJitter { jitter: true },
        Pattern::Orthogonal { jitter: true },
        Pattern::LowDiscrepancy,
        Pattern::Sobol,
    ];

    /// Skipping a 1D or 2D draw leaves every pattern's stream where drawing it would: the
    /// numbers after it, and the dimension count, are the same.
    #[test]
    fn skipped_draws_leave_the_stream_where_draws_would() {
        for pattern in ALL {
            let set = pattern.set(3, 1, 0, 16);
            for i in 0..16 {
                let mut drawn = set.stream(77, i);
                let mut skipped = set.stream(77, i);
                let _ = drawn.next_2d();
                skipped.skip_2d();
                let _ = drawn.next_1d();
                skipped.skip_1d();
                let _ = drawn.next_2d();
                skipped.skip_2d();
                assert_eq!(drawn.dimensions(), skipped.dimensions(), "{pattern:?}");
                let after: Vec<f32> = (0..5).map(|_| drawn.next_1d()).collect();
                let after_skip: Vec<f32> = (0..5).map(|_| skipped.next_1d()).collect();
                assert_eq!(after, after_skip, "{pattern:?} sample {i}");
                assert_eq!(drawn.next_2d(), skipped.next_2d(), "{pattern:?} sample {i}");
            }
        }
    }

    #[test]
    fn independent_stream_is_deterministic_and_uniform() {
        let mut a = SampleStream::new(7, 123, 5);
        let mut b = SampleStream::new(7, 123, 5);
        let xa: Vec<f32> = (0..16).map(|_| a.next_1d()).collect();
        let xb: Vec<f32> = (0..16).map(|_| b.next_1d()).collect();
        assert_eq!(xa, xb);
        let mut c = SampleStream::new(8, 123, 5);
        assert_ne!(xa[0], c.next_1d());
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
    fn stratifying_patterns_put_one_sample_per_stratum_in_1d() {
        // A full set: each 1D projection has one sample in each of n strata.
        for (pattern, n) in [
            (Pattern::Stratified { jitter: true }, 16),
            (Pattern::MultiJitter { jitter: true }, 12),
            (Pattern::Orthogonal { jitter: true }, 25),
            (Pattern::LowDiscrepancy, 64),
            (Pattern::Sobol, 64),
        ] {
            let set = pattern.set(5, 0, 0, n);
            for pixel in [0u64, 77] {
                // Dimensions: 2D (pixel), 1D (wavelength), 2D, 1D, 2D.
                let mut cols: Vec<Vec<f32>> = vec![Vec::new(); 8];
                for i in 0..n {
                    let mut s = set.stream(pixel, i);
                    let mut k = 0;
                    for step in 0..5 {
                        if step % 2 == 0 {
                            let u = s.next_2d();
                            cols[k].push(u.x);
                            cols[k + 1].push(u.y);
                            k += 2;
                        } else {
                            cols[k].push(s.next_1d());
                            k += 1;
                        }
                    }
                }
                for (k, c) in cols.iter().enumerate() {
                    let mut strata: Vec<u32> = c.iter().map(|&v| (v * n as f32) as u32).collect();
                    assert!(c.iter().all(|v| (0.0..1.0).contains(v)));
                    strata.sort();
                    let expect: Vec<u32> = (0..n).collect();
                    // Stratified 2D axes are cut into √n strata, not n.
                    if matches!(pattern, Pattern::Stratified { .. }) && k != 2 && k != 5 {
                        let r = ceil_sqrt(n);
                        let mut coarse: Vec<u32> =
                            c.iter().map(|&v| (v * r as f32) as u32).collect();
                        coarse.sort();
                        let e: Vec<u32> = (0..n).map(|i| i / r).collect();
                        assert_eq!(coarse, e, "{pattern:?} dim {k}");
                    } else {
                        assert_eq!(strata, expect, "{pattern:?} dim {k} pixel {pixel}");
                    }
                }
            }
        }
    }

    #[test]
    fn paired_dimensions_are_stratified_in_2d() {
        // The first 2D request (the pixel position): a full set covers every cell of the
        // √n × √n grid once (multijitter: its cols × rows grid).
        for (pattern, n, cols, rows) in [
            (Pattern::Stratified { jitter: true }, 16, 4, 4),
            (Pattern::MultiJitter { jitter: true }, 12, 4, 3),
            (Pattern::Orthogonal { jitter: true }, 49, 7, 7),
            (Pattern::LowDiscrepancy, 16, 4, 4),
            (Pattern::Sobol, 64, 8, 8),
        ] {
            let set = pattern.set(9, 1, 0, n);
            let mut cells: Vec<u32> = (0..n)
                .map(|i| {
                    let u = set.stream(3, i).next_2d();
                    (u.y * rows as f32) as u32 * cols + (u.x * cols as f32) as u32
                })
                .collect();
            cells.sort();
            assert_eq!(cells, (0..n).collect::<Vec<_>>(), "{pattern:?}");
        }
    }

    #[test]
    fn every_pattern_is_uniform_over_randomizations_even_in_partial_sets() {
        // Mean and variance of one sample's values over many pixels (independent
        // randomizations), for a set smaller than the pattern's grid (a batch of 7).
        for pattern in ALL {
            let set = pattern.set(2, 0, 0, 7);
            let n = 40_000u64;
            let mut sums = [0.0f64; 6];
            let mut sq = [0.0f64; 6];
            for pixel in 0..n {
                let mut s = set.stream(pixel, 5);
                let v = [
                    s.next_1d(),
                    s.next_2d().x,
                    s.next_1d(),
                    {
                        let u = s.next_2d();
                        u.y
                    },
                    s.next_1d(),
                    s.next_1d(),
                ];
                for k in 0..6 {
                    sums[k] += v[k] as f64;
                    sq[k] += (v[k] as f64).powi(2);
                }
            }
            for k in 0..6 {
                let mean = sums[k] / n as f64;
                let var = sq[k] / n as f64 - mean * mean;
                assert!(
                    (mean - 0.5).abs() < 4.5 * (1.0 / 12.0 / n as f64).sqrt(),
                    "{pattern:?} value {k}: mean {mean}"
                );
                assert!(
                    (var - 1.0 / 12.0).abs() < 4e-3,
                    "{pattern:?} value {k}: var {var}"
                );
            }
        }
    }

    #[test]
    fn batches_and_pixels_are_different_randomizations() {
        for pattern in ALL {
            let a = pattern.set(1, 0, 0, 16).stream(5, 2).next_1d();
            let b = pattern.set(1, 1, 16, 16).stream(5, 2).next_1d();
            let c = pattern.set(1, 0, 0, 16).stream(6, 2).next_1d();
            let d = pattern.set(2, 0, 0, 16).stream(5, 2).next_1d();
            assert!(a != b && a != c && a != d, "{pattern:?}: {a} {b} {c} {d}");
            assert_eq!(a, pattern.set(1, 0, 0, 16).stream(5, 2).next_1d());
        }
    }

    #[test]
    fn sobol_blocks_beyond_the_crate_limits_stay_in_range() {
        let set = Pattern::Sobol.set(0, 0, 0, 70_000);
        let mut s = set.stream(0, 69_999);
        for _ in 0..600 {
            assert!((0.0..1.0).contains(&s.next_1d()));
        }
    }
}
