"""Property-based round trip of the delimited-text readers.

Hypothesis draws SI arrays and a file layout -- delimiter, decimal mark,
encoding, micro spelling, number format, line endings, padding, trailing
delimiters, where the column names and units go (``name (unit)``,
``name [unit]``, a units row, ``# units:`` / ``# columns:`` comments), how the
metadata is written (comment or plain ``key;value;unit`` lines), column order
and, for force curves, how the segments are marked -- writes the arrays in the
file's units with every digit, reads the file back with the public readers and
checks that the SI values come back: bit for bit when the file's unit is the
SI unit, within the rounding of one unit conversion otherwise (1e-9 relative
for dB magnitudes), and that the spring constant and sensitivity written in
the header end up, in SI, on the force curve.

A failing example prints its layout and the whole file text (``note``).
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, note, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import afmid

RTOL = 1e-12        # one unit conversion of a number written with every digit
RTOL_DB = 1e-9      # magnitude written in dB and read back as 10**(dB/20)

SETTINGS = settings(max_examples=100, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow,
                                           HealthCheck.data_too_large])

_counter = itertools.count()


# ----------------------------------------------------------------- layouts
@dataclass(frozen=True)
class Layout:
    delimiter: str          # comma, tab, semicolon, whitespace
    sep: str                # the text written between fields
    decimal: str            # '.' or ','
    encoding: str           # utf-8, utf-8-sig (BOM), latin-1
    micro: str              # 'micro' spelled µ (U+00B5), μ (U+03BC) or u
    header: str             # where names and units go (see _header_lines)
    meta: str               # 'comment' or 'plain' metadata lines
    mark: str               # comment mark
    newline: str
    pad: bool               # right-aligned fields (whitespace delimiter only)
    trailing: bool          # a delimiter at the end of every row (not whitespace)
    number: str             # 'repr' or a %-format that keeps every digit

    @property
    def spaced(self) -> bool:
        """Can a header cell contain a space?"""
        return self.delimiter != "whitespace"

    def num(self, x) -> str:
        text = repr(float(x)) if self.number == "repr" else self.number % float(x)
        return text.replace(".", ",") if self.decimal == "," else text


HEADER_STYLES = ("paren", "bracket", "unit_row", "units_comment", "columns_units_comment",
                 "columns_comment_paren")


@st.composite
def layouts(draw) -> Layout:
    delimiter = draw(st.sampled_from(["comma", "tab", "semicolon", "whitespace"]))
    decimal = "." if delimiter == "comma" else draw(st.sampled_from([".", ","]))
    sep = draw({"comma": st.sampled_from([",", ", "]),
                "tab": st.just("\t"),
                "semicolon": st.sampled_from([";", "; "]),
                "whitespace": st.sampled_from([" ", "   ", "\t", " \t "])}[delimiter])
    encoding = draw(st.sampled_from(["utf-8", "utf-8-sig", "latin-1"]))
    micro = draw(st.sampled_from(["µ", "u"] if encoding == "latin-1" else ["µ", "μ", "u"]))
    return Layout(delimiter=delimiter, sep=sep, decimal=decimal, encoding=encoding,
                  micro=micro, header=draw(st.sampled_from(HEADER_STYLES)),
                  meta=draw(st.sampled_from(["comment", "plain"])),
                  mark=draw(st.sampled_from(["#", "# ", "%", "//", "!"])),
                  newline=draw(st.sampled_from(["\n", "\r\n"])),
                  pad=delimiter == "whitespace" and draw(st.booleans()),
                  trailing=delimiter != "whitespace" and draw(st.booleans()),
                  number=draw(st.sampled_from(["repr", "%.17g", "%.16e", "%.16E"])))


@dataclass
class Col:
    name: str
    unit: str | None        # as written in the file; None: no unit
    cells: list[str]        # the numbers as written


def _cell_name(layout: Layout, name: str) -> str:
    return name if layout.spaced else name.replace(" ", "_")


def _token(name: str) -> str:
    """A name in a '# columns:' comment: quoted when it has a space."""
    return f"'{name}'" if " " in name else name


def _with_unit(layout: Layout, name: str, unit: str | None, brackets: str, draw) -> str:
    if unit is None:
        return name
    space = draw(st.sampled_from(["", " "])) if layout.spaced else ""
    return f"{name}{space}{brackets[0]}{unit}{brackets[1]}"


def _join(layout: Layout, cells: list[str]) -> str:
    if layout.pad:
        cells = [c.rjust(26) for c in cells]
    return layout.sep.join(cells) + ((layout.sep.strip() or layout.sep) if layout.trailing
                                     else "")


def _header_lines(layout: Layout, cols: list[Col], draw) -> list[str]:
    names = [_cell_name(layout, c.name) for c in cols]
    units = [c.unit for c in cols]
    style, mark = layout.header, layout.mark
    placeholder = draw(st.sampled_from(["-", "a.u."]))   # the unit of a unitless column
    # names and units in comments are separated by spaces (or tabs in a tab-separated file)
    gap = draw(st.sampled_from([" ", "\t"])) if layout.delimiter == "tab" else " "
    if style == "paren":
        return [_join(layout, [_with_unit(layout, n, u, "()", draw)
                               for n, u in zip(names, units)])]
    if style == "bracket":
        return [_join(layout, [_with_unit(layout, n, u, "[]", draw)
                               for n, u in zip(names, units)])]
    if style == "unit_row":
        return [_join(layout, names), _join(layout, [u or placeholder for u in units])]
    unit_comment = f"{mark}units:{gap}" + gap.join(u or placeholder for u in units)
    if style == "units_comment":
        lines = [_join(layout, names)]
        return [unit_comment] + lines if draw(st.booleans()) else lines + [unit_comment]
    if style == "columns_units_comment":
        return [f"{mark}columns:{gap}" + gap.join(_token(c.name) for c in cols),
                unit_comment]
    if style == "columns_comment_paren":
        space = draw(st.sampled_from(["", " "]))
        return [f"{mark}columns:{gap}" + gap.join(
            _token(c.name + (f"{space}({c.unit})" if c.unit else "")) for c in cols)]
    raise AssertionError(style)


@dataclass
class Meta:
    key: str
    value: float            # written with the file's number format and decimal mark
    unit: str | None = None


def _meta_line(layout: Layout, item: Meta, draw) -> str:
    key, value, unit = item.key, layout.num(item.value), item.unit
    if layout.meta == "comment":
        mark = layout.mark
        forms = [f"{mark}{key}: {value}" + (f" {unit}" if unit else ""),
                 f"{mark}{key} = {value}" + (f" {unit}" if unit else ""),
                 f"{mark}{key}\t{value}" + (f"\t{unit}" if unit else "")]
        if unit:
            forms.append(f"{mark}{key} ({unit}): {value}")
        return draw(st.sampled_from(forms))
    forms = [f"{key}: {value}" + (f" {unit}" if unit else ""),
             f"{key};{value}" + (f";{unit}" if unit else ""),
             f"{key}\t{value}" + (f"\t{unit}" if unit else "")]
    if layout.delimiter != "whitespace":
        forms.append(layout.sep.join([key, value] + ([unit] if unit else [])))
    if unit:
        forms += [f"{key} ({unit});{value}", f"{key} ({unit})\t{value}"]
    return draw(st.sampled_from(forms))


NOISE = [Meta("Scan rate", 0.5, "Hz"), Meta("Setpoint", 1.25, "V"), Meta("Points", 512.0)]


def noise(draw) -> list[Meta]:
    return NOISE[: draw(st.integers(0, len(NOISE)))]


def render(layout: Layout, meta: list[Meta], sections, draw) -> str:
    """Metadata lines, then per section (lines before it, columns): its header and rows."""
    lines = []
    if layout.meta == "plain":
        lines.append(f"{layout.mark}exported by the afmid round-trip test")
    lines += [_meta_line(layout, m, draw) for m in meta]
    for pre, cols in sections:
        lines += [_meta_line(layout, p, draw) if isinstance(p, Meta) else p for p in pre]
        lines += _header_lines(layout, cols, draw)
        for row in zip(*(c.cells for c in cols)):
            lines.append(_join(layout, list(row)))
    return layout.newline.join(lines) + layout.newline


def write(tmp_dir, layout: Layout, text: str, suffix=".txt"):
    note(f"layout: {layout}")
    note("file text:\n" + text)
    path = tmp_dir / f"roundtrip_{next(_counter)}{suffix}"
    path.write_bytes(text.encode(layout.encoding))
    return path


@pytest.fixture(scope="module")
def tmp_dir(tmp_path_factory):
    return tmp_path_factory.mktemp("roundtrip")


# ----------------------------------------------------------------- values
def finite(lo, hi):
    return st.floats(lo, hi, allow_nan=False, allow_infinity=False, allow_subnormal=False)


def array(n, elements):
    return hnp.arrays(np.float64, n, elements=elements)


def increasing(draw, n, start, step_lo, step_hi):
    """A strictly increasing array whose steps are far above float resolution."""
    return draw(start) + np.cumsum(draw(array(n, finite(step_lo, step_hi))))


def frequencies(draw, n):
    return increasing(draw, n, finite(1e-2, 1e4), 1e-3, 1e3)


def scaled(draw, n, magnitude, positive=False):
    """A mantissa of 0 or 1e-6 <= |x| <= 1e3 (positive: 1e-3 <= x <= 1e3) times a
    scale, so that no value is subnormal in SI or in the file's unit."""
    if positive:
        mantissa = finite(1e-3, 1e3)
    else:
        mantissa = finite(-1e3, 1e3).map(lambda x: x if abs(x) >= 1e-6 else 0.0)
    return draw(array(n, mantissa)) * magnitude


def unit_choice(draw, layout: Layout, options):
    """(unit text, SI value of one unit) from options; '{u}' is the micro sign."""
    text, scale = draw(st.sampled_from(options))
    return (None if text is None else text.replace("{u}", layout.micro)), scale


def written(layout: Layout, si, scale):
    """The cells of SI values written in a unit worth ``scale`` SI units."""
    return [layout.num(v / scale) for v in si]


def permuted(draw, cols):
    return draw(st.permutations(cols))


def close(actual, expected, *, exact=False, rtol=RTOL, what=""):
    """Values in SI units written in SI come back bit for bit; others within rtol."""
    actual, expected = np.asarray(actual), np.asarray(expected)
    if exact:
        assert actual.shape == expected.shape, what
        differ = np.flatnonzero(actual != expected)
        assert differ.size == 0, (
            f"{what}: {differ.size} values differ from what was written, first at index "
            f"{differ[0]}: read {actual.flat[differ[0]]!r}, wrote {expected.flat[differ[0]]!r}")
    else:
        np.testing.assert_allclose(actual, expected, rtol=rtol, atol=0, err_msg=what)


LENGTH = [("m", 1.0), ("nm", 1e-9), ("{u}m", 1e-6)]
VOLTAGE = [("V", 1.0), ("mV", 1e-3)]
TIME = [("s", 1.0), ("ms", 1e-3), ("{u}s", 1e-6)]
FORCE = [("N", 1.0), ("nN", 1e-9), ("pN", 1e-12)]
FREQ = [("Hz", 1.0), ("kHz", 1e3), ("MHz", 1e6), ("rad/s", 1 / (2 * math.pi))]


# ----------------------------------------------------------------- FRF
@SETTINGS
@given(data=st.data())
def test_frf_roundtrip(tmp_dir, data):
    check_frf(tmp_dir, data.draw)


def check_frf(tmp_dir, draw):
    layout = draw(layouts())
    n = draw(st.integers(5, 200))
    freq = frequencies(draw, n)
    f_unit, f_scale = unit_choice(draw, layout, FREQ)
    cols = [Col(draw(st.sampled_from(["freq", "f", "Frequency", "frequency"])), f_unit,
                written(layout, freq, f_scale))]
    rtol, exact = RTOL, False
    if draw(st.sampled_from(["real_imag", "mag_phase"])) == "real_imag":
        re_, im_ = scaled(draw, n, 1.0), scaled(draw, n, 1.0)
        expected = re_ + 1j * im_
        g_unit, g_scale = unit_choice(draw, layout, [(None, 1.0), ("V/V", 1.0),
                                                     ("nm/V", 1e-9), ("{u}m/V", 1e-6)])
        exact = g_scale == 1.0
        cols += [Col(draw(st.sampled_from(["real", "re", "Re", "Real part"])), g_unit,
                     written(layout, re_, g_scale)),
                 Col(draw(st.sampled_from(["imag", "im", "Im", "Imaginary part"])), g_unit,
                     written(layout, im_, g_scale))]
    else:
        mag = scaled(draw, n, 1.0, positive=True)
        phase = draw(array(n, st.floats(-math.pi, math.pi, exclude_min=True,
                                        exclude_max=True, allow_subnormal=False)))
        expected = mag * np.exp(1j * phase)
        g_unit, g_scale = unit_choice(draw, layout, [(None, 1.0), ("V/V", 1.0),
                                                     ("nm/V", 1e-9), ("dB", None)])
        if g_unit == "dB":
            cells, rtol = [layout.num(20 * math.log10(m)) for m in mag], RTOL_DB
        else:
            cells = written(layout, mag, g_scale)
        cols.append(Col(draw(st.sampled_from(["magnitude", "mag", "amplitude", "gain",
                                              "Magnitude"])), g_unit, cells))
        p_unit = draw(st.sampled_from(["deg", "rad", "°", "none-rad", "none-deg"]))
        if p_unit in ("deg", "°", "none-deg"):
            if p_unit == "none-deg":   # a bare phase in degrees is told by its range
                assume(np.max(np.abs(np.degrees(phase))) > 2 * math.pi + 0.2)
            p_cells = [layout.num(math.degrees(p)) for p in phase]
        else:
            p_cells = [layout.num(p) for p in phase]
        cols.append(Col(draw(st.sampled_from(["phase", "Phase", "ph", "phi"])),
                        None if p_unit.startswith("none") else p_unit, p_cells))
    coherence = None
    if draw(st.booleans()):
        coherence = draw(array(n, finite(0.0, 1.0)))
        cols.append(Col(draw(st.sampled_from(["coherence", "coh"])), None,
                        [layout.num(c) for c in coherence]))
    text = render(layout, noise(draw), [([], permuted(draw, cols))], draw)
    path = write(tmp_dir, layout, text, suffix=draw(st.sampled_from([".txt", ".csv", ".dat"])))

    frf = afmid.read_frf(path)

    close(frf.freq, freq, exact=f_scale == 1.0, what="freq (Hz)")
    close(frf.response, expected, exact=exact, rtol=rtol, what="response")
    if coherence is None:
        assert frf.coherence is None
    else:
        close(frf.coherence, coherence, exact=True, what="coherence")


# ----------------------------------------------------------------- thermal
THERMAL_UNITS = [  # (text, SI value of one unit, amplitude density?, SI unit of the PSD)
    ("V^2/Hz", 1.0, False, "V^2/Hz"), ("V²/Hz", 1.0, False, "V^2/Hz"),
    ("mV^2/Hz", 1e-6, False, "V^2/Hz"),
    ("m^2/Hz", 1.0, False, "m^2/Hz"), ("nm^2/Hz", 1e-18, False, "m^2/Hz"),
    ("pm²/Hz", 1e-24, False, "m^2/Hz"),
    ("V/sqrt(Hz)", 1.0, True, "V^2/Hz"), ("{u}V/sqrt(Hz)", 1e-6, True, "V^2/Hz"),
    ("V/√Hz", 1.0, True, "V^2/Hz"),
    ("m/sqrt(Hz)", 1.0, True, "m^2/Hz"), ("pm/sqrt(Hz)", 1e-12, True, "m^2/Hz"),
    ("fm/sqrt(Hz)", 1e-15, True, "m^2/Hz"), ("nm/√Hz", 1e-9, True, "m^2/Hz"),
]


@SETTINGS
@given(data=st.data())
def test_thermal_roundtrip(tmp_dir, data):
    check_thermal(tmp_dir, data.draw)


def check_thermal(tmp_dir, draw):
    layout = draw(layouts())
    n = draw(st.integers(5, 200))
    freq = frequencies(draw, n)
    f_unit, f_scale = unit_choice(draw, layout, FREQ[:3])
    unit, scale, amplitude, si_unit = draw(st.sampled_from(
        [u for u in THERMAL_UNITS if layout.encoding != "latin-1" or "√" not in u[0]]))
    unit = unit.replace("{u}", layout.micro)
    psd = scaled(draw, n, 1e-12 if si_unit == "V^2/Hz" else 1e-26, positive=True)
    if amplitude:
        cells = [layout.num(math.sqrt(p) / scale) for p in psd]
    else:
        cells = written(layout, psd, scale)
    cols = [Col(draw(st.sampled_from(["freq", "f", "Frequency"])), f_unit,
                written(layout, freq, f_scale)),
            Col(draw(st.sampled_from(["PSD", "psd", "spectrum", "noise", "density"])), unit,
                cells)]
    text = render(layout, noise(draw), [([], permuted(draw, cols))], draw)
    path = write(tmp_dir, layout, text)

    spec = afmid.read_thermal(path)

    assert spec.unit == si_unit
    close(spec.freq, freq, exact=f_scale == 1.0, what="freq (Hz)")
    close(spec.psd, psd, exact=scale == 1.0 and not amplitude, what=f"psd ({si_unit})")


# ----------------------------------------------------------------- creep
@SETTINGS
@given(data=st.data())
def test_creep_roundtrip(tmp_dir, data):
    check_creep(tmp_dir, data.draw)


def check_creep(tmp_dir, draw):
    layout = draw(layouts())
    n = draw(st.integers(5, 200))
    t = increasing(draw, n, finite(-1.0, 10.0), 1e-6, 1e-1)
    t_unit, t_scale = unit_choice(draw, layout, TIME)
    u_unit, u_scale = unit_choice(draw, layout, VOLTAGE + LENGTH)
    u_is_length = u_unit not in ("V", "mV")
    u = scaled(draw, n, 1e-8 if u_is_length else 1e-2)
    y_unit, y_scale = unit_choice(draw, layout, LENGTH)
    y = scaled(draw, n, 1e-9)
    cols = [Col(draw(st.sampled_from(["t", "time", "Time"])), t_unit,
                written(layout, t, t_scale)),
            Col(draw(st.sampled_from(["u", "command", "input", "drive"])), u_unit,
                written(layout, u, u_scale)),
            Col(draw(st.sampled_from(["y", "sensor", "displacement", "position"])), y_unit,
                written(layout, y, y_scale))]
    text = render(layout, noise(draw), [([], permuted(draw, cols))], draw)
    path = write(tmp_dir, layout, text)

    trace = afmid.read_creep(path)

    assert trace.u_unit == ("m" if u_is_length else "V")
    close(trace.t, t, exact=t_scale == 1.0, what="t (s)")
    close(trace.u, u, exact=u_scale == 1.0, what=f"u ({trace.u_unit})")
    close(trace.y, y, exact=y_scale == 1.0, what="y (m)")


# ----------------------------------------------------------------- force curves
SPRING_UNITS = [("N/m", 1.0), ("mN/m", 1e-3), ("pN/nm", 1e-3), (None, 1.0)]
SENS_UNITS = [("nm/V", 1e-9), ("m/V", 1.0), ("{u}m/V", 1e-6), ("nm/mV", 1e-6)]
SPRING_KEYS = ["spring constant", "Spring Constant", "springConstant", "k"]
SENS_KEYS = ["sensitivity", "InvOLS", "Deflection Sensitivity", "deflection sensitivity"]


def _segment_line(layout: Layout, name: str, draw) -> str:
    word = draw(st.sampled_from({"approach": ["extend", "Extend", "approach"],
                                 "retract": ["retract", "Retract"]}[name]))
    if draw(st.booleans()):
        return f"[{word}]"
    return f"{layout.mark}{draw(st.sampled_from(['segment', 'Segment']))}: {word}"


@SETTINGS
@given(data=st.data())
def test_force_curve_roundtrip(tmp_dir, data):
    check_force_curve(tmp_dir, data.draw)


def check_force_curve(tmp_dir, draw):
    layout = draw(layouts())
    segmenting = draw(st.sampled_from(["blocks", "prefix", "segment_column", "turning_point"]))
    n_app = draw(st.integers(5, 100))
    n_ret = n_app if segmenting == "prefix" else draw(st.integers(5, 100))
    fine = segmenting == "turning_point"    # comparable sweeps, so the turn is clear
    step_lo, step_hi = (1e-9, 1e-8) if fine else (1e-11, 1e-7)
    z_app = increasing(draw, n_app, finite(-1e-5, 1e-5), step_lo, step_hi)
    z_ret = z_app[-1] - np.cumsum(draw(array(n_ret, finite(step_lo, step_hi))))
    if fine:  # turning_point() needs the sweep to come back >= 5 % of its span
        z_all = np.concatenate([z_app, z_ret])
        span = z_all.max() - z_all.min()
        assume(min(z_app[-1] - z_app[0], z_app[-1] - z_ret[-1]) >= 0.1 * span)
    z_unit, z_scale = unit_choice(draw, layout, LENGTH)
    signal = draw(st.sampled_from(["m", "V", "N"]))   # how the cantilever signal is stored
    d_unit, d_scale = unit_choice(draw, layout, {"m": LENGTH, "V": VOLTAGE,
                                                 "N": FORCE}[signal])
    size = {"m": 1e-8, "V": 1.0, "N": 1e-9}[signal]
    d_app, d_ret = scaled(draw, n_app, size), scaled(draw, n_ret, size)
    with_time = draw(st.booleans())
    t_unit, t_scale = unit_choice(draw, layout, TIME[:2])
    time = increasing(draw, n_app + n_ret, finite(0.0, 1.0), 1e-5, 1e-2)
    t_app, t_ret = time[:n_app], time[n_app:]
    z_name = draw(st.sampled_from(["z", "Z", "piezo", "Z Sensor", "Extension"]))
    d_name = draw(st.sampled_from(
        ["force", "Force", "load", "vDeflection"] if signal == "N"
        else ["deflection", "Deflection", "Defl", "vDeflection"]))

    meta, calibration = noise(draw), []
    k = invols = k_scale = s_scale = None
    if draw(st.booleans()):
        k = draw(finite(1e-3, 100.0))
        unit, k_scale = unit_choice(draw, layout, SPRING_UNITS)
        calibration.append(Meta(draw(st.sampled_from(SPRING_KEYS)), k / k_scale, unit))
    if draw(st.booleans()):
        invols = draw(finite(1e-9, 1e-6))
        unit, s_scale = unit_choice(draw, layout, SENS_UNITS)
        calibration.append(Meta(draw(st.sampled_from(SENS_KEYS)), invols / s_scale, unit))
    # the calibration goes before the data, or (segment blocks) between the blocks
    between = segmenting == "blocks" and draw(st.booleans())
    if not between:
        for item in calibration:
            meta.insert(draw(st.integers(0, len(meta))), item)

    def cols_for(z, d, t, prefix=""):
        cols = [Col(prefix + z_name, z_unit, written(layout, z, z_scale)),
                Col(prefix + d_name, d_unit, written(layout, d, d_scale))]
        if with_time:
            cols.append(Col(prefix + "time", t_unit, written(layout, t, t_scale)))
        return cols

    if segmenting == "blocks":
        sections = [([_segment_line(layout, "approach", draw)],
                     permuted(draw, cols_for(z_app, d_app, t_app))),
                    ((calibration if between else [])
                     + [_segment_line(layout, "retract", draw)],
                     permuted(draw, cols_for(z_ret, d_ret, t_ret)))]
    elif segmenting == "prefix":
        words = draw(st.sampled_from([("Extend ", "Retract "), ("Approach ", "Retract "),
                                      ("extend ", "retract ")]))
        cols = (cols_for(z_app, d_app, t_app, words[0])
                + cols_for(z_ret, d_ret, t_ret, words[1]))
        sections = [([], permuted(draw, cols))]
    else:
        cols = cols_for(np.concatenate([z_app, z_ret]), np.concatenate([d_app, d_ret]),
                        time)
        if segmenting == "segment_column":
            cols.append(Col(draw(st.sampled_from(["segment", "Segment"])), None,
                            [layout.num(s) for s in [0.0] * n_app + [1.0] * n_ret]))
        sections = [([], permuted(draw, cols))]
    text = render(layout, meta, sections, draw)
    path = write(tmp_dir, layout, text)

    curve = afmid.read_force_curve(path)

    assert curve.approach is not None and curve.retract is not None
    assert (len(curve.approach), len(curve.retract)) == (n_app, n_ret)
    if k is None:
        assert curve.spring_constant is None
    else:
        close(curve.spring_constant, k, exact=k_scale == 1.0, what="spring constant (N/m)")
    if invols is None:
        assert curve.invols is None
    else:
        close(curve.invols, invols, exact=s_scale == 1.0, what="invols (m/V)")
    for seg, z, d, t in ((curve.approach, z_app, d_app, t_app),
                         (curve.retract, z_ret, d_ret, t_ret)):
        close(seg.z, z, exact=z_scale == 1.0, what=f"{seg.name} z (m)")
        assert seg.signal_unit == signal
        # the stored signal, then the other forms the calibration allows
        stored = {"m": "deflection", "V": "deflection_volts", "N": "force"}[signal]
        close(getattr(seg, stored), d, exact=d_scale == 1.0, what=f"{seg.name} {stored}")
        deflection = {"m": d, "V": None if invols is None else d * invols,
                      "N": None if k is None else d / k}[signal]
        if deflection is not None:
            close(seg.deflection, deflection, what=f"{seg.name} deflection (m)")
            if invols is not None:
                close(seg.deflection_volts, deflection / invols,
                      what=f"{seg.name} deflection (V)")
            if k is not None:
                close(seg.force, deflection * k, what=f"{seg.name} force (N)")
        if with_time:
            close(seg.time, t, exact=t_scale == 1.0, what=f"{seg.name} time (s)")
        else:
            assert seg.time is None
