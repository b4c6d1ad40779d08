"""fit_creep: the creep law of a scanner from one or more step records.

Read top to bottom: find the step in every trace and average the response into
log-time bins (:func:`afmid.creep.preparation.prepare_trace`), choose how drift is
handled, fit each law (:mod:`afmid.creep.laws`: variable projection for a start,
then every parameter), assemble the model with honest uncertainties
(:mod:`afmid.creep.assemble`: a sandwich covariance, since the per-decade weights are
not the inverse noise variances).  The automatic choice of law and drift
(:mod:`.select`) refines every candidate to its maximum likelihood, scores it there
and returns the winner there.
"""

from __future__ import annotations

from warnings import warn
from dataclasses import replace

import numpy as np

from afmid.data import CreepTrace, real_number
from afmid.errors import DataError, FitError
from afmid.numbers import format_number, format_quantity

from . import select
from .assemble import amplitude_scaling, build_model
from .laws import (LAWS, LOG_ONSET, LOG_T0, TAU_LIMIT, Problem, fit_law,
                   maximum_likelihood)
from .model import CreepModel
from .noise import WHITE_TOLERANCE, variance_ratio
from .preparation import BINS_PER_DECADE, DEFAULT_SKIP_S, baseline_slope, prepare_trace

__all__ = ["fit_creep", "choose_drift", "amplitude_scaling", "CreepModel", "MAX_ORDER",
           "DRIFT_MODES", "LAWS", "LOG_T0", "LOG_ONSET", "AUTO_LAWS", "TAU_LIMIT",
           "TAU_LIMIT_WITH_DRIFT", "REPORT_MAXIMUM_LIKELIHOOD", "DRIFT_SIGNIFICANCE"]

MAX_ORDER = 8
DRIFT_MODES = ("auto", "none", "baseline", "joint")
# The automatic choice also tries the log law flat before an onset t0 (the fast response
# settles, then creep grows with log t: Jung & Gweon's law holds from t0 on, physics.md
# section 5); a log law from the first bin has no flat part, and on records sampled
# fast enough to see one an LTI law with a free drift won instead (1.1-1.7 % left).
AUTO_LAWS = ("lti", "log", LOG_ONSET)
# The slowest LTI time constant may reach laws.TAU_LIMIT records (an extrapolation),
# but not when a drift model competes for the record (drift="auto", open loop): a
# term much slower than the record is a ramp within it, which is the drift
# candidates' to explain (physics.md section 5).  Without a limit a no-drift candidate
# absorbs a real drift into a slow term and wins on its one parameter less (seen on
# random records: 0.4-1.8 % left on the true plant).  Half the record, not the third
# physics.md names as the edge of identifiability: a real time constant at a third of
# the record (the bundled LTI traces: 120 s in 345 s) must stay inside the bound, and
# the random-record table is the same at 1/3 and 1/2 (scripts/bench_creep.py).
TAU_LIMIT_WITH_DRIFT = 0.5
# The automatic choice reports each candidate refined under its noise plus model-error
# variances (see maximum_likelihood), not at the equal-decade-weight start fit.
REPORT_MAXIMUM_LIKELIHOOD = True
# A baseline drift is used (single open-loop trace, drift="auto") when it is
# significant at this many standard errors.
DRIFT_SIGNIFICANCE = 2.0


def fit_creep(trace_or_traces, *, order=3, law="auto", drift="auto", skip=DEFAULT_SKIP_S,
              bins_per_decade=BINS_PER_DECADE) -> CreepModel:
    """Fit a creep law to step record(s) (CreepTrace or a list of them, fitted jointly).

    Parameters
    ----------
    trace_or_traces : CreepTrace or list of CreepTrace
        Step records; several are fitted jointly (one law, one shared drift).
    order : int
        Number of LTI creep terms (1-8): of the LTI law, or of the LTI
        approximation of the log law that the filter is built from.
    law : {"auto", "lti", "log"}
        ``"lti"``: G(s) = K (1 + sum c_i p_i/(s + p_i)) with ``order`` terms,
        c_i >= 0 (so its zeros interlace the poles and the compensator is stable
        and minimum phase), time constants free over [the larger of one sample
        and half the first bin, 5 x record].
        ``"log"``: x0 [1 + gamma log10(t / 1 s)], with an ``order``-term LTI
        approximation over the record for the filter.  ``"auto"`` (default):
        both, and the log law flat before a fitted onset t0, decided together
        with the drift (see below).
    drift : {"auto", "none", "baseline", "joint"} or float
        ``"auto"`` (default): for an open-loop step, {no drift, a free drift
        shared by the traces} and, where the pre-step baselines pin the slope
        better than the joint fit does, the baselines' slopes held fixed, each
        with every law tried; the lowest BIC on the binned record (pre-step
        baseline included, each bin weighted by its own noise variance, see
        :mod:`afmid.creep.select`) wins.  A closed-loop hold has no positional
        drift ("none").  ``"none"``, ``"baseline"`` (each trace's pre-step
        slope, fixed, its uncertainty propagated), ``"joint"`` (one slope shared
        by all traces, free in the fit) or a number (m/s, fixed) force a choice.
    skip : float
        Seconds of fast transient after the step that are left out.
    bins_per_decade : float
        Log-time bins per decade of the hold.

    Returns
    -------
    CreepModel
        The chosen model; ``model.selection`` holds what was compared (every
        candidate's score, admissibility and note) and why it won.

    Raises
    ------
    DataError
        Bad records or options.
    FitError
        When no candidate gives an invertible law.

    Examples
    --------
    >>> import afmid
    >>> from pathlib import Path
    >>> sim = Path(afmid.__file__).parent.parent / "datasets" / "sim"
    >>> traces = [afmid.read_creep(sim / f"creep_lti_{a}V.tsv") for a in (2, 5, 10)]
    >>> model = afmid.fit_creep(traces)
    >>> model.selection[0].chosen
    'lti order 3, free drift'
    >>> [round(float(x), 1) for x in model.time_constants]
    [0.5, 8.0, 120.0]
    """
    traces = _as_traces(trace_or_traces)
    order = _check_order(order, law)
    skip = real_number(skip, "skip (s)", None, minimum=0.0)
    bins_per_decade = real_number(bins_per_decade, "bins_per_decade", None, minimum=0.0)
    prepared = [prepare_trace(trace, skip=skip, bins_per_decade=bins_per_decade)
                for trace in traces]
    _check_consistent(prepared)
    sign = -1.0 if prepared[0].step.closed_loop else 1.0
    automatic = law == "auto" or (isinstance(drift, str) and drift == "auto")
    if not automatic:
        problem = Problem(prepared, choose_drift(prepared, drift), sign)
        outcome, specs = fit_law(problem, law, order)
        return build_model(problem, outcome, specs, law, order, skip, traces)
    laws = AUTO_LAWS if law == "auto" else (law,)
    model = _select_model(prepared, sign, laws, drift, order, skip, traces)
    model.validation = [model.predict_residual(tr, prepared=p)
                        for tr, p in zip(traces, prepared)]
    return model


# --------------------------------------------------------------------------- input

def _as_traces(trace_or_traces):
    traces = [trace_or_traces] if isinstance(trace_or_traces, CreepTrace) else list(
        trace_or_traces)
    if not traces:
        raise DataError("fit_creep needs at least one CreepTrace")
    for tr in traces:
        if not isinstance(tr, CreepTrace):
            raise DataError(f"fit_creep needs CreepTrace objects, got {type(tr).__name__}")
    return traces


def _check_order(order, law):
    if law not in ("auto",) + LAWS:
        raise DataError(f"law must be 'auto', 'lti' or 'log', got {law!r}")
    try:
        order = int(order)
    except (TypeError, ValueError):
        raise DataError(f"order must be an integer >= 1, got {order!r}") from None
    if not 1 <= order <= MAX_ORDER:
        raise DataError(f"order must be between 1 and {MAX_ORDER}, got {order}")
    return order


def _check_consistent(prepared):
    loops = {p.step.closed_loop for p in prepared}
    if len(loops) > 1:
        raise DataError("the traces mix open-loop steps and closed-loop holds; fit them "
                        "separately", source=", ".join(str(p.source) for p in prepared))


# --------------------------------------------------------------------------- drift

def choose_drift(prepared, drift):
    """How the linear drift is handled, and why: a dict with mode, values, reason.

    For a given ``drift`` ("none", "baseline", "joint" or a number) this is what
    :func:`fit_creep` uses.  ``"auto"`` here is the former rule (deprecated, it warns
    with a FutureWarning; ``fit_creep(drift="auto")`` now compares the drift models by
    a criterion on the whole record, see :mod:`afmid.creep.select`):

    A linear drift cannot be told from a creep term slower than a third of the
    record (physics.md section 5), so "auto" only estimates it where the
    record makes it identifiable: jointly, shared by the traces, when several
    steps of different amplitude are fitted (creep scales with the step, the
    thermal drift does not); from the pre-step baseline of a single trace when
    that slope is significant; not at all for a closed-loop hold (the sensor
    loop holds the position, so there is no positional drift, and a trend of
    the command before the step is creep of earlier moves).

    Parameters
    ----------
    prepared : list of Prepared
        The prepared traces (:func:`afmid.creep.prepare_trace`).
    drift : {"none", "baseline", "joint", "auto"} or float
        The drift model (a number: m/s, fixed).

    Returns
    -------
    dict
        ``mode``, ``values`` and ``stderr`` per trace (m/s), ``reason``.

    Raises
    ------
    DataError
        For an unknown mode or a drift that is not a number.

    Examples
    --------
    >>> import afmid
    >>> from pathlib import Path
    >>> from afmid.creep import prepare_trace
    >>> sim = Path(afmid.__file__).parent.parent / "datasets" / "sim"
    >>> p = prepare_trace(afmid.read_creep(sim / "creep_lti_10V.tsv"))
    >>> choose_drift([p], "baseline")["mode"], choose_drift([p], 1e-12)["values"]
    ('baseline', [1e-12])
    """
    n = len(prepared)
    baseline = [baseline_slope(p) for p in prepared]
    if not isinstance(drift, str):
        drift = real_number(drift, "drift (m/s, or one of " + ", ".join(DRIFT_MODES) + ")",
                            None)
        return _drift("fixed", [drift] * n, [0.0] * n, "given by the caller")
    if drift not in DRIFT_MODES:
        raise DataError(f"drift must be one of {DRIFT_MODES} or a number (m/s), got {drift!r}")
    if drift == "none":
        return _drift("none", [0.0] * n, [0.0] * n, "not estimated (drift='none')")
    if drift == "joint":
        return _drift("joint", [0.0] * n, [0.0] * n,
                      "one slope shared by the traces, fitted jointly with the creep")
    if drift == "baseline":
        return _drift("baseline", [b[0] for b in baseline], [b[1] for b in baseline],
                      "each trace's pre-step baseline slope, held fixed")
    warn("choose_drift(..., 'auto') is the pre-step significance rule that "
         "fit_creep(drift='auto') no longer uses (it compares the drift models by a "
         "criterion on the whole record, see afmid.creep.select); it will be removed",
         FutureWarning, stacklevel=2)
    amplitudes = np.array([p.amplitude for p in prepared])
    if prepared[0].step.closed_loop:
        return _drift("none", [0.0] * n, [0.0] * n,
                      _CLOSED_LOOP_REASON.format(rates=_rates(baseline)))
    if n > 1 and amplitudes.max() >= 1.5 * amplitudes.min():
        return _drift("joint", [0.0] * n, [0.0] * n,
                      "one slope shared by the traces, identifiable jointly because the "
                      "steps differ in amplitude (creep scales with the step, drift does not)")
    significant = [abs(b[0]) > DRIFT_SIGNIFICANCE * b[1] for b in baseline]
    if all(significant):
        return _drift("baseline", [b[0] for b in baseline], [b[1] for b in baseline],
                      "each trace's pre-step baseline slope (significant at "
                      f"{DRIFT_SIGNIFICANCE:g} sigma), held fixed; a free slope would trade "
                      "off against the slowest creep term")
    return _drift("none", [0.0] * n, [0.0] * n,
                  "not identifiable: the pre-step baseline slope "
                  f"({_rates(baseline)}) is not significant, and a free slope would trade off "
                  "against the slowest creep term; record a longer baseline or steps of "
                  "several amplitudes")


# --------------------------------------------------------------------------- law and drift

def _select_model(prepared, sign, laws, drift, order, skip, traces):
    """Fit every candidate law x drift, score them (:mod:`.select`), return the winner
    carrying the comparison as its Selection."""
    auto_drift = isinstance(drift, str) and drift == "auto"
    drifts = _drift_candidates(prepared, drift, sign)
    limit = TAU_LIMIT_WITH_DRIFT if auto_drift and sign > 0 else TAU_LIMIT
    what = ("creep law and drift" if len(laws) > 1 and len(drifts) > 1
            else "creep law" if len(laws) > 1 else "creep drift")

    def compare(noise_ratio):
        fits = [_candidate(prepared, d, sign, law, order, skip, traces, tau_limit=limit,
                           noise_ratio=noise_ratio) for law in laws for d in drifts]
        if auto_drift and sign > 0:
            fits += _baseline_candidates(prepared, sign, laws, order, skip, traces, fits,
                                         limit, noise_ratio)
        return fits, select.choose(fits, what, single_reason=drifts[0]["reason"])

    fits, (chosen, selection, warnings) = compare(None)
    if chosen is None:
        raise FitError(f"no creep law could be fitted and inverted ({selection.reason})",
                       source=_sources_of(prepared))
    # The first comparison took every bin mean's variance as sigma^2/n (white noise).
    # The winner's residuals say what the bin means really scatter by at each length;
    # when that is more (correlated noise), compare again with those variances.
    ratios = _noise_ratios(prepared, traces, chosen.payload)
    excess = max(float(np.max(g(p.post_n))) for g, p in zip(ratios, prepared))
    if excess > WHITE_TOLERANCE:
        again, (chosen2, selection2, warnings2) = compare(ratios)
        if chosen2 is not None:
            fits, chosen, selection, warnings = again, chosen2, selection2, warnings2
            selection = replace(selection, reason=selection.reason + (
                "; bin-mean variances from the residuals' Allan variance (correlated "
                f"noise: up to {format_number(excess, None, 3)}x sigma^2/n)"))
    model = chosen.payload
    model.selection = [selection]
    model.warnings = warnings + [w for w in model.warnings if w not in warnings]
    if auto_drift and sign > 0:
        model.drift = {**model.drift, "reason": _auto_drift_reason(chosen, fits, selection)}
    return model


def _noise_ratios(prepared, traces, model):
    """Per trace, g(n) of :func:`afmid.creep.noise.variance_ratio` on ``model``'s
    residual samples (the baseline and the hold after the skipped transient)."""
    out = []
    for k, (p, trace) in enumerate(zip(prepared, traces)):
        step = p.step
        raw = trace.u if step.closed_loop else trace.y
        since = trace.t - step.t_step
        level = model.params[f"baseline{k + 1}"].value + model.drift["values"][k] * since
        hold = slice(step.i_hold, step.i_stop)
        keep = since[hold] >= model.skip
        fitted = level[hold] + model.eval(since[hold], p.amplitude)
        segments = [(raw[hold] - fitted)[keep], raw[:step.i_start] - level[:step.i_start]]
        out.append(variance_ratio(segments, p.sigma))
    return out


def _drift_candidates(prepared, drift, sign):
    """The drift records to try: none and a free one for "auto" on open-loop steps."""
    if not (isinstance(drift, str) and drift == "auto"):
        return [choose_drift(prepared, drift)]
    n = len(prepared)
    if sign < 0:
        return [_drift("none", [0.0] * n, [0.0] * n, _CLOSED_LOOP_REASON.format(
            rates=_rates([baseline_slope(p) for p in prepared])))]
    return [_drift("none", [0.0] * n, [0.0] * n, "not estimated"),
            _drift("joint", [0.0] * n, [0.0] * n,
                   "one slope shared by the traces, fitted jointly with the creep, "
                   "the pre-step baselines included")]


_LAW_NAMES = {"lti": "lti order {order}", "log": "log law",
              LOG_ONSET: "log law flat before t0"}
_DRIFT_NAMES = {"none": "no drift", "joint": "free drift", "baseline": "baseline drift",
                "fixed": "drift given"}


def _candidate(prepared, drift_info, sign, law, order, skip, traces, note="", *,
               tau_limit=TAU_LIMIT, noise_ratio=None):
    """One candidate fitted and scored; a failed fit is an inadmissible candidate."""
    name = (_LAW_NAMES[law].format(order=order) + ", " + _DRIFT_NAMES[drift_info["mode"]])
    try:
        problem = Problem(prepared, drift_info, sign, tau_limit=tau_limit,
                           noise_ratio=noise_ratio)
        fitted, specs = fit_law(problem, law, order)
        outcome, chi_square, error_variance = maximum_likelihood(problem, law, order,
                                                                  fitted, specs)
        if not REPORT_MAXIMUM_LIKELIHOOD:
            outcome, error_variance = fitted, None
        model = build_model(problem, outcome, specs, law, order, skip, traces, validate=False,
                        error_variance=error_variance)
    except FitError as exc:
        return select.Scored(name, law, drift_info["mode"], admissible=False,
                             note=f"fit failed: {exc}")
    _, bins, samples = select.noise_chi_square(problem, outcome.residual)
    estimated_drift = len(prepared) if drift_info["mode"] == "baseline" else 0
    check = None
    if law != "lti" and sign * model.params["gamma"].value > 0:
        # whether a log law inverts needs its LTI approximation (a nonlinear fit): left
        # to select.choose, which runs it only where it can decide (select's docstring)
        admissible, remark = True, ""
        check = lambda: _admissible(model, law, sign, problem)  # noqa: E731
    else:
        admissible, remark = _admissible(model, law, sign, problem)
    return select.Scored(name, law, drift_info["mode"], chi_square=chi_square,
                         n_params=outcome.n_varys + estimated_drift, n_bins=bins,
                         n_samples=samples, admissible=admissible,
                         note="; ".join(x for x in (note, remark) if x), payload=model,
                         check=check)


def _admissible(model, law, sign, problem):
    """(admissible, note): a candidate must give a stable, minimum-phase compensator."""
    if law != "lti" and not sign * model.params["gamma"].value > 0:
        return False, (f"gamma {model.params['gamma'].value:.3g}/decade has the wrong sign: "
                       "no creep to compensate")
    if not model.is_invertible():
        return False, "its law cannot be inverted into a stable compensator"
    if law != "lti":
        return True, ""
    slowest = float(model.time_constants.max())
    if slowest > problem.record:
        return True, (f"slowest time constant {slowest:.3g} s > the record "
                      f"({problem.record:.3g} s): an extrapolation")
    return True, ""


def _baseline_candidates(prepared, sign, laws, order, skip, traces, fits, limit,
                         noise_ratio=None):
    """Candidates with each trace's pre-step slope held fixed, for every law whose joint
    fit pins the drift less well than the baselines do (stderr compared)."""
    info = choose_drift(prepared, "baseline")
    sd_base = float(np.max(info["stderr"]))
    out = []
    for law in laws:
        joint = next(f for f in fits if f.law == law and f.drift_mode == "joint")
        sd_joint = np.inf
        if joint.payload is not None and joint.payload.params["drift"].stderr is not None:
            sd_joint = float(joint.payload.params["drift"].stderr)
        comparison = ("the baselines pin the slope to ± "
                      f"{format_quantity(sd_base, None, 'm/s', 2)}, the joint fit to ± "
                      f"{format_quantity(sd_joint, None, 'm/s', 2)}")
        name = _LAW_NAMES[law].format(order=order) + ", " + _DRIFT_NAMES["baseline"]
        if np.isfinite(sd_base) and sd_base < sd_joint:
            out.append(_candidate(prepared, info, sign, law, order, skip, traces,
                                  note=comparison, tau_limit=limit, noise_ratio=noise_ratio))
        else:
            out.append(select.Scored(name, law, "baseline", admissible=False,
                                     note="not tried: " + comparison))
    return out


def _auto_drift_reason(chosen, fits, selection):
    """Why the drift of the chosen candidate, against the other drift models of its law."""
    scores = {c.name: c.score for c in selection.candidates}
    rivals = sorted((scores[f.name], f.name) for f in fits if f.law == chosen.law
                    and f.drift_mode != chosen.drift_mode and scores.get(f.name) is not None)
    versus = (f"; {rivals[0][1]} scored "
              f"{format_number(rivals[0][0] - scores[chosen.name], None, 3)} higher"
              if rivals else "")
    if chosen.drift_mode == "none":
        return ("no drift, chosen with the law by the criterion on the whole record (see "
                "selection): a free drift is not identifiable beyond the noise here" + versus)
    if chosen.drift_mode == "joint":
        return ("one slope shared by the traces, fitted jointly with the creep (pre-step "
                "baselines included), chosen with the law by the criterion" + versus)
    return ("each trace's pre-step baseline slope, held fixed: the baselines pin it better "
            "than the joint fit, and it won the criterion" + versus)


def _sources_of(prepared):
    return ", ".join(str(p.source) for p in prepared if p.source) or None


_CLOSED_LOOP_REASON = (
    "closed-loop hold: the sensor loop holds the position, so there is no positional drift "
    "to remove; the command's pre-step trend ({rates}) is creep of earlier moves and was not "
    "removed")


def _drift(mode, values, stderr, reason):
    return {"mode": mode, "values": list(values), "stderr": list(stderr), "reason": reason}


def _rates(baseline):
    return ", ".join(f"{b[0] * 1e9:.3g} +/- {b[1] * 1e9:.2g} nm/s" for b in baseline)


