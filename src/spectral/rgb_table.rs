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
//!
//! The cached table is read a slab at a time (one largest channel at one level: 48 KB of
//! the 9.4 MB), when a lookup first needs it: a scene with a few colours reads a few slabs,
//! where reading and checking the whole file was most of a small scene's `spektral info`
//! (~9 M instructions and 2,300 page faults of its ~10 M and 2,500). The file is mapped
//! into memory (read-only, for the rest of the process), so a slab is the file's own
//! pages, brought in by the kernel when the slab is first checked: nothing allocated,
//! zeroed or copied (a mesh with per-face colours reads ~115 slabs). A slab that is not
//! whole and finite (a cache damaged after its header was checked) makes the process
//! solve the table as if the cache were missing, and rewrite it: the values are the same
//! either way, so every lookup of the run agrees with every other. (The cache is replaced
//! by renaming a new file over it, which leaves a mapped file's pages as they were.)

use super::jakob_hanika::{grey_coefficients, table_column, table_level};
use rayon::prelude::*;
use std::io::{Read, Seek, SeekFrom};
use std::sync::{Mutex, OnceLock};

/// Levels per axis.
pub const RES: usize = 64;
/// Floats in one slab: the RES × RES nodes of one largest channel at one level, 3 each.
const SLAB: usize = RES * RES * 3;
/// Slabs in the table: 3 largest channels × RES levels.
const SLABS: usize = 3 * RES;
/// Floats in the table.
const LEN: usize = SLABS * SLAB;
/// The cache file's header: the format and the solver's settings. Change it whenever the
/// solver or the layout changes, so old caches are rebuilt.
const MAGIC: &[u8; 16] = b"spektral-jh64-v1";
/// Bytes before the first coefficient: the magic and the levels.
const HEAD: usize = MAGIC.len() + 4 * RES;

/// Where slabs not yet read come from, when the cache file is not mapped.
trait SlabSource: Read + Seek + Send {}
impl<T: Read + Seek + Send> SlabSource for T {}

/// Where the slabs of a cached table come from.
enum Source {
    /// The cache file's bytes, mapped for the life of the process.
    Mapped(&'static [u8]),
    Reader(Mutex<Box<dyn SlabSource>>),
}

/// A slab read: its own floats, or the mapped file's.
enum Slab {
    Owned(Box<[f32; SLAB]>),
    Mapped(&'static [f32; SLAB]),
}

impl Slab {
    #[inline]
    fn floats(&self) -> &[f32; SLAB] {
        match self {
            Slab::Owned(b) => b,
            Slab::Mapped(m) => m,
        }
    }
}

pub struct CoefficientTable {
    /// The brightness of each level (of the largest channel).
    levels: [f32; RES],
    /// Slab `l·RES + z` holds node (l, z, y, x)'s 3 nm-domain coefficients at `3·(y·RES + x)`.
    slabs: Box<[OnceLock<Slab>]>,
    /// The cache file the slabs are read from (None once every slab is known).
    source: Option<Source>,
    /// The whole table solved in this process, when a slab of the source could not be read.
    solved: OnceLock<Vec<f32>>,
    /// How the table is solved (the solver; a cheap stand-in in tests).
    solve: fn() -> Vec<f32>,
    /// Where a solved table is cached (None: not written).
    cache: Option<std::path::PathBuf>,
}

/// Every node's coefficients, in slab order: one job per (l, y) row of columns, in
/// parallel, or on this thread alone (a slab solved inside a lookup may be inside a rayon
/// job whose thread would otherwise steal another lookup waiting for this very slab).
fn solve(parallel: bool) -> Vec<f32> {
    let levels = levels().map(|v| v as f64);
    let start = RES / 5;
    let row = |ly: usize| {
        let (l, y) = (ly / RES, ly % RES);
        let mut row = Vec::with_capacity(RES * RES);
        for x in 0..RES {
            let mut ratios = [0.0; 3];
            ratios[l] = 1.0;
            ratios[(l + 1) % 3] = x as f64 / (RES - 1) as f64;
            ratios[(l + 2) % 3] = y as f64 / (RES - 1) as f64;
            row.extend(table_column(ratios, &levels, start));
        }
        row
    };
    let rows: Vec<Vec<[f64; 3]>> = if parallel {
        (0..3 * RES).into_par_iter().map(row).collect()
    } else {
        (0..3 * RES).map(row).collect()
    };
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
    data
}

fn levels() -> [f32; RES] {
    std::array::from_fn(|k| table_level(k, RES))
}

/// One slab from `source` (at its start: HEAD bytes already read, or positioned by the
/// caller), or None if it is short or not finite.
fn read_slab(source: &mut dyn SlabSource, slab: usize) -> Option<Box<[f32; SLAB]>> {
    let mut data: Box<[f32; SLAB]> = vec![0.0f32; SLAB].into_boxed_slice().try_into().ok()?;
    source
        .seek(SeekFrom::Start((HEAD + 4 * SLAB * slab) as u64))
        .ok()?;
    source
        .read_exact(bytemuck::cast_slice_mut(&mut data[..]))
        .ok()?;
    if cfg!(target_endian = "big") {
        for v in data.iter_mut() {
            *v = f32::from_bits(u32::from_le(v.to_bits()));
        }
    }
    all_finite(&data[..]).then_some(data)
}

/// Slab `slab` of a mapped cache file's bytes, or None if it is not whole and finite.
fn mapped_slab(bytes: &'static [u8], slab: usize) -> Option<&'static [f32; SLAB]> {
    if cfg!(target_endian = "big") {
        return None;
    }
    let at = HEAD + 4 * SLAB * slab;
    let floats: &[f32] = bytemuck::try_cast_slice(bytes.get(at..at + 4 * SLAB)?).ok()?;
    let floats: &[f32; SLAB] = floats.try_into().ok()?;
    all_finite(floats).then_some(floats)
}

fn all_finite(data: &[f32]) -> bool {
    // On the bits (all exponent bits set: ±∞ or NaN), OR-ed without an early exit, so the
    // check runs vectorised (~1 instruction a float; `filter(!is_finite).count()` took 2.4).
    const EXPONENT: u32 = 0x7f80_0000;
    !data
        .iter()
        .fold(false, |bad, v| bad | (v.to_bits() & EXPONENT == EXPONENT))
}

/// The bytes of `file` (`len` of them) mapped read-only, never unmapped: the table that
/// reads them lives as long as the process.
#[cfg(all(unix, target_endian = "little"))]
fn map(file: &std::fs::File, len: usize) -> Option<&'static [u8]> {
    use std::os::fd::AsRawFd;
    // SAFETY: a private read-only mapping of an open file's first `len` bytes (its length,
    // checked by the caller); it is never unmapped, so the slice is valid for 'static.
    // The cache is replaced by renaming a new file over it, never rewritten in place.
    unsafe {
        let p = libc::mmap(
            std::ptr::null_mut(),
            len,
            libc::PROT_READ,
            libc::MAP_PRIVATE,
            file.as_raw_fd(),
            0,
        );
        if p == libc::MAP_FAILED {
            return None;
        }
        Some(std::slice::from_raw_parts(p as *const u8, len))
    }
}

#[cfg(not(all(unix, target_endian = "little")))]
fn map(_file: &std::fs::File, _len: usize) -> Option<&'static [u8]> {
    None
}

impl CoefficientTable {
    /// Solves the whole table.
    pub fn build() -> CoefficientTable {
        Self::from_solved(solve(true))
    }

    fn from_solved(data: Vec<f32>) -> CoefficientTable {
        let slabs = data
            .chunks_exact(SLAB)
            .map(|s| OnceLock::from(Slab::Owned(Box::new(<[f32; SLAB]>::try_from(s).unwrap()))))
            .collect();
        CoefficientTable {
            levels: levels(),
            slabs,
            source: None,
            solved: OnceLock::new(),
            solve: || solve(false),
            cache: None,
        }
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
        let o = 3 * (yi * RES + xi);
        let (dx, dy) = (3, 3 * RES);
        // One bounds check for the 4 nodes of each level (the slices' length is a constant).
        let near = &self.slab(l * RES + zi)[o..o + dy + dx + 3];
        let far = &self.slab(l * RES + zi + 1)[o..o + dy + dx + 3];
        std::array::from_fn(|o| {
            let lerp_x = |d: &[f32], o: usize| d[o] * x0 + d[o + dx] * x1;
            let near = lerp_x(near, o) * y0 + lerp_x(near, o + dy) * y1;
            let far = lerp_x(far, o) * y0 + lerp_x(far, o + dy) * y1;
            near * z0 + far * z1
        })
    }

    /// Slab `s` (read on first use; of a constant length, so that indexing into it needs
    /// no length loaded).
    #[inline]
    fn slab(&self, s: usize) -> &[f32; SLAB] {
        match self.slabs[s].get() {
            Some(slab) => slab.floats(),
            None => self.first_read(s),
        }
    }

    #[cold]
    fn first_read(&self, s: usize) -> &[f32; SLAB] {
        self.slabs[s]
            .get_or_init(|| {
                let read = self.source.as_ref().and_then(|source| match source {
                    Source::Mapped(bytes) => mapped_slab(bytes, s).map(Slab::Mapped),
                    Source::Reader(source) => {
                        let mut source = source.lock().unwrap_or_else(|e| e.into_inner());
                        read_slab(&mut **source, s).map(Slab::Owned)
                    }
                });
                read.unwrap_or_else(|| {
                    let solved = self.solved.get_or_init(|| {
                        let data = (self.solve)();
                        if let Some(p) = &self.cache {
                            crate::files::write_cache(p, &to_bytes(&self.levels, &data));
                        }
                        data
                    });
                    Slab::Owned(Box::new(
                        solved[s * SLAB..(s + 1) * SLAB].try_into().unwrap(),
                    ))
                })
            })
            .floats()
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

    /// Every coefficient in slab order (reading any slab not read yet).
    fn data(&self) -> Vec<f32> {
        (0..SLABS).flat_map(|s| self.slab(s).to_vec()).collect()
    }

    /// The table whose slabs `source` holds (`len` bytes, as `to_bytes` wrote them), or
    /// None if its length, magic or levels are not this build's. Only the header is read
    /// here; the slabs are read as lookups need them.
    fn read_from(mut source: Box<dyn SlabSource>, len: u64) -> Option<CoefficientTable> {
        if len != (HEAD + 4 * LEN) as u64 {
            return None;
        }
        let mut head = [0u8; HEAD];
        source.read_exact(&mut head).ok()?;
        Self::with_header(&head, Source::Reader(Mutex::new(source)))
    }

    /// The table of a mapped cache file's bytes, or None as for `read_from`.
    fn mapped(bytes: &'static [u8]) -> Option<CoefficientTable> {
        if bytes.len() != HEAD + 4 * LEN {
            return None;
        }
        Self::with_header(&bytes[..HEAD], Source::Mapped(bytes))
    }

    /// The table whose header is `head` (None if it is not this build's), its slabs from
    /// `source`.
    fn with_header(head: &[u8], source: Source) -> Option<CoefficientTable> {
        let (magic, stored) = head.split_at(MAGIC.len());
        if magic != MAGIC {
            return None;
        }
        let stored: [f32; RES] =
            std::array::from_fn(|k| f32::from_le_bytes([0, 1, 2, 3].map(|b| stored[4 * k + b])));
        if stored != levels() {
            return None;
        }
        Some(CoefficientTable {
            levels: stored,
            slabs: (0..SLABS).map(|_| OnceLock::new()).collect(),
            source: Some(source),
            solved: OnceLock::new(),
            solve: || solve(false),
            cache: None,
        })
    }
}

/// The cache file's bytes for a table of `data`.
fn to_bytes(levels: &[f32; RES], data: &[f32]) -> Vec<u8> {
    let mut out = Vec::with_capacity(HEAD + 4 * LEN);
    out.extend_from_slice(MAGIC);
    for v in levels.iter().chain(data) {
        out.extend_from_slice(&v.to_le_bytes());
    }
    out
}

/// Opens the cached table, or builds it and caches it (written to a temporary file and
/// renamed, so a concurrent reader never sees half a table; a reader that opened the old
/// file keeps reading that file).
fn load_or_build() -> CoefficientTable {
    let path = crate::files::cache_path("rgb-coefficients-64.bin");
    if let Some(mut t) = path.as_ref().and_then(|p| {
        let file = std::fs::File::open(p).ok()?;
        let len = file.metadata().ok()?.len();
        if len != (HEAD + 4 * LEN) as u64 {
            return None;
        }
        match map(&file, len as usize) {
            Some(bytes) => CoefficientTable::mapped(bytes),
            None => CoefficientTable::read_from(Box::new(file), len),
        }
    }) {
        t.cache = path;
        return t;
    }
    let table = CoefficientTable::build();
    if let Some(p) = path {
        crate::files::write_cache(&p, &to_bytes(&table.levels, &table.data()));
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
        let i = 3 * (y * RES + x);
        let slab = t.slab(l * RES + z);
        let node = [slab[i], slab[i + 1], slab[i + 2]];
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

    fn from_bytes(bytes: &[u8]) -> Option<CoefficientTable> {
        let source = Box::new(std::io::Cursor::new(bytes.to_vec()));
        CoefficientTable::read_from(source, bytes.len() as u64)
    }

    #[test]
    fn cache_round_trips_and_rejects_other_tables() {
        let t = table();
        let bytes = to_bytes(&t.levels, &t.data());
        let back = from_bytes(&bytes).expect("round trip");
        assert!(back.slabs.iter().all(|s| s.get().is_none()), "read lazily");
        assert_eq!(back.data(), t.data());
        assert!(from_bytes(&bytes[..bytes.len() - 4]).is_none());
        let mut other = bytes.clone();
        other[15] = b'0';
        assert!(from_bytes(&other).is_none());
        let mut levels = bytes.clone();
        levels[MAGIC.len() + 4 * 10] ^= 1;
        assert!(from_bytes(&levels).is_none());
    }

    /// A lookup reads only the slabs it needs; a slab damaged after the header was checked
    /// (a NaN where a float was) is not used: the process solves the table instead, and
    /// the slabs already read agree with it.
    #[test]
    fn slabs_are_read_on_demand_and_a_damaged_one_is_solved() {
        let t = table();
        let bytes = to_bytes(&t.levels, &t.data());
        let back = from_bytes(&bytes).unwrap();
        let rgb = [0.7, 0.2, 0.1];
        assert_eq!(back.fetch(rgb), t.fetch(rgb));
        let read = back.slabs.iter().filter(|s| s.get().is_some()).count();
        assert_eq!(read, 2, "one lookup reads its two levels' slabs");
        assert_eq!(back.fetch([0.3; 3]), t.fetch([0.3; 3]));
        let read_after_grey = back.slabs.iter().filter(|s| s.get().is_some()).count();
        assert_eq!(read_after_grey, 2, "a grey needs no slab");

        // Damage the slab of the lookup's far level; the stand-in solver returns the
        // table's own values (the real one takes seconds) and counts its calls.
        static SOLVES: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
        let (l, zi) = (0, t.interval(0.7));
        let s = l * RES + zi + 1;
        let mut damaged = bytes.clone();
        let at = HEAD + 4 * (SLAB * s + 100);
        damaged[at..at + 4].copy_from_slice(&f32::NAN.to_le_bytes());
        let mut source = std::io::Cursor::new(damaged.clone());
        assert!(read_slab(&mut source, s).is_none());
        assert!(read_slab(&mut source, s - 1).is_some());
        let mut back = from_bytes(&damaged).unwrap();
        back.solve = || {
            SOLVES.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
            table().data()
        };
        assert_eq!(back.fetch(rgb), t.fetch(rgb));
        assert_eq!(back.data(), t.data());
        assert_eq!(SOLVES.load(std::sync::atomic::Ordering::SeqCst), 1);
    }

    /// A cache file mapped into memory reads as the table, a slab at a time; a damaged
    /// slab of the mapping is not used, as in the file read.
    #[cfg(all(unix, target_endian = "little"))]
    #[test]
    fn a_mapped_cache_reads_as_the_table_and_its_damaged_slab_is_refused() {
        let t = table();
        let mut bytes = to_bytes(&t.levels, &t.data());
        let s = 5;
        let at = HEAD + 4 * (SLAB * s + 7);
        bytes[at..at + 4].copy_from_slice(&f32::INFINITY.to_le_bytes());
        let path = std::env::temp_dir().join(format!(
            "spektral-rgb-table-test-{}.bin",
            std::process::id()
        ));
        std::fs::write(&path, &bytes).unwrap();
        let file = std::fs::File::open(&path).unwrap();
        let mapped = map(&file, bytes.len()).expect("the file maps");
        drop(file);
        std::fs::remove_file(&path).unwrap();
        assert!(mapped_slab(mapped, s).is_none(), "the damaged slab");
        assert_eq!(
            mapped_slab(mapped, s + 1).map(|m| m.to_vec()),
            Some(t.slab(s + 1).to_vec())
        );
        let back = CoefficientTable::mapped(mapped).expect("a table");
        assert!(back.slabs.iter().all(|s| s.get().is_none()), "read lazily");
        let rgb = [0.7, 0.2, 0.1];
        assert_eq!(back.fetch(rgb), t.fetch(rgb));
        assert!(matches!(
            back.slabs.iter().find_map(|s| s.get()),
            Some(Slab::Mapped(_))
        ));
        assert!(CoefficientTable::mapped(&mapped[..mapped.len() - 4]).is_none());
    }
}
