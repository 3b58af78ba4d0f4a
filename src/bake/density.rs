//! POV-Ray media densities for `convert` to Mitsuba: Mitsuba has no procedural volumes, so
//! a medium whose σt varies by `density` blocks becomes a `heterogeneous` medium whose
//! sigma_t is a `gridvolume` (Mitsuba's binary .vol) over the world bounding box of each
//! shape holding it, each voxel centre σt there (one channel when every density and σt are
//! grey, RGB otherwise). The grid's resolution follows the densities' smallest feature
//! (four voxels across it: a shape pattern's unit falloff or a noise pattern's quarter
//! unit, through its transforms), each side within 16..=256 and the grid within a voxel
//! budget; the note says the resolution and the memory Mitsuba takes. Mitsuba 3.9.1 has
//! no emitting media: an emission is dropped with a note.

use super::Baked;
use crate::diag::Diagnostic;
use crate::geometry::volgrid::{self, VolumeGrid};
use crate::ir::{self, Scene, ShapeKind, SpectrumDesc, Texture, Volume};
use glam::{DMat3, DMat4, DVec3};
use rayon::prelude::*;
use std::path::{Path, PathBuf};

const MIN_SIDE: u32 = 16;
const MAX_SIDE: u32 = 256;
/// Voxels of one grid at most (4 M: 16 MB as one channel, 48 MB as RGB).
const MAX_VOXELS: u64 = 4 << 20;

/// Bakes every density medium of the scene's shapes; the files are relative to the
/// output's folder.
pub fn bake_media(scene: &mut Scene, out_path: &Path) -> Result<Baked, Diagnostic> {
    let mut baked = Baked::default();
    let stem = out_path
        .file_stem()
        .and_then(|s| s.to_str())
        .filter(|s| !s.is_empty())
        .unwrap_or("scene")
        .to_string();
    let dir = out_path.parent().unwrap_or(Path::new("")).to_path_buf();
    // (the medium as read, its shape's box) → the baked medium, so identical ones share a file.
    let mut done: Vec<(ir::Medium, [DVec3; 2], ir::Medium)> = Vec::new();
    let mut emission_noted = false;
    for s in &mut scene.shapes {
        let Some(m) = s.media.interior.as_deref() else {
            continue;
        };
        if m.emission.is_some() && !emission_noted {
            baked.notes.push(format!(
                "{}: Mitsuba 3.9.1 has no emitting media: the media's emission is dropped",
                m.span
            ));
            emission_noted = true;
        }
        if !matches!(m.sigma_t, Volume::Density(_)) {
            if m.emission.is_some() {
                let mut plain = m.clone();
                plain.emission = None;
                s.media.interior = Some(Box::new(plain));
            }
            continue;
        }
        let bounds = shape_bounds(&s.kind, s.to_world).ok_or_else(|| {
            Diagnostic::at(&s.span, format!("a media density inside a {} cannot be baked into a grid (spektral bounds spheres, boxes, cylinders, disks, rectangles, inline meshes and CSG pieces of them)", s.kind.plugin_name()))
        })?;
        if let Some((_, _, b)) = done.iter().find(|(o, bb, _)| o == m && *bb == bounds) {
            s.media.interior = Some(Box::new(b.clone()));
            continue;
        }
        let name = format!("{stem}-density-{}.vol", done.len());
        let (medium, bytes, note) = bake_one(m, bounds, dir.join(&name))?;
        baked.notes.push(format!("{}: {note} ({name})", m.span));
        baked.files.push((PathBuf::from(&name), bytes));
        done.push((m.clone(), bounds, medium.clone()));
        s.media.interior = Some(Box::new(medium));
    }
    Ok(baked)
}

fn bake_one(
    m: &ir::Medium,
    [lo, hi]: [DVec3; 2],
    path: PathBuf,
) -> Result<(ir::Medium, Vec<u8>, String), Diagnostic> {
    let Volume::Density(d) = &m.sigma_t else {
        unreachable!("only density media are baked")
    };
    let value = match &d.value {
        SpectrumDesc::Rgb(c) => *c,
        SpectrumDesc::Uniform(v) => [*v; 3],
        _ => {
            return Err(Diagnostic::at(
                &d.span,
                "a media density's σt must be RGB to bake",
            ));
        }
    };
    if d.density_rgb(lo).is_none() {
        return Err(Diagnostic::at(
            &d.span,
            "a media density holds something other than colours and patterns of them",
        ));
    }
    // A little margin so that trilinear lookups near the surface read inside values.
    let ext = (hi - lo).max(DVec3::splat(1e-6));
    let (lo, ext) = (lo - ext * 0.01, ext * 1.02);
    let feature = d
        .densities
        .iter()
        .map(feature_size)
        .fold(f64::INFINITY, f64::min);
    let dims = resolution(ext, feature);
    let grey = is_grey(&d.densities) && value[0] == value[1] && value[1] == value[2];
    let channels = if grey { 1 } else { 3 };
    let [nx, ny, nz] = dims.map(|n| n as usize);
    let values: Vec<f32> = (0..nz)
        .into_par_iter()
        .flat_map_iter(|z| {
            let mut slab = Vec::with_capacity(nx * ny * channels);
            for y in 0..ny {
                for x in 0..nx {
                    let u = DVec3::new(
                        (x as f64 + 0.5) / nx as f64,
                        (y as f64 + 0.5) / ny as f64,
                        (z as f64 + 0.5) / nz as f64,
                    );
                    let c = d.density_rgb(lo + u * ext).unwrap_or([0.0; 3]);
                    let v = [0, 1, 2].map(|k| (value[k] * c[k]).max(0.0) as f32);
                    slab.extend_from_slice(&v[..channels]);
                }
            }
            slab
        })
        .collect();
    let grid = VolumeGrid {
        dims,
        channels: channels as u32,
        bbox: (lo.as_vec3().to_array(), (lo + ext).as_vec3().to_array()),
        values,
    };
    let bytes = volgrid::write(&grid);
    let mut out = m.clone();
    out.kind = ir::MediumKind::Heterogeneous;
    out.emission = None;
    out.sigma_t = Volume::Grid(Box::new(ir::GridVolume {
        path,
        to_world: DMat4::from_translation(lo) * DMat4::from_scale(ext),
        trilinear: true,
        wrap: ir::GridWrap::Clamp,
        use_grid_bbox: false,
        raw: false,
        max_value: None,
        span: d.span.clone(),
    }));
    let size = if bytes.len() < 1 << 20 {
        format!("{:.1} KB", bytes.len() as f64 / 1024.0)
    } else {
        format!("{:.1} MB", bytes.len() as f64 / (1 << 20) as f64)
    };
    let note = format!(
        "the media density is baked into a {}×{}×{} gridvolume ({} channel{}, voxel {:.3} × {:.3} × {:.3} units, smallest feature {:.3}; {size} in Mitsuba)",
        dims[0],
        dims[1],
        dims[2],
        channels,
        if channels == 1 { "" } else { "s" },
        ext.x / dims[0] as f64,
        ext.y / dims[1] as f64,
        ext.z / dims[2] as f64,
        feature,
    );
    Ok((out, bytes, note))
}

/// Voxels per axis: four across the smallest feature, each side in MIN_SIDE..=MAX_SIDE,
/// all scaled down evenly to stay within MAX_VOXELS.
fn resolution(ext: DVec3, feature: f64) -> [u32; 3] {
    let voxel = if feature.is_finite() && feature > 0.0 {
        feature / 4.0
    } else {
        ext.max_element() / MIN_SIDE as f64
    };
    let mut n = (ext / voxel).ceil();
    let total = n.x * n.y * n.z;
    if total > MAX_VOXELS as f64 {
        n = (n * (MAX_VOXELS as f64 / total).cbrt()).floor();
    }
    [n.x, n.y, n.z].map(|v| (v as u32).clamp(MIN_SIDE, MAX_SIDE))
}

/// The smallest feature of a density in world units: its pattern's own (a shape pattern's
/// unit falloff, a quarter unit for noise and periodic patterns, less with turbulence)
/// through the largest stretch of its transform, and its entries' own.
fn feature_size(desc: &SpectrumDesc) -> f64 {
    let SpectrumDesc::Texture(t) = desc else {
        return f64::INFINITY;
    };
    let Texture::Pattern {
        pattern,
        to_pattern,
        map,
        ..
    } = &**t
    else {
        return f64::INFINITY;
    };
    use crate::pattern::Kind;
    let own = match pattern.kind {
        Kind::Spherical | Kind::Boxed | Kind::Cylindrical | Kind::Planar | Kind::Gradient(_) => 1.0,
        _ => 0.25,
    } / pattern.frequency.abs().max(1.0)
        / if pattern.turbulence.is_some() {
            2.0
        } else {
            1.0
        };
    // World → pattern space stretches by at most its largest column norm (over √3).
    let lin = DMat3::from_mat4(*to_pattern);
    let stretch = [lin.x_axis, lin.y_axis, lin.z_axis]
        .iter()
        .map(|c| c.length())
        .fold(0.0, f64::max)
        * 3f64.sqrt();
    let mine = if stretch > 0.0 {
        own / stretch
    } else {
        f64::INFINITY
    };
    map.iter()
        .map(|(_, e)| feature_size(e))
        .fold(mine, f64::min)
}

fn is_grey(densities: &[SpectrumDesc]) -> bool {
    densities.iter().all(|d| match d {
        SpectrumDesc::Uniform(_) => true,
        SpectrumDesc::Rgb(c) => c[0] == c[1] && c[1] == c[2],
        SpectrumDesc::Texture(t) => match &**t {
            Texture::Pattern { map, .. } => {
                is_grey(&map.iter().map(|e| e.1.clone()).collect::<Vec<_>>())
            }
            _ => false,
        },
        _ => false,
    })
}

/// A shape's world bounding box, from the corners of the local box its unit primitive
/// fills (or its mesh's points).
fn shape_bounds(kind: &ShapeKind, to_world: DMat4) -> Option<[DVec3; 2]> {
    let corners = |lo: DVec3, hi: DVec3| -> [DVec3; 2] {
        let mut a = DVec3::splat(f64::INFINITY);
        let mut b = DVec3::splat(f64::NEG_INFINITY);
        for c in 0..8 {
            let p = DVec3::new(
                if c & 1 == 0 { lo.x } else { hi.x },
                if c & 2 == 0 { lo.y } else { hi.y },
                if c & 4 == 0 { lo.z } else { hi.z },
            );
            let q = to_world.transform_point3(p);
            a = a.min(q);
            b = b.max(q);
        }
        [a, b]
    };
    match kind {
        ShapeKind::Sphere | ShapeKind::Cube => Some(corners(DVec3::NEG_ONE, DVec3::ONE)),
        ShapeKind::Rectangle | ShapeKind::Disk => Some(corners(
            DVec3::new(-1.0, -1.0, 0.0),
            DVec3::new(1.0, 1.0, 0.0),
        )),
        ShapeKind::Cylinder => Some(corners(
            DVec3::new(-1.0, -1.0, 0.0),
            DVec3::new(1.0, 1.0, 1.0),
        )),
        ShapeKind::Mesh(m) => {
            let mut a = DVec3::splat(f64::INFINITY);
            let mut b = DVec3::splat(f64::NEG_INFINITY);
            for p in &m.positions {
                let q = to_world.transform_point3(*p);
                a = a.min(q);
                b = b.max(q);
            }
            (a.x <= b.x).then_some([a, b])
        }
        ShapeKind::Csg(c) => shape_bounds(&c.surface, to_world),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resolution_follows_the_feature_and_stays_in_budget() {
        // A unit falloff over a box 2 units wide: 4 voxels a unit, but at least 16.
        assert_eq!(resolution(DVec3::splat(2.0), 1.0), [16, 16, 16]);
        assert_eq!(resolution(DVec3::splat(20.0), 1.0), [80, 80, 80]);
        // A fine feature over a big box: scaled down evenly to the budget, capped.
        let n = resolution(DVec3::new(100.0, 100.0, 10.0), 0.01);
        assert!(n.iter().map(|&v| v as u64).product::<u64>() <= MAX_VOXELS);
        assert!(n[0] == n[1] && n[0] > n[2] && n[0] <= MAX_SIDE);
    }
}
