"""Held-out round 55 (tests/data/layouts_round55/, made by scripts/make_layouts_round55.py):
headers and metadata in dialects no earlier round used - serialisers' and printers' text
above the data (Rust '{:#?}', Go '%+v', Julia's println of a Dict, R's str(), a pandas
Series display, MATLAB's disp of a struct, PowerShell 5.1's Export-Csv '#TYPE' line),
log-style lines with timestamps (Python logging with an ISO datefmt and with its default
format, a LabVIEW event log), lines wrapped by Outlook and by vim's 'gq', fixed-width
tables with their own description blocks (astropy MRT, IPAC and fixed_width with a unit
row, PrettyTable, a Fortran column block), metadata after the data (numpy savetxt's
footer, curve_fit and Octave fit summaries, a '[units]' section), a sweep's names
repeated every 50 rows without their units, and constants in other units or with
uncertainties (pN/nm, mN/m, um/V, a lever gain in V/nm, '+/-'), a nominal beside a
calibrated spring constant and one key stated twice; with two refusals by truth,
written before the readers were changed for them.

Every file reads WITHOUT overrides to its truth.json, or raises the DataError its truth
names, checked by test_layouts_corpus.check_file.  Files that do not yet are listed in
CURRENTLY_FAILING with what goes wrong, as strict xfails: a file that starts reading
fails its test until it is taken off the list.
"""

from test_layouts_corpus import round_tests

# name -> what goes wrong today.  First contact on d65de64 (the newest reader;
# the files were frozen before any reader saw them): right 18/28 (64 %), readable files right 16/26 (62 %); refused 6, WRONG 4, crash 0.
CURRENTLY_FAILING: dict[str, str] = {}

ROUND55, TRUTH, _tests = round_tests(55, CURRENTLY_FAILING, new_families=True)
globals().update(_tests)


def test_round55_has_each_kind_equally():
    """Seven files of each kind: no kind is measured on a handful."""
    kinds = [t["kind"] for t in TRUTH.values()]
    assert {kind: kinds.count(kind) for kind in set(kinds)} == {
        "force": 7, "frf": 7, "creep": 7, "thermal": 7}


def test_round55_refusals_by_truth():
    """Two files truly lack what a reader needs, and their truth says what."""
    refused = {name: t["error_contains"] for name, t in TRUTH.items()
               if t["expect"] == "error"}
    assert refused == {
        "matlab_disp_struct_then_writematrix_sensor_unitless_refusal.csv": ["sensor"],
        "matlab_writematrix_psd_arbitrary_units_refusal.csv": ["PSD"]}


def test_round55_constants_truth_follows_docs():
    """The conflicts' truths: the plain key over a qualified one; one key twice, neither."""
    assert TRUTH["numpy_savetxt_header_nominal_and_calibrated_spring_constant.txt"][
        "constants"]["spring_constant"] != 0.01
    assert TRUTH["lab_vi_settings_saved_with_data_spring_constant_twice.txt"][
        "constants"]["spring_constant"] is None


def test_round55_structures_are_in_the_bytes():
    """The structures the writers promise are in the bytes."""
    raw = {name: (ROUND55 / name).read_bytes() for name in TRUTH}
    assert b"Byte-by-byte Description of file: table.dat\n" in raw[
        "astropy_ascii_mrt_force_byte_by_byte_nm_nn.txt"]
    assert b" nN     F       [" in raw["astropy_ascii_mrt_force_byte_by_byte_nm_nn.txt"]
    assert raw["rust_debug_pretty_struct_then_csv_force_si.csv"].startswith(
        b"Calibration {\n    spring_constant: ")
    assert b"e-8\n" in raw["rust_debug_pretty_struct_then_csv_force_si.csv"]
    assert b"# nominal_spring_constant = 0.01 N/m\n" in raw[
        "numpy_savetxt_header_nominal_and_calibrated_spring_constant.txt"]
    assert raw["labview_cluster_labels_constants_pn_per_nm_side_by_side.txt"].startswith(
        b"Spring constant (pN/nm)\t")
    assert b"room temperature,\r\noperator AB\r\n" in raw[
        "outlook_save_as_text_mail_with_pasted_force_csv_wrapped.txt"]
    assert b"\n# E = 1.23e+04 +/- 4.1e+02 Pa\n" in raw[
        "numpy_savetxt_footer_hertz_fit_results_force.txt"]
    assert raw["prettytable_get_string_bordered_force_table.txt"].rstrip().endswith(b"-+")
    assert b"+0000 WARNING  sweep: " in raw["python_logging_iso_datefmt_settings_then_bode_csv.csv"]
    assert raw["go_printf_plus_v_struct_then_encoding_csv_frf.csv"].startswith(b"{StartHz:100 ")
    assert raw["julia_println_dict_then_csv_write_append_lockin_xy.csv"].startswith(
        b'Dict{String, Any}("demod" => 1')
    assert b"\n# output, unwrapped, not zeroed.\n" in raw[
        "vim_gq_wrapped_comment_header_tune_amplitude_phase.txt"]
    assert raw["cpp_sweeper_names_repeated_every_50_rows_units_once.txt"].count(
        b"freq  re  im\n") == 4
    assert raw["cpp_sweeper_names_repeated_every_50_rows_units_once.txt"].count(
        b"Hz  m/V  m/V\n") == 1
    assert b"\n  f0 = 51.2345 +/- 0.0123 kHz\n" in raw[
        "scipy_curve_fit_summary_plus_minus_footer_bode.txt"]
    assert raw["astropy_ascii_ipac_table_frf_real_imag.tbl"].startswith(
        b"\\instrument='Moku:Go FRA'\n")
    assert b"                  m / V|\n|" in raw["astropy_ascii_ipac_table_frf_real_imag.tbl"]
    assert b" | WARN | " in raw["labview_event_log_lines_then_step_table.txt"]
    assert raw["r_str_list_captured_then_write_table_append_creep.csv"].startswith(
        b"List of 4\n $ amplifier    : chr")
    assert b" Column 3: capacitive sensor [um]\n" in raw[
        "fortran_column_block_fixed_width_step_no_names_row.txt"]
    assert b"\ndtype: object\n" in raw["jupyter_pandas_series_display_then_to_csv_creep.csv"]
    assert raw["powershell51_export_csv_type_line_quoted_step.csv"].startswith(
        b"#TYPE System.Management.Automation.PSCustomObject\r\n")
    assert b"\nt_s,u_V,sensor\n" in raw[
        "matlab_disp_struct_then_writematrix_sensor_unitless_refusal.csv"]
    assert raw["c_program_units_section_after_data_step.txt"].endswith(
        b"\n[units]\nt = s\nu = V\ny = um\n")
    assert b" +/- " in raw["lab_script_header_spring_constant_plus_minus_thermal.txt"]
    assert b" V/nm\n" in raw["matlab_fprintf_header_k_mn_per_m_lever_gain_v_per_nm.txt"]
    assert b" mN/m\n" in raw["matlab_fprintf_header_k_mn_per_m_lever_gain_v_per_nm.txt"]
    assert b"\nINFO:thermal:InvOLS = " in raw[
        "python_logging_default_format_constants_pn_nm_um_v_psd.txt"]
    assert b"\nFit results\n" in raw["octave_fprintf_fit_summary_footer_spring_constant.txt"]
    assert b"PSD (a.u.)" in raw["matlab_writematrix_psd_arbitrary_units_refusal.csv"]
    assert raw["lab_vi_settings_saved_with_data_spring_constant_twice.txt"].count(
        b"SpringConstant=") == 2
    assert raw["astropy_ascii_fixed_width_header_rows_name_unit_psd.txt"].split(b"\n")[1] \
        .strip(b"| ").endswith(b"m2 / Hz")
