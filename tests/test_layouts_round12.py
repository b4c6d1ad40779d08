"""Held-out round 12 (tests/data/layouts_round12/, made by scripts/make_layouts_round12.py):
AFM software exports (Optics11 Pavone, WITec alpha300, Nanosurf Studio, NanoScope
Analysis 3, Park SmartAnalysis and SmartScan, Asylum AR16, NanoMagnetics ezAFM, Nanonis
Mimea, NanoScope 9 thermal tune, NT-MDT Nova Px), lab instruments (Zurich Instruments
MFLI, SR865A, Siglent SVA, Rigol DHO Bode, PicoLog 6, NI DIAdem and FlexLogger, Keithley
DMM6500) and lab tools (pandas float_format / na_rep / index_label, MATLAB writetable
with VariableUnits, readr, data.table, Igor Save/G/W, Excel .prn, Origin with all label
rows, LibreOffice quoting all text cells), written from manuals before the readers were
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

ROUND12 = ROOT / "tests" / "data" / "layouts_round12"
TRUTH = json.loads((ROUND12 / "truth.json").read_text(encoding="utf-8"))

# name -> what goes wrong today.  First contact on 6ab1661 (measured by the round's
# measure.py before any reader change): 25 of 32 met their truth (24 of the 29 readable
# files), 7 were refused (2 of them refusals by truth with a message that does not name
# what is missing), none read WRONG.
CURRENTLY_FAILING: dict[str, str] = {
    "matlab_writetable_variableunits_lost.csv":
        "refused with the wrong message: asks only for the gain's unit (dB or linear); "
        "the frequency's missing unit is not named, and once the gain's unit is passed "
        "the kHz column is taken as Hz with only a warning",
    "nanomagnetics_ezafm_spectroscopy.txt":
        "refused with the wrong message: the space-aligned names row ('Z Fwd (nm)' with "
        "spaces inside names) is not split, so all 4 columns are unnamed and the "
        "refusal names no deflection in nA",
    "ni_flexlogger_csv_timestamps_creep.csv":
        "refused: ISO 8601 absolute 'Timestamp' cells are not a time column",
    "origin_export_ascii_label_rows_thermal.dat":
        "refused: Origin's rich-text superscript escape in the units row ('pm\\+(2)/Hz') "
        "is not a unit, so the label rows are not taken (with 'pm^2/Hz' it reads, the "
        "empty Sparklines row included)",
    "pandas_float_format_na_rep_frf.csv":
        "refused: 'NA' cells at the top of an unused 'coherence' column stop the read",
    "pandas_index_label_na_rep_thermal.csv":
        "refused: '--' (pandas na_rep) cells in the unused 'SHO fit' column are "
        "non-numeric cells",
    "siglent_sva1000x_vna_trace_blocks.csv":
        "refused: the quantity of each block is in its title line ('Trace 1,S21,Log Mag' "
        "over 'Frequency(Hz),Value'); magnitude and phase blocks are not joined",
}


def _cases():
    for name in sorted(TRUTH):
        reason = CURRENTLY_FAILING.get(name)
        marks = [pytest.mark.xfail(strict=True, reason=reason)] if reason else []
        yield pytest.param(name, marks=marks, id=name)


@pytest.mark.parametrize("name", list(_cases()))
def test_round12_layout_reads_to_its_truth(name):
    check_file(ROUND12 / name, TRUTH[name])


def test_currently_failing_names_real_files():
    assert set(CURRENTLY_FAILING) <= set(TRUTH)


def test_round12_is_a_held_out_round():
    """At least 16 files, each of a family of its own, all four kinds, small."""
    check_round_shape(ROUND12, TRUTH, 12)


def test_round12_has_each_kind_about_equally():
    """Eight files of each kind: no kind is measured on a handful."""
    kinds = [t["kind"] for t in TRUTH.values()]
    assert {kind: kinds.count(kind) for kind in set(kinds)} == {
        "force": 8, "frf": 8, "creep": 8, "thermal": 8}


def test_round12_families_are_new():
    """No family of this round is in an earlier folder's truth: held out means new."""
    earlier = set()
    for path in (ROOT / "tests" / "data").glob("layouts*/truth*.json"):
        if path.parent != ROUND12:
            earlier |= {t.get("family") for t in
                        json.loads(path.read_text(encoding="utf-8")).values()}
    assert not {t["family"] for t in TRUTH.values()} & earlier


def test_round12_byte_level_variants_are_what_they_claim():
    """The encodings and line ends the writers promise are in the bytes: latin-1 'µ'
    with CRLF, a UTF-8 BOM, CR-only lines, cp1252 fixed-width text, decimal commas."""
    raw = {name: (ROUND12 / name).read_bytes() for name in TRUTH}
    pavone = raw["optics11_pavone_indentation.txt"]
    assert b"(\xb5N)" in pavone and b"\r\n" in pavone
    assert raw["picolog6_csv_creep.csv"].startswith(b"\xef\xbb\xbfTime (s)")
    igor = raw["igor_save_general_text_creep.txt"]
    assert b"\n" not in igor and igor.count(b"\r") > 100
    prn = raw["excel_formatted_text_space_delimited.prn"]
    assert b"Disp. (\xb5m)" in prn and b"\t" not in prn and b"," not in prn
    assert b";0,0" in raw["ni_diadem_csv_de_creep.csv"]


def test_round12_is_made_by_the_script(tmp_path):
    """Regenerated files agree with the committed ones as text and numbers (a number may
    move by its last printed digit), truth.json to 1e-9."""
    check_round_made_by_script(ROUND12, TRUTH, "make_layouts_round12", "make_round12",
                               tmp_path)


@pytest.mark.parametrize("name", sorted(n for n in TRUTH if n not in CURRENTLY_FAILING))
def test_inspect_explains_round12_file(name):
    """`afmid inspect` agrees with the reader on every file that reads (or is refused)
    as it must: the kind and a header structure, or the refusal naming the file."""
    check_inspect_explains(ROUND12 / name, TRUTH[name])
