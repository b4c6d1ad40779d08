"""CreepModel: the fitted creep law, its compensator (continuous and discrete) and checks."""

from __future__ import annotations

import control
from pathlib import Path

import numpy as np
from scipy.optimize import brentq

from afmid.errors import DataError, FitError
from afmid.fitting import FitResult
from afmid.models.creep import FirstOrderCascade, creep_zeros, lti_of_log_law
from afmid.numbers import format_label, format_quantity
from afmid.plotting import finish, get_axes
from afmid.text_table import number, percent

from .preparation import baseline_slope, bin_means, prepare_trace
from .validate import RESIDUAL_AFTER_S, foh_cascade, residual_creep

VALIDATION_BINS_PER_DECADE = 20


class CreepModel(FitResult):
    """A creep law fitted to step record(s), as the plant G(s) (command -> displacement).

    ``law='lti'``: ``params`` hold ``fast_gain`` K, ``amount<i>`` c_i and
    ``tau<i>`` (s) of K [1 + s sum c_i (1 - exp(-t/tau_i))] for the response
    that was measured, ``baseline<k>`` per trace and the drift (``drift`` when
    fitted jointly, ``drift<k>`` when taken from the baselines).  s = +1 for
    an open-loop step (G itself); s = -1 for a closed-loop hold, where the
    command creeps (its response to a position step is 1/G) and G is its
    inverse.  ``law='log'``: ``x0`` (response per unit step at 1 s) and
    ``gamma`` (per decade), and ``t0`` (s) when the law is flat before an onset
    t0 (x0 [1 + gamma log10(max(t, t0) / 1 s)], a candidate of the automatic
    choice); its filter comes from an ``order``-term LTI approximation over the
    fitted time range (from t0 on).

    Parameters
    ----------
    params : lmfit.Parameters
        The fitted parameters (see above).
    law : {"lti", "log"}
        The law fitted.
    order : int
        LTI terms (of the law, or of the log law's approximation).
    closed_loop : bool
        True when the records were closed-loop holds.
    drift : dict
        How the drift was handled: ``mode``, ``values``, ``stderr`` (per trace), ``reason``.
    skip : float
        Seconds of transient after the step left out (s).
    scaling : dict
        The amplitude-scaling test of a joint LTI fit (empty otherwise).
    traces : list of dict
        A summary per fitted trace.
    curves : list of dict
        The binned data per trace (less baseline drift) that :meth:`plot` draws.
    log_range : pair of float
        The fitted time range (s since the step).
    validation : list of dict
        :meth:`predict_residual` of each fitted trace.
    **base
        Passed to :class:`afmid.fitting.FitResult` (residual, chi-square, warnings, ...).

    Examples
    --------
    >>> import afmid
    >>> from pathlib import Path
    >>> sim = Path(afmid.__file__).parent.parent / "datasets" / "sim"
    >>> trace = afmid.read_creep(sim / "creep_lti_10V.tsv")
    >>> model = afmid.fit_creep(trace)
    >>> model.law, model.order, [round(float(x), 1) for x in model.time_constants]
    ('lti', 3, [0.5, 8.0, 120.1])
    """

    kind = "creep_model"
    title = "Creep fit"

    def __init__(self, params, *, law="lti", order=3, closed_loop=False, drift=None,
                 skip=0.02, scaling=None, traces=(), curves=(), log_range=(0.1, 100.0),
                 validation=(), **base):
        super().__init__(params, **base)
        self.law = law
        self.order = int(order)
        self.closed_loop = bool(closed_loop)
        self.drift = dict(drift or {})
        self.skip = float(skip)
        self.scaling = dict(scaling or {})
        self.traces = list(traces)
        self.curves = [{k: (np.asarray(v, float) if isinstance(v, (list, np.ndarray)) else v)
                        for k, v in c.items()} for c in curves]
        self.log_range = [float(x) for x in log_range]
        self.validation = list(validation)

    # ------------------------------------------------------------------ the law

    @property
    def _command_unit(self) -> str:
        # a closed-loop hold's command is the nominal extension (m), an open loop's a voltage
        return "m" if self.closed_loop else "V"

    @property
    def sign(self) -> float:
        """+1 for an open-loop step (G was fitted), -1 for a closed-loop hold (1/G)."""
        return -1.0 if self.closed_loop else 1.0

    def measured_law(self):
        """(K, signed amounts, rates in rad/s) of the measured response's LTI law.

        Returns
        -------
        tuple
            (fast gain K, amounts times the sign, rates in rad/s); for the log law, of
            its ``order``-term LTI approximation.

        Examples
        --------
        >>> import afmid
        >>> from pathlib import Path
        >>> sim = Path(afmid.__file__).parent.parent / "datasets" / "sim"
        >>> trace = afmid.read_creep(sim / "creep_lti_10V.tsv")
        >>> model = afmid.fit_creep(trace)
        >>> K, amounts, rates = model.measured_law()
        >>> len(amounts), bool(K > 0)
        (3, True)
        """
        if self.law == "lti":
            n = self.order
            K = self.params["fast_gain"].value
            c = np.array([self.params[f"amount{i + 1}"].value for i in range(n)])
            tau = np.array([self.params[f"tau{i + 1}"].value for i in range(n)])
            return K, self.sign * c, 1.0 / tau
        if not hasattr(self, "_approximation"):
            # a law flat before t0 is approximated where it is logarithmic
            low = max(self.log_range[0], self.log_t0)
            self._approximation = lti_of_log_law(self.params["x0"].value,
                                                  self.params["gamma"].value,
                                                  [low, self.log_range[1]], self.order,
                                                  self.sign)
        return self._approximation

    @property
    def log_t0(self) -> float:
        """The log law's onset t0 (s): flat at x0 [1 + gamma log10(t0)] before it; 0 when
        the law was fitted without one (logarithmic from the first bin)."""
        return float(self.params["t0"].value) if "t0" in self.params else 0.0

    def _log_law(self, t):
        """x0 [1 + gamma log10(max(t, t0) / 1 s)] per unit step (t > 0)."""
        x0, gamma = self.params["x0"].value, self.params["gamma"].value
        return x0 * (1.0 + gamma * np.log10(np.maximum(t, self.log_t0)))

    def eval(self, t, amplitude=1.0):
        """The fitted step response at times ``t`` (s since the step), SI.

        The law that was fitted to the measured response, for a command step of
        ``amplitude`` at t = 0: the displacement for an open-loop step, the command
        for a closed-loop hold (what its sensor loop did to hold the position);
        baseline and drift are not included.  ``law='lti'``:
        amplitude K [1 + s sum c_i (1 - exp(-t/tau_i))]; ``law='log'``: the log law
        itself, amplitude x0 [1 + gamma log10(t / 1 s)] (not the LTI approximation
        that the compensator is built from), which diverges as t -> 0: below the
        fitted range (``log_range``) it is an extrapolation.  Zero for t < 0.

        Parameters
        ----------
        t : array_like
            Times since the step (s), any shape.
        amplitude : float
            The command step (V, or m for a closed-loop hold).

        Returns
        -------
        ndarray
            The response (m for an open-loop step), of the shape of ``t``.

        Examples
        --------
        >>> import afmid
        >>> from pathlib import Path
        >>> sim = Path(afmid.__file__).parent.parent / "datasets" / "sim"
        >>> trace = afmid.read_creep(sim / "creep_lti_10V.tsv")
        >>> model = afmid.fit_creep(trace)
        >>> y = model.eval([0.0, 1000.0], amplitude=10.0)
        >>> [round(float(v / (10.0 * model.fast_gain)), 2) for v in y]
        [1.0, 1.2]
        """
        t = np.asarray(t, float)
        after = t >= 0
        if self.law == "log":
            with np.errstate(divide="ignore", invalid="ignore"):
                law = self._log_law(np.where(after, t, 1.0))
            return np.where(after, amplitude * law, 0.0)
        K, amounts, rates = self.measured_law()
        settled = -np.expm1(-np.multiply.outer(np.where(after, t, 0.0), rates))
        return np.where(after, amplitude * K * (1.0 + settled @ amounts), 0.0)

    def plant_roots(self):
        """(high-frequency gain, zero rates, pole rates) of G, rad/s, increasing.

        Returns
        -------
        tuple
            (K, zero rates, pole rates) of G = K prod(s + z_i) / prod(s + p_i), in rad/s.

        Raises
        ------
        FitError
            For a closed-loop law that creeps by 100 % or more (no inverse).

        Examples
        --------
        >>> import afmid
        >>> from pathlib import Path
        >>> sim = Path(afmid.__file__).parent.parent / "datasets" / "sim"
        >>> trace = afmid.read_creep(sim / "creep_lti_10V.tsv")
        >>> model = afmid.fit_creep(trace)
        >>> K, zeros, poles = model.plant_roots()
        >>> bool(all(poles < zeros))
        True
        """
        K, amounts, rates = self.measured_law()
        live = np.abs(amounts) > 0
        if self.sign > 0:
            zeros = creep_zeros(K, amounts, rates)
            return K, zeros, np.sort(rates)
        # closed loop: H = K (1 - sum d q/(s + q)); G = 1/H
        roots = _shrinking_zeros(-amounts[live], rates[live])
        poles = np.sort(np.concatenate([roots, rates[~live]]))
        return 1.0 / K, np.sort(rates), poles

    def to_tf(self) -> control.TransferFunction:
        """G(s), command (V, or m for a nominal-extension command) to displacement (m).

        Returns
        -------
        control.TransferFunction
            G(s) = K prod(s + z_i) / prod(s + p_i).

        Examples
        --------
        >>> import afmid
        >>> from pathlib import Path
        >>> sim = Path(afmid.__file__).parent.parent / "datasets" / "sim"
        >>> trace = afmid.read_creep(sim / "creep_lti_10V.tsv")
        >>> model = afmid.fit_creep(trace)
        >>> G = model.to_tf()
        >>> round(float(G.dcgain()) / model.fast_gain, 2)
        1.2
        """
        K, zeros, poles = self.plant_roots()
        return control.tf(K * np.poly(-zeros), np.poly(-poles))

    @property
    def time_constants(self) -> np.ndarray:
        """Creep time constants of G (s), increasing: 1 / pole rates."""
        return np.sort(1.0 / self.plant_roots()[2])

    @property
    def creep_fraction(self) -> float:
        """(G(0) - G(inf)) / G(0): the slow share of the settled step response."""
        _, zeros, poles = self.plant_roots()
        return float(1.0 - np.prod(poles / zeros))

    @property
    def fast_gain(self) -> float:
        """The high-frequency gain K of G (m/V for an open-loop step)."""
        return float(self.plant_roots()[0])

    # ------------------------------------------------------------------ the filter

    def compensator(self, dt=None, *, method="tustin", prewarp=True):
        """The compensator C(s) = K / G(s), continuous or discrete.

        Stable, minimum phase, relative degree zero, high-frequency gain 1 (so that
        G C is the fast gain K), continuous (``dt=None``) or discrete at period
        ``dt`` by ``method`` 'tustin' (prewarped at the fastest compensator pole) or
        'zoh'.  Its ``num``/``den`` are the direct-form coefficients; at kHz rates their creep
        poles sit 1e-6 from z = 1, so a DSP should run :meth:`compensator_sections`.

        Parameters
        ----------
        dt : float, optional
            Sample period (s); None for the continuous filter.
        method : {"tustin", "zoh"}
            Discretisation.
        prewarp : bool
            Tustin prewarped at the fastest compensator pole.

        Returns
        -------
        control.TransferFunction
            C(s), or C(z) at period ``dt``.

        Raises
        ------
        DataError
            For a bad ``dt`` or ``method``.
        FitError
            When the law cannot be inverted into a stable, minimum-phase filter, or the
            direct form rounds a root onto the unit circle at ``dt``.

        Examples
        --------
        >>> import afmid
        >>> from pathlib import Path
        >>> sim = Path(afmid.__file__).parent.parent / "datasets" / "sim"
        >>> trace = afmid.read_creep(sim / "creep_lti_10V.tsv")
        >>> model = afmid.fit_creep(trace)
        >>> C = model.compensator()
        >>> round(float(C.dcgain() * model.to_tf().dcgain()) / model.fast_gain, 9)
        1.0
        """
        _, zeros, poles = self.invertible_roots()
        continuous = control.tf(np.poly(-poles), np.poly(-zeros))
        if dt is None:
            return continuous
        dt = _check_dt(dt, zeros)
        discrete = control.c2d(continuous, dt, **_c2d_options(method, prewarp, zeros))
        _check_discrete(discrete, dt, self.source)
        return discrete

    def compensator_sections(self, dt, *, method="tustin", prewarp=True):
        """The discrete compensator as first-order sections [(b0, b1, a1)].

        Each section is (b0 + b1 z^-1)/(1 + a1 z^-1); their product is
        :meth:`compensator`.

        Parameters
        ----------
        dt : float
            Sample period (s).
        method : {"tustin", "zoh"}
            Discretisation of each section.
        prewarp : bool
            Tustin prewarped at the fastest compensator pole.

        Returns
        -------
        list of tuple
            (b0, b1, a1) per section.

        Raises
        ------
        DataError
            For a bad ``dt`` or ``method``.
        FitError
            When the law cannot be inverted into a stable, minimum-phase filter.

        Examples
        --------
        >>> import afmid
        >>> from pathlib import Path
        >>> sim = Path(afmid.__file__).parent.parent / "datasets" / "sim"
        >>> trace = afmid.read_creep(sim / "creep_lti_10V.tsv")
        >>> model = afmid.fit_creep(trace)
        >>> len(model.compensator_sections(1e-3))
        3
        """
        _, zeros, poles = self.invertible_roots()
        dt = _check_dt(dt, zeros)
        options = _c2d_options(method, prewarp, zeros)
        sections = []
        for p, z in zip(poles, zeros):
            d = control.c2d(control.tf([1.0, p], [1.0, z]), dt, **options)
            b, a = np.asarray(d.num[0][0], float), np.asarray(d.den[0][0], float)
            b = np.pad(b, (2 - len(b), 0))
            sections.append((float(b[0] / a[0]), float(b[1] / a[0]), float(a[1] / a[0])))
        return sections

    def invertible_roots(self):
        """(K, zero rates, pole rates) of G, checked to give a stable, minimum-phase filter.

        :meth:`plant_roots`, refused with the reason when the compensator 1/G would be
        unstable or non-minimum phase; the filter ``compensator`` builds has G's pole
        rates as its zeros and G's zero rates as its poles.

        Returns
        -------
        tuple
            (K, zero rates, pole rates) of G, rad/s, all positive.

        Raises
        ------
        FitError
            When the law cannot be inverted (non-finite roots, a zero or pole at or right
            of the origin, a fast gain that is not positive).

        Examples
        --------
        >>> import afmid
        >>> from pathlib import Path
        >>> sim = Path(afmid.__file__).parent.parent / "datasets" / "sim"
        >>> model = afmid.fit_creep(afmid.read_creep(sim / "creep_lti_10V.tsv"))
        >>> K, zeros, poles = model.invertible_roots()
        >>> bool(K > 0 and all(zeros > 0) and all(poles > 0)), model.is_invertible()
        (True, True)
        """
        try:
            K, zeros, poles = self.plant_roots()
        except ValueError as exc:       # e.g. a negative creep amount
            raise FitError(f"the creep law cannot be inverted ({exc}): not exported",
                           source=self.source) from None
        if not (np.all(np.isfinite(zeros)) and np.all(np.isfinite(poles)) and np.isfinite(K)):
            raise FitError("the creep law has non-finite roots: no compensator", source=self.source)
        if np.any(zeros <= 0):
            raise FitError(f"the creep law has a zero at {-zeros.min():.3g} rad/s (right half "
                           "plane or origin): its inverse would be unstable; not exported",
                           source=self.source)
        if np.any(poles <= 0):
            raise FitError(f"the creep law has a pole at {-poles.min():.3g} rad/s: it is not "
                           "stable, so its inverse would be non-minimum phase; not exported",
                           source=self.source)
        if K <= 0:
            raise FitError(f"the fast gain is {K:.3g}: no positive compensator",
                           source=self.source)
        return K, zeros, poles

    # ------------------------------------------------------------------ validation

    def predict_residual(self, trace, *, prepared=None) -> dict:
        """Residual creep of ``trace`` with the compensator in front of the scanner.

        Open loop: by linearity G C u = C (G u), so the compensated step is the
        compensator applied to the measured (baseline- and drift-corrected) response;
        no model of G enters.  Closed-loop hold: the measured command creep h(t) is
        the step response of 1/G, and the compensated step is, to first order in the
        creep, c(t)/h(t) with c the compensator's step response.  Both are averaged
        in log-time bins (noise) before the max deviation after 0.2 s is taken.

        Parameters
        ----------
        trace : CreepTrace
            A step record (one of the fitted ones, or a new one of the same kind).
        prepared : Prepared, optional
            ``trace`` already prepared (:func:`afmid.creep.prepare_trace` with this
            model's ``skip``): the step is then not found again.  :func:`fit_creep`
            passes the traces it fitted, whose step search is a large share of the
            validation's cost on long records.

        Returns
        -------
        dict
            ``source``, ``record_s``, ``residual_creep`` and ``uncompensated_creep``
            (fractions of the final value), and the binned ``tau``, ``uncompensated``
            and ``compensated`` curves.

        Raises
        ------
        DataError
            When the trace is of the other kind (open loop / closed loop) or has no step.
        FitError
            When the law cannot be inverted.

        Examples
        --------
        >>> import afmid
        >>> from pathlib import Path
        >>> sim = Path(afmid.__file__).parent.parent / "datasets" / "sim"
        >>> trace = afmid.read_creep(sim / "creep_lti_10V.tsv")
        >>> model = afmid.fit_creep(trace)
        >>> row = model.predict_residual(trace)
        >>> bool(row["residual_creep"] < 0.01 < row["uncompensated_creep"])
        True
        """
        p = prepare_trace(trace, skip=self.skip) if prepared is None else prepared
        if p.step.closed_loop != self.closed_loop:
            raise DataError("this trace is " + ("a closed-loop hold" if p.step.closed_loop
                            else "an open-loop step") + ", unlike the fitted ones",
                            source=p.source)
        drift = self._drift_for(p)
        weights = p.pre_n
        baseline = float(np.sum(weights * (p.pre - drift * p.pre_t)) / np.sum(weights))
        t = trace.t
        response = trace.u if p.step.closed_loop else trace.y
        stop = p.step.i_stop
        delta = response[:stop] - baseline - drift * (t[:stop] - p.step.t_step)
        delta[:p.step.i_start] = 0.0
        _, zeros, poles = self.invertible_roots()
        tau_all = t[:stop] - p.step.t_step
        keep = (tau_all >= self.skip) & (np.arange(stop) >= p.step.i_hold)
        if self.closed_loop:
            # c: the fitted command law per unit step (what the compensator reproduces)
            K_H, amounts, rates = self.measured_law()
            c = 1.0 + (-np.expm1(-np.multiply.outer(np.maximum(tau_all, 0.0), rates))) @ amounts
            with np.errstate(divide="ignore", invalid="ignore"):
                measured = delta / (p.amplitude * K_H)
                uncompensated = (1.0 / measured)[keep]
                compensated = (c / measured)[keep]
        else:
            scale = p.amplitude * self.fast_gain
            uncompensated = (delta / scale)[keep]
            compensated = (_filter_record(delta, p, poles, zeros) / scale)[keep]
        tau = tau_all[keep]
        decades = np.log10(tau[-1] / tau[0])
        edges = np.logspace(np.log10(tau[0]), np.log10(tau[-1]),
                            max(int(decades * VALIDATION_BINS_PER_DECADE), 1) + 1)
        bin_tau, bin_unc, _ = bin_means(tau, uncompensated, edges)
        _, bin_comp, _ = bin_means(tau, compensated, edges)
        out = {"source": p.source, "record_s": float(tau[-1]),
               "residual_creep": residual_creep(bin_tau, bin_comp),
               "uncompensated_creep": residual_creep(bin_tau, bin_unc),
               "tau": bin_tau, "uncompensated": bin_unc, "compensated": bin_comp}
        if self.law == "log":
            out["model_residual_creep"] = self._log_model_residual(p.dt, tau[-1])
        return out

    def _drift_for(self, p):
        mode = self.drift.get("mode", "none")
        if mode == "joint":
            return float(self.params["drift"].value)
        if mode == "baseline":
            return baseline_slope(p)[0]
        if mode == "fixed":
            return float(self.drift["values"][0])
        return 0.0

    def _log_model_residual(self, dt, record):
        """The compensator applied to the fitted log law itself (not to data)."""
        tau = np.arange(0.0, record + dt / 2, dt)
        law = self._log_law(np.maximum(tau, self.skip))
        law[0] = 0.0
        _, zeros, poles = self.invertible_roots()
        if self.closed_loop:
            c = foh_cascade(np.where(tau > 0, 1.0, 0.0), dt, poles, zeros)
            ratio = c[1:] / (law[1:] / self.measured_law()[0])
            return residual_creep(tau[1:], ratio)
        out = foh_cascade(law, dt, poles, zeros)
        return residual_creep(tau[1:], out[1:])

    # ------------------------------------------------------------------ export

    def _extra_to_dict(self, data) -> dict:
        out = {"law": self.law, "order": self.order, "closed_loop": self.closed_loop,
               "drift": self.drift, "skip": self.skip, "scaling": self.scaling,
               "traces": self.traces, "log_range": self.log_range,
               "validation": [{k: v for k, v in row.items()
                               if data or not isinstance(v, np.ndarray)}
                              for row in self.validation]}
        if data:
            out["curves"] = self.curves
        return out

    @classmethod
    def _extra_from_dict(cls, params, base, data):
        validation = [{k: (np.asarray(v, float) if isinstance(v, list) else v)
                       for k, v in row.items()} for row in data.get("validation", ())]
        return cls(params, law=data["law"], order=data["order"],
                   closed_loop=data["closed_loop"], drift=data.get("drift"),
                   skip=data.get("skip", 0.02), scaling=data.get("scaling"),
                   traces=data.get("traces", ()), curves=data.get("curves") or (),
                   log_range=data.get("log_range", (0.1, 100.0)), validation=validation,
                   **base)

    # ------------------------------------------------------------------ text

    def _header_items(self):
        items = super()._header_items()
        items.append(("law", f"{self.law}, order {self.order}"
                      + (" (closed-loop hold: the command's creep was fitted and inverted)"
                         if self.closed_loop else "")))
        items.append(("drift", f"{self.drift.get('mode')}: {self.drift.get('reason')}"))
        return items

    def _extra_report_lines(self):
        try:
            K, zeros, poles = self.plant_roots()
        except (FitError, ValueError) as exc:
            return [f"[[Plant]] not available: {exc}"]
        lines = ["[[Plant G(s) = K prod(s + z_i) / prod(s + p_i)]]",
                 f"    fast gain K: {format_quantity(K, None, 'm/V', 6)}",
                 f"    creep fraction: {percent(self.creep_fraction, digits=5)}",
                 "    time constants: " + ", ".join(format_quantity(x, None, "s") for x in
                                                    self.time_constants),
                 "    poles p_i (rad/s): " + ", ".join(number(x, 6) for x in poles),
                 "    zeros z_i (rad/s): " + ", ".join(number(x, 6) for x in zeros),
                 "[[Compensator C(s) = prod(s + p_i) / prod(s + z_i)]]",
                 "    stable and minimum phase: " + ("yes" if self.is_invertible() else "NO")]
        if self.scaling:
            lines.append("[[Amplitude scaling]] " + self.scaling["verdict"])
            for row in self.scaling["rows"]:
                step = format_label(row["amplitude"], self._command_unit)
                lines.append(f"    step {step}: fast gain "
                             f"{format_quantity(row['fast_gain'], row['fast_gain_stderr'], 'm/V')}"
                             ", creep "
                             f"{percent(row['creep_fraction'], row['creep_fraction_stderr'])}")
        if self.validation:
            lines.append("[[Residual creep]] (max deviation after "
                         f"{format_label(RESIDUAL_AFTER_S, 's')}, "
                         "% of the final value)")
            for row in self.validation:
                extra = (f", log law itself {percent(row['model_residual_creep'], digits=4)}"
                         if "model_residual_creep" in row else "")
                lines.append(f"    {row['source']}: "
                             f"{percent(row['uncompensated_creep'], digits=4)} "
                             f"-> {percent(row['residual_creep'], digits=4)} over "
                             f"{format_quantity(row['record_s'], None, 's')}{extra}")
        return lines

    def is_invertible(self) -> bool:
        """Whether the law gives a stable, minimum-phase compensator (:meth:`invertible_roots`).

        Returns
        -------
        bool
            False where :meth:`invertible_roots` raises FitError.

        Examples
        --------
        >>> import afmid
        >>> from pathlib import Path
        >>> sim = Path(afmid.__file__).parent.parent / "datasets" / "sim"
        >>> afmid.fit_creep(afmid.read_creep(sim / "creep_lti_10V.tsv")).is_invertible()
        True
        """
        try:
            self.invertible_roots()
        except FitError:
            return False
        return True

    # ------------------------------------------------------------------ figures

    def plot(self, ax=None):
        """Seed Fig. 21: the fit in log time (top), the steps before and after compensation.

        Top: each trace's binned response, less its baseline and the fitted drift,
        over its fast response, with the fitted law (which has no drift); bottom:
        each step before and after compensation; curves labelled by their trace.

        Parameters
        ----------
        ax : pair of matplotlib Axes, optional
            None for a new figure.

        Returns
        -------
        list of matplotlib Axes
            [fit, compensation].

        Examples
        --------
        >>> import afmid
        >>> from pathlib import Path
        >>> sim = Path(afmid.__file__).parent.parent / "datasets" / "sim"
        >>> trace = afmid.read_creep(sim / "creep_lti_10V.tsv")
        >>> model = afmid.fit_creep(trace)
        >>> fit_axes, compensation_axes = model.plot()
        """
        axes = get_axes(ax, nrows=2)
        ax_fit, ax_comp = axes
        K, _, _ = self.measured_law()
        names = self._trace_names()
        for k, curve in enumerate(self.curves):
            tau = np.asarray(curve["tau"], float)
            b = self.params[f"baseline{k + 1}"].value
            ax_fit.semilogx(tau, (np.asarray(curve["response"]) - b) / (curve["amplitude"] * K),
                            ".", ms=3, color=f"C{k % 10}", label=names[k])
        if self.curves:
            tau = np.geomspace(*_tau_range(self.curves), 400)
            ax_fit.semilogx(tau, self._normalised_law(tau), "k-", lw=1.2, label=f"{self.law} fit")
        ax_fit.set_xlabel("time since step (s)")
        ax_fit.set_ylabel("(response - baseline - drift)\n/ fast response (1)")
        for k, row in enumerate(self.validation):
            tau = np.asarray(row["tau"], float)
            name = names[k] if k < len(names) else Path(str(row["source"])).name
            ax_comp.semilogx(tau, np.asarray(row["uncompensated"]), "--", lw=1,
                             color=f"C{k % 10}",
                             label=f"{name}: raw, creeps {100 * row['uncompensated_creep']:.2f} %")
            ax_comp.semilogx(tau, np.asarray(row["compensated"]), "-", lw=1.8,
                             color=f"C{k % 10}",
                             label=f"{name}: compensated, {100 * row['residual_creep']:.2f} %")
        ax_comp.set_xlabel("time since step (s)")
        ax_comp.set_ylabel("step response / fast response (1)")
        finish(ax_fit, ax_comp, legend_loc="upper left")
        return axes

    def _trace_names(self):
        """'file, step a' per fitted trace (the validation rows carry the file names)."""
        sources = [row.get("source") for row in self.validation]
        names = []
        for k, curve in enumerate(self.curves):
            file = Path(str(sources[k])).name if k < len(sources) and sources[k] else f"trace {k + 1}"
            names.append(f"{file}, step {format_label(curve['amplitude'], self._command_unit)}")
        return names

    def _normalised_law(self, tau):
        if self.law == "log":
            return self._log_law(tau) / self.measured_law()[0]
        _, amounts, rates = self.measured_law()
        return 1.0 + (-np.expm1(-np.multiply.outer(tau, rates))) @ amounts


# --------------------------------------------------------------------------- helpers

def _filter_record(delta, p, poles, zeros):
    """C applied to a sampled response.  A one-sample step is a jump at a sample instant
    (not a ramp between samples): its part is filtered exactly (zero-order hold) and
    only the smooth rest by the first-order hold."""
    if p.step.ramp_s > 0:
        return foh_cascade(delta, p.dt, poles, zeros)
    jump = np.where(np.arange(len(delta)) >= p.step.i_hold, delta[p.step.i_hold], 0.0)
    exact = FirstOrderCascade(poles, zeros, 1.0, 1.0 / p.dt).filter(jump, initial=0.0)
    return exact + foh_cascade(delta - jump, p.dt, poles, zeros)


def _shrinking_zeros(weights, rates):
    """Roots sigma of 1 - sum d_i q_i/(q_i - sigma), d_i > 0: one in (0, q_1) and one in
    each (q_i, q_{i+1}); they are the poles of G = 1/H for a shrinking H."""
    d, q = np.asarray(weights, float), np.asarray(rates, float)
    order = np.argsort(q)
    d, q = d[order], q[order]
    if d.sum() >= 1:
        raise FitError(f"the command creeps by {100 * d.sum():.3g} % (>= 100 %): no inverse")

    def f(sigma):
        return 1.0 - np.sum(d * q / (q - sigma))

    brackets = [(0.0, q[0])] + list(zip(q[:-1], q[1:]))
    roots = []
    for low, high in brackets:
        lo, hi = np.nextafter(low, np.inf), np.nextafter(high, -np.inf)
        if high <= low or f(lo) * f(hi) > 0:
            roots.append(high)
            continue
        roots.append(brentq(f, lo, hi, xtol=1e-300, rtol=4 * np.finfo(float).eps))
    return np.array(roots)


def _check_dt(dt, zeros):
    try:
        dt = float(dt)
    except (TypeError, ValueError):
        raise DataError(f"dt must be a sample period in seconds, got {dt!r}") from None
    if not dt > 0 or not np.isfinite(dt):
        raise DataError(f"dt must be > 0 s, got {dt}")
    return dt


def _c2d_options(method, prewarp, zeros):
    if method not in ("tustin", "zoh"):
        raise DataError(f"method must be 'tustin' or 'zoh', got {method!r}")
    options = {"method": method}
    if method == "tustin" and prewarp:
        options["prewarp_frequency"] = float(np.max(zeros))
    return options


def _check_discrete(discrete, dt, source):
    poles = np.abs(discrete.poles())
    zeros = np.abs(discrete.zeros())
    if np.any(poles >= 1.0):
        raise FitError(f"at dt = {dt:g} s the direct-form filter rounds a pole onto or "
                       f"outside the unit circle (|z| = {poles.max():.12f}); use "
                       "compensator_sections", source=source)
    if np.any(zeros >= 1.0):
        raise FitError(f"at dt = {dt:g} s the direct-form filter rounds a zero onto or "
                       f"outside the unit circle (|z| = {zeros.max():.12f}): not minimum "
                       "phase; use compensator_sections", source=source)


def _tau_range(curves):
    taus = np.concatenate([np.asarray(c["tau"], float) for c in curves])
    taus = taus[taus > 0]
    return float(taus.min()), float(taus.max())
