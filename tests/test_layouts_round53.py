"""Held-out round 53 (tests/data/layouts_round53/, made by scripts/make_layouts_round53.py):
AFM analysis software's own text exports in options and versions not used before - header
options off (NanoScope Analysis 3.0), names-over-units rows (Nanosurf Studio 13 CSV), unit
options (NanoScope 9.7 ASD in pm/sqrt(Hz), Vision64 dB and rad, JPK DP 7 V^2/Hz), segment
options (AtomicJ 2.3 approach only, JPK DP 6 processed curves) and several channels
(NT-MDT Nova Px 3.5, Park SmartAnalysis 3 and XEI 5, Asylum AR 16, SPIP 6.7, Gwyddion
2.67), with two refusals by truth, written before the readers were changed for them.

Every file reads WITHOUT overrides to its truth.json, or raises the DataError its truth
names, checked by test_layouts_corpus.check_file.  Files that do not yet are listed in
CURRENTLY_FAILING with what goes wrong, as strict xfails: a file that starts reading
fails its test until it is taken off the list.
"""

from test_layouts_corpus import round_tests

# name -> what goes wrong today.  First contact on c16bd4e (the newest reader;
# the files were frozen before any reader saw them): right 26/28 (93 %), readable files right 24/26 (92 %); refused 1, WRONG 1, crash 0.
CURRENTLY_FAILING: dict[str, str] = {
    'ntmdt_nova_px35_resonance_export_csv_semicolon_mag_na.csv':
        'measured WRONG at first contact, but the truth goes against docs/io.md: it keeps the '
        "magnitude 'Mag, nA' in nA's numbers, where afmid reads every unit in SI (nA -> 1e-9 A, as "
        "round 26's mV -> 1e-3 V and round 46's nA); real[0] -3.91036e-08 A is its -39.1036 nA",
}

ROUND53, TRUTH, _tests = round_tests(53, CURRENTLY_FAILING, new_families=True)
globals().update(_tests)


def test_round53_has_each_kind_equally():
    """Seven files of each kind: no kind is measured on a handful."""
    kinds = [t["kind"] for t in TRUTH.values()]
    assert {kind: kinds.count(kind) for kind in set(kinds)} == {
        "force": 7, "frf": 7, "creep": 7, "thermal": 7}


def test_round53_refusals_by_truth():
    """Two files truly lack what a reader needs, and their truth says what."""
    refused = {name: t["error_contains"] for name, t in TRUTH.items()
               if t["expect"] == "error"}
    assert refused == {
        "park_smartanalysis3_time_series_z_detector_only_refusal.csv": ["command"],
        "gwyddion267_psd_graph_export_text_plain_units_off_refusal.txt": ["unit"]}


def test_round53_structures_are_in_the_bytes():
    """The structures the writers promise are in the bytes."""
    raw = {name: (ROUND53 / name).read_bytes() for name in TRUTH}
    assert raw["nanoscope_analysis30_force_ascii_header_off_defl_v.txt"].startswith(
        b"Calc_Ramp_Ex_nm\tCalc_Ramp_Rt_nm\tDefl_V_Ex\tDefl_V_Rt\r\n")
    assert raw["nanoscope_analysis30_force_vs_time_header_off.txt"].startswith(
        b"Time_s\tZ_V\tHeight_Sensor_nm\r\n")
    assert raw["jpk_dp6_export_processed_curve_smoothed_capacitive_height_force_tss.txt"].count(
        b"# columns: smoothedCapacitiveSensorHeight vDeflection tipSampleSeparation\n") == 2
    assert b"Withdraw" not in raw["atomicj23_export_curves_csv_approach_only.csv"]
    assert raw["nanosurf_studio13_spectroscopy_export_csv_names_units_rows.csv"].startswith(
        b"Segment;Time;Z-Axis Sensor;Deflection\r\n;s;m;V\r\n")
    assert b"\r\nHz;m;deg\r\n" in raw[
        "nanosurf_studio13_frequency_sweep_export_csv_names_units_rows.csv"]
    assert b"\r\nHz;m^2/Hz\r\n" in raw[
        "nanosurf_studio13_thermal_tuning_export_csv_names_units_rows.csv"]
    assert b"Force constant, N/m := " in raw[
        "ntmdt_nova_px35_spectroscopy_export_ascii_height_force_fwd_bwd.txt"]
    assert b"\nRetract," in raw["spip67_force_curve_export_csv_direction_column.csv"]
    assert b"# units: Hz V \xc2\xb0\n" in raw[
        "jpk_dp7_frequency_sweep_export_text_amplitude_phase.txt"]
    assert b"Magnitude (dB),Phase (rad)" in raw[
        "bruker_vision64_58_mems_frf_export_csv_db_rad.csv"]
    assert b"Phase (\xb0)\r\n" in raw["nanoscope97_cantilever_tune_export_text_khz.txt"]
    assert b"(pm/sqrt(Hz))" in raw["nanoscope97_thermal_tune_export_asd_pm_rthz.txt"]
    assert b"(m/\xe2\x88\x9aHz)" in raw["asylum_ar16_thermal_export_csv_asd_si.csv"]
    assert raw["gwyddion267_graph_export_text_origin_style_setpoint_sensor_um.txt"].startswith(
        b"Z setpoint             Z sensor             \nTime       Z           Time       Z"
        b"           \n[s]     [\xc2\xb5m]         [s]     [\xc2\xb5m]         \n")
    assert raw["gwyddion267_psd_graph_export_text_plain_units_off_refusal.txt"].startswith(
        b"Frequency       PSD           \n")
    assert raw["park_smartanalysis3_time_series_z_detector_only_refusal.csv"].startswith(
        b"Time(ms),Z Detector(um)\r\n")
