"""The Dask driver on a LocalCluster of 2 worker processes, one killed mid-render: the
merged image is still exactly the single render (every part once)."""

import os
import signal
import threading
import time

import numpy as np
import pytest

import spektral

import distributed  # pip install "./python[test]": the driver's test is never skipped

import spektral.cluster


@pytest.fixture
def client():
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                       dashboard_address=None, silence_logs=40)
    c = distributed.Client(cluster)
    yield c
    c.close()
    cluster.close()


def _part_tasks_running(client):
    """Worker address → pid of each worker processing a spektral part right now."""
    busy = {w for w, tasks in client.processing().items()
            if any("spektral-part" in str(t) for t in tasks)}
    pids = client.run(os.getpid)
    return {w: pids[w] for w in busy if w in pids}


def test_driver_survives_a_killed_worker_and_gives_the_single_render(client, cornell):
    parts, spp, seed = 8, 64, 5
    killed = {}
    done_before_kill = []

    def killer():
        # Wait until a part is being rendered, then kill that worker's process.
        deadline = time.time() + 60
        while time.time() < deadline and not killed:
            busy = _part_tasks_running(client)
            if busy and done_before_kill:
                w, pid = sorted(busy.items())[0]
                os.kill(pid, signal.SIGKILL)
                killed[w] = pid
                return
            time.sleep(0.02)

    t = threading.Thread(target=killer)
    t.start()
    seen = []

    def progress(done, total):
        seen.append(done)
        done_before_kill.append(done)

    image = spektral.cluster.render(cornell, client, parts=parts, spp=spp, seed=seed,
                                    variance=True, progress=progress)
    t.join()
    assert killed, "a worker was killed while it rendered a part"
    pid = next(iter(killed.values()))
    with pytest.raises(ProcessLookupError):
        os.kill(pid, 0)
    assert seen == list(range(1, parts + 1)), "each part is kept once"
    scene = spektral.load_file(cornell)
    single = spektral.render(scene, spp=spp, seed=seed, variance=True)
    assert np.array_equal(image.array, single.array)
    assert np.array_equal(image.variance, single.variance)


def test_parts_in_python_merge_to_the_single_render(cornell, tmp_path):
    scene = spektral.load_file(cornell)
    paths = []
    for k in range(2):
        p = tmp_path / f"p{k}.spkpart"
        info = spektral.render_part(scene, p, k, 2, spp=8, seed=2, batches=2)
        assert info["samples"] == 4
        paths.append(p)
    merged = spektral.merge(paths, variance=True)
    single = spektral.render(scene, spp=8, seed=2, batches=2, variance=True)
    assert np.array_equal(merged.array, single.array)
    assert np.array_equal(merged.variance, single.variance)
    with pytest.raises(spektral.SpektralError, match="both part 1/2"):
        spektral.merge([paths[1], paths[1]])
