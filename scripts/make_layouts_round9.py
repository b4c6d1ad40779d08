"""Write tests/data/layouts_round9/: the ninth held-out round of issue 14's measure.

    python scripts/make_layouts_round9.py [OUTDIR]     (default tests/data/layouts_round9)

Small files of what labs' analysis software and scripts write (pandas, R, Julia, MATLAB,
numpy, Gwyddion, WSxM, Igor, QtiPlot, spreadsheets in several locales, DAQ scripts),
in variants no earlier folder holds (tests/data/layouts/, layouts_heldout/,
layouts_public/, layouts_public_round7/, layouts_round8/), across the four kinds.

They were written from manuals and public documentation BEFORE afmid's readers were
changed for them, and measured on a frozen reader first (afmid at 57c7fff).  As in
scripts/make_layouts.py, a writer's docstring cites where its layout was learnt;
"reconstructed" means the layout follows the documented options but was not checked
against a file of that program, so it may differ from a given version in details a
general reader must absorb.  No code was copied.

The truth schema is make_layouts.py's held-out truth with ``heldout_round: 9``; the
helpers (physics in SI, number formats, truth records, the writer) are imported from it.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from make_layouts import round_maker, run_round  # noqa: E402
from make_layouts import (ROOT, Made, _db, _retol, comma, creep,  # noqa: E402
                          creep_truth, error_truth, force_curve, force_truth, frf,
                          frf_truth, g, layout, table, thermal, thermal_truth)

OUT = ROOT / "tests" / "data" / "layouts_round9"
ROUND9: dict[str, tuple] = {}
R9 = {"heldout_round": 9}
NBSP = "\u00a0"


def round9(name, family, note):
    """Register ``fn(rng) -> Made`` as the writer of round-9 file ``name``."""
    return layout(name, family, note, registry=ROUND9)


def _py(x):
    """A float as Python's repr prints it (pandas' to_csv default)."""
    return repr(float(x))


def _julia(x):
    """A Float64 as Julia's show/print writes it: shortest round-trip digits, always a
    '.', scientific below 1e-5 and from 1e6 as '1.0e-5', '2.5e6'."""
    x = float(x)
    if x == 0 or 1e-5 <= abs(x) < 1e6:
        return repr(x)
    text = np.format_float_scientific(x, unique=True, trim="0", exp_digits=1)
    return text.replace("e+", "e")


def _thousands(x, decimals, sep, point):
    """A number as a spreadsheet shows it with a thousands separator ('as shown')."""
    text = f"{float(x):,.{decimals}f}"
    return text.replace(",", "\0").replace(".", point).replace("\0", sep)


# ===================================================================== force curves
@round9("pandas_multiindex_segments_side_by_side.csv", "pandas (MultiIndex columns)",
        "to_csv() of (segment, quantity) MultiIndex columns, named index: 3 header rows")
def r9_pandas_multiindex(rng):
    """pandas DataFrame.to_csv(path) of a frame with MultiIndex columns named
    ('segment', 'quantity') and an index named 'point' (pandas docs, 'MultiIndex /
    advanced indexing' and DataFrame.to_csv; checked against pandas 2.x output: one row
    per column level led by the level name, then a row with the index name and empty
    cells). Approach and retract sit side by side; the shorter retract ends in empty
    cells (NaN is written as '')."""
    c = force_curve(rng, 90, 70)
    rows = ["segment,approach,approach,retract,retract",
            "quantity,z (m),deflection (m),z (m),deflection (m)", "point,,,,"]
    for i in range(90):
        cells = [str(i), _py(c.z_a[i]), _py(c.d_a[i])]
        cells += [_py(c.z_r[i]), _py(c.d_r[i])] if i < 70 else ["", ""]
        rows.append(",".join(cells))
    return Made("\n".join(rows) + "\n",
                {**force_truth(c, "m", k=False, invols=False, digits=16), **R9})


@round9("r_write_table_defaults_force.txt", "R (write.table defaults)",
        "write.table(df): space-separated, quoted names with no row-name cell, quoted labels")
def r9_r_write_table(rng):
    """R's utils::write.table(df, file) with its defaults (R documentation, write.table:
    sep=' ', quote=TRUE, row.names=TRUE, col.names=TRUE; 'the header line has no entry
    for the row names' unless col.names=NA): a header of quoted names one cell shorter
    than the rows, rows led by the quoted row name, the factor column quoted, numbers
    to 15 significant digits."""
    c = force_curve(rng, 80, 80)
    rows = ['"z_nm" "force_nN" "segment"']
    i = 1
    for z, d, s in ((c.z_a, c.d_a, "approach"), (c.z_r, c.d_r, "retract")):
        for a, b in zip(z, d):
            rows.append(f'"{i}" {g(a * 1e9, 15)} {g(b * c.k * 1e9, 15)} "{s}"')
            i += 1
    return Made("\n".join(rows) + "\n",
                {**force_truth(c, "N", k=False, invols=False, digits=15), **R9})


@round9("gwyddion_graph_gnuplot_fd.txt", "Gwyddion (graph export, gnuplot style)",
        "Export Text 'Gnuplot friendly': per curve '# desc', '# labels', '# [µm]    [nN]', blocks")
def r9_gwyddion_gnuplot(rng):
    """Gwyddion 'Graph > Export Text' in the 'Gnuplot friendly' style with metadata,
    labels and units (Gwyddion user guide, 'Text Data Export > Graph curves'; the layout
    learnt from the GNUPLOT case of gwy_graph_model_export_ascii in Gwyddion's
    libgwydgets/gwygraphmodel.c and its enum documentation 'curves serialised,
    description lines and column headers prefixed with #'; no code taken): per curve
    '# <description>', '# <x label>      <y label>', '# [<x unit>]    [<y unit>]' in
    the graph's display units (here µm and nN), '%g   %g' rows, two newlines after
    each curve."""
    c = force_curve(rng, 100, 100)
    out = []
    for label, z, d in (("Approach", c.z_a, c.d_a), ("Retract", c.z_r, c.d_r)):
        out += [f"# {label}", "# Distance      Force", "# [µm]    [nN]"]
        out += table([z * 1e6, d * c.k * 1e9], fmt=lambda x: f"{float(x):g}", sep="   ")
        out += ["", ""]
    return Made("\n".join(out) + "\n",
                {**force_truth(c, "N", k=False, invols=False, digits=6), **R9})


@round9("wsxm_curve_two_lines_fwd_bwd.cur", "WSxM (curve with two lines)",
        "WSxM ASCII curve, 'Number of lines: 2': forward and backward x/y pairs side by side")
def r9_wsxm_two_lines(rng):
    """A WSxM curve file holding both sweeps of an FZ curve (reconstructed from the
    header WSxM writes for curves, as in the corpus' wsxm_fz_curve.cur: 'WSxM file
    copyright UAM', '[General Info]' with 'X axis text'/'X axis unit'/'Y axis text'/
    'Y axis unit' and 'Number of points', here with 'Number of lines: 2' and the two
    lines' (x, y) columns side by side: forward (approach), then backward (retract))."""
    c = force_curve(rng, 90, 90)
    head = ["WSxM file copyright UAM", "FZ curve", "Image header size: 560", "",
            "[General Info]", "", "    Acquisition channel: Normal force",
            "    Number of lines: 2", "    Number of points: 90",
            "    Line 0: Forward", "    Line 1: Backward",
            "    X axis text: Z [nm]", "    X axis unit: nm",
            "    Y axis text: Normal force [nm]", "    Y axis unit: nm", "",
            "[Header end]"]
    cols = [c.z_a * 1e9, c.d_a * 1e9, c.z_r * 1e9, c.d_r * 1e9]
    return Made("\n".join(head + table(cols, sep=" ")) + "\n",
                {**force_truth(c, "m", k=False, invols=False), **R9})


@round9("excel_us_csv_utf8_title_notes_force.csv",
        "Microsoft Excel en-US (CSV UTF-8, title and notes)",
        "BOM, a title row, constants as label/value/unit rows, a blank row, a label column")
def r9_excel_title_notes(rng):
    """A lab workbook saved by Excel as 'CSV UTF-8 (Comma delimited)' (Microsoft
    support, 'Import or export text files': CSV UTF-8 starts with a byte-order mark;
    every row is padded with commas to the used range): a title row, the cantilever's
    constants as 'label,value,unit' rows, a blank row, then the table with a text column
    naming the segment (reconstructed)."""
    c = force_curve(rng, 80, 80)
    rows = ["AFM force curve - sample B3 (cell 2),,",
            f"Spring constant,{g(c.k, 6)},N/m", f"InvOLS,{g(c.invols * 1e9, 6)},nm/V", ",,",
            "Z (nm),Deflection (V),Segment"]
    for z, d, s in ((c.z_a, c.d_a, "Extend"), (c.z_r, c.d_r, "Retract")):
        rows += [f"{g(a * 1e9)},{g(b / c.invols)},{s}" for a, b in zip(z, d)]
    truth = force_truth(c, "V")
    truth["constants_rtol"] = 1e-5
    return Made("\n".join(rows) + "\n", {**truth, **R9}, encoding="utf-8-sig",
                newline="\r\n")


@round9("femtoscan_curve_text_comma_units.txt", "FemtoScan Online (text curves)",
        "TAB-separated curve text with 'name, unit' headings: 'Z, nm<TAB>Deflection, nm'")
def r9_femtoscan(rng):
    """FemtoScan Online's text curves (FemtoScan manual, 'File/Open': curves as one or
    two columns, 'in the columns headings after column name, separated with comma, user
    can put units of measurement'; the program writes its curve exports the same way,
    reconstructed): one sweep down and up, the turning point of z splits it."""
    c = force_curve(rng, 90, 90)
    z = np.concatenate([c.z_a, c.z_r]) * 1e9
    d = np.concatenate([c.d_a, c.d_r]) * 1e9
    rows = ["Z, nm\tDeflection, nm"] + table([z, d], fmt=lambda x: g(x, 8))
    return Made("\n".join(rows) + "\n",
                {**force_truth(c, "m", k=False, invols=False, split="turning", digits=8),
                 **R9}, newline="\r\n")


@round9("matlab_dlmwrite_force_no_header.csv", "MATLAB (dlmwrite)",
        "dlmwrite(file, [z d], 'precision', '%.8g'): comma-separated numbers, no names")
def r9_matlab_dlmwrite(rng):
    """MATLAB dlmwrite of a numeric matrix (MATLAB documentation, dlmwrite: ',' by
    default, no header, 'precision' as a C format). Nothing names the two columns or
    their units: a reader must ask for them."""
    c = force_curve(rng, 80, 80)
    z = np.concatenate([c.z_a, c.z_r]) * 1e9
    d = np.concatenate([c.d_a, c.d_r]) * 1e9
    rows = table([z, d], fmt=lambda x: f"{float(x):.8g}", sep=",")
    return Made("\n".join(rows) + "\n",
                {**error_truth("force", "columns=", why="no line names the columns"), **R9})


# ===================================================================== frequency responses
@round9("julia_csv_write_reim.csv", "Julia (CSV.jl)",
        "CSV.write(file, df): 'frequency_Hz,response_re,response_im', Julia float printing")
def r9_julia_csv(rng):
    """Julia CSV.write(path, df) of a DataFrame (CSV.jl documentation, CSV.write: ','
    delimiter, a header of the column names, numbers as Julia prints them: shortest
    round-trip digits, '1.0e-5', '2.5e6'). The response as real and imaginary parts."""
    f = frf(rng, 120)
    rows = ["frequency_Hz,response_re,response_im"]
    rows += [",".join(_julia(v) for v in vals) for vals in zip(f.freq, f.h.real, f.h.imag)]
    return Made("\n".join(rows) + "\n", {**frf_truth(f, digits=15), **R9})


@round9("qtiplot_ascii_names_comments_rows.txt", "QtiPlot (Export ASCII)",
        "Export ASCII with column names and column comments: a names row, a units-as-comments row")
def r9_qtiplot(rng):
    """QtiPlot 'File > Export ASCII' with 'Include Column Names' and 'Include Comments'
    checked (QtiPlot manual, 'Export ASCII' dialog; reconstructed): a row of the column
    names, a row of the column comments (here the units, as labs type them), then
    TAB-separated rows."""
    f = frf(rng, 100)
    rows = ["Frequency\tAmplitude\tPhase", "Hz\tdB\tdeg"]
    rows += table([f.freq] + _db(f.h), fmt=lambda x: g(x, 10))
    return Made("\n".join(rows) + "\n", {**frf_truth(f, digits=9), **R9})


@round9("numpy_savetxt_header_no_comment_prefix.txt", "numpy (savetxt, comments='')",
        "savetxt(header='freq_kHz Re(H) Im(H)', comments=''): a bare names line, %.18e")
def r9_numpy_no_prefix(rng):
    """numpy.savetxt(fname, X, header='freq_kHz Re(H) Im(H)', comments='') (numpy docs,
    savetxt: the header is written after the 'comments' string, here empty, so the
    names line is bare; default fmt '%.18e', delimiter ' ')."""
    f = frf(rng, 110)
    rows = ["freq_kHz Re(H) Im(H)"]
    rows += table([f.freq / 1e3, f.h.real, f.h.imag], fmt=lambda x: f"{float(x):.18e}",
                  sep=" ")
    return Made("\n".join(rows) + "\n", {**frf_truth(f, digits=15), **R9})


@round9("excel_it_semicolon_thousands_frf.csv", "Microsoft Excel it-IT",
        "'CSV (delimitato dal separatore di elenco)': ';', '1.234,56', Italian names, cp1252")
def r9_excel_it(rng):
    """An Italian Excel sheet saved as 'CSV (delimitato dal separatore di elenco)'
    (Microsoft support: CSV uses the regional list separator, ';' in it-IT, and saves
    numbers as displayed; it-IT decimal ',' and thousands '.'): frequency shown with a
    thousands separator and 2 decimals, magnitude in dB to 3 decimals, phase in degrees
    to 2, Italian column names, ANSI code page (reconstructed)."""
    f = frf(rng, 100)
    mag, ph = _db(f.h)
    rows = ["Frequenza (Hz);Modulo (dB);Fase (°)"]
    rows += [f"{_thousands(a, 2, '.', ',')};{comma(f'{m:.3f}')};{comma(f'{p:.2f}')}"
             for a, m, p in zip(f.freq, mag, ph)]
    truth = frf_truth(f, digits=7)
    hmax = float(np.abs(f.h).max())
    _retol(truth, {"freq": 0.005, "real": hmax * 2e-4, "imag": hmax * 2e-4})
    return Made("\n".join(rows) + "\n", {**truth, **R9}, encoding="cp1252",
                newline="\r\n")


@round9("qcodes_to_pandas_csv_lockin_xyrp.csv", "QCoDeS (to_pandas_dataframe().to_csv())",
        "index 'lockin_frequency', columns lockin_X, lockin_Y, lockin_R, lockin_P: no units")
def r9_qcodes_pandas(rng):
    """A QCoDeS DataSet exported with dataset.to_pandas_dataframe().to_csv(path) (QCoDeS
    docs, 'Exporting data to other file formats' and DataSet.to_pandas_dataframe: the
    setpoint becomes the index, one column per measured parameter, units are not
    written) of an SR830 sweep reading all four outputs (the QCoDeS SR830 driver's
    parameters X, Y, R in V and P, the phase, in deg; frequency in Hz). X/Y and R/P
    describe the same response: either pair, read with its units, gives the truth."""
    f = frf(rng, 120)
    rows = ["lockin_frequency,lockin_X,lockin_Y,lockin_R,lockin_P"]
    rows += table([f.freq, f.h.real, f.h.imag, np.abs(f.h), np.degrees(np.angle(f.h))],
                  fmt=_py, sep=",")
    return Made("\n".join(rows) + "\n", {**frf_truth(f, digits=14), **R9})


@round9("matlab_save_ascii_double_tabs.txt", "MATLAB (save -ascii -double -tabs)",
        "save -ascii -double -tabs: 16-digit e-format numbers, TAB-separated, no names")
def r9_matlab_save_ascii(rng):
    """MATLAB 'save(file, "M", "-ascii", "-double", "-tabs")' (MATLAB documentation,
    save: ASCII format with 16 significant digits, tab-delimited, no variable names).
    Nothing names the columns: a reader must ask for them."""
    f = frf(rng, 80)
    rows = ["   " + "\t".join(f"{float(v):.16e}" for v in vals)
            for vals in zip(f.freq, *_db(f.h))]
    return Made("\n".join(rows) + "\n",
                {**error_truth("frf", "columns=", why="no line names the columns"), **R9})


# ===================================================================== creep
@round9("nidaqmx_script_log_bracket_units.csv", "nidaqmx Python lab script",
        "csv.writer log of a nidaqmx task: '#' notes, 't [s],AO0 command [V],sensor [um]'")
def r9_nidaqmx(rng):
    """A lab's Python script driving an NI card with nidaqmx (nidaqmx-python docs:
    Task.ao_channels / ai_channels, read() returns volts unless a custom scale is
    attached) and logging with the csv module: '#' notes naming the channels and the
    scale, then a header with units in brackets (reconstructed: a typical script, not
    a program's fixed format)."""
    c = creep(rng, 200, 2.0)
    head = ["# step test, nidaqmx 0.9.0, Dev1/ao0 -> actuator, Dev1/ai0 <- capacitive sensor",
            "# ai0 custom scale: 10 um/V", "# rate 100 Hz, 200 samples"]
    rows = ["t [s],AO0 command [V],sensor [um]"]
    rows += table([c.t, c.u, c.y * 1e6], fmt=lambda x: g(x, 9), sep=",")
    return Made("\n".join(head + rows) + "\n", {**creep_truth(c, digits=9), **R9})


@round9("excel_de_ch_apostrophe_thousands_creep.csv", "Microsoft Excel de-CH",
        "';' list separator, decimal point, apostrophe thousands \"1'234.567\", German names")
def r9_excel_de_ch(rng):
    """A Swiss-German Excel sheet saved as 'CSV (Trennzeichen-getrennt)' (Microsoft
    support: the regional list separator, ';' in de-CH; de-CH formats numbers with a
    decimal point and an apostrophe as thousands separator, saved as displayed): time
    in ms with 3 decimals, German column names, ANSI code page (reconstructed)."""
    c = creep(rng, 200, 2.0)
    rows = ["Zeit (ms);Spannung (V);Weg (µm)"]
    rows += [f"{_thousands(t * 1e3, 3, chr(39), '.')};{u:.3f};{y * 1e6:.4f}"
             for t, u, y in zip(c.t, c.u, c.y)]
    truth = creep_truth(c)
    _retol(truth, {"t": 5e-7, "u": 5e-4, "y": 5e-11})
    return Made("\n".join(rows) + "\n", {**truth, **R9}, encoding="cp1252",
                newline="\r\n")


@round9("pandas_to_csv_decimal_comma_creep.csv", "pandas (sep=';', decimal=',')",
        "to_csv(sep=';', decimal=','): an empty first header cell, the index, '2,5e-07'")
def r9_pandas_decimal_comma(rng):
    """pandas DataFrame.to_csv(path, sep=';', decimal=',') with the default index=True
    (pandas docs, to_csv 'decimal'; checked against pandas 2.x output: the index has an
    empty header cell, floats in repr with the decimal point replaced, '2,5e-07')."""
    c = creep(rng, 150, 1.5)
    rows = [";time_s;command_V;sensor_um"]
    rows += [f"{i};{comma(_py(t))};{comma(_py(u))};{comma(_py(y * 1e6))}"
             for i, (t, u, y) in enumerate(zip(c.t, c.u, c.y))]
    return Made("\n".join(rows) + "\n", {**creep_truth(c, digits=15), **R9})


@round9("libreoffice_en_gb_title_notes_units_row.csv",
        "LibreOffice Calc en-GB (title, notes, units row)",
        "a title row, a quoted note with commas, a blank row, names then a units row")
def r9_libreoffice_title(rng):
    """A LibreOffice Calc sheet saved as 'Text CSV' with the defaults (LibreOffice help,
    'Text CSV' export: ',' field delimiter, '\"' text delimiter around cells holding a
    comma; empty cells keep their delimiters): a title, a note, a blank row, a row of
    names and a row of units above the data (reconstructed)."""
    c = creep(rng, 180, 1.8)
    rows = ["Creep test 12/03/2024,,", '"Notes: 5 V step, sensor calibrated 01/03/2024",,',
            ",,", "Time,Command,Sensor", "s,V,µm"]
    rows += table([c.t, c.u, c.y * 1e6], fmt=lambda x: g(x, 10), sep=",")
    return Made("\n".join(rows) + "\n", {**creep_truth(c, digits=10), **R9})


# ===================================================================== thermal spectra
@round9("numpy_savetxt_footer_constants_psd.txt", "numpy (savetxt with footer)",
        "savetxt(delimiter=',', header=..., footer=...): the constants AFTER the data")
def r9_numpy_footer(rng):
    """numpy.savetxt(fname, X, delimiter=',', header='f [Hz],PSD [V^2/Hz]',
    footer='spring constant = ... N/m\\ninvols = ... nm/V\\ntemperature = ... K',
    fmt='%.8e') (numpy docs, savetxt: header and footer lines are each prefixed by
    '# '): the cantilever's constants follow the data."""
    th = thermal(rng)
    rows = ["# f [Hz],PSD [V^2/Hz]"]
    rows += table([th.freq, th.psd_m / th.invols ** 2], fmt=lambda x: f"{float(x):.8e}",
                  sep=",")
    rows += [f"# spring constant = {g(th.k, 7)} N/m", f"# invols = {g(th.invols * 1e9, 7)} nm/V",
             f"# temperature = {g(th.temperature, 7)} K"]
    return Made("\n".join(rows) + "\n", {**thermal_truth(th, unit="V^2/Hz", digits=9), **R9})


@round9("igor_text_two_waves_data_units.itx", "Igor Pro (Igor Text, two waves, data units)",
        "WAVES/D freqW psdW, 'X SetScale d 0,0,\"Hz\", freqW' data units, constants in a note")
def r9_igor_two_waves(rng):
    """An Igor procedure's 'Save/T/M="\\n" freqW, psdW' (Igor Pro manual, Igor Text
    format: 'WAVES/D' names the waves of one BEGIN/END block; 'X SetScale d' lines give
    each wave's data unit; 'X Note' its note): the frequency as a wave of its own, not
    as x scaling, both with data units, the spring constant and InvOLS in the PSD's
    note (reconstructed)."""
    th = thermal(rng)
    out = ["IGOR", "WAVES/D\tfreqW\tpsdW", "BEGIN"]
    out += ["\t" + line for line in table([th.freq, th.psd_m], fmt=lambda x: g(x, 12))]
    out += ["END", 'X SetScale d 0,0,"Hz", freqW', 'X SetScale d 0,0,"m^2/Hz", psdW',
            f'X Note psdW, "SpringConstant: {g(th.k, 8)}\\rInvOLS: {g(th.invols, 8)}"']
    return Made("\n".join(out) + "\n",
                {**thermal_truth(th, unit="m^2/Hz", digits=12, temperature=False), **R9})


@round9("r_write_csv2_make_names_thermal.csv", "R (write.csv2 after read.csv make.names)",
        "write.csv2: ';', decimal ',', names mangled by make.names: 'PSD..V.2.Hz.'")
def r9_r_make_names(rng):
    """R's write.csv2(df) of a frame first read with read.csv (R documentation:
    read.table's check.names=TRUE passes names through make.names, which turns every
    character not allowed in a name into '.': 'frequency (Hz)' becomes
    'frequency..Hz.', 'PSD (V^2/Hz)' becomes 'PSD..V.2.Hz.'; write.csv2 uses ';', a
    decimal comma, quoted names and row names, 15 significant digits)."""
    th = thermal(rng)
    psd = th.psd_m / th.invols ** 2
    rows = ['"";"frequency..Hz.";"PSD..V.2.Hz."']
    rows += [f'"{i + 1}";{comma(g(a, 15))};{comma(g(b, 15))}'
             for i, (a, b) in enumerate(zip(th.freq, psd))]
    return Made("\n".join(rows) + "\n",
                {**thermal_truth(th, unit="V^2/Hz", digits=15, k=False, invols=False,
                                 temperature=False), **R9})


@round9("excel_sv_se_nbsp_thousands_psd.csv", "Microsoft Excel sv-SE",
        "';', decimal ',', no-break-space thousands '12 345,67', '1,23456E-22', cp1252")
def r9_excel_sv(rng):
    """A Swedish Excel sheet saved as 'CSV (semikolonavgränsad)' (Microsoft support: the
    regional list separator, ';' in sv-SE; sv-SE shows numbers with a decimal comma and a
    no-break space between thousands, saved as displayed): frequency with 2 decimals,
    the PSD in a '0.00000E+00' cell format, m²/Hz, ANSI code page (reconstructed)."""
    th = thermal(rng)
    rows = ["Frequency (Hz);PSD (m²/Hz)"]
    rows += [f"{_thousands(a, 2, NBSP, ',')};{comma(f'{b:.5E}')}"
             for a, b in zip(th.freq, th.psd_m)]
    truth = thermal_truth(th, unit="m^2/Hz", digits=6, k=False, invols=False,
                          temperature=False)
    _retol(truth, {"freq": 0.005})
    return Made("\n".join(rows) + "\n", {**truth, **R9}, encoding="cp1252",
                newline="\r\n")


@round9("xarray_segment_dim_to_csv.csv", "xarray (segment dimension, to_dataframe)",
        "Dataset dims (segment, point) -> to_dataframe().to_csv(): label and index columns first")
def r9_xarray_segment(rng):
    """xarray Dataset.to_dataframe().to_csv(path) of a force curve stored with dims
    ('segment', 'point'), segment coordinate ['approach', 'retract'] (xarray docs,
    Dataset.to_dataframe: the dims become a MultiIndex, written by pandas as the first
    columns, one row per (segment, point); data variables named with their unit because
    attrs are not written)."""
    c = force_curve(rng, 80, 80)
    rows = ["segment,point,z_m,deflection_m"]
    for s, z, d in (("approach", c.z_a, c.d_a), ("retract", c.z_r, c.d_r)):
        rows += [f"{s},{i},{_py(a)},{_py(b)}" for i, (a, b) in enumerate(zip(z, d))]
    return Made("\n".join(rows) + "\n",
                {**force_truth(c, "m", k=False, invols=False, digits=16), **R9})


@round9("pymeasure_results_thermal_parameters.csv", "PyMeasure (Results, thermal with parameters)",
        "'#Procedure'/'#Parameters:'/'#\\t<name>: <value> <unit>'/'#Data:' then CSV")
def r9_pymeasure_thermal(rng):
    """A PyMeasure Results file of a thermal-noise procedure (pymeasure.experiment.results
    docs, Results.header: '#Procedure: <...>', '#Parameters:', one '#\\t<name>: <value>
    <units>' line per Parameter, '#Data:', then a CSV header of DATA_COLUMNS): the
    cantilever's spring constant, InvOLS and temperature are procedure parameters
    (reconstructed: the procedure is a lab's, the layout PyMeasure's)."""
    th = thermal(rng)
    head = ["#Procedure: <__main__.ThermalTuneProcedure>", "#Parameters:",
            "#\tAverages: 64", f"#\tInvOLS: {g(th.invols * 1e9, 7)} nm/V",
            f"#\tSpring constant: {g(th.k, 7)} N/m",
            f"#\tTemperature: {g(th.temperature, 7)} K", "#Data:",
            "Frequency (Hz),PSD (V^2/Hz)"]
    rows = table([th.freq, th.psd_m / th.invols ** 2], fmt=lambda x: _py(x), sep=",")
    return Made("\n".join(head + rows) + "\n",
                {**thermal_truth(th, unit="V^2/Hz", digits=15), **R9})


@round9("excel_us_trailing_note_rows_frf.csv", "Microsoft Excel en-US (note rows below the data)",
        "header, data, then a blank row and text note rows padded with commas")
def r9_excel_trailing_notes(rng):
    """An Excel sheet saved as 'CSV (Comma delimited)' whose author typed notes under
    the table (Microsoft support: CSV writes the used range, padding every row with
    commas; reconstructed): after the data, an empty row and two note rows, one with a
    number in it. The notes are not data points."""
    f = frf(rng, 100)
    rows = ["Frequency (Hz),Magnitude (dB),Phase (deg)"]
    rows += table([f.freq] + _db(f.h), fmt=lambda x: g(x, 9), sep=",")
    rows += [",,", "Notes: drive 0.5 V,,", "resonance near,41000,Hz"]
    return Made("\n".join(rows) + "\n", {**frf_truth(f, digits=8), **R9},
                newline="\r\n")


# ===================================================================== writing
make_round9 = round_maker(9, ROUND9, OUT)


if __name__ == "__main__":
    run_round(make_round9, OUT)
