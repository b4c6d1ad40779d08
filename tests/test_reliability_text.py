"""Text readers stay linear in time, and bounded in memory, on bad and pathological input.

Every timing property is measured in a child interpreter under an address-space cap
(RLIMIT_AS) and a timeout.  The sizes make a quadratic reader miss the timeout by
orders of magnitude: before the fix, 16,000 rows with a bad cell near the end took
25 s (100,000 rows: some 15 minutes) and a 50,000-character comment line 23 s, while
the linear reader takes a fraction of a second for each file here.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROWS = 100_000
LONG = 200_000                 # characters in a pathological line or token
MEMORY_CAP = 2 << 30           # bytes of address space for the child
READ_LIMIT = 2.0               # s for one read in the child (linear code: ~0.3 s)
CHILD_TIMEOUT = 90             # s for a whole child (all its reads)
HEADER = "# spring constant: 0.1 N/m\nf (Hz),re,im\n"
FIRST_DATA_LINE = 3            # 1-based line of row 0 below HEADER

CHILD = r"""
import json, resource, sys, time
resource.setrlimit(resource.RLIMIT_AS, ({cap}, {cap}))
import afmid
from afmid.io.inspect import inspect_file

READERS = {{"frf": afmid.read_frf, "inspect": inspect_file}}
for name, path, reader in json.loads(sys.argv[1]):
    start = time.perf_counter()
    out = {{"name": name}}
    try:
        result = READERS[reader](path)
        out["ok"] = True
        if reader == "inspect":
            out["report"] = result
    except afmid.DataError as exc:
        out.update(ok=False, message=str(exc), reason=exc.reason, line=exc.line,
                   column=exc.column, source=exc.source)
    except Exception as exc:  # a raw traceback is a failure of the property under test
        out.update(ok=False, crash=f"{{type(exc).__name__}}: {{exc}}"[:300])
    out["seconds"] = time.perf_counter() - start
    print(json.dumps(out), flush=True)
"""


def run_child(cases: list[tuple[str, Path, str]], timeout: float = CHILD_TIMEOUT) -> dict:
    """Read each (name, path, reader) in one capped child; {name: result}."""
    payload = json.dumps([(name, str(path), reader) for name, path, reader in cases])
    script = CHILD.format(cap=MEMORY_CAP)
    env = {**os.environ, "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1",
           "MPLBACKEND": "Agg"}
    try:
        done = subprocess.run([sys.executable, "-c", script, payload], capture_output=True,
                              text=True, timeout=timeout, env=env)
    except subprocess.TimeoutExpired as exc:
        partial = exc.stdout.decode() if isinstance(exc.stdout, bytes) else (exc.stdout or "")
        finished = [json.loads(line)["name"] for line in partial.splitlines() if line]
        pytest.fail(f"child did not finish in {timeout} s; finished: {finished}")
    assert done.returncode == 0, done.stderr[-2000:]
    results = [json.loads(line) for line in done.stdout.splitlines() if line.strip()]
    return {r["name"]: r for r in results}


def data_rows(n: int, sep: str = ",", decimal: str = ".") -> list[str]:
    rows = [f"{i + 1}{sep}{0.5 * i:.6g}{sep}{-0.25 * i:.6g}" for i in range(n)]
    return [r.replace(".", ",") for r in rows] if decimal == "," else rows


# ------------------------------------------------------------------ bad cells
POSITIONS = {"start": 0, "middle": ROWS // 2, "end": ROWS - 1}
# kind -> (bad row from its 1-based frequency, message, column named)
BAD_KINDS = {
    "text": ("{f},abc,0", "non-numeric cell 'abc'", "re"),
    "empty": ("{f},,0", "non-numeric cell ''", "re"),
    "nan": ("{f},nan,0", "non-finite value nan", "re"),
    "inf": ("{f},1,-inf", "non-finite value -inf", "im"),
    "short": ("{f},1", "ragged row: ", None),
    "extra field": ("{f},1,0,7", "ragged row: ", None),
    "text first cell": ("x{f},1,0", "non-numeric cell 'x", "f (Hz)"),
}
# A text cell first in the first row reads as a header row, and first in the last row
# as a footer ('Total,12,5'): neither is a bad cell, so those two are not tested here.
BAD_CASES = [(kind, pos) for kind in BAD_KINDS for pos in POSITIONS
             if not (kind == "text first cell" and pos in ("start", "end"))]
FORMATS = {"semicolon, decimal comma": (";", ","), "tab": ("\t", "."),
           "whitespace": (" ", ".")}


def _bad_file(folder: Path, name: str, row: int, bad: str, sep=",", decimal=".") -> Path:
    rows = data_rows(ROWS, sep, decimal)
    rows[row] = bad.format(f=row + 1).replace(",", sep)
    path = folder / (name.replace(" ", "_").replace(",", "") + ".csv")
    path.write_text(HEADER.replace(",", sep) + "\n".join(rows) + "\n")
    return path


@pytest.fixture(scope="module")
def bad_cell_reads(tmp_path_factory):
    folder = tmp_path_factory.mktemp("bad_cells")
    cases, expected = [], {}
    for kind, pos in BAD_CASES:
        bad, message, column = BAD_KINDS[kind]
        name = f"{kind} at {pos}"
        cases.append((name, _bad_file(folder, name, POSITIONS[pos], bad), "frf"))
        expected[name] = (FIRST_DATA_LINE + POSITIONS[pos], message, column)
    for fmt, (sep, decimal) in FORMATS.items():
        name = f"text near the end, {fmt}"
        cases.append((name, _bad_file(folder, name, ROWS - 7, "{f},abc,0", sep, decimal),
                      "frf"))
        expected[name] = (FIRST_DATA_LINE + ROWS - 7, "non-numeric cell 'abc'", "re")
    rows = data_rows(ROWS)
    for k, row in enumerate((ROWS // 10, ROWS // 2, ROWS - 3)):  # the first is reported
        rows[row] = f"{row + 1},bad{k},0"
    several = folder / "several.csv"
    several.write_text(HEADER + "\n".join(rows) + "\n")
    cases.append(("several bad cells", several, "frf"))
    expected["several bad cells"] = (FIRST_DATA_LINE + ROWS // 10, "non-numeric cell 'bad0'",
                                     "re")
    return run_child(cases), expected, {name: path for name, path, _ in cases}


@pytest.mark.parametrize("name", [f"{k} at {p}" for k, p in BAD_CASES]
                         + [f"text near the end, {f}" for f in FORMATS]
                         + ["several bad cells"])
def test_bad_cell_is_reported_with_line_and_column_in_linear_time(bad_cell_reads, name):
    results, expected, paths = bad_cell_reads
    result = results[name]
    line, message, column = expected[name]
    assert "crash" not in result, result
    assert result["ok"] is False, f"{name}: a bad file was read as good"
    assert message in result["reason"], result["message"]
    assert result["source"] == str(paths[name])
    assert result["line"] == line, result["message"]
    assert result["column"] == column, result["message"]
    assert f"line {line}" in result["message"]
    assert result["seconds"] < READ_LIMIT, f"{name}: {result['seconds']:.2f} s"


# ------------------------------------------------------------------ pathological lines
TAIL_ROWS = 300
TAIL = "\n".join(data_rows(TAIL_ROWS)) + "\n"
# name -> (file text, whether it is a good file afmid must read)
PATHOLOGICAL = {
    "long comment line": ("# " + "a" * LONG + "\n" + HEADER + TAIL, True),
    "long comment ending in a colon": ("# " + "a" * LONG + ": 1\n" + HEADER + TAIL, True),
    "long key, spaces, then x": ("# key" + " " * LONG + "x\n" + HEADER + TAIL, True),
    "long header line without separator": ("a b " * (LONG // 4) + "\n" + HEADER + TAIL, True),
    "line of 1e6 commas": ("," * 1_000_000 + "\n" + HEADER + TAIL, True),
    "1e5 spaces then x": (" " * 100_000 + "x\n" + HEADER + TAIL, True),
    "long run of digits in a value": ("# spring constant: " + "1" * LONG + "x\n" + HEADER
                                      + TAIL, True),
    "long exponent in a value": ("# spring constant: 1 x 10^" + "9" * LONG + " N/m\n"
                                 + HEADER + TAIL, True),
    "x then spaces in a value": ("# spring constant: 1 x" + " " * LONG + "y\n" + HEADER
                                 + TAIL, True),
    "value, unit pairs on one line": ("# " + "a;1;" * (LONG // 4) + "\n" + HEADER + TAIL,
                                      True),
    "long column name": ("f (Hz)," + "r" * LONG + "e,im\n" + TAIL, False),
    "deep '(' in a column name": ("f (Hz)," + "(" * LONG + "re,im\n" + TAIL, False),
    "deep '[' in a column name": ("f (Hz),re " + "[" * LONG + ",im\n" + TAIL, False),
    "deep '(' in a unit": ("f (Hz),re (" + "(" * LONG + "),im\n" + TAIL, False),
    "'^' and spaces in a unit": ("f (Hz),re (m^" + " " * LONG + "x),im\n" + TAIL, False),
    "bracket tokens in a whitespace header": (
        "f (Hz) re im" + " (b)" * (LONG // 4) + "\n" + TAIL.replace(",", " "), False),
}


@pytest.fixture(scope="module")
def pathological_reads(tmp_path_factory):
    folder = tmp_path_factory.mktemp("pathological")
    cases = []
    for k, (name, (text, _)) in enumerate(PATHOLOGICAL.items()):
        path = folder / f"case{k}.csv"
        path.write_text(text)
        cases.append((name, path, "inspect"))
    return run_child(cases)


@pytest.mark.parametrize("name", list(PATHOLOGICAL))
def test_pathological_line_costs_linear_time(pathological_reads, name):
    result = pathological_reads[name]
    assert "crash" not in result, result
    assert result["seconds"] < READ_LIMIT, f"{name}: {result['seconds']:.2f} s"
    report = result["report"]
    if PATHOLOGICAL[name][1]:
        assert report["ok"], report.get("error")
        assert report["record"]["points"] == TAIL_ROWS
    elif not report["ok"]:  # one readable line, however long the offending text
        assert "\n" not in report["error"] and len(report["error"]) < 1000, report["error"]


def test_non_finite_header_constant_is_not_a_calibration(pathological_reads):
    warnings = pathological_reads["long exponent in a value"]["report"]["record"]["warnings"]
    assert any("not a finite number" in w for w in warnings), warnings


LONG_CELLS = {
    "long run of digits in a cell": ("{f}," + "1" * LONG + "x,0", "non-numeric cell", "re"),
    "1e6 commas inside a row": ("{f}," + "," * 1_000_000 + "1", "ragged row", None),
}


@pytest.mark.parametrize("name", list(LONG_CELLS))
def test_long_bad_cell_named_in_a_short_message(tmp_path, name):
    bad, message, column = LONG_CELLS[name]
    path = _bad_file(tmp_path, "long", ROWS - 10, bad)
    result = run_child([(name, path, "frf")])[name]
    assert "crash" not in result, result
    assert message in result["reason"] and result["column"] == column, result["message"]
    assert result["line"] == FIRST_DATA_LINE + ROWS - 10
    assert len(result["message"]) < 500
    assert result["seconds"] < READ_LIMIT, f"{name}: {result['seconds']:.2f} s"


def test_trailing_delimiters_on_a_row_are_not_data(tmp_path):
    rows = data_rows(ROWS)
    rows[ROWS // 2] += "," * 1_000_000
    path = tmp_path / "trailing.csv"
    path.write_text(HEADER + "\n".join(rows) + "\n")
    result = run_child([("trailing", path, "inspect")])["trailing"]
    assert result["report"]["ok"], result["report"].get("error")
    assert result["report"]["record"]["points"] == ROWS
    assert result["seconds"] < READ_LIMIT


# ------------------------------------------------------------------ growth
def test_read_time_grows_linearly_with_size(tmp_path):
    """Eight times the size costs about eight times the time (quadratic: 64 times)."""
    small, large = 25_000, 200_000
    cases = []
    for n in (small, large):
        rows = data_rows(n)
        rows[n - 5] = f"{n - 4},abc,0"
        bad = tmp_path / f"bad{n}.csv"
        bad.write_text(HEADER + "\n".join(rows) + "\n")
        comment = tmp_path / f"comment{n}.csv"
        comment.write_text("# " + "a" * (4 * n) + "\n" + HEADER + TAIL)
        for repeat in range(3):
            cases += [(f"bad {n} {repeat}", bad, "frf"),
                      (f"comment {n} {repeat}", comment, "inspect")]
    results = run_child(cases)

    def best(label, n):
        return min(results[f"{label} {n} {r}"]["seconds"] for r in range(3))

    for label in ("bad", "comment"):
        ratio = best(label, large) / max(best(label, small), 1e-3)
        assert ratio < 24, f"{label}: {ratio:.1f} times the time for 8 times the size"


def test_cli_inspect_reports_a_late_bad_cell_quickly(tmp_path):
    path = _bad_file(tmp_path, "cli", ROWS - 1, "{f},abc,0")
    done = subprocess.run([sys.executable, "-m", "afmid", "inspect", str(path)],
                          capture_output=True, text=True, timeout=30,
                          env={**os.environ, "OPENBLAS_NUM_THREADS": "1", "MPLBACKEND": "Agg"})
    assert done.returncode != 0
    output = done.stdout + done.stderr
    assert f"line {FIRST_DATA_LINE + ROWS - 1}, column 're'" in output, output


# ------------------------------------------------------------------ small fixes, in process
@pytest.mark.parametrize("unit", ["km^400", "1/km^-400", "m^1..2", "Gm^99999"])
def test_unit_out_of_range_is_a_unit_error(unit):
    from afmid.units import UnitError, parse_unit, try_parse_unit

    with pytest.raises(UnitError):
        parse_unit(unit)
    assert try_parse_unit(unit) is None


@pytest.mark.parametrize("exponent", ["400", "-400", "9" * 5000])
def test_value_exponent_beyond_floats_is_no_exception(exponent):
    from afmid.io.table import split_value_unit

    value, unit = split_value_unit(f"2.5 x 10^{exponent} N/m")
    assert unit == "N/m"
    assert value in (0.0, float("inf"))


def test_blank_lines_inside_a_block_keep_line_numbers(write):
    import afmid

    rows = data_rows(40)
    rows[30] = "31,nan,0"
    text = HEADER + "\n".join(rows[:10]) + "\n\n\n" + "\n".join(rows[10:]) + "\n"
    with pytest.raises(afmid.DataError) as err:
        afmid.read_frf(write("blank_lines.csv", text))
    assert err.value.line == FIRST_DATA_LINE + 30 + 2 and err.value.column == "re"


def test_whitespace_header_with_unit_tokens_names_the_bad_column(write):
    import afmid

    rows = [r.replace(",", " ") for r in data_rows(300)]
    rows[200] = "201 0.5 abc"
    text = "f (Hz) re im\n" + "\n".join(rows) + "\n"
    with pytest.raises(afmid.DataError) as err:
        afmid.read_frf(write("ws.txt", text))
    assert err.value.line == 202 and err.value.column == "im"


def test_file_led_by_kilobytes_of_blanks_is_text(write):
    import afmid

    text = " " * 10_000 + "\n" * 5_000 + HEADER + "\n".join(data_rows(50)) + "\n"
    assert len(afmid.read_frf(write("blanks_first.csv", text))) == 50
    with pytest.raises(afmid.DataError, match="file is empty"):
        afmid.read_frf(write("only_blanks.csv", " \n" * 5_000))
