"""What a worker of :func:`afmid.force.fit_many` runs: curves read, fitted, made rows.

Every task function here takes plain, picklable arguments (paths and curve indices,
or curves packed by :func:`pack`) and returns result rows, one dict per curve; an
exception of one curve becomes that curve's error row (:func:`error_row`), so a bad
curve never fails its task.  The power laws are fitted many curves at once
(:func:`fit_units`, :mod:`afmid.force.vectorised`), the other models curve by curve.
Each worker keeps the curves of the last file it read (:func:`clear_cache`).
"""

from __future__ import annotations

import os
import threading

from ..errors import AfmidError, DataError, FitError

__all__ = ["CHUNK", "result_row", "error_kind", "error_row", "error_text", "fit_curve",
           "fitted_row", "stacked", "fit_units", "scan_task", "scan_fit", "path_task",
           "paths_task", "curve_task", "curves_task", "pack", "unpack", "clear_cache",
           "file_cache", "load_curves", "tilt_refit"]

_GRID = ("position_x", "position_y", "grid_index_x", "grid_index_y")
CHUNK = 128               # curves per task at most for the stacked fits (force.vectorised)


def result_row(path, index, curve, fit, stiffness) -> dict:
    """The one place a fit becomes a results row.

    Parameters
    ----------
    path : str or Path
        The curve's file (or in-memory name).
    index : int
        The curve's index in it.
    curve : afmid.ForceCurve
        The curve (its meta gives the map position).
    fit : afmid.force.ContactFit
        Its fit.
    stiffness : dict or None
        {segment: SegmentStiffness} with a set-point.

    Returns
    -------
    dict
        The file, the map position, every parameter and its stderr, forces, tilt,
        k_s and quality flags; ``error`` and ``error_kind`` empty.  A fit whose E_star
        is only a lower bound (``modulus_bound`` "lower": a rigid contact with
        adhesion) adds ``E_star_lower_bound`` (and ``youngs_modulus_lower_bound``),
        equal to the fixed ``E_star`` it reports, which is then no measurement.

    Examples
    --------
    >>> callable(result_row)          # rows are made by fit_curve and fit_units
    True
    """
    row = {"file": str(path), "curve": index}
    for key in ("position_x", "position_y", "grid_index_x", "grid_index_y"):
        if curve.meta.get(key) is not None:
            row[key] = curve.meta[key]
    stderr = fit.stderr         # values and stderr without building lmfit Parameters
    for name, value in fit.values.items():
        row[name] = value
        row[f"{name}_stderr"] = stderr[name]
    if getattr(fit, "modulus_bound", None) == "lower":
        for name in ("E_star", "youngs_modulus"):
            if name in fit.values:
                row[f"{name}_lower_bound"] = fit.values[name]
    row["adhesion_force"] = fit.adhesion_force
    row["pull_off_force"] = fit.pull_off.force if fit.pull_off else None
    # the baseline tilt, compared across a map's curves after the batch (check_tilts)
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


def error_kind(exc, default="fit") -> str:
    """Why a curve failed, for the ``error_kind`` column.

    Parameters
    ----------
    exc : BaseException
    default : str, optional
        The kind of any other exception.

    Returns
    -------
    str
        "data" (the input, DataError), "fit" (FitError, or by default any other error
        of the fitting code: the same again on a retry) or "worker" (out of memory, an
        OS-level failure: not the data's fault, retried by ``resume``).

    Examples
    --------
    >>> error_kind(DataError("bad file")), error_kind(MemoryError())
    ('data', 'worker')
    """
    if isinstance(exc, DataError):
        return "data"
    if isinstance(exc, FitError):
        return "fit"
    if isinstance(exc, (MemoryError, OSError)):
        return "worker"
    return default


def error_row(file, index, exc, curve=None, *, kind=None, grid=None) -> dict:
    """The row of a curve (``index``) or file (``index`` None) that failed with ``exc``.

    Parameters
    ----------
    file : str or Path
    index : int or None
    exc : BaseException
    curve : afmid.ForceCurve, optional
        The curve, whose meta gives the map position.
    kind : str, optional
        The ``error_kind`` (default: :func:`error_kind` of ``exc``).
    grid : dict, optional
        The map position of a curve not at hand.

    Returns
    -------
    dict

    Examples
    --------
    >>> error_row("a.txt", 3, FitError("no fit"))["error_kind"]
    'fit'
    """
    row = {"file": str(file), "curve": index}
    meta = curve.meta if curve is not None else (grid or {})
    for key in _GRID:
        if meta.get(key) is not None:
            row[key] = meta[key]
    text = error_text(exc)
    row.update(converged=False, n_warnings=0, warnings="", error=text,
               error_kind=kind or error_kind(exc))
    return row


def error_text(exc) -> str:
    """The ``error`` cell of ``exc``: afmid's own message, else the type and message.

    Parameters
    ----------
    exc : BaseException

    Returns
    -------
    str

    Examples
    --------
    >>> error_text(ValueError("x"))
    'ValueError: x'
    """
    text = str(exc) if isinstance(exc, AfmidError) else f"{type(exc).__name__}: {exc}"
    return text or type(exc).__name__


def fit_curve(file, index, curve, opts) -> dict:
    """Fit one curve; any exception becomes an error row (one bad curve never stops a batch).

    Parameters
    ----------
    file : str
    index : int
    curve : afmid.ForceCurve
    opts : dict
        The fit options of :func:`~afmid.force.fit_many`: ``model``, ``tip_radius``,
        ``poisson``, ``half_angle`` and ``setpoint``.

    Returns
    -------
    dict

    Examples
    --------
    >>> opts = {"model": "hertz", "tip_radius": 1e-8, "poisson": None,
    ...         "half_angle": None, "setpoint": None}
    >>> fit_curve("x", 0, None, opts)["error_kind"]
    'fit'
    """
    from .fit import fit_contact

    try:
        fit = fit_contact(curve, opts["model"], tip_radius=opts["tip_radius"],
                          poisson=opts["poisson"], half_angle=opts["half_angle"])
    except Exception as exc:   # noqa: BLE001 - reported in the row
        return error_row(file, index, exc, curve)
    return fitted_row(file, index, curve, fit, opts)


def fitted_row(file, index, curve, fit, opts) -> dict:
    """The row of a fit, the contact stiffness added with a set-point.

    An exception there becomes an error row, as in :func:`fit_curve`.

    Parameters
    ----------
    file : str
    index : int
    curve : afmid.ForceCurve
    fit : afmid.force.ContactFit
    opts : dict
        The fit options of :func:`~afmid.force.fit_many`: ``model``, ``tip_radius``,
        ``poisson``, ``half_angle`` and ``setpoint``.

    Returns
    -------
    dict

    Examples
    --------
    >>> opts = {"model": "hertz", "tip_radius": 1e-8, "poisson": None,
    ...         "half_angle": None, "setpoint": None}
    >>> fitted_row("x", 0, None, None, opts)["error"] != ""
    True
    """
    from .calibration import contact_stiffness

    try:
        stiffness = None
        if opts["setpoint"] is not None:        # the segments the curve has
            stiffness = contact_stiffness(curve, opts["setpoint"]).segments
        return result_row(file, index, curve, fit, stiffness)
    except Exception as exc:   # noqa: BLE001 - reported in the row
        return error_row(file, index, exc, curve)


def stacked(opts) -> bool:
    """Whether the model's fits run stacked, many curves per call (force.vectorised).

    Parameters
    ----------
    opts : dict
        The fit options of :func:`~afmid.force.fit_many`: ``model``, ``tip_radius``,
        ``poisson``, ``half_angle`` and ``setpoint``.

    Returns
    -------
    bool

    Examples
    --------
    >>> stacked({"model": "hertz"}), stacked({"model": "jkr"})
    (True, False)
    """
    from .vectorised import VECTORISED_MODELS

    return opts["model"] in VECTORISED_MODELS


def fit_units(units, opts) -> list:
    """Rows of (file, index, curve) triples, stacked for the power laws.

    The power laws are fitted on one array per chunk
    (:func:`~afmid.force.vectorised.fit_contact_many`, the same results as
    fit_contact), the other models curve by curve.

    Parameters
    ----------
    units : list of (str, int, afmid.ForceCurve)
    opts : dict
        The fit options of :func:`~afmid.force.fit_many`: ``model``, ``tip_radius``,
        ``poisson``, ``half_angle`` and ``setpoint``.

    Returns
    -------
    list of dict
        One results row per curve (:func:`result_row` or :func:`error_row`).

    Examples
    --------
    >>> opts = {"model": "hertz", "tip_radius": 1e-8, "poisson": None,
    ...         "half_angle": None, "setpoint": None}
    >>> fit_units([], opts)
    []
    """
    if len(units) < 2 or not stacked(opts):
        return [fit_curve(file, index, curve, opts) for file, index, curve in units]
    from .vectorised import fit_contact_many

    fits = fit_contact_many([curve for _, _, curve in units], opts["model"],
                            tip_radius=opts["tip_radius"], poisson=opts["poisson"],
                            half_angle=opts["half_angle"])
    return [error_row(file, index, fit, curve) if isinstance(fit, Exception)
            else fitted_row(file, index, curve, fit, opts)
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


def scan_task(path, calibration):
    """How many curves a file holds, read in a worker (a map: its first curve only).

    Parameters
    ----------
    path : str
    calibration : (float or None, float or None)
        The spring constant (N/m) and InvOLS (m/V) overrides.

    Returns
    -------
    (int, None) or (None, dict)
        The count, or the file's error row saying why it cannot be read.

    Examples
    --------
    >>> scan_task("no-such-file.txt", (None, None))[1]["error_kind"]
    'data'
    """
    count, _, error = _scan_one(path, calibration)
    return count, error


def _scan_one(path, calibration):
    """(number of curves, first curve or None, None) of a file, reading a JPK or NanoScope
    map's first curve only, or (None, None, the file's error row saying why it cannot be
    read)."""
    from ..io import vendor

    try:
        part = vendor.force_curves_part(path, [0])
        if part is None:
            curves = _load(path, calibration)
            return len(curves), curves[0] if curves else None, None
        return part[0], _calibrated(part[1][0], calibration), None
    except Exception as exc:   # noqa: BLE001
        return None, None, error_row(path, None, exc, kind=error_kind(exc, "data"))


def scan_fit(paths, calibration, opts, done):
    """:func:`scan_task` of several files, fitting right here those that hold one curve.

    A folder of single curves is then read once, not once to count and once to fit.

    Parameters
    ----------
    paths : list of str
    calibration : (float or None, float or None)
        The spring constant and InvOLS overrides.
    opts : dict
        The fit options of :func:`~afmid.force.fit_many`: ``model``, ``tip_radius``,
        ``poisson``, ``half_angle`` and ``setpoint``.
    done : iterable of (str, int)
        The (file, curve) pairs already in the results (resume), not fitted again.

    Returns
    -------
    (list of (int, dict or None, bool), list of dict)
        Per path (count, error row, whether fitted here), and the rows of those fitted.

    Examples
    --------
    >>> opts = {"model": "hertz", "tip_radius": 1e-8, "poisson": None,
    ...         "half_angle": None, "setpoint": None}
    >>> scan_fit(["no-such-file.txt"], (None, None), opts, [])[0][0][2]
    False
    """
    done = set(done)
    found, units, rows = [], [], []
    for path in paths:
        count, first, error = _scan_one(path, calibration)
        fitted = error is None and count == 1
        if fitted and (str(path), 0) not in done:
            units.append((str(path), 0, first))
            if len(units) >= CHUNK:
                rows += fit_units(units, opts)
                units = []
        found.append((count, error, fitted))
    return found, rows + fit_units(units, opts)


def path_task(path, indices, calibration, opts):
    """:func:`paths_task` of one file's curve indices.

    Parameters
    ----------
    path : str
    indices : list of int
    calibration : (float or None, float or None)
    opts : dict
        The fit options of :func:`~afmid.force.fit_many`: ``model``, ``tip_radius``,
        ``poisson``, ``half_angle`` and ``setpoint``.

    Returns
    -------
    list of dict
        One results row per curve (:func:`result_row` or :func:`error_row`).

    Examples
    --------
    >>> opts = {"model": "hertz", "tip_radius": 1e-8, "poisson": None,
    ...         "half_angle": None, "setpoint": None}
    >>> path_task("no-such-file.txt", [0, 1], (None, None), opts)[1]["curve"]
    1
    """
    return paths_task([(path, indices)], calibration, opts)


def paths_task(groups, calibration, opts):
    """Rows of the curves of several files, fitted together (stacked for the power laws).

    Parameters
    ----------
    groups : list of (str, list of int)
        (path, curve indices) per file.
    calibration : (float or None, float or None)
        The spring constant and InvOLS overrides.
    opts : dict
        The fit options of :func:`~afmid.force.fit_many`: ``model``, ``tip_radius``,
        ``poisson``, ``half_angle`` and ``setpoint``.

    Returns
    -------
    list of dict
        One results row per curve (:func:`result_row` or :func:`error_row`).
        A file that cannot be read gives an error row per curve.

    Examples
    --------
    >>> opts = {"model": "hertz", "tip_radius": 1e-8, "poisson": None,
    ...         "half_angle": None, "setpoint": None}
    >>> len(paths_task([("no-such-file.txt", [0, 1])], (None, None), opts))
    2
    """
    rows, units = [], []
    for path, indices in groups:
        try:
            curves = _load_some(path, calibration, list(indices))
        except Exception as exc:   # noqa: BLE001
            kind = error_kind(exc, default="data")
            rows += [error_row(path, i, exc, kind=kind) for i in indices]
            continue
        units += [(str(path), i, curves[i]) for i in indices]
    return rows + fit_units(units, opts)


def curve_task(file, index, packed, opts):
    """:func:`curves_task` of one packed curve.

    Parameters
    ----------
    file : str
    index : int
    packed : tuple
        The curve as :func:`pack` made it.
    opts : dict
        The fit options of :func:`~afmid.force.fit_many`: ``model``, ``tip_radius``,
        ``poisson``, ``half_angle`` and ``setpoint``.

    Returns
    -------
    list of dict
        One results row per curve (:func:`result_row` or :func:`error_row`).

    Examples
    --------
    >>> opts = {"model": "hertz", "tip_radius": 1e-8, "poisson": None,
    ...         "half_angle": None, "setpoint": None}
    >>> curve_task("x", 0, None, opts)[0]["file"]
    'x'
    """
    return curves_task([(file, index, packed)], opts)


def curves_task(items, opts):
    """Rows of in-memory curves, packed to travel (see :func:`pack`).

    Parameters
    ----------
    items : list of (str, int, tuple)
        (file, index, packed curve).
    opts : dict
        The fit options of :func:`~afmid.force.fit_many`: ``model``, ``tip_radius``,
        ``poisson``, ``half_angle`` and ``setpoint``.

    Returns
    -------
    list of dict
        One results row per curve (:func:`result_row` or :func:`error_row`).

    Examples
    --------
    >>> opts = {"model": "hertz", "tip_radius": 1e-8, "poisson": None,
    ...         "half_angle": None, "setpoint": None}
    >>> curves_task([], opts)
    []
    """
    rows, units = [], []
    for file, index, packed in items:
        try:
            units.append((file, index, unpack(packed)))
        except Exception as exc:   # noqa: BLE001
            rows.append(error_row(file, index, exc))
    return rows + fit_units(units, opts)


# Data objects are immutable (read-only meta mapping) and do not pickle as they are: a
# curve travels to a process or a cluster as (class, {slot: value}) and is rebuilt
# there slot by slot, an exact copy with no re-validation.

def pack(obj):
    """An afmid data object as (marker, class, {slot: value}), which pickles.

    Data objects are immutable (read-only meta mapping) and do not pickle as they
    are; :func:`unpack` rebuilds the exact copy, slot by slot, with no re-validation.
    Anything else is returned as it is.

    Parameters
    ----------
    obj : object

    Returns
    -------
    object

    Examples
    --------
    >>> import numpy as np
    >>> from afmid.data import Segment
    >>> seg = Segment(np.arange(8.0), deflection=np.zeros(8), name="approach")
    >>> unpack(pack(seg)).name
    'approach'
    """
    from ..data_base import DataObject

    if not isinstance(obj, DataObject):
        return obj
    state = {}
    for klass in type(obj).__mro__:
        for slot in getattr(klass, "__slots__", ()):
            if hasattr(obj, slot):
                value = getattr(obj, slot)
                state[slot] = dict(value) if slot == "_meta" else pack(value)
    return ("afmid-data-object", type(obj), state)


def unpack(packed):
    """The data object :func:`pack` packed (anything else as it is).

    Parameters
    ----------
    packed : object

    Returns
    -------
    object
        Its arrays read-only, as the original's.

    Examples
    --------
    >>> unpack(3.0)
    3.0
    """
    import numpy as np
    from types import MappingProxyType

    if not (isinstance(packed, tuple) and len(packed) == 3 and packed[0] == "afmid-data-object"):
        return packed
    _, cls, state = packed
    obj = object.__new__(cls)
    for slot, value in state.items():
        if slot == "_meta":
            continue
        value = unpack(value)
        if isinstance(value, np.ndarray):
            value.flags.writeable = False
        object.__setattr__(obj, slot, value)
    object.__setattr__(obj, "_meta", MappingProxyType(dict(state.get("_meta", {}))))
    return obj


def clear_cache():
    """Forget the curves this process keeps of the last file it read.

    Returns
    -------
    None

    Examples
    --------
    >>> clear_cache()
    """
    with _CACHE_LOCK:
        _CACHE.clear()


def file_cache():
    """(cache dict, its lock) of this process, as they are now (a fork renews both).

    Returns
    -------
    (dict, threading.Lock)

    Examples
    --------
    >>> cache, lock = file_cache()
    >>> isinstance(cache, dict)
    True
    """
    return _CACHE, _CACHE_LOCK



def load_curves(path, calibration, indices) -> dict:
    """{index: curve} of some curves of a file (a JPK or NanoScope map: those only).

    Parameters
    ----------
    path : str or Path
    calibration : (float or None, float or None)
        The spring constant (N/m) and InvOLS (m/V) overrides.
    indices : list of int

    Returns
    -------
    dict

    Raises
    ------
    DataError
        When the file cannot be read.

    Examples
    --------
    >>> try:
    ...     load_curves("no-such-file.txt", (None, None), [0])
    ... except DataError as exc:
    ...     print(type(exc).__name__)
    DataError
    """
    return _load_some(path, calibration, list(indices))


def tilt_refit(file, index, curve, opts, median, spread, spreads):
    """(row, baseline selection or None): ``curve`` refitted with the map tilt rule.

    The baseline takes the longest range of its free approach whose tilt agrees with
    the map's (:func:`afmid.force.baseline.map_tilt`); the row is as :func:`fit_curve`
    makes it.

    Parameters
    ----------
    file : str
    index : int
    curve : afmid.ForceCurve
    opts : dict
        The fit options of :func:`~afmid.force.fit_many`.
    median, spread : float
        The map's median tilt and its robust spread.
    spreads : float
        How many combined spreads a tilt may lie off the median.

    Returns
    -------
    (dict, afmid.selection.Selection or None)
        The row, and the fit's "baseline region" selection (None when the fit failed).

    Examples
    --------
    >>> opts = {"model": "hertz", "tip_radius": 1e-8, "poisson": None,
    ...         "half_angle": None, "setpoint": None}
    >>> tilt_refit("x", 0, None, opts, 1e-3, 1e-5, 5.0)[1] is None
    True
    """
    from .baseline import map_tilt
    from .fit import fit_contact

    with map_tilt(median, spread, spreads):      # the contact stiffness's baseline too
        try:
            fit = fit_contact(curve, opts["model"], tip_radius=opts["tip_radius"],
                              poisson=opts["poisson"], half_angle=opts["half_angle"])
        except Exception as exc:   # noqa: BLE001 - reported in the row
            return error_row(file, index, exc, curve), None
        row = fitted_row(file, index, curve, fit, opts)
    region = [s for s in fit.selection if s.what == "baseline region"]
    return row, (region[0] if region else None)
