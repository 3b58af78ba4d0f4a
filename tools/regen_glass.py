#!/usr/bin/env python3
"""Regenerate data/glass/schott.csv, the Schott glass catalogue embedded by src/spectral/glass.rs.

Source: the refractiveindex.info database that the PyPI package `refractiveindex` ships
(`pip install refractiveindex`), shelf "specs", book "schott": one YAML page per glass.
A glass is kept when its page has a "formula 2" (Sellmeier) record whose constant term is
zero, i.e.

    n^2 - 1 = B1 l^2/(l^2 - C1) + B2 l^2/(l^2 - C2) + B3 l^2/(l^2 - C3),  l in um, C in um^2,

which is the law the renderer implements. Pages with another formula (or with a non-zero
constant term, the IRG infrared glasses) are reported and skipped.

If the package cannot be imported, the script falls back to the CSV gathered in
../shared/data/glass/schott_sellmeier_refractiveindexinfo.csv (same database, release 1.3.1).
That CSV leaves out the constant term of the IRG glasses, so its "infrared" rows are
skipped in the fallback too.

Usage: python3 tools/regen_glass.py [--check]
  --check  regenerate in memory and exit 1 if data/glass/schott.csv differs.
"""

import csv
import io
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "data" / "glass" / "schott.csv"
FALLBACK = ROOT.parent / "shared" / "data" / "glass" / "schott_sellmeier_refractiveindexinfo.csv"
COLUMNS = ["name", "B1", "B2", "B3", "C1", "C2", "C3",
           "lambda_min_um", "lambda_max_um", "nd", "vd"]


def fmt(x):
    """Shortest text that reads back as the same float; '' for a missing value."""
    if x is None:
        return ""
    return repr(float(x))


def from_package():
    import refractiveindex
    import yaml

    db = Path(refractiveindex.__file__).parent / "database"
    book = db / "data" / "specs" / "schott"
    version = getattr(refractiveindex, "DATABASE_VERSION", "?")
    print(f"refractiveindex database {version} at {book}", file=sys.stderr)
    rows, skipped = [], []
    for page in sorted(book.rglob("*.yml")):
        if page.name == "about.yml":
            continue
        doc = yaml.safe_load(page.read_text(encoding="utf-8"))
        name = page.stem
        formula = next((d for d in doc.get("DATA", [])
                        if str(d.get("type", "")).startswith("formula")), None)
        if formula is None or formula["type"] != "formula 2":
            kind = formula["type"] if formula else "tabulated data only"
            skipped.append(f"{name}: {kind}")
            continue
        coef = [float(v) for v in str(formula["coefficients"]).split()]
        coef += [0.0] * (7 - len(coef))
        if coef[0] != 0.0 or len(coef) > 7:
            skipped.append(f"{name}: formula 2 with constant term {coef[0]}")
            continue
        lo, hi = (float(v) for v in str(formula["wavelength_range"]).split())
        props = doc.get("PROPERTIES", {}) or {}
        rows.append({
            "name": name,
            "B1": coef[1], "C1": coef[2], "B2": coef[3], "C2": coef[4],
            "B3": coef[5], "C3": coef[6],
            "lambda_min_um": lo, "lambda_max_um": hi,
            "nd": props.get("nd"), "vd": props.get("Vd"),
        })
    return rows, skipped


def from_fallback():
    print(f"package `refractiveindex` unavailable: reading {FALLBACK}", file=sys.stderr)
    rows, skipped = [], []
    with open(FALLBACK, newline="", encoding="utf-8") as f:
        for r in csv.DictReader(f):
            if r["shelf"] == "infrared":
                skipped.append(f"{r['name']}: infrared (constant term missing from this CSV)")
                continue
            num = lambda k: float(r[k]) if r[k] else None
            rows.append({
                "name": r["name"],
                "B1": num("B1"), "B2": num("B2"), "B3": num("B3"),
                "C1": num("C1_um2"), "C2": num("C2_um2"), "C3": num("C3_um2"),
                "lambda_min_um": num("lambda_min_um"), "lambda_max_um": num("lambda_max_um"),
                "nd": num("nd"), "vd": num("Vd"),
            })
    return rows, skipped


def render(rows):
    buf = io.StringIO()
    buf.write(",".join(COLUMNS) + "\n")
    for r in sorted(rows, key=lambda r: r["name"]):
        buf.write(",".join([r["name"]] + [fmt(r[k]) for k in COLUMNS[1:]]) + "\n")
    return buf.getvalue()


def main():
    try:
        rows, skipped = from_package()
    except ImportError:
        rows, skipped = from_fallback()
    names = [r["name"] for r in rows]
    assert len(names) == len(set(names)), "duplicate glass names"
    text = render(rows)
    for s in skipped:
        print(f"skipped {s}", file=sys.stderr)
    print(f"{len(rows)} glasses, {len(skipped)} skipped", file=sys.stderr)
    if "--check" in sys.argv[1:]:
        same = OUT.exists() and OUT.read_text(encoding="utf-8") == text
        print("up to date" if same else f"{OUT} is stale", file=sys.stderr)
        sys.exit(0 if same else 1)
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text(text, encoding="utf-8")
    print(f"wrote {OUT}", file=sys.stderr)


if __name__ == "__main__":
    main()
