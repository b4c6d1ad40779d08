"""Pruning: drop the elements the likelihood does not need while the criterion improves.

Every zero above the band at once, then elements outside the band, then those
inside, weakest first (largest relative stderr of its frequency); pole-zero dipoles
and the background (or its slope alone) are candidates like any element, and the
in-band variants with a background (:func:`afmid.frf.restarts.in_band_variants`)
come first.  Each removal is a short trial (:mod:`afmid.frf.trials`), accepted only
when it lowers the criterion.
"""

from __future__ import annotations

import numpy as np

from .dipoles import dipole_pairs, element_freqs
from .rational import TWO_PI, Structure
from .restarts import in_band_variants
from .trials import TRIAL_NFEV, best_trial, score, settled

# Pruning tries elements outside the band before those inside (rank offset).
OUTSIDE_RANK = 1e12


def removals(candidate, data, *, keep_pole_pairs=False, allow_background=True):
    """Every element or pole-zero dipole one could drop, weakest first.

    Weakest: the largest relative stderr of its frequency, elements far outside the
    band first; the in-band variants with a background come before them.

    Parameters
    ----------
    candidate : Candidate
        The current model (refined, with its outcome).
    data : Prepared
        The fit's data (:func:`afmid.frf.weights.prepare`).
    keep_pole_pairs : bool, optional
        Never drop a pole pair (a given number of modes).
    allow_background : bool, optional
        Also offer the in-band variants with a background.

    Returns
    -------
    list of tuple
        (label, structure, list of start vectors, outside the band?).

    Examples
    --------
    >>> from afmid.frf.example import example_fitted
    >>> data, fitted = example_fitted()
    >>> [label for label, *_ in removals(fitted, data)]
    ['every element outside the band, for a background', 'mode1_freq']
    """
    structure, theta = candidate.structure, candidate.theta
    gain, delay, pp, rp, zp, rz = structure.split(theta)
    pieces = {"pole_pairs": pp, "real_poles": rp, "zero_pairs": zp, "real_zeros": rz}
    background = structure.background_terms(theta)
    # factors outside the band (and zeros in it) often mimic crosstalk
    out = [(label, new_structure, [new_theta], True) for label, new_structure, new_theta
           in (in_band_variants(data, candidate) if allow_background else ())]
    for rank, drop, label in _ranked_drops(candidate, data, pieces, keep_pole_pairs):
        kept = {k: np.delete(v, [i for kk, i in drop if kk == k], axis=0)
                for k, v in pieces.items()}
        kept, label = _keep_proper(kept, label)
        dropped = {kind for kind, _ in drop}
        kept_background = (() if "background" in dropped else
                           background[:1] if "background slope" in dropped else background)
        new_structure, new_theta = Structure.join(
            gain, delay, kept["pole_pairs"], kept["real_poles"], kept["zero_pairs"],
            kept["real_zeros"], background=kept_background)
        starts = [new_theta]
        shift = sum(_delay_equivalent(kind, pieces[kind][i], data) for kind, i in drop
                    if kind in pieces)
        if shift and candidate.fit_delay:   # also start with its phase handed to the delay
            shifted = new_theta.copy()
            shifted[1] += shift
            starts.append(shifted)
        out.append((label, new_structure, starts, rank >= OUTSIDE_RANK))
    return out


def _ranked_drops(candidate, data, pieces, keep_pole_pairs):
    """(rank, [(kind, index), ...], label) of every element, dipole, the zeros above
    the band together and the background terms, the highest rank (weakest) first."""
    params = candidate.outcome.params

    def weakness(name):
        """Elements far outside the band first (ran away: worth nothing), then the
        others outside it, then those inside; each group by relative stderr (an
        undetermined one counts as 1e6)."""
        p = params[name]
        if not data.freq[0] / 100.0 <= abs(p.value) <= 100.0 * data.freq[-1]:
            return np.inf
        relative = 1e6 if p.stderr is None or p.value == 0 else abs(p.stderr / p.value)
        inside = data.freq[0] <= abs(p.value) <= data.freq[-1]
        return relative if inside else OUTSIDE_RANK + relative

    elements = [(kind, i, names_of(kind, i)) for kind, piece in pieces.items()
                for i in range(len(piece))]
    options = [(weakness(name), [(kind, i)], name) for kind, i, name in elements
               if not (keep_pole_pairs and kind == "pole_pairs")]
    for pole_kind, zero_kind in (("pole_pairs", "zero_pairs"), ("real_poles", "real_zeros")):
        if keep_pole_pairs and pole_kind == "pole_pairs":
            continue
        for i, j in dipole_pairs(element_freqs(pieces[pole_kind]),
                                 element_freqs(pieces[zero_kind])):
            pole, zero = names_of(pole_kind, i), names_of(zero_kind, j)
            options.append((max(weakness(pole), weakness(zero)),
                            [(pole_kind, i), (zero_kind, j)], f"{pole}+{zero}"))
    above = [(kind, i) for kind, i, name in elements if kind in ("zero_pairs", "real_zeros")
             and abs(params[name].value) > data.freq[-1]]
    if len(above) > 1:      # zeros above the band trade with the delay together
        options.append((np.inf, above, "every zero above the band"))
    background = candidate.structure.background
    if background:                  # the background is a candidate like any element
        options.append((OUTSIDE_RANK, [("background", 0)], "background"))
    if background > 1:              # and so is its slope, alone
        options.append((OUTSIDE_RANK, [("background slope", 0)], "background slope"))
    options.sort(key=lambda item: -item[0])
    return options


def prune(data, candidate, *, kind="bic", keep_pole_pairs=False, keep_background=False,
          allow_background=True, max_failures=2, trial_nfev=TRIAL_NFEV):
    """Drop elements while the information criterion improves.

    Every element outside the band gets a trial, then the weakest inside until
    ``max_failures`` trials did not help.

    Parameters
    ----------
    data : Prepared
        The fit's data (:func:`afmid.frf.weights.prepare`).
    candidate : Candidate
        The current model (refined, with its outcome).
    kind : {'bic', 'aic'}
        The information criterion.
    keep_pole_pairs : bool, optional
        Never drop a pole pair.
    keep_background : bool, optional
        Never drop the background (a given background rule).
    allow_background : bool, optional
        Offer in-band variants with a background.
    max_failures : int, optional
        In-band trials that may fail before a round ends.
    trial_nfev : int, optional
        Evaluations allowed to a trial refinement.

    Returns
    -------
    candidate : Candidate
        The pruned model.
    log : list of dict
        One entry per trial: dropped, criterion, accepted.

    Examples
    --------
    >>> from afmid.frf.example import example_fitted
    >>> data, fitted = example_fitted()
    >>> pruned, log = prune(data, fitted)
    >>> pruned.structure.pole_pairs, [entry["accepted"] for entry in log]
    (1, [False, False])
    """
    best = score(candidate, data, kind)
    log = []
    while True:
        improved = False
        failures = 0
        for label, structure, starts, outside in removals(
                candidate, data, keep_pole_pairs=keep_pole_pairs,
                allow_background=allow_background):
            if keep_background and label in ("background", "background slope"):
                continue
            trial, trial_score = best_trial(data, structure, starts, candidate.fit_delay,
                                            trial_nfev, kind, best)
            log.append({"dropped": label, "criterion": trial_score,
                        "accepted": trial_score < best})
            if trial_score < best:
                candidate, improved = settled(data, trial), True
                best = score(candidate, data, kind)
                break
            failures += not outside     # every element outside the band gets its trial
            if failures >= max_failures:
                break
        if not improved:
            return candidate, log


def names_of(kind, i):
    """The parameter name of an element's frequency.

    Parameters
    ----------
    kind : {'pole_pairs', 'real_poles', 'zero_pairs', 'real_zeros'}
        The element's kind.
    i : int
        Its 0-based index.

    Returns
    -------
    str

    Examples
    --------
    >>> names_of("zero_pairs", 0)
    'zero1_freq'
    """
    return {"pole_pairs": f"mode{i + 1}", "real_poles": f"real_pole{i + 1}",
            "zero_pairs": f"zero{i + 1}", "real_zeros": f"real_zero{i + 1}"}[kind] + "_freq"


def _keep_proper(kept, label):
    """Drop the highest zero factors while there are more zeros than poles: a
    physical response is proper."""
    while (2 * len(kept["zero_pairs"]) + len(kept["real_zeros"])
           > 2 * len(kept["pole_pairs"]) + len(kept["real_poles"])):
        pair_top = np.max(kept["zero_pairs"][:, 0]) if len(kept["zero_pairs"]) else -np.inf
        real_top = np.max(np.abs(kept["real_zeros"])) if len(kept["real_zeros"]) else -np.inf
        if real_top >= pair_top:
            i = int(np.argmax(np.abs(kept["real_zeros"])))
            kept["real_zeros"] = np.delete(kept["real_zeros"], i)
        else:
            i = int(np.argmax(kept["zero_pairs"][:, 0]))
            kept["zero_pairs"] = np.delete(kept["zero_pairs"], i, axis=0)
        label += "+highest zero"
    return kept, label


def _delay_equivalent(kind, value, data):
    """The low-frequency group delay of a factor above the band, which the delay takes
    over when the factor is dropped (2 zeta / w for a pole pair, 1 / (2 pi f) for a
    real pole, the negative for zeros); 0 for a factor in the band."""
    freq, zeta = (value[0], value[1]) if np.ndim(value) else (value, 0.5)
    if abs(freq) <= data.freq[-1]:
        return 0.0
    delay = 2.0 * zeta / (TWO_PI * freq)
    return delay if kind in ("pole_pairs", "real_poles") else -delay
