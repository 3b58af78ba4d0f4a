"""The Python package: load, render, compare, errors, interrupt, glass, upsampling."""

import os
import signal
import subprocess
import sys
import textwrap
import threading
import time

import numpy as np
import pytest

import spektral

def test_render_gives_float32_hwc_with_channels(cornell):
    scene = spektral.load_file(cornell, spp=8)
    img = spektral.render(scene, spp=4, seed=1, variance=True)
    assert img.array.dtype == np.float32
    assert img.array.shape == (scene.height, scene.width, 3)
    assert img.channels == ["R", "G", "B"]
    assert img.variance.shape == img.array.shape
    assert np.isfinite(img.array).all()
    assert img.array.mean() > 0.01  # the box is lit
    assert (img.variance >= 0).all() and img.variance.mean() > 0


def test_same_seed_same_bits_on_any_thread_count_and_as_the_cli(cornell, spektral_bin, tmp_path):
    scene = spektral.load_file(cornell)
    a = spektral.render(scene, spp=4, seed=3, threads=1)
    b = spektral.render(scene, spp=4, seed=3, threads=2)
    c = spektral.render(scene, spp=4, seed=4, threads=2)
    assert np.array_equal(a.array, b.array)
    assert not np.array_equal(a.array, c.array)
    out = tmp_path / "cli.exr"
    subprocess.run([spektral_bin, "render", cornell, "--spp", "4", "--seed", "3", "-o", str(out)],
                   check=True, capture_output=True)
    mine = tmp_path / "py.exr"
    spektral.write(mine, a)
    cmp = spektral.compare(str(mine), str(out))
    assert cmp["relmse"] == 0.0
    assert all(ch["mae"] == 0.0 for ch in cmp["channels"].values())


def test_parameters_are_the_cli_defines(cornell):
    a = spektral.load_file(cornell, spp=8)
    b = spektral.load_file(cornell, spp=32)
    assert (a.spp, b.spp) == (8, 32)
    assert a.hash != b.hash
    assert "integrator" in a.info()


def test_load_string_and_write_exr_png(tmp_path):
    xml = textwrap.dedent("""\
        <scene version="3.0.0">
          <sensor type="perspective"><film type="hdrfilm">
            <integer name="width" value="16"/><integer name="height" value="12"/></film>
            <sampler type="independent"><integer name="sample_count" value="4"/></sampler>
          </sensor>
          <emitter type="constant"><rgb name="radiance" value="0.5"/></emitter>
        </scene>""")
    scene = spektral.load_string(xml)
    img = spektral.render(scene, spp=64)
    assert img.shape == (12, 16, 3)
    # Every pixel sees the constant environment (spectral noise only: the image mean).
    assert np.allclose(img.array.mean(axis=(0, 1)), 0.5, rtol=0.01)
    spektral.write(tmp_path / "f.exr", img)
    spektral.write(tmp_path / "f.png", img)
    assert (tmp_path / "f.png").read_bytes()[:4] == b"\x89PNG"
    same = spektral.compare(tmp_path / "f.exr", tmp_path / "f.exr")
    assert same["relmse"] == 0.0


def test_compare_reports_bias_and_the_value_test(cornell):
    scene = spektral.load_file(cornell)
    a = spektral.render(scene, spp=16, seed=1, variance=True)
    b = spektral.render(scene, spp=16, seed=2, variance=True)
    fair = spektral.compare(a, b)
    assert fair["value_test"]["passed"]
    brighter = spektral.Image(a.array * 1.5, a.channels, a.variance)
    biased = spektral.compare(brighter, b)
    assert not biased["value_test"]["passed"]
    assert biased["channels"]["R"]["bias"] > 0
    assert "relMSE" in biased["text"]


def test_errors_are_exceptions_with_file_line_column_and_hint(tmp_path):
    bad = tmp_path / "bad.xml"
    bad.write_text('<scene version="3.0.0">\n  <bsdf type="diffuse">\n    <rgb name="reflectance" value="0.5, x"/>\n  </bsdf>\n</scene>\n')
    with pytest.raises(spektral.SpektralError) as e:
        spektral.load_file(bad)
    err = e.value
    assert err.file.endswith("bad.xml")
    assert err.line == 3
    assert err.column > 1
    assert "bad.xml:3:" in str(err)
    with pytest.raises(spektral.SpektralError) as e:
        spektral.load_file(tmp_path / "missing.xml")
    assert "missing.xml" in str(e.value)
    with pytest.raises(spektral.SpektralError) as e:
        spektral.glass("NO-SUCH-GLASS")
    assert e.value.hint and "list" in e.value.hint


def test_glass_and_rgb_to_spectrum():
    bk7 = spektral.glass("N-BK7")
    assert abs(bk7.n(587.5618) - 1.5168) < 1e-4
    assert bk7.n(450.0) > bk7.n(650.0)  # normal dispersion
    assert abs(bk7.vd - 64.17) < 0.05
    s = spektral.rgb_to_spectrum((0.8, 0.1, 0.1))
    assert s.shape == (471,)
    assert s[700 - 360] > 0.5 > s[450 - 360]  # red reflects long wavelengths
    grey = spektral.rgb_to_spectrum((0.5, 0.5, 0.5), [400, 500, 600])
    assert np.allclose(grey, 0.5, atol=0.01)


def test_the_gil_is_released_while_rendering(cornell):
    scene = spektral.load_file(cornell)
    ticks = []
    stop = threading.Event()

    def ticker():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.01)

    t = threading.Thread(target=ticker)
    t.start()
    start = time.perf_counter()
    spektral.render(scene, spp=64, seed=1)
    took = time.perf_counter() - start
    stop.set()
    t.join()
    assert took > 0.3, "the render is long enough to tell"
    during = [x for x in ticks if start <= x <= start + took]
    # A thread holding the GIL for the whole render would leave the ticker at ~1 tick.
    assert len(during) > took / 0.01 * 0.3


def test_ctrl_c_stops_a_render_cleanly(cornell, tmp_path):
    # A child process renders a long render; SIGINT must end it with KeyboardInterrupt
    # within a second, not after the render.
    script = tmp_path / "long.py"
    script.write_text(textwrap.dedent(f"""\
        import signal, sys, time, spektral
        # A child started from a background job inherits SIGINT ignored: take it back.
        signal.signal(signal.SIGINT, signal.default_int_handler)
        scene = spektral.load_file({cornell!r})
        print("start", flush=True)
        t = time.perf_counter()
        try:
            spektral.render(scene, spp=100000, seed=1)
            print("finished", flush=True)
        except KeyboardInterrupt:
            print("interrupted after %.2f s" % (time.perf_counter() - t), flush=True)
            # The process goes on working after the interrupt.
            print(spektral.glass("N-BK7").nd, flush=True)
        """))
    p = subprocess.Popen([sys.executable, str(script)], stdout=subprocess.PIPE, text=True)
    assert p.stdout.readline().strip() == "start"
    time.sleep(0.7)
    sent = time.perf_counter()
    p.send_signal(signal.SIGINT)
    out, _ = p.communicate(timeout=30)
    assert time.perf_counter() - sent < 5
    assert "interrupted after" in out, out
    assert "1.5168" in out
    assert p.returncode == 0


def test_a_scene_loaded_twice_has_one_hash(cornell):
    # A long-lived process (a cluster worker) loads the same scene many times.
    hashes = {spektral.load_file(cornell).hash for _ in range(3)}
    assert len(hashes) == 1
    assert spektral.load_file(cornell, spp=8).hash not in hashes
