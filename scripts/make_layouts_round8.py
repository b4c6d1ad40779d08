"""Write tests/data/layouts_round8/: the eighth held-out round of issue 14's measure.

    python scripts/make_layouts_round8.py [OUTDIR]     (default tests/data/layouts_round8)

Twenty-four small files of software (or variants of it) that no earlier folder holds
(tests/data/layouts/, layouts_heldout/, layouts_public/, layouts_public_round7/),
weighted to what rounds 6-7 (real public files) could not cover: thermal tunes and
PSD/ASD text exports, creep/step records from oscilloscopes, loggers and LabVIEW,
force curves of other AFM families, and frequency responses of other analysers.

They were written from manuals and public readers' documentation BEFORE afmid's
readers were changed for them, and measured on a frozen reader first (afmid at
c274eaa).  As in scripts/make_layouts.py, a writer's docstring cites where its layout
was learnt; "reconstructed" means the layout follows the vendor's documented fields
but was not checked against a file of that program, so it may differ from a given
software version in details a general reader must absorb.  No code was copied.

The truth schema is make_layouts.py's held-out truth with ``heldout_round: 8``; the
helpers (physics in SI, number formats, truth records, the writer) are imported from it.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from make_layouts import round_maker, run_round  # noqa: E402
from make_layouts import (ROOT, Made, _db, _lvm_header, _retol, creep,  # noqa: E402
                          creep_truth, e, error_truth, force_curve, force_truth, frf,
                          frf_truth, g, layout, table, thermal, thermal_truth)

OUT = ROOT / "tests" / "data" / "layouts_round8"
ROUND8: dict[str, tuple] = {}
R8 = {"heldout_round": 8}


def round8(name, family, note):
    """Register ``fn(rng) -> Made`` as the writer of round-8 file ``name``."""
    return layout(name, family, note, registry=ROUND8)


def _volts_sensor_error(column):
    return error_truth("creep", column, "units={'y'",
                       why="the sensor is in V and no file line gives its m/V")


# ===================================================================== thermal
@round8("jpk_tnd_asd_metres.tnd", "JPK (thermal noise, calibrated ASD)",
        "'# key: value unit' header, k in N/m, T in K, Channels/Units: ASD in m/sqrt(Hz)")
def r8_jpk_tnd_asd(rng):
    """JPK thermal noise file (the '# key: value unit' header, '# Channels:' and
    '# Units:' lines of the real .tnd read by jlopezalo/PyFMReader, MIT, as in the
    corpus' jpk_thermal_noise.tnd), here saved after calibration: the spectrum as an
    amplitude density in m/sqrt(Hz) with its fit, the spring constant in N/m and the
    temperature in K (reconstructed: the unit choices of this variant were not seen in a
    real file). A reader squares the ASD to m^2/Hz."""
    th = thermal(rng)
    asd = np.sqrt(th.psd_m)
    head = ["# thermal noise data", f"# sensitivity: {th.invols * 1e9:.5f} nm/V",
            f"# spring constant: {g(th.k, 7)} N/m", "# fit parameter:",
            "# parameter.f: 31.5 kHz", "# parameter.Q: 3.1", "# settings:",
            "# settings.method: Contact-free",
            f"# settings.temperature: {th.temperature:.3f} K",
            "# Channels: 'Frequency' 'Amplitude Spectral Density' 'fit-data' ",
            "# Units: 'Hz' 'm/sqrt(Hz)' 'm/sqrt(Hz)'", ""]
    rows = table([th.freq, asd, asd * 0.99], fmt=lambda x: repr(float(x)), sep=" ")
    truth = thermal_truth(th, unit="m^2/Hz", digits=15)
    truth["constants_rtol"] = 1e-5
    return Made("\n".join(head + rows) + "\n", {**truth, **R8})


@round8("asylum_thermal_save_delimited.txt", "Asylum Research (Igor Pro, delimited text)",
        "Igor 'Save Delimited Text' of the thermal waves: names only, no units")
def r8_asylum_thermal_delimited(rng):
    """Igor Pro 'Data > Save Waves > Save Delimited Text' of an Asylum thermal tune's
    frequency and PSD waves (Igor Pro manual, 'Saving Waves in a Delimited Text File':
    one row of wave names, tab-separated values, no units, no wave note). The density
    is an ASD in m/sqrt(Hz) as Asylum plots it, but the file does not say so: a reader
    must refuse and ask for units= (taking V^2/Hz or m^2/Hz would be silently wrong)."""
    th = thermal(rng)
    rows = ["ThermalFrequency\tThermalPSD"] + table([th.freq, np.sqrt(th.psd_m)],
                                                    fmt=lambda x: g(x, 9))
    return Made("\n".join(rows) + "\n",
                {**error_truth("thermal", "units=",
                               why="Igor delimited text gives no unit for the PSD wave"),
                 **R8})


@round8("nanoscope5_thermal_tune_pm_rthz.txt", "Bruker NanoScope 5 (thermal tune)",
        "v5 spellings (\\@Sens. Deflection, \\Spring constant), ASD in pm/√Hz vs kHz")
def r8_nanoscope5_thermal(rng):
    r"""NanoScope 5.x thermal tune 'Export > ASCII' (reconstructed: the backslash header
    of NanoScope files with the older spellings '\@Sens. Deflection: V x nm/V' and
    '\Spring constant:', which public NanoScope readers match beside the v6+
    '\@Sens. DeflSens:'; the thermal tune plots an amplitude density in pm/√Hz
    against kHz). The spectrum is already calibrated: the InvOLS is only a constant."""
    th = thermal(rng)
    head = ["\\*File list", "\\Version: 0x05120004", "\\*Thermal tune list",
            f"\\@Sens. Deflection: V {th.invols * 1e9:.4f} nm/V",
            f"\\Spring constant: {th.k:.5g}",
            f"\\Thermal temperature: {th.temperature - 273.15:.2f} C",
            "\\*File list end", "Frequency (kHz)\tAmplitude (pm/√Hz)"]
    rows = table([th.freq / 1e3, np.sqrt(th.psd_m) * 1e12], fmt=lambda x: e(x, 7))
    truth = thermal_truth(th, unit="m^2/Hz", digits=7)
    truth["constants_rtol"] = 1e-4
    return Made("\n".join(head + rows) + "\n", {**truth, **R8}, newline="\r\n")


@round8("scipy_welch_savetxt_multiline_header.txt", "SciPy welch + numpy.savetxt",
        "savetxt header of several '# ' lines: 'InvOLS = 45.1 nm/V', ..., 'f [Hz] Pxx [V**2/Hz]'")
def r8_scipy_welch(rng):
    """scipy.signal.welch(x, fs, nperseg=...) returns (f, Pxx) with Pxx in V**2/Hz for a
    signal in V (SciPy docs, scaling='density'); numpy.savetxt(fname, np.c_[f, Pxx],
    header=...) writes a multi-line header with '# ' before each line and rows in the
    default '%.18e' joined by ' ' (numpy docs). The InvOLS, spring constant and
    temperature are typed as extra header lines; the PSD unit keeps Python's '**'."""
    th = thermal(rng)
    head = ["# scipy.signal.welch, fs=500000.0, nperseg=4096, scaling='density'",
            f"# InvOLS = {th.invols * 1e9:.4f} nm/V",
            f"# k = {th.k:.5f} N/m", f"# T = {th.temperature:.2f} K",
            "# f [Hz] Pxx [V**2/Hz]"]
    rows = table([th.freq, th.psd_m / th.invols ** 2], fmt=lambda x: f"{x:.18e}", sep=" ")
    truth = thermal_truth(th, digits=15)
    truth["constants_rtol"] = 1e-4
    return Made("\n".join(head + rows) + "\n", {**truth, **R8})


@round8("matlab_pwelch_writetable_db_per_hz.csv", "MATLAB (pwelch, dB/Hz)",
        "writetable of pwelch in dB: 'Frequency_Hz,PSD_dB_per_Hz' (10*log10 of V^2/Hz)")
def r8_matlab_pwelch_db(rng):
    """MATLAB [pxx, f] = pwelch(x, ..., fs) then writetable(table(f, 10*log10(pxx),
    'VariableNames', {'Frequency_Hz', 'PSD_dB_per_Hz'})): pwelch's own plot shows
    'Power/frequency (dB/Hz)', 10*log10 of pxx in V^2/Hz (MATLAB docs, pwelch);
    writetable writes the variable names and up to 15 significant digits. A reader must
    take the dB back to V^2/Hz (or refuse): reading the dB numbers as a density is wrong."""
    th = thermal(rng)
    psd_v = th.psd_m / th.invols ** 2
    rows = ["Frequency_Hz,PSD_dB_per_Hz"] + table([th.freq, 10 * np.log10(psd_v)],
                                                  fmt=lambda x: g(x, 15), sep=",")
    return Made("\n".join(rows) + "\n",
                {**thermal_truth(th, digits=12, k=False, invols=False, temperature=False),
                 **R8})


@round8("labview_lvm_power_spectrum.lvm", "NI LabVIEW (.lvm of a spectrum)",
        ".lvm whose X_Dimension is Frequency: X0/Delta_X in Hz, Y_Unit_Label V^2/Hz")
def r8_lvm_spectrum(rng):
    """LabVIEW 'Write To Measurement File' of the 'Spectral Measurements' Express VI's
    power spectral density (NI's 'LabVIEW Measurement File Format' document: the segment
    header's X_Dimension names the x quantity, here Frequency, with X0 and Delta_X; the
    test files of ladisk/lvm_read, MIT), one channel, X_Value column written. The values
    are in scientific notation (the VI's format set to %.6e)."""
    th = thermal(rng)
    n = len(th.freq)
    df = th.freq[1] - th.freq[0]
    seg = ["Channels\t1\t", f"Samples\t{n}\t", "Date\t2024/03/12\t", "Time\t10:21:37.1234\t",
           "Y_Unit_Label\tV^2/Hz\t", "X_Dimension\tFrequency\t", f"X0\t{e(th.freq[0], 16)}\t",
           f"Delta_X\t{g(df, 15)}\t", "***End_of_Header***\t\t",
           "X_Value\tPower Spectral Density\tComment"]
    rows = [line + "\t" for line in table([th.freq, th.psd_m / th.invols ** 2],
                                          fmt=lambda x: e(x, 6))]
    text = "\n".join(_lvm_header({}) + seg + rows) + "\n"
    return Made(text, {**thermal_truth(th, digits=7, k=False, invols=False,
                                       temperature=False), **R8}, newline="\r\n")


@round8("nanosurf_thermal_tuning_fm_rthz.txt", "Nanosurf (thermal tuning, calibrated ASD)",
        "'#' header with spring constant and temperature, 'Amplitude density [fm/sqrt(Hz)]' vs kHz")
def r8_nanosurf_fm(rng):
    """Nanosurf thermal tuning result exported as text after the Sader/thermal
    calibration (reconstructed, as the corpus' nanosurf_thermal_tune_export.txt: '#'
    comment lines with the calibration, a names row with units in brackets), here with
    the density calibrated to fm/sqrt(Hz) against kHz and the spring constant stated."""
    th = thermal(rng)
    head = ["# Nanosurf Thermal Tuning", "# Cantilever: PPP-FMR",
            f"# Spring constant: {g(th.k, 7)} N/m",
            f"# Temperature: {th.temperature - 273.15:.2f} °C", "# Averages: 64",
            "Frequency [kHz]\tAmplitude density [fm/sqrt(Hz)]"]
    rows = table([th.freq / 1e3, np.sqrt(th.psd_m) * 1e15], fmt=lambda x: e(x, 7))
    truth = thermal_truth(th, unit="m^2/Hz", digits=7, invols=False)
    truth["constants_rtol"] = 1e-4
    return Made("\n".join(head + rows) + "\n", {**truth, **R8})


# ===================================================================== creep
@round8("picoscope7_custom_probe_um_ms.csv", "Pico Technology PicoScope 7 (custom probe)",
        "'Time,Channel A,Channel B' over '(ms),(V),(µm)': the sensor through a custom probe")
def r8_picoscope7_um(rng):
    """PicoScope 7 'Save as > CSV' (the names row, the units row in parentheses and the
    empty line of the corpus' picoscope7 writer, from the PicoScope 7 user's guide),
    channel B through a custom probe whose unit is µm (the guide's 'Custom probes':
    a scaling and a unit of the user's choice), UTF-8."""
    c = creep(rng, 200, 0.05)
    rows = ["Time,Channel A,Channel B", "(ms),(V),(µm)", ""] + table(
        [c.t * 1e3, c.u, c.y * 1e6], sep=",", fmt=lambda x: f"{x:.8f}")
    truth = creep_truth(c)
    _retol(truth, {"t": 0.6e-11, "u": 0.6e-8, "y": 0.6e-14})
    return Made("\n".join(rows) + "\n", {**truth, **R8}, newline="\r\n")


@round8("rigol_mso5000_csv.csv", "Rigol MSO5000 (oscilloscope)",
        "'Time(s),CH1V,CH2V,t0 = ..., tInc = ...,' one header line: the sensor in volts")
def r8_rigol_mso5000(rng):
    """Rigol MSO5000/DHO 'Save > Waveform > CSV' (reconstructed from the MSO5000 user
    guide's CSV description: one header row naming the time column with its unit and
    each channel with its unit glued on, the start time and increment appended to the
    header row, a trailing comma on every row). Both channels are voltages: a reader
    must ask for the sensor's m/V."""
    c = creep(rng, 200, 0.02)
    dt = c.t[1] - c.t[0]
    t = c.t - 0.002
    head = [f"Time(s),CH1V,CH2V,t0 = {e(t[0])}, tInc = {e(dt)},"]
    rows = [f"{e(a)},{e(b, 5)},{e(y * 2e5, 5)}," for a, b, y in zip(t, c.u, c.y)]
    return Made("\n".join(head + rows) + "\n", {**_volts_sensor_error("CH2"), **R8},
                newline="\r\n")


@round8("labview_lvm_daq_channel_names.lvm", "NI LabVIEW (.lvm from DAQ Assistant)",
        ".lvm with channels named 'Dev1/ai0', 'Dev1/ai1': the roles only from Y_Unit_Label")
def r8_lvm_daq_names(rng):
    """LabVIEW 'Write To Measurement File' fed by the DAQ Assistant (NI's .lvm format
    document, as the corpus' labview_lvm_one_x.lvm): the channels keep their physical
    names 'Dev1/ai0' and 'Dev1/ai1', the capacitive sensor read through an NI-DAQmx
    custom scale whose unit 'um' is the Y_Unit_Label. Only the units say which is the
    command (V) and which the displacement."""
    c = creep(rng, 200, 2.0)
    n = len(c.t)
    dt = c.t[1] - c.t[0]
    seg = ["Channels\t2\t\t", f"Samples\t{n}\t{n}\t", "Date\t2024/03/12\t2024/03/12\t",
           "Time\t10:21:37.1234\t10:21:37.1234\t", "Y_Unit_Label\tVolts\tum\t",
           "X_Dimension\tTime\tTime\t", "X0\t0.0000000000000000E+0\t0.0000000000000000E+0\t",
           f"Delta_X\t{g(dt, 12)}\t{g(dt, 12)}\t", "***End_of_Header***\t\t\t",
           "X_Value\tDev1/ai0\tDev1/ai1\tComment"]
    rows = [line + "\t" for line in table([c.t, c.u, c.y * 1e6], fmt=lambda x: f"{x:.6f}")]
    text = "\n".join(_lvm_header({}) + seg + rows) + "\n"
    truth = creep_truth(c)
    _retol(truth, {"t": 0.6e-6, "u": 0.6e-6, "y": 0.6e-12})
    return Made(text, {**truth, **R8}, newline="\r\n")


@round8("moku_pro_datalogger.csv", "Liquid Instruments Moku:Pro (Data Logger)",
        "'%' preamble, '% Time (s), Input 1 (V), Input 2 (V)': the sensor in volts")
def r8_moku_datalogger(rng):
    """Moku:Pro Data Logger CSV (reconstructed from Liquid Instruments' Data Logger
    manual: '%'-commented lines with the instrument, date, each input's coupling and
    range, the acquisition rate, the column names in the last comment line, then
    ', '-separated rows). Both inputs are voltages: a reader must ask for the m/V."""
    c = creep(rng, 200, 2.0)
    head = ["% Moku:Pro Data Logger", "% Acquired 2024-03-12 T 10:21:37 +0100",
            "% Input 1, DC coupling, 1 MOhm impedance, 4 Vpp range",
            "% Input 2, DC coupling, 1 MOhm impedance, 4 Vpp range",
            "% Acquisition rate: 9.9500000000e+01 Hz, Normal mode",
            "% Time (s), Input 1 (V), Input 2 (V)"]
    rows = table([c.t, c.u, c.y * 2e5], fmt=lambda x: e(x, 10), sep=", ")
    return Made("\n".join(head + rows) + "\n", {**_volts_sensor_error("Input 2"), **R8})


@round8("keysight_benchvue_datalogger_scaled.csv", "Keysight BenchLink/BenchVue Data Logger",
        "'Scan,Time,101 <VDC>,102 <um>': an Mx+B scaled channel, elapsed time in s")
def r8_benchlink(rng):
    """Keysight BenchLink Data Logger (34970A/DAQ970A) 'Export Data' CSV (reconstructed
    from the BenchLink help: a few title lines, a header row 'Scan', 'Time' and one
    column per channel named by its number with the unit in angle brackets; a channel
    with Mx+B scaling carries the user's unit label, here um for the capacitive sensor;
    the time exported as elapsed seconds)."""
    c = creep(rng, 150, 15.0)
    head = ["Keysight BenchLink Data Logger", "Name,creep_step", "Owner,lab",
            "Started,12/03/2024 10:21:37", "", "Scan,Time,101 <VDC>,102 <um>"]
    rows = [f"{i + 1},{t:.3f},{u:+.9E},{y * 1e6:+.9E}" for i, (t, u, y)
            in enumerate(zip(c.t, c.u, c.y))]
    truth = creep_truth(c, digits=10)
    _retol(truth, {"t": 0.6e-3})
    return Made("\n".join(head + rows) + "\n", {**truth, **R8}, newline="\r\n")


@round8("picoscope7_overrange_infinity.csv", "Pico Technology PicoScope 7 (over-range samples)",
        "PicoScope CSV whose over-range samples are written '∞' / '-∞': a reader must refuse")
def r8_picoscope7_overrange(rng):
    """PicoScope 7 CSV (the layout of picoscope7_custom_probe_um_ms.csv above) of a
    capture where the sensor channel went over its range: PicoScope writes such samples
    as '∞' or '-∞' (PicoScope user's guide, 'over-range indicator'; the exported
    value is not a number). A reader must refuse naming the line, not drop or invent."""
    c = creep(rng, 120, 0.05)
    rows = ["Time,Channel A,Channel B", "(ms),(V),(µm)", ""]
    for i, (t, u, y) in enumerate(zip(c.t, c.u, c.y)):
        cell = "∞" if i in (60, 61) else f"{y * 1e6:.8f}"
        rows.append(f"{t * 1e3:.8f},{u:.8f},{cell}")
    return Made("\n".join(rows) + "\n",
                {**error_truth("creep", "line", why="over-range samples are not numbers"),
                 **R8}, newline="\r\n")


# ===================================================================== force curves
@round8("asylum_itx_2d_force_wave_indexes.itx", "Asylum Research (Igor Text, 2D wave)",
        "one 2D wave /N=(n,3): columns Raw, Defl, ZSnsr by SetDimLabel, Indexes in the note")
def r8_asylum_2d(rng):
    """Asylum force curve saved from Igor as Igor Text: a single 2D wave
    'WAVES/D/N=(rows,cols) name' whose columns are named by 'X SetDimLabel 1,i,label'
    commands after END (Igor Pro manual, 'Igor Text File Format' and 'Dimension
    Labels'). Asylum keeps Raw (the commanded Z), Defl and ZSnsr (the measured Z), all
    in m, as the labelled columns of one force wave; its note, '\\r'-separated
    'key:value' pairs, gives SpringConstant, InvOLS and the segment bounds as
    'Indexes:0,i,n' with 'Direction:NaN,1,-1' (1 extension, -1 retraction), as a
    public Asylum .ibw reader's get_metadata.get_force_curve_segments parses them
    (reconstructed as text: not checked on a real .itx; the sign of Z is assumed
    rising on approach)."""
    c = force_curve(rng, 100, 100)
    n = 200
    z = np.concatenate([c.z_a, c.z_r])
    d = np.concatenate([c.d_a, c.d_r])
    raw = 1.03 * z + 4e-8                             # the command leads the sensor
    out = ["IGOR", f"WAVES/D/N=({n},3)\t'Curve0007'", "BEGIN"]
    out += ["\t" + line for line in table([raw, d, z], fmt=lambda x: g(x, 9))]
    out += ["END", "X SetScale/P x 0,1,\"\", 'Curve0007'; SetScale d 0,0,\"m\", 'Curve0007'",
            "X SetDimLabel 1,0,Raw,'Curve0007'", "X SetDimLabel 1,1,Defl,'Curve0007'",
            "X SetDimLabel 1,2,ZSnsr,'Curve0007'",
            f"X Note 'Curve0007', \"SpringConstant:{g(c.k, 8)}\\rInvOLS:{g(c.invols, 8)}"
            f"\\rIndexes:0,{len(c.z_a) - 1},{n - 1}\\rDirection:NaN,1,-1\""]
    return Made("\n".join(out) + "\n",
                {**force_truth(c, "m", split="turning", digits=9), **R8})


@round8("nanoscope5_force_plot_shared_z.txt", "Bruker NanoScope 5 (force plot ASCII)",
        "v5 header spellings, one Z column shared by 'Deflection Ext (nm)'/'Deflection Ret (nm)'")
def r8_nanoscope5_force(rng):
    r"""NanoScope 5.x 'Export > ASCII' of a force plot (reconstructed: the v5 header
    spellings '\@Sens. Deflection: V x nm/V' and '\Spring constant:' as in the thermal
    writer above, then one Z column the extend and retract share, rows along the ramp as
    the plot is drawn; the NanoScope manual's force plot has one Z axis for both
    traces). The retract column therefore runs against time."""
    c = force_curve(rng, 120, 120)
    head = ["\\*Force file list", "\\Version: 0x05120004", "\\Date: 10:21:37 AM Tue Mar 12 2004",
            "\\*Ciao scan list", f"\\@Sens. Deflection: V {c.invols * 1e9:.4f} nm/V",
            "\\*Ciao force list", f"\\Spring constant: {c.k:.5g}", "\\Samps/line: 120",
            "\\*File list end", "", "Z (nm)\tDeflection Ext (nm)\tDeflection Ret (nm)"]
    rows = table([c.z_a * 1e9, c.d_a * 1e9, c.d_r[::-1] * 1e9])
    truth = force_truth(c, "m")
    truth["constants_rtol"] = 1e-4
    return Made("\n".join(head + rows) + "\n", {**truth, **R8}, newline="\r\n")


@round8("jpk_qi_text_export_pixel.txt", "JPK (QI map pixel, text export)",
        "'# TEXT EXPORT' of a QI pixel: smoothed/measured/capacitive heights, vDeflection in N")
def r8_jpk_qi(rng):
    """JPK Data Processing text export of one pixel of a QI map: the '# TEXT EXPORT'
    header with the pixel's position and, per segment, the channels of the real
    CellHesion exports in tests/data/layouts_public_round7/jpk_text_export (columns
    smoothedMeasuredHeight vDeflection height capacitiveSensorHeight measuredHeight
    seriesTime time, units m N m m m s s; the QI-specific header keys reconstructed).
    The measured height is the z; the smoothed one is a moving average of it."""
    c = force_curve(rng, 90, 90)
    h0 = 6e-6
    blocks = ["# TEXT EXPORT", "# data-description.instrument: JPK00777-NanoWizard4",
              "# index: 37", "# xPosition: 2.5E-6", "# yPosition: -1.0E-6",
              "# quantitative-imaging-settings.extend-k-length: 120", "#"]
    for idx, (label, z, d, t) in enumerate((("extend", c.z_a, c.d_a, c.t_a),
                                            ("retract", c.z_r, c.d_r, c.t_r))):
        measured = h0 - z
        smooth = np.convolve(measured, np.ones(5) / 5, mode="same")
        cols = [smooth, d * c.k, measured + 1.5e-7, measured, measured, t, t - t[0]]
        blocks += [f"# segmentIndex: {idx}", f"# segment: {label}",
                   "# columns: smoothedMeasuredHeight vDeflection height "
                   "capacitiveSensorHeight measuredHeight seriesTime time",
                   '# fancyNames: "Height (measured & smoothed)" "Vertical Deflection" '
                   '"Height" "Head Height (measured)" "Height (measured)" "Series Time" '
                   '"Segment Time"',
                   f"# sensitivity: {g(c.invols, 8)}", f"# springConstant: {g(c.k, 8)}",
                   "# units: m N m m m s s"]
        blocks += table(cols, fmt=lambda x: g(x, 9), sep=" ") + [""]
    return Made("\n".join(blocks) + "\n",
                {**force_truth(c, "N", z_offset=-h0, digits=9, time=True), **R8})


@round8("park_smartscan_fd_quoted_csv.csv", "Park Systems SmartScan",
        "quoted CSV: key,value,unit rows, then Z Scan/Force per Approach/Retract over a units row")
def r8_park_smartscan(rng):
    """Park Systems SmartScan 'Export > CSV' of an F/d curve (reconstructed from the
    fields Park's XEI/SmartScan spectroscopy export names: 'Spring Constant',
    'Deflection Sensitivity', Z scan and force per approach/retract; this export quotes
    every cell and puts the units on a row of their own)."""
    c = force_curve(rng, 100, 80)
    head = ['"Park Systems SmartScan","Force Distance Spectroscopy"',
            '"Cantilever","ContAl-G"', f'"Spring Constant","{g(c.k, 6)}","N/m"',
            f'"Deflection Sensitivity","{g(c.invols * 1e9, 6)}","nm/V"', '""',
            '"Z Scan (Approach)","Force (Approach)","Z Scan (Retract)","Force (Retract)"',
            '"um","nN","um","nN"']
    rows = table([c.z_a * 1e6, c.d_a * c.k * 1e9, c.z_r * 1e6, c.d_r * c.k * 1e9],
                 sep=",", fmt=lambda x: g(x, 8))
    truth = force_truth(c, "N", digits=8)
    truth["constants_rtol"] = 1e-5
    return Made("\n".join(head + rows) + "\n", {**truth, **R8}, newline="\r\n")


@round8("afm_workshop_ff3_nm_volts_with_gain.csv", "AFM Workshop (deflection in V, gain in header)",
        "'Key, unit:<TAB>value' header with a calibrated Light Lever Gain (mV/nm), T-B(V) columns")
def r8_afmw_volts(rng):
    """AFM Workshop force-distance CSV in the header style of the real files in
    tests/data/layouts_public/afm_workshop ('Force-Distance Curve', 'Light Lever Gain,
    mV/nm:<TAB>value', 'Force Constant, nN/nm:<TAB>value'), the photodiode T-B signal in
    V with a calibrated light lever gain in mV/nm: InvOLS = 1/gain, as afmformats
    (MIT) reads it (its test_single_open_issue_17_valid_metadata: 100 mV/nm gives a
    sensitivity of 10 nm/V). The real files carry the uncalibrated defaults 1.000000."""
    c = force_curve(rng, 100, 100)
    gain = 1e3 / (c.invols * 1e9)                      # mV per nm: 1 / InvOLS
    head = ["Force-Distance Curve", "Software Version:\t4.0.0.62", "",
            "Date:\t12 March 2024", "Time:\t10:21:37", "Mode:\tSingle", "Point:\t1",
            f"Light Lever Gain, mV/nm:\t{gain:.6f}",
            f"Force Constant, nN/nm:\t{c.k:.6f}", "Z Rate, nm/s:\t500.000000", "",
            "Extend Z-Sense(nm),Extend T-B(V),Retract Z-Sense(nm),Retract T-B(V)"]
    rows = table([c.z_a * 1e9, c.d_a / c.invols, c.z_r * 1e9, c.d_r / c.invols], sep=",",
                 fmt=lambda x: f"{x:.6f}")
    truth = force_truth(c, "V")
    _retol(truth, {"z": 0.6e-15, "signal": 0.6e-6})
    truth["constants_rtol"] = 1e-5
    return Made("\n".join(head + rows) + "\n", {**truth, **R8}, newline="\r\n")


@round8("ntmdt_nova_height_dfl_nA_named.txt", "NT-MDT Nova (named columns, DFL in nA)",
        "tab text with a names row 'Height, nm<TAB>DFL, nA', decimal commas: no nm/nA anywhere")
def r8_ntmdt_named(rng):
    """NT-MDT Nova 'Export > ASCII' of a Height/DFL curve with the column captions on
    (the real headerless export of ../shared/data/real, from afmformats, MIT: tab,
    decimal commas, CRLF, the approach then the retract in one column pair), the
    captions written 'quantity, unit' as Nova's axis labels read. NT-MDT's DFL is the
    photodiode difference current in nA: without the nm/nA sensitivity, which the file
    does not give, a reader must refuse and ask for it."""
    c = force_curve(rng, 100, 100)
    z = np.concatenate([c.z_a, c.z_r]) * 1e9
    d = np.concatenate([c.d_a, c.d_r]) / c.invols * 0.8          # nA, 0.8 nA per V
    rows = ["Height, nm\tDFL, nA"] + table([z, d], sep="\t", decimal=",")
    return Made("\n".join(rows) + "\n",
                {**error_truth("force", "DFL",
                               why="the deflection is a current (nA) with no nm/nA given"),
                 **R8}, newline="\r\n")


# ===================================================================== frequency responses
@round8("zi_labone_sweeper_two_demods_display.csv", "Zurich Instruments LabOne (two demodulators)",
        "sweeper display CSV: 'Frequency (Hz);Demod 1 R (V);Demod 1 Phase (deg);Demod 2 R (V);...'")
def r8_zi_two_demods(rng):
    """LabOne sweeper with two demodulators subscribed, its plot saved as CSV
    (reconstructed from the LabOne user manual's Sweeper tab: the traces are named by
    demodulator and signal, R in V and phase in degrees, ';'-separated). Demodulator 1
    is the response; demodulator 2 (the drive reference) must not be merged into it:
    the reader takes the first, as it does for Moku's channels, and says so."""
    f = frf(rng, 100)
    ref = 0.2 * np.exp(-1j * f.freq / f.freq[-1])
    names = ["Frequency (Hz)", "Demod 1 R (V)", "Demod 1 Phase (deg)", "Demod 2 R (V)",
             "Demod 2 Phase (deg)"]
    cols = [f.freq, np.abs(f.h), np.degrees(np.angle(f.h)), np.abs(ref),
            np.degrees(np.angle(ref))]
    rows = [";".join(names)] + table(cols, fmt=lambda x: g(x, 10), sep=";")
    return Made("\n".join(rows) + "\n", {**frf_truth(f, digits=9, pick="Demod 1"), **R8})


@round8("sr785_swept_sine_real_imag_down.txt", "Stanford Research SR785 (swept sine, real/imag)",
        "two displays 'Real Part'/'Imag Part', the sweep run downward")
def r8_sr785_reim(rng):
    """SR785 swept sine with display A in 'Real Part' and display B in 'Imag Part'
    (SR785 manual, 'Display Format' views), saved as ASCII as the corpus' SR785 writer
    does (a title block and tab-separated columns), the sweep set to run from the
    stop frequency down (the manual's 'Sweep: Down')."""
    f = frf(rng, 100, 100.0, 50e3)
    rows = ["SR785 Dynamic Signal Analyzer", "Display A: Frequency Response Real Part",
            "Display B: Frequency Response Imag Part", "",
            "Frequency (Hz)\tReal Part\tImag Part"]
    rows += table([f.freq[::-1], f.h.real[::-1], f.h.imag[::-1]], fmt=lambda x: e(x, 6))
    return Made("\n".join(rows) + "\n", {**frf_truth(f, digits=6), **R8},
                encoding="latin-1", newline="\r\n")


@round8("hp4194a_gain_phase_ascii.txt", "HP 4194A (gain-phase)",
        "'FREQ(Hz) GAIN(dB) PHASE(deg)' in capitals, a title block of settings (reconstructed)")
def r8_hp4194a(rng):
    """HP 4194A impedance/gain-phase analyser in its gain-phase function (T/R),
    traces A = GAIN in dB and B = PHASE in degrees (HP 4194A operation manual), dumped
    to text over HP-IB by a lab's program as the instrument names them: capitals, units
    in parentheses with no space, settings lines above (reconstructed)."""
    f = frf(rng, 101, 100.0, 100e3)
    head = ["HP4194A GAIN-PHASE MEAS (T/R)", "OSC LEVEL = 0.500 V", "IF BW = 100 Hz",
            "SWEEP = LOG, 101 POINTS", ""]
    rows = ["FREQ(Hz)  GAIN(dB)  PHASE(deg)"] + table([f.freq] + _db(f.h),
                                                      fmt=lambda x: f"{x:+.6E}", sep="  ")
    return Made("\n".join(head + rows) + "\n", {**frf_truth(f, digits=7), **R8},
                newline="\r\n")


@round8("bode100_bas3_de_iso_names.csv", "OMICRON Lab Bode 100 (BAS 3, de-DE)",
        "'Frequency / Hz;Trace 1: Gain / dB;Trace 2: Phase / °' with decimal commas")
def r8_bode100_de(rng):
    """Bode Analyzer Suite 3 'Export > CSV' under a German Windows (reconstructed from
    the Bode 100 user manual: the column titles 'quantity / unit' with the trace number,
    ';' separators and the locale's decimal comma)."""
    f = frf(rng, 120)
    rows = ["Frequency / Hz;Trace 1: Gain / dB;Trace 2: Phase / °"] + table(
        [f.freq] + _db(f.h), sep=";", decimal=",", fmt=lambda x: g(x, 10))
    return Made("\n".join(rows) + "\n", {**frf_truth(f, digits=9), **R8},
                newline="\r\n")


@round8("mfia_sweeper_columns_x_y_only.csv", "Zurich Instruments MFIA (sweeper, X/Y only)",
        "column form with only 'chunk;timestamp;size;grid;frequency;x;y'")
def r8_mfia_xy(rng):
    """MFIA sweeper 'Save CSV' in the column form (the corpus' zi_labone_sweeper_columns
    writer, from zhinst-utils' CSV loader) with only the x and y fields selected for
    saving (LabOne user manual, Sweeper 'Signal' selection): the response is x + iy."""
    f = frf(rng, 90)
    n = len(f.freq)
    names = ["chunk", "timestamp", "size", "grid", "frequency", "x", "y"]
    cols = [np.zeros(n), np.arange(n) * 1000 + 1.7e12, np.full(n, n), f.freq, f.freq,
            f.h.real, f.h.imag]
    rows = [";".join(names)] + table(cols, fmt=lambda x: g(x, 12), sep=";")
    return Made("\n".join(rows) + "\n", {**frf_truth(f, digits=11), **R8})


make_round8 = round_maker(8, ROUND8, OUT)


if __name__ == "__main__":
    run_round(make_round8, OUT)
