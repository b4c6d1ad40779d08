"""Calibration from the contact slope: InvOLS on a hard reference, contact stiffness k_s.

Springs in series (physics.md section 2): in contact the local slope of deflection vs
z is s = k_s/(k_s + k_c).  On a hard reference s -> 1, so the slope of the photodiode
signal (V per m of z) is 1/InvOLS; on a sample, s relative to that hard slope gives
k_s = k_c s/(1 - s).  Both slopes are measured on the baseline-corrected signal: the
baseline tilt (virtual deflection) rides on the contact branch too.
"""

from __future__ import annotations

import warnings as _warnings
from dataclasses import asdict, dataclass

import numpy as np

from ..errors import DataError, FitError
from ..export import jsonable
from ..fitting import FitResult, autocorrelation_inflation
from ..numbers import format_label, format_quantity
from ..selection import Candidate, Selection
from ..text_table import format_range, number, percent
from .preprocess import prepare, reference_from_sweep

__all__ = ["InvolsResult", "ContactStiffness", "SegmentStiffness", "fit_invols",
           "contact_stiffness"]

INVOLS_FIT_RANGE = (0.2, 0.9)       # of the contact deflection range, above the baseline
MIN_FIT_POINTS = 5
STIFFNESS_WINDOW = 0.5              # half-width of the force window, relative to the set-point
CURVATURE_BIAS = 0.03               # prior sd of the quadratic's bias, relative to k_s, at 0.5
MIN_WINDOW_POINTS = 8


@dataclass(frozen=True)
class _LineFit:
    slope: float
    slope_stderr: float         # with the correlation inflation
    naive_stderr: float         # textbook OLS stderr
    residual_std: float
    effective_fraction: float   # n_eff / n
    intercept: float


def _fit_line(x, y) -> _LineFit:
    """Ordinary least squares y = a + b x with an honest slope stderr."""
    x_mean = x.mean()
    dx = x - x_mean
    sxx = float(dx @ dx)
    slope = float(dx @ (y - y.mean())) / sxx
    intercept = float(y.mean() - slope * x_mean)
    residual = y - intercept - slope * x
    residual_std = float(np.sqrt(residual @ residual / max(len(x) - 2, 1)))
    naive = residual_std / np.sqrt(sxx)
    factor, rho = autocorrelation_inflation(residual)
    fraction = (1.0 - rho) / (1.0 + rho) if factor > 1.0 else 1.0   # n_eff / n
    return _LineFit(slope, naive * factor, naive, residual_std, fraction, intercept)


# --------------------------------------------------------------------------- InvOLS

@dataclass(frozen=True)
class InvolsResult:
    """Deflection sensitivity from the contact slope of a hard-reference curve.

    ``value`` (m/V) and ``stderr``; ``slope`` (V/m) of the baseline-corrected photodiode
    signal vs z and ``slope_stderr``; ``fit_range`` the signal interval used (V above the
    baseline); ``n_points``; ``residual_std`` (V); ``effective_fraction`` n_eff/n of the
    residuals (1 for white noise); ``range_sensitivity`` (m/V) half the difference between
    the InvOLS of the lower and the upper half of the range, a systematic (non-linearity,
    a not-quite-hard sample) that the stderr does not hold; ``header_invols`` the file's
    value (None if it had none), ``segment`` and ``warnings`` (few points, a curved branch).
    """

    value: float
    stderr: float
    fit_range: tuple
    slope: float
    slope_stderr: float
    n_points: int
    residual_std: float
    effective_fraction: float
    range_sensitivity: float
    header_invols: float | None
    segment: str
    baseline_tilt: float
    source: str | None = None
    warnings: tuple = ()

    @property
    def relative_change(self) -> float | None:
        """value/header - 1: how stale the file's sensitivity was (None without one)."""
        return None if self.header_invols is None else self.value / self.header_invols - 1.0

    def report(self) -> str:
        lines = [f"InvOLS {format_quantity(self.value, self.stderr, 'm/V')} "
                 f"({percent(self.stderr / self.value, digits=2)}) from the {self.segment} "
                 "contact slope",
                 f"  slope {_per_nm(self.slope, self.slope_stderr)} on {self.n_points} "
                 f"points, signal {format_range(*self.fit_range, 'V')} above baseline",
                 f"  residual std {format_quantity(self.residual_std, None, 'V', 3)}, effective "
                 f"sample fraction {number(self.effective_fraction, 3)}, baseline tilt "
                 f"{_per_nm(self.baseline_tilt)} removed",
                 "  range sensitivity (lower vs upper half) "
                 f"±{format_quantity(self.range_sensitivity, None, 'm/V')} "
                 "(systematic, not in the stderr)"]
        if self.header_invols is not None:
            lines.append(f"  file header {format_quantity(self.header_invols, None, 'm/V')}: the "
                         f"fit differs by {percent(self.relative_change, signed=True)}")
        lines += [f"  warning: {w}" for w in self.warnings]
        if self.source:
            lines.insert(0, str(self.source))
        return "\n".join(lines)

    def to_dict(self) -> dict:
        out = jsonable(asdict(self))
        out["relative_change"] = jsonable(self.relative_change)
        return out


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
    """
    source = curve.source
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
        raise FitError(f"the {segment} contact slope is {fit.slope:.3g} V/m: not a contact "
                       "branch of a hard surface", source=source)
    slope_stderr = float(np.hypot(fit.slope_stderr, ref.baseline.tilt_stderr))
    spread = _range_sensitivity(z[pick], signal[pick])
    return InvolsResult(value=1.0 / fit.slope, stderr=slope_stderr / fit.slope ** 2,
                        fit_range=(float(window[0]), float(window[1])), slope=fit.slope,
                        slope_stderr=slope_stderr, n_points=int(pick.sum()),
                        residual_std=fit.residual_std,
                        effective_fraction=fit.effective_fraction,
                        range_sensitivity=spread, header_invols=curve.invols,
                        segment=seg.name, baseline_tilt=ref.baseline.tilt, source=source,
                        warnings=_invols_warnings(int(pick.sum()), fit.slope, spread, fit))


def _invols_warnings(n_points, slope, spread, fit) -> tuple:
    """What makes an InvOLS untrustworthy beyond its stderr."""
    warnings = []
    if n_points < 20:
        warnings.append(f"only {n_points} points in the fit range: the contact branch is barely "
                        "sampled (a slower approach or a higher sampling rate would help)")
    invols = 1.0 / slope
    if not np.isfinite(spread) or spread > 0.01 * invols:
        share = "undefined" if not np.isfinite(spread) else f"{spread / invols:.1%}"
        warnings.append(f"the InvOLS changes across the fit range ({share} between its halves): "
                        "the contact branch is curved, so the surface is not hard (or the "
                        "detector is non-linear); do not use it as a sensitivity")
    if fit.effective_fraction < 0.5:
        warnings.append(f"the residuals are strongly correlated (effective sample fraction "
                        f"{fit.effective_fraction:.2f}): ripple or drift on the contact branch")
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
    slopes = [_fit_line(z[i], signal[i]).slope for i in (lower, upper)]
    if min(slopes) <= 0:
        return float("nan")
    return float(0.5 * abs(1.0 / slopes[0] - 1.0 / slopes[1]))


# --------------------------------------------------------------------------- contact stiffness

@dataclass(frozen=True)
class SegmentStiffness:
    """Contact stiffness k_s on one segment at a set-point force, from the local slope.

    ``value`` k_s (N/m) and ``stderr``; ``ratio`` k_s/k_c and ``ratio_stderr``; ``slope``
    s = d(deflection)/dz at the set-point (m/m, relative to the hard slope 1) and
    ``slope_stderr`` (fit noise, baseline tilt and, with a reference, its InvOLS error);
    ``window`` the force interval (N) of the fitted points and ``z_window`` their z
    interval (m); ``segment``; ``setpoint`` (N); ``n_points``; ``spring_constant``;
    ``invols_source`` 'curve' (the curve's own InvOLS, whose error is not in the stderr)
    or 'reference'; ``invols_sensitivity`` = 1/(1 - s) = 1 + k_s/k_c, the relative change
    of k_s per relative InvOLS error; ``warnings``.  (Until 0.2 this was the type
    ``contact_stiffness`` returned for one segment, named ``ContactStiffness``.)
    """

    value: float
    stderr: float
    ratio: float
    ratio_stderr: float
    slope: float
    slope_stderr: float
    window: tuple
    z_window: tuple
    segment: str
    setpoint: float
    n_points: int
    spring_constant: float
    invols_source: str
    invols_sensitivity: float
    warnings: tuple = ()
    source: str | None = None

    def report(self) -> str:
        lines = [f"{self.segment}: k_s = {format_quantity(self.value, self.stderr, 'N/m')}, "
                 f"k_s/k_c = {format_quantity(self.ratio, self.ratio_stderr)} at "
                 f"{format_label(self.setpoint, 'N')}",
                 f"  slope s = {format_quantity(self.slope, self.slope_stderr)} on "
                 f"{self.n_points} points, force {format_range(*self.window, 'N')}",
                 f"  InvOLS from the {self.invols_source}; a relative InvOLS error e moves k_s "
                 f"by about {number(self.invols_sensitivity, 3)} e"]
        lines += [f"  warning: {w}" for w in self.warnings]
        return "\n".join(lines)

    def to_dict(self) -> dict:
        return jsonable(asdict(self))

    @classmethod
    def from_dict(cls, data) -> "SegmentStiffness":
        """Rebuild from :meth:`to_dict` (lists back to tuples)."""
        fields = dict(data)
        for key in ("window", "z_window", "warnings"):
            fields[key] = tuple(fields.get(key) or ())
        return cls(**fields)


_SEGMENT_FIELDS = ("ratio", "ratio_stderr", "slope", "slope_stderr", "window", "z_window",
                   "segment", "setpoint", "spring_constant", "invols_source",
                   "invols_sensitivity")


class ContactStiffness(FitResult):
    """k_s at a set-point on the segments of a curve (see :func:`contact_stiffness`).

    ``approach`` and ``retract`` are :class:`SegmentStiffness` (None when the curve has
    no such segment, or it was not asked for or could not be measured: ``selection``
    says which and why).  ``value``, ``stderr`` (a number: k_s's), ``ratio``,
    ``ratio_stderr``, ``slope``, ``slope_stderr``, ``window``, ``z_window``,
    ``segment``, ``setpoint``, ``spring_constant``, ``invols_source`` and
    ``invols_sensitivity`` are those of the approach (the loading branch a set-point
    is reached on), or of the retract when only it is there.  ``params`` holds
    ``k_s``, ``k_s_ratio`` and ``slope`` of that segment and ``k_s_retract``,
    ``k_s_ratio_retract``, ``slope_retract`` (or ``..._approach``) of the other;
    ``segments`` is {name: SegmentStiffness} of those present.  ``report()``,
    ``to_dict()`` and ``afmid.save``/``afmid.load`` work as for every result.

    Indexing (``result["approach"]``) and ``keys()``/``items()``, the dict this
    function returned until 0.2, still work for one release with a DeprecationWarning.
    """

    kind = "contact_stiffness"
    title = "Contact stiffness"

    def __init__(self, params, *, approach=None, retract=None, **base):
        super().__init__(params, **base)
        self.approach = approach
        self.retract = retract
        primary = approach if approach is not None else retract
        if primary is None:
            raise DataError("a contact stiffness result needs at least one segment",
                            source=base.get("source"))
        self._primary = primary

    # the numbers of the primary segment, as the single-segment result had them
    @property
    def value(self) -> float:
        return self._primary.value

    @property
    def stderr(self) -> float:          # a number, as before (params hold the others)
        return self._primary.stderr

    def __getattr__(self, name):
        primary = self.__dict__.get("_primary")
        if name in _SEGMENT_FIELDS and primary is not None:
            return getattr(primary, name)
        raise AttributeError(f"{type(self).__name__!r} object has no attribute {name!r}")

    @property
    def values(self) -> dict:
        """{parameter: value} in SI, as every result has; calling it, ``values()``, gives
        the SegmentStiffness of the old dict (deprecated)."""
        return _CallableValues(super().values, self)

    @property
    def segments(self) -> dict:
        """{name: SegmentStiffness} of the segments measured, approach first."""
        return {s.segment: s for s in (self.approach, self.retract) if s is not None}

    # ------------------------------------------------------------------ the old dict
    def _deprecated(self, what):
        _warnings.warn(f"contact_stiffness returns one ContactStiffness now; {what} of the "
                       "old dict is deprecated (use .approach / .retract / .segments, or "
                       "as_dict=True for one release)", DeprecationWarning, stacklevel=3)

    def __getitem__(self, name):
        self._deprecated(f"result[{name!r}]")
        return self.segments[name]

    def keys(self):
        self._deprecated("keys()")
        return self.segments.keys()

    def items(self):
        self._deprecated("items()")
        return self.segments.items()

    def __repr__(self):
        parts = ", ".join(f"{s.segment} {s.value:.4g} N/m" for s in self.segments.values())
        return f"<ContactStiffness k_s {parts} at {self.setpoint * 1e9:.4g} nN>"

    # ------------------------------------------------------------------ text and export
    def _header_items(self):
        items = [("set-point", format_label(self.setpoint, "N")),
                 ("spring constant", format_quantity(self.spring_constant, None, "N/m")),
                 ("segments", ", ".join(self.segments) or "none"),
                 ("InvOLS from", self.invols_source)]
        return items + super()._header_items()

    def _extra_report_lines(self):
        lines = ["[[Segments]]"]
        for seg in self.segments.values():
            lines += ["    " + line for line in seg.report().splitlines()]
        return lines

    def _extra_to_dict(self, data) -> dict:
        return {"segments": {name: seg.to_dict() for name, seg in self.segments.items()}}

    @classmethod
    def _extra_from_dict(cls, params, base, data):
        saved = data["segments"]
        if not isinstance(saved, dict):
            raise DataError("field 'segments' must be an object", source=data.source)
        segments = {name: SegmentStiffness.from_dict(seg) for name, seg in saved.items()}
        return cls(params, approach=segments.get("approach"),
                   retract=segments.get("retract"), **base)


class _CallableValues(dict):
    """The parameter values of a ContactStiffness; called, the old dict's ``values()``."""

    def __init__(self, values, result):
        super().__init__(values)
        self._result = result

    def __call__(self):
        self._result._deprecated("values()")
        return self._result.segments.values()


def contact_stiffness(curve, setpoint, *, segment="auto", window=None, invols_reference=None,
                      flip_sign=False, as_dict=False):
    """k_s (N/m) at the set-point force from the local contact slope, springs in series.

    Parameters
    ----------
    curve : ForceCurve
        With a spring constant.
    setpoint : float
        The force (N, relative to the free lever).
    segment : {'auto', 'both', 'approach', 'retract'}
        'auto' (default): every segment the curve has (approach-only and retract-only
        exports included); a segment that cannot be measured is left out with a
        warning when another one can.  'both' demands both (their difference is the
        plastic-deformation signature of seed V-C); 'approach' or 'retract' one.
    window : float or (float, float), optional
        The force interval fitted: a relative half-width around the set-point
        (default 0.5) or an absolute (low, high) in N.
    invols_reference : float or InvolsResult, optional
        InvOLS (m/V) from a hard reference with the same lever (:func:`fit_invols`):
        recalibrates the curve first and adds its stderr.  Without it the curve's own
        InvOLS is assumed (and the result says so).
    flip_sign : bool
        Negate an inverted deflection.
    as_dict : bool
        Deprecated: return what this function returned until 0.2 (a dict
        {segment: SegmentStiffness} for 'auto'/'both', one SegmentStiffness for a
        named segment), with a DeprecationWarning.

    Returns
    -------
    ContactStiffness
        ``.approach``/``.retract`` (None when absent); ``.value``, ``.stderr``,
        ``.ratio`` of the approach (of the retract on a retract-only curve); the
        segments used as a ``Selection`` in ``.selection``.

    Notes
    -----
    The deflection in the window is fitted with a quadratic in z and s is its
    derivative where it meets the set-point, corrected for the window's curvature bias
    by a shrunk cubic (see ``_slope_at``).  Then k_s = k_c s/(1 - s), stderr
    k_c sigma_s/(1 - s)^2, where sigma_s holds the fit noise and the baseline tilt's
    stderr (the tilt is removed from s).  As s -> 1 the propagation blows up: when
    s + 2 sigma_s >= 1 the result warns that k_s is only bounded below, and s >= 1 is a
    FitError, never an infinite or negative k_s.  s is relative to the hard-surface
    slope, which is 1 in m/m only if the curve's InvOLS is right; a relative InvOLS
    error e becomes a relative k_s error of about e (1 + k_s/k_c), so stiff contacts
    (k_s/k_c ~ 150) need the InvOLS to 0.05 % for 10 %.
    """
    source = curve.source
    k_c = curve.spring_constant
    if k_c is None:
        raise DataError("the spring constant is missing: contact stiffness needs k_c "
                        "(read the curve with spring_constant=..., N/m)", source=source)
    setpoint = float(setpoint)
    if not np.isfinite(setpoint):
        raise DataError(f"the set-point must be a finite force (N), got {setpoint}", source=source)
    if segment not in ("auto", "both", "approach", "retract"):
        raise DataError(f"segment must be 'auto', 'both', 'approach' or 'retract', got "
                        f"{segment!r}", source=source)
    curve, relative_invols_error, invols_source = _recalibrated(curve, invols_reference)
    names, absent = _segments_asked(curve, segment)
    measured, failed = {}, {}
    for name in names:
        try:
            measured[name] = _stiffness_on(prepare(curve, name, flip_sign=flip_sign),
                                           setpoint, window, relative_invols_error,
                                           invols_source)
        except (DataError, FitError) as exc:
            if segment != "auto":
                raise
            failed[name] = exc
    if segment == "auto" and not measured:      # every segment failed: the first reason
        raise next(iter(failed.values()))
    if as_dict:
        _warnings.warn("contact_stiffness(..., as_dict=True) returns the old dict and goes "
                       "away in the next release: use the ContactStiffness result "
                       "(.approach, .retract, .segments)", DeprecationWarning, stacklevel=2)
        return measured if segment in ("auto", "both") else measured[segment]
    return _stiffness_result(measured, failed, absent, segment, setpoint, source)


def _segments_asked(curve, segment):
    """(names to measure, {name: why not} of the others) for ``segment``."""
    present = [name for name in ("approach", "retract") if getattr(curve, name) is not None]
    if segment == "auto":
        asked = present
    else:
        asked = ["approach", "retract"] if segment == "both" else [segment]
        missing = [name for name in asked if name not in present]
        if missing:
            raise DataError(f"the curve has no {' or '.join(missing)} segment"
                            + (" (segment='auto' uses the segments the curve has)"
                               if segment == "both" else ""), source=curve.source)
    if not asked:
        raise DataError("the curve has neither an approach nor a retract segment",
                        source=curve.source)
    absent = {name: ("not in the curve" if name not in present else "not asked for")
              for name in ("approach", "retract") if name not in asked}
    return asked, absent


def _stiffness_result(measured, failed, absent, segment, setpoint, source):
    """The ContactStiffness of the measured segments, the choice recorded."""
    import lmfit

    primary = measured.get("approach") or measured.get("retract")
    params = lmfit.Parameters()
    units = {}
    for seg in measured.values():
        tail = "" if seg is primary else f"_{seg.segment}"
        for name, value, stderr, unit in (("k_s", seg.value, seg.stderr, "N/m"),
                                          ("k_s_ratio", seg.ratio, seg.ratio_stderr, ""),
                                          ("slope", seg.slope, seg.slope_stderr, "m/m")):
            params.add(name + tail, value=value, vary=False)
            params[name + tail].stderr = stderr
            units[name + tail] = unit
    chosen = " and ".join(measured)
    notes = {**{n: f"left out: {exc}" for n, exc in failed.items()}, **absent}
    candidates = tuple(Candidate(name, None, name in measured, notes.get(name, "measured"))
                       for name in ("approach", "retract"))
    reason = (f"the value is the {primary.segment}'s"
              + (" (the loading branch the set-point is reached on)"
                 if primary.segment == "approach" else " (the curve has no usable approach)"))
    if failed:
        reason += "; " + "; ".join(f"the {n} could not be measured" for n in failed)
    selection = Selection("segments", chosen,
                          "the segments the curve has" if segment == "auto" else
                          f"segment={segment!r} as asked", reason, candidates)
    warnings = []
    for seg in measured.values():
        prefix = f"{seg.segment}: " if len(measured) > 1 else ""
        warnings += [prefix + w for w in seg.warnings]
    warnings += [f"the {n} is left out: {getattr(exc, 'reason', exc)}"
                 for n, exc in failed.items()]
    return ContactStiffness(
        params, approach=measured.get("approach"), retract=measured.get("retract"),
        units=units, converged=True, n_points=primary.n_points, n_varys=3,
        chi_square=0.0, warnings=list(dict.fromkeys(warnings)),
        data_range={"segment": primary.segment, "force_min": primary.window[0],
                    "force_max": primary.window[1], "z_min": primary.z_window[0],
                    "z_max": primary.z_window[1], "points": primary.n_points},
        method="local quadratic of deflection vs z at the set-point (shrunk cubic bias "
               "correction), springs in series", source=source, selection=[selection])


def _recalibrated(curve, invols_reference):
    if invols_reference is None:
        return curve, 0.0, "curve"
    if isinstance(invols_reference, InvolsResult):
        value, stderr = invols_reference.value, invols_reference.stderr
    else:
        value, stderr = float(invols_reference), 0.0
    if not (np.isfinite(value) and value > 0):
        raise DataError(f"invols_reference must be a positive InvOLS (m/V), got {value}",
                        source=curve.source)
    if curve.invols is None and all(s.signal_unit != "V" for s in curve.segments):
        raise DataError("invols_reference needs the photodiode signal: the curve holds "
                        "deflection without an InvOLS to undo", source=curve.source)
    return curve.with_calibration(invols=value), stderr / value, "reference"


def _stiffness_on(prepared, setpoint, window, relative_invols_error, invols_source):
    source, name = prepared.source, prepared.name
    force = prepared.require_force()
    k_c = prepared.spring_constant
    low, high = _force_window(setpoint, window, source)
    branch = prepared.in_contact
    branch_force = force[branch]
    pick = branch & (force >= low) & (force <= high)
    if pick.sum() < MIN_WINDOW_POINTS:
        raise DataError(f"only {int(pick.sum())} points of the {name} contact branch lie in the "
                        f"force window {low * 1e9:.4g} to {high * 1e9:.4g} nN (branch spans "
                        f"{branch_force.min() * 1e9:.4g} to {branch_force.max() * 1e9:.4g} nN); "
                        f"at least {MIN_WINDOW_POINTS} are needed: move the set-point or widen "
                        "the window", source=source)
    z, d = prepared.z[pick], prepared.deflection[pick]
    relative_halfwidth = 0.5 * (high - low) / abs(setpoint) if setpoint else 1.0
    slope, slope_stderr = _slope_at(z, d, setpoint / k_c, relative_halfwidth, source, name)
    slope_stderr = float(np.sqrt(slope_stderr ** 2 + prepared.baseline.tilt_stderr ** 2
                                 + (slope * relative_invols_error) ** 2))
    if not 0.0 < slope < 1.0:
        raise FitError(f"the {name} slope at the set-point is s = {slope:.5f} ± "
                       f"{slope_stderr:.2g}, outside (0, 1): "
                       + ("the contact is as hard as the InvOLS reference can resolve, or the "
                          "InvOLS is off" if slope >= 1 else "not a contact branch"),
                       source=source)
    soft = 1.0 - slope
    value, ratio = k_c * slope / soft, slope / soft
    warnings = []
    if slope + 2 * slope_stderr >= 1.0:
        bound = k_c * (slope - 2 * slope_stderr) / (soft + 2 * slope_stderr)
        warnings.append(f"the contact is indistinguishable from a hard one within 2 stderr: "
                        f"k_s is only bounded below, k_s > {bound:.3g} N/m")
    if invols_source == "curve" and 1.0 / soft > 10:
        warnings.append(f"s relies on the curve's own InvOLS: a 0.3 % InvOLS error moves k_s by "
                        f"{0.3 / soft:.2g} %; pass invols_reference= from a hard-surface curve")
    warnings.extend(prepared.warnings)
    return SegmentStiffness(value=float(value), stderr=float(k_c * slope_stderr / soft ** 2),
                            ratio=float(ratio), ratio_stderr=float(slope_stderr / soft ** 2),
                            slope=float(slope), slope_stderr=slope_stderr,
                            window=(float(force[pick].min()), float(force[pick].max())),
                            z_window=(float(z.min()), float(z.max())), segment=name,
                            setpoint=setpoint, n_points=int(pick.sum()), spring_constant=k_c,
                            invols_source=invols_source, invols_sensitivity=float(1.0 / soft),
                            warnings=tuple(warnings), source=source)


def _force_window(setpoint, window, source):
    if window is None or np.ndim(window) == 0:
        half = abs(setpoint) * (STIFFNESS_WINDOW if window is None else float(window))
        if not half > 0:
            raise DataError("the force window has zero width: give window=(low, high) in N "
                            "for a zero set-point", source=source)
        return setpoint - half, setpoint + half
    low, high = (float(v) for v in window)
    if not low < high:
        raise DataError(f"window must be (low, high) forces in N with low < high, got {window}",
                        source=source)
    return low, high


def _slope_at(z, d, target, relative_halfwidth, source, name):
    """Derivative s (and stderr) of a local fit d(z) where it equals ``target``.

    A quadratic is the usual local fit for a first derivative, but k_s changes across
    the window (k_s ~ F^(1/3) for a sphere, F^(1/2) for a cone), so the quadratic's
    derivative carries a bias of order d'''(z) h^2: -1.2 % of k_s for a sphere at a
    +-50 % force window (-1.5 % for a cone), which the 0.1 % stderr of a soft contact
    would not cover.  A cubic removes it, at 2.5 times the stderr, which a stiff contact
    cannot afford (its noise would dominate).  So the difference b = s_cubic - s_quadratic
    (noise sigma_b^2 = var(cubic) - var(quadratic): nested fits, independent of the
    quadratic as in a Hausman test) estimates the bias, and is shrunk by a prior on the
    plausible bias, tau = 3 % of k_s at +-50 % scaling with the window squared, in slope
    units tau s (1 - s) since dk_s/k_s = ds/(s (1 - s)):

        s = s_quadratic + w b,  var = var(quadratic) + w sigma_b^2,  w = tau^2/(tau^2 + sigma_b^2)

    Soft contacts get the full correction (w ~ 1, the cubic's stderr), stiff ones almost
    none but an honest allowance for it.  (A hard switch to the cubic at 3 sigma_b picks
    it exactly when its noise made it stray: a 33 % error on a stiff contact in tests.)
    The stderrs are the fits' (residual scatter, inflated for correlated residuals).
    """
    z_mid, z_half = 0.5 * (z.min() + z.max()), 0.5 * (z.max() - z.min())
    u = (z - z_mid) / z_half
    quadratic = _polynomial_slope(u, d, target, 2)
    cubic = _polynomial_slope(u, d, target, 3)
    if quadratic is None or cubic is None:
        raise DataError(f"the {name} branch does not reach the set-point deflection inside the "
                        "window", source=source)
    (s_quadratic, var_quadratic), (s_cubic, var_cubic) = (
        (slope / z_half, (stderr / z_half) ** 2) for slope, stderr in (quadratic, cubic))
    difference = s_cubic - s_quadratic
    var_difference = max(var_cubic - var_quadratic, 0.0)
    spring_share = abs(s_quadratic * (1.0 - s_quadratic))
    tau = CURVATURE_BIAS * (relative_halfwidth / STIFFNESS_WINDOW) ** 2 * spring_share
    weight = tau ** 2 / (tau ** 2 + var_difference) if tau > 0 else 0.0
    return s_quadratic + weight * difference, float(np.sqrt(var_quadratic
                                                             + weight * var_difference))


def _polynomial_slope(u, d, target, degree):
    """(slope, stderr) in units of d per u where the fitted polynomial meets ``target``, or None."""
    design = np.vander(u, degree + 1, increasing=True)
    coef, *_ = np.linalg.lstsq(design, d, rcond=None)
    residual = d - design @ coef
    sigma2 = float(residual @ residual) / max(len(d) - degree - 1, 1)
    cov = sigma2 * np.linalg.inv(design.T @ design) * autocorrelation_inflation(residual)[0] ** 2
    roots = np.roots(np.r_[coef[::-1][:-1], coef[0] - target])
    roots = roots[np.abs(roots.imag) < 1e-9].real
    roots = roots[np.abs(roots) <= 1.5]
    if roots.size == 0:
        return None
    u0 = float(roots[np.argmin(np.abs(roots))])
    powers = np.arange(degree + 1)
    gradient = powers * u0 ** np.clip(powers - 1, 0, None)
    return float(gradient @ coef), float(np.sqrt(gradient @ cov @ gradient))


def _per_nm(slope, stderr=None):
    """A slope in V/m as people quote it, per nanometre: '16.3917 ± 0.0025 mV/nm'."""
    return format_quantity(slope * 1e-9, None if stderr is None else stderr * 1e-9, "V") + "/nm"
