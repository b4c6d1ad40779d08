"""Records appended under one names row: a block whose axis starts again.

A lab script's loop that appends each record's rows to one file under a names row
written once (MATLAB's ``writetable(..., 'WriteMode', 'append')``, R's
``write.table(append = TRUE, col.names = (i == 1))``, pandas' ``concat(keys=...)``,
LabVIEW's Write To Spreadsheet File with append) leaves one block whose axis - a
frequency, a time, a z ramp - runs one way, steps back to (near) its first value and
runs the same way again.  Such a block is split where the axis starts again, one block
per record, so the rules for blocks of the same columns take them as any repeated
records: the first read, the others named in a warning (force curves each a curve).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..data_base import MIN_POINTS
from .dialects import RECORD_NAMES
from .tablemodel import Block, Table

__all__ = ["split_restarts"]


def split_restarts(table: Table) -> None:
    """Split each block of ``table`` whose axis starts again into one block per record.

    A column (finite in every row) whose steps all go one way except at one or more
    points where it steps back, every run between them at least ``MIN_POINTS`` rows
    long and strictly one way, and every later run starting
    nearer the first run's first value than the previous run's last: the records of a
    loop appended under one names row.  Not taken when another column runs strictly one
    way through the whole block (a record's time beside a segment's time that starts
    again), nor for a block with text columns or a segment name (their own rules cut
    curves there) or a column numbering the records ('chunk', 'sweep': read so by
    :func:`afmid.io.kind_base.single_block`).  The split is said in a warning; the time is linear in the block.

    Parameters
    ----------
    table : afmid.io.tablemodel.Table
        The parsed file, changed in place.

    Examples
    --------
    >>> from afmid.io.table import parse_table
    >>> rows = "".join(f"{f},{0.1 * f}\\n" for f in range(1, 9))
    >>> table = parse_table("freq (Hz),psd (V^2/Hz)\\n" + rows * 2, "f.csv")
    >>> [(b.first_line, b.last_line) for b in table.blocks]
    [(2, 9), (10, 18)]
    >>> table.warnings[-1][:62]
    "column 'freq (Hz)' starts again at its first value: 2 records "
    """
    if not any(b.n_rows >= 2 * MIN_POINTS for b in table.blocks):
        return
    blocks = []
    for block in table.blocks:
        blocks.extend(_records(block, table))
    table.blocks[:] = blocks


_HEAD = 64     # the rows a column's first look takes


def _records(block: Block, table: Table) -> list[Block]:
    if block.n_rows < 2 * MIN_POINTS or block.labels or block.segment or any(
            c.name.strip().lower() in RECORD_NAMES for c in block.columns):
        return [block]      # a record column ('chunk', 'sweep') numbers them already
    data = block.data
    steps = {}
    for j in range(data.shape[1]):
        column = data[:, j]
        # a run of at least MIN_POINTS rows steps back at most once in MIN_POINTS: a
        # column whose first rows step both ways more often (a signal) is no axis
        head = np.diff(column[:_HEAD + 1])
        if min(np.count_nonzero(head < 0), np.count_nonzero(head > 0)) > \
                _HEAD // MIN_POINTS + 1 or not np.isfinite(column.sum()):
            continue        # (a NaN or an infinity: no axis either)
        d = np.diff(column)
        low, high = d.min(), d.max()
        if low > 0 or high < 0:
            return [block]  # a column running strictly one way: the record is the block
        steps[j] = d
    # a named column first: the axis, not an unnamed row counter, is said
    for index in sorted(steps, key=lambda i: not block.columns[i].name):
        bounds = _runs(data[:, index], steps[index])
        if bounds:
            return _split(block, table, index, bounds)
    return [block]


def _runs(values: np.ndarray, steps: np.ndarray) -> list[int] | None:
    """The row bounds of the records of an axis that starts again (``steps`` its
    differences), or None."""
    if steps[0] == 0:
        return None
    against = steps < 0 if steps[0] > 0 else steps > 0
    count = int(np.count_nonzero(against))
    # each run at least MIN_POINTS rows: few steps back, checked before they are listed
    if count == 0 or count > len(values) // MIN_POINTS or not steps.all():
        return None
    back = np.flatnonzero(against)
    bounds = [0, *(back + 1).tolist(), len(values)]
    if min(np.diff(bounds)) < MIN_POINTS:
        return None
    first = values[0]
    for start in bounds[1:-1]:
        again, last = values[start], values[start - 1]
        if not abs(again - first) < abs(again - last):
            return None
    return bounds


def _row_lines(block: Block, table: Table, rows) -> list[int]:
    """The file lines of the block's rows ``rows`` (ascending): its first line on, past
    the header lines inside it (a '# tune 2' comment between records)."""
    inside = sorted({m.line for m in table.meta
                     if block.first_line < m.line < block.last_line})
    out, skipped = [], 0
    for row in rows:
        line = block.first_line + row + skipped
        while skipped < len(inside) and inside[skipped] <= line:
            skipped += 1
            line += 1
        out.append(line)
    return out


def _split(block: Block, table: Table, index: int, bounds: list[int]) -> list[Block]:
    column = block.columns[index]
    starts = _row_lines(block, table, [b for b in bounds[:-1]])
    ends = _row_lines(block, table, [b - 1 for b in bounds[1:]])
    ends[-1] = block.last_line
    parts = [replace(block, data=block.data[a:b], first_line=first, last_line=last)
             for a, b, first, last in zip(bounds, bounds[1:], starts, ends)]
    table.warnings.append(
        f"column {column.label!r} starts again at its first value: {len(parts)} records "
        f"appended under one names row (lines {block.first_line}-{block.last_line}), "
        "taken as blocks starting at lines " + ", ".join(map(str, starts)))
    return parts
