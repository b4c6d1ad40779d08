"""Write tests/data/layouts_round12/: the twelfth held-out round of issue 14's measure.

    python scripts/make_layouts_round12.py [OUTDIR]    (default tests/data/layouts_round12)

Small files of AFM software exports (Optics11 Pavone, WITec alpha300, Nanosurf Studio,
NanoScope Analysis 3, Park SmartAnalysis and SmartScan, Oxford Instruments Asylum AR16,
NanoMagnetics ezAFM, JPK DP 8 of a CellHesion, Nanonis Mimea, NanoScope 9 thermal tune,
NT-MDT Nova Px, HORIBA SmartSPM), of lab instruments (Zurich Instruments MFLI, SR865A,
Siglent SVA, Rigol DHO Bode, Keysight FieldFox, PicoLog 6, NI DIAdem and FlexLogger,
Keithley DMM6500) and of lab tools (pandas ``float_format`` / ``na_rep`` /
``index_label``, MATLAB ``writetable`` with VariableUnits, readr ``write_csv``,
data.table ``fwrite``, Igor ``Save/G/W``, Excel "Formatted Text (Space delimited)" .prn
and de-AT "CSV UTF-8", Origin "Export ASCII" with Long Name / Units / Comments / Sparklines
rows, LibreOffice "quote all text cells"), in variants no earlier folder holds
(tests/data/layouts*/), eight of each of the four kinds.

They were written from manuals and public documentation BEFORE afmid's readers were
changed for them, and measured on a frozen reader first (afmid at 6ab1661).  As in
scripts/make_layouts.py, a writer's docstring says where its layout was learnt;
"reconstructed" means the layout follows the documented options but was not checked
against a file of that program, so it may differ from a given version in details a
general reader must absorb.  No code was copied.

The truth schema is make_layouts.py's held-out truth with ``heldout_round: 12``; the
helpers (physics in SI, number formats, truth records, the writer) are imported from it.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from make_layouts import round_maker, run_round  # noqa: E402
from make_layouts import (NANOSCOPE_HEADER, ROOT, Made, _db, _retol,  # noqa: E402
                          creep, creep_truth, e, eng, error_truth, force_curve,
                          force_truth, frf, frf_truth, g, layout, table, thermal,
                          thermal_truth)

OUT = ROOT / "tests" / "data" / "layouts_round12"
ROUND12: dict[str, tuple] = {}
R12 = {"heldout_round": 12}


def round12(name, family, note):
    """Register ``fn(rng) -> Made`` as the writer of round-12 file ``name``."""
    return layout(name, family, note, registry=ROUND12)


def _py(x):
    """A float as Python's repr prints it (pandas, readr: shortest round trip)."""
    return repr(float(x))


def _shortest(x):
    """A double as readr writes it: the shortest exact digits, no '.0' on whole numbers."""
    text = _py(x)
    return text[:-2] if text.endswith(".0") else text


def _done(head, rows, truth, **kw):
    """A Made from header lines, data lines and a truth record of this round."""
    return Made("\n".join(head + rows) + "\n", {**truth, **R12}, **kw)


# ===================================================================== force curves
@round12("optics11_pavone_indentation.txt", "Optics11 Pavone (indentation text export)",
         "Chiaro/Pavone text: 'k (N/m)\\t0.123' and profile lines in latin-1, then "
         "'Time (s)\\tLoad (uN)\\tIndentation (nm)\\tCantilever (nm)\\tPiezo (nm)"
         "\\tAuxiliary'")
def r12_pavone(rng):
    """Optics11 Pavone's per-indentation text export (the layout of the Optics11 Chiaro
    V3.5 export bundled with the MIT-licensed afmformats tests,
    tests/data/fmt-chiaro-txt_AEBP1_Indentation_002.zip here: a date line, the well and
    position lines, 'k (N/m)', 'Tip radius (um)', 'Calibration factor', the device and
    profile lines in latin-1 ('µ' is byte 0xB5), then a TAB table with time, load,
    indentation, cantilever deflection, piezo and an auxiliary input; the Pavone's well
    lines are reconstructed).  One sweep: approach then retract, split at the turning
    point.  The file measures the deflection (the interferometer); the load is k times it."""
    c = force_curve(rng, 110, 110)
    k = round(c.k, 3)
    z = np.concatenate([c.z_a, c.z_r])
    d = np.concatenate([c.d_a, c.d_r])
    t = np.concatenate([c.t_a, c.t_r])
    ind = np.clip(z - d - 0.65 * z.max(), 0.0, None)
    head = ["Date\t12/03/2024\tTime\t10:21:37\tStatus\tOK", "Plate_96_A03",
            "Well (#)\tA03\tPoint (#)\t1\tIndentation (#)\t1",
            "X-position (um)\t5314.320", "Y-position (um)\t5500.880",
            "Z-position (um)\t6833.680", "Z surface (um)\t6838.680", "",
            f"k (N/m)\t{k:.3f}", "Tip radius (um)\t9.500", "Calibration factor\t2.809", "",
            "Device:\tPavone", "Software version: V2.1.0", "",
            "Control mode: Displacement", "Measurement: Indentation", "", "Profile:",
            "Max load (µN)\t0.050", "Piezo speed  (µm/s)\t2.000", "", "Model: Hertz",
            "E[eff] (Pa)\t1562.009", "Comment: ", "",
            "Time (s)\tLoad (uN)\tIndentation (nm)\tCantilever (nm)\tPiezo (nm)\tAuxiliary"]
    aux = rng.normal(-0.003, 2e-4, len(z))
    rows = [f"{a:.6f}\t{b:.6f}\t{i:.6f}\t{dd:.6f}\t{zz:.6f}\t{x:.6f}" for a, b, i, dd, zz, x
            in zip(t, d * k * 1e6, ind * 1e9, d * 1e9, z * 1e9, aux)]
    truth = force_truth(c, "m", invols=False, split="turning", digits=9)
    _retol(truth, {"z": 6e-16, "signal": 6e-16})
    truth["constants"]["spring_constant"] = k
    return _done(head, rows, truth, encoding="latin-1", newline="\r\n")


@round12("witec_alpha300_force_distance.txt", "WITec alpha300 (Project FIVE table export)",
         "'[Header]' 'Key [unit] = value' lines, '[Data]', side by side "
         "'Z Approach [µm]\\tDeflection Approach [nm]\\tZ Retract [µm]"
         "\\tDeflection Retract [nm]'")
def r12_witec(rng):
    """WITec Project FIVE 'File > Export > Table' of an alpha300 force-distance curve
    (reconstructed from the WITec Project manual's description of the ASCII table
    export: a '[Header]' section of 'Name = value' lines with the unit in brackets in
    the name, a '[Data]' section, then one column pair per curve named by the graph's
    axis captions; the approach and retract curves are exported side by side, the
    retract shorter, padded with empty cells)."""
    c = force_curve(rng, 100, 80)
    head = ["[Header]", "FileName = C:\\WITec\\Data\\FDC_003.wip", "GraphName = FDC 003",
            "SectionName = Force Distance Curve", f"Spring Constant [N/m] = {g(c.k, 6)}",
            f"Deflection Sensitivity [nm/V] = {g(c.invols * 1e9, 6)}",
            "Approach Velocity [µm/s] = 1.000", "", "[Data]",
            "Z Approach [µm]\tDeflection Approach [nm]\tZ Retract [µm]"
            "\tDeflection Retract [nm]"]
    rows = table([c.z_a * 1e6, c.d_a * 1e9, c.z_r * 1e6, c.d_r * 1e9], fmt=lambda x: g(x, 8))
    truth = force_truth(c, "m", digits=8)
    truth["constants_rtol"] = 1e-5
    return _done(head, rows, truth, encoding="cp1252", newline="\r\n")


@round12("nanosurf_studio_spectroscopy.csv", "Nanosurf Studio (spectroscopy CSV export)",
         "'# key: value unit' lines, 'Segment,Time [s],Z-Axis Sensor [m],Deflection [V]' "
         "with Approach/Pause/Retract labels in the first column")
def r12_nanosurf_studio(rng):
    """Nanosurf Studio (DriveAFM, CoreAFM; 2021 and later) 'Export > CSV' of a
    spectroscopy measurement (reconstructed from the Nanosurf Studio documentation's
    description of spectroscopy segments - approach, pause, retract - and its CSV
    export of the segment channels in SI base units with the unit in brackets; the
    calibration values as '#' lines).  A pause of 20 points at the turning point is in
    the file: it belongs to neither segment."""
    c = force_curve(rng, 90, 90)
    pause_t = c.t_a[-1] + np.linspace(0.0, 1e-3, 22)[1:-1]
    pause_d = c.d_a[-1] + rng.normal(0, 0.3e-9, 20)
    head = ["# Nanosurf Studio 12.2.1 - Spectroscopy export",
            f"# Spring constant: {g(c.k, 6)} N/m",
            f"# Deflection sensitivity: {g(c.invols, 6)} m/V",
            "# Segments: Approach, Pause, Retract",
            "Segment,Time [s],Z-Axis Sensor [m],Deflection [V]"]
    rows = []
    for label, t, z, d in (("Approach", c.t_a, c.z_a, c.d_a),
                           ("Pause", pause_t, np.full(20, c.z_a[-1]), pause_d),
                           ("Retract", c.t_r, c.z_r, c.d_r)):
        rows += [f"{label},{e(a, 8)},{e(b, 8)},{e(x / c.invols, 8)}"
                 for a, b, x in zip(t, z, d)]
    truth = force_truth(c, "V", digits=9, time=True)
    truth["constants_rtol"] = 1e-5
    return _done(head, rows, truth)


@round12("nanoscope_analysis3_ascii_paren_units.txt",
         "Bruker NanoScope Analysis 3.0 (force curve ASCII, units in parentheses)",
         "NanoScope text header, then 'Height Sensor(nm) Ex\\tHeight Sensor(nm) Rt\\t"
         "Deflection(nm) Ex\\tDeflection(nm) Rt'")
def r12_nanoscope3(rng):
    """NanoScope Analysis 3.0 'Export > Force Curve (ASCII)' with 'Include header' on
    (reconstructed: the 1.x/2.x exports write 'Calc_Ramp_Ex_nm' style names, the
    Bruker NanoScope Analysis 3.0 user guide shows the channel with its unit in
    parentheses and the segment after a space; the header is the NanoScope force
    file's list as in scripts/make_layouts.py).  The measured height sensor falls as
    the tip approaches: a height, negated to an extension."""
    c = force_curve(rng, 100, 100)
    h0 = 2.5e-6
    head = [NANOSCOPE_HEADER.format(sens=c.invols * 1e9, n=len(c.z_a), k=c.k)]
    names = ["Height Sensor(nm) Ex", "Height Sensor(nm) Rt", "Deflection(nm) Ex",
             "Deflection(nm) Rt"]
    rows = ["\t".join(names)] + table([(h0 - c.z_a) * 1e9, (h0 - c.z_r) * 1e9, c.d_a * 1e9,
                                       c.d_r * 1e9], fmt=lambda x: g(x, 9))
    truth = force_truth(c, "m", z_offset=-h0, digits=9)
    return _done(head, rows, truth, newline="\r\n")


@round12("park_smartanalysis_force_blocks.csv", "Park Systems SmartAnalysis (F-D curve CSV)",
         "'Spring Constant,0.41,N/m' rows, 'Approach' and 'Retract' title lines each over "
         "'Z Scanner,Force' and 'um,nN' rows")
def r12_park_smartanalysis(rng):
    """Park SmartAnalysis 'Export > CSV' of one F-D spectroscopy point (reconstructed
    from the SmartAnalysis user manual's export options: the cantilever's parameters
    as 'name,value,unit' rows, then one block per segment: the segment's name on a line
    of its own, a names row and a units row).  The force is in nN: k is in the file,
    the InvOLS too."""
    c = force_curve(rng, 90, 90)
    head = ["Park Systems SmartAnalysis,1.6.1", "Source,FD_0007.tiff",
            f"Spring Constant,{g(c.k, 6)},N/m",
            f"Deflection Sensitivity,{g(c.invols * 1e9, 6)},nm/V",
            ""]
    rows = []
    for label, z, d in (("Approach", c.z_a, c.d_a), ("Retract", c.z_r, c.d_r)):
        rows += [label, "Z Scanner,Force", "um,nN"]
        rows += table([z * 1e6, d * c.k * 1e9], fmt=lambda x: g(x, 8), sep=",")
        rows.append("")
    truth = force_truth(c, "N", digits=8)
    truth["constants_rtol"] = 1e-5
    return _done(head, rows, truth, newline="\r\n")


@round12("asylum_ar16_force_csv_indexes.csv",
         "Oxford Instruments Asylum Research AR16 (force curve CSV export)",
         "'# Key: value' lines from the wave note incl. 'Indexes: 0,99,199', then "
         "'Raw (m),Defl (m),ZSnsr (m)' for the whole curve")
def r12_ar16(rng):
    """Asylum Research AR16 (Igor Pro 9; Cypher and MFP-3D) Force Review 'Export to
    CSV' (reconstructed: the wave note keys SpringConstant, InvOLS, Indexes and
    Direction are those of the Asylum .ibw notes in ../shared/data/real, written as
    '# Key: value' lines; the columns are the force waves Raw, Defl and ZSnsr in SI
    with their units).  The whole curve in one table: 'Indexes: 0,99,199' gives the
    end of each segment; ZSnsr falls on approach (a height)."""
    c = force_curve(rng, 100, 100)
    h0 = 1.2e-6
    raw = np.concatenate([c.z_a, c.z_r]) * 1.02
    zs = h0 - np.concatenate([c.z_a, c.z_r])
    d = np.concatenate([c.d_a, c.d_r])
    head = ["# ForceNote: Force0012", f"# SpringConstant: {g(c.k, 9)}",
            f"# InvOLS: {g(c.invols, 9)}", "# Indexes: 0,99,199", "# Direction: 1,-1",
            "# NumPtsPerSec: 2000", "Raw (m),Defl (m),ZSnsr (m)"]
    rows = table([raw, d, zs], fmt=lambda x: g(x, 10), sep=",")
    truth = force_truth(c, "m", z_offset=-h0, digits=10)
    return _done(head, rows, truth)


@round12("nanomagnetics_ezafm_spectroscopy.txt",
         "NanoMagnetics Instruments ezAFM (spectroscopy text)",
         "'Key : value' header, '----' rule, "
         "'Z Fwd (nm)  Def Fwd (nA)  Z Bwd (nm)  Def Bwd (nA)'"
         " space-aligned: the deflection is a photodiode current")
def r12_ezafm(rng):
    """NanoMagnetics ezAFM 'Spectroscopy > Save as text' (reconstructed from the ezAFM
    user manual's spectroscopy chapter: the signal of a force curve is the photodiode's
    vertical difference current, shown in nA, against the scanner's z in nm, forward and
    backward; written as 'Key : value' lines, a rule and space-aligned columns).  The
    deflection in a current cannot be made a length or a force without the detector's
    sensitivity, which the file does not give: a reader must refuse naming it."""
    c = force_curve(rng, 90, 90)
    head = ["NanoMagnetics Instruments ezAFM+ Spectroscopy", "Date : 12.03.2024 10:21",
            f"Spring Constant : {g(c.k, 4)} N/m", "Points : 90", "-" * 48,
            f"{'Z Fwd (nm)':>14}{'Def Fwd (nA)':>14}{'Z Bwd (nm)':>14}{'Def Bwd (nA)':>14}"]
    cur = 1 / (c.invols * 1e9) * 2.0
    rows = ["".join(f"{g(x, 7):>14}" for x in cells) for cells in
            zip(c.z_a * 1e9, c.d_a * 1e9 * cur, c.z_r * 1e9, c.d_r * 1e9 * cur)]
    return _done(head, rows, error_truth("force", "Def Fwd", why="the deflection is a "
                                         "photodiode current (nA); no sensitivity"))


@round12("jpk_cellhesion_dp8_csv_export.csv", "Bruker JPK CellHesion 200 (DP 8 CSV export)",
         "'# key: value' lines, then 'Segment,Height (measured) [m],Vertical Deflection [N],"
         "Series Time [s]' with extend/retract labels")
def r12_cellhesion(rng):
    """JPK Data Processing 8 (Bruker) 'Export > Processed curves' with the CSV format of a
    CellHesion 200 curve (reconstructed: DP's text export writes '# key: value' lines -
    springConstant, sensitivity - before the data, as in scripts/make_layouts.py's JPK
    writers; the CSV option here writes one header row of the channels' display names
    with their units in brackets and the segment's name as a column).  The CellHesion's
    capacitive height sensor falls on approach (a height); the deflection is calibrated
    to force."""
    c = force_curve(rng, 100, 100)
    h0 = 50e-6
    head = ["# instrument: CellHesion 200", "# software: JPK Data Processing 8.0.70",
            f"# springConstant: {g(c.k, 8)}", f"# sensitivity: {g(c.invols, 8)}",
            "Segment,Height (measured) [m],Vertical Deflection [N],Series Time [s]"]
    rows = []
    for label, z, d, t in (("extend", c.z_a, c.d_a, c.t_a), ("retract", c.z_r, c.d_r, c.t_r)):
        rows += [f"{label},{g(h0 - a, 12)},{g(b * c.k, 10)},{g(x, 10)}"
                 for a, b, x in zip(z, d, t)]
    truth = force_truth(c, "N", z_offset=-h0, digits=10, time=True)
    truth["arrays"]["approach.z"] = (c.z_a - h0, 5e-16)
    truth["arrays"]["retract.z"] = (c.z_r - h0, 5e-16)
    return _done(head, rows, truth)


# ===================================================================== frequency responses
@round12("zi_mfli_sweeper_csv_header_units.csv",
         "Zurich Instruments MFLI (LabOne 24 Sweeper 'Save CSV', headers with units)",
         "';' CSV, 'frequency [Hz];demod 1 R [V];demod 1 Phase [deg];demod 1 X [V];"
         "demod 1 Y [V]', one sweep")
def r12_zi_mfli(rng):
    """LabOne 24.x Sweeper 'Save > CSV' with the 'header with units' export option on
    (reconstructed from the LabOne user manual's 'Saving Data' section: ';' as the
    default separator, one column per signal, here named by the display name and the
    unit in brackets instead of the node path of older versions).  R, Phase, X and Y of
    demodulator 1: the same response twice."""
    f = frf(rng, 120)
    rows = ["frequency [Hz];demod 1 R [V];demod 1 Phase [deg];demod 1 X [V];demod 1 Y [V]"]
    rows += [";".join([g(a, 12), g(abs(h), 10), g(np.degrees(np.angle(h)), 10),
                       g(h.real, 10), g(h.imag, 10)]) for a, h in zip(f.freq, f.h)]
    return _done([], rows, frf_truth(f, digits=9))


@round12("sr865_chart_save_time_xy_freq.csv", "Stanford Research SR865A (USB chart save)",
         "front-panel 'Save Data' of the strip chart: 'Time (s),X (V),Y (V),FInt (Hz)' "
         "during a frequency scan: the time comes first")
def r12_sr865(rng):
    """SR865A 'Save Data' to a USB stick of the strip chart during a reference frequency
    scan (SR865A manual, 'Scan' and 'Chart display': the chart can show X, Y and the
    internal reference frequency FInt; the CSV layout - a time column first, one column
    per chart trace with its unit - is reconstructed).  The frequency is the last column,
    the first is the time: a reader must take FInt as the frequency axis."""
    f = frf(rng, 100)
    t = np.arange(len(f.freq)) * 0.3
    rows = ["Time (s),X (V),Y (V),FInt (Hz)"]
    rows += table([t, f.h.real, f.h.imag, f.freq], fmt=lambda x: e(x, 7), sep=",")
    return _done([], rows, frf_truth(f, digits=8), newline="\r\n")


@round12("siglent_sva1000x_vna_trace_blocks.csv",
         "Siglent SVA1000X (VNA mode, trace CSV blocks)",
         "one block per trace: 'Trace 1,S21,Log Mag' / 'Trace 2,S21,Phase' title lines each "
         "over 'Frequency(Hz),Value'")
def r12_siglent_sva(rng):
    """Siglent SVA1015X in VNA mode, 'Save > Trace Data (CSV)' of two traces of S21
    (reconstructed from the SVA1000X user manual's file formats: a few instrument lines,
    then per trace a title line naming the trace, its parameter and its format, a
    names row and one row per point; the unit of the value follows from the format).
    The magnitude is in one block and the phase in the next, on the same frequencies."""
    f = frf(rng, 101, f_lo=1e3, f_hi=1e6)
    mag, pha = _db(f.h)
    head = ["Siglent Technologies,SVA1015X,SVA1XEBX1R1234,3.2.2.5.2", "Mode,VNA",
            "Start Frequency(Hz),1000", "Stop Frequency(Hz),1000000", "Points,101", ""]
    rows = []
    for i, (fmt, values) in enumerate((("Log Mag", mag), ("Phase", pha))):
        rows += [f"Trace {i + 1},S21,{fmt}", "Frequency(Hz),Value"]
        rows += table([f.freq, values], fmt=lambda x: e(x, 9), sep=",")
        rows.append("")
    return _done(head, rows, frf_truth(f, digits=9), newline="\r\n")


@round12("rigol_dho_bode_plot.csv", "Rigol DHO800/900 (Bode plot CSV)",
         "'No.,Freq(Hz),Amp(dB),Phase(°)' with an index first, °, UTF-8")
def r12_rigol_bode(rng):
    """Rigol DHO800/DHO900 'Bode > Save > CSV' (reconstructed from the DHO800 user
    guide's Bode plot chapter: a table of the point number, the frequency, the gain in
    dB and the phase in degrees, as its on-screen table shows them)."""
    f = frf(rng, 80, f_lo=10.0, f_hi=1e5)
    mag, pha = _db(f.h)
    rows = ["No.,Freq(Hz),Amp(dB),Phase(°)"]
    rows += [f"{i + 1},{g(a, 8)},{g(m, 8)},{g(p, 8)}"
             for i, (a, m, p) in enumerate(zip(f.freq, mag, pha))]
    return _done([], rows, frf_truth(f, digits=7), newline="\r\n")


@round12("pandas_float_format_na_rep_frf.csv",
         "pandas (to_csv with float_format, na_rep, index_label)",
         "df.to_csv(float_format='%.6e', na_rep='NA', index_label='freq_Hz'): "
         "'freq_Hz,mag,phase_deg,coherence' with NA coherence cells")
def r12_pandas_frf(rng):
    """pandas ``df.to_csv('frf.csv', float_format='%.6e', na_rep='NA',
    index_label='freq_Hz')`` of a frame indexed by the frequency (pandas API
    reference, DataFrame.to_csv: ``index_label`` names the index column,
    ``float_format`` formats every float, ``na_rep`` writes missing values).  The
    magnitude is a ratio (no unit); the coherence, missing below 200 Hz, is not a
    response column."""
    f = frf(rng, 120)
    pha = np.degrees(np.angle(f.h))
    coh = np.where(f.freq < 200.0, np.nan, 0.98 + rng.uniform(0, 0.02, len(f.freq)))
    cell = lambda x: "NA" if np.isnan(x) else f"{x:.6e}"  # noqa: E731
    rows = ["freq_Hz,mag,phase_deg,coherence"]
    rows += [",".join(cell(x) for x in (a, abs(h), p, q))
             for a, h, p, q in zip(f.freq, f.h, pha, coh)]
    return _done([], rows, frf_truth(f, digits=7))


@round12("matlab_writetable_variableunits_lost.csv",
         "MATLAB (writetable of a table with VariableUnits)",
         "T.Properties.VariableUnits = {'kHz','dB','deg'}; writetable(T): "
         "'Frequency,Gain,Phase' "
         "only: the units are not written")
def r12_matlab_units(rng):
    """MATLAB ``T.Properties.VariableUnits = {'kHz','dB','deg'}; writetable(T,
    'frf.csv')`` (MATLAB documentation, writetable: a text file gets the variable names
    as its first line; the VariableUnits and VariableDescriptions properties are not
    written to text files).  The file truly lacks the units: the frequency in kHz read
    as Hz would be wrong by 1000, so a reader must refuse and ask for them."""
    f = frf(rng, 100)
    mag, pha = _db(f.h)
    rows = ["Frequency,Gain,Phase"]
    rows += table([f.freq / 1e3, mag, pha], fmt=lambda x: g(x, 15), sep=",")
    return _done([], rows, error_truth("frf", "Frequency", "units=",
                                       why="writetable drops VariableUnits"))


@round12("r_readr_write_csv_frf.csv", "R readr (write_csv)",
         "readr::write_csv(df): 'frequency_kHz,real,imag', shortest floats, NA, no quotes")
def r12_readr(rng):
    """R ``readr::write_csv(df, 'frf.csv')`` (readr reference, write_csv: ',' separator,
    no row names, no quotes unless needed, doubles in their shortest exact form, 'NA'
    for missing).  A lab frame with the frequency in kHz and the response as real and
    imaginary parts."""
    f = frf(rng, 100)
    rows = ["frequency_kHz,real,imag"]
    rows += [",".join(_shortest(x) for x in (a / 1e3, h.real, h.imag))
             for a, h in zip(f.freq, f.h)]
    return _done([], rows, frf_truth(f, digits=14))


@round12("keysight_fieldfox_na_csv.csv", "Keysight FieldFox (NA mode, Save Data CSV)",
         "'!' lines, 'BEGIN NA' ... 'END', 'Freq,S21 Log Mag (dB),S21 Phase (deg)' inside")
def r12_fieldfox(rng):
    """Keysight FieldFox N99xxB in NA mode, 'Save/Recall > Save Data as CSV' of two
    traces (reconstructed from the FieldFox user's guide, 'Save data': '!' comment lines
    with the model, date and settings, then the data between 'BEGIN <mode>' and 'END',
    a names row with each trace's measurement, format and unit)."""
    f = frf(rng, 101, f_lo=30e3, f_hi=3e6)
    mag, pha = _db(f.h)
    head = ["!Keysight Technologies,N9914B,MY57123456,A.12.55",
            "!Date: Tuesday, 12 March 2024 10:21:37", "!Mode: NA",
            "!Frequency Range: 30 kHz - 3 MHz", "!Source Power: High", "!Averaging: 4",
            "BEGIN NA", "Freq,S21 Log Mag (dB),S21 Phase (deg)"]
    rows = table([f.freq, mag, pha], fmt=lambda x: e(x, 9), sep=",") + ["END"]
    return _done(head, rows, frf_truth(f, digits=9), newline="\r\n")


# ===================================================================== creep records
@round12("picolog6_csv_creep.csv", "Pico Technology PicoLog 6 (CSV export)",
         "UTF-8 BOM, 'Time (s),Command (V),Sensor (µm)' with channel scaling to µm")
def r12_picolog(rng):
    """PicoLog 6 'Export > CSV' of a recording with two channels, the second scaled to
    micrometres (reconstructed from the PicoLog 6 user guide, 'Exporting data' and
    'Scaling': one row per sample, a time column in seconds, one column per channel
    named by the channel and its unit; UTF-8 with a byte-order mark)."""
    c = creep(rng, 200, 2.0)
    rows = ["\ufeffTime (s),Command (V),Sensor (µm)"]
    rows += table([c.t, c.u, c.y * 1e6], fmt=lambda x: g(x, 9), sep=",")
    return _done([], rows, creep_truth(c, digits=9), newline="\r\n")


@round12("ni_diadem_csv_de_creep.csv", "NI DIAdem (CSV export, de-DE)",
         "group line, names row 'Zeit;Spannung;Weg' and a units row 's;V;µm', ';' with "
         "decimal commas")
def r12_diadem(rng):
    """NI DIAdem 'Export > CSV' on a German Windows (reconstructed from the DIAdem help,
    'CSV export': the group name, a row of channel names and a row of channel units,
    the list separator and decimal mark of the regional settings, ';' and ',').  The
    names are German (Zeit time, Spannung voltage, Weg displacement)."""
    c = creep(rng, 200, 2.0)
    head = ["Kriechversuch 07", "Zeit;Spannung;Weg", "s;V;µm"]
    rows = table([c.t, c.u, c.y * 1e6], fmt=lambda x: g(x, 8), sep=";", decimal=",")
    return _done(head, rows, creep_truth(c, digits=8), encoding="cp1252", newline="\r\n")


@round12("ni_flexlogger_csv_timestamps_creep.csv", "NI FlexLogger (log exported as CSV)",
         "'Timestamp,Command (V),Displacement (um)' with ISO 8601 absolute timestamps")
def r12_flexlogger(rng):
    """NI FlexLogger 2023 log exported as CSV (reconstructed from the FlexLogger manual,
    'Exporting data to CSV': an absolute timestamp per row in ISO 8601 with fractional
    seconds, then one column per channel named with its unit).  The time is absolute:
    a reader must make it relative to the first sample."""
    c = creep(rng, 201, 2.0)
    micro = [divmod(int(round(s * 1e6)), 1_000_000) for s in c.t]
    stamps = [f"2024-03-12T10:21:{37 + whole:02d}.{part:06d}" for whole, part in micro]
    rows = ["Timestamp,Command (V),Displacement (um)"]
    rows += [f"{st},{g(u, 8)},{g(y * 1e6, 8)}" for st, u, y in zip(stamps, c.u, c.y)]
    truth = creep_truth(c, digits=8)
    return _done([], rows, truth, newline="\r\n")


@round12("keithley_dmm6500_buffer_creep.csv", "Keithley DMM6500 (reading buffer CSV)",
         "front-panel buffer save: 'Index,Reading,Unit,Relative Time' with 'Volt DC' "
         "cells: one channel only")
def r12_keithley(rng):
    """Keithley DMM6500 'Manage > Save to USB' of a reading buffer (DMM6500 reference
    manual, 'Reading buffers': each reading with its unit and its relative time from the
    first reading; the CSV's column set reconstructed).  A DMM logs one channel: the
    capacitive sensor's output voltage, with neither the command nor a length unit: a
    reader must refuse naming what is missing."""
    c = creep(rng, 200, 2.0)
    volts = c.y / 10e-6
    head = ["Keithley DMM6500,SN 04471234,1.7.12b", "Buffer,defbuffer1",
            "Index,Reading,Unit,Relative Time"]
    rows = [f"{i + 1},{e(v, 6)},Volt DC,{t:.6f}" for i, (v, t) in enumerate(zip(volts, c.t))]
    return _done(head, rows, error_truth("creep", "Reading", why="one voltage channel: "
                                         "no command, no displacement in a length"),
                 newline="\r\n")


@round12("r_datatable_fwrite_creep.csv", "R data.table (fwrite)",
         "data.table::fwrite(dt): 'time_s,cmd_V,disp_nm', 15 significant digits")
def r12_fwrite(rng):
    """R ``data.table::fwrite(dt, 'creep.csv')`` (data.table reference, fwrite: ','
    separator, a header row, no row names, no quotes unless needed, doubles to 15
    significant digits, integers as integers)."""
    c = creep(rng, 200, 2.0)
    rows = ["time_s,cmd_V,disp_nm"]
    rows += table([c.t, c.u, c.y * 1e9], fmt=lambda x: f"{float(x):.15g}", sep=",")
    return _done([], rows, creep_truth(c, digits=14))


@round12("igor_save_general_text_creep.txt", "WaveMetrics Igor Pro (Save/G/W general text)",
         "Save/G/W of three waves: 'time_s\\tcmd_V\\tsensor_um' names, CR line ends")
def r12_igor_general(rng):
    """Igor Pro 9 ``Save/G/W time_s, cmd_V, sensor_um as "creep.txt"`` (Igor Pro
    reference, Save: /G writes general text, /W the wave names as the first line, TAB
    separated, CR line ends by default on Igor's side ('/M' changes it); the wave
    units are not saved, so the user put them in the names)."""
    c = creep(rng, 200, 2.0)
    rows = ["time_s\tcmd_V\tsensor_um"]
    rows += table([c.t, c.u, c.y * 1e6], fmt=lambda x: g(x, 8))
    return _done([], rows, creep_truth(c, digits=8), newline="\r")


@round12("excel_formatted_text_space_delimited.prn",
         "Microsoft Excel (Formatted Text (Space delimited) .prn)",
         "fixed-width columns as displayed: 'Time (s)  Command (V)  Disp. (µm)', "
         "numbers right-aligned to fixed decimals, cp1252, CRLF")
def r12_excel_prn(rng):
    """Excel 'Save As > Formatted Text (Space delimited) (*.prn)' (Microsoft support,
    'File formats that are supported in Excel': each cell padded with spaces to its
    column's width, text left-aligned and numbers right-aligned as displayed by their
    number format, Windows ANSI, CRLF).  Columns 10, 12 and 12 characters wide; the
    numbers displayed with 4, 2 and 4 decimals."""
    c = creep(rng, 200, 2.0)
    rows = [f"{'Time (s)':<10}{'Command (V)':<12}{'Disp. (µm)':<12}".rstrip()]
    rows += [f"{t:>10.4f}{u:>12.2f}{y * 1e6:>12.4f}" for t, u, y in zip(c.t, c.u, c.y)]
    truth = creep_truth(c)
    for key, tol in (("t", 5.1e-5), ("u", 5.1e-3), ("y", 5.1e-11)):
        values, _ = truth["arrays"][key]
        truth["arrays"][key] = (values, tol)
    return _done([], rows, truth, encoding="cp1252", newline="\r\n")


@round12("excel_de_at_csv_utf8_bracket_units_row.csv",
         "Microsoft Excel de-AT (CSV UTF-8, bracketed units row)",
         "UTF-8 BOM, ';', names row 'Zeit;Sollspannung;Weg' over '[ms];[V];[µm]', "
         "decimal commas")
def r12_excel_de_at(rng):
    """Excel (de-AT) 'Save As > CSV UTF-8 (Comma delimited)' of a worksheet with a names
    row and a units row typed in brackets (Microsoft support, 'Import or export text
    files': the list separator of the regional settings, ';' with ',' decimals in
    de-AT; 'CSV UTF-8' writes a byte-order mark).  The time is in milliseconds."""
    c = creep(rng, 200, 2.0)
    rows = ["\ufeffZeit;Sollspannung;Weg", "[ms];[V];[µm]"]
    rows += table([c.t * 1e3, c.u, c.y * 1e6], fmt=lambda x: g(x, 9), sep=";", decimal=",")
    return _done([], rows, creep_truth(c, digits=9), newline="\r\n")


# ===================================================================== thermal spectra
@round12("nanonis_mimea_cantilever_calibration.dat",
         "SPECS Nanonis Mimea (cantilever calibration .dat)",
         "Nanonis key<TAB>value header with 'Spring constant (N/m)', 'Sensitivity (m/V)', "
         "'Temperature (K)', '[DATA]', 'Frequency (Hz)\\tDeflection PSD (V^2/Hz)'")
def r12_mimea(rng):
    """Nanonis Mimea (SPECS' controller for AFM) cantilever calibration saved as .dat
    (reconstructed: Nanonis .dat files are 'key<TAB>value' lines, '[DATA]', a names row
    with units in parentheses and engineering-notation numbers, as in the Nanonis
    spectroscopy .dat of scripts/make_layouts.py; the calibration keys are as the
    Mimea software names them on screen)."""
    th = thermal(rng)
    head = ["Experiment\tCantilever calibration", "Date\t12.03.2024 10:21:37",
            "User\t", f"Spring constant (N/m)\t{eng(th.k, 6)}",
            f"Sensitivity (m/V)\t{eng(th.invols, 6)}",
            f"Temperature (K)\t{eng(th.temperature, 6)}", "Method\tSader + thermal", "",
            "[DATA]", "Frequency (Hz)\tDeflection PSD (V^2/Hz)"]
    rows = table([th.freq, th.psd_m / th.invols ** 2], fmt=lambda x: eng(x, 6))
    truth = thermal_truth(th, unit="V^2/Hz", digits=6)
    truth["constants_rtol"] = 1e-5
    return _done(head, rows, truth)


@round12("nanoscope9_thermal_tune_fit_column.csv",
         "Bruker NanoScope 9 (thermal tune CSV with fit)",
         "'Spring Constant: 0.41 N/m', 'Temperature: 22.0 °C' lines, then "
         "'Frequency (kHz),PSD (m^2/Hz),SHO Fit (m^2/Hz)'")
def r12_nanoscope9_thermal(rng):
    """NanoScope 9.x 'Thermal Tune > Export' to CSV (reconstructed from the NanoScope
    9 user guide's thermal tune calibration: the fitted spring constant, the deflection
    sensitivity and the temperature the user entered in °C; the spectrum with the SHO
    fit beside it).  The fit is a second PSD column: the data, not the fit, is the
    spectrum.  The temperature is in degrees Celsius."""
    th = thermal(rng)
    fit = np.convolve(th.psd_m, np.ones(5) / 5, mode="same")
    head = ["Thermal Tune Export", f"Spring Constant: {g(th.k, 6)} N/m",
            f"Deflection Sens.: {g(th.invols * 1e9, 6)} nm/V",
            f"Temperature: {th.temperature - 273.15:.2f} °C"]
    rows = ["Frequency (kHz),PSD (m^2/Hz),SHO Fit (m^2/Hz)"]
    rows += table([th.freq / 1e3, th.psd_m, fit], fmt=lambda x: e(x, 7), sep=",")
    truth = thermal_truth(th, unit="m^2/Hz", digits=7)
    truth["constants"]["temperature"] = round(th.temperature - 273.15, 2) + 273.15
    truth["constants_rtol"] = 1e-5
    return _done(head, rows, truth, newline="\r\n")


@round12("park_smartscan_thermal_tune.csv", "Park Systems SmartScan (thermal tune CSV)",
         "'Spring Constant(N/m),0.41' key rows, then 'Frequency(kHz),PSD(nm²/Hz)'")
def r12_park_thermal(rng):
    """Park SmartScan 'Thermal Tune > Save data' (reconstructed from the SmartScan
    user manual's thermal tune page: the calibration's result rows 'Name(unit),value'
    and the spectrum with Park's 'Name(unit)' spelling, the PSD in nm²/Hz)."""
    th = thermal(rng)
    head = ["Thermal Tune", f"Spring Constant(N/m),{g(th.k, 6)}",
            f"Resonance Frequency(kHz),{g(th.freq[np.argmax(th.psd_m)] / 1e3, 6)}",
            "Q Factor,85.2"]
    rows = ["Frequency(kHz),PSD(nm²/Hz)"]
    rows += table([th.freq / 1e3, th.psd_m * 1e18], fmt=lambda x: g(x, 8), sep=",")
    truth = thermal_truth(th, unit="m^2/Hz", digits=8, invols=False, temperature=False)
    truth["constants_rtol"] = 1e-5
    return _done(head, rows, truth, newline="\r\n")


@round12("ntmdt_nova_px_thermal_noise_asd.txt", "NT-MDT Nova Px (thermal noise export)",
         "'Spring constant, N/m: 0.41' lines (NT-MDT 'name, unit'), then "
         "'Frequency, Hz\\tMag, V/√Hz': an ASD in volts, no InvOLS")
def r12_ntmdt_thermal(rng):
    """NT-MDT Nova Px 'Thermal noise > Export > Text' (reconstructed: written as Nova Px
    names its quantities, 'name, unit', as in its spectroscopy text export with header
    of scripts/make_layouts_round10.py; the spectrum is the amplitude of the DFL signal
    in V/√Hz).  No InvOLS in the file: the PSD stays in V²/Hz."""
    th = thermal(rng)
    psd_v = th.psd_m / th.invols ** 2
    head = ["Thermal noise", f"Spring constant, N/m: {g(th.k, 5)}",
            f"Temperature, K: {g(th.temperature, 5)}", "Points: 200",
            "Frequency, Hz\tMag, V/√Hz"]
    rows = table([th.freq, np.sqrt(psd_v)], fmt=lambda x: g(x, 9))
    truth = thermal_truth(th, unit="V^2/Hz", digits=8, invols=False)
    truth["constants_rtol"] = 1e-4
    return _done(head, rows, truth)


@round12("pandas_index_label_na_rep_thermal.csv",
         "pandas (to_csv, index_label and na_rep '--')",
         "df.to_csv(index_label='frequency (Hz)', float_format='%.8g', na_rep='--'): "
         "'frequency (Hz),PSD (m^2/Hz),SHO fit (m^2/Hz)' with '--' outside the fit window")
def r12_pandas_thermal(rng):
    """pandas ``df.to_csv('tune.csv', index_label='frequency (Hz)', float_format='%.8g',
    na_rep='--')`` of a frame indexed by the frequency with the spectrum and its SHO fit,
    the fit missing outside its window (pandas API reference, DataFrame.to_csv).  Two
    PSD columns: the data, not the fit, is the spectrum."""
    th = thermal(rng)
    fit = np.convolve(th.psd_m, np.ones(5) / 5, mode="same")
    inside = (np.arange(len(th.freq)) > 30) & (np.arange(len(th.freq)) < 170)
    rows = ["frequency (Hz),PSD (m^2/Hz),SHO fit (m^2/Hz)"]
    rows += [f"{a:.8g},{b:.8g}," + (f"{x:.8g}" if ok else "--")
             for a, b, x, ok in zip(th.freq, th.psd_m, fit, inside)]
    return _done([], rows, thermal_truth(th, unit="m^2/Hz", digits=8, k=False,
                                         invols=False, temperature=False))


@round12("origin_export_ascii_label_rows_thermal.dat",
         "OriginLab Origin 2024 (Export ASCII, all label rows)",
         "Long Name / Units / Comments / Sparklines rows, units with Origin's escapes "
         "'pm\\+(2)/Hz'")
def r12_origin(rng):
    """Origin 2024 'File > Export > ASCII' with 'Include Long Name', 'Include Units',
    'Include Comments' and the other label rows on (Origin help, 'ASCII Export': the
    column label rows in the order of the worksheet, TAB-separated; the Sparklines row
    holds a picture and is written as empty cells - reconstructed).  The units are the
    label text as typed, with Origin's rich-text escape for a superscript: 'pm\\+(2)/Hz'
    is pm²/Hz."""
    th = thermal(rng)
    rows = ["Frequency\tDeflection PSD", "kHz\tpm\\+(2)/Hz", "tune 07\tthermal, 50 averages",
            "\t"]
    rows += table([th.freq / 1e3, th.psd_m * 1e24], fmt=lambda x: g(x, 8))
    return _done([], rows, thermal_truth(th, unit="m^2/Hz", digits=8, k=False,
                                         invols=False, temperature=False), newline="\r\n")


@round12("libreoffice_quote_all_text_tab_thermal.txt",
         "LibreOffice Calc (Text CSV, tab, quote all text cells)",
         "TAB separator with 'Quote all text cells': '\"f\"\\t\"ASD\"', '\"Hz\"\\t\"V/rtHz\"' "
         "rows, numbers bare")
def r12_libreoffice_quoted(rng):
    """LibreOffice Calc 'Save As > Text CSV' with field delimiter '{Tab}', string
    delimiter '\"' and 'Quote all text cells' checked (LibreOffice help, 'Text CSV
    export options'): every text cell quoted, numbers bare, so the names and units rows
    are quoted and the data are not.  The spectrum is an ASD in V/√Hz, written 'V/rtHz'."""
    th = thermal(rng)
    asd = np.sqrt(th.psd_m) / th.invols
    rows = ['"f"\t"ASD"', '"Hz"\t"V/rtHz"']
    rows += table([th.freq, asd], fmt=lambda x: g(x, 10))
    return _done([], rows, thermal_truth(th, unit="V^2/Hz", digits=9, k=False,
                                         invols=False, temperature=False))


@round12("horiba_smartspm_thermal_tune.txt", "HORIBA SmartSPM (thermal tune text)",
         "'[Thermal Tune]' section of 'Key=value unit' lines, '[Data]', "
         "'Frequency(kHz)\tPSD(V^2/Hz)'")
def r12_horiba_thermal(rng):
    """HORIBA (formerly AIST-NT) SmartSPM 'Thermal tune > Save' as text (reconstructed:
    written as AIST-NT's software writes its settings, bracketed sections of
    'Key=value unit' lines with the unit after the value, then the spectrum, the
    frequency in kHz and the PSD of the deflection signal in V²/Hz)."""
    th = thermal(rng)
    head = ["[Thermal Tune]", "Cantilever=OTESPA-R3", f"SpringConstant={g(th.k, 6)} N/m",
            f"Sensitivity={g(th.invols * 1e9, 6)} nm/V",
            f"Temperature={g(th.temperature, 6)} K",
            f"ResonanceFrequency={g(th.freq[np.argmax(th.psd_m)] / 1e3, 6)} kHz", "",
            "[Data]", "Frequency(kHz)\tPSD(V^2/Hz)"]
    rows = table([th.freq / 1e3, th.psd_m / th.invols ** 2], fmt=lambda x: e(x, 7))
    truth = thermal_truth(th, unit="V^2/Hz", digits=7)
    truth["constants_rtol"] = 1e-5
    return _done(head, rows, truth, newline="\r\n")


# ===================================================================== writing
make_round12 = round_maker(12, ROUND12, OUT)


if __name__ == "__main__":
    run_round(make_round12, OUT)
