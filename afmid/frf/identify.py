"""From a measured FRF to a modal model: weights, delay start, order, ML refinement.

The pipeline of :func:`afmid.fit_frf`:

1. ``prepare`` - band selection and the per-point noise (complex standard deviation
   sigma_k) from the coherence, a given noise level, or |H| (relative noise);
2. ``initial_delay`` - a vector fit of the raw data absorbs the delay as
   right-half-plane zeros above the band; their low-frequency group delay
   (sum 2 Re z / |z|^2) is the start for the delay;
3. ``scan_orders`` - vector fits of growing order on the delay-compensated data,
   each started from the last with one pole pair added where the residual is
   largest, scored by an information criterion;
4. ``modal_start`` - the vector fit turned into modal factors, keeping the zeros
   that lie in (or just above) the band: zeros far above it only mimic delay;
5. ``refine`` - maximum likelihood over the modal parameters (Gauss-Newton /
   Levenberg-Marquardt with the analytic Jacobian of :mod:`afmid.frf.rational`);
6. ``prune`` - pole pairs that the likelihood does not need (a mode cancelled by
   its zero pair, a pole fitting noise) are removed while the criterion improves.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from afmid.errors import DataError, FitError
from afmid.fitting import ParameterSpec, damped_gauss_newton_fit

from . import rational
from .estimate import coherence_noise_std
from .rational import TWO_PI, Structure
from .vectfit import starting_poles, vector_fit

# Zeros above this multiple of the band's top frequency only shape the phase in
# band like a delay does; they are left to the delay parameter.  Those between the
# band and this limit are kept for pruning to judge (their phase handed to the delay).
ZERO_KEEP_FACTOR = 3.0
MIN_POINTS_PER_PARAMETER = 3
# Pole frequencies and damping ratios are fitted as logarithms; one that underflowed
# to zero restarts from here.
MIN_POLE_VALUE = 1e-9
# Evaluations allowed to a trial structure (pruning, growing): a trial that helps
# converges in a handful; one that does not is dropped rather than polished.
TRIAL_NFEV = 15
# Relative chi-square change that ends a refinement while the structure is searched
# (a change of ~1e-3 in a chi-square of thousands: parameters within 0.03 sigma);
# the final fit converges to FINAL_FTOL.
SEARCH_FTOL, FINAL_FTOL = 1e-7, 1e-10
# A trial still above this multiple of the chi-square it needs after this many
# evaluations is given up (one that helps is close within a few steps).
ABANDON_AFTER, ABANDON_FACTOR = 5, 2.0
# A pole pair and its zero pair whose difference (f, zeta) has a Wald statistic
# below this (2 degrees of freedom: p = 0.05 at 5.99) cancel: the mode is dropped.
DIPOLE_WALD_LIMIT = 5.99
# Pruning tries elements outside the band before those inside (rank offset).
OUTSIDE_RANK = 1e12


@dataclass(frozen=True)
class Prepared:
    """The data a fit sees: frequencies (Hz), response, complex noise std per point."""

    freq: np.ndarray
    h: np.ndarray
    sigma: np.ndarray
    noise_known: bool
    noise_basis: str
    source: str | None
    proportional: bool = False      # sigma scales with |H| (coherence, relative)

    @property
    def omega_ref(self) -> float:
        return TWO_PI * float(np.sqrt(self.freq[0] * self.freq[-1]))

    @property
    def s_norm(self) -> np.ndarray:
        return 1j * TWO_PI * self.freq / self.omega_ref

    @property
    def weight(self) -> np.ndarray:
        return 1.0 / self.sigma


@dataclass
class Candidate:
    """One model on the way: its structure, SI parameter vector and how well it fits."""

    structure: Structure
    theta: np.ndarray
    chi_square: float
    outcome: object = None
    fit_delay: bool = True
    notes: list = field(default_factory=list)

    def n_free(self):
        return self.structure.n_params - (0 if self.fit_delay else 1)


# --------------------------------------------------------------------------- data

def prepare(frf, *, band=None, weights=None, noise_std=None, n_averages=None):
    """Select the band and set the complex noise std of every point."""
    source = frf.meta.get("source")
    freq, h = np.asarray(frf.freq, float), np.asarray(frf.response, complex)
    coherence = None if frf.coherence is None else np.asarray(frf.coherence, float)
    keep = freq > 0
    if band is not None:
        low, high = sorted(float(b) for b in band)
        keep &= (freq >= low) & (freq <= high)
        if not keep.any():
            raise DataError(f"no data in the band {low:g}-{high:g} Hz "
                            f"(the data span {freq[0]:g}-{freq[-1]:g} Hz)", source=source)
    if not np.all(np.isfinite(h[keep])):
        raise DataError("the response has non-finite values in the band", source=source)
    freq, h = freq[keep], h[keep]
    coherence = None if coherence is None else coherence[keep]
    sigma, known, basis = _noise(h, coherence, weights, noise_std, n_averages, frf.meta, source)
    good = np.isfinite(sigma) & (sigma > 0)
    if good.sum() < len(sigma):
        freq, h, sigma = freq[good], h[good], sigma[good]
    if len(freq) < 5:
        raise DataError(f"only {len(freq)} usable points in the band", source=source)
    proportional = basis.startswith(("coherence", "relative"))
    return Prepared(freq, h, sigma, known, basis, source, proportional)


def _noise(h, coherence, weights, noise_std, n_averages, meta, source):
    """(sigma, absolute?, description): the complex standard deviation of every point."""
    if noise_std is not None:
        sigma = np.broadcast_to(np.asarray(noise_std, float), h.shape).astype(float)
        return sigma, True, "given noise level"
    if weights is not None and not isinstance(weights, str):
        w = np.broadcast_to(np.asarray(weights, float), h.shape)
        if np.any(w < 0) or not np.all(np.isfinite(w)) or not np.any(w > 0):
            raise DataError("weights must be finite and >= 0, not all zero", source=source)
        with np.errstate(divide="ignore"):
            return 1.0 / w, False, "user weights"
    mode = weights or ("coherence" if coherence is not None else "relative")
    if mode == "coherence":
        if coherence is None:
            raise DataError("weights='coherence' but the FRF has no coherence", source=source)
        if not np.any(coherence > 0):
            raise DataError("the coherence is zero everywhere: no point carries information",
                            source=source)
        averages = n_averages or _averages(meta)
        sigma = coherence_noise_std(h, coherence, averages or 1)
        return sigma, bool(averages), ("coherence, %d averages" % averages if averages
                                       else "coherence (number of averages unknown: "
                                            "noise scale from the residual)")
    if mode == "relative":
        return np.abs(h).astype(float), False, "relative (|H|)"
    if mode == "uniform":
        return np.ones(len(h)), False, "uniform"
    raise DataError(f"unknown weights {mode!r}: use 'coherence', 'relative', 'uniform' "
                    "or an array", source=source)


def _averages(meta):
    header = meta.get("header") or {}
    for key in ("n_effective", "n_averages", "averages", "Averages", "number of averages"):
        value = meta.get(key, header.get(key))
        try:
            number = int(float(value))
        except (TypeError, ValueError):
            continue
        if number > 0:
            return number
    return None


# --------------------------------------------------------------------------- linear start

def with_model_magnitude(data, model_h):
    """The data with a noise level proportional to |H| taken from the model instead
    of the measurement: 1/|measured| weights favour points where the noise happened
    to lower |H|, which biases the gain low by about the relative noise squared."""
    if not data.proportional:
        return data
    scale = np.abs(model_h) / np.abs(data.h)
    return replace(data, sigma=data.sigma * np.where(np.isfinite(scale) & (scale > 0), scale, 1.0))


def vf_weight(data, delay):
    """The data with the delay taken out, and the vector-fit weights."""
    return data.h * np.exp(1j * TWO_PI * data.freq * delay), data.weight


def initial_delay(data, n_pairs):
    """Start value of the delay from the right-half-plane zeros of a raw vector fit."""
    s = data.s_norm
    fit = vector_fit(s, data.h, data.weight, starting_poles(n_pairs, abs(s[0]), abs(s[-1])),
                     max_iterations=6)
    zeros = fit.zeros() * data.omega_ref
    rhp = zeros[(zeros.real > 0) & (np.abs(zeros) > TWO_PI * data.freq[-1])]
    return float(np.sum(2.0 * rhp.real / np.abs(rhp) ** 2))


def weighted_chi_square(data, model_h):
    """sum |H_model - H|^2 / (sigma^2 / 2): real and imaginary parts each carry sigma^2/2."""
    return float(np.sum(np.abs((model_h - data.h) / data.sigma) ** 2) * 2.0)


def criterion(chi_square, n_free, n_points, *, noise_known, kind="bic"):
    """Information criterion of a fit (lower is better) on 2 n_points real residuals."""
    n_real = 2 * n_points
    fit_term = chi_square if noise_known else n_real * np.log(chi_square / n_real)
    penalty = np.log(n_real) if kind == "bic" else 2.0
    return float(fit_term + penalty * n_free)


def chi_square_for(score_value, n_free, n_points, *, noise_known, kind="bic"):
    """The chi-square at which a model with ``n_free`` parameters has criterion
    ``score_value`` (the inverse of :func:`criterion`)."""
    n_real = 2 * n_points
    rest = score_value - (np.log(n_real) if kind == "bic" else 2.0) * n_free
    return float(rest if noise_known else n_real * np.exp(rest / n_real))


def scan_orders(data, delay, max_pairs, *, kind="bic", patience=2):
    """Vector fits of 1..max_pairs pole pairs; each starts from the previous one."""
    h, weight = vf_weight(data, delay)
    s = data.s_norm
    poles = starting_poles(1, abs(s[0]), abs(s[-1]))
    table, fits, best = [], [], None
    for n in range(1, max_pairs + 1):
        fit = vector_fit(s, h, weight, poles, max_iterations=6, tolerance=1e-5)
        chi = weighted_chi_square(data, fit(s) * np.exp(-1j * TWO_PI * data.freq * delay))
        n_free = _vf_parameter_count(fit) + (0 if delay is None else 1)
        score = criterion(chi, n_free, len(s), noise_known=data.noise_known, kind=kind)
        table.append({"pole_pairs": n, "chi_square": chi, "criterion": score,
                      "vf_iterations": fit.iterations})
        fits.append(fit)
        if best is None or score < table[best]["criterion"]:
            best = n - 1
        elif n - 1 - best >= patience:
            break
        poles = _add_pair(fit, s, h, weight)
    return fits, table, best


def _vf_parameter_count(fit):
    """Real numbers in a pole-residue model: 2 per real pole, 4 per pair, the constant."""
    return int(sum(2 if p.imag == 0 else 4 for p in fit.poles)) + 1


def _add_pair(fit, s, h, weight):
    """The fit's poles plus a lightly damped pair where the residual is largest."""
    error = np.abs((fit(s) - h) * weight)
    kernel = np.ones(5) / 5.0
    k = int(np.argmax(np.convolve(error, kernel, mode="same")))
    beta = abs(s[k])
    new = np.array([-beta / 100.0 + 1j * beta])
    return np.concatenate([fit.poles, new])


# --------------------------------------------------------------------------- modal form

def modal_start(data, fit, delay, *, pole_pairs=None):
    """A vector fit as (Structure, theta): poles and in-band zeros, gain by least squares.

    ``pole_pairs``: a number of complex pole pairs asked for; real poles are then
    joined into (overdamped) pairs to make it up.
    """
    w0 = data.omega_ref
    poles = fit.poles * w0
    zeros = fit.zeros() * w0
    zeros = zeros[np.abs(zeros) <= ZERO_KEEP_FACTOR * TWO_PI * data.freq[-1]]
    pairs, real_poles = _factors(poles, stable=True)
    if pole_pairs is not None:
        pairs, real_poles = _join_real_poles(pairs, real_poles, pole_pairs)
    pole_pairs = pairs
    zero_pairs, real_zeros = _proper(*_factors(zeros, stable=False),
                                     2 * len(pole_pairs) + len(real_poles))
    structure, theta = Structure.join(1.0, delay, pole_pairs, real_poles, zero_pairs, real_zeros)
    theta[0] = best_gain(data, structure, theta)
    return structure, theta


def _factors(values, *, stable):
    """Pairs (f, zeta) and real corner frequencies of roots (one member per pair)."""
    values = np.asarray(values, complex)
    pairs, reals = [], []
    real = np.abs(values.imag) <= 1e-9 * np.maximum(np.abs(values), 1e-300)
    for v in values[real].real:
        if v != 0:
            reals.append(-v / TWO_PI)
    for v in _upper(values[~real]):
        w = abs(v)
        zeta = -v.real / w
        pairs.append((w / TWO_PI, max(zeta, 1e-7) if stable else zeta))
    return pairs, reals


def _proper(pairs, reals, n_poles):
    """Zero factors without the highest ones beyond the number of poles: a physical
    response is proper."""
    factors = sorted([(f, "pair", (f, z)) for f, z in pairs] + [(abs(f), "real", f)
                                                               for f in reals])
    kept_pairs, kept_reals, order = [], [], 0
    for _, kind, value in factors:
        order += 2 if kind == "pair" else 1
        if order > n_poles:
            break
        (kept_pairs if kind == "pair" else kept_reals).append(value)
    return kept_pairs, kept_reals


def _join_real_poles(pairs, reals, wanted):
    """(1 + s/a)(1 + s/b) is a pair with w = sqrt(ab), zeta = (a + b)/(2 sqrt(ab)) >= 1."""
    pairs, reals = list(pairs), sorted(reals)
    while len(pairs) < wanted and len(reals) >= 2:
        a, b = reals.pop(0), reals.pop(0)
        pairs.append((np.sqrt(a * b), (a + b) / (2.0 * np.sqrt(a * b))))
    return pairs, reals


def _upper(values):
    return values[values.imag > 0]


def best_gain(data, structure, theta):
    """The real K minimising the weighted error for the model's shape."""
    unit = theta.copy()
    unit[0] = 1.0
    g = rational.response(structure, unit, data.freq) / data.sigma
    y = data.h / data.sigma
    denominator = float(np.sum(np.abs(g) ** 2))
    if denominator == 0:
        raise FitError("the model shape is zero in the band", source=data.source)
    return float(np.real(np.vdot(g, y)) / denominator)


# --------------------------------------------------------------------------- ML

def specs_for(structure, theta, data, *, fit_delay=True):
    names = structure.names()
    f_high = float(data.freq[-1])
    specs = []
    for name, value in zip(names, theta):
        if name == "dc_gain":
            specs.append(ParameterSpec(name, value, "V/V", scale=abs(value) or 1.0))
        elif name == "delay":
            specs.append(ParameterSpec(name, value, "s", scale=1.0 / (TWO_PI * f_high),
                                       vary=fit_delay))
        elif name.startswith("mode") or name.startswith("real_pole"):
            value = max(value, MIN_POLE_VALUE)     # log-parametrised: stable by construction
            specs.append(ParameterSpec(name, value, "Hz" if name.endswith("freq") else "",
                                       scale=value, log=True))
        elif name.endswith("_zeta"):       # zero pair damping: either sign
            specs.append(ParameterSpec(name, value, "", scale=max(abs(value), 1e-3)))
        elif name.startswith("real_zero"):
            specs.append(ParameterSpec(name, value, "Hz", scale=abs(value)))
        else:
            specs.append(ParameterSpec(name, value, "Hz", scale=value, log=True))
    return specs


def refine(data, structure, theta, *, fit_delay=True, max_nfev=200, abandon=None,
           covariance=True, ftol=SEARCH_FTOL):
    """Maximum-likelihood refinement of every modal parameter (and the delay)."""
    root_two_over_sigma = np.sqrt(2.0) / data.sigma

    def evaluate(values):       # complex: real and imaginary parts are the residuals
        h, gradient = rational.log_response_gradient(structure, values, data.freq)
        return (h - data.h) * root_two_over_sigma, (h * root_two_over_sigma)[:, None] * gradient

    specs = specs_for(structure, theta, data, fit_delay=fit_delay)
    outcome = damped_gauss_newton_fit(evaluate, specs, source=data.source,
                                      what="modal FRF fit", max_nfev=max_nfev,
                                      abandon=abandon, covariance=covariance, ftol=ftol)
    return Candidate(structure, np.asarray(outcome.values, float), outcome.chi_square,
                     outcome, fit_delay)


# --------------------------------------------------------------------------- pruning

def score(candidate, data, kind="bic"):
    return criterion(candidate.chi_square, candidate.n_free(), len(data.freq),
                     noise_known=data.noise_known, kind=kind)


def removals(candidate, data, *, keep_pole_pairs=False):
    """(label, structure, theta) for every element or pole-zero dipole one could drop,
    weakest first (largest relative stderr of its frequency)."""
    structure, theta = candidate.structure, candidate.theta
    params = candidate.outcome.params
    gain, delay, pp, rp, zp, rz = structure.split(theta)

    def weakness(name):
        """Elements far outside the band first (ran away: worth nothing), then the
        others outside it, then those inside; each group by relative stderr (an
        undetermined one counts as 1e6)."""
        p = params[name]
        if _far_from_band(abs(p.value), data):
            return np.inf
        relative = 1e6 if p.stderr is None or p.value == 0 else abs(p.stderr / p.value)
        inside = data.freq[0] <= abs(p.value) <= data.freq[-1]
        return relative if inside else OUTSIDE_RANK + relative

    elements = ([("pole_pairs", i, f"mode{i + 1}_freq") for i in range(len(pp))]
                + [("real_poles", i, f"real_pole{i + 1}_freq") for i in range(len(rp))]
                + [("zero_pairs", i, f"zero{i + 1}_freq") for i in range(len(zp))]
                + [("real_zeros", i, f"real_zero{i + 1}_freq") for i in range(len(rz))])
    pieces = {"pole_pairs": pp, "real_poles": rp, "zero_pairs": zp, "real_zeros": rz}
    options = []
    for kind, i, name in elements:
        if not (keep_pole_pairs and kind == "pole_pairs"):
            options.append((weakness(name), [(kind, i)], name))
    for pole_kind, zero_kind in (("pole_pairs", "zero_pairs"), ("real_poles", "real_zeros")):
        if keep_pole_pairs and pole_kind == "pole_pairs":
            continue
        for i, j in _dipoles(_freqs(pieces[pole_kind]), _freqs(pieces[zero_kind])):
            label = f"{names_of(pole_kind, i)}+{names_of(zero_kind, j)}"
            options.append((max(weakness(names_of(pole_kind, i)),
                                weakness(names_of(zero_kind, j))),
                            [(pole_kind, i), (zero_kind, j)], label))
    above = [(kind, i) for kind, i, name in elements if kind in ("zero_pairs", "real_zeros")
             and abs(params[name].value) > data.freq[-1]]
    if len(above) > 1:      # zeros above the band trade with the delay together
        options.append((np.inf, above, "every zero above the band"))
    options.sort(key=lambda item: -item[0])
    out = []
    for rank, drop, label in options:
        kept = {k: np.delete(v, [i for kk, i in drop if kk == k], axis=0)
                for k, v in pieces.items()}
        kept, label = _keep_proper(kept, label)
        new_structure, new_theta = Structure.join(gain, delay, kept["pole_pairs"],
                                                  kept["real_poles"], kept["zero_pairs"],
                                                  kept["real_zeros"])
        starts = [new_theta]
        shift = sum(_delay_equivalent(kind, pieces[kind][i], data) for kind, i in drop)
        if shift and candidate.fit_delay:   # also start with its phase handed to the delay
            shifted = new_theta.copy()
            shifted[1] += shift
            starts.append(shifted)
        out.append((label, new_structure, starts, rank >= OUTSIDE_RANK))
    return out


def _keep_proper(kept, label):
    """Drop the highest zero factors while there are more zeros than poles: a
    physical response is proper."""
    while _n_zeros(kept) > _n_poles(kept):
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


def _n_poles(pieces):
    return 2 * len(pieces["pole_pairs"]) + len(pieces["real_poles"])


def _n_zeros(pieces):
    return 2 * len(pieces["zero_pairs"]) + len(pieces["real_zeros"])


def _delay_equivalent(kind, value, data):
    """The low-frequency group delay of a factor above the band, which the delay takes
    over when the factor is dropped (2 zeta / w for a pole pair, 1 / (2 pi f) for a
    real pole, the negative for zeros); 0 for a factor in the band."""
    freq, zeta = (value[0], value[1]) if np.ndim(value) else (value, 0.5)
    if abs(freq) <= data.freq[-1]:
        return 0.0
    delay = 2.0 * zeta / (TWO_PI * freq)
    return delay if kind in ("pole_pairs", "real_poles") else -delay


def _far_from_band(freq, data, factor=100.0):
    return not data.freq[0] / factor <= freq <= factor * data.freq[-1]


def names_of(kind, i):
    return {"pole_pairs": f"mode{i + 1}", "real_poles": f"real_pole{i + 1}",
            "zero_pairs": f"zero{i + 1}", "real_zeros": f"real_zero{i + 1}"}[kind] + "_freq"


def _freqs(piece):
    piece = np.asarray(piece, float)
    return np.abs(piece[:, 0] if piece.ndim == 2 else piece)


def _dipoles(pole_freqs, zero_freqs, ratio=1.5):
    """(pole, zero) index pairs whose frequencies lie within ``ratio`` of each other,
    each pole with its nearest zero."""
    pairs = []
    for i, f in enumerate(pole_freqs):
        if len(zero_freqs) == 0:
            break
        distance = np.abs(np.log(zero_freqs / f))
        j = int(np.argmin(distance))
        if distance[j] < np.log(ratio):
            pairs.append((i, j))
    return pairs


def _settled(data, trial):
    """A trial that won, refined further, with the covariance that ranks what to try
    next (the final refinement converges it fully)."""
    return refine(data, trial.structure, trial.theta, fit_delay=trial.fit_delay,
                  max_nfev=2 * TRIAL_NFEV)


def _best_trial(data, structure, starts, fit_delay, max_nfev, kind, to_beat):
    """The best of short refinements of ``structure`` from each start (gain refitted);
    a start still far from beating ``to_beat`` after a few steps is given up."""
    n_free = structure.n_params - (0 if fit_delay else 1)
    needed = chi_square_for(to_beat, n_free, len(data.freq), noise_known=data.noise_known,
                            kind=kind)
    best, best_score = None, np.inf
    for theta in starts:
        theta = theta.copy()
        theta[0] = best_gain(data, structure, theta)
        trial = refine(data, structure, theta, fit_delay=fit_delay, max_nfev=max_nfev,
                       abandon=(ABANDON_AFTER, ABANDON_FACTOR * needed), covariance=False)
        trial_score = score(trial, data, kind)
        if trial_score < best_score:
            best, best_score = trial, trial_score
        if best_score < to_beat:
            break                           # the next start is for when this one fails
    return best, best_score


def prune(data, candidate, *, kind="bic", keep_pole_pairs=False, max_failures=2,
          trial_nfev=TRIAL_NFEV):
    """Drop elements while the information criterion improves: every element outside
    the band, then the weakest inside until ``max_failures`` trials did not help."""
    best = score(candidate, data, kind)
    log = []
    while True:
        improved = False
        failures = 0
        for label, structure, starts, outside in removals(candidate, data,
                                                          keep_pole_pairs=keep_pole_pairs):
            trial, trial_score = _best_trial(data, structure, starts, candidate.fit_delay,
                                             trial_nfev, kind, best)
            log.append({"dropped": label, "criterion": trial_score, "accepted": trial_score < best})
            if trial_score < best:
                candidate, improved = _settled(data, trial), True
                best = score(candidate, data, kind)
                break
            failures += not outside     # every element outside the band gets its trial
            if failures >= max_failures:
                break
        if not improved:
            return candidate, log


def drop_cancelling_dipoles(data, candidate):
    """Remove pole pairs whose nearest zero pair does not differ from them
    significantly (frequency and damping jointly, see ``DIPOLE_WALD_LIMIT``): such
    a mode is not observable, whatever the criterion says about the noise it fits."""
    log = []
    while True:
        dipole = _cancelling_dipole(candidate)
        if dipole is None:
            return candidate, log
        i, j = dipole
        gain, delay, pp, rp, zp, rz = candidate.structure.split(candidate.theta)
        structure, theta = Structure.join(gain, delay, np.delete(pp, i, axis=0), rp,
                                          np.delete(zp, j, axis=0), rz)
        theta[0] = best_gain(data, structure, theta)
        candidate = refine(data, structure, theta, fit_delay=candidate.fit_delay)
        log.append({"dropped": f"mode{i + 1}+zero{j + 1} (indistinguishable: they cancel)",
                    "criterion": score(candidate, data), "accepted": True})


def _cancelling_dipole(candidate):
    outcome = candidate.outcome
    if outcome.covariance is None:
        return None
    _, _, pp, _, zp, _ = candidate.structure.split(candidate.theta)
    for i, j in _dipoles(_freqs(pp), _freqs(zp)):
        if _coincidence_statistic(outcome, f"mode{i + 1}", f"zero{j + 1}") < DIPOLE_WALD_LIMIT:
            return i, j
    return None


def _coincidence_statistic(outcome, pole, zero):
    """Wald statistic of 'pole pair = zero pair' (frequency and damping), with the
    full covariance: pole and zero estimates are strongly correlated, so their
    separate stderr say little about their difference."""
    names = [s.name for s in outcome.specs if s.vary]
    try:
        rows = [names.index(pole + "_freq"), names.index(pole + "_zeta"),
                names.index(zero + "_freq"), names.index(zero + "_zeta")]
    except ValueError:
        return np.inf
    values = np.asarray(outcome.values)[[s.vary for s in outcome.specs]][rows]
    contrast = np.array([[1.0, 0.0, -1.0, 0.0], [0.0, 1.0, 0.0, -1.0]])
    difference = contrast @ values
    covariance = contrast @ outcome.covariance[np.ix_(rows, rows)] @ contrast.T
    try:
        return float(difference @ np.linalg.solve(covariance, difference))
    except np.linalg.LinAlgError:
        return np.inf


def grow(data, candidate, *, kind="bic", max_rounds=3, trial_nfev=TRIAL_NFEV):
    """Add a pole pair where the residual is largest (alone, and with a zero pair
    beside it) while the criterion improves: modes a poor start missed."""
    best = score(candidate, data, kind)
    log = []
    for _ in range(max_rounds):
        f = _worst_frequency(data, candidate)
        accepted = None
        for label, extra_zero in (("pole pair", False), ("pole and zero pairs", True)):
            structure, theta = _with_pair(candidate, f, extra_zero)
            trial, trial_score = _best_trial(data, structure, [theta], candidate.fit_delay,
                                             trial_nfev, kind, best)
            kept = _near_band(trial.theta[2 * trial.structure.pole_pairs], data)
            log.append({"added": f"{label} at {f:.6g} Hz", "criterion": trial_score,
                        "accepted": kept and trial_score < best})
            if kept and trial_score < best:
                accepted, best = trial, trial_score
        if accepted is None:
            return candidate, log
        candidate = _settled(data, accepted)
        best = score(candidate, data, kind)
    return candidate, log


def _near_band(freq, data):
    """A grown pole pair counts only if it stays near the band (one that runs away
    to 0 or infinity just removes itself)."""
    return data.freq[0] / 2.0 <= freq <= 2.0 * data.freq[-1]


def _worst_frequency(data, candidate):
    error = np.abs((rational.response(candidate.structure, candidate.theta, data.freq)
                    - data.h) / data.sigma)
    smooth = np.convolve(error ** 2, np.ones(9) / 9.0, mode="same")
    return float(data.freq[int(np.argmax(smooth))])


def _with_pair(candidate, freq, with_zero, zeta=0.01):
    gain, delay, pp, rp, zp, rz = candidate.structure.split(candidate.theta)
    pp = np.vstack([pp, [[freq, zeta]]])
    if with_zero:
        zp = np.vstack([zp, [[freq * (1.0 + zeta), zeta]]])
    return Structure.join(gain, delay, pp, rp, zp, rz)
