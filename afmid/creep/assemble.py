"""The CreepModel assembled from a fitted candidate: uncertainties, scaling, summaries.

:func:`build_model` turns the outcome of a law fitted to a :class:`~afmid.creep.laws.Problem`
into a :class:`~afmid.creep.CreepModel`: the LTI terms sorted by time constant, a
sandwich covariance (the per-decade weights are not the inverse noise variances)
widened for misfit and for the uncertainty of a drift held fixed, the per-trace
amplitude-scaling test, and the binned curves the figures draw.
"""

from __future__ import annotations

import numpy as np
from scipy.stats import chi2

from afmid.fitting import ParameterSpec, build_parameters, sandwich_covariance

from .laws import LOG_ONSET, law_functions, sources
from .model import CreepModel

__all__ = ["build_model", "amplitude_scaling"]

def _covariance(problem, outcome, jacobian, warnings, *, error_variance=None):
    """Sandwich covariance of the varied parameters, widened for misfit and drift error.

    ``error_variance`` (per bin): the values were fitted with each bin weighed by its
    inverse, noise plus model error (:func:`maximum_likelihood`), so the sandwich is
    taken in those weights, where it is the inverse Fisher information; None: in the
    fit's equal weights, with the noise variances, widened by the noise-weighted
    reduced chi-square."""
    J = jacobian(outcome.values)
    r = outcome.residual
    dof = max(len(r) - J.shape[1], 1)
    ml_chi = float(np.sum(r ** 2 / problem.variance))
    misfit = max(1.0, ml_chi / dof)
    if error_variance is None:
        w, variance, inflation = np.ones_like(r), problem.variance, misfit
        widened = "the stderr were widened by that factor"
    else:
        w = 1.0 / np.sqrt(error_variance)
        variance, inflation = np.ones_like(r), max(1.0, float(np.sum((r * w) ** 2)) / dof)
        widened = ("every bin was weighed by its noise plus a model-error variance fitted "
                   "to the misfit, and the stderr include it")
    if misfit > 4.0:
        warnings.append(f"the residual is {np.sqrt(misfit):.2g}x the noise: the law does "
                        "not describe the data to within the noise (try another order or "
                        f"law); {widened}")
    J_weighted = J * w[:, None]
    cov = sandwich_covariance(J_weighted, variance * inflation)
    if cov is None:
        return None, ml_chi, dof
    for k, sd in enumerate(problem.drift["stderr"]):
        if problem.drift["mode"] == "baseline" and np.isfinite(sd) and sd > 0:
            # a fixed drift that is off by sd shifts the binned data by sd * t
            dr = np.where(problem.k == k, -sd * problem.t / problem.scale, 0.0)
            shift = np.linalg.lstsq(J_weighted, dr * w, rcond=None)[0]
            cov = cov + np.outer(shift, shift)
    return cov, ml_chi, dof


# --------------------------------------------------------------------------- the result

def build_model(problem, outcome, specs, law, order, skip, traces, *, validate=True,
                error_variance=None):
    """The CreepModel of one fitted law: parameters with uncertainties, and its checks.

    Parameters
    ----------
    problem : afmid.creep.laws.Problem
        The binned record the law was fitted to.
    outcome : object
        The fit (:func:`afmid.creep.laws.fit_law` or its maximum-likelihood refinement).
    specs : list of ParameterSpec
        The parameters' specifications.
    law : {"lti", "log", "log_onset"}
        The law fitted.
    order : int
        LTI terms.
    skip : float
        Seconds of transient left out after the step (s).
    traces : list of CreepTrace
        The records (for the validation).
    validate : bool
        Run :meth:`CreepModel.predict_residual` on every trace.
    error_variance : ndarray, optional
        The per-bin variance the values were weighed by (None: equal weights).

    Returns
    -------
    CreepModel
        The model, without a Selection.

    Examples
    --------
    >>> import afmid
    >>> from pathlib import Path
    >>> from afmid.creep import prepare_trace
    >>> from afmid.creep.laws import Problem, fit_law
    >>> sim = Path(afmid.__file__).parent.parent / "datasets" / "sim"
    >>> traces = [afmid.read_creep(sim / f"creep_lti_{a}V.tsv") for a in (2, 10)]
    >>> drift = {"mode": "joint", "values": [0.0, 0.0], "stderr": [0.0, 0.0], "reason": "free"}
    >>> problem = Problem([prepare_trace(t) for t in traces], drift, 1.0)
    >>> outcome, specs = fit_law(problem, "lti", 3)
    >>> model = build_model(problem, outcome, specs, "lti", 3, 0.02, traces)
    >>> model.drift["mode"], len(model.validation)
    ('joint', 2)
    """
    warnings = list(outcome.warnings)
    jac = law_functions(problem, law, order)[1]
    values, specs, jac = _sorted_by_tau(outcome.values, specs, jac, order, law)
    outcome.values = values
    cov, ml_chi, dof = _covariance(problem, outcome, jac, warnings,
                                   error_variance=error_variance)
    params = build_parameters(specs, values, cov, warnings=warnings)
    if problem.drift["mode"] == "baseline":
        for k, (d, sd) in enumerate(zip(problem.drift["values"], problem.drift["stderr"])):
            params.add(f"drift{k + 1}", value=d, vary=False)
            params[f"drift{k + 1}"].stderr = sd
    scaling = amplitude_scaling(problem, values, order, law)
    if law == "lti":
        _warn_identifiability(problem, values, order, warnings)
    drift = _fitted_drift(problem, params)
    model = CreepModel(
        params, law="log" if law == LOG_ONSET else law, order=order, closed_loop=problem.sign < 0,
        drift=drift, skip=skip, scaling=scaling,
        traces=[_trace_summary(p, drift, k) for k, p in enumerate(problem.prepared)],
        curves=_curves(problem, drift), log_range=[problem.first, problem.record],
        units={s.name: s.unit for s in specs}, residual=outcome.residual,
        n_points=len(outcome.residual), n_varys=outcome.n_varys,
        chi_square=ml_chi, chi_square_unit="(noise-weighted)", residual_unit="step",
        warnings=warnings, method=_METHODS[error_variance is not None],
        message=outcome.message, source=sources(problem),
        data_range={"time_since_step_s": [problem.first, problem.record],
                    "traces": len(problem.prepared)})
    if validate:
        model.validation = [model.predict_residual(tr, prepared=p)
                            for tr, p in zip(traces, problem.prepared)]
    return model


_METHODS = {False: ("variable projection + least squares, log-time bins weighted alike per "
                     "decade, sandwich covariance"),
            True: ("variable projection + least squares, log-time bins weighted alike per "
                   "decade, then refined with each bin weighed by its noise variance "
                   "sigma^2/n plus a model-error variance fitted to the misfit (the "
                   "maximum likelihood when the law fits to within the noise); "
                   "covariance: inverse Fisher information")}


def _sorted_by_tau(values, specs, jac, order, law):
    """Values, specs and Jacobian with the creep terms in increasing time constant."""
    if law != "lti":
        return np.asarray(values, float), specs, jac
    values = np.asarray(values, float).copy()
    perm = np.argsort(values[1 + order:1 + 2 * order])
    index = np.arange(len(values))
    index[1:1 + order] = 1 + perm
    index[1 + order:1 + 2 * order] = 1 + order + perm
    values = values[index]
    renamed = [specs[0]]
    renamed += [ParameterSpec(f"amount{i + 1}", specs[1 + j].value, "", scale=0.05,
                              min=specs[1 + j].min, max=specs[1 + j].max)
                for i, j in enumerate(perm)]
    renamed += [ParameterSpec(f"tau{i + 1}", specs[1 + order + j].value, "s", log=True,
                              min=specs[1 + order + j].min, max=specs[1 + order + j].max)
                for i, j in enumerate(perm)]
    renamed += specs[1 + 2 * order:]
    return values, renamed, jac


def _warn_identifiability(problem, values, order, warnings):
    tau = values[1 + order:1 + 2 * order]
    amounts = values[1:1 + order]
    if problem.free_drift and tau.max() > problem.record / 3:
        warnings.append(f"the slowest time constant ({tau.max():.3g} s) exceeds a third of "
                        f"the record ({problem.record:.3g} s) while the drift is free: the "
                        "two trade off")
    if tau.max() > problem.record:
        warnings.append(f"the slowest time constant ({tau.max():.3g} s) is longer than the "
                        f"record ({problem.record:.3g} s): it is an extrapolation")
    if np.all(amounts < 1e-9):
        warnings.append("no creep found: every creep amount is zero")


def amplitude_scaling(problem, values, order, law):
    """Does the creep scale with the step?  A chi-square test across the traces.

    Per trace, with the time constants held at the joint fit, the fast gain and the
    creep fraction from a linear fit; then a chi-square test of their equality across
    traces (the seed's LTI assumption).

    Parameters
    ----------
    problem : afmid.creep.laws.Problem
        The binned record of several traces.
    values : ndarray
        The fitted parameter vector (LTI terms sorted by time constant).
    order : int
        LTI terms.
    law : str
        The law; only ``"lti"`` is tested.

    Returns
    -------
    dict
        ``rows`` per trace, ``fast_gain`` and ``creep_fraction`` tests (mean,
        chi-square, dof, p-value, spread), ``linear`` and a ``verdict``; empty for
        one trace or a log law.

    Examples
    --------
    >>> import afmid
    >>> from pathlib import Path
    >>> from afmid.creep import prepare_trace
    >>> from afmid.creep.laws import Problem, fit_law
    >>> sim = Path(afmid.__file__).parent.parent / "datasets" / "sim"
    >>> traces = [afmid.read_creep(sim / f"creep_lti_{a}V.tsv") for a in (2, 10)]
    >>> drift = {"mode": "joint", "values": [0.0, 0.0], "stderr": [0.0, 0.0], "reason": "free"}
    >>> problem = Problem([prepare_trace(t) for t in traces], drift, 1.0)
    >>> outcome, specs = fit_law(problem, "lti", 3)
    >>> scaling = amplitude_scaling(problem, outcome.values, 3, "lti")
    >>> len(scaling["rows"]), scaling["linear"]
    (2, True)
    """
    if problem.m < 2 or law != "lti":
        return {}
    tau = values[1 + order:1 + 2 * order]
    rows = []
    drift = values[-1] if problem.free_drift else 0.0
    for k in range(problem.m):
        rows.append(_per_trace_creep(problem, k, tau, drift))
    out = {"rows": rows}
    for key in ("fast_gain", "creep_fraction"):
        v = np.array([r[key] for r in rows])
        sd = np.array([r[f"{key}_stderr"] for r in rows])
        w = 1.0 / sd ** 2
        mean = float(np.sum(w * v) / np.sum(w))
        statistic = float(np.sum(w * (v - mean) ** 2))
        out[key] = {"mean": mean, "chi_square": statistic, "dof": len(v) - 1,
                    "p_value": float(chi2.sf(statistic, len(v) - 1)),
                    "spread": float((v.max() - v.min()) / abs(mean))}
    p_min = min(out["fast_gain"]["p_value"], out["creep_fraction"]["p_value"])
    out["linear"] = bool(p_min > 0.01)
    out["verdict"] = ("creep scales with the amplitude (consistent with LTI, p = "
                      f"{p_min:.3g})" if out["linear"] else
                      "creep does NOT scale with the amplitude (p = "
                      f"{p_min:.3g}): the LTI law is an approximation")
    return out


def _per_trace_creep(problem, k, tau, drift):
    """Fast gain and creep fraction of one trace with the time constants (and a shared
    drift) held at the joint fit: a per-trace drift would not be identifiable."""
    rows = problem.k == k
    A = np.column_stack([problem.unit_column(), problem.shapes(tau),
                         (problem.one_hot[:, k] / problem.scale)])[rows]
    p = problem.prepared[k]
    y = ((problem.y - drift * problem.t) / problem.scale)[rows]
    coefs, *_ = np.linalg.lstsq(A, y, rcond=None)
    cov = sandwich_covariance(A, problem.variance[rows])
    K = coefs[0]
    total = problem.sign * coefs[1:1 + len(tau)].sum() / K
    fraction = total / (1.0 + total) if problem.sign > 0 else total
    grad = np.zeros(len(coefs))
    dfrac = (1.0 / (1.0 + total) ** 2) if problem.sign > 0 else 1.0
    grad[0] = dfrac * (-total / K)
    grad[1:1 + len(tau)] = dfrac * problem.sign / K
    if cov is None:
        sd_K = sd_f = np.inf
    else:
        sd_K = float(np.sqrt(cov[0, 0]))
        sd_f = float(np.sqrt(grad @ cov @ grad))
    return {"source": p.source, "amplitude": p.amplitude, "fast_gain": float(K),
            "fast_gain_stderr": sd_K,
            "creep_fraction": float(fraction), "creep_fraction_stderr": sd_f}


def _fitted_drift(problem, params):
    """The drift record with the jointly fitted drift in place of the start's zeros."""
    if problem.drift["mode"] != "joint" or "drift" not in params:
        return problem.drift
    n = len(problem.prepared)
    return {**problem.drift, "values": [float(params["drift"].value)] * n,
            "stderr": [params["drift"].stderr] * n}


def _trace_summary(p, drift, k):
    return {"source": p.source, "t_step_s": p.step.t_step, "ramp_s": p.step.ramp_s,
            "command_step": p.amplitude, "response_step": p.step.response_step,
            "closed_loop": p.step.closed_loop, "command": p.step.command,
            "response": p.step.response, "noise": p.sigma, "sample_interval_s": p.dt,
            "hold_s": float(p.tau[-1]), "drift_m_per_s": drift["values"][k],
            "drift_stderr_m_per_s": drift["stderr"][k]}


def _curves(problem, drift):
    """The binned data the plots need, per trace (time since step, response, counts),
    less the fitted drift: the law they are drawn against has none, and a free drift
    (fitted with the law, absent from ``problem.drift``) left in would show as misfit."""
    out = []
    for k, p in enumerate(problem.prepared):
        d = drift["values"][k]
        out.append({"tau": p.tau, "response": p.post - d * p.tau, "n": p.post_n,
                    "pre_t": p.pre_t, "pre": p.pre - d * p.pre_t, "amplitude": p.amplitude})
    return out
