//! Mitsuba's `specfilm`: each channel is a band, ∫ L(λ)·S(λ) dλ for its sensitivity S,
//! estimated from a sample's N wavelengths as Σ S(λᵢ)·L(λᵢ)/pdf(λᵢ) / N (Mitsuba draws
//! the wavelengths from the bands' summed sensitivity instead: the same expectation) and
//! splatted through the film's filter like the image. Three bands share an image; the
//! colour image is kept too, for the preview PNG.

use super::{Channels, ExtraImage, RenderOptions, RenderResult, World, render_images_weighted};
use crate::spectral::{N_WAVELENGTHS, cie};

pub fn render(world: &World, opts: &RenderOptions, control: &super::Control) -> RenderResult {
    let bands = &world.bands;
    let groups = bands.len().div_ceil(3);
    let (images, stats) = render_images_weighted(
        world,
        opts,
        control,
        1 + groups,
        1 + groups,
        |ray, wl, rng, out, tap| {
            let (l, alpha) = world.radiance(&world.integrator, ray, wl, rng);
            *tap = l;
            out[0] = (cie::spectrum_to_xyz(l, wl), alpha);
            let w = wl.weights();
            for (g, slot) in out[1..].iter_mut().enumerate() {
                let mut v = [0.0f32; 3];
                for (c, (_, s)) in bands.iter().skip(3 * g).take(3).enumerate() {
                    let sens = s.eval(wl);
                    v[c] = (0..N_WAVELENGTHS)
                        .map(|i| sens.0[i] * l.0[i] * w.0[i])
                        .sum::<f32>()
                        / N_WAVELENGTHS as f32;
                }
                *slot = (v, alpha);
            }
        },
    );
    let mut images = images.into_iter();
    let colour = images.next().expect("the colour image");
    let extra = images
        .enumerate()
        .map(|(g, image)| {
            let names: Vec<String> = bands
                .iter()
                .skip(3 * g)
                .take(3)
                .map(|(n, _)| n.clone())
                .collect();
            ExtraImage {
                channels: Channels::Raw(names.len()),
                names,
                image,
            }
        })
        .collect();
    RenderResult {
        extra,
        film_channels: false,
        ..RenderResult::plain(colour, stats)
    }
}
