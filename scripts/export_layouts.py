"""Writers for the export layouts labs send us, used by make_datasets.py.

Each writes a file the afmid readers must read back to the same SI values
(tests/test_datasets.py checks that for every bundled file).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np


def _fmt(values, decimal=".", digits=9):
    text = [f"{v:.{digits}g}" for v in np.asarray(values, dtype=float).tolist()]
    return [t.replace(".", ",") for t in text] if decimal == "," else text


def _rows(columns, sep, decimal, digits=9):
    cells = [_fmt(c, decimal, digits) for c in columns]
    return "".join(sep.join(row) + "\n" for row in zip(*cells))


def write_text(path, text, encoding="utf-8"):
    Path(path).write_bytes(text.encode(encoding))
    return Path(path)


def force_curve_csv(path, curve, *, decimal=".", sep=","):
    """Extend/Retract columns side by side (AFM Workshop style), z and deflection in nm."""
    a, r = curve.approach, curve.retract
    n = min(len(a), len(r))
    head = (f"Force-Distance Curve\nspring constant{sep}{curve.spring_constant:.6g}{sep}N/m\n"
            f"deflection sensitivity{sep}{curve.invols * 1e9:.6g}{sep}nm/V\n\n")
    names = ["Extend Z (nm)", "Extend Deflection (nm)", "Retract Z (nm)",
             "Retract Deflection (nm)"]
    cols = [a.z[:n] * 1e9, a.deflection[:n] * 1e9, r.z[:n] * 1e9, r.deflection[:n] * 1e9]
    return write_text(path, head + sep.join(names) + "\n" + _rows(cols, sep, decimal))


def force_curve_jpk_tsv(path, curve):
    """JPK-like text export: '# segment:' blocks, height (falls on approach) in m and
    vDeflection in V, calibration in comment lines."""
    out = [f"# springConstant: {curve.spring_constant:.6g}",
           f"# sensitivity: {curve.invols:.6g}", "#"]
    for seg, label in ((curve.approach, "extend"), (curve.retract, "retract")):
        out += [f"# segment: {label}", "# columns: height vDeflection", "# units: m V"]
        out.append(_rows([-seg.z, seg.deflection_volts], " ", ".", 10).rstrip("\n"))
        out.append("")
    return write_text(path, "\n".join(out) + "\n")


def frf_csv(path, frf, *, style="dbdeg", decimal=".", meta=None):
    """style 'dbdeg': f (Hz), magnitude (dB), phase (deg); 'reim': f (kHz), re, im."""
    sep = ";" if decimal == "," else ","
    lines = [f"# {k}: {v}" for k, v in (meta or {}).items()]
    if style == "dbdeg":
        header = sep.join(["Frequency (Hz)", "Magnitude (dB)", "Phase (deg)", "Coherence"])
        cols = [frf.freq, 20 * np.log10(np.abs(frf.response)),
                np.degrees(np.unwrap(np.angle(frf.response))), frf.coherence]
    else:
        header = sep.join(["f [kHz]", "Re", "Im", "Coherence"])
        cols = [frf.freq / 1e3, frf.response.real, frf.response.imag, frf.coherence]
    if frf.coherence is None:
        header = header.rsplit(sep, 1)[0]
        cols = cols[:3]
    return write_text(path, "\n".join(lines + [header]) + "\n" + _rows(cols, sep, decimal, 12))


def thermal_txt(path, spectrum, meta):
    """JPK .tnd-like: '# key: value unit' header, whitespace columns, PSD in V²/Hz."""
    lines = [f"# {k}: {v}" for k, v in meta.items()]
    lines += ["# Channels: 'Frequency' 'Vertical Deflection'", "# Units: 'Hz' 'V²/Hz'", ""]
    return write_text(path, "\n".join(lines) + "\n" + _rows([spectrum.freq, spectrum.psd], " ",
                                                            ".", 8))


def creep_tsv(path, trace, meta, *, decimal=","):
    """Tab-separated with decimal commas and units in brackets (a European export)."""
    lines = [f"{k}\t{v}" for k, v in meta.items()]
    header = "time [s]\tcommand [V]\tsensor [nm]"
    return write_text(path, "\n".join(lines + [header]) + "\n" +
                      _rows([trace.t, trace.u, trace.y * 1e9], "\t", decimal, 10), "latin-1")


def sweep_record_csv(path, t, u, y, sample_rate):
    head = f"# sample rate: {sample_rate:g} Hz\n# columns: time input output\n# units: s V V\n"
    return write_text(path, head + _rows([t, u, y], " ", ".", 9))
