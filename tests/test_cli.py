import json
import subprocess
import sys
from pathlib import Path

import pytest

from afmid.cli import main

from conftest import DATASETS, TEST_DATA

SWEEP = str(DATASETS / "frq-sweep001.dat")


def test_inspect_prints_detection(capsys):
    assert main(["inspect", SWEEP, str(DATASETS / "thermal.nid")]) == 0
    out = capsys.readouterr().out
    assert "kind: frf" in out and "Phase (deg)" in out and "deg -> rad" in out
    assert "kind: thermal" in out and "spring_constant=27.13" in out


def test_inspect_json(capsys):
    assert main(["inspect", "--json", str(DATASETS / "fmt-jpk-fd_spot3-0192.jpk-force")]) == 0
    report = json.loads(capsys.readouterr().out)[0]
    assert report["ok"] and report["kind"] == "force"
    assert [s["name"] for s in report["record"]["segments"]] == ["approach", "retract"]
    assert report["record"]["calibration"]["spring_constant"] == pytest.approx(0.0435, rel=1e-3)


def test_inspect_bad_file_exits_1_with_one_line(write, capsys):
    bad = write("bad.csv", "just words\n")
    assert main(["inspect", SWEEP, str(bad)]) == 1
    captured = capsys.readouterr()
    lines = captured.err.strip().splitlines()
    assert len(lines) == 1 and "bad.csv" in lines[0] and "Traceback" not in captured.err
    assert "kind: frf" in captured.out                    # the good file is still reported


def test_inspect_columns_and_units_options(write, capsys):
    path = write("h.txt", "".join(f"{i}\t{2 * i}\t{i}\n" for i in range(10)))
    code = main(["inspect", "--kind", "creep", "--columns", "t=0,u=1,y=2",
                 "--units", "t=ms,u=V,y=nm", str(path)])
    assert code == 0
    assert "kind: creep" in capsys.readouterr().out


def test_output_folder_written_atomically_and_never_overwritten(tmp_path, capsys):
    out = tmp_path / "out"
    assert main(["inspect", SWEEP, "-o", str(out)]) == 0
    written = json.loads((out / "results.json").read_text())
    assert written[0]["kind"] == "frf"
    assert not list(out.glob(".*.tmp"))
    before = (out / "results.json").read_bytes()
    assert main(["inspect", str(DATASETS / "thermal.nid"), "-o", str(out)]) == 1
    assert "overwrite" in capsys.readouterr().err
    assert (out / "results.json").read_bytes() == before
    assert main(["inspect", str(DATASETS / "thermal.nid"), "-o", str(out), "--overwrite"]) == 0
    assert json.loads((out / "results.json").read_text())[0]["kind"] == "thermal"


def test_usage_error_exits_2(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["inspect"])
    assert exc.value.code == 2
    with pytest.raises(SystemExit) as exc:
        main(["frobnicate"])
    assert exc.value.code == 2


def test_console_script_and_module_run():
    script = Path(sys.executable).parent / "afmid"
    assert script.exists(), "the afmid console script is not installed beside python"
    for cmd in ([sys.executable, "-m", "afmid", "inspect", SWEEP], [str(script), "inspect", SWEEP]):
        result = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
        assert result.returncode == 0, result.stderr
        assert "kind: frf" in result.stdout


def test_missing_file_from_cli_no_traceback():
    result = subprocess.run([sys.executable, "-m", "afmid", "inspect",
                             str(TEST_DATA / "does-not-exist.csv")],
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 1
    assert "not found" in result.stderr and "Traceback" not in result.stderr


SIM = DATASETS.parent / "sim"


def test_force_fits_writes_csv_json_figure_and_keeps_going(tmp_path, capsys):
    out = tmp_path / "fit"
    good = str(SIM / "B_pdms_sample_curve.csv")
    bad = str(DATASETS / "fmt-afm-workshop-fd_single_2020-02-14_13.41.25.csv")  # no k
    code = main(["force", good, bad, "--model", "dmt", "--tip-radius", "100e-9",
                 "--setpoint", "10e-9", "-o", str(out)])
    assert code == 1                                     # one curve failed ...
    captured = capsys.readouterr()
    assert "E_star=" in captured.out and "spring constant" in captured.err
    assert len(captured.err.strip().splitlines()) == 1
    rows = json.loads((out / "results.json").read_text())["rows"]
    assert len(rows) == 2                                # ... the batch went on
    ok = next(r for r in rows if not r["error"])
    assert ok["E_star"] > 0 and ok["E_star_stderr"] > 0
    assert ok["k_s_approach"] > 0 and ok["k_s_retract"] > 0
    import pandas as pd

    table = pd.read_csv(out / "results.csv")
    errors = dict(zip(table["file"], table["error"].fillna("")))
    assert errors[good] == "" and "spring constant" in errors[bad]
    assert (out / "B_pdms_sample_curve_csv_dmt.png").stat().st_size > 1000
    assert main(["force", good, "--tip-radius", "1e-7", "-o", str(out)]) == 1   # no overwrite


def test_force_on_a_map_draws_the_modulus_map(tmp_path, capsys):
    out = tmp_path / "map"
    qi = TEST_DATA / "fmt-jpk-fd_2020.02.07-16.29.05.036.jpk-qi-data"
    assert main(["force", str(qi), "--model", "hertz", "--tip-radius", "5e-6",
                 "-o", str(out)]) in (0, 1)
    rows = json.loads((out / "results.json").read_text())["rows"]
    assert len(rows) == 4 and sorted(r["grid_index_x"] for r in rows) == [0, 1, 2, 3]
    figure = out / "fmt-jpk-fd_2020_02_07-16_29_05_036_jpk-qi-data_hertz_E_star_map.png"
    assert figure.stat().st_size > 1000


def test_force_resume_keeps_done_rows(tmp_path, capsys):
    out = tmp_path / "fit"
    first = str(SIM / "B_pdms_sample_curve.csv")
    second = str(SIM / "B_pdms_reference_curve.csv")
    assert main(["force", first, "--model", "dmt", "--tip-radius", "1e-7", "-o", str(out)]) == 0
    done = (out / "results.csv").read_text()
    assert main(["force", first, second, "--model", "dmt", "--tip-radius", "1e-7",
                 "-o", str(out), "--resume"]) in (0, 1)
    lines = (out / "results.csv").read_text().splitlines()
    assert lines[:len(done.splitlines())] == done.splitlines()    # kept, not refitted
    assert sum(second in line for line in lines) == 1


def test_force_requires_tip_radius():
    with pytest.raises(SystemExit) as exc:
        main(["force", SWEEP, "-o", "x"])
    assert exc.value.code == 2
