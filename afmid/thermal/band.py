"""Thermal tune: the fit band around mode 1 (docs/thermal.md, "Band").

Grown in line widths f0/Q from f0 -+ 1.25 f0/Q while the strip each side adds is
predicted by the fit on the narrower band and k stays within noise of it, inside
[f0/4, 4 f0], iterated on the fitted f0, Q (:func:`auto_band_fit`); then k and Q
refitted one step narrower and wider (:func:`band_sensitivity`).
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import DataError, FitError
from ..fitting import sandwich_covariance
from ..selection import Candidate, Selection
from ..text_table import format_range, number
from .peak import start_values
from .spectrum import MIN_BINS
from .uncertainty import bin_variance, log_k_variance
from .whittle import fit_bins, model_and_gradient, physical

__all__ = ["BAND_LINEWIDTHS", "BAND_STEPS", "BAND_MAX_RATIO", "band_edges", "check_band",
           "auto_band_fit", "low_side_wider", "band_sensitivity", "with_band_systematic"]

BAND_LINEWIDTHS = 10.0      # the fixed half-width (line widths f0/Q) of afmid <= 0.x;
                            # now one of the BAND_STEPS the automatic band grows through
BAND_STEPS = (1.25, 2.5, 5.0, 10.0, 20.0, 40.0, 80.0)   # half-widths tried, in f0/Q
BAND_MAX_RATIO = 4.0        # the band stays inside [f0/4, 4 f0] (mode 2 is at >= 6.3 f0)
BAND_TEST_P = 1e-3          # a strip is "not predicted" below this p-value
K_TEST_MAX_VARIANCE = 0.1 ** 2   # k-stability test only once ln k is known to 10 %
BAND_PASSES = 3             # self-consistency passes of the band rule (f0, Q -> band)


def band_edges(freq, f0, Q, w_lo, w_hi):
    """The band f0/(1 + w_lo/Q) .. f0 (1 + w_hi/Q), within the caps and the data.

    w are half-widths in line widths f0/Q on a log-symmetric scale (f0 -+ w f0/Q for
    w << Q, never below 0 for low Q), kept within [f0/BAND_MAX_RATIO,
    BAND_MAX_RATIO f0] and the data's range.

    Parameters
    ----------
    freq : ndarray
        Bin frequencies (Hz), increasing.
    f0 : float
        Resonance frequency (Hz).
    Q : float
        Quality factor.
    w_lo, w_hi : float
        Half-widths below and above f0, in line widths f0/Q.

    Returns
    -------
    lo, hi : float
        The band's edges (Hz).

    Examples
    --------
    >>> import numpy as np
    >>> band_edges(np.arange(1.0, 40e3), 13e3, 30.0, 10, 10)
    (9750.0, 17333.333333333332)
    """
    lo = max(f0 / (1.0 + w_lo / Q), f0 / BAND_MAX_RATIO, float(freq[0]))
    hi = min(f0 * (1.0 + w_hi / Q), f0 * BAND_MAX_RATIO, float(freq[-1]))
    return float(lo), float(hi)


def check_band(band, freq, source):
    """A given band as (lo, hi) floats, checked against the spectrum.

    Parameters
    ----------
    band : (float, float)
        The band (lo, hi) in Hz.
    freq : ndarray
        Bin frequencies (Hz), increasing.
    source : str
        Named in errors.

    Returns
    -------
    lo, hi : float
        The band's edges (Hz).

    Raises
    ------
    DataError
        Not two numbers, not 0 <= lo < hi, or outside the spectrum.

    Examples
    --------
    >>> import numpy as np
    >>> check_band((12e3, 14e3), np.arange(10.0, 40e3, 10.0), "demo")
    (12000.0, 14000.0)
    """
    try:
        lo, hi = (float(v) for v in band)
    except (TypeError, ValueError):
        raise DataError(f"band must be (lo, hi) in Hz, got {band!r}", source=source) from None
    if not (np.isfinite(lo) and np.isfinite(hi) and 0 <= lo < hi):
        raise DataError(f"band must be 0 <= lo < hi (Hz), got {band!r}", source=source)
    if hi <= freq[0] or lo >= freq[-1]:
        raise DataError(f"the band {lo:g}-{hi:g} Hz lies outside the spectrum "
                        f"({freq[0]:g}-{freq[-1]:g} Hz)", source=source)
    return lo, hi


def _start_problem(fit, spectrum):
    """Why a band cannot start the growth ('' if it can): the tests that follow
    extrapolate its fit linearly, which needs k known to 10 % and a floor not
    significantly negative (a floor the band does not pin swings the prediction)."""
    cov = sandwich_covariance(fit.G, bin_variance(fit, spectrum.n_averages),
                              correlation=spectrum.correlation)
    if cov is None or not cov[2, 2] <= K_TEST_MAX_VARIANCE:
        return "k not pinned to 10 % in this band"
    scale = float(np.median(fit.M))     # the floor is internal in SI, scaled here
    if fit.theta[3] < -2.0 * math.sqrt(max(cov[3, 3], 0.0)) or fit.theta[3] < -0.5 * scale:
        return "floor significantly negative in this band"
    return ""


def _k_stable(narrow, wide, spectrum):
    """(p, z): is the change of ln k from the narrower to the wider band noise?  For
    nested bands Var(difference) = var_narrow - var_wide (at least a tenth of
    var_narrow, so nearly equal bands are not over-tested)."""
    from scipy.special import ndtr

    v_n, v_w = log_k_variance(narrow, spectrum), log_k_variance(wide, spectrum)
    if not v_n <= K_TEST_MAX_VARIANCE:  # the narrower band barely determines k: its
        return 1.0, 0.0                 # Gaussian stderr is no yardstick yet
    sigma = math.sqrt(max(v_n - v_w, 0.1 * v_n))
    z = float((wide.theta[2] - narrow.theta[2]) / sigma)
    return float(2.0 * ndtr(-abs(z))), z        # scipy.stats.norm.sf(|z|), two-sided


def _strip_test(fit, f, S, beta_t, variance, rho):
    """Does ``fit`` (made on a narrower band) predict the bins f, S just outside it?

    The strip is cut into up to 4 groups of consecutive bins; their mean ratios
    S/M - 1 have covariance diag(noise) + Gbar C Gbar^T (bin noise with the window's
    correlation, plus the narrower fit's parameter uncertainty C propagated through
    the mean gradient Gbar of ln M), and X = rbar^T Sigma^-1 rbar is chi^2(groups)
    when the model holds there.  Returns (X, p, mean ratio).
    """
    M, G = model_and_gradient(fit.theta, f, beta_t)
    if not np.all(M > 0):       # a negative floor the narrower band did not pin down:
        return 0.0, 1.0, math.nan   # it predicts nothing there, so nothing disagrees
    ratio = S / M
    groups = np.array_split(np.arange(len(f)), int(np.clip(len(f) // 10, 1, 4)))
    rbar = np.array([ratio[g].mean() - 1.0 for g in groups])
    gbar = np.array([G[g].mean(axis=0) for g in groups])
    noise = np.array([variance / len(g) * (1.0 + 2.0 * sum(
        r * (1.0 - j / len(g)) for j, r in enumerate(rho, start=1) if j < len(g)))
        for g in groups])
    cov = sandwich_covariance(fit.G, variance, correlation=rho)
    sigma = np.diag(noise) + (gbar @ cov @ gbar.T if cov is not None else 0.0)
    try:
        statistic = float(rbar @ np.linalg.solve(sigma, rbar))
    except np.linalg.LinAlgError:
        return math.inf, 0.0, float(ratio.mean())
    return statistic, _chi2_sf(statistic, len(groups)), float(ratio.mean())


def _chi2_sf(x, dof):
    """scipy.stats.chi2.sf(x, dof) without scipy.stats' argument handling per call (most
    of its cost at one value): the same function, scipy.special.chdtrc, and 1 below 0."""
    from scipy.special import chdtrc

    return 1.0 if x < 0 else float(chdtrc(dof, x))


def _band_name(freq, f0, Q, i_lo, i_hi):
    lo, hi = band_edges(freq, f0, Q, BAND_STEPS[i_lo], BAND_STEPS[i_hi])
    return (f"-{BAND_STEPS[i_lo]:g}/+{BAND_STEPS[i_hi]:g} line widths, "
            f"{lo:.6g}-{hi:.6g} Hz")


def _grow_band(spectrum, f0, Q, theta, beta_t):
    """One pass of the band rule at the given f0, Q (docs/thermal.md, "Band").

    Start at the narrowest step that holds MIN_BINS bins and fits; then, each side on
    its own, double the half-width while the strip it adds is predicted by the fit on
    the narrower band (:func:`_strip_test`, p >= BAND_TEST_P).  A side stops at the
    first strip that disagrees (1/f noise, a second mode, a non-SHO peak), at the cap
    [f0/BAND_MAX_RATIO, BAND_MAX_RATIO f0], at the data's edge or at the last step.
    Returns (the fits along the path as (i_lo, i_hi, fit), candidates, stop reasons).
    """
    freq, psd, source = spectrum.freq, spectrum.psd, spectrum.source
    rho = np.asarray(spectrum.correlation, float)
    candidates, path = [], []
    for i in range(len(BAND_STEPS)):
        lo, hi = band_edges(freq, f0, Q, BAND_STEPS[i], BAND_STEPS[i])
        count = int(np.count_nonzero((freq >= lo) & (freq <= hi)))
        name = _band_name(freq, f0, Q, i, i)
        if count < MIN_BINS:
            candidates.append(Candidate(name, None, False, f"{count} bins (< {MIN_BINS})"))
            continue
        try:
            start = fit_bins(freq, psd, lo, hi, theta, beta_t, source)
        except FitError as exc:
            candidates.append(Candidate(name, None, False, f"fit failed: {exc.reason}"))
            continue
        problem = _start_problem(start, spectrum)
        if problem and i < len(BAND_STEPS) - 1:
            candidates.append(Candidate(name, None, False, problem))
            theta = start.theta
            continue
        path.append((i, i, start))
        candidates.append(Candidate(name, 0.0, True, f"start: narrowest band that fits "
                                                     f"and pins k and the floor ({count} bins)"))
        break
    if not path:
        raise FitError(f"no resonance resolved: no band around the peak found near "
                       f"{f0:.5g} Hz holds {MIN_BINS} bins and fits (a noise spike, or a "
                       "resolution too coarse for the resonance); pass band=(lo, hi)",
                       source=source)
    i_lo, i_hi, fit = path[0]
    stops = {}
    while len(stops) < 2:
        trial = {"low": i_lo, "high": i_hi}
        notes, scores = [], []
        for side in ("low", "high"):
            if side in stops:
                continue
            j = trial[side] + 1
            if j >= len(BAND_STEPS):
                stops[side] = f"the last step (±{BAND_STEPS[-1]:g} line widths)"
                continue
            old = band_edges(freq, f0, Q, BAND_STEPS[i_lo], BAND_STEPS[i_hi])
            new = band_edges(freq, f0, Q, BAND_STEPS[j], BAND_STEPS[j])
            k = 0 if side == "low" else 1
            if abs(new[k] - old[k]) <= 1e-9 * old[k]:
                stops[side] = ("the data's edge" if new[k] in (freq[0], freq[-1])
                               else f"the cap f0{'/' if k == 0 else ' x '}{BAND_MAX_RATIO:g}")
                continue
            strip = ((freq >= new[0]) & (freq < old[0]) if k == 0
                     else (freq > old[1]) & (freq <= new[1]))
            if not strip.any():
                trial[side] = j
                continue
            _, p, mean = _strip_test(fit, freq[strip], psd[strip], beta_t,
                                     bin_variance(fit, spectrum.n_averages), rho)
            where = (f"{side} strip {format_range(freq[strip][0], freq[strip][-1], 'Hz', 5)}: "
                     f"p = {number(p, 2)}, mean S/M {number(mean, 3)}")
            score = -math.log10(max(p, 1e-300))
            if p < BAND_TEST_P:
                stops[side] = f"the strip it would add disagrees ({where})"
                candidates.append(Candidate(
                    _band_name(freq, f0, Q, j if k == 0 else i_lo, j if k == 1 else i_hi),
                    score, False, f"not predicted by the narrower fit: {where}"))
            else:
                trial[side] = j
                scores.append(score)
                notes.append(where)
        if (trial["low"], trial["high"]) == (i_lo, i_hi):
            break
        grown = _grow_step(spectrum, f0, Q, fit, (i_lo, i_hi), (trial["low"], trial["high"]),
                           beta_t, candidates, stops, max(scores, default=0.0), "; ".join(notes))
        if grown is None:
            break
        i_lo, i_hi, fit = grown
        path.append(grown)
    return path, candidates, stops


def _grow_step(spectrum, f0, Q, fit, current, trial, beta_t, candidates, stops, score, note):
    """Fit the grown band and keep it only if k did not move beyond noise
    (:func:`_k_stable`, p >= BAND_TEST_P); when both sides grew and k moved, each side
    is tried alone.  Returns (i_lo, i_hi, fit) or None (both sides stopped)."""
    freq, psd = spectrum.freq, spectrum.psd
    options = [trial]
    if trial[0] != current[0] and trial[1] != current[1]:
        options += [(trial[0], current[1]), (current[0], trial[1])]
    for option in options:
        lo, hi = band_edges(freq, f0, Q, BAND_STEPS[option[0]], BAND_STEPS[option[1]])
        name = _band_name(freq, f0, Q, *option)
        try:
            wide = fit_bins(freq, psd, lo, hi, fit.theta, beta_t, spectrum.source)
        except FitError as exc:
            candidates.append(Candidate(name, None, False, f"fit failed: {exc.reason}"))
            continue
        p, z = _k_stable(fit, wide, spectrum)
        if p >= BAND_TEST_P:
            for k, side in enumerate(("low", "high")):
                if option[k] == current[k] and trial[k] != current[k]:
                    stops[side] = (f"k moving by {z:+.1f} sigma when both sides grew to "
                                   f"{_band_name(freq, f0, Q, *trial)}")
            candidates.append(Candidate(name, score, True, note + f"; k moved {z:+.2f} sigma"))
            return option[0], option[1], wide
        candidates.append(Candidate(name, -math.log10(max(p, 1e-300)), False,
                                    f"k moved {z:+.1f} sigma from the narrower band"))
    for k, side in enumerate(("low", "high")):
        if trial[k] != current[k]:
            stops[side] = "k moving beyond noise (or a failed fit) on the grown band"
    return None


def auto_band_fit(spectrum, peak, Q0, beta_t, theta=None):
    """The band rule iterated to self-consistency, and the fit on that band.

    f0 and Q (hence the line width that sets the band) are taken from the previous
    pass's fit until the chosen band no longer moves (at most BAND_PASSES passes).

    Parameters
    ----------
    spectrum : PreparedSpectrum
        The spectrum (m^2/Hz) with its averages and bin correlation.
    peak : dict
        Mode 1 from :func:`afmid.thermal.peak.find_peak` (with its ``selection``).
    Q0 : float
        Start quality factor.
    beta_t : float
        Optical-lever factor times the temperature (K).
    theta : array_like, optional
        Start parameters (and the model: with a fifth one, the 1/f background)
        instead of the peak's.

    Returns
    -------
    BandFit
        The fit on the chosen band, ``band_origin`` 'automatic', ``selections``
        (first mode, fit band) and ``steps``.

    Raises
    ------
    FitError
        No band around the peak holds MIN_BINS bins and fits.

    Examples
    --------
    >>> import numpy as np
    >>> from afmid.thermal.example import example_prepared_spectrum
    >>> from afmid.thermal.peak import find_peak
    >>> spectrum = example_prepared_spectrum()   # 13 kHz, Q 30, k 0.12 N/m, 16 averages
    >>> peak = find_peak(spectrum.freq, spectrum.psd, 16)
    >>> fit = auto_band_fit(spectrum, peak, peak["f0"] / peak["fwhm"], 298.15)
    >>> fit.band_origin, [s.what for s in fit.selections]
    ('automatic', ['first mode', 'fit band'])
    >>> round(float(np.exp(fit.theta[2])), 2)
    0.12
    """
    freq = spectrum.freq
    f0, Q = (peak["f0"], Q0) if theta is None else np.exp(theta[:2])
    previous = None
    for attempt in range(BAND_PASSES):
        if theta is None:
            lo, hi = band_edges(freq, f0, Q, BAND_STEPS[0], BAND_STEPS[0])
            inside = (freq >= lo) & (freq <= hi)
            theta = start_values(peak, Q0, freq[inside], spectrum.psd[inside], beta_t)
        path, candidates, stops = _grow_band(spectrum, f0, Q, theta, beta_t)
        i_lo, i_hi, fit = path[-1]
        new_f0, new_Q = np.exp(fit.theta[:2])
        # settled: the refit f0, Q put the chosen steps' edges within 1 % of the band
        # used, or the same steps were chosen twice running
        settled = (np.allclose(band_edges(freq, new_f0, new_Q, BAND_STEPS[i_lo],
                                          BAND_STEPS[i_hi]), (fit.lo, fit.hi), rtol=1e-2)
                   or previous == (i_lo, i_hi))
        if settled or attempt == BAND_PASSES - 1:
            break
        f0, Q, theta, previous = new_f0, new_Q, fit.theta, (i_lo, i_hi)
    reason = (f"grown to -{BAND_STEPS[i_lo]:g}/+{BAND_STEPS[i_hi]:g} line widths f0/Q "
              f"(f0 {f0:.6g} Hz, Q {Q:.4g}, pass {attempt + 1}"
              + ("" if settled else ", not settled: the last pass's band is used")
              + f"); low side stopped by {stops.get('low', '?')}; high side stopped by "
              f"{stops.get('high', '?')}")
    selection = Selection(
        "fit band", _band_name(freq, f0, Q, i_lo, i_hi),
        "widest band grown from f0 -+ 1.25 line widths f0/Q by doubling each side's "
        "half-width while the added strip follows the fit on the narrower band "
        f"(chi-square of its group means, p >= {BAND_TEST_P:g}) and k stays within noise "
        f"of it (nested-fit difference, p >= {BAND_TEST_P:g}), within "
        f"[f0/{BAND_MAX_RATIO:g}, {BAND_MAX_RATIO:g} f0] and the data; score -log10 p of "
        "the strip test",
        reason, tuple(candidates))
    steps = {"steps": (i_lo, i_hi), "f0": float(f0), "Q": float(Q), "stops": stops,
             "peak": peak, "Q0": Q0}
    return fit._replace(band_origin="automatic", steps=steps,
                        selections=(peak["selection"], selection))


def low_side_wider(spectrum, fit):
    """The low edge of an automatic band one step wider on its low side, within the caps.

    That is where 1/f noise rises; a given band's own low edge.

    Parameters
    ----------
    spectrum : PreparedSpectrum
        The spectrum fitted.
    fit : BandFit
        The fit (``steps`` is None for a given band).

    Returns
    -------
    float
        The low edge (Hz).

    Examples
    --------
    >>> import numpy as np
    >>> from afmid.thermal.example import example_prepared_spectrum
    >>> from afmid.thermal.peak import find_peak
    >>> spectrum = example_prepared_spectrum()   # 13 kHz, Q 30, k 0.12 N/m, 16 averages
    >>> peak = find_peak(spectrum.freq, spectrum.psd, 16)
    >>> fit = auto_band_fit(spectrum, peak, peak["f0"] / peak["fwhm"], 298.15)
    >>> low_side_wider(spectrum, fit) <= fit.lo
    True
    """
    if fit.steps is None:
        return fit.lo
    i_lo, i_hi = fit.steps["steps"]
    return band_edges(spectrum.freq, fit.steps["f0"], fit.steps["Q"],
                      BAND_STEPS[min(i_lo + 1, len(BAND_STEPS) - 1)], BAND_STEPS[i_hi])[0]


def band_sensitivity(spectrum, fit, uncertainty, beta_t, warnings):
    """k, Q and f0 refitted on the band one step narrower and one step wider.

    On each side a factor 2 in half-width, within the caps, as force fits'
    range_sensitivity.

    A change of k is flagged (``beyond``) and warned about when it exceeds both the
    stated stderr of k and 3 sigma of the difference of nested fits,
    sqrt(|var_other - var|): then the band, not noise, moves k by more than the
    uncertainty says.  {} for a given band.

    Parameters
    ----------
    spectrum : PreparedSpectrum
        The spectrum fitted.
    fit : BandFit
        The fit on the automatic band.
    uncertainty : Uncertainty
        Its covariances (``cov`` gives k's stated stderr).
    beta_t : float
        Optical-lever factor times the temperature (K).
    warnings : list of str
        A warning is appended for each change beyond the stated uncertainty.

    Returns
    -------
    dict
        {'narrower' / 'wider': {band_hz, spring_constant (N/m),
        spring_constant_stderr, Q, f0 (Hz), k_change, Q_change (relative),
        noise_sigma, beyond}} (``{"band_hz", "failed": True}`` for a failed fit).

    Examples
    --------
    >>> import numpy as np
    >>> from afmid.thermal.example import example_prepared_spectrum
    >>> from afmid.thermal.peak import find_peak
    >>> spectrum = example_prepared_spectrum()   # 13 kHz, Q 30, k 0.12 N/m, 16 averages
    >>> peak = find_peak(spectrum.freq, spectrum.psd, 16)
    >>> fit = auto_band_fit(spectrum, peak, peak["f0"] / peak["fwhm"], 298.15)
    >>> from afmid.thermal.uncertainty import uncertainties
    >>> u = uncertainties(fit.G, fit.S / fit.M - 1.0, 16, spectrum.correlation, [])
    >>> sens = band_sensitivity(spectrum, fit, u, 298.15, [])
    >>> sorted(sens), sens["narrower"]["beyond"]
    (['narrower'], False)
    """
    if fit.steps is None:
        return {}
    freq, psd = spectrum.freq, spectrum.psd
    f0, Q = fit.steps["f0"], fit.steps["Q"]
    i_lo, i_hi = fit.steps["steps"]
    k = float(np.exp(fit.theta[2]))
    var = float(uncertainty.cov[2, 2]) if uncertainty.cov is not None else math.nan
    stated = k * math.sqrt(var) if var > 0 else math.nan
    out = {}
    last = len(BAND_STEPS) - 1
    for label, step in (("narrower", -1), ("wider", +1)):
        j_lo, j_hi = (min(max(i + step, 0), last) for i in (i_lo, i_hi))
        lo, hi = band_edges(freq, f0, Q, BAND_STEPS[j_lo], BAND_STEPS[j_hi])
        if np.allclose((lo, hi), (fit.lo, fit.hi), rtol=1e-9):
            continue
        if np.count_nonzero((freq >= lo) & (freq <= hi)) < MIN_BINS:
            continue
        try:
            other = fit_bins(freq, psd, lo, hi, fit.theta, beta_t, spectrum.source)
        except FitError:
            out[label] = {"band_hz": [lo, hi], "failed": True}
            continue
        cov = sandwich_covariance(other.G, bin_variance(other, spectrum.n_averages),
                                  correlation=spectrum.correlation)
        var_other = float(cov[2, 2]) if cov is not None else math.nan
        f0_o, Q_o, k_o, _ = physical(other.theta)
        sigma = k * math.sqrt(abs(var_other - var)) if math.isfinite(var_other) else math.nan
        beyond = bool(abs(k_o - k) > stated and abs(k_o - k) > 3.0 * sigma)
        out[label] = {"band_hz": [lo, hi], "spring_constant": k_o,
                      "spring_constant_stderr": k_o * math.sqrt(var_other)
                      if var_other > 0 else None,
                      "Q": Q_o, "f0": f0_o, "k_change": k_o / k - 1.0,
                      "Q_change": Q_o / float(np.exp(fit.theta[1])) - 1.0,
                      "noise_sigma": sigma / k if math.isfinite(sigma) else None,
                      "beyond": beyond}
        if beyond:
            warnings.append(
                f"k changes by {100 * (k_o / k - 1):+.1f} % (Q by "
                f"{100 * out[label]['Q_change']:+.1f} %) on the {label} band "
                f"{lo:.5g}-{hi:.5g} Hz, more than its stated stderr "
                f"({100 * stated / k:.2g} %) and than noise explains "
                f"({abs(k_o - k) / sigma:.1f} sigma): the model does not describe the "
                "band's edges, and the band systematics exceed the stated uncertainty")
    return out


def with_band_systematic(uncertainty, sensitivity, theta):
    """Add the largest flagged band change of k to its variance (in quadrature).

    A result whose k moves with the band beyond noise states that in its stderr.

    Parameters
    ----------
    uncertainty : Uncertainty
        The covariances before.
    sensitivity : dict
        From :func:`band_sensitivity`.
    theta : ndarray
        The fitted internal parameters (not used: ln k is already relative).

    Returns
    -------
    Uncertainty
        ``uncertainty`` itself when nothing was flagged, else a copy with ln k's
        variance increased and the basis saying so.

    Examples
    --------
    >>> import numpy as np
    >>> from afmid.thermal.uncertainty import Uncertainty
    >>> u = Uncertainty(np.diag([1e-6, 1e-4, 1e-4, 1e-60]), None, "Fisher", 1.0, np.array([]))
    >>> flagged = {"wider": {"k_change": 0.05, "beyond": True}}
    >>> float(with_band_systematic(u, flagged, None).cov[2, 2].round(6))
    0.00248
    """
    changes = [abs(math.log1p(s["k_change"])) for s in sensitivity.values()
               if s.get("beyond")]
    if not changes or uncertainty.cov is None:
        return uncertainty
    cov = uncertainty.cov.copy()
    cov[2, 2] += max(changes) ** 2
    return uncertainty._replace(cov=cov, basis=uncertainty.basis + "; k's variance "
                                f"includes the band sensitivity ({100 * max(changes):.2g} %) "
                                "in quadrature")

