"""Round 59's records appended under one names row: a block whose axis (a frequency, a
time, a z ramp) starts again is one record per run, the first read and the others named
(force curves each a curve, `afmid.io.axisrestart`); a later record's key that differs
only in its number is that record's own ('tune 2: k'); and R's write.csv row names under
an empty name are the row index, so its blocks per record are repeated records."""

import numpy as np
import pytest

import afmid
from afmid.errors import DataError
from afmid.io.kind_base import column_labels
from afmid.io.table import parse_table
from afmid.io.tablemodel import Block, Column

from io_helpers import curve_arrays, warnings_text, write_file


def _sweep(n, lo, hi, gain):
    f = np.geomspace(lo, hi, n)
    h = gain / (1 - (f / (0.5 * hi)) ** 2 + 0.02j * f / (0.5 * hi))
    return f, h


# ------------------------------------------------------- axis starting again, FRF


def test_julia_csv_append_frf_records_first_read(tmp_path):
    """Julia's CSV.write(f, df; append = true) per set-point after one header write:
    three sweeps under one names row, each from 100 Hz again."""
    lines = ["freq_Hz,real,imag"]
    for gain in (1.0, 2.0, 3.0):
        f, h = _sweep(30, 100.0, 1e4, gain)
        lines += [f"{a:.6g},{b.real:.6g},{b.imag:.6g}" for a, b in zip(f, h)]
    path = write_file(tmp_path, "sweeps.csv", "\n".join(lines) + "\n")
    frf = afmid.read_frf(path)
    assert len(frf.freq) == 30 and frf.freq[0] == pytest.approx(100.0)
    assert frf.response[0].real == pytest.approx(1.0, rel=1e-3)
    said = warnings_text(frf)
    assert "starts again at its first value: 3 records" in said
    assert "repeated records" in said


def test_octave_fprintf_append_mag_phase_tab_records(tmp_path):
    """Octave's fprintf(fid, ...) in a loop opened with 'a', the names printed once, tab
    separated magnitude (dB) and phase (deg): the first of two sweeps read."""
    lines = ["Frequency (Hz)\tMagnitude (dB)\tPhase (deg)"]
    for gain in (1.0, 10.0):
        f, h = _sweep(25, 50.0, 5e3, gain)
        lines += [f"{a:.6f}\t{20 * np.log10(abs(b)):.6f}\t{np.degrees(np.angle(b)):.6f}"
                  for a, b in zip(f, h)]
    frf = afmid.read_frf(write_file(tmp_path, "bode.txt", "\n".join(lines) + "\n"))
    assert len(frf.freq) == 25
    assert abs(frf.response[0]) == pytest.approx(1.0, rel=1e-3)


# ------------------------------------------------- thermal, each record's constants


def test_thermal_appended_records_keep_the_first_records_numbered_constants(tmp_path):
    """A lab script's '# run i: k = ... N/m' comment above each run's rows, the names
    once: the first run's k, not a conflict with the later runs' 'run 2: k'."""
    lines = ["# run 1: k = 0.12 N/m", "f (Hz) PSD (m^2/Hz)"]
    for k, run in ((0.12, 1), (0.30, 2), (0.45, 3)):
        if run > 1:
            lines.append(f"# run {run}: k = {k} N/m")
        f = np.linspace(1e4 * run, 6e4 * run, 40)
        lines += [f"{a:.6e} {1e-26 * (1 + 1 / (1 + ((a - 3e4 * run) / 2e3) ** 2)):.6e}"
                  for a in f]
    tune = afmid.read_thermal(write_file(tmp_path, "tunes.txt", "\n".join(lines) + "\n"))
    assert len(tune.freq) == 40
    assert tune.meta["spring_constant"] == pytest.approx(0.12)


# ------------------------------------------------------------- force, every curve


def test_force_curves_appended_without_separator_each_a_curve(tmp_path):
    """A VI appending each curve's four columns (z and deflection out and back) under
    the names written once, comma separated: two curves, z from 0 again."""
    lines = ["Z ext (nm),Defl ext (nm),Z ret (nm),Defl ret (nm)"]
    for shift in (0.0, 3.0):
        z, d = curve_arrays(30)
        lines += [f"{a:.3f},{b + shift:.3f},{c:.3f},{e + shift:.3f}"
                  for a, b, c, e in zip(z, d, z[::-1], d[::-1])]
    path = write_file(tmp_path, "curves.csv", "\n".join(lines) + "\n")
    curves = afmid.read_force_curves(path)
    assert len(curves) == 2
    assert [len(c.approach.z) for c in curves] == [30, 30]
    assert curves[1].approach.deflection[0] == pytest.approx(3e-9)
    assert len(afmid.read_force_curve(path).approach.z) == 30


# ------------------------------------------------------------ what it must not take


def test_a_record_time_beside_a_segment_time_is_no_restart():
    """A creep record's running time beside a step time that starts at each step: one
    block, the running time runs one way through it."""
    rows = [f"{0.1 * i:.2f},{0.1 * (i % 20):.2f},{np.tanh(0.1 * (i % 20)):.4f}"
            for i in range(60)]
    table = parse_table("t (s),t_step (s),z (nm)\n" + "\n".join(rows) + "\n", "c.csv")
    assert len(table.blocks) == 1


def test_a_sweep_going_on_after_an_overlap_is_no_restart(tmp_path):
    """A second run starting near where the first ended (an overlap, not the start
    again) is no record boundary: still refused as not increasing."""
    f = np.r_[np.linspace(100, 1000, 20), np.linspace(950, 2000, 20)]
    text = "freq (Hz),real,imag\n" + "".join(f"{a:.3f},1,{-1e-4 * a:.6f}\n" for a in f)
    assert len(parse_table(text, "f.csv").blocks) == 1
    with pytest.raises(DataError, match="strictly increasing"):
        afmid.read_frf(write_file(tmp_path, "f.csv", text))


def test_a_short_run_is_no_record():
    """One stray row stepping back is no record of its own."""
    f = np.r_[np.linspace(100, 1000, 20), [100.0], np.linspace(1100, 2000, 3)]
    text = "freq (Hz),psd (V^2/Hz)\n" + "".join(f"{a:.3f},1e-9\n" for a in f)
    assert len(parse_table(text, "f.csv").blocks) == 1


# --------------------------------------------------- R write.csv row names, no name


def test_r_write_csv_per_record_titled_blocks_are_repeats(tmp_path):
    """R's sink() + cat(title) + write.csv(df) per record: each block under its title
    and '"","f_Hz","psd_V2Hz"' with row names "1", "2", ...: repeated records, the first
    read (not titled trace blocks whose value column is the row names)."""
    parts = []
    for run, T in ((1, 295.0), (2, 300.0)):
        f = np.linspace(1e4, 5e4, 30)
        parts.append(f"# tune {run} temperature {T} K\n" + '"","f (Hz)","PSD (V^2/Hz)"\n'
                     + "".join(f'"{i + 1}",{a:.3f},{run * 1e-12:.3e}\n'
                               for i, a in enumerate(f)))
    tune = afmid.read_thermal(write_file(tmp_path, "sink.txt", "".join(parts)))
    assert len(tune.freq) == 30 and tune.psd[0] == pytest.approx(1e-12)
    assert "repeated records" in warnings_text(tune)


def test_an_unnamed_first_column_of_other_numbers_keeps_its_label():
    """An empty-named first column that does not count the rows by one is no index."""
    data = np.column_stack([np.arange(1.0, 11.0, 2.0), np.ones(5)])
    block = Block([Column(0, ""), Column(1, "psd", "m^2/Hz")], data, 1, 5)
    assert column_labels(block)[0] == ""
    counted = Block(block.columns, np.column_stack([np.arange(1.0, 6.0), np.ones(5)]), 1, 5)
    assert column_labels(counted)[0] == "index"
