"""Rounds 52-53's session echo, run titles and curve pairs, fixed by general rules tested
on layouts of their own, with the cases each must not take:

- command lines an interactive session echoed (MATLAB's diary, Octave, R, Python, a shell)
  are blanked (afmid.io.sessionecho);
- one-cell lines between a names row and its rows (LTspice's 'Step Information' run
  title) leave the names row the header (afmid.io.headers.rows_candidate), complex cells
  under them included;
- a plot's axis labels repeated per curve under a row of curve titles (Gwyddion's graph
  export) name each curve's y by its title (afmid.io.described).
"""

import numpy as np
import pytest

import afmid
from afmid import DataError
from afmid.io.sessionecho import session_prompts

from io_helpers import curve_arrays, warnings_text, write_file


def _step_rows(sep="\t", n=60):
    t = np.linspace(0, 2, n)
    u = np.where(t >= 0.2, 5.0, 0.0)
    y = u * 1.9 * (1 - 0.1 * np.exp(-(t - 0.2).clip(0) / 0.3))
    return t, u, y, "\n".join(f"{a:.6g}{sep}{b:g}{sep}{c * 1e3:.6g}" for a, b, c in zip(t, u, y))


# -------------------------------------------------------------- session echo
@pytest.mark.parametrize("prompt, last", [
    (">> ", ">> diary off"),                       # MATLAB diary
    ("octave:3> ", "octave:4> diary off"),          # Octave
    ("> ", "> sink()"),                             # R console save
    (">>> ", ">>> f.close()"),                      # a Python session copied out
    ("user@lab:~/data$ ", "user@lab:~/data$ exit"),  # a shell's 'script' log
])
def test_echoed_command_lines_are_left_out(tmp_path, prompt, last):
    """Prompted lines around the printed names and rows are commands: the names row the
    commands printed names the rows, and a warning says which lines were left out."""
    t, u, y, rows = _step_rows()
    text = (f"{prompt}load('step.mat')\nt_s\tu_V\ty_um\n{prompt}print(rows)\n{rows}\n"
            f"{last}\n")
    creep = afmid.read_creep(write_file(tmp_path, "c.txt", text))
    assert creep.t.size == 60
    assert np.allclose(creep.y, y * 1e-3, rtol=1e-5)      # written in um x 1e3
    assert creep.meta["header"] == {}           # no command became a header item
    assert "command lines echoed by a session" in warnings_text(creep)


def test_quoted_mail_lines_and_one_dollar_line_are_no_session():
    """A mail quote ('> see below') is no R call, and one '$ ...' line is no session."""
    mail = "> see the sweep below\n> thanks\nz,d\n1,2\n"
    assert session_prompts(mail, mail.split("\n")) is None
    one = "$ 5 per sample\nz,d\n1,2\n"
    assert session_prompts(one, one.split("\n")) is None


# ------------------------------------------------------------- run titles
def test_a_run_title_under_the_names_row_of_each_run(tmp_path):
    """A sweep tool's 'Run n' line above each run's rows: the names row above the first
    names every run, the first run is read and the others are named."""
    f = np.geomspace(100, 1e5, 40)
    h = 1 / (1 + 1j * f / 2e4)
    run = "\n".join(f"{a:.6e},{b.real:.6e},{b.imag:.6e}" for a, b in zip(f, h))
    text = "freq_Hz,re,im\nRun 1 of 2 (gain=1)\n" + run + "\nRun 2 of 2 (gain=2)\n" + run + "\n"
    frf = afmid.read_frf(write_file(tmp_path, "r.csv", text))
    assert frf.freq.size == 40
    assert np.allclose(frf.response, h, rtol=1e-5)
    assert "repeated records" in warnings_text(frf)


def test_complex_cells_under_a_run_title(tmp_path):
    """LTspice's Cartesian cells 're,im' below a 'Step Information' title: split into the
    real and imaginary parts of the names row's column."""
    f = np.geomspace(100, 1e5, 30)
    h = 2.5 / (1 + 1j * f / 3e4)
    rows = "\n".join(f"{a:.14e}\t{b.real:.14e},{b.imag:.14e}" for a, b in zip(f, h))
    text = "Freq.\tV(out)\nStep Information: R=1k  (Run: 1/1)\n" + rows + "\n"
    frf = afmid.read_frf(write_file(tmp_path, "s.txt", text))
    assert np.allclose(frf.response, h, rtol=1e-9)


def test_a_title_under_a_row_that_names_nothing_is_no_header(tmp_path):
    """The rule takes a names row that names quantities only: 'a,b' over a title line is
    still no header, and the refusal says so."""
    text = "a,b\nRun 1\n" + "\n".join(f"{i},{i * 2}" for i in range(20)) + "\n"
    with pytest.raises(DataError, match=r"#0 \(unnamed\), #1 \(unnamed\)"):
        afmid.read_force_curve(write_file(tmp_path, "n.csv", text))


# ------------------------------------------------------------- curve pairs
def test_blank_aligned_curve_titles_over_repeated_axis_labels(tmp_path):
    """Gwyddion's graph text export: titles over each curve's pair, the graph's axis
    labels and bracketed units repeated per curve; each y is named by its title."""
    t, u, y, _ = _step_rows()
    head = ["Piezo drive            Capacitive sensor    ",
            "Time       Z           Time       Z           ",
            "[s]     [nm]         [s]     [nm]         "]
    rows = [f"{a:g}  {b * 100:g}            {a:g}  {c * 1e3:g}            "
            for a, b, c in zip(t, u, y)]
    creep = afmid.read_creep(write_file(tmp_path, "g.txt", "\n".join(head + rows) + "\n"))
    assert creep.meta["columns"]["u"]["column"].startswith("Piezo drive")
    assert np.allclose(creep.u, u * 100e-9)
    assert np.allclose(creep.y, y * 1e-6, rtol=1e-5)


def test_delimited_curve_titles_over_repeated_names(tmp_path):
    """The same structure in a CSV: merged title cells 'Drive,,Sensor,' over
    'Time,Z,Time,Z' and a units row."""
    t, u, y, _ = _step_rows()
    head = "Drive command,,Sensor,\nTime,Z,Time,Z\ns,V,s,um\n"
    rows = "\n".join(f"{a:g},{b:g},{a:g},{c * 1e3:g}" for a, b, c in zip(t, u, y))
    creep = afmid.read_creep(write_file(tmp_path, "d.csv", head + rows + "\n"))
    assert creep.meta["columns"]["u"]["column"] == "Drive command (V)"
    assert np.allclose(creep.y, y * 1e-3, rtol=1e-5)


def test_segment_titles_over_repeated_names_stay_segments(tmp_path):
    """'Approach,,Retract,' over 'Z (nm),Deflection (nm),...' are segments, not curves."""
    z, d = curve_arrays(40)
    rows = "\n".join(f"{a:.4f},{b:.5f},{a:.4f},{b:.5f}" for a, b in zip(z, d))
    head = "# k = 0.1 N/m\nApproach,,Retract,\nZ (nm),Deflection (nm),Z (nm),Deflection (nm)\n"
    curve = afmid.read_force_curve(write_file(tmp_path, "f.csv", head + rows + "\n"))
    assert curve.approach.z.size == 40 and curve.retract.z.size == 40
