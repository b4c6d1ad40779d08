"""The mechanisms added after the fourteenth held-out round (issue 14), each on layouts
other than the held-out file it was made for: titled blocks of one force curve each
(read the first, name the others), repeated blocks of a stepped sweep that a channel
column names (not titled trace blocks), and a case each must not take."""

import numpy as np
import pytest

import afmid
from afmid import DataError

from test_io_heldout5 import curve_arrays, write_file


def _curve_block(title: str, names: str, sep: str, shift: float = 0.0) -> list[str]:
    z, d = curve_arrays(40)
    rows = [title, names] if title else [names]
    rows += [sep.join(f"{v:.6g}" for v in (a, b + shift, 1000.0 - a, e))
             for a, b, e in zip(z, d, d[::-1])]
    return rows


# ----------------------------------------------------------------- curves in blocks
@pytest.mark.parametrize("title, sep", [
    ("Curve {k} of 3", "\t"),                 # a force-volume export's titles
    ("# pixel {k}: X {k}, Y 0", ","),          # a script's comment titles
    ("", ";"),                                 # no title at all: z restarts all the same
])
def test_force_curves_in_blocks_read_the_first(tmp_path, title, sep):
    names = sep.join(["Z_Ext (nm)", "Defl_Ext (nm)", "Z_Ret (nm)", "Defl_Ret (nm)"])
    lines = ["Spring constant: 0.1 N/m"]
    for k in (1, 2, 3):
        lines += [""] + _curve_block(title.format(k=k), names, sep, shift=k)
    curve = afmid.read_force_curve(write_file(tmp_path, "fv.txt", "\n".join(lines) + "\n"))
    z, d = curve_arrays(40)
    assert curve.approach.z.size == 40
    assert np.allclose(curve.approach.z, z * 1e-9, rtol=1e-6)
    assert np.allclose(curve.approach.deflection, (d + 1) * 1e-9, rtol=1e-5, atol=1e-15)
    warning = next(w for w in curve.meta["warnings"] if "repeated records" in w)
    assert "left out" in warning and warning.count("lines") >= 3
    if title:
        assert title.format(k=2).lstrip("# ").split(":")[0] in warning


def test_force_blocks_that_go_on_are_still_joined(tmp_path):
    """Must not take: blocks whose z goes on where the previous stopped are one curve
    (a long export cut into pages), joined with a warning, not a first record."""
    z, d = curve_arrays(80)
    rows = [f"{a:.6g},{b:.6g}" for a, b in zip(z, d)]
    text = "z (nm),deflection (nm)\n" + "\n".join(rows[:40]) + "\n\nz (nm),deflection (nm)\n" \
        + "\n".join(rows[40:]) + "\n"
    curve = afmid.read_force_curve(write_file(tmp_path, "pages.csv", text), spring_constant=0.1)
    assert curve.approach.z.size + (curve.retract.z.size if curve.retract else 0) == 80
    assert not any("repeated records" in w for w in curve.meta["warnings"])


# ----------------------------------------------------------------- stepped sweeps
def _sweep_rows(gain_db: float, sep: str) -> list[str]:
    f = np.geomspace(100.0, 1e4, 30)
    return [sep.join(f"{v:.9g}" for v in (a, gain_db - a / 1e4, -a / 100.0)) for a in f]


@pytest.mark.parametrize("names, step, sep", [
    ("Frequency [Hz]\tS21 [dB]\tS21 phase [deg]", "# Step: Drive amplitude = {v} V", "\t"),
    ("freq (Hz),H21 (dB),H21 (deg)", "# amplitude = {v} V", ","),
])
def test_stepped_blocks_of_a_channel_are_repeats(tmp_path, names, step, sep):
    lines = ["# stepped sweep"]
    for k, v in enumerate((0.1, 0.2, 0.4)):
        lines += ([""] if k else []) + [step.format(v=v), names] + _sweep_rows(10.0 * (k + 1), sep)
    frf = afmid.read_frf(write_file(tmp_path, "steps.txt", "\n".join(lines) + "\n"))
    assert frf.freq.size == 30
    assert np.allclose(20 * np.log10(np.abs(frf.response[0])), 10.0 - 0.01, atol=1e-6)
    warning = next(w for w in frf.meta["warnings"] if "repeated records" in w)
    assert "0.2 V" in warning and "0.4 V" in warning


def test_titled_value_blocks_still_join(tmp_path):
    """Must not take: trace blocks whose value column names nothing ('Value'), each
    under a title naming its quantity, stay one table of those columns."""
    f = np.geomspace(100.0, 1e4, 30)
    lines = []
    for title, values in (("Trace 1,S21,Log Mag", 20 - f / 1e3), ("Trace 2,S21,Phase", -f / 100)):
        lines += [title, "Frequency(Hz),Value"] + [f"{a:.9g},{b:.9g}" for a, b in zip(f, values)]
        lines += [""]
    frf = afmid.read_frf(write_file(tmp_path, "traces.csv", "\n".join(lines)))
    assert np.allclose(20 * np.log10(np.abs(frf.response)), 20 - f / 1e3, atol=1e-6)


def test_stepped_blocks_of_other_frequencies_are_refused_or_joined_never_repeats(tmp_path):
    """Must not take: blocks whose frequency goes on (a sweep saved in two halves) are
    no repeats."""
    f = np.geomspace(100.0, 1e4, 60)
    rows = [f"{a:.9g},{10 - a / 1e4:.9g},{-a / 100:.9g}" for a in f]
    names = "freq (Hz),H21 (dB),H21 (deg)"
    text = "\n".join([names] + rows[:30] + ["", names] + rows[30:]) + "\n"
    frf = afmid.read_frf(write_file(tmp_path, "halves.csv", text))
    assert frf.freq.size == 60
    assert not any("repeated records" in w for w in frf.meta["warnings"])


# ----------------------------------------------------------------- Cyrillic, CJK
@pytest.mark.parametrize("text, si", [
    ("с", (1.0, "time")), ("мкс", (1e-6, "time")), ("мВ", (1e-3, "voltage")),
    ("мкм", (1e-6, "length")), ("пм", (1e-12, "length")), ("МГц", (1e6, "frequency")),
    ("нН", (1e-9, "force")), ("Н/м", (1.0, "stiffness")), ("нм/В", (1e-9, "sensitivity")),
    ("град", (np.pi / 180, "angle")), ("К", (1.0, "temperature")),
])
def test_cyrillic_unit_spellings(text, si):
    from afmid.units import parse_unit
    unit = parse_unit(text)
    assert unit.scale == pytest.approx(si[0], rel=1e-12) and unit.quantity == si[1]


def test_cyrillic_words_are_no_units():
    from afmid.units import try_parse_unit
    assert try_parse_unit("Время") is None and try_parse_unit("мкмк") is None


def test_cp1251_thermal_with_russian_constants(tmp_path):
    f = np.linspace(1.0, 100.0, 80)                      # kHz
    psd = 1e-6 * (1 + 1 / (1 + ((f - 50) / 5) ** 2))     # nm^2/Hz
    lines = ["Жесткость: 0,25 Н/м", "Температура: 300 К", "",
             "Частота, кГц\tСпектральная плотность, нм^2/Гц"]
    lines += [f"{a:.6f}\t{b:.9e}".replace(".", ",") for a, b in zip(f, psd)]
    path = write_file(tmp_path, "th.txt", "\r\n".join(lines) + "\r\n", encoding="cp1251")
    spec = afmid.read_thermal(path)
    assert np.allclose(spec.freq, f * 1e3, rtol=1e-6)
    assert np.allclose(spec.psd, psd * 1e-18, rtol=1e-6)
    assert spec.meta["spring_constant"] == pytest.approx(0.25)
    assert spec.meta["temperature"] == pytest.approx(300.0)
    assert any("cp1251" in w for w in spec.meta["warnings"])


def test_cp1251_force_with_approach_retract_words(tmp_path):
    z, d = curve_arrays(40)
    lines = ["Подвод Z, мкм;Подвод Изгиб, нм;Отвод Z, мкм;Отвод Изгиб, нм"]
    lines += [f"{a / 1e3:.6f};{b:.5f};{(1000 - a) / 1e3:.6f};{e:.5f}".replace(".", ",")
              for a, b, e in zip(z, d, d[::-1])]
    path = write_file(tmp_path, "fc.csv", "\r\n".join(lines) + "\r\n", encoding="cp1251")
    curve = afmid.read_force_curve(path, spring_constant=0.1)
    assert np.allclose(curve.approach.z, z * 1e-9, rtol=1e-6, atol=1e-15)
    assert np.allclose(curve.retract.deflection, d[::-1] * 1e-9, rtol=1e-5, atol=1e-15)


def test_cp1252_stays_cp1252(tmp_path):
    """Must not take: a Western file whose units parse under cp1252 as well (µ and ° are
    the same bytes in cp1251) keeps cp1252, the tie's rule; a Spanish name's 'ñ' (0xF1,
    Cyrillic 'с' in cp1251) inside a word is no unit."""
    from afmid.io.sniffing import choose_code_page
    raw = "Tiempo de señal (s);Weg (µm);Fase (°)\r\n0;1;2\r\n".encode("cp1252")
    assert choose_code_page(raw)[0] == "cp1252"


@pytest.mark.parametrize("names, encoding", [
    ("频率 (Hz),幅值,相位 (deg)", "gbk"),
    ("周波数 (Hz),振幅,位相 (deg)", "cp932"),
])
def test_cjk_frequency_response_names(tmp_path, names, encoding):
    f = np.geomspace(100.0, 1e4, 40)
    mag = 2.0 / np.sqrt(1 + (f / 3e3) ** 2)
    phase = -np.degrees(np.arctan(f / 3e3))
    rows = [names] + [f"{a:.9g},{b:.9g},{c:.9g}" for a, b, c in zip(f, mag, phase)]
    frf = afmid.read_frf(write_file(tmp_path, "b.csv", "\n".join(rows) + "\n", encoding))
    assert np.allclose(np.abs(frf.response), mag, rtol=1e-8)
    assert np.allclose(np.degrees(np.angle(frf.response)), phase, atol=1e-6)


def test_cjk_creep_names(tmp_path):
    t = np.linspace(0.0, 1.0, 60)
    rows = ["时间 (s),电压 (V),位移 (um)"] + [f"{a:.6g},1.0,{1 - np.exp(-a):.6g}" for a in t]
    creep = afmid.read_creep(write_file(tmp_path, "c.csv", "\n".join(rows) + "\n", "gbk"))
    assert np.allclose(creep.t, t, atol=1e-9)
    assert np.allclose(creep.y, (1 - np.exp(-t)) * 1e-6, rtol=1e-5, atol=1e-12)


def test_western_accents_are_no_gbk(tmp_path):
    """Must not take: 'örüb' (0xF6 0x72 0xFC 0x62: two GBK characters, no Shift-JIS
    kanji) is cp1252."""
    rows = ["Hörübung Weg (µm);Kraft (nN)"] + [f"{a:.3f};{b:.3f}" for a, b in
                                                     zip(*curve_arrays())]
    path = write_file(tmp_path, "fr.csv", "\r\n".join(rows) + "\r\n", encoding="cp1252")
    curve = afmid.read_force_curve(path, spring_constant=0.1)
    assert any("cp1252" in w for w in curve.meta["warnings"])
    assert curve.approach.z.max() == pytest.approx(1e-3, rel=1e-3)   # 1000 µm


# ----------------------------------------------------------------- 'target' command
def _creep_rows(names: str, sep: str = ",", extra: int = 0) -> str:
    """A step of 2 (command) and its creep, then ``extra`` columns of zeros."""
    t = np.linspace(0.0, 1.0, 60)
    rows = [names] + [sep.join([f"{v:.6g}" for v in (a, 2.0, 2.0 * (1 - np.exp(-a / 0.2)))]
                               + ["0"] * extra) for a in t]
    return "\n".join(rows) + "\n"


@pytest.mark.parametrize("names, sep, extra", [
    ("Time (s),Target (um),Position (um)", ",", 0),
    ("t [s]\ttarget [nm]\tposition [nm]\tstatus", "\t", 1),
])
def test_target_beside_position_is_the_command(tmp_path, names, sep, extra):
    creep = afmid.read_creep(write_file(tmp_path, "pi.csv", _creep_rows(names, sep, extra)))
    scale = 1e-9 if "nm" in names else 1e-6
    assert creep.meta["columns"]["u"]["column"].lower().startswith("target")
    assert np.allclose(creep.u, 2.0 * scale, rtol=1e-12)


@pytest.mark.parametrize("name", ["target temperature (K)", "Target (degC)",
                                  "target force (nN)"])
def test_target_of_another_kind_is_no_command(tmp_path, name):
    """Must not take: a target in a unit no command has (a temperature, a force)."""
    path = write_file(tmp_path, "t.csv", _creep_rows(f"time (s),{name},position (um)"))
    with pytest.raises(DataError, match="which column is the u"):
        afmid.read_creep(path)


# ----------------------------------------------------------------- legend lines
@pytest.mark.parametrize("legend, sep", [
    ("Columns: Z_Ext, Defl_Ext, Z_Ret, Defl_Ret\nUnits: nm, nm, nm, nm", "\t"),
    ("Column names: Z_Ext;Defl_Ext;Z_Ret;Defl_Ret\nColumn units: nm;nm;nm;nm", ";"),
])
def test_legend_lines_name_a_table_without_names(tmp_path, legend, sep):
    z, d = curve_arrays(40)
    rows = [sep.join(f"{v:.6g}" for v in (a, b, 1000 - a, e)) for a, b, e in zip(z, d, d[::-1])]
    text = "Force curve\n" + legend + "\nSpringConstant: 0.2\n\n" + "\n".join(rows) + "\n"
    curve = afmid.read_force_curve(write_file(tmp_path, "lg.txt", text))
    assert np.allclose(curve.approach.z, z * 1e-9, rtol=1e-6, atol=1e-15)
    assert np.allclose(curve.retract.deflection, d[::-1] * 1e-9, rtol=1e-5, atol=1e-15)
    assert "legend lines" in curve.meta["format"]


def test_legend_of_other_width_names_nothing(tmp_path):
    """Must not take: a legend of three names over four columns stays unread (the file
    is refused as unnamed, never named by a guess)."""
    z, d = curve_arrays(40)
    rows = [f"{a:.6g}\t{b:.6g}\t{a:.6g}\t{b:.6g}" for a, b in zip(z, d)]
    text = "Columns: Z_Ext, Defl_Ext, Z_Ret\n\n" + "\n".join(rows) + "\n"
    with pytest.raises(DataError, match="unnamed"):
        afmid.read_force_curve(write_file(tmp_path, "bad.txt", text), spring_constant=0.1)


@pytest.mark.parametrize("legend, names", [
    ("Channel 1: Voltage [V]\nChannel 2: Position [um]", "Time (s),CH1,CH2"),
    ("CH1 = Piezo command (V)\nCH2 = Sensor displacement (nm)\nCH3 = Trigger", "t (s);CH1;CH2"),
])
def test_channel_legend_names_generic_channels(tmp_path, legend, names):
    sep = ";" if ";" in names else ","
    body = _creep_rows(names, sep)
    creep = afmid.read_creep(write_file(tmp_path, "ch.txt", legend + "\n\n" + body))
    scale = 1e-9 if "nm" in legend else 1e-6
    assert np.allclose(creep.u, 2.0, rtol=1e-12)
    t = np.linspace(0.0, 1.0, 60)
    assert np.allclose(creep.y, 2.0 * (1 - np.exp(-t / 0.2)) * scale, rtol=1e-5, atol=1e-15)


def test_channel_legend_missing_a_channel_names_none(tmp_path):
    """Must not take: a legend that leaves a generic column out names none of them."""
    text = "Channel 1: Voltage [V]\n\n" + _creep_rows("t (s),CH1,CH2")
    with pytest.raises(DataError):
        afmid.read_creep(write_file(tmp_path, "half.txt", text))


def test_force_blocks_of_a_jittering_z_that_sweeps_again_are_repeats(tmp_path):
    """A measured z with noise is not strictly one way, but each block sweeps it again
    from the start: repeats, never one curve three times as long."""
    rng = np.random.default_rng(3)
    z, d = curve_arrays(50)
    lines = []
    for k in range(3):
        zn = z + rng.normal(0, 8.0, z.size)       # steps of 20 nm, jitter of 8 nm
        lines += ["", "Height_Sensor (nm),Defl (nm)"] + [f"{a:.4f},{b:.4f}"
                                                        for a, b in zip(zn, d)]
    curve = afmid.read_force_curve(write_file(tmp_path, "jz.csv", "\n".join(lines) + "\n"),
                                   spring_constant=0.1)
    assert any("repeated records" in w for w in curve.meta["warnings"])
    n = curve.approach.z.size + (curve.retract.z.size if curve.retract is not None else 0)
    assert n == 50


def test_force_blocks_of_a_jittering_z_that_goes_on_are_joined(tmp_path):
    """Must not take: a jittering z that goes on block after block is one sweep."""
    rng = np.random.default_rng(4)
    z, d = curve_arrays(150)
    zn = z + rng.normal(0, 2.0, z.size)
    rows = [f"{a:.4f},{b:.4f}" for a, b in zip(zn, d)]
    lines = []
    for k in range(3):
        lines += ["", "Height_Sensor (nm),Defl (nm)"] + rows[50 * k:50 * (k + 1)]
    curve = afmid.read_force_curve(write_file(tmp_path, "jg.csv", "\n".join(lines) + "\n"),
                                   spring_constant=0.1)
    assert not any("repeated records" in w for w in curve.meta["warnings"])
    n = curve.approach.z.size + (curve.retract.z.size if curve.retract is not None else 0)
    assert n == 150
