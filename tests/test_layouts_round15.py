"""Held-out round 15 (tests/data/layouts_round15/, made by scripts/make_layouts_round15.py):
the files a new user would try first, in other export options and versions of the AFM
vendors already in the corpus (NanoScope Analysis 1.9 with its header and force in pN,
JPK DP 6 extend-only, Cypher names and units rows, Park XEI 5 CSV, AFM Workshop HR-AFM,
Nanonis viewer CSV, Origin Comments row), thermal tunes of each vendor's software (JPK SPM
7, Park SmartScan 2, Nanosurf easyScan 2, NT-MDT Nova Px, Nanonis, NanoScope 9, a lab
script), creep records of scanner controllers (PIMikroMove CSV, nPoint NPControl, Thorlabs
Kinesis, attocube Daisy, a Mad City Labs LabVIEW .lvm, Excel CSV UTF-8, QCoDeS without
units) and network/lock-in sweeps (Park and Asylum tunes, NT-MDT resonance, pyvisa with
numpy.savetxt, Bluesky Tiled export, Labber CSV, LibreOffice es-ES), written from manuals
before the readers were changed for them.

Every file reads WITHOUT overrides to its truth.json, or raises the DataError its truth
names, checked by test_layouts_corpus.check_file.  Files that do not yet are listed in
CURRENTLY_FAILING with what goes wrong, as strict xfails: a file that starts reading
fails its test until it is taken off the list.
"""

from test_layouts_corpus import round_tests

# name -> what goes wrong today.  First contact on a41f829 (measured by the round's
# measure.py after the files were frozen, before any reader change): 27 of 28 met their
# truth (26 of the 27 readable files; the QCoDeS file refused as its truth asks), 1 was
# refused, none read WRONG.  The refused file (Origin's Comments row of directions under
# its Long Name and Units rows) reads since the rule of a direction row anywhere among
# the header rows (afmid.io.described).
CURRENTLY_FAILING: dict[str, str] = {}

ROUND15, TRUTH, _tests = round_tests(15, CURRENTLY_FAILING, new_families=True)
globals().update(_tests)


def test_round15_has_each_kind_equally():
    """Seven files of each kind: no kind is measured on a handful."""
    kinds = [t["kind"] for t in TRUTH.values()]
    assert {kind: kinds.count(kind) for kind in set(kinds)} == {
        "force": 7, "frf": 7, "creep": 7, "thermal": 7}


def test_round15_byte_level_variants_are_what_they_claim():
    """The encodings and spellings the writers promise are in the bytes: Excel's UTF-8
    BOM and comma-padded title row, cp1252 'µ' (0xB5) from PIMikroMove, UTF-8 '√' and
    '°', Nova's quoted 'Name, unit' labels, numpy.savetxt's '# ' names line, NanoScope's
    backslash constants, an extend-only JPK export."""
    raw = {name: (ROUND15 / name).read_bytes() for name in TRUTH}
    assert raw["excel_en_us_csv_utf8_pi_step_ms.csv"].startswith(
        b"\xef\xbb\xbfE-727 step response,,\r\n,,\r\n")
    assert b"[\xb5m];Current" in raw["pi_pimikromove_recorder_csv_semicolon.csv"]
    assert "(pm/\u221aHz)".encode() in raw["nanoscope9_thermal_ascii_pm_rthz.txt"]
    assert "\t°C\r\n".encode() in raw["park_smartscan2_thermal_tab.txt"]
    assert raw["ntmdt_nova_px_en_thermal_csv.csv"].startswith(
        b'"Frequency, kHz","PSD, nm^2/Hz"\r\n')
    assert b"\n# freq_Hz X_V Y_V\n" in raw["pyvisa_sr830_savetxt_xy.txt"]
    assert b"\\Spring Constant: " in raw["nanoscope_analysis19_ascii_header_defl_pn.txt"]
    jpk = raw["jpk_dp6_text_export_extend_only.txt"]
    assert b"# segment: extend" in jpk and b"retract" not in jpk
