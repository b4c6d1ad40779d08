"""Creep of a real JPK piezo: the 30 s closed-loop holds of stress-relaxation curves."""

import zipfile

import numpy as np
import pytest

import afmid
from afmid.cli import main
from afmid.creep import uniform_hold

from conftest import ROOT, SHARED_REAL

CREEP_DIR = SHARED_REAL / "piezo_creep"
JPK = CREEP_DIR / "fmt-jpk-sr_cell1-0008.jpk-force"
pytestmark = pytest.mark.skipif(not JPK.exists(), reason="shared real data not present")


def test_jpk_hold_is_a_closed_loop_log_creep():
    with pytest.raises(afmid.DataError, match="non-uniform"):
        afmid.fit_creep(afmid.read_creep(JPK))              # ramps are sampled faster
    trace = uniform_hold(afmid.read_creep(JPK))
    lti = afmid.fit_creep(trace, order=3)
    log = afmid.fit_creep(trace, law="log")
    assert lti.closed_loop and lti.drift["mode"] == "none"
    assert "closed-loop" in lti.drift["reason"]
    # manifest: ~1.5 %/decade of the command; the fitted gamma is per decade at 1 s
    assert -0.03 < log.params["gamma"].value < -0.01
    row = lti.validation[0]
    assert 0.02 < row["uncompensated_creep"] < 0.08
    assert row["residual_creep"] < 0.3 * row["uncompensated_creep"]
    comp = lti.compensator(1e-3)
    assert np.all(np.abs(comp.poles()) < 1) and np.all(np.abs(comp.zeros()) < 1)


def test_cli_creep_on_jpk_and_sim(tmp_path, capsys):
    out = tmp_path / "jpk"
    assert main(["creep", str(JPK), "-o", str(out), "--dt", "1e-3"]) == 0
    for name in ("creep_model.json", "compensator_discrete.csv", "compensator_sections.csv",
                 "compensator_continuous.json", "creep.png", "creep_report.txt"):
        assert (out / name).exists(), name
    assert "residual" in capsys.readouterr().out
    assert main(["creep", str(JPK), "-o", str(out)]) == 1          # no silent overwrite
    assert "overwrite" in capsys.readouterr().err
    sim = [str(ROOT / "datasets" / "sim" / f"creep_lti_{a}V.tsv") for a in (2, 5, 10)]
    assert main(["creep", *sim, "-o", str(tmp_path / "sim"), "--order", "3"]) == 0
    model = afmid.load(tmp_path / "sim" / "creep_model.json")
    assert model.drift["mode"] == "joint"


def test_cli_creep_bad_file_one_line(tmp_path, capsys, write):
    bad = write("flat.tsv", "time [s]\tcommand [V]\tsensor [nm]\n"
                + "".join(f"{i * 0.1}\t1\t{i % 3}\n" for i in range(200)))
    assert main(["creep", str(bad), "-o", str(tmp_path / "o")]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "flat.tsv" in err[0] and "no step" in err[0]


def test_all_fifteen_cells_fit(tmp_path):
    with zipfile.ZipFile(CREEP_DIR / "10.1002_btm2.10294_fig5d-cell1.zip") as archive:
        archive.extractall(tmp_path)
    residuals = []
    for path in sorted(tmp_path.glob("*.jpk-force")):
        model = afmid.fit_creep(uniform_hold(afmid.read_creep(path)), order=3)
        residuals.append(model.validation[0]["residual_creep"])
        model.compensator(1e-3)
    assert len(residuals) == 15 and max(residuals) < 0.02
