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
from afmid.plotting import get_axes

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
    """One row per (measurement, mode track): the pole, its zero pair, the side the
    zero lies on, whether it flipped since the previous measurement, whether the mode
    is (nearly) cancelled, and the DC gain.

    ``models``: fitted :class:`~afmid.frf.ModalModel` objects in the order to compare
    them (e.g. increasing set-point); ``labels``: one per model (default 0, 1, ...).
    Tracks are the in-band modes of all models, grouped by frequency within
    ``tolerance`` (relative).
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
    _mark_cancellations(table)
    _mark_flips(table)
    return table


def _mark_cancellations(table):
    """A mode that has a zero pair somewhere and is missing elsewhere was cancelled
    there (a mode without zeros that leaves the band is not)."""
    has_zero = table.groupby("track")["zero_freq_hz"].transform(lambda z: z.notna().any())
    table["near_cancellation"] = table["near_cancellation"].astype(bool) | (
        has_zero & ~table["observed"].astype(bool))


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


def _mark_flips(table):
    """flipped: the zero changed side relative to the previous measurement with a side,
    passing through or around a cancellation."""
    for _, group in table.groupby("track", sort=False):
        previous = None
        for index, side in zip(group.index, group["side"]):
            if not isinstance(side, str):
                continue
            if previous is not None and side != previous:
                table.at[index, "flipped"] = True
            previous = side


def plot_flipping(models, labels=None, *, table=None, ax=None, tolerance=MATCH_TOLERANCE):
    """Seed Figs. 10-11: per mode that has a zero pair, the fitted magnitude around
    it for every measurement (the notch moving from below the peak to above it), and
    the zero-minus-pole separation in half-power bandwidths against the measurement
    (a flip is a sign change; open markers at 0: mode unobservable, cancelled).

    ``ax``: a list of len(tracks) + 1 axes, or None for a new figure.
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
    positions = _positions(labels)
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


def _positions(labels):
    """Numeric labels (set-points, ratios) keep their spacing; others are evenly spaced."""
    try:
        values = [float(label) for label in labels]
    except (TypeError, ValueError):
        return list(range(len(labels)))
    return values if len(set(values)) == len(values) else list(range(len(labels)))
