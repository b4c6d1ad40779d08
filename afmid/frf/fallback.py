"""When the identified model cannot be trusted: the best admissible model instead.

A fit that stopped on its evaluation limit, or whose covariance is singular, is not
an answer, and neither is an order scan whose criterion still fell at its top (the
noise model or the structure family is then wrong, and every added pole pair fits
noise).  In those cases the lower orders of the scan are refitted by maximum
likelihood and the best admissible one (converged, regular covariance) by the
information criterion is returned, with a warning and a ``Selection`` saying so.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from afmid.selection import Candidate, Selection

from . import identify, search

# Lower orders of the scan refitted when a fallback is needed (best criterion first).
FALLBACK_ORDERS = 4
# Evaluations allowed to the further refinement of a fit that hit its limit.
RETRY_NFEV = 2000


@dataclass
class Fitted:
    """One identification: the data it saw, the final candidate, the raw search log,
    the Selections made on the way and warnings for the result."""

    data: object
    candidate: object
    log: dict
    selections: list = field(default_factory=list)
    warnings: list = field(default_factory=list)


def admissible(candidate) -> bool:
    """Converged, with a covariance whose diagonal is finite and positive."""
    outcome = candidate.outcome
    if outcome is None or outcome.status <= 0 or not np.all(np.isfinite(outcome.values)):
        return False
    if outcome.covariance is None:
        return False
    diagonal = np.diag(outcome.covariance)
    return bool(np.all(np.isfinite(diagonal)) and np.all(diagonal > 0))


def why_not(candidate) -> str:
    outcome = candidate.outcome
    if outcome.status <= 0:
        return f"did not converge ({outcome.message})"
    if outcome.covariance is None:
        return "singular covariance"
    return "covariance not positive"


def unless_inadmissible(fitted, fits, settings, criterion):
    """``fitted`` itself, or (not admissible, or the scan's criterion fell to its top)
    the best admissible refit among it and the scan's lower orders."""
    top = bool(fitted.log.get("scan_top"))
    if admissible(fitted.candidate) and not top:
        return fitted
    data, first = fitted.data, fitted.candidate
    options = [("identified structure", first)]
    if not admissible(first):
        options.append(("identified structure, refined further", identify.refine(
            data, first.structure, first.theta, fit_delay=first.fit_delay,
            max_nfev=RETRY_NFEV, ftol=identify.FINAL_FTOL)))
    swap = (search.in_band_with_background(data, first)
            if settings.background != "none" else None)
    if swap is not None:
        structure, (theta,) = swap
        options.append(("in-band factors + background", identify.refine(
            data, structure, theta, fit_delay=first.fit_delay, max_nfev=500,
            ftol=identify.FINAL_FTOL)))
    if settings.n_modes is None:
        options += _lower_orders(data, fits, fitted.log, first,
                                 settings.background != "none")
    scored = [(name, c, search.score(c, data, criterion), admissible(c)) for name, c in options]
    good = [item for item in scored if item[3]]
    chosen = min(good, key=lambda item: item[2]) if good else scored[0]
    fitted.log["fell_back"] = chosen[0] != "identified structure"
    reason = _reason(top, first, chosen, good)
    fitted.warnings.append(reason)
    fitted.selections.append(Selection(
        "fallback model", chosen[0], f"{criterion.upper()} among the admissible refits "
        "(converged, regular covariance)", reason,
        tuple(Candidate(name, score, ok, "" if ok else why_not(c))
              for name, c, score, ok in scored)))
    fitted.candidate = chosen[1]
    return fitted


def _reason(top, first, chosen, good):
    why = []
    if top:
        why.append("the order scan's criterion still fell at its top order")
    if not admissible(first):
        why.append(f"the identified model is not admissible ({why_not(first)})")
    if not good:
        return ("; ".join(why) + ": no refit is admissible either; the identified model is "
                "returned as not converged")
    if chosen[0] == "identified structure":
        return "; ".join(why) + ": the identified model stays the best admissible one"
    return "; ".join(why) + f": fell back to the best admissible model ({chosen[0]})"


def _lower_orders(data, fits, log, first, allow_background):
    """ML refits of the scan's other orders (best vector-fit criterion first)."""
    fit_list, tau = fits
    table = log["orders"]
    ranked = sorted(range(len(fit_list)), key=lambda k: table[k]["criterion"])
    out = []
    for k in [k for k in ranked if k + 1 != log["scan_best"]][:FALLBACK_ORDERS]:
        structure, theta = identify.modal_start(data, fit_list[k], tau)
        start = identify.refine(data, structure, theta, fit_delay=first.fit_delay,
                                max_nfev=30)
        variants = [(f"scan order {k + 1}", start)]
        if allow_background:
            structure, theta = identify.with_background(data, start)
            variants.append((f"scan order {k + 1} + background", identify.refine(
                data, structure, theta, fit_delay=first.fit_delay, max_nfev=30)))
        out += [(name, identify.refine(data, c.structure, c.theta, fit_delay=first.fit_delay,
                                       max_nfev=500, ftol=identify.FINAL_FTOL))
                for name, c in variants]
    return out
