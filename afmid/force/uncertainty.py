"""The uncertainties of a contact fit beyond the fit's own covariance.

The baseline that ``prepare`` removed adds its level and tilt uncertainty
(:func:`baseline_covariance`); correlated residuals widen the stderr
(:func:`contact_parameters`), held in :class:`~afmid.fitting.parameters.DeferredParameters`
that build the lmfit Parameters only when someone reads them.
"""

from __future__ import annotations

import math
import warnings as _warnings

import numpy as np

from ..fitting import autocorrelation_inflation, stderr_from_covariance
from ..fitting import DeferredParameters

__all__ = ["baseline_covariance", "contact_parameters"]


def baseline_covariance(problem, outcome, baseline, shares_baseline):
    """Covariance the baseline's own uncertainty (level and tilt) adds to the parameters.

    ``prepare`` subtracted a fitted line b(z); its error epsilon(z) shifts every
    deflection coherently, which the fit's stderr (independent noise per point) does
    not see: to first order the parameters move by -J^+ epsilon/sigma_d.  The level
    is taken at the middle of the baseline fit, where it is independent of the tilt
    (covariance C diagonal).  When the fitted points include points of the baseline
    fit (``shares_baseline``: an approach fitted with some free points), their noise
    made epsilon, and the cross terms subtract: with A = [1, z - mid] on the window
    and X the same on the shared points,

        extra = Q C Q^T - Y C Q^T - Q C Y^T,  Q = J^+ A/sigma_d,  Y = J^+_shared X/sigma_d.

    Parameters
    ----------
    problem : afmid.force.problem.Problem
        The fit problem (its Jacobian at the solution).
    outcome : afmid.fitting.LeastSquaresOutcome
        The fit.
    baseline : Baseline
        The line ``prepare`` removed (``offset_stderr``, ``tilt_stderr``, ``z_start``,
        ``z_end``).
    shares_baseline : bool
        Whether the fitted points include points of the baseline fit.

    Returns
    -------
    numpy.ndarray or None
        The extra covariance over the varied parameters (SI), None when the baseline
        has no stderr or the projection is not finite.

    Examples
    --------
    >>> from afmid.force.problem import example_problem, levenberg_marquardt
    >>> problem, specs = example_problem()
    >>> outcome = levenberg_marquardt(problem, specs)
    >>> from types import SimpleNamespace
    >>> line = SimpleNamespace(offset_stderr=1e-11, tilt_stderr=0.0, z_start=-1e-6,
    ...                        z_end=-2e-7)
    >>> extra = baseline_covariance(problem, outcome, line, False)
    >>> extra.shape, bool(extra[1, 1] > 0)
    ((2, 2), True)
    """
    offset_sd = float(getattr(baseline, "offset_stderr", 0.0) or 0.0)
    tilt_sd = float(getattr(baseline, "tilt_stderr", 0.0) or 0.0)
    if not (offset_sd > 0 or tilt_sd > 0):
        return None
    middle = 0.5 * (baseline.z_start + baseline.z_end)
    level_var = max(offset_sd ** 2 - ((baseline.z_start - middle) * tilt_sd) ** 2, 0.0)
    C = np.diag([level_var, tilt_sd ** 2])
    varied = [i for i, s in enumerate(outcome.specs) if s.vary]
    J = problem.jacobian(outcome.values)[:problem.n_points, varied]
    norms = np.sqrt(np.einsum("ij,ij->j", J, J))  # SI columns differ by 1e20: normalise first
    A = J / norms
    design = np.column_stack([np.ones_like(problem.z), problem.z - middle]) / problem.noise
    # J^+ M = (A^T A)^-1 A^T M / norms: the normal equations of a well-posed fit (p x 2
    # products, no SVD of the n x p Jacobian); pinv only when they are ill-conditioned
    inverse, well_posed = _well_posed_inverse(A.T @ A)
    try:
        pseudo = None if well_posed else np.linalg.pinv(A)
        Q = (inverse @ (A.T @ design) if well_posed else pseudo @ design) / norms[:, None]
        extra = Q @ C @ Q.T
        if shares_baseline:
            rows = (problem.z >= baseline.z_start) & (problem.z <= baseline.z_end)
            Y = (inverse @ (A[rows].T @ design[rows]) if well_posed
                 else pseudo[:, rows] @ design[rows]) / norms[:, None]
            extra -= Y @ C @ Q.T + Q @ C @ Y.T
    except np.linalg.LinAlgError:
        return None
    return extra if np.all(np.isfinite(extra)) else None


def _well_posed_inverse(M, limit=1e8):
    """(M^-1 or None, whether cond(M) < ``limit``) of a symmetric positive semi-definite
    matrix; 2 x 2 (the power laws) in closed form, its eigenvalues half +/- root, the
    smaller one as det/larger (no LAPACK SVD and inverse for four numbers)."""
    if M.shape == (2, 2):
        a, b, c = float(M[0, 0]), float(M[0, 1]), float(M[1, 1])
        half = 0.5 * (a + c)
        high = half + math.sqrt(0.25 * (a - c) ** 2 + b * b)
        det = a * c - b * b
        if not (det > 0 and high * high / det < limit):     # also NaN: not well posed
            return None, False
        return np.array([[c, -b], [-b, a]]) / det, True
    try:
        if np.linalg.cond(M) < limit:
            return np.linalg.inv(M), True
    except np.linalg.LinAlgError:
        pass
    return None, False


def contact_parameters(outcome, profile_stderr, baseline_part, derived=()):
    """The parameters of a contact fit, with the fit's and the baseline's uncertainty.

    Values and stderr = fit (or profile) and baseline parts in quadrature, and the
    ``derived`` ones (see :func:`~afmid.fitting.build_parameters`), with the lmfit
    Parameters built only when someone reads them.  The fit's part is widened when its
    residuals are correlated (the model misses the shape of the data: the points then
    count for fewer independent ones).

    Parameters
    ----------
    outcome : afmid.fitting.LeastSquaresOutcome
        The fit.
    profile_stderr : dict or None
        {name: stderr or None} from the lambda profile (Maugis-Dugdale), replacing the
        linearised ones.
    baseline_part : numpy.ndarray or None
        :func:`baseline_covariance`.
    derived : sequence of (name, source, factor)
        Parameters derived by a factor (``youngs_modulus`` from ``E_star``).

    Returns
    -------
    (DeferredParameters, list of str)
        The parameters and the warnings (the fit's, plus any about the stderr).

    Examples
    --------
    >>> from afmid.force.problem import example_problem, levenberg_marquardt
    >>> problem, specs = example_problem()
    >>> outcome = levenberg_marquardt(problem, specs)
    >>> params, warnings = contact_parameters(outcome, None, None,
    ...                                       [("youngs_modulus", "E_star", 0.75)])
    >>> list(params.values), bool(params.stderr["E_star"] > 0)
    (['E_star', 'youngs_modulus', 'contact_point'], True)
    """
    warnings = list(outcome.warnings)
    factor, rho = autocorrelation_inflation(outcome.residual)
    covariance = None if outcome.covariance is None else outcome.covariance * factor ** 2
    if factor > 1.0:
        warnings.append(f"the residuals are correlated (lag-1 autocorrelation {rho:.2f}): the "
                        f"stderr are widened by {factor:.2f} for the fewer independent points")
    if covariance is not None and baseline_part is not None:
        covariance = covariance + baseline_part
    varied = [s.name for s in outcome.specs if s.vary]
    stderr = dict.fromkeys((s.name for s in outcome.specs), None)
    stderr.update(stderr_from_covariance(covariance, varied, warnings=warnings))
    if profile_stderr:
        extra = ({} if baseline_part is None else
                 dict(zip(varied, np.sqrt(np.clip(np.diag(baseline_part), 0.0, None)))))
        for name, value in profile_stderr.items():
            stderr[name] = (None if value is None else
                            float(np.hypot(value * factor, extra.get(name, 0.0)
                                           if name != "lam" else 0.0)))
        missing = [name for name, value in profile_stderr.items() if value is None]
        warnings = [w for w in warnings if "could not be estimated" not in w]
        if missing:
            warnings.append("the uncertainties of " + ", ".join(missing) + " could not be "
                            "estimated even at fixed lam; treat these values as unconstrained")
    return (DeferredParameters.from_specs(outcome.specs, outcome.values, covariance, stderr,
                                          derived), warnings)


def __getattr__(name):
    if name == "LazyParameters":        # public here during issue 17, briefly
        _warnings.warn("afmid.force.uncertainty.LazyParameters is deprecated: use "
                       "afmid.fitting.parameters.DeferredParameters.from_specs",
                       DeprecationWarning, stacklevel=2)
        return DeferredParameters.from_specs    # what LazyParameters(...) made
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
