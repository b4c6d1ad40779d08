"""Edge layouts of delimited text (afmid.io.table, issue 14): rows led by a text label,
segments whose lengths differ by one row, and quoted fields as Excel, R and pandas
write them (a delimiter or doubled quotes inside the quotes).

Every layout either reads to the numbers written or is refused with a DataError
naming the file, the line and the reason.  Each runs with a block long enough for
pandas' C parser (N_FAST) and one read line by line (N_SLOW).
"""

import csv
import io

import numpy as np
import pytest

import afmid
from afmid import DataError
from afmid.io.table import parse_table
from test_io_table_cells import parse_seconds

N_FAST = 120
N_SLOW = 20


def _curve(n):
    """z (nm) and deflection (V) of a simple approach: contact past 60 % of the ramp."""
    z = np.linspace(0.0, 1000.0, n)
    return z, np.where(z > 600.0, (z - 600.0) * 1e-3, 0.0)


def _csv(rows, delimiter=",", quoting=csv.QUOTE_MINIMAL):
    """Rows written by Python's csv module, which quotes like Excel and pandas."""
    out = io.StringIO()
    csv.writer(out, delimiter=delimiter, quoting=quoting, lineterminator="\n").writerows(rows)
    return out.getvalue()


def _write(tmp_path, name, text):
    path = tmp_path / name
    path.write_text(text)
    return path


# ----------------------------------------------------------------- label-led rows
def _label_first(n, quote=""):
    z, d = _curve(n)
    rows = [f"{quote}Segment{quote},Z (nm),Deflection (V)"]
    rows += [f"{quote}approach{quote},{a:.6g},{b:.6g}" for a, b in zip(z, d)]
    rows += [f"{quote}retract{quote},{a:.6g},{b:.6g}" for a, b in zip(z[::-1], d[::-1])]
    return "\n".join(rows) + "\n"


@pytest.mark.parametrize("n", [N_FAST, N_SLOW])
@pytest.mark.parametrize("quote", ["", '"'])
def test_rows_led_by_a_label_are_data(n, quote):
    table = parse_table(_label_first(n, quote), "lab.csv")
    block, = table.blocks
    assert block.data.shape == (2 * n, 3)
    assert block.labels[0] == ["approach"] * n + ["retract"] * n
    z, d = _curve(n)
    np.testing.assert_allclose(block.data[:n, 1], z, rtol=1e-5)
    np.testing.assert_allclose(block.data[n:, 2], d[::-1], rtol=1e-5, atol=1e-12)
    assert [c.name for c in block.columns] == ["Segment", "Z", "Deflection"]


@pytest.mark.parametrize("n", [N_FAST, N_SLOW])
def test_label_led_file_reads_as_force_curve(tmp_path, n):
    curve = afmid.read_force_curve(_write(tmp_path, "lab.csv", _label_first(n, '"')))
    assert len(curve.approach) == n and len(curve.retract) == n
    np.testing.assert_allclose(curve.approach.z[-1], 1000e-9, rtol=1e-9)
    np.testing.assert_allclose(curve.retract.z[0], 1000e-9, rtol=1e-9)


def test_excel_row_names_with_a_quoted_text_first_field():
    """Excel/R: the first field a quoted row name, then the numbers."""
    rows = [["", "z_nm", "defl_V"]] + [["approach", i * 2.5, i * 0.1]
                                       for i in range(N_FAST)]
    text = _csv(rows, quoting=csv.QUOTE_NONNUMERIC)
    assert text.split("\n")[1] == '"approach",0.0,0.0'
    block, = parse_table(text, "excel.csv").blocks
    np.testing.assert_allclose(block.data[:, 1], 2.5 * np.arange(N_FAST))
    assert set(block.labels[0]) == {"approach"}


def test_key_value_lines_before_label_rows_stay_metadata():
    """'Spring constant,0.1' lines (text then a number, each key once) are metadata,
    not a block of label rows."""
    head = "Spring constant,0.1\nSensitivity,50\nPoints,40\n"
    table = parse_table(head + _label_first(N_SLOW), "kv.csv")
    block, = table.blocks
    assert block.data.shape == (2 * N_SLOW, 3)
    meta = {m.key: m.value for m in table.meta}
    assert meta.get("Spring constant") == "0.1" and meta.get("Points") == "40"


@pytest.mark.parametrize("n", [N_FAST, N_SLOW])
def test_label_led_tab_file_under_a_key_value_header(n):
    """JPK/Asylum-style 'Spring Constant<TAB>0.1' lines above tab-separated rows led by
    'Extend'/'Retract': the key lines do not decide the delimiter (their keys hold a
    space) and stay metadata."""
    z, d = _curve(n)
    rows = ["Spring Constant\t0.1", "Sensitivity\t50", "Segment\tZ (nm)\tDeflection (V)"]
    rows += [f"Extend\t{a:.6g}\t{b:.6g}" for a, b in zip(z, d)]
    rows += [f"Retract\t{a:.6g}\t{b:.6g}" for a, b in zip(z[::-1], d[::-1])]
    table = parse_table("\n".join(rows) + "\n", "jpk.txt")
    assert table.delimiter == "tab"
    block, = table.blocks
    assert block.data.shape == (2 * n, 3) and set(block.labels[0]) == {"Extend", "Retract"}
    assert {m.key: m.value for m in table.meta}.get("Spring Constant") == "0.1"


@pytest.mark.parametrize("n", [N_FAST, N_SLOW])
def test_label_led_rows_under_a_number_led_header_line(n):
    """A header line led by a number (a constant written plainly) does not decide the
    format alone: the label rows are sampled too (else '0.1 N/m' says whitespace)."""
    text = "0.1 N/m\n" + _label_first(n).replace(",", ";")
    table = parse_table(text, "dated.csv")
    assert table.delimiter == "semicolon"
    block, = table.blocks
    assert block.data.shape == (2 * n, 3)


@pytest.mark.parametrize("n", [N_FAST, N_SLOW])
def test_key_value_lines_after_label_rows_stay_metadata(n):
    rows = _label_first(n).rstrip("\n").split("\n") + ["Temperature,25,C", "Operator,me"]
    table = parse_table("\n".join(rows) + "\n", "trail.csv")
    block, = table.blocks
    assert block.data.shape == (2 * n, 3)
    meta = {m.key: m.value for m in table.meta}
    assert meta.get("Temperature") == "25" and meta.get("Operator") == "me"


@pytest.mark.parametrize("n", [N_FAST, N_SLOW])
@pytest.mark.parametrize("row", [1, 9])
def test_bad_cell_in_a_label_led_row_names_line_and_column(n, row):
    rows = _label_first(n).split("\n")
    rows[row] = "approach,oops,0.5"
    with pytest.raises(DataError) as err:
        parse_table("\n".join(rows), "bad.csv")
    assert "'oops'" in str(err.value) and err.value.line == row + 1
    assert err.value.column == "Z (nm)" and "bad.csv" in str(err.value)


@pytest.mark.parametrize("n", [N_FAST, N_SLOW])
def test_number_in_the_label_column_names_line_and_column(n):
    rows = _label_first(n).split("\n")
    rows[12] = "7," + rows[12].split(",", 1)[1]
    with pytest.raises(DataError) as err:
        parse_table("\n".join(rows), "bad.csv")
    assert "'7'" in str(err.value) and err.value.line == 13
    assert err.value.column == "Segment"


def test_label_led_rows_read_in_linear_time():
    """Label-led rows go to pandas once a row has shown the block to be such."""
    small = parse_seconds(_label_first(20_000, '"'))
    large = parse_seconds(_label_first(80_000, '"'))
    assert large < 8 * small + 0.05
    assert large < 3.0


def test_label_blocks_under_repeated_headers_read_in_linear_time():
    """Two label-led blocks, each under its header: the header line lies inside the
    run of letter-led lines that goes to pandas, and is found without re-reading the
    rest of the file for each line near it: about the time of one block of the same
    rows (re-reading costs a hundred times that)."""
    def two_blocks(n):
        body = _label_first(n)
        return body + body.split("\n", 1)[0] + "\n" + body.split("\n", 1)[1]

    table = parse_table(two_blocks(N_FAST), "two.csv")
    assert [(b.first_line, b.n_rows) for b in table.blocks] == [(2, 2 * N_FAST),
                                                                 (2 * N_FAST + 3, 2 * N_FAST)]
    assert parse_seconds(two_blocks(20_000)) < 4 * parse_seconds(_label_first(40_000)) + 0.05


# ----------------------------------------------------------------- one row apart
def _side_by_side(n, empty, sep=","):
    """Approach n rows, retract n - 1 rows, side by side; the retract's missing last
    row written as ``empty`` cells, or left off ('cut': the row ends after the approach)."""
    z, d = _curve(n)
    rows = [sep.join(["Extend Z (nm)", "Extend Deflection (V)", "Retract Z (nm)",
                      "Retract Deflection (V)"])]
    for i in range(n):
        cells = [f"{z[i]:.6g}", f"{d[i]:.6g}"]
        if i < n - 1:
            cells += [f"{z[::-1][i]:.6g}", f"{d[::-1][i]:.6g}"]
        elif empty != "cut":
            cells += [empty, empty]
        rows.append(sep.join(cells))
    return "\n".join(rows) + "\n"


@pytest.mark.parametrize("n", [N_FAST, N_SLOW])
@pytest.mark.parametrize("empty", ["", "NA", "NaN"])
def test_side_by_side_segments_one_row_apart(n, empty):
    block, = parse_table(_side_by_side(n, empty), "sbs.csv").blocks
    assert block.data.shape == (n, 4)
    assert np.isnan(block.data[-1, 2:]).all() and np.isfinite(block.data[:-1]).all()
    assert np.isfinite(block.data[:, :2]).all()


@pytest.mark.parametrize("n", [N_FAST, N_SLOW])
def test_side_by_side_one_row_apart_reads_as_force_curve(tmp_path, n):
    curve = afmid.read_force_curve(_write(tmp_path, "sbs.csv", _side_by_side(n, "")))
    assert {len(curve.approach), len(curve.retract)} == {n, n - 1}


@pytest.mark.parametrize("n", [N_FAST, N_SLOW])
def test_last_row_cut_short_is_refused_naming_line(n):
    """A last row with fewer fields may be a file cut off mid-write: refused, with the
    line, not read as a segment one row shorter."""
    with pytest.raises(DataError) as err:
        parse_table(_side_by_side(n, "cut"), "cut.csv")
    assert "ragged row" in str(err.value) and err.value.line == n + 1
    assert "cut.csv" in str(err.value)


@pytest.mark.parametrize("n", [N_FAST, N_SLOW])
@pytest.mark.parametrize("cell, message, column", [
    # the line writes its delimiter ('119,59.5,'): an empty cell of 'im', named (round 12:
    # pandas' na_rep=''); a line without it is a row cut short (the test above)
    ("", "non-numeric cell ''", "im"),
    ("NA", "missing value 'NA'", "im")])
def test_one_empty_last_cell_outside_a_segment_is_refused(tmp_path, n, cell, message,
                                                         column):
    """One column alone ending a row early is a missing value, not a segment: refused
    by the reader whose role takes the column."""
    rows = [f"{i},{0.5 * i},{0.25 * i}" for i in range(n)]
    rows[-1] = f"{n - 1},{0.5 * (n - 1)},{cell}"
    path = tmp_path / "gap.csv"
    path.write_text("f (Hz),re,im\n" + "\n".join(rows) + "\n")
    with pytest.raises(DataError) as err:
        afmid.read_frf(path)
    assert err.value.line == n + 1 and "gap.csv" in str(err.value)
    assert message in str(err.value) and err.value.column == column


@pytest.mark.parametrize("n", [N_FAST, N_SLOW])
def test_stacked_segments_one_row_apart(tmp_path, n):
    z, d = _curve(n)
    rows = ["# segment: approach", "Z (nm),Deflection (V)"]
    rows += [f"{a:.6g},{b:.6g}" for a, b in zip(z, d)]
    rows += ["# segment: retract", "Z (nm),Deflection (V)"]
    rows += [f"{a:.6g},{b:.6g}" for a, b in zip(z[::-1][:-1], d[::-1][:-1])]
    curve = afmid.read_force_curve(_write(tmp_path, "stacked.csv", "\n".join(rows) + "\n"))
    assert len(curve.approach) == n and len(curve.retract) == n - 1


# ----------------------------------------------------------------- quoted fields
@pytest.mark.parametrize("n", [N_FAST, N_SLOW])
def test_quoted_header_names_holding_the_delimiter(tmp_path, n):
    z, d = _curve(n)
    text = _csv([["Z, nm", "Deflection, V"]] + [[f"{a:.6g}", f"{b:.6g}"]
                                                  for a, b in zip(z, d)])
    assert text.startswith('"Z, nm","Deflection, V"\n')
    block, = parse_table(text, "q.csv").blocks
    assert [(c.name, c.unit) for c in block.columns] == [("Z", "nm"), ("Deflection", "V")]
    curve = afmid.read_force_curve(_write(tmp_path, "q.csv", text))
    np.testing.assert_allclose(curve.approach.z[-1], 1000e-9, rtol=1e-9)


@pytest.mark.parametrize("n", [N_FAST, N_SLOW])
def test_european_file_with_quoted_decimal_comma_cells(n):
    """';'-separated, every cell quoted ('"1,5"'), as Excel in a German locale saves
    'CSV (Trennzeichen-getrennt)' with text-formatted cells."""
    z, d = _curve(n)
    rows = [["Höhe (nm)", "Deflection, V"]]
    rows += [[f"{a:.6g}".replace(".", ","), f"{b:.6g}".replace(".", ",")]
             for a, b in zip(z, d)]
    text = _csv(rows, delimiter=";", quoting=csv.QUOTE_ALL)
    table = parse_table(text, "eu.csv")
    assert (table.delimiter, table.decimal) == ("semicolon", ",")
    block, = table.blocks
    np.testing.assert_allclose(block.data[:, 0], z, rtol=1e-5)
    np.testing.assert_allclose(block.data[:, 1], d, rtol=1e-5, atol=1e-12)
    assert block.columns[1].name == "Deflection" and block.columns[1].unit == "V"


@pytest.mark.parametrize("n", [N_FAST, N_SLOW])
def test_doubled_quotes_and_delimiters_inside_quoted_cells(n):
    """pandas' to_csv / Excel: '"Z ""piezo"" (nm)"' and a note cell '"a ""q"", b"'."""
    z, d = _curve(n)
    rows = [['Z "piezo" (nm)', "Deflection (V)", "Note"]]
    rows += [[f"{a:.6g}", f"{b:.6g}", 'a "q", b'] for a, b in zip(z, d)]
    text = _csv(rows)
    assert '"Z ""piezo"" (nm)"' in text and '"a ""q"", b"' in text
    block, = parse_table(text, "notes.csv").blocks
    assert block.data.shape == (n, 3)
    assert [(c.name, c.unit) for c in block.columns] == [('Z "piezo"', "nm"),
                                                          ("Deflection", "V"), ("Note", None)]
    assert block.labels[2] == ['a "q", b'] * n
    np.testing.assert_allclose(block.data[:, 0], z, rtol=1e-5)


@pytest.mark.parametrize("n", [N_FAST, N_SLOW])
def test_unclosed_quote_is_refused_naming_line(n):
    z, d = _curve(n)
    rows = [f"{a:.6g},{b:.6g}" for a, b in zip(z, d)]
    rows[7] = '"12,0.5'
    text = "Z (nm),Deflection (V)\n" + "\n".join(rows) + "\n"
    with pytest.raises(DataError) as err:
        parse_table(text, "open.csv")
    assert err.value.line == 9 and "open.csv" in str(err.value)


# ----------------------------------------------------------------- the run scanner
def test_run_scanner_agrees_with_the_plain_search(monkeypatch):
    """The end of a run of data lines, found by numpy over chunks (afmid.io.table's
    fast scan), is the one the plain regular-expression search finds, for lines led
    by blanks, signs, points, quotes, text or nothing, across chunk boundaries."""
    import random
    import re

    from afmid.io import fastscan as table     # the run scan lives there

    plain = re.compile(r"\n(?![ \t]*\"?[-+]?\.?\d)")
    starts = ["1", "-1", "+1", ".5", "-.5", "  3", "\t-2", '"4', '"-4', "x", "-x", "",
              " ", '"', "-", ".", "+.", " \t 7", "é1", "nan"]
    data_starts = [s for s in starts if re.match(r"[ \t]*\"?[-+]?\.?\d", s)]
    rng = random.Random(14)
    for _ in range(1500):
        n = rng.randint(1, 300)
        lines = ["1,2"] + [rng.choice(data_starts) + ",0.5" * rng.randint(0, 3)
                           + " " * rng.choice([0, 0, 70]) for _ in range(n)]
        if rng.random() < 0.7:
            lines[rng.randint(1, n)] = rng.choice(starts) + ",1"
        text = "\n".join(lines) + rng.choice(["", "\n", "\n\n", "\nabc"])
        monkeypatch.setattr(table, "_REGEX_WINDOW", rng.choice([8, 64, 16384]))
        monkeypatch.setattr(table, "_SCAN_CHUNK", rng.choice([16, 64, 1 << 20]))
        monkeypatch.setattr(table, "_LOOKAHEAD", rng.choice([0, 2, 64]))
        match = plain.search(text)
        end = len(text) if match is None else match.start() + 1
        if end == len(text):
            count = text.count("\n")
            expected = (count, end) if text.endswith("\n") else (count + 1, end + 1)
        else:
            expected = (text.count("\n", 0, end), end)
        assert table.run_extent(text, 0, table.LazyLines(text), 0) == expected, text[:200]
