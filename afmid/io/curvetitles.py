"""Curves in (x, y) column pairs under rows of curve titles.

Audio Precision's export writes ``X,Y`` pairs, one per trace, under rows of merged
title cells; Gwyddion's graph text export writes a row of curve descriptions over the
graph's axis labels repeated per curve (``Time  Z  Time  Z``) and bracketed units.  Each
curve's y is named by its titles, each x by the quantity of its unit.
"""

from __future__ import annotations

import re

from ..units import try_parse_unit
from .rewrite import columns_line, number_cell, split_cells
from .vocabulary import DIRECTION_WORDS, fix_micro, is_unit

__all__ = ["unbracket", "xy_pairs"]


def unbracket(cell: str) -> str:
    """'[nm]' or '(nm)' -> 'nm': a units row's cells in brackets (Gwyddion, PicoScope).

    Parameters
    ----------
    cell : str
        One cell of a units row.

    Returns
    -------
    str

    Examples
    --------
    >>> unbracket(" [µm] "), unbracket("V")
    ('µm', 'V')
    """
    cell = cell.strip()
    if len(cell) > 1 and cell[0] + cell[-1] in ("[]", "()"):
        return cell[1:-1].strip()
    return cell


_AXIS_NAMES = {"frequency": "frequency", "time": "time"}


def xy_pairs(above, ncols: int, sep):
    """Name columns written in (x, y) pairs, one pair per curve, under curve titles.

    The pairs row is ``X,Y`` repeated (Audio Precision: 'Gain,,Phase,' then 'Ch1,,Ch1,'
    over 'X,Y,X,Y' and a units row 'Hz,dB,Hz,deg') or a plot's axis labels repeated per
    curve under a row of curve titles aligned with the pairs (Gwyddion's graph export).
    X and Y are the axes of a plot here, not a lock-in's real and imaginary parts: each
    Y is named by its titles, each X by the quantity of its unit (a frequency, a time),
    else by its titles and 'X'.

    Parameters
    ----------
    above : list of str
        The lines above the first data row.
    ncols : int
        The data's column count.
    sep : str or None
        The data's delimiter (None: blanks).

    Returns
    -------
    (dict, str) or None
        The lines to replace (line index -> new text) and the structure's name; None
        when the lines above hold no such pairs.

    Examples
    --------
    >>> above = ["Drive,,Sensor,", "Time,Z,Time,Z", "s,V,s,um"]
    >>> replace, _ = xy_pairs(above, 4, ",")
    >>> replace[1].split("\\t")
    ['# columns: time (s)', 'Drive (V)', 'time (s)', 'Sensor (um)']
    """
    rows = [(i, *split_cells(ln)) for i, ln in enumerate(above) if ln.strip()]
    at = next((k for k in range(len(rows) - 1, max(len(rows) - 3, -1), -1)
               if rows[k][2] == sep and (_is_xy_row(rows[k][1], ncols)
                                         or _is_pairs_row(rows[k][1], ncols))), None)
    if at is None:
        return None
    units = [""] * ncols
    below = rows[at + 1:]
    if below:
        cells = [unbracket(c) for c in below[0][1]] + [""] * (ncols - len(below[0][1]))
        if len(below) > 1 or len(cells) != ncols or not all(not c or is_unit(c) for c in cells):
            return None
        units = [fix_micro(c) for c in cells]
    titles, used = [[""] * ncols], [i for i, _, _ in rows[at:at + 2]]
    pair_starts = _cell_starts(above[rows[at][0]])[::2] if sep is None else None
    for i, cells, s_row in rows[max(at - 3, 0):at]:
        if sep is None:     # blank-aligned: a title starts where its pair starts
            cells = _aligned_titles(above[i], pair_starts)
        elif s_row != sep or len(cells) > ncols:
            continue
        if cells is None or any(c and number_cell(c, sep) for c in cells):
            continue
        used.append(i)
        titles.append([cells[j - j % 2] if j - j % 2 < len(cells) else "" for j in range(ncols)])
    if not _is_xy_row(rows[at][1], ncols) and (len(titles) == 1 or any(
            c.strip().lower() in DIRECTION_WORDS for t in titles for c in t)):
        return None         # no titles, or segments' ('Approach,,Retract,'): not curves
    names = []
    for j in range(ncols):
        title = " ".join(t[j].strip() for t in titles if t[j].strip())
        quantity = try_parse_unit(units[j]).quantity if units[j] and try_parse_unit(
            units[j]) else None
        if j % 2 == 0:
            names.append(_AXIS_NAMES.get(quantity) or f"{title} X".strip())
        else:
            names.append(title or "Y")
    replace = dict.fromkeys(used, "")
    replace[rows[at][0]] = columns_line(names, units)
    return replace, "X,Y column pairs under rows of trace titles"


def _is_xy_row(cells, ncols) -> bool:
    return (len(cells) == ncols and ncols >= 4 and ncols % 2 == 0
            and all(c.strip().upper() == "XY"[j % 2] for j, c in enumerate(cells)))


def _is_pairs_row(cells, ncols) -> bool:
    """A plot's axis labels repeated per curve ('Time  Z  Time  Z': Gwyddion's graph
    export), two different words over every pair."""
    names = [c.strip().lower() for c in cells]
    return (len(names) == ncols and ncols >= 4 and ncols % 2 == 0 and names[0] != names[1]
            and all(n and n == names[j % 2] for j, n in enumerate(names))
            and not any(number_cell(c, None) for c in cells)
            and not all(is_unit(unbracket(c)) for c in cells))


def _cell_starts(line: str) -> list[int]:
    return [m.start() for m in re.finditer(r"\S+", line)]


def _aligned_titles(line: str, pair_starts: list[int]) -> list[str] | None:
    """A blank-aligned titles row (titles apart by two blanks or more) as one cell per
    column, each title at the first column of the pair it starts over; None when a
    title starts nowhere near a pair."""
    cells = [""] * (2 * len(pair_starts))
    for m in re.finditer(r"\S+(?: \S+)*", line):
        k = next((k for k, at in enumerate(pair_starts) if abs(m.start() - at) <= 1), None)
        if k is None:
            return None
        cells[2 * k] = m.group(0)
    return cells
