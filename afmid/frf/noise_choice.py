"""Which noise model weighs the fit: stated by the data, or chosen by the likelihood.

The coherence states the noise of every point (additive output noise makes
sigma = sqrt((1 - gamma^2) / (n gamma^2)) |H| constant; input or multiplicative noise
makes it follow |H|), and so does a given ``noise_std`` or weights.  Without any of
them two models compete, each with one unknown scale c:

* relative: sigma_k = c |H_k| (the default of earlier versions),
* additive: sigma_k = c (constant complex noise, e.g. detector noise on a notch).

Rule: the one with the lower information criterion *including the noise term*
2 sum_k ln sigma_k^2 (:func:`afmid.frf.identify.noise_log_determinant`), i.e. the
higher profile likelihood of its own fit.  The additive model is only fitted when the
relative fit's own residual does not already favour the relative model, or when that
fit shows a symptom of a wrong noise model (not admissible, the order scan's criterion
falling to its top, a fallback taken).
"""

from __future__ import annotations

import numpy as np

from afmid.selection import Candidate, Selection

from . import identify, rational, search
from .fallback import admissible

RELATIVE, ADDITIVE = "relative (sigma ~ |H|)", "additive (constant sigma)"


def stated(data):
    """The Selection of a noise model the data or the user stated."""
    return Selection("noise model", data.noise_basis, "stated by the data or the call",
                     "coherence, weights or noise_std given: not chosen by the fit",
                     (Candidate(data.noise_basis),))


def full_score(fitted, criterion):
    """Criterion of the fit plus the noise term: comparable across noise models."""
    return (search.score(fitted.candidate, fitted.data, criterion)
            + identify.noise_log_determinant(fitted.data))


def residual_preference(fitted):
    """-2 ln L(additive) - (-2 ln L(relative)) of the relative fit's own residual, each
    with its scale profiled out: > 0 means the residual favours the relative model."""
    model = rational.response(fitted.candidate.structure, fitted.candidate.theta,
                              fitted.data.freq)
    error2 = np.abs(fitted.data.h - model) ** 2
    magnitude = np.maximum(np.abs(model), np.finfo(float).tiny)
    n_real = 2 * len(error2)

    def minus_two_log_l(g):
        return n_real * np.log(np.sum(2 * error2 / g ** 2) / n_real) + 4 * np.sum(np.log(g))
    return float(minus_two_log_l(np.ones_like(magnitude)) - minus_two_log_l(magnitude))


def choose(relative, fit_additive, criterion):
    """The relative fit or the additive one (``fit_additive()`` runs it), by the rule
    in the module docstring; the Selection goes first in the chosen fit's list."""
    preference = residual_preference(relative)
    symptoms = (not admissible(relative.candidate) or relative.log.get("scan_top")
                or relative.log.get("fell_back"))
    rel_score = full_score(relative, criterion)
    name = criterion.upper() + " + 2 sum ln sigma^2 (profile likelihood of each fit)"
    if preference > 0 and not symptoms:
        relative.selections.insert(0, Selection(
            "noise model", RELATIVE, name,
            f"the relative fit's residual favours sigma ~ |H| by {preference:.3g} in "
            "-2 ln L and the fit shows no symptom: the additive model was not fitted",
            (Candidate(RELATIVE, rel_score),
             Candidate(ADDITIVE, None, note=f"not fitted (residual: {preference:+.3g})"))))
        return relative
    additive = fit_additive()
    add_score = full_score(additive, criterion)
    options = [(RELATIVE, relative, rel_score), (ADDITIVE, additive, add_score)]
    ranked = sorted(options, key=lambda o: (not admissible(o[1].candidate), o[2]))
    chosen = ranked[0]
    why = (f"lower criterion by {abs(rel_score - add_score):.4g}" if
           admissible(relative.candidate) == admissible(additive.candidate)
           else "the only admissible fit")
    trigger = ("symptoms of a wrong noise model in the relative fit" if symptoms else
               f"the relative fit's residual favours constant sigma by {-preference:.3g}")
    chosen[1].selections.insert(0, Selection(
        "noise model", chosen[0], name, f"{why}; the additive model was fitted because of "
        f"{trigger}",
        tuple(Candidate(n, s, admissible(f.candidate)) for n, f, s in options)))
    return chosen[1]
