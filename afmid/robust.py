"""Robust statistics shared by afmid's jobs: medians, noise scales and robust lines.

Numbers a few bad points must not move: the noise level of a signal (from the median
absolute deviation, or from point-to-point differences when the signal trends), a
starting line that ignores outliers (Theil-Sen on an even subsample) and the line
itself as a Huber M-estimate with its asymptotic standard errors::

    sigma  = 1.4826 median |r - median r|               (Gaussian-consistent)
    line   y = a + b x,  sum psi(r_i) (1, x_i) = 0       (psi: r clipped at k sigma)

Every function works in the unit of its input.  The force preprocessing
(:mod:`afmid.force.baseline`) fits its baselines with :func:`robust_line`, and the
stacked batch fits (:mod:`afmid.force.vectorised`) share its pieces: the Theil-Sen
start, the subsample scale and :class:`RobustLine`.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from functools import lru_cache

import numpy as np

from .fitting import autocorrelation_inflation

__all__ = ["HUBER_K", "MAD_TO_SIGMA", "RobustLine", "median", "robust_std",
           "difference_noise", "theil_sen", "subsample_scale", "robust_line", "line_in_x",
           "finish_line", "bend_statistic"]

HUBER_K = 1.345             # 95 % efficiency on Gaussian noise
MAD_TO_SIGMA = 1.4826       # sigma / median absolute deviation of a Gaussian
_THEIL_SEN_POINTS = 64      # subsample for the starting line: 2,016 pairwise slopes
_SCALE_POINTS = 1024        # subsample for the scale inside the IRLS iterations


def median(values) -> float:
    """The median of a finite 1-D array: ``np.median``'s number without its overhead.

    The robust line takes a dozen medians per baseline, so the generic
    ``np.median`` (axis handling, NaN checks) costs more than the partition itself.

    Parameters
    ----------
    values : numpy.ndarray
        Finite 1-D array, at least one element (NaN gives an arbitrary result).

    Returns
    -------
    float
        The middle value, or the mean of the two middle values for an even length.

    Examples
    --------
    >>> median(np.array([3.0, 1.0, 2.0, 10.0]))
    2.5
    """
    half = len(values) // 2
    if len(values) % 2:
        return float(np.partition(values, half)[half])
    part = np.partition(values, (half - 1, half))
    return float((part[half - 1] + part[half]) / 2)


def robust_std(values) -> float:
    """Noise level from the median absolute deviation, scaled to a Gaussian's std.

    Parameters
    ----------
    values : array_like
        Finite 1-D samples.

    Returns
    -------
    float
        ``1.4826 * median(|values - median(values)|)``: the std for Gaussian samples,
        moved little by up to half of the points being outliers.

    Examples
    --------
    >>> round(robust_std([0.0, 1.0, -1.0, 0.5, -0.5, 100.0]), 4)
    1.1119
    """
    values = np.asarray(values, dtype=float)
    return float(MAD_TO_SIGMA * median(np.abs(values - median(values))))


def difference_noise(values) -> float:
    """Noise of a slowly varying signal from its point-to-point differences.

    Steps and slopes barely move the median of the differences, so this needs no
    model of the signal: ``robust_std(diff(values)) / sqrt(2)``.

    Parameters
    ----------
    values : array_like
        Finite 1-D samples in time (or z) order, at least two.

    Returns
    -------
    float
        The per-sample noise std for white noise on a smooth signal.

    Examples
    --------
    >>> rng = np.random.default_rng(0)
    >>> signal = np.linspace(0.0, 50.0, 20000) + rng.normal(0.0, 1.0, 20000)
    >>> bool(abs(difference_noise(signal) - 1.0) < 0.05)
    True
    """
    return robust_std(np.diff(np.asarray(values, dtype=float))) / np.sqrt(2.0)


@lru_cache(maxsize=64)
def _theil_sen_pairs(n):
    """(pick, i, j): the even subsample of n points and its index pairs (read-only)."""
    pick = np.unique(np.linspace(0, n - 1, min(n, _THEIL_SEN_POINTS)).astype(int))
    i, j = np.triu_indices(len(pick), k=1)
    for array in (pick, i, j):
        array.flags.writeable = False
    return pick, i, j


def theil_sen(x, y):
    """Theil-Sen line: the median of pairwise slopes on an even subsample of 64 points.

    A line that ignores up to 29 % of outliers, used to start the Huber iterations.

    Parameters
    ----------
    x, y : numpy.ndarray
        1-D arrays of one length (at least one point); ``x`` best of order one (the
        callers pass a unit abscissa).

    Returns
    -------
    (float, float)
        ``(intercept, slope)`` of y = intercept + slope x; slope 0 when every x is equal.

    Examples
    --------
    >>> x = np.linspace(-1.0, 1.0, 50)
    >>> y = 2.0 + 3.0 * x
    >>> y[::10] += 50.0          # outliers
    >>> [round(v, 6) for v in theil_sen(x, y)]
    [2.0, 3.0]
    """
    pick, i, j = _theil_sen_pairs(len(x))
    xs, ys = x[pick], y[pick]
    dx = xs[j] - xs[i]
    ok = dx != 0
    slope = median((ys[j] - ys[i])[ok] / dx[ok]) if ok.any() else 0.0
    return median(ys - slope * xs), slope


@dataclass(frozen=True)
class RobustLine:
    """A robust line y = intercept + slope x with its statistics (see :func:`robust_line`).

    Parameters
    ----------
    intercept, slope : float
        The line at x = 0 and its slope.  While the line is iterated they hold the
        coefficients (a, b) in the unit abscissa u = (x - x_mid)/x_half instead
        (:func:`line_in_x` converts).
    sigma : float
        Robust std of the residual.
    intercept_stderr, slope_stderr : float
        Standard errors (NaN for a line fitted with ``statistics=False``).
    residual : numpy.ndarray
        y minus the fitted line (and tail) at every point.
    weights : numpy.ndarray or None
        Final Huber weights (1 inside the clip, k sigma/|r| beyond).
    inflation : float
        Autocorrelation widening applied to the stderr.
    cov : numpy.ndarray or None
        2 x 2 covariance of (a, b) in the unit abscissa u.
    x_mid, x_half : float
        The unit abscissa u = (x - x_mid)/x_half of the fit.
    tail : float
        Coefficient of the extra column, if one was fitted.

    Examples
    --------
    >>> x = np.linspace(0.0, 1.0, 200)
    >>> line = robust_line(x, 1.0 + 2.0 * x + 0.01 * np.sin(40 * x))
    >>> round(float(line.slope), 2), line.value_stderr(0.5) < 5e-3
    (2.0, True)
    """

    intercept: float
    slope: float
    sigma: float
    intercept_stderr: float
    slope_stderr: float
    residual: np.ndarray
    weights: np.ndarray | None = None
    inflation: float = 1.0
    cov: np.ndarray | None = None
    x_mid: float = 0.0
    x_half: float = 1.0
    tail: float = 0.0

    def value_stderr(self, x0) -> float:
        """Stderr of the line's value at ``x0`` (from :attr:`cov`, which must be set).

        Parameters
        ----------
        x0 : float
            Abscissa, in the unit of the fitted x.

        Returns
        -------
        float
            sqrt(g' cov g) with g = (1, (x0 - x_mid)/x_half).

        Examples
        --------
        >>> line = robust_line(np.arange(50.0), np.arange(50.0) % 3)
        >>> line.value_stderr(25.0) > 0
        True
        """
        g = np.array([1.0, (x0 - self.x_mid) / self.x_half])
        return float(np.sqrt(max(g @ self.cov @ g, 0.0)))


def subsample_scale(r) -> float:
    """Robust std of ``r`` from an even subsample of at most 1024 points.

    The Huber iterations only need the scale to set their clip, not to 1 % precision.

    Parameters
    ----------
    r : numpy.ndarray
        Residuals, 1-D.

    Returns
    -------
    float
        :func:`robust_std` of every (len(r) // 1024)-th point when r holds more than
        2048 points, else of all of them.

    Examples
    --------
    >>> subsample_scale(np.array([1.0, -1.0] * 3000))
    1.4826
    """
    if len(r) > 2 * _SCALE_POINTS:
        r = r[:: len(r) // _SCALE_POINTS]
    return robust_std(r)


def robust_line(x, y, *, iterations=30, start=None, tail=None, statistics=True) -> RobustLine:
    """Huber M-estimate of y = a + b x by Newton steps on the Huber equations.

    Starts from a Theil-Sen line (or from ``start``, a line already close, e.g. the fit
    of an overlapping range), so snap-in dips, spikes and the start of a contact branch
    in the fitted range pull it little.  The estimate solves sum psi(r_i) x_i = 0 (psi
    the residual clipped at k sigma); the Newton step on these equations (Hessian from
    the points inside the clip) reaches it in two or three steps where reweighted least
    squares crawls linearly, and after five steps the iterations fall back to
    reweighting, which always converges.  They stop when the line moves by less than
    1 % of its own standard error.  Standard errors are Huber's asymptotic ones,
    sum(psi^2)/(n-p) / mean(psi')^2 (X'X)^-1, inflated for correlated residuals.

    Parameters
    ----------
    x, y : array_like
        1-D arrays of one length, x sorted (its first and last points set the unit
        abscissa).
    iterations : int, optional
        Most Newton / reweighting steps.
    start : (float, float), optional
        ``(intercept, slope)`` in x to start from instead of the Theil-Sen line.
    tail : array_like, optional
        An extra column t(x) fitted with the line, y = a + b x + c t(x) (a long-range
        force before the contact); the line's stderr then include its correlation
        with c, which is returned as :attr:`RobustLine.tail`.
    statistics : bool, optional
        False leaves the stderr out (NaN) for a line that only guides the next step;
        :func:`finish_line` adds them later.

    Returns
    -------
    RobustLine
        Intercept and slope in x, the robust residual std and, with ``statistics``,
        the covariance, stderr, final weights and autocorrelation widening.

    Examples
    --------
    >>> x = np.linspace(0.0, 1e-6, 500)
    >>> y = 2e-9 + 0.01 * x
    >>> y[200] += 1e-7            # a spike
    >>> line = robust_line(x, y)
    >>> bool(abs(line.slope - 0.01) < 1e-9)
    True
    """
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    x_mid, x_half = 0.5 * (x[0] + x[-1]), max(0.5 * abs(x[-1] - x[0]), 1e-300)
    u = (x - x_mid) / x_half                   # O(1) abscissa: well-conditioned sums
    n = len(u)
    if start is None:
        a, b = theil_sen(u, y)
    else:
        b = float(start[1]) * x_half
        a = float(start[0]) + float(start[1]) * x_mid
    # the plain line runs on u alone (2 x 2 steps in closed form); X only with a tail
    X = (None if tail is None else
         np.column_stack([np.ones(n), u, np.asarray(tail, dtype=float)]))
    theta = np.array([a, b] + ([] if tail is None else [0.0]))
    sigma = 0.0
    tolerance = 0.01 / np.sqrt(n)               # of sigma: 1 % of the stderr scale
    r = y - theta[0] - theta[1] * u if X is None else y - X @ theta
    for iteration in range(iterations):
        if iteration < 2:       # the scale settles with the line (an even subsample suffices)
            sigma = subsample_scale(r) or float(np.std(r)) or 1e-300
        new = (_huber_line_step(u, y, r, theta, HUBER_K * sigma, newton=iteration < 5)
               if X is None else
               _huber_step(X, r, theta, HUBER_K * sigma, newton=iteration < 5))
        if new is None:
            break
        converged = float(np.sum(np.abs(new - theta))) < tolerance * sigma
        theta = new
        r = y - theta[0] - theta[1] * u if X is None else y - X @ theta     # at the new line
        if converged and iteration >= 1:
            break
    sigma = robust_std(r) or sigma
    line = line_in_x(RobustLine(float(theta[0]), float(theta[1]), sigma, np.nan, np.nan, r,
                                None, 1.0, None, x_mid, x_half,
                                0.0 if tail is None else float(theta[2])))
    if not statistics:
        return line
    weights = np.minimum(1.0, HUBER_K * sigma / np.maximum(np.abs(r), 1e-300))
    return replace(finish_line(line, x, tail), weights=weights)


def _huber_line_step(u, y, r, theta, clip, newton):
    """:func:`_huber_step` for the plain line y = a + b u, its 2 x 2 systems in closed form
    (the same equations, without building X or calling LAPACK: a few dot products)."""
    size = np.abs(r)
    if newton:
        inside = (size <= clip).astype(float)
        s0 = float(inside.sum())
        if s0 >= 4:
            psi = np.clip(r, -clip, clip)
            iu = inside * u
            s1, s2 = float(iu.sum()), float(iu @ u)
            g0, g1 = float(psi.sum()), float(psi @ u)
            det = s0 * s2 - s1 * s1
            if det != 0.0:
                return theta + np.array([s2 * g0 - s1 * g1, s0 * g1 - s1 * g0]) / det
    w = np.minimum(1.0, clip / np.maximum(size, 1e-300))
    wu = w * u
    s0, s1, s2 = float(w.sum()), float(wu.sum()), float(wu @ u)
    g0, g1 = float(w @ y), float(wu @ y)
    det = s0 * s2 - s1 * s1
    if det == 0.0:
        return None
    return np.array([s2 * g0 - s1 * g1, s0 * g1 - s1 * g0]) / det


def _huber_step(X, r, theta, clip, newton):
    """The next parameters: theta + H^-1 X^T psi(r), H = X^T X over the points inside the
    clip (Newton; ``newton=False`` or too few such points: reweighted least squares,
    weights min(1, clip/|r|)); None when the system is singular."""
    size = np.abs(r)
    if newton:
        inside = (size <= clip).astype(float)
        if inside.sum() >= 2 * X.shape[1]:
            psi = np.clip(r, -clip, clip)
            Xi = X * inside[:, None]
            try:
                return theta + np.linalg.solve(Xi.T @ X, psi @ X)
            except np.linalg.LinAlgError:
                pass
    w = np.minimum(1.0, clip / np.maximum(size, 1e-300))
    Xw = X * w[:, None]
    try:
        return np.linalg.solve(Xw.T @ X, Xw.T @ (r + X @ theta))
    except np.linalg.LinAlgError:
        return None


def line_in_x(line: RobustLine) -> RobustLine:
    """The line with its unit-abscissa coefficients turned into intercept and slope in x.

    Parameters
    ----------
    line : RobustLine
        A line whose ``intercept``/``slope`` hold (a, b) at u = (x - x_mid)/x_half, as
        :func:`robust_line` iterates it (and as the stacked fits build it).

    Returns
    -------
    RobustLine
        The same line with ``intercept`` at x = 0 and ``slope`` per unit x, and the
        stderr in x when its covariance is known.

    Examples
    --------
    >>> raw = RobustLine(1.0, 2.0, 0.1, np.nan, np.nan, np.zeros(3), x_mid=5.0, x_half=5.0)
    >>> line = line_in_x(raw)
    >>> line.intercept, line.slope
    (-1.0, 0.4)
    """
    a, b = line.intercept, line.slope
    # back to x: y = (a - b x_mid/x_half) + (b/x_half) x
    slope = b / line.x_half
    intercept = a - slope * line.x_mid
    if line.cov is None:
        return replace(line, intercept=intercept, slope=slope)
    intercept_stderr, slope_stderr = _stderr_in_x(line, line.cov)
    return replace(line, intercept=intercept, slope=slope, intercept_stderr=intercept_stderr,
                   slope_stderr=slope_stderr)


def _stderr_in_x(line: RobustLine, cov):
    """(intercept stderr, slope stderr) in x from the covariance ``cov`` of (a, b) in u."""
    slope_var = cov[1, 1] / line.x_half ** 2
    # intercept at x = 0 is a - b x_mid/x_half: propagate with the covariance
    g = -line.x_mid / line.x_half
    intercept_var = cov[0, 0] + g * g * cov[1, 1] + 2 * g * cov[0, 1]
    return float(np.sqrt(intercept_var)), float(np.sqrt(slope_var))


def _huber_scale(r, sigma, p) -> float:
    """Huber's asymptotic variance scale sum(psi^2)/(n - p) / mean(psi')^2 of the
    residual ``r`` (psi clipped at k sigma; the share inside the clip at least 0.5)."""
    size = np.abs(r)
    clip = HUBER_K * sigma
    psi = np.minimum(size, clip)            # |psi|: the same squares as psi itself
    inside = max(np.count_nonzero(size <= clip) / len(r), 0.5)
    return float(psi @ psi) / max(len(r) - p, 1) / inside ** 2


def finish_line(line: RobustLine, x, tail=None) -> RobustLine:
    """The statistics of a line fitted with ``statistics=False``, as ``statistics=True`` gives.

    The covariance and stderr are added (for the plain line y = a + b u with
    X'X = [[n, sum u], [sum u, sum u^2]] in closed form).  Intercept and slope stay as
    they are (not taken to u and back), so a baseline built from the line is the same
    number before and after; the final weights are left out (only the van der Waals
    tail test of the force baseline reads them, on a line fitted with its statistics:
    ``robust_line(statistics=True)`` is this line with them).

    Parameters
    ----------
    line : RobustLine
        A line in x from ``robust_line(x, y, statistics=False)`` (or its stacked twin).
    x : array_like
        The abscissae it was fitted on.
    tail : array_like, optional
        The extra column it was fitted with, if any.

    Returns
    -------
    RobustLine
        ``line`` with ``cov``, ``inflation``, ``intercept_stderr`` and ``slope_stderr``.

    Examples
    --------
    >>> x = np.linspace(0.0, 1.0, 100)
    >>> y = 1.0 + x + 0.01 * np.cos(50 * x)
    >>> quick = robust_line(x, y, statistics=False)
    >>> full = finish_line(quick, x)
    >>> bool(np.isnan(quick.slope_stderr)), bool(full.slope_stderr > 0)
    (True, True)
    """
    u = (np.asarray(x, dtype=float) - line.x_mid) / line.x_half
    factor = autocorrelation_inflation(line.residual)[0]
    scale = _huber_scale(line.residual, line.sigma, 2 if tail is None else 3) * factor ** 2
    if tail is None:
        n, s1, s2 = len(u), float(u.sum()), float(u @ u)
        det = n * s2 - s1 * s1
        cov = (np.array([[s2, -s1], [-s1, n]]) * (scale / det) if det != 0.0 else
               np.full((2, 2), np.inf))
    else:
        X = np.column_stack([np.ones(len(u)), u, np.asarray(tail, dtype=float)])
        try:                # the (a, b) block of (X^T X)^-1, infinite where it is singular
            cov = np.linalg.inv(X.T @ X)[:2, :2] * scale
        except np.linalg.LinAlgError:
            cov = np.full((2, 2), np.inf) * scale
    intercept_stderr, slope_stderr = _stderr_in_x(line, cov)
    return replace(line, inflation=float(factor), cov=cov, intercept_stderr=intercept_stderr,
                   slope_stderr=slope_stderr)


def bend_statistic(x, line: RobustLine) -> float:
    """t of the bend of a robust line's residual in the half of its range toward x[-1].

    The Huber-clipped residual is regressed on 1, u, u_-^2, u_-^3, u_-^4 and u_+^2 (u in
    [-1, 1] over the range, u_- = min(u, 0), u_+ = max(u, 0)): a quadratic bend of the
    half nearer the end, and a quartic freedom for the far half.  t is the u_+^2
    coefficient over its stderr, widened for correlated residuals.  The force baseline
    (:mod:`afmid.force.baseline`) tests its range with it: a force before the contact
    bends the near half; a start-of-ramp transient or drift at the far end goes to the
    far columns (with a single u_-^2 a sharp transient leaked into the near column and
    made the range shrink from the wrong end), and the shared line keeps the power of
    the whole range.  A straight line gives |t| < 3 in 99.7 % of white-noise draws.

    Parameters
    ----------
    x : array_like
        The abscissae the line was fitted on, sorted.
    line : RobustLine
        The line, with its residual and robust sigma.

    Returns
    -------
    float
        t (0 when the regression is singular or the residual is zero).

    Examples
    --------
    >>> x = np.linspace(0.0, 1.0, 500)
    >>> noise = 0.01 * np.random.default_rng(1).normal(size=500)
    >>> bent = x + 0.5 * np.maximum(x - 0.5, 0.0) ** 2 + noise
    >>> abs(bend_statistic(x, robust_line(x, bent))) > 3
    True
    """
    x = np.asarray(x, dtype=float)
    X = np.empty((6, len(x)))                  # rows: 1, u, u_-^2, u_-^3, u_-^4, u_+^2
    u = X[1]
    np.subtract(x, 0.5 * (x[0] + x[-1]), out=u)
    u /= max(0.5 * abs(x[-1] - x[0]), 1e-300)
    X[0] = 1.0
    np.minimum(u, 0.0, out=X[3])
    np.multiply(X[3], X[3], out=X[2])
    np.multiply(X[2], X[3], out=X[3])
    np.multiply(X[2], X[2], out=X[4])
    np.maximum(u, 0.0, out=X[5])
    X[5] *= X[5]
    clip = HUBER_K * line.sigma
    psi = np.clip(line.residual, -clip, clip)
    try:
        inverse = np.linalg.inv(X @ X.T)
    except np.linalg.LinAlgError:
        return 0.0
    coef = inverse @ (X @ psi)
    rest = psi - coef @ X
    variance = float(rest @ rest) / max(len(x) - 6, 1) * inverse[-1, -1]
    if not variance > 0:
        return 0.0
    return float(coef[-1] / np.sqrt(variance) / autocorrelation_inflation(rest)[0])
