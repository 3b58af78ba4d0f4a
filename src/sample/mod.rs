//! Random numbers and warps.
//!
//! Every random number is a pure function of (seed, batch, pixel, sample index, dimension),
//! so an image depends only on its seed, never on the thread count or the tile order.
//!
//! The sampling contract (design §5.1): a render is made of batches; each batch is one
//! randomization of the sampler's pattern with a complete set of samples per pixel
//! ([`SampleSet`]), and each sample reads its dimensions from a [`SampleStream`]. Every
//! pattern gives each single value a uniform distribution over the randomizations (so any
//! estimate is unbiased), and the stratifying ones spread a pixel's set evenly.

mod hash;
mod pattern;
mod warp;

pub use hash::permute;
pub use pattern::{Pattern, SampleSet, SampleStream};
pub use warp::*;
