"""Importer behaviour on every layout the foundation issue lists, on small files."""

import numpy as np
import pytest

import afmid
from afmid import DataError

F = np.array([10.0, 20.0, 50.0, 100.0, 200.0, 500.0, 1000.0])
H = (1.0 + 0.5j) / (1 + 1j * F / 300.0)


def frf_lines(sep=",", decimal=".", header="freq (Hz){s}real{s}imag"):
    rows = [header.format(s=sep)]
    for f, h in zip(F, H):
        cells = [repr(float(f)), repr(float(h.real)), repr(float(h.imag))]
        rows.append(sep.join(c.replace(".", decimal) for c in cells))
    return "\n".join(rows) + "\n"


@pytest.mark.parametrize("sep, decimal", [(",", "."), ("\t", "."), (";", "."), (";", ","),
                                          ("\t", ","), ("   ", "."), (" ", ",")])
def test_delimiters_and_decimal_commas(write, sep, decimal):
    frf = afmid.read_frf(write("h.txt", frf_lines(sep, decimal)))
    np.testing.assert_allclose(frf.freq, F)
    np.testing.assert_allclose(frf.response, H, rtol=1e-14)


@pytest.mark.parametrize("encoding", ["utf-8", "utf-8-sig", "latin-1"])
def test_encodings_and_micro_sign(write, encoding):
    text = "# spring constant: 0.1 N/m\nZ (µm),Deflection (nm)\n" + "".join(
        f"{z},{d}\n" for z, d in zip(np.linspace(0, 1, 20), np.linspace(0, 5, 20)))
    curve = afmid.read_force_curve(write("c.csv", text, encoding))
    np.testing.assert_allclose(curve.approach.z, np.linspace(0, 1e-6, 20))
    np.testing.assert_allclose(curve.approach.deflection, np.linspace(0, 5e-9, 20))


def test_micro_written_as_u(write):
    text = "t (s),u (V),y (um)\n" + "".join(f"{i},{1.0},{0.5 + i}\n" for i in range(8))
    trace = afmid.read_creep(write("c.csv", text))
    np.testing.assert_allclose(trace.y, (0.5 + np.arange(8)) * 1e-6)


ZS = np.linspace(0.0, 200.0, 30)            # nm


def _curve_text(meta_lines, defl_header="Deflection (V)"):
    rows = "".join(f"{z}\t{0.01 * z}\n" for z in ZS)
    return "\n".join(meta_lines) + f"\nHeight (nm)\t{defl_header}\n" + rows


@pytest.mark.parametrize("meta, k, invols", [
    (["# spring constant: 45 mN/m", "# sensitivity: 52 nm/V"], 0.045, 52e-9),
    (["# springConstant: 0.2", "# invOLS: 4.1e-8"], 0.2, 4.1e-8),
    (["springConstant;0.3;N/m", "deflection sensitivity;60;nm/V"], 0.3, 60e-9),
    (["k,0.4", "InvOLS,70"], 0.4, 70e-9),
    (["k (N/m)\t0.5", "Deflection Sens (nm/V)\t80"], 0.5, 80e-9),
    (["# k: 0.6 [N/m]", "# defl sens: 0.09 [um/V]"], 0.6, 90e-9),
    (["% Spring Constant = 600 pN/nm", "// Deflection Sensitivity = 0.05 µm/V"], 0.6, 50e-9),
])
def test_metadata_spellings_and_units(write, meta, k, invols):
    curve = afmid.read_force_curve(write("c.tsv", _curve_text(meta)))
    assert curve.spring_constant == pytest.approx(k)
    assert curve.invols == pytest.approx(invols)


@pytest.mark.parametrize("line, kelvin", [("# temperature: 25 °C", 298.15),
                                          ("temperature;300;K", 300.0),
                                          ("# settings.temperature: 22.5 ℃", 295.65)])
def test_temperature_metadata(write, line, kelvin):
    text = f"{line}\nfrequency (kHz)\tPSD (V^2/Hz)\n" + "".join(
        f"{f}\t{1e-9}\n" for f in range(1, 10))
    spec = afmid.read_thermal(write("t.txt", text))
    assert spec.meta["temperature"] == pytest.approx(kelvin)
    np.testing.assert_allclose(spec.freq, np.arange(1, 10) * 1e3)


def test_sample_rate_metadata(write):
    text = "# sample rate: 2 kHz\ntime (ms),command (V),sensor (nm)\n" + "".join(
        f"{i},1.0,{i}\n" for i in range(10))
    trace = afmid.read_creep(write("c.csv", text))
    assert trace.meta["sample_rate"] == 2000.0
    np.testing.assert_allclose(trace.t, np.arange(10) * 1e-3)


def test_metadata_between_data_blocks_and_header_kept(write):
    text = ("# Instrument: MyAFM 3000\n# segment: extend\n# columns: height vDeflection\n"
            "# units: m V\n" + "".join(f"{-z * 1e-9} {z / 100}\n" for z in ZS) +
            "# segment: retract\n# spring constant: 0.05 N/m\n# columns: height vDeflection\n"
            "# units: m V\n" + "".join(f"{-z * 1e-9} {z / 100}\n" for z in ZS[::-1]))
    curve = afmid.read_force_curve(write("jpk.txt", text), invols=50e-9)
    assert curve.spring_constant == 0.05
    assert curve.meta["header"]["Instrument"] == "MyAFM 3000"
    # JPK 'height' falls on approach: turned into extension
    assert np.all(np.diff(curve.approach.z) > 0) and np.all(np.diff(curve.retract.z) < 0)
    np.testing.assert_allclose(curve.approach.z, ZS * 1e-9)
    np.testing.assert_allclose(curve.retract.deflection, ZS[::-1] / 100 * 50e-9)
    assert "extension" in curve.meta["z_convention"]


@pytest.mark.parametrize("header, scale", [("Z [nm]", 1e-9), ("Z (µm)", 1e-6), ("Z (m)", 1.0),
                                           ("z [um]", 1e-6)])
def test_units_in_brackets_and_parentheses(write, header, scale):
    text = f"{header},Force [nN]\n" + "".join(f"{z},{z / 10}\n" for z in ZS)
    curve = afmid.read_force_curve(write("c.csv", text), spring_constant=0.1)
    np.testing.assert_allclose(curve.approach.z, ZS * scale)
    np.testing.assert_allclose(curve.approach.force, ZS / 10 * 1e-9)
    np.testing.assert_allclose(curve.approach.deflection, ZS / 10 * 1e-9 / 0.1)


@pytest.mark.parametrize("header, unit_scale", [("Deflection (mV)", 1e-3),
                                                ("Deflection (V)", 1.0)])
def test_deflection_in_volts(write, header, unit_scale):
    text = f"Z (nm),{header}\n" + "".join(f"{z},{z}\n" for z in ZS)
    curve = afmid.read_force_curve(write("c.csv", text), invols=20e-9, spring_constant=0.1)
    assert curve.approach.signal_unit == "V"
    np.testing.assert_allclose(curve.approach.deflection, ZS * unit_scale * 20e-9)


@pytest.mark.parametrize("header, scale", [("Force (pN)", 1e-12), ("Load (N)", 1.0)])
def test_force_units(write, header, scale):
    text = f"Piezo (nm),{header}\n" + "".join(f"{z},{z}\n" for z in ZS)
    curve = afmid.read_force_curve(write("c.csv", text))
    np.testing.assert_allclose(curve.approach.force, ZS * scale)


@pytest.mark.parametrize("fcol, fscale", [("freq (Hz)", 1.0), ("f [kHz]", 1e3),
                                          ("omega (rad/s)", 1 / (2 * np.pi))])
def test_frequency_units(write, fcol, fscale):
    text = f"{fcol},re,im\n" + "".join(f"{f},{h.real},{h.imag}\n" for f, h in zip(F, H))
    frf = afmid.read_frf(write("h.csv", text))
    np.testing.assert_allclose(frf.freq, F * fscale)


def test_magnitude_db_and_phase_degrees_wrapped(write):
    h = np.exp(-1j * np.linspace(0, 3 * np.pi, len(F))) * np.linspace(0.1, 10, len(F))
    text = "Frequency (Hz);Magnitude (dB);Phase (deg)\n" + "".join(
        f"{f};{float(20 * np.log10(abs(x)))!r};{float(np.degrees(np.angle(x)))!r}\n" for f, x in zip(F, h))
    frf = afmid.read_frf(write("h.csv", text))
    np.testing.assert_allclose(frf.response, h, rtol=1e-12)
    np.testing.assert_allclose(frf.phase, -np.linspace(0, 3 * np.pi, len(F)), atol=1e-9)


def test_linear_gain_and_unwrapped_phase_radians(write):
    phase = -np.linspace(0, 5, len(F))
    text = "freq,gain,phase (rad)\n" + "".join(f"{f},2.0,{float(p)!r}\n" for f, p in zip(F, phase))
    frf = afmid.read_frf(write("h.csv", text), units={"freq": "Hz"})
    np.testing.assert_allclose(frf.response, 2.0 * np.exp(1j * phase), rtol=1e-12)


def test_phase_unit_guessed_from_range_is_reported(write):
    text = "f (Hz),mag,phase\n" + "".join(f"{f},1.0,{-30.0 * i}\n" for i, f in enumerate(F))
    frf = afmid.read_frf(write("h.csv", text))
    np.testing.assert_allclose(np.angle(frf.response[1]), np.radians(-30))
    assert any("deg" in w for w in frf.meta["warnings"])


def test_frf_with_units_in_response_and_coherence(write):
    text = "f (Hz),Amplitude (nm/V),Phase (deg),Coherence\n" + "".join(
        f"{f},{5.0},{-10.0},{0.99}\n" for f in F)
    frf = afmid.read_frf(write("h.csv", text))
    np.testing.assert_allclose(np.abs(frf.response), 5e-9)
    assert frf.meta["response_unit"] == "m/V"
    np.testing.assert_allclose(frf.coherence, 0.99)


def test_descending_sweep_is_reversed_and_said(write):
    text = "f (Hz),re,im\n" + "".join(f"{f},{f},0\n" for f in F[::-1])
    frf = afmid.read_frf(write("h.csv", text))
    np.testing.assert_allclose(frf.freq, F)
    assert any("descending" in w for w in frf.meta["warnings"])


@pytest.mark.parametrize("header, scale, unit", [
    ("PSD (V^2/Hz)", 1.0, "V^2/Hz"), ("PSD (V²/Hz)", 1.0, "V^2/Hz"),
    ("PSD (nm^2/Hz)", 1e-18, "m^2/Hz"), ("ASD (V/sqrt(Hz))", -1.0, "V^2/Hz"),
    ("noise [µV/√Hz]", -1e-6, "V^2/Hz"), ("Amplitude spectral density (fm/sqrt(Hz))", -1e-15,
                                           "m^2/Hz")])
def test_thermal_psd_units_and_amplitude_densities(write, header, scale, unit):
    """scale < 0 marks an amplitude density with |scale| as its SI factor."""
    vals = np.linspace(1.0, 3.0, 12)
    text = f"Frequency (Hz)\t{header}\n" + "".join(f"{f}\t{v}\n" for f, v in
                                                   zip(range(100, 1300, 100), vals))
    spec = afmid.read_thermal(write("t.txt", text))
    assert spec.unit == unit
    expected = (vals * -scale) ** 2 if scale < 0 else vals * scale
    np.testing.assert_allclose(spec.psd, expected)


@pytest.mark.parametrize("names", [("time", "command", "sensor"), ("t", "input", "displacement"),
                                   ("Time", "Drive", "Position"), ("t", "voltage", "height")])
def test_creep_synonyms(write, names):
    t, u, y = names
    text = f"{t} (s),{u} (V),{y} (nm)\n" + "".join(f"{i},{2.0},{100 + i}\n" for i in range(10))
    trace = afmid.read_creep(write("c.csv", text))
    np.testing.assert_allclose(trace.u, 2.0)
    np.testing.assert_allclose(trace.y, (100 + np.arange(10)) * 1e-9)


def test_creep_columns_recognised_by_unit_alone(write):
    text = "a (ms),b (mV),c (µm)\n" + "".join(f"{i},{5},{i}\n" for i in range(10))
    trace = afmid.read_creep(write("c.csv", text))
    np.testing.assert_allclose(trace.t, np.arange(10) * 1e-3)
    np.testing.assert_allclose(trace.u, 5e-3)


def test_columns_from_comment_lines(write):
    text = "# columns: time command sensor\n# units: s V nm\n" + "".join(
        f"{i} {1.5} {i * 2}\n" for i in range(10))
    trace = afmid.read_creep(write("c.txt", text))
    np.testing.assert_allclose(trace.y, np.arange(10) * 2e-9)
    assert trace.meta["columns"]["y"]["column"] == "sensor (nm)"


def test_units_row_under_header(write):
    text = "time,command,sensor\ns,V,um\n" + "".join(f"{i},1,{i}\n" for i in range(10))
    trace = afmid.read_creep(write("c.csv", text))
    np.testing.assert_allclose(trace.y, np.arange(10) * 1e-6)


def test_segments_from_column(write):
    text = "segment,z (nm),defl (nm)\n" + "".join(f"0,{z},{z / 10}\n" for z in ZS) + "".join(
        f"1,{z},{z / 10}\n" for z in ZS[::-1])
    curve = afmid.read_force_curve(write("c.csv", text))
    assert len(curve.approach) == len(curve.retract) == len(ZS)
    np.testing.assert_allclose(curve.retract.z, ZS[::-1] * 1e-9)


def test_segments_from_prefixes(write):
    text = "Extend Z (nm),Extend Deflection (nm),Retract Z (nm),Retract Deflection (nm)\n" + \
        "".join(f"{z},{z / 10},{200 - z},{(200 - z) / 5}\n" for z in ZS)
    curve = afmid.read_force_curve(write("c.csv", text))
    np.testing.assert_allclose(curve.retract.deflection, (200 - ZS) / 5 * 1e-9)


def test_segments_from_turning_point_keep_every_row(write):
    z = np.concatenate([ZS, ZS[-2::-1]])
    text = "z (nm),deflection (nm)\n" + "".join(f"{v},{v / 10}\n" for v in z)
    curve = afmid.read_force_curve(write("c.csv", text))
    assert len(curve.approach) + len(curve.retract) == len(z)
    assert curve.approach.z[-1] == pytest.approx(200e-9)
    assert any("turning point" in w for w in curve.meta["warnings"])


def test_height_falling_on_approach_becomes_extension(write):
    height = 500.0 - ZS
    text = "height (nm),vDeflection (V)\n" + "".join(f"{h},{0.1}\n" for h in height)
    curve = afmid.read_force_curve(write("c.csv", text))
    assert curve.retract is None
    np.testing.assert_allclose(curve.approach.z, -height * 1e-9)


def test_invols_override_recalibrates_metres_from_header(write):
    text = "# sensitivity: 50 nm/V\n# spring constant: 0.1 N/m\nz (nm),deflection (nm)\n" + \
        "".join(f"{z},{z / 10}\n" for z in ZS)
    old = afmid.read_force_curve(write("c.csv", text))
    new = afmid.read_force_curve(write("c.csv", text), invols=55e-9)
    np.testing.assert_allclose(new.approach.deflection, old.approach.deflection * 1.1)
    assert new.meta["invols_file"] == pytest.approx(50e-9) and new.invols == 55e-9


def test_overrides_win_over_detection(write):
    text = "a,b,c\n" + "".join(f"{i},{i * 2},{i * 3}\n" for i in range(10))
    trace = afmid.read_creep(write("c.csv", text), columns={"t": "a", "u": 2, "y": "b"},
                             units={"t": "ms", "u": "V", "y": "nm"})
    np.testing.assert_allclose(trace.t, np.arange(10) * 1e-3)
    np.testing.assert_allclose(trace.u, np.arange(10) * 3.0)
    np.testing.assert_allclose(trace.y, np.arange(10) * 2e-9)
    listed = afmid.read_creep(write("d.csv", text), columns=["t", "y", "u"],
                              units={"t": "s", "y": "m", "u": "V"})
    np.testing.assert_allclose(listed.u, np.arange(10) * 3.0)


def test_unnamed_columns_error_says_how_to_pass_columns(write):
    text = "".join(f"{i}\t{i * 2}\t{i * 3}\n" for i in range(10))
    with pytest.raises(DataError, match=r"columns=") as err:
        afmid.read_force_curve(write("n.txt", text))
    assert "n.txt" in str(err.value) and "3 columns" in str(err.value)


def test_ambiguous_file_lists_columns_found(write):
    text = "alpha (m),beta (m)\n" + "".join(f"{i},{i}\n" for i in range(10))
    with pytest.raises(DataError) as err:
        afmid.read_force_curve(write("amb.csv", text))
    assert "'alpha (m)'" in str(err.value) and "columns=" in str(err.value)


def test_read_force_curves_many_and_index(write):
    text = "z (nm),deflection (nm)\n" + "".join(f"{z},{z}\n" for z in ZS)
    path = write("c.csv", text)
    assert len(afmid.read_force_curves(path)) == 1
    with pytest.raises(DataError, match="out of range"):
        afmid.read_force_curve(path, index=3)


def test_one_header_for_several_segment_blocks(write):
    text = ("z (nm),deflection (V)\n# segment: extend\n" + "".join(f"{z},{z / 100}\n" for z in ZS)
            + "# segment: retract\n" + "".join(f"{z},{z / 100}\n" for z in ZS[::-1]))
    curve = afmid.read_force_curve(write("c.csv", text), invols=10e-9)
    np.testing.assert_allclose(curve.retract.z, ZS[::-1] * 1e-9)
    np.testing.assert_allclose(curve.approach.deflection, ZS / 100 * 10e-9)


def test_fortran_style_power_in_units(write):
    text = "f (Hz),PSD (V**2/Hz)\n" + "".join(f"{f},{2.0}\n" for f in range(1, 9))
    spec = afmid.read_thermal(write("t.csv", text))
    assert spec.unit == "V^2/Hz"


def test_explicit_columns_comment_wins_over_key_value_line(write):
    text = "Scan rate (Hz);0.5\n# columns: t u y\n# units: s V nm\n" + "".join(
        f"{i} 1.0 {i}\n" for i in range(8))
    trace = afmid.read_creep(write("c.txt", text))
    assert trace.meta["columns"]["u"]["column"] == "u (V)"
    assert trace.meta["header"]["Scan rate (Hz)"] == "0.5"


def test_long_table_without_final_newline_keeps_last_row_once(tmp_path):
    # runs of >= 50 rows go through the C parser; the last line has no newline
    rows = "\n".join(f"{f:.6g},{1.0 / f:.6g},0" for f in range(1, 81))
    path = tmp_path / "no_newline.csv"
    path.write_text("frequency (Hz),real,imag\n" + rows)
    frf = afmid.read_frf(path)
    assert len(frf) == 80 and frf.freq[-1] == 80.0
