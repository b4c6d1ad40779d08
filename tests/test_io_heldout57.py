"""Round 57's tables printed by libraries, fixed by general rules tested on layouts of
their own, with the cases each must not take:

- LaTeX: a degree set as a superscript circle ('{}^{\\circ}') is '°'; an AASTeX
  deluxetable's '\\colhead' names and units rows and its '\\startdata' rows
  (afmid.io.markup);
- a box's cells end at its rules' junctions, so a '|' inside a name ('|H| (dB)') is
  part of the name; an AsciiDoc table between '|===' fences (afmid.io.boxtables);
- a rule of runs ('=====  ====') marks the columns: each line is cut at the runs'
  places, a blank header cell kept in its column (afmid.io.rulecolumns);
- R's '[1,]' row marks are no data and a header of '[,1]' marks names no column
  (afmid.io.matrixmarks);
- an h5dump text's one-dimensional datasets of one length are the columns, each unit
  from its 'units' attribute (afmid.io.h5dumptext).
"""

import numpy as np
import pytest

import afmid
from afmid import DataError
from afmid.io.boxtables import box_table
from afmid.io.h5dumptext import rewrite_h5dump
from afmid.io.markup import rewrite_tabular
from afmid.io.matrixmarks import matrix_marks
from afmid.io.rewrite import NotThisLayout, head_lines
from afmid.io.rulecolumns import rule_columns

from io_helpers import warnings_text, write_file


def _tune(n=60, lo=20e3, hi=80e3, f0=50e3):
    f = np.linspace(lo, hi, n)
    return f, 1e-27 * (1 + 30 / (1 + ((f - f0) / 2e3) ** 2))


def _bode(n=80, lo=1e3, hi=5e4):
    f = np.geomspace(lo, hi, n)
    h = 2.0 / (1 - (f / 2e4) ** 2 + 0.05j * f / 2e4)
    return f, 20 * np.log10(abs(h)), np.degrees(np.angle(h)), h


def _step(n=80):
    t = np.linspace(0, 2, n)
    u = np.where(t >= 0.2, 10.0, 0.0)
    return t, u, u * 1.8e-6 * (1 - 0.1 * np.exp(-(t - 0.2).clip(0) / 0.3))


def _curve(n=50):
    z = np.linspace(0.0, 1000.0, n)
    return z, np.where(z > 600.0, (z - 600.0) * 0.05, 0.0)


def _check_bode(frf, h):
    assert np.allclose(abs(frf.response), abs(h), rtol=1e-4)
    assert np.allclose(np.angle(frf.response), np.angle(h), atol=1e-4)


# ------------------------------------------------------------------- LaTeX
def _tex_rows(columns, fmt="{:.6g}"):
    return [" & ".join(fmt.format(v) for v in row) + r" \\" for row in zip(*columns)]


def test_a_degree_circle_in_a_tabular_units_row(tmp_path):
    """A hand-set booktabs tabular naming 'phase (${}^{\\circ}$)' (the circle after an
    empty group, as LaTeX guides set a degree sign)."""
    f, db, deg, h = _bode()
    lines = [r"\begin{tabular}{rrr}", r"\toprule",
             r"$f$ (Hz) & $|H|$ (dB) & phase (${}^{\circ}$) \\", r"\midrule"]
    lines += _tex_rows((f, db, deg)) + [r"\bottomrule", r"\end{tabular}"]
    frf = afmid.read_frf(write_file(tmp_path, "b.tex", "\n".join(lines) + "\n"))
    _check_bode(frf, h)


def test_a_degree_circle_after_an_empty_group_in_a_units_row(tmp_path):
    """A units row as astropy's ascii.latex writes it for 'deg': '$\\mathrm{{}^{\\circ}}$'."""
    f, db, deg, h = _bode()
    lines = [r"\begin{tabular}{ccc}", r"frequency & magnitude & phase \\",
             r"$\mathrm{kHz}$ & $\mathrm{dB}$ & $\mathrm{{}^{\circ}}$ \\"]
    lines += _tex_rows((f / 1e3, db, deg), "{:.9g}") + [r"\end{tabular}"]
    frf = afmid.read_frf(write_file(tmp_path, "b.tex", "\n".join(lines) + "\n"))
    assert np.allclose(frf.freq, f, rtol=1e-8)
    _check_bode(frf, h)


def _deluxe(names, units, columns, star=""):
    heads = " & ".join(rf"\colhead{{{n}}}" for n in names)
    if units:
        heads += r"\\ " + " & ".join(rf"\colhead{{{u}}}" for u in units)
    rows = _tex_rows(columns, "{:.9g}")
    rows[-1] = rows[-1][:-3]                      # the last row ends without '\\'
    return "\n".join([rf"\begin{{deluxetable{star}}}{{cc}}", r"\tablecaption{Tune}",
                      rf"\tablehead{{{heads}}}", r"\startdata", *rows, r"\enddata",
                      rf"\end{{deluxetable{star}}}"]) + "\n"


def test_a_deluxetable_of_an_asd_with_units_in_the_names(tmp_path):
    """A hand-written AASTeX 'deluxetable*' with one head row, units in the names."""
    f, psd = _tune()
    text = _deluxe([r"Frequency (Hz)", r"ASD (fm/$\sqrt{\mathrm{Hz}}$)"], None,
                   (f, np.sqrt(psd) * 1e15), star="*")
    spec = afmid.read_thermal(write_file(tmp_path, "t.tex", text))
    assert spec.freq.size == 60
    assert np.allclose(spec.psd, psd, rtol=1e-7)


def test_a_deluxetable_units_row_in_volts(tmp_path):
    """astropy's ascii.aastex form with a units row of '$\\mathrm{V^{2}\\,Hz^{-1}}$'."""
    f, psd = _tune()
    text = _deluxe(["f", "psd"], [r"$\mathrm{kHz}$", r"$\mathrm{V^{2}\,Hz^{-1}}$"],
                   (f / 1e3, psd * 1e20))
    spec = afmid.read_thermal(write_file(tmp_path, "t.tex", text))
    assert spec.unit == "V^2/Hz"
    assert np.allclose(spec.freq, f, rtol=1e-8)


def test_a_deluxetable_of_one_row_is_no_table():
    text = _deluxe(["f", "psd"], ["Hz", "V"], ([1.0], [2.0]))
    assert rewrite_tabular(text, text.splitlines()) is None


# ------------------------------------------------- a box's junctions, fences
def _boxed(names, rows, widths):
    rule = "+" + "+".join("-" * (w + 2) for w in widths) + "+"
    def line(cells):
        return "|" + "|".join(f" {c:>{w}} " for c, w in zip(cells, widths)) + "|"
    return [rule, line(names), rule.replace("-", "="), *map(line, rows), rule]


def test_a_grid_box_with_bars_in_a_name(tmp_path):
    """tabulate's 'grid' with '|H| (dB)' and 'arg(H) (deg)': a name's '|' is no border."""
    f, db, deg, h = _bode()
    rows = [(f"{a:.6f}", f"{b:.6f}", f"{c:.6f}") for a, b, c in zip(f, db, deg)]
    text = "\n".join(_boxed(["f (Hz)", "|H| (dB)", "arg(H) (deg)"], rows, [14, 10, 12]))
    frf = afmid.read_frf(write_file(tmp_path, "g.txt", text + "\n"))
    _check_bode(frf, h)


def test_a_psql_box_of_a_tune_with_a_bar_in_a_unit(tmp_path):
    """A psql-like box (its '|---+---|' under the names) naming '|PSD| (m^2/Hz)'."""
    f, psd = _tune()
    lines = _boxed(["freq (Hz)", "|PSD| (m^2/Hz)"],
                   [(f"{a:.3f}", f"{b:.6e}") for a, b in zip(f, psd)], [10, 14])
    lines[2] = "|" + lines[2][1:-1].replace("=", "-") + "|"
    spec = afmid.read_thermal(write_file(tmp_path, "p.txt", "\n".join(lines) + "\n"))
    assert np.allclose(spec.psd, psd, rtol=1e-6)


def test_bars_off_the_junctions_are_left_as_they_are():
    """A hand-typed Markdown table, its rows not under the rule's junctions: every '|'
    still parts cells."""
    text = "| f | x |\n|---|---|\n| 1.5 | 2 |\n| 3 | 4 |\n"
    assert box_table(text, head_lines(text)).text.splitlines() == [
        "f\tx", "", "1.5\t2", "3\t4"]


def _adoc(names, rows, attributes='[cols="1,1",options="header"]'):
    lines = ["= Notes", "", attributes, "|===", "|" + " |".join(names)]
    lines += ["|" + " |".join(r) for r in rows] + ["|==="]
    return "\n".join(lines) + "\n"


def test_an_asciidoc_table_of_a_step(tmp_path):
    """Hand-written AsciiDoc (Asciidoctor's docs): '|===' fences, a header row."""
    t, u, y = _step()
    rows = [(f"{a:.6f}", f"{b:g}", f"{c * 1e6:.6f}") for a, b, c in zip(t, u, y)]
    text = _adoc(["t (s)", "drive (V)", "sensor (um)"], rows, '[cols="3*",options="header"]')
    creep = afmid.read_creep(write_file(tmp_path, "s.adoc", text))
    assert np.allclose(creep.y, y, rtol=1e-6, atol=1e-12)
    assert "AsciiDoc" in warnings_text(creep)


def test_an_asciidoc_table_of_a_tune_without_attributes(tmp_path):
    f, psd = _tune()
    text = _adoc(["f (kHz)", "PSD (m^2/Hz)"],
                 [(f"{a / 1e3:.6f}", f"{b:.6e}") for a, b in zip(f, psd)], "")
    spec = afmid.read_thermal(write_file(tmp_path, "t.adoc", text))
    assert np.allclose(spec.freq, f, rtol=1e-7)


@pytest.mark.parametrize("body", ["|===\n|a |b\n|1 |2\n|3 |4\n",        # never closed
                                  "|===\n|a |b\n|1 |2 |5\n|3 |4\n|===\n"])  # ragged
def test_no_asciidoc_table_without_two_fences_and_equal_rows(body):
    assert box_table(body, head_lines(body)) is None


# --------------------------------------------------------------- rule runs
def test_a_rest_table_with_a_blank_unit_over_a_label_column(tmp_path):
    """A reST simple table written by hand (docutils): names, then units, one blank."""
    z, d = _curve()
    rule = "=========  ======  ========"
    lines = [rule, "segment    height  defl", "           um      nm", rule]
    lines += [f"{s:<9}  {a / 1e3:6.3f}  {b:8.4f}" for s, a, b in
              [("approach", a, b) for a, b in zip(z, d)] + [("retract", a, b) for a, b in
                                                              zip(z[::-1], d[::-1])]]
    curve = afmid.read_force_curve(write_file(tmp_path, "c.rst", "\n".join(lines + [rule]) + "\n"))
    assert np.allclose(curve.approach.z, z * 1e-9, atol=0.6e-9)
    assert np.allclose(curve.retract.deflection, d[::-1] * 1e-9, atol=1e-13)


def test_a_pandoc_simple_table_with_a_blank_unit(tmp_path):
    """Pandoc's simple table: names and a units row over dashed runs, one unit blank."""
    t, u, y = _step()
    lines = ["  time   cycle   drive    sensor", "     s               V        um",
             "------- ------- ------- ---------"]
    lines += [f"{a:7.4f} {1:7d} {b:7.2f} {c * 1e6:9.5f}" for a, b, c in zip(t, u, y)]
    creep = afmid.read_creep(write_file(tmp_path, "s.md", "\n".join(lines) + "\n"))
    assert np.allclose(creep.y, y, rtol=1e-5, atol=1e-11)


def test_rule_runs_crossed_by_the_rows_are_no_columns():
    text = "=====  =====\n  a      b\n=====  =====\n1.0000000000 2\n3.000000000  4\n"
    assert rule_columns(text, text.splitlines()) is None
    one = "==========\n  a     b\n==========\n 1.0   2.0\n 3.0   4.0\n"
    assert rule_columns(one, one.splitlines()) is None


# ------------------------------------------------------------ R's marks
def _r_matrix(header, t, u, y):
    rows = [f"{f'[{i + 1},]':>5} {a:10.8f} {b:4g} {c:13.6e}"
            for i, (a, b, c) in enumerate(zip(t, u, y))]
    return "\n".join([header] + rows) + "\n"


def test_an_r_matrix_with_dimnames_reads(tmp_path):
    t, u, y = _step()
    text = _r_matrix("            t_s drive_V      sensor_m", t, u, y)
    creep = afmid.read_creep(write_file(tmp_path, "m.txt", text))
    assert creep.t.size == 80
    assert np.allclose(creep.y, y, rtol=1e-6)


def test_an_r_matrix_without_dimnames_asks_for_columns(tmp_path):
    """capture.output(print(m)) of a tune matrix: the marks name nothing."""
    f, psd = _tune()
    rows = [f"{f'[{i + 1},]':>5} {a:9.2f} {b:13.6e}" for i, (a, b) in enumerate(zip(f, psd))]
    text = "\n".join(["           [,1]          [,2]"] + rows) + "\n"
    with pytest.raises(DataError, match="columns="):
        afmid.read_thermal(write_file(tmp_path, "m.txt", text))


def test_a_vector_print_has_no_row_marks():
    text = "[1] 0.1 0.2 0.3\n[4] 0.4 0.5 0.6\n"
    assert matrix_marks(text, text.splitlines()) is None
    once = "     [,1] [,2]\n[1,] 1 2\nsome note\n"
    assert matrix_marks(once, once.splitlines()) is None


# ---------------------------------------------------------------- h5dump
def _dataset(name, values, unit=None, key="units", indent="      "):
    lines = [f'{indent}DATASET "{name}" {{', f"{indent}   DATATYPE  H5T_IEEE_F64LE",
             f"{indent}   DATASPACE  SIMPLE {{ ( {len(values)} ) / ( {len(values)} ) }}",
             f"{indent}   DATA {{"]
    for k in range(0, len(values), 8):
        lines.append(f"{indent}   ({k}): " + ", ".join(f"{v:g}" for v in values[k:k + 8])
                     + ("," if k + 8 < len(values) else ""))
    lines.append(f"{indent}   }}")
    if unit is not None:
        lines += [f'{indent}   ATTRIBUTE "{key}" {{', f"{indent}      DATATYPE  H5T_STRING {{",
                  f"{indent}         STRSIZE 2;", f"{indent}      }}",
                  f"{indent}      DATASPACE  SCALAR", f"{indent}      DATA {{",
                  f'{indent}      (0): "{unit}"', f"{indent}      }}", f"{indent}   }}"]
    return lines + [f"{indent}}}"]


def _scalar_attribute(name, value, indent="   "):
    return [f'{indent}ATTRIBUTE "{name}" {{', f"{indent}   DATATYPE  H5T_IEEE_F64LE",
            f"{indent}   DATASPACE  SCALAR", f"{indent}   DATA {{", f"{indent}   (0): {value}",
            f"{indent}   }}", f"{indent}}}"]


def test_an_h5dump_of_a_tune_with_unit_attributes_and_a_constant(tmp_path):
    """MATLAB's h5write/h5writeatt file dumped: 'unit' attributes, a root attribute, a
    2-D image left out with a warning."""
    f, psd = _tune()
    lines = ['HDF5 "tune.h5" {', 'GROUP "/" {', *_scalar_attribute("temperature", 296.1)]
    lines += _dataset("frequency", f, "Hz", "unit", "   ")
    lines += _dataset("psd", psd, "m^2/Hz", "unit", "   ")
    lines += ['   DATASET "image" {', "      DATATYPE  H5T_IEEE_F64LE",
              "      DATASPACE  SIMPLE { ( 2, 2 ) / ( 2, 2 ) }", "      DATA {",
              "      (0,0): 1, 2,", "      (1,0): 3, 4", "      }", "   }", "}", "}"]
    spec = afmid.read_thermal(write_file(tmp_path, "t.txt", "\n".join(lines) + "\n"))
    assert np.allclose(spec.psd, psd, rtol=1e-5)
    assert spec.meta.get("temperature") == pytest.approx(296.1)
    assert "image" in warnings_text(spec)


def test_an_h5dump_of_a_bode_in_a_group(tmp_path):
    f, db, deg, h = _bode()
    lines = ['HDF5 "frf.h5" {', 'GROUP "/" {', '   GROUP "sweep" {']
    lines += _dataset("freq", f, "Hz") + _dataset("mag", db, "dB") + _dataset("phase", deg, "deg")
    frf = afmid.read_frf(write_file(tmp_path, "f.txt", "\n".join(lines + ["   }", "}", "}"]) + "\n"))
    assert np.allclose(abs(frf.response), abs(h), rtol=1e-4)


def test_an_h5dump_of_the_header_only_is_no_table():
    """'h5dump -H' prints no DATA: nothing to read."""
    text = 'HDF5 "a.h5" {\nGROUP "/" {\n   DATASET "t" {\n' \
           '      DATASPACE  SIMPLE { ( 3 ) / ( 3 ) }\n   }\n}\n}\n'
    with pytest.raises(NotThisLayout):
        rewrite_h5dump(text)
