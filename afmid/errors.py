"""Errors that afmid raises for people: each names the file (or curve) and the reason."""

from __future__ import annotations

from pathlib import Path


class AfmidError(Exception):
    """Base class of every error afmid raises on purpose."""


def _where(source, line=None, column=None) -> str:
    parts = []
    if source is not None:
        parts.append(str(source))
    if line is not None:
        parts.append(f"line {line}")
    if column is not None:
        parts.append(f"column {column!r}" if isinstance(column, str) else f"column {column}")
    return ", ".join(parts)


class DataError(AfmidError, ValueError):
    """Input that cannot be read or does not make physical sense.

    ``source`` is the file (or a description of the array input), ``line`` the
    1-based line in that file and ``column`` the column name or index, when
    they apply.
    """

    def __init__(self, reason: str, *, source=None, line=None, column=None):
        self.reason = reason
        self.source = str(source) if isinstance(source, Path) else source
        self.line = line
        self.column = column
        where = _where(self.source, line, column)
        super().__init__(f"{where}: {reason}" if where else reason)


class FitError(AfmidError, RuntimeError):
    """A fit that cannot be done or did not converge; never reported as a result."""

    def __init__(self, reason: str, *, source=None):
        self.reason = reason
        self.source = source
        super().__init__(f"{source}: {reason}" if source else reason)
