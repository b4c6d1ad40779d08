"""Force curves: one approach or retract :class:`Segment`, and the :class:`ForceCurve` of both.

Validated, immutable, SI units (m, N); re-exported by :mod:`afmid.data`.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from .data_base import DataObject, freeze_meta, frozen_array, positive_or_none, same_length
from .errors import DataError
from .plotting import get_axes

__all__ = ["APPROACH", "RETRACT", "Segment", "ForceCurve"]

APPROACH, RETRACT = "approach", "retract"

_MISSING_K = ("give the lever's spring constant (spring_constant=, N/m), or spring_constant="
              "math.inf when z is the tip's depth (a depth-sensing indenter, no lever)")


def _spring_constant_or_none(value, source):
    """None, a positive finite spring constant (N/m), or ``math.inf`` (a rigid sensor).

    DataError (see :func:`~afmid.data_base.positive_or_none`) for anything else.
    """
    # +inf is a rigid force sensor (a nanoindenter's load cell): no deflection at all
    if isinstance(value, (int, float, np.floating)) and not isinstance(value, bool) \
            and math.isinf(value) and value > 0:
        return math.inf
    return positive_or_none(value, "spring constant", source)


def _refuse_rigid_lever(spring_constant, segments, source):
    """DataError when ``spring_constant`` is inf for a segment stored as a deflection."""
    if spring_constant != math.inf:
        return
    for seg in segments:
        if isinstance(seg, Segment) and seg.signal_unit != "N":
            raise DataError(f"spring_constant=inf marks a rigid sensor, but the {seg.name} "
                            f"segment's signal is a deflection in {seg.signal_unit}: a "
                            "lever's signal needs a finite spring constant (N/m)",
                            source=source)


class Segment(DataObject):
    """One approach or retract sweep of a force curve.

    ``z`` is the piezo extension toward the sample (m, increasing on approach).
    The cantilever signal is given in exactly one form: ``deflection`` (m),
    ``deflection_volts`` (V, photodiode) or ``force`` (N); the other forms
    follow from ``invols`` (m/V) and ``spring_constant`` (N/m) when known.

    Parameters
    ----------
    z : array_like
        Piezo extension toward the sample (m), one value per point.
    deflection : array_like, optional
        Cantilever deflection (m).
    deflection_volts : array_like, optional
        Photodiode signal (V).
    force : array_like, optional
        Force on the cantilever (N).
    time : array_like, optional
        Time of each point (s).
    name : str, optional
        'approach' (default) or 'retract'.
    spring_constant : float, optional
        Cantilever spring constant (N/m); ``math.inf`` for a rigid sensor (a
        depth-sensing indenter: the signal is the force, z the tip's depth).
    invols : float, optional
        Inverse optical lever sensitivity (m/V).
    meta : dict, optional
        Source file, detected columns, instrument metadata.

    Raises
    ------
    DataError
        When not exactly one signal form is given, an array is not numeric, finite and
        one-dimensional, the arrays differ in length or hold fewer than
        :data:`~afmid.data_base.MIN_POINTS` points, a constant is not a positive number,
        or ``spring_constant`` is inf for a signal in m or V (a lever's deflection).

    Examples
    --------
    >>> seg = Segment(np.linspace(0, 1e-7, 5), deflection_volts=np.zeros(5), invols=5e-8)
    >>> seg.signal_unit, len(seg), seg.deflection.tolist()
    ('V', 5, [0.0, 0.0, 0.0, 0.0, 0.0])
    """

    __slots__ = ("name", "z", "time", "_signal", "_signal_unit",
                 "spring_constant", "invols")

    def __init__(self, z, deflection=None, *, deflection_volts=None, force=None,
                 time=None, name=APPROACH, spring_constant=None, invols=None, meta=None):
        source = (meta or {}).get("source")
        given = {"deflection": deflection, "deflection_volts": deflection_volts,
                 "force": force}
        given = {k: v for k, v in given.items() if v is not None}
        if len(given) != 1:
            raise DataError("give exactly one of deflection (m), deflection_volts (V) or "
                            f"force (N) for the {name} segment; got {sorted(given) or 'none'}",
                            source=source)
        (kind, signal), = given.items()
        self.name = str(name)
        self.z = frozen_array(z, f"{name} z", source)
        self._signal = frozen_array(signal, f"{name} {kind}", source)
        self.time = None if time is None else frozen_array(time, f"{name} time", source)
        same_length(source, z=self.z, signal=self._signal, time=self.time)
        self._signal_unit = {"deflection": "m", "deflection_volts": "V", "force": "N"}[kind]
        self.spring_constant = _spring_constant_or_none(spring_constant, source)
        _refuse_rigid_lever(self.spring_constant, [self], source)
        self.invols = positive_or_none(invols, "InvOLS", source)
        self._meta = freeze_meta(meta)

    def __len__(self) -> int:
        return len(self.z)

    @property
    def signal_unit(self) -> str:
        """How the file stored the cantilever signal: 'm', 'V' or 'N'."""
        return self._signal_unit

    @property
    def rigid(self) -> bool:
        """True for a rigid sensor (``spring_constant`` inf): no deflection, z is the depth."""
        return self.spring_constant == math.inf

    def _need(self, value, what):
        if value is None:
            raise DataError(f"the {self.name} segment's deflection is stored in "
                            f"{self._signal_unit}; {what} is needed to convert it",
                            source=self.source)
        return value

    @property
    def deflection(self) -> np.ndarray:
        """Cantilever deflection (m)."""
        if self._signal_unit == "m":
            return self._signal
        if self._signal_unit == "V":
            return self._signal * self._need(self.invols, "the InvOLS (invols=, m/V)")
        if self.spring_constant is None:
            raise DataError(f"the {self.name} segment's signal is a force (N); {_MISSING_K}",
                            source=self.source)
        # a rigid sensor (k = inf) does not deflect: F / inf is exactly 0
        return self._signal / self.spring_constant

    @property
    def deflection_volts(self) -> np.ndarray:
        """Photodiode signal (V)."""
        if self._signal_unit == "V":
            return self._signal
        return self.deflection / self._need(self.invols, "the InvOLS (invols=, m/V)")

    @property
    def force(self) -> np.ndarray:
        """Force on the cantilever (N), positive when pushed away from the sample."""
        if self._signal_unit == "N":
            return self._signal
        return self.deflection * self._need(self.spring_constant,
                                            "the spring constant (spring_constant=, N/m)")

    def calibrated(self, *, spring_constant=None, invols=None) -> "Segment":
        """The same measurement with other calibration constants (signal kept as stored).

        Parameters
        ----------
        spring_constant : float, optional
            New spring constant (N/m); None leaves the segment without one.
        invols : float, optional
            New InvOLS (m/V); None leaves the segment without one.

        Returns
        -------
        Segment

        Raises
        ------
        DataError
            When a constant is not a positive number.

        Examples
        --------
        >>> seg = Segment(np.arange(5.0) * 1e-9, deflection_volts=np.ones(5))
        >>> seg.calibrated(invols=2e-8).deflection.tolist()
        [2e-08, 2e-08, 2e-08, 2e-08, 2e-08]
        """
        kwargs = {{"m": "deflection", "V": "deflection_volts", "N": "force"}[self._signal_unit]:
                  self._signal}
        return Segment(self.z, time=self.time, name=self.name,
                       spring_constant=spring_constant, invols=invols,
                       meta=self._meta, **kwargs)

    def to_frame(self) -> pd.DataFrame:
        """The segment as a table: time (if any), z and every signal form that is known.

        Returns
        -------
        pandas.DataFrame
            Columns ``time_s``, ``z_m``, ``deflection_m``, ``deflection_V``, ``force_N``
            (the forms that need a missing constant are left out).

        Examples
        --------
        >>> seg = Segment(np.arange(5.0) * 1e-9, deflection=np.zeros(5), spring_constant=0.1)
        >>> list(seg.to_frame().columns)
        ['z_m', 'deflection_m', 'force_N']
        """
        cols = {"z_m": self.z}
        if self.time is not None:
            cols = {"time_s": self.time, **cols}
        for label, attr in (("deflection_m", "deflection"), ("deflection_V", "deflection_volts"),
                            ("force_N", "force")):
            try:
                cols[label] = getattr(self, attr)
            except DataError:
                pass
        return pd.DataFrame(cols)


class ForceCurve(DataObject):
    """A force-displacement curve: approach and/or retract :class:`Segment`.

    The curve's ``spring_constant`` and ``invols`` are given to both segments.

    Parameters
    ----------
    approach : Segment, optional
        The approach sweep.
    retract : Segment, optional
        The retract sweep.
    spring_constant : float, optional
        Cantilever spring constant (N/m); ``math.inf`` for a rigid sensor (a
        depth-sensing indenter, whose signal is a force in N).
    invols : float, optional
        Inverse optical lever sensitivity (m/V).
    meta : dict, optional
        Source file, detected columns, instrument metadata.

    Raises
    ------
    DataError
        When neither segment is given, a segment is not a :class:`Segment`, a
        constant is not a positive number, or ``spring_constant`` is inf for a
        segment stored as a deflection (m or V).

    Examples
    --------
    >>> z = np.linspace(0, 1e-7, 5)
    >>> curve = ForceCurve(Segment(z, deflection=z / 10), spring_constant=0.1)
    >>> len(curve), [round(float(f) * 1e9, 3) for f in curve.approach.force]
    (5, [0.0, 0.25, 0.5, 0.75, 1.0])
    """

    __slots__ = ("approach", "retract", "spring_constant", "invols")

    def __init__(self, approach=None, retract=None, *, spring_constant=None, invols=None,
                 meta=None):
        source = (meta or {}).get("source")
        if approach is None and retract is None:
            raise DataError("a force curve needs an approach or a retract segment",
                            source=source)
        self.spring_constant = _spring_constant_or_none(spring_constant, source)
        _refuse_rigid_lever(self.spring_constant, [approach, retract], source)
        self.invols = positive_or_none(invols, "InvOLS", source)
        self.approach = self._adopt(approach, APPROACH, source)
        self.retract = self._adopt(retract, RETRACT, source)
        self._meta = freeze_meta(meta)

    def _adopt(self, segment, name, source):
        if segment is None:
            return None
        if not isinstance(segment, Segment):
            raise DataError(f"{name} must be a Segment, got {type(segment).__name__}",
                            source=source)
        seg = segment.calibrated(spring_constant=self.spring_constant, invols=self.invols)
        object.__setattr__(seg, "name", name)
        if source is not None and seg.source is None:
            object.__setattr__(seg, "_meta", freeze_meta({**seg.meta, "source": source}))
        return seg

    @property
    def rigid(self) -> bool:
        """True for a rigid sensor (``spring_constant`` inf): no deflection, z is the depth."""
        return self.spring_constant == math.inf

    @property
    def segments(self) -> list[Segment]:
        """The segments present, approach first."""
        return [s for s in (self.approach, self.retract) if s is not None]

    def __len__(self) -> int:
        return sum(len(s) for s in self.segments)

    def with_calibration(self, *, spring_constant=None, invols=None) -> "ForceCurve":
        """A copy with a new spring constant and/or InvOLS.

        A deflection stored in metres was made with the file's InvOLS, so a new
        InvOLS rescales it by new/old (``meta['invols_file']`` keeps the old);
        a force stored in newtons is rescaled likewise, and a new spring
        constant keeps the measured deflection (force/old k) and changes the force.

        Parameters
        ----------
        spring_constant : float, optional
            New spring constant (N/m); None keeps the curve's.
        invols : float, optional
            New InvOLS (m/V); None keeps the curve's.

        Returns
        -------
        ForceCurve

        Raises
        ------
        DataError
            When a constant is not a positive number.

        Examples
        --------
        >>> z = np.linspace(0, 1e-7, 5)
        >>> curve = ForceCurve(Segment(z, deflection=z), invols=5e-8, spring_constant=0.1)
        >>> new = curve.with_calibration(invols=1e-7)
        >>> round(float(new.approach.deflection[-1] / curve.approach.deflection[-1]), 6)
        2.0
        >>> new.meta["invols_file"]
        5e-08
        """
        spring_constant = _spring_constant_or_none(spring_constant, self.source)
        invols = positive_or_none(invols, "InvOLS", self.source)
        meta = dict(self._meta)
        segments = [self._recalibrated(seg, spring_constant, invols) for seg in self.segments]
        if invols is not None and self.invols is not None:
            meta.setdefault("invols_file", self.invols)
        if spring_constant is not None and self.spring_constant is not None:
            meta.setdefault("spring_constant_file", self.spring_constant)
        by_name = {s.name: s for s in segments}
        return ForceCurve(by_name.get(APPROACH), by_name.get(RETRACT),
                          spring_constant=spring_constant or self.spring_constant,
                          invols=invols or self.invols, meta=meta)

    def _recalibrated(self, seg: Segment, spring_constant, invols) -> Segment:
        signal, unit = seg._signal, seg.signal_unit
        # a rigid sensor's force is its own signal: it never becomes a deflection
        rigid = math.inf in (spring_constant, self.spring_constant)
        if spring_constant is not None and unit == "N" and self.spring_constant is not None \
                and not rigid:
            signal, unit = signal / self.spring_constant, "m"
        if invols is not None and unit != "V" and self.invols is not None:
            signal = signal * (float(invols) / self.invols)
        key = {"m": "deflection", "V": "deflection_volts", "N": "force"}[unit]
        return Segment(seg.z, time=seg.time, name=seg.name, meta=seg.meta, **{key: signal})

    def to_frame(self) -> pd.DataFrame:
        """Both segments as one table, with a ``segment`` column naming each row's sweep.

        Returns
        -------
        pandas.DataFrame
            The columns of :meth:`Segment.to_frame` plus ``segment``.

        Examples
        --------
        >>> z = np.linspace(0, 1e-7, 5)
        >>> curve = ForceCurve(Segment(z, force=z), Segment(z[::-1], force=z, name="retract"))
        >>> curve.to_frame()["segment"].value_counts().to_dict()
        {'approach': 5, 'retract': 5}
        """
        frames = [s.to_frame().assign(segment=s.name) for s in self.segments]
        return pd.concat(frames, ignore_index=True)

    def plot(self, ax=None):
        """Plot force (or deflection, if uncalibrated) against piezo extension.

        Parameters
        ----------
        ax : matplotlib Axes, optional
            Where to draw; a new figure when None.

        Returns
        -------
        matplotlib Axes

        Examples
        --------
        >>> z = np.linspace(0, 1e-7, 5)
        >>> ax = ForceCurve(Segment(z, force=z)).plot()
        >>> ax.get_ylabel()
        'force (nN)'
        >>> import matplotlib.pyplot as plt; plt.close("all")
        """
        ax = get_axes(ax)
        for seg in self.segments:
            try:
                y, label = seg.force * 1e9, "force (nN)"
            except DataError:
                try:
                    y, label = seg.deflection * 1e9, "deflection (nm)"
                except DataError:
                    y, label = seg.deflection_volts, "deflection (V)"
            ax.plot(seg.z * 1e6, y, label=seg.name)
        ax.set_xlabel("z piezo extension (µm)")
        ax.set_ylabel(label)
        ax.legend()
        return ax
