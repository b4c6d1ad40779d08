"""The free-cantilever baseline of a sweep: a robust line on the part before the contact.

:func:`fit_baseline` fits offset and tilt, d_free(z) = offset + tilt (z - z_start), on
the non-contact part of an approach, finding the contact itself when it is not given,
and shortens the range while its contact end bends (a force before the contact); the
line is :func:`afmid.robust.robust_line`'s Huber M-estimate.  :class:`BaselineFit` holds
one such fit for the stacked batch path (:mod:`afmid.force.vectorised`), which fits
many lines at once and finishes them here.
"""

from __future__ import annotations

import contextlib
import contextvars
from dataclasses import asdict, dataclass, replace

import numpy as np

from ..errors import DataError
from ..robust import RobustLine, bend_statistic, finish_line, median, robust_line
from ..selection import Candidate, Selection
from .contact_point import ContactEstimate, locate_contact, refined_contact
from .sweep import MIN_CONTACT_POINTS, check_arrays

__all__ = ["Baseline", "BaselineFit", "fit_baseline", "baseline_and_contact", "final_contact",
           "snap_in_surface", "rough_contact_index", "rough_stride", "fit_length", "map_tilt",
           "BASELINE_FRACTION", "TREND_SIGMAS", "REGION_SHARES", "MIN_REGION_POINTS"]

BASELINE_FRACTION = 0.9     # part of the non-contact span the final baseline fit uses
_ROUGH_POINTS = 2048        # subsample for the rough line that finds the contact (long sweeps)
# The free region of the baseline (see BaselineFit.final): the default range is shrunk
# from the contact end, by these shares of its z span, while the line's residual bends
# by TREND_SIGMAS or more of its (correlation-widened) stderr.
TREND_SIGMAS = 3.0
REGION_SHARES = (1.0, 0.8, 0.64, 0.5, 0.4, 0.32, 0.25)
MIN_REGION_POINTS = 40
# fit_many's map tilt correction (afmid.force.batch) refits a curve whose tilt disagrees
# with its map's through the per-curve fit, which takes no argument for it: the map's
# numbers travel in this context variable, set by map_tilt() for one block of one
# thread (never module state), read by BaselineFit.final.
_MAP_TILT = contextvars.ContextVar("afmid_map_tilt", default=None)


@dataclass(frozen=True)
class Baseline:
    """The free-cantilever line fitted on the non-contact part of a sweep.

    Units follow the deflection it was fitted to (m, or V inside the InvOLS
    calibration).

    Parameters
    ----------
    offset : float
        Baseline deflection at ``z = z_start`` (the first fitted z, not z = 0, which
        is arbitrary on real instruments).
    tilt : float
        Its slope (deflection per unit z, dimensionless in m/m).
    z_start, z_end : float
        The fitted z range (m).
    noise : float
        Robust std of the residual.
    n_points : int
        Number of points fitted.
    offset_stderr, tilt_stderr : float
        The fit's standard errors: the tilt error enters every slope measured in
        contact (InvOLS, contact stiffness).
    tail : float
        On an adhesive approach, the van der Waals attraction fitted with the line
        (its deflection at ``z_end``; a real force, so :meth:`evaluate` leaves it out).
    selection : afmid.selection.Selection or None
        How the fitted range was chosen (over the candidate ranges, see
        :func:`fit_baseline`; None for a range given by the caller).
    trimmed : bool
        True when the default range was shortened because its near end bends (a
        force before the contact).
    untrimmed : Baseline or None
        Then the line of the default range, against which the contact point is
        located (a smooth pre-contact force is not the contact: measured against the
        free baseline, it would cross the contact threshold hundreds of nanometres
        early).

    Examples
    --------
    >>> z, noise = np.linspace(0.0, 1e-6, 1000), np.random.default_rng(0).normal(size=1000)
    >>> d = 2e-9 + 1e-3 * z + np.maximum(z - 8e-7, 0.0) + 1e-10 * noise
    >>> baseline = fit_baseline(z, d)
    >>> round(baseline.tilt, 4), baseline.to_dict()["trimmed"]
    (0.001, False)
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
        """Baseline deflection at ``z``: offset + tilt (z - z_start).

        Parameters
        ----------
        z : array_like
            Piezo extension (m).

        Returns
        -------
        numpy.ndarray

        Examples
        --------
        >>> Baseline(1e-9, 0.01, 0.0, 1e-6, 1e-10, 100).evaluate([0.0, 1e-7])
        array([1.e-09, 2.e-09])
        """
        return self.offset + self.tilt * (np.asarray(z, dtype=float) - self.z_start)

    def to_dict(self) -> dict:
        """The baseline as JSON-able scalars, its selection as a dict.

        Returns
        -------
        dict
            Every field; ``untrimmed`` as its offset, tilt and z_end.

        Examples
        --------
        >>> Baseline(1e-9, 0.01, 0.0, 1e-6, 1e-10, 100).to_dict()["n_points"]
        100
        """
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
    Huber M-estimate (Theil-Sen start, :func:`afmid.robust.robust_line`), so noise
    spikes, slow drift residue and a van der Waals snap-in dip near contact pull it
    little.  It is fitted on the first ``fraction`` (default 0.9) of the z span between
    the start and the contact point, leaving the rest as a margin for long-range
    forces before contact; by default that range is shortened while its contact end
    bends (:meth:`BaselineFit.final`).

    Without ``contact_index`` the contact is found here: a first line on the first half
    of the span before a rough contact estimate (the last point within 20 % of the
    excursion from the start level), then the contact index of the corrected curve
    (threshold crossing or snap-in, :func:`~afmid.force.contact_point.locate_contact`),
    then the final fit; twice, so the fitted range settles.

    Parameters
    ----------
    z : array_like
        Piezo extension (m), increasing toward the sample.
    deflection : array_like
        Raw deflection (m, or V).
    contact_index : int, optional
        First point in contact (default: found here).
    fraction : float, optional
        Share of the span before the contact to fit, in (0, 1]; a fraction given is
        taken as it is (no shortening of the range).
    source : str or Path, optional
        The file of the curve, named in errors.

    Returns
    -------
    Baseline

    Raises
    ------
    DataError
        For arrays that are not one sweep, a fraction outside (0, 1], fewer than 10
        points before the contact, or no contact found.

    Examples
    --------
    >>> z, noise = np.linspace(0.0, 1e-6, 1000), np.random.default_rng(0).normal(size=1000)
    >>> d = 2e-9 + 1e-3 * z + np.maximum(z - 8e-7, 0.0) + 1e-10 * noise
    >>> baseline = fit_baseline(z, d)
    >>> bool(abs(baseline.tilt - 1e-3) < 5 * baseline.tilt_stderr)
    True
    """
    return baseline_and_contact(z, deflection, contact_index=contact_index,
                                fraction=fraction, source=source)[0]


def baseline_and_contact(z, deflection, *, contact_index=None, fraction=None, source=None,
                         refine=False):
    """The baseline iterations of :func:`fit_baseline`, with the contact point they end on.

    Parameters
    ----------
    z, deflection, contact_index, fraction, source
        As :func:`fit_baseline`.
    refine : bool, optional
        Also return the refined contact point of the curve corrected by the final
        baseline (not with ``contact_index``).

    Returns
    -------
    (Baseline, ContactEstimate or None)
        The contact is None unless ``refine`` (and no ``contact_index``).

    Raises
    ------
    DataError
        As :func:`fit_baseline`.

    Examples
    --------
    >>> z, noise = np.linspace(0.0, 1e-6, 1000), np.random.default_rng(0).normal(size=1000)
    >>> d = 2e-9 + 1e-3 * z + np.maximum(z - 8e-7, 0.0) + 1e-10 * noise
    >>> baseline, contact = baseline_and_contact(z, d, refine=True)
    >>> bool(abs(contact.z - 8e-7) < 1e-8)
    True
    """
    z, d = check_arrays(z, deflection, source)
    select = fraction is None           # a range the caller gives is taken as it is
    fraction = BASELINE_FRACTION if fraction is None else float(fraction)
    if not 0.0 < fraction <= 1.0:
        raise DataError(f"fraction must lie in (0, 1], got {fraction}", source=source)
    if contact_index is not None:
        fit = BaselineFit(z, d, int(contact_index), fraction, source)
        return fit.final(select_region=select), None
    # a rough line (no statistics: it only finds the contact), then the final range,
    # refitted only if the contact moved the range by more than 2 % of its points
    fit = BaselineFit(z, d, rough_contact_index(z, d), 0.5, source, rough=True)
    fitted = None                   # (contact index, snap-in surface) of the current fit
    for _ in range(2):
        corrected = d - fit.baseline.evaluate(z)
        contact = locate_contact(z, corrected, noise=fit.baseline.noise, source=source,
                                 refine=False)
        moved = fitted is None or (contact.index != fitted[0]
                                   and not fit.covers(contact.index, snap_in_surface(contact)))
        if moved:
            # warm start: the previous line is close, the Newton steps need one or two
            fit = BaselineFit(z, d, contact.index, fraction, source, start=fit.baseline,
                              surface=snap_in_surface(contact))
            fitted = (contact.index, snap_in_surface(contact))
    baseline = fit.final(select_region=select)
    if not refine:
        return baseline, None
    if not moved:       # located on this very line (final keeps the default range's numbers)
        return baseline, refined_contact(z, corrected, contact)
    return baseline, final_contact(z, d, baseline, None, source)


def final_contact(z, d, baseline, last, source) -> ContactEstimate:
    """The refined contact point of the curve corrected by the final ``baseline``.

    Measured against the untrimmed line when the baseline was trimmed (see
    :class:`Baseline`).

    Parameters
    ----------
    z, d : numpy.ndarray
        The sweep and its raw deflection.
    baseline : Baseline
        The final baseline.
    last : (numpy.ndarray, ContactEstimate) or None
        (corrected deflection, unrefined estimate) when the last baseline pass located
        the contact on that very line (:meth:`BaselineFit.final` keeps the line's
        numbers): only the refinement is left; else None.
    source : str or Path or None
        The file of the curve, named in errors.

    Returns
    -------
    ContactEstimate

    Raises
    ------
    DataError
        As :func:`~afmid.force.contact_point.locate_contact`.

    Examples
    --------
    >>> z, noise = np.linspace(0.0, 1e-6, 1000), np.random.default_rng(0).normal(size=1000)
    >>> d = 2e-9 + 1e-3 * z + np.maximum(z - 8e-7, 0.0) + 1e-10 * noise
    >>> baseline = fit_baseline(z, d)
    >>> final_contact(z, d, baseline, None, None).kind
    'smooth'
    """
    if last is not None:        # located on the default range's line, as a trimmed one wants
        return refined_contact(z, last[0], last[1])
    local = baseline.untrimmed or baseline
    return locate_contact(z, d - local.evaluate(z), noise=local.noise, source=source)


def snap_in_surface(contact):
    """(Z0, index where the tip landed) of a snap-in contact, else None.

    Parameters
    ----------
    contact : ContactEstimate

    Returns
    -------
    (float, int) or None

    Examples
    --------
    >>> from afmid.force.contact_point import ContactEstimate
    >>> snap_in_surface(ContactEstimate(12, 3e-8, "snap-in", (2e-8, 3e-8), 15, 1e-9, 2e-10))
    (3e-08, 12)
    """
    if contact.kind != "snap-in":
        return None
    return float(contact.z), int(contact.index)


def rough_contact_index(z, d) -> int:
    """Last point before the deepest one still within 20 % of the excursion from the start level.

    The contact estimate the first, rough baseline line is fitted before.

    Parameters
    ----------
    z, d : numpy.ndarray
        The sweep (toward the sample) and its raw deflection.

    Returns
    -------
    int

    Examples
    --------
    >>> z, noise = np.linspace(0.0, 1e-6, 1000), np.random.default_rng(0).normal(size=1000)
    >>> d = 2e-9 + 1e-3 * z + np.maximum(z - 8e-7, 0.0) + 1e-10 * noise
    >>> 800 < rough_contact_index(z, d) < 1000
    True
    """
    start_level = median(d[: max(len(d) // 10, 5)])
    deepest = int(np.argmax(z))
    excursion = median(d[max(deepest - max(len(d) // 100, 3), 0): deepest + 1]) - start_level
    near = np.flatnonzero(np.abs(d[: deepest + 1] - start_level) < 0.2 * abs(excursion))
    return int(near[-1]) if near.size else deepest


def rough_stride(n_fit) -> int:
    """Stride of the even subsample (at most 2 x 2048 points) the rough line is fitted on.

    The rough line only finds the contact: its line and noise are good to a few
    percent of the noise there, and the final line is fitted on every point.

    Parameters
    ----------
    n_fit : int
        Points in the rough line's range.

    Returns
    -------
    int
        At least 1.

    Examples
    --------
    >>> rough_stride(1000), rough_stride(10000)
    (1, 4)
    """
    return max(n_fit // _ROUGH_POINTS, 1)


def fit_length(z, contact_index, fraction):
    """(clipped contact index, number of points in the first ``fraction`` of the span).

    Parameters
    ----------
    z : numpy.ndarray
        The sweep, increasing toward the sample.
    contact_index : int
        First point in contact (clipped to [1, len(z) - 1]).
    fraction : float
        Share of the z span before the contact.

    Returns
    -------
    (int, int)

    Examples
    --------
    >>> fit_length(np.arange(100.0), 50, 0.9)
    (50, 46)
    """
    contact_index = int(np.clip(contact_index, 1, len(z) - 1))
    z_stop = z[0] + fraction * (z[contact_index] - z[0])
    return contact_index, int(np.searchsorted(z[:contact_index], z_stop, side="right"))


class BaselineFit:
    """One robust line of the baseline iterations, its statistics left for :meth:`final`.

    The baseline iterations fit two or three ranges and only the last one's stderr
    count.  ``surface`` = (Z0, landing index): the contact of an approach with a
    snap-in.  The deflection just before the jump says how strong the van der Waals
    attraction is, and when its 1/s^2 tail would tilt the line by more than a quarter
    of its stderr (two of them on a typical DMT curve, +0.2-0.5 % on E*) the line is
    fitted together with a tail c/(Z0 - z)^2: too long-ranged to leave out.  The tail
    is a real force and stays in the corrected deflection.

    Parameters
    ----------
    z, d : numpy.ndarray
        The sweep (toward the sample) and its raw deflection.
    contact_index : int
        First point in contact.
    fraction : float
        Share of the z span before it to fit (:func:`fit_length`).
    source : str or Path or None
        The file of the curve, named in errors.
    start : Baseline, optional
        A baseline close to the answer (warm start).
    surface : (float, int), optional
        The snap-in surface (:func:`snap_in_surface`).
    rough : bool, optional
        A line that only finds the contact, on an even subsample (:func:`rough_stride`).

    Raises
    ------
    DataError
        When fewer than 10 points lie before the contact.

    Examples
    --------
    >>> z, noise = np.linspace(0.0, 1e-6, 1000), np.random.default_rng(0).normal(size=1000)
    >>> d = 2e-9 + 1e-3 * z + np.maximum(z - 8e-7, 0.0) + 1e-10 * noise
    >>> fit = BaselineFit(z, d, 800, 0.9, None)
    >>> fit.n_fit, fit.final().n_points
    (721, 721)
    """

    def __init__(self, z, d, contact_index, fraction, source, *, start=None, surface=None,
                 rough=False):
        self.z, self.d, self.fraction, self.surface = z, d, fraction, surface
        contact_index, n_fit = fit_length(z, contact_index, fraction)
        if n_fit < MIN_CONTACT_POINTS:
            raise DataError(f"only {n_fit} points before the contact point at z = "
                            f"{z[contact_index]:.4g} m: too few for a baseline (the sweep "
                            "starts in contact or too close to it)", source=source)
        guess = None if start is None else (start.offset - start.tilt * start.z_start,
                                            start.tilt)
        # ``rough``: a line that only finds the contact (never final), on an even subsample
        step = rough_stride(n_fit) if rough else 1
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
    def from_line(cls, z, d, fraction, n_fit, line) -> "BaselineFit":
        """The fit of a plain line (no snap-in surface, no tail) already made elsewhere.

        afmid.force.vectorised fits many lines at once and finishes each here.

        Parameters
        ----------
        z, d : numpy.ndarray
            The sweep and its raw deflection.
        fraction : float
            The share of the span the line was fitted on.
        n_fit : int
            The number of points it was fitted on (the first ones).
        line : afmid.robust.RobustLine
            As ``robust_line(z[:n_fit], d[:n_fit], statistics=False)`` returns it.

        Returns
        -------
        BaselineFit

        Examples
        --------
        >>> z, noise = np.linspace(0.0, 1e-6, 1000), np.random.default_rng(0).normal(size=1000)
        >>> d = 2e-9 + 1e-3 * z + np.maximum(z - 8e-7, 0.0) + 1e-10 * noise
        >>> line = robust_line(z[:700], d[:700], statistics=False)
        >>> BaselineFit.from_line(z, d, 0.9, 700, line).baseline.n_points
        700
        """
        self = cls.__new__(cls)
        self.z, self.d, self.fraction, self.surface = z, d, fraction, None
        self.n_fit, self.line, self.tail = n_fit, line, None
        self.baseline = self._baseline(line)
        return self

    def covers(self, contact_index, surface) -> bool:
        """Whether a fit for ``contact_index`` would take this one's surface and range within 2 %.

        Adding or leaving out a share f of the points at the end of a line fit moves its
        slope by about sqrt(3 f) of its stderr at random (0.25 here), and the range itself
        is only a rule (``fraction``), so such a fit is not redone.

        Parameters
        ----------
        contact_index : int
            The new contact index.
        surface : (float, int) or None
            Its snap-in surface (:func:`snap_in_surface`).

        Returns
        -------
        bool

        Examples
        --------
        >>> z, noise = np.linspace(0.0, 1e-6, 1000), np.random.default_rng(0).normal(size=1000)
        >>> d = 2e-9 + 1e-3 * z + np.maximum(z - 8e-7, 0.0) + 1e-10 * noise
        >>> fit = BaselineFit(z, d, 800, 0.9, None)
        >>> fit.covers(805, None), fit.covers(600, None)
        (True, False)
        """
        n_fit = fit_length(self.z, contact_index, self.fraction)[1]
        return surface == self.surface and abs(n_fit - self.n_fit) <= 0.02 * self.n_fit

    def final(self, select_region=True) -> Baseline:
        """The Baseline with the stderr of its offset and tilt.

        ``select_region``: fit it only where the approach is free (the rule below, or
        the map's tilt inside :func:`map_tilt`); False keeps the range of this fit
        (offset, tilt and noise those of :attr:`baseline`, to the last bit).

        The rule.  A pre-contact force (electrostatic double layer, hydrodynamic drag,
        van der Waals without a snap-in) bends the deflection in the last part of the
        approach; a line through it takes the bend as tilt, and the tilt, removed from
        the whole curve, takes nanometres off the contact branch (a real 4 x 4 map:
        two short approaches 4-13 times the tilt of the others, 2 nm at the contact).
        A free lever's deflection is a straight line in z, so the range is accepted
        while the bend of the line's residual in the half of the range nearer the
        contact (a quadratic coefficient there, the far half free to bend on its own,
        Huber-clipped, stderr widened for correlated residuals:
        :func:`afmid.robust.bend_statistic`) stays
        within TREND_SIGMAS (3) stderr; else the range is shortened
        from the contact end to the next of REGION_SHARES (80 %, 64 %, ... 25 % of its
        z span, at least MIN_REGION_POINTS points) and tested again.  The first range
        that passes is taken; when none does, the shortest (the farthest from the
        contact, so the least of the force) with a warning in the selection's reason.
        A fit with the van der Waals tail column (a snap-in) models its pre-contact
        force already and keeps its range.  On white noise the rule keeps the default
        range in 99.7 % of curves (|t| < 3).

        Parameters
        ----------
        select_region : bool, optional
            Apply the rule (else keep this fit's range).

        Returns
        -------
        Baseline
            With ``selection`` (the candidate ranges and their t) when the rule ran.

        Examples
        --------
        >>> z, noise = np.linspace(0.0, 1e-6, 1000), np.random.default_rng(0).normal(size=1000)
        >>> d = 2e-9 + 1e-3 * z + np.maximum(z - 8e-7, 0.0) + 1e-10 * noise
        >>> BaselineFit(z, d, 800, 0.9, None).final().selection.what
        'baseline region'
        """
        line = self.line
        if line.cov is None:
            line = finish_line(line, self.z[:self.n_fit], self.tail)
        if not select_region or self.tail is not None:
            return self._baseline(line)
        rule = _MAP_TILT.get()
        mapped = None if rule is None else self._map_region(line, rule)
        if mapped is not None:
            return mapped
        z, tried = self.z, []
        reason = (f"every range bends beyond {TREND_SIGMAS:g} stderr: the deflection "
                  "trends over the whole free approach, so the tilt may still hold part "
                  "of a pre-contact force (a longer approach would separate them)")
        for n_fit, current, share in self._candidates(line):
            t = bend_statistic(z[:n_fit], current)
            tried.append((n_fit, current, share, abs(t), abs(t) < TREND_SIGMAS,
                          f"t = {t:+.2f}"))
            if abs(t) < TREND_SIGMAS:
                reason = ("the default range is straight within the noise" if share == 1.0
                          else f"the longer ranges bend toward the contact (|t| >= "
                          f"{TREND_SIGMAS:g}): a pre-contact force; the baseline stops "
                          f"{(z[self.n_fit - 1] - z[n_fit - 1]) * 1e9:.4g} nm earlier")
                break
        return self._chosen_range(line, tried, "line residual does not bend at its contact "
                                  f"end (|t| < {TREND_SIGMAS:g}: quadratic on the near half, "
                                  "stderr widened for correlation)", reason)

    def _candidates(self, line):
        """(n_fit, line, share) of the ranges REGION_SHARES of this fit's range, each line
        with its statistics; the first is this range's ``line``."""
        z, d = self.z, self.d
        span = z[self.n_fit - 1] - z[0]
        yield self.n_fit, line, 1.0
        for share in REGION_SHARES:
            if share >= 1.0:
                continue
            n_fit = int(np.searchsorted(z[:self.n_fit], z[0] + share * span, side="right"))
            if n_fit < MIN_REGION_POINTS:
                return
            current = robust_line(z[:n_fit], d[:n_fit], start=(line.intercept, line.slope),
                                  statistics=False)
            yield n_fit, finish_line(current, z[:n_fit]), share

    def _map_region(self, line, rule) -> Baseline | None:
        """The Baseline of the longest range of REGION_SHARES whose tilt agrees with the
        map's (see :func:`map_tilt`), or None when none does."""
        median, spread, spreads = rule
        tried = []
        for n_fit, current, share in self._candidates(line):
            t = float(abs(current.slope - median) / np.sqrt(
                spread ** 2 + current.slope_stderr ** 2 + 1e-300))
            tried.append((n_fit, current, share, t, t <= spreads, f"{t:.2f} spreads"))
            if t <= spreads:
                return self._chosen_range(
                    line, tried, f"tilt agrees with its map's (median {median:.3g}, spread "
                    f"{spread:.2g}) within {spreads:g} spreads (map tilt correction)",
                    "the longer ranges' tilt disagrees with the map's: a force before the "
                    "contact" if share < 1.0 else "the default range's tilt agrees with the "
                    "map's")
        return None

    def _chosen_range(self, line, tried, criterion, reason) -> Baseline:
        """The Baseline of the last range ``tried`` with the Selection over them; this fit
        moves to that range.  ``tried``: (n_fit, line, share, score, admissible, note)
        per range, in REGION_SHARES order; ``criterion``: what the range passed."""
        z = self.z
        candidates = []
        for n_fit, _, share, score, admissible, note in tried:
            name = f"{share:.0%} of the default range ({(z[n_fit - 1] - z[0]) * 1e9:.4g} nm)"
            candidates.append(Candidate(name, score, admissible, note))
        n_fit, current, share = tried[-1][:3]
        shares = ", ".join(f"{s:.0%}" for s in REGION_SHARES)    # as set now (preprocess)
        selection = Selection("baseline region", candidates[-1].name,
                              f"largest of the ranges {shares} of the free approach "
                              f"whose {criterion}", reason, tuple(candidates))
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


@contextlib.contextmanager
def map_tilt(median, spread, spreads=5.0):
    """Within the block, baselines take the longest free range whose tilt agrees with a map's.

    The curves of one map share their baseline tilt (an optical artefact of the z
    motion) up to a scatter, so a curve whose tilt disagrees with its map's took in a
    force before the contact.  Inside the block, the default baseline (fit_baseline
    without ``fraction``, hence :func:`~afmid.force.prepare` and fit_contact) takes the
    first range of REGION_SHARES (the default range, then 80 % .. 25 % of it, shortened
    from the contact end) whose tilt b agrees with the map's,
    |b - median| <= ``spreads`` sqrt(spread^2 + stderr(b)^2); when none does, the usual
    rule of :meth:`BaselineFit.final`.  A baseline with a van der Waals tail keeps its
    range.  The setting holds for the current thread (a context variable) only.

    Parameters
    ----------
    median : float
        The map's median tilt (m/m).
    spread : float
        Its robust spread (1.4826 x the median absolute deviation of the map's tilts).
    spreads : float, optional
        How many combined spreads a tilt may lie off the median (TILT_SPREADS of
        :func:`afmid.force.batch.check_tilts`).

    Yields
    ------
    None

    Examples
    --------
    >>> z, noise = np.linspace(0.0, 1e-6, 1000), np.random.default_rng(0).normal(size=1000)
    >>> bend = 2e-9 * np.exp((z - 8e-7) / 1e-7)             # a force before the contact
    >>> d = 1e-3 * z + np.maximum(z - 8e-7, 0.0) + np.minimum(bend, 2e-9) + 1e-10 * noise
    >>> with map_tilt(1e-3, 1e-5):
    ...     corrected = fit_baseline(z, d)
    >>> corrected.trimmed, "map tilt correction" in corrected.selection.criterion
    (True, True)
    """
    token = _MAP_TILT.set((float(median), float(spread), float(spreads)))
    try:
        yield
    finally:
        _MAP_TILT.reset(token)


def _tail_column(x, line: RobustLine, surface_z, jump):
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
