//! A medium coefficient that varies by POV-Ray's `density` blocks: a value (σt or an
//! emission colour) times the product of the densities at the point, each a colour or a
//! procedural pattern with its density map (`Texture::Pattern`, whose entries are colours
//! or patterns of their own). POV-Ray multiplies several density blocks channel by
//! channel; spektral multiplies their spectra. `rgb_at` evaluates the product in RGB from
//! the description itself, for writers that bake it into a grid.

use super::{SpectrumDesc, Texture};
use crate::diag::Span;
use glam::DVec3;

#[derive(Clone, Debug, PartialEq)]
pub struct DensityVolume {
    /// The coefficient the densities multiply, as RGB or a spectrum.
    pub value: SpectrumDesc,
    /// The density blocks: each an RGB colour or a `Texture::Pattern` read at the world
    /// point (its `to_pattern` maps spektral's world to the pattern's space).
    pub densities: Vec<SpectrumDesc>,
    pub span: Span,
}

impl DensityVolume {
    /// The product of the densities at world point `p`, in linear RGB (None if a density
    /// is something other than RGB colours and patterns of them).
    pub fn density_rgb(&self, p: DVec3) -> Option<[f64; 3]> {
        let mut out = [1.0; 3];
        for d in &self.densities {
            let c = desc_rgb(d, p)?;
            for k in 0..3 {
                out[k] *= c[k];
            }
        }
        Some(out)
    }

    /// The largest value each RGB channel of the density product can take: the product of
    /// each block's largest map entry (a map blends its entries linearly, so no point
    /// exceeds its largest entry).
    pub fn density_rgb_max(&self) -> Option<[f64; 3]> {
        let mut out = [1.0; 3];
        for d in &self.densities {
            let c = desc_rgb_max(d)?;
            for k in 0..3 {
                out[k] *= c[k];
            }
        }
        Some(out)
    }
}

fn desc_rgb(d: &SpectrumDesc, p: DVec3) -> Option<[f64; 3]> {
    match d {
        SpectrumDesc::Uniform(v) => Some([*v; 3]),
        SpectrumDesc::Rgb(c) => Some(*c),
        SpectrumDesc::Texture(t) => match &**t {
            Texture::Pattern {
                pattern,
                to_pattern,
                map,
                ..
            } => {
                if map.is_empty() {
                    return Some([0.0; 3]);
                }
                let values: Vec<f64> = map.iter().map(|e| e.0).collect();
                let v = pattern.value(to_pattern.transform_point3(p));
                let (i, j, w) = crate::pattern::search(&values, v);
                let a = desc_rgb(&map[i].1, p)?;
                if i == j || w == 0.0 {
                    return Some(a);
                }
                let b = desc_rgb(&map[j].1, p)?;
                Some([0, 1, 2].map(|k| a[k] * (1.0 - w) + b[k] * w))
            }
            _ => None,
        },
        _ => None,
    }
}

fn desc_rgb_max(d: &SpectrumDesc) -> Option<[f64; 3]> {
    match d {
        SpectrumDesc::Uniform(v) => Some([*v; 3]),
        SpectrumDesc::Rgb(c) => Some(*c),
        SpectrumDesc::Texture(t) => match &**t {
            Texture::Pattern { map, .. } => {
                let mut m = [0.0f64; 3];
                for (_, e) in map {
                    let c = desc_rgb_max(e)?;
                    for k in 0..3 {
                        m[k] = m[k].max(c[k]);
                    }
                }
                Some(m)
            }
            _ => None,
        },
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pattern::{Kind, Pattern};
    use glam::DMat4;

    fn ramp(lo: [f64; 3], hi: [f64; 3]) -> SpectrumDesc {
        SpectrumDesc::Texture(Box::new(Texture::Pattern {
            pattern: Pattern::new(Kind::Gradient(DVec3::X)),
            to_pattern: DMat4::IDENTITY,
            map: vec![(0.0, SpectrumDesc::Rgb(lo)), (1.0, SpectrumDesc::Rgb(hi))],
            average: [0.5; 3],
            span: Span::synthetic("t"),
        }))
    }

    #[test]
    fn densities_multiply_and_bound() {
        let v = DensityVolume {
            value: SpectrumDesc::Rgb([1.0; 3]),
            densities: vec![
                ramp([0.0; 3], [1.0, 0.5, 0.25]),
                SpectrumDesc::Rgb([0.5, 1.0, 2.0]),
            ],
            span: Span::synthetic("t"),
        };
        let c = v.density_rgb(DVec3::new(0.5, 0.0, 0.0)).unwrap();
        assert!((c[0] - 0.25).abs() < 1e-12 && (c[1] - 0.25).abs() < 1e-12);
        assert!((c[2] - 0.25).abs() < 1e-12);
        assert_eq!(v.density_rgb_max().unwrap(), [0.5, 0.5, 0.5]);
    }
}
