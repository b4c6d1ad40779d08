"""Pole-zero dipoles: pairing poles with nearby zeros, and removing those that cancel.

A pole pair and its zero pair that the data cannot tell apart (a Wald test on
their frequency and damping, with the full covariance) describe no observable
mode; :func:`drop_cancelling_dipoles` removes such a pair when the refit's
information criterion does not get worse.
"""

from __future__ import annotations

import numpy as np

from .identify import best_gain
from .likelihood import refine
from .rational import Structure
from .trials import score

# A pole pair and its zero pair whose difference (f, zeta) has a Wald statistic
# below this (2 degrees of freedom: p = 0.05 at 5.99) cancel: the mode is dropped.
DIPOLE_WALD_LIMIT = 5.99
# Evaluations allowed to the refit of a cancelling-dipole removal: one the data allow
# converges in a few (the pair carried nothing); one still crawling after this is
# kept (the criterion of a refit that stopped early can only be too high).
DIPOLE_NFEV = 60


def element_freqs(piece):
    """The frequencies (Hz, magnitude) of a block of elements of one kind.

    Parameters
    ----------
    piece : array_like
        Rows of (f, zeta) for pole or zero pairs, or real-root frequencies.

    Returns
    -------
    ndarray
        |f| of each element.

    Examples
    --------
    >>> element_freqs([[30e3, 0.01], [-45e3, 0.2]]).tolist(), element_freqs([-5e3]).tolist()
    ([30000.0, 45000.0], [5000.0])
    """
    piece = np.asarray(piece, float)
    return np.abs(piece[:, 0] if piece.ndim == 2 else piece)


def dipole_pairs(pole_freqs, zero_freqs, ratio=1.5):
    """(pole, zero) index pairs whose frequencies lie within ``ratio`` of each other.

    Each pole is paired with its nearest zero (in log frequency); a zero may serve
    more than one pole.

    Parameters
    ----------
    pole_freqs : array_like
        Pole frequencies (Hz, > 0).
    zero_freqs : array_like
        Zero frequencies (Hz, > 0).
    ratio : float, optional
        The largest frequency ratio of a dipole.

    Returns
    -------
    list of tuple of int

    Examples
    --------
    >>> import numpy as np
    >>> dipole_pairs(np.array([380.0, 2000.0, 9000.0]), np.array([381.0, 2600.0]))
    [(0, 0), (1, 1)]
    """
    zero_freqs = np.asarray(zero_freqs, float)
    pairs = []
    for i, f in enumerate(pole_freqs):
        if len(zero_freqs) == 0:
            break
        distance = np.abs(np.log(zero_freqs / f))
        j = int(np.argmin(distance))
        if distance[j] < np.log(ratio):
            pairs.append((i, j))
    return pairs


def drop_cancelling_dipoles(data, candidate, *, kind="bic"):
    """Remove pole pairs that their nearest zero pair cancels within the uncertainties.

    Cancel: not significantly different in frequency and damping jointly (see
    ``DIPOLE_WALD_LIMIT``); such a mode is not observable.  A removal is refitted and
    accepted only if the information criterion does not get worse: an
    indistinguishable pair may still be carrying something the data need (a
    background, a tail from outside the band).

    Parameters
    ----------
    data : Prepared
        The fit's data (:func:`afmid.frf.weights.prepare`).
    candidate : Candidate
        The current model (refined, with its outcome).
    kind : {'bic', 'aic'}
        The information criterion.

    Returns
    -------
    candidate : Candidate
        Without the cancelling pairs whose removal the criterion accepts.
    log : list of dict
        One entry per pair tested (accepted or not).

    Examples
    --------
    >>> from afmid.frf.example import example_fitted
    >>> data, fitted = example_fitted()
    >>> kept, log = drop_cancelling_dipoles(data, fitted)
    >>> kept is fitted, log
    (True, [])
    """
    log, rejected = [], set()
    while True:
        dipole = _cancelling_dipole(candidate, rejected)
        if dipole is None:
            return candidate, log
        i, j = dipole
        structure = candidate.structure
        gain, delay, pp, rp, zp, rz = structure.split(candidate.theta)
        trial_structure, theta = Structure.join(
            gain, delay, np.delete(pp, i, axis=0), rp, np.delete(zp, j, axis=0), rz,
            background=structure.background_terms(candidate.theta))
        theta[0] = best_gain(data, trial_structure, theta)
        trial = refine(data, trial_structure, theta, fit_delay=candidate.fit_delay,
                       max_nfev=DIPOLE_NFEV)
        before, after = score(candidate, data, kind), score(trial, data, kind)
        accepted = after <= before
        log.append({"dropped": f"mode{i + 1}+zero{j + 1} (indistinguishable: they cancel)",
                    "criterion": after, "criterion_before": before, "accepted": accepted})
        if accepted:
            candidate, rejected = trial, set()
        else:           # keep the pair; pole and zero values identify it in the next round
            rejected.add(_dipole_key(candidate, i, j))


def _dipole_key(candidate, i, j):
    _, _, pp, _, zp, _ = candidate.structure.split(candidate.theta)
    return (round(float(pp[i, 0]), 6), round(float(zp[j, 0]), 6))


def _cancelling_dipole(candidate, rejected=()):
    """The first (pole pair, zero pair) not in ``rejected`` whose Wald statistic of
    'pole pair = zero pair' (frequency and damping) is below the limit, or None.  The
    statistic uses the full covariance: pole and zero estimates are strongly
    correlated, so their separate stderr say little about their difference."""
    outcome = candidate.outcome
    if outcome.covariance is None:
        return None
    _, _, pp, _, zp, _ = candidate.structure.split(candidate.theta)
    names = [s.name for s in outcome.specs if s.vary]
    values = np.asarray(outcome.values)[[s.vary for s in outcome.specs]]
    contrast = np.array([[1.0, 0.0, -1.0, 0.0], [0.0, 1.0, 0.0, -1.0]])
    for i, j in dipole_pairs(element_freqs(pp), element_freqs(zp)):
        wanted = [f"mode{i + 1}_freq", f"mode{i + 1}_zeta", f"zero{j + 1}_freq",
                  f"zero{j + 1}_zeta"]
        if _dipole_key(candidate, i, j) in rejected or not set(wanted) <= set(names):
            continue
        rows = [names.index(name) for name in wanted]
        difference = contrast @ values[rows]
        covariance = contrast @ outcome.covariance[np.ix_(rows, rows)] @ contrast.T
        try:
            if difference @ np.linalg.solve(covariance, difference) < DIPOLE_WALD_LIMIT:
                return i, j
        except np.linalg.LinAlgError:
            continue
    return None
