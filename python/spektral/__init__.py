"""spektral from Python: load Mitsuba 3 scenes, render them spectrally into numpy arrays,
compare images, look up glasses and upsample colours (the library, not the CLI).

    import spektral
    scene = spektral.load_file("scenes/cornell-box.xml", spp=64)
    image = spektral.render(scene, seed=1, variance=True)
    image.array.shape, image.channels        # (H, W, 3) float32, ['R', 'G', 'B']
"""

from __future__ import annotations

import os
import tempfile
from dataclasses import dataclass
from typing import Any, Dict, Iterable, List, Optional, Sequence, Union

import numpy as np

from . import _native
from ._native import Glass, Scene, SpektralError

__version__ = _native.__version__
__all__ = [
    "Image", "Scene", "Glass", "SpektralError", "load_file", "load_string", "render",
    "render_part", "merge", "write", "compare", "glass", "rgb_to_spectrum", "__version__",
]


@dataclass
class Image:
    """A rendered image: `array` (H, W, C) float32 in the film's channels `channels`, and
    `variance` (the variance of the per-pixel mean, same shape) when it was asked for."""

    array: np.ndarray
    channels: List[str]
    variance: Optional[np.ndarray] = None

    def __array__(self, dtype=None, copy=None):
        return self.array if dtype is None else self.array.astype(dtype)

    @property
    def shape(self):
        return self.array.shape


def _image(developed) -> Image:
    data, h, w, names, var = developed
    shape = (h, w, len(names))
    array = np.frombuffer(data, dtype="<f4").reshape(shape).astype(np.float32)
    variance = None
    if var is not None:
        variance = np.frombuffer(var, dtype="<f4").reshape(shape).astype(np.float32)
    return Image(array, list(names), variance)


def _params(params: Dict[str, Any]) -> Dict[str, str]:
    return {k: v if isinstance(v, (str, bool)) else repr(v) if isinstance(v, float) else str(v)
            for k, v in params.items()}


def load_file(path: Union[str, os.PathLike], **params: Any) -> Scene:
    """Reads a Mitsuba 3 XML (or POV-Ray) scene; keyword arguments are its parameters, as
    Mitsuba's `-D key=value` (`spp=64`, `res=128`)."""
    return _native.load_file(os.fspath(path), _params(params))


def load_string(xml: str, **params: Any) -> Scene:
    """Reads a Mitsuba 3 XML scene given as a string (includes relative to the current folder)."""
    return _native.load_string(xml, _params(params))


def render(scene: Scene, spp: Optional[int] = None, seed: Optional[int] = None,
           threads: Optional[int] = None, variance: bool = False,
           batches: Optional[int] = None) -> Image:
    """Renders `scene` (spp and seed default to the scene's sampler; threads to all cores).
    The GIL is released while it renders; Ctrl-C stops it between tiles (KeyboardInterrupt).
    The same seed gives the same image on any thread count, and the same bits as
    `spektral render --seed S --spp N`."""
    return _image(_native.render(scene, spp, seed, threads, batches, variance))


def render_part(scene: Scene, path: Union[str, os.PathLike], index: int, count: int,
                spp: Optional[int] = None, seed: Optional[int] = None,
                threads: Optional[int] = None, batches: Optional[int] = None) -> dict:
    """Renders part `index` of `count` (counted from 0) of the render and writes its part
    file, as `spektral render --part index/count` does. Returns a small summary."""
    import json
    return json.loads(_native.render_part(scene, os.fspath(path), index, count, spp, seed,
                                          threads, batches))


def merge(paths: Iterable[Union[str, os.PathLike]], variance: bool = False) -> Image:
    """Merges the part files of one render into its image (bit for bit the single render)."""
    return _image(_native.merge([os.fspath(p) for p in paths], variance))


def _as_array(image: Union[Image, np.ndarray]) -> np.ndarray:
    a = image.array if isinstance(image, Image) else np.asarray(image)
    if a.ndim == 2:
        a = a[:, :, None]
    if a.ndim != 3:
        raise SpektralError(f"an image is an (H, W, C) array, not of shape {a.shape}")
    return np.ascontiguousarray(a, dtype="<f4")


def _default_channels(c: int) -> List[str]:
    return {1: ["Y"], 3: ["R", "G", "B"], 4: ["R", "G", "B", "A"]}.get(
        c, [f"C{i}" for i in range(c)])


def write(path: Union[str, os.PathLike], image: Union[Image, np.ndarray],
          channels: Optional[Sequence[str]] = None) -> None:
    """Writes an image as EXR (float32, its channel names) or PNG (the first three channels
    as linear sRGB, encoded to sRGB). Replaces `path` only when the write succeeded."""
    a = _as_array(image)
    names = list(channels or (image.channels if isinstance(image, Image) else
                              _default_channels(a.shape[2])))
    if len(names) != a.shape[2]:
        raise SpektralError(f"{len(names)} channel names for {a.shape[2]} channels")
    _native.write(os.fspath(path), a.tobytes(), a.shape[0], a.shape[1], names)


def compare(a: Union[Image, np.ndarray, str, os.PathLike],
            b: Union[Image, np.ndarray, str, os.PathLike],
            var_a: Union[np.ndarray, str, os.PathLike, None] = None,
            var_b: Union[np.ndarray, str, os.PathLike, None] = None) -> dict:
    """The numbers `spektral compare` prints: relMSE, and per channel the means, bias, MAE
    and relMSE; with both variances, the per-value test (Šidák α, rejected, passed).
    Images are arrays (or Images, whose variance is used when var_a/var_b are not given)
    or EXR paths."""
    if isinstance(a, Image) and var_a is None and var_b is None and isinstance(b, Image):
        var_a, var_b = a.variance, b.variance
    with tempfile.TemporaryDirectory(prefix="spektral-compare-") as tmp:
        def path(x, name, like=None):
            if x is None:
                return None
            if isinstance(x, (str, os.PathLike)):
                return os.fspath(x)
            p = os.path.join(tmp, name + ".exr")
            names = like.channels if isinstance(like, Image) else None
            write(p, x, names)
            return p
        return _native.compare(path(a, "a", a), path(b, "b", b), path(var_a, "va", a),
                               path(var_b, "vb", b))


def glass(name: str) -> Glass:
    """A glass of the built-in Schott catalogue: `glass("N-BK7").n(587.6)`."""
    return _native.glass(name)


def rgb_to_spectrum(rgb: Sequence[float], wavelengths: Union[Sequence[float], np.ndarray, None] = None,
                    method: str = "jakob-hanika") -> np.ndarray:
    """The reflectance spectrum of a linear sRGB colour (Jakob–Hanika as Mitsuba, or Smits),
    sampled at `wavelengths` in nm (default 360, 361, …, 830)."""
    wl = np.arange(360.0, 831.0) if wavelengths is None else np.asarray(wavelengths, dtype=float)
    r, g, b = (float(v) for v in rgb)
    return np.asarray(_native.rgb_to_spectrum((r, g, b), [float(x) for x in wl.ravel()], method),
                      dtype=np.float32).reshape(wl.shape)
