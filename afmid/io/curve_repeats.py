"""Where a force curve's z turns, and where another curve starts.

:func:`turning_point` finds the one reversal of a sweep (approach, then retract).
Several force curves in one file of segment blocks (a force map's text export: a
``# segment: extend`` and a ``# segment: retract`` block per curve, with or without
``# index:`` lines): the first curve is read and a warning names the others, as for
any repeated blocks.  Blocks of the same columns that each hold a whole curve, their
rows split by a label column naming both segments (a map saved curve by curve under
title lines, 'Direction' rows of Approach then Retract), are one curve each, and so are
runs of columns when one block's names are the same run two or more times over, each
naming both segments (curve sheets pasted side by side).  A z that starts again inside
one segment block is cut there, with a warning, never joined to the rows before it.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from ..data import APPROACH, MIN_POINTS, RETRACT
from .grammar import parse_name

__all__ = ["block_name", "curve_tables", "first_curve_blocks", "first_curve_table",
           "rows_before_restart", "segments_named", "turning_point"]

# A step against z's direction larger than this share of its whole range is z starting
# again (a second curve's ramp), not noise on the ramp.
_RESTART_SHARE = 0.5


def first_curve_blocks(blocks, warnings: list[str]) -> list:
    """The segment blocks of the file's first curve.

    A curve is a run of blocks with distinct segment labels: a block whose label the
    running curve already holds (a second ``extend`` after an extend and a retract, or
    after an extend alone) starts the next curve.  Blocks of other labels (a pause) are
    not passed here, so extend, pause, retract stays one curve.

    Parameters
    ----------
    blocks : list of afmid.io.tablemodel.Block
        The blocks labelled approach or retract, in file order.
    warnings : list of str
        Appended: how many curves were left out and the lines where each starts.

    Returns
    -------
    list of afmid.io.tablemodel.Block
        The blocks of the first curve (all of ``blocks`` when the labels never repeat).

    Examples
    --------
    >>> from types import SimpleNamespace as B
    >>> blocks = [B(segment=s, first_line=n, last_line=n + 80) for s, n in
    ...           [("approach", 5), ("retract", 90), ("approach", 180), ("retract", 270)]]
    >>> notes = []
    >>> [b.first_line for b in first_curve_blocks(blocks, notes)]
    [5, 90]
    >>> notes[0].startswith("2 curves of segment blocks")
    True
    """
    curves = _curves(blocks)
    if len(curves) > 1:
        _warn_left_out(curves, warnings)
    return curves[0]


def _several(curves) -> str:
    labels = ", ".join(b.segment for b in curves[0])
    return (f"{len(curves)} curves of segment blocks ({labels} each; a label starting "
            "again starts a curve)")


def _curves(blocks) -> list[list]:
    curves: list[list] = []
    for block in blocks:
        if not curves or any(b.segment == block.segment for b in curves[-1]):
            curves.append([])
        curves[-1].append(block)
    return curves


def curve_tables(table) -> list:
    r"""One table per curve of segment blocks in a file (a force map's text export).

    Curve k owns its blocks and the header items from the end of curve k-1 to its own
    end (a map's ``# index: 1``, ``# xPosition: 1e-06``, its segments' constants).  The
    header above the first curve is every curve's, except the keys a curve states again
    (the first curve's ``# index: 0`` is not the second's); a footer after every block
    is every curve's.  Each table after the first names its place in a warning.

    Parameters
    ----------
    table : afmid.io.tablemodel.Table
        The parsed file.

    Returns
    -------
    list of afmid.io.tablemodel.Table
        ``[table]`` when it holds one curve (or no labelled blocks).

    Examples
    --------
    >>> from afmid.io.table import parse_table
    >>> seg = "# segment: {}\n# columns: z deflection\n" + "".join(
    ...     f"{i} {max(0, i - 5)}\n" for i in range(10)) + "\n"
    >>> text = "# k: 0.1\n# x: 0\n" + seg.format("extend") + seg.format("retract") + (
    ...     "# x: 1\n" + seg.format("extend") + seg.format("retract"))
    >>> tables = curve_tables(parse_table(text, "map.txt"))
    >>> [[(m.key, m.value) for m in t.meta if m.key in ("k", "x")] for t in tables]
    [[('k', '0.1'), ('x', '0')], [('k', '0.1'), ('x', '1')]]
    """
    grouped = _column_group_tables(table)
    if grouped:
        return [dataclasses.replace(t, warnings=[
            *table.warnings, f"{_groups_said(table, len(grouped))}: this is curve {k + 1} "
            f"of {len(grouped)}"]) for k, t in enumerate(grouped)]
    curves = _file_curves(table)
    if len(curves) < 2:
        return [table]
    ends = [c[-1].last_line for c in curves]
    start = curves[0][0].first_line
    header = [m for m in table.meta if m.line < start]
    footer = [m for m in table.meta if m.line > ends[-1]]
    tables = []
    for k, end in enumerate(ends):
        mine = range(ends[k - 1] + 1 if k else 0, end + 1)
        own = [m for m in table.meta if m.line in mine and m.line >= start]
        restated = {m.key for m in own} if k else set()
        shared = [m for m in header if m.key not in restated]
        note = (f"{_said(curves)}: this is curve {k + 1} of {len(curves)}, data lines "
                f"{curves[k][0].first_line}-{end}")
        tables.append(dataclasses.replace(
            table, blocks=[b for b in table.blocks
                           if b.first_line in mine or b.first_line > ends[-1]],
            meta=shared + own + footer, warnings=[*table.warnings, note]))
    return tables


def first_curve_table(table, warnings: list[str]):
    r"""The table of the file's first curve of segment blocks.

    The blocks and header items after the first curve's last block, up to the last
    block of the curves left out, are those curves' (see :func:`curve_tables`).

    Parameters
    ----------
    table : afmid.io.tablemodel.Table
        The parsed file.
    warnings : list of str
        Appended (see :func:`first_curve_blocks`).

    Returns
    -------
    afmid.io.tablemodel.Table
        ``table`` itself when it holds one curve (or no labelled blocks), else a copy
        with only the first curve's blocks and header items.

    Examples
    --------
    >>> from afmid.io.table import parse_table
    >>> seg = "# segment: {}\n# columns: z deflection\n" + "".join(
    ...     f"{i} {max(0, i - 5)}\n" for i in range(10)) + "\n"
    >>> text = "# x: 0\n" + seg.format("extend") + seg.format("retract") + (
    ...     "# x: 1\n" + seg.format("extend") + seg.format("retract"))
    >>> notes = []
    >>> first = first_curve_table(parse_table(text, "map.txt"), notes)
    >>> len(first.blocks), [m.value for m in first.meta if m.key == "x"]
    (2, ['0'])
    """
    grouped = _column_group_tables(table)
    if grouped:
        warnings.append(f"{_groups_said(table, len(grouped))}: the first is read, "
                        f"{len(grouped) - 1} left out; read_force_curves() returns every "
                        "curve, read_force_curve(index=i) one")
        return dataclasses.replace(grouped[0], warnings=table.warnings)
    tables = curve_tables(table)
    if len(tables) == 1:
        return table
    _warn_left_out(_file_curves(table), warnings, table)
    return dataclasses.replace(tables[0], warnings=table.warnings)


def _column_period(block) -> int | None:
    """The number of columns of one curve when the block's names are the same names
    two or more times over, each run naming both segments side by side (curve sheets
    pasted side by side, `paste` of curve files): 'Z approach, F approach, Z retract,
    F retract' twice.  None otherwise: names that never repeat, pairs of an x and a y
    ('Z, Approach, Z, Retract'), a run naming one segment or none ('z, defl, z, defl'
    stays as it is)."""
    labels = [c.label for c in block.columns]
    n = len(labels)
    period = next((k for k in range(2, n // 2 + 1)
                   if n % k == 0 and labels == labels[:k] * (n // k)), None)
    if period is None or not {APPROACH, RETRACT} <= segments_named(block.columns[:period]):
        return None
    return period


def _column_group_tables(table) -> list | None:
    """One table per run of columns when the file's one block holds whole curves side by
    side (see :func:`_column_period`); each table has the file's header items and the
    run's columns as its one block.  None when the block is no such layout."""
    if len(table.blocks) != 1 or table.blocks[0].segment:
        return None
    block = table.blocks[0]
    period = _column_period(block)
    if period is None:
        return None
    tables = []
    for start in range(0, len(block.columns), period):
        run = block.columns[start:start + period]
        where = {c.index: j for j, c in enumerate(run)}
        part = dataclasses.replace(
            block, columns=[dataclasses.replace(c, index=j) for j, c in enumerate(run)],
            data=block.data[:, [c.index for c in run]],
            labels={where[i]: cells for i, cells in (block.labels or {}).items()
                    if i in where})
        tables.append(dataclasses.replace(table, blocks=[part]))
    return tables


def _groups_said(table, count: int) -> str:
    period = len(table.blocks[0].columns) // count
    return (f"{count} curves side by side under one names row (the same {period} column "
            f"names {count} times, each run approach and retract; curve k is columns "
            f"{period}(k-1)+1 to {period}k of the data)")


def _file_curves(table) -> list[list]:
    """The file's curves: runs of segment blocks (see :func:`first_curve_blocks`), or
    blocks that each hold a whole curve in rows labelled by segment."""
    curves = _curves([b for b in table.blocks if b.segment in (APPROACH, RETRACT)])
    if len(curves) < 2 and not any(b.segment for b in table.blocks):
        return (_row_labelled_curves(table.blocks) or _side_by_side_curves(table.blocks)
                or _ramp_curves(table.blocks) or curves)
    return curves


def _side_by_side_curves(blocks) -> list[list] | None:
    """One curve per block when two or more blocks of the same columns each hold both
    segments side by side, their columns named for approach and retract (NanoScope
    Analysis exports joined into one file, each under its own copy of the header:
    'Calc_Ramp_Ex_nm ... Defl_V_Rt'); None otherwise."""
    if len(blocks) < 2 or len({tuple(c.label for c in b.columns) for b in blocks}) != 1:
        return None
    if not {APPROACH, RETRACT} <= segments_named(blocks[0].columns) \
            or not _starts_again(blocks):
        return None
    return [[b] for b in blocks]


def segments_named(columns) -> set:
    """The segments a block's column names hold side by side.

    Each column's direction, and where only one is marked, the other by an unmarked
    twin of a marked column's name ('Deflection' beside 'Deflection [bwd]', Nanonis),
    as kind_force pairs them.

    Parameters
    ----------
    columns : list of afmid.io.tablemodel.Column
        A block's columns (or one curve's run of them).

    Returns
    -------
    set of str
        ``approach`` and/or ``retract``; empty when no name says a direction.

    Examples
    --------
    >>> from afmid.io.tablemodel import Column
    >>> sorted(segments_named([Column(0, "Z rel", "m"), Column(1, "Deflection", "V"),
    ...                        Column(2, "Deflection [bwd]", "V")]))
    ['approach', 'retract']
    >>> sorted(segments_named([Column(0, "Z rel", "m"), Column(1, "Current [bwd]", "A"),
    ...                        Column(2, "Deflection", "V")]))
    ['retract']
    """
    parsed = [parse_name(c.name) for c in columns]
    said = {p.direction for p in parsed} - {None}
    if len(said) == 1:
        marked = {p.base for p in parsed if p.direction}
        if any(not p.direction and p.base in marked for p in parsed):
            said.add(RETRACT if said == {APPROACH} else APPROACH)
    return said


def _ramp_curves(blocks) -> list[list] | None:
    """One curve per block when two or more blocks of the same columns each hold a
    whole ramp, their z going out and back (a script's loop writing one curve per
    block, gnuplot's index blocks): joined, z would go out and back again and again,
    which no one curve does.  None otherwise."""
    if len(blocks) < 2 or len({tuple(c.label for c in b.columns) for b in blocks}) != 1 \
            or any(b.labels for b in blocks):
        return None
    index = _z_index(blocks[0].columns)
    ramps = [b.data[:, index][np.isfinite(b.data[:, index])] for b in blocks]
    if any(len(z) < 2 * MIN_POINTS or turning_point(z) is None for z in ramps):
        return None
    return [[b] for b in blocks]


def _z_index(columns) -> int:
    """The column the grammar reads as z, else the first."""
    return next((c.index for c in columns if "z" in parse_name(c.name).quantities),
                columns[0].index)


def _starts_again(blocks) -> bool:
    """Whether each block's first column starts nearer where the block before started
    than where it ended: a repeat, not a long export cut into pages that go on."""
    firsts = [b.data[:, 0][np.isfinite(b.data[:, 0])] for b in blocks]
    if any(len(a) < 2 for a in firsts):
        return False
    return all(abs(b[0] - a[0]) < abs(b[0] - a[-1]) for a, b in zip(firsts, firsts[1:]))


def _row_labelled_curves(blocks) -> list[list] | None:
    """One curve per block when two or more blocks of the same columns each hold a
    text column whose cells name both segments (a force map saved curve by curve, each
    under its own title line: 'Direction' rows of Approach then Retract); None
    otherwise.  Only the distinct cells of a column are looked at."""
    if len(blocks) < 2 or len({tuple(c.label for c in b.columns) for b in blocks}) != 1:
        return None
    index = next((i for i in (getattr(blocks[0], "labels", None) or {})
                  if all(_names_both(b, i) for b in blocks)), None)
    if index is None:
        index = _segment_numbers(blocks)
    return None if index is None else [[b] for b in blocks]


def _segment_numbers(blocks) -> int | None:
    """The index of a numeric column named a segment that numbers two or more segments
    in every block (afmformats' 'segment' 0 and 1 in files joined one after another)."""
    for column in blocks[0].columns:
        if "segment" not in parse_name(column.name).quantities:
            continue
        values = [b.data[:, column.index] for b in blocks]
        if all(len(set(v[np.isfinite(v)].tolist())) >= 2 for v in values):
            return column.index
    return None


def _names_both(block, index: int) -> bool:
    cells = (getattr(block, "labels", None) or {}).get(index)
    if cells is None:
        return False
    said = {parse_name(str(c).strip().strip("'\"")).direction for c in dict.fromkeys(cells)}
    return {APPROACH, RETRACT} <= said


def _said(curves) -> str:
    if len(curves[0]) > 1 or curves[0][0].segment:
        return _several(curves)
    if curves[0][0].labels:
        return f"{len(curves)} curves, one per block (rows labelled approach and retract)"
    return f"{len(curves)} curves, one per block ({_whole_curve(curves[0][0])})"


def _whole_curve(block) -> str:
    """How an unlabelled block holds a whole curve."""
    if _segment_numbers([block]) is not None:
        return "a segment column numbering approach and retract"
    if {APPROACH, RETRACT} <= segments_named(block.columns):
        return "approach and retract columns side by side"
    return "a whole ramp of z, out and back"


def _warn_left_out(curves, warnings: list[str], table=None) -> None:
    if table is not None and not (len(curves[0]) > 1 or curves[0][0].segment
                                  or curves[0][0].labels):
        left = ", ".join(block_name(table, c[0], before[-1].last_line)
                         for before, c in zip(curves[:3], curves[1:4]))
        warnings.append(
            f"{len(curves)} data blocks with the same columns are repeated records, one "
            f"curve each ({_whole_curve(curves[0][0])}): read lines "
            f"{curves[0][0].first_line}-{curves[0][0].last_line}, left out {left}"
            f"{', ...' if len(curves) > 4 else ''}; read_force_curves() returns every "
            "curve, read_force_curve(index=i) one")
        return
    starts = ", ".join(str(c[0].first_line) for c in curves[1:])
    warnings.append(
        f"{_said(curves)}: the first (data lines {curves[0][0].first_line}-"
        f"{curves[0][-1].last_line}) is read, {len(curves) - 1} left out, their data "
        f"starting at line(s) {starts}; read_force_curves() returns every curve, "
        "read_force_curve(index=i) one")


def rows_before_restart(block, mapping, source, warnings: list[str]) -> np.ndarray:
    """A segment block's rows up to where its z starts again.

    z runs one way through a segment; a step back by more than half its range followed
    by rows running the same way again is a second ramp (another curve written into the
    same block).  Those rows are left out with a warning naming the line, never joined
    to the first ramp.

    Parameters
    ----------
    block : afmid.io.tablemodel.Block
        A labelled segment block.
    mapping : dict of str to Mapped
        The block's columns by role (``z`` used when present).
    source : str
        The file, for the warning.
    warnings : list of str
        Appended when rows are left out.

    Returns
    -------
    numpy.ndarray
        ``block.data`` itself when z never starts again, else its rows before the first
        restart.

    Examples
    --------
    >>> from types import SimpleNamespace as N
    >>> z = np.r_[np.linspace(0, 1, 10), np.linspace(0, 1, 10)]
    >>> block = N(data=np.c_[z, z], first_line=3, segment="approach")
    >>> mapping = {"z": N(column=N(index=0))}
    >>> notes = []
    >>> len(rows_before_restart(block, mapping, "f.txt", notes)), notes[0][:27]
    (10, 'the approach block (line 3)')
    """
    data = block.data
    if "z" not in mapping or len(data) < 4:
        return data
    z = data[:, mapping["z"].column.index]
    steps = np.diff(z)
    finite = np.isfinite(steps)
    if finite.sum() < 3:
        return data
    direction = np.sign(np.median(steps[finite]))
    span = np.nanmax(z) - np.nanmin(z)
    if direction == 0 or not span > 0:
        return data
    back = np.where(finite, -direction * steps, 0.0)
    restarts = np.flatnonzero(back > _RESTART_SHARE * span)
    if restarts.size == 0:
        return data
    cut = int(restarts[0]) + 1
    warnings.append(
        f"the {block.segment} block (line {block.first_line}) has z starting again "
        f"{restarts.size} time(s), first at its row {cut + 1}: another ramp written into "
        f"the block; its first {cut} rows are read, the rest left out (not joined)")
    return data[:cut]


def turning_point(z: np.ndarray) -> int | None:
    """Index of the extreme of z where the sweep reverses, or None for a one-way sweep.

    A reversal that goes back less than 5 % of the span, or leaves fewer than
    :data:`MIN_POINTS` points after it, is not one.

    Parameters
    ----------
    z : numpy.ndarray
        The piezo positions in record order.

    Returns
    -------
    int or None

    Examples
    --------
    >>> z = np.r_[np.linspace(0, 1, 20), np.linspace(1, 0, 20)]
    >>> turning_point(z), turning_point(np.linspace(0, 1, 20))
    (19, None)
    """
    i_max, i_min = int(np.argmax(z)), int(np.argmin(z))
    rise_fall = (z[i_max] - z[0]) + (z[i_max] - z[-1])
    fall_rise = (z[0] - z[i_min]) + (z[-1] - z[i_min])
    span = z.max() - z.min()
    k = i_max if rise_fall >= fall_rise else i_min
    back = min(abs(z[k] - z[0]), abs(z[k] - z[-1]))
    if span == 0 or back < 0.05 * span or len(z) - 1 - k < MIN_POINTS:
        return None
    return k


def block_name(table, block, after: int) -> str:
    r"""A block named in a message: 'lines a-b (the header line above it)'.

    The text of the last header line between it and the block before, when there is
    one ('Curve 2 of 3 (X 1, Y 0)', a step value 'Step: Drive amplitude = 0.2 V'): what
    tells a repeat from the first.

    Parameters
    ----------
    table : afmid.io.tablemodel.Table
        The parsed file (its header items).
    block : afmid.io.tablemodel.Block
        The block to name.
    after : int
        The last line of the block before it.

    Returns
    -------
    str

    Examples
    --------
    >>> from afmid.io.table import parse_table
    >>> rows = "".join(f"{i} {i}\n" for i in range(6))
    >>> table = parse_table("z d\n" + rows + "\nCurve 2\nz d\n" + rows, "f.txt")
    >>> block_name(table, table.blocks[1], table.blocks[0].last_line)
    'lines 11-17 (Curve: 2)'
    """
    items = [m for m in table.meta if after < m.line < block.first_line]
    where = f"lines {block.first_line}-{block.last_line}"
    if not items:
        return where
    line = items[-1].line
    text = "; ".join(_item_text(m) for m in items if m.line == line)
    return f"{where} ({text})"


def _item_text(item) -> str:
    if not item.value:
        return item.key
    # a key left with an open bracket was cut at a comma of the line, not at its ':'
    return f"{item.key}{', ' if item.key.count('(') > item.key.count(')') else ': '}" \
        f"{item.value}"
