"""Write tests/data/layouts_round15/: the fifteenth held-out round of issue 14's measure.

    python scripts/make_layouts_round15.py [OUTDIR]    (default tests/data/layouts_round15)

The next files a new user would try first: other export options and versions of the AFM
vendors already in the corpus (NanoScope Analysis 1.9, JPK DP 6, Cypher, Park XEI 5 and
SmartScan, Nanosurf easyScan 2, NT-MDT Nova Px in English, Nanonis, AFM Workshop HR-AFM),
thermal tunes saved by each vendor's software, creep records of scanner controllers (PI,
Mad City Labs, nPoint, Thorlabs Kinesis, attocube), network and lock-in sweeps saved by
lab Python (pyvisa with numpy.savetxt, Bluesky/Tiled, Labber) and spreadsheet variants;
seven of each kind, most of them plain, a few of less common structure.

They were written from manuals and public documentation BEFORE afmid's readers were
changed for them, and measured on a frozen reader first (afmid at a41f829).  As in
scripts/make_layouts.py, a writer's docstring says where its layout was learnt;
"reconstructed" means the layout follows the documented options but was not checked
against a file of that program, so it may differ from a given version in details a
general reader must absorb.  No code was copied.

The truth schema is make_layouts.py's held-out truth with ``heldout_round: 15``; the
helpers are imported from it.  Truth follows docs/io.md's conventions: z is the
extension in time order (a height falling on approach is negated, the truth offset by
its start), a retract stored along the approach's z axis is put in time order, a
descending sweep is read ascending, a unit-less frequency is Hz (with a warning), and a
file that truly lacks a unit is a refusal naming the column and ``units=``.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from make_layouts import round_maker, run_round  # noqa: E402
from make_layouts import (Creep, Made, _db, creep, creep_truth, e, eng,  # noqa: E402
                          error_truth, force_curve, force_truth, frf, frf_truth, g,
                          layout, table, thermal, thermal_truth)

# beside the script's own tree, so that running it from /tmp/round15 never writes
# into /work/main
OUT = Path(__file__).resolve().parents[1] / "tests" / "data" / "layouts_round15"
ROUND15: dict[str, tuple] = {}
R15 = {"heldout_round": 15}


def round15(name, family, note):
    """Register ``fn(rng) -> Made`` as the writer of round-15 file ``name``."""
    return layout(name, family, note, registry=ROUND15)


def _done(head, rows, truth, **kw):
    """A Made from header lines, data lines and a truth record of this round."""
    return Made("\n".join(head + rows) + "\n", {**truth, **R15}, **kw)


def _dc(cells, sep=";"):
    """Cells joined with ``sep`` and the decimal point as a comma (a comma locale)."""
    return sep.join(cells).replace(".", ",")


def _commanded(c: Creep, per_volt=0.8e-6):
    """The same record with the command as a target position (m)."""
    return Creep(c.t, c.u * per_volt, c.y)


def _mag_deg(h):
    """Linear magnitude and phase in degrees."""
    return [np.abs(h), np.degrees(np.angle(h))]


# ===================================================================== force curves
@round15("nanoscope_analysis19_ascii_header_defl_pn.txt",
         "Bruker NanoScope Analysis 1.9 (force 'Export > ASCII' with header, force in pN)",
         "backslash header with '\\@Sens. DeflSens' and '\\Spring Constant', then "
         "'Calc_Ramp_Ex_nm\\tCalc_Ramp_Rt_nm\\tDefl_pN_Ex\\tDefl_pN_Rt'")
def r15_nanoscope19(rng):
    r"""NanoScope Analysis 1.9 'Export > Force Curve ASCII' with 'Include header' and the
    deflection data type set to force (the spellings of the NanoScope Command Reference
    Manual's 'Data File Format' appendix, as make_layouts.nanoscope_volts; the channel
    name 'Defl_pN_Ex' follows the unit-in-name style issue 14 quotes).  Rows run along the
    ramp as plotted, so the retract columns run against time; the truth is in time
    order.  Reconstructed."""
    c = force_curve(rng, 128, 128)
    head = [r"\*Force file list", r"\Version: 0x09200000",
            r"\Date: 03:14:07 PM Mon Nov 16 2026", r"\*Scanner list",
            r"\@Sens. Zsens: V 19.88110 nm/V", r"\*Ciao scan list",
            rf"\@Sens. DeflSens: V {c.invols * 1e9:.4f} nm/V", r"\*Ciao force list",
            rf"\Samps/line: {len(c.z_a)} {len(c.z_r)}", rf"\Spring Constant: {c.k:.5g}",
            r"\*File list end", ""]
    rows = ["Calc_Ramp_Ex_nm\tCalc_Ramp_Rt_nm\tDefl_pN_Ex\tDefl_pN_Rt"]
    rows += table([c.z_a * 1e9, c.z_r[::-1] * 1e9, c.d_a * c.k * 1e12,
                   c.d_r[::-1] * c.k * 1e12], fmt=lambda x: g(x, 8))
    truth = force_truth(c, "N", digits=8)
    truth["constants_rtol"] = 1e-4
    return _done(head, rows, truth, newline="\r\n")


@round15("jpk_dp6_text_export_extend_only.txt",
         "Bruker JPK Data Processing 6 (force 'Export > Text' of the extend segment only)",
         "one '# segment: extend' block: measuredHeight (falls) and vDeflection in m")
def r15_jpk_extend_only(rng):
    """JPK Data Processing 6 'Export > Text' with only the extend segment ticked in the
    export dialog (the '#' header keys of JPK's text export, as make_layouts.jpk_volts,
    learnt from afmformats' fmt_jpk and the JPK files in ../shared/data/real).  The
    file holds the approach and nothing else; reconstructed."""
    c = force_curve(rng, 150, 150)
    h0 = 4.5e-6
    head = ["# xPosition: 2.5E-6", "# yPosition: 1.0E-6", "# index: 0",
            "# segmentIndex: 0", "# segment: extend",
            f"# springConstant: {g(c.k, 8)}", f"# sensitivity: {g(c.invols, 8)}",
            "# columns: measuredHeight vDeflection",
            '# fancyNames: "Height (measured)" "Vertical Deflection"', "# units: m m"]
    rows = table([h0 - c.z_a, c.d_a], fmt=lambda x: g(x, 10), sep=" ")
    truth = force_truth(c, "m", z_offset=-h0, digits=10, segments=("approach",))
    return _done(head, rows, truth)


@round15("asylum_cypher_force_text_units_row.txt",
         "Oxford Instruments Asylum Research Cypher (AR 16 force 'Export > Text', names "
         "and units rows)",
         "'Key: value' note lines, 'ZSnsr_Ext\\tDefl_Ext\\tZSnsr_Ret\\tDefl_Ret' over "
         "'m\\tm\\tm\\tm'")
def r15_cypher(rng):
    """A Cypher force curve exported as text from the AR 16 Igor panel with the wave
    names row and a units row (reconstructed from the Igor 'Save Waves' delimited text
    with 'Include wave names' and the AR wave-note keys SpringConstant and InvOLS).
    ZSnsr is a height: it falls as the tip approaches."""
    c = force_curve(rng, 120, 120)
    h0 = 1.5e-6
    head = ["ForceCurve: Cypher0042", f"SpringConstant: {g(c.k, 9)}",
            f"InvOLS: {g(c.invols, 9)}", "DwellTime: 0", ""]
    rows = ["ZSnsr_Ext\tDefl_Ext\tZSnsr_Ret\tDefl_Ret", "m\tm\tm\tm"]
    rows += table([h0 - c.z_a, c.d_a, h0 - c.z_r, c.d_r], fmt=lambda x: g(x, 9))
    return _done(head, rows, force_truth(c, "m", digits=8, z_offset=-h0))


@round15("park_xei5_fd_csv_forward_backward.csv",
         "Park Systems XEI 5 (F/D spectroscopy 'Export > CSV', Forward/Backward columns)",
         "'Key,value,unit' lines, 'Z Scanner Forward(um),Force Forward(nN),Z Scanner "
         "Backward(um),Force Backward(nN)'")
def r15_park_xei5(rng):
    """XEI 5 exporting a force-distance curve to CSV (reconstructed from the XEI
    manual's spectroscopy export: header items as 'name,value,unit' cells, forward
    (approach) and backward (retract) columns side by side, units glued in parentheses,
    each pass in time order)."""
    c = force_curve(rng, 110, 110)
    head = ["Park Systems XEI 5.2.1 F/D Spectroscopy", f"Spring Constant,{g(c.k, 6)},N/m",
            f"Deflection Sensitivity,{g(c.invols * 1e9, 6)},nm/V", "Points,110,", ""]
    rows = ["Z Scanner Forward(um),Force Forward(nN),Z Scanner Backward(um),"
            "Force Backward(nN)"]
    rows += table([c.z_a * 1e6, c.d_a * c.k * 1e9, c.z_r * 1e6, c.d_r * c.k * 1e9],
                  fmt=lambda x: g(x, 8), sep=",")
    truth = force_truth(c, "N", digits=8)
    truth["constants_rtol"] = 1e-5
    return _done(head, rows, truth, newline="\r\n")


@round15("afm_workshop_hr_afm_force_tab.txt",
         "AFM Workshop HR-AFM (force curve 'Save Data' text, tab)",
         "'Force Constant, nN/nm: ...' and 'Light Lever Gain, mV/nm: ...' lines, "
         "'Extend Z (nm)\\tExtend Deflection (nm)\\tRetract Z (nm)\\tRetract Deflection (nm)'")
def r15_afmw_hr(rng):
    """AFM Workshop's HR-AFM saving a force curve as tab text (the 'Key, unit: value'
    lines of the real AFM Workshop 2021 curve in tests/data/layouts_public; here with
    calibrated values, the lever gain being the inverse InvOLS in mV/nm; extend and
    retract side by side, each in time order).  Reconstructed."""
    c = force_curve(rng, 100, 100)
    head = ["AFM Workshop HR-AFM Force Curve", "Date: 12/24/2026 09:40",
            f"Force Constant, nN/nm: {c.k:.6f}",
            f"Light Lever Gain, mV/nm: {1e-6 / c.invols:.6f}", ""]
    rows = ["Extend Z (nm)\tExtend Deflection (nm)\tRetract Z (nm)\tRetract Deflection (nm)"]
    rows += table([c.z_a * 1e9, c.d_a * 1e9, c.z_r * 1e9, c.d_r * 1e9],
                  fmt=lambda x: g(x, 8))
    truth = force_truth(c, "m", digits=8)
    # k printed with 6 decimals: 5e-7 of a k >= 0.02 N/m
    truth["constants_rtol"] = 5e-5
    return _done(head, rows, truth, newline="\r\n")


@round15("nanonis_spectroscopy_viewer_export.csv",
         "SPECS Nanonis (Z spectroscopy exported by the viewer as CSV)",
         "'Experiment,Z spectroscopy' lines, 'Z (m),Deflection (V),Deflection [bwd] (V)', "
         "engineering notation, comma separated")
def r15_nanonis_csv(rng):
    """A Nanonis Z spectroscopy exported by the Spectroscopy viewer's 'Export' to a
    comma-separated file (reconstructed from the .dat layout of the Nanonis manual and
    the real files in tests/data/layouts_public: header items, then 'Name (unit)' with
    '[bwd]' for the backward pass on the forward's Z rows; here with commas).  No
    calibration: the deflection stays in volts."""
    c = force_curve(rng, 128, 128)
    head = ["Experiment,Z spectroscopy", "Date,24.12.2026 08:12:44",
            f"Z sweep distance (m),{eng(c.z_a[-1])}", "Integration time (s),500E-6", ""]
    rows = ["Z (m),Deflection (V),Deflection [bwd] (V)"]
    rows += table([c.z_a, c.d_a / c.invols, c.d_r[::-1] / c.invols], fmt=eng, sep=",")
    return _done(head, rows, force_truth(c, "V", k=False, invols=False, digits=6))


@round15("origin_en_us_force_comments_row.csv",
         "OriginLab Origin 2024 (en-US 'Export ASCII' with Long Name, Units and Comments "
         "rows, force curve)",
         "'Z,Deflection,Z,Deflection' over 'nm,nN,nm,nN' over "
         "'Approach,Approach,Retract,Retract'")
def r15_origin_force(rng):
    """A force curve worksheet exported from Origin with 'Include Column Labels: Long
    Name, Units, Comments' (Origin's Export ASCII dialog; the user typed the segment in
    the Comments row).  Each pass in time order; reconstructed."""
    c = force_curve(rng, 100, 100)
    rows = ["Z,Deflection,Z,Deflection", "nm,nN,nm,nN", "Approach,Approach,Retract,Retract"]
    rows += table([c.z_a * 1e9, c.d_a * c.k * 1e9, c.z_r * 1e9, c.d_r * c.k * 1e9],
                  fmt=lambda x: g(x, 9), sep=",")
    return _done([], rows, force_truth(c, "N", digits=8, k=False, invols=False),
                 newline="\r\n")


# ===================================================================== FRFs
@round15("park_smartscan_cantilever_tune.csv",
         "Park Systems SmartScan (cantilever tune 'Export Data' CSV)",
         "'Drive Amplitude,0.05 V' lines, 'Frequency (kHz),Amplitude (V),Phase (deg)'")
def r15_park_tune(rng):
    """SmartScan's cantilever tune (non-contact setup) exported as CSV (reconstructed:
    the tune window's amplitude in volts of the lock-in and phase in degrees over kHz)."""
    f = frf(rng, 150, 100e3, 400e3)
    head = ["SmartScan Cantilever Tune", "Drive Amplitude,0.05 V", "Set Point,80 %", ""]
    rows = ["Frequency (kHz),Amplitude (V),Phase (deg)"]
    rows += table([f.freq / 1e3, *_mag_deg(f.h)], fmt=lambda x: g(x, 9), sep=",")
    return _done(head, rows, frf_truth(f, digits=8), newline="\r\n")


@round15("ntmdt_nova_px_resonance_ascii.txt",
         "NT-MDT Nova Px (en-US, resonance curve 'Export > ASCII')",
         "'Frequency, kHz\\tMag, V\\tPhase, deg', decimal point")
def r15_ntmdt_res(rng):
    """Nova Px's resonance (frequency sweep) curve exported as ASCII in the English
    interface (reconstructed: Nova's 'Name, unit' channel labels, tab separated)."""
    f = frf(rng, 140, 50e3, 350e3)
    rows = ["Frequency, kHz\tMag, V\tPhase, deg"]
    rows += table([f.freq / 1e3, *_mag_deg(f.h)], fmt=lambda x: g(x, 9))
    return _done([], rows, frf_truth(f, digits=8), newline="\r\n")


@round15("pyvisa_sr830_savetxt_xy.txt",
         "lab Python (pyvisa SR830 sweep saved with numpy.savetxt, X and Y)",
         "'# ' metadata lines, then '# freq_Hz X_V Y_V' names line, space separated")
def r15_pyvisa_savetxt(rng):
    """A pyvisa script stepping a function generator and reading an SR830's X and Y,
    saved with ``np.savetxt(path, data, header=...)`` (numpy documentation: every header
    line is prefixed '# ', the last one the column names; delimiter ' ', '%.18e')."""
    f = frf(rng, 120, 200.0, 120e3)
    head = ["# SR830 sweep 2026-12-24 10:03", "# amplitude 0.1 Vrms, tau 30 ms",
            "# freq_Hz X_V Y_V"]
    rows = table([f.freq, f.h.real, f.h.imag], fmt=lambda x: f"{x:.18e}", sep=" ")
    return _done(head, rows, frf_truth(f, digits=12))


@round15("bluesky_tiled_export_primary.csv",
         "Bluesky (Tiled client 'export' of a run's primary stream to CSV)",
         "'time,fg_frequency,lockin_x,lockin_y': data keys only, no units")
def r15_tiled(rng):
    """A Bluesky scan read back through Tiled and exported with
    ``client['raw'][uid]['primary'].export('scan.csv')`` (Tiled documentation: a table
    becomes CSV with its column names; the data-key units live in the descriptor and are
    not written).  The frequency is unit-less: docs/io.md takes it as Hz with a warning;
    X and Y of the lock-in are the real and imaginary parts (reconstructed)."""
    f = frf(rng, 120, 500.0, 100e3)
    t0 = 1798110000.5
    rows = ["time,fg_frequency,lockin_x,lockin_y"]
    rows += [f"{t0 + 0.3 * i!r},{a!r},{b!r},{c!r}" for i, (a, b, c) in
             enumerate(zip(f.freq.tolist(), f.h.real.tolist(), f.h.imag.tolist()))]
    return _done([], rows, frf_truth(f, digits=12))


@round15("labber_csv_export_real_imag.csv",
         "Labber (Log Browser 'Export > CSV' of a complex trace, real and imaginary)",
         "'VNA - Frequency [Hz],VNA - S21 - Real,VNA - S21 - Imag'")
def r15_labber_csv(rng):
    """Labber's Log Browser exporting a complex VNA trace as CSV (reconstructed from the
    Labber manual: channel names 'Instrument - Quantity', units in brackets, a complex
    quantity split into its real and imaginary parts)."""
    f = frf(rng, 130, 1e3, 200e3)
    rows = ["VNA - Frequency [Hz],VNA - S21 - Real,VNA - S21 - Imag"]
    rows += table([f.freq, f.h.real, f.h.imag], fmt=lambda x: e(x, 10), sep=",")
    return _done([], rows, frf_truth(f, digits=9))


@round15("libreoffice_es_es_bode.csv",
         "LibreOffice Calc (es-ES, CSV with ';' and decimal comma, Bode table)",
         "'Frecuencia (Hz);Magnitud (dB);Fase (°)', utf-8")
def r15_lo_es(rng):
    """A Bode table saved by LibreOffice Calc in Spanish (Text CSV with field delimiter
    ';' as the es-ES locale suggests for decimal-comma numbers, UTF-8 by default)."""
    f = frf(rng, 120, 100.0, 80e3)
    rows = ["Frecuencia (Hz);Magnitud (dB);Fase (°)"]
    rows += [_dc([g(a, 9), g(b, 8), g(c, 8)]) for a, b, c in zip(f.freq, *_db(f.h))]
    return _done([], rows, frf_truth(f, digits=7))


@round15("asylum_ar16_tune_export_csv.csv",
         "Oxford Instruments Asylum Research AR16 (cantilever tune 'Export CSV')",
         "'Frequency (Hz),Amplitude (V),Phase (deg)' with the drive in the header")
def r15_asylum_tune(rng):
    """AR 16's tune panel waves exported with 'Export CSV' (reconstructed as the AR16
    thermal CSV export of round 13: a few '#' note lines, a names row with units in
    parentheses)."""
    f = frf(rng, 160, 150e3, 450e3)
    head = ["# Asylum Research AR16 Tune", "# DriveAmplitude: 0.032 V",
            "# DriveFrequency: 300000 Hz"]
    rows = ["Frequency (Hz),Amplitude (V),Phase (deg)"]
    rows += table([f.freq, *_mag_deg(f.h)], fmt=lambda x: g(x, 9), sep=",")
    return _done(head, rows, frf_truth(f, digits=8))


# ===================================================================== creep
@round15("pi_pimikromove_recorder_csv_semicolon.csv",
         "Physik Instrumente PIMikroMove (Data Recorder 'Export to CSV', ';')",
         "'Controller;E-727' lines, 'Time [s];Target Position of axis Z [µm];Current "
         "Position of axis Z [µm]', cp1252")
def r15_pi_csv(rng):
    """PIMikroMove's data recorder window exported to CSV (reconstructed: the record
    options' names 'Target Position of axis' / 'Current Position of axis' as the GCS
    manual names them, units in brackets, ';' separated, ANSI code page)."""
    c = _commanded(creep(rng, 200, 1.0), 1e-6)
    head = ["PIMikroMove Data Recorder", "Controller;E-727", "Sample time [s];0.005", ""]
    rows = ["Time [s];Target Position of axis Z [µm];Current Position of axis Z [µm]"]
    rows += table([c.t, c.u * 1e6, c.y * 1e6], fmt=lambda x: g(x, 9), sep=";")
    return _done(head, rows, creep_truth(c, u_unit="m", digits=8), encoding="cp1252",
                 newline="\r\n")


@round15("npoint_npcontrol_datalog_tab.txt",
         "nPoint NPControl (Data Log 'Save to Text', tab)",
         "'Sample\\tTime (s)\\tCh1 Command (um)\\tCh1 Position (um)' with an index column")
def r15_npoint(rng):
    """nPoint's NPControl data log saved as text (reconstructed: a sample counter, the
    time, the commanded and measured position of the channel in microns)."""
    c = _commanded(creep(rng, 200, 1.0), 0.6e-6)
    head = ["nPoint NPControl Data Log", "Controller: LC.402", "Channel 1 range: 100 um", ""]
    rows = ["Sample\tTime (s)\tCh1 Command (um)\tCh1 Position (um)"]
    rows += [f"{i}\t{g(t, 9)}\t{g(u * 1e6, 9)}\t{g(y * 1e6, 9)}"
             for i, (t, u, y) in enumerate(zip(c.t, c.u, c.y))]
    return _done(head, rows, creep_truth(c, u_unit="m", digits=8), newline="\r\n")


@round15("thorlabs_kinesis_kpz101_ksg101.csv",
         "Thorlabs Kinesis (KPZ101 with a KSG101 strain gauge, 'Save Graph Data' CSV)",
         "'Device,KPZ101 29250123' lines, 'Time (s),Output Voltage (V),Position (µm)'")
def r15_kinesis(rng):
    """Kinesis' graph of a KPZ101 open-loop step read back through a KSG101 strain gauge
    reader, saved as CSV (reconstructed: device lines then one names row with units in
    parentheses, UTF-8)."""
    c = creep(rng, 200, 2.0)
    head = ["Device,KPZ101 29250123", "Device,KSG101 59000456", ""]
    rows = ["Time (s),Output Voltage (V),Position (µm)"]
    rows += table([c.t, c.u, c.y * 1e6], fmt=lambda x: g(x, 8), sep=",")
    return _done(head, rows, creep_truth(c, u_unit="V", digits=7), newline="\r\n")


@round15("attocube_daisy_anc350_position_log.txt",
         "attocube Daisy (ANC350 'Save Position Log', tab)",
         "'# Axis 3 (ANPz101)' lines, names in a comment line '# Time [s]\\tVoltage "
         "[V]\\tPosition [nm]'")
def r15_daisy(rng):
    """attocube's Daisy software logging an ANC350 axis (offset voltage step, the
    resistive encoder's position) and saving the log as text (reconstructed: the
    comment-prefixed header ends with the column names)."""
    c = creep(rng, 200, 2.0)
    head = ["# attocube Daisy position log", "# Axis 3 (ANPz101/RES)",
            "# Time [s]\tVoltage [V]\tPosition [nm]"]
    rows = table([c.t, c.u, c.y * 1e9], fmt=lambda x: g(x, 8))
    return _done(head, rows, creep_truth(c, u_unit="V", digits=7))


@round15("madcitylabs_labview_waveform.lvm",
         "Mad City Labs Nano-Drive (LabVIEW 'Write To Measurement File' .lvm of a step)",
         "LabVIEW Measurement header, channel block with Y_Unit_Label 'V  um', X_Value "
         "column, 'Command' and 'Position' channels")
def r15_mcl_lvm(rng):
    """A step on a Nano-Drive commanded from MCL's LabVIEW VIs and logged with 'Write To
    Measurement File' (the .lvm layout of NI's 'LabVIEW Measurement File Format' note:
    the file header, '***End_of_Header***', a channel header with Channels, Samples,
    Y_Unit_Label, X_Dimension, X0, Delta_X, then 'X_Value' and the channel names;
    NI tutorial 4139, as cited by the lvm_read package on PyPI, and checked against a
    LabVIEW-written .lvm shown in gist.github.com/4280658 (there with X_Columns No);
    the Nano-Drive channels are reconstructed)."""
    c = creep(rng, 200, 2.0)
    dt = c.t[1] - c.t[0]
    head = ["LabVIEW Measurement\t", "Writer_Version\t2", "Reader_Version\t2",
            "Separator\tTab", "Decimal_Separator\t.", "Multi_Headings\tNo",
            "X_Columns\tOne", "Time_Pref\tRelative", "Operator\tnanodrive",
            "Date\t2026/12/24", "Time\t10:44:05.1", "***End_of_Header***", "",
            "Channels\t2\t", "Samples\t200\t200\t", "Date\t2026/12/24\t2026/12/24\t",
            "Time\t10:44:05.1\t10:44:05.1\t", "Y_Unit_Label\tV\tum\t",
            "X_Dimension\tTime\tTime\t", "X0\t0.0000000000000000E+0\t0.0000000000000000E+0\t",
            f"Delta_X\t{dt:.16E}\t{dt:.16E}\t", "***End_of_Header***",
            "X_Value\tCommand\tPosition\tComment"]
    rows = table([c.t, c.u, c.y * 1e6], fmt=lambda x: f"{x:.6f}")
    truth = creep_truth(c, u_unit="V")
    truth["arrays"] = {"t": (c.t, 6e-7), "u": (c.u, 6e-7), "y": (c.y, 6e-13)}
    return _done(head, rows, truth, newline="\r\n")


@round15("excel_en_us_csv_utf8_pi_step_ms.csv",
         "Microsoft Excel (en-US 'CSV UTF-8' of a piezo step, title row, time in ms)",
         "BOM, 'E-727 step response,,' title, blank row, 'Time (ms),Command (V),Position "
         "(µm)'")
def r15_excel_us(rng):
    """A recording pasted into Excel (en-US) under a title and saved as 'CSV UTF-8
    (Comma delimited)' (Excel writes the BOM, pads the title and blank rows with commas
    to the sheet's width and CRLF line ends)."""
    c = creep(rng, 200, 2.0)
    rows = ["E-727 step response,,", ",,", "Time (ms),Command (V),Position (µm)"]
    rows += table([c.t * 1e3, c.u, c.y * 1e6], fmt=lambda x: g(x, 8), sep=",")
    return _done([], rows, creep_truth(c, u_unit="V", digits=7), encoding="utf-8-sig",
                 newline="\r\n")


@round15("qcodes_to_pandas_csv_creep_no_units.csv",
         "QCoDeS (to_pandas_dataframe().to_csv() of a timed piezo step, no units)",
         "'time,piezo_voltage,capacitive_sensor': parameter names only")
def r15_qcodes_creep(rng):
    """A QCoDeS measurement of a piezo step, ``ds.to_pandas_dataframe().to_csv()``
    (QCoDeS documentation: the setpoints become the index, the parameters the columns,
    by name only; units are in the dataset, not the CSV).  The sensor's length unit is
    written nowhere: a reader must refuse, naming the column and ``units=``."""
    c = creep(rng, 150, 1.5)
    rows = ["time,piezo_voltage,capacitive_sensor"]
    rows += [f"{t!r},{u!r},{y * 1e6!r}" for t, u, y in
             zip(c.t.tolist(), c.u.tolist(), c.y.tolist())]
    return _done([], rows, error_truth(
        "creep", "capacitive_sensor", "units=",
        why="the sensor's unit (um) is written nowhere in the file"))


# ===================================================================== thermal
@round15("jpk_spm7_thermal_noise_text_fit.txt",
         "Bruker JPK SPM 7 (thermal noise 'Save as text' with the fit column)",
         "'# springConstant', '# sensitivity', '# temperature' lines, '# columns: "
         "frequency psd fit', '# units: Hz V^2/Hz V^2/Hz'")
def r15_jpk_thermal(rng):
    """The JPK SPM software's calibration manager saving its thermal noise spectrum as
    text (reconstructed with the keys of JPK's text exports and .tnd headers: SI
    values, '# columns:' and '# units:' legend lines; the fit of the SHO beside)."""
    th = thermal(rng)
    v2 = th.psd_m / th.invols ** 2
    fit = np.convolve(v2, np.ones(9) / 9, mode="same")
    head = ["# JPK thermal noise", f"# springConstant: {g(th.k, 8)}",
            f"# sensitivity: {g(th.invols, 8)}", f"# temperature: {g(th.temperature, 8)}",
            "# columns: frequency psd fit", "# units: Hz V^2/Hz V^2/Hz"]
    rows = table([th.freq, v2, fit], fmt=lambda x: g(x, 9), sep=" ")
    return _done(head, rows, thermal_truth(th, unit="V^2/Hz", digits=8))


@round15("park_smartscan2_thermal_tab.txt",
         "Park Systems SmartScan 2 (thermal tune 'Export Data', tab text)",
         "'Spring Constant\\t2.8\\tN/m' items, temperature in °C, "
         "'Frequency(kHz)\\tPSD(V²/Hz)'")
def r15_park_thermal(rng):
    """SmartScan 2 exporting its thermal tune as tab text (reconstructed: header items
    as name, value and unit cells, the temperature in Celsius as the UI shows it, names
    with glued units)."""
    th = thermal(rng)
    head = ["Thermal Tune", f"Spring Constant\t{g(th.k, 7)}\tN/m",
            f"Deflection Sensitivity\t{g(th.invols * 1e9, 7)}\tnm/V",
            f"Temperature\t{th.temperature - 273.15:.3f}\t°C", ""]
    rows = ["Frequency(kHz)\tPSD(V²/Hz)"]
    rows += table([th.freq / 1e3, th.psd_m / th.invols ** 2], fmt=lambda x: g(x, 9))
    truth = thermal_truth(th, unit="V^2/Hz", digits=8)
    truth["constants_rtol"] = 2e-5
    return _done(head, rows, truth, newline="\r\n")


@round15("nanosurf_easyscan2_thermal_vrthz.txt",
         "Nanosurf easyScan 2 (thermal tuning 'Save data' text, V/sqrt(Hz))",
         "'Deflection sensitivity: 45.2 nm/V' line, 'Frequency [Hz];Amplitude "
         "[V/sqrt(Hz)]'")
def r15_easyscan(rng):
    """easyScan 2's thermal tuning dialog saving its spectrum (reconstructed: an ASD in
    V/sqrt(Hz), ';' separated, the deflection sensitivity as a header line; no spring
    constant until the fit is run)."""
    th = thermal(rng)
    head = ["Nanosurf easyScan 2 Thermal Tuning",
            f"Deflection sensitivity: {g(th.invols * 1e9, 7)} nm/V", ""]
    rows = ["Frequency [Hz];Amplitude [V/sqrt(Hz)]"]
    rows += table([th.freq, np.sqrt(th.psd_m) / th.invols], fmt=lambda x: e(x, 9), sep=";")
    truth = thermal_truth(th, unit="V^2/Hz", digits=8, k=False, temperature=False)
    truth["constants_rtol"] = 2e-6
    return _done(head, rows, truth, newline="\r\n")


@round15("ntmdt_nova_px_en_thermal_csv.csv",
         "NT-MDT Nova Px (en-US, thermal noise 'Export > CSV', quoted names)",
         "'\"Frequency, kHz\",\"PSD, nm^2/Hz\"': Nova's 'Name, unit' labels quoted")
def r15_ntmdt_thermal(rng):
    """Nova Px's thermal noise spectrum exported as CSV in the English interface
    (reconstructed: the 'Name, unit' labels contain the separator, so they are quoted;
    nm^2/Hz, kHz)."""
    th = thermal(rng)
    rows = ['"Frequency, kHz","PSD, nm^2/Hz"']
    rows += table([th.freq / 1e3, th.psd_m * 1e18], fmt=lambda x: g(x, 9), sep=",")
    return _done([], rows, thermal_truth(th, unit="m^2/Hz", digits=8, k=False,
                                         invols=False, temperature=False),
                 newline="\r\n")


@round15("nanonis_spectrum_analyzer_psd.dat",
         "SPECS Nanonis (Spectrum Analyzer 'Save' .dat, PSD in m^2/Hz)",
         "header items, '[DATA]', 'Frequency (Hz)\\tDeflection PSD (m^2/Hz)', "
         "engineering notation")
def r15_nanonis_psd(rng):
    """The Nanonis spectrum analyser module saving a calibrated deflection PSD
    (reconstructed from the Nanonis .dat layout: 'key<TAB>value' items, '[DATA]', names
    'Name (unit)', engineering notation)."""
    th = thermal(rng)
    head = ["Experiment\tSpectrum\t", "Date\t24.12.2026 11:02:10\t",
            "Spectrum>Channel\tDeflection\t", "Spectrum>Averages\t20\t", "", "[DATA]"]
    rows = ["Frequency (Hz)\tDeflection PSD (m^2/Hz)"]
    rows += table([th.freq, th.psd_m], fmt=lambda x: eng(x, 7))
    return _done(head, rows, thermal_truth(th, unit="m^2/Hz", digits=7, k=False,
                                           invols=False, temperature=False))


@round15("nanoscope9_thermal_ascii_pm_rthz.txt",
         "Bruker NanoScope 9 (thermal tune 'Export > ASCII', pm/√Hz, no fit)",
         "backslash header with '\\Spring Constant' and '\\@Sens. DeflSens', "
         "'Frequency (Hz)\\tAmplitude (pm/√Hz)'")
def r15_nanoscope9_thermal(rng):
    r"""NanoScope 9's thermal tune exported as ASCII (reconstructed: the backslash header
    of the NanoScope files, as make_layouts' NANOSCOPE_HEADER, with the probe's spring
    constant and deflection sensitivity; the spectrum as an ASD in pm/√Hz, UTF-8)."""
    th = thermal(rng)
    head = [r"\*Thermal tune list", r"\Version: 0x09300201",
            rf"\@Sens. DeflSens: V {th.invols * 1e9:.4f} nm/V",
            rf"\Spring Constant: {th.k:.5g}", r"\*File list end", ""]
    rows = ["Frequency (Hz)\tAmplitude (pm/\u221aHz)"]
    rows += table([th.freq, np.sqrt(th.psd_m) * 1e12], fmt=lambda x: g(x, 9))
    truth = thermal_truth(th, unit="m^2/Hz", digits=8, temperature=False)
    truth["constants_rtol"] = 1e-4
    return _done(head, rows, truth)


@round15("lab_python_asd_csv_key_value_units.csv",
         "lab Python (DAQ thermal script, csv with '# key = value unit' metadata, ASD)",
         "'# spring_constant = 0.12 N/m' ... lines, 'frequency_Hz,asd_V_per_rtHz'")
def r15_py_asd(rng):
    """A lab's DAQ script (nidaqmx read, scipy.signal.welch, square root) writing the
    ASD with the csv module, the calibration as '# key = value unit' lines first
    (reconstructed; the names carry the unit after an underscore)."""
    th = thermal(rng)
    head = [f"# spring_constant = {g(th.k, 8)} N/m",
            f"# invols = {g(th.invols * 1e9, 8)} nm/V",
            f"# temperature = {g(th.temperature, 8)} K"]
    rows = ["frequency_Hz,asd_V_per_rtHz"]
    rows += table([th.freq, np.sqrt(th.psd_m) / th.invols], fmt=lambda x: e(x, 11), sep=",")
    return _done(head, rows, thermal_truth(th, unit="V^2/Hz", digits=10))


# ===================================================================== writing
make_round15 = round_maker(15, ROUND15, OUT)


if __name__ == "__main__":
    run_round(make_round15, OUT)
