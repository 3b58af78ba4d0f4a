//! Plain enums that say how an image is sampled and stored: the film's pixel and component
//! formats and reconstruction filter, a bitmap texture's filter and wrap mode. The scene
//! description holds them (`ir` re-exports them), the writers print them and the runtime
//! (`film`, `render::texture`) uses them as they are, so they live below all three and
//! import nothing.

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PixelFormat {
    Rgb,
    Rgba,
    Xyz,
    Xyza,
    Luminance,
    LuminanceAlpha,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ComponentFormat {
    Float16,
    Float32,
}

/// The widest reconstruction filter the film splats (pixels): a sample then touches at
/// most 64 columns. Readers reject wider ones with a located error.
pub const MAX_FILTER_RADIUS: f64 = 31.5;

/// Reconstruction filters, radii in pixels (Mitsuba's defaults in the comments).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Filter {
    /// radius 0.5
    Box { radius: f64 },
    /// radius 1
    Tent { radius: f64 },
    /// stddev 0.5, radius 4·stddev
    Gaussian { stddev: f64, radius: f64 },
    /// Mitchell–Netravali cubic with parameters B and C (Mitsuba: ⅓, ⅓), radius 2.
    /// Mitsuba's `catmullrom` is B = 0, C = ½.
    Mitchell { b: f64, c: f64 },
    /// Windowed sinc, sinc(x)·sinc(x/lobes), radius = lobes (Mitsuba: 3).
    Lanczos { lobes: u32 },
}

impl Filter {
    /// The filter's support radius in pixels.
    pub fn radius(&self) -> f64 {
        match *self {
            Filter::Box { radius } | Filter::Tent { radius } | Filter::Gaussian { radius, .. } => {
                radius
            }
            Filter::Mitchell { .. } => 2.0,
            Filter::Lanczos { lobes } => lobes as f64,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TexFilter {
    Bilinear,
    Nearest,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TexWrap {
    Repeat,
    Mirror,
    Clamp,
}
