"""The fit problem of one contact branch and its least-squares solve.

:class:`Problem` holds the points of the fit window and gives the residual
(d - F/k_c)/sigma_d of a law with the lever in equilibrium (and the fold penalty rows of
the adhesive laws), its Jacobian, and the explicit first-stage residual.
:func:`solve` and :func:`solve_near` run the solvers of :mod:`afmid.fitting` on it.
Package-internal: the names without underscore are shared by the force modules.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..errors import FitError
from ..fitting import LeastSquaresOutcome, ParameterSpec, least_squares_fit
from ..fitting.solver import CONVERGED, MARQUARDT_RULES, MAX_STEPS, damped_gauss_newton
from ..fitting.systems import NormalEquations, Scaling, bounded, small_covariance
from .laws import DMTLaw, FOLD_PENALTY_WEIGHT, LAM_RANGE, UnitBranchLaw

__all__ = ["Problem", "make_specs", "restart_specs", "solve", "solve_near",
           "levenberg_marquardt", "deflection_noise", "example_problem"]


class Problem:
    """The points of the fit window and the residual of a law on them.

    ``values`` are the law parameters followed by the contact point z0 (SI).  The
    residual is (d - F/k_c)/sigma_d with F at the equilibrium of lever and contact
    (module docstring), followed by one penalty row per point: zero where the trial
    law has an equilibrium, W (u_fold - u)/sigma_d where it has already jumped off
    (an adhesive branch ends at its fold; W = FOLD_PENALTY_WEIGHT).  Such a point is
    held at the fold, and the penalty makes the chi-square rise smoothly as the fold
    passes the data, instead of leaving the optimiser a flat, stalling plateau; it
    vanishes at any admissible fit, and is steep enough that no fit buys chi-square
    by letting points cross its fold.
    A law without a fold (not ``law.adhesive``) has no penalty rows.

    ``explicit=True`` switches to the classic residual
    (k_c d - F((z - z0) - d))/(sigma_d (k_c + dF/d delta)), with delta from the data
    and weights fixed at :meth:`reweight`: slightly biased, but defined everywhere,
    so it is the first stage for adhesive laws.

    Parameters
    ----------
    law : PowerLaw, DMTLaw or UnitBranchLaw
        The law (afmid.force.laws.make_law).
    z : numpy.ndarray
        Piezo extension of the window's points (m).
    deflection : numpy.ndarray
        Their deflection d (m), baseline removed.
    spring_constant : float
        k_c (N/m).
    noise : float
        Deflection noise sigma_d (m).

    Attributes
    ----------
    n_points : int
        The number of data points (the penalty rows not counted).

    Examples
    --------
    >>> problem, specs = example_problem()
    >>> problem.n_points, problem.residual(np.array([1e6, 0.0])).shape
    (200, (200,))
    """

    def __init__(self, law, z, deflection, spring_constant, noise):
        self.law, self.z, self.d = law, z, deflection
        self.k = spring_constant
        self.noise = noise                          # deflection noise sigma_d (m)
        self.n_points = len(z)
        self.explicit = False
        self.weight = np.full(len(z), 1.0 / (noise * spring_constant))
        self._memo = (None, None)

    def evaluate(self, values):
        """(F, dF/d delta, dF/d p, beyond, u_fold) at every point, memoised.

        Parameters
        ----------
        values : numpy.ndarray
            The law parameters, then z0 (SI).

        Returns
        -------
        tuple
            Force F (N), its slope dF/d delta (N/m) and parameter columns dF/d p at the
            equilibrium (or at delta from the data when ``explicit``), the points past
            the fold (bool) and the fold's u (m).

        Examples
        --------
        >>> problem, specs = example_problem()
        >>> force = problem.evaluate(np.array([1e6, 0.0]))[0]
        >>> bool(force[0] == 0.0 and force[-1] > 0)
        True
        """
        key = (self.explicit, values.tobytes())
        if self._memo[0] != key:
            p, u = values[:-1], self.z - values[-1]
            if self.explicit:
                delta, beyond, fold = u - self.d, np.zeros(len(u), bool), -np.inf
            else:
                delta, beyond, fold = self.law.equilibrium(p, u, self.k)
            self._memo = (key, self.law.evaluate(p, delta) + (beyond, fold))
        return self._memo[1]

    def residual(self, values):
        """The residual (d - F/k_c)/sigma_d, then the fold penalty rows (class docstring).

        Parameters
        ----------
        values : numpy.ndarray
            The law parameters, then z0 (SI).

        Returns
        -------
        numpy.ndarray
            One row per point (two for an adhesive law), in noise sigmas.

        Examples
        --------
        >>> problem, specs = example_problem()
        >>> r = problem.residual(np.array([1e6, 0.0]))
        >>> bool(abs(np.mean(r * r) - 1) < 0.3)
        True
        """
        force, _, _, beyond, fold = self.evaluate(values)
        if self.explicit:
            return (self.k * self.d - force) * self.weight
        data_rows = (self.d - force / self.k) / self.noise
        if not self.law.adhesive:
            return data_rows
        penalty = np.where(beyond, (fold - (self.z - values[-1]))
                           * (FOLD_PENALTY_WEIGHT / self.noise), 0.0)
        return np.concatenate([data_rows, penalty])

    def jacobian(self, values):
        """The Jacobian of :meth:`residual` in SI (rows x parameters, z0 last).

        Parameters
        ----------
        values : numpy.ndarray
            The law parameters, then z0 (SI).

        Returns
        -------
        numpy.ndarray
            d residual / d value, analytic (implicit-function theorem on the lever
            equilibrium).

        Examples
        --------
        >>> problem, specs = example_problem()
        >>> problem.jacobian(np.array([1e6, 0.0])).shape
        (200, 2)
        """
        _, stiffness, columns, beyond, _ = self.evaluate(values)
        if self.explicit:       # d delta/d z0 = -1
            return np.column_stack([-columns, stiffness]) * self.weight[:, None]
        # implicit function theorem on delta + F/k = z - z0; k + dF/d delta > 0 on the
        # stable part (it vanishes only at the fold itself)
        series = np.maximum(self.k + stiffness, 1e-9 * self.k)
        data_rows = -np.column_stack([columns, -stiffness]) / (series[:, None] * self.noise)
        if not self.law.adhesive:
            return data_rows
        J = np.vstack([data_rows, np.zeros_like(data_rows)])
        if np.any(beyond):
            J[np.concatenate([beyond, beyond])] = self._fold_rows(values, beyond)
        return J

    def smooth_columns(self, values, varied=None):
        """The Jacobian of :meth:`residual` as one 1-D array per parameter.

        The columns of :meth:`jacobian`, for the smooth equilibrium residual (not
        ``explicit``, no fold): from the memoised evaluation at ``values`` (the point whose residual was
        just computed, so no equilibrium is solved again), one weight array
        1/(sigma_d (k_c + dF/d delta)) shared by every column, and no 2-D stacking.

        Parameters
        ----------
        values : numpy.ndarray
            The law parameters, then z0 (SI).
        varied : sequence of int, optional
            The columns wanted, increasing (default: all).

        Returns
        -------
        list of numpy.ndarray
            One column per (wanted) value, z0 last.

        Examples
        --------
        >>> problem, specs = example_problem()
        >>> values = np.array([1e6, 0.0])
        >>> columns = problem.smooth_columns(values)
        >>> bool(np.allclose(np.column_stack(columns), problem.jacobian(values)))
        True
        """
        _, stiffness, columns, _, _ = self.evaluate(values)
        weight = np.maximum(stiffness + self.k, 1e-9 * self.k)
        weight *= self.noise
        np.reciprocal(weight, out=weight)
        n_law = columns.shape[1]
        out = []
        for j in range(n_law + 1) if varied is None else varied:
            if j == n_law:                      # z0
                out.append(stiffness * weight)
            else:
                column = columns[:, j] * weight
                out.append(np.negative(column, out=column))
        return out

    def _fold_rows(self, values, beyond):
        """Jacobian rows of the points held at the fold: their data rows
        (d - F_fold/k_c)/sigma_d and penalty rows W (u_fold - u)/sigma_d depend on the law
        parameters only through the fold (``law.fold_gradient``) and on z0 only through
        u = z - z0, so every such point shares the same two rows."""
        force_gradient, position_gradient = self.law.fold_gradient(
            values[:-1], self.z - values[-1], self.k)
        data = np.append(-force_gradient / self.k, 0.0) / self.noise
        penalty = np.append(position_gradient, 1.0) * (FOLD_PENALTY_WEIGHT / self.noise)
        n = int(np.count_nonzero(beyond))
        return np.vstack([np.broadcast_to(data, (n, len(data))),
                          np.broadcast_to(penalty, (n, len(penalty)))])

    def reweight(self, values):
        """Set the explicit residual's weights 1/(sigma_d (k_c + dF/d delta)) at ``values``.

        Floored at 0.3 k_c: near a pull-off dF/d delta -> -k_c and the linearised
        variance vanishes.

        Parameters
        ----------
        values : numpy.ndarray
            The law parameters, then z0 (SI).

        Returns
        -------
        None
            ``weight`` is set in place.

        Examples
        --------
        >>> problem, specs = example_problem()
        >>> problem.reweight(np.array([1e6, 0.0]))
        >>> bool(problem.weight[-1] < problem.weight[0])
        True
        """
        explicit, self.explicit = self.explicit, True
        stiffness = self.evaluate(values)[1]
        self.explicit = explicit
        self.weight = 1.0 / (self.noise * np.maximum(self.k + stiffness, 0.3 * self.k))

    def model_force(self, values):
        """The law's force (N) at the lever equilibrium, whatever ``explicit`` is.

        Parameters
        ----------
        values : numpy.ndarray
            The law parameters, then z0 (SI).

        Returns
        -------
        numpy.ndarray
            F at every point (N).

        Examples
        --------
        >>> problem, specs = example_problem()
        >>> float(problem.model_force(np.array([1e6, 0.0]))[0])
        0.0
        """
        explicit, self.explicit = self.explicit, False
        force = self.evaluate(values)[0]
        self.explicit = explicit
        return force

    def subset(self, keep):
        """The problem on the points ``keep`` only.

        The law's last equilibrium, when it was solved on these points, is carried over
        as the Newton start of the subset's.

        Parameters
        ----------
        keep : numpy.ndarray
            Boolean mask or indices of the points.

        Returns
        -------
        Problem

        Examples
        --------
        >>> problem, specs = example_problem()
        >>> problem.subset(problem.z > 0).n_points
        100
        """
        last = getattr(self.law, "_last", None)
        if last is not None and len(last) == len(self.z):
            self.law._last = last[keep]
        return Problem(self.law, self.z[keep], self.d[keep], self.k, self.noise)


def make_specs(law, start, contact_z, length, lam_fixed=None):
    """The ParameterSpecs of a law's fit: E* (log), w, lambda (bounded), contact point.

    Parameters
    ----------
    law : PowerLaw, DMTLaw or UnitBranchLaw
        The law; its ``names`` say which parameters there are.
    start : sequence of float
        Start values: E* (Pa), then w (J/m^2) and lambda where the law has them.
    contact_z : float
        Start contact point (m), also its offset.
    length : float
        The contact point's scale (m): O(1) optimiser units.
    lam_fixed : float, optional
        Lambda held fixed at this value (not varied).

    Returns
    -------
    list of afmid.fitting.ParameterSpec

    Examples
    --------
    >>> problem, specs = example_problem()
    >>> [spec.name for spec in specs]
    ['E_star', 'contact_point']
    """
    specs = [ParameterSpec("E_star", start[0], "Pa", log=True)]
    if "work_of_adhesion" in law.names:
        specs.append(ParameterSpec("work_of_adhesion", start[1], "J/m^2", log=True))
    if "lam" in law.names:
        lam = start[2] if lam_fixed is None else lam_fixed
        specs.append(ParameterSpec("lam", lam, "", log=True, scale=1.0,
                                   min=LAM_RANGE[0], max=LAM_RANGE[1],
                                   vary=lam_fixed is None))
    specs.append(ParameterSpec("contact_point", contact_z, "m", scale=length, offset=contact_z))
    return specs


def restart_specs(specs, values):
    """The same specs started at ``values`` (scales kept).

    Parameters
    ----------
    specs : list of ParameterSpec
        As :func:`make_specs` gives them.
    values : sequence of float
        The new start (SI), one per spec.

    Returns
    -------
    list of ParameterSpec

    Examples
    --------
    >>> problem, specs = example_problem()
    >>> [spec.value for spec in restart_specs(specs, [2e6, 1e-9])]
    [2000000.0, 1e-09]
    """
    return [ParameterSpec(s.name, float(v), s.unit, None if s.log else s.step,
                          float(v) if s.name == "contact_point" else s.offset, s.log,
                          s.min, s.max, s.vary) for s, v in zip(specs, values)]


def solve(problem, specs, source, what):
    """Least squares on the equilibrium residual; adhesive laws start from an explicit fit.

    An adhesive branch has no equilibrium beyond its jump, and a trial law that jumps
    too early clamps the last points there, where the optimiser stalls; the explicit
    residual, defined everywhere, first brings the parameters within noise of the
    optimum (two passes, the second with the weights of the first solution).

    Parameters
    ----------
    problem : Problem
        The fit problem.
    specs : list of ParameterSpec
        The start and scales (:func:`make_specs`).
    source : str
        The curve, for error messages.
    what : str
        What is fitted, for error messages.

    Returns
    -------
    afmid.fitting.LeastSquaresOutcome

    Raises
    ------
    FitError
        When the fit does not converge (or its contact point runs away).

    Examples
    --------
    >>> problem, specs = example_problem()
    >>> outcome = solve(problem, specs, 'simulated', 'Hertz fit')
    >>> round(float(outcome.values[0]) / 1e6, 2)
    1.0
    """
    if isinstance(problem.law, (DMTLaw, UnitBranchLaw)):
        problem.explicit = True
        try:
            problem.reweight(np.array([s.value for s in specs], float))
            first = _explicit_stage(problem, specs, source, what)
            problem.reweight(first.values)
            first = _explicit_stage(problem, restart_specs(specs, first.values), source, what)
        finally:
            problem.explicit = False
        specs = restart_specs(specs, first.values)
    return least_squares_fit(problem.residual, problem.jacobian, specs, source=source,
                             what=what, n_points=problem.n_points)


def _explicit_stage(problem, specs, source, what):
    """One pass of :func:`solve`'s explicit first stage.  When it does not converge
    because the contact point runs away from the sweep (an adhesive curve whose pull
    extends far beyond its contact branch, as tethers and long unbinding do on cells
    and gels, leaves the law a degenerate direction: a distant contact with ever more
    adhesion), the FitError says so instead of only counting evaluations."""
    outcome = least_squares_fit(problem.residual, problem.jacobian, specs, source=source,
                                what=what, check=False)
    if outcome.status > 0 and np.all(np.isfinite(outcome.values)):
        return outcome
    z0 = float(outcome.values[-1])
    low, high = float(np.min(problem.z)), float(np.max(problem.z))
    if np.isfinite(z0) and not low - (high - low) <= z0 <= high + (high - low):
        raise FitError(f"the {what} does not settle: its contact point runs to {z0:.3g} m, "
                       f"far outside the fitted sweep ({low:.3g} to {high:.3g} m), with "
                       "ever more adhesion; the model does not describe this curve (an "
                       "adhesion that reaches far beyond the contact, such as tethers?)",
                       source=source)
    raise FitError(f"the {what} did not converge after {outcome.nfev} evaluations "
                   f"({outcome.message})", source=source)


def solve_near(problem, specs, source, what, tolerance=0.01):
    """:func:`solve` from a start already close to the optimum.

    A neighbouring point of the lambda profile, or its lowest one.

    The explicit first stage of :func:`solve` exists to bring a distant start close, so
    it is skipped.  With lambda fixed (no bounds) the damped Gauss-Newton steps of
    :func:`levenberg_marquardt` take over; with lambda free the general solver, whose
    tight convergence follows the narrow, curved valleys of lambda to their floor (a
    Gauss-Newton step there can be a small fraction of lambda's wide stderr long before
    the floor).  The full :func:`solve` runs only when they fail.

    Parameters
    ----------
    problem : Problem
        The fit problem.
    specs : list of ParameterSpec
        The start (close to the optimum) and scales.
    source, what : str
        The curve and what is fitted, for error messages.
    tolerance : float
        That of :func:`levenberg_marquardt`.

    Returns
    -------
    afmid.fitting.LeastSquaresOutcome

    Raises
    ------
    FitError
        As :func:`solve`, when every solver fails.

    Examples
    --------
    >>> problem, specs = example_problem()
    >>> outcome = solve_near(problem, specs, 'simulated', 'Hertz fit')
    >>> round(float(outcome.values[0]) / 1e6, 2)
    1.0
    """
    try:
        outcome = levenberg_marquardt(problem, specs, tolerance=tolerance)
        if outcome is None:
            outcome = least_squares_fit(problem.residual, problem.jacobian, specs,
                                        source=source, what=what, n_points=problem.n_points)
        return outcome
    except FitError:
        return solve(problem, specs, source, what)


def levenberg_marquardt(problem, specs, *, tolerance=0.01, max_iterations=MAX_STEPS):
    """Least squares of a smooth problem by damped Gauss-Newton steps, or None.

    A smooth problem has no fold and no penalty rows; the steps are in the optimiser's
    O(1) variables; None when they do not settle.

    For the power laws from their closed-form start this needs a handful of steps, each
    one equilibrium solve and the analytic Jacobian: far less than a general solver's
    bookkeeping.  The steps are those of the one core,
    :func:`afmid.fitting.solver.damped_gauss_newton`, with its force rules
    (``MARQUARDT_RULES``: plain Gauss-Newton first, the Aitken stretch where it converges
    only linearly, closed-form 2 x 2 normal equations).  Convergence: no parameter moves
    by more than ``tolerance`` of its own standard error.  The outcome is what
    :func:`~afmid.fitting.least_squares_fit` returns (covariance from the Jacobian,
    scaled by the reduced chi-square); None sends the caller to that general solver.

    Parameters
    ----------
    problem : Problem
        A smooth problem (not explicit, no fold).
    specs : list of ParameterSpec
        Start and scales; bounded specs give None.
    tolerance : float
        Convergence, in standard errors of each parameter.
    max_iterations : int
        Accepted steps without convergence that give up (``MARQUARDT_RULES.max_steps``).

    Returns
    -------
    afmid.fitting.LeastSquaresOutcome or None

    Examples
    --------
    >>> problem, specs = example_problem()
    >>> outcome = levenberg_marquardt(problem, specs)
    >>> round(float(outcome.values[0]) / 1e6, 2), outcome.message
    (1.0, 'damped Gauss-Newton converged')
    """
    if bounded(specs):
        return None                     # the general solver handles bounds
    scaling = Scaling(specs)
    dof = max(problem.n_points - len(scaling.varied), 1)
    rules = (MARQUARDT_RULES if max_iterations == MAX_STEPS
             else replace(MARQUARDT_RULES, max_steps=max_iterations))

    def converged(old, new, step, system):
        return CONVERGED if np.all(np.abs(step) <= tolerance * system.spread) else 0

    with np.errstate(all="ignore"):
        point = _Point.at(problem, scaling, scaling.start, dof)
        if point is None:
            return None
        point, status, nfev = damped_gauss_newton(point, rules, converged)
        if status != CONVERGED:
            return None
        J = problem.jacobian(point.values)[:, scaling.varied]
    if not np.all(np.isfinite(point.values)):
        return None
    J = J[:problem.n_points]
    return LeastSquaresOutcome(specs=list(specs), values=point.values,
                               covariance=small_covariance(J, point.chi2 / dof),
                               residual=point.r[:problem.n_points], chi_square=point.chi2,
                               n_points=problem.n_points, n_varys=len(scaling.varied),
                               nfev=nfev, message="damped Gauss-Newton converged",
                               units={sp.name: sp.unit for sp in specs})


class _Point:
    """One trial point of :func:`levenberg_marquardt`: variables x, SI values, residual r
    and its chi-square; its system is the normal equations of the problem's Jacobian."""

    __slots__ = ("x", "values", "r", "chi2", "problem", "scaling", "dof")

    @classmethod
    def at(cls, problem, scaling, x, dof):
        """The point at x, or None where the residual is not finite."""
        values = scaling.si(x)
        r = problem.residual(values)
        chi2 = float(r @ r)                 # NaN or inf if any element is
        if not np.isfinite(chi2):
            return None
        self = cls()
        self.x, self.values, self.r, self.chi2 = x, values, r, chi2
        self.problem, self.scaling, self.dof = problem, scaling, dof
        return self

    def moved(self, step):
        return _Point.at(self.problem, self.scaling, self.x + step, self.dof)

    def system(self):
        """The normal equations here: from the Jacobian for the explicit residual and the
        adhesive laws, else fused from the smooth columns (no Jacobian matrix built)."""
        problem, scaling = self.problem, self.scaling
        if problem.explicit or problem.law.adhesive:
            J = problem.jacobian(self.values)[:, scaling.varied] * scaling.derivative(self.x)
            return NormalEquations.from_jacobian(J, self.r, self.chi2, self.dof)
        columns = problem.smooth_columns(self.values, scaling.varied.tolist())
        return NormalEquations.from_columns(columns, scaling.derivative(self.x).tolist(),
                                            self.r, self.chi2, self.dof)


def deflection_noise(prepared) -> float:
    """Deflection noise (m) from the baseline; a tiny floor keeps the scaling finite.

    Parameters
    ----------
    prepared : PreparedSegment
        A prepared segment (its baseline's ``noise`` and its deflection).

    Returns
    -------
    float
        sigma_d (m), at least 1e-9 of the largest deflection.

    Examples
    --------
    >>> from types import SimpleNamespace
    >>> prepared = SimpleNamespace(baseline=SimpleNamespace(noise=0.0),
    ...                            deflection=np.array([0.0, 2e-9]))
    >>> deflection_noise(prepared)
    2e-18
    """
    noise = float(getattr(prepared.baseline, "noise", 0.0) or 0.0)
    scale = float(np.max(np.abs(prepared.deflection))) or 1e-9
    return noise if np.isfinite(noise) and noise > 1e-9 * scale else 1e-9 * scale


def example_problem(n=200, seed=0):
    """A simulated Hertz fit window and the specs of its fit: the examples' data.

    E* 1 MPa, R 30 nm, k_c 0.1 N/m, contact point at z = 0 within z = +-50 nm, white
    deflection noise of 0.1 nm.

    Parameters
    ----------
    n : int
        Points.
    seed : int
        Of the noise.

    Returns
    -------
    (Problem, list of ParameterSpec)
        The problem and :func:`make_specs` from E* 0.5 MPa and z0 = 0.

    Examples
    --------
    >>> problem, specs = example_problem()
    >>> problem.n_points, problem.k
    (200, 0.1)
    """
    from .laws import make_law

    law = make_law("hertz", 30e-9, None)
    z = np.linspace(-50e-9, 50e-9, n)
    delta = law.equilibrium(np.array([1e6]), z, 0.1)[0]
    d = z - delta + np.random.default_rng(seed).normal(0.0, 1e-10, n)
    problem = Problem(law, z, d, 0.1, 1e-10)
    return problem, make_specs(law, [5e5], 0.0, 10e-9)
