"""The registry of file layouts afmid reads: each recipe detects its files and
loads them into data objects.  Adding a lab's export format is one new entry.
"""

from __future__ import annotations

import tempfile
import zipfile
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np

from ..errors import DataError
from . import kinds, nanoscope
from .metadata import recognise
from .nanosurf import is_nid, read_nid_spectra
from .table import decode_bytes, parse_table

KINDS = ("force", "frf", "creep", "thermal")


@dataclass(frozen=True)
class Recipe:
    name: str
    description: str
    detect: Callable[[Path, bytes], bool]
    load: Callable[..., list]          # (path, kind, **options) -> list of data objects


# ----------------------------------------------------------------- delimited text
def _load_text(path, kind, *, columns=None, units=None, text=None, **_):
    if text is None:
        raw = Path(path).read_bytes()
        text, encoding = decode_bytes(raw, path)
    else:
        encoding = "utf-8"
    if text.lstrip()[:1] in ("{", "[") and _is_json(text):
        raise DataError("a JSON document (results or metadata), not a measurement export",
                        source=path)
    table = parse_table(text, path, encoding)
    if kind is None and columns is None and all(
            not c.name for b in table.blocks for c in b.columns):
        n = table.blocks[0].data.shape[1]
        raise DataError(f"{n} numeric columns but no header naming them; name the kind and "
                        "the columns, e.g. read_creep(path, columns={'t': 0, 'u': 1, 'y': 2}, "
                        "units={'t': 's', 'u': 'V', 'y': 'um'}) or afmid inspect --kind creep "
                        "--columns t=0,u=1,y=2 --units t=s,u=V,y=um", source=path)
    if kind is None:
        kind, reason = kinds.detect_kind(table)
        if kind is None:
            raise DataError(f"cannot tell what this file measures; closest {reason} "
                            "(name the kind with --kind / the read_* function)", source=path)
    reader = kinds.READERS[kind][0]
    return [reader(table, columns=columns, units=units)]


def _is_json(text: str) -> bool:
    import json

    try:
        json.loads(text)
    except ValueError:
        return False
    return True


def _detect_text(path, head):
    try:
        decode_bytes(head, path)
    except DataError:
        return False
    return True


# ----------------------------------------------------------------- Nanosurf .nid
def _load_nid(path, kind, **_):
    if kind not in (None, "thermal"):
        raise DataError(f"afmid reads Nanosurf .nid spectra as thermal tunes, not as {kind}",
                        source=path)
    frames = read_nid_spectra(path)
    name, unit_text, freq, values, items = next(
        (f for f in frames if "fit" not in f[0].lower()), frames[0])
    from ..units import parse_unit

    unit = parse_unit(unit_text)
    quantity = unit.quantity or ""
    if not quantity.startswith(("asd", "psd")):
        raise DataError(f"data set {name!r} is in {unit_text!r}, not a spectral density",
                        source=path)
    values = unit.to_si(values)
    warnings = [f"data set {name!r} read; others: {[f[0] for f in frames if f[0] != name]}"]
    if quantity.startswith("asd"):
        values = values ** 2
        warnings.append(f"amplitude density {unit_text!r} squared to a PSD")
    constants, header, meta_warnings = recognise(items)
    meta = {"source": str(path), "kind": "thermal", "format": "Nanosurf .nid (binary)",
            "columns": {"freq": {"column": "Frequency", "unit": "Hz"},
                        "psd": {"column": name, "unit": unit_text}},
            "header": header, **constants, "warnings": warnings + meta_warnings}
    from ..data import ThermalSpectrum

    keep = freq > 0 if freq[0] == 0 and values[0] == 0 else np.ones(len(freq), bool)
    return [ThermalSpectrum(freq[keep], values[keep],
                            unit="V^2/Hz" if quantity.endswith("voltage") else "m^2/Hz",
                            meta=meta)]


# ----------------------------------------------------------------- Bruker
def _load_nanoscope(path, kind, **_):
    if not nanoscope.is_force_path(path):
        raise DataError("a Bruker NanoScope image file: afmid reads NanoScope force "
                        "files (force curves, Force Volume maps), not images", source=path)
    if kind not in (None, "force"):
        raise DataError(f"NanoScope force files hold force curves, not {kind} data",
                        source=path)
    return nanoscope.read(path)[1]


# ----------------------------------------------------------------- zip
def _load_zip(path, kind, **options):
    try:
        archive = zipfile.ZipFile(path)
    except zipfile.BadZipFile:
        raise DataError("not a readable zip archive", source=path) from None
    objects = []
    with archive, tempfile.TemporaryDirectory() as tmp:
        members = [m for m in archive.infolist() if not m.is_dir()
                   and not Path(m.filename).name.startswith(".")]
        if not members:
            raise DataError("the zip archive is empty", source=path)
        for member in sorted(members, key=lambda m: m.filename):
            target = Path(tmp) / Path(member.filename).name
            target.write_bytes(archive.read(member))
            recipe = find_recipe(target)
            for obj in recipe.load(target, kind, **options):
                objects.append(obj.with_meta(source=f"{path}!{member.filename}"))
    return objects


# ----------------------------------------------------------------- registry
def _vendor():
    from . import vendor
    return vendor


RECIPES: list[Recipe] = [
    Recipe("afmformats", "JPK, Asylum/Igor and HDF5 force files through afmformats",
           lambda p, h: p.suffix.lower() in _vendor().SUFFIXES,
           lambda p, kind, **o: _vendor().load(p, kind, **o)),
    Recipe("nanosurf-nid", "Nanosurf .nid spectrum (thermal tune)",
           lambda p, h: is_nid(h), _load_nid),
    Recipe("bruker", "Bruker NanoScope force curve or Force Volume map (.spm, .001, ...)",
           lambda p, h: nanoscope.is_nanoscope(h), _load_nanoscope),
    Recipe("zip", "zip archive of files afmid reads",
           lambda p, h: h.startswith(b"PK\x03\x04"), _load_zip),
    Recipe("text", "delimited text export (CSV, TSV, whitespace; any lab layout)",
           _detect_text, _load_text),
]


def find_recipe(path) -> Recipe:
    path = Path(path)
    head = b""
    if path.exists() and path.is_file():
        with open(path, "rb") as fh:
            head = fh.read(4096)
    for recipe in RECIPES:
        if recipe.detect(path, head):
            return recipe
    return _UNKNOWN


def _load_unknown(path, kind, **_):
    path = Path(path)
    if not path.exists():
        raise DataError("file not found", source=path)
    if path.is_dir():
        raise DataError("is a folder, not a file", source=path)
    if path.stat().st_size == 0:
        raise DataError("file is empty", source=path)
    raise DataError("not a format afmid reads (binary content that no recipe recognises); "
                    f"afmid reads: {', '.join(r.description for r in RECIPES)}", source=path)


_UNKNOWN = Recipe("unknown", "no recipe", lambda p, h: True, _load_unknown)


def load(path, kind=None, **options) -> tuple[Recipe, list]:
    """Load every data object in a file (of ``kind``, or the detected one)."""
    if kind is not None and kind not in KINDS:
        raise DataError(f"unknown kind {kind!r}; one of {KINDS}")
    recipe = find_recipe(path)
    return recipe, recipe.load(Path(path), kind, **options)
