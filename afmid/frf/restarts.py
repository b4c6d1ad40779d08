"""Restarts: the search started again from simpler structures with a background.

A rational model describes crosstalk (a background B0 + C s) with factors outside
the band or a zero pair beside a mode, and the ML fit of such a structure can stay
in that local minimum.  :func:`in_band_variants` swaps those factors for a
background; :func:`scan_background_starts` starts from the in-band poles of the
order scan's vector fits plus a background; :func:`try_starts` keeps the best start
that beats the model, and only when :func:`restart_symptoms` says a background could
stand in for part of it.
"""

from __future__ import annotations

import numpy as np

from .identify import best_gain, with_background
from .likelihood import Candidate, chi_square_for, refine
from .rational import TWO_PI, Structure
from .trials import ABANDON_FACTOR, TRIAL_NFEV, inside_band, score, settled

# A restart (try_starts) is given up after this many evaluations on the same terms.
RESTART_ABANDON_AFTER = 20
# A restart with more pole pairs than the model it would replace must lower the
# criterion by more than this: BIC differences below 2 are "not worth more than a
# bare mention" (Kass & Raftery 1995), and a broad extra pole pair (Q ~ 2 on a band
# of a few half-widths) then only stands in for a background's slope.
MODE_MARGIN = 2.0


def in_band_variants(data, candidate):
    """The candidate's in-band pole pairs plus a background, with and without its zeros.

    The background has the candidate's own terms, at least a constant, started by
    linear least squares; one variant keeps the in-band zero pairs, one has no zeros:
    a rational model mimics crosstalk with factors outside the band, or with a zero
    pair beside the mode (mode + real constant = pole pair + zero pair).  Empty when
    there is no in-band pole pair or nothing to swap.

    Parameters
    ----------
    data : Prepared
        The fit's data (:func:`afmid.frf.weights.prepare`).
    candidate : Candidate
        The current model (refined, with its outcome).

    Returns
    -------
    list of tuple
        (label, structure, theta).

    Examples
    --------
    >>> from afmid.frf.example import example_fitted
    >>> data, fitted = example_fitted()
    >>> [s.background for _, s, _ in in_band_variants(data, fitted)]
    [1]
    """
    structure, theta = candidate.structure, candidate.theta
    gain, delay, pp, rp, zp, rz = structure.split(theta)
    keep_pp = [row for row in pp if inside_band(row[0], data)]
    keep_zp = [row for row in zp if inside_band(row[0], data)][:len(keep_pp)]
    n_outside = (len(pp) - len(keep_pp)) + (len(zp) - len(keep_zp)) + len(rp) + len(rz)
    if not keep_pp:
        return []
    n_terms = max(structure.background, 1)
    out = []
    for label, zeros in (("every element outside the band, for a background", keep_zp),
                         ("every zero and element outside the band, for a background", ())):
        if label.startswith("every element") and n_outside == 0 and structure.background:
            continue        # that would be the candidate itself
        if not label.startswith("every element") and not keep_zp:
            continue        # the same as the variant before
        shape, start = Structure.join(gain, delay, keep_pp, (), zeros, ())
        probe = Candidate(shape, start, np.inf, fit_delay=candidate.fit_delay)
        out.append((label, *with_background(data, probe, n_terms)))
    return out


def scan_background_starts(data, fits, tau, fit_delay, orders, terms=(1,)):
    """Starts from the in-band pole pairs of the order scan's vector fits, with a background.

    For the vector fits at ``orders`` (1-based), each with a background of each number
    of ``terms`` (1: B0, 2: B0 + C s), gain and background by linear least squares,
    delay from ``tau``.

    The vector fit places poles well but describes a complex background with zeros
    and factors outside the band; starting the modal model from its poles alone
    avoids the local minima that an ML fit of such a structure leaves behind.

    Parameters
    ----------
    data : Prepared
        The fit's data (:func:`afmid.frf.weights.prepare`).
    fits : list of VectorFit
        The order scan's fits (:func:`afmid.frf.identify.scan_orders`).
    tau : float
        The delay start (s).
    fit_delay : bool
        Whether the delay varies.
    orders : iterable of int
        Orders (1-based) whose poles to use.
    terms : tuple of int, optional
        Background terms to try with each.

    Returns
    -------
    list of tuple
        (label, structure, theta).

    Examples
    --------
    >>> from afmid.frf.example import example_weighted_data
    >>> data = example_weighted_data()[0]
    >>> from afmid.frf.identify import scan_orders
    >>> fits, _, _ = scan_orders(data, 0.0, 2)
    >>> [s.background for _, s, _ in scan_background_starts(data, fits, 0.0, False, [1], (1, 2))]
    [1, 2]
    """
    out, seen = [], set()
    for order in orders:
        if not 1 <= order <= len(fits):
            continue
        poles = fits[order - 1].poles * data.omega_ref
        pairs = tuple((abs(p) / TWO_PI, max(-p.real / abs(p), 1e-7)) for p in poles
                      if p.imag > 0 and inside_band(abs(p) / TWO_PI, data))
        key = tuple(round(f, 3) for f, _ in pairs)
        if not pairs or key in seen:
            continue
        seen.add(key)
        shape, start = Structure.join(1.0, tau, pairs)
        start[0] = best_gain(data, shape, start)
        probe = Candidate(shape, start, np.inf, fit_delay=fit_delay)
        for n_terms in terms:
            kind = "B0" if n_terms == 1 else "B0 + C s"
            out.append((f"in-band poles of the order-{order} vector fit + background {kind}",
                        *with_background(data, probe, n_terms)))
    return out


def background_terms_allowed(rule):
    """The numbers of background terms a rule lets a search start from.

    Parameters
    ----------
    rule : str
        fit_frf's ``background``: 'auto', 'constant', 'linear' or 'none'.

    Returns
    -------
    tuple of int

    Examples
    --------
    >>> background_terms_allowed("auto"), background_terms_allowed("none")
    ((1, 2), ())
    """
    return {"auto": (1, 2), "constant": (1,), "linear": (2,)}.get(rule, ())


def try_starts(data, candidate, starts, *, kind="bic", trial_nfev=TRIAL_NFEV):
    """The best of ``starts`` after a short refinement if it beats the candidate.

    A start must lower the criterion below the candidate's (by more than
    ``MODE_MARGIN`` when it has more pole pairs); starts with more pole pairs than the
    candidate has in the band are skipped.  No start is tried when the candidate shows
    none of :func:`restart_symptoms`.

    Parameters
    ----------
    data : Prepared
        The fit's data (:func:`afmid.frf.weights.prepare`).
    candidate : Candidate
        The current model (refined, with its outcome).
    starts : iterable of tuple
        (label, structure, theta).
    kind : {'bic', 'aic'}
        The information criterion.
    trial_nfev : int, optional
        Evaluations allowed to a trial refinement.

    Returns
    -------
    candidate : Candidate
        The winner (refined further) or the candidate.
    log : list of dict
        One entry per start tried: added, criterion, accepted.

    Examples
    --------
    >>> from afmid.frf.example import example_fitted
    >>> data, fitted = example_fitted()
    >>> from afmid.frf.identify import scan_orders
    >>> fits, _, _ = scan_orders(data, 0.0, 2)
    >>> best, log = try_starts(data, fitted, scan_background_starts(data, fits, 0.0, False, [1]))
    >>> best is fitted, log      # one mode in band and nothing else: no restart is tried
    (True, [])
    """
    if not restart_symptoms(candidate, data):
        return candidate, []    # nothing a background could stand in for: no restart wins
    best = score(candidate, data, kind)
    pairs = candidate.structure.pole_pairs
    in_band = sum(inside_band(f, data) for f, _ in candidate.structure.split(candidate.theta)[2])
    log, winner = [], None
    for label, structure, theta in starts:
        if structure.pole_pairs > max(in_band, 1):
            continue    # a restart explains the same in-band modes, not more of them
        # abandoned later than a pruning trial: the delay often has a long way to go
        needed = chi_square_for(best, structure.n_params - (0 if candidate.fit_delay else 1),
                                len(data.freq), noise_known=data.noise_known, kind=kind)
        trial = refine(data, structure, theta, fit_delay=candidate.fit_delay,
                       max_nfev=4 * trial_nfev, covariance=False,
                       abandon=(RESTART_ABANDON_AFTER, ABANDON_FACTOR * needed))
        trial_score = score(trial, data, kind)
        margin = MODE_MARGIN if structure.pole_pairs > pairs else 0.0
        accepted = trial_score < best - margin
        log.append({"added": label, "criterion": trial_score, "accepted": accepted})
        if accepted:
            winner, best, pairs = trial, trial_score, structure.pole_pairs
    return (candidate if winner is None else settled(data, winner)), log


def restart_symptoms(candidate, data):
    """What in a model a background could stand in for: the reasons to restart.

    :func:`try_starts` restarts from the vector fits' in-band poles plus a background
    only when the model shows one of these.
    A mode on a background that the search described without one (or with part of it)
    shows it as real roots, factors outside the band, an ML fit that ran out of
    evaluations (trading factors crawl), or a background already there (its start may
    have let poles take part of it).  A model of in-band pole and zero pairs alone,
    converged, shows none: every start has only pole pairs and a background, and on
    the bench's 5-mode dipole model (two draws) none of the ten starts ended below 11
    times the chi-square it needed to win, at ~55 ms of a ~170 ms fit (docs/frf.md,
    step 6).

    Parameters
    ----------
    candidate : Candidate
        The current model (refined, with its outcome).
    data : Prepared
        The fit's data (:func:`afmid.frf.weights.prepare`).

    Returns
    -------
    list of str
        The symptoms shown (empty: no restart).

    Examples
    --------
    >>> import numpy as np
    >>> from afmid.frf.rational import Structure
    >>> from afmid.frf.weights import prepare
    >>> from afmid import FrequencyResponse
    >>> freq = np.linspace(20e3, 40e3, 50)
    >>> data = prepare(FrequencyResponse(freq, np.ones(50, complex)), noise_std=0.01)
    >>> inside = Candidate(*Structure.join(1.0, 0.0, [(30e3, 0.01)]), 0.0)
    >>> outside = Candidate(*Structure.join(1.0, 0.0, [(30e3, 0.01), (90e3, 0.1)]), 0.0)
    >>> restart_symptoms(inside, data), restart_symptoms(outside, data)
    ([], ['a pole pair outside the band'])
    """
    structure = candidate.structure
    _, _, pole_pairs, real_poles, zero_pairs, real_zeros = structure.split(candidate.theta)
    found = []
    if structure.background:
        found.append("a background")
    if len(real_poles) or len(real_zeros):
        found.append("real roots")
    if any(not inside_band(f, data) for f, _ in pole_pairs):
        found.append("a pole pair outside the band")
    if any(not inside_band(f, data) for f, _ in zero_pairs):
        found.append("a zero pair outside the band")
    outcome = candidate.outcome
    if outcome is not None and outcome.status <= 0:
        found.append("the ML fit at its evaluation limit")
    return found
