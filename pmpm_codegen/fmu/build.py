"""An FMU file from the generated C: the rendered wrapper and modelDescription.xml (:mod:`.render`), the
generated C it needs and the FMI 2.0 headers (copied from fmpy's c-code/ folder) in sources/, those sources
compiled with the host cc (double, -O2, -fPIC) into binaries/linux64/<id>.so, the tree zipped with fixed dates
and modes (the same sources give the same bytes)."""

from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
import zipfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from ..build import compile_object
from ..config import ConfigError
from ..errors import InputError, UserError
from ..manifest import Manifest
from ..sim.plant_config import load_plant_config
from .kinds import GENERATED_HEADERS, GENERATED_SOURCES, IDENTIFIERS, KINDS, WRAPPER
from .render import render

FMI_HEADERS = ("fmi2Functions.h", "fmi2FunctionTypes.h", "fmi2TypesPlatform.h")
WARNINGS = {
    "wrapper": ["-Wall", "-Wextra", "-Wpedantic", "-Wshadow", "-Wconversion", "-Werror"],
    "pmpm_model_casadi.c": ["-Wall", "-Wextra", "-Wno-unused-parameter"],  # CasADi's unused iw, w, mem
    "other": ["-Wall", "-Wextra"],
}


def _compile(cc: str, src: Path, obj: Path, inc: Path) -> tuple[Path, subprocess.CompletedProcess]:
    warn = WARNINGS["wrapper"] if src.name == WRAPPER else WARNINGS.get(src.name, WARNINGS["other"])
    return src, compile_object(cc, src, obj, inc, warn)  # build.OBJECT_CFLAGS: the flags of every object


def _first_error(text: str) -> str:
    lines = [ln.strip() for ln in text.splitlines() if ln.strip()]
    for ln in lines:
        if "error" in ln:
            return ln
    return lines[0] if lines else "no output"


def _zip_add(zf: zipfile.ZipFile, path: Path, name: str, mode: int = 0o644) -> None:
    """Add a file with a fixed date (1980-01-01) and mode: no build time in the FMU."""
    info = zipfile.ZipInfo(name, date_time=(1980, 1, 1, 0, 0, 0))
    info.compress_type = zipfile.ZIP_DEFLATED
    info.external_attr = (0o100000 | mode) << 16
    zf.writestr(info, path.read_bytes())


def _load(gen: Path, plant_config) -> tuple[dict, object]:
    """(manifest, plant config) of a generated folder; UserError when the manifest is missing."""
    mf = gen / "manifest.json"
    if not mf.is_file():
        raise UserError(f"{mf} not found: run `pmpm-codegen generate --out {gen}` first")
    manifest = Manifest.load(gen).data
    try:
        return manifest, load_plant_config(plant_config, manifest["config"])
    except ConfigError as e:
        raise UserError(f"plant config: {e}") from None


def build_fmu(what: str, out: Path, gen_dir="generated", work_dir=None, progress=print, plant_config=None) -> Path:
    """Write the FMI 2.0 co-simulation FMU ``what`` (controller, plant, closed-loop) to ``out``.

    Renders modelDescription.xml and the wrapper, copies the generated C and the FMI headers (from
    fmpy's c-code/ folder) into sources/, compiles them with the host cc into
    binaries/linux64/<id>.so and zips the tree. The tree is built in ``work_dir`` (kept) or a temporary
    folder; the zip is written beside ``out`` and renamed onto it, so a failure leaves nothing at out.
    ``plant_config``: plant TOML for the plant's start values (default configs/plant.toml).
    """
    if what not in KINDS:
        raise InputError(f"--what: expected one of {', '.join(KINDS)}, got {what!r}")
    gen, out = Path(gen_dir), Path(out)
    mf = gen / "manifest.json"
    if not mf.is_file():
        raise UserError(f"{mf} not found: run `pmpm-codegen generate --out {gen}` first")
    missing = [f"src/{s}" for s in GENERATED_SOURCES[what] if not (gen / "src" / s).is_file()]
    missing += [f"include/{h}" for h in GENERATED_HEADERS if not (gen / "include" / h).is_file()]
    if missing:
        raise UserError(f"{gen} lacks {', '.join(missing)}: regenerate it with `pmpm-codegen generate --out {gen}`")
    cc = shutil.which("cc")
    if cc is None:
        raise UserError(
            "cc not found on PATH: the FMU's binary is compiled with the host C compiler (apt-get install gcc)"
        )
    try:
        import fmpy
    except ImportError:
        raise UserError("fmpy is not installed (pip install fmpy): the FMI 2.0 headers are copied from it") from None
    headers = Path(fmpy.__file__).parent / "c-code"
    if not all((headers / h).is_file() for h in FMI_HEADERS):
        raise UserError(f"{headers} lacks the FMI 2.0 headers {', '.join(FMI_HEADERS)}")
    if not out.parent.is_dir():
        raise InputError(f"--out: folder {out.parent} does not exist")

    manifest, plant_cfg = _load(gen, plant_config)
    xml, wrapper, vs = render(what, manifest, plant_cfg)
    ident = IDENTIFIERS[what]

    with tempfile.TemporaryDirectory(prefix="pmpm-fmu-") as tmp:
        root = Path(work_dir) / ident if work_dir else Path(tmp) / ident
        if root.exists():
            shutil.rmtree(root)
        src, obj, binary = root / "sources", root / "obj", root / "binaries" / "linux64"
        for d in (src, obj, binary):
            d.mkdir(parents=True)
        (root / "modelDescription.xml").write_text(xml)
        (src / WRAPPER).write_text(wrapper)
        for h in FMI_HEADERS:
            shutil.copyfile(headers / h, src / h)
        for h in GENERATED_HEADERS:
            shutil.copyfile(gen / "include" / h, src / h)
        for s in GENERATED_SOURCES[what]:
            shutil.copyfile(gen / "src" / s, src / s)
        progress(f"fmu {what}: compiling {1 + len(GENERATED_SOURCES[what])} sources with {cc}")
        sources = [src / WRAPPER] + [src / s for s in GENERATED_SOURCES[what]]
        with ThreadPoolExecutor(max_workers=max(1, min(4, os.cpu_count() or 1))) as pool:
            results = list(pool.map(lambda s: _compile(cc, s, obj / (s.stem + ".o"), src), sources))
        for s, proc in results:
            if proc.returncode != 0:
                raise UserError(f"compiling {s.name} for the {what} FMU failed: {_first_error(proc.stdout)}")
            if proc.stdout.strip() and s.name != "pmpm_model_casadi.c":
                progress(f"  warnings in {s.name}:\n{proc.stdout.rstrip()}")
        so = binary / f"{ident}.so"
        link = [
            cc,
            "-shared",
            "-o",
            str(so),
            *(str(obj / (s.stem + ".o")) for s in sources),
            "-lm",
            "-Wl,--no-undefined",
        ]
        proc = subprocess.run(link, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        if proc.returncode != 0:
            raise UserError(f"linking {so.name} failed: {_first_error(proc.stdout)}")
        fd, part = tempfile.mkstemp(prefix=f".{out.name}.", suffix=".part", dir=out.parent)
        os.close(fd)
        try:
            with zipfile.ZipFile(part, "w", zipfile.ZIP_DEFLATED) as zf:
                _zip_add(zf, root / "modelDescription.xml", "modelDescription.xml")
                for f in sorted(src.iterdir()):
                    _zip_add(zf, f, f"sources/{f.name}")
                _zip_add(zf, so, f"binaries/linux64/{so.name}", 0o755)
            os.replace(part, out)
        except BaseException:
            Path(part).unlink(missing_ok=True)
            raise
    progress(f"fmu {what}: {len(vs)} variables, {out.stat().st_size:,} B")
    return out
