"""Write tests/data/layouts_round10/: the tenth held-out round of issue 14's measure.

    python scripts/make_layouts_round10.py [OUTDIR]    (default tests/data/layouts_round10)

Small files of instrument exports (Agilent 5500 PicoView, NT-MDT Nova Px, Park XEI force
volume and thermal tune, Keysight E5080B, Tektronix 5 Series Bode, Siglent SNA, Yokogawa
DL850, NI SignalExpress, Tektronix MDO3000, Moku:Go spectrum, Digilent WaveForms
spectrum) and of lab scripts and tools (h5py dumps, Mathematica Export, Google Sheets,
tidy CSVs with metadata columns), in variants no earlier folder holds
(tests/data/layouts/, layouts_heldout/, layouts_public/, layouts_public_round7/,
layouts_round8/, layouts_round9/), across the four kinds.

They were written from manuals and public documentation BEFORE afmid's readers were
changed for them, and measured on a frozen reader first (afmid at 481cf74).  As in
scripts/make_layouts.py, a writer's docstring says where its layout was learnt;
"reconstructed" means the layout follows the documented options but was not checked
against a file of that program, so it may differ from a given version in details a
general reader must absorb.  No code was copied.

The truth schema is make_layouts.py's held-out truth with ``heldout_round: 10``; the
helpers (physics in SI, number formats, truth records, the writer) are imported from it.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from make_layouts import round_maker, run_round  # noqa: E402
from make_layouts import (ROOT, Made, _db, _retol, creep, creep_truth,  # noqa: E402
                          e, error_truth, force_curve, force_truth, frf, frf_truth, g,
                          layout, table, thermal, thermal_truth)

OUT = ROOT / "tests" / "data" / "layouts_round10"
ROUND10: dict[str, tuple] = {}
R10 = {"heldout_round": 10}


def round10(name, family, note):
    """Register ``fn(rng) -> Made`` as the writer of round-10 file ``name``."""
    return layout(name, family, note, registry=ROUND10)


def _py(x):
    """A float as Python's repr prints it (pandas, csv.writer)."""
    return repr(float(x))


def _mma(x):
    """A machine real as Mathematica's Export writes it (InputForm): shortest round-trip
    digits, a trailing '.' on whole reals ('2.', '0.'), and 'mantissa*^exponent' outside
    1e-5..1e6 ('1.0326223*^-8'), as in the file quoted in Mathematica Stack Exchange
    question 48266 ('1.7467449664329874*^11', '606745.0359163599')."""
    x = float(x)
    if x == 0:
        return "0."
    exp = int(np.floor(np.log10(abs(x))))
    if -5 <= exp < 6:
        text = repr(x)
        return text[:-1] if text.endswith(".0") else text
    mant = np.format_float_positional(x / 10.0 ** exp, unique=True, trim=".")
    return f"{mant}*^{exp}"


def _sheet(x, decimals):
    """A number as Google Sheets shows it in a cell formatted to ``decimals`` places."""
    return f"{float(x):.{decimals}f}"


# ===================================================================== force curves
@round10("agilent_5500_picoview_force.txt", "Agilent/Keysight 5500 PicoView (spectroscopy text)",
         "PicoView 'Export > Text' of a spectroscopy plot: key=value header, "
         "Z (µm) and Deflection (nm)")
def r10_picoview(rng):
    """Agilent (now Keysight) PicoView's text export of a force spectroscopy plot
    (PicoView 1.x user's guide, 'Spectroscopy' and 'Exporting data'; reconstructed: a
    header of 'Name = value' lines with the cantilever's force constant and deflection
    sensitivity, then one block per sweep headed by its direction, columns 'Z (um)' and
    'Deflection (nm)', TAB-separated)."""
    c = force_curve(rng, 90, 90)
    head = ["[Spectroscopy]", "Software = PicoView 1.14", "Mode = Contact",
            f"Force Constant = {g(c.k, 6)} N/m",
            f"Deflection Sensitivity = {g(c.invols * 1e9, 6)} nm/V",
            "Points = 90", ""]
    out = list(head)
    for label, z, d in (("Approach", c.z_a, c.d_a), ("Retract", c.z_r, c.d_r)):
        out += [f"[{label}]", "Z (um)\tDeflection (nm)"]
        out += table([z * 1e6, d * 1e9], fmt=lambda x: g(x, 8)) + [""]
    truth = force_truth(c, "m", digits=8)
    truth["constants_rtol"] = 1e-5
    return Made("\n".join(out) + "\n", {**truth, **R10}, newline="\r\n")


@round10("ntmdt_nova_px_export_header_dfl_na.txt",
         "NT-MDT Nova Px (spectroscopy ASCII with header)",
         "Nova Px 'Export > ASCII' of a curve: '#' info lines, 'Height, nm' and 'DFL, nA'")
def r10_nova_px(rng):
    """NT-MDT Nova Px 'Export to ASCII' of a spectroscopy curve with 'Save header'
    checked (Nova Px user manual, 'Data export'; reconstructed): '#' lines naming the
    curve and the signal, then the two columns, 'Height, nm' and 'DFL, nA' (the
    photodiode's DFL signal in nA, uncalibrated), forward then backward in one sweep.
    Nothing converts nA to a length: a reader must ask for InvOLS or a signal unit."""
    c = force_curve(rng, 80, 80)
    sens = 12.0e-9 / 1e-9                          # nA of DFL per nm of deflection
    z = np.concatenate([c.z_a, c.z_r]) * 1e9
    d = np.concatenate([c.d_a, c.d_r]) * 1e9 * sens
    head = ["# NT-MDT Nova Px 3.4.0", "# Curve: Spectroscopy DFL(Height)",
            "# Points: 160", "# Columns: Height, nm\tDFL, nA"]
    rows = table([z, d], fmt=lambda x: g(x, 7))
    return Made("\n".join(head + rows) + "\n",
                {**error_truth("force", "nA", why="DFL in nA: no sensitivity in the file"),
                 **R10})


@round10("park_xei_force_volume_point.txt", "Park Systems XEI (force volume point export)",
         "XEI force volume: one point's curve with 'Point: (x, y)' and both segments in columns")
def r10_park_fv(rng):
    """Park Systems XEI 'Export > Text' of one point of a force volume (XEI user's
    manual, 'Force Volume Imaging' / 'Export'; reconstructed): header lines naming the
    point and the spring constant, then four TAB-separated columns 'Z Scan (um)',
    'Force (nN)' for the extend then the retract, side by side, the shorter padded."""
    c = force_curve(rng, 100, 90)
    head = ["Force Volume Data", "Point: (12, 7) of (32, 32)", f"Spring Constant: {g(c.k, 6)} N/m",
            "Z Scan(Extend) (um)\tForce(Extend) (nN)\tZ Scan(Retract) (um)\tForce(Retract) (nN)"]
    rows = table([c.z_a * 1e6, c.d_a * c.k * 1e9, c.z_r * 1e6, c.d_r * c.k * 1e9],
                 fmt=lambda x: g(x, 8))
    truth = force_truth(c, "N", invols=False, digits=8)
    truth["constants_rtol"] = 1e-5
    return Made("\n".join(head + rows) + "\n", {**truth, **R10})


@round10("h5py_dump_force_attrs_comments.csv", "h5py-to-CSV lab dump (attributes as comments)",
         "a script dumps an HDF5 group: '# attr = value' lines, then 'segment,z_m,deflection_m'")
def r10_h5py(rng):
    """A lab script turning an HDF5 force curve into CSV with h5py and the csv module
    (h5py docs, 'Attributes': Group.attrs items; reconstructed: a typical script, not
    a fixed format): '# /curve_0007 <attr> = <value>' lines for the group's attributes
    (spring_constant in N/m, invols in m/V), then a header and rows with the segment's
    name in the first column."""
    c = force_curve(rng, 80, 80)
    head = ["# source: run_2024-03-12.h5 /curve_0007", f"# spring_constant = {_py(c.k)}",
            f"# invols = {_py(c.invols)}", "# units: SI", "segment,z_m,deflection_m"]
    rows = []
    for s, z, d in (("approach", c.z_a, c.d_a), ("retract", c.z_r, c.d_r)):
        rows += [f"{s},{_py(a)},{_py(b)}" for a, b in zip(z, d)]
    return Made("\n".join(head + rows) + "\n", {**force_truth(c, "m", digits=15), **R10})


@round10("mathematica_export_csv_force.csv", "Wolfram Mathematica (Export CSV)",
         "Export[\"f.csv\", Prepend[data, {\"z (nm)\", ...}]]: '2.', '1.2345*^-7' numbers")
def r10_mathematica(rng):
    """Mathematica Export["curve.csv", Prepend[data, header]] (Wolfram documentation,
    'CSV (.csv)': a list of lists, strings as they are; reals in InputForm, whole reals
    with a trailing '.', small and large ones in the 'm*^e' form, as quoted in
    Mathematica Stack Exchange question 48266; reconstructed: the threshold of the
    'm*^e' form was not checked against every version).
    Extension in m against deflection in m, a segment column of strings."""
    c = force_curve(rng, 80, 80)
    rows = ["z (m),deflection (m),segment"]
    for s, z, d in (("approach", c.z_a, c.d_a), ("retract", c.z_r, c.d_r)):
        rows += [f"{_mma(a)},{_mma(b)},{s}" for a, b in zip(z, d)]
    return Made("\n".join(rows) + "\n", {**force_truth(c, "m", k=False, invols=False,
                                                        digits=15), **R10})


@round10("aist_nt_smartspm_curve_nm_per_na.txt", "HORIBA/AIST-NT SmartSPM (curve text, nA signal)",
         "'Deflection sensitivity: 31.2 nm/nA' with 'Z, nm' and 'Fn, nA' columns: convert by nm/nA")
def r10_smartspm(rng):
    """A HORIBA (AIST-NT) SmartSPM force curve saved as text (reconstructed: no manual or
    file of it was seen; written as AIST-NT's software labels the normal-force channel
    'Fn' in nA of photodiode current, with the curve's settings as 'name: value unit'
    lines): the deflection sensitivity is stated per nA, so the file converts its
    signal to metres by itself; the spring constant is given."""
    c = force_curve(rng, 90, 90)
    sens = float(g(rng.uniform(20.0, 40.0), 6)) * 1e-9      # m of deflection per nA
    head = ["AIST-NT SmartSPM curve", f"Spring constant: {g(c.k, 6)} N/m",
            f"Deflection sensitivity: {g(sens * 1e9, 6)} nm/nA", "Direction: forward, backward",
            "Z, nm\tFn, nA"]
    z = np.concatenate([c.z_a, c.z_r]) * 1e9
    fn = np.concatenate([c.d_a, c.d_r]) / sens
    rows = table([z, fn], fmt=lambda x: g(x, 9))
    truth = force_truth(c, "m", invols=False, split="turning", digits=8)
    truth["constants_rtol"] = 1e-5
    return Made("\n".join(head + rows) + "\n", {**truth, **R10})


# ===================================================================== frequency responses
@round10("keysight_e5080b_csv_logmag_phase.csv", "Keysight E5080B (ENA vector network analyser)",
         "Save Data > CSV (formatted): '!' header lines, BEGIN CH1_DATA, "
         "'Freq(Hz),S21 Log Mag(dB),S21 Phase(deg)'")
def r10_e5080b(rng):
    """Keysight E5080B 'Save Data As > CSV Formatted Data' of one channel with two
    traces (E5080B help, 'Save Data Formats' > '*.csv': '!' comment lines with the
    instrument and date, 'BEGIN CH1_DATA', a header row of the stimulus and each
    trace's parameter and format, 'END'; reconstructed from the PNA/ENA family's
    documented CSV, not from a file of this model)."""
    f = frf(rng, 120)
    mag, ph = _db(f.h)
    head = ["!CSV A.01.01", "!Keysight Technologies,E5080B,MY59000123,A.15.10.06",
            "!Date: Tuesday, March 12, 2024 10:21:37", "!Source: Standard", "",
            "BEGIN CH1_DATA", "Freq(Hz),S21 Log Mag(dB),S21 Phase(deg)"]
    rows = table([f.freq, mag, ph], fmt=lambda x: e(x, 9), sep=",")
    return Made("\n".join(head + rows + ["END"]) + "\n",
                {**frf_truth(f, digits=9, pick="S21"), **R10}, newline="\r\n")


@round10("tektronix_mso5_bode_plot.csv", "Tektronix 4/5/6 Series MSO (Power analysis Bode plot)",
         "5-PWR Bode plot 'Save > Results (csv)': a title block, "
         "'Frequency (Hz),Gain (dB),Phase (°)'")
def r10_tek_bode(rng):
    """The Bode plot of Tektronix 4/5/6 Series MSOs' power analysis (5-PWR option
    manual, 'Control loop response (Bode) measurement', 'Save measurement results';
    reconstructed): a few 'name,value' rows (the model, the measurement, the amplitude
    profile), a blank row, then a table of frequency, gain in dB and phase in degrees
    with the step number first."""
    f = frf(rng, 100)
    mag, ph = _db(f.h)
    head = ["Model,MSO54", "Measurement,Control Loop Response", "Amplitude Mode,Constant",
            "Amplitude,500 mV", ",", "Step,Frequency (Hz),Gain (dB),Phase (°)"]
    rows = [f"{i + 1},{e(a, 6)},{e(b, 6)},{e(p, 6)}" for i, (a, b, p) in
            enumerate(zip(f.freq, mag, ph))]
    return Made("\n".join(head + rows) + "\n", {**frf_truth(f, digits=6), **R10})


@round10("siglent_sna5000_csv_s21.csv", "Siglent SNA5000 (vector network analyser)",
         "Save > Trace data CSV: '# Siglent' comment lines, 'Frequency,S21 Real,S21 Imag'")
def r10_siglent_sna(rng):
    """Siglent SNA5000A 'Save Trace Data (*.csv)' (SNA5000A user manual, 'Save/Recall >
    Trace data'; reconstructed): comment lines led by '#' naming the instrument and the
    trace format, then stimulus in Hz and the S21 trace in the real/imaginary format."""
    f = frf(rng, 120)
    head = ["# Siglent Technologies,SNA5032A,SNA5XCAD1R0001,1.1.1.2",
            "# Channel 1, Trace 1: S21, Format: Real/Imaginary",
            "Frequency,S21 Real,S21 Imag"]
    rows = table([f.freq, f.h.real, f.h.imag], fmt=lambda x: e(x, 8), sep=",")
    return Made("\n".join(head + rows) + "\n",
                {**frf_truth(f, digits=8, pick="S21"), **R10}, newline="\r\n")


@round10("google_sheets_download_csv_frf.csv", "Google Sheets (File > Download > CSV)",
         "values as displayed, 'Frequency (kHz)', 'Gain (V/V)', 'Phase (rad)', quoted note cell")
def r10_google_sheets(rng):
    """Google Sheets 'File > Download > Comma-separated values' (Google Docs Editors
    help, 'Download a file': the current sheet, values as displayed, quotes around cells
    holding a comma, '\\r\\n' line ends; reconstructed): a quoted note row, then
    frequency in kHz to 4 decimals, gain and phase (rad) to 6 decimals."""
    f = frf(rng, 100)
    rows = ['"Z piezo response, sweep 3",,', "Frequency (kHz),Gain (V/V),Phase (rad)"]
    rows += [f"{_sheet(a / 1e3, 4)},{_sheet(abs(h), 6)},{_sheet(np.angle(h), 6)}"
             for a, h in zip(f.freq, f.h)]
    truth = frf_truth(f, digits=6)
    hmax = float(np.abs(f.h).max())
    _retol(truth, {"freq": 0.05, "real": hmax * 2e-5 + 1e-6, "imag": hmax * 2e-5 + 1e-6})
    return Made("\n".join(rows) + "\n", {**truth, **R10}, newline="\r\n")


@round10("matlab_writetable_complex_column.csv", "MATLAB (writetable, complex column)",
         "writetable(T) of a table with a complex column: 'freq_Hz,H' and cells '0.51-1.2i'")
def r10_matlab_complex(rng):
    """MATLAB writetable(T, 'frf.csv') of a table whose response variable is complex
    (MATLAB documentation, writetable/writematrix: numbers written with up to 15
    significant digits; complex values as 'real+imagi' in one cell; reconstructed)."""
    f = frf(rng, 100)
    rows = ["freq_Hz,H"]
    rows += [f"{g(a, 15)},{g(h.real, 15)}{float(h.imag):+.15g}i" for a, h in zip(f.freq, f.h)]
    return Made("\n".join(rows) + "\n", {**frf_truth(f, digits=14), **R10})


# ===================================================================== creep
@round10("yokogawa_dl850_ascii_csv.csv", "Yokogawa DL850 ScopeCorder (ASCII CSV)",
         "quoted 'name, value per trace' header (TraceName, VUnit, HResolution, "
         "HOffset), no time column")
def r10_yokogawa(rng):
    """A Yokogawa DL850E 'File > Save > ASCII (CSV)' of two channels. The header items
    and their meaning follow Yokogawa's 'ASCII Data File Format' appendix (IM
    DLM3054-01EN App. 3, IM DLM6054-01EN App. 4: HeaderSize, Model, Comment,
    BlockNumber, TraceName, BlockSize, VUnit, SampleRate, HResolution, HOffset, HUnit,
    DisplayBlockSize, DisplayPointNo., Date, Time; 'X-axis value = HResolution x (Data
    No. - 1) + HOffset'); the quoted names and the ', '-separated e-format rows follow
    the example file printed in the DL1540L manual (IM 701510-01E App. 5); the DL850's
    exact spelling was not checked (reconstructed). The time is implied by HResolution;
    CH2 is a strain-gauge channel scaled to µm in the instrument."""
    c = creep(rng, 200, 2.0)
    dt = float(c.t[1] - c.t[0])
    head = ['"HeaderSize", 16', '"Model", "DL850E"', '"Comment", "creep step 5 V"',
            '"BlockNumber", 1', '"TraceName", "CH1", "CH2"', '"BlockSize", 200, 200',
            '"VUnit", "V", "um"', f'"SampleRate", {e(1 / dt, 6)}, {e(1 / dt, 6)}',
            f'"HResolution", {e(dt, 7)}, {e(dt, 7)}', '"HOffset", 0.0000000e+00, 0.0000000e+00',
            '"HUnit", "s", "s"', '"DisplayBlockSize", 200, 200', '"DisplayPointNo.", 1, 1',
            '"Date", "2024/03/12", "2024/03/12"', '"Time", "10:21:37", "10:21:37"']
    rows = [f"{e(u, 6)}, {e(y * 1e6, 6)}" for u, y in zip(c.u, c.y)]
    return Made("\n".join(head + rows) + "\n", {**creep_truth(c, digits=7), **R10},
                newline="\r\n")


@round10("ni_signalexpress_text_log.txt", "NI SignalExpress (Export to text)",
         "'Time' then one column per signal 'Voltage - Dev1_ai0' with a units row")
def r10_signalexpress(rng):
    """NI LabVIEW SignalExpress 'Export > Text' of a recording (SignalExpress help,
    'Exporting data to text files'; reconstructed): a row of signal names, a row of
    units, TAB-separated, time from the start in seconds. The sensor channel has a
    custom scale to µm."""
    c = creep(rng, 200, 2.0)
    rows = ["Time\tVoltage - Dev1_ao0\tDisplacement - Dev1_ai0", "s\tV\tum"]
    rows += table([c.t, c.u, c.y * 1e6], fmt=lambda x: g(x, 9))
    return Made("\n".join(rows) + "\n", {**creep_truth(c, digits=9), **R10},
                newline="\r\n")


@round10("tektronix_mdo3000_csv_math_um.csv", "Tektronix MDO3000 (CSV, probe units)",
         "'Model,MDO3024' info rows, 'TIME,CH1,CH2', CH2 probe units 'um' in 'Vertical Units'")
def r10_mdo3000(rng):
    """A Tektronix MDO3000 'Save Waveform > All displayed (CSV)' (MDO3000 user manual,
    'Saving waveform data'; the info block layout as in the MSO/DPO3000 CSV:
    'Model', 'Firmware Version', blank, 'Waveform Type', 'Point Format', 'Horizontal
    Units', 'Sample Interval', 'Record Length', 'Vertical Units' ... 'Label', 'TIME,CH1,CH2';
    reconstructed). CH2's probe was set to µm per volt so its vertical unit is 'um'."""
    c = creep(rng, 200, 2.0)
    dt = float(c.t[1] - c.t[0])
    head = ["Model,MDO3024", "Firmware Version,1.30", "", "Waveform Type,ANALOG,ANALOG",
            "Point Format,Y,Y", "Horizontal Units,s,s", f"Sample Interval,{e(dt, 6)},{e(dt, 6)}",
            "Record Length,200,200", "Gating,0.0% to 100.0%,0.0% to 100.0%", "",
            "Vertical Units,V,um", "Label,command,sensor", "TIME,CH1,CH2"]
    rows = table([c.t, c.u, c.y * 1e6], fmt=lambda x: e(x, 8), sep=",")
    return Made("\n".join(head + rows) + "\n", {**creep_truth(c, digits=8), **R10},
                newline="\r\n")


@round10("tidy_csv_metadata_columns_creep.csv", "lab tidy CSV (metadata columns repeated)",
         "'sample,run,operator,time_s,voltage_V,displacement_um': constant text/number columns")
def r10_tidy_creep(rng):
    """A 'tidy' CSV as labs write for statistics packages (Wickham, 'Tidy data', J. Stat.
    Softw. 2014: one row per observation, identifying variables repeated on every row;
    reconstructed): sample, run and operator columns repeat on each row before the time,
    command and sensor columns."""
    c = creep(rng, 180, 1.8)
    rows = ["sample,run,operator,time_s,voltage_V,displacement_um"]
    rows += [f"PZT-07,3,mk,{g(t, 9)},{g(u, 9)},{g(y * 1e6, 9)}"
             for t, u, y in zip(c.t, c.u, c.y)]
    return Made("\n".join(rows) + "\n", {**creep_truth(c, digits=9), **R10})


@round10("google_sheets_de_quoted_decimal_comma_creep.csv", "Google Sheets (de-DE locale, CSV)",
         "',' separator kept, values as displayed with a decimal comma, so quoted: \"0,0125\"")
def r10_google_sheets_de(rng):
    """Google Sheets 'Download > CSV' of a sheet in the German locale (Google Docs
    Editors help, 'Download a file' and 'Change a spreadsheet's locale': the download
    writes values as displayed; the separator stays ','; a cell holding a comma is
    quoted; reconstructed): every number shown with a decimal comma is quoted."""
    c = creep(rng, 160, 1.6)
    rows = ["Zeit (s),Spannung (V),Weg (µm)"]
    rows += [",".join(f'"{_sheet(v, n).replace(".", ",")}"' for v, n in
                      ((t, 4), (u, 3), (y * 1e6, 5))) for t, u, y in zip(c.t, c.u, c.y)]
    truth = creep_truth(c)
    _retol(truth, {"t": 5e-5, "u": 5e-4, "y": 5e-12})
    return Made("\n".join(rows) + "\n", {**truth, **R10}, newline="\r\n")


@round10("hioki_memory_hicorder_text.csv", "HIOKI Memory HiCorder (text save)",
         "quoted NUM_SIGS, INTERVAL, VERT_UNITS (µm as '~um'), SIGNAL rows, "
         "'\"DATA\"', then '+0.000E+00' rows")
def r10_hioki(rng):
    """A HIOKI Memory HiCorder's text save (HIOKI 8860-50 user manual, 10.6 'Example of
    Saving Data', and the 8826/8841 manuals' 'Text data store example', followed as
    printed there): quoted '"NAME", value' rows COMMENT, DATE, TIME, NUM_SIGS,
    INTERVAL, HORZ_UNITS, VERT_UNITS, SIGNAL, then '"DATA"' and signed e-format rows
    with the time first. The manual's character conversion writes µ as '~u', so the
    displacement channel's unit (scaled to µm in the instrument) is '~um'."""
    c = creep(rng, 200, 2.0)
    dt = float(c.t[1] - c.t[0])
    head = ['"COMMENT","8860 MEM DATA"', '"DATE","03-12-2024"', '"TIME","10:21:37.590"',
            '"NUM_SIGS",3', f'"INTERVAL",{float(dt):+.5E}', '"HORZ_UNITS","s"',
            '"VERT_UNITS","s","V","~um"', '"SIGNAL","TIME","A1_1","A1_2"', '"DATA"']
    rows = [f" {t:+.9E},{u:+.4E},{y * 1e6:+.4E}" for t, u, y in zip(c.t, c.u, c.y)]
    return Made("\n".join(head + rows) + "\n", {**creep_truth(c, digits=5), **R10},
                newline="\r\n")


# ===================================================================== thermal spectra
@round10("moku_go_spectrum_vrthz.csv", "Liquid Instruments Moku:Go (Spectrum Analyzer)",
         "'%' comment header, '% Frequency (Hz), Channel 1 (V/rtHz)'; ASD in V/√Hz")
def r10_moku_go_spectrum(rng):
    """A Moku:Go Spectrum Analyzer export to CSV with the 'V/√Hz' scale (Liquid
    Instruments, Moku:Go Spectrum Analyzer manual, 'Units' and 'Exporting data': '%'
    comment lines with the instrument, date and settings, the last naming the columns;
    reconstructed): an amplitude density of the deflection signal in V/√Hz."""
    th = thermal(rng)
    head = ["% Moku:Go Spectrum Analyzer", "% Acquired 2024-03-12 T 10:21:37 +0100",
            "% Channel 1, DC coupling, 10 Vpp range, RBW 10 Hz, Blackman-Harris window",
            "% Frequency (Hz), Channel 1 (V/rtHz)"]
    rows = table([th.freq, np.sqrt(th.psd_m) / th.invols], fmt=lambda x: e(x, 10), sep=", ")
    return Made("\n".join(head + rows) + "\n",
                {**thermal_truth(th, unit="V^2/Hz", digits=10, k=False, invols=False,
                                 temperature=False), **R10})


@round10("digilent_waveforms_spectrum_dbv.csv", "Digilent WaveForms (Spectrum Analyzer)",
         "'#Digilent WaveForms Spectrum Analyzer' header, "
         "'Frequency (Hz),Trace 1 (dBV)': dB per bin")
def r10_waveforms_spectrum(rng):
    """An Analog Discovery's WaveForms Spectrum Analyzer 'Export' (Digilent WaveForms
    reference manual, 'Spectrum Analyzer > Export'; reconstructed): '#' lines with the
    device and settings, then frequency and a trace in dBV (per bin, not per hertz:
    the resolution bandwidth is only in the header). A density needs the RBW and the
    window's noise bandwidth: a reader must refuse rather than guess."""
    th = thermal(rng)
    head = ["#Digilent WaveForms Spectrum Analyzer", "#Device Name: Discovery2",
            "#Date Time: 2024-03-12 10:21:37.000", "#Channel 1: Range: 1 V/div",
            "#Window: FlatTop, RBW: 32.7 Hz", "Frequency (Hz),Trace 1 (dBV)"]
    level = 10 * np.log10(th.psd_m / th.invols ** 2 * 32.7)
    rows = table([th.freq, level], fmt=lambda x: g(x, 8), sep=",")
    return Made("\n".join(head + rows) + "\n",
                {**error_truth("thermal", "dBV", why="a level per bin, not a density"),
                 **R10})


@round10("park_xei_thermal_tune_text.txt", "Park Systems XEI (thermal tune export)",
         "XEI thermal tune 'Export': 'Spring Constant'/'Temperature' lines, "
         "'Frequency(kHz)\\tPSD(nm^2/Hz)'")
def r10_park_thermal(rng):
    """Park Systems' thermal tune (XEP/SmartScan 'Spring constant calibration', exported
    from XEI as text; reconstructed): the result of the calibration as 'Name: value
    unit' lines, then frequency in kHz and the calibrated PSD in nm²/Hz."""
    th = thermal(rng)
    head = ["Thermal Tune", f"Spring Constant: {g(th.k, 7)} N/m",
            f"Deflection Sensitivity: {g(th.invols * 1e9, 7)} nm/V",
            f"Temperature: {g(th.temperature, 7)} K", "Frequency(kHz)\tPSD(nm^2/Hz)"]
    rows = table([th.freq / 1e3, th.psd_m * 1e18], fmt=lambda x: e(x, 7))
    truth = thermal_truth(th, unit="m^2/Hz", digits=7)
    return Made("\n".join(head + rows) + "\n", {**truth, **R10}, newline="\r\n")


@round10("tidy_csv_metadata_columns_thermal.csv", "lab tidy CSV (constants as columns)",
         "'cantilever,k_N_per_m,invols_nm_per_V,T_K,f_Hz,psd_V2_per_Hz': constants on every row")
def r10_tidy_thermal(rng):
    """A tidy CSV of thermal spectra written for R/pandas analysis (Wickham 2014, as
    above; reconstructed): the cantilever's name, spring constant, InvOLS and
    temperature are columns repeated on every row beside frequency and PSD. The
    constants are in the file (as columns, not a header)."""
    th = thermal(rng)
    rows = ["cantilever,k_N_per_m,invols_nm_per_V,T_K,f_Hz,psd_V2_per_Hz"]
    rows += [f"CL-12,{g(th.k, 8)},{g(th.invols * 1e9, 8)},{g(th.temperature, 8)},"
             f"{g(a, 10)},{g(b, 10)}" for a, b in zip(th.freq, th.psd_m / th.invols ** 2)]
    return Made("\n".join(rows) + "\n", {**thermal_truth(th, unit="V^2/Hz", digits=10), **R10})


@round10("h5py_dump_thermal_two_datasets.txt",
         "h5py-to-text lab dump (numpy.savetxt of two datasets)",
         "numpy.savetxt of f['freq'], f['psd'] with header from attrs: '# psd units: m**2/Hz'")
def r10_h5py_thermal(rng):
    """A lab script dumping two HDF5 datasets with h5py and numpy.savetxt (h5py docs,
    Dataset.attrs; numpy docs, savetxt with a multi-line header, each line prefixed by
    '# '; reconstructed): attribute lines with units written the Python way
    ('m**2/Hz'), then 'freq psd' names and the columns."""
    th = thermal(rng)
    header = ["# file: tune_0042.h5", "# freq units: Hz", "# psd units: m**2/Hz",
              f"# spring_constant: {_py(th.k)} N/m", "# freq psd"]
    rows = table([th.freq, th.psd_m], fmt=lambda x: f"{float(x):.18e}", sep=" ")
    return Made("\n".join(header + rows) + "\n",
                {**thermal_truth(th, unit="m^2/Hz", digits=15, invols=False,
                                 temperature=False), **R10})


@round10("audacity_plot_spectrum_export.txt", "Audacity (Plot Spectrum > Export)",
         "'Frequency (Hz)\\tLevel (dB)': dB re full scale per bin, no density, no reference")
def r10_audacity(rng):
    """Audacity's 'Analyze > Plot Spectrum > Export...' of a recorded deflection signal
    (Audacity manual, 'Plot Spectrum': the export is a text file of two TAB-separated
    columns, 'Frequency (Hz)' and 'Level (dB)'; the level is in dB relative to full
    scale, per FFT bin, with the window and size only in the dialog). Nothing gives a
    density in V²/Hz or m²/Hz: a reader must refuse rather than guess."""
    th = thermal(rng)
    level = 10 * np.log10(th.psd_m / th.invols ** 2 * 10.77 / 4.0)
    rows = ["Frequency (Hz)\tLevel (dB)"] + table([th.freq, level], fmt=lambda x: f"{x:.6f}")
    return Made("\n".join(rows) + "\n",
                {**error_truth("thermal", "Level", why="dB re full scale per bin"), **R10})


# ===================================================================== writing
make_round10 = round_maker(10, ROUND10, OUT)


if __name__ == "__main__":
    run_round(make_round10, OUT)
