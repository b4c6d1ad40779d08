"""Round 56's header constants by their keys and printed values: a unit glued to the key
as a suffix (snake, camel and shouted case: afmid.io.keysuffix), a namespace every key
shares ('AFM_'), a dotted or kebab name ('spring.constant'), a quantity object's print
(pint, unyt, astropy: afmid.io.metadata.printed_quantity), and an XML settings block in
a property list's <key>/<real> pairs or named by a key attribute (afmid.io.xmlitems).
Each rule on writers of its own (items already read as key = value today, or whole
files) and on cases it must not take."""

import numpy as np
import pytest

import afmid
from afmid.io.keysuffix import caseless_unit
from afmid.io.metadata import common_prefix, normalise_key, printed_quantity, recognise
from afmid.io.table import MetaItem

from io_helpers import curve_arrays, warnings_text, write_file


def _constants(pairs):
    items = [MetaItem(key, value, None, line) for line, (key, value) in
             enumerate(pairs, start=1)]
    return recognise(items)


def _force(tmp_path, head, name="curve.csv"):
    z, d = curve_arrays(40)
    rows = [f"{seg},{float(zz) * 1e-9!r},{float(dd) * 1e-9!r}" for seg, zs, ds in
            (("approach", z, d), ("retract", z[::-1], d[::-1])) for zz, dd in zip(zs, ds)]
    text = "\n".join(head + ["segment,z_m,deflection_m"] + rows) + "\n"
    return write_file(tmp_path, name, text)


# ------------------------------------------------------- a unit glued to the key


@pytest.mark.parametrize("pairs", [
    # docker's env file echoed by 'env | grep ^AFM_ | sort' (round 56's own spelling)
    [("AFM_INVOLS_NM_PER_MV", "0.0451"), ("AFM_RIG", "lab2"),
     ("AFM_SPRING_CONSTANT_N_PER_M", "0.0823"), ("AFM_TEMPERATURE_K", "296.2")],
    # systemd's EnvironmentFile of another rig, its own namespace and pN/nm
    [("RIG_K_PN_PER_NM", "82.3"), ("RIG_INVOLS_NM_PER_V", "45.1"), ("RIG_T_K", "296.2")],
    # a C header's #define names, no namespace
    [("SPRING_CONSTANT_N_PER_M", "0.0823"), ("INVOLS_NM_PER_V", "45.1"),
     ("TEMPERATURE_C", "23.05")],
])
def test_shouted_keys_read_their_unit_case_blind(pairs):
    constants, _, warnings = _constants(pairs)
    assert constants["spring_constant"] == pytest.approx(0.0823)
    assert constants["invols"] == pytest.approx(45.1e-9)
    assert constants["temperature"] == pytest.approx(296.2)
    assert not [w for w in warnings if "looks like" in w]


@pytest.mark.parametrize("pairs", [
    # Swift's dump() of a struct (round 56): camelCase fields, the unit a capital suffix,
    # as its '  - name: value' lines are read today and without the mark
    [("- springConstant", "0.0823"), ("- involsNmPerV", "45.1"), ("- temperatureK", "296.2")],
    [("springConstant", "0.0823"), ("involsNmPerV", "45.1"), ("temperatureK", "296.2")],
    # a C# record's PascalCase properties (ToString), N per m spelled out
    [("SpringConstantNPerM", "0.0823"), ("InvolsNmPerV", "45.1"), ("TemperatureK", "296.2")],
    # a Kotlin data class: pN/nm and deg C
    [("kPnPerNm", "82.3"), ("invols", "4.51e-8"), ("temperatureDegC", "23.05")],
])
def test_camel_case_keys_take_their_unit_suffix(pairs):
    constants, _, _ = _constants(pairs)
    assert constants["spring_constant"] == pytest.approx(0.0823)
    assert constants["invols"] == pytest.approx(45.1e-9)
    assert constants["temperature"] == pytest.approx(296.2)


@pytest.mark.parametrize("key", [
    "spring.constant",                   # Java .properties (round 56)
    "spring-constant", ":spring-constant",   # EDN keywords, YAML kebab case
    "calibration.spring.constant",       # a HOCON path
    "cal.spring_constant_N_per_m",       # a dotted path ending in a unit suffix
])
def test_dotted_and_kebab_names_are_one_name(key):
    constants, _, _ = _constants([(key, "0.0823")])
    assert constants["spring_constant"] == pytest.approx(0.0823)


def test_a_file_of_shouted_env_lines_reads_its_constants(tmp_path):
    path = _force(tmp_path, ["AFM_INVOLS_NM_PER_MV=0.02696", "AFM_PROBE=qp-bio",
                             "AFM_SPRING_CONSTANT_N_PER_M=0.47813", "AFM_SETPOINT_V=0.8"])
    curve = afmid.read_force_curve(path)
    assert curve.meta["spring_constant"] == pytest.approx(0.47813)
    assert curve.meta["invols"] == pytest.approx(2.696e-8)    # nm/mV is 1e-6 m/V


@pytest.mark.parametrize("pairs", [
    [("k_nominal", "0.06")],                            # round 55's rule
    [("spring_constant_guess", "0.06")],
    [("springConstantGuess", "0.06")],
    [("temperatureSetpoint", "296.2")],                 # a suffix that is no unit
    [("AFM_NOMINAL_SPRING_CONSTANT_N_PER_M", "0.06"), ("AFM_RIG", "lab2")],
    [("NOMINAL_K", "0.06"), ("NOMINAL_INVOLS", "45.1")],    # a qualifier, no namespace
    [("SETPOINT_TEMPERATURE_K", "300"), ("AFM_RIG", "lab2")],
    [("k_err", "0.003"), ("k_N_per_m", "0.0823")],      # 'k_' is the constant, no namespace
    [("kHz", "25"), ("tMs", "3")],                      # camel words of another kind
])
def test_what_the_key_rules_must_not_take(pairs):
    constants, _, _ = _constants(pairs)
    assert constants.get("spring_constant") in (None, pytest.approx(0.0823))
    assert "temperature" not in constants and "invols" not in constants


def test_a_snake_unit_of_another_kind_is_warned_never_taken():
    constants, _, warnings = _constants([("k_A", "0.1"), ("TEMPERATURE_V", "3")])
    assert not constants
    assert any("k_A" in w for w in warnings) and any("TEMPERATURE_V" in w for w in warnings)


def test_no_namespace_when_keys_differ_or_a_constant_starts_them():
    assert common_prefix(["AFM_RIG", "AFM_K_N_PER_M"]) == "AFM_"
    assert common_prefix(["AFM_RIG", "RIG_K"]) == ""
    assert common_prefix(["k_err", "k_N_per_m"]) == ""
    assert common_prefix(["AFM_"]) == ""


def test_a_case_blind_unit_takes_lower_prefixes_and_refuses_mhz():
    assert caseless_unit("NM/MV") == "nm/mV"        # never megavolts
    assert caseless_unit("PN/NM") == "pN/nm"
    assert caseless_unit("MHZ") is None              # milli- or mega-: the case said which
    assert normalise_key("SAMPLE_RATE_MHZ") == ("samplerateMHZ".lower(), None)


# ----------------------------------------------------- a quantity object's print


@pytest.mark.parametrize("pairs", [
    # pint's repr in a printed dict (round 56)
    [("k", "<Quantity(0.0823, 'newton / meter')>"),
     ("invols", "<Quantity(45.1, 'nanometer / volt')>"), ("T", "<Quantity(296.2, 'kelvin')>")],
    # unyt's repr
    [("k", "unyt_quantity(0.0823, 'N/m')"), ("invols", "unyt_quantity(45.1, 'nm/V')"),
     ("T", "unyt_quantity(296.2, 'K')")],
    # astropy's Quantity repr
    [("k", "<Quantity 0.0823 N / m>"), ("invols", "<Quantity 45.1 nm / V>"),
     ("T", "<Quantity 296.2 K>")],
])
def test_a_printed_quantity_object_is_its_value_and_unit(pairs):
    constants, _, _ = _constants(pairs)
    assert constants["spring_constant"] == pytest.approx(0.0823)
    assert constants["invols"] == pytest.approx(45.1e-9)
    assert constants["temperature"] == pytest.approx(296.2)


def test_a_file_of_printed_quantities_reads_its_constants(tmp_path):
    path = _force(tmp_path, ["# k = <Quantity(82.3, 'piconewton / nanometer')>",
                             "# invols = <Quantity(45.1, 'nanometer / volt')>"])
    curve = afmid.read_force_curve(path)
    assert curve.meta["spring_constant"] == pytest.approx(0.0823)
    assert curve.meta["invols"] == pytest.approx(45.1e-9)


@pytest.mark.parametrize("text", [
    "Point(1.0, 2.0)", "Probe(0.1, 'MLCT')", "<Quantity(0.1, 'banana')>",
    "<Quantity [0.1, 0.2] N / m>", "<b>0.1</b>", "Q(" + "1" * 5000 + ", 'N/m')",
])
def test_what_is_no_printed_quantity(text):
    assert printed_quantity(text) is None
    constants, _, _ = _constants([("k", text)])
    assert "spring_constant" not in constants


# --------------------------------------------------------- XML settings blocks


@pytest.mark.parametrize("block", [
    # Python's plistlib.dumps (round 56's own writer, here with an integer and a bool)
    ['<?xml version="1.0" encoding="UTF-8"?>',
     '<!DOCTYPE plist PUBLIC "-//Apple//DTD PLIST 1.0//EN" '
     '"http://www.apple.com/DTDs/PropertyList-1.0.dtd">',
     '<plist version="1.0">', "<dict>", "\t<key>ClosedLoop</key>", "\t<true/>",
     "\t<key>InvOLS</key>", "\t<real>4.51e-08</real>", "\t<key>Points</key>",
     "\t<integer>200</integer>", "\t<key>SpringConstant</key>", "\t<real>0.0823</real>",
     "</dict>", "</plist>"],
    # Java's Properties.storeToXML
    ['<?xml version="1.0" encoding="UTF-8" standalone="no"?>',
     '<!DOCTYPE properties SYSTEM "http://java.sun.com/dtd/properties.dtd">',
     "<properties>", "<comment>thermal tune</comment>",
     '<entry key="spring.constant">0.0823</entry>', '<entry key="invols">4.51E-8</entry>',
     "</properties>"],
    # .NET's app.config appSettings
    ['<?xml version="1.0" encoding="utf-8" ?>', "<configuration>", "  <appSettings>",
     '    <add key="SpringConstant" value="0.0823" />',
     '    <add key="InvOLS" value="45.1" unit="nm/V" />', "  </appSettings>",
     "</configuration>"],
])
def test_xml_settings_blocks_name_their_items(tmp_path, block):
    curve = afmid.read_force_curve(_force(tmp_path, block))
    assert curve.meta["spring_constant"] == pytest.approx(0.0823)
    assert curve.meta["invols"] == pytest.approx(45.1e-9)
    assert "XML block" in warnings_text(curve)


def test_a_plist_key_pairs_only_with_the_value_right_after_it(tmp_path):
    """A <key> before a nested <dict> names no value; the <real> after it is the
    nested key's, not the outer one's."""
    block = ["<plist>", "<dict>", "<key>SpringConstant</key>", "<dict>",
             "<key>Stage</key>", "<real>0.5</real>", "</dict>", "</dict>", "</plist>"]
    curve = afmid.read_force_curve(_force(tmp_path, block))
    assert curve.meta.get("spring_constant") is None
    assert curve.meta["header"].get("Stage") == "0.5"


def test_a_whole_xml_or_html_file_is_no_settings_block(tmp_path):
    html = ["<!DOCTYPE html>", "<html>", "<body>", "<table>",
            "<tr><td>z</td><td>d</td></tr>", "</table>", "</body>", "</html>"]
    from afmid.io.xmlitems import xml_items
    text = "\n".join(html) + "\n"
    assert xml_items(text, text.splitlines()) is None
    plist = "<plist>\n<dict>\n<key>k</key>\n<real>0.1</real>\n</dict>\n</plist>\n"
    assert xml_items(plist, plist.splitlines()) is None


def test_a_lone_labview_name_still_waits_for_its_val(tmp_path):
    block = ["<Cluster>", "<Name>settings</Name>", "<NumElts>1</NumElts>", "<DBL>",
             "<Name>Spring constant (N/m)</Name>", "<Val>0.0823</Val>", "</DBL>",
             "</Cluster>"]
    curve = afmid.read_force_curve(_force(tmp_path, block))
    assert curve.meta["spring_constant"] == pytest.approx(0.0823)


def test_curve_arrays_are_unchanged(tmp_path):
    """The rows under the blocks read as written."""
    z, _ = curve_arrays(40)
    curve = afmid.read_force_curve(_force(tmp_path, ["AFM_RIG=lab2", "AFM_K_N_PER_M=0.1"]))
    np.testing.assert_allclose(curve.approach.z, z * 1e-9, rtol=1e-12)
