"""Split a render across a Dask distributed cluster and merge it back, bit for bit.

    from dask.distributed import Client
    import spektral.cluster
    client = Client("tcp://scheduler:8786")          # or Client(LocalCluster(n_workers=4))
    image = spektral.cluster.render("scenes/cornell-box.xml", client, parts=16, spp=256)

Each part is a set of whole batches of the single render (`spektral render --part K/N`),
rendered by a worker from the scene's path (every worker must read the same scene files:
a shared folder, or the same checkout on every node) and returned as the part file's bytes.
A part whose worker fails or is lost is retried (Dask reschedules a task whose worker
died; a part that still fails is submitted again, up to `retries` times); each part is
kept once, by its index, so nothing is counted twice. The merge runs on the client.

Why Dask and not Ray: Dask distributed is a pure-Python wheel (no raylet or object store
to install, nothing to start on a laptop but `LocalCluster`), its scheduler already
reschedules the tasks of a lost worker and retries failed ones, and the same `Client(address)`
code drives a local cluster, an SSH cluster, dask-jobqueue (Slurm, PBS) or dask-kubernetes.
"""

from __future__ import annotations

import os
import sys
import tempfile
import time
from typing import Any, Callable, Dict, Optional

from . import Image, load_file, merge, render_part

__all__ = ["render", "render_part_bytes"]


def render_part_bytes(scene_path: str, params: Dict[str, Any], index: int, count: int,
                      spp: Optional[int], seed: Optional[int], batches: Optional[int],
                      threads: Optional[int]) -> bytes:
    """Runs on a worker: loads the scene, renders part `index` of `count`, returns the part
    file's bytes (a part file is a few bytes of header and 16 bytes per pixel and batch)."""
    scene = load_file(scene_path, **params)
    with tempfile.TemporaryDirectory(prefix="spektral-part-") as tmp:
        path = os.path.join(tmp, f"part-{index}-of-{count}.spkpart")
        render_part(scene, path, index, count, spp=spp, seed=seed, threads=threads,
                    batches=batches)
        with open(path, "rb") as f:
            return f.read()


def _say(msg: str) -> None:
    print(msg, file=sys.stderr, flush=True)


def render(scene_path: "str | os.PathLike", client: Any, parts: Optional[int] = None,
           spp: Optional[int] = None, seed: Optional[int] = None,
           batches: Optional[int] = None, variance: bool = False,
           threads_per_part: int = 1, retries: int = 3,
           progress: "Callable[[int, int], None] | bool" = True,
           params: Optional[Dict[str, Any]] = None) -> Image:
    """Renders the scene at `scene_path` on the cluster behind `client` (a
    `dask.distributed.Client`) in `parts` parts (default: 4 per worker thread) and merges
    them: the same image (and variance) as `spektral.render(scene, spp, seed, batches)` with
    the parts' batch count (the render's default, or at least `parts`).

    Each part renders with `threads_per_part` threads (Dask runs one task per worker
    thread). `progress`: True prints one line per finished part, or a callable
    `(done, total)`. `params` are the scene's parameters (Mitsuba's -D)."""
    from distributed import as_completed

    scene_path = os.path.abspath(os.fspath(scene_path))
    params = dict(params or {})
    if parts is None:
        threads = sum(client.nthreads().values()) or 1
        parts = 4 * threads
    if parts < 1:
        raise ValueError("parts must be at least 1")
    report = progress if callable(progress) else (
        (lambda done, total: _say(f"spektral: part {done}/{total} done")) if progress else None)

    def submit(k: int, attempt: int):
        return client.submit(render_part_bytes, scene_path, params, k, parts, spp, seed,
                             batches, threads_per_part, key=f"spektral-part-{k}-of-{parts}-"
                             f"{os.path.basename(scene_path)}-{attempt}-{time.time_ns()}",
                             retries=retries, pure=False)

    futures = {submit(k, 0): (k, 0) for k in range(parts)}
    done: Dict[int, bytes] = {}
    pending = as_completed(list(futures))
    for fut in pending:
        k, attempt = futures.pop(fut)
        if k in done:
            continue  # a part already kept: never counted twice
        if fut.status == "finished":
            done[k] = fut.result()
            if report:
                report(len(done), parts)
            continue
        # Failed, or its worker was lost more often than the scheduler allows: again.
        exc = fut.exception()
        if attempt >= retries:
            raise RuntimeError(f"part {k}/{parts} failed {attempt + 1} times: {exc!r}") from exc
        _say(f"spektral: part {k}/{parts} failed ({exc!r}); submitting it again")
        again = submit(k, attempt + 1)
        futures[again] = (k, attempt + 1)
        pending.add(again)
    with tempfile.TemporaryDirectory(prefix="spektral-merge-") as tmp:
        paths = []
        for k in range(parts):
            p = os.path.join(tmp, f"part-{k}-of-{parts}.spkpart")
            with open(p, "wb") as f:
                f.write(done[k])
            paths.append(p)
        return merge(paths, variance=variance)
