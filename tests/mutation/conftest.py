"""Fixtures of the mutation suites: ``lib`` is the SymPy model evaluated through CasADi (no C).

A mutant of pmpm_codegen/model/ changes what `CasadiLibrary` computes at once; the committed
generated/ C (what tests/conftest.py's ``lib`` opens) would change only after regeneration.
"""

from __future__ import annotations

import pytest


@pytest.fixture(scope="session")
def lib(si):
    from .casadi_lib import CasadiLibrary

    return CasadiLibrary(si)
