"""Uncertainties of fitted parameters: covariance from a Jacobian, stderr that
refuses to invent certainty, nuisance perturbations and residual autocorrelation."""

from __future__ import annotations

import math

import numpy as np

__all__ = ["RANK_TOLERANCE", "covariance_from_jacobian", "stderr_from_covariance",
           "covariance_from_perturbations", "autocorrelation_inflation", "correlations",
           "sandwich_covariance"]

# Relative singular value below which J^T J counts as singular: the directions it
# leaves are not determined by the data, and 1/s^2 would only report rounding.
RANK_TOLERANCE = 1e-10


def covariance_from_jacobian(jacobian, reduced_chi_square):
    """Covariance of the parameters, redchi (J^T J)^-1, or None when J^T J is singular.

    Scaling by the reduced chi-square makes the stderr follow the scatter of the
    residual when the noise level is not known.  The inverse goes through the SVD of
    J with the columns normalised, so that parameters of very different magnitudes
    do not hide a rank deficiency.

    Parameters
    ----------
    jacobian : array_like, shape (n, m)
        d(residual)/d(parameter) at the solution, in the units the covariance is
        wanted in (n > m residuals).
    reduced_chi_square : float
        chi^2 / (n - m) at the solution (1.0 when the residuals are already
        divided by their standard deviations and the noise level is trusted).

    Returns
    -------
    numpy.ndarray, shape (m, m), or None
        The covariance; None when J is not 2-d, has no more rows than columns, is
        not finite, has a zero column, or J^T J is singular (relative singular value
        below :data:`RANK_TOLERANCE`), or ``reduced_chi_square`` is not finite.

    Examples
    --------
    >>> import numpy as np
    >>> J = np.column_stack([np.ones(4), np.arange(4.0)])
    >>> bool(np.allclose(covariance_from_jacobian(J, 0.5), 0.5 * np.linalg.inv(J.T @ J)))
    True
    >>> print(covariance_from_jacobian(np.column_stack([np.ones(4), np.ones(4)]), 1.0))
    None
    """
    J = np.asarray(jacobian, float)
    if J.ndim != 2 or J.shape[0] <= J.shape[1] or not np.all(np.isfinite(J)):
        return None
    norms = np.linalg.norm(J, axis=0)
    if np.any(norms == 0) or not np.isfinite(reduced_chi_square):
        return None
    s, vt = _singular_values(J / norms)
    if s[-1] <= RANK_TOLERANCE * s[0]:
        return None
    inverse = (vt.T / s ** 2) @ vt
    return reduced_chi_square * inverse / np.outer(norms, norms)


def stderr_from_covariance(covariance, names, *, warnings: list):
    """{name: stderr or None} from a covariance matrix, refusing to invent certainty.

    A missing covariance, or a diagonal element that is negative, zero or not
    finite, gives None for that parameter and a sentence in ``warnings`` saying
    that its uncertainty could not be estimated: the number must then not be
    read as certain.

    Parameters
    ----------
    covariance : array_like, shape (m, m), or None
        The covariance of the varied parameters (SI), None when it could not be
        estimated.
    names : iterable of str
        The m parameter names, in the order of the covariance's rows.
    warnings : list of str
        Appended to (in place) for each parameter whose stderr is None.

    Returns
    -------
    dict
        {name: float or None}, the square root of each diagonal element.

    Examples
    --------
    >>> import numpy as np
    >>> notes = []
    >>> stderr_from_covariance(np.diag([4.0, 0.0]), ["a", "b"], warnings=notes)
    {'a': 2.0, 'b': None}
    >>> len(notes)
    1
    """
    names = list(names)
    if covariance is None:
        if names:
            warnings.append("the uncertainties of " + ", ".join(names) + " could not be "
                            "estimated (the covariance matrix is singular: the data do not "
                            "determine every parameter); treat these values as unconstrained")
        return {name: None for name in names}
    variance = np.diag(np.asarray(covariance, float))
    out = {}
    for name, var in zip(names, variance):
        if np.isfinite(var) and var > 0:
            out[name] = float(np.sqrt(var))
        else:
            out[name] = None
            warnings.append(f"the uncertainty of {name} could not be estimated "
                            f"(variance {var:.3g}); treat its value as unconstrained")
    return out


def covariance_from_perturbations(jacobian, perturbations):
    """Covariance that nuisance quantities held fixed in a fit add to its parameters.

    To first order the fit moves by -(J^T J)^-1 J^T dr when a nuisance changes the
    residual by dr, and the sum of the outer products of these shifts is the
    covariance to add to the fit's own.

    Parameters
    ----------
    jacobian : array_like, shape (n, m)
        d(residual)/d(parameter) at the solution (SI).
    perturbations : sequence of array_like, each shape (n,)
        The change of the residual vector when one independent nuisance (a baseline
        offset, a tilt, ...) moves by one standard deviation.

    Returns
    -------
    numpy.ndarray, shape (m, m), or None
        The added covariance (zeros when there are no perturbations); None when
        J has a zero column, J^T J is singular or the shifts are not finite.

    Examples
    --------
    >>> import numpy as np
    >>> J = np.ones((4, 1))
    >>> covariance_from_perturbations(J, [np.full(4, 0.1)])
    array([[0.01]])
    """
    J = np.asarray(jacobian, float)
    if not perturbations:
        return np.zeros((J.shape[1], J.shape[1]))
    norms = np.linalg.norm(J, axis=0)      # columns in SI can differ by 1e20
    if np.any(norms == 0):
        return None
    try:
        shifts = np.linalg.lstsq(J / norms, np.column_stack(perturbations), rcond=None)[0]
    except np.linalg.LinAlgError:
        return None
    shifts = shifts / norms[:, None]
    if not np.all(np.isfinite(shifts)):
        return None
    return shifts @ shifts.T


def autocorrelation_inflation(residual, *, significance=2.0):
    """(factor, rho): how much to widen a stderr for residuals that are not independent.

    Least squares assumes independent residuals; a model that misses the shape of the
    data (or drift, ripple) leaves neighbouring residuals alike.  With the lag-1
    autocorrelation rho of an AR(1) picture the data hold n (1 - rho)/(1 + rho)
    independent points, so the stderr grows by sqrt((1 + rho)/(1 - rho)).

    Parameters
    ----------
    residual : array_like, shape (n,)
        The residuals at the solution, in the order of the data.
    significance : float, optional
        Only rho above ``significance``/sqrt(n) counts, so white noise keeps
        factor 1 (2.0: about two standard errors of rho for white noise).

    Returns
    -------
    (float, float)
        The factor (>= 1) to multiply stderrs by, and the lag-1 autocorrelation rho
        (capped at 0.99 in the factor).  (1.0, 0.0) for fewer than 4 residuals or
        all-equal ones.

    Examples
    --------
    >>> import numpy as np
    >>> factor, rho = autocorrelation_inflation(np.sin(np.linspace(0.0, 3.0, 50)))
    >>> factor > 3.0, rho > 0.9
    (True, True)
    >>> autocorrelation_inflation([1.0, -1.0, 1.0, -1.0, 1.0, -1.0])[0]
    1.0
    """
    r = np.asarray(residual, float)
    r = r - r.mean() if len(r) else r
    norm = float(r @ r)
    if len(r) < 4 or norm == 0.0:
        return 1.0, 0.0
    rho = float(r[1:] @ r[:-1]) / norm
    if rho <= significance / np.sqrt(len(r)):
        return 1.0, rho
    rho = min(rho, 0.99)
    return float(np.sqrt((1.0 + rho) / (1.0 - rho))), rho


def correlations(covariance):
    """The correlation matrix of a covariance, clipped to [-1, 1] (0 where undefined).

    Parameters
    ----------
    covariance : array_like, shape (m, m)
        A covariance matrix (any units).

    Returns
    -------
    numpy.ndarray, shape (m, m)
        cov_ij / (sd_i sd_j); 0 where a standard deviation is zero.

    Examples
    --------
    >>> import numpy as np
    >>> correlations(np.array([[4.0, 1.0], [1.0, 1.0]]))
    array([[1. , 0.5],
           [0.5, 1. ]])
    """
    sd = np.sqrt(np.clip(np.diag(covariance), 0.0, None))
    with np.errstate(divide="ignore", invalid="ignore"):
        corr = covariance / np.outer(sd, sd)
    return np.clip(np.nan_to_num(corr), -1.0, 1.0)


def sandwich_covariance(jacobian, variance, *, correlation=None,
                        rank_tolerance=RANK_TOLERANCE):
    """(J^T J)^-1 J^T V J (J^T J)^-1: the covariance of a fit not weighted by 1/V.

    The weights of such a least-squares fit are not the inverse residual variances V
    (unweighted, or weighted for another reason, such as every log-time decade
    counting alike in the creep fit).  With J the score per residual and V its
    variance it is also the robust covariance of a likelihood fit whose model of the
    scatter may be wrong (the thermal Whittle fit: J = d ln M/d theta, V = Var(S/M)).
    Neighbouring residuals may be correlated (``correlation``, e.g. the overlap of
    Welch segments): V then has the off-diagonal sqrt(V_k V_l) rho_|k-l|.
    (J^T J)^-1 is the inverse of the column-normalised Gram matrix when a bound on its
    condition is at most :data:`DIRECT_INVERSE_CONDITION`, else it comes from the SVD
    of J, which then decides the rank.

    Parameters
    ----------
    jacobian : array_like, shape (n, m)
        d(residual)/d(parameter) at the solution, in the fit's own weighting.
    variance : float or array_like, shape (n,)
        The variance of each residual (one number: the same for all).
    correlation : array_like, optional
        rho_1, rho_2, ...: the correlation of residuals 1, 2, ... places apart (in the
        order of the rows); None or empty for independent residuals.
    rank_tolerance : float
        Relative singular value of the column-normalised J below which J^T J
        counts as singular.

    Returns
    -------
    ndarray, shape (m, m), or None
        The covariance (symmetric); None when J^T J is singular or J is not finite
        (a parameter the data do not determine).

    Examples
    --------
    >>> import numpy as np
    >>> J = np.column_stack([np.ones(4), np.arange(4.0)])
    >>> cov = sandwich_covariance(J, np.full(4, 0.01))
    >>> bool(np.allclose(cov, 0.01 * np.linalg.inv(J.T @ J)))
    True

    Neighbours correlated by 0.5 carry less information than independent ones:

    >>> wider = sandwich_covariance(J, 0.01, correlation=[0.5])
    >>> bool(wider[0, 0] > cov[0, 0])
    True
    """
    J = np.asarray(jacobian, float)
    rho = () if correlation is None else np.asarray(correlation, float).ravel()
    gram = J.T @ J
    # a non-finite element makes its column's norm non-finite (inf or NaN)
    norms = np.sqrt(gram.diagonal())
    if not 0.0 < norms.min() <= norms.max() < math.inf:
        return None
    bread = _direct_inverse(gram, norms, rank_tolerance)
    if bread is None:
        return _svd_sandwich(J, variance, rho, rank_tolerance)
    cov = bread @ _meat(J, variance, rho, gram) @ bread
    return 0.5 * (cov + cov.T)


# Largest bound on the condition number of the column-normalised J^T J for which the
# sandwich takes its inverse directly rather than through the SVD of J: below it the two
# agree to about DIRECT_INVERSE_CONDITION x 1e-16 relative (the thermal fits' Gram
# matrices have conditions of 15-140; some creep fits' reach 8e5 and take the SVD), and a
# rank deficiency (a condition above 1/RANK_TOLERANCE^2 = 1e20) is always far beyond it.
DIRECT_INVERSE_CONDITION = 1e4


def _direct_inverse(gram, norms, rank_tolerance):
    """(J^T J)^-1 by inverting the column-normalised Gram matrix H, or None.

    One small LAPACK call instead of the SVD of the tall J.  The condition of H is
    bounded without an eigen-solver: |H|_2 <= |H|_F <= m for a unit diagonal and
    |H_ij| <= 1, so cond(H) <= m |H^-1|_F.  None (the SVD decides) when H cannot be
    inverted or that bound exceeds DIRECT_INVERSE_CONDITION or 1/rank_tolerance^2.
    """
    scale = np.outer(norms, norms)
    try:
        inverse = np.linalg.inv(gram / scale)
    except np.linalg.LinAlgError:
        return None
    flat = inverse.ravel()
    bound = len(norms) * math.sqrt(float(flat @ flat))
    if bound <= DIRECT_INVERSE_CONDITION and bound * rank_tolerance ** 2 < 1.0:
        return inverse / scale
    return None       # also for a NaN bound


def _svd_sandwich(J, variance, rho, rank_tolerance):
    """The sandwich through the SVD of the column-normalised J (ill-conditioned J^T J:
    the rank test of :data:`RANK_TOLERANCE`, and the inverse as accurate as J allows)."""
    norms = np.linalg.norm(J, axis=0)
    A = J / norms
    s, vt = _singular_values(A)
    if s[-1] <= rank_tolerance * s[0]:
        return None
    bread = (vt.T / s ** 2) @ vt
    cov = bread @ _meat(A, variance, rho) @ bread / np.outer(norms, norms)
    return 0.5 * (cov + cov.T)


def _meat(X, variance, rho, gram=None):
    """X^T V X for residual variances V (one number, or one per row) and the
    correlation rho of neighbouring rows (``gram``: X^T X when the caller has it)."""
    if np.ndim(variance) == 0:       # one variance: it factors out
        return float(variance) * _banded_gram(X, rho, gram)
    variance = np.asarray(variance, float)
    if len(rho):
        return _banded_gram(X * np.sqrt(variance)[:, None], rho)
    return (X * variance[:, None]).T @ X


# rows from which the SVD of a tall matrix goes through its QR: the same singular values
# and right vectors, 1.3x faster at 800 x 5 and 3x at 20,000 x 5 (slower below ~400 rows)
QR_FIRST_ROWS = 500


def _singular_values(A):
    """Singular values and V^T of A (a tall matrix through the R of its QR)."""
    if len(A) >= QR_FIRST_ROWS:
        A = np.linalg.qr(A, mode="r")
    _, s, vt = np.linalg.svd(A, full_matrices=False)
    return s, vt


def _banded_gram(A, rho, gram=None):
    """sum_{k,l} rho_|k-l| a_k a_l^T over the rows a of A, rho_0 = 1 and rho_1, ... given
    (``gram``: A^T A when the caller has it)."""
    total = A.T @ A if gram is None else gram
    for lag, r in enumerate(rho, start=1):
        if lag >= len(A) or r == 0:
            continue
        cross = A[:-lag].T @ A[lag:]
        total = total + r * (cross + cross.T)
    return total
