"""The preprocessing of :mod:`afmid.force.vectorised`: fit.observe for a chunk of curves,
with the robust baseline lines of every curve fitted together.

Every stacked step is the per-curve one row by row: the baseline iterations of
:func:`afmid.force.baseline.baseline_and_contact` (a line with a snap-in surface, whose
van der Waals tail test needs its statistics, is fitted by the baseline module itself),
the Huber-Newton steps then reweighting of :func:`afmid.robust.robust_line` on padded
rows with per-row 2 x 2 systems in closed form, the medians (Theil-Sen start, scale)
per row by :mod:`afmid.robust`'s own functions.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from .. import robust as _robust
from ..robust import RobustLine, line_in_x, robust_std, subsample_scale, theil_sen
from . import baseline as _baseline
from . import sweep as _sweep
from .baseline import (BaselineFit, final_contact, fit_length, rough_contact_index,
                       rough_stride, snap_in_surface)
from .contact_point import locate_contact
from .events import find_pull_in, find_pull_off
from .laws import ADHESIVE
from .prepared import Reference, apply_reference, companion_of, reference_sweep, segment_of
from .sweep import check_arrays
from .vectorised_solver import blocks, sums

__all__ = ["observe_many"]


def observe_many(curves, segment, model):
    """What :func:`afmid.force.fit.observe` gives for each curve, its baselines stacked.

    The same preprocessing (preprocess.prepare_with_companion), with the robust baseline
    lines of every curve fitted together (:func:`_baselines_and_contacts`).

    Parameters
    ----------
    curves : sequence of afmid.ForceCurve
        The chunk.
    segment : {"approach", "retract"}
        The segment each fit uses.
    model : str
        The contact model (an adhesive one gives None: it takes the per-curve path).

    Returns
    -------
    list
        Per curve, ``observe(curve, segment, None, model)``'s dict (prepared segment,
        pull-off, adhesion, pull-in) or None: that curve takes the per-curve path
        (which raises what preprocessing raises).

    Examples
    --------
    >>> from afmid.force.example import example_curve
    >>> curve = example_curve()     # Hertz: E* 1 MPa, R 30 nm, k_c 0.1 N/m, z0 = 0
    >>> seen = observe_many([curve], "approach", "hertz")
    >>> sorted(seen[0])
    ['adhesion', 'prepared', 'pull_in', 'pull_off']
    """
    sweeps, segs = [], []
    for curve in curves:
        try:
            seg, sweep = segment_of(curve, segment), reference_sweep(curve, False)
        except Exception:       # noqa: BLE001
            seg = sweep = None
        segs.append(seg)
        sweeps.append(sweep)
    found = _baselines_and_contacts(sweeps)
    out = []
    for curve, seg, sweep, pair in zip(curves, segs, sweeps, found):
        try:
            out.append(None if pair is None else _observed(curve, seg, sweep, pair, segment,
                                                            model))
        except Exception:       # noqa: BLE001
            out.append(None)
    return out


def _observed(curve, seg, sweep, pair, segment, model):
    """prepared.reference_sweep, prepare_with_companion and fit.observe from here on."""
    baseline, contact = pair
    if sweep.name == "retract":         # indices back to the retract's own order
        last = len(sweep.z) - 1
        contact = replace(contact, index=last - contact.index,
                          threshold_index=last - contact.threshold_index)
    reference = Reference(sweep.sign, baseline, contact, contact.z)
    prepared = apply_reference(curve, seg, reference)
    prepared.require_force()
    prepared, companion = companion_of(curve, prepared, reference)
    approach, retract = ((prepared, companion) if segment == "approach"
                         else (companion, prepared))
    if model in ADHESIVE:
        return None
    pull_off = find_pull_off(retract) if retract is not None else None
    adhesion = float(np.min(retract.force)) if retract is not None else None
    return {"prepared": prepared, "pull_off": pull_off, "adhesion": adhesion,
            "pull_in": find_pull_in(approach) if approach is not None else None}


def _baselines_and_contacts(sweeps):
    """[(Baseline, ContactEstimate) or None] per sweep: baseline.baseline_and_contact
    (z, signal, refine=True) step by step, the plain robust lines of all sweeps fitted
    together at each step (:func:`_robust_lines`); a line with a snap-in surface (its
    van der Waals tail test) is fitted by preprocess itself."""
    out = [None] * len(sweeps)
    rows = {}                   # i -> [z, d, source, fit, fitted, last]
    first = []
    for i, sweep in enumerate(sweeps):
        if sweep is None:
            continue
        try:
            z, d = check_arrays(sweep.z, sweep.signal, sweep.source)
            n_fit = fit_length(z, rough_contact_index(z, d), 0.5)[1]
        except Exception:       # noqa: BLE001
            continue
        if n_fit < _sweep.MIN_CONTACT_POINTS:
            continue            # _BaselineFit raises
        rows[i] = [z, d, sweep.source, None, None, None]
        first.append((i, n_fit, None, rough_stride(n_fit)))   # the rough line's subsample
    _fit_lines(rows, first, 0.5)
    for _ in range(2):
        plain = []
        for i in list(rows):
            z, d, source, fit, fitted, _ = rows[i]
            try:
                corrected = d - fit.baseline.evaluate(z)
                contact = locate_contact(z, corrected, noise=fit.baseline.noise,
                                           source=source, refine=False)
                rows[i][5] = corrected, contact     # on this row's line, if it stays
                surface = snap_in_surface(contact)
                if fitted is None or (contact.index != fitted[0]
                                      and not fit.covers(contact.index, surface)):
                    rows[i][5] = None
                    if surface is not None:
                        rows[i][3] = BaselineFit(z, d, contact.index, _baseline.BASELINE_FRACTION,
                                                    source, start=fit.baseline,
                                                    surface=surface)
                    else:
                        n_fit = fit_length(z, contact.index, _baseline.BASELINE_FRACTION)[1]
                        if n_fit < _sweep.MIN_CONTACT_POINTS:
                            raise ValueError("too few baseline points")
                        b = fit.baseline
                        plain.append((i, n_fit, (b.offset - b.tilt * b.z_start, b.tilt), 1))
                    rows[i][4] = (contact.index, surface)
            except Exception:   # noqa: BLE001
                del rows[i]
        _fit_lines(rows, plain, _baseline.BASELINE_FRACTION)
    for i, (z, d, source, fit, _, last) in rows.items():
        try:
            baseline = fit.final()
            out[i] = baseline, final_contact(z, d, baseline, last, source)
        except Exception:       # noqa: BLE001
            pass
    return out


def _fit_lines(rows, todo, fraction):
    """Plain baseline lines for ``todo`` = [(i, n_fit, start, stride)] (every stride-th of
    the first n_fit points), stacked in blocks."""
    lines = [None] * len(todo)
    for block in blocks([-(-n // step) for _, n, _, step in todo]):
        found = _robust_lines([(rows[todo[k][0]][0][:todo[k][1]:todo[k][3]],
                                rows[todo[k][0]][1][:todo[k][1]:todo[k][3]], todo[k][2])
                               for k in block])
        for k, line in zip(block, found):
            lines[k] = line
    for (i, n_fit, _, _), line in zip(todo, lines):
        rows[i][3] = BaselineFit.from_line(rows[i][0], rows[i][1], fraction, n_fit, line)


def _robust_lines(items, iterations=30):
    """[preprocess.robust_line(x, y, start=start, statistics=False) or None] for items
    (x, y, start): the Huber-Newton steps (then reweighting) of every line at once, on
    padded rows with per-row 2 x 2 systems in closed form; the medians (Theil-Sen start,
    scale) per row by preprocess's own functions."""
    if not len(items):
        return []
    count, U, Y, x_mid, x_half, theta = _padded_lines(items)
    sigma = _huber_lines(count, U, Y, theta, iterations)
    lines = []
    for j in range(len(items)):         # each row's line in x, as robust_line returns it
        u, y, (a, b) = U[j, :count[j]], Y[j, :count[j]], theta[j]
        r = y - a - b * u
        lines.append(line_in_x(RobustLine(float(a), float(b), robust_std(r) or float(sigma[j]),
                                          np.nan, np.nan, r, None, 1.0, None, float(x_mid[j]),
                                          float(x_half[j]), 0.0)))
    return lines


def _padded_lines(items):
    """(count, U, Y, x_mid, x_half, theta): the points of every line padded with zeros,
    x mapped to u in [-1, 1] (as robust_line does) and the start (a, b) in u."""
    N = len(items)
    count = np.array([len(x) for x, _, _ in items], int)
    m = int(count.max())
    U, Y = np.zeros((N, m)), np.zeros((N, m))
    x_mid, x_half, theta = np.empty(N), np.empty(N), np.empty((N, 2))
    for j, (x, y, start) in enumerate(items):
        x, y = np.asarray(x, float), np.asarray(y, float)
        x_mid[j], x_half[j] = 0.5 * (x[0] + x[-1]), max(0.5 * abs(x[-1] - x[0]), 1e-300)
        u = (x - x_mid[j]) / x_half[j]
        if start is None:
            a, b = theil_sen(u, y)
        else:
            b = float(start[1]) * x_half[j]
            a = float(start[0]) + float(start[1]) * x_mid[j]
        U[j, :count[j]], Y[j, :count[j]] = u, y
        theta[j] = a, b
    return count, U, Y, x_mid, x_half, theta


def _huber_lines(count, U, Y, theta, iterations):
    """The iterations of robust_line on every row still moving: ``theta`` updated in
    place, the per-row scale returned (set on the first two iterations, as there)."""
    N, m = U.shape
    valid = np.arange(m)[None, :] < count[:, None]
    weight = valid.astype(float)
    U2 = U * U
    tolerance = 0.01 / np.sqrt(count)
    sigma = np.zeros(N)
    active = np.ones(N, bool)
    for iteration in range(iterations):
        idx = np.flatnonzero(active)
        if not len(idx):
            break
        if len(idx) == N:       # every row still moving: the arrays themselves, no copies
            u, u2, wv, y = U, U2, weight, Y
        else:
            u, u2, wv, y = U[idx], U2[idx], weight[idx], Y[idx]
        th = theta[idx]
        r = (y - th[:, :1] - th[:, 1:] * u) * wv
        if iteration < 2:
            for k, j in enumerate(idx):
                rj = r[k, :count[j]]
                sigma[j] = subsample_scale(rj) or float(np.std(rj)) or 1e-300
        clip = (_robust.HUBER_K * sigma[idx])[:, None]
        size = np.abs(r)
        new = np.full((len(idx), 2), np.nan)
        irls = np.ones(len(idx), bool)
        if iteration < 5:           # Newton steps first; the rows they cannot take reweight
            irls = _huber_newton(new, th, r, u, u2, wv, clip, size)
        if irls.any():
            new[irls] = _reweighted_lines(u[irls], y[irls], wv[irls], clip[irls], size[irls])
        stopped = ~np.all(np.isfinite(new), axis=1)      # singular: robust_line stops
        converged = np.abs(new - th).sum(axis=1) < tolerance[idx] * sigma[idx]
        moving = ~stopped
        theta[idx[moving]] = new[moving]
        active[idx[stopped | (converged & (iteration >= 1))]] = False
    return sigma


def _huber_newton(new, th, r, u, u2, wv, clip, size):
    """One Huber-Newton step per row into ``new`` where it exists (at least 4 points
    inside the clip, a regular system); returns the rows left to reweighting."""
    inside = (size <= clip) * wv
    n_in = inside.sum(axis=1)
    psi = np.clip(r, -clip, clip)
    s0, s1, s2 = n_in, sums(inside, u), sums(inside, u2)
    g0, g1 = psi.sum(axis=1), sums(psi, u)
    det = s0 * s2 - s1 * s1
    newton = (n_in >= 4) & (det != 0.0)
    with np.errstate(all="ignore"):
        step = np.column_stack([s2 * g0 - s1 * g1, s0 * g1 - s1 * g0]) / det[:, None]
    new[newton] = th[newton] + step[newton]
    return ~newton


def _reweighted_lines(u, y, wv, clip, size):
    """One Huber reweighting step per row: the weighted line (NaN where singular)."""
    w = np.minimum(1.0, clip / np.maximum(size, 1e-300)) * wv
    s0, s1, s2 = w.sum(axis=1), sums(w, u), sums(w, u * u)
    g0, g1 = sums(w, y), sums(w, u * y)
    det = s0 * s2 - s1 * s1
    with np.errstate(all="ignore"):
        sol = np.column_stack([s2 * g0 - s1 * g1, s0 * g1 - s1 * g0]) / det[:, None]
    sol[det == 0.0] = np.nan            # singular: the iterations stop there
    return sol


