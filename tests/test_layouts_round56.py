"""Held-out round 56 (tests/data/layouts_round56/, made by scripts/make_layouts_round56.py):
headers and metadata saved with the data in dialects no earlier round used - config and
serialiser formats (an Apple plist from plistlib, JSON5 with comments, Clojure's EDN, a
Racket alist and an SBCL plist, REGEDIT4 registry syntax, a docker env file, Typesafe
HOCON, Java .properties with '\\u00B0', YAML in flow style, Go's encoding/xml), printed
objects (a dataclass and a namedtuple repr, pint Quantities, Swift's dump(), R's dput(),
Ruby 3.4's p, Kotlin's toString, Julia's @show, PowerShell 7's Format-List), log lines
(Go slog, Rust env_logger, C++ spdlog, loguru, .NET's two-line console records),
constants in other units (pN/nm, nm/mV, mN/m) or with a '±', settings between the
extend and retract blocks and an InvOLS stated twice (before and after a realignment);
with two refusals by truth, written before the readers were changed for them.

Every file reads WITHOUT overrides to its truth.json, or raises the DataError its truth
names, checked by test_layouts_corpus.check_file.  Files that do not yet are listed in
CURRENTLY_FAILING with what goes wrong, as strict xfails: a file that starts reading
fails its test until it is taken off the list.
"""

from test_layouts_corpus import round_tests

# name -> what goes wrong today.  First contact on a6a4b9c (the newest reader;
# the files were frozen before any reader saw them): right 19/28 (68 %), readable files right 17/26 (65 %); refused 0, WRONG 9, crash 0.
CURRENTLY_FAILING: dict[str, str] = {}

ROUND56, TRUTH, _tests = round_tests(56, CURRENTLY_FAILING, new_families=True)
globals().update(_tests)


def test_round56_has_each_kind_equally():
    """Seven files of each kind: no kind is measured on a handful."""
    kinds = [t["kind"] for t in TRUTH.values()]
    assert {kind: kinds.count(kind) for kind in set(kinds)} == {
        "force": 7, "frf": 7, "creep": 7, "thermal": 7}


def test_round56_refusals_by_truth():
    """Two files truly lack what a reader needs, and their truth says what."""
    refused = {name: t["error_contains"] for name, t in TRUTH.items()
               if t["expect"] == "error"}
    assert refused == {
        "python_namedtuple_repr_then_csv_sensor_unitless_refusal.csv": ["sensor"],
        "c_program_constants_header_psd_column_unitless_refusal.txt": ["psd"]}


def test_round56_constants_truth_follows_docs():
    """An InvOLS stated twice with different values is not used; other units converted."""
    loguru = TRUTH["loguru_lines_invols_before_and_after_realignment_psd.txt"]["constants"]
    assert loguru["invols"] is None and loguru["spring_constant"] is not None
    env = TRUTH["docker_env_file_echoed_then_csv_force_nm_per_mv.txt"]["constants"]
    assert 1e-8 < env["invols"] < 1e-7                      # nm/mV read as 1e-6 m/V
    pn = TRUTH["python_dataclass_repr_pn_per_nm_then_csv_force_volts.txt"]["constants"]
    assert pn["spring_constant"] < 1.0                      # pN/nm read as 1e-3 N/m


def test_round56_structures_are_in_the_bytes():
    """The structures the writers promise are in the bytes."""
    raw = {name: (ROUND56 / name).read_bytes() for name in TRUTH}
    assert b'<!DOCTYPE plist PUBLIC "-//Apple//DTD PLIST 1.0//EN"' in raw[
        "macos_plistlib_xml_settings_then_csv_force_si.txt"]
    assert b"\t<key>SpringConstant</key>\n\t<real>" in raw[
        "macos_plistlib_xml_settings_then_csv_force_si.txt"]
    assert b", // N/m, thermal tune" in raw[
        "electron_app_json5_settings_with_comments_then_csv_force_nm.txt"]
    assert raw["clojure_prn_edn_map_then_csv_force_nm.csv"].startswith(b'{:probe "MLCT-E", ')
    assert b"Calibration(spring_constant_pN_per_nm=" in raw[
        "python_dataclass_repr_pn_per_nm_then_csv_force_volts.txt"]
    assert b"\nAFM_INVOLS_NM_PER_MV=" in b"\n" + raw[
        "docker_env_file_echoed_then_csv_force_nm_per_mv.txt"]
    assert b' level=INFO msg="thermal fit done" spring_constant_N_per_m=' in raw[
        "go_slog_texthandler_calibration_lines_then_csv_force_nm.csv"]
    between = raw["c_program_constants_between_extend_and_retract_blocks.txt"]
    assert between.index(b"mN/m") > between.index(b"# segment: extend") > 0
    assert between.index(b"# segment: retract") > between.index(b"mN/m")
    assert raw["vbnet_tune_settings_regedit4_syntax_then_bode_csv.txt"].startswith(
        b"REGEDIT4\r\n\r\n[HKEY_CURRENT_USER\\Software\\")
    assert b'"Points"=dword:000000c8\r\n' in raw[
        "vbnet_tune_settings_regedit4_syntax_then_bode_csv.txt"]
    assert raw["racket_write_alist_settings_then_frf_real_imag.txt"].startswith(
        b'((instrument . "Moku:Go") (start-hz . 200)')
    assert b"units: {X: V,\n#     Y: V, frequency: Hz}}\n" in raw[
        "pyyaml_flow_style_comment_header_lockin_xy.csv"]
    assert b"[2026-12-24T09:12:44Z INFO  bode_sweep] " in raw[
        "rust_env_logger_lines_then_csv_bode.csv"]
    assert raw["r_dput_list_then_write_csv_tune_r_theta.csv"].startswith(
        b'list(lockin = "SR865", ')
    assert b"] [fra] [warning] " in raw[
        "cpp_spdlog_default_pattern_lines_then_tab_frf_re_im.txt"]
    assert raw["scala_typesafe_config_hocon_render_then_csv_tune_khz.txt"].startswith(
        b'sweep {\n    drive="100 mV"\n')
    assert b":GAIN-UM-PER-V 1.52d0 " in raw["sbcl_prin1_plist_then_format_step_table.txt"]
    assert b"\ngain_um_per_V = 1.52\n" in raw["julia_show_macro_lines_then_writedlm_step.txt"]
    assert raw["powershell7_format_list_settings_then_convertto_csv_step.csv"].startswith(
        b"\r\nAmplifier    : E-505\r\n")
    assert raw["ruby34_p_hash_then_csv_generate_step.csv"].startswith(
        b'{amplifier: "E-505", gain_um_per_v: 1.52, ')
    assert raw["dotnet_console_logger_two_line_records_then_step_csv.txt"].startswith(
        b"info: StepRig.Acquisition[0]\r\n      Amplifier")
    assert raw["kotlin_data_class_tostring_then_csv_step_java_doubles.csv"].startswith(
        b"StepConfig(amplifier=E-505, ")
    assert b"E-" in raw["kotlin_data_class_tostring_then_csv_step_java_doubles.csv"]
    assert b"\ntemperature=" in raw["java_properties_store_thermal_unicode_escapes.txt"]
    assert b"\\u00B0C\n" in raw["java_properties_store_thermal_unicode_escapes.txt"]
    assert b"probe=HQ\\:NSC36/B\n" in raw["java_properties_store_thermal_unicode_escapes.txt"]
    assert raw["swift_dump_struct_then_csv_thermal_psd_m2.txt"].startswith(
        "▿ ThermalTune.Calibration\n  - springConstant: ".encode())
    assert raw["loguru_lines_invols_before_and_after_realignment_psd.txt"].count(
        b" - InvOLS = ") == 2
    assert " ± ".encode() in raw["julia_measurements_plus_minus_header_then_csv_psd.csv"]
    assert b"<Quantity(" in raw["jupyter_print_dict_of_pint_quantities_then_csv_psd.txt"]
    assert b'  <InvOLS unit="nm/V">' in raw[
        "go_xml_marshalindent_calibration_unit_attrs_then_csv_psd.txt"]
    assert b"\nf psd\n" in raw["c_program_constants_header_psd_column_unitless_refusal.txt"]
    assert b"\nt_s,u_V,sensor\n" in raw[
        "python_namedtuple_repr_then_csv_sensor_unitless_refusal.csv"]
