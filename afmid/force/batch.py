"""Many force curves at once: parallel fits, one results row per curve, streamed to CSV.

:func:`fit_many` fits every curve of many files (or force maps, one row per pixel)
on local processes by default, on any :class:`concurrent.futures.Executor`, or on a
``dask.distributed`` Client.  Rows are appended to ``results_path`` as they finish,
so an interrupted batch keeps every row done and ``resume=True`` continues it.
:func:`plot_map` draws one column of the table on the map grid.
"""

from __future__ import annotations

import csv
import math
import os
import threading
import time
from pathlib import Path

from ..errors import AfmidError, DataError

__all__ = ["fit_many", "plot_map"]

_GRID = ("position_x", "position_y", "grid_index_x", "grid_index_y")
_FSYNC_INTERVAL = 1.0     # s between fsyncs of the results file (every row is flushed)
_CHUNK = 128              # curves per task at most for the stacked fits (force.vectorised)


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
    for segment, result in (stiffness or {}).items():
        row[f"k_s_{segment}"] = result.value
        row[f"k_s_{segment}_stderr"] = result.stderr
        row[f"k_s_ratio_{segment}"] = result.ratio
    row["converged"] = bool(fit.converged)
    row["n_warnings"] = len(fit.warnings)
    row["warnings"] = " | ".join(fit.warnings)
    row["error"] = ""
    return row



def _error_row(file, index, exc, curve=None) -> dict:
    row = {"file": str(file), "curve": index}
    if curve is not None:
        for key in _GRID:
            if curve.meta.get(key) is not None:
                row[key] = curve.meta[key]
    text = str(exc) if isinstance(exc, AfmidError) else f"{type(exc).__name__}: {exc}"
    row.update(converged=False, n_warnings=0, warnings="", error=text or type(exc).__name__)
    return row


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
        if opts["setpoint"] is not None:
            stiffness = contact_stiffness(curve, opts["setpoint"], segment="both")
            if not isinstance(stiffness, dict):
                stiffness = {stiffness.segment: stiffness}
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
    """Number of curves in a file, or the text of why it cannot be read."""
    count, _, error = _scan_one(path, calibration)
    return count, error


def _scan_one(path, calibration):
    """(number of curves, first curve, None) of a file, or (None, None, why it cannot
    be read)."""
    try:
        return (*_count_and_first(path, calibration), None)
    except Exception as exc:   # noqa: BLE001
        return None, None, _error_row(path, None, exc)["error"]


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
            rows += [_error_row(path, i, exc) for i in indices]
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

class _Runner:
    """submit + as_completed over a concurrent.futures Executor or a dask Client."""

    def __init__(self, executor):
        self.own = executor is None
        if self.own:
            from concurrent.futures import ProcessPoolExecutor

            executor = ProcessPoolExecutor(max_workers=os.cpu_count() or 1)
        self.executor = executor
        self.dask = type(executor).__module__.split(".")[0] == "distributed"

    @property
    def n_workers(self) -> int:
        if self.dask:
            try:
                workers = self.executor.scheduler_info()["workers"].values()
                return max(1, sum(w.get("nthreads", 1) for w in workers))
            except Exception:   # noqa: BLE001
                return os.cpu_count() or 1
        return getattr(self.executor, "_max_workers", None) or os.cpu_count() or 1

    def submit(self, fn, *args):
        if self.dask:
            return self.executor.submit(fn, *args, pure=False)
        return self.executor.submit(fn, *args)

    def as_completed(self, futures):
        if self.dask:
            from distributed import as_completed
        else:
            from concurrent.futures import as_completed
        return as_completed(futures)

    def cancel(self, futures):
        for future in futures:
            future.cancel()

    def close(self):
        if self.own:
            self.executor.shutdown(wait=True, cancel_futures=True)


# --------------------------------------------------------------------------- results file

class _Sink:
    """Append rows to a CSV, flushed per row; a new column rewrites the file atomically."""

    def __init__(self, path, header, rows):
        self.path = Path(path) if path is not None else None
        self.header = list(header)
        self.rows = rows            # every row in the file (previous ones included)
        self.fh = None
        self.last_sync = time.monotonic()
        if self.path is not None:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            if not self.path.exists() or self.path.stat().st_size == 0:
                self.path.write_text("")
            self.fh = open(self.path, "a", newline="", encoding="utf-8")

    def write(self, row):
        self.rows.append(row)
        if self.fh is None:
            return
        new = [k for k in row if k not in self.header]
        if new or not self.header:
            self.header += new
            self._rewrite()
            return
        csv.DictWriter(self.fh, self.header, restval="").writerow(_cells(row))
        self.fh.flush()
        if time.monotonic() - self.last_sync > _FSYNC_INTERVAL:
            os.fsync(self.fh.fileno())
            self.last_sync = time.monotonic()

    def _rewrite(self):
        import io

        from ..export import atomic_write_text

        buffer = io.StringIO()
        writer = csv.DictWriter(buffer, self.header, restval="", lineterminator="\r\n")
        writer.writeheader()
        writer.writerows(_cells(r) for r in self.rows)
        self.fh.close()
        atomic_write_text(self.path, buffer.getvalue())
        self.fh = open(self.path, "a", newline="", encoding="utf-8")

    def close(self):
        if self.fh is not None:
            self.fh.flush()
            os.fsync(self.fh.fileno())
            self.fh.close()
            self.fh = None


def _cells(row):
    return {k: ("" if v is None or (isinstance(v, float) and math.isnan(v)) else v)
            for k, v in row.items()}


def _read_previous(path):
    """(header, rows) of an existing results file; a half-written last line is dropped."""
    import pandas as pd

    from ..export import atomic_write_text

    text = Path(path).read_text(encoding="utf-8")
    if text and not text.endswith("\n"):          # killed mid-row: drop the partial line
        text = text[: text.rfind("\n") + 1]
        atomic_write_text(path, text)
    if not text.strip():
        return [], []
    import io

    table = pd.read_csv(io.StringIO(text), keep_default_na=True)
    rows = []
    for record in table.to_dict("records"):
        row = {k: (None if isinstance(v, float) and math.isnan(v) else v)
               for k, v in record.items()}
        row["file"] = str(row["file"])
        row["curve"] = None if row.get("curve") is None else int(row["curve"])
        for key in ("warnings", "error"):
            row[key] = "" if row.get(key) is None else str(row[key])
        rows.append(row)
    return list(table.columns), rows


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


def _previous_results(results_path, resume):
    """(header, rows) already in ``results_path`` (resume), ([], []) for a new batch."""
    if results_path is not None and Path(results_path).exists():
        if not resume:
            raise DataError("the results file exists; pass resume=True to continue it or "
                            "choose another results_path", source=results_path)
        return _read_previous(results_path)
    return [], []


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


class _Batch:
    """One run of :func:`fit_many`: tasks submitted to the runner, rows streamed to the
    sink as they finish.  Files are scanned first (how many curves each holds, read in
    the workers, never here), then fitted in chunks of curve indices."""

    def __init__(self, runner, sink, opts, calibration, done, progress, total):
        self.runner, self.sink, self.opts, self.calibration = runner, sink, opts, calibration
        self.done, self.progress, self.total = done, progress, total
        self.new_rows, self.futures = [], set()
        self.keys = {}   # future -> (the (file, curve) pairs it fits, its one-curve parts)
        self.todo = []   # (path, curve indices still to fit) found by the scans

    def run(self, curve_units, paths):
        self.workers = self.runner.n_workers
        self.stacked = _stacked(self.opts)
        scans = self._submit_scans(list(dict.fromkeys(paths)))
        self._submit_curves(curve_units)
        self._collect_scans(scans)
        if self.stacked:
            self._submit_file_groups()
        else:
            self._submit_file_chunks()
        self._collect_fits()

    def record(self, rows):
        for row in rows:
            self.sink.write(row)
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

    def submit(self, fn, pairs, *args, parts=None):
        """``parts``: the same work as one-unit tasks, run instead when a task of several
        units cannot travel or fails as a whole (a lost worker...), so that only the unit
        at fault becomes an error row, as with one task per unit."""
        try:
            future = self.runner.submit(fn, *args)
        except Exception as exc:   # noqa: BLE001 - e.g. an object that cannot travel
            if parts:
                for part in parts:
                    self.submit(*part)
                return
            self.record([_error_row(f, i, exc) for f, i in pairs])
            return
        self.keys[future] = (pairs, parts)
        self.futures.add(future)

    def collect(self, future):
        pairs, parts = self.keys.pop(future)
        try:
            return future.result()
        except Exception as exc:   # noqa: BLE001 - a worker lost, a pickling error...
            if parts:
                for part in parts:
                    self.submit(*part)
                return []
            return [_error_row(f, i, exc) for f, i in pairs]

    def _submit_scans(self, unique):
        """{future: its paths}: a long list of files is scanned a group of files per task
        when stacked, the one-curve files then fitted right there."""
        if not self.stacked:
            return {self.runner.submit(_scan_task, p, self.calibration): [p] for p in unique}
        group = self.chunk_size(len(unique))
        scans = {}
        for i in range(0, len(unique), group):
            part = unique[i:i + group]
            mine = set(part)
            scans[self.runner.submit(_scan_fit, part, self.calibration, self.opts,
                                     [pair for pair in self.done if pair[0] in mine])] = part
        return scans

    def _submit_curves(self, curve_units):
        """The in-memory curves, packed to travel, in chunks of :meth:`chunk_size`."""
        size = self.chunk_size(len(curve_units))
        for start in range(0, len(curve_units), size):
            chunk = curve_units[start:start + size]
            singles = [(_curve_task, [(f, i)], f, i, _pack(c), self.opts) for f, i, c in chunk]
            if len(chunk) == 1:
                self.submit(*singles[0])
            else:
                self.submit(_curves_task, [(f, i) for f, i, _ in chunk],
                            [(f, i, packed) for (_, _, f, i, packed, _) in singles],
                            self.opts, parts=singles)

    def _collect_scans(self, scans):
        """Wait for every scan; a group lost as a whole is scanned again file by file."""
        while scans:
            rescan = []
            for future in self.runner.as_completed(list(scans)):
                group_paths = scans.pop(future)
                try:
                    result = future.result()
                except Exception as exc:   # noqa: BLE001
                    if len(group_paths) > 1:    # a group lost as a whole: file by file
                        rescan += group_paths
                        continue
                    error = _error_row(group_paths[0], None, exc)["error"]
                    result = ([(None, error, False)], []) if self.stacked else (None, error)
                found, rows = result if self.stacked else ([result], [])
                self._scanned(group_paths, found, rows)
            for path in rescan:
                mine = [pair for pair in self.done if pair[0] == path]
                scans[self.runner.submit(_scan_fit, [path], self.calibration, self.opts,
                                         mine)] = [path]

    def _scanned(self, group_paths, found, rows):
        """Record what a scan found: an error row per unreadable file, the files to fit
        (``todo``) and the rows of those fitted by the scan itself."""
        for path, (count, error, *fitted) in zip(group_paths, found):
            if error is not None:
                self.total += 1
                self.record([{"file": path, "curve": None, "converged": False,
                              "n_warnings": 0, "warnings": "", "error": error}])
                continue
            missing = [i for i in range(count) if (path, i) not in self.done]
            self.total += len(missing)
            if not (fitted and fitted[0]):
                self.todo.append((path, missing))
        self.record(rows)

    def _submit_file_chunks(self):
        """Per file, chunks of curve indices: a few chunks per worker for balance."""
        for path, missing in self.todo:
            size = self.chunk_size(len(missing))
            for start in range(0, len(missing), size):
                chunk = missing[start:start + size]
                self.submit(_path_task, [(path, i) for i in chunk], path, chunk,
                            self.calibration, self.opts)

    def _submit_file_groups(self):
        """The stacked fits: chunks of curve indices as above, the chunks of several small
        files packed into one task of at most :meth:`chunk_size` curves."""
        size = self.chunk_size(sum(len(m) for _, m in self.todo))
        groups, count = [], 0
        for path, missing in self.todo:
            for start in range(0, len(missing), size):
                chunk = missing[start:start + size]
                if count + len(chunk) > size:
                    self._submit_group(groups)
                    groups, count = [], 0
                groups.append((path, chunk))
                count += len(chunk)
        self._submit_group(groups)

    def _submit_group(self, groups):
        if not groups:
            return
        pairs = [(p, i) for p, chunk in groups for i in chunk]
        parts = [(_path_task, [(p, i) for i in chunk], p, chunk, self.calibration, self.opts)
                 for p, chunk in groups]
        if len(parts) == 1:
            self.submit(*parts[0])
        else:
            self.submit(_paths_task, pairs, list(groups), self.calibration, self.opts,
                        parts=parts)

    def _collect_fits(self):
        while self.futures:
            for future in self.runner.as_completed(list(self.futures)):
                self.futures.discard(future)
                self.record(self.collect(future))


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
    for key in ("warnings", "error"):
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
    workers; or any :class:`concurrent.futures.Executor`; or a ``dask.distributed``
    Client.  Files travel to workers as (path, curve indices), so the parent never
    holds the arrays of a map.

    ``results_path``: a CSV to which every row is appended (and flushed) as it
    finishes.  It must not exist unless ``resume=True``, which reads it, skips the
    (file, curve) pairs already there (a file that could not be read counts as done)
    and fits only the rest.  ``progress``: a callable ``progress(done, total)`` called
    after each row.

    Returns a pandas DataFrame, one row per curve, ordered by input then curve index:
    ``file``, ``curve``, the grid position (``grid_index_x/y``, ``position_x/y`` when
    the file has them), every parameter and ``<name>_stderr`` (SI),
    ``adhesion_force`` and ``pull_off_force`` (N), the k_s columns with a set-point,
    ``converged``, ``n_warnings``, ``warnings`` (text joined by " | ") and ``error``
    (empty for a success; the reason for a curve or file that failed, which then has
    no parameters).
    """
    items, opts = _normalised_inputs(curves_or_paths, model, tip_radius=tip_radius,
                                     poisson=poisson, half_angle=half_angle, setpoint=setpoint)
    calibration = (spring_constant, invols)
    header, previous = _previous_results(results_path, resume)
    done = {(r["file"], r["curve"]) for r in previous}
    order, curve_units, paths = _split_inputs(items, done)

    sink = _Sink(results_path, header, list(previous))
    runner = _Runner(executor)
    batch = _Batch(runner, sink, opts, calibration, done, progress, len(curve_units))
    try:
        batch.run(curve_units, paths)
    except BaseException:
        runner.cancel(batch.futures)
        raise
    finally:
        sink.close()
        runner.close()
        with _CACHE_LOCK:       # an in-process executor's cache: not held after the call
            _CACHE.clear()
        from ..io import jpk
        jpk.close_kept()
    return _results_table(sink.rows, order)


_UNITS = {"E_star": "Pa", "youngs_modulus": "Pa", "work_of_adhesion": "J/m$^2$",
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
