"""Every reader fuzzed (tests/fuzz_readers.py): only a DataError naming the file ever comes
out, within a deadline per input, and within a memory limit.

Each strategy runs in a child process under RLIMIT_AS, so a reader that believes a header
and allocates gigabytes fails here with a MemoryError instead of slowing the machine.  The
examples are drawn from a fixed seed (the same inputs on every run); to fuzz further, run
``python tests/fuzz_readers.py STRATEGY EXAMPLES SEED`` by hand.
"""

from __future__ import annotations

import resource
import subprocess
import sys

import pytest

from conftest import ROOT

MEMORY_LIMIT = 3 * 2 ** 30          # bytes of address space for the child
EXAMPLES = {"random_bytes": 300, "truncated": 120, "mutated": 120, "header_numbers": 160}


def _limit_memory():
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT, MEMORY_LIMIT))


@pytest.mark.parametrize("strategy", sorted(EXAMPLES))
def test_only_data_errors_escape_the_readers(strategy):
    run = subprocess.run([sys.executable, str(ROOT / "tests" / "fuzz_readers.py"), strategy,
                          str(EXAMPLES[strategy])], cwd=ROOT / "tests", capture_output=True,
                         text=True, timeout=900, preexec_fn=_limit_memory)
    assert run.returncode == 0, run.stdout[-4000:] + run.stderr[-8000:]


def test_the_fuzzer_fails_on_a_reader_that_raises_something_else(tmp_path, monkeypatch):
    """The harness itself can fail: a reader raising KeyError is caught."""
    sys.path.insert(0, str(ROOT / "tests"))
    try:
        import fuzz_readers
    finally:
        sys.path.remove(str(ROOT / "tests"))

    def broken(path, kind=None, **options):
        raise KeyError("header")
    monkeypatch.setattr(fuzz_readers, "read_any", broken)
    with pytest.raises(KeyError):
        fuzz_readers.run("random_bytes", 5)
