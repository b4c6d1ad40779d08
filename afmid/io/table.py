"""Sniffing of delimited text exports: encoding, delimiter, decimal mark,
metadata lines, header rows with units, and one or more numeric data blocks.

The result, a :class:`Table`, knows nothing of force curves or spectra; the
per-kind readers map its columns to quantities.
"""

from __future__ import annotations

import io
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import DataError
from ..units import try_parse_unit

COMMENT_MARKS = ("#", "%", "//", "!")
_NUMERIC_START = re.compile(r"^\s*[-+]?(\d|\.\d|nan\b|inf)", re.IGNORECASE)
_KEY_VALUE = re.compile(r"^\s*([^:=\t;]*[^:=\t;\s0-9.+-][^:=\t;]*?)\s*[:=]\s*(.*)$")

DELIMITERS = {"tab": "\t", "semicolon": ";", "comma": ",", "whitespace": None}


@dataclass
class Column:
    """One column of a data block: its header text split into name and unit."""

    index: int
    name: str
    unit: str | None = None
    unparsed_unit: str | None = None   # a trailing '(...)' that is no unit afmid knows

    @property
    def label(self) -> str:
        return f"{self.name} ({self.unit})" if self.unit else self.name


@dataclass
class MetaItem:
    key: str
    value: str
    unit: str | None
    line: int


@dataclass
class Block:
    """A run of numeric rows with the same number of columns."""

    columns: list[Column]
    data: np.ndarray
    first_line: int
    last_line: int
    segment: str | None = None
    section: str | None = None

    @property
    def n_rows(self) -> int:
        return self.data.shape[0]


@dataclass
class Table:
    source: str
    encoding: str
    delimiter: str
    decimal: str
    meta: list[MetaItem] = field(default_factory=list)
    blocks: list[Block] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)

    def describe(self) -> str:
        return (f"delimited text ({self.encoding}, {self.delimiter}-separated, "
                f"decimal '{self.decimal}', {len(self.blocks)} data block(s))")


# ----------------------------------------------------------------- decoding
def read_text(path) -> tuple[str, str]:
    """Decode a text file: UTF-8 with or without BOM, else latin-1."""
    path = Path(path)
    if not path.exists():
        raise DataError("file not found", source=path)
    if path.is_dir():
        raise DataError("is a folder, not a file", source=path)
    raw = path.read_bytes()
    return decode_bytes(raw, path)


def decode_bytes(raw: bytes, source) -> tuple[str, str]:
    if not raw.strip():
        raise DataError("file is empty", source=source)
    head = raw[:65536]
    if b"\x00" in head or _control_fraction(head) > 0.05:
        raise DataError("not a text file (binary content); if it is an instrument's own "
                        "format, see `afmid inspect` for the formats afmid reads",
                        source=source)
    if raw.startswith(b"\xef\xbb\xbf"):
        return raw[3:].decode("utf-8", errors="strict"), "utf-8-sig"
    try:
        return raw.decode("utf-8"), "utf-8"
    except UnicodeDecodeError:
        return raw.decode("latin-1"), "latin-1"


_CONTROL_BYTES = bytes(b for b in range(32) if b not in (9, 10, 12, 13))
_NOT_CONTROL = bytes(b for b in range(256) if b not in _CONTROL_BYTES)


def _control_fraction(data: bytes) -> float:
    return len(data.translate(None, _NOT_CONTROL)) / max(len(data), 1)


# ----------------------------------------------------------------- numbers
def to_float(text: str, decimal: str = ".") -> float | None:
    """Parse one cell; None when it is not a number."""
    t = text.strip()
    if not t:
        return None
    if decimal == ",":
        if "." in t and "," in t:
            return None
        t = t.replace(",", ".")
    try:
        return float(t)
    except ValueError:
        return None


_SUPERSCRIPTS = str.maketrans("⁰¹²³⁴⁵⁶⁷⁸⁹⁻⁺", "0123456789-+")
_VALUE_WITH_UNIT = re.compile(
    r"^\s*([-+]?(?:\d+[.,]?\d*|[.,]\d+)(?:[eE][-+]?\d+)?)"
    r"(?:\s*[x×]\s*10\^?([-+]?\d+))?\s*(.*?)\s*$")


def split_value_unit(text: str) -> tuple[float | None, str]:
    """'11.04 nm/V' -> (11.04, 'nm/V'); '4.5×10⁻¹⁰ V²/Hz' -> (4.5e-10, 'V²/Hz')."""
    t = text.translate(_SUPERSCRIPTS) if "×" in text or "x10" in text else text
    match = _VALUE_WITH_UNIT.match(t)
    if not match:
        return None, text.strip()
    number = match.group(1).replace(",", ".")
    try:
        value = float(number)
    except ValueError:
        return None, text.strip()
    if match.group(2):
        value *= 10.0 ** int(match.group(2))
    return value, match.group(3)


# ----------------------------------------------------------------- splitting
def _splitter(delimiter: str):
    sep = DELIMITERS[delimiter]
    if sep is None:
        return lambda line: line.split()

    def split(line: str) -> list[str]:
        fields = [f.strip() for f in line.split(sep)]
        while len(fields) > 1 and fields[-1] == "":
            fields.pop()
        return fields
    return split


def _numeric_fields(fields, decimal):
    return [to_float(f, decimal) for f in fields]


def _choose_format(lines: list[str], source) -> tuple[str, str]:
    numeric = []
    for ln in lines:
        if _NUMERIC_START.match(ln):
            numeric.append(ln)
            if len(numeric) == 100:
                break
    if not numeric:
        raise DataError("no numeric data rows found (a header without data?)", source=source)
    best, best_score = None, None
    for delimiter in DELIMITERS:
        split = _splitter(delimiter)
        rows = [split(ln) for ln in numeric]
        counts: dict[int, int] = {}
        for fields in rows:
            counts[len(fields)] = counts.get(len(fields), 0) + 1
        modal = max(counts, key=counts.get)
        for decimal in (".", ","):
            if decimal == "," and delimiter == "comma":
                continue
            ok = 0
            for fields in rows:
                if len(fields) == modal and all(v is not None for v in
                                                _numeric_fields(fields, decimal)):
                    ok += 1
            score = (ok / len(rows), modal > 1, modal)
            if best_score is None or score > best_score:
                best, best_score = (delimiter, decimal), score
    return best


# ----------------------------------------------------------------- metadata
def parse_meta_line(text: str, split, line: int) -> list[MetaItem]:
    """Key/value pairs from a header or comment line, in the layouts labs write.

    ``split`` is the data delimiter's splitter, or None for comment lines,
    whose free text is only split at tabs, semicolons, ':' or '='.
    """
    match = _KEY_VALUE.match(text)
    if match and match.group(1).strip():
        value, unit = match.group(2).strip(), None
        if "\t" in value or ";" in value:
            parts = [p.strip() for p in re.split(r"[\t;]", value) if p.strip()]
            value, unit = (parts[0], parts[1]) if len(parts) == 2 else (value, None)
        return [MetaItem(match.group(1).strip(), value, unit, line)]
    if "\t" in text or ";" in text:
        fields = [f.strip() for f in re.split(r"[\t;]", text)]
    elif split is not None:
        fields = split(text)
    else:
        fields = [text]
    while fields and fields[-1] == "":
        fields.pop()
    if len(fields) == 1 and "," in text:
        fields = [f.strip() for f in text.split(",")]
    if len(fields) >= 4 and len(fields) % 2 == 0:
        return [MetaItem(k, v, None, line) for k, v in zip(fields[::2], fields[1::2]) if k]
    if len(fields) >= 2:
        unit = fields[2] if len(fields) == 3 else None
        value = fields[1] if len(fields) <= 3 else " ".join(fields[1:])
        return [MetaItem(fields[0], value, unit, line)]
    return [MetaItem(text.strip(), "", None, line)] if text.strip() else []


def split_name_unit(label: str) -> tuple[str, str | None]:
    """'Extend Force(nN)' -> ('Extend Force', 'nN'); 'Amplitude [AVG] (m)' -> (..., 'm')."""
    label = label.strip().strip("'\"")
    start = _trailing_group(label)
    if start:
        unit = label[start + 1:-1].strip()
        if try_parse_unit(unit) is not None:
            return label[:start].strip(), unit
    return label, None


def _trailing_group(label: str) -> int | None:
    """Index of the bracket opening the balanced group that ends the label."""
    if not label.endswith((")", "]")):
        return None
    depth = 0
    for i in range(len(label) - 1, -1, -1):
        depth += {")": 1, "]": 1, "(": -1, "[": -1}.get(label[i], 0)
        if depth == 0:
            return i
    return None


def list_items(value: str) -> list[str]:
    """Names in a '# columns:' or '# units:' line: tab-, ';'- or ','-separated, else
    whitespace-separated with 'quoted names' kept whole."""
    value = value.strip()
    for sep in ("\t", ";", ","):
        if sep in value:
            return [v.strip().strip("'\"") for v in value.split(sep) if v.strip()]
    return [a or b or c for a, b, c in re.findall(r"'([^']*)'|\"([^\"]*)\"|(\S+)", value)]


def unbracket(text: str) -> str:
    """'(V/sqrt(Hz))' -> 'V/sqrt(Hz)'; '[nm]' -> 'nm'; anything else unchanged."""
    text = text.strip()
    if text and _trailing_group(text) == 0:
        return text[1:-1].strip()
    return text


# ----------------------------------------------------------------- parsing
@dataclass
class _Context:
    """What comment and text lines said about the next data block."""

    segment: str | None = None
    section: str | None = None
    columns: list[str] | None = None
    units: list[str] | None = None
    text_lines: list[tuple[int, list[str], str]] = field(default_factory=list)


_SEGMENT_KEYS = {"segment", "segmentname", "segmenttype", "segmentstyle"}


_FAST_MIN_ROWS = 50
_NUMBER_CHARS = frozenset("0123456789+-.")


def _fast_rows(run: str, delimiter: str, decimal: str) -> np.ndarray | None:
    """Parse a run of data lines in C (pandas); None when any row needs a closer look."""
    import pandas as pd

    sep = DELIMITERS[delimiter]
    try:
        frame = pd.read_csv(io.StringIO(run), sep=r"\s+" if sep is None else sep,
                            header=None, decimal=decimal, dtype=float, engine="c",
                            skipinitialspace=True, na_filter=True)
    except (ValueError, pd.errors.ParserError):
        return None
    data = frame.to_numpy()
    if sep is not None and data.shape[1] > 1 and np.isnan(data[:, -1]).all():
        data = data[:, :-1]  # trailing delimiter at each line end
    return data if np.isfinite(data).all() else None


_NOT_NUMBER_LED = re.compile(r"^[ \t]*[^\s0-9+\-.]", re.MULTILINE)


def _run_end(text: str, offset: int) -> int:
    """Character offset of the first line at or after ``offset`` not led by a number."""
    match = _NOT_NUMBER_LED.search(text, offset)
    return match.start() if match else len(text)


def parse_table(text: str, source, encoding: str = "utf-8") -> Table:
    """Split decoded text into metadata and numeric blocks (see module docstring)."""
    text = text.replace("\r\n", "\n").replace("\r", "\n")
    lines = text.split("\n")
    delimiter, decimal = _choose_format(lines, source)
    split = _splitter(delimiter)
    table = Table(str(source), encoding, delimiter, decimal)
    ctx = _Context()
    chunks: list[np.ndarray] = []
    start = ncols = 0

    def close_block(last_line):
        nonlocal chunks
        if chunks:
            table.blocks.append(_make_block(chunks, start, last_line, ctx, table, split))
            ctx.text_lines = []
            ctx.columns = ctx.units = None
        chunks = []

    idx = offset = 0
    while idx < len(lines):
        line = lines[idx]
        i = idx + 1
        idx += 1
        line_offset, offset = offset, offset + len(line) + 1
        stripped = line.strip()
        if not stripped:
            continue
        if stripped[0] in _NUMBER_CHARS:
            end = _run_end(text, line_offset)
            n_lines = text.count("\n", line_offset, end)
            if end == len(text) and not text.endswith("\n"):
                n_lines += 1        # the last line of a file without a final newline
            data = (_fast_rows(text[line_offset:end], delimiter, decimal)
                    if n_lines >= _FAST_MIN_ROWS else None)
            if data is not None and (not chunks or data.shape[1] == ncols):
                if not chunks:
                    start, ncols = i, data.shape[1]
                chunks.append(data)
                idx, offset = i - 1 + n_lines, end
                continue
        if stripped.startswith(COMMENT_MARKS):
            close_block(i - 1)
            _comment(stripped.lstrip("#%/! \t"), i, ctx, table)
            continue
        if re.fullmatch(r"\[[^\]]+\]", stripped):
            close_block(i - 1)
            ctx.section = stripped[1:-1]
            ctx.segment = _segment_word(ctx.section) or ctx.segment
            continue
        fields = split(line)
        values = _numeric_fields(fields, decimal) if _NUMERIC_START.match(line) else None
        if values is not None and all(v is not None for v in values):
            if chunks and len(values) != ncols:
                raise DataError(f"ragged row: {len(values)} fields where the rows above "
                                f"have {ncols}", source=source, line=i)
            if not chunks:
                start, ncols = i, len(values)
            chunks.append(np.array([values], dtype=float))
            continue
        if chunks and values is not None:
            _raise_bad_row(fields, values, ncols, table, ctx, i)
        if chunks and _is_bad_cell_row(fields, ncols, lines, i, split, decimal):
            _raise_bad_row(fields, [to_float(f, decimal) for f in fields], ncols, table, ctx, i)
        close_block(i - 1)
        ctx.text_lines.append((i, fields, line))
    close_block(len(lines))
    for i, _, line in ctx.text_lines:
        table.meta.extend(parse_meta_line(line, split, i))
    if not table.blocks:
        raise DataError("no numeric data rows found (a header without data?)", source=source)
    return table


def _raise_bad_row(fields, values, ncols, table, ctx, line):
    if len(values) != ncols:
        raise DataError(f"ragged row: {len(values)} fields where the rows above have {ncols}",
                        source=table.source, line=line)
    bad = next(j for j, v in enumerate(values) if v is None)
    raise DataError(f"non-numeric cell {fields[bad]!r} in a data row", source=table.source,
                    line=line, column=_column_name(table, ctx, bad))


def _segment_word(text: str) -> str | None:
    t = text.lower()
    if re.search(r"\b(extend|approach|trace|ext|app|loading)\b", t):
        return "approach"
    if re.search(r"\b(retract|retrace|ret|withdraw|unloading)\b", t):
        return "retract"
    return None


_LIST_LINE = re.compile(r"^\s*(columns|fields|channels|column names|units|unit|column units)"
                        r"\s*[:=]\s*(.*)$", re.IGNORECASE)


def _comment(text: str, line: int, ctx: _Context, table: Table) -> None:
    listing = _LIST_LINE.match(text)
    if listing:
        names = list_items(listing.group(2))
        if "unit" in listing.group(1).lower():
            ctx.units = names
        else:
            ctx.columns = names
        return
    for item in parse_meta_line(text, None, line):
        key = re.sub(r"[^a-z]", "", item.key.lower())
        if key in _SEGMENT_KEYS:
            ctx.segment = _segment_word(item.value) or item.value
            table.meta.append(item)
        else:
            table.meta.append(item)


def _is_bad_cell_row(fields, ncols, lines, i, split, decimal) -> bool:
    """A text row wedged between data rows with the data's width: a bad cell, not a header."""
    if len(fields) != ncols or all(to_float(f, decimal) is None for f in fields):
        return False
    for nxt in lines[i:]:
        if nxt.strip():
            vals = _numeric_fields(split(nxt), decimal)
            return len(vals) == ncols and all(v is not None for v in vals)
    return False


def _column_name(table, ctx, index):
    names = ctx.columns
    if names is None and ctx.text_lines:
        names = ctx.text_lines[-1][1]
    return names[index] if names and index < len(names) else index


def _make_block(chunks, start, last, ctx: _Context, table: Table, split) -> Block:
    data = np.vstack(chunks)
    columns = _header_columns(data.shape[1], ctx, table)
    for i, _, line in ctx.text_lines:  # text before the block, other than its header
        table.meta.extend(parse_meta_line(line, split, i))
    bad = ~np.isfinite(data)
    if bad.any():
        r, c = np.argwhere(bad)[0]
        raise DataError(f"non-finite value {data[r, c]} in the data",
                        source=table.source, line=start + int(r),
                        column=columns[c].label if columns[c].name else int(c))
    return Block(columns, data, start, last, ctx.segment, ctx.section)


def _merge_unit_tokens(fields: list[str]) -> list[str]:
    """Whitespace-split 'freq (Hz) real imag' -> ['freq (Hz)', 'real', 'imag']."""
    merged: list[str] = []
    for token in fields:
        if merged and re.fullmatch(r"[\(\[].*[\)\]]", token):
            merged[-1] += " " + token
        else:
            merged.append(token)
    return merged


def _header_columns(ncols: int, ctx: _Context, table: Table) -> list[Column]:
    header, units = _header_lines(ncols, ctx, table)
    if header is None and ctx.columns and len(ctx.columns) == ncols:
        header = ctx.columns
    if units is None and ctx.units and len(ctx.units) == ncols:
        units = ctx.units
    if header is None:
        previous = table.blocks[-1].columns if table.blocks else []
        if len(previous) == ncols and any(c.name for c in previous):
            return list(previous)  # one header for several segment blocks
        return [Column(j, "") for j in range(ncols)]
    columns = []
    for j, label in enumerate(header):
        name, unit = split_name_unit(label)
        if units is not None:
            unit = unbracket(units[j]) or unit
        start = _trailing_group(name) if unit is None else None
        columns.append(Column(j, name, unit, name[start + 1:-1].strip() if start else None))
    return columns


def _header_lines(ncols: int, ctx: _Context, table: Table):
    """(header fields, units fields) from the text lines just before a block, which are
    then no longer metadata.  An explicit '# columns:' line wins over a header row."""
    if ctx.columns and len(ctx.columns) == ncols:
        return None, None
    if table.delimiter == "whitespace":
        ctx.text_lines = [(i, _merge_unit_tokens(f) if len(f) > ncols else f, line)
                          for i, f, line in ctx.text_lines]
    text = [t for t in ctx.text_lines
            if not (table.delimiter == "whitespace" and re.search(r"[;=]|:\s", t[2]))]
    if not text or len(text[-1][1]) != ncols or not _all_text(text[-1][1], table.decimal):
        return None, None
    used = [text[-1]]
    header, units = text[-1][1], None
    if len(text) >= 2 and len(text[-2][1]) == ncols and _all_units(text[-1][1]) \
            and _all_text(text[-2][1], table.decimal):
        used = text[-2:]
        header, units = text[-2][1], text[-1][1]
    ctx.text_lines = [t for t in ctx.text_lines if t not in used]
    return header, units


def _all_text(fields, decimal) -> bool:
    return all(to_float(f, decimal) is None for f in fields)


def _all_units(fields) -> bool:
    return all(unbracket(f) and try_parse_unit(unbracket(f)) is not None for f in fields)


def sniff(path) -> Table:
    """Read a delimited text file into a :class:`Table`."""
    text, encoding = read_text(path)
    return parse_table(text, path, encoding)
