"""Unit spellings of afmid.units (issue 14): temperatures with their offset, and
negative and fractional exponents by one rule (``^-n``, ``-n`` glued, superscripts)."""

import math

import numpy as np
import pytest

import afmid
from afmid.units import UnitError, parse_unit, try_parse_unit

CELSIUS = ["deg C", "degC", "°C", "℃", "ºC", "°c", "degrees C", "deg. C", "degree Celsius",
           "Celsius", "C"]
FAHRENHEIT = ["degF", "°F", "deg F", "℉", "degrees Fahrenheit"]


@pytest.mark.parametrize("text", CELSIUS)
def test_celsius_spellings_are_kelvin_with_the_offset(text):
    unit = parse_unit(text)
    assert unit.quantity == "temperature"
    assert float(unit.to_si(23.0)) == pytest.approx(296.15, abs=1e-12)
    assert float(unit.to_si(0.0)) == pytest.approx(273.15, abs=1e-12)


@pytest.mark.parametrize("text", FAHRENHEIT)
def test_fahrenheit_spellings(text):
    unit = parse_unit(text)
    assert unit.quantity == "temperature"
    np.testing.assert_allclose(unit.to_si([32.0, 212.0, -40.0]), [273.15, 373.15, 233.15],
                               atol=1e-9)


@pytest.mark.parametrize("text", ["K", "°K", "kelvin"])
def test_kelvin_has_no_offset(text):
    assert float(parse_unit(text).to_si(300.0)) == pytest.approx(300.0)


@pytest.mark.parametrize("text", ["mdegC", "kdegF", "degC^2", "°C/s", "N/°C", "deg C m",
                                  "degF-1", "°C²"])
def test_an_offset_unit_is_never_multiplicative(text):
    # a prefix, power or product of °C would scale the offset as if it were a factor
    with pytest.raises(UnitError):
        parse_unit(text)


@pytest.mark.parametrize("text", ["deg", "°", "degree", "deg/s", "mdeg"])
def test_degrees_of_angle_stay_angles(text):
    assert parse_unit(text).dims[6] == 1           # radians' exponent


STIFFNESS = ["N/m", "N m-1", "N·m⁻¹", "N m^-1", "N⋅m⁻¹", "N*m^-1", "N m**-1", "N m^(-1)",
             "mN m-1", "pN nm^-1"]


@pytest.mark.parametrize("text", STIFFNESS)
def test_stiffness_spellings(text):
    unit = parse_unit(text)
    assert unit.quantity == "stiffness"
    expected = {"mN m-1": 1e-3, "pN nm^-1": 1e-3}.get(text, 1.0)
    assert unit.scale == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize("text, scale, dims", [
    ("m s-1", 1.0, (1, -1, 0, 0, 0, 0, 0)),
    ("m s⁻¹", 1.0, (1, -1, 0, 0, 0, 0, 0)),
    ("m s^-1", 1.0, (1, -1, 0, 0, 0, 0, 0)),
    ("um s-1", 1e-6, (1, -1, 0, 0, 0, 0, 0)),
    ("m² s⁻²", 1.0, (2, -2, 0, 0, 0, 0, 0)),
    ("m·s⁻²", 1.0, (1, -2, 0, 0, 0, 0, 0)),
    ("s-1", 1.0, (0, -1, 0, 0, 0, 0, 0)),
    ("Hz-1", 1.0, (0, 1, 0, 0, 0, 0, 0)),
    ("V^2 Hz^-1", 1.0, (0, 1, 2, 0, 0, 0, 0)),
    ("V2 Hz-1".replace("V2", "V^2"), 1.0, (0, 1, 2, 0, 0, 0, 0)),
    ("V Hz-1/2", 1.0, (0, 0.5, 1, 0, 0, 0, 0)),
    ("V Hz^-1/2", 1.0, (0, 0.5, 1, 0, 0, 0, 0)),
    ("V Hz^(-1/2)", 1.0, (0, 0.5, 1, 0, 0, 0, 0)),
    ("fm Hz⁻¹ᐟ²".replace("ᐟ", "/"), 1e-15, (1, 0.5, 0, 0, 0, 0, 0)),
    ("m Hz-0.5", 1.0, (1, 0.5, 0, 0, 0, 0, 0)),
    ("nm^2 Hz^-1", 1e-18, (2, 1, 0, 0, 0, 0, 0)),
    ("m³", 1.0, (3, 0, 0, 0, 0, 0, 0)),
    ("m⁴", 1.0, (4, 0, 0, 0, 0, 0, 0)),
    ("rad s-1", 1.0, (0, -1, 0, 0, 0, 0, 1)),
])
def test_exponents_by_one_rule(text, scale, dims):
    unit = parse_unit(text)
    assert unit.scale == pytest.approx(scale, rel=1e-12)
    assert unit.dims == dims


@pytest.mark.parametrize("text", ["V^2/Hz", "V²/Hz", "nm/V", "kHz", "m/sqrt(Hz)", "fm/√Hz",
                                  "N/m", "mN/m", "rad/s", "a.u.", "dB", "%"])
def test_spellings_that_read_before_read_the_same(text):
    # the exponent rules add spellings; these were read the same way before them
    unit = parse_unit(text)
    reference = {"V^2/Hz": (1.0, (0, 1, 2, 0, 0, 0, 0)), "V²/Hz": (1.0, (0, 1, 2, 0, 0, 0, 0)),
                 "nm/V": (1e-9, (1, 0, -1, 0, 0, 0, 0)), "kHz": (1e3, (0, -1, 0, 0, 0, 0, 0)),
                 "m/sqrt(Hz)": (1.0, (1, 0.5, 0, 0, 0, 0, 0)),
                 "fm/√Hz": (1e-15, (1, 0.5, 0, 0, 0, 0, 0)),
                 "N/m": (1.0, (-1, 0, 0, 1, 0, 0, 0)), "mN/m": (1e-3, (-1, 0, 0, 1, 0, 0, 0)),
                 "rad/s": (1.0, (0, -1, 0, 0, 0, 0, 1)), "a.u.": (1.0, (0,) * 7),
                 "dB": (1.0, (0,) * 7), "%": (0.01, (0,) * 7)}[text]
    assert unit.scale == pytest.approx(reference[0], rel=1e-12)
    assert unit.dims == reference[1]


@pytest.mark.parametrize("text", ["m^1/0", "Hz-1/0", "V2", "A1", "CH-1", "Defl-2", "m--1"])
def test_what_is_no_unit_stays_no_unit(text):
    # a channel name with a digit ('A1', 'V2') is not a power: only '^n', a glued '-n'
    # and superscripts are
    assert try_parse_unit(text) is None


@pytest.mark.parametrize("line, kelvin", [
    ("# temperature: 23 °C", 296.15), ("# temperature: 23 deg C", 296.15),
    ("# temperature: 23 degC", 296.15), ("# temperature: 23 ℃", 296.15),
    ("# temperature (°C): 23", 296.15), ("# temperature: 73.4 °F", 296.15),
    ("# temperature: 296.15 K", 296.15),
])
def test_the_temperature_key_takes_the_offset(tmp_path, line, kelvin):
    f = np.linspace(1e3, 1e5, 40)
    rows = "".join(f"{a:.9g}\t{1e-12 / (1 + (a / 3e4) ** 2):.9g}\n" for a in f)
    path = tmp_path / "t.txt"
    path.write_text(f"{line}\nFrequency (Hz)\tPSD (V^2/Hz)\n{rows}", encoding="utf-8")
    meta = afmid.read_thermal(path).meta
    assert meta["temperature"] == pytest.approx(kelvin, abs=1e-9)
    assert not math.isclose(meta["temperature"], 23.0)
