//! The renderer: bind a scene, then trace it over owned tiles with rayon, in K independent
//! batches (each a randomization of the sampler's pattern) whose spread gives the variance
//! of the result.

pub mod adaptive;
pub mod aov;
pub mod bands;
pub mod bind;
pub mod bsdf;
pub mod camera;
pub mod depth;
pub mod direct;
pub mod emitter;
pub mod medium;
pub mod meter;
pub mod parts;
pub mod path;
pub mod polarization;
pub mod pov_camera;
pub mod pov_fog;
pub mod shading;
pub mod texture;
pub mod volpath;
pub mod world;

pub use bind::{BindOptions, bind, bind_with};
pub use world::World;

use crate::film::{BatchImage, Block, FilmImage};
use crate::raster::PixelFormat;
use crate::sample::{Pattern, SampleStream};
use crate::spectral::density::{Energy, visible_bins};
use crate::spectral::{SampledSpectrum, Wavelengths, cie};
use glam::Vec2;
use std::collections::{BTreeMap, VecDeque};
use std::sync::Mutex;
use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering};
use std::time::{Duration, Instant};

#[derive(Clone, Debug)]
pub struct RenderOptions {
    pub spp: u32,
    pub seed: u64,
    /// Number of independent batches (sub-images) the samples are split into.
    pub batches: u32,
    /// Show a progress bar (only drawn on a terminal).
    pub progress: bool,
}

#[derive(Clone, Debug)]
pub struct RenderStats {
    pub elapsed: Duration,
    pub samples: u64,
    /// Samples whose value was NaN or infinite: dropped, never put on the film.
    pub nonfinite: u64,
    /// The render was stopped through [`Control::cancel`] before all its batches were done
    /// (the images then hold the batches finished so far).
    pub cancelled: bool,
    /// What a budget render ([`Control::budget`]) did: its batches, why it stopped,
    /// samples per pixel, the error estimates along the way.
    pub budget: Option<adaptive::Outcome>,
}

/// What a caller steers of a render beyond its options: which of its batches to trace (a
/// part of a split render, design §5.1: a set of whole batches, each seeded by its index in
/// the whole render), whether to keep each batch's pixels for a part file, and a flag that
/// stops it between tiles (Ctrl-C in Python) and a count of finished (batch, tile) items.
#[derive(Default)]
pub struct Control<'a> {
    /// The batches to trace; `None`: all of them.
    pub batches: Option<std::ops::Range<u32>>,
    pub keep_batches: bool,
    pub cancel: Option<&'a std::sync::atomic::AtomicBool>,
    pub items_done: Option<&'a AtomicUsize>,
    /// Render to a budget (a deadline, a samples cap, an error target, adaptive sampling;
    /// see [`adaptive`]): `opts.spp` and `opts.batches` are then replaced by the budget's
    /// open-ended batches of `batch_spp`. Not with `batches` (a part is a fixed render's).
    pub budget: Option<&'a adaptive::Budget>,
}

pub struct RenderResult {
    /// The image (S0 in the polarized mode).
    pub image: FilmImage,
    /// S1, S2, S3 when the integrator is `stokes` (empty otherwise).
    pub stokes: Vec<FilmImage>,
    /// With the `moment` integrator: its name and the image of each sample's squared X, Y,
    /// Z (the second moment; the first is `image`'s X, Y, Z).
    pub moment: Option<(String, FilmImage)>,
    /// Channels after the film's own (the `aov` integrator's, in Mitsuba's order), or in
    /// place of them (a `specfilm`'s bands).
    pub extra: Vec<ExtraImage>,
    /// Whether the film's own channels come first (false for a `specfilm`, whose bands are
    /// its channels; `image` is then only the preview PNG's colour).
    pub film_channels: bool,
    pub stats: RenderStats,
}

/// How an extra image becomes channels.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Channels {
    /// A nested integrator's radiance: R, G, B, A.
    Rgba,
    /// A colour (an albedo): XYZ developed to R, G, B.
    Rgb,
    /// The first n of the three values, as they are.
    Raw(usize),
}

/// An extra image of a render and the channels it writes.
#[derive(Clone, Debug)]
pub struct ExtraImage {
    pub names: Vec<String>,
    pub image: FilmImage,
    pub channels: Channels,
}

impl ExtraImage {
    /// The film pixel format to develop it in and how many of those channels to keep.
    pub fn channels(&self) -> (PixelFormat, usize) {
        match self.channels {
            Channels::Rgba => (PixelFormat::Rgba, 4),
            Channels::Rgb => (PixelFormat::Rgb, 3),
            Channels::Raw(n) => (PixelFormat::Xyz, n),
        }
    }
}

/// Channel names of the Stokes images, after the film's own (Mitsuba's `stokes` order).
pub const STOKES_CHANNELS: [&str; 12] = [
    "S0.R", "S0.G", "S0.B", "S1.R", "S1.G", "S1.B", "S2.R", "S2.G", "S2.B", "S3.R", "S3.G", "S3.B",
];

impl RenderResult {
    fn all_images(&self) -> Vec<&FilmImage> {
        std::iter::once(&self.image).chain(&self.stokes).collect()
    }

    /// A result of the film's image alone.
    fn plain(image: FilmImage, stats: RenderStats) -> RenderResult {
        RenderResult {
            image,
            stokes: Vec::new(),
            moment: None,
            extra: Vec::new(),
            film_channels: true,
            stats,
        }
    }

    fn join(
        &self,
        format: PixelFormat,
        f: impl Fn(&FilmImage, PixelFormat) -> (Vec<&'static str>, Vec<Vec<f32>>),
    ) -> (Vec<String>, Vec<Vec<f32>>) {
        let (names, mut rows) = f(&self.image, format);
        let mut names: Vec<String> = names.into_iter().map(String::from).collect();
        if !self.film_channels {
            names.clear();
            rows.iter_mut().for_each(Vec::clear);
        }
        let extend = |rows: &mut Vec<Vec<f32>>, img: &FilmImage, format, keep: usize| {
            let (_, extra) = f(img, format);
            for (row, e) in rows.iter_mut().zip(extra) {
                row.extend(&e[..keep.min(e.len())]);
            }
        };
        if !self.stokes.is_empty() {
            names.extend(STOKES_CHANNELS.map(String::from));
            for img in self.all_images() {
                extend(&mut rows, img, PixelFormat::Rgb, 3);
            }
        }
        if let Some((name, m2)) = &self.moment {
            for prefix in [name.clone(), format!("m2_{name}")] {
                names.extend(["X", "Y", "Z"].map(|c| format!("{prefix}.{c}")));
            }
            extend(&mut rows, &self.image, PixelFormat::Xyz, 3);
            extend(&mut rows, m2, PixelFormat::Xyz, 3);
        }
        for a in &self.extra {
            names.extend(a.names.iter().cloned());
            let (format, keep) = a.channels();
            extend(&mut rows, &a.image, format, keep);
        }
        (names, rows)
    }

    /// Channel names and per-pixel values: the film's channels, then S0.R..S3.B when the
    /// integrator is `stokes`, `{name}.X..Z` and `m2_{name}.X..Z` when it is `moment`, or
    /// the AOV channels when it is `aov` (as Mitsuba writes them).
    pub fn develop(&self, format: PixelFormat) -> (Vec<String>, Vec<Vec<f32>>) {
        self.join(format, |i, f| i.develop(f))
    }

    /// The variance of the per-pixel mean in the channels of [`RenderResult::develop`].
    pub fn develop_variance(&self, format: PixelFormat) -> (Vec<String>, Vec<Vec<f32>>) {
        self.join(format, |i, f| i.develop_variance(f))
    }

    /// Per batch, the image mean of each channel of [`RenderResult::develop`].
    pub fn batch_image_means(&self, format: PixelFormat) -> Vec<Vec<f32>> {
        let mut means = self.image.batch_image_means(format);
        if !self.film_channels {
            means.iter_mut().for_each(Vec::clear);
        }
        let mut extend = |img: &FilmImage, format, keep: usize| {
            for (m, e) in means.iter_mut().zip(img.batch_image_means(format)) {
                m.extend(&e[..keep.min(e.len())]);
            }
        };
        if let Some((_, m2)) = &self.moment {
            for img in [&self.image, m2] {
                extend(img, PixelFormat::Xyz, 3);
            }
        }
        if !self.stokes.is_empty() {
            for img in self.all_images() {
                extend(img, PixelFormat::Rgb, 3);
            }
        }
        for a in &self.extra {
            let (format, keep) = a.channels();
            extend(&a.image, format, keep);
        }
        means
    }
}

/// How many batches a render has unless told (design §5.1): 16 for independent samples,
/// whose split costs nothing; for a stratifying pattern, one set of all the samples (its
/// full gain), or 16 when a variance is asked for.
pub fn default_batches(pattern: Pattern, variance: bool) -> u32 {
    if !pattern.stratifies() || variance {
        16
    } else {
        1
    }
}

/// The render summary's words on the sampler and its batches.
pub fn describe_batches(pattern: Pattern, spp: u32, batches: u32) -> String {
    let per = spp / batches.max(1);
    match (pattern.stratifies(), batches) {
        (_, 1) => format!("{} sampler, one batch", pattern.name()),
        (false, k) => format!("{} sampler, {k} batches", pattern.name()),
        (true, k) => format!(
            "{} sampler in {k} batches of {per} spp (each batch stratified on its own: more \
             noise than one set of {spp})",
            pattern.name()
        ),
    }
}

/// One image's share of a sample: XYZ (or, for an AOV, up to three plain values) and alpha.
pub(crate) type Splat = ([f32; 3], f32);

/// Renders the world. Deterministic for a given seed whatever the number of threads.
///
/// A world with polarizing elements, or whose integrator is `stokes`, is traced in the
/// polarized mode (Mueller matrices along the path); with `stokes`, the result also holds
/// the S1..S3 images. Otherwise the scalar path runs.
pub fn render(world: &World, opts: &RenderOptions) -> RenderResult {
    render_with(world, opts, &Control::default())
}

/// [`render`] to a budget (see [`Control::budget`]).
pub fn render_to(
    world: &World,
    opts: &RenderOptions,
    budget: Option<&adaptive::Budget>,
) -> RenderResult {
    render_with(
        world,
        opts,
        &Control {
            budget,
            ..Control::default()
        },
    )
}

/// The second moment of a sample's XYZ as Mitsuba's `moment` reports it: that of a sample
/// of four wavelengths, whose colour noise is larger than that of spektral's eight. The
/// eight are two interleaved stratified sets of four (offsets u and u + 1/8, each uniform),
/// each distributed as Mitsuba's sample: the mean of their squares estimates its moment.
/// After dispersion only the hero is left, and the plain square is the moment.
fn four_wavelength_second_moment(l: SampledSpectrum, wl: &Wavelengths, xyz: [f32; 3]) -> [f32; 3] {
    if wl.secondary_terminated() {
        return xyz.map(|v| v * v);
    }
    let half = |parity: usize| {
        let mut s = l;
        for (i, v) in s.0.iter_mut().enumerate() {
            if i % 2 != parity {
                *v = 0.0;
            }
        }
        cie::spectrum_to_xyz(s, wl).map(|v| 2.0 * v)
    };
    let (a, b) = (half(0), half(1));
    std::array::from_fn(|c| 0.5 * (a[c] * a[c] + b[c] * b[c]))
}

/// [`render`] steered by `control`: some of the batches, kept, cancellable.
pub fn render_with(world: &World, opts: &RenderOptions, control: &Control) -> RenderResult {
    let settings = world.integrator.path_settings();
    let up = world.camera.up();
    if let Some(setup) = &world.aov {
        return aov::render(world, setup, opts, control);
    }
    if !world.bands.is_empty() {
        return bands::render(world, opts, control);
    }
    if let Some(name) = &world.moment {
        // Two images of the same samples: X, Y, Z, and their squares.
        let (images, stats) = render_images(world, opts, control, 2, |ray, wl, rng, out, tap| {
            let (l, alpha) = world.radiance(&world.integrator, ray, wl, rng);
            *tap = l;
            let xyz = cie::spectrum_to_xyz(l, wl);
            out[0] = (xyz, alpha);
            out[1] = (four_wavelength_second_moment(l, wl, xyz), alpha);
        });
        let [image, m2]: [FilmImage; 2] = images.try_into().expect("two images");
        return RenderResult {
            moment: Some((name.clone(), m2)),
            ..RenderResult::plain(image, stats)
        };
    }
    if world.stokes {
        let (images, stats) = render_images(world, opts, control, 4, |ray, wl, rng, out, tap| {
            let (s, alpha) = path::li_stokes(world, &settings, ray, up, wl, rng);
            *tap = world.sensor_response(s.0[0], wl);
            for (o, s) in out.iter_mut().zip(s.0) {
                *o = (
                    cie::spectrum_to_xyz(world.sensor_response(s, wl), wl),
                    alpha,
                );
            }
        });
        let mut images = images.into_iter();
        let s0 = images.next().expect("four images");
        RenderResult {
            stokes: images.collect(),
            ..RenderResult::plain(s0, stats)
        }
    } else {
        // Polarized without `stokes`: only S0 is kept, and S0 does not depend on the Stokes
        // basis (no rotation needed).
        let (images, stats) = render_images(world, opts, control, 1, |ray, wl, rng, out, tap| {
            let (l, alpha) = world.radiance(&world.integrator, ray, wl, rng);
            *tap = l;
            out[0] = (cie::spectrum_to_xyz(l, wl), alpha);
        });
        let image = images.into_iter().next().expect("one image");
        RenderResult::plain(image, stats)
    }
}

/// The tile loop: `n` images from one sample function, which writes each image's share of
/// a sample into its slice (radiance as XYZ, S0..S3, a second moment, AOVs). A sample with
/// any non-finite value is dropped from every image.
///
/// One parallel loop over (batch, tile) pairs, claimed in order from an atomic counter, so
/// no batch waits for another: a worker renders its tile's block alone and hands it to the
/// [`Assembly`], which adds blocks into their batch in tile order and batches into the film
/// in batch order (the same bits whatever the thread count).
pub(crate) fn render_images(
    world: &World,
    opts: &RenderOptions,
    control: &Control,
    n: usize,
    sample: impl Fn(
        crate::geometry::Ray,
        &mut Wavelengths,
        &mut SampleStream,
        &mut [Splat],
        &mut SampledSpectrum,
    ) + Sync,
) -> (Vec<FilmImage>, RenderStats) {
    render_images_weighted(world, opts, control, n, 1, sample)
}

/// [`render_images`] where the first `film_images` images are the film's own channels,
/// which the sensor's ray weight scales (Mitsuba scales what the integrator returns, not
/// its extra outputs).
pub(crate) fn render_images_weighted(
    world: &World,
    opts: &RenderOptions,
    control: &Control,
    n: usize,
    film_images: usize,
    sample: impl Fn(
        crate::geometry::Ray,
        &mut Wavelengths,
        &mut SampleStream,
        &mut [Splat],
        &mut SampledSpectrum,
    ) + Sync,
) -> (Vec<FilmImage>, RenderStats) {
    let start = Instant::now();
    let (w, h) = (world.film.width, world.film.height);
    let filter = world.film.reconstruction_filter();
    let spp = opts.spp.max(1);
    let budget = control.budget;
    let batches = match budget {
        Some(b) => b.max_batches.max(1),
        None => opts.batches.clamp(1, spp),
    };
    // With `sample_border`, the ring of `border` pixels outside the film is traced too (its
    // samples splat into the film's edge pixels); pixel indices then count on that wider
    // grid. Without it, the indices are the film's own.
    let border = if world.film.sample_border {
        filter.border() as i32
    } else {
        0
    };
    let (gw, gh) = (w as i32 + 2 * border, h as i32 + 2 * border);
    let tile = tile_size(gw as u32, gh as u32, batches) as i32;
    let mut tiles = Vec::new();
    for y0 in (-border..h as i32 + border).step_by(tile as usize) {
        for x0 in (-border..w as i32 + border).step_by(tile as usize) {
            tiles.push((
                x0,
                y0,
                tile.min(w as i32 + border - x0),
                tile.min(h as i32 + border - y0),
            ));
        }
    }
    // A part traces only its batches; they keep the seeds and tiles of the whole render.
    let traced = control.batches.clone().unwrap_or(0..batches);
    let traced = traced.start.min(batches)..traced.end.min(batches);
    let bar = match budget {
        Some(_) => budget_progress(opts.progress),
        None => progress_bar(opts.progress, (tiles.len() * traced.len()) as u64),
    };
    let controller = budget.map(|b| {
        adaptive::Controller::new(
            b,
            world.sampler,
            opts.seed,
            adaptive::Grid {
                border: border as u32,
                tiles: tiles.len(),
            },
        )
    });
    let nonfinite = AtomicU64::new(0);
    let mut assembly = Assembly::new(
        w,
        h,
        tiles.len(),
        n,
        traced.start as usize,
        control.keep_batches,
    );
    assembly.tracker = budget.map(|b| {
        adaptive::Tracker::new(w, h, tiles.len(), world.film.pixel_format, b, bar.clone())
    });
    let assembly = Mutex::new(assembly);
    let cancelled = || control.cancel.is_some_and(|c| c.load(Ordering::Relaxed));
    let needs_aperture = world.camera.needs_aperture_sample();
    // Runs of batches: one for a fixed render (batch b holds samples [s0, s1) of every
    // pixel, one randomization of the pattern); a budget render's controller plans them.
    let mut segment = match &controller {
        None => Some(adaptive::Segment::fixed(
            traced.start,
            traced
                .clone()
                .map(|b| {
                    let s0 = (spp as u64 * b as u64 / batches as u64) as u32;
                    let s1 = (spp as u64 * (b as u64 + 1) / batches as u64) as u32;
                    world.sampler.set(opts.seed, b, s0, s1 - s0)
                })
                .collect(),
        )),
        Some(c) => lock(&assembly)
            .tracker
            .as_ref()
            .and_then(|t| c.next_segment(0, t)),
    };
    let mut traced_samples = 0u64;
    while let Some(seg) = segment.take() {
        if controller.is_none() {
            traced_samples = seg.samples_per_pixel();
        }
        run_segment(
            &seg,
            &tiles,
            world,
            (n, film_images),
            &filter,
            (border, gw),
            needs_aperture,
            &sample,
            &Shared {
                assembly: &assembly,
                controller: controller.as_ref(),
                control,
                bar: bar.as_ref(),
                nonfinite: &nonfinite,
            },
        );
        if cancelled() {
            break;
        }
        if let Some(c) = &controller {
            let a = lock(&assembly);
            segment = a
                .tracker
                .as_ref()
                .and_then(|t| c.next_segment(a.first as u32, t));
        }
    }
    if let Some(bar) = bar {
        bar.finish_and_clear();
    }
    let assembly = assembly.into_inner().unwrap_or_else(|e| e.into_inner());
    let outcome = assembly.tracker.map(|mut t| {
        t.final_check(&assembly.images[0]);
        let stop = match &controller {
            Some(c) if c.stopped_by_deadline() => adaptive::Stop::Deadline,
            Some(c) if c.stop_at() <= t.batches() => adaptive::Stop::Target,
            _ => adaptive::Stop::MaxSamples,
        };
        t.into_outcome(stop)
    });
    let samples = match &outcome {
        // Every traced pixel of the grid, the border ring at its nearest film pixel's count.
        Some(o) => {
            let film: u64 = o.samples_per_pixel.iter().map(|&s| s as u64).sum();
            film * (gw as u64 * gh as u64) / (w as u64 * h as u64).max(1)
        }
        None => gw as u64 * gh as u64 * traced_samples,
    };
    let complete = match &outcome {
        Some(_) => !cancelled(),
        None => assembly.first == traced.end as usize,
    };
    (
        assembly.images,
        RenderStats {
            elapsed: start.elapsed(),
            samples,
            nonfinite: nonfinite.into_inner(),
            cancelled: !complete,
            budget: outcome,
        },
    )
}

/// What the workers of a segment share beside the scene.
struct Shared<'a> {
    assembly: &'a Mutex<Assembly>,
    controller: Option<&'a adaptive::Controller<'a>>,
    control: &'a Control<'a>,
    bar: Option<&'a indicatif::ProgressBar>,
    nonfinite: &'a AtomicU64,
}

/// Traces one segment's (batch, tile) items on every thread, claimed in order from an
/// atomic counter.
#[allow(clippy::too_many_arguments)]
fn run_segment(
    seg: &adaptive::Segment,
    tiles: &[(i32, i32, i32, i32)],
    world: &World,
    // Images, and how many of them (the first) are the film's own, which the sensor's
    // ray weight scales.
    (n, film_images): (usize, usize),
    filter: &crate::film::ReconstructionFilter,
    (border, gw): (i32, i32),
    needs_aperture: bool,
    sample: &(
         impl Fn(
        crate::geometry::Ray,
        &mut Wavelengths,
        &mut SampleStream,
        &mut [Splat],
        &mut SampledSpectrum,
    ) + Sync
     ),
    shared: &Shared,
) {
    let items = tiles.len() * (seg.end - seg.first) as usize;
    // Adaptive in wavelength: each tile learns the spectrum of its colour signal; in
    // pixels: what each pixel's samples cost.
    let learn = shared.controller.is_some_and(|c| c.learns_wavelengths());
    let learn_cost = shared.controller.is_some_and(|c| c.learns_costs());
    let next = AtomicUsize::new(0);
    let control = shared.control;
    let cancelled = || control.cancel.is_some_and(|c| c.load(Ordering::Relaxed));
    let worker = || {
        let mut out: Vec<Splat> = vec![([0.0; 3], 0.0); n];
        loop {
            let item = next.fetch_add(1, Ordering::Relaxed);
            if item >= items || cancelled() {
                break;
            }
            let (b, t) = (seg.first + (item / tiles.len()) as u32, item % tiles.len());
            if shared.controller.is_some_and(|c| !c.admit(b)) {
                break;
            }
            let (x0, y0, tw, th) = tiles[t];
            let mut blocks: Vec<Block> = (0..n)
                .map(|_| Block::for_tile(x0, y0, tw, th, filter))
                .collect();
            let mut bad = 0u64;
            let density = seg.density(t);
            let mut energy = learn.then(Energy::default);
            let mut cost = learn_cost.then(|| adaptive::TileCost::new(x0, y0, tw, th));
            for y in y0..y0 + th {
                // A stopped render drops the tile it is in (the result is incomplete anyway).
                if cancelled() {
                    return;
                }
                for x in x0..x0 + tw {
                    let pixel_index = (y + border) as u64 * gw as u64 + (x + border) as u64;
                    let (set, scale) = seg.pixel(b, pixel_index);
                    for i in 0..set.count() {
                        let mut rng = set.stream(pixel_index, i);
                        let pos = Vec2::new(x as f32, y as f32) + rng.next_2d();
                        let u_wavelength = rng.next_1d();
                        let (mut wl, bins) = match density {
                            Some(d) => {
                                let (wl, bins) = d.sample_binned(u_wavelength);
                                (wl, Some(bins))
                            }
                            None => (Wavelengths::sample_visible(u_wavelength), None),
                        };
                        let aperture = if needs_aperture {
                            rng.next_2d()
                        } else {
                            Vec2::ZERO
                        };
                        let (ray, weight) = world.camera.sample_ray(pos, aperture);
                        let mut tap = SampledSpectrum::ZERO;
                        sample(ray, &mut wl, &mut rng, &mut out, &mut tap);
                        if weight != 1.0 {
                            for (v, _) in &mut out[..film_images] {
                                *v = v.map(|c| c * weight);
                            }
                            tap *= weight;
                        }
                        if out
                            .iter()
                            .all(|(v, a)| v.iter().all(|v| v.is_finite()) && a.is_finite())
                        {
                            for (block, &(v, alpha)) in blocks.iter_mut().zip(&out) {
                                block.splat_scaled(filter, pos.x, pos.y, v, alpha, scale);
                            }
                            if let Some(e) = &mut energy {
                                e.add(
                                    &tap,
                                    &wl,
                                    bins.unwrap_or_else(|| visible_bins(u_wavelength)),
                                );
                            }
                        } else {
                            bad += 1;
                        }
                        if let Some(c) = &mut cost {
                            c.add(x, y, rng.dimensions());
                        }
                    }
                }
            }
            if bad > 0 {
                shared.nonfinite.fetch_add(bad, Ordering::Relaxed);
            }
            if let Some(bar) = shared.bar {
                bar.inc(1);
            }
            if let Some(c) = shared.controller {
                c.item_done();
            }
            if let Some(done) = control.items_done {
                done.fetch_add(1, Ordering::Relaxed);
            }
            // A poisoned lock means another worker panicked: its panic is the one to see.
            if let Ok(mut a) = shared.assembly.lock() {
                if let (Some(t), Some(c)) = (&mut a.tracker, cost) {
                    t.add_cost(&c);
                }
                if let Some(stop) = a.add(b as usize, t, blocks, energy, seg)
                    && let Some(c) = shared.controller
                {
                    c.stop(stop as u32);
                }
            }
        }
    };
    let workers = rayon::current_num_threads().min(items).max(1);
    rayon::scope(|s| {
        for _ in 0..workers {
            s.spawn(|_| worker());
        }
    });
}

fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|e| e.into_inner())
}

/// The tile side for a w × h film in `batches` batches: 16, or 8 when 16 would give fewer
/// than 64 (batch, tile) work items, so that a small image (or a single-batch render)
/// keeps every core busy to the end. A function of the film and the batch count only: the
/// thread count never changes the image.
fn tile_size(w: u32, h: u32, batches: u32) -> u32 {
    let items = |t: u32| w.div_ceil(t) as u64 * h.div_ceil(t) as u64 * batches as u64;
    if items(TILE) >= 64 { TILE } else { TILE / 2 }
}

/// The largest side of a render tile in pixels (the film budget counts its blocks).
pub const TILE: u32 = 16;

/// Puts finished blocks together in a fixed order: within a batch by tile index, batches
/// into the film by batch index. Workers claim items in order, so only the few batches in
/// flight are held at once.
struct Assembly {
    width: u32,
    height: u32,
    tiles: usize,
    images: Vec<FilmImage>,
    /// The first batch not yet in the film, and from it on, the batches in flight.
    first: usize,
    open: VecDeque<OpenBatch>,
    /// Batches from this one on are left out (a budget render's stop).
    limit: usize,
    /// A budget render's watcher of the batches joining the film.
    tracker: Option<adaptive::Tracker>,
}

struct OpenBatch {
    images: Option<Vec<BatchImage>>,
    /// Each tile's colour signal per wavelength bin, in tile order (wavelength adaptivity).
    energy: Vec<Energy>,
    /// Tiles added so far (0..added), and the blocks that arrived ahead of their turn.
    added: usize,
    waiting: BTreeMap<usize, (Vec<Block>, Option<Energy>)>,
}

impl Assembly {
    /// Assembles `n` images of batches `first..` (a part starts at its first batch).
    fn new(width: u32, height: u32, tiles: usize, n: usize, first: usize, keep: bool) -> Self {
        Assembly {
            width,
            height,
            tiles,
            images: (0..n)
                .map(|_| {
                    if keep {
                        FilmImage::keeping_batches(width, height)
                    } else {
                        FilmImage::new(width, height)
                    }
                })
                .collect(),
            first,
            open: VecDeque::new(),
            limit: usize::MAX,
            tracker: None,
        }
    }

    /// Adds a tile's blocks; returns the batch count at which a budget render stops when
    /// a batch joining the film meets its target.
    fn add(
        &mut self,
        batch: usize,
        tile: usize,
        blocks: Vec<Block>,
        energy: Option<Energy>,
        segment: &adaptive::Segment,
    ) -> Option<usize> {
        if batch >= self.limit {
            return None;
        }
        let slot = batch - self.first;
        while self.open.len() <= slot {
            self.open.push_back(OpenBatch {
                images: None,
                energy: Vec::new(),
                added: 0,
                waiting: BTreeMap::new(),
            });
        }
        let (w, h, n) = (self.width, self.height, self.images.len());
        let open = &mut self.open[slot];
        open.waiting.insert(tile, (blocks, energy));
        while let Some((blocks, energy)) = open.waiting.remove(&open.added) {
            let images = open
                .images
                .get_or_insert_with(|| (0..n).map(|_| BatchImage::new(w, h)).collect());
            for (image, block) in images.iter_mut().zip(&blocks) {
                image.add_block(block);
            }
            open.energy.extend(energy);
            open.added += 1;
        }
        while self.first < self.limit && self.open.front().is_some_and(|o| o.added == self.tiles) {
            let Some(o) = self.open.pop_front() else {
                break;
            };
            if let Some(done) = o.images {
                for (image, batch) in self.images.iter_mut().zip(&done) {
                    image.add_batch(batch);
                }
                if let Some(t) = &mut self.tracker {
                    // In batch and tile order: the learned densities do not depend on timing.
                    t.add_energy(&o.energy);
                    if t.on_batch(self.first as u32, &done[0], &self.images[0], segment) {
                        self.limit = self.first + 1;
                    }
                }
            }
            self.first += 1;
        }
        (self.limit < usize::MAX).then_some(self.limit)
    }
}

/// A budget render's progress: time, and the error estimate falling (in its message).
fn budget_progress(enabled: bool) -> Option<indicatif::ProgressBar> {
    use std::io::IsTerminal;
    if !enabled || !std::io::stderr().is_terminal() {
        return None;
    }
    let bar = indicatif::ProgressBar::new_spinner();
    bar.set_style(
        indicatif::ProgressStyle::with_template("{spinner} rendering {elapsed} {msg}")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_spinner()),
    );
    bar.enable_steady_tick(Duration::from_millis(200));
    Some(bar)
}

fn progress_bar(enabled: bool, total: u64) -> Option<indicatif::ProgressBar> {
    use std::io::IsTerminal;
    if !enabled || !std::io::stderr().is_terminal() {
        return None;
    }
    let bar = indicatif::ProgressBar::new(total);
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{spinner} rendering [{bar:40}] {percent}% ({eta} left)",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar())
        .progress_chars("=> "),
    );
    Some(bar)
}
