"""Thermal tune: the spring constant of a cantilever from its thermal-noise spectrum.

The data flow reads top to bottom (physics.md section 6, docs/thermal.md)::

    input  -> one-sided PSD in m^2/Hz       (_as_spectrum: a ThermalSpectrum in V^2/Hz
                                             or m^2/Hz, a file, (freq, psd) arrays, an
                                             amplitude density, or a deflection time
                                             series through Welch)
           -> band around mode 1            (_find_peak, _auto_band_fit: grown in line
                                             widths by strip and k-stability tests)
           -> Whittle maximum likelihood    (_whittle_fit: Fisher scoring)
           -> uncertainties                 (_covariance: inverse Fisher information,
                                             sandwich form for correlated bins)
           -> ThermalCalibration            (params, report, to_dict, plot)

Model of the fitted band, in apparent (optical-lever) deflection::

    M(f) = floor + A / ((1 - x^2)^2 + (x/Q)^2),   x = f/f0,
    A = 2 beta k_B T / (pi k f0 Q)                (the DC level; the peak is A Q^2)

so the SHO area (pi/2) A f0 Q is beta k_B T / k: k = beta k_B T / <z*_1^2> with the
optical-lever factor beta (0.8174 for a rectangular lever with the spot at its end,
:data:`afmid.models.noise.RECTANGULAR_MODE1_FACTOR`).  The spring constant is a fit
parameter, so its stderr comes straight from the Fisher information.

Likelihood: a bin of an average of n periodograms is M chi^2(2n)/(2n), a Gamma(n,
M/n) variable, so -log L = n sum_k (S_k/M_k + ln M_k) + const (Whittle).  The
maximum does not depend on n; the information does (n sum_k g_k g_k^T with g_k the
gradient of ln M_k), so the number of averages must be known: from the argument,
the file's metadata, the Welch segments (time series), or else estimated from the
scatter of the bins (with a warning).
"""

from __future__ import annotations

import math
import re
from pathlib import Path
from typing import NamedTuple

import numpy as np

from .data import ThermalSpectrum, real_number
from .errors import DataError, FitError
from .fitting import FitResult, ParameterSpec, build_parameters
from .models.noise import (BOLTZMANN, RECTANGULAR_MODE1_FACTOR, V_SHAPED_MODE1_FACTOR,
                           sho_psd)
from .numbers import format_quantity
from .plotting import finish, frequency_scale, get_axes, quantity, si_scale
from .selection import Candidate, Selection
from .text_table import format_range, number, percent

__all__ = ["calibrate_thermal", "ThermalCalibration", "LEVER_FACTORS", "welch_spectrum",
           "LOW_Q_WARNING", "BAND_LINEWIDTHS", "BAND_STEPS", "MIN_BINS"]

# Optical-lever factor beta in k = beta k_B T / <z*_1^2>, by lever shape (physics.md
# section 6).  'deflection': a sensor of the true tip deflection (interferometer).
LEVER_FACTORS = {"rectangular": RECTANGULAR_MODE1_FACTOR, "v-shaped": V_SHAPED_MODE1_FACTOR,
                 "deflection": 0.9707}
LOW_Q_WARNING = 5.0         # below this Q (liquid) the SHO model is warned about
BAND_LINEWIDTHS = 10.0      # the fixed half-width (line widths f0/Q) of afmid <= 0.x;
                            # now one of the BAND_STEPS the automatic band grows through
BAND_STEPS = (1.25, 2.5, 5.0, 10.0, 20.0, 40.0, 80.0)   # half-widths tried, in f0/Q
BAND_MAX_RATIO = 4.0        # the band stays inside [f0/4, 4 f0] (mode 2 is at >= 6.3 f0)
BAND_TEST_P = 1e-3          # a strip is "not predicted" below this p-value
K_TEST_MAX_VARIANCE = 0.1 ** 2   # k-stability test only once ln k is known to 10 %
BAND_PASSES = 3             # self-consistency passes of the band rule (f0, Q -> band)
MIN_BINS = 20               # fewer bins in the band cannot determine 4 parameters
MAX_K_RELATIVE_STDERR = 0.5  # a k less certain than this is no calibration (noise)
MODE1_AREA_SHARE = 0.25     # peak finder: a maximum at 1/MODE2_RATIO of the largest
MODE2_RATIO = (5.5, 9.5)    # with this share of its area is mode 1 (see _find_peak)
PEAK_LIKELIHOOD_RATIO = 25.0  # SHO vs power-law background: ~3.7e-6 for chi^2(2)
_NAMES = ("f0", "Q", "spring_constant", "floor")


# =========================================================================== input

class _Spectrum:
    """What the fit needs: freq (Hz, > 0), psd (m^2/Hz) and how they were obtained."""

    def __init__(self, freq, psd, *, source, meta, input_unit, invols, invols_origin,
                 n_averages=None, n_origin=None, correlation=(), estimation=None,
                 notes=()):
        self.freq = np.asarray(freq, float)
        self.psd = np.asarray(psd, float)
        self.source = source
        self.meta = dict(meta or {})
        self.input_unit = input_unit
        self.invols = invols
        self.invols_origin = invols_origin
        self.n_averages = n_averages
        self.n_origin = n_origin
        self.correlation = np.asarray(correlation, float)   # rho_1, rho_2, ... of bins
        self.estimation = estimation
        self.notes = list(notes)


_SPECTRUM_UNITS = {"V^2/Hz": ("V", 1), "m^2/Hz": ("m", 1), "V/sqrt(Hz)": ("V", 2),
                   "m/sqrt(Hz)": ("m", 2)}
_TRACE_UNITS = ("m", "V")


def _check_finite(values, what, source):
    raw = np.asarray(values)
    if raw.dtype.kind not in "iuf":     # complex, text, booleans: no silent cast
        raise DataError(f"the {what} must be real numbers, got {raw.dtype} values",
                        source=source)
    values = raw.astype(float)
    bad = ~np.isfinite(values)
    if bad.any():
        first = int(np.argmax(bad))
        raise DataError(f"the {what} holds {int(bad.sum())} NaN or infinite value(s) "
                        f"(first at index {first})", source=source)
    return values


def _resolve_invols(kind, meta, invols, source):
    """(invols in m/V, origin) for data in volts; DataError naming the file otherwise."""
    if invols is not None:
        invols = real_number(invols, "invols (m/V)", source)
        if not invols > 0:
            raise DataError(f"invols must be a positive number in m/V, got {invols!r}",
                            source=source)
        if invols > 1e-3:
            raise DataError(f"invols {invols:g} m/V is implausible (InvOLS are ~1e-8 m/V: "
                            "pass metres per volt, e.g. 60e-9)", source=source)
        return float(invols), "argument"
    if meta.get("invols"):
        return float(meta["invols"]), "metadata"
    raise DataError(f"the {kind} is in volts and no InvOLS (deflection sensitivity) is "
                    "known: the file states none; pass invols= (m/V, e.g. 60e-9) or "
                    "--invols", source=source)


def _meta_averages(meta):
    """Number of averages stated by the file (meta['n_averages'] or a header item)."""
    if meta.get("n_averages"):
        return float(meta["n_averages"])
    for key, value in (meta.get("header") or {}).items():
        name = re.sub(r"[^a-z]", "", str(key).lower().rsplit(".", 1)[-1])
        if name in ("averages", "numberofaverages", "naverages", "average", "avg",
                    "averagecount", "nofaverages"):
            match = re.match(r"\s*([0-9]+(\.[0-9]*)?)", str(value))
            if match and float(match.group(1)) >= 1:
                return float(match.group(1))
    return None


def _as_spectrum(data, *, invols, unit, sample_rate, nperseg, source) -> _Spectrum:
    """Any accepted input -> one-sided PSD in m^2/Hz (DC bin dropped)."""
    if isinstance(data, (str, Path)):
        from .io import read_thermal
        data = read_thermal(data)
    if isinstance(data, ThermalSpectrum):
        source = source or data.source
        meta = dict(data.meta)
        freq = np.asarray(data.freq, float)
        psd = np.asarray(data.psd, float)
        if unit not in (None, data.unit):
            raise DataError(f"unit={unit!r} given for a spectrum stored in {data.unit}",
                            source=source)
        return _spectrum_in_metres(freq, psd, data.unit, meta, invols, source)
    if isinstance(data, tuple) and len(data) == 2:
        source = source or "(freq, psd) arrays"
        if unit not in _SPECTRUM_UNITS:
            raise DataError("(freq, psd) arrays need unit= one of "
                            f"{list(_SPECTRUM_UNITS)}", source=source)
        freq = _check_finite(data[0], "frequency", source)
        values = _check_finite(data[1], "spectrum", source)
        if freq.shape != values.shape or freq.ndim != 1:
            raise DataError(f"frequency and spectrum differ in shape ({freq.shape} vs "
                            f"{values.shape})", source=source)
        notes = []
        if _SPECTRUM_UNITS[unit][1] == 2:
            values = values ** 2
            notes.append(f"amplitude density {unit} squared to a PSD")
        psd_unit = _SPECTRUM_UNITS[unit][0] + "^2/Hz"
        spectrum = _spectrum_in_metres(freq, values, psd_unit, {"source": source}, invols,
                                       source)
        spectrum.notes[:0] = notes
        return spectrum
    array = np.asarray(data) if not isinstance(data, (dict, set)) else None
    if array is not None and array.ndim == 1 and array.dtype.kind in "fiu":
        return _trace_spectrum(array, sample_rate=sample_rate, unit=unit, invols=invols,
                               nperseg=nperseg, source=source or "deflection time series")
    raise DataError("calibrate_thermal takes a ThermalSpectrum, a file path, (freq, psd) "
                    "arrays with unit=, or a 1-D deflection time series with sample_rate= "
                    f"and unit=; got {type(data).__name__}"
                    + (f" of shape {array.shape}" if array is not None else ""),
                    source=source)


def _spectrum_in_metres(freq, psd, psd_unit, meta, invols, source):
    freq = _check_finite(freq, "frequency", source)
    psd = _check_finite(psd, "spectrum", source)
    if np.any(psd < 0):
        raise DataError("a power spectral density cannot be negative", source=source)
    keep = freq > 0
    freq, psd = freq[keep], psd[keep]
    if len(freq) < MIN_BINS or np.any(np.diff(freq) <= 0):
        raise DataError(f"a thermal spectrum needs at least {MIN_BINS} bins at increasing "
                        f"positive frequencies, got {len(freq)}", source=source)
    notes = []
    if psd_unit == "V^2/Hz":
        value, origin = _resolve_invols("spectrum", meta, invols, source)
        psd = psd * value ** 2
    else:
        value, origin = meta.get("invols"), "metadata" if meta.get("invols") else None
        if invols is not None:
            if value:
                psd = psd * (invols / value) ** 2
                notes.append(f"the spectrum in m^2/Hz was recalibrated from the file's "
                             f"InvOLS {value * 1e9:.4g} nm/V to {invols * 1e9:.4g} nm/V")
                value, origin = float(invols), "argument (recalibrated)"
            else:
                notes.append("invols was given but the spectrum is already in m^2/Hz with "
                             "an unknown InvOLS; it was not rescaled")
    n = _meta_averages(meta)
    return _Spectrum(freq, psd, source=source, meta=meta, input_unit=psd_unit, invols=value,
                     invols_origin=origin, n_averages=n, n_origin="metadata" if n else None,
                     notes=notes)


# --------------------------------------------------------------------------- time series

def _window_correlation(window, step, n_segments, lags=3):
    """(equivalent averages, rho_1..rho_lags) of a Welch average of Gaussian noise.

    Bins k and k+m of segments i and j share sum_n w_n w_{n+d} e^{-2 pi i m n/N}
    (d = (i-j) step); for a spectrum smooth on the scale of a few bins the
    covariance of the average is (1/K^2) sum_{i,j} |that|^2 / (sum w^2)^2.  Bin 0 gives
    the variance, 1/n_eff; the others the correlation of neighbouring bins
    (4/9 for adjacent Hann bins of one segment).
    """
    w = np.asarray(window, float)
    N = len(w)
    norm = float(w @ w) ** 2
    cov = np.zeros(lags + 1)
    m = np.arange(lags + 1)
    for d in range(n_segments):
        shift = d * step
        if shift >= N:
            break
        product = w[:N - shift] * w[shift:]
        phase = np.exp(-2j * np.pi * np.outer(m, np.arange(N - shift)) / N)
        c = np.abs(phase @ product) ** 2 / norm
        cov += (n_segments - d) * c * (1 if d == 0 else 2)
    cov /= n_segments ** 2
    return 1.0 / cov[0], cov[1:] / cov[0]


def welch_spectrum(trace, sample_rate, *, nperseg, noverlap=None, window="hann"):
    """One-sided PSD of a time series by Welch (density scaling) and how it was made.

    Returns (freq, psd in trace-unit^2/Hz, record): ``record`` gives the window, segment
    length and overlap, the number of segments, the resolution and the ENBW (Hz),
    and the equivalent number of independent averages (``n_averages``, overlap
    accounted for) with the correlation of neighbouring bins.  Density scaling divides
    by fs sum(w^2): the ENBW-correct normalisation, so that the PSD integrates to the
    variance; one-sided bins are doubled except at DC and Nyquist.
    """
    from scipy.signal import get_window, welch

    trace = np.asarray(trace, float)
    nperseg = int(min(nperseg, len(trace)))
    noverlap = nperseg // 2 if noverlap is None else int(noverlap)
    step = nperseg - noverlap
    n_segments = 1 + (len(trace) - nperseg) // step
    freq, psd = welch(trace, fs=sample_rate, window=window, nperseg=nperseg,
                      noverlap=noverlap, detrend="constant", scaling="density",
                      return_onesided=True)
    w = get_window(window, nperseg)
    n_eff, rho = _window_correlation(w, step, n_segments)
    record = {"method": "Welch (scipy.signal.welch)", "window": window, "nperseg": nperseg,
              "noverlap": noverlap, "n_segments": int(n_segments),
              "sample_rate_hz": float(sample_rate), "duration_s": len(trace) / sample_rate,
              "resolution_hz": sample_rate / nperseg,
              "enbw_hz": float(sample_rate * (w @ w) / w.sum() ** 2),
              "scaling": "density, one-sided (x2 except DC/Nyquist), divided by fs sum(w^2)",
              "n_averages": float(n_eff), "bin_correlation": [float(r) for r in rho]}
    return freq, psd, record


def _trace_spectrum(trace, *, sample_rate, unit, invols, nperseg, source):
    trace = _check_finite(trace, "time series", source)
    if sample_rate is None:
        raise DataError("a deflection time series needs sample_rate= (Hz)", source=source)
    sample_rate = real_number(sample_rate, "sample_rate (Hz)", source, minimum=0.0)
    if nperseg is not None and not (real_number(nperseg, "nperseg", source) >= 16):
        raise DataError(f"nperseg must be at least 16 samples, got {nperseg!r}", source=source)
    if unit not in _TRACE_UNITS:
        raise DataError(f"a deflection time series needs unit='m' or 'V', got {unit!r}",
                        source=source)
    if len(trace) < 16 * MIN_BINS:
        raise DataError(f"the time series has {len(trace)} samples; at least "
                        f"{16 * MIN_BINS} are needed", source=source)
    if unit == "V":
        invols_value, origin = _resolve_invols("time series", {}, invols, source)
        trace = trace * invols_value
    else:
        invols_value, origin = None, None
    notes = []
    if nperseg is None:
        # a first look at a coarse spectrum for the line width, then a resolution of a
        # tenth of it (coarser bins bias Q and k, physics.md section 6)
        coarse = 2 ** int(np.clip(np.floor(np.log2(len(trace) / 16)), 8, 20))
        f, p, _ = welch_spectrum(trace, sample_rate, nperseg=coarse)
        keep = f > 0
        try:
            peak = _find_peak(f[keep], p[keep], 16.0)
            target = peak["fwhm"] / 10.0
        except FitError:
            target = sample_rate / coarse
        nperseg = int(2 ** np.ceil(np.log2(sample_rate / target)))
        if nperseg > len(trace):
            nperseg = len(trace)
            notes.append(f"the record ({len(trace) / sample_rate:.3g} s) is too short for a "
                         "resolution of a tenth of the line width: one segment used")
    freq, psd, record = welch_spectrum(trace, sample_rate, nperseg=nperseg)
    keep = (freq > 0) & (freq < sample_rate / 2)
    return _Spectrum(freq[keep], psd[keep], source=source, meta={"source": source},
                     input_unit=f"time series ({unit})", invols=invols_value,
                     invols_origin=origin, n_averages=record["n_averages"], n_origin="welch",
                     correlation=record["bin_correlation"], estimation=record, notes=notes)


# =========================================================================== band

def _log_groups(freq, psd, n_averages, per_decade=40):
    """Means of the PSD in log-spaced groups of at least ~128/n bins (relative noise
    below 0.09, 0.04 decade): (centres, means)."""
    minimum = max(1, int(math.ceil(128.0 / max(n_averages, 1.0))))
    ratio = 10 ** (1.0 / per_decade)
    starts, i = [], 0
    while i < len(freq):
        starts.append(i)
        j = int(np.searchsorted(freq, freq[i] * ratio))
        i = max(j, i + minimum)
    starts = np.array(starts)
    if len(freq) - starts[-1] < minimum and len(starts) > 1:
        starts = starts[:-1]
    sums = np.add.reduceat(psd, starts)
    counts = np.diff(np.append(starts, len(freq)))
    centres = np.exp(np.add.reduceat(np.log(freq), starts) / counts)
    return centres, sums / counts


def _find_peak(freq, psd, n_averages):
    """The first flexural mode: the resonance with the largest excess area.

    The spectrum is averaged in log-spaced groups (enough bins each that the noise of
    a group is ~0.04 decade), local maxima standing 0.25 decade above both sides are
    candidates, and the one with the largest (excess x width) wins: mode 1 carries
    most of the thermal variance, and neither 1/f noise (no maximum) nor narrow
    electrical lines (little area) compete.  Returns f0, peak level, base level,
    full width at half height and the frequency below which 1/f noise rises.
    """
    from scipy.signal import find_peaks, peak_widths

    centres, means = _log_groups(freq, psd, n_averages)
    if len(centres) < 5 or np.any(means <= 0):
        raise FitError("the spectrum is too short or has empty bins: no resonance found")
    level = np.log10(means)
    padded = np.concatenate([[level[0] - 10], level, [level[-1] - 10]])
    peaks, props = find_peaks(padded, prominence=0.25)
    peaks = peaks - 1
    inside = (peaks > 0) & (peaks < len(level) - 1)
    peaks, prominence = peaks[inside], props["prominences"][inside]
    if len(peaks) == 0:
        raise FitError("no resonance peak found in the spectrum (no maximum standing "
                       "0.25 decade above its surroundings): pass band=(lo, hi) around "
                       "the first mode, or check that the file is a thermal spectrum")
    widths = peak_widths(level, peaks, rel_height=0.5,
                         prominence_data=(prominence, np.maximum(peaks - 1, 0),
                                          np.minimum(peaks + 1, len(level) - 1)))[0]
    excess = means[peaks] * (1.0 - 10 ** -prominence)
    area = excess * centres[peaks] * np.maximum(widths, 1.0)
    # mode 1: the largest area, unless a maximum at 1/MODE2_RATIO of its frequency holds
    # at least MODE1_AREA_SHARE of that area: a beam's mode 2 (6.3 f1 in air, up to ~9 f1
    # in liquid) shows ~0.3 of mode 1's apparent variance, so the noise of a few
    # averages can make it look the largest
    best = int(np.argmax(area))
    ratio = centres[peaks[best]] / centres[peaks]
    below = np.flatnonzero((ratio >= MODE2_RATIO[0]) & (ratio <= MODE2_RATIO[1])
                           & (area >= MODE1_AREA_SHARE * area[best]))
    if len(below):
        best = int(below[np.argmax(area[below])])
    coarse = centres[peaks[best]]
    # refine on the bins: smoothed with a running mean of ~16/n bins (at least 3, so
    # that one high bin does not set the height); the width from the excess area,
    # 2 area / (pi height) for a Lorentzian, which noise does not shorten
    near = (freq > coarse / 1.6) & (freq < coarse * 1.6)
    f, s = freq[near], psd[near]
    w = max(3, int(math.ceil(16.0 / max(n_averages, 1.0))))
    smooth = np.convolve(s, np.ones(w) / w, mode="same") if len(s) > 3 * w else s
    top = int(np.argmax(smooth[w:-w])) + w if len(smooth) > 2 * w + 1 else int(np.argmax(smooth))
    f0, height = float(f[top]), float(smooth[top])
    above = (centres > f0) & (centres < 3 * f0)
    base = float(means[above].min()) if above.any() else float(means[-1])
    df = np.gradient(f) if len(f) > 1 else np.ones(1)
    area = float(np.sum(np.clip(s - base, 0.0, None) * df))
    fwhm = 2.0 * area / (np.pi * max(height - base, 1e-300))
    resolution = float(np.median(np.diff(freq)))
    fwhm = float(np.clip(fwhm, 2.0 * resolution, 2.0 * f0))
    # 1/f noise: the groups below the peak fall (by more than a factor 2) to a
    # minimum; its knee is the first group within a factor 2 of that minimum
    below = centres < f0
    one_over_f = 0.0
    if below.sum() >= 2:
        low = means[below]
        if low[0] > 2.0 * low.min():
            one_over_f = float(centres[below][int(np.argmax(low <= 2.0 * low.min()))])
    return {"f0": f0, "height": height, "base": base, "fwhm": fwhm, "one_over_f": one_over_f}


def _band_edges(freq, f0, Q, w_lo, w_hi):
    """The band f0/(1 + w_lo/Q) .. f0 (1 + w_hi/Q): w half-widths in line widths f0/Q
    on a log-symmetric scale (f0 -+ w f0/Q for w << Q, never below 0 for low Q), within
    [f0/BAND_MAX_RATIO, BAND_MAX_RATIO f0] and the data."""
    lo = max(f0 / (1.0 + w_lo / Q), f0 / BAND_MAX_RATIO, float(freq[0]))
    hi = min(f0 * (1.0 + w_hi / Q), f0 * BAND_MAX_RATIO, float(freq[-1]))
    return float(lo), float(hi)


class _Fit(NamedTuple):
    """A Whittle fit on the bins f, S of the band lo..hi."""
    lo: float
    hi: float
    f: np.ndarray
    S: np.ndarray
    theta: np.ndarray
    value: float
    M: np.ndarray
    G: np.ndarray


def _fit_bins(freq, psd, lo, hi, theta, c, source):
    inside = (freq >= lo) & (freq <= hi)
    f, S = freq[inside], psd[inside]
    theta = np.array(theta, float)
    if not np.all(_model_and_gradient(theta, f, c)[0] > 0):
        theta[3] = 0.0          # a negative floor from a narrower band: restart it at 0
    theta, value, M, G = _whittle_fit(f, S, c, theta, source=source)
    return _Fit(lo, hi, f, S, theta, value, M, G)


def _start_problem(fit, spectrum):
    """Why a band cannot start the growth ('' if it can): the tests that follow
    extrapolate its fit linearly, which needs k known to 10 % and a floor not
    significantly negative (a floor the band does not pin swings the prediction)."""
    cov = _covariance(fit.G, _bin_variance(fit, spectrum.n_averages),
                      np.asarray(spectrum.correlation, float))
    if cov is None or not cov[2, 2] <= K_TEST_MAX_VARIANCE:
        return "k not pinned to 10 % in this band"
    scale = float(np.median(fit.M))     # the floor is internal in SI, scaled here
    if fit.theta[3] < -2.0 * math.sqrt(max(cov[3, 3], 0.0)) or fit.theta[3] < -0.5 * scale:
        return "floor significantly negative in this band"
    return ""


def _log_k_variance(fit, spectrum):
    cov = _covariance(fit.G, _bin_variance(fit, spectrum.n_averages),
                      np.asarray(spectrum.correlation, float))
    return float(cov[2, 2]) if cov is not None and cov[2, 2] > 0 else math.inf


def _k_stable(narrow, wide, spectrum):
    """(p, z): is the change of ln k from the narrower to the wider band noise?  For
    nested bands Var(difference) = var_narrow - var_wide (at least a tenth of
    var_narrow, so nearly equal bands are not over-tested)."""
    from scipy.stats import norm

    v_n, v_w = _log_k_variance(narrow, spectrum), _log_k_variance(wide, spectrum)
    if not v_n <= K_TEST_MAX_VARIANCE:  # the narrower band barely determines k: its
        return 1.0, 0.0                 # Gaussian stderr is no yardstick yet
    sigma = math.sqrt(max(v_n - v_w, 0.1 * v_n))
    z = float((wide.theta[2] - narrow.theta[2]) / sigma)
    return float(2.0 * norm.sf(abs(z))), z


def _bin_variance(fit, n):
    """Var(S/M) per bin: the measured scatter about the fit, at least 1/n."""
    u = fit.S / fit.M - 1.0
    measured = float(np.mean(u ** 2) * len(u) / max(len(u) - 4, 1))
    return max(measured, 1.0 / n) if n else measured


def _strip_test(fit, f, S, c, variance, rho):
    """Does ``fit`` (made on a narrower band) predict the bins f, S just outside it?

    The strip is cut into up to 4 groups of consecutive bins; their mean ratios
    S/M - 1 have covariance diag(noise) + Gbar C Gbar^T (bin noise with the window's
    correlation, plus the narrower fit's parameter uncertainty C propagated through
    the mean gradient Gbar of ln M), and X = rbar^T Sigma^-1 rbar is chi^2(groups)
    when the model holds there.  Returns (X, p, mean ratio).
    """
    from scipy.stats import chi2

    M, G = _model_and_gradient(fit.theta, f, c)
    if not np.all(M > 0):       # a negative floor the narrower band did not pin down:
        return 0.0, 1.0, math.nan   # it predicts nothing there, so nothing disagrees
    ratio = S / M
    groups = np.array_split(np.arange(len(f)), int(np.clip(len(f) // 10, 1, 4)))
    rbar = np.array([ratio[g].mean() - 1.0 for g in groups])
    gbar = np.array([G[g].mean(axis=0) for g in groups])
    noise = np.array([variance / len(g) * (1.0 + 2.0 * sum(
        r * (1.0 - j / len(g)) for j, r in enumerate(rho, start=1) if j < len(g)))
        for g in groups])
    cov = _covariance(fit.G, variance, rho)
    sigma = np.diag(noise) + (gbar @ cov @ gbar.T if cov is not None else 0.0)
    try:
        statistic = float(rbar @ np.linalg.solve(sigma, rbar))
    except np.linalg.LinAlgError:
        return math.inf, 0.0, float(ratio.mean())
    return statistic, float(chi2.sf(statistic, len(groups))), float(ratio.mean())


def _band_name(freq, f0, Q, i_lo, i_hi):
    lo, hi = _band_edges(freq, f0, Q, BAND_STEPS[i_lo], BAND_STEPS[i_hi])
    return (f"-{BAND_STEPS[i_lo]:g}/+{BAND_STEPS[i_hi]:g} line widths, "
            f"{lo:.6g}-{hi:.6g} Hz")


def _grow_band(spectrum, f0, Q, theta, c):
    """One pass of the band rule at the given f0, Q (docs/thermal.md, "Band").

    Start at the narrowest step that holds MIN_BINS bins and fits; then, each side on
    its own, double the half-width while the strip it adds is predicted by the fit on
    the narrower band (:func:`_strip_test`, p >= BAND_TEST_P).  A side stops at the
    first strip that disagrees (1/f noise, a second mode, a non-SHO peak), at the cap
    [f0/BAND_MAX_RATIO, BAND_MAX_RATIO f0], at the data's edge or at the last step.
    Returns (the fits along the path as (i_lo, i_hi, fit), candidates, stop reasons).
    """
    freq, psd, source = spectrum.freq, spectrum.psd, spectrum.source
    rho = np.asarray(spectrum.correlation, float)
    candidates, path = [], []
    for i in range(len(BAND_STEPS)):
        lo, hi = _band_edges(freq, f0, Q, BAND_STEPS[i], BAND_STEPS[i])
        count = int(np.count_nonzero((freq >= lo) & (freq <= hi)))
        name = _band_name(freq, f0, Q, i, i)
        if count < MIN_BINS:
            candidates.append(Candidate(name, None, False, f"{count} bins (< {MIN_BINS})"))
            continue
        try:
            start = _fit_bins(freq, psd, lo, hi, theta, c, source)
        except FitError as exc:
            candidates.append(Candidate(name, None, False, f"fit failed: {exc.reason}"))
            continue
        problem = _start_problem(start, spectrum)
        if problem and i < len(BAND_STEPS) - 1:
            candidates.append(Candidate(name, None, False, problem))
            theta = start.theta
            continue
        path.append((i, i, start))
        candidates.append(Candidate(name, 0.0, True, f"start: narrowest band that fits "
                                                     f"and pins k and the floor ({count} bins)"))
        break
    if not path:
        raise FitError(f"no resonance resolved: no band around the peak found near "
                       f"{f0:.5g} Hz holds {MIN_BINS} bins and fits (a noise spike, or a "
                       "resolution too coarse for the resonance); pass band=(lo, hi)",
                       source=source)
    i_lo, i_hi, fit = path[0]
    stops = {}
    while len(stops) < 2:
        trial = {"low": i_lo, "high": i_hi}
        notes, scores = [], []
        for side in ("low", "high"):
            if side in stops:
                continue
            j = trial[side] + 1
            if j >= len(BAND_STEPS):
                stops[side] = f"the last step (±{BAND_STEPS[-1]:g} line widths)"
                continue
            old = _band_edges(freq, f0, Q, BAND_STEPS[i_lo], BAND_STEPS[i_hi])
            new = _band_edges(freq, f0, Q, BAND_STEPS[j], BAND_STEPS[j])
            k = 0 if side == "low" else 1
            if abs(new[k] - old[k]) <= 1e-9 * old[k]:
                stops[side] = ("the data's edge" if new[k] in (freq[0], freq[-1])
                               else f"the cap f0{'/' if k == 0 else ' x '}{BAND_MAX_RATIO:g}")
                continue
            strip = ((freq >= new[0]) & (freq < old[0]) if k == 0
                     else (freq > old[1]) & (freq <= new[1]))
            if not strip.any():
                trial[side] = j
                continue
            _, p, mean = _strip_test(fit, freq[strip], psd[strip], c,
                                     _bin_variance(fit, spectrum.n_averages), rho)
            where = (f"{side} strip {format_range(freq[strip][0], freq[strip][-1], 'Hz', 5)}: "
                     f"p = {number(p, 2)}, mean S/M {number(mean, 3)}")
            score = -math.log10(max(p, 1e-300))
            if p < BAND_TEST_P:
                stops[side] = f"the strip it would add disagrees ({where})"
                candidates.append(Candidate(
                    _band_name(freq, f0, Q, j if k == 0 else i_lo, j if k == 1 else i_hi),
                    score, False, f"not predicted by the narrower fit: {where}"))
            else:
                trial[side] = j
                scores.append(score)
                notes.append(where)
        if (trial["low"], trial["high"]) == (i_lo, i_hi):
            break
        grown = _grow_step(spectrum, f0, Q, fit, (i_lo, i_hi), (trial["low"], trial["high"]),
                           c, candidates, stops, max(scores, default=0.0), "; ".join(notes))
        if grown is None:
            break
        i_lo, i_hi, fit = grown
        path.append(grown)
    return path, candidates, stops


def _grow_step(spectrum, f0, Q, fit, current, trial, c, candidates, stops, score, note):
    """Fit the grown band and keep it only if k did not move beyond noise
    (:func:`_k_stable`, p >= BAND_TEST_P); when both sides grew and k moved, each side
    is tried alone.  Returns (i_lo, i_hi, fit) or None (both sides stopped)."""
    freq, psd = spectrum.freq, spectrum.psd
    options = [trial]
    if trial[0] != current[0] and trial[1] != current[1]:
        options += [(trial[0], current[1]), (current[0], trial[1])]
    for option in options:
        lo, hi = _band_edges(freq, f0, Q, BAND_STEPS[option[0]], BAND_STEPS[option[1]])
        name = _band_name(freq, f0, Q, *option)
        try:
            wide = _fit_bins(freq, psd, lo, hi, fit.theta, c, spectrum.source)
        except FitError as exc:
            candidates.append(Candidate(name, None, False, f"fit failed: {exc.reason}"))
            continue
        p, z = _k_stable(fit, wide, spectrum)
        if p >= BAND_TEST_P:
            for k, side in enumerate(("low", "high")):
                if option[k] == current[k] and trial[k] != current[k]:
                    stops[side] = (f"k moving by {z:+.1f} sigma when both sides grew to "
                                   f"{_band_name(freq, f0, Q, *trial)}")
            candidates.append(Candidate(name, score, True, note + f"; k moved {z:+.2f} sigma"))
            return option[0], option[1], wide
        candidates.append(Candidate(name, -math.log10(max(p, 1e-300)), False,
                                    f"k moved {z:+.1f} sigma from the narrower band"))
    for k, side in enumerate(("low", "high")):
        if trial[k] != current[k]:
            stops[side] = "k moving beyond noise (or a failed fit) on the grown band"
    return None


def _auto_band_fit(spectrum, peak, Q0, c):
    """The band rule iterated to self-consistency: f0 and Q (hence the line width
    that sets the band) are taken from the previous pass's fit until the chosen band
    no longer moves (at most BAND_PASSES passes)."""
    freq = spectrum.freq
    f0, Q = peak["f0"], Q0
    theta, previous = None, None
    for attempt in range(BAND_PASSES):
        if theta is None:
            lo, hi = _band_edges(freq, f0, Q, BAND_STEPS[0], BAND_STEPS[0])
            inside = (freq >= lo) & (freq <= hi)
            theta = _start(peak, Q0, freq[inside], spectrum.psd[inside], c)
        path, candidates, stops = _grow_band(spectrum, f0, Q, theta, c)
        i_lo, i_hi, fit = path[-1]
        new_f0, new_Q = np.exp(fit.theta[:2])
        # settled: the refit f0, Q put the chosen steps' edges within 1 % of the band
        # used, or the same steps were chosen twice running
        settled = (np.allclose(_band_edges(freq, new_f0, new_Q, BAND_STEPS[i_lo],
                                           BAND_STEPS[i_hi]), (fit.lo, fit.hi), rtol=1e-2)
                   or previous == (i_lo, i_hi))
        if settled or attempt == BAND_PASSES - 1:
            break
        f0, Q, theta, previous = new_f0, new_Q, fit.theta, (i_lo, i_hi)
    reason = (f"grown to -{BAND_STEPS[i_lo]:g}/+{BAND_STEPS[i_hi]:g} line widths f0/Q "
              f"(f0 {f0:.6g} Hz, Q {Q:.4g}, pass {attempt + 1}"
              + ("" if settled else ", not settled: the last pass's band is used")
              + f"); low side stopped by {stops.get('low', '?')}; high side stopped by "
              f"{stops.get('high', '?')}")
    selection = Selection(
        "fit band", _band_name(freq, f0, Q, i_lo, i_hi),
        "widest band grown from f0 -+ 1.25 line widths f0/Q by doubling each side's "
        "half-width while the added strip follows the fit on the narrower band "
        f"(chi-square of its group means, p >= {BAND_TEST_P:g}) and k stays within noise "
        f"of it (nested-fit difference, p >= {BAND_TEST_P:g}), within "
        f"[f0/{BAND_MAX_RATIO:g}, {BAND_MAX_RATIO:g} f0] and the data; score -log10 p of "
        "the strip test",
        reason, tuple(candidates))
    steps = {"steps": (i_lo, i_hi), "f0": float(f0), "Q": float(Q), "stops": stops}
    return _BandFit(fit.lo, fit.hi, "automatic", fit.f, fit.S, fit.theta, fit.value, fit.M,
                    fit.G, selection, steps)


# =========================================================================== fit

def _model_and_gradient(theta, f, c):
    """M and d ln M / d(ln f0, ln Q, ln k, floor) at internal theta (floor in SI)."""
    f0, Q, k = np.exp(theta[:3])
    floor = theta[3]
    x = f / f0
    x2 = x * x
    D = (1.0 - x2) ** 2 + x2 / Q ** 2
    A = c / (k * f0 * Q)
    sho = A / D
    M = floor + sho
    G = np.empty((len(f), 4))
    G[:, 0] = -sho - sho / D * (4.0 * x2 * (1.0 - x2) - 2.0 * x2 / Q ** 2)
    G[:, 1] = -sho + 2.0 * sho * x2 / (Q ** 2 * D)
    G[:, 2] = -sho
    G[:, 3] = 1.0
    return M, G / M[:, None]


def _whittle(theta, f, S, c):
    M, G = _model_and_gradient(theta, f, c)
    if not np.all(M > 0) or not np.all(np.isfinite(M)):
        return np.inf, M, G
    r = S / M
    return float(np.sum(r + np.log(M))), M, G


def _whittle_fit(f, S, c, start, *, source, max_iter=200):
    """Minimise sum(S/M + ln M) by Fisher scoring with Levenberg damping.

    The Fisher scoring step solves (G^T G + lambda diag) dtheta = G^T (S/M - 1), with G
    the gradient of ln M: Gauss-Newton for the Whittle likelihood.  The floor is
    scaled by the data level; it may go negative as long as M > 0 in the band.
    """
    scale = np.array([1.0, 1.0, 1.0, max(float(np.median(S)), 1e-300)])
    theta = np.asarray(start, float)
    value, M, G = _whittle(theta, f, S, c)
    if not np.isfinite(value):
        raise FitError("the Whittle fit cannot start (model not positive)", source=source)
    damping, converged = 1e-3, False
    for iteration in range(max_iter):
        Gs = G * scale
        u = S / M - 1.0
        gram, grad = Gs.T @ Gs, Gs.T @ u
        diag = np.diag(np.diag(gram))
        accepted = False
        while damping < 1e12:
            try:
                step = np.linalg.solve(gram + damping * diag, grad) * scale
            except np.linalg.LinAlgError:
                damping *= 10
                continue
            biggest = np.max(np.abs(step[:3]))
            if biggest > 0.5:         # at most a factor e^0.5 per step in f0, Q, k
                step = step * (0.5 / biggest)
            trial = theta + step
            with np.errstate(all="ignore"):
                new, M_new, G_new = _whittle(trial, f, S, c)
            if np.isfinite(new) and new <= value:
                accepted = True
                drop = value - new
                theta, value, M, G = trial, new, M_new, G_new
                damping = max(damping / 10, 1e-9)
                break
            damping *= 10
        if not accepted:
            converged = True        # no descent direction left: at the minimum
            break
        if drop < 1e-10 * len(f) and np.all(np.abs(step[:3]) < 1e-9):
            converged = True
            break
        if drop < 1e-12 * len(f):
            converged = True
            break
    if not converged:
        raise FitError(f"the Whittle fit did not converge in {max_iter} iterations",
                       source=source)
    if not np.all(np.isfinite(theta)):
        raise FitError("the Whittle fit produced non-finite values", source=source)
    return theta, value, M, G


def _banded_sum(G, rho):
    """sum_{k,l} rho_{|k-l|} g_k g_l^T for rho_0 = 1 and the given rho_1, rho_2, ..."""
    total = G.T @ G
    for m, r in enumerate(rho, start=1):
        if m >= len(G) or r == 0:
            continue
        cross = G[:-m].T @ G[m:]
        total = total + r * (cross + cross.T)
    return total


def _covariance(G, variance, rho):
    """Sandwich covariance of the internal parameters, H^-1 B H^-1, or None.

    H = G^T G (the Fisher information per unit n), B = variance * sum rho g g^T with
    variance = Var(S/M) = 1/n for independent bins, when it is exactly the inverse
    Fisher information H^-1 / n.
    """
    H = G.T @ G
    try:
        Hinv = np.linalg.inv(H)
    except np.linalg.LinAlgError:
        return None
    if not np.all(np.isfinite(Hinv)):
        return None
    cov = variance * Hinv @ _banded_sum(G, rho) @ Hinv
    return 0.5 * (cov + cov.T)


def _empirical_correlation(u, max_lag=50):
    """rho_1.. of the bin ratios S/M - 1, up to the first lag that is not significant."""
    u = u - u.mean()
    norm = float(u @ u)
    limit = 2.0 / np.sqrt(len(u))
    rho = []
    for m in range(1, min(max_lag, len(u) // 4) + 1):
        r = float(u[:-m] @ u[m:]) / norm
        if abs(r) < limit:
            break
        rho.append(r)
    return np.array(rho)


# =========================================================================== entry point

def calibrate_thermal(spectrum_or_trace, *, temperature=None, invols=None, factor=None,
                      lever="rectangular", band=None, n_averages=None, sample_rate=None,
                      unit=None, nperseg=None, source=None) -> "ThermalCalibration":
    """The spring constant of a cantilever from its thermal noise (mode 1, SHO + floor).

    ``spectrum_or_trace``: a :class:`afmid.ThermalSpectrum` (V^2/Hz or m^2/Hz; the
    readers square amplitude densities), a path read with :func:`afmid.read_thermal`,
    a tuple ``(freq, values)`` with ``unit=`` 'V^2/Hz', 'm^2/Hz', 'V/sqrt(Hz)' or
    'm/sqrt(Hz)', or a 1-D deflection time series with ``sample_rate=`` (Hz) and
    ``unit=`` 'm' or 'V' (its PSD is estimated by :func:`welch_spectrum` with a
    resolution of a tenth of the line width unless ``nperseg`` is given).

    ``temperature`` (K) and ``invols`` (m/V, needed for data in volts) come from the
    argument, else the file's metadata, else a :class:`DataError` naming the file.
    ``factor``: the optical-lever factor beta of k = beta k_B T/<z*_1^2>; default
    from ``lever`` ('rectangular' 0.8174, 'v-shaped' 0.764, 'deflection' 0.9707 for a
    sensor of the true tip deflection).  ``band``: (lo, hi) in Hz, else chosen around
    the first mode by a stated rule: grown in line widths f0/Q from f0 -+ 1.25 f0/Q
    while the added strips follow the narrower fit and k stays within noise, inside
    [f0/4, 4 f0], iterated on the fitted f0, Q; recorded in ``.selection``, with the
    band sensitivity in ``.band_sensitivity`` and where the fit disagrees in
    ``.misfit`` (docs/thermal.md).  ``n_averages``: periodograms averaged per bin; default from
    the metadata, the Welch segments, or estimated from the scatter (warned).

    Raises :class:`DataError` for unusable input (missing temperature or InvOLS,
    NaN, too few bins) and :class:`FitError` when no resonance is found or the fit
    fails.
    """
    spectrum = _as_spectrum(spectrum_or_trace, invols=invols, unit=unit,
                            sample_rate=sample_rate, nperseg=nperseg, source=source)
    source = spectrum.source
    warnings = list(spectrum.notes)
    temperature, temperature_origin = _resolve_temperature(temperature, spectrum.meta, source)
    factor, lever = _resolve_factor(factor, lever, source)
    _apply_n_averages(spectrum, n_averages, warnings)
    c = 2.0 * factor * BOLTZMANN * temperature / np.pi    # the DC level A = c/(k f0 Q)
    fit = _fit_mode1(spectrum, band, c)
    u = fit.S / fit.M - 1.0
    _estimate_n_averages(spectrum, u, warnings)
    uncertainty = _uncertainties(fit.G, u, spectrum.n_averages, spectrum.correlation,
                                 warnings)
    # accepted only now, on the final (possibly widened) stderr: a noise "peak" whose
    # Fisher stderr looked small but whose scatter widens it is no resonance
    _check_resolved(fit, uncertainty, spectrum, source)
    misfit = _misfit(fit.f, u, spectrum.n_averages)
    if uncertainty.widened:
        warnings.append(_misfit_warning(misfit))
    sensitivity = _band_sensitivity(spectrum, fit, uncertainty, c, warnings)
    uncertainty = _with_band_systematic(uncertainty, sensitivity, fit.theta)
    params, fisher_stderr = _parameters(fit.theta, uncertainty, warnings)
    resolution = float(np.median(np.diff(fit.f)))
    warnings += _diagnostics(fit.theta, resolution)
    return _build_result(spectrum, fit, uncertainty, params, u, resolution,
                         warnings=warnings, temperature=temperature,
                         temperature_origin=temperature_origin, factor=factor,
                         lever=lever, fisher_stderr=fisher_stderr,
                         band_sensitivity=sensitivity, misfit=misfit)


# --------------------------------------------------------------------------- steps

class _BandFit(NamedTuple):
    """The Whittle fit of mode 1 in its final band [lo, hi] (f, S: the bins there)."""
    lo: float
    hi: float
    band_origin: str
    f: np.ndarray
    S: np.ndarray
    theta: np.ndarray
    value: float
    M: np.ndarray
    G: np.ndarray
    selection: Selection | None = None
    steps: dict | None = None     # automatic band: chosen steps, the f0, Q they used


class _Uncertainty(NamedTuple):
    """Covariances in the internal parameters: ``cov`` is used for the stderr,
    ``fisher_cov`` is the model's own (reported alongside when the scatter widened
    ``cov``)."""
    cov: np.ndarray | None
    fisher_cov: np.ndarray | None
    basis: str
    dispersion: float
    rho_data: np.ndarray
    widened: bool = False


def _physical(theta):
    """f0, Q, k and floor (SI) from the internal (ln f0, ln Q, ln k, floor)."""
    f0, Q, k = np.exp(theta[:3])
    return f0, Q, k, float(theta[3])


def _apply_n_averages(spectrum, n_averages, warnings):
    """Let a given n_averages override the spectrum's (and say so when it replaces
    the Welch estimate)."""
    if n_averages is None:
        return
    n_averages = real_number(n_averages, "n_averages", spectrum.source)
    if not n_averages > 0:
        raise DataError(f"n_averages must be positive, got {n_averages!r}",
                        source=spectrum.source)
    if spectrum.n_origin == "welch":
        warnings.append(f"n_averages={n_averages:g} given overrides the Welch estimate "
                        f"{spectrum.n_averages:.3g}")
    spectrum.n_averages, spectrum.n_origin = float(n_averages), "argument"


def _fit_mode1(spectrum, band, c):
    """Choose the band (given, or automatic around the first mode) and fit in it."""
    freq, psd, source = spectrum.freq, spectrum.psd, spectrum.source
    n_guess = spectrum.n_averages or 1.0
    if band is None:
        try:
            peak = _find_peak(freq, psd, n_guess)
        except FitError as exc:     # name the file
            raise FitError(exc.reason, source=source) from None
        Q0 = max(peak["f0"] / peak["fwhm"], 0.7)
        return _auto_band_fit(spectrum, peak, Q0, c)
    lo, hi = _check_band(band, freq, source)
    inside = (freq >= lo) & (freq <= hi)
    if inside.sum() < MIN_BINS:
        raise DataError(f"the band {lo:g}-{hi:g} Hz holds {int(inside.sum())} bins; at "
                        f"least {MIN_BINS} are needed", source=source)
    f, S = freq[inside], psd[inside]
    peak = _band_peak(f, S, n_guess, source, (lo, hi))
    Q0 = max(peak["f0"] / peak["fwhm"], 0.7)
    try:
        fit = _fit_bins(freq, psd, lo, hi, _start(peak, Q0, f, S, c), c, source)
    except FitError as exc:
        raise FitError(f"no resonance resolved in the band {lo:.5g}-{hi:.5g} Hz "
                       f"({exc.reason}); pass band=(lo, hi) around the first mode or "
                       "check the spectrum", source=source) from None
    return _BandFit(lo, hi, "given", fit.f, fit.S, fit.theta, fit.value, fit.M, fit.G)


def _check_resolved(fit, uncertainty, spectrum, source):
    """FitError unless the band holds a resonance that pins k down.

    The rule (docs/thermal.md): the fitted f0 lies inside the band; the relative
    stderr of k, from the final covariance (after any widening to the measured
    scatter), is at most MAX_K_RELATIVE_STDERR; and the SHO beats a peakless
    power-law background c f^-b in the same band by a likelihood-ratio statistic of
    at least PEAK_LIKELIHOOD_RATIO.  Pure white or 1/f noise fails the last two.
    """
    f0, Q, _, _ = _physical(fit.theta)
    if not fit.lo < f0 < fit.hi:
        raise FitError(f"no resonance found: the fitted resonance {f0:.5g} Hz lies outside "
                       f"the band {fit.lo:.5g}-{fit.hi:.5g} Hz", source=source)
    cov = uncertainty.cov
    relative = (float(np.sqrt(cov[2, 2])) if cov is not None and cov[2, 2] > 0
                else math.inf)
    if relative > MAX_K_RELATIVE_STDERR:
        raise FitError(f"no resonance resolved: the best SHO ({f0:.4g} Hz, Q {Q:.3g}) "
                       f"leaves k uncertain by {100 * relative:.0f} % (more than "
                       f"{100 * MAX_K_RELATIVE_STDERR:.0f} %); pass band=(lo, hi) around the "
                       "first mode or check the spectrum", source=source)
    statistic = _peak_likelihood_ratio(fit, spectrum, uncertainty)
    if statistic < PEAK_LIKELIHOOD_RATIO:
        raise FitError(f"no resonance found: the best SHO ({f0:.4g} Hz, Q {Q:.3g}) fits the "
                       f"band {fit.lo:.5g}-{fit.hi:.5g} Hz no better than a peakless "
                       f"power-law background (likelihood ratio {statistic:.3g} < "
                       f"{PEAK_LIKELIHOOD_RATIO:g}): the spectrum looks like noise there",
                       source=source)


def _peak_likelihood_ratio(fit, spectrum, uncertainty):
    """2 n_eff (-log L of the background - -log L of SHO + floor), Whittle, in the band.

    n_eff is the number of averages divided by the measured over-dispersion and by
    the variance inflation of the window's bin correlation, so that neither extra
    scatter nor correlated bins make noise look significant.
    """
    background = _power_law_whittle(fit.f, fit.S)
    rho = np.asarray(spectrum.correlation, float)
    inflation = 1.0 + 2.0 * float(np.sum(rho ** 2))
    n_eff = spectrum.n_averages / max(uncertainty.dispersion, 1.0) / inflation
    return float(2.0 * n_eff * (background - fit.value))


def _power_law_whittle(f, S, iterations=50):
    """Minimum of sum(S/M + ln M) over M = exp(a - b ln(f/f_g)) (Newton; convex in a, b)."""
    x = -np.log(f / np.exp(np.mean(np.log(f))))
    design = np.column_stack([np.ones_like(x), x])
    theta = np.array([np.log(np.mean(S)), 0.0])

    def value(t):
        eta = design @ t
        with np.errstate(over="ignore"):
            return float(np.sum(S * np.exp(-eta) + eta))

    current = value(theta)
    for _ in range(iterations):
        r = S * np.exp(-(design @ theta))
        grad = design.T @ (1.0 - r)
        hess = (design * r[:, None]).T @ design
        step = np.linalg.lstsq(hess, -grad, rcond=None)[0]
        for _ in range(30):         # halve until the value drops (convex: it will)
            trial = value(theta + step)
            if trial <= current:
                break
            step = step / 2
        if not trial <= current:
            break
        theta, drop, current = theta + step, current - trial, trial
        if drop < 1e-12 * len(f):
            break
    return current


def _estimate_n_averages(spectrum, u, warnings):
    """When nothing states the number of averages, take it from the scatter of the
    bin ratios u = S/M - 1 about the fit (Var u = 1/n), rounded once it is >= 1."""
    if spectrum.n_averages is not None:
        return
    n_bins = len(u)
    n_est = 1.0 / float(np.mean(u ** 2) * n_bins / (n_bins - 4))
    spectrum.n_averages = float(max(1, round(n_est))) if n_est > 0.75 else n_est
    spectrum.n_origin = "estimated"
    warnings.append(f"the number of averages is not stated: {spectrum.n_averages:g} "
                    f"assumed from the scatter of the bins about the fit "
                    f"(1/Var(S/M) = {n_est:.3g}); pass n_averages= if known")


def _uncertainties(G, u, n, rho_model, warnings):
    """The Fisher covariance for n averages and the window's bin correlation, widened
    to the measured scatter and correlation when the data do not follow the assumed
    chi-square statistics (more scatter than n implies, or unexpected correlation)."""
    n_bins = len(u)
    fisher_cov = _covariance(G, 1.0 / n, rho_model)
    dispersion = float(n * np.mean(u ** 2) * n_bins / (n_bins - 4))
    rho_data = _empirical_correlation(u)
    cov, basis = fisher_cov, _fisher_basis(n, rho_model)
    tolerance = 3.0 * np.sqrt((2.0 + 6.0 / n) / n_bins)
    expected = np.zeros(len(rho_data))
    expected[:min(len(rho_model), len(rho_data))] = rho_model[:len(rho_data)]
    correlated = bool(len(rho_data)) and np.any(np.abs(rho_data - expected)
                                                > 3.0 / np.sqrt(n_bins))
    if dispersion > 1.0 + tolerance or correlated:
        empirical = _covariance(G, dispersion / n, rho_data if correlated else rho_model)
        if (empirical is not None and fisher_cov is not None and empirical[2, 2] > 0
                and fisher_cov[2, 2] > 0):
            widen = np.sqrt(empirical[2, 2] / fisher_cov[2, 2])
            if widen > 1.0:    # only ever widen: a lucky draw does not shrink the stderr
                cov = empirical
                basis = ("sandwich covariance with the scatter and bin correlation "
                         "measured about the fit (the data do not follow the assumed "
                         "chi-square statistics)")
                warnings.append(_scatter_warning(dispersion, n, correlated, rho_data, widen))
    elif dispersion < 1.0 - tolerance:
        warnings.append(f"the bins scatter only {dispersion:.3g}x the variance that {n:g} "
                        "averages imply: more averages (or a smoothed spectrum) than "
                        "assumed; the stderr may be too large")
    return _Uncertainty(cov, fisher_cov, basis, dispersion, rho_data, cov is not fisher_cov)


def _fisher_basis(n, rho_model):
    if not len(rho_model):
        return ("inverse Fisher information of the Whittle likelihood, "
                f"{n:.4g} averages, independent bins")
    return ("Whittle Fisher information in sandwich form for the window's bin "
            f"correlation ({', '.join(f'{r:.3f}' for r in rho_model)}), "
            f"{n:.4g} equivalent averages")


def _scatter_warning(dispersion, n, correlated, rho_data, widen):
    return (f"the bins scatter {dispersion:.3g}x the variance that {n:g} averages "
            f"imply" + (f", and neighbouring bins are correlated (lag-1 "
                        f"{rho_data[0]:.2f})" if correlated else "") +
            f": the model misfits or the averages/window are not as assumed; the "
            f"stderr use the measured scatter (k stderr x{widen:.2f})")


def _parameters(theta, uncertainty, warnings):
    """The SI parameters with their stderr, and the Fisher stderr alone."""
    f0, Q, k, floor = _physical(theta)
    jac = np.array([f0, Q, k, 1.0])     # d(SI)/d(internal): ln f0, ln Q, ln k, floor
    cov_si = None if uncertainty.cov is None else uncertainty.cov * np.outer(jac, jac)
    fisher_si = (None if uncertainty.fisher_cov is None
                 else uncertainty.fisher_cov * np.outer(jac, jac))
    specs = [ParameterSpec("f0", f0, "Hz", min=0.0), ParameterSpec("Q", Q, "", min=0.0),
             ParameterSpec("spring_constant", k, "N/m", min=0.0),
             ParameterSpec("floor", floor, "m^2/Hz")]
    param_warnings = []
    params = build_parameters(specs, [f0, Q, k, floor], cov_si, warnings=param_warnings)
    warnings += param_warnings
    return params, _fisher_stderr(fisher_si)


def _diagnostics(theta, resolution):
    """Warnings about a fit that converged but may still mislead."""
    f0, Q, _, floor = _physical(theta)
    out = []
    if resolution > f0 / (5.0 * Q):
        out.append(f"the resolution {resolution:.3g} Hz is coarser than f0/(5Q) = "
                   f"{f0 / (5 * Q):.3g} Hz: the bins average over the peak, which biases "
                   "Q and k (physics.md section 6); use a finer spectrum")
    if Q < LOW_Q_WARNING:
        out.append(f"Q = {Q:.3g} < {LOW_Q_WARNING:g} (liquid?): the simple harmonic "
                   "oscillator is a poor model of a lever in a viscous fluid (its damping "
                   "and added mass depend on frequency), so k may be off by 10-30 %; "
                   "prefer a hydrodynamic (Sader) model or a reference lever")
    if floor < 0:
        out.append(f"the fitted floor is negative ({floor:.3g} m^2/Hz): the band holds "
                   "too little of the white background to fix it")
    return out


# --------------------------------------------------------------------------- band checks

def _band_sensitivity(spectrum, fit, uncertainty, c, warnings):
    """k, Q and f0 refitted on the band one step narrower and one step wider on each
    side (a factor 2 in half-width, within the caps), as force fits' range_sensitivity.

    A change of k is flagged (``beyond``) and warned about when it exceeds both the
    stated stderr of k and 3 sigma of the difference of nested fits,
    sqrt(|var_other - var|): then the band, not noise, moves k by more than the
    uncertainty says.  {} for a given band.
    """
    if fit.steps is None:
        return {}
    freq, psd = spectrum.freq, spectrum.psd
    f0, Q = fit.steps["f0"], fit.steps["Q"]
    i_lo, i_hi = fit.steps["steps"]
    k = float(np.exp(fit.theta[2]))
    var = float(uncertainty.cov[2, 2]) if uncertainty.cov is not None else math.nan
    stated = k * math.sqrt(var) if var > 0 else math.nan
    out = {}
    last = len(BAND_STEPS) - 1
    for label, step in (("narrower", -1), ("wider", +1)):
        j_lo, j_hi = (min(max(i + step, 0), last) for i in (i_lo, i_hi))
        lo, hi = _band_edges(freq, f0, Q, BAND_STEPS[j_lo], BAND_STEPS[j_hi])
        if np.allclose((lo, hi), (fit.lo, fit.hi), rtol=1e-9):
            continue
        if np.count_nonzero((freq >= lo) & (freq <= hi)) < MIN_BINS:
            continue
        try:
            other = _fit_bins(freq, psd, lo, hi, fit.theta, c, spectrum.source)
        except FitError:
            out[label] = {"band_hz": [lo, hi], "failed": True}
            continue
        cov = _covariance(other.G, _bin_variance(other, spectrum.n_averages),
                          np.asarray(spectrum.correlation, float))
        var_other = float(cov[2, 2]) if cov is not None else math.nan
        f0_o, Q_o, k_o, _ = _physical(other.theta)
        sigma = k * math.sqrt(abs(var_other - var)) if math.isfinite(var_other) else math.nan
        beyond = bool(abs(k_o - k) > stated and abs(k_o - k) > 3.0 * sigma)
        out[label] = {"band_hz": [lo, hi], "spring_constant": k_o,
                      "spring_constant_stderr": k_o * math.sqrt(var_other)
                      if var_other > 0 else None,
                      "Q": Q_o, "f0": f0_o, "k_change": k_o / k - 1.0,
                      "Q_change": Q_o / float(np.exp(fit.theta[1])) - 1.0,
                      "noise_sigma": sigma / k if math.isfinite(sigma) else None,
                      "beyond": beyond}
        if beyond:
            warnings.append(
                f"k changes by {100 * (k_o / k - 1):+.1f} % (Q by "
                f"{100 * out[label]['Q_change']:+.1f} %) on the {label} band "
                f"{lo:.5g}-{hi:.5g} Hz, more than its stated stderr "
                f"({100 * stated / k:.2g} %) and than noise explains "
                f"({abs(k_o - k) / sigma:.1f} sigma): the model does not describe the "
                "band's edges, and the band systematics exceed the stated uncertainty")
    return out


def _with_band_systematic(uncertainty, sensitivity, theta):
    """Add the largest flagged band change of k to its variance (in quadrature): a
    result whose k moves with the band beyond noise states that in its stderr."""
    changes = [abs(math.log1p(s["k_change"])) for s in sensitivity.values()
               if s.get("beyond")]
    if not changes or uncertainty.cov is None:
        return uncertainty
    cov = uncertainty.cov.copy()
    cov[2, 2] += max(changes) ** 2
    return uncertainty._replace(cov=cov, basis=uncertainty.basis + "; k's variance "
                                f"includes the band sensitivity ({100 * max(changes):.2g} %) "
                                "in quadrature")


def _misfit(f, u, n, sub_bands=8):
    """Where the fit disagrees with the data: the excess chi-square n sum u^2 - N by
    sub-band of equal bin count, and the run of same-sign residuals u = S/M - 1 whose
    mean is most significant (chi-square n (sum u)^2 / L of its mean shift)."""
    n = float(n)
    total_excess = float(n * np.sum(u ** 2) - len(u))
    rows = []
    for g in np.array_split(np.arange(len(u)), min(sub_bands, max(len(u) // 5, 1))):
        chi = float(n * np.sum(u[g] ** 2))
        rows.append({"band_hz": [float(f[g[0]]), float(f[g[-1]])], "bins": int(len(g)),
                     "chi_square": chi, "excess": chi - len(g),
                     "mean_ratio": float(1.0 + u[g].mean())})
    sign = np.sign(u)
    cuts = np.flatnonzero(np.diff(sign) != 0) + 1
    best, best_score = None, -1.0
    for run in np.split(np.arange(len(u)), cuts):
        score = float(n * u[run].sum() ** 2 / len(run))
        if score > best_score:
            best, best_score = run, score
    worst = max(rows, key=lambda r: r["excess"])
    return {"sub_bands": rows, "total_excess": total_excess, "worst_band_hz": worst["band_hz"],
            "worst_share": (worst["excess"] / total_excess if total_excess > 0 else None),
            "run_hz": [float(f[best[0]]), float(f[best[-1]])], "run_bins": int(len(best)),
            "run_mean_ratio": float(1.0 + u[best].mean()), "run_chi_square": best_score}


def _misfit_warning(misfit):
    worst = max(misfit["sub_bands"], key=lambda r: r["excess"])
    share = misfit["worst_share"]
    side = "above" if worst["mean_ratio"] > 1 else "below"
    return (f"the spectrum disagrees with the SHO + floor most at "
            f"{format_range(*worst['band_hz'], 'Hz')} (excess chi-square "
            f"{number(worst['excess'])}" + (f", {100 * share:.0f} % of the total" if share else "")
            + f"; data {side} the model there on average, mean S/M "
            f"{number(worst['mean_ratio'], 3)}); "
            f"largest run of same-sign residuals {format_range(*misfit['run_hz'], 'Hz')} "
            f"({misfit['run_bins']} bins, mean S/M {number(misfit['run_mean_ratio'], 3)}): "
            "a shoulder, a second peak or a background "
            "the model lacks")


def _build_result(spectrum, fit, uncertainty, params, u, resolution, *, warnings,
                  temperature, temperature_origin, factor, lever, fisher_stderr,
                  band_sensitivity=None, misfit=None):
    n, n_bins = spectrum.n_averages, len(fit.f)
    f0, Q, _, _ = _physical(fit.theta)
    record = n / resolution     # T_record = n/df: the precision limit (docs/thermal.md)
    floor_relative = float(np.sqrt(Q / (np.pi * f0 * record)))
    return ThermalCalibration(
        params, units={"f0": "Hz", "Q": "", "spring_constant": "N/m", "floor": "m^2/Hz"},
        residual=np.sqrt(n) * u, n_points=n_bins, n_varys=4,
        chi_square=float(n * np.sum(u ** 2)), chi_square_unit="",
        residual_unit="sqrt(n) (S/M - 1)", warnings=warnings,
        data_range={"band_hz": [float(fit.lo), float(fit.hi)], "bins": n_bins,
                    "band_origin": fit.band_origin},
        method="Whittle maximum likelihood (Gamma-distributed bins)",
        message=f"Whittle -log L / n = {fit.value:.8g}", source=spectrum.source,
        temperature=temperature, temperature_origin=temperature_origin,
        invols=spectrum.invols, invols_origin=spectrum.invols_origin, factor=factor,
        lever=lever, n_averages=n, n_averages_origin=spectrum.n_origin,
        input_unit=spectrum.input_unit, estimation=spectrum.estimation,
        vendor=_vendor_values(spectrum.meta), stderr_basis=uncertainty.basis,
        dispersion=uncertainty.dispersion,
        bin_correlation=[float(r) for r in uncertainty.rho_data[:5]],
        fisher_stderr=fisher_stderr, precision_floor=floor_relative,
        band_sensitivity=band_sensitivity, misfit=misfit,
        selection=[fit.selection] if fit.selection is not None else [],
        freq=fit.f, psd=fit.S, context=_log_groups(spectrum.freq, spectrum.psd, n,
                                                    per_decade=60))


def _fisher_stderr(cov):
    if cov is None:
        return {}
    var = np.diag(cov)
    return {name: (float(np.sqrt(v)) if v > 0 else None) for name, v in zip(_NAMES, var)}


def _resolve_temperature(temperature, meta, source):
    if temperature is not None:
        temperature = real_number(temperature, "temperature (K)", source)
        if not 0 < temperature < 1000:
            raise DataError(f"temperature must be in kelvin (0-1000 K), got {temperature!r}",
                            source=source)
        return float(temperature), "argument"
    if meta.get("temperature"):
        return float(meta["temperature"]), "metadata"
    raise DataError("no temperature: the file states none; pass temperature= in kelvin "
                    "(e.g. 298.15) or --temperature", source=source)


def _resolve_factor(factor, lever, source):
    if factor is not None:
        factor = real_number(factor, "optical-lever factor", source)
        if not 0 < factor <= 2:
            raise DataError(f"the optical-lever factor must be in (0, 2], got {factor!r}",
                            source=source)
        return float(factor), lever if _close_to_lever(factor, lever) else "custom"
    if lever not in LEVER_FACTORS:
        raise DataError(f"lever must be one of {list(LEVER_FACTORS)}, got {lever!r}",
                        source=source)
    return LEVER_FACTORS[lever], lever


def _close_to_lever(factor, lever):
    return lever in LEVER_FACTORS and abs(LEVER_FACTORS[lever] - factor) < 1e-6


def _check_band(band, freq, source):
    try:
        lo, hi = (float(v) for v in band)
    except (TypeError, ValueError):
        raise DataError(f"band must be (lo, hi) in Hz, got {band!r}", source=source) from None
    if not (np.isfinite(lo) and np.isfinite(hi) and 0 <= lo < hi):
        raise DataError(f"band must be 0 <= lo < hi (Hz), got {band!r}", source=source)
    if hi <= freq[0] or lo >= freq[-1]:
        raise DataError(f"the band {lo:g}-{hi:g} Hz lies outside the spectrum "
                        f"({freq[0]:g}-{freq[-1]:g} Hz)", source=source)
    return lo, hi


def _band_peak(f, S, n, source, band):
    """Start values inside a given band; FitError when the band holds no peak."""
    w = max(1, int(math.ceil(16.0 / max(n, 1.0))))
    smooth = np.convolve(S, np.ones(w) / w, mode="same") if w > 1 and len(S) > 3 * w else S
    edge = max(w, 2)
    top = int(np.argmax(smooth))
    interior = smooth[edge:-edge]
    if top < edge or top >= len(S) - edge or smooth[top] < 1.5 * min(
            smooth[:edge].mean(), smooth[-edge:].mean()) or len(interior) == 0:
        raise FitError(f"no resonance peak inside the band {band[0]:g}-{band[1]:g} Hz (the "
                       "spectrum is highest at an edge or flat there)", source=source)
    f0, height = float(f[top]), float(smooth[top])
    base = float(min(smooth[:edge].mean(), smooth[-edge:].mean()))
    half = base + 0.5 * (height - base)
    right = np.nonzero(smooth[top:] < half)[0]
    left = np.nonzero(smooth[:top][::-1] < half)[0]
    hi = f[top + right[0]] if len(right) else f[-1]
    lo = f[top - 1 - left[0]] if len(left) else f[0]
    return {"f0": f0, "height": height, "base": base,
            "fwhm": float(max(hi - lo, 2 * (f[1] - f[0]))), "one_over_f": 0.0}


def _start(peak, Q0, f, S, c):
    """Start values: f0 at the peak, Q from the half-height width, the floor from the
    band's edges, k from the peak height above the floor (peak = A Q^2)."""
    f0 = peak["f0"]
    edges = np.concatenate([S[:max(3, len(S) // 20)], S[-max(3, len(S) // 20):]])
    floor = 0.5 * float(min(np.median(edges), peak["base"]))
    height = max(peak["height"] - floor, 1e-3 * peak["height"])
    A = height / Q0 ** 2
    k = c / (A * f0 * Q0)
    return np.array([np.log(f0), np.log(Q0), np.log(k), floor])


def _vendor_values(meta):
    """The instrument's own fit stated in the header: spring constant, f0, Q."""
    from .io.metadata import normalise_key
    from .io.table import split_value_unit
    from .units import try_parse_unit

    out = {}
    if meta.get("spring_constant"):
        out["spring_constant"] = float(meta["spring_constant"])
    for key, value in (meta.get("header") or {}).items():
        name, _ = normalise_key(str(key))
        number, unit_text = split_value_unit(str(value))
        if number is None:
            continue
        if name in ("f", "f0", "frequency", "resonancefrequency", "peakfrequency") \
                and "f0" not in out:
            unit = try_parse_unit(unit_text) if unit_text else None
            if unit is not None and unit.quantity == "frequency":
                out["f0"] = float(unit.to_si(number))
        elif name in ("q", "qfactor", "qualityfactor") and "Q" not in out:
            out["Q"] = float(number)
        elif name == "correctionfactor" and not unit_text:
            out["correction_factor"] = float(number)
    return out


# =========================================================================== result

class ThermalCalibration(FitResult):
    """A thermal-tune calibration: k_c, f0, Q and the floor of mode 1, with stderr.

    ``params`` (lmfit, SI): ``f0`` (Hz), ``Q``, ``spring_constant`` (N/m) and ``floor``
    (white background, m^2/Hz of apparent deflection), each with its stderr from the
    Fisher information of the Whittle likelihood (``stderr_basis`` says which form)
    and their correlations.  Also: ``band`` (Hz), ``n_averages`` and where it came from,
    ``temperature`` (K), ``invols`` (m/V, None for spectra already in metres),
    ``factor`` (optical-lever beta) and ``lever``, ``estimation`` (the Welch record
    for time-series input), ``vendor`` (the instrument's own fit found in the header)
    and ``warnings``.  ``selection`` records how an automatic band was chosen (every
    band tried); ``band_sensitivity`` holds k, Q, f0 refitted one step narrower and
    wider (``k_change``, ``Q_change``, ``beyond``: beyond the stated uncertainty);
    ``misfit`` the excess chi-square by sub-band and the largest same-sign run.
    ``freq``/``psd`` are the fitted bins (m^2/Hz); ``model(f)`` evaluates the fit.
    """

    kind = "thermal_calibration"
    title = "Thermal calibration"

    _EXTRA = ("temperature", "temperature_origin", "invols", "invols_origin", "factor",
              "lever", "n_averages", "n_averages_origin", "input_unit", "estimation",
              "vendor", "stderr_basis", "dispersion", "bin_correlation", "fisher_stderr",
              "precision_floor", "band_sensitivity", "misfit")

    def __init__(self, params, *, temperature, factor, n_averages, temperature_origin="",
                 invols=None, invols_origin=None, lever="rectangular", n_averages_origin="",
                 input_unit="", estimation=None, vendor=None, stderr_basis="",
                 dispersion=None, bin_correlation=(), fisher_stderr=None,
                 precision_floor=None, band_sensitivity=None, misfit=None, freq=(), psd=(),
                 context=((), ()), **base):
        super().__init__(params, **base)
        self.temperature = float(temperature)
        self.temperature_origin = temperature_origin
        self.invols = None if invols is None else float(invols)
        self.invols_origin = invols_origin
        self.factor = float(factor)
        self.lever = lever
        self.n_averages = float(n_averages)
        self.n_averages_origin = n_averages_origin
        self.input_unit = input_unit
        self.estimation = None if estimation is None else dict(estimation)
        self.vendor = dict(vendor or {})
        self.stderr_basis = stderr_basis
        self.dispersion = dispersion
        self.bin_correlation = list(bin_correlation)
        self.fisher_stderr = dict(fisher_stderr or {})
        self.precision_floor = precision_floor
        self.band_sensitivity = dict(band_sensitivity or {})
        self.misfit = dict(misfit or {})
        self.freq = np.asarray(freq, float)
        self.psd = np.asarray(psd, float)
        self.context = (np.asarray(context[0], float), np.asarray(context[1], float))

    # ------------------------------------------------------------------ numbers

    @property
    def spring_constant(self) -> float:
        return float(self.params["spring_constant"].value)

    @property
    def spring_constant_stderr(self):
        return self.params["spring_constant"].stderr

    @property
    def f0(self) -> float:
        return float(self.params["f0"].value)

    @property
    def Q(self) -> float:
        return float(self.params["Q"].value)

    @property
    def floor(self) -> float:
        """White background, m^2/Hz (apparent deflection)."""
        return float(self.params["floor"].value)

    @property
    def floor_volts(self):
        """The floor in V^2/Hz (None without an InvOLS)."""
        return None if not self.invols else self.floor / self.invols ** 2

    @property
    def band(self) -> tuple:
        return tuple(self.data_range.get("band_hz", ()))

    @property
    def mode_variance(self) -> float:
        """<z*_1^2> (m^2): the area of the SHO term, factor k_B T / k."""
        return self.factor * BOLTZMANN * self.temperature / self.spring_constant

    def model(self, freq) -> np.ndarray:
        """The fitted PSD (m^2/Hz) at ``freq`` (Hz)."""
        return sho_psd(np.asarray(freq, float), self.f0, self.Q,
                       self.spring_constant / self.factor, self.temperature, self.floor)

    # ------------------------------------------------------------------ text

    def _header_items(self):
        items = super()._header_items()
        items.append(("band", f"{format_range(*self.band, 'Hz')} "
                              f"({self.data_range.get('band_origin')}, {self.n_points} bins)"))
        items.append(("input", self.input_unit))
        items.append(("averages", f"{_count(self.n_averages)} ({self.n_averages_origin})"))
        items.append(("temperature", f"{format_quantity(self.temperature, None, 'K', 5)} "
                                     f"({self.temperature_origin})"))
        items.append(("invols", "not needed (spectrum in m^2/Hz)" if self.invols is None
                      else f"{format_quantity(self.invols, None, 'm/V', 5)} "
                           f"({self.invols_origin})"))
        items.append(("optical-lever factor", f"{number(self.factor)} ({self.lever})"))
        items.append(("stderr", self.stderr_basis))
        return items

    def _extra_report_lines(self):
        k, sk = self.spring_constant, self.spring_constant_stderr
        f0, q = self.params["f0"], self.params["Q"]
        floor = (f"    floor = {number(self.floor)} m²/Hz (amplitude "
                 f"{_amplitude(self.floor, 'm')}/√Hz")
        if self.floor_volts:
            floor += (f"; {number(self.floor_volts)} V²/Hz, "
                      f"{_amplitude(self.floor_volts, 'V')}/√Hz")
        lines = ["[[Calibration]]",
                 f"    k_c = {format_quantity(k, sk, 'N/m')}"
                 + (f" ({percent(sk / k, digits=2)})" if sk else " (stderr not estimated)"),
                 f"    f0 = {format_quantity(f0.value, f0.stderr, 'Hz')}, "
                 f"Q = {format_quantity(q.value, q.stderr)}",
                 floor + ")",
                 f"    <z*_1^2> = {number(self.mode_variance)} m² (rms "
                 f"{_amplitude(self.mode_variance, 'm')}; k = {number(self.factor)} k_B T / "
                 "<z*_1^2>)"]
        if self.precision_floor:
            lines.append(f"    expected precision sqrt(Q/(pi f0 T_record)) = "
                         f"{percent(self.precision_floor, digits=2)}")
        if self.invols:
            lines.append("    an InvOLS error e gives a k error of about -2e (k ~ 1/InvOLS^2)")
        if self.estimation:
            e = self.estimation
            lines.append(f"[[Spectrum estimate]] {e['method']}, {e['window']} window, "
                         f"{e['nperseg']} samples/segment, overlap {e['noverlap']}, "
                         f"{e['n_segments']} segments, resolution "
                         f"{format_quantity(e['resolution_hz'], None, 'Hz')}, ENBW "
                         f"{format_quantity(e['enbw_hz'], None, 'Hz')}, "
                         f"{_count(e['n_averages'])} equivalent averages")
        lines += self._band_lines()
        lines += self._vendor_lines()
        return lines

    def _vendor_lines(self):
        """[[Instrument's own fit in the header]]: the file's k, f0, Q against afmid's."""
        if not self.vendor:
            return []
        lines = ["[[Instrument's own fit in the header]]"]
        for name, mine, unit in (("spring_constant", self.spring_constant, "N/m"),
                                 ("f0", self.f0, "Hz"), ("Q", self.Q, "")):
            if name in self.vendor:
                theirs = self.vendor[name]
                lines.append(f"    {name}: {format_quantity(theirs, None, unit, 5)} (afmid/file = "
                             f"{number(mine / theirs)})")
        if "correction_factor" in self.vendor:
            stated = self.vendor["correction_factor"]
            lines.append(f"    correction factor stated: {number(stated)}"
                         f" (afmid's factor {number(self.factor)}; for a vendor that multiplies "
                         "k by it, like JPK, the ratio of the factors alone is "
                         f"{number(self.factor / stated)})")
        return lines

    def _band_lines(self):
        """[[Band sensitivity]] and [[Misfit]] blocks (empty when not computed)."""
        lines = []
        if self.band_sensitivity:
            lines.append("[[Band sensitivity]] (k, Q refitted one step narrower / wider)")
            for label, s in self.band_sensitivity.items():
                band = format_range(*s["band_hz"], "Hz")
                if s.get("failed"):
                    lines.append(f"    {label} {band}: the fit failed")
                    continue
                noise = s.get("noise_sigma")
                change = {name: percent(s[f"{name}_change"], digits=2, signed=True)
                          for name in ("k", "Q")}
                lines.append(f"    {label} {band}: k {change['k']}, Q {change['Q']}"
                             + (f" (noise explains ±{percent(noise, digits=2)})" if noise else "")
                             + (" BEYOND the stated uncertainty" if s.get("beyond") else ""))
        if self.misfit and self.misfit.get("sub_bands"):
            m = self.misfit
            worst = max(m["sub_bands"], key=lambda r: r["excess"])
            lines.append("[[Misfit]] (excess chi-square n sum(S/M-1)^2 - bins, by sub-band)")
            lines.append(f"    worst {format_range(*worst['band_hz'], 'Hz')}: excess "
                         f"{number(worst['excess'])} of {number(m['total_excess'])}, mean S/M "
                         f"{number(worst['mean_ratio'])}; largest same-sign run "
                         f"{format_range(*m['run_hz'], 'Hz')} ({m['run_bins']} bins, "
                         f"mean S/M {number(m['run_mean_ratio'])})")
        return lines

    # ------------------------------------------------------------------ export

    def _extra_to_dict(self, data) -> dict:
        out = {name: getattr(self, name) for name in self._EXTRA}
        out["spring_constant_n_per_m"] = self.spring_constant
        out["spring_constant_stderr_n_per_m"] = self.spring_constant_stderr
        if data:
            out.update(freq=self.freq, psd=self.psd, context_freq=self.context[0],
                       context_psd=self.context[1])
        return out

    @classmethod
    def _extra_from_dict(cls, params, base, data):
        extra = {name: data.get(name) for name in cls._EXTRA}
        return cls(params, freq=data.get("freq") or (), psd=data.get("psd") or (),
                   context=(data.get("context_freq") or (), data.get("context_psd") or ()),
                   **extra, **base)

    # ------------------------------------------------------------------ figure

    def plot(self, ax=None):
        """Amplitude spectral density with the fit band shaded and the SHO + floor fit.

        Drawn as sqrt(PSD) in m/√Hz with an engineering prefix (pm/√Hz), the unit
        noise floors are quoted in, on log axes; the frequency in kHz above 10 kHz.

        Parameters
        ----------
        ax : matplotlib Axes, optional
            Drawn into when given, else a new figure.

        Returns
        -------
        matplotlib Axes
        """
        ax = get_axes(ax)
        shown = self.psd if len(self.psd) else self.context[1]
        amplitude, a_unit = si_scale(np.sqrt(np.max(shown)) if len(shown) else 1.0, "m")
        fscale, f_unit = frequency_scale(self.freq if len(self.freq) else self.context[0])
        if len(self.context[0]):
            ax.loglog(np.asarray(self.context[0]) * fscale,
                      np.sqrt(self.context[1]) * amplitude, "-", color="0.65", lw=0.8,
                      label="whole spectrum (log-binned)")
        if len(self.freq):
            lo, hi = self.band
            ax.axvspan(lo * fscale, hi * fscale, color="C1", alpha=0.1, lw=0, label="fit band")
            ax.loglog(np.asarray(self.freq) * fscale, np.sqrt(self.psd) * amplitude, ".",
                      ms=2, color="C0", label="fitted bins")
            grid = np.geomspace(lo, hi, 800)
            ax.loglog(grid * fscale, np.sqrt(self.model(grid)) * amplitude, "-", color="C3",
                      lw=1.6, label=self._fit_label())
        ax.set_xlabel(f"frequency ({f_unit})")
        ax.set_ylabel(f"deflection noise ({a_unit}/√Hz)")
        if self.source:
            ax.set_title(Path(str(self.source)).name)
        finish(ax, legend_loc="upper left")   # the low-frequency floor leaves room there
        return ax

    def _fit_label(self):
        f0, q = self.params["f0"], self.params["Q"]
        parts = [f"k_c = {quantity(self.spring_constant, self.spring_constant_stderr, 'N/m')}",
                 f"f0 = {quantity(f0.value, f0.stderr, 'Hz')}",
                 f"Q = {quantity(q.value, q.stderr)}"]
        return "SHO + floor fit\n" + ", ".join(parts)


def _count(x) -> str:
    """An averaging count: whole numbers as integers (32), others to 4 digits."""
    return str(int(x)) if float(x).is_integer() else number(x)


def _amplitude(power, unit):
    """sqrt of a power density (unit^2/Hz) as a prefixed amplitude: '44.53 fm'."""
    return format_quantity(math.sqrt(power), None, unit) if power and power > 0 else "n/a"
