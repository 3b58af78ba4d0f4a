"""Writes the grid volumes of the golden media scenes (scenes/golden/volumes/), in
Mitsuba's .vol format (version 3, float32): a 1-channel density (a soft blob with a hole,
8x6x5 voxels, anisotropic on purpose) and a 3-channel RGB albedo (4x4x4). Deterministic:
no randomness, so re-running gives the same bytes."""

import math
import struct
from pathlib import Path

OUT = Path(__file__).resolve().parent.parent / "scenes" / "golden" / "volumes"


def write_vol(path, dims, channels, values, bbox=((0, 0, 0), (1, 1, 1))):
    nx, ny, nz = dims
    assert len(values) == nx * ny * nz * channels
    with open(path, "wb") as f:
        f.write(b"VOL" + bytes([3]))
        f.write(struct.pack("<iiiii", 1, nx, ny, nz, channels))
        f.write(struct.pack("<6f", *bbox[0], *bbox[1]))
        f.write(struct.pack(f"<{len(values)}f", *values))


def density():
    dims = (8, 6, 5)
    vals = []
    for z in range(dims[2]):
        for y in range(dims[1]):
            for x in range(dims[0]):
                p = [(x + 0.5) / dims[0], (y + 0.5) / dims[1], (z + 0.5) / dims[2]]
                r = math.sqrt(sum((c - 0.5) ** 2 for c in p))
                v = max(0.0, 1.0 - 2.0 * r) * 4.0
                if x == 5 and y == 3:
                    v = 0.0  # a hole: a voxel of zero density
                vals.append(v)
    return dims, vals


def albedo():
    dims = (4, 4, 4)
    vals = []
    for z in range(4):
        for y in range(4):
            for x in range(4):
                vals += [0.3 + 0.2 * x, 0.95 - 0.15 * y, 0.4 + 0.15 * z]
    return dims, vals


if __name__ == "__main__":
    OUT.mkdir(parents=True, exist_ok=True)
    d, v = density()
    write_vol(OUT / "density.vol", d, 1, v, bbox=((-1, -1, -1), (1, 1, 1)))
    d, v = albedo()
    write_vol(OUT / "albedo-rgb.vol", d, 3, v)
    print("wrote", OUT / "density.vol", OUT / "albedo-rgb.vol")
