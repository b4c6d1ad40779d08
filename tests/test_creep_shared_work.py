"""Work the creep fit shares or skips must not change a number (issue 17: speed).

Each shortcut is held to the computation it replaces, bit for bit: the validation on
the fit's own preparation, the projection's unbounded solution, the cached design
columns, the noise estimate's in-place medians.
"""

import numpy as np
import pytest
from scipy.optimize import lsq_linear

import afmid
from afmid.creep import noise, prepare_trace
from afmid.creep.laws import Problem, fit_law
from afmid.creep.step import robust_noise

from conftest import ROOT

SIM = ROOT / "datasets" / "sim"


def _same(a, b):
    """Every entry of two validation rows equal (arrays elementwise, exactly)."""
    assert a.keys() == b.keys()
    for key in a:
        if isinstance(a[key], np.ndarray):
            assert np.array_equal(a[key], b[key]), key
        else:
            assert a[key] == b[key], key


@pytest.mark.parametrize("options", [{}, {"law": "lti", "drift": "baseline"},
                                     {"law": "log", "drift": "none", "bins_per_decade": 12}])
def test_the_validation_on_the_fitted_preparation_is_a_fresh_one(options):
    # the fit hands predict_residual its own Prepared (any bins_per_decade): the rows
    # must be those of a trace prepared again with the model's skip
    trace = afmid.read_creep(SIM / "creep_lti_5V.tsv")
    model = afmid.fit_creep(trace, **options)
    _same(model.validation[0], model.predict_residual(trace))
    prepared = prepare_trace(trace, skip=model.skip)
    _same(model.predict_residual(trace, prepared=prepared), model.predict_residual(trace))


def test_lsq_linear_returns_the_unbounded_solution_when_it_is_inside():
    # the projection skips lsq_linear when np.linalg.lstsq's solution is within the
    # bounds, which is bit-identical only while lsq_linear returns exactly that one
    rng = np.random.default_rng(3)
    A, b = rng.standard_normal((60, 5)), rng.standard_normal(60)
    x = np.linalg.lstsq(A, b, rcond=-1)[0]
    low, high = x - 1.0, np.full(5, np.inf)
    assert np.array_equal(lsq_linear(A, b, bounds=(low, high), method="bvls").x, x)
    inside = lsq_linear(A, b, bounds=(np.full(5, -np.inf), np.full(5, np.inf)), method="bvls")
    assert np.array_equal(inside.x, x)


def test_the_public_columns_are_copies_of_the_cached_ones():
    p = prepare_trace(afmid.read_creep(SIM / "creep_lti_10V.tsv"))
    drift = {"mode": "joint", "values": [0.0], "stderr": [0.0], "reason": "free"}
    problem = Problem([p], drift, 1.0)
    before, _ = fit_law(problem, "lti", 3)
    problem.common_columns()[:] = 0.0        # a caller writing into what it was given
    problem.unit_column()[:] = 0.0
    problem.shapes(np.array([1.0, 10.0]))[:] = 0.0
    after, _ = fit_law(problem, "lti", 3)
    assert np.array_equal(before.values, after.values)
    assert np.array_equal(problem.unit_column(), np.where(
        problem.post, problem.amplitude / problem.scale, 0.0))


def test_robust_noise_leaves_its_input_and_matches_the_plain_medians():
    rng = np.random.default_rng(5)
    x = np.cumsum(rng.standard_normal(10001)) * 1e-9
    kept = x.copy()
    d = np.diff(x)
    plain = 1.4826 * np.median(np.abs(d - np.median(d))) / np.sqrt(2.0)
    assert robust_noise(x) == plain
    assert np.array_equal(x, kept)


def _allan_by_row_means(segments, sigma):
    """allan_ratios as it was written first: numpy's row means of every block length."""
    longest = max(len(s) for s in segments)
    lengths = 2 ** np.arange(int(np.log2(max(longest // noise.MIN_BLOCKS, 1))) + 1)
    ratios = []
    for n in lengths:
        total, count = 0.0, 0
        for s in segments:
            m = len(s) // n
            lag = max(1, min(int(np.ceil(noise.GAP / n)), len(s) // (4 * n)))
            if m <= lag:
                continue
            means = s[:m * n].reshape(m, n).mean(axis=1)
            total += float(np.sum((means[lag:] - means[:-lag]) ** 2))
            count += m - lag
        ratios.append(total / max(count, 1) / 2.0 * n / sigma ** 2 if count else 1.0)
    return np.array(ratios)


@pytest.mark.parametrize("scale", [1e-9, 1.0, 1e6])
def test_the_allan_ratios_are_those_of_numpys_row_means(scale):
    # short blocks are summed column by column (faster); numpy's own row means must
    # give the same ratios to the last bit, or every rescored candidate would move
    rng = np.random.default_rng(7)
    white = rng.standard_normal(40003) * scale
    ar = np.zeros(12345)
    for k in range(1, len(ar)):
        ar[k] = 0.8 * ar[k - 1] + rng.standard_normal() * scale
    segments = [white, ar]
    _, ratios, _ = noise.allan_ratios(segments, scale)
    assert np.array_equal(ratios, _allan_by_row_means(segments, scale))
