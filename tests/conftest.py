from pathlib import Path

import matplotlib
import pytest

matplotlib.use("Agg")

ROOT = Path(__file__).resolve().parent.parent
TEST_DATA = ROOT / "tests" / "data"
DATASETS = ROOT / "datasets" / "real"
SHARED_REAL = ROOT.parent / "shared" / "data" / "real"


@pytest.fixture
def write(tmp_path):
    """write(name, text, encoding='utf-8') -> path of a new file in tmp_path."""
    def _write(name, text, encoding="utf-8"):
        path = tmp_path / name
        if isinstance(text, bytes):
            path.write_bytes(text)
        else:
            path.write_bytes(text.encode(encoding))
        return path
    return _write


@pytest.fixture(scope="session")
def pdms_chain():
    """The cheap calibration chain on the bundled PDMS pair (thermal, reference, one
    sample, the 5 nm FRFs, the LTI creep traces), run once for every test that reads it."""
    from afmid.calibrate import calibrate
    sim = ROOT / "datasets" / "sim"
    return calibrate(thermal=sim / "B_pdms_thermal.tnd",
                     reference=sim / "B_pdms_reference_curve.csv",
                     samples=[sim / "B_pdms_sample_curve.csv"],
                     frfs=sorted(sim.glob("B_pdms_frf_*_5nm.csv")),
                     creep=sorted(sim.glob("creep_lti_*.tsv")), tip_radius=100e-9,
                     model="jkr")


def headless_dom(html_path):
    """The DOM of ``html_path`` after Debian's headless Chromium has run its scripts (the
    test skips, with the reason, on a machine without Chromium)."""
    import shutil
    import subprocess

    browser = shutil.which("chromium") or shutil.which("chromium-browser")
    if browser is None:
        pytest.skip("no chromium on this machine (.ci/run installs Debian's chromium)")
    return subprocess.run([browser, "--headless", "--no-sandbox", "--disable-gpu",
                           "--virtual-time-budget=10000", "--dump-dom",
                           html_path.as_uri()],
                          capture_output=True, text=True, timeout=120).stdout
