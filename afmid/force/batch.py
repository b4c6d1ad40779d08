"""Many force curves at once: parallel fits, one results row per curve, streamed to CSV.

:func:`fit_many` fits every curve of many files (or force maps, one row per pixel)
on local processes by default, on any :class:`concurrent.futures.Executor`, or on a
``dask.distributed`` Client.  Rows are appended to ``results_path`` as they finish,
so an interrupted batch keeps every row done and ``resume=True`` continues it.
:func:`plot_map` draws one column of the table on the map grid.

A task lost with its worker (killed, out of memory, a broken pool, a result that cannot
travel) is not the data's fault: it is run again on a fresh pool, then alone in a
worker of its own, split down to single curves, so that only a curve that kills its
worker every time ends as an error row (``error_kind`` "worker", which ``resume``
retries).  Workers of afmid's own pools exit when the parent process dies.
"""

from __future__ import annotations

import csv
import math
import os
import sys
import threading
import time
from collections import deque
from pathlib import Path

from ..errors import AfmidError, DataError, FitError

__all__ = ["fit_many", "plot_map", "check_tilts"]

_GRID = ("position_x", "position_y", "grid_index_x", "grid_index_y")
_FSYNC_INTERVAL = 1.0     # s between fsyncs of the results file (every chunk is written whole)
_CHUNK = 128              # curves per task at most for the stacked fits (force.vectorised)
_LOST_ALONE_LIMIT = 2     # losses of a curve alone in a worker before it is an error row
_PARENT_POLL = 0.5        # s between a worker's checks that its parent is alive
_PARTIAL_LIMIT = 1 << 20  # bytes: a partial last record longer than this is not one
# the columns read back as text, whatever they look like (names such as 0001 or NA)
_TEXT_COLUMNS = ("file", "warnings", "error", "error_kind")


# --------------------------------------------------------------------------- worker side

def _result_row(path, index, curve, fit, stiffness) -> dict:
    """The one place a fit becomes a results row: the file, the map position, every
    parameter and its stderr, forces, k_s and quality flags."""
    row = {"file": str(path), "curve": index}
    for key in ("position_x", "position_y", "grid_index_x", "grid_index_y"):
        if curve.meta.get(key) is not None:
            row[key] = curve.meta[key]
    stderr = fit.stderr         # values and stderr without building lmfit Parameters
    for name, value in fit.values.items():
        row[name] = value
        row[f"{name}_stderr"] = stderr[name]
    row["adhesion_force"] = fit.adhesion_force
    row["pull_off_force"] = fit.pull_off.force if fit.pull_off else None
    # the baseline tilt, compared across a map's curves after the batch (_check_tilts)
    row["tilt"] = fit.data_range.get("baseline_tilt")
    row["tilt_stderr"] = fit.data_range.get("baseline_tilt_stderr")
    for segment, result in (stiffness or {}).items():
        row[f"k_s_{segment}"] = result.value
        row[f"k_s_{segment}_stderr"] = result.stderr
        row[f"k_s_ratio_{segment}"] = result.ratio
    row["converged"] = bool(fit.converged)
    row["n_warnings"] = len(fit.warnings)
    row["warnings"] = " | ".join(fit.warnings)
    row["error"] = ""
    row["error_kind"] = ""
    return row


def _error_kind(exc, default="fit") -> str:
    """Why a curve failed: "data" (the input, DataError), "fit" (FitError, or any other
    error of the fitting code: the same again on a retry) or "worker" (out of memory, an
    OS-level failure: not the data's fault, retried by ``resume``)."""
    if isinstance(exc, DataError):
        return "data"
    if isinstance(exc, FitError):
        return "fit"
    if isinstance(exc, (MemoryError, OSError)):
        return "worker"
    return default


def _error_row(file, index, exc, curve=None, *, kind=None, grid=None) -> dict:
    """The row of a curve (``index``) or file (``index`` None) that failed with ``exc``;
    ``kind``: see :func:`_error_kind` (found from ``exc`` when None); ``grid``: the map
    position of a curve not at hand (else taken from ``curve``)."""
    row = {"file": str(file), "curve": index}
    meta = curve.meta if curve is not None else (grid or {})
    for key in _GRID:
        if meta.get(key) is not None:
            row[key] = meta[key]
    text = _error_text(exc)
    row.update(converged=False, n_warnings=0, warnings="", error=text,
               error_kind=kind or _error_kind(exc))
    return row


def _error_text(exc) -> str:
    text = str(exc) if isinstance(exc, AfmidError) else f"{type(exc).__name__}: {exc}"
    return text or type(exc).__name__


def _fit_curve(file, index, curve, opts) -> dict:
    """Fit one curve; any exception becomes an error row (one bad curve never stops a batch)."""
    from .fit import fit_contact

    try:
        fit = fit_contact(curve, opts["model"], tip_radius=opts["tip_radius"],
                          poisson=opts["poisson"], half_angle=opts["half_angle"])
    except Exception as exc:   # noqa: BLE001 - reported in the row
        return _error_row(file, index, exc, curve)
    return _fitted_row(file, index, curve, fit, opts)


def _fitted_row(file, index, curve, fit, opts) -> dict:
    """The row of a fit (the contact stiffness added with a set-point); an exception there
    becomes an error row, as in :func:`_fit_curve`."""
    from .calibration import contact_stiffness

    try:
        stiffness = None
        if opts["setpoint"] is not None:        # the segments the curve has
            stiffness = contact_stiffness(curve, opts["setpoint"]).segments
        return _result_row(file, index, curve, fit, stiffness)
    except Exception as exc:   # noqa: BLE001 - reported in the row
        return _error_row(file, index, exc, curve)


def _stacked(opts) -> bool:
    """Whether the model's fits run stacked, many curves per call (force.vectorised)."""
    from .vectorised import VECTORISED_MODELS

    return opts["model"] in VECTORISED_MODELS


def _fit_units(units, opts) -> list:
    """Rows of (file, index, curve) triples: the power laws stacked on one array per
    chunk (:func:`~afmid.force.vectorised.fit_contact_many`, the same results as
    fit_contact), the other models curve by curve."""
    if len(units) < 2 or not _stacked(opts):
        return [_fit_curve(file, index, curve, opts) for file, index, curve in units]
    from .vectorised import fit_contact_many

    fits = fit_contact_many([curve for _, _, curve in units], opts["model"],
                            tip_radius=opts["tip_radius"], poisson=opts["poisson"],
                            half_angle=opts["half_angle"])
    return [_error_row(file, index, fit, curve) if isinstance(fit, Exception)
            else _fitted_row(file, index, curve, fit, opts)
            for (file, index, curve), fit in zip(units, fits)]


# Each worker keeps the curves of the last file it read, so a chunk of a map costs no
# re-read when the same worker gets the next chunk; one file per worker at most.  The key
# holds the file's identity (device, inode, size, mtime): a file replaced or rewritten
# since is read again, never answered from the cache.  A forked process starts with an
# empty cache and a free lock (the parent's, e.g. filled by a thread executor, are not
# its own: a lock held by a parent thread at the fork would stay held in the child).
_CACHE: dict = {}
_CACHE_LOCK = threading.Lock()


def _reset_after_fork():
    global _CACHE, _CACHE_LOCK
    _CACHE = {}
    _CACHE_LOCK = threading.Lock()


if hasattr(os, "register_at_fork"):
    os.register_at_fork(after_in_child=_reset_after_fork)


def _file_identity(path):
    try:
        st = os.stat(path)
    except OSError:
        return None           # not cached: the read reports why the file cannot be read
    return st.st_dev, st.st_ino, st.st_size, st.st_mtime_ns


def _load(path, calibration):
    from ..io import read_force_curves

    identity = _file_identity(path)
    key = (str(path), calibration, identity)
    with _CACHE_LOCK:
        if identity is not None and key in _CACHE:
            return _CACHE[key]
    curves = read_force_curves(path, spring_constant=calibration[0], invols=calibration[1])
    with _CACHE_LOCK:
        _CACHE.clear()
        if identity is not None and _file_identity(path) == identity:
            _CACHE[key] = curves      # not if the file changed while it was read
    return curves


def _load_some(path, calibration, indices) -> dict:
    """{index: curve} of the curves ``indices`` of a file.  A JPK or NanoScope map is read
    only for those curves (afmid.io.jpk and afmid.io.nanoscope read a map curve by curve,
    so workers sharing a map each read their part, not all of it); any other file is
    read whole, once per worker (:func:`_load`)."""
    from ..io import vendor

    part = vendor.force_curves_part(path, indices)
    if part is None:
        curves = _load(path, calibration)
        return {i: curves[i] for i in indices}
    return dict(zip(indices, (_calibrated(c, calibration) for c in part[1])))


def _calibrated(curve, calibration):
    if calibration == (None, None):
        return curve
    return curve.with_calibration(spring_constant=calibration[0], invols=calibration[1])


def _count_and_first(path, calibration):
    """(number of curves in a file, its first curve or None), reading a JPK or NanoScope
    map's first curve only."""
    from ..io import vendor

    part = vendor.force_curves_part(path, [0])
    if part is None:
        curves = _load(path, calibration)
        return len(curves), curves[0] if curves else None
    return part[0], _calibrated(part[1][0], calibration)


def _scan_task(path, calibration):
    """(number of curves in a file, None), or (None, the file's error row)."""
    count, _, error = _scan_one(path, calibration)
    return count, error


def _scan_one(path, calibration):
    """(number of curves, first curve, None) of a file, or (None, None, the file's error
    row saying why it cannot be read)."""
    try:
        return (*_count_and_first(path, calibration), None)
    except Exception as exc:   # noqa: BLE001
        return None, None, _error_row(path, None, exc, kind=_error_kind(exc, "data"))


def _scan_fit(paths, calibration, opts, done):
    """:func:`_scan_task` of several files, and the rows of the files that hold one curve
    fitted right here, stacked (a folder of single curves is then read once, not once to
    count and once to fit): ([(count, error, fitted here)], rows).  ``done``: the (file,
    curve) pairs already in the results (resume), not fitted again."""
    done = set(done)
    found, units, rows = [], [], []
    for path in paths:
        count, first, error = _scan_one(path, calibration)
        fitted = error is None and count == 1
        if fitted and (str(path), 0) not in done:
            units.append((str(path), 0, first))
            if len(units) >= _CHUNK:
                rows += _fit_units(units, opts)
                units = []
        found.append((count, error, fitted))
    return found, rows + _fit_units(units, opts)


def _path_task(path, indices, calibration, opts):
    return _paths_task([(path, indices)], calibration, opts)


def _paths_task(groups, calibration, opts):
    """Rows of [(path, curve indices), ...]: the curves of every readable file fitted
    together (stacked for the power laws), an error row per curve of a file that is not."""
    rows, units = [], []
    for path, indices in groups:
        try:
            curves = _load_some(path, calibration, list(indices))
        except Exception as exc:   # noqa: BLE001
            kind = _error_kind(exc, default="data")
            rows += [_error_row(path, i, exc, kind=kind) for i in indices]
            continue
        units += [(str(path), i, curves[i]) for i in indices]
    return rows + _fit_units(units, opts)


def _curve_task(file, index, packed, opts):
    return _curves_task([(file, index, packed)], opts)


def _curves_task(items, opts):
    """Rows of [(file, index, packed curve), ...] (see :func:`_pack`)."""
    rows, units = [], []
    for file, index, packed in items:
        try:
            units.append((file, index, _unpack(packed)))
        except Exception as exc:   # noqa: BLE001
            rows.append(_error_row(file, index, exc))
    return rows + _fit_units(units, opts)


# Data objects are immutable (read-only meta mapping) and do not pickle as they are: a
# curve travels to a process or a cluster as (class, {slot: value}) and is rebuilt
# there slot by slot, an exact copy with no re-validation.

def _slots(cls):
    for klass in cls.__mro__:
        yield from getattr(klass, "__slots__", ())


def _pack(obj):
    from ..data import _DataObject

    if not isinstance(obj, _DataObject):
        return obj
    state = {}
    for slot in _slots(type(obj)):
        if hasattr(obj, slot):
            value = getattr(obj, slot)
            state[slot] = dict(value) if slot == "_meta" else _pack(value)
    return ("afmid-data-object", type(obj), state)


def _unpack(packed):
    import numpy as np
    from types import MappingProxyType

    if not (isinstance(packed, tuple) and len(packed) == 3 and packed[0] == "afmid-data-object"):
        return packed
    _, cls, state = packed
    obj = object.__new__(cls)
    for slot, value in state.items():
        if slot == "_meta":
            continue
        value = _unpack(value)
        if isinstance(value, np.ndarray):
            value.flags.writeable = False
        object.__setattr__(obj, slot, value)
    object.__setattr__(obj, "_meta", MappingProxyType(dict(state.get("_meta", {}))))
    return obj


# --------------------------------------------------------------------------- executors

# Workers of afmid's own pools must not outlive the parent: a parent killed (kill -9,
# an unhandled SIGTERM, the out-of-memory killer) cannot shut its pool down, and the
# orphans would go on fitting, holding memory and files, indefinitely.

def _worker_init(parent_pid, then=None, then_args=()):
    """Initializer of afmid's own worker processes: exit when the parent dies, then run
    ``then(*then_args)`` (the initializer of a user's pool that afmid replaced)."""
    _exit_with_parent(parent_pid)
    if then is not None:
        then(*then_args)


def _exit_with_parent(parent_pid):
    """Linux: the kernel kills this process when its parent dies (PR_SET_PDEATHSIG);
    everywhere: a daemon thread polls the parent and exits (the portable fallback,
    which also covers a parent that died before the signal was asked for)."""
    _ask_parent_death_signal()
    ppid = os.getppid()
    watcher = threading.Thread(target=_watch_parent, args=(parent_pid, ppid), daemon=True,
                               name="afmid-parent-watch")
    watcher.start()


def _ask_parent_death_signal():
    if not sys.platform.startswith("linux"):
        return
    import ctypes
    import signal

    try:
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(1, int(signal.SIGKILL), 0, 0, 0)     # 1: PR_SET_PDEATHSIG
    except (OSError, AttributeError):                    # no prctl: the thread alone
        pass


def _watch_parent(parent_pid, ppid):
    while not _parent_gone(parent_pid, ppid):
        time.sleep(_PARENT_POLL)
    os._exit(1)


def _parent_gone(parent_pid, ppid) -> bool:
    """Whether the process that started the pool is gone.  A dead parent's children are
    handed to another process, so the parent pid changes; a worker forked by a fork
    server (its parent) checks the pool's process itself too."""
    if os.getppid() != ppid:
        return True
    if parent_pid == ppid:
        return False
    try:
        os.kill(parent_pid, 0)
    except ProcessLookupError:
        return True
    except OSError:             # exists, another user's: not ours to judge
        return False
    return False


def _own_pool(workers, like=None):
    """A ProcessPoolExecutor of afmid's own, its workers bound to this process; ``like``:
    a user's process pool to replace (same size, start method and initializer)."""
    from concurrent.futures import ProcessPoolExecutor

    then, then_args, context = None, (), None
    if like is not None:
        then, then_args = getattr(like, "_initializer", None), getattr(like, "_initargs", ())
        context = getattr(like, "_mp_context", None)
    return ProcessPoolExecutor(max_workers=workers, mp_context=context,
                               initializer=_worker_init,
                               initargs=(os.getpid(), then, then_args))


def _is_broken(executor) -> bool:
    """Whether a process pool refuses any further task (a worker died): concurrent.futures
    marks it so, before it fails the futures it held."""
    return bool(getattr(executor, "_broken", False))


class _Runner:
    """submit + wait over a concurrent.futures Executor or a dask Client, with a fresh
    pool for a broken one and a one-worker pool for the tasks to run alone."""

    def __init__(self, executor):
        from concurrent.futures import ProcessPoolExecutor

        self.mine = []              # the pools afmid made here, shut down by close()
        if executor is None:
            executor = self._make(_own_pool(os.cpu_count() or 1))
        self.executor = executor
        self.dask = type(executor).__module__.split(".")[0] == "distributed"
        self.processes = isinstance(executor, ProcessPoolExecutor)
        self.alone = None           # the one-worker pool (process pools only)

    def _make(self, pool):
        self.mine.append(pool)
        return pool

    @property
    def n_workers(self) -> int:
        if self.dask:
            try:
                workers = self.executor.scheduler_info()["workers"].values()
                return max(1, sum(w.get("nthreads", 1) for w in workers))
            except Exception:   # noqa: BLE001
                return os.cpu_count() or 1
        return getattr(self.executor, "_max_workers", None) or os.cpu_count() or 1

    def submit(self, fn, *args, alone=False):
        """A future of ``fn(*args)``; ``alone``: on a worker that runs nothing else, so
        that a lost worker is this task's doing (for a process pool: a one-worker pool
        of its own; other executors lose one task, not the others, with a worker)."""
        self.heal()
        executor = self.executor
        if alone and self.processes:
            if self.alone is None:
                self.alone = self._make(_own_pool(1, like=self.executor))
            executor = self.alone
        if self.dask:
            return executor.submit(fn, *args, pure=False)
        return executor.submit(fn, *args)

    def heal(self):
        """Replace a broken process pool (a worker died) by a fresh pool of afmid's own:
        the broken one takes no task any more.  A user's pool is replaced, not shut down."""
        if self.processes and _is_broken(self.executor):
            old = self.executor
            self.executor = self._make(_own_pool(self.n_workers, like=old))
            self._drop(old)
        if self.alone is not None and _is_broken(self.alone):
            self._drop(self.alone)
            self.alone = None

    def _drop(self, pool):
        if pool in self.mine:
            self.mine.remove(pool)
            pool.shutdown(wait=False, cancel_futures=True)

    def wait_first(self, futures):
        """The futures of ``futures`` done, after waiting for at least one."""
        if self.dask:               # dask futures: polled (no cross-executor wait there)
            while True:
                done = [f for f in futures if f.done()]
                if done:
                    return done
                time.sleep(0.01)
        from concurrent.futures import FIRST_COMPLETED, wait

        return wait(futures, return_when=FIRST_COMPLETED).done

    def cancel(self, futures):
        for future in futures:
            future.cancel()

    def close(self):
        for pool in self.mine:
            pool.shutdown(wait=True, cancel_futures=True)
        self.mine = []


# --------------------------------------------------------------------------- results file

class _Sink:
    """Append rows to a CSV, each chunk of rows in one write (a parent killed mid-write
    leaves at most a partial last record, which resume drops); a new column rewrites
    the file atomically.  ``rewrite``: write the file anew from ``rows`` first (resume
    dropped rows from it)."""

    def __init__(self, path, header, rows, *, rewrite=False):
        self.path = Path(path) if path is not None else None
        self.header = list(header)
        self.rows = rows            # every row in the file (previous ones included)
        self.fd = None
        self.last_sync = time.monotonic()
        if self.path is None:
            return
        if rewrite:
            self._rewrite()
            return
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            self.fd = os.open(self.path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o666)
        except OSError as exc:
            raise self._error(exc) from None

    def write(self, rows):
        """Append ``rows`` (a task's rows: written whole, in one piece)."""
        self.rows += rows
        if self.path is None:
            return
        new = list(dict.fromkeys(k for row in rows for k in row if k not in self.header))
        if new or not self.header:
            self.header += new
            self._rewrite()
            return
        try:
            _write_all(self.fd, _csv_text(self.header, rows).encode("utf-8"))
            if time.monotonic() - self.last_sync > _FSYNC_INTERVAL:
                os.fsync(self.fd)
                self.last_sync = time.monotonic()
        except OSError as exc:
            raise self._error(exc) from None

    def _rewrite(self):
        from ..export import atomic_write_text

        self._close_fd()
        text = _csv_text(self.header, self.rows, with_header=True) if self.header else ""
        atomic_write_text(self.path, text)
        try:
            self.fd = os.open(self.path, os.O_WRONLY | os.O_APPEND)
        except OSError as exc:
            raise self._error(exc) from None

    def _error(self, exc):
        return DataError(f"cannot write the results: {exc.strerror or exc}", source=self.path)

    def _close_fd(self):
        if self.fd is not None:
            fd, self.fd = self.fd, None
            try:
                os.fsync(fd)
            finally:
                os.close(fd)

    def close(self):
        self._close_fd()


def _write_all(fd, data: bytes):
    view = memoryview(data)
    while view:
        view = view[os.write(fd, view):]


def _csv_text(header, rows, *, with_header=False) -> str:
    import io

    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, header, restval="", lineterminator="\r\n")
    if with_header:
        writer.writeheader()
    writer.writerows(_cells(r) for r in rows)
    return buffer.getvalue()


def _cells(row):
    from ..export import neutral_cell     # file names and errors must not run as formulas
    return {k: ("" if v is None or (isinstance(v, float) and math.isnan(v)) else neutral_cell(v))
            for k, v in row.items()}


def _read_previous(path):
    """(header, rows, whether rows were dropped) of an existing results file.  A partial
    last record (a parent killed mid-write) is dropped, to be fitted again; names and
    texts are read back as written (``0001``, ``NA``, ``1e3`` stay text)."""
    try:
        with open(path, encoding="utf-8", newline="") as fh:
            text = fh.read()
    except (OSError, UnicodeDecodeError) as exc:
        raise DataError(f"cannot read the results to resume: {exc}", source=path) from None
    complete = _complete_records(text)
    if len(text) - len(complete) > _PARTIAL_LIMIT:
        raise DataError("a quoted field is never closed from here on: not a results file "
                        "fit_many wrote (or edited since); pass another results_path",
                        source=path, line=complete.count("\n") + 1)
    reader = csv.reader(_lines(complete))
    try:
        records = list(reader)
    except csv.Error as exc:
        raise DataError(f"not a results file fit_many wrote: {exc}", source=path,
                        line=reader.line_num) from None
    if not records:
        return [], [], len(complete) != len(text)
    header, body = records[0], records[1:]
    for number, record in enumerate(body, start=2):
        if len(record) != len(header):
            raise DataError(f"a record has {len(record)} fields, the header {len(header)}: "
                            "not a results file fit_many wrote (or edited since); pass "
                            "another results_path", source=path, line=number)
    return header, _typed_rows(header, body), len(complete) != len(text)


def _lines(text):
    import io

    return io.StringIO(text, newline="")


def _complete_records(text) -> str:
    """``text`` up to the end of its last complete record: one ended by a newline outside
    quotes (a record cut mid-write may end inside a quoted field that holds a newline)."""
    end, quotes = len(text), text.count('"')     # quotes: those in text[:end]
    while end:
        if quotes % 2 == 0 and text.endswith("\n", 0, end):
            return text[:end]
        start = text.rfind("\n", 0, end - 1) + 1
        quotes -= text.count('"', start, end)    # one pass over the text in all
        end = start
    return ""


def _typed_rows(header, body) -> list:
    """Rows of dicts: the text columns as written, every other column a number (or
    bool) where all its cells are one, None for an empty cell."""
    from ..export import restore_cell

    columns = []
    for i, name in enumerate(header):
        values = [restore_cell(record[i]) for record in body]
        columns.append(values if name in _TEXT_COLUMNS else _typed_column(values))
    return [dict(zip(header, values)) for values in zip(*columns)]


def _typed_column(values) -> list:
    present = set(values) - {""}
    for convert in (_to_bool, int, float):
        try:
            converted = {value: convert(value) for value in present}
        except (ValueError, KeyError):
            continue
        return [converted.get(value) for value in values]
    return [value if value != "" else None for value in values]


def _to_bool(text):
    return {"True": True, "False": False}[text]


# --------------------------------------------------------------------------- the batch

def _normalised_inputs(curves_or_paths, model, *, tip_radius, poisson, half_angle, setpoint):
    """(items, fit options) of :func:`fit_many`'s arguments; an unknown model is refused
    here, before anything is read."""
    from ..data import ForceCurve
    from .fit import DEFAULT_SEGMENT as MODELS

    if model not in MODELS:
        raise DataError(f"unknown contact model {model!r}; choose one of {', '.join(MODELS)}")
    items = [curves_or_paths] if isinstance(curves_or_paths, (str, os.PathLike, ForceCurve)) \
        else list(curves_or_paths)
    opts = {"model": model, "tip_radius": tip_radius, "poisson": poisson,
            "half_angle": half_angle, "setpoint": setpoint}
    return items, opts


def _previous_results(results_path, resume, settings):
    """(header, final rows, whether the file must be written anew) already in
    ``results_path`` (resume); ([], [], False) for a new batch.  Rows that failed with
    their worker (``error_kind`` "worker") are not final: they are dropped, to be
    fitted again, and so is a second row of the same curve.  The settings the rows
    were fitted with must be ``settings`` (:func:`_check_settings`)."""
    if results_path is None:
        return [], [], False
    if not Path(results_path).exists():
        _write_settings(results_path, settings)
        return [], [], False
    if not resume:
        raise DataError("the results file exists; pass resume=True to continue it or "
                        "choose another results_path", source=results_path)
    header, rows, cut = _read_previous(results_path)
    if rows:
        _check_settings(results_path, settings)
    else:
        _write_settings(results_path, settings)
    final, seen = [], set()
    for row in rows:
        key = (row["file"], row.get("curve"))
        if row.get("error_kind") != "worker" and key not in seen:
            seen.add(key)
            final.append(row)
    return header, final, cut or len(final) != len(rows)


def _settings_path(results_path) -> Path:
    results_path = Path(results_path)
    return results_path.with_name(results_path.name + ".settings.json")


def _batch_settings(opts, calibration) -> dict:
    """What a row's numbers depend on besides its curve: compared on resume."""
    from .. import __version__

    values = {**opts, "spring_constant": calibration[0], "invols": calibration[1]}
    settings = {key: _plain(value) for key, value in values.items()}
    settings["afmid_version"] = __version__
    return settings


def _plain(value):
    """A setting as JSON keeps it, so that a value compares equal to itself read back."""
    import json

    from ..export import jsonable

    if isinstance(value, (int, float)) and not isinstance(value, bool):
        value = float(value)
    return json.loads(json.dumps(jsonable(value)))


def _write_settings(results_path, settings):
    from ..export import write_json

    write_json(_settings_path(results_path), settings)


def _check_settings(results_path, settings):
    """DataError unless the rows in ``results_path`` were fitted with ``settings``,
    saying which differ and how to go on."""
    import json

    record = _settings_path(results_path)
    name = Path(results_path).name
    refit = (f"pass another results_path for these settings, or remove {name} (and "
             f"{record.name}) to refit everything with them (afmid force: --overwrite "
             "instead of --resume)")
    try:
        stored = json.loads(record.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise DataError(f"cannot resume: there is no record of the settings its rows were "
                        f"fitted with ({record.name} is missing: written by an older afmid, "
                        f"or removed); {refit}", source=results_path) from None
    except (OSError, ValueError) as exc:
        raise DataError(f"cannot resume: its settings record {record.name} is unreadable "
                        f"({exc}); {refit}", source=results_path) from None
    differ = [f"{key} {stored.get(key)!r} (now {value!r})" for key, value in settings.items()
              if stored.get(key) != value]
    if differ:
        raise DataError(f"cannot resume: its rows were fitted with other settings: "
                        f"{', '.join(differ)}; resuming would mix the two; {refit}",
                        source=results_path)


def _split_inputs(items, done):
    """(order, curve units, paths): each file's input position (for the final sort), the
    in-memory curves still to fit as (file, index, curve), and the paths still to scan
    (a file that could not be read before counts as done)."""
    from ..data import ForceCurve

    failed_files = {f for f, c in done if c is None}
    order = {}
    curve_units, paths = [], []
    for position, item in enumerate(items):
        if isinstance(item, ForceCurve):
            file = str(item.meta.get("source") or item.source or "<curve>")
            index = item.meta.get("curve_index")
            index = position if index is None else int(index)
            order.setdefault(file, position)
            if (file, index) not in done:
                curve_units.append((file, index, item))
        else:
            file = str(item)
            order.setdefault(file, position)
            if file not in failed_files:
                paths.append(file)
    return order, curve_units, paths


class _WorkerLost(AfmidError):
    """The reason in the row of a curve or file whose task kept losing its worker."""


class _Work:
    """One task's worth of work: ``units`` are paths to scan (``scan``), or the (file,
    index) pairs or (file, index, packed curve) triples to fit.  ``losses``: how often
    a task holding them was lost; ``alone``: whether it runs on a worker of its own."""

    __slots__ = ("scan", "units", "losses", "alone_losses", "alone")

    def __init__(self, scan, units, losses=0):
        self.scan, self.units, self.losses = scan, list(units), losses
        self.alone_losses, self.alone = 0, False

    def parts(self) -> list:
        return [_Work(self.scan, [unit], self.losses) for unit in self.units]


def _grouped(pairs) -> list:
    """[(path, [indices])] of (path, index) pairs, consecutive pairs of a path together."""
    groups = []
    for path, index in pairs:
        if groups and groups[-1][0] == path:
            groups[-1][1].append(index)
        else:
            groups.append((path, [index]))
    return groups


def _packed_meta(unit) -> dict:
    """The meta of a packed in-memory curve (see :func:`_pack`), without rebuilding it."""
    packed = unit[2] if len(unit) == 3 else None
    if isinstance(packed, tuple) and len(packed) == 3 and packed[0] == "afmid-data-object":
        return packed[2].get("_meta") or {}
    return {}


def _lost_text(work, exc) -> str:
    from concurrent.futures import BrokenExecutor

    doing = "reading this file" if work.scan else "fitting this curve"
    lost = isinstance(exc, BrokenExecutor) or type(exc).__name__ == "KilledWorker"
    what = "worker lost" if lost else "task failed in its worker"
    return (f"{what} {work.losses} times while {doing} (the last {work.alone_losses} "
            f"alone in a worker; not the data's fault: resume retries it): "
            f"{_error_text(exc)}")


class _Batch:
    """One run of :func:`fit_many`: tasks submitted to the runner, rows streamed to the
    sink as they finish.  Files are scanned first (how many curves each holds, read in
    the workers, never here), then fitted in chunks of curve indices.

    At most a few tasks per worker are in flight, so that a lost worker (which fails
    every task of a process pool) costs little.  A lost task runs again alone, on a
    worker of its own; lost there too, it is split into single curves (files, for a
    scan), and a single curve lost alone ``_LOST_ALONE_LIMIT`` times becomes an error
    row while the rest of the batch completes."""

    def __init__(self, runner, sink, opts, calibration, done, progress, total):
        self.runner, self.sink, self.opts, self.calibration = runner, sink, opts, calibration
        self.done, self.progress, self.total = done, progress, total
        self.done_by_file = {}
        for pair in done:
            self.done_by_file.setdefault(pair[0], []).append(pair)
        self.new_rows = []
        self.pending = deque()      # works to submit, in order
        self.alone = deque()        # works to run alone, one at a time
        self.running = {}           # future -> work
        self.alone_busy = False
        self.todo = []              # (path, curve indices still to fit) found by the scans
        self.scans_left = 0         # paths whose scan has not ended yet

    def run(self, curve_units, paths):
        self.workers = self.runner.n_workers
        self.stacked = _stacked(self.opts)
        self.window = 2 * self.workers + 1
        self._plan_scans(list(dict.fromkeys(paths)))
        self._plan_curves(curve_units)
        planned = False
        while self.pending or self.alone or self.running:
            self._submit_some()
            if self.running:
                for future in self.runner.wait_first(list(self.running)):
                    self._finish(self.running.pop(future), future)
            if not planned and not self.scans_left:
                planned = True
                self._plan_files()

    def record(self, rows):
        self.sink.write(rows)
        for row in rows:
            self.new_rows.append(row)
            if self.progress is not None:
                self.progress(len(self.new_rows), self.total)

    def chunk_size(self, count):
        """Curves per task: a few tasks per worker for balance; the stacked fits gain
        from up to _CHUNK curves at once (on one worker: _CHUNK)."""
        if not self.stacked:
            return max(1, min(32, math.ceil(count / (4 * self.workers))))
        if self.workers == 1:
            return _CHUNK
        return max(1, min(_CHUNK, math.ceil(count / (2 * self.workers))))

    # -- planning

    def _plan_scans(self, unique):
        """A scan per file; when stacked, a group of files per scan, whose one-curve
        files are fitted right there."""
        self.scans_left = len(unique)
        group = self.chunk_size(len(unique)) if self.stacked else 1
        for start in range(0, len(unique), group):
            self.pending.append(_Work(True, unique[start:start + group]))

    def _plan_curves(self, curve_units):
        """The in-memory curves, packed to travel, in chunks of :meth:`chunk_size`."""
        size = self.chunk_size(len(curve_units))
        for start in range(0, len(curve_units), size):
            chunk = curve_units[start:start + size]
            self.pending.append(_Work(False, [(f, i, _pack(c)) for f, i, c in chunk]))

    def _plan_files(self):
        """Per file, chunks of curve indices (a few chunks per worker for balance); for
        the stacked fits, the chunks of several small files packed into one task of at
        most :meth:`chunk_size` curves."""
        if not self.stacked:
            for path, missing in self.todo:
                size = self.chunk_size(len(missing))
                for start in range(0, len(missing), size):
                    self.pending.append(_Work(False, [(path, i) for i in
                                                      missing[start:start + size]]))
            return
        size = self.chunk_size(sum(len(m) for _, m in self.todo))
        units = []
        for path, missing in self.todo:
            for start in range(0, len(missing), size):
                chunk = [(path, i) for i in missing[start:start + size]]
                if units and len(units) + len(chunk) > size:
                    self.pending.append(_Work(False, units))
                    units = []
                units += chunk
        if units:
            self.pending.append(_Work(False, units))

    # -- running

    def _submit_some(self):
        if self.alone and not self.alone_busy:
            self._submit(self.alone.popleft(), alone=True)
        while self.pending and len(self.running) - self.alone_busy < self.window:
            self._submit(self.pending.popleft())

    def _submit(self, work, alone=False):
        work.alone = alone
        fn, args = self._task(work)
        try:
            future = self.runner.submit(fn, *args, alone=alone)
        except Exception as exc:   # noqa: BLE001 - e.g. an object that cannot travel
            self._lost(work, exc)
            return
        self.running[future] = work
        self.alone_busy = self.alone_busy or alone

    def _scan_fits(self, work) -> bool:
        """Whether a scan fits the one-curve files too: not once lost (a curve that
        kills its worker is then found by the fits, curve by curve)."""
        return self.stacked and not work.losses

    def _task(self, work):
        """(function, arguments) of the task that does ``work``."""
        if work.scan:
            if self._scan_fits(work):
                done = [pair for path in work.units for pair in self.done_by_file.get(path, ())]
                return _scan_fit, (list(work.units), self.calibration, self.opts, done)
            return _scan_task, (work.units[0], self.calibration)
        if len(work.units[0]) == 3:        # in-memory curves, packed
            if len(work.units) == 1:
                return _curve_task, (*work.units[0], self.opts)
            return _curves_task, (list(work.units), self.opts)
        groups = _grouped(work.units)
        if len(groups) == 1:
            return _path_task, (*groups[0], self.calibration, self.opts)
        return _paths_task, (groups, self.calibration, self.opts)

    def _finish(self, work, future):
        self.alone_busy = self.alone_busy and not work.alone
        try:
            result = future.result()
        except (KeyboardInterrupt, SystemExit):
            raise
        except BaseException as exc:   # noqa: BLE001 - a lost worker, a cancelled task...
            self._lost(work, exc)
            return
        if not work.scan:
            self.record(result)
            return
        self.scans_left -= len(work.units)
        found, rows = result if self._scan_fits(work) else ([(*result, False)], [])
        self._scanned(work.units, found, rows)

    def _lost(self, work, exc):
        """A task that failed as a whole (its worker lost, ...): run again alone; lost
        alone, split; a single unit lost alone _LOST_ALONE_LIMIT times: an error row."""
        work.losses += 1
        self.runner.heal()              # a broken pool: a fresh one for what follows
        if work.scan and len(work.units) > 1:
            self.pending.extendleft(reversed(work.parts()))
        elif not work.alone:
            self.alone.append(work)
        elif len(work.units) > 1:
            self.pending.extendleft(reversed(work.parts()))
        else:
            work.alone_losses += 1
            if work.alone_losses < _LOST_ALONE_LIMIT:
                self.alone.appendleft(work)
            else:
                self._give_up(work, exc)

    def _give_up(self, work, exc):
        reason = _WorkerLost(_lost_text(work, exc))
        unit = work.units[0]
        if work.scan:
            self.scans_left -= 1
            self.total += 1
            self.record([_error_row(unit, None, reason, kind="worker")])
        else:
            self.record([_error_row(unit[0], unit[1], reason, kind="worker",
                                    grid=_packed_meta(unit))])

    def _scanned(self, paths, found, rows):
        """Record what a scan found: an error row per unreadable file, the files to fit
        (``todo``) and the rows of those fitted by the scan itself."""
        for path, (count, error, fitted) in zip(paths, found):
            if error is not None:
                self.total += 1
                self.record([error])
                continue
            missing = [i for i in range(count) if (path, i) not in self.done]
            self.total += len(missing)
            if not fitted:
                self.todo.append((path, missing))
        self.record(rows)


def _results_table(rows, order):
    """The DataFrame of every row, ordered by input then curve index."""
    import pandas as pd

    # rows in input order before the frame is built, so that its columns (first
    # appearance) do not depend on which worker finished first
    rows = sorted(rows, key=lambda row: (order.get(row["file"], len(order)),
                                         -1 if row.get("curve") is None else row["curve"]))
    table = pd.DataFrame(rows)
    if table.empty:
        return table
    table["curve"] = table["curve"].astype("Int64")
    table["_order"] = table["file"].map(order).fillna(len(order))
    table = table.sort_values(["_order", "curve"], kind="stable", na_position="first")
    table = table.drop(columns="_order").reset_index(drop=True)
    for key in _TEXT_COLUMNS[1:]:
        if key in table:
            table[key] = table[key].fillna("").astype(str)
    return table


# --------------------------------------------------------------------------- API

def fit_many(curves_or_paths, model="hertz", *, tip_radius, poisson=None, half_angle=None,
             setpoint=None, spring_constant=None, invols=None, executor=None,
             results_path=None, resume=False, progress=None):
    """Fit ``model`` to every curve of many files, maps or ForceCurve objects, in parallel.

    ``curves_or_paths``: a path, a ForceCurve, or a list mixing them; a file holding a
    map gives one row per pixel.  ``model``, ``tip_radius`` (m), ``poisson`` and
    ``half_angle`` (rad) are those of :func:`afmid.force.fit_contact`; ``setpoint``
    (N) adds the contact stiffness ``k_s_approach``/``k_s_retract`` (N/m, with stderr
    and k_s/k_c ratio); ``spring_constant`` (N/m) and ``invols`` (m/V) override the
    files' calibration.

    ``executor``: None runs on a local ProcessPoolExecutor with ``os.cpu_count()``
    workers (which exit if this process dies); or any
    :class:`concurrent.futures.Executor`; or a ``dask.distributed`` Client.  Files
    travel to workers as (path, curve indices), so the parent never holds the arrays
    of a map.  A task lost with its worker is run again, alone and then curve by curve,
    on a fresh pool (a broken process pool, the caller's too, is replaced by afmid's
    own); a curve whose worker is lost every time ends as an error row.

    ``results_path``: a CSV to which every task's rows are appended whole as they
    finish; the settings they depend on (model, tip radius, Poisson ratio, half angle,
    set-point, calibration overrides, afmid version) go to ``<results_path>.settings.json``.
    It must not exist unless ``resume=True``, which reads it, skips the (file, curve)
    pairs already there (a file that could not be read counts as done) and fits only the
    rest: the rows that failed with their worker, a partial last record and the curves
    not there.  Resuming with other settings raises DataError naming those that differ.
    ``progress``: a callable ``progress(done, total)`` called after each row.

    Returns a pandas DataFrame, one row per curve, ordered by input then curve index:
    ``file``, ``curve``, the grid position (``grid_index_x/y``, ``position_x/y`` when
    the file has them), every parameter and ``<name>_stderr`` (SI),
    ``adhesion_force`` and ``pull_off_force`` (N), the k_s columns with a set-point,
    ``converged``, ``n_warnings``, ``warnings`` (text joined by " | "), ``error``
    (empty for a success; the reason for a curve or file that failed, which then has
    no parameters) and ``error_kind``: "data" (the input), "fit" (the fit failed) or
    "worker" (lost workers, out of memory...: not the data's fault, retried by
    ``resume``).
    """
    items, opts = _normalised_inputs(curves_or_paths, model, tip_radius=tip_radius,
                                     poisson=poisson, half_angle=half_angle, setpoint=setpoint)
    calibration = (spring_constant, invols)
    settings = _batch_settings(opts, calibration)
    header, previous, rewrite = _previous_results(results_path, resume, settings)
    done = {(r["file"], r["curve"]) for r in previous}
    order, curve_units, paths = _split_inputs(items, done)

    sink = _Sink(results_path, header, list(previous), rewrite=rewrite)
    runner = _Runner(executor)
    batch = _Batch(runner, sink, opts, calibration, done, progress, len(curve_units))
    try:
        batch.run(curve_units, paths)
    except BaseException:
        runner.cancel(batch.running)
        raise
    finally:
        sink.close()
        runner.close()
        with _CACHE_LOCK:       # an in-process executor's cache: not held after the call
            _CACHE.clear()
        from ..io import jpk
        jpk.close_kept()
    return check_tilts(_results_table(sink.rows, order))


TILT_SPREADS = 5.0      # a tilt this many (robust spread + own stderr) off the map's median
MIN_MAP_CURVES = 4


def check_tilts(table):
    """Flag the curves of a map whose baseline tilt disagrees with the map's.

    The tilt is mostly an optical artefact of the z motion, so the curves of one map
    (one lever, one file) share it up to a scatter; a curve whose line took in a force
    before the contact (a short approach) stands out.  Per file with at least
    MIN_MAP_CURVES fitted curves: the median tilt m, the spread tau (1.4826 x the median
    absolute deviation: the outliers do not widen it) and, per curve,
    z = |tilt - m| / sqrt(tau^2 + tilt_stderr^2) (column ``tilt_spreads``).  A curve
    with z > TILT_SPREADS (5) gets ``tilt_outlier`` True, and a UserWarning names them.
    The rows' own ``warnings`` stay those of their fits (a row is the same whether its
    curve was fitted in a map or alone).  Adds ``tilt_outlier`` and ``tilt_spreads``
    (and ``tilt``/``tilt_stderr`` when missing, as NaN); the numbers are in
    ``table.attrs["tilt_check"]`` {file: {median, spread, outliers}}.
    """
    import warnings

    import numpy as np

    for column in ("tilt", "tilt_stderr"):
        if column not in table:
            table[column] = np.nan
    table["tilt_outlier"] = False
    table["tilt_spreads"] = np.nan
    checks = {}
    if table.empty:
        return table
    for file, rows in table.groupby("file", sort=False):
        tilt = rows["tilt"].astype(float)
        ok = tilt.notna()
        if ok.sum() < MIN_MAP_CURVES:
            continue
        values = tilt[ok].to_numpy()
        stderr = rows.loc[ok, "tilt_stderr"].astype(float).fillna(0.0).to_numpy()
        median = float(np.median(values))
        spread = float(1.4826 * np.median(np.abs(values - median)))
        score = np.abs(values - median) / np.sqrt(spread ** 2 + stderr ** 2 + 1e-300)
        flagged = rows.index[ok][score > TILT_SPREADS]
        checks[file] = {"median": median, "spread": spread,
                        "outliers": [int(table.at[i, "curve"]) for i in flagged]}
        table.loc[rows.index[ok], "tilt_spreads"] = score
        table.loc[flagged, "tilt_outlier"] = True
        if len(flagged):
            curves = ", ".join(str(c) for c in checks[file]["outliers"])
            warnings.warn(f"{file}: the baseline tilt of curve(s) {curves} disagrees with the "
                          f"map's (median {median:.3g}, spread {spread:.2g}) beyond "
                          f"{TILT_SPREADS:g} spreads: a force before the contact may be in "
                          "their baseline (a longer approach helps)", UserWarning, stacklevel=3)
    table.attrs["tilt_check"] = checks
    return table


_UNITS = {"tilt": "m/m", "tilt_stderr": "m/m", "E_star": "Pa", "youngs_modulus": "Pa", "work_of_adhesion": "J/m$^2$",
          "lam": "1", "contact_point": "m", "adhesion_force": "N", "pull_off_force": "N",
          "position_x": "m", "position_y": "m", "n_warnings": "1"}


def _unit(column: str) -> str:
    base = column[:-len("_stderr")] if column.endswith("_stderr") else column
    if base.startswith("k_s_ratio"):
        return "1"
    if base.startswith("k_s"):
        return "N/m"
    return _UNITS.get(base, "")


def plot_map(df, column, ax=None):
    """An image of ``column`` of a :func:`fit_many` table on the map grid.

    Pixels are placed by ``grid_index_x`` (columns) and ``grid_index_y`` (rows, origin
    at the bottom); failed or missing pixels are NaN (blank).  A colorbar carries the
    column's name and SI unit.  Returns the Axes.
    """
    import numpy as np
    import pandas as pd

    missing = [c for c in ("grid_index_x", "grid_index_y", column) if c not in df.columns]
    if missing:
        raise DataError(f"plot_map needs the column(s) {', '.join(missing)}: a map table "
                        "from fit_many holds grid_index_x/grid_index_y")
    grid = df[["grid_index_x", "grid_index_y"]].apply(pd.to_numeric, errors="coerce")
    values = pd.to_numeric(df[column], errors="coerce")
    ok = grid.notna().all(axis=1)
    if not ok.any():
        raise DataError("no row of the table has a grid position to plot")
    ix, iy = grid["grid_index_x"][ok].astype(int), grid["grid_index_y"][ok].astype(int)
    image = np.full((iy.max() + 1, ix.max() + 1), np.nan)
    image[iy.to_numpy(), ix.to_numpy()] = values[ok].to_numpy(dtype=float)
    if ax is None:
        import matplotlib.pyplot as plt

        _, ax = plt.subplots(figsize=(5.5, 4.5))
    shown = ax.imshow(np.ma.masked_invalid(image), origin="lower", interpolation="nearest",
                      aspect="equal")
    unit = _unit(column)
    bar = ax.figure.colorbar(shown, ax=ax)
    bar.set_label(f"{column} ({unit})" if unit else column)
    ax.set_xlabel("grid x (pixel)")
    ax.set_ylabel("grid y (pixel)")
    ax.set_title(column)
    return ax
