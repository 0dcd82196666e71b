"""The errors the toolchain expects, in one low module that every layer may import.

The CLI (``cli.py``) maps them to exit statuses: :class:`ConfigError` and :class:`InputError` are
bad input (exit 2, one line naming the field or the file and the reason), :class:`UserError` is a
step that could not be done (a tool missing, a check failed to build; exit 1). Nothing here imports
from the rest of the package.
"""

from __future__ import annotations


class UserError(Exception):
    """An expected failure with a one-line explanation (exit 1)."""


class InputError(Exception):
    """Bad input other than a config (a log file, a design file, an option): one line, exit 2."""


class ConfigError(Exception):
    """A configuration problem; ``str(err)`` is one line naming the field and the reason (exit 2)."""

    def __init__(self, field: str, reason: str):
        super().__init__(f"{field}: {reason}")
        self.field = field
        self.reason = reason
