//! The sensor: the camera (placed by `recentre`, the camera moved to the origin; a meter
//! or distant sensor samples its shape's primitives, bound on their own), the
//! film settings the tile loop and the writer read, and the sampler's pattern.

use super::shapes::{affine_of, shape_primitives};
use crate::diag::{Diagnostic, Result};
use crate::film::FilmSettings;
use crate::geometry::Accel;
use crate::ir;
use crate::render::camera::{
    BatchCamera, Camera, OrthographicCamera, PerspectiveCamera, ThinLensCamera,
};
use crate::render::meter::{Distant, DistantAim, IrradianceMeter, RadianceMeter, Surface};
use crate::render::pov_camera::{PovCamera, Projection};
use crate::sample::Pattern;
use glam::{DMat4, Vec2, Vec3};

pub(super) fn bind_camera(sensor: &ir::Sensor, recentre: DMat4, accel: &Accel) -> Result<Camera> {
    let window = sensor.film.window();
    let offset = Vec2::new(window.x as f32, window.y as f32);
    let camera = bind_camera_for(
        sensor,
        recentre,
        accel,
        (sensor.film.width, sensor.film.height),
        (window.width, window.height),
    )?;
    Ok(camera.with_film_offset(offset))
}

/// The camera of `sensor` for a `film` (w, h) of which `window` is rendered (a batch's
/// sensors each get one column of the batch's film).
fn bind_camera_for(
    sensor: &ir::Sensor,
    recentre: DMat4,
    accel: &Accel,
    (w, h): (u32, u32),
    window: (u32, u32),
) -> Result<Camera> {
    let cam_to_world = affine_of(&(recentre * sensor.to_world), &sensor.span)?;
    let (near, far) = (sensor.near_clip as f32, sensor.far_clip as f32);
    let camera = match &sensor.kind {
        &ir::SensorKind::Perspective {
            fov_x,
            principal_point_offset: [x, y],
        } => {
            // Mitsuba's principal point offset is a fraction of the full film.
            let principal = Vec2::new(x as f32 * w as f32, y as f32 * h as f32);
            Camera::Perspective(PerspectiveCamera::new(
                cam_to_world,
                fov_x as f32,
                w,
                h,
                near,
                far,
            ))
            .with_film_offset(principal)
        }
        ir::SensorKind::Orthographic => {
            Camera::Orthographic(OrthographicCamera::new(cam_to_world, w, h, near, far))
        }
        &ir::SensorKind::ThinLens {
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
        ir::SensorKind::RadianceMeter => Camera::RadianceMeter(RadianceMeter::new(cam_to_world)),
        ir::SensorKind::IrradianceMeter { shape } => Camera::IrradianceMeter(IrradianceMeter::new(
            surface(shape, recentre, "irradiancemeter")?,
            window.0,
            window.1,
        )),
        ir::SensorKind::Distant { target } => {
            let aim = match target {
                ir::DistantTarget::BoundingSphere => DistantAim::BoundingSphere,
                ir::DistantTarget::Point(p) => {
                    DistantAim::Point(recentre.transform_point3(*p).as_vec3())
                }
                ir::DistantTarget::Shape(shape) => {
                    DistantAim::Surface(surface(shape, recentre, "distant")?)
                }
            };
            Camera::Distant(Distant::new(cam_to_world, scene_bounds(accel), aim))
        }
        &ir::SensorKind::PovProjection {
            projection,
            angle,
            lengths,
        } => Camera::Pov(PovCamera::new(
            cam_to_world,
            match projection {
                ir::PovProjection::Fisheye => Projection::Fisheye,
                ir::PovProjection::UltraWideAngle => Projection::UltraWideAngle,
                ir::PovProjection::Omnimax => Projection::Omnimax,
                ir::PovProjection::Panoramic => Projection::Panoramic,
                ir::PovProjection::Cylinder(k) => Projection::Cylinder(k),
                ir::PovProjection::Spherical => Projection::Spherical,
            },
            angle.map(|a| a as f32),
            lengths.map(|l| l as f32),
            (w, h),
            far,
        )),
        ir::SensorKind::Batch { sensors } => {
            let column = w / sensors.len() as u32;
            let cameras = sensors
                .iter()
                .map(|s| bind_camera_for(s, recentre, accel, (column, h), (column, h)))
                .collect::<Result<Vec<_>>>()?;
            Camera::Batch(BatchCamera::new(cameras, column, h, window))
        }
    };
    Ok(camera)
}

/// The surface a sensor samples points on: `shape`'s primitives.
fn surface(shape: &ir::Shape, recentre: DMat4, sensor: &str) -> Result<Surface> {
    let (prims, meshes) = shape_primitives(shape, recentre)?;
    Surface::new(prims, meshes).ok_or_else(|| {
        Diagnostic::at(
            &shape.span,
            format!("the shape of sensor \"{sensor}\" has no area to sample points on"),
        )
    })
}

/// The bounding box of everything the world holds (lo > hi when it is empty).
fn scene_bounds(accel: &Accel) -> (Vec3, Vec3) {
    accel.primitives().iter().fold(
        (Vec3::splat(f32::INFINITY), Vec3::splat(f32::NEG_INFINITY)),
        |(lo, hi), p| {
            let (a, b) = p.bounds(accel.meshes());
            (lo.min(a), hi.max(b))
        },
    )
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
