"""Growing: add a pole pair where the residual is largest, or a background term.

A pole pair is tried alone and with a zero pair beside it (modes a poor start
missed), a background term (B0, then B0 + C s) only where the rule allows one; each
addition is a short trial (:mod:`afmid.frf.trials`) accepted only when it lowers the
criterion.
"""

from __future__ import annotations

import numpy as np

from . import rational
from .identify import with_background
from .rational import MAX_BACKGROUND_TERMS, Structure
from .trials import TRIAL_NFEV, best_trial, score, settled


def try_background(data, candidate, *, kind="bic", trial_nfev=TRIAL_NFEV):
    """The candidate with its background grown by one term, if that lowers the criterion.

    None -> a complex constant B0 (crosstalk); B0 -> B0 + C s (a capacitive
    feed-through); else the candidate is returned.

    Parameters
    ----------
    data : Prepared
        The fit's data (:func:`afmid.frf.weights.prepare`).
    candidate : Candidate
        The current model (refined, with its outcome).
    kind : {'bic', 'aic'}
        The information criterion.
    trial_nfev : int, optional
        Evaluations allowed to a trial refinement.

    Returns
    -------
    candidate : Candidate
        The grown model or the candidate.
    entry : dict
        added, criterion, criterion_before, accepted.

    Examples
    --------
    >>> from afmid.frf.example import example_fitted
    >>> data, fitted = example_fitted()
    >>> kept, entry = try_background(data, fitted)
    >>> entry["added"], entry["accepted"]
    ('background', False)
    """
    before = score(candidate, data, kind)
    terms = candidate.structure.background
    added = "background" if terms == 0 else "background slope"
    if terms >= MAX_BACKGROUND_TERMS:
        return candidate, {"added": added, "criterion": before,
                           "criterion_before": before, "accepted": False}
    structure, theta = with_background(data, candidate, terms + 1)
    trial, trial_score = best_trial(data, structure, [theta], candidate.fit_delay,
                                    2 * trial_nfev, kind, before)
    accepted = trial_score < before
    if accepted:
        trial = settled(data, trial)
        trial_score = score(trial, data, kind)
    return (trial if accepted else candidate), {
        "added": added, "criterion": trial_score, "criterion_before": before,
        "accepted": accepted}


def grow(data, candidate, *, kind="bic", max_rounds=3, trial_nfev=TRIAL_NFEV,
         allow_background=False):
    """Add a pole pair (or a background term) while the criterion improves.

    The pole pair is tried alone and with a zero pair beside it, a background term
    only with ``allow_background``: modes a poor start missed, crosstalk a pole-zero
    pair was mimicking.

    Parameters
    ----------
    data : Prepared
        The fit's data (:func:`afmid.frf.weights.prepare`).
    candidate : Candidate
        The current model (refined, with its outcome).
    kind : {'bic', 'aic'}
        The information criterion.
    max_rounds : int, optional
        Additions at most.
    trial_nfev : int, optional
        Evaluations allowed to a trial refinement.
    allow_background : bool, optional
        Also try a background term.

    Returns
    -------
    candidate : Candidate
        The grown model.
    log : list of dict
        One entry per trial: added, criterion, accepted.

    Examples
    --------
    >>> from afmid.frf.example import example_fitted
    >>> data, fitted = example_fitted()
    >>> grown, log = grow(data, fitted)
    >>> grown.structure.pole_pairs, len(log)
    (1, 2)
    """
    best = score(candidate, data, kind)
    log = []
    for _ in range(max_rounds):
        error = np.abs((rational.response(candidate.structure, candidate.theta, data.freq)
                        - data.h) / data.sigma)       # the pair goes where it is largest
        f = float(data.freq[int(np.argmax(np.convolve(error ** 2, np.ones(9) / 9.0,
                                                       mode="same")))])
        accepted = None
        for label, extra_zero in (("pole pair", False), ("pole and zero pairs", True)):
            structure, theta = _with_pair(candidate, f, extra_zero)
            trial, trial_score = best_trial(data, structure, [theta], candidate.fit_delay,
                                            trial_nfev, kind, best)
            # it counts only if it stays near the band (one that runs away to 0 or
            # infinity just removes itself)
            grown = trial.theta[2 * trial.structure.pole_pairs]
            kept = data.freq[0] / 2.0 <= grown <= 2.0 * data.freq[-1]
            log.append({"added": f"{label} at {f:.6g} Hz", "criterion": trial_score,
                        "accepted": kept and trial_score < best})
            if kept and trial_score < best:
                accepted, best = trial, trial_score
        if candidate.structure.background < MAX_BACKGROUND_TERMS and allow_background:
            trial, entry = try_background(data, candidate, kind=kind, trial_nfev=trial_nfev)
            log.append(entry)
            if entry["accepted"] and entry["criterion"] < best:
                accepted, best = trial, entry["criterion"]
        if accepted is None:
            return candidate, log
        candidate = settled(data, accepted)
        best = score(candidate, data, kind)
    return candidate, log


def _with_pair(candidate, freq, with_zero, zeta=0.01):
    gain, delay, pp, rp, zp, rz = candidate.structure.split(candidate.theta)
    pp = np.vstack([pp, [[freq, zeta]]])
    if with_zero:
        zp = np.vstack([zp, [[freq * (1.0 + zeta), zeta]]])
    return Structure.join(gain, delay, pp, rp, zp, rz,
                          background=candidate.structure.background_terms(candidate.theta))
