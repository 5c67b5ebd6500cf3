"""Plot helpers for scenario tests and the demo (matplotlib, Agg backend, PNG files)."""

from __future__ import annotations

from pathlib import Path
from typing import Sequence

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def _save(fig, path) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_tracking(path, t, actual, desired=None, labels: Sequence[str] | None = None, title: str = "",
                  ylabel: str = "", units: str = "") -> Path:
    """One panel per column of `actual` (rows x m): actual solid, desired dashed."""
    actual = np.asarray(actual, float).reshape(len(t), -1)
    m = actual.shape[1]
    desired = None if desired is None else np.asarray(desired, float).reshape(len(t), -1)
    labels = list(labels) if labels is not None else [f"{ylabel}[{i}]" for i in range(m)]
    fig, axes = plt.subplots(m, 1, figsize=(8, 1.9 * m + 0.6), sharex=True, squeeze=False)
    for i, ax in enumerate(axes[:, 0]):
        ax.plot(t, actual[:, i], color="tab:blue", lw=1.4, label="actual")
        if desired is not None:
            ax.plot(t, desired[:, i], color="tab:red", lw=1.2, ls="--", label="desired")
        ax.set_ylabel(f"{labels[i]}" + (f" ({units})" if units else ""))
        ax.grid(alpha=0.3)
    axes[0, 0].legend(loc="best", fontsize=8)
    axes[-1, 0].set_xlabel("t (s)")
    if title:
        axes[0, 0].set_title(title)
    return _save(fig, path)


def plot_series(path, t, series: dict[str, np.ndarray], title: str = "", ylabel: str = "",
                styles: dict[str, str] | None = None) -> Path:
    """Several named series (each rows or rows x 1) on one axis."""
    fig, ax = plt.subplots(figsize=(8, 3.6))
    for name, values in series.items():
        ax.plot(t, np.asarray(values, float).reshape(len(t), -1), (styles or {}).get(name, "-"), lw=1.3, label=name)
    ax.set_xlabel("t (s)")
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    return _save(fig, path)


def plot_torques(path, t, tau, limits, labels: Sequence[str] | None = None, title: str = "joint torques") -> Path:
    """Each joint's torque as a fraction of its limit (rows x n, n limits)."""
    tau = np.asarray(tau, float).reshape(len(t), -1)
    limits = np.asarray(limits, float).ravel()
    labels = list(labels) if labels is not None else [f"joint {i + 1}" for i in range(tau.shape[1])]
    fig, ax = plt.subplots(figsize=(8, 3.8))
    for i in range(tau.shape[1]):
        ax.plot(t, tau[:, i] / limits[i], lw=1.1, label=labels[i])
    ax.axhline(1.0, color="k", ls=":", lw=1)
    ax.axhline(-1.0, color="k", ls=":", lw=1)
    ratio = tau / limits
    ax.set_ylim(min(-1.1, np.nanmin(ratio) - 0.05), max(1.1, np.nanmax(ratio) + 0.05))
    ax.set_xlabel("t (s)")
    ax.set_ylabel("tau / limit")
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(loc="upper right", fontsize=7, ncol=4)
    return _save(fig, path)
