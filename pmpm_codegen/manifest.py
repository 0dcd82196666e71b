"""The generated folder's manifest.json, typed: what every consumer of a generated folder reads from it.

`pmpm-codegen generate` writes it (pipeline.py: the resolved config ``si`` with its derived values and design,
the exported functions with their ports and operation counts, the config's sha256, the generator's versions and
every file's sha256). Read it with ``Manifest.load(gen)`` rather than as raw JSON.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

from .errors import UserError


@dataclass(frozen=True)
class Manifest:
    path: Path
    data: dict

    @classmethod
    def load(cls, gen) -> Manifest:
        """The manifest of the generated folder ``gen``; UserError naming it when it is missing or unreadable."""
        path = Path(gen) / "manifest.json"
        try:
            data = json.loads(path.read_text())
        except FileNotFoundError:
            raise UserError(f"{path} not found: run `pmpm-codegen generate --out {gen}` first") from None
        except (OSError, ValueError) as e:
            raise UserError(f"{path}: unreadable ({e}): regenerate it with `pmpm-codegen generate`") from None
        return cls(path, data)

    @property
    def si(self) -> dict:
        """The resolved config the folder was generated from (config.py's ``si``: sections, derived, design)."""
        return self.data["config"]

    @property
    def n_q(self) -> int:
        """Task channels: 2 (roll, pitch) or 3 (with yaw)."""
        return self.si["derived"]["n_q"]

    @property
    def sample_time(self) -> float:
        """control.sample_time, s."""
        return self.si["control"]["sample_time"]

    @property
    def config_sha256(self) -> str:
        return self.data["config_sha256"]

    @property
    def board(self) -> dict | None:
        """The board file the STM32F4 HAL was rendered for (boardfile.Board.manifest: file, sha256, its tables);
        None in a folder generated before there was one."""
        return self.data.get("board")

    @property
    def functions(self) -> list[dict]:
        """The exported functions (export/functions.py's table): name, inputs and outputs with their sizes, ..."""
        return self.data["functions"]

    def function(self, name: str) -> dict:
        return next(f for f in self.functions if f["name"] == name)
