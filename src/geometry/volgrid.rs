//! Mitsuba's grid volume files (`.vol`) as `gridvolume` reads them: the bytes `VOL`,
//! version 3, the data type (1 = float32, the only one Mitsuba 3 reads), the resolution
//! nx, ny, nz (each ≥ 1), the channel count (1, 3 or 6), the bounding box (xmin, ymin,
//! zmin, xmax, ymax, zmax as float32), then nx·ny·nz·channels little-endian float32 values,
//! channels fastest, then x, y, z. (The `sdfgrid` shape reads the same files with its own
//! rules: `sdfgrid.rs`.)
//!
//! Every value must be finite and ≥ 0: a volume holds densities and albedos, and a
//! negative voxel is reported with its position.

use super::sdfgrid::VOL_HEADER_LEN;
use std::path::Path;

/// A grid volume as the file holds it.
#[derive(Clone, Debug, PartialEq)]
pub struct VolumeGrid {
    pub dims: [u32; 3],
    pub channels: u32,
    /// The file's bounding box (min, max).
    pub bbox: ([f32; 3], [f32; 3]),
    /// nx·ny·nz·channels values, channels fastest, then x, y, z.
    pub values: Vec<f32>,
}

fn read_u32(b: &[u8], at: usize) -> u32 {
    u32::from_le_bytes([b[at], b[at + 1], b[at + 2], b[at + 3]])
}

fn read_f32(b: &[u8], at: usize) -> f32 {
    f32::from_le_bytes([b[at], b[at + 1], b[at + 2], b[at + 3]])
}

/// The part of a grid volume's header that every reader checks the same way: the length
/// of the header, the "VOL" magic, version 3 and the float32 data type (the dimensions and
/// channels are checked by each reader against what it can hold).
pub fn check_header(bytes: &[u8]) -> Result<(), String> {
    if bytes.len() < VOL_HEADER_LEN {
        return Err(format!(
            "not a Mitsuba grid volume: {} bytes, shorter than the {VOL_HEADER_LEN}-byte header",
            bytes.len()
        ));
    }
    if &bytes[..3] != b"VOL" {
        return Err("not a Mitsuba grid volume: it does not start with \"VOL\"".into());
    }
    if bytes[3] != 3 {
        return Err(format!(
            "byte 3: grid volume version {}, only version 3 exists",
            bytes[3]
        ));
    }
    let ty = read_u32(bytes, 4);
    if ty != 1 {
        return Err(format!(
            "byte 4: grid volume data type {ty}, only 1 (float32) is supported (as in Mitsuba 3)"
        ));
    }
    Ok(())
}

/// Parses a grid volume; errors say what is wrong and at which byte (or voxel). The
/// length is checked against the header before anything is allocated.
pub fn parse(bytes: &[u8]) -> Result<VolumeGrid, String> {
    check_header(bytes)?;
    let dims = [read_u32(bytes, 8), read_u32(bytes, 12), read_u32(bytes, 16)];
    for (i, &n) in dims.iter().enumerate() {
        if !(1..=1 << 16).contains(&n) {
            return Err(format!(
                "byte {}: {n} voxels along {}; a grid volume needs between 1 and 65536",
                8 + 4 * i,
                ["x", "y", "z"][i]
            ));
        }
    }
    let channels = read_u32(bytes, 20);
    if ![1, 3, 6].contains(&channels) {
        return Err(format!(
            "byte 20: {channels} channels; Mitsuba's grid volumes have 1, 3 or 6"
        ));
    }
    let count = dims.iter().map(|&n| n as u64).product::<u64>() * channels as u64;
    if count > 1 << 31 {
        return Err(format!(
            "{}×{}×{}×{channels} values: more than 2^31",
            dims[0], dims[1], dims[2]
        ));
    }
    let expected = VOL_HEADER_LEN as u64 + 4 * count;
    if bytes.len() as u64 != expected {
        return Err(format!(
            "a {}×{}×{} grid of {channels} channel(s) takes {expected} bytes, the file has {}",
            dims[0],
            dims[1],
            dims[2],
            bytes.len()
        ));
    }
    let bbox = (
        [
            read_f32(bytes, 24),
            read_f32(bytes, 28),
            read_f32(bytes, 32),
        ],
        [
            read_f32(bytes, 36),
            read_f32(bytes, 40),
            read_f32(bytes, 44),
        ],
    );
    let mut values = Vec::with_capacity(count as usize);
    let (nc, nx, ny) = (channels as usize, dims[0] as usize, dims[1] as usize);
    for (i, c) in bytes[VOL_HEADER_LEN..].chunks_exact(4).enumerate() {
        let v = f32::from_le_bytes([c[0], c[1], c[2], c[3]]);
        if !(v.is_finite() && v >= 0.0) {
            let voxel = i / nc;
            return Err(format!(
                "voxel ({}, {}, {}) channel {} (byte {}) is {v}: grid volume values must be finite and ≥ 0",
                voxel % nx,
                (voxel / nx) % ny,
                voxel / (nx * ny),
                i % nc,
                VOL_HEADER_LEN + 4 * i
            ));
        }
        values.push(v);
    }
    Ok(VolumeGrid {
        dims,
        channels,
        bbox,
        values,
    })
}

/// Reads and parses a `.vol` file; errors name the file.
pub fn load(path: &Path) -> Result<VolumeGrid, String> {
    let bytes = std::fs::read(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    parse(&bytes).map_err(|e| format!("{}: {e}", path.display()))
}

/// The `.vol` bytes of a grid, as Mitsuba writes them.
pub fn write(grid: &VolumeGrid) -> Vec<u8> {
    let mut out = Vec::with_capacity(VOL_HEADER_LEN + 4 * grid.values.len());
    out.extend_from_slice(b"VOL");
    out.push(3);
    out.extend_from_slice(&1u32.to_le_bytes());
    for n in grid.dims {
        out.extend_from_slice(&n.to_le_bytes());
    }
    out.extend_from_slice(&grid.channels.to_le_bytes());
    for v in grid.bbox.0.iter().chain(&grid.bbox.1) {
        out.extend_from_slice(&v.to_le_bytes());
    }
    for v in &grid.values {
        out.extend_from_slice(&v.to_le_bytes());
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid(values: Vec<f32>, channels: u32) -> VolumeGrid {
        VolumeGrid {
            dims: [2, 1, 1],
            channels,
            bbox: ([0.0; 3], [1.0; 3]),
            values,
        }
    }

    #[test]
    fn round_trip_and_located_errors() {
        let g = grid(vec![0.0, 1.0, 2.0, 3.0, 4.0, 5.0], 3);
        assert_eq!(parse(&write(&g)).unwrap(), g);
        let neg = write(&grid(vec![0.5, -1.0], 1));
        let e = parse(&neg).unwrap_err();
        assert!(e.contains("voxel (1, 0, 0)") && e.contains("≥ 0"), "{e}");
        let mut bad = write(&grid(vec![0.5, 1.0], 1));
        bad[20] = 2;
        assert!(parse(&bad).unwrap_err().contains("channels"));
        assert!(parse(&bad[..50]).is_err());
        assert!(parse(b"VOL").is_err());
    }
}
