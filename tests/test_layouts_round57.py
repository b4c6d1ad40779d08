"""Held-out round 57 (tests/data/layouts_round57/, made by scripts/make_layouts_round57.py):
tables as the libraries and tools between the instrument and the fitter print or
serialise them - tabulate (grid, psql, fancy_grid, github, asciidoc, jira), rich,
texttable, terminaltables, polars' and duckdb's printed frames, the sqlite3 shell's box,
markdown and table modes, the MySQL client, psql's unaligned output, astropy's ascii.rst,
ascii.latex, ascii.aastex and ascii.fixed_width_two_line, pandas' Styler.to_latex,
Styler.to_string and to_latex(longtable=True), h5dump, R's print of a matrix and an
Excel 365 is-IS CSV - with two refusals by truth, written before the readers were
changed for them.

Every file reads WITHOUT overrides to its truth.json, or raises the DataError its truth
names, checked by test_layouts_corpus.check_file.  Files that do not yet are listed in
CURRENTLY_FAILING with what goes wrong, as strict xfails: a file that starts reading
fails its test until it is taken off the list.
"""

from test_layouts_corpus import round_tests

# Cut after measuring to stay under 20 kB (re-measured on the same reader, same verdict):
# tabulate_fancy_grid_psd_khz_v2hz.txt from 200 to 140 points.
# name -> what goes wrong today.  First contact on a6a4b9c (the newest reader;
# the files were frozen before any reader saw them): right 21/28 (75 %), readable files right 20/26 (77 %); refused 7, WRONG 0, crash 0.
CURRENTLY_FAILING: dict[str, str] = {}

ROUND57, TRUTH, _tests = round_tests(57, CURRENTLY_FAILING, new_families=True)
globals().update(_tests)


def test_round57_has_each_kind_equally():
    """Seven files of each kind: no kind is measured on a handful."""
    kinds = [t["kind"] for t in TRUTH.values()]
    assert {kind: kinds.count(kind) for kind in set(kinds)} == {
        "force": 7, "frf": 7, "creep": 7, "thermal": 7}


def test_round57_refusals_by_truth():
    """Two files truly lack what a reader needs, and their truth says what."""
    refused = {name: t["error_contains"] for name, t in TRUTH.items()
               if t["expect"] == "error"}
    assert refused == {
        "terminaltables_ascii_table_tune_amplitude_only_refusal.txt": ["phase"],
        "r_print_matrix_no_dimnames_sink_step_refusal.txt": ["columns="]}


def test_round57_structures_are_in_the_bytes():
    """The structures the writers promise are in the bytes."""
    raw = {name: (ROUND57 / name).read_bytes() for name in TRUTH}
    text = {name: data.decode("cp1252" if "cp1252" in name else "utf-8")
            for name, data in raw.items()}
    assert "+===========+" in text["tabulate_grid_force_segment_nm_nn.txt"]
    assert "┃ Segment  ┃ Z (µm)   ┃ Deflection (nm) ┃" in text[
        "rich_table_console_export_text_force_um_nm.txt"]
    assert text["texttable_draw_force_deflection_volts.txt"].splitlines()[2].startswith("+===")
    assert "│ varchar  │  double  │    double     │" in text[
        "duckdb_relation_show_force_segment_nm.txt"]
    assert text["duckdb_relation_show_force_segment_nm.txt"].endswith("3 columns\n\n")
    assert text["astropy_ascii_rst_header_rows_unit_force.rst"].splitlines()[2].split() == [
        "nm", "nm"]
    assert "| segment  | z_nm     | force_nN |" in text["mysql_client_table_output_force_nn.txt"]
    assert '[cols=">19,>27,>18,>26",options="header"]\n|====\n' in text[
        "tabulate_asciidoc_force_side_by_side_notes.adoc"]
    assert text["polars_print_config_tbl_rows_bode_frf.txt"].startswith("shape: (200, 3)\n")
    assert "| 100000.00000 |" in text["tabulate_psql_bode_frf.txt"]
    assert "│  freq_hz   │     re     │     im     │" in text["sqlite3_mode_box_frf_re_im.txt"]
    assert "$\\mathrm{Hz}$ & $\\mathrm{dB}$ & $\\mathrm{{}^{\\circ}}$ \\\\" in text[
        "astropy_ascii_latex_bode_units_row.tex"]
    assert "| Frequency (kHz) | Amplitude (V) |" in text[
        "terminaltables_ascii_table_tune_amplitude_only_refusal.txt"]
    assert "Frequency (Hz) & Re(H) & Im(H) \\\\\n\\midrule\n" in text[
        "pandas_styler_to_latex_hrules_frf_re_im.tex"]
    assert text["tabulate_jira_confluence_frf_real_imag.txt"].startswith("||    freq (Hz) ||")
    assert text["psql_unaligned_csv_separator_step_rows_footer.txt"].endswith("\n(200 rows)\n")
    assert text["sqlite3_mode_markdown_step_um.md"].startswith("|   t_s   | drive_v |")
    assert text["astropy_ascii_fixed_width_two_line_units_step.txt"].splitlines()[1].split() == [
        "s", "V", "um"]
    assert text["pandas_to_latex_longtable_caption_step.tex"].count(
        "t (s) & drive (V) & sensor (nm) \\\\") == 2
    assert text["r_print_matrix_no_dimnames_sink_step_refusal.txt"].splitlines()[0].split() == [
        "[,1]", "[,2]", "[,3]"]
    assert text["h5dump_h5py_step_datasets_units_attributes.txt"].count(
        'ATTRIBUTE "units" {') == 3
    assert "||" not in text["tabulate_github_step_um_notebook.md"]
    assert "\\colhead{$\\mathrm{m^{2}\\,Hz^{-1}}$}}" in text[
        "astropy_ascii_aastex_deluxetable_psd_units.tex"]
    assert "|  freq_hz  | psd_m2_per_hz |" in text["sqlite3_mode_table_psd_m2_per_hz.txt"]
    assert "│   f (kHz) │   PSD (V²/Hz) │" in text["tabulate_fancy_grid_psd_khz_v2hz.txt"]
    assert text["texttable_header_deco_psd_m2hz.txt"].splitlines()[1].startswith("=====")
    assert raw["excel365_is_is_csv_cp1252_thermal_icelandic_names.csv"].split(b"\r\n")[1] == \
        "Tíðni (Hz);Aflþéttleiki (m^2/Hz)".encode("cp1252")
    assert text["pandas_styler_to_string_comma_psd_index.txt"].startswith(
        ",frequency (Hz),PSD (V^2/Hz)\n0,")
    assert "┃ Frequency (Hz) ┃ ASD (fm/√Hz) ┃" in text["rich_table_asd_fm_rthz_title_caption.txt"]
