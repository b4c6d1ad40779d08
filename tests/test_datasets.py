"""datasets/sim/ is made by scripts/make_datasets.py (the same text, every number to its
printed precision), and every file reads back to its truth.json values."""

import json
import sys

import numpy as np
import pytest

import afmid
from afmid.models import noise, zdynamics

from conftest import ROOT
from numeric_text import file_differences, printed_unit, text_differences

SIM = ROOT / "datasets" / "sim"
TRUTH = json.loads((SIM / "truth.json").read_text())


def test_datasets_are_made_by_the_script(tmp_path):
    sys.path.insert(0, str(ROOT / "scripts"))
    try:
        import make_datasets
        make_datasets.main(tmp_path)
    finally:
        sys.path.remove(str(ROOT / "scripts"))
    made = sorted(p.name for p in tmp_path.iterdir())
    assert made == sorted(p.name for p in SIM.iterdir())
    for name in made:
        assert file_differences(tmp_path / name, SIM / name) == [], name


def test_regenerated_text_may_move_only_its_last_printed_digit():
    assert printed_unit("1.25e-3") == pytest.approx(1e-5) and printed_unit("40") == 0
    kept = "f (Hz),mag\n50,-13.8869341655\n0,04127349515\n"
    assert text_differences(kept.replace("1655", "1656"), kept) == []
    assert text_differences(kept.replace("9515", "9516"), kept) == []   # decimal comma
    assert text_differences(kept.replace("1655", "1675"), kept) != []
    assert text_differences(kept.replace("mag", "phase"), kept) != []
    assert text_differences(kept.replace("50,", "51,"), kept) != []
    assert text_differences(kept.replace("\n0,", "\n"), kept) != []


def test_bundled_data_stays_small():
    total = sum(p.stat().st_size for p in (ROOT / "datasets").rglob("*") if p.is_file())
    assert total < 5e6


@pytest.mark.parametrize("name", [n for n, t in TRUTH.items() if t["kind"] == "thermal"])
def test_thermal_files_match_truth(name):
    truth = TRUTH[name]
    spec = afmid.read_thermal(SIM / name)
    assert spec.meta["invols"] == pytest.approx(truth["invols_m_per_v"])
    assert spec.meta["temperature"] == pytest.approx(truth["temperature_k"])
    model = noise.thermal_psd(spec.freq, [truth["f0_hz"]], [truth["Q"]],
                              truth["spring_constant_n_per_m"], truth["temperature_k"],
                              white=truth["white_m2_per_hz"]) / truth["invols_m_per_v"] ** 2
    ratio = spec.psd / model
    # chi-square(2n)/2n bins: mean 1, relative spread 1/sqrt(n)
    assert ratio.mean() == pytest.approx(1.0, abs=4 / np.sqrt(truth["n_averages"] * len(ratio)))
    assert ratio.std() == pytest.approx(1 / np.sqrt(truth["n_averages"]), rel=0.05)


@pytest.mark.parametrize("name", [n for n, t in TRUTH.items() if t["kind"] == "frf"])
def test_frf_files_match_the_z_model(name):
    truth = TRUTH[name]
    frf = afmid.read_frf(SIM / name)
    params = (zdynamics.ZDynamicsParams.cantilever_a() if name.startswith("A")
              else zdynamics.ZDynamicsParams.cantilever_b())
    model = zdynamics.frequency_response(frf.freq, truth["stiffness_ratio"], params) * np.exp(
        -2j * np.pi * frf.freq * truth["delay_s"])
    relative = np.abs(frf.response - model) / np.abs(model)
    assert np.sqrt(np.mean(relative ** 2)) == pytest.approx(truth["relative_noise"], rel=0.15)
    assert len(frf) == 1000 and frf.coherence is not None


def test_set_point_and_amplitude_change_the_contact_stiffness():
    a = {(t["setpoint_n"], t["amplitude_m"]): t["stiffness_ratio"]
         for n, t in TRUTH.items() if n.startswith("A_glass_frf")}
    b = {(t["setpoint_n"], t["amplitude_m"]): t["stiffness_ratio"]
         for n, t in TRUTH.items() if n.startswith("B_pdms_frf")}
    for table in (a, b):
        loads = sorted({k[0] for k in table})
        amps = sorted({k[1] for k in table})
        assert all(table[(loads[0], amp)] < table[(loads[-1], amp)] for amp in amps)
    assert min(a.values()) > 100 and max(b.values()) < 30   # glass stiff, PDMS soft


@pytest.mark.parametrize("name", [n for n, t in TRUTH.items() if t["kind"] == "force"])
def test_force_curve_files(name):
    truth = TRUTH[name]
    curve = afmid.read_force_curve(SIM / name)
    assert curve.spring_constant == pytest.approx(truth["spring_constant_n_per_m"])
    assert curve.invols == pytest.approx(truth["header_invols_m_per_v"])
    assert np.all(np.diff(curve.approach.z) > 0)
    recalibrated = afmid.read_force_curve(SIM / name, invols=truth["invols_m_per_v"])
    d = recalibrated.retract.deflection
    baseline = truth["baseline_offset_m"] + truth["baseline_tilt"] * (
        recalibrated.retract.z - recalibrated.approach.z[0])
    force = (d - baseline) * truth["spring_constant_n_per_m"]
    noise_n = 4 * truth["deflection_noise_m"] * truth["spring_constant_n_per_m"]
    assert force.min() == pytest.approx(truth["pull_off_force_n"], abs=noise_n)
    assert force.max() == pytest.approx(truth["max_force_n"], abs=noise_n)


@pytest.mark.parametrize("name", [n for n, t in TRUTH.items() if t["kind"] == "creep"])
def test_creep_files(name):
    truth = TRUTH[name]
    trace = afmid.read_creep(SIM / name)
    assert trace.u.max() == pytest.approx(truth["amplitude_v"])
    late = trace.t > trace.t[-1] - 1
    drift = truth["drift_m_per_s"] * trace.t[late]
    if truth["law"] == "lti":
        final = truth["gain"] * truth["amplitude_v"] * (1 + sum(truth["amounts"])) * (
            1 - sum(c * np.exp(-p * (trace.t[late] - truth["step_time_s"]))
                    for c, p in zip(truth["amounts"], truth["rates"])) / (1 + sum(truth["amounts"])))
    else:
        since = trace.t[late] - truth["step_time_s"]
        final = truth["gain"] * truth["amplitude_v"] * (
            1 + truth["gamma"] * np.log10(since / truth["t0"]))
    np.testing.assert_allclose(trace.y[late], final + drift, atol=5 * truth["noise_m"])


def test_sweep_record_is_a_chirp_table():
    """Read by afmid.read_sweep once the FRF issue lands; until then check the table."""
    from afmid.io.table import sniff

    table = sniff(SIM / "A_glass_sweep_record.txt")
    (block,) = table.blocks
    assert [c.label for c in block.columns] == ["time (s)", "input (V)", "output (V)"]
    truth = TRUTH["A_glass_sweep_record.txt"]
    t, u = block.data[:, 0], block.data[:, 1]
    assert 1 / np.median(np.diff(t)) == pytest.approx(truth["sample_rate_hz"])
    assert np.abs(u).max() == pytest.approx(truth["amplitude_v"], rel=1e-3)
