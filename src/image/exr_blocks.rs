//! Single-part scan-line EXRs (what Mitsuba and most tools write) read block by block:
//! the `exr` crate reads the header and the compressed blocks, the blocks are
//! decompressed in parallel (PIZ by [`super::piz`], the other compressions by the crate)
//! and their words go straight into the output: planar channels ([`read`]), or chosen
//! channels interleaved per pixel ([`read_interleaved`]: a texture's or an environment
//! map's RGB, with no planar copy between). Anything else — tiles, several parts, deep
//! data, subsampled channels, a block missing or twice, a PIZ block this decoder
//! declines — is `None`, and the caller reads the file the general way.

use exr::block::UncompressedBlock;
use exr::block::chunk::{Chunk, CompressedBlock};
use exr::meta::BlockDescription;
use exr::meta::attribute::SampleType;
use exr::prelude::*;
use rayon::prelude::*;

use super::ExrImage;

/// Every channel, planar, in the header's order.
pub(super) fn read(path: &std::path::Path) -> Option<ExrImage> {
    let file = BlockFile::open(path)?;
    let pixels = file.width * file.height;
    let mut planes: Vec<Vec<f32>> = file.names.iter().map(|_| vec![0.0; pixels]).collect();
    let (width, height, names) = (file.width, file.height, file.names.clone());
    file.decode(Dest::Planes(
        planes.iter_mut().map(|p| p.as_mut_slice()).collect(),
    ))?;
    Some(ExrImage {
        width: width as u32,
        height: height as u32,
        channels: names.into_iter().zip(planes).collect(),
    })
}

/// The channels `chosen` (indices into [`BlockFile::names`], one per slot, e.g. R, G, B),
/// interleaved per pixel into `out` (`chosen.len()` values per pixel, rows from the top).
pub(super) fn read_interleaved(file: BlockFile, chosen: &[usize], out: &mut [f32]) -> Option<()> {
    let stride = chosen.len();
    if out.len() != file.width * file.height * stride {
        return None;
    }
    // The slot of each file channel, or none (decoded, not kept).
    let mut slots: Vec<Option<usize>> = vec![None; file.names.len()];
    for (slot, &c) in chosen.iter().enumerate() {
        *slots.get_mut(c)? = Some(slot);
    }
    file.decode(Dest::Interleaved {
        data: out,
        stride,
        slots: &slots,
    })
}

/// Where decoded values go: a plane per channel, or a slot of every pixel for each
/// channel kept.
enum Dest<'a> {
    Planes(Vec<&'a mut [f32]>),
    Interleaved {
        data: &'a mut [f32],
        stride: usize,
        slots: &'a [Option<usize>],
    },
}

/// A file's header and its compressed blocks, each block once, in line order.
pub(super) struct BlockFile {
    meta: MetaData,
    blocks: Vec<Chunk>,
    /// The channels' names, in the header's order.
    pub names: Vec<String>,
    pub width: usize,
    pub height: usize,
    lines_per_block: usize,
}

impl BlockFile {
    /// The header and the blocks, or None for a file this reader leaves to the crate.
    pub(super) fn open(path: &std::path::Path) -> Option<BlockFile> {
        if !cfg!(target_endian = "little") {
            return None;
        }
        let file = std::io::BufReader::new(std::fs::File::open(path).ok()?);
        let reader = exr::block::read(file, false).ok()?;
        let meta = reader.meta_data().clone();
        let [header] = meta.headers.as_slice() else {
            return None;
        };
        let channels = &header.channels.list;
        if header.deep
            || header.blocks != BlockDescription::ScanLines
            || channels.is_empty()
            || channels.iter().any(|c| c.sampling != Vec2(1, 1))
        {
            return None;
        }
        let (width, height) = (header.layer_size.0, header.layer_size.1);
        if width == 0 || height == 0 {
            return None;
        }
        let lines_per_block = header.compression.scan_lines_per_block();
        let block_count = height.div_ceil(lines_per_block);
        let first_line = header.own_attributes.layer_position.1 as i64;
        let names = channels.iter().map(|c| c.name.to_string()).collect();
        let chunks: Vec<Chunk> = reader
            .all_chunks(false)
            .ok()?
            .collect::<exr::error::Result<_>>()
            .ok()?;
        // Each block exactly once, by its first line.
        let mut blocks: Vec<Option<Chunk>> = (0..block_count).map(|_| None).collect();
        for chunk in chunks {
            let CompressedBlock::ScanLine(block) = &chunk.compressed_block else {
                return None;
            };
            let offset = block.y_coordinate as i64 - first_line;
            if chunk.layer_index != 0 || offset < 0 || offset % lines_per_block as i64 != 0 {
                return None;
            }
            let slot = blocks.get_mut((offset / lines_per_block as i64) as usize)?;
            if slot.replace(chunk).is_some() {
                return None;
            }
        }
        Some(BlockFile {
            blocks: blocks.into_iter().collect::<Option<_>>()?,
            meta,
            names,
            width,
            height,
            lines_per_block,
        })
    }

    /// Decompresses every block into `dest` (blocks write disjoint rows, in parallel, each
    /// converted as soon as it is decompressed, in a buffer each thread reuses).
    fn decode(self, dest: Dest) -> Option<()> {
        let BlockFile {
            meta,
            blocks,
            width,
            height,
            lines_per_block,
            ..
        } = self;
        let channels = &meta.headers[0].channels.list;
        let words_per_sample: Vec<usize> = channels
            .iter()
            .map(|c| match c.sample_type {
                SampleType::F16 => 1,
                SampleType::F32 | SampleType::U32 => 2,
            })
            .collect();
        let words_per_pixel: usize = words_per_sample.iter().sum();
        // Per block, its lines of the destination.
        let block_values = lines_per_block * width;
        let parts: Vec<Dest> = match dest {
            Dest::Planes(planes) => {
                let mut parts: Vec<Vec<&mut [f32]>> = blocks.iter().map(|_| Vec::new()).collect();
                for plane in planes {
                    for (i, part) in plane.chunks_mut(block_values).enumerate() {
                        parts[i].push(part);
                    }
                }
                parts.into_iter().map(Dest::Planes).collect()
            }
            Dest::Interleaved {
                data,
                stride,
                slots,
            } => data
                .chunks_mut(block_values * stride)
                .map(|data| Dest::Interleaved {
                    data,
                    stride,
                    slots,
                })
                .collect(),
        };
        if parts.len() != blocks.len() {
            return None;
        }
        blocks
            .into_par_iter()
            .zip(parts)
            .enumerate()
            .try_for_each_init(Vec::new, |words, (i, (chunk, mut out))| {
                let lines = lines_per_block.min(height - i * lines_per_block);
                let layout = decode_block(
                    chunk,
                    &meta,
                    width,
                    lines,
                    &words_per_sample,
                    words_per_pixel,
                    words,
                )?;
                let mut words_before = 0;
                for (c, channel) in channels.iter().enumerate() {
                    let w = words_per_sample[c];
                    for line in 0..lines {
                        let start = match layout {
                            Layout::ChannelPlanar => {
                                width * lines * words_before + line * width * w
                            }
                            Layout::LineInterleaved => {
                                line * width * words_per_pixel + width * words_before
                            }
                        };
                        let row = &words[start..start + width * w];
                        match &mut out {
                            Dest::Planes(planes) => convert(
                                row,
                                channel.sample_type,
                                &mut planes[c][line * width..][..width],
                                1,
                            ),
                            Dest::Interleaved {
                                data,
                                stride,
                                slots,
                            } => {
                                if let Some(slot) = slots[c] {
                                    let first = line * width * *stride + slot;
                                    convert(row, channel.sample_type, &mut data[first..], *stride);
                                }
                            }
                        }
                    }
                    words_before += w;
                }
                Some(())
            })
    }
}

/// Where a channel's line lies in a decompressed block.
enum Layout {
    /// Channel after channel (PIZ's working layout).
    ChannelPlanar,
    /// Line after line, each holding every channel's samples (the file's layout).
    LineInterleaved,
}

/// Decompresses one block into `words` (cleared first; its capacity is reused) and says
/// how its lines lie there.
fn decode_block(
    chunk: Chunk,
    meta: &MetaData,
    width: usize,
    lines: usize,
    words_per_sample: &[usize],
    words_per_pixel: usize,
    words: &mut Vec<u16>,
) -> Option<Layout> {
    let expected = width * lines * words_per_pixel;
    let header = &meta.headers[0];
    let CompressedBlock::ScanLine(block) = &chunk.compressed_block else {
        return None;
    };
    let bytes = &block.compressed_pixels_le;
    words.clear();
    if bytes.len() == 2 * expected {
        // Stored as is (compression would have made it larger).
        words_from_le(bytes, words);
        return Some(Layout::LineInterleaved);
    }
    if header.compression == Compression::PIZ {
        super::piz::decompress(bytes, width, lines, words_per_sample, words).ok()?;
        return Some(Layout::ChannelPlanar);
    }
    // Native-endian bytes from the crate: little-endian here (checked by the caller).
    let data = UncompressedBlock::decompress_chunk(chunk, meta, false)
        .ok()?
        .data;
    if data.len() != 2 * expected {
        return None;
    }
    words_from_le(&data, words);
    Some(Layout::LineInterleaved)
}

fn words_from_le(bytes: &[u8], words: &mut Vec<u16>) {
    words.extend(
        bytes
            .chunks_exact(2)
            .map(|b| u16::from_le_bytes([b[0], b[1]])),
    );
}

/// One line of samples from their 16-bit words (a 32-bit sample: low word first), to
/// every `stride`-th value of `out`.
fn convert(words: &[u16], kind: SampleType, out: &mut [f32], stride: usize) {
    if stride == 1 {
        convert_into(words, kind, out.iter_mut());
    } else {
        convert_into(words, kind, out.iter_mut().step_by(stride));
    }
}

fn convert_into<'a>(words: &[u16], kind: SampleType, out: impl Iterator<Item = &'a mut f32>) {
    match kind {
        SampleType::F16 => {
            for (o, &w) in out.zip(words) {
                *o = f16::from_bits(w).to_f32();
            }
        }
        SampleType::F32 => {
            for (o, w) in out.zip(words.chunks_exact(2)) {
                *o = f32::from_bits(w[0] as u32 | (w[1] as u32) << 16);
            }
        }
        SampleType::U32 => {
            for (o, w) in out.zip(words.chunks_exact(2)) {
                *o = (w[0] as u32 | (w[1] as u32) << 16) as f32;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::{Path, PathBuf};

    fn same(a: &ExrImage, b: &ExrImage) -> bool {
        a.width == b.width
            && a.height == b.height
            && a.channels.len() == b.channels.len()
            && a.channels
                .iter()
                .zip(&b.channels)
                .all(|((na, va), (nb, vb))| {
                    na == nb
                        && va.len() == vb.len()
                        && va.iter().zip(vb).all(|(x, y)| x.to_bits() == y.to_bits())
                })
    }

    fn exrs_under(dir: &Path, out: &mut Vec<PathBuf>) {
        for entry in std::fs::read_dir(dir).into_iter().flatten().flatten() {
            let path = entry.path();
            if path.is_dir() {
                exrs_under(&path, out);
            } else if path.extension().is_some_and(|e| e == "exr") {
                out.push(path);
            }
        }
    }

    /// Every EXR of the repository (Mitsuba's references, written by OpenEXR itself with
    /// PIZ, and the fuzz corpus) reads to the same bits as through the crate, or declines.
    #[test]
    fn the_repository_exrs_read_as_the_crate_reads_them() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        let mut files = Vec::new();
        for dir in ["reference", "fuzz", "scenes"] {
            exrs_under(&root.join(dir), &mut files);
        }
        let mut fast = 0;
        for path in &files {
            let Some(image) = read(path) else { continue };
            fast += 1;
            let general = super::super::read_exr_with_crate(path)
                .unwrap_or_else(|e| panic!("{}: the crate refuses it: {e}", path.display()));
            assert!(
                same(&image, &general),
                "{} reads differently",
                path.display()
            );
        }
        assert!(
            fast >= 200,
            "only {fast} of {} files took the block reader",
            files.len()
        );
    }

    fn hash(i: u64) -> u64 {
        let mut x = i.wrapping_mul(0x9e37_79b9_7f4a_7c15) ^ 0x5851_f42d_4c95_7f2d;
        x ^= x >> 31;
        x = x.wrapping_mul(0xbf58_476d_1ce4_e5b9);
        x ^ (x >> 29)
    }

    /// Images written by the crate in every compression it has, with odd sizes (the
    /// wavelet's odd rows and columns, a short last block), half, float and uint
    /// channels, random bits (the 16-bit wavelet, long codes) and flat areas (runs, the
    /// 14-bit wavelet): the block reader takes each and gets the crate's bits.
    #[test]
    fn written_images_read_as_the_crate_reads_them() {
        use exr::image::{AnyChannel, AnyChannels, FlatSamples};
        let dir = std::env::temp_dir().join(format!("spektral-exr-blocks-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let compressions = [
            Compression::Uncompressed,
            Compression::RLE,
            Compression::ZIP1,
            Compression::ZIP16,
            Compression::PIZ,
        ];
        for (k, &compression) in compressions.iter().enumerate() {
            for (w, h) in [(1, 1), (7, 5), (33, 70), (64, 40), (3, 129)] {
                let n = w * h;
                let noisy = |seed: u64| (0..n).map(move |i| hash(seed * 1_000_003 + i as u64));
                // Flat blocks of a few values beside random ones.
                let flat = |i: usize| {
                    if (i / w) % 4 < 2 {
                        (i % 3) as u64
                    } else {
                        hash(i as u64)
                    }
                };
                let channels = vec![
                    AnyChannel::new(
                        "A",
                        FlatSamples::F16(noisy(1).map(|v| f16::from_bits(v as u16)).collect()),
                    ),
                    AnyChannel::new(
                        "B",
                        FlatSamples::F32(noisy(2).map(|v| f32::from_bits(v as u32)).collect()),
                    ),
                    AnyChannel::new(
                        "G",
                        FlatSamples::F16(
                            (0..n)
                                .map(|i| f16::from_f32(flat(i) as f32 * 0.25))
                                .collect(),
                        ),
                    ),
                    AnyChannel::new(
                        "R",
                        FlatSamples::F32((0..n).map(|i| flat(i) as f32).collect()),
                    ),
                    AnyChannel::new(
                        "U",
                        FlatSamples::U32(noisy(3).map(|v| (v >> 40) as u32).collect()),
                    ),
                ];
                let layer = Layer::new(
                    (w, h),
                    LayerAttributes::named("test"),
                    Encoding {
                        compression,
                        blocks: Blocks::ScanLines,
                        line_order: LineOrder::Increasing,
                    },
                    AnyChannels::sort(channels.into()),
                );
                let path = dir.join(format!("{k}-{w}x{h}.exr"));
                Image::from_layer(layer).write().to_file(&path).unwrap();
                let image =
                    read(&path).unwrap_or_else(|| panic!("{compression:?} {w}×{h} declined"));
                let general = super::super::read_exr_with_crate(&path).unwrap();
                assert!(
                    same(&image, &general),
                    "{compression:?} {w}×{h} reads differently"
                );
                // Two channels, in another order than the file's, interleaved.
                let file = BlockFile::open(&path).unwrap();
                let (r, a) = (
                    file.names.iter().position(|n| n == "R").unwrap(),
                    file.names.iter().position(|n| n == "A").unwrap(),
                );
                let mut pixels = vec![0f32; 2 * n];
                read_interleaved(file, &[r, a], &mut pixels).unwrap();
                let plane = |name| general.channel(name).unwrap();
                for i in 0..n {
                    for (k, name) in ["R", "A"].into_iter().enumerate() {
                        assert_eq!(
                            pixels[2 * i + k].to_bits(),
                            plane(name)[i].to_bits(),
                            "{compression:?} {w}×{h} pixel {i} {name}"
                        );
                    }
                }
            }
        }
        std::fs::remove_dir_all(&dir).ok();
    }
}
