#!/usr/bin/env python3
"""Regenerate spektral's Mitsuba 3 reference images.

Usage (from anywhere, on a clean machine with python3 >= 3.9):

    python3 reference/render.py                     # render every scene in SCENES
    python3 reference/render.py --only cornell-box  # only one scene (manifest is merged;
                                                    # --scene is the same, both repeatable)
    python3 reference/render.py --golden            # only the golden set (scenes/golden/)
    python3 reference/render.py --manifest-only     # refresh manifest metadata, no rendering
    python3 reference/render.py --check cornell-box --spp 16 [--k 8] [--out DIR]

Interpreter: unless SPEKTRAL_REF_PYTHON_OK=1 is set, the script creates `.venv` in the
repository root (if missing), pip-installs the pinned mitsuba + numpy into it, and re-executes
itself with that interpreter. With SPEKTRAL_REF_PYTHON_OK=1 it uses whatever python runs it
(that python must already have `mitsuba` and `numpy`).

What it writes, for each scene NAME (scenes/NAME.xml, or scenes/golden/NAME.xml for the
golden set), under reference/NAME/:
  mean.exr    float32, mean of K independent renders (seeds MEAN_SEED0 .. +K-1) at `spp`
  var.exr     float32, per-pixel variance OF THE MEAN: sample variance (ddof=1) of the
              K renders divided by K
  hi.exr      (only scenes with `hi_spp`) float32, mean of HI_K renders (seeds HI_SEED0 ..
              +HI_K-1) at `hi_spp` each, i.e. a HI_K*hi_spp spp image
  hi_var.exr  its variance of the mean, computed the same way
The EXRs have the channels the scene's film develops in Mitsuba (R,G,B for pixel_format rgb;
R,G,B,A for rgba; X,Y,Z for xyz; X,Y,Z,A for xyza; Y for luminance; Y,A for luminance_alpha),
in that order. reference/manifest.json records versions, variant, spp, K, seeds, SHA-256 of
the scene file (and of the files it includes or loads, `dependencies`) and of every output,
the film's `pixel_format` and the EXR `channels`, per-sub-render image means per channel,
and for the Cornell box `relmse_64spp_vs_hi`.

The mean and hi seed ranges are disjoint on purpose: Mitsuba's independent sampler with the
same seed and a larger spp re-uses the same random numbers for the first samples, so
renders with equal seeds are strongly correlated (correlation ~0.84 between 4 and 8 spp).

--check renders a quick low-spp version (K=8 by default, seeds CHECK_SEED0..) into
target/reference-check/NAME/ (or --out DIR), and compares it with the committed reference
using the procedure of design.md section 5 (per-value Student-t test with Welch dof and Sidak alpha, image-mean
test within 4 standard errors). Exit status 1 if a test fails.
"""

import hashlib
import json
import os
import platform
import subprocess
import re
import sys
import time
import venv
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
SCENE_DIR = REPO / "scenes"
VENV = REPO / ".venv"

MITSUBA_PIN = "mitsuba==3.9.1"
NUMPY_PIN = "numpy"
VARIANT = "scalar_spectral"

# name: spp per sub-render, K sub-renders, hi spp per sub-render, hi K
SCENES = {
    "cornell-box": dict(spp=64, k=32, hi_spp=128, hi_k=32),
    "furnace-sphere": dict(spp=16, k=32, hi_spp=128, hi_k=32),
}

# The golden set: small scenes that each exercise a few plugins/parameters (see the comment at
# the top of each file). No hi image; `deps` are files the scene includes or loads (their
# SHA-256 goes to the manifest too).
GOLDEN_DIR = "scenes/golden"
_FILM_STAGE = ["scenes/golden/include/film-stage.xml"]
_FOV_STAGE = ["scenes/golden/include/fov-stage.xml"]
_BRIGHT_BOX = ["scenes/golden/include/bright-box.xml"]
_MESHES = ["scenes/golden/meshes/icosphere.obj", "scenes/golden/meshes/icosahedron.obj"]
_PLY_MESHES = [
    "scenes/golden/meshes/icosphere.ply",
    "scenes/golden/meshes/icosahedron-be.ply",
    "scenes/golden/meshes/icosahedron-ascii.ply",
]
_SERIALIZED_MESHES = [
    "scenes/golden/meshes/shapes.serialized",
    "scenes/golden/meshes/shapes-v3.serialized",
]
_SKY = ["scenes/golden/textures/sky-test.exr"]
GOLDEN = {
    "diffuse-rgb-spheres": dict(spp=64, k=32),
    "diffuse-spectrum": dict(spp=64, k=32),
    "dielectric-sphere": dict(spp=64, k=32),
    "conductor-presets": dict(spp=64, k=32),
    "conductor-etak": dict(spp=64, k=32),
    "twosided-disk": dict(spp=64, k=32),
    "point-light": dict(spp=64, k=32),
    "constant-env": dict(spp=64, k=32),
    "blackbody-light": dict(spp=64, k=32),
    "hide-emitters": dict(spp=64, k=32),
    "max-depth-2": dict(spp=64, k=32),
    "obj-mesh": dict(spp=64, k=32, deps=_MESHES),
    "transforms": dict(spp=64, k=32),
    "flip-normals": dict(spp=64, k=32),
    "clip-planes": dict(spp=64, k=32),
    "films-rgba": dict(spp=64, k=32, deps=_FILM_STAGE),
    "films-xyz": dict(spp=64, k=32, deps=_FILM_STAGE),
    "films-xyza": dict(spp=64, k=32, deps=_FILM_STAGE),
    "films-luminance": dict(spp=64, k=32, deps=_FILM_STAGE),
    "films-luminance-alpha": dict(spp=64, k=32, deps=_FILM_STAGE),
    "fov-y": dict(spp=64, k=32, deps=_FOV_STAGE),
    "fov-diagonal": dict(spp=64, k=32, deps=_FOV_STAGE),
    "fov-smaller": dict(spp=64, k=32, deps=_FOV_STAGE),
    "fov-larger": dict(spp=64, k=32, deps=_FOV_STAGE),
    "focal-length": dict(spp=64, k=32, deps=_FOV_STAGE),
    "direct": dict(spp=64, k=32),
    "direct-delta-samples": dict(spp=64, k=32),
    "ptracer": dict(spp=64, k=32),
    "ply-mesh": dict(spp=64, k=32, deps=_PLY_MESHES),
    "serialized-mesh": dict(spp=64, k=32, deps=_SERIALIZED_MESHES),
    "cylinder": dict(spp=64, k=32),
    "instance": dict(spp=64, k=32, deps=_MESHES),
    "orthographic": dict(spp=64, k=32),
    "thinlens": dict(spp=64, k=32),
    "camera-offset": dict(spp=64, k=32, deps=_FOV_STAGE),
    "film-crop": dict(spp=64, k=32, deps=_FOV_STAGE),
    "rfilter-lanczos": dict(spp=64, k=32, deps=_FOV_STAGE),
    "rfilter-catmullrom": dict(spp=64, k=32, deps=_FOV_STAGE),
    "spot-in-shape": dict(spp=64, k=32),
    "moment": dict(spp=64, k=32),
    "aov": dict(spp=64, k=32, deps=["scenes/golden/meshes/icosahedron.obj"]),
    "specfilm": dict(spp=64, k=32),
    "sensor-srf": dict(spp=64, k=32),
    "legacy-upgrade": dict(spp=64, k=32, deps=["scenes/golden/textures/asym.png"]),
    "sampler-stratified": dict(spp=64, k=32),
    "sampler-multijitter": dict(spp=64, k=32),
    "sampler-orthogonal": dict(spp=49, k=32),
    # Mitsuba 3.9.1's own ldsampler is biased on this scene (image mean −0.9% against its
    # independent, stratified, multijitter and orthogonal samplers: its dimensions share one
    # scramble and correlate), so the expected image comes from its independent sampler.
    "sampler-ldsampler": dict(spp=64, k=32, mitsuba_sampler="independent"),
    "spot-light": dict(spp=64, k=32),
    "directional-light": dict(spp=64, k=32),
    "envmap": dict(spp=64, k=32, deps=_SKY),
    "envmap-rotated": dict(spp=64, k=32, deps=_SKY),
    "textures-diffuse": dict(
        spp=64,
        k=32,
        deps=[
            "scenes/golden/textures/asym.png",
            "scenes/golden/textures/grey6x4.png",
            "scenes/golden/textures/linear4x4.exr",
            "scenes/golden/meshes/icosahedron.obj",
        ],
    ),
    "mask": dict(spp=64, k=32, deps=["scenes/golden/textures/opacity.png"]),
    "bump-normal": dict(
        spp=64,
        k=32,
        deps=["scenes/golden/textures/height.png", "scenes/golden/textures/normals.png"],
    ),
    "projector": dict(spp=64, k=32),
    "rough-conductor": dict(spp=64, k=32),
    "rough-dielectric": dict(spp=64, k=32),
    "thin-dielectric": dict(spp=64, k=32),
    "plastic": dict(spp=64, k=32),
    "rough-plastic": dict(spp=64, k=32),
    "principled": dict(spp=64, k=32),
    "principledthin": dict(spp=64, k=32),
    "blendbsdf": dict(spp=64, k=32),
    "mesh-attribute": dict(
        spp=64,
        k=32,
        deps=["scenes/golden/meshes/attributes.ply", "scenes/golden/meshes/icosphere.ply"],
    ),
    "spot-textured": dict(spp=64, k=32, deps=["scenes/golden/textures/asym.png"]),
    "projector-textured": dict(spp=64, k=32, deps=["scenes/golden/textures/asym.png"]),
    "area-textured": dict(
        spp=64,
        k=32,
        deps=[
            "scenes/golden/textures/asym.png",
            "scenes/golden/textures/grey6x4.png",
            "scenes/golden/meshes/icosahedron.obj",
        ],
    ),
    "sdfgrid": dict(spp=64, k=32, deps=["scenes/golden/volumes/sdf-shapes.vol"]),
    "curves-linear": dict(
        spp=64,
        k=32,
        deps=["scenes/golden/curves/strands.txt", "scenes/golden/curves/zigzag.txt"],
    ),
    "curves-bspline": dict(
        spp=64,
        k=32,
        deps=["scenes/golden/curves/hook.txt", "scenes/golden/curves/strands.txt"],
    ),
    "ellipsoids": dict(
        spp=64,
        k=32,
        deps=["scenes/golden/ellipsoids/blobs.ply", "scenes/golden/ellipsoids/ring.ply"],
    ),
    "hair": dict(spp=64, k=32, deps=["scenes/golden/hair/fibres.txt"]),
    "textured-plastic": dict(spp=64, k=32, deps=["scenes/golden/textures/asym.png"]),
    "textured-conductor": dict(
        spp=64,
        k=32,
        deps=["scenes/golden/textures/asym.png", "scenes/golden/textures/grey6x4.png"],
    ),
    "textured-dielectric-emitter": dict(
        spp=64,
        k=32,
        deps=["scenes/golden/textures/asym.png", "scenes/golden/textures/grey6x4.png"],
    ),
    # Participating media (volpath, volpathmis): 16 spp per sub-render, media are slow
    "media-phases": dict(spp=16, k=32),
    "media-camera": dict(spp=16, k=32),
    "media-glass": dict(spp=16, k=32),
    "media-grid": dict(
        spp=16,
        k=32,
        deps=["scenes/golden/volumes/density.vol", "scenes/golden/volumes/albedo-rgb.vol"],
    ),
    "merge": dict(spp=64, k=32, deps=_BRIGHT_BOX),
    "pplastic": dict(spp=64, k=32, deps=_BRIGHT_BOX),
    # Mitsuba's differentiable integrators exist only in its JIT variants
    "integrator-prb": dict(spp=64, k=32, variant="llvm_ad_spectral", deps=_BRIGHT_BOX),
    "integrator-prb-basic": dict(spp=64, k=32, variant="llvm_ad_spectral", deps=_BRIGHT_BOX),
    "integrator-prb-projective": dict(spp=64, k=32, variant="llvm_ad_spectral", deps=_BRIGHT_BOX),
    "integrator-direct-projective": dict(spp=64, k=32, variant="llvm_ad_spectral", deps=_BRIGHT_BOX),
    "integrator-prbvolpath": dict(spp=16, k=32, variant="llvm_ad_spectral", deps=_BRIGHT_BOX),
    # The `volume` texture: grids read at surface points
    "texture-volume": dict(
        spp=64,
        k=32,
        deps=["scenes/golden/volumes/density.vol", "scenes/golden/volumes/albedo-rgb.vol"],
    ),
    # Sensors: the meters record one pixel (many samples, cheap); batch lays out three cameras
    "sensor-radiancemeter": dict(spp=8192, k=32),
    "sensor-irradiancemeter": dict(spp=8192, k=32),
    "sensor-distant": dict(spp=8192, k=32),
    "sensor-distant-sphere": dict(spp=8192, k=32),
    "sensor-batch": dict(spp=64, k=32),
    "integrator-depth": dict(spp=64, k=32),
    "emitter-directionalarea": dict(spp=64, k=32),
    # Polarized: `stokes` integrator, R,G,B then S0.R .. S3.B (Mitsuba's AOV order)
    "polarized-brewster": dict(spp=64, k=32, variant="scalar_spectral_polarized"),
    "polarized-crossed": dict(spp=64, k=32, variant="scalar_spectral_polarized"),
    "polarized-circular": dict(spp=64, k=32, variant="scalar_spectral_polarized"),
    "polarized-metal": dict(spp=64, k=32, variant="scalar_spectral_polarized"),
    "polarized-shapes": dict(
        spp=64, k=32, variant="scalar_spectral_polarized", deps=["scenes/golden/meshes/icosahedron.obj"]
    ),
    "instance-mirrored": dict(
        spp=64,
        k=32,
        deps=[
            "scenes/golden/meshes/icosahedron.obj",
            "scenes/golden/meshes/icosphere.obj",
            "scenes/golden/meshes/icosphere.ply",
        ],
    ),
    "spectrum-refs": dict(spp=64, k=32),
    "obj-partial-uv": dict(spp=64, k=32, deps=["scenes/golden/meshes/partly-textured.obj"]),
    "instance-mirrored-primitives": dict(
        spp=64,
        k=32,
        deps=[
            "scenes/golden/volumes/sdf-shapes.vol",
            "scenes/golden/ellipsoids/ring.ply",
            "scenes/golden/curves/hook.txt",
        ],
    ),
}
for _n, _c in GOLDEN.items():
    _c.setdefault("file", f"{GOLDEN_DIR}/{_n}.xml")
    SCENES[_n] = _c

# Mitsuba Bitmap pixel formats <-> hdrfilm `pixel_format` strings and EXR channel names
PIXEL_FORMATS = {
    "RGB": ("rgb", ["R", "G", "B"]),
    "RGBA": ("rgba", ["R", "G", "B", "A"]),
    "XYZ": ("xyz", ["X", "Y", "Z"]),
    "XYZA": ("xyza", ["X", "Y", "Z", "A"]),
    "Y": ("luminance", ["Y"]),
    "YA": ("luminance_alpha", ["Y", "A"]),
    # the `stokes` integrator on an rgb film: the film's R,G,B and 12 Stokes AOVs
    "MultiChannel": ("rgb", ["R", "G", "B"] + [f"S{i}.{c}" for i in range(4) for c in "RGB"]),
}
# Mitsuba's linear XYZ -> sRGB matrix (used only to derive `image_mean_rgb` of xyz films)
XYZ_TO_SRGB = [
    [3.240479, -1.537150, -0.498535],
    [-0.969256, 1.875991, 0.041556],
    [0.055648, -0.204043, 1.057311],
]

MEAN_SEED0 = 0
HI_SEED0 = 1000
CHECK_SEED0 = 100000

# relMSE of a single 64-spp render (the seed-MEAN_SEED0 sub-render of mean.exr) vs hi.exr
RELMSE_SCENE = "cornell-box"
RELMSE_SPP = 64


# --------------------------------------------------------------------------------------
# interpreter bootstrap
# --------------------------------------------------------------------------------------
def venv_python():
    if os.name == "nt":
        return VENV / "Scripts" / "python.exe"
    return VENV / "bin" / "python"


def bootstrap():
    if os.environ.get("SPEKTRAL_REF_PYTHON_OK") == "1":
        return
    py = venv_python()
    if Path(sys.prefix).resolve() == VENV.resolve():
        return
    if not py.exists():
        print(f"[render.py] creating {VENV}", file=sys.stderr)
        venv.create(VENV, with_pip=True)
    probe = subprocess.run([str(py), "-c", "import mitsuba, numpy"], capture_output=True)
    if probe.returncode != 0:
        print(f"[render.py] installing {MITSUBA_PIN} {NUMPY_PIN} into {VENV}", file=sys.stderr)
        subprocess.check_call([str(py), "-m", "pip", "install", "--upgrade", "pip"])
        subprocess.check_call([str(py), "-m", "pip", "install", MITSUBA_PIN, NUMPY_PIN])
    os.execv(str(py), [str(py), str(Path(__file__).resolve())] + sys.argv[1:])


# --------------------------------------------------------------------------------------
# helpers
# --------------------------------------------------------------------------------------
def sha256(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def scene_file(name):
    """Repository-relative path of scene NAME's XML file."""
    return SCENES[name].get("file", f"scenes/{name}.xml")


def pixel_format_key(bitmap):
    return str(bitmap.pixel_format()).split(".")[-1]


def write_exr(mi, np, path, arr, pf_key="RGB"):
    """Write a float32 EXR whose channels are those of Mitsuba pixel format `pf_key`."""
    arr = np.ascontiguousarray(arr, dtype=np.float32)
    if pf_key == "MultiChannel" or pf_key.startswith(("Moment:", "Aov:", "Spec:")):
        bmp = mi.Bitmap(arr, mi.Bitmap.PixelFormat.MultiChannel, PIXEL_FORMATS[pf_key][1])
    else:
        bmp = mi.Bitmap(arr, getattr(mi.Bitmap.PixelFormat, pf_key))
    bmp.write(str(path))


def read_exr(mi, np, path):
    a = np.array(mi.Bitmap(str(path)), dtype=np.float64)
    return a[..., None] if a.ndim == 2 else a


def exr_pixel_format(mi, path):
    """(Mitsuba pixel format key, channel names) of an EXR file on disk."""
    bmp = mi.Bitmap(str(path))
    return pixel_format_key(bmp), [bmp.struct_()[i].name for i in range(bmp.channel_count())]


def moment_channels(names):
    """The nested integrator's name if `names` are an rgb film's under the `moment`
    integrator (R, G, B, {name}.X/Y/Z, m2_{name}.X/Y/Z), else None."""
    if len(names) != 9 or names[:3] != ["R", "G", "B"] or not names[3].endswith(".X"):
        return None
    n = names[3][:-2]
    expected = ["R", "G", "B"] + [f"{p}.{c}" for p in (n, "m2_" + n) for c in "XYZ"]
    return n if names == expected else None


def render_stack(mi, np, scene_path, spp, seeds, label):
    """Render one sub-image per seed.

    Returns (stack [K,H,W,C] float64, seconds of rendering, Mitsuba pixel format key of the
    film, e.g. "RGB" or "XYZA"). The channels are those of the film's developed image, which
    are also the channels Mitsuba writes to its EXR (checked against film.bitmap())."""
    scene = mi.load_file(str(scene_path), spp=spp)
    # The `aov` integrator's render() returns its nested integrators' separate renders and
    # the AOVs; what Mitsuba writes to the EXR is the film of its last pass (the film's
    # channels, then {name}.R/G/B/A per nested integrator, then the AOVs).
    aov = str(scene.integrator()).startswith("AOVIntegrator")
    # A `specfilm`'s channels are its bands, in the order written.
    spectral_film = str(scene.sensors()[0].film()).startswith("SpecFilm")
    imgs = []
    t_render = 0.0
    pf_key = None
    for i, s in enumerate(seeds):
        t0 = time.perf_counter()
        img = mi.render(scene, seed=int(s), spp=spp)
        if aov or spectral_film:
            img = scene.sensors()[0].film().bitmap()
        a = np.array(img, dtype=np.float64)
        t_render += time.perf_counter() - t0
        if pf_key is None:
            bmp = scene.sensors()[0].film().bitmap()
            pf_key = pixel_format_key(bmp)
            if pf_key not in PIXEL_FORMATS:
                raise SystemExit(f"{scene_path}: unsupported film pixel format {pf_key}")
            names = [bmp.struct_()[j].name for j in range(bmp.channel_count())]
            moment = moment_channels(names)
            if pf_key == "MultiChannel" and moment:
                # the `moment` integrator on an rgb film: R,G,B, {name}.X..Z, m2_{name}.X..Z
                pf_key = "Moment:" + moment
                PIXEL_FORMATS[pf_key] = ("rgb", names)
            elif pf_key == "MultiChannel" and (aov or spectral_film):
                pf_key = ("Aov:" if aov else "Spec:") + ",".join(names)
                PIXEL_FORMATS[pf_key] = ("rgb" if aov else "spectral", names)
            if names != PIXEL_FORMATS[pf_key][1]:
                raise SystemExit(f"{scene_path}: film channels {names}, expected {PIXEL_FORMATS[pf_key][1]}")
        if a.ndim == 2:
            a = a[..., None]
        if a.ndim != 3 or a.shape[2] != len(PIXEL_FORMATS[pf_key][1]):
            raise SystemExit(f"{scene_path}: film {pf_key} developed an image of shape {a.shape}")
        if not np.all(np.isfinite(a)):
            raise SystemExit(f"{scene_path}: seed {s} rendered {int(np.sum(~np.isfinite(a)))} non-finite values")
        imgs.append(a)
        print(f"  {label}: seed {s} ({i + 1}/{len(seeds)}) {t_render:.1f}s", file=sys.stderr, end="\r")
    print(file=sys.stderr)
    return np.stack(imgs), t_render, pf_key


def mean_and_var_of_mean(np, stack):
    k = stack.shape[0]
    mean = stack.mean(axis=0)
    var = stack.var(axis=0, ddof=1) / k
    return mean, var


def relmse(np, a, b):
    return float(np.mean((a - b) ** 2 / (b ** 2 + 0.01)))


def image_means(np, stack):
    return stack.mean(axis=(1, 2))  # [K,C]


def rgb_image_means(np, means_k, pf_key):
    """Per-sub-render RGB image means [K,3] for films with colour channels, else None.
    rgb/rgba: the R,G,B channels; xyz/xyza: linear sRGB (XYZ_TO_SRGB) of the X,Y,Z means
    (exact, the map is linear); luminance(_alpha): None (no colour)."""
    if pf_key in ("RGB", "RGBA", "MultiChannel"):
        return means_k[:, :3]
    if pf_key in ("XYZ", "XYZA"):
        return means_k[:, :3] @ np.array(XYZ_TO_SRGB).T
    return None


def mean_stats(np, means_k, pf_key):
    """Image-mean statistics of one stack: generic per-channel and (where defined) RGB."""
    k = means_k.shape[0]
    d = {
        "image_mean": means_k.mean(axis=0).tolist(),
        "image_mean_stderr": (means_k.std(axis=0, ddof=1) / np.sqrt(k)).tolist(),
        "subrender_image_means": means_k.tolist(),
    }
    rgb = rgb_image_means(np, means_k, pf_key)
    if rgb is None:
        d["image_mean_rgb"] = None
        d["image_mean_stderr_rgb"] = None
        d["image_mean_rgb_note"] = "no colour channels; use image_mean (order of `channels`)"
    else:
        d["image_mean_rgb"] = rgb.mean(axis=0).tolist()
        d["image_mean_stderr_rgb"] = (rgb.std(axis=0, ddof=1) / np.sqrt(k)).tolist()
        d["subrender_image_means_rgb"] = rgb.tolist()
        if pf_key in ("XYZ", "XYZA"):
            d["image_mean_rgb_note"] = "derived: linear sRGB (XYZ_TO_SRGB in render.py) of the X,Y,Z image means"
    return d


def dependency_hashes(name):
    return {d: sha256(REPO / d) for d in SCENES[name].get("deps", [])}


def annotate_existing(mi, manifest):
    """Add `pixel_format` / `channels` (read from the EXR on disk) and the generic per-channel
    image-mean keys to manifest entries rendered before those keys existed. Values already
    present are left untouched; no image is re-rendered or rewritten."""
    for name, entry in manifest.get("scenes", {}).items():
        mean_path = REPO / "reference" / name / "mean.exr"
        if "channels" not in entry and mean_path.exists():
            pf_key, chans = exr_pixel_format(mi, mean_path)
            entry["pixel_format"] = PIXEL_FORMATS[pf_key][0]
            entry["channels"] = chans
        for which in ("mean", "hi"):
            st = entry.get(which)
            if st and "image_mean" not in st and entry.get("channels") == ["R", "G", "B"]:
                st["image_mean"] = st["image_mean_rgb"]
                st["image_mean_stderr"] = st["image_mean_stderr_rgb"]
        if name in SCENES and "dependencies" not in entry:
            entry["dependencies"] = dependency_hashes(name)


def load_manifest():
    p = HERE / "manifest.json"
    if p.exists():
        return json.loads(p.read_text())
    return {}


# --------------------------------------------------------------------------------------
# reference mode
# --------------------------------------------------------------------------------------
def render_reference(mi, np, names):
    manifest = load_manifest()
    manifest.update(
        {
            "generator": "reference/render.py",
            "mitsuba_version": mi.__version__,
            "variant": VARIANT,
            "numpy_version": np.__version__,
            "python_version": platform.python_version(),
            "platform": platform.platform(),
            "variance_definition": "var.exr = sample variance (ddof=1) across K sub-renders / K "
            "(variance of the mean image)",
            "relmse_definition": "mean((a-b)^2/(b^2+0.01)) over all pixels and channels",
            "image_mean_definition": "image_mean[c] = mean over pixels of channel c (order of "
            "`channels`); image_mean_stderr = std (ddof=1) of the K sub-render image means / sqrt(K)",
        }
    )
    scenes = manifest.setdefault("scenes", {})
    annotate_existing(mi, manifest)
    t_all = 0.0
    for name in names:
        cfg = SCENES[name]
        rel = scene_file(name)
        scene_path = REPO / rel
        out = HERE / name
        out.mkdir(parents=True, exist_ok=True)
        print(f"[render.py] {name}", file=sys.stderr)
        mi.set_variant(cfg.get("variant", VARIANT))

        seeds = list(range(MEAN_SEED0, MEAN_SEED0 + cfg["k"]))
        render_path = scene_path
        if "mitsuba_sampler" in cfg:
            # Beside the scene, so that its relative paths still resolve.
            text = re.sub(r'<sampler type="\w+">', f'<sampler type="{cfg["mitsuba_sampler"]}">',
                          scene_path.read_text())
            render_path = scene_path.with_name(f".{name}.mitsuba-sampler.xml")
            render_path.write_text(text)
        try:
            stack, t_mean, pf_key = render_stack(mi, np, render_path, cfg["spp"], seeds, "mean")
        finally:
            if render_path != scene_path:
                render_path.unlink()
        t_all += t_mean
        mean, var = mean_and_var_of_mean(np, stack)
        means_k = image_means(np, stack)
        first = stack[0]
        del stack

        outputs = [("mean.exr", mean), ("var.exr", var)]
        has_hi = "hi_spp" in cfg
        if has_hi:
            hi_seeds = list(range(HI_SEED0, HI_SEED0 + cfg["hi_k"]))
            hstack, t_hi, _ = render_stack(mi, np, scene_path, cfg["hi_spp"], hi_seeds, "hi")
            t_all += t_hi
            hi, hi_var = mean_and_var_of_mean(np, hstack)
            hi_means_k = image_means(np, hstack)
            del hstack
            outputs += [("hi.exr", hi), ("hi_var.exr", hi_var)]

        files = {}
        for fname, arr in outputs:
            write_exr(mi, np, out / fname, arr, pf_key)
            files[fname] = sha256(out / fname)
        _, on_disk = exr_pixel_format(mi, out / "mean.exr")
        # The film's channel order (the order of every per-channel list below); an EXR keeps
        # channels by name, and reads extra ones back sorted (a moment's m2_… first).
        written = PIXEL_FORMATS[pf_key][1]
        if sorted(on_disk) != sorted(written):
            raise SystemExit(f"{scene_path}: wrote channels {on_disk}, expected {written}")

        h, w, _ = mean.shape
        entry = {
            "variant": cfg.get("variant", VARIANT),
            **({"mitsuba_sampler": cfg["mitsuba_sampler"]} if "mitsuba_sampler" in cfg else {}),
            "scene_file": rel,
            "scene_sha256": sha256(scene_path),
            "dependencies": dependency_hashes(name),
            "width": w,
            "height": h,
            "pixel_format": PIXEL_FORMATS[pf_key][0],
            "channels": written,
            "mean": {
                "spp_per_subrender": cfg["spp"],
                "k": cfg["k"],
                "seeds": seeds,
                "total_spp": cfg["spp"] * cfg["k"],
                "render_seconds": round(t_mean, 2),
                **mean_stats(np, means_k, pf_key),
            },
        }
        if has_hi:
            entry["hi"] = {
                "spp_per_subrender": cfg["hi_spp"],
                "k": cfg["hi_k"],
                "seeds": hi_seeds,
                "total_spp": cfg["hi_spp"] * cfg["hi_k"],
                "render_seconds": round(t_hi, 2),
                **mean_stats(np, hi_means_k, pf_key),
            }
        entry["files"] = {f"reference/{name}/{k}": v for k, v in files.items()}
        if has_hi and name == RELMSE_SCENE and cfg["spp"] == RELMSE_SPP:
            entry["relmse_64spp_vs_hi"] = relmse(np, first, hi)
            entry["relmse_64spp_vs_hi_note"] = (
                f"single {RELMSE_SPP}-spp render (seed {MEAN_SEED0}) vs hi.exr "
                f"({cfg['hi_spp'] * cfg['hi_k']} spp, disjoint seeds)"
            )
            entry["relmse_mean_vs_hi"] = relmse(np, mean, hi)
        scenes[name] = entry
        print(f"  {written} image mean {entry['mean']['image_mean']}", file=sys.stderr)
        # write after every scene so an interrupted run keeps what it finished
        (HERE / "manifest.json").write_text(json.dumps(manifest, indent=1) + "\n")

    (HERE / "manifest.json").write_text(json.dumps(manifest, indent=1) + "\n")
    print(f"[render.py] wrote {HERE / 'manifest.json'} ({len(names)} scenes, {t_all:.1f}s rendering)",
          file=sys.stderr)


def refresh_manifest(mi):
    manifest = load_manifest()
    annotate_existing(mi, manifest)
    (HERE / "manifest.json").write_text(json.dumps(manifest, indent=1) + "\n")
    print(f"[render.py] wrote {HERE / 'manifest.json'}", file=sys.stderr)


# --------------------------------------------------------------------------------------
# check mode
# --------------------------------------------------------------------------------------
def betainc_reg(np, a, b, x, iters=300):
    """Regularised incomplete beta I_x(a, b), vectorised over x (and a), Lentz continued fraction."""
    from math import lgamma

    x = np.asarray(x, dtype=np.float64)
    a = np.broadcast_to(np.asarray(a, dtype=np.float64), x.shape)
    lg = np.vectorize(lgamma)
    swap = x > (a + 1.0) / (a + b + 2.0)
    aa = np.where(swap, b, a)
    bb = np.where(swap, a, b)
    xx = np.where(swap, 1.0 - x, x)
    xx = np.clip(xx, 1e-300, 1.0)
    lbeta = lg(aa) + lg(bb) - lg(aa + bb)
    front = np.exp(aa * np.log(xx) + bb * np.log1p(-np.minimum(xx, 1 - 1e-16)) - lbeta) / aa
    tiny = 1e-300
    c = np.ones_like(xx)
    d = 1.0 - (aa + bb) * xx / (aa + 1.0)
    d = np.where(np.abs(d) < tiny, tiny, d)
    d = 1.0 / d
    f = d.copy()
    for m in range(1, iters):
        for even in (True, False):
            if even:
                num = m * (bb - m) * xx / ((aa + 2 * m - 1) * (aa + 2 * m))
            else:
                num = -(aa + m) * (aa + bb + m) * xx / ((aa + 2 * m) * (aa + 2 * m + 1))
            d = 1.0 + num * d
            d = np.where(np.abs(d) < tiny, tiny, d)
            c = 1.0 + num / c
            c = np.where(np.abs(c) < tiny, tiny, c)
            d = 1.0 / d
            f = f * c * d
        if np.all(np.abs(c * d - 1.0) < 1e-12):
            break
    r = front * f
    return np.where(swap, 1.0 - r, r)


def student_t_sf2(np, t, dof):
    """Two-sided Student-t p-value P(|T| >= |t|) with (per-value) degrees of freedom dof."""
    t = np.asarray(t, dtype=np.float64)
    dof = np.broadcast_to(np.asarray(dof, dtype=np.float64), t.shape)
    x = dof / (dof + t * t)
    return betainc_reg(np, dof / 2.0, 0.5, x)


def check(mi, np, name, spp, k, out_dir, seed0, bias_scale=1.0):
    if name not in SCENES:
        raise SystemExit(f"unknown scene {name!r}; known: {', '.join(SCENES)}")
    scene_path = REPO / scene_file(name)
    out = Path(out_dir) if out_dir else REPO / "target" / "reference-check" / name
    out.mkdir(parents=True, exist_ok=True)
    seeds = list(range(seed0, seed0 + k))
    stack, t, pf_key = render_stack(mi, np, scene_path, spp, seeds, "check")
    if bias_scale != 1.0:
        stack = stack * bias_scale  # test of the test: a deliberately biased render must fail
    mean, var = mean_and_var_of_mean(np, stack)
    means_k = image_means(np, stack)
    write_exr(mi, np, out / "mean.exr", mean, pf_key)
    write_exr(mi, np, out / "var.exr", var, pf_key)
    stats = mean_stats(np, means_k, pf_key)
    result = {
        "scene": name,
        "mitsuba_version": mi.__version__,
        "variant": VARIANT,
        "spp_per_subrender": spp,
        "k": k,
        "seeds": seeds,
        "render_seconds": round(t, 2),
        "bias_scale": bias_scale,
        "scene_sha256": sha256(scene_path),
        "dependencies": dependency_hashes(name),
        "pixel_format": PIXEL_FORMATS[pf_key][0],
        "channels": PIXEL_FORMATS[pf_key][1],
        **stats,
    }
    ok = True
    ref_dir = HERE / name
    man = load_manifest().get("scenes", {}).get(name)
    if (ref_dir / "mean.exr").exists() and man:
        if man["scene_sha256"] != result["scene_sha256"]:
            print(f"WARNING: {scene_file(name)} changed since the reference was rendered", file=sys.stderr)
            result["scene_changed"] = True
        for dep, h in result["dependencies"].items():
            if man.get("dependencies", {}).get(dep, h) != h:
                print(f"WARNING: {dep} changed since the reference was rendered", file=sys.stderr)
                result["scene_changed"] = True
        for which, mfile, vfile in [("mean", "mean.exr", "var.exr"), ("hi", "hi.exr", "hi_var.exr")]:
            if which not in man or not (ref_dir / mfile).exists():
                continue
            ref = read_exr(mi, np, ref_dir / mfile)
            rvar = read_exr(mi, np, ref_dir / vfile)
            if ref.shape != mean.shape:
                raise SystemExit(f"{name}: reference {mfile} has shape {ref.shape}, render {mean.shape}")
            denom = np.sqrt(np.maximum(var + rvar, 1e-20))
            z = (mean - ref) / denom
            n = z.size
            alpha = 1.0 - 0.99 ** (1.0 / n)
            # Welch-Satterthwaite degrees of freedom for the sum of two variance estimates
            kr = man[which]["k"]
            vv = np.maximum(var, 1e-30) ** 2 / (k - 1) + np.maximum(rvar, 1e-30) ** 2 / (kr - 1)
            dof = np.clip((var + rvar) ** 2 / np.maximum(vv, 1e-300), 1.0, 1e6)
            p = student_t_sf2(np, z, dof)
            frac = float(np.mean(p <= alpha))
            # per-channel image means (older manifest entries only have the RGB keys)
            ref_means = np.array(man[which].get("image_mean", man[which]["image_mean_rgb"]))
            ref_se = np.array(man[which].get("image_mean_stderr", man[which]["image_mean_stderr_rgb"]))
            cur_se = np.array(result["image_mean_stderr"])
            se = np.sqrt(cur_se ** 2 + ref_se ** 2)
            dmean = mean.mean(axis=(0, 1)) - ref_means
            # 4 SE for K large; with a small K the SE itself is uncertain, so use the same
            # two-sided level (p = 6.3e-5) on a Student t with Welch-Satterthwaite dof.
            # A channel that is identically constant in both (e.g. alpha of a scene that covers
            # the whole frame) has se = 0: it passes only if the means agree exactly.
            s2c = cur_se ** 2
            s2r = ref_se ** 2
            mdof = (s2c + s2r) ** 2 / np.maximum(s2c ** 2 / (k - 1) + s2r ** 2 / (kr - 1), 1e-300)
            zero = se <= 0
            zse = np.where(zero, 0.0, dmean / np.where(zero, 1.0, se))
            mp = np.where(zero, np.where(np.abs(dmean) <= 1e-6, 1.0, 0.0),
                          student_t_sf2(np, zse, np.maximum(mdof, 1.0)))
            mean_ok = bool(np.all(mp > 6.334e-5))
            value_ok = frac <= 0.0025
            ok = ok and mean_ok and value_ok
            result[f"vs_{which}"] = {
                "note": "per-value t test, Welch-Satterthwaite dof, Sidak alpha over C*W*H values",
                "channels": result["channels"],
                "sidak_alpha": alpha,
                "fraction_p_le_alpha": frac,
                "per_value_pass": value_ok,
                "image_mean_diff": dmean.tolist(),
                "image_mean_diff_in_se": zse.tolist(),
                "image_mean_welch_dof": mdof.tolist(),
                "image_mean_p_two_sided": mp.tolist(),
                "image_mean_pass": mean_ok,
                "relmse": relmse(np, mean, ref),
            }
            if result["channels"] == ["R", "G", "B"]:
                # key names of the original RGB-only check output
                result[f"vs_{which}"]["image_mean_diff_rgb"] = dmean.tolist()
    else:
        result["note"] = "no committed reference found; nothing compared"
    result["pass"] = ok
    (out / "check.json").write_text(json.dumps(result, indent=1) + "\n")
    print(json.dumps({kk: v for kk, v in result.items() if not kk.startswith("subrender")}, indent=1))
    return ok


# --------------------------------------------------------------------------------------
def main():
    import argparse

    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scene", "--only", action="append", dest="scene", metavar="NAME",
                    help="render only this scene (repeatable)")
    ap.add_argument("--golden", action="store_true", help="render only the golden set (scenes/golden/)")
    ap.add_argument("--manifest-only", action="store_true",
                    help="add missing pixel_format/channels/dependencies keys to the manifest, render nothing")
    ap.add_argument("--list", action="store_true", help="list the known scenes and exit")
    ap.add_argument("--check", metavar="SCENE", help="quick low-spp cross-check of SCENE")
    ap.add_argument("--spp", type=int, default=16, help="spp per sub-render for --check")
    ap.add_argument("--k", type=int, default=8, help="number of sub-renders for --check")
    ap.add_argument("--out", help="output folder for --check (default target/reference-check/SCENE)")
    ap.add_argument("--bias-scale", type=float, default=1.0,
                    help="multiply the --check render by this factor (test of the test, e.g. 1.02)")
    ap.add_argument("--seed0", type=int, default=CHECK_SEED0, help="first seed for --check")
    args = ap.parse_args()

    if args.list:
        for n, c in SCENES.items():
            print(f"{n:24s} {scene_file(n):44s} spp {c['spp']} k {c['k']}" +
                  (f" hi_spp {c['hi_spp']} hi_k {c['hi_k']}" if "hi_spp" in c else ""))
        return

    bootstrap()
    import mitsuba as mi
    import numpy as np

    mi.set_variant(VARIANT)
    if args.check:
        sys.exit(0 if check(mi, np, args.check, args.spp, args.k, args.out, args.seed0, args.bias_scale) else 1)
    if args.manifest_only:
        refresh_manifest(mi)
        return
    names = args.scene or (list(GOLDEN) if args.golden else list(SCENES))
    for n in names:
        if n not in SCENES:
            raise SystemExit(f"unknown scene {n!r}; known: {', '.join(SCENES)}")
    render_reference(mi, np, names)


if __name__ == "__main__":
    main()
