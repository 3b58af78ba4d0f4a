//! Split renders (design §5.1): a **part** is a set of whole batches of one render, each
//! batch seeded by its index in the whole render, so parts rendered anywhere merge, batch
//! by batch in batch order, into exactly the bits of the single render.
//!
//! A part file is spektral's own small format, not an EXR: one text line `spektral-part 1`,
//! one line of JSON (the header: version, scene hash, seed, settings, which part and
//! batches, the SHA-256 of the payload), then the payload: per image (the film's, then
//! S1..S3 or the moment's squares) and per batch, each pixel's normalised X, Y, Z, A as
//! little-endian f32. Why its own: merging must replay exactly the values the film
//! consumed, so the payload is raw f32 bits and the header compares as one JSON value; an
//! EXR would carry the same numbers in `b{i}.X` channels with metadata squeezed into string
//! attributes, and no viewer shows a batch-per-channel EXR usefully anyway. The per-batch
//! values (each batch's first moment per pixel) are what is needed: the variance (the
//! second moment across batches) is then computed by the merge in batch order, bit for bit
//! as the single render does; sums of moments per part would not add up to the same bits.

use super::{RenderResult, RenderStats};
use crate::diag::Diagnostic;
use crate::film::FilmImage;
use crate::raster::PixelFormat;
use serde_json::{Value, json};
use sha2::{Digest, Sha256};
use std::io::Write;
use std::path::{Path, PathBuf};

/// The first line of every part file.
pub const MAGIC: &str = "spektral-part 1\n";

/// The longest header read (a header is a few hundred bytes).
const MAX_HEADER: usize = 1 << 20;

/// The most pixels a part's film may have (the render's own limit, `spektral::MAX_PIXELS`).
const MAX_PIXELS: u64 = 1 << 26;

/// `--part K/N`: the K-th (counted from 0) of N parts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PartSpec {
    pub index: u32,
    pub count: u32,
}

impl PartSpec {
    /// Reads `K/N` with 0 ≤ K < N (the index of a Slurm array task or a Kubernetes indexed
    /// job, both counted from 0).
    pub fn parse(s: &str) -> Result<PartSpec, String> {
        let bad = || format!("expected --part K/N with 0 ≤ K < N (e.g. 0/4 … 3/4), got '{s}'");
        let (k, n) = s.split_once('/').ok_or_else(bad)?;
        let index: u32 = k.trim().parse().map_err(|_| bad())?;
        let count: u32 = n.trim().parse().map_err(|_| bad())?;
        if count == 0 || index >= count {
            return Err(bad());
        }
        Ok(PartSpec { index, count })
    }

    /// The batches of this part among `batches`: whole batches, the parts as even as they
    /// can be, in order (part 0 has the first ones).
    pub fn batches(self, batches: u32) -> std::ops::Range<u32> {
        let at = |k: u32| (batches as u64 * k as u64 / self.count as u64) as u32;
        at(self.index)..at(self.index + 1)
    }
}

/// What a part file says of itself.
#[derive(Clone, Debug, PartialEq)]
pub struct PartHeader {
    pub spektral: String,
    /// SHA-256 of the scene's inputs and parameters (see [`content_hash`]).
    pub scene: String,
    pub seed: u64,
    /// Every setting that changes the image (spp, batches, sampler, film, …), compared whole.
    pub settings: Value,
    pub part: PartSpec,
    /// The render's batch count, and this part's batches of it.
    pub total_batches: u32,
    pub first_batch: u32,
    pub end_batch: u32,
    pub width: u32,
    pub height: u32,
    pub pixel_format: PixelFormat,
    pub half: bool,
    /// Stokes images S1..S3 follow the film's; or the moment integrator's name.
    pub stokes: bool,
    pub moment: Option<String>,
    /// Samples per pixel in this part, and the NaN/Inf samples it dropped.
    pub samples: u64,
    pub nonfinite: u64,
}

impl PartHeader {
    fn images(&self) -> usize {
        1 + if self.stokes { 3 } else { 0 } + self.moment.is_some() as usize
    }

    fn payload_len(&self) -> u64 {
        let batches = (self.end_batch - self.first_batch) as u64;
        self.images() as u64 * batches * self.width as u64 * self.height as u64 * 16
    }
}

const PIXEL_FORMATS: [(&str, PixelFormat); 6] = [
    ("rgb", PixelFormat::Rgb),
    ("rgba", PixelFormat::Rgba),
    ("xyz", PixelFormat::Xyz),
    ("xyza", PixelFormat::Xyza),
    ("luminance", PixelFormat::Luminance),
    ("luminance_alpha", PixelFormat::LuminanceAlpha),
];

/// The memory the kept batches of a part take while it is rendered and written.
pub fn kept_bytes(pixels: u64, images: u64, batches: u64) -> u64 {
    pixels
        .saturating_mul(images)
        .saturating_mul(batches)
        .saturating_mul(16)
}

/// SHA-256 over the contents of `inputs` (in order; a file's bytes, not its path, so that
/// machines mounting the scene at different paths agree) and `extra` strings (the scene's
/// own text when it has no file, the `-D` parameters). Non-regular files hash by path.
pub fn content_hash(inputs: &[PathBuf], extra: &[String]) -> Result<String, String> {
    let mut h = Sha256::new();
    h.update(b"spektral scene inputs 1\n");
    for p in inputs {
        let meta =
            std::fs::metadata(p).map_err(|e| format!("cannot read '{}': {e}", p.display()))?;
        if meta.is_file() {
            let mut f = std::fs::File::open(p)
                .map_err(|e| format!("cannot read '{}': {e}", p.display()))?;
            h.update(meta.len().to_le_bytes());
            let mut buf = vec![0u8; 1 << 16];
            loop {
                let n = std::io::Read::read(&mut f, &mut buf)
                    .map_err(|e| format!("cannot read '{}': {e}", p.display()))?;
                if n == 0 {
                    break;
                }
                h.update(&buf[..n]);
            }
        } else {
            h.update(p.to_string_lossy().as_bytes());
        }
    }
    for e in extra {
        h.update((e.len() as u64).to_le_bytes());
        h.update(e.as_bytes());
    }
    Ok(hex(&h.finalize()))
}

fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

/// The header for the part `result` rendered (its images must have kept their batches).
#[allow(clippy::too_many_arguments)]
pub fn header_for(
    result: &RenderResult,
    scene: String,
    seed: u64,
    spp: u32,
    settings: Value,
    part: PartSpec,
    total_batches: u32,
    pixel_format: PixelFormat,
    half: bool,
) -> PartHeader {
    let batches = part.batches(total_batches);
    PartHeader {
        spektral: env!("CARGO_PKG_VERSION").to_string(),
        scene,
        seed,
        settings,
        part,
        total_batches,
        first_batch: batches.start,
        end_batch: batches.end,
        width: result.image.width,
        height: result.image.height,
        pixel_format,
        half,
        stokes: !result.stokes.is_empty(),
        moment: result.moment.as_ref().map(|(n, _)| n.clone()),
        // Batch b holds samples [spp·b/B, spp·(b+1)/B) of every pixel (render_images).
        samples: spp as u64 * batches.end as u64 / total_batches as u64
            - spp as u64 * batches.start as u64 / total_batches as u64,
        nonfinite: result.stats.nonfinite,
    }
}

fn images_of(result: &RenderResult) -> Vec<&FilmImage> {
    let mut v: Vec<&FilmImage> = std::iter::once(&result.image)
        .chain(&result.stokes)
        .collect();
    if let Some((_, m2)) = &result.moment {
        v.push(m2);
    }
    v
}

/// Writes a part file: the header, then the kept batches of every image.
pub fn write_part(path: &Path, header: &PartHeader, result: &RenderResult) -> Result<(), String> {
    let images = images_of(result);
    let kept: Vec<&Vec<Vec<[f32; 4]>>> = images
        .iter()
        .map(|i| i.kept.as_ref().ok_or("the render kept no batches"))
        .collect::<Result<_, _>>()?;
    let each_batch = || {
        kept.iter().flat_map(|k| k.iter()).map(|batch| {
            batch
                .iter()
                .flat_map(|p| p.iter().flat_map(|v| v.to_le_bytes()))
        })
    };
    let mut sha = Sha256::new();
    for batch in each_batch() {
        sha.update(batch.collect::<Vec<u8>>());
    }
    let mut head = header_json(header);
    head["payload_sha256"] = json!(hex(&sha.finalize()));
    let file = std::fs::File::create(path).map_err(|e| e.to_string())?;
    let mut out = std::io::BufWriter::new(file);
    out.write_all(MAGIC.as_bytes()).map_err(|e| e.to_string())?;
    out.write_all(format!("{head}\n").as_bytes())
        .map_err(|e| e.to_string())?;
    for batch in each_batch() {
        out.write_all(&batch.collect::<Vec<u8>>())
            .map_err(|e| e.to_string())?;
    }
    out.into_inner()
        .map_err(|e| e.to_string())?
        .sync_all()
        .map_err(|e| e.to_string())
}

fn header_json(h: &PartHeader) -> Value {
    let format = PIXEL_FORMATS
        .iter()
        .find(|(_, f)| *f == h.pixel_format)
        .map_or("rgb", |(n, _)| n);
    json!({
        "spektral": h.spektral,
        "scene": h.scene,
        "seed": h.seed,
        "settings": h.settings,
        "part": [h.part.index, h.part.count],
        "batches": [h.first_batch, h.end_batch],
        "total_batches": h.total_batches,
        "width": h.width,
        "height": h.height,
        "pixel_format": format,
        "half": h.half,
        "stokes": h.stokes,
        "moment": h.moment,
        "samples": h.samples,
        "nonfinite": h.nonfinite,
    })
}

/// Reads a part file's header (and the payload's checksum), checking it is whole.
pub fn read_header(path: &Path) -> Result<(PartHeader, String, u64), Diagnostic> {
    let named = |msg: String| Diagnostic::new(format!("part '{}': {msg}", path.display()));
    let head = crate::files::read_head(path, MAGIC.len() + MAX_HEADER, "part file")
        .map_err(Diagnostic::new)?;
    if !head.starts_with(MAGIC.as_bytes()) {
        return Err(named("not a spektral part file".into())
            .with_hint("part files are written by `spektral render SCENE --part K/N`"));
    }
    let rest = &head[MAGIC.len()..];
    let end = rest
        .iter()
        .position(|&b| b == b'\n')
        .ok_or_else(|| named("its header is cut off".into()))?;
    let v: Value = serde_json::from_slice(&rest[..end])
        .map_err(|e| named(format!("its header is not valid JSON: {e}")))?;
    let bad = |field: &str| named(format!("its header has no valid '{field}'"));
    let u = |field: &str| v[field].as_u64().ok_or_else(|| bad(field));
    let u32_of = |field: &str| u(field).and_then(|x| u32::try_from(x).map_err(|_| bad(field)));
    let s = |field: &str| {
        v[field]
            .as_str()
            .map(String::from)
            .ok_or_else(|| bad(field))
    };
    let pair = |field: &str| -> Result<(u32, u32), Diagnostic> {
        let a = v[field]
            .as_array()
            .filter(|a| a.len() == 2)
            .ok_or_else(|| bad(field))?;
        let n = |x: &Value| {
            x.as_u64()
                .and_then(|x| u32::try_from(x).ok())
                .ok_or_else(|| bad(field))
        };
        Ok((n(&a[0])?, n(&a[1])?))
    };
    let (index, count) = pair("part")?;
    let (first_batch, end_batch) = pair("batches")?;
    let pixel_format = PIXEL_FORMATS
        .iter()
        .find(|(n, _)| v["pixel_format"].as_str() == Some(n))
        .map(|(_, f)| *f)
        .ok_or_else(|| bad("pixel_format"))?;
    let header = PartHeader {
        spektral: s("spektral")?,
        scene: s("scene")?,
        seed: u("seed")?,
        settings: v["settings"].clone(),
        part: PartSpec { index, count },
        total_batches: u32_of("total_batches")?,
        first_batch,
        end_batch,
        width: u32_of("width")?,
        height: u32_of("height")?,
        pixel_format,
        half: v["half"].as_bool().ok_or_else(|| bad("half"))?,
        stokes: v["stokes"].as_bool().ok_or_else(|| bad("stokes"))?,
        moment: match &v["moment"] {
            Value::Null => None,
            m => Some(m.as_str().ok_or_else(|| bad("moment"))?.to_string()),
        },
        samples: u("samples")?,
        nonfinite: u("nonfinite")?,
    };
    let pixels = header.width as u64 * header.height as u64;
    if count == 0
        || index >= count
        || header.total_batches < count
        || (PartSpec { index, count }).batches(header.total_batches) != (first_batch..end_batch)
        || pixels == 0
        || pixels > MAX_PIXELS
    {
        return Err(named(
            "its header does not describe a part of a render".into(),
        ));
    }
    let payload_at = (MAGIC.len() + end + 1) as u64;
    Ok((header, s("payload_sha256")?, payload_at))
}

/// Merges part files into the single render they split: every part of one render (same
/// scene, seed, settings and spektral version; each of 0..N once), batches in batch order.
/// Returns the render and the common header.
pub fn merge(paths: &[PathBuf]) -> Result<(RenderResult, PartHeader), Diagnostic> {
    let Some(first) = paths.first() else {
        return Err(Diagnostic::new("merge needs at least one part file"));
    };
    let mut headers = Vec::new();
    for p in paths {
        headers.push((p.clone(), read_header(p)?));
    }
    let (h0, _, _) = &headers[0].1;
    for (p, (h, _, _)) in &headers[1..] {
        let differs = |what: &str, a: &dyn std::fmt::Display, b: &dyn std::fmt::Display| {
            Diagnostic::new(format!(
                "part '{}' is of another {what} than '{}' ({b} vs {a})",
                p.display(),
                first.display()
            ))
            .with_hint("merge only the parts of one render: same scene, seed, settings and spektral version")
        };
        if h.spektral != h0.spektral {
            return Err(differs("spektral version", &h0.spektral, &h.spektral));
        }
        if h.scene != h0.scene {
            return Err(differs("scene", &short(&h0.scene), &short(&h.scene)));
        }
        if h.seed != h0.seed {
            return Err(differs("seed", &h0.seed, &h.seed));
        }
        if h.settings != h0.settings {
            return Err(differs("settings", &h0.settings, &h.settings));
        }
        if h.part.count != h0.part.count {
            return Err(differs(
                "split",
                &format!("{} parts", h0.part.count),
                &format!("{} parts", h.part.count),
            ));
        }
        let develop = (
            h.total_batches,
            h.width,
            h.height,
            h.pixel_format,
            h.half,
            h.stokes,
            &h.moment,
        );
        let develop0 = (
            h0.total_batches,
            h0.width,
            h0.height,
            h0.pixel_format,
            h0.half,
            h0.stokes,
            &h0.moment,
        );
        if develop != develop0 {
            return Err(differs(
                "film or batching",
                &format!("{develop0:?}"),
                &format!("{develop:?}"),
            ));
        }
    }
    let n = h0.part.count;
    let mut by_index: Vec<Option<usize>> = vec![None; n as usize];
    for (i, (p, (h, _, _))) in headers.iter().enumerate() {
        if let Some(j) = by_index[h.part.index as usize] {
            return Err(Diagnostic::new(format!(
                "parts '{}' and '{}' are both part {}/{n}",
                headers[j].0.display(),
                p.display(),
                h.part.index
            ))
            .with_hint("each part may be merged once: nothing may be counted twice"));
        }
        by_index[h.part.index as usize] = Some(i);
    }
    let missing: Vec<String> = (0..n)
        .filter(|&k| by_index[k as usize].is_none())
        .map(|k| format!("{k}/{n}"))
        .collect();
    if !missing.is_empty() {
        return Err(Diagnostic::new(format!(
            "part{} {} of the render missing",
            if missing.len() > 1 { "s" } else { "" },
            missing.join(", ")
        ))
        .with_hint(format!(
            "a render split into {n} parts merges from all {n} of them"
        )));
    }
    let (w, h) = (h0.width, h0.height);
    let images = h0.images();
    let mut films: Vec<FilmImage> = (0..images).map(|_| FilmImage::new(w, h)).collect();
    let (mut samples, mut nonfinite) = (0u64, 0u64);
    let pixels = (w as u64 * h as u64) as usize;
    for k in by_index.into_iter().flatten() {
        let (path, (header, sha, at)) = &headers[k];
        let damaged = || {
            Diagnostic::new(format!(
                "part '{}' is cut off or damaged (its payload does not match its header)",
                path.display()
            ))
            .with_hint("render that part again")
        };
        let len = std::fs::metadata(path).map(|m| m.len()).unwrap_or(0);
        if len != at + header.payload_len() {
            return Err(damaged());
        }
        let bytes = crate::files::read_capped(path, at + header.payload_len(), "part file")
            .map_err(Diagnostic::new)?;
        let payload = &bytes[*at as usize..];
        if payload.len() as u64 != header.payload_len() || hex(&Sha256::digest(payload)) != *sha {
            return Err(damaged());
        }
        let batches = (header.end_batch - header.first_batch) as usize;
        let batch_bytes = pixels * 16;
        for (i, film) in films.iter_mut().enumerate() {
            for b in 0..batches {
                let at = (i * batches + b) * batch_bytes;
                let px: Vec<[f32; 4]> = payload[at..at + batch_bytes]
                    .chunks_exact(16)
                    .map(|c| {
                        std::array::from_fn(|j| {
                            f32::from_le_bytes([c[4 * j], c[4 * j + 1], c[4 * j + 2], c[4 * j + 3]])
                        })
                    })
                    .collect();
                film.add_batch_pixels(&px);
            }
        }
        samples += header.samples;
        nonfinite += header.nonfinite;
    }
    let mut films = films.into_iter();
    let image = films.next().unwrap_or_else(|| FilmImage::new(w, h));
    let stokes: Vec<FilmImage> = if h0.stokes {
        films.by_ref().take(3).collect()
    } else {
        Vec::new()
    };
    let moment = h0
        .moment
        .clone()
        .and_then(|name| films.next().map(|m2| (name, m2)));
    let result = RenderResult {
        image,
        stokes,
        moment,
        // `render --part` refuses aov and specfilm scenes.
        extra: Vec::new(),
        film_channels: true,
        stats: RenderStats {
            elapsed: std::time::Duration::ZERO,
            samples: samples * pixels as u64,
            nonfinite,
            cancelled: false,
            budget: None,
        },
    };
    Ok((result, h0.clone()))
}

fn short(hash: &str) -> String {
    hash.chars().take(12).collect()
}
