"""Campaigns on a real Dask cluster: a scheduler and two worker processes started with the `dask scheduler`
and `dask worker` commands on localhost, as on a cluster of machines; `montecarlo`, `tune` and `faults`
with --scheduler tcp://... give the results of the local cluster (--workers 2), to the bit."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tests.conftest import GENERATED

DASK = Path(sys.executable).with_name("dask")


@pytest.fixture(scope="module")
def cluster(tmp_path_factory):
    if not DASK.exists():
        pytest.skip("the dask command is not installed beside this Python")
    tmp = tmp_path_factory.mktemp("cluster")
    sched_file = tmp / "scheduler.json"
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}
    procs = [
        subprocess.Popen(
            [
                str(DASK),
                "scheduler",
                "--host",
                "127.0.0.1",
                "--port",
                "0",
                "--no-dashboard",
                "--scheduler-file",
                str(sched_file),
            ],
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
            env=env,
        )
    ]
    try:
        deadline = time.monotonic() + 60
        while not sched_file.exists() and time.monotonic() < deadline:
            time.sleep(0.2)
        addr = json.loads(sched_file.read_text())["address"]
        for i in range(2):
            procs.append(
                subprocess.Popen(
                    [
                        str(DASK),
                        "worker",
                        addr,
                        "--nthreads",
                        "1",
                        "--nworkers",
                        "1",
                        "--no-dashboard",
                        "--name",
                        f"w{i}",
                        "--local-directory",
                        str(tmp / f"w{i}"),
                    ],
                    stdout=subprocess.DEVNULL,
                    stderr=subprocess.DEVNULL,
                    env=env,
                )
            )
        from dask.distributed import Client

        with Client(addr, timeout=60) as c:
            c.wait_for_workers(2, timeout=60)
            assert len(c.scheduler_info()["workers"]) == 2
        yield addr
    finally:
        for p in procs[::-1]:
            p.terminate()
        for p in procs:
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()


def _run(argv, out: Path) -> dict:
    from pmpm_codegen.cli import main

    assert main([*argv, "--json", str(out)]) in (0, 1)
    return json.loads(out.read_text())


def _same(a: dict, b: dict, drop=("wall_s", "workers")) -> None:
    strip = lambda d: {k: v for k, v in d.items() if k not in drop}  # noqa: E731
    assert strip(a) == strip(b)


def test_montecarlo_on_the_cluster_equals_the_local_one(cluster, build_dir, tmp_path):
    args = [
        "montecarlo",
        "--gen",
        str(GENERATED),
        "--build-dir",
        str(build_dir),
        "--n",
        "2",
        "--scenarios",
        "step",
        "--controllers",
        "arc,pid",
        "--seed",
        "3",
    ]
    _same(
        _run([*args, "--scheduler", cluster], tmp_path / "c.json"), _run([*args, "--workers", "2"], tmp_path / "l.json")
    )


def test_tune_on_the_cluster_equals_the_local_one(cluster, build_dir, tmp_path):
    args = [
        "tune",
        "--gen",
        str(GENERATED),
        "--build-dir",
        str(build_dir),
        "--controller",
        "pid",
        "--budget",
        "3",
        "--draws",
        "0",
        "--stressors",
        "none",
        "--seed",
        "4",
    ]
    a, b = (
        _run([*args, "--scheduler", cluster], tmp_path / "c.json"),
        _run([*args, "--workers", "2"], tmp_path / "l.json"),
    )
    assert a["best"] == b["best"] and [h["cost"] for h in a["history"]] == [h["cost"] for h in b["history"]]


def test_faults_on_the_cluster_equals_the_local_one(cluster, build_dir, tmp_path):
    args = [
        "faults",
        "--gen",
        str(GENERATED),
        "--build-dir",
        str(build_dir),
        "--faults",
        "angle_dropout,pressure_offset",
        "--laws",
        "arc",
        "--onsets",
        "3",
        "--draws",
        "1",
    ]
    a, b = (
        _run([*args, "--scheduler", cluster], tmp_path / "c.json"),
        _run([*args, "--workers", "2"], tmp_path / "l.json"),
    )
    _same(a, b)
    assert len(a["runs"]) == 2 and all(r["detected"] for r in a["runs"])
