"""A stack of '|'-framed header lines over rows aligned by blanks.

The IPAC table (IRSA's definition, written by astropy's ``ascii.ipac``, by IRSA's and
the NASA Exoplanet Archive's services) states its header in up to four lines framed by
``|`` at the same positions: the names, the element types (``double``, ``int``,
``char``, or ``d``, ``i``, ``c``), the units and the value that means "no value"; the rows
under them hold no ``|``: each value sits between the positions of the header's bars.
Such a file is rewritten into tab-separated lines: the names line and the units line
kept as cells, the types line and the nulls line left empty (so every line keeps its
number), each row cut into its cells and a cell equal to the stated null left empty.
Lines above the stack (IPAC's ``\\key=value`` keywords) are left as they are.  A
header line without rows of numbers under it, or rows with a ``|`` of their own (a
console box, read by :mod:`afmid.io.boxtables`), is not such a stack.
"""

from __future__ import annotations

import re

from .rewrite import Prepared, is_number, split_lines

__all__ = ["bar_stack"]

# the element types IPAC names, in full or by their first letter
_TYPE = re.compile(r"(?:char|c|date|double|d|int|integer|i|long|l|real|r|float|f)",
                   re.I)


def bar_stack(text: str, lines: list[str]) -> Prepared | None:
    r"""Rewrite '|'-framed header lines over blank-aligned rows into tab-separated rows.

    Parameters
    ----------
    text : str
        The decoded file.
    lines : list of str
        Its first lines, split by :func:`afmid.io.rewrite.head_lines`.

    Returns
    -------
    Prepared or None
        The rewritten file; None when its first lines hold no such stack: one to four
        lines framed by '|' with their bars at the same positions (two cells or more),
        then two rows without '|' each of as many values, a number among them.

    Examples
    --------
    >>> text = "|   f|   x|\n|   d|   d|\n|  Hz|   V|\n  1.0  2.0\n  3.0  4.0\n"
    >>> bar_stack(text, text.splitlines()).text.splitlines()
    ['f\tx', '', 'Hz\tV', '1.0\t2.0', '3.0\t4.0']
    >>> bar_stack("| a | b |\n| 1 | 2 |\n| 3 | 4 |\n", ["| a | b |", "| 1 | 2 |"]) is None
    True
    """
    if "|" not in text[:16384]:
        return None
    found = _stack(lines)
    if found is None:
        return None
    first, depth, bars = found
    all_lines = split_lines(text)
    header = [_cells(all_lines[first + k], bars) for k in range(depth)]
    kept, notes = _roles(header)
    out = all_lines[:first]
    out += ["\t".join(cells) if keep else "" for cells, keep in zip(header, kept)]
    null = header[3] if depth == 4 and not kept[3] else None
    for ln in all_lines[first + depth:]:
        if not ln.strip() or ln.lstrip()[:1] in "\\#":
            out.append(ln if not ln.strip() else "")
            continue
        cells = _row(ln, bars)
        if null is not None:
            cells = ["" if c == n and c else c for c, n in zip(cells, null)]
        out.append("\t".join(cells))
    said = ("a stack of header lines framed by '|' (names" + notes
            + ") over rows aligned by blanks, read as columns between the bars")
    return Prepared("\n".join(out), warnings=[said])


def _stack(lines: list[str]) -> tuple[int, int, list[int]] | None:
    """(first line, header lines, bar positions) of the first stack with two rows of
    values under it, or None."""
    i = 0
    while i < len(lines):
        bars = _bars(lines[i])
        if bars is None:
            i += 1
            continue
        depth = 1
        while depth < 4 and i + depth < len(lines) and _bars(lines[i + depth]) == bars:
            depth += 1
        rows = [ln for ln in lines[i + depth:i + depth + 3] if ln.strip()][:2]
        if len(rows) == 2 and all(_is_row(ln, bars) for ln in rows):
            return i, depth, bars
        i += depth
    return None


def _bars(line: str) -> list[int] | None:
    """The positions of a line's '|' when it is framed by them with two cells or more
    and holds no other delimiter; else None."""
    s = line.rstrip()
    if not s.startswith("|") or not s.endswith("|") or s.count("|") < 3 \
            or any(c in s for c in ",\t;"):
        return None
    return [k for k, c in enumerate(s) if c == "|"]


def _is_row(line: str, bars: list[int]) -> bool:
    # a value never spans a bar's place: the cut at the bars keeps every value whole
    if "|" in line or any(b < len(line) and not line[b].isspace() for b in bars[1:-1]):
        return False
    cells = _row(line, bars)
    return any(is_number(c) for c in cells)


def _cells(line: str, bars: list[int]) -> list[str]:
    return [line[a + 1:b].strip() for a, b in zip(bars, bars[1:])]


def _row(line: str, bars: list[int]) -> list[str]:
    """A row's values: split at blanks when that gives one per column, else cut at the
    bars' positions (a column left blank)."""
    words = line.split()
    if len(words) == len(bars) - 1:
        return words
    edges = bars[:-1] + [max(len(line), bars[-1])]
    return [line[a:b].strip() for a, b in zip(edges, edges[1:])]


def _roles(header: list[list[str]]) -> tuple[list[bool], str]:
    """Which header lines to keep (names, units) and the roles said, in IPAC's order:
    names, then types when every cell names one, then units, then nulls."""
    kept, said = [True], ""
    k = 1
    if k < len(header) and all(_TYPE.fullmatch(c) for c in header[k]):
        kept.append(False)
        said += ", element types dropped"
        k += 1
    if k < len(header):
        kept.append(True)
        said += ", units"
        k += 1
    if k < len(header):
        kept.append(False)
        said += ", the values meaning none"
        k += 1
    kept += [False] * (len(header) - len(kept))
    return kept, said
