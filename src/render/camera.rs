//! Cameras: perspective (pinhole), orthographic and thin lens, as Mitsuba's sensors of those
//! names, the measuring sensors of [`super::meter`], and `batch` (several cameras side by
//! side on one film). Camera space follows Mitsuba: +z forward, +y up, +x toward the image's left; film
//! position (0,0) is the top-left corner of the rendered window, which `film_offset` (a
//! crop window's corner, plus a perspective camera's principal point offset) places on the
//! full film the field of view spans.

use super::meter::{Distant, IrradianceMeter, RadianceMeter};
use super::pov_camera::PovCamera;
use crate::geometry::Ray;
use crate::sample::square_to_uniform_disk_concentric;
use glam::{Affine3A, Vec2, Vec3, Vec3A};

/// The scene's camera.
#[derive(Clone, Debug)]
pub enum Camera {
    Perspective(PerspectiveCamera),
    Orthographic(OrthographicCamera),
    ThinLens(ThinLensCamera),
    RadianceMeter(RadianceMeter),
    IrradianceMeter(IrradianceMeter),
    Distant(Distant),
    Batch(BatchCamera),
    /// POV-Ray's fisheye, panoramic, cylindrical, ... cameras (`pov_camera.rs`).
    Pov(PovCamera),
}

impl Camera {
    /// Whether `sample_ray` reads its aperture sample (the thin lens, the irradiance meter
    /// and the distant sensor, as in Mitsuba; the others draw no extra random numbers, so
    /// their sample streams stay as they were).
    pub fn needs_aperture_sample(&self) -> bool {
        match self {
            Camera::ThinLens(_) | Camera::IrradianceMeter(_) | Camera::Distant(_) => true,
            Camera::Batch(b) => b.cameras.iter().any(Camera::needs_aperture_sample),
            _ => false,
        }
    }

    /// The camera's up direction (+y of camera space) in world space, not normalised: the
    /// reference for the Stokes vectors it records.
    pub fn up(&self) -> Vec3 {
        let to_world = match self {
            Camera::Perspective(c) => &c.to_world,
            Camera::Orthographic(c) => &c.to_world,
            Camera::ThinLens(c) => &c.pinhole.to_world,
            Camera::RadianceMeter(m) => return m.up(),
            Camera::Distant(d) => return d.up(),
            Camera::IrradianceMeter(_) => return Vec3::Y,
            Camera::Batch(b) => return b.cameras[0].up(),
            Camera::Pov(c) => c.to_world(),
        };
        Vec3::from(to_world.transform_vector3a(Vec3A::Y))
    }

    /// Moves the rendered window on the film by `offset` (pixels of the full film): window
    /// position p becomes film position p + `offset` (offsets add up: a crop window's corner
    /// and a principal point offset). The meters and `batch` take film positions
    /// relative to the window, as Mitsuba's do, and ignore it.
    pub fn with_film_offset(mut self, offset: Vec2) -> Self {
        match &mut self {
            Camera::Perspective(c) => c.film_offset += offset,
            Camera::Orthographic(c) => c.film_offset += offset,
            Camera::ThinLens(c) => c.pinhole.film_offset += offset,
            Camera::Pov(c) => c.film_offset += offset,
            Camera::RadianceMeter(_)
            | Camera::IrradianceMeter(_)
            | Camera::Distant(_)
            | Camera::Batch(_) => {}
        }
        self
    }

    /// The ray through continuous window position `film` (pixels); `aperture` ∈ [0,1)² picks
    /// the point on a thin lens.
    #[inline]
    pub fn generate_ray(&self, film: Vec2, aperture: Vec2) -> Ray {
        self.sample_ray(film, aperture).0
    }

    /// The ray for window position `film` (pixels) and `aperture` ∈ [0,1)², and the weight
    /// its radiance is multiplied by on the film (π for the irradiance meter, else 1).
    #[inline]
    pub fn sample_ray(&self, film: Vec2, aperture: Vec2) -> (Ray, f32) {
        match self {
            Camera::Perspective(c) => (c.generate_ray(film), 1.0),
            Camera::Orthographic(c) => (c.generate_ray(film), 1.0),
            Camera::ThinLens(c) => (c.generate_ray(film, aperture), 1.0),
            Camera::RadianceMeter(m) => m.sample_ray(),
            Camera::IrradianceMeter(m) => m.sample_ray(film, aperture),
            Camera::Distant(d) => d.sample_ray(aperture),
            Camera::Batch(b) => b.sample_ray(film, aperture),
            Camera::Pov(c) => c.sample_ray(film),
        }
    }
}

/// Mitsuba's `batch`: the window split into equal columns, column k seen by camera k as if
/// it were that camera's whole film (each camera is built for a film one column wide and
/// the window's height).
#[derive(Clone, Debug)]
pub struct BatchCamera {
    cameras: Vec<Camera>,
    window: Vec2,
    column: Vec2,
}

impl BatchCamera {
    /// `cameras` (at least one), each made for a `column_width` × `height` film; the
    /// rendered window is `window` pixels.
    pub fn new(cameras: Vec<Camera>, column_width: u32, height: u32, window: (u32, u32)) -> Self {
        assert!(!cameras.is_empty(), "a batch sensor holds a camera");
        BatchCamera {
            cameras,
            window: Vec2::new(window.0 as f32, window.1 as f32),
            column: Vec2::new(column_width as f32, height as f32),
        }
    }

    fn sample_ray(&self, film: Vec2, aperture: Vec2) -> (Ray, f32) {
        let n = self.cameras.len();
        // As Mitsuba: the fraction across the window picks the camera, and what is left
        // of it is the position across that camera's film.
        let u = film / self.window;
        let x = u.x * n as f32;
        let k = (x.max(0.0) as usize).min(n - 1);
        let sub = Vec2::new(x - k as f32, u.y) * self.column;
        self.cameras[k].sample_ray(sub, aperture)
    }
}

/// Mitsuba's `orthographic`: the film spans camera-space x ∈ [-1, 1], y ∈ [-h/w, h/w]
/// (+x to the left, +y up), rays start on the near plane z = near_clip and go along +z for
/// `far_clip − near_clip` world units; `to_world` (which may scale) places it all.
#[derive(Clone, Debug)]
pub struct OrthographicCamera {
    to_world: Affine3A,
    dir: Vec3,
    half_y: f32,
    width: f32,
    height: f32,
    near_clip: f32,
    length: f32,
    film_offset: Vec2,
}

impl OrthographicCamera {
    pub fn new(to_world: Affine3A, width: u32, height: u32, near_clip: f32, far_clip: f32) -> Self {
        let dir = Vec3::from(to_world.transform_vector3a(Vec3A::Z)).normalize();
        OrthographicCamera {
            to_world,
            dir,
            half_y: height as f32 / width as f32,
            width: width as f32,
            height: height as f32,
            near_clip,
            length: far_clip - near_clip,
            film_offset: Vec2::ZERO,
        }
    }

    pub fn generate_ray(&self, film: Vec2) -> Ray {
        let film = film + self.film_offset;
        let sx = film.x / self.width;
        let sy = film.y / self.height;
        let local = Vec3::new(
            1.0 - 2.0 * sx,
            (1.0 - 2.0 * sy) * self.half_y,
            self.near_clip,
        );
        let o = Vec3::from(self.to_world.transform_point3a(Vec3A::from(local)));
        Ray::new(o, self.dir, self.length)
    }
}

/// Mitsuba's `thinlens`: a perspective camera whose rays leave a disk of radius
/// `aperture_radius` at the origin and meet again on the plane z = focus_distance.
#[derive(Clone, Debug)]
pub struct ThinLensCamera {
    /// The same camera through a pinhole: its film mapping and clipping.
    pinhole: PerspectiveCamera,
    aperture_radius: f32,
    focus_distance: f32,
}

impl ThinLensCamera {
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        to_world: Affine3A,
        fov_x_deg: f32,
        width: u32,
        height: u32,
        near_clip: f32,
        far_clip: f32,
        aperture_radius: f32,
        focus_distance: f32,
    ) -> Self {
        ThinLensCamera {
            pinhole: PerspectiveCamera::new(
                to_world, fov_x_deg, width, height, near_clip, far_clip,
            ),
            aperture_radius,
            focus_distance,
        }
    }

    pub fn generate_ray(&self, film: Vec2, aperture: Vec2) -> Ray {
        // The point on the plane in focus this film position sees through the lens centre.
        let focus = self.pinhole.on_unit_plane(film) * self.focus_distance;
        let a = square_to_uniform_disk_concentric(aperture) * self.aperture_radius;
        let lens = Vec3::new(a.x, a.y, 0.0);
        self.pinhole.clipped_ray(lens, (focus - lens).normalize())
    }
}

#[derive(Clone, Debug)]
pub struct PerspectiveCamera {
    to_world: Affine3A,
    tan_half_x: f32,
    tan_half_y: f32,
    width: f32,
    height: f32,
    near_clip: f32,
    far_clip: f32,
    film_offset: Vec2,
}

impl PerspectiveCamera {
    pub fn new(
        to_world: Affine3A,
        fov_x_deg: f32,
        width: u32,
        height: u32,
        near_clip: f32,
        far_clip: f32,
    ) -> Self {
        let tan_half_x = (0.5 * fov_x_deg.to_radians()).tan();
        let tan_half_y = tan_half_x * height as f32 / width as f32;
        PerspectiveCamera {
            to_world,
            tan_half_x,
            tan_half_y,
            width: width as f32,
            height: height as f32,
            near_clip,
            far_clip,
            film_offset: Vec2::ZERO,
        }
    }

    /// The ray through continuous window position `film` (in pixels).
    pub fn generate_ray(&self, film: Vec2) -> Ray {
        self.clipped_ray(Vec3::ZERO, self.on_unit_plane(film).normalize())
    }

    /// The camera-space point on the plane z = 1 that film position `film` sees through
    /// the pinhole (+x is the image's left, as in Mitsuba).
    fn on_unit_plane(&self, film: Vec2) -> Vec3 {
        let film = film + self.film_offset;
        let sx = film.x / self.width;
        let sy = film.y / self.height;
        Vec3::new(
            (1.0 - 2.0 * sx) * self.tan_half_x,
            (1.0 - 2.0 * sy) * self.tan_half_y,
            1.0,
        )
    }

    /// The world ray from camera-space `origin` along the unit camera-space direction
    /// `local`, clipped to near_clip ≤ z ≤ far_clip (Mitsuba clips along the axis, not the ray).
    fn clipped_ray(&self, origin: Vec3, local: Vec3) -> Ray {
        let o = Vec3::from(self.to_world.transform_point3a(Vec3A::from(origin)));
        let d = Vec3::from(self.to_world.transform_vector3a(Vec3A::from(local))).normalize();
        let near_t = self.near_clip / local.z;
        let far_t = self.far_clip / local.z;
        Ray::new(o + d * near_t, d, far_t - near_t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Rays as Mitsuba 3.9.1's `orthographic` gives them for a 40×20 film and
    /// to_world = scale(2, 3, 1) (sample_ray at film positions (0,0) and (0.25, 0.75)).
    #[test]
    fn orthographic_matches_mitsuba() {
        let tw = Affine3A::from_scale(Vec3::new(2.0, 3.0, 1.0));
        let cam = OrthographicCamera::new(tw, 40, 20, 0.01, 1e4);
        let r = cam.generate_ray(Vec2::ZERO);
        assert!(
            (r.o - Vec3::new(2.0, 1.5, 0.01)).length() < 1e-5,
            "{:?}",
            r.o
        );
        assert!((r.d - Vec3::Z).length() < 1e-6 && (r.tmax - 9999.99).abs() < 1e-2);
        let r = cam.generate_ray(Vec2::new(10.0, 15.0));
        assert!(
            (r.o - Vec3::new(1.0, -0.75, 0.01)).length() < 1e-5,
            "{:?}",
            r.o
        );
    }

    /// Mitsuba 3.9.1's `thinlens` (fov 60, aperture 0.1, focus at far_clip): the lens
    /// edge sample (1, 0.5) starts at x = 0.1 on the near plane; the corner ray's direction.
    #[test]
    fn thin_lens_matches_mitsuba() {
        let cam = ThinLensCamera::new(Affine3A::IDENTITY, 60.0, 40, 20, 0.01, 1e4, 0.1, 1e4);
        let r = cam.generate_ray(Vec2::new(20.0, 10.0), Vec2::new(1.0, 0.5));
        assert!(
            (r.o - Vec3::new(0.1, 0.0, 0.01)).length() < 1e-5,
            "{:?}",
            r.o
        );
        let r = cam.generate_ray(Vec2::ZERO, Vec2::splat(0.5));
        assert!(
            (r.d - Vec3::new(0.485071, 0.242536, 0.840168)).length() < 1e-5,
            "{:?}",
            r.d
        );
        assert!((r.tmax - 11902.368).abs() < 0.1, "{}", r.tmax);
    }

    #[test]
    fn centre_ray_looks_forward_and_left_is_plus_x() {
        let cam = PerspectiveCamera::new(Affine3A::IDENTITY, 90.0, 100, 50, 0.01, 1e4);
        let r = cam.generate_ray(Vec2::new(50.0, 25.0));
        assert!((r.d - Vec3::Z).length() < 1e-6);
        let left = cam.generate_ray(Vec2::new(0.0, 25.0));
        assert!((left.d.x / left.d.z - 1.0).abs() < 1e-5, "{:?}", left.d);
        let top = cam.generate_ray(Vec2::new(50.0, 0.0));
        assert!((top.d.y / top.d.z - 0.5).abs() < 1e-5);
    }
}
