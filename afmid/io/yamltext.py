"""Text files whose structure is YAML: a ``yaml.safe_dump`` of a dict of lists, and
astropy's ECSV (a YAML header naming each column's unit above a plain table).

Whole-file layouts (as :mod:`afmid.io.dialects`' are), rewritten by
:func:`afmid.io.headers.prepare` before the header finder runs.  No YAML library is
needed: only the subset these writers produce is read (block mappings at the top
level, block or flow lists of scalars, flow mappings of scalars, plain or quoted
scalars), and a file in YAML's shape that goes beyond it is refused with the line
that does.
"""

from __future__ import annotations

import re

from ..errors import DataError
from .cells import split_top_level
from .rewrite import NotThisLayout, Prepared, columns_line, split_lines

__all__ = ["is_ecsv", "rewrite_ecsv", "rewrite_yaml_lists"]

# a top-level 'key: value' or 'key:' line (YAML needs a blank after the colon)
_KEY = re.compile(r"""^('[^']*'|"[^"]*"|[^\s#'"\-\[\]{}?&*!|>%@`,][^#]*?)\s*:(?:\s+(.*?))?\s*$""")
_MIN_ITEMS = 2
# PyYAML folds at 80 columns: a longer line is no key line here, and the regex is never
# run on a hostile long line
_MAX_KEY_LINE = 1024
_SPECIAL = {".nan": "nan", ".inf": "inf", "+.inf": "inf", "-.inf": "-inf", "~": "",
            "null": ""}


def _key_match(line: str):
    return _KEY.match(line) if len(line) <= _MAX_KEY_LINE else None


def _scalar(text: str) -> str:
    """A YAML plain or quoted scalar as a cell: quotes taken off, ``.nan``/``.inf``/
    ``null`` as Python writes them.

    Parameters
    ----------
    text : str
        The scalar as written.

    Returns
    -------
    str

    Examples
    --------
    >>> _scalar("'hann'"), _scalar("-.inf"), _scalar("1.0e-27")
    ('hann', '-inf', '1.0e-27')
    """
    s = text.strip()
    if len(s) >= 2 and s[0] == s[-1] and s[0] in "'\"":
        inner = s[1:-1]
        return inner.replace("''", "'") if s[0] == "'" else inner.replace('\\"', '"')
    return _SPECIAL.get(s.lower(), s)


def _flow_items(inner: str) -> list[str]:
    """The items of a flow collection's inside, split at commas outside quotes."""
    return [item for item in split_top_level(inner, ",", "[{") if item]


def _flow_mapping(text: str) -> dict[str, str] | None:
    """The pairs of a one-level flow mapping ``{name: z, unit: nm}``, None if ``text``
    is none (a nested collection inside is none either)."""
    s = text.strip()
    if not (s.startswith("{") and s.endswith("}")):
        return None
    pairs = {}
    for item in _flow_items(s[1:-1]):
        key, sep, value = item.partition(":")
        if not sep or value[:1] not in ("", " ") or value.strip()[:1] in ("[", "{"):
            return None
        pairs[_scalar(key)] = _scalar(value)
    return pairs


# ----------------------------------------------------------------- safe_dump lists
def rewrite_yaml_lists(text: str, head: list[str], source=None) -> Prepared | None:
    r"""Rewrite a YAML mapping of lists and scalars into afmid's plain layout.

    ``yaml.safe_dump({'frequency_Hz': f, 'psd_m2_per_Hz': p, 'averages': 64})`` writes
    one top-level ``key:`` per list with a ``- value`` line per item (block style;
    PyYAML before 5.1, or ``default_flow_style=None``, writes ``key: [a, b, ...]``
    wrapped over lines) and ``key: value`` per scalar.  Each list is a column named
    by its key, in the file's order, shorter lists padded with empty cells; each
    scalar is a header item on its own line.  The rows are put on the lines of the
    longest block list's items, so a bad cell is named at a line holding its row.

    Parameters
    ----------
    text : str
        The decoded file.
    head : list of str
        Its first lines (:func:`afmid.io.rewrite.head_lines`).
    source : str or pathlib.Path, optional
        The file, for messages.

    Returns
    -------
    Prepared or None
        None when the file is not a YAML mapping with a list of two or more items.

    Raises
    ------
    afmid.DataError
        A file in YAML's shape holding what this subset does not read (a nested
        mapping, a list of lists or of mappings, anchors, block scalars), naming the
        line.

    Examples
    --------
    >>> text = "averages: 64\nf_Hz:\n- 1.0\n- 2.0\npsd_m2_per_Hz:\n- 3.0\n- 4.0\n"
    >>> rewrite_yaml_lists(text, text.splitlines()).text.splitlines()
    ['# averages: 64', '# columns: f_Hz\tpsd_m2_per_Hz', '1.0\t3.0', '2.0\t4.0', '', '', '']
    """
    if not _looks_like_yaml(head):
        return None
    lines = split_lines(text)
    entries = _yaml_entries(lines, source)
    lists = [(key, line, items) for key, line, items in entries if items is not None]
    if not lists or max(len(items) for _, _, items in lists) < _MIN_ITEMS:
        return None
    out = [""] * len(lines)
    for key, line, items in entries:
        if items is None:
            out[line] = f"# {key}: {_line_value(lines[line])}"
    longest = max(lists, key=lambda entry: len(entry[2]))
    names = columns_line([key for key, _, _ in lists], None)
    n = len(longest[2])
    rows = ["\t".join(items[r][1] if r < len(items) else "" for _, _, items in lists)
            for r in range(n)]
    at = [line for line, _ in longest[2]]
    warnings = []
    if len(set(at)) == n and at[0] == longest[1] + 1:     # a block list: line for line
        out[longest[1]] = names
        for line, row in zip(at, rows):
            out[line] = row
    else:
        out += [names] + rows
        warnings.append("flow-style lists: the rows put after the file's lines "
                        f"(line {len(lines) + 2} on in messages)")
    if len({len(items) for _, _, items in lists}) > 1:
        warnings.append("lists of different lengths (" + ", ".join(
            f"{key}: {len(items)}" for key, _, items in lists) + "): padded with empty cells")
    return Prepared("\n".join(out), f"YAML mapping of lists (yaml.safe_dump: {len(lists)} "
                    f"lists as columns, {len(entries) - len(lists)} scalars as header items)",
                    warnings)


def _line_value(line: str) -> str:
    """The scalar of a top-level ``key: value`` line, as a cell."""
    return _scalar(_key_match(line).group(2) or "")


def _looks_like_yaml(head: list[str]) -> bool:
    """Whether every line of the head is a top-level ``key:`` or ``key: value``, a
    ``- item`` or an indented line (a list item or a continuation), and one ``key:``
    line opens a list: a ``key: value`` header above a table is none (its table's
    rows are no such lines)."""
    body = [ln for ln in head if ln.strip() and not ln.lstrip().startswith("#")]
    if body and body[0].strip() == "---":
        body = body[1:]
    if len(head) == 300:
        body = body[:-1]                     # the head's last line may be cut short
    if len(body) < 3 or not _key_match(body[0]):
        return False
    opens = False
    for k, ln in enumerate(body):
        if ln[:1] == " " or ln.startswith("- ") or ln.rstrip() == "-":
            continue
        match = _key_match(ln)
        if match is None or ln.strip() == "...":
            return False
        value = match.group(2) or ""
        opens = opens or (not value and k + 1 < len(body)
                          and body[k + 1].lstrip().startswith("- ")) or value.startswith("[")
    return opens


def _yaml_entries(lines, source) -> list[tuple[str, int, list | None]]:
    """(key, line index, list items as (line, cell) or None for a scalar) per top-level
    key, refusing what the subset does not read."""
    entries, k = [], 0
    while k < len(lines):
        ln = lines[k]
        if not ln.strip() or ln.lstrip().startswith("#") or ln.strip() in ("---", "..."):
            k += 1
            continue
        match = _key_match(ln) if ln[:1] not in (" ", "-") else None
        if match is None:
            _refuse(source, k, ln, "a line that is no top-level 'key:' of a mapping")
        key, value, at = _scalar(match.group(1)), match.group(2) or "", k
        _check_scalar(source, k, value)
        if value.startswith("["):
            items, k = _flow_list(lines, k, value, source)
        elif value:
            items, k = None, _continuation(lines, k + 1)
        else:
            items, k = _block_list(lines, k + 1, source)
            if not items and k < len(lines) and lines[k][:1] == " ":
                _refuse(source, at, ln, "a key with no list under it (a nested mapping?)")
            items = items or None           # 'key:' alone: null, a header item
        entries.append((key, at, items))
    return entries


def _block_list(lines, k, source) -> tuple[list[tuple[int, str]], int]:
    """The items of a block list starting at line index ``k`` ('- v' at the key's
    indentation, as safe_dump writes, or indented)."""
    items = []
    indent = None
    while k < len(lines):
        ln = lines[k]
        if not ln.strip():
            k += 1
            continue
        stripped = ln.lstrip(" ")
        if not stripped.startswith("-") or (stripped.strip() != "-"
                                            and not stripped.startswith("- ")):
            if ln[:1] == " " and items:
                _refuse(source, k, ln, "an indented line inside a list (a list of "
                        "mappings, or a long text folded?)")
            break
        if indent is None:
            indent = len(ln) - len(stripped)
        elif len(ln) - len(stripped) != indent:
            _refuse(source, k, ln, "a list nested in a list")
        value = stripped[1:].strip()
        if value.startswith(("- ", "[", "{")) or _key_match(value):
            _refuse(source, k, ln, "a list item that is a list or a mapping")
        _check_scalar(source, k, value)
        items.append((k, _scalar(value)))
        k += 1
    return items, k


def _flow_list(lines, k, value, source) -> tuple[list[tuple[int, str]], int]:
    """The items of a flow list ``[a, b, ...]`` from line index ``k``, wrapped over
    the indented lines below as PyYAML folds it."""
    text, start = value, k
    while text.count("[") > text.count("]") and k + 1 < len(lines) \
            and lines[k + 1][:1] == " ":
        k += 1
        text += " " + lines[k].strip()
    text = text.strip()
    if not text.endswith("]") or text.count("[") != 1:
        _refuse(source, start, lines[start], "a flow list not closed on its lines, or "
                "holding a list")
    items = _flow_items(text[1:-1])
    if any(item.startswith(("{", "[")) for item in items):
        _refuse(source, start, lines[start], "a list of mappings or lists")
    return [(start, _scalar(item)) for item in items], k + 1


def _continuation(lines, k) -> int:
    """The index after a scalar's folded continuation lines (indented, no '- ')."""
    while k < len(lines) and lines[k][:1] == " " and not lines[k].lstrip().startswith("-"):
        k += 1
    return k


def _check_scalar(source, k, value) -> None:
    if value[:1] in ("&", "*", "|", ">", "!", "{", "?"):
        _refuse(source, k, value, "an anchor, alias, tag, block scalar or mapping")


def _refuse(source, k, line, what) -> None:
    raise DataError(
        f"line {k + 1}: {what}: {line.strip()[:60]!r}; afmid reads a YAML file only as "
        "a mapping of lists of numbers and of scalars (what yaml.safe_dump writes for a "
        "dict of lists): load it with PyYAML and pass the arrays", source=source)


# ----------------------------------------------------------------- astropy ECSV
# Layout from astropy's documentation ('ECSV format') and the ECSV specification
# (astropy APE 6): '# %ECSV 1.0', '# ---', a YAML header in '# ' lines ('datatype:' a
# list of one flow mapping per column: name, unit, datatype, format, description;
# 'delimiter:', 'meta:' often '!!omap' of '- {key: value}'; 'schema:'), then a names
# row and the data rows, space-delimited unless the header says ','.
def is_ecsv(head: str) -> bool:
    r"""Whether a file starts with ECSV's signature line ``# %ECSV <version>``.

    Parameters
    ----------
    head : str
        The first characters of the file.

    Returns
    -------
    bool

    Examples
    --------
    >>> is_ecsv("# %ECSV 1.0\n# ---\n"), is_ecsv("# ECSV\n")
    (True, False)
    """
    return head.lstrip("\ufeff").startswith("# %ECSV")


def rewrite_ecsv(text: str) -> Prepared | None:
    r"""Rewrite an astropy ECSV file into afmid's plain layout, line for line.

    The names row becomes a ``# columns:`` line with each column's unit from its
    ``datatype:`` entry (astropy's generic unit text: ``m2 / Hz``, ``Hz(1/2)`` as
    ``Hz^0.5``); ``meta`` items become ``# key: value`` lines; the rest of the YAML
    header becomes empty comment lines (so no ``name: z`` is read as an item); the
    data rows stay as they are.

    Parameters
    ----------
    text : str
        The decoded file.

    Returns
    -------
    Prepared or None
        None when the file does not start with ECSV's signature (:func:`is_ecsv`).

    Raises
    ------
    NotThisLayout
        No names row under the header, or its names are not the header's columns.

    Examples
    --------
    >>> text = ("# %ECSV 1.0\n# ---\n# datatype:\n# - {name: z, unit: nm, datatype: float64}\n"
    ...         "# - {name: d, datatype: float64}\nz d\n1 2\n")
    >>> rewrite_ecsv(text).text.splitlines()[5]
    '# columns: z (nm)\td'
    """
    if not is_ecsv(text[:16]):
        return None
    lines = split_lines(text)
    k = 0
    while k < len(lines) and lines[k].startswith("#"):
        k += 1
    if k == len(lines):
        raise NotThisLayout
    header = [ln[1:][1:] if ln[1:2] == " " else ln[1:] for ln in lines[:k]]
    columns, items, delimiter = _ecsv_header(header)
    names = _ecsv_names(lines[k], delimiter)
    given = {c.get("name"): c for c in columns}
    if not columns or names != [c.get("name") for c in columns]:
        raise NotThisLayout
    units = [_astropy_unit(given[n].get("unit", "")) for n in names]
    out = ["#"] * k
    out[0] = "# " + header[0].lstrip("%")
    for line, key, value in items:
        out[line] = f"# {key}: {value}"
    out.append(columns_line(names, units))
    out += lines[k + 1:]
    return Prepared("\n".join(out), "astropy ECSV (YAML header: each column's unit "
                    "from its datatype entry)")


def _ecsv_header(header: list[str]):
    """(columns as dicts, meta items as (line, key, value), delimiter) of the YAML
    header.  A column's entry is a flow mapping (astropy's ``- {name: z, unit: nm}``,
    joined over lines until its braces close) or a block one (``-`` then indented
    ``name: z`` lines, as other ECSV writers put it)."""
    columns, items, delimiter, section = [], [], " ", None
    k = 0
    while k < len(header):
        ln, start = header[k], k
        while ln.count("{") > ln.count("}") and k + 1 < len(header):
            k += 1
            ln += " " + header[k].strip()
        k += 1
        top = _key_match(ln) if ln[:1] not in (" ", "-") else None
        if top is not None:
            section, value = _scalar(top.group(1)), top.group(2) or ""
            if section == "delimiter":
                delimiter = _scalar(value) or " "
            elif section == "meta" and (pairs := _flow_mapping(value)):
                items += [(start, key, v) for key, v in pairs.items()]
            continue
        entry = ln.strip()
        if entry.startswith("-") and entry[1:2] in ("", " "):
            pairs = _flow_mapping(entry[1:])
            if pairs is None:
                pairs, k = _block_entry(header, entry[1:], k)
            if section == "datatype":
                columns.append(pairs)
            elif section == "meta":
                items += [(start, key, v) for key, v in pairs.items()]
        elif section == "meta" and (match := _key_match(entry)) and match.group(2):
            items.append((start, _scalar(match.group(1)), _scalar(match.group(2))))
    return columns, items, delimiter


def _block_entry(header, first: str, k: int) -> tuple[dict[str, str], int]:
    """The pairs of a block-style list entry: ``first`` (after the dash) and the
    indented ``key: value`` lines from index ``k`` on; and the index after them."""
    texts = [first]
    while k < len(header) and header[k][:1] == " " \
            and not header[k].lstrip().startswith("-"):
        texts.append(header[k])
        k += 1
    pairs = {}
    for text in texts:
        match = _key_match(text.strip())
        if match and match.group(2):
            pairs[_scalar(match.group(1))] = _scalar(match.group(2))
    return pairs, k


def _ecsv_names(line: str, delimiter: str) -> list[str]:
    """The names row's names, quoted names with blanks kept whole."""
    if delimiter == ",":
        return [_scalar(n) for n in line.split(",")]
    return [_scalar(n) for n in re.findall(r'"[^"]*"|\S+', line)]


def _astropy_unit(unit: str) -> str:
    """astropy's generic unit text in afmid's spelling: powers of a half written
    ``Hz(1/2)``, the blanks around ``/`` dropped."""
    unit = re.sub(r"\((\d+)/(\d+)\)", lambda m: f"^{int(m.group(1)) / int(m.group(2)):g}",
                  unit.strip())
    return re.sub(r"\s*/\s*", "/", unit)
