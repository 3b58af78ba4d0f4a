//! The RGB → Jakob–Hanika coefficient table every RGB reflectance is read through (constant
//! colours, bitmap texels, environment maps, mesh colours, RGB grid voxels), as Mitsuba reads
//! its own table for all of them: a solve per colour costs ~10 µs, a lookup ~20 ns, and the
//! table's interpolated coefficients are what Mitsuba renders. (They can differ from the exact
//! solve by much more than interpolation error: near white the fit can land on another family
//! of sigmoids: (0.99, 0.999, 0.99) solves to a narrow hump that falls to 0 at 360 and 830 nm,
//! the table, like Mitsuba's, holds a nearly flat 0.996; a bright medium scattering many
//! times makes the difference visible.)
//!
//! The table is spektral's own, solved by its own solver (`jakob_hanika::table_column`):
//! for each largest channel l, the other two channels as fractions x, y ∈ [0, 1] of it
//! (64 steps each) and 64 brightness levels spaced by smoothstep², the coefficients of the
//! colour with channel l at that level. Lookups are trilinear in (x, y, level), keyed on the
//! largest channel, as Jakob and Hanika's (and Mitsuba's) tables are read.
//!
//! Building it takes a few seconds of CPU, so it is built once, at first use, and kept
//! under the user's cache directory (`$XDG_CACHE_HOME/spektral`, else `~/.cache/spektral`;
//! `SPEKTRAL_CACHE_DIR` overrides). A cache file that is missing, truncated or from another
//! build of the table is rebuilt; a cache directory that cannot be written only costs the
//! rebuild in every process.

use super::jakob_hanika::{grey_coefficients, table_column, table_level};
use rayon::prelude::*;
use std::sync::OnceLock;

/// Levels per axis.
pub const RES: usize = 64;
/// Floats in the table: 3 largest channels × RES³ nodes × 3 coefficients.
const LEN: usize = 3 * RES * RES * RES * 3;
/// The cache file's header: the format and the solver's settings. Change it whenever the
/// solver or the layout changes, so old caches are rebuilt.
const MAGIC: &[u8; 16] = b"spektral-jh64-v1";

pub struct CoefficientTable {
    /// The brightness of each level (of the largest channel).
    levels: [f32; RES],
    /// Node (l, z, y, x) holds 3 nm-domain coefficients at `3·(((l·RES + z)·RES + y)·RES + x)`.
    data: Vec<f32>,
}

impl CoefficientTable {
    /// Solves the whole table (all columns in parallel).
    pub fn build() -> CoefficientTable {
        let levels: [f32; RES] = std::array::from_fn(|k| table_level(k, RES));
        let levels64 = levels.map(|v| v as f64);
        let start = RES / 5;
        // One job per (l, y) row of columns.
        let rows: Vec<Vec<[f64; 3]>> = (0..3 * RES)
            .into_par_iter()
            .map(|ly| {
                let (l, y) = (ly / RES, ly % RES);
                let mut row = Vec::with_capacity(RES * RES);
                for x in 0..RES {
                    let mut ratios = [0.0; 3];
                    ratios[l] = 1.0;
                    ratios[(l + 1) % 3] = x as f64 / (RES - 1) as f64;
                    ratios[(l + 2) % 3] = y as f64 / (RES - 1) as f64;
                    row.extend(table_column(ratios, &levels64, start));
                }
                row
            })
            .collect();
        let mut data = vec![0.0f32; LEN];
        for (ly, row) in rows.iter().enumerate() {
            let (l, y) = (ly / RES, ly % RES);
            for x in 0..RES {
                for z in 0..RES {
                    let c = row[x * RES + z];
                    let i = 3 * (((l * RES + z) * RES + y) * RES + x);
                    for k in 0..3 {
                        data[i + k] = c[k] as f32;
                    }
                }
            }
        }
        CoefficientTable { levels, data }
    }

    /// The nm-domain coefficients of a linear sRGB reflectance (clamped to [0, 1]; NaN
    /// counts as 0): a grey's exact closed form, any other colour trilinear in the table.
    /// (Mitsuba 3.9.1 does the same: a grey 0.99, as a constant or a texel, evaluates to
    /// 0.99 at every wavelength, where interpolating grey nodes gives 0.9895..0.9902.)
    #[inline]
    pub fn fetch(&self, rgb: [f32; 3]) -> [f32; 3] {
        let rgb = rgb.map(|v| if v > 0.0 { v.min(1.0) } else { 0.0 });
        if rgb[0] == rgb[1] && rgb[1] == rgb[2] {
            return grey_coefficients(rgb[0] as f64).map(|c| c as f32);
        }
        // The largest channel (the last of equal ones, as the reference lookup does).
        let mut l = 0;
        for j in 1..3 {
            if rgb[j] >= rgb[l] {
                l = j;
            }
        }
        let z = rgb[l];
        let n = (RES - 1) as f32;
        let x = rgb[(l + 1) % 3] / z * n;
        let y = rgb[(l + 2) % 3] / z * n;
        let xi = (x as usize).min(RES - 2);
        let yi = (y as usize).min(RES - 2);
        let zi = self.interval(z);
        let (x1, y1) = (x - xi as f32, y - yi as f32);
        let z1 = (z - self.levels[zi]) / (self.levels[zi + 1] - self.levels[zi]);
        let (x0, y0, z0) = (1.0 - x1, 1.0 - y1, 1.0 - z1);
        let base = 3 * (((l * RES + zi) * RES + yi) * RES + xi);
        let (dx, dy, dz) = (3, 3 * RES, 3 * RES * RES);
        // One bounds check for the 8 nodes (the slice's length is a constant).
        let d = &self.data[base..base + dz + dy + dx + 3];
        std::array::from_fn(|o| {
            let lerp_x = |o: usize| d[o] * x0 + d[o + dx] * x1;
            let near = lerp_x(o) * y0 + lerp_x(o + dy) * y1;
            let far = lerp_x(o + dz) * y0 + lerp_x(o + dz + dy) * y1;
            near * z0 + far * z1
        })
    }

    /// The level interval [k, k+1] holding `z` (k ≤ RES − 2).
    fn interval(&self, z: f32) -> usize {
        // The last level ≤ z (the levels are sorted and start at 0), by a binary search
        // whose steps compile to conditional moves: a branching search mispredicts on every
        // texel of a photo, and counting all 64 levels cost ~100 instructions a texel.
        const _: () = assert!(RES.is_power_of_two());
        let mut k = 0;
        let mut step = RES / 2;
        while step > 0 {
            k += if self.levels[k + step] <= z { step } else { 0 };
            step /= 2;
        }
        k.min(RES - 2)
    }

    fn to_bytes(&self) -> Vec<u8> {
        let mut out = Vec::with_capacity(MAGIC.len() + 4 * (RES + LEN));
        out.extend_from_slice(MAGIC);
        for v in self.levels.iter().chain(&self.data) {
            out.extend_from_slice(&v.to_le_bytes());
        }
        out
    }

    /// The table in `len` bytes of `source` (as `to_bytes` wrote it), or None for anything
    /// else. The coefficients are read straight into the table's floats, not parsed one by
    /// one: every scene with a colour reads 2.4 M of them (that parse cost ~57 M
    /// instructions, 0.03 s of a 0.05 s `spektral info`).
    fn read_from(mut source: impl std::io::Read, len: u64) -> Option<CoefficientTable> {
        if len != (MAGIC.len() + 4 * (RES + LEN)) as u64 {
            return None;
        }
        let mut head = [0u8; MAGIC.len() + 4 * RES];
        source.read_exact(&mut head).ok()?;
        let (magic, levels) = head.split_at(MAGIC.len());
        if magic != MAGIC {
            return None;
        }
        let levels: [f32; RES] =
            std::array::from_fn(|k| f32::from_le_bytes([0, 1, 2, 3].map(|b| levels[4 * k + b])));
        let expected: [f32; RES] = std::array::from_fn(|k| table_level(k, RES));
        if levels != expected {
            return None;
        }
        let mut data = vec![0.0f32; LEN];
        source
            .read_exact(bytemuck::cast_slice_mut(data.as_mut_slice()))
            .ok()?;
        if cfg!(target_endian = "big") {
            for v in &mut data {
                *v = f32::from_bits(u32::from_le(v.to_bits()));
            }
        }
        // Counting (not `all`) lets the check run vectorised over the whole table.
        let non_finite = data.iter().filter(|v| !v.is_finite()).count();
        (non_finite == 0).then_some(CoefficientTable { levels, data })
    }

    #[cfg(test)]
    fn from_bytes(bytes: &[u8]) -> Option<CoefficientTable> {
        Self::read_from(bytes, bytes.len() as u64)
    }
}

/// Loads the cached table, or builds it and caches it (written to a temporary file and
/// renamed, so a concurrent reader never sees half a table).
fn load_or_build() -> CoefficientTable {
    let path = crate::files::cache_path("rgb-coefficients-64.bin");
    if let Some(t) = path.as_ref().and_then(|p| {
        let file = std::fs::File::open(p).ok()?;
        let len = file.metadata().ok()?.len();
        CoefficientTable::read_from(file, len)
    }) {
        return t;
    }
    let table = CoefficientTable::build();
    if let Some(p) = path {
        crate::files::write_cache(&p, &table.to_bytes());
    }
    table
}

/// The process's table (loaded or built on first call).
pub fn table() -> &'static CoefficientTable {
    static T: OnceLock<CoefficientTable> = OnceLock::new();
    T.get_or_init(load_or_build)
}

/// Coefficients for a linear sRGB reflectance from the table (see [`CoefficientTable::fetch`]).
#[inline]
pub fn fetch(rgb: [f32; 3]) -> [f32; 3] {
    table().fetch(rgb)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spectral::jakob_hanika::{coefficients_to_rgb, fit, sigmoid_eval};

    /// The binary search finds the interval counting the levels ≤ z finds.
    #[test]
    fn interval_is_the_count_of_levels_below() {
        let t = table();
        let count = |z: f32| {
            let above: usize = t.levels.iter().map(|&v| (v <= z) as usize).sum();
            above.saturating_sub(1).min(RES - 2)
        };
        let mut zs: Vec<f32> = (0..=100_000).map(|i| i as f32 / 100_000.0).collect();
        for &v in &t.levels {
            zs.extend([
                v,
                f32::from_bits(v.to_bits().saturating_sub(1)),
                f32::from_bits(v.to_bits() + 1),
            ]);
        }
        for z in zs {
            assert_eq!(t.interval(z), count(z), "z = {z}");
        }
    }

    fn max_diff(a: [f32; 3], b: [f32; 3]) -> f32 {
        (360..=830)
            .step_by(5)
            .map(|l| (sigmoid_eval(a, l as f32) - sigmoid_eval(b, l as f32)).abs())
            .fold(0.0, f32::max)
    }

    /// The table against the exact solve on colours between its nodes. Trilinear
    /// interpolation of coefficients is not exact: where the sigmoid is steep (saturated
    /// colours near the gamut's edge) the spectra differ by up to ~0.015 (Mitsuba's table
    /// reads the same there, tests/spectral_jakob_hanika.rs), elsewhere far less; the
    /// colours they reproduce stay within 0.005.
    #[test]
    fn lookups_agree_with_the_exact_solve() {
        let t = table();
        let mut worst = (0.0f32, [0.0f32; 3]);
        let mut worst_rgb = 0.0f64;
        let mut diffs = Vec::new();
        // A deterministic spread of colours, avoiding the out-of-gamut edges (a channel
        // at 0 or 1 exactly), where no exact solution exists.
        let mut s = 0x2545f491u32;
        let mut next = || {
            s ^= s << 13;
            s ^= s >> 17;
            s ^= s << 5;
            0.02 + 0.96 * (s as f32 / u32::MAX as f32)
        };
        for _ in 0..400 {
            let rgb = [next(), next(), next()];
            let want = fit(rgb.map(f64::from)).map(|v| v as f32);
            let got = t.fetch(rgb);
            let d = max_diff(got, want);
            diffs.push(d);
            if d > worst.0 {
                worst = (d, rgb);
            }
            let back = coefficients_to_rgb(got.map(f64::from));
            for k in 0..3 {
                worst_rgb = worst_rgb.max((back[k] - rgb[k] as f64).abs());
            }
        }
        diffs.sort_by(f32::total_cmp);
        let median = diffs[diffs.len() / 2];
        eprintln!(
            "table vs exact: median {median:.2e}, worst {:.2e} at {:?}; colour {worst_rgb:.2e}",
            worst.0, worst.1
        );
        assert!(median < 2e-3, "median spectral difference {median}");
        assert!(
            worst.0 < 0.02,
            "spectra differ by {} at {:?}",
            worst.0,
            worst.1
        );
        assert!(worst_rgb < 0.005, "colour reproduced within {worst_rgb}");
    }

    #[test]
    fn nodes_hold_their_colours_and_black_and_clamping_are_handled() {
        let t = table();
        // A node's own colour is returned exactly from that node.
        let (l, z, y, x) = (1, 40, 20, 50);
        let b = t.levels[z];
        let mut rgb = [0.0f32; 3];
        rgb[l] = b;
        rgb[(l + 1) % 3] = x as f32 / 63.0 * b;
        rgb[(l + 2) % 3] = y as f32 / 63.0 * b;
        let i = 3 * (((l * RES + z) * RES + y) * RES + x);
        let node = [t.data[i], t.data[i + 1], t.data[i + 2]];
        assert!(max_diff(t.fetch(rgb), node) < 1e-4);
        // Values outside [0, 1] clamp; NaN is 0.
        assert_eq!(t.fetch([2.0, 0.5, -1.0]), t.fetch([1.0, 0.5, 0.0]));
        assert_eq!(t.fetch([f32::NAN, 0.5, 0.25]), t.fetch([0.0, 0.5, 0.25]));
        // Greys (black and white too, also after clamping) are exact and flat, as Mitsuba's
        // (coefficients (0, 0, 4.92469) for 0.99, ±8192 for white and black).
        let g = t.fetch([0.99; 3]);
        assert!(
            g[0] == 0.0 && g[1] == 0.0 && (g[2] - 4.92469).abs() < 1e-4,
            "{g:?}"
        );
        assert_eq!(t.fetch([0.0; 3]), [0.0, 0.0, -8192.0]);
        assert_eq!(t.fetch([3.0, 1.0, 1.5]), [0.0, 0.0, 8192.0]);
        for v in [0.2f32, 0.5, 0.8] {
            let g = t.fetch([v; 3]);
            for l in (360..=830).step_by(50) {
                assert!((sigmoid_eval(g, l as f32) - v).abs() < 1e-6);
            }
        }
        // Near white, off grey: the nearly flat spectrum Mitsuba's table holds (mean 0.99569,
        // least 0.97421 over 360..830 nm at 5 nm, evaluated in Mitsuba 3.9.1), not the exact
        // solve's narrow hump (mean 0.64).
        let c = t.fetch([0.99, 0.999, 0.99]);
        let v: Vec<f32> = (360..=830)
            .step_by(5)
            .map(|l| sigmoid_eval(c, l as f32))
            .collect();
        let mean = v.iter().sum::<f32>() / v.len() as f32;
        let least = v.iter().cloned().fold(1.0, f32::min);
        assert!((mean - 0.99569).abs() < 5e-4, "mean {mean}");
        assert!((least - 0.97421).abs() < 6e-3, "least {least}");
    }

    #[test]
    fn cache_round_trips_and_rejects_other_tables() {
        let t = table();
        let bytes = t.to_bytes();
        let back = CoefficientTable::from_bytes(&bytes).expect("round trip");
        assert_eq!(back.data, t.data);
        assert!(CoefficientTable::from_bytes(&bytes[..bytes.len() - 4]).is_none());
        let mut other = bytes.clone();
        other[15] = b'0';
        assert!(CoefficientTable::from_bytes(&other).is_none());
        // A damaged coefficient (a NaN where a float was) is refused too.
        let mut damaged = bytes.clone();
        let at = bytes.len() - 4 * 1000;
        damaged[at..at + 4].copy_from_slice(&f32::NAN.to_le_bytes());
        assert!(CoefficientTable::from_bytes(&damaged).is_none());
    }
}
