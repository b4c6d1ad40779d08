"""Write tests/data/layouts_round16/: the sixteenth held-out round of issue 14's measure.

    python scripts/make_layouts_round16.py [OUTDIR]    (default tests/data/layouts_round16)

Half are the files a new user tries first, in export options and versions of the AFM
vendors not yet in the corpus (NanoScope Analysis 2 CSV, JPK DP 7 with the capacitive
sensor and series time, Nanosurf CoreAFM, NT-MDT Nova Px forward/backward, Park XEI 5
thermal, NanoScope 10 thermal, Nanosurf CX, AFM Workshop cantilever tune, Nanonis OC4
generic sweeper, Nanosurf C3000 frequency sweep), creep records of scanner controllers
(PI E-712, Mad City Labs, Thorlabs BPC303, attocube AMC300) and network/lock-in sweeps
of lab Python (pyvisa + pandas R/Theta, suitcase-csv); half are structures earlier rounds
lack (a single Z column with a turning point, a labelled 'Retract' block after a blank
line, a record with no time column but a sample rate, PSD units spelt 'm**2/Hz',
constants in a side block beside the data, ...).  Seven of each kind.

They were written from manuals and public documentation BEFORE afmid's readers were
changed for them, and measured on a frozen reader first (afmid at e4312eb).  As in
scripts/make_layouts.py, a writer's docstring says where its layout was learnt;
"reconstructed" means it follows the documented options but was not checked against a
file of that program.  No code was copied.

The truth schema is make_layouts.py's held-out truth with ``heldout_round: 16``.  Truth
follows docs/io.md's conventions: z is the extension in time order (a height falling on
approach is negated, the truth offset by its start), a retract stored along the
approach's z axis is put in time order, a single z column is split at its turning point,
a descending sweep is read ascending, a unit-less frequency is Hz (with a warning), a
record without a time column takes the header's sample rate, and a file that truly
lacks a unit is a refusal naming the column and ``units=``.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from make_layouts import round_maker, run_round  # noqa: E402
from make_layouts import (Creep, Made, _db, creep, creep_truth, e, eng,  # noqa: E402
                          force_curve, force_truth, frf, frf_truth, g,
                          layout, table, thermal, thermal_truth)

OUT = Path(__file__).resolve().parents[1] / "tests" / "data" / "layouts_round16"
ROUND16: dict[str, tuple] = {}
R16 = {"heldout_round": 16}


def round16(name, family, note):
    """Register ``fn(rng) -> Made`` as the writer of round-16 file ``name``."""
    return layout(name, family, note, registry=ROUND16)


def _done(head, rows, truth, **kw):
    """A Made from header lines, data lines and a truth record of this round."""
    return Made("\n".join(head + rows) + "\n", {**truth, **R16}, **kw)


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
@round16("nanoscope_analysis2_force_csv_defl_volts.csv",
         "Bruker NanoScope Analysis 2.0 (force 'Export > ASCII' as CSV, no header, volts)",
         "'Calc_Ramp_Ex_nm,Calc_Ramp_Rt_nm,Defl_V_Ex,Defl_V_Rt', retract along the ramp")
def r16_nanoscope2_csv(rng):
    """NanoScope Analysis 2.0 exporting a force curve as comma-separated ASCII without
    the header (channel names of the NanoScope ASCII export, as round 15's 1.9 file;
    deflection left in volts).  Rows run along the ramp, so the retract columns run
    against time; the truth is in time order.  Reconstructed."""
    c = force_curve(rng, 128, 128)
    rows = ["Calc_Ramp_Ex_nm,Calc_Ramp_Rt_nm,Defl_V_Ex,Defl_V_Rt"]
    rows += table([c.z_a * 1e9, c.z_r[::-1] * 1e9, c.d_a / c.invols,
                   c.d_r[::-1] / c.invols], fmt=lambda x: g(x, 8), sep=",")
    return _done([], rows, force_truth(c, "V", k=False, invols=False, digits=7),
                 newline="\r\n")


@round16("jpk_dp7_text_capacitive_series_time.txt",
         "Bruker JPK Data Processing 7 (force 'Export > Text', capacitive sensor height, "
         "series time, force in N)",
         "'# segment: extend' and '# segment: retract' blocks, '# columns: "
         "capacitiveSensorHeight vDeflection seriesTime', '# units: m N s'")
def r16_jpk_dp7(rng):
    """JPK DP 7 'Export > Text' with the capacitive sensor height, the calibrated
    deflection (N) and the series time ticked (the '#' keys of JPK's text export as
    make_layouts.jpk_volts; afmformats' fmt_jpk names capacitiveSensorHeight and
    seriesTime).  The sensor height falls on approach.  Reconstructed."""
    c = force_curve(rng, 120, 120)
    h0 = 6.0e-6
    blocks = []
    for seg, z, d, t, idx in (("extend", c.z_a, c.d_a, c.t_a, 0),
                              ("retract", c.z_r, c.d_r, c.t_r, 1)):
        blocks += [f"# segmentIndex: {idx}", f"# segment: {seg}",
                   f"# springConstant: {g(c.k, 8)}", f"# sensitivity: {g(c.invols, 8)}",
                   "# columns: capacitiveSensorHeight vDeflection seriesTime",
                   '# fancyNames: "Height (measured & smoothed)" "Vertical Deflection" '
                   '"Series Time"', "# units: m N s"]
        blocks += table([h0 - z, d * c.k, t], fmt=lambda x: g(x, 10), sep=" ")
        blocks += ["", ""]
    truth = force_truth(c, "N", z_offset=-h0, digits=9, time=True)
    return _done(["# xPosition: 0.0", "# yPosition: 0.0", "# index: 3"], blocks[:-2],
                 truth)


@round16("nanosurf_coreafm_spectroscopy_semicolon.csv",
         "Nanosurf CoreAFM (spectroscopy 'Export > CSV', forward/backward, ';')",
         "'Time [s];Z-Axis Sensor Forward [m];Deflection Forward [N];Z-Axis Sensor "
         "Backward [m];Deflection Backward [N]'")
def r16_coreafm(rng):
    """Nanosurf CoreAFM software exporting a spectroscopy to CSV (reconstructed from
    the Nanosurf spectroscopy exports in the corpus: 'Name [unit]' headings with
    Forward/Backward, ';' separated; the forward and backward share a time column of
    the row index times the interval, each pass in time order)."""
    c = force_curve(rng, 100, 100)
    t = np.arange(100) * 1e-3
    rows = ["Time [s];Z-Axis Sensor Forward [m];Deflection Forward [N];"
            "Z-Axis Sensor Backward [m];Deflection Backward [N]"]
    rows += table([t, c.z_a, c.d_a * c.k, c.z_r, c.d_r * c.k],
                  fmt=lambda x: e(x, 9), sep=";")
    return _done(["Nanosurf CoreAFM Spectroscopy", f"Spring constant;{g(c.k, 8)};N/m", ""],
                 rows, force_truth(c, "N", invols=False, digits=9), newline="\r\n")


@round16("ntmdt_nova_px_en_force_fwd_bwd.txt",
         "NT-MDT Nova Px (en-US, force curve 'Export > ASCII', Forward/Backward, DFL nm)",
         "'Z Forward, nm\\tDFL Forward, nm\\tZ Backward, nm\\tDFL Backward, nm'")
def r16_ntmdt_fwd_bwd(rng):
    """Nova Px exporting a calibrated spectroscopy curve to ASCII in the English
    interface (Nova's 'Name, unit' labels, tab separated; forward and backward side by
    side, each in time order; Z is the scanner extension).  Reconstructed."""
    c = force_curve(rng, 110, 110)
    rows = ["Z Forward, nm\tDFL Forward, nm\tZ Backward, nm\tDFL Backward, nm"]
    rows += table([c.z_a * 1e9, c.d_a * 1e9, c.z_r * 1e9, c.d_r * 1e9],
                  fmt=lambda x: g(x, 9))
    return _done([], rows, force_truth(c, "m", k=False, invols=False, digits=8),
                 newline="\r\n")


@round16("google_sheets_download_csv_force.csv",
         "Google Sheets (File > Download > CSV of a force curve sheet)",
         "'Z approach (nm),Deflection approach (nN),Z retract (nm),Deflection retract "
         "(nN)', LF line ends, no BOM")
def r16_google_sheets(rng):
    """A force curve pasted into Google Sheets and downloaded as CSV (Google Sheets
    help: the current sheet as comma-separated values, UTF-8 without BOM; a shorter
    retract leaves empty cells).  Reconstructed."""
    c = force_curve(rng, 100, 90)
    rows = ["Z approach (nm),Deflection approach (nN),Z retract (nm),"
            "Deflection retract (nN)"]
    rows += table([c.z_a * 1e9, c.d_a * c.k * 1e9, c.z_r * 1e9, c.d_r * c.k * 1e9],
                  fmt=lambda x: g(x, 9), sep=",")
    return _done([], rows, force_truth(c, "N", k=False, invols=False, digits=8))


@round16("asylum_ar_force_csv_single_zsnsr_turning.csv",
         "Oxford Instruments Asylum Research AR 16 (force 'Export CSV' of whole waves, "
         "one ZSnsr column)",
         "'Raw (V),Defl (m),ZSnsr (m)': approach and retract in one column, no Indexes")
def r16_asylum_single(rng):
    """An AR force curve exported as whole waves (not split into Ext/Ret): one ZSnsr
    column running down then back up, with no Indexes note (reconstructed from the AR
    wave names Raw, Defl, ZSnsr).  ZSnsr is a height, falling on approach; the segments
    meet at the turning point (docs/io.md rule 7)."""
    c = force_curve(rng, 120, 120)
    h0 = 2.0e-6
    z = np.concatenate([h0 - c.z_a, h0 - c.z_r])
    d = np.concatenate([c.d_a, c.d_r])
    rows = ["Raw (V),Defl (m),ZSnsr (m)"]
    rows += table([d / c.invols, d, z], fmt=lambda x: g(x, 10), sep=",")
    return _done([], rows, force_truth(c, "m", k=False, invols=False, split="turning",
                                       z_offset=-h0, digits=9))


@round16("horiba_smartspm_force_text_retract_block.txt",
         "HORIBA SmartSPM (force curve 'Save as text', approach then a 'Retract' block)",
         "'Approach' label line, rows, blank line, 'Retract' label line, rows; "
         "'Z, nm\\tDeflection, nm'")
def r16_horiba_blocks(rng):
    """SmartSPM (AIST-NT) saving a force curve as text, one labelled block per pass
    (reconstructed: a label line names each block, the names row repeats, each pass
    in time order)."""
    c = force_curve(rng, 100, 100)
    rows = ["Approach", "Z, nm\tDeflection, nm"]
    rows += table([c.z_a * 1e9, c.d_a * 1e9], fmt=lambda x: g(x, 9))
    rows += ["", "Retract", "Z, nm\tDeflection, nm"]
    rows += table([c.z_r * 1e9, c.d_r * 1e9], fmt=lambda x: g(x, 9))
    return _done(["HORIBA SmartSPM force curve", ""], rows,
                 force_truth(c, "m", k=False, invols=False, digits=8), newline="\r\n")


# ===================================================================== FRFs
@round16("pyvisa_sr830_pandas_r_theta.csv",
         "lab Python (pyvisa SR830 sweep, '# ' lines then pandas to_csv, R and Theta)",
         "'# key: value' lines, 'frequency (Hz),R (V),theta (deg)'")
def r16_pyvisa_r_theta(rng):
    """A lab script writing '# ' metadata lines to the file, then
    ``df.to_csv(f, index=False)`` of the SR830's R and Theta (pandas documentation;
    SR830 manual: OUTP? 3 is R, 4 is theta in degrees)."""
    f = frf(rng, 120, 300.0, 100e3)
    head = ["# instrument: SRS SR830 GPIB::8", "# sine_out: 0.5 V", "# tau: 10 ms"]
    rows = ["frequency (Hz),R (V),theta (deg)"]
    rows += [f"{a!r},{b!r},{c!r}" for a, b, c in
             zip(f.freq.tolist(), *[x.tolist() for x in _mag_deg(f.h)])]
    return _done(head, rows, frf_truth(f, digits=12))


@round16("suitcase_csv_primary_stream.csv",
         "Bluesky suitcase-csv (export of a run's primary stream)",
         "',time,seq_num,fg_freq,lockin_x,lockin_y': pandas index column, no units")
def r16_suitcase(rng):
    """``suitcase.csv.export(docs, dir)`` of a Bluesky run (suitcase-csv documentation:
    one CSV per stream, the event table written by pandas with its index; units stay
    in the descriptor).  The frequency is unit-less: Hz with a warning (docs/io.md);
    X and Y are the lock-in's real and imaginary parts.  Reconstructed."""
    f = frf(rng, 110, 200.0, 80e3)
    t0 = 1798120000.25
    rows = [",time,seq_num,fg_freq,lockin_x,lockin_y"]
    rows += [f"{i},{t0 + 0.2 * i!r},{i + 1},{a!r},{b!r},{c!r}" for i, (a, b, c) in
             enumerate(zip(f.freq.tolist(), f.h.real.tolist(), f.h.imag.tolist()))]
    return _done([], rows, frf_truth(f, digits=12))


@round16("nanosurf_c3000_frequency_sweep_text.txt",
         "Nanosurf C3000 (cantilever frequency sweep 'Export > Text')",
         "'Frequency [Hz];Amplitude [V];Phase [°]' after a few header lines, cp1252")
def r16_c3000_sweep(rng):
    """The C3000 software's 'Vibrating Cantilever' frequency sweep exported as text
    (reconstructed from Nanosurf's easyScan 2/C3000 text exports: ';' separated,
    'Name [unit]', ANSI code page)."""
    f = frf(rng, 150, 100e3, 300e3)
    head = ["Nanosurf C3000 Frequency Sweep", "Excitation: 0.1 V", ""]
    rows = ["Frequency [Hz];Amplitude [V];Phase [°]"]
    rows += table([f.freq, *_mag_deg(f.h)], fmt=lambda x: g(x, 9), sep=";")
    return _done(head, rows, frf_truth(f, digits=8), encoding="cp1252", newline="\r\n")


@round16("nanonis_generic_sweeper_oc4_frequency.dat",
         "SPECS Nanonis (Generic Sweeper .dat, OC4 excitation frequency swept)",
         "header items, '[DATA]', 'OC4.Frequency (Hz)\\tOC4.Amplitude (V)\\t"
         "OC4.Phase (deg)', descending")
def r16_nanonis_sweeper(rng):
    """The Nanonis Generic Sweeper sweeping the OC4 excitation frequency downwards
    (the .dat layout of the Nanosurf/Nanonis manual: 'key<TAB>value' items, '[DATA]',
    'Name (unit)' headings; reconstructed).  Descending: read ascending."""
    f = frf(rng, 140, 150e3, 350e3)
    head = ["Experiment\tGeneric Sweep\t", "Date\t24.12.2026 14:05:10\t",
            "Sweep channel\tOC4.Frequency (Hz)\t", "Settling time (s)\t5E-3\t", "",
            "[DATA]"]
    rows = ["OC4.Frequency (Hz)\tOC4.Amplitude (V)\tOC4.Phase (deg)"]
    rows += table([f.freq[::-1], *[x[::-1] for x in _mag_deg(f.h)]],
                  fmt=lambda x: eng(x, 8))
    return _done(head, rows, frf_truth(f, digits=7))


@round16("afm_workshop_cantilever_tune_csv.csv",
         "AFM Workshop (Cantilever Tune 'Save Data' CSV)",
         "'Frequency (kHz),Amplitude (V),Phase (Degrees)' after 'Key, unit: value' lines")
def r16_afmw_tune(rng):
    """AFM Workshop's cantilever tune saved as CSV (reconstructed from the AFM
    Workshop 'Key, unit: value' header of the real curves in layouts_public; phase
    spelt 'Degrees')."""
    f = frf(rng, 150, 150e3, 400e3)
    head = ["AFM Workshop Cantilever Tune", "Drive Amplitude, V: 0.5", ""]
    rows = ["Frequency (kHz),Amplitude (V),Phase (Degrees)"]
    rows += table([f.freq / 1e3, *_mag_deg(f.h)], fmt=lambda x: g(x, 9), sep=",")
    return _done(head, rows, frf_truth(f, digits=8), newline="\r\n")


@round16("excel_pt_br_bode_cp1252.csv",
         "Microsoft Excel (pt-BR, CSV with ';' and decimal comma, Bode table, cp1252)",
         "'Frequência (Hz);Ganho (dB);Fase (°)'")
def r16_excel_pt_br(rng):
    """Excel in Brazilian Portuguese saving 'CSV (separado por vírgulas)': ';' as the
    list separator, decimal comma, the ANSI code page."""
    f = frf(rng, 120, 100.0, 60e3)
    rows = ["Frequência (Hz);Ganho (dB);Fase (°)"]
    rows += [_dc([g(a, 9), g(b, 8), g(c, 8)]) for a, b, c in zip(f.freq, *_db(f.h))]
    return _done([], rows, frf_truth(f, digits=7), encoding="cp1252", newline="\r\n")


@round16("keysight_e5061b_csv_begin_end_block_mhz.csv",
         "Keysight E5061B (Save Data as CSV of a gain-phase trace, MHz stimulus, "
         "BEGIN/END block)",
         "'!CSV A.01.01' lines, 'BEGIN CH1_DATA', 'Freq(MHz),Gain Magnitude(dB),Gain "
         "Phase(deg)', 'END'")
def r16_e5061b_block(rng):
    """The ENA's gain-phase port saved as CSV with the stimulus in MHz (the PNA/ENA
    'CSV A.01.01' layout of the Keysight help: '!' comment lines, BEGIN/END around the
    data block; reconstructed for the gain-phase names)."""
    f = frf(rng, 160, 10e3, 2e6)
    head = ["!CSV A.01.01", "!Keysight Technologies,E5061B,MY12345678,A.03.20",
            "!Date: Thursday, December 24, 2026 14:20:11", "!Source: Standard", "",
            "BEGIN CH1_DATA"]
    rows = ["Freq(MHz),Gain Magnitude(dB),Gain Phase(deg)"]
    rows += table([f.freq / 1e6, *_db(f.h)], fmt=lambda x: e(x, 9), sep=",")
    rows += ["END"]
    return _done(head, rows, frf_truth(f, digits=8), newline="\r\n")


# ===================================================================== creep
@round16("pi_e712_recorder_export_nm_ms.txt",
         "Physik Instrumente E-712 (PIMikroMove Data Recorder 'Export', nm and ms)",
         "'Time [ms]\\tTarget Position Z [nm]\\tCurrent Position Z [nm]', tab")
def r16_pi_e712(rng):
    """PIMikroMove's data recorder window exported to text with the axis in nm and the
    time in ms as the E-712's display units were set (reconstructed from the GCS
    manual's record option names)."""
    c = _commanded(creep(rng, 200, 1.0), 1e-6)
    head = ["PIMikroMove Data Recorder Export", "Controller\tE-712.3CDA", ""]
    rows = ["Time [ms]\tTarget Position Z [nm]\tCurrent Position Z [nm]"]
    rows += table([c.t * 1e3, c.u * 1e9, c.y * 1e9], fmt=lambda x: g(x, 9))
    return _done(head, rows, creep_truth(c, u_unit="m", digits=8), newline="\r\n")


@round16("madcitylabs_nanodrive_setpoint_ms.txt",
         "Mad City Labs Nano-Drive (NanoDrive utility 'Waveform > Save', ms and um)",
         "'Time(ms)\\tSetpoint(um)\\tSensor(um)' with no space before the unit")
def r16_mcl_setpoint(rng):
    """The Mad City Labs NanoDrive utility saving a waveform acquisition (reconstructed:
    the command as a setpoint position and the sensor reading, both in microns, time
    in ms, units glued in parentheses)."""
    c = _commanded(creep(rng, 200, 0.5), 0.5e-6)
    rows = ["Time(ms)\tSetpoint(um)\tSensor(um)"]
    rows += table([c.t * 1e3, c.u * 1e6, c.y * 1e6], fmt=lambda x: g(x, 9))
    return _done(["Nano-Drive Z axis waveform", ""], rows,
                 creep_truth(c, u_unit="m", digits=8), newline="\r\n")


@round16("thorlabs_kinesis_bpc303_tab_ms.txt",
         "Thorlabs Kinesis (BPC303 benchtop piezo, 'Save Data' tab text, ms)",
         "'Time (ms)\\tVoltage (V)\\tPosition (µm)', utf-8")
def r16_bpc303(rng):
    """Kinesis' BPC303 chart saved as tab text (reconstructed as round 15's KPZ101
    file, tab separated, the time in ms as the chart's axis shows it)."""
    c = creep(rng, 200, 2.0)
    head = ["Device\tBPC303 71000123", "Channel\t1", ""]
    rows = ["Time (ms)\tVoltage (V)\tPosition (µm)"]
    rows += table([c.t * 1e3, c.u, c.y * 1e6], fmt=lambda x: g(x, 8))
    return _done(head, rows, creep_truth(c, u_unit="V", digits=7), newline="\r\n")


@round16("attocube_amc300_webui_export.csv",
         "attocube AMC300 (web UI 'Export CSV' of the position chart)",
         "'Time [s],Position Axis 1 [nm],Output Voltage Axis 1 [V]': position before "
         "voltage")
def r16_amc300(rng):
    """The AMC300's web interface exporting its chart (reconstructed: 'Name [unit]'
    headings per axis, the position column before the output voltage)."""
    c = creep(rng, 200, 2.0)
    rows = ["Time [s],Position Axis 1 [nm],Output Voltage Axis 1 [V]"]
    rows += table([c.t, c.y * 1e9, c.u], fmt=lambda x: g(x, 9), sep=",")
    return _done([], rows, creep_truth(c, u_unit="V", digits=8))


@round16("labber_csv_export_piezo_step.csv",
         "Labber (Log Browser 'Export > CSV' of a piezo step time trace)",
         "'Time [s],Piezo DAC - Voltage [V],Cap sensor - Position [m]'")
def r16_labber_creep(rng):
    """Labber's Log Browser exporting a time trace to CSV (Labber manual: channel names
    'Instrument - Quantity', units in brackets)."""
    c = creep(rng, 200, 2.0)
    rows = ["Time [s],Piezo DAC - Voltage [V],Cap sensor - Position [m]"]
    rows += table([c.t, c.u, c.y], fmt=lambda x: e(x, 10), sep=",")
    return _done([], rows, creep_truth(c, u_unit="V", digits=9))


@round16("excel_fr_fr_creep_point_virgule.csv",
         "Microsoft Excel (fr-FR, 'CSV (séparateur: point-virgule)' of a creep, cp1252)",
         "'Temps (s);Tension (V);Position (µm)', decimal comma")
def r16_excel_fr_creep(rng):
    """Excel in French saving 'CSV (séparateur: point-virgule)': ';', decimal comma,
    cp1252 ('µ' is 0xB5)."""
    c = creep(rng, 200, 2.0)
    rows = ["Temps (s);Tension (V);Position (µm)"]
    rows += [_dc([g(t, 8), g(u, 8), g(y * 1e6, 8)]) for t, u, y in zip(c.t, c.u, c.y)]
    return _done([], rows, creep_truth(c, u_unit="V", digits=7), encoding="cp1252",
                 newline="\r\n")


@round16("madlib_savetxt_sample_rate_no_time.txt",
         "Mad City Labs Madlib (Python read_waveform saved with numpy.savetxt, sample "
         "rate in the header, no time column)",
         "'# sample_rate_Hz: 2000' line, '# command_V sensor_um' names, two columns")
def r16_madlib_rate(rng):
    """A lab script reading a Nano-Drive waveform with MCL's Madlib and saving it with
    ``np.savetxt(header=...)`` (numpy: '# ' before each header line): no time column,
    the sample rate as a header line; docs/io.md takes t from it."""
    c = creep(rng, 201, 0.1)
    head = ["# Nano-Drive waveform, axis Z", "# sample_rate_Hz: 2000",
            "# command_V sensor_um"]
    rows = table([c.u, c.y * 1e6], fmt=lambda x: f"{x:.12e}", sep=" ")
    return _done(head, rows, creep_truth(c, u_unit="V", digits=11))


# ===================================================================== thermal
@round16("nanoscope10_thermal_tune_csv_fm_rthz_khz.csv",
         "Bruker NanoScope 10 (thermal tune 'Export > CSV', kHz and fm/√Hz)",
         "'Frequency (kHz),Amplitude (fm/√Hz)' after 'Spring Constant (N/m),...' lines")
def r16_ns10_thermal(rng):
    """NanoScope 10's thermal tune exported as CSV with the axes as displayed
    (reconstructed: 'Name (unit),value' lines for the probe, then the ASD in fm/√Hz
    over kHz, UTF-8)."""
    th = thermal(rng)
    head = ["NanoScope 10 Thermal Tune", f"Spring Constant (N/m),{g(th.k, 7)}",
            f"Deflection Sensitivity (nm/V),{g(th.invols * 1e9, 7)}", ""]
    rows = ["Frequency (kHz),Amplitude (fm/\u221aHz)"]
    rows += table([th.freq / 1e3, np.sqrt(th.psd_m) * 1e15], fmt=lambda x: g(x, 9),
                  sep=",")
    truth = thermal_truth(th, unit="m^2/Hz", digits=8, temperature=False)
    truth["constants_rtol"] = 2e-6
    return _done(head, rows, truth, newline="\r\n")


@round16("jpk_dp7_thermal_text_asd_metres.txt",
         "Bruker JPK Data Processing 7 (thermal noise 'Export > Text', ASD in m/sqrt(Hz))",
         "'# columns: frequency amplitude', '# units: Hz m/sqrt(Hz)', '# temperature' in K")
def r16_jpk_dp7_thermal(rng):
    """JPK DP 7 exporting a calibrated thermal noise spectrum as text (the '#' keys of
    JPK's text exports; the amplitude spectral density in m/sqrt(Hz)).
    Reconstructed."""
    th = thermal(rng)
    head = ["# JPK thermal noise export", f"# springConstant: {g(th.k, 9)}",
            f"# sensitivity: {g(th.invols, 9)}", f"# temperature: {g(th.temperature, 9)}",
            "# columns: frequency amplitude", "# units: Hz m/sqrt(Hz)"]
    rows = table([th.freq, np.sqrt(th.psd_m)], fmt=lambda x: g(x, 10), sep=" ")
    return _done(head, rows, thermal_truth(th, unit="m^2/Hz", digits=9))


@round16("park_xei5_thermal_csv.csv",
         "Park Systems XEI 5 (thermal tune 'Export > CSV')",
         "'Spring Constant,2.8,N/m' items, 'Frequency(Hz),PSD(m^2/Hz)'")
def r16_park_xei5_thermal(rng):
    """XEI 5 exporting a thermal tune (reconstructed as round 15's XEI 5 F/D export:
    'name,value,unit' header cells, names with glued units)."""
    th = thermal(rng)
    head = ["Park Systems XEI 5.2.1 Thermal Tune", f"Spring Constant,{g(th.k, 7)},N/m",
            f"Temperature,{g(th.temperature, 7)},K", ""]
    rows = ["Frequency(Hz),PSD(m^2/Hz)"]
    rows += table([th.freq, th.psd_m], fmt=lambda x: e(x, 8), sep=",")
    truth = thermal_truth(th, unit="m^2/Hz", digits=8, invols=False)
    truth["constants_rtol"] = 2e-6
    return _done(head, rows, truth, newline="\r\n")


@round16("nanosurf_cx_thermal_tuning_export.txt",
         "Nanosurf CX (thermal tuning 'Export', PSD in m^2/Hz, tab)",
         "'Spring constant\\t0.2 N/m' lines, 'Frequency [Hz]\\tPSD [m^2/Hz]\\tFit "
         "[m^2/Hz]'")
def r16_nanosurf_cx(rng):
    """Nanosurf CX software exporting a thermal tuning with the fit column
    (reconstructed from the Nanosurf thermal exports in the corpus)."""
    th = thermal(rng)
    fit = np.convolve(th.psd_m, np.ones(9) / 9, mode="same")
    head = ["Nanosurf CX Thermal Tuning", f"Spring constant\t{g(th.k, 8)} N/m",
            f"Temperature\t{g(th.temperature, 8)} K", ""]
    rows = ["Frequency [Hz]\tPSD [m^2/Hz]\tFit [m^2/Hz]"]
    rows += table([th.freq, th.psd_m, fit], fmt=lambda x: e(x, 9))
    truth = thermal_truth(th, unit="m^2/Hz", digits=9, invols=False)
    truth["constants_rtol"] = 2e-7
    return _done(head, rows, truth, newline="\r\n")


@round16("scipy_welch_pandas_power_units.csv",
         "lab Python (scipy.signal.welch saved with pandas to_csv, 'm**2/Hz' units)",
         "'frequency [Hz],psd [m**2/Hz]': Python's power operator in the unit")
def r16_welch_pow(rng):
    """A script computing the PSD with ``scipy.signal.welch`` and saving
    ``pd.DataFrame(...).to_csv(index=False)`` with the unit written in Python's
    notation ('**' for the power; pint writes units this way)."""
    th = thermal(rng)
    rows = ["frequency [Hz],psd [m**2/Hz]"]
    rows += [f"{a!r},{b!r}" for a, b in zip(th.freq.tolist(), th.psd_m.tolist())]
    return _done([], rows, thermal_truth(th, unit="m^2/Hz", digits=12, k=False,
                                         invols=False, temperature=False))


@round16("excel_en_us_thermal_side_block_constants.csv",
         "Microsoft Excel (en-US CSV, calibration in a side block beside the data)",
         "'Frequency (Hz),PSD (V^2/Hz),,Spring constant (N/m),0.1' rows: constants in "
         "columns D:E of the first rows")
def r16_excel_side_block(rng):
    """A lab spreadsheet keeping the calibration beside the spectrum (columns D:E of
    the first rows), saved as CSV: the data rows below the block have empty cells
    there.  Reconstructed."""
    th = thermal(rng)
    side = [("Spring constant (N/m)", g(th.k, 8)),
            ("InvOLS (nm/V)", g(th.invols * 1e9, 8)),
            ("Temperature (K)", g(th.temperature, 8))]
    rows = ["Frequency (Hz),PSD (V^2/Hz),,Calibration,"]
    data = table([th.freq, th.psd_m / th.invols ** 2], fmt=lambda x: g(x, 9), sep=",")
    for i, line in enumerate(data):
        extra = f",{side[i][0]},{side[i][1]}" if i < len(side) else ",,"
        rows.append(line + "," + extra)
    truth = thermal_truth(th, unit="V^2/Hz", digits=8)
    truth["constants_rtol"] = 2e-7
    return _done([], rows, truth, newline="\r\n")


@round16("asylum_jupiter_ar18_thermal_waves_units_row.csv",
         "Oxford Instruments Asylum Research Jupiter XR (AR 18 thermal 'Export CSV' of "
         "the thermal waves, units row, fit beside)",
         "'ThermalFrequency,ThermalAmplitude,ThermalFit' over 'Hz,m/\u221aHz,m/\u221aHz'")
def r16_jupiter_thermal(rng):
    """AR 18 on a Jupiter XR exporting the thermal panel's waves to CSV with wave names
    and a units row (reconstructed from the AR thermal waves and the names/units rows
    of round 15's Cypher export); the SHO fit beside the data, the spring constant in
    a note line."""
    th = thermal(rng)
    asd = np.sqrt(th.psd_m)
    fit = np.convolve(asd, np.ones(9) / 9, mode="same")
    head = [f"SpringConstant: {g(th.k, 9)}", f"InvOLS: {g(th.invols, 9)}",
            f"ThermalTemperature: {g(th.temperature, 9)}"]
    rows = ["ThermalFrequency,ThermalAmplitude,ThermalFit", "Hz,m/\u221aHz,m/\u221aHz"]
    rows += table([th.freq, asd, fit], fmt=lambda x: g(x, 10), sep=",")
    return _done(head, rows, thermal_truth(th, unit="m^2/Hz", digits=9))


# ===================================================================== writing
make_round16 = round_maker(16, ROUND16, OUT)


if __name__ == "__main__":
    run_round(make_round16, OUT)
