"""fit_frf: automatic-order modal identification of a measured frequency response."""

from __future__ import annotations

import numpy as np

from afmid.data import FrequencyResponse
from afmid.errors import DataError

from . import identify, rational, search
from .weights import prepare, with_model_magnitude
from .identify import MIN_POINTS_PER_PARAMETER, TWO_PI
from .model import ModalModel

DEFAULT_MAX_MODES = 12
# Evaluations allowed to the first refinement of a vector-fit start: spurious
# elements make it crawl, and pruning them is what speeds it up.
START_NFEV = 30
# Right-half-plane zeros above the band whose group delay exceeds this phase at the
# top of the band (rad) mean the delay start was poor: the search restarts from it.
HIDDEN_DELAY_PHASE = 0.3


def fit_frf(frf, *, n_modes=None, delay=None, band=None, weights=None, noise_std=None,
            n_averages=None, max_modes=DEFAULT_MAX_MODES, criterion="bic") -> ModalModel:
    """Identify poles, zeros, DC gain and delay of ``frf`` (a FrequencyResponse).

    ``n_modes``: number of complex pole pairs, or None to choose it by the
    information criterion (``criterion``: "bic" or "aic") over 1..``max_modes``.
    ``delay``: None or "auto" to estimate it, a number (s) to hold it fixed
    (``0.0`` for none).  ``band=(lo, hi)`` in Hz.  Weights: by default from the
    coherence (with ``n_averages`` or the file's averages the noise level is
    absolute), else relative to |H|; ``weights=`` an array of per-point weights
    (1/sigma) or "coherence" / "relative" / "uniform"; ``noise_std=`` a known
    complex noise standard deviation per point (or one number).
    """
    if not isinstance(frf, FrequencyResponse):
        raise DataError(f"fit_frf needs a FrequencyResponse, got {type(frf).__name__}")
    data = prepare(frf, band=band, weights=weights, noise_std=noise_std, n_averages=n_averages)
    fit_delay, tau = _delay_setting(delay, data)
    max_pairs = _max_pairs(data, n_modes, max_modes)
    if fit_delay:
        tau = identify.initial_delay(data, min(max_pairs, 6))
    search_args = (fit_delay, n_modes, max_pairs, criterion)
    best, selection = _search(data, tau, *search_args)
    if fit_delay:
        best, selection = _unless_delay_hidden(data, best, selection, search_args)
    best, dipoles = search.drop_cancelling_dipoles(data, best)
    selection["pruned"] += dipoles
    data = with_model_magnitude(data, rational.response(best.structure, best.theta, data.freq))
    final = identify.refine(data, best.structure, best.theta, fit_delay=fit_delay,
                            max_nfev=500, ftol=identify.FINAL_FTOL)
    return _result(frf, data, final, selection, criterion)


def _unless_delay_hidden(data, best, selection, search_args):
    """Restart the search when right-half-plane zeros above the band carry delay the
    start missed; keep whichever result the criterion prefers."""
    hidden = identify.hidden_delay(data, best)
    if hidden * TWO_PI * data.freq[-1] <= HIDDEN_DELAY_PHASE:
        return best, selection
    again, again_selection = _search(data, best.theta[1] + hidden, *search_args)
    criterion = search_args[-1]
    if search.score(again, data, criterion) < search.score(best, data, criterion):
        return again, again_selection
    return best, selection


def _delay_setting(delay, data):
    if delay is None or (isinstance(delay, str) and delay.lower() == "auto"):
        return True, 0.0
    try:
        value = float(delay)
    except (TypeError, ValueError):
        raise DataError(f"delay must be None, 'auto' or a number of seconds, got {delay!r}",
                        source=data.source) from None
    if not np.isfinite(value):
        raise DataError(f"delay must be finite, got {delay!r}", source=data.source)
    return False, value


def _max_pairs(data, n_modes, max_modes):
    affordable = len(data.freq) * 2 // (MIN_POINTS_PER_PARAMETER * 4) - 1
    if n_modes is not None:
        n_modes = int(n_modes)
        if n_modes < 1:
            raise DataError(f"n_modes must be >= 1, got {n_modes}", source=data.source)
        if n_modes > affordable:
            raise DataError(f"{len(data.freq)} points are too few for {n_modes} modes "
                            f"(at most {max(affordable, 0)})", source=data.source)
        return n_modes
    if affordable < 1:
        raise DataError(f"{len(data.freq)} points are too few for even one mode",
                        source=data.source)
    return max(1, min(int(max_modes), affordable))


def _search(data, tau, fit_delay, n_modes, max_pairs, criterion):
    """Identify from the delay start ``tau``, then grow (automatic order only)."""
    best, selection = _identify(data, tau, fit_delay, n_modes, max_pairs, criterion)
    if n_modes is None:     # a converged start, so that growing is judged fairly
        best = identify.refine(data, best.structure, best.theta, fit_delay=fit_delay)
        best, selection["grown"] = search.grow(data, best, kind=criterion)
    return best, selection


def _identify(data, tau, fit_delay, n_modes, max_pairs, criterion):
    """Linear start at order(s), ML refinement, pruning: the best candidate and the log."""
    if n_modes is None:
        fits, orders, best_index = identify.scan_orders(data, tau, max_pairs, kind=criterion)
    else:                   # grow to the asked order; every order is reported
        fits, orders, _ = identify.scan_orders(data, tau, n_modes, kind=criterion,
                                               patience=n_modes)
        best_index = len(fits) - 1
    structure, theta = identify.modal_start(data, fits[best_index], tau, pole_pairs=n_modes)
    candidate = identify.refine(data, structure, theta, fit_delay=fit_delay, max_nfev=START_NFEV)
    candidate, pruned = search.prune(data, candidate, kind=criterion,
                                       keep_pole_pairs=n_modes is not None)
    selection = {"criterion": criterion, "orders": orders, "pruned": pruned,
                 "delay_start_s": tau}
    return candidate, selection


def _result(frf, data, candidate, selection, criterion):
    outcome = candidate.outcome
    converged = outcome.status > 0 and np.all(np.isfinite(outcome.values))
    warnings = list(outcome.warnings)
    if not converged:
        warnings.append(f"the maximum-likelihood fit did not converge ({outcome.message})")
    params = outcome.params
    warnings += [w for w in outcome.warnings if w not in warnings]
    selection = {**selection, "final_criterion": search.score(candidate, data, criterion)}
    if not data.noise_known:
        warnings.append("noise level not known (no coherence with a number of averages, "
                        "no noise_std): the stderr follow the scatter of the residual")
    return ModalModel(params, structure=candidate.structure, freq=data.freq, data=data.h,
                      sigma=data.sigma, coherence=_coherence_in_band(frf, data),
                      selection=selection, noise_basis=data.noise_basis,
                      units=outcome.units, converged=converged, residual=outcome.residual,
                      n_points=outcome.n_points, n_varys=outcome.n_varys,
                      chi_square=outcome.chi_square, chi_square_unit="",
                      residual_unit="sigma", warnings=warnings,
                      data_range={"band_hz": [float(data.freq[0]), float(data.freq[-1])],
                                  "points": len(data.freq)},
                      method="vector fit + maximum likelihood", message=outcome.message,
                      source=data.source)


def _coherence_in_band(frf, data):
    if frf.coherence is None:
        return None
    lookup = dict(zip(np.asarray(frf.freq, float), np.asarray(frf.coherence, float)))
    return np.array([lookup[f] for f in data.freq])
