"""``pmpm-codegen fmu``: an FMI 2.0 co-simulation FMU of the controller, the plant or the closed loop, or the
three in the FMI cross-check layout."""

from __future__ import annotations

from pathlib import Path

from .. import options as opt
from ..errors import InputError
from .common import command, say

NAME = "fmu"


def _arguments(p) -> None:
    from ..fmu import KINDS

    p.add_argument("--what", choices=KINDS, help="which FMU (with --cross-check: only that one; default all three)")
    p.add_argument("--out", type=opt.out_file(".fmu"), help="the .fmu file to write")
    p.add_argument(
        "--cross-check",
        type=opt.out_dir,
        metavar="DIR",
        default=None,
        help="write the FMI cross-check layout under DIR instead of one FMU",
    )
    p.add_argument("--gen", type=opt.gen_dir, default="generated", help="generated folder (default: generated)")
    p.add_argument(
        "--build-dir",
        type=opt.out_dir,
        default="build",
        help="CMake build folder whose libpmpm_double.so computes the --cross-check references, built "
        "when missing or stale (default: build)",
    )
    p.add_argument(
        "--plant",
        type=opt.in_file,
        default=None,
        help="plant TOML for the plant's start values (default: configs/plant.toml)",
    )


def add_parser(sub):
    return command(
        sub,
        NAME,
        run,
        _arguments,
        help="FMI 2.0 co-simulation FMU of the controller, the plant or the closed loop",
        description="Pack the generated C into an FMI 2.0 co-simulation FMU (modelDescription.xml, sources/, "
        "binaries/linux64/ compiled with the host cc, double precision): the controller (inputs theta, p and "
        "the reference; outputs the six duties and the status; parameters the law, its design vector and the "
        "PID gains), the simulator's plant (inputs duties and disturbance; outputs angles, rates and "
        "pressures) or the closed loop of `pmpm-codegen simulate` with sensor offset inputs. A step advances "
        "by whole sample times (control.sample_time). With --cross-check DIR: the three FMUs in the FMI "
        "cross-check layout (DIR/fmus/2.0/cs/linux64/pmpm-codegen/VERSION/MODEL/: MODEL.fmu, MODEL_in.csv, "
        "MODEL_ref.csv, MODEL_ref.opt, README.md), the reference results computed by the generated C of the "
        "--build-dir build (pmpm_sim_run, pmpm_ctrl_step, pmpm_plant_period).",
    )


def run(a) -> int:
    """Build the FMU and print one line (path, size, number of variables); with ``--cross-check DIR``: write
    the cross-check layout and print one line per model folder."""
    import fmpy

    from .. import fmu

    if getattr(a, "cross_check", None):
        if a.out:
            raise InputError("--out and --cross-check exclude each other (the cross-check layout names its FMUs)")
        kinds = [a.what] if a.what else list(fmu.KINDS)
        for d in fmu.write_cross_check(
            root=Path(a.cross_check),
            gen_dir=a.gen,
            build_dir=a.build_dir,
            kinds=kinds,
            plant_config=a.plant,
            progress=lambda m: None,
        ):
            files = sorted(f.name for f in d.iterdir())
            say(f"wrote {d} ({', '.join(files)})")
        return 0
    if not a.what or not a.out:
        raise InputError("fmu: give --what and --out (one FMU), or --cross-check DIR (the cross-check layout)")
    path = fmu.build_fmu(what=a.what, out=Path(a.out), gen_dir=a.gen, progress=lambda m: None, plant_config=a.plant)
    md = fmpy.read_model_description(str(path))
    say(
        f"wrote {path} ({path.stat().st_size:,} B, FMI 2.0 co-simulation {md.coSimulation.modelIdentifier},"
        f" {len(md.modelVariables)} variables)"
    )
    return 0
