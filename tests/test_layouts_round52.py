"""Held-out round 52 (tests/data/layouts_round52/, made by scripts/make_layouts_round52.py):
the structures lab files take - several records in one file (PowerShell 5.1's
'Get-Content a, b > c' in UTF-16 and 'Export-Csv -Append', 'tail -n +1' and 'more'
banners, an awk join, cmd's 'copy a+b' with its Ctrl-Z, 'tee -a' of two runs, LTspice's
'.step' runs), session captures (script(1), Start-Transcript, MATLAB's diary, psql and
sqlite3 output), key-value dialects not used before (R's write.dcf, pprint, Fortran
NAMELIST, HTTP headers from 'curl -i', a C block comment, f-string '=' prints, batch
echo lines), pages (pr(1), ngspice's print) and data with a trailing summary (pandas
describe(), lmfit's fit_report(), gnuplot's fit.log), with two refusals by truth,
written before the readers were changed for them.

Every file reads WITHOUT overrides to its truth.json, or raises the DataError its truth
names, checked by test_layouts_corpus.check_file.  Files that do not yet are listed in
CURRENTLY_FAILING with what goes wrong, as strict xfails: a file that starts reading
fails its test until it is taken off the list.
"""

from test_layouts_corpus import round_tests

# Cut after measuring to stay under 20 kB (re-measured on the same reader, same verdicts):
# powershell51_get_content_two_jpk_force_texts_utf16.txt from 110 + 110 to 40 + 40 points,
# tail_n1_two_nanosurf_studio_force_csv_file_banners.csv from 100 + 100 to 90 + 90,
# ltspice_step_param_export_text_three_runs.txt from 150 to 90 points per run.
# name -> what goes wrong today.  First contact on c16bd4e (the newest reader;
# the files were frozen before any reader saw them): right 20/28 (71 %), readable files right 18/26 (69 %); refused 4, WRONG 4, crash 0.
CURRENTLY_FAILING: dict[str, str] = {
}

ROUND52, TRUTH, _tests = round_tests(52, CURRENTLY_FAILING, new_families=True)
globals().update(_tests)


def test_round52_has_each_kind_equally():
    """Seven files of each kind: no kind is measured on a handful."""
    kinds = [t["kind"] for t in TRUTH.values()]
    assert {kind: kinds.count(kind) for kind in set(kinds)} == {
        "force": 7, "frf": 7, "creep": 7, "thermal": 7}


def test_round52_refusals_by_truth():
    """Two files truly lack what a reader needs, and their truth says what."""
    refused = {name: t["error_contains"] for name, t in TRUTH.items()
               if t["expect"] == "error"}
    assert refused == {
        "sqlite3_mode_column_sensor_log_refusal.txt": ["command"],
        "fortran_namelist_psd_program_no_units_refusal.txt": ["unit"]}


def test_round52_structures_are_in_the_bytes():
    """The structures the writers promise are in the bytes."""
    raw = {name: (ROUND52 / name).read_bytes() for name in TRUTH}
    ps = raw["powershell51_get_content_two_jpk_force_texts_utf16.txt"]
    assert ps.startswith(b"\xff\xfe#\x00 \x00j\x00p\x00k\x00")
    assert ps.decode("utf-16").count("# jpk-data-file: spm-forcefile\r\n") == 2
    assert raw["powershell51_export_csv_append_two_curves_type_line.csv"].startswith(
        b"#TYPE System.Management.Automation.PSCustomObject\r\n")
    tail = raw["tail_n1_two_nanosurf_studio_force_csv_file_banners.csv"]
    assert tail.startswith(b"==> fc_0001.csv <==\n") and b"\n\n==> fc_0002.csv <==\n" in tail
    assert raw["pr_paginated_asylum_ar16_force_export_csv.txt"].count(b"Page ") == 2
    assert raw["awk_fnr_join_two_force_csv_names_once.csv"].count(b"segment,") == 1
    assert b"Step Information: Cp=47n  (Run: 3/3)\r\n" in raw[
        "ltspice_step_param_export_text_three_runs.txt"]
    assert raw["ngspice_print_ac_paginated_complex.txt"].count(b"\f") == 2
    assert b"\ncount,150.0,150.0,150.0\n" in raw["pandas_to_csv_then_describe_appended_frf.csv"]
    assert raw["curl_include_http_headers_moku_fra_csv.txt"].startswith(
        b"HTTP/1.1 200 OK\r\n")
    assert b"\n[[Variables]]\n" in raw["lmfit_fit_report_appended_after_tune_frf.txt"]
    assert raw["more_two_mfli_python_sweeps_colon_banners.csv"].count(b"::::::::::::::\n") == 4
    assert raw["script1_typescript_python_serial_step_logger.txt"].startswith(
        b"Script started on ")
    assert raw["psql_aligned_select_step_rows_footer.txt"].endswith(b"\n(200 rows)\n\n")
    assert raw["powershell_start_transcript_step_run.txt"].startswith(
        b"\xef\xbb\xbf**********************\r\nWindows PowerShell transcript start\r\n")
    assert b"\r\n>> diary off\r\n" in raw["matlab_diary_fprintf_step_table.txt"]
    assert raw["tee_append_two_step_runs_banner_blocks.txt"].count(b"=== run ") == 2
    assert raw["windows_copy_ascii_two_step_logs_ctrl_z.csv"].endswith(b"\r\n\x1a")
    assert raw["fortran_namelist_psd_program_no_units_refusal.txt"].startswith(b"&RUN\n")
    assert b"Final set of parameters" in raw["gnuplot_fit_log_appended_to_psd_dat.txt"]
    assert raw["paste_freq_and_psd_savetxt_files.txt"].startswith(b"# f (Hz)\t# PSD (m^2/Hz)\n")
    assert raw["c_program_block_comment_calibration_psd.txt"].startswith(b"/*\n")
    assert raw["sqlite3_mode_line_psd_rows.txt"].startswith(b"         f_hz = ")
    assert b" N/m \r\n" in raw["windows_batch_echo_header_type_psd.txt"]
    assert raw["python_fstring_debug_prints_then_psd_rows.txt"].startswith(b"k_N_per_m=")
    assert b"\r\n 'k_N_per_m': " in raw["python_pprint_meta_dict_then_csv_force.csv"]
    assert b'\n"Segment","Extension (nm)","Deflection (nm)"\n' in raw[
        "r_write_dcf_then_write_table_append_force.csv"]
