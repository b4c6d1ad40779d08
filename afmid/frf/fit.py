"""fit_frf: automatic-order modal identification of a measured frequency response."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from afmid.data import FrequencyResponse, real_number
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
    source = frf.source
    band = _checked_band(band, frf)
    n_modes, max_modes = _checked_orders(n_modes, max_modes, source)
    _check_choices(criterion, n_averages, source)
    # the fit runs on H / scale, O(1) whatever the unit (1e-18 or 1e200), and only the
    # DC gain carries the unit back: thresholds and noise models then never meet
    # underflow or overflow
    scale = response_scale(frf)
    data = prepare(_scaled_response(frf, scale), band=band,
                   weights=_scaled_weights(weights, scale, source),
                   noise_std=_scaled_noise(noise_std, scale, source), n_averages=n_averages)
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
    return _result(frf, data, final, selection, criterion, scale)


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
    if isinstance(delay, (bool, np.bool_)) or not np.isfinite(value) or value < 0:
        raise DataError(f"delay must be None, 'auto' or a finite number of seconds >= 0 "
                        f"(a loop delay cannot be negative), got {delay!r}",
                        source=data.source)
    return False, value


def response_scale(frf) -> float:
    """The median magnitude of the response's non-zero points: the unit the fit divides
    out.  A response that is zero everywhere is a DataError."""
    magnitude = np.abs(frf.response)
    nonzero = magnitude[magnitude > 0]
    if nonzero.size == 0:
        raise DataError("the response is zero everywhere: nothing to fit", source=frf.source)
    return float(np.median(nonzero))


def _scaled_response(frf, scale):
    return FrequencyResponse(frf.freq, frf.response / scale, frf.coherence,
                             meta=dict(frf.meta))


def _scaled_weights(weights, scale, source):
    """Per-point weights are 1/sigma: in the units of H / scale they grow by ``scale``."""
    if weights is None or isinstance(weights, str):
        return weights
    return _real_array(weights, "weights", source) * scale


def _scaled_noise(noise_std, scale, source):
    if noise_std is None:
        return None
    values = _real_array(noise_std, "noise_std", source)
    if np.any(values <= 0) or not np.all(np.isfinite(values)):
        raise DataError("noise_std must be finite and > 0", source=source)
    return values / scale


def _real_array(values, name, source):
    array = np.asarray(values)
    if array.dtype.kind not in "iuf":
        raise DataError(f"{name} must be real numbers, got {array.dtype} values",
                        source=source)
    return array.astype(float)


def _checked_band(band, frf):
    """(lo, hi) in Hz, both finite, lo < hi, overlapping the data; None passes."""
    if band is None:
        return None
    source = frf.source
    try:
        low, high = band
    except (TypeError, ValueError):
        raise DataError(f"band must be (lo, hi) in Hz, got {band!r}", source=source) from None
    low = real_number(low, "band low edge (Hz)", source, minimum=0.0, strict=False)
    high = real_number(high, "band high edge (Hz)", source, minimum=0.0, strict=False)
    low, high = sorted((low, high))
    if not low < high:
        raise DataError(f"band must have lo < hi, got {band!r}", source=source)
    if high < frf.freq[0] or low > frf.freq[-1]:
        raise DataError(f"the band {low:g}-{high:g} Hz lies outside the data "
                        f"({frf.freq[0]:g}-{frf.freq[-1]:g} Hz)", source=source)
    return low, high


def _checked_orders(n_modes, max_modes, source):
    """n_modes (None or an integer >= 1) and max_modes (an integer >= 1)."""
    return (None if n_modes is None else _whole_number(n_modes, "n_modes", source),
            _whole_number(max_modes, "max_modes", source))


def _whole_number(value, name, source):
    number = real_number(value, name, source)
    if number != int(number) or number < 1:
        raise DataError(f"{name} must be a whole number >= 1, got {value!r}", source=source)
    return int(number)


def _check_choices(criterion, n_averages, source):
    if criterion not in ("bic", "aic"):
        raise DataError(f"criterion must be 'bic' or 'aic', got {criterion!r}", source=source)
    if n_averages is not None:
        _whole_number(n_averages, "n_averages", source)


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


def _result(frf, data, candidate, selection, criterion, scale):
    outcome = candidate.outcome
    _unscale(outcome.params, scale)
    data = replace(data, h=data.h * scale, sigma=data.sigma * scale)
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


def _unscale(params, scale):
    """The DC gain back in the response's unit (the fit ran on H / scale); the other
    parameters and every correlation do not depend on it."""
    gain = params["dc_gain"]
    gain.set(value=gain.value * scale)
    gain.init_value = None if gain.init_value is None else gain.init_value * scale
    if gain.stderr is not None:
        gain.stderr = gain.stderr * scale


def _coherence_in_band(frf, data):
    if frf.coherence is None:
        return None
    lookup = dict(zip(np.asarray(frf.freq, float), np.asarray(frf.coherence, float)))
    return np.array([lookup[f] for f in data.freq])
