"""Round 56's header lines, fixed by one general rule on key-value pairs wherever a
header line holds them, tested on layouts of their own with the cases it must not take:

- a line of blank-separated 'name=value' pairs and nothing else (Go's slog, logfmt
  loggers) is one item per pair (afmid.io.metalines.pair_run);
- a struct or map printed on one line may write its fields as keywords (EDN's and Lisp
  plists' ':spring-constant 0.398134', with or without commas) and its names in
  kebab-case (afmid.io.metalines.struct_items);
- a number value followed by a '//' or '#' comment is the number, a trailing comma
  dropped, its unit the comment's first word when that is a unit (JSON5, TOML, HOCON;
  afmid.io.metalines.commented_value);
- a value's Java .properties escapes ('\\u00B0', '\\:') are their characters;
- loguru's default record prefix ('stamp | LEVEL | module:function:line - ') is a log
  record's prefix (afmid.io.logrecords).
"""

import numpy as np
import pytest

import afmid
from afmid.io.logrecords import log_message
from afmid.io.metalines import commented_value, pair_run, parse_meta_line, struct_items

from io_helpers import curve_arrays, warnings_text, write_file


def _force_rows():
    z, d = curve_arrays()
    rows = [f"approach,{a:.4f},{b:.5f}" for a, b in zip(z, d)]
    rows += [f"retract,{a:.4f},{b:.5f}" for a, b in zip(z[::-1], d[::-1])]
    return ["segment,z (nm),deflection (nm)"] + rows


def _tune_rows(unit="V^2/Hz"):
    f = np.linspace(20e3, 80e3, 60)
    psd = 1e-12 * (1 + 30 / (1 + ((f - 50e3) / 2e3) ** 2))
    return [f"f (Hz)\tPSD ({unit})"] + [f"{a:.6e}\t{b:.6e}" for a, b in zip(f, psd)]


def _force(tmp_path, header, name="f.txt"):
    return afmid.read_force_curve(write_file(tmp_path, name, "\n".join(
        header + _force_rows()) + "\n"))


def _thermal(tmp_path, header, name="t.txt"):
    return afmid.read_thermal(write_file(tmp_path, name, "\n".join(
        header + _tune_rows()) + "\n"))


# --------------------------------------------------------- a line of name=value pairs
@pytest.mark.parametrize("header", [
    # structlog's LogfmtRenderer
    ['timestamp="2026-12-24T09:12:44Z" level=info event="thermal fit" '
     'spring_constant=0.0412 invols=4.51e-08'],
    # a shell's 'env | grep' of a launcher's settings, several on a line
    ["RIG=lab2 SPRING_CONSTANT=0.0412 INVOLS=4.51e-08 PROBE=MLCT-F"],
    # Go's slog text handler, the constant's unit after underscores in its key
    ['time=2026-12-24T09:12:40.018Z level=INFO msg="rig ready" probe=MLCT-F ramp_hz=1',
     'time=2026-12-24T09:12:44.123Z level=INFO msg="fit" k_N_per_m=0.0412 q=2.9',
     'time=2026-12-24T09:12:44.125Z level=INFO msg="slope" invols_nm_per_V=45.1'],
])
def test_lines_of_pairs_give_an_item_per_pair(tmp_path, header):
    curve = _force(tmp_path, header)
    assert curve.meta["spring_constant"] == pytest.approx(0.0412)
    assert curve.meta["invols"] == pytest.approx(4.51e-8)


def test_pair_run_unquotes_values_and_keeps_the_line():
    items = pair_run('level=INFO msg="say \\"hi\\" now" k=0.1', 7)
    assert [(i.key, i.value, i.line) for i in items] == [
        ("level", "INFO", 7), ("msg", 'say "hi" now', 7), ("k", "0.1", 7)]


@pytest.mark.parametrize("text", [
    "k=3 retries",                          # a word that is no pair after the pair
    "The fit used k=0.1 and T=296 K",       # prose holding pairs
    "k = 3 retries",                        # blanks around '='
    "spring constant=0.1",                  # one pair, a key of two words
    "k=0.1",                                # one pair: an ordinary key = value line
    "a==b c=d",
])
def test_pair_run_must_not_take(text):
    assert pair_run(text, 1) is None


def test_prose_and_a_count_are_no_constants(tmp_path):
    """'k = 3 retries' and a sentence with pairs in it are not a spring constant."""
    curve = _force(tmp_path, ["# k = 3 retries", "# The fit used k=0.1 and T=296 K"])
    assert curve.meta.get("spring_constant") is None


# ---------------------------------------------------------- keyword fields of a struct
@pytest.mark.parametrize("line", [
    '{:probe "MLCT-E", :spring-constant 0.0412, :invols 4.51E-8, :closed-loop true}',
    '{:probe "MLCT-E" :spring-constant 0.0412 :invols 4.51E-8}',    # EDN, no commas
    '(:probe "MLCT-E" :spring-constant 0.0412 :invols 4.51d-8)',    # an SBCL plist
    "Calibration(spring-constant=0.0412, invols=4.51e-08)",         # kebab names
])
def test_keyword_and_kebab_fields_are_items(tmp_path, line):
    items = {i.key: i.value for i in struct_items(line, 1)}
    assert items["spring-constant"] == "0.0412"
    assert items["invols"] in ("4.51E-8", "4.51e-08", "4.51d-8")
    if "d-8" not in line:                   # Lisp's double exponent is the numbers' rule
        curve = _force(tmp_path, [line])
        assert curve.meta["spring_constant"] == pytest.approx(0.0412)
        assert curve.meta["invols"] == pytest.approx(4.51e-8)


@pytest.mark.parametrize("line", [
    "(:note see k 3)",                      # a keyword's value, then words that are none
    "{:a}",
    "[:spring-constant 0.1 :invols 4e-8]",  # a vector, not a map
    "Spring constant (N/m)",
])
def test_keyword_fields_must_not_take(line):
    assert struct_items(line, 1) is None


# ---------------------------------------------------------- a comment after the value
@pytest.mark.parametrize("header", [
    # JSON5 settings over lines (an Electron app), unquoted keys, trailing commas
    ["// settings (JSON5)", "{", "  probe: 'qp-BioAC CB2',",
     "  springConstant: 0.0412, // N/m, thermal tune", "  invols: 45.1, // nm/V, on glass",
     "  rampRate: 1.0, // Hz", "}"],
    # JSON with comments (VS Code's settings.json), quoted dotted keys
    ["{", '  "afm.springConstant": 0.0412, // N/m', '  "afm.invols": 45.1, // nm/V', "}"],
    # TOML with '#' comments
    ["[calibration]", "spring_constant = 41.2 # mN/m, Sader", "invols = 45.1  # nm/V"],
    # HOCON, a value's unit only in its comment, another with none
    ["calibration {", "  spring-constant = 0.0412 // thermal tune", "  invols = 4.51e-8 // m/V",
     "}"],
])
def test_comment_after_the_value_gives_its_unit(tmp_path, header):
    curve = _force(tmp_path, header)
    assert curve.meta["spring_constant"] == pytest.approx(0.0412)
    assert curve.meta["invols"] == pytest.approx(4.51e-8)


@pytest.mark.parametrize("value, expected", [
    ("0.188984, // N/m, thermal tune", ("0.188984", "N/m")),
    ("1.0 // thermal tune", ("1.0", None)),
    ("0.1 N/m // from the box", ("0.1 N/m", None)),
    ("qp #3 // spare", ("qp #3 // spare", None)),       # a text value stays whole
    ("http://lab.example/k", ("http://lab.example/k", None)),
    ("3#4", ("3#4", None)),
])
def test_commented_value(value, expected):
    assert commented_value(value) == expected


def test_a_comment_is_never_a_stiffness_unit(tmp_path):
    """A comment that names another kind of unit leaves the constant unread."""
    curve = _force(tmp_path, ["springConstant: 0.0412, // nm/V"])
    assert curve.meta.get("spring_constant") is None
    assert "springConstant" in warnings_text(curve)


# ---------------------------------------------------------- Java .properties escapes
@pytest.mark.parametrize("line, kelvin", [
    ("temperature=24.7\\u00B0C", 297.85),
    ("temperature=24.7\\u00b0C", 297.85),
    ("temperature=297.85\\ K", 297.85),
    ("temperature=24.7 \\u2103", 297.85),
])
def test_properties_escapes_are_their_characters(tmp_path, line, kelvin):
    spec = _thermal(tmp_path, ["#Thermal tune", line, "invols=4.51E-8", "k=0.0412"])
    assert spec.meta["temperature"] == pytest.approx(kelvin)


def test_escapes_leave_a_path_alone():
    items = parse_meta_line("path: C:\\users\\lab\\run3", None, 2)
    assert items[0].value == "C:\\users\\lab\\run3"


# ---------------------------------------------------------- loguru's record prefix
@pytest.mark.parametrize("prefix", [
    "2026-12-24 09:12:44.123 | INFO     | __main__:calibrate:42 - ",
    "2026-12-24 09:12:44.123 | SUCCESS  | thermal.fit:<module>:7 - ",
    "2026-12-24 09:12:44.123 | DEBUG    | lab:run:1093 - ",
])
def test_loguru_prefixes_are_log_records(prefix):
    assert log_message(prefix + "T = 296.1 K") == "T = 296.1 K"


def test_loguru_records_give_constants_and_a_conflict(tmp_path):
    stamp = "2026-12-24 09:1{}:44.123 | INFO     | __main__:calibrate:4{} - "
    spec = _thermal(tmp_path, [
        stamp.format(2, 2) + "InvOLS = 42.85 nm/V",
        stamp.format(3, 7) + "sum signal dropped, realigning laser",
        stamp.format(4, 2) + "InvOLS = 44.17 nm/V",
        stamp.format(5, 8) + "spring constant = 0.0412 N/m",
        stamp.format(5, 9) + "T = 296.1 K"])
    assert spec.meta["spring_constant"] == pytest.approx(0.0412)
    assert spec.meta["temperature"] == pytest.approx(296.1)
    assert spec.meta.get("invols") is None
    assert "conflicts" in warnings_text(spec)


def test_a_sentence_with_colons_and_a_dash_is_no_record():
    assert log_message("Note: see lab:run:3 - T = 296 K") is None
