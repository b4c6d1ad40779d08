"""Finding the step in a creep record: its time and amplitude, the baseline, the hold.

A creep record is a command ``u`` that steps from one level to another (at once,
or as a ramp) and a response ``y`` that follows it and creeps.  This module
finds, from ``u`` alone, where the step starts and ends, its amplitude, the
pre-step baseline and the end of the hold (the next move of ``u``, e.g. the
retract of a JPK stress-relaxation curve), and decides whether the record is an
open-loop step (``y`` creeps) or a closed-loop hold (``y`` is held by a sensor
loop and the command creeps instead).  Nothing here fits a creep law.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from afmid.data import CreepTrace
from afmid.errors import DataError

# Relative spread of the sampling interval above which a record counts as
# non-uniform (the log-time binning and the discrete filters assume one rate).
UNIFORM_TOLERANCE = 1e-3
# A sample moves "fast" when its change exceeds this share of the step.
MOVING_SHARE = 2e-3
# The response must keep creeping for at least this long after the step (s),
# and over at least this many decades beyond the skipped transient.
MIN_HOLD_S, MIN_DECADES = 1.0, 1.0
MIN_BASELINE_POINTS = 5
# Below this ratio of response change to command change during the hold, the
# record is a closed-loop hold (the sensor holds y, the command creeps).
CLOSED_LOOP_RATIO = 0.2


@dataclass(frozen=True)
class StepInfo:
    """Where the step is: indices into the trace, times in s, amplitudes in SI.

    ``t_step`` is the equivalent step time: the first sample at the new level
    for a one-sample step, the middle of the ramp otherwise (an LTI system's
    response to a ramp of length T, long after it, is its step response
    delayed by T/2).  ``i_hold``..``i_stop`` (exclusive) is the hold that the
    fit uses, ``0``..``i_start`` (exclusive) the pre-step baseline.
    ``closed_loop``: the response was held and the command crept, so the
    roles are swapped (``command``/``response`` say which column is which).

    Parameters
    ----------
    i_start : int
        First sample of the step (the baseline is ``0..i_start``).
    i_hold : int
        First sample of the hold.
    i_stop : int
        End of the hold (exclusive).
    t_step : float
        Equivalent step time (s).
    ramp_s : float
        Duration of the step's ramp (s; 0 for a one-sample step).
    command_step : float
        Step of the command (V, or m for a closed-loop hold).
    response_step : float
        Step of the response (m, or V for a closed-loop hold).
    closed_loop : bool
        True for a closed-loop hold.
    command, response : str
        Which column (``"u"`` or ``"y"``) is the command and which the response.
    source : str or None
        The record's file.

    Examples
    --------
    >>> import afmid
    >>> from pathlib import Path
    >>> sim = Path(afmid.__file__).parent.parent / "datasets" / "sim"
    >>> trace = afmid.read_creep(sim / "creep_lti_10V.tsv")
    >>> step = find_step(trace, skip=0.02)
    >>> step.t_step, step.command_step, step.closed_loop
    (5.0, 10.0, False)
    """
    i_start: int
    i_hold: int
    i_stop: int
    t_step: float
    ramp_s: float
    command_step: float
    response_step: float
    closed_loop: bool
    command: str
    response: str
    source: str | None


def check_uniform(t, source=None) -> float:
    """The sampling interval (s) of a uniformly sampled record; DataError otherwise.

    Parameters
    ----------
    t : array_like
        Time stamps (s).
    source : str, optional
        The file, named in the error.

    Returns
    -------
    float
        The median sampling interval (s).

    Raises
    ------
    DataError
        For repeated, decreasing or non-uniform time stamps.

    Examples
    --------
    >>> check_uniform([0.0, 0.5, 1.0, 1.5])
    0.5
    """
    t = np.asarray(t, float)
    dt = np.diff(t)
    if len(dt) == 0 or np.any(dt <= 0):
        i = int(np.flatnonzero(dt <= 0)[0]) + 1 if len(dt) else 0
        raise DataError(f"time stamps are repeated or decreasing at index {i}", source=source)
    median = float(np.median(dt))
    spread = float(np.max(np.abs(dt - median))) / median
    if spread > UNIFORM_TOLERANCE:
        i = int(np.argmax(np.abs(dt - median))) + 1
        raise DataError(f"non-uniform time stamps (interval {dt[i - 1]:.6g} s at index {i} "
                        f"vs the usual {median:.6g} s); creep fits need one sample rate: "
                        "resample, or use afmid.creep.uniform_hold for vendor records "
                        "sampled at several rates", source=source)
    return median


def find_step(trace: CreepTrace, *, skip: float) -> StepInfo:
    """Locate the step in ``trace.u`` and the hold after it (see :class:`StepInfo`).

    Parameters
    ----------
    trace : CreepTrace
        One uniformly sampled step record.
    skip : float
        Seconds of fast transient after the step that the fit leaves out (the hold
        must last a decade beyond it).

    Returns
    -------
    StepInfo
        The step, the baseline and the hold.

    Raises
    ------
    DataError
        For non-uniform sampling, no step or a negative one, too short a baseline or
        hold, or a response that does not step.

    Examples
    --------
    >>> import afmid
    >>> from pathlib import Path
    >>> sim = Path(afmid.__file__).parent.parent / "datasets" / "sim"
    >>> trace = afmid.read_creep(sim / "creep_lti_10V.tsv")
    >>> step = find_step(trace, skip=0.02)
    >>> step.i_hold > step.i_start
    True
    """
    source = trace.meta.get("source")
    check_uniform(trace.t, source)
    u, y, t = trace.u, trace.y, trace.t
    start, end, amplitude = _main_transition(u, source)
    if amplitude <= 0:
        raise DataError(f"the step in u is negative ({amplitude:.4g} {trace.u_unit}); a creep "
                        "fit needs a positive step: negate u and y for a step down",
                        source=source)
    if start < MIN_BASELINE_POINTS:
        raise DataError(f"only {start} samples before the step: at least "
                        f"{MIN_BASELINE_POINTS} are needed for the baseline", source=source)
    stop = _next_transition(u, end, amplitude)
    if stop - end < 20:
        _check_hold(t, float(t[end]), end, stop, skip, source)
    closed = _is_closed_loop(u, y, end, stop)
    command = y if closed else u
    if closed:          # the held position is the command: the hold starts when it settles
        end = _settled(y, end, stop)
    ramp = float(t[end] - t[start]) if end > start + 1 else 0.0
    t_step = _equivalent_step_time(t, command, start, end)
    _check_hold(t, t_step, end, stop, skip, source)
    command_step = float(np.median(command[end:stop][: max(3, (stop - end) // 20)])
                         - np.median(command[:start]))
    response = u if closed else y
    response_step = float(np.median(response[end:stop][: max(3, (stop - end) // 20)])
                          - np.median(response[:start]))
    if closed and command_step <= 0:
        raise DataError(f"closed-loop hold with a negative position step "
                        f"({command_step:.4g} m); negate u and y", source=source)
    _check_response_step(response, start, end, stop, response_step,
                         "u" if closed else "y", source)
    return StepInfo(i_start=start, i_hold=end, i_stop=stop, t_step=t_step, ramp_s=ramp,
                    command_step=command_step, response_step=response_step,
                    closed_loop=closed, command="y" if closed else "u",
                    response="u" if closed else "y", source=source)


# The response's step must stand this many standard errors (of the two medians it is
# the difference of) above zero: below it the "creep" is noise and the fit has nothing
# to scale by (a flat or zero sensor signal would divide by zero inside LAPACK).
RESPONSE_STEP_SIGMAS = 5.0


def _check_response_step(response, start, end, stop, response_step, name, source):
    """DataError unless the response follows the command's step clearly above its noise."""
    after = max(3, (stop - end) // 20)
    sigma = robust_noise(response)
    stderr = 1.2533 * sigma * np.sqrt(1.0 / after + 1.0 / start)   # of a median difference
    if response_step == 0 or abs(response_step) <= RESPONSE_STEP_SIGMAS * stderr:
        span = float(np.max(response) - np.min(response))
        raise DataError(f"the response {name} does not follow the step in the command: its "
                        f"step is {response_step:.3g} (noise {sigma:.3g} per sample, range "
                        f"{span:.3g}); a flat, constant or pure-noise sensor signal has no "
                        "creep to fit (check the column and the sensor)", source=source)


def _settled(y, end, stop):
    """First index from which the held position stays within tolerance of its level."""
    level = np.median(y[stop - max(3, (stop - end) // 10):stop])
    span = float(np.max(y) - np.min(y))
    tol = max(5 * robust_noise(y[end:stop]), 1e-3 * span)
    outside = np.flatnonzero(np.abs(y[end:stop] - level) > tol)
    return end if len(outside) == 0 else end + int(outside[-1]) + 1


def _equivalent_step_time(t, command, start, end):
    """Centroid of the command's move: the end for a one-sample step, the middle of a
    linear ramp; an LTI response long after the move sees a step at that time."""
    if end <= start + 1:
        return float(t[end])
    level0, level1 = command[start], command[end]
    fraction = (command[start + 1:end] - level0) / (level1 - level0)
    return float(t[end] - np.sum(np.clip(fraction, 0, 1)) * (t[1] - t[0]))


def _main_transition(u, source):
    """(first moving index, first index at the new level, amplitude) of the largest move."""
    span = float(np.max(u) - np.min(u))
    noise = robust_noise(u)
    if span <= 20 * noise or span == 0:
        raise DataError("no step in u: the command is constant within its noise "
                        f"(range {span:.3g}, noise {noise:.3g})", source=source)
    moving = np.abs(np.diff(u)) > max(MOVING_SHARE * span, 5 * noise)
    runs = _runs(moving, gap=3)
    steps = [(a, b + 1, float(u[b + 1] - u[a])) for a, b in runs]
    big = [s for s in steps if abs(s[2]) >= 0.5 * span]
    if not big:
        raise DataError("no step in u: the command moves gradually, without a step of at "
                        "least half its range", source=source)
    return big[0]


def _next_transition(u, end, amplitude):
    """End (exclusive) of the hold: where u leaves its level again by a fast move."""
    moving = np.abs(np.diff(u[end:])) > MOVING_SHARE * abs(amplitude)
    for a, b in _runs(moving, gap=3):
        if abs(u[end + b + 1] - u[end + a]) > 0.05 * abs(amplitude):
            return end + a + 1
    return len(u)


def _runs(mask, gap):
    """[(first, last)] index runs of True in ``mask``, merging runs closer than ``gap``."""
    idx = np.flatnonzero(mask)
    if len(idx) == 0:
        return []
    breaks = np.flatnonzero(np.diff(idx) > gap)
    firsts = np.concatenate([[idx[0]], idx[breaks + 1]])
    lasts = np.concatenate([idx[breaks], [idx[-1]]])
    return list(zip(firsts.tolist(), lasts.tolist()))


def robust_noise(x):
    """Robust per-sample noise from first differences (insensitive to steps and trends).

    Parameters
    ----------
    x : array_like
        Uniformly sampled values.

    Returns
    -------
    float
        1.4826 MAD of the first differences over sqrt(2): the white-noise standard
        deviation per sample (0 for a constant or quantised-flat record).

    Examples
    --------
    >>> round(robust_noise(np.random.default_rng(0).standard_normal(10000)), 1)
    1.0
    """
    d = np.diff(np.asarray(x, float))
    # both arrays are this function's own, so the medians may reorder them in place
    # (an order statistic does not depend on the order: same values, two copies fewer)
    centre = np.median(d, overwrite_input=True)
    return float(1.4826 * np.median(np.abs(d - centre), overwrite_input=True) / np.sqrt(2.0))


def _check_hold(t, t_step, end, stop, skip, source):
    hold = float(t[stop - 1] - t_step)
    if hold < MIN_HOLD_S or hold < skip * 10 ** MIN_DECADES or stop - end < 20:
        raise DataError(f"the record ends {hold:.3g} s after the step ({stop - end} samples): "
                        f"too short to see creep (need >= {MIN_HOLD_S:g} s, >= "
                        f"{MIN_DECADES:g} decade beyond the {skip:g} s transient and >= 20 "
                        "samples)", source=source)


def _is_closed_loop(u, y, end, stop):
    """True when y stays put during the hold while u keeps moving (a sensor loop holds y)."""
    n = stop - end
    early, late = slice(end, end + max(2, n // 20)), slice(stop - max(2, n // 20), stop)
    du = abs(np.median(u[late]) - np.median(u[early]))
    dy = abs(np.median(y[late]) - np.median(y[early]))
    return bool(du > 20 * robust_noise(u[end:stop]) and dy < CLOSED_LOOP_RATIO * du)


def uniform_hold(trace: CreepTrace, *, orient=True) -> CreepTrace:
    """A record sampled at several rates, resampled onto its hold's rate, step up.

    A vendor record (JPK: ramps faster than holds) is resampled onto the hold's rate
    by linear interpolation, and oriented so the step is positive.  The fit skips the
    ramp anyway, so interpolating it loses nothing it uses; the hold itself keeps its
    own samples.  ``orient``: negate u and y when the main step goes down (JPK heights
    fall toward the sample).

    Parameters
    ----------
    trace : CreepTrace
        The record, possibly sampled at several rates.
    orient : bool
        Negate u and y when the main step goes down.

    Returns
    -------
    CreepTrace
        The record on one uniform grid; its ``meta["warnings"]`` say so.

    Examples
    --------
    >>> import numpy as np
    >>> from afmid.data import CreepTrace
    >>> t = np.concatenate([np.arange(0.0, 1.0, 0.01), np.arange(1.0, 30.0, 0.1)])
    >>> u = np.where(t >= 0.5, -1.0, 0.0)
    >>> held = uniform_hold(CreepTrace(t, u, 1e-7 * u))
    >>> round(float(held.t[1] - held.t[0]), 6), float(held.u[-1])
    (0.1, 1.0)
    """
    t, u, y = trace.t, trace.u, trace.y
    dt = np.diff(t)
    rate_of_longest = _longest_uniform_interval(dt)
    grid = np.arange(t[0], t[-1] + rate_of_longest / 2, rate_of_longest)
    grid = grid[grid <= t[-1]]
    u_new, y_new = np.interp(grid, t, u), np.interp(grid, t, y)
    if orient:
        span = np.max(u_new) - np.min(u_new)
        runs = _runs(np.abs(np.diff(u_new)) > MOVING_SHARE * span, gap=3)
        big = [(a, b) for a, b in runs if abs(u_new[b + 1] - u_new[a]) >= 0.5 * span]
        if big and u_new[big[0][1] + 1] < u_new[big[0][0]]:
            u_new, y_new = -u_new, -y_new
    meta = dict(trace.meta)
    meta["warnings"] = list(meta.get("warnings", ())) + [
        f"resampled onto {1 / rate_of_longest:.6g} Hz (the hold's rate) for the creep fit"]
    return CreepTrace(grid, u_new, y_new, u_unit=trace.u_unit, meta=meta)


def _longest_uniform_interval(dt):
    """The sampling interval of the longest run of equal intervals (the hold's)."""
    rounded = np.round(dt / np.median(dt), 6)
    change = np.flatnonzero(np.diff(rounded) != 0)
    bounds = np.concatenate([[0], change + 1, [len(dt)]])
    lengths = np.diff(bounds)
    k = int(np.argmax(lengths))
    return float(np.median(dt[bounds[k]:bounds[k + 1]]))
