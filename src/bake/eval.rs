//! A texture's linear RGB at a world point, for baking: the same pattern functions and
//! colour-map search the renderer's `PatternTex` reads per hit (`pattern::Pattern::value`,
//! `pattern::search`), and for an `image_map` the same projection (`ImageProjection::uv`),
//! blending the entries' RGB where the renderer blends their spectra.

use crate::ir::{SpectrumDesc, Texture};
use crate::raster::{TexFilter, TexWrap};
use glam::{DMat3, DVec3};
use std::path::{Path, PathBuf};

/// The images `image_map`s read, decoded once (linear RGB, rows from the top).
#[derive(Default)]
pub struct Images {
    loaded: Vec<(PathBuf, Image)>,
}

struct Image {
    width: usize,
    height: usize,
    texels: Vec<[f32; 3]>,
}

impl Images {
    /// Decodes every image `t` reads (nested patterns included); the error names the file.
    pub fn load_for(&mut self, t: &Texture) -> Result<(), String> {
        match t {
            Texture::ImageMap { image, .. } => {
                if let Texture::Bitmap { path, .. } = &**image {
                    self.load(path)?;
                }
            }
            Texture::Pattern { map, .. } => {
                for (_, d) in map {
                    if let SpectrumDesc::Texture(t) = d {
                        self.load_for(t)?;
                    }
                }
            }
            _ => {}
        }
        Ok(())
    }

    fn load(&mut self, path: &Path) -> Result<(), String> {
        if self.loaded.iter().any(|(p, _)| p == path) {
            return Ok(());
        }
        let (width, height, texels) = crate::image::read_linear_rgb(path)?;
        if width == 0 || height == 0 {
            return Err(format!("image '{}' has no pixels", path.display()));
        }
        self.loaded.push((
            path.to_path_buf(),
            Image {
                width,
                height,
                texels,
            },
        ));
        Ok(())
    }

    fn get(&self, path: &Path) -> Option<&Image> {
        self.loaded.iter().find(|(p, _)| p == path).map(|(_, i)| i)
    }
}

/// Whether `t` has an RGB value at every world point (a pattern or image_map whose entries
/// are colours, or patterns and image_maps of their own).
pub fn bakeable(t: &Texture) -> bool {
    match t {
        Texture::Pattern { map, .. } => !map.is_empty() && map.iter().all(|(_, d)| desc_ok(d)),
        Texture::ImageMap { image, .. } => matches!(**image, Texture::Bitmap { .. }),
        _ => false,
    }
}

fn desc_ok(d: &SpectrumDesc) -> bool {
    match d {
        SpectrumDesc::Rgb(_) | SpectrumDesc::Uniform(_) => true,
        SpectrumDesc::Texture(t) => bakeable(t),
        _ => false,
    }
}

/// The linear RGB of `t` (for which [`bakeable`] holds) at the world point `p`.
pub fn rgb_at(t: &Texture, p: DVec3, images: &Images) -> [f64; 3] {
    match t {
        Texture::Pattern {
            pattern,
            to_pattern,
            map,
            ..
        } => {
            let v = pattern.value(to_pattern.transform_point3(p));
            // The map's values without an allocation per texel sample (maps are short).
            let mut buf = [0.0; 32];
            let (i, j, w) = if map.len() <= buf.len() {
                for (b, (value, _)) in buf.iter_mut().zip(map) {
                    *b = *value;
                }
                crate::pattern::search(&buf[..map.len()], v)
            } else {
                let values: Vec<f64> = map.iter().map(|(v, _)| *v).collect();
                crate::pattern::search(&values, v)
            };
            let a = desc_rgb(&map[i].1, p, images);
            if i == j || w == 0.0 {
                return a;
            }
            let b = desc_rgb(&map[j].1, p, images);
            [0, 1, 2].map(|k| a[k] * (1.0 - w) + b[k] * w)
        }
        Texture::ImageMap {
            image,
            projection,
            to_pattern,
            scale,
            ..
        } => {
            let Texture::Bitmap {
                path,
                filter,
                wrap,
                to_uv,
                ..
            } = &**image
            else {
                return [0.0; 3];
            };
            let Some(img) = images.get(path) else {
                return [0.0; 3];
            };
            let [u, v] = projection.uv(to_pattern.transform_point3(p));
            let c = lookup(img, *filter, *wrap, to_uv, u, v);
            c.map(|x| x * scale)
        }
        _ => [0.0; 3],
    }
}

fn desc_rgb(d: &SpectrumDesc, p: DVec3, images: &Images) -> [f64; 3] {
    match d {
        SpectrumDesc::Rgb(c) => *c,
        SpectrumDesc::Uniform(v) => [*v; 3],
        SpectrumDesc::Texture(t) => rgb_at(t, p, images),
        _ => [0.0; 3],
    }
}

/// Mitsuba's bitmap lookup: uv (0, 0) at the top-left corner, bilinear between the texel
/// centres around uv·size − ½, wrapped per axis.
fn lookup(
    img: &Image,
    filter: TexFilter,
    wrap: TexWrap,
    to_uv: &DMat3,
    u: f64,
    v: f64,
) -> [f64; 3] {
    let q = *to_uv * DVec3::new(u, v, 1.0);
    let (w, h) = (img.width, img.height);
    let texel = |i: i64, j: i64| {
        let x = crate::render::texture::wrap_index(i, w, wrap);
        let y = crate::render::texture::wrap_index(j, h, wrap);
        img.texels[y * w + x].map(f64::from)
    };
    match filter {
        TexFilter::Nearest => texel(
            (q.x * w as f64).floor() as i64,
            (q.y * h as f64).floor() as i64,
        ),
        TexFilter::Bilinear => {
            let (x, y) = (q.x * w as f64 - 0.5, q.y * h as f64 - 0.5);
            let (x0, y0) = (x.floor(), y.floor());
            let (fx, fy) = (x - x0, y - y0);
            let (i, j) = (x0 as i64, y0 as i64);
            let (a, b, c, d) = (
                texel(i, j),
                texel(i + 1, j),
                texel(i, j + 1),
                texel(i + 1, j + 1),
            );
            [0, 1, 2].map(|k| {
                (a[k] * (1.0 - fx) + b[k] * fx) * (1.0 - fy) + (c[k] * (1.0 - fx) + d[k] * fx) * fy
            })
        }
    }
}
