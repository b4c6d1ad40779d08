"""Archives and binary vendor files that never hang, blow up memory or crash (issue 15).

Every hostile file is built in tmp_path from a real file; each must end in a DataError
that names the file (``archive.zip!member`` inside an archive) and the reason.  The
properties that are time and memory are checked in a child process with an address
space limit and a timeout, so a regression fails instead of taking the machine down.
"""

import json
import os
import re
import shutil
import struct
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest

import afmid
from afmid import DataError
from afmid.io import limits, read_any
from conftest import DATASETS, ROOT, SHARED_REAL, TEST_DATA

SWEEP = DATASETS / "frq-sweep001.dat"                 # Nanonis PLL sweep (text)
JPK = DATASETS / "fmt-jpk-fd_spot3-0192.jpk-force"     # read by afmid's JPK reader
JPK_CREEP = DATASETS / "fmt-jpk-sr_cell1-0008.jpk-force"   # read through afmformats
NID = DATASETS / "thermal.nid"
BRUKER = TEST_DATA / "BrukerReader_ForceCurve_Sapphire_TAP525.001"
BRUKER_MAP = SHARED_REAL / "force_curves" / "20200903_Egel2.0_00023.spm"
IBW = TEST_DATA / "fmt-igor-fd_SiN_FD_plot.ibw"
TND = TEST_DATA / "jpk-thermal-noise-head.tnd"
MEMORY_LIMIT = 1536 << 20          # 1.5 GiB of address space for the child
SEGMENT = "segments/0/segment-header.properties"


def _raises(path, match, *, reader=read_any, source=None, **options):
    """The DataError of reading ``path``; its message names ``source`` (default: the file)."""
    with pytest.raises(DataError, match=match) as info:
        reader(path, **options)
    assert str(source or path) in str(info.value)
    assert "/tmp/tmp" not in str(info.value).replace(str(path), "")
    return info.value


# --------------------------------------------------------------------------- builders

def _zip(path, members: dict, method=zipfile.ZIP_DEFLATED) -> Path:
    with zipfile.ZipFile(path, "w", method) as zf:
        for name, data in members.items():
            zf.writestr(name, data)
    return path


def _patch_headers(path, local_offset, central_offset, fmt, value):
    """Write ``value`` into the first member's local and central zip headers."""
    data = bytearray(path.read_bytes())
    struct.pack_into(fmt, data, local_offset, value)
    struct.pack_into(fmt, data, data.rfind(b"PK\x01\x02") + central_offset, value)
    path.write_bytes(bytes(data))
    return path


def _declaring(path, size, *, actual=1 << 20):
    """A one-member zip of ``actual`` zero bytes whose headers declare ``size``."""
    _zip(path, {"zeros.csv": bytes(actual)})
    return _patch_headers(path, 22, 24, "<I", size)


def _rewrite_jpk(source, target, edit) -> Path:
    """A copy of the JPK archive ``source`` with ``edit(name, bytes) -> bytes`` applied."""
    with zipfile.ZipFile(source) as zin, \
            zipfile.ZipFile(target, "w", zipfile.ZIP_DEFLATED) as zout:
        for info in zin.infolist():
            zout.writestr(info.filename, edit(info.filename, zin.read(info)))
    return target


def _set_num_points(text: bytes, value: str) -> bytes:
    return re.sub(rb"(force-segment-header\.num-points=)\d+", b"\\g<1>" + value.encode(), text)


def _bruker_with(tmp_path, key, value, *, source=BRUKER, section="Ciao force image list"):
    """The NanoScope file with the first ``\\key:`` of the first ``\\*section`` set to
    ``value``."""
    raw = source.read_bytes()
    start = raw.find(b"\\*" + section.encode())
    pattern = rb"(\\" + re.escape(key.encode()) + rb": )[^\r\n]*"
    tail, done = re.subn(pattern, lambda m: m.group(1) + value.encode(), raw[start:], count=1)
    assert start >= 0 and done == 1, key
    path = tmp_path / f"bad{source.suffix}"
    path.write_bytes(raw[:start] + tail)
    return path


def _nid_with(tmp_path, key, value):
    raw = NID.read_bytes()
    marker = raw.find(b"#!")
    header, done = re.subn(rb"(?m)^(" + re.escape(key.encode()) + rb"=)[^\r\n]*",
                           lambda m: m.group(1) + value.encode(), raw[:marker], count=1)
    assert done == 1, key
    path = tmp_path / "bad.nid"
    path.write_bytes(header + raw[marker:])
    return path


# --------------------------------------------------------------------------- zip members

def test_member_errors_name_the_archive_and_member_with_line(tmp_path):
    lines = SWEEP.read_text(encoding="latin-1").splitlines(keepends=True)
    row = next(i for i, line in enumerate(lines) if re.match(r"\s*[-\d]", line)) + 5
    lines[row] = re.sub(r"^(\s*\S+)", r"\1x", lines[row])    # a non-numeric first cell
    archive = _zip(tmp_path / "archive.zip", {"data/frf.dat": "".join(lines)})
    error = _raises(archive, "non-numeric", reader=afmid.read_frf,
                    source=f"{archive}!data/frf.dat")
    assert error.source == f"{archive}!data/frf.dat"
    assert error.line == row + 1


def test_records_in_an_archive_name_the_member(tmp_path):
    archive = _zip(tmp_path / "a.zip", {"sweep.dat": SWEEP.read_bytes()})
    frf = afmid.read_frf(archive)
    assert frf.meta["source"] == f"{archive}!sweep.dat"
    np.testing.assert_allclose(frf.response, afmid.read_frf(SWEEP).response, rtol=1e-12)


@pytest.mark.parametrize("flaw, match", [
    ("encrypted", "encrypted"),
    ("method 99", "compression method"),
    ("bad CRC", "CRC"),
    ("corrupt deflate", "corrupt"),
])
def test_unreadable_members_are_data_errors(tmp_path, flaw, match):
    method = zipfile.ZIP_STORED if flaw == "bad CRC" else zipfile.ZIP_DEFLATED
    archive = _zip(tmp_path / "x.zip", {"frf.dat": SWEEP.read_bytes()}, method)
    if flaw == "encrypted":
        _patch_headers(archive, 6, 8, "<H", 0x1)
    elif flaw == "method 99":
        _patch_headers(archive, 8, 10, "<H", 99)
    else:
        data = bytearray(archive.read_bytes())
        data[30 + len("frf.dat") + 200] ^= 0xFF       # a byte of the member's data
        archive.write_bytes(bytes(data))
    _raises(archive, match, source=f"{archive}!frf.dat")


def test_a_truncated_archive_is_a_data_error(tmp_path):
    whole = _zip(tmp_path / "whole.zip", {"frf.dat": SWEEP.read_bytes()}).read_bytes()
    cut = tmp_path / "cut.zip"
    cut.write_bytes(whole[:len(whole) // 2])
    _raises(cut, "zip|format|readable")


def test_a_member_declaring_more_than_the_cap_is_refused_before_inflating(tmp_path):
    bomb = _declaring(tmp_path / "bomb.zip", 3_700_000_000)
    error = _raises(bomb, "cap", source=f"{bomb}!zeros.csv")
    assert "3700000000 bytes" in str(error) and str(limits.MEMBER_CAP) in str(error)


def test_a_member_larger_than_it_declares_fails_its_check(tmp_path):
    liar = _declaring(tmp_path / "liar.zip", 1000, actual=8 << 20)
    _raises(liar, "CRC|corrupt", source=f"{liar}!zeros.csv")


def test_the_archive_cap_bounds_all_members_together(tmp_path, monkeypatch):
    archive = _zip(tmp_path / "many.zip", {f"m{i}.dat": SWEEP.read_bytes() for i in range(4)})
    monkeypatch.setattr(limits, "ARCHIVE_CAP", 3 * SWEEP.stat().st_size)
    _raises(archive, "for one archive", source=f"{archive}!m3.dat")


def test_a_stream_stops_at_the_cap(tmp_path):
    archive = _zip(tmp_path / "z.zip", {"zeros.csv": bytes(4 << 20)})
    with zipfile.ZipFile(archive) as zf:
        info = zf.getinfo("zeros.csv")
        info.file_size = 1 << 20          # the cap check must not rely on the declaration
        with pytest.raises(DataError, match="more than afmid's cap"):
            for _ in limits.iter_member(zf, info, archive, limit=(1 << 20) - 1):
                pass


def _nest(tmp_path, depth) -> Path:
    inner = _zip(tmp_path / "level0.zip", {"sweep.dat": SWEEP.read_bytes()})
    for level in range(1, depth):
        outer = tmp_path / f"level{level}.zip"
        with zipfile.ZipFile(outer, "w") as zf:
            zf.write(inner, inner.name)
        inner = outer
    return inner


def test_nested_archives_within_the_depth_limit_are_read(tmp_path):
    path = _nest(tmp_path, limits.MAX_ZIP_DEPTH)
    frf = afmid.read_frf(path)
    assert frf.meta["source"].count("!") == limits.MAX_ZIP_DEPTH
    assert frf.meta["source"].startswith(f"{path}!level")


def test_nesting_deeper_than_the_limit_is_a_data_error(tmp_path):
    path = _nest(tmp_path, 10)
    error = _raises(path, "nested more than")
    assert error.source.count("!") == limits.MAX_ZIP_DEPTH
    assert "/tmp/tmp" not in error.source.replace(str(tmp_path), "")


# --------------------------------------------------------------------------- special files

def test_a_fifo_is_refused_without_opening_it(tmp_path):
    fifo = tmp_path / "stream.csv"
    os.mkfifo(fifo)
    _raises(fifo, "FIFO")          # opening it for read would block this test forever


def test_a_link_to_a_device_named_like_a_jpk_file_is_refused(tmp_path):
    link = tmp_path / "x.jpk-force"
    link.symlink_to("/dev/zero")
    _raises(link, "not a regular file", reader=afmid.read_force_curves)
    from afmid.io import vendor
    with pytest.raises(DataError, match="not a regular file"):
        vendor.force_curves_part(link, [0])


# --------------------------------------------------------------------------- JPK

def test_absurd_num_points_is_refused_before_allocating(tmp_path):
    bad = _rewrite_jpk(JPK, tmp_path / "absurd.jpk-force", lambda name, data:
                       _set_num_points(data, "1000000000000") if name == SEGMENT else data)
    error = _raises(bad, "num-points 1000000000000", reader=afmid.read_force_curves,
                    source=f"{bad}!segments/0/channels/")
    assert "cap" in str(error)


def test_a_member_larger_than_num_points_is_refused(tmp_path):
    def grow(name, data):
        return data * 50 if name == "segments/1/channels/vDeflection.dat" else data
    bad = _rewrite_jpk(JPK, tmp_path / "big.jpk-force", grow)
    size = zipfile.ZipFile(JPK).getinfo("segments/1/channels/vDeflection.dat").file_size
    error = _raises(bad, "num-points", reader=afmid.read_force_curves,
                    source=f"{bad}!segments/1/channels/vDeflection.dat")
    assert f"{50 * size} bytes" in str(error) and f"{size} bytes" in str(error)


@pytest.mark.parametrize("value", ["-3", "2.5e3", "many"])
def test_non_count_num_points_is_a_data_error(tmp_path, value):
    bad = _rewrite_jpk(JPK, tmp_path / "odd.jpk-force", lambda name, data:
                       _set_num_points(data, value) if name == SEGMENT else data)
    _raises(bad, "not a count", reader=afmid.read_force_curves, source=f"{bad}!{SEGMENT}")


def test_a_non_finite_scale_is_a_data_error(tmp_path):
    def edit(name, data):
        if name != SEGMENT:
            return data
        return re.sub(rb"(channel\.height\.data\.encoder\.scaling\.multiplier=)\S+",
                      rb"\g<1>NaN", data)
    bad = _rewrite_jpk(JPK, tmp_path / "nan.jpk-force", edit)
    _raises(bad, "not a finite number", reader=afmid.read_force_curves,
            source=f"{bad}!{SEGMENT}")


def test_an_encrypted_jpk_member_is_a_data_error_naming_it(tmp_path):
    path = tmp_path / "locked.jpk-force"
    shutil.copy(JPK, path)
    data = bytearray(path.read_bytes())
    with zipfile.ZipFile(JPK) as zf:
        info = zf.getinfo("segments/0/channels/height.dat")
    central = next(i for i in _all(data, b"PK\x01\x02")
                   if data[i + 46:i + 46 + len(info.filename)] == info.filename.encode())
    for offset in (info.header_offset + 6, central + 8):
        data[offset] |= 0x1                    # the 'encrypted' flag bit
    path.write_bytes(bytes(data))
    error = _raises(path, "encrypted", reader=afmid.read_force_curves)
    assert info.filename in str(error)


def _all(data, needle):
    start = data.find(needle)
    while start >= 0:
        yield start
        start = data.find(needle, start + 1)


def test_afmformats_gets_a_jpk_file_only_after_its_sizes_are_checked(tmp_path):
    """A creep record goes to afmformats, which would allocate num-points samples."""
    with zipfile.ZipFile(JPK_CREEP) as zf:
        header = next(n for n in zf.namelist() if n.endswith("segment-header.properties"))
    bad = _rewrite_jpk(JPK_CREEP, tmp_path / "absurd.jpk-force", lambda name, data:
                       _set_num_points(data, "1000000000000") if name == header else data)
    _raises(bad, "num-points 1000000000000", reader=afmid.read_creep)


@pytest.mark.parametrize("name", ["renamed.zip", "renamed.csv", "renamed"])
def test_a_jpk_file_is_recognised_by_its_content(tmp_path, name):
    path = tmp_path / name
    shutil.copy(JPK, path)
    curve, reference = afmid.read_force_curve(path), afmid.read_force_curve(JPK)
    assert curve.meta["source"] == str(path)
    np.testing.assert_allclose(curve.approach.deflection, reference.approach.deflection,
                               rtol=1e-12)


def test_a_renamed_jpk_creep_record_reaches_afmformats_under_its_name(tmp_path):
    path = tmp_path / "creep.zip"
    shutil.copy(JPK_CREEP, path)
    trace = afmid.read_creep(path)
    assert trace.meta["source"] == str(path)
    np.testing.assert_allclose(trace.y, afmid.read_creep(JPK_CREEP).y, rtol=1e-12)


# --------------------------------------------------------------------------- NanoScope

@pytest.mark.parametrize("value", ["inf", "nan", "-5", "1e300", "99999999999999"])
def test_bruker_data_offset_must_be_a_byte_count_inside_the_file(tmp_path, value):
    bad = _bruker_with(tmp_path, "Data offset", value)
    _raises(bad, "Data offset|after the end of the file", reader=afmid.read_force_curves)


@pytest.mark.parametrize("key, value, match", [
    ("Data length", "nan", "Data length"),
    ("Data length", "4294967296000", "do not hold|after the end"),
    ("Samps/line", "1000000000000 512", "do not hold"),
    ("Samps/line", "inf 512", "Samps/line"),
    ("@4:Z scale", "V [Sens. DeflSens] (inf V/LSB) 1 V", "finite non-zero"),
])
def test_bruker_sizes_and_scales_are_checked(tmp_path, key, value, match):
    bad = _bruker_with(tmp_path, key, value)
    _raises(bad, match, reader=afmid.read_force_curves)


@pytest.mark.skipif(not BRUKER_MAP.is_file(), reason="shared real data not present")
@pytest.mark.parametrize("value", ["inf", "1e12", "0"])
def test_bruker_map_grid_is_checked(tmp_path, value):
    bad = _bruker_with(tmp_path, "Number of lines", value, source=BRUKER_MAP,
                       section="Ciao image list")
    _raises(bad, "Number of lines|do not hold", reader=afmid.read_force_curves)


# --------------------------------------------------------------------------- Nanosurf

@pytest.mark.parametrize("key, value, match", [
    ("Points", "lots", "Points"),
    ("Points", "1e12", "Points"),
    ("SaveBits", "sixteen", "SaveBits"),
    ("Dim0Range", "nan", "Dim0Range"),
    ("Dim2Range", "fast", "Dim2Range"),
    ("SaveOrder", "Sideways", "SaveOrder"),
    ("Dim2Unit", "furlong/fortnight", "furlong"),
])
def test_nid_header_fields_are_checked(tmp_path, key, value, match):
    bad = _nid_with(tmp_path, key, value)
    _raises(bad, match, reader=afmid.read_thermal)


# --------------------------------------------------------------------------- CLI

def _cli(*args, timeout=120):
    return subprocess.run([sys.executable, "-m", "afmid", *map(str, args)], cwd=ROOT,
                          capture_output=True, text=True, timeout=timeout)


def test_inspect_reports_every_file_and_a_truncated_ibw_in_one_line(tmp_path):
    truncated = tmp_path / "cut.ibw"
    truncated.write_bytes(IBW.read_bytes()[:20000])
    bomb = _declaring(tmp_path / "bomb.zip", 3_700_000_000)
    done = _cli("inspect", SWEEP, truncated, bomb, TND)
    assert done.returncode == 1
    errors = done.stderr.strip().splitlines()
    assert len(errors) == 2 and len(done.stderr) < 2000, done.stderr[:2000]
    assert str(truncated) in errors[0] and f"{bomb}!zeros.csv" in errors[1]
    for path in (SWEEP, truncated, bomb, TND):
        assert str(path) in done.stdout
    assert done.stdout.count("cannot read") == 2


# --------------------------------------------------------------------------- time and memory

_CHILD = """
import json, resource, sys, time
resource.setrlimit(resource.RLIMIT_AS, ({limit}, {limit}))
from afmid import DataError
from afmid.io import read_any
out = {{}}
for path in sys.argv[1:]:
    start = time.perf_counter()
    try:
        read_any(path)
        result = "read"
    except DataError as exc:
        result = str(exc)
    except BaseException as exc:
        result = "RAW " + type(exc).__name__ + ": " + str(exc)[:300]
    out[path] = [result, time.perf_counter() - start]
print(json.dumps(out))
"""


@pytest.fixture(scope="module")
def hostile(tmp_path_factory):
    """{case: (file, its result in a memory-limited child, seconds)}."""
    tmp = tmp_path_factory.mktemp("hostile")
    files = {"declared 3.7 GB": _declaring(tmp / "bomb.zip", 3_700_000_000),
             "declared 4 GB minus 1": _declaring(tmp / "bomb4.zip", (1 << 32) - 1),
             "lies: 64 MB of zeros": _declaring(tmp / "liar.zip", 1000, actual=64 << 20),
             "fifo": tmp / "pipe.csv", "dev zero": tmp / "x.jpk-force",
             "jpk 1e12 points": _rewrite_jpk(
                 JPK, tmp / "absurd.jpk-force",
                 lambda n, d: _set_num_points(d, "1000000000000") if n == SEGMENT else d),
             "nested 10": _nest(tmp, 10)}
    os.mkfifo(files["fifo"])
    files["dev zero"].symlink_to("/dev/zero")
    script = _CHILD.format(limit=MEMORY_LIMIT)
    done = subprocess.run([sys.executable, "-c", script, *map(str, files.values())],
                          capture_output=True, text=True, timeout=120, cwd=ROOT)
    assert done.returncode == 0, done.stderr[-2000:]
    results = json.loads(done.stdout)
    return {case: (path, *results[str(path)]) for case, path in files.items()}


@pytest.mark.parametrize("case, match", [
    ("declared 3.7 GB", "3700000000 bytes"), ("declared 4 GB minus 1", "cap"),
    ("lies: 64 MB of zeros", "CRC|corrupt"), ("fifo", "FIFO"),
    ("dev zero", "character device"), ("jpk 1e12 points", "num-points"),
    ("nested 10", "nested"),
])
def test_hostile_files_end_quickly_in_bounded_memory(hostile, case, match):
    path, result, seconds = hostile[case]
    assert not result.startswith("RAW") and result != "read", result
    assert re.search(match, result), result
    assert str(path) in result
    assert seconds < 10, f"{case}: {seconds:.1f} s"


def test_inspect_reports_a_reader_bug_as_one_file_failing(tmp_path, monkeypatch):
    from afmid.io import inspect, recipes

    def broken(path, kind, **_):
        raise ZeroDivisionError("a reader bug")
    bug = _zip(tmp_path / "bug.zip", {"sweep.dat": SWEEP.read_bytes()})
    patched = [recipes.Recipe(r.name, r.description, r.detect, broken) if r.name == "zip"
               else r for r in recipes.RECIPES]
    monkeypatch.setattr(recipes, "RECIPES", patched)
    bad, good = inspect.inspect_file(bug), inspect.inspect_file(SWEEP)
    assert not bad["ok"] and bad["internal"] and "ZeroDivisionError" in bad["error"]
    assert str(bug) in bad["error"] and "\n" not in bad["error"]
    assert good["ok"]


@pytest.mark.parametrize("key, value", [
    ("Scan Size", " " * 200_000 + "1" * 200_000 + " x"),
    ("Scan Size", "1" * 400_000 + "x"),
    ("@4:Z scale", "V " + " " * 400_000 + "x"),
    ("@4:Image Data", "S " + "[" * 200_000 + '"' * 200_000),
])
def test_long_nanoscope_header_values_read_in_linear_time(tmp_path, key, value):
    """Header patterns that backtracked from every space, digit or unclosed bracket took
    seconds per 10 kB; a 400 kB value now costs milliseconds."""
    if key == "Scan Size":          # a Force Volume map's height image
        if not BRUKER_MAP.exists():
            pytest.skip("../shared/data/real Force Volume map absent")
        path = _bruker_with(tmp_path, key, value, source=BRUKER_MAP, section="Ciao image list")
    else:
        path = _bruker_with(tmp_path, key, value)
    done = subprocess.run([sys.executable, "-c", _CHILD.format(limit=MEMORY_LIMIT), str(path)],
                          capture_output=True, text=True, timeout=60, cwd=ROOT)
    assert done.returncode == 0, done.stderr[-2000:]
    result, seconds = json.loads(done.stdout)[str(path)]
    assert not result.startswith("RAW"), result
    assert seconds < 2, f"{seconds:.1f} s"
