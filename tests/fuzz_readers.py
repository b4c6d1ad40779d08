"""The readers fuzzed: random bytes, truncations, byte mutations and absurd header numbers
made from the real files, each read the way `afmid inspect` and the read_* functions
read it.  Only a DataError may come out, within DEADLINE per input.

Run by tests/test_fuzz_readers.py in a child process with a memory limit (a reader that
allocates what a header claims shows up there as a MemoryError, not as a slow machine);
run by hand with ``python tests/fuzz_readers.py STRATEGY [EXAMPLES] [SEED]``.
"""

from __future__ import annotations

import io
import re
import sys
import tempfile
import warnings
import zipfile
from datetime import timedelta
from pathlib import Path

from hypothesis import HealthCheck, given, note, seed, settings
from hypothesis import strategies as st

import afmid
from afmid.io import read_any
from afmid.io.inspect import inspect_file

ROOT = Path(__file__).resolve().parent.parent
SEED_DIRS = [ROOT / "tests" / "data", ROOT / "datasets" / "real",
             ROOT.parent / "shared" / "data" / "real"]
LARGEST_SEED = 1_000_000        # bytes; mutating bigger files only repeats their reads
DEADLINE = timedelta(seconds=10)
KINDS = (None, "force", "frf", "creep", "thermal")
SUFFIXES = (".csv", ".txt", ".tsv", ".dat", ".tnd", ".nid", ".spm", ".001", ".zip",
            ".jpk-force", ".jpk-force-map", ".jpk-qi-data", ".ibw", ".h5", "")
ODD_NUMBERS = ("1e308", "-1e308", "1e-308", "-1", "0", "nan", "inf", "-inf", "NaN",
               "99999999999999999999", "2147483648", "4294967296", "-2147483649", "1e9",
               "0x7fffffff", "", "1,5", "1.2.3")
NUMBER = re.compile(rb"(?<![\w.])[-+]?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?(?![\w.])")


def seed_files() -> list[Path]:
    """The real files fuzzing starts from (the shared ones only where present)."""
    found = {}
    for folder in SEED_DIRS:
        if folder.is_dir():
            for path in sorted(folder.rglob("*")):
                if path.is_file() and path.suffix != ".md" and path.stat().st_size <= LARGEST_SEED:
                    found.setdefault(path.name, path)
    return sorted(found.values())


SEEDS = seed_files()


def read_as_users_do(data: bytes, suffix: str, kind) -> None:
    """Read ``data`` as a file: detection alone, then as ``kind``, then as inspect does."""
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / f"fuzzed{suffix}"
        path.write_bytes(data)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            for as_kind in dict.fromkeys((None, kind)):
                try:
                    read_any(path, as_kind)
                except afmid.DataError as exc:
                    assert str(path) in str(exc), f"the error does not name the file: {exc}"
            report = inspect_file(path, kind)
            assert report["ok"] or report["error"], report


def _mutated(data: bytes, edits) -> bytes:
    out = bytearray(data)
    for where, what in edits:
        if out:
            out[where % len(out)] = what
    return bytes(out)


def _odd_header_number(data: bytes, which: int, value: str) -> bytes:
    """One number of the file's text header (or of a zip member's) replaced by ``value``."""
    if data[:2] == b"PK":
        return _in_one_member(data, which, lambda text: _odd_header_number(text, which, value))
    numbers = list(NUMBER.finditer(data[:65536]))
    if not numbers:
        return data
    match = numbers[which % len(numbers)]
    return data[:match.start()] + value.encode() + data[match.end():]


def _in_one_member(data: bytes, which: int, change) -> bytes:
    try:
        with zipfile.ZipFile(io.BytesIO(data)) as source:
            members = [(info, source.read(info)) for info in source.infolist()]
    except (zipfile.BadZipFile, OSError, EOFError, RuntimeError, NotImplementedError):
        return data
    texts = [i for i, (info, _) in enumerate(members)
             if info.filename.endswith((".properties", ".txt", ".csv", ".tsv"))]
    if not texts:
        return data
    chosen = texts[which % len(texts)]
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as target:
        for i, (info, content) in enumerate(members):
            target.writestr(info.filename, change(content) if i == chosen else content)
    return out.getvalue()


FUZZ = settings(deadline=DEADLINE, database=None, print_blob=True,
                suppress_health_check=list(HealthCheck))
seed_file = st.sampled_from(SEEDS) if SEEDS else st.nothing()
kinds = st.sampled_from(KINDS)


@given(data=st.binary(max_size=4096), suffix=st.sampled_from(SUFFIXES), kind=kinds)
def random_bytes(data, suffix, kind):
    read_as_users_do(data, suffix, kind)


@given(path=seed_file, cut=st.floats(0, 1), kind=kinds)
def truncated(path, cut, kind):
    data = path.read_bytes()
    note(f"{path.name} cut at {int(cut * len(data))} of {len(data)} bytes")
    read_as_users_do(data[:int(cut * len(data))], path.suffix, kind)


@given(path=seed_file, kind=kinds,
       edits=st.lists(st.tuples(st.integers(0, 2 ** 31), st.integers(0, 255)), min_size=1,
                      max_size=16))
def mutated(path, kind, edits):
    note(f"{path.name} with bytes set {edits}")
    read_as_users_do(_mutated(path.read_bytes(), edits), path.suffix, kind)


@given(path=seed_file, kind=kinds, which=st.integers(0, 10 ** 6),
       value=st.sampled_from(ODD_NUMBERS))
def header_numbers(path, kind, which, value):
    note(f"{path.name}: header number {which} set to {value!r}")
    read_as_users_do(_odd_header_number(path.read_bytes(), which, value), path.suffix, kind)


STRATEGIES = {f.__name__: f for f in (random_bytes, truncated, mutated, header_numbers)}


def run(name: str, examples: int, fixed_seed: int = 0) -> None:
    """Run one strategy for ``examples`` inputs; raises on the first escaping exception."""
    test = STRATEGIES[name]
    seed(fixed_seed)(settings(FUZZ, max_examples=examples)(test))()


if __name__ == "__main__":
    run(sys.argv[1], int(sys.argv[2]) if len(sys.argv) > 2 else 100,
        int(sys.argv[3]) if len(sys.argv) > 3 else 0)
