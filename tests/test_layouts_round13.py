"""Held-out round 13 (tests/data/layouts_round13/, made by scripts/make_layouts_round13.py):
other export options and versions of the AFM vendors already in the corpus (Nanosurf
C3000 and Studio, JPK DP 8 CSV, Asylum AR waves, tune and thermal, Park SmartScan text,
NT-MDT Nova Px CSV, Nanonis Generic Sweeper, NanoScope cantilever tune and thermal CSV,
AFM Workshop thermal tune), creep records of scanner controllers (PI PIMikroMove, Mad
City Labs, nPoint, Thorlabs Kinesis, attocube IDS3010), sweeps saved by lab Python
(pyvisa, Bluesky/databroker, QCoDeS export, Labber) and spreadsheet variants (Excel
'CSV (MS-DOS)' in cp850 and 'Text (Tab delimited)' in cp1252, Apple Numbers), written
from manuals before the readers were changed for them.

Every file reads WITHOUT overrides to its truth.json, or raises the DataError its truth
names, checked by test_layouts_corpus.check_file.  Files that do not yet are listed in
CURRENTLY_FAILING with what goes wrong, as strict xfails: a file that starts reading
fails its test until it is taken off the list.
"""

from test_layouts_corpus import round_tests

# name -> what goes wrong today.  First contact on 5250396 (measured by the round's
# measure.py before any reader change): 25 of 28 met their truth (24 of the 26 readable
# files), 2 were refused, 1 read WRONG (a file lacking its frequency unit read with the
# unit assumed, with only a warning).
# The truth of that file now follows afmid's documented convention (a unit-less
# frequency is Hz, with a warning); the first-contact count above stands.
CURRENTLY_FAILING: dict[str, str] = {}

ROUND13, TRUTH, _tests = round_tests(13, CURRENTLY_FAILING, new_families=True)
globals().update(_tests)


def test_round13_has_each_kind_equally():
    """Seven files of each kind: no kind is measured on a handful."""
    kinds = [t["kind"] for t in TRUTH.values()]
    assert {kind: kinds.count(kind) for kind in set(kinds)} == {
        "force": 7, "frf": 7, "creep": 7, "thermal": 7}


def test_round13_byte_level_variants_are_what_they_claim():
    """The encodings and line ends the writers promise are in the bytes: cp850 'µ'
    (0xE6), cp1252 '²' (0xB2) with a trailing tab, a UTF-8 BOM with CRLF, CR-only
    lines, decimal commas under ';'."""
    raw = {name: (ROUND13 / name).read_bytes() for name in TRUTH}
    msdos = raw["excel_csv_msdos_cp850_creep.csv"]
    assert b"Weg (\xe6m)" in msdos and b"\r\n0,01" in msdos
    tab = raw["excel_text_tab_delimited_cp1252_psd.txt"]
    assert b"PSD (V\xb2/Hz)\t\r\n" in tab
    kinesis = raw["thorlabs_kinesis_kpc101_chart.csv"]
    assert kinesis.startswith(b"\xef\xbb\xbfDevice: KPC101") and b"\r\n" in kinesis
    asylum = raw["asylum_ar_save_waves_wave_note.txt"]
    assert b"\n" not in asylum and asylum.count(b"\r") > 100
    assert b"SpringConstant: " in asylum.rsplit(b"\r\r", 1)[-1]
    assert b"Height, nm;DFL, nm;;" in raw["ntmdt_nova_px_csv_semicolon_comma.csv"]
