"""Write tests/data/layouts_round56/: the fifty-sixth held-out round of issue 14's measure.

    python scripts/make_layouts_round56.py [OUTDIR]    (default tests/data/layouts_round56)

Headers and metadata in dialects neither round 55 nor any earlier round used, written
by the programs an AFM lab runs and saved with the data: config and serialiser formats
(an Apple plist from plistlib, JSON5 with comments, Clojure's EDN, a Racket alist and a
Common Lisp plist as S-expressions, REGEDIT4 registry syntax, a dotenv block, Typesafe
HOCON, Java .properties with its \\u escapes, YAML in flow style, Go's encoding/xml),
printed objects of consoles and notebooks (a Python dataclass and a namedtuple repr,
pint Quantities in a dict, Swift's dump(), R's dput(), Ruby 3.4's p, Kotlin's data-class
toString, Julia's @show, PowerShell 7's Format-List), log lines of several libraries
(Go's log/slog TextHandler, Rust's env_logger, C++ spdlog, Python loguru, .NET's
console logger with its two-line records), constants in other units (pN/nm, nm/mV,
mN/m) or with an uncertainty (Measurements.jl's '±'), settings between the approach and
retract blocks, and one InvOLS stated twice (before and after a realignment).  Seven
of each kind; two refusals by truth (a sensor column with its unit written nowhere; a
PSD column with its unit written nowhere).

Written BEFORE any reader saw them.  The plist is plistlib's own output and the YAML
flow block pyyaml 6.0's safe_dump(default_flow_style=True) output for the same dict
(checked in the tree's venv); every other writer is "reconstructed" from the programs'
documented output formats, not checked against a real file.  No code was copied.

Truth follows docs/io.md's conventions: z is the extension in time order; a unit-less
constant in a JPK-style key (springConstant, sensitivity, invols) is SI; a constant
stated twice with different values is not used; a qualified key is not taken; settings
text between or after blocks are header items; a missing unit is a DataError naming
the column.  Doubtful (reported): a constant written 'value ± uncertainty unit' in a
header line is taken as its value, as round 55's '+/-' truth did, though docs/io.md's
uncertain-cells paragraph says a '±' in a header line "is not taken".
"""

from __future__ import annotations

import plistlib
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from make_layouts import (Made, creep, creep_truth, db_of, degrees_of, e,  # noqa: E402
                          error_truth, force_curve, force_truth, frf, frf_truth, g,
                          layout, printed_table, r15, round_maker, run_round, thermal,
                          thermal_truth, tune, with_constants)

OUT = Path(__file__).resolve().parents[1] / "tests" / "data" / "layouts_round56"
ROUND56: dict[str, tuple] = {}
R56 = {"heldout_round": 56}


def round56(name, family, note):
    """Register ``fn(rng) -> Made`` as the writer of round-56 file ``name``."""
    return layout(name, family, note, registry=ROUND56)


def _done(head, rows, truth, tail=(), **kw):
    """A Made from header lines, data lines, footer lines and a truth record."""
    return Made("\n".join(list(head) + list(rows) + list(tail)) + "\n",
                {**truth, **R56}, **kw)


def _both(c):
    """Approach then retract rows of a curve (z, d) with their segment label."""
    return ([("approach", z, d) for z, d in zip(c.z_a, c.d_a)]
            + [("retract", z, d) for z, d in zip(c.z_r, c.d_r)])


def _short(x):
    """The shortest round-trip digits (Python's repr; Racket, Swift and Go print a
    double the same way, up to the exponent's form)."""
    return repr(float(x))


def _go(x):
    """strconv.FormatFloat(x, 'g', -1, 64): shortest digits, no '.0' on whole numbers,
    a two-digit signed exponent below 1e-4."""
    s = repr(float(x))
    return s[:-2] if s.endswith(".0") else s


def _julia(x):
    """Julia's print of a Float64: shortest digits, '1.0e-5' (no exponent padding)."""
    s = repr(float(x))
    if "e" in s:
        m, ex = s.split("e")
        s = f"{m if '.' in m else m + '.0'}e{int(ex)}"
    return s


def _ruby(x):
    """Ruby's Float#to_s: shortest digits, '1.0e-05' (two exponent digits, a '.0')."""
    s = repr(float(x))
    if "e" in s:
        m, ex = s.split("e")
        s = f"{m if '.' in m else m + '.0'}e{int(ex):+03d}"
    return s


def _java(x):
    """Java's Double.toString: shortest digits, scientific below 1e-3 and from 1e7 as
    '5.0E-4' (Kotlin's toString and Clojure's prn print a double the same way)."""
    x = float(x)
    if x == 0 or 1e-3 <= abs(x) < 1e7:
        return repr(x)                  # plain decimal with at least one fraction digit
    for n in range(1, 18):              # the shortest mantissa that round-trips
        cand = f"{x:.{n - 1}e}"
        if float(cand) == x:
            break
    m, ex = cand.split("e")
    return f"{m if '.' in m else m + '.0'}E{int(ex)}"


def _dotnet(x):
    """.NET Core 3.0+'s double.ToString() (CsvHelper's invariant culture): shortest
    digits, no '.0' on whole numbers, 'E-05' exponents."""
    s = repr(float(x))
    if "e" in s:
        m, ex = s.split("e")
        s = f"{m}E{int(ex):+03d}"
    return s[:-2] if s.endswith(".0") else s


# ===================================================================== force curves
@round56("macos_plistlib_xml_settings_then_csv_force_si.txt",
         "lab Python on macOS (the rig's settings dict written with plistlib.dumps, the "
         "XML property list format Apple's NSDictionary writeToFile also writes, then "
         "csv.writer rows 'segment,z_m,deflection_m' into the same file)",
         "the plist's <key>/<real> pairs are header items, unit-less SI "
         "(SpringConstant N/m, InvOLS m/V, Asylum's spelling)")
def r56_plist(rng):
    """plistlib's own XML output (Python's standard library), keys sorted by it."""
    c = force_curve(rng, 100, 100)
    k, s = float(g(c.k, 8)), float(g(c.invols, 8))
    plist = plistlib.dumps({"SpringConstant": k, "InvOLS": s, "Probe": "MLCT-BIO-DC C",
                            "RampRateHz": 1.0, "Operator": "AB"}).decode()
    head = plist.rstrip("\n").split("\n") + ["segment,z_m,deflection_m"]
    rows = [f"{seg},{_short(z)},{_short(float(g(d, 10)))}" for seg, z, d in _both(c)]
    truth = with_constants(force_truth(c, "m", digits=9), spring_constant=k, invols=s)
    truth["constants_rtol"] = 1e-7
    return _done(head, rows, truth)


@round56("electron_app_json5_settings_with_comments_then_csv_force_nm.txt",
         "a lab Electron/Node.js force-ramp app ('save settings with data': its "
         "hand-edited settings.json5 copied verbatim above the rows - unquoted keys, "
         "single-quoted strings, '//' comments giving the units, trailing commas - then "
         "'segment,z_nm,deflection_nm')",
         "the JSON5 members are header items; springConstant and deflectionSensitivity "
         "unit-less SI (JPK's spelling), the units only in the comments agree")
def r56_json5(rng):
    """JSON5 (json5.org: identifiers as keys, single quotes, comments, trailing
    commas); the settings file is reconstructed."""
    c = force_curve(rng, 100, 100)
    k, s = float(g(c.k, 6)), float(g(c.invols, 6))
    head = ["// ForceRamp 2.3 settings (JSON5)", "{", "  probe: 'qp-BioAC CB2',",
            f"  springConstant: {g(k, 6)}, // N/m, thermal tune 2026-12-23",
            f"  deflectionSensitivity: {g(s, 6)}, // m/V, on glass",
            "  rampSize: 1.5e-6, // m", "  rampRate: 1.0, // Hz",
            "  closedLoop: true,", "}", "segment,z_nm,deflection_nm"]
    rows = [f"{seg},{z * 1e9:.4f},{d * 1e9:.5f}" for seg, z, d in _both(c)]
    truth = with_constants(force_truth(c, "m", digits=6), spring_constant=k, invols=s)
    for seg, zz, dd in (("approach", c.z_a, c.d_a), ("retract", c.z_r, c.d_r)):
        truth["arrays"][f"{seg}.z"] = (zz, 1e-13)
        truth["arrays"][f"{seg}.signal"] = (dd, 1e-14)
    truth["constants_rtol"] = 1e-5
    return _done(head, rows, truth)


@round56("clojure_prn_edn_map_then_csv_force_nm.csv",
         "a lab Clojure acquisition tool ((prn cfg) of its settings map to the data "
         "writer, then clojure.data.csv rows: '{:spring-constant 0.0823, :invols "
         "4.51E-8, ...}' on one line, then 'segment,z (nm),deflection (nm)')",
         "the EDN map's keywords are header items, unit-less SI; Java's '4.51E-8'")
def r56_edn(rng):
    """EDN as Clojure's prn prints a small (array) map: insertion order, ', ' between
    entries, doubles as Java's Double.toString; reconstructed."""
    c = force_curve(rng, 100, 100)
    k, s = float(g(c.k, 6)), float(g(c.invols, 6))
    head = [f'{{:probe "MLCT-E", :spring-constant {_java(k)}, :invols {_java(s)}, '
            ':ramp-hz 1.0, :closed-loop true}', "segment,z (nm),deflection (nm)"]
    rows = [f"{seg},{z * 1e9:.4f},{d * 1e9:.5f}" for seg, z, d in _both(c)]
    truth = with_constants(force_truth(c, "m", digits=6), spring_constant=k, invols=s)
    for seg, zz, dd in (("approach", c.z_a, c.d_a), ("retract", c.z_r, c.d_r)):
        truth["arrays"][f"{seg}.z"] = (zz, 1e-13)
        truth["arrays"][f"{seg}.signal"] = (dd, 1e-14)
    truth["constants_rtol"] = 1e-5
    return _done(head, rows, truth)


@round56("python_dataclass_repr_pn_per_nm_then_csv_force_volts.txt",
         "lab Python (print(cal, file=f) of a @dataclass Calibration - its generated "
         "__repr__ 'Calibration(spring_constant_pN_per_nm=82.3, invols_nm_per_V=45.1, "
         "...)' - then csv.writer rows 'segment,z_nm,deflection_V')",
         "the repr's fields are header items; the units in the field names (pN/nm is "
         "1e-3 N/m, nm/V); the deflection in volts")
def r56_dataclass(rng):
    """dataclasses' documented __repr__ (ClassName(field=repr(value), ...))."""
    c = force_curve(rng, 100, 100)
    kp, sn = float(g(c.k * 1e3, 5)), float(g(c.invols * 1e9, 5))
    head = [f"Calibration(spring_constant_pN_per_nm={_short(kp)}, invols_nm_per_V="
            f"{_short(sn)}, method='thermal', temperature_K=296.15)",
            "segment,z_nm,deflection_V"]
    rows = [f"{seg},{z * 1e9:.4f},{d / c.invols:.7f}" for seg, z, d in _both(c)]
    truth = with_constants(force_truth(c, "V", digits=6), spring_constant=kp * 1e-3,
                           invols=sn * 1e-9)
    truth["arrays"]["approach.z"] = (c.z_a, 1e-13)
    truth["arrays"]["retract.z"] = (c.z_r, 1e-13)
    truth["arrays"]["approach.signal"] = (c.d_a / c.invols, 1e-7)
    truth["arrays"]["retract.signal"] = (c.d_r / c.invols, 1e-7)
    truth["constants_rtol"] = 1e-5
    return _done(head, rows, truth)


@round56("docker_env_file_echoed_then_csv_force_nm_per_mv.txt",
         "a lab's containerised force rig (docker run --env-file rig.env; the entry "
         "script writes 'env | grep ^AFM_ | sort' into the data file, then the Python "
         "acquisition appends 'segment,z_nm,deflection_V'): 'AFM_SPRING_CONSTANT_N_PER_M"
         "=0.0823', 'AFM_INVOLS_NM_PER_MV=0.0451', shouted dotenv keys",
         "the NAME=value lines are header items; the units in the shouted names (nm/mV "
         "is 1e-6 m/V)")
def r56_env(rng):
    """dotenv / docker --env-file syntax (NAME=value, no quotes, no spaces), sorted by
    sort(1); reconstructed."""
    c = force_curve(rng, 100, 100)
    k, smv = float(g(c.k, 5)), float(g(c.invols * 1e6, 5))      # nm/mV
    head = sorted(["AFM_RIG=nanowizard-lab2", "AFM_PROBE=qp-bio-ac-cb2",
                   f"AFM_SPRING_CONSTANT_N_PER_M={g(k, 5)}",
                   f"AFM_INVOLS_NM_PER_MV={g(smv, 5)}", "AFM_RAMP_HZ=1",
                   "AFM_SETPOINT_V=0.8"]) + ["segment,z_nm,deflection_V"]
    rows = [f"{seg},{z * 1e9:.4f},{d / c.invols:.7f}" for seg, z, d in _both(c)]
    truth = with_constants(force_truth(c, "V", digits=6), spring_constant=k,
                           invols=smv * 1e-6)
    truth["arrays"]["approach.z"] = (c.z_a, 1e-13)
    truth["arrays"]["retract.z"] = (c.z_r, 1e-13)
    truth["arrays"]["approach.signal"] = (c.d_a / c.invols, 1e-7)
    truth["arrays"]["retract.signal"] = (c.d_r / c.invols, 1e-7)
    truth["constants_rtol"] = 1e-4
    return _done(head, rows, truth)


@round56("go_slog_texthandler_calibration_lines_then_csv_force_nm.csv",
         "a lab Go acquisition program (log/slog with slog.NewTextHandler on the data "
         "file for its calibration events: 'time=2026-12-24T09:12:44.123Z level=INFO "
         "msg=\"thermal fit done\" spring_constant_N_per_m=0.0823', then encoding/csv "
         "rows under 'segment,z_nm,deflection_nm')",
         "the slog lines are key=value records of text (time, level, msg) and "
         "constants, not the data; the constants' units in the keys")
def r56_slog(rng):
    """slog's TextHandler (key=value, msg quoted when it has spaces, floats as
    strconv's 'g' -1, RFC 3339 time with milliseconds, as in the Go documentation's
    examples: 'time=2023-05-06T13:24:00.476+02:00 level=INFO msg="..." count=7'); the
    messages are reconstructed."""
    c = force_curve(rng, 100, 100)
    k, s = float(g(c.k, 6)), float(g(c.invols, 6))
    head = ['time=2026-12-24T09:12:40.018Z level=INFO msg="rig ready" probe=MLCT-F '
            'ramp_hz=1',
            f'time=2026-12-24T09:12:44.123Z level=INFO msg="thermal fit done" '
            f'spring_constant_N_per_m={_go(k)} q=2.9',
            f'time=2026-12-24T09:12:44.125Z level=INFO msg="sensitivity from contact '
            f'slope" invols_m_per_V={_go(s)}',
            'time=2026-12-24T09:12:45.002Z level=WARN msg="z sensor near range end"',
            "segment,z_nm,deflection_nm"]
    rows = [f"{seg},{_go(round(z * 1e9, 4))},{_go(round(d * 1e9, 5))}"
            for seg, z, d in _both(c)]
    truth = with_constants(force_truth(c, "m", digits=6), spring_constant=k, invols=s)
    for seg, zz, dd in (("approach", c.z_a, c.d_a), ("retract", c.z_r, c.d_r)):
        truth["arrays"][f"{seg}.z"] = (zz, 1e-13)
        truth["arrays"][f"{seg}.signal"] = (dd, 1e-14)
    truth["constants_rtol"] = 1e-5
    return _done(head, rows, truth)


@round56("c_program_constants_between_extend_and_retract_blocks.txt",
         "a lab C force program (fprintf of '# segment: extend' and its rows, then at "
         "the turnaround the calibration it re-reads from the controller - '# spring "
         "constant = 82.3 mN/m', '# InvOLS = 45.1 nm/V' - then '# segment: retract' "
         "and its rows; the same names line 'z_nm defl_nm' over each block)",
         "the lines between the blocks are header items of the one curve; mN/m is "
         "1e-3 N/m")
def r56_between(rng):
    """Reconstructed."""
    c = force_curve(rng, 100, 100)
    km, sn = float(g(c.k * 1e3, 5)), float(g(c.invols * 1e9, 5))
    head = ["# force curve, C program fcurve 1.4, 2026-12-24 09:12", "# segment: extend",
            "z_nm defl_nm"]
    ext = [f"{z * 1e9:.4f} {d * 1e9:.5f}" for z, d in zip(c.z_a, c.d_a)]
    mid = ["# turnaround: calibration read back from the controller",
           f"# spring constant = {g(km, 5)} mN/m", f"# InvOLS = {g(sn, 5)} nm/V",
           "# segment: retract", "z_nm defl_nm"]
    ret = [f"{z * 1e9:.4f} {d * 1e9:.5f}" for z, d in zip(c.z_r, c.d_r)]
    truth = with_constants(force_truth(c, "m", digits=6), spring_constant=km * 1e-3,
                           invols=sn * 1e-9)
    for seg, zz, dd in (("approach", c.z_a, c.d_a), ("retract", c.z_r, c.d_r)):
        truth["arrays"][f"{seg}.z"] = (zz, 1e-13)
        truth["arrays"][f"{seg}.signal"] = (dd, 1e-14)
    truth["constants_rtol"] = 1e-4
    return _done(head, ext + mid + ret, truth)


# ===================================================================== frequency responses
@round56("vbnet_tune_settings_regedit4_syntax_then_bode_csv.txt",
         "a lab VB.NET tune program ('save settings with data': its registry key "
         "written above the sweep in regedit's REGEDIT4 export syntax - 'REGEDIT4', the "
         "[HKEY_CURRENT_USER\\...] key line, '\"Name\"=\"value\"' and dword: lines - then "
         "'Frequency (Hz),Magnitude (dB),Phase (deg)', CRLF, cp1252)",
         "the registry lines are header items; dB magnitude, phase in degrees")
def r56_reg(rng):
    """regedit's REGEDIT4 (ANSI) export syntax (Microsoft's .reg file documentation:
    the version line, a blank line, the key in brackets, quoted value names, dword:
    eight hex digits); the program's values are reconstructed."""
    f = tune(rng, 10e3, 100e3)
    head = ["REGEDIT4", "", "[HKEY_CURRENT_USER\\Software\\NanoLab\\TuneSweep\\Settings]",
            '"LockIn"="SR865"', '"StartFrequency"="10000"', '"StopFrequency"="100000"',
            '"Points"=dword:000000c8', '"DriveAmplitude"="0.1 V"',
            '"TimeConstant"="10 ms"', "", "Frequency (Hz),Magnitude (dB),Phase (deg)"]
    rows = printed_table([f.freq, db_of(f.h), degrees_of(f.h)], sep=",", d=10)
    return _done(head, rows, frf_truth(f, digits=8), newline="\r\n", encoding="cp1252")


@round56("racket_write_alist_settings_then_frf_real_imag.txt",
         "a lab Racket sweep script ((write settings out) of its association list, "
         "'((instrument . \"Moku:Go\") (start-hz . 200) ...)', a newline, then the rows "
         "under 'f (Hz)\\tRe (m/V)\\tIm (m/V)' with number->string)",
         "the S-expression line is one text item; real and imaginary parts")
def r56_racket(rng):
    """Racket's write of pairs ('(a . b)'), floats as number->string (shortest digits,
    '3e-07'); reconstructed."""
    f = frf(rng, 150, f_lo=200.0, f_hi=80e3, gain=3e-7)
    head = ['((instrument . "Moku:Go") (start-hz . 200) (stop-hz . 80000.0) '
            '(points . 150) (drive-v . 0.2) (averages . 4))',
            "f (Hz)\tRe (m/V)\tIm (m/V)"]
    rows = ["\t".join(_short(v) for v in (fr, h.real, h.imag))
            for fr, h in zip(f.freq, f.h)]
    return _done(head, rows, frf_truth(f, digits=12))


@round56("pyyaml_flow_style_comment_header_lockin_xy.csv",
         "lab Python (yaml.safe_dump(meta, default_flow_style=True) written as '# ' "
         "comment lines - pyyaml's flow mapping wrapped at 80 columns, the rest "
         "indented four spaces - then pandas to_csv(index=False) of 'frequency (Hz),X "
         "(V),Y (V)')",
         "the flow mapping is a header (its nested units agree with the names); a "
         "lock-in's X/Y as real and imaginary")
def r56_yaml_flow(rng):
    """The two comment lines are pyyaml 6.0.5's safe_dump(default_flow_style=True) of
    this dict, checked in the tree's venv, each prefixed '# '."""
    f = tune(rng, 5e3, 60e3)
    head = ["# {amplitude_V: 0.1, demod: 1, instrument: MFLI, order: 4, tc_s: 0.01, "
            "units: {X: V,", "#     Y: V, frequency: Hz}}", "frequency (Hz),X (V),Y (V)"]
    rows = printed_table([f.freq, f.h.real, f.h.imag], sep=",", fn=_short)
    return _done(head, rows, frf_truth(f, digits=12))


@round56("rust_env_logger_lines_then_csv_bode.csv",
         "a lab Rust sweep tool (env_logger's default format on stderr, redirected "
         "with the csv crate's stdout into one file: '[2026-12-24T09:12:44Z INFO  "
         "bode_sweep] drive 50 mV', then 'freq_hz,mag_db,phase_deg')",
         "the bracketed log lines are text items; dB and degrees")
def r56_env_logger(rng):
    """env_logger's default format ('[' RFC 3339 time, the level padded to five, the
    target ']' message); reconstructed."""
    f = frf(rng, 150, f_lo=100.0, f_hi=100e3)
    head = ["[2026-12-24T09:12:44Z INFO  bode_sweep] drive 50 mV on the z piezo, 150 "
            "points log-spaced",
            "[2026-12-24T09:12:44Z INFO  bode_sweep] lock-in time constant 3 ms",
            "[2026-12-24T09:12:45Z WARN  bode_sweep] reference phase not zeroed",
            "freq_hz,mag_db,phase_deg"]
    rows = [",".join(_short(v) for v in r)
            for r in zip(f.freq, db_of(f.h), degrees_of(f.h))]
    return _done(head, rows, frf_truth(f, digits=12))


@round56("r_dput_list_then_write_csv_tune_r_theta.csv",
         "R 4.4 (cat(deparse(meta), sep='\\n', file=con) - what dput(meta) prints, "
         "'list(lockin = \"SR865\", tc_s = 0.01, ...)' - then write.csv(df, con, "
         "row.names = FALSE) of '\"f (Hz)\",\"R (V)\",\"theta (deg)\"' in 15 digits)",
         "the deparsed list is one text item; R is a linear magnitude, theta in "
         "degrees")
def r56_dput(rng):
    """R's deparse of a named list ('list(name = value, ...)', strings double-quoted)
    and write.csv's quoted names, r15 numbers; reconstructed."""
    f = tune(rng, 20e3, 120e3)
    head = ['list(lockin = "SR865", tc_s = 0.01, drive_V = 0.1, sens = "10 mV", '
            'slope_dB = 24L)', '"f (Hz)","R (V)","theta (deg)"']
    rows = printed_table([f.freq, np.abs(f.h), degrees_of(f.h)], sep=",", fn=r15)
    return _done(head, rows, frf_truth(f, digits=13))


@round56("cpp_spdlog_default_pattern_lines_then_tab_frf_re_im.txt",
         "a lab C++ FRA program (spdlog's basic_file_sink on the data file with the "
         "default pattern, '[2026-12-24 09:12:44.123] [fra] [info] sweep 100 Hz - 50 "
         "kHz', then the rows written to the same sink's file by std::ofstream under "
         "'f [Hz]\\tRe [m/V]\\tIm [m/V]')",
         "the log lines are text items; real and imaginary parts")
def r56_spdlog(rng):
    """spdlog's default pattern '[%Y-%m-%d %H:%M:%S.%e] [%n] [%l] %v' (its wiki, 'Custom
    formatting': '[2014-10-31 23:46:59.678] [my_loggername] [info] Some message'); the
    messages are reconstructed."""
    f = frf(rng, 200, f_lo=100.0, f_hi=50e3, gain=1.5e-6)
    head = ["[2026-12-24 09:12:44.123] [fra] [info] sweep 100 Hz - 50 kHz, 200 points",
            "[2026-12-24 09:12:44.124] [fra] [info] excitation 0.05 V, settling 5 cycles",
            "[2026-12-24 09:12:51.870] [fra] [warning] 3 points re-measured (overload)",
            "f [Hz]\tRe [m/V]\tIm [m/V]"]
    rows = printed_table([f.freq, f.h.real, f.h.imag], fn=lambda x: e(x, 9))
    return _done(head, rows, frf_truth(f, digits=9))


@round56("scala_typesafe_config_hocon_render_then_csv_tune_khz.txt",
         "a lab Scala tune program ('save settings with data': config.root.render of "
         "its sweep settings in HOCON - ConfigRenderOptions.concise.setFormatted(true)"
         ".setJson(false): 'sweep {', four-space indents, key=value, quoted strings, "
         "keys sorted - then 'frequency (kHz),amplitude (m/V),phase (deg)')",
         "the HOCON block is a header of text items; kHz; a linear amplitude in m/V")
def r56_hocon(rng):
    """HOCON (Lightbend config: objects in braces, '=' separators) as its renderer
    formats it without JSON; reconstructed."""
    f = tune(rng, 30e3, 90e3)
    head = ["sweep {", '    drive="100 mV"', '    lockin="HF2LI"', "    points=200",
            '    start="30 kHz"', '    stop="90 kHz"', "}",
            "frequency (kHz),amplitude (m/V),phase (deg)"]
    rows = printed_table([f.freq / 1e3, np.abs(f.h), degrees_of(f.h)], sep=",", d=10)
    return _done(head, rows, frf_truth(f, digits=8))


# ===================================================================== creep records
@round56("sbcl_prin1_plist_then_format_step_table.txt",
         "a lab Common Lisp stage program (SBCL: (prin1 settings out) of its property "
         "list, keywords upcased and doubles printed with 'd0' as *read-default-float-"
         "format* is single-float, then (format out \"~,6F ~,6F ~,6F~%\" ...) rows "
         "under 'time_s drive_V sensor_um')",
         "the plist line is one text item ('1.52d0'); t in s, u in V, y in um")
def r56_sbcl(rng):
    """SBCL's printer (keywords as ':NAME', double-floats with the d0 exponent marker)
    and FORMAT's ~,6F; reconstructed."""
    c = creep(rng, 200, 2.0)
    head = [f'(:AMPLIFIER "E-505" :GAIN-UM-PER-V 1.52d0 :STEP-V {float(c.u.max())}d0 '
            ':RATE-HZ 100)', "time_s drive_V sensor_um"]
    rows = [f"{t:.6f} {u:.6f} {y * 1e6:.6f}" for t, u, y in zip(c.t, c.u, c.y)]
    truth = creep_truth(c, digits=6)
    truth["arrays"]["t"] = (c.t, 1e-6)
    truth["arrays"]["u"] = (c.u, 1e-6)
    truth["arrays"]["y"] = (c.y, 1e-12)
    return _done(head, rows, truth)


@round56("julia_show_macro_lines_then_writedlm_step.txt",
         "a Julia 1.10 step script (@show of its settings into the redirected stdout, "
         "'gain_um_per_V = 1.52', then writedlm(stdout, [names; data], '\\t') of the "
         "names 't_s u_V y_um' and the rows, floats as Julia prints them, '1.0e-5')",
         "the '@show' lines are header items; t in s, u in V, y in um")
def r56_julia_show(rng):
    """@show prints 'expr = repr(value)'; writedlm prints each cell with print;
    reconstructed."""
    c = creep(rng, 200, 2.0)
    head = ['amplifier = "E-505"', "gain_um_per_V = 1.52", f"step_V = {_julia(c.u.max())}",
            "rate_Hz = 100", "t_s\tu_V\ty_um"]
    rows = printed_table([c.t, c.u, c.y * 1e6], fn=_julia)
    return _done(head, rows, creep_truth(c, digits=12))


@round56("powershell7_format_list_settings_then_convertto_csv_step.csv",
         "PowerShell 7.4 ($cfg | Format-List | Out-File step.csv of the settings "
         "object - a blank line, 'Name      : value' lines aligned at the colon, two "
         "blank lines - then $rows | ConvertTo-Csv | Add-Content step.csv: every field "
         "quoted, UTF-8, CRLF)",
         "the Format-List lines are header items; names with units in brackets")
def r56_format_list(rng):
    """Format-List's layout (property names padded to the longest, ' : ') and
    ConvertTo-Csv's quote-everything rows, numbers as .NET's ToString(); reconstructed."""
    c = creep(rng, 200, 2.0)
    props = {"Amplifier": "E-505", "Gain": "15", "StepVoltage": g(c.u.max(), 3),
             "SampleRateHz": "100", "Sensor": "capaNCDT 6200"}
    w = max(len(k) for k in props)
    head = [""] + [f"{k:<{w}} : {v}" for k, v in props.items()] + ["", "",
            '"Time [s]","Command [V]","Sensor [um]"']
    rows = [",".join(f'"{_dotnet(v)}"' for v in r) for r in zip(c.t, c.u, c.y * 1e6)]
    return _done(head, rows, creep_truth(c, digits=12), newline="\r\n")


@round56("ruby34_p_hash_then_csv_generate_step.csv",
         "a lab Ruby 3.4 stage script (p meta - Ruby 3.4's new Hash#inspect, "
         "'{amplifier: \"E-505\", gain_um_per_v: 1.52, ...}' - redirected, then "
         "CSV rows 't_s,u_V,y_um', floats by Float#to_s, '1.0e-05')",
         "the hash line is one text item; t in s, u in V, y in um")
def r56_ruby(rng):
    """Ruby 3.4's Hash#inspect ('key: value' for symbol keys, ', ' between) and
    Float#to_s; reconstructed."""
    c = creep(rng, 200, 2.0)
    head = [f'{{amplifier: "E-505", gain_um_per_v: 1.52, step_v: {_ruby(c.u.max())}, '
            'rate_hz: 100, sensor: "capacitive"}', "t_s,u_V,y_um"]
    rows = printed_table([c.t, c.u, c.y * 1e6], sep=",", fn=_ruby)
    return _done(head, rows, creep_truth(c, digits=12))


@round56("dotnet_console_logger_two_line_records_then_step_csv.txt",
         "a lab C# stage program (Microsoft.Extensions.Logging's console logger, "
         "default simple formatter, stdout redirected: 'info: StepRig.Acquisition[0]' "
         "with the message on the next line indented six spaces, then CsvHelper rows "
         "under 'Time (s),Drive (V),Sensor (um)')",
         "each log record is two text lines; t in s, u in V, y in um")
def r56_dotnet_log(rng):
    """The simple console formatter ('level: category[eventId]', message on its own
    line with six spaces) and .NET Core's shortest double.ToString(); reconstructed."""
    c = creep(rng, 200, 2.0)
    head = ["info: StepRig.Acquisition[0]", "      Amplifier E-505, gain 15 V/V",
            "info: StepRig.Acquisition[0]", "      Sensor range 100 um, 100 S/s",
            "warn: StepRig.Acquisition[0]",
            f"      Step {g(c.u.max(), 3)} V armed at t = 0.2 s",
            "Time (s),Drive (V),Sensor (um)"]
    rows = printed_table([c.t, c.u, c.y * 1e6], sep=",", fn=_dotnet)
    return _done(head, rows, creep_truth(c, digits=12), newline="\r\n")


@round56("kotlin_data_class_tostring_then_csv_step_java_doubles.csv",
         "a lab Kotlin/JVM stage controller (println of its data class "
         "'StepConfig(amplifier=E-505, gainUmPerV=1.52, stepV=5.0, rateHz=100)', then "
         "rows 'time (s),command (V),position (um)' with Double.toString, '5.0E-4')",
         "the toString line is one text item; Java's 'E' exponents in the cells")
def r56_kotlin(rng):
    """Kotlin's generated data-class toString (no quotes on strings) and Java's
    Double.toString (scientific below 1e-3); reconstructed."""
    c = creep(rng, 200, 2.0)
    head = [f"StepConfig(amplifier=E-505, gainUmPerV=1.52, stepV={_java(c.u.max())}, "
            "rateHz=100, sensor=capacitive)", "time (s),command (V),position (um)"]
    rows = printed_table([c.t, c.u, c.y * 1e6], sep=",", fn=_java)
    return _done(head, rows, creep_truth(c, digits=12))


@round56("python_namedtuple_repr_then_csv_sensor_unitless_refusal.csv",
         "lab Python (print(cfg, file=f) of a collections.namedtuple StepConfig, "
         "'StepConfig(amplitude_V=5.0, rate_Hz=100, amplifier='E-505')', then "
         "csv.writer rows under 't_s,u_V,sensor': the sensor's unit written nowhere)",
         "the displacement column 'sensor' has no unit and no header item gives it one")
def r56_namedtuple_refusal(rng):
    """namedtuple's documented repr; reconstructed."""
    c = creep(rng, 200, 2.0)
    head = [f"StepConfig(amplitude_V={_short(c.u.max())}, rate_Hz=100, "
            "amplifier='E-505', channel='ai1')", "t_s,u_V,sensor"]
    rows = printed_table([c.t, c.u, c.y * 1e6], sep=",", d=6)
    return _done(head, rows, error_truth(
        "creep", "sensor",
        why="the displacement column 'sensor' states no unit and the namedtuple gives "
            "none (no gain, no length unit): its numbers could be um, nm or volts"))


# ===================================================================== thermal spectra
@round56("java_properties_store_thermal_unicode_escapes.txt",
         "a lab Java thermal-tune app ('save settings with data': Properties.store of "
         "its calibration - the '#comment' line, the '#<date>' line, key=value lines "
         "in hash order with ':' escaped and the degree sign written '\\u00B0' as "
         "store() escapes every char above 0x7E - then 'Frequency (Hz)\\tPSD (V^2/Hz)')",
         "the properties are header items: spring.constant and invols unit-less SI "
         "(Java doubles, '4.51E-8'), temperature '23.0\\u00B0C' in degC")
def r56_properties(rng):
    """java.util.Properties.store's documented output (comments, date, escapes);
    reconstructed."""
    th = thermal(rng)
    k, s = float(g(th.k, 6)), float(g(th.invols, 6))
    tc = round(th.temperature - 273.15, 1)
    head = ["#Thermal tune, cantilever 3", "#Thu Dec 24 09:12:44 UTC 2026",
            f"invols={_java(s)}", f"temperature={tc}\\u00B0C", "probe=HQ\\:NSC36/B",
            f"spring.constant={_java(k)}", "averages=64",
            "Frequency (Hz)\tPSD (V^2/Hz)"]
    rows = printed_table([th.freq, th.psd_m / th.invols ** 2], fn=lambda x: e(x, 9))
    truth = with_constants(thermal_truth(th, unit="V^2/Hz", digits=9),
                           spring_constant=k, invols=s, temperature=tc + 273.15)
    truth["constants_rtol"] = 1e-5
    return _done(head, rows, truth, encoding="latin-1")


@round56("swift_dump_struct_then_csv_thermal_psd_m2.txt",
         "a lab macOS Swift app (dump(cal, to: &file) of its Calibration struct - "
         "'▿ ThermalTune.Calibration', '  - springConstant: 0.0823' - then the rows "
         "under 'Frequency (Hz),PSD (m^2/Hz)')",
         "the dump lines are header items, springConstant unit-less SI, "
         "temperatureK in K")
def r56_swift(rng):
    """Swift's dump() of a struct (the '▿' marker, 'Module.Type', '  - label: value'),
    Double's description ('4.51e-08'); reconstructed."""
    th = thermal(rng)
    k, s, t = float(g(th.k, 6)), float(g(th.invols, 6)), float(g(th.temperature, 5))
    head = ["▿ ThermalTune.Calibration", f"  - springConstant: {_short(k)}",
            f"  - invols: {_short(s)}", f"  - temperatureK: {_short(t)}",
            '  - probe: "HQ:NSC36/B"', "Frequency (Hz),PSD (m^2/Hz)"]
    rows = printed_table([th.freq, th.psd_m], sep=",", fn=_short)
    truth = with_constants(thermal_truth(th, unit="m^2/Hz", digits=12),
                           spring_constant=k, invols=s, temperature=t)
    truth["constants_rtol"] = 1e-5
    return _done(head, rows, truth)


@round56("loguru_lines_invols_before_and_after_realignment_psd.txt",
         "a lab Python thermal script (loguru's default format into the data file - "
         "'2026-12-24 09:12:44.123 | INFO     | __main__:calibrate:42 - InvOLS = 45.1 "
         "nm/V' - the InvOLS logged before and again after the laser was realigned, "
         "then the spectrum under 'f (Hz)\\tPSD (V^2/Hz)')",
         "one key stated twice with different values: docs/io.md says neither is used "
         "(the lines' order must not decide). Choose: invols None; k and T taken")
def r56_loguru(rng):
    """loguru's default format ('{time:YYYY-MM-DD HH:mm:ss.SSS} | {level: <8} | "
    "{name}:{function}:{line} - {message}'); the messages are reconstructed."""
    th = thermal(rng)
    k, t = float(g(th.k, 5)), float(g(th.temperature, 5))
    s1, s2 = g(th.invols * 1e9 * 0.97, 4), g(th.invols * 1e9, 4)
    head = [f"2026-12-24 09:12:44.123 | INFO     | __main__:calibrate:42 - InvOLS = "
            f"{s1} nm/V", "2026-12-24 09:13:10.551 | WARNING  | __main__:calibrate:47 - "
            "sum signal dropped, realigning laser",
            f"2026-12-24 09:14:02.907 | INFO     | __main__:calibrate:42 - InvOLS = "
            f"{s2} nm/V",
            f"2026-12-24 09:14:31.220 | INFO     | __main__:fit:88 - spring constant = "
            f"{g(k, 5)} N/m",
            f"2026-12-24 09:14:31.221 | INFO     | __main__:fit:89 - T = {g(t, 5)} K",
            "f (Hz)\tPSD (V^2/Hz)"]
    rows = printed_table([th.freq, th.psd_m / th.invols ** 2], fn=lambda x: e(x, 9))
    truth = with_constants(thermal_truth(th, unit="V^2/Hz", digits=9, invols=False),
                           spring_constant=k, temperature=t)
    truth["constants_rtol"] = 1e-4
    return _done(head, rows, truth)


@round56("julia_measurements_plus_minus_header_then_csv_psd.csv",
         "a Julia 1.10 thermal script (println(io, \"# k = \", k, \" N/m\") of "
         "Measurements.jl values - '# k = 0.0823 ± 0.0041 N/m', '# InvOLS = 45.1 ± "
         "0.9 nm/V' - then CSV.write(io, df; append=true, writeheader=true) of 'f "
         "(Hz),PSD (V^2/Hz)')",
         "Choose (as round 55's '+/-'): a constant's value before its '±', the "
         "uncertainty left out; doubtful against docs/io.md's 'a ± in a header line "
         "is not taken'")
def r56_measurements(rng):
    """Measurements.jl's show ('value ± uncertainty', the uncertainty to two
    significant digits); reconstructed."""
    th = thermal(rng)
    k, s, t = float(g(th.k, 4)), float(g(th.invols * 1e9, 4)), float(g(th.temperature, 5))
    head = [f"# k = {g(k, 4)} ± {g(k * 0.05, 2)} N/m",
            f"# InvOLS = {g(s, 4)} ± {g(s * 0.02, 2)} nm/V", f"# T = {g(t, 5)} K",
            "f (Hz),PSD (V^2/Hz)"]
    rows = printed_table([th.freq, th.psd_m / th.invols ** 2], sep=",", fn=_julia)
    truth = with_constants(thermal_truth(th, unit="V^2/Hz", digits=12),
                           spring_constant=k, invols=s * 1e-9, temperature=t)
    truth["constants_rtol"] = 1e-6
    return _done(head, rows, truth)


@round56("jupyter_print_dict_of_pint_quantities_then_csv_psd.txt",
         "a Jupyter notebook's output saved into the data file (print(cal) of a dict of "
         "pint Quantities - \"{'k': <Quantity(0.0823, 'newton / meter')>, 'invols': "
         "<Quantity(45.1, 'nanometer / volt')>, 'T': <Quantity(296.15, 'kelvin')>}\" - "
         "then df.to_csv of 'frequency (Hz),PSD (m^2/Hz)')",
         "the dict line gives the constants with pint's long unit names")
def r56_pint(rng):
    """pint's Quantity repr ('<Quantity(magnitude, 'units')>', long unit names joined
    by ' / '); reconstructed."""
    th = thermal(rng)
    k, s, t = float(g(th.k, 6)), float(g(th.invols * 1e9, 5)), float(g(th.temperature, 5))
    head = [f"{{'k': <Quantity({_short(k)}, 'newton / meter')>, 'invols': "
            f"<Quantity({_short(s)}, 'nanometer / volt')>, 'T': <Quantity({_short(t)}, "
            "'kelvin')>}", "frequency (Hz),PSD (m^2/Hz)"]
    rows = printed_table([th.freq, th.psd_m], sep=",", fn=_short)
    truth = with_constants(thermal_truth(th, unit="m^2/Hz", digits=12),
                           spring_constant=k, invols=s * 1e-9, temperature=t)
    truth["constants_rtol"] = 1e-5
    return _done(head, rows, truth)


@round56("go_xml_marshalindent_calibration_unit_attrs_then_csv_psd.txt",
         "a lab Go thermal program (xml.MarshalIndent(cal, \"\", \"  \") of its "
         "Calibration struct with `xml:\"unit,attr\"` fields - '<SpringConstant "
         "unit=\"N/m\">0.0823</SpringConstant>' - then encoding/csv rows under "
         "'Frequency (Hz),PSD (V^2/Hz)')",
         "the XML elements are header items with their units in attributes; "
         "InvOLS in nm/V, the temperature in K")
def r56_go_xml(rng):
    """encoding/xml's MarshalIndent (no XML declaration unless xml.Header is written,
    two-space indents), floats by strconv 'g' -1; reconstructed."""
    th = thermal(rng)
    k, s, t = float(g(th.k, 6)), float(g(th.invols * 1e9, 5)), float(g(th.temperature, 5))
    head = ["<Calibration>", f'  <SpringConstant unit="N/m">{_go(k)}</SpringConstant>',
            f'  <InvOLS unit="nm/V">{_go(s)}</InvOLS>',
            f'  <Temperature unit="K">{_go(t)}</Temperature>',
            "  <Method>thermal (SHO fit)</Method>", "</Calibration>",
            "Frequency (Hz),PSD (V^2/Hz)"]
    rows = printed_table([th.freq, th.psd_m / th.invols ** 2], sep=",", fn=_go)
    truth = with_constants(thermal_truth(th, unit="V^2/Hz", digits=12),
                           spring_constant=k, invols=s * 1e-9, temperature=t)
    truth["constants_rtol"] = 1e-5
    return _done(head, rows, truth)


@round56("c_program_constants_header_psd_column_unitless_refusal.txt",
         "a lab C thermal program (fprintf of 'k = 0.0823 N/m', 'T = 296.2 K' and a "
         "names line 'f psd', then '%g %g' rows: the PSD's unit written nowhere, "
         "volts or metres squared per hertz unknown)",
         "the PSD column 'psd' has no unit and no header item gives it one")
def r56_c_refusal(rng):
    """Reconstructed."""
    th = thermal(rng)
    head = [f"k = {g(th.k, 5)} N/m", f"T = {g(th.temperature, 5)} K",
            "averages = 64, window = hann", "f psd"]
    rows = printed_table([th.freq, th.psd_m / th.invols ** 2], sep=" ",
                         fn=lambda x: g(x, 6))
    return _done(head, rows, error_truth(
        "thermal", "psd",
        why="the spectrum column 'psd' states no unit and no header item gives one: "
            "V^2/Hz and m^2/Hz are both possible, so no calibration can be read"))


# ===================================================================== writing
make_round56 = round_maker(56, ROUND56, OUT)

if __name__ == "__main__":
    run_round(make_round56, OUT)
