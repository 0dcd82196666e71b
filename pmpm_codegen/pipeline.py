"""The generation pipeline: config -> checks and design -> model -> CasADi C -> templates -> files.

Every stage reads the resolved SI dictionary ``si`` and the table of exported functions; the output
folder is written atomically (a temporary sibling folder renamed into place), so a failed run leaves
an existing output untouched.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path

from . import __version__, design, resources
from .boardfile import load_board
from .boardfile.load import check_against_config
from .config import COMPUTED_SECTIONS, Config, canonical_json, config_hash, load_config
from .export import codegen, functions, render


@dataclass
class Resolved:
    config: Config
    si: dict  # config.si completed with "design" (gains, poles, bandwidth warnings) and "checks"


def resolve(path: str | Path | None = None, cfg: Config | None = None) -> Resolved:
    """Load (unless given), check over the workspace and design the gains; raise ConfigError."""
    if cfg is None:
        cfg = load_config(path or default_config_path())
    checks = design.check_workspace(cfg)
    model = checks.pop("model")
    si = dict(cfg.si)
    si["design"] = design.design_gains(cfg, model)
    # the PID mode's design vector: only its observer and pressure filter are used ([pid] may set them)
    pid_ov = {k: v for k, v in cfg.si["pid"].items() if k in ("observer_bandwidth", "pressure_filter")}
    si["design_pid"] = design.design_gains(cfg, model, pid_ov) if pid_ov else si["design"]
    si["checks"] = checks
    return Resolved(cfg, si)


def default_config_path() -> Path:
    """configs/default.toml of a source checkout, else the copy shipped inside the package."""
    return resources.path("configs") / "default.toml"


@dataclass
class Generated:
    out: Path
    manifest: dict
    timings: dict  # stage -> seconds


def build_all(si: dict, use_cse: bool = True):
    """Derive and translate every exported function (the table decides which)."""
    return [codegen.build_function(spec, si, use_cse=use_cse) for spec in functions.table(si)]


def manifest_for(si: dict, built, precision: str, in_place: dict | None = None, board=None) -> dict:
    import casadi
    import sympy

    def port(p):
        return {"name": p.name, "rows": p.rows, "cols": p.cols, "size": p.size, "doc": p.doc}

    return {
        "generator": {"name": "pmpm-codegen", "version": __version__},
        "casadi": casadi.__version__,
        "sympy": sympy.__version__,
        "precision_default": precision,
        "config": si,
        "config_sha256": config_hash(si),
        # the board file the STM32F4 HAL is rendered for (boardfile.load_board): its name, sha256 and tables
        **({"board": board.manifest()} if board is not None else {}),
        # what the hashes cover, and how the numbers in this folder are computed (docs/model.md)
        "reproducibility": {
            "config_sha256": "sha256 of the canonical JSON (sorted keys, indent 1) of the config as written: "
            "'config' less its computed sections " + ", ".join(COMPUTED_SECTIONS),
            "files": "sha256 of each file's bytes",
            "design": "the design, the observer gain, the detector's and the model's constants in exact "
            "arithmetic (mpmath, 113 bits, one rounding to double): the same on every machine",
            "checks": f"workspace figures from numpy over the grid, to {design.REPORT_DIGITS} significant digits",
        },
        "layout": "dense, column-major (CasADi)",
        "functions": [
            {
                "name": b.spec.name,
                "doc": b.spec.doc,
                "group": b.spec.group,
                "inputs": [port(p) for p in b.spec.inputs],
                "outputs": [port(p) for p in b.spec.outputs],
                "operations": b.operations,
                "definitions": b.definitions,
                # results that may share their argument's memory (codegen.in_place)
                "in_place": (in_place or {}).get(b.spec.name, []),
            }
            for b in built
        ],
    }


def generate(
    config: str | Path | None = None,
    out: str | Path = "generated",
    precision: str = "double",
    progress=None,
    board: str | Path | None = None,
) -> Generated:
    """Regenerate the controller code into ``out`` (atomically) for the board file ``board`` (default:
    configs/boards/netduinoplus2.toml); raise ConfigError on a bad config or board file (nothing written)."""
    import hashlib
    import json

    say = progress or (lambda msg: None)
    timings: dict[str, float] = {}
    t0 = time.perf_counter()
    hw = load_board(board)  # refused before the config's longer checks
    res = resolve(config)
    check_against_config(hw, res.si)
    timings["check_and_design"] = time.perf_counter() - t0
    say(f"config {res.config.source}: checked over {res.si['checks']['grid_points']} workspace points")
    say(f"board file {hw.source}: {hw.name}, checked against the {hw.data['board']['part']}")
    built = build_all(res.si)
    timings["derive"] = sum(b.derive_s for b in built)
    timings["cse"] = sum(b.cse_s for b in built)
    timings["translate"] = sum(b.translate_s - b.cse_s for b in built)
    t1 = time.perf_counter()
    c_src, c_hdr = codegen.generate_c(built, "pmpm_model_casadi")
    timings["casadi_codegen"] = time.perf_counter() - t1
    manifest = manifest_for(res.si, built, precision, codegen.in_place(c_src, built), hw)
    t2 = time.perf_counter()
    out = Path(out)
    with _staging(out) as stage:
        (stage / "src").mkdir(parents=True)
        (stage / "include").mkdir(parents=True)
        (stage / "src" / "pmpm_model_casadi.c").write_text(c_src)
        (stage / "include" / "pmpm_model_casadi.h").write_text(c_hdr)
        render.render_all(manifest, precision, stage)
        files = sorted(p for p in stage.rglob("*") if p.is_file())
        manifest["files"] = {str(p.relative_to(stage)): hashlib.sha256(p.read_bytes()).hexdigest() for p in files}
        (stage / "manifest.json").write_text(canonical_json(manifest) + "\n")
        json.loads((stage / "manifest.json").read_text())  # it must read back
    timings["render_write"] = time.perf_counter() - t2
    timings["total"] = time.perf_counter() - t0
    return Generated(out, manifest, timings)


class _staging:
    """Write into a sibling temporary folder, then swap it into place under a lock.

    A failure before the swap removes the temporary folder and leaves ``out`` as it was; two
    concurrent runs each stage their own folder and the lock serialises the swaps, so ``out`` is
    always one complete generation.
    """

    def __init__(self, out: Path):
        self.out = out.resolve()

    def __enter__(self) -> Path:
        import tempfile

        self.out.parent.mkdir(parents=True, exist_ok=True)
        self.tmp = Path(tempfile.mkdtemp(prefix=f".{self.out.name}.tmp-", dir=self.out.parent))
        return self.tmp

    def __exit__(self, exc_type, exc, tb):
        import fcntl
        import os
        import shutil

        if exc_type is not None:
            shutil.rmtree(self.tmp, ignore_errors=True)
            return False
        lock_path = self.out.parent / f".{self.out.name}.lock"
        with open(lock_path, "w") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)
            old = None
            if self.out.exists():
                old = self.out.parent / f".{self.out.name}.old-{os.getpid()}-{time.monotonic_ns()}"
                os.rename(self.out, old)
            os.rename(self.tmp, self.out)
            fcntl.flock(lock, fcntl.LOCK_UN)
        if old is not None:
            shutil.rmtree(old, ignore_errors=True)
        try:
            lock_path.unlink()
        except FileNotFoundError:
            pass
        return False
