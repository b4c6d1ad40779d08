"""fit_many's worker processes are forked from the caller: nothing that holds an open file
(afmformats' cached JPK zip archives) or a file's old contents (fit_many's curve cache)
may travel into them, nor a lock held by a thread of the parent."""

import os
import shutil
import sys
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor

import numpy as np
import pandas as pd
import pytest

import afmid
from afmid.force import batch, fit_many
from afmid.io import read_force_curves
from afmid.io import vendor

from conftest import SHARED_REAL, TEST_DATA

QI_MAP = TEST_DATA / "fmt-jpk-fd_2020.02.07-16.29.05.036.jpk-qi-data"
MAP_4X4 = SHARED_REAL / "force_curves" / "map-data-2022.10.29-12.27.34.564.jpk-force-map"
MAP_2X2 = SHARED_REAL / "force_curves" / "fmt-jpk-fd_map2x2_extracted.jpk-force-map"
linux_fork = pytest.mark.skipif(not sys.platform.startswith("linux"),
                                reason="fork start method and /proc/self/fd")


def open_descriptors(path):
    """This process's file descriptors open on ``path``."""
    target, found = os.path.realpath(path), []
    for fd in os.listdir("/proc/self/fd"):
        try:
            if os.readlink(f"/proc/self/fd/{fd}") == target:
                found.append(int(fd))
        except OSError:          # the descriptor listdir itself used, closed since
            pass
    return found


def curve_arrays(path):
    return [np.concatenate([s.z for s in c.segments] + [s.deflection for s in c.segments])
            for c in read_force_curves(path)]


def read_repeatedly(path, times):
    """What a fit_many worker does: read the file (here several times, to overlap with the
    other worker's reads)."""
    return [curve_arrays(path) for _ in range(times)]


@linux_fork
def test_reading_a_jpk_file_leaves_no_handle_open():
    from afmformats.formats.fmt_jpk.jpk_reader import ArchiveCache

    assert len(read_force_curves(QI_MAP)) == 4
    assert open_descriptors(QI_MAP) == []
    assert not [k for k in ArchiveCache.open_archives if os.path.samefile(k, QI_MAP)]


@linux_fork
def test_workers_forked_after_the_parent_read_a_map_read_it_intact():
    expected = curve_arrays(QI_MAP)          # the parent reads first, then forks workers
    with ProcessPoolExecutor(2) as pool:
        futures = [pool.submit(read_repeatedly, QI_MAP, 8) for _ in range(2)]
        results = [f.result() for f in futures]   # an inherited zip raises BadZipFile here
    for reads in results:
        for curves in reads:
            assert len(curves) == len(expected)
            for got, want in zip(curves, expected):
                np.testing.assert_array_equal(got, want)


@linux_fork
@pytest.mark.skipif(not MAP_4X4.is_file() or not MAP_2X2.is_file(),
                    reason="../shared/data/real force maps not present")
def test_fit_many_default_pool_after_the_parent_read_the_maps(monkeypatch):
    """The reported failure: maps read by the caller, then fitted on the default process
    pool; two workers re-reading the same map shared the caller's zip file offset."""
    monkeypatch.setattr(os, "cpu_count", lambda: 2)     # two workers, whatever the host
    paths = [str(MAP_4X4), str(MAP_2X2)]
    clean = fit_many(paths, "dmt", tip_radius=5e-6)     # the parent has not read them yet
    for _ in range(3):
        for path in paths:
            read_force_curves(path)
        table = fit_many(paths, "dmt", tip_radius=5e-6)
        assert list(table["error"]) == list(clean["error"])
        pd.testing.assert_frame_equal(table, clean)


def test_a_replaced_file_is_read_again_not_answered_from_a_cache(tmp_path):
    """Neither afmformats' open archive nor fit_many's curve cache may serve a file's
    old contents after the file was replaced (a new export under the same name)."""
    path = tmp_path / "scan.jpk-qi-data"
    shutil.copy(QI_MAP, path)
    with ThreadPoolExecutor(1) as pool:       # the curve cache of this very process
        assert len(fit_many([path], tip_radius=20e-9, executor=pool)) == 4
    assert len(read_force_curves(path)) == 4
    single = TEST_DATA / "fmt-jpk-fd_flipsign_2015.05.22-15.31.49.352.jpk-force"
    shutil.copy(single, tmp_path / "new")
    os.replace(tmp_path / "new", path)        # same name, other file: one curve
    assert len(read_force_curves(path)) == 1
    with ThreadPoolExecutor(1) as pool:
        assert len(fit_many([path], tip_radius=20e-9, executor=pool)) == 1
    assert len(fit_many([path], tip_radius=20e-9)) == 1      # forked workers too


@linux_fork
@pytest.mark.parametrize("module, lock", [(batch, "_CACHE_LOCK"), (vendor, "_READ_LOCK")])
def test_a_child_forked_while_a_thread_holds_the_lock_can_take_it(module, lock):
    with getattr(module, lock):               # as a parent thread mid-read at the fork
        pid = os.fork()
        if pid == 0:                          # the child: no one there will release it
            os._exit(0 if getattr(module, lock).acquire(timeout=5) else 1)
    _, status = os.waitpid(pid, 0)
    assert os.waitstatus_to_exitcode(status) == 0


def test_a_corrupt_record_is_a_data_error_naming_the_file(tmp_path):
    """A data channel that fails its checksum (read by afmformats only when the arrays
    are taken) is a DataError naming the file, not a bare BadZipFile/zlib.error, by
    either reader."""
    import struct
    import zipfile

    source = TEST_DATA / "fmt-jpk-fd_flipsign_2015.05.22-15.31.49.352.jpk-force"
    raw = bytearray(source.read_bytes())
    with zipfile.ZipFile(source) as archive:
        info = archive.getinfo("segments/0/channels/height.dat")
    name_len, extra_len = struct.unpack("<HH", raw[info.header_offset + 26:
                                                   info.header_offset + 30])
    start = info.header_offset + 30 + name_len + extra_len
    for offset in range(start + 100, start + info.compress_size - 100, 997):
        raw[offset] ^= 0xFF                       # damage the deflated samples
    path = tmp_path / "corrupt.jpk-force"
    path.write_bytes(bytes(raw))
    with pytest.raises(afmid.DataError,                 # afmid's own JPK reader
                       match=r"corrupt\.jpk-force: not a readable JPK archive .*"
                             r"(Bad CRC-32|zlib|Error -3)"):
        read_force_curves(path)
    with pytest.raises(afmid.DataError,                 # afmformats, as for creep records
                       match=r"corrupt\.jpk-force: afmformats could not read record 0 .*"
                             r"(Bad CRC-32|zlib\.error)"):
        vendor._load(path, "force")
