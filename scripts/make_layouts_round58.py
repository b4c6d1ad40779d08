"""Write tests/data/layouts_round58/: the fifty-eighth held-out round of issue 14's measure.

    python scripts/make_layouts_round58.py [OUTDIR]    (default tests/data/layouts_round58)

Headers and metadata in dialects neither rounds 55 and 56 nor any earlier round used,
written by the programs an AFM lab runs and saved with the data: printed objects of
the languages AFM groups write their acquisition in (Rust's one-line '{:?}' Debug,
Go's '%#v' and its map print, Python's argparse Namespace, SimpleNamespace, pydantic's
str() and 3.8's '{x = }' f-strings, Julia's NamedTuple and positional struct show,
Unitful quantities, R's print() of a list and write.dcf, Octave's struct display, Qt's
qDebug of a QVariantMap), config serialisers (Boost.PropertyTree's INFO format, LabVIEW's
Flatten To XML of a cluster, Qt QSettings' INI with percent-encoded keys, macOS
'defaults read' old-style ASCII plists, Igor keyword-value lists, C '#define' blocks,
MATLAB assignment lines, Go text/tabwriter), console and log lines (Python warnings on
stderr redirected with the data, Rust tracing's default fmt, PI GCS 'SPA?' answers),
and constants in other units or as inverses (N/cm, pN/nm, a lever gain in V/nm, mN/m,
Unitful's 'N m^-1'), with an uncertainty (uncertainties' '{:P}' '0.0823±0.0041'), in a
footer after the data, nominal beside calibrated, and one spring constant stated before
and after the spectrum with different values.  Seven of each kind; two refusals by truth
(a deflection column with its unit written nowhere; a magnitude in dB written without
its unit).

Written BEFORE any reader saw them.  Rust's Debug line was checked against rustc's own
output for the same struct, and the argparse, SimpleNamespace and f-string lines against
CPython 3's; every other writer is "reconstructed" from the programs' documented output
formats, not checked against a real file.  No code was copied.

Truth follows docs/io.md's conventions: z is the extension in time order; a unit-less
constant in a JPK-style key (springConstant, invols) is SI; a sensitivity written as a
gain (V/nm) is taken as its inverse; a qualified 'nominal' constant is not taken, the
plain one is; a constant stated twice with different values is not used; a value
before its '±' is taken (metadata.stated_value); text after the last data block is
header items; a missing unit is a DataError naming the column, a unit-less magnitude
below zero a DataError asking for dB.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from make_layouts import (Made, creep, creep_truth, db_of, degrees_of, e,  # noqa: E402
                          error_truth, force_curve, force_truth, frf, frf_truth, g,
                          layout, printed_table, r15, round_maker, run_round, thermal,
                          thermal_truth, tune, with_constants)

OUT = Path(__file__).resolve().parents[1] / "tests" / "data" / "layouts_round58"
ROUND58: dict[str, tuple] = {}
R58 = {"heldout_round": 58}


def round58(name, family, note):
    """Register ``fn(rng) -> Made`` as the writer of round-58 file ``name``."""
    return layout(name, family, note, registry=ROUND58)


def _done(head, rows, truth, tail=(), **kw):
    """A Made from header lines, data lines, footer lines and a truth record."""
    return Made("\n".join(list(head) + list(rows) + list(tail)) + "\n",
                {**truth, **R58}, **kw)


def _both(c):
    """Approach then retract rows of a curve (z, d) with their segment label."""
    return ([("approach", z, d) for z, d in zip(c.z_a, c.d_a)]
            + [("retract", z, d) for z, d in zip(c.z_r, c.d_r)])


def _short(x):
    """The shortest round-trip digits (Python's repr)."""
    return repr(float(x))


def _rust(x):
    """Rust's '{:?}' of an f64 (checked with rustc): shortest digits, '.0' on whole
    numbers, scientific below 1e-4 and from 1e16 as '4.51e-8' (no exponent padding)."""
    s = repr(float(x))
    if "e" in s:
        m, ex = s.split("e")
        s = f"{m}e{int(ex)}"
    return s


def _go(x):
    """strconv.FormatFloat(x, 'g', -1, 64) (what %v prints): shortest digits, no '.0'
    on whole numbers, a two-digit signed exponent below 1e-4 ('4.51e-08')."""
    s = repr(float(x))
    return s[:-2] if s.endswith(".0") else s


def _julia(x):
    """Julia's print of a Float64: shortest digits, '1.0e-5' (no exponent padding)."""
    s = repr(float(x))
    if "e" in s:
        m, ex = s.split("e")
        s = f"{m if '.' in m else m + '.0'}e{int(ex)}"
    return s


def _nm_rows(c, zd=4, dd=5):
    """'segment,z_nm,deflection_nm' rows of a curve at fixed decimals."""
    return [f"{seg},{z * 1e9:.{zd}f},{d * 1e9:.{dd}f}" for seg, z, d in _both(c)]


def _nm_truth(c, k, s, rtol, digits=6):
    """Force truth of a curve printed in nm at 4 and 5 decimals."""
    truth = with_constants(force_truth(c, "m", digits=digits), spring_constant=k,
                           invols=s)
    for seg, zz, dd in (("approach", c.z_a, c.d_a), ("retract", c.z_r, c.d_r)):
        truth["arrays"][f"{seg}.z"] = (zz, 1e-13)
        truth["arrays"][f"{seg}.signal"] = (dd, 1e-14)
    truth["constants_rtol"] = rtol
    return truth


def _pm(x, rel):
    """uncertainties' shorthand rounding: the uncertainty (x * rel) to two significant
    digits and the value to the same decimal place, as two strings."""
    u = x * rel
    places = max(0, 1 - int(np.floor(np.log10(u))))
    return f"{x:.{places}f}", f"{u:.{places}f}"


# ===================================================================== force curves
@round58("rust_debug_oneline_struct_then_csv_force_nm.csv",
         "a lab Rust force-ramp program (writeln!(out, \"{:?}\", cal) of its "
         "#[derive(Debug)] Calibration struct on one line - 'Calibration { "
         "spring_constant: 0.0823, invols: 4.51e-8, probe: \"MLCT-C\", ramp_hz: 1.0 }' "
         "- then the csv crate's rows under 'segment,z_nm,deflection_nm')",
         "the Debug line's fields are header items, unit-less SI (N/m, m/V); Rust's "
         "'4.51e-8' exponent")
def r58_rust_debug(rng):
    """The Debug line's form checked against rustc 1.8x's output for this struct."""
    c = force_curve(rng, 100, 100)
    k, s = float(g(c.k, 6)), float(g(c.invols, 6))
    head = [f'Calibration {{ spring_constant: {_rust(k)}, invols: {_rust(s)}, probe: '
            f'"MLCT-C", ramp_hz: 1.0 }}', "segment,z_nm,deflection_nm"]
    return _done(head, _nm_rows(c), _nm_truth(c, k, s, 1e-5))


@round58("python_argparse_namespace_string_units_n_per_cm_then_csv_force.txt",
         "a lab Python force script (print(args, file=f) of its argparse Namespace, the "
         "options given as strings with their units - \"Namespace(k='8.23e-4 N/cm', "
         "invols='45.1 nm/V', rate=1.0, probe='SCONT')\" - then csv.writer rows "
         "'segment,z_nm,deflection_nm')",
         "k in N/cm (100 N/m), invols in nm/V: quoted values with their units")
def r58_argparse(rng):
    """argparse.Namespace's repr (checked in CPython: 'Namespace(a='x', b=1.0)')."""
    c = force_curve(rng, 100, 100)
    kcm, sn = float(g(c.k / 100, 4)), float(g(c.invols * 1e9, 4))
    head = [f"Namespace(k='{g(kcm, 4)} N/cm', invols='{g(sn, 4)} nm/V', rate=1.0, "
            "probe='SCONT', out='fc_012.txt')", "segment,z_nm,deflection_nm"]
    return _done(head, _nm_rows(c), _nm_truth(c, kcm * 100, sn * 1e-9, 1e-6))


@round58("labview_flatten_to_xml_cluster_then_spreadsheet_force_um_v.txt",
         "a lab LabVIEW force VI ('save settings with data': Flatten To XML of its "
         "calibration cluster written first - <Cluster>, <Name>, <NumElts>, <DBL> "
         "elements with <Name>Spring constant (N/m)</Name><Val>...</Val> - then Write "
         "Delimited Spreadsheet.vi of 'Z (um)\\tDeflection (V)' with '%.6f', CRLF)",
         "the cluster's DBL elements are header items named by their <Name>, units in "
         "the names (N/m, nm/V); deflection in volts")
def r58_lv_xml(rng):
    """LabVIEW's XML schema for flattened data (LVXMLSchema.xsd: Cluster, Name,
    NumElts, DBL, String, Val); the cluster and its number format reconstructed."""
    c = force_curve(rng, 100, 100)
    k, sn = float(f"{c.k:.6f}"), float(f"{c.invols * 1e9:.6f}")
    head = ["<Cluster>", "<Name>Calibration</Name>", "<NumElts>3</NumElts>",
            "<DBL>", "<Name>Spring constant (N/m)</Name>", f"<Val>{k:.6f}</Val>",
            "</DBL>", "<DBL>", "<Name>Sensitivity (nm/V)</Name>",
            f"<Val>{sn:.6f}</Val>", "</DBL>", "<String>", "<Name>Probe</Name>",
            "<Val>MLCT-BIO C</Val>", "</String>", "</Cluster>",
            "Z (um)\tDeflection (V)"]
    rows = [f"{z * 1e6:.6f}\t{d / c.invols:.6f}"
            for z, d in list(zip(c.z_a, c.d_a)) + list(zip(c.z_r, c.d_r))]
    truth = with_constants(force_truth(c, "V", digits=6, split="turning"),
                           spring_constant=k, invols=sn * 1e-9)
    truth["arrays"]["approach.z"] = (c.z_a, 1e-12)
    truth["arrays"]["retract.z"] = (c.z_r, 1e-12)
    truth["arrays"]["approach.signal"] = (c.d_a / c.invols, 1e-6)
    truth["arrays"]["retract.signal"] = (c.d_r / c.invols, 1e-6)
    truth["constants_rtol"] = 1e-5
    return _done(head, rows, truth, newline="\r\n")


@round58("igor_keyword_list_note_line_then_save_delimited_force_si.txt",
         "a lab Igor Pro 9 procedure (fprintf refNum, \"%s\\r\\n\", note(defl) of a "
         "wave note kept as an Igor keyword-value list - 'SpringConstant:0.0823;"
         "InvOLS:4.51e-08;Probe:AC240;' on one line, as StringByKey reads it - then "
         "Save/J/W/A of ZSnsr_Ext, Defl_Ext, ZSnsr_Ret, Defl_Ret: names row and tab)",
         "the 'key:value;' pairs are header items, unit-less SI (Asylum's spelling); "
         "four waves side by side, extend and retract by name")
def r58_igor_kwlist(rng):
    """Igor's keyword-value string lists ('key:value;', the manual's StringByKey
    and ReplaceStringByKey) and Save/J's names row; reconstructed."""
    c = force_curve(rng, 100, 100)
    k, s = float(g(c.k, 6)), float(g(c.invols, 6))
    head = [f"SpringConstant:{g(k, 6)};InvOLS:{g(s, 6)};Probe:AC240TS;"
            "ForceDist:1.5e-06;Velocity:2e-06;",
            "ZSnsr_Ext\tDefl_Ext\tZSnsr_Ret\tDefl_Ret"]
    rows = printed_table([c.z_a, c.d_a, c.z_r, c.d_r], d=10)
    truth = with_constants(force_truth(c, "m", digits=9), spring_constant=k, invols=s)
    truth["constants_rtol"] = 1e-5
    return _done(head, rows, truth, newline="\r\n")


@round58("cpp_boost_ptree_write_info_quoted_units_then_csv_force.txt",
         "a lab C++ force program (boost::property_tree::write_info of its settings "
         "tree - 'calibration', '{', four-space indents, 'spring_constant \"82.3 "
         "pN/nm\"', values with spaces quoted - then the rows by std::ofstream under "
         "'segment,z_nm,deflection_nm')",
         "the INFO block's key-value lines are header items; k in pN/nm (1e-3 N/m), "
         "InvOLS in nm/V")
def r58_boost_info(rng):
    """Boost.PropertyTree's INFO format (the library's documentation: 'key value',
    children in braces, strings with spaces in double quotes); reconstructed."""
    c = force_curve(rng, 100, 100)
    kp, sn = float(g(c.k * 1e3, 4)), float(g(c.invols * 1e9, 4))
    head = ["probe MLCT-E", "calibration", "{",
            f'    spring_constant "{g(kp, 4)} pN/nm"',
            f'    invols "{g(sn, 4)} nm/V"', "    method thermal", "}", "ramp", "{",
            '    size "1.5 um"', '    rate "1 Hz"', "}", "segment,z_nm,deflection_nm"]
    return _done(head, _nm_rows(c), _nm_truth(c, kp * 1e-3, sn * 1e-9, 1e-6))


@round58("pydantic_str_nominal_and_calibrated_k_then_csv_force.txt",
         "a lab Python force app (print(cfg, file=f) of a pydantic 2 BaseModel: str() "
         "gives the fields as 'name=repr' joined by spaces - \"probe='SCONT' "
         "nominal_spring_constant=0.2 spring_constant=0.0823 invols=4.51e-08\" - then "
         "csv.writer rows 'segment,z_nm,deflection_nm')",
         "nominal beside calibrated: the plain spring_constant is taken, the nominal "
         "one warned about (docs/io.md's prior words); unit-less SI")
def r58_pydantic(rng):
    """pydantic v2's BaseModel.__str__ (its __repr_str__(' '): 'a=1 b='x''); the
    model is reconstructed."""
    c = force_curve(rng, 100, 100)
    k, s = float(g(c.k, 6)), float(g(c.invols, 6))
    head = [f"probe='SCONT' nominal_spring_constant=0.2 spring_constant={_short(k)} "
            f"invols={_short(s)} ramp_hz=1.0 closed_loop=True",
            "segment,z_nm,deflection_nm"]
    return _done(head, _nm_rows(c), _nm_truth(c, k, s, 1e-5))


@round58("go_printf_hash_v_struct_then_csv_deflection_unitless_refusal.csv",
         "a lab Go force program (fmt.Fprintf(w, \"%#v\\n\", cfg) - Go-syntax: "
         "'main.Ramp{Probe:\"MLCT-C\", SpringConstant:0.0823, RampHz:1}' - then "
         "encoding/csv rows under 'segment,z_nm,defl': the deflection's unit written "
         "nowhere, no InvOLS to say volts or metres)",
         "the deflection column 'defl' has no unit and no header item gives it one")
def r58_go_hash_v(rng):
    """fmt's %#v (a Go-syntax representation: package-qualified type, quoted strings,
    'Field:value' joined by ', '); reconstructed."""
    c = force_curve(rng, 100, 100)
    head = [f'main.Ramp{{Probe:"MLCT-C", SpringConstant:{_go(g(c.k, 4))}, RampHz:1, '
            'SizeNm:1500}', "segment,z_nm,defl"]
    rows = [f"{seg},{z * 1e9:.4f},{d / c.invols:.6f}" for seg, z, d in _both(c)]
    return _done(head, rows, error_truth(
        "force", "defl",
        why="the deflection column 'defl' states no unit and the struct gives none "
            "(no InvOLS, no unit key): volts or nanometres are both possible"))


# ===================================================================== frequency responses
@round58("r_write_dcf_settings_then_write_csv_bode.csv",
         "R 4.4 (write.dcf(meta, con) of the sweep's settings - Debian control file "
         "'Tag: value' records - then write.csv(df, con, row.names = FALSE) of "
         "'\"f (Hz)\",\"mag (dB)\",\"phase (deg)\"' in 15 digits)",
         "the DCF lines are header items; dB and degrees")
def r58_dcf(rng):
    """write.dcf's documented format ('Tag: value' lines, long values folded with a
    leading space); the settings are reconstructed."""
    f = tune(rng, 20e3, 120e3)
    head = ["Instrument: SR865A", "Drive: 0.1 V", "TimeConstant: 10 ms",
            "Points: 200", "Sweep: log, 20 kHz to 120 kHz, settling 5 time",
            " constants per point", '"f (Hz)","mag (dB)","phase (deg)"']
    rows = printed_table([f.freq, db_of(f.h), degrees_of(f.h)], sep=",", fn=r15)
    return _done(head, rows, frf_truth(f, digits=13))


@round58("julia_namedtuple_show_then_writedlm_frf_re_im.txt",
         "a Julia 1.10 sweep script (println(io, cfg) of its NamedTuple - '(instrument "
         "= \"MFLI\", drive_V = 0.1, tc_s = 0.003, points = 150)' - then writedlm(io, "
         "[names; data], '\\t') under 'f_Hz re_m_per_V im_m_per_V')",
         "the NamedTuple line is one text item; real and imaginary parts in m/V")
def r58_namedtuple(rng):
    """Julia's show of a NamedTuple ('(a = 1, b = "x")') and print of Float64;
    reconstructed."""
    f = frf(rng, 150, f_lo=200.0, f_hi=80e3, gain=3e-7)
    head = ['(instrument = "MFLI", drive_V = 0.1, tc_s = 0.003, points = 150, '
            'demod = 1)', "f_Hz\tre_m_per_V\tim_m_per_V"]
    rows = printed_table([f.freq, f.h.real, f.h.imag], fn=_julia)
    return _done(head, rows, frf_truth(f, digits=12))


@round58("go_tabwriter_settings_then_csv_bode_khz.txt",
         "a lab Go tune program (text/tabwriter.NewWriter(f, 0, 8, 2, ' ', 0) of its "
         "'Key:\\tvalue' settings, padded to one column with spaces, Flush, then "
         "encoding/csv rows under 'freq_kHz,mag_dB,phase_deg')",
         "the aligned settings lines are header items; kHz, dB, degrees")
def r58_tabwriter(rng):
    """tabwriter pads each cell to the column's widest plus the padding (2 spaces,
    minwidth 0, ' ' padchar); reconstructed."""
    f = tune(rng, 30e3, 90e3)
    items = [("Instrument:", "HF2LI"), ("Drive:", "100 mV"), ("Points:", "200"),
             ("Bandwidth:", "100 Hz"), ("Cantilever:", "PPP-NCHR #4")]
    w = max(len(k) for k, _ in items) + 2
    head = [f"{k:<{w}}{v}" for k, v in items] + ["freq_kHz,mag_dB,phase_deg"]
    rows = [",".join(_go(v) for v in r)
            for r in zip(np.round(f.freq / 1e3, 9), db_of(f.h), degrees_of(f.h))]
    return _done(head, rows, frf_truth(f, digits=9))


@round58("python_warnings_stderr_redirected_then_csv_frf.csv",
         "lab Python ('python sweep.py > bode.csv 2>&1': the warnings module's lines on "
         "stderr land above the rows - 'sweep.py:57: UserWarning: reference phase not "
         "zeroed' and the source line after it indented - then csv.writer of "
         "'frequency (Hz),real (m/V),imag (m/V)')",
         "the warning lines are text, the source line after each too")
def r58_warnings(rng):
    """warnings.formatwarning's documented form ('file:line: Category: message' then
    the source line, indented two spaces); reconstructed."""
    f = frf(rng, 200, f_lo=100.0, f_hi=50e3, gain=1.5e-6)
    head = ["sweep.py:57: UserWarning: reference phase not zeroed, using last value",
            "  warnings.warn(\"reference phase not zeroed, using last value\")",
            "sweep.py:88: RuntimeWarning: 3 points overloaded, re-measured",
            "  warnings.warn(f\"{n} points overloaded, re-measured\", RuntimeWarning)",
            "frequency (Hz),real (m/V),imag (m/V)"]
    rows = printed_table([f.freq, f.h.real, f.h.imag], sep=",", fn=_short)
    return _done(head, rows, frf_truth(f, digits=12))


@round58("c_define_block_settings_then_printf_frf_mag_phase.txt",
         "a lab C FRA program (writes the config.h it was built with into the file - "
         "'#define SWEEP_START_HZ 100.0', '#define DRIVE_V 0.05 /* V */' - then printf "
         "'%.6e\\t%.6e\\t%.6e' rows under 'freq_Hz\\tmag_m_per_V\\tphase_rad')",
         "the #define lines are header text (a '#' line); linear magnitude in m/V, "
         "phase in radians")
def r58_define(rng):
    """C preprocessor #define lines and block comments; reconstructed."""
    f = frf(rng, 150, f_lo=100.0, f_hi=100e3)
    head = ["/* config.h - fra 0.9, built 2026-12-20 */", "#define SWEEP_START_HZ 100.0",
            "#define SWEEP_STOP_HZ 100000.0", "#define SWEEP_POINTS 150",
            "#define DRIVE_V 0.05 /* V, on the z piezo */", "#define SETTLE_CYCLES 5",
            "freq_Hz\tmag_m_per_V\tphase_rad"]
    rows = printed_table([f.freq, np.abs(f.h), np.angle(f.h)], fn=lambda x: e(x, 6))
    return _done(head, rows, frf_truth(f, digits=6))


@round58("qt_qdebug_qvariantmap_then_csv_mag_db_unitless_refusal.csv",
         "a lab Qt 6 tune app (qDebug() of its QVariantMap of settings redirected into "
         "the export - 'QMap((\"drive\", QVariant(double, 0.1))(\"points\", "
         "QVariant(int, 200)))' - then 'freq_Hz,mag,phase_deg' with the magnitude in dB "
         "but its unit written nowhere)",
         "the magnitude column 'mag' has no unit and values below zero: dB unstated")
def r58_qdebug(rng):
    """Qt's QDebug streaming of QMap and QVariant ('QMap((key, value)...)',
    'QVariant(type, value)'); reconstructed."""
    f = frf(rng, 200, f_lo=10e3, f_hi=100e3, gain=3e-7)    # m/V: every dB below 0
    head = ['QMap(("drive", QVariant(double, 0.1))("lockin", QVariant(QString, '
            '"SR830"))("points", QVariant(int, 200))("tc", QVariant(double, 0.01)))',
            "freq_Hz,mag,phase_deg"]
    rows = printed_table([f.freq, db_of(f.h), degrees_of(f.h)], sep=",", d=9)
    return _done(head, rows, error_truth(
        "frf", "magnitude",
        why="the magnitude column 'mag' states no unit and holds values below zero "
            "(dB written without its unit): the reader must ask for "
            "units={'magnitude': 'dB'}"))


@round58("octave_struct_display_then_dlmwrite_tune_amp_phase.txt",
         "GNU Octave 9 (a 'diary on' capture of 'cfg' typed at the prompt - the "
         "command, 'cfg =', '  scalar structure containing the fields:', the fields "
         "indented as 'drive = 0.1000' - then dlmwrite(..., '-append') of the sweep "
         "under 'f (Hz),amplitude (m/V),phase (deg)')",
         "the struct display lines are header items; a linear amplitude in m/V")
def r58_octave_struct(rng):
    """Octave's display of a scalar struct ('scalar structure containing the
    fields:', four-space field indents, short format numbers); reconstructed."""
    f = tune(rng, 20e3, 100e3)
    head = ["cfg", "cfg =", "", "  scalar structure containing the fields:", "",
            "    lockin = SR865", "    drive = 0.1000", "    tc = 0.010000",
            "    points = 200", "", "f (Hz),amplitude (m/V),phase (deg)"]
    rows = printed_table([f.freq, np.abs(f.h), degrees_of(f.h)], sep=",", d=10)
    return _done(head, rows, frf_truth(f, digits=8))


# ===================================================================== creep records
@round58("python_simplenamespace_repr_then_csv_step_um.csv",
         "lab Python (print(cfg, file=f) of a types.SimpleNamespace - "
         "\"namespace(amplifier='E-505', gain=15, step_V=5.0, rate_Hz=100)\" - then "
         "csv.writer rows 't (s),drive (V),sensor (um)')",
         "the namespace line is one text item; t in s, u in V, y in um")
def r58_simplenamespace(rng):
    """SimpleNamespace's repr checked in CPython ('namespace(a='x', b=15)')."""
    c = creep(rng, 200, 2.0)
    head = [f"namespace(amplifier='E-505', gain=15, step_V={_short(c.u.max())}, "
            "rate_Hz=100, sensor='capaNCDT 6200')", "t (s),drive (V),sensor (um)"]
    rows = printed_table([c.t, c.u, c.y * 1e6], sep=",", fn=_short)
    return _done(head, rows, creep_truth(c, digits=12))


@round58("julia_struct_default_show_positional_then_csv_step.csv",
         "a Julia 1.10 stage script (println(io, cfg) of its struct StepConfig with "
         "no show method - positional: 'StepConfig(\"E-505\", 1.52, 5.0, 100)' - then "
         "CSV.write(io, df; append=true, writeheader=true) of 'time_s,command_V,"
         "position_um')",
         "the struct line is one text item (no field names); t in s, u in V, y in um")
def r58_julia_struct(rng):
    """Julia's default show of a struct (type name, fields positional, strings
    quoted); reconstructed."""
    c = creep(rng, 200, 2.0)
    head = [f'StepConfig("E-505", 1.52, {_julia(c.u.max())}, 100)',
            "time_s,command_V,position_um"]
    rows = printed_table([c.t, c.u, c.y * 1e6], sep=",", fn=_julia)
    return _done(head, rows, creep_truth(c, digits=12))


@round58("r_print_list_dollar_blocks_then_write_table_step.txt",
         "R 4.4 (sink('step.txt'); print(meta); sink() then write.table(df, "
         "'step.txt', append = TRUE, sep = '\\t', quote = FALSE, row.names = FALSE): "
         "print of a list - '$amplifier', '[1] \"E-505\"', a blank line per element - "
         "then 't_s\\tu_V\\ty_um')",
         "the '$name' / '[1] value' lines are header text; t in s, u in V, y in um")
def r58_r_print_list(rng):
    """R's print of a named list ('$name', the element's print, a blank line) and
    write.table's 15-digit numbers; reconstructed."""
    c = creep(rng, 200, 2.0)
    head = ["$amplifier", '[1] "E-505"', "", "$gain_um_per_V", "[1] 1.52", "",
            "$step_V", f"[1] {g(c.u.max(), 7)}", "", "$rate_Hz", "[1] 100", "",
            "t_s\tu_V\ty_um"]
    rows = printed_table([c.t, c.u, c.y * 1e6], fn=r15)
    return _done(head, rows, creep_truth(c, digits=13))


@round58("matlab_assignment_lines_percent_units_then_writematrix_step.txt",
         "a lab MATLAB R2024a stage script (fprintf of its settings as MATLAB "
         "statements, 'amplifier = \"E-505\";', 'gain = 15;   % V/V' - the form "
         "matlab.io.saveVariablesToScript writes - then writematrix(..., 'WriteMode', "
         "'append', 'Delimiter', 'tab') under 'time_s\\tdrive_V\\tsensor_nm')",
         "the assignment lines are header items, their '%' comments units; y in nm")
def r58_matlab_assign(rng):
    """MATLAB statements ('name = value;' with '%' comments); writematrix's default
    'longG' numbers; reconstructed."""
    c = creep(rng, 200, 2.0)
    head = ["% step test settings, saved with the data", 'amplifier = "E-505";',
            "gain = 15;   % V/V", f"step = {g(c.u.max(), 5)};   % V",
            "fs = 100;   % Hz", 'sensor = "capaNCDT 6200";', "time_s\tdrive_V\tsensor_nm"]
    rows = printed_table([c.t, c.u, c.y * 1e9], d=15)
    return _done(head, rows, creep_truth(c, digits=13))


@round58("cpp_settings_footer_after_step_data.txt",
         "a lab C++ stage logger (std::ofstream: the names line 'Time [s]\\tDrive [V]\\t"
         "Sensor [um]' and the rows as they stream, then at the end the run's settings "
         "and a summary - '--- run summary ---', 'amplifier: E-505', 'gain: 15 V/V', "
         "'overshoot: 2.1 %')",
         "text after the last data row is header items (a footer)")
def r58_footer(rng):
    """Reconstructed."""
    c = creep(rng, 200, 2.0)
    head = ["Time [s]\tDrive [V]\tSensor [um]"]
    rows = printed_table([c.t, c.u, c.y * 1e6], d=10)
    tail = ["--- run summary ---", "amplifier: E-505", "gain: 15 V/V",
            f"step: {g(c.u.max(), 4)} V", "samples: 200", "overshoot: 2.1 %",
            "finished: 2026-12-24 09:14:02"]
    return _done(head, rows, creep_truth(c, digits=9), tail=tail)


@round58("pipython_qspa_gcs_answers_then_csv_step.txt",
         "a lab Python stage script with PI's pipython (the raw GCS answer to 'SPA? 1 "
         "0x07000000 1 0x07000001 ...' written first - '1 0x07000000=1.000000e+02' "
         "lines, axis, parameter id and value - then csv.writer rows 'time (s),command "
         "(V),position (um)')",
         "the 'axis 0xID=value' lines are header text; t in s, u in V, y in um")
def r58_pi_spa(rng):
    """PI's GCS 2.0 'SPA?' answer form ('<axis> <parameter id>=<value>' per line, as
    PI's GCS commands manual shows); the ids and values are reconstructed."""
    c = creep(rng, 200, 2.0)
    head = ["1 0x07000000=1.000000e+02", "1 0x07000001=0.000000e+00",
            "1 0x02000200=3.000000e-02", "1 0x07000601=um", "1 0x0E000200=1.200000e+01",
            "time (s),command (V),position (um)"]
    rows = printed_table([c.t, c.u, c.y * 1e6], sep=",", d=10)
    return _done(head, rows, creep_truth(c, digits=9))


@round58("rust_tracing_fmt_default_lines_then_csv_step.csv",
         "a lab Rust stage tool (tracing_subscriber::fmt() default format to the data "
         "file: '2026-12-24T09:12:44.123456Z  INFO step_rig: step armed amplitude_v=5 "
         "rate_hz=100' - then the csv crate's rows 't_s,u_V,y_um')",
         "the tracing lines are log records of text (message and fields), not data; "
         "t in s, u in V, y in um")
def r58_tracing(rng):
    """tracing-subscriber's default Full format (RFC 3339 time with microseconds, the
    level right-aligned to five, 'target:' then the message and 'key=value' fields);
    reconstructed."""
    c = creep(rng, 200, 2.0)
    head = ["2026-12-24T09:12:44.123456Z  INFO step_rig: amplifier ready "
            "model=\"E-505\" gain=15",
            f"2026-12-24T09:12:44.125002Z  INFO step_rig: step armed amplitude_v="
            f"{_rust(c.u.max())} rate_hz=100",
            "2026-12-24T09:12:46.327118Z  WARN step_rig::sensor: sensor near range end "
            "position_um=97.2",
            "t_s,u_V,y_um"]
    rows = [",".join(_rust(v) for v in r) for r in zip(c.t, c.u, c.y * 1e6)]
    return _done(head, rows, creep_truth(c, digits=12))


# ===================================================================== thermal spectra
@round58("julia_unitful_println_lines_then_csv_psd.csv",
         "a Julia 1.10 thermal script with Unitful.jl (println(io, \"k = \", k) of "
         "quantities as Unitful shows them - 'k = 0.0823 N m^-1', 'invols = 45.1 nm "
         "V^-1', 'T = 296.15 K' - then CSV.write(io, df; append=true, writeheader=true) "
         "of 'f (Hz),PSD (V^2/Hz)')",
         "Unitful's unit text 'N m^-1' and 'nm V^-1' (a product of powers)")
def r58_unitful(rng):
    """Unitful's default show of a Quantity ('value unit', units as space-separated
    powers with '^-1'); reconstructed."""
    th = thermal(rng)
    k, s, t = float(g(th.k, 5)), float(g(th.invols * 1e9, 4)), float(g(th.temperature, 5))
    head = [f"k = {_julia(k)} N m^-1", f"invols = {_julia(s)} nm V^-1",
            f"T = {_julia(t)} K", "f (Hz),PSD (V^2/Hz)"]
    rows = printed_table([th.freq, th.psd_m / th.invols ** 2], sep=",", fn=_julia)
    truth = with_constants(thermal_truth(th, unit="V^2/Hz", digits=12),
                           spring_constant=k, invols=s * 1e-9, temperature=t)
    truth["constants_rtol"] = 1e-6
    return _done(head, rows, truth)


@round58("python_fstring_debug_lever_gain_v_per_nm_k_mn_per_m_psd.txt",
         "lab Python 3.12 thermal script (print(f\"{k_mN_per_m = }\", file=f) - "
         "3.8's self-documenting f-strings: 'k_mN_per_m = 82.3', 'lever_gain_V_per_nm "
         "= 0.02217', 'T_K = 296.15' - then the spectrum under 'f_Hz\\tpsd_V2_per_Hz')",
         "the lever gain in V/nm is taken as its inverse, an InvOLS (docs/io.md); k in "
         "mN/m; MATLAB-style 'V2_per_Hz'")
def r58_fstring(rng):
    """The '=' specifier's documented output ('name = repr(value)' with the spaces
    written); checked in CPython."""
    th = thermal(rng)
    km, gain, t = (float(g(th.k * 1e3, 4)), float(g(1e-9 / th.invols, 4)),
                   float(g(th.temperature, 5)))
    head = [f"k_mN_per_m = {_short(km)}", f"lever_gain_V_per_nm = {_short(gain)}",
            f"T_K = {_short(t)}", "f_Hz\tpsd_V2_per_Hz"]
    rows = printed_table([th.freq, th.psd_m / th.invols ** 2], fn=lambda x: e(x, 9))
    truth = with_constants(thermal_truth(th, unit="V^2/Hz", digits=9),
                           spring_constant=km * 1e-3, invols=1e-9 / gain, temperature=t)
    truth["constants_rtol"] = 1e-6
    return _done(head, rows, truth)


@round58("c_program_k_in_header_and_refit_k_in_footer_psd.txt",
         "a lab C thermal program (fprintf of '# k: 0.0791 N/m' - the value it loaded "
         "from the last session - and '# InvOLS: 45.1 nm/V', '# T: 296.2 K', the "
         "spectrum, then after the rows the new fit: '# fit: f0 = 71234 Hz, Q = 212', "
         "'# k: 0.0823 N/m')",
         "the spring constant stated twice with different values, before and after "
         "the data: neither is used (docs/io.md); InvOLS and T taken")
def r58_twice(rng):
    """Reconstructed."""
    th = thermal(rng)
    k_new, k_old = g(th.k, 4), g(th.k * 0.96, 4)
    sn, t = float(g(th.invols * 1e9, 4)), float(g(th.temperature, 4))
    head = [f"# k: {k_old} N/m", f"# InvOLS: {g(sn, 4)} nm/V", f"# T: {g(t, 4)} K",
            "# f [Hz]\tPSD [V^2/Hz]"]
    rows = printed_table([th.freq, th.psd_m / th.invols ** 2], fn=lambda x: e(x, 9))
    tail = ["# fit: f0 = 71234 Hz, Q = 212", f"# k: {k_new} N/m"]
    truth = with_constants(thermal_truth(th, unit="V^2/Hz", digits=9, k=False),
                           invols=sn * 1e-9, temperature=t)
    truth["constants_rtol"] = 1e-5
    return _done(head, rows, truth, tail=tail)


@round58("python_uncertainties_pretty_format_header_psd_m2.txt",
         "lab Python with the uncertainties package (f.write(f'# k = {k:P} N/m\\n') - "
         "ufloat's 'P' pretty format: '# k = 0.0823±0.0041 N/m', '# InvOLS = "
         "(4.51±0.09)×10⁻⁸ m/V' - then numpy.savetxt of 'f (Hz)\\tPSD (m^2/Hz)')",
         "the value before '±' is taken (metadata.stated_value); the InvOLS's "
         "'×10⁻⁸' shared exponent in superscript digits")
def r58_uncertainties(rng):
    """uncertainties' 'P' (pretty-print) format: '±' with no spaces, a shared
    exponent as '×10⁻⁸' with superscript digits; reconstructed."""
    th = thermal(rng)
    k, kerr = _pm(th.k, 0.05)
    s8, s8err = _pm(th.invols * 1e8, 0.02)
    t = float(g(th.temperature, 5))
    head = [f"# k = {k}±{kerr} N/m", f"# InvOLS = ({s8}±{s8err})×10⁻⁸ m/V",
            f"# T = {g(t, 5)} K", "# f (Hz)\tPSD (m^2/Hz)"]
    rows = printed_table([th.freq, th.psd_m], fn=lambda x: e(x, 18))   # savetxt '%.18e'
    truth = with_constants(thermal_truth(th, unit="m^2/Hz", digits=12),
                           spring_constant=float(k), invols=float(s8) * 1e-8,
                           temperature=t)
    truth["constants_rtol"] = 1e-6
    return _done(head, rows, truth)


@round58("qt_qsettings_ini_percent_encoded_keys_then_psd.txt",
         "a lab Qt 6 thermal app ('save settings with data': its QSettings IniFormat "
         "file copied above the spectrum - '[Calibration]', keys percent-encoded as "
         "QSettings writes them, 'spring%20constant=0.0823', 'temperature=23.0 \\xb0C' - "
         "then 'Frequency (Hz)\\tPSD (V^2/Hz)')",
         "the INI keys are decoded (%20 is a space): spring constant unit-less SI, "
         "InvOLS in m/V, temperature in degC")
def r58_qsettings(rng):
    """QSettings' INI format (Qt documentation: groups as [sections], key characters
    outside [A-Za-z0-9_-.] written as %XX, [General] for top-level keys);
    reconstructed."""
    th = thermal(rng)
    k, s = float(g(th.k, 6)), float(g(th.invols, 6))
    tc = round(th.temperature - 273.15, 1)
    head = ["[General]", "probe=HQ%3ANSC36%2FB", "averages=64", "", "[Calibration]",
            f"spring%20constant={g(k, 6)}", f"deflection%20sensitivity={g(s, 6)}",
            f"temperature={tc} \u00b0C", "", "Frequency (Hz)\tPSD (V^2/Hz)"]
    rows = printed_table([th.freq, th.psd_m / th.invols ** 2], fn=lambda x: e(x, 9))
    truth = with_constants(thermal_truth(th, unit="V^2/Hz", digits=9),
                           spring_constant=k, invols=s, temperature=tc + 273.15)
    truth["constants_rtol"] = 1e-5
    return _done(head, rows, truth)


@round58("go_println_map_settings_then_csv_psd_m2.csv",
         "a lab Go thermal program (fmt.Fprintln(w, cal) of its map[string]float64 - "
         "Go prints maps with sorted keys: 'map[invols_m_per_V:4.51e-08 "
         "k_N_per_m:0.0823 temp_K:296.15]' - then encoding/csv rows 'freq_Hz,"
         "psd_m2_per_Hz')",
         "the map's 'key:value' pairs are header items, units in the keys")
def r58_go_map(rng):
    """fmt's %v of a map ('map[k:v k2:v2]', keys sorted since Go 1.12) and strconv
    'g' -1 floats; reconstructed."""
    th = thermal(rng)
    k, s, t = float(g(th.k, 6)), float(g(th.invols, 6)), float(g(th.temperature, 5))
    head = [f"map[invols_m_per_V:{_go(s)} k_N_per_m:{_go(k)} temp_K:{_go(t)}]",
            "freq_Hz,psd_m2_per_Hz"]
    rows = printed_table([th.freq, th.psd_m], sep=",", fn=_go)
    truth = with_constants(thermal_truth(th, unit="m^2/Hz", digits=12),
                           spring_constant=k, invols=s, temperature=t)
    truth["constants_rtol"] = 1e-5
    return _done(head, rows, truth)


@round58("macos_defaults_read_ascii_plist_then_tab_psd.txt",
         "a lab macOS thermal app (its settings as 'defaults read "
         "org.lab.ThermalTune' prints them - the old-style ASCII property list, '{', "
         "'    springConstant = \"0.0823\";', keys sorted, '}' - written above the "
         "rows under 'Frequency (Hz)\\tPSD (V^2/Hz)')",
         "the 'key = value;' pairs are header items, springConstant and invols "
         "unit-less SI (JPK's spelling), temperatureK in K")
def r58_defaults(rng):
    """defaults(1)'s output (NeXTSTEP ASCII plist: braces, 'key = value;', strings
    quoted when they hold other than [A-Za-z0-9_$+/:.-]); reconstructed."""
    th = thermal(rng)
    k, s, t = float(g(th.k, 6)), float(g(th.invols, 6)), float(g(th.temperature, 5))
    head = ["{", "    averages = 64;", f'    invols = "{g(s, 6)}";',
            '    probe = "HQ:NSC36/B";', f"    springConstant = {g(k, 6)};",
            f"    temperatureK = {g(t, 5)};", "}", "Frequency (Hz)\tPSD (V^2/Hz)"]
    rows = printed_table([th.freq, th.psd_m / th.invols ** 2], fn=lambda x: e(x, 9))
    truth = with_constants(thermal_truth(th, unit="V^2/Hz", digits=9),
                           spring_constant=k, invols=s, temperature=t)
    truth["constants_rtol"] = 1e-5
    return _done(head, rows, truth)


# ===================================================================== writing
make_round58 = round_maker(58, ROUND58, OUT)

if __name__ == "__main__":
    run_round(make_round58, OUT)
