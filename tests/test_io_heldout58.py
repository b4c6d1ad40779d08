"""Round 58's header constants in printed structs and config dialects: a struct printed
with a blank before its brace (Rust's '{:?}', Haskell's derived Show), a map in square
brackets (Go's fmt, Groovy), a name and a quoted value (Boost.PropertyTree INFO, Apache
and nginx directives: afmid.io.metalines.quoted_item), a value ending in a statement's
';' (ASCII property lists, MATLAB and JavaScript lines) and percent-encoded keys (Qt's
QSettings INI: afmid.io.metalines.percent_decoded).  Each rule on writers of its own
(whole files, or lines as read today) and on cases it must not take."""

import numpy as np
import pytest

import afmid
from afmid.io.metalines import parse_meta_line, percent_decoded, quoted_item, struct_items

from io_helpers import curve_arrays, write_file


def _force_rows():
    z, d = curve_arrays()
    rows = [f"approach,{a:.4f},{b:.5f}" for a, b in zip(z, d)]
    rows += [f"retract,{a:.4f},{b:.5f}" for a, b in zip(z[::-1], d[::-1])]
    return ["segment,z (nm),deflection (nm)"] + rows


def _tune_rows():
    f = np.linspace(20e3, 80e3, 60)
    psd = 1e-12 * (1 + 30 / (1 + ((f - 50e3) / 2e3) ** 2))
    return ["f (Hz)\tPSD (V^2/Hz)"] + [f"{a:.6e}\t{b:.6e}" for a, b in zip(f, psd)]


def _force(tmp_path, header, name="f.txt"):
    return afmid.read_force_curve(write_file(tmp_path, name, "\n".join(
        header + _force_rows()) + "\n"))


def _thermal(tmp_path, header, name="t.txt"):
    return afmid.read_thermal(write_file(tmp_path, name, "\n".join(
        header + _tune_rows()) + "\n"))


def _pairs(line):
    return [(i.key, i.value) for i in parse_meta_line(line, None, 1)]


# ------------------------------------------- a struct with a blank before its brace
@pytest.mark.parametrize("header", [
    # Rust's '{:?}' of a #[derive(Debug)] struct, other field names and order
    ['Settings { invols: 4.51e-8, spring_constant: 0.0412, tip: "MLCT-F" }'],
    # Haskell's derived Show of a record: 'Name {field = value, ...}'
    ["Calibration {springConstant = 4.12e-2, invols = 4.51e-8, probe = \"MLCT-F\"}"],
])
def test_struct_with_blank_before_brace_gives_its_fields(tmp_path, header):
    curve = _force(tmp_path, header)
    assert curve.meta["spring_constant"] == pytest.approx(0.0412)
    assert curve.meta["invols"] == pytest.approx(4.51e-8)


def test_blank_before_brace_must_not_take_a_label_or_a_sentence():
    assert struct_items("Spring constant {N/m}", 1) is None
    assert struct_items("Fit { see the notes }", 1) is None
    assert struct_items("Note {k: 0.1 N/m}", 1) is None        # one field is no struct
    assert struct_items("Results (n = 3, k = 0.08 N/m)", 1) is None  # a blank: braces only


# ------------------------------------------------------- a map in square brackets
@pytest.mark.parametrize("header", [
    # Go's fmt.Println of a map[string]float64 (sorted keys, blank-separated)
    ["map[invols_nm_per_V:45.1 k_N_per_m:0.0412 temp_K:296.2]"],
    # Go's fmt.Printf("%v") of a map[string]any: text and number values mixed,
    # unit-less SI
    ["map[invols:4.51e-08 probe:MLCT-F spring_constant:0.0412 temperature:296.2]"],
])
def test_bracketed_map_gives_its_pairs(tmp_path, header):
    spec = _thermal(tmp_path, header)
    assert spec.meta["spring_constant"] == pytest.approx(0.0412)
    assert spec.meta["invols"] == pytest.approx(4.51e-8)
    assert spec.meta["temperature"] == pytest.approx(296.2)


@pytest.mark.parametrize("line", ["[Calibration]", "Deflection [nm]", "z [nm] 0.1",
                                  "[0.1, 0.2, 0.3]", "k [N/m]: 0.1",
                                  "[k:0.1 invols:4e-8]"])   # no type name: a list
def test_square_brackets_must_not_take_sections_units_or_lists(line):
    assert struct_items(line, 1) is None


# ------------------------------------------------------- a name and a quoted value
@pytest.mark.parametrize("header", [
    # Boost.PropertyTree's write_info, nested sections and quotes on values with blanks
    ["setup", "{", "    probe \"HQ:NSC36/B\"", "    cal", "    {",
     "        spring_constant \"41.2 pN/nm\"", "        invols \"45.1 nm/V\"",
     "    }", "}"],
    # an Apache-style directive file a rig's config copies above its data
    ["SpringConstant \"0.0412 N/m\"", "InvOLS \"4.51e-08 m/V\"", "Probe \"MLCT F\""],
])
def test_name_and_quoted_value_is_an_item(tmp_path, header):
    curve = _force(tmp_path, header)
    assert curve.meta["spring_constant"] == pytest.approx(0.0412)
    assert curve.meta["invols"] == pytest.approx(4.51e-8)


def test_quoted_value_keeps_its_colon_and_must_not_take_sentences():
    assert _pairs('probe "HQ:NSC36/B"') == [("probe", "HQ:NSC36/B")]
    assert quoted_item('the "best" tip', 1) is None
    assert quoted_item('set k "0.1"', 1) is None               # two words: no name
    assert quoted_item('k "0.1" N/m', 1) is None                # text after the quotes


# ------------------------------------------------------ a statement's closing ';'
@pytest.mark.parametrize("header", [
    # GNUstep's 'defaults read' (the old-style ASCII plist), values quoted or bare
    ["{", '    invols = "4.51e-08";', "    springConstant = 0.0412;", "}"],
    # a MATLAB script's assignment lines echoed with 'type', k in the key's suffix
    ["k_N_per_m = 0.0412;", "invols_nm_per_V = 45.1;"],
])
def test_value_ending_in_semicolon_is_read(tmp_path, header):
    spec = _thermal(tmp_path, header)
    assert spec.meta["spring_constant"] == pytest.approx(0.0412)
    assert spec.meta["invols"] == pytest.approx(4.51e-8)


def test_semicolon_inside_a_value_is_kept():
    assert _pairs("note = a; b;") != [("note", "a; b")]         # two ';': a list
    assert _pairs("k = 0.1; % N/m")[0][1] == "0.1"                # a comment after it


# ------------------------------------------------------------ percent-encoded keys
@pytest.mark.parametrize("header", [
    # Qt's QSettings IniFormat: blanks in keys as '%20'
    ["[Calibration]", "spring%20constant=0.0412", "deflection%20sensitivity=4.51e-08"],
    # a URL-encoded form saved by a lab's web app, one pair a line
    ["Spring%20Constant%20%28N%2Fm%29=0.0412", "InvOLS%20%28nm%2FV%29=45.1"],
])
def test_percent_encoded_keys_are_decoded(tmp_path, header):
    spec = _thermal(tmp_path, header)
    assert spec.meta["spring_constant"] == pytest.approx(0.0412)
    assert spec.meta["invols"] == pytest.approx(4.51e-8)


def test_percent_must_not_decode_keys_with_blanks_or_control_codes():
    assert percent_decoded("humidity 40%20") == "humidity 40%20"
    assert percent_decoded("gain%0A") == "gain%0A"
    assert percent_decoded("duty%") == "duty%"
