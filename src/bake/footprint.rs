//! A texel's value is the pigment's mean over the texel's footprint, not its value at the
//! texel's centre.
//!
//! Mitsuba reads a bitmap bilinearly between texel centres. Point-sampled texels put a sharp
//! edge of the pattern (a checker's, a colour map's step) anywhere between the two centres
//! around it: the reconstructed edge sits midway between them, up to half a texel from
//! where the pattern has it, and the same shift runs along the whole edge (a checker's edges
//! are axis-aligned in a chart), so a render's area means go off by the shift times the
//! contrast. With footprint means, linear interpolation keeps the area on each side of the
//! edge: the mean of the reconstruction over any stretch of whole texels is the pattern's.
//!
//! Where the pattern is smooth, the mean and the centre value agree to second order, so only
//! texels where the centres' second difference across or along the row (a ring of centres
//! one texel outside the grid included) is above [`EDGE`] are averaged: a step, not a
//! gradient, over [`SAMPLES`] points of a Hammersley
//! set (its projections on either axis are evenly spaced, so an axis-aligned edge's area is
//! right to 1/(2·SAMPLES) of a texel).

use glam::DVec3;
use rayon::prelude::*;

/// The second difference of linear RGB over three centres above which a texel is averaged.
/// Where a pattern is smooth, centre and mean differ by about a 24th of it (under 8-bit
/// rounding below this); a noise pattern's (granite's) is mostly under it at the texel
/// spacing the bake chooses, a step of the pattern's colours above it is its height.
pub const EDGE: f64 = 0.1;
/// Points a texel is averaged over (an axis-aligned edge's area right to 1/64 of a texel).
pub const SAMPLES: u32 = 32;

/// The `i`-th of [`SAMPLES`] Hammersley points in the unit square.
pub fn hammersley(i: u32) -> (f64, f64) {
    let n = SAMPLES as f64;
    let bits = SAMPLES.trailing_zeros();
    let reversed = i.reverse_bits() >> (32 - bits);
    ((i as f64 + 0.5) / n, (reversed as f64 + 0.5) / n)
}

/// The texels of an `nx × ny` grid, rows from the top: `at(x, y)` is the world point at
/// continuous texel coordinates (texel (i, j) covers [i, i+1] × [j, j+1]; the ring just
/// outside the grid is asked for too), `rgb` the pigment there.
pub fn texels<A, C>(nx: usize, ny: usize, at: &A, rgb: &C) -> Vec<[f32; 3]>
where
    A: Fn(f64, f64) -> DVec3 + Sync,
    C: Fn(DVec3) -> [f64; 3] + Sync,
{
    // Centres with a ring: index (x + 1, y + 1) for x in -1..=nx.
    let (rw, rh) = (nx + 2, ny + 2);
    let centres: Vec<[f64; 3]> = (0..rw * rh)
        .into_par_iter()
        .map(|k| {
            let (x, y) = ((k % rw) as f64 - 0.5, (k / rw) as f64 - 0.5);
            rgb(at(x, y))
        })
        .collect();
    let bent = |a: &[f64; 3], c: &[f64; 3], b: &[f64; 3]| {
        (0..3).any(|k| (a[k] - 2.0 * c[k] + b[k]).abs() > EDGE)
    };
    (0..nx * ny)
        .into_par_iter()
        .map(|k| {
            let (x, y) = (k % nx, k / nx);
            let c = &centres[(y + 1) * rw + x + 1];
            let edge = bent(
                &centres[(y + 1) * rw + x],
                c,
                &centres[(y + 1) * rw + x + 2],
            ) || bent(&centres[y * rw + x + 1], c, &centres[(y + 2) * rw + x + 1]);
            let v = if edge {
                let mut sum = [0.0; 3];
                for i in 0..SAMPLES {
                    let (sx, sy) = hammersley(i);
                    let s = rgb(at(x as f64 + sx, y as f64 + sy));
                    for ch in 0..3 {
                        sum[ch] += s[ch];
                    }
                }
                sum.map(|s| s / SAMPLES as f64)
            } else {
                *c
            };
            v.map(|c| c as f32)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A step at x = e (0 left, 1 right) over a row of texels.
    fn step_row(e: f64) -> Vec<f64> {
        let at = |x: f64, y: f64| DVec3::new(x, y, 0.0);
        let rgb = |p: DVec3| [if p.x >= e { 1.0 } else { 0.0 }; 3];
        texels(12, 3, &at, &rgb)
            .iter()
            .skip(12)
            .take(12)
            .map(|t| t[0] as f64)
            .collect()
    }

    #[test]
    fn a_step_keeps_its_area_under_bilinear_reconstruction() {
        for e in [5.0, 5.1, 5.37, 5.5, 5.9, 6.0 - 1e-9] {
            let row = step_row(e);
            // The mean over the centres 0.5 … 11.5 of the piecewise-linear reconstruction.
            let area: f64 = row.windows(2).map(|w| 0.5 * (w[0] + w[1])).sum();
            let want = 11.5 - e;
            assert!(
                (area - want).abs() <= 0.5 / SAMPLES as f64 + 1e-9,
                "edge at {e}: area {area}, the step's {want} ({row:?})"
            );
            // Point samples at the centres put the edge midway between them: off by up to
            // half a texel.
            let point: f64 = (0..11)
                .map(|i| {
                    let v = |c: f64| if c >= e { 1.0 } else { 0.0 };
                    0.5 * (v(i as f64 + 0.5) + v(i as f64 + 1.5))
                })
                .sum();
            if (e - e.round()).abs() > 0.3 {
                assert!((point - want).abs() > 0.2, "edge at {e}: {point} vs {want}");
            }
        }
    }

    #[test]
    fn smooth_texels_keep_their_centre_values() {
        let at = |x: f64, y: f64| DVec3::new(x, y, 0.0);
        let rgb = |p: DVec3| [1e-4 * p.x, 1e-4 * p.y, 0.5];
        let t = texels(8, 8, &at, &rgb);
        for (k, v) in t.iter().enumerate() {
            let (x, y) = ((k % 8) as f64 + 0.5, (k / 8) as f64 + 0.5);
            assert_eq!(*v, [1e-4 * x, 1e-4 * y, 0.5].map(|c| c as f32));
        }
    }

    #[test]
    fn hammersley_projections_are_evenly_spaced() {
        let mut xs: Vec<f64> = (0..SAMPLES).map(|i| hammersley(i).0).collect();
        let mut ys: Vec<f64> = (0..SAMPLES).map(|i| hammersley(i).1).collect();
        xs.sort_by(f64::total_cmp);
        ys.sort_by(f64::total_cmp);
        for (k, (x, y)) in xs.iter().zip(&ys).enumerate() {
            let want = (k as f64 + 0.5) / SAMPLES as f64;
            assert!((x - want).abs() < 1e-12 && (y - want).abs() < 1e-12);
        }
    }
}
