"""Map a table's columns to the quantities a reader needs ("roles").

Each role is recognised by its name (with the usual synonyms) and by its unit;
the user's ``columns=`` and ``units=`` overrides win over detection.  When a
file is ambiguous the error lists what was found and how to pass ``columns=``.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from ..errors import DataError
from ..units import Unit, UnitError, parse_unit
from .table import Column, shorten


@dataclass(frozen=True)
class Role:
    name: str
    patterns: tuple[str, ...]          # regexes on the normalised column name
    quantities: tuple[str, ...]        # unit quantities accepted ('' = no unit given)
    by_unit: tuple[str, ...] = ()      # unit quantities that identify it without a name
    required: bool = True
    exclude: tuple[str, ...] = ("fit", "model")


@dataclass
class Mapped:
    """A column assigned to a role, with its unit parsed."""

    role: str
    column: Column
    unit: Unit | None

    def describe(self) -> dict:
        return {"column": self.column.label or f"#{self.column.index}",
                "index": self.column.index,
                "unit": self.unit.text if self.unit else None,
                "si_unit": self.unit.si_symbol if self.unit else None}


_SEGMENT_PREFIX = re.compile(r"^(extend|approach|trace|retract|retrace|ext|ret)\b[ _:-]*")


@lru_cache(maxsize=4096)   # each kind's detection normalises the same names again
def normalise_name(name: str) -> str:
    """A column name as role patterns see it.

    Parameters
    ----------
    name : str
        The column's name, e.g. 'Amplitude [AVG]_Ext'.

    Returns
    -------
    str
        Lower case, '[...]' dropped, '_-.' as spaces, runs of spaces as one:
        'amplitude ext'.
    """
    t = _drop_bracketed(name.lower())
    t = re.sub(r"[_\-.]+", " ", t)
    return re.sub(r"\s+", " ", t).strip()


def _drop_bracketed(text: str) -> str:
    """Each '[...]' (to the first ']') as a space, like re.sub(r"\\[[^\\]]*\\]", " ")
    but linear: that pattern rescans the rest of the text at every unclosed '['."""
    parts, pos = [], 0
    while True:
        opening = text.find("[", pos)
        closing = text.find("]", opening + 1) if opening >= 0 else -1
        if closing < 0:
            break
        parts.extend((text[pos:opening], " "))
        pos = closing + 1
    parts.append(text[pos:])
    return "".join(parts)


def segment_prefix(name: str) -> tuple[str | None, str]:
    """'Extend Z-Sense' -> ('approach', 'z sense')."""
    t = normalise_name(name)
    match = _SEGMENT_PREFIX.match(t)
    if not match:
        return None, t
    word = match.group(1)
    seg = "approach" if word in ("extend", "approach", "trace", "ext") else "retract"
    return seg, t[match.end():].strip()


def _unit_of(column: Column, override, source=None) -> Unit | None:
    text = override if override is not None else column.unit
    if text is None:
        return None
    try:
        return parse_unit(text)
    except UnitError as exc:
        raise DataError(f"unknown unit {shorten(text)} of column {shorten(column.label)} "
                        f"({shorten(str(exc), 120, quote=False)})", source=source) from None


_NOT_A_GAIN = ("angle", "frequency", "angular_frequency", "time")


def _accepts(role: Role, unit: Unit | None) -> bool:
    if unit is None:
        return True
    if "*" in role.quantities:
        return unit.quantity not in _NOT_A_GAIN
    return (unit.quantity or "?") in role.quantities


def map_columns(columns: list[Column], roles: list[Role], *, source, overrides=None,
                units=None, kind: str, names=None) -> dict[str, Mapped]:
    """Assign columns to roles; raise DataError naming what was found when it can't."""
    overrides = _normalise_overrides(overrides, roles, source)
    units = dict(units or {})
    names = names or {c.index: normalise_name(c.name) for c in columns}
    result: dict[str, Mapped] = {}
    taken: set[int] = set()
    for role in roles:
        column = None
        if role.name in overrides:
            column = _find_column(columns, overrides[role.name], source, role.name)
        else:
            column = _detect(role, columns, names, taken, units)
        if column is None:
            _unknown_unit_check(role, columns, source)
            if role.required:
                raise DataError(_missing_message(role, columns, kind), source=source)
            continue
        unit = _unit_of(column, units.get(role.name, units.get(column.name)), source)
        if unit is None and column.unparsed_unit is not None:
            _unknown_unit(column, role, source)
        if not _accepts(role, unit) and role.name not in overrides:
            raise DataError(f"column {column.label!r} looks like {role.name} but its unit "
                            f"{unit.text!r} is not a {' or '.join(role.quantities)}",
                            source=source)
        taken.add(column.index)
        result[role.name] = Mapped(role.name, column, unit)
    return result


def _unknown_unit_check(role: Role, columns, source) -> None:
    """A column named like the role but with a unit afmid does not know: say so."""
    for col in columns:
        if col.unparsed_unit is None:
            continue
        base = normalise_name(col.name[:col.name.rindex(col.unparsed_unit) - 1])
        if any(re.fullmatch(p, base) for p in role.patterns):
            _unknown_unit(col, role, source)


def _unknown_unit(col: Column, role: Role, source):
    raise DataError(f"unknown unit {shorten(col.unparsed_unit)} in column {shorten(col.name)} "
                    f"(read as {role.name}); pass units={{'{role.name}': 'UNIT'}} "
                    "with a unit such as nm, V, nN, s, kHz, deg, dB or V^2/Hz", source=source)


def _normalise_overrides(overrides, roles, source) -> dict:
    if overrides is None:
        return {}
    if isinstance(overrides, (list, tuple)):
        return {name: i for i, name in enumerate(overrides) if name}
    known = {r.name for r in roles}
    unknown = set(overrides) - known
    if unknown:
        raise DataError(f"columns= names unknown roles {sorted(unknown)}; this reader "
                        f"knows {sorted(known)}", source=source)
    return dict(overrides)


def _find_column(columns, key, source, role) -> Column:
    if isinstance(key, (int, np.integer)):
        if 0 <= key < len(columns):
            return columns[key]
        raise DataError(f"columns={{'{role}': {key}}}: the file has {len(columns)} columns",
                        source=source)
    wanted = normalise_name(str(key))
    for col in columns:
        if wanted in (normalise_name(col.name), normalise_name(col.label)):
            return col
    raise DataError(f"columns={{'{role}': {key!r}}}: no such column; found "
                    f"{[c.label for c in columns]}", source=source)


def _detect(role: Role, columns, names, taken, units) -> Column | None:
    for col in columns:
        name = names[col.index]
        if col.index in taken or not name:
            continue
        if any(re.search(x, name) for x in role.exclude):
            continue
        if any(re.fullmatch(p, name) for p in role.patterns):
            unit = _safe_unit(col, units.get(role.name, units.get(col.name)))
            if _accepts(role, unit):
                return col
    for col in columns:
        if col.index in taken or any(re.search(x, names[col.index]) for x in role.exclude):
            continue
        unit = _safe_unit(col, units.get(col.name))
        if unit is not None and unit.quantity in role.by_unit:
            return col
    return None


def _safe_unit(col, override):
    try:
        return _unit_of(col, override)
    except DataError:
        return None


def list_columns(columns, most: int = 8) -> str:
    names = [shorten(c.label) if c.label else f"#{c.index} (unnamed)" for c in columns]
    more = f", ... {len(names) - most} more" if len(names) > most else ""
    return ", ".join(names[:most]) + more


def name_matches(columns, roles) -> int:
    """How many roles some column is named like: how plausible a kind is for a table."""
    names = [normalise_name(segment_prefix(c.name)[1]) for c in columns]
    return sum(any(re.fullmatch(p, n) for p in r.patterns for n in names if n) for r in roles)


def _missing_message(role: Role, columns, kind: str) -> str:
    found = list_columns(columns)
    return (f"cannot tell which column is the {role.name} of this {kind} file; found "
            f"{len(columns)} columns: {found}. Pass columns={{'{role.name}': NAME_OR_INDEX, ...}}"
            f" (and units={{'{role.name}': 'UNIT'}} if the header has none)")


def column_values(mapped: Mapped, data: np.ndarray, *, default_unit: str | None = None,
                  source=None) -> np.ndarray:
    """The column's values in SI (a missing unit falls back to ``default_unit``)."""
    values = data[:, mapped.column.index]
    unit = mapped.unit
    if unit is None:
        if default_unit is None:
            raise DataError(f"column {mapped.column.label!r} ({mapped.role}) has no unit; "
                            f"pass units={{'{mapped.role}': 'UNIT'}}", source=source)
        unit = parse_unit(default_unit)
        mapped.unit = unit
    return unit.to_si(values)
