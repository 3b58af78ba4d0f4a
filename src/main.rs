//! The `spektral` command line: argument handling only; the work lives in the library.

use clap::{Args, Parser, Subcommand, ValueEnum};
use spektral::diag::Diagnostic;
use spektral::film::{self, io};
use spektral::ir::ComponentFormat;
use spektral::render::{self, RenderOptions};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "spektral",
    version,
    about = "A spectral path tracer for Mitsuba 3 scenes",
    long_about = "spektral renders Mitsuba 3 XML scenes with a spectral path tracer \
(four hero wavelengths per camera ray, 360–830 nm, exactly like Mitsuba's spectral variants) and writes linear EXR for data and sRGB PNG for eyes."
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
    /// Add the glasses of a Zemax AGF catalogue (usable as int_ior="NAME"; they take
    /// precedence over the built-in Schott catalogue).
    #[arg(long, global = true, value_name = "FILE.agf")]
    glass_catalog: Option<PathBuf>,
    /// Attach spectral materials to the scene's shapes by id from a TOML file, without
    /// editing the scene ([shape.ID] glass / reflectance / conductor / emission).
    #[arg(long, global = true, value_name = "bind.toml")]
    materials: Option<PathBuf>,
}

/// The `--materials` file, applied to every scene this run loads.
static MATERIALS: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();

#[derive(Subcommand)]
enum Command {
    /// Render a scene (or, with no scene, the built-in showcase) to EXR and PNG.
    Render(RenderArgs),
    /// Translate a scene into another format: Mitsuba 3 XML (.xml), so Mitsuba renders the
    /// very same scene (meshes given inline are written as OBJ files beside it), or POV-Ray
    /// 3.7 SDL (.pov) for what POV can express (approximations are listed as notes).
    Convert {
        /// The scene to read (.xml, or .pov where POV support is built in).
        input: PathBuf,
        /// The file to write; its extension picks the format.
        #[arg(short, long)]
        output: PathBuf,
        #[arg(short = 'D', value_name = "KEY=VALUE", value_parser = parse_define)]
        define: Vec<(String, String)>,
        /// POV scenes: leave out constructs outside spektral's subset (with a warning).
        #[arg(long)]
        skip_unsupported: bool,
        /// Rewrite every RGB reflectance and emission as a <spectrum>, upsampled this way,
        /// and report each colour's round-trip error.
        #[arg(long, value_enum)]
        upsample: Option<Upsample>,
    },
    /// Run Mitsuba 3's own render test suite (the `tests/scenes` folder of mitsuba-data,
    /// with its spectral references) and judge every scene the way Mitsuba does (per-value
    /// Z-test, Šidák α, at most 0.25% rejected). Prints one row per scene.
    Suite {
        /// The suite's folder (holding tests/scenes) or its scenes folder.
        dir: PathBuf,
        /// Only scenes whose name contains this.
        #[arg(long)]
        only: Option<String>,
        /// Render with this many times Mitsuba's spp (2,000,000 / pixels).
        #[arg(long, default_value_t = 1)]
        spp_factor: u32,
        /// Groups to leave out.
        #[arg(long, default_value = "participating_media", value_delimiter = ',')]
        exclude: Vec<String>,
        #[arg(long)]
        threads: Option<usize>,
    },
    /// Print what a scene contains and which paths the renderer takes for it.
    Info {
        /// The scene file (Mitsuba 3 XML).
        scene: PathBuf,
        #[arg(short = 'D', value_name = "KEY=VALUE", value_parser = parse_define)]
        define: Vec<(String, String)>,
    },
    /// Compare two EXR images: relMSE, MAE and bias per channel; with both variances, the
    /// per-value test with Šidák correction (design notes §5). With --references DIR, render
    /// every golden scene of DIR/manifest.json and judge it against Mitsuba's image.
    Compare {
        /// Image A (EXR).
        #[arg(required_unless_present = "references")]
        a: Option<PathBuf>,
        /// Image B (EXR), the reference.
        #[arg(required_unless_present = "references")]
        b: Option<PathBuf>,
        /// Variance of the mean of A (an EXR like `spektral render --variance` writes).
        #[arg(long)]
        var_a: Option<PathBuf>,
        #[arg(long)]
        var_b: Option<PathBuf>,
        /// Write a false-colour map of the relative error (PNG).
        #[arg(long, value_name = "ERR.png")]
        map: Option<PathBuf>,
        /// Judge spektral against every scene of a reference folder (e.g. reference/).
        #[arg(long, value_name = "DIR", conflicts_with_all = ["a", "b", "var_a", "var_b", "map"])]
        references: Option<PathBuf>,
        /// With --references: write an HTML report (images side by side, error maps, table).
        #[arg(long, value_name = "DIR")]
        report: Option<PathBuf>,
        /// With --references: samples per pixel (default: twice the reference's per-render spp, 64 to 256).
        #[arg(long)]
        spp: Option<u32>,
    },
    /// Look up a catalogue glass: nd, Vd, n at the F, d and C lines, valid range.
    Glass {
        /// Glass name, e.g. N-BK7 (the built-in Schott catalogue); `--list` lists them all.
        name: Option<String>,
        /// Draw n(λ) over 360–830 nm as an SVG plot.
        #[arg(long, value_name = "n.svg")]
        plot: Option<PathBuf>,
        /// List every glass in the catalogue.
        #[arg(long)]
        list: bool,
    },
    /// Colour difference (CIEDE2000) of two materials under D65, A and FL11: a metameric
    /// pair matches under one and not under another. A material is a named spectrum
    /// (colorchecker:<patch>, cie:<illuminant>), rgb:R,G,B (Jakob–Hanika upsampled),
    /// smits:R,G,B (Smits upsampled), or a .spd/.csv file.
    Metamer { a: String, b: String },
    /// Measure rendering throughput on a scene (default: the built-in Cornell box), in samples per second.
    Bench {
        /// Scene to render (default: scenes/cornell-box.xml built into the binary).
        scene: Option<PathBuf>,
        #[arg(long, default_value_t = 256)]
        spp: u32,
        /// How many timed repetitions (the best and the median are reported).
        #[arg(long, default_value_t = 3)]
        repeat: u32,
        #[arg(long)]
        threads: Option<usize>,
    },
}

#[derive(Args)]
struct RenderArgs {
    /// The scene file (Mitsuba 3 XML). Without it, the built-in showcase scene is rendered
    /// to showcase.exr and showcase.png in the current folder.
    scene: Option<PathBuf>,
    /// Output image: OUT.exr (also writes OUT.png beside it) or OUT.png (PNG only).
    /// Default: the scene's name with .exr, in the current folder.
    #[arg(short, long)]
    output: Option<PathBuf>,
    /// Samples per pixel (overrides the scene's sampler).
    #[arg(long)]
    spp: Option<u32>,
    /// Random seed (overrides the scene's sampler); the same seed gives the same image.
    #[arg(long)]
    seed: Option<u64>,
    /// Worker threads (default: all cores). The image does not depend on it.
    #[arg(long)]
    threads: Option<usize>,
    /// Film width in pixels (overrides the scene).
    #[arg(long)]
    width: Option<u32>,
    /// Film height in pixels (overrides the scene).
    #[arg(long)]
    height: Option<u32>,
    /// Independent batches the samples are split into; their spread gives the variance.
    #[arg(long, default_value_t = 16)]
    batches: u32,
    /// Also write the per-pixel variance of the result to this EXR.
    #[arg(long, value_name = "VAR.exr")]
    variance: Option<PathBuf>,
    /// Set a scene parameter, like Mitsuba's -D (overrides <default>).
    #[arg(short = 'D', value_name = "KEY=VALUE", value_parser = parse_define)]
    define: Vec<(String, String)>,
    /// POV scenes: leave out constructs outside spektral's subset (with a warning) instead
    /// of stopping with an error.
    #[arg(long)]
    skip_unsupported: bool,
    /// How RGB reflectances become spectra: Jakob–Hanika (what Mitsuba does) or Smits 1999.
    #[arg(long, value_enum, default_value_t = Upsample::JakobHanika)]
    upsample: Upsample,
    /// Re-light every emitter with a named CIE illuminant (D65, A, FL11, F2, LED-B1, …;
    /// an unknown name lists them all) at its original luminance.
    #[arg(long, value_name = "NAME")]
    illuminant: Option<String>,
}

#[derive(Clone, Copy, Debug, ValueEnum)]
enum Upsample {
    JakobHanika,
    Smits,
}

impl From<Upsample> for spektral::spectral::colorimetry::Upsampling {
    fn from(u: Upsample) -> Self {
        match u {
            Upsample::JakobHanika => Self::JakobHanika,
            Upsample::Smits => Self::Smits,
        }
    }
}

/// Prints to stdout. A closed pipe (`spektral info scene.xml | head`) ends the program
/// quietly, as Unix tools do, instead of panicking as `println!` would.
macro_rules! outln {
    () => { write_stdout(format_args!("\n")) };
    ($($t:tt)*) => { write_stdout(format_args!("{}\n", format_args!($($t)*))) };
}
macro_rules! out {
    ($($t:tt)*) => { write_stdout(format_args!($($t)*)) };
}

fn write_stdout(args: std::fmt::Arguments) {
    use std::io::Write;
    let mut stdout = std::io::stdout().lock();
    if let Err(e) = stdout.write_fmt(args).and_then(|_| stdout.flush()) {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            std::process::exit(0);
        }
        eprintln!("error: cannot write to standard output: {e}");
        std::process::exit(2);
    }
}

fn parse_define(s: &str) -> Result<(String, String), String> {
    s.split_once('=')
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .ok_or_else(|| format!("expected KEY=VALUE, got '{s}'"))
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    if let Some(path) = &cli.glass_catalog {
        match spektral::spectral::glass::load_user_catalogue(path) {
            Ok(n) => eprintln!("note: {n} glasses from {}", path.display()),
            Err(e) => {
                eprintln!("error: {e}");
                return ExitCode::from(2);
            }
        }
    }
    if let Some(path) = cli.materials {
        let _ = MATERIALS.set(path);
    }
    let result = match cli.command {
        Some(Command::Render(args)) => cmd_render(args),
        // A bare `spektral` behaves like `spektral render`.
        None => match Cli::parse_from(["spektral", "render"]).command {
            Some(Command::Render(args)) => cmd_render(args),
            _ => unreachable!("`render` parses as the render command"),
        },
        Some(Command::Info { scene, define }) => cmd_info(&scene, &define),
        Some(Command::Suite {
            dir,
            only,
            spp_factor,
            exclude,
            threads,
        }) => cmd_suite(&dir, only.as_deref(), spp_factor, &exclude, threads),
        Some(Command::Convert {
            input,
            output,
            define,
            skip_unsupported,
            upsample,
        }) => cmd_convert(&input, &output, &define, skip_unsupported, upsample),
        Some(Command::Compare {
            references: Some(dir),
            report,
            spp,
            ..
        }) => cmd_compare_references(&dir, report.as_deref(), spp),
        Some(Command::Compare {
            a: Some(a),
            b: Some(b),
            var_a,
            var_b,
            map,
            ..
        }) => cmd_compare(&a, &b, var_a.as_deref(), var_b.as_deref(), map.as_deref()),
        Some(Command::Compare { .. }) => Err(Diagnostic::new(
            "compare needs two images A and B, or --references DIR",
        )),
        Some(Command::Glass { name, plot, list }) => {
            cmd_glass(name.as_deref(), plot.as_deref(), list)
        }
        Some(Command::Metamer { a, b }) => cmd_metamer(&a, &b),
        Some(Command::Bench {
            scene,
            spp,
            repeat,
            threads,
        }) => cmd_bench(scene, spp, repeat, threads),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(d) => {
            eprintln!("{d}");
            ExitCode::from(2)
        }
    }
}

fn set_threads(threads: Option<usize>) {
    if let Some(n) = threads {
        let _ = rayon::ThreadPoolBuilder::new()
            .num_threads(n.max(1))
            .build_global();
    }
}

fn cmd_render(args: RenderArgs) -> Result<(), Diagnostic> {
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
    let spp = args.spp.unwrap_or(scene.sensor.sampler.sample_count);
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
    let result = render::render(
        &world,
        &RenderOptions {
            spp,
            seed,
            batches: args.batches,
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
        "rendered {w}×{h} at {spp} spp in {secs:.2} s ({:.2} M samples/s), {} NaN/Inf samples dropped → {written}",
        result.stats.samples as f64 / secs / 1e6,
        result.stats.nonfinite
    );
    Ok(())
}

/// Loads a scene, applies `--materials`, and prints its located warnings (approximations,
/// skipped constructs) and the bindings applied.
fn load_with_warnings(
    path: &Path,
    defines: &[(String, String)],
    skip_unsupported: bool,
) -> Result<spektral::ir::Scene, Diagnostic> {
    let (mut scene, warnings) =
        spektral::load_scene_with(path, defines, &spektral::LoadOptions { skip_unsupported })?;
    for w in &warnings {
        eprintln!("{}", w.to_string().replacen("error:", "warning:", 1));
    }
    if let Some(bind) = MATERIALS.get() {
        let text = std::fs::read_to_string(bind)
            .map_err(|e| Diagnostic::new(format!("cannot read '{}': {e}", bind.display())))?;
        for line in spektral::bindings::apply(&mut scene, &text, bind)? {
            eprintln!("note: {line}");
        }
    }
    Ok(scene)
}

fn cmd_convert(
    input: &Path,
    output: &Path,
    defines: &[(String, String)],
    skip_unsupported: bool,
    upsample: Option<Upsample>,
) -> Result<(), Diagnostic> {
    let ext = output
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    if !matches!(ext.as_deref(), Some("xml") | Some("pov")) {
        return Err(Diagnostic::new(format!(
            "cannot write '{}': spektral convert writes Mitsuba 3 XML (.xml) or POV-Ray SDL (.pov)",
            output.display()
        )));
    }
    let mut scene = load_with_warnings(input, defines, skip_unsupported)?;
    if let Some(method) = upsample {
        let log = spektral::format::upsample::rgb_to_spectra(&mut scene, method.into());
        let mut unique: Vec<&spektral::format::upsample::Rewritten> = Vec::new();
        for r in &log {
            if !unique
                .iter()
                .any(|u| u.rgb == r.rgb && u.emission == r.emission)
            {
                unique.push(r);
            }
        }
        eprintln!(
            "{} RGB colour(s) rewritten as spectra ({method:?}):",
            unique.len()
        );
        for r in unique {
            match r.round_trip_de2000 {
                Some(de) => eprintln!(
                    "  reflectance {:?}: round trip under D65 ΔE2000 {de:.4}",
                    r.rgb
                ),
                None => eprintln!("  emission {:?}", r.rgb),
            }
        }
    }
    let write_err =
        |e: std::io::Error| Diagnostic::new(format!("cannot write '{}': {e}", output.display()));
    if ext.as_deref() == Some("pov") {
        let emitted = spektral::format::pov::to_pov(&scene, output)?;
        for note in &emitted.notes {
            eprintln!("note: {note}");
        }
        emitted.write(output).map_err(write_err)?;
        eprintln!("wrote {}", output.display());
        return Ok(());
    }
    spektral::resolve_projector_fovs(&mut scene)?;
    let emitted = spektral::format::mitsuba::to_mitsuba_xml(&scene, output)?;
    for note in &emitted.notes {
        eprintln!("note: {note}");
    }
    emitted.write(output).map_err(write_err)?;
    eprintln!(
        "wrote {} ({} mesh file(s) beside it)",
        output.display(),
        emitted.files.len()
    );
    Ok(())
}

fn cmd_info(path: &Path, defines: &[(String, String)]) -> Result<(), Diagnostic> {
    let scene = load_with_warnings(path, defines, false)?;
    let world = render::bind(&scene)?;
    outln!("scene       {}", path.display());
    out!("{}", spektral::info::describe(&scene, &world));
    Ok(())
}

fn cmd_glass(name: Option<&str>, plot: Option<&Path>, list: bool) -> Result<(), Diagnostic> {
    use spektral::spectral::glass;
    if list || name.is_none() {
        for n in glass::schott_names() {
            outln!("{n}");
        }
        return Ok(());
    }
    let name = name.unwrap_or_default();
    let g = glass::lookup(name).ok_or_else(|| {
        Diagnostic::new(format!("no glass named '{name}' in the Schott catalogue"))
            .with_hint("`spektral glass --list` lists the catalogue")
    })?;
    outln!("{}", glass::describe(&g).trim_end());
    if let Some(path) = plot {
        let svg = glass::plot_svg(&g, 360.0, 830.0);
        let tmp = path.with_extension("svg.tmp");
        std::fs::write(&tmp, svg)
            .and_then(|_| std::fs::rename(&tmp, path))
            .map_err(|e| Diagnostic::new(format!("cannot write '{}': {e}", path.display())))?;
        outln!("plot → {}", path.display());
    }
    Ok(())
}

fn material_spectrum(text: &str) -> Result<spektral::spectral::Spectrum, Diagnostic> {
    use spektral::spectral::{Spectrum, colorimetry, named};
    let rgb = |s: &str| -> Result<[f64; 3], Diagnostic> {
        let v: Vec<f64> = s
            .split(',')
            .map(|x| x.trim().parse::<f64>())
            .collect::<Result<_, _>>()
            .map_err(|_| Diagnostic::new(format!("'{text}': expected three numbers R,G,B")))?;
        match v.as_slice() {
            [r, g, b] if v.iter().all(|c| (0.0..=1.0).contains(c)) => Ok([*r, *g, *b]),
            _ => Err(Diagnostic::new(format!(
                "'{text}': expected three numbers R,G,B in [0, 1]"
            ))),
        }
    };
    if let Some(v) = text.strip_prefix("rgb:") {
        return Ok(Spectrum::srgb_reflectance(rgb(v)?));
    }
    if let Some(v) = text.strip_prefix("smits:") {
        return Ok(colorimetry::upsample(
            rgb(v)?,
            colorimetry::Upsampling::Smits,
        ));
    }
    if let Some(s) = named::lookup(text) {
        return Ok(s);
    }
    let path = Path::new(text);
    if path.is_file() {
        return named::load_spectrum_file(path).map_err(Diagnostic::new);
    }
    Err(Diagnostic::new(format!("'{text}' is neither a named spectrum, rgb:/smits: colour nor a file"))
        .with_hint("e.g. colorchecker:\"dark skin\", cie:FL11, rgb:0.2,0.1,0.05, smits:0.2,0.1,0.05, measured.spd"))
}

fn cmd_metamer(a: &str, b: &str) -> Result<(), Diagnostic> {
    let (sa, sb) = (material_spectrum(a)?, material_spectrum(b)?);
    outln!("CIEDE2000 between {a} and {b}:");
    for (illuminant, de) in spektral::spectral::colorimetry::metamerism(&sa, &sb) {
        outln!("  under {illuminant:<5} ΔE2000 = {de:.3}");
    }
    Ok(())
}

fn cmd_compare(
    a: &Path,
    b: &Path,
    var_a: Option<&Path>,
    var_b: Option<&Path>,
    map: Option<&Path>,
) -> Result<(), Diagnostic> {
    let report =
        spektral::film::compare::compare_files(a, b, var_a, var_b).map_err(Diagnostic::new)?;
    out!("{}", report.to_text());
    if let Some(map) = map {
        spektral::film::compare::error_map(a, b, map).map_err(Diagnostic::new)?;
        outln!("error map → {}", map.display());
    }
    Ok(())
}

fn cmd_compare_references(
    dir: &Path,
    report: Option<&Path>,
    spp: Option<u32>,
) -> Result<(), Diagnostic> {
    use spektral::reference;
    let manifest = reference::load_manifest(dir).map_err(Diagnostic::new)?;
    let mut verdicts = Vec::new();
    let mut skipped = Vec::new();
    for s in &manifest.scenes {
        if let Some((_, why)) = reference::NOT_COMPARED.iter().find(|(n, _)| *n == s.name) {
            outln!("{}: not compared ({why})", s.name);
            skipped.push((s.name.clone(), why.to_string()));
            continue;
        }
        let v = reference::judge(
            &manifest,
            s,
            spp.unwrap_or_else(|| reference::default_spp(s)),
            17,
            1.0,
        )
        .map_err(Diagnostic::new)?;
        outln!("{}", v.summary());
        verdicts.push(v);
    }
    let passed = verdicts.iter().filter(|v| v.passed()).count();
    outln!("{passed} passed, {} failed", verdicts.len() - passed);
    if let Some(out) = report {
        let page = reference::write_report(out, &verdicts, &skipped).map_err(Diagnostic::new)?;
        outln!("report → {}", page.display());
    }
    if passed < verdicts.len() {
        return Err(Diagnostic::new(format!(
            "{} scene(s) do not match their Mitsuba reference",
            verdicts.len() - passed
        )));
    }
    Ok(())
}

fn cmd_suite(
    dir: &Path,
    only: Option<&str>,
    spp_factor: u32,
    exclude: &[String],
    threads: Option<usize>,
) -> Result<(), Diagnostic> {
    set_threads(threads);
    let exclude: Vec<&str> = exclude.iter().map(|s| s.as_str()).collect();
    let scenes = spektral::suite::discover(dir, &exclude).map_err(|e| {
        Diagnostic::new(format!("cannot read the suite at '{}': {e}", dir.display()))
    })?;
    let (mut passed, mut total) = (0, 0);
    outln!(
        "| scene | integrator | spp | rejected | allowed | result | seconds | Y mean: spektral / Mitsuba (SE) |"
    );
    outln!("|---|---|---|---|---|---|---|---|");
    for sc in scenes
        .iter()
        .filter(|s| only.is_none_or(|o| s.name.contains(o)))
    {
        total += 1;
        match spektral::suite::run(sc, spp_factor) {
            Ok(r) => {
                passed += r.passed as usize;
                outln!(
                    "| {}/{} | {} | {} | {} | {} | {} | {:.2} | {:.5} / {:.5} ({:+.1}) |",
                    sc.group,
                    sc.name,
                    sc.integrator,
                    r.spp,
                    r.rejected,
                    r.allowed,
                    if r.passed { "pass" } else { "FAIL" },
                    r.seconds,
                    r.mean_xyz[1],
                    r.reference_mean_xyz[1],
                    r.mean_sigmas[1]
                );
            }
            Err(e) => {
                let first = e.to_string().lines().next().unwrap_or("").to_string();
                outln!(
                    "| {}/{} | {} | | | | cannot render: {first} | | |",
                    sc.group,
                    sc.name,
                    sc.integrator
                );
            }
        }
    }
    outln!("{passed} of {total} scenes pass");
    if passed == total {
        Ok(())
    } else {
        Err(Diagnostic::new(format!(
            "{} of {total} suite scenes do not pass",
            total - passed
        )))
    }
}

fn cmd_bench(
    scene: Option<PathBuf>,
    spp: u32,
    repeat: u32,
    threads: Option<usize>,
) -> Result<(), Diagnostic> {
    set_threads(threads);
    let scene = match &scene {
        Some(p) => spektral::load_scene(p, &[])?,
        None => spektral::format::mitsuba::load_str(
            include_str!("../scenes/cornell-box.xml"),
            Path::new("cornell-box.xml (built in)"),
            &[],
        )?,
    };
    spektral::check_budget(&scene, spp)?;
    let world = render::bind(&scene)?;
    let mut times = Vec::new();
    let mut samples = 0;
    for i in 0..repeat.max(1) {
        let r = render::render(
            &world,
            &RenderOptions {
                spp,
                seed: i as u64,
                batches: 1,
                progress: false,
            },
        );
        samples = r.stats.samples;
        times.push(r.stats.elapsed.as_secs_f64());
    }
    times.sort_by(f64::total_cmp);
    let best = times[0];
    let median = times[times.len() / 2];
    outln!(
        "{{\"spp\": {spp}, \"width\": {}, \"height\": {}, \"threads\": {}, \"best_s\": {best:.4}, \"median_s\": {median:.4}, \"samples_per_s\": {:.0}}}",
        scene.sensor.film.width,
        scene.sensor.film.height,
        rayon::current_num_threads(),
        samples as f64 / best
    );
    Ok(())
}
