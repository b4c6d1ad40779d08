"""Quasi-static force curve: a cantilever of stiffness k_c driven against a contact law.

The scanner position Z (m, increasing toward the sample) sets the cantilever base;
the tip sits where the lever force balances the interaction (physics.md section 2)::

    F = k_c d,     delta = (Z - Z0) - d     =>     Z = Z0 + delta + F(delta)/k_c

with d the deflection (positive when pushed away from the sample) and Z0
(``contact_z``) the scanner position at which the undeformed tip and sample touch
(delta = 0).  Along the contact law's path the equilibrium Z(path) is explicit, so
no root finding is needed: the tip follows the path while Z increases (approach) and
jumps, at constant Z, to the next point with the same Z where Z(path) turns back
(dZ/d(path) = 0, equivalently dF/d(delta) = -k_c).  The retract sweep starts from the
state where the approach ended and runs the path backwards.  The jump-in (pull-in)
and jump-out (pull-off) points therefore depend on k_c (seed Fig. 7), and so does
the hysteresis between them.

The fits go the other way, from Z to delta: for the power-law indenters the lever
balance delta + F(delta)/k_c = Z - Z0 is solved by Newton steps
(:func:`power_law_equilibrium`, one curve or a stack of them row by row, with the law
and its slope from :func:`power_law_terms`), the one solve the per-curve and the
stacked fits (afmid.force.laws, afmid.force.vectorised) share.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..data import ForceCurve, Segment
from .contact_law import ContactLaw, follow_stable_states, state_at

__all__ = ["Sweep", "Jump", "QuasiStaticCurve", "simulate_force_curve", "to_force_curve",
           "power_law_terms", "power_law_equilibrium"]

_FIELDS = ("delta", "force", "a", "path")
_STATE = ("delta", "force", "a")


@dataclass(frozen=True, eq=False)
class Sweep:
    """One sweep of the simulated curve, in the order it is traversed (all SI).

    Built by :func:`simulate_force_curve`; every array has one entry per scanner
    position.

    Parameters
    ----------
    z : numpy.ndarray
        Scanner position (m).
    deflection : numpy.ndarray
        Cantilever deflection F/k_c (m).
    force : numpy.ndarray
        Load on the tip (N), positive when repulsive.
    indentation : numpy.ndarray
        delta (m); minus the gap to the contact point out of contact.
    contact_radius : numpy.ndarray
        a (m), 0 out of contact.
    in_contact : numpy.ndarray of bool
        Whether the tip touches the sample.

    Examples
    --------
    >>> import numpy as np
    >>> from afmid.models.contact import ContactLaw
    >>> curve = simulate_force_curve(ContactLaw("jkr", 1e6, 20e-9, w=0.02), 1.0,
    ...                              np.linspace(-60e-9, 20e-9, 161))
    >>> float(curve.approach.z[0]), float(curve.retract.z[0])      # the retract runs back
    (-6e-08, 2e-08)
    """

    z: np.ndarray               # scanner position (m)
    deflection: np.ndarray      # cantilever deflection F/k_c (m)
    force: np.ndarray           # load on the tip (N), positive when repulsive
    indentation: np.ndarray     # delta (m); minus the gap to the contact point out of contact
    contact_radius: np.ndarray  # a (m), 0 out of contact
    in_contact: np.ndarray      # bool


@dataclass(frozen=True, eq=False)
class Jump:
    """A loss of equilibrium: the tip jumps at constant scanner position ``z``.

    Parameters
    ----------
    z : float
        Scanner position of the jump (m).
    force_before, force_after : float
        Load on the tip (N) just before and just after it.
    indentation_before, indentation_after : float
        Indentation delta (m) before and after (minus the gap out of contact).
    contact_radius_before, contact_radius_after : float
        Contact radius a (m) before and after.
    spring_constant : float
        The lever's k_c (N/m).

    Examples
    --------
    >>> import numpy as np
    >>> from afmid.models.contact import ContactLaw
    >>> curve = simulate_force_curve(ContactLaw("jkr", 1e6, 20e-9, w=0.02), 1.0,
    ...                              np.linspace(-60e-9, 20e-9, 161))
    >>> jump = curve.pull_off
    >>> round(jump.force_before * 1e9, 3), round(jump.deflection_change * 1e9, 3)   # nN, nm
    (-1.096, 1.096)
    """

    z: float
    force_before: float
    force_after: float
    indentation_before: float
    indentation_after: float
    contact_radius_before: float
    contact_radius_after: float
    spring_constant: float

    @property
    def deflection_change(self) -> float:
        """Jump of the cantilever deflection (m): (F_after - F_before)/k_c."""
        return (self.force_after - self.force_before) / self.spring_constant


@dataclass(frozen=True, eq=False)
class QuasiStaticCurve:
    """Result of :func:`simulate_force_curve`.

    ``pull_in`` is the first jump on approach, ``pull_off`` the first on retract (None
    when the sweep has none, e.g. a lever stiffer than every negative slope of the law).
    ``pull_off.force_before`` is the force at which the tip leaves: the load-controlled
    pull-off for a soft lever, less adhesive for a stiff one, which follows the neck past
    the force minimum; ``retract.force.min()`` is the adhesion force as usually read.

    Parameters
    ----------
    approach, retract : Sweep
        The two sweeps, each in the order it is traversed.
    spring_constant : float
        The lever's k_c (N/m).
    contact_z : float
        Z0 (m), where delta = 0.
    law : ContactLaw
        The tip-sample interaction simulated.
    pull_in, pull_off : Jump or None
        The first jump on approach and on retract.

    Examples
    --------
    >>> import numpy as np
    >>> from afmid.models.contact import ContactLaw
    >>> curve = simulate_force_curve(ContactLaw("jkr", 1e6, 20e-9, w=0.02), 1.0,
    ...                              np.linspace(-60e-9, 20e-9, 161))
    >>> float(curve.pull_in.z), round(float(curve.retract.force.min()) * 1e9, 3)
    (0.0, -1.885)
    """

    approach: Sweep
    retract: Sweep
    spring_constant: float
    contact_z: float
    law: ContactLaw
    pull_in: Jump | None
    pull_off: Jump | None


def simulate_force_curve(law: ContactLaw, spring_constant, z, *, contact_z=0.0,
                         branch_points=1500) -> QuasiStaticCurve:
    """Quasi-static approach and retract of a cantilever (``spring_constant`` N/m) over ``law``.

    ``z`` are the scanner positions (m) at which both sweeps are sampled, in any order;
    the approach visits them increasing, the retract decreasing.  The approach starts out
    of contact.  Vectorised: the law is sampled once along its path and interpolated
    linearly.

    Parameters
    ----------
    law : ContactLaw
        The tip-sample interaction.
    spring_constant : float
        The lever's k_c (N/m), > 0.
    z : array_like
        Scanner positions (m), at least two distinct.
    contact_z : float, optional
        Z0 (m), where delta = 0.
    branch_points : int, optional
        Points the law's path is sampled at.

    Returns
    -------
    QuasiStaticCurve
        Both sweeps and their jumps.

    Raises
    ------
    ValueError
        When ``spring_constant`` is not a positive finite number, ``z`` holds fewer
        than two distinct finite positions, or the law does not reach the deepest Z.

    Examples
    --------
    >>> import numpy as np
    >>> from afmid.models.contact import ContactLaw
    >>> curve = simulate_force_curve(ContactLaw("jkr", 1e6, 20e-9, w=0.02), 1.0,
    ...                              np.linspace(-60e-9, 20e-9, 161))
    >>> len(curve.approach.z), round(curve.pull_off.force_before * 1e9, 3)
    (161, -1.096)
    """
    k = float(spring_constant)
    if not np.isfinite(k) or k <= 0:
        raise ValueError(f"spring_constant must be a positive finite number (N/m), got {k}")
    z_up = np.sort(np.asarray(z, dtype=float).ravel())
    if len(z_up) < 2 or not np.all(np.isfinite(z_up)) or z_up[-1] == z_up[0]:
        raise ValueError("z needs at least two distinct finite positions")
    relative = z_up - float(contact_z)
    path = _covering_branch(law, k, relative[0], relative[-1], branch_points)
    path["Z"] = path["delta"] + path["force"] / k
    index, weight = follow_stable_states(path["Z"], relative)
    approach = _sweep(path, index, weight, z_up, k)
    pull_in = _first_jump(path["Z"], path, k, contact_z, reached=relative[-1])

    back = _reversed_up_to(path, index[-1], weight[-1])
    index, weight = follow_stable_states(-back["Z"], -relative[::-1])
    retract = _sweep(back, index, weight, z_up[::-1], k)
    pull_off = _first_jump(-back["Z"], back, k, contact_z, reached=-relative[0], sign=-1.0)
    return QuasiStaticCurve(approach, retract, k, float(contact_z), law, pull_in, pull_off)


def _covering_branch(law, k, z_low, z_high, n):
    """The law's path sampled far enough out and deep enough in for Z in [z_low, z_high]."""
    margin = 0.02 * (z_high - z_low)
    # out of contact the force is attractive, so Z <= delta there: this gap suffices
    gap = max(law.contact_point[0] - z_low, 0.0) + margin
    depth = max(z_high, 0.0) + margin
    for _ in range(40):
        path = law.branch(n, max_indentation=depth, max_gap=gap)
        Z = path["delta"] + path["force"] / k
        if Z[-1] >= z_high and Z[-1] > Z[-2]:      # ends on a stable, rising part
            return path
        depth *= 2.0
    raise ValueError(f"{law!r} does not reach Z = {z_high:g} m within {depth:g} m of indentation")


def _sweep(path, index, weight, z, k):
    force = state_at(path["force"], index, weight)
    return Sweep(z=z, deflection=force / k, force=force,
                 indentation=state_at(path["delta"], index, weight),
                 contact_radius=state_at(path["a"], index, weight),
                 in_contact=state_at(path["path"], index, weight) > 0)


def _reversed_up_to(path, index, weight):
    """The path from its start to the state (index, weight), reversed for the retract."""
    keys = _FIELDS + ("Z",)
    return {key: np.append(path[key][:index], state_at(path[key], index, weight))[::-1]
            for key in keys}


def _first_jump(control, path, k, contact_z, *, reached, sign=1.0):
    """First fold of ``control`` (swept upwards) below ``reached``, as a Jump, or None.

    The fold position comes from a parabola through the three samples around the local
    maximum, so the pull-off force is accurate to second order in the grid spacing.
    """
    envelope = np.maximum.accumulate(control)
    behind = control < envelope - 1e-12 * np.max(np.abs(control))
    edges = np.diff(behind.astype(np.int8))
    starts, ends = np.flatnonzero(edges == 1) + 1, np.flatnonzero(edges == -1) + 1
    if len(starts) == 0 or len(ends) == 0 or starts[0] < 2:
        return None
    top, land = starts[0] - 1, ends[0]
    fold_control, before = _vertex(control, top, path)
    if fold_control > reached:
        return None
    low, high = control[land - 1], control[land]
    after = {key: state_at(path[key], land, np.clip((fold_control - low) / (high - low), 0.0, 1.0))
             for key in _STATE}
    return Jump(z=float(contact_z + sign * fold_control),
                force_before=float(before["force"]), force_after=float(after["force"]),
                indentation_before=float(before["delta"]),
                indentation_after=float(after["delta"]),
                contact_radius_before=float(before["a"]), contact_radius_after=float(after["a"]),
                spring_constant=k)


def _vertex(control, top, path):
    """Maximum of ``control`` near sample ``top`` and the state there.

    A parabola in the path parameter through the three samples around ``top`` places the
    fold between samples, so the jump force is accurate to second order in the spacing.
    A fold at the point of contact is a corner of the path, taken as it is.
    """
    window = slice(top - 1, top + 2)
    t = path["path"][window]
    if len(set(t > 0)) > 1:
        return control[top], {key: path[key][top] for key in _STATE}
    slope, curvature = _divided_differences(t, control[window])
    vertex = t[1] if curvature >= 0 else float(np.clip(   # t decreases on the retract
        0.5 * (t[0] + t[1]) - slope / (2.0 * curvature), t.min(), t.max()))

    def quadratic(q):
        q_slope, q_curvature = _divided_differences(t, q[window])
        return q[top - 1] + (vertex - t[0]) * (q_slope + q_curvature * (vertex - t[1]))

    return quadratic(control), {key: quadratic(path[key]) for key in _STATE}


def _divided_differences(t, q):
    """First and second divided differences of three samples (Newton form of the parabola)."""
    first = (q[1] - q[0]) / (t[1] - t[0])
    return first, ((q[2] - q[1]) / (t[2] - t[1]) - first) / (t[2] - t[0])


def to_force_curve(result: QuasiStaticCurve, *, noise=0.0, rng=None, meta=None) -> ForceCurve:
    """The simulated curve as an :class:`afmid.ForceCurve` (deflection in m, spring constant set).

    Parameters
    ----------
    result : QuasiStaticCurve
        A simulated curve (:func:`simulate_force_curve`).
    noise : float, optional
        Standard deviation (m) of white Gaussian deflection noise, >= 0.
    rng : numpy.random.Generator, int or None, optional
        Where the noise is drawn from (a seed is accepted).
    meta : mapping, optional
        Entries added to the curve's meta.

    Returns
    -------
    afmid.ForceCurve
        Segments 'approach' and 'retract' (Z and deflection in m), the lever's spring
        constant, and meta saying it is simulated and from which law.

    Raises
    ------
    ValueError
        When ``noise`` is negative or not finite.

    Examples
    --------
    >>> import numpy as np
    >>> from afmid.models.contact import ContactLaw
    >>> curve = simulate_force_curve(ContactLaw("jkr", 1e6, 20e-9, w=0.02), 1.0,
    ...                              np.linspace(-60e-9, 20e-9, 161))
    >>> data = to_force_curve(curve, noise=1e-10, rng=0, meta={"sample": "PDMS"})
    >>> data
    <ForceCurve 322 points from simulated jkr force curve>
    >>> data.spring_constant, data.meta["simulated"], data.meta["sample"]
    (1.0, True, 'PDMS')
    """
    noise = float(noise)
    if not np.isfinite(noise) or noise < 0:
        raise ValueError(f"noise must be a non-negative deflection (m), got {noise}")
    rng = np.random.default_rng(rng)
    segments = [Segment(sweep.z, deflection=sweep.deflection
                        + noise * rng.standard_normal(len(sweep.z)), name=name)
                for sweep, name in ((result.approach, "approach"), (result.retract, "retract"))]
    info = {"source": f"simulated {result.law.model} force curve", "simulated": True,
            "contact_law": repr(result.law), "contact_z": result.contact_z,
            "deflection_noise": noise, **dict(meta or {})}
    return ForceCurve(*segments, spring_constant=result.spring_constant, meta=info)


# --------------------------------------------------------------------------- power law and lever

def power_law_terms(delta, coefficient, exponent):
    """The power-law indenter g = c delta^n per unit E* (F = E* g) and its slope dg/d delta.

    The one formulation the per-curve and the stacked fits share (``hertz_force`` and
    its kin give the same law; this form keeps the slope, which the fits need, from the
    same power): both from delta^(n - 1), zero for delta <= 0.

    Parameters
    ----------
    delta : array_like
        Indentation (m), any shape (rows of a stack too).
    coefficient : float
        c, so that F = E* c delta^n: (4/3) sqrt(R) for a sphere, (2/pi) tan(alpha) for a
        cone, tan(alpha)/sqrt(2) for a pyramid (``hertz_force(1.0, 1.0, R)`` and so on).
    exponent : float
        n: 1.5 (sphere) or 2 (cone, pyramid); any other n through a general power.

    Returns
    -------
    (numpy.ndarray, numpy.ndarray)
        g (m^2) and dg/d delta (m), the shape of ``delta``.

    Examples
    --------
    >>> import numpy as np
    >>> g, slope = power_law_terms(np.array([-1e-9, 4e-9]), 2.0, 1.5)
    >>> np.allclose(g, [0.0, 2.0 * 4e-9 ** 1.5]), np.allclose(slope, [0.0, 3.0 * 4e-9 ** 0.5])
    (True, True)
    """
    positive = np.maximum(delta, 0.0)
    # delta^(n - 1): a square root for the sphere, the indentation itself for n = 2
    power = (np.sqrt(positive) if exponent == 1.5 else positive if exponent == 2.0
             else np.power(positive, exponent - 1.0))
    return coefficient * positive * power, (exponent * coefficient) * power


_EQUILIBRIUM_TOLERANCE = 1e-13      # relative to the largest target of a row
_EQUILIBRIUM_STEPS = 60


def power_law_equilibrium(target, alpha, exponent, *, per_row=None, start=None):
    """delta with delta + alpha delta^n = target: a lever on a power-law contact.

    The lever has stiffness k, the contact F = E* c delta^n: alpha = E* c / k and
    target = z - z0 - F_0/k > 0.

    h(delta) = delta + alpha delta^n - target is convex and increasing for delta >= 0:
    from any start >= 0 the first Newton step lands above the root and the next ones
    descend to it, so ``start`` (the solution at nearby parameters, as an optimiser asks
    for) saves most of them; without it the start is the smaller of two upper bounds,
    target and (target/alpha)^(1/n).  Newton's error contracts as e' = h''/(2 h') e^2:
    once the next correction is predicted below the tolerance (twice over, h'' taken
    where the step ends) the step just taken is the last one needed; the tolerance is
    1e-13 of the row's largest target.

    Parameters
    ----------
    target : numpy.ndarray
        The targets (m, > 0), 1-D: one row, or with ``per_row`` the rows one after
        another (a stack of curves, only the points in contact of each).
    alpha : float or numpy.ndarray
        E* c / k (m^(1 - n)); one per row with ``per_row``.
    exponent : float
        n: 1.5 (sphere) or 2 (cone, pyramid).
    per_row : numpy.ndarray of int, optional
        The number of targets of each row (rows without any are skipped); each row
        stops at its own tolerance, the others go on (the stacked fits).
    start : numpy.ndarray, optional
        Start values (m, >= 0), the shape of ``target``.

    Returns
    -------
    numpy.ndarray
        delta (m), the shape of ``target``.

    Examples
    --------
    >>> import numpy as np
    >>> delta = power_law_equilibrium(np.array([1e-9, 4e-9]), 1e4, 1.5)
    >>> np.allclose(delta + 1e4 * delta ** 1.5, [1e-9, 4e-9], rtol=1e-12, atol=0)
    True
    """
    if per_row is not None:
        return _rows(target, np.asarray(per_row), np.asarray(alpha, float), exponent, start)
    # one row, in place: few temporaries per step on a few hundred points, and no per-row
    # bookkeeping (the per-curve fit solves one row some ten times a fit)
    alpha, n = float(alpha), exponent
    delta = _upper_start(target, alpha, n) if start is None else start
    tolerance = _EQUILIBRIUM_TOLERANCE * max(float(np.max(target, initial=0.0)), 1e-300)
    curvature = alpha * (0.75 if n == 1.5 else 2.0)        # h'' times delta^(2 - n)
    n_alpha = n * alpha
    for _ in range(_EQUILIBRIUM_STEPS):
        # the same arithmetic as delta - (delta (1 + alpha p) - target)/(1 + n alpha p),
        # p = delta^(n - 1), in place
        power = np.sqrt(delta) if n == 1.5 else delta.copy()     # delta^(n - 1)
        slope = power * n_alpha
        slope += 1.0                                              # h'
        step = power
        step *= alpha
        step += 1.0
        step *= delta
        step -= target
        step /= slope
        delta -= step
        np.maximum(delta, 0.0, out=delta)
        largest = max(float(step.max(initial=0.0)), -float(step.min(initial=0.0)))
        if largest <= tolerance:
            break
        if largest <= 1e7 * tolerance:      # near enough for the prediction to pass
            ends = np.sqrt(delta) if n == 1.5 else np.ones_like(delta)
            with np.errstate(divide="ignore"):
                predicted = np.max(step * step * curvature / (ends * slope), initial=0.0)
            if 2.0 * predicted <= tolerance:
                break
    return delta


def _upper_start(target, alpha, n):
    """The smaller of two upper bounds of the root: h(v) = alpha v^n >= 0, and
    h((v/alpha)^(1/n)) >= 0."""
    ratio = target / alpha
    return np.minimum(target, np.cbrt(ratio * ratio) if n == 1.5 else np.sqrt(ratio))


def _rows(target, per_row, alpha, n, delta):
    """The rows one after another in one flat array (per-row maxima by ``reduceat``
    over each row's run), each row until its own tolerance holds."""
    rows = np.flatnonzero(per_row)              # rows with points: their runs' starts
    starts = np.concatenate([[0], np.cumsum(per_row[rows])[:-1]])
    alpha_rows = alpha[rows]
    a = np.repeat(alpha_rows, per_row[rows])
    if delta is None:
        delta = _upper_start(target, a, n)
    tolerance = _EQUILIBRIUM_TOLERANCE * np.maximum(np.maximum.reduceat(target, starts),
                                                    1e-300)
    curvature = alpha_rows * (0.75 if n == 1.5 else 2.0)
    n_a = n * a
    done = np.zeros(len(rows), bool)
    slope, step, size = np.empty_like(delta), np.empty_like(delta), np.empty_like(delta)
    root = np.empty_like(delta) if n == 1.5 else None
    for _ in range(_EQUILIBRIUM_STEPS):   # in place: these arrays are large
        power = np.sqrt(delta, out=root) if n == 1.5 else delta      # delta^(n - 1)
        np.multiply(power, n_a, out=slope)
        slope += 1.0                                                  # h'
        np.multiply(power, a, out=step)
        step += 1.0
        step *= delta
        step -= target
        step /= slope                                                 # h/h'
        delta -= step
        np.maximum(delta, 0.0, out=delta)
        largest = np.maximum.reduceat(np.abs(step, out=size), starts)
        done |= largest <= tolerance
        near = ~done & (largest <= 1e7 * tolerance)
        if near.any():
            ends = np.sqrt(delta) if n == 1.5 else 1.0
            with np.errstate(divide="ignore", invalid="ignore"):
                predicted = np.maximum.reduceat(step * step * np.repeat(curvature, per_row[rows])
                                                / (ends * slope), starts)
            done[near] |= 2.0 * predicted[near] <= tolerance[near]
        if done.all():
            break
    return delta

