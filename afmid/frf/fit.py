"""fit_frf: automatic-order modal identification of a measured frequency response."""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from afmid.data import FrequencyResponse, real_number
from afmid.errors import DataError

from . import fallback, identify, likelihood, noise_choice, rational, records, search
from .weights import prepare, with_model_magnitude
from .identify import MIN_POINTS_PER_PARAMETER, TWO_PI
from .model import ModalModel

DEFAULT_MAX_MODES = 12
# Evaluations allowed to the first refinement of a vector-fit start: spurious
# elements make it crawl, and pruning them is what speeds it up.
START_NFEV = 30
# Evaluations allowed to the final refinement: a model the search found converges in
# far fewer (docs/frf.md, "Design measurements"); one still crawling after this has
# factors that trade against each other and goes to the fallback.
FINAL_NFEV = 200
# Right-half-plane zeros above the band whose group delay exceeds this phase at the
# top of the band (rad) mean the delay start was poor: the search restarts from it.
HIDDEN_DELAY_PHASE = 0.3


def fit_frf(frf, *, n_modes=None, delay=None, band=None, weights=None, noise_std=None,
            n_averages=None, max_modes=DEFAULT_MAX_MODES, criterion="bic",
            background="auto") -> ModalModel:
    """Identify poles, zeros, DC gain and delay of ``frf`` (a FrequencyResponse).

    Parameters
    ----------
    frf : FrequencyResponse
        The measured response, in any unit (the fit divides out its median magnitude).
    n_modes : int or None
        Number of complex pole pairs, or None to choose it by the information
        criterion over 1..``max_modes``.
    delay : None, "auto" or float
        None/"auto" estimates it; a number (s, >= 0) holds it fixed (``0.0``: none).
    band : (float, float), optional
        (lo, hi) in Hz.
    weights : array, "coherence", "relative" or "uniform", optional
        Per-point weights (1/sigma) or a noise model.  By default the coherence
        (absolute with ``n_averages`` or the file's averages); without coherence the
        noise model is chosen between "relative" (sigma ~ |H|) and additive
        ("uniform", sigma constant) by the likelihood of the fits (see docs/frf.md).
    noise_std : float or array, optional
        A known complex noise standard deviation per point (or one number).
    n_averages : int, optional
        Averages behind the coherence.
    max_modes : int
        Top of the order scan.
    criterion : {"bic", "aic"}
        The information criterion of every automatic choice.
    background : {"auto", "none", "constant", "linear"}
        A background added to the modal response (crosstalk, feed-through that
        bypasses the loop): "constant" a complex B0, "linear" B0 + C s (a direct plus
        a capacitive feed-through term), "none" none, "auto" (default) the one of
        none/constant/linear the criterion prefers (tried after the first fit, again
        while growing, and dropped by pruning when the criterion says so).

    Returns
    -------
    ModalModel
        With ``.selection``: one :class:`afmid.selection.Selection` per automatic
        choice (noise model, order, background, pruning and growing steps, each
        cancelling dipole tested, a fallback when one was taken), and
        ``.search_log`` with the raw search record.

    Raises
    ------
    DataError
        Not a FrequencyResponse, a bad option (a negative delay, an unknown
        background or criterion, a band outside the data), too few points.

    Examples
    --------
    >>> model = fit_frf(afmid.read_frf("sweep.csv"))            # doctest: +SKIP
    >>> model.modes[["freq_hz", "q_factor"]]                     # doctest: +SKIP

    One mode at 30 kHz (zeta 0.01) with complex noise of 0.01 per point:

    >>> import numpy as np
    >>> from afmid import FrequencyResponse
    >>> from afmid.frf import fit_frf
    >>> from afmid.frf.rational import Structure, response
    >>> freq = np.linspace(20e3, 40e3, 200)
    >>> structure, theta = Structure.join(1.0, 0.0, [(30e3, 0.01)])
    >>> from afmid.models.noise import add_frf_noise
    >>> h = response(structure, theta, freq)
    >>> frf = FrequencyResponse(freq, add_frf_noise(h, 0.01, rng=1))
    >>> model = fit_frf(frf, noise_std=0.01 * np.abs(h), delay=0.0)
    >>> mode = model.modes.iloc[0]
    >>> bool(abs(mode["freq_hz"] - 30e3) < 4 * mode["freq_hz_stderr"])
    True
    >>> [s.what for s in model.selection][:2]
    ['noise model', 'model order (vector-fit scan)']
    """
    if not isinstance(frf, FrequencyResponse):
        raise DataError(f"fit_frf needs a FrequencyResponse, got {type(frf).__name__}")
    band = _checked_band(band, frf)
    n_modes, max_modes, background = _checked_options(n_modes, max_modes, criterion,
                                                      n_averages, background, frf.source)
    # the fit runs on H / scale, O(1) whatever the unit (1e-18 or 1e200), and only the
    # DC gain carries the unit back: thresholds and noise models then never meet
    # underflow or overflow
    scale = response_scale(frf)
    scaled, scaled_weights, scaled_noise = _scaled_inputs(frf, weights, noise_std, scale)
    prepare_args = dict(band=band, weights=scaled_weights, noise_std=scaled_noise,
                        n_averages=n_averages)
    data = prepare(scaled, **prepare_args)
    fit_delay, tau = _delay_setting(delay, data)
    settings = _Settings(fit_delay, tau, n_modes, _max_pairs(data, n_modes, max_modes),
                         criterion, background)
    # nothing states the noise model (no coherence, weights or noise level): chosen
    if frf.coherence is None and weights is None and noise_std is None:
        fitted = noise_choice.choose(
            lambda: _fit_under(data, settings),
            lambda: _fit_under(prepare(scaled, **{**prepare_args, "weights": "uniform"}),
                               settings), criterion, noise_choice.pilot_preference(data))
    else:
        fitted = _fit_under(data, settings)
        fitted.selections.insert(0, noise_choice.stated(data))
    # only under the chosen noise model: a wrong one shows the symptoms (the scan's
    # criterion falling to its top) that a fallback would pay for in vain
    fitted = fallback.unless_inadmissible(fitted, settings, criterion)
    return _result(frf, fitted, criterion, scale)


@dataclass(frozen=True)
class _Settings:
    fit_delay: bool
    tau: float
    n_modes: int | None
    max_pairs: int
    criterion: str
    background: str


def _fit_under(data, settings):
    """The whole identification under one noise model: delay start, order scan, ML,
    background, pruning and growing, cancelling dipoles, final ML (the fallback, when
    needed, comes after the noise model is chosen)."""
    criterion = settings.criterion
    tau = settings.tau
    if settings.fit_delay:
        tau = identify.initial_delay(data, min(settings.max_pairs, 6))
    search_args = (settings.fit_delay, settings.n_modes, settings.max_pairs, criterion,
                   settings.background)
    best, log = _search(data, tau, *search_args)
    if settings.fit_delay:
        best, log = _unless_delay_hidden(data, best, log, search_args)
    best, dipoles = search.drop_cancelling_dipoles(data, best, kind=criterion)
    log["cancelled"] = dipoles
    log["pruned"] = log["pruned"] + [d for d in dipoles if d["accepted"]]
    data = with_model_magnitude(data, rational.response(best.structure, best.theta, data.freq))
    final = likelihood.refine(data, best.structure, best.theta, fit_delay=settings.fit_delay,
                              max_nfev=FINAL_NFEV, ftol=likelihood.FINAL_FTOL)
    fitted = fallback.Fitted(data, final, log, [], [], fits=log.pop("_fits"))
    fitted.selections += records.search_selections(fitted, criterion)
    return fitted


def _unless_delay_hidden(data, best, selection, search_args):
    """Restart the search when right-half-plane zeros above the band carry delay the
    start missed; keep whichever result the criterion prefers."""
    hidden = identify.hidden_delay(data, best)
    if hidden * TWO_PI * data.freq[-1] <= HIDDEN_DELAY_PHASE:
        return best, selection
    again, again_selection = _search(data, best.theta[1] + hidden, *search_args)
    criterion = search_args[3]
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
    """The median magnitude of the response's non-zero points: the unit the fit divides out.

    Parameters
    ----------
    frf : FrequencyResponse
        The measured response.

    Returns
    -------
    float
        The median of |H| over the points where it is not zero (the response's unit).

    Raises
    ------
    DataError
        The response is zero everywhere.

    Examples
    --------
    >>> import numpy as np
    >>> from afmid import FrequencyResponse
    >>> response_scale(FrequencyResponse(np.arange(1.0, 6.0), [0, 1.0, 2.0, 4.0, 8.0]))
    3.0
    """
    magnitude = np.abs(frf.response)
    nonzero = magnitude[magnitude > 0]
    if nonzero.size == 0:
        raise DataError("the response is zero everywhere: nothing to fit", source=frf.source)
    return float(np.median(nonzero))


def _scaled_inputs(frf, weights, noise_std, scale):
    """The response, array weights and noise_std in the units of H / scale (weights are
    1/sigma: they grow by ``scale``); noise models (strings) and None pass."""
    source = frf.source
    scaled = FrequencyResponse(frf.freq, frf.response / scale, frf.coherence,
                               meta=dict(frf.meta))
    if weights is not None and not isinstance(weights, str):
        weights = _real_array(weights, "weights", source) * scale
    if noise_std is not None:
        noise_std = _real_array(noise_std, "noise_std", source)
        if np.any(noise_std <= 0) or not np.all(np.isfinite(noise_std)):
            raise DataError("noise_std must be finite and > 0", source=source)
        noise_std = noise_std / scale
    return scaled, weights, noise_std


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


def _checked_options(n_modes, max_modes, criterion, n_averages, background, source):
    """n_modes (None or a whole number >= 1), max_modes (a whole number >= 1) and the
    background rule spelled canonically; the criterion and n_averages checked."""
    n_modes = None if n_modes is None else _whole_number(n_modes, "n_modes", source)
    max_modes = _whole_number(max_modes, "max_modes", source)
    if criterion not in ("bic", "aic"):
        raise DataError(f"criterion must be 'bic' or 'aic', got {criterion!r}", source=source)
    if n_averages is not None:
        _whole_number(n_averages, "n_averages", source)
    choices = {"auto": "auto", "none": "none", "constant": "constant", "linear": "linear",
               None: "none", False: "none", True: "constant"}
    try:
        background = choices[background]
    except (KeyError, TypeError):
        raise DataError(f"background must be 'auto', 'none', 'constant' or 'linear', got "
                        f"{background!r}", source=source) from None
    return n_modes, max_modes, background


def _whole_number(value, name, source):
    number = real_number(value, name, source)
    if number != int(number) or number < 1:
        raise DataError(f"{name} must be a whole number >= 1, got {value!r}", source=source)
    return int(number)


def _max_pairs(data, n_modes, max_modes):
    affordable = len(data.freq) * 2 // (MIN_POINTS_PER_PARAMETER * 4) - 1
    if n_modes is not None:     # already checked: a whole number >= 1
        if n_modes > affordable:
            raise DataError(f"{len(data.freq)} points are too few for {n_modes} modes "
                            f"(at most {max(affordable, 0)})", source=data.source)
        return n_modes
    if affordable < 1:
        raise DataError(f"{len(data.freq)} points are too few for even one mode",
                        source=data.source)
    return max(1, min(int(max_modes), affordable))


def _search(data, tau, fit_delay, n_modes, max_pairs, criterion, background="auto"):
    """Identify from the delay start ``tau``, then grow (automatic order only)."""
    best, log = _identify(data, tau, fit_delay, n_modes, max_pairs, criterion, background)
    log["grown"] = []
    if n_modes is None:     # a converged start, so that growing is judged fairly
        best = likelihood.refine(data, best.structure, best.theta, fit_delay=fit_delay)
        best, log["grown"] = search.grow(data, best, kind=criterion,
                                         allow_background=background == "auto")
        if any(step["accepted"] for step in log["grown"]):
            # what was added (a background, a mode) can make other elements redundant
            best, again = search.prune(data, best, kind=criterion,
                                       keep_background=background != "auto",
                                       allow_background=background != "none")
            log["pruned"] = log["pruned"] + again
    return best, log


def _identify(data, tau, fit_delay, n_modes, max_pairs, criterion, background="auto"):
    """Linear start at order(s), ML refinement, background, pruning: the best candidate
    and the log."""
    if n_modes is None:
        fits, orders, best_index = identify.scan_orders(data, tau, max_pairs, kind=criterion)
    else:                   # grow to the asked order; every order is reported
        fits, orders, _ = identify.scan_orders(data, tau, n_modes, kind=criterion,
                                               patience=n_modes)
        best_index = len(fits) - 1
    structure, theta = identify.modal_start(data, fits[best_index], tau, pole_pairs=n_modes)
    candidate = likelihood.refine(data, structure, theta, fit_delay=fit_delay, max_nfev=START_NFEV)
    candidate, background_log = _background(data, candidate, criterion, background)
    candidate, pruned = search.prune(data, candidate, kind=criterion,
                                     keep_pole_pairs=n_modes is not None,
                                     keep_background=background != "auto",
                                     allow_background=background != "none")
    restarts = []
    # the starts cost linear fits of their own: built only when a restart could win
    if n_modes is None and background != "none" and search.restart_symptoms(candidate, data):
        candidate, restarts = search.try_starts(data, candidate, search.scan_background_starts(
            data, fits, tau, fit_delay, range(1, best_index + 3),
            search.background_terms_allowed(background)), kind=criterion)
    log = {"criterion": criterion, "orders": orders, "pruned": pruned, "restarts": restarts,
           "delay_start_s": tau, "background": background_log, "background_rule": background,
           "scan_best": best_index + 1, "scan_top": len(orders) == max_pairs
           and best_index == max_pairs - 1 and n_modes is None,
           "_fits": (fits, tau)}
    return candidate, log


def _background(data, candidate, criterion, rule):
    """Add the background terms the rule asks for or (``auto``) the criterion accepts:
    a constant, then its slope.  Returns the candidate and one log entry per term."""
    if rule == "none":
        return candidate, None
    if rule in ("constant", "linear"):
        structure, theta = identify.with_background(data, candidate,
                                                    1 if rule == "constant" else 2)
        trial = likelihood.refine(data, structure, theta, fit_delay=candidate.fit_delay,
                                  max_nfev=START_NFEV)
        return trial, [{"added": "background", "criterion": search.score(trial, data, criterion),
                        "criterion_before": search.score(candidate, data, criterion),
                        "accepted": True}]
    candidate, entry = search.try_background(data, candidate, kind=criterion)
    entries = [entry]
    if entry["accepted"]:
        candidate, entry = search.try_background(data, candidate, kind=criterion)
        entries.append(entry)
    return candidate, entries


def _result(frf, fitted, criterion, scale):
    candidate, data = fitted.candidate, fitted.data
    outcome = candidate.outcome
    _unscale(outcome.params, scale)
    data = replace(data, h=data.h * scale, sigma=data.sigma * scale)
    converged = outcome.status > 0 and np.all(np.isfinite(outcome.values))
    warnings = list(fitted.warnings)
    if not converged:
        warnings.append(f"the maximum-likelihood fit did not converge ({outcome.message})")
    warnings += [w for w in outcome.warnings if w not in warnings]
    log = {**fitted.log, "final_criterion": search.score(candidate, data, criterion)}
    if not data.noise_known:
        warnings.append("noise level not known (no coherence with a number of averages, "
                        "no noise_std): the stderr follow the scatter of the residual")
    coherence = None
    if frf.coherence is not None:       # the band's points of the file's coherence
        lookup = dict(zip(np.asarray(frf.freq, float), np.asarray(frf.coherence, float)))
        coherence = np.array([lookup[f] for f in data.freq])
    return ModalModel(outcome.params, structure=candidate.structure, freq=data.freq,
                      data=data.h, sigma=data.sigma, coherence=coherence,
                      selection=fitted.selections, search_log=log,
                      noise_basis=data.noise_basis,
                      units=outcome.units, converged=converged, residual=outcome.residual,
                      n_points=outcome.n_points, n_varys=outcome.n_varys,
                      chi_square=outcome.chi_square, chi_square_unit="",
                      residual_unit="sigma", warnings=warnings,
                      data_range={"band_hz": [float(data.freq[0]), float(data.freq[-1])],
                                  "points": len(data.freq)},
                      method="vector fit + maximum likelihood", message=outcome.message,
                      source=data.source)


def _unscale(params, scale):
    """The DC gain and the background back in the response's unit (the fit ran on
    H / scale); the other parameters and every correlation do not depend on it."""
    for name in ("dc_gain", *rational.BACKGROUND_NAMES):
        if name not in params:
            continue
        p = params[name]
        p.set(value=p.value * scale)
        p.init_value = None if p.init_value is None else p.init_value * scale
        if p.stderr is not None:
            p.stderr = p.stderr * scale
