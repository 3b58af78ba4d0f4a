# The native module behind spektral (see spektral/__init__.pyi for the public API).
from typing import Any, Dict, List, Optional, Tuple

Developed = Tuple[bytes, int, int, List[str], Optional[bytes]]

__version__: str

class SpektralError(Exception):
    message: str
    file: Optional[str]
    line: Optional[int]
    column: Optional[int]
    hint: Optional[str]

class Scene:
    width: int
    height: int
    spp: int
    seed: int
    hash: str
    def info(self) -> str: ...

class Glass:
    name: str
    nd: float
    vd: float
    def n(self, wavelength_nm: float) -> float: ...

def load_file(path: str, params: Optional[Dict[str, str]] = ...) -> Scene: ...
def load_string(xml: str, params: Optional[Dict[str, str]] = ...) -> Scene: ...
def render(scene: Scene, spp: Optional[int] = ..., seed: Optional[int] = ...,
           threads: Optional[int] = ..., batches: Optional[int] = ...,
           variance: bool = ...) -> Developed: ...
def render_part(scene: Scene, path: str, index: int, count: int, spp: Optional[int] = ...,
                seed: Optional[int] = ..., threads: Optional[int] = ...,
                batches: Optional[int] = ...) -> str: ...
def merge(paths: List[str], variance: bool = ...) -> Developed: ...
def write(path: str, data: bytes, height: int, width: int, names: List[str]) -> None: ...
def compare(a: str, b: str, var_a: Optional[str] = ..., var_b: Optional[str] = ...) -> Dict[str, Any]: ...
def glass(name: str) -> Glass: ...
def rgb_to_spectrum(rgb: Tuple[float, float, float], wavelengths: List[float],
                    method: str = ...) -> List[float]: ...
