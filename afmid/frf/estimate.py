"""Estimate a frequency response from a time record of input u and output y.

Three estimators, one function (:func:`estimate_frf`):

* ``"h1"``: H1 = S_uy / S_uu from Welch-averaged spectra.  Unbiased by output
  noise; biased low by noise on the measured input.
* ``"h2"``: H2 = S_yy / S_yu.  Unbiased by input noise; biased high by output noise.
* ``"stepped"``: lock-in (least-squares sine/cosine) demodulation of a
  stepped-sine record, one dwell per frequency.

Convention: H is the engineering H(j w) of y = H u for signals e^{+j w t}, so a
pure delay tau has phase -w tau.  numpy's forward FFT uses e^{-j w t}, so with
U, Y the segment DFTs Y = H U, and ``scipy.signal.csd(u, y)`` averages
conj(U) Y: that is S_uy, and H1 = csd(u, y) / welch(u) needs no conjugation.

Each estimate records in ``.meta`` what a fitter needs for weights:
``n_averages`` (Welch segments) and ``n_effective`` (the number of independent
averages the overlap is worth); :func:`frf_noise_std` turns them and the
coherence into a per-point standard deviation.
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Mapping

import numpy as np
from scipy import signal

from ..data import MIN_POINTS, FrequencyResponse
from ..errors import DataError

METHODS = ("h1", "h2", "stepped")
CONVENTION = "H(jw) for e^{+jwt}: a delay tau has phase -w tau"
UNIFORM_TOLERANCE = 1e-3    # tolerated jitter of the sampling step, relative to the step
TARGET_AVERAGES = 8         # default nperseg: the longest worth >= 8 independent averages
MIN_SEGMENT = 16            # shortest Welch segment (samples) worth a spectrum
DEFAULT_MIN_INPUT = 1e-4    # bins with S_uu below this fraction of its maximum: unexcited
DEFAULT_SETTLE = 0.2        # fraction of each stepped-sine dwell discarded as transient


# ----------------------------------------------------------------- public API
def estimate_frf(t, u, y, *, method="h1", nperseg=None, band=None, frequencies=None,
                 window="hann", overlap=0.75, settle=DEFAULT_SETTLE,
                 min_input=DEFAULT_MIN_INPUT, source=None) -> FrequencyResponse:
    """Frequency response H(j 2 pi f) = Y/U of a uniformly sampled record.

    The DC bin and the Nyquist bin (whose DFT is real, so its phase is lost)
    are always dropped.

    Parameters
    ----------
    t : array_like
        Time (s), strictly increasing and uniformly sampled.
    u : array_like
        The input, the length of ``t`` (any unit).
    y : array_like
        The output, the length of ``t`` (any unit).
    method : {'h1', 'h2', 'stepped'}
        Welch H1 = S_uy / S_uu (default), Welch H2 = S_yy / S_yu, or lock-in
        demodulation of a stepped-sine record.
    nperseg : int, optional
        Welch segment length (h1/h2; default: the longest power of two worth >= 8
        independent averages, see :func:`default_nperseg`).
    band : (float, float), optional
        (lo, hi) in Hz: keep the frequencies inside it.
    frequencies : array_like, optional
        Stepped sine: Hz, one per equal dwell in record order.
    window : str or tuple
        A scipy.signal window (h1/h2).
    overlap : float
        Fraction of a segment shared by neighbours (h1/h2); 0.75 also removes the
        window bias of chirp records.
    settle : float
        Stepped sine: the fraction of each dwell discarded as transient.
    min_input : float
        Bins whose input power is below this fraction of the maximum are dropped (a
        chirp excites only its band).
    source : str, optional
        Names the record in errors and in ``.meta``.

    Returns
    -------
    FrequencyResponse
        The response (unit y/u) with its coherence; ``meta`` holds the estimator,
        ``n_averages``, ``n_effective`` (Welch), the resolution and dropped bins.

    Raises
    ------
    DataError
        A bad method or option, a record that is not numeric, uniformly sampled or
        excited, or too few bins in the band.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.arange(4096) / 10e3                       # 0.41 s at 10 kHz
    >>> u = np.random.default_rng(1).standard_normal(4096)
    >>> y = np.convolve(u, [0.5, 0.5])[:4096]            # H = (1 + e^{-j w / fs}) / 2
    >>> frf = estimate_frf(t, u, y)
    >>> frf.meta["nperseg"], frf.meta["n_averages"]
    (512, 29)
    >>> bool(np.allclose(frf.response, (1 + np.exp(-2j * np.pi * frf.freq / 10e3)) / 2,
    ...                  atol=0.02))
    True
    """
    if str(method).lower() not in METHODS:
        raise DataError(f"unknown method {method!r}; one of {METHODS}", source=source)
    method = str(method).lower()
    t, u, y = _check_record(t, u, y, source)
    fs = sample_rate_of(t, source=source)
    if band is not None:
        try:
            lo, hi = (float(b) for b in band)
        except (TypeError, ValueError):
            raise DataError(f"band must be (lo, hi) in Hz, got {band!r}", source=source) from None
        if not (np.isfinite(lo) and np.isfinite(hi) and 0 <= lo < hi):
            raise DataError(f"band must satisfy 0 <= lo < hi (Hz, finite), got ({lo:g}, "
                            f"{hi:g})", source=source)
        band = (lo, hi)
    if method == "stepped":
        if nperseg is not None:
            raise DataError("nperseg= is a Welch option; method='stepped' demodulates each "
                            "dwell as a whole", source=source)
        return _stepped_sine(t, u, y, fs, frequencies, settle, band, source)
    if frequencies is not None:
        raise DataError(f"frequencies= is for method='stepped' (a stepped-sine record); "
                        f"method={method!r} estimates every Welch bin", source=source)
    return _welch_frf(u, y, fs, method, nperseg, window, overlap, band, min_input, source)


def frf_noise_std(frf: FrequencyResponse) -> np.ndarray:
    """Per-point standard deviation of an estimated complex response.

    sigma_k^2 = E|H_est - H|^2 = (1 - gamma^2) / (n gamma^2) |H|^2, with gamma^2
    the coherence and n ``meta['n_effective']`` (else ``meta['n_averages']``).
    This is the complex variance: the real and the imaginary part each carry
    sigma^2 / 2, and so does |H| (Bendat & Piersol's random error of |H1|,
    (1 - gamma^2) / (2 n gamma^2) |H|^2, is that half).  Weights for a complex
    least-squares fit are 1 / sigma^2; for stacked real/imag residuals use
    2 / sigma^2.  Points of zero coherence get an infinite sigma (zero weight).

    Parameters
    ----------
    frf : FrequencyResponse
        With a coherence and ``meta['n_effective']`` or ``meta['n_averages']`` (as
        :func:`estimate_frf` records them).

    Returns
    -------
    ndarray
        sigma per point, in the response's unit.

    Raises
    ------
    DataError
        No coherence, or no number of averages in ``meta``.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.arange(4096) / 10e3                       # 0.41 s at 10 kHz
    >>> u = np.random.default_rng(1).standard_normal(4096)
    >>> y = np.convolve(u, [0.5, 0.5])[:4096]            # H = (1 + e^{-j w / fs}) / 2
    >>> sigma = frf_noise_std(estimate_frf(t, u, y))
    >>> bool(np.all(sigma < 0.01))
    True
    """
    if frf.coherence is None:
        raise DataError("the frequency response has no coherence, so its noise is unknown; "
                        "estimate it with afmid.frf.estimate_frf or give a noise level",
                        source=frf.source)
    n = frf.meta.get("n_effective", frf.meta.get("n_averages"))
    if n is None:
        raise DataError("the frequency response's meta has no 'n_averages' (number of "
                        "averages behind the coherence), so its noise is unknown",
                        source=frf.source)
    return coherence_noise_std(frf.response, frf.coherence, n)


def coherence_noise_std(response, coherence, n_averages) -> np.ndarray:
    """sqrt((1 - gamma^2) / (n gamma^2)) |H|: the complex noise std behind a coherence.

    Infinite where the coherence is zero.

    Parameters
    ----------
    response : array_like
        The complex response H.
    coherence : array_like
        gamma^2 at each point (clipped to [0, 1]).
    n_averages : float or array_like
        Independent averages behind the coherence.

    Returns
    -------
    ndarray
        sigma per point, in the response's unit.

    Examples
    --------
    >>> coherence_noise_std([1 + 0j, 2.0], [0.5, 0.0], 4)
    array([0.5, inf])
    """
    gamma2 = np.clip(np.asarray(coherence, float), 0.0, 1.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        variance = (1.0 - gamma2) / (np.asarray(n_averages, float) * gamma2) * np.abs(response) ** 2
    return np.sqrt(np.where(gamma2 > 0, variance, np.inf))


def sample_rate_of(t, *, source=None) -> float:
    """Sample rate (Hz) of a strictly increasing, uniformly sampled time axis (s).

    Parameters
    ----------
    t : array_like
        Time (s).
    source : str, optional
        Named in errors.

    Returns
    -------
    float
        1 / the mean step (Hz).

    Raises
    ------
    DataError
        Time not strictly increasing, or a step off the mean by more than
        UNIFORM_TOLERANCE.

    Examples
    --------
    >>> import numpy as np
    >>> float(sample_rate_of(np.arange(100) / 10e3))
    10000.0
    """
    t = np.asarray(t, dtype=float)
    steps = np.diff(t)
    if np.any(steps <= 0):
        i = int(np.flatnonzero(steps <= 0)[0]) + 1
        raise DataError(f"time is not strictly increasing at index {i} "
                        f"({t[i - 1]:.9g} s then {t[i]:.9g} s)", source=source)
    step = (t[-1] - t[0]) / (len(t) - 1)
    deviation = np.abs(steps - step) / step
    if deviation.max() > UNIFORM_TOLERANCE:
        i = int(np.argmax(deviation))
        raise DataError(f"time is not uniformly sampled: the step at index {i + 1} is "
                        f"{steps[i]:.6g} s against a mean of {step:.6g} s "
                        f"({deviation[i]:.1%} off); resample the record first", source=source)
    return 1.0 / step


@dataclass(frozen=True, eq=False)
class SweepRecord:
    """A time-domain excitation/response record: t (s), input u, output y, meta.

    Made by :func:`afmid.io.read_sweep`; read-only.

    Parameters
    ----------
    t : array_like
        Time (s), strictly increasing and uniformly sampled.
    u : array_like
        The input (excitation), the length of ``t``.
    y : array_like
        The output (response), the length of ``t``.
    meta : mapping, optional
        ``source``, ``units`` ({'u': ..., 'y': ...}), ``columns`` and what the reader
        found.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.arange(4096) / 10e3                       # 0.41 s at 10 kHz
    >>> u = np.random.default_rng(1).standard_normal(4096)
    >>> y = np.convolve(u, [0.5, 0.5])[:4096]            # H = (1 + e^{-j w / fs}) / 2
    >>> record = SweepRecord(t, u, y, {"source": "demo"})
    >>> record
    <SweepRecord 4096 samples at 10000 Hz from demo>
    """

    t: np.ndarray
    u: np.ndarray
    y: np.ndarray
    meta: Mapping = field(default_factory=dict)

    def __post_init__(self):
        meta = MappingProxyType(dict(self.meta))
        object.__setattr__(self, "meta", meta)
        t, u, y = _check_record(self.t, self.u, self.y, meta.get("source"))
        for name, values in (("t", t), ("u", u), ("y", y)):
            values.setflags(write=False)
            object.__setattr__(self, name, values)
        sample_rate_of(t, source=meta.get("source"))

    @property
    def source(self):
        """The file or name the record came from (None when not stated)."""
        return self.meta.get("source")

    @property
    def sample_rate(self) -> float:
        """Samples per second (Hz)."""
        return sample_rate_of(self.t, source=self.source)

    def __len__(self) -> int:
        return len(self.t)

    def __repr__(self) -> str:
        src = f" from {self.source}" if self.source else ""
        return f"<SweepRecord {len(self)} samples at {self.sample_rate:g} Hz{src}>"

    def estimate_frf(self, **options) -> FrequencyResponse:
        """:func:`estimate_frf` of this record (same options); units taken from the file.

        Parameters
        ----------
        **options
            :func:`estimate_frf`'s keyword arguments (``source`` defaults to the
            record's).

        Returns
        -------
        FrequencyResponse
            With ``response_unit`` from the file's units of u and y.

        Examples
        --------
        >>> import numpy as np
        >>> t = np.arange(4096) / 10e3                       # 0.41 s at 10 kHz
        >>> u = np.random.default_rng(1).standard_normal(4096)
        >>> y = np.convolve(u, [0.5, 0.5])[:4096]            # H = (1 + e^{-j w / fs}) / 2
        >>> SweepRecord(t, u, y, {"units": {"u": "V", "y": "m"}}).estimate_frf().meta[
        ...     "response_unit"]
        'm/V'
        """
        options.setdefault("source", self.source)
        frf = estimate_frf(self.t, self.u, self.y, **options)
        units = self.meta.get("units") or {}
        extra = {"record_columns": dict(self.meta.get("columns", {}))}
        if units.get("u") and units.get("y"):
            extra["response_unit"] = (units["y"] if units["u"] == units["y"] == "1"
                                      else f"{units['y']}/{units['u']}")
        return frf.with_meta(**extra)


# ----------------------------------------------------------------- validation
def _as_signal(values, name, source) -> np.ndarray:
    try:
        arr = np.array(values, dtype=float)
    except (TypeError, ValueError) as exc:
        raise DataError(f"{name} is not numeric ({exc})", source=source) from None
    if arr.ndim != 1:
        raise DataError(f"{name} must be one-dimensional, got shape {arr.shape}", source=source)
    bad = np.flatnonzero(~np.isfinite(arr))
    if bad.size:
        raise DataError(f"{name} has a non-finite value ({arr[bad[0]]}) at index {bad[0]}",
                        source=source)
    return arr


def _check_record(t, u, y, source):
    t, u, y = (_as_signal(v, name, source) for v, name in
               ((t, "time t"), (u, "input u"), (y, "output y")))
    lengths = {"t": len(t), "u": len(u), "y": len(y)}
    if len(set(lengths.values())) > 1:
        raise DataError(f"t, u and y differ in length: {lengths}", source=source)
    if len(t) < 2 * MIN_SEGMENT:
        raise DataError(f"only {len(t)} samples; at least {2 * MIN_SEGMENT} are needed",
                        source=source)
    if np.ptp(u) == 0:
        raise DataError(f"the input u is constant ({u[0]:g}): no excitation, so no "
                        "frequency response", source=source)
    if np.ptp(y) == 0:
        raise DataError(f"the output y is constant ({y[0]:g}): nothing responded (is the "
                        "right column read?)", source=source)
    return t, u, y


def _in_band(freq, band) -> np.ndarray:
    if band is None:
        return np.ones(len(freq), bool)
    return (freq >= band[0]) & (freq <= band[1])


# ----------------------------------------------------------------- Welch H1 / H2
def default_nperseg(n_samples: int, overlap: float = 0.75, window="hann") -> int:
    """Longest power-of-two segment whose Welch average is worth >= 8 independent averages.

    Independent averages as :func:`effective_averages` counts them; at least
    MIN_SEGMENT samples.

    8 averages give a usable coherence and noise estimate (the coherence's own
    bias ~ (1 - gamma^2)^2 / n stays small) at the finest resolution the record
    allows: 4096 samples (24 Hz) for 0.2 s at 100 kHz with Hann at 75 %.

    Parameters
    ----------
    n_samples : int
        The record's length.
    overlap : float, optional
        Fraction of a segment shared by neighbours.
    window : str or tuple, optional
        A scipy.signal window.

    Returns
    -------
    int
        Samples per segment.

    Examples
    --------
    >>> default_nperseg(20000)
    4096
    """
    length = 2 ** int(np.floor(np.log2(n_samples)))
    while length > MIN_SEGMENT:
        noverlap = _noverlap(overlap, length)
        n_segments = (n_samples - noverlap) // (length - noverlap)
        if effective_averages(window, length, noverlap, n_segments) >= TARGET_AVERAGES:
            break
        length //= 2
    return length


def _noverlap(overlap, nperseg) -> int:
    return min(int(round(overlap * nperseg)), nperseg - 1)


def _segment_length(nperseg, n_samples, overlap, window, source) -> int:
    if not (0 <= overlap < 1):
        raise DataError(f"overlap must be a fraction in [0, 1), got {overlap!r}", source=source)
    if nperseg is None:
        try:
            nperseg = default_nperseg(n_samples, overlap, window)
        except ValueError as exc:
            raise DataError(f"unusable window {window!r} ({exc})", source=source) from None
    if int(nperseg) != nperseg or nperseg < MIN_SEGMENT:
        raise DataError(f"nperseg must be an integer >= {MIN_SEGMENT}, got {nperseg!r}",
                        source=source)
    nperseg = int(nperseg)
    if nperseg > n_samples:
        raise DataError(f"nperseg={nperseg} exceeds the record's {n_samples} samples",
                        source=source)
    return nperseg


def effective_averages(window, nperseg: int, noverlap: int, n_segments: int) -> float:
    """Independent averages equivalent to ``n_segments`` overlapping windowed segments.

    Welch (1967): overlapping segments are correlated, so the variance of their
    average falls slower than 1/n; with rho_k the window's overlap correlation at
    lag k steps, var = (1/n) (1 + 2 sum_k (1 - k/n) rho_k^2).  Hann at 50 % gives
    n / 1.056.

    Parameters
    ----------
    window : str or tuple
        A scipy.signal window.
    nperseg : int
        Samples per segment.
    noverlap : int
        Samples shared by neighbouring segments.
    n_segments : int
        Segments averaged.

    Returns
    -------
    float
        The equivalent number of independent averages.

    Examples
    --------
    >>> round(float(effective_averages("hann", 1024, 512, 10)), 3)
    9.524
    """
    win = signal.get_window(window, nperseg)
    energy = np.sum(win ** 2)
    step = nperseg - noverlap
    inflation = 1.0
    for k in range(1, n_segments):
        lag = k * step
        if lag >= nperseg:
            break
        rho = np.sum(win[:-lag] * win[lag:]) / energy
        inflation += 2 * (1 - k / n_segments) * rho ** 2
    return n_segments / inflation


def _welch_frf(u, y, fs, method, nperseg, window, overlap, band, min_input, source):
    nperseg = _segment_length(nperseg, len(u), overlap, window, source)
    noverlap = _noverlap(overlap, nperseg)
    options = dict(fs=fs, window=window, nperseg=nperseg, noverlap=noverlap,
                   detrend="constant")
    try:
        freq, s_uu = signal.welch(u, **options)
        _, s_yy = signal.welch(y, **options)
        _, s_uy = signal.csd(u, y, **options)     # mean of conj(U) Y: S_uy, no conjugation
    except ValueError as exc:
        raise DataError(f"cannot compute the spectra ({exc})", source=source) from None
    n_segments = (len(u) - noverlap) // (nperseg - noverlap)
    # scipy drops the samples after the last full segment: say how many (a chirp's end)
    unused = len(u) - ((n_segments - 1) * (nperseg - noverlap) + nperseg)
    with np.errstate(divide="ignore", invalid="ignore"):
        response = s_uy / s_uu if method == "h1" else s_yy / np.conj(s_uy)
        coherence = np.clip(np.abs(s_uy) ** 2 / (s_uu * s_yy), 0.0, 1.0)
    keep, dropped = _welch_bins(freq, s_uu, response, coherence, band, min_input, fs, source)
    meta = {"source": source, "kind": "frf", "estimator": f"Welch {method.upper()}",
            "method": method, "convention": CONVENTION, "sample_rate": float(fs),
            "nperseg": nperseg, "noverlap": noverlap, "overlap": noverlap / nperseg,
            "window": window if isinstance(window, (str, tuple)) else "custom",
            "n_averages": n_segments,
            "n_effective": float(effective_averages(window, nperseg, noverlap, n_segments)),
            "resolution_hz": float(fs / nperseg), "band": band, "min_input": min_input,
            "unused_samples": int(unused),
            "dropped_bins": dropped, "response_unit": "y/u", "warnings": []}
    if dropped["unexcited"]:
        meta["warnings"].append(
            f"{dropped['unexcited']} bin(s) with input power below {min_input:g} of the "
            "maximum (not excited) dropped")
    return FrequencyResponse(freq[keep], response[keep], coherence[keep], meta=meta)


def _welch_bins(freq, s_uu, response, coherence, band, min_input, fs, source):
    """Mask of the bins to keep, and how many of each kind were dropped."""
    interior = (freq > 0) & (freq < fs / 2)     # DC and Nyquist carry no phase
    in_band = interior & _in_band(freq, band)
    if not np.any(in_band):
        raise DataError(f"band ({band[0]:g}, {band[1]:g}) Hz holds no frequency bin: bins run "
                        f"{freq[1]:g}-{freq[-2]:g} Hz in steps of {freq[1]:g} Hz",
                        source=source)
    min_input = float(min_input)
    excited = s_uu >= min_input * np.max(s_uu[interior])
    finite = np.isfinite(response) & np.isfinite(coherence)
    keep = in_band & excited & finite
    dropped = {"dc_nyquist": int(np.sum(~interior)),
               "out_of_band": int(np.sum(interior & ~in_band)),
               "unexcited": int(np.sum(in_band & ~excited)),
               "non_finite": int(np.sum(in_band & excited & ~finite))}
    if keep.sum() < MIN_POINTS:
        raise DataError(f"only {int(keep.sum())} frequency bin(s) in the band have input power "
                        f"above {min_input:g} of its maximum; at least {MIN_POINTS} are needed "
                        "(check the excitation or lower min_input=)", source=source)
    return keep, dropped


# ----------------------------------------------------------------- stepped sine
def _step_frequencies(frequencies, fs, source) -> np.ndarray:
    if frequencies is None:
        raise DataError("method='stepped' needs frequencies= (Hz, one per dwell, in record "
                        "order)", source=source)
    freqs = _as_signal(np.atleast_1d(frequencies), "frequencies", source)
    if np.any(freqs <= 0) or np.any(freqs >= fs / 2):
        bad = freqs[(freqs <= 0) | (freqs >= fs / 2)][0]
        raise DataError(f"step frequency {bad:g} Hz is outside (0, {fs / 2:g}) Hz "
                        "(the Nyquist range)", source=source)
    repeated = np.flatnonzero(np.diff(np.sort(freqs)) == 0)
    if repeated.size:
        raise DataError(f"step frequency {np.sort(freqs)[repeated[0]]:g} Hz is repeated",
                        source=source)
    if len(freqs) < MIN_POINTS:
        raise DataError(f"only {len(freqs)} step frequencies; a frequency response needs "
                        f"at least {MIN_POINTS}", source=source)
    return freqs


def _dwell_layout(n_samples, n_steps, settle, source):
    """(samples per dwell, samples discarded at the start of each)."""
    if not (0 <= settle < 1):
        raise DataError(f"settle must be a fraction in [0, 1), got {settle!r}", source=source)
    dwell = n_samples // n_steps
    skip = int(round(settle * dwell))
    if dwell - skip < 8:
        raise DataError(f"{n_samples} samples for {n_steps} step frequencies leave "
                        f"{dwell - skip} samples per dwell after settling; at least 8 are "
                        "needed", source=source)
    return dwell, skip


def _demodulate(t, signals, freq):
    """Least-squares [cos, sin, offset] fit at ``freq``: complex phasors and the
    residual variance of each signal (columns of ``signals``)."""
    w = 2 * np.pi * freq
    tt = t - t[0]                                 # the common reference cancels in Y/U
    design = np.column_stack([np.cos(w * tt), np.sin(w * tt), np.ones_like(tt)])
    coef, *_ = np.linalg.lstsq(design, signals, rcond=None)
    residual = signals - design @ coef
    variance = np.sum(residual ** 2, axis=0) / (len(tt) - 3)
    # x = Re(X e^{jwt}) = Re(X) cos - Im(X) sin, so X = a - j b
    return coef[0] - 1j * coef[1], variance


def _stepped_sine(t, u, y, fs, frequencies, settle, band, source):
    freqs = _step_frequencies(frequencies, fs, source)
    dwell, skip = _dwell_layout(len(t), len(freqs), settle, source)
    used = dwell - skip
    periods = freqs * used / fs
    if periods.min() < 2:
        i = int(np.argmin(periods))
        raise DataError(f"the dwell at {freqs[i]:g} Hz holds only {periods[i]:.2g} periods "
                        "after settling; at least 2 are needed", source=source)
    response = np.empty(len(freqs), complex)
    coherence = np.empty(len(freqs))
    for i, f in enumerate(freqs):
        part = slice(i * dwell + skip, (i + 1) * dwell)
        (pu, py), (var_u, var_y) = _demodulate(t[part], np.column_stack([u[part], y[part]]), f)
        if abs(pu) == 0 or not np.isfinite(abs(pu)):
            raise DataError(f"no input at {f:g} Hz in dwell {i + 1}", source=source)
        response[i] = py / pu
        # coherence of one dwell: 1 / (1 + N_u/S_u + N_y/S_y), the noise-to-signal power
        # ratios of the fits; with n = samples / 2 it makes frf_noise_std's
        # (1 - g) / (n g) |H|^2 the least-squares variance of Y/U (white residuals)
        ratio = var_u / (abs(pu) ** 2 / 2) + var_y / max(abs(py) ** 2 / 2, 1e-300)
        coherence[i] = 1.0 / (1.0 + ratio)
    order = np.argsort(freqs)
    keep = order[_in_band(freqs[order], band)]
    if len(keep) < MIN_POINTS:
        raise DataError(f"band {band} keeps {len(keep)} of the step frequencies; at least "
                        f"{MIN_POINTS} are needed", source=source)
    meta = {"source": source, "kind": "frf", "estimator": "stepped-sine lock-in",
            "method": "stepped", "convention": CONVENTION, "sample_rate": float(fs),
            "dwell_samples": dwell, "settle_samples": skip, "settle": settle,
            "n_periods": periods[keep].tolist(), "n_averages": used / 2,
            "band": band, "response_unit": "y/u",
            "unused_samples": len(t) - dwell * len(freqs), "warnings": []}
    return FrequencyResponse(freqs[keep], response[keep], coherence[keep], meta=meta)


def __getattr__(name):
    # the reader moved to afmid.io (issue 17); resolved on use, so that this module
    # does not import the readers, which build this module's SweepRecord
    if name == "read_sweep":
        return importlib.import_module("afmid.io").read_sweep
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
