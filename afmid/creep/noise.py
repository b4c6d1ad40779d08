"""How much noise a creep record's bin means carry, measured at each averaging length.

The per-sample noise sigma comes from first differences (``robust_noise`` in
:mod:`afmid.creep.step`), which see only the high-frequency part of the noise.  A bin
mean of n samples has the variance sigma^2 / n only for white noise; for correlated
noise (AR(1), 1/f-like wander of the sensor) it is g(n) sigma^2 / n with g growing with
n.  For AR(1) of coefficient a, first differences see sigma^2 = (1 - a) of the
variance, and a mean of n >> 1/(1 - a) samples has (1 + a)/(1 - a)/n of it, so g tends
to (1 + a)/(1 - a)^2 (45x at a = 0.8).  A criterion that took sigma^2 / n would
over-trust the long late bins, and the slow terms would follow the noise.

``variance_ratio`` measures g(n) on the residuals of a fitted model (raw samples minus
the model, baseline and hold): an Allan-type variance of block means of n samples,
A(n) = <(m_{k+h} - m_k)^2> / 2 with the blocks at least GAP samples apart, which is
the variance of a block mean for noise correlated over fewer samples (sigma^2 / n for
white noise) and is insensitive to what is left of a smooth signal.  Each estimate is
shrunk towards 1 by two of its standard errors (sqrt(2 / blocks)), so that white noise
stays near g = 1, then made non-decreasing in n (pooled adjacent violators, weighted by
the blocks) and held constant beyond the longest length measured.
"""

from __future__ import annotations

import numpy as np

__all__ = ["allan_ratios", "variance_ratio", "MIN_BLOCKS", "WHITE_TOLERANCE"]

MIN_BLOCKS = 16         # the longest block length measured leaves this many blocks
# A record whose g(n) stays below this everywhere is taken as white (fit_creep keeps
# sigma^2 / n and its first comparison): a stated tolerance, so that the estimate's
# own scatter on white noise does not refit every record; white-noise draws stay
# below it (tests/test_creep_noise.py).
WHITE_TOLERANCE = 1.25
# Two block means are compared GAP samples apart (start to start) or more: adjacent
# blocks of correlated noise share its slow part, and their difference would miss it
# (the plain Allan variance of AR(1) at one sample is sigma_d^2, not the variance).
GAP = 128


def allan_ratios(segments, sigma):
    """(lengths n, ratios A(n) n / sigma^2, blocks) pooled over residual ``segments``.

    Parameters
    ----------
    segments : list of ndarray
        Contiguous runs of residual samples (e.g. the baseline and the hold).
    sigma : float
        The per-sample white-noise level the bins assume.

    Returns
    -------
    tuple of ndarray
        Block lengths (powers of 2), the Allan variance at each over sigma^2 / n, and
        the number of block differences behind each.

    Examples
    --------
    >>> rng = np.random.default_rng(0)
    >>> n, ratio, blocks = allan_ratios([rng.standard_normal(4096)], 1.0)
    >>> bool(np.all(np.abs(ratio[:4] - 1) < 0.2))
    True
    """
    longest = max((len(s) for s in segments), default=0)
    lengths = 2 ** np.arange(int(np.log2(max(longest // MIN_BLOCKS, 1))) + 1)
    ratios, blocks = [], []
    for n in lengths:
        total, count = 0.0, 0
        for s in segments:
            m = len(s) // n
            lag = _lag(n, len(s))
            if m <= lag:
                continue
            means = _block_means(np.asarray(s[:m * n], float), n, m)
            total += float(np.sum((means[lag:] - means[:-lag]) ** 2))
            count += m - lag
        ratios.append(total / max(count, 1) / 2.0 * n / sigma ** 2 if count else 1.0)
        blocks.append(count)
    return lengths.astype(float), np.array(ratios), np.array(blocks, float)


# Up to this block length the means are summed column by column (see _block_means).
SHORT_BLOCKS = 4


def _block_means(x, n, m):
    """``x.reshape(m, n).mean(axis=1)``, bit for bit.

    numpy sums rows this short one column after the other, ((x0 + x1) + x2) + x3,
    through a slow loop over the short axis (n = 2 took 6.7 ms on 400,000 samples,
    the strided adds 1 ms); the same additions in the same order give the same means
    (tests/test_creep_shared_work.py holds them to numpy's).
    """
    if n > SHORT_BLOCKS:
        return x.reshape(m, n).mean(axis=1)
    total = x[0:m * n:n]
    for i in range(1, n):
        total = total + x[i:m * n:n]
    return total / n


def _lag(n, length):
    """Blocks between the two means of a difference: at least GAP samples apart (so
    noise correlated over fewer samples does not cancel), at most a quarter segment."""
    return max(1, min(int(np.ceil(GAP / n)), length // (4 * n)))


def variance_ratio(segments, sigma):
    """g(n): a callable giving each bin mean's variance over sigma^2 / n, >= 1.

    Parameters
    ----------
    segments : list of ndarray
        Residual samples of a fitted model (raw response minus the model), in
        contiguous runs.
    sigma : float
        The per-sample noise from first differences.

    Returns
    -------
    callable
        ``g(n)`` for an array of sample counts, interpolated in log n between the
        measured lengths, 1 below the first, constant beyond the last.

    Examples
    --------
    >>> rng = np.random.default_rng(1)
    >>> g = variance_ratio([rng.standard_normal(8192)], 1.0)
    >>> float(g(np.array([1000.0]))[0])
    1.0
    """
    if not sigma > 0:
        return lambda n: np.ones_like(np.asarray(n, float))
    lengths, ratios, blocks = allan_ratios(segments, sigma)
    keep = blocks > 0
    lengths, ratios, blocks = lengths[keep], ratios[keep], blocks[keep]
    if not len(lengths):
        return lambda n: np.ones_like(np.asarray(n, float))
    shrunk = np.maximum(1.0, ratios * (1.0 - 2.0 * np.sqrt(2.0 / blocks)))
    g = _non_decreasing(shrunk, blocks)
    log_n = np.log(lengths)
    return lambda n: np.interp(np.log(np.maximum(np.asarray(n, float), 1.0)), log_n, g,
                               left=1.0, right=g[-1])


def _non_decreasing(values, weights):
    """Weighted least-squares non-decreasing fit (pool adjacent violators)."""
    pools = []                                # [mean, weight, count]
    for v, w in zip(values, weights):
        pools.append([float(v), float(w), 1])
        while len(pools) > 1 and pools[-2][0] > pools[-1][0]:
            (v1, w1, c1), (v2, w2, c2) = pools[-2], pools[-1]
            pools[-2:] = [[(v1 * w1 + v2 * w2) / (w1 + w2), w1 + w2, c1 + c2]]
    return np.concatenate([np.full(c, v) for v, _, c in pools])
