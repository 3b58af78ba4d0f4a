//! The renderer: bind a scene, then trace it over owned tiles with rayon, in K independent
//! batches whose spread gives the variance of the result.

pub mod bind;
pub mod bsdf;
pub mod camera;
pub mod direct;
pub mod emitter;
pub mod fresnel;
pub mod path;
pub mod texture;

pub use bind::{BindOptions, World, bind, bind_with};

use crate::film::{BatchImage, Block, FilmImage};
use crate::ir;
use crate::sample::SampleStream;
use crate::spectral::{Wavelengths, cie};
use glam::Vec2;
use rayon::prelude::*;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, Instant};

const TILE: u32 = 16;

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
    pub image: FilmImage,
    pub stats: RenderStats,
}

impl World {
    fn path_settings(&self) -> path::PathSettings {
        let (max_depth, rr_depth, hide_emitters) = self.integrator.as_path();
        path::PathSettings {
            max_depth: if max_depth < 0 {
                u32::MAX
            } else {
                max_depth as u32
            },
            rr_depth,
            hide_emitters,
        }
    }

    /// Radiance and alpha along a camera ray, by the scene's integrator.
    fn li(
        &self,
        path_settings: &path::PathSettings,
        ray: crate::geometry::Ray,
        wl: &mut Wavelengths,
        rng: &mut SampleStream,
    ) -> (crate::spectral::SampledSpectrum, f32) {
        match self.integrator {
            ir::Integrator::Direct {
                emitter_samples,
                bsdf_samples,
                hide_emitters,
            } => direct::li(
                self,
                &direct::DirectSettings {
                    emitter_samples,
                    bsdf_samples,
                    hide_emitters,
                },
                ray,
                wl,
                rng,
            ),
            _ => path::li(self, path_settings, ray, wl, rng),
        }
    }
}

/// Renders the world. Deterministic for a given seed whatever the number of threads.
pub fn render(world: &World, opts: &RenderOptions) -> RenderResult {
    let start = Instant::now();
    let (w, h) = (world.film.width, world.film.height);
    let filter = world.film.reconstruction_filter();
    let settings = world.path_settings();
    let spp = opts.spp.max(1);
    let batches = opts.batches.clamp(1, spp);
    let mut tiles = Vec::new();
    for y0 in (0..h).step_by(TILE as usize) {
        for x0 in (0..w).step_by(TILE as usize) {
            tiles.push((x0, y0, TILE.min(w - x0), TILE.min(h - y0)));
        }
    }
    let bar = progress_bar(opts.progress, tiles.len() as u64 * batches as u64);
    let nonfinite = AtomicU64::new(0);
    let mut image = FilmImage::new(w, h);
    for b in 0..batches {
        // Samples [s0, s1) of every pixel belong to batch b.
        let s0 = (spp as u64 * b as u64 / batches as u64) as u32;
        let s1 = (spp as u64 * (b as u64 + 1) / batches as u64) as u32;
        let blocks: Vec<Block> = tiles
            .par_iter()
            .map(|&(x0, y0, tw, th)| {
                let mut block = Block::for_tile(x0, y0, tw, th, &filter);
                let mut bad = 0u64;
                for y in y0..y0 + th {
                    for x in x0..x0 + tw {
                        let pixel_index = y as u64 * w as u64 + x as u64;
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
                            let (l, alpha) = world.li(&settings, ray, &mut wl, &mut rng);
                            let xyz = cie::spectrum_to_xyz(l, &wl);
                            if xyz.iter().all(|v| v.is_finite()) {
                                block.splat(&filter, pos.x, pos.y, xyz, alpha);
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
                block
            })
            .collect();
        let mut batch = BatchImage::new(w, h);
        for block in &blocks {
            batch.add_block(block);
        }
        image.add_batch(&batch);
    }
    if let Some(bar) = bar {
        bar.finish_and_clear();
    }
    RenderResult {
        image,
        stats: RenderStats {
            elapsed: start.elapsed(),
            samples: w as u64 * h as u64 * spp as u64,
            nonfinite: nonfinite.into_inner(),
        },
    }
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
