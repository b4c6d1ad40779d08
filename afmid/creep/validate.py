"""Residual creep: what is left of the creep once the compensator runs in front of the plant.

The number the seed reports (2.6 % over 6.67 min, its Fig. 21) is the largest
deviation of the compensated step from its final value after the fast part
(here: after 0.2 s), as a fraction of that final value.  Filters here run as
cascades of first-order sections with a first-order-hold (piecewise-linear
input) discretisation: exact for the sampled signals of a record, and free of
the direct-form rounding that loses creep poles sitting 1e-6 from z = 1
(physics.md section 5).
"""

from __future__ import annotations

import control
import numpy as np
from scipy.signal import lfilter

from afmid.errors import FitError

RESIDUAL_AFTER_S = 0.2

__all__ = ["residual_creep", "real_sections", "foh_cascade", "compensated_step",
           "RESIDUAL_AFTER_S"]


def residual_creep(tau, response, *, after=RESIDUAL_AFTER_S, final=None) -> float:
    """max |response - final| over tau >= after, over |final| (final: the last value)."""
    tau, response = np.asarray(tau, float), np.asarray(response, float)
    late = tau >= after
    if not np.any(late):
        raise FitError(f"no samples later than {after:g} s after the step")
    final = response[late][-1] if final is None else float(final)
    return float(np.max(np.abs(response[late] - final)) / abs(final))


def real_sections(system: control.TransferFunction):
    """(zero rates, pole rates, high-frequency gain) of a biproper TF with real LHP roots:
    H(s) = gain prod(s + zero_i) / prod(s + pole_i)."""
    num, den = np.asarray(system.num[0][0], float), np.asarray(system.den[0][0], float)
    if len(num) != len(den):
        raise FitError("the filter is not of relative degree zero")
    zeros, poles = np.roots(num), np.roots(den)
    for name, roots in (("zero", zeros), ("pole", poles)):
        if np.any(np.abs(roots.imag) > 1e-6 * np.maximum(np.abs(roots), 1e-300)):
            raise FitError(f"the filter has a complex {name}; creep sections must be real")
        if np.any(roots.real >= 0):
            raise FitError(f"the filter has a {name} in the right half plane or at 0 "
                           f"({roots.real.max():.3g} rad/s)")
    return np.sort(-zeros.real), np.sort(-poles.real), float(num[0] / den[0])


def foh_cascade(x, dt, zero_rates, pole_rates, gain=1.0):
    """gain prod (s + a_i)/(s + b_i) applied to samples ``x`` (at rest at 0 before them),
    each section discretised exactly for a piecewise-linear input."""
    y = np.asarray(x, float) * gain
    for a, b in zip(zero_rates, pole_rates):
        bh = b * dt
        decay = np.exp(-bh)
        settle = -np.expm1(-bh) / b                    # (1 - e^{-bh}) / b, no cancellation
        if bh < 1e-3:       # (bh - 1 + e^{-bh}) / (b^2 h) by its series
            g1 = dt * (0.5 - bh / 6.0 + bh * bh / 24.0)
        else:
            g1 = (bh + np.expm1(-bh)) / (b * bh)
        g0 = settle - g1
        num = [1.0 + (a - b) * g1, -decay + (a - b) * g0]
        y = lfilter(num, [1.0, -decay], y)
    return y


def compensated_step(plant: control.TransferFunction, compensator: control.TransferFunction,
                     duration, dt=1e-3):
    """(t, y): the plant's response to a unit step filtered by the compensator."""
    t = np.arange(0.0, float(duration) + dt / 2, dt)
    step = np.ones_like(t)
    step[0] = 0.0                   # at rest before t = 0; the ramp to 1 takes one sample
    za, pa, ka = real_sections(plant)
    zb, pb, kb = real_sections(compensator)
    y = foh_cascade(step, dt, np.concatenate([za, zb]), np.concatenate([pa, pb]), ka * kb)
    return t, y
