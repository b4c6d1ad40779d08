"""A section of the file that lists the columns' units (``[units]`` / ``t = s``).

A program that writes its columns under short names may state their units in a
section of their own, before or after the data: a ``[units]`` (or ``[Units]``,
``[column units]``) line, then one item per column, the column's name as the key and
its unit as the value (``t = s``, ``u = V``, ``y = um``).  Each item whose key is the
name of a column that states no unit, and whose value is a unit afmid reads, gives
that column the unit, with a warning.  An item naming no column, or whose value is no
unit, stays a header item and gives nothing; a column keeps a unit of its own, with a
warning when the section states another.  Items under any other section title
(``[settings]``) are no units.
"""

from __future__ import annotations

import bisect
import re
from dataclasses import replace

from ..units import try_parse_unit
from .tablemodel import Table
from .vocabulary import fix_micro

__all__ = ["units_section"]

# the title of a section of units: 'units', 'column units', 'channel units'
_TITLE = re.compile(r"\s*(?:(?:column|channel|signal)s?\s+)?units?\s*", re.IGNORECASE)


def units_section(table: Table, sections) -> None:
    r"""Give the columns of ``table`` the units a units section states, in place.

    Parameters
    ----------
    table : afmid.io.tablemodel.Table
        A parsed table; its blocks' columns and its warnings are updated.
    sections : sequence of (int, str)
        The file's section lines: (1-based line, title without its brackets), in file
        order.

    Returns
    -------
    None

    Examples
    --------
    >>> from afmid.io.table import parse_table
    >>> rows = "".join(f"{i} {2 * i}\n" for i in range(8))
    >>> text = "t y\n" + rows + "\n[units]\nt = s\ny = um\n"
    >>> [c.label for c in parse_table(text, "step.txt").blocks[0].columns]
    ['t (s)', 'y (um)']
    """
    stated = _stated_units(table, sections)
    if not stated:
        return
    for k, block in enumerate(table.blocks):
        columns = [_with_unit(c, stated, table) for c in block.columns]
        if columns != block.columns:
            table.blocks[k] = replace(block, columns=columns)


def _stated_units(table: Table, sections) -> dict[str, tuple[str, int]]:
    """Column name (lower case) -> (unit, line) from the items of every units section
    (the lines from its title to the next section title or data block); the first
    statement of a name counts.  One pass over the items, each placed by bisection:
    linear in the file however many sections it has."""
    titles = [(line, bool(_TITLE.fullmatch(title))) for line, title in sections]
    if not any(units for _, units in titles):
        return {}
    # every line that opens a part of the file: a section title (units or not) or a block
    opens = sorted(titles + [(b.first_line, False) for b in table.blocks])
    starts = [line for line, _ in opens]
    stated: dict[str, tuple[str, int]] = {}
    for item in table.meta:
        k = bisect.bisect_left(starts, item.line) - 1
        if k < 0 or not opens[k][1]:
            continue
        unit = fix_micro((item.unit or item.value).strip())
        if unit and try_parse_unit(unit) is not None:
            stated.setdefault(item.key.strip().lower(), (unit, item.line))
    return stated


def _with_unit(col, stated, table: Table):
    """The column with the unit the section states for its name (a warning either way
    when the unit is taken or differs from the column's own, which is kept)."""
    found = stated.get(col.name.strip().lower()) if col.name else None
    if found is None:
        return col
    unit, line = found
    if col.unit is None and col.unparsed_unit is None:
        table.warnings.append(f"column {col.name!r}: unit {unit} from the units section "
                              f"(line {line})")
        return replace(col, unit=unit)
    if col.unit is not None and _meaning(col.unit) != _meaning(unit):
        table.warnings.append(f"column {col.name!r}: the units section (line {line}) "
                              f"states {unit}, the column {col.unit}: kept {col.unit}")
    return col


def _meaning(unit: str):
    """What a unit means, whatever its spelling ('um' is 'µm'); None for no unit."""
    parsed = try_parse_unit(unit)
    return None if parsed is None else (parsed.scale, parsed.dims, parsed.offset,
                                        parsed.decibel)
