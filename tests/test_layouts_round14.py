"""Held-out round 14 (tests/data/layouts_round14/, made by scripts/make_layouts_round14.py):
structures earlier rounds lack, in exports of the AFM vendors already in the corpus
(NanoScope Analysis 3 force volume and thermal captures in blocks, AFM Workshop TT-2 with
a checksum footer, NT-MDT Nova Px in Russian, Nanonis multi-sweep spectroscopy, Asylum
MFP-3D legend lines and thermal Igor Text with the fit wave, JPK cantilever tune legend,
Nanosurf C3000 thermal with the fit beside), creep records of scanner controllers
(PIPython with a trigger column, two appended PI recordings, Mad City Labs Madlib with a
CRC footer, piezosystem jena with units in a channel legend), lab Python (pyvisa SR865
descending with unwrapped phase, Bluesky data-key rows, Labber step blocks, csv.writer
units row with an md5 footer, Japanese and Chinese column names) and spreadsheets in
pl-PL, cs-CZ, ru-RU, tr-TR and zh-CN, written from manuals before the readers were
changed for them.

Every file reads WITHOUT overrides to its truth.json, or raises the DataError its truth
names, checked by test_layouts_corpus.check_file.  Files that do not yet are listed in
CURRENTLY_FAILING with what goes wrong, as strict xfails: a file that starts reading
fails its test until it is taken off the list.
"""

from test_layouts_corpus import round_tests

# name -> what goes wrong today.  First contact on a65b3a0 (measured by the round's
# measure.py before any reader change): 19 of 28 met their truth (18 of the 27 readable
# files), 8 were refused, 1 read WRONG (three force-volume curves in blocks joined into
# one approach of 240 points, with no warning).
CURRENTLY_FAILING: dict[str, str] = {
}

ROUND14, TRUTH, _tests = round_tests(14, CURRENTLY_FAILING, new_families=True)
globals().update(_tests)


def test_round14_has_each_kind_equally():
    """Seven files of each kind: no kind is measured on a handful."""
    kinds = [t["kind"] for t in TRUTH.values()]
    assert {kind: kinds.count(kind) for kind in set(kinds)} == {
        "force": 7, "frf": 7, "creep": 7, "thermal": 7}


def test_round14_byte_level_variants_are_what_they_claim():
    """The encodings, footers and phases the writers promise are in the bytes: cp1250
    'ę'/'ł' and '°', cp1251 Cyrillic units, cp1254 'µ', GBK and Shift-JIS names, a
    UTF-8 BOM, checksum footers, an unwrapped phase below -360 degrees."""
    raw = {name: (ROUND14 / name).read_bytes() for name in TRUTH}
    assert "Przesunięcie Z (µm);Siła (nN)\r\n".encode("cp1250") in raw[
        "excel_pl_pl_force_turning_cp1250.csv"]
    assert "Fáze (°)\r\n".encode("cp1250") in raw["excel_cs_cz_bode_cp1250.csv"]
    assert "Время, с;Напряжение, В;Смещение, мкм".encode("cp1251") in raw[
        "excel_ru_ru_creep_cyrillic_units.csv"]
    assert b"Konum (\xb5m)" in raw["excel_tr_tr_attocube_anc350_log_cp1254.csv"]
    assert "时间 (s)".encode("gbk") in raw["wps_spreadsheets_zh_cn_creep_gbk.csv"]
    assert "周波数".encode("shift_jis") in raw["origin_ja_jp_label_rows_frf.csv"]
    assert raw["pandas_to_csv_zh_cn_force_turning.csv"].startswith(b"\xef\xbb\xbf,")
    assert b"\r\nChecksum,0x" in raw["afm_workshop_tt2_force_footer_checksum.csv"]
    assert b"\nCRC32: " in raw["madlib_nanodrive_log_crc_footer.txt"].replace(b"\r", b"")
    assert b"\n# md5: " in raw["python_csv_units_row_md5_footer_frf.csv"]
    sweep = raw["pyvisa_sr865_descending_unwrapped_phase.csv"].decode().splitlines()[5:]
    phase = [float(line.split(",")[2]) for line in sweep]
    freq = [float(line.split(",")[0]) for line in sweep]
    assert min(phase) < -360 and freq == sorted(freq, reverse=True)
