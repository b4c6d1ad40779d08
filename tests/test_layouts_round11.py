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

from test_layouts_corpus import round_tests

# name -> what goes wrong today.  First contact on 689f41d: 15 of 25 met their truth
# (14 of the 22 readable files), 9 refused or refused with the wrong message, 1 read
# WRONG; the UTF-16 and gzip files were then read by d231bf9 (bytes decoded by one rule),
# written at the same time without these files: 17 of 25 on d231bf9.  The 8 left were
# taken off by the mechanisms in docs/io.md's account of round 11 (tested on layouts of
# their own in tests/test_io_heldout11.py): 25 of 25.
CURRENTLY_FAILING: dict[str, str] = {}

ROUND11, TRUTH, _tests = round_tests(11, CURRENTLY_FAILING, new_families=True)
globals().update(_tests)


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
