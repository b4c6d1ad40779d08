"""Issue 16, force curves: what the defaults do on ordinary files.

- contact_stiffness uses the segments a curve has and returns one result type;
- an adhesive model on a rigid reference gives w from the pull-off, E* a lower bound;
- the baseline is fitted only where the approach is free (the bend test), and a map's
  tilts are checked against each other.
Simulated truth over noise draws; each test fails on the behaviour before the change
(noted per test).
"""

import json
import warnings

import numpy as np
import pandas as pd
import pytest

import afmid
import afmid.force.preprocess as P
from afmid import DataError, FitError
from afmid.data import ForceCurve, Segment
from afmid.force import ContactStiffness, SegmentStiffness, contact_stiffness
from afmid.force.batch import check_tilts
from afmid.force.fit import modulus_lower_bound
from afmid.models.contact import ContactLaw
from afmid.models.quasistatic import simulate_force_curve

from conftest import ROOT, SHARED_REAL

import sys
sys.path.insert(0, str(ROOT / "scripts"))
from make_datasets import simulated_curve  # noqa: E402


# --------------------------------------------------------------------------- helpers

def soft_curve(seed, k=0.1):
    """Hertz (sphere 1 um, E* 30 kPa), approach and retract, 0.1 nm noise."""
    law = ContactLaw("hertz", 30e3, 1e-6)
    rng = np.random.default_rng(seed)
    z = np.linspace(-300e-9, 600e-9, 1500)
    qs = simulate_force_curve(law, k, z, contact_z=0.0)
    segs = [Segment(s.z, deflection=s.deflection + 0.1e-9 * rng.standard_normal(len(s.z)),
                    name=name) for name, s in (("approach", qs.approach),
                                                ("retract", qs.retract))]
    return ForceCurve(*segs, spring_constant=k, meta={"source": f"soft #{seed}"}), law


def one_segment(curve, name):
    return ForceCurve(**{name: getattr(curve, name)}, spring_constant=curve.spring_constant,
                      meta={"source": curve.source})


def tail_curve(free, amplitude, length, rng, tilt=5e-4):
    """Hertz with a double-layer force A exp(-gap/L) before (and at) the contact."""
    law = ContactLaw("hertz", 2000.0, 5e-6)
    z = np.linspace(-free, 1.2e-6, int((free + 1.2e-6) / 1.0e-9))
    qs = simulate_force_curve(law, 0.1, z, contact_z=0.0)
    segs = []
    for name, s in (("approach", qs.approach), ("retract", qs.retract)):
        gap = np.maximum(-(s.z - s.deflection), 0.0)
        d = (s.deflection + amplitude * np.exp(-gap / length) + tilt * (s.z - z[0])
             + 0.1e-9 * rng.standard_normal(len(s.z)))
        segs.append(Segment(s.z, deflection=d, name=name))
    return ForceCurve(*segs, spring_constant=0.1)


# --------------------------------------------------------------------------- contact stiffness

def test_contact_stiffness_uses_the_segments_the_curve_has():
    """Before: an approach-only curve raised 'the curve has no retract segment'."""
    curve, law = soft_curve(1)
    truth = float(law.stiffness(10e-9))
    for name in ("approach", "retract"):
        result = contact_stiffness(one_segment(curve, name), 10e-9)
        assert isinstance(result, ContactStiffness)
        assert result.segment == name and getattr(result, name) is not None
        other = "retract" if name == "approach" else "approach"
        assert getattr(result, other) is None
        assert abs(result.value / truth - 1) < 0.05
        choice = result.selection[0]
        assert choice.what == "segments" and choice.chosen == name
        assert "not in the curve" in [c.note for c in choice.candidates if c.name == other][0]
    with pytest.raises(DataError, match="no retract") as caught:
        contact_stiffness(one_segment(curve, "approach"), 10e-9, segment="both")
    assert caught.value.source == "soft #1"


def test_contact_stiffness_is_one_result_with_the_approach_as_its_value(tmp_path):
    """Before: a dict {'approach': ..., 'retract': ...} without report/save."""
    curve, _ = soft_curve(2)
    result = contact_stiffness(curve, 10e-9)
    assert isinstance(result.approach, SegmentStiffness)
    assert isinstance(result.retract, SegmentStiffness)
    assert result.value == result.approach.value and result.stderr == result.approach.stderr
    assert result.ratio == pytest.approx(result.value / 0.1)
    assert result.params["k_s"].value == result.value
    assert result.params["k_s_retract"].value == result.retract.value
    assert "[[Segments]]" in result.report() and "segments: approach and retract" in \
        result.report()
    json.dumps(result.to_dict(), allow_nan=False)
    afmid.save(result, tmp_path / "ks.json")
    back = afmid.load(tmp_path / "ks.json")
    assert isinstance(back, ContactStiffness)
    assert back.value == pytest.approx(result.value) and back.retract.value == \
        pytest.approx(result.retract.value)


def test_the_old_dict_still_works_with_a_deprecation_warning():
    curve, _ = soft_curve(3)
    with pytest.warns(DeprecationWarning):
        old = contact_stiffness(curve, 10e-9, as_dict=True)
    assert set(old) == {"approach", "retract"}
    assert isinstance(old["approach"], SegmentStiffness)
    with pytest.warns(DeprecationWarning):
        single = contact_stiffness(curve, 10e-9, segment="approach", as_dict=True)
    assert isinstance(single, SegmentStiffness)
    result = contact_stiffness(curve, 10e-9)
    with pytest.warns(DeprecationWarning):
        assert result["retract"].value == result.retract.value
    with pytest.warns(DeprecationWarning):
        assert [s.segment for s in result.values()] == ["approach", "retract"]
    with pytest.warns(DeprecationWarning):
        assert dict(result.items())["approach"] is result.approach


def test_a_segment_that_cannot_be_measured_is_left_out_and_said():
    # the retract ends before the set-point is reached: auto keeps the approach
    curve, _ = soft_curve(4)
    retract = curve.retract
    keep = retract.z < 150e-9                   # the retract's deep part is cut away
    cut = ForceCurve(curve.approach, Segment(retract.z[keep], deflection=retract.deflection[keep],
                                             name="retract"), spring_constant=0.1,
                     meta={"source": "cut"})
    result = contact_stiffness(cut, 10e-9)
    assert result.retract is None and result.approach is not None
    assert any("retract is left out" in w for w in result.warnings)
    assert not [c for c in result.selection[0].candidates if c.name == "retract"][0].admissible
    with pytest.raises((DataError, FitError)):
        contact_stiffness(cut, 10e-9, segment="both")


def test_fit_many_gives_k_s_of_approach_only_curves():
    """Before: every approach-only curve was an error row with a set-point."""
    from concurrent.futures import ThreadPoolExecutor
    curve, _ = soft_curve(5)
    table = afmid.fit_many([one_segment(curve, "approach")], "hertz", tip_radius=1e-6,
                           setpoint=10e-9, executor=ThreadPoolExecutor(1))
    assert table["error"].iloc[0] == ""
    assert np.isfinite(table["k_s_approach"].iloc[0])
    assert {"tilt", "tilt_stderr", "tilt_outlier"} <= set(table.columns)


# --------------------------------------------------------------------------- rigid reference

DMT_RIGID = dict(E_star=4e11, R=20e-9, k=0.08)


def rigid_dmt(w, seed, stale=1.0):
    law = ContactLaw("dmt", DMT_RIGID["E_star"], DMT_RIGID["R"], w=w)
    curve, _ = simulated_curve(law, DMT_RIGID["k"], 20e-9, np.random.default_rng(seed),
                               invols=52e-9)
    return curve if stale == 1.0 else curve.with_calibration(invols=52e-9 * stale)


def test_dmt_on_a_rigid_reference_gives_w_from_the_pull_off_over_draws():
    """Before: FitError 'does not determine E_star'.  w within 2 stderr in >= 80 % of
    12 draws (two works of adhesion, a correct and a 10 % stale InvOLS)."""
    covered, errors = [], []
    for i, (w, stale) in enumerate([(0.02, 1.0), (0.1, 1.0), (0.02, 0.9)] * 4):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            fit = afmid.fit_contact(rigid_dmt(w, 500 + i, stale), "dmt",
                                    tip_radius=DMT_RIGID["R"], poisson=0.3)
        assert fit.converged and fit.modulus_bound == "lower"
        assert fit.stderr["E_star"] is None and 0 < fit.values["E_star"] < DMT_RIGID["E_star"]
        assert fit.values["youngs_modulus"] == pytest.approx(fit.values["E_star"] * 0.91)
        got, err = fit.values["work_of_adhesion"], fit.stderr["work_of_adhesion"]
        covered.append(abs(got - w) < 2 * err)
        errors.append(abs(got / w - 1))
        assert abs(fit.contact_point - 37.3e-9) < 1e-9
        assert [s.chosen for s in fit.selection if s.what == "E_star"] == ["lower bound"]
        assert any("lower bound" in text for text in fit.warnings)
        if stale != 1.0:
            assert any("InvOLS is -10" in text for text in fit.warnings)
    assert np.mean(covered) >= 0.8
    assert np.max(errors) < 0.02      # the stale InvOLS alone would leave 10 %


@pytest.mark.parametrize("model, factor", [("jkr", 1.5), ("maugis", 2.0)])
def test_jkr_and_maugis_on_a_rigid_reference_use_their_pull_off(model, factor):
    w = 0.05
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        fit = afmid.fit_contact(rigid_dmt(w, 600), model, tip_radius=DMT_RIGID["R"])
    assert fit.modulus_bound == "lower"
    # the DMT pull-off 2 pi R w read by the model's own factor
    assert fit.values["work_of_adhesion"] == pytest.approx(2.0 * w / factor, rel=0.02)
    assert fit.to_dict()["modulus_bound"] == "lower"


def test_nothing_determined_stays_a_fit_error():
    # a rigid contact without adhesion: no pull-off, so no w either
    law = ContactLaw("hertz", 4e11, 20e-9)
    curve, _ = simulated_curve(law, 0.08, 20e-9, np.random.default_rng(7), invols=52e-9)
    for model in ("dmt", "jkr"):
        with pytest.raises(FitError, match="pull-off"):
            afmid.fit_contact(curve, model, tip_radius=20e-9)
    with pytest.raises(FitError, match="not determine"):
        afmid.fit_contact(curve, "hertz", tip_radius=20e-9)


def test_the_lower_bound_is_the_stated_rule_and_a_softer_sample_is_fitted():
    # DMT: the Hertz indentation under F + 2 pi R w at the bound is 2 sigma
    R, w, F, sigma = 20e-9, 0.02, 20e-9, 0.2e-9
    bound = modulus_lower_bound("dmt", R, w, F, sigma)
    K = 4 * bound / 3
    a = (R * (F + 2 * np.pi * R * w) / K) ** (1 / 3)
    assert a * a / R == pytest.approx(2 * sigma, rel=1e-9)
    jkr = modulus_lower_bound("jkr", R, w, F, sigma)
    assert 0 < jkr < bound          # the adhesive neck makes JKR indent less
    # a sample 20x softer than the bound on the same lever is determined by the fit
    law = ContactLaw("dmt", bound / 20, R, w=w)
    curve, _ = simulated_curve(law, 0.08, F, np.random.default_rng(8), invols=52e-9)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        fit = afmid.fit_contact(curve, "dmt", tip_radius=R)
    assert fit.modulus_bound is None and fit.stderr["E_star"] < fit.values["E_star"]


# --------------------------------------------------------------------------- baseline

def test_a_pre_contact_force_stays_out_of_the_baseline_across_approach_lengths():
    """Double-layer force (2 nm, 300 nm range) before the contact: the deflection the
    baseline wrongly removes at the contact point falls (old rule, the line through the
    first 90 % of the free approach: 0.4-1.7 nm) and the tilt gets closer to the truth,
    at every free approach length, in the median over draws."""
    for free, old_at_least in ((1.0e-6, 0.8e-9), (2.0e-6, 0.25e-9)):
        errors = {"old": [], "new": []}
        tilts = {"old": [], "new": []}
        for rule in ("old", "new"):
            rng = np.random.default_rng(11)
            for _ in range(4):
                curve = tail_curve(free, 2e-9, 300e-9, rng)
                saved = P.REGION_SHARES
                P.REGION_SHARES = (1.0,) if rule == "old" else saved
                try:
                    b = P.prepare(curve, "approach").baseline
                finally:
                    P.REGION_SHARES = saved
                truth_at_contact = 5e-4 * free
                errors[rule].append(abs(b.evaluate(0.0) - truth_at_contact))
                tilts[rule].append(abs(b.tilt - 5e-4))
                if rule == "new":
                    assert b.trimmed and b.untrimmed is not None
                    assert b.selection.what == "baseline region"
                    assert not b.selection.candidates[0].admissible
        assert np.median(errors["old"]) > old_at_least
        assert np.median(errors["new"]) < 0.75 * np.median(errors["old"])
        assert np.median(tilts["new"]) < 0.75 * np.median(tilts["old"])


def test_the_contact_point_is_still_found_against_the_local_line():
    # leaving the pre-contact force in the deflection must not move the detected contact
    rng = np.random.default_rng(12)
    curve = tail_curve(1.0e-6, 2e-9, 300e-9, rng)
    new = P.prepare(curve, "approach")
    saved = P.REGION_SHARES
    P.REGION_SHARES = (1.0,)
    try:
        old = P.prepare(curve, "approach")
    finally:
        P.REGION_SHARES = saved
    assert new.baseline.trimmed
    assert new.contact_index == old.contact_index
    assert new.contact_z == pytest.approx(old.contact_z, abs=1e-12)


def test_clean_baselines_are_rarely_shortened():
    """White noise on a straight line: the bend test (|t| >= 3) trims ~0.3 %; allowed
    2 % of 300 draws (a two-sided test without the correlation widening would fail)."""
    rng = np.random.default_rng(13)
    trims = 0
    for _ in range(300):
        n = int(rng.integers(200, 3000))
        z = np.linspace(0.0, 1.0, n)
        d = 0.7 * z + rng.standard_normal(n)
        trims += P._BaselineFit(z, d, n - 1, 1.0, None).final().trimmed
    assert trims <= 6


def test_a_far_end_transient_does_not_shrink_the_range_from_the_contact_end():
    # a start-of-ramp settling at the far end bends the far half, not the near one
    rng = np.random.default_rng(14)
    trims = 0
    for _ in range(20):
        n = 1500
        z = np.linspace(0.0, 1.0, n)
        d = 0.2 * z + 8.0 * np.exp(-z / 0.05) + rng.standard_normal(n)
        trims += P._BaselineFit(z, d, n - 1, 1.0, None).final().trimmed
    assert trims <= 2


def test_fit_contact_reports_the_baseline_region():
    rng = np.random.default_rng(15)
    fit = afmid.fit_contact(tail_curve(1.0e-6, 2e-9, 300e-9, rng), "hertz", tip_radius=5e-6)
    region = [s for s in fit.selection if s.what == "baseline region"]
    assert region and "bend" in region[0].reason
    assert "baseline region" in fit.report()
    assert fit.data_range["baseline_tilt_stderr"] > 0
    back = afmid.fitting.FitResult.from_dict(json.loads(fit.to_json()))
    assert [s.chosen for s in back.selection] == [s.chosen for s in fit.selection]


# --------------------------------------------------------------------------- map tilts

def test_check_tilts_flags_the_curve_whose_tilt_disagrees():
    rng = np.random.default_rng(16)
    tilts = 1e-4 * rng.standard_normal(16)
    tilts[5] = 2.4e-3
    table = pd.DataFrame({"file": "map", "curve": range(16), "tilt": tilts,
                          "tilt_stderr": 3e-6, "warnings": "", "n_warnings": 0})
    with pytest.warns(UserWarning, match="curve\\(s\\) 5 disagrees"):
        checked = check_tilts(table)
    assert checked["tilt_outlier"].tolist() == [i == 5 for i in range(16)]
    assert checked.loc[5, "tilt_spreads"] > 5 > checked["tilt_spreads"].drop(5).max()
    assert checked.loc[5, "warnings"] == ""         # a row stays its fit's
    assert checked.attrs["tilt_check"]["map"]["outliers"] == [5]
    # a lone curve or a table without tilts is left alone
    lone = check_tilts(pd.DataFrame({"file": ["a"], "curve": [0], "warnings": [""],
                                     "n_warnings": [0]}))
    assert not lone["tilt_outlier"].any()


MAP4 = SHARED_REAL / "force_curves" / "map-data-2022.10.29-12.27.34.564.jpk-force-map"


@pytest.mark.skipif(not MAP4.exists(), reason="shared real map not available")
def test_the_real_map_tilts_agree_after_the_free_region_rule():
    """The issue's map: two curves (5, 13) had 4-13 x the tilt of the others (2.43e-3 and
    7.7e-4 against at most 1.8e-4).  The free-region baseline takes most of the
    pre-contact force out of their tilt; what is left (their approaches, 773 and
    1181 nm, lie mostly inside that force) the map check flags."""
    curves = afmid.read_force_curves(MAP4)
    baselines = [P.prepare(c, "approach").baseline for c in curves]
    tilts = np.array([b.tilt for b in baselines])
    assert abs(tilts[5]) < 0.5 * 2.43e-3
    assert abs(tilts[13]) < 0.75 * 7.74e-4
    assert np.max(np.abs(np.delete(tilts, [5, 13]))) < 1.8e-4
    table = pd.DataFrame({"file": "map", "curve": range(16), "tilt": tilts,
                          "tilt_stderr": [b.tilt_stderr for b in baselines],
                          "warnings": "", "n_warnings": 0})
    with pytest.warns(UserWarning):
        checked = check_tilts(table)
    assert 5 in checked.attrs["tilt_check"]["map"]["outliers"]
    assert set(checked.attrs["tilt_check"]["map"]["outliers"]) <= {5, 13}
