"""The binned record as one least-squares problem, and the creep laws fitted to it.

:class:`Problem` stacks every trace's log-time bins (after the step) and baseline bins
(before it) in O(1) units.  The LTI law gets a start by variable projection over its
time constants (linear least squares, with bounds, for gains and amounts); the log
laws a linear start (over a grid of onsets t0 for the law flat before t0); each is
then refined with :func:`afmid.fitting.least_squares_fit`.  :func:`maximum_likelihood`
refits a candidate with each bin weighed by its noise plus a model-error variance,
where the automatic choice (:mod:`afmid.creep.select`) scores it.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from scipy.optimize import brentq, least_squares, lsq_linear

from afmid.errors import FitError
from afmid.fitting import ParameterSpec, least_squares_fit

__all__ = ["Problem", "fit_law", "law_functions", "maximum_likelihood", "sources",
           "LAWS", "LOG_ONSET", "LOG_T0", "TAU_LIMIT"]

LAWS = ("lti", "log")
LOG_T0 = 1.0                # the log law's reference time (s): x0 is the response at 1 s
# The log law flat before an onset t0 (see afmid.creep.fit.AUTO_LAWS for why it competes).
LOG_ONSET = "log_onset"
# The slowest LTI time constant may reach this many records (an extrapolation); see
# afmid.creep.fit.TAU_LIMIT_WITH_DRIFT for the limit when a drift model competes.
TAU_LIMIT = 5.0

def fit_law(problem, law, order):
    """Fit one law to the problem, every bin weighted alike, from a linear start.

    Parameters
    ----------
    problem : Problem
        The binned record.
    law : {"lti", "log", "log_onset"}
        The law (:data:`LOG_ONSET`: the log law flat before a fitted t0).
    order : int
        LTI terms (used by ``"lti"`` only).

    Returns
    -------
    tuple
        (the :func:`afmid.fitting.least_squares_fit` outcome, the ParameterSpec list).

    Raises
    ------
    FitError
        When the refinement fails.

    Examples
    --------
    >>> import afmid
    >>> from pathlib import Path
    >>> from afmid.creep import prepare_trace
    >>> sim = Path(afmid.__file__).parent.parent / "datasets" / "sim"
    >>> p = prepare_trace(afmid.read_creep(sim / "creep_lti_10V.tsv"))
    >>> drift = {"mode": "joint", "values": [0.0], "stderr": [0.0], "reason": "free"}
    >>> problem = Problem([p], drift, 1.0)
    >>> outcome, specs = fit_law(problem, "lti", 3)
    >>> [spec.name for spec in specs][:3]
    ['fast_gain', 'amount1', 'amount2']
    """
    if law == "lti":
        return _fit_lti(problem, order)
    return _fit_log_onset(problem) if law == LOG_ONSET else _fit_log(problem)


def law_functions(problem, law, order):
    """(residual, jacobian) of a law on the problem, in the fit's O(1) units.

    Parameters
    ----------
    problem : Problem
        The binned record.
    law : {"lti", "log", "log_onset"}
        The law.
    order : int
        LTI terms (``"lti"`` only).

    Returns
    -------
    tuple of callable
        residual(values) and jacobian(values) of the parameter vector.

    Examples
    --------
    >>> import afmid
    >>> from pathlib import Path
    >>> from afmid.creep import prepare_trace
    >>> sim = Path(afmid.__file__).parent.parent / "datasets" / "sim"
    >>> p = prepare_trace(afmid.read_creep(sim / "creep_lti_10V.tsv"))
    >>> drift = {"mode": "joint", "values": [0.0], "stderr": [0.0], "reason": "free"}
    >>> problem = Problem([p], drift, 1.0)
    >>> outcome, specs = fit_law(problem, "lti", 3)
    >>> residual, jacobian = law_functions(problem, "lti", 3)
    >>> bool(np.allclose(residual(outcome.values), outcome.residual))
    True
    """
    if law == "lti":
        return (lambda v: _lti_residual(problem, v, order),
                lambda v: _lti_jacobian(problem, v, order))
    if law == LOG_ONSET:
        return (lambda v: _log_residual(problem, v, True),
                lambda v: _log_jacobian(problem, v, True))
    return lambda v: _log_residual(problem, v), lambda v: _log_jacobian(problem, v)


def maximum_likelihood(problem, law, order, outcome, specs):
    """(reported outcome, maximum-likelihood chi-square, error variance per bin or None).

    The criterion compares the candidates at their maximum likelihood, each bin
    weighed by its noise variance sigma^2/n: the chi-square returned is that maximum.
    The outcome returned is the estimate under the error model the data support:
    each bin's variance is its noise variance plus one model-error variance s^2, the
    s^2 >= 0 that makes the reduced chi-square 1 (a method of moments, as for
    overdispersed data).  When the law describes the record to within the noise
    (s^2 = 0) that is the maximum-likelihood estimate, the efficient one; when it does
    not (an LTI law on a logarithmic creep, the real JPK holds at 3,000x the noise
    variance), s^2 dominates and every bin counts alike again, which spreads the misfit
    evenly over the decades as the start fit does.  ``outcome`` is returned unchanged
    (and None for the variance) when a refinement fails or does not lower its
    chi-square.

    Parameters
    ----------
    problem : Problem
        The binned record.
    law : {"lti", "log", "log_onset"}
        The law fitted.
    order : int
        LTI terms.
    outcome : object
        The equal-weight fit (:func:`fit_law`).
    specs : list of ParameterSpec
        Its parameter specifications (bounds and scales).

    Returns
    -------
    tuple
        (the outcome reported, the maximum-likelihood chi-square, the variance per
        bin it was weighed by, or None when the equal-weight fit is kept).

    Examples
    --------
    >>> import afmid
    >>> from pathlib import Path
    >>> from afmid.creep import prepare_trace
    >>> sim = Path(afmid.__file__).parent.parent / "datasets" / "sim"
    >>> p = prepare_trace(afmid.read_creep(sim / "creep_lti_10V.tsv"))
    >>> drift = {"mode": "joint", "values": [0.0], "stderr": [0.0], "reason": "free"}
    >>> problem = Problem([p], drift, 1.0)
    >>> fitted, specs = fit_law(problem, "lti", 3)
    >>> outcome, chi_square, variance = maximum_likelihood(problem, "lti", 3, fitted, specs)
    >>> bool(chi_square <= np.sum(fitted.residual ** 2 / problem.variance))
    True
    """
    residual, jacobian = law_functions(problem, law, order)
    noise = problem.variance
    at_fit = float(np.sum(outcome.residual ** 2 / noise))
    ml = _refined(outcome, specs, residual, jacobian, noise)
    if ml is None or not float(np.sum(ml.residual ** 2 / noise)) < at_fit:
        return outcome, at_fit, None
    chi_square = float(np.sum(ml.residual ** 2 / noise))
    extra = _model_error_variance(ml.residual, noise, len(noise) - outcome.n_varys)
    if extra == 0:
        return ml, chi_square, noise
    blended = _refined(ml, specs, residual, jacobian, noise + extra)
    if blended is None:
        return ml, chi_square, noise
    extra = _model_error_variance(blended.residual, noise, len(noise) - outcome.n_varys)
    return blended, chi_square, noise + extra


def _refined(outcome, specs, residual, jacobian, variance):
    """``outcome`` refit with each bin weighed by 1/variance; None when that fails."""
    w = 1.0 / np.sqrt(variance)
    start = [replace(s, value=float(np.clip(v, s.min, s.max))) for s, v in
             zip(specs, outcome.values)]
    try:
        fit = least_squares_fit(lambda v: residual(v) * w, lambda v: jacobian(v) * w[:, None],
                                start, check=False, max_nfev=200, what="likelihood refinement")
    except FitError:
        return None
    values = np.asarray(fit.values, float)
    r = residual(values)
    if not np.all(np.isfinite(r)):
        return None
    return replace(outcome, values=values, residual=r, nfev=outcome.nfev + fit.nfev,
                   warnings=list(outcome.warnings) + list(fit.warnings))


def _model_error_variance(residual, noise, dof):
    """s^2 >= 0 with sum r^2 / (noise + s^2) = dof (0 when the noise explains r)."""
    r2 = np.asarray(residual, float) ** 2
    dof = max(int(dof), 1)
    if np.sum(r2 / noise) <= dof:
        return 0.0
    return float(brentq(lambda s2: np.sum(r2 / (noise + s2)) - dof, 0.0, np.sum(r2) / dof))



# --------------------------------------------------------------------------- the model

class Problem:
    """Binned data of every trace and the residual of a law on them (O(1) units).

    Every trace contributes its baseline bins (before the step) and its log-time bins
    (after it), less a drift held fixed; residuals are in units of each trace's step.
    The laws reuse pieces of its arrays computed at construction: build a new Problem
    rather than change ``t``, ``y``, ``post``, ``amplitude`` or ``scale`` of one.

    Parameters
    ----------
    prepared : list of Prepared
        The prepared traces (:func:`afmid.creep.prepare_trace`).
    drift_info : dict
        The drift model: ``mode`` (``"joint"``: one free slope), ``values`` and
        ``stderr`` per trace (m/s), ``reason``.
    sign : float
        +1 for open-loop steps, -1 for closed-loop holds.
    tau_limit : float
        The slowest LTI time constant allowed, in records.
    noise_ratio : list of callable, optional
        Per trace, g(n): the bin-mean variance over sigma^2/n (correlated noise).

    Examples
    --------
    >>> import afmid
    >>> from pathlib import Path
    >>> from afmid.creep import prepare_trace
    >>> sim = Path(afmid.__file__).parent.parent / "datasets" / "sim"
    >>> p = prepare_trace(afmid.read_creep(sim / "creep_lti_10V.tsv"))
    >>> drift = {"mode": "joint", "values": [0.0], "stderr": [0.0], "reason": "free"}
    >>> problem = Problem([p], drift, 1.0)
    >>> problem.m, len(problem.t) == len(p.tau) + len(p.pre_t)
    (1, True)
    """

    def __init__(self, prepared, drift_info, sign, *, tau_limit=TAU_LIMIT, noise_ratio=None):
        self.prepared = prepared
        self.tau_limit = float(tau_limit)
        self.sign = sign
        self.drift = drift_info
        self.free_drift = drift_info["mode"] == "joint"
        self.m = len(prepared)
        rows = []
        for k, p in enumerate(prepared):
            d = drift_info["values"][k]
            rows.append(dict(k=k, t=p.pre_t, y=p.pre - d * p.pre_t, n=p.pre_n, post=False))
            rows.append(dict(k=k, t=p.tau, y=p.post - d * p.tau, n=p.post_n, post=True))
        self.k = np.concatenate([np.full(len(r["t"]), r["k"]) for r in rows])
        self.t = np.concatenate([r["t"] for r in rows])
        self.y = np.concatenate([r["y"] for r in rows])
        self.n = np.concatenate([r["n"] for r in rows])
        self.post = np.concatenate([np.full(len(r["t"]), r["post"]) for r in rows])
        self.amplitude = np.array([p.amplitude for p in prepared])[self.k]
        self.scale = np.array([p.scale for p in prepared])[self.k]
        _check_scaled(prepared, self.y, self.scale)
        self.variance = (np.array([p.sigma for p in prepared])[self.k] ** 2
                         / self.n / self.scale ** 2)
        if noise_ratio is not None:     # correlated noise: g(n) measured per trace
            for k, g in enumerate(noise_ratio):
                rows = self.k == k
                self.variance[rows] = self.variance[rows] * g(self.n[rows])
        self.gain0 = float(np.median([p.scale / p.amplitude for p in prepared]))
        self.record = float(max(p.tau[-1] for p in prepared))
        self.first = float(min(p.tau[0] for p in prepared))
        self.dt = float(min(p.dt for p in prepared))     # the finest sample interval
        self.one_hot = (self.k[:, None] == np.arange(self.m)[None, :]).astype(float)
        # Pieces every residual, Jacobian and projection of a candidate reuse (hundreds
        # of evaluations per fit): computed once here, by the same expressions as
        # before, so every value is the same to the last bit.
        self._t_post = np.where(self.post, self.t, 0.0)          # LTI laws: 0 before
        self._t_log = np.where(self.post, self.t, 1.0)           # log laws: log 1 = 0
        self._a_post = np.where(self.post, self.amplitude, 0.0)
        self._a_scaled = (self.amplitude / self.scale)[:, None]
        self._unit = np.where(self.post, self.amplitude / self.scale, 0.0)
        self._common = self._common_columns()
        self._target = self.y / self.scale

    def common_columns(self):
        """Baseline offsets, and the shared drift when it is free, as design columns.

        Returns
        -------
        ndarray
            One column per trace's baseline, then the drift's when it is free.

        Examples
        --------
        >>> import afmid
        >>> from pathlib import Path
        >>> from afmid.creep import prepare_trace
        >>> sim = Path(afmid.__file__).parent.parent / "datasets" / "sim"
        >>> p = prepare_trace(afmid.read_creep(sim / "creep_lti_10V.tsv"))
        >>> drift = {"mode": "joint", "values": [0.0], "stderr": [0.0], "reason": "free"}
        >>> problem = Problem([p], drift, 1.0)
        >>> problem.common_columns().shape[1]
        2
        """
        return self._common.copy()

    def _common_columns(self):
        cols = [self.one_hot / self.scale[:, None]]
        if self.free_drift:
            cols.append((self.t / self.scale)[:, None])
        return np.column_stack(cols)

    def shapes(self, taus):
        """Columns A (1 - exp(-t/tau_i)) after the step (0 before), in O(1) units.

        Parameters
        ----------
        taus : ndarray
            Time constants (s).

        Returns
        -------
        ndarray
            One row per bin, one column per time constant.

        Examples
        --------
        >>> import afmid
        >>> from pathlib import Path
        >>> from afmid.creep import prepare_trace
        >>> sim = Path(afmid.__file__).parent.parent / "datasets" / "sim"
        >>> p = prepare_trace(afmid.read_creep(sim / "creep_lti_10V.tsv"))
        >>> drift = {"mode": "joint", "values": [0.0], "stderr": [0.0], "reason": "free"}
        >>> problem = Problem([p], drift, 1.0)
        >>> problem.shapes(np.array([1.0, 10.0])).shape == (len(problem.t), 2)
        True
        """
        return self._a_scaled * -np.expm1(-self._t_post[:, None] / taus[None, :])

    def unit_column(self):
        """The step's amplitude after the step (0 before), in O(1) units: K's column.

        Returns
        -------
        ndarray
            One value per bin.

        Examples
        --------
        >>> import afmid
        >>> from pathlib import Path
        >>> from afmid.creep import prepare_trace
        >>> sim = Path(afmid.__file__).parent.parent / "datasets" / "sim"
        >>> p = prepare_trace(afmid.read_creep(sim / "creep_lti_10V.tsv"))
        >>> drift = {"mode": "joint", "values": [0.0], "stderr": [0.0], "reason": "free"}
        >>> problem = Problem([p], drift, 1.0)
        >>> float(problem.unit_column().max()) == 10.0 / p.scale
        True
        """
        return np.where(self.post, self.amplitude / self.scale, 0.0)


def _check_scaled(prepared, y, scale):
    """FitError before any LAPACK call when a trace's response cannot be put in O(1)
    units (a zero step, or values that overflow when divided by it)."""
    with np.errstate(all="ignore"):
        ok = (scale > 0) & np.isfinite(y / np.where(scale > 0, scale, 1.0))
    if not np.all(ok):
        raise FitError("the response has no usable step to scale the creep fit by (zero "
                       "or non-finite after scaling)",
                       source=", ".join(str(p.source) for p in prepared if p.source) or None)


def _fit_lti(problem, order):
    """Variable projection over log time constants for a start, then every parameter."""
    taus = _varpro_start(problem, order)
    coefs = _linear_solve(problem, taus)[0]
    gain = coefs[0] * 1.0
    amounts = problem.sign * coefs[1:order + 1] / gain
    common = coefs[order + 1:]
    specs = _lti_specs(problem, gain, amounts, taus, common)
    outcome = least_squares_fit(lambda v: _lti_residual(problem, v, order),
                                lambda v: _lti_jacobian(problem, v, order), specs,
                                source=sources(problem), what="creep fit", max_nfev=400)
    return outcome, specs


def _linear_solve(problem, taus):
    """Gains for fixed time constants: [K, K s c_1.., b_k.., (d)], with s c_i >= 0."""
    A = np.column_stack([problem._unit, problem.shapes(taus), problem._common])
    target = problem._target
    n = len(taus)
    low = np.full(A.shape[1], -np.inf)
    high = np.full(A.shape[1], np.inf)
    low[0] = 0.0
    if problem.sign > 0:
        low[1:n + 1] = 0.0
    else:
        high[1:n + 1] = 0.0
    norms = np.linalg.norm(A, axis=0)
    norms[norms == 0] = 1.0
    scaled, low, high = A / norms, low * norms, high * norms
    # lsq_linear's own first step: the unbounded solution, which it returns as is when
    # it lies within the bounds (most evaluations of the projection); calling it only
    # otherwise gives the same x and skips its overhead (a third of a varpro start).
    x = np.linalg.lstsq(scaled, target, rcond=-1)[0]
    if not np.all((x >= low) & (x <= high)):
        x = lsq_linear(scaled, target, bounds=(low, high), method="bvls").x
    coefs = x / norms
    return coefs, A @ coefs - target


def _varpro_start(problem, order):
    """Time constants minimising the projected residual, from a few log-spaced starts."""
    low, high = _tau_bounds(problem)
    span_lo, span_hi = np.log10(problem.first), np.log10(problem.record)
    best = None
    for shift in (0.0, -0.33, 0.33):
        centres = (np.arange(order) + 0.5 + shift) / order
        start = np.clip(span_lo + (span_hi - span_lo) * centres, np.log10(low) + 1e-6,
                        np.log10(high) - 1e-6)
        solution = least_squares(lambda lt: _linear_solve(problem, 10.0 ** lt)[1], start,
                                 bounds=(np.log10(low), np.log10(high)), max_nfev=200)
        if best is None or solution.cost < best.cost:
            best = solution
    return np.sort(10.0 ** best.x)


def _tau_bounds(problem):
    # Not faster than one sample interval: a term that decays within one sample is part
    # of the step (the first sample after it already holds it all).  With only half the
    # first bin as the bound, records sampled at 5-50 Hz whose fastest term is a few
    # samples long had the fit park a term at half a sample, where it is one with the
    # fast gain, and spread the true fast term over the others (truth-given fits on
    # seed 4242: 90 -> 93 % within 0.3 %; docs/creep.md, "the record itself").  Half the first bin stays the bound when it is the larger:
    # a closed-loop hold's first bin is where the loop settled, well after the step, and
    # the real JPK holds put their fastest term there.
    return max(problem.first / 2.0, problem.dt), problem.tau_limit * problem.record


def _lti_specs(problem, gain, amounts, taus, common):
    low, high = _tau_bounds(problem)
    unit = "m/V" if problem.sign > 0 else ""
    specs = [ParameterSpec("fast_gain", gain if gain > 0 else problem.gain0, unit, min=0.0)]
    specs += [ParameterSpec(f"amount{i + 1}", max(float(c), 1e-6), "", scale=0.05, min=0.0,
                            max=10.0 if problem.sign > 0 else 1.0)
              for i, c in enumerate(amounts)]
    specs += [ParameterSpec(f"tau{i + 1}", float(np.clip(tau, low * 1.0001, high / 1.0001)),
                            "s", log=True, min=low, max=high) for i, tau in enumerate(taus)]
    return specs + _common_specs(problem, common)


def _common_specs(problem, common):
    specs = []
    for k, p in enumerate(problem.prepared):
        specs.append(ParameterSpec(f"baseline{k + 1}", float(common[k]), "m",
                                   scale=0.01 * p.scale, offset=float(common[k])))
    if problem.free_drift:
        specs.append(ParameterSpec("drift", float(common[problem.m]), "m/s",
                                   scale=0.01 * np.median(problem.scale) / problem.record))
    return specs


def _unpack(problem, v, n_shape):
    """(shape parameters, baselines per row, drift)."""
    shape, rest = v[:n_shape], v[n_shape:]
    baseline = rest[:problem.m][problem.k]
    drift = rest[problem.m] if problem.free_drift else 0.0
    return shape, baseline, drift


def _lti_residual(problem, v, order):
    shape, baseline, drift = _unpack(problem, v, 1 + 2 * order)
    K, c, tau = shape[0], shape[1:order + 1], shape[order + 1:]
    t = problem._t_post
    creep = -np.expm1(-t[:, None] / tau[None, :]) @ c
    model = baseline + drift * problem.t + np.where(
        problem.post, problem.amplitude * K * (1.0 + problem.sign * creep), 0.0)
    return (problem.y - model) / problem.scale


def _lti_jacobian(problem, v, order):
    shape, baseline, drift = _unpack(problem, v, 1 + 2 * order)
    K, c, tau = shape[0], shape[1:order + 1], shape[order + 1:]
    t = problem._t_post
    decay = np.exp(-t[:, None] / tau[None, :])
    settled = 1.0 - decay
    a = problem._a_post[:, None]
    s = problem.sign
    columns = [a[:, 0] * (1.0 + s * settled @ c)]
    columns += list((a * K * s * settled).T)
    columns += list((a * K * s * c[None, :] * (-t[:, None] / tau[None, :] ** 2) * decay).T)
    columns += list(problem.one_hot.T)
    if problem.free_drift:
        columns.append(problem.t)
    return -np.column_stack(columns) / problem.scale[:, None]


def _fit_log(problem):
    """x0 [1 + gamma log10(t)] per unit step: linear in x0 and x0 gamma, then refined."""
    t = problem._t_log
    unit = problem._unit
    A = np.column_stack([unit, unit * np.log10(t / LOG_T0), problem._common])
    coefs = np.linalg.lstsq(A, problem._target, rcond=None)[0]
    x0, gamma = coefs[0] * 1.0, coefs[1] / coefs[0]
    specs = [ParameterSpec("x0", x0 if x0 > 0 else problem.gain0,
                           "m/V" if problem.sign > 0 else "", min=0.0),
             ParameterSpec("gamma", float(gamma), "1/decade", scale=0.01)]
    specs += _common_specs(problem, coefs[2:])
    outcome = least_squares_fit(lambda v: _log_residual(problem, v),
                                lambda v: _log_jacobian(problem, v), specs,
                                source=sources(problem), what="log-law creep fit")
    return outcome, specs


def _log_times(problem, shape, onset):
    """(shape without t0, times where the law is evaluated, mask of the flat part)."""
    t = problem._t_log
    if not onset:
        return shape, t, np.zeros(len(t), bool)
    flat = problem.post & (t < shape[2])
    return shape[:2], np.where(flat, shape[2], t), flat


def _log_residual(problem, v, onset=False):
    shape, baseline, drift = _unpack(problem, v, 3 if onset else 2)
    (x0, gamma), t, _ = _log_times(problem, shape, onset)
    model = baseline + drift * problem.t + np.where(
        problem.post, problem.amplitude * x0 * (1.0 + gamma * np.log10(t / LOG_T0)), 0.0)
    return (problem.y - model) / problem.scale


def _log_jacobian(problem, v, onset=False):
    shape, _, _ = _unpack(problem, v, 3 if onset else 2)
    (x0, gamma), t, flat = _log_times(problem, shape, onset)
    a = problem._a_post
    logt = np.log10(t / LOG_T0)
    columns = [a * (1.0 + gamma * logt), a * x0 * logt]
    if onset:
        columns.append(np.where(flat, a * x0 * gamma / (t * np.log(10.0)), 0.0))
    columns += list(problem.one_hot.T)
    if problem.free_drift:
        columns.append(problem.t)
    return -np.column_stack(columns) / problem.scale[:, None]


def _fit_log_onset(problem):
    """The log law flat before t0: t0 from a log grid (linear in x0, x0 gamma), refined."""
    low, high = problem.first / 2.0, max(problem.first, problem.record / 10.0)
    unit = problem._unit
    best = None
    for t0 in np.geomspace(problem.first, max(problem.first, min(high, 1.0)), 9):
        t = np.where(problem.post, np.maximum(problem.t, t0), 1.0)
        A = np.column_stack([unit, unit * np.log10(t / LOG_T0), problem._common])
        coefs = np.linalg.lstsq(A, problem._target, rcond=None)[0]
        cost = float(np.sum((A @ coefs - problem._target) ** 2))
        if best is None or cost < best[0]:
            best = (cost, t0, coefs)
    _, t0, coefs = best
    x0, gamma = coefs[0], coefs[1] / coefs[0]
    specs = [ParameterSpec("x0", x0 if x0 > 0 else problem.gain0,
                           "m/V" if problem.sign > 0 else "", min=0.0),
             ParameterSpec("gamma", float(gamma), "1/decade", scale=0.01),
             ParameterSpec("t0", float(np.clip(t0, low * 1.0001, high / 1.0001)), "s",
                           log=True, min=low, max=high)]
    specs += _common_specs(problem, coefs[2:])
    outcome = least_squares_fit(lambda v: _log_residual(problem, v, True),
                                lambda v: _log_jacobian(problem, v, True), specs,
                                source=sources(problem), what="log-law creep fit")
    return outcome, specs


def sources(problem):
    """The files of the problem's traces, comma-separated (None when none is known).

    Parameters
    ----------
    problem : Problem
        The binned record.

    Returns
    -------
    str or None
        The sources named in errors and results.

    Examples
    --------
    >>> import afmid
    >>> from pathlib import Path
    >>> from afmid.creep import prepare_trace
    >>> sim = Path(afmid.__file__).parent.parent / "datasets" / "sim"
    >>> p = prepare_trace(afmid.read_creep(sim / "creep_lti_10V.tsv"))
    >>> drift = {"mode": "joint", "values": [0.0], "stderr": [0.0], "reason": "free"}
    >>> problem = Problem([p], drift, 1.0)
    >>> sources(problem).endswith("creep_lti_10V.tsv")
    True
    """
    return ", ".join(str(p.source) for p in problem.prepared if p.source) or None

