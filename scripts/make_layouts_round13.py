"""Write tests/data/layouts_round13/: the thirteenth held-out round of issue 14's measure.

    python scripts/make_layouts_round13.py [OUTDIR]    (default tests/data/layouts_round13)

Small files in export options and software versions of the AFM vendors already in the
corpus that no earlier folder holds (Bruker NanoScope Analysis cantilever tune, JPK DP 8
CSV, Asylum AR Igor waves and tune, Park SmartScan text, Nanosurf C3000 and Studio,
NT-MDT Nova Px CSV, Nanonis generic sweeper, AFM Workshop thermal tune), the thermal
tunes those programs save, creep records of scanner controllers (PI PIMikroMove, Mad
City Labs, nPoint, Thorlabs Kinesis, Attocube IDS), network and lock-in sweeps saved by
lab Python (a pyvisa script, a Bluesky/databroker table, QCoDeS ``export('csv')``,
Labber's Log Browser) and spreadsheet variants (Excel "CSV (MS-DOS)" in an OEM code
page, Excel "Text (Tab delimited)" in cp1252, Apple Numbers), seven of each kind.

They were written from manuals and public documentation BEFORE afmid's readers were
changed for them, and measured on a frozen reader first (afmid at 5250396).  As in
scripts/make_layouts.py, a writer's docstring says where its layout was learnt;
"reconstructed" means the layout follows the documented options but was not checked
against a file of that program, so it may differ from a given version in details a
general reader must absorb.  No code was copied.

The truth schema is make_layouts.py's held-out truth with ``heldout_round: 13``; the
helpers (physics in SI, number formats, truth records, the writer) are imported from it.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from make_layouts import round_maker, run_round  # noqa: E402
from make_layouts import (Creep, Made, _retol, creep, creep_truth, e,  # noqa: E402
                          error_truth, force_curve, force_truth, frf, frf_truth, g,
                          layout, table, thermal, thermal_truth)

# beside the script's own tree, so that running it from /tmp/round13 never writes
# into /work/main
OUT = Path(__file__).resolve().parents[1] / "tests" / "data" / "layouts_round13"
ROUND13: dict[str, tuple] = {}
R13 = {"heldout_round": 13}


def round13(name, family, note):
    """Register ``fn(rng) -> Made`` as the writer of round-13 file ``name``."""
    return layout(name, family, note, registry=ROUND13)


def _done(head, rows, truth, **kw):
    """A Made from header lines, data lines and a truth record of this round."""
    return Made("\n".join(head + rows) + "\n", {**truth, **R13}, **kw)


def _py(x):
    """A float as Python's repr prints it (pandas, csv module: shortest round trip)."""
    return repr(float(x))


def _phase_deg(h):
    return np.degrees(np.angle(h))


def _commanded(c: Creep, per_volt=0.8e-6):
    """The same record with the command as a target position (m), as a closed-loop
    controller records it."""
    return Creep(c.t, c.u * per_volt, c.y)


# ===================================================================== force curves
@round13("nanosurf_c3000_spectroscopy_text.txt",
         "Nanosurf C3000 / easyScan 2 (spectroscopy 'Export > Text')",
         "'Key : value unit' lines, a blank line, then names row and a units row "
         "'Z-Axis\\tDeflection\\tZ-Axis\\tDeflection' over 'nm\\tnm', Forward/Backward "
         "group row")
def r13_nanosurf_c3000(rng):
    """Nanosurf C3000 (and easyScan 2) 'File > Export > Text' of a spectroscopy chart
    (reconstructed from the C3000 software reference's description of chart export:
    the chart's properties as 'Name : value unit' lines, then a group row naming the
    sweep direction above each pair of columns, a names row and a units row; the
    deflection of a calibrated chart in nm)."""
    c = force_curve(rng, 100, 90)
    head = ["Nanosurf C3000 Chart Export", "Version : 3.10.4.27",
            "Date : 24.12.2026 10:21:37", "Op. mode : Static Force",
            f"Spring constant : {g(c.k, 6)} N/m",
            f"Deflection sensitivity : {g(c.invols * 1e9, 6)} nm/V",
            "Sweep time : 0.8 s", "",
            "Forward\t\tBackward\t", "Z-Axis\tDeflection\tZ-Axis\tDeflection",
            "nm\tnm\tnm\tnm"]
    rows = table([c.z_a * 1e9, c.d_a * 1e9, c.z_r * 1e9, c.d_r * 1e9],
                 fmt=lambda x: g(x, 8))
    truth = force_truth(c, "m", digits=8)
    truth["constants_rtol"] = 1e-5
    return _done(head, rows, truth, encoding="cp1252", newline="\r\n")


@round13("jpk_dp8_csv_export_vdeflection_n.csv",
         "Bruker JPK Data Processing 8 (NanoWizard force curve, CSV export)",
         "'# key: value' lines, then '\"Segment\",\"Measured height [m]\","
         "\"Vertical deflection [N]\",\"Series time [s]\"' with extend/retract labels")
def r13_jpk_dp8_csv(rng):
    """JPK DP 8 'Export > Export processed curves' in its CSV variant (reconstructed
    from the Bruker JPK DP 8 user manual's export dialog, which offers TSV or CSV, a
    header of '#' comments with the calibration, and one row per point with the
    segment's name as a label column; names are the DP channel names with the unit in
    brackets).  The deflection is calibrated to force; k and the sensitivity are in
    the header."""
    c = force_curve(rng, 110, 110)
    h0 = 4.2e-6
    head = ["# JPK Data Processing 8.0.117 - CSV export",
            "# source: force-save-2026.12.24-10.21.37.114.jpk-force",
            f"# springConstant: {g(c.k, 8)}", f"# sensitivity: {g(c.invols, 8)}",
            "# springConstant.unit: N/m", "# sensitivity.unit: m/V",
            '"Segment","Measured height [m]","Vertical deflection [N]","Series time [s]"']
    rows = []
    for label, z, d, t in (("extend", c.z_a, c.d_a, c.t_a), ("retract", c.z_r, c.d_r, c.t_r)):
        rows += [f'"{label}",{g(h0 - a, 10)},{g(b * c.k, 10)},{g(s, 10)}'
                 for a, b, s in zip(z, d, t)]
    truth = force_truth(c, "N", digits=9, z_offset=-h0, time=True)
    truth["constants_rtol"] = 1e-6
    return _done(head, rows, truth)


@round13("asylum_ar_save_waves_wave_note.txt",
         "Asylum Research AR 14 (Igor 'Save Waves' tab text with wave-note lines)",
         "'ZSnsr_Ext\\tDefl_Ext\\tZSnsr_Ret\\tDefl_Ret' in m, then the force wave note "
         "as 'Key: value' lines after the data")
def r13_asylum_note_after(rng):
    """Asylum Research's force review 'Save Waves' as delimited text with the note
    written after the table, as a lab macro does with Igor's 'Save/J/W' followed by
    'fprintf' of the wave note (reconstructed: AR wave notes are 'Key:value' lines;
    SpringConstant and InvOLS in SI; the ZSnsr wave falls as the tip approaches, so
    it is a height)."""
    c = force_curve(rng, 100, 100)
    names = ["ZSnsr_Ext", "Defl_Ext", "ZSnsr_Ret", "Defl_Ret"]
    h0 = 1.5e-6
    rows = ["\t".join(names)] + table([h0 - c.z_a, c.d_a, h0 - c.z_r, c.d_r],
                                      fmt=lambda x: g(x, 8))
    note = ["", "SpringConstant: " + g(c.k, 9), "InvOLS: " + g(c.invols, 9),
            "ForceDist: 1.5e-06", "Velocity: 2e-06", "DeflectionUnits: m",
            "ZSnsrUnits: m"]
    truth = force_truth(c, "m", digits=8, z_offset=-h0)
    return _done([], rows + note, truth, newline="\r")


@round13("park_smartscan_fd_text_tab.txt",
         "Park Systems SmartScan (F/D 'Export as Text', tab)",
         "'Spring Constant(N/m) : 0.25' lines, then 'Z Scanner(um)\\tForce(nN)\\t"
         "Z Scanner(um)\\tForce(nN)' under an 'Extend\\t\\tRetract' row")
def r13_park_smartscan_text(rng):
    """Park SmartScan's F/D spectroscopy 'Export as Text' (reconstructed from the
    SmartScan user manual's spectroscopy export: 'Name(unit) : value' header lines
    like XEI's, then the extend and retract curves side by side with a segment row
    above them; the Z scanner position rises towards the surface)."""
    c = force_curve(rng, 120, 100)
    head = ["[SmartScan F/D Spectroscopy]", "Version : 2.1.4",
            f"Spring Constant(N/m) : {g(c.k, 6)}",
            f"Deflection Sensitivity(nm/V) : {g(c.invols * 1e9, 6)}",
            "Z Servo Gain : 1.50", "", "Extend\t\tRetract\t",
            "Z Scanner(um)\tForce(nN)\tZ Scanner(um)\tForce(nN)"]
    rows = table([c.z_a * 1e6, c.d_a * c.k * 1e9, c.z_r * 1e6, c.d_r * c.k * 1e9],
                 fmt=lambda x: g(x, 8))
    truth = force_truth(c, "N", digits=8)
    truth["constants_rtol"] = 1e-5
    return _done(head, rows, truth, newline="\r\n")


@round13("ntmdt_nova_px_csv_semicolon_comma.csv",
         "NT-MDT Nova Px (curve 'Export > CSV', ru-RU decimal comma)",
         "'Height, nm;DFL, nm' with ';' and decimal commas, forward then backward "
         "as two ';;'-separated column pairs, no header")
def r13_ntmdt_csv(rng):
    """NT-MDT Nova Px 'Export > CSV' of a spectroscopy curve on a Windows set to
    ru-RU (reconstructed: Nova names a channel 'Name, unit' as in its ASCII export;
    the CSV export follows the system list separator and decimal mark, here ';' and
    ','; forward and backward passes side by side with an empty column between).
    Nothing states the spring constant or the sensitivity: the deflection is in nm."""
    c = force_curve(rng, 90, 90)
    rows = ["Height, nm;DFL, nm;;Height, nm (back);DFL, nm (back)"]
    for a, b, x, y in zip(c.z_a, c.d_a, c.z_r, c.d_r):
        cells = [g(a * 1e9, 8), g(b * 1e9, 8), "", g(x * 1e9, 8), g(y * 1e9, 8)]
        rows.append(";".join(cells).replace(".", ","))
    truth = force_truth(c, "m", digits=8, k=False, invols=False)
    return _done([], rows, truth, encoding="cp1251", newline="\r\n")


@round13("nanonis_generic_sweep_z_deflection.dat",
         "SPECS Nanonis (Generic Sweeper .dat, Z swept)",
         "'[DATA]' after 'Key\\tvalue' lines with 'Sweep channel\\tZ (m)', names "
         "'Z (m)\\tDeflection (V)\\tDeflection [bwd] (V)' sharing one Z column")
def r13_nanonis_generic(rng):
    """Nanonis Generic Sweeper saved as .dat (reconstructed from the Nanonis V5
    user manual: 'Experiment\\tGeneric Sweep', the sweep channel and its limits as
    tab-separated key-value lines, '[DATA]', then the sweep channel once and each
    recorded channel forward and '[bwd]'; the backward pass shares the Z column,
    so the retract runs against the file's rows).  The deflection is in V; the
    sensitivity and spring constant are user lines of the header."""
    c = force_curve(rng, 100, 100)
    head = ["Experiment\tGeneric Sweep", "Date\t24.12.2026 10:21:37", "User\t",
            "Sweep channel\tZ (m)", f"Lower limit\t{e(c.z_a[0], 6)}",
            f"Upper limit\t{e(c.z_a[-1], 6)}", "Settling time (s)\t1E-3",
            "Number of sweeps\t1", f"Spring constant (N/m)\t{g(c.k, 7)}",
            f"Deflection sensitivity (m/V)\t{e(c.invols, 6)}", "", "[DATA]",
            "Z (m)\tDeflection (V)\tDeflection [bwd] (V)"]
    rows = table([c.z_a, c.d_a / c.invols, c.d_r[::-1] / c.invols],
                 fmt=lambda x: e(x, 7))
    c.z_r = c.z_a[::-1].copy()
    truth = force_truth(c, "V", digits=8)
    return _done(head, rows, truth)


@round13("apple_numbers_export_csv_force.csv",
         "Apple Numbers (Export To > CSV, table title row)",
         "the table's title in the first row, 'Piezo extension (µm),Deflection (nm),"
         "Direction' with Approach/Retract labels, UTF-8 without BOM")
def r13_numbers_force(rng):
    """Apple Numbers 'File > Export To > CSV' of a sheet with one table (Apple's
    Numbers user guide: 'Include table names' is on by default and writes the
    table's name on a line of its own above its header row; text cells quoted only
    where needed; UTF-8).  The calibration is not in the table."""
    c = force_curve(rng, 80, 80)
    rows = ["Table 1", "Piezo extension (µm),Deflection (nm),Direction"]
    rows += [f"{g(z * 1e6, 8)},{g(d * 1e9, 8)},Approach" for z, d in zip(c.z_a, c.d_a)]
    rows += [f"{g(z * 1e6, 8)},{g(d * 1e9, 8)},Retract" for z, d in zip(c.z_r, c.d_r)]
    return _done([], rows, force_truth(c, "m", digits=8, k=False, invols=False))


# ===================================================================== frequency responses
@round13("nanoscope_cantilever_tune_export.txt",
         "Bruker NanoScope (Cantilever Tune 'Export > ASCII')",
         "backslash header with '\\Drive frequency', then 'Frequency (kHz)\\t"
         "Amplitude (mV)\\tPhase (deg)'")
def r13_nanoscope_tune(rng):
    """NanoScope's Cantilever Tune panel, 'Export' of the sweep as ASCII
    (reconstructed from the NanoScope user guide's tune description: the sweep's
    parameters in the backslash style of NanoScope headers, then frequency in kHz,
    the amplitude of the deflection signal in mV and the phase in degrees)."""
    f = frf(rng, 160, 200.0, 400e3, gain=float(rng.uniform(20, 200)))
    head = [r"\*Cantilever Tune list", r"\Version: 0x09700201",
            r"\Start frequency: 0.2000 kHz", r"\End frequency: 400.0 kHz",
            r"\Drive amplitude: 60.00 mV", r"\Target amplitude: 1.000 V",
            r"\*File list end", "Frequency (kHz)\tAmplitude (mV)\tPhase (deg)"]
    rows = table([f.freq / 1e3, np.abs(f.h), _phase_deg(f.h)], fmt=lambda x: g(x, 9))
    truth = frf_truth(f, digits=8)
    truth["arrays"]["response.real"] = (f.h.real * 1e-3, None)
    truth["arrays"]["response.imag"] = (f.h.imag * 1e-3, None)
    _set_tol(truth, np.abs(f.h).max() * 1e-3, 8)
    return _done(head, rows, truth, newline="\r\n")


def _set_tol(truth, scale, digits):
    """Real and imaginary parts share one tolerance from the largest |H| (as
    frf_truth), for a truth whose arrays were rescaled after it was made."""
    tol = float(scale) * 10.0 ** (1 - digits)
    for key in ("response.real", "response.imag"):
        truth["arrays"][key] = (truth["arrays"][key][0], tol)


@round13("asylum_ar_tune_save_delimited.txt",
         "Asylum Research AR (Tune panel waves, Igor delimited text with units row)",
         "'Frequency\\tAmplitude\\tPhase' then 'Hz\\tm\\tdeg' as an Igor table copy")
def r13_asylum_tune(rng):
    """Asylum Research's Master Panel 'Tune' waves (Frequency, Amp, Phase) copied from
    an Igor table into a text file with its units row, as AR users share tunes
    (reconstructed: AR tunes store the frequency in Hz, the amplitude in m once the
    InvOLS is applied, the phase in degrees)."""
    f = frf(rng, 180, 40e3, 120e3, gain=float(rng.uniform(5e-9, 40e-9)))
    rows = ["Frequency\tAmplitude\tPhase", "Hz\tm\tdeg"]
    rows += table([f.freq, np.abs(f.h), _phase_deg(f.h)], fmt=lambda x: g(x, 9))
    return _done([], rows, frf_truth(f, digits=8))


@round13("nanosurf_studio_frequency_sweep.csv",
         "Nanosurf Studio (frequency sweep CSV export)",
         "'# key: value' lines, 'Excitation frequency [Hz],Amplitude [V],Phase [°]'")
def r13_nanosurf_sweep(rng):
    """Nanosurf Studio's 'Frequency sweep' (cantilever tune) exported as CSV
    (reconstructed from the Nanosurf Studio documentation: '#' property lines and
    SI units in brackets; the phase in degrees written with the degree sign)."""
    f = frf(rng, 150, 100e3, 250e3, gain=float(rng.uniform(0.3, 3)))
    head = ["# Nanosurf Studio 13.0.2 - Frequency sweep", "# Sweep mode: linear",
            "# Excitation amplitude: 0.1 V", "# Bandwidth: 500 Hz",
            "Excitation frequency [Hz],Amplitude [V],Phase [°]"]
    rows = table([f.freq, np.abs(f.h), _phase_deg(f.h)], fmt=lambda x: e(x, 8), sep=",")
    return _done(head, rows, frf_truth(f, digits=8))


@round13("pyvisa_script_csv_hash_metadata.csv",
         "lab Python (pyvisa script, csv module with '#' metadata)",
         "'# idn: KEYSIGHT TECHNOLOGIES,E5063A,...', '# ifbw_hz: 1000', "
         "'freq_hz,s21_re,s21_im'")
def r13_pyvisa(rng):
    """A lab's pyvisa script that queries a network analyser (':CALC:DATA:SDATA?') and
    writes the trace with Python's csv module after '#' lines of the instrument's
    *IDN? and settings (reconstructed from common practice in lab scripts: the names
    carry the unit after an underscore; real and imaginary parts as the SDATA query
    returns them; repr() of floats)."""
    f = frf(rng, 201, 1e3, 1e6)
    head = ["# idn: KEYSIGHT TECHNOLOGIES,E5063A,MY54100142,A.03.50",
            "# date: 2026-12-24T10:21:37", "# ifbw_hz: 1000", "# power_dbm: -10",
            "# averaging: 4", "freq_hz,s21_re,s21_im"]
    rows = [f"{_py(a)},{_py(b)},{_py(c)}" for a, b, c in zip(f.freq, f.h.real, f.h.imag)]
    return _done(head, rows, frf_truth(f, digits=14))


@round13("bluesky_databroker_table_csv.csv",
         "Bluesky / databroker (run.primary.read() to_dataframe().to_csv())",
         "'seq_num,time,lockin_X,lockin_Y,siggen_frequency' with epoch times and "
         "no units anywhere")
def r13_bluesky(rng):
    """A Bluesky run's primary stream as databroker gives it, saved by pandas
    (databroker's documented 'run.primary.read().to_dataframe()'; suitcase-csv writes
    the same table: seq_num as the index, time in Unix seconds, one column per ophyd
    signal named device_signal).  The units live in the run's descriptor document,
    not in the CSV: the frequency's unit is nowhere in the file.  Truth: Hz with a
    warning, afmid's documented convention for a unit-less frequency (docs/io.md; 14
    corpus files of instruments that write Hz without saying so rely on it).  At first
    contact this truth asked for a refusal, and the file counted as read wrong."""
    f = frf(rng, 120, 1e3, 100e3)
    t0 = 1.798107697e9
    rows = ["seq_num,time,lockin_X,lockin_Y,siggen_frequency"]
    rows += [f"{i + 1},{_py(t0 + 0.35 * i)},{_py(a)},{_py(b)},{_py(fr)}"
             for i, (a, b, fr) in enumerate(zip(f.h.real, f.h.imag, f.freq))]
    return _done([], rows, frf_truth(f, digits=14))


@round13("qcodes_dataset_export_csv.dat",
         "QCoDeS (DataSet.export('csv'), single file)",
         "tab-separated numbers only: setpoint then the measured parameters, no "
         "names, no units")
def r13_qcodes_export(rng):
    """QCoDeS 'dataset.export(export_type="csv")' writes each dependent parameter's
    data as tab-separated text with no header line (QCoDeS' data-export notebook:
    the setpoints followed by the values; the names and units stay in the
    database).  The file is only numbers."""
    f = frf(rng, 100, 1e3, 50e3)
    rows = table([f.freq, f.h.real, f.h.imag], fmt=_py)
    return _done([], rows, error_truth("frf", "columns=",
                                       why="numbers only: no names, no units"))


@round13("labber_log_browser_export.txt",
         "Labber (Log Browser 'Export > Text')",
         "'# ' key-value lines with 'Step channel: Signal generator - Frequency [Hz]', "
         "then 'Signal generator - Frequency [Hz]\\tLock-in - Value [V]' real and "
         "imaginary as 'Lock-in - Value (real)'")
def r13_labber(rng):
    """Labber Log Browser's text export of a log with one step channel and a complex
    log channel (reconstructed from the Labber documentation: channels are named
    'Instrument - Quantity' with the unit in brackets; a complex quantity is written
    as its real and imaginary parts)."""
    f = frf(rng, 151, 500.0, 50e3)
    head = ["# Labber Log Browser export", "# Log name: cantilever_frf_2026-12-24",
            "# Step channel: Signal generator - Frequency [Hz]",
            "# Log channel: Lock-in - Value [V]", "# Points: 151", "#",
            "Signal generator - Frequency [Hz]\tLock-in - Value (real) [V]"
            "\tLock-in - Value (imag) [V]"]
    rows = table([f.freq, f.h.real, f.h.imag], fmt=lambda x: e(x, 10))
    return _done(head, rows, frf_truth(f, digits=10))


# ===================================================================== creep records
@round13("pi_pimikromove_data_recorder_tab.txt",
         "Physik Instrumente PIMikroMove (Data Recorder 'Save as' text, tab)",
         "'# key = value' GCS header with '# SEPARATOR = 9', '# NAME0 = Time', "
         "'# UNIT1 = µm' lines, '# END_HEADER'")
def r13_pimikromove(rng):
    """PIMikroMove's Data Recorder window saved as text: the GCS array format (PI's
    GCS 2.0 commands manual, 'GCS array format': '# KEY = value' lines, SEPARATOR as
    an ASCII code, DIM, NDATA, NAMEn, then END_HEADER) with the time column
    PIMikroMove adds and one 'UNITn' line per column (the unit lines reconstructed
    from PIMikroMove's saved files as described in its manual)."""
    c = _commanded(creep(rng, 200, 1.0))
    head = ["# TYPE = 1", "# SEPARATOR = 9", "# DIM = 3", "# SAMPLE_TIME = 5.025126E-3",
            "# NDATA = 200", "# NAME0 = Time", "# UNIT0 = s",
            "# NAME1 = Target Position of axis 1", "# UNIT1 = µm",
            "# NAME2 = Current Position of axis 1", "# UNIT2 = µm", "# END_HEADER"]
    rows = table([c.t, c.u * 1e6, c.y * 1e6], fmt=lambda x: f"{x:.6f}")
    truth = creep_truth(c, u_unit="m")
    _retol(truth, {"t": 6e-7, "u": 6e-13, "y": 6e-13})
    return _done(head, rows, truth, encoding="cp1252", newline="\r\n")


@round13("madcitylabs_nanodrive_waveform.csv",
         "Mad City Labs Nano-Drive (NanoDrive software waveform save)",
         "'Mad City Labs' header lines, 'Calibration: 200.0 um', then "
         "'Sample,Time (ms),Command (um),Sensor (um)'")
def r13_mcl(rng):
    """Mad City Labs' Nano-Drive control software saving an acquired waveform
    (reconstructed from the Nano-Drive manual's description of waveform
    acquisition: the stage's calibration range in µm, the sample period in ms and
    per-point command and sensor readings in µm, written as 'um')."""
    c = _commanded(creep(rng, 250, 2.5))
    head = ["Mad City Labs Inc. - Nano-Drive Waveform", "Product: Nano-OP100",
            "Axis: Z", "Calibration: 100.0 um", "Sample period: 10.040 ms", ""]
    rows = ["Sample,Time (ms),Command (um),Sensor (um)"]
    rows += [f"{i},{g(t * 1e3, 9)},{g(u * 1e6, 8)},{g(y * 1e6, 8)}"
             for i, (t, u, y) in enumerate(zip(c.t, c.u, c.y))]
    return _done(head, rows, creep_truth(c, u_unit="m", digits=8))


@round13("npoint_lc400_scope_export.csv",
         "nPoint LC.400 (NPview scope 'Export CSV')",
         "'Channel 1 Scope Export' lines, 'Time [us]' and 'Input [V]' 'Sensor [nm]'")
def r13_npoint(rng):
    """nPoint's NPview software (LC.400 controllers) exporting its scope buffer as
    CSV (reconstructed from the LC.400 user manual's scope description: the time
    base in µs ticks, the analog input command in volts and the sensor position in
    nm, a short preamble of the channel's settings)."""
    c = creep(rng, 220, 0.05)
    head = ["nPoint NPview - Channel 1 Scope Export", "Stage: NPXY100Z25",
            "Range: 25 um", "Servo: closed loop", ""]
    rows = ["Time [us],Input [V],Sensor [nm]"]
    rows += [f"{g(t * 1e6, 9)},{g(u, 7)},{g(y * 1e9, 9)}" for t, u, y in zip(c.t, c.u, c.y)]
    return _done(head, rows, creep_truth(c, u_unit="V", digits=8))


@round13("thorlabs_kinesis_kpc101_chart.csv",
         "Thorlabs Kinesis (KPC101 strain-gauge piezo, chart 'Save Data')",
         "'Time (s),Output Voltage (V),Position (µm)' after a 'Device: KPC101 "
         "Serial No. ...' line, UTF-8 BOM")
def r13_kinesis(rng):
    """Thorlabs Kinesis' chart 'Save Data' for a KPC101 strain-gauge piezo controller
    (reconstructed from the Kinesis GUI help's charting page: the device line, then
    a CSV table of time, output voltage and position; Kinesis is a .NET program and
    writes UTF-8 with a BOM)."""
    c = creep(rng, 200, 4.0)
    head = ["Device: KPC101 Serial No. 113250432", "Chart: Position, Output Voltage", ""]
    rows = ["Time (s),Output Voltage (V),Position (µm)"]
    rows += [f"{t:.3f},{u:.2f},{y * 1e6:.4f}" for t, u, y in zip(c.t, c.u, c.y)]
    truth = creep_truth(c, u_unit="V")
    _retol(truth, {"t": 6e-4, "u": 6e-3, "y": 6e-11})
    return _done(head, rows, truth, encoding="utf-8-sig", newline="\r\n")


@round13("attocube_ids3010_export.csv",
         "attocube IDS3010 (web UI 'Realtime' data export)",
         "'# ' settings lines, 'time [s];Axis 1 displacement [pm];Piezo voltage [V]'"
         " with ';' separators")
def r13_attocube(rng):
    """attocube's IDS3010 interferometer web interface exporting a displacement
    record, with the stage's piezo voltage logged on the IDS' analog input
    (reconstructed from the IDS3010 user manual: displacement in pm, ';'-separated
    columns, '#' lines for the measurement settings)."""
    c = creep(rng, 240, 3.0)
    head = ["# attocube IDS3010 - export", "# Working distance: 15 mm",
            "# Sampling: 80 Hz", "# Axis 1: enabled"]
    rows = ["time [s];Axis 1 displacement [pm];Piezo voltage [V]"]
    rows += [f"{g(t, 9)};{g(y * 1e12, 10)};{g(u, 7)}" for t, u, y in zip(c.t, c.u, c.y)]
    return _done(head, rows, creep_truth(c, u_unit="V", digits=8))


@round13("excel_csv_msdos_cp850_creep.csv",
         "Microsoft Excel (Save As 'CSV (MS-DOS)', OEM code page 850)",
         "'Zeit (s);Spannung (V);Weg (µm)' in cp850 ('µ' is byte 0xE6), ';' and "
         "decimal commas")
def r13_excel_msdos(rng):
    """Excel's 'CSV (MS-DOS)' file type on a de-DE Windows: like 'CSV (Trennzeichen-
    getrennt)' but in the OEM code page (850 in Western Europe), where 'µ' is 0xE6
    (Microsoft's description of the CSV (MS-DOS) format; code page 850's table)."""
    c = creep(rng, 180, 1.8)
    rows = ["Zeit (s);Spannung (V);Weg (µm)"]
    rows += [";".join([g(t, 7), g(u, 6), g(y * 1e6, 8)]).replace(".", ",")
             for t, u, y in zip(c.t, c.u, c.y)]
    return _done([], rows, creep_truth(c, u_unit="V", digits=7), encoding="cp850",
                 newline="\r\n")


@round13("apple_numbers_de_export_csv_creep.csv",
         "Apple Numbers (de-DE, Export To > CSV with ';')",
         "'Tabelle 1' title row, 'Zeit [ms];Befehl [V];Auslenkung [nm]' with "
         "decimal commas")
def r13_numbers_de(rng):
    """Apple Numbers in German: 'Exportieren > CSV' writes the table name row and uses
    ';' between cells where the decimal mark is a comma (Apple's Numbers user guide,
    'Export to CSV': the separator follows the region's number format)."""
    c = creep(rng, 160, 1.6)
    rows = ["Tabelle 1", "Zeit [ms];Befehl [V];Auslenkung [nm]"]
    rows += [";".join([g(t * 1e3, 8), g(u, 6), g(y * 1e9, 8)]).replace(".", ",")
             for t, u, y in zip(c.t, c.u, c.y)]
    return _done([], rows, creep_truth(c, u_unit="V", digits=7))


# ===================================================================== thermal spectra
@round13("afm_workshop_thermal_tune_csv.csv",
         "AFM Workshop (Thermal Tune 'Save Data' CSV)",
         "'Thermal Tune' title, 'Spring Constant, N/m:\\t0.2' lines, "
         "'Frequency(kHz),PSD(nm^2/Hz)'")
def r13_afmw_thermal(rng):
    """AFM Workshop's control software saving a thermal tune (reconstructed in the
    style of its force-curve files: a title line, 'Name, unit:<TAB>value' lines,
    a blank line, then a CSV table with the unit in parentheses; the spectrum of the
    calibrated deflection in nm²/Hz, written 'nm^2/Hz')."""
    th = thermal(rng)
    head = ["Thermal Tune", "Software Version:\t4.1.0.12", "",
            "Date:\t24 December 2026", "Time:\t10:21:37",
            f"Spring Constant, N/m:\t{th.k:.6f}",
            f"Deflection Sensitivity, nm/V:\t{th.invols * 1e9:.6f}",
            f"Temperature, K:\t{th.temperature:.3f}", ""]
    rows = ["Frequency(kHz),PSD(nm^2/Hz)"]
    rows += table([th.freq / 1e3, th.psd_m * 1e18], fmt=lambda x: g(x, 9), sep=",")
    truth = thermal_truth(th, unit="m^2/Hz", digits=8)
    truth["constants_rtol"] = 2e-5
    return _done(head, rows, truth, newline="\r\n")


@round13("asylum_ar16_thermal_csv_export.csv",
         "Oxford Instruments Asylum Research AR16 (thermal 'Export CSV')",
         "'# ThermalNote' lines with 'SpringConstant', 'InvOLS', 'ThermalTemperature' "
         "(K), 'Frequency (Hz),Thermal PSD (m^2/Hz)'")
def r13_asylum_thermal(rng):
    """AR16's thermal panel exporting its data as CSV (reconstructed from AR's
    thermal note keys - SpringConstant, InvOLS, ThermalTemperature - written as
    '#' lines, as AR16's force CSV export writes its note, then frequency and the
    PSD of the calibrated deflection)."""
    th = thermal(rng)
    head = ["# ThermalNote: Thermal0003", f"# SpringConstant: {g(th.k, 9)}",
            f"# InvOLS: {g(th.invols, 9)}",
            f"# ThermalTemperature: {g(th.temperature, 9)}",
            "# ThermalFitWidth: 5000"]
    rows = ["Frequency (Hz),Thermal PSD (m^2/Hz)"]
    rows += table([th.freq, th.psd_m], fmt=lambda x: g(x, 10), sep=",")
    return _done(head, rows, thermal_truth(th, unit="m^2/Hz", digits=9))


@round13("jpk_dp8_thermal_noise_csv.csv",
         "Bruker JPK Data Processing 8 (thermal noise 'Export as CSV')",
         "'# sensitivity: 58.8 nm/V' lines and 'Frequency [Hz],Vertical deflection "
         "[V^2/Hz],Fit [V^2/Hz]'")
def r13_jpk_thermal_csv(rng):
    """JPK DP 8 exporting a thermal noise curve as CSV (reconstructed from the .tnd
    text's '# key: value unit' lines, which DP keeps as the CSV's comment header,
    with the columns named 'Name [unit]' as in DP's CSV exports; the fit column
    beside the data)."""
    th = thermal(rng)
    psd = th.psd_m / th.invols ** 2
    fit = psd * rng.uniform(0.97, 1.03, len(psd))
    head = ["# thermal noise data", f"# sensitivity: {g(th.invols * 1e9, 7)} nm/V",
            f"# spring constant: {g(th.k * 1e3, 7)} mN/m",
            f"# settings.temperature: {g(th.temperature - 273.15, 5)} °C"]
    rows = ["Frequency [Hz],Vertical deflection [V^2/Hz],Fit [V^2/Hz]"]
    rows += table([th.freq, psd, fit], fmt=lambda x: g(x, 10), sep=",")
    truth = thermal_truth(th, unit="V^2/Hz", digits=9)
    truth["constants_rtol"] = 2e-5
    return _done(head, rows, truth)


@round13("nanosurf_studio_thermal_tune.csv",
         "Nanosurf Studio (thermal tune CSV export)",
         "'# Spring constant: 0.2 N/m' lines, 'Frequency [Hz],Deflection PSD [V²/Hz]'")
def r13_nanosurf_studio_thermal(rng):
    """Nanosurf Studio's 'Thermal tune' calibration exported as CSV (reconstructed
    like the same program's spectroscopy export: '#' property lines with the unit
    after the value, SI units in brackets, the temperature in °C)."""
    th = thermal(rng)
    head = ["# Nanosurf Studio 13.0.2 - Thermal tune",
            f"# Spring constant: {g(th.k, 7)} N/m",
            f"# Deflection sensitivity: {g(th.invols, 7)} m/V",
            f"# Temperature: {g(th.temperature - 273.15, 6)} °C"]
    rows = ["Frequency [Hz],Deflection PSD [V²/Hz]"]
    rows += table([th.freq, th.psd_m / th.invols ** 2], fmt=lambda x: e(x, 8), sep=",")
    truth = thermal_truth(th, unit="V^2/Hz", digits=8)
    truth["constants_rtol"] = 5e-6
    return _done(head, rows, truth)


@round13("nanoscope_analysis_thermal_tune_csv.csv",
         "Bruker NanoScope Analysis 2 (thermal tune data 'Export > CSV')",
         "NanoScope backslash header as comment-free lines, then 'Frequency(Hz),"
         "Amplitude(pm/sqrt(Hz))'")
def r13_nanoscope_thermal_csv(rng):
    """NanoScope Analysis exporting a saved thermal tune as CSV (reconstructed: the
    NanoScope header lines of the tune's file, then the frequency and the amplitude
    spectral density of the calibrated deflection in pm/√Hz, written
    'pm/sqrt(Hz)')."""
    th = thermal(rng)
    head = [r"\*Thermal Tune list", r"\Version: 0x09700201",
            f"\\@Sens. DeflSens: V {th.invols * 1e9:.4f} nm/V",
            f"\\Spring Constant: {th.k:.5g}",
            f"\\Temperature: {th.temperature - 273.15:.2f} C", r"\*File list end"]
    rows = ["Frequency(Hz),Amplitude(pm/sqrt(Hz))"]
    rows += table([th.freq, np.sqrt(th.psd_m) * 1e12], fmt=lambda x: g(x, 9), sep=",")
    truth = thermal_truth(th, unit="m^2/Hz", digits=8)
    truth["constants_rtol"] = 5e-5
    return _done(head, rows, truth, newline="\r\n")


@round13("excel_text_tab_delimited_cp1252_psd.txt",
         "Microsoft Excel (Save As 'Text (Tab delimited)', cp1252)",
         "'Frequenz (kHz)\\tPSD (V²/Hz)' with '²' as byte 0xB2, decimal commas, "
         "a trailing empty column")
def r13_excel_tab(rng):
    """Excel's 'Text (Tab delimited)' (*.txt) on a de-DE Windows: cells tab-
    separated as shown, in the ANSI code page (cp1252: '²' is 0xB2), decimal commas,
    and a trailing tab where the used range is one column wider than the data
    (Microsoft's file-format list for Excel; the trailing column is a common case of
    a cleared cell)."""
    th = thermal(rng)
    rows = ["Frequenz (kHz)\tPSD (V²/Hz)\t"]
    rows += [f"{g(f / 1e3, 9)}\t{g(p / th.invols ** 2, 8)}\t".replace(".", ",")
             for f, p in zip(th.freq, th.psd_m)]
    truth = thermal_truth(th, unit="V^2/Hz", digits=8, k=False, invols=False,
                          temperature=False)
    return _done([], rows, truth, encoding="cp1252", newline="\r\n")


@round13("labber_spectrum_analyzer_psd.txt",
         "Labber (Log Browser 'Export > Text' of a spectrum-analyser trace)",
         "'# ' lines, 'Spectrum analyzer - Frequency [Hz]\\tSpectrum analyzer - "
         "PSD [V^2/Hz]'")
def r13_labber_psd(rng):
    """Labber's text export of a spectrum analyser's PSD trace (reconstructed as the
    Labber frequency-response export above: 'Instrument - Quantity [unit]' names;
    the cantilever's calibration is not in the log, so none is expected)."""
    th = thermal(rng)
    head = ["# Labber Log Browser export", "# Log name: thermal_2026-12-24",
            "# Trace: Spectrum analyzer - PSD", "#"]
    rows = ["Spectrum analyzer - Frequency [Hz]\tSpectrum analyzer - PSD [V^2/Hz]"]
    rows += table([th.freq, th.psd_m / th.invols ** 2], fmt=lambda x: e(x, 9))
    return _done(head, rows, thermal_truth(th, unit="V^2/Hz", digits=9, k=False,
                                           invols=False, temperature=False))


# ===================================================================== writing
make_round13 = round_maker(13, ROUND13, OUT)


if __name__ == "__main__":
    run_round(make_round13, OUT)
