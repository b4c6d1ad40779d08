"""Rounds 54-55's records and units, fixed by general rules tested on layouts of their
own, with the cases each must not take:

- a first column that counts the rows, named 'row' by the head's rewrite of R's row
  names and 'index' under a later names row one cell short, is one row index: blocks
  otherwise alike have the same columns (afmid.io.kind_base.column_labels);
- a names row repeated without units over later blocks (a console program's pages)
  keeps the units the block above stated (afmid.io.table);
- a '[units]' section, before or after the data, gives the columns it names their
  units (afmid.io.unitsection).
"""

import numpy as np
import pytest

import afmid
from afmid import DataError
from afmid.io.kind_base import column_labels
from afmid.io.table import Block, Column, parse_table

from io_helpers import warnings_text, write_file


def _tune(n=60, lo=20e3, hi=80e3, f0=50e3):
    f = np.linspace(lo, hi, n)
    psd = 1e-27 * (1 + 30 / (1 + ((f - f0) / 2e3) ** 2))
    return f, psd


def _frf(n=120, lo=100.0, hi=5e4):
    f = np.geomspace(lo, hi, n)
    h = 1.5e-6 / (1 - (f / 2e4) ** 2 + 0.05j * f / 2e4)
    return f, h


def _step(n=120):
    t = np.linspace(0, 2, n)
    u = np.where(t >= 0.2, 5.0, 0.0)
    y = u * 1.9 * (1 - 0.1 * np.exp(-(t - 0.2).clip(0) / 0.3))
    return t, u, y


# ------------------------------------------------- a row index under either name
def _r_print(f, psd, names="freq_Hz psd_m2_per_Hz"):
    """R's print.data.frame: right-aligned names one cell short, row numbers from 1."""
    rows = [f"{j + 1:<3} {a:>9.2f} {b:>13.6e}" for j, (a, b) in enumerate(zip(f, psd))]
    return [f"    {names}"] + rows


@pytest.mark.parametrize("title", ["Tune {i} ", "[1] \"run {i}\"", "## record {i}"])
def test_r_prints_of_one_frame_per_record_read_the_first(tmp_path, title):
    """R's sink() of a title line and print(df) per record (cat's title, print's '[1]'
    of a string, a '##' knitr comment): every print's row numbers are the row index,
    whether the head's rewrite or the block's own names row named it, so the blocks are
    the same columns, and the frequency starting again makes them repeated records."""
    f, psd = _tune()
    lines = []
    for i in (1, 2, 3):
        lines += [title.format(i=i)] + _r_print(f + 10 * i * (i > 1), psd * i)
    spec = afmid.read_thermal(write_file(tmp_path, "t.txt", "\n".join(lines) + "\n"))
    assert spec.freq.size == 60
    assert np.allclose(spec.freq, np.round(f, 2), rtol=1e-9)
    assert np.allclose(spec.psd, psd, rtol=1e-6)
    assert "repeated records" in warnings_text(spec)


def test_pandas_prints_per_record_read_the_first(tmp_path):
    """pandas' print(df) per record ('Run i' above each to_string, the index from 0):
    the same rule for the index named under each names row."""
    f, h = _frf(60)
    lines = []
    for i in (1, 2):
        lines += [f"Run {i}", "      freq_Hz        re_m_per_V        im_m_per_V"]
        lines += [f"{j:<4} {a:12.6f} {b.real * i:17.9e} {b.imag * i:17.9e}"
                  for j, (a, b) in enumerate(zip(f, h))]
    frf = afmid.read_frf(write_file(tmp_path, "p.txt", "\n".join(lines) + "\n"))
    assert frf.freq.size == 60
    assert np.allclose(frf.response, h, rtol=1e-6)


def test_prints_of_frames_of_other_columns_stay_refused(tmp_path):
    """Two prints of other columns (a PSD, then an amplitude) are no repeats: refused."""
    f, psd = _tune()
    lines = ["Tune 1"] + _r_print(f, psd) + ["Tune 2"] + _r_print(f, psd, "freq_Hz asd_m_per_rtHz")
    with pytest.raises(DataError, match="different columns"):
        afmid.read_thermal(write_file(tmp_path, "t.txt", "\n".join(lines) + "\n"))


def test_a_row_column_that_does_not_count_is_no_index():
    """'row' over numbers that do not step by one (a z axis) keeps its label."""
    data = np.column_stack([np.arange(0.0, 20.0, 2.0), np.ones(10)])
    counted = np.column_stack([np.arange(1.0, 11.0), np.ones(10)])
    columns = [Column(0, "row"), Column(1, "psd", "m^2/Hz")]
    assert column_labels(Block(columns, data, 1, 10))[0] == "row"
    assert column_labels(Block(columns, counted, 1, 10))[0] == "index"
    assert column_labels(Block([Column(0, "row", "nm"), columns[1]], counted, 1, 10))[0] \
        == "row (nm)"


# ----------------------------------------------- names repeated, units once
def _paged(names, units, rows, every, sep):
    lines = [names, units]
    for k, row in enumerate(rows):
        if k and k % every == 0:
            lines.append(names)
        lines.append(row)
    return "\n".join(lines) + "\n"


def test_a_sweepers_pages_of_tab_rows_are_one_record(tmp_path):
    """A console sweeper's names every 40 rows over tab rows in kHz: the units line under
    the first names gives every page its units; the pages go on: one sweep."""
    f, h = _frf(120)
    rows = [f"{a / 1e3:.9e}\t{b.real * 1e9:.9e}\t{b.imag * 1e9:.9e}" for a, b in zip(f, h)]
    text = _paged("f\tre\tim", "kHz\tnm/V\tnm/V", rows, 40, "\t")
    frf = afmid.read_frf(write_file(tmp_path, "s.txt", text))
    assert frf.freq.size == 120
    assert np.allclose(frf.freq, f, rtol=1e-8)
    assert np.allclose(frf.response, h, rtol=1e-8)
    assert "repeated without units" in warnings_text(frf)


def test_a_loggers_pages_of_a_step_are_one_trace(tmp_path):
    """A data logger's 'Time Drive Sensor' repeated every 50 rows with 's V um' once."""
    t, u, y = _step(150)
    rows = [f"{a:.6f}  {b:.4f}  {c:.6f}" for a, b, c in zip(t, u, y)]
    text = _paged("Time  Drive  Sensor", "s  V  um", rows, 50, "  ")
    creep = afmid.read_creep(write_file(tmp_path, "c.txt", text))
    assert creep.t.size == 150
    assert np.allclose(creep.y, y * 1e-6, rtol=1e-6)


def test_a_tunes_pages_that_start_again_are_records(tmp_path):
    """Names repeated over a frequency that starts again: repeated records, the first
    read in the units the first page stated."""
    f, psd = _tune()
    rows = [f"{a:.3f},{b:.6e}" for a, b in zip(f, psd)] * 2
    text = _paged("f,psd", "Hz,m^2/Hz", rows, 60, ",")
    spec = afmid.read_thermal(write_file(tmp_path, "t.csv", text))
    assert spec.freq.size == 60
    assert np.allclose(spec.psd, psd, rtol=1e-6)


def test_names_repeated_with_other_units_are_another_table(tmp_path):
    """A names row repeated with units of its own (kHz after Hz) is not the page of one
    table: the blocks are not joined, and the file is refused as before."""
    f, h = _frf(80)
    page = lambda fs, scale: [f"{a / scale:.9e}\t{b.real:.9e}\t{b.imag:.9e}"
                              for a, b in zip(fs, h)]
    text = "\n".join(["f\tre\tim", "Hz\tm/V\tm/V"] + page(f[:40], 1) + ["f\tre\tim",
                     "kHz\tm/V\tm/V"] + page(f[40:], 1e3)) + "\n"
    with pytest.raises(DataError, match="different columns"):
        afmid.read_frf(write_file(tmp_path, "s.txt", text))


def test_other_names_take_no_units_from_the_block_above():
    """A names row of other names under a block with units keeps its columns unitless."""
    rows = "".join(f"{i}\t{2 * i}\n" for i in range(8))
    text = "t\ty\ns\tum\n" + rows + "\nx\tq\n" + rows
    table = parse_table(text, "two.txt")
    assert [c.unit for c in table.blocks[1].columns] == [None, None]


# --------------------------------------------------------------- units section
def test_a_units_section_after_the_data(tmp_path):
    """A '[units]' section under the rows (a C program's fprintf): 'name = unit' items give
    the named columns their units, each with a warning."""
    t, u, y = _step()
    rows = "\n".join(f"{a:.6e} {b:.6e} {c:.6e}" for a, b, c in zip(t, u, y))
    text = f"t u y\n{rows}\n\n[units]\nt = s\nu = V\ny = um\n"
    creep = afmid.read_creep(write_file(tmp_path, "c.txt", text))
    assert np.allclose(creep.y, y * 1e-6, rtol=1e-6)
    assert "unit um from the units section" in warnings_text(creep)


def test_a_units_section_above_a_data_section(tmp_path):
    """An INI-like file ('[Units]' with 'freq: kHz', then '[Data]'): the same rule."""
    f, h = _frf(60)
    rows = "\n".join(f"{a / 1e3:.9e}\t{b.real:.9e}\t{b.imag:.9e}" for a, b in zip(f, h))
    text = f"[Units]\nfreq: kHz\nre: m/V\nim: m/V\n[Data]\nfreq\tre\tim\n{rows}\n"
    frf = afmid.read_frf(write_file(tmp_path, "f.ini", text))
    assert np.allclose(frf.freq, f, rtol=1e-8)
    assert np.allclose(frf.response, h, rtol=1e-8)


def test_a_column_units_section_of_a_tune(tmp_path):
    """'[Column Units]' after a tune's rows, the PSD's unit in it."""
    f, psd = _tune()
    rows = "\n".join(f"{a:.3f},{b:.6e}" for a, b in zip(f, psd))
    text = f"frequency,psd\n{rows}\n[Column Units]\nfrequency = Hz\npsd = m^2/Hz\n"
    spec = afmid.read_thermal(write_file(tmp_path, "t.csv", text))
    assert spec.unit == "m^2/Hz"
    assert np.allclose(spec.psd, psd, rtol=1e-6)


@pytest.mark.parametrize("tail", [
    "[settings]\nt = s\nu = V\ny = um\n",        # another section: no units
    "[units]\na = s\nb = V\nc = um\n",           # a units section naming no column
    "[units]\nt = fast\nu = high\ny = wide\n",   # values that are no units
])
def test_items_that_are_no_units_of_these_columns_give_none(tmp_path, tail):
    """Items under another title, naming no column, or naming no unit: still no unit."""
    t, u, y = _step()
    rows = "\n".join(f"{a:.6e} {b:.6e} {c:.6e}" for a, b, c in zip(t, u, y))
    with pytest.raises(DataError, match="no unit"):
        afmid.read_creep(write_file(tmp_path, "c.txt", f"t u y\n{rows}\n\n{tail}"))


def test_a_column_keeps_its_own_unit_over_the_section():
    """A column that states its unit keeps it; a section stating another is a warning."""
    rows = "".join(f"{i}\t{2 * i}\n" for i in range(8))
    table = parse_table("t (ms)\ty\n" + rows + "[units]\nt = s\ny = um\n", "c.txt")
    assert [c.unit for c in table.blocks[0].columns] == ["ms", "um"]
    assert any("states s, the column ms: kept ms" in w for w in table.warnings)


def _bode_rows(f, h):
    return [f"{a:.9e}, {20 * np.log10(abs(b)):.9e}, {np.degrees(np.angle(b)):.9e}"
            for a, b in zip(f, h)]


def test_a_numbered_channels_settings_line_names_no_columns(tmp_path):
    """An analyser's '% Channel 1, 1 MOhm, DC coupling, 10 Vpp range' comment above its
    '%' names line: the settings of channel 1, not the columns' names, so the names line
    names them; exports joined by cat are repeated records, the first read."""
    f, h = _frf(80, 1e3, 2e5)
    head = ["% Frequency Response Analyzer", "% Channel 1, 1 MOhm, DC coupling, 10 Vpp range",
            "% Frequency (Hz), Channel 1 Magnitude (dB), Channel 1 Phase (deg)"]
    lines = head + _bode_rows(f, h) + head + _bode_rows(f, 2 * h)
    frf = afmid.read_frf(write_file(tmp_path, "fra.csv", "\n".join(lines) + "\n"))
    assert frf.freq.size == 80
    assert np.allclose(frf.response, h, rtol=1e-6)


def test_numbered_channel_settings_rows_above_a_names_row(tmp_path):
    """A DAQ logger's 'Channel 1,ai0,...' / 'Channel 2,ai1,...' rows, as wide as the data
    plus a key: the settings of each channel; the names row under them names the columns."""
    t, u, y = _step()
    rows = "\n".join(f"{a:.6f},{b:.4f},{c:.6f}" for a, b, c in zip(t, u, y))
    text = ("Channel 1,ai0,10 V range,RSE\nChannel 2,ai1,1 V range,RSE\n"
            f"Time (s),Drive (V),Sensor (um)\n{rows}\n")
    creep = afmid.read_creep(write_file(tmp_path, "rec.csv", text))
    assert np.allclose(creep.y, y * 1e-6, rtol=1e-6)


def test_an_unnumbered_channel_key_row_still_names_the_columns(tmp_path):
    """'Channel,Time,Drive,Sensor' (no number): the key row of every column's names,
    as before; 'Unit,s,V,um' gives their units."""
    t, u, y = _step()
    rows = "\n".join(f"{a:.6f},{b:.4f},{c:.6f}" for a, b, c in zip(t, u, y))
    text = f"Channel,Time,Drive,Sensor\nUnit,s,V,um\n{rows}\n"
    creep = afmid.read_creep(write_file(tmp_path, "rec.csv", text))
    assert np.allclose(creep.y, y * 1e-6, rtol=1e-6)
