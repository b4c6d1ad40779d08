"""Header constants (spring constant, InvOLS, temperature) in each family's own spelling
(issue 14: "Vendor header constants" and "Never silent").

Two tables.  SPELLINGS: one header line as a family writes it, parsed as the text
readers parse a header line, and what afmid must make of it: the constant in SI, or a
warning naming the line's key (never None silently), or, for an item that is not that
constant (NanoScope's piezo 'Zsens', 'T = 10 s'), not taken.  FAMILY_FILES: a file of
the corpus with its constant lines written in another spelling of the same family,
read end to end without overrides.
"""

import re

import pytest

import afmid
from afmid.io.metadata import BY_UNIT, normalise_key, recognise, unit_kind
from afmid.io.metalines import parse_meta_line

from conftest import ROOT

K0 = 273.15          # 0 °C in K
WARN = "warn"        # a warning names the key; the constant is not taken
NOT = "not"          # the item is not that constant: not taken (a warning may say so)

# (family, header line without its comment mark, constant, its SI value or WARN/NOT).
# Spellings are those of the corpus writers (scripts/make_layouts*.py, which cite each
# vendor's manual or a public reader's test files) and of issue 14's list.
SPELLINGS = [
    # Bruker NanoScope: backslash headers, a value parameter 'V value unit'
    ("NanoScope", r"\Spring Constant: 0.12", "spring_constant", 0.12),
    ("NanoScope", r"\Spring constant: 0.26017", "spring_constant", 0.26017),
    ("NanoScope", r"\@Sens. DeflSens: V 25.3 nm/V", "invols", 25.3e-9),
    ("NanoScope", r"\@Sens. DeflSens: V 0.0253 um/V", "invols", 25.3e-9),
    ("NanoScope", r"\@Sens. DeflSens: V 2.53e-08 m/V", "invols", 25.3e-9),
    ("NanoScope", r"\@Sens. DeflSens: V 27.39000 ", "invols", 27.39e-9),  # nm/V, warned
    ("NanoScope 5", r"\@Sens. Deflection: V 53.9259 nm/V", "invols", 53.9259e-9),
    ("NanoScope", r"\@Sens. Zsens: V 21.65440 nm/V", "invols", NOT),   # the piezo's
    ("NanoScope", r"\@Sens. TM Deflection: V 30.00000 nm/V", "invols", NOT),
    ("NanoScope", r"\@4:Z scale: V [Sens. DeflSens] (0.0003 V/LSB) 1.5 V", "invols", NOT),
    ("NanoScope", r"\Temperature: 26.12 C", "temperature", 26.12 + K0),
    ("NanoScope 5", r"\Thermal temperature: 22.74 C", "temperature", 22.74 + K0),
    # JPK text exports (SI without units) and thermal noise files
    ("JPK", "springConstant: 0.061000000000000006", "spring_constant", 0.061),
    ("JPK", "sensitivity: 6.086E-8", "invols", 6.086e-8),
    ("JPK tnd", "spring constant: 1214.3922 mN/m", "spring_constant", 1.2143922),
    ("JPK tnd", "sensitivity: 58.8386 nm/V", "invols", 58.8386e-9),
    ("JPK tnd", "settings.temperature: 24.43 ℃", "temperature", 24.43 + K0),
    ("JPK tnd", "settings.temperature: 299.092 K", "temperature", 299.092),
    # Park XEI / SmartScan
    ("Park", "Spring Constant (N/m)\t0.4214", "spring_constant", 0.4214),
    ("Park", "Deflection Sensitivity (nm/V)\t39.8337", "invols", 39.8337e-9),
    ("Park", "Force Constant : 0.30728 N/m", "spring_constant", 0.30728),
    ("Park", '"Deflection Sensitivity","69.9797","nm/V"', "invols", 69.9797e-9),
    # WSxM: indented 'key: value unit' items in a [section]
    ("WSxM", "    Spring constant: 0.1 N/m", "spring_constant", 0.1),
    ("WSxM", "    Sensitivity: 25 nm/V", "invols", 25e-9),
    # Asylum Research (Igor notes, text saves): SI without units, temperature in °C
    ("Asylum", "SpringConstant: 0.29148482", "spring_constant", 0.29148482),
    ("Asylum", "InvOLS: 2.1967443e-08", "invols", 2.1967443e-08),
    ("Asylum", "DeflInvOLS: 2.1967443e-08", "invols", 2.1967443e-08),
    ("Asylum", "AmpInvOLS: 1e-07", "invols", WARN),     # the amplitude's, not taken
    ("Asylum", "ThermalTemperature: 21.637", "temperature", 21.637 + K0),
    # LabVIEW headers: key<TAB>value<TAB>unit, or the unit in the key
    ("LabVIEW", "Spring constant\t0.1\tN/m", "spring_constant", 0.1),
    ("LabVIEW", "InvOLS (nm/V)\t48.2", "invols", 48.2e-9),
    ("LabVIEW", "Temperature (K)\t296.4", "temperature", 296.4),
    # AFM Workshop: the unit after a comma in the key; a gain in mV/nm is 1/InvOLS
    ("AFM Workshop", "Force Constant, nN/nm:\t0.524383", "spring_constant", 0.524383),
    ("AFM Workshop", "Light Lever Gain, mV/nm:\t11.592945", "invols", 1e-9 / 11.592945e-3),
    # NT-MDT: the unit after a comma; Nova's DFL sensitivity in nm/nA is no m/V
    ("NT-MDT", "Spring constant, N/m: 0.11", "spring_constant", 0.11),
    ("NT-MDT", "DFL sensitivity: 20 nm/nA", "invols", WARN),
    # Nanosurf (text exports, .nid items)
    ("Nanosurf", "Spring constant: 0.16291 N/m", "spring_constant", 0.16291),
    ("Nanosurf", "Deflection sensitivity: 30.936 nm/V", "invols", 30.936e-9),
    ("Nanosurf", "Temperature: 24.06 °C", "temperature", 24.06 + K0),
    ("Nanosurf .nid", "Cantilever temperature=40 °C", "temperature", 40 + K0),
    ("Nanosurf .nid", "Spring Constant=27.13 N/m", "spring_constant", 27.13),
    # Nanonis: 'Module>Key (unit)<TAB>value'; a microscope's temperature is not taken
    ("Nanonis", "Cantilever>Spring constant (N/m)\t0.2", "spring_constant", 0.2),
    ("Nanonis", "Ext. VI 1>Microscope temperature (K)\t+04.369", "temperature", WARN),
    # spreadsheets in several locales
    ("Excel de", "Spring constant;0,092598;N/m", "spring_constant", 0.092598),
    ("Excel fr", "InvOLS;43,4539;nm/V", "invols", 43.4539e-9),
    ("Excel us", "Spring constant,0.286288,N/m", "spring_constant", 0.286288),
    # scripts (numpy savetxt / SciPy / pymeasure headers): symbols decided by the unit
    ("SciPy", "T = 296.13 K", "temperature", 296.13),
    ("SciPy", "T = 23 degC", "temperature", 23 + K0),
    ("SciPy", "T (°C) = 23", "temperature", 23 + K0),
    ("SciPy", "T = 296.13", "temperature", WARN),        # no unit: the kind unknown
    ("SciPy", "T = 10 s", "temperature", NOT),           # a time
    ("SciPy", "T = 23 deg C", "temperature", 23 + K0),
    ("SciPy", "k = 0.67395 N/m", "spring_constant", 0.67395),
    ("SciPy", "kc = 100 pN/nm", "spring_constant", 0.1),
    ("SciPy", "k = 1.380649e-23 J/K", "spring_constant", WARN),   # Boltzmann's
    ("SciPy", "InvOLS = 51.6384 nm/V", "invols", 51.6384e-9),
    ("SciPy", "s = 50 nm/V", "invols", 50e-9),
    ("SciPy", "OLS = 20 mV/nm", "invols", 50e-9),
    ("SciPy", "Sensitivity: 0.02 V/nm", "invols", 50e-9),
    ("numpy", "T_K = 296", "temperature", 296.0),
    ("numpy", "k_N_per_m = 0.1", "spring_constant", 0.1),
    ("numpy", "invols_nm_per_V = 48", "invols", 48e-9),
    ("numpy", "temperature = 294.0346 K", "temperature", 294.0346),
    ("pymeasure", "Spring constant: 0.6201235 N/m", "spring_constant", 0.6201235),
    ("script", "spring constant: 20 mN/m", "spring_constant", 0.02),
    ("script", "sens: 0.05 um/V", "invols", 50e-9),
    ("script", "Temp = 296 K", "temperature", 296.0),
    ("script", "Deflection: 0.5 V", "invols", NOT),       # a set-point
    # constant-like keys afmid does not take, with a value: warned
    ("any", "SpringConstantThermal: 0.3", "spring_constant", WARN),
    ("any", "Cantilever kN: 0.2 N/m", "spring_constant", WARN),
    ("any", "Spring constant: 0.1 V", "spring_constant", WARN),     # wrong kind
    ("any", "Optical lever gain: 20 mV/nm", "invols", 50e-9),
    ("any", "Laser deflection gain (mV/nm): 20", "invols", WARN),
]


def _read_line(line):
    return recognise(parse_meta_line(line, None, 7))


def _key(line):
    return re.split(r"[:=\t;,]", line.strip().strip('"'), maxsplit=1)[0].strip().strip('"')


def _ids(spellings):
    return [f"{family}: {line.strip()}" for family, line, _, _ in spellings]


# the spellings read as a constant
TAKEN = [s for s in SPELLINGS if s[3] not in (NOT, WARN)]


@pytest.mark.parametrize("family, line, quantity, expected", SPELLINGS,
                         ids=_ids(SPELLINGS))
def test_header_constant_is_read_or_warned(family, line, quantity, expected):
    constants, header, warnings = _read_line(line)
    assert header, "every item is kept in meta['header']"
    if expected == NOT:
        assert quantity not in constants
    elif expected == WARN:
        assert quantity not in constants
        assert any(_key(line)[:12] in w and "line 7" in w for w in warnings), warnings
    else:
        assert constants.get(quantity) == pytest.approx(expected, rel=1e-9), warnings


@pytest.mark.parametrize("family, line, quantity, expected", TAKEN, ids=_ids(TAKEN))
def test_a_value_of_the_wrong_kind_is_warned_never_taken(family, line, quantity,
                                                         expected):
    """The same spelling with a unit of another kind (A, for 'ampere') is refused with
    a warning naming the key, or, for a symbol, is another setting: never a constant."""
    constants, _, warnings = _read_line(_with_unit(line, "A"))
    assert quantity not in constants
    if normalise_key(_key(line))[0] not in BY_UNIT:
        assert any("line 7" in w for w in warnings), warnings


# a unit as the SPELLINGS write it, not inside a word ('Spring Constant' has no 'C')
_UNIT_WRITTEN = re.compile(r"(?<![A-Za-z])(nm/V|um/V|m/V|mV/nm|V/nm|N/m|mN/m|pN/nm|nN/nm|"
                           r"degC|°C|℃|K|C)(?![A-Za-z/])")


def _with_unit(line, unit):
    """The line with its unit, wherever written, replaced by ``unit``."""
    if _UNIT_WRITTEN.search(line):
        return _UNIT_WRITTEN.sub(unit, line, count=1)
    if "_" in _key(line):
        return line.split("_")[0] + "_" + unit + " = " + line.split("=")[1]
    return line.rstrip() + f" {unit}"


def test_two_values_of_one_constant_are_neither_used():
    items = (parse_meta_line("Spring constant: 0.1 N/m", None, 3)
             + parse_meta_line(r"\Spring Constant: 0.2", None, 9))
    constants, _, warnings = recognise(items)
    assert "spring_constant" not in constants
    assert any("line 9" in w and "line 3" in w and "spring_constant=" in w
               for w in warnings)


@pytest.mark.parametrize("unit, kind", [("nm/V", "sensitivity"), ("mV/nm", "sensitivity"),
                                        ("N/m", "stiffness"), ("pN/nm", "stiffness"),
                                        ("K", "temperature"), ("°C", "temperature"),
                                        ("s", "time"), ("V", "voltage"), ("", None)])
def test_unit_kind(unit, kind):
    assert unit_kind(unit) == kind


def test_a_controller_gain_is_no_lever_gain():
    """Nanonis writes 'Amplitude P gain (V/nm)': a V/m that no lever key names is not
    taken for an InvOLS, nor warned as one."""
    line = "Oscillation Control>Amplitude P gain (V/nm)\t4.63366E+9"
    constants, _, warnings = _read_line(line)
    assert "invols" not in constants and warnings == []


# ------------------------------------------------------------------ whole files
DATA = ROOT / "tests" / "data"

# (family, corpus file, reader, {line as in the file: line in another spelling},
#  {constant: SI value}); every spelling is one SPELLINGS checks line by line
FAMILY_FILES = [
    ("NanoScope 5", "layouts/bruker_nanoscope_ascii_defl_volts.txt", afmid.read_force_curve,
     {r"\@Sens. DeflSens: V 69.2975 nm/V": r"\@Sens. Deflection: V 0.0692975 um/V",
      r"\Spring Constant: 0.53398": r"\Spring constant: 0.26017"},
     {"invols": 69.2975e-9, "spring_constant": 0.26017}),
    ("NanoScope", "layouts/bruker_thermal_tune_export.txt", afmid.read_thermal,
     {r"\Temperature: 26.12 C": r"\Thermal temperature: 299.27 K"},
     {"temperature": 299.27, "invols": 35.1731e-9}),
    ("JPK", "layouts/jpk_dp_text_export_volts.txt", afmid.read_force_curve,
     {"# springConstant: 0.29545499": "# springConstant: 0.0295",
      "# sensitivity: 8.2938404e-08": "# sensitivity: 82.938404 nm/V"},
     {"invols": 8.2938404e-08, "spring_constant": 0.0295}),
    ("JPK tnd", "layouts/jpk_thermal_noise.tnd", afmid.read_thermal,
     {"# settings.temperature: 24.43 ℃": "# settings.temperature: 297.58 K"},
     {"temperature": 297.58}),
    ("Park", "layouts/park_xei_fd_export.txt", afmid.read_force_curve,
     {"Spring Constant (N/m)\t0.4214": "Force Constant (nN/nm)\t0.4214",
      "Deflection Sensitivity (nm/V)\t39.8337": "Deflection Sensitivity (um/V)\t0.0398337"},
     {"invols": 39.8337e-9, "spring_constant": 0.4214}),
    ("Asylum", "layouts/asylum_thermal_asd.itx", afmid.read_thermal,
     {"ThermalTemperature: 21.637": "ThermalTemperature: 21.637 C"},
     {"temperature": 21.637 + K0, "spring_constant": 2.9205455}),
    ("AFM Workshop", "layouts_round8/afm_workshop_ff3_nm_volts_with_gain.csv",
     afmid.read_force_curve,
     {"Light Lever Gain, mV/nm:\t11.592945": "Light Lever Gain, V/um:\t11.592945"},
     {"invols": 1e-9 / 11.592945e-3, "spring_constant": 0.524383}),
    ("WSxM", "layouts/wsxm_fz_curve.cur", afmid.read_force_curve,
     {"    Acquisition channel: Normal force\n": "    Acquisition channel: Normal force\n"
      "    Spring constant: 0.1 N/m\n    Sensitivity: 25 nm/V\n"},
     {"invols": 25e-9, "spring_constant": 0.1}),
    ("Nanosurf spectroscopy", "layouts/nanosurf_spectroscopy_export.txt",
     afmid.read_force_curve,
     {"# Spring constant: 0.16291 N/m": "# Spring constant: 162.91 mN/m"},
     {"spring_constant": 0.16291}),
    ("Nanosurf thermal", "layouts/nanosurf_thermal_tune_export.txt", afmid.read_thermal,
     {"# Temperature: 24.06 °C": "# T = 297.21 K"}, {"temperature": 297.21}),
    ("SciPy", "layouts_round8/scipy_welch_savetxt_multiline_header.txt", afmid.read_thermal,
     {"# T = 296.13 K": "# T = 23 degC", "# k = 0.67395 N/m": "# kc = 673.95 pN/nm"},
     {"temperature": 23 + K0, "spring_constant": 0.67395, "invols": 51.6384e-9}),
]


@pytest.mark.parametrize("family, name, read, respell, expected", FAMILY_FILES,
                         ids=[f[0] for f in FAMILY_FILES])
def test_family_file_reads_its_constants_in_another_spelling(tmp_path, family, name, read,
                                                              respell, expected):
    source = DATA / name
    raw = source.read_bytes()
    encoding = "utf-8-sig" if raw.startswith(b"\xef\xbb\xbf") else "utf-8"
    text = raw.decode(encoding)
    for old, new in respell.items():
        assert old in text, (name, old)
        text = text.replace(old, new)
    path = tmp_path / source.name
    path.write_text(text, encoding=encoding)
    meta = read(path).meta
    for quantity, value in expected.items():
        assert meta.get(quantity) == pytest.approx(value, rel=1e-9), (quantity,
                                                                      meta["warnings"])


def test_a_symbol_key_is_a_constant_only_with_a_unit_of_its_kind():
    """The general rule: T, s, OLS and NanoScope 5's 'Deflection' are constants by
    their unit's kind; each BY_UNIT symbol is read with its kind and not without."""
    units = {"temperature": "K", "invols": "nm/V"}
    for symbol, quantity in BY_UNIT.items():
        line = f"{symbol} = 42 {units[quantity]}"
        assert quantity in _read_line(line)[0], line
        assert quantity not in _read_line(f"{symbol} = 42 Hz")[0]
        assert quantity not in _read_line(f"{symbol} = 42")[0]


def test_the_tables_cover_issue_14s_families_and_units():
    """Every family issue 14 and the brief name, and every unit form, is in a table."""
    families = {s[0].split()[0] for s in SPELLINGS} | {f[0].split()[0] for f in FAMILY_FILES}
    assert {"NanoScope", "JPK", "Park", "WSxM", "Asylum", "LabVIEW", "AFM", "NT-MDT",
            "Nanosurf", "Nanonis"} <= families
    lines = " ".join(s[1] for s in SPELLINGS)
    for unit in ("nm/V", "m/V", "mV/nm", "N/m", "nN/nm", "pN/nm", "K", "degC", "°C"):
        assert unit in lines, unit
