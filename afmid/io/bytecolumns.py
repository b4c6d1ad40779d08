"""Fixed-width columns described by byte ranges: a 'Bytes Format Units Label' block.

The CDS standard description of a table (VizieR's ReadMe files and the AAS journals'
Machine-Readable Tables, written by astropy's ``ascii.mrt``, CDS's own tools and by
hand from the AAS template) gives each column one line under a heading line whose words
are ``Bytes Format Units Label Explanations``: the byte range (``10-16``, or ``5`` for
one byte), the Fortran format (``A8``, ``I3``, ``F7.3``, ``E10.3``), the unit (``---``
for none), the label and a free text.  When rows follow the block in the same file,
the block is rewritten into one ``# columns:`` line (each label with its unit), its
description lines left empty (so every line keeps its number), and each row cut at the
byte ranges into tab-separated cells.  A row is one whose numeric columns (formats I,
F, E, D) hold a number or nothing; the first such row after the block starts the data.
A heading line without description lines under it, or description lines no row fits
(a ReadMe whose data are in another file), is not such a block.
"""

from __future__ import annotations

import re

from .rewrite import Prepared, columns_line, is_number, split_lines

__all__ = ["byte_columns"]

_HEADING = re.compile(r"^\s*Bytes\s+Format\s+Units\s+Label(?:\s|$)", re.I | re.M)
# one column: 'first-last' or one byte, a Fortran format, a unit, a label, a text
_COLUMN = re.compile(r"^\s*(\d+)(?:\s*-\s*(\d+))?\s+([AIFEDaifed])(\d+)(?:\.\d+)?\s+"
                     r"(\S+)\s+(\S+)(?:\s.*)?$")
_RULE = re.compile(r"^\s*[-=]{3,}\s*$")


def byte_columns(text: str, lines: list[str]) -> Prepared | None:
    r"""Rewrite fixed-width rows described by a byte-range block into tab-separated rows.

    Parameters
    ----------
    text : str
        The decoded file.
    lines : list of str
        Its first lines, split by :func:`afmid.io.rewrite.head_lines`.

    Returns
    -------
    Prepared or None
        The rewritten file; None when its first lines hold no 'Bytes Format Units
        Label' heading with column lines under it and rows after them that fit.

    Examples
    --------
    >>> text = ("Bytes Format Units Label Explanations\n"
    ...         " 1- 5 F5.1   s     t     Time\n 7-11 F5.2   nm    z     Height\n"
    ...         "-----\n  0.0  1.25\n  0.1  1.50\n")
    >>> byte_columns(text, text.splitlines()).text.splitlines()
    ['# columns: t (s)\tz (nm)', '', '', '', '0.0\t1.25', '0.1\t1.50']
    """
    if "Bytes" not in text[:65536]:
        return None
    at = next((i for i, ln in enumerate(lines) if _HEADING.match(ln)), None)
    if at is None:
        return None
    columns, end = _columns(lines, at + 1)
    if len(columns) < 2:
        return None
    first = next((i for i in range(end, len(lines)) if _fits(lines[i], columns)), None)
    if first is None or not any(_fits(ln, columns) for ln in lines[first + 1:first + 4]):
        return None
    all_lines = split_lines(text)
    out = all_lines[:first]
    out[at] = columns_line([c[3] for c in columns], [c[2] for c in columns])
    for i in range(at + 1, end):
        out[i] = ""
    for ln in all_lines[first:]:
        out.append("\t".join(ln[a:b].strip() for a, b, *_ in columns) if ln.strip()
                   else ln)
    said = ("a 'Bytes Format Units Label' block describing fixed-width columns read: "
            "each row cut at its byte ranges, the labels and units as the names")
    return Prepared("\n".join(out), warnings=[said])


def _columns(lines: list[str], start: int) -> tuple[list[tuple], int]:
    """The columns described from line ``start`` on, (first byte 0-based, end, unit,
    label, numeric), and the line after the block (its closing rule included); a rule
    before the first column line is skipped, an indented line continues a text."""
    columns: list[tuple] = []
    i = start
    while i < len(lines):
        ln = lines[i]
        m = _COLUMN.match(ln)
        if m:
            a = int(m.group(1))
            b = int(m.group(2) or a)
            unit = "" if set(m.group(5)) <= set("-") else m.group(5)
            columns.append((a - 1, b, unit, m.group(6), m.group(3).upper() != "A"))
        elif _RULE.match(ln):
            if columns:
                return columns, i + 1
        elif not (columns and ln.startswith(" " * 8) and ln.strip()):
            break
        i += 1
    return columns, i


def _fits(line: str, columns: list[tuple]) -> bool:
    """A row: as long as the last column needs at most, every numeric column a number or
    blank, one number at least."""
    s = line.rstrip()
    if not s or len(s) > columns[-1][1] or _RULE.match(s):
        return False
    cells = [(s[a:b].strip(), num) for a, b, _, _, num in columns]
    return all(is_number(c) or not c for c, num in cells if num) and \
        any(is_number(c) for c, num in cells if num)
