"""Shared matplotlib helpers; pyplot is only imported when a figure is asked for."""

from __future__ import annotations


def get_axes(ax=None, nrows: int = 1, sharex: bool = True):
    """Return ``ax`` (or a new figure's axes): one Axes, or a list of ``nrows``."""
    if ax is not None:
        return ax
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(nrows, 1, sharex=sharex, squeeze=False,
                             figsize=(6.4, 2.6 + 1.8 * nrows))
    axes = list(axes[:, 0])
    return axes[0] if nrows == 1 else axes
