//! `spektral render`: load, bind, render, write the EXR, PNG and variance.

use super::{load_with_warnings, set_threads};
use crate::RenderArgs;
use spektral::diag::Diagnostic;
use spektral::film::{self, io};
use spektral::ir::ComponentFormat;
use spektral::render::{self, RenderOptions};
use std::path::PathBuf;

pub fn cmd_render(args: RenderArgs) -> Result<(), Diagnostic> {
    set_threads(args.threads);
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
    if let Some(kind) = args.sampler {
        scene.sensor.sampler.kind = kind;
    }
    let kind = scene.sensor.sampler.kind;
    let requested = args.spp.unwrap_or(scene.sensor.sampler.sample_count);
    let spp = u32::try_from(kind.round_sample_count(requested))
        .map_err(|_| Diagnostic::new(format!("--spp {requested} is too large")))?;
    if spp != requested {
        eprintln!(
            "note: the {} sampler takes {spp} samples per pixel for {requested}, as Mitsuba does",
            kind.name()
        );
    }
    scene.sensor.sampler.sample_count = spp;
    let seed = args.seed.unwrap_or(scene.sensor.sampler.seed);
    spektral::check_budget(&scene, spp)?;
    let output = args
        .output
        .clone()
        .unwrap_or_else(|| PathBuf::from(format!("{stem}.exr")));
    let png_only = output
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("png"));
    if !png_only
        && !output
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("exr"))
    {
        return Err(Diagnostic::new(format!(
            "output '{}' must end in .exr or .png",
            output.display()
        )));
    }

    let world = render::bind_with(
        &scene,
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
    let batches = args
        .batches
        .unwrap_or_else(|| render::default_batches(world.sampler, args.variance.is_some()))
        .clamp(1, spp);
    let result = render::render(
        &world,
        &RenderOptions {
            spp,
            seed,
            batches,
            progress: true,
        },
    );
    let film = &scene.sensor.film;
    let (w, h) = (film.width, film.height);
    let png_path = output.with_extension("png");
    if !png_only {
        let (names, rows) = result.develop(film.pixel_format);
        let half = film.component_format == ComponentFormat::Float16;
        io::write_exr(&output, w, h, &names, &rows, half).map_err(Diagnostic::new)?;
    }
    io::write_png(&png_path, w, h, &film::to_linear_srgb(&result.image))
        .map_err(Diagnostic::new)?;
    if let Some(var_path) = &args.variance {
        let (names, rows) = result.develop_variance(film.pixel_format);
        io::write_exr(var_path, w, h, &names, &rows, false).map_err(Diagnostic::new)?;
    }
    let secs = result.stats.elapsed.as_secs_f64();
    let written = if png_only {
        png_path.display().to_string()
    } else {
        format!("{}, {}", output.display(), png_path.display())
    };
    eprintln!(
        "rendered {w}×{h} at {spp} spp in {secs:.2} s ({:.2} M samples/s), {}, {} NaN/Inf samples dropped → {written}",
        result.stats.samples as f64 / secs / 1e6,
        render::describe_batches(world.sampler, spp, batches),
        result.stats.nonfinite
    );
    Ok(())
}
