"""The data a modal fit sees: the band, and the noise standard deviation of every point.

Real and imaginary residuals are each divided by sigma/sqrt(2) (sigma the complex
standard deviation, E|n|^2 = sigma^2), so that a right noise level gives a reduced
chi-square of 1.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from afmid.errors import DataError

from .estimate import coherence_noise_std
from .rational import TWO_PI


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


def with_model_magnitude(data, model_h):
    """The data with a noise level proportional to |H| taken from the model instead
    of the measurement: 1/|measured| weights favour points where the noise happened
    to lower |H|, which biases the gain low by about the relative noise squared."""
    if not data.proportional:
        return data
    scale = np.abs(model_h) / np.abs(data.h)
    return replace(data, sigma=data.sigma * np.where(np.isfinite(scale) & (scale > 0), scale, 1.0))
