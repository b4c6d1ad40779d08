"""The calibration chain, `afmid calibrate` / `afmid demo`, and the report in a browser."""

import base64
import json
import re
from pathlib import Path

import pytest

from afmid.calibrate import calibrate
from afmid.cli import main

from conftest import headless_dom

SIM = Path(__file__).resolve().parents[1] / "datasets" / "sim"
TRUTH = json.loads((SIM / "truth.json").read_text())


@pytest.fixture(scope="module")
def demo(tmp_path_factory):
    out = tmp_path_factory.mktemp("demo") / "afmid-demo"
    assert main(["demo", "-o", str(out)]) == 0
    return out


def test_demo_numbers_match_the_simulated_truth(demo):
    steps = json.loads((demo / "results.json").read_text())["steps"]
    assert all(s["status"] == "ok" for s in steps.values()), steps
    invols, _ = steps["invols"]["InvOLS (m/V)"]
    assert abs(invols / TRUTH["B_pdms_reference_curve.csv"]["invols_m_per_v"] - 1) < 0.003
    k_c, k_c_err = steps["thermal"]["spring constant k_c (N/m)"]
    truth_k = TRUTH["B_pdms_thermal.tnd"]["spring_constant_n_per_m"]
    assert abs(k_c - truth_k) < 3 * k_c_err and abs(k_c / truth_k - 1) < 0.03
    delays = [v[0] for k, v in steps["frf"].items() if k.endswith("delay (s)")]
    assert len(delays) == 3 and all(abs(d - 20e-6) < 1e-6 for d in delays)
    assert steps["advice"]["confirmed by scan simulation"] == "yes"
    residuals = [float(v.split()[0]) for k, v in steps["creep"].items() if "residual" in k]
    assert residuals and max(residuals) < 0.3


def test_demo_writes_the_models_a_controller_loads(demo):
    import afmid
    models = sorted((demo / "models").glob("z_model_*.json"))
    assert len(models) == 3
    assert type(afmid.load(models[0])).__name__ == "ModalModel"
    assert (demo / "models" / "creep_filter.csv").exists()
    tf = afmid.load(demo / "models" / "creep_filter.json")
    assert abs(float(tf(1e9).real) - 1.0) < 1e-6        # high-frequency gain 1


def test_report_is_self_contained(demo):
    html = (demo / "report.html").read_text()
    images = re.findall(r"src='data:image/png;base64,([^']+)'", html)
    assert len(images) >= 8
    for data in images:
        assert base64.b64decode(data)[:8] == b"\x89PNG\r\n\x1a\n"
    assert not re.search(r"(src|href)=['\"](?!data:)", html)      # no external resource
    markdown = (demo / "report.md").read_text()
    for name in re.findall(r"\]\((figures/[^)]+)\)", markdown):
        assert (demo / name).exists()


def test_report_renders_in_a_headless_browser(demo):
    dom = headless_dom(demo / "report.html")
    rendered = re.search(r'data-figures-rendered="(\d+)/(\d+)"', dom)
    assert rendered, "the page did not finish loading"
    shown, total = map(int, rendered.groups())
    assert total >= 8 and shown == total


def test_demo_refuses_to_overwrite_before_working(demo, capsys):
    assert main(["demo", "-o", str(demo)]) == 1
    err = capsys.readouterr().err
    assert "would overwrite" in err and "invols ..." not in err


def test_a_failed_step_skips_only_what_needs_it(tmp_path):
    bad = tmp_path / "thermal.txt"
    bad.write_text("frequency (Hz), psd (V^2/Hz)\n")
    run = calibrate(thermal=bad, reference=SIM / "B_pdms_reference_curve.csv",
                    samples=[SIM / "B_pdms_sample_curve.csv"],
                    frfs=[SIM / "B_pdms_frf_10nN_5nm.csv"], tip_radius=100e-9)
    status = {name: step.status for name, step in run.steps.items()}
    assert status == {"invols": "ok", "thermal": "failed", "frf": "ok", "contact": "skipped",
                      "creep": "skipped", "advice": "skipped"}
    assert "thermal" in run.steps["contact"].reason
    paths = run.write(tmp_path / "out")
    assert "failed" in paths["html"].read_text()
    assert main(["calibrate", "--thermal", str(bad), "--reference",
                 str(SIM / "B_pdms_reference_curve.csv"), "-o", str(tmp_path / "cli")]) == 1
