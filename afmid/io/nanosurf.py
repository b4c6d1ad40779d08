"""Nanosurf .nid files: an INI-style text header, then '#!' and binary int data.

Only spectra (one line of points, as the thermal tune writes them) are read;
the header's own thermal fit is kept in ``meta['header']``.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from ..errors import DataError
from .table import MetaItem

_DTYPES = {(16, "Signed"): "i2", (32, "Signed"): "i4", (16, "Unsigned"): "u2",
           (32, "Unsigned"): "u4"}


def is_nid(head: bytes) -> bool:
    return head.lstrip().startswith(b"[DataSet]")


def parse_nid(path) -> tuple[dict[str, dict[str, str]], bytes]:
    raw = Path(path).read_bytes()
    marker = raw.find(b"#!")
    if marker < 0:
        raise DataError("Nanosurf .nid file without its '#!' data marker (truncated?)",
                        source=path)
    sections: dict[str, dict[str, str]] = {}
    current = None
    try:
        header = raw[:marker].decode("utf-8")
    except UnicodeDecodeError:
        header = raw[:marker].decode("latin-1")
    for line in header.splitlines():
        line = line.strip()
        if re.fullmatch(r"\[.+\]", line):
            current = sections.setdefault(line[1:-1], {})
        elif "=" in line and current is not None:
            key, _, value = line.partition("=")
            current[key.strip()] = value.strip()
    return sections, raw[marker + 2:]


def read_nid_spectra(path) -> list[tuple[str, str, np.ndarray, np.ndarray, list[MetaItem]]]:
    """[(frame name, unit, freq Hz, values in unit, header items)] for each 1-D data set."""
    sections, payload = parse_nid(path)
    info = sections.get("DataSet-Info", {})
    items = [MetaItem(k.rstrip(":"), v, None, 0) for k, v in info.items()
             if not k.startswith("--")]
    out, offset = [], 0
    groups = sections.get("DataSet", {})
    for key in sorted(k for k in groups if re.fullmatch(r"Gr\d+-Ch\d+", k)):
        ds = sections.get(groups[key])
        if ds is None:
            continue
        points, lines = int(ds.get("Points", 0)), int(ds.get("Lines", 1))
        dtype = _DTYPES.get((int(ds.get("SaveBits", 32)), ds.get("SaveSign", "Signed")))
        if dtype is None or points <= 0:
            raise DataError(f"unsupported data layout in {groups[key]}", source=path)
        order = "<" if ds.get("SaveOrder", "Intel") == "Intel" else ">"
        count = points * max(lines, 1)
        size = count * np.dtype(dtype).itemsize
        if offset + size > len(payload):
            raise DataError(f"{groups[key]}: data shorter than its header says (truncated?)",
                            source=path)
        ints = np.frombuffer(payload, order + dtype, count, offset).astype(float)
        offset += size
        if lines > 1:
            continue
        bits = int(ds.get("SaveBits", 32))
        full = 2.0 ** bits
        lo = float(ds["Dim2Min"]) if "Dim2Min" in ds else 0.0
        span = float(ds.get("Dim2Range", full))
        zero = full / 2 if ds.get("SaveSign", "Signed") == "Signed" else 0.0
        values = lo + span * (ints + zero) / full
        f0, frange = float(ds.get("Dim0Min", 0)), float(ds.get("Dim0Range", points - 1))
        freq = f0 + frange * np.arange(points) / max(points - 1, 1)
        out.append((ds.get("Frame", groups[key]), ds.get("Dim2Unit", ""), freq, values, items))
    if not out:
        raise DataError("no one-dimensional data set (spectrum) in this .nid file", source=path)
    return out
