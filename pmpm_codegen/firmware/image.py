"""The linked image: sizes (total and per component from the map), soft-double and double-libm symbols,
the worst-case stack along the call graph."""

from __future__ import annotations

import re
from pathlib import Path

from .tools import DOUBLE_LIBM, SOFT_DOUBLE, _tool

# --- the image: sizes, symbols, stack ----------------------------------------------------------------


def image_sizes(elf: Path) -> dict:
    """arm-none-eabi-size (Berkeley): flash = text + data (the .data image is stored in flash), RAM = data + bss."""
    line = _tool("arm-none-eabi-size", "-B", str(elf)).strip().splitlines()[-1].split()
    text, data, bss = int(line[0]), int(line[1]), int(line[2])
    return {"text": text, "data": data, "bss": bss, "flash_bytes": text + data, "ram_bytes": data + bss}


_MAP_LINE = re.compile(r"^\s+0x([0-9a-f]+)\s+0x([0-9a-f]+)\s+(\S.*)$")


def map_breakdown(map_path: Path) -> dict:
    """Flash and RAM bytes per component, from the input sections of the link map."""
    comp_flash: dict[str, int] = {}
    comp_ram: dict[str, int] = {}
    lines = map_path.read_text(errors="replace").splitlines()
    try:
        start = next(i for i, ln in enumerate(lines) if ln.startswith("Linker script and memory map"))
    except StopIteration:
        return {}
    pending = None
    for ln in lines[start:]:
        if ln.startswith((" .", " COMMON")):
            parts = ln.split()
            pending = parts[0]
            if len(parts) >= 4:
                ln = "                " + " ".join(parts[1:])
            else:
                continue
        m = _MAP_LINE.match(ln)
        if not m or pending is None:
            continue
        addr, size, origin = int(m.group(1), 16), int(m.group(2), 16), m.group(3).strip()
        sec = pending
        pending = None
        if size == 0 or (addr == 0 and not sec.startswith(".isr_vector")):
            continue
        comp = _component(origin)
        if sec.startswith((".text", ".rodata", ".isr_vector", ".ARM")):
            comp_flash[comp] = comp_flash.get(comp, 0) + size
        elif sec.startswith(".data"):
            comp_flash[comp] = comp_flash.get(comp, 0) + size
            comp_ram[comp] = comp_ram.get(comp, 0) + size
        elif sec.startswith((".bss", "COMMON")):
            comp_ram[comp] = comp_ram.get(comp, 0) + size
    return {"flash": dict(sorted(comp_flash.items())), "ram": dict(sorted(comp_ram.items()))}


def _component(origin: str) -> str:
    # with PMPM_FIRMWARE_LTO only the controller library is link-time optimised: its code comes from ltrans objects
    if "libpmpm_controller.a" in origin or "libpmpm_controller_link.a" in origin or ".ltrans" in origin:
        return "controller+model (libpmpm_controller.a)"
    for lib, name in (("libm.a", "libm"), ("libc", "libc"), ("libgcc.a", "libgcc")):
        if lib in origin:
            return name
    for obj, name in (
        ("hal_qemu_replay", "HAL (QEMU replay)"),
        ("hal_stm32f4", "HAL (STM32F4)"),
        ("pmpm_link", "link"),
        ("pmpm_watchdog", "watchdog"),
        ("startup_cm4", "startup"),
        ("startup_stm32f4", "startup"),
        ("main_pil.c", "main"),
        ("main.c", "main"),
    ):
        if obj in origin:
            return name
    return "other"


def _undefined_in_objects(objs: list[str]) -> set[str]:
    """Undefined symbols of the objects' machine code, by readelf: nm would read a fat LTO object's IR symbol
    table through the linker plugin (builtins such as fmaf that the code never calls)."""
    out = set()
    for ln in _tool("arm-none-eabi-readelf", "-sW", *objs).splitlines():
        w = ln.split()
        if len(w) >= 8 and w[6] == "UND" and w[0].endswith(":"):
            out.add(w[7])
    return out


def symbol_check(build_dir: Path, elf: Path) -> dict:
    """Soft-double and double-libm symbols: undefined in the objects, and defined in the image."""
    objs = [str(p) for p in sorted(build_dir.glob("CMakeFiles/*/**/*.obj"))]

    def bad(name: str) -> bool:
        return bool(SOFT_DOUBLE.match(name)) or name in DOUBLE_LIBM

    undefined_all = _undefined_in_objects(objs)
    undefined = {name for name in undefined_all if bad(name)}
    linked = set()
    for ln in _tool("arm-none-eabi-nm", str(elf)).splitlines():
        w = ln.split()
        if len(w) == 3 and bad(w[2]):
            linked.add(w[2])
    float_libm = {name + "f" for name in DOUBLE_LIBM}
    libm = sorted(undefined_all & float_libm)
    return {"undefined_in_objects": sorted(undefined), "linked_in_image": sorted(linked), "float_libm_used": libm}


_FUNC = re.compile(r"^([0-9a-f]+) <([^>]+)>:$")
_INSN = re.compile(r"^\s+([0-9a-f]+):\s+(\S+)\s*(.*)$")


def _reglist_bytes(regs: str) -> int:
    n = 0
    for part in regs.strip("{} ").split(","):
        part = part.strip()
        if not part:
            continue
        size = 8 if part.startswith("d") else 4
        if "-" in part:
            a, b = part.split("-")
            n += (int(b[1:]) - int(a[1:]) + 1) * size
        else:
            n += size
    return n


def stack_analysis(build_dir: Path, elf: Path) -> dict:
    """Worst-case stack depth over the call graph of the linked image.

    Frames: the -fstack-usage figure (*.su) for the project's functions (for link-time optimised code, the
    .su GCC writes at the link), else the prologue of the disassembly (push, vpush, sub sp) for library
    functions; "frame_source" says which, per function of the chain. Edges: direct bl and tail-call b to a
    function's entry. An indirect call, recursion or a dynamic frame would make the result a lower
    bound: they are listed under "unresolved" ("complete" is then false).
    """
    su: dict[str, tuple[int, str]] = {}
    # the objects' frames, and those of the link-time optimised code (PMPM_FIRMWARE_LTO): its ltrans units,
    # when the map shows this link made them (a stale file of an earlier LTO link would otherwise count)
    # (not another image's objects: the build folder holds every image, and a function of the same name, e.g. the
    # other image's main, would otherwise count with the larger of the two frames)
    files = [
        p
        for p in build_dir.glob("CMakeFiles/**/*.su")
        if not any(d.startswith("pmpm_fw_") and d != elf.stem + ".dir" for d in p.relative_to(build_dir).parts)
    ]
    map_path = elf.with_suffix(".map")
    if map_path.exists() and ".ltrans" in map_path.read_text(errors="replace"):
        files += sorted(elf.parent.glob(elf.name + ".ltrans*.su"))
    for path in files:
        for ln in path.read_text().splitlines():
            parts = ln.split("\t")
            if len(parts) == 3:
                name = parts[0].rsplit(":", 1)[-1]
                size, kind = int(parts[1]), parts[2]
                if name not in su or su[name][0] < size:
                    su[name] = (size, kind)
    funcs: dict[str, dict] = {}
    starts: dict[int, str] = {}
    cur = None
    insns = []
    for ln in _tool("arm-none-eabi-objdump", "-d", "--no-show-raw-insn", str(elf)).splitlines():
        m = _FUNC.match(ln)
        if m:
            cur = {"calls": set(), "prologue": 0, "n": 0, "indirect": False}
            funcs[m.group(2)] = cur
            starts[int(m.group(1), 16)] = m.group(2)
            continue
        m = _INSN.match(ln)
        if m and cur is not None:
            insns.append((cur, m.group(2), m.group(3).split(";")[0].split("@")[0].strip()))
    conds = ("eq", "ne", "cs", "cc", "hs", "lo", "mi", "pl", "vs", "vc", "hi", "ls", "ge", "lt", "gt", "le", "al")
    for cur, op, args in insns:
        cur["n"] += 1
        base = op.split(".")[0]
        if cur["n"] <= 24:  # the prologue
            if base in ("push", "vpush") or (base == "stmdb" and args.startswith("sp!")):
                cur["prologue"] += _reglist_bytes(args[args.index("{") :] if "{" in args else "")
            elif base in ("sub", "subw") and args.replace(" ", "").startswith(("sp,#", "sp,sp,#")):
                cur["prologue"] += int(args.split("#")[-1], 0)
        target = None
        t = re.match(r"^([0-9a-f]+)(\s|$)", args)
        if t:
            target = int(t.group(1), 16)
        if base in ("bl", "blx"):
            if target is None:
                cur["indirect"] = True
            elif target in starts:
                cur["calls"].add(starts[target])
        elif base == "b" or (base.startswith("b") and base[1:] in conds) or base in ("cbz", "cbnz"):
            if target is not None and target in starts:
                cur["calls"].add(starts[target])  # a tail call
        elif (base == "bx" and args != "lr") or (base == "mov" and args.replace(" ", "").startswith("pc,")):
            cur["indirect"] = True
    frames = {}
    for name, f in funcs.items():
        f["calls"].discard(name)  # pmpm_powf of a negative x calls itself once, for |x|
        # a clone's symbol carries a number the .su line does not (pmpm_powf.constprop.0: pmpm_powf.constprop)
        key = name if name in su else re.sub(r"\.\d+$", "", name)
        if key in su:
            su[name] = su[key]
        frames[name] = su[name][0] if name in su else f["prologue"]
    memo: dict[str, tuple[int, list[str], set]] = {}

    def worst(name: str, path: tuple) -> tuple[int, list[str], set]:
        if name in memo:
            return memo[name]
        if name in path:
            return 0, [], {f"recursion through {name}"}
        f = funcs.get(name)
        if f is None:
            return 0, [], {f"{name}: not in the image"}
        best, chain = 0, []
        notes = set()
        if f["indirect"]:
            notes.add(f"{name}: indirect call")
        if name in su and su[name][1] != "static":
            notes.add(f"{name}: {su[name][1]} frame")
        for c in sorted(f["calls"]):
            d, ch, n = worst(c, path + (name,))
            notes |= n
            if d > best:
                best, chain = d, ch
        out = (frames[name] + best, [name] + chain, notes)
        memo[name] = out
        return out

    roots = {}
    for root in ("Reset_Handler", "pmpm_ctrl_step"):
        d, chain, notes = worst(root, ())
        roots[root] = {
            "bytes": d,
            "chain": [f"{c} ({frames.get(c, 0)})" for c in chain],
            "frame_source": [".su" if c in su else "prologue" for c in chain],
            "complete": not notes,
            "unresolved": sorted(notes),
        }
    return roots
