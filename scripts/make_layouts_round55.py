"""Write tests/data/layouts_round55/: the fifty-fifth held-out round of issue 14's measure.

    python scripts/make_layouts_round55.py [OUTDIR]    (default tests/data/layouts_round55)

Headers and metadata in dialects no earlier round used, from programs an AFM lab runs:
serialisers' and printers' text output above the data (Rust's '{:#?}', Go's '%+v',
Julia's println of a Dict, R's str(), a pandas Series' display, MATLAB's disp of a
struct, PowerShell's Export-Csv '#TYPE' line), log-style lines with timestamps (Python
logging with an ISO datefmt and with its default format, a LabVIEW event log), lines
wrapped by a mail client and by vim's 'gq', tables of fixed width with their own
description blocks (astropy's MRT byte-by-byte description, IPAC and fixed_width with
a units row, PrettyTable's borders, a Fortran program's column block), metadata after
the data (numpy savetxt's footer=, curve_fit and Octave fit summaries, a units section),
a sweep's names repeated every page without their units, and constants in other units
or with uncertainties (pN/nm, mN/m, um/V, an optical lever gain in V/nm, '+/-'),
nominal beside calibrated spring constants and one key stated twice.  Seven of each
kind; two refusals by truth (a sensor column with its unit written nowhere; a PSD in
arbitrary units).

Written BEFORE any reader saw them.  The astropy (MRT, IPAC, fixed_width) and
prettytable files were checked line for line against those tools' own output for the
same numbers (astropy 8.0.3, prettytable 3.19, in a scratch venv); every other writer is
"reconstructed" from the programs' documented output, not checked against a real file.
No code was copied.

Truth follows docs/io.md's conventions: z is the extension in time order; a unit-less
constant in a JPK-style key is SI; a sensitivity written as a gain (V/nm) is taken as
its inverse; a qualified constant-like key ('nominal_spring_constant') is not taken,
the plain one is; a constant stated twice with different values is not used; text rows
after the last data block are header items; blocks that go on where the previous one
stopped are one record; a missing unit is a DataError naming the column.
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

OUT = Path(__file__).resolve().parents[1] / "tests" / "data" / "layouts_round55"
ROUND55: dict[str, tuple] = {}
R55 = {"heldout_round": 55}


def round55(name, family, note):
    """Register ``fn(rng) -> Made`` as the writer of round-55 file ``name``."""
    return layout(name, family, note, registry=ROUND55)


def _done(head, rows, truth, tail=(), **kw):
    """A Made from header lines, data lines, footer lines and a truth record."""
    return Made("\n".join(list(head) + list(rows) + list(tail)) + "\n",
                {**truth, **R55}, **kw)


def _both(c):
    """Approach then retract rows of a curve (z, d) with their segment label."""
    return ([("approach", z, d) for z, d in zip(c.z_a, c.d_a)]
            + [("retract", z, d) for z, d in zip(c.z_r, c.d_r)])


def _ryu(x):
    """A double as Rust prints it (Debug, and ryu in the csv crate): the shortest
    round-trip digits, '0.0' for zero, the exponent unpadded ('4.51e-8')."""
    s = repr(float(x))
    if "e" in s:
        m, ex = s.split("e")
        s = f"{m}e{int(ex)}"
    return s


def _go(x):
    """strconv.FormatFloat(x, 'g', -1, 64): the shortest digits, no '.0' on whole
    numbers, a two-digit signed exponent below 1e-4 (and from 1e21)."""
    s = repr(float(x))
    return s[:-2] if s.endswith(".0") else s


# ===================================================================== force curves
def _mrt_float(values, decimals):
    """astropy's MRT writer on a float column rounded to ``decimals``: the width from the
    longest integer part and decimals of the values' str() (one more for a sign), the
    Fortran format and the '[min/max]' limits it adds (floor/ceil to 0.01, and only when
    neither limit is zero, as astropy's 'col.min and col.max' test does)."""
    values = np.round(np.asarray(values, dtype=float), decimals)
    strs = [str(float(v)) for v in values]
    ent = max(len(v.lstrip("+-").split(".")[0]) for v in strs)
    dec = max(len(v.split(".")[1]) if "." in v else 0 for v in strs)
    width = ent + dec + 1 + any(v.startswith("-") for v in strs)
    lo, hi = float(values.min()), float(values.max())
    limits = (f"[{np.floor(lo * 100) / 100.0}/{np.ceil(hi * 100) / 100.0}] "
              if lo and hi else "")
    return values, width, dec, limits


@round55("astropy_ascii_mrt_force_byte_by_byte_nm_nn.txt",
         "astropy 8.0 (Table.write(format='ascii.mrt') of a force curve for a journal's "
         "data supplement, the columns rounded and given units and descriptions: the "
         "empty Title/Authors/Table lines, the 'Byte-by-byte Description' block with "
         "Bytes, Format, Units, Label, Explanations, the empty Notes, then fixed-width rows)",
         "units only in the description block (nm, nN), the labels 'Seg', 'Z', 'F'. "
         "Choose: F is the force; Seg labels the segments")
def r55_mrt(rng):
    """The AAS Machine-Readable Table as astropy 8.0.3's ascii.mrt writes it: checked
    line for line against its output for these numbers (/tmp/round55/verify_tools.py);
    the writer below is this script's own, no astropy code."""
    c = force_curve(rng, 100, 100)
    segs = ["approach"] * 100 + ["retract"] * 100
    z, wz, dz, lz = _mrt_float(np.r_[c.z_a, c.z_r] * 1e9, 3)
    f, wf, df, lf = _mrt_float(np.r_[c.d_a, c.d_r] * c.k * 1e9, 5)
    descs = ["Segment of the ramp", lz + "Piezo extension", lf + "Force on the cantilever"]
    size = max(16, *(len(d) for d in descs))
    spans = [(1, 8), (10, 9 + wz), (11 + wz, 10 + wz + wf)]
    fmts = ["A8", f"F{wz}.{dz}", f"F{wf}.{df}"]
    rule = "-" * 80
    head = ["Title:", "Authors:", "Table:", "=" * 80,
            "Byte-by-byte Description of file: table.dat", rule,
            " Bytes Format Units  Label     Explanations", rule]
    head += [f"{a:2d}-{b:2d}  {fm:<6} {un:<6} {lab:<7} {d:<{size}}"
             for (a, b), fm, un, lab, d in zip(spans, fmts, ["---", "nm", "nN"],
                                               ["Seg", "Z", "F"], descs)]
    head += [rule, "Notes:", rule]
    rows = [f"{s:<8} {zv:{wz}.{dz}f} {fv:{wf}.{df}f}" for s, zv, fv in zip(segs, z, f)]
    truth = force_truth(c, "N", k=False, invols=False, digits=8)
    for seg, zz, dd in (("approach", c.z_a, c.d_a), ("retract", c.z_r, c.d_r)):
        truth["arrays"][f"{seg}.z"] = (zz, 1e-12)
        truth["arrays"][f"{seg}.signal"] = (dd * c.k, 1e-14)
    return _done(head, rows, truth)


@round55("rust_debug_pretty_struct_then_csv_force_si.csv",
         "a lab Rust acquisition tool (println!(\"{:#?}\", cal) of its #[derive(Debug)] "
         "Calibration struct redirected with the csv crate's rows: 'Calibration {', "
         "'    spring_constant: 0.0823,', '}', then 'segment,z_m,deflection_m')",
         "the struct's fields are unit-less SI (the tool's convention, as JPK's "
         "springConstant/sensitivity keys). Choose: spring_constant in N/m, invols in m/V")
def r55_rust(rng):
    """Rust's pretty Debug ('{:#?}': the type name and '{', one 'field: value,' per line
    indented four spaces, '}') and f64's shortest Debug form ('4.51e-8'); reconstructed."""
    c = force_curve(rng, 100, 100)
    k, s = float(g(c.k, 9)), float(g(c.invols, 9))
    head = ["Calibration {", f"    spring_constant: {_ryu(k)},", f"    invols: {_ryu(s)},",
            "    method: \"thermal\",", "    temperature_k: 296.15,", "}",
            "segment,z_m,deflection_m"]
    rows = [f"{seg},{_ryu(z)},{_ryu(float(g(d, 10)))}" for seg, z, d in _both(c)]
    truth = with_constants(force_truth(c, "m", digits=9), spring_constant=k, invols=s)
    truth["constants_rtol"] = 1e-7
    return _done(head, rows, truth)


@round55("numpy_savetxt_header_nominal_and_calibrated_spring_constant.txt",
         "lab Python (np.savetxt(header=...) with the cantilever box's nominal spring "
         "constant beside the thermal-tune calibrated one: '# nominal_spring_constant = "
         "0.1 N/m', '# spring_constant = ... N/m', '# invols = ... nm/V')",
         "Choose (docs/io.md: a qualified constant-like key such as "
         "SpringConstantThermal is not taken, only warned): spring_constant is the "
         "calibrated value, the nominal one is left")
def r55_nominal(rng):
    """numpy savetxt's '# ' header lines; the keys are the lab's (reconstructed)."""
    c = force_curve(rng, 100, 100)
    k6, s6 = float(g(c.k, 6)), float(g(c.invols * 1e9, 6))
    head = ["# probe = MLCT-BIO-DC cantilever C", "# nominal_spring_constant = 0.01 N/m",
            f"# spring_constant = {g(c.k, 6)} N/m", f"# invols = {g(c.invols * 1e9, 6)} nm/V",
            "# z_nm defl_V segment"]
    rows = [f"{e(z * 1e9, 8)} {e(d / c.invols, 8)} {0 if s == 'approach' else 1}"
            for s, z, d in _both(c)]
    truth = with_constants(force_truth(c, "V", digits=8), spring_constant=k6,
                           invols=s6 * 1e-9)
    truth["constants_rtol"] = 1e-5
    return _done(head, rows, truth)


@round55("labview_cluster_labels_constants_pn_per_nm_side_by_side.txt",
         "a lab LabVIEW VI ('Write To Spreadsheet File' of the settings cluster's labels "
         "and values, then of the curve: 'Spring constant (pN/nm)\\t82.3', 'InvOLS "
         "(nm/V)\\t45.1', then approach and retract columns side by side, tab, CRLF)",
         "Choose: pN/nm is 1e-3 N/m; approach columns first")
def r55_lv_pn(rng):
    """Reconstructed."""
    c = force_curve(rng, 100, 100)
    kp, s5 = float(g(c.k * 1e3, 5)), float(g(c.invols * 1e9, 5))
    head = ["Spring constant (pN/nm)\t" + g(c.k * 1e3, 5),
            "InvOLS (nm/V)\t" + g(c.invols * 1e9, 5), "Ramp rate (Hz)\t1.0", "",
            "Z approach (nm)\tDeflection approach (V)\tZ retract (nm)\tDeflection retract (V)"]
    rows = printed_table([c.z_a * 1e9, c.d_a / c.invols, c.z_r * 1e9, c.d_r / c.invols],
                         fn=lambda x: f"{x:.6f}")
    truth = with_constants(force_truth(c, "V", digits=6), spring_constant=kp * 1e-3,
                           invols=s5 * 1e-9)
    truth["arrays"]["approach.signal"] = (c.d_a / c.invols, 1e-6)
    truth["arrays"]["retract.signal"] = (c.d_r / c.invols, 1e-6)
    truth["arrays"]["approach.z"] = (c.z_a, 1e-15)
    truth["arrays"]["retract.z"] = (c.z_r, 1e-15)
    return _done(head, rows, truth, newline="\r\n")


@round55("outlook_save_as_text_mail_with_pasted_force_csv_wrapped.txt",
         "Microsoft Outlook 365 ('File > Save As > Text Only' of a mail whose body holds "
         "a pasted force CSV: the From/Sent/To/Subject lines, a greeting, the CSV's long "
         "'#' comment wrapped at 76 columns with the rest of it on a line of its own, "
         "the rows, then the signature)",
         "Choose: the rows under 'z_nm,defl_nm'; the '# k' line's constant; the "
         "wrapped tail and the signature are text, not data")
def r55_outlook(rng):
    """Outlook's saved-message header lines (tab after the colon) and plain-text wrap
    (reconstructed)."""
    c = force_curve(rng, 100, 100)
    k6 = float(g(c.k, 6))
    head = ["From:\tAnna Becker <a.becker@uni-example.de>",
            "Sent:\tThursday, December 24, 2026 9:12 AM",
            "To:\tNanomechanics Lab <nanomech@uni-example.de>",
            "Subject:\tforce curve gel 3, spot 12", "",
            "Hi all,", "", "here is the curve from this morning:", "",
            "# PAAm gel 10 %, 2026-12-24, colloidal probe 5 um, PBS, room temperature,",
            "operator AB", f"# k = {g(c.k, 6)} N/m", "segment,z_nm,defl_nm"]
    rows = [f"{s},{z * 1e9:.4f},{d * 1e9:.5f}" for s, z, d in _both(c)]
    tail = ["", "Best,", "Anna", "", "--", "Dr. Anna Becker", "Nanomechanics Lab"]
    truth = with_constants(force_truth(c, "m", invols=False, digits=6),
                           spring_constant=k6)
    for seg in ("approach", "retract"):
        z, d = (c.z_a, c.d_a) if seg == "approach" else (c.z_r, c.d_r)
        truth["arrays"][f"{seg}.z"] = (z, 1e-13)
        truth["arrays"][f"{seg}.signal"] = (d, 1e-14)
    return _done(head, rows, truth, tail, newline="\r\n", encoding="cp1252")


@round55("numpy_savetxt_footer_hertz_fit_results_force.txt",
         "lab Python (np.savetxt('fc.txt', ..., header=..., footer=...): the calibration "
         "in the '# ' header, the Hertz fit's results in the '# ' footer after the rows: "
         "E with its uncertainty, the contact point, the fit range)",
         "Choose: the header's constants; the footer's fit results are items, not "
         "constants")
def r55_footer(rng):
    """numpy.savetxt's documented header= and footer= (each line prefixed by
    comments='# '); the fit lines are the lab's (reconstructed)."""
    c = force_curve(rng, 100, 100)
    head = [f"# spring_constant_N_per_m = {g(c.k, 9)}",
            f"# invols_m_per_V = {g(c.invols, 9)}", "# z_m deflection_m segment"]
    rows = [f"{e(z, 9)} {e(d, 9)} {s}" for s, z, d in _both(c)]
    tail = ["# Hertz fit (approach, sphere R = 2.5e-06 m, nu = 0.5):",
            "# E = 1.23e+04 +/- 4.1e+02 Pa", "# contact_point_m = 9.1e-07",
            "# fit_range = 0 to 5e-07 m indentation", "# chi2_reduced = 1.07"]
    truth = force_truth(c, "m", digits=9)
    truth["constants_rtol"] = 1e-7
    return _done(head, rows, truth, tail)


@round55("prettytable_get_string_bordered_force_table.txt",
         "lab Python (f.write(table.get_string()) of a prettytable 3.19 PrettyTable with "
         "title='force curve 12': '+---+' rules, '| segment | z (nm) | deflection (nm) |', "
         "'|'-bordered rows, centred cells)",
         "Choose: the border '|' cells; segments from the label column")
def r55_prettytable(rng):
    """PrettyTable's default style: '+' corners, '-' rules, '|' verticals, one space of
    padding, the title row over the names; checked line for line against prettytable
    3.19's get_string() for these rows (/tmp/round55/verify_tools.py)."""
    c = force_curve(rng, 100, 100)
    names = ["segment", "z (nm)", "deflection (nm)"]
    cells = [[s, f"{z * 1e9:.5f}", f"{d * 1e9:.6f}"] for s, z, d in _both(c)]
    w = [max(len(x) for x in [n] + [r[i] for r in cells]) for i, n in enumerate(names)]
    rule = "+" + "+".join("-" * (x + 2) for x in w) + "+"
    title = "force curve 12"
    inner = len(rule) - 2
    head = ["+" + "-" * inner + "+", "|" + title.center(inner) + "|", rule,
            "| " + " | ".join(n.center(x) for n, x in zip(names, w)) + " |", rule]
    rows = ["| " + " | ".join(v.center(x) for v, x in zip(r, w)) + " |" for r in cells]
    truth = force_truth(c, "m", k=False, invols=False, digits=6)
    for seg in ("approach", "retract"):
        z, d = (c.z_a, c.d_a) if seg == "approach" else (c.z_r, c.d_r)
        truth["arrays"][f"{seg}.z"] = (z, 1e-14)
        truth["arrays"][f"{seg}.signal"] = (d, 1e-15)
    return _done(head, rows, truth, [rule])


# ===================================================================== frequency responses
@round55("python_logging_iso_datefmt_settings_then_bode_csv.csv",
         "lab Python (logging.basicConfig(filename='bode.csv', format='%(asctime)s "
         "%(levelname)-8s %(name)s: %(message)s', datefmt='%Y-%m-%dT%H:%M:%S%z') for the "
         "run's settings, then the same file opened in append mode for csv.writer rows "
         "'freq_Hz,mag_dB,phase_deg')",
         "the log lines are a header of text items; the rows under the names row. "
         "Choose: dB magnitude, phase in degrees")
def r55_logging_iso(rng):
    """logging's asctime with a datefmt and '%(levelname)-8s' padding (the logging
    module's documented LogRecord attributes), checked against CPython 3's logging
    output for this format; the settings lines are the lab's."""
    f = tune(rng, 10e3, 100e3)
    head = ["2026-12-24T09:12:44+0000 INFO     sweep: lock-in SR865, time constant 10 ms",
            "2026-12-24T09:12:44+0000 INFO     sweep: drive 0.1 V on the shake piezo",
            "2026-12-24T09:12:45+0000 WARNING  sweep: reference phase not zeroed",
            "2026-12-24T09:12:45+0000 INFO     sweep: 200 points, 10 kHz to 100 kHz, log",
            "freq_Hz,mag_dB,phase_deg"]
    rows = printed_table([f.freq, db_of(f.h), degrees_of(f.h)], sep=",", d=10)
    return _done(head, rows, frf_truth(f, digits=8), newline="\r\n")


@round55("go_printf_plus_v_struct_then_encoding_csv_frf.csv",
         "a lab Go program (fmt.Fprintf(w, \"%+v\\n\", cfg) of its Config struct, then "
         "encoding/csv rows: '{StartHz:100 StopHz:100000 Points:150 DriveV:0.05 "
         "Demod:1}', then 'frequency (Hz),real (m/V),imag (m/V)')",
         "the struct line is one text item; Choose: real and imaginary parts")
def r55_go(rng):
    """Go's '%+v' (field names, no quotes, one space between fields) and strconv's
    shortest float form ('g' with -1 precision); reconstructed."""
    f = frf(rng, 150, f_lo=100.0, f_hi=100e3, gain=2e-6)
    head = ["{StartHz:100 StopHz:100000 Points:150 DriveV:0.05 Demod:1 Label:z-piezo}",
            "frequency (Hz),real (m/V),imag (m/V)"]
    rows = [",".join(_go(v) for v in (fr, h.real, h.imag)) for fr, h in zip(f.freq, f.h)]
    return _done(head, rows, frf_truth(f, digits=12))


@round55("julia_println_dict_then_csv_write_append_lockin_xy.csv",
         "Julia 1.10 (println(io, meta) of a Dict{String, Any}, then CSV.write(io, df; "
         "append=true, writeheader=true) into the same stream: 'Dict{String, Any}(\"tc_s\" "
         "=> 0.01, ...)', then 'f_Hz,X_V,Y_V')",
         "the Dict line is a text item. Choose: a lock-in's X/Y as real and imaginary")
def r55_julia_dict(rng):
    """Julia's show of a Dict ('Dict{K, V}(k => v, ...)', keys in hash order) and
    CSV.jl's append/writeheader keywords; reconstructed."""
    f = tune(rng, 5e3, 60e3)
    head = ['Dict{String, Any}("demod" => 1, "tc_s" => 0.01, "amplitude_V" => 0.1, '
            '"instrument" => "MFLI")', "f_Hz,X_V,Y_V"]
    rows = printed_table([f.freq, f.h.real, f.h.imag], sep=",", fn=lambda x: repr(float(x)))
    return _done(head, rows, frf_truth(f, digits=12))


@round55("vim_gq_wrapped_comment_header_tune_amplitude_phase.txt",
         "a lab's hand-edited tune file (vim with textwidth=78 and formatoptions+=q: "
         "'gq' re-wrapped the long '# ' notes, each continuation line given the '# ' "
         "leader), then 'f (Hz)\\tamplitude (m/V)\\tphase (deg)'",
         "the wrapped notes are comments. Choose: a linear amplitude in m/V, phase in "
         "degrees")
def r55_vim(rng):
    """vim's documented comment formatting ('fo-q', the leader repeated); the file is
    reconstructed."""
    f = tune(rng, 20e3, 120e3)
    head = ["# Cantilever tune, NanoWizard 4 head on the lab stage, 2026-12-24. Lock-in",
            "# SR865 at 10 ms, drive 100 mV on the dither piezo, amplitude already",
            "# divided by the drive so it is in m/V; phase relative to the reference",
            "# output, unwrapped, not zeroed.",
            "f (Hz)\tamplitude (m/V)\tphase (deg)"]
    rows = printed_table([f.freq, np.abs(f.h), degrees_of(f.h)], d=9)
    return _done(head, rows, frf_truth(f, digits=7))


@round55("cpp_sweeper_names_repeated_every_50_rows_units_once.txt",
         "a lab C++ sweeper (std::cout of the names line and, only the first time, a "
         "units line, then the names again every 50 rows as a console program pages "
         "its output, redirected to a file)",
         "the names repeat inside one sweep that goes on where it stopped: one record. "
         "Choose: the first units line for every page")
def r55_pages(rng):
    """Reconstructed."""
    f = frf(rng, 200, f_lo=100.0, f_hi=50e3, gain=1.5e-6)
    rows = printed_table([f.freq, f.h.real, f.h.imag], sep="  ", fn=lambda x: e(x, 9))
    lines = ["freq  re  im", "Hz  m/V  m/V"]
    for i, row in enumerate(rows):
        if i and i % 50 == 0:
            lines.append("freq  re  im")
        lines.append(row)
    return _done(lines, [], frf_truth(f, digits=9))


@round55("scipy_curve_fit_summary_plus_minus_footer_bode.txt",
         "lab Python (np.savetxt of 'freq_kHz gain_dB phase_deg' with header=, then "
         "print(..., file=f) of the damped-oscillator curve_fit results after the rows: "
         "'f0 = 51.2345 +/- 0.0123 kHz', 'Q = 12.4 +/- 0.3', the gain)",
         "the footer lines are items. Choose: kHz; dB; degrees")
def r55_curvefit(rng):
    """Reconstructed."""
    f = tune(rng, 30e3, 90e3)
    head = ["# tune of cantilever 3, 2026-12-24", "# freq_kHz gain_dB phase_deg"]
    rows = printed_table([f.freq / 1e3, db_of(f.h), degrees_of(f.h)], sep=" ",
                         fn=lambda x: e(x, 10))
    tail = ["curve_fit (damped harmonic oscillator, absolute_sigma=False):",
            "  f0 = 51.2345 +/- 0.0123 kHz", "  Q  = 12.4 +/- 0.3",
            "  A  = 1.21 +/- 0.02 (linear gain)", "  tau = 2.1e-06 +/- 1.1e-07 s"]
    return _done(head, rows, frf_truth(f, digits=8), tail)


@round55("astropy_ascii_ipac_table_frf_real_imag.tbl",
         "astropy 8.0 (Table.write(format='ascii.ipac') of a frequency response with "
         "meta['keywords']: '\\key=value' lines, then the '|'-delimited name, type, "
         "unit and null header lines over the rows, values as str() of each double)",
         "the units from the third '|' line ('m / V', astropy's unit string). Choose: "
         "real and imaginary")
def r55_ipac(rng):
    """The IPAC table format (IRSA's definition: keywords, then '|'-bounded name, type,
    unit and null lines) as astropy 8.0.3 writes it, checked line for line against its
    output for these numbers (/tmp/round55/verify_tools.py); this script's own code."""
    f = frf(rng, 150, f_lo=200.0, f_hi=80e3, gain=3e-7)
    cols = [[str(float(v)) for v in a] for a in (f.freq, f.h.real, f.h.imag)]
    names, units = ["freq", "re", "im"], ["Hz", "m / V", "m / V"]
    widths = [max(len(x) for x in c + [n, u, "double", "null"])
              for c, n, u in zip(cols, names, units)]

    def bar(cells):
        return "|" + "|".join(f"{x:>{w}}" for x, w in zip(cells, widths)) + "|"
    head = ["\\instrument='Moku:Go FRA'", "\\drive_amplitude=0.2", "\\date='2026-12-24'",
            bar(names), bar(["double"] * 3), bar(units), bar(["null"] * 3)]
    rows = [" " + " ".join(f"{x:>{w}}" for x, w in zip(r, widths)) + " "
            for r in zip(*cols)]
    return _done(head, rows, frf_truth(f, digits=12))


# ===================================================================== creep records
@round55("labview_event_log_lines_then_step_table.txt",
         "a lab LabVIEW 2023 step VI (its event log written into the data file: "
         "'2026-12-24 09:12:44.123 | INFO | message' lines from 'Format Date/Time String' "
         "and the message, then 'Write Delimited Spreadsheet' of the names and rows, tab)",
         "the log lines are text items. Choose: drive in V, sensor in um")
def r55_lv_log(rng):
    """Reconstructed."""
    c = creep(rng, 200, 2.0)
    head = ["2026-12-24 09:12:44.123 | INFO | VI started, DAQ Dev1 at 100 S/s",
            "2026-12-24 09:12:44.310 | INFO | capacitive sensor zeroed",
            "2026-12-24 09:12:44.512 | WARN | AO range clipped to +/-10 V",
            f"2026-12-24 09:12:44.700 | INFO | step {g(c.u.max(), 3)} V armed at 0.2 s",
            "Time (s)\tDrive (V)\tSensor (um)"]
    rows = printed_table([c.t, c.u, c.y * 1e6], d=9)
    return _done(head, rows, creep_truth(c, digits=8), newline="\r\n")


@round55("r_str_list_captured_then_write_table_append_creep.csv",
         "R 4.4 (writeLines(capture.output(str(meta)), con) of the run's list, then "
         "write.table(df, con, sep=',', row.names=FALSE) into the same connection: "
         "'List of 4', ' $ amplifier   : chr \"E-505\"', ' $ gain_um_per_V: num 1.52', then "
         "quoted names '\"t_s\",\"u_V\",\"y_um\"' and 15-digit numbers)",
         "the str() lines are text items. Choose: t in s, u in V, y in um")
def r55_r_str(rng):
    """R's str() of a list ('List of n', ' $ name: type value', names padded to one
    width) and write.table's quoting (reconstructed)."""
    c = creep(rng, 200, 2.0)
    head = ["List of 4", ' $ amplifier    : chr "E-505"', " $ gain_um_per_V: num 1.52",
            f" $ step_V       : num {g(c.u.max(), 3)}", ' $ date         : chr "2026-12-24"',
            '"t_s","u_V","y_um"']
    rows = printed_table([c.t, c.u, c.y * 1e6], sep=",", fn=r15)
    return _done(head, rows, creep_truth(c, digits=13))


@round55("fortran_column_block_fixed_width_step_no_names_row.txt",
         "a lab Fortran 90 step program (WRITE(10,'(A)') of a column block 'Column 1: "
         "time [s]', 'Column 2: piezo drive [V]', 'Column 3: capacitive sensor [um]', then "
         "WRITE(10,'(F10.5,F10.4,ES16.7)') rows: no names row, no separator)",
         "the column block names the columns. Choose: t, u, y from it")
def r55_fortran_block(rng):
    """Fortran edit descriptors F10.5, F10.4, ES16.7 (right-justified, blank padded);
    reconstructed."""
    c = creep(rng, 200, 2.0)
    head = [" STEP RESPONSE TEST  RUN 7", " Column 1: time [s]", " Column 2: piezo drive [V]",
            " Column 3: capacitive sensor [um]", ""]
    rows = [f"{t:10.5f}{u:10.4f}{y * 1e6:16.7E}" for t, u, y in zip(c.t, c.u, c.y)]
    truth = creep_truth(c, digits=7)
    truth["arrays"]["t"] = (c.t, 1e-5)
    truth["arrays"]["u"] = (c.u, 1e-4)
    return _done(head, rows, truth)


@round55("jupyter_pandas_series_display_then_to_csv_creep.csv",
         "a Jupyter notebook's output copied into a file (a pandas Series 'meta' shown by "
         "print(meta): 'key    value' lines aligned, then 'dtype: object'; then "
         "print(df.to_csv(index=False)) of 'time_s,drive_V,height_nm')",
         "the Series lines are key-value items. Choose: drive in V, height in nm")
def r55_series(rng):
    """pandas' Series repr of an object Series (the index left-aligned, four spaces, the
    values' str() right-aligned, the dtype line), checked against pandas 3.1.2's print
    of the same dict; print() of to_csv's text adds the blank last line."""
    c = creep(rng, 200, 2.0)
    meta = {"amplifier": "PiezoDrive PD200", "gain_um_per_V": 1.52,
            "step_V": float(c.u.max()), "rate_Hz": 100}
    wk = max(len(k) for k in meta)
    wv = max(len(str(v)) for v in meta.values())
    head = [f"{k:<{wk}}    {str(v):>{wv}}" for k, v in meta.items()] + ["dtype: object",
            "time_s,drive_V,height_nm"]
    rows = printed_table([c.t, c.u, c.y * 1e9], sep=",", fn=lambda x: repr(float(x)))
    return _done(head, rows, creep_truth(c, digits=12), [""])


@round55("powershell51_export_csv_type_line_quoted_step.csv",
         "Windows PowerShell 5.1 ($rows | Export-Csv step.csv of PSCustomObjects built from "
         "a DAQ read: the '#TYPE System.Management.Automation.PSCustomObject' first line, "
         "every field quoted, CRLF)",
         "the '#TYPE' line is a comment. Choose: names with their units in brackets")
def r55_powershell(rng):
    """Export-Csv's documented '#TYPE' line (dropped by default only from PowerShell 6
    on, -NoTypeInformation in 5.1) and its quote-everything output; numbers as .NET's
    ToString() of a double (15 digits, 'E-05'), reconstructed."""
    c = creep(rng, 200, 2.0)

    def net(x):
        s = f"{float(x):.15g}"
        if "e" in s:
            m, ex = s.split("e")
            s = f"{m}E{int(ex):+03d}"
        return s
    head = ["#TYPE System.Management.Automation.PSCustomObject",
            '"Time [s]","Command [V]","Sensor [um]"']
    rows = [",".join(f'"{net(v)}"' for v in r) for r in zip(c.t, c.u, c.y * 1e6)]
    return _done(head, rows, creep_truth(c, digits=13), newline="\r\n")


@round55("matlab_disp_struct_then_writematrix_sensor_unitless_refusal.csv",
         "MATLAB R2024a (fprintf of evalc('disp(cfg)') - the struct's fields aligned at "
         "their colons - then writematrix of [t u s] under a names line 't_s,u_V,sensor': "
         "the sensor's unit written nowhere)",
         "the capacitive sensor's column has no unit and no header item gives it one")
def r55_matlab_refusal(rng):
    """MATLAB's struct display (field names right-aligned before ': '); reconstructed."""
    c = creep(rng, 200, 2.0)
    head = ["    amplifier: 'E-505'", "         rate: 100", "       step_V: 5",
            "      channel: 'ai1'", "t_s,u_V,sensor"]
    rows = printed_table([c.t, c.u, c.y * 1e6], sep=",", d=5)
    return _done(head, rows, error_truth(
        "creep", "sensor",
        why="the displacement column 'sensor' states no unit and no header item gives "
            "one (no gain, no length unit): its numbers could be um, nm or volts"))


@round55("c_program_units_section_after_data_step.txt",
         "a lab C program (fprintf of a names line 't u y', the rows, then a '[units]' "
         "section after the data: 't = s', 'u = V', 'y = um')",
         "the units are stated once, after the data. Choose: the footer's units for "
         "the unit-less names")
def r55_units_footer(rng):
    """Reconstructed."""
    c = creep(rng, 200, 2.0)
    head = ["t u y"]
    rows = printed_table([c.t, c.u, c.y * 1e6], sep=" ", fn=lambda x: f"{x:.6e}")
    tail = ["", "[units]", "t = s", "u = V", "y = um"]
    return _done(head, rows, creep_truth(c, digits=6), tail)


# ===================================================================== thermal spectra
@round55("lab_script_header_spring_constant_plus_minus_thermal.txt",
         "a lab Python thermal-calibration script (header lines with the calibration and "
         "its uncertainty: '# Spring constant: 0.0823 +/- 0.0041 N/m', '# InvOLS: 45.1 "
         "+/- 0.9 nm/V', '# Temperature: 296.2 K', then 'frequency (Hz)\\tPSD (V^2/Hz)')",
         "Choose: a constant's value before its '+/-' (the uncertainty left out, as for "
         "uncertain cells); V^2/Hz")
def r55_plusminus(rng):
    """Reconstructed."""
    th = thermal(rng)
    k, s, t = float(g(th.k, 4)), float(g(th.invols * 1e9, 4)), float(g(th.temperature, 5))
    head = [f"# Spring constant: {g(th.k, 4)} +/- {g(th.k * 0.05, 2)} N/m",
            f"# InvOLS: {g(th.invols * 1e9, 4)} +/- {g(th.invols * 2e7, 2)} nm/V",
            f"# Temperature: {g(th.temperature, 5)} K", "frequency (Hz)\tPSD (V^2/Hz)"]
    rows = printed_table([th.freq, th.psd_m / th.invols ** 2], fn=lambda x: e(x, 9))
    truth = with_constants(thermal_truth(th, unit="V^2/Hz", digits=9),
                           spring_constant=k, invols=s * 1e-9, temperature=t)
    truth["constants_rtol"] = 1e-6
    return _done(head, rows, truth)


@round55("matlab_fprintf_header_k_mn_per_m_lever_gain_v_per_nm.txt",
         "a lab MATLAB thermal script (fprintf of '%% k = 82.3 mN/m', '%% optical lever "
         "gain = 0.0222 V/nm', '%% T = 23.0 degC', then 'f_Hz\\tPxx_V2_per_Hz' rows)",
         "Choose: mN/m is 1e-3 N/m; a gain in V/nm is the inverse of the InvOLS "
         "(docs/io.md); '%' comments; degC")
def r55_mn(rng):
    """Reconstructed."""
    th = thermal(rng)
    km = float(g(th.k * 1e3, 5))
    gain = float(g(1 / (th.invols * 1e9), 6))             # V/nm
    tc = float(g(th.temperature - 273.15, 4))
    head = [f"% k = {g(th.k * 1e3, 5)} mN/m", f"% optical lever gain = {g(gain, 6)} V/nm",
            f"% T = {g(tc, 4)} degC", "% pwelch, Hann window, 64 averages",
            "f_Hz\tPxx_V2_per_Hz"]
    rows = printed_table([th.freq, th.psd_m / th.invols ** 2], fn=lambda x: e(x, 9))
    truth = with_constants(thermal_truth(th, unit="V^2/Hz", digits=9),
                           spring_constant=km * 1e-3, invols=1e-9 / gain,
                           temperature=tc + 273.15)
    truth["constants_rtol"] = 1e-5
    return _done(head, rows, truth)


@round55("python_logging_default_format_constants_pn_nm_um_v_psd.txt",
         "lab Python (logging.basicConfig(filename='psd.txt', level=logging.INFO) with "
         "the default format 'LEVEL:logger:message': 'INFO:thermal:spring constant = "
         "82.3 pN/nm', 'INFO:thermal:InvOLS = 0.0451 um/V', 'INFO:thermal:T = 296.2 K', "
         "then np.savetxt appended with header='f_Hz psd_m2_per_Hz')",
         "Choose: the constants after the logger prefix; pN/nm, um/V; m^2/Hz")
def r55_logging_default(rng):
    """logging's default format '%(levelname)s:%(name)s:%(message)s' (BASIC_FORMAT,
    checked against CPython 3's output) and numpy savetxt's default '%.18e'."""
    th = thermal(rng)
    kp, su = float(g(th.k * 1e3, 5)), float(g(th.invols * 1e6, 5))
    t = float(g(th.temperature, 5))
    head = ["INFO:thermal:acquisition 2 s at 500 kS/s, 100 averages",
            f"INFO:thermal:spring constant = {g(kp, 5)} pN/nm",
            f"INFO:thermal:InvOLS = {g(su, 5)} um/V", f"INFO:thermal:T = {g(t, 5)} K",
            "# f_Hz psd_m2_per_Hz"]
    rows = printed_table([th.freq, th.psd_m], sep=" ", fn=lambda x: e(x, 18))
    truth = with_constants(thermal_truth(th, unit="m^2/Hz", digits=15),
                           spring_constant=kp * 1e-3, invols=su * 1e-6, temperature=t)
    truth["constants_rtol"] = 1e-5
    return _done(head, rows, truth)


@round55("octave_fprintf_fit_summary_footer_spring_constant.txt",
         "GNU Octave 9 (a thermal script's fprintf of 'Frequency (Hz),PSD (m^2/Hz)' and "
         "the rows, then its SHO fit summary after them: 'Fit results', 'f0 = ... Hz', "
         "'Q = ...', 'k = ... N/m', 'T = ... K')",
         "the constants only after the data. Choose: the footer's k and T (text rows "
         "after the last block are header items)")
def r55_octave_footer(rng):
    """Reconstructed."""
    th = thermal(rng)
    k6, t5 = float(g(th.k, 6)), float(g(th.temperature, 5))
    head = ["Frequency (Hz),PSD (m^2/Hz)"]
    rows = printed_table([th.freq, th.psd_m], sep=",", fn=lambda x: f"{x:.8e}")
    tail = ["", "Fit results", "f0 = 41234.5 Hz", "Q = 87.2", f"k = {g(k6, 6)} N/m",
            f"T = {g(t5, 5)} K"]
    truth = with_constants(thermal_truth(th, unit="m^2/Hz", digits=8, invols=False),
                           spring_constant=k6, temperature=t5)
    truth["constants_rtol"] = 1e-5
    return _done(head, rows, truth, tail)


@round55("matlab_writematrix_psd_arbitrary_units_refusal.csv",
         "a lab MATLAB script (fprintf of a '%% ' comment line and the names line "
         "'f (Hz),PSD (a.u.)', then writematrix(..., 'WriteMode', 'append') of [f pxx] "
         "after the ADC counts were scaled by an unrecorded factor)",
         "the PSD's unit is 'a.u.': neither V^2/Hz nor m^2/Hz")
def r55_au(rng):
    """Reconstructed."""
    th = thermal(rng)
    head = ["% thermal noise, ADC counts scaled for display", "f (Hz),PSD (a.u.)"]
    rows = printed_table([th.freq, th.psd_m * 3.7e26], sep=",", d=6)
    return _done(head, rows, error_truth(
        "thermal", "PSD",
        why="the PSD is in arbitrary units ('a.u.'): no V^2/Hz or m^2/Hz, so no "
            "calibration can be read from it"))


@round55("lab_vi_settings_saved_with_data_spring_constant_twice.txt",
         "a lab LabVIEW thermal VI ('save settings with data' on: its INI settings "
         "written above the spectrum, the [Probe] section holding the database's "
         "'SpringConstant=0.1' and the [Calibration] section the fitted "
         "'SpringConstant=...', then [Data] 'Frequency (Hz)\\tPSD (m^2/Hz)')",
         "one key stated twice with different values: docs/io.md says neither is used "
         "(the lines' order must not decide). Choose: spring constant None; the "
         "temperature")
def r55_twice(rng):
    """Reconstructed."""
    th = thermal(rng)
    t = float(g(th.temperature, 5))
    head = ["[Probe]", "Model=HQ:NSC36/B", "SpringConstant=0.1", "[Calibration]",
            "Method=thermal (SHO fit)", f"SpringConstant={g(th.k, 6)}",
            f"Temperature={g(t, 5)} K", "[Data]", "Frequency (Hz)\tPSD (m^2/Hz)"]
    rows = printed_table([th.freq, th.psd_m], fn=lambda x: e(x, 9))
    truth = with_constants(thermal_truth(th, unit="m^2/Hz", digits=9, k=False,
                                         invols=False), temperature=t)
    truth["constants_rtol"] = 1e-5
    return _done(head, rows, truth, newline="\r\n")


@round55("astropy_ascii_fixed_width_header_rows_name_unit_psd.txt",
         "astropy 8.0 (Table.write(format='ascii.fixed_width', header_rows=['name', "
         "'unit']) of a Welch spectrum: '|'-delimited name and unit rows, the unit as "
         "astropy writes it, 'm2 / Hz')",
         "Choose: the unit row; 'm2 / Hz' is m^2/Hz")
def r55_fixed_width(rng):
    """astropy's fixed_width writer ('|' delimiters with one space of padding) and its
    header_rows option (astropy 5.3+), checked line for line against astropy 8.0.3's
    output for these numbers (/tmp/round55/verify_tools.py); this script's own code."""
    th = thermal(rng)
    fcells = [f"{x:.3f}" for x in th.freq]
    pcells = [f"{x:.6e}" for x in th.psd_m]
    w1, w2 = max(len(x) for x in fcells + ["freq"]), max(len(x) for x in pcells + ["psd"])

    def row(a, b):
        return f"| {a:>{w1}} | {b:>{w2}} |"
    head = [row("freq", "psd"), row("Hz", "m2 / Hz")]
    rows = [row(a, b) for a, b in zip(fcells, pcells)]
    truth = thermal_truth(th, unit="m^2/Hz", digits=7, k=False, invols=False,
                          temperature=False)
    truth["arrays"]["freq"] = (th.freq, 1e-3)
    return _done(head, rows, truth)


# ===================================================================== writing
make_round55 = round_maker(55, ROUND55, OUT)

if __name__ == "__main__":
    run_round(make_round55, OUT)
