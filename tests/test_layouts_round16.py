"""Held-out round 16 (tests/data/layouts_round16/, made by scripts/make_layouts_round16.py):
half the files a new user tries first, in export options and versions not yet in the
corpus (NanoScope Analysis 2 CSV in volts, JPK DP 7 with the capacitive sensor and series
time, Nanosurf CoreAFM, NT-MDT Nova Px forward/backward, Google Sheets, NanoScope 10,
Park XEI 5 and Nanosurf CX thermal tunes, AFM Workshop and Nanosurf C3000 tunes, a
Nanonis OC4 sweep, PI E-712, Mad City Labs, Thorlabs BPC303, attocube AMC300, Labber,
pyvisa + pandas R/Theta, suitcase-csv, Excel pt-BR and fr-FR), half structures earlier
rounds lack (one ZSnsr column split at its turning point, a labelled 'Retract' block
after a blank line, a Keysight BEGIN/END block in MHz, a record with only a sample rate
for its time, units spelt 'm**2/Hz', a thermal with its calibration in a side block),
written from manuals before the readers were changed for them.

Every file reads WITHOUT overrides to its truth.json, or raises the DataError its truth
names, checked by test_layouts_corpus.check_file.  Files that do not yet are listed in
CURRENTLY_FAILING with what goes wrong, as strict xfails: a file that starts reading
fails its test until it is taken off the list.
"""

from test_layouts_corpus import round_tests

# name -> what goes wrong today.  First contact on e4312eb (measured by the round's
# measure.py after the files were frozen, before any reader change): 27 of 28 met their
# truth (27 of the 28 readable files), 1 was refused, none read WRONG.
# The side-block thermal reads since io-fix16 (afmid.io.described.side_block).
CURRENTLY_FAILING: dict[str, str] = {}

ROUND16, TRUTH, _tests = round_tests(16, CURRENTLY_FAILING, new_families=True)
globals().update(_tests)


def test_round16_has_each_kind_equally():
    """Seven files of each kind: no kind is measured on a handful."""
    kinds = [t["kind"] for t in TRUTH.values()]
    assert {kind: kinds.count(kind) for kind in set(kinds)} == {
        "force": 7, "frf": 7, "creep": 7, "thermal": 7}


def test_round16_byte_level_variants_are_what_they_claim():
    """The encodings and structures the writers promise are in the bytes: cp1252 'ê'
    and '°' (pt-BR), cp1252 'µ' (fr-FR), UTF-8 '√', a Keysight BEGIN/END block, a
    'Retract' label block after a blank line, no time column beside a sample rate, the
    side block of constants, one ZSnsr column."""
    raw = {name: (ROUND16 / name).read_bytes() for name in TRUTH}
    assert raw["excel_pt_br_bode_cp1252.csv"].startswith(
        b"Frequ\xeancia (Hz);Ganho (dB);Fase (\xb0)\r\n")
    assert b"Position (\xb5m)\r\n" in raw["excel_fr_fr_creep_point_virgule.csv"]
    assert "(fm/\u221aHz)".encode() in raw["nanoscope10_thermal_tune_csv_fm_rthz_khz.csv"]
    vna = raw["keysight_e5061b_csv_begin_end_block_mhz.csv"]
    assert b"\r\nBEGIN CH1_DATA\r\nFreq(MHz)," in vna and vna.endswith(b"\r\nEND\r\n")
    assert b"\r\n\r\nRetract\r\nZ, nm\t" in raw["horiba_smartspm_force_text_retract_block.txt"]
    madlib = raw["madlib_savetxt_sample_rate_no_time.txt"]
    assert b"# sample_rate_Hz: 2000\n# command_V sensor_um\n" in madlib
    assert b",,Spring constant (N/m)," in raw["excel_en_us_thermal_side_block_constants.csv"]
    assert raw["asylum_ar_force_csv_single_zsnsr_turning.csv"].startswith(
        b"Raw (V),Defl (m),ZSnsr (m)\n")
