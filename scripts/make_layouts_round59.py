"""Write tests/data/layouts_round59/: the fifty-ninth held-out round of issue 14's measure.

    python scripts/make_layouts_round59.py [OUTDIR]    (default tests/data/layouts_round59)

Several records in one file, as AFM labs make them, in tools and options round 54 did not
use: shell joins (``head``/``tail -q``, ``tail -n +1``, cmd's ``copy`` in ASCII mode with
its trailing Ctrl-Z, ``type`` of several files, csvkit's ``csvstack -g``, ``awk 'NR==1 ||
FNR>1'``), PowerShell's ``Format-Table | Out-File -Append`` (UTF-16) and ``Tee-Object
-Append``, terminal captures (util-linux ``script -a``, Tera Term and minicom logs),
lab scripts' loops (csv.DictWriter's header per open, pandas into an open handle and
``concat(keys=...)``, R's ``write.table`` to a connection, ``sink`` with ``write.csv``,
``write.table(append = TRUE)`` after ``cat``, MATLAB ``writetable`` 'WriteMode' 'append',
Octave ``save -append -ascii``, a C program's gnuplot data sets, numpy footers per
tune), LabVIEW's Write To Spreadsheet File with append and transpose, and spreadsheets
pasted below (Excel Unicode Text, Excel for Mac 'CSV (Macintosh)', Excel CSV with each
tune's constants, Google Sheets TSV).  Seven of each kind; two refusals by truth (an
SR865 capture of R only; a stage controller's log with no time and no sample rate).

Written BEFORE any reader saw them and measured later on the tree the readers are left
in.  Every writer is "reconstructed" from the tools' documented behaviour (cited beside
each): time did not allow checking any of them against a real file.  No code was copied.

Truth follows docs/io.md's conventions: several blocks of the same columns whose
frequency or time starts again are records and the FIRST is read (a warning names the
others); a record column (``sweep``) numbering several records gives the first record's
rows; several force curves in one file are read as the first curve, with that curve's
own header items, and ``read_force_curves`` returns every one (the truth's ``curves``);
z is the extension in time order (a height that falls on approach negated); constants
stated per record are the first record's; a file truly lacking a role is a DataError
naming it.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from make_layouts import (Made, creep, creep_truth, db_of, degrees_of, e,  # noqa: E402
                          error_truth, force_curve, force_truth, frf, frf_truth, g,
                          layout, printed_table, r15, round_maker, run_round, table,
                          thermal, thermal_truth, tune, with_constants)

OUT = Path(__file__).resolve().parents[1] / "tests" / "data" / "layouts_round59"
ROUND59: dict[str, tuple] = {}
R59 = {"heldout_round": 59}


def round59(name, family, note):
    """Register ``fn(rng) -> Made`` as the writer of round-59 file ``name``."""
    return layout(name, family, note, registry=ROUND59)


def _done(lines, truth, **kw):
    """A Made from the file's lines and a truth record of this round."""
    return Made("\n".join(lines) + "\n", {**truth, **R59}, **kw)


def _curves(rng, n, points=40):
    """``n`` force curves of one set-point series."""
    return [force_curve(rng, points, points) for _ in range(n)]


def _several(truth, curves):
    """The first curve is read; ``read_force_curves`` returns ``curves`` of them."""
    truth["curves"] = curves
    return truth


def _half(f):
    """Every other point of a tune (keeps the files small)."""
    return type(f)(f.freq[::2], f.h[::2])


# ===================================================================== force curves
@round59("bash_head_n1_tail_q_n2_join_segment_label_curves.csv",
         "bash ('head -n 1 fc_01.csv > fcs.csv; tail -q -n +2 fc_*.csv >> fcs.csv' of "
         "three csv.writer curve files 'segment,z_nm,deflection_nm': the names once, "
         "the three curves' rows one after another, no line between)",
         "one block; the labels start again at each curve's approach. Choose: the first "
         "curve; no constants")
def r59_head_tail(rng):
    """head -n 1 prints the first line, tail -n +2 from the second line on and -q leaves
    out the '==> name <==' headers (GNU coreutils' manual); Python's csv.writer writes
    floats by repr.  Reconstructed."""
    cs = _curves(rng, 3)
    lines = ["segment,z_nm,deflection_nm"]
    for c in cs:
        lines += [f"approach,{float(z * 1e9)!r},{float(d * 1e9)!r}" for z, d in zip(c.z_a, c.d_a)]
        lines += [f"retract,{float(z * 1e9)!r},{float(d * 1e9)!r}" for z, d in zip(c.z_r, c.d_r)]
    truth = force_truth(cs[0], "m", k=False, invols=False, digits=12)
    return _done(lines, _several(truth, 3))


@round59("labview_write_to_spreadsheet_file_append_transposed_curves.txt",
         "NI LabVIEW 2020 lab VI (the names line once by 'Write to Text File', then per "
         "set-point 'Write To Spreadsheet File.vi' with append to file? TRUE and "
         "transpose? TRUE of the 4 x N array [z ext; defl ext; z ret; defl ret], format "
         "'%.6e', tab; no line between curves)",
         "'Z extend (um)\\tDefl extend (V)\\tZ retract (um)\\tDefl retract (V)' once, then "
         "three curves' rows; z extend starts again at each curve. Choose: the first "
         "curve; no constants, so the deflection in V")
def r59_labview_append(rng):
    """Write To Spreadsheet File.vi's documented inputs (format, append to file?,
    transpose?, delimiter tab by default) and its EOL per row; the VI is
    reconstructed."""
    cs = _curves(rng, 3)
    lines = ["Z extend (um)\tDefl extend (V)\tZ retract (um)\tDefl retract (V)"]
    for c in cs:
        lines += table([c.z_a * 1e6, c.d_a / c.invols, c.z_r * 1e6, c.d_r / c.invols],
                       fmt=lambda x: f"{x:.6e}")
    truth = force_truth(cs[0], "V", k=False, invols=False, digits=6)
    return _done(lines, _several(truth, 3), newline="\r\n")


def _ps_number(x):
    """A double as Windows PowerShell 5.1 formats it: 15 significant digits, .NET's
    'E-05' exponent."""
    s = f"{float(x):.15g}"
    return s.replace("e", "E")


def _format_table(names, rows, numeric):
    """Format-Table -AutoSize: a blank line, the names, dashes under each, the rows;
    numbers right-aligned, text left; one space between columns; two blank lines after."""
    widths = [max(len(n), *(len(r[i]) for r in rows)) for i, n in enumerate(names)]

    def line(cells, dashes=False):
        out = []
        for i, (cell, w) in enumerate(zip(cells, widths)):
            out.append(cell.rjust(w) if numeric[i] else cell.ljust(w))
        return " ".join(out).rstrip()

    return ([""] + [line(names), line(["-" * len(n) for n in names])]
            + [line(r) for r in rows] + ["", ""])


@round59("powershell51_format_table_out_file_append_utf16_curves.txt",
         "Windows PowerShell 5.1 (a set-point loop: \"Curve $i (setpoint $sp nN)\" | "
         "Out-File fc.txt -Append, then $pts | Format-Table -AutoSize | Out-File fc.txt "
         "-Append of [pscustomobject] rows Segment, 'Z (nm)', 'Deflection (nm)'; Out-File's "
         "default Unicode: UTF-16 LE with a BOM, CRLF)",
         "per curve a title line, a blank line, the names, dashes, the rows, two blank "
         "lines. Choose: the first curve; no constants")
def r59_format_table(rng):
    """Out-File writes 'Unicode' (UTF-16 LE) by default in Windows PowerShell 5.1 and
    the formatted table as the console shows it (about_Format.ps1xml; Format-Table's
    -AutoSize); doubles by ToString() (15 digits).  Reconstructed."""
    cs = _curves(rng, 3, 30)
    lines = []
    for i, (c, sp) in enumerate(zip(cs, (0.5, 1, 2)), 1):
        rows = [["approach", _ps_number(z * 1e9), _ps_number(d * 1e9)]
                for z, d in zip(c.z_a, c.d_a)]
        rows += [["retract", _ps_number(z * 1e9), _ps_number(d * 1e9)]
                 for z, d in zip(c.z_r, c.d_r)]
        lines += [f"Curve {i} (setpoint {sp} nN)"]
        lines += _format_table(["Segment", "Z (nm)", "Deflection (nm)"], rows,
                               [False, True, True])
    truth = force_truth(cs[0], "m", k=False, invols=False, digits=12)
    return _done(lines[:-1], _several(truth, 3), encoding="utf-16", newline="\r\n")


@round59("cmd_copy_ascii_plus_three_jpk_dp_text_exports_ctrl_z.txt",
         "Windows cmd ('copy fc1.txt+fc2.txt+fc3.txt fcs.txt': without /b copy joins in "
         "ASCII mode and ends the file with a Ctrl-Z, 0x1A) of three JPK Data Processing "
         "'Export > Text' curves, each its '# segment: extend' and 'retract' blocks with "
         "its own springConstant and sensitivity)",
         "six '# segment:' blocks; a second extend after a retract starts the next curve; "
         "a lone 0x1A at the end. Choose: the first curve with its own constants; the "
         "height falls on approach, so negated")
def r59_copy_ascii_jpk(rng):
    """cmd's COPY: several sources joined with '+', /A (the default when joining) adds
    an end-of-file character (Microsoft's 'copy' reference); the JPK text export as the
    corpus' jpk_dp_text_export families.  Reconstructed."""
    cs = _curves(rng, 3, 40)
    h0 = 4e-6
    lines = []
    for c in cs:
        lines += ["# xPosition: 0.0", "# yPosition: 0.0", "#"]
        for idx, (label, z, d) in enumerate((("extend", c.z_a, c.d_a),
                                             ("retract", c.z_r, c.d_r))):
            lines += ["# index: 0", f"# segmentIndex: {idx}", f"# segment: {label}",
                      f"# springConstant: {g(c.k, 8)}", f"# sensitivity: {g(c.invols, 8)}",
                      "# columns: height vDeflection",
                      '# fancyNames: "Height" "Vertical Deflection"', "# units: m V"]
            lines += table([h0 - z, d / c.invols], fmt=lambda x: g(x, 10), sep=" ") + [""]
    truth = force_truth(cs[0], "V", z_offset=-h0, digits=9)
    truth["constants_rtol"] = 1e-6
    # COPY's end-of-file mark follows the last line's newline, no newline after it
    return Made("\n".join(lines) + "\x1a", {**_several(truth, 3), **R59})


@round59("python_csv_dictwriter_writeheader_each_open_curve_column.csv",
         "lab Python (a set-point loop opening fcs.csv with 'a' and calling "
         "csv.DictWriter(f, fieldnames=['curve', 'setpoint_nN', 'segment', 'z_um', "
         "'force_nN']).writeheader() every time, so the names again above each curve)",
         "three blocks under the same names, a curve column 1-3. Choose: the first "
         "curve; the force in nN is the signal (N); no constants")
def r59_dictwriter(rng):
    """csv.DictWriter.writeheader writes the fieldnames row each time it is called
    (Python's csv documentation); floats by repr.  Reconstructed loop."""
    cs = _curves(rng, 3)
    names = "curve,setpoint_nN,segment,z_um,force_nN"
    lines = []
    for i, (c, sp) in enumerate(zip(cs, (0.5, 1.0, 2.0)), 1):
        lines += [names]
        lines += [f"{i},{sp},approach,{float(z * 1e6)!r},{float(d * c.k * 1e9)!r}"
                  for z, d in zip(c.z_a, c.d_a)]
        lines += [f"{i},{sp},retract,{float(z * 1e6)!r},{float(d * c.k * 1e9)!r}"
                  for z, d in zip(c.z_r, c.d_r)]
    truth = force_truth(cs[0], "N", k=False, invols=False, digits=12)
    return _done(lines, _several(truth, 3), newline="\r\n")


@round59("r_write_table_connection_writelines_banner_direction_curves.txt",
         "R 4.4 (con <- file('fcs.txt', 'w'); per curve writeLines(sprintf('# curve %d: "
         "setpoint %g nN, k = %g N/m', ...), con), write.table(fc, con, sep = '\\t', quote "
         "= FALSE, row.names = FALSE), writeLines('', con); close(con): to an open "
         "connection write.table writes the names each call and warns nothing)",
         "'direction\\tz_nm\\tdefl_nm' under each '# curve n' line, labels approach/"
         "retract; each curve its own k (cantilevers changed). Choose: the first curve "
         "and the first banner's k")
def r59_r_connection(rng):
    """write.table to a connection (R's documentation: append is ignored for an open
    connection, col.names written each call); 15 significant digits (r15).
    Reconstructed."""
    cs = _curves(rng, 3)
    lines = []
    ks = [float(g(c.k, 4)) for c in cs]
    for i, (c, k, sp) in enumerate(zip(cs, ks, (0.5, 1, 2)), 1):
        lines += [f"# curve {i}: setpoint {sp} nN, k = {g(k, 4)} N/m",
                  "direction\tz_nm\tdefl_nm"]
        lines += [f"approach\t{r15(z * 1e9)}\t{r15(d * 1e9)}" for z, d in zip(c.z_a, c.d_a)]
        lines += [f"retract\t{r15(z * 1e9)}\t{r15(d * 1e9)}" for z, d in zip(c.z_r, c.d_r)]
        lines += [""]
    truth = force_truth(cs[0], "m", invols=False, digits=12)
    return _done(lines[:-1], _several(with_constants(truth, spring_constant=ks[0]), 3))


@round59("google_sheets_download_tsv_three_curves_pasted_below_titles.tsv",
         "Google Sheets (three curves pasted one below the other on one sheet, 'File > "
         "Download > Tab-separated values (.tsv)': a title row, the names, the rows, an "
         "empty row as tabs only; UTF-8, CRLF)",
         "'Curve 2 - setpoint 1 nN' titles over 'Z approach (nm)\\tDeflection approach "
         "(nm)\\tZ retract (nm)\\tDeflection retract (nm)'. Choose: the first curve (z "
         "starts again in each block); no constants")
def r59_gsheets_below(rng):
    """Google Sheets' TSV download writes the sheet's used range, so empty cells as
    empty fields, and numbers as displayed (reconstructed)."""
    cs = _curves(rng, 3)
    lines = []
    for i, (c, sp) in enumerate(zip(cs, ("0.5", "1", "2")), 1):
        lines += [f"Curve {i} - setpoint {sp} nN\t\t\t",
                  "Z approach (nm)\tDeflection approach (nm)\tZ retract (nm)\t"
                  "Deflection retract (nm)"]
        lines += printed_table([c.z_a * 1e9, c.d_a * 1e9, c.z_r * 1e9, c.d_r * 1e9], d=8)
        lines += ["\t\t\t"]
    truth = force_truth(cs[0], "m", k=False, invols=False, digits=7)
    return _done(lines[:-1], _several(truth, 3), newline="\r\n")


# ===================================================================== frequency responses
@round59("csvkit_csvstack_group_column_sweep_bode_exports.csv",
         "csvkit 2.0 ('csvstack -n sweep -g 1,2,3 bode_k05.csv bode_k1.csv bode_k2.csv > "
         "bode.csv' of one Bode sweep per contact stiffness: the names once, a first "
         "column 'sweep' holding each file's group)",
         "'sweep,Frequency (Hz),Gain (dB),Phase (deg)'. Choose: the first record of the "
         "sweep column; dB and degrees")
def r59_csvstack(rng):
    """csvstack's -g (a comma-separated grouping value per file, added as a new first
    column) and -n (its name) options, checked against csvkit 2.0's man page; the
    numbers written as the files held them (reconstructed)."""
    fs = [frf(rng, 60, f_lo=200.0, f_hi=50e3) for _ in range(3)]
    lines = ["sweep,Frequency (Hz),Gain (dB),Phase (deg)"]
    for i, f in enumerate(fs, 1):
        lines += [f"{i},{g(a, 10)},{g(b, 10)},{g(c, 10)}"
                  for a, b, c in zip(f.freq, db_of(f.h), degrees_of(f.h))]
    return _done(lines, frf_truth(fs[0], digits=9))


@round59("c_program_printf_gnuplot_data_sets_per_stiffness.dat",
         "a lab C sweep program (per contact stiffness printf of '# sweep %d: k_contact "
         "= %.2f N/m' and '# f_Hz re_m_per_V im_m_per_V', the rows as '%.9e %.9e %.9e', "
         "then two empty lines so gnuplot's 'index' picks each sweep)",
         "three data sets split by two blank lines. Choose: the first (the frequency "
         "starts again); the suffixes name the units, m/V")
def r59_c_gnuplot(rng):
    """gnuplot's data-file convention (two blank lines separate data sets addressed by
    'index', one blank line a block: gnuplot 5.4's 'plot datafile index'); C's %e.
    Reconstructed."""
    fs = [frf(rng, 60, f_lo=100.0, f_hi=30e3) for _ in range(3)]
    lines = []
    for i, (f, kc) in enumerate(zip(fs, (0.5, 1.0, 2.0))):
        h = f.h * 1e-7
        lines += [f"# sweep {i}: k_contact = {kc:.2f} N/m", "# f_Hz re_m_per_V im_m_per_V"]
        lines += [f"{a:.9e} {b:.9e} {c:.9e}" for a, b, c in zip(f.freq, h.real, h.imag)]
        lines += ["", ""]
    f0 = fs[0]
    return _done(lines[:-2], frf_truth(type(f0)(f0.freq, f0.h * 1e-7), digits=9))


@round59("matlab_writetable_writemode_append_names_once_stiffness_column.txt",
         "MATLAB R2024a (a loop over contact stiffnesses: writetable(T, 'frf.txt', "
         "'Delimiter', '\\t', 'WriteMode', 'append') of T = table(k, f, mag, ph, "
         "'VariableNames', {'Stiffness_N_per_m', 'Frequency_Hz', 'Magnitude_dB', "
         "'Phase_deg'}): appending writes no names, so one names row)",
         "one block; the frequency starts again with each stiffness. Choose: the first "
         "sweep; the stiffness column holds one value per sweep and is no signal")
def r59_writetable_append(rng):
    """writetable's 'WriteMode','append' (R2020a on, MATLAB Answers 1691670); that the
    variable names are written only when the file is created is from memory of MATLAB's
    reference, not checked; 15 significant digits (reconstructed)."""
    fs = [frf(rng, 55, f_lo=100.0, f_hi=20e3) for _ in range(3)]
    lines = ["Stiffness_N_per_m\tFrequency_Hz\tMagnitude_dB\tPhase_deg"]
    for f, kc in zip(fs, (0.5, 1, 2)):
        lines += [f"{kc}\t{g(a, 15)}\t{g(b, 15)}\t{g(c, 15)}"
                  for a, b, c in zip(f.freq, db_of(f.h), degrees_of(f.h))]
    return _done(lines, frf_truth(fs[0], digits=12), newline="\r\n")


@round59("excel365_unicode_text_sweeps_pasted_below_utf16.txt",
         "Microsoft Excel 365 (three tunes' sheets pasted one below the other, 'Save As > "
         "Unicode Text (*.txt)': UTF-16 LE with a BOM, tab, CRLF; a title row and an "
         "empty row of tabs between the blocks)",
         "'Tune 2 (drive 0.2 V)' over 'Frequency (kHz)\\tAmplitude (nm/V)\\tPhase (deg)'. "
         "Choose: the first tune (the frequency starts again); kHz and nm/V")
def r59_excel_unicode(rng):
    """Excel's Unicode Text format (Microsoft's 'File formats that are supported in
    Excel': UTF-16 LE, tab-separated), cells as displayed; reconstructed."""
    fs = [_half(_half(tune(rng, 40e3, 160e3))) for _ in range(3)]
    lines = []
    for i, (f, dv) in enumerate(zip(fs, ("0.1", "0.2", "0.4")), 1):
        lines += [f"Tune {i} (drive {dv} V)\t\t", "Frequency (kHz)\tAmplitude (nm/V)\tPhase (deg)"]
        lines += printed_table([f.freq / 1e3, np.abs(f.h), degrees_of(f.h)], d=10)
        lines += ["\t\t"]
    f0 = fs[0]
    return _done(lines[:-1], frf_truth(type(f0)(f0.freq, f0.h * 1e-9), digits=9),
                 encoding="utf-16", newline="\r\n")


@round59("powershell7_tee_object_append_bode_script_runs.txt",
         "PowerShell 7.4 ('python bode.py --kc 0.5 | Tee-Object -FilePath bode.txt "
         "-Append', once per contact stiffness: UTF-8 without a BOM, CRLF; the script "
         "prints a '== sweep kc=0.5 N/m  2026-12-25T10:21:37 ==' banner, a names line and "
         "fixed-width rows)",
         "'freq [Hz]  |H| [dB]  phase [deg]' under each banner. Choose: the first run; "
         "the banners are no data")
def r59_tee_object(rng):
    """Tee-Object's -Append (PowerShell 7's reference; PowerShell 7 writes UTF-8 without
    a BOM by default); Python's f-strings of the script.  Reconstructed."""
    fs = [frf(rng, 60, f_lo=500.0, f_hi=100e3) for _ in range(3)]
    lines = []
    for i, (f, kc) in enumerate(zip(fs, (0.5, 1.0, 2.0))):
        lines += [f"== sweep kc={kc} N/m  2026-12-25T10:{21 + 2 * i}:37 ==",
                  f"{'freq [Hz]':>14}  {'|H| [dB]':>12}  {'phase [deg]':>12}"]
        lines += [f"{a:14.4f}  {b:12.6f}  {c:12.5f}"
                  for a, b, c in zip(f.freq, db_of(f.h), degrees_of(f.h))]
    f0 = fs[0]
    f0 = type(f0)(np.round(f0.freq, 4), f0.h)
    return _done(lines, frf_truth(f0, digits=6), newline="\r\n")


@round59("awk_nr1_fnr_gt1_header_once_sr865_scans_r_only_refusal.csv",
         "awk (\"awk 'NR==1 || FNR>1' scan_*.csv > scans.csv\" of three SR865 frequency "
         "scans saved to USB with only R recorded: 'Frequency (Hz),R (V)' once, the "
         "scans one after another)",
         "Refusal by truth: R only, no phase (Theta) in any scan")
def r59_awk_r_only(rng):
    """POSIX awk's NR and FNR (the first file's names line kept, the others' skipped);
    the SR865 scan file reconstructed after its manual's data capture."""
    fs = [frf(rng, 60, f_lo=1e3, f_hi=100e3) for _ in range(3)]
    lines = ["Frequency (Hz),R (V)"]
    for f in fs:
        lines += printed_table([f.freq, np.abs(f.h)], sep=",", fn=lambda x: e(x, 7))
    why = "the scans recorded R only: no phase (Theta) or quadrature column anywhere"
    return _done(lines, error_truth("frf", "phase", why=why))


@round59("r_sink_append_write_csv_row_names_per_sweep.txt",
         "R 4.4 (a loop over set-points: sink('sweeps.txt', append = TRUE); cat('# "
         "sweep', i, 'setpoint', sp, 'nN\\n'); write.csv(frf); sink(): write.csv to "
         "stdout, so each sweep its quoted names row with an empty first name and the "
         "quoted row names \"1\", \"2\", ...)",
         "'\"\",\"freq_Hz\",\"re_m_per_V\",\"im_m_per_V\"' three times. Choose: the first "
         "sweep; the row names are no column")
def r59_r_sink_write_csv(rng):
    """write.csv's defaults (row.names = TRUE, quoted names and row names, 15 digits)
    and sink's append (R's documentation).  Reconstructed loop."""
    fs = [frf(rng, 55, f_lo=200.0, f_hi=40e3) for _ in range(3)]
    lines = []
    for i, (f, sp) in enumerate(zip(fs, (0.5, 1, 2)), 1):
        h = f.h * 1e-7
        lines += [f"# sweep {i} setpoint {sp} nN", '"","freq_Hz","re_m_per_V","im_m_per_V"']
        lines += [f'"{j + 1}",{r15(a)},{r15(b)},{r15(c)}'
                  for j, (a, b, c) in enumerate(zip(f.freq, h.real, h.imag))]
    f0 = fs[0]
    return _done(lines, frf_truth(type(f0)(f0.freq, f0.h * 1e-7), digits=12))


# ===================================================================== creep steps
def _steps(rng, n=3, points=80):
    """Creep steps of several sizes: each record its own amplitude."""
    return [creep(rng, points) for _ in range(n)]


@round59("labview_write_to_text_file_append_timestamp_banner_steps.txt",
         "NI LabVIEW 2021 lab VI (per step size: 'Format Into String' of 'Step %.1f V  "
         "%<%I:%M:%S%3u %p %m/%d/%Y>T' and the names, then 'Array To Spreadsheet String' "
         "with '%.6e', all by 'Write to Text File' with the file position at the end; "
         "EOL CRLF)",
         "'Step 2.0 V  10:21:37.512 AM 12/25/2026' over 'Time (s)\\tCommand (V)\\t"
         "Displacement (um)'. Choose: the first step (the time starts again)")
def r59_labview_text(rng):
    """Format Into String's time-stamp codes (%I %M %S %3u %p, LabVIEW's help) and
    Array To Spreadsheet String's format; the VI is reconstructed."""
    cs = _steps(rng)
    lines = []
    for i, c in enumerate(cs):
        lines += [f"Step {c.u.max():.1f} V  10:{21 + i}:37.{512 + i} AM 12/25/2026",
                  "Time (s)\tCommand (V)\tDisplacement (um)"]
        lines += table([c.t, c.u, c.y * 1e6], fmt=lambda x: f"{x:.6e}")
    return _done(lines, creep_truth(cs[0], digits=6), newline="\r\n")


def _octave_ascii(cols):
    """Octave's save -ascii: each value as ' %.8e' (a leading space), one row a line."""
    return ["".join(f" {x:.8e}" for x in row) for row in zip(*cols)]


@round59("octave9_save_append_ascii_after_fprintf_step_headers.txt",
         "GNU Octave 9 (per step size: fid = fopen('steps.txt', 'a'); fprintf(fid, '%% "
         "step %d: %g V\\n%% t_s u_V y_um\\n'); fclose(fid); save('-append', '-ascii', "
         "'steps.txt', 'M') of M = [t u y]: ' %.8e' cells with a leading space)",
         "'% step 1: 2 V', '% t_s u_V y_um' above each block. Choose: the first step; the "
         "suffixes name the units")
def r59_octave_save_append(rng):
    """Octave's save options -append and -ascii (Octave's manual, 'Simple File I/O');
    the '%' header lines by fprintf.  Reconstructed."""
    cs = _steps(rng)
    lines = []
    for i, c in enumerate(cs, 1):
        lines += [f"% step {i}: {g(c.u.max(), 3)} V", "% t_s u_V y_um"]
        lines += _octave_ascii([c.t, c.u, c.y * 1e6])
    return _done(lines, creep_truth(cs[0], digits=9))


@round59("teraterm5_log_append_stage_controller_step_runs_ms_mv_nm.log",
         "Tera Term 5 ('File > Log...' with 'Append' ticked and no timestamp, three "
         "step runs of a lab's piezo stage controller on a serial port: each run's 'STEP "
         "n AMP=... mV' line, 't_ms,u_mV,y_nm' and the rows, 'DONE' at the end; CRLF)",
         "Choose: the first run (the time starts again); ms, mV and nm")
def r59_teraterm(rng):
    """Tera Term's log of the received text (its help: Log dialog, Append option); the
    controller's firmware output is reconstructed."""
    cs = _steps(rng)
    lines = []
    for i, c in enumerate(cs, 1):
        lines += [f"STEP {i} AMP={c.u.max() * 1e3:.0f} mV", "t_ms,u_mV,y_nm"]
        lines += [f"{t * 1e3:.3f},{u * 1e3:.1f},{y * 1e9:.3f}" for t, u, y in zip(c.t, c.u, c.y)]
        lines += ["DONE"]
    truth = creep_truth(cs[0])
    for key, tol in (("t", 0.6e-6), ("u", 0.6e-4), ("y", 0.6e-12)):
        truth["arrays"][key] = (truth["arrays"][key][0], tol)
    return _done(lines, truth, newline="\r\n")


@round59("excel_mac_csv_macintosh_step_sheets_pasted_below_cr.csv",
         "Microsoft Excel 16 for Mac (three step records pasted one below the other, "
         "'Save As > CSV (Macintosh)': Mac OS Roman, bare CR line ends, a title row and "
         "an empty row ',,' between the blocks)",
         "'Step 5 V,,' over 'Time (s),Drive (V),Sensor (µm)' (µ as Mac Roman 0xB5). "
         "Choose: the first step (the time starts again)")
def r59_excel_mac(rng):
    """Excel for Mac's 'CSV (Macintosh)' format (Microsoft's file format list: Mac
    character set, CR); the pasted blocks are reconstructed."""
    cs = _steps(rng)
    lines = []
    for c in cs:
        lines += [f"Step {g(c.u.max(), 3)} V,,", "Time (s),Drive (V),Sensor (\u00b5m)"]
        lines += printed_table([c.t, c.u, c.y * 1e6], sep=",", d=9)
        lines += [",,"]
    return _done(lines[:-1], creep_truth(cs[0], digits=8), encoding="mac_roman",
                 newline="\r")


@round59("util_linux_script_a_three_step_runs_typescript.txt",
         "util-linux 2.39 script ('script -a -c \"./step_test --amp 2\" steps.log', once "
         "per step size: each run's 'Script started on ... [COMMAND=...]' line, the "
         "program's tty output with CRLF line ends, the 'Script done on ... "
         "[COMMAND_EXIT_CODE=\"0\"]' line)",
         "'t [s]\\tu [V]\\ty [um]' in each run. Choose: the first run; the banners are no "
         "data")
def r59_script_append(rng):
    """script(1)'s -a (append) and -c (command) options and its start/done lines
    (util-linux's man page); the tty's onlcr turns each '\\n' into CRLF.
    Reconstructed."""
    cs = _steps(rng)
    text = ""
    for i, c in enumerate(cs):
        amp = g(c.u.max(), 3)
        text += (f'Script started on 2026-12-25 10:{21 + 2 * i}:37+00:00 [COMMAND="./step_test '
                 f'--amp {amp}" TERM="xterm-256color" TTY="/dev/pts/3" COLUMNS="120" '
                 f'LINES="40"]\n')
        body = [f"step test, amplitude {amp} V", "t [s]\tu [V]\ty [um]"]
        body += printed_table([c.t, c.u, c.y * 1e6], d=9)
        text += "".join(line + "\r\n" for line in body)
        text += (f'\nScript done on 2026-12-25 10:{21 + 2 * i}:41+00:00 '
                 '[COMMAND_EXIT_CODE="0"]\n')
    return Made(text, {**creep_truth(cs[0], digits=8), **R59})


@round59("pandas_to_csv_open_handle_loop_header_each_blank_line_steps.tsv",
         "lab Python pandas 2.2 (with open('steps.tsv', 'a') as fh: per step fh.write('# "
         "step {amp} V\\n'), df.to_csv(fh, sep='\\t', index=False), fh.write('\\n'): the "
         "names again in each block, a blank line after)",
         "'t [s]\\tu [V]\\ty [nm]' under each '# step' line. Choose: the first step")
def r59_pandas_handle(rng):
    """to_csv into an open file handle writes at its position (pandas' documentation),
    floats by repr; reconstructed."""
    cs = _steps(rng)
    lines = []
    for c in cs:
        lines += [f"# step {g(c.u.max(), 3)} V", "t [s]\tu [V]\ty [nm]"]
        lines += [f"{float(t)!r}\t{float(u)!r}\t{float(y * 1e9)!r}"
                  for t, u, y in zip(c.t, c.u, c.y)]
        lines += [""]
    return _done(lines[:-1], creep_truth(cs[0], digits=12))


@round59("minicom_capture_stage_controller_steps_no_time_refusal.txt",
         "minicom 2.9 ('minicom -C steps.cap', the capture file appended to on each "
         "start, three step runs of a piezo controller that prints 'u_V,y_um' per "
         "sample at its own pace: no time stamp and no sample rate anywhere)",
         "Refusal by truth: no time column and no sample rate in any run")
def r59_minicom(rng):
    """minicom's -C option (capture to a file, appended to: minicom's man page); the
    controller output is reconstructed."""
    cs = _steps(rng)
    lines = []
    for i, c in enumerate(cs, 1):
        lines += [f"# run {i}", "u_V,y_um"]
        lines += [f"{u:.3f},{y * 1e6:.4f}" for u, y in zip(c.u, c.y)]
    why = "the controller printed drive and sensor only: no time column, no sample rate"
    return _done(lines, error_truth("creep", "time", why=why), newline="\r\n")


# ===================================================================== thermal tunes
def _tunes(rng, n=3, points=80):
    return [thermal(rng, points) for _ in range(n)]


def _printed(k, invols, temperature):
    """The truth's constants as the file prints them (SI)."""
    return dict(spring_constant=float(k), invols=None if invols is None else float(invols),
                temperature=None if temperature is None else float(temperature))


@round59("cmd_type_three_jpk_tnd_files_redirected.txt",
         "Windows cmd ('type tune1.tnd tune2.tnd tune3.tnd > tunes.txt': TYPE of several "
         "files writes their names to stderr, so the file holds only the three JPK "
         "thermal noise files one after another, each its '# sensitivity', '# spring "
         "constant', '# settings.temperature', '# Channels' and '# Units' lines)",
         "three headers and spectra, the cantilever recalibrated between them. Choose: "
         "the first spectrum with its own constants (mN/m, nm/V, ℃)")
def r59_type_tnd(rng):
    """cmd's TYPE (several file names allowed, each name printed to the error stream);
    the .tnd layout as the corpus' jpk_thermal_noise family (from a real file).
    Reconstructed join."""
    ts = _tunes(rng)
    lines = []
    for th in ts:
        psd_v = th.psd_m / th.invols ** 2
        lines += ["# thermal noise data", f"# sensitivity: {th.invols * 1e9:.4f} nm/V",
                  f"# spring constant: {th.k * 1e3:.4f} mN/m", "# fit parameter:",
                  "# parameter.f: 24.25 kHz", "# parameter.Q: 2.050", "# settings:",
                  "# settings.method: Contact-free",
                  f"# settings.temperature: {th.temperature - 273.15:.2f} \u2103",
                  "# settings.environment: Air",
                  "# Channels: 'Frequency' 'Vertical Deflection' 'average' 'fit-data' ",
                  "# Units: 'Hz' 'V\u00b2/Hz' 'V\u00b2/Hz' 'V\u00b2/Hz'", ""]
        lines += table([th.freq, psd_v, psd_v * 1.01, psd_v * 0.98],
                       fmt=lambda x: e(x, 9), sep=" ")
    th = ts[0]
    truth = thermal_truth(th, digits=9)
    truth["constants_rtol"] = 1e-6
    return _done(lines, with_constants(truth, **_printed(
        float(f"{th.k * 1e3:.4f}") * 1e-3, float(f"{th.invols * 1e9:.4f}") * 1e-9,
        float(f"{th.temperature - 273.15:.2f}") + 273.15)), newline="\r\n")


@round59("tail_n1_three_nanoscope_thermal_tune_exports.txt",
         "GNU coreutils tail ('tail -n +1 tune_*.txt > tunes.txt' of three NanoScope "
         "thermal tune ASCII exports: '==> tune_1.txt <==' before each file, a blank line "
         "between them)",
         "three backslash headers ('\\@Sens. DeflSens', '\\Spring Constant', "
         "'\\Temperature: .. C') each over 'Frequency (Hz)\\tPSD (V²/Hz)'. Choose: the "
         "first file's spectrum and constants")
def r59_tail_nanoscope(rng):
    """tail with several files prints a '==> name <==' header before each and an empty
    line between (GNU coreutils' manual, -v/-q); the export as the corpus'
    bruker_thermal_tune_export family.  Reconstructed."""
    ts = _tunes(rng)
    lines = []
    for i, th in enumerate(ts, 1):
        lines += ([""] if i > 1 else []) + [f"==> tune_{i}.txt <==",
                                            "\\*Thermal Tune list",
                                            f"\\@Sens. DeflSens: V {th.invols * 1e9:.4f} nm/V",
                                            f"\\Spring Constant: {th.k:.5g}",
                                            f"\\Temperature: {th.temperature - 273.15:.2f} C",
                                            "\\*File list end", "Frequency (Hz)\tPSD (V\u00b2/Hz)"]
        lines += table([th.freq, th.psd_m / th.invols ** 2], fmt=lambda x: e(x, 7))
    th = ts[0]
    truth = thermal_truth(th, digits=7)
    truth["constants_rtol"] = 1e-6
    return _done(lines, with_constants(truth, **_printed(
        float(f"{th.k:.5g}"), float(f"{th.invols * 1e9:.4f}") * 1e-9,
        float(f"{th.temperature - 273.15:.2f}") + 273.15)))


@round59("excel365_csv_tune_sheets_pasted_below_constants_each.csv",
         "Microsoft Excel 365 (three thermal tune sheets pasted one below the other, each "
         "with its calibration rows 'Spring constant (N/m),..', 'InvOLS (nm/V),..', "
         "'Temperature (K),..' above its names; 'Save As > CSV (Comma delimited)': cp1252, "
         "CRLF, an empty row ',' between)",
         "'Frequency (Hz),PSD (m²/Hz)' three times, each block its own constants. "
         "Choose: the first spectrum and its constants")
def r59_excel_constants(rng):
    """Excel's CSV of the used range (empty cells written), cells as displayed;
    reconstructed."""
    ts = _tunes(rng)
    lines = []
    for th in ts:
        lines += [f"Spring constant (N/m),{g(th.k, 5)}",
                  f"InvOLS (nm/V),{g(th.invols * 1e9, 5)}",
                  f"Temperature (K),{g(th.temperature, 5)}",
                  "Frequency (Hz),PSD (m\u00b2/Hz)"]
        lines += printed_table([th.freq, th.psd_m], sep=",", fn=lambda x: e(x, 8))
        lines += [","]
    th = ts[0]
    truth = thermal_truth(th, unit="m^2/Hz", digits=8)
    truth["constants_rtol"] = 1e-6
    return _done(lines[:-1], with_constants(truth, **_printed(
        g(th.k, 5), float(g(th.invols * 1e9, 5)) * 1e-9, g(th.temperature, 5))),
        encoding="cp1252", newline="\r\n")


@round59("r_cat_comment_write_table_append_names_first_only_tunes.txt",
         "R 4.4 (per tune: cat('# tune', i, ': k =', k, 'N/m, T =', T, 'K\\n', file = f, "
         "append = i > 1); write.table(psd, f, append = TRUE, col.names = (i == 1), "
         "row.names = FALSE): the quoted names '\"freq_Hz\" \"psd_V2_per_Hz\"' only above "
         "the first tune, space-separated)",
         "a '# tune i : k = .. N/m, T = .. K' line above each tune. Choose: the first tune "
         "and the first line's k and T")
def r59_r_append_first_names(rng):
    """write.table's defaults (sep ' ', quote TRUE, 15 digits) and cat's ' ' separator
    (R's documentation).  Reconstructed loop."""
    ts = _tunes(rng)
    lines = []
    for i, th in enumerate(ts, 1):
        k, t = float(g(th.k, 4)), float(g(th.temperature, 5))
        lines += [f"# tune {i} : k = {g(k, 4)} N/m, T = {g(t, 5)} K"]
        if i == 1:
            lines += ['"freq_Hz" "psd_V2_per_Hz"']
        lines += [f"{r15(a)} {r15(b)}" for a, b in zip(th.freq, th.psd_m / th.invols ** 2)]
    th = ts[0]
    truth = thermal_truth(th, digits=12, invols=False)
    truth["constants_rtol"] = 1e-6
    return _done(lines, with_constants(truth, spring_constant=float(g(th.k, 4)),
                                       temperature=float(g(th.temperature, 5))))


@round59("numpy_savetxt_header_footer_per_tune_fit_k_after_block.txt",
         "lab Python (per tune np.savetxt(fh, np.c_[f, pxx], fmt='%.8e', header=f'tune "
         "{i}\\nf (Hz)  PSD (m^2/Hz)', footer=f'fit: f0 = ... Hz, Q = ..., k = ... N/m') "
         "into one open file: each tune's fitted k in its '# fit:' footer line)",
         "Choose: the first tune; its k is in the footer line after its rows (the later "
         "tunes' differ) - doubtful, see the report")
def r59_savetxt_footer(rng):
    """numpy.savetxt's header and footer, each line after comments='# ' (numpy's
    documentation); reconstructed loop."""
    ts = _tunes(rng)
    lines = []
    for i, th in enumerate(ts, 1):
        lines += [f"# tune {i}", "# f (Hz)  PSD (m^2/Hz)"]
        lines += table([th.freq, th.psd_m], sep=" ", fmt=lambda x: e(x, 8))
        f0 = th.freq[np.argmax(th.psd_m)]
        lines += [f"# fit: f0 = {f0:.1f} Hz, Q = 85.2, k = {g(th.k, 4)} N/m"]
    th = ts[0]
    truth = thermal_truth(th, unit="m^2/Hz", digits=8, invols=False, temperature=False)
    truth["constants_rtol"] = 1e-6
    return _done(lines, with_constants(truth, spring_constant=float(g(th.k, 4))))


@round59("python_json_dumps_meta_line_per_tune_then_rows.txt",
         "lab Python (per tune print(json.dumps({'tune': i, 'k_N_per_m': k, 'T_K': T, "
         "'invols_nm_per_V': s}), file=fh), then the names 'f_Hz\\tpsd_V2_per_Hz' and "
         "the rows: one JSON object line above each block)",
         "Choose: the first tune with the first JSON line's constants")
def r59_json_meta(rng):
    """json.dumps of a dict (', ' and ': ' separators, floats by repr: Python's json
    documentation); reconstructed script."""
    ts = _tunes(rng)
    lines = []
    for i, th in enumerate(ts, 1):
        meta = {"tune": i, "k_N_per_m": round(th.k, 5), "T_K": round(th.temperature, 2),
                "invols_nm_per_V": round(th.invols * 1e9, 3)}
        lines += ["{" + ", ".join(f'"{a}": {b!r}' for a, b in meta.items()) + "}",
                  "f_Hz\tpsd_V2_per_Hz"]
        lines += printed_table([th.freq, th.psd_m / th.invols ** 2], fn=lambda x: e(x, 9))
    th = ts[0]
    truth = thermal_truth(th, digits=9)
    truth["constants_rtol"] = 1e-6
    return _done(lines, with_constants(truth, spring_constant=round(th.k, 5),
                                       temperature=round(th.temperature, 2),
                                       invols=round(th.invols * 1e9, 3) * 1e-9))


@round59("pandas_concat_keys_multiindex_to_csv_tunes.csv",
         "lab Python pandas 2.2 (pd.concat(tunes, keys=[1, 2, 3], names=['tune', None])"
         ".to_csv('tunes.csv'): the MultiIndex written as two first columns, 'tune' and "
         "an unnamed level counting each tune's rows from 0)",
         "'tune,,frequency (Hz),PSD (V^2/Hz)'. Choose: the first tune; the row counter is "
         "no column")
def r59_pandas_concat(rng):
    """DataFrame.to_csv writes every index level as a column, an unnamed level's
    header cell empty (pandas' documentation of index_label); floats by repr.
    Reconstructed."""
    ts = _tunes(rng)
    lines = ["tune,,frequency (Hz),PSD (V^2/Hz)"]
    for i, th in enumerate(ts, 1):
        v = th.psd_m / th.invols ** 2
        lines += [f"{i},{j},{float(f)!r},{float(p)!r}" for j, (f, p) in enumerate(zip(th.freq, v))]
    return _done(lines, thermal_truth(ts[0], digits=12, k=False, invols=False,
                                      temperature=False))


# ===================================================================== writing
make_round59 = round_maker(59, ROUND59, OUT)

if __name__ == "__main__":
    run_round(make_round59, OUT)
