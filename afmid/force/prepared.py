"""One segment of a force curve ready to fit: :func:`prepare` and :class:`PreparedSegment`.

The approach (the retract of a retract-only curve) is the reference: its sign is
checked (:mod:`afmid.force.sweep`), its baseline fitted (:mod:`afmid.force.baseline`)
and its contact point located (:mod:`afmid.force.contact_point`); a :class:`Reference`
holds the three, and :func:`apply_reference` applies them to any segment of the curve::

    deflection d = sign d_raw - d_free(z)        (both segments, the same baseline)
    indentation delta = (z - z_contact) - d      positive in contact
    force      F = k_c d

A rigid sensor (``spring_constant`` inf: a depth-sensing indenter, no lever) is
prepared as a surrogate lever so stiff that its deflection F/k is at most
:data:`RIGID_DEFLECTION_RATIO` of the z travel: the indentation is z - z_contact to
that fraction, and every step written for a lever (baseline, contact point, fit) runs
unchanged on the measured force.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from ..errors import DataError
from ..plotting import get_axes
from ..robust import median
from .baseline import Baseline, baseline_and_contact, fit_baseline
from .contact_point import ContactEstimate
from .sweep import (CONTACT_SIGMAS, MIN_CONTACT_POINTS, CheckedSweep, check_sweep,
                    checked_sweep)

__all__ = ["PreparedSegment", "Reference", "prepare", "prepare_with_companion",
           "companion_of", "reference_from_sweep", "reference_sweep", "segment_of",
           "apply_reference", "lever_stiffness", "RIGID_DEFLECTION_RATIO"]

#: A rigid sensor's surrogate deflection F/k, as a fraction of the z travel at most.
RIGID_DEFLECTION_RATIO = 1e-9


@dataclass(frozen=True, eq=False)
class PreparedSegment:
    """One segment ready to fit: baseline removed, contact point found, indentation computed.

    Parameters
    ----------
    name : {'approach', 'retract'}
        The segment.
    z : numpy.ndarray
        Piezo extension (m), in the segment's own order.
    deflection : numpy.ndarray
        Baseline-corrected deflection (m).
    force : numpy.ndarray or None
        k_c times the deflection (N); None without a spring constant
        (:meth:`require_force` raises then).
    indentation : numpy.ndarray
        delta = (z - contact_z) - deflection (m), positive in contact.
    contact_z : float
        The contact point Z0 (m), from the approach.
    contact_index : int
        The segment's boundary point between contact and non-contact as traversed
        (the first point in contact on the approach, the last one with delta >= 0 on
        the retract).
    baseline : Baseline
        The approach's baseline.
    spring_constant : float or None
        k_c (N/m).
    source : str or None
        The file of the curve.
    contact : ContactEstimate or None
        The approach's contact estimate (None when ``contact_z`` was given).
    sign : int
        -1 when the deflection was negated (``flip_sign=True``).
    warnings : tuple of str
        What a fit should know (e.g. a retract baseline away from the approach's).
    rigid : bool
        True for a rigid sensor (the curve's ``spring_constant`` inf): then
        ``spring_constant`` is the surrogate :func:`lever_stiffness`.

    Examples
    --------
    >>> from afmid.force.example import example_tilted_curve
    >>> curve = example_tilted_curve()     # baseline 2 nm + 0.001 z, contact at 800 nm
    >>> z, d = curve.approach.z, curve.approach.deflection
    >>> prepared = prepare(curve)
    >>> bool(prepared.in_contact.sum() == len(z) - prepared.contact_index)
    True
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
    rigid: bool = False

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
        """The force (N), or DataError naming the curve when the spring constant is missing.

        Returns
        -------
        numpy.ndarray

        Raises
        ------
        DataError
            Without a spring constant.

        Examples
        --------
        >>> from afmid.force.example import example_tilted_curve
        >>> prepared = prepare(example_tilted_curve(retract=False))
        >>> prepared.require_force().shape
        (1000,)
        """
        if self.force is None:
            raise DataError(f"the spring constant is missing: the {self.name} force cannot be "
                            "computed (read the curve with spring_constant=..., N/m)",
                            source=self.source)
        return self.force

    def to_dict(self) -> dict:
        """The scalars (JSON-able): contact point, baseline, counts, warnings; no arrays.

        Returns
        -------
        dict

        Examples
        --------
        >>> from afmid.force.example import example_tilted_curve
        >>> prepared = prepare(example_tilted_curve(retract=False))
        >>> prepared.to_dict()["name"]
        'approach'
        """
        return {"name": self.name, "source": None if self.source is None else str(self.source),
                "contact_z": float(self.contact_z), "contact_index": int(self.contact_index),
                "n_points": int(len(self.z)), "n_in_contact": int(self.in_contact.sum()),
                "spring_constant": self.spring_constant, "sign": int(self.sign),
                "baseline": self.baseline.to_dict(),
                "contact": None if self.contact is None else self.contact.to_dict(),
                "warnings": list(self.warnings)}

    def to_frame(self):
        """The arrays as a DataFrame: z, deflection, indentation (m), in_contact, force (N).

        Returns
        -------
        pandas.DataFrame
            ``force_N`` only with a spring constant.

        Examples
        --------
        >>> from afmid.force.example import example_tilted_curve
        >>> prepared = prepare(example_tilted_curve(retract=False))
        >>> list(prepared.to_frame().columns)
        ['z_m', 'deflection_m', 'indentation_m', 'in_contact', 'force_N']
        """
        import pandas as pd
        cols = {"z_m": self.z, "deflection_m": self.deflection,
                "indentation_m": self.indentation, "in_contact": self.in_contact}
        if self.force is not None:
            cols["force_N"] = self.force
        return pd.DataFrame(cols)

    def plot(self, ax=None):
        """Raw deflection with the fitted baseline and the contact point (nm vs nm).

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Where to draw (default: a new figure).

        Returns
        -------
        matplotlib.axes.Axes

        Examples
        --------
        >>> import matplotlib
        >>> matplotlib.use("Agg")
        >>> from afmid.force.example import example_tilted_curve
        >>> prepared = prepare(example_tilted_curve(retract=False))
        >>> prepared.plot().get_xlabel()
        'z piezo extension (nm)'
        """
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
class Reference:
    """What the reference sweep gives every segment of a curve: sign, baseline, contact point.

    Parameters
    ----------
    sign : int
        -1 when the deflection is negated, else +1.
    baseline : Baseline
        The reference sweep's baseline.
    contact : ContactEstimate or None
        Its contact estimate (None when the contact point was given).
    contact_z : float
        The contact point Z0 (m).

    Examples
    --------
    >>> from afmid.force.example import example_tilted_curve
    >>> curve = example_tilted_curve()     # baseline 2 nm + 0.001 z, contact at 800 nm
    >>> z, d = curve.approach.z, curve.approach.deflection
    >>> reference = reference_from_sweep(z, d, "approach")
    >>> reference.sign, reference.contact.kind
    (1, 'smooth')
    """
    sign: int
    baseline: Baseline
    contact: ContactEstimate | None
    contact_z: float


def reference_from_sweep(z, signal, name, *, contact_z=None, flip_sign=False,
                         source=None) -> Reference:
    """Sign, baseline and contact point from one sweep (approach preferred).

    Works in the signal's own unit; Z0 of an adhesive contact needs metres.  A retract
    used as the reference is reversed so that it runs toward the sample like an approach.

    Parameters
    ----------
    z, signal : array_like
        Piezo extension (m) and deflection (m or V) of the sweep, in time order.
    name : {'approach', 'retract'}
        The segment.
    contact_z : float, optional
        The contact point (m) instead of the detected one.
    flip_sign : bool, optional
        Negate the deflection.
    source : str or Path, optional
        The file of the curve, named in errors.

    Returns
    -------
    Reference

    Raises
    ------
    DataError
        As :func:`~afmid.force.sweep.checked_sweep` and
        :func:`~afmid.force.baseline.fit_baseline`, and for a ``contact_z`` outside the
        sweep or leaving no baseline.

    Examples
    --------
    >>> from afmid.force.example import example_tilted_curve
    >>> curve = example_tilted_curve()     # baseline 2 nm + 0.001 z, contact at 800 nm
    >>> z, d = curve.approach.z, curve.approach.deflection
    >>> round(reference_from_sweep(z, d, "approach").baseline.tilt, 4)
    0.001
    """
    return _reference(checked_sweep(z, signal, name, flip_sign, source), contact_z)


def _reference(sweep: CheckedSweep, contact_z) -> Reference:
    """Baseline and contact point of a checked sweep (``contact_z`` given or detected)."""
    z, signal, name, source = sweep.z, sweep.signal, sweep.name, sweep.source
    if contact_z is None:
        baseline, contact = baseline_and_contact(z, signal, source=source, refine=True)
        if name == "retract":       # indices back to the retract's own order
            last = len(z) - 1
            contact = replace(contact, index=last - contact.index,
                              threshold_index=last - contact.threshold_index)
        return Reference(sweep.sign, baseline, contact, contact.z)
    index = int(np.searchsorted(z, float(contact_z)))
    if not MIN_CONTACT_POINTS <= index < len(z):
        raise DataError(f"contact_z = {contact_z:.4g} m lies outside the {name} sweep's z range "
                        f"[{z[0]:.4g}, {z[-1]:.4g}] m or leaves no baseline", source=source)
    baseline = fit_baseline(z, signal, contact_index=index, source=source)
    return Reference(sweep.sign, baseline, None, float(contact_z))


def prepare(curve, segment="approach", *, contact_z=None, flip_sign=False) -> PreparedSegment:
    """Baseline-corrected deflection, force and indentation of one segment of ``curve``.

    The baseline (offset and tilt) and the contact point come from the approach (the
    retract of a retract-only curve), and the same baseline is applied to the retract:
    the tilt is an optical artefact of the z motion.

    Parameters
    ----------
    curve : afmid.ForceCurve
        The curve, its deflection in metres.
    segment : {'approach', 'retract'}, optional
        The segment to prepare.
    contact_z : float, optional
        The contact point (m) instead of the detected one.
    flip_sign : bool, optional
        Negate the deflection of a curve whose deflection falls in contact.

    Returns
    -------
    PreparedSegment

    Raises
    ------
    DataError
        Naming the curve, for: a missing segment, non-monotonic z, a deflection that
        falls in contact (the sign looks inverted) without ``flip_sign``, a curve that
        never leaves its baseline, fewer than 10 points in contact, and a deflection
        that cannot be had in metres (volts without InvOLS).

    Examples
    --------
    >>> from afmid.force.example import example_tilted_curve
    >>> curve = example_tilted_curve()     # baseline 2 nm + 0.001 z, contact at 800 nm
    >>> prepared = prepare(curve)
    >>> bool(abs(prepared.contact_z - 8e-7) < 1e-8), prepared.force is not None
    (True, True)
    """
    seg = segment_of(curve, segment)
    sweep = reference_sweep(curve, flip_sign)
    return apply_reference(curve, seg, _reference(sweep, contact_z))


def prepare_with_companion(curve, segment="approach", *, contact_z=None,
                           require_force=False):
    """(prepared, companion): a segment and the other one, with one baseline and contact.

    ``prepare(curve, segment, contact_z=contact_z)`` and the other segment prepared with
    the same baseline and contact point, as :func:`prepare` of that segment with the
    same ``contact_z`` gives them; the reference sweep is checked and its baseline
    fitted once.

    Parameters
    ----------
    curve, segment, contact_z
        As :func:`prepare`.
    require_force : bool, optional
        DataError for a missing spring constant before the companion is prepared
        (see :meth:`PreparedSegment.require_force`).

    Returns
    -------
    (PreparedSegment, PreparedSegment or None)
        The companion is None when the curve has no other segment or it cannot be
        prepared (:func:`companion_of`).

    Raises
    ------
    DataError
        As :func:`prepare`.

    Examples
    --------
    >>> from afmid.force.example import example_tilted_curve
    >>> curve = example_tilted_curve()     # baseline 2 nm + 0.001 z, contact at 800 nm
    >>> prepared, companion = prepare_with_companion(curve)
    >>> companion.name, companion.baseline is prepared.baseline
    ('retract', True)
    """
    seg = segment_of(curve, segment)
    sweep = reference_sweep(curve, False)
    reference = _reference(sweep, contact_z)
    prepared = apply_reference(curve, seg, reference)
    if require_force:
        prepared.require_force()
    return companion_of(curve, prepared, reference)


def companion_of(curve, prepared, reference):
    """(prepared, companion): the segment other than ``prepared``, with its reference.

    The other segment gets the same baseline and contact point without detecting them
    again.  The companion only adds adhesion, pull-off or pull-in to a fit of
    ``prepared``, so a companion that cannot be prepared (e.g. a retract whose contact
    the stale sensitivity of a hard reference hides) is left out, None, with a warning
    on ``prepared`` saying why, rather than failing the fit.

    Parameters
    ----------
    curve : afmid.ForceCurve
    prepared : PreparedSegment
        One segment of ``curve``, prepared with ``reference``.
    reference : Reference

    Returns
    -------
    (PreparedSegment, PreparedSegment or None)
        ``prepared`` (with the warning when the companion is left out) and the
        companion (None without another segment).

    Examples
    --------
    >>> from afmid.force.example import example_tilted_curve
    >>> curve = example_tilted_curve()     # baseline 2 nm + 0.001 z, contact at 800 nm
    >>> z, d = curve.approach.z, curve.approach.deflection
    >>> reference = reference_from_sweep(z, d, "approach")
    >>> prepared = apply_reference(curve, curve.approach, reference)
    >>> companion_of(curve, prepared, reference)[1].name
    'retract'
    """
    other = curve.retract if prepared.name == "approach" else curve.approach
    if other is None:
        return prepared, None
    shared = Reference(reference.sign, reference.baseline, None, reference.contact_z)
    try:
        return prepared, apply_reference(curve, other, shared)
    except DataError as exc:
        note = (f"the {other.name} is left out ({exc.reason}): no "
                f"{'adhesion force or pull-off' if other.name == 'retract' else 'pull-in'}")
        return replace(prepared, warnings=prepared.warnings + (note,)), None


def segment_of(curve, segment):
    """The segment named ``segment`` of ``curve``.

    Parameters
    ----------
    curve : afmid.ForceCurve
    segment : {'approach', 'retract'}

    Returns
    -------
    afmid.Segment

    Raises
    ------
    DataError
        For another name, or a segment the curve does not have.

    Examples
    --------
    >>> from afmid.force.example import example_tilted_curve
    >>> curve = example_tilted_curve()     # baseline 2 nm + 0.001 z, contact at 800 nm
    >>> segment_of(curve, "retract").name
    'retract'
    """
    if segment not in ("approach", "retract"):
        raise DataError(f"segment must be 'approach' or 'retract', got {segment!r}",
                        source=curve.source)
    seg = getattr(curve, segment)
    if seg is None:
        raise DataError(f"the curve has no {segment} segment", source=curve.source)
    return seg


def reference_sweep(curve, flip_sign) -> CheckedSweep:
    """The checked reference sweep of ``curve``: its approach, else its retract.

    Parameters
    ----------
    curve : afmid.ForceCurve
    flip_sign : bool
        Negate the deflection.

    Returns
    -------
    CheckedSweep

    Raises
    ------
    DataError
        As :func:`~afmid.force.sweep.checked_sweep`.

    Examples
    --------
    >>> from afmid.force.example import example_tilted_curve
    >>> curve = example_tilted_curve()     # baseline 2 nm + 0.001 z, contact at 800 nm
    >>> reference_sweep(curve, False).name
    'approach'
    """
    ref_seg = curve.approach if curve.approach is not None else curve.retract
    return checked_sweep(ref_seg.z, _deflection(curve, ref_seg), ref_seg.name, flip_sign,
                         curve.source)


def lever_stiffness(curve):
    """The spring constant (N/m) the fit works with: the curve's, or a rigid sensor's surrogate.

    For ``spring_constant`` inf the surrogate is max|F| / (RIGID_DEFLECTION_RATIO z
    travel), over every segment: its deflection is negligible beside any indentation.

    Parameters
    ----------
    curve : afmid.ForceCurve

    Returns
    -------
    float or None
        None when the curve has no spring constant.

    Examples
    --------
    >>> import math
    >>> from afmid import ForceCurve, Segment
    >>> z = np.linspace(0.0, 1e-6, 20)
    >>> curve = ForceCurve(Segment(z, force=z * 2.0), spring_constant=math.inf)
    >>> round(float(lever_stiffness(curve)) / 1e9, 9)      # 2e-6 N over 1e-6 m, times 1e9
    2.0
    """
    k = curve.spring_constant
    if k != math.inf:
        return k
    force = max(float(np.max(np.abs(seg.force))) for seg in curve.segments)
    travel = max(float(np.ptp(seg.z)) for seg in curve.segments)
    if not (force > 0 and travel > 0):
        return 1.0          # nothing to scale: the baseline check names the flat curve
    return force / (RIGID_DEFLECTION_RATIO * travel)


def _deflection(curve, seg):
    """The segment's deflection (m), a rigid sensor's through its surrogate lever."""
    if curve.spring_constant != math.inf:
        return seg.deflection
    return np.asarray(seg.force, dtype=float) / lever_stiffness(curve)


def apply_reference(curve, seg, ref: Reference) -> PreparedSegment:
    """``seg`` of ``curve`` with the reference's sign, baseline and contact point applied.

    Parameters
    ----------
    curve : afmid.ForceCurve
    seg : afmid.Segment
        A segment of ``curve``.
    ref : Reference
        From the curve's reference sweep.

    Returns
    -------
    PreparedSegment

    Raises
    ------
    DataError
        For a segment whose z does not run one way, or with fewer than 10 points in
        contact (with a hint when the sensitivity looks too large).

    Examples
    --------
    >>> from afmid.force.example import example_tilted_curve
    >>> curve = example_tilted_curve()     # baseline 2 nm + 0.001 z, contact at 800 nm
    >>> z, d = curve.approach.z, curve.approach.deflection
    >>> reference = reference_from_sweep(z, d, "approach")
    >>> apply_reference(curve, curve.retract, reference).name
    'retract'
    """
    source = curve.source
    ref_seg = curve.approach if curve.approach is not None else curve.retract
    if seg is not ref_seg:
        check_sweep(seg.z, seg.name, source=source)
    z = np.asarray(seg.z, dtype=float)
    deflection = ref.sign * _deflection(curve, seg) - ref.baseline.evaluate(z)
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
    k = lever_stiffness(curve)
    warnings = _retract_offset_warning(seg.name, z, deflection, ref)
    return PreparedSegment(name=seg.name, z=z, deflection=deflection,
                           force=None if k is None else deflection * k,
                           indentation=indentation, contact_z=float(ref.contact_z),
                           contact_index=int(contact_index), baseline=ref.baseline,
                           spring_constant=k, source=source, contact=ref.contact,
                           sign=ref.sign, warnings=warnings,
                           rigid=curve.spring_constant == math.inf)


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
    level = median(free[-max(len(free) // 4, MIN_CONTACT_POINTS):])
    away = np.flatnonzero(np.abs(free - level) > CONTACT_SIGMAS * noise)
    free = free[away[-1] + 1:] if away.size else free
    if len(free) < MIN_CONTACT_POINTS:
        return ()
    shift = median(free)
    # beyond one noise sigma it biases adhesion forces more than the noise does; the
    # median's own scatter (1.25 sigma/sqrt(n)) must not trigger it on short segments
    if abs(shift) <= max(noise, 5.0 * 1.25 * noise / np.sqrt(len(free))):
        return ()
    return (f"the retract's free part sits {shift:.3g} m off the approach baseline "
            f"({abs(shift) / noise:.1f} noise sigmas: drift or hysteresis); retract forces "
            "include this offset",)
