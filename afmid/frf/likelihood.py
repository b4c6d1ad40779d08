"""The likelihood of a modal model: its chi-square, information criteria, and the ML fit.

:class:`Candidate` is one model on the way through :func:`afmid.fit_frf` (structure,
parameter vector, chi-square, outcome).  :func:`refine` is the maximum-likelihood
refinement of every modal parameter and the delay (the damped Gauss-Newton core of
:mod:`afmid.fitting` with the analytic Jacobian of :mod:`afmid.frf.rational`, pole
frequencies and dampings as logarithms, a weak prior on the damping of modes above
the band); :func:`criterion` and :func:`chi_square_for` turn a chi-square into a
BIC/AIC and back, :func:`noise_log_determinant` makes criteria under different noise
models comparable.  The linear start that feeds :func:`refine` is
:mod:`afmid.frf.identify`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from afmid.fitting import ParameterSpec, damped_gauss_newton_fit

from . import rational
from .rational import TWO_PI, Structure

# Pole frequencies and damping ratios are fitted as logarithms; one that underflowed
# to zero restarts from here.
MIN_POLE_VALUE = 1e-9
# Weak prior on the damping of modes above the band (see _damping_prior): centred on
# zeta 0.01, width ln(100) in ln zeta.
ZETA_PRIOR, ZETA_PRIOR_WIDTH = 0.01, np.log(100.0)
# Relative chi-square change that ends a refinement while the structure is searched
# (a change of ~1e-3 in a chi-square of thousands: parameters within 0.03 sigma);
# the final fit converges to FINAL_FTOL.
SEARCH_FTOL, FINAL_FTOL = 1e-7, 1e-10
# Smallest parameter scale of a background constant, in units of the response's
# median magnitude (the unit the fit divides out).
BACKGROUND_SCALE_FLOOR = 1e-3


@dataclass
class Candidate:
    """One model on the way: its structure, SI parameter vector and how well it fits.

    Parameters
    ----------
    structure : Structure
        The counts of each factor.
    theta : ndarray
        The SI parameter vector (order of ``structure.names()``).
    chi_square : float
        The weighted chi-square of the fit.
    outcome : LeastSquaresOutcome, optional
        The refinement's outcome (parameters, covariance, status).
    fit_delay : bool, optional
        Whether the delay is a free parameter.
    notes : list, optional
        Remarks gathered on the way.

    Examples
    --------
    >>> import numpy as np
    >>> from afmid.frf.rational import Structure
    >>> candidate = Candidate(*Structure.join(1.0, 0.0, [(30e3, 0.01)]), chi_square=400.0)
    >>> candidate.n_free()
    4
    """

    structure: Structure
    theta: np.ndarray
    chi_square: float
    outcome: object = None
    fit_delay: bool = True
    notes: list = field(default_factory=list)

    def n_free(self):
        """The number of free parameters (the delay counts only when fitted).

        Returns
        -------
        int

        Examples
        --------
        >>> from afmid.frf.rational import Structure
        >>> Candidate(*Structure.join(1.0, 0.0, [(30e3, 0.01)]), 0.0, fit_delay=False).n_free()
        3
        """
        return self.structure.n_params - (0 if self.fit_delay else 1)


def weighted_chi_square(data, model_h):
    """sum |H_model - H|^2 / (sigma^2 / 2): real and imaginary parts each carry sigma^2/2.

    Parameters
    ----------
    data : Prepared
        The fit's data (:func:`afmid.frf.weights.prepare`).
    model_h : complex ndarray
        The model's response at ``data.freq``.

    Returns
    -------
    float
        The chi-square of the 2 N real residuals (about 2 N for the right noise).

    Examples
    --------
    >>> from afmid.frf.example import example_weighted_data
    >>> data, structure, theta = example_weighted_data()
    >>> from afmid.frf.rational import response
    >>> h = response(structure, theta, data.freq)              # the truth
    >>> round(weighted_chi_square(data, h))                    # 400 real residuals
    334
    """
    return float(np.sum(np.abs((model_h - data.h) / data.sigma) ** 2) * 2.0)


def criterion(chi_square, n_free, n_points, *, noise_known, kind="bic"):
    """Information criterion of a fit (lower is better) on 2 n_points real residuals.

    Parameters
    ----------
    chi_square : float
        The weighted chi-square.
    n_free : int
        Free parameters.
    n_points : int
        Complex points.
    noise_known : bool
        True: chi-square is -2 ln L; False: the noise scale is profiled out,
        2N ln(chi^2 / 2N).
    kind : {'bic', 'aic'}
        The penalty: ln(2N) or 2 per parameter.

    Returns
    -------
    float

    Examples
    --------
    >>> round(criterion(400.0, 4, 200, noise_known=True), 3)         # 400 + 4 ln 400
    423.966
    """
    n_real = 2 * n_points
    fit_term = chi_square if noise_known else n_real * np.log(chi_square / n_real)
    penalty = np.log(n_real) if kind == "bic" else 2.0
    return float(fit_term + penalty * n_free)


def noise_log_determinant(data):
    """2 sum_k ln sigma_k^2 over the complex points: the term of -2 ln L the criterion omits.

    Each part's variance is scaled by the same unknown factor; :func:`criterion` leaves
    this term out because it is the same for every model under one noise model.  Added
    to the criterion it makes fits under different noise models (sigma constant,
    sigma ~ |H|) comparable.

    Parameters
    ----------
    data : Prepared
        The fit's data (:func:`afmid.frf.weights.prepare`).

    Returns
    -------
    float
        4 sum ln sigma_k.

    Examples
    --------
    >>> import numpy as np
    >>> from afmid.frf.example import example_weighted_data
    >>> data = example_weighted_data()[0]
    >>> bool(np.isclose(noise_log_determinant(data), 4 * np.sum(np.log(data.sigma))))
    True
    """
    return float(4.0 * np.sum(np.log(data.sigma)))


def chi_square_for(score_value, n_free, n_points, *, noise_known, kind="bic"):
    """The chi-square at which a model with ``n_free`` parameters has a given criterion.

    The inverse of :func:`criterion`.

    Parameters
    ----------
    score_value : float
        The criterion.
    n_free : int
        Free parameters.
    n_points : int
        Complex points.
    noise_known : bool
        As for :func:`criterion`.
    kind : {'bic', 'aic'}
        As for :func:`criterion`.

    Returns
    -------
    float

    Examples
    --------
    >>> score = criterion(400.0, 4, 200, noise_known=False)
    >>> round(chi_square_for(score, 4, 200, noise_known=False), 9)
    400.0
    """
    n_real = 2 * n_points
    rest = score_value - (np.log(n_real) if kind == "bic" else 2.0) * n_free
    return float(rest if noise_known else n_real * np.exp(rest / n_real))


# --------------------------------------------------------------------------- ML

def _damping_prior(values, indices):
    """Rows (ln zeta - ln ZETA_PRIOR) / ZETA_PRIOR_WIDTH and their Jacobian.

    A mode above the band shows the data only its tail, which hardly depends on its
    damping; without a prior its zeta drifts to 0 (an undamped pole in the exported
    model, ringing in every simulation).  The weak prior (a factor ~100 either way)
    keeps it physical and leaves a determined zeta where the data put it.
    """
    zeta = np.maximum(values[indices], 1e-300)
    rows = (np.log(zeta) - np.log(ZETA_PRIOR)) / ZETA_PRIOR_WIDTH
    J = np.zeros((len(indices), len(values)))
    J[np.arange(len(indices)), indices] = 1.0 / (zeta * ZETA_PRIOR_WIDTH)
    return rows.astype(complex), J.astype(complex)


def specs_for(structure, theta, data, *, fit_delay=True):
    """The :class:`afmid.fitting.ParameterSpec` of every parameter: unit, scale, log form.

    Pole frequencies and dampings are fitted as logarithms (stable by construction),
    the delay on the scale of the band's top period, a background on the response's.

    Parameters
    ----------
    structure : Structure
        The model's structure.
    theta : ndarray
        Its parameter vector (start values).
    data : Prepared
        The fit's data (:func:`afmid.frf.weights.prepare`).
    fit_delay : bool, optional
        Whether the delay varies.

    Returns
    -------
    list of ParameterSpec
        In ``structure.names()`` order.

    Examples
    --------
    >>> from afmid.frf.example import example_weighted_data
    >>> data, structure, theta = example_weighted_data()
    >>> [(s.name, s.log) for s in specs_for(structure, theta, data)][2:]
    [('mode1_freq', True), ('mode1_zeta', True)]
    """
    names = structure.names()
    f_high = float(data.freq[-1])
    specs = []
    for name, value in zip(names, theta):
        if name.startswith("background_slope"):     # C s is O(1) or smaller in band
            specs.append(ParameterSpec(name, value, "s", scale=max(
                abs(value), BACKGROUND_SCALE_FLOOR / (TWO_PI * f_high))))
        elif name.startswith("background"):   # the fit runs on H / scale: O(1) or smaller
            specs.append(ParameterSpec(name, value, "V/V",
                                       scale=max(abs(value), BACKGROUND_SCALE_FLOOR)))
        elif name == "dc_gain":
            specs.append(ParameterSpec(name, value, "V/V", scale=abs(value) or 1.0))
        elif name == "delay":
            specs.append(ParameterSpec(name, value, "s", scale=1.0 / (TWO_PI * f_high),
                                       vary=fit_delay))
        elif name.startswith("mode") or name.startswith("real_pole"):
            value = max(value, MIN_POLE_VALUE)     # log-parametrised: stable by construction
            specs.append(ParameterSpec(name, value, "Hz" if name.endswith("freq") else "",
                                       scale=value, log=True))
        elif name.endswith("_zeta"):       # zero pair damping: either sign
            specs.append(ParameterSpec(name, value, "", scale=max(abs(value), 1e-3)))
        elif name.startswith("real_zero"):
            specs.append(ParameterSpec(name, value, "Hz", scale=abs(value)))
        else:
            specs.append(ParameterSpec(name, value, "Hz", scale=value, log=True))
    return specs


def refine(data, structure, theta, *, fit_delay=True, max_nfev=200, abandon=None,
           covariance=True, ftol=SEARCH_FTOL):
    """Maximum-likelihood refinement of every modal parameter (and the delay).

    Parameters
    ----------
    data : Prepared
        The fit's data (:func:`afmid.frf.weights.prepare`).
    structure : Structure
        The model's structure.
    theta : ndarray
        Start values.
    fit_delay : bool, optional
        Whether the delay varies.
    max_nfev : int, optional
        Model evaluations at most.
    abandon : callable, optional
        Passed to :func:`afmid.fitting.damped_gauss_newton_fit` (stop a fit that
        cannot win).
    covariance : bool, optional
        Compute the covariance (off while searching).
    ftol : float, optional
        Relative chi-square change that ends the fit.

    Returns
    -------
    Candidate
        The refined model with its outcome.

    Examples
    --------
    >>> from afmid.frf.example import example_weighted_data
    >>> data, structure, theta = example_weighted_data()
    >>> fitted = refine(data, structure, theta, fit_delay=False)
    >>> round(float(fitted.theta[2]), -1), fitted.n_free()
    (30000.0, 3)
    """
    root_two_over_sigma = np.sqrt(2.0) / data.sigma
    # indices in theta of the damping ratios of the pole pairs above the band
    damped = 3 + 2 * np.flatnonzero(structure.split(theta)[2][:, 0] > data.freq[-1])

    def evaluate(values):       # complex: real and imaginary parts are the residuals
        h, gradient = rational.log_response_gradient(structure, values, data.freq)
        r, J = (h - data.h) * root_two_over_sigma, (h * root_two_over_sigma)[:, None] * gradient
        if len(damped):
            prior_r, prior_J = _damping_prior(values, damped)
            r, J = np.concatenate([r, prior_r]), np.vstack([J, prior_J])
        return r, J

    specs = specs_for(structure, theta, data, fit_delay=fit_delay)
    outcome = damped_gauss_newton_fit(evaluate, specs, source=data.source,
                                      what="modal FRF fit", max_nfev=max_nfev,
                                      abandon=abandon, covariance=covariance, ftol=ftol)
    return Candidate(structure, np.asarray(outcome.values, float), outcome.chi_square,
                     outcome, fit_delay)
