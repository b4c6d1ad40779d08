"""`afmid thermal FILE -o OUTDIR` (the subcommand from /tmp/thermal_cli_snippet.py)."""

import json

import pytest

import afmid
from afmid.cli import main

from conftest import ROOT

SIM = ROOT / "datasets" / "sim"
A = str(SIM / "A_glass_thermal.tnd")


def test_thermal_writes_results_report_and_figure(tmp_path, capsys):
    out = tmp_path / "out"
    assert main(["thermal", A, "-o", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "k = " in printed and "N/m" in printed and "32 averages (metadata)" in printed
    results = json.loads((out / "results.json").read_text())
    assert results[0]["kind"] == "thermal_calibration"
    assert results[0]["spring_constant_n_per_m"] == pytest.approx(0.08, rel=0.05)
    stem = "A_glass_thermal_tnd"
    assert (out / f"{stem}_thermal.png").stat().st_size > 1000
    assert "k_c =" in (out / f"{stem}_report.txt").read_text()
    loaded = afmid.load(out / f"{stem}_thermal.json")
    assert loaded.spring_constant == pytest.approx(results[0]["spring_constant_n_per_m"])


def test_thermal_options_and_no_overwrite(tmp_path, capsys):
    out = tmp_path / "out"
    assert main(["thermal", A, "-o", str(out), "--temperature", "596.3",
                 "--invols", "104e-9"]) == 0
    k = json.loads((out / "results.json").read_text())[0]["spring_constant_n_per_m"]
    assert k == pytest.approx(0.08 * 0.5, rel=0.05)       # k ~ T / invols^2
    assert main(["thermal", A, "-o", str(out)]) == 1       # results exist
    assert "overwrite" in capsys.readouterr().err
    assert main(["thermal", A, "-o", str(out), "--overwrite", "--lever", "v-shaped"]) == 0


def test_thermal_missing_temperature_is_one_line(tmp_path, write, capsys):
    lines = "".join(f"{i * 10.0} {1e-24}\n" for i in range(1, 200))
    path = write("spec.txt", "# Channels: 'Frequency' 'Vertical Deflection'\n"
                             "# Units: 'Hz' 'm²/Hz'\n" + lines)
    assert main(["thermal", str(path), "-o", str(tmp_path / "o")]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "spec.txt" in err[0] and "temperature" in err[0]
