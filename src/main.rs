//! The `spektral` command line: argument handling only; the work lives in the library.

use clap::{Args, Parser, Subcommand, ValueEnum};
use spektral::diag::Diagnostic;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "spektral",
    version,
    about = "A spectral path tracer for Mitsuba 3 scenes",
    long_about = "spektral renders Mitsuba 3 XML scenes with a spectral path tracer \
(eight hero wavelengths per camera ray over 360–830 nm, drawn by the density of Mitsuba's spectral variants) and writes linear EXR for data and sRGB PNG for eyes."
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
    /// POV scenes: a folder searched for #include files, images and fonts after the
    /// scene's own folder (POV-Ray's +L); repeatable. POV-Ray's own povray.ini
    /// Library_Path entries are searched after these.
    #[arg(short = 'L', long = "library-path", global = true, value_name = "DIR")]
    library_path: Vec<PathBuf>,
}

#[derive(Subcommand)]
enum Command {
    /// Render a scene (or, with no scene, the built-in showcase) to EXR and PNG.
    Render(RenderArgs),
    /// Translate a scene into another format: Mitsuba 3 XML (.xml), so Mitsuba renders the
    /// very same scene (meshes given inline are written as OBJ files beside it), or POV-Ray
    /// 3.7 SDL (.pov) for what POV can express (approximations are listed as notes).
    ///
    /// To Mitsuba, procedural pigments and image_maps (which Mitsuba has no form for) are
    /// baked into bitmaps beside the XML (OUT_bakeK.png, or .exr past [0, 1]): spheres,
    /// rectangles, disks and cylinders over Mitsuba's own uv, other shapes as OBJ meshes
    /// (OUT_bakeK.obj) with a uv atlas of one chart per triangle; about two texels per film
    /// pixel where the surface is nearest the camera, 16 to 4096 texels a side, 16 Mi texels
    /// in all. Each bitmap's note gives its texels per scene unit, the smallest feature it
    /// holds and its memory.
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
        /// To Mitsuba: write procedural pigments as their average colour instead of baking
        /// them into bitmaps.
        #[arg(long)]
        no_bake: bool,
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
        /// Groups to leave out (none by default: all 41 scenes, media included).
        #[arg(long, value_delimiter = ',')]
        exclude: Vec<String>,
        /// Worker threads (1 to 1024; default: all cores).
        #[arg(long, value_parser = parse_threads)]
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
    /// Merge the part files of a split render (`render --part K/N`) into its image: every
    /// part of one render (same scene, seed, settings, spektral version), each once; the
    /// result is bit for bit the single render with the same batches.
    Merge {
        /// The part files, in any order.
        #[arg(required = true)]
        parts: Vec<PathBuf>,
        /// Output image: OUT.exr (also writes OUT.png beside it) or OUT.png.
        #[arg(short, long)]
        output: PathBuf,
        /// Also write the per-pixel variance of the result to this EXR.
        #[arg(long, value_name = "VAR.exr")]
        variance: Option<PathBuf>,
    },
    /// Measure rendering throughput on a scene (default: the built-in Cornell box), in samples per second.
    Bench {
        /// Scene to render (default: scenes/cornell-box.xml built into the binary).
        scene: Option<PathBuf>,
        #[arg(long, default_value_t = 256)]
        spp: u32,
        /// How many timed repetitions (the best and the median are reported).
        #[arg(long, default_value_t = 3)]
        repeat: u32,
        /// Worker threads (1 to 1024; default: all cores).
        #[arg(long, value_parser = parse_threads)]
        threads: Option<usize>,
        /// The most memory the film may need (see `render --max-film-memory`).
        #[arg(long, value_name = "SIZE", value_parser = parse_size, default_value = "4G")]
        max_film_memory: u64,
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
    /// Worker threads (1 to 1024; default: all cores). The image does not depend on it.
    #[arg(long, value_parser = parse_threads)]
    threads: Option<usize>,
    /// Film width in pixels (overrides the scene).
    #[arg(long)]
    width: Option<u32>,
    /// Film height in pixels (overrides the scene).
    #[arg(long)]
    height: Option<u32>,
    /// Independent batches the samples are split into; their spread gives the variance.
    /// Default: 16 with the independent sampler; with a stratifying one, 1 (all samples in
    /// one stratified set), or 16 when --variance asks for a variance.
    #[arg(long)]
    batches: Option<u32>,
    /// Sampler, overriding the scene's: independent, stratified, multijitter, orthogonal,
    /// ldsampler (Mitsuba's, with Mitsuba's rounding of the sample count) or sobol
    /// (spektral's Owen-scrambled Sobol).
    #[arg(long, value_name = "NAME", value_parser = parse_sampler)]
    sampler: Option<spektral::ir::SamplerKind>,
    /// Also write the per-pixel variance of the result to this EXR.
    #[arg(long, value_name = "VAR.exr")]
    variance: Option<PathBuf>,
    /// The most memory the film may need, counted over every per-pixel buffer (statistics,
    /// batches, worker blocks, Stokes images, the developed output): bytes, or with K, M, G
    /// (powers of 1024). A larger film is refused before anything is allocated.
    #[arg(long, value_name = "SIZE", value_parser = parse_size, default_value = "4G")]
    max_film_memory: u64,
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
    /// Render whole batches until the next one would end after S seconds (counted from the
    /// start of the command); the image and variance are those of the batches done.
    #[arg(long, value_name = "S", value_parser = parse_positive)]
    time_limit: Option<f64>,
    /// With a budget (--time-limit, --target-error, --adaptive): the most samples per pixel
    /// (mean samples per pixel with --adaptive). Default 4096.
    #[arg(long, value_name = "N")]
    spp_max: Option<u32>,
    /// Stop when the image's relMSE, estimated from its own batch variance (mean over pixels
    /// and channels of var / (max(value² − var, 0) + 0.01)), is at most E.
    #[arg(long, value_name = "E", value_parser = parse_positive)]
    target_error: Option<f64>,
    /// Stop when the RMS over pixels of CIEDE2000 of the display image (the PNG: linear
    /// sRGB clipped to [0, 1], exposure 0 EV), estimated from the batch covariance by the
    /// delta method, is at most E.
    #[arg(long, value_name = "E", value_parser = parse_positive, conflicts_with = "target_error")]
    target_error_de: Option<f64>,
    /// Adaptive sampling: after a uniform pilot of 4 batches, each batch gives a pixel from
    /// ¼ to 8× the batch's samples, by its estimated error (perceptual, or relMSE with
    /// --target-error). Writes an `spp` channel to the EXR and OUT.spp.png (a heat map).
    #[arg(long)]
    adaptive: bool,
    /// Adaptive in wavelength (a budget flag, with or without --adaptive): after the pilot,
    /// each render tile draws its wavelengths from a density learned from its own colour
    /// signal (half the visible density, half the signal's spectrum in 32 bins): more
    /// wavelengths where narrow-band lights, dispersion or fluorescence put the colour.
    #[arg(long)]
    adaptive_wavelengths: bool,
    /// With a budget: samples per pixel in each batch (default 4).
    #[arg(long, value_name = "N")]
    batch_spp: Option<u32>,
    /// Render only part K of N (K counted from 0: 0/4 … 3/4) of the render's batches, to a
    /// part file (-o, default SCENE.part-K-of-N.spkpart) that `spektral merge` combines with
    /// the others into exactly the single render. Batches: as without --part, at least N.
    #[arg(long, value_name = "K/N", value_parser = spektral::render::parts::PartSpec::parse)]
    part: Option<spektral::render::parts::PartSpec>,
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
    () => { $crate::write_stdout(format_args!("\n")) };
    ($($t:tt)*) => { $crate::write_stdout(format_args!("{}\n", format_args!($($t)*))) };
}
macro_rules! out {
    ($($t:tt)*) => { $crate::write_stdout(format_args!($($t)*)) };
}

pub(crate) fn write_stdout(args: std::fmt::Arguments) {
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

/// The most worker threads accepted: far more than any machine has cores, and far fewer
/// than would exhaust the process's thread limit.
const MAX_THREADS: usize = 1024;

/// A positive finite number (seconds, an error target).
fn parse_positive(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(v) if v.is_finite() && v > 0.0 && v <= 1e9 => Ok(v),
        _ => Err(format!(
            "expected a positive number (at most 1e9), got '{s}'"
        )),
    }
}

fn parse_threads(s: &str) -> Result<usize, String> {
    match s.trim().parse::<usize>() {
        Ok(n) if (1..=MAX_THREADS).contains(&n) => Ok(n),
        _ => Err(format!(
            "expected a number of threads from 1 to {MAX_THREADS}, got '{s}'"
        )),
    }
}

/// A size in bytes: `123`, `64K`, `512M`, `4G` (powers of 1024; `KiB`, `MB`, … also read).
fn parse_size(s: &str) -> Result<u64, String> {
    let t = s.trim();
    let digits = t.find(|c: char| !c.is_ascii_digit()).unwrap_or(t.len());
    let (num, unit) = t.split_at(digits);
    let n: u64 = num
        .parse()
        .map_err(|_| format!("expected a size such as 4G or 512M, got '{s}'"))?;
    let shift = match unit
        .trim()
        .to_ascii_uppercase()
        .trim_end_matches('B')
        .trim_end_matches('I')
    {
        "" => 0,
        "K" => 10,
        "M" => 20,
        "G" => 30,
        "T" => 40,
        _ => return Err(format!("expected a size such as 4G or 512M, got '{s}'")),
    };
    n.checked_mul(1 << shift)
        .filter(|&b| b > 0)
        .ok_or_else(|| format!("size '{s}' is out of range"))
}

fn parse_sampler(name: &str) -> Result<spektral::ir::SamplerKind, String> {
    spektral::ir::SamplerKind::NAMED
        .iter()
        .find(|(n, _)| *n == name)
        .map(|&(_, k)| k)
        .ok_or_else(|| {
            let names: Vec<&str> = spektral::ir::SamplerKind::NAMED
                .iter()
                .map(|(n, _)| *n)
                .collect();
            format!("unknown sampler '{name}' (known: {})", names.join(", "))
        })
}

fn parse_define(s: &str) -> Result<(String, String), String> {
    s.split_once('=')
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .ok_or_else(|| format!("expected KEY=VALUE, got '{s}'"))
}

mod cmd;

fn main() -> ExitCode {
    // A panic is a bug in spektral, never the input's fault: one diagnostic, exit code 1.
    std::panic::set_hook(Box::new(|info| {
        let what = info
            .payload()
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| info.payload().downcast_ref::<String>().cloned())
            .unwrap_or_default();
        let at = info
            .location()
            .map(|l| format!(" at {l}"))
            .unwrap_or_default();
        eprintln!("{}", Diagnostic::internal(format!("{what}{at}")));
    }));
    match std::panic::catch_unwind(run) {
        Ok(code) => code,
        Err(_) => ExitCode::from(1),
    }
}

fn run() -> ExitCode {
    let cli = Cli::parse();
    if let Some(path) = &cli.glass_catalog {
        match spektral::spectral::glass::load_user_catalogue(path) {
            Ok(n) => eprintln!("note: {n} glasses from {}", path.display()),
            Err(d) => {
                eprintln!("{d}");
                return ExitCode::from(2);
            }
        }
    }
    let _ = cmd::POV_LIBRARY.set(cli.library_path.clone());
    if let Some(path) = cli.materials {
        let _ = cmd::MATERIALS.set(path);
    }
    let result = match cli.command {
        Some(Command::Render(args)) => cmd::cmd_render(args),
        // A bare `spektral` behaves like `spektral render`.
        None => match Cli::parse_from(["spektral", "render"]).command {
            Some(Command::Render(args)) => cmd::cmd_render(args),
            _ => unreachable!("`render` parses as the render command"),
        },
        Some(Command::Info { scene, define }) => cmd::cmd_info(&scene, &define),
        Some(Command::Suite {
            dir,
            only,
            spp_factor,
            exclude,
            threads,
        }) => cmd::cmd_suite(&dir, only.as_deref(), spp_factor, &exclude, threads),
        Some(Command::Convert {
            input,
            output,
            define,
            skip_unsupported,
            upsample,
            no_bake,
        }) => cmd::cmd_convert(
            &input,
            &output,
            &define,
            skip_unsupported,
            upsample,
            !no_bake,
        ),
        Some(Command::Compare {
            references: Some(dir),
            report,
            spp,
            ..
        }) => cmd::cmd_compare_references(&dir, report.as_deref(), spp),
        Some(Command::Compare {
            a: Some(a),
            b: Some(b),
            var_a,
            var_b,
            map,
            ..
        }) => cmd::cmd_compare(&a, &b, var_a.as_deref(), var_b.as_deref(), map.as_deref()),
        Some(Command::Compare { .. }) => Err(Diagnostic::new(
            "compare needs two images A and B, or --references DIR",
        )),
        Some(Command::Glass { name, plot, list }) => {
            cmd::cmd_glass(name.as_deref(), plot.as_deref(), list)
        }
        Some(Command::Metamer { a, b }) => cmd::cmd_metamer(&a, &b),
        Some(Command::Merge {
            parts,
            output,
            variance,
        }) => cmd::cmd_merge(&parts, &output, variance.as_deref()),
        Some(Command::Bench {
            scene,
            spp,
            repeat,
            threads,
            max_film_memory,
        }) => cmd::cmd_bench(scene, spp, repeat, threads, max_film_memory),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(d) => {
            eprintln!("{d}");
            ExitCode::from(if d.internal { 1 } else { 2 })
        }
    }
}
