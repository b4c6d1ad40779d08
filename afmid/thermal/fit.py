"""Thermal tune: :func:`calibrate_thermal`, the steps from a spectrum to a calibration.

input -> PreparedSpectrum (spectrum.py) -> band around mode 1 (peak.py, band.py) ->
Whittle fit (whittle.py) -> uncertainties (uncertainty.py) -> resolved-peak and misfit
checks, band sensitivity (here) -> :class:`ThermalCalibration` (result.py).
"""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np

from ..data import real_number
from ..errors import DataError, FitError
from ..fitting import ParameterSpec, build_parameters
from ..models.noise import RECTANGULAR_MODE1_FACTOR, V_SHAPED_MODE1_FACTOR
from ..text_table import format_range, number
from .background import WHITE, choose_background
from .band import (auto_band_fit, band_sensitivity, check_band, low_side_wider,
                   with_band_systematic)
from .peak import band_peak, find_peak, log_groups, start_values
from .result import ThermalCalibration
from .spectrum import MIN_BINS, prepare_spectrum
from .uncertainty import estimate_n_averages, fisher_stderr, uncertainties
from .whittle import fit_bins, physical, power_law_whittle

__all__ = ["calibrate_thermal", "LEVER_FACTORS", "LOW_Q_WARNING"]

# Optical-lever factor beta in k = beta k_B T / <z*_1^2>, by lever shape (physics.md
# section 6).  'deflection': a sensor of the true tip deflection (interferometer).
LEVER_FACTORS = {"rectangular": RECTANGULAR_MODE1_FACTOR, "v-shaped": V_SHAPED_MODE1_FACTOR,
                 "deflection": 0.9707}
LOW_Q_WARNING = 5.0         # below this Q (liquid) the SHO model is warned about
MAX_K_RELATIVE_STDERR = 0.5  # a k less certain than this is no calibration (noise)
PEAK_LIKELIHOOD_RATIO = 25.0  # SHO vs power-law background: ~3.7e-6 for chi^2(2)
UNITS = {"f0": "Hz", "Q": "", "spring_constant": "N/m", "floor": "m^2/Hz",
         "one_over_f": "m^2/Hz"}


def calibrate_thermal(spectrum_or_trace, *, temperature=None, invols=None, factor=None,
                      lever="rectangular", band=None, n_averages=None, sample_rate=None,
                      unit=None, nperseg=None, source=None) -> "ThermalCalibration":
    """The spring constant of a cantilever from its thermal noise (mode 1, SHO + floor).

    The band around the first mode, the background (white floor, and a 1/f term when
    the BIC supports it) and the number of averages are chosen by stated rules and
    recorded in ``.selection`` (docs/thermal.md); the fit is Whittle maximum
    likelihood, so k's stderr comes from the Fisher information (widened to the
    measured scatter when the bins do not follow chi-square statistics).

    Parameters
    ----------
    spectrum_or_trace : ThermalSpectrum, path, tuple or array_like
        A :class:`afmid.ThermalSpectrum` (V^2/Hz or m^2/Hz; the readers square
        amplitude densities); a file path, read by :func:`afmid.read_thermal`; a tuple
        ``(freq, values)`` with ``unit=`` 'V^2/Hz', 'm^2/Hz', 'V/sqrt(Hz)' or
        'm/sqrt(Hz)'; or a 1-D deflection time series with ``sample_rate=`` and
        ``unit=`` 'm' or 'V' (its PSD by :func:`afmid.thermal.estimate_spectrum`).
    temperature : float, optional
        Kelvin; default from the file's metadata.
    invols : float, optional
        Deflection sensitivity (m/V), needed for data in volts; default from the file.
        Given for a spectrum in m^2/Hz that states its InvOLS, it rescales it.
    factor : float, optional
        The optical-lever factor beta of k = beta k_B T / <z*_1^2>; default from
        ``lever``.
    lever : {'rectangular', 'v-shaped', 'deflection'}
        beta 0.8174, 0.764, or 0.9707 for a sensor of the true tip deflection.
    band : (float, float), optional
        Fit band (lo, hi) in Hz; default: grown in line widths f0/Q from
        f0 -+ 1.25 f0/Q while the added strips follow the narrower fit and k stays
        within noise, inside [f0/4, 4 f0], iterated on the fitted f0, Q.
    n_averages : float, optional
        Periodograms averaged per bin; default from the metadata, the Welch
        segments, or estimated from the scatter (with a warning).
    sample_rate : float, optional
        Hz, for a time series.
    unit : str, optional
        The unit of (freq, values) arrays or of a time series (see above).
    nperseg : int, optional
        Welch segment length for a time series (default: a resolution of a tenth of
        the line width).
    source : str, optional
        Named in errors and in the result (default: the file).

    Returns
    -------
    ThermalCalibration
        k, f0, Q, floor (and ``one_over_f`` when chosen) with stderr; the choices in
        ``selection``, k and Q on a narrower and a wider band in
        ``band_sensitivity``, where the fit disagrees in ``misfit``.

    Raises
    ------
    DataError
        Unusable input: missing temperature or InvOLS, NaN, too few bins, a bad band.
    FitError
        No resonance found or resolved (the SHO does not beat a peakless power law),
        or the fit failed.

    Examples
    --------
    >>> import numpy as np
    >>> from afmid.thermal.example import example_spectrum
    >>> spectrum = example_spectrum()    # 13 kHz, Q 30, k 0.12 N/m, 16 averages
    >>> cal = calibrate_thermal(spectrum, temperature=298.15, factor=1.0)
    >>> abs(cal.spring_constant / 0.12 - 1) < 4 * cal.spring_constant_stderr / 0.12
    True
    """
    if isinstance(spectrum_or_trace, (str, Path)):     # reading is the readers' job
        from ..io import read_thermal
        spectrum_or_trace = read_thermal(spectrum_or_trace)
    spectrum = prepare_spectrum(spectrum_or_trace, invols=invols, unit=unit,
                                sample_rate=sample_rate, nperseg=nperseg, source=source)
    source = spectrum.source
    warnings = list(spectrum.notes)
    temperature, temperature_origin = _resolve_temperature(temperature, spectrum.meta, source)
    factor, lever = _resolve_factor(factor, lever, source)
    _apply_n_averages(spectrum, n_averages, warnings)
    beta_t = factor * temperature    # the model is the SHO of k at beta T (whittle.py)
    fit = _fit_mode1(spectrum, band, beta_t)
    estimate_n_averages(spectrum, fit.S / fit.M - 1.0, warnings)
    fit = _with_background(spectrum, fit, beta_t)
    u = fit.S / fit.M - 1.0
    uncertainty = uncertainties(fit.G, u, spectrum.n_averages, spectrum.correlation,
                                warnings)
    # accepted only now, on the final (possibly widened) stderr: a noise "peak" whose
    # Fisher stderr looked small but whose scatter widens it is no resonance
    _check_resolved(fit, uncertainty, spectrum, source)
    misfit = misfit_by_band(fit.f, u, spectrum.n_averages)
    if uncertainty.widened:
        warnings.append(misfit_warning(misfit))
    sensitivity = band_sensitivity(spectrum, fit, uncertainty, beta_t, warnings)
    uncertainty = with_band_systematic(uncertainty, sensitivity, fit.theta)
    params, fisher_stderr = _parameters(fit.theta, uncertainty, warnings)
    resolution = float(np.median(np.diff(fit.f)))
    warnings += _diagnostics(fit.theta, resolution)
    return _build_result(spectrum, fit, uncertainty, params, u, resolution,
                         warnings=warnings, temperature=temperature,
                         temperature_origin=temperature_origin, factor=factor,
                         lever=lever, fisher_stderr=fisher_stderr,
                         band_sensitivity=sensitivity, misfit=misfit)


def _apply_n_averages(spectrum, n_averages, warnings):
    """Let a given n_averages override the spectrum's (and say so when it replaces
    the Welch estimate)."""
    if n_averages is None:
        return
    n_averages = real_number(n_averages, "n_averages", spectrum.source)
    if not n_averages > 0:
        raise DataError(f"n_averages must be positive, got {n_averages!r}",
                        source=spectrum.source)
    if spectrum.n_origin == "welch":
        warnings.append(f"n_averages={n_averages:g} given overrides the Welch estimate "
                        f"{spectrum.n_averages:.3g}")
    spectrum.n_averages, spectrum.n_origin = float(n_averages), "argument"


def _with_background(spectrum, fit, beta_t):
    """The fit with the background the criterion chose (background.py): for a 1/f
    term, an automatic band is grown again with it (the first band stopped where
    the SHO + white floor could not follow the 1/f noise), a given one refitted."""
    start, selection = choose_background(spectrum, fit, beta_t, low_side_wider(spectrum, fit))
    if start is not None:
        try:
            if fit.steps is None:
                fit = fit_bins(spectrum.freq, spectrum.psd, fit.lo, fit.hi, start, beta_t,
                               spectrum.source)._replace(selections=fit.selections)
            else:
                fit = auto_band_fit(spectrum, fit.steps["peak"], fit.steps["Q0"], beta_t,
                                    theta=start)
        except FitError as exc:
            selection = replace(selection, chosen=WHITE, reason=selection.reason + (
                f"; but the fit with it failed ({exc.reason}): kept {WHITE}"))
    return fit._replace(selections=fit.selections + (selection,))


def _fit_mode1(spectrum, band, beta_t):
    """Choose the band (given, or automatic around the first mode) and fit in it."""
    freq, psd, source = spectrum.freq, spectrum.psd, spectrum.source
    n_guess = spectrum.n_averages or 1.0
    if band is None:
        try:
            peak = find_peak(freq, psd, n_guess)
        except FitError as exc:     # name the file
            raise FitError(exc.reason, source=source) from None
        Q0 = max(peak["f0"] / peak["fwhm"], 0.7)
        return auto_band_fit(spectrum, peak, Q0, beta_t)
    lo, hi = check_band(band, freq, source)
    inside = (freq >= lo) & (freq <= hi)
    if inside.sum() < MIN_BINS:
        raise DataError(f"the band {lo:g}-{hi:g} Hz holds {int(inside.sum())} bins; at "
                        f"least {MIN_BINS} are needed", source=source)
    f, S = freq[inside], psd[inside]
    peak = band_peak(f, S, n_guess, source, (lo, hi))
    Q0 = max(peak["f0"] / peak["fwhm"], 0.7)
    try:
        fit = fit_bins(freq, psd, lo, hi, start_values(peak, Q0, f, S, beta_t), beta_t,
                       source)
    except FitError as exc:
        raise FitError(f"no resonance resolved in the band {lo:.5g}-{hi:.5g} Hz "
                       f"({exc.reason}); pass band=(lo, hi) around the first mode or "
                       "check the spectrum", source=source) from None
    return fit


def _check_resolved(fit, uncertainty, spectrum, source):
    """FitError unless the band holds a resonance that pins k down.

    The rule (docs/thermal.md): the fitted f0 lies inside the band; the relative
    stderr of k, from the final covariance (after any widening to the measured
    scatter), is at most MAX_K_RELATIVE_STDERR; and the SHO beats a peakless
    power-law background c f^-b in the same band by a likelihood-ratio statistic of
    at least PEAK_LIKELIHOOD_RATIO.  Pure white or 1/f noise fails the last two.
    """
    f0, Q, _, _ = physical(fit.theta)
    if not fit.lo < f0 < fit.hi:
        raise FitError(f"no resonance found: the fitted resonance {f0:.5g} Hz lies outside "
                       f"the band {fit.lo:.5g}-{fit.hi:.5g} Hz", source=source)
    cov = uncertainty.cov
    relative = (float(np.sqrt(cov[2, 2])) if cov is not None and cov[2, 2] > 0
                else math.inf)
    if relative > MAX_K_RELATIVE_STDERR:
        raise FitError(f"no resonance resolved: the best SHO ({f0:.4g} Hz, Q {Q:.3g}) "
                       f"leaves k uncertain by {100 * relative:.0f} % (more than "
                       f"{100 * MAX_K_RELATIVE_STDERR:.0f} %); pass band=(lo, hi) around the "
                       "first mode or check the spectrum", source=source)
    statistic = _peak_likelihood_ratio(fit, spectrum, uncertainty)
    if statistic < PEAK_LIKELIHOOD_RATIO:
        raise FitError(f"no resonance found: the best SHO ({f0:.4g} Hz, Q {Q:.3g}) fits the "
                       f"band {fit.lo:.5g}-{fit.hi:.5g} Hz no better than a peakless "
                       f"power-law background (likelihood ratio {statistic:.3g} < "
                       f"{PEAK_LIKELIHOOD_RATIO:g}): the spectrum looks like noise there",
                       source=source)


def _peak_likelihood_ratio(fit, spectrum, uncertainty):
    """2 n_eff (-log L of the background - -log L of SHO + floor), Whittle, in the band.

    n_eff is the number of averages divided by the measured over-dispersion and by
    the variance inflation of the window's bin correlation, so that neither extra
    scatter nor correlated bins make noise look significant.
    """
    background = power_law_whittle(fit.f, fit.S)
    rho = np.asarray(spectrum.correlation, float)
    inflation = 1.0 + 2.0 * float(np.sum(rho ** 2))
    n_eff = spectrum.n_averages / max(uncertainty.dispersion, 1.0) / inflation
    return float(2.0 * n_eff * (background - fit.value))


def _parameters(theta, uncertainty, warnings):
    """The SI parameters with their stderr, and the Fisher stderr alone."""
    f0, Q, k, floor = physical(theta)
    values = [f0, Q, k, floor] + [float(b) for b in theta[4:]]
    # d(SI)/d(internal): ln f0, ln Q, ln k, then the linear floor and 1/f level
    jac = np.array([f0, Q, k] + [1.0] * (len(theta) - 3))
    cov_si = None if uncertainty.cov is None else uncertainty.cov * np.outer(jac, jac)
    fisher_si = (None if uncertainty.fisher_cov is None
                 else uncertainty.fisher_cov * np.outer(jac, jac))
    specs = [ParameterSpec("f0", f0, "Hz", min=0.0), ParameterSpec("Q", Q, "", min=0.0),
             ParameterSpec("spring_constant", k, "N/m", min=0.0),
             ParameterSpec("floor", floor, "m^2/Hz"),
             ParameterSpec("one_over_f", values[-1], "m^2/Hz")][:len(theta)]
    param_warnings = []
    params = build_parameters(specs, values, cov_si, warnings=param_warnings)
    warnings += param_warnings
    return params, fisher_stderr(fisher_si)


def _diagnostics(theta, resolution):
    """Warnings about a fit that converged but may still mislead."""
    f0, Q, _, floor = physical(theta)
    out = []
    if resolution > f0 / (5.0 * Q):
        out.append(f"the resolution {resolution:.3g} Hz is coarser than f0/(5Q) = "
                   f"{f0 / (5 * Q):.3g} Hz: the bins average over the peak, which biases "
                   "Q and k (physics.md section 6); use a finer spectrum")
    if Q < LOW_Q_WARNING:
        out.append(f"Q = {Q:.3g} < {LOW_Q_WARNING:g} (liquid?): the simple harmonic "
                   "oscillator is a poor model of a lever in a viscous fluid (its damping "
                   "and added mass depend on frequency), so k may be off by 10-30 %; "
                   "calibrate in air (k does not change in liquid), e.g. with the Sader "
                   "method (afmid.thermal.sader_spring_constant, f0 and Q in air), or "
                   "use a reference lever")
    if floor < 0:
        out.append(f"the fitted floor is negative ({floor:.3g} m^2/Hz): the band holds "
                   "too little of the white background to fix it")
    return out


def misfit_by_band(f, u, n, sub_bands=8):
    """Where the fit disagrees with the data: the excess chi-square n sum u^2 - N by
    sub-band of equal bin count, and the run of same-sign residuals u = S/M - 1 whose
    mean is most significant (chi-square n (sum u)^2 / L of its mean shift)."""
    n = float(n)
    total_excess = float(n * np.sum(u ** 2) - len(u))
    rows = []
    for g in np.array_split(np.arange(len(u)), min(sub_bands, max(len(u) // 5, 1))):
        chi = float(n * np.sum(u[g] ** 2))
        rows.append({"band_hz": [float(f[g[0]]), float(f[g[-1]])], "bins": int(len(g)),
                     "chi_square": chi, "excess": chi - len(g),
                     "mean_ratio": float(1.0 + u[g].mean())})
    best, best_score = _most_significant_run(u, n)
    worst = max(rows, key=lambda r: r["excess"])
    return {"sub_bands": rows, "total_excess": total_excess, "worst_band_hz": worst["band_hz"],
            "worst_share": (worst["excess"] / total_excess if total_excess > 0 else None),
            "run_hz": [float(f[best[0]]), float(f[best[-1]])], "run_bins": int(len(best)),
            "run_mean_ratio": float(1.0 + u[best].mean()), "run_chi_square": best_score}


def _most_significant_run(u, n):
    """(indices, n (sum u)^2 / L) of the first run of same-sign u with the largest score.

    The runs' sums come from one reduceat (a spectrum has about a run per two bins);
    the few runs within rounding of the best are rescored one by one, as their own
    slices, so that the choice and the score are those of a loop over the runs.
    """
    starts = np.concatenate(([0], np.flatnonzero(np.diff(np.sign(u)) != 0) + 1))
    ends = np.append(starts[1:], len(u))
    approx = n * np.add.reduceat(u, starts) ** 2 / (ends - starts)
    best, best_score = None, -1.0
    for i in np.flatnonzero(approx >= approx.max() * (1.0 - 1e-9)).tolist():
        a, b = int(starts[i]), int(ends[i])
        score = float(n * u[a:b].sum() ** 2 / (b - a))
        if score > best_score:
            best, best_score = np.arange(a, b), score
    return best, best_score


def misfit_warning(misfit):
    worst = max(misfit["sub_bands"], key=lambda r: r["excess"])
    share = misfit["worst_share"]
    side = "above" if worst["mean_ratio"] > 1 else "below"
    return (f"the spectrum disagrees with the SHO + floor most at "
            f"{format_range(*worst['band_hz'], 'Hz')} (excess chi-square "
            f"{number(worst['excess'])}" + (f", {100 * share:.0f} % of the total" if share else "")
            + f"; data {side} the model there on average, mean S/M "
            f"{number(worst['mean_ratio'], 3)}); "
            f"largest run of same-sign residuals {format_range(*misfit['run_hz'], 'Hz')} "
            f"({misfit['run_bins']} bins, mean S/M {number(misfit['run_mean_ratio'], 3)}): "
            "a shoulder, a second peak or a background "
            "the model lacks")


def _build_result(spectrum, fit, uncertainty, params, u, resolution, *, warnings,
                  temperature, temperature_origin, factor, lever, fisher_stderr,
                  band_sensitivity=None, misfit=None):
    n, n_bins = spectrum.n_averages, len(fit.f)
    f0, Q, _, _ = physical(fit.theta)
    record = n / resolution     # T_record = n/df: the precision limit (docs/thermal.md)
    floor_relative = float(np.sqrt(Q / (np.pi * f0 * record)))
    return ThermalCalibration(
        params, units={name: UNITS[name] for name in params},
        residual=np.sqrt(n) * u, n_points=n_bins, n_varys=len(fit.theta),
        chi_square=float(n * np.sum(u ** 2)), chi_square_unit="",
        residual_unit="sqrt(n) (S/M - 1)", warnings=warnings,
        data_range={"band_hz": [float(fit.lo), float(fit.hi)], "bins": n_bins,
                    "band_origin": fit.band_origin},
        method="Whittle maximum likelihood (Gamma-distributed bins)",
        message=f"Whittle -log L / n = {fit.value:.8g}", source=spectrum.source,
        temperature=temperature, temperature_origin=temperature_origin,
        invols=spectrum.invols, invols_origin=spectrum.invols_origin, factor=factor,
        lever=lever, n_averages=n, n_averages_origin=spectrum.n_origin,
        input_unit=spectrum.input_unit, estimation=spectrum.estimation,
        vendor=_vendor_values(spectrum.meta), stderr_basis=uncertainty.basis,
        dispersion=uncertainty.dispersion,
        bin_correlation=[float(r) for r in uncertainty.rho_data[:5]],
        fisher_stderr=fisher_stderr, precision_floor=floor_relative,
        band_sensitivity=band_sensitivity, misfit=misfit,
        selection=list(fit.selections),
        freq=fit.f, psd=fit.S, context=log_groups(spectrum.freq, spectrum.psd, n,
                                                  per_decade=60))


def _resolve_temperature(temperature, meta, source):
    if temperature is not None:
        temperature = real_number(temperature, "temperature (K)", source)
        if not 0 < temperature < 1000:
            raise DataError(f"temperature must be in kelvin (0-1000 K), got {temperature!r}",
                            source=source)
        return float(temperature), "argument"
    if meta.get("temperature"):
        return float(meta["temperature"]), "metadata"
    raise DataError("no temperature: the file states none; pass temperature= in kelvin "
                    "(e.g. 298.15) or --temperature", source=source)


def _resolve_factor(factor, lever, source):
    if factor is not None:
        factor = real_number(factor, "optical-lever factor", source)
        if not 0 < factor <= 2:
            raise DataError(f"the optical-lever factor must be in (0, 2], got {factor!r}",
                            source=source)
        return float(factor), lever if _close_to_lever(factor, lever) else "custom"
    if lever not in LEVER_FACTORS:
        raise DataError(f"lever must be one of {list(LEVER_FACTORS)}, got {lever!r}",
                        source=source)
    return LEVER_FACTORS[lever], lever


def _close_to_lever(factor, lever):
    return lever in LEVER_FACTORS and abs(LEVER_FACTORS[lever] - factor) < 1e-6


def _vendor_values(meta):
    """The instrument's own fit stated in the header: spring constant, f0, Q."""
    from ..io.metadata import normalise_key
    from ..io.table import split_value_unit
    from ..units import try_parse_unit

    out = {}
    if meta.get("spring_constant"):
        out["spring_constant"] = float(meta["spring_constant"])
    for key, value in (meta.get("header") or {}).items():
        name, _ = normalise_key(str(key))
        number, unit_text = split_value_unit(str(value))
        if number is None:
            continue
        if name in ("f", "f0", "frequency", "resonancefrequency", "peakfrequency") \
                and "f0" not in out:
            unit = try_parse_unit(unit_text) if unit_text else None
            if unit is not None and unit.quantity == "frequency":
                out["f0"] = float(unit.to_si(number))
        elif name in ("q", "qfactor", "qualityfactor") and "Q" not in out:
            out["Q"] = float(number)
        elif name == "correctionfactor" and not unit_text:
            out["correction_factor"] = float(number)
    return out

