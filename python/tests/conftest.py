import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture
def cornell():
    return str(ROOT / "scenes" / "cornell-box.xml")


@pytest.fixture
def spektral_bin():
    """The CLI built by `cargo build` (CARGO_TARGET_DIR or target/), for same-bits checks."""
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    exe = target / "debug" / "spektral"
    if not exe.exists():
        pytest.fail(f"{exe} is missing: run `cargo build` first (CI does)")
    return str(exe)
