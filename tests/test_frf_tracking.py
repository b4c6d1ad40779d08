"""track_modes / plot_flipping on simulated set-point series, and the `afmid frf` CLI."""

import json

import numpy as np
import pytest

import afmid
from afmid.cli import main
from afmid.frf import fit_frf, plot_flipping, track_modes
from afmid.models import zdynamics
from test_frf_fit import FREQ, simulated

RATIOS = [0.5, 2.0, zdynamics.cancellation_ratio(), 8.0, 30.0]


@pytest.fixture(scope="module")
def series():
    models = []
    for i, ratio in enumerate(RATIOS):
        frf, sigma = simulated(ratio, 20 + i)
        models.append(fit_frf(frf, noise_std=sigma))
    return models, [round(r, 2) for r in RATIOS]


def bending_rows(table, freq=380.0):
    rows = table[np.abs(np.log(table["track_freq_hz"] / freq)) < 0.05]
    assert len(rows) == len(RATIOS)
    return rows.reset_index(drop=True)


def test_zero_flips_from_below_to_above_through_a_cancellation(series):
    table = track_modes(*series)
    rows = bending_rows(table)
    assert list(rows["side"][:2]) == ["below", "below"]
    assert list(rows["side"][3:]) == ["above", "above"]
    assert not rows["observed"][2] and rows["near_cancellation"][2]
    assert list(rows["flipped"]) == [False, False, False, True, False]
    # the separation follows the physics: |zero - pole| matches the model's zeros
    for ratio, (_, row) in zip(RATIOS, rows.iterrows()):
        if row["observed"]:
            truth = zdynamics.bending_mode_zeros(ratio)[0]
            assert abs(row["zero_freq_hz"] - truth.zero_frequency_hz) < 5 * row["zero_freq_hz_stderr"]


def test_dc_gain_rises_with_stiffness(series):
    table = track_modes(*series)
    gains = bending_rows(table)["dc_gain"].to_numpy()
    assert np.all(np.diff(gains) > 0)
    np.testing.assert_allclose(gains, [np.real(zdynamics.dc_gain(r)) for r in RATIOS], rtol=2e-3)


def test_modes_without_zeros_are_not_called_cancelled(series):
    table = track_modes(*series)
    extension = table[np.abs(np.log(table["track_freq_hz"] / 4500.0)) < 0.05]
    assert extension["observed"].all() and not extension["near_cancellation"].any()


def test_plot_flipping_draws_zoom_and_separation(series):
    import matplotlib
    matplotlib.use("Agg")
    axes = plot_flipping(*series)
    assert len(axes) >= 2
    assert axes[-1].get_ylabel().startswith("(zero - pole)")


def test_track_modes_bad_input(series):
    models, labels = series
    with pytest.raises(afmid.DataError):
        track_modes(models, labels[:2])
    with pytest.raises(afmid.DataError):
        track_modes([])


def test_cli_frf_writes_models_tracking_and_refuses_overwrite(tmp_path, capsys):
    files = []
    for i, ratio in enumerate((2.0, 8.0)):
        frf, _ = simulated(ratio, 40 + i, freq=FREQ[::2])
        path = tmp_path / f"frf_{i}.csv"
        path.write_text(f"# set-point: {i + 1} nN\n# averages: 10\nfrequency (Hz),real,imag\n"
                        + "\n".join(f"{f:.12g},{h.real:.12g},{h.imag:.12g}"
                                    for f, h in zip(frf.freq, frf.response)))
        files.append(str(path))
    out = tmp_path / "out"
    assert main(["frf", *files, "-o", str(out)]) == 0
    model = afmid.load(out / "frf_0_csv_model.json")
    assert abs(model.delay - 20e-6) < 2e-6
    tracking = (out / "tracking.csv").read_text()
    assert "1 nN" in tracking and "2 nN" in tracking
    assert (out / "flipping.png").stat().st_size > 0
    summary = json.loads((out / "results.json").read_text())
    assert len(summary) == 2 and summary[0]["kind"] == "frf_modal"
    assert main(["frf", *files, "-o", str(out)]) == 1
    assert "overwrite" in capsys.readouterr().err


def test_cli_frf_bad_file_exits_one_with_one_line(tmp_path, capsys):
    bad = tmp_path / "bad.csv"
    bad.write_text("frequency (Hz),real,imag\n")
    assert main(["frf", str(bad), "-o", str(tmp_path / "o")]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "bad.csv" in err[0]
