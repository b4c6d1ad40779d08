"""Force-curve preprocessing: baseline, contact point, sign check, indentation.

Each step is a function on plain arrays that a user can call, check and plot on its
own; :func:`prepare` chains them on a :class:`~afmid.ForceCurve` (physics.md section 2)::

    baseline   d_free(z) = offset + tilt (z - z_start)   fitted on the non-contact part
    deflection d = d_raw - d_free(z)                      (both segments, same baseline)
    indentation delta = (z - z_contact) - d               positive in contact
    force      F = k_c d

Conventions: ``z`` is the piezo extension toward the sample (m, increasing on approach),
the deflection is positive when the sample pushes the tip away.  The array functions
work in whatever unit the deflection is given (m, or V for the InvOLS calibration);
the tip position ``z - d`` used for adhesive contacts needs metres.

The baseline tilt is an optical artefact of the z motion (virtual deflection), so it is
removed from the whole curve, in contact too, and the approach's baseline is applied to
the retract.  Contact point and tilt dominate the error of every later fit, so both come
with an uncertainty: :attr:`Baseline.tilt_stderr` and, for snap-in curves, the bracket
:attr:`ContactEstimate.z_bracket`.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, replace
from functools import lru_cache

import numpy as np

from ..errors import DataError
from ..fitting import autocorrelation_inflation
from ..plotting import get_axes
from ..selection import Candidate, Selection

__all__ = ["Baseline", "ContactEstimate", "PreparedSegment", "fit_baseline",
           "estimate_contact_point", "locate_contact", "check_deflection_sign",
           "check_sweep", "prepare", "prepare_with_companion"]

CONTACT_SIGMAS = 5.0        # a deflection this many noise sigmas off the baseline is real
MIN_CONTACT_POINTS = 10
BASELINE_FRACTION = 0.9     # part of the non-contact span the final baseline fit uses
HUBER_K = 1.345             # 95 % efficiency on Gaussian noise
_MAD_TO_SIGMA = 1.4826
_THEIL_SEN_POINTS = 64      # subsample for the starting line: 2,016 pairwise slopes
_SCALE_POINTS = 1024        # subsample for the scale inside the IRLS iterations
_ROUGH_POINTS = 2048        # subsample for the rough line that finds the contact (long sweeps)
# The free region of the baseline (see _BaselineFit.final): the default range is shrunk
# from the contact end, by these shares of its z span, while the line's residual bends
# by TREND_SIGMAS or more of its (correlation-widened) stderr.
TREND_SIGMAS = 3.0
REGION_SHARES = (1.0, 0.8, 0.64, 0.5, 0.4, 0.32, 0.25)
MIN_REGION_POINTS = 40


# --------------------------------------------------------------------------- statistics

def _median(values) -> float:
    """np.median of a finite 1-D array, the same number without its generic overhead
    (the robust line takes a dozen medians per baseline)."""
    half = len(values) // 2
    if len(values) % 2:
        return float(np.partition(values, half)[half])
    part = np.partition(values, (half - 1, half))
    return float((part[half - 1] + part[half]) / 2)


def robust_std(values) -> float:
    """Noise level from the median absolute deviation (Gaussian-consistent)."""
    values = np.asarray(values, dtype=float)
    return float(_MAD_TO_SIGMA * _median(np.abs(values - _median(values))))


def difference_noise(values) -> float:
    """Noise of a slowly varying signal from its point-to-point differences.

    Steps and slopes barely move the median of |diff|, so this needs no baseline model.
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


def _theil_sen(x, y):
    """Median of pairwise slopes on an even subsample: a line that ignores 29 % outliers."""
    pick, i, j = _theil_sen_pairs(len(x))
    xs, ys = x[pick], y[pick]
    dx = xs[j] - xs[i]
    ok = dx != 0
    slope = _median((ys[j] - ys[i])[ok] / dx[ok]) if ok.any() else 0.0
    return _median(ys - slope * xs), slope


@dataclass(frozen=True)
class _Line:
    intercept: float        # at x = 0
    slope: float
    sigma: float            # robust residual std
    intercept_stderr: float
    slope_stderr: float
    residual: np.ndarray
    weights: np.ndarray | None = None   # final Huber weights (1 inside, k sigma/|r| beyond)
    inflation: float = 1.0              # autocorrelation widening of the stderr
    cov: np.ndarray | None = None       # covariance of (a, b) in the unit abscissa u
    x_mid: float = 0.0                  # u = (x - x_mid)/x_half
    x_half: float = 1.0
    tail: float = 0.0                   # coefficient of the extra column, if any

    def value_stderr(self, x0) -> float:
        """Stderr of the line's value at x0."""
        g = np.array([1.0, (x0 - self.x_mid) / self.x_half])
        return float(np.sqrt(max(g @ self.cov @ g, 0.0)))


def _subsample_scale(r) -> float:
    """Robust std of ``r`` from an even subsample of at most _SCALE_POINTS points: the IRLS
    only needs the scale to set its Huber threshold, not to 1 % precision."""
    if len(r) > 2 * _SCALE_POINTS:
        r = r[:: len(r) // _SCALE_POINTS]
    return robust_std(r)


def robust_line(x, y, *, iterations=30, start=None, tail=None, statistics=True) -> _Line:
    """Huber M-estimate of y = a + b x by Newton steps on the Huber equations.

    Starts from a Theil-Sen line (or from ``start`` = (intercept, slope), a line already
    close, e.g. the fit of an overlapping range), so snap-in dips, spikes and the start
    of a contact branch in the fitted range pull it little.  The estimate solves
    sum psi(r_i) x_i = 0 (psi the residual clipped at k sigma); the Newton step on
    these equations (Hessian from the points inside the clip) reaches it in two or
    three steps where reweighted least squares crawls linearly, and after five steps
    the iterations fall back to reweighting, which always converges.  They stop when
    the line moves by less than 1 % of its own standard error.  ``tail``: an extra
    column t(x) fitted with the line, y = a + b x + c t(x) (a long-range force before
    the contact); the line's stderr then include its correlation with c.  Standard
    errors are Huber's asymptotic ones, sum(psi^2)/(n-p) / mean(psi')^2 (X'X)^-1,
    inflated for correlated residuals; ``statistics=False`` leaves them out (NaN) for
    a line that only guides the next step (see :func:`_with_statistics`).
    """
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    x_mid, x_half = 0.5 * (x[0] + x[-1]), max(0.5 * abs(x[-1] - x[0]), 1e-300)
    u = (x - x_mid) / x_half                   # O(1) abscissa: well-conditioned sums
    n = len(u)
    if start is None:
        a, b = _theil_sen(u, y)
    else:
        b = float(start[1]) * x_half
        a = float(start[0]) + float(start[1]) * x_mid
    # the plain line runs on u alone (2 x 2 steps in closed form); X only with a tail
    X = (None if tail is None else
         np.column_stack([np.ones(n), u, np.asarray(tail, dtype=float)]))
    theta = np.array([a, b] + ([] if tail is None else [0.0]))

    def residual(theta):
        return y - theta[0] - theta[1] * u if X is None else y - X @ theta

    sigma = 0.0
    tolerance = 0.01 / np.sqrt(n)               # of sigma: 1 % of the stderr scale
    for iteration in range(iterations):
        r = residual(theta)
        if iteration < 2:       # the scale settles with the line (an even subsample suffices)
            sigma = _subsample_scale(r) or float(np.std(r)) or 1e-300
        new = (_huber_line_step(u, y, r, theta, HUBER_K * sigma, newton=iteration < 5)
               if X is None else
               _huber_step(X, r, theta, HUBER_K * sigma, newton=iteration < 5))
        if new is None:
            break
        converged = float(np.sum(np.abs(new - theta))) < tolerance * sigma
        theta = new
        if converged and iteration >= 1:
            break
    r = residual(theta)
    sigma = robust_std(r) or sigma
    line = _Line(float(theta[0]), float(theta[1]), sigma, np.nan, np.nan, r, None, 1.0, None,
                 x_mid, x_half, 0.0 if tail is None else float(theta[2]))
    if not statistics:
        return _in_x(line)
    return _with_statistics(line, np.column_stack([np.ones(n), u]) if X is None else X)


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


def _in_x(line: _Line) -> _Line:
    """The line's unit-abscissa coefficients (a, b at u = 0) turned into intercept (at
    x = 0) and slope, with the stderr when its covariance is known."""
    a, b = line.intercept, line.slope
    # back to x: y = (a - b x_mid/x_half) + (b/x_half) x
    slope = b / line.x_half
    intercept = a - slope * line.x_mid
    if line.cov is None:
        return replace(line, intercept=intercept, slope=slope)
    intercept_stderr, slope_stderr = _stderr_in_x(line, line.cov)
    return replace(line, intercept=intercept, slope=slope, intercept_stderr=intercept_stderr,
                   slope_stderr=slope_stderr)


def _stderr_in_x(line: _Line, cov):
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


def _line_block_of_inverse(X) -> np.ndarray:
    """The (a, b) block of (X^T X)^-1, infinite where X^T X is singular."""
    try:
        return np.linalg.inv(X.T @ X)[:2, :2]
    except np.linalg.LinAlgError:
        return np.full((2, 2), np.inf)


def _with_statistics(line: _Line, X) -> _Line:
    """A line in unit-abscissa coefficients (as :func:`robust_line` iterates it) with
    Huber's asymptotic covariance, final weights and autocorrelation widening, in x."""
    r, sigma = line.residual, line.sigma
    weights = np.minimum(1.0, HUBER_K * sigma / np.maximum(np.abs(r), 1e-300))
    factor = autocorrelation_inflation(r)[0]
    scale2 = _huber_scale(r, sigma, X.shape[1])
    cov = _line_block_of_inverse(X) * scale2 * factor ** 2
    return _in_x(replace(line, weights=weights, inflation=float(factor), cov=cov))


def _finish(line: _Line, x, tail=None) -> _Line:
    """The statistics of a line fitted with ``statistics=False`` on (x, its y), as
    :func:`_with_statistics` gives them: the covariance and stderr (for the plain line
    y = a + b u with X^T X = [[n, sum u], [sum u, sum u^2]] in closed form).  Intercept
    and slope stay as they are (not taken to u and back), so the Baseline of the line
    is the same number before and after; the final weights are left out (only the van
    der Waals tail test reads them, on a line fitted with its statistics)."""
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
        cov = _line_block_of_inverse(X) * scale
    intercept_stderr, slope_stderr = _stderr_in_x(line, cov)
    return replace(line, inflation=float(factor), cov=cov, intercept_stderr=intercept_stderr,
                   slope_stderr=slope_stderr)


# --------------------------------------------------------------------------- baseline

@dataclass(frozen=True)
class Baseline:
    """The free-cantilever line fitted on the non-contact part of a sweep.

    ``offset`` is the baseline deflection at ``z = z_start`` (the first fitted z, not
    z = 0, which is arbitrary on real instruments), ``tilt`` its slope (deflection per
    unit z, dimensionless in m/m), ``z_start``/``z_end`` the fitted z range, ``noise`` the
    robust std of the residual, ``n_points`` the number fitted.  Units follow the
    deflection it was fitted to (m, or V inside the InvOLS calibration).
    ``offset_stderr``/``tilt_stderr`` are the fit's standard errors: the tilt error
    enters every slope measured in contact (InvOLS, contact stiffness).  ``tail``: on an
    adhesive approach, the van der Waals attraction fitted with the line (its
    deflection at ``z_end``; a real force, so :meth:`evaluate` leaves it out).
    ``selection``: how the fitted range was chosen (a :class:`~afmid.selection.Selection`
    over the candidate ranges, see :func:`fit_baseline`; None for a range given by the
    caller); ``trimmed`` is True when the default range was shortened because its near
    end bends (a force before the contact), and ``untrimmed`` is then the line of the
    default range, against which the contact point is located (a smooth pre-contact
    force is not the contact: measured against the free baseline, it would cross the
    contact threshold hundreds of nanometres early).
    """

    offset: float
    tilt: float
    z_start: float
    z_end: float
    noise: float
    n_points: int
    offset_stderr: float = 0.0
    tilt_stderr: float = 0.0
    tail: float = 0.0
    selection: Selection | None = None
    trimmed: bool = False
    untrimmed: "Baseline | None" = None

    def evaluate(self, z) -> np.ndarray:
        """Baseline deflection at ``z``: offset + tilt (z - z_start)."""
        return self.offset + self.tilt * (np.asarray(z, dtype=float) - self.z_start)

    def to_dict(self) -> dict:
        out = {k: (int(v) if k == "n_points" else float(v)) for k, v in asdict(self).items()
               if k not in ("selection", "trimmed", "untrimmed")}
        out["trimmed"] = bool(self.trimmed)
        out["selection"] = None if self.selection is None else self.selection.to_dict()
        if self.untrimmed is not None:
            out["untrimmed"] = {"offset": float(self.untrimmed.offset),
                                "tilt": float(self.untrimmed.tilt),
                                "z_end": float(self.untrimmed.z_end)}
        return out


def fit_baseline(z, deflection, *, contact_index=None, fraction=None, source=None) -> Baseline:
    """Robust baseline (offset and tilt) of an approach sweep from its non-contact part.

    ``z`` increases toward the sample and the sweep ends in contact.  The line is a
    Huber M-estimate (Theil-Sen start), so noise spikes, slow drift residue and a van der
    Waals snap-in dip near contact pull it little.  It is fitted on the first
    ``fraction`` (default 0.9) of the z span between the start and the contact point
    (``contact_index``), leaving the rest as a margin for long-range forces before contact.

    Without ``contact_index`` the contact is found here: a first line on the first half
    of the span before a rough contact estimate (the last point within 20 % of the
    excursion from the start level), then the contact index of the corrected curve
    (threshold crossing or snap-in, :func:`locate_contact`), then the final fit; twice,
    so the fitted range settles.
    """
    return _baseline_and_contact(z, deflection, contact_index=contact_index,
                                 fraction=fraction, source=source)[0]


def _baseline_and_contact(z, deflection, *, contact_index=None, fraction=None, source=None,
                          refine=False):
    """(Baseline, ContactEstimate or None): the baseline iterations of :func:`fit_baseline`,
    with the refined contact point of the final corrected curve when ``refine``."""
    z, d = _arrays(z, deflection, source)
    select = fraction is None           # a range the caller gives is taken as it is
    fraction = BASELINE_FRACTION if fraction is None else float(fraction)
    if not 0.0 < fraction <= 1.0:
        raise DataError(f"fraction must lie in (0, 1], got {fraction}", source=source)
    if contact_index is not None:
        return _baseline_before(z, d, int(contact_index), fraction, source,
                                select_region=select), None
    # a rough line (no statistics: it only finds the contact), then the final range,
    # refitted only if the contact moved the range by more than 2 % of its points
    fit = _BaselineFit(z, d, _rough_contact_index(z, d), 0.5, source, rough=True)
    fitted = None                   # (contact index, snap-in surface) of the current fit
    for _ in range(2):
        corrected = d - fit.baseline.evaluate(z)
        contact = locate_contact(z, corrected, noise=fit.baseline.noise, source=source,
                                 refine=False)
        moved = fitted is None or (contact.index != fitted[0]
                                   and not fit.covers(contact.index, _surface(contact)))
        if moved:
            # warm start: the previous line is close, the Newton steps need one or two
            fit = _BaselineFit(z, d, contact.index, fraction, source, start=fit.baseline,
                               surface=_surface(contact))
            fitted = (contact.index, _surface(contact))
    baseline = fit.final(select_region=select)
    if not refine:
        return baseline, None
    return baseline, _final_contact(z, d, baseline, None if moved else (corrected, contact),
                                    source)


def _final_contact(z, d, baseline, last, source) -> ContactEstimate:
    """The refined contact of the curve corrected by the final ``baseline``; ``last`` =
    (corrected, estimate) when the last pass located it on that very line
    (:meth:`_BaselineFit.final` keeps the line's numbers), else None."""
    if last is not None:        # located on the default range's line, as a trimmed one wants
        return _refined(z, last[0], last[1])
    local = baseline.untrimmed or baseline
    return locate_contact(z, d - local.evaluate(z), noise=local.noise, source=source)


def _surface(contact):
    """(Z0, index where the tip landed) of a snap-in contact, else None."""
    if contact.kind != "snap-in":
        return None
    return float(contact.z), int(contact.index)


def _arrays(z, deflection, source):
    z, d = np.asarray(z, dtype=float), np.asarray(deflection, dtype=float)
    if z.shape != d.shape or z.ndim != 1:
        raise DataError(f"z and deflection must be 1-D arrays of one length, got {z.shape} "
                        f"and {d.shape}", source=source)
    if len(z) < 2 * MIN_CONTACT_POINTS:
        raise DataError(f"only {len(z)} points: too few for a baseline and a contact branch",
                        source=source)
    return z, d


def _rough_contact_index(z, d) -> int:
    """Last point before the deepest one still within 20 % of the excursion from the start level."""
    start_level = _median(d[: max(len(d) // 10, 5)])
    deepest = int(np.argmax(z))
    excursion = _median(d[max(deepest - max(len(d) // 100, 3), 0): deepest + 1]) - start_level
    near = np.flatnonzero(np.abs(d[: deepest + 1] - start_level) < 0.2 * abs(excursion))
    return int(near[-1]) if near.size else deepest


def _baseline_before(z, d, contact_index, fraction, source, *, start=None,
                     surface=None, select_region=True) -> Baseline:
    """Robust line on the first ``fraction`` of the z span before ``contact_index``.

    ``surface`` = (Z0, landing index): the contact of an approach with a snap-in.  The
    deflection just before the jump says how strong the van der Waals attraction is, and
    when its 1/s^2 tail would tilt the line by more than a quarter of its stderr
    (:func:`_tail_column`; two of them on a typical DMT curve, +0.2-0.5 % on E*) the
    line is fitted together with a tail c/(Z0 - z)^2: too long-ranged to leave out.  The
    tail is a real force and stays in the corrected deflection.  ``start``: a Baseline
    close to the answer (warm start of the fit).
    """
    return _BaselineFit(z, d, contact_index, fraction, source, start=start,
                        surface=surface).final(select_region=select_region)


def _rough_stride(n_fit) -> int:
    """Stride of the even subsample (at most 2 _ROUGH_POINTS points) that the rough line
    is fitted on: it only finds the contact, its line and noise are good to a few
    percent of the noise there, and the final line is fitted on every point."""
    return max(n_fit // _ROUGH_POINTS, 1)


def _fit_length(z, contact_index, fraction):
    """(clipped contact index, number of points in the first ``fraction`` of the span)."""
    contact_index = int(np.clip(contact_index, 1, len(z) - 1))
    z_stop = z[0] + fraction * (z[contact_index] - z[0])
    return contact_index, int(np.searchsorted(z[:contact_index], z_stop, side="right"))


class _BaselineFit:
    """The line of :func:`_baseline_before`, its statistics left for :meth:`final`: the
    baseline iterations fit two or three ranges, and only the last one's stderr count."""

    def __init__(self, z, d, contact_index, fraction, source, *, start=None, surface=None,
                 rough=False):
        self.z, self.d, self.fraction, self.surface = z, d, fraction, surface
        contact_index, n_fit = _fit_length(z, contact_index, fraction)
        if n_fit < MIN_CONTACT_POINTS:
            raise DataError(f"only {n_fit} points before the contact point at z = "
                            f"{z[contact_index]:.4g} m: too few for a baseline (the sweep "
                            "starts in contact or too close to it)", source=source)
        guess = None if start is None else (start.offset - start.tilt * start.z_start,
                                            start.tilt)
        # ``rough``: a line that only finds the contact (never final), on an even subsample
        step = _rough_stride(n_fit) if rough else 1
        zf, df = z[:n_fit:step], d[:n_fit:step]
        snap = surface is not None and 1 <= surface[1] < len(z)
        line = robust_line(zf, df, start=guess, statistics=snap)   # the tail test needs them
        tail = None
        if snap:
            before = surface[1] - 1         # the last point before the jump
            pulled = -(d[before] - line.intercept - line.slope * z[before])
            tail = _tail_column(zf, line, surface[0], 2.0 * pulled)
        if tail is not None:
            line = robust_line(zf, df, start=(line.intercept, line.slope), tail=tail,
                               statistics=False)
        self.n_fit, self.line, self.tail = n_fit, line, tail
        self.baseline = self._baseline(line)

    @classmethod
    def from_line(cls, z, d, fraction, n_fit, line) -> "_BaselineFit":
        """The fit of a plain line (no snap-in surface, no tail) already made elsewhere:
        ``line`` as ``robust_line(z[:n_fit], d[:n_fit], statistics=False)`` returns it
        (afmid.force.vectorised fits many at once)."""
        self = cls.__new__(cls)
        self.z, self.d, self.fraction, self.surface = z, d, fraction, None
        self.n_fit, self.line, self.tail = n_fit, line, None
        self.baseline = self._baseline(line)
        return self

    def covers(self, contact_index, surface) -> bool:
        """Whether a fit for ``contact_index`` would take the same snap-in surface and a
        range within 2 % of this one's points: adding or leaving out a share f of the
        points at the end of a line fit moves its slope by about sqrt(3 f) of its stderr
        at random (0.25 here), and the range itself is only a rule (``fraction``)."""
        n_fit = _fit_length(self.z, contact_index, self.fraction)[1]
        return surface == self.surface and abs(n_fit - self.n_fit) <= 0.02 * self.n_fit

    def final(self, select_region=True) -> Baseline:
        """The Baseline with the stderr of its offset and tilt.

        ``select_region``: fit it only where the approach is free (the rule below);
        False keeps the range of this fit (offset, tilt and noise those of
        :attr:`baseline`, to the last bit).

        The rule.  A pre-contact force (electrostatic double layer, hydrodynamic drag,
        van der Waals without a snap-in) bends the deflection in the last part of the
        approach; a line through it takes the bend as tilt, and the tilt, removed from
        the whole curve, takes nanometres off the contact branch (a real 4 x 4 map:
        two short approaches 4-13 times the tilt of the others, 2 nm at the contact).
        A free lever's deflection is a straight line in z, so the range is accepted
        while the bend of the line's residual in the half of the range nearer the
        contact (a quadratic coefficient there, the far half free to bend on its own,
        Huber-clipped, stderr widened for correlated residuals:
        :func:`_bend_statistic`) stays
        within TREND_SIGMAS (3) stderr; else the range is shortened
        from the contact end to the next of REGION_SHARES (80 %, 64 %, ... 25 % of its
        z span, at least MIN_REGION_POINTS points) and tested again.  The first range
        that passes is taken; when none does, the shortest (the farthest from the
        contact, so the least of the force) with a warning in the selection's reason.
        A fit with the van der Waals tail column (a snap-in) models its pre-contact
        force already and keeps its range.  On white noise the rule keeps the default
        range in 99.7 % of curves (|t| < 3).
        """
        line = self.line
        if line.cov is None:
            line = _finish(line, self.z[:self.n_fit], self.tail)
        if not select_region or self.tail is not None:
            return self._baseline(line)
        return self._free_region(line)

    def _free_region(self, line) -> Baseline:
        """The Baseline of the first range of REGION_SHARES whose line does not bend."""
        z, d = self.z, self.d
        span = z[self.n_fit - 1] - z[0]
        candidates, chosen = [], None
        n_fit, current = self.n_fit, line
        for share in REGION_SHARES:
            if share < 1.0:
                n_fit = int(np.searchsorted(z[:self.n_fit], z[0] + share * span,
                                            side="right"))
                if n_fit < MIN_REGION_POINTS:
                    break
                current = robust_line(z[:n_fit], d[:n_fit], start=(line.intercept, line.slope),
                                      statistics=False)
                current = _finish(current, z[:n_fit])
            bend = _bend_statistic(z[:n_fit], current)
            fit = (n_fit, current, share, bend)
            candidates.append(fit)
            if abs(bend) < TREND_SIGMAS:
                chosen = fit
                break
        reason = ""
        if chosen is None:
            chosen = candidates[-1]
            reason = (f"every range bends beyond {TREND_SIGMAS:g} stderr: the deflection "
                      "trends over the whole free approach, so the tilt may still hold part "
                      "of a pre-contact force (a longer approach would separate them)")
        n_fit, current, share, bend = chosen
        if not reason:
            reason = ("the default range is straight within the noise" if share == 1.0 else
                      f"the longer ranges bend toward the contact (|t| >= {TREND_SIGMAS:g}): "
                      "a pre-contact force; the baseline stops "
                      f"{(z[self.n_fit - 1] - z[n_fit - 1]) * 1e9:.4g} nm earlier")
        names = [_region_name(s, z[0], z[n - 1]) for n, _, s, _ in candidates]
        selection = Selection(
            "baseline region", names[candidates.index(chosen)],
            f"largest of the ranges {', '.join(f'{s:.0%}' for s in REGION_SHARES)} of the "
            f"free approach whose line residual does not bend at its contact end "
            f"(|t| < {TREND_SIGMAS:g}: quadratic on the near half, stderr widened for "
            "correlation)", reason,
            tuple(Candidate(name, abs(t), abs(t) < TREND_SIGMAS, f"t = {t:+.2f}")
                  for name, (_, _, _, t) in zip(names, candidates)))
        untrimmed = self._baseline(line) if share < 1.0 else None
        self.n_fit, self.line = n_fit, current
        return replace(self._baseline(current), selection=selection, trimmed=share < 1.0,
                       untrimmed=untrimmed)

    def _baseline(self, line) -> Baseline:
        z_start = float(self.z[0])
        stderr = line.cov is not None
        return Baseline(offset=float(line.intercept + line.slope * z_start),
                        tilt=float(line.slope), z_start=z_start,
                        z_end=float(self.z[self.n_fit - 1]), noise=float(line.sigma),
                        n_points=self.n_fit,
                        offset_stderr=line.value_stderr(z_start) if stderr else 0.0,
                        tilt_stderr=float(line.slope_stderr) if stderr else 0.0,
                        tail=float(line.tail))


def _region_name(share, z_start, z_end) -> str:
    return f"{share:.0%} of the default range ({(z_end - z_start) * 1e9:.4g} nm)"


def _bend_statistic(x, line: _Line) -> float:
    """t of the bend of ``line``'s residual in the contact half of its range (x, its y).

    The Huber-clipped residual is regressed on 1, u, u_-^2, u_-^3, u_-^4 and u_+^2 (u in
    [-1, 1] over the range, u_- = min(u, 0), u_+ = max(u, 0)): a quadratic bend of the
    half nearer the contact, and a quartic freedom for the far half.  t is the u_+^2
    coefficient over its stderr, widened for correlated residuals.  A force before the
    contact bends the near half; a start-of-ramp transient or drift at the far end goes
    to the far columns (with a single u_-^2 a sharp transient leaked into the near
    column and made the range shrink from the wrong end), and the shared line keeps the
    power of the whole range.  A straight line gives |t| < 3 in 99.7 % of white-noise
    draws.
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


def _tail_column(x, line: _Line, surface_z, jump):
    """The tail column (1 at the end of the fit, ~1/s^2 before) when the van der Waals
    attraction that made the tip jump would bias the plain line, else None.

    A sphere-plane attraction F = H R/(6 s^2) pulls the tip in where its gradient
    reaches k_c, at the separation s_j = ``jump``, where the lever is pulled by
    F/k_c = s_j/2 (so s_j is twice the deflection before the jump); before contact the
    lever then reads t(s) = s_j^3/(2 s^2).  That tail, fitted by the plain line with
    its weights, moves the tilt by b_t; the column is returned when |b_t| exceeds a
    quarter of the tilt stderr (fitting it costs 20-50 % of that stderr).  A surface
    farther than half the fitted span (a jump in volts, not metres) never qualifies.
    """
    gap = surface_z - x
    span = x[-1] - x[0]
    if not (jump > 0 and gap[-1] > 0 and gap[-1] < 0.5 * span
            and len(x) >= 4 * MIN_CONTACT_POINTS):
        return None
    column = (gap[-1] / gap) ** 2
    predicted = 0.5 * jump ** 3 / gap[-1] ** 2 * column
    w = line.weights if line.weights is not None else np.ones(len(x))
    u = (x - line.x_mid) / line.x_half
    sw, swu, swuu = w.sum(), w @ u, w @ (u * u)
    swt, swut = w @ predicted, w @ (u * predicted)
    det = sw * swuu - swu * swu
    tilt_shift = (sw * swut - swu * swt) / det / line.x_half
    return column if abs(tilt_shift) > 0.25 * line.slope_stderr else None


# --------------------------------------------------------------------------- contact point

@dataclass(frozen=True)
class ContactEstimate:
    """Model-free contact point of an approach sweep (see :func:`locate_contact`).

    ``index``: first point in contact; ``z``: the contact point Z0 (m, where the
    indentation is zero); ``kind``: 'smooth' (the branch rises from the baseline),
    'snap-in' (the tip jumped onto the sample) or 'dip' (a continuous attractive dip,
    stiff lever); ``z_bracket``: an interval that holds Z0 model-free (for a snap-in the
    tip positions just before and after the jump); ``threshold_index``: first point of
    the final run above the noise threshold; ``exponent``: power of the local fit
    d ~ (z - Z0)^p of a smooth branch (1 hard, 1.5 sphere, 2 cone), else None.
    """

    index: int
    z: float
    kind: str
    z_bracket: tuple
    threshold_index: int
    threshold: float
    noise: float
    exponent: float | None = None

    def to_dict(self) -> dict:
        out = asdict(self)
        out["z_bracket"] = [float(v) for v in self.z_bracket]
        return out


def estimate_contact_point(z, deflection_corrected, *, noise=None, source=None) -> int:
    """Index of the first point in contact of an approach sweep (baseline removed).

    The rule, model-free (details in :func:`locate_contact`, which also returns Z0):

    1. the contact branch is the final run of points more than 5 noise sigmas above the
       baseline that ends at the deepest push; its first point is the threshold crossing;
    2. a smooth branch (no adhesion) rises from the baseline before it crosses the
       threshold: the contact is where a local power-law fit d = A (z - Z0)^p of the
       branch's foot (p free in 1..2.5, baseline points included) meets the baseline;
    3. an adhesive curve dips below the baseline first.  The tip touches the sample at
       the bottom of the jump (snap-in), not at the minimum of the dip: after the jump a
       JKR-like contact can keep losing force while Z grows.  The contact is the landing
       point, and Z0 is the tip position there, z - d (the indentation is zero when the
       tip reaches the undeformed surface, and the landing is exactly there for DMT-like
       contacts; for JKR-like ones it lies a jump-in indentation deeper, which only a
       contact-model fit can resolve).  A dip without a jump (a lever stiffer than the
       attraction gradient) touches at its minimum.
    """
    return locate_contact(z, deflection_corrected, noise=noise, source=source).index


def locate_contact(z, deflection_corrected, *, noise=None, source=None,
                   refine=True) -> ContactEstimate:
    """Contact point of an approach sweep: index, Z0 and how it was found.

    ``deflection_corrected`` has its baseline removed; ``noise`` is its std (from the
    baseline fit; else from point-to-point differences).  ``refine=False`` skips the
    power-law fit of a smooth branch (the index is then the threshold crossing).
    Raises DataError when the curve never leaves the baseline or starts in contact.
    """
    z, d = _arrays(z, deflection_corrected, source)
    sigma = float(noise) if noise else difference_noise(d)
    sigma = max(sigma, 1e-15 * max(float(np.max(np.abs(d))), 1e-300))
    threshold = CONTACT_SIGMAS * sigma
    deepest = int(np.argmax(d))
    # 6.5 sigma: white noise on a few thousand points peaks near 4 sigma, and short QI
    # curves (300 points, 4 nm of deflection) peak at 7-9 sigma
    if d[deepest] < 1.3 * threshold:
        raise DataError(f"no contact found: the curve never leaves the baseline (its highest "
                        f"point is {d[deepest] / sigma:.1f} noise sigmas above it)", source=source)
    low = np.flatnonzero(d[: deepest + 1] <= threshold)
    rise = int(low[-1]) + 1 if low.size else 0
    if rise < MIN_CONTACT_POINTS:
        raise DataError("the sweep starts in contact: no baseline before the contact branch",
                        source=source)
    attached = _adhesive_touch(z, d, rise, threshold)
    if attached is not None:
        index, contact_z, kind, bracket = attached
        return ContactEstimate(index=index, z=contact_z, kind=kind, z_bracket=bracket,
                               threshold_index=rise, threshold=threshold, noise=sigma)
    if not refine:
        return ContactEstimate(index=rise, z=float(z[rise]), kind="smooth",
                               z_bracket=(float(z[0]), float(z[rise])), threshold_index=rise,
                               threshold=threshold, noise=sigma)
    return _smooth_contact(z, d, rise, deepest, threshold, sigma)


def _refined(z, d, estimate: ContactEstimate) -> ContactEstimate:
    """``locate_contact(z, d, noise=..., refine=True)`` from the ``refine=False`` estimate
    on the same (z, d) and noise: the threshold crossing and the adhesive test are
    known, only the power-law foot of a smooth branch is left to fit."""
    if estimate.kind != "smooth":
        return estimate
    return _smooth_contact(z, d, estimate.threshold_index, int(np.argmax(d)),
                           estimate.threshold, estimate.noise)


def _adhesive_touch(z, d, rise, threshold):
    """(index, Z0, kind, bracket) of a snap-in or attractive dip just before the rise, or None."""
    before = d[:rise]
    steps = np.diff(before)
    if steps.size == 0:
        return None
    jump = int(np.argmin(steps))
    if steps[jump] < -threshold and before[jump + 1] < -threshold:
        start, landing = jump, jump + 1
        while start > 0 and steps[start - 1] < -threshold:        # a jump spread over samples
            start -= 1
        while landing < rise - 1 and steps[landing] < -threshold:
            landing += 1
        kind = "snap-in"
    else:
        landing = int(np.argmin(before))
        if before[landing] >= -threshold:
            return None
        # a continuous dip: Z0 lies between where the attraction shows and its minimum
        shallow = np.flatnonzero(before[:landing] > -threshold)
        start, kind = (int(shallow[-1]) if shallow.size else 0), "dip"
    # a real dip leads into the rise; a glitch returns to the baseline and stays there
    if np.mean(d[landing:rise] < -threshold) < 0.2:
        return None
    tip_after = float(z[landing] - d[landing])
    tip_before = float(z[start] - d[start])
    bracket = (min(tip_before, tip_after), max(tip_before, tip_after))
    return landing, tip_after, kind, bracket


FOOT_TOP = 0.05             # the foot fit ends 5 % of the way from threshold to the top
_EXPONENTS = np.array([1.0, 1.25, 1.5, 1.75, 2.0, 2.5])
_FOOT_POINTS = 400


def _smooth_contact(z, d, rise, deepest, threshold, sigma) -> ContactEstimate:
    """Foot of a smooth branch: power-law fit d = A (z - Z0)_+^p near the threshold crossing."""
    top = d[deepest]
    # the foot only: higher up d(z) bends toward the springs-in-series line and the
    # power law's exponent, then Z0, drift late (+0.9 nm on a soft sphere at 20 %)
    level = threshold + FOOT_TOP * (top - threshold)
    above = np.flatnonzero(d[rise: deepest + 1] >= level)
    high = rise + max(int(above[0]) if above.size else deepest - rise, 5)
    high = min(high, deepest)
    # at least five mean sample steps (the median of the steps costs 20x more on an
    # evenly sampled sweep: np.partition is slow on near-equal values)
    span = max(z[high] - z[rise], 5 * abs(z[-1] - z[0]) / (len(z) - 1))
    low = int(np.searchsorted(z, z[rise] - 2.0 * span))
    low = max(min(low, rise - MIN_CONTACT_POINTS), 0)
    # at most _FOOT_POINTS evenly spread points: the grid costs points x candidates x powers
    pick = np.unique(np.linspace(low, high, min(high - low + 1, _FOOT_POINTS)).astype(int))
    x = (z[pick] - z[rise]) / span          # O(1) units, 0 at the crossing
    y = d[pick] / sigma
    candidates = np.linspace(x[0], 0.0, 33)
    z0, exponent = _best_foot(x, y, candidates, _EXPONENTS)
    step = candidates[1] - candidates[0]
    fine = np.linspace(max(z0 - 1.5 * step, x[0]), min(z0 + 1.5 * step, 0.0), 17)
    z0, exponent = _best_foot(x, y, fine, np.linspace(max(exponent - 0.2, 1.0),
                                                       min(exponent + 0.2, 2.5), 5))
    contact_z = float(z[rise] + z0 * span)
    index = int(np.clip(np.searchsorted(z, contact_z), 1, rise))
    bracket = (float(z[low]), float(z[rise]))
    return ContactEstimate(index=index, z=contact_z, kind="smooth", z_bracket=bracket,
                           threshold_index=rise, threshold=threshold, noise=sigma,
                           exponent=float(exponent))


def _best_foot(x, y, candidates, exponents):
    """Grid search of (Z0, p) with the amplitude solved in closed form (vectorised)."""
    gap = np.maximum(x[None, :] - candidates[:, None], 0.0)           # (c, n)
    shapes = _foot_shapes(gap, exponents)                               # (p, c, n)
    fit = shapes @ y                                                    # (p, c)
    norm = np.einsum("pcn,pcn->pc", shapes, shapes)
    with np.errstate(invalid="ignore", divide="ignore"):
        explained = np.where(norm > 0, np.where(fit > 0, fit * fit / norm, 0.0), 0.0)
    sse = float(y @ y) - explained
    p, c = np.unravel_index(int(np.argmin(sse)), sse.shape)
    if 0 < c < len(candidates) - 1:                                     # parabola vertex
        s0, s1, s2 = sse[p, c - 1], sse[p, c], sse[p, c + 1]
        curvature = s0 - 2 * s1 + s2
        shift = 0.5 * (s0 - s2) / curvature if curvature > 0 else 0.0
        z0 = candidates[c] + min(max(shift, -1.0), 1.0) * (candidates[1] - candidates[0])
    else:
        z0 = candidates[c]
    return float(z0), float(exponents[p])


def _foot_shapes(gap, exponents):
    """gap^p for every exponent p, (p, c, n), written into one array (no stacking copy).

    The first grid's quarter powers come from square roots (no exp, log); the fine
    grid's exponents, evenly spaced (np.linspace) p0 + k h, as gap^p0 (gap^h)^k: two
    exponentials for all of them (exp of a few thousand points costs more than the
    rest of the grid)."""
    shapes = np.empty((len(exponents),) + gap.shape)
    if exponents is _EXPONENTS:             # 1, 1.25, 1.5, 1.75, 2, 2.5
        half = np.sqrt(gap)
        quarter = np.sqrt(half)
        shapes[0] = gap
        np.multiply(gap, quarter, out=shapes[1])
        np.multiply(gap, half, out=shapes[2])
        np.multiply(shapes[2], quarter, out=shapes[3])
        np.multiply(gap, gap, out=shapes[4])
        np.multiply(gap, shapes[2], out=shapes[5])
        return shapes
    with np.errstate(divide="ignore"):      # gap^p as exp(p log gap): 0 at gap = 0
        log_gap = np.log(gap)
    steps = np.diff(exponents)
    if len(steps) and np.allclose(steps, steps[0], rtol=1e-12, atol=0.0):
        np.exp(exponents[0] * log_gap, out=shapes[0])
        ratio = np.exp(steps[0] * log_gap)                              # gap^h
        for k in range(1, len(exponents)):
            np.multiply(shapes[k - 1], ratio, out=shapes[k])
        return shapes
    for k, p in enumerate(exponents):       # any other exponents: one exponential each
        np.exp(p * log_gap, out=shapes[k])
    return shapes


# --------------------------------------------------------------------------- sign and z checks

def _sign_excursion(z, deflection):
    """(sign, excursion, noise): the deepest push relative to the far baseline, extrapolated."""
    z, d = np.asarray(z, dtype=float), np.asarray(deflection, dtype=float)
    if np.any(z[1:] < z[:-1]):
        order = np.argsort(z, kind="stable")
        z, d = z[order], d[order]
    far = z <= z[0] + 0.2 * (z[-1] - z[0])
    if far.sum() < 5:
        far[:5] = True
    # a Theil-Sen line is enough to tell the sign (no IRLS)
    zf, df = z[far], d[far]
    z_mid, z_half = 0.5 * (zf[0] + zf[-1]), max(0.5 * abs(zf[-1] - zf[0]), 1e-300)
    intercept, slope = _theil_sen((zf - z_mid) / z_half, df)
    slope /= z_half
    intercept -= slope * z_mid
    deep = slice(len(z) - max(len(z) // 50, 3), len(z))
    excursion = _median(d[deep] - intercept - slope * z[deep])
    noise = robust_std(df - intercept - slope * zf) or difference_noise(d)
    if abs(excursion) < 2 * CONTACT_SIGMAS * noise:
        return 1, excursion, noise           # no clear contact: nothing to decide here
    return (1 if excursion > 0 else -1), excursion, noise


def check_deflection_sign(segment_z, deflection) -> int:
    """+1 if the deflection rises in contact (the sample pushes the tip away), -1 if inverted.

    The deepest points (largest z) are compared with the far baseline extrapolated there:
    in contact the lever must be pushed away, so a correct curve ends above its
    baseline.  A curve that ends far below (10 noise sigmas) has its sign inverted (a
    reader or instrument convention flipped it).  Undecidable curves (no clear contact)
    return +1: contact detection then reports them.
    """
    return _sign_excursion(segment_z, deflection)[0]


def check_sweep(z, name, *, source=None) -> None:
    """DataError unless ``z`` runs one way, toward the sample on the approach, away on the retract.

    Back-steps within noise are allowed: up to 10 median steps or 1 % of the range
    (position sensors jitter and quantise); a reversal beyond that is not one sweep.
    """
    z = np.asarray(z, dtype=float)
    direction = 1.0 if name == "approach" else -1.0
    travel = direction * (z[-1] - z[0])
    if travel <= 0:
        wrong, right = ("away from", "toward") if direction > 0 else ("toward", "away from")
        raise DataError(f"the {name} segment's z runs {wrong} the sample; an {name} must move "
                        f"{right} it (z is the extension toward the sample)", source=source)
    forward = direction * z
    if not np.any(forward[1:] < forward[:-1]):
        return                      # monotonic: no back-step at all
    back = np.maximum.accumulate(forward) - forward
    worst = int(np.argmax(back))
    if back[worst] <= 0.01 * abs(travel):
        return                      # within the tolerance's floor: no median step needed
    tolerance = max(10.0 * _median(np.abs(np.diff(z))), 0.01 * abs(travel))
    if back[worst] > tolerance:
        raise DataError(f"z is not monotonic within the {name} segment: it moves back "
                        f"{back[worst]:.3g} m at index {worst} (beyond the {tolerance:.3g} m "
                        "allowed for noise)", source=source)


# --------------------------------------------------------------------------- prepared segment

@dataclass(frozen=True, eq=False)
class PreparedSegment:
    """One segment ready to fit: baseline removed, contact point found, indentation computed.

    ``deflection`` (m) is baseline-corrected; ``force`` (N) is None without a spring
    constant (:meth:`require_force` raises then); ``indentation`` is
    delta = (z - contact_z) - deflection, positive in contact; ``contact_index`` is the
    segment's boundary point between contact and non-contact as traversed (the first
    point in contact on the approach, the last one with delta >= 0 on the retract);
    ``baseline``, ``contact_z`` and ``contact`` (the :class:`ContactEstimate`, None when
    ``contact_z`` was given) come from the approach; ``sign`` is -1 when the deflection
    was negated (``flip_sign=True``).  ``warnings`` lists what a fit should know (e.g. a
    retract baseline away from the approach's).
    """

    name: str
    z: np.ndarray
    deflection: np.ndarray
    force: np.ndarray | None
    indentation: np.ndarray
    contact_z: float
    contact_index: int
    baseline: Baseline
    spring_constant: float | None
    source: str | None
    contact: ContactEstimate | None = None
    sign: int = 1
    warnings: tuple = ()

    @property
    def in_contact(self) -> np.ndarray:
        """Boolean mask of the contact branch (contiguous from the contact index)."""
        mask = np.zeros(len(self.z), bool)
        if self.name == "retract":
            mask[: self.contact_index + 1] = True
        else:
            mask[self.contact_index:] = True
        return mask

    def require_force(self) -> np.ndarray:
        """The force (N), or DataError naming the curve when the spring constant is missing."""
        if self.force is None:
            raise DataError(f"the spring constant is missing: the {self.name} force cannot be "
                            "computed (read the curve with spring_constant=..., N/m)",
                            source=self.source)
        return self.force

    def to_dict(self) -> dict:
        """The scalars (JSON-able): contact point, baseline, counts, warnings; no arrays."""
        return {"name": self.name, "source": None if self.source is None else str(self.source),
                "contact_z": float(self.contact_z), "contact_index": int(self.contact_index),
                "n_points": int(len(self.z)), "n_in_contact": int(self.in_contact.sum()),
                "spring_constant": self.spring_constant, "sign": int(self.sign),
                "baseline": self.baseline.to_dict(),
                "contact": None if self.contact is None else self.contact.to_dict(),
                "warnings": list(self.warnings)}

    def to_frame(self):
        import pandas as pd
        cols = {"z_m": self.z, "deflection_m": self.deflection,
                "indentation_m": self.indentation, "in_contact": self.in_contact}
        if self.force is not None:
            cols["force_N"] = self.force
        return pd.DataFrame(cols)

    def plot(self, ax=None):
        """Raw deflection with the fitted baseline and the contact point (nm vs nm)."""
        ax = get_axes(ax)
        raw = self.deflection + self.baseline.evaluate(self.z)
        ax.plot(self.z * 1e9, raw * 1e9, ".", ms=2, color="0.5", label=f"{self.name} data")
        fitted = np.array([self.baseline.z_start, self.baseline.z_end])
        extended = np.array([self.z.min(), self.z.max()])
        ax.plot(extended * 1e9, self.baseline.evaluate(extended) * 1e9, "--", color="C0",
                lw=1, label="baseline (extrapolated)")
        ax.plot(fitted * 1e9, self.baseline.evaluate(fitted) * 1e9, "-", color="C0", lw=2,
                label="baseline fit range")
        i = self.contact_index
        ax.axvline(self.contact_z * 1e9, color="C3", lw=1, label="contact point Z0")
        ax.plot(self.z[i] * 1e9, raw[i] * 1e9, "o", color="C3", mfc="none",
                label="first point in contact")
        ax.set_xlabel("z piezo extension (nm)")
        ax.set_ylabel("deflection (nm)")
        ax.legend(fontsize="small")
        return ax


@dataclass(frozen=True)
class _Reference:
    """What the approach gives every segment: sign, baseline, contact point."""
    sign: int
    baseline: Baseline
    contact: ContactEstimate | None
    contact_z: float


@dataclass(frozen=True)
class _Sweep:
    """A checked reference sweep running toward the sample, its signal sign-corrected."""
    z: np.ndarray
    signal: np.ndarray
    name: str
    sign: int
    source: object


def reference_from_sweep(z, signal, name, *, contact_z=None, flip_sign=False,
                         source=None) -> _Reference:
    """Sign, baseline and contact point from one sweep (approach preferred).

    Works in the signal's own unit; Z0 of an adhesive contact needs metres.  A retract
    used as the reference is reversed so that it runs toward the sample like an approach.
    """
    return _reference(_checked_sweep(z, signal, name, flip_sign, source), contact_z)


def _checked_sweep(z, signal, name, flip_sign, source) -> _Sweep:
    """The sweep toward the sample with its deflection sign checked (and flipped on request)."""
    check_sweep(z, name, source=source)
    z, signal = np.asarray(z, dtype=float), np.asarray(signal, dtype=float)
    if name == "retract":
        z, signal = z[::-1], signal[::-1]
    sign, excursion, noise = _sign_excursion(z, signal)
    if flip_sign:
        if sign > 0 and abs(excursion) >= 2 * CONTACT_SIGMAS * noise:
            raise DataError(f"flip_sign=True, but the {name} deflection already rises in contact "
                            f"({excursion:.3g} above its baseline at the deepest point); "
                            "flipping it would fit the curve upside down", source=source)
        signal = -signal
    elif sign < 0:
        raise DataError(f"the deflection sign looks inverted: the {name} ends "
                        f"{abs(excursion):.3g} below its baseline ({abs(excursion) / noise:.0f} "
                        "noise sigmas) where the sample should push the tip away; check the "
                        "reader's sign convention, or pass flip_sign=True to negate it",
                        source=source)
    return _Sweep(z, signal, name, -1 if flip_sign else 1, source)


def _reference(sweep: _Sweep, contact_z) -> _Reference:
    """Baseline and contact point of a checked sweep (``contact_z`` given or detected)."""
    z, signal, name, source = sweep.z, sweep.signal, sweep.name, sweep.source
    if contact_z is None:
        baseline, contact = _baseline_and_contact(z, signal, source=source, refine=True)
        if name == "retract":       # indices back to the retract's own order
            last = len(z) - 1
            contact = replace(contact, index=last - contact.index,
                              threshold_index=last - contact.threshold_index)
        return _Reference(sweep.sign, baseline, contact, contact.z)
    index = int(np.searchsorted(z, float(contact_z)))
    if not MIN_CONTACT_POINTS <= index < len(z):
        raise DataError(f"contact_z = {contact_z:.4g} m lies outside the {name} sweep's z range "
                        f"[{z[0]:.4g}, {z[-1]:.4g}] m or leaves no baseline", source=source)
    baseline = fit_baseline(z, signal, contact_index=index, source=source)
    return _Reference(sweep.sign, baseline, None, float(contact_z))


def prepare(curve, segment="approach", *, contact_z=None, flip_sign=False) -> PreparedSegment:
    """Baseline-corrected deflection, force and indentation of one segment of ``curve``.

    The baseline (offset and tilt) and the contact point come from the approach (the
    retract of a retract-only curve), and the same baseline is applied to the retract:
    the tilt is an optical artefact of the z motion.  ``contact_z`` (m) replaces the
    contact estimate.  A curve whose deflection falls in contact raises DataError saying
    the sign looks inverted; ``flip_sign=True`` negates it instead.
    DataError, naming the curve, also for: a missing segment, non-monotonic z, a curve
    that never leaves its baseline, fewer than 10 points in contact, and a deflection
    that cannot be had in metres (volts without InvOLS).
    """
    seg = _segment(curve, segment)
    sweep = _reference_sweep(curve, flip_sign)
    return _prepared(curve, seg, _reference(sweep, contact_z))


def prepare_with_companion(curve, segment="approach", *, contact_z=None,
                           require_force=False):
    """(prepared, companion): ``prepare(curve, segment, contact_z=contact_z)`` and the other
    segment prepared with the same baseline and contact point (None when the curve has
    no other segment), as :func:`prepare` of that segment with the same ``contact_z``
    gives them; the reference sweep is checked and its baseline fitted once.
    ``require_force``: DataError for a missing spring constant before the companion is
    prepared (see :meth:`PreparedSegment.require_force`)."""
    seg = _segment(curve, segment)
    sweep = _reference_sweep(curve, False)
    reference = _reference(sweep, contact_z)
    prepared = _prepared(curve, seg, reference)
    if require_force:
        prepared.require_force()
    return companion_of(curve, prepared, reference)


def companion_of(curve, prepared, reference):
    """(prepared, companion): the segment other than ``prepared`` with the same baseline
    and contact point, without detecting them again (None without another segment).

    The companion only adds adhesion, pull-off or pull-in to a fit of ``prepared``, so a
    companion that cannot be prepared (e.g. a retract whose contact the stale
    sensitivity of a hard reference hides) is left out, None, with a warning on
    ``prepared`` saying why, rather than failing the fit."""
    other = curve.retract if prepared.name == "approach" else curve.approach
    if other is None:
        return prepared, None
    shared = _Reference(reference.sign, reference.baseline, None, reference.contact_z)
    try:
        return prepared, _prepared(curve, other, shared)
    except DataError as exc:
        note = (f"the {other.name} is left out ({exc.reason}): no "
                f"{'adhesion force or pull-off' if other.name == 'retract' else 'pull-in'}")
        return replace(prepared, warnings=prepared.warnings + (note,)), None


def _segment(curve, segment):
    if segment not in ("approach", "retract"):
        raise DataError(f"segment must be 'approach' or 'retract', got {segment!r}",
                        source=curve.source)
    seg = getattr(curve, segment)
    if seg is None:
        raise DataError(f"the curve has no {segment} segment", source=curve.source)
    return seg


def _reference_segment(curve):
    return curve.approach if curve.approach is not None else curve.retract


def _reference_sweep(curve, flip_sign) -> _Sweep:
    ref_seg = _reference_segment(curve)
    return _checked_sweep(ref_seg.z, ref_seg.deflection, ref_seg.name, flip_sign,
                          curve.source)


def _prepared(curve, seg, ref: _Reference) -> PreparedSegment:
    """``seg`` of ``curve`` with the reference's sign, baseline and contact point applied."""
    source = curve.source
    ref_seg = _reference_segment(curve)
    if seg is not ref_seg:
        check_sweep(seg.z, seg.name, source=source)
    z = np.asarray(seg.z, dtype=float)
    deflection = ref.sign * seg.deflection - ref.baseline.evaluate(z)
    indentation = (z - ref.contact_z) - deflection
    contact_index = _contact_boundary(seg.name, indentation, z,
                                      CONTACT_SIGMAS * ref.baseline.noise)
    if ref.contact is not None and seg is ref_seg and seg.name == "approach":
        contact_index = ref.contact.index
    n_contact = len(z) - contact_index if seg.name == "approach" else contact_index + 1
    if n_contact < MIN_CONTACT_POINTS:
        hint = _negative_indentation_hint(z, indentation, ref)
        raise DataError(f"too few points in contact on the {seg.name}: {n_contact} (at least "
                        f"{MIN_CONTACT_POINTS} are needed){hint}", source=source)
    k = curve.spring_constant
    warnings = _retract_offset_warning(seg.name, z, deflection, ref)
    return PreparedSegment(name=seg.name, z=z, deflection=deflection,
                           force=None if k is None else deflection * k,
                           indentation=indentation, contact_z=float(ref.contact_z),
                           contact_index=int(contact_index), baseline=ref.baseline,
                           spring_constant=k, source=source, contact=ref.contact,
                           sign=ref.sign, warnings=warnings)


def _negative_indentation_hint(z, indentation, ref) -> str:
    """Why a pushed segment has no contact: its indentation at the deepest point is
    negative, the deflection having risen more than the piezo moved (a sensitivity set
    too large, typically a stale one on a hard reference)."""
    deepest = int(np.argmax(z))
    travel = float(z[deepest] - ref.contact_z)
    if not (travel > 0 and indentation[deepest] < -CONTACT_SIGMAS * ref.baseline.noise):
        return ""
    slope = 1.0 - float(indentation[deepest]) / travel
    return (f"; at the deepest point the deflection exceeds the piezo travel past the "
            f"contact point (slope {slope:.3f} > 1): the deflection sensitivity is too "
            "large for this curve (a stale InvOLS on a hard reference? calibrate it "
            "with fit_invols)")


def _contact_boundary(name, indentation, z, tolerance) -> int:
    """Index where the segment's contact branch meets delta = 0, robust to noise.

    On a stiff sample the indentation in contact is sub-nanometre, so noise alone makes
    single points negative.  The branch ends where delta falls below -``tolerance`` (a few
    noise sigmas) for good; the boundary is the zero crossing just inside that point:
    the first point with delta >= 0 after it on the approach, the last one before it on
    the retract.
    """
    deepest = int(np.argmax(z))
    if name == "approach":
        clearly_out = np.flatnonzero(indentation[: deepest + 1] < -tolerance)
        start = int(clearly_out[-1]) + 1 if clearly_out.size else 0
        touching = np.flatnonzero(indentation[start: deepest + 1] >= 0)
        return start + (int(touching[0]) if touching.size else deepest - start)
    clearly_out = np.flatnonzero(indentation[deepest:] < -tolerance)
    stop = deepest + int(clearly_out[0]) if clearly_out.size else len(z)
    touching = np.flatnonzero(indentation[deepest:stop] >= 0)
    return deepest + (int(touching[-1]) if touching.size else 0)


def _retract_offset_warning(name, z, deflection, ref) -> tuple:
    """Warn when the retract's free part sits off the approach baseline (drift, hysteresis).

    The free part is the retract within the approach baseline's z range after the tip's
    last excursion from the far end's level: a tether or a long unbinding on a cell or
    gel pulls the lever far into that range, and is adhesion, not an offset."""
    if name != "retract":
        return ()
    free = deflection[z <= ref.baseline.z_end]       # the retract's end, in time order
    noise = ref.baseline.noise
    if len(free) < MIN_CONTACT_POINTS:
        return ()
    level = _median(free[-max(len(free) // 4, MIN_CONTACT_POINTS):])
    away = np.flatnonzero(np.abs(free - level) > CONTACT_SIGMAS * noise)
    free = free[away[-1] + 1:] if away.size else free
    if len(free) < MIN_CONTACT_POINTS:
        return ()
    shift = _median(free)
    # beyond one noise sigma it biases adhesion forces more than the noise does; the
    # median's own scatter (1.25 sigma/sqrt(n)) must not trigger it on short segments
    if abs(shift) <= max(noise, 5.0 * 1.25 * noise / np.sqrt(len(free))):
        return ()
    return (f"the retract's free part sits {shift:.3g} m off the approach baseline "
            f"({abs(shift) / noise:.1f} noise sigmas: drift or hysteresis); retract forces "
            "include this offset",)
