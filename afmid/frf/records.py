"""The structure search of fit_frf as Selection records (order, background, steps)."""

from __future__ import annotations

import numpy as np

from afmid.selection import Candidate, Selection


def describe(candidate, data) -> str:
    """'2 pole pairs (1 in band), 1 zero pairs, 0 real roots, constant background'.

    Parameters
    ----------
    candidate : Candidate
        A model.
    data : Prepared
        The fit's data (for the band).

    Returns
    -------
    str

    Examples
    --------
    >>> from afmid.frf.example import example_fitted
    >>> from afmid.frf.fallback import Fitted
    >>> data, candidate = example_fitted()
    >>> fitted = Fitted(data, candidate, log={})
    >>> describe(fitted.candidate, data)
    '1 pole pairs (1 in band), 0 zero pairs, 0 real roots'
    """
    s = candidate.structure
    _, _, pp, _, _, _ = s.split(candidate.theta)
    in_band = int(np.count_nonzero((pp[:, 0] >= data.freq[0]) & (pp[:, 0] <= data.freq[-1])))
    text = (f"{s.pole_pairs} pole pairs ({in_band} in band), {s.zero_pairs} zero pairs, "
            f"{s.real_poles + s.real_zeros} real roots")
    return text + {0: "", 1: ", constant background", 2: ", linear background"}[s.background]


def search_selections(fitted, criterion) -> list:
    """Order scan, background, pruning/growing steps and each dipole tested, as Selections.

    Parameters
    ----------
    fitted : Fitted
        An identification with its search log.
    criterion : {'bic', 'aic'}
        The information criterion.

    Returns
    -------
    list of Selection

    Examples
    --------
    >>> from afmid.frf.example import example_fitted
    >>> from afmid.frf.fallback import Fitted
    >>> data, candidate = example_fitted()
    >>> fitted = Fitted(data, candidate, log={})
    >>> from afmid.frf.identify import scan_orders
    >>> fits, table, best = scan_orders(data, 0.0, 3)
    >>> fitted.log.update(orders=table, scan_best=best + 1, background=None)
    >>> [(s.what, s.chosen) for s in search_selections(fitted, "bic")]
    [('model order (vector-fit scan)', '1 pole pairs')]
    """
    log, data = fitted.log, fitted.data
    name = criterion.upper() + (" (noise level known)" if data.noise_known else
                                " (noise scale from the residual)")
    rows = log.get("orders") or []
    reason = ("lowest criterion of the vector-fit scan; after ML, pruning and growing: "
              + describe(fitted.candidate, data))
    if log.get("scan_top"):
        reason = "the criterion still fell at the top of the scan; " + reason
    orders = tuple(Candidate(f"{r['pole_pairs']} pole pairs", r["criterion"]) for r in rows)
    out = [Selection("model order (vector-fit scan)", f"{log.get('scan_best', len(rows))} "
                     "pole pairs", name, reason, orders)]
    if log.get("background") is not None:
        out.append(_background(log, name, fitted.candidate))
    steps, accepted = [], 0
    for entry in log.get("pruned", []) + log.get("restarts", []) + log.get("grown", []):
        if "(indistinguishable" in entry.get("dropped", ""):
            continue            # a cancelling dipole: its own Selection below
        label = ("drop " + entry["dropped"]) if "dropped" in entry else ("add " + entry["added"])
        steps.append(Candidate(label, entry["criterion"], True,
                               "accepted" if entry["accepted"] else "rejected"))
        accepted += bool(entry["accepted"])
    if steps:
        out.append(Selection("pruning and growing", describe(fitted.candidate, data), name,
                             f"{accepted} of {len(steps)} trial steps accepted (each only "
                             "when it lowered the criterion; a restart with more pole "
                             "pairs only when by more than 2)", tuple(steps)))
    out += [_dipole(entry, name) for entry in log.get("cancelled", ())]
    return out


BACKGROUND_KINDS = ("no background", "complex constant background B0",
                    "linear background B0 + C s")


def _background(log, name, candidate):
    """The background of the final model, with the criterion of each term tried after
    the first fit (growing and pruning steps may change it later: they are listed
    under 'pruning and growing')."""
    entries = log["background"]
    if isinstance(entries, dict):       # logs of earlier versions: one entry
        entries = [entries]
    rule = log.get("background_rule", "auto")
    chosen = BACKGROUND_KINDS[candidate.structure.background]
    scores = {0: entries[0]["criterion_before"]}
    first_terms = 2 if rule == "linear" else 1     # a fixed rule adds all its terms at once
    for terms, entry in enumerate(entries, first_terms):
        scores[terms] = entry["criterion"]
    if rule in ("constant", "linear"):
        reason = f"asked for (background={rule!r})"
    else:
        reason = ("after the first fit: " + ", ".join(
            f"{BACKGROUND_KINDS[k].split(' B0')[0]} {v:.6g}" for k, v in sorted(scores.items()))
            + "; growing and pruning may add or drop terms (each when the criterion "
            "improves)")
    candidates = [Candidate(BACKGROUND_KINDS[k], v) for k, v in sorted(scores.items())]
    if candidate.structure.background not in scores:
        candidates.append(Candidate(chosen, None, note="reached by a later step of the "
                                                       "search (see pruning and growing)"))
    return Selection("background term", chosen, name, reason, tuple(candidates))


def _dipole(entry, name):
    label = entry["dropped"].split(" ")[0]
    kept, dropped = f"keep {label}", f"drop {label}"
    chosen = dropped if entry["accepted"] else kept
    reason = ("pole and zero pairs indistinguishable (Wald test); removal refitted and "
              + ("accepted: the criterion did not get worse" if entry["accepted"] else
                 f"rejected: the criterion got worse by "
                 f"{entry['criterion'] - entry['criterion_before']:.4g}"))
    return Selection(f"cancelling dipole {label}", chosen, name, reason,
                     (Candidate(kept, entry["criterion_before"]),
                      Candidate(dropped, entry["criterion"])))
