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

/// Reconstruction filters, radii in pixels (Mitsuba's defaults in the comments).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Filter {
    /// radius 0.5
    Box { radius: f64 },
    /// radius 1
    Tent { radius: f64 },
    /// stddev 0.5, radius 4·stddev
    Gaussian { stddev: f64, radius: f64 },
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
