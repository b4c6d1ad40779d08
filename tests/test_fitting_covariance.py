"""sandwich_covariance's two paths: the direct inverse of the normalised Gram matrix for
a well-conditioned Jacobian, the SVD of J otherwise.  They agree to rounding where both
apply, the SVD path is the one that decides a rank, and rank deficiency is still found."""

import numpy as np
import pytest

from afmid.fitting import sandwich_covariance
from afmid.fitting import uncertainty


def jacobian(condition_exponent, rng, rows=300):
    """Five columns of SI scales 1e-20..1e20; the last two nearly parallel, so that
    the normalised Gram matrix has a condition of about 10^(2 condition_exponent)."""
    J = rng.normal(size=(rows, 5)) * 10.0 ** rng.uniform(-20, 20, 5)
    J[:, 4] = 3.0 * J[:, 3] + 10.0 ** -condition_exponent * rng.normal(size=rows) \
        * np.linalg.norm(J[:, 3]) / np.sqrt(rows)
    return J


def svd_only(monkeypatch, *args, **options):
    monkeypatch.setattr(uncertainty, "DIRECT_INVERSE_CONDITION", 0.0)
    try:
        return sandwich_covariance(*args, **options)
    finally:
        monkeypatch.undo()


@pytest.mark.parametrize("options", [dict(variance=0.3),
                                     dict(variance=0.3, correlation=[0.4, 0.1]),
                                     dict(variance="per row"),
                                     dict(variance="per row", correlation=[0.5])])
def test_the_direct_inverse_agrees_with_the_svd_path(monkeypatch, options):
    rng = np.random.default_rng(5)
    J = jacobian(0.5, rng)
    options = dict(options)
    if options["variance"] == "per row":
        options["variance"] = rng.uniform(0.5, 2.0, len(J))
    variance = options.pop("variance")
    direct = sandwich_covariance(J, variance, **options)
    through_svd = svd_only(monkeypatch, J, variance, **options)
    np.testing.assert_allclose(direct, through_svd, rtol=1e-11, atol=0)
    assert not np.array_equal(direct, through_svd)     # they are two computations


def test_an_ill_conditioned_jacobian_takes_the_svd_path(monkeypatch):
    rng = np.random.default_rng(6)
    J = jacobian(3.0, rng)          # condition of J^T J about 1e6: above the direct limit
    cov = sandwich_covariance(J, 0.3, correlation=[0.2])
    assert np.array_equal(cov, svd_only(monkeypatch, J, 0.3, correlation=[0.2]))


@pytest.mark.parametrize("exponent", [10.5, 12.0])
def test_a_rank_deficient_jacobian_gives_none(exponent):
    rng = np.random.default_rng(7)
    assert sandwich_covariance(jacobian(exponent, rng), 0.3) is None
    exact = np.column_stack([np.ones(6), np.arange(6.0), 2.0 * np.arange(6.0)])
    assert sandwich_covariance(exact, 1.0) is None


def test_a_larger_rank_tolerance_is_respected_on_a_well_conditioned_jacobian():
    rng = np.random.default_rng(8)
    J = jacobian(1.0, rng)      # singular-value ratio 0.018, condition bound 7,800: direct
    assert sandwich_covariance(J, 1.0) is not None
    assert sandwich_covariance(J, 1.0, rank_tolerance=0.2) is None


@pytest.mark.parametrize("bad", [np.nan, np.inf, 0.0])
def test_a_non_finite_or_zero_column_gives_none(bad):
    J = np.column_stack([np.ones(8), np.linspace(0.0, 1.0, 8)])
    if bad == 0.0:
        J[:, 1] = 0.0
    else:
        J[3, 1] = bad
    assert sandwich_covariance(J, 1.0) is None
