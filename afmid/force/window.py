"""What a contact fit sees: both segments prepared, the jumps, the window of points
the model describes, and the fit problem on that window.

:func:`afmid.force.fit.fit_contact` runs these steps per curve; the stacked path
(:mod:`afmid.force.vectorised`) and the Maugis-Dugdale examples run the same ones.
"""

from __future__ import annotations

import numpy as np

from ..errors import FitError
from ..fitting import least_squares_fit
from .branch_laws import UnitBranchLaw
from .diagnostics import check_contact_curved
from .events import find_pull_in, find_pull_off, step_noise
from .laws import ADHESIVE, MIN_CONTACT_POINTS
from .preprocess import prepare_with_companion
from .problem import Problem, deflection_noise, make_specs

__all__ = ["observe", "fit_window", "build_problem", "start_values", "length_scale"]


def fit_window(prepared, model, fit_range, pull_off, pull_in, source):
    """Indices of the fit: the branch the model describes, within ``fit_range``.

    Parameters
    ----------
    prepared : PreparedSegment
        The segment as :func:`observe` prepared it.
    model : str
        The contact model ('hertz', 'dmt', 'jkr', 'maugis', 'hertz_cone', ...).
    fit_range : (float, float) or None
        z limits (m) of the fit, or None for the whole branch.
    pull_off, pull_in : ForceEvent or None
        The jumps :func:`observe` found (adhesive models fit up to the pull-off).
    source : str or None
        Named in errors.

    Returns
    -------
    numpy.ndarray
        Indices into the prepared segment, increasing.

    Raises
    ------
    FitError
        No point of the segment in the branch or in ``fit_range``.

    Examples
    --------
    >>> from afmid.force.example import example_curve
    >>> curve = example_curve()                      # Hertz, contact at z = 0
    >>> seen = observe(curve, "approach", None, "hertz")
    >>> index = fit_window(seen["prepared"], "hertz", None, seen["pull_off"],
    ...                    seen["pull_in"], curve.source)
    >>> bool(seen["prepared"].z[index].min() < 0 < seen["prepared"].z[index].max())
    True
    """
    n = len(prepared.z)
    z = np.asarray(prepared.z)
    if model in ADHESIVE:
        if prepared.name == "retract":
            start, stop = 0, pull_off.index + 1
        else:
            first = pull_in.index + 1 if pull_in is not None else int(prepared.contact_index)
            start, stop = first, n
    else:
        # as much z before the contact as in contact: enough free points to pin z0
        contact = float(prepared.contact_z)
        reach = float(np.max(z)) - contact
        inside = np.flatnonzero(z >= contact - reach)
        if inside.size == 0:
            raise FitError(_no_points_reason(prepared, "at or beyond the contact point "
                                             f"{contact:.4g} m"), source=source)
        start, stop = int(inside.min()), int(inside.max()) + 1
    index = np.arange(start, stop)
    if index.size == 0:
        raise FitError(_no_points_reason(prepared, f"in the contact branch {model} fits"),
                       source=source)
    if fit_range is not None:
        low, high = sorted(float(v) for v in fit_range)
        index = index[(z[index] >= low) & (z[index] <= high)]
    if len(index) == 0:
        raise FitError(f"no points of the {prepared.name} segment in the fit range "
                       f"{fit_range} m", source=source)
    return index


def _no_points_reason(prepared, where) -> str:
    """Why a selection of a prepared segment came out empty, with the numbers that
    usually explain it: a contact point outside the z range (a deflection scaled
    wrongly by the InvOLS pushes it there)."""
    z, d = np.asarray(prepared.z), np.asarray(prepared.deflection)
    return (f"no points of the {prepared.name} segment {where}: z spans "
            f"{float(z.min()):.4g} to {float(z.max()):.4g} m and the deflection "
            f"{float(d.min()):.4g} to {float(d.max()):.4g} m; check the InvOLS and the "
            "spring constant (a deflection larger than the z travel means they are off)")


def observe(curve, segment, contact_z, model):
    """Both segments prepared alike, the jumps and the adhesion force.

    The other segment gets the contact point that ``prepare`` found for this one, so it
    is not detected twice (both share the approach's baseline anyway).

    Parameters
    ----------
    curve : ForceCurve
        The curve, with a spring constant.
    segment : {'approach', 'retract'}
        The segment the model is fitted to.
    contact_z : float or None
        A contact point (m) given by the caller, or None to detect it.
    model : str
        The contact model; adhesive ones need a pull-off.

    Returns
    -------
    dict
        ``prepared`` (the fitted segment), ``pull_off`` and ``pull_in``
        (ForceEvent or None) and ``adhesion`` (the most attractive retract force, N,
        or None without a retract).

    Raises
    ------
    DataError
        The curve has no spring constant.
    FitError
        An adhesive model on a curve without a pull-off clear of the noise.

    Examples
    --------
    >>> from afmid.force.example import example_curve
    >>> seen = observe(example_curve(), "approach", None, "hertz")
    >>> sorted(seen), seen["pull_off"] is None        # Hertz: no adhesion
    (['adhesion', 'prepared', 'pull_in', 'pull_off'], True)
    """
    source = curve.source
    # require_force: DataError naming the curve without a spring constant
    prepared, companion = prepare_with_companion(curve, segment, contact_z=contact_z,
                                                 require_force=True)
    approach, retract = ((prepared, companion) if segment == "approach"
                         else (companion, prepared))
    pull_off = find_pull_off(retract) if retract is not None else None
    adhesion = float(np.min(retract.force)) if retract is not None else None
    if model in ADHESIVE and pull_off is None:
        detail = ("the curve has no retract segment" if retract is None else
                  f"the most attractive retract force {adhesion:.3g} N is not a jump clear "
                  f"of the noise ({step_noise(retract):.2g} N)")
        raise FitError(f"{model} needs an adhesive pull-off, but {detail}; fit 'hertz' "
                       "instead", source=source)
    return {"prepared": prepared, "pull_off": pull_off, "adhesion": adhesion,
            "pull_in": find_pull_in(approach) if approach is not None else None}


def build_problem(seen, law, index, model, contact_z):
    """The fit problem on the window, its contact-point start, and the window used.

    Parameters
    ----------
    seen : dict
        What :func:`observe` gives.
    law : object
        The fitted law (:func:`afmid.force.laws.make_law`).
    index : numpy.ndarray
        The window (:func:`fit_window`).
    model : str
        The contact model.
    contact_z : float or None
        A contact point (m) given by the caller, or None.

    Returns
    -------
    tuple
        (Problem, the window actually used, the contact-point start z0 in m): a
        retract branch of a unit-branch law loses its last points before the jump.

    Raises
    ------
    FitError
        Too few points in contact, or a contact branch that is straight.

    Examples
    --------
    >>> from afmid.force.example import example_curve
    >>> from afmid.force.laws import make_law
    >>> curve = example_curve()
    >>> seen = observe(curve, "approach", None, "hertz")
    >>> index = fit_window(seen["prepared"], "hertz", None, None, None, curve.source)
    >>> problem, used, z0 = build_problem(seen, make_law("hertz", 30e-9, None), index,
    ...                                   "hertz", None)
    >>> len(problem.z) == len(used), abs(z0) < 5e-9     # detected near the true z = 0
    (True, True)
    """
    prepared, source = seen["prepared"], seen["prepared"].source
    if contact_z is not None:
        z0 = float(contact_z)
    elif model in ADHESIVE and prepared.name == "retract":
        # the undeformed surfaces touch close to where the tip leaves (delta ~ 0)
        z0 = float(seen["pull_off"].z - prepared.deflection[seen["pull_off"].index])
    else:
        z0 = float(prepared.contact_z)
    problem = Problem(law, np.asarray(prepared.z)[index],
                       np.asarray(prepared.deflection)[index],
                       float(prepared.spring_constant), deflection_noise(prepared))
    check_contact_curved(problem, z0, model, source)
    # an adhesive window is the contact branch itself; the others hold baseline too
    inside = (len(problem.z) if model in ADHESIVE
              else int(np.count_nonzero(problem.z - z0 - problem.d > 0)))
    if inside < MIN_CONTACT_POINTS:
        raise FitError(f"only {inside} points in contact in the fit window of the "
                       f"{prepared.name} segment; {model} needs at least "
                       f"{MIN_CONTACT_POINTS}", source=source)
    if isinstance(law, UnitBranchLaw) and prepared.name == "retract":
        problem, index = _trim_before_jump(problem, index, law, z0, seen["pull_off"],
                                           source, model)
    return problem, index, z0


def _trim_before_jump(problem, index, law, z0, pull_off, source, model):
    """Leave out the last retract points before the jump, where k_c + dF/d delta < k_c/2.

    There the lever is about to lose the contact: the equilibrium d(z) turns vertical,
    and a trial law that jumps a little earlier has no equilibrium for these points at
    all, which stalls the optimiser (and on real curves thermal noise makes the tip
    leave early).  A rough explicit fit on the whole window decides where that is.
    """
    start = start_values(problem, law, z0, pull_off)
    specs = make_specs(law, start, z0, length_scale(problem, z0))
    problem.explicit = True
    try:
        problem.reweight(np.array([s.value for s in specs], float))
        rough = least_squares_fit(problem.residual, problem.jacobian, specs, source=source,
                                  what=f"{model} fit")
    finally:
        problem.explicit = False
    problem.explicit = True
    stiffness = problem.evaluate(rough.values)[1]
    problem.explicit = False
    unstable = np.flatnonzero(problem.k + stiffness < 0.5 * problem.k)
    # the window runs from deep contact to the jump: cut from the first such point on
    # that lies in the last fifth (the neck), never into the body of the branch
    tail = unstable[unstable >= 0.8 * len(index)]
    stop = int(tail[0]) if len(tail) else len(index)
    if stop < len(index) and stop >= MIN_CONTACT_POINTS:
        keep = np.arange(stop)
        return problem.subset(keep), index[keep]
    return problem, index


def start_values(problem, law, z0, pull_off):
    """The law's start values from the indentation and force at a contact point ``z0``.

    Parameters
    ----------
    problem : Problem
        The fit problem (:func:`build_problem`).
    law : object
        The fitted law.
    z0 : float
        Contact point (m).
    pull_off : ForceEvent or None
        The pull-off (its force starts the adhesion), or None.

    Returns
    -------
    list of float
        The law's parameters (E* first, Pa).

    Examples
    --------
    >>> from afmid.force.example import example_curve
    >>> from afmid.force.laws import make_law
    >>> curve, law = example_curve(), make_law("hertz", 30e-9, None)
    >>> seen = observe(curve, "approach", None, "hertz")
    >>> index = fit_window(seen["prepared"], "hertz", None, None, None, curve.source)
    >>> problem, _, z0 = build_problem(seen, law, index, "hertz", None)
    >>> 0.5e6 < start_values(problem, law, z0, None)[0] < 2e6   # truth E* = 1 MPa
    True
    """
    delta = problem.z - z0 - problem.d
    adhesion = 0.0 if pull_off is None else pull_off.force
    return law.start(np.where(delta > 0, delta, 0.0), problem.k * problem.d, adhesion)


def length_scale(problem, z0):
    """O(1) steps of the contact point: a twentieth of the indentation depth.

    Parameters
    ----------
    problem : Problem
        The fit problem.
    z0 : float
        Contact point (m).

    Returns
    -------
    float
        The length (m) the contact point is scaled by in the fit, at least the
        deflection noise.

    Examples
    --------
    >>> from afmid.force.example import example_curve
    >>> from afmid.force.laws import make_law
    >>> curve, law = example_curve(), make_law("hertz", 30e-9, None)
    >>> seen = observe(curve, "approach", None, "hertz")
    >>> index = fit_window(seen["prepared"], "hertz", None, None, None, curve.source)
    >>> problem, _, z0 = build_problem(seen, law, index, "hertz", None)
    >>> 1e-9 < length_scale(problem, z0) < 5e-9     # about 40 nm deep: 2 nm steps
    True
    """
    depth = float(np.max(problem.z - z0 - problem.d))
    return max(0.05 * depth, problem.noise, 1e-12)
