//! Participating media as the scene describes them: Mitsuba's `homogeneous` and
//! `heterogeneous` media, the volumes that give their coefficients (`constvolume`,
//! `gridvolume`) and their phase functions. Descriptions only (a grid is a file path);
//! `render::bind` reads the grids and turns the spectra into runtime curves.

use super::SpectrumDesc;
use crate::diag::Span;
use glam::DMat4;
use std::path::PathBuf;

/// A participating medium, as `<medium type="...">` describes it.
#[derive(Clone, Debug, PartialEq)]
pub struct Medium {
    pub kind: MediumKind,
    /// Extinction σt, in inverse scene units, before `scale`.
    pub sigma_t: Volume,
    /// Single-scattering albedo σs/σt.
    pub albedo: Volume,
    /// Multiplies σt (Mitsuba's `scale`).
    pub scale: f64,
    /// Cast shadow rays from scattering events inside the medium (Mitsuba's default).
    pub sample_emitters: bool,
    /// Mitsuba's `has_spectral_extinction` (true by default): when false, σt is taken as
    /// the same at every wavelength (the hero's), which Mitsuba's integrators exploit.
    pub spectral_extinction: bool,
    pub phase: Phase,
    /// Light the medium adds per unit length (POV-Ray's media `emission`; Mitsuba 3.9.1
    /// has no emitting media), RGB relative to D65 as an emitter's: a constant, or a
    /// `Density` volume.
    pub emission: Option<Volume>,
    /// The `id` it was defined with, for writers and `info`.
    pub id: Option<String>,
    pub span: Span,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MediumKind {
    /// σt constant in space (Mitsuba samples distances in closed form); the albedo may vary.
    Homogeneous,
    /// σt and albedo from volumes, tracked against a majorant (the largest σt).
    Heterogeneous,
}

impl MediumKind {
    pub fn plugin_name(self) -> &'static str {
        match self {
            MediumKind::Homogeneous => "homogeneous",
            MediumKind::Heterogeneous => "heterogeneous",
        }
    }
}

/// A quantity over space: one spectrum everywhere (a float, RGB or `<spectrum>`, or a
/// `constvolume`), or a grid read from a `.vol` file.
#[derive(Clone, Debug, PartialEq)]
pub enum Volume {
    /// A bare value (a float, `<rgb>` or `<spectrum>` property): Mitsuba wraps it in a
    /// `constvolume` that fills all space.
    Value(SpectrumDesc),
    /// Mitsuba's `constvolume`: `value` inside the unit cube placed by `to_world` (its
    /// bounds bound a heterogeneous medium, as in Mitsuba).
    Const {
        value: SpectrumDesc,
        to_world: DMat4,
        span: Span,
    },
    /// Mitsuba's `gridvolume`.
    Grid(Box<GridVolume>),
    /// POV-Ray's `density` blocks: a value times densities evaluated at the point, filling
    /// all space (the shape that holds the medium bounds it).
    Density(Box<super::density::DensityVolume>),
}

impl Volume {
    /// Mitsuba's plugin name for the volume (a bare value is a `constvolume`), for `info`.
    pub fn plugin_name(&self) -> &'static str {
        match self {
            Volume::Value(_) | Volume::Const { .. } => "constvolume",
            Volume::Grid(_) => "gridvolume",
            // No Mitsuba plugin: `convert` bakes it into a gridvolume.
            Volume::Density(_) => "POV-Ray density",
        }
    }
}

/// Mitsuba's `gridvolume`: samples on a grid filling the unit cube [0, 1]³ (or the file's
/// bounding box with `use_grid_bbox`), placed by `to_world`.
#[derive(Clone, Debug, PartialEq)]
pub struct GridVolume {
    pub path: PathBuf,
    pub to_world: DMat4,
    /// Trilinear interpolation (Mitsuba's default) or nearest neighbour.
    pub trilinear: bool,
    pub wrap: GridWrap,
    /// Place the grid by the bounding box stored in the file (Mitsuba's default: false).
    pub use_grid_bbox: bool,
    /// Three channels used as they are instead of upsampled from RGB.
    pub raw: bool,
    /// Mitsuba's `max_value`: a majorant given by hand instead of the grid's maximum.
    pub max_value: Option<f64>,
    pub span: Span,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GridWrap {
    Clamp,
    Repeat,
    Mirror,
}

impl GridWrap {
    pub fn name(self) -> &'static str {
        match self {
            GridWrap::Clamp => "clamp",
            GridWrap::Repeat => "repeat",
            GridWrap::Mirror => "mirror",
        }
    }
}

/// A phase function: the angular distribution of light scattered in a medium.
#[derive(Clone, Debug, PartialEq)]
pub enum Phase {
    Isotropic,
    /// Henyey–Greenstein with mean cosine `g` in (−1, 1) (g > 0 scatters forward).
    HenyeyGreenstein {
        g: f64,
    },
    /// Rayleigh scattering: 3/(16π)·(1 + cos²θ).
    Rayleigh,
    /// (1 − weight)·first + weight·second.
    Blend {
        weight: f64,
        first: Box<Phase>,
        second: Box<Phase>,
    },
    /// Mitsuba's `tabphase`: values over cos θ ∈ [−1, 1], evenly spaced, linear in between
    /// (normalised when bound). θ is the scattering angle (0 is straight on).
    Tabulated {
        values: Vec<f64>,
    },
}

impl Phase {
    pub fn plugin_name(&self) -> &'static str {
        match self {
            Phase::Isotropic => "isotropic",
            Phase::HenyeyGreenstein { .. } => "hg",
            Phase::Rayleigh => "rayleigh",
            Phase::Blend { .. } => "blendphase",
            Phase::Tabulated { .. } => "tabphase",
        }
    }
}

/// The media on the two sides of a shape's surface: `interior` where the normal points
/// away from, `exterior` where it points to. A shape with neither is no medium
/// transition (a ray crossing it stays in the medium it was in).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ShapeMedia {
    pub interior: Option<Box<Medium>>,
    pub exterior: Option<Box<Medium>>,
}

impl ShapeMedia {
    pub fn is_transition(&self) -> bool {
        self.interior.is_some() || self.exterior.is_some()
    }
}

impl super::Scene {
    /// Every medium the scene refers to (the sensor's, then each shape's interior and
    /// exterior), in that order, repeated where shapes share one.
    pub fn media(&self) -> Vec<&Medium> {
        let mut all: Vec<&Medium> = self.sensor.medium.iter().map(|m| &**m).collect();
        for s in &self.shapes {
            all.extend(s.media.interior.iter().map(|m| &**m));
            all.extend(s.media.exterior.iter().map(|m| &**m));
        }
        all
    }
}
