"""Write tests/data/layouts_round54/: the fifty-fourth held-out round of issue 14's measure.

    python scripts/make_layouts_round54.py [OUTDIR]    (default tests/data/layouts_round54)

Several records in one file, as AFM labs make them: a script's loop writing one block
per run (set-point series of force curves, a frequency response per contact stiffness,
creep steps of several sizes, repeated thermal tunes), 'append to file' saves of
LabVIEW VIs and Igor, exports joined by shell and desktop tools (a bash loop, awk, paste,
cmd's 'type >>', PowerShell's Set-Content and Add-Content, Excel and LibreOffice sheets
pasted below or side by side), channels exported one file each and pasted side by side.
Seven of each kind; two refusals by truth (a gauge logger that never logged the drive;
repeated tunes saved without a unit anywhere).

Written BEFORE any reader saw them and measured later on the tree the readers are left
in.  Every writer is "reconstructed" from the tools' documented behaviour (cited beside
each): time did not allow checking any of them against a real file.  No code was copied.

Truth follows docs/io.md's conventions: several blocks of the same columns whose
frequency or time starts again are records and the FIRST is read (a warning names the
others); a record column (``sweep``, ``record``, ``repeat``) numbering several records
gives the first record's rows; several force curves in one file (blocks each a whole
curve, whole ramps, curves under one names row whose second approach starts the next)
are read as the first curve, with that curve's own header items, and
``read_force_curves`` returns every one (the truth's ``curves``); z is the extension in
time order (a height that falls on approach negated); a file truly lacking a role or a
unit is a DataError naming it.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from make_layouts import (Made, creep, creep_truth, db_of, degrees_of, e,  # noqa: E402
                          eng, error_truth, force_curve, force_truth, frf, frf_truth, g,
                          layout, printed_table, r15, round_maker, run_round, table,
                          thermal, thermal_truth, tune, with_constants)

OUT = Path(__file__).resolve().parents[1] / "tests" / "data" / "layouts_round54"
ROUND54: dict[str, tuple] = {}
R54 = {"heldout_round": 54}


def round54(name, family, note):
    """Register ``fn(rng) -> Made`` as the writer of round-54 file ``name``."""
    return layout(name, family, note, registry=ROUND54)


def _done(lines, truth, **kw):
    """A Made from the file's lines and a truth record of this round."""
    return Made("\n".join(lines) + "\n", {**truth, **R54}, **kw)


def _curves(rng, n, points=50):
    """``n`` force curves of one set-point series (each its own cantilever reading)."""
    return [force_curve(rng, points, points) for _ in range(n)]


def _several(truth, curves):
    """The truth of a file of several force curves: the first is read, and
    ``read_force_curves`` returns ``curves`` of them."""
    truth["curves"] = curves
    return truth


# ===================================================================== force curves
@round54("matlab_fprintf_loop_setpoint_series_label_blocks.txt",
         "MATLAB R2024a lab script (a set-point series: fopen('fc.txt', 'a') and, per "
         "set-point, fprintf of a '% curve n: setpoint ...' title, the names line and "
         "'%s\\t%.9g\\t%.9g\\n' rows labelled extend/retract, a blank line between curves)",
         "three blocks 'segment\\tz_nm\\tdefl_nm' each holding both segments, the '% k = "
         "... N/m', '% invols = ... nm/V' lines once at the top. Choose: the first curve; "
         "the top lines are every curve's")
def r54_matlab_setpoints(rng):
    """MATLAB's fprintf (format recycled over the row; '%' written as '%%'); the lab
    script is reconstructed."""
    cs = _curves(rng, 3)
    k, s = float(g(cs[0].k, 4)), float(g(cs[0].invols * 1e9, 4))
    lines = ["% set-point series, tip 3", f"% k = {g(k, 4)} N/m",
             f"% invols = {g(s, 4)} nm/V"]
    for i, (c, sp) in enumerate(zip(cs, (0.5, 1, 2)), 1):
        lines += [f"% curve {i}: setpoint {sp} nN", "segment\tz_nm\tdefl_nm"]
        lines += [f"extend\t{g(z * 1e9, 9)}\t{g(d * 1e9, 9)}" for z, d in zip(c.z_a, c.d_a)]
        lines += [f"retract\t{g(z * 1e9, 9)}\t{g(d * 1e9, 9)}" for z, d in zip(c.z_r, c.d_r)]
        lines += [""]
    truth = force_truth(cs[0], "m", digits=8)
    truth["constants_rtol"] = 1e-6
    return _done(lines[:-1], _several(with_constants(truth, spring_constant=k,
                                                     invols=s * 1e-9), 3))


@round54("excel365_csv_utf8_three_curve_sheets_pasted_below.csv",
         "Microsoft Excel 365 (three curve sheets copied one below the other on one "
         "sheet, 'Save As > CSV UTF-8 (Comma delimited)': a BOM, CRLF, a title row and "
         "an empty row written as ',,,' between the blocks)",
         "'Z Extend (nm),Defl Extend (V),Z Retract (nm),Defl Retract (V)' under each "
         "'Curve n (setpoint ...)' title. Choose: the first curve (z starts again in "
         "each block); no constants, so the deflection stays in V")
def r54_excel_below(rng):
    """Excel's CSV writes the used range, so a row empty in it is all separators, and
    cells as displayed (General: about 9 significant digits); 'CSV UTF-8' starts with a
    BOM (Microsoft's 'File formats that are supported in Excel').  Reconstructed."""
    cs = _curves(rng, 3)
    lines = []
    for i, (c, sp) in enumerate(zip(cs, ("0.2 V", "0.4 V", "0.8 V")), 1):
        lines += [f"Curve {i} (setpoint {sp}),,,",
                  "Z Extend (nm),Defl Extend (V),Z Retract (nm),Defl Retract (V)"]
        lines += printed_table([c.z_a * 1e9, c.d_a / c.invols, c.z_r * 1e9, c.d_r / c.invols],
                       sep=",")
        lines += [",,,"]
    truth = force_truth(cs[0], "V", k=False, invols=False, digits=8)
    return _done(lines[:-1], _several(truth, 3), encoding="utf-8-sig", newline="\r\n")


@round54("excel_frfr_two_curve_sheets_pasted_side_by_side.csv",
         "Microsoft Excel 365 in fr-FR (two curves' sheets pasted side by side with an "
         "empty column between, 'Save As > CSV (séparateur: point-virgule)': ';', the "
         "decimal comma, cp1252)",
         "'Courbe 1 (consigne 0,5 nN)' over 'Z approach (µm);Force approach (nN);Z retract "
         "(µm);Force retract (nN);;' and the same four names again. Choose: the left "
         "curve (the first); force in N - doubtful, see the report")
def r54_excel_side(rng):
    """Excel's ';' CSV in a comma-decimal locale (the list separator of the regional
    settings) and ANSI; the side-by-side sheet is reconstructed."""
    cs = _curves(rng, 2, 60)
    names = "Z approach (\u00b5m);Force approach (nN);Z retract (\u00b5m);Force retract (nN)"
    cols = []
    for c in cs:
        cols += [c.z_a * 1e6, c.d_a * c.k * 1e9, c.z_r * 1e6, c.d_r * c.k * 1e9]
    left = table(cols[:4], sep=";", fmt=lambda x: g(x, 9), decimal=",")
    right = table(cols[4:], sep=";", fmt=lambda x: g(x, 9), decimal=",")
    lines = ["Courbe 1 (consigne 0,5 nN);;;;;Courbe 2 (consigne 1 nN);;;",
             f"{names};;{names}"] + [f"{a};;{b}" for a, b in zip(left, right)]
    truth = force_truth(cs[0], "N", k=False, invols=False, digits=8)
    return _done(lines, _several(truth, 2), encoding="cp1252", newline="\r\n")


@round54("powershell51_get_content_set_content_three_ar16_force_csv.csv",
         "Windows PowerShell 5.1 ('Get-Content fc_000*.csv | Set-Content fc_all.csv' of "
         "three Asylum Research AR 16 Force Review 'Export' CSVs: Set-Content writes ANSI "
         "(cp1252) and CRLF, each file's SpringConstant and InvOLS lines again, no line "
         "between the files)",
         "'SpringConstant,..', 'InvOLS,..', '', 'ZSnsr_Ext (m),Defl_Ext (m),ZSnsr_Ret "
         "(m),Defl_Ret (m)' three times, each curve its own constants. Choose: the first "
         "curve with its own k and InvOLS; ZSnsr falls on approach")
def r54_ps_set_content(rng):
    """Windows PowerShell's Set-Content without -Encoding writes the system's ANSI code
    page (Windows-1252 on en-US; shown byte by byte in PowerShell/PowerShell#3248, where
    the help's 'ASCII' is called a documentation bug) and ends every line with CRLF; the
    AR export as the corpus' AR 16 Force Review families.  The joined file is
    reconstructed."""
    cs = _curves(rng, 3)
    lines = []
    h0s = (1.1e-6, 1.3e-6, 0.9e-6)
    for c, h0 in zip(cs, h0s):
        lines += [f"SpringConstant,{g(c.k, 9)}", f"InvOLS,{g(c.invols, 9)}", "",
                  "ZSnsr_Ext (m),Defl_Ext (m),ZSnsr_Ret (m),Defl_Ret (m)"]
        lines += printed_table([h0 - c.z_a, c.d_a, h0 - c.z_r, c.d_r], sep=",",
                       fn=lambda x: e(x, 9))
    truth = force_truth(cs[0], "m", z_offset=-h0s[0], digits=9)
    truth["constants_rtol"] = 1e-7
    return _done(lines, _several(truth, 3), encoding="cp1252", newline="\r\n")


@round54("nanonis_z_spectroscopy_dat_files_joined_cmd_for_type.dat",
         "SPECS Nanonis (three Z spectroscopy .dat files of a set-point series joined with "
         "cmd 'for %f in (Z-Spectroscopy*.dat) do type \"%f\" >> setpoints.dat': each "
         "file's 'key<TAB>value<TAB>' header, blank line and '[DATA]' again)",
         "'Z rel (m)\\tDeflection (V)\\tDeflection [bwd] (V)' three times. Choose: the "
         "first curve; the backward sweep on the forward rows' Z, so in time order it "
         "runs back; no constants")
def r54_nanonis_type(rng):
    """Nanonis' .dat as the corpus' nanonis_force (from a real z.dat); 'type' of one
    file per loop pass writes only its bytes (cmd's documented TYPE).  The joined file
    is reconstructed."""
    cs = _curves(rng, 3, 64)
    lines = []
    for i, (c, sp) in enumerate(zip(cs, ("100E-3", "200E-3", "400E-3")), 1):
        lines += ["Experiment\tZ spectroscopy\t", f"Date\t24.12.2026 10:{20 + i}:37\t",
                  "User\t\t", f"Z sweep distance (m)\t{eng(c.z_a[-1])}\t",
                  f"Z-Controller>Setpoint\t{sp}\t", "Z-Controller>Setpoint unit\tV\t",
                  "Z Spectroscopy>Channels\tDeflection (V)\t",
                  "Z Spectroscopy>backward sweep\tTRUE\t", "", "[DATA]",
                  "Z rel (m)\tDeflection (V)\tDeflection [bwd] (V)"]
        lines += table([c.z_a, c.d_a / c.invols, c.d_r[::-1] / c.invols], fmt=eng)
    truth = force_truth(cs[0], "V", k=False, invols=False, digits=6)
    return _done(lines, _several(truth, 3))


@round54("numpy_savetxt_one_handle_setpoint_loop_ramps.txt",
         "lab Python (a set-point loop writing every ramp into one open file: "
         "np.savetxt(fh, np.c_[z, d], fmt='%.9e', header=...) per set-point, so each "
         "block is only its '# ' header lines and rows, no blank line)",
         "'# setpoint 0.2 V', '# z (m) deflection (m)' above each whole ramp (out and "
         "back); 'k 0.0812 N/m' and 'invols 48.2 nm/V' in the first header. Choose: the "
         "first ramp split at its turning point; the first header's constants")
def r54_savetxt_ramps(rng):
    """numpy.savetxt writes a header's lines each after comments='# ' and accepts an
    open file handle (numpy's documentation); the loop is reconstructed."""
    cs = _curves(rng, 3)
    k, s = float(g(cs[0].k, 4)), float(g(cs[0].invols * 1e9, 4))
    lines = []
    for i, (c, sp) in enumerate(zip(cs, (0.2, 0.4, 0.8))):
        if i == 0:
            lines += [f"# k {g(k, 4)} N/m", f"# invols {g(s, 4)} nm/V"]
        lines += [f"# setpoint {sp} V", "# z (m) deflection (m)"]
        lines += table([np.r_[c.z_a, c.z_r], np.r_[c.d_a, c.d_r]], sep=" ",
                       fmt=lambda x: e(x, 9))
    truth = force_truth(cs[0], "m", split="turning", digits=9)
    truth["constants_rtol"] = 1e-6
    return _done(lines, _several(with_constants(truth, spring_constant=k,
                                                invols=s * 1e-9), 3))


@round54("r_datatable_fwrite_append_loop_setpoint_column.csv",
         "R 4.4 data.table 1.15 (a set-point loop: fwrite(fc, 'fcs.csv', append = i > 1), "
         "so the names once - fwrite's col.names default is !append - a setpoint_nN "
         "column, labels approach/retract, 15 significant digits)",
         "'setpoint_nN,segment,z_nm,defl_nm' once over three curves. Choose: the first "
         "curve (a second approach after a retract starts the next); the deflection, not "
         "the set-point, is the signal")
def r54_fwrite_append(rng):
    """fwrite's documented defaults (col.names = !append, 15 significant digits as
    r15, no quotes where none are needed).  Reconstructed loop."""
    cs = _curves(rng, 3)
    lines = ["setpoint_nN,segment,z_nm,defl_nm"]
    for c, sp in zip(cs, (0.5, 1, 2)):
        lines += [f"{sp},approach,{r15(z * 1e9)},{r15(d * 1e9)}" for z, d in zip(c.z_a, c.d_a)]
        lines += [f"{sp},retract,{r15(z * 1e9)},{r15(d * 1e9)}" for z, d in zip(c.z_r, c.d_r)]
    truth = force_truth(cs[0], "m", k=False, invols=False, digits=12)
    return _done(lines, _several(truth, 3))


# ===================================================================== frequency responses
@round54("polars_write_csv_concat_setpoints_sweep_column.csv",
         "lab Python polars 1.x (a frequency response per contact set-point, "
         "pl.concat of the three frames with a 'sweep' column and write_csv: "
         "'sweep,setpoint_nN,freq_Hz,re_m_per_V,im_m_per_V', floats in shortest form)",
         "Choose: the first record of the sweep column; re/im in m/V")
def r54_polars_sweeps(rng):
    """polars' write_csv (comma, a names row, floats as Rust prints the shortest
    round-trip form); the loop is reconstructed."""
    fs = [frf(rng, 55, f_lo=200.0, f_hi=50e3) for _ in range(3)]
    lines = ["sweep,setpoint_nN,freq_Hz,re_m_per_V,im_m_per_V"]
    for i, (f, sp) in enumerate(zip(fs, (0.5, 1.0, 2.0))):
        h = f.h * 1e-7
        lines += [f"{i},{sp},{float(f.freq[j])!r},{float(h.real[j])!r},{float(h.imag[j])!r}"
                  for j in range(len(f.freq))]
    f0 = fs[0]
    truth = frf_truth(type(f0)(f0.freq, f0.h * 1e-7), digits=12)
    return _done(lines, truth)


@round54("moku_lab_fra_csv_exports_joined_by_cat.csv",
         "Liquid Instruments Moku:Lab (Frequency Response Analyzer 'Export data' CSV of "
         "one sweep per contact stiffness, joined by 'cat fra_*.csv > fra_all.csv': each "
         "file's '%' comment header and '% Frequency (Hz), Channel 1 Magnitude (dB), "
         "Channel 1 Phase (deg)' line again)",
         "Choose: the first sweep (the frequency starts again); the '%' line names the "
         "columns; dB and degrees")
def r54_moku_cat(rng):
    """Moku:Lab's CSV starts with '%' comment lines, the last of them the column names
    (reconstructed from memory of its exports, not checked)."""
    fs = [tune(rng, 1e3, 200e3) for _ in range(3)]
    lines = []
    for i, f in enumerate(fs, 1):
        f = type(f)(f.freq[::2], f.h[::2])
        lines += ["% Moku:Lab Frequency Response Analyzer",
                  f"% Acquired 2026-12-24 T 10:{10 + i}:05 +0000",
                  "% Channel 1, 1 MOhm, DC coupling, 10 Vpp range",
                  "% Sweep from 1.000e+03 Hz to 2.000e+05 Hz, 100 points, 0.1 Vpp",
                  "% Frequency (Hz), Channel 1 Magnitude (dB), Channel 1 Phase (deg)"]
        lines += [f"{e(a, 12)}, {e(b, 12)}, {e(c, 12)}"
                  for a, b, c in zip(f.freq, db_of(f.h), degrees_of(f.h))]
        if i == 1:
            first = f
    return _done(lines, frf_truth(first, digits=11))


@round54("excel_dede_sheets_pasted_below_frf_per_contact_stiffness.csv",
         "Microsoft Excel 365 in de-DE (three sweeps, one per contact stiffness, pasted "
         "one below the other, 'Speichern unter > CSV (Trennzeichen-getrennt)': ';', the "
         "decimal comma, cp1252, empty rows as ';;')",
         "'Kontaktsteifigkeit 0,5 N/m;;' titles over 'Frequenz (Hz);Amplitude (dB);Phase "
         "(°)'. Choose: the first sweep (the frequency starts again)")
def r54_excel_de_below(rng):
    """Excel's ';' CSV of a comma-decimal locale, ANSI; the blocks are reconstructed."""
    fs = [frf(rng, 70, f_lo=100.0, f_hi=20e3) for _ in range(3)]
    lines = []
    for f, ks in zip(fs, ("0,5", "1", "2")):
        lines += [f"Kontaktsteifigkeit {ks} N/m;;",
                  "Frequenz (Hz);Amplitude (dB);Phase (\u00b0)"]
        lines += table([f.freq, db_of(f.h), degrees_of(f.h)], sep=";",
                       fmt=lambda x: g(x, 10), decimal=",")
        lines += [";;"]
    return _done(lines[:-1], frf_truth(fs[0], digits=9), encoding="cp1252",
                 newline="\r\n")


@round54("awk_fnr_filename_comment_join_tune_files.txt",
         "awk ('awk \\'FNR==1{print \"# \" FILENAME} 1\\' tune_sp*.txt > tunes.txt' of "
         "three numpy.savetxt tunes: a '# <file name>' line before each file's '# f_Hz "
         "amp_V phase_deg' names line)",
         "Choose: the first tune (the frequency starts again); the suffixes name the "
         "units")
def r54_awk_filename(rng):
    """awk's FNR (the record number in the current file) and FILENAME (POSIX awk);
    numpy.savetxt's header after '# ', space-separated '%.9e'.  Reconstructed."""
    fs = [tune(rng, 20e3, 120e3) for _ in range(3)]
    lines = []
    for f, sp in zip(fs, ("0.2V", "0.4V", "0.8V")):
        f = type(f)(f.freq[::2], f.h[::2])
        lines += [f"# tune_sp{sp}.txt", "# f_Hz amp_V phase_deg"]
        lines += table([f.freq, np.abs(f.h), degrees_of(f.h)], sep=" ",
                       fmt=lambda x: e(x, 9))
        if sp == "0.2V":
            first = f
    return _done(lines, frf_truth(first, digits=9))


@round54("paste_two_vna_trace_files_mag_phase_side_by_side.csv",
         "GNU coreutils paste ('paste -d, trc1.csv trc2.csv > s21.csv' of a VNA's two "
         "trace exports, one file per trace: 'Frequency [Hz],Trc1 S21 dB Mag [dB]' and "
         "'Frequency [Hz],Trc2 S21 Phase [deg]')",
         "the frequency twice with the same values. Choose: one record; magnitude from "
         "trace 1, phase from trace 2")
def r54_paste_traces(rng):
    """paste joins line i of each file with the -d delimiter (POSIX paste); the trace
    files are reconstructed after R&S's 'Trace > Export' of one trace each."""
    f = frf(rng, 150, f_lo=1e3, f_hi=1e6)
    mag = ["Frequency [Hz],Trc1 S21 dB Mag [dB]"] + printed_table([f.freq, db_of(f.h)], sep=",",
                                                           fn=lambda x: e(x, 10))
    ph = ["Frequency [Hz],Trc2 S21 Phase [deg]"] + printed_table([f.freq, degrees_of(f.h)],
                                                          sep=",", fn=lambda x: e(x, 10))
    return _done([f"{a},{b}" for a, b in zip(mag, ph)], frf_truth(f, digits=9))


@round54("cmd_batch_echo_banner_type_append_park_sweeps.csv",
         "Windows cmd batch ('for %%f in (sweep_*.csv) do (echo ===== %%f ===== >> "
         "all.csv & type \"%%f\" >> all.csv)': the space before '>>' stays in each banner) "
         "of three Park SmartAnalysis 3 'Frequency sweep' CSV exports, one per set-point",
         "'===== sweep_1.csv ===== ' over 'Frequency(kHz),Amplitude(V),Phase(deg)'. "
         "Choose: the first sweep; the banners are no data; kHz")
def r54_cmd_banner(rng):
    """cmd's ECHO writes everything up to the redirection, the space included, and TYPE
    copies the file (cmd's documented behaviour); Park's names as the corpus' SmartAnalysis
    3 family.  Reconstructed."""
    fs = [tune(rng, 100e3, 400e3) for _ in range(3)]
    lines = []
    for i, f in enumerate(fs, 1):
        f = type(f)(f.freq[::2], f.h[::2])
        lines += [f"===== sweep_{i}.csv ===== ", "Frequency(kHz),Amplitude(V),Phase(deg)"]
        lines += printed_table([f.freq / 1e3, np.abs(f.h), degrees_of(f.h)], sep=",",
                       fn=lambda x: g(x, 10))
        if i == 1:
            first = f
    return _done(lines, frf_truth(first, digits=9), newline="\r\n")


@round54("igor9_save_j_w_append_loop_three_sweeps_wave_names.txt",
         "WaveMetrics Igor Pro 9 (a lab procedure's loop over three drive set-points, "
         "'Save/J/W/A=2/M=\"\\r\\n\" freq_Hz, amp_V, phase_deg as \"tunes.txt\"': each save "
         "its wave names row, /A=2 a blank line before the appended block)",
         "'freq_Hz\\tamp_V\\tphase_deg' three times. Choose: the first sweep (the "
         "frequency starts again); the suffixes name the units")
def r54_igor_append(rng):
    """Igor's Save operation: /J delimited text, /W the wave names row, /A append (=2
    with a blank line, as its reference describes), /M the terminator.  Reconstructed."""
    fs = [tune(rng, 50e3, 250e3) for _ in range(3)]
    lines = []
    for i, f in enumerate(fs):
        f = type(f)(f.freq[::2], f.h[::2])
        lines += ([""] if i else []) + ["freq_Hz\tamp_V\tphase_deg"]
        lines += printed_table([f.freq, np.abs(f.h), degrees_of(f.h)], fn=lambda x: g(x, 10))
        if i == 0:
            first = f
    return _done(lines, frf_truth(first, digits=9), newline="\r\n")


# ===================================================================== creep steps
def _steps(rng, n=3, points=100):
    """Creep steps of several sizes: each record its own amplitude."""
    return [creep(rng, points) for _ in range(n)]


@round54("julia_csvjl_write_append_loop_repeat_column_steps.csv",
         "Julia 1.10 CSV.jl (a loop over three step sizes, CSV.write(\"steps.csv\", df; "
         "append = i > 1) of DataFrame(repeat = i, t_s, drive_V, sensor_um): with "
         "append=true CSV.jl writes no names, so one names row; floats as Julia prints)",
         "'repeat,t_s,drive_V,sensor_um'. Choose: the first record of the repeat column")
def r54_julia_repeat(rng):
    """CSV.jl's documented 'append' keyword (column names not written when appending);
    Julia prints the shortest round-trip float (as Python's repr).  Reconstructed."""
    cs = _steps(rng)
    lines = ["repeat,t_s,drive_V,sensor_um"]
    for i, c in enumerate(cs, 1):
        lines += [f"{i},{float(t)!r},{float(u)!r},{float(y * 1e6)!r}"
                  for t, u, y in zip(c.t, c.u, c.y)]
    return _done(lines, creep_truth(cs[0], digits=12))


@round54("libreoffice_calc_three_step_sheets_pasted_below.csv",
         "LibreOffice Calc 24.2 (three step records pasted one below the other, 'Save As "
         "> Text CSV' with the default filter options: ',', UTF-8, a title row and an "
         "empty row ',,' between the blocks)",
         "'Step 2 V,,' over 'Time (s),Drive (V),Sensor (µm)'. Choose: the first step "
         "(the time starts again)")
def r54_libreoffice_below(rng):
    """LibreOffice's Text CSV export (field delimiter ',', empty cells of the used range
    written); reconstructed."""
    cs = _steps(rng)
    lines = []
    for c in cs:
        lines += [f"Step {g(c.u.max(), 3)} V,,", "Time (s),Drive (V),Sensor (\u00b5m)"]
        lines += printed_table([c.t, c.u, c.y * 1e6], sep=",", fn=lambda x: g(x, 10))
        lines += [",,"]
    return _done(lines[:-1], creep_truth(cs[0], digits=9))


@round54("coolterm_capture_append_gauge_logger_sensor_only_refusal.txt",
         "CoolTerm 2 ('Connection > Capture to Text File' with 'Append to existing file', "
         "three step runs of an Arduino + ADS1115 capacitive-gauge logger: the sketch's "
         "banner and 'millis,gauge_um' again after each reset; the piezo drive was never "
         "logged)",
         "'millis,gauge_um' three times. Refusal by truth: no command (drive) column in "
         "any record")
def r54_coolterm(rng):
    """CoolTerm's capture writes the received bytes as they come (the sketch's CRLF);
    reconstructed."""
    cs = _steps(rng)
    lines = []
    for c in cs:
        lines += ["# ADS1115 gauge logger v1.2", "# gain 2/3, 860 SPS", "millis,gauge_um"]
        lines += [f"{int(round(t * 1e3))},{y * 1e6:.4f}" for t, y in zip(c.t, c.y)]
    why = ("the logger recorded the gauge only: no command (drive) column in any of the "
           "three runs")
    return _done(lines, error_truth("creep", "command", why=why), newline="\r\n")


@round54("powershell51_add_content_banner_per_step_run.txt",
         "Windows PowerShell 5.1 (a step script per size: Add-Content steps.txt \"### step "
         "$amp V  $(Get-Date -Format s)\", then Get-Content step.tsv | Add-Content "
         "steps.txt: ANSI, CRLF)",
         "'### step 2 V  2026-12-24T10:21:37' over 'Time [s]\\tPiezo drive [V]\\t"
         "Capacitive sensor [nm]'. Choose: the first run; the banners are no data")
def r54_ps_add_content(rng):
    """Add-Content without -Encoding writes the ANSI code page in Windows PowerShell
    (PowerShell/PowerShell#3248) and CRLF; the script is reconstructed."""
    cs = _steps(rng)
    lines = []
    for i, c in enumerate(cs):
        lines += [f"### step {g(c.u.max(), 3)} V  2026-12-24T10:{21 + 3 * i}:37",
                  "Time [s]\tPiezo drive [V]\tCapacitive sensor [nm]"]
        lines += printed_table([c.t, c.u, c.y * 1e9], fn=lambda x: g(x, 10))
    return _done(lines, creep_truth(cs[0], digits=9), encoding="cp1252", newline="\r\n")


@round54("r_write_table_append_col_names_again_steps.csv",
         "R 4.4 (a loop over step sizes calling write.table(df, 'steps.csv', sep = ',', "
         "append = TRUE, row.names = FALSE) with col.names left TRUE: R warns 'appending "
         "column names to file' and writes the quoted names again above each step)",
         "'\"t_s\",\"drive_V\",\"sensor_nm\"' three times. Choose: the first step (the "
         "time starts again)")
def r54_r_append(rng):
    """write.table's documented append/col.names behaviour (a warning, the names
    written again) and its 15 significant digits (r15); reconstructed loop."""
    cs = _steps(rng)
    lines = []
    for c in cs:
        lines += ['"t_s","drive_V","sensor_nm"']
        lines += [f"{r15(t)},{r15(u)},{r15(y * 1e9)}" for t, u, y in zip(c.t, c.u, c.y)]
    return _done(lines, creep_truth(cs[0], digits=12))


@round54("labview_lvm_append_one_segment_per_step_size.lvm",
         "NI LabVIEW 2021 ('Write To Measurement File' .lvm with 'Append to file' and "
         "'One header per segment', one segment per step size: each segment's 'Channels', "
         "'Samples', 'Y_Unit_Label', 'X0', 'Delta_X' and '***End_of_Header***' again)",
         "'X_Value\\tCommand\\tSensor\\tComment' per segment, X_Value from 0 in each. "
         "Choose: the first segment (the time starts again); V and um from Y_Unit_Label")
def r54_lvm_segments(rng):
    """The LVM layout as the corpus' labview_lvm families (NI's 'LabVIEW Measurement
    File Format'); several appended segments reconstructed."""
    cs = _steps(rng)
    lines = ["LabVIEW Measurement\t", "Writer_Version\t2", "Reader_Version\t2",
             "Separator\tTab", "Decimal_Separator\t.", "Multi_Headings\tNo",
             "X_Columns\tOne", "Time_Pref\tRelative", "Operator\tlab", "Date\t2026/12/24",
             "Time\t10:21:37.1234", "***End_of_Header***\t", ""]
    for i, c in enumerate(cs):
        n, dt = len(c.t), c.t[1] - c.t[0]
        lines += ["Channels\t2\t\t", f"Samples\t{n}\t{n}\t",
                  "Date\t2026/12/24\t2026/12/24\t",
                  f"Time\t10:{21 + i}:37.1234\t10:{21 + i}:37.1234\t",
                  "Y_Unit_Label\tVolts\tum\t", "X_Dimension\tTime\tTime\t",
                  "X0\t0.0000000000000000E+0\t0.0000000000000000E+0\t",
                  f"Delta_X\t{g(dt, 12)}\t{g(dt, 12)}\t", "***End_of_Header***\t\t\t",
                  "X_Value\tCommand\tSensor\tComment"]
        lines += [row + "\t" for row in table([c.t, c.u, c.y * 1e6],
                                               fmt=lambda x: f"{x:.6f}")]
        lines += [""]
    truth = creep_truth(cs[0])
    for key, tol in (("t", 0.6e-6), ("u", 0.6e-6), ("y", 0.6e-12)):
        truth["arrays"][key] = (truth["arrays"][key][0], tol)
    return _done(lines[:-1], truth, newline="\r\n")


@round54("bash_for_loop_echo_banner_cat_step_logs.txt",
         "bash ('for f in step_*V.tsv; do echo \"## $f\"; cat \"$f\"; echo; done > "
         "steps.txt' of three step logs of a lab logger: a '## <name>' line, the log, a "
         "blank line)",
         "'## step_2V.tsv' over 'Time (s)\\tDrive (V)\\tSensor (um)'. Choose: the first "
         "log; the banners are no data")
def r54_bash_loop(rng):
    """bash's for loop and echo (one line and its newline); reconstructed."""
    cs = _steps(rng)
    lines = []
    for c in cs:
        lines += [f"## step_{g(c.u.max(), 3)}V.tsv", "Time (s)\tDrive (V)\tSensor (um)"]
        lines += printed_table([c.t, c.u, c.y * 1e6], fn=lambda x: g(x, 10))
        lines += [""]
    return _done(lines[:-1], creep_truth(cs[0], digits=9))


# ===================================================================== thermal tunes
def _tunes(rng, n=3, points=110):
    return [thermal(rng, points) for _ in range(n)]


@round54("numpy_savetxt_one_handle_repeated_tunes_no_units_refusal.txt",
         "lab Python (three thermal tunes in a loop, np.savetxt(fh, np.c_[f, pxx], "
         "header=f'tune {i} of 3\\nf psd') into one open file: the names without a unit "
         "and no unit anywhere)",
         "'# tune 1 of 3', '# f psd' three times. Refusal by truth: the PSD's unit is "
         "nowhere in the file")
def r54_savetxt_no_units(rng):
    """numpy.savetxt's header and '%.18e' default (here fmt='%.8e'); reconstructed."""
    ts = _tunes(rng, points=90)
    lines = []
    for i, th in enumerate(ts, 1):
        lines += [f"# tune {i} of 3", "# f psd"]
        lines += table([th.freq, th.psd_m / th.invols ** 2], sep=" ", fmt=lambda x: e(x, 8))
    why = "neither the names line nor any header line states the PSD's unit"
    return _done(lines, error_truth("thermal", "unit", why=why))


@round54("matlab_fprintf_header_dlmwrite_append_per_tune.txt",
         "MATLAB R2024a lab script (per tune: fprintf of '% tune n', '% T = ... K', "
         "'% k = ... N/m' and the names line, then dlmwrite(f, [f pxx], '-append', "
         "'delimiter', '\\t', 'precision', '%.8e'); each tune its own temperature and k)",
         "'% f (Hz)\\tPSD (m^2/Hz)' three times. Choose: the first tune with its own T "
         "and k (the later tunes' differ)")
def r54_matlab_dlmwrite(rng):
    """dlmwrite's '-append', 'delimiter' and 'precision' options (MATLAB's reference);
    reconstructed script."""
    ts = _tunes(rng)
    lines = []
    for i, th in enumerate(ts, 1):
        lines += [f"% tune {i}", f"% T = {th.temperature:.2f} K", f"% k = {th.k:.4f} N/m",
                  "% f (Hz)\tPSD (m^2/Hz)"]
        lines += table([th.freq, th.psd_m], fmt=lambda x: e(x, 8))
    th = ts[0]
    truth = thermal_truth(th, unit="m^2/Hz", digits=8, invols=False)
    truth["constants_rtol"] = 1e-6
    return _done(lines, with_constants(truth, spring_constant=float(f"{th.k:.4f}"),
                                       temperature=float(f"{th.temperature:.2f}")))


@round54("pandas_to_csv_mode_a_header_once_record_column_psd.csv",
         "lab Python pandas 2.2 (repeated thermal tunes, each frame with a 'record' "
         "column, df.to_csv('psd.csv', mode='a', header=(i == 0), index=False))",
         "'record,frequency (Hz),PSD (V^2/Hz)' once. Choose: the first record")
def r54_pandas_record(rng):
    """pandas to_csv's mode/header options and repr-like floats; reconstructed."""
    ts = _tunes(rng)
    lines = ["record,frequency (Hz),PSD (V^2/Hz)"]
    for i, th in enumerate(ts):
        v = th.psd_m / th.invols ** 2
        lines += [f"{i},{float(f)!r},{float(p)!r}" for f, p in zip(th.freq, v)]
    return _done(lines, thermal_truth(ts[0], unit="V^2/Hz", digits=12, k=False,
                                      invols=False, temperature=False))


@round54("cat_three_ar16_thermal_export_csv_constants_each.csv",
         "coreutils cat ('cat thermal_0*.csv > thermals.csv' of three Asylum Research AR "
         "16 Thermal panel 'Export CSV' files: each its SpringConstant, InvOLS and "
         "ThermalTemperature lines, a blank line and 'Frequency (Hz),Amplitude (m/√Hz)')",
         "three blocks, the cantilever recalibrated between them. Choose: the first "
         "spectrum with its own constants; the ASD squared to m^2/Hz")
def r54_cat_ar16_thermal(rng):
    """The AR 16 thermal export as the corpus' round-53 family; cat's plain join.
    Reconstructed."""
    ts = _tunes(rng)
    lines = []
    for th in ts:
        lines += [f"SpringConstant,{g(th.k, 9)}", f"InvOLS,{g(th.invols, 9)}",
                  f"ThermalTemperature,{g(th.temperature, 8)}", "",
                  "Frequency (Hz),Amplitude (m/\u221aHz)"]
        lines += printed_table([th.freq, np.sqrt(th.psd_m)], sep=",", fn=lambda x: e(x, 9))
    truth = thermal_truth(ts[0], unit="m^2/Hz", digits=9)
    truth["constants_rtol"] = 1e-6
    return _done(lines, truth)


@round54("labview_write_delimited_spreadsheet_append_rows_per_tune.csv",
         "NI LabVIEW 2021 lab VI ('Write Delimited Spreadsheet.vi' with append to file? "
         "TRUE and transpose? FALSE, once per averaged tune, of a 2-row string array: "
         "'Frequency (Hz)' and 'PSD (V^2/Hz)' each followed by the values, '%.8e')",
         "the two rows again for each tune. Choose: one record per repeat of the names "
         "(the first); the rows are fields, transposed")
def r54_labviewprinted_table(rng):
    """Write Delimited Spreadsheet's append and transpose inputs and format string
    (LabVIEW's help); the VI is reconstructed."""
    ts = _tunes(rng, points=100)
    lines = []
    for th in ts:
        v = th.psd_m / th.invols ** 2
        lines += ["Frequency (Hz)," + ",".join(e(x, 8) for x in th.freq),
                  "PSD (V^2/Hz)," + ",".join(e(x, 8) for x in v)]
    return _done(lines, thermal_truth(ts[0], unit="V^2/Hz", digits=8, k=False,
                                      invols=False, temperature=False), newline="\r\n")


@round54("python_loop_ini_sections_per_tune_constants.txt",
         "lab Python (a calibration loop writing, per tune, a '[tune n]' line, "
         "'spring_constant = ... N/m', 'invols = ... nm/V', 'temperature = ... K', then "
         "'frequency_Hz\\tpsd_V2_per_Hz' and the rows, a blank line after)",
         "three sections. Choose: the first tune with its own constants (the later ones "
         "differ)")
def r54_ini_sections(rng):
    """Reconstructed (f.write of each line)."""
    ts = _tunes(rng)
    lines = []
    for i, th in enumerate(ts, 1):
        lines += [f"[tune {i}]", f"spring_constant = {g(th.k, 5)} N/m",
                  f"invols = {g(th.invols * 1e9, 5)} nm/V",
                  f"temperature = {g(th.temperature, 5)} K", "frequency_Hz\tpsd_V2_per_Hz"]
        lines += printed_table([th.freq, th.psd_m / th.invols ** 2], fn=lambda x: e(x, 9))
        lines += [""]
    th = ts[0]
    truth = thermal_truth(th, unit="V^2/Hz", digits=9)
    truth["constants_rtol"] = 1e-6
    return _done(lines[:-1], with_constants(
        truth, spring_constant=float(g(th.k, 5)), invols=float(g(th.invols * 1e9, 5)) * 1e-9,
        temperature=float(g(th.temperature, 5))))


@round54("r_sink_cat_print_dataframe_per_tune.txt",
         "R 4.4 (sink('tunes.txt'); for (i in 1:3) { cat('Tune', i, '\\n'); print(psd) }; "
         "sink(): per tune the 'Tune i ' line, then print.data.frame's right-aligned "
         "names row one cell short and the left-aligned row numbers from 1)",
         "'     freq_Hz psd_m2_per_Hz' three times. Choose: the first tune; the row "
         "numbers are no column; the suffixes name the units")
def r54_r_sink(rng):
    """print.data.frame (7 significant digits, each column formatted to one width, the
    row names left-aligned) and cat's ' ' separator; reconstructed."""
    ts = _tunes(rng, points=100)
    lines = []
    for i, th in enumerate(ts, 1):
        fcol = [f"{x:.2f}" for x in th.freq]
        pcol = [f"{x:.6e}" for x in th.psd_m]
        wi, wf, wp = len(str(len(fcol))), max(len(x) for x in fcol + ["freq_Hz"]), \
            max(len(x) for x in pcol + ["psd_m2_per_Hz"])
        lines += [f"Tune {i} ", f"{'':>{wi}} {'freq_Hz':>{wf}} {'psd_m2_per_Hz':>{wp}}"]
        lines += [f"{j + 1:<{wi}} {a:>{wf}} {b:>{wp}}"
                  for j, (a, b) in enumerate(zip(fcol, pcol))]
    th = ts[0]
    th = type(th)(np.round(th.freq, 2), th.psd_m, th.k, th.invols, th.temperature)
    truth = thermal_truth(th, unit="m^2/Hz", digits=7, k=False, invols=False,
                          temperature=False)
    return _done(lines, truth)


# ===================================================================== writing
make_round54 = round_maker(54, ROUND54, OUT)

if __name__ == "__main__":
    run_round(make_round54, OUT)
