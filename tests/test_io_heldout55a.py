"""The table rules added after held-out round 55 (issue 14), each on layouts other than
the held-out file it was made for: rows framed by '|' without rule lines (astropy's
``fixed_width``, Emacs org without hlines, tabulate's ``jira``); a title row spanning a
bordered table (go-pretty's ``SetTitle``, cli-table3's one-cell colSpan row); a stack of
'|'-framed header lines (names, types, units, nulls) over rows aligned by blanks (IPAC
tables as IRSA's services and hand-written Fortran write them); and fixed-width columns
described by a 'Bytes Format Units Label' block (the AAS Machine-Readable Table
template, a CDS description with E formats).  Each also has a case it must not take."""

import numpy as np

import afmid
from afmid.io.barstack import bar_stack
from afmid.io.boxtables import box_table
from afmid.io.bytecolumns import byte_columns
from afmid.io.rewrite import head_lines

from io_helpers import warnings_text, write_file

Z = np.linspace(0.0, 900.0, 20)
D = np.where(Z > 500.0, (Z - 500.0) * 0.04, 0.0)
FREQ = np.geomspace(100.0, 1e5, 25)
H = 0.9 / (1 - (FREQ / 2e4) ** 2 + 1j * FREQ / 2e4 / 20)
T = np.linspace(0.0, 2.0, 21)
U = np.where(T > 0.2, 10.0, 0.0)
Y_UM = np.where(T > 0.2, 15.0 - 0.5 * np.exp(-(T - 0.2) / 0.3), 0.02)


def _framed(cells, width=12):
    return "|" + "|".join(f"{c:>{width}}" for c in cells) + "|"


def _check_force(path, atol=1e-15):
    curve = afmid.read_force_curve(path)
    seg = curve.approach
    np.testing.assert_allclose(seg.z, Z * 1e-9, rtol=1e-9, atol=atol)
    np.testing.assert_allclose(seg.deflection, D * 1e-9, rtol=1e-9, atol=atol)
    return curve


def _check_frf(path):
    frf = afmid.read_frf(path)
    np.testing.assert_allclose(frf.freq, FREQ, rtol=1e-9)
    np.testing.assert_allclose(frf.response, H, rtol=1e-9)
    return frf


def _check_creep(path):
    trace = afmid.read_creep(path)
    np.testing.assert_allclose(trace.t, T, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(trace.y, Y_UM * 1e-6, rtol=1e-9, atol=1e-15)
    return trace


# ------------------------------------------------- '|'-framed rows without rule lines
def test_fixed_width_names_only_force(tmp_path):
    """astropy's ascii.fixed_width default (one names row, one space of padding)."""
    lines = [_framed(["z (nm)", "deflection (nm)"], 16)]
    lines += [_framed([f"{z!r}", f"{d!r}"], 16) for z, d in zip(Z.tolist(), D.tolist())]
    curve = _check_force(write_file(tmp_path, "fw.txt", "\n".join(lines) + "\n"))
    assert "without rule lines" in warnings_text(curve)


def test_org_table_without_hline_frf(tmp_path):
    """An Emacs org table typed without its hline: names row, then rows."""
    lines = ["| freq (Hz) | real | imag |"]
    lines += [f"| {f!r} | {h.real!r} | {h.imag!r} |" for f, h in zip(FREQ.tolist(), H.tolist())]
    _check_frf(write_file(tmp_path, "org.txt", "\n".join(lines) + "\n"))


def test_org_table_under_a_dashes_line(tmp_path):
    """A dashes line above (a title underlined) is no rule of the table: the framed rows
    without rules are still found."""
    lines = ["Sweep 4", "-------", "", "| freq (Hz) | real | imag |"]
    lines += [f"| {f!r} | {h.real!r} | {h.imag!r} |" for f, h in zip(FREQ.tolist(), H.tolist())]
    _check_frf(write_file(tmp_path, "org2.txt", "\n".join(lines) + "\n"))


def test_jira_markup_double_bar_names_creep(tmp_path):
    """tabulate's 'jira' format: '||' between the names, '|' between the cells."""
    lines = ["|| time (s) || command (V) || displacement (um) ||"]
    lines += [f"| {t!r} | {u!r} | {y!r} |" for t, u, y in zip(T.tolist(), U.tolist(),
                                                             Y_UM.tolist())]
    _check_creep(write_file(tmp_path, "jira.txt", "\n".join(lines) + "\n"))


def test_framed_settings_rows_are_no_table():
    """Must not take: '|'-framed settings rows with no row of numbers over a CSV."""
    text = ("| spring constant | 0.1 N/m |\n| tip | 10 nm |\n| mode | contact |\n"
            "z (nm),deflection (nm)\n0,0\n1,0\n")
    assert box_table(text, head_lines(text)) is None


# ------------------------------------------------ a title row spanning a bordered table
def _ruled(widths):
    return "+" + "+".join("-" * w for w in widths) + "+"


def test_go_pretty_title_row_force(tmp_path):
    """go-pretty's SetTitle: the title left-aligned in one cell under the top rule."""
    widths = [14, 19]
    lines = [_ruled([sum(widths) + 1]), "| " + "Force curve 3".ljust(sum(widths) - 1) + " |",
             _ruled(widths), "|" + " Z (nm)".ljust(14) + "|" + " Deflection (nm)".ljust(19)
             + "|", _ruled(widths)]
    lines += [f"|{z:>13.4f} |{d:>18.6f} |" for z, d in zip(Z, D)]
    lines.append(_ruled(widths))
    curve = _check_force(write_file(tmp_path, "gopretty.txt", "\n".join(lines) + "\n"),
                         atol=1e-13)
    assert "'Force curve 3'" in warnings_text(curve)


def test_cli_table3_colspan_title_drawn_frf(tmp_path):
    """cli-table3 (Node.js): a one-cell colSpan title row in a box-drawn table."""
    w = 24
    top = "\u250c" + "\u2500" * (3 * w + 2) + "\u2510"
    under = "\u251c" + "\u252c".join(["\u2500" * w] * 3) + "\u2524"
    names = "\u2502" + "\u2502".join(f" {n:<{w - 1}}" for n in
                                     ("Frequency (Hz)", "Re", "Im")) + "\u2502"
    rows = ["\u2502" + "\u2502".join(f" {v!r:<{w - 1}}" for v in (f, h.real, h.imag))
            + "\u2502" for f, h in zip(FREQ.tolist(), H.tolist())]
    bottom = "\u2514" + "\u2534".join(["\u2500" * w] * 3) + "\u2518"
    lines = [top, "\u2502 " + "Lever 2 response".ljust(3 * w + 1) + "\u2502", under,
             names, under.replace("\u252c", "\u253c")] + rows + [bottom]
    frf = _check_frf(write_file(tmp_path, "cli.txt", "\n".join(lines) + "\n"))
    assert "'Lever 2 response'" in warnings_text(frf)


def test_one_cell_number_row_is_no_title():
    """Must not take: a one-cell row over the box holding a number (a value, maybe a
    count) is left as it is, not dropped as a title."""
    text = ("+-----------+\n| 42 |\n+-----+-----+\n| z_nm | d_nm |\n+-----+-----+\n"
            "| 1.5 | 0.5 |\n| 2.5 | 0.7 |\n+-----+-----+\n")
    done = box_table(text, head_lines(text))
    assert done.text.splitlines()[1] == "| 42 |"
    assert done.text.splitlines()[3] == "z_nm\td_nm"
    assert not any("title" in w for w in done.warnings)


# ------------------------------------ '|' header stacks over rows aligned by blanks
def test_irsa_ipac_abbreviated_types_units_nulls_frf(tmp_path):
    """IRSA's IPAC output: '\\fixlen = T', a '\\ ' comment, types 'd', units and nulls."""
    lines = ["\\fixlen = T", "\\ written by a frequency sweep", "\\RowsRetrieved = 25",
             "|            freq|            Re|            Im|",
             "|               d|             d|             d|",
             "|              Hz|             V|             V|",
             "|            null|          null|          null|"]
    lines += [f" {f:16.6f} {h.real:14.10f} {h.imag:14.10f} "
              for f, h in zip(FREQ, H)]
    frf = afmid.read_frf(write_file(tmp_path, "irsa.tbl", "\n".join(lines) + "\n"))
    np.testing.assert_allclose(frf.freq, FREQ, atol=1e-6)
    np.testing.assert_allclose(frf.response, H, atol=1e-10)
    assert "element types dropped" in warnings_text(frf)


def test_fortran_names_units_stack_creep(tmp_path):
    """A Fortran program's '|' names and units lines (no types) over its rows."""
    lines = ["| time     | command  | displacement |", "| s        | V        | um           |"]
    lines += [f"  {t:8.4f}   {u:8.3f}   {y:12.6f}" for t, u, y in zip(T, U, Y_UM)]
    trace = afmid.read_creep(write_file(tmp_path, "f90.txt", "\n".join(lines) + "\n"))
    np.testing.assert_allclose(trace.t, T, atol=1e-4)
    np.testing.assert_allclose(trace.y, Y_UM * 1e-6, atol=1e-12)


def test_stack_null_cell_left_empty():
    """A cell equal to the nulls line's value is left empty, the columns cut at the bars."""
    text = ("|   z|   d|\n|   r|   r|\n|  nm|  nm|\n|null|   -|\n"
            "  1.0  2.0\n null  3.0\n  2.0    -\n")
    rows = bar_stack(text, head_lines(text)).text.splitlines()
    assert rows[:4] == ["z\td", "", "nm\tnm", ""]
    assert rows[5:7] == ["\t3.0", "2.0\t"]


def test_console_box_and_framed_prose_are_no_stack():
    """Must not take: a box whose rows have '|' of their own; a framed line over prose."""
    box = "| z | d |\n| 1 | 2 |\n| 3 | 4 |\n"
    assert bar_stack(box, head_lines(box)) is None
    prose = "| see | below |\nThe run was aborted.\nNo data were saved.\n"
    assert bar_stack(prose, head_lines(prose)) is None


# --------------------------------------- columns described by a byte-range block
def test_aas_mrt_template_one_byte_column_and_notes_creep(tmp_path):
    """The AAS template: right-aligned ranges ('  1-  6'), a one-byte flag column, '?'
    explanations, numbered notes after the block."""
    head = ["Title: Creep of a piezo stage", "Authors: Lab", "Table: Step response",
            "=" * 80, "Byte-by-byte Description of file: creep.txt", "-" * 80,
            "   Bytes Format Units Label  Explanations", "-" * 80,
            "   1-  6 F6.3   s     Time   Time since the trigger",
            "   8-  8 A1     ---   f_Cmd  [ab] Flag on command (1)",
            "  10- 16 F7.3   V     Cmd    ? Command voltage",
            "  18- 27 F10.6  um    Disp   Displacement of the stage", "-" * 80,
            "Note (1): a = before the step, b = after.", "-" * 80]
    rows = [f"{t:6.3f} {'a' if t <= 0.2 else 'b'} {u:7.3f} {y:10.6f}"
            for t, u, y in zip(T, U, Y_UM)]
    path = write_file(tmp_path, "mrt.txt", "\n".join(head + rows) + "\n")
    trace = afmid.read_creep(path)
    np.testing.assert_allclose(trace.t, T, atol=1e-3)
    np.testing.assert_allclose(trace.y, Y_UM * 1e-6, atol=1e-12)
    assert "byte ranges" in warnings_text(trace)


def test_cds_description_e_formats_continued_text_frf():
    """A CDS description with E formats and an explanation continued on an indented
    line: each row cut at its byte ranges, labels and units as the names."""
    head = ["Byte-by-byte Description of file: frf.dat", "-" * 60,
            " Bytes Format Units Label Explanations", "-" * 60,
            "  1- 12 E12.5  Hz    Freq  Drive frequency",
            " 14- 25 E12.5  m/V   Re    Real part of the response of the",
            "                           lever to the drive",
            " 27- 38 E12.5  m/V   Im    Imaginary part", "-" * 60]
    rows = [f"{f:12.5E} {h.real:12.5E} {h.imag:12.5E}" for f, h in zip(FREQ, H)]
    text = "\n".join(head + rows) + "\n"
    out = byte_columns(text, head_lines(text)).text.splitlines()
    assert out[2] == "# columns: Freq (Hz)\tRe (m/V)\tIm (m/V)"
    assert out[6] == "" and out[9].split("\t")[0] == f"{FREQ[0]:12.5E}".strip()


def test_readme_without_rows_is_no_block():
    """Must not take: a CDS ReadMe whose data are in another file (no row fits)."""
    text = ("Byte-by-byte Description of file: table1.dat\n" + "-" * 60 + "\n"
            " Bytes Format Units Label Explanations\n" + "-" * 60 + "\n"
            "  1-  3 I3     ---   Seq   Sequential number\n"
            "  5- 12 F8.3   nm    Z     Height\n" + "-" * 60 + "\n"
            "References:\n   Smith J., 2020, ApJ 900, 1\n" + "=" * 60 + "\n(End)\n")
    assert byte_columns(text, head_lines(text)) is None
