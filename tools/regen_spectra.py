#!/usr/bin/env python3
"""Regenerate data/spectra/ (named illuminants, ColorChecker 24 reflectances, Smits 1999
basis) from the PyPI package `colour-science`.

    /work/venv/bin/pip install colour-science
    /work/venv/bin/python tools/regen_spectra.py

If `colour` cannot be imported, the copies in ../shared/data (themselves generated from
colour-science 0.4.7) are used instead, and the README records that.

Outputs (all plain CSV text, embedded by src/spectral/named.rs and smits.rs):
  data/spectra/illuminants.csv      illuminant,nm,value   (every CIE/ISO illuminant, own grid)
  data/spectra/colorchecker24.csv   set,nm,<24 patch names>  (sets: babelcolor, iso17321)
  data/spectra/smits1999_basis.csv  bin_centre_nm,white,cyan,magenta,yellow,red,green,blue
  data/spectra/README.md            provenance and licence
  data/spectra/LICENSE_colour-science.txt
"""

from __future__ import annotations

import csv
import io
import os
import sys
import warnings
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "data" / "spectra"
SHARED = ROOT.parent / "shared" / "data"

PATCHES = [
    "dark skin", "light skin", "blue sky", "foliage", "blue flower", "bluish green",
    "orange", "purplish blue", "moderate red", "purple", "yellow green", "orange yellow",
    "blue", "green", "red", "yellow", "magenta", "cyan",
    "white 9.5 (.05 D)", "neutral 8 (.23 D)", "neutral 6.5 (.44 D)", "neutral 5 (.70 D)",
    "neutral 3.5 (1.05 D)", "black 2 (1.5 D)",
]
SMITS_COLUMNS = ["white", "cyan", "magenta", "yellow", "red", "green", "blue"]

STANDARD_BSD3 = """Copyright 2013 Colour Developers

Redistribution and use in source and binary forms, with or without modification, are permitted provided that the following conditions are met:

1. Redistributions of source code must retain the above copyright notice, this list of conditions and the following disclaimer.

2. Redistributions in binary form must reproduce the above copyright notice, this list of conditions and the following disclaimer in the documentation and/or other materials provided with the distribution.

3. Neither the name of the copyright holder nor the names of its contributors may be used to endorse or promote products derived from this software without specific prior written permission.

THIS SOFTWARE IS PROVIDED BY THE COPYRIGHT HOLDERS AND CONTRIBUTORS "AS IS" AND ANY EXPRESS OR IMPLIED WARRANTIES, INCLUDING, BUT NOT LIMITED TO, THE IMPLIED WARRANTIES OF MERCHANTABILITY AND FITNESS FOR A PARTICULAR PURPOSE ARE DISCLAIMED. IN NO EVENT SHALL THE COPYRIGHT HOLDER OR CONTRIBUTORS BE LIABLE FOR ANY DIRECT, INDIRECT, INCIDENTAL, SPECIAL, EXEMPLARY, OR CONSEQUENTIAL DAMAGES (INCLUDING, BUT NOT LIMITED TO, PROCUREMENT OF SUBSTITUTE GOODS OR SERVICES; LOSS OF USE, DATA, OR PROFITS; OR BUSINESS INTERRUPTION) HOWEVER CAUSED AND ON ANY THEORY OF LIABILITY, WHETHER IN CONTRACT, STRICT LIABILITY, OR TORT (INCLUDING NEGLIGENCE OR OTHERWISE) ARISING IN ANY WAY OUT OF THE USE OF THIS SOFTWARE, EVEN IF ADVISED OF THE POSSIBILITY OF SUCH DAMAGE.
"""


def num(v: float) -> str:
    """10 significant digits (drops float noise such as 21.966749999999998; far beyond the
    f32 the renderer parses), integers without '.0'."""
    v = float(f"{float(v):.10g}")
    if v == int(v) and abs(v) < 1e15:
        return str(int(v))
    return repr(v)


# ---------------------------------------------------------------------------------------
# Sources: colour-science, or the shared copies.


def from_colour():
    warnings.filterwarnings("ignore")
    import colour  # noqa: F401
    from colour import SDS_ILLUMINANTS
    from colour.characterisation import SDS_COLOURCHECKERS
    from colour.recovery import SDS_SMITS1999

    illuminants = []
    for name, sd in SDS_ILLUMINANTS.items():
        illuminants.append((name, list(sd.wavelengths), list(sd.values)))

    checkers = {}
    for key, set_name in [("BabelColor Average", "babelcolor"), ("ISO 17321-1", "iso17321")]:
        sds = SDS_COLOURCHECKERS[key]
        names = list(sds)
        if names != PATCHES:
            raise SystemExit(f"unexpected patch names in {key}: {names}")
        wl = list(sds[names[0]].wavelengths)
        for n in names:
            if list(sds[n].wavelengths) != wl:
                raise SystemExit(f"{key}: patch {n} has its own grid")
        checkers[set_name] = (wl, [list(sds[n].values) for n in names])

    smits_wl = list(SDS_SMITS1999["white"].wavelengths)
    smits = (smits_wl, [list(SDS_SMITS1999[c].values) for c in SMITS_COLUMNS])

    lic = None
    try:
        from importlib.metadata import distribution

        dist = distribution("colour-science")
        version = dist.version
        for f in dist.files or []:
            if Path(str(f)).name.upper().startswith("LICEN"):
                lic = Path(dist.locate_file(f)).read_text(encoding="utf-8")
                break
    except Exception:  # pragma: no cover - metadata missing
        version = colour.__version__
    return "colour-science " + version, illuminants, checkers, smits, lic


def read_csv(path: Path):
    with open(path, newline="", encoding="utf-8") as f:
        return list(csv.reader(f))


def from_shared():
    rows = read_csv(SHARED / "cie" / "illuminants_long.csv")[1:]
    order, data = [], {}
    for name, nm, v in rows:
        if name not in data:
            order.append(name)
            data[name] = ([], [])
        data[name][0].append(float(nm))
        data[name][1].append(float(v))
    illuminants = [(n, data[n][0], data[n][1]) for n in order]

    checkers = {}
    for set_name, fname in [
        ("babelcolor", "colorchecker24_babelcolor_average_380-730_10nm.csv"),
        ("iso17321", "colorchecker24_ohta_iso17321_380-780_5nm.csv"),
    ]:
        rows = read_csv(SHARED / "reflectance" / fname)
        if rows[0][1:] != PATCHES:
            raise SystemExit(f"unexpected patch names in {fname}")
        wl = [float(r[0]) for r in rows[1:]]
        cols = [[float(r[1 + k]) for r in rows[1:]] for k in range(24)]
        checkers[set_name] = (wl, cols)

    rows = read_csv(SHARED / "rgb2spec" / "smits1999_basis_10bins.csv")
    if rows[0][1:] != SMITS_COLUMNS:
        raise SystemExit("unexpected Smits basis columns")
    smits = ([float(r[0]) for r in rows[1:]], [[float(r[1 + k]) for r in rows[1:]] for k in range(7)])
    return "colour-science 0.4.7 (via ../shared/data copies)", illuminants, checkers, smits, None


# ---------------------------------------------------------------------------------------


def main() -> None:
    try:
        source, illuminants, checkers, smits, lic = from_colour()
    except ImportError:
        print("colour-science not importable; using ../shared/data", file=sys.stderr)
        source, illuminants, checkers, smits, lic = from_shared()

    OUT.mkdir(parents=True, exist_ok=True)

    buf = io.StringIO()
    buf.write("illuminant,nm,value\n")
    for name, wl, vals in illuminants:
        if "," in name:
            raise SystemExit(f"illuminant name with a comma: {name}")
        for l, v in zip(wl, vals):
            buf.write(f"{name},{num(l)},{num(v)}\n")
    (OUT / "illuminants.csv").write_text(buf.getvalue(), encoding="utf-8")

    buf = io.StringIO()
    buf.write("set,nm," + ",".join(PATCHES) + "\n")
    for set_name, (wl, cols) in checkers.items():
        for i, l in enumerate(wl):
            buf.write(f"{set_name},{num(l)}," + ",".join(num(c[i]) for c in cols) + "\n")
    (OUT / "colorchecker24.csv").write_text(buf.getvalue(), encoding="utf-8")

    buf = io.StringIO()
    buf.write("bin_centre_nm," + ",".join(SMITS_COLUMNS) + "\n")
    wl, cols = smits
    for i, l in enumerate(wl):
        buf.write(f"{num(l)}," + ",".join(num(c[i]) for c in cols) + "\n")
    (OUT / "smits1999_basis.csv").write_text(buf.getvalue(), encoding="utf-8")

    lic_note = "copied from the installed package's metadata"
    if lic is None:
        lic, lic_note = STANDARD_BSD3, "the standard BSD-3 text naming Colour Developers"
    (OUT / "LICENSE_colour-science.txt").write_text(lic, encoding="utf-8")

    grids = "\n".join(
        f"| {n} | {num(wl[0])}–{num(wl[-1])} | {num(wl[1] - wl[0])} | {len(wl)} |"
        for n, wl, _ in illuminants
    )
    readme = f"""# Named spectra (generated)

Generated by `tools/regen_spectra.py` from **{source}** (PyPI `colour-science`); do not edit
by hand. Embedded with `include_str!` by `src/spectral/named.rs` (illuminants, ColorChecker)
and `src/spectral/smits.rs` (Smits basis).

## Files

- `illuminants.csv` — `illuminant,nm,value`: every illuminant of colour-science's
  `SDS_ILLUMINANTS` ({len(illuminants)} spectra: CIE A, B, C, D50–D75, E, FL1–FL12, FL3.1–FL3.15,
  HP1–HP5, LED-*, ID50/ID65 and the ISO 7589 illuminants), relative spectral power as
  tabulated (not normalised; `named::illuminant` normalises to the luminance of Mitsuba's
  `d65`). Each keeps its own grid (table below). Note: colour-science's D65 stops at 780 nm
  (the CIE 015 5 nm table), whereas Mitsuba's `d65` table goes on to 830 nm.
- `colorchecker24.csv` — `set,nm,<24 patch names>`: X-Rite/GretagMacbeth ColorChecker
  Classic reflectances. Set `babelcolor`: the BabelColor average of measured charts
  (380–730 nm, 10 nm; colour-science `SDS_COLOURCHECKERS["BabelColor Average"]`). Set
  `iso17321`: ISO 17321-1 (Ohta's measurements; 380–780 nm, 5 nm;
  `SDS_COLOURCHECKERS["ISO 17321-1"]`, identical to `"ColorChecker N Ohta"`).
- `smits1999_basis.csv` — the seven basis spectra (white, cyan, magenta, yellow, red, green,
  blue) of B. Smits, "An RGB-to-Spectrum Conversion for Reflectances", Journal of Graphics
  Tools 4(4), 1999: 10 values at bin centres 380–720 nm (colour-science `SDS_SMITS1999`).

## Licence and citation

The tables come from colour-science (BSD-3-Clause, Copyright 2013 Colour Developers); the
licence text is in `LICENSE_colour-science.txt` ({lic_note}). Cite the original data:
CIE 015:2018 / CIE S 014-2 (illuminants), ISO 7589; BabelColor (D. Pascale, "ColorChecker
spectral data", babelcolor.com) and ISO 17321-1:2012 / N. Ohta (ColorChecker
reflectances); Smits (1999) for the basis.

## Illuminant grids (nm)

| illuminant | range | step | samples |
|---|---|---|---|
{grids}
"""
    (OUT / "README.md").write_text(readme, encoding="utf-8")
    for f in sorted(OUT.iterdir()):
        print(f"{f.relative_to(ROOT)}: {f.stat().st_size} bytes")


if __name__ == "__main__":
    main()
