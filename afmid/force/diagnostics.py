"""Checks of a contact fit: fit-range sensitivity, a modulus the curve determines, a
contact branch that bends, a contact point inside the window.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from ..errors import FitError
from ..fitting import LeastSquaresOutcome, covariance_from_jacobian
from ..fitting.solver import CONVERGED, GAUSS_NEWTON_RULES, damped_gauss_newton
from ..fitting.systems import LeastSquaresSystem, small_covariance, solve_small
from .laws import ADHESIVE, MIN_CONTACT_POINTS
from .problem import levenberg_marquardt, restart_specs, solve_near

__all__ = ["range_sensitivity", "gauss_newton", "RigidContact", "check_modulus_determined",
           "check_contact_curved", "check_contact_inside"]


def range_sensitivity(problem, outcome, model, source, warnings):
    """Relative change of the parameters when only the shallower half is fitted.

    The stderr covers noise and baseline only; physics.md warns that fit-range
    systematics can be 100x larger.  A change beyond 3 sigma of the difference
    (var_sub - var_full for nested windows) and 2 % is reported as a warning.

    The change comes first from one Gauss-Newton step on the shallower points from the
    full fit (:func:`_first_order_refit`: their residual and Jacobian rows are already
    known, so it costs no model evaluation), exact to first order.  Only when that
    estimate comes within a factor 2 of the warning (1.5 sigma and 1 %), or moves a
    parameter by more than 10 %, is the half refitted to convergence, so that a
    warning, and the number it quotes, are those of the real refit.

    Parameters
    ----------
    problem : afmid.force.problem.Problem
        The fit problem.
    outcome : afmid.fitting.LeastSquaresOutcome
        The full fit.
    model : str
        The contact model, for messages.
    source : str
        The curve, for messages.
    warnings : list of str
        Appended to: the warning when a change is beyond the noise, or when the refit
        fails.

    Returns
    -------
    dict
        {parameter name: relative change} (the contact point left out); empty when too
        few points are in contact in the shallower half or the refit failed.

    Examples
    --------
    >>> from afmid.force.problem import example_problem, levenberg_marquardt
    >>> problem, specs = example_problem()
    >>> outcome = levenberg_marquardt(problem, specs)
    >>> warnings = []
    >>> changes = range_sensitivity(problem, outcome, "hertz", "simulated", warnings)
    >>> list(changes), bool(abs(changes["E_star"]) < 0.1), warnings
    (['E_star'], True, [])
    """
    values = outcome.values
    delta = problem.z - values[-1] - problem.d
    keep = np.flatnonzero(delta <= 0.5 * float(np.max(delta)))
    if np.count_nonzero(delta[keep] > 0) < max(MIN_CONTACT_POINTS, 3 * len(values)):
        return {}
    refit = _first_order_refit(problem, outcome, keep)
    # the real refit when the first-order estimate comes within half the warning, beyond
    # 10 % (where the linearisation is no longer to be trusted, e.g. along
    # Maugis-Dugdale's curved lambda valley), or without a variance
    if refit is None or any(beyond or abs(change) > 0.1 or refit.covariance is None
                            for _, change, beyond in _changes(outcome, refit, 0.5)):
        refit = _refit_shallower(problem.subset(keep), outcome, refit, model, source)
        if refit is None:
            warnings.append("the fit to the shallower half of the indentation failed: the "
                            "fit-range sensitivity is unknown")
            return {}
    changes = {}
    for spec, change, beyond in _changes(outcome, refit):
        changes[spec.name] = change
        if beyond:
            warnings.append(f"{spec.name} changes by {100 * change:+.1f} % when only the "
                            "shallower half of the indentation is fitted, beyond its noise "
                            "stderr: the model does not describe the whole range, and the "
                            "fit-range systematics exceed the stated uncertainty")
    return changes


def _changes(outcome, refit, share=1.0):
    """(spec, relative change, beyond) for each reported parameter; ``beyond``: the
    change exceeds ``share`` times the warning thresholds (3 sigma of the difference and
    2 %).  Both fits vary the same parameters (the refit starts from the full fit's
    specs), so their covariances share rows."""
    values, row = outcome.values, -1
    for k, spec in enumerate(outcome.specs):
        row += spec.vary                    # the parameter's row in the covariances
        if not spec.vary or spec.name == "contact_point":
            continue
        change = float(refit.values[k] / values[k] - 1.0)
        beyond = False
        if outcome.covariance is not None and refit.covariance is not None:
            full = float(outcome.covariance[row, row])
            sigma = np.sqrt(max(float(refit.covariance[row, row]) - full, full))
            beyond = bool(abs(refit.values[k] - values[k]) > share * 3.0 * sigma
                          and abs(change) > share * 0.02)
        yield spec, change, beyond


def _first_order_refit(problem, outcome, keep):
    """The fit of the rows ``keep`` one Gauss-Newton step from ``outcome``: the shift
    -(J^T J)^-1 J^T r of those rows at the full solution, with the covariance of the
    subset; None when the rows are not smooth there (a point held at a fold)."""
    values = outcome.values
    n = problem.n_points
    if problem.law.adhesive and np.any(problem.evaluate(values)[3]):
        return None
    varied = np.array([i for i, s in enumerate(outcome.specs) if s.vary], int)
    r = problem.residual(values)[:n][keep]
    J = problem.jacobian(values)[:n][keep][:, varied]
    JtJ = J.T @ J
    norms = np.sqrt(np.diag(JtJ))
    if not (np.all(np.isfinite(norms)) and np.all(norms > 0)):
        return None
    Atr = (r @ J) / norms
    step = solve_small(JtJ / np.outer(norms, norms), -Atr)
    if step is None or not np.all(np.isfinite(step)):
        return None
    shifted = values.copy()
    for i, change in zip(varied, step / norms):      # positive parameters stay positive
        spec = outcome.specs[i]
        with np.errstate(over="ignore"):    # an unconstrained parameter may step to inf
            shifted[i] = (values[i] * np.exp(change / values[i]) if spec.log
                          else values[i] + change)
    if not _admissible(outcome.specs, shifted):
        return None
    chi_square = max(float(r @ r) + float(Atr @ step), 0.0)     # its linear prediction
    dof = max(len(keep) - len(varied), 1)
    return LeastSquaresOutcome(specs=outcome.specs, values=shifted,
                               covariance=small_covariance(J, chi_square / dof),
                               residual=r, chi_square=chi_square, n_points=len(keep),
                               n_varys=len(varied), nfev=0, message="first order",
                               units=outcome.units)


def _refit_shallower(sub, outcome, first_order, model, source):
    """The shallower half refitted to convergence (from the first-order estimate when
    there is one, else from the full fit), or None when no solver manages.  The full
    fit is close to the half's optimum, so the general solver starts there without
    the explicit first stage (:func:`solve_near`)."""
    starts = [outcome.values]
    if first_order is not None:         # the power laws' valley is simple: start closer
        starts.insert(0 if not sub.law.adhesive else 1, first_order.values)
    for start in starts:
        try:
            if not sub.law.adhesive:
                refit = levenberg_marquardt(sub, restart_specs(outcome.specs, start),
                                             tolerance=0.05)
            else:
                refit = gauss_newton(sub, outcome, start=start)
        except FitError:
            refit = None
        if refit is not None:
            return refit
    try:
        return solve_near(sub, restart_specs(outcome.specs, outcome.values), source,
                           f"{model} fit (shallower half)")
    except FitError:
        return None


def gauss_newton(problem, outcome, steps=6, start=None):
    """Refit ``problem`` from ``outcome`` by plain Gauss-Newton steps, or None.

    From ``outcome`` (or the SI values ``start``), with no solver overhead (the start is
    close); None if the steps do not settle; the result carries the covariance
    :func:`range_sensitivity` compares.

    The steps are the core's (:func:`afmid.fitting.solver.damped_gauss_newton`) with
    ``GAUSS_NEWTON_RULES``: undamped, every step taken, least squares on the normalised
    Jacobian, in SI; a step out of the admissible range ends it (the bounded solver
    then does it), so does one under 1e-6 of each parameter's precision (converged).

    Parameters
    ----------
    problem : afmid.force.problem.Problem
        The problem to refit (a subset of the full fit's, typically).
    outcome : afmid.fitting.LeastSquaresOutcome
        The fit it starts from (its specs, and its values unless ``start``).
    steps : int
        Steps at most.
    start : sequence of float, optional
        SI values to start from instead.

    Returns
    -------
    afmid.fitting.LeastSquaresOutcome or None

    Examples
    --------
    >>> from afmid.force.problem import example_problem, levenberg_marquardt
    >>> problem, specs = example_problem()
    >>> outcome = levenberg_marquardt(problem, specs)
    >>> refit = gauss_newton(problem.subset(problem.z < 2.5e-8), outcome)
    >>> refit.message, bool(abs(refit.values[0] / outcome.values[0] - 1) < 0.1)
    ('Gauss-Newton', True)
    """
    varied = np.array([i for i, s in enumerate(outcome.specs) if s.vary])
    values = np.array(outcome.values if start is None else start, float)
    last = {}

    def converged(old, new, step, system):
        last["J"] = system.J
        return CONVERGED if np.max(np.abs(step)) < 1e-6 else 0

    rules = (GAUSS_NEWTON_RULES if steps == GAUSS_NEWTON_RULES.max_steps
             else replace(GAUSS_NEWTON_RULES, max_steps=steps))
    point = _PlainPoint(problem, outcome.specs, varied, values)
    point, status, _ = damped_gauss_newton(point, rules, converged)
    if status != CONVERGED:
        return None
    r = point.residual
    chi_square = float(r @ r)
    dof = max(problem.n_points - len(varied), 1)
    covariance = covariance_from_jacobian(last["J"][:problem.n_points], chi_square / dof)
    return LeastSquaresOutcome(specs=outcome.specs, values=point.x, covariance=covariance,
                               residual=r[:problem.n_points], chi_square=chi_square,
                               n_points=problem.n_points, n_varys=len(varied), nfev=0,
                               message="Gauss-Newton", units=outcome.units)


class _PlainPoint:
    """A point of :func:`gauss_newton`: the SI values x of every spec, the residual
    evaluated when first needed (a step that ends the refit evaluates nothing more)."""

    def __init__(self, problem, specs, varied, x):
        self.problem, self.specs, self.varied, self.x = problem, specs, varied, x
        self._residual = None

    @property
    def residual(self):
        if self._residual is None:
            self._residual = self.problem.residual(self.x)
        return self._residual

    def moved(self, step):
        x = self.x.copy()
        x[self.varied] += step
        if not _admissible(self.specs, x):
            return None         # left the admissible range: let the bounded solver do it
        return _PlainPoint(self.problem, self.specs, self.varied, x)

    def system(self):
        """Least squares on the normalised Jacobian, None where it is not finite."""
        with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
            r = self.residual
            J = self.problem.jacobian(self.x)[:, self.varied]
            system = LeastSquaresSystem(J, r)
        if (not (np.all(np.isfinite(J)) and np.all(np.isfinite(r)))
                or np.any(system.norms == 0)):
            return None
        return system


def _admissible(specs, values):
    """Whether every value is finite, within its spec's bounds and, for a log spec, positive."""
    return all(np.isfinite(v) and spec.min <= v <= spec.max and (v > 0 or not spec.log)
               for spec, v in zip(specs, values))


class RigidContact(FitError):
    """The curve does not determine E_star (a contact far stiffer than the lever).

    An adhesive model turns it into a result with w from the pull-off and E_star a
    lower bound (:func:`~afmid.force.rigid.rigid_adhesion_fit`); for the others it is
    the FitError it is.  Parameters as :class:`afmid.FitError`.

    Examples
    --------
    >>> from afmid.errors import FitError
    >>> isinstance(RigidContact("E_star is not determined", source="c.jpk"), FitError)
    True
    """


def check_modulus_determined(params, problem, model, source):
    """FitError when the curve does not determine E_star (stderr missing or above the value).

    Typically a contact far stiffer than the lever: the deflection follows z, the
    indentation is lost in the noise and E_star runs away to infinity.

    Parameters
    ----------
    params : afmid.fitting.parameters.DeferredParameters
        The fitted parameters (``values``, ``stderr``).
    problem : afmid.force.problem.Problem
        The fit problem, for the message.
    model : str
        The contact model, for the message.
    source : str
        The curve, for the message.

    Returns
    -------
    None
        When E_star is determined.

    Raises
    ------
    RigidContact
        A FitError, when the stderr of E_star is missing or not below its value.

    Examples
    --------
    >>> from afmid.force.problem import example_problem, levenberg_marquardt
    >>> problem, specs = example_problem()
    >>> outcome = levenberg_marquardt(problem, specs)
    >>> from afmid.force.uncertainty import contact_parameters
    >>> params = contact_parameters(outcome, None, None)[0]
    >>> check_modulus_determined(params, problem, "hertz", "simulated") is None
    True
    """
    value, stderr = params.values["E_star"], params.stderr["E_star"]
    if stderr is not None and stderr < value:
        return
    force = float(np.max(problem.k * problem.d))
    depth = float(np.max(problem.z - params.values["contact_point"] - problem.d))
    raise RigidContact(f"E_star is not determined by this curve ({value:.3g} Pa +/- "
                   f"{'unknown' if stderr is None else f'{stderr:.3g}'}): the largest "
                   f"force {force:.3g} N comes with an indentation of only {depth:.3g} m "
                   f"(deflection noise {problem.noise:.2g} m); the sample is too stiff for "
                   f"this lever, or {model} does not describe the curve", source=source)


def check_contact_curved(problem, z0, model, source):
    """FitError, before the fit, when the contact branch is a straight line in z.

    An elastic contact bends d(z): the lever's share of the load falls as the contact
    stiffens.  On a sample far stiffer than the lever the deflection follows the piezo
    along a straight line (slope 1, or off 1 by the sensitivity's error, a linear
    "indentation" no contact law has), the indentation beyond that line is lost in the
    deflection noise, and the adhesive solvers wander without converging.  Criterion:
    the r.m.s. residual of a straight line d = a + b z through the fit window is within
    1.5 deflection-noise sigmas and its bend (the quadratic term orthogonal to the line)
    is within 5 of its noise stderr.  The branch is the whole window of an adhesive
    model, and the points beyond the contact start ``z0`` of the others (their window
    holds baseline too), there only for a rigid-looking branch (slope above 0.5).  A
    sensitivity set too large makes the branch steeper than the piezo (slope > 1): the
    indentation then looks negative, and this check says why.

    Parameters
    ----------
    problem : afmid.force.problem.Problem
        The fit problem (its window).
    z0 : float
        The contact start (m).
    model : str
        The contact model.
    source : str
        The curve, for the message.

    Returns
    -------
    None
        When the branch bends (or is too short to tell).

    Raises
    ------
    RigidContact
        A FitError, when the branch is straight within the noise.

    Examples
    --------
    >>> from afmid.force.problem import example_problem
    >>> problem, specs = example_problem()
    >>> check_contact_curved(problem, 0.0, "hertz", "simulated") is None
    True
    """
    z, d = problem.z, problem.d
    if model not in ADHESIVE:
        beyond = z > z0
        z, d = z[beyond], d[beyond]
    if len(z) < MIN_CONTACT_POINTS:
        return
    zc = z - float(np.mean(z))
    szz = float(zc @ zc)
    if not szz > 0:
        return
    slope = float(zc @ d) / szz
    residual = d - float(np.mean(d)) - slope * zc
    rms = math.sqrt(float(residual @ residual) / max(len(z) - 2, 1))
    # the bend: the quadratic term, orthogonal to the line, in units of its noise stderr
    q = zc * zc
    q -= float(np.mean(q))
    q -= (float(q @ zc) / szz) * zc
    qq = float(q @ q)
    bend = abs(float(q @ residual)) / math.sqrt(qq) / problem.noise if qq > 0 else 0.0
    if rms > 1.5 * problem.noise or bend > 5.0:
        return
    if model not in ADHESIVE and slope < 0.5:
        # a soft branch (the lever takes less than half the travel): the baseline points
        # of the window pin the contact point and the force level then sets E, seen
        # bent or not; a rigid sample's slope is 1 give or take the sensitivity error
        return
    force = problem.k * d
    top = int(np.argmax(force))
    depth = float(z[top] - z0 - d[top])
    linear = (1.0 - slope) * float(z[top] - z0)
    raise RigidContact(
        f"the curve does not determine E_star for {model}: its contact branch is a straight "
        f"line in z within the deflection noise (slope {slope:.4f}, r.m.s. residual "
        f"{rms:.2g} m against noise {problem.noise:.2g} m over {len(z)} points), so at the "
        f"largest force {force[top]:.3g} N the indentation beyond that line is within the "
        f"deflection noise; the sample is too stiff for this lever (the apparent indentation "
        f"{depth:.3g} m, {linear:.3g} m of it linear, is what a sensitivity "
        f"{100 * (1.0 - slope):+.1f} % off gives on a rigid sample; calibrate on it instead)",
        source=source)


def check_contact_inside(params, problem, warnings):
    """Warn when the fitted contact point lies outside the fitted z range.

    Parameters
    ----------
    params : afmid.fitting.parameters.DeferredParameters
        The fitted parameters (``values``).
    problem : afmid.force.problem.Problem
        The fit problem.
    warnings : list of str
        Appended to.

    Returns
    -------
    None

    Examples
    --------
    >>> from afmid.force.problem import example_problem, levenberg_marquardt
    >>> problem, specs = example_problem()
    >>> outcome = levenberg_marquardt(problem, specs)
    >>> from afmid.force.uncertainty import contact_parameters
    >>> params = contact_parameters(outcome, None, None)[0]
    >>> warnings = []
    >>> check_contact_inside(params, problem, warnings); warnings
    []
    """
    z0 = params.values["contact_point"]
    if not problem.z.min() <= z0 <= problem.z.max():
        warnings.append(f"the fitted contact point {z0:.6g} m lies outside the fitted z range "
                        f"[{problem.z.min():.6g}, {problem.z.max():.6g}] m")
