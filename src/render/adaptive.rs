//! Rendering to a budget: a time limit, a most-samples cap, an error target, and adaptive
//! sampling per pixel — all as whole batches (design §5.1), so the image stays the mean of
//! its batches and its variance the spread of those batches.
//!
//! - **Open-ended batches.** A budget render is a sequence of batches of `batch_spp`
//!   samples per pixel, batch b holding sample indices [b·stride, b·stride + count) (so a
//!   uniform budget render of K batches is bit for bit `--spp K·batch_spp --batches K`).
//! - **Deadline.** Each batch is admitted or refused when its first tile is claimed, from
//!   the rate at which tiles have been finishing; every tile of an admitted batch is
//!   rendered, so the image is always made of whole batches (at least two, for a variance).
//! - **Error target.** After batch k the image's error is estimated from its own batch
//!   spread: relMSE = mean over pixels and channels of var/(max(mean² − var, 0) + 0.01)
//!   (design §5, mean² − var estimating the limit's square), or
//!   the RMS over pixels of CIEDE2000 of the display image (linear sRGB clipped to [0, 1],
//!   as the PNG, exposure 0 EV), its variance propagated from the batch covariance of linear
//!   RGB through sRGB → Lab by the delta method (see [`Tracker::delta_e2`]). The render stops
//!   at the first check whose estimate is under the target; the result depends on the seed
//!   only, not on timing or threads.
//! - **Adaptive per pixel.** After a uniform pilot of [`Budget::PILOT_BATCHES`], each later
//!   batch gives pixel p a complete sample set of its own size m_p ∈ {c0, 2c0, …, 2^L c0},
//!   chosen from the batches before it: m_p ∝ σ_p/√c_p, the pixel's per-sample error σ_p
//!   (with a floor: a minimum count and half the largest error of its 3×3 neighbourhood,
//!   so a pixel whose first samples all missed a small light keeps being sampled) over the
//!   root of its cost per sample c_p (the random dimensions its samples drew, a
//!   deterministic measure of their rays), scaled so that an adaptive batch costs what a
//!   uniform one does: what minimises the image's squared error for the time spent. The pixel's estimate is still the plain mean
//!   of its batches: a batch's expectation does not depend on how many samples it got, so
//!   choosing that number from earlier batches leaves the mean unbiased and the batch spread
//!   an unbiased estimate of its variance. Within a batch a sample's filter weight is
//!   divided by its pixel's count, so a wide filter mixing neighbours with different counts
//!   still weighs the scene as the uniform film does.
//! - **Adaptive in wavelength.** With `adaptive_wavelengths`, the workers measure each
//!   render tile's colour signal per wavelength bin ([`crate::spectral::density::Energy`]),
//!   summed in batch and tile order; after the pilot, every segment's batches draw a tile's
//!   wavelengths from the density learned from the batches before it
//!   ([`crate::spectral::density::WavelengthDensity`], half the visible density, half the
//!   signal). A wavelength's weight is 1/its density, fixed before its batch: unbiased.

use crate::film::{BatchImage, FilmImage};
use crate::raster::PixelFormat;
use crate::sample::{Pattern, SampleSet};
use crate::spectral::colorimetry;
use crate::spectral::density::{BINS, Energy, WavelengthDensity};
use std::sync::Mutex;
use std::sync::atomic::{AtomicU32, AtomicU64, Ordering};
use std::time::{Duration, Instant};

/// What an error target measures.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Metric {
    /// mean((a − b)² / (b² + 0.01)) over pixels and the film's channels (design §5).
    RelMse,
    /// RMS over pixels of CIEDE2000 between the display sRGB images (clipped, 0 EV).
    DeltaE2000,
}

impl Metric {
    pub fn name(self) -> &'static str {
        match self {
            Metric::RelMse => "relMSE",
            Metric::DeltaE2000 => "RMS ΔE2000",
        }
    }
}

#[derive(Clone, Copy, Debug)]
pub struct Target {
    pub metric: Metric,
    pub value: f64,
}

/// How long a budget render may run and when it stops.
#[derive(Clone, Debug)]
pub struct Budget {
    /// Samples per pixel of a uniform batch (the pilot's, and the average of an adaptive one).
    pub batch_spp: u32,
    /// The most batches (the samples cap divided by `batch_spp`).
    pub max_batches: u32,
    /// Batches before an error target may stop the render (its estimate needs a spread).
    pub min_batches: u32,
    /// Start no batch that would end after this.
    pub deadline: Option<Instant>,
    pub target: Option<Target>,
    pub adaptive: bool,
    /// Adaptive in wavelength: after the pilot, each render tile draws its wavelengths from
    /// a density learned from its colour signal in the batches before (see
    /// [`crate::spectral::density`]).
    pub adaptive_wavelengths: bool,
}

impl Budget {
    /// The default batch size: small enough that a deadline is met closely and an adaptive
    /// batch can move samples between pixels.
    pub const DEFAULT_BATCH_SPP: u32 = 4;
    /// Batches before a target may stop the render (its estimate needs a spread).
    pub const MIN_BATCHES: u32 = 8;
    /// Batches of the uniform pilot before adaptive batches (at most `min_batches`): the
    /// allotment is redone from all batches so far at every segment, so a short pilot's
    /// noisy errors are corrected a few batches later.
    pub const PILOT_BATCHES: u32 = 4;
    /// The learned share of a wavelength density (the rest is the visible density).
    pub const WAVELENGTH_MIX: f64 = 0.5;
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stop {
    /// The error estimate fell under the target.
    Target,
    /// The next batch would have ended after the deadline.
    Deadline,
    /// All `max_batches` were rendered.
    MaxSamples,
}

/// One error estimate along the render.
#[derive(Clone, Copy, Debug)]
pub struct Checkpoint {
    pub seconds: f64,
    pub batches: u32,
    /// Mean samples per pixel so far.
    pub spp: f64,
    pub relmse: f64,
    /// RMS ΔE2000 (NaN when not estimated).
    pub delta_e: f64,
}

/// What a budget render did.
#[derive(Clone, Debug)]
pub struct Outcome {
    pub batches: u32,
    pub stop: Stop,
    /// Samples each film pixel took (its own samples; a wide filter also splats
    /// neighbours' into it).
    pub samples_per_pixel: Vec<u32>,
    pub history: Vec<Checkpoint>,
    /// The work the film pixels' samples took, in random dimensions drawn (a camera ray
    /// and its splat counted as two more): a measure of time that does not depend on the
    /// machine's load.
    pub work: u64,
}

impl Outcome {
    pub fn mean_spp(&self) -> f64 {
        self.samples_per_pixel
            .iter()
            .map(|&s| s as f64)
            .sum::<f64>()
            / self.samples_per_pixel.len().max(1) as f64
    }

    /// The last error estimate.
    pub fn last(&self) -> Option<&Checkpoint> {
        self.history.last()
    }
}

/// Levels of an adaptive batch: pixel counts c0·2^l for l in 0..=LEVELS-1, c0 = ¼ of the
/// uniform batch (at least 1), so a pixel gets from ¼ to 8× (or 32× for one-sample
/// batches) the uniform count.
const LEVELS: usize = 6;

/// A run of batches rendered with one allotment of samples to pixels.
pub(super) struct Segment {
    pub first: u32,
    pub end: u32,
    /// Per batch (from `first`), the sample set of each level.
    sets: Vec<Vec<SampleSet>>,
    /// Per grid pixel (the film grown by the sampled border), its level; `None`: level 0.
    levels: Option<Vec<u8>>,
    /// Per render tile, its learned wavelength density; `None`: the visible density.
    densities: Option<Vec<Option<WavelengthDensity>>>,
    grid_width: u32,
    border: u32,
}

impl Segment {
    /// The fixed render's batches `first..` (all of them, or a part's): one set per
    /// batch, every pixel the same.
    pub fn fixed(first: u32, sets: Vec<SampleSet>) -> Segment {
        Segment {
            first,
            end: first + sets.len() as u32,
            sets: sets.into_iter().map(|s| vec![s]).collect(),
            levels: None,
            densities: None,
            grid_width: 0,
            border: 0,
        }
    }

    /// The wavelength density of render tile `tile` (`None`: the visible density).
    #[inline]
    pub fn density(&self, tile: usize) -> Option<&WavelengthDensity> {
        self.densities.as_ref()?.get(tile)?.as_ref()
    }

    /// Samples per pixel over the segment's batches at level 0 (all of a fixed render's).
    pub fn samples_per_pixel(&self) -> u64 {
        self.sets.iter().map(|s| s[0].count() as u64).sum()
    }

    fn level(&self, pixel_index: u64) -> usize {
        self.levels
            .as_ref()
            .map_or(0, |l| l[pixel_index as usize] as usize)
    }

    /// The set pixel `pixel_index` (grid numbering) draws in batch `b`, and the factor on
    /// its samples' filter weights (1 at level 0).
    #[inline]
    pub fn pixel(&self, b: u32, pixel_index: u64) -> (&SampleSet, f32) {
        let sets = &self.sets[(b - self.first) as usize];
        let set = &sets[self.level(pixel_index)];
        (set, sets[0].count() as f32 / set.count() as f32)
    }

    /// Samples film pixel (x, y) takes in batch `b`.
    fn count(&self, b: u32, x: u32, y: u32) -> u32 {
        let i = (y + self.border) as u64 * self.grid_width as u64 + (x + self.border) as u64;
        self.pixel(b, i).0.count()
    }
}

/// The film's shape as the render loop numbers it.
#[derive(Clone, Copy)]
pub(super) struct Grid {
    pub border: u32,
    pub tiles: usize,
}

/// Shared by the workers: admits batches against the deadline, plans segments.
pub(super) struct Controller<'a> {
    budget: &'a Budget,
    pattern: Pattern,
    seed: u64,
    grid: Grid,
    start: Instant,
    /// Batches admitted below `.0`; refused from `.1` on.
    admission: Mutex<(u32, u32)>,
    items_done: AtomicU64,
    /// The first batch not in the image (`u32::MAX` while undecided).
    stop_at: AtomicU32,
    refused_by_deadline: AtomicU32,
}

impl<'a> Controller<'a> {
    pub fn new(budget: &'a Budget, pattern: Pattern, seed: u64, grid: Grid) -> Self {
        Controller {
            budget,
            pattern,
            seed,
            grid,
            start: Instant::now(),
            admission: Mutex::new((0, u32::MAX)),
            items_done: AtomicU64::new(0),
            stop_at: AtomicU32::new(u32::MAX),
            refused_by_deadline: AtomicU32::new(0),
        }
    }

    pub fn stop_at(&self) -> u32 {
        self.stop_at.load(Ordering::Acquire)
    }

    pub fn stop(&self, batches: u32) {
        self.stop_at.fetch_min(batches, Ordering::AcqRel);
    }

    pub fn item_done(&self) {
        self.items_done.fetch_add(1, Ordering::Relaxed);
    }

    /// Whether batch `b` is rendered: every tile of a batch gets the same answer.
    pub fn admit(&self, b: u32) -> bool {
        if b >= self.stop_at() || b >= self.budget.max_batches {
            return false;
        }
        let Ok(mut a) = self.admission.lock() else {
            return false;
        };
        if b < a.0 {
            return true;
        }
        if b >= a.1 {
            return false;
        }
        let ok = b < 2
            || self.budget.deadline.is_none_or(|deadline| {
                let done = self.items_done.load(Ordering::Relaxed);
                let elapsed = self.start.elapsed().as_secs_f64();
                if done == 0 {
                    return Instant::now() < deadline;
                }
                // Items still to finish up to the end of batch b, at the rate seen so far.
                let left = ((b as u64 + 1) * self.grid.tiles as u64).saturating_sub(done);
                let eta = left as f64 * elapsed / done as f64;
                Instant::now() + Duration::from_secs_f64(eta) <= deadline
            });
        if ok {
            a.0 = b + 1;
        } else {
            a.1 = b;
            self.refused_by_deadline.store(1, Ordering::Relaxed);
            self.stop(b);
        }
        ok
    }

    /// Whether the workers measure each tile's colour signal per wavelength bin.
    pub fn learns_wavelengths(&self) -> bool {
        self.budget.adaptive_wavelengths
    }

    /// Whether the workers measure each pixel's cost per sample ([`TileCost`]): for the
    /// allotment, and for [`Outcome::work`].
    pub fn learns_costs(&self) -> bool {
        true
    }

    pub fn stopped_by_deadline(&self) -> bool {
        self.refused_by_deadline.load(Ordering::Relaxed) == 1
    }

    fn sets(&self, first: u32, end: u32, counts: &[u32]) -> Vec<Vec<SampleSet>> {
        let stride = counts.iter().copied().max().unwrap_or(1);
        (first..end)
            .map(|b| {
                counts
                    .iter()
                    .map(|&c| self.pattern.set(self.seed, b, b * stride, c))
                    .collect()
            })
            .collect()
    }

    /// The next run of batches after `done`, or `None` when the render is over.
    pub fn next_segment(&self, done: u32, tracker: &Tracker) -> Option<Segment> {
        let max = self.budget.max_batches.min(self.stop_at());
        if done >= max {
            return None;
        }
        let b = self.budget;
        let pilot = Budget::PILOT_BATCHES.min(b.min_batches).max(2);
        let (w, h) = (tracker.width, tracker.height);
        // Every pixel the batch's samples, each tile's wavelengths from `densities`.
        let uniform = |end: u32, densities| Segment {
            first: done,
            end,
            sets: self.sets(done, end, &[b.batch_spp]),
            levels: None,
            densities,
            grid_width: w + 2 * self.grid.border,
            border: self.grid.border,
        };
        let adapts = b.adaptive || b.adaptive_wavelengths;
        if !adapts || done < pilot {
            return Some(uniform(if adapts { pilot.min(max) } else { max }, None));
        }
        // Adaptive: the segment grows with the render (a few barriers in all), its
        // allotment from every batch so far.
        let end = (done + (done / 2).max(4)).min(max);
        let densities = b.adaptive_wavelengths.then(|| tracker.densities());
        if !b.adaptive {
            return Some(uniform(end, densities));
        }
        let c0 = (b.batch_spp / 4).max(1);
        let counts: Vec<u32> = (0..LEVELS).map(|l| c0 << l).collect();
        if !tracker.allotment_pays(b.batch_spp, &counts) {
            return Some(uniform(end, densities));
        }
        let film_levels = tracker.allot(b.batch_spp, &counts);
        let border = self.grid.border;
        let (gw, gh) = (w + 2 * border, h + 2 * border);
        let mut levels = vec![0u8; (gw * gh) as usize];
        for gy in 0..gh {
            let y = (gy as i64 - border as i64).clamp(0, h as i64 - 1) as u32;
            for gx in 0..gw {
                let x = (gx as i64 - border as i64).clamp(0, w as i64 - 1) as u32;
                levels[(gy * gw + gx) as usize] = film_levels[(y * w + x) as usize];
            }
        }
        Some(Segment {
            first: done,
            end,
            sets: self.sets(done, end, &counts),
            levels: Some(levels),
            densities,
            grid_width: gw,
            border,
        })
    }
}

/// The memory a budget render's [`Tracker`] and allotment take per pixel (RGB mean and
/// co-moments, Σ 1/m, the sample count, the cost sums, and the allotment's per-pixel
/// errors and levels).
pub const TRACKER_BYTES_PER_PIXEL: u64 = 3 * 8 + 6 * 8 + 8 + 4 + 2 * 8 + 3 * 8 + 2
    // the even half's statistics, the odd half's derived from them, the cached ΔE².
    + 2 * (3 * 8 + 6 * 8 + 8) + 8;

/// The random dimensions each film pixel of a render tile drew in one batch, and its
/// samples (border pixels outside the film are left out).
pub struct TileCost {
    x0: i32,
    y0: i32,
    width: i32,
    /// Per tile pixel: (Σ dimensions, samples).
    sums: Vec<(u32, u32)>,
}

impl TileCost {
    pub fn new(x0: i32, y0: i32, width: i32, height: i32) -> Self {
        TileCost {
            x0,
            y0,
            width,
            sums: vec![(0, 0); (width.max(0) * height.max(0)) as usize],
        }
    }

    /// A sample of pixel (x, y) drew `dimensions`.
    #[inline]
    pub fn add(&mut self, x: i32, y: i32, dimensions: u32) {
        let i = ((y - self.y0) * self.width + (x - self.x0)) as usize;
        if let Some(s) = self.sums.get_mut(i) {
            s.0 = s.0.saturating_add(dimensions);
            s.1 += 1;
        }
    }
}

/// The cost of a sample that drew `dimensions`, in dimensions: a camera ray, its filter
/// splat and the wavelengths weigh about two more.
fn sample_cost(dimensions: f64) -> f64 {
    dimensions + 2.0
}

/// [`sample_cost`] summed over `n` samples that drew `dimensions` in all.
fn sample_cost_sum(dimensions: u64, n: u64) -> u64 {
    dimensions + 2 * n
}

/// Watches the batches as they join the film (under the assembly's lock): the batch
/// covariance of each pixel's linear RGB, the samples each pixel took, the error estimates.
pub(super) struct Tracker {
    width: u32,
    height: u32,
    format: PixelFormat,
    target: Option<Target>,
    start: Instant,
    batches: u32,
    rgb_mean: Vec<[f64; 3]>,
    /// Co-moments of R, G, B across batches: RR, GG, BB, RG, RB, GB.
    rgb_comoment: Vec<[f64; 6]>,
    /// Σ over batches of 1 / (the pixel's sample count): with the per-sample variance σ²,
    /// the variance of the mean of K batches is σ²·Σ(1/m)/K².
    inverse_counts: Vec<f64>,
    /// The same statistics of the even-numbered batches alone (the odd ones' follow from
    /// both): two independent halves, to test whether an allotment pays.
    even: Moments,
    /// Each pixel's expected squared ΔE2000 at a batch count (from the last check), so
    /// the allotment after it does not compute it again.
    delta_e2_at: Option<(u32, Vec<f64>)>,
    samples: Vec<u32>,
    /// The batch count of the next error check.
    next_check: u32,
    history: Vec<Checkpoint>,
    progress: Option<indicatif::ProgressBar>,
    /// Per render tile, its colour signal per wavelength bin over the batches so far
    /// (wavelength adaptivity only).
    energy: Option<Vec<[f64; BINS]>>,
    /// Per film pixel, Σ dimensions its samples drew and their number (integer sums: the
    /// same whatever order tiles arrive in).
    cost: Vec<(u64, u64)>,
}

impl Tracker {
    pub fn new(
        width: u32,
        height: u32,
        tiles: usize,
        format: PixelFormat,
        budget: &Budget,
        progress: Option<indicatif::ProgressBar>,
    ) -> Self {
        let n = (width * height) as usize;
        Tracker {
            width,
            height,
            format,
            target: budget.target,
            start: Instant::now(),
            batches: 0,
            rgb_mean: vec![[0.0; 3]; n],
            rgb_comoment: vec![[0.0; 6]; n],
            inverse_counts: vec![0.0; n],
            even: Moments::new(n),
            delta_e2_at: None,
            samples: vec![0; n],
            next_check: budget.min_batches.max(2),
            history: Vec::new(),
            progress,
            energy: budget
                .adaptive_wavelengths
                .then(|| vec![[0.0; BINS]; tiles]),
            cost: vec![(0, 0); n],
        }
    }

    /// A tile's costs of one batch join the sums.
    pub fn add_cost(&mut self, tile: &TileCost) {
        if self.cost.is_empty() {
            return;
        }
        let (w, h) = (self.width as i32, self.height as i32);
        for (k, &(dims, count)) in tile.sums.iter().enumerate() {
            let (x, y) = (
                tile.x0 + k as i32 % tile.width,
                tile.y0 + k as i32 / tile.width,
            );
            if (0..w).contains(&x) && (0..h).contains(&y) {
                let c = &mut self.cost[(y * w + x) as usize];
                c.0 += dims as u64;
                c.1 += count as u64;
            }
        }
    }

    /// Pixel i's cost per sample (1 before anything was measured).
    fn cost_per_sample(&self, i: usize) -> f64 {
        match self.cost.get(i) {
            Some(&(dims, n)) if n > 0 => sample_cost(dims as f64 / n as f64),
            _ => 1.0,
        }
    }

    /// A batch's colour signal per tile (in tile order) joins the sums.
    pub fn add_energy(&mut self, tiles: &[Energy]) {
        if let Some(sums) = &mut self.energy {
            for (sum, e) in sums.iter_mut().zip(tiles) {
                for (s, &v) in sum.iter_mut().zip(&e.0) {
                    *s += v as f64;
                }
            }
        }
    }

    /// Each tile's wavelength density from its signal so far.
    fn densities(&self) -> Vec<Option<WavelengthDensity>> {
        self.energy.as_ref().map_or(Vec::new(), |sums| {
            sums.iter()
                .map(|e| WavelengthDensity::from_energy(e, Budget::WAVELENGTH_MIX))
                .collect()
        })
    }

    /// Batch `b` (its image `batch`) has just joined `film`. Returns true when the error
    /// target is met with it.
    pub fn on_batch(
        &mut self,
        b: u32,
        batch: &BatchImage,
        film: &FilmImage,
        segment: &Segment,
    ) -> bool {
        let width = self.width;
        self.add_values(|i| {
            let (x, y) = (i as u32 % width, i as u32 / width);
            let v = batch.pixel(i);
            let rgb =
                crate::spectral::color::xyz_to_linear_srgb([v[0], v[1], v[2]]).map(|c| c as f64);
            (rgb, segment.count(b, x, y))
        });
        let n = self.batches;
        // Checks spaced by an eighth of the batches so far, fewer while far from the target.
        if n < self.next_check {
            return false;
        }
        let relmse = film.estimated_relmse(self.format);
        let delta_e = if self.target.is_some_and(|t| t.metric == Metric::DeltaE2000)
            || self.progress.is_some()
        {
            let e2: Vec<f64> = (0..self.rgb_mean.len()).map(|i| self.delta_e2(i)).collect();
            let rms = rms_of_squares(&e2);
            self.delta_e2_at = Some((n, e2));
            rms
        } else {
            f64::NAN
        };
        let spp = self.samples.iter().map(|&s| s as f64).sum::<f64>() / self.samples.len() as f64;
        self.history.push(Checkpoint {
            seconds: self.start.elapsed().as_secs_f64(),
            batches: n,
            spp,
            relmse,
            delta_e,
        });
        if let Some(bar) = &self.progress {
            let delta_e = if delta_e.is_finite() {
                format!(", RMS ΔE2000 {delta_e:.3}")
            } else {
                String::new()
            };
            bar.set_message(format!(
                "{n} batches, {spp:.0} spp, estimated relMSE {relmse:.2e}{delta_e}"
            ));
        }
        let Some(t) = self.target else {
            self.next_check = n + (n / 8).max(1);
            return false;
        };
        let (e, power) = match t.metric {
            Metric::RelMse => (relmse, 1.0),
            Metric::DeltaE2000 => (delta_e, 2.0),
        };
        self.next_check = next_check(n, e / t.value, power);
        e <= t.value
    }

    /// A batch joins the statistics: `value(i)` is film pixel i's linear RGB in it and the
    /// samples it took.
    fn add_values(&mut self, mut value: impl FnMut(usize) -> ([f64; 3], u32)) {
        self.batches += 1;
        let k = self.batches as f64;
        let even = self.batches % 2 == 1;
        for i in 0..self.rgb_mean.len() {
            let (rgb, m) = value(i);
            self.samples[i] = self.samples[i].saturating_add(m);
            self.inverse_counts[i] += 1.0 / m as f64;
            let mean = &mut self.rgb_mean[i];
            let d = [rgb[0] - mean[0], rgb[1] - mean[1], rgb[2] - mean[2]];
            for c in 0..3 {
                mean[c] += d[c] / k;
            }
            let e = [rgb[0] - mean[0], rgb[1] - mean[1], rgb[2] - mean[2]];
            let cm = &mut self.rgb_comoment[i];
            cm[0] += d[0] * e[0];
            cm[1] += d[1] * e[1];
            cm[2] += d[2] * e[2];
            cm[3] += d[0] * e[1];
            cm[4] += d[0] * e[2];
            cm[5] += d[1] * e[2];
            if even {
                self.even.add(i, rgb, m);
            }
        }
        if even {
            self.even.batches += 1;
        }
    }

    /// The covariance of pixel i's mean linear RGB (batch co-moments / (K(K − 1))).
    fn covariance_of_mean(&self, i: usize) -> [f64; 6] {
        let k = self.batches as f64;
        if k < 2.0 {
            return [0.0; 6];
        }
        self.rgb_comoment[i].map(|v| v / (k * (k - 1.0)))
    }

    /// The expected squared ΔE2000 between pixel i's display colour and its limit: with the
    /// Cholesky factor L of the mean's RGB covariance (columns l_j), E[ΔE²] ≈ Σ_j ΔE(μ, μ ±
    /// l_j)², the delta method for a locally quadratic ΔE² (averaged over ± so clipping and
    /// curvature count on both sides).
    fn delta_e2(&self, i: usize) -> f64 {
        let c = self.covariance_of_mean(i);
        let mu = self.rgb_mean[i];
        let display = |rgb: [f64; 3]| {
            colorimetry::linear_srgb_to_lab(rgb.map(|v| {
                if v.is_finite() {
                    v.clamp(0.0, 1.0)
                } else {
                    0.0
                }
            }))
        };
        let lab0 = display(mu);
        let mut sum = 0.0;
        for col in cholesky3(c) {
            for sign in [1.0, -1.0] {
                let p = [
                    mu[0] + sign * col[0],
                    mu[1] + sign * col[1],
                    mu[2] + sign * col[2],
                ];
                let de = colorimetry::ciede2000(lab0, display(p));
                if de.is_finite() {
                    sum += 0.5 * de * de;
                }
            }
        }
        sum
    }

    /// RMS over pixels of the expected ΔE2000 of the display image.
    pub fn estimated_delta_e(&self) -> f64 {
        rms_of_squares(&self.delta_e2_all())
    }

    /// [`Tracker::delta_e2`] of every pixel (from the last check when it was of this image).
    fn delta_e2_all(&self) -> std::borrow::Cow<'_, [f64]> {
        match &self.delta_e2_at {
            Some((n, e2)) if *n == self.batches => std::borrow::Cow::Borrowed(e2),
            _ => (0..self.rgb_mean.len()).map(|i| self.delta_e2(i)).collect(),
        }
    }

    /// Each pixel's per-sample error: the squared error of its mean (ΔE², or its relMSE
    /// term from the same covariance) times K² / Σ(1/m).
    fn per_sample_error(&self) -> Vec<f64> {
        let k2 = (self.batches as f64).powi(2);
        let perceptual = self.target.is_none_or(|t| t.metric == Metric::DeltaE2000);
        let delta_e2 = perceptual.then(|| self.delta_e2_all());
        (0..self.rgb_mean.len())
            .map(|i| {
                let e2 = match &delta_e2 {
                    Some(e2) => e2[i],
                    None => relative_error2(self.rgb_mean[i], self.covariance_of_mean(i)),
                };
                (e2 * k2 / self.inverse_counts[i].max(1e-12))
                    .max(0.0)
                    .sqrt()
            })
            .collect()
    }

    /// Whether an allotment by measured error beats uniform sampling by at least
    /// [`MIN_GAIN`], judged across the two halves of the batches: the levels chosen from
    /// one half's per-sample errors, their error × cost predicted with the other's, against
    /// uniform's. Errors that are flat up to noise fail (an allotment would follow the
    /// noise), so such a scene is sampled uniformly. The halves' errors are their relMSE
    /// terms (cheap, and like ΔE relative to the pixel's brightness).
    fn allotment_pays(&self, batch_spp: u32, counts: &[u32]) -> bool {
        let odd = self.odd_half();
        if self.even.batches < 2 || odd.batches < 2 {
            return true;
        }
        let (a, b) = (self.even.per_sample_error(), odd.per_sample_error());
        let cost: Vec<f64> = (0..a.len()).map(|i| self.cost_per_sample(i)).collect();
        let predicted = |choose: &[f64], judge: &[f64]| {
            let levels = self.levels(choose, &cost, batch_spp, counts);
            let (mut error, mut spent, mut error_u, mut spent_u) = (0.0, 0.0, 0.0, 0.0);
            for ((&l, &s), &c) in levels.iter().zip(judge).zip(&cost) {
                let m = counts[l as usize] as f64;
                error += s * s / m;
                spent += c * m;
                error_u += s * s / batch_spp as f64;
                spent_u += c * batch_spp as f64;
            }
            let ratio = error * spent / (error_u * spent_u);
            if ratio.is_finite() { ratio } else { 1.0 }
        };
        0.5 * (predicted(&a, &b) + predicted(&b, &a)) <= 1.0 - MIN_GAIN
    }

    /// The odd-numbered batches' statistics: all batches' less the even ones'.
    fn odd_half(&self) -> Moments {
        let (k, ke) = (self.batches as f64, self.even.batches as f64);
        let ko = k - ke;
        let mut odd = Moments::new(self.rgb_mean.len());
        odd.batches = self.batches - self.even.batches;
        if ko < 1.0 {
            return odd;
        }
        for i in 0..self.rgb_mean.len() {
            let (m, me) = (self.rgb_mean[i], self.even.mean[i]);
            let mo: [f64; 3] = std::array::from_fn(|c| (k * m[c] - ke * me[c]) / ko);
            let d: [f64; 3] = std::array::from_fn(|c| mo[c] - me[c]);
            let w = ke * ko / k;
            let pairs = [(0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)];
            let (cm, cme) = (self.rgb_comoment[i], self.even.comoment[i]);
            odd.mean[i] = mo;
            odd.comoment[i] = std::array::from_fn(|j| {
                let (x, y) = pairs[j];
                cm[j] - cme[j] - d[x] * d[y] * w
            });
            odd.inverse_counts[i] = self.inverse_counts[i] - self.even.inverse_counts[i];
        }
        odd
    }

    /// The level of every film pixel for the next batches: m_p ∝ σ_p/√c_p, the per-sample
    /// error σ_p floored at half the largest σ of its 3×3 neighbourhood over the root of
    /// the cost per sample c_p (what minimises Σ σ²/m, the image's squared error, for a
    /// fixed Σ c·m), the whole costing about what `batch_spp` per pixel does; counts
    /// rounded to the nearest level.
    fn allot(&self, batch_spp: u32, counts: &[u32]) -> Vec<u8> {
        let sigma = self.per_sample_error();
        let cost: Vec<f64> = (0..sigma.len()).map(|i| self.cost_per_sample(i)).collect();
        self.levels(&sigma, &cost, batch_spp, counts)
    }

    /// [`Tracker::allot`] from per-sample errors and costs.
    fn levels(&self, sigma: &[f64], cost: &[f64], batch_spp: u32, counts: &[u32]) -> Vec<u8> {
        let (w, h) = (self.width as i64, self.height as i64);
        let floored: Vec<f64> = (0..h)
            .flat_map(|y| (0..w).map(move |x| (x, y)))
            .map(|(x, y)| {
                let mut m = 0.0f64;
                for dy in -1..=1 {
                    for dx in -1..=1 {
                        let (xx, yy) = (x + dx, y + dy);
                        if xx >= 0 && yy >= 0 && xx < w && yy < h {
                            m = m.max(sigma[(yy * w + xx) as usize]);
                        }
                    }
                }
                sigma[(y * w + x) as usize].max(0.5 * m)
            })
            .collect();
        // m_p = k·σ_p/√c_p with Σ c_p·m_p = batch_spp·Σ c_p.
        let total: f64 = floored.iter().zip(cost).map(|(s, c)| s * c.sqrt()).sum();
        let budget = batch_spp as f64 * cost.iter().sum::<f64>();
        let top = counts.len() - 1;
        floored
            .iter()
            .zip(cost)
            .map(|(&s, &c)| {
                if total <= 0.0 || !total.is_finite() || !budget.is_finite() {
                    // Nothing measured yet: the uniform count.
                    return counts.iter().position(|&c| c >= batch_spp).unwrap_or(top) as u8;
                }
                let m = budget * s / (c.sqrt() * total);
                let l = (m / counts[0] as f64).max(1.0).log2().round();
                (l as usize).min(top) as u8
            })
            .collect()
    }

    pub fn batches(&self) -> u32 {
        self.batches
    }

    pub fn into_outcome(self, stop: Stop) -> Outcome {
        let work = self
            .cost
            .iter()
            .map(|&(dims, n)| sample_cost_sum(dims, n))
            .sum();
        Outcome {
            batches: self.batches,
            stop,
            samples_per_pixel: self.samples,
            history: self.history,
            work,
        }
    }

    /// Records a final estimate (for the summary) unless the last check was of this image.
    pub fn final_check(&mut self, film: &FilmImage) {
        if self
            .history
            .last()
            .is_some_and(|c| c.batches == self.batches)
            || self.batches < 2
        {
            return;
        }
        let spp = self.samples.iter().map(|&s| s as f64).sum::<f64>() / self.samples.len() as f64;
        self.history.push(Checkpoint {
            seconds: self.start.elapsed().as_secs_f64(),
            batches: self.batches,
            spp,
            relmse: film.estimated_relmse(self.format),
            delta_e: self.estimated_delta_e(),
        });
    }
}

/// The batch count of the check after one at `n` batches whose estimate was `ratio` × the
/// target: an eighth of the batches later, or, while the target is far, half-way to where
/// the error falling as n^(−1/power) (relMSE ∝ 1/n, RMS ΔE ∝ 1/√n) would reach it (at most
/// 4n): checks cost an error estimate each, and one far above the target cannot stop.
fn next_check(n: u32, ratio: f64, power: f64) -> u32 {
    let regular = n + (n / 8).max(1);
    if !(ratio > 1.0 && ratio.is_finite()) {
        return regular;
    }
    let halfway = 0.5 * n as f64 * ratio.powf(power);
    regular.max(halfway.min(4.0 * n as f64) as u32)
}

/// An allotment is used only when it is predicted to cut error × cost by this much.
const MIN_GAIN: f64 = 0.03;

/// √(mean of per-pixel squared errors).
fn rms_of_squares(e2: &[f64]) -> f64 {
    (e2.iter().sum::<f64>() / e2.len().max(1) as f64).sqrt()
}

/// A pixel's relMSE term from its mean linear RGB and the covariance of that mean (design
/// §5, mean² − var estimating the limit's square).
fn relative_error2(m: [f64; 3], c: [f64; 6]) -> f64 {
    (0..3)
        .map(|j| c[j] / ((m[j] * m[j] - c[j]).max(0.0) + 0.01))
        .sum::<f64>()
        / 3.0
}

/// Per-pixel batch statistics of linear RGB over some of the batches.
struct Moments {
    batches: u32,
    mean: Vec<[f64; 3]>,
    /// RR, GG, BB, RG, RB, GB.
    comoment: Vec<[f64; 6]>,
    inverse_counts: Vec<f64>,
}

impl Moments {
    fn new(n: usize) -> Self {
        Moments {
            batches: 0,
            mean: vec![[0.0; 3]; n],
            comoment: vec![[0.0; 6]; n],
            inverse_counts: vec![0.0; n],
        }
    }

    /// Pixel i's value `rgb` of a batch in which it took `m` samples (the batch count is
    /// raised once per batch by the caller, after every pixel).
    fn add(&mut self, i: usize, rgb: [f64; 3], m: u32) {
        let k = (self.batches + 1) as f64;
        let mean = &mut self.mean[i];
        let d: [f64; 3] = std::array::from_fn(|c| rgb[c] - mean[c]);
        for c in 0..3 {
            mean[c] += d[c] / k;
        }
        let e: [f64; 3] = std::array::from_fn(|c| rgb[c] - mean[c]);
        let cm = &mut self.comoment[i];
        cm[0] += d[0] * e[0];
        cm[1] += d[1] * e[1];
        cm[2] += d[2] * e[2];
        cm[3] += d[0] * e[1];
        cm[4] += d[0] * e[2];
        cm[5] += d[1] * e[2];
        self.inverse_counts[i] += 1.0 / m as f64;
    }

    /// Each pixel's per-sample error from these batches: its relMSE term × K² / Σ(1/m).
    fn per_sample_error(&self) -> Vec<f64> {
        let k = self.batches as f64;
        (0..self.mean.len())
            .map(|i| {
                let c = self.comoment[i].map(|v| v / (k * (k - 1.0)));
                let e2 = relative_error2(self.mean[i], c);
                (e2 * k * k / self.inverse_counts[i].max(1e-12))
                    .max(0.0)
                    .sqrt()
            })
            .collect()
    }
}

/// The columns of the lower Cholesky factor of a 3×3 covariance [xx, yy, zz, xy, xz, yz]
/// (a non-positive pivot, from a degenerate or rounding-negative matrix, gives a zero column).
fn cholesky3(c: [f64; 6]) -> [[f64; 3]; 3] {
    let [xx, yy, zz, xy, xz, yz] = c;
    let l00 = xx.max(0.0).sqrt();
    let (l10, l20) = if l00 > 0.0 {
        (xy / l00, xz / l00)
    } else {
        (0.0, 0.0)
    };
    let l11 = (yy - l10 * l10).max(0.0).sqrt();
    let l21 = if l11 > 0.0 {
        (yz - l20 * l10) / l11
    } else {
        0.0
    };
    let l22 = (zz - l20 * l20 - l21 * l21).max(0.0).sqrt();
    [[l00, l10, l20], [0.0, l11, l21], [0.0, 0.0, l22]]
}

/// A heat map of samples per pixel for a PNG: black (fewest) through red and yellow to
/// white (most), on a log scale, as linear sRGB.
pub fn heat_map(samples: &[u32]) -> Vec<[f32; 3]> {
    let lo = samples.iter().copied().min().unwrap_or(1).max(1) as f32;
    let hi = samples.iter().copied().max().unwrap_or(1).max(1) as f32;
    let span = (hi / lo).ln().max(1e-6);
    samples
        .iter()
        .map(|&s| {
            let t = ((s.max(1) as f32 / lo).ln() / span).clamp(0.0, 1.0);
            let ramp = |a: f32| ((t - a) * 3.0).clamp(0.0, 1.0);
            [ramp(0.0), ramp(1.0 / 3.0), ramp(2.0 / 3.0)].map(|v| v * v)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cholesky_reproduces_the_covariance() {
        let c = [4.0, 5.0, 6.0, 2.0, 1.0, 1.5];
        let l = cholesky3(c);
        let at = |i: usize, j: usize| (0..3).map(|k| l[k][i] * l[k][j]).sum::<f64>();
        let want = [
            (0, 0, 4.0),
            (1, 1, 5.0),
            (2, 2, 6.0),
            (0, 1, 2.0),
            (0, 2, 1.0),
            (1, 2, 1.5),
        ];
        for (i, j, v) in want {
            assert!(
                (at(i, j) - v).abs() < 1e-12,
                "({i},{j}): {} vs {v}",
                at(i, j)
            );
        }
    }

    fn tracker(w: u32, h: u32) -> Tracker {
        let budget = Budget {
            batch_spp: 4,
            max_batches: 64,
            min_batches: Budget::MIN_BATCHES,
            deadline: None,
            target: None,
            adaptive: true,
            adaptive_wavelengths: false,
        };
        Tracker::new(w, h, 1, PixelFormat::Rgb, &budget, None)
    }

    fn counts() -> Vec<u32> {
        (0..LEVELS).map(|l| 1 << l).collect()
    }

    /// A pixel whose pilot samples all missed a small light (no error measured) beside one
    /// that caught it keeps far more than the least samples; a pixel with nothing measured
    /// around it still gets the least (1 per batch), never none.
    #[test]
    fn a_pixel_that_missed_a_small_light_is_not_taken_for_converged() {
        let (w, h) = (9u32, 9u32);
        let t = tracker(w, h);
        let mut sigma = vec![0.0; (w * h) as usize];
        // The light's one hit, right of the centre; a little noise everywhere else.
        sigma[(4 * w + 5) as usize] = 1.0;
        for s in sigma.iter_mut() {
            if *s == 0.0 {
                *s = 0.01;
            }
        }
        let cost = vec![10.0; sigma.len()];
        let levels = t.levels(&sigma, &cost, 4, &counts());
        let at = |x: u32, y: u32| levels[(y * w + x) as usize];
        assert_eq!(at(5, 4), LEVELS as u8 - 1, "the hit pixel: {levels:?}");
        // Its neighbour that missed (σ measured 0.01) is floored at half the hit's σ: within
        // a level of it.
        assert!(at(4, 4) >= LEVELS as u8 - 2, "{levels:?}");
        assert!(at(0, 0) == 0 && at(8, 8) == 0, "{levels:?}");
    }

    /// With the same error, a pixel whose samples cost 4× as much gets half the samples
    /// (m ∝ σ/√c), and a batch costs about what a uniform one does.
    #[test]
    fn samples_go_by_error_over_the_root_of_cost() {
        let (w, h) = (16u32, 1u32);
        let t = tracker(w, h);
        // Far apart, so the neighbourhood floor does not join them.
        let sigma: Vec<f64> = (0..w)
            .map(|x| if x % 8 == 0 { 1.0 } else { 0.25 })
            .collect();
        let cost: Vec<f64> = (0..w).map(|x| if x < 8 { 4.0 } else { 1.0 }).collect();
        let levels = t.levels(&sigma, &cost, 4, &counts());
        assert_eq!(levels[8], levels[0] + 1, "{levels:?}");
        let spent: f64 = levels
            .iter()
            .zip(&cost)
            .map(|(&l, c)| (1u32 << l) as f64 * c)
            .sum();
        let uniform: f64 = 4.0 * cost.iter().sum::<f64>();
        assert!(
            (0.5 * uniform..=1.5 * uniform).contains(&spent),
            "{spent} vs {uniform}: {levels:?}"
        );
    }

    #[test]
    fn tile_costs_join_the_film_pixels_only() {
        let mut t = tracker(4, 4);
        // A tile reaching one pixel past the film's left and top edges (a sampled border).
        let mut c = TileCost::new(-1, -1, 3, 3);
        c.add(-1, -1, 100);
        c.add(0, 0, 6);
        c.add(0, 0, 10);
        c.add(1, 1, 3);
        t.add_cost(&c);
        assert_eq!(t.cost[0], (16, 2));
        assert_eq!(t.cost[5], (3, 1));
        assert_eq!(t.cost.iter().map(|c| c.1).sum::<u64>(), 3);
        assert_eq!(t.cost_per_sample(0), sample_cost(8.0));
        assert_eq!(t.cost_per_sample(2), 1.0);
    }

    /// A tiny deterministic noise source for the tests (splitmix64 to [−1, 1)).
    fn noise(state: &mut u64) -> f64 {
        *state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = *state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }

    /// Batches of a grey image whose noise is `sigma(i)` per sample of pixel i.
    fn feed(t: &mut Tracker, batches: u32, sigma: impl Fn(usize) -> f64) {
        let mut state = 7;
        for _ in 0..batches {
            t.add_values(|i| {
                let v = 0.5 + sigma(i) * 0.5 * noise(&mut state);
                ([v; 3], 4)
            });
        }
    }

    /// Uniform noise (flat error): an allotment would only follow the noise, so it is not
    /// used; the same image with a noisy half does use one. Both judged across halves.
    #[test]
    fn an_allotment_is_used_only_where_the_error_is_not_flat() {
        let counts: Vec<u32> = (0..LEVELS).map(|l| 1 << l).collect();
        let (w, h) = (32u32, 32u32);
        for batches in [4, 8, 16] {
            let mut flat = tracker(w, h);
            feed(&mut flat, batches, |_| 0.2);
            assert!(!flat.allotment_pays(4, &counts), "flat, {batches} batches");
            let mut split = tracker(w, h);
            feed(&mut split, batches, |i| {
                if i % w as usize >= 16 { 0.4 } else { 0.02 }
            });
            assert!(split.allotment_pays(4, &counts), "split, {batches} batches");
        }
    }

    /// The odd half's statistics derived from all and the even half are those of the odd
    /// batches alone.
    #[test]
    fn the_odd_half_is_all_less_the_even_half() {
        let mut t = tracker(3, 1);
        feed(&mut t, 7, |i| 0.1 * (i + 1) as f64);
        let odd = t.odd_half();
        // Recompute the odd batches directly.
        let mut state = 7;
        let mut direct = Moments::new(3);
        for b in 0..7 {
            let vals: Vec<f64> = (0..3)
                .map(|i| 0.5 + 0.1 * (i + 1) as f64 * 0.5 * noise(&mut state))
                .collect();
            if b % 2 == 1 {
                for (i, &v) in vals.iter().enumerate() {
                    direct.add(i, [v; 3], 4);
                }
                direct.batches += 1;
            }
        }
        assert_eq!(odd.batches, 3);
        for i in 0..3 {
            for c in 0..3 {
                assert!((odd.mean[i][c] - direct.mean[i][c]).abs() < 1e-12);
            }
            for j in 0..6 {
                assert!((odd.comoment[i][j] - direct.comoment[i][j]).abs() < 1e-12);
            }
            assert!((odd.inverse_counts[i] - direct.inverse_counts[i]).abs() < 1e-12);
        }
    }

    #[test]
    fn checks_skip_ahead_only_while_the_target_is_far() {
        assert_eq!(next_check(8, 1.05, 2.0), 9);
        assert_eq!(next_check(64, 0.5, 2.0), 72);
        // RMS ΔE 2× the target at 8 batches: it would take 32; check at 16. At 3× it
        // would take 72: half-way is 36, capped at 4 × 8.
        assert_eq!(next_check(8, 2.0, 2.0), 16);
        assert_eq!(next_check(8, 3.0, 2.0), 32);
        // relMSE 3× the target: it would take 24; check at 12.
        assert_eq!(next_check(8, 3.0, 1.0), 12);
        assert_eq!(next_check(8, 100.0, 2.0), 32);
        assert_eq!(next_check(8, f64::INFINITY, 2.0), 9);
        assert_eq!(next_check(8, f64::NAN, 2.0), 9);
    }

    #[test]
    fn heat_map_runs_from_black_to_white() {
        let m = heat_map(&[4, 16, 64]);
        assert_eq!(m[0], [0.0; 3]);
        assert!(m[2].iter().all(|&v| v > 0.999), "{:?}", m[2]);
        assert!(m[1][0] > m[1][2]);
    }
}
