r"""Tables written in a markup language: a LaTeX ``tabular`` and an HTML ``<table>``.

Whole-file layouts (as :mod:`afmid.io.records`' are), rewritten by
:func:`afmid.io.headers.prepare` before the header finder runs.  A LaTeX tabular
(pandas ``DataFrame.to_latex``, astropy's ``ascii.latex``, tabulate's ``latex_booktabs``)
writes a row as cells separated by ``&`` and ended by ``\\``, between rule lines
(``\toprule``, ``\midrule``, ``\hline``); an HTML table (a page saved from a browser,
pandas ``to_html``, an instrument's web interface) writes rows as ``<tr>`` of ``<th>``
and ``<td>`` cells.  Both become afmid's plain layout: one tab-separated row per line,
the rules and the markup dropped, each row on the line it starts on, so that errors
name the file's lines.
"""

from __future__ import annotations

import re
from html.parser import HTMLParser

from .rewrite import Prepared, is_number, split_lines

__all__ = ["rewrite_tabular", "rewrite_html_table"]

_BEGIN = re.compile(r"^\s*\\begin\{(?:tabular\*?|longtable|tabularx)\}")
_END = re.compile(r"^\s*\\end\{(?:tabular\*?|longtable|tabularx)\}")
# an unescaped '&' (pandas writes a literal one as '\&')
_AMP = re.compile(r"(?<!\\)&")
# a row's end: '\\' with an optional spacing argument and a rule after it
_ROW_END = re.compile(r"\\\\(?:\s*\[[^\]]*\])?\s*(?:\\(?:hline|midrule|cline\{[^}]*\}))?\s*$")
_ESCAPED = re.compile(r"\\([&%_#$])")
# a degree sign set as a superscript circle ('{}^{\circ}', '^\circ', astropy's
# '$\mathrm{{}^{\circ}}$' for deg): the circle alone, which the unit parser reads as '°'
_DEGREE = re.compile(r"(?:\{\})?\^\{?\\circ\}?")
# AASTeX's deluxetable (astropy's ascii.aastex): '\tablehead{\colhead{a} & ...}' holds
# the names and units rows, the rows run from '\startdata' to '\enddata'
_DELUXE = re.compile(r"^\s*\\begin\{deluxetable\*?\}")
_COLHEAD = re.compile(r"\\colhead\{((?:[^{}]|\{(?:[^{}]|\{[^{}]*\})*\})*)\}")
_MIN_ROWS = 2


def rewrite_tabular(text: str, head: list[str]) -> Prepared | None:
    r"""Rewrite a LaTeX tabular into afmid's plain layout.

    Recognised by a line of ``head`` starting with ``\begin{tabular}`` (or
    ``tabular*``, ``tabularx``, ``longtable``).  The first tabular is read: each row
    (cells split at ``&``, ended by ``\\``) becomes a tab-separated line; the rules, the
    ``\begin``/``\end`` lines and the text around the tabular (``\begin{table}``,
    ``\caption``) become blank lines.  ``$...$`` math in names is left for the unit
    parser (:func:`afmid.units.tex_plain`).

    Parameters
    ----------
    text : str
        The decoded file.
    head : list of str
        Its first lines (:func:`afmid.io.rewrite.head_lines`).

    Returns
    -------
    Prepared or None
        None when the file holds no tabular of two or more rows.

    Examples
    --------
    >>> tex = "\\begin{tabular}{rr}\n\\toprule\nz (nm) & F (pN) \\\\\n\\midrule\n"
    >>> tex += "1 & 2 \\\\\n3 & 4 \\\\\n\\bottomrule\n\\end{tabular}\n"
    >>> rewrite_tabular(tex, tex.splitlines()).text.splitlines()[2:6]
    ['z (nm)\tF (pN)', '', '1\t2', '3\t4']
    """
    if any(_DELUXE.match(line) for line in head):
        return _deluxetable(text)
    if not any(_BEGIN.match(line) for line in head):
        return None
    lines = split_lines(text)
    out = [""] * len(lines)
    start = next(k for k, line in enumerate(lines) if _BEGIN.match(line))
    rows, pending, first = 0, "", None
    for k in range(start + 1, len(lines)):
        line = lines[k].strip()
        if _END.match(line):
            break
        if not pending and (not line or (line.startswith("\\") and not _AMP.search(line)
                                         and not _ROW_END.search(line))):
            continue                       # a rule (\toprule, \hline) or a blank line
        pending, first = (pending + " " + line).strip(), k if first is None else first
        if _ROW_END.search(line):
            out[first] = _tabular_row(pending)
            rows, pending, first = rows + 1, "", None
    if rows < _MIN_ROWS:
        return None
    return Prepared("\n".join(out), "LaTeX tabular ('&' cells, '\\\\' row ends)")


def _tabular_row(row: str) -> str:
    """One tabular row as tab-separated cells, TeX escapes undone."""
    row = _ROW_END.sub("", row)
    cells = (_DEGREE.sub(r"\\circ", _ESCAPED.sub(r"\1", c)).replace("\t", " ").strip()
             for c in _AMP.split(row))
    return "\t".join(cells)


def _deluxetable(text: str) -> Prepared | None:
    r"""An AASTeX deluxetable in afmid's plain layout: the ``\colhead`` cells of its
    ``\tablehead`` as rows (names, then units, split at ``\\``) ending on the head's
    line (the names on the ``\begin`` line above), each row between ``\startdata`` and ``\enddata`` on its line (the last one needs
    no ``\\``); None without two rows."""
    lines = split_lines(text)
    out = [""] * len(lines)
    rows, inside = 0, False
    for k, line in enumerate(lines):
        s = line.strip()
        if s.startswith("\\tablehead") and not inside:
            heads = [h for h in (_COLHEAD.findall(p) for p in re.split(r"\\\\", s)) if h]
            for j, cells in enumerate(heads[-(k + 1):]):   # the rows end on the head's line
                out[k - min(len(heads), k + 1) + 1 + j] = "\t".join(map(_tabular_row, cells))
        elif s.startswith("\\startdata"):
            inside = True
        elif s.startswith("\\enddata"):
            break
        elif inside and _AMP.search(s):
            out[k] = _tabular_row(s)
            rows += 1
    if rows < _MIN_ROWS:
        return None
    return Prepared("\n".join(out), "AASTeX deluxetable (\\colhead names and units, "
                    "'&' cells from \\startdata to \\enddata)")


def rewrite_html_table(text: str, head: list[str]) -> Prepared | None:
    """Rewrite the first HTML table of numbers into afmid's plain layout.

    Recognised by markup: the file's first non-blank character is ``<`` (a saved
    page, a bare table) and its head holds ``<table``; a text file that mentions a
    table in a comment is not taken.  The cells of ``<th>`` and ``<td>`` (text only,
    entities decoded) become tab-separated rows, each on the line its ``<tr>`` starts
    on (one after the other when rows share a line).  The first table holding two rows
    of numbers is read; other tables are named in a warning.

    Parameters
    ----------
    text : str
        The decoded file.
    head : list of str
        Its first lines (:func:`afmid.io.rewrite.head_lines`).

    Returns
    -------
    Prepared or None
        None when the file is no markup or holds no table of numbers.

    Examples
    --------
    >>> page = "<table>\\n<tr><th>t (s)</th><th>u (V)</th></tr>\\n"
    >>> page += "<tr><td>0</td><td>1</td></tr>\\n<tr><td>1</td><td>2</td></tr>\\n</table>\\n"
    >>> rewrite_html_table(page, page.splitlines()).text.splitlines()[1:4]
    ['t (s)\\tu (V)', '0\\t1', '1\\t2']
    """
    first = next((line for line in head if line.strip("\ufeff \t")), "")
    if not first.lstrip("\ufeff \t").startswith("<") or not any(
            "<table" in line.lower() for line in head):
        return None
    parser = _TableParser()
    parser.feed(text)
    parser.close()
    numeric = [t for t in parser.tables if _numeric_rows(t) >= _MIN_ROWS]
    if not numeric:
        return None
    table = numeric[0]
    lines = split_lines(text)
    out, warnings = _place(table, len(lines))
    others = [t for t in parser.tables if t is not table and t]
    if others:
        names = "; ".join(" | ".join(t[0][1]) for t in others)
        warnings.append(f"read the first table of numbers (line {table[0][0] + 1}); "
                        f"{len(others)} other table(s) left out: {names}")
    return Prepared("\n".join(out), "HTML <table> (<tr> rows of <th>/<td> cells)", warnings)


def _numeric_rows(table) -> int:
    return sum(bool(cells) and all(is_number(c) for c in cells) for _, cells in table)


def _place(table, n_lines: int) -> tuple[list[str], list[str]]:
    """The rows on the lines their ``<tr>`` starts on, or one after the other (with a
    warning) when two rows start on one line."""
    starts = [k for k, _ in table]
    if len(set(starts)) == len(starts):
        out = [""] * n_lines
        for k, cells in table:
            out[k] = "\t".join(cells)
        return out, []
    return (["\t".join(cells) for _, cells in table],
            ["the table's rows share lines: line numbers are its rows' numbers"])


class _TableParser(HTMLParser):
    """The tables of a page: for each, its rows as (0-based start line, cells); a table
    inside a cell is not read."""

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.tables: list[list[tuple[int, list[str]]]] = []
        self._depth = 0
        self._row: list[str] | None = None
        self._cell: list[str] | None = None

    def handle_starttag(self, tag, attrs):
        if tag == "table":
            self._depth += 1
            if self._depth == 1:
                self.tables.append([])
        elif self._depth != 1:
            return
        elif tag == "tr":
            self._end_row()
            self._row = []
            self.tables[-1].append((self.getpos()[0] - 1, self._row))
        elif tag in ("td", "th") and self._row is not None:
            self._end_cell()
            self._cell = []
        elif tag == "br" and self._cell is not None:
            self._cell.append(" ")

    def handle_endtag(self, tag):
        if tag == "table":
            if self._depth == 1:
                self._end_row()
            self._depth = max(self._depth - 1, 0)
        elif self._depth == 1 and tag in ("td", "th"):
            self._end_cell()
        elif self._depth == 1 and tag == "tr":
            self._end_row()

    def handle_data(self, data):
        if self._depth == 1 and self._cell is not None:
            self._cell.append(data)

    def _end_cell(self):
        if self._cell is not None and self._row is not None:
            self._row.append(" ".join("".join(self._cell).split()))
        self._cell = None

    def _end_row(self):
        self._end_cell()
        if self._row is not None and self.tables and not self._row:
            self.tables[-1].pop()           # a row of no cells (a spacer)
        self._row = None
