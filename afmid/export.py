"""Writing results safely: atomic files, no silent overwrites, JSON of numpy values."""

from __future__ import annotations

import json
import math
import os
import tempfile
from pathlib import Path

import numpy as np

from .errors import DataError


def jsonable(value):
    """Plain-Python copy of results (numpy scalars/arrays, complex, paths, NaN -> None)."""
    if isinstance(value, dict):
        return {str(k): jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [jsonable(v) for v in value]
    if isinstance(value, np.ndarray):
        return jsonable(value.tolist())
    if isinstance(value, np.generic):
        return jsonable(value.item())
    if isinstance(value, complex):
        return {"real": value.real, "imag": value.imag}
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, Path):
        return str(value)
    if hasattr(value, "items") and not isinstance(value, (str, bytes)):
        return jsonable(dict(value.items()))
    return value


def atomic_write_bytes(path, data: bytes) -> Path:
    """Write via a temporary file in the same folder and rename, so a reader never
    sees half a file and a crash leaves the old one intact."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def atomic_write_text(path, text: str) -> Path:
    return atomic_write_bytes(path, text.encode("utf-8"))


def write_json(path, value) -> Path:
    return atomic_write_text(path, json.dumps(jsonable(value), indent=2, allow_nan=False) + "\n")


def prepare_outdir(outdir, names, *, overwrite: bool = False) -> Path:
    """Create OUTDIR; refuse when any of ``names`` already exists there (unless overwrite)."""
    outdir = Path(outdir)
    if outdir.exists() and not outdir.is_dir():
        raise DataError("output path exists and is not a folder", source=outdir)
    existing = [n for n in names if (outdir / n).exists()]
    if existing and not overwrite:
        raise DataError(f"would overwrite {', '.join(existing)}; pass --overwrite or choose "
                        "another -o folder", source=outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    return outdir
