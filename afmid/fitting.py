"""The fit result every afmid job returns, and the numerics they share.

A fitter describes its parameters in SI (:class:`ParameterSpec`: value, unit, and a
scale that maps them to O(1) numbers for the optimiser, physics.md section 2),
hands residual and Jacobian functions written in SI to :func:`least_squares_fit`,
and wraps the outcome in a :class:`FitResult` subclass::

    specs = [ParameterSpec("E_star", 1e6, "Pa"), ParameterSpec("contact_point", z0, "m",
                                                               scale=1e-8, offset=z0)]
    outcome = least_squares_fit(residual, jacobian, specs, source=curve.source)
    result = FitResult(outcome.params, units=outcome.units, ...)

Uncertainties are never silent: when the covariance cannot be estimated the
parameter's ``stderr`` stays None and the result's ``warnings`` say so, and a fit
that did not converge or produced non-finite numbers raises :class:`FitError`
instead of returning.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field

import lmfit
import numpy as np
from scipy.optimize import least_squares

from .errors import AfmidError, DataError, FitError
from .export import jsonable, write_json
from .numbers import format_number, format_parts, format_quantity
from .plotting import get_axes
from .selection import Selection, selection_lines

__all__ = ["ParameterSpec", "LeastSquaresOutcome", "least_squares_fit",
           "damped_gauss_newton_fit", "covariance_from_jacobian",
           "covariance_from_perturbations", "autocorrelation_inflation",
           "stderr_from_covariance", "build_parameters", "propagate_derived",
           "check_finite_parameters", "FitResult"]

# Relative singular value below which J^T J counts as singular: the directions it
# leaves are not determined by the data, and 1/s^2 would only report rounding.
_RANK_TOLERANCE = 1e-10


# --------------------------------------------------------------------------- scaling

@dataclass(frozen=True)
class ParameterSpec:
    """One fit parameter, in SI, with the map to the optimiser's O(1) variable x.

    SI value = ``offset + scale * x`` (or ``exp(x)`` times ``scale`` when ``log``:
    for positive parameters spanning decades, such as the Maugis-Dugdale lambda).
    ``scale`` defaults to the magnitude of the initial ``value``.  ``min``/``max``
    are SI bounds; ``vary=False`` keeps the value fixed.
    """

    name: str
    value: float
    unit: str = ""
    scale: float | None = None
    offset: float = 0.0
    log: bool = False
    min: float = -np.inf
    max: float = np.inf
    vary: bool = True

    @property
    def step(self) -> float:
        """The SI size of one unit of the optimiser's variable (at the initial value)."""
        if self.scale is not None:
            return float(self.scale)
        magnitude = abs(self.value - self.offset)
        return float(magnitude) if magnitude > 0 and np.isfinite(magnitude) else 1.0

    def to_internal(self, value):
        if self.log:
            return np.log(np.asarray(value, float) / self.step)
        return (np.asarray(value, float) - self.offset) / self.step

    def to_si(self, x):
        if self.log:
            return self.step * np.exp(x)
        return self.offset + self.step * np.asarray(x, float)

    def derivative(self, x):
        """dSI/dx at x: the column factor from SI to optimiser Jacobians."""
        return self.step * np.exp(x) if self.log else self.step

    def internal_bounds(self):
        low, high = self.min, self.max
        if self.log:
            low = max(low, 0.0)
            return (np.log(low / self.step) if low > 0 else -np.inf,
                    np.log(high / self.step) if np.isfinite(high) else np.inf)
        return tuple(sorted(((low - self.offset) / self.step, (high - self.offset) / self.step)))


# --------------------------------------------------------------------------- uncertainties

def covariance_from_jacobian(jacobian, reduced_chi_square):
    """Covariance of the parameters, redchi (J^T J)^-1, or None when J^T J is singular.

    ``jacobian`` is d(residual)/d(parameter) at the solution, in the units the
    covariance is wanted in.  Scaling by the reduced chi-square makes the stderr
    follow the scatter of the residual when the noise level is not known.
    The inverse goes through the SVD of J with the columns normalised, so that
    parameters of very different magnitudes do not hide a rank deficiency.
    """
    J = np.asarray(jacobian, float)
    if J.ndim != 2 or J.shape[0] <= J.shape[1] or not np.all(np.isfinite(J)):
        return None
    norms = np.linalg.norm(J, axis=0)
    if np.any(norms == 0) or not np.isfinite(reduced_chi_square):
        return None
    _, s, vt = np.linalg.svd(J / norms, full_matrices=False)
    if s[-1] <= _RANK_TOLERANCE * s[0]:
        return None
    inverse = (vt.T / s ** 2) @ vt
    return reduced_chi_square * inverse / np.outer(norms, norms)


def stderr_from_covariance(covariance, names, *, warnings: list):
    """{name: stderr or None} from a covariance matrix, refusing to invent certainty.

    A missing covariance, or a diagonal element that is negative, zero or not
    finite, gives None for that parameter and a sentence in ``warnings`` saying
    that its uncertainty could not be estimated: the number must then not be
    read as certain.
    """
    names = list(names)
    if covariance is None:
        if names:
            warnings.append("the uncertainties of " + ", ".join(names) + " could not be "
                            "estimated (the covariance matrix is singular: the data do not "
                            "determine every parameter); treat these values as unconstrained")
        return {name: None for name in names}
    variance = np.diag(np.asarray(covariance, float))
    out = {}
    for name, var in zip(names, variance):
        if np.isfinite(var) and var > 0:
            out[name] = float(np.sqrt(var))
        else:
            out[name] = None
            warnings.append(f"the uncertainty of {name} could not be estimated "
                            f"(variance {var:.3g}); treat its value as unconstrained")
    return out


def covariance_from_perturbations(jacobian, perturbations):
    """Covariance that nuisance quantities held fixed in a fit add to its parameters.

    ``jacobian`` is d(residual)/d(parameter) at the solution; each entry of
    ``perturbations`` is the change of the residual vector when one independent
    nuisance (a baseline offset, a tilt, ...) moves by one standard deviation.  To
    first order the fit then moves by -(J^T J)^-1 J^T dr, and the sum of the outer
    products of these shifts is the covariance to add to the fit's own.  None when
    J^T J is singular.
    """
    J = np.asarray(jacobian, float)
    if not perturbations:
        return np.zeros((J.shape[1], J.shape[1]))
    norms = np.linalg.norm(J, axis=0)      # columns in SI can differ by 1e20
    if np.any(norms == 0):
        return None
    try:
        shifts = np.linalg.lstsq(J / norms, np.column_stack(perturbations), rcond=None)[0]
    except np.linalg.LinAlgError:
        return None
    shifts = shifts / norms[:, None]
    if not np.all(np.isfinite(shifts)):
        return None
    return shifts @ shifts.T


def autocorrelation_inflation(residual, *, significance=2.0):
    """(factor, rho): how much to widen a stderr for residuals that are not independent.

    Least squares assumes independent residuals; a model that misses the shape of the
    data (or drift, ripple) leaves neighbouring residuals alike.  With the lag-1
    autocorrelation rho of an AR(1) picture the data hold n (1 - rho)/(1 + rho)
    independent points, so the stderr grows by sqrt((1 + rho)/(1 - rho)).  Only rho
    above ``significance``/sqrt(n) counts, so white noise keeps factor 1.
    """
    r = np.asarray(residual, float)
    r = r - r.mean() if len(r) else r
    norm = float(r @ r)
    if len(r) < 4 or norm == 0.0:
        return 1.0, 0.0
    rho = float(r[1:] @ r[:-1]) / norm
    if rho <= significance / np.sqrt(len(r)):
        return 1.0, rho
    rho = min(rho, 0.99)
    return float(np.sqrt((1.0 + rho) / (1.0 - rho))), rho


def _correlations(covariance):
    sd = np.sqrt(np.clip(np.diag(covariance), 0.0, None))
    with np.errstate(divide="ignore", invalid="ignore"):
        corr = covariance / np.outer(sd, sd)
    return np.clip(np.nan_to_num(corr), -1.0, 1.0)


def build_parameters(specs, values, covariance, *, warnings: list,
                     derived=()) -> lmfit.Parameters:
    """lmfit Parameters in SI from fitted ``values`` and the SI covariance of the varied ones.

    Each varied parameter gets its stderr (None with a warning when it cannot be
    estimated) and its correlations with the other varied parameters.  ``derived``:
    (name, source, factor) triples, each adding ``name`` = source * factor right after
    ``source`` (see :func:`propagate_derived`).
    """
    after = {source: (name, factor) for name, source, factor in derived}
    params = lmfit.Parameters()
    for spec, value in zip(specs, values):
        params.add(spec.name, value=float(value), vary=spec.vary,
                   min=spec.min, max=spec.max)
        params[spec.name].init_value = float(spec.value)
        if spec.name in after:
            name, factor = after[spec.name]
            params.add(name, expr=f"{spec.name}*{factor!r}")
    varied = [spec.name for spec in specs if spec.vary]
    stderr = stderr_from_covariance(covariance, varied, warnings=warnings)
    for name in varied:
        params[name].stderr = stderr[name]
    if covariance is not None:
        corr = _correlations(covariance)
        for i, name in enumerate(varied):
            params[name].correl = {other: float(corr[i, j]) for j, other in enumerate(varied)
                                   if j != i and stderr[name] is not None
                                   and stderr[other] is not None}
    propagate_derived(params, derived)
    return params


def propagate_derived(params, derived):
    """Give each derived parameter (name, source, factor) the stderr of its source times
    ``factor`` and the source's correlations (call again after changing a source's stderr)."""
    for name, source, factor in derived:
        stderr = params[source].stderr
        params[name].stderr = None if stderr is None else stderr * factor
        params[name].correl = dict(params[source].correl or {}) or None


def check_finite_parameters(params, *, source=None, what="fit"):
    """Raise FitError when a parameter value is NaN or infinite."""
    bad = [name for name, p in params.items() if p.value is None or not np.isfinite(p.value)]
    if bad:
        raise FitError(f"the {what} produced non-finite values for {', '.join(bad)}",
                       source=source)


# --------------------------------------------------------------------------- the solver

@dataclass
class LeastSquaresOutcome:
    """What :func:`least_squares_fit` found: SI values, covariance and diagnostics.

    ``params`` (lmfit Parameters with stderr and correlations) is built on first
    use, since a fitter that refits (reweighting, profiles) only needs the last one.
    """

    specs: list
    values: np.ndarray              # SI values of every spec, in spec order
    covariance: np.ndarray | None   # SI covariance of the varied parameters
    residual: np.ndarray            # final residual, as the residual function returned it
    chi_square: float
    n_points: int
    n_varys: int
    nfev: int
    message: str
    units: dict
    warnings: list = field(default_factory=list)
    status: int = 1                 # scipy least_squares status: <= 0 means not converged

    @property
    def reduced_chi_square(self) -> float:
        return self.chi_square / max(self.n_points - self.n_varys, 1)

    @property
    def value(self) -> dict:
        """{name: SI value}."""
        return {s.name: float(v) for s, v in zip(self.specs, self.values)}

    @property
    def params(self) -> lmfit.Parameters:
        if not hasattr(self, "_params"):
            warnings = []
            self._params = build_parameters(self.specs, self.values, self.covariance,
                                            warnings=warnings)
            self.warnings.extend(w for w in warnings if w not in self.warnings)
        return self._params


def least_squares_fit(residual, jacobian, specs, *, source=None, what="fit",
                      max_nfev=200, x_scale=1.0, loss="linear", check=True, n_points=None):
    """Minimise sum(residual(values)^2) over the varied specs, in O(1) variables.

    ``residual(values)`` and ``jacobian(values)`` take the SI values of every spec
    (in spec order) and return the residual vector and d(residual)/d(value) (shape
    n x len(specs); columns of fixed parameters are ignored).  ``jacobian=None``
    uses finite differences in the optimiser's variables.  The residual should be
    O(1) too (divide by the noise level).  ``n_points``: the number of data rows
    when penalty rows (zero at an admissible solution) follow them; the degrees of
    freedom, ``outcome.residual`` and the covariance then count the data rows only (a
    penalty row left at a solution on the edge of the admissible range is a bound,
    not a measurement, and must not shrink the stderr).  Raises FitError
    when the solver does not converge or returns non-finite values (``check=False``
    returns it anyway, for callers that accept a failed point).
    """
    specs = list(specs)
    varied = np.array([i for i, s in enumerate(specs) if s.vary], int)
    if len(varied) == 0:
        raise FitError(f"the {what} has no free parameter", source=source)
    si, derivative = _internal_map(specs, varied)

    def fun(x):
        return residual(si(x))

    def jac(x):
        return np.asarray(jacobian(si(x)), float)[:, varied] * derivative(x)

    x0 = np.array([specs[i].to_internal(specs[i].value) for i in varied], float)
    bounds = np.array([specs[i].internal_bounds() for i in varied], float).T
    x0 = _inside(x0, bounds)
    bounded = np.any(np.isfinite(bounds))
    method = "trf" if bounded or loss != "linear" else "lm"
    with np.errstate(all="ignore"):
        try:
            solution = least_squares(fun, x0, jac="2-point" if jacobian is None else jac,
                                     bounds=(bounds[0], bounds[1]), method=method,
                                     x_scale=x_scale, loss=loss, max_nfev=max_nfev)
        except ValueError as exc:     # residuals not finite at the start
            raise FitError(f"the {what} cannot start: {exc}", source=source) from None
    r = solution.fun
    chi_square = float(r @ r)
    n_data = len(r) if n_points is None else int(n_points)
    outcome_warnings = []
    if check:
        _check_solution(solution, chi_square, source, what)
    with np.errstate(over="ignore"):
        values = si(solution.x)
    dof = max(n_data - len(varied), 1)
    with np.errstate(all="ignore"):
        J_si = solution.jac[:n_data] / derivative(solution.x)
    covariance = covariance_from_jacobian(J_si, chi_square / dof)
    at_bound = [specs[i].name for k, i in enumerate(varied) if solution.active_mask[k] != 0]
    if at_bound:
        outcome_warnings.append("at a bound of its allowed range: " + ", ".join(at_bound)
                                + " (the best value may lie outside; its stderr is not "
                                "meaningful)")
    if check and not np.all(np.isfinite(values)):
        bad = [s.name for s, v in zip(specs, values) if not np.isfinite(v)]
        raise FitError(f"the {what} produced non-finite values for {', '.join(bad)}",
                       source=source)
    return LeastSquaresOutcome(specs=specs, values=values, covariance=covariance,
                               residual=r[:n_data], chi_square=chi_square, n_points=n_data,
                               n_varys=len(varied),
                               nfev=int(solution.nfev), message=str(solution.message),
                               units={s.name: s.unit for s in specs},
                               warnings=outcome_warnings, status=int(solution.status))


def damped_gauss_newton_fit(evaluate, specs, *, source=None, what="fit", max_nfev=200,
                            ftol=1e-9, xtol=1e-9, abandon=None, covariance=True):
    """Levenberg-Marquardt on the normal equations, for unbounded smooth problems.

    ``evaluate(values)`` returns (residual, jacobian) at the SI values of every spec
    (one call: they usually share most of the work).  A complex residual counts its
    real and imaginary parts as separate residuals (chi-square sum |r|^2, normal
    matrix Re J^H J), without stacking them.  The same optimiser variables as
    :func:`least_squares_fit`; the normal equations of the column-scaled Jacobian
    are a few small BLAS products per step, several times cheaper than MINPACK's QR
    for tall problems.  ``abandon=(n, chi_square)``: stop after n evaluations while
    the chi-square is still above that (a trial that cannot win).  ``status`` 0 in
    the outcome: stopped by ``max_nfev`` or ``abandon``.  ``covariance=False`` skips
    the covariance (None) for trial fits that only need the chi-square.
    """
    specs = list(specs)
    varied = np.array([i for i, s in enumerate(specs) if s.vary], int)
    if len(varied) == 0:
        raise FitError(f"the {what} has no free parameter", source=source)
    to_si, derivative = _internal_map(specs, varied)
    x = np.array([specs[i].to_internal(specs[i].value) for i in varied], float)
    with np.errstate(all="ignore"):
        point = _Evaluation(evaluate, to_si, derivative, varied, x)
        if not point.finite:
            raise FitError(f"the {what} cannot start: non-finite residuals", source=source)
        point, nfev, status = _marquardt_loop(point, max_nfev, ftol, xtol, abandon)
        values = to_si(point.x)
        J_si = _real_stack(point.J) / derivative(point.x)
    residual = _real_stack(point.r)
    dof = max(len(residual) - len(varied), 1)
    return LeastSquaresOutcome(specs=specs, values=values,
                               covariance=(covariance_from_jacobian(J_si, point.chi / dof)
                                           if covariance else None),
                               residual=residual, chi_square=point.chi,
                               n_points=len(residual), n_varys=len(varied), nfev=nfev,
                               message=_MARQUARDT_MESSAGES[status],
                               units={s.name: s.unit for s in specs}, status=status)


_MARQUARDT_MESSAGES = {0: "stopped before converging (evaluation limit)",
                       1: "the chi-square stopped decreasing (ftol)",
                       2: "the step became negligible (xtol)"}


def _real_stack(a):
    a = np.asarray(a)
    return np.concatenate([a.real, a.imag]) if np.iscomplexobj(a) else a


def _internal_map(specs, varied):
    """(x -> SI values of every spec, x -> dSI/dx of the varied ones), vectorised:
    they run at every evaluation."""
    base = np.array([s.value for s in specs], float)
    step = np.array([specs[i].step for i in varied])
    offset = np.array([specs[i].offset for i in varied])
    log = np.array([specs[i].log for i in varied])

    def to_si(x):
        values = base.copy()
        values[varied] = np.where(log, step * np.exp(np.where(log, x, 0.0)), offset + step * x)
        return values

    def derivative(x):
        return np.where(log, step * np.exp(np.where(log, x, 0.0)), step)

    return to_si, derivative


class _Evaluation:
    """Residual, Jacobian (in optimiser variables) and chi-square at one point."""

    def __init__(self, evaluate, to_si, derivative, varied, x):
        self.args = (evaluate, to_si, derivative, varied)
        self.x = x
        r, J = evaluate(to_si(x))
        self.r = np.asarray(r)
        self.J = np.asarray(J)[:, varied] * derivative(x)
        self.chi = float(np.vdot(self.r, self.r).real)

    @property
    def finite(self):
        return bool(np.isfinite(self.chi) and np.all(np.isfinite(self.J)))

    def moved(self, step):
        return _Evaluation(*self.args, self.x + step)

    def normal_equations(self):
        """(scaled Gram matrix, scaled gradient, column norms)."""
        J, r = _real_stack(self.J), _real_stack(self.r)    # real BLAS: half the flops
        norms = np.linalg.norm(J, axis=0)
        norms[norms == 0] = 1.0
        A = J / norms
        return A.T @ A, A.T @ r, norms


def _marquardt_loop(point, max_nfev, ftol, xtol, abandon):
    """Damped Gauss-Newton steps; returns (point, evaluations, status)."""
    damping, nfev = 1e-3, 1
    gram, gradient, norms = point.normal_equations()
    while nfev < max_nfev:
        if abandon is not None and nfev >= abandon[0] and point.chi > abandon[1]:
            return point, nfev, 0
        try:
            step = -np.linalg.solve(gram + damping * np.eye(len(point.x)), gradient) / norms
        except np.linalg.LinAlgError:
            damping *= 10.0
            continue
        trial = point.moved(step)
        nfev += 1
        if trial.finite and trial.chi <= point.chi:
            small_step = np.all(np.abs(step) <= xtol * (xtol + np.abs(point.x)))
            drop = point.chi - trial.chi
            point = trial
            gram, gradient, norms = point.normal_equations()
            damping = max(damping / 10.0, 1e-12)
            if drop <= ftol * point.chi:
                return point, nfev, 1
            if small_step:
                return point, nfev, 2
        else:
            damping *= 10.0
            if damping > 1e12:
                return point, nfev, 2
    return point, nfev, 0


def _inside(x0, bounds):
    """x0 moved strictly inside finite bounds (least_squares refuses a start on a bound)."""
    low, high = bounds
    margin = 1e-9 * np.maximum(1.0, np.where(np.isfinite(high - low), high - low, 1.0))
    x0 = np.where(np.isfinite(low), np.maximum(x0, low + margin), x0)
    return np.where(np.isfinite(high), np.minimum(x0, high - margin), x0)


def _check_solution(solution, chi_square, source, what):
    if not np.all(np.isfinite(solution.x)) or not math.isfinite(chi_square):
        raise FitError(f"the {what} produced non-finite values ({solution.message})",
                       source=source)
    if solution.status <= 0:
        raise FitError(f"the {what} did not converge after {solution.nfev} evaluations "
                       f"({solution.message})", source=source)


# --------------------------------------------------------------------------- the result

def _format_value(value, stderr, unit):
    """'3.2847 ± 0.0019 MPa (0.059 %)': afmid's one number format (afmid.numbers),
    the relative error after it; a missing stderr is said, not hidden."""
    text = format_quantity(value, stderr, unit)
    if stderr is None or not math.isfinite(stderr):
        return f"{text} (stderr not estimated)"
    if value and math.isfinite(value):
        text += f" ({format_number(100 * stderr / abs(value), None, 2)} %)"
    return text


def _params_to_dict(params, units):
    out = {}
    for name, p in params.items():
        out[name] = {"value": p.value, "stderr": p.stderr, "unit": units.get(name, ""),
                     "vary": bool(p.vary), "min": p.min, "max": p.max, "expr": p.expr,
                     "init_value": p.init_value, "correl": dict(p.correl or {})}
    return out


def _params_from_dict(data, *, source=None):
    """lmfit Parameters from saved ones that :func:`result_schema.check_params` accepted:
    an ``expr`` is rebuilt from its parsed source and factor, never taken as written."""
    from .result_schema import derived_source
    params = lmfit.Parameters()
    for name, d in data.items():   # in order; expressions once every name exists
        params.add(name, value=_bound(d["value"], np.nan), vary=d.get("vary", True),
                   min=_bound(d.get("min"), -np.inf), max=_bound(d.get("max"), np.inf))
    for name, d in data.items():
        derived = derived_source(name, d.get("expr"), data, source=source)
        if derived:
            params[name].expr = f"{derived[0]}*{derived[1]!r}"
    for name, d in data.items():
        params[name].stderr = d.get("stderr")
        params[name].correl = dict(d.get("correl") or {}) or None
        params[name].init_value = d.get("init_value")
    return params


def _bound(value, default):
    return default if value is None else float(value)


class FitResult:
    """One fit: lmfit ``params`` in SI with stderr and correlations, and how it went.

    ``residual`` is data minus model in ``residual_unit`` over the ``n_points``
    fitted; ``chi_square`` is the sum of the squared residual the optimiser saw
    (``chi_square_unit``; weighted residuals may differ from ``residual``);
    ``warnings`` lists what a reader must know before trusting a number;
    ``data_range`` describes the data used.  Subclasses (one per job) add their
    own attributes through ``_extra_to_dict``/``_extra_from_dict`` so that every
    result survives ``FitResult.from_dict(result.to_dict())``.
    """

    kind = "fit"
    title = "Fit"
    _registry: dict = {}

    def __init_subclass__(cls, **kwargs):
        super().__init_subclass__(**kwargs)
        FitResult._registry[cls.kind] = cls

    def __init__(self, params, *, units=None, converged=True, residual=(), n_points=None,
                 n_varys=None, chi_square=None, chi_square_unit="", residual_unit="",
                 warnings=(), data_range=None, method="", message="", source=None,
                 selection=()):
        if converged:       # a result that says it converged never holds NaN
            check_finite_parameters(params, source=source)
        self.params = params
        self.units = dict(units or {})
        self.converged = bool(converged)
        self.residual = np.asarray(residual, float)
        self.n_points = int(len(self.residual) if n_points is None else n_points)
        self.n_varys = int(sum(p.vary for p in params.values()) if n_varys is None else n_varys)
        self.chi_square = float(self.residual @ self.residual if chi_square is None
                                else chi_square)
        self.chi_square_unit = chi_square_unit
        self.residual_unit = residual_unit
        self.warnings = list(warnings)
        self.data_range = dict(data_range or {})
        self.method = method
        self.message = message
        self.source = source
        self.selection = list(selection)

    @property
    def reduced_chi_square(self) -> float:
        return self.chi_square / max(self.n_points - self.n_varys, 1)

    @property
    def values(self) -> dict:
        """{name: value} in SI."""
        return {name: p.value for name, p in self.params.items()}

    @property
    def stderr(self) -> dict:
        """{name: stderr or None} in SI."""
        return {name: p.stderr for name, p in self.params.items()}

    def __repr__(self):
        text = ", ".join(f"{n}={p.value:.4g}" for n, p in self.params.items())
        return f"<{type(self).__name__} {text}>"

    # ------------------------------------------------------------------ text

    def report(self, min_correl=0.1) -> str:
        """Parameters (value +/- stderr, units), correlations above ``min_correl``,
        warnings and the data range used, as text."""
        lines = [f"[[{self.title}]]" + (f" {self.source}" if self.source else "")]
        lines += [f"    {k}: {v}" for k, v in self._header_items()]
        lines.append("[[Parameters]]")
        width = max((len(n) for n in self.params), default=0)
        for name, p in self.params.items():
            note = "" if p.vary or p.expr else " (fixed)"
            note = f" (derived: {p.expr})" if p.expr else note
            lines.append(f"    {name:<{width}}: "
                         f"{_format_value(p.value, p.stderr, self.units.get(name, ''))}{note}")
        correl = self._correlation_lines(min_correl)
        if correl:
            lines.append(f"[[Correlations]] (|C| > {min_correl})")
            lines += correl
        lines += self._extra_report_lines()
        lines += selection_lines(self.selection)
        lines.append("[[Warnings]]")
        lines += [f"    - {w}" for w in self.warnings] or ["    none"]
        return "\n".join(lines)

    def _repr_html_(self) -> str:
        """The result in a notebook: parameters in afmid's number format, warnings, the
        automatic choices one line each, and a small figure (never an error: a plot
        that fails is left out)."""
        import html as _html
        rows = "".join(
            f"<tr><td>{_html.escape(name)}</td><td style='text-align:right'>"
            f"{_html.escape(number)}</td><td>{_html.escape(unit)}</td></tr>"
            for name, number, unit in self._html_rows())
        title = _html.escape(self.title + (f" {self.source}" if self.source else ""))
        parts = [f"<div class='afmid-result'><strong>{title}</strong>",
                 f"<div>{_html.escape(self._html_status())}</div>",
                 "<table><tr><th>parameter</th><th>value</th><th>unit</th></tr>"
                 f"{rows}</table>"]
        parts += [f"<div style='background:#fff4e0;border-left:4px solid #e90;"
                  f"padding:2px 6px'>&#9888; {_html.escape(w)}</div>" for w in self.warnings]
        parts += [f"<div><em>{_html.escape(s.what)}</em>: {_html.escape(s.chosen)} "
                  f"(by {_html.escape(s.criterion)})</div>" for s in self.selection]
        image = _inline_figure(self)
        if image:
            parts.append(f"<img alt='{title}' style='max-width:26rem' "
                         f"src='data:image/png;base64,{image}'>")
        return "\n".join(parts + ["</div>"])

    def _html_rows(self):
        """(name, number, unit shown) per parameter, derived ones marked."""
        out = []
        for name, p in self.params.items():
            number, unit = format_parts(p.value, p.stderr, self.units.get(name, ""))
            if not (p.vary or p.expr):
                number += " (fixed)"
            out.append((name, number, unit))
        return out

    def _html_status(self):
        status = "converged" if self.converged else "NOT converged"
        return (f"{status}; {self.n_points} points, {self.n_varys} free parameters, "
                f"reduced chi-square {format_number(self.reduced_chi_square)}"
                + (f" {self.chi_square_unit}" if self.chi_square_unit else ""))

    def _header_items(self):
        items = [("converged", "yes" if self.converged else "no")]
        if self.method:
            items.append(("method", self.method))
        items.append(("points", self.n_points))
        items.append(("free parameters", self.n_varys))
        unit = f" {self.chi_square_unit}" if self.chi_square_unit else ""
        items.append(("chi-square", f"{format_number(self.chi_square)}{unit}"))
        items.append(("reduced chi-square", f"{format_number(self.reduced_chi_square)}{unit}"))
        if self.data_range:
            items.append(("data range", ", ".join(f"{k} {_describe(v)}"
                                                  for k, v in self.data_range.items())))
        return items

    def _correlation_lines(self, min_correl):
        seen, rows = set(), []
        for name, p in self.params.items():
            if p.expr:          # a derived parameter repeats its source's correlations
                continue
            for other, c in (p.correl or {}).items():
                pair = tuple(sorted((name, other)))
                if pair not in seen and abs(c) > min_correl:
                    seen.add(pair)
                    rows.append((abs(c), f"    C({pair[0]}, {pair[1]}) = {c:+.4f}"))
        return [text for _, text in sorted(rows, reverse=True)]

    def _extra_report_lines(self):
        return []

    # ------------------------------------------------------------------ export

    def to_dict(self, *, data=True) -> dict:
        """JSON-able dict with units; ``FitResult.from_dict`` rebuilds the result.

        ``data=False`` leaves out the arrays (residual, what the plot needs): a
        compact record for tables of many fits, which then cannot be plotted.
        """
        base = {"kind": self.kind, "source": self.source,
                "params": _params_to_dict(self.params, self.units),
                "converged": self.converged, "n_points": self.n_points,
                "n_varys": self.n_varys, "chi_square": self.chi_square,
                "chi_square_unit": self.chi_square_unit,
                "reduced_chi_square": self.reduced_chi_square,
                "residual": self.residual if data else None,
                "residual_unit": self.residual_unit,
                "warnings": self.warnings, "data_range": self.data_range,
                "method": self.method, "message": self.message,
                "selection": [s.to_dict() for s in self.selection]}
        return jsonable({**base, **self._extra_to_dict(data)})

    def _extra_to_dict(self, data) -> dict:
        return {}

    @classmethod
    def from_dict(cls, data, *, source=None) -> "FitResult":
        """Rebuild a result (of the subclass named by ``data['kind']``) from :meth:`to_dict`.

        The dict is checked first (:func:`afmid.result_schema.check_result`): a
        malformed one (missing or null fields, wrong types, an unknown kind, a
        parameter ``expr`` afmid does not write) raises a DataError naming
        ``source`` (the file) and the field.
        """
        from .result_schema import check_result
        kind = check_result(data, _known_kinds(), source=source)
        try:
            return _rebuild(FitResult._registry.get(kind, FitResult), data, source)
        except AfmidError as exc:
            if isinstance(exc, DataError) and exc.source == _named(source):
                raise
            raise DataError(f"malformed {kind} result: {exc}", source=source) from None
        except Exception as exc:    # whatever a constructor trips on, the file is at fault
            raise DataError(f"malformed {kind} result ({type(exc).__name__}: {exc})",
                            source=source) from None

    @classmethod
    def _from_checked_dict(cls, data, source):
        """The result from a dict :func:`check_result` accepted."""
        params = _params_from_dict(data["params"], source=source)
        base = dict(units={n: d.get("unit", "") for n, d in data["params"].items()},
                    converged=data["converged"], residual=data.get("residual") or (),
                    n_points=data["n_points"], n_varys=data.get("n_varys"),
                    chi_square=data["chi_square"],
                    chi_square_unit=data.get("chi_square_unit", ""),
                    residual_unit=data.get("residual_unit", ""),
                    warnings=data.get("warnings", ()), data_range=data.get("data_range"),
                    method=data.get("method", ""), message=data.get("message", ""),
                    source=data.get("source"),
                    selection=[Selection.from_dict(d, source=source)
                               for d in data.get("selection") or ()])
        from .result_schema import RequiredFields
        return cls._extra_from_dict(params, base, RequiredFields(data, source))

    @classmethod
    def _extra_from_dict(cls, params, base, data):
        return cls(params, **base)

    def to_json(self, *, data=True, **kws) -> str:
        return json.dumps(self.to_dict(data=data), allow_nan=False, **kws)

    @classmethod
    def from_json(cls, text, *, source=None) -> "FitResult":
        from .result_schema import parse_result_json
        return cls.from_dict(parse_result_json(text, source=source), source=source)

    def save(self, path):
        """Write the result as JSON (atomically)."""
        return write_json(path, self.to_dict())

    @classmethod
    def load(cls, path) -> "FitResult":
        """Read a result written by :meth:`save` (see :func:`afmid.load`)."""
        result = load(path)
        if not isinstance(result, FitResult):
            raise DataError("a saved transfer function, not a fit result", source=path)
        return result

    # ------------------------------------------------------------------ figure

    def plot(self, ax=None):
        """The residual against point index; jobs override this with their data and model."""
        ax = get_axes(ax)
        ax.plot(self.residual, ".", ms=2)
        ax.axhline(0.0, color="k", lw=0.8)
        ax.set_xlabel("point")
        ax.set_ylabel(f"residual ({self.residual_unit})" if self.residual_unit else "residual")
        return ax


def _describe(value):
    if isinstance(value, float):
        return format_number(value, None, 6)
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_describe(v) for v in value) + "]"
    return str(value)


def _inline_figure(result, width=4.2, height=2.8, dpi=60):
    """The result's own plot as a small base64 PNG for a notebook, or "" when it has
    no plot or plotting fails (a display must never raise)."""
    import base64
    import io
    plot = getattr(result, "plot", None)
    if plot is None:
        return ""
    import matplotlib
    import matplotlib.pyplot as plt
    from matplotlib.figure import Figure
    before = set(plt.get_fignums())
    try:
        with matplotlib.rc_context({"figure.figsize": (width, height)}):
            figure = _figure_of(plot())
        if not isinstance(figure, Figure):
            return ""
        buffer = io.BytesIO()
        figure.savefig(buffer, format="png", dpi=dpi, bbox_inches="tight")
        return base64.b64encode(buffer.getvalue()).decode("ascii")
    except Exception:       # noqa: BLE001 - no data kept, a backend missing: no figure
        return ""
    finally:                # a notebook would show a figure left open a second time
        for number in set(plt.get_fignums()) - before:
            plt.close(number)


def _figure_of(drawn):
    """The figure behind what a plot() returned (an Axes, a list of them, a Figure)."""
    if isinstance(drawn, (list, tuple, np.ndarray)):
        drawn = np.ravel(drawn)[0] if len(drawn) else None
    return getattr(drawn, "figure", drawn)


def save(result, path, *, overwrite: bool = False, note: str = ""):
    """Write any afmid result (a ModalModel, a ContactFit, ...) as JSON, atomically.

    A python-control TransferFunction (e.g. a creep compensator) is written as JSON
    (num, den, dt, ``note``) and, beside it (same path with .csv), its b/a
    coefficients in CSV, one row per power of z^-1 (or of s, highest first).
    An existing file is kept unless ``overwrite``: a saved model is never lost.
    """
    from pathlib import Path

    from .errors import DataError
    targets = [Path(path)]
    is_tf = _is_transfer_function(result)
    if is_tf:
        targets.append(Path(path).with_suffix(".csv"))
    for target in targets:
        if target.exists() and not overwrite:
            raise DataError("would overwrite an existing file; pass overwrite=True",
                            source=target)
    if is_tf:
        return _save_transfer_function(result, targets[0], targets[1], note)
    return result.save(path)


def _is_transfer_function(value):
    try:
        import control
    except ImportError:         # pragma: no cover - python-control is a dependency
        return False
    return isinstance(value, control.TransferFunction)


def _save_transfer_function(system, path, csv_path, note):
    from .errors import DataError
    from .export import atomic_write_text
    if system.ninputs != 1 or system.noutputs != 1:
        raise DataError("only single-input single-output transfer functions are saved",
                        source=path)
    num = np.asarray(system.num[0][0], float)
    den = np.asarray(system.den[0][0], float)
    dt = None if system.dt in (None, 0) else (None if system.dt is True else float(system.dt))
    variable = "z^-k" if dt else "s^(n-k)"
    write_json(path, {"kind": "transfer_function", "num": num, "den": den, "dt": dt,
                      "variable": variable, "note": note})
    length = max(len(num), len(den))
    num_p, den_p = np.pad(num, (length - len(num), 0)), np.pad(den, (length - len(den), 0))
    rows = [f"# {note}" if note else "# transfer function coefficients",
            f"# dt = {dt!r} s; H = (sum_k b_k {variable}) / (sum_k a_k {variable})", "k,b,a"]
    rows += [f"{k},{float(b)!r},{float(a)!r}" for k, (b, a) in enumerate(zip(num_p, den_p))]
    atomic_write_text(csv_path, "\n".join(rows) + "\n")
    return path


def load(path) -> FitResult:
    """Read a result written by :func:`save`, as the class it was saved from.

    The file is data, never code: it is read with bounded size and nesting, checked
    field by field (see :mod:`afmid.result_schema`), and a parameter expression is
    accepted only in the form afmid writes (``NAME*NUMBER``).

    Raises
    ------
    DataError
        Naming ``path`` and the reason, for any file that is not a well-formed
        saved result (missing, null or mistyped fields, unknown ``kind``, ...).
    """
    from .result_schema import check_transfer_function, read_result_json
    data = read_result_json(path)
    if isinstance(data, dict) and data.get("kind") == "transfer_function":
        import control
        num, den, dt = check_transfer_function(data, source=path)
        return control.tf(num, den, *([dt] if dt else []))
    if not isinstance(data, dict) or "kind" not in data or "params" not in data:
        raise DataError("not a saved afmid result (no kind/params)", source=path)
    return FitResult.from_dict(data, source=path)


def _named(source):
    return str(source) if source is not None else None


def _known_kinds():
    """Every kind a saved result may name: the base and each job's result class."""
    _import_result_classes()
    return {FitResult.kind, *FitResult._registry}


def _rebuild(target, data, source):
    """``target`` from a checked dict, then its report drawn once: a field of the wrong
    type that the constructor kept surfaces here, at load, not in a later export."""
    result = target._from_checked_dict(data, source)
    result.report()
    return result


def _import_result_classes():
    """Register every job's result class, so ``load`` finds the saved kind."""
    from importlib import import_module
    for module in ("afmid.force", "afmid.frf", "afmid.creep", "afmid.thermal"):
        import_module(module)
