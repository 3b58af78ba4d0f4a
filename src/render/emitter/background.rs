//! A background at infinity (POV-Ray's `sky_sphere`): radiance that camera rays and rays
//! leaving a specular (delta) bounce see when they escape, and that lights nothing — no
//! emitter sampling, no diffuse or glossy bounce meets it (POV-Ray without radiosity). It
//! is kept apart from the emitters, so light selection never picks it.

use crate::render::texture::{Tex, TexCoord};
use crate::spectral::{SampledSpectrum, Wavelengths};
use glam::{Vec2, Vec3};

#[derive(Clone, Debug)]
pub struct Background {
    /// A uniform radiance, or a pattern texture read at the direction whose entries are
    /// radiances (RGB emission, D65-relative, as every RGB emitter).
    pub radiance: Tex,
    pub textured: bool,
    /// The camera's world position: textures are bound at camera-centred points, and the
    /// pattern is read at the direction itself (a point on the unit sphere about the origin).
    pub camera: Vec3,
}

impl Background {
    /// The radiance arriving along `-d` from infinity (`d` unit, world space).
    pub fn eval(&self, d: Vec3, wl: &Wavelengths) -> SampledSpectrum {
        if !self.textured {
            return self.radiance.eval(Vec2::ZERO, wl);
        }
        let tc = TexCoord {
            p: d - self.camera,
            ..Default::default()
        };
        self.radiance.eval(tc, wl)
    }
}
