//! Mitsuba's `aov` integrator: per sample, each nested integrator's radiance and the
//! arbitrary output variables of the first surface the camera ray meets, each splatted
//! through the film's filter like the image (so a pixel holds the filtered mean of its
//! samples, fractional where shapes meet, as in Mitsuba).
//!
//! The film's own channels are the first nested integrator's image; its samples come from
//! the stream a render without `aov` would use, so that image is the same. The other nested
//! integrators continue the same stream (Mitsuba's samplers do the same) from the camera
//! ray's wavelengths.

use super::bsdf::{Bsdf, BsdfModel, ShadingPoint};
use super::world::{Integrator, World};
use super::{Channels, ExtraImage, RenderOptions, RenderResult, Splat, render_images};
use crate::geometry::{Ray, SurfaceHit};
use crate::sample::SampleStream;
use crate::spectral::{SampledSpectrum, Wavelengths, cie};
use glam::Vec3;

use crate::raster::AovKind;

/// The `aov` integrator as bound: its nested integrators with their names, and the
/// outputs with the channel names each writes.
#[derive(Clone, Debug)]
pub struct AovSetup {
    pub integrators: Vec<(String, Integrator)>,
    pub outputs: Vec<(Vec<String>, AovKind)>,
    /// Where the scene's origin is in the world bind built (which puts the camera at 0):
    /// positions are written in the scene's coordinates.
    pub scene_origin: Vec3,
}

/// Renders the film's image and every AOV in one pass over the samples.
pub fn render(
    world: &World,
    setup: &AovSetup,
    opts: &RenderOptions,
    control: &super::Control,
) -> RenderResult {
    let inner = setup.integrators.len();
    // Images: one per nested integrator (the first is also the film's), one per output.
    let n = inner.max(1) + setup.outputs.len();
    let (images, stats) = render_images(world, opts, control, n, |ray, wl, rng, out, _| {
        sample(world, setup, ray, wl, rng, out)
    });
    let mut images = images.into_iter();
    let film = images.next().expect("the film's image");
    let mut aov = Vec::new();
    for (k, (name, _)) in setup.integrators.iter().enumerate() {
        let image = if k == 0 {
            film.clone()
        } else {
            images.next().expect("a nested integrator's image")
        };
        aov.push(ExtraImage {
            names: ["R", "G", "B", "A"].map(|c| format!("{name}.{c}")).to_vec(),
            image,
            channels: Channels::Rgba,
        });
    }
    for ((names, output), image) in setup.outputs.iter().zip(images) {
        aov.push(ExtraImage {
            names: names.clone(),
            image,
            channels: match output {
                AovKind::Albedo => Channels::Rgb,
                o => Channels::Raw(o.len()),
            },
        });
    }
    RenderResult {
        extra: aov,
        ..RenderResult::plain(film, stats)
    }
}

/// One sample of every image: the nested integrators' radiance as XYZ with their alpha
/// (black and alpha 0 for the film without one), then the outputs.
fn sample(
    world: &World,
    setup: &AovSetup,
    ray: Ray,
    wl: &mut Wavelengths,
    rng: &mut SampleStream,
    out: &mut [Splat],
) {
    // Every nested integrator starts from the camera ray's wavelengths (a dispersive
    // interface may terminate some of them along one integrator's path).
    let camera_wl = *wl;
    let hit = world.accel.intersect(&ray);
    let inner = setup.integrators.len();
    if inner == 0 {
        out[0] = ([0.0; 3], 0.0);
    }
    for (k, (_, integrator)) in setup.integrators.iter().enumerate() {
        let mut wl_k = camera_wl;
        let (l, alpha) = world.radiance(integrator, ray, &mut wl_k, rng);
        out[k] = (cie::spectrum_to_xyz(l, &wl_k), alpha);
    }
    let first = inner.max(1);
    for (slot, (_, output)) in out[first..].iter_mut().zip(&setup.outputs) {
        let v = match &hit {
            None => [0.0; 3],
            Some(hit) => value(world, setup, *output, &ray, hit, &camera_wl),
        };
        *slot = (v, 1.0);
    }
}

/// An output's values at `hit`.
fn value(
    world: &World,
    setup: &AovSetup,
    output: AovKind,
    ray: &Ray,
    hit: &SurfaceHit,
    wl: &Wavelengths,
) -> [f32; 3] {
    let v3 = |v: Vec3| v.to_array();
    match output {
        AovKind::Albedo => {
            let bsdf = &world.shape_bsdf[hit.shape as usize];
            let sp = ShadingPoint::at(hit);
            let wi = hit.frame.to_local(-ray.d);
            cie::spectrum_to_xyz(diffuse_reflectance(bsdf, &sp, wi, wl), wl)
        }
        AovKind::Depth => [hit.t, 0.0, 0.0],
        AovKind::Position => v3(hit.p + setup.scene_origin),
        AovKind::Uv => [hit.uv.x, hit.uv.y, 0.0],
        AovKind::GeoNormal => v3(hit.ng),
        AovKind::ShNormal => v3(hit.frame.n),
        AovKind::DpDu => v3(hit.dp_du),
        AovKind::DpDv => v3(hit.dp_dv),
        AovKind::PrimIndex => [hit.face as f32, 0.0, 0.0],
        AovKind::ShapeIndex => [(hit.shape + 1) as f32, 0.0, 0.0],
    }
}

/// Mitsuba 3.9.1's `eval_diffuse_reflectance` (measured through its Python API, BSDF by
/// BSDF): the diffuse texture of `diffuse`, `plastic` and `roughplastic` (on either side),
/// the base colour of the principled BSDFs, what `mask`, `bumpmap` and `normalmap` nest
/// (unweighted, unperturbed), the blend of `blendbsdf`'s two, `twosided`'s side; any other
/// BSDF's value toward the normal times π (0 for smooth ones), `wi` the local direction to
/// the camera.
pub fn diffuse_reflectance(
    bsdf: &Bsdf,
    sp: &ShadingPoint,
    wi: Vec3,
    wl: &Wavelengths,
) -> SampledSpectrum {
    match bsdf {
        Bsdf::Diffuse { reflectance } => reflectance.eval(sp, wl),
        Bsdf::Plastic(p) => p.diffuse.eval(sp, wl),
        Bsdf::RoughPlastic(p) => p.diffuse.eval(sp, wl),
        Bsdf::Principled(p) => p.base_color.eval(sp, wl),
        Bsdf::PrincipledThin(p) => p.base_color.eval(sp, wl),
        Bsdf::Fluorescent(m) => super::bsdf::fluorescent::at(m, wl).reflectance,
        Bsdf::Mask { nested, .. }
        | Bsdf::BumpMap { nested, .. }
        | Bsdf::NormalMap { nested, .. }
        | Bsdf::PatternNormal { nested, .. } => diffuse_reflectance(nested, sp, wi, wl),
        Bsdf::Blend(b) => {
            let w = b.weight.eval_1(sp);
            let w = if w.is_nan() { 0.0 } else { w.clamp(0.0, 1.0) };
            diffuse_reflectance(&b.first, sp, wi, wl) * (1.0 - w)
                + diffuse_reflectance(&b.second, sp, wi, wl) * w
        }
        Bsdf::TwoSided { front, back } => {
            if wi.z > 0.0 {
                diffuse_reflectance(front, sp, wi, wl)
            } else {
                let wi = Vec3::new(wi.x, wi.y, -wi.z);
                diffuse_reflectance(back, sp, wi, wl)
            }
        }
        other => other.at(sp, wl).eval(sp, wi, Vec3::Z, wl) * std::f32::consts::PI,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::texture::Tex;

    const SP: ShadingPoint = ShadingPoint::FLAT;

    /// As Mitsuba 3.9.1's: a diffuse surface's reflectance from either side, a mask's and a
    /// blend's nested values unweighted and mixed, twosided's back from below.
    #[test]
    fn diffuse_reflectance_follows_mitsuba() {
        let wl = Wavelengths::sample_visible(0.3);
        let grey = |v| Bsdf::Diffuse {
            reflectance: Tex::constant(v),
        };
        let up = Vec3::new(0.3, 0.0, 0.95).normalize();
        let down = -up;
        let at = |b: &Bsdf, wi| diffuse_reflectance(b, &SP, wi, &wl).0[0];
        assert!((at(&grey(0.4), up) - 0.4).abs() < 1e-6);
        assert!((at(&grey(0.4), down) - 0.4).abs() < 1e-6);
        let mask = Bsdf::Mask {
            opacity: Tex::constant(0.5),
            nested: Box::new(grey(0.4)),
        };
        assert!((at(&mask, up) - 0.4).abs() < 1e-6);
        let two = Bsdf::TwoSided {
            front: Box::new(grey(0.2)),
            back: Box::new(grey(0.6)),
        };
        assert!((at(&two, up) - 0.2).abs() < 1e-6);
        assert!((at(&two, down) - 0.6).abs() < 1e-6);
        // A smooth BSDF has no value toward the normal.
        assert_eq!(at(&Bsdf::Null, up), 0.0);
    }
}
