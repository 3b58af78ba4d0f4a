//! The sensor: the camera (placed by `recentre`, the camera moved to the origin), the
//! film settings the tile loop and the writer read, and what is said about the sampler.

use super::Cx;
use super::shapes::affine_of;
use crate::diag::Result;
use crate::film::FilmSettings;
use crate::ir;
use crate::render::camera::{Camera, OrthographicCamera, PerspectiveCamera, ThinLensCamera};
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
    let camera = match sensor.kind {
        ir::SensorKind::Perspective { fov_x, .. } => Camera::Perspective(PerspectiveCamera::new(
            cam_to_world,
            fov_x as f32,
            w,
            h,
            near,
            far,
        )),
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

/// spektral draws independent samples only: says so when the scene asks for another sampler.
pub(super) fn note_sampler(sensor: &ir::Sensor, cx: &mut Cx) {
    if !matches!(sensor.sampler.kind, ir::SamplerKind::Independent) {
        cx.note(format!(
            "{}: the {} sampler is rendered with independent samples (the same mean, somewhat more noise)",
            sensor.span,
            match sensor.sampler.kind {
                ir::SamplerKind::Stratified { .. } => "stratified",
                _ => "multijitter",
            }
        ));
    }
}
