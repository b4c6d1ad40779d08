"""Held-out round 11 (tests/data/layouts_round11/, made by scripts/make_layouts_round11.py):
instrument exports (Hysitron TriboScan, Anton Paar Tosca force curve and thermal tune,
Shimadzu SPM-9700, Hitachi AFM100 in Shift-JIS, NanoVNA-Saver, Anritsu ShockLine, Signal
Recovery 7270, HP 35670A, LabChart, WinDaq, HBM catman, Keyence NR in Shift-JIS, R&S FSV)
and lab tools (gnuplot ``set table``, Excel Unicode Text in UTF-16, Excel for Mac with CR
line ends, polars, Scilab, DuckDB, PowerShell with a BOM, GraphPad Prism, Veusz,
KaleidaGraph, a gzip-compressed pandas CSV), written from manuals before the readers were
changed for them.

Every file reads WITHOUT overrides to its truth.json, or raises the DataError its truth
names, checked by test_layouts_corpus.check_file.  Files that do not yet are listed in
CURRENTLY_FAILING with what goes wrong, as strict xfails: a file that starts reading
fails its test until it is taken off the list.
"""

import json

import pytest

from conftest import ROOT
from test_layouts_corpus import (check_file, check_inspect_explains,
                                 check_round_made_by_script, check_round_shape)

ROUND11 = ROOT / "tests" / "data" / "layouts_round11"
TRUTH = json.loads((ROUND11 / "truth.json").read_text(encoding="utf-8"))

# name -> what goes wrong today.  First contact on 689f41d: 15 of 25 met their truth
# (14 of the 22 readable files), 9 refused or refused with the wrong message, 1 read
# WRONG; the UTF-16 and gzip files were then read by d231bf9 (bytes decoded by one rule),
# written at the same time without these files: 17 of 25 on d231bf9.
CURRENTLY_FAILING: dict[str, str] = {
    "anton_paar_tosca_force_curve.csv":
        "WRONG: 'Spring constant: 0.0481 N/m' after another item on the same '#' line "
        "is not read and no warning says so (spring_constant None)",
    "graphpad_prism_export_csv_thermal.csv":
        "refused: the 'X,Y' sub-column row taken as the names, the titles row above "
        "with the units ignored",
    "hbm_catman_ascii_creep.txt":
        "refused: data rows with an empty first cell (under row-header cells) are "
        "'non-numeric cell'",
    "hitachi_afm100_force_curve_sjis.csv":
        "refused with the wrong message: Shift-JIS not decoded, the refusal names no "
        "column ('たわみ' missing)",
    "hysitron_triboscan_load_depth.txt":
        "refused: 'Depth (nm)' beside 'Load (µN)' is not taken as the z",
    "labchart_text_export_creep.txt":
        "refused: LabChart's 'ChannelTitle=' / 'UnitName=' rows not read as names and "
        "units (columns unnamed)",
    "rs_fsv_trace_ascii_dbm.dat":
        "refused with the wrong message: asks for columns instead of naming 'y-Unit;dBm;' "
        "(a level, not a density)",
    "veusz_export_data_thermal.csv":
        "refused: 'V2/Hz' (V squared written without a caret) is not a unit",
}


def _cases():
    for name in sorted(TRUTH):
        reason = CURRENTLY_FAILING.get(name)
        marks = [pytest.mark.xfail(strict=True, reason=reason)] if reason else []
        yield pytest.param(name, marks=marks, id=name)


@pytest.mark.parametrize("name", list(_cases()))
def test_round11_layout_reads_to_its_truth(name):
    check_file(ROUND11 / name, TRUTH[name])


def test_currently_failing_names_real_files():
    assert set(CURRENTLY_FAILING) <= set(TRUTH)


def test_round11_is_a_held_out_round():
    """At least 16 files, each of a family of its own, all four kinds, small."""
    check_round_shape(ROUND11, TRUTH, 11)


def test_round11_families_are_new():
    """No family of this round is in an earlier folder's truth: held out means new."""
    earlier = set()
    for path in (ROOT / "tests" / "data").glob("layouts*/truth*.json"):
        if path.parent != ROUND11:
            earlier |= {t.get("family") for t in
                        json.loads(path.read_text(encoding="utf-8")).values()}
    assert not {t["family"] for t in TRUTH.values()} & earlier


def test_round11_byte_level_variants_are_what_they_claim():
    """The encodings and line ends the writers promise are in the bytes: a BOM'd UTF-16
    file, CR-only lines, Shift-JIS, a UTF-8 BOM with CRLF, a gzip stream."""
    raw = {name: (ROUND11 / name).read_bytes() for name in TRUTH}
    assert raw["excel_unicode_text_utf16_force.txt"].startswith(b"\xff\xfeZ\x00")
    mac = raw["excel_mac_cr_only_creep.csv"]
    assert b"\n" not in mac and mac.count(b"\r") > 100 and b"\xb5m" in mac
    assert "時間".encode("shift_jis") in raw["keyence_nr_shift_jis_creep.csv"]
    assert raw["powershell_export_csv_thermal.csv"].startswith(b"\xef\xbb\xbf#TYPE")
    assert b"\r\n" in raw["powershell_export_csv_thermal.csv"]
    assert raw["pandas_to_csv_gzip_thermal.csv.gz"][:2] == b"\x1f\x8b"


def test_round11_is_made_by_the_script(tmp_path):
    """Regenerated files agree with the committed ones as text and numbers (a number may
    move by its last printed digit), truth.json to 1e-9."""
    check_round_made_by_script(ROUND11, TRUTH, "make_layouts_round11", "make_round11",
                               tmp_path)


@pytest.mark.parametrize("name", sorted(n for n in TRUTH if n not in CURRENTLY_FAILING))
def test_inspect_explains_round11_file(name):
    """`afmid inspect` agrees with the reader on every file that reads (or is refused)
    as it must: the kind and a header structure, or the refusal naming the file."""
    check_inspect_explains(ROUND11 / name, TRUTH[name])
