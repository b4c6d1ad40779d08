"""From a measured FRF to a modal model: delay start, order scan, modal start, ML.

The steps of :func:`afmid.fit_frf` (the data a fit sees come from
:mod:`afmid.frf.weights`; the structure search is :mod:`afmid.frf.search`):

1. ``initial_delay`` - a vector fit of the raw data absorbs the delay as
   right-half-plane zeros above the band; their low-frequency group delay
   (sum 2 Re z / |z|^2) is the start for the delay;
2. ``scan_orders`` - vector fits of growing order on the delay-compensated data,
   each started from the last with one pole pair added where the residual is
   largest, scored by an information criterion;
3. ``modal_start`` - the vector fit turned into modal factors, keeping the zeros
   that lie in (or just above) the band: zeros far above it only mimic delay;
4. ``refine`` - maximum likelihood over the modal parameters (Levenberg-Marquardt
   with the analytic Jacobian of :mod:`afmid.frf.rational`), in
   :mod:`afmid.frf.likelihood` with the candidate, the chi-square and the criteria;
   importable from here as before.
"""

from __future__ import annotations

import numpy as np

from afmid.errors import FitError

from . import rational
# the likelihood side (issue 17: one concept per module) moved to .likelihood; its
# names stay importable from here (the same objects)
from .likelihood import (BACKGROUND_SCALE_FLOOR, FINAL_FTOL, MIN_POLE_VALUE, SEARCH_FTOL,
                         ZETA_PRIOR, ZETA_PRIOR_WIDTH, Candidate, chi_square_for, criterion,
                         noise_log_determinant, refine, specs_for, weighted_chi_square)
from .rational import TWO_PI, Structure
from .vectfit import starting_poles, vector_fit

__all__ = ["vf_weight", "initial_delay", "hidden_delay", "with_background", "scan_orders",
           "modal_start", "best_gain",
           # re-exported from afmid.frf.likelihood
           "Candidate", "weighted_chi_square", "criterion", "noise_log_determinant",
           "chi_square_for", "specs_for", "refine", "MIN_POLE_VALUE", "ZETA_PRIOR",
           "ZETA_PRIOR_WIDTH", "SEARCH_FTOL", "FINAL_FTOL", "BACKGROUND_SCALE_FLOOR",
           "ZERO_KEEP_FACTOR", "MIN_POINTS_PER_PARAMETER"]

# Zeros above this multiple of the band's top frequency only shape the phase in
# band like a delay does; they are left to the delay parameter.  Those between the
# band and this limit are kept for pruning to judge (their phase handed to the delay).
ZERO_KEEP_FACTOR = 3.0
MIN_POINTS_PER_PARAMETER = 3


# --------------------------------------------------------------------------- linear start

def vf_weight(data, delay):
    """The data with the delay taken out, and the vector-fit weights.

    Parameters
    ----------
    data : Prepared
        The fit's data (:func:`afmid.frf.weights.prepare`).
    delay : float
        tau (s).

    Returns
    -------
    h : complex ndarray
        H e^{+j 2 pi f tau}.
    weight : ndarray
        1/sigma per point.

    Examples
    --------
    >>> import numpy as np
    >>> from afmid.frf.example import example_weighted_data
    >>> data = example_weighted_data()[0]
    >>> compensated, weight = vf_weight(data, 0.0)
    >>> bool(np.allclose(compensated, data.h)), weight.shape
    (True, (200,))
    """
    return data.h * np.exp(1j * TWO_PI * data.freq * delay), data.weight


def initial_delay(data, n_pairs):
    """Start value of the delay from the right-half-plane zeros of a raw vector fit.

    Parameters
    ----------
    data : Prepared
        The fit's data (:func:`afmid.frf.weights.prepare`).
    n_pairs : int
        Pole pairs of the raw vector fit.

    Returns
    -------
    float
        sum 2 Re z / |z|^2 over the right-half-plane zeros above the band (s).

    Examples
    --------
    >>> from afmid.frf.example import example_weighted_data
    >>> data = example_weighted_data()[0]
    >>> abs(initial_delay(data, 1)) < 1e-6                       # no delay in the data
    True
    """
    s = data.s_norm
    fit = vector_fit(s, data.h, data.weight, starting_poles(n_pairs, abs(s[0]), abs(s[-1])),
                     max_iterations=6)
    zeros = fit.zeros() * data.omega_ref
    rhp = zeros[(zeros.real > 0) & (np.abs(zeros) > TWO_PI * data.freq[-1])]
    return float(np.sum(2.0 * rhp.real / np.abs(rhp) ** 2))


def hidden_delay(data, candidate):
    """Low-frequency group delay of the candidate's right-half-plane zeros above the band.

    sum 2 Re z / |z|^2: delay a rational model absorbed into zeros.

    Parameters
    ----------
    data : Prepared
        The fit's data (:func:`afmid.frf.weights.prepare`).
    candidate : Candidate
        A fitted model.

    Returns
    -------
    float
        Seconds (0.0 without such zeros).

    Examples
    --------
    >>> from afmid.frf.example import example_fitted
    >>> data, fitted = example_fitted()
    >>> hidden_delay(data, fitted)
    0.0
    """
    zeros = rational.roots(candidate.structure, candidate.theta)[1]
    above = zeros[(zeros.real > 0) & (np.abs(zeros) > TWO_PI * data.freq[-1])]
    return float(np.sum(2.0 * above.real / np.abs(above) ** 2))


def with_background(data, candidate, n_terms=1):
    """(Structure, theta) of ``candidate`` with a background of ``n_terms`` complex terms.

    1: B0, 2: B0 + C s; gain and background started by linear least squares for the
    candidate's modal shape.  A candidate with as many terms is returned as it is.

    Parameters
    ----------
    data : Prepared
        The fit's data (:func:`afmid.frf.weights.prepare`).
    candidate : Candidate
        A fitted model.
    n_terms : int, optional
        1 or 2.

    Returns
    -------
    structure : Structure
    theta : ndarray

    Examples
    --------
    >>> from afmid.frf.example import example_fitted
    >>> data, fitted = example_fitted()
    >>> with_background(data, fitted, 2)[0].background
    2
    """
    structure, theta = candidate.structure, candidate.theta
    if structure.background == n_terms:
        return structure, theta.copy()
    gain, delay, pp, rp, zp, rz = structure.split(theta)
    modal, unit = Structure.join(1.0, delay, pp, rp, zp, rz)
    g = rational.response(modal, unit, data.freq) / data.sigma
    w = 1.0 / data.sigma
    s = 1j * TWO_PI * data.freq
    columns = [g]
    for power in range(n_terms):       # real unknowns Re, Im of each background term
        columns += [w * s ** power, 1j * w * s ** power]
    design = np.column_stack(columns)
    target = data.h / data.sigma
    real_design = np.vstack([design.real, design.imag])
    # the slope column is ~2 pi f larger than the others: scale before solving
    norms = np.linalg.norm(real_design, axis=0)
    norms[norms == 0] = 1.0
    solution = np.linalg.lstsq(real_design / norms, np.concatenate([target.real, target.imag]),
                               rcond=None)[0] / norms
    gain = solution[0] if solution[0] != 0 else gain
    terms = [complex(solution[1 + 2 * k], solution[2 + 2 * k]) for k in range(n_terms)]
    return Structure.join(gain, delay, pp, rp, zp, rz, background=terms)


def scan_orders(data, delay, max_pairs, *, kind="bic", patience=2):
    """Vector fits of 1..max_pairs pole pairs; each starts from the previous one.

    The scan stops ``patience`` orders after the best criterion.

    Parameters
    ----------
    data : Prepared
        The fit's data (:func:`afmid.frf.weights.prepare`).
    delay : float or None
        tau (s) taken out before fitting (None: not counted as a parameter).
    max_pairs : int
        The highest order tried.
    kind : {'bic', 'aic'}
        The criterion.
    patience : int
        Orders tried past the best before stopping.

    Returns
    -------
    fits : list of VectorFit
        One per order tried.
    table : list of dict
        pole_pairs, chi_square, criterion, vf_iterations per order.
    best : int
        Index of the best order in ``fits``.

    Examples
    --------
    >>> from afmid.frf.example import example_weighted_data
    >>> data = example_weighted_data()[0]
    >>> fits, table, best = scan_orders(data, 0.0, 3)
    >>> [row["pole_pairs"] for row in table], best
    ([1, 2, 3], 0)
    """
    h, weight = vf_weight(data, delay)
    s = data.s_norm
    poles = starting_poles(1, abs(s[0]), abs(s[-1]))
    table, fits, best = [], [], None
    for n in range(1, max_pairs + 1):
        fit = vector_fit(s, h, weight, poles, max_iterations=6, tolerance=1e-5)
        chi = weighted_chi_square(data, fit(s) * np.exp(-1j * TWO_PI * data.freq * delay))
        # real numbers of the pole-residue model: 2 per real pole, 4 per pair, the constant
        n_free = (2 * len(fit.poles) + 2 * int(np.count_nonzero(fit.poles.imag != 0)) + 1
                  + (0 if delay is None else 1))
        score = criterion(chi, n_free, len(s), noise_known=data.noise_known, kind=kind)
        table.append({"pole_pairs": n, "chi_square": chi, "criterion": score,
                      "vf_iterations": fit.iterations})
        fits.append(fit)
        if best is None or score < table[best]["criterion"]:
            best = n - 1
        elif n - 1 - best >= patience:
            break
        # the next order starts from these poles plus a lightly damped pair where the
        # residual is largest
        error = np.abs((fit(s) - h) * weight)
        beta = abs(s[int(np.argmax(np.convolve(error, np.ones(5) / 5.0, mode="same")))])
        poles = np.concatenate([fit.poles, [-beta / 100.0 + 1j * beta]])
    return fits, table, best


# --------------------------------------------------------------------------- modal form

def modal_start(data, fit, delay, *, pole_pairs=None):
    """A vector fit as (Structure, theta): poles and in-band zeros, gain by least squares.

    ``pole_pairs``: a number of complex pole pairs asked for; real poles are then
    joined into (overdamped) pairs to make it up.

    Parameters
    ----------
    data : Prepared
        The fit's data (:func:`afmid.frf.weights.prepare`).
    fit : VectorFit
        A vector fit in the data's normalised s.
    delay : float
        tau (s).
    pole_pairs : int, optional
        Complex pole pairs wanted.

    Returns
    -------
    structure : Structure
    theta : ndarray

    Examples
    --------
    >>> from afmid.frf.example import example_weighted_data
    >>> data = example_weighted_data()[0]
    >>> fits, table, best = scan_orders(data, 0.0, 3)
    >>> start_structure, start = modal_start(data, fits[best], 0.0)
    >>> start_structure.pole_pairs, round(float(start[2]), -1)
    (1, 30000.0)
    """
    w0 = data.omega_ref
    poles = fit.poles * w0
    zeros = fit.zeros() * w0
    zeros = zeros[np.abs(zeros) <= ZERO_KEEP_FACTOR * TWO_PI * data.freq[-1]]
    pairs, real_poles = _factors(poles, stable=True)
    if pole_pairs is not None:      # real poles joined into (overdamped) pairs to make it
        # up: (1 + s/a)(1 + s/b) is a pair with w = sqrt(ab), zeta = (a + b)/(2 sqrt(ab))
        real_poles = sorted(real_poles)
        while len(pairs) < pole_pairs and len(real_poles) >= 2:
            a, b = real_poles.pop(0), real_poles.pop(0)
            pairs.append((np.sqrt(a * b), (a + b) / (2.0 * np.sqrt(a * b))))
    pole_pairs = pairs
    zero_pairs, real_zeros = _proper(*_factors(zeros, stable=False),
                                     2 * len(pole_pairs) + len(real_poles))
    structure, theta = Structure.join(1.0, delay, pole_pairs, real_poles, zero_pairs, real_zeros)
    theta[0] = best_gain(data, structure, theta)
    return structure, theta


def _factors(values, *, stable):
    """Pairs (f, zeta) and real corner frequencies of roots (one member per pair)."""
    values = np.asarray(values, complex)
    pairs, reals = [], []
    real = np.abs(values.imag) <= 1e-9 * np.maximum(np.abs(values), 1e-300)
    for v in values[real].real:
        if v != 0:
            reals.append(-v / TWO_PI)
    for v in values[~real & (values.imag > 0)]:         # one member per pair
        w = abs(v)
        zeta = -v.real / w
        pairs.append((w / TWO_PI, max(zeta, 1e-7) if stable else zeta))
    return pairs, reals


def _proper(pairs, reals, n_poles):
    """Zero factors without the highest ones beyond the number of poles: a physical
    response is proper."""
    factors = sorted([(f, "pair", (f, z)) for f, z in pairs] + [(abs(f), "real", f)
                                                               for f in reals])
    kept_pairs, kept_reals, order = [], [], 0
    for _, kind, value in factors:
        order += 2 if kind == "pair" else 1
        if order > n_poles:
            break
        (kept_pairs if kind == "pair" else kept_reals).append(value)
    return kept_pairs, kept_reals


def best_gain(data, structure, theta):
    """The real K minimising the weighted error for the model's shape.

    Its background, if any, is held.

    Parameters
    ----------
    data : Prepared
        The fit's data (:func:`afmid.frf.weights.prepare`).
    structure : Structure
        The model's structure.
    theta : ndarray
        Its parameter vector (K is ignored).

    Returns
    -------
    float
        K, in the response's unit.

    Raises
    ------
    FitError
        The model's shape is zero in the band.

    Examples
    --------
    >>> from afmid.frf.example import example_weighted_data
    >>> data, structure, theta = example_weighted_data()
    >>> round(best_gain(data, structure, theta), 3)
    1.0
    """
    unit = theta.copy()
    unit[0] = 1.0
    background = rational.background_response(structure, theta, data.freq)
    if structure.background:
        unit[-2 * structure.background:] = 0.0
    g = rational.response(structure, unit, data.freq) / data.sigma
    y = (data.h - background) / data.sigma
    denominator = float(np.sum(np.abs(g) ** 2))
    if denominator == 0:
        raise FitError("the model shape is zero in the band", source=data.source)
    return float(np.real(np.vdot(g, y)) / denominator)
