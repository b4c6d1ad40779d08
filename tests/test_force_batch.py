"""fit_many and plot_map: parallel batches on a real JPK map and simulated curves, error
rows, the streamed results file and resume, thread/process/dask executors."""

import sys
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pandas as pd
import pytest

import afmid
from afmid.data import ForceCurve, Segment
from afmid.errors import AfmidError, DataError
from afmid.force import fit_contact, fit_many, plot_map
from afmid.io import read_force_curve, read_force_curves
from afmid.models.contact import ContactLaw
from afmid.models.quasistatic import simulate_force_curve, to_force_curve

from conftest import ROOT, TEST_DATA

sys.path.insert(0, str(ROOT / "scripts"))
from export_layouts import force_curve_csv  # noqa: E402

JPK_MAP = TEST_DATA / "fmt-jpk-fd_2020.02.07-16.29.05.036.jpk-qi-data"
R = 30e-9
K = 0.1


def simulated(seed, *, E_star=20e6, meta=None, flat=False):
    law = ContactLaw("hertz", E_star, R)
    z = np.linspace(-100e-9, 100e-9, 1000)
    sim = simulate_force_curve(law, K, z, contact_z=5e-9)
    curve = to_force_curve(sim, noise=0.1e-9, rng=seed, meta=meta)
    if flat:      # never leaves the baseline: preprocessing must fail for this one
        segments = [Segment(s.z, deflection=0.1e-9 * np.random.default_rng(seed)
                            .standard_normal(len(s.z)), name=s.name) for s in curve.segments]
        curve = ForceCurve(*segments, spring_constant=K, meta=dict(curve.meta))
    return curve


def sim_map(bad=(1, 1)):
    """A 2 x 2 map of ForceCurve objects with grid meta; the pixel ``bad`` is flat."""
    curves = []
    for iy in range(2):
        for ix in range(2):
            index = 2 * iy + ix
            meta = {"source": "sim-map", "curve_index": index, "grid_index_x": ix,
                    "grid_index_y": iy, "position_x": ix * 1e-6, "position_y": iy * 1e-6}
            curves.append(simulated(index, E_star=(10 + 5 * index) * 1e6, meta=meta,
                                    flat=(ix, iy) == bad))
    return curves


@pytest.fixture
def folder(tmp_path):
    """Three simulated single-curve CSV files and one unreadable file."""
    paths = []
    for i in range(3):
        curve = simulated(10 + i, E_star=(15 + 5 * i) * 1e6)
        curve = ForceCurve(*curve.segments, spring_constant=K, invols=50e-9, meta=curve.meta)
        paths.append(str(force_curve_csv(tmp_path / f"curve_{i}.csv", curve)))
    bad = tmp_path / "broken.csv"
    bad.write_text("this is not a force curve\n1,2\n")
    return paths, str(bad)


def serial_rows(curves, file=None):
    out = []
    for i, curve in enumerate(curves):
        try:
            out.append(fit_contact(curve, "hertz", tip_radius=R))
        except AfmidError as exc:
            out.append(exc)
    return out


def check_matches(row, expected):
    if isinstance(expected, Exception):
        assert row["error"] == str(expected)
        assert not row["converged"]
        return
    assert row["error"] == ""
    for name, param in expected.params.items():
        assert row[name] == pytest.approx(param.value, rel=1e-9)
        assert row[f"{name}_stderr"] == pytest.approx(param.stderr, rel=1e-9)
    assert row["converged"] == expected.converged
    assert row["n_warnings"] == len(expected.warnings)
    assert row["warnings"] == " | ".join(expected.warnings)


def test_real_jpk_map_one_row_per_pixel_matches_serial():
    with ThreadPoolExecutor(2) as pool:
        table = fit_many([JPK_MAP], tip_radius=20e-9, executor=pool)
    curves = read_force_curves(JPK_MAP)
    assert len(table) == len(curves) == 4
    assert list(table["curve"]) == [0, 1, 2, 3]
    assert list(table["grid_index_x"]) == [c.meta["grid_index_x"] for c in curves]
    assert list(table["grid_index_y"]) == [c.meta["grid_index_y"] for c in curves]
    assert np.allclose(table["position_x"], [c.meta["position_x"] for c in curves])
    expected = [None] * 4
    for i, curve in enumerate(curves):
        try:
            expected[i] = fit_contact(curve, "hertz", tip_radius=20e-9)
        except AfmidError as exc:       # these short QI curves may fail preprocessing
            expected[i] = exc
    for (_, row), exp in zip(table.iterrows(), expected):
        check_matches(row, exp)


def test_folder_default_process_pool_matches_serial_and_bad_file_is_an_error_row(folder):
    paths, bad = folder
    table = fit_many(paths + [bad], tip_radius=R, setpoint=5e-9)
    assert list(table["file"]) == paths + [bad]
    for (_, row), path in zip(table.iloc[:3].iterrows(), paths):
        curve = read_force_curve(path)
        check_matches(row, fit_contact(curve, "hertz", tip_radius=R))
        assert row["curve"] == 0 and row["k_s_approach"] > 0 and row["k_s_retract"] > 0
    last = table.iloc[3]
    assert pd.isna(last["curve"]) and last["error"] and pd.isna(last["E_star"])
    assert not last["converged"]


def test_thread_pool_on_curve_objects_bad_curve_and_plot_map():
    curves = sim_map()
    with ThreadPoolExecutor(2) as pool:
        table = fit_many(curves, tip_radius=R, executor=pool)
    assert list(table["curve"]) == [0, 1, 2, 3] and set(table["file"]) == {"sim-map"}
    for (_, row), exp in zip(table.iterrows(), serial_rows(curves)):
        check_matches(row, exp)
    assert table["error"][3] and table["error"][:3].eq("").all()
    assert np.allclose(table["E_star"][:3], [10e6, 15e6, 20e6], rtol=0.05)

    ax = plot_map(table, "E_star")
    image = ax.images[0].get_array()
    assert image.shape == (2, 2)
    assert image.mask[1, 1] and not image.mask[:1].any()
    assert image[0, 1] == pytest.approx(table["E_star"][1])
    assert "Pa" in ax.images[0].colorbar.ax.get_ylabel()
    with pytest.raises(DataError):
        plot_map(table.drop(columns="grid_index_x"), "E_star")


def test_default_process_pool_on_curve_objects_matches_thread_pool():
    curves = sim_map()              # ForceCurve objects travel to the worker processes
    table = fit_many(curves, tip_radius=R)
    for (_, row), exp in zip(table.iterrows(), serial_rows(curves)):
        check_matches(row, exp)
    assert list(table["grid_index_x"]) == [0, 1, 0, 1]


def test_results_file_streams_and_resume_fits_only_the_missing(tmp_path, monkeypatch):
    from afmid.force import fit as fit_module

    calls = []
    real_fit = fit_module.fit_contact

    def counting(curve, *args, **kwargs):
        calls.append(curve.meta.get("curve_index"))
        return real_fit(curve, *args, **kwargs)

    monkeypatch.setattr(fit_module, "fit_contact", counting)
    curves = sim_map(bad=None)
    out = tmp_path / "results.csv"
    seen = []
    with ThreadPoolExecutor(2) as pool:
        first = fit_many(curves[:2], tip_radius=R, executor=pool, results_path=out,
                         progress=lambda done, total: seen.append((done, total)))
    assert sorted(calls) == [0, 1] and seen[-1] == (2, 2)
    on_disk = pd.read_csv(out)
    assert len(on_disk) == 2 and on_disk["E_star"].notna().all()
    # an interruption mid-row leaves a partial last line: resume drops and refits it
    with open(out, "a") as fh:
        fh.write("sim-map,2,0.0,1e-06,0,1,123")
    with pytest.raises(DataError, match="resume"):
        fit_many(curves, tip_radius=R, executor=ThreadPoolExecutor(1), results_path=out)

    calls.clear()
    with ThreadPoolExecutor(2) as pool:
        table = fit_many(curves, tip_radius=R, executor=pool, results_path=out, resume=True)
    assert sorted(calls) == [2, 3]                       # only the missing curves were fitted
    assert list(table["curve"]) == [0, 1, 2, 3] and table["error"].eq("").all()
    for (_, row), exp in zip(table.iterrows(), serial_rows(curves)):
        check_matches(row, exp)
    assert np.allclose(table["E_star"][:2], first["E_star"], rtol=1e-12)
    final = pd.read_csv(out)
    assert len(final) == 4 and sorted(final["curve"]) == [0, 1, 2, 3]

    calls.clear()                                        # nothing left: no fit at all
    again = fit_many(curves, tip_radius=R, executor=ThreadPoolExecutor(1), results_path=out,
                     resume=True)
    assert calls == [] and len(again) == 4


def test_resume_on_paths_skips_done_files_and_keeps_failed_file(folder, tmp_path, monkeypatch):
    from afmid.force import fit as fit_module

    paths, bad = folder
    calls = []
    real_fit = fit_module.fit_contact
    monkeypatch.setattr(fit_module, "fit_contact",
                        lambda curve, *a, **k: calls.append(curve.source) or real_fit(curve, *a, **k))
    out = tmp_path / "out" / "results.csv"
    with ThreadPoolExecutor(2) as pool:
        fit_many([paths[0], bad], tip_radius=R, executor=pool, results_path=out)
        assert len(calls) == 1
        calls.clear()
        table = fit_many(paths + [bad], tip_radius=R, executor=pool, results_path=out,
                         resume=True)
    assert sorted(map(str, calls)) == sorted(paths[1:])
    assert list(table["file"]) == paths + [bad]
    assert table["error"][:3].eq("").all() and table["error"][3]


def test_lazy_top_level_names():
    assert afmid.fit_many is fit_many and afmid.plot_map is plot_map
    assert {"fit_many", "plot_map"} <= set(afmid.__all__)


def test_dask_local_cluster_client():
    distributed = pytest.importorskip(
        "distributed", reason="dask.distributed is an optional extra and is not installed")
    curves = sim_map()
    with distributed.LocalCluster(n_workers=1, processes=False, threads_per_worker=2,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        table = fit_many(curves, tip_radius=R, executor=client)
        files = fit_many([JPK_MAP], tip_radius=20e-9, executor=client)
    for (_, row), exp in zip(table.iterrows(), serial_rows(curves)):
        check_matches(row, exp)
    assert len(files) == 4


def test_results_table_columns_do_not_depend_on_completion_order():
    from afmid.force.batch import _results_table
    rows = [{"file": "a.csv", "curve": 0, "E_star": 1.0, "warnings": "", "error": ""},
            {"file": "b.csv", "curve": None, "warnings": "", "error": "unreadable"},
            {"file": "a.csv", "curve": 1, "E_star": 2.0, "lam": 0.5, "warnings": "",
             "error": ""}]
    order = {"a.csv": 0, "b.csv": 1}
    first = _results_table(list(rows), order)
    second = _results_table(list(reversed(rows)), order)
    assert list(first.columns) == list(second.columns)
    assert first.equals(second)
