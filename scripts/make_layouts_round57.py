"""Write tests/data/layouts_round57/: the fifty-seventh held-out round of issue 14's measure.

    python scripts/make_layouts_round57.py [OUTDIR]    (default tests/data/layouts_round57)

Tables as the libraries and tools a lab uses between the instrument and the fitter print
or serialise them, in formats no earlier round used: tabulate's grid, psql, fancy_grid,
asciidoc and jira formats; a rich Table exported as text; texttable's bordered and
header-only decorations; terminaltables' AsciiTable; polars' and duckdb's printed frames
(with their dtype rows); the sqlite3 shell's box, markdown and table modes; the MySQL
client's table output; psql's unaligned output with its row-count footer; astropy's
ascii.rst, ascii.latex, ascii.aastex and ascii.fixed_width_two_line writers with a units
row; pandas' Styler.to_latex, Styler.to_string and to_latex(longtable=True); h5dump of
an h5py file; R's print of an unnamed matrix; an Excel 365 is-IS CSV in cp1252.  Seven of
each kind; two refusals by truth (a tune with no phase; a matrix with no column names).

Written BEFORE any reader saw them.  The files of tabulate 0.10.0, rich 15.0.0,
texttable 1.7.5, terminaltables 3.1.10, polars 2.2.0, duckdb 2.0.1, astropy 8.0.3,
pandas 3.1.2 (Styler with Jinja2 3.1.6), the sqlite3 3.40.1 shell and h5dump (hdf5-tools,
Debian 12) were checked line for line against those tools' own output for the same
numbers, in a scratch venv (/tmp/round57/verify_tools.py); the MySQL client, psql, R and
Excel writers are "reconstructed" from their documented output.  No code was copied.

Truth follows docs/io.md's conventions: z is the extension in time order; a unit in a
name's parentheses, brackets or '_unit' suffix, or in a units row, is the column's; a
unit-less response column is a gain; an ASD is squared to a PSD; a missing role (a tune's
phase; every name) is a DataError naming it.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from make_layouts import (Made, creep, creep_truth, db_of, degrees_of,  # noqa: E402
                          error_truth, force_curve, force_truth, frf, frf_truth, layout,
                          round_maker, run_round, thermal, thermal_truth, tune)

OUT = Path(__file__).resolve().parents[1] / "tests" / "data" / "layouts_round57"
ROUND57: dict[str, tuple] = {}
R57 = {"heldout_round": 57}


def round57(name, family, note):
    """Register ``fn(rng) -> Made`` as the writer of round-57 file ``name``."""
    return layout(name, family, note, registry=ROUND57)


def _done(lines, truth, **kw):
    """A Made from the file's lines and a truth record of this round."""
    return Made("\n".join(lines) + "\n", {**truth, **R57}, **kw)


def _f(values, fmt):
    """Cells of a column: each value with the format spec ``fmt`` ('.4f', '.5e')."""
    return [format(float(v), fmt) for v in values]


def _short(values, decimals):
    """Cells as repr prints a double rounded to ``decimals`` (the shortest round-trip
    digits, as polars, duckdb, MySQL and PostgreSQL print a DOUBLE)."""
    return [repr(float(np.round(v, decimals))) for v in values]


def _rows(*cols):
    return [list(r) for r in zip(*cols)]


def _segments(c):
    return ["approach"] * len(c.z_a) + ["retract"] * len(c.z_r)


def _pad(cell, width, right):
    return cell.rjust(width) if right else cell.ljust(width)


# --------------------------------------------------------------------- tabulate
def _tabulate(names, rows, fmt, right):
    """tabulate(rows, headers=names, tablefmt=fmt) of cells already formatted: a column
    is as wide as its widest cell or its header plus 2; numbers right, text left; one
    space either side of a cell."""
    w = [max([len(n) + 2] + [len(r[i]) for r in rows]) for i, n in enumerate(names)]

    def line(cells, left, sep, end):
        return left + sep.join(f" {_pad(c, wi, ri)} " for c, wi, ri in
                               zip(cells, w, right)) + end

    def rule(left, fill, cross, end):
        return left + cross.join(fill * (wi + 2) for wi in w) + end

    if fmt == "grid":
        out = [rule("+", "-", "+", "+"), line(names, "|", "|", "|"), rule("+", "=", "+", "+")]
        for i, r in enumerate(rows):
            out += [line(r, "|", "|", "|"), rule("+", "-", "+", "+")]
        return out
    if fmt == "fancy_grid":
        out = [rule("╒", "═", "╤", "╕"), line(names, "│", "│", "│"), rule("╞", "═", "╪", "╡")]
        for i, r in enumerate(rows):
            out.append(line(r, "│", "│", "│"))
            if i < len(rows) - 1:
                out.append(rule("├", "─", "┼", "┤"))
        return out + [rule("╘", "═", "╧", "╛")]
    if fmt == "psql":
        return ([rule("+", "-", "+", "+"), line(names, "|", "|", "|"),
                 rule("|", "-", "+", "|")] + [line(r, "|", "|", "|") for r in rows]
                + [rule("+", "-", "+", "+")])
    if fmt == "github":
        return ([line(names, "|", "|", "|"), rule("|", "-", "|", "|")]
                + [line(r, "|", "|", "|") for r in rows])
    if fmt == "jira":
        return ([line(names, "||", "||", "||")] + [line(r, "|", "|", "|") for r in rows])
    if fmt == "asciidoc":
        spec = ",".join(f"{'>' if ri else '<'}{wi + 2}" for wi, ri in zip(w, right))
        return ([f'[cols="{spec}",options="header"]', "|===="]
                + [line(r, "|", "|", "") for r in [names] + rows] + ["|===="])
    raise ValueError(fmt)


# --------------------------------------------------------------------- boxes of other tools
def _box(names, rows, chars, right, head_right=None, centre_head=False, sub=None,
         col_sep=None):
    """A box drawn with ``chars`` = (top, head rule, bottom) triples of (left, fill,
    cross, right) and the vertical bar: rich, polars, duckdb, sqlite3 and mysql each
    draw one."""
    top, mid, bot, bar = chars
    inner = col_sep or bar
    head = [names] + ([sub] if sub and isinstance(sub[0], str) else list(sub or []))
    w = [max(len(x[i]) for x in head + rows) for i in range(len(names))]

    def line(cells, is_head):
        out = []
        for c, wi, ri in zip(cells, w, right):
            if is_head and centre_head:
                out.append(_centre(c, wi))
            else:
                out.append(_pad(c, wi, ri if not is_head else (head_right or right)[
                    len(out)]))
        return bar + inner.join(f" {c} " for c in out) + bar

    def rule(ch):
        return ch[0] + ch[2].join(ch[1] * (wi + 2) for wi in w) + ch[3]

    return ([rule(top)] + [line(h, True) for h in head] + [rule(mid)]
            + [line(r, False) for r in rows] + [rule(bot)])


def _centre(text, width):
    """Centred with the extra space on the right, as duckdb, sqlite3 and rich centre."""
    extra = width - len(text)
    return " " * (extra // 2) + text + " " * (extra - extra // 2)


# ===================================================================== force curves
@round57("tabulate_grid_force_segment_nm_nn.txt",
         "lab Python (print(tabulate(rows, headers=['segment', 'z (nm)', 'force (nN)'], "
         "tablefmt='grid', floatfmt='.6f')) redirected to a file; tabulate 0.10)",
         "'+---+' rules between every row, '=' under the names. Choose: the segment "
         "column; force in nN")
def r57_tabulate_grid(rng):
    """tabulate's 'grid' format; checked against tabulate 0.10.0's output."""
    c = force_curve(rng, 100, 100)
    rows = _rows(_segments(c), _f(np.r_[c.z_a, c.z_r] * 1e9, ".6f"),
                 _f(np.r_[c.d_a, c.d_r] * c.k * 1e9, ".6f"))
    lines = _tabulate(["segment", "z (nm)", "force (nN)"], rows, "grid", [0, 1, 1])
    return _done(lines, force_truth(c, "N", k=False, invols=False, digits=6))


@round57("rich_table_console_export_text_force_um_nm.txt",
         "lab Python (a rich 15 Table titled 'curve 7' with columns 'Segment', 'Z (µm)', "
         "'Deflection (nm)' printed on Console(record=True, width=100), then "
         "console.save_text('curve7.txt'))",
         "the box of heavy head lines and light body lines, the title centred above. "
         "Choose: µm and nm; the Segment column")
def r57_rich_force(rng):
    """rich's default box (HEAVY_HEAD) and save_text; checked against rich 15.0.0."""
    c = force_curve(rng, 100, 100)
    names = ["Segment", "Z (\u00b5m)", "Deflection (nm)"]
    rows = _rows(_segments(c), _f(np.r_[c.z_a, c.z_r] * 1e6, ".6f"),
                 _f(np.r_[c.d_a, c.d_r] * 1e9, ".4f"))
    box = _box(names, rows, (("┏", "━", "┳", "┓"), ("┡", "━", "╇", "┩"),
                             ("└", "─", "┴", "┘"), "│"), [0, 0, 0])
    box[1] = box[1].replace("│", "┃")
    title = _centre("curve 7", len(box[0]))
    return _done([title] + box, force_truth(c, "m", k=False, invols=False, digits=6))


@round57("texttable_draw_force_deflection_volts.txt",
         "lab Python (texttable 1.7: Texttable() with set_cols_dtype(['t', 't', 't']), "
         "set_header_align(['l', 'l', 'l']), header(['segment', 'z (nm)', 'deflection "
         "(V)']), draw() written to a file)",
         "'+----+' rules between every row, '=' under the names. Choose: deflection in "
         "V; the segment column")
def r57_texttable_force(rng):
    """texttable's default decoration (BORDER | HEADER | HLINES | VLINES); checked
    against texttable 1.7.5."""
    c = force_curve(rng, 100, 100)
    names = ["segment", "z (nm)", "deflection (V)"]
    rows = _rows(_segments(c), _f(np.r_[c.z_a, c.z_r] * 1e9, ".3f"),
                 _f(np.r_[c.d_a, c.d_r] / c.invols, ".6f"))
    w = [max(len(x[i]) for x in [names] + rows) for i in range(3)]
    rule = "+" + "+".join("-" * (wi + 2) for wi in w) + "+"

    def line(r):
        return "|" + "|".join(f" {x.ljust(wi)} " for x, wi in zip(r, w)) + "|"

    out = [rule, line(names), rule.replace("-", "=")]
    for r in rows:
        out += [line(r), rule]
    return _done(out, force_truth(c, "V", k=False, invols=False, digits=6))


@round57("duckdb_relation_show_force_segment_nm.txt",
         "lab Python (duckdb 2.0: con.sql(\"SELECT segment, z_nm, deflection_nm FROM "
         "curve ORDER BY t\").show(max_rows=1000) with sys.stdout redirected to a file)",
         "duckdb's box: names and types ('varchar', 'double') centred, numbers "
         "right-aligned. Choose: the '_nm' suffixes; the segment column")
def r57_duckdb_force(rng):
    """duckdb's relation display; checked against duckdb 2.0.1."""
    c = force_curve(rng, 100, 100)
    names = ["segment", "z_nm", "deflection_nm"]
    rows = _rows(_segments(c), _short(np.r_[c.z_a, c.z_r] * 1e9, 3),
                 _short(np.r_[c.d_a, c.d_r] * 1e9, 4))
    lines = _box(names, rows, (("┌", "─", "┬", "┐"), ("├", "─", "┼", "┤"),
                               ("└", "─", "┴", "┘"), "│"), [0, 1, 1],
                 centre_head=True, sub=["varchar", "double", "double"])
    left, right = f"  {len(rows)} rows", f"{len(names)} columns"
    lines += [left + right.rjust(len(lines[0]) - 2 - len(left)), ""]
    return _done(lines, force_truth(c, "m", k=False, invols=False, digits=6))


@round57("astropy_ascii_rst_header_rows_unit_force.rst",
         "astropy 8.0 (Table.write('curve.rst', format='ascii.rst', header_rows=['name', "
         "'unit']) of a force curve with a segment column, z and deflection in nm)",
         "reST simple table: '=' rules, a names row and a units row. Choose: the units "
         "row; the segment column")
def r57_astropy_rst(rng):
    """astropy's ascii.rst with a units row; checked against astropy 8.0.3."""
    c = force_curve(rng, 100, 100)
    cols = [_segments(c), _f(np.r_[c.z_a, c.z_r] * 1e9, ".3f"),
            _f(np.r_[c.d_a, c.d_r] * 1e9, ".4f")]
    head = [["segment", "z", "deflection"], ["", "nm", "nm"]]
    w = [max(len(x) for x in [h[i] for h in head] + col) for i, col in enumerate(cols)]
    rule = " ".join("=" * wi for wi in w)

    def line(cells):
        return " ".join(x.rjust(wi) for x, wi in zip(cells, w))

    out = [rule] + [line(h) for h in head] + [rule] + [line(r) for r in zip(*cols)] + [rule]
    return _done(out, force_truth(c, "m", k=False, invols=False, digits=6))


@round57("mysql_client_table_output_force_nn.txt",
         "MySQL 8.4 client (mysql -t -e \"SELECT segment, z_nm, force_nN FROM curve "
         "WHERE id=12 ORDER BY t\" > curve12.txt: the '+---+' table of the interactive "
         "client, DOUBLEs in their shortest digits)",
         "Choose: the '_nm' and '_nN' suffixes; the segment column; numbers right-aligned")
def r57_mysql_force(rng):
    """Reconstructed from the MySQL client's --table output (not checked against a
    real client)."""
    c = force_curve(rng, 100, 100)
    names = ["segment", "z_nm", "force_nN"]
    rows = _rows(_segments(c), _short(np.r_[c.z_a, c.z_r] * 1e9, 3),
                 _short(np.r_[c.d_a, c.d_r] * c.k * 1e9, 5))
    lines = _box(names, rows, (("+", "-", "+", "+"), ("+", "-", "+", "+"),
                               ("+", "-", "+", "+"), "|"), [0, 1, 1], head_right=[0, 0, 0])
    return _done(lines, force_truth(c, "N", k=False, invols=False, digits=6))


@round57("tabulate_asciidoc_force_side_by_side_notes.adoc",
         "lab notes in AsciiDoc (tabulate 0.10 tablefmt='asciidoc', floatfmt='.4f', of "
         "approach and retract side by side, pasted under a section title)",
         "'[cols=\"<..,>..\",options=\"header\"]', '|====' fences, cells after '|'. "
         "Choose: 'approach'/'retract' in the names; deflection in V")
def r57_asciidoc(rng):
    """tabulate's 'asciidoc' format; checked against tabulate 0.10.0 (the title and
    paragraph above it are the notebook's own)."""
    c = force_curve(rng, 100, 100)
    names = ["z approach (nm)", "deflection approach (V)", "z retract (nm)",
             "deflection retract (V)"]
    rows = _rows(_f(c.z_a * 1e9, ".4f"), _f(c.d_a / c.invols, ".4f"),
                 _f(c.z_r * 1e9, ".4f"), _f(c.d_r / c.invols, ".4f"))
    lines = _tabulate(names, rows, "asciidoc", [1, 1, 1, 1])
    head = ["== Force curve 3 (PS film, tip B)", "",
            "Exported from the notebook with tabulate.", ""]
    return _done(head + lines, force_truth(c, "V", k=False, invols=False, digits=4))


# ===================================================================== frequency responses
@round57("polars_print_config_tbl_rows_bode_frf.txt",
         "lab Python (polars 2.2: with pl.Config(tbl_rows=-1): print(df) redirected to a "
         "file, df with 'frequency_Hz', 'magnitude_dB', 'phase_deg' f64 columns)",
         "polars' box: 'shape: (200, 3)', the names, a '---' row, the dtypes, '╞═╪═╡', "
         "'┆' between cells. Choose: the '_Hz', '_dB', '_deg' suffixes")
def r57_polars_bode(rng):
    """polars' DataFrame display (UTF8_FULL_CONDENSED); checked against polars 2.2.0."""
    f = tune(rng, 50e3, 300e3)
    names = ["frequency_Hz", "magnitude_dB", "phase_deg"]
    rows = _rows(_short(f.freq, 3), _short(db_of(f.h), 5), _short(degrees_of(f.h), 4))
    lines = _box(names, rows, (("┌", "─", "┬", "┐"), ("╞", "═", "╪", "╡"),
                               ("└", "─", "┴", "┘"), "│"), [0, 0, 0],
                 sub=[["---"] * 3, ["f64"] * 3], col_sep="┆")
    return _done([f"shape: ({len(f.freq)}, 3)"] + lines, frf_truth(f, digits=6))


@round57("tabulate_psql_bode_frf.txt",
         "lab Python (print(tabulate(rows, headers=['f (Hz)', '|H| (dB)', 'phase (deg)'], "
         "tablefmt='psql', floatfmt='.5f')) redirected to a file; tabulate 0.10)",
         "psql-like '+---+' box with '|---+---|' under the names. Choose: dB and deg; "
         "the '|' inside '|H|' is part of a name")
def r57_tabulate_psql(rng):
    """tabulate's 'psql' format; checked against tabulate 0.10.0."""
    f = tune(rng, 100e3, 400e3)
    rows = _rows(_f(f.freq, ".5f"), _f(db_of(f.h), ".5f"), _f(degrees_of(f.h), ".5f"))
    lines = _tabulate(["f (Hz)", "|H| (dB)", "phase (deg)"], rows, "psql", [1, 1, 1])
    return _done(lines, frf_truth(f, digits=6))


@round57("sqlite3_mode_box_frf_re_im.txt",
         "sqlite3 shell 3.40 ('.mode box', '.once frf.txt', 'SELECT freq_hz, re, im FROM "
         "frf ORDER BY freq_hz;': the box of light lines, REALs as '%!.15g')",
         "Choose: '_hz' is Hz; re and im a gain")
def r57_sqlite_box(rng):
    """The sqlite3 shell's box mode; checked against sqlite3 3.40.1."""
    f = frf(rng, 150, f_lo=100.0, f_hi=100e3)
    names = ["freq_hz", "re", "im"]
    rows = _rows(_sq(f.freq, 4), _sq(f.h.real, 6), _sq(f.h.imag, 6))
    lines = _box(names, rows, (("┌", "─", "┬", "┐"), ("├", "─", "┼", "┤"),
                               ("└", "─", "┴", "┘"), "│"), [0, 0, 0], centre_head=True)
    return _done(lines, frf_truth(f, digits=6))


def _sq(values, decimals):
    """REALs as the sqlite3 shell prints them ('%!.15g': a '.0' kept on whole numbers)
    after round(x, decimals) in the INSERT."""
    out = []
    for v in values:
        s = f"{float(np.round(v, decimals)):.15g}"
        out.append(s if any(ch in s for ch in ".en") else s + ".0")
    return out


@round57("astropy_ascii_latex_bode_units_row.tex",
         "astropy 8.0 (Table.write('bode.tex', format='ascii.latex') of 'freq' (Hz), "
         "'gain' (dB) and 'phase' (deg) columns: the units row in $\\mathrm{...}$)",
         "'\\begin{table}', '\\begin{tabular}{ccc}', a names row, a units row, then "
         "'&'-separated rows ending '\\\\'. Choose: the units row")
def r57_astropy_latex(rng):
    """astropy's ascii.latex; checked against astropy 8.0.3."""
    f = tune(rng, 60e3, 350e3)
    rows = zip(_f(f.freq, ".3f"), _f(db_of(f.h), ".5f"), _f(degrees_of(f.h), ".4f"))
    lines = ["\\begin{table}", "\\begin{tabular}{ccc}", "freq & gain & phase \\\\",
             "$\\mathrm{Hz}$ & $\\mathrm{dB}$ & $\\mathrm{{}^{\\circ}}$ \\\\"]
    lines += [" & ".join(r) + " \\\\" for r in rows]
    return _done(lines + ["\\end{tabular}", "\\end{table}"], frf_truth(f, digits=6))


@round57("terminaltables_ascii_table_tune_amplitude_only_refusal.txt",
         "lab Python (terminaltables 3.1: print(AsciiTable([['Frequency (kHz)', "
         "'Amplitude (V)'], *rows]).table) of a cantilever tune's amplitude)",
         "'+---+' box, a rule under the names only. Refusal by truth: the tune has no "
         "phase (or imaginary part)")
def r57_terminaltables(rng):
    """terminaltables' AsciiTable; checked against terminaltables 3.1.10."""
    f = tune(rng, 100e3, 400e3)
    names = ["Frequency (kHz)", "Amplitude (V)"]
    rows = _rows(_f(f.freq / 1e3, ".4f"), _f(np.abs(f.h), ".5f"))
    w = [max(len(x[i]) for x in [names] + rows) for i in range(2)]
    rule = "+" + "+".join("-" * (wi + 2) for wi in w) + "+"

    def line(r):
        return "|" + "|".join(f" {x.ljust(wi)} " for x, wi in zip(r, w)) + "|"

    why = ("the table holds the tune's amplitude only: no phase (or imaginary part), so "
           "the complex response cannot be formed")
    return _done([rule, line(names), rule] + [line(r) for r in rows] + [rule],
                 error_truth("frf", "phase", why=why))


@round57("pandas_styler_to_latex_hrules_frf_re_im.tex",
         "pandas 3.1 (df.style.format(precision=6).hide(axis='index').to_latex("
         "'frf.tex', hrules=True) of 'Frequency (Hz)', 'Re(H)', 'Im(H)')",
         "booktabs rules, '&' cells with six decimals. Choose: Hz; Re/Im a gain")
def r57_styler_latex(rng):
    """pandas' Styler.to_latex; checked against pandas 3.1.2 with Jinja2 3.1.6."""
    f = frf(rng, 150, f_lo=100.0, f_hi=100e3)
    lines = ["\\begin{tabular}{rrr}", "\\toprule", "Frequency (Hz) & Re(H) & Im(H) \\\\",
             "\\midrule"]
    lines += [" & ".join(r) + " \\\\" for r in zip(_f(f.freq, ".6f"), _f(f.h.real, ".6f"),
                                                   _f(f.h.imag, ".6f"))]
    return _done(lines + ["\\bottomrule", "\\end{tabular}"], frf_truth(f, digits=5))


@round57("tabulate_jira_confluence_frf_real_imag.txt",
         "a lab wiki page (Confluence/Jira wiki markup from tabulate 0.10 "
         "tablefmt='jira', floatfmt='.6f' of 'freq (Hz)', 'real', 'imag')",
         "'|| name ||' header cells, '| cell |' rows. Choose: Hz; real/imag a gain")
def r57_tabulate_jira(rng):
    """tabulate's 'jira' format; checked against tabulate 0.10.0."""
    f = frf(rng, 150, f_lo=200.0, f_hi=50e3)
    rows = _rows(_f(f.freq, ".6f"), _f(f.h.real, ".6f"), _f(f.h.imag, ".6f"))
    lines = _tabulate(["freq (Hz)", "real", "imag"], rows, "jira", [1, 1, 1])
    return _done(lines, frf_truth(f, digits=5))


# ===================================================================== creep / piezo step records
@round57("psql_unaligned_csv_separator_step_rows_footer.txt",
         "psql 16 (psql -A -F ',' -c \"SELECT t_s, drive_v, sensor_nm FROM step WHERE "
         "run=4 ORDER BY t_s\" > step4.txt: unaligned output, the '(200 rows)' footer)",
         "Choose: the '_s', '_v', '_nm' suffixes; the footer is no data")
def r57_psql_unaligned(rng):
    """Reconstructed from psql's documented unaligned mode (fieldsep ',', the footer
    kept since -t was not given); PostgreSQL 12+ prints a float8 in its shortest
    digits."""
    c = creep(rng, 200)
    lines = ["t_s,drive_v,sensor_nm"]
    lines += [",".join(r) for r in zip(_short(c.t, 6), _short(c.u, 6), _short(c.y * 1e9, 3))]
    return _done(lines + [f"({len(c.t)} rows)"], creep_truth(c, digits=6))


@round57("sqlite3_mode_markdown_step_um.md",
         "sqlite3 shell 3.40 ('.mode markdown', '.once step.md', 'SELECT t_s, drive_v, "
         "sensor_um FROM step;' pasted into a README)",
         "'| name |' centred, '|---|' rule, cells left-aligned. Choose: the suffixes")
def r57_sqlite_markdown(rng):
    """The sqlite3 shell's markdown mode; checked against sqlite3 3.40.1."""
    c = creep(rng, 200)
    names = ["t_s", "drive_v", "sensor_um"]
    rows = _rows(_sq(c.t, 5), _sq(c.u, 5), _sq(c.y * 1e6, 6))
    w = [max(len(x[i]) for x in [names] + rows) for i in range(3)]
    lines = ["|" + "|".join(f" {_centre(n, wi)} " for n, wi in zip(names, w)) + "|",
             "|" + "|".join("-" * (wi + 2) for wi in w) + "|"]
    lines += ["|" + "|".join(f" {x.ljust(wi)} " for x, wi in zip(r, w)) + "|" for r in rows]
    return _done(lines, creep_truth(c, digits=6))


@round57("astropy_ascii_fixed_width_two_line_units_step.txt",
         "astropy 8.0 (Table.write('step.txt', format='ascii.fixed_width_two_line', "
         "header_rows=['name', 'unit']) of 'time' (s), 'drive' (V), 'sensor' (um))",
         "names, then units, then a '-' rule, right-aligned columns. Choose: the units "
         "row; 'um' is µm")
def r57_astropy_two_line(rng):
    """astropy's ascii.fixed_width_two_line with a units row; checked against astropy
    8.0.3."""
    c = creep(rng, 200)
    cols = [_f(c.t, ".5f"), _f(c.u, ".5f"), _f(c.y * 1e6, ".6f")]
    head = [["time", "drive", "sensor"], ["s", "V", "um"]]
    w = [max(len(x) for x in [h[i] for h in head] + col) for i, col in enumerate(cols)]

    def line(cells):
        return " ".join(x.rjust(wi) for x, wi in zip(cells, w))

    out = [line(h) for h in head] + [" ".join("-" * wi for wi in w)]
    return _done(out + [line(r) for r in zip(*cols)], creep_truth(c, digits=6))


@round57("pandas_to_latex_longtable_caption_step.tex",
         "pandas 3.1 (df.to_latex('step.tex', index=False, longtable=True, "
         "float_format='%.5f', caption='Z step, run 4', label='tab:step4') of 't (s)', "
         "'drive (V)', 'sensor (nm)')",
         "a longtable: the names twice (first head, continued head), a 'Continued on "
         "next page' foot, then the rows. Choose: the names once; the rows after "
         "\\endlastfoot")
def r57_longtable(rng):
    """pandas' to_latex(longtable=True); checked against pandas 3.1.2."""
    c = creep(rng, 200)
    names = "t (s) & drive (V) & sensor (nm) \\\\"
    lines = ["\\begin{longtable}{rrr}", "\\caption{Z step, run 4} \\label{tab:step4} \\\\",
             "\\toprule", names, "\\midrule", "\\endfirsthead",
             "\\caption[]{Z step, run 4} \\\\", "\\toprule", names, "\\midrule",
             "\\endhead", "\\midrule", "\\multicolumn{3}{r}{Continued on next page} \\\\",
             "\\midrule", "\\endfoot", "\\bottomrule", "\\endlastfoot"]
    lines += [" & ".join(r) + " \\\\" for r in zip(_f(c.t, ".5f"), _f(c.u, ".5f"),
                                                   _f(c.y * 1e9, ".5f"))]
    return _done(lines + ["\\end{longtable}"], creep_truth(c, digits=6))


@round57("r_print_matrix_no_dimnames_sink_step_refusal.txt",
         "R 4.4 (m <- matrix(c(t, drive, sensor), ncol = 3); sink('step.txt'); print(m); "
         "sink(): a matrix without dimnames)",
         "'[,1] [,2] [,3]' over the columns, '[1,]' before each row. Refusal by truth: "
         "no column has a name or a unit")
def r57_r_matrix(rng):
    """Reconstructed from R's print.default of a numeric matrix (one common format a
    column, right-aligned, the row labels right-aligned to the widest); not checked
    against a real R."""
    c = creep(rng, 200)
    cols = [_f(c.t, ".8f"), _f(c.u, ".0f"), _f(c.y, ".6e")]
    n = len(c.t)
    labs = [f"[{i + 1},]" for i in range(n)]
    lw = max(len(x) for x in labs)
    w = [max(len(f"[,{j + 1}]"), max(len(x) for x in col)) for j, col in enumerate(cols)]
    lines = [" " * lw + "".join(" " + f"[,{j + 1}]".rjust(wj) for j, wj in enumerate(w))]
    lines += [labs[i].rjust(lw) + "".join(" " + col[i].rjust(wj) for col, wj in zip(cols, w))
              for i in range(n)]
    why = "the printed matrix has no dimnames: no column names and no units anywhere"
    return _done(lines, error_truth("creep", "columns=", why=why))


@round57("h5dump_h5py_step_datasets_units_attributes.txt",
         "h5dump (HDF5 1.10, Debian hdf5-tools) of an h5py file ('h5dump step.h5 > "
         "step.txt'): datasets 'time', 'drive' and 'sensor' under /run4, each with a "
         "'units' string attribute ('s', 'V', 'm'); doubles printed as '%g', six digits)",
         "HDF5 DDL: GROUP/DATASET blocks, ATTRIBUTE \"units\", DATA { (0): v, v, ... "
         "wrapped with indices }. Choose: each dataset a column by its name, the units "
         "attribute its unit")
def r57_h5dump(rng):
    """h5dump's DDL output; checked against h5dump on a file h5py 3.16 wrote."""
    c = creep(rng, 200)
    out = ['HDF5 "step.h5" {', 'GROUP "/" {', '   GROUP "run4" {']
    for name, values, unit in (("drive", c.u, "V"), ("sensor", c.y, "m"),
                               ("time", c.t, "s")):
        out += [f'      DATASET "{name}" {{', "         DATATYPE  H5T_IEEE_F64LE",
                f"         DATASPACE  SIMPLE {{ ( {len(values)} ) / ( {len(values)} ) }}",
                "         DATA {"]
        out += _h5_data(values, "         ")
        out += ["         }", '         ATTRIBUTE "units" {',
                "            DATATYPE  H5T_STRING {", "               STRSIZE H5T_VARIABLE;",
                "               STRPAD H5T_STR_NULLTERM;", "               CSET H5T_CSET_UTF8;",
                "               CTYPE H5T_C_S1;", "            }",
                "            DATASPACE  SCALAR", "            DATA {",
                f'            (0): "{unit}"', "            }", "         }", "      }"]
    return _done(out + ["   }", "}", "}"], creep_truth(c, digits=6))


def _h5_data(values, indent):
    """h5dump's DATA lines: '(i): v, v, ...' wrapped to lines of at most 77 characters,
    each value as C's '%g' (six significant digits, h5dump's default for a double)."""
    cells = [f"{float(v):g}" for v in values]
    lines, cur, start = [], "", 0
    for i, cell in enumerate(cells):
        piece = cell + ("," if i < len(cells) - 1 else "")
        head = f"{indent}({start}): "
        if cur and len(head) + len(cur) + 1 + len(piece) > 77:
            lines.append(head + cur)
            cur, start = piece, i
        else:
            cur = f"{cur} {piece}" if cur else piece
    lines.append(f"{indent}({start}): {cur}")
    return lines


@round57("tabulate_github_step_um_notebook.md",
         "a Jupyter notebook cell (print(tabulate(rows, headers=['time (s)', 'drive (V)', "
         "'displacement (um)'], tablefmt='github', floatfmt='.6f'))) copied into a "
         "Markdown file)",
         "'| name |' and '|-----|' rule, no alignment colons. Choose: 'um' is µm")
def r57_tabulate_github(rng):
    """tabulate's 'github' format; checked against tabulate 0.10.0."""
    c = creep(rng, 200)
    rows = _rows(_f(c.t, ".6f"), _f(c.u, ".6f"), _f(c.y * 1e6, ".6f"))
    lines = _tabulate(["time (s)", "drive (V)", "displacement (um)"], rows, "github",
                      [1, 1, 1])
    return _done(["### Z step 2 (open loop)", ""] + lines, creep_truth(c, digits=6))


# ===================================================================== thermal tunes
@round57("astropy_ascii_aastex_deluxetable_psd_units.tex",
         "astropy 8.0 (Table.write('psd.tex', format='ascii.aastex') of 'freq' (Hz) and "
         "'psd' (m2 / Hz): a deluxetable with \\colhead units)",
         "'\\tablehead{\\colhead{freq} & \\colhead{psd}\\\\ \\colhead{$\\mathrm{Hz}$} & "
         "\\colhead{$\\mathrm{m^{2}\\,Hz^{-1}}$}}', '\\startdata'. Choose: the LaTeX "
         "units (m^2 Hz^-1 is m^2/Hz)")
def r57_aastex(rng):
    """astropy's ascii.aastex; checked against astropy 8.0.3."""
    th = thermal(rng)
    rows = [" & ".join(r) for r in zip(_f(th.freq, ".3f"), _f(th.psd_m, ".5e"))]
    lines = ["\\begin{deluxetable}{cc}",
             "\\tablehead{\\colhead{freq} & \\colhead{psd}\\\\ \\colhead{$\\mathrm{Hz}$} & "
             "\\colhead{$\\mathrm{m^{2}\\,Hz^{-1}}$}}", "\\startdata"]
    lines += [r + " \\\\" for r in rows[:-1]] + [rows[-1]]
    return _done(lines + ["\\enddata", "\\end{deluxetable}"],
                 thermal_truth(th, unit="m^2/Hz", digits=6, k=False, invols=False,
                               temperature=False))


@round57("sqlite3_mode_table_psd_m2_per_hz.txt",
         "sqlite3 shell 3.40 ('.mode table', '.once psd.txt', 'SELECT freq_hz, "
         "psd_m2_per_hz FROM thermal ORDER BY freq_hz;')",
         "'+---+' box, names centred, cells left-aligned. Choose: '_m2_per_hz' is m^2/Hz")
def r57_sqlite_table(rng):
    """The sqlite3 shell's table mode; checked against sqlite3 3.40.1."""
    th = thermal(rng)
    names = ["freq_hz", "psd_m2_per_hz"]
    psd = [f"{float(f'{v:.6g}'):.15g}" for v in th.psd_m]
    rows = _rows(_sq(th.freq, 3), psd)
    lines = _box(names, rows, (("+", "-", "+", "+"), ("+", "-", "+", "+"),
                               ("+", "-", "+", "+"), "|"), [0, 0], centre_head=True)
    return _done(lines, thermal_truth(th, unit="m^2/Hz", digits=6, k=False, invols=False,
                                      temperature=False))


@round57("tabulate_fancy_grid_psd_khz_v2hz.txt",
         "lab Python (print(tabulate(rows, headers=['f (kHz)', 'PSD (V²/Hz)'], "
         "tablefmt='fancy_grid', floatfmt=('.5f', '.5e'))) redirected to a UTF-8 file)",
         "double-line box '╒═╤═╕', '├─┼─┤' between rows. Choose: kHz; V²/Hz")
def r57_fancy_grid(rng):
    """tabulate's 'fancy_grid' format; checked against tabulate 0.10.0."""
    th = thermal(rng, n=140)
    rows = _rows(_f(th.freq / 1e3, ".5f"), _f(th.psd_m / th.invols ** 2, ".5e"))
    lines = _tabulate(["f (kHz)", "PSD (V\u00b2/Hz)"], rows, "fancy_grid", [1, 1])
    return _done(lines, thermal_truth(th, unit="V^2/Hz", digits=6, k=False, invols=False,
                                      temperature=False))


@round57("texttable_header_deco_psd_m2hz.txt",
         "lab Python (texttable 1.7: Texttable() with set_deco(Texttable.HEADER), "
         "set_cols_dtype(['t', 't']), header(['frequency (Hz)', 'PSD (m^2/Hz)']); draw() "
         "written to a file)",
         "names, a '=' rule, then rows with no borders, cells left-aligned with "
         "trailing spaces. Choose: m^2/Hz")
def r57_texttable_header(rng):
    """texttable's HEADER decoration; checked against texttable 1.7.5."""
    th = thermal(rng)
    names = ["frequency (Hz)", "PSD (m^2/Hz)"]
    rows = _rows(_f(th.freq, ".4f"), _f(th.psd_m, ".6e"))
    w = [max(len(x[i]) for x in [names] + rows) for i in range(2)]

    def line(r):
        return "   ".join(x.ljust(wi) for x, wi in zip(r, w))

    out = [line(names), "=" * (sum(w) + 3 * (len(w) - 1))] + [line(r) for r in rows]
    return _done(out, thermal_truth(th, unit="m^2/Hz", digits=6, k=False, invols=False,
                                    temperature=False))


@round57("excel365_is_is_csv_cp1252_thermal_icelandic_names.csv",
         "Microsoft Excel 365 (Icelandic (Iceland) regional format, 'File > Save As > CSV "
         "(Comma delimited)': cp1252, ';' lists, ',' decimals; Icelandic column names "
         "with the units in parentheses and a title row)",
         "'Tíðni (Hz);Aflþéttleiki (m^2/Hz)', '1,34128E-27'. Choose: the decimal comma; "
         "the units in parentheses; the title row")
def r57_excel_is(rng):
    """Reconstructed: Windows' is-IS locale has ',' decimals and ';' as the list
    separator, and Excel's CSV is saved in the ANSI code page (1252); the title row is
    padded with the separator to the sheet's two used columns."""
    th = thermal(rng)
    lines = ["Varmasu\u00f0 nema 3 (thermal tune) 24.12.2026;",
             "T\u00ed\u00f0ni (Hz);Afl\u00fe\u00e9ttleiki (m^2/Hz)"]
    lines += [f"{a};{b}".replace(".", ",")
              for a, b in zip(_f(th.freq, ".4f"), _f(th.psd_m, ".5E"))]
    return _done(lines, thermal_truth(th, unit="m^2/Hz", digits=5, k=False, invols=False,
                                      temperature=False),
                 encoding="cp1252", newline="\r\n")


@round57("pandas_styler_to_string_comma_psd_index.txt",
         "pandas 3.1 (df.style.format('{:.6e}', subset=['PSD (V^2/Hz)']).format("
         "'{:.3f}', subset=['frequency (Hz)']).to_string('psd.txt', delimiter=','): the "
         "index kept, its header cell empty)",
         "',frequency (Hz),PSD (V^2/Hz)', rows '0,8232.091,1.234e-10'. Choose: the "
         "unnamed first column is the index, not data")
def r57_styler_string(rng):
    """pandas' Styler.to_string; checked against pandas 3.1.2."""
    th = thermal(rng)
    lines = [",frequency (Hz),PSD (V^2/Hz)"]
    lines += [f"{i},{a},{b}" for i, (a, b) in enumerate(
        zip(_f(th.freq, ".3f"), _f(th.psd_m / th.invols ** 2, ".6e")))]
    return _done(lines, thermal_truth(th, unit="V^2/Hz", digits=6, k=False, invols=False,
                                      temperature=False))


@round57("rich_table_asd_fm_rthz_title_caption.txt",
         "lab Python (rich 15: Table(title='thermal tune, tip C', caption='Welch, 64 "
         "averages') with 'Frequency (Hz)' and 'ASD (fm/√Hz)' columns justified right; "
         "Console(record=True).save_text())",
         "the box with the title above and the caption below. Choose: an ASD in fm/√Hz, "
         "squared to m^2/Hz")
def r57_rich_asd(rng):
    """rich's Table with a caption; checked against rich 15.0.0."""
    th = thermal(rng)
    # '[fm/...]' in a header would be read by rich as a markup tag and dropped
    names = ["Frequency (Hz)", "ASD (fm/\u221aHz)"]
    rows = _rows(_f(th.freq, ".3f"), _f(np.sqrt(th.psd_m) * 1e15, ".4f"))
    box = _box(names, rows, (("┏", "━", "┳", "┓"), ("┡", "━", "╇", "┩"),
                             ("└", "─", "┴", "┘"), "│"), [1, 1])
    box[1] = box[1].replace("│", "┃")
    wide = len(box[0])
    lines = [_centre("thermal tune, tip C", wide)] + box + [_centre("Welch, 64 averages", wide)]
    return _done(lines, thermal_truth(th, unit="m^2/Hz", digits=5, k=False, invols=False,
                                      temperature=False))


# ===================================================================== writing
make_round57 = round_maker(57, ROUND57, OUT)

if __name__ == "__main__":
    run_round(make_round57, OUT)
