//! The renderer: bind a scene, then trace it over owned tiles with rayon, in K independent
//! batches whose spread gives the variance of the result.

pub mod bind;
pub mod bsdf;
pub mod camera;
pub mod direct;
pub mod emitter;
pub mod medium;
pub mod path;
pub mod polarization;
pub mod shading;
pub mod texture;
pub mod volpath;
pub mod world;

pub use bind::{BindOptions, bind, bind_with};
pub use world::World;

use crate::film::{BatchImage, Block, FilmImage};
use crate::raster::PixelFormat;
use crate::sample::SampleStream;
use crate::spectral::{Wavelengths, cie};
use glam::Vec2;
use rayon::prelude::*;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, Instant};

/// The side of a render tile in pixels (the film budget counts its blocks).
pub const TILE: u32 = 16;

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
}

pub struct RenderResult {
    /// The image (S0 in the polarized mode).
    pub image: FilmImage,
    /// S1, S2, S3 when the integrator is `stokes` (empty otherwise).
    pub stokes: Vec<FilmImage>,
    /// With the `moment` integrator: its name and the image of each sample's squared X, Y,
    /// Z (the second moment; the first is `image`'s X, Y, Z).
    pub moment: Option<(String, FilmImage)>,
    pub stats: RenderStats,
}

/// Channel names of the Stokes images, after the film's own (Mitsuba's `stokes` order).
pub const STOKES_CHANNELS: [&str; 12] = [
    "S0.R", "S0.G", "S0.B", "S1.R", "S1.G", "S1.B", "S2.R", "S2.G", "S2.B", "S3.R", "S3.G", "S3.B",
];

impl RenderResult {
    fn all_images(&self) -> Vec<&FilmImage> {
        std::iter::once(&self.image).chain(&self.stokes).collect()
    }

    fn join(
        &self,
        format: PixelFormat,
        f: impl Fn(&FilmImage, PixelFormat) -> (Vec<&'static str>, Vec<Vec<f32>>),
    ) -> (Vec<String>, Vec<Vec<f32>>) {
        let (names, mut rows) = f(&self.image, format);
        let mut names: Vec<String> = names.into_iter().map(String::from).collect();
        let extend = |rows: &mut Vec<Vec<f32>>, img: &FilmImage, format| {
            let (_, extra) = f(img, format);
            for (row, e) in rows.iter_mut().zip(extra) {
                row.extend(e);
            }
        };
        if !self.stokes.is_empty() {
            names.extend(STOKES_CHANNELS.map(String::from));
            for img in self.all_images() {
                extend(&mut rows, img, PixelFormat::Rgb);
            }
        }
        if let Some((name, m2)) = &self.moment {
            for prefix in [name.clone(), format!("m2_{name}")] {
                names.extend(["X", "Y", "Z"].map(|c| format!("{prefix}.{c}")));
            }
            extend(&mut rows, &self.image, PixelFormat::Xyz);
            extend(&mut rows, m2, PixelFormat::Xyz);
        }
        (names, rows)
    }

    /// Channel names and per-pixel values: the film's channels, then S0.R..S3.B when the
    /// integrator is `stokes`, or `{name}.X..Z` and `m2_{name}.X..Z` when it is `moment`
    /// (as Mitsuba writes them).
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
        if let Some((_, m2)) = &self.moment {
            for img in [&self.image, m2] {
                for (m, e) in means.iter_mut().zip(img.batch_image_means(PixelFormat::Xyz)) {
                    m.extend(e);
                }
            }
            return means;
        }
        if !self.stokes.is_empty() {
            for img in self.all_images() {
                for (m, e) in means
                    .iter_mut()
                    .zip(img.batch_image_means(PixelFormat::Rgb))
                {
                    m.extend(e);
                }
            }
        }
        means
    }
}

/// Renders the world. Deterministic for a given seed whatever the number of threads.
///
/// A world with polarizing elements, or whose integrator is `stokes`, is traced in the
/// polarized mode (Mueller matrices along the path); with `stokes`, the result also holds
/// the S1..S3 images. Otherwise the scalar path runs.
pub fn render(world: &World, opts: &RenderOptions) -> RenderResult {
    let settings = world.integrator.path_settings();
    let up = world.camera.up();
    if let Some(name) = &world.moment {
        // Two images of the same samples: X, Y, Z, and their squares.
        let (images, stats) = render_images::<2>(world, opts, [false, true], |ray, wl, rng| {
            let (l, alpha) = if world.polarized {
                let (s, alpha) = path::li_generic::<polarization::MuellerSpectrum>(
                    world, &settings, ray, wl, rng,
                );
                (s.0[0], alpha)
            } else {
                world.li(ray, wl, rng)
            };
            ([l, l], alpha)
        });
        let [image, m2] = images;
        return RenderResult {
            image,
            stokes: Vec::new(),
            moment: Some((name.clone(), m2)),
            stats,
        };
    }
    if world.stokes {
        let (images, stats) = render_images::<4>(world, opts, [false; 4], |ray, wl, rng| {
            let (s, alpha) = path::li_stokes(world, &settings, ray, up, wl, rng);
            (s.0, alpha)
        });
        let [s0, s1, s2, s3] = images;
        RenderResult {
            image: s0,
            stokes: vec![s1, s2, s3],
            moment: None,
            stats,
        }
    } else if world.polarized {
        // Only S0 is kept, and S0 does not depend on the Stokes basis: no rotation needed.
        let (images, stats) = render_images::<1>(world, opts, [false], |ray, wl, rng| {
            let (s, alpha) =
                path::li_generic::<polarization::MuellerSpectrum>(world, &settings, ray, wl, rng);
            ([s.0[0]], alpha)
        });
        let [image] = images;
        RenderResult {
            image,
            stokes: Vec::new(),
            moment: None,
            stats,
        }
    } else {
        let (images, stats) = render_images::<1>(world, opts, [false], |ray, wl, rng| {
            let (l, alpha) = world.li(ray, wl, rng);
            ([l], alpha)
        });
        let [image] = images;
        RenderResult {
            image,
            stokes: Vec::new(),
            moment: None,
            stats,
        }
    }
}

/// The tile loop: `N` images from one sample function (radiance, or S0..S3); image i
/// splats each sample's X, Y, Z squared where `squared[i]` (a second moment).
fn render_images<const N: usize>(
    world: &World,
    opts: &RenderOptions,
    squared: [bool; N],
    sample: impl Fn(
        crate::geometry::Ray,
        &mut Wavelengths,
        &mut SampleStream,
    ) -> ([crate::spectral::SampledSpectrum; N], f32)
    + Sync,
) -> ([FilmImage; N], RenderStats) {
    let start = Instant::now();
    let (w, h) = (world.film.width, world.film.height);
    let filter = world.film.reconstruction_filter();
    let spp = opts.spp.max(1);
    let batches = opts.batches.clamp(1, spp);
    // With `sample_border`, the ring of `border` pixels outside the film is traced too (its
    // samples splat into the film's edge pixels); pixel indices then count on that wider
    // grid. Without it, the indices are the film's own.
    let border = if world.film.sample_border {
        filter.border() as i32
    } else {
        0
    };
    let (gw, gh) = (w as i32 + 2 * border, h as i32 + 2 * border);
    let mut tiles = Vec::new();
    for y0 in (-border..h as i32 + border).step_by(TILE as usize) {
        for x0 in (-border..w as i32 + border).step_by(TILE as usize) {
            let (tw, th) = (TILE as i32, TILE as i32);
            tiles.push((
                x0,
                y0,
                tw.min(w as i32 + border - x0),
                th.min(h as i32 + border - y0),
            ));
        }
    }
    let bar = progress_bar(opts.progress, tiles.len() as u64 * batches as u64);
    let nonfinite = AtomicU64::new(0);
    let mut images: [FilmImage; N] = std::array::from_fn(|_| FilmImage::new(w, h));
    for b in 0..batches {
        // Samples [s0, s1) of every pixel belong to batch b.
        let s0 = (spp as u64 * b as u64 / batches as u64) as u32;
        let s1 = (spp as u64 * (b as u64 + 1) / batches as u64) as u32;
        let blocks: Vec<[Block; N]> = tiles
            .par_iter()
            .map(|&(x0, y0, tw, th)| {
                let mut blocks: [Block; N] =
                    std::array::from_fn(|_| Block::for_tile(x0, y0, tw, th, &filter));
                let mut bad = 0u64;
                for y in y0..y0 + th {
                    for x in x0..x0 + tw {
                        let pixel_index = (y + border) as u64 * gw as u64 + (x + border) as u64;
                        for s in s0..s1 {
                            let mut rng = SampleStream::new(opts.seed, pixel_index, s as u64);
                            let pos = Vec2::new(x as f32, y as f32) + rng.next_2d();
                            let mut wl = Wavelengths::sample_visible(rng.next_1d());
                            let aperture = if world.camera.needs_aperture_sample() {
                                rng.next_2d()
                            } else {
                                Vec2::ZERO
                            };
                            let ray = world.camera.generate_ray(pos, aperture);
                            let (l, alpha) = sample(ray, &mut wl, &mut rng);
                            let xyz = l.map(|l| cie::spectrum_to_xyz(l, &wl));
                            if xyz.iter().flatten().all(|v| v.is_finite()) {
                                for ((block, xyz), sq) in blocks.iter_mut().zip(xyz).zip(squared) {
                                    let xyz = if sq { xyz.map(|v| v * v) } else { xyz };
                                    block.splat(&filter, pos.x, pos.y, xyz, alpha);
                                }
                            } else {
                                bad += 1;
                            }
                        }
                    }
                }
                if bad > 0 {
                    nonfinite.fetch_add(bad, Ordering::Relaxed);
                }
                if let Some(bar) = &bar {
                    bar.inc(1);
                }
                blocks
            })
            .collect();
        for (i, image) in images.iter_mut().enumerate() {
            let mut batch = BatchImage::new(w, h);
            for block in &blocks {
                batch.add_block(&block[i]);
            }
            image.add_batch(&batch);
        }
    }
    if let Some(bar) = bar {
        bar.finish_and_clear();
    }
    (
        images,
        RenderStats {
            elapsed: start.elapsed(),
            samples: gw as u64 * gh as u64 * spp as u64,
            nonfinite: nonfinite.into_inner(),
        },
    )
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
