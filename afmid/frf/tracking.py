"""Modes and zeros followed across FRFs (set-points, drive amplitudes, samples).

Seed paper V-B: the zero pair of each scanner bending mode lies above its pole for
stiff contacts and below it for soft ones, and cancels the mode at one ratio
k_s/k_c, where the mode drops out of the measured response.  ``track_modes``
lines up the modes of several fitted models and says, per mode and measurement,
where its zero pair is, whether it crossed the pole since the previous
measurement (a flip) and whether the mode is unobservable (cancelled).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from afmid.errors import DataError
from afmid.plotting import finish, frequency_scale, get_axes

# Modes of different FRFs within this log-frequency distance are one physical mode.
MATCH_TOLERANCE = 0.05
# A zero pair closer to its pole than this fraction of the half-power bandwidth
# leaves the mode practically unobservable.
CANCELLATION_FRACTION = 0.1

COLUMNS = ["label", "track", "track_freq_hz", "observed", "pole_freq_hz", "pole_zeta",
           "pole_freq_hz_stderr", "pole_zeta_stderr", "zero_freq_hz", "zero_zeta",
           "zero_freq_hz_stderr", "separation_hz", "separation_sigma", "side", "flipped",
           "near_cancellation", "dc_gain", "dc_gain_stderr"]


def track_modes(models, labels=None, *, tolerance=MATCH_TOLERANCE) -> pd.DataFrame:
    """One row per (measurement, mode track): pole, zero pair, side, flip, cancellation.

    Each row holds the pole, its zero pair, the side the zero lies on, whether it
    flipped since the previous measurement, whether the mode is (nearly) cancelled,
    and the DC gain.  Tracks are the in-band modes of all models, grouped by
    frequency within ``tolerance``.

    Parameters
    ----------
    models : sequence of ModalModel
        Fitted models in the order to compare them (e.g. increasing set-point).
    labels : sequence, optional
        One per model (default 0, 1, ...).
    tolerance : float
        Relative (log-frequency) distance within which modes are one track.

    Returns
    -------
    pandas.DataFrame
        The columns of ``COLUMNS`` (frequencies in Hz, separation also in sigma).

    Raises
    ------
    DataError
        No model, or not one label per model.

    Examples
    --------
    >>> import numpy as np
    >>> from afmid import FrequencyResponse
    >>> from afmid.frf import fit_frf
    >>> from afmid.frf.rational import Structure, response
    >>> from afmid.models.noise import add_frf_noise
    >>> freq = np.geomspace(2e3, 10e3, 300)
    >>> models = []
    >>> for zero in (4.9e3, 5.1e3):              # the zero pair below, then above the mode
    ...     structure, theta = Structure.join(1.0, 0.0, [(5e3, 0.02)], zero_pairs=[(zero, 0.02)])
    ...     h = response(structure, theta, freq)
    ...     frf = FrequencyResponse(freq, add_frf_noise(h, 0.001, rng=1))
    ...     models.append(fit_frf(frf, noise_std=0.001 * np.abs(h), delay=0.0))
    >>> table = track_modes(models, ["soft", "stiff"])
    >>> table[["label", "track", "side", "flipped"]].values.tolist()
    [['soft', '5000 Hz', 'below', False], ['stiff', '5000 Hz', 'above', True]]
    """
    models = list(models)
    labels = list(range(len(models))) if labels is None else list(labels)
    if not models:
        raise DataError("track_modes needs at least one fitted model")
    if len(labels) != len(models):
        raise DataError(f"{len(labels)} labels for {len(models)} models")
    tracks = _tracks(models, tolerance)
    rows = []
    for label, model in zip(labels, models):
        for track in tracks:
            rows.append(_row(label, model, track, tolerance))
    table = pd.DataFrame(rows, columns=COLUMNS)
    # a mode that has a zero pair somewhere and is missing elsewhere was cancelled
    # there (a mode without zeros that leaves the band is not)
    has_zero = table.groupby("track")["zero_freq_hz"].transform(lambda z: z.notna().any())
    table["near_cancellation"] = table["near_cancellation"].astype(bool) | (
        has_zero & ~table["observed"].astype(bool))
    # flipped: the zero changed side relative to the previous measurement with a side,
    # passing through or around a cancellation
    for _, group in table.groupby("track", sort=False):
        sides = [(index, side) for index, side in zip(group.index, group["side"])
                 if isinstance(side, str)]
        for (_, before), (index, side) in zip(sides[:-1], sides[1:]):
            if side != before:
                table.at[index, "flipped"] = True
    return table


def _tracks(models, tolerance):
    """Representative frequencies of the in-band modes of all models."""
    freqs = np.sort(np.concatenate([
        m.modes.loc[m.modes["in_band"], "freq_hz"].to_numpy(float) for m in models]))
    tracks, group = [], []
    for f in freqs:
        if group and np.log(f / group[0]) > tolerance:
            tracks.append(float(np.exp(np.mean(np.log(group)))))
            group = []
        group.append(f)
    if group:
        tracks.append(float(np.exp(np.mean(np.log(group)))))
    return tracks


def _nearest(table, freq, tolerance):
    if len(table) == 0:
        return None
    distance = np.abs(np.log(table["freq_hz"].to_numpy(float) / freq))
    k = int(np.argmin(distance))
    return table.iloc[k] if distance[k] <= tolerance else None


def _row(label, model, track, tolerance):
    dc = model.params["dc_gain"]
    row = dict.fromkeys(COLUMNS, np.nan)
    row.update(label=label, track=f"{track:.4g} Hz", track_freq_hz=track, side=None,
               flipped=False, dc_gain=dc.value,
               dc_gain_stderr=np.nan if dc.stderr is None else dc.stderr)
    pole = _nearest(model.modes, track, tolerance)
    row["observed"] = pole is not None
    row["near_cancellation"] = False
    if pole is None:
        return row
    row.update(pole_freq_hz=pole["freq_hz"], pole_zeta=pole["zeta"],
               pole_freq_hz_stderr=pole["freq_hz_stderr"], pole_zeta_stderr=pole["zeta_stderr"])
    zeros = model.zeros
    zeros = zeros[zeros["nearest_mode"] == pole["mode"]] if len(zeros) else zeros
    zero = _nearest(zeros, pole["freq_hz"], tolerance)
    if zero is None:
        return row
    separation = zero["freq_hz"] - pole["freq_hz"]
    spread = np.hypot(pole["freq_hz_stderr"], zero["freq_hz_stderr"])
    row.update(zero_freq_hz=zero["freq_hz"], zero_zeta=zero["zeta"],
               zero_freq_hz_stderr=zero["freq_hz_stderr"], separation_hz=separation,
               separation_sigma=separation / spread if spread > 0 else np.nan,
               side="above" if separation > 0 else "below",
               near_cancellation=bool(abs(separation) < CANCELLATION_FRACTION
                                      * pole["zeta"] * pole["freq_hz"]))
    return row


def plot_flipping(models, labels=None, *, table=None, ax=None, tolerance=MATCH_TOLERANCE):
    """Seed Figs. 10-11: the notch of each mode moving across its peak, and the separation.

    Per mode that has a zero pair, the fitted magnitude around it for every
    measurement (the notch moving from below the peak to above it), and the
    zero-minus-pole separation in half-power bandwidths against the measurement (a
    flip is a sign change; open markers at 0: mode unobservable, cancelled).

    Parameters
    ----------
    models : sequence of ModalModel
        Fitted models in the order to compare them.
    labels : sequence, optional
        One per model (default 0, 1, ...); numeric labels keep their spacing.
    table : DataFrame, optional
        ``track_modes(models, labels)`` when already computed.
    ax : list of matplotlib Axes, optional
        len(tracks) + 1 Axes, or None for a new figure.
    tolerance : float
        Relative frequency distance within which modes are one track.

    Returns
    -------
    list of matplotlib Axes
        One zoom per mode track with a zero pair, then the separation panel.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import numpy as np
    >>> from afmid import FrequencyResponse
    >>> from afmid.frf import fit_frf
    >>> from afmid.frf.rational import Structure, response
    >>> from afmid.models.noise import add_frf_noise
    >>> freq = np.geomspace(2e3, 10e3, 300)
    >>> models = []
    >>> for zero in (4.9e3, 5.1e3):              # the zero pair below, then above the mode
    ...     structure, theta = Structure.join(1.0, 0.0, [(5e3, 0.02)], zero_pairs=[(zero, 0.02)])
    ...     h = response(structure, theta, freq)
    ...     frf = FrequencyResponse(freq, add_frf_noise(h, 0.001, rng=1))
    ...     models.append(fit_frf(frf, noise_std=0.001 * np.abs(h), delay=0.0))
    >>> len(plot_flipping(models, ["soft", "stiff"]))
    2
    """
    models = list(models)
    labels = list(range(len(models))) if labels is None else list(labels)
    table = track_modes(models, labels, tolerance=tolerance) if table is None else table
    tracks = [name for name, group in table.groupby("track", sort=False)
              if group["zero_freq_hz"].notna().any()]
    axes = get_axes(ax, nrows=len(tracks) + 1, sharex=False)
    axes = axes if isinstance(axes, list) else [axes]
    for axis, track in zip(axes, tracks):
        _plot_track_zoom(axis, models, labels, table[table["track"] == track], tolerance)
    _plot_separation(axes[-1], table, tracks, labels)
    return axes


def _plot_track_zoom(axis, models, labels, group, tolerance):
    centre = float(group["track_freq_hz"].iloc[0])
    zeta = float(np.nanmedian(group["pole_zeta"])) if group["pole_zeta"].notna().any() else 0.01
    half_width = min(max(6.0 * zeta, 0.005), tolerance)
    freq = np.linspace(centre * (1 - half_width), centre * (1 + half_width), 800)
    for label, model in zip(labels, models):
        axis.semilogy(freq, np.abs(model.response(freq)), lw=1, label=str(label))
    axis.set_title(f"mode near {centre:.4g} Hz", fontsize="small")
    axis.set_ylabel("|H|")
    axis.set_xlabel("frequency (Hz)")
    axis.legend(loc="best", fontsize="x-small", title="measurement")


def _plot_separation(axis, table, tracks, labels):
    # numeric labels (set-points, ratios) keep their spacing; others are evenly spaced
    try:
        positions = [float(label) for label in labels]
    except (TypeError, ValueError):
        positions = []
    if len(set(positions)) != len(labels):
        positions = list(range(len(labels)))
    for track in tracks:
        group = table[table["track"] == track]
        x = np.array([positions[labels.index(lab)] for lab in group["label"]], float)
        bandwidth = (group["pole_zeta"] * group["pole_freq_hz"]).to_numpy(float)
        y = group["separation_hz"].to_numpy(float) / bandwidth
        err = np.hypot(group["pole_freq_hz_stderr"],
                       group["zero_freq_hz_stderr"]).to_numpy(float) / bandwidth
        bar = axis.errorbar(x, y, yerr=err, marker="o", capsize=3, label=track)
        missing = ~group["observed"].to_numpy(bool)
        axis.plot(x[missing], np.zeros(missing.sum()), "o", mfc="none",
                  color=bar.lines[0].get_color())
    axis.axhline(0.0, color="k", lw=0.8)
    axis.set_ylabel("(zero - pole) / half-power bandwidth")
    axis.set_xlabel("measurement")
    if min(positions) > 0 and max(positions) > 10 * min(positions):
        axis.set_xscale("log")          # stiffness ratios, set-points spanning decades
    axis.set_xticks(positions)
    axis.set_xticklabels([str(label) for label in labels])
    axis.legend(loc="best", fontsize="small", title="mode")


def plot_pole_zero(models, labels=None, *, ax=None, table=None, tolerance=MATCH_TOLERANCE):
    """Pole-zero map of several fitted models (one per set-point) in the s-plane, in Hz.

    Seed Figs. 10-11 in one picture: each model's in-band poles (x) and zero pairs (o)
    in its own colour, upper half-plane only (the lower is its mirror), every zero
    joined to the pole of its mode, and each mode whose zero crossed its pole between
    two measurements called out with the labels on either side of the flip (or, when
    none did, a mode whose zero nearly cancels its pole, zoomed to show its side).

    Parameters
    ----------
    models : sequence of ModalModel
        In the order to compare them (e.g. increasing set-point).
    labels : sequence, optional
        One per model (set-points, k_s/k_c); default 0, 1, ...
    ax : matplotlib Axes, optional
        Drawn into when given, else a new figure.
    table : DataFrame, optional
        ``track_modes(models, labels)`` when already computed.
    tolerance : float
        Relative frequency distance within which modes are one track.

    Returns
    -------
    matplotlib Axes

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import numpy as np
    >>> from afmid import FrequencyResponse
    >>> from afmid.frf import fit_frf
    >>> from afmid.frf.rational import Structure, response
    >>> from afmid.models.noise import add_frf_noise
    >>> freq = np.geomspace(2e3, 10e3, 300)
    >>> models = []
    >>> for zero in (4.9e3, 5.1e3):              # the zero pair below, then above the mode
    ...     structure, theta = Structure.join(1.0, 0.0, [(5e3, 0.02)], zero_pairs=[(zero, 0.02)])
    ...     h = response(structure, theta, freq)
    ...     frf = FrequencyResponse(freq, add_frf_noise(h, 0.001, rng=1))
    ...     models.append(fit_frf(frf, noise_std=0.001 * np.abs(h), delay=0.0))
    >>> plot_pole_zero(models, ["soft", "stiff"]).get_title()
    'poles (x) and zeros (o) in the measured band'
    """
    models = list(models)
    labels = list(range(len(models))) if labels is None else list(labels)
    table = track_modes(models, labels, tolerance=tolerance) if table is None else table
    notes = _notes(table)[:2]               # two insets fit beside the map
    if ax is None and notes:    # the map leaves its right part to the zoomed insets
        import matplotlib.pyplot as plt

        from afmid.plotting import FIGURE_WIDTH
        ax = plt.figure(figsize=(FIGURE_WIDTH, 4.6)).add_axes([0.1, 0.12, 0.5, 0.78])
    else:
        ax = get_axes(ax)
    scale, unit = frequency_scale([r.imag / TWO_PI for m in models for r in _in_band(m, True)])
    for k, (label, model) in enumerate(zip(labels, models)):
        _draw_roots(ax, model, str(label), f"C{k % 10}", scale)
    ax.axvline(0.0, color="k", lw=0.8)
    ax.set_xlabel(f"real part σ/2π ({unit})")
    ax.set_ylabel(f"imaginary part ω/2π ({unit})")
    for slot, note in enumerate(notes):
        _call_out(ax, note, models, labels, slot)
    ax.set_title("poles (x) and zeros (o) in the measured band")
    finish(ax, legend=False)
    ax.legend(loc="upper right", fontsize=9, title="set-point", title_fontsize=9)
    return ax


TWO_PI = 2.0 * np.pi


def _in_band(model, poles):
    """Upper-half-plane poles (or zeros) whose frequency |s|/2pi is in the model's band."""
    roots = np.asarray(model.poles if poles else model.zeros_s)
    roots = roots[roots.imag > 0]
    low, high = model.band if len(model.band) else (0.0, np.inf)
    freq = np.abs(roots) / TWO_PI
    return roots[(freq >= low) & (freq <= high)]


def _draw_roots(ax, model, label, colour, scale):
    poles, zeros = _in_band(model, True), _in_band(model, False)
    to_hz = scale / TWO_PI
    ax.plot(poles.real * to_hz, poles.imag * to_hz, "x", ms=9, mew=1.8, color=colour,
            ls="none", label=label)
    ax.plot(zeros.real * to_hz, zeros.imag * to_hz, "o", ms=8, mew=1.5, mfc="none",
            color=colour, ls="none")
    for zero in zeros:                  # which pole each zero pairs with, and on which side
        if len(poles):
            pole = poles[np.argmin(np.abs(np.log(np.abs(poles) / abs(zero))))]
            ax.plot(np.array([pole.real, zero.real]) * to_hz,
                    np.array([pole.imag, zero.imag]) * to_hz, "-", lw=0.8, color=colour,
                    alpha=0.6)


def _notes(table):
    """(pole Hz, zeta, text) per change of side of a track's zero, then per track whose
    zero sits within CANCELLATION_FRACTION half-bandwidths of its pole without changing
    side: at the map's scale the two are one point, and only a zoom shows the side."""
    notes, cancellations = [], []
    for track, group in table.groupby("track", sort=False):
        if not group["flipped"].any() and group["near_cancellation"].any():
            row = group[group["near_cancellation"]].iloc[-1]
            sides = ", ".join(f"{side} at {label}" for label, side in
                              zip(group["label"], group["side"]) if isinstance(side, str))
            cancellations.append((float(row["pole_freq_hz"]), float(row["pole_zeta"]),
                                  f"{track}: zero and pole nearly cancel\nzero {sides}"))
        group = group.reset_index(drop=True)
        sided = [i for i, side in enumerate(group["side"]) if isinstance(side, str)]
        for before, after in zip(sided[:-1], sided[1:]):
            if group.at[after, "side"] == group.at[before, "side"]:
                continue
            row = group.loc[after]
            notes.append((float(row["pole_freq_hz"]), float(row["pole_zeta"]),
                          f"{track}: the zero flips from {group.at[before, 'side']} to "
                          f"{row['side']} its pole\nbetween {group.at[before, 'label']} and "
                          f"{row['label']}"))
    return notes + cancellations


def _call_out(ax, note, models, labels, slot):
    """A zoom on the flipping mode beside the map (its pole and zero are too close to
    tell apart at the map's scale), in Hz, the note as its title."""
    freq, zeta, text = note
    centre = complex(-zeta * freq, freq * np.sqrt(max(1.0 - zeta ** 2, 0.0))) * TWO_PI
    inset = ax.inset_axes([1.2, 0.56 - 0.6 * slot, 0.75, 0.38])
    near = []
    for k, (label, model) in enumerate(zip(labels, models)):
        roots = _Roots(model, centre)
        near += list(roots.poles) + list(roots.zeros_s)
        _draw_roots(inset, roots, str(label), f"C{k % 10}", 1.0)
    if near:
        near = np.array(near) / TWO_PI
        pad_x = max(np.ptp(near.real), 1e-9) * 0.3
        pad_y = max(np.ptp(near.imag), 1e-9) * 0.3
        inset.set_xlim(near.real.min() - pad_x, near.real.max() + pad_x)
        inset.set_ylim(near.imag.min() - pad_y, near.imag.max() + pad_y)
    inset.set_title(text + " (zoom, Hz)", fontsize=8, pad=3)
    inset.tick_params(labelsize=7)
    inset.set_facecolor("lightyellow")
    inset.set_gid("flip-zoom")
    to_axis = 1e-3 if "(kHz)" in ax.get_ylabel() else 1.0
    ax.annotate(f"{freq:.4g} Hz", xy=(centre.real / TWO_PI * to_axis,
                                      centre.imag / TWO_PI * to_axis),
                xytext=(8, 8), textcoords="offset points", fontsize=8,
                bbox={"boxstyle": "round", "fc": "lightyellow", "ec": "0.6"})
    return inset


class _Roots:
    """A model's in-band roots restricted to one mode's neighbourhood (for an inset)."""

    def __init__(self, model, centre):
        def keep(roots):
            roots = np.asarray(roots)
            roots = roots[roots.imag > 0]           # the upper half-plane, as on the map
            return roots[np.abs(np.log(np.abs(roots) / abs(centre))) < MATCH_TOLERANCE]
        self.poles, self.zeros_s, self.band = keep(model.poles), keep(model.zeros_s), model.band
