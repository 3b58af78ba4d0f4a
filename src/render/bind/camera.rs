//! The sensor: the camera (placed by `recentre`, the camera moved to the origin), the
//! film settings the tile loop and the writer read, and the sampler's pattern.

use super::shapes::affine_of;
use crate::diag::Result;
use crate::film::FilmSettings;
use crate::ir;
use crate::render::camera::{Camera, OrthographicCamera, PerspectiveCamera, ThinLensCamera};
use crate::sample::Pattern;
use glam::{DMat4, Vec2};

pub(super) fn bind_camera(sensor: &ir::Sensor, recentre: DMat4) -> Result<Camera> {
    let cam_to_world = affine_of(&(recentre * sensor.to_world), &sensor.span)?;
    let (w, h) = (sensor.film.width, sensor.film.height);
    let (near, far) = (sensor.near_clip as f32, sensor.far_clip as f32);
    let window = sensor.film.window();
    // Mitsuba's principal point offset is a fraction of the full film.
    let principal = match sensor.kind {
        ir::SensorKind::Perspective {
            principal_point_offset: [x, y],
            ..
        } => Vec2::new(x as f32 * w as f32, y as f32 * h as f32),
        _ => Vec2::ZERO,
    };
    let offset = Vec2::new(window.x as f32, window.y as f32) + principal;
    let camera =
        match sensor.kind {
            ir::SensorKind::Perspective { fov_x, .. } => Camera::Perspective(
                PerspectiveCamera::new(cam_to_world, fov_x as f32, w, h, near, far),
            ),
            ir::SensorKind::Orthographic => {
                Camera::Orthographic(OrthographicCamera::new(cam_to_world, w, h, near, far))
            }
            ir::SensorKind::ThinLens {
                fov_x,
                aperture_radius,
                focus_distance,
            } => Camera::ThinLens(ThinLensCamera::new(
                cam_to_world,
                fov_x as f32,
                w,
                h,
                near,
                far,
                aperture_radius as f32,
                focus_distance as f32,
            )),
        };
    Ok(camera.with_film_offset(offset))
}

/// The film as the tile loop sees it: the crop window only.
pub(super) fn film_settings(f: &ir::Film) -> FilmSettings {
    FilmSettings {
        width: f.window().width,
        height: f.window().height,
        sample_border: f.sample_border,
        pixel_format: f.pixel_format,
        component_format: f.component_format,
        filter: f.filter,
    }
}

/// The sampler's pattern (the sample count is the scene's, already rounded as Mitsuba does).
pub(super) fn bind_sampler(sampler: &ir::Sampler) -> Pattern {
    match sampler.kind {
        ir::SamplerKind::Independent => Pattern::Independent,
        ir::SamplerKind::Stratified { jitter } => Pattern::Stratified { jitter },
        ir::SamplerKind::MultiJitter { jitter } => Pattern::MultiJitter { jitter },
        ir::SamplerKind::Orthogonal { jitter } => Pattern::Orthogonal { jitter },
        ir::SamplerKind::LowDiscrepancy => Pattern::LowDiscrepancy,
        ir::SamplerKind::Sobol => Pattern::Sobol,
    }
}
