"""The package's import graph has no circle (issue 18): every import of a module of pmpm_codegen by another,
at module level and inside functions, read from the source with ast; a strongly connected component of more
than one module is a circle, and the test names it with the imports that close it."""

from __future__ import annotations

import ast
from pathlib import Path

PKG = Path(__file__).resolve().parent.parent / "pmpm_codegen"


def _modules() -> dict[str, Path]:
    out = {}
    for p in PKG.rglob("*.py"):
        parts = p.relative_to(PKG.parent).with_suffix("").parts
        name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
        out[name] = p
    return out


def import_graph() -> dict[str, set[str]]:
    """module -> the package's modules it imports (``from . import x`` names the submodule x where there is one)."""
    mods = _modules()
    graph: dict[str, set[str]] = {m: set() for m in mods}
    for m, path in mods.items():
        pkg = m if path.name == "__init__.py" else m.rsplit(".", 1)[0]
        for node in ast.walk(ast.parse(path.read_text())):
            targets = []
            if isinstance(node, ast.ImportFrom):
                base = pkg.split(".")[: len(pkg.split(".")) - node.level + 1] if node.level else []
                mod = ".".join(base + ([node.module] if node.module else [])) if node.level else (node.module or "")
                targets = [f"{mod}.{a.name}" if f"{mod}.{a.name}" in mods else mod for a in node.names]
            elif isinstance(node, ast.Import):
                targets = [a.name for a in node.names]
            # a module importing its own package's __init__ is not a circle through that package
            graph[m] |= {t for t in targets if t in mods and t != m and not m.startswith(t + ".")}
    return graph


def circles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Strongly connected components of more than one module (Tarjan, iterative)."""
    index, low, on, stack, out, counter = {}, {}, set(), [], [], [0]
    for root in sorted(graph):
        if root in index:
            continue
        work = [(root, iter(sorted(graph[root])))]
        index[root] = low[root] = counter[0]
        counter[0] += 1
        stack.append(root)
        on.add(root)
        while work:
            v, it = work[-1]
            for w in it:
                if w not in index:
                    index[w] = low[w] = counter[0]
                    counter[0] += 1
                    stack.append(w)
                    on.add(w)
                    work.append((w, iter(sorted(graph[w]))))
                    break
                if w in on:
                    low[v] = min(low[v], index[w])
            else:
                work.pop()
                if work:
                    low[work[-1][0]] = min(low[work[-1][0]], low[v])
                if low[v] == index[v]:
                    comp = []
                    while True:
                        w = stack.pop()
                        on.discard(w)
                        comp.append(w)
                        if w == v:
                            break
                    if len(comp) > 1:
                        out.append(sorted(comp))
    return out


def test_no_import_circle():
    g = import_graph()
    found = circles(g)
    assert not found, [{m: sorted(t for t in g[m] if t in c) for m in c} for c in found]


def test_the_circle_finder_finds_a_circle():
    """The check can fail: a graph with a circle a -> b -> c -> a beside an acyclic d -> a."""
    assert circles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
    assert circles({"a": {"b"}, "b": set()}) == []
    # and the package's graph is read (campaign imports the experiments module for run_one)
    g = import_graph()
    assert "pmpm_codegen.build" in g["pmpm_codegen.sim.experiments"]
    assert "pmpm_codegen.sim.experiments" in g["pmpm_codegen.sim.campaign"]


#: the command modules import their domain inside `run`, so that `--help` starts without numpy or SymPy
#: (pmpm_codegen/commands/__init__.py says so); everywhere else the package's modules are imported at the top
LOCAL_IMPORTS_ALLOWED = ("pmpm_codegen.commands",)


def local_imports(source: str) -> list[int]:
    """Lines of the imports of the package's own modules (relative, or ``pmpm_codegen...``) inside a function."""
    out = []
    for fn in ast.walk(ast.parse(source)):
        if isinstance(fn, (ast.FunctionDef, ast.AsyncFunctionDef)):
            for node in ast.walk(fn):
                own = isinstance(node, ast.ImportFrom) and (
                    node.level or (node.module or "").startswith("pmpm_codegen")
                )
                own = own or (
                    isinstance(node, ast.Import) and any(a.name.startswith("pmpm_codegen") for a in node.names)
                )
                if own:
                    out.append(node.lineno)
    return sorted(set(out))


def test_own_modules_are_imported_at_the_top():
    """No function-local import of the package's own modules (they hide the import graph), but in commands/."""
    found = [
        f"{path.relative_to(PKG.parent)}:{line}"
        for m, path in sorted(_modules().items())
        if not m.startswith(LOCAL_IMPORTS_ALLOWED)
        for line in local_imports(path.read_text())
    ]
    assert not found, found


def test_the_local_import_finder_finds_one():
    """The check can fail: a relative and an absolute import inside functions, not one at the top or of numpy."""
    src = (
        "from . import a\nimport numpy\n\ndef f():\n    from .b import c\n    import numpy\n\n\n"
        "def g():\n    import pmpm_codegen.x\n"
    )
    assert local_imports(src) == [5, 10]
