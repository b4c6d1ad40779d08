"""Held-out round 58 (tests/data/layouts_round58/, made by scripts/make_layouts_round58.py):
headers and metadata in dialects rounds 55 and 56 did not use - printed objects (Rust's
one-line Debug, Go's '%#v' and map print, argparse Namespace, SimpleNamespace, pydantic's
str(), '{x = }' f-strings, Julia NamedTuples, positional structs and Unitful quantities,
R's print() of a list and write.dcf, Octave's struct display, Qt's qDebug of a
QVariantMap), config serialisers (Boost.PropertyTree INFO, LabVIEW Flatten To XML, Qt
QSettings INI with percent-encoded keys, macOS 'defaults read' ASCII plists, Igor
keyword-value lists, C '#define' blocks, MATLAB assignment lines, Go tabwriter), log and
console lines (Python warnings on stderr, Rust tracing, PI GCS 'SPA?' answers), and
constants in N/cm, pN/nm, mN/m, a lever gain in V/nm, 'N m^-1', with '±', in a footer,
nominal beside calibrated and one stated before and after the data - with two refusals
by truth, written before the readers were changed for them.

Every file reads WITHOUT overrides to its truth.json, or raises the DataError its truth
names, checked by test_layouts_corpus.check_file.  Files that do not yet are listed in
CURRENTLY_FAILING with what goes wrong, as strict xfails: a file that starts reading
fails its test until it is taken off the list.
"""

from test_layouts_corpus import round_tests

# name -> what goes wrong today.  First contact on b5eb755 (the newest reader;
# the files were frozen before any reader saw them): right 22/28 (79 %), readable files right 20/26 (77 %); refused 1, WRONG 5, crash 0.
CURRENTLY_FAILING: dict[str, str] = {
    'igor_keyword_list_note_line_then_save_delimited_force_si.txt':
        "refused at first contact: column 'ZSnsr_Ext' (z) has no unit; pass units={'z': 'UNIT'}. "
        "Left so: the file states no unit for its waves, and docs/io.md gives a column a unit "
        "only from what the file says; the truth's SI is the writer's knowledge of Igor",
}

ROUND58, TRUTH, _tests = round_tests(58, CURRENTLY_FAILING, new_families=True)
globals().update(_tests)


def test_round58_has_each_kind_equally():
    """Seven files of each kind: no kind is measured on a handful."""
    kinds = [t["kind"] for t in TRUTH.values()]
    assert {kind: kinds.count(kind) for kind in set(kinds)} == {
        "force": 7, "frf": 7, "creep": 7, "thermal": 7}


def test_round58_refusals_by_truth():
    """Two files truly lack what a reader needs, and their truth says what."""
    refused = {name: t["error_contains"] for name, t in TRUTH.items()
               if t["expect"] == "error"}
    assert refused == {
        "go_printf_hash_v_struct_then_csv_deflection_unitless_refusal.csv": ["defl"],
        "qt_qdebug_qvariantmap_then_csv_mag_db_unitless_refusal.csv": ["magnitude"]}


def test_round58_structures_are_in_the_bytes():
    """The structures the writers promise are in the bytes."""
    raw = {name: (ROUND58 / name).read_bytes() for name in TRUTH}
    assert raw["rust_debug_oneline_struct_then_csv_force_nm.csv"].startswith(
        b"Calibration { spring_constant: ")
    assert b" N/cm', invols='" in raw[
        "python_argparse_namespace_string_units_n_per_cm_then_csv_force.txt"]
    assert b"\r\n<Name>Spring constant (N/m)</Name>\r\n<Val>" in raw[
        "labview_flatten_to_xml_cluster_then_spreadsheet_force_um_v.txt"]
    assert raw["igor_keyword_list_note_line_then_save_delimited_force_si.txt"].startswith(
        b"SpringConstant:")
    assert b'\n    spring_constant "' in raw[
        "cpp_boost_ptree_write_info_quoted_units_then_csv_force.txt"]
    assert b" nominal_spring_constant=0.2 spring_constant=" in raw[
        "pydantic_str_nominal_and_calibrated_k_then_csv_force.txt"]
    assert b"\n constants per point\n" in raw["r_write_dcf_settings_then_write_csv_bode.csv"]
    assert b"\n#define DRIVE_V 0.05 /* V, on the z piezo */\n" in raw[
        "c_define_block_settings_then_printf_frf_mag_phase.txt"]
    assert b"  scalar structure containing the fields:\n" in raw[
        "octave_struct_display_then_dlmwrite_tune_amp_phase.txt"]
    assert raw["python_simplenamespace_repr_then_csv_step_um.csv"].startswith(b"namespace(")
    assert b"\n$gain_um_per_V\n[1] 1.52\n" in raw[
        "r_print_list_dollar_blocks_then_write_table_step.txt"]
    assert b"\n--- run summary ---\n" in raw["cpp_settings_footer_after_step_data.txt"]
    assert raw["pipython_qspa_gcs_answers_then_csv_step.txt"].startswith(
        b"1 0x07000000=1.000000e+02\n")
    assert b" N m^-1\n" in raw["julia_unitful_println_lines_then_csv_psd.csv"]
    assert b"\nlever_gain_V_per_nm = " in raw[
        "python_fstring_debug_lever_gain_v_per_nm_k_mn_per_m_psd.txt"]
    assert raw["c_program_k_in_header_and_refit_k_in_footer_psd.txt"].count(b"# k: ") == 2
    assert "×10⁻⁸ m/V".encode() in raw["python_uncertainties_pretty_format_header_psd_m2.txt"]
    assert b"\nspring%20constant=" in raw["qt_qsettings_ini_percent_encoded_keys_then_psd.txt"]
    assert raw["go_println_map_settings_then_csv_psd_m2.csv"].startswith(
        b"map[invols_m_per_V:")
    assert b"\n    springConstant = " in raw["macos_defaults_read_ascii_plist_then_tab_psd.txt"]
