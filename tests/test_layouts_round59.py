"""Held-out round 59 (tests/data/layouts_round59/, made by scripts/make_layouts_round59.py):
several records in one file, as AFM labs make them, in tools and options round 54 did not
use - shell joins (head/tail -q, tail -n +1, cmd's ASCII copy with its Ctrl-Z, type of
several files, csvkit's csvstack -g, awk's header-once join), PowerShell's Format-Table |
Out-File -Append (UTF-16) and Tee-Object -Append, terminal captures (script -a, Tera Term,
minicom), lab scripts' loops (csv.DictWriter, pandas into an open handle and concat with
keys, R's write.table to a connection, sink with write.csv, write.table(append = TRUE)
after cat, MATLAB writetable 'append', Octave save -append -ascii, a C program's gnuplot
data sets, numpy footers, a JSON line per tune), LabVIEW's Write To Spreadsheet File and
Write to Text File, and sheets pasted below (Excel Unicode Text, Excel for Mac, Excel CSV
with each tune's constants, Google Sheets TSV), with two refusals by truth, written
before the readers were changed for them.

Every file reads WITHOUT overrides to its truth.json (the first record, with that
record's own constants), or raises the DataError its truth names, checked by
test_layouts_corpus.check_file; a force file of several curves also gives
``read_force_curves`` its truth's ``curves``.  Files that do not yet are listed in
CURRENTLY_FAILING (CURVES_FAILING for the count) with what goes wrong, as strict
xfails: a file that starts reading fails its test until it is taken off the list.
"""

from test_layouts_corpus import curve_count_tests, round_tests

# name -> what goes wrong today.  First contact on b5eb755 (the newest reader;
# the files were frozen before any reader saw them): right 22/28 (79 %), readable files right 20/26 (77 %); refused 4, WRONG 2, crash 0.
CURRENTLY_FAILING: dict[str, str] = {
    'numpy_savetxt_header_footer_per_tune_fit_k_after_block.txt':
        'WRONG at first contact: spring_constant None, truth 0.2761.  A doubtful truth: the '
        "'# fit: k' line after tune 1's rows is as much above tune 2, and docs/io.md's rule "
        '(repeated records keep the values above them) gives it to no one tune',
}
# name -> why read_force_curves does not yet return the truth's number of curves.
CURVES_FAILING: dict[str, str] = {}

ROUND59, TRUTH, _tests = round_tests(59, CURRENTLY_FAILING, new_families=True)
globals().update(_tests)
globals().update(curve_count_tests(59, ROUND59, TRUTH, CURVES_FAILING))



def test_round59_has_each_kind_equally():
    """Seven files of each kind: no kind is measured on a handful."""
    kinds = [t["kind"] for t in TRUTH.values()]
    assert {kind: kinds.count(kind) for kind in set(kinds)} == {
        "force": 7, "frf": 7, "creep": 7, "thermal": 7}


def test_round59_refusals_by_truth():
    """Two files truly lack what a reader needs, and their truth says what."""
    refused = {name: t["error_contains"] for name, t in TRUTH.items()
               if t["expect"] == "error"}
    assert refused == {
        "awk_nr1_fnr_gt1_header_once_sr865_scans_r_only_refusal.csv": ["phase"],
        "minicom_capture_stage_controller_steps_no_time_refusal.txt": ["time"]}


def _text(name):
    return (ROUND59 / name).read_bytes().decode(TRUTH[name]["encoding"])


def test_round59_records_are_in_the_bytes():
    """The structures the writers promise are in the bytes: several records each."""
    three = {
        "cmd_copy_ascii_plus_three_jpk_dp_text_exports_ctrl_z.txt": "# segment: extend\n",
        "python_csv_dictwriter_writeheader_each_open_curve_column.csv":
            "curve,setpoint_nN,segment,z_um,force_nN\r\n",
        "r_write_table_connection_writelines_banner_direction_curves.txt":
            "direction\tz_nm\tdefl_nm\n",
        "google_sheets_download_tsv_three_curves_pasted_below_titles.tsv":
            "\tDeflection retract (nm)\r\n",
        "powershell51_format_table_out_file_append_utf16_curves.txt":
            "\r\nSegment            Z (nm)",
        "c_program_printf_gnuplot_data_sets_per_stiffness.dat": "# f_Hz re_m_per_V im_m_per_V\n",
        "excel365_unicode_text_sweeps_pasted_below_utf16.txt":
            "Frequency (kHz)\tAmplitude (nm/V)\tPhase (deg)\r\n",
        "powershell7_tee_object_append_bode_script_runs.txt": " ==\r\n",
        "r_sink_append_write_csv_row_names_per_sweep.txt":
            '"","freq_Hz","re_m_per_V","im_m_per_V"\n',
        "labview_write_to_text_file_append_timestamp_banner_steps.txt":
            "Time (s)\tCommand (V)\tDisplacement (um)\r\n",
        "octave9_save_append_ascii_after_fprintf_step_headers.txt": "% t_s u_V y_um\n",
        "teraterm5_log_append_stage_controller_step_runs_ms_mv_nm.log": "t_ms,u_mV,y_nm\r\n",
        "excel_mac_csv_macintosh_step_sheets_pasted_below_cr.csv":
            "\rTime (s),Drive (V),Sensor (\u00b5m)\r",
        "util_linux_script_a_three_step_runs_typescript.txt": "\nScript done on ",
        "pandas_to_csv_open_handle_loop_header_each_blank_line_steps.tsv": "t [s]\tu [V]\ty [nm]\n",
        "minicom_capture_stage_controller_steps_no_time_refusal.txt": "u_V,y_um\r\n",
        "cmd_type_three_jpk_tnd_files_redirected.txt": "# spring constant: ",
        "tail_n1_three_nanoscope_thermal_tune_exports.txt": " <==\n\\*Thermal Tune list\n",
        "excel365_csv_tune_sheets_pasted_below_constants_each.csv": "Spring constant (N/m),",
        "r_cat_comment_write_table_append_names_first_only_tunes.txt": "# tune ",
        "numpy_savetxt_header_footer_per_tune_fit_k_after_block.txt": "# fit: f0 = ",
        "python_json_dumps_meta_line_per_tune_then_rows.txt": '{"tune": ',
    }
    for name, marker in three.items():
        assert _text(name).count(marker) == 3, name
    once = {
        "bash_head_n1_tail_q_n2_join_segment_label_curves.csv": "segment,z_nm,deflection_nm\n",
        "labview_write_to_spreadsheet_file_append_transposed_curves.txt": "Z extend (um)",
        "csvkit_csvstack_group_column_sweep_bode_exports.csv": "sweep,Frequency (Hz)",
        "matlab_writetable_writemode_append_names_once_stiffness_column.txt":
            "Stiffness_N_per_m\tFrequency_Hz",
        "awk_nr1_fnr_gt1_header_once_sr865_scans_r_only_refusal.csv": "Frequency (Hz),R (V)\n",
        "r_cat_comment_write_table_append_names_first_only_tunes.txt": '"freq_Hz" "psd_V2_per_Hz"',
        "pandas_concat_keys_multiindex_to_csv_tunes.csv": "tune,,frequency (Hz),PSD (V^2/Hz)\n",
    }
    for name, marker in once.items():
        assert _text(name).count(marker) == 1, name
    raw = {name: (ROUND59 / name).read_bytes() for name in TRUTH}
    assert raw["cmd_copy_ascii_plus_three_jpk_dp_text_exports_ctrl_z.txt"].endswith(b"\n\x1a")
    assert raw["powershell51_format_table_out_file_append_utf16_curves.txt"].startswith(
        b"\xff\xfeC\x00")
    assert raw["excel365_unicode_text_sweeps_pasted_below_utf16.txt"].startswith(b"\xff\xfeT\x00")
    assert b"\n" not in raw["excel_mac_csv_macintosh_step_sheets_pasted_below_cr.csv"]
    assert b"Sensor (\xb5m)" in raw["excel_mac_csv_macintosh_step_sheets_pasted_below_cr.csv"]
    assert _text("csvkit_csvstack_group_column_sweep_bode_exports.csv").count("\n3,") > 0
    assert _text("pandas_concat_keys_multiindex_to_csv_tunes.csv").count("\n3,0,") == 1
    assert _text("matlab_writetable_writemode_append_names_once_stiffness_column.txt").count(
        "\r\n2\t") > 0
    assert _text("c_program_printf_gnuplot_data_sets_per_stiffness.dat").count("\n\n\n# sweep") == 2
