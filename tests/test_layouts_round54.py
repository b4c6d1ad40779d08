"""Held-out round 54 (tests/data/layouts_round54/, made by scripts/make_layouts_round54.py):
several records in one file, as AFM labs make them - a script's loop writing one block
per run (set-point series of force curves, a frequency response per contact stiffness,
creep steps of several sizes, repeated thermal tunes), 'append to file' saves of LabVIEW
VIs and Igor, exports joined by shell and desktop tools (bash, awk, paste, cmd's
'type >>', PowerShell's Set-Content and Add-Content, Excel and LibreOffice sheets pasted
below or side by side), with two refusals by truth, written before the readers were
changed for them.

Every file reads WITHOUT overrides to its truth.json (the first record, with that
record's own constants), or raises the DataError its truth names, checked by
test_layouts_corpus.check_file; a force file of several curves also gives
``read_force_curves`` its truth's ``curves``.  Files that do not yet are listed in
CURRENTLY_FAILING (CURVES_FAILING for the count) with what goes wrong, as strict
xfails: a file that starts reading fails its test until it is taken off the list.
"""

from test_layouts_corpus import curve_count_tests, round_tests

# name -> what goes wrong today.  First contact on d65de64 (the newest reader;
# the files were frozen before any reader saw them): right 25/28 (89 %), readable files right 23/26 (88 %); refused 3, WRONG 0, crash 0.
CURRENTLY_FAILING: dict[str, str] = {}
# name -> why read_force_curves does not yet return the truth's number of curves.  First contact on
# d65de64: 4 of 7 counts right (the Excel file refused; the Nanonis join and the data.table
# loop gave their first curve only, with a warning naming the rows left out).
CURVES_FAILING: dict[str, str] = {}

ROUND54, TRUTH, _tests = round_tests(54, CURRENTLY_FAILING, new_families=True)
globals().update(_tests)
globals().update(curve_count_tests(54, ROUND54, TRUTH, CURVES_FAILING))



def test_round54_has_each_kind_equally():
    """Seven files of each kind: no kind is measured on a handful."""
    kinds = [t["kind"] for t in TRUTH.values()]
    assert {kind: kinds.count(kind) for kind in set(kinds)} == {
        "force": 7, "frf": 7, "creep": 7, "thermal": 7}


def test_round54_refusals_by_truth():
    """Two files truly lack what a reader needs, and their truth says what."""
    refused = {name: t["error_contains"] for name, t in TRUTH.items()
               if t["expect"] == "error"}
    assert refused == {
        "coolterm_capture_append_gauge_logger_sensor_only_refusal.txt": ["command"],
        "numpy_savetxt_one_handle_repeated_tunes_no_units_refusal.txt": ["unit"]}


def test_round54_records_are_in_the_bytes():
    """The structures the writers promise are in the bytes: several records each."""
    raw = {name: (ROUND54 / name).read_bytes() for name in TRUTH}
    count = {
        "matlab_fprintf_loop_setpoint_series_label_blocks.txt": b"segment\tz_nm\tdefl_nm\n",
        "excel365_csv_utf8_three_curve_sheets_pasted_below.csv":
            b"Z Extend (nm),Defl Extend (V),Z Retract (nm),Defl Retract (V)\r\n",
        "powershell51_get_content_set_content_three_ar16_force_csv.csv":
            b"SpringConstant,",
        "nanonis_z_spectroscopy_dat_files_joined_cmd_for_type.dat": b"\n[DATA]\n",
        "numpy_savetxt_one_handle_setpoint_loop_ramps.txt": b"# z (m) deflection (m)\n",
        "moku_lab_fra_csv_exports_joined_by_cat.csv":
            b"% Frequency (Hz), Channel 1 Magnitude (dB), Channel 1 Phase (deg)\n",
        "excel_dede_sheets_pasted_below_frf_per_contact_stiffness.csv":
            b"Frequenz (Hz);Amplitude (dB);Phase (\xb0)\r\n",
        "awk_fnr_filename_comment_join_tune_files.txt": b"# f_Hz amp_V phase_deg\n",
        "cmd_batch_echo_banner_type_append_park_sweeps.csv": b".csv ===== \r\n",
        "igor9_save_j_w_append_loop_three_sweeps_wave_names.txt":
            b"freq_Hz\tamp_V\tphase_deg\r\n",
        "libreoffice_calc_three_step_sheets_pasted_below.csv":
            "Time (s),Drive (V),Sensor (\u00b5m)\n".encode(),
        "coolterm_capture_append_gauge_logger_sensor_only_refusal.txt":
            b"millis,gauge_um\r\n",
        "powershell51_add_content_banner_per_step_run.txt":
            b"Time [s]\tPiezo drive [V]\tCapacitive sensor [nm]\r\n",
        "r_write_table_append_col_names_again_steps.csv": b'"t_s","drive_V","sensor_nm"\n',
        "labview_lvm_append_one_segment_per_step_size.lvm":
            b"X_Value\tCommand\tSensor\tComment\r\n",
        "bash_for_loop_echo_banner_cat_step_logs.txt": b"Time (s)\tDrive (V)\tSensor (um)\n",
        "numpy_savetxt_one_handle_repeated_tunes_no_units_refusal.txt": b"# f psd\n",
        "matlab_fprintf_header_dlmwrite_append_per_tune.txt": b"% f (Hz)\tPSD (m^2/Hz)\n",
        "cat_three_ar16_thermal_export_csv_constants_each.csv": b"SpringConstant,",
        "labview_write_delimited_spreadsheet_append_rows_per_tune.csv":
            b"PSD (V^2/Hz),",
        "python_loop_ini_sections_per_tune_constants.txt":
            b"frequency_Hz\tpsd_V2_per_Hz\n",
        "r_sink_cat_print_dataframe_per_tune.txt": b" freq_Hz psd_m2_per_Hz\n",
    }
    for name, marker in count.items():
        assert raw[name].count(marker) == 3, name
    assert raw["excel365_csv_utf8_three_curve_sheets_pasted_below.csv"].startswith(
        b"\xef\xbb\xbfCurve 1 (setpoint 0.2 V),,,\r\n")
    assert raw["excel_frfr_two_curve_sheets_pasted_side_by_side.csv"].split(b"\r\n")[1] \
        .count(b"Z approach (\xb5m);Force approach (nN)") == 2
    assert raw["r_datatable_fwrite_append_loop_setpoint_column.csv"].count(
        b"setpoint_nN,segment,z_nm,defl_nm") == 1
    assert raw["r_datatable_fwrite_append_loop_setpoint_column.csv"].count(
        b"\n2,approach,") > 0
    assert raw["polars_write_csv_concat_setpoints_sweep_column.csv"].count(b"\n2,2.0,") > 0
    assert raw["julia_csvjl_write_append_loop_repeat_column_steps.csv"].count(b"\n3,") > 0
    assert raw["pandas_to_csv_mode_a_header_once_record_column_psd.csv"].count(b"\n2,") > 0
    assert raw["paste_two_vna_trace_files_mag_phase_side_by_side.csv"].startswith(
        b"Frequency [Hz],Trc1 S21 dB Mag [dB],Frequency [Hz],Trc2 S21 Phase [deg]\n")
