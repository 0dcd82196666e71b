"""The exported functions evaluated in CasADi's virtual machine, straight from the SymPy model.

`CasadiLibrary` has the interface the tests use of `pmpm_codegen.bindings.Library` (``manifest``
and ``call``): each function is derived and translated on first use by the same
`export.codegen.build_function` that feeds the C, so that a mutant of pmpm_codegen/model/ is
seen by the identity tests and the reference comparison without regenerating and building C.
"""

from __future__ import annotations

import casadi as ca
import numpy as np

from pmpm_codegen.export import codegen, functions


def _port(p):
    return {"name": p.name, "rows": p.rows, "cols": p.cols, "size": p.size}


class CasadiLibrary:
    precision = "double"

    def __init__(self, si: dict):
        self.si = si
        self.specs = {s.name: s for s in functions.table(si)}
        self.manifest = {
            "config": si,
            "functions": [
                {
                    "name": s.name,
                    "group": s.group,
                    "inputs": [_port(p) for p in s.inputs],
                    "outputs": [_port(p) for p in s.outputs],
                }
                for s in self.specs.values()
            ],
        }
        self.n_q = si["derived"]["n_q"]
        self._fn: dict[str, ca.Function] = {}

    def function(self, name: str) -> ca.Function:
        if name not in self._fn:
            self._fn[name] = codegen.build_function(self.specs[name], self.si).function
        return self._fn[name]

    def call(self, name: str, *args, **kwargs) -> dict:
        spec = self.specs[name]
        if kwargs:
            args = [kwargs[p.name] for p in spec.inputs]
        if len(args) != len(spec.inputs):
            raise TypeError(f"{name} takes {len(spec.inputs)} inputs, got {len(args)}")
        dm = []
        for p, a in zip(spec.inputs, args):
            arr = np.asarray(a, float)
            if arr.size == 1 and p.size > 1:
                arr = np.full(p.size, arr.item())
            dm.append(ca.DM(arr.reshape(p.rows, p.cols)) if p.cols > 1 else ca.DM(arr.reshape(-1)))
        outs = self.function(name).call(dm)
        res = {}
        for p, o in zip(spec.outputs, outs):
            v = np.array(o.full(), float)
            res[p.name] = v if p.cols > 1 else v.reshape(-1)
        return res
