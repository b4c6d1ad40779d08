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

from test_layouts_corpus import round_tests

# name -> what goes wrong today.  First contact on 6ab1661 (measured by the round's
# measure.py before any reader change): 25 of 32 met their truth (24 of the 29 readable
# files), 7 were refused (2 of them refusals by truth with a message that does not name
# what is missing), none read WRONG; the same on 5250396 (after round 11's fixes).  The 7
# were taken off by the mechanisms in docs/io.md's account of round 12 (tested on layouts
# of their own in tests/test_io_heldout12.py): 32 of 32.
CURRENTLY_FAILING: dict[str, str] = {}

ROUND12, TRUTH, _tests = round_tests(12, CURRENTLY_FAILING, new_families=True)
globals().update(_tests)


def test_round12_has_each_kind_about_equally():
    """Eight files of each kind: no kind is measured on a handful."""
    kinds = [t["kind"] for t in TRUTH.values()]
    assert {kind: kinds.count(kind) for kind in set(kinds)} == {
        "force": 8, "frf": 8, "creep": 8, "thermal": 8}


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
