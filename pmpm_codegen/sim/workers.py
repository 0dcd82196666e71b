"""What runs on the campaign's workers: one simulator per process (the built libraries opened once), and the
Dask client of a local cluster or of a running one (`--scheduler`). Shared by tune, robustness, sensitivity,
montecarlo, sweep and faults."""

from __future__ import annotations

from contextlib import contextmanager

from .runner import Simulator

_SIMS: dict = {}


def _simulator(gen: str, build_dir: str):
    key = (gen, build_dir)
    if key not in _SIMS:
        _SIMS[key] = Simulator(gen, build_dir)
    return _SIMS[key]


@contextmanager
def dask_client(scheduler: str | None, workers: int):
    """A client of the running cluster at ``scheduler``, or of a local one with ``workers`` processes
    (closed, with its cluster, on exit)."""
    from dask.distributed import Client, LocalCluster

    if scheduler:
        with Client(scheduler) as client:
            yield client
        return
    with (
        LocalCluster(
            n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=":0", silence_logs=40
        ) as cluster,
        Client(cluster) as client,
    ):
        yield client
