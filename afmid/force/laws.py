"""The contact laws as a fit sees them, at law parameters p (SI, in ``names`` order)::

    evaluate(p, delta)        -> F, dF/d delta, dF/d p (columns), at fixed delta
    equilibrium(p, u, k)      -> delta solving delta + F(delta)/k = u  (u = z - z0)
    start(delta, force, F_po) -> rough p from the data, for the optimiser's start

and the adhesive ones (a branch that ends at a fold)::

    fold_gradient(p, u, k)    -> d F_fold/d p, d u_fold/d p (rows of points held there)

:class:`PowerLaw` (Hertz, cone, pyramid) and :class:`DMTLaw` take their force from
:mod:`afmid.models.contact`; :class:`UnitBranchLaw` (JKR, Maugis-Dugdale) interpolates
the unit branch in Johnson-Greenwood units (:class:`UnitBranch`).  Package-internal:
the names without underscore are shared by the force modules, not a user API.
"""

from __future__ import annotations

import math

import numpy as np

from ..models.contact import cone_force, hertz_force, pull_off_force, pyramid_force
from ..models.quasistatic import power_law_equilibrium, power_law_terms
from .branch_laws import FOLD_PENALTY_WEIGHT, UnitBranch, UnitBranchLaw

__all__ = ["PowerLaw", "DMTLaw", "UnitBranch", "UnitBranchLaw", "make_law", "ADHESIVE",
           "SHARP", "MIN_CONTACT_POINTS", "LAM_RANGE", "FOLD_PENALTY_WEIGHT"]


ADHESIVE = ("dmt", "jkr", "maugis")


SHARP = ("hertz_cone", "hertz_pyramid")


MIN_CONTACT_POINTS = 10      # in the fit window with delta > 0 at the start


LAM_RANGE = (0.01, 100.0)    # where the Maugis-Dugdale branch is robust (models.contact)


class PowerLaw:
    """Non-adhesive indenters F = E* c delta^n: Hertz (n = 3/2), cone and pyramid (n = 2).

    Parameters
    ----------
    model : {'hertz', 'hertz_cone', 'hertz_pyramid', 'dmt'}
        The indenter ('dmt': the Hertz part of :class:`DMTLaw`).
    R : float or None
        Tip radius (m), for a sphere.
    half_angle : float or None
        Half-opening angle (rad), for a cone or pyramid.

    Examples
    --------
    >>> law = PowerLaw("hertz", 30e-9, None)
    >>> law.exponent, round(float(law.coefficient / np.sqrt(30e-9)), 4)   # c = 4/3 sqrt(R)
    (1.5, 1.3333)
    """

    names = ("E_star",)
    adhesive = False            # a branch that ends at a fold (penalty rows, Problem)

    def __init__(self, model, R, half_angle):
        self.model, self.R, self.half_angle = model, R, half_angle
        self.exponent = 1.5 if model == "hertz" else 2.0
        self.coefficient = float(self.unit_force(np.array([1.0]))[0])   # c: g at 1 m
        self._last = None       # the last equilibrium: the Newton start of the next one

    def unit_force(self, delta):
        """g(delta) = F / E*, from the package's force laws (zero for delta <= 0).

        Parameters
        ----------
        delta : numpy.ndarray
            Indentation (m).

        Returns
        -------
        numpy.ndarray
            F / E* (m^2).

        Examples
        --------
        >>> law = make_law("hertz", 30e-9, None)
        >>> float(law.unit_force(np.array([-1e-9, 1e-8]))[0])
        0.0
        """
        if self.model in ("hertz", "dmt"):
            return hertz_force(delta, 1.0, self.R)
        law = cone_force if self.model == "hertz_cone" else pyramid_force
        return law(delta, 1.0, self.half_angle)

    def evaluate(self, p, delta):
        """F, dF/d delta and dF/d p at ``delta``.

        g = c delta^n (the same law as :meth:`unit_force`, with c taken from it) and its
        slope n c delta^(n - 1), both from one power delta^(n - 1) (zero for delta <= 0);
        dF/d E* is g.

        Parameters
        ----------
        p : numpy.ndarray
            The law parameters (E* in Pa).
        delta : numpy.ndarray
            Indentation (m).

        Returns
        -------
        (numpy.ndarray, numpy.ndarray, numpy.ndarray)
            F (N), dF/d delta (N/m), and dF/d p as (points x parameters).

        Examples
        --------
        >>> law = make_law("hertz", 30e-9, None)
        >>> F, slope, columns = law.evaluate(np.array([1e6]), np.array([1e-8]))
        >>> bool(np.isclose(slope[0], 1.5 * F[0] / 1e-8)), columns.shape
        (True, (1, 1))
        """
        g, slope = power_law_terms(delta, self.coefficient, self.exponent)
        return p[0] * g, p[0] * slope, g[:, None]

    def linear_start(self, z, d, k, noise):
        """(E*, z0) in closed form, or None when too few points are clearly in contact.

        F^(1/n) = (c E*)^(1/n) ((z - d) - z0) is a line in the tip position z - d,
        fitted by weighted least squares (weights F^(2 - 2/n), the inverse variance of
        F^(1/n) for white deflection noise) on the points pushed clearly into contact
        (F above 3 noise sigmas).

        Parameters
        ----------
        z, d : numpy.ndarray
            Piezo extension and deflection (m).
        k : float
            Spring constant (N/m).
        noise : float
            Deflection noise (m).

        Returns
        -------
        (float, float) or None
            E* (Pa) and z0 (m).

        Examples
        --------
        >>> from afmid.force.problem import example_problem
        >>> problem, _ = example_problem()
        >>> E, z0 = problem.law.linear_start(problem.z, problem.d, 0.1, 1e-10)
        >>> round(float(E) / 1e6, 1), bool(abs(z0) < 1e-9)
        (1.0, True)
        """
        force = k * d
        pick = force > max(3.0 * k * noise, 0.02 * float(np.max(force, initial=0.0)))
        if np.count_nonzero(pick) < MIN_CONTACT_POINTS:
            return None
        n = self.exponent
        y = force[pick] ** (1.0 / n)
        x = z[pick] - d[pick]
        w = force[pick] ** (2.0 - 2.0 / n)
        sw, x_mean = w.sum(), (w @ x) / w.sum()
        y_mean = (w @ y) / sw
        dx = x - x_mean
        sxx = w @ (dx * dx)
        slope = (w @ (dx * (y - y_mean))) / sxx if sxx > 0 else 0.0
        if not (np.isfinite(slope) and slope > 0):
            return None
        return slope ** n / self.coefficient, float(x_mean - y_mean / slope)

    def equilibrium(self, p, u, k):
        """The lever's equilibrium: delta + (E* c delta^n + F0)/k = u at every point.

        By Newton steps from above (h is convex and increasing in delta >= 0, so they
        converge monotonically).  Out of contact the free tip has delta = u.  DMT's
        branch ends at delta = 0, at u_fold = F0/k: points beyond (``beyond``) have no
        contact equilibrium and are held at the end of the branch (see
        :class:`~afmid.force.problem.Problem`).

        Parameters
        ----------
        p : numpy.ndarray
            The law parameters.
        u : numpy.ndarray
            z - z0 (m).
        k : float
            Spring constant (N/m).

        Returns
        -------
        (numpy.ndarray, numpy.ndarray, float)
            delta (m), ``beyond`` (bool), u_fold (m; -inf without a fold).

        Examples
        --------
        >>> law = make_law("hertz", 30e-9, None)
        >>> delta, beyond, fold = law.equilibrium(np.array([1e6]), np.array([-1e-9, 2e-8]), 0.1)
        >>> float(delta[0]), bool(0 < delta[1] < 2e-8), fold
        (-1e-09, True, -inf)
        """
        dmt = self.model == "dmt"
        fold = self.load_offset(p) / k if dmt else 0.0
        # delta + alpha delta^n = u - F0/k where in contact
        # (afmid.models.quasistatic.power_law_equilibrium), from the last solution (at
        # nearby parameters, as an optimiser asks for) when there is one
        v = u - fold
        alpha = p[0] * self.coefficient / k
        inside = v > 0
        guess = self._last
        start = (np.maximum(guess[inside], 0.0) if guess is not None and len(guess) == len(u)
                 else None)
        delta = np.zeros_like(u) if dmt else u.copy()
        delta[inside] = power_law_equilibrium(v[inside], alpha, self.exponent, start=start)
        # a trial the optimiser rejects as non-finite must not poison the next start
        self._last = delta if math.isfinite(float(delta[-1] + delta[0])) else None
        if not dmt:
            return delta, np.zeros(len(u), bool), -np.inf
        return delta, u < fold, fold

    def start(self, delta, force, pull_off):
        """Start parameters from indentations and forces: E* by least squares on g.

        Parameters
        ----------
        delta : numpy.ndarray
            Indentation (m) from the data.
        force : numpy.ndarray
            Force (N).
        pull_off : float
            Pull-off force (N; not used by a power law).

        Returns
        -------
        list of float
            [E*] (Pa).

        Examples
        --------
        >>> law = make_law("hertz", 30e-9, None)
        >>> delta = np.array([1e-8, 2e-8])
        >>> [round(v / 1e6, 3) for v in law.start(delta, 1e6 * law.unit_force(delta), 0.0)]
        [1.0]
        """
        g = self.unit_force(delta)
        return [max(float(force @ g) / max(float(g @ g), 1e-300), 1e-300)]


class DMTLaw(PowerLaw):
    """DMT: Hertz plus the constant adhesive load outside the contact, -2 pi w R.

    Parameters
    ----------
    R : float
        Tip radius (m).

    Examples
    --------
    >>> law = DMTLaw(20e-9)
    >>> law.names, bool(np.isclose(law.pull_off_per_w, -2 * np.pi * 20e-9))
    (('E_star', 'work_of_adhesion'), True)
    """

    names = ("E_star", "work_of_adhesion")
    adhesive = True

    def __init__(self, R):
        super().__init__("hertz", R, None)
        self.model = "dmt"
        self.pull_off_per_w = float(pull_off_force("dmt", R, 1.0))

    def load_offset(self, p):
        """Load at the point of contact (N): the pull-off -2 pi w R.

        Parameters
        ----------
        p : numpy.ndarray
            (E*, w).

        Returns
        -------
        float

        Examples
        --------
        >>> law = DMTLaw(20e-9)
        >>> bool(np.isclose(law.load_offset(np.array([1e6, 0.02])), -2 * np.pi * 0.02 * 20e-9))
        True
        """
        return p[1] * self.pull_off_per_w

    def fold_gradient(self, p, u, k):
        """(dF_fold/dp, du_fold/dp): how the end of the branch moves with the parameters.

        The branch ends at delta = 0, where F = F0 and u = F0/k (:meth:`equilibrium`),
        F0 = -2 pi w R.

        Parameters
        ----------
        p : numpy.ndarray
            (E*, w).
        u : numpy.ndarray
            z - z0 (m; not needed here).
        k : float
            Spring constant (N/m).

        Returns
        -------
        (numpy.ndarray, numpy.ndarray)
            One entry per parameter.

        Examples
        --------
        >>> force, position = DMTLaw(20e-9).fold_gradient(np.array([1e6, 0.02]), None, 0.1)
        >>> float(force[0]), bool(np.isclose(position[1], force[1] / 0.1))
        (0.0, True)
        """
        force_gradient = np.array([0.0, self.pull_off_per_w])
        return force_gradient, force_gradient / k

    def evaluate(self, p, delta):
        """F, dF/d delta and dF/d p at ``delta``: Hertz's plus the load -2 pi w R.

        Parameters
        ----------
        p : numpy.ndarray
            (E* in Pa, w in J/m^2).
        delta : numpy.ndarray
            Indentation (m).

        Returns
        -------
        (numpy.ndarray, numpy.ndarray, numpy.ndarray)
            F (N), dF/d delta (N/m), and dF/d p as (points x 2): g = F_Hertz/E* for
            E*, the pull-off per w for w.

        Examples
        --------
        >>> F, slope, columns = DMTLaw(20e-9).evaluate(np.array([1e6, 0.02]),
        ...                                            np.array([0.0, 1e-8]))
        >>> bool(np.isclose(F[0], -2 * np.pi * 0.02 * 20e-9)), columns.shape
        (True, (2, 2))
        """
        hertz, slope, columns = super().evaluate(p, delta)
        g = columns[:, 0]
        return (hertz + self.load_offset(p), slope,
                np.column_stack([g, np.full_like(g, self.pull_off_per_w)]))

    def start(self, delta, force, pull_off):
        """Start parameters: E* as for Hertz on the force above the pull-off, w from it.

        Parameters
        ----------
        delta : numpy.ndarray
            Indentation (m) from the data.
        force : numpy.ndarray
            Force (N).
        pull_off : float
            Pull-off force (N, negative).

        Returns
        -------
        list of float
            [E* (Pa), w (J/m^2)].

        Examples
        --------
        >>> law = DMTLaw(20e-9)
        >>> round(law.start(np.array([1e-8]), np.array([1e-9]), -2.5e-9)[1], 3)
        0.02
        """
        return super().start(delta, force - pull_off, 0.0) + [pull_off / self.pull_off_per_w]


def make_law(model, R, half_angle):
    """The law the fit of ``model`` uses.

    Parameters
    ----------
    model : str
        'hertz', 'hertz_cone', 'hertz_pyramid', 'dmt', 'jkr' or 'maugis'.
    R : float or None
        Tip radius (m).
    half_angle : float or None
        Half-opening angle (rad) of a cone or pyramid.

    Returns
    -------
    PowerLaw, DMTLaw or UnitBranchLaw

    Examples
    --------
    >>> type(make_law("dmt", 20e-9, None)).__name__, make_law("hertz_cone", None, 0.3).exponent
    ('DMTLaw', 2.0)
    """
    if model in ("hertz",) + SHARP:
        return PowerLaw(model, R, half_angle)
    if model == "dmt":
        return DMTLaw(R)
    return UnitBranchLaw(model, R)
