"""The native JPK reader (afmid.io.jpk) against afmformats on every real JPK force file."""

import sys
import zipfile

import numpy as np
import pytest

import afmid
from afmid.errors import DataError
from afmid.io import jpk, read_any, vendor

from conftest import DATASETS, SHARED_REAL, TEST_DATA

FORCE_FILES = [DATASETS / "fmt-jpk-fd_spot3-0192.jpk-force",
               TEST_DATA / "fmt-jpk-fd_2020.02.07-16.29.05.036.jpk-qi-data",
               TEST_DATA / "fmt-jpk-fd_flipsign_2015.05.22-15.31.49.352.jpk-force"]
FORCE_FILES += [SHARED_REAL / "force_curves" / name for name in
                ("fmt-jpk-fd_map2x2_extracted.jpk-force-map",
                 "map-data-2022.10.29-12.27.34.564.jpk-force-map",
                 "fmt-jpk-fd_qi-data-2021.04.13.jpk-qi-series")
                if (SHARED_REAL / "force_curves" / name).exists()]
META_KEYS = ("spring_constant", "invols", "position_x", "position_y", "grid_index_x",
             "grid_index_y", "enum", "curve_index", "modality", "instrument", "z_convention",
             "warnings", "columns")


def through_afmformats(path):
    try:
        raw, placeholders = vendor._load_raw(path)
        return [vendor._force_curve(d, path, placeholders, i, len(raw))
                for i, d in enumerate(raw)]
    finally:
        vendor._close_archives(path)        # afmformats keeps its archives open


@pytest.mark.parametrize("path", FORCE_FILES, ids=lambda p: p.name)
def test_native_reader_gives_what_afmformats_gives(path):
    native, reference = vendor._native_jpk(path)[1], through_afmformats(path)
    assert len(native) == len(reference)
    for ours, theirs in zip(native, reference):
        for name in ("approach", "retract"):
            a, b = getattr(ours, name), getattr(theirs, name)
            for attr in ("z", "deflection", "time"):
                np.testing.assert_allclose(getattr(a, attr), getattr(b, attr), rtol=1e-13,
                                           atol=1e-13 * np.max(np.abs(getattr(b, attr))))
        for key in META_KEYS:
            assert same(ours.meta.get(key), theirs.meta.get(key)), key
        for key, value in ours.meta["header"].items():      # every name we give, theirs too
            assert same(value, theirs.meta["header"][key]), key


def same(ours, theirs):
    if isinstance(theirs, float):
        return ours == pytest.approx(theirs, rel=1e-12)
    return ours == theirs


def test_jpk_force_files_need_no_afmformats(monkeypatch):
    monkeypatch.setitem(sys.modules, "afmformats", None)    # importing it now fails
    curve = afmid.read_force_curve(DATASETS / "fmt-jpk-fd_spot3-0192.jpk-force")
    assert curve.spring_constant == pytest.approx(0.043493666407368466)
    assert "afmid reader" in curve.meta["format"]


@pytest.mark.parametrize("path", [DATASETS / "fmt-jpk-sr_cell1-0008.jpk-force",
                                  TEST_DATA / "fmt-jpk-cl_calibration_force-save-2015.02.04-"
                                  "11.25.21.294.jpk-force"], ids=["relaxation", "uncalibrated"])
def test_what_the_native_reader_leaves_goes_to_afmformats(path):
    with pytest.raises(jpk.Unsupported):
        jpk.read(path)
    assert "via afmformats" in read_any(path)[1][0].meta["format"]


def test_a_broken_archive_is_a_data_error_naming_the_file(tmp_path):
    path = tmp_path / "broken.jpk-force"
    path.write_bytes(b"PK\x03\x04 not really a zip")
    with pytest.raises(DataError, match="not a readable JPK archive") as info:
        afmid.read_force_curve(path)
    assert "broken.jpk-force" in str(info.value)
    member_missing = tmp_path / "empty.jpk-force"
    with zipfile.ZipFile(member_missing, "w") as zf:
        zf.writestr("header.properties", "type=force-scan-series\n")
    with pytest.raises(DataError):
        afmid.read_force_curve(member_missing)


def test_properties_parser_handles_escapes_continuations_and_comments():
    text = (b"#Sat Oct 29 12:27:44 CEST 2022\n! another comment\n"
            b"a.time=2022-10-29 12\\:27\\:34.564 +0200\n"
            b"b.unicode=15\\u00B5m internal\n"
            b"c.long=one \\\n    two\n"
            b"d.empty=\n"
            b"e.colon:value\n")
    props = jpk.parse_properties(text)
    assert props == {"a.time": "2022-10-29 12:27:34.564 +0200", "b.unicode": "15\u00b5m internal",
                     "c.long": "one two", "d.empty": "", "e.colon": "value"}


def test_a_map_is_read_curve_by_curve_when_asked(monkeypatch):
    path = TEST_DATA / "fmt-jpk-fd_2020.02.07-16.29.05.036.jpk-qi-data"
    whole = afmid.read_force_curves(path)
    read = []
    original = jpk._curve
    monkeypatch.setattr(jpk, "_curve", lambda a, t, prefix: read.append(prefix) or
                        original(a, t, prefix))
    try:
        count, (curve,) = vendor.force_curves_part(path, [2])
    finally:
        jpk.close_kept()            # a batch worker keeps the archive; fit_many closes it
    assert count == 4 and read == ["index/0/", "index/2/"]    # the layout check, then 2
    assert curve.meta["curve_index"] == 2 and curve.meta["grid_index_x"] == 2
    np.testing.assert_array_equal(curve.approach.deflection, whole[2].approach.deflection)
    assert vendor.force_curves_part(DATASETS / "fmt-jpk-sr_cell1-0008.jpk-force", [0]) is None
