"""InvOLS from the contact slope of a curve on a hard reference.

Springs in series (physics.md section 2): in contact the local slope of deflection vs
z is s = k_s/(k_s + k_c).  On a hard reference s -> 1, so the slope of the photodiode
signal (V per m of z) is 1/InvOLS.  The slope is measured on the baseline-corrected
signal: the baseline tilt (virtual deflection) rides on the contact branch too.
"""

from __future__ import annotations

import warnings as _warnings
from dataclasses import dataclass

import numpy as np

from ..errors import DataError, FitError
from ..fitting import FitResult, autocorrelation_inflation
from ..fitting import DeferredParameters
from ..numbers import format_quantity
from ..text_table import format_range, number, percent
from .preprocess import reference_from_sweep

__all__ = ["InvolsResult", "fit_invols"]

INVOLS_FIT_RANGE = (0.2, 0.9)       # of the contact deflection range, above the baseline
MIN_FIT_POINTS = 5


@dataclass(frozen=True)
class _LineFit:
    slope: float
    slope_stderr: float         # with the correlation inflation
    naive_stderr: float         # textbook OLS stderr
    residual_std: float
    effective_fraction: float   # n_eff / n
    intercept: float
    residual: np.ndarray = None


def _fit_line(x, y) -> _LineFit:
    """Ordinary least squares y = a + b x with an honest slope stderr."""
    x_mean, sxx, slope = _slope(x, y)
    intercept = float(y.mean() - slope * x_mean)
    residual = y - intercept - slope * x
    residual_std = float(np.sqrt(residual @ residual / max(len(x) - 2, 1)))
    naive = residual_std / np.sqrt(sxx)
    factor, rho = autocorrelation_inflation(residual)
    fraction = (1.0 - rho) / (1.0 + rho) if factor > 1.0 else 1.0   # n_eff / n
    return _LineFit(slope, naive * factor, naive, residual_std, fraction, intercept,
                    residual)


def _slope(x, y):
    """(mean of x, S_xx, least-squares slope of y on x)."""
    x_mean = x.mean()
    dx = x - x_mean
    sxx = float(dx @ dx)
    return x_mean, sxx, float(dx @ (y - y.mean())) / sxx


# the InvolsResult fields a saved result carries beside its params (and the old dict had)
_INVOLS_FIELDS = ("fit_range", "residual_std", "effective_fraction", "range_sensitivity",
                  "header_invols", "segment", "baseline_tilt")


class InvolsResult(FitResult):
    """Deflection sensitivity from the contact slope of a hard-reference curve.

    ``value`` (m/V) and ``stderr``; ``slope`` (V/m) of the baseline-corrected photodiode
    signal vs z and ``slope_stderr``; ``fit_range`` the signal interval used (V above the
    baseline); ``n_points``; ``residual_std`` (V); ``effective_fraction`` n_eff/n of the
    residuals (1 for white noise); ``range_sensitivity`` (m/V) half the difference between
    the InvOLS of the lower and the upper half of the range, a systematic (non-linearity,
    a not-quite-hard sample) that the stderr does not hold; ``header_invols`` the file's
    value (None if it had none), ``segment`` and ``warnings`` (few points, a curved branch).

    A :class:`~afmid.fitting.FitResult`: ``params`` holds ``invols`` (m/V), ``slope``
    (V/m) and ``intercept`` (V) of the line V = intercept + slope z, with stderr and
    correlations; ``eval(z)`` is that line; ``plot()`` the branch with the fit;
    ``afmid.save``/``afmid.load`` round-trip it.  Made by :func:`fit_invols`.

    Parameters
    ----------
    params : lmfit.Parameters or DeferredParameters
        ``invols`` (m/V), ``slope`` (V/m), ``intercept`` (V).
    fit_range : (float, float)
        The signal interval fitted (V above the baseline).
    residual_std : float
        Standard deviation of the line's residual (V).
    effective_fraction : float
        n_eff/n of the residuals (dimensionless; 1 for white noise).
    range_sensitivity : float or None
        Half the lower-half minus upper-half InvOLS (m/V); None is kept as NaN.
    header_invols : float or None
        The file's InvOLS (m/V), None without one.
    segment : str
        The segment fitted ('approach' or 'retract').
    baseline_tilt : float
        The baseline tilt removed (V/m).
    curve_data : dict, optional
        {name: array} for :meth:`plot` (``z``, ``signal``, ``fit_z``, ``fit_signal``,
        ...; SI and V); None for a compact result that cannot be plotted.
    **base
        The :class:`~afmid.fitting.FitResult` arguments (``n_points``, ``warnings``,
        ``source``, ...).

    Examples
    --------
    >>> from afmid.force.example import example_slope_curve
    >>> curve = example_slope_curve(1.0, invols=50e-9, noise=5e-11)   # 50 nm/V, 1 mV noise
    >>> result = fit_invols(curve)
    >>> float(round(result.value * 1e9, 1)), result.segment
    (50.0, 'approach')
    """

    kind = "invols"
    title = "InvOLS (hard-reference contact slope)"

    def __init__(self, params, *, fit_range, residual_std, effective_fraction,
                 range_sensitivity, header_invols, segment, baseline_tilt, curve_data=None,
                 **base):
        super().__init__(params, **base)
        self.warnings = tuple(self.warnings)    # as the frozen result before 0.3 had them
        self.fit_range = tuple(float(v) for v in fit_range)
        self.residual_std = float(residual_std)
        self.effective_fraction = float(effective_fraction)
        self.range_sensitivity = (float("nan") if range_sensitivity is None
                                  else float(range_sensitivity))
        self.header_invols = None if header_invols is None else float(header_invols)
        self.segment = str(segment)
        self.baseline_tilt = float(baseline_tilt)
        self.curve_data = {k: np.asarray(v, float) for k, v in (curve_data or {}).items()}

    def _number(self, name):
        """(value, stderr) of a parameter, without building lmfit Parameters."""
        return self.values[name], self.stderrs[name]

    @property
    def value(self) -> float:
        """InvOLS (m/V)."""
        return self._number("invols")[0]

    @property
    def stderr(self) -> float:          # a number, as before (``stderrs`` has them all)
        return self._number("invols")[1]

    @property
    def stderrs(self) -> dict:
        """{name: stderr or None} in SI (``stderr`` is the InvOLS's)."""
        return super().stderr

    @property
    def slope(self) -> float:
        """Contact slope of the baseline-corrected signal against z (V/m)."""
        return self._number("slope")[0]

    @property
    def slope_stderr(self) -> float:
        """Standard error of :attr:`slope` (V/m), None when not estimated."""
        return self._number("slope")[1]

    @property
    def relative_change(self) -> float | None:
        """value/header - 1: how stale the file's sensitivity was (None without one)."""
        return None if self.header_invols is None else self.value / self.header_invols - 1.0

    def __repr__(self):
        return f"<InvolsResult {format_quantity(self.value, self.stderr, 'm/V')}>"

    def eval(self, z):
        """The fitted line: the baseline-corrected photodiode signal (V) at z (m).

        Parameters
        ----------
        z : float or array_like
            Piezo position (m), as in the curve.

        Returns
        -------
        float or ndarray
            Signal (V) above the baseline.

        Examples
        --------
        >>> from afmid.force.example import example_slope_curve
        >>> curve = example_slope_curve(1.0, invols=50e-9, noise=5e-11)   # 50 nm/V, 1 mV noise
        >>> result = fit_invols(curve)
        >>> float(round(result.eval(200e-9) - result.eval(150e-9), 2))   # 50 nm at 50 nm/V
        1.0
        """
        return self._number("intercept")[0] + self.slope * np.asarray(z, float)

    def _header_items(self):
        return [("segment", self.segment)] + super()._header_items()

    def _extra_report_lines(self):
        lines = [f"InvOLS {format_quantity(self.value, self.stderr, 'm/V')} "
                 f"({percent(self.stderr / self.value, digits=2)}) from the {self.segment} "
                 "contact slope",
                 f"slope {_per_nm(self.slope, self.slope_stderr)} on {self.n_points} "
                 f"points, signal {format_range(*self.fit_range, 'V')} above baseline",
                 f"residual std {format_quantity(self.residual_std, None, 'V', 3)}, effective "
                 f"sample fraction {number(self.effective_fraction, 3)}, baseline tilt "
                 f"{_per_nm(self.baseline_tilt)} removed",
                 "range sensitivity (lower vs upper half) "
                 f"±{format_quantity(self.range_sensitivity, None, 'm/V')} "
                 "(systematic, not in the stderr)"]
        if self.header_invols is not None:
            lines.append(f"file header {format_quantity(self.header_invols, None, 'm/V')}: "
                         f"the fit differs by {percent(self.relative_change, signed=True)}")
        return ["[[InvOLS]]"] + ["    " + line for line in lines]

    def _extra_to_dict(self, data) -> dict:
        out = {name: getattr(self, name) for name in _INVOLS_FIELDS}
        out.update(value=self.value, stderr=self.stderr, slope=self.slope,
                   slope_stderr=self.slope_stderr, relative_change=self.relative_change)
        if data:
            out["curve_data"] = self.curve_data
        return out

    @classmethod
    def _extra_from_dict(cls, params, base, data):
        fields = {name: data[name] for name in ("fit_range", "residual_std",
                                                 "effective_fraction", "segment",
                                                 "baseline_tilt")}
        curve_data = data.get("curve_data") or {}
        if not isinstance(curve_data, dict):
            raise DataError("field 'curve_data' must be an object", source=data.source)
        return cls(params, range_sensitivity=data.get("range_sensitivity"),
                   header_invols=data.get("header_invols"), curve_data=curve_data,
                   **fields, **base)

    def plot(self, ax=None):
        """The contact branch with the fitted line and the fit window; the residual below.

        The branch is the signal above the baseline against z.

        Parameters
        ----------
        ax : [Axes, Axes], optional
            The branch and the residual panel; a new figure when None.

        Returns
        -------
        list of Axes
            [branch, residual].

        Raises
        ------
        DataError
            For a result saved without its data (``to_dict(data=False)``).

        Examples
        --------
        >>> from afmid.force.example import example_slope_curve
        >>> curve = example_slope_curve(1.0, invols=50e-9, noise=5e-11)   # 50 nm/V, 1 mV noise
        >>> result = fit_invols(curve)
        >>> branch, residual = result.plot()
        >>> import matplotlib.pyplot as plt; plt.close("all")
        """
        from ..plotting import finish, get_axes, si_scale
        top, bottom = get_axes(ax, nrows=2, height_ratios=(3, 1))
        data = self.curve_data
        if "z" not in data:
            raise DataError("this InvOLS result was saved without its data "
                            "(to_dict(data=False)): nothing to plot", source=self.source)
        zs, zu = si_scale(data["z"], "m")
        z0 = float(np.min(data["fit_z"]))
        top.plot((data["z"] - z0) * zs, data["signal"], ".", ms=2, color="0.6",
                 label="contact branch")
        top.plot((data["fit_z"] - z0) * zs, data["fit_signal"], ".", ms=2, color="C0",
                 label="fitted points")
        line_z = np.array([data["fit_z"].min(), data["fit_z"].max()])
        top.plot((line_z - z0) * zs, self.eval(line_z), "-", color="C3", lw=1.5,
                 label=f"InvOLS {format_quantity(self.value, self.stderr, 'm/V')}")
        for level in self.fit_range:
            top.axhline(level, color="C3", lw=0.6, ls=":")
        top.set_ylabel("signal above baseline (V)")
        residual = data["fit_signal"] - self.eval(data["fit_z"])
        rs, ru = si_scale(residual, "V")
        bottom.plot((data["fit_z"] - z0) * zs, residual * rs, ".", ms=2, color="C0")
        bottom.axhline(0.0, color="k", lw=0.8)
        bottom.set_ylabel(f"residual ({ru})")
        bottom.set_xlabel(f"z from the first fitted point ({zu})")
        finish(top, bottom)
        return [top, bottom]


def fit_invols(curve, *, fit_range=None, segment="approach", flip_sign=False) -> InvolsResult:
    """InvOLS (m/V) from the contact slope of ``curve`` taken on a hard reference.

    Works on the photodiode signal: curves stored in V, and curves stored in m (or N)
    with the file's InvOLS, however stale, through ``deflection_volts``.  The baseline
    (offset and tilt) and contact point come from the approach; the line V = a + b z is
    fitted on the contact branch of ``segment`` where the corrected signal lies within
    ``fit_range`` = (low, high) fractions of its contact range above the baseline
    (default 0.2-0.9: above the adhesive and barely-loaded foot of the contact, below the
    turn-around), and InvOLS = 1/b.  Assumes a hard sample: with a sample of stiffness k_s
    the result is too large by k_c/k_s (1e-4 for a soft lever on sapphire).

    The stderr comes from the residual scatter and is inflated for correlation: the
    textbook sigma/sqrt(Sxx) assumes independent residuals, but interference ripple,
    drift, a slightly curved branch or low-pass filtered noise make neighbours alike, so
    n points hold fewer independent ones and the naive stderr is optimistic.  An AR(1)
    effective sample size n (1 - rho)/(1 + rho) corrects it.  The baseline tilt's
    stderr is added, since the tilt is removed from the slope.

    Parameters
    ----------
    curve : ForceCurve
        Taken on a hard reference, with the photodiode signal (V) or an InvOLS.
    fit_range : (float, float), optional
        Fractions (low, high) of the contact signal range above the baseline that are
        fitted; default (0.2, 0.9).
    segment : {'approach', 'retract'}
        The segment whose contact branch is fitted.
    flip_sign : bool
        Negate an inverted deflection.

    Returns
    -------
    InvolsResult
        ``value`` (m/V) and ``stderr``, the line's slope, the fit window and warnings.

    Raises
    ------
    DataError
        Naming the curve's file: a bad ``fit_range``, a missing segment, no photodiode
        signal, too few points in the window.
    FitError
        When the contact slope is not positive.

    Examples
    --------
    >>> from afmid.force.example import example_slope_curve
    >>> curve = example_slope_curve(1.0, invols=50e-9, noise=5e-11)   # 50 nm/V, 1 mV noise
    >>> round(fit_invols(curve).value * 1e9, 1)
    50.0
    """
    source = curve.source
    if getattr(curve, "rigid", False):
        raise DataError("fit_invols needs a lever's photodiode signal; this curve has "
                        "spring_constant=inf (a rigid sensor, an indenter) and no InvOLS",
                        source=source)
    low, high = INVOLS_FIT_RANGE if fit_range is None else map(float, fit_range)
    if not 0.0 <= low < high <= 1.0:
        raise DataError(f"fit_range must be fractions 0 <= low < high <= 1 of the contact "
                        f"range, got {fit_range}", source=source)
    ref_seg = curve.approach if curve.approach is not None else curve.retract
    seg = getattr(curve, segment, None) if segment in ("approach", "retract") else None
    if seg is None:
        raise DataError(f"the curve has no {segment!r} segment", source=source)
    volts_ref = _volts(ref_seg, source)
    ref = reference_from_sweep(ref_seg.z, volts_ref, ref_seg.name, flip_sign=flip_sign,
                               source=source)
    z = np.asarray(seg.z, dtype=float)
    signal = ref.sign * _volts(seg, source) - ref.baseline.evaluate(z)
    branch = _contact_branch(seg, z, signal, ref)
    if branch.sum() < MIN_FIT_POINTS:
        raise DataError(f"the {segment} contact branch has only {int(branch.sum())} points",
                        source=source)
    top = float(np.max(signal[branch]))
    window = (low * top, high * top)
    pick = branch & (signal >= window[0]) & (signal <= window[1])
    if pick.sum() < MIN_FIT_POINTS:
        raise DataError(f"only {int(pick.sum())} points of the {segment} contact branch lie in "
                        f"{low:.0%}-{high:.0%} of its range: too few for the InvOLS slope "
                        f"(at least {MIN_FIT_POINTS})", source=source)
    fit = _fit_line(z[pick], signal[pick])
    if fit.slope <= 0:
        raise FitError(f"the {segment} contact slope is {_per_nm(fit.slope)}: not a "
                       "contact branch of a hard surface", source=source)
    slope_stderr = float(np.hypot(fit.slope_stderr, ref.baseline.tilt_stderr))
    fit_z, fit_signal = z[pick], signal[pick]
    spread = _range_sensitivity(fit_z, fit_signal)
    n_points = len(fit_z)
    return InvolsResult(
        _line_params(fit, slope_stderr, fit_z), units=dict(_INVOLS_UNITS), converged=True,
        residual=fit.residual, n_points=n_points, n_varys=2, residual_unit="V",
        chi_square_unit="V^2", fit_range=window, residual_std=fit.residual_std,
        effective_fraction=fit.effective_fraction, range_sensitivity=spread,
        header_invols=curve.invols, segment=seg.name, baseline_tilt=ref.baseline.tilt,
        source=source, warnings=_invols_warnings(n_points, fit.slope, spread, fit),
        data_range={"segment": seg.name, "z_min": float(fit_z.min()),
                    "z_max": float(fit_z.max()), "signal_min": float(window[0]),
                    "signal_max": float(window[1]), "points": n_points},
        method="least-squares line on the contact branch, stderr inflated for correlated "
               "residuals (AR(1)) and the baseline tilt",
        curve_data={"z": z[branch], "signal": signal[branch], "fit_z": fit_z,
                    "fit_signal": fit_signal})


_INVOLS_UNITS = {"invols": "m/V", "slope": "V/m", "intercept": "V"}


def _line_params(fit, slope_stderr, z):
    """invols = 1/slope, slope, intercept with stderr and correlations (the intercept's
    from the same inflated line fit), as DeferredParameters."""
    z_mean = float(np.mean(z))
    spread = float(np.mean((z - z_mean) ** 2))
    # intercept stderr and its correlation with the slope, as OLS gives them
    intercept_stderr = slope_stderr * np.sqrt(spread + z_mean ** 2)
    correl = float(-z_mean / np.sqrt(spread + z_mean ** 2)) if len(z) > 1 else 0.0
    return DeferredParameters(
        {"invols": float(1.0 / fit.slope), "slope": float(fit.slope),
         "intercept": float(fit.intercept)},
        {"invols": float(slope_stderr / fit.slope ** 2), "slope": float(slope_stderr),
         "intercept": float(intercept_stderr)},
        {"invols": {"slope": -1.0, "intercept": -correl},
         "slope": {"invols": -1.0, "intercept": correl},
         "intercept": {"invols": -correl, "slope": correl}})


def _invols_warnings(n_points, slope, spread, fit) -> tuple:
    """What makes an InvOLS untrustworthy beyond its stderr."""
    warnings = []
    if n_points < 20:
        warnings.append(f"only {n_points} points in the fit range: the contact branch is barely "
                        "sampled (a slower approach or a higher sampling rate would help)")
    invols = 1.0 / slope
    if not np.isfinite(spread) or spread > 0.01 * invols:
        share = "undefined" if not np.isfinite(spread) else percent(spread / invols, digits=2)
        warnings.append(f"the InvOLS changes across the fit range ({share} between its halves): "
                        "the contact branch is curved, so the surface is not hard (or the "
                        "detector is non-linear); do not use it as a sensitivity")
    if fit.effective_fraction < 0.5:
        warnings.append(f"the residuals are strongly correlated (effective sample fraction "
                        f"{number(fit.effective_fraction, 2)}): ripple or drift on the contact "
                        "branch")
    return tuple(warnings)


def _volts(seg, source):
    try:
        return np.asarray(seg.deflection_volts, dtype=float)
    except DataError as exc:
        raise DataError(f"the InvOLS calibration needs the photodiode signal: {exc.reason}",
                        source=source) from None


def _contact_branch(seg, z, signal, ref):
    """Mask of the contact branch of ``seg`` (contiguous from its contact point)."""
    mask = np.zeros(len(z), bool)
    deepest = int(np.argmax(z))
    if seg.name == "approach":
        start = ref.contact.index if ref.contact is not None else \
            int(np.searchsorted(z, ref.contact_z))
        mask[start:] = True
        return mask
    # the retract leaves the branch where the signal first falls back to the threshold
    threshold = ref.contact.threshold if ref.contact is not None else 5 * ref.baseline.noise
    fallen = np.flatnonzero(signal[deepest:] <= threshold)
    end = deepest + (int(fallen[0]) if fallen.size else len(z) - deepest)
    mask[deepest:end] = True
    return mask


def _range_sensitivity(z, signal) -> float:
    """Half the InvOLS difference between the lower and upper half of the fitted points."""
    order = np.argsort(signal)
    half = len(order) // 2
    if half < 3:
        return float("nan")
    lower, upper = order[:half], order[half:]
    slopes = [_slope(z[i], signal[i])[2] for i in (lower, upper)]   # no stderr needed
    if min(slopes) <= 0:
        return float("nan")
    return float(0.5 * abs(1.0 / slopes[0] - 1.0 / slopes[1]))


def _per_nm(slope, stderr=None):
    """A slope in V/m as people quote it, per nanometre: '16.3917 ± 0.0025 mV/nm'."""
    return format_quantity(slope * 1e-9, None if stderr is None else stderr * 1e-9, "V") + "/nm"


def __getattr__(name):
    # briefly here during issue 17: FitResult.params itself now builds DeferredParameters
    if name == "DEFERRED_PARAMS":
        _warnings.warn("afmid.force.invols.DEFERRED_PARAMS is deprecated: FitResult.params "
                       "builds afmid.fitting.parameters.DeferredParameters on the first read",
                       DeprecationWarning, stacklevel=2)
        return FitResult.params
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
