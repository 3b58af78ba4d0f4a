//! `spektral._native`: the library behind the Python package (`python/spektral/`), not the
//! CLI. Images cross as raw little-endian f32 bytes with their shape and channel names; the
//! Python side turns them into numpy arrays (no numpy crate, so no numpy ABI to match).
//!
//! Renders run on a thread of their own with the GIL released; the calling thread waits in
//! short slices and checks for signals between them, so Ctrl-C stops the render between
//! tiles (through `render::Control::cancel`) and raises KeyboardInterrupt.

use pyo3::exceptions::PyException;
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict};
use spektral::diag::Diagnostic;
use spektral::render::parts::{self, PartSpec};
use spektral::render::{self, Control, RenderOptions, RenderResult, World};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, mpsc};
use std::time::Duration;

pyo3::create_exception!(
    _native,
    SpektralError,
    PyException,
    "An error in a scene or a call: `message`, and where known `file`, `line`, `column`, `hint`."
);

/// A Diagnostic as a SpektralError carrying file, line, column and hint.
fn error(py: Python<'_>, d: &Diagnostic) -> PyErr {
    let err = SpektralError::new_err(d.to_string());
    let value = err.value(py);
    let (file, line, col) = match &d.span {
        Some(s) if s.line > 0 => (
            Some(s.path().display().to_string()),
            Some(s.line),
            Some(s.col),
        ),
        _ => (None, None, None),
    };
    let _ = value.setattr("message", d.message.clone());
    let _ = value.setattr("file", file);
    let _ = value.setattr("line", line);
    let _ = value.setattr("column", col);
    let _ = value.setattr("hint", d.hint.clone());
    err
}

fn plain(py: Python<'_>, msg: impl Into<String>) -> PyErr {
    error(py, &Diagnostic::new(msg))
}

/// A loaded scene: its description, where it came from, and the hash of its inputs.
#[pyclass(module = "spektral._native", frozen)]
struct Scene {
    scene: spektral::ir::Scene,
    /// The file it was read from, or a label for a string.
    origin: String,
    hash: String,
}

fn params_of(params: Option<&Bound<'_, PyDict>>) -> PyResult<Vec<(String, String)>> {
    let mut v = Vec::new();
    if let Some(d) = params {
        for (k, val) in d.iter() {
            let key: String = k.extract()?;
            // Numbers and booleans are written as Mitsuba's -D would take them.
            let text = if let Ok(b) = val.extract::<bool>() {
                b.to_string()
            } else {
                val.str()?.to_string()
            };
            v.push((key, text));
        }
    }
    Ok(v)
}

fn loaded(
    py: Python<'_>,
    load: impl FnOnce() -> Result<spektral::ir::Scene, Diagnostic>,
    origin: String,
    source: Option<&str>,
    defines: &[(String, String)],
) -> PyResult<Scene> {
    let mark = spektral::files::reads_mark();
    let scene = load().map_err(|d| error(py, &d))?;
    let inputs = spektral::files::inputs_since(mark);
    let hash = spektral::scene_hash(&inputs, source, defines).map_err(|e| plain(py, e))?;
    Ok(Scene {
        scene,
        origin,
        hash,
    })
}

/// load_file(path, params) -> Scene: a Mitsuba 3 XML (or POV) scene; params are its -D.
#[pyfunction]
#[pyo3(signature = (path, params=None))]
fn load_file(py: Python<'_>, path: PathBuf, params: Option<&Bound<'_, PyDict>>) -> PyResult<Scene> {
    let defines = params_of(params)?;
    loaded(
        py,
        || spektral::load_scene(&path, &defines),
        path.display().to_string(),
        None,
        &defines,
    )
}

/// load_string(xml, params) -> Scene: a Mitsuba 3 XML scene given as text.
#[pyfunction]
#[pyo3(signature = (xml, params=None))]
fn load_string(py: Python<'_>, xml: &str, params: Option<&Bound<'_, PyDict>>) -> PyResult<Scene> {
    let defines = params_of(params)?;
    loaded(
        py,
        || spektral::format::mitsuba::load_str(xml, Path::new("<string>"), &defines),
        "<string>".into(),
        Some(xml),
        &defines,
    )
}

#[pymethods]
impl Scene {
    /// What `spektral info` prints for the scene.
    fn info(&self, py: Python<'_>) -> PyResult<String> {
        let world = render::bind(&self.scene).map_err(|d| error(py, &d))?;
        Ok(format!(
            "scene       {}\n{}",
            self.origin,
            spektral::info::describe(&self.scene, &world)
        ))
    }

    #[getter]
    fn width(&self) -> u32 {
        self.scene.sensor.film.window().width
    }

    #[getter]
    fn height(&self) -> u32 {
        self.scene.sensor.film.window().height
    }

    #[getter]
    fn spp(&self) -> u32 {
        self.scene.sensor.sampler.sample_count
    }

    #[getter]
    fn seed(&self) -> u64 {
        self.scene.sensor.sampler.seed
    }

    /// SHA-256 of the scene's input files and parameters (what part files carry).
    #[getter]
    fn hash(&self) -> String {
        self.hash.clone()
    }

    fn __repr__(&self) -> String {
        format!(
            "<spektral.Scene {} {}×{}>",
            self.origin,
            self.width(),
            self.height()
        )
    }
}

/// The render settings a call asked for, resolved as the CLI resolves them.
struct Settings {
    spp: u32,
    seed: u64,
    batches: u32,
}

fn settings(
    py: Python<'_>,
    scene: &spektral::ir::Scene,
    world: &World,
    spp: Option<u32>,
    seed: Option<u64>,
    batches: Option<u32>,
    variance: bool,
    at_least: u32,
) -> PyResult<Settings> {
    let kind = scene.sensor.sampler.kind;
    let requested = spp.unwrap_or(scene.sensor.sampler.sample_count);
    let spp = u32::try_from(kind.round_sample_count(requested))
        .map_err(|_| plain(py, format!("spp={requested} is too large")))?;
    let batches = batches
        .unwrap_or_else(|| render::default_batches(world.sampler, variance).max(at_least))
        .clamp(1, spp);
    spektral::check_budget(scene, spp, batches, spektral::DEFAULT_FILM_MEMORY)
        .map_err(|d| error(py, &d))?;
    Ok(Settings {
        spp,
        seed: seed.unwrap_or(scene.sensor.sampler.seed),
        batches,
    })
}

/// Runs `work` on its own thread (in a pool of `threads`, or all cores) with the GIL
/// released; between slices of waiting, checks signals: on Ctrl-C it raises the flag the
/// render loop reads between tiles, waits for the render to stop and re-raises.
fn run_released<T: Send + 'static>(
    py: Python<'_>,
    threads: Option<usize>,
    work: impl FnOnce(&AtomicBool) -> T + Send + 'static,
) -> PyResult<T> {
    let threads = threads.unwrap_or(0);
    if threads > 1024 {
        return Err(plain(py, format!("threads={threads}: at most 1024")));
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| plain(py, format!("cannot start {threads} worker threads: {e}")))?;
    let cancel = Arc::new(AtomicBool::new(false));
    let (tx, rx) = mpsc::channel();
    // Waited on with the GIL released, which asks for a Sync closure.
    let rx = std::sync::Mutex::new(rx);
    let c = cancel.clone();
    let handle = std::thread::spawn(move || {
        let out = pool.install(|| work(&c));
        let _ = tx.send(out);
    });
    loop {
        let got = py.detach(|| match rx.lock() {
            Ok(rx) => rx.recv_timeout(Duration::from_millis(50)),
            Err(_) => Err(mpsc::RecvTimeoutError::Disconnected),
        });
        match got {
            Ok(out) => {
                let _ = handle.join();
                return Ok(out);
            }
            Err(mpsc::RecvTimeoutError::Disconnected) => {
                let _ = handle.join();
                return Err(plain(py, "the render thread stopped without a result"));
            }
            Err(mpsc::RecvTimeoutError::Timeout) => {}
        }
        if let Err(e) = py.check_signals() {
            cancel.store(true, Ordering::Relaxed);
            py.detach(|| {
                let _ = handle.join();
            });
            return Err(e);
        }
    }
}

/// (image bytes, height, width, channel names, variance bytes or None)
type Developed = (Py<PyBytes>, u32, u32, Vec<String>, Option<Py<PyBytes>>);

fn f32_bytes(py: Python<'_>, rows: &[Vec<f32>]) -> Py<PyBytes> {
    let bytes: Vec<u8> = rows
        .iter()
        .flat_map(|r| r.iter().flat_map(|v| v.to_le_bytes()))
        .collect();
    PyBytes::new(py, &bytes).unbind()
}

fn developed(
    py: Python<'_>,
    result: &RenderResult,
    format: spektral::raster::PixelFormat,
    variance: bool,
) -> Developed {
    let (names, rows) = result.develop(format);
    let var = variance.then(|| f32_bytes(py, &result.develop_variance(format).1));
    (
        f32_bytes(py, &rows),
        result.image.height,
        result.image.width,
        names,
        var,
    )
}

fn bound_world(py: Python<'_>, scene: &spektral::ir::Scene) -> PyResult<Arc<World>> {
    let scene = scene.clone();
    py.detach(move || render::bind(&scene))
        .map(Arc::new)
        .map_err(|d| error(py, &d))
}

/// render(scene, spp, seed, threads, batches, variance) -> Developed
#[pyfunction(name = "render")]
#[pyo3(signature = (scene, spp=None, seed=None, threads=None, batches=None, variance=false))]
#[allow(clippy::too_many_arguments)]
fn render_image(
    py: Python<'_>,
    scene: &Scene,
    spp: Option<u32>,
    seed: Option<u64>,
    threads: Option<usize>,
    batches: Option<u32>,
    variance: bool,
) -> PyResult<Developed> {
    let world = bound_world(py, &scene.scene)?;
    let s = settings(py, &scene.scene, &world, spp, seed, batches, variance, 1)?;
    let opts = RenderOptions {
        spp: s.spp,
        seed: s.seed,
        batches: s.batches,
        progress: false,
    };
    let w = world.clone();
    let result = run_released(py, threads, move |cancel| {
        render::render_with(
            &w,
            &opts,
            &Control {
                cancel: Some(cancel),
                ..Default::default()
            },
        )
    })?;
    if result.stats.cancelled {
        return Err(pyo3::exceptions::PyKeyboardInterrupt::new_err(
            "render stopped",
        ));
    }
    Ok(developed(
        py,
        &result,
        scene.scene.sensor.film.pixel_format,
        variance,
    ))
}

/// render_part(scene, path, index, count, spp, seed, threads, batches): renders part
/// index/count of the render and writes its part file at `path`; returns the header JSON.
#[pyfunction]
#[pyo3(signature = (scene, path, index, count, spp=None, seed=None, threads=None, batches=None))]
#[allow(clippy::too_many_arguments)]
fn render_part(
    py: Python<'_>,
    scene: &Scene,
    path: PathBuf,
    index: u32,
    count: u32,
    spp: Option<u32>,
    seed: Option<u64>,
    threads: Option<usize>,
    batches: Option<u32>,
) -> PyResult<String> {
    let part = PartSpec::parse(&format!("{index}/{count}")).map_err(|e| plain(py, e))?;
    let world = bound_world(py, &scene.scene)?;
    let s = settings(py, &scene.scene, &world, spp, seed, batches, false, count)?;
    if count > s.batches {
        return Err(plain(
            py,
            format!(
                "cannot split {} batches into {count} parts of whole batches",
                s.batches
            ),
        ));
    }
    let settings_json =
        spektral::part_settings(&scene.scene, &world, s.spp, s.batches, "JakobHanika", None);
    let opts = RenderOptions {
        spp: s.spp,
        seed: s.seed,
        batches: s.batches,
        progress: false,
    };
    let range = part.batches(s.batches);
    let w = world.clone();
    let result = run_released(py, threads, move |cancel| {
        render::render_with(
            &w,
            &opts,
            &Control {
                batches: Some(range),
                keep_batches: true,
                cancel: Some(cancel),
                ..Default::default()
            },
        )
    })?;
    if result.stats.cancelled {
        return Err(pyo3::exceptions::PyKeyboardInterrupt::new_err(
            "render stopped",
        ));
    }
    let film = &scene.scene.sensor.film;
    let half = film.component_format == spektral::ir::ComponentFormat::Float16;
    let header = parts::header_for(
        &result,
        scene.hash.clone(),
        s.seed,
        s.spp,
        settings_json,
        part,
        s.batches,
        film.pixel_format,
        half,
    );
    let mut outputs = spektral::files::Outputs::new();
    let out = outputs
        .plan(&path, "part file", &[])
        .map_err(|e| plain(py, e))?;
    outputs
        .write(out, |tmp| parts::write_part(tmp, &header, &result))
        .map_err(|e| plain(py, e))?;
    outputs.commit().map_err(|e| plain(py, e))?;
    Ok(format!(
        "{{\"part\": [{index}, {count}], \"samples\": {}, \"seconds\": {}}}",
        header.samples,
        result.stats.elapsed.as_secs_f64()
    ))
}

/// merge(paths, variance) -> Developed: the parts of one render into its image.
#[pyfunction]
#[pyo3(signature = (paths, variance=false))]
fn merge(py: Python<'_>, paths: Vec<PathBuf>, variance: bool) -> PyResult<Developed> {
    let (result, header) = py
        .detach(|| parts::merge(&paths))
        .map_err(|d| error(py, &d))?;
    Ok(developed(py, &result, header.pixel_format, variance))
}

/// write(path, data, height, width, names): an EXR (f32), or a PNG of the first three
/// channels as linear sRGB.
#[pyfunction]
fn write(
    py: Python<'_>,
    path: PathBuf,
    data: &[u8],
    height: u32,
    width: u32,
    names: Vec<String>,
) -> PyResult<()> {
    let c = names.len();
    let n = height as usize * width as usize;
    if c == 0 || data.len() != n * c * 4 {
        return Err(plain(
            py,
            format!(
                "{} bytes are not a {height}×{width}×{c} float32 image",
                data.len()
            ),
        ));
    }
    let vals: Vec<f32> = data
        .chunks_exact(4)
        .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
        .collect();
    let is = |e: &str| path.extension().is_some_and(|x| x.eq_ignore_ascii_case(e));
    let mut outputs = spektral::files::Outputs::new();
    let k = outputs
        .plan(&path, "image", &[])
        .map_err(|e| plain(py, e))?;
    if is("exr") {
        let rows: Vec<Vec<f32>> = vals.chunks_exact(c).map(|r| r.to_vec()).collect();
        let names: Vec<&str> = names.iter().map(String::as_str).collect();
        outputs
            .write(k, |tmp| {
                spektral::film::io::exr_to(tmp, width, height, &names, &rows, false)
            })
            .map_err(|e| plain(py, e))?;
    } else if is("png") {
        if c < 3 {
            return Err(plain(py, "a PNG needs three channels (linear sRGB)"));
        }
        let px: Vec<[f32; 3]> = vals.chunks_exact(c).map(|r| [r[0], r[1], r[2]]).collect();
        outputs
            .write(k, |tmp| spektral::film::io::png_to(tmp, width, height, &px))
            .map_err(|e| plain(py, e))?;
    } else {
        return Err(plain(
            py,
            format!("'{}' must end in .exr or .png", path.display()),
        ));
    }
    outputs.commit().map_err(|e| plain(py, e))
}

/// compare(a, b, var_a, var_b) -> dict: what `spektral compare` prints, as numbers.
#[pyfunction]
#[pyo3(signature = (a, b, var_a=None, var_b=None))]
fn compare<'py>(
    py: Python<'py>,
    a: PathBuf,
    b: PathBuf,
    var_a: Option<PathBuf>,
    var_b: Option<PathBuf>,
) -> PyResult<Bound<'py, PyDict>> {
    let r = spektral::film::compare::compare_files(&a, &b, var_a.as_deref(), var_b.as_deref())
        .map_err(|e| plain(py, e))?;
    let d = PyDict::new(py);
    d.set_item("width", r.width)?;
    d.set_item("height", r.height)?;
    d.set_item("relmse", r.relmse)?;
    d.set_item("text", r.to_text())?;
    let channels = PyDict::new(py);
    for c in &r.channels {
        let e = PyDict::new(py);
        e.set_item("mean_a", c.mean_a)?;
        e.set_item("mean_b", c.mean_b)?;
        e.set_item("bias", c.bias)?;
        e.set_item("mae", c.mae)?;
        e.set_item("relmse", c.relmse)?;
        channels.set_item(&c.name, e)?;
    }
    d.set_item("channels", channels)?;
    match &r.value_test {
        Some(v) => {
            let e = PyDict::new(py);
            e.set_item("n", v.n)?;
            e.set_item("rejected", v.rejected)?;
            e.set_item("allowed", v.allowed)?;
            e.set_item("alpha", v.alpha)?;
            e.set_item("passed", v.passed)?;
            d.set_item("value_test", e)?;
        }
        None => d.set_item("value_test", py.None())?,
    }
    Ok(d)
}

/// A catalogue glass.
#[pyclass(module = "spektral._native", frozen)]
struct Glass {
    name: String,
    glass: spektral::spectral::glass::Glass,
}

#[pymethods]
impl Glass {
    /// The refractive index at `wavelength_nm`.
    fn n(&self, wavelength_nm: f64) -> f64 {
        self.glass.n(wavelength_nm)
    }
    #[getter]
    fn nd(&self) -> f64 {
        self.glass.n_d()
    }
    #[getter]
    fn vd(&self) -> f64 {
        self.glass.abbe()
    }
    #[getter]
    fn name(&self) -> String {
        self.name.clone()
    }
    fn __repr__(&self) -> String {
        format!(
            "<spektral.Glass {} nd={:.5} Vd={:.2}>",
            self.name,
            self.nd(),
            self.vd()
        )
    }
}

/// glass(name) -> Glass, from the built-in Schott catalogue.
#[pyfunction]
fn glass(py: Python<'_>, name: &str) -> PyResult<Glass> {
    spektral::spectral::glass::lookup(name)
        .map(|glass| Glass {
            name: name.to_string(),
            glass,
        })
        .ok_or_else(|| {
            error(
                py,
                &Diagnostic::new(format!("unknown glass '{name}'"))
                    .with_hint("`spektral glass --list` lists the catalogue (e.g. N-BK7, N-SF11)"),
            )
        })
}

/// rgb_to_spectrum(rgb, wavelengths, method) -> list of reflectances at the wavelengths.
#[pyfunction]
#[pyo3(signature = (rgb, wavelengths, method="jakob-hanika"))]
fn rgb_to_spectrum(
    py: Python<'_>,
    rgb: [f64; 3],
    wavelengths: Vec<f32>,
    method: &str,
) -> PyResult<Vec<f32>> {
    use spektral::spectral::colorimetry::{Upsampling, upsample};
    let method = match method {
        "jakob-hanika" => Upsampling::JakobHanika,
        "smits" => Upsampling::Smits,
        m => {
            return Err(plain(
                py,
                format!("unknown method '{m}': jakob-hanika or smits"),
            ));
        }
    };
    let s = upsample(rgb, method);
    Ok(wavelengths.iter().map(|&l| s.eval_at(l)).collect())
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("SpektralError", m.py().get_type::<SpektralError>())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_class::<Scene>()?;
    m.add_class::<Glass>()?;
    m.add_function(wrap_pyfunction!(load_file, m)?)?;
    m.add_function(wrap_pyfunction!(load_string, m)?)?;
    m.add_function(wrap_pyfunction!(render_image, m)?)?;
    m.add_function(wrap_pyfunction!(render_part, m)?)?;
    m.add_function(wrap_pyfunction!(merge, m)?)?;
    m.add_function(wrap_pyfunction!(write, m)?)?;
    m.add_function(wrap_pyfunction!(compare, m)?)?;
    m.add_function(wrap_pyfunction!(glass, m)?)?;
    m.add_function(wrap_pyfunction!(rgb_to_spectrum, m)?)?;
    Ok(())
}
