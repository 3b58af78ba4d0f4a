//! `spektral render`: load, bind, render, write the EXR, PNG and variance.

use super::{load_with_warnings, set_threads};
use crate::RenderArgs;
use spektral::diag::Diagnostic;
use spektral::files::{self, Outputs};
use spektral::film::{self, io};
use spektral::ir::ComponentFormat;
use spektral::raster::{FileFormat, PixelFormat};
use spektral::render::adaptive::{self, Budget, Metric, Stop, Target};
use spektral::render::parts::{self, PartSpec};
use spektral::render::{self, RenderOptions, RenderResult};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

pub fn cmd_render(args: RenderArgs) -> Result<(), Diagnostic> {
    let started = Instant::now();
    set_threads(args.threads)?;
    let budgeted = args.time_limit.is_some()
        || args.target_error.is_some()
        || args.target_error_de.is_some()
        || args.adaptive
        || args.adaptive_wavelengths
        || args.spp_max.is_some();
    if budgeted && (args.spp.is_some() || args.batches.is_some()) {
        return Err(Diagnostic::new(
            "--spp and --batches fix the samples; a budget (--time-limit, --target-error, \
             --target-error-de, --adaptive, --spp-max) chooses them",
        )
        .with_hint("give --spp-max N for the most samples, --batch-spp N for a batch's size"));
    }
    if budgeted && args.part.is_some() {
        return Err(Diagnostic::new(
            "--part splits a fixed render's batches; a budget (--time-limit, --target-error, \
             --target-error-de, --adaptive, --spp-max) decides its batches as it goes",
        )
        .with_hint("split a fixed render: --part K/N with --spp (and --batches)"));
    }
    if !budgeted && args.batch_spp.is_some() {
        return Err(Diagnostic::new("--batch-spp needs a budget").with_hint(
            "add --time-limit, --target-error, --target-error-de, --adaptive or --spp-max",
        ));
    }
    let (mut scene, stem) = match &args.scene {
        Some(path) => (
            load_with_warnings(path, &args.define, args.skip_unsupported)?,
            path.file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or("out".into()),
        ),
        None => (
            spektral::showcase_scene(&args.define)?,
            "showcase".to_string(),
        ),
    };
    if let Some(w) = args.width {
        scene.sensor.film.width = w;
    }
    if let Some(h) = args.height {
        scene.sensor.film.height = h;
    }
    if args.width.is_some() || args.height.is_some() {
        // A crop window is in the file's pixels: a new film size renders the whole film.
        scene.sensor.film.crop = None;
    }
    if let Some(kind) = args.sampler {
        scene.sensor.sampler.kind = kind;
    }
    let kind = scene.sensor.sampler.kind;
    let budget = if budgeted {
        let batch_spp = u32::try_from(
            kind.round_sample_count(args.batch_spp.unwrap_or(Budget::DEFAULT_BATCH_SPP).max(1)),
        )
        .map_err(|_| Diagnostic::new("--batch-spp is too large"))?;
        let spp_max = args.spp_max.unwrap_or(4096).max(1);
        Some(Budget {
            batch_spp,
            max_batches: (spp_max / batch_spp).max(2),
            min_batches: Budget::MIN_BATCHES,
            deadline: args
                .time_limit
                .map(|s| started + Duration::from_secs_f64(s)),
            target: match (args.target_error, args.target_error_de) {
                (Some(e), _) => Some(Target {
                    metric: Metric::RelMse,
                    value: e,
                }),
                (_, Some(e)) => Some(Target {
                    metric: Metric::DeltaE2000,
                    value: e,
                }),
                _ => None,
            },
            adaptive: args.adaptive,
            adaptive_wavelengths: args.adaptive_wavelengths,
        })
    } else {
        None
    };
    let requested = match &budget {
        Some(b) => b.batch_spp * b.max_batches,
        None => args.spp.unwrap_or(scene.sensor.sampler.sample_count),
    };
    let spp = u32::try_from(kind.round_sample_count(requested))
        .map_err(|_| Diagnostic::new(format!("--spp {requested} is too large")))?;
    if spp != requested && budget.is_none() {
        eprintln!(
            "note: the {} sampler takes {spp} samples per pixel for {requested}, as Mitsuba does",
            kind.name()
        );
    }
    scene.sensor.sampler.sample_count = spp;
    let seed = args.seed.unwrap_or(scene.sensor.sampler.seed);
    // The budget counts the most batches a render takes unless told (16).
    spektral::check_budget_with(
        &scene,
        spp,
        args.batches.unwrap_or(16),
        args.max_film_memory,
        if budget.is_some() {
            adaptive::TRACKER_BYTES_PER_PIXEL
        } else {
            0
        },
    )?;
    if let Some(part) = args.part {
        return render_part(&args, &scene, &stem, spp, seed, part);
    }
    let world = bind(&args, &scene)?;
    // Every input has been read (scene, includes, meshes, textures, catalogues): plan the
    // outputs before rendering, so a bad path fails in a second, not after the render.
    let output = args.output.clone().unwrap_or_else(|| {
        // The film's file format (Mitsuba's extension for it) when none is named.
        let ext = scene.sensor.film.file_format.extension();
        PathBuf::from(format!("{stem}.{ext}"))
    });
    let mut outputs = Outputs::new();
    let planned = plan_images(&mut outputs, &output, args.variance.as_deref())?;
    let spp_png = output.with_extension("spp.png");
    let heat_out = match budget.as_ref().filter(|b| b.adaptive) {
        Some(_) => Some(
            outputs
                .plan(&spp_png, "samples-per-pixel map", &files::inputs_read())
                .map_err(files::output_failed)?,
        ),
        None => None,
    };
    let batches = args
        .batches
        .unwrap_or_else(|| render::default_batches(world.sampler, args.variance.is_some()))
        .clamp(1, spp);
    let result = render::render_to(
        &world,
        &RenderOptions {
            spp,
            seed,
            batches,
            progress: true,
        },
        budget.as_ref(),
    );
    let film = &scene.sensor.film;
    let (w, h) = (film.window().width, film.window().height);
    let half = film.component_format == ComponentFormat::Float16;
    // An adaptive render's samples per pixel, as an extra EXR channel and a heat map.
    let spp_map = result
        .stats
        .budget
        .as_ref()
        .filter(|_| args.adaptive)
        .map(|o| o.samples_per_pixel.as_slice());
    if let (Some(k), Some(map)) = (heat_out, spp_map) {
        outputs
            .write(k, |tmp| io::png_to(tmp, w, h, &adaptive::heat_map(map)))
            .map_err(files::output_failed)?;
    }
    let mut written = write_images(outputs, &planned, &result, film.pixel_format, half, spp_map)?;
    if spp_map.is_some() {
        written.push_str(&format!(", {}", spp_png.display()));
    }
    if let (Some(o), Some(b)) = (&result.stats.budget, &budget) {
        report_budget(o, b);
    }
    let (spp, batches) = match &result.stats.budget {
        Some(o) => ((o.mean_spp().round() as u32).max(1), o.batches),
        None => (spp, batches),
    };
    let secs = result.stats.elapsed.as_secs_f64();
    eprintln!(
        "rendered {w}×{h} at {spp} spp in {secs:.2} s ({:.2} M samples/s), {}, {} NaN/Inf samples dropped → {}",
        result.stats.samples as f64 / secs / 1e6,
        render::describe_batches(world.sampler, spp, batches),
        result.stats.nonfinite,
        written
    );
    warn_nonfinite(&result);
    Ok(())
}

/// Why a budget render stopped, and its error estimate then.
fn report_budget(o: &adaptive::Outcome, b: &Budget) {
    let why = match o.stop {
        Stop::Target => "the error target was met".to_string(),
        Stop::Deadline => "the next batch would have passed the time limit".to_string(),
        Stop::MaxSamples => format!("--spp-max was reached ({} batches)", b.max_batches),
    };
    // ΔE is estimated only at some checks (NaN otherwise): say it only when it was.
    let estimate = o.last().map_or(String::new(), |c| {
        let delta_e = if c.delta_e.is_finite() {
            format!(", RMS ΔE2000 {:.3}", c.delta_e)
        } else {
            String::new()
        };
        format!(": estimated relMSE {:.3e}{delta_e}", c.relmse)
    });
    eprintln!(
        "stopped after {} batches of {} spp{} ({:.1} spp per pixel on average) because {why}{estimate}",
        o.batches,
        b.batch_spp,
        match (b.adaptive, b.adaptive_wavelengths) {
            (true, true) => " (adaptive: ¼× to 8× per pixel, wavelengths learned per tile)",
            (true, false) => " (adaptive: ¼× to 8× per pixel)",
            (false, true) => " (wavelengths learned per tile)",
            (false, false) => "",
        },
        o.mean_spp()
    );
    if let Some(t) = b.target
        && o.stop != Stop::Target
    {
        eprintln!(
            "warning: the target {} {} was not reached",
            t.metric.name(),
            t.value
        );
    }
}

fn warn_nonfinite(result: &RenderResult) {
    if result.stats.nonfinite > 0 {
        eprintln!(
            "warning: {} of {} samples ({:.3}%) were NaN or infinite and were left out: the image is missing light (a value too large for f32 arithmetic, or a bug: please report it)",
            result.stats.nonfinite,
            result.stats.samples,
            100.0 * result.stats.nonfinite as f64 / result.stats.samples.max(1) as f64
        );
    }
}

fn bind(args: &RenderArgs, scene: &spektral::ir::Scene) -> Result<render::World, Diagnostic> {
    let world = render::bind_with(
        scene,
        &render::BindOptions {
            upsample: args.upsample.into(),
            illuminant: match &args.illuminant {
                None => None,
                Some(name) => {
                    if spektral::spectral::named::illuminant(name).is_none() {
                        return Err(Diagnostic::new(format!("unknown illuminant '{name}'"))
                            .with_hint(format!(
                                "known: {}",
                                spektral::spectral::named::illuminant_names().join(", ")
                            )));
                    }
                    Some(name.as_str())
                }
            },
        },
    )?;
    for note in &world.notes {
        eprintln!("note: {note}");
    }
    Ok(world)
}

/// The image outputs of a render (or a merge), planned before the work starts.
pub(super) struct PlannedImages {
    /// The data image (EXR, RGBE or PFM, by its extension).
    exr: Option<(usize, PathBuf, FileFormat)>,
    png: (usize, PathBuf),
    variance: Option<usize>,
}

/// Plans OUT.exr (or OUT.rgbe / OUT.hdr, OUT.pfm) and OUT.png beside it (or OUT.png alone)
/// and the variance EXR, refusing an output that is an input of this run (every input has
/// been read by now).
pub(super) fn plan_images(
    outputs: &mut Outputs,
    output: &Path,
    variance: Option<&Path>,
) -> Result<PlannedImages, Diagnostic> {
    let is = |e: &str| {
        output
            .extension()
            .is_some_and(|x| x.eq_ignore_ascii_case(e))
    };
    let png_only = is("png");
    let format = if is("exr") {
        FileFormat::OpenExr
    } else if is("rgbe") || is("hdr") {
        FileFormat::Rgbe
    } else if is("pfm") {
        FileFormat::Pfm
    } else if png_only {
        FileFormat::OpenExr // not written
    } else {
        return Err(Diagnostic::new(format!(
            "output '{}' must end in .exr or .png (or .rgbe, .hdr, .pfm)",
            output.display()
        )));
    };
    let inputs = files::inputs_read();
    let png_path = output.with_extension("png");
    let exr = if png_only {
        None
    } else {
        Some((
            outputs
                .plan(output, "image", &inputs)
                .map_err(files::output_failed)?,
            output.to_path_buf(),
            format,
        ))
    };
    let png = (
        outputs
            .plan(&png_path, "PNG image", &inputs)
            .map_err(files::output_failed)?,
        png_path,
    );
    let variance = match variance {
        Some(v) => Some(
            outputs
                .plan(v, "variance", &inputs)
                .map_err(files::output_failed)?,
        ),
        None => None,
    };
    Ok(PlannedImages { exr, png, variance })
}

/// Writes the planned images of `result` and commits them together; returns what was
/// written, for the summary line.
pub(super) fn write_images(
    mut outputs: Outputs,
    planned: &PlannedImages,
    result: &RenderResult,
    format: PixelFormat,
    half: bool,
    spp_map: Option<&[u32]>,
) -> Result<String, Diagnostic> {
    let (w, h) = (result.image.width, result.image.height);
    // All outputs go to temporaries first; they replace the old files only when all are
    // written (files::Outputs).
    match &planned.exr {
        // RGBE holds RGB, PFM RGB or luminance (what Mitsuba writes for any other format).
        Some((k, _, FileFormat::Rgbe)) => {
            let (_, rows) = result.develop(PixelFormat::Rgb);
            outputs
                .write(*k, |tmp| io::rgbe_to(tmp, w, h, &rows))
                .map_err(files::output_failed)?;
        }
        Some((k, _, FileFormat::Pfm)) => {
            let (pf, channels) = match format {
                PixelFormat::Luminance => (PixelFormat::Luminance, 1),
                _ => (PixelFormat::Rgb, 3),
            };
            let (_, rows) = result.develop(pf);
            outputs
                .write(*k, |tmp| io::pfm_to(tmp, w, h, &rows, channels))
                .map_err(files::output_failed)?;
        }
        _ => {}
    }
    if let Some((k, _, FileFormat::OpenExr)) = &planned.exr {
        let (mut names, mut rows) = result.develop(format);
        // An adaptive render's samples per pixel, as one more channel.
        if let Some(map) = spp_map {
            names.push("spp".into());
            for (row, &s) in rows.iter_mut().zip(map) {
                row.push(s as f32);
            }
        }
        let names: Vec<&str> = names.iter().map(String::as_str).collect();
        outputs
            .write(*k, |tmp| io::exr_to(tmp, w, h, &names, &rows, half))
            .map_err(files::output_failed)?;
    }
    outputs
        .write(planned.png.0, |tmp| {
            io::png_to(tmp, w, h, &film::to_linear_srgb(&result.image))
        })
        .map_err(files::output_failed)?;
    if let Some(k) = planned.variance {
        let (names, rows) = result.develop_variance(format);
        let names: Vec<&str> = names.iter().map(String::as_str).collect();
        outputs
            .write(k, |tmp| io::exr_to(tmp, w, h, &names, &rows, false))
            .map_err(files::output_failed)?;
    }
    outputs.commit().map_err(files::output_failed)?;
    let mut written = vec![];
    if let Some((_, p, _)) = &planned.exr {
        written.push(p.display().to_string());
    }
    written.push(planned.png.1.display().to_string());
    Ok(written.join(", "))
}

/// `render --part K/N`: trace part K's batches of the render and write them as a part
/// file for `spektral merge` (design §5.1).
fn render_part(
    args: &RenderArgs,
    scene: &spektral::ir::Scene,
    stem: &str,
    spp: u32,
    seed: u64,
    part: PartSpec,
) -> Result<(), Diagnostic> {
    if args.variance.is_some() {
        return Err(
            Diagnostic::new("--variance is written by `spektral merge`, not by a part")
                .with_hint("spektral merge PARTS… -o OUT.exr --variance VAR.exr"),
        );
    }
    // A part file holds the film's image, Stokes and moment images only.
    if matches!(scene.integrator, spektral::ir::Integrator::Aov { .. })
        || !scene.sensor.film.bands.is_empty()
    {
        return Err(Diagnostic::at(
            &scene.sensor.span,
            "--part: the aov integrator and specfilm bands cannot be split into parts yet",
        )
        .with_hint("render the scene whole, without --part"));
    }
    let world = bind(args, scene)?;
    // As many batches as the unsplit render has, and at least one per part.
    let batches = args
        .batches
        .unwrap_or_else(|| render::default_batches(world.sampler, false).max(part.count))
        .clamp(1, spp);
    if part.count > batches {
        return Err(Diagnostic::new(format!(
            "cannot split {batches} batches into {} parts of whole batches",
            part.count
        ))
        .with_hint(format!(
            "ask for at least {} batches (--batches) and samples per pixel (--spp)",
            part.count
        )));
    }
    let film = &scene.sensor.film;
    let (w, h) = (film.window().width, film.window().height);
    let range = part.batches(batches);
    let images = if scene.integrator.is_stokes() { 4 } else { 2 };
    let kept = parts::kept_bytes(w as u64 * h as u64, images, range.len() as u64);
    if kept > args.max_film_memory {
        return Err(Diagnostic::new(format!(
            "part {}/{} keeps {} batches of a {w}×{h} film: {} of memory, more than the {} allowed",
            part.index,
            part.count,
            range.len(),
            files::human_bytes(kept),
            files::human_bytes(args.max_film_memory)
        ))
        .with_hint("split into more parts, or allow more with --max-film-memory SIZE"));
    }
    let source = args.scene.is_none().then_some(spektral::SHOWCASE_XML);
    let hash = spektral::scene_hash(&files::inputs_read(), source, &args.define)
        .map_err(Diagnostic::new)?;
    let settings = spektral::part_settings(
        scene,
        &world,
        spp,
        batches,
        &format!("{:?}", args.upsample),
        args.illuminant.as_deref(),
    );
    let output = args.output.clone().unwrap_or_else(|| {
        PathBuf::from(format!(
            "{stem}.part-{}-of-{}.spkpart",
            part.index, part.count
        ))
    });
    let mut outputs = Outputs::new();
    let out = outputs
        .plan(&output, "part file", &files::inputs_read())
        .map_err(files::output_failed)?;
    let result = render::render_with(
        &world,
        &RenderOptions {
            spp,
            seed,
            batches,
            progress: true,
        },
        &render::Control {
            batches: Some(range.clone()),
            keep_batches: true,
            ..Default::default()
        },
    );
    let half = film.component_format == ComponentFormat::Float16;
    let header = parts::header_for(
        &result,
        hash,
        seed,
        spp,
        settings,
        part,
        batches,
        film.pixel_format,
        half,
    );
    outputs
        .write(out, |tmp| parts::write_part(tmp, &header, &result))
        .map_err(files::output_failed)?;
    outputs.commit().map_err(files::output_failed)?;
    eprintln!(
        "rendered part {}/{} (batches {}..{} of {batches}, {} of {spp} spp) of {w}×{h} in {:.2} s → {}",
        part.index,
        part.count,
        range.start,
        range.end,
        header.samples,
        result.stats.elapsed.as_secs_f64(),
        output.display()
    );
    warn_nonfinite(&result);
    Ok(())
}
