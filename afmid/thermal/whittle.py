"""Thermal tune: the Whittle maximum-likelihood fit of mode 1 (SHO + white floor).

Model of the band, in apparent (optical-lever) deflection::

    M(f) = floor + A / ((1 - x^2)^2 + (x/Q)^2),   x = f/f0,
    A = 2 beta k_B T / (pi k f0 Q)

written once in :func:`afmid.models.noise.sho_psd_gradient` (k/beta at T).  A bin of
an average of n periodograms is M chi^2(2n)/(2n), so -log L = n sum(S/M + ln M) +
const; :func:`whittle_fit` minimises it by Fisher scoring with Marquardt damping, on
the one damped Gauss-Newton core of :mod:`afmid.fitting.solver`.
Internal parameters theta = (ln f0, ln Q, ln k, floor in SI).
"""

from __future__ import annotations

import math
from dataclasses import replace
from typing import NamedTuple

import numpy as np

from ..errors import FitError
from ..fitting.solver import CONVERGED, FAILED, SCORING_RULES, damped_gauss_newton
from ..fitting.systems import ScoringSystem
from ..models.noise import sho_psd_gradient

__all__ = ["BandFit", "PARAMETER_NAMES", "fit_bins", "physical", "model_and_gradient",
           "one_over_f", "whittle_fit", "power_law_whittle"]

PARAMETER_NAMES = ("f0", "Q", "spring_constant", "floor", "one_over_f")


class BandFit(NamedTuple):
    """A Whittle fit of mode 1 on the bins f, S of the band lo..hi.

    ``theta`` holds the internal parameters (ln f0, ln Q, ln k, floor in SI), ``value``
    the Whittle -log L per average, ``M`` the model and ``G`` the gradient of ln M at
    the bins.  ``band_origin`` says whether the band was given or chosen;
    ``selections`` records the automatic choices made (first mode, band, background)
    and, for an automatic band, ``steps`` the chosen half-widths with the f0, Q that
    set them.

    Parameters
    ----------
    _cls : type
        Supplied by Python (the NamedTuple constructor's own first argument).
    lo, hi : float
        The band's edges (Hz).
    f : ndarray
        The band's bin frequencies (Hz).
    S : ndarray
        The PSD at ``f`` (m^2/Hz).
    theta : ndarray
        Internal parameters (ln f0, ln Q, ln k, floor[, 1/f level]): Hz, N/m, m^2/Hz.
    value : float
        The Whittle -log L per average at ``theta``, sum(S/M + ln M).
    M : ndarray
        The model at ``f`` (m^2/Hz).
    G : ndarray
        d ln M / d theta at ``f``, one row per bin.
    band_origin : str, optional
        'given' or 'automatic'.
    selections : tuple of Selection, optional
        The automatic choices made.
    steps : dict, optional
        For an automatic band: the chosen steps, f0, Q, stop reasons, peak and Q0.

    Examples
    --------
    >>> from afmid.thermal.example import example_band_fit
    >>> fit = example_band_fit()     # fit_bins on 11-15 kHz of a simulated spectrum
    >>> fit.lo, fit.hi, len(fit.f), fit.band_origin
    (11000.0, 15000.0, 401, 'given')
    """
    lo: float
    hi: float
    f: np.ndarray
    S: np.ndarray
    theta: np.ndarray
    value: float
    M: np.ndarray
    G: np.ndarray
    band_origin: str = "given"
    selections: tuple = ()
    steps: dict | None = None


def fit_bins(freq, psd, lo, hi, theta, beta_t, source):
    """The Whittle fit (:func:`whittle_fit`) on the bins of the band lo..hi.

    Parameters
    ----------
    freq : ndarray
        All bin frequencies (Hz).
    psd : ndarray
        The PSD at ``freq`` (m^2/Hz).
    lo, hi : float
        The band (Hz), edges included.
    theta : array_like
        Start parameters (ln f0, ln Q, ln k, floor[, 1/f level]); a floor that makes
        the model non-positive in the band is restarted at 0.
    beta_t : float
        Optical-lever factor times the temperature (K).
    source : str
        Named in errors.

    Returns
    -------
    BandFit
        The fit on the band (``band_origin`` 'given', no selections).

    Raises
    ------
    FitError
        The fit cannot start or does not converge.

    Examples
    --------
    >>> import numpy as np
    >>> from afmid.thermal.example import example_spectrum
    >>> from afmid.thermal.peak import band_peak, start_values
    >>> sim = example_spectrum()     # 13 kHz, Q 30, k 0.12 N/m, 16 averages, 10 Hz bins
    >>> inside = (sim.freq >= 11e3) & (sim.freq <= 15e3)
    >>> f, S = sim.freq[inside], sim.psd[inside]
    >>> start = start_values(band_peak(f, S, 16, "demo", (11e3, 15e3)), 30.0, f, S, 298.15)
    >>> fit = fit_bins(sim.freq, sim.psd, 11e3, 15e3, start, 298.15, "demo")
    >>> f0, Q, k, floor = physical(fit.theta)
    >>> round(float(f0), -1), round(float(Q)), round(float(k), 2)
    (12990.0, 32, 0.12)
    """
    inside = (freq >= lo) & (freq <= hi)
    f, S = freq[inside], psd[inside]
    theta = np.array(theta, float)
    if not np.all(model_and_gradient(theta, f, beta_t)[0] > 0):
        theta[3] = 0.0          # a negative floor from a narrower band: restart it at 0
    theta, value, M, G = whittle_fit(f, S, beta_t, theta, source=source)
    return BandFit(lo, hi, f, S, theta, value, M, G)


def physical(theta):
    """f0, Q, k and floor (SI) from the internal (ln f0, ln Q, ln k, floor).

    Parameters
    ----------
    theta : array_like
        Internal parameters (ln f0, ln Q, ln k, floor, ...); extra ones are ignored.

    Returns
    -------
    f0 : float
        Hz.
    Q : float
        Quality factor.
    k : float
        N/m.
    floor : float
        m^2/Hz.

    Examples
    --------
    >>> import numpy as np
    >>> [round(float(v), 6) for v in physical(np.log([13e3, 30.0, 0.12]).tolist() + [0.0])]
    [13000.0, 30.0, 0.12, 0.0]
    """
    f0, Q, k = np.exp(theta[:3])
    return f0, Q, k, float(theta[3])


def model_and_gradient(theta, f, beta_t):
    """M and d ln M / d(ln f0, ln Q, ln k, floor[, one_over_f]) at internal theta.

    ``beta_t`` is the optical-lever factor times the temperature (K): the apparent
    deflection of a lever of stiffness k at T is the SHO of k at beta T.  A fifth
    parameter B adds the 1/f background B f0/f (B: its level at f0, m^2/Hz).

    Parameters
    ----------
    theta : array_like
        Internal parameters (ln f0, ln Q, ln k, floor[, B]): Hz, N/m, m^2/Hz.
    f : ndarray
        Frequencies (Hz).
    beta_t : float
        Optical-lever factor times the temperature (K).

    Returns
    -------
    M : ndarray
        The model PSD at ``f`` (m^2/Hz).
    G : ndarray
        d ln M / d theta, shape (len(f), len(theta)).

    Examples
    --------
    >>> import numpy as np
    >>> theta = np.log([13e3, 30.0, 0.12]).tolist() + [1e-27]
    >>> M, G = model_and_gradient(np.array(theta), np.array([12e3, 13e3]), 298.15)
    >>> G.shape, bool(M[1] > M[0])
    ((2, 4), True)
    """
    f0, Q, k = np.exp(theta[:3])
    M, gradient = sho_psd_gradient(f, f0, Q, k, beta_t, theta[3])
    if len(theta) > 4:
        shape = f0 / f
        pink = theta[4] * shape
        M = M + pink
        gradient = np.column_stack([gradient, shape])
        gradient[:, 0] += pink          # B f0/f holds f0 too
    return M, gradient / M[:, None]


def one_over_f(theta, f):
    """The 1/f background of internal theta at f (0 without that term).

    Parameters
    ----------
    theta : array_like
        Internal parameters; the fifth, when present, is the level B at f0 (m^2/Hz).
    f : float or array_like
        Frequencies (Hz).

    Returns
    -------
    ndarray or float
        B f0 / f (m^2/Hz), or 0.0 without a fifth parameter.

    Examples
    --------
    >>> import numpy as np
    >>> theta = np.log([13e3, 30.0, 0.12]).tolist() + [0.0, 1e-26]
    >>> (one_over_f(np.array(theta), [6.5e3, 13e3]) / 1e-26).round(6).tolist()
    [2.0, 1.0]
    >>> one_over_f(np.array(theta[:4]), [13e3])
    0.0
    """
    return theta[4] * np.exp(theta[0]) / np.asarray(f, float) if len(theta) > 4 else 0.0


def _whittle(theta, f, S, beta_t):
    M, G = model_and_gradient(theta, f, beta_t)
    # every M positive and finite, in two reductions (a NaN fails the first)
    if not (M.min() > 0.0 and M.max() < math.inf):
        return math.inf, M, G
    r = S / M
    return float((r + np.log(M)).sum()), M, G


def whittle_fit(f, S, beta_t, start, *, source, max_iter=200):
    """Minimise sum(S/M + ln M) by Fisher scoring with Marquardt damping.

    The steps are those of the one Gauss-Newton core with its
    :data:`~afmid.fitting.solver.SCORING_RULES`.  The Fisher scoring step solves
    (G^T G + lambda diag) dtheta = G^T (S/M - 1), with G the gradient of ln M:
    Gauss-Newton for the Whittle likelihood.  The floor is scaled by the data level (and
    so is a 1/f level); it may go negative as long as
    M > 0 in the band.

    Parameters
    ----------
    f : ndarray
        The band's bin frequencies (Hz).
    S : ndarray
        The PSD at ``f`` (m^2/Hz).
    beta_t : float
        Optical-lever factor times the temperature (K).
    start : array_like
        Start parameters (ln f0, ln Q, ln k, floor[, 1/f level]).
    source : str
        Named in errors.
    max_iter : int, optional
        Accepted steps at most.

    Returns
    -------
    theta : ndarray
        The fitted internal parameters.
    value : float
        sum(S/M + ln M) at ``theta``.
    M : ndarray
        The model at ``f`` (m^2/Hz).
    G : ndarray
        d ln M / d theta at ``f``.

    Raises
    ------
    FitError
        The model is not positive at the start, the fit does not converge in
        ``max_iter`` iterations, or it produces non-finite values.

    Examples
    --------
    >>> import numpy as np
    >>> from afmid.thermal.example import example_spectrum
    >>> from afmid.thermal.peak import band_peak, start_values
    >>> sim = example_spectrum()     # 13 kHz, Q 30, k 0.12 N/m, 16 averages, 10 Hz bins
    >>> inside = (sim.freq >= 11e3) & (sim.freq <= 15e3)
    >>> f, S = sim.freq[inside], sim.psd[inside]
    >>> start = start_values(band_peak(f, S, 16, "demo", (11e3, 15e3)), 30.0, f, S, 298.15)
    >>> theta, value, M, G = whittle_fit(f, S, 298.15, start, source="demo")
    >>> round(float(np.exp(theta[2])), 2), G.shape
    (0.12, (401, 4))
    """
    level = max(float(np.median(S)), 1e-300)
    scale = np.array([1.0, 1.0, 1.0] + [level] * (len(start) - 3))
    point = _WhittlePoint(np.asarray(start, float), f, S, beta_t, scale)
    if not np.isfinite(point.chi2):
        raise FitError("the Whittle fit cannot start (model not positive)", source=source)
    rules = SCORING_RULES if max_iter == SCORING_RULES.max_steps else replace(
        SCORING_RULES, max_steps=max_iter)
    point, status, _ = damped_gauss_newton(point, rules, _settled)
    if status == FAILED:
        raise FitError(f"the Whittle fit did not converge in {max_iter} iterations",
                       source=source)
    if not np.all(np.isfinite(point.x)):
        raise FitError("the Whittle fit produced non-finite values", source=source)
    return point.x, point.chi2, point.M, point.G


class _WhittlePoint:
    """A point of the one Gauss-Newton core (:func:`afmid.fitting.solver.damped_gauss_newton`)
    whose objective ``chi2`` is the Whittle sum(S/M + ln M), not a sum of squares."""

    __slots__ = ("x", "chi2", "M", "G", "data")

    def __init__(self, theta, f, S, beta_t, scale):
        self.x, self.data = theta, (f, S, beta_t, scale)
        self.chi2, self.M, self.G = _whittle(theta, f, S, beta_t)

    def moved(self, step):
        with np.errstate(all="ignore"):
            trial = _WhittlePoint(self.x + step, *self.data)
        return trial if math.isfinite(trial.chi2) else None

    def system(self):
        _, S, _, scale = self.data
        # at most a factor e^0.5 per step in f0, Q, k
        return ScoringSystem(self.G, S / self.M - 1.0, scale, 3, 0.5)


def _settled(old, new, step, system):
    """Converged when the -log L stops dropping (relative to the bin count), or drops
    little while f0, Q and k stand still."""
    drop, n = old.chi2 - new.chi2, len(new.M)
    if drop < 1e-10 * n and np.all(np.abs(step[:3]) < 1e-9):
        return CONVERGED
    return CONVERGED if drop < 1e-12 * n else 0


def power_law_whittle(f, S, iterations=50):
    """Minimum of sum(S/M + ln M) over M = exp(a - b ln(f/f_g)) (Newton; convex in a, b).

    The peakless alternative the SHO must beat (f_g: the band's geometric mean).

    Parameters
    ----------
    f : ndarray
        Bin frequencies (Hz), positive.
    S : ndarray
        The PSD at ``f`` (m^2/Hz).
    iterations : int, optional
        Newton steps at most.

    Returns
    -------
    float
        The minimum of sum(S/M + ln M) over the power law.

    Examples
    --------
    >>> import numpy as np
    >>> from afmid.thermal.example import example_spectrum
    >>> from afmid.thermal.peak import band_peak, start_values
    >>> sim = example_spectrum()     # 13 kHz, Q 30, k 0.12 N/m, 16 averages, 10 Hz bins
    >>> inside = (sim.freq >= 11e3) & (sim.freq <= 15e3)
    >>> f, S = sim.freq[inside], sim.psd[inside]
    >>> start = start_values(band_peak(f, S, 16, "demo", (11e3, 15e3)), 30.0, f, S, 298.15)
    >>> bool(power_law_whittle(f, S) > whittle_fit(f, S, 298.15, start, source="demo")[1])
    True
    """
    x = -np.log(f / np.exp(np.mean(np.log(f))))
    design = np.column_stack([np.ones_like(x), x])
    theta = np.array([np.log(np.mean(S)), 0.0])

    def value(t):
        eta = design @ t
        with np.errstate(over="ignore"):
            return float(np.sum(S * np.exp(-eta) + eta))

    current = value(theta)
    for _ in range(iterations):
        r = S * np.exp(-(design @ theta))
        grad = design.T @ (1.0 - r)
        hess = (design * r[:, None]).T @ design
        step = np.linalg.lstsq(hess, -grad, rcond=None)[0]
        for _ in range(30):         # halve until the value drops (convex: it will)
            trial = value(theta + step)
            if trial <= current:
                break
            step = step / 2
        if not trial <= current:
            break
        theta, drop, current = theta + step, current - trial, trial
        if drop < 1e-12 * len(f):
            break
    return current

