"""Many force curves at once: parallel fits, one results row per curve, streamed to CSV.

:func:`fit_many` fits every curve of many files (or force maps, one row per pixel)
on local processes by default, on any :class:`concurrent.futures.Executor`, or on a
``dask.distributed`` Client.  Rows are appended to ``results_path`` as they finish,
so an interrupted batch keeps every row done and ``resume=True`` continues it.
:func:`check_tilts` compares the baseline tilts of a map's curves, and
:func:`plot_map` draws one column of the table on the map grid.

A task lost with its worker (killed, out of memory, a broken pool, a result that cannot
travel) is not the data's fault: it is run again on a fresh pool, then alone in a
worker of its own, split down to single curves, so that only a curve that kills its
worker every time ends as an error row (``error_kind`` "worker", which ``resume``
retries).  Workers of afmid's own pools exit when the parent process dies.

The parts, one concept per module::

    afmid.force.batch_tasks      what a worker runs: read, fit, rows (and its file cache)
    afmid.force.pool             afmid's own process pools, the runner, parent death
    afmid.force.results_file     the results CSV: atomic appends, reading it back
    afmid.force.batch_settings   the settings record beside it, checked on resume
    afmid.force.batch            this module: the scheduling of tasks, fit_many, the
                                 map tilt check and plot_map
"""

from __future__ import annotations

import itertools
import math
import operator
import os
from collections import deque

from ..errors import AfmidError, DataError
from ..robust import median, robust_std
from . import batch_tasks
from .batch_settings import batch_settings, previous_results
from .batch_tasks import (CHUNK, clear_cache, curve_task, curves_task, error_row, error_text,
                          fit_curve, fit_units, pack, path_task, paths_task, scan_fit,
                          scan_task, stacked)
from .pool import Runner
from .results_file import ResultsSink, read_previous, results_table

__all__ = ["fit_many", "plot_map", "check_tilts"]

_LOST_ALONE_LIMIT = 2     # losses of a curve alone in a worker before it is an error row

# Private names of the one-module batch, kept as aliases for the tests and scripts
# that use them (old -> new):  _fit_units, _fit_curve, _scan_fit, _paths_task,
# _curves_task -> afmid.force.batch_tasks.fit_units, fit_curve, scan_fit, paths_task,
# curves_task; _read_previous, _results_table -> afmid.force.results_file.read_previous,
# results_table; _CACHE, _CACHE_LOCK -> afmid.force.batch_tasks.file_cache() (read
# through __getattr__: a fork renews them).  Setting an alias (batch._fit_units = f)
# does not reach the workers' code: patch afmid.force.batch_tasks.fit_units.
_fit_units = fit_units
_fit_curve = fit_curve
_scan_fit = scan_fit
_paths_task = paths_task
_curves_task = curves_task
_read_previous = read_previous
_results_table = results_table


def __getattr__(name):
    if name in ("_CACHE", "_CACHE_LOCK"):
        return batch_tasks.file_cache()[name == "_CACHE_LOCK"]
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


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


def _split_inputs(items, done):
    """(order, curve units, paths, in memory): each file's input position (for the final
    sort), the in-memory curves still to fit as (file, index, curve), the paths still to
    scan (a file that could not be read before counts as done) and every in-memory
    curve by (file, index)."""
    from ..data import ForceCurve

    failed_files = {f for f, c in done if c is None}
    order, in_memory = {}, {}
    curve_units, paths = [], []
    for position, item in enumerate(items):
        if isinstance(item, ForceCurve):
            file = str(item.meta.get("source") or item.source or "<curve>")
            index = item.meta.get("curve_index")
            index = position if index is None else int(index)
            order.setdefault(file, position)
            in_memory[(file, index)] = item
            if (file, index) not in done:
                curve_units.append((file, index, item))
        else:
            file = str(item)
            order.setdefault(file, position)
            if file not in failed_files:
                paths.append(file)
    return order, curve_units, paths, in_memory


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


def _lost_text(work, exc) -> str:
    from concurrent.futures import BrokenExecutor

    doing = "reading this file" if work.scan else "fitting this curve"
    lost = isinstance(exc, BrokenExecutor) or type(exc).__name__ == "KilledWorker"
    what = "worker lost" if lost else "task failed in its worker"
    return (f"{what} {work.losses} times while {doing} (the last {work.alone_losses} "
            f"alone in a worker; not the data's fault: resume retries it): "
            f"{error_text(exc)}")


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
        self.stacked = stacked(self.opts)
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
        from up to CHUNK curves at once (on one worker: CHUNK)."""
        if not self.stacked:
            return max(1, min(32, math.ceil(count / (4 * self.workers))))
        if self.workers == 1:
            return CHUNK
        return max(1, min(CHUNK, math.ceil(count / (2 * self.workers))))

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
            self.pending.append(_Work(False, [(f, i, pack(c)) for f, i, c in chunk]))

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
                return scan_fit, (list(work.units), self.calibration, self.opts, done)
            return scan_task, (work.units[0], self.calibration)
        if len(work.units[0]) == 3:        # in-memory curves, packed
            if len(work.units) == 1:
                return curve_task, (*work.units[0], self.opts)
            return curves_task, (list(work.units), self.opts)
        # [(path, [indices])]: consecutive (path, index) units of a path together
        groups = [(path, [index for _, index in run])
                  for path, run in itertools.groupby(work.units, key=operator.itemgetter(0))]
        if len(groups) == 1:
            return path_task, (*groups[0], self.calibration, self.opts)
        return paths_task, (groups, self.calibration, self.opts)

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
            self.record([error_row(unit, None, reason, kind="worker")])
        else:
            # the meta of a packed in-memory curve (see pack), without rebuilding it
            packed = unit[2] if len(unit) == 3 else None
            meta = (packed[2].get("_meta") or {} if isinstance(packed, tuple)
                    and len(packed) == 3 and packed[0] == "afmid-data-object" else {})
            self.record([error_row(unit[0], unit[1], reason, kind="worker", grid=meta)])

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


def fit_many(curves_or_paths, model="hertz", *, tip_radius, poisson=None, half_angle=None,
             setpoint=None, spring_constant=None, invols=None, executor=None,
             results_path=None, resume=False, progress=None, correct_tilts=False):
    """Fit ``model`` to every curve of many files, maps or ForceCurve objects, in parallel.

    Files travel to workers as (path, curve indices), so the parent never holds the
    arrays of a map.  A task lost with its worker is run again, alone and then curve
    by curve, on a fresh pool (a broken process pool, the caller's too, is replaced by
    afmid's own); a curve whose worker is lost every time ends as an error row.  The
    returned table is checked for baseline tilts that disagree with their map's
    (:func:`check_tilts`).

    Parameters
    ----------
    curves_or_paths : str or Path or ForceCurve, or a list mixing them
        A file holding a map gives one row per pixel.
    model : str, optional
        As :func:`afmid.force.fit_contact` ('hertz', 'dmt', 'jkr', 'maugis',
        'hertz_cone', 'hertz_pyramid').
    tip_radius : float
        Tip radius (m); None for the cone and pyramid.
    poisson : float, optional
        Poisson ratio: adds ``youngs_modulus``.
    half_angle : float, optional
        Half angle (rad) of the cone or pyramid.
    setpoint : float, optional
        Force (N) at which the contact stiffness ``k_s_approach``/``k_s_retract``
        (N/m, with stderr and k_s/k_c ratio) is added.
    spring_constant, invols : float, optional
        Override the files' calibration (N/m, m/V).
    executor : concurrent.futures.Executor or distributed.Client, optional
        None runs on a local ProcessPoolExecutor with ``os.cpu_count()`` workers
        (which exit if this process dies).
    results_path : str or Path, optional
        A CSV to which every task's rows are appended whole as they finish; the
        settings they depend on (model, tip radius, Poisson ratio, half angle,
        set-point, calibration overrides, afmid version) go to
        ``<results_path>.settings.json``.  It must not exist unless ``resume``.
    resume : bool, optional
        Read ``results_path``, skip the (file, curve) pairs already there (a file that
        could not be read counts as done) and fit only the rest: the rows that failed
        with their worker, a partial last record and the curves not there.
    progress : callable, optional
        ``progress(done, total)``, called after each row.
    correct_tilts : bool, optional
        Refit the baseline of each curve whose tilt disagrees with its map's
        (:func:`check_tilts`) on the longest range of its free approach (the default
        range, then 80 % .. 25 % of it, shortened from the contact end) whose tilt
        agrees with the map's within TILT_SPREADS combined spreads
        (:func:`afmid.force.baseline.map_tilt`), in this process after the batch; the
        row's ``tilt_correction`` says what was done, or why its fit is kept.  A
        resumed batch corrects only the outliers not corrected before.

    Returns
    -------
    pandas.DataFrame
        One row per curve, ordered by input then curve index: ``file``, ``curve``, the
        grid position (``grid_index_x/y``, ``position_x/y`` when the file has them),
        every parameter and ``<name>_stderr`` (SI), ``E_star_lower_bound`` (and
        ``youngs_modulus_lower_bound``) when a fit gives E_star as a lower bound only
        (a rigid contact with adhesion: E_star is then that bound, no measurement),
        ``adhesion_force`` and ``pull_off_force`` (N), ``tilt``/``tilt_stderr`` and the
        tilt check's ``tilt_outlier``/``tilt_spreads`` (and ``tilt_correction`` with
        ``correct_tilts``), the k_s columns with a set-point,
        ``converged``, ``n_warnings``, ``warnings`` (text joined by " | "), ``error``
        (empty for a success; the reason for a curve or file that failed, which then
        has no parameters) and ``error_kind``: "data" (the input), "fit" (the fit
        failed) or "worker" (lost workers, out of memory...: not the data's fault,
        retried by ``resume``).  The results file holds the same columns: it is
        rewritten once at the end with the tilt check's.

    Raises
    ------
    DataError
        For an unknown model (before anything is read), a results file that exists
        without ``resume``, or resuming with other settings (naming those that
        differ).  A curve or file that fails is a row, never an exception.

    Examples
    --------
    >>> import numpy as np
    >>> from concurrent.futures import ThreadPoolExecutor
    >>> from afmid.data import ForceCurve, Segment
    >>> z = np.linspace(0.0, 1e-6, 1000)
    >>> d = 2e-9 + 1e-3 * z + 0.3 * np.maximum(z - 8e-7, 0.0) ** 1.5 / 2e-7 ** 0.5
    >>> d = d + 1e-10 * np.random.default_rng(0).normal(size=z.size)
    >>> curve = ForceCurve(Segment(z, deflection=d, name="approach"), spring_constant=0.1)
    >>> with ThreadPoolExecutor(1) as pool:
    ...     table = fit_many([curve], "hertz", tip_radius=1e-6, executor=pool)
    >>> table["error"].tolist(), bool(table["E_star"].iloc[0] > 0)
    ([''], True)
    """
    items, opts = _normalised_inputs(curves_or_paths, model, tip_radius=tip_radius,
                                     poisson=poisson, half_angle=half_angle, setpoint=setpoint)
    calibration = (spring_constant, invols)
    settings = batch_settings(opts, calibration)
    header, previous, rewrite = previous_results(results_path, resume, settings)
    done = {(r["file"], r["curve"]) for r in previous}
    order, curve_units, paths, in_memory = _split_inputs(items, done)

    sink = ResultsSink(results_path, header, list(previous), rewrite=rewrite)
    runner = Runner(executor)
    batch = _Batch(runner, sink, opts, calibration, done, progress, len(curve_units))
    try:
        batch.run(curve_units, paths)
    except BaseException:
        runner.cancel(batch.running)
        sink.close()
        raise
    finally:
        runner.close()
        _release_files()
    try:
        rows = sink.rows
        if correct_tilts:
            rows = _corrected_tilts(rows, order, in_memory, calibration, opts)
        table = check_tilts(results_table(rows, order))
        sink.rewrite(_with_tilt_check(rows, table))
    finally:
        sink.close()
        _release_files()
    return table


def _release_files():
    """The curves and files this process keeps open for the workers' reads, let go."""
    from ..io import jpk

    clear_cache()           # an in-process executor's cache: not held after the call
    jpk.close_kept()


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
    curve was fitted in a map or alone).  A row whose ``tilt_correction`` is set (by
    ``fit_many(correct_tilts=True)``) was an outlier when first fitted and stays
    flagged; its ``tilt_spreads`` is that of its corrected tilt.

    Parameters
    ----------
    table : pandas.DataFrame
        A :func:`fit_many` table (changed in place).

    Returns
    -------
    pandas.DataFrame
        ``table`` with ``tilt_outlier`` and ``tilt_spreads`` (and ``tilt``/
        ``tilt_stderr`` when missing, as NaN); the numbers are in
        ``table.attrs["tilt_check"]`` {file: {median, spread, outliers}}.

    Warns
    -----
    UserWarning
        Naming the outliers of each map that has some.

    Examples
    --------
    >>> import pandas as pd
    >>> table = pd.DataFrame({"file": ["m"] * 5, "curve": range(5),
    ...                       "tilt": [1e-3, 1.01e-3, 0.99e-3, 1e-3, 1.01e-3],
    ...                       "tilt_stderr": [1e-6] * 5})
    >>> bool(check_tilts(table)["tilt_outlier"].any())
    False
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
    corrected = (table["tilt_correction"].fillna("").astype(str) != ""
                 if "tilt_correction" in table else None)
    for file, (index, score, middle, spread) in _map_tilt_scores(table).items():
        flagged = index[score > TILT_SPREADS]
        table.loc[index, "tilt_spreads"] = score
        table.loc[flagged, "tilt_outlier"] = True
        if corrected is not None:       # outliers when fitted; their row says what was done
            table.loc[index[corrected[index].to_numpy()], "tilt_outlier"] = True
        checks[file] = {"median": middle, "spread": spread,
                        "outliers": [int(table.at[i, "curve"]) for i in flagged]}
        if len(flagged):
            curves = ", ".join(str(c) for c in checks[file]["outliers"])
            warnings.warn(f"{file}: the baseline tilt of curve(s) {curves} disagrees with the "
                          f"map's (median {middle:.3g}, spread {spread:.2g}) beyond "
                          f"{TILT_SPREADS:g} spreads: a force before the contact may be in "
                          "their baseline (a longer approach helps)", UserWarning, stacklevel=3)
    table.attrs["tilt_check"] = checks
    return table


def _map_tilt_scores(table) -> dict:
    """{file: (row index, score, median, spread)} of each map with at least MIN_MAP_CURVES
    fitted tilts: score = |tilt - median| / sqrt(spread^2 + tilt_stderr^2)."""
    import numpy as np

    out = {}
    for file, rows in table.groupby("file", sort=False):
        tilt = rows["tilt"].astype(float)
        ok = tilt.notna()
        if ok.sum() < MIN_MAP_CURVES:
            continue
        values = tilt[ok].to_numpy()
        stderr = rows.loc[ok, "tilt_stderr"].astype(float).fillna(0.0).to_numpy()
        middle = median(values)
        spread = robust_std(values)     # 1.4826 x the median absolute deviation
        score = np.abs(values - middle) / np.sqrt(spread ** 2 + stderr ** 2 + 1e-300)
        out[file] = (rows.index[ok], score, middle, spread)
    return out


def _corrected_tilts(rows, order, in_memory, calibration, opts) -> list:
    """``rows`` with each tilt outlier not corrected before refitted, its baseline on the
    longest range of its free approach whose tilt agrees with the map's
    (:func:`afmid.force.baseline.map_tilt`), the row's ``tilt_correction`` saying what
    was done (or why the fit is kept)."""
    table = results_table(rows, order)
    if table.empty or "tilt" not in table:
        return rows
    done = (table["tilt_correction"].fillna("").astype(str) != ""
            if "tilt_correction" in table else None)
    out = list(rows)
    where = {(row["file"], row.get("curve")): i for i, row in enumerate(out)}
    for file, (index, score, middle, spread) in _map_tilt_scores(table).items():
        for i in index[score > TILT_SPREADS]:
            if done is not None and done[i]:
                continue
            key = (file, int(table.at[i, "curve"]))
            old = out[where[key]]
            out[where[key]] = _tilt_corrected(old, key, in_memory, calibration, opts,
                                              (middle, spread))
    return out


def _tilt_corrected(row, key, in_memory, calibration, opts, map_tilt) -> dict:
    """The row of one tilt outlier after the map tilt correction (see _corrected_tilts)."""
    import numpy as np

    from .batch_tasks import load_curves, tilt_refit

    middle, spread = map_tilt
    before = (f"tilt {row['tilt']:.3g} was {TILT_SPREADS:g}+ spreads off its map's "
              f"(median {middle:.3g}, spread {spread:.2g})")
    try:
        curve = in_memory.get(key) or load_curves(key[0], calibration, [key[1]])[key[1]]
    except Exception as exc:   # noqa: BLE001 - said in the row
        return {**row, "tilt_correction": f"{before}; not corrected: {error_text(exc)}"}
    new, region = tilt_refit(key[0], key[1], curve, opts, middle, spread, TILT_SPREADS)
    tilt = new.get("tilt")
    score = (np.inf if new["error"] or tilt is None else
             abs(tilt - middle) / np.sqrt(spread ** 2 + (new.get("tilt_stderr") or 0.0) ** 2
                                          + 1e-300))
    if score > TILT_SPREADS:
        why = new["error"] or ("no range of its free approach (REGION_SHARES of the "
                               "default range) has a tilt that agrees with the map's")
        return {**row, "tilt_correction": f"{before}; not corrected, the fit is kept: {why}"}
    where = region.chosen if region is not None else "its default range"
    return {**new, "tilt_correction": f"{before}; baseline refitted on {where} (the longest "
            f"range whose tilt agrees with the map's within {TILT_SPREADS:g} spreads): "
            f"tilt {tilt:.3g}"}


def _with_tilt_check(rows, table) -> list:
    """``rows`` with the tilt check's columns of ``table`` (the results file holds them)."""
    import pandas as pd

    if table.empty:
        return rows
    check = {}
    for file, curve, outlier, score in zip(table["file"], table["curve"],
                                           table["tilt_outlier"], table["tilt_spreads"]):
        check[(file, None if pd.isna(curve) else int(curve))] = (
            bool(outlier), None if pd.isna(score) else float(score))
    out = []
    for row in rows:
        outlier, score = check.get((row["file"], row.get("curve")), (False, None))
        out.append({**row, "tilt_outlier": outlier, "tilt_spreads": score})
    return out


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
    column's name and SI unit.

    Parameters
    ----------
    df : pandas.DataFrame
        A :func:`fit_many` table with the grid columns.
    column : str
        The column to draw.
    ax : matplotlib.axes.Axes, optional
        Where to draw (default: a new figure).

    Returns
    -------
    matplotlib.axes.Axes

    Raises
    ------
    DataError
        When the table lacks the grid columns or ``column``, or no row has a grid
        position.

    Examples
    --------
    >>> import pandas as pd
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> table = pd.DataFrame({"grid_index_x": [0, 1], "grid_index_y": [0, 0],
    ...                       "E_star": [1e3, 2e3]})
    >>> plot_map(table, "E_star").get_title()
    'E_star'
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
